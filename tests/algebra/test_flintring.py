"""The FLINT path gives the same ring elements as the pure-SymPy path: normal forms, gcds, factors, nullspaces."""
import random

import pytest
import sympy as sp

from graspsym import models
from graspsym.algebra import flintring, nullspace
from graspsym.algebra.convert import from_exprs
from graspsym.algebra.factor import factor, gcd
from graspsym.algebra.polymatrix import mod_point
from graspsym.grasping.analysis import world_constraints

pytestmark = pytest.mark.skipif(not flintring.enabled(), reason="python-flint is not installed (or switched off)")

a, b, l = sp.symbols("a b l", real=True)
# sin/cos of two angles, a length, √2 and √3, cos(2π/5) and cos(π/7) (cyclotomic), and an algebraic cube root
EXPRS = [sp.sin(a) ** 3 * sp.cos(b) + sp.sqrt(2) * sp.sin(b) ** 2 * l + sp.cos(2 * sp.pi / 5) * sp.sin(a + b),
         sp.sqrt(3) * sp.cos(a) ** 2, sp.cos(sp.pi / 7), sp.cbrt(2) * l]


def _random_polys(R, n, seed):
    rng = random.Random(seed)
    out = []
    for _ in range(n):
        p = R.zero
        for _ in range(6):
            m = R.one * sp.QQ(rng.randint(-9, 9), rng.randint(1, 5))
            for g in R.gens:
                m *= g ** rng.randint(0, 4)
            p += m
        out.append(p)
    return out


def test_normal_forms_agree():
    ctx, _ = from_exprs(EXPRS)
    assert ctx.radicals and ctx.u is not None and ctx.algebraics     # every kind of relation is exercised
    for p in _random_polys(ctx.ring(), 200, 3):
        with flintring.disabled():
            plain, plain_cos = ctx.reduce(p), ctx.reduce(p, fold_cos=True)
        assert ctx.reduce(p) == plain
        assert ctx.reduce(p, fold_cos=True) == plain_cos         # the other representative, c² → 1 − s²


def test_normal_forms_and_factors_in_the_ring_of_the_generators_used_agree():
    """Elements using a few of many generators are folded and factored in FLINT's ring of those
    (each angle's s with its c): the same elements as the pure-SymPy path in the full ring."""
    th = sp.symbols("t1:9", real=True)
    ctx, _ = from_exprs([sp.sin(t) for t in th] + [sp.sqrt(2) * sp.cos(th[0])])
    R = ctx.ring()
    k = len(ctx.pairs)
    rng = random.Random(5)
    cut = 0
    for _ in range(60):
        angles = rng.sample(range(k), 2)
        gens = [R.gens[j] for j in angles] + [R.gens[k + j] for j in angles[:1]] + [R.gens[-1]]
        p = R.zero
        for _ in range(20):                           # more than trig._SMALL terms: FLINT folds them
            m = R.one * sp.QQ(rng.randint(-9, 9), rng.randint(1, 5))
            for g in gens:
                m *= g ** rng.randint(0, 3)
            p += m
        q = p * (R.gens[angles[0]] + R.gens[k + angles[1]])
        with flintring.disabled():
            plain, plain_cos, f0 = ctx.reduce(q), ctx.reduce(q, fold_cos=True), factor(ctx.reduce(q))
        assert ctx.reduce(q) == plain and ctx.reduce(q, fold_cos=True) == plain_cos
        assert factor(ctx.reduce(q)) == f0
        cut += ctx._flint_for([q]) is not ctx.flint()
    assert cut == 60                                  # each went through a cut ring


def test_sub_ring_conversions_round_trip_and_relabel_as_the_full_ring():
    """A sub-ring's element goes back to the full ring with its exponents in place (read in C),
    and a form met in one ring is relabelled into another (the smallest ring's form is used, a
    sub-ring reading a full-ring element's own exponents): the same elements either way."""
    th = sp.symbols("t1:7", real=True)
    ctx, _ = from_exprs([sp.sin(t) for t in th] + [sp.sqrt(2) * sp.cos(th[0])])
    R, full = ctx.ring(), ctx.flint()
    k = len(ctx.pairs)
    rng = random.Random(11)
    for _ in range(30):
        idx = sorted(rng.sample(range(k), 3))
        idx = sorted(idx + [k + j for j in idx] + [len(R.gens) - 1])
        sub = full.sub(tuple(idx))
        p = R.zero
        for _ in range(8):
            m = R.one * sp.QQ(rng.randint(-9, 9), rng.randint(1, 5))
            for i in idx:
                m *= R.gens[i] ** rng.randint(0, 3)
            p += m
        assert sub.back(sub.to(p)) == p and full.back(full.to(p)) == p
        with flintring.memo():
            q = sub.back(sub.to(p) * 3)                # q's form is in the sub-ring
            assert full.to(q) == full._convert(3 * p)  # relabelled from it
            r = full.back(full.to(p) * 5)              # r's form is in the full ring
            assert sub.to(r) == sub._convert(5 * p)


def test_gcd_and_factor_agree():
    R, x, y, z = sp.ring("x y z", sp.QQ)
    rng = random.Random(1)

    def poly():
        return sum((sp.QQ(rng.randint(-5, 5), rng.randint(1, 4)) * x ** rng.randint(0, 2) * y ** rng.randint(0, 2)
                    * z ** rng.randint(0, 1) for _ in range(4)), R.zero)
    checked = 0
    for _ in range(150):
        p, q, c = poly(), poly(), poly()
        if p.is_ground or q.is_ground or not c:
            continue
        A, B = p * c, q * c
        with flintring.disabled():
            g0, f0 = gcd(A, B), factor(A)
        assert gcd(A, B) == g0
        assert factor(A) == f0
        checked += 1
    assert checked > 100


def test_modular_values_agree():
    ctx, fr = from_exprs(EXPRS)
    polys = _random_polys(ctx.ring(), 20, 5) + [n for n, _ in fr]
    for trial in range(3):
        point = mod_point(ctx, random.Random(trial), trial)
        fast = [point.value(p) for p in polys]
        with flintring.disabled():
            assert [point.value(p) for p in polys] == fast


@pytest.mark.parametrize("grasp", [
    lambda: models.fingers_on_sphere(3, "HF", symbolic=True),
    lambda: models.fingers_on_sphere(3, "SF", symbolic=True, joints=4),
    lambda: models.two_finger_disk("HF", symbolic=True),
], ids=["3x3R HF", "3x4R SF", "planar disk, lengths symbolic"])
def test_nullspaces_agree(grasp):
    g = grasp()
    Aw, blocks = world_constraints(g)
    fast = nullspace(Aw, blocks=blocks)
    with flintring.disabled():
        plain = nullspace(Aw, blocks=blocks)
        plain_basis, plain_minor = plain.basis, plain.pivot_minor
    assert (fast.rank, fast.basis, fast.pivot_minor) == (plain.rank, plain_basis, plain_minor)


def test_whole_matrix_kernel_agrees():
    M = sp.Matrix([[sp.cos(a), sp.sin(a) * sp.sqrt(2), l, 1], [sp.sin(a + b), sp.cos(b), 0, l * sp.cos(a)],
                   [sp.cos(a) + sp.sin(a + b), sp.sin(a) * sp.sqrt(2) + sp.cos(b), l, 1 + l * sp.cos(a)]])
    fast = nullspace(M)
    with flintring.disabled():
        plain = nullspace(M)
        plain_basis = plain.basis
    assert fast.rank == plain.rank == 2 and fast.basis == plain_basis
