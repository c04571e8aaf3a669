"""Algebraic constants: real cyclotomic polynomials, Chebyshev tables, Gauss sums, recognition, primes."""
import pytest
import sympy as sp

from graspsym.algebra.constants import (ConstantError, cos_table, gauss_sum, minimal_poly, modular_primes,
                                        real_cyclotomic, recognize_cos)


@pytest.mark.parametrize("M", [5, 7, 12, 20, 28, 60])
def test_real_cyclotomic_polynomial_vanishes_at_2cos(M):
    psi = real_cyclotomic(M)
    x = sp.Symbol("x")
    assert sp.minimal_polynomial(2 * sp.cos(2 * sp.pi / M), x) == sum(c * x**j for j, c in enumerate(psi))


@pytest.mark.parametrize("M", [12, 20, 28])
def test_cos_table_is_the_cosine(M):
    cyc = cos_table(M)
    u = sp.cos(2 * sp.pi / M)                       # the generator w
    for k in (1, 3, M // 2 + 1, M - 1):
        value = sum(c * u**j for j, c in enumerate(cyc.cos[k]))
        assert abs(sp.N(value - sp.cos(2 * sp.pi * k / M), 40)) < 1e-35


@pytest.mark.parametrize("p, M", [(2, 8), (2, 24), (3, 12), (5, 20), (7, 28), (3, 60), (5, 60), (13, 52)])
def test_gauss_sums_are_square_roots(p, M):
    cyc = cos_table(M)
    u = sp.cos(2 * sp.pi / M)                       # the generator w
    value = sum(c * u**j for j, c in enumerate(gauss_sum(p, cyc)))
    assert abs(sp.N(value - sp.sqrt(p), 40)) < 1e-35


def test_recognition_of_cosines_is_exact():
    assert recognize_cos(sp.sin(2 * sp.pi / 5)) == sp.Rational(1, 10)
    assert recognize_cos(sp.sqrt(2 + sp.sqrt(2)) / 2) == sp.Rational(1, 8)
    assert recognize_cos(-sp.sqrt(2 + sp.sqrt(2)) / 2) == sp.Rational(7, 8)
    assert recognize_cos(sp.sqrt(1 + sp.sqrt(2)) / 2) is None        # not a cosine of a rational angle
    assert recognize_cos(sp.Rational(1, 2)) == sp.Rational(1, 3)       # cos(π/3)
    assert recognize_cos(sp.Rational(1, 3)) is None                   # rational, but no rational angle


def test_minimal_polynomials_and_budget():
    assert minimal_poly(2 ** sp.Rational(1, 3)) == [-2, 0, 0, 1]
    with pytest.raises(ConstantError, match="may have degree up to 64"):
        minimal_poly(2 ** sp.Rational(1, 64))


def test_primes_carry_every_constant():
    for P, u, roots, others in modular_primes(20, (2, 3), ([-2, 0, 0, 1],), 3):
        assert (P - 1) % 120 == 0                          # lcm(M = 20, 8, 4·3)
        assert all((v * v - p) % P == 0 for p, v in roots.items()) and (others[0] ** 3 - 2) % P == 0
        assert sum(c * pow(2 * u, j, P) for j, c in enumerate(real_cyclotomic(20))) % P == 0      # Ψ(2w) = 0


def test_same_root_tells_conjugates_apart_even_when_close():
    from graspsym.algebra.constants import _same_root
    c1, c3 = sp.cos(sp.pi / 5), sp.cos(3 * sp.pi / 5)
    f = minimal_poly(c1)
    assert _same_root(f, c1, sp.Rational(1, 4) + sp.sqrt(5) / 4) and not _same_root(f, c1, c3)
    # the two roots 1 ± √2·10⁻³⁰ of x² − 2x + 1 − 2·10⁻⁶⁰ lie in different isolating intervals
    d = sp.sqrt(2) / 10**30
    g = [1 - sp.Rational(2, 10**60), sp.Integer(-2), sp.Integer(1)]           # low to high
    assert _same_root(g, 1 + d, 1 + d) and _same_root(g, 1 - d, 1 - d) and not _same_root(g, 1 + d, 1 - d)
