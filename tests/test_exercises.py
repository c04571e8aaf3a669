"""The exercise checker: exact comparisons, spans, messages that never reveal the answer."""
import sympy as sp

from graspsym.exercises import Verdict, check, same_span


def test_numbers_and_matrices_compare_exactly():
    q = sp.Symbol("q")
    assert check(6, 6).ok is True and check(5, 6).ok is False and check(None, 6).ok is None
    assert check(sp.sin(2 * q), 2 * sp.sin(q) * sp.cos(q)).ok
    assert check(sp.Matrix([1, 2]), [1, 2]).ok and not check(sp.Matrix([1, 3]), [1, 2]).ok


def test_spans_compare_as_spaces():
    assert same_span(sp.Matrix([[1], [1]]), sp.Matrix([[2], [2]]))
    assert check(sp.Matrix([[2], [2]]), sp.Matrix([[1], [1]]), span=True).ok


def test_message_never_shows_the_expected_value():
    v = check(5, 6, "F for the Puma")
    assert str(v) == "F for the Puma: not correct: 5 was given" and "6" not in v.message


def test_latex_escapes_the_label():
    # "^" must end as \^{} (SymPy's latex_escape would write the undefined \textasciicircumT)
    v = Verdict(None, "J qdot = G^T nu: not given yet")
    assert sp.latex(v) == r"\cdot\ \text{J qdot = G\^{}T nu: not given yet}"
    assert sp.latex(Verdict(True, "a_b & 50%")) == r"\checkmark\ \text{a\_b \& 50\%}"
