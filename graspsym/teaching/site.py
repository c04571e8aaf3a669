"""The course on the web: the lecture notebooks as a static website, built by Sphinx with myst-nb.

``graspsym site [--out DIR] [--variant student|instructor]`` (or :func:`build_site`) turns the
stored notebooks, as they are handed out, into a site: a landing page with the course outline,
one page per lecture (equations, tables, SVG figures), the conventions, the benchmark tables and
the API reference generated from the docstrings (their examples included), with navigation and
search.  Nothing is re-executed but the slider cells: where a lecture calls
:func:`~graspsym.teaching.interactive.explore`, the site shows the precomputed frames of
:func:`~graspsym.teaching.interactive.frames` (a slider switching SVG frames, singular
configurations marked), so that no page needs a kernel.

Why Sphinx + myst-nb + furo: myst-nb reads the notebooks' stored outputs as they are (no
execution) and renders their LaTeX and Markdown outputs; autodoc turns our docstrings into the
API reference in the same build; furo is a maintained theme that reads well on a phone; the
search is Sphinx's own (an index in the site, no server).  MathJax 3 (``tex-svg-full.js``, from
the npm registry through ``site/package.json``) is copied into the site, so it works offline from
a folder or a plain static server.

The variants: the student site prints each exercise's question and the cell a student types
(``answer_1 = ...`` and ``check``); the instructor site adds the worked solution, folded (a
``dropdown`` of sphinx-design).  The student site holds no solution, in its pages or its search
index.
"""
from __future__ import annotations

import copy
import json
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from ..errors import InputError, ToolMissing

__all__ = ["build_site", "web_notebook", "VARIANTS", "MATHJAX_FILE", "svg_of_pdf"]

VARIANTS = ("student", "instructor")
#: the one MathJax component the site serves (TeX in, SVG out, every extension included)
MATHJAX_FILE = "tex-svg-full.js"
#: tags whose cells the site leaves out (the slider cells are replaced by their frames instead)
DROP_TAGS = frozenset({"setup", "remove-cell"})


def _tags(cell) -> set:
    return set(cell.get("metadata", {}).get("tags", []))


def svg_of_pdf(pdf: bytes) -> str:
    """A figure's stored PDF output as SVG text (poppler's ``pdftocairo -svg``): vector, scalable."""
    tool = shutil.which("pdftocairo")
    if tool is None:
        raise ToolMissing("the site's SVG figures need pdftocairo (Debian package poppler-utils)")
    with tempfile.TemporaryDirectory() as tmp:
        src, dst = Path(tmp) / "f.pdf", Path(tmp) / "f.svg"
        src.write_bytes(pdf)
        subprocess.run([tool, "-svg", str(src), str(dst)], check=True, capture_output=True, timeout=60)
        return dst.read_text(encoding="utf-8")


def _svg_outputs(cell) -> None:
    """Every figure output of a code cell as SVG only (from its PDF; PNG kept where there is no PDF);
    a live widget's output is dropped (a page has no kernel behind it)."""
    import base64
    for out in cell.get("outputs", []):
        data = out.get("data", {})
        data.pop("application/vnd.jupyter.widget-view+json", None)
        if "application/pdf" in data:
            data["image/svg+xml"] = svg_of_pdf(base64.b64decode(data.pop("application/pdf")))
            data.pop("image/png", None)


def _exercise_cells(cell, variant: str, n: int) -> list:
    """An exercise's question (from the book) or its check cell: what the student types, and on the
    instructor site the worked solution, folded."""
    import nbformat
    from .book.sheets import Question, get, seed_of
    meta = cell.metadata.get("graspsym", {})
    if meta.get("question"):
        return [nbformat.v4.new_markdown_cell(Question(meta["question"], meta.get("seed")).markdown())]
    key = meta["exercise"]
    typed = nbformat.v4.new_code_cell(f"answer_{n} = ...   # your answer\ncheck(answer_{n}, {json.dumps(key)})")
    if variant == "student":
        return [typed]
    solution = get(key).solution(seed_of(meta.get("seed")))
    return [typed, nbformat.v4.new_markdown_cell(f":::{{dropdown}} Solution\n\n{solution.strip()}\n\n:::")]


def web_notebook(nb, variant: str = "student", interactive: dict | None = None):
    """The notebook as the site shows it (a copy): setup cells gone, exercises in the variant's form,
    figures as SVG, slider cells replaced by their precomputed frames (``interactive``: cell index →
    the HTML of :class:`~graspsym.teaching.interactive.FrameStrip`, else left out)."""
    if variant not in VARIANTS:
        raise InputError(f"variant: expected one of {VARIANTS}, got {variant!r}")
    nb = copy.deepcopy(nb)
    nb.metadata.pop("widgets", None)        # saved widget state: the page would fetch a widget manager
    cells, n = [], 0
    for k, c in enumerate(nb.cells):
        tags, meta = _tags(c), c.get("metadata", {}).get("graspsym", {})
        if tags & DROP_TAGS or (c.cell_type == "code" and k == _first_code(nb) and _is_setup(c)):
            continue
        if "interactive" in tags:
            if c.cell_type == "code" and interactive and k in interactive:
                cells += _frames_cells(interactive[k])
            continue
        if meta.get("exercise") or meta.get("question"):
            n += bool(meta.get("exercise"))
            cells += _exercise_cells(c, variant, n)
            continue
        if c.cell_type == "code":
            _svg_outputs(c)
        else:
            c.source = _display_math_apart(c.source)
        cells.append(c)
    nb.cells = cells
    return nb


_DISPLAY = re.compile(r"[ \t]*\n?[ \t]*(\$\$.+?\$\$)[ \t]*\n?", re.S)


def _display_math_apart(text: str) -> str:
    r"""Display maths ``$$…$$`` inside a paragraph set apart as its own block (MyST reads ``$$`` as
    display maths only there; pandoc, for the PDFs, reads it anywhere).

    >>> _display_math_apart("in $t$,\n$$d = t$$\nwhere")
    'in $t$,\n\n$$d = t$$\n\nwhere'
    """
    return _DISPLAY.sub(lambda m: "\n\n" + m.group(1) + "\n\n", text).strip("\n") if "$$" in text else text


def _frames_cells(html: str) -> list:
    """A slider cell on the site: a line saying what to do, and the frames (code hidden)."""
    import nbformat
    say = nbformat.v4.new_markdown_cell(
        "*Drag the slider: the figure and the ranks follow, and the singular configurations are marked "
        "(frames precomputed by graspsym; a live notebook gives continuous sliders).*")
    out = nbformat.v4.new_code_cell("# the slider's frames, precomputed", metadata={"tags": ["remove-input"]})
    out.outputs = [nbformat.v4.new_output("display_data", data={"text/html": html, "text/plain": "frames"})]
    return [say, out]


def _first_code(nb) -> int:
    return next((k for k, c in enumerate(nb.cells) if c.cell_type == "code"), -1)


def _is_setup(cell) -> bool:
    return bool(re.search(r"^\s*(%matplotlib\b|from\s+graspsym(\.teaching)?\.notebook\s+import)", cell.source, re.M))


# --------------------------------------------------------------------------- the Sphinx source

_CONF = '''# written by graspsym.teaching.site: the course website's Sphinx configuration
project = {title!r}
author = "graspsym"
extensions = ["myst_nb", "sphinx.ext.autodoc", "sphinx.ext.mathjax", "sphinx_design"]
html_theme = "furo"
html_title = {title!r}
html_static_path = ["_static"]
html_css_files = ["graspsym.css"]
html_favicon = "_static/favicon.svg"
mathjax_path = {mathjax!r}
mathjax3_config = {{"svg": {{"fontCache": "global"}}}}
nb_execution_mode = "off"
nb_render_markdown_format = "myst"
nb_ipywidgets_js = {{}}
nb_mime_priority_overrides = [("html", "image/svg+xml", 5), ("html", "text/markdown", 8), ("html", "text/latex", 9)]
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence"]
myst_heading_anchors = 3
autodoc_default_options = {{"members": True, "undoc-members": False}}
autodoc_typehints = "none"
exclude_patterns = ["_build"]
suppress_warnings = ["myst.header", "mystnb.unknown_mime_type", "docutils", "autodoc", "ref.python",
                     "misc.highlighting_failure", "toc.not_included"]
html_show_sourcelink = False
html_copy_source = False


def _ours(app, what, name, obj, skip, options):
    """The reference documents graspsym's own functions and classes, not those it re-exports."""
    mod = getattr(obj, "__module__", None) if callable(obj) else None
    return True if mod and not str(mod).startswith("graspsym") else skip


def setup(app):
    app.connect("autodoc-skip-member", _ours)
'''

_CSS = """.gs-frame svg, .cell_output svg, .cell_output img { max-width: 100%; height: auto; }
.gs-strip input[type=range] { width: min(24rem, 70vw); vertical-align: middle; }
.gs-singular { color: #a00; font-size: 0.9em; }
.gs-singular-frame { outline: 2px solid #a00; outline-offset: 2px; }
mjx-container[display="true"] { overflow-x: auto; overflow-y: hidden; max-width: 100%; }
.cell_output .output.text_html table { display: block; overflow-x: auto; }
@media (max-width: 600px) { article h1 { font-size: 1.9em; } article h2 { font-size: 1.45em; } }
"""


#: a disk held by two fingers, as the site's icon
_FAVICON = ('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 32 32"><circle cx="16" cy="16" r="9" fill="none" '
            'stroke="#1f4e79" stroke-width="3"/><path d="M2 16h5M25 16h5" stroke="#a00" stroke-width="3"/></svg>')


def _title(nb, fallback: str) -> str:
    for c in nb.cells:
        if c.cell_type == "markdown":
            m = re.search(r"^# (.+)$", c.source, re.M)
            if m:
                return m.group(1).strip()
    return fallback


def _summary(nb) -> str:
    """The first paragraph after a lecture's title (the landing page's outline)."""
    for c in nb.cells:
        if c.cell_type == "markdown":
            paras = [p for p in re.split(r"\n\s*\n", c.source) if p.strip() and not p.lstrip().startswith("#")]
            if paras:
                return paras[0].strip()
    return ""


def _api_pages(src: Path) -> list:
    """One reference page per layer of the package, every module of it with its members."""
    import importlib
    import pkgutil
    pages = []
    for layer in ("algebra", "numeric", "printing", "kinematics", "hands", "grasping", "teaching"):
        pkg = importlib.import_module(f"graspsym.{layer}")
        mods = [f"graspsym.{layer}"] + sorted(m.name for m in pkgutil.walk_packages(pkg.__path__, f"graspsym.{layer}.")
                                              if not m.name.endswith((".cli", ".site", ".slides")))
        body = [f"graspsym.{layer}", "=" * (9 + len(layer)), ""]
        body += [f".. automodule:: {mods[0]}", "   :no-members:", ""]     # the layer's docstring; its modules:
        for name in mods[1:]:
            body += [f".. automodule:: {name}", ""]
        (src / "api" / f"{layer}.rst").write_text("\n".join(body) + "\n", encoding="utf-8")
        pages.append(f"api/{layer}")
    errors = ["graspsym.errors", "===============", "", ".. automodule:: graspsym.errors", ""]
    (src / "api" / "errors.rst").write_text("\n".join(errors), encoding="utf-8")
    index = ["# API reference", "", "The package by layer, each importing only the layers before it.", "",
             "```{toctree}", ":maxdepth: 1", "", "api/errors", *pages, "```", ""]
    (src / "api.md").write_text("\n".join(index), encoding="utf-8")
    return ["api"]


def _mathjax(root: Path) -> Path:
    """MathJax's one-file component from ``site/node_modules`` (``npm ci --prefix site`` installs it)."""
    path = root / "site" / "node_modules" / "mathjax" / "es5" / MATHJAX_FILE
    if not path.is_file():
        raise ToolMissing(f"the site serves MathJax from {path}: run `npm ci --prefix {root / 'site'}` "
                          "(Node.js and the npm registry) or `make site`")
    return path


def _interactive(path: Path, nb) -> dict:
    """Cell index → precomputed frames HTML of each slider cell (the notebook run with
    ``GRASPSYM_EXPLORE=frames``, in its own folder); empty when it has none."""
    wanted = [k for k, c in enumerate(nb.cells) if c.cell_type == "code" and "interactive" in _tags(c)]
    if not wanted:
        return {}
    import os
    from nbclient import NotebookClient
    run = copy.deepcopy(nb)
    for c in run.cells:
        if c.cell_type == "code" and "explore(" not in c.source and c.metadata.get("graspsym"):
            c.source = ""                       # exercise checks: nothing to compute for the frames
    old = os.environ.get("GRASPSYM_EXPLORE")
    os.environ["GRASPSYM_EXPLORE"] = "frames"
    try:
        NotebookClient(run, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}},
                       allow_errors=False).execute()
    finally:
        if old is None:
            os.environ.pop("GRASPSYM_EXPLORE", None)
        else:
            os.environ["GRASPSYM_EXPLORE"] = old
    out = {}
    for k in wanted:
        html = [o["data"]["text/html"] for o in run.cells[k].get("outputs", []) if "text/html" in o.get("data", {})]
        if html:
            out[k] = html[-1]
    return out


def _landing(title: str, lectures: list, variant: str) -> str:
    edition = "instructor's edition: worked solutions folded under each exercise" if variant == "instructor" \
        else "student's edition"
    lines = [f"# {title}", "", f"*Lecture notes with exact symbolic derivations ({edition}).*", "",
             "Notation and sign conventions follow Prattichizzo & Trinkle, *Grasping*, Springer Handbook "
             "of Robotics (see [Conventions](conventions)).", "", "## Outline", ""]
    for name, head, summary in lectures:
        lines += [f"**[{head}](lectures/{name})**", "", summary, ""]
    lines += ["```{toctree}", ":hidden:", ":caption: Lectures", "", *[f"lectures/{n}" for n, _h, _s in lectures],
              "```", "", "```{toctree}", ":hidden:", ":caption: Reference", "", "conventions", "benchmarks", "api",
              "```", ""]
    return "\n".join(lines)


def _source(root: Path, src: Path, variant: str, notebooks, stream) -> list:
    """Write the Sphinx source of the site into ``src``: conf, landing page, lectures, reference pages."""
    import nbformat
    from .lectures import COURSE_TITLE
    (src / "lectures").mkdir(parents=True)
    (src / "api").mkdir()
    (src / "_static" / "mathjax").mkdir(parents=True)
    shutil.copy(_mathjax(root), src / "_static" / "mathjax" / MATHJAX_FILE)
    (src / "_static" / "graspsym.css").write_text(_CSS, encoding="utf-8")
    (src / "_static" / "favicon.svg").write_text(_FAVICON, encoding="utf-8")
    (src / "conf.py").write_text(_CONF.format(title=COURSE_TITLE, mathjax=f"mathjax/{MATHJAX_FILE}"), encoding="utf-8")
    lectures = []
    for path in notebooks:
        nb = nbformat.read(path, as_version=4)
        frames = _interactive(path, nb)
        nbformat.write(web_notebook(nb, variant, frames), src / "lectures" / path.name)
        lectures.append((path.stem, _title(nb, path.stem), _summary(nb)))
        print(f"page {path.stem}" + (f" ({len(frames)} slider figure)" if frames else ""), file=stream)
    conventions = (root / "CONVENTIONS.md").read_text(encoding="utf-8")
    (src / "conventions.md").write_text(conventions, encoding="utf-8")
    bench = (root / "benchmarks" / "README.md").read_text(encoding="utf-8")
    (src / "benchmarks.md").write_text(bench, encoding="utf-8")
    history = root / "benchmarks" / "results" / "HISTORY.md"
    if history.is_file():                   # the benchmarks page links to its history
        (src / "results").mkdir()
        text = history.read_text(encoding="utf-8").replace("](../README.md)", "](../benchmarks.md)")
        (src / "results" / "HISTORY.md").write_text(text, encoding="utf-8")
    _api_pages(src)
    (src / "index.md").write_text(_landing(COURSE_TITLE, lectures, variant), encoding="utf-8")
    return lectures


def build_site(root=".", out=None, variant: str = "student", notebooks=None, stream=sys.stdout) -> Path:
    """Build the course website into ``out`` (default ``ROOT/site/_build/VARIANT``); returns its folder.

    ``notebooks``: names or paths of lecture notebooks (default: every ``notebooks/NN_*.ipynb``).
    Needs the ``site`` extra (Sphinx, myst-nb, furo, sphinx-design), pdftocairo and MathJax in
    ``site/node_modules`` (``make site`` sees to all three)."""
    if variant not in VARIANTS:
        raise InputError(f"variant: expected one of {VARIANTS}, got {variant!r}")
    root = Path(root).resolve()
    out = Path(out).resolve() if out else root / "site" / "_build" / variant
    paths = _notebooks(root, notebooks)
    try:
        from sphinx.cmd.build import build_main
    except ImportError as exc:
        raise ToolMissing("the site needs Sphinx and myst-nb: pip install 'graspsym[site]'") from exc
    with tempfile.TemporaryDirectory(prefix="graspsym-site-") as tmp:
        src = Path(tmp) / "src"
        _source(root, src, variant, paths, stream)
        if out.exists():
            shutil.rmtree(out)
        code = build_main(["-b", "html", "-q", "-j", "1", str(src), str(out)])
    if code != 0:
        raise InputError(f"the site did not build (sphinx-build exit {code}); its messages are above")
    print(f"site ({variant}) in {out}", file=stream)
    return out


def _notebooks(root: Path, notebooks) -> list:
    nb_dir = root / "notebooks"
    if notebooks is None:
        found = sorted(p for p in nb_dir.glob("*.ipynb") if re.match(r"\d\d_", p.name))
        if not found:
            raise InputError(f"notebooks: expected lecture notebooks NN_name.ipynb in {nb_dir}, found none")
        return found
    out = []
    for name in notebooks:
        p = Path(name)
        cand = [p, nb_dir / p, nb_dir / f"{p}.ipynb"]
        hit = next((c for c in cand if c.suffix == ".ipynb" and c.is_file()), None)
        if hit is None:
            raise InputError(f"notebooks: no notebook {name!r} in {nb_dir}")
        out.append(hit.resolve())
    return sorted(set(out))
