"""Angle bases: directions independent over QQ, shared basis angles, the π part, refusals."""
import pytest
import sympy as sp

from graspsym.algebra.angles import AngleBasis, AngleError, decompose

q, r, l = sp.symbols("q r l", real=True)


def test_decomposition_over_constants_and_monomials():
    terms, r_pi = decompose(2 * q + q * l / 3 + sp.sqrt(2) * q + sp.Rational(1, 3) + sp.pi / 7 + sp.pi * r)
    assert terms == {(1, q): 2, (1, q * l): sp.Rational(1, 3), (sp.sqrt(2), q): 1, (1, 1): sp.Rational(1, 3),
                     (sp.pi, r): 1}
    assert r_pi == sp.Rational(1, 7)


def test_shared_basis_angles_and_multiples():
    basis = AngleBasis([q, q / 2, sp.Rational(1, 3), sp.Rational(2, 3), 3 * r, q + r])
    angles = {d.angle for d in basis.directions}
    assert angles == {q / 2, sp.Rational(1, 3), r}
    assert basis.express(q)[0] == {[d.angle for d in basis.directions].index(q / 2): 2}
    assert basis.has_numeric


@pytest.mark.parametrize("arg, why", [(q ** sp.Rational(1, 2), "not a monomial"), (sp.sin(q), "not a monomial"),
                                      (sp.E, "neither rational"), (sp.pi ** 2, "neither rational"),
                                      (sp.sqrt(2) * sp.pi, "irrational multiple of π"), (sp.Float(0.5) * q, "exact numbers")])
def test_refusals_name_the_argument(arg, why):
    with pytest.raises(AngleError, match=why):
        AngleBasis([arg])


def test_multiples_beyond_the_budget_are_refused():
    with pytest.raises(AngleError, match="more than 64 multiples"):
        AngleBasis([sp.Rational(37, 100), sp.Rational(1, 3)])
    AngleBasis([sp.Rational(37, 100)])                        # alone it is its own basis angle
