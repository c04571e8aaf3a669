"""Checks of a built lecture PDF, page by page, as a student sees it.

:func:`check_sheet` runs :data:`CHECKS` over what a student sees (raw Python output, code lines wider
than :data:`CODE_WIDTH`, figure text under :data:`MIN_FIGURE_PT` at print size, unmarked instructor
pages, setup cells, metadata, the exercises of :mod:`.exercisecheck`: too few, or an answer on the
student sheet, and code in the prose, :mod:`.prosecheck`), each :class:`Problem` naming the lecture,
the page and the text.  The pages are read with pdfminer.six (the ``pdf`` extra).  :func:`check_result` adds :func:`.pdfcheck.check_pdf` for one
built sheet of :func:`graspsym.teaching.lectures.build`.
"""
from __future__ import annotations

import math
import re
import subprocess
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

from typing import TYPE_CHECKING

from ..errors import ToolMissing
from .exercisecheck import MIN_EXERCISES, answer_leaks, exercise_problems  # noqa: F401  (re-exported)
from .pdfcheck import KEY_RESULTS, OVERFULL_PT, check_pdf  # noqa: F401  (re-exported)
from .prosecheck import (ALLOWED_CODE_WORDS, SOFTWARE_NAMES, code_words, prose_of_markdown,  # noqa: F401
                         software_in, text_of_latex)

if TYPE_CHECKING:                      # pragma: no cover
    from .lectures import LectureResult

__all__ = ["check_pdf", "check_sheet", "check_result", "exercise_problems", "answer_leaks", "Problem", "Page",
           "Sheet", "CHECKS", "KEY_RESULTS", "OVERFULL_PT", "CODE_WIDTH", "MIN_FIGURE_PT", "MIN_EXERCISES",
           "MARGIN_CM", "INSTRUCTOR_MARK", "COURSE_NAME", "SOFTWARE_NAMES", "ALLOWED_CODE_WORDS", "code_words"]

COURSE_NAME = "graspsym_course"
#: on every page of an instructor sheet (foot and watermark)
INSTRUCTOR_MARK = "INSTRUCTOR — with solutions"
#: the handouts' margin (cm); the checks find the text's right edge from it
MARGIN_CM = 2.2
#: the longest code line a handout shows (characters; 80 of the code font fit the text width)
CODE_WIDTH = 80
#: the smallest figure text at print size (pt)
MIN_FIGURE_PT = 7.0

def _tags(cell) -> set:
    return set(cell.get("metadata", {}).get("tags", []))


#: what a notebook's setup cell does (``from graspsym.notebook import *``, ``setup()``, ``%matplotlib``)
_SETUP_LINE = re.compile(r"^\s*(%matplotlib\b|from\s+graspsym(\.teaching)?\.notebook\s+import|setup\(\)\s*(#.*)?$)", re.M)


def _is_setup_cell(cell) -> bool:
    """A code cell that imports the notebook setup (whether or not it carries the ``setup`` tag)."""
    return cell.cell_type == "code" and bool(_SETUP_LINE.search(cell.source))


def _hidden_source(cell) -> bool:
    return bool(cell.get("metadata", {}).get("transient", {}).get("remove_source"))


# ---------------------------------------------------------------------------------------------
# What a student sees: checks over a built sheet, each problem with its lecture, page and text
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Problem:
    """One thing wrong on a page: ``lecture`` (notebook stem), ``page`` (1-based, None: the whole PDF), ``what``, ``text``."""
    lecture: str
    page: int | None
    what: str
    text: str = ""

    def __str__(self) -> str:
        where = self.lecture + (f" p. {self.page}" if self.page else "")
        return f"{where}: {self.what}" + (f": {self.text}" if self.text else "")


@dataclass
class Page:
    """A page's text as the checks read it (pdfminer): ``lines`` of body text (code in the monospace font
    left out), ``code`` lines in the monospace font, ``figure_chars`` (text, print size in pt) inside
    embedded figures, ``overflow``: monospace text past the right margin."""
    number: int
    lines: list
    code: list
    figure_chars: list
    overflow: list


@dataclass
class Sheet:
    """A built handout: its PDF, the prepared notebook it was made from and its LaTeX ``aux`` (cell pages)."""
    name: str
    variant: str
    pdf: Path
    notebook: object
    lectures: tuple
    aux: Path

    @cached_property
    def marks(self) -> dict:
        """``"lecture/cell" -> page`` for every code cell and lecture start, from the LaTeX run."""
        text = self.aux.read_text(encoding="utf-8", errors="replace") if self.aux.exists() else ""
        return {m.group(1): int(m.group(2)) for m in re.finditer(r"\\gsmarkpage\{([^{}]*)\}\{(\d+)\}", text)}

    def page_of(self, cell) -> int | None:
        return self.marks.get(cell.get("metadata", {}).get("gs_src", ""))

    def lecture_of(self, cell) -> str:
        src = cell.get("metadata", {}).get("gs_src", "")
        return src.split("/")[0] if src else self.lecture_at(None)

    def lecture_at(self, page: int | None) -> str:
        """The lecture a page belongs to (in the course: the last lecture started on or before it)."""
        starts = sorted((p, k.split("/")[0]) for k, p in self.marks.items() if k.endswith("/start"))
        here = [lec for p, lec in starts if page is not None and p <= page]
        return here[-1] if here else (self.lectures[0] if self.lectures else self.name)

    @cached_property
    def page_texts(self) -> list:
        """Every page's full text (pdftotext), marks and watermark included."""
        text = subprocess.run(["pdftotext", str(self.pdf), "-"], stdout=subprocess.PIPE, text=True).stdout
        pages = text.split("\f")
        return pages[:-1] if pages and not pages[-1].strip() else pages

    @cached_property
    def pages(self) -> list:
        return _read_pages(self.pdf)


def _read_pages(pdf: Path) -> list:
    """Every page's text, code, figure text sizes and overflow (pdfminer.six, from the ``pdf`` extra)."""
    try:
        from pdfminer.converter import PDFPageAggregator
        from pdfminer.layout import LAParams, LTChar, LTFigure, LTTextLine
        from pdfminer.pdfinterp import PDFPageInterpreter, PDFResourceManager
        from pdfminer.pdfpage import PDFPage
    except ImportError as exc:          # pragma: no cover - the pdf extra brings it
        raise ToolMissing("the page checks need pdfminer.six (pip install 'graspsym[pdf]')") from exc

    class Aggregator(PDFPageAggregator):
        """Records each character's size as printed: font size times the text matrix's vertical scale
        (the figure's scaling by the page included)."""

        def render_char(self, matrix, font, fontsize, scaling, rise, cid, ncs, graphicstate):
            adv = super().render_char(matrix, font, fontsize, scaling, rise, cid, ncs, graphicstate)
            self.cur_item._objs[-1].print_size = fontsize * math.hypot(matrix[2], matrix[3])
            return adv

    def chars(obj):
        if isinstance(obj, LTChar):
            yield obj
        elif hasattr(obj, "__iter__"):
            for child in obj:
                yield from chars(child)

    def lines(obj):
        if isinstance(obj, LTTextLine):
            yield obj
        elif hasattr(obj, "__iter__") and not isinstance(obj, LTFigure):
            for child in obj:
                yield from lines(child)

    out = []
    rsrc = PDFResourceManager()
    device = Aggregator(rsrc, laparams=LAParams())
    interpreter = PDFPageInterpreter(rsrc, device)
    right_margin = MARGIN_CM / 2.54 * 72
    with open(pdf, "rb") as f:
        for number, page in enumerate(PDFPage.get_pages(f), start=1):
            interpreter.process_page(page)
            layout = device.get_result()
            right = layout.x1 - right_margin
            body, code, overflow = [], [], []
            for line in lines(layout):
                prose, mono = [], []
                for item in line:
                    is_mono = isinstance(item, LTChar) and "Mono" in item.fontname
                    text = item.get_text()
                    (mono if is_mono else prose).append(text)
                    (prose if is_mono else mono).append(" ")
                    if is_mono and item.x1 > right + 1.0 and text.strip():
                        overflow.append(line.get_text().strip())
                body.append(re.sub(r" {2,}", " ", "".join(prose)).strip())
                code.append(re.sub(r" {2,}", " ", "".join(mono)).strip())
            figure = [(c.get_text(), c.print_size) for obj in layout if isinstance(obj, LTFigure)
                      for c in chars(obj)]
            out.append(Page(number, [t for t in body if t], [t for t in code if t], figure,
                            list(dict.fromkeys(overflow))))
    return out


def _short(text: str, n: int = 90) -> str:
    text = re.sub(r"\s+", " ", text).strip()
    return text if len(text) <= n else text[:n - 1] + "…"


def _visible_code(sheet: Sheet):
    """The code cells whose source is printed."""
    return [c for c in sheet.notebook.cells if c.cell_type == "code" and not _hidden_source(c)]


_PY_ARITHMETIC = (re.compile(r"\bsqrt\(|\w ?\*\* ?\w|\w\*\w|\bpi\b|\boo\b"), "Python arithmetic")
_PY_SET_OF_TUPLES = (re.compile(r"(?<!span)\{\s*\("), "a Python set of tuples {(…)}")   # span{(1, 0)} is maths
_PY_EXCEPTION = (re.compile(r"Traceback \(most recent call last\)|\b[A-Z]\w*(Error|Exception|Warning): "),
                 "exception text")
#: raw Python in plain-text output (print, repr), line by line: the first that matches names it
_RAW_PLAIN = [
    _PY_EXCEPTION,
    (re.compile(r"\b(True|False|None)\b"), "Python True/False/None"),
    (re.compile(r"^\s*(Matrix|ImmutableMatrix|FiniteSet|Interval|Tuple)\(|<[\w.]+( object)? at 0x"), "a Python repr"),
    _PY_SET_OF_TUPLES,
    (re.compile(r"\[[^\[\]]*,[^\[\]]*\]"), "a Python list"),
    (re.compile(r"^\s*\(.*,.*\)\s*$"), "a Python tuple"),
    (re.compile(r"^\s*\{.*\}\s*$"), "a Python set or dict"),
    _PY_ARITHMETIC,
]
#: raw Python in the typeset text (body font, outside code and figures), where mathematics also lives:
#: an interval [0, 2π] or a point (1, 2) in a sentence is fine, a list of three or a bare tuple line is not
_RAW_TEXT = [
    _PY_EXCEPTION,
    (re.compile(r"[=:]\s*(True|False|None)\b|^\s*(True|False|None)\s*$"), "Python True/False/None"),
    _PY_SET_OF_TUPLES,
    (re.compile(r"\[[^\[\]]*,[^\[\]]*,[^\[\]]*\]"), "a Python list [a, b, c]"),
    (re.compile(r"^\s*\([^()]*,[^()]*\)\s*$"), "a tuple as a line of its own"),
    _PY_ARITHMETIC,
]
#: a cell that catches an exception and prints it: its message reaches the page as monospace text
_PRINTED_EXCEPTION = re.compile(r"except\b[^\n:]*\bas\s+(\w+)\s*:(?:.|\n)*?\b(print|display)\(\s*\1\s*\)")


def _raw_latex(latex: str) -> str:
    """What is raw about a SymPy LaTeX output ("" if nothing): a bare container or a bare boolean."""
    body = re.sub(r"^\s*\$+\s*(\\displaystyle)?\s*|\s*\$+\s*$", "", latex.strip())
    if re.fullmatch(r"\\(text|mathtt)\{\\?(True|False|None)\}", body):
        return "Python True/False/None printed"
    m = re.match(r"\\left(\(|\[|\\\{)", body)
    closing = {"(": r"\right)", "[": r"\right]", "\\{": r"\right\}"}
    if m and body.endswith(closing[m.group(1)]) and ", \\ " in body:
        return {"(": "a SymPy tuple printed", "[": "a SymPy list printed", "\\{": "a SymPy set printed"}[m.group(1)]
    return ""


def _shown_output(out) -> tuple:
    """(kind, text) of what the LaTeX build prints for an output: "latex", "figure", "markdown" or "plain"."""
    data = out.get("data", {})
    for kind, key in (("latex", "text/latex"), ("figure", "application/pdf"), ("figure", "image/png"),
                      ("figure", "image/jpeg"), ("figure", "image/svg+xml"), ("markdown", "text/markdown"),
                      ("plain", "text/plain")):
        if key in data:
            text = data[key]
            return kind, "".join(text) if isinstance(text, list) else text
    return "plain", ""


def check_raw_output(sheet: Sheet) -> list:
    """Outputs that print raw Python: exceptions (raised, or caught and printed), stderr, and tuples,
    lists, sets, booleans, reprs or Python arithmetic as output."""
    out = []
    for cell in sheet.notebook.cells:
        if cell.cell_type != "code":
            continue
        here = (sheet.lecture_of(cell), sheet.page_of(cell))
        outputs = cell.get("outputs", [])
        if outputs and _PRINTED_EXCEPTION.search(cell.source):
            shown = "".join(_shown_output(o)[1] if o.output_type != "stream" else "".join(o.text) for o in outputs)
            out.append(Problem(*here, "an exception message printed", _short(shown)))
            continue
        for o in outputs:
            if o.output_type == "error":
                out.append(Problem(*here, "exception text printed", _short(f"{o.ename}: {o.evalue}")))
                continue
            if o.output_type == "stream":
                text = "".join(o.text) if isinstance(o.text, list) else o.text
                if o.name == "stderr":
                    out.append(Problem(*here, "error stream printed", _short(text)))
                    continue
                kind = "plain"
            else:
                kind, text = _shown_output(o)
            if kind == "latex":
                what = _raw_latex(text)
                if what:
                    out.append(Problem(*here, what, _short(text)))
            elif kind == "plain":
                for line in text.splitlines():
                    what = next((w for pattern, w in _RAW_PLAIN if pattern.search(line)), None)
                    if what:
                        out.append(Problem(*here, what + " printed", _short(line)))
    return out


def check_raw_text(sheet: Sheet) -> list:
    """Raw Python in the typeset text of the PDF (prose and typeset output; code listings and figures apart).
    A page whose outputs :func:`check_raw_output` already names is not reported again for them."""
    out = []
    named = {p.page for p in check_raw_output(sheet)}
    for page in sheet.pages:
        for line in page.lines:
            what = next((w for pattern, w in _RAW_TEXT if pattern.search(line)), None)
            if what and not (page.number in named and what != _PY_ARITHMETIC[1]):
                out.append(Problem(sheet.lecture_at(page.number), page.number, what + " in the text", _short(line)))
    return out


def check_code_lines(sheet: Sheet) -> list:
    """Code shown is never wrapped: a line over CODE_WIDTH characters, or code past the right margin, fails."""
    out = []
    for cell in _visible_code(sheet):
        for line in cell.source.splitlines():
            if len(line) > CODE_WIDTH:
                out.append(Problem(sheet.lecture_of(cell), sheet.page_of(cell),
                                   f"a code line of {len(line)} characters (at most {CODE_WIDTH})", _short(line)))
    long_lines = [line for c in _visible_code(sheet) for line in c.source.splitlines() if len(line) > CODE_WIDTH]
    for page in sheet.pages:                    # what counting misses: wide characters, plain output
        for text in page.overflow:
            if not any(text[:30] in line for line in long_lines):
                out.append(Problem(sheet.lecture_at(page.number), page.number, "code past the right margin",
                                   _short(text)))
    return out


#: glyphs mathtext stretches to the height of what they enclose (drawn at a smaller size, read at full)
_STRETCHY = set("√()[]{}|‖⟨⟩⌈⌉⌊⌋")


def check_figure_text(sheet: Sheet) -> list:
    """Text inside a figure smaller than MIN_FIGURE_PT at print size (measured in the PDF)."""
    out = []
    for page in sheet.pages:
        small = [(t, size) for t, size in page.figure_chars
                 if size < MIN_FIGURE_PT - 0.05 and t.strip() and t not in _STRETCHY]
        if small:
            least = min(size for _, size in small)
            sample = _short("".join(t for t, _ in small), 60)
            out.append(Problem(sheet.lecture_at(page.number), page.number,
                               f"figure text at {least:.1f} pt (at least {MIN_FIGURE_PT:g} pt at print size; "
                               f"{len(small)} characters)", sample))
    return out


def check_instructor_marks(sheet: Sheet) -> list:
    """Every page of an instructor sheet carries the instructor mark; no student page does."""
    out = []
    word = INSTRUCTOR_MARK.split()[0]
    for number, text in enumerate(sheet.page_texts, start=1):
        marked = word in text
        if sheet.variant == "instructor" and not marked:
            out.append(Problem(sheet.lecture_at(number), number, "an instructor page without the instructor mark",
                               _short(text, 60)))
        elif sheet.variant != "instructor" and marked:
            out.append(Problem(sheet.lecture_at(number), number, "a student page with the instructor mark"))
    return out


def check_setup_cells(sheet: Sheet) -> list:
    """No setup code (``from graspsym.notebook import *``, ``setup()``, ``%matplotlib``) is printed."""
    return [Problem(sheet.lecture_of(c), sheet.page_of(c), "setup code printed (tag the cell 'setup')",
                    _short(c.source)) for c in _visible_code(sheet) if _is_setup_cell(c)]


def check_metadata(sheet: Sheet) -> list:
    """The PDF has a title, an author and a subject (pdfinfo)."""
    info = subprocess.run(["pdfinfo", str(sheet.pdf)], stdout=subprocess.PIPE, text=True).stdout
    return [Problem(sheet.lecture_at(None), None, f"no {key} in the PDF metadata") for key in ("Title", "Author", "Subject")
            if not re.search(rf"^{key}:\s+\S", info, flags=re.M)]


def check_exercises(sheet: Sheet) -> list:
    """A lecture's sheet has at least :data:`MIN_EXERCISES` exercises, each question with its check cell
    (:func:`exercise_problems`), and its student sheet prints no exercise's answer (:func:`answer_leaks`).
    The course and a student's own exercise sheet are made of lecture sheets checked on their own."""
    if len(sheet.lectures) != 1 or not sheet.lectures[0][:2].isdigit() or sheet.name.startswith("exercises"):
        return []
    lecture = sheet.lectures[0]
    out = [Problem(lecture, None, p) for p in exercise_problems(sheet.notebook, lecture)]
    if sheet.variant == "student":
        out += [Problem(lecture, None, p) for p in answer_leaks(sheet.pdf, int(lecture[:2]))]
    return out


def _located(sheet: Sheet, word: str, after: int | None) -> int | None:
    """The page that prints ``word`` (pdftotext), at or after page ``after`` when it is known."""
    texts = sheet.page_texts
    first = after or 1
    for number in list(range(first, len(texts) + 1)) + list(range(1, first)):
        if word in texts[number - 1]:
            return number
    return after


def check_code_in_prose(sheet: Sheet) -> list:
    """Code in the prose of a sheet: software named (:data:`SOFTWARE_NAMES`), snake_case names, ``name=``,
    calls and inline code spans that are Python names, in the Markdown cells, the Markdown and LaTeX
    (``\\text``) outputs and the figures.  Code cells' sources are code and are not read; a student sheet's
    worked solutions (not printed) are left out, an instructor sheet's are read."""
    if sheet.notebook is None:
        return []
    out, seen, page = [], set(), None
    answers = sheet.variant == "instructor"
    for cell in sheet.notebook.cells:
        texts = []
        if cell.cell_type == "markdown":
            texts.append(prose_of_markdown(cell.source, answers))
        elif cell.cell_type == "code":
            page = sheet.page_of(cell) or page
            for o in cell.get("outputs", []):
                kind, text = _shown_output(o) if o.output_type != "stream" else ("plain", "")
                if kind == "markdown":
                    texts.append(prose_of_markdown(text, answers))
                elif kind == "latex":
                    texts.append(text_of_latex(text))
        for text in texts:
            for what, word in code_words(text):
                where = page if cell.cell_type == "code" else _located(sheet, word.rstrip("=("), page)
                key = (what, word, where)
                if key not in seen:
                    seen.add(key)
                    out.append(Problem(sheet.lecture_of(cell), where, f"{what} in the prose", word))
    for p in sheet.pages:
        text = "".join(t for t, _ in p.figure_chars)
        for name in software_in(text):
            out.append(Problem(sheet.lecture_at(p.number), p.number, "software named in a figure", name))
        if "''" in text:                  # d'' typed as text beside typeset mathematics: mathtext writes d″
            out.append(Problem(sheet.lecture_at(p.number), p.number, "ASCII primes in a figure (write $d''$)",
                               _short(text[max(0, text.index("''") - 20):text.index("''") + 20], 40)))
    return out


#: The checks over a built sheet, each ``check(sheet) -> [Problem]``.
CHECKS = [check_raw_output, check_raw_text, check_code_lines, check_figure_text, check_instructor_marks,
          check_setup_cells, check_metadata, check_exercises, check_code_in_prose]


def check_sheet(sheet: Sheet, checks=None) -> list:
    """Every :class:`Problem` the ``checks`` (default :data:`CHECKS`) find in a built sheet."""
    return [p for check in (CHECKS if checks is None else checks) for p in check(sheet)]


def check_result(result: LectureResult) -> list:
    """The problems of one built PDF as lines of text: :func:`check_pdf` (pages, key results, fonts, the
    LaTeX log) and :func:`check_sheet` (what a student sees)."""
    if result.pdf is None:
        return [f"{result.name}: not built"]
    base = result.name.removesuffix("_instructor")
    expected = list(KEY_RESULTS.get(base, []))
    if base == COURSE_NAME:
        expected = [p for name in KEY_RESULTS for p in KEY_RESULTS[name][:1]]
    if result.name.endswith("_instructor"):
        expected.append("Solution")
    problems = check_pdf(result.pdf, expected, max_pages=200 if base == COURSE_NAME else 60)
    if result.sheet is not None:
        problems += [str(p) for p in check_sheet(result.sheet)]
    return problems
