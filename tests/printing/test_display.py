"""Shown matrices: equal to the exact ones, every line within the page, split and named as a textbook would."""

import pytest
import sympy as sp

from graspsym import models
from graspsym.algebra import is_zero
from graspsym.printing.display import WIDTH, show
from graspsym.printing.printers import latex
from graspsym.printing.typeset import matrix_width, width

q1, q2, phi = sp.symbols("q1 q2 phi")


def _reassembled(s):
    """The matrix a Shown stands for: its lines side by side, the factor in front, the names substituted."""
    cols = sp.Matrix.hstack(*[M for _, M, _ in s.lines])
    names = dict(s.where)
    for _ in range(len(names) + 1):
        cols = cols.subs(names)
    return s.factor * cols


def _line_widths(s):
    lhs = max(s._line_head(s.name, label) for label, _, _ in s.lines)
    return [lhs + matrix_width([max(width(latex(M[i, j])) for i in range(M.rows)) for j in range(M.cols)], M.rows)
            for _, M, _ in s.lines]


@pytest.mark.parametrize("which", ["G", "J", "A", "G_tilde", "J_tilde", "GT"])
def test_shown_grasp_matrices_equal_the_exact_ones_and_fit(which):
    g = models.two_finger_disk(symbolic=True)
    s = g.show(which)
    exact = {"G": g.G, "J": g.J, "A": g.A, "G_tilde": g.G_tilde, "J_tilde": g.J_tilde, "GT": g.G.T}[which]
    assert all(is_zero(a - b) for a, b in zip(_reassembled(s), exact))
    assert max(_line_widths(s)) <= WIDTH


def test_spatial_soft_finger_matrices_fit_the_page():
    g = models.fingers_on_sphere(2, "SF", symbolic=True)
    for which in ("G", "J", "A"):
        s = g.show(which)
        assert max(_line_widths(s)) <= WIDTH, which
        assert all(is_zero(a - b) for a, b in zip(_reassembled(s), {"G": g.G, "J": g.J, "A": g.A}[which]))


def test_a_wide_matrix_is_split_into_labelled_column_groups():
    M = sp.Matrix(2, 12, lambda i, j: sp.Symbol(f"a_{i}{j}") * sp.cos(q1 + j * q2))
    s = show(M, "W", col_groups=[[0, 1, 2, 3], [4, 5, 6, 7], [8, 9, 10, 11]], col_labels=["one", "two", "three"])
    assert len(s.lines) > 1 and all(label for label, _, _ in s.lines)
    assert max(_line_widths(s)) <= WIDTH
    assert sp.Matrix.hstack(*[M_ for _, M_, _ in s.lines]) == M


def test_a_split_group_is_labelled_with_a_column_range():
    long = sum(sp.Symbol(f"b{k}") * sp.sin(q1 + k * q2) for k in range(1, 5))
    M = sp.Matrix([[long, long + 1, 2, 3]])
    s = show(M, r"\tilde G", col_groups=[[0, 1, 2, 3]], col_labels=["contact 1"])
    labels = [label for label, _, _ in s.lines]
    assert labels[0] == "contact 1, column 1" and any("columns" in x for x in labels[1:]), labels
    # \tilde G as the left side keeps its group (TeX unpacks a lone accent: a double subscript)
    assert r"{\tilde G{}}_{\text{contact 1, column 1}}" in s._repr_latex_()


def test_an_entry_too_long_for_a_line_is_named_and_broken():
    long = sum(sp.Symbol(f"c{k}") * sp.cos(k * q1 + q2) for k in range(1, 16))
    s = show(sp.Matrix([[long], [1]]), "v")
    (k1, e), = s.where
    assert s.entries[0] == k1 and e == long
    tex = s._repr_latex_()
    assert r"\text{where}" in tex and r"&\quad" in tex        # the definition runs over several lines
    assert all(is_zero(a - b) for a, b in zip(_reassembled(s), [long, 1]))


def test_common_rational_factor_is_pulled_out():
    M = sp.Matrix([sp.Rational(1, 4), sp.sqrt(3) / 4, 0, sp.Rational(1, 4)])
    s = show(M, "N(G)", common_factor=True)
    assert s.factor == sp.Rational(1, 4) and list(s.entries) == [1, sp.sqrt(3), 0, 1]
    assert s._repr_latex_().startswith(r"\begin{align*}N(G) &= \frac{1}{4} \left[")
    assert show(sp.Matrix([0, 0]), "z", common_factor=True).factor == 1


def test_readable_entries_in_the_text_form():
    from graspsym import Finger
    l1, l2 = sp.symbols("l1 l2")
    tip = Finger.planar([l1, l2], [q1, q2]).tip()[:2, :]
    assert str(show(tip, "c")) == "c = [[l1*cos(q1) + l2*cos(q1 + q2)],\n [l1*sin(q1) + l2*sin(q1 + q2)]]"


def test_show_refuses_what_is_not_a_matrix_or_expression():
    with pytest.raises(TypeError, match="M: expected a number or SymPy expression, got the string 'not a matrix'"):
        show("not a matrix", "x")
    g = models.two_finger_disk()
    with pytest.raises(ValueError, match="which: expected one of"):
        g.show("K")
    with pytest.raises(ValueError, match=r"contact: contacts are numbered 1\.\.2, got 0"):
        g.show("G", contact=0)


def test_an_empty_matrix_shows_its_shape():
    """J of a palm-only grasp has no columns: shown as R^{4x0}, and the grasp prints."""
    from graspsym import models
    shown = show(sp.zeros(4, 0), "J")
    assert shown._repr_latex_() == r"\begin{align*}J &\in \mathbb{R}^{4 \times 0}\ \text{(empty)}\end{align*}"
    assert str(shown) == "J = (empty 4x0 matrix)"
    assert "J = (empty 4x0 matrix)" in str(models.disk_two_contacts())


def test_show_never_parses_a_string_inside_a_container(tmp_path):
    """Shown's M went to sympy.Matrix, show's scalar to strict sympify, which still reads a tuple's strings."""
    from graspsym.printing.display import Shown
    mark = tmp_path / "payload_ran"
    payload = f"__import__('pathlib').Path({str(mark)!r}).touch()"
    with pytest.raises(TypeError, match=r"M\[0, 0\]: expected a number or SymPy expression, got the string"):
        Shown([[payload, 1]])
    with pytest.raises(TypeError, match=r"M: expected a number or SymPy expression, got \("):
        show((payload,), "x")
    assert not mark.exists()


@pytest.mark.parametrize("layout, error, message", [
    (dict(name=("M",)), TypeError, r"name: expected a string \(LaTeX\) or None, got \('M',\)"),
    (dict(col_labels={"a"}), TypeError, "col_labels: expected a list of strings"),
    (dict(col_groups="x"), TypeError, "col_groups: expected a list of lists of indices"),
    (dict(col_groups=[[0, 5]]), ValueError, r"col_groups\[0\]: expected indices in 0..1"),
    (dict(budget="x"), TypeError, "budget: expected a positive number"),
])
def test_bad_layout_is_named(layout, error, message):
    with pytest.raises(error, match=message):
        show(sp.Matrix([[1, 2]]), **layout)
