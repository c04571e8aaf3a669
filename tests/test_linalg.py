"""The exact engine under the analysis: conversion, reduction, factoring, modular ranks, structured kernels."""
import random

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings, strategies as st, HealthCheck

from graspsym import models, nullspace, rank
from graspsym.analysis import world_constraints
from graspsym.exact import TrigContext, is_zero
from graspsym.linalg import _Expr, _block_kernel, _factor, _modular_roots, PolyMatrix, numeric_rank
from graspsym.numeric import svd_crosscheck

q1, q2, q3, a, b = sp.symbols("q1 q2 q3 a b", real=True)


@pytest.mark.parametrize("expr", [
    sp.sin(q1 + q2) * a - sp.cos(2 * q1 - q3) * b**2,
    sp.sqrt(3) * sp.cos(q1 + q2 + q3) ** 3 + sp.sin(-q2) / 2,
    (a * sp.sin(3 * q1) - sp.sqrt(2) ** 3 * sp.cos(q2)) ** 2,
    sp.Rational(7, 3) * a * b + sp.sin(q1) ** 4,
])
def test_direct_conversion_equals_the_function(expr):
    ctx = TrigContext.from_exprs([expr])
    assert ctx.polys, "the direct converter should handle this grammar"
    back = ctx.to_expr(ctx.polys[0])
    assert is_zero(sp.expand_trig(back - expr))
    # and numerically, at a random point
    pt = {q1: 0.3, q2: -1.1, q3: 2.0, a: 0.7, b: -1.3}
    assert abs(complex(back.subs(pt)) - complex(expr.subs(pt))) < 1e-12


def test_outside_the_grammar_falls_back():
    ctx = TrigContext.from_exprs([sp.sin(q1 / 2) + sp.pi])
    assert not ctx.polys and ctx.angles == [q1 / 2]


def test_reduction_is_a_normal_form():
    ctx = TrigContext.from_exprs([sp.sin(q1) ** 5 * sp.cos(q2) + sp.sqrt(3) * sp.sin(q2) ** 4])
    p = ctx.polys[0]
    k = len(ctx.pairs)
    assert all(m[i] < 2 for m in p.itermonoms() for i in range(k))
    assert all(m[-1] < 2 for m in p.itermonoms())          # sqrt(3) to degree <= 1
    assert ctx.reduce(p) == p


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 10**6))
def test_factor_agrees_with_sympy(seed):
    R, x, y, z, w = sp.ring("x y z w", sp.QQ)
    rnd = random.Random(seed)

    def rp():
        return sum(rnd.randint(-3, 3) * x**rnd.randint(0, 2) * y**rnd.randint(0, 1) * z**rnd.randint(0, 2)
                   * w**rnd.randint(0, 1) for _ in range(3)) + rnd.randint(1, 2)

    p = rp() * rp() * (rp() ** 2 if seed % 3 == 0 else R.one) * sp.QQ(rnd.randint(1, 5), rnd.randint(1, 5))
    c, fs = _factor(p)
    prod = R(c)
    for f, e in fs:
        prod *= f**e
    assert prod == p
    c2, fs2 = p.factor_list()
    norm = lambda f: f if f.LC > 0 else -f
    assert sorted((str(norm(f)), e) for f, e in fs) == sorted((str(norm(f)), e) for f, e in fs2)


def test_radicals_are_square_roots_of_primes():
    # sqrt(6) = sqrt(2) sqrt(3) and sqrt(12) = 2 sqrt(3): only r_2, r_3 are generators, so the
    # normal form is unique and sqrt(2)*sqrt(3) - sqrt(6) reduces to zero
    ctx = TrigContext.from_exprs([sp.sqrt(2) * a + sp.sqrt(3) + sp.sqrt(6) + sp.sqrt(12)])
    assert [n for _, _, n in ctx.radicals] == [2, 3]
    assert is_zero(sp.Mul(sp.sqrt(2), sp.sqrt(3), evaluate=False) - sp.sqrt(6))
    for P in (2**61 - 1, 2**59 - 55, 2**57 - 13):
        r = _modular_roots(ctx, P)
        if r is not None:
            assert [x * x % P for x in r] == [2, 3]


def test_dependent_radicals_rank_and_nullspace():
    M = sp.Matrix([[sp.sqrt(2), sp.sqrt(3) * a], [1, sp.sqrt(6) * a / 2]])
    assert rank(M) == 1
    (v,) = nullspace(M).basis
    assert (M * v).applyfunc(lambda e: sp.expand(e)) == sp.zeros(2, 1)


@pytest.mark.parametrize("seed", range(4))
def test_modular_rank_matches_numeric_rank(seed):
    rnd = random.Random(seed)
    qs = sp.symbols("t1:4", real=True)
    rows = [[rnd.randint(-2, 2) * sp.sin(rnd.choice(qs)) + rnd.randint(-2, 2) * sp.cos(rnd.choice(qs)) for _ in range(5)]
            for _ in range(3)]
    rows.append([rows[0][j] * sp.cos(qs[0]) - rows[1][j] * sp.sin(qs[1]) for j in range(5)])   # dependent row
    M = sp.Matrix(rows)
    f = sp.lambdify(qs, M, "numpy")
    r_num = numeric_rank(np.array(f(0.37, -1.21, 2.03), dtype=float))[0]
    assert rank(M) == r_num <= 3


def _exact_point_check(A, basis, seed=0):
    """A·v at an exact rational point of the circles, evaluated through cse (exact numbers)."""
    rng = random.Random(seed)
    angles = sorted({f.args[0] for e in list(A) + [x for v in basis for x in v] for f in e.atoms(sp.sin, sp.cos)},
                    key=sp.default_sort_key)
    rep = {}
    for ang in angles:
        t = sp.Rational(rng.randint(1, 9), rng.randint(1, 9))
        rep[sp.sin(ang)] = 2 * t / (1 + t**2)
        rep[sp.cos(ang)] = (1 - t**2) / (1 + t**2)
    B = sp.Matrix.hstack(*basis)
    subs, (Bc,) = sp.cse([B])
    values = {}
    for sym, e in subs:
        values[sym] = sp.expand(e.xreplace(rep).xreplace(values))
    Bx = Bc.xreplace(rep).xreplace(values).applyfunc(sp.expand)
    return (A.xreplace(rep) * Bx).applyfunc(lambda e: sp.expand(sp.radsimp(e)))


def test_soft_fingers_on_a_sphere_structured_kernel():
    # three 3R fingers with soft contacts, every joint angle symbolic: the coupling system's
    # minors mix all three fingers and are kept unexpanded (this case did not finish in 150 s
    # when expanded)
    g = models.fingers_on_sphere(3, "SF", symbolic=True)
    Aw, blocks = world_constraints(g)
    ns = nullspace(Aw, blocks=blocks)
    assert ns.nullity == 3 and ns.rank == rank(g.A) == 12
    pm = PolyMatrix(Aw)
    basis_ring = _block_kernel(pm, blocks, 3, 0)[0]
    assert any(isinstance(num, _Expr) for vec in basis_ring for num, _ in vec)
    check = svd_crosscheck(g.A, ns, samples=4)
    assert check["max_residual"] <= 1e-12 and check["nullity_agrees"]
    assert _exact_point_check(g.A, ns.basis) == sp.zeros(g.A.rows, ns.nullity)
    assert "adjugate" in ns.verified


def test_mixed_contacts_symbolic():
    g = models.fingers_on_sphere(3, ["HF", "SF", "PwoF"], symbolic=True)
    Aw, blocks = world_constraints(g)
    ns = nullspace(Aw, blocks=blocks)
    assert ns.nullity == g.A.cols - rank(g.A)
    check = svd_crosscheck(g.A, ns, samples=4)
    assert check["max_residual"] <= 1e-12 and check["nullity_agrees"]


def test_compile_batch_matches_one_at_a_time():
    from graspsym.numeric import compile_batch, compile_matrix, random_configuration
    g = models.two_finger_disk("HF", symbolic=True)
    Aw, blocks = world_constraints(g)
    B = nullspace(Aw, blocks=blocks).matrix()
    syms = sorted(g.A.free_symbols | B.free_symbols, key=str)
    f1, _ = compile_matrix(B, syms)
    fb, _ = compile_batch(B, syms, chunk=3)           # several chunks
    V = np.array([list(random_configuration(syms, k).values()) for k in range(7)])    # in the order of syms
    batch = fb(V)
    assert batch.shape == (7,) + B.shape
    for k in range(7):
        assert np.allclose(batch[k], np.asarray(f1(*V[k]), dtype=float), rtol=1e-13, atol=1e-13)
    with pytest.raises(ValueError, match="values: expected an array of shape"):
        fb(V[:, :-1])


def test_nested_radicals_get_a_clear_error():
    M = sp.Matrix([[sp.cos(2 * sp.pi / 5) * a, sp.sin(2 * sp.pi / 5)], [1, a]])
    with pytest.raises(ValueError, match=r"M\[0, 1\].*Nested radicals"):
        nullspace(M)


def test_math_backend_equals_numpy_backend():
    from graspsym.numeric import compile_matrix, random_configuration
    g = models.fingers_on_sphere(3, "HF", symbolic=True)
    syms = sorted(g.A.free_symbols, key=str)
    vals = list(random_configuration(syms, 1).values())
    fn, _ = compile_matrix(g.A, syms)
    fm, _ = compile_matrix(g.A, syms, backend="math")
    assert np.allclose(np.asarray(fn(*vals), dtype=float), fm(*vals), rtol=1e-14, atol=1e-14)
    with pytest.raises(ValueError, match="backend: expected 'numpy' or 'math', got 'c'"):
        compile_matrix(g.A, syms, backend="c")


def test_large_pivot_block_uses_elimination():
    # a pivot block larger than Cramer's limit (7): fraction-free elimination in the subring
    from graspsym.linalg import CRAMER_MAX
    n = CRAMER_MAX + 2
    rnd = random.Random(5)
    M = sp.Matrix(n - 1, n, lambda i, j: rnd.randint(-2, 2) + (sp.cos(q1) if i == j == 0 else 0)
                  + (a * sp.sin(q2) if (i, j) == (3, 4) else 0))
    ns = nullspace(M)
    assert ns.rank == n - 1 and ns.nullity == 1
    (v,) = ns.basis
    assert (M * v).applyfunc(lambda e: sp.expand(sp.expand_trig(e))) == sp.zeros(n - 1, 1)


def test_unexpanded_and_expanded_kernels_span_the_same_space(monkeypatch):
    from graspsym import linalg
    from graspsym.numeric import random_configuration
    g = models.fingers_on_sphere(3, "HF", symbolic=True)
    trees = nullspace(g.G)                       # 6x9 with symbolic fingertips: minors pass the limit
    monkeypatch.setattr(linalg, "EXPAND_LIMIT", 10**9)
    expanded = nullspace(g.G)
    assert trees.nullity == expanded.nullity == 3
    syms = sorted(g.G.free_symbols, key=str)
    fT = sp.lambdify(syms, trees.matrix())
    fX = sp.lambdify(syms, expanded.matrix())
    for seed in range(3):
        vals = list(random_configuration(syms, seed).values())
        T, X = np.array(fT(*vals), dtype=float), np.array(fX(*vals), dtype=float)
        assert np.linalg.matrix_rank(np.hstack([T, X]), tol=1e-9) == 3


def test_analyze_symbolic_soft_finger_hand():
    from graspsym import analyze
    a = analyze(models.fingers_on_sphere(3, "SF", symbolic=True))
    # each 3-joint finger cannot produce the 4 components a soft contact transmits: one load per
    # finger is carried by the structure; 12 contact components on 6 object freedoms: 6 internal forces
    assert a.dim == {"N(A)": 3, "N(J)": 0, "N(G^T)": 0, "N(G)": 6, "N(J^T)": 3}
    assert a.classes == ["graspable", "defective"]
