"""The exact tests: is_zero (never a non-zero reported zero; refusals that name the argument) and reduce_trig."""
import pytest
import sympy as sp

from graspsym import is_zero, reduce_trig
from graspsym.errors import InexactInput, NotDecidable

q1, a, b = sp.symbols("q1 a b", real=True)


def test_is_zero_identities():
    q = sp.Symbol("q")
    assert is_zero(sp.sin(q) ** 2 + sp.cos(q) ** 2 - 1)
    assert is_zero(sp.sin(2 * q) - 2 * sp.sin(q) * sp.cos(q))
    assert not is_zero(sp.sin(q) ** 2 - 1)
    assert is_zero(sp.Mul(sp.sqrt(2), sp.sqrt(3), evaluate=False) - sp.sqrt(6))
    assert not is_zero(sp.sin(q) ** 2 + sp.cos(q) ** 2 - 1 + sp.Rational(1, 10**30))


def test_is_zero_of_nested_radical_numbers_is_exact():
    assert is_zero(sp.sqrt(5 + 2 * sp.sqrt(6)) - sp.sqrt(2) - sp.sqrt(3))
    assert not is_zero(sp.sqrt(5 + 2 * sp.sqrt(6)) - sp.sqrt(2))


def test_reduce_trig_folds_sines_and_leaves_other_input():
    assert reduce_trig(sp.cos(a) ** 2 + sp.sin(a) ** 2) == 1
    assert reduce_trig(sp.sin(a) ** 3) == sp.sin(a) - sp.sin(a) * sp.cos(a) ** 2
    assert reduce_trig(a / (b + sp.sin(q1))) == a / (b + sp.sin(q1))        # not a polynomial: unchanged
    assert reduce_trig(a + b) == a + b


@pytest.mark.parametrize("expr, why", [
    (sp.sin(1) + sp.pi, "π enters polynomially"),
    (sp.sin(100) * sp.sin(3), "more than 64 multiples"),
    (sp.E - 2, "outside what graspsym decides"),
    (sp.sqrt(sp.sin(1) + 2), "not algebraic by its form"),
    (sp.sqrt(1 + sp.pi) * q1, "not algebraic by its form"),
])
def test_numbers_outside_the_ring_are_refused_not_passed_to_sympy(expr, why):
    with pytest.raises(NotDecidable, match=why) as info:
        is_zero(expr, "w")
    assert str(info.value).startswith("w: cannot decide exactly")


def test_floats_are_refused_naming_the_argument():
    from graspsym import rank
    from graspsym.algebra.lp import sign
    with pytest.raises(InexactInput, match=r"^mu: expected an exact number or expression, got the floating-point "
                                           r"number 0\.6: .*sympy\.Rational\('0\.6'\)"):
        sign(0.6, name="mu")
    with pytest.raises(InexactInput, match=r"^expr: .*0\.6\*q1, which holds the floating-point number 0\.6"):
        is_zero(sp.Float(0.6) * q1)
    with pytest.raises(InexactInput, match=r"^M\[1, 0\]: .*the floating-point number 0\.5: use numeric_rank"):
        rank(sp.Matrix([[1, 2], [0.5, 3]]))
    assert issubclass(InexactInput, NotDecidable) and issubclass(InexactInput, TypeError)


def test_a_container_of_text_is_refused_not_run(tmp_path):
    """Strict sympify refuses a string but turns a tuple, dict or set into SymPy objects by parsing its strings
    (running them): is_zero, reduce_trig, readable and sum_of_angles took one as expr."""
    from graspsym import readable
    from graspsym.algebra import sum_of_angles
    mark = tmp_path / "payload_ran"
    payload = f"__import__('pathlib').Path({str(mark)!r}).touch()"
    for fn in (is_zero, reduce_trig, readable, sum_of_angles):
        for bad in ((payload,), {payload}, {sp.Symbol("q"): payload}):
            with pytest.raises(TypeError, match=r"expr: expected a (number or )?SymPy expression, got"):
                fn(bad)
    assert not mark.exists()
