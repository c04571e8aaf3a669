"""Lecture slides: a notebook as a reveal.js deck, readable on a projector at 1280 × 720.

``graspsym slides NOTEBOOK [--out DIR]`` (or :func:`build_slides`) exports a lecture notebook with
nbconvert's slides exporter.  Cells follow nbconvert's convention (``metadata.slideshow.slide_type``:
``slide``, ``subslide``, ``fragment``, ``skip``, ``notes``, ``-``); a notebook that sets none gets
them from its structure (:func:`assign_slides`): each ``#``/``##`` heading opens a slide, each ``###``
a subslide, and a cell that would not fit below what is already on a slide starts a new subslide,
long Markdown cells being split at paragraphs first.  The cells are the student site's
(:func:`~graspsym.teaching.site.web_notebook`: no setup, exercises as questions, SVG figures).
reveal.js (from the npm registry, ``site/package.json``) and MathJax are copied beside the deck, so
it runs offline from a folder.
"""
from __future__ import annotations

import math
import re
import shutil
import sys
from pathlib import Path

from ..errors import ToolMissing

__all__ = ["build_slides", "assign_slides", "cell_height", "SLIDE_LINES", "WIDTH", "HEIGHT"]

#: the deck's size (reveal.js scales it to the screen; the browser test loads it at this size)
WIDTH, HEIGHT = 1280, 720
#: what one slide holds, in lines of body text at the deck's font size
SLIDE_LINES = 12
#: characters in a line of body text at that size
LINE_CHARS = 80
#: the least a slide is scaled down to fit the screen (below it, a slide is reported as cut off)
MIN_ZOOM = 0.55
#: the height a figure takes (CSS caps it at 60 % of the slide), in lines
FIGURE_LINES = 12

_CSS = f"""<style>
.reveal {{ font-size: 26px; }}
.reveal .slides section {{ text-align: left; }}
.reveal h1 {{ font-size: 1.8em; }} .reveal h2 {{ font-size: 1.4em; }} .reveal h3 {{ font-size: 1.15em; }}
.reveal img, .reveal svg:not(mjx-container svg) {{ max-height: {int(0.6 * HEIGHT)}px; max-width: 100%; }}
.reveal pre {{ font-size: 0.7em; width: 100%; box-shadow: none; }}
.reveal .jp-OutputArea-output, .reveal .output_area {{ font-size: 0.85em; }}
.reveal table {{ font-size: 0.75em; }}
.reveal mjx-container[display="true"] {{ font-size: 90%; }}
</style>
"""


def _markdown_lines(text: str) -> float:
    lines = 0.0
    for para in re.split(r"\n\s*\n", text.strip()):
        if para.lstrip().startswith("#"):
            lines += 1.6
        elif para.strip().startswith("$$") or para.strip().startswith("\\begin"):
            lines += 1.2 * max(1, para.count("\\\\") + 1) + 0.6
        elif para.lstrip().startswith("|"):
            lines += 0.9 * para.count("\n") + 1
        else:
            for line in para.split("\n"):
                lines += max(1, math.ceil(len(line) / LINE_CHARS)) if line.lstrip().startswith(("-", "*", "1.")) \
                    else len(line) / LINE_CHARS
            lines = math.ceil(lines)
        lines += 0.5
    return lines


def cell_height(cell) -> float:
    """A cell's height on a slide, in lines of body text (an estimate the browser test holds it to)."""
    if cell.cell_type == "markdown":
        return _markdown_lines(cell.source)
    hidden = "remove-input" in cell.get("metadata", {}).get("tags", []) or not cell.source.strip()
    lines = 0 if hidden else 0.8 * (cell.source.count("\n") + 1) + 0.5
    for out in cell.get("outputs", []):
        data = out.get("data", {})
        if "image/svg+xml" in data or "image/png" in data:
            lines += FIGURE_LINES
        elif "text/latex" in data:
            lines += 1.3 * (data["text/latex"].count("\\\\") + 1) + 0.8
        elif "text/markdown" in data:
            lines += _markdown_lines(data["text/markdown"])
        elif "text/html" in data:
            lines += FIGURE_LINES
        else:
            lines += 0.8 * (str(out.get("text", "")).count("\n") + 1)
    return lines


def _split_markdown(cell) -> list:
    """A Markdown cell taller than a slide as cells of whole paragraphs, each fitting one."""
    import nbformat
    if cell.cell_type != "markdown" or _markdown_lines(cell.source) <= SLIDE_LINES:
        return [cell]
    out, chunk = [], []
    for para in re.split(r"\n\s*\n", cell.source.strip()):
        if chunk and _markdown_lines("\n\n".join(chunk + [para])) > SLIDE_LINES:
            out.append("\n\n".join(chunk))
            chunk = []
        chunk.append(para)
    out.append("\n\n".join(chunk))
    return [nbformat.v4.new_markdown_cell(text, metadata=dict(cell.metadata)) for text in out]


def assign_slides(nb):
    """Slide types for a notebook that has none (in place; returns it): headings open slides and
    subslides, and a cell opens a subslide where it would not fit on the current one."""
    if any(c.get("metadata", {}).get("slideshow") for c in nb.cells):
        return nb
    cells = [part for c in nb.cells for part in _split_markdown(c)]
    used = None
    for c in cells:
        h, head = cell_height(c), c.source.lstrip()[:4] if c.cell_type == "markdown" else ""
        if used is None or head.startswith(("# ", "## ")):
            kind, used = "slide", h
        elif head.startswith("### ") or used + h > SLIDE_LINES:
            kind, used = "subslide", h
        else:
            kind, used = "-", used + h
        c.setdefault("metadata", {})["slideshow"] = {"slide_type": kind}
    nb.cells = cells
    return nb


def _assets(root: Path, out: Path) -> None:
    from .site import MATHJAX_FILE, _mathjax
    reveal = root / "site" / "node_modules" / "reveal.js"
    if not (reveal / "dist" / "reveal.js").is_file():
        raise ToolMissing(f"the slides serve reveal.js from {reveal}: run `npm ci --prefix {root / 'site'}` "
                          "or `make site`")
    for part in ("dist", "plugin"):
        if not (out / "reveal.js" / part).exists():
            shutil.copytree(reveal / part, out / "reveal.js" / part)
    (out / "mathjax").mkdir(exist_ok=True)
    shutil.copy(_mathjax(root), out / "mathjax" / MATHJAX_FILE)


def build_slides(notebook, root=".", out=None, stream=sys.stdout) -> Path:
    """The reveal.js deck of one lecture notebook, ``OUT/NAME.slides.html`` (default OUT:
    ``ROOT/site/_build/slides``), with reveal.js and MathJax beside it; returns the deck's path."""
    import nbformat
    from .site import MATHJAX_FILE, _notebooks, web_notebook
    try:
        from nbconvert import SlidesExporter
    except ImportError as exc:
        raise ToolMissing("the slides need nbconvert: pip install 'graspsym[site]'") from exc
    root = Path(root).resolve()
    out = Path(out).resolve() if out else root / "site" / "_build" / "slides"
    (path,) = _notebooks(root, [notebook])
    nb = assign_slides(web_notebook(nbformat.read(path, as_version=4), "student"))
    out.mkdir(parents=True, exist_ok=True)
    _assets(root, out)
    exporter = SlidesExporter(reveal_url_prefix="reveal.js", reveal_theme="white", reveal_transition="none",
                              reveal_number="c/t", mathjax_url=f"mathjax/{MATHJAX_FILE}")
    for name, value in (("reveal_width", str(WIDTH)), ("reveal_height", str(HEIGHT))):
        if exporter.has_trait(name):
            setattr(exporter, name, value)
    body, _res = exporter.from_notebook_node(nb)
    body = _offline(body).replace("</head>", '<link rel="icon" href="data:,">\n' + _CSS + "</head>", 1)
    deck = out / f"{path.stem}.slides.html"
    deck.write_text(body, encoding="utf-8")
    print(f"slides {path.stem}: {sum(c.metadata['slideshow']['slide_type'] in ('slide', 'subslide') for c in nb.cells)}"
          f" slides in {deck}", file=stream)
    return deck


_SCRIPTS = f"""<script src="reveal.js/dist/reveal.js"></script>
<script src="reveal.js/plugin/notes/notes.js"></script>
<script>window.MathJax = {{tex: {{inlineMath: [["$", "$"], ["\\\\(", "\\\\)"]], displayMath: [["$$", "$$"], ["\\\\[", "\\\\]"]],
  processEscapes: true, processEnvironments: true}}, svg: {{fontCache: "global"}}}};</script>
<script src="mathjax/@MATHJAX@"></script>
<script>Reveal.initialize({{controls: true, progress: true, history: true, transition: "none", slideNumber: "c/t",
  plugins: [RevealNotes], width: {WIDTH}, height: {HEIGHT}}}).then(() => MathJax.startup.promise)
  .then(() => new Promise(done => document.readyState === "complete" ? done() : addEventListener("load", done)))
  .then(() => {{
  // a slide taller than the screen is scaled down to fit (never below {MIN_ZOOM}): nothing is cut off.
  // Measured when the slide is shown (a hidden stack has no layout), once its figures have loaded.
  const fit = s => {{
    if (!s || s.dataset.fitted) return;
    s.dataset.fitted = "yes";
    const h = s.scrollHeight;
    if (h > {HEIGHT}) {{
      const z = Math.max({MIN_ZOOM}, {HEIGHT} / h);
      for (const child of s.children) child.style.zoom = z;
    }}
  }};
  Reveal.on("slidechanged", e => fit(e.currentSlide));
  fit(Reveal.getCurrentSlide());
  Reveal.layout(); document.body.dataset.fitted = "yes";
}});</script>
"""


def _offline(html: str) -> str:
    """The exporter's page without what it would fetch from the network or load through require.js
    (mermaid, require.js, its MathJax 2 set-up); reveal.js and MathJax 3 loaded from beside the deck."""
    from .site import MATHJAX_FILE
    for pattern in (r'<script type="module">[\s\S]*?</script>', r'<script src="mathjax/[^"]*">\s*</script>',
                    r'<script type="text/x-mathjax-config">[\s\S]*?</script>', r'<script>\s*require\([\s\S]*?</script>',
                    r'<script[^>]+src="https?://[^"]*"[^>]*>\s*</script>', r'<link[^>]+href="https?://[^"]*"[^>]*>'):
        html = re.sub(pattern, "", html)
    return html.replace("</body>", _SCRIPTS.replace("@MATHJAX@", MATHJAX_FILE) + "</body>", 1)
