"""Build lecture PDFs from the notebooks: nbconvert (LaTeX) + XeLaTeX via latexmk.

nbconvert, nbformat and nbclient come with the ``pdf`` extra and are imported
where they are used, so that ``import graspsym`` works without them.

``build(...)`` converts each notebook with the project's template
(``lectures/template/graspsym.tex.j2``), runs ``latexmk -xelatex`` and reports one
line per notebook; the checks of a built sheet are :mod:`.pdfcheck` (the PDF as a
document: pages, key results, fonts, the LaTeX log) and :mod:`.pagecheck` (what a
student sees: raw Python output, code lines too wide, figure text too small,
unmarked instructor pages, too few exercises ...), re-exported here.  Each notebook gives two handouts:
the student sheet (an exercise cell becomes its question's answer line) and the
instructor sheet (the worked solution from :mod:`graspsym.teaching.exercise_book`).
The command line is ``graspsym lectures`` (see :mod:`graspsym.teaching.cli`).

Cell tags the build honours: ``setup``, ``interactive``, ``remove-cell`` (the cell
is left out), ``hide-input``/``remove-input`` (the code is left out, its output
kept), ``remove-output``; a first code cell that imports the notebook setup is
left out even without its ``setup`` tag.
"""
from __future__ import annotations

import copy
import re
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import InputError, ToolMissing
from .pagecheck import (CHECKS, CODE_WIDTH, COURSE_NAME, INSTRUCTOR_MARK, KEY_RESULTS, MARGIN_CM,  # noqa: F401
                        MIN_EXERCISES, MIN_FIGURE_PT, OVERFULL_PT, Page, Problem, Sheet, _hidden_source,
                        _is_setup_cell, _read_pages, _tags, answer_leaks, check_pdf, check_result, check_sheet,
                        exercise_problems)
from .pdfcheck import _heading_problems, _latex_errors, _layout_problems, _markup_problems, _pages  # noqa: F401
from . import pagecheck  # noqa: F401  (the checks by name: lectures.check_figure_text is pagecheck's)

__all__ = ["build", "check_pdf", "check_sheet", "check_result", "missing_tools", "answer_block", "LectureResult",
           "Sheet", "Problem", "CHECKS", "KEY_RESULTS", "COURSE_NAME", "VARIANTS", "OVERFULL_PT", "CODE_WIDTH",
           "MIN_FIGURE_PT", "INSTRUCTOR_MARK"]

#: the combined course's title page
COURSE_TITLE = "Kinematic Models of Grasping"
DEFAULT_COURSE = "Kinematic Models of Grasping"
#: handout variants: the student sheet (answer lines) and the instructor sheet (worked solutions)
VARIANTS = ("student", "instructor")
TOOLS = {"xelatex": "texlive-xetex", "latexmk": "latexmk", "pandoc": "pandoc",
         "pdftotext": "poppler-utils", "pdffonts": "poppler-utils", "pdfinfo": "poppler-utils"}
DEBIAN_PACKAGES = ["texlive-xetex", "texlive-fonts-recommended", "texlive-plain-generic", "texlive-latex-extra",
                   "latexmk", "pandoc", "poppler-utils", "lmodern", "fonts-lmodern", "fonts-dejavu-core",
                   "fonts-texgyre", "fonts-texgyre-math"]
#: cell tags the PDF build honours (Jupyter Book's names; on paper "hide" is "remove")
REMOVE_CELL_TAGS = frozenset({"setup", "interactive", "remove-cell", "hide-cell"})
REMOVE_INPUT_TAGS = frozenset({"remove-input", "hide-input"})
REMOVE_OUTPUT_TAGS = frozenset({"remove-output", "hide-output"})


@dataclass
class LectureResult:
    name: str
    pdf: Path | None
    seconds: float
    ok: bool
    message: str = ""
    pages: int = 0
    problems: list = field(default_factory=list)
    sheet: "Sheet | None" = None


def missing_tools() -> list:
    """Command-line tools the PDF build needs that are not on PATH."""
    return [t for t in TOOLS if shutil.which(t) is None]


def install_hint(missing) -> str:
    pkgs = sorted({TOOLS[t] for t in missing} | set(DEBIAN_PACKAGES))
    return ("missing " + ", ".join(missing) + ". On Debian/Ubuntu: sudo apt-get install -y --no-install-recommends "
            + " ".join(pkgs))


def _number(stem: str) -> str:
    """The lecture number of a notebook ``NN_name`` ("5" for ``05_grasp_examples``), or ""."""
    m = re.match(r"(\d+)_", stem)
    return str(int(m.group(1))) if m else ""


def _edition(variant: str) -> str:
    # both lines have the same height: the two sheets paginate alike
    return ("Instructor edition — with worked solutions" if variant == "instructor"
            else "Student sheet — answer in the spaces provided")


def _meta(nb, path: Path, combined: bool, paper: str, variant: str = "student", parts=()) -> dict:
    """What the template prints about a handout (title block, running heads, PDF metadata)."""
    meta = nb.metadata.get("graspsym", {})
    sheet = "instructor sheet, with solutions" if variant == "instructor" else "student sheet"
    common = {"paper": paper, "combined": combined, "variant": variant, "margin_cm": MARGIN_CM,
              "mark": INSTRUCTOR_MARK, "edition": _edition(variant)}
    if combined:
        lectures = sum(int(p["count"]) for p in parts)
        return dict(common, title=COURSE_TITLE, short=COURSE_TITLE, course=COURSE_TITLE, parts=list(parts),
                    subtitle=f"A course in {lectures} lectures", kicker="", lecture_date="",
                    pdftitle=COURSE_TITLE + ": the course", pdfauthor=meta.get("author", COURSE_TITLE),
                    pdfsubject=f"{COURSE_TITLE}: the course in {lectures} lectures, {sheet}",
                    pdfkeywords="grasping; kinematics; contact models; grasp analysis")
    title = meta.get("title") or path.stem.replace("_", " ")
    number = _number(path.stem)
    course = meta.get("course", DEFAULT_COURSE)
    short = (f"{number} · " if number else "") + title
    return dict(common, title=title, short=short if len(short) < 60 else short[:57] + "…", course=course,
                subtitle="", kicker=f"Lecture {number}" if number else "Lecture", parts=[],
                # the seed's lectures carry their date; the later ones say what they build on
                lecture_date=("lecture of " + meta["date"]) if meta.get("date") else meta.get("note", ""),
                pdftitle=(f"Lecture {number}: " if number else "") + title, pdfauthor=meta.get("author", course),
                pdfsubject=f"{course}" + (f", lecture {number}" if number else "") + f": {sheet}",
                pdfkeywords="grasping; kinematics; " + sheet)


def _parts(loaded) -> list:
    """The combined course's parts for its title page: runs of lectures with the same course and date."""
    parts = []
    for path, nb in loaded:
        meta = nb.metadata.get("graspsym", {})
        course = meta.get("course", DEFAULT_COURSE)
        note = ("lecture of " + meta["date"]) if meta.get("date") else meta.get("note", "")
        number = _number(path.stem) or path.stem
        if parts and parts[-1]["course"] == course and parts[-1]["note"] == note:
            parts[-1]["last"], parts[-1]["count"] = number, parts[-1]["count"] + 1
        else:
            parts.append({"course": course, "note": note, "first": number, "last": number, "count": 1})
    for p in parts:
        p["lectures"] = (f"Lectures {p['first']}–{p['last']}" if p["count"] > 1 else f"Lecture {p['first']}")
    return parts


def _exercise_cell(cell, variant: str):
    """An exercise's cell as the sheet prints it: its question (``graspsym.question``: the text from the book,
    whatever the stored output), or its check cell (``graspsym.exercise``) as the student's answer line or the
    instructor's worked solution; ``graspsym.seed``: a student's variant."""
    import nbformat
    from .book.sheets import Question, get, seed_of
    meta = cell.metadata.get("graspsym", {})
    keep = {"graspsym": dict(meta)}          # the checks still know which cells were the exercise's
    if meta.get("question"):
        return nbformat.v4.new_markdown_cell(Question(meta["question"], meta.get("seed")).markdown(), metadata=keep)
    if variant not in ("student", "instructor"):
        raise InputError(f"variant: expected 'student' or 'instructor', got {variant!r}")
    solution = get(meta["exercise"]).solution(seed_of(meta.get("seed")))
    return nbformat.v4.new_markdown_cell(answer_block(solution), metadata=keep)


def _is_exercise(cell) -> bool:
    meta = cell.get("metadata", {}).get("graspsym", {})
    return bool(meta.get("exercise") or meta.get("question"))


def answer_block(solution_markdown: str) -> str:
    """Markdown for an exercise's answer space holding its worked solution (for both sheets).

    The template sets the solution in a box; the instructor sheet prints it, the student
    sheet prints ruled answer lines of the same height in its place (the solution itself
    does not reach the student's PDF), so that both sheets paginate alike.

    >>> print(answer_block("$F = 2$"))
    \\gsAnswerBegin
    <BLANKLINE>
    $F = 2$
    <BLANKLINE>
    \\gsAnswerEnd
    """
    return "\\gsAnswerBegin\n\n" + solution_markdown.strip() + "\n\n\\gsAnswerEnd"


def _prepare(nb, strip_title: bool, variant: str = "student", lecture: str = ""):
    """Apply the cell tags (REMOVE_*_TAGS), drop a first code cell that is the setup import,
    turn exercises into the variant's form; the first H1 becomes the title block (single notebooks).
    Each cell keeps where it came from (``metadata.gs_src = "lecture/index"``) for the checks."""
    nb = copy.deepcopy(nb)
    for k, c in enumerate(nb.cells):
        c.setdefault("metadata", {})["gs_src"] = f"{lecture}/{k}"
    first_code = next((c for c in nb.cells if c.cell_type == "code"), None)
    nb.cells = [c for c in nb.cells if not REMOVE_CELL_TAGS & _tags(c)
                and not (c is first_code and _is_setup_cell(c))]
    nb.cells = [_exercise_cell(c, variant) if _is_exercise(c) else c for c in nb.cells]
    for c in nb.cells:
        if c.cell_type == "code" and REMOVE_INPUT_TAGS & _tags(c):
            c.metadata["transient"] = {"remove_source": True}      # nbconvert's mark: output kept
        if c.cell_type == "code" and REMOVE_OUTPUT_TAGS & _tags(c):
            c.outputs = []
    nb.cells = [c for c in nb.cells if not (c.cell_type == "code" and _hidden_source(c) and not c.outputs)]
    if strip_title:
        for c in nb.cells:
            if c.cell_type == "markdown":
                lines = c.source.split("\n")
                if lines and lines[0].startswith("# "):
                    c.source = "\n".join(lines[1:]).lstrip("\n")
                break
    for c in nb.cells:                       # LaTeX numbers the sections: drop "3 · " from titles
        if c.cell_type == "markdown":
            c.source = re.sub(r"^# \d+ · ", "# ", c.source, flags=re.M)
    for c in nb.cells:                       # H2.. become the numbered sections of a handout
        if c.cell_type == "markdown" and strip_title:
            c.source = re.sub(r"^(#+) ", lambda m: m.group(1)[1:] + " " if len(m.group(1)) > 1 else "# ", c.source, flags=re.M)
    return nb


def _unique_labels(tex: str) -> str:
    """Number repeated ``\\label``/``\\hypertarget`` names (every lecture has its "Exercises" section)."""
    seen = {}

    def rename(m):
        kind, name = m.group(1), m.group(2)
        n = seen[(kind, name)] = seen.get((kind, name), 0) + 1
        return m.group(0) if n == 1 else "\\%s{%s-%d}" % (kind, name, n)

    return re.sub(r"\\(label|hypertarget)\{([^}]*)\}", rename, tex)


def _balanced(tex: str, k: int) -> int:
    """The index just past the ``{...}`` group that opens at ``tex[k]``."""
    depth = 0
    for j in range(k, len(tex)):
        if tex[j] == "{" and tex[j - 1] != "\\":
            depth += 1
        elif tex[j] == "}" and tex[j - 1] != "\\":
            depth -= 1
            if depth == 0:
                return j + 1
    raise InputError(f"tex: a {{...}} group opened at character {k} is never closed")


#: a table longer than this many rows may still run over pages (a longtable)
TABLE_MAX_ROWS = 40


def _tables_on_one_page(tex: str) -> str:
    """Pandoc's tables (``longtable``, which breaks across pages) become ``tabular`` tables kept on one page,
    and with the line that leads into them: the first head is kept, the repeated head and foot dropped,
    the last foot moved to the end."""
    out, pos = [], 0
    while True:
        k = tex.find("\\begin{longtable}", pos)
        if k < 0:
            return "".join(out) + tex[pos:]
        j = k + len("\\begin{longtable}")
        if tex.startswith("[", j):
            j = tex.index("]", j) + 1
        spec_end = _balanced(tex, j)
        spec = tex[j + 1:spec_end - 1]
        end = tex.index("\\end{longtable}", spec_end)
        parts = re.split(r"\\(endfirsthead|endhead|endfoot|endlastfoot)\b", tex[spec_end:end])
        body, segments = parts[-1], dict(zip(parts[1::2], parts[0::2]))
        head = segments.get("endfirsthead", segments.get("endhead", ""))
        captions = re.findall(r"\\caption\{(.*?)\}\\tabularnewline", head)
        head = re.sub(r"\\caption\{.*?\}\\tabularnewline", "", head)
        if body.count("\\\\") > TABLE_MAX_ROWS:
            out.append(tex[pos:end])
            pos = end
            continue
        caption = "".join("\\par{\\small %s}\\par\n" % c for c in captions)
        out.append(tex[pos:k] + "\\nopagebreak\\begin{center}\n" + caption + "\\begin{tabular}{%s}" % spec
                   + head + body + segments.get("endlastfoot", "") + "\\end{tabular}\n\\end{center}")
        pos = end + len("\\end{longtable}")


#: lines of the page a heading needs below it, else it starts the next page
HEADING_NEEDS = {"section": 7, "subsection": 6, "subsubsection": 5}


def _keep_headings(tex: str) -> str:
    """A heading never ends a page: each asks for room for a few lines below it (needspace)."""
    return re.sub(r"(\\hypertarget\{[^{}]*\}\{%?\s*)?\\(section|subsection|subsubsection)(?=\*?\{)",
                  lambda m: "\\Needspace{%d\\baselineskip}" % HEADING_NEEDS[m.group(2)] + m.group(0), tex)


def _exporter(template_dir: Path, show_code: bool):
    from nbconvert import LatexExporter
    from traitlets.config import Config
    cfg = Config()
    cfg.LatexExporter.extra_template_paths = [str(template_dir)]
    cfg.LatexExporter.template_name = "latex"
    cfg.LatexExporter.template_file = "graspsym.tex.j2"
    cfg.TemplateExporter.exclude_input_prompt = True
    cfg.TemplateExporter.exclude_output_prompt = True
    cfg.TemplateExporter.exclude_input = not show_code
    # a cell that only formats a table or draws a figure shows its output, not its code (Jupyter Book's tags)
    cfg.TagRemovePreprocessor.remove_input_tags = ("hide-input", "remove-input")
    cfg.TagRemovePreprocessor.enabled = True
    return LatexExporter(config=cfg)


#: Markdown or LaTeX that reached the page as text instead of being typeset (as it reads in the .tex)


def _compile(tex: str, resources: dict, name: str, build_dir: Path) -> tuple:
    work = build_dir / name
    if work.exists():
        shutil.rmtree(work)
    work.mkdir(parents=True)
    (work / f"{name}.tex").write_text(tex, encoding="utf-8")
    for fname, data in resources.get("outputs", {}).items():
        (work / fname).write_bytes(data)
    cmd = ["latexmk", "-xelatex", "-interaction=nonstopmode", "-halt-on-error", "-file-line-error", f"{name}.tex"]
    proc = subprocess.run(cmd, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    log_path = work / f"{name}.log"
    log = log_path.read_text(encoding="utf-8", errors="replace") if log_path.exists() else proc.stdout
    pdf = work / f"{name}.pdf"
    return (pdf if proc.returncode == 0 and pdf.exists() else None), log


def build(notebooks=None, root=".", out=None, paper: str = "a4", show_code: bool = True, execute: bool = False,
          combined: bool = True, stream=sys.stdout, variants=VARIANTS) -> list:
    """Build PDFs; returns a list of :class:`LectureResult` (per variant, the combined course last).

    ``variants``: ``"student"`` (``NAME.pdf``: exercise cells become answer lines) and/or
    ``"instructor"`` (``NAME_instructor.pdf``: exercise cells become worked solutions).
    """
    import nbformat
    root = Path(root)
    nb_dir = root / "notebooks"
    out = Path(out) if out else root / "lectures"
    template_dir = root / "lectures" / "template"
    if not (template_dir / "graspsym.tex.j2").exists():
        raise FileNotFoundError(f"root: no lecture template at {template_dir}/graspsym.tex.j2 "
                                "(run from the graspsym repository root or pass --root)")
    if paper not in ("a4", "letter"):
        raise InputError(f"paper: expected 'a4' or 'letter', got {paper!r}")
    bad = [v for v in variants if v not in VARIANTS]
    if bad or not variants:
        raise InputError(f"variants: expected some of {VARIANTS}, got {list(variants)}")
    paths = sorted(nb_dir.glob("[0-9]*.ipynb")) if not notebooks else [_resolve(nb_dir, n) for n in notebooks]
    missing = missing_tools()
    if missing:
        raise ToolMissing(install_hint(missing))
    out.mkdir(parents=True, exist_ok=True)
    exporter = _exporter(template_dir, show_code)
    t_all = time.time()
    loaded = []
    for path in paths:
        nb = nbformat.read(path, as_version=4)
        if execute:
            from nbclient import NotebookClient
            NotebookClient(nb, timeout=600, kernel_name="python3", record_timing=False,
                           resources={"metadata": {"path": str(nb_dir)}}).execute()
        loaded.append((path, nb))
    results = []
    for variant in variants:
        results += _build_variant(exporter, loaded, out, paper, combined, variant, stream)
    good = sum(r.ok for r in results)
    print(f"{good}/{len(results)} PDFs built in {time.time() - t_all:.1f}s into {out}/", file=stream)
    return results


def _unique_ids(cells) -> None:
    """Cell ids made unique in the course (two lectures may carry the same id; nbformat warns of a duplicate)."""
    seen = set()
    for k, cell in enumerate(cells):
        cid = cell.get("id")
        if cid is None:
            continue
        if cid in seen:
            cid = cell["id"] = f"{cid[:50]}-c{k}"
        seen.add(cid)


def _lecture_start(stem: str):
    """A raw LaTeX cell that opens a lecture: its page is recorded (the checks), and in the course it starts a page."""
    import nbformat
    return nbformat.v4.new_raw_cell("\\gslecture{%s}" % stem, metadata={"raw_mimetype": "text/latex"})


def _as_printed(nb, exporter):
    """The notebook as the exporter prints it: with ``--hide-code`` no code cell shows its source."""
    if exporter.exclude_input:
        for c in nb.cells:
            if c.cell_type == "code":
                c.metadata["transient"] = {"remove_source": True}
    return nb


def _build_variant(exporter, loaded, out: Path, paper: str, combined: bool, variant: str, stream) -> list:
    import nbformat
    suffix = "" if variant == "student" else f"_{variant}"
    build_dir = out / "build"
    results = []
    for path, nb in loaded:
        t = time.time()
        prepared = _as_printed(_prepare(nb, True, variant, path.stem), exporter)
        prepared.cells.insert(0, _lecture_start(path.stem))
        res = _one(exporter, prepared, path, path.stem + suffix, build_dir, out, paper, combined=False, source=nb,
                   variant=variant, lectures=(path.stem,))
        res.seconds = time.time() - t
        results.append(res)
        _report(res, stream)
    if combined and len(loaded) > 1:
        t = time.time()
        merged = nbformat.v4.new_notebook(metadata=copy.deepcopy(loaded[0][1].metadata))
        merged.metadata["graspsym"] = {k: v for k, v in merged.metadata.get("graspsym", {}).items() if k == "author"}
        for path, nb in loaded:
            merged.cells += [_lecture_start(path.stem)] + _as_printed(_prepare(nb, False, variant, path.stem),
                                                                      exporter).cells
        _unique_ids(merged.cells)
        res = _one(exporter, merged, Path(COURSE_NAME), COURSE_NAME + suffix, build_dir, out, paper, combined=True,
                   source=merged, variant=variant, lectures=tuple(p.stem for p, _ in loaded), parts=_parts(loaded))
        res.seconds = time.time() - t
        results.append(res)
        _report(res, stream)
    return results


def _resolve(nb_dir: Path, name) -> Path:
    p = Path(name)
    for cand in (p, nb_dir / p, nb_dir / f"{p}.ipynb", nb_dir / f"{p.stem}.ipynb"):
        if cand.exists() and cand.suffix == ".ipynb":
            return cand
    matches = sorted(nb_dir.glob(f"*{p.stem}*.ipynb"))
    if len(matches) == 1:
        return matches[0]
    raise FileNotFoundError(f"notebooks: no notebook matches {name!r} in {nb_dir} "
                            f"(have {[q.stem for q in sorted(nb_dir.glob('*.ipynb'))]})")


def _one(exporter, prepared, path, name, build_dir, out, paper, combined, source, variant="student", lectures=(),
         parts=()) -> LectureResult:
    resources = {"graspsym": _meta(source, path, combined, paper, variant, parts), "metadata": {"name": name}}
    try:
        tex, res = exporter.from_notebook_node(prepared, resources=resources)
        tex = _keep_headings(_tables_on_one_page(_unique_labels(tex)))
    except Exception as exc:      # nbconvert/pandoc failure: say which notebook
        return LectureResult(name, None, 0.0, False, f"nbconvert failed: {exc}")
    pdf, log = _compile(tex, res, name, build_dir)
    if pdf is None:
        return LectureResult(name, None, 0.0, False, "LaTeX failed:\n    " + "\n    ".join(_latex_errors(log) or log.splitlines()[-15:]))
    target = out / f"{name}.pdf"
    shutil.copyfile(pdf, target)
    problems = _latex_errors(log)
    sheet = Sheet(name, variant, target, prepared, tuple(lectures), build_dir / name / f"{name}.aux")
    return LectureResult(name, target, 0.0, not problems, "; ".join(problems), _pages(target), problems, sheet)


def _report(res: LectureResult, stream):
    status = "ok  " if res.ok else "FAIL"
    where = f"{res.pdf} ({res.pages} pages)" if res.pdf else ""
    print(f"{status} {res.name:<36} {res.seconds:6.1f}s  {where}", file=stream)
    if not res.ok:
        print(f"     in notebook {res.name}: {res.message}", file=stream)


def __getattr__(name):
    """The page checks' other names (``check_raw_output`` ...) live in :mod:`.pagecheck`."""
    try:
        return getattr(pagecheck, name)
    except AttributeError:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None
