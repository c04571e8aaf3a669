"""The lecture builder's pieces that need no TeX: notebook preparation, log reading, PDF checks."""
import copy
import io
import shutil
import subprocess
from pathlib import Path

import nbformat
import pytest

from graspsym import lectures
from graspsym.teaching.book import EXERCISES

ROOT = Path(__file__).resolve().parents[2]


def test_prepare_drops_setup_cell_and_promotes_headings():
    nb = nbformat.read(ROOT / "notebooks" / "03_contact_models.ipynb", as_version=4)
    out = lectures._prepare(nb, strip_title=True)
    assert not any("setup" in c.metadata.get("tags", []) for c in out.cells)
    first_md = next(c for c in out.cells if c.cell_type == "markdown")
    assert not first_md.source.startswith("# 3")
    assert any(c.source.startswith("# The relative contact twist") for c in out.cells if c.cell_type == "markdown")
    assert nb.cells[0].metadata["tags"] == ["setup"]          # the original is untouched


def test_latex_errors_are_reduced_to_their_lines():
    log = "noise\n" * 50 + "./x.tex:12: Undefined control sequence.\n! Undefined control sequence.\nl.12 \\foo\n\nmore\n" \
          + "Missing character: There is no ω in font lmroman10!\n"
    errs = lectures._latex_errors(log)
    assert errs[0] == "./x.tex:12: Undefined control sequence." and "l.12 \\foo" in errs
    assert any("Missing character" in e for e in errs)
    assert lectures._latex_errors("! Double subscript.\n<argument> x\nl.3 y\n")[0] == "! Double subscript."


def test_check_pdf_reports_a_missing_file(tmp_path):
    assert lectures.check_pdf(tmp_path / "none.pdf") == [f"{tmp_path / 'none.pdf'}: missing"]


def test_every_notebook_has_key_results_listed():
    names = {p.stem for p in (ROOT / "notebooks").glob("[0-9]*.ipynb")}
    assert names == set(lectures.KEY_RESULTS)


def test_layout_problems_flag_wide_lines_and_duplicate_labels_only():
    log = ("Overfull \\hbox (282.4pt too wide) detected at line 548\n"
           "Overfull \\hbox (2.1pt too wide) in paragraph at lines 10--12\n"
           "LaTeX Warning: Label `exercises' multiply defined.\n")
    problems = lectures._layout_problems(log)
    assert problems == ["a line 282pt wider than the page (detected at line 548)",
                        "the label 'exercises' is defined more than once"]
    assert lectures._layout_problems("Overfull \\hbox (3.0pt too wide) in paragraph\n") == []


def test_heading_problems_flag_a_subsection_first_and_mixed_numbering():
    assert lectures._heading_problems(r"\section{A}\subsection{B}\section{C}") == []
    first = lectures._heading_problems(r"\subsection{Internal forces}\section{One}")
    assert first and "it would be numbered 0.x" in first[0]
    assert lectures._heading_problems(r"\section{A}\section*{B}") == ["numbered and unnumbered headings are mixed"]


def _exercise_notebook():
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("# 9 · Title\n\n## Part"),
                nbformat.v4.new_code_cell("from graspsym.teaching.notebook import *\nsetup()", metadata={"tags": ["setup"]}),
                nbformat.v4.new_code_cell("explore(g)", metadata={"tags": ["interactive", "nbval-skip"]}),
                nbformat.v4.new_code_cell('answer_1 = None\ncheck(answer_1, "01-five-bar")',
                                          metadata={"graspsym": {"exercise": "01-five-bar"}})]
    return nb


def test_student_and_instructor_sheets_differ_only_in_the_exercises():
    nb = _exercise_notebook()
    student = lectures._prepare(nb, True, "student")
    teacher = lectures._prepare(nb, True, "instructor")
    assert [c.cell_type for c in student.cells] == ["markdown", "markdown"]     # setup and interactive cells gone
    answer, solution = student.cells[-1].source, teacher.cells[-1].source
    # the same answer space on both (the template prints ruled lines in the student's, the solution in the
    # instructor's); the student's cell code and its None never reach the page
    assert answer == solution == lectures.answer_block(EXERCISES["01-five-bar"].solution(None))
    assert "None" not in answer and "check(" not in answer and "$F" in solution
    assert student.cells[0].source == "# Part"                                   # H2 → numbered section


def test_repeated_labels_are_numbered():
    tex = r"\hypertarget{exercises}{\section{Exercises}\label{exercises}} \hypertarget{exercises}{\section{E}\label{exercises}}"
    assert lectures._unique_labels(tex) == (r"\hypertarget{exercises}{\section{Exercises}\label{exercises}} "
                                            r"\hypertarget{exercises-2}{\section{E}\label{exercises-2}}")


def test_markup_left_as_text_is_a_problem():
    tex = "\\section{One body \\{\\#01-1-one\\}}\n\\begin{Verbatim}x**2 \\textbackslash{}\\end{Verbatim}\nplain"
    (problem,) = lectures._markup_problems(tex)                  # the listing's ** and backslash are code
    assert problem.startswith("a heading attribute {#…} printed as text:") and "01-1-one" in problem
    assert lectures._markup_problems("\\begin{Verbatim}a**b\\end{Verbatim} F = 1") == []


def _tex_missing():
    return lectures.missing_tools() != []


# --- the build's handling of cells, tables and headings (no TeX) ------------------------------------------

def _code(source, outputs=(), tags=()):
    cell = nbformat.v4.new_code_cell(source, metadata={"tags": list(tags)} if tags else {})
    cell.outputs = list(outputs)
    return cell


def _result(data, count=1):
    return nbformat.v4.new_output("execute_result", data, execution_count=count)


def _stream(text, name="stdout"):
    return nbformat.v4.new_output("stream", name=name, text=text)


def test_cell_tags_are_honoured_and_an_untagged_setup_cell_is_dropped():
    nb = nbformat.v4.new_notebook()
    nb.cells = [_code("%matplotlib inline\nfrom graspsym.notebook import *\nsetup()"),      # no 'setup' tag
                nbformat.v4.new_markdown_cell("# 4 · Title\n\n## Part"),
                _code("hidden_code()", [_result({"text/plain": "kept output"})], ["hide-input"]),
                _code("removed_input()", [_result({"text/plain": "kept too"})], ["remove-input"]),
                _code("shown_code()", [_result({"text/plain": "dropped output"})], ["remove-output"]),
                _code("gone()", [_result({"text/plain": "gone"})], ["remove-cell"]),
                _code("only_code_hidden()", [], ["hide-input"]),
                _code("explore(g)", [], ["interactive"])]
    out = lectures._prepare(nb, True, "student", "04_x")
    sources = [c.source for c in out.cells]
    assert sources == ["# Part", "hidden_code()", "removed_input()", "shown_code()"]
    assert [lectures._hidden_source(c) for c in out.cells] == [False, True, True, False]
    assert [len(c.get("outputs", [])) for c in out.cells[1:]] == [1, 1, 0]
    assert out.cells[1].metadata["gs_src"] == "04_x/2"                      # where the cell came from
    assert not lectures._is_setup_cell(nb.cells[2]) and lectures._is_setup_cell(nb.cells[0])


def test_a_setup_cell_later_in_the_notebook_is_kept_and_then_reported():
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("# 4 · Title"), _code("g = models.two_fingers()"),
                _code("from graspsym.teaching.notebook import *")]
    sheet = _sheet(lectures._prepare(nb, True, "student", "04_x"), marks={"04_x/2": 2})
    (problem,) = lectures.check_setup_cells(sheet)
    assert (problem.lecture, problem.page) == ("04_x", 2) and "graspsym.teaching.notebook" in problem.text


def test_hide_code_hides_every_source_from_the_checks_too():
    from types import SimpleNamespace
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("text"), _code("x = 1")]
    assert not lectures._hidden_source(lectures._as_printed(copy.deepcopy(nb), SimpleNamespace(exclude_input=False)).cells[1])
    hidden = lectures._as_printed(nb, SimpleNamespace(exclude_input=True))
    assert lectures._hidden_source(hidden.cells[1]) and "transient" not in hidden.cells[0].metadata


PANDOC_TABLE = r"""before
\begin{longtable}[]{@{}
  >{\raggedright\arraybackslash}p{(\columnwidth - 2\tabcolsep) * \real{0.5}}
  >{\raggedright\arraybackslash}p{(\columnwidth - 2\tabcolsep) * \real{0.5}}@{}}
\toprule\noalign{}
joint & \(f\) \\
\midrule\noalign{}
\endhead
\bottomrule\noalign{}
\endlastfoot
R & 1 \\
P & 1 \\
\end{longtable}
after"""


def test_tables_stay_on_one_page():
    tex = lectures._tables_on_one_page(PANDOC_TABLE)
    assert "longtable" not in tex and "\\endhead" not in tex
    body = tex[tex.index("\\begin{tabular}"):tex.index("\\end{tabular}")]
    assert body.index("joint") < body.index("R & 1") < body.index("P & 1") < body.index("\\bottomrule")
    assert tex.startswith("before\n\\nopagebreak\\begin{center}") and tex.endswith("\\end{center}\nafter")
    assert "\\real{0.5}}@{}}" in body                                          # the column spec is whole
    rows = "".join(f"{k} & 1 \\\\\n" for k in range(lectures.TABLE_MAX_ROWS + 1))
    long = PANDOC_TABLE.replace("R & 1 \\\\\n", rows)
    assert "longtable" in lectures._tables_on_one_page(long)                   # a long table may break


def test_headings_ask_for_room_below_them():
    tex = r"\hypertarget{a}{%" + "\n" + r"\section{A}\label{a}} text \subsection*{B}"
    out = lectures._keep_headings(tex)
    assert out.startswith(r"\Needspace{7\baselineskip}\hypertarget{a}")
    assert r"\Needspace{6\baselineskip}\subsection*{B}" in out


def test_the_course_has_its_own_title_page_data():
    def nb(course=None, date=None, note=None):
        meta = {k: v for k, v in (("course", course), ("date", date), ("note", note)) if v}
        return nbformat.v4.new_notebook(metadata={"graspsym": meta})
    loaded = [(Path("01_a.ipynb"), nb(date="26 January 2009")), (Path("02_b.ipynb"), nb(date="26 January 2009")),
              (Path("07_c.ipynb"), nb("Grasp analysis", note="after lectures 1 to 6"))]
    parts = lectures._parts(loaded)
    assert [(p["lectures"], p["course"], p["note"]) for p in parts] == [
        ("Lectures 1–2", lectures.DEFAULT_COURSE, "lecture of 26 January 2009"),
        ("Lecture 7", "Grasp analysis", "after lectures 1 to 6")]
    course = lectures._meta(loaded[0][1], Path(lectures.COURSE_NAME), True, "a4", "instructor", parts)
    assert course["lecture_date"] == "" and course["subtitle"] == "A course in 3 lectures"
    assert course["pdftitle"] and "instructor" in course["pdfsubject"]
    one = lectures._meta(loaded[2][1], Path("07_c.ipynb"), False, "a4")
    assert (one["kicker"], one["lecture_date"], one["course"]) == ("Lecture 7", "after lectures 1 to 6", "Grasp analysis")
    assert len(lectures._edition("student")) > 20 and lectures._edition("student") != lectures._edition("instructor")


# --- the checks over a built sheet, on synthetic sheets (no TeX) -------------------------------------------

def _sheet(notebook, marks=None, pages=None, texts=None, variant="student", lectures_=("04_x",)):
    sheet = lectures.Sheet("04_x", variant, Path("/nonexistent.pdf"), notebook, lectures_, Path("/nonexistent.aux"))
    sheet.marks = marks or {}
    sheet.pages = pages or []
    sheet.page_texts = texts or []
    return sheet


def _page(number, lines=(), code=(), figure=(), overflow=()):
    return lectures.Page(number, list(lines), list(code), list(figure), list(overflow))


def test_raw_python_output_is_found_with_its_lecture_and_page():
    cells = [_code("a", [_stream("True\n")]),
             _code("b", [_result({"text/plain": "(1, 2)"})]),
             _code("c", [_result({"text/latex": r"$\displaystyle \left[ 0, \  \pi, \  2 \pi\right]$", "text/plain": "x"})]),
             _code("d", [_result({"text/latex": r"$\displaystyle \left\{\left( - w, \  0\right)\right\}$"})]),
             _code("e", [_result({"text/latex": r"$\displaystyle \text{False}$"})]),
             _code("f", [nbformat.v4.new_output("error", ename="ValueError", evalue="bad", traceback=[])]),
             _code("try:\n    g()\nexcept ValueError as err:\n    print(err)", [_stream("model: no such model\n")]),
             _code("h", [_stream("at μ = 2: ν = [0, -3/4, sqrt(3)/4]\n")]),
             _code("i", [_stream("a warning\n", "stderr")]),
             # what is fine: a matrix, a formula with a point in it, plain words
             _code("j", [_result({"text/latex": r"$\displaystyle \left[\begin{matrix}1 & 2\end{matrix}\right]$"})]),
             _code("k", [_result({"text/latex": r"$p = \left( 0, \  2\right),\ F = 1$"})]),
             _code("l", [_stream("rank 2, mobility 1\n")])]
    nb = nbformat.v4.new_notebook()
    nb.cells = cells
    for k, c in enumerate(cells):
        c.metadata["gs_src"] = f"04_x/{k}"
    found = lectures.check_raw_output(_sheet(nb, marks={f"04_x/{k}": 10 + k for k in range(len(cells))}))
    pages = {p.page: p.what for p in found}
    assert all(p.lecture == "04_x" for p in found)
    assert pages == {10: "Python True/False/None printed", 11: "a Python tuple printed", 12: "a SymPy list printed",
                     13: "a SymPy set printed", 14: "Python True/False/None printed", 15: "exception text printed",
                     16: "an exception message printed", 17: "a Python list printed", 18: "error stream printed"}
    assert "model: no such model" in next(p.text for p in found if p.page == 16)


def test_raw_python_in_the_text_is_found_and_mathematics_is_not():
    lines = ["the escape twist ν = [0, -3/4, 0, 3/4] at all", "λ = {(−w, 0, 0, 0)}", "force closure: True",
             "(1, 2)", "KeyError: 'x'", "the angle 2*pi here",
             # fine: an interval, a point in a sentence, a set, words
             "for q in [0, 2π] the contact at (1, 2) holds", "the set {0, π} of angles", "True mobility is rank-based"]
    sheet = _sheet(nbformat.v4.new_notebook(), pages=[_page(3, lines)], marks={"04_x/start": 1})
    found = lectures.check_raw_text(sheet)
    assert [p.text for p in found] == lines[:6]
    assert {p.page for p in found} == {3} and {p.lecture for p in found} == {"04_x"}
    assert found[0].what == "a Python list [a, b, c] in the text" and found[5].what == "Python arithmetic in the text"


def test_long_code_lines_fail_and_hidden_code_does_not():
    nb = nbformat.v4.new_notebook()
    long = "x = " + "1 + " * 20 + "1"                                       # 85 characters
    nb.cells = [_code("short = 1\n" + long), _code(long)]
    nb.cells[0].metadata["gs_src"] = "04_x/0"
    nb.cells[1].metadata.update(gs_src="04_x/1", transient={"remove_source": True})
    pages = [_page(2, overflow=[long[:60]]), _page(3, overflow=["print(wide_plain_output)"])]
    found = lectures.check_code_lines(_sheet(nb, marks={"04_x/0": 2}, pages=pages))
    assert [(p.page, p.what) for p in found] == [(2, "a code line of 85 characters (at most 80)"),
                                                 (3, "code past the right margin")]
    assert found[0].text == long


def test_an_unmarked_instructor_page_fails_and_a_marked_student_page_too():
    texts = ["Lecture 4 INSTRUCTOR — with solutions", "page two without it", "INSTRUCTOR — with solutions"]
    marks = {"04_x/start": 1, "05_y/start": 2}
    found = lectures.check_instructor_marks(_sheet(None, marks=marks, texts=texts, variant="instructor",
                                                   lectures_=("04_x", "05_y")))
    assert [(p.lecture, p.page, p.what) for p in found] == [("05_y", 2, "an instructor page without the instructor mark")]
    found = lectures.check_instructor_marks(_sheet(None, texts=texts))
    assert [p.page for p in found] == [1, 3]


def test_checks_are_a_list_others_can_extend():
    def fewer_than_four(sheet):
        return [lectures.Problem(sheet.lectures[0], None, "only one exercise")]
    sheet = _sheet(nbformat.v4.new_notebook())
    assert [str(p) for p in lectures.check_sheet(sheet, [fewer_than_four])] == ["04_x: only one exercise"]
    assert lectures.check_raw_output in lectures.CHECKS and lectures.check_figure_text in lectures.CHECKS
    assert str(lectures.Problem("04_x", 3, "what", "text")) == "04_x p. 3: what: text"


def test_code_in_the_prose_fails_and_mathematics_and_code_cells_do_not():
    md = nbformat.v4.new_markdown_cell
    dirty = [md("graspsym reads the file (`exact_pi=False` keeps the decimals)."),
             md("A point finger on a disk of radius $r_o$ (written `r_o`); `immobility_range` finds the radii."),
             _code("x = 1", [_result({"text/latex": r"$\lambda \approx 1\quad \text{solved by Clarabel to } 10^{-8}$"})]),
             md("Call g.show(\"A\") or analyze() to print it."),
             md("Student sheet: " + lectures.answer_block("SymPy's $\\nu^T H \\nu$"))]
    clean = [md("The normal force $f_{n,1}$ and $\\sigma_{\\mathrm{min}}(G)$ of lecture 4, §2; $d(\\theta) = 0$ "
                "(Rimon and Burdick). Its URDF names the tip link_3.0_tip; a `<mimic>` joint."),
             _code("sol = gs.immobility_range(g, r)  # code is code, exact_pi=False",
                   [_result({"text/latex": r"$\displaystyle \text{immobilised at second order}\ r_{o} = 1$"})]),
             md("$$\\sum_i \\lambda_i w_i = 0,\\quad \\text{exact\\_pi}$$")]

    def sheet_of(cells, variant="student"):
        nb = nbformat.v4.new_notebook()
        nb.cells = cells
        for k, c in enumerate(cells):
            c.metadata["gs_src"] = f"04_x/{k}"
        texts = ["page one", "graspsym reads the file (exact_pi=False keeps …) written r_o immobility_range",
                 "solved by Clarabel g.show analyze()"]
        return _sheet(nb, marks={"04_x/start": 1, "04_x/2": 3}, texts=texts, variant=variant)

    found = lectures.check_code_in_prose(sheet_of(dirty))
    assert [(p.page, p.what, p.text) for p in found] == [
        (2, "software named in the prose", "graspsym"), (2, "code in backticks in the prose", "exact_pi=False"),
        (2, "code in backticks in the prose", "r_o"), (2, "code in backticks in the prose", "immobility_range"),
        (3, "software named in the prose", "Clarabel"), (3, "a method call in the prose", 'g.show("A")'),
        (3, "a call in the prose", "analyze()")]
    assert {p.lecture for p in found} == {"04_x"}
    teacher = lectures.check_code_in_prose(sheet_of(dirty, "instructor"))      # its solutions are printed
    assert len(teacher) == len(found) + 1 and teacher[-1].text == "SymPy"
    assert lectures.check_code_in_prose(sheet_of(clean)) == []
    assert lectures.check_code_in_prose in lectures.CHECKS
    figures = [_page(4, figure=[(ch, 9.0) for ch in "ρ = 1/2: d'' = -1/3, by Clarabel"]),
               _page(5, figure=[(ch, 9.0) for ch in "ρ = 1/2: d″ = −1/3, numerical"])]
    sheet = sheet_of(clean)
    sheet.pages = figures
    assert [(p.page, p.what.split(" (")[0]) for p in lectures.check_code_in_prose(sheet)] == [
        (4, "software named in a figure"), (4, "ASCII primes in a figure")]


def _pdf_with_a_figure(path: Path, scale: float):
    """A one-page PDF: body text, and a form XObject (an included figure) drawn at ``scale`` holding
    10 pt and 16 pt text: printed at 10·scale and 16·scale."""
    figure = b"BT /F1 10 Tf 0 0 Td (\\(tick\\)) Tj ET BT /F1 16 Tf 0 40 Td (Label) Tj ET"
    page = b"BT /F1 11 Tf 72 750 Td (Body text) Tj ET q %g 0 0 %g 72 400 cm /X1 Do Q" % (scale, scale)
    objects = [b"<< /Type /Catalog /Pages 2 0 R >>",
               b"<< /Type /Pages /Kids [3 0 R] /Count 1 >>",
               b"<< /Type /Page /Parent 2 0 R /MediaBox [0 0 595 842] /Contents 4 0 R "
               b"/Resources << /Font << /F1 6 0 R >> /XObject << /X1 5 0 R >> >> >>",
               b"<< /Length %d >>\nstream\n%s\nendstream" % (len(page), page),
               b"<< /Type /XObject /Subtype /Form /BBox [0 0 300 100] /Resources << /Font << /F1 6 0 R >> >> "
               b"/Length %d >>\nstream\n%s\nendstream" % (len(figure), figure),
               b"<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica >>"]
    out, offsets = bytearray(b"%PDF-1.4\n"), []
    for k, obj in enumerate(objects, start=1):
        offsets.append(len(out))
        out += b"%d 0 obj\n%s\nendobj\n" % (k, obj)
    xref = len(out)
    out += b"xref\n0 %d\n0000000000 65535 f \n" % (len(objects) + 1)
    out += b"".join(b"%010d 00000 n \n" % o for o in offsets)
    out += b"trailer\n<< /Size %d /Root 1 0 R >>\nstartxref\n%d\n%%%%EOF\n" % (len(objects) + 1, xref)
    path.write_bytes(bytes(out))


def test_figure_text_is_measured_at_print_size(tmp_path):
    pytest.importorskip("pdfminer")
    _pdf_with_a_figure(tmp_path / "half.pdf", 0.5)
    (page,) = lectures._read_pages(tmp_path / "half.pdf")
    sizes = {}
    for text, size in page.figure_chars:
        sizes[text] = round(size, 2)
    assert sizes["t"] == 5.0 and sizes["L"] == 8.0                   # 10 pt and 16 pt, drawn at half size
    assert "Body text" in page.lines and "tick" not in " ".join(page.lines)     # figure text is apart
    sheet = _sheet(None, pages=[page], marks={"04_x/start": 1})
    (problem,) = lectures.check_figure_text(sheet)
    assert (problem.lecture, problem.page) == ("04_x", 1)
    assert problem.what.startswith("figure text at 5.0 pt") and problem.text == "tick"   # not the stretchy ( )
    _pdf_with_a_figure(tmp_path / "full.pdf", 1.0)
    assert lectures.check_figure_text(_sheet(None, pages=lectures._read_pages(tmp_path / "full.pdf"))) == []


# --- one small notebook built as both sheets (needs TeX) ---------------------------------------------------

def _figure_output(small_pt: float, text_pt: float):
    import base64
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    with plt.rc_context({"pdf.fonttype": 42}):
        fig = plt.figure(figsize=(3, 1))
        fig.text(0.1, 0.6, "small label", fontsize=small_pt)
        fig.text(0.1, 0.2, "print-size label", fontsize=text_pt)
        buf = io.BytesIO()
        fig.savefig(buf, format="pdf")
        plt.close(fig)
    return nbformat.v4.new_output("display_data", {"application/pdf": base64.b64encode(buf.getvalue()).decode(),
                                                   "text/plain": "<Figure>"})


SOLUTION = "The five-bar linkage has $F = 2$: two joints must be driven, SOLUTIONWORD."


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """``09_sample`` built as student and instructor sheet: tags, a figure with 5 pt text, a code line of 85
    characters, raw output, an answer block, prose with ᵀ and ₁, a deliberately wide matrix."""
    if _tex_missing():
        pytest.skip("needs the TeX tools (make tex)")
    import sympy as sp
    root = tmp_path_factory.mktemp("repo")
    (root / "notebooks").mkdir()
    shutil.copytree(ROOT / "lectures" / "template", root / "lectures" / "template")
    q = sp.Symbol("q")
    wide = sp.latex(sp.Matrix([[sp.cos(k * q) + sp.sin(k * q) for k in range(1, 16)]]))
    nb = nbformat.v4.new_notebook(metadata={"graspsym": {"title": "A sample", "date": "1 April 2020"}})
    nb.cells = [_code("%matplotlib inline\nfrom graspsym.notebook import *\nsetup()"),
                nbformat.v4.new_markdown_cell("# 9 · A sample\n\n## Section\n\nThe transpose Gᵀ and x₁ in ℝ."),
                _code("HIDDENCODE = 1", [_result({"text/plain": "KEPTOUTPUT"})], ["hide-input"]),
                _code("REMOVEDCELL = 1", [_result({"text/plain": "REMOVEDOUTPUT"})], ["remove-cell"]),
                _code("fig = draw()", [_figure_output(5, 9)]),
                _code("x = " + "1 + " * 20 + "1", [_stream("True\n")]),
                _code("wide", [_result({"text/latex": f"$$\n{wide}\n$$", "text/plain": "M"})]),
                nbformat.v4.new_markdown_cell("## Exercises\n\n1. How many joints must be driven?\n\n"
                                              + lectures.answer_block(SOLUTION))]
    nbformat.write(nb, root / "notebooks" / "09_sample.ipynb")
    from concurrent.futures import ThreadPoolExecutor
    out = io.StringIO()
    with ThreadPoolExecutor(2) as pool:                     # the two sheets compile side by side
        runs = [pool.submit(lectures.build, root=root, combined=False, stream=out, variants=(v,))
                for v in lectures.VARIANTS]
        results = [r for run in runs for r in run.result()]
    assert all(r.ok for r in results), out.getvalue()
    return {r.sheet.variant: r for r in results}


def test_a_built_sheet_honours_the_tags_and_has_metadata(built):
    text = built["student"].sheet.page_texts
    flat = " ".join(text)
    assert "KEPTOUTPUT" in flat and "HIDDENCODE" not in flat
    assert "REMOVEDCELL" not in flat and "REMOVEDOUTPUT" not in flat and "setup()" not in flat
    assert lectures.check_metadata(built["student"].sheet) == []
    info = subprocess.run(["pdfinfo", str(built["student"].pdf)], stdout=subprocess.PIPE, text=True).stdout
    assert "Title:           Lecture 9: A sample" in info


def test_a_built_sheet_fails_the_checks_it_should(built):
    sheet = built["student"].sheet
    problems = lectures.check_sheet(sheet)
    found = {(p.what.split(" (")[0].split(" at ")[0], p.page) for p in problems}
    figure_page = sheet.page_of(next(c for c in sheet.notebook.cells if c.source == "fig = draw()"))
    code_page = sheet.page_of(next(c for c in sheet.notebook.cells if c.source.startswith("x = 1")))
    assert figure_page and code_page
    assert ("figure text", figure_page) in found                  # 5 pt; the 9 pt label is fine
    assert ("a code line of 85 characters", code_page) in found
    assert ("Python True/False/None printed", code_page) in found
    assert {p.lecture for p in problems} == {"09_sample"}
    # a lecture 9 without lecture 9's exercises from the book: the exercise check says so, nothing else does
    assert any("the exercise book has 09-" in p.what for p in problems)
    assert all(p.what.startswith(("figure text", "a code line", "Python True", "09_sample: the exercise book"))
               or "exercise" in p.what for p in problems), problems
    figure = next(p for p in problems if p.what.startswith("figure text"))
    assert figure.what.startswith("figure text at 5.0 pt") and "small" in figure.text and "print" not in figure.text
    old = lectures.check_pdf(sheet.pdf, min_pages=1)
    assert any("wider than the page" in p for p in old) and not any("Missing character" in p for p in old), old


def test_the_instructor_sheet_is_marked_and_paginates_like_the_student_sheet(built):
    student, teacher = built["student"].sheet, built["instructor"].sheet
    assert lectures.check_instructor_marks(student) == [] and lectures.check_instructor_marks(teacher) == []
    assert len(student.page_texts) == len(teacher.page_texts)
    assert all(lectures.INSTRUCTOR_MARK in t for t in teacher.page_texts)
    assert "SOLUTIONWORD" in teacher.page_texts[-1] and "SOLUTIONWORD" not in " ".join(student.page_texts)
    assert "Your answer" in student.page_texts[-1]
    # page by page the same lines, but for the marks and the answer space
    def body(t):
        return [line for line in t.splitlines() if line.strip() and "INSTRUCTOR" not in line
                and not any(w in line for w in ("Solution", "SOLUTION", "Your answer", "edition", "Student sheet"))]
    assert [body(t)[:3] for t in student.page_texts] == [body(t)[:3] for t in teacher.page_texts]


def test_the_course_gives_every_cell_its_own_id():
    """Two lectures both have a cell "intro": the merged course renames the second (nbformat warns otherwise)."""
    import nbformat
    from graspsym.teaching.lectures import _unique_ids
    cells = [nbformat.v4.new_markdown_cell("a"), nbformat.v4.new_markdown_cell("b"), nbformat.v4.new_code_cell("c")]
    cells[0]["id"] = cells[2]["id"] = "intro"
    _unique_ids(cells)
    ids = [c["id"] for c in cells]
    assert ids[0] == "intro" and len(set(ids)) == 3
    nb = nbformat.v4.new_notebook(cells=cells)
    nbformat.validate(nb)
