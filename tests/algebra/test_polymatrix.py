"""Ring matrices: conversion with denominators, exact and modular evaluation."""
import random

import pytest
import sympy as sp

from graspsym.algebra.convert import from_exprs
from graspsym.algebra.polymatrix import PolyMatrix, mod_point

q, a, b = sp.symbols("q a b", real=True)


def test_rows_with_denominators_are_scaled_by_their_lcm():
    M = sp.Matrix([[a / b, 1 / (b * (b + 1))], [sp.cos(q), 1]])
    pm = PolyMatrix.from_matrix(M)
    assert pm.shape == (2, 2)
    assert sp.factor(pm.to_sympy(pm.row_denominators[0]) - b * (b + 1)) == 0
    assert pm.row_denominators[1] == pm.ring.one
    row0 = [pm.to_sympy(p) for p in pm.rows[0]]
    assert sp.expand(row0[0] - a * (b + 1)) == 0 and row0[1] == 1


def test_rational_matrices_evaluate_over_QQ():
    pm = PolyMatrix.from_matrix(sp.Matrix([[1, sp.Rational(1, 2)], [3, 4]]))
    assert pm.at().to_Matrix() == sp.Matrix([[1, sp.Rational(1, 2)], [3, 4]])
    with pytest.raises(ValueError, match="at: the matrix has symbols"):
        PolyMatrix.from_matrix(sp.Matrix([[q]])).at()


def test_modular_point_evaluation_is_a_ring_homomorphism():
    ctx, [(p1, _), (p2, _)] = from_exprs([sp.sin(q) * a + 1, sp.cos(q) - a**2])
    point = mod_point(ctx, random.Random(2), 0)
    P = point.P
    assert point.value(ctx.reduce(p1 * p2)) == point.value(p1) * point.value(p2) % P
    s, c = (point.powers[i][1] for i in (0, 1))
    assert (s * s + c * c) % P == 1


def test_constants_map_to_their_images_mod_P():
    ctx, _ = from_exprs([sp.sqrt(2) * a + sp.sqrt(3) + sp.sqrt(6) + sp.sqrt(12) + sp.cos(sp.pi / 7) + 2 ** sp.Rational(1, 3)])
    assert [n for _, _, n in ctx.radicals] == [2, 3]
    for trial in range(3):
        point = mod_point(ctx, random.Random(trial), trial)
        P, base = point.P, 2 * len(ctx.pairs) + len(ctx.others)
        r2, r3, u, b = (point.powers[base + k][1] for k in range(4))
        assert (r2 * r2 - 2) % P == 0 and (r3 * r3 - 3) % P == 0 and (b ** 3 - 2) % P == 0
        psi = [c.p * pow(c.q, -1, P) for c in ctx.cyclotomic.psi]
        assert sum(c * pow(u, j, P) for j, c in enumerate(psi)) % P == 0


def test_entry_outside_the_ring_is_named():
    M = sp.Matrix([[sp.cos(2 * sp.pi / 5) * a, sp.exp(a)], [1, a]])
    with pytest.raises(ValueError, match=r"M\[0, 1\]: expected a polynomial .* got exp\(a\)"):
        PolyMatrix.from_matrix(M)


def test_a_points_circle_values_are_inverted_at_once_and_lie_on_the_circles():
    """One modular inversion for all the angles' denominators (Montgomery's trick): each equals its own
    inverse, and every (s, c) of the point satisfies s² + c² = 1 mod P."""
    import random
    from graspsym.algebra.polymatrix import _inverses, ModPoint
    from graspsym.algebra.trig import TrigContext
    P = (1 << 61) - 1
    rng = random.Random(4)
    for n in (0, 1, 2, 9, 60):
        ds = [rng.randrange(1, P) for _ in range(n)]
        assert _inverses(ds, P) == [pow(d, -1, P) for d in ds]
    q = sp.symbols("q1:6", real=True)
    ctx = TrigContext(list(q), [(sp.Dummy(), sp.Dummy()) for _ in q])
    pt = ModPoint(ctx, random.Random(0), ctx.primes[0])
    k = len(q)
    assert all((pt.point[i] ** 2 + pt.point[k + i] ** 2) % pt.P == 1 for i in range(k))
