"""Cyclotomic constants shown as the input names them (cosforms): cos(7π/30), not powers of cos(π/30)."""
import random

import mpmath
import pytest
import sympy as sp

from graspsym.algebra.constants import cos_table
from graspsym.algebra.convert import from_exprs
from graspsym.algebra.cosforms import CosineForms
from graspsym.algebra.identities import is_zero
from graspsym.algebra.nullspace import nullspace

R = sp.Rational
q1, q2, q3, x = sp.symbols("q1 q2 q3 x", real=True)


def _constants(exprs) -> set:
    """The constant sines, cosines and roots of some expressions, as strings."""
    out = set()
    for e in (y for v in exprs for y in (v if isinstance(v, sp.MatrixBase) else [v])):
        for a in sp.preorder_traversal(e):
            if isinstance(a, (sp.sin, sp.cos)) and not a.free_symbols:
                out.add(str(a))
            elif a.is_Pow and a.exp == sp.S.Half and a.base.is_Integer:
                out.add(str(a))
    return out


def _value(cyc, coeffs):
    """An element of Q(cos 2π/M) (coordinates in w) at 40 digits, from the power form."""
    w = mpmath.cos(2 * mpmath.pi / cyc.M)
    return sum(mpmath.mpf(int(sp.Rational(c).p)) / int(sp.Rational(c).q) * w ** j for j, c in enumerate(coeffs))


@pytest.mark.parametrize("M, angles", [(60, (R(7, 30),)), (20, (R(2, 5),)), (28, (R(1, 7), R(3, 14))),
                                       (24, (R(1, 12),)), (120, (R(7, 30), R(1, 8)))])
def test_every_combination_is_the_element_at_40_digits_and_not_longer(M, angles):
    """Random elements (sums of two cos(2πk/M), and dense ones): each combination equals its element at 40
    digits and has at most as many terms as its power form; a sum of two cosines comes back in two terms."""
    cyc = cos_table(M, angles=angles)
    forms = cyc.forms()
    rng = random.Random(M)
    with mpmath.workdps(45):
        for _ in range(40):
            sparse = rng.random() < 0.5
            if sparse:
                ks = rng.sample(range(M), 2)
                cs = [R(rng.randint(-9, 9) or 1, rng.randint(1, 9)) for _ in ks]
                v = [sum(a * c for a, c in zip(cs, col)) for col in zip(*[cyc.cos[k] for k in ks])]
            else:
                v = [R(rng.randint(-50, 50), rng.randint(1, 20)) for _ in range(cyc.D)]
            comb = forms.combination(v)
            shown = sum(sp.QQ.to_sympy(c) * forms.atoms[i] for i, c in comb)
            assert abs(sp.N(shown, 45) - _value(cyc, v)) < mpmath.mpf(10) ** -40
            assert len(comb) <= sum(1 for c in v if c)
            assert len(comb) <= 2 or not sparse                   # two cosines found again (±, or one of them)


def test_harmonics_of_the_input_angle_are_one_term_each():
    """cos(j·7π/30) and sin(j·7π/30) are single atoms named by their reference angle; a Chebyshev
    polynomial's worth of powers of cos(π/30) becomes one term."""
    cyc = cos_table(60, angles=(R(7, 30),))
    forms = cyc.forms()
    assert forms.shown(cyc.cos[7]) == sp.cos(7 * sp.pi / 30, evaluate=False)
    assert forms.shown(cyc.cos[8]) == sp.sin(7 * sp.pi / 30, evaluate=False)           # sin(7π/30) = cos(8π/30)
    assert forms.shown(cyc.cos[21]) == -sp.cos(3 * sp.pi / 10, evaluate=False)         # cos(3·7π/30)
    assert forms.shown(cyc.cos[10]) == R(1, 2)                                         # cos(π/3): rational
    assert forms.shown(cyc.cos[5]) == sp.sqrt(3) / 2                                    # cos(π/6)


def test_a_joint_offset_of_7pi_30_is_shown_as_its_sine_and_cosine():
    """BarrettHand's Φ₃ = 7π/30 on a joint: the basis reads cos(7π/30), sin(7π/30) and their harmonics, never
    cos(π/30); every entry is exactly the element the ring holds (and equal at 40 digits)."""
    e = 50 * sp.cos(q2 + 7 * sp.pi / 30) + R(19, 2) * sp.sin(q2 + 7 * sp.pi / 30) + 70
    M = sp.Matrix([[sp.cos(q1) * e, sp.sin(q1) * e, 1], [sp.sin(q1) * e * sp.cos(q2 + 7 * sp.pi / 30), x, sp.cos(q1)]])
    basis = nullspace(M).basis
    consts = _constants(basis)
    assert "cos(7*pi/30)" in consts and "sin(7*pi/30)" in consts and not any("pi/30)" in c and "7" not in c
                                                                            for c in consts)
    assert all(c.split("(")[0] in ("sin", "cos") for c in consts)
    for v in basis:
        assert all(is_zero(r) for r in M * v)                                          # exact, in the ring
    ctx, pairs = from_exprs(list(basis[0]))
    assert ctx.cyclotomic.M == 60


def test_a_twist_of_2pi_5_is_shown_in_cos_2pi_5():
    """A DH twist α = 2π/5 reaches the matrix as cos α = (√5 − 1)/4 and sin α = sqrt(5/8 + √5/8) (SymPy's
    values); the basis reads cos(2π/5) and sin(2π/5), and M·v is exactly zero."""
    from graspsym import Finger
    f = Finger([(q1, 0, 1, 2 * sp.pi / 5), (q2, R(1, 10), 1, 0), (q3, 0, R(1, 2), 0)])
    M = f.tip().jacobian([q1, q2, q3]).row_join(sp.Matrix([1, 0, 0]))
    basis = nullspace(M).basis
    consts = _constants(basis)
    assert {"cos(2*pi/5)", "sin(2*pi/5)"} & consts and not any("pi/10" in c for c in consts)
    for v in basis:
        assert all(is_zero(r) for r in M * v)


def test_shown_forms_and_the_old_power_forms_are_equal_in_the_ring():
    """The shown polynomial and the power form are one ring element: their difference converts to zero."""
    e = sp.cos(q1 + sp.pi / 7) ** 3 * sp.sin(q1 + 3 * sp.pi / 14) + sp.sqrt(7) * sp.cos(q1) + sp.cos(sp.pi / 7) * x
    ctx, [(p, _)] = from_exprs([e])
    shown = ctx.to_expr(p)
    w = sp.cos(2 * sp.pi / ctx.cyclotomic.M, evaluate=False)
    atoms = ctx._atoms
    power = sum(sp.QQ.to_sympy(c) * sp.Mul(*[(w if g == ctx.u else a) ** k for g, a, k in zip(ctx.gens, atoms, m)])
                for m, c in p.iterterms())
    assert "pi/28" not in str(shown) and is_zero(shown - power) and is_zero(shown - e)


def test_the_search_is_deterministic_and_remembered():
    cyc = cos_table(60, angles=(R(7, 30),))
    forms = CosineForms(cyc)
    v = [a + 3 * b for a, b in zip(cyc.cos[14], cyc.cos[1])]
    first = forms.combination(v)
    assert first == CosineForms(cyc).combination(v) and len(first) == 2
    assert forms.combination([2 * c for c in v]) == [(i, 2 * c) for i, c in first]
    assert len(forms._memo) == 1
