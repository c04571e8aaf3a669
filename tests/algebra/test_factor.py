"""Factoring by splitting off linear variables agrees with SymPy; content and cancellation."""
import random

import sympy as sp
from hypothesis import HealthCheck, given, settings, strategies as st

from graspsym.algebra.convert import from_exprs
from graspsym.algebra.factor import cancel, content_free, factor, gcd, trig_factors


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
