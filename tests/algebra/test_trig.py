"""The trigonometric ring: normal forms, the cosine-reduced twin, exact points."""
import random

import sympy as sp

from graspsym.algebra.convert import from_exprs
from graspsym.algebra.trig import TrigContext, prime_radicals, sqrt_parts

q1, q2, a = sp.symbols("q1 q2 a", real=True)


def test_reduction_is_a_normal_form():
    ctx, [(p, _)] = from_exprs([sp.sin(q1) ** 5 * sp.cos(q2) + sp.sqrt(3) * sp.sin(q2) ** 4])
    k = len(ctx.pairs)
    assert all(m[i] < 2 for m in p.itermonoms() for i in range(k))
    assert all(m[-1] < 2 for m in p.itermonoms())          # sqrt(3) to degree <= 1
    assert ctx.reduce(p) == p


def test_cosine_reduced_twin_is_the_same_function():
    ctx, [(p, _)] = from_exprs([sp.sin(q1) ** 2 * sp.cos(q1) ** 3 + a * sp.cos(q2) ** 2])
    twin = ctx.reduce(p, fold_cos=True)
    k = len(ctx.pairs)
    assert twin != p and all(m[i] < 2 for m in twin.itermonoms() for i in range(k, 2 * k))
    back, back_twin = ctx.to_expr(p), ctx.to_expr(twin)
    for t1, t2, av in ((0.3, -1.2, 2.0), (2.1, 0.4, -0.5)):
        pt = {q1: t1, q2: t2, a: av}
        assert abs(float(back.subs(pt)) - float(back_twin.subs(pt))) < 1e-12


def test_sqrt_parts_split_square_factors_and_primes():
    assert sqrt_parts(12) == (2, [3])
    assert sqrt_parts(30) == (1, [2, 3, 5])
    assert sqrt_parts(49) == (7, [])
    assert [n for _, _, n in prime_radicals([5, 2])] == [2, 5]


def test_random_points_lie_on_the_circles():
    ctx, _ = from_exprs([sp.sin(q1) + sp.cos(q2) * a])
    pt = ctx.random_point(random.Random(3))
    for s, c in ctx.pairs:
        assert pt[s] ** 2 + pt[c] ** 2 == 1
    assert pt[a].is_Rational


def test_ring_without_generators_is_QQ():
    ctx = TrigContext()
    assert ctx.ring() == sp.QQ and ctx.gens == []
