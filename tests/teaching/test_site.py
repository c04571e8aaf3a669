"""The website's and the slides' notebook preparation (no Sphinx build: that is `make check-site`)."""
import nbformat
import pytest

from graspsym.errors import InputError
from graspsym.teaching import site, slides
from graspsym.teaching.book import EXERCISES
from graspsym.teaching.book.sheets import notebook_cells


def _lecture():
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell("%matplotlib inline\nfrom graspsym.notebook import *\nsetup()"),
                nbformat.v4.new_markdown_cell("# 8 · Closure\n\nThe disk and its contacts.\n\n## Exercises"),
                nbformat.v4.new_markdown_cell("Move the sliders.", metadata={"tags": ["interactive"]}),
                nbformat.v4.new_code_cell("explore(m)", metadata={"tags": ["interactive", "nbval-skip"]}),
                *notebook_cells("08-disk-threshold", 1)]
    return nb


def test_the_student_page_asks_and_shows_what_to_type_but_holds_no_solution():
    nb = site.web_notebook(_lecture(), "student")
    text = "\n".join(c.source for c in nb.cells)
    solution = EXERCISES["08-disk-threshold"].solution(None)
    assert "setup()" not in text and "explore(" not in text and "Move the sliders" not in text
    assert 'answer_1 = ...   # your answer\ncheck(answer_1, "08-disk-threshold")' in text
    assert solution.strip()[:40] not in text and "dropdown" not in text
    assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code")


def test_the_instructor_page_folds_the_worked_solution_under_the_exercise():
    nb = site.web_notebook(_lecture(), "instructor")
    folded = [c.source for c in nb.cells if c.source.startswith(":::{dropdown} Solution")]
    assert len(folded) == 1 and EXERCISES["08-disk-threshold"].solution(None).strip() in folded[0]


def test_a_slider_cell_becomes_its_precomputed_frames():
    nb = site.web_notebook(_lecture(), "student", interactive={3: "<div class='gs-frames'>F</div>"})
    shown = [c for c in nb.cells if c.cell_type == "code" and c.outputs]
    assert shown[0].outputs[0]["data"]["text/html"] == "<div class='gs-frames'>F</div>"
    assert "remove-input" in shown[0].metadata["tags"]
    assert any("Drag the slider" in c.source for c in nb.cells)


def test_a_variant_not_known_is_refused_by_name():
    with pytest.raises(InputError, match="variant: expected one of"):
        site.web_notebook(_lecture(), "teacher")


def test_slides_open_at_headings_and_no_estimated_slide_overflows():
    nb = nbformat.v4.new_notebook()
    long = "\n\n".join(f"Paragraph {k}: " + "word " * 60 for k in range(12))
    nb.cells = [nbformat.v4.new_markdown_cell("# Title"), nbformat.v4.new_markdown_cell("## A\n\nshort"),
                nbformat.v4.new_markdown_cell(long), nbformat.v4.new_markdown_cell("### B")]
    slides.assign_slides(nb)
    kinds = [c.metadata["slideshow"]["slide_type"] for c in nb.cells]
    assert kinds[0] == "slide" and kinds[1] == "slide" and kinds[-1] == "subslide"
    assert len(nb.cells) > 4                             # the long cell was split at paragraphs
    used = 0
    for c in nb.cells:
        kind = c.metadata["slideshow"]["slide_type"]
        used = slides.cell_height(c) if kind != "-" else used + slides.cell_height(c)
        assert used <= slides.SLIDE_LINES
    assert " ".join(c.source for c in nb.cells[2:-1]).split() == long.split()


def test_a_notebook_that_sets_its_slides_keeps_them():
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("# T", metadata={"slideshow": {"slide_type": "skip"}})]
    assert slides.assign_slides(nb).cells[0].metadata["slideshow"]["slide_type"] == "skip"


def test_frames_refuse_a_count_that_is_not_a_small_integer():
    import sympy as sp
    from graspsym.teaching import models
    from graspsym.teaching.interactive import frames
    x, y = sp.symbols("x y")
    with pytest.raises(Exception, match="n: expected an integer"):
        frames(models.three_bar((x, y), 2), n=10**6)


@pytest.mark.parametrize("call, message", [
    (lambda f, m, x: f.frames(m, "x=1"), "values: expected a dict"),
    (lambda f, m, x: f.frames(m, {x: "1"}), r"values\[x\]: expected a real number"),
    (lambda f, m, x: f.frames(m, {"x": 1.0}), "values: keys must be SymPy symbols"),
    (lambda f, m, x: f.frames(m, ranges={x: (0,)}), r"ranges\[x\]: expected a range"),
    (lambda f, m, x: f.reading(m, {x: (1,)}), r"values\[x\]: expected a real number")])
def test_frames_and_reading_name_a_bad_value(call, message):
    import sympy as sp
    from graspsym.teaching import interactive, models
    x, y = sp.symbols("x y")
    with pytest.raises((TypeError, ValueError), match=message):
        call(interactive, models.three_bar((x, y), 2), x)


def test_a_page_holds_no_widget_state_that_would_fetch_a_widget_manager():
    nb = _lecture()
    nb.metadata["widgets"] = {"application/vnd.jupyter.widget-state+json": {"state": {}}}
    nb.cells[3].outputs = [nbformat.v4.new_output("display_data", data={
        "application/vnd.jupyter.widget-view+json": {"model_id": "x"}, "text/plain": "interactive"})]
    nb.cells.append(nbformat.v4.new_code_cell("w", outputs=[nbformat.v4.new_output("display_data", data={
        "application/vnd.jupyter.widget-view+json": {"model_id": "y"}, "text/plain": "w"})]))
    web = site.web_notebook(nb, "student")
    assert "widgets" not in web.metadata
    assert all("application/vnd.jupyter.widget-view+json" not in o.get("data", {})
               for c in web.cells if c.cell_type == "code" for o in c.outputs)


def test_the_sphinx_configuration_is_written_and_reads_as_python(tmp_path):
    from graspsym.teaching.site import _CONF
    conf = _CONF.format(title="Kinematic Models of Grasping", mathjax="mathjax/tex-svg-full.js")
    namespace = {}
    exec(compile(conf, "conf.py", "exec"), namespace)       # our own template, no outside text in it
    assert namespace["nb_ipywidgets_js"] == {} and namespace["nb_execution_mode"] == "off"
    assert namespace["mathjax_path"] == "mathjax/tex-svg-full.js" and namespace["html_theme"] == "furo"
