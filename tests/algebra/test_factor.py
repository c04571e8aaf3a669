"""Factoring by splitting off linear variables agrees with SymPy; in FLINT as converted; content and cancellation."""
import random

import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings, strategies as st

from graspsym import models
from graspsym.algebra import flintring
from graspsym.algebra.convert import from_exprs
from graspsym.algebra.factor import cancel, content_free, factor, gcd, trig_factors, trig_factors_in


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 10**6))
def test_factor_agrees_with_sympy(seed):
    R, x, y, z, w = sp.ring("x y z w", sp.QQ)
    rnd = random.Random(seed)

    def rp():
        return sum(rnd.randint(-3, 3) * x**rnd.randint(0, 2) * y**rnd.randint(0, 1) * z**rnd.randint(0, 2)
                   * w**rnd.randint(0, 1) for _ in range(3)) + rnd.randint(1, 2)

    p = rp() * rp() * (rp() ** 2 if seed % 3 == 0 else R.one) * sp.QQ(rnd.randint(1, 5), rnd.randint(1, 5))
    c, fs = factor(p)
    prod = R(c)
    for f, e in fs:
        prod *= f**e
    assert prod == p
    c2, fs2 = p.factor_list()
    norm = lambda f: f if f.LC > 0 else -f
    assert sorted((str(norm(f)), e) for f, e in fs) == sorted((str(norm(f)), e) for f, e in fs2)


def test_gcd_in_the_subring():
    R, x, y, z = sp.ring("x y z", sp.QQ)
    g = gcd((x + y) * (z - 1) * 2, (x + y) * (z + 3) / 3)
    assert g in (x + y, -(x + y))


def test_trig_factors_prefer_the_representative_that_splits():
    t2, t3 = sp.symbols("t2 t3", real=True)
    det = sp.sin(t3) * (sp.cos(t2) + sp.cos(t2 + t3))
    ctx, [(p, _)] = from_exprs([sp.expand_trig(det)])
    coeff, fs = trig_factors(p, ctx)
    shown = [ctx.to_expr(f) for f, _ in fs]
    assert sp.sin(t3) in shown and len(fs) == 2


def test_content_free_and_cancel():
    D = sp.QQ[sp.symbols("x y")]
    x, y = D.gens
    v = content_free([2 * x * y, -4 * x, D.zero], D)
    assert v == [y, -2, D.zero] or v == [-y, 2, D.zero]
    nums, den = cancel([x * y, x**2], x * (y + 1), D)
    assert den == y + 1 and nums == [y, x]


def _held_entries(grasp):
    """``(ctx, entries)``: the kernel entries of the grasp's nullspace still held in FLINT (Pending)."""
    from graspsym.algebra import flintring
    from graspsym.algebra import nullspace
    from graspsym.grasping.analysis import world_constraints
    Aw, blocks = world_constraints(grasp)
    pm, k, _ = nullspace(Aw, blocks=blocks)._source
    return pm.ctx, [x for vec in k.vectors for x, _ in vec if isinstance(x, flintring.Pending)]


@pytest.mark.skipif(not flintring.enabled(), reason="the FLINT path is off")
@pytest.mark.parametrize("build, folds", [
    (lambda: models.fingers_on_sphere(3, "HF", True, symbolic_lengths=True), True),   # lengths among the generators
    (lambda: models.fingers_on_sphere(5, "HF", True), True),                          # cos(2π/5): a constant's relation
    (lambda: models.fingers_on_sphere(3, ["HF", "SF", "PwoF"], True, joints=4), True),
    (lambda: models.two_finger_disk("HF", symbolic=True), False)])                    # planar: no c² to fold
def test_factors_held_in_flint_are_those_of_the_converted_element(build, folds):
    ctx, held = _held_entries(build())
    assert len(held) >= 10
    folded = 0
    for x in held:
        coeff, ring, fs = trig_factors_in(x.arith, x.f, ctx)
        c2, fs2 = trig_factors(x.force(), ctx)
        assert coeff == c2
        assert sorted(((ring.back(g), e) for g, e in fs), key=str) == sorted(fs2, key=str)
        twin = ctx.fold_cos_in(x.arith, x.f)
        assert x.arith.back(twin) == ctx.reduce(x.force(), fold_cos=True)
        folded += twin != x.f
    assert bool(folded) == folds                   # the cosine-reduced twin was tried where there is one


@pytest.mark.skipif(not flintring.enabled(), reason="the FLINT path is off")
def test_held_trig_factors_prefer_the_representative_that_splits():
    t2, t3 = sp.symbols("t2 t3", real=True)
    ctx, [(p, _)] = from_exprs([sp.expand_trig(sp.sin(t3) * (sp.cos(t2) + sp.cos(t2 + t3)))])
    F = ctx.arith([p])
    coeff, ring, fs = trig_factors_in(F, F.to(p), ctx)
    assert sp.sin(t3) in [ctx.to_expr(ring.back(g)) for g, _ in fs] and len(fs) == 2


@pytest.mark.skipif(not flintring.enabled(), reason="the FLINT path is off")
def test_factors_split_off_by_linear_generators_are_flints_factors():
    """``factor_in`` splits f = a·x + b by gcd(a, b) while f is linear in some generator x, and leaves the rest
    to FLINT's factoriser: the same coefficient and factors as FLINT's alone, for products of random
    polynomials (linear and not, repeated factors, reduced modulo the circle or not)."""
    from graspsym.algebra.factor import factor_in
    q = sp.symbols("q1:4", real=True)
    ctx, _ = from_exprs([sum(sp.sin(x) + sp.cos(x) for x in q) + sp.Symbol("l", positive=True) + sp.sqrt(2)])
    R, F = ctx.ring(), ctx.flint()
    rng = random.Random(3)

    def rnd():
        return R({tuple(rng.randint(0, 2) if rng.random() < 0.3 else 0 for _ in range(R.ngens)):
                  sp.QQ(rng.randint(-9, 9) or 1, rng.randint(1, 3)) for _ in range(rng.randint(1, 5))})
    split = 0
    for t in range(80):
        p = R(sp.QQ(rng.randint(1, 5), rng.randint(1, 7)) * (-1) ** t)
        for _ in range(rng.randint(1, 4)):
            p *= rnd() ** rng.choice([1, 1, 2])
        p = ctx.reduce(p) if t % 2 else p
        ring, g = F.cut_to_used(F.to(p))
        c, fs = factor_in(ring, g)
        c2, fs2 = ring.factor_in(g)
        assert c == c2 and sorted((str(h), e) for h, e in fs) == sorted((str(h), e) for h, e in fs2)
        split += any(d == 1 for d in g.degrees())
    assert split > 40
