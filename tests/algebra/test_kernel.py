"""Kernels in the ring: the Kernel record, expanded vs unexpanded minors, verification."""
import numpy as np
import sympy as sp

from graspsym import models, nullspace
from graspsym.algebra import minors
from graspsym.algebra.kernel import Kernel, kernel, spot_check, verify
from graspsym.algebra.polymatrix import PolyMatrix
from graspsym.numeric import random_configuration

from .digits import value_at

q, a = sp.symbols("q a", real=True)


def test_kernel_is_a_typed_record_with_a_list_of_minors():
    M = sp.Matrix([[sp.cos(q), sp.sin(q), a], [1, 0, 1]])
    pm = PolyMatrix.from_matrix(M)
    k = kernel(pm, 3, 0)
    assert isinstance(k, Kernel) and k.rank == 2 and len(k.vectors) == 1
    assert isinstance(k.minors, list) and len(k.minors) == 1
    assert all(len(entry) == 2 for entry in k.vectors[0])          # (numerator, denominator) pairs
    assert verify(pm, k.vectors) and spot_check(pm, k.vectors, 0)


def test_verification_rejects_a_wrong_vector():
    M = sp.Matrix([[sp.cos(q), sp.sin(q)]])
    pm = PolyMatrix.from_matrix(M)
    R = pm.ring
    c, s = (R.gens[i] for i in (1, 0))
    right = [[(-s, R.one), (c, R.one)]]
    wrong = [[(s, R.one), (c, R.one)]]
    assert verify(pm, right) and spot_check(pm, right, 0)
    assert not verify(pm, wrong) and not spot_check(pm, wrong, 0)


def test_unexpanded_and_expanded_kernels_span_the_same_space(monkeypatch):
    """The same kernels with every minor expanded (default) and kept unexpanded (a limit of 20 terms)."""
    for M, nullity in ((models.fingers_on_sphere(2, "SF", symbolic=True).G, 2),
                       (models.two_finger_disk("HF", symbolic=True).A, 3)):
        expanded = nullspace(M)
        monkeypatch.setattr(minors, "EXPAND_LIMIT", 20)
        trees = nullspace(M)
        monkeypatch.setattr(minors, "EXPAND_LIMIT", 400)
        assert trees.nullity == expanded.nullity == nullity
        assert trees.matrix() != expanded.matrix()                 # the limit really took the other route
        syms = sorted(M.free_symbols, key=str)
        fT = sp.lambdify(syms, trees.matrix())
        fX = sp.lambdify(syms, expanded.matrix())
        fM = sp.lambdify(syms, M)
        for seed in range(3):
            vals = list(random_configuration(syms, seed).values())
            T, X = np.array(fT(*vals), dtype=float), np.array(fX(*vals), dtype=float)
            assert np.allclose(np.array(fM(*vals), dtype=float) @ T, 0, atol=1e-9)
            assert np.linalg.matrix_rank(np.hstack([T, X]), tol=1e-9) == nullity


def test_structured_kernel_refuses_a_point_that_missed_the_rank(monkeypatch):
    """The dependent rows of an unexpanded (Cramer) kernel are proved zero in the context's arithmetic
    (FLINT when on): a pivot block one short of the rank leaves a dependent row that does not vanish,
    and the attempt is refused (None), so no basis of the wrong nullity comes out."""
    from graspsym.algebra import kernel as kmod
    from graspsym.algebra.rank import Pivots
    M = sp.Matrix([[sp.cos(q), sp.sin(q), a], [1, 0, 1], [sp.cos(q) + 1, sp.sin(q), a + 1]])   # rank 2
    pm = PolyMatrix.from_matrix(M)
    right = kmod._structured_attempt(pm, 3, 0)
    assert right is not None and right.rank == 2 and len(right.vectors) == 1
    monkeypatch.setattr(kmod, "generic_rank", lambda *args: Pivots(1, [2], [1]))    # rank 1 at an unlucky point
    assert kmod._structured_attempt(pm, 3, 0) is None


def _dependent_dense(rows, cols, rank, seed):
    """A dense trigonometric matrix whose last rows are combinations of a few of the first (trigonometric
    coefficients): as benchmarks/chains.py's dense Jacobians, smaller."""
    import random
    rng = random.Random(seed)
    t = sp.symbols("t1:6", real=True)
    pick = lambda: t[rng.randrange(len(t))]
    entry = lambda: (rng.choice([-2, 1, 3]) * sp.cos(pick()) * sp.cos(pick()) + rng.choice([-1, 2]) * sp.sin(pick() + pick())
                     + rng.randint(-2, 2))
    A = sp.Matrix(rank, cols, lambda i, j: entry())
    extra = [(sp.cos(t[k]) * A.row(k % rank) - 2 * A.row((k + 1) % rank)).applyfunc(sp.expand) for k in range(rows - rank)]
    return sp.Matrix.vstack(A, *extra)


def _checked_at_40_digits(M, basis, nullity, seed, spanning=False):
    """M·N ≈ 0 relative to 1e-30 at a random point, N of full column rank, nullity as M's SVD there
    (``spanning``: N has more columns than the nullity, and rank nullity)."""
    import mpmath
    import random
    rng = random.Random(seed)
    with mpmath.workdps(40):
        syms = sorted(M.free_symbols, key=str)
        point = {s: sp.Rational(rng.randint(-150, 150), 100) for s in syms}
        memo = {x: mpmath.mpf(v.p) / v.q for x, v in point.items()}
        num = lambda X: mpmath.matrix([[value_at(e, memo) for e in X.row(i)] for i in range(X.rows)])
        Mn, Nn = num(M), num(sp.Matrix.hstack(*basis))
        sM, sN = mpmath.svd_r(Mn, compute_uv=False), mpmath.svd_r(Nn, compute_uv=False)
        assert M.cols - sum(1 for x in sM if x > mpmath.mpf(10) ** -30 * max(sM)) == nullity
        if spanning:
            assert sum(1 for x in sN if x > mpmath.mpf(10) ** -30 * max(sN)) == nullity < len(basis)
        else:
            assert min(sN) > mpmath.mpf(10) ** -20 * max(sN) and len(basis) == nullity
        assert mpmath.mnorm(Mn * Nn, "f") < mpmath.mpf(10) ** -30 * mpmath.mnorm(Mn, "f") * mpmath.mnorm(Nn, "f")


def test_dependent_rows_are_proven_combinations_of_a_few_pivot_rows(monkeypatch):
    """Unexpanded (Cramer) kernels of rank-deficient dense matrices: each dependent row is proven a combination
    of two of the three pivot rows by a short exact null vector, and the basis is the one the old route (every
    dependent row multiplied out with the minors) gives; both checked at 40 digits."""
    from graspsym.algebra import kernel as kmod
    monkeypatch.setattr(minors, "EXPAND_LIMIT", 20)              # the unexpanded route, as a larger matrix takes
    calls = []
    real = kmod.combinations_proven
    spy = lambda E, rows, cols, dependent, *rest: calls.append((set(dependent), real(E, rows, cols, dependent, *rest))) \
        or calls[-1][1]
    for rows, cols, rank, seed in ((4, 5, 3, 1), (5, 6, 3, 2), (4, 6, 3, 3)):
        M = _dependent_dense(rows, cols, rank, seed)
        calls.clear()
        monkeypatch.setattr(kmod, "combinations_proven", spy)
        new = nullspace(M, seed=seed)
        assert calls and all(dep == proven for dep, proven in calls) and new.rank == rank
        monkeypatch.setattr(kmod, "combinations_proven", lambda *args: set())
        old = nullspace(M, seed=seed)
        assert old.rank == rank and new.pivot_rows == old.pivot_rows and new.pivot_cols == old.pivot_cols
        assert sp.expand(new.matrix() - old.matrix()) == sp.zeros(cols, cols - rank)   # the same Cramer vectors
        _checked_at_40_digits(M, new.basis, cols - rank, seed)


def test_a_row_that_is_no_combination_is_not_proven_one():
    """combinations_proven on rows that are independent (a pivot block one short, as an unlucky point would
    give) or on a row changed by a term that vanishes at no point: not proven, never a proof."""
    from graspsym.algebra.kernel import combinations_proven
    M = _dependent_dense(4, 5, 3, 1)
    pm = PolyMatrix.from_matrix(M)
    assert combinations_proven(pm, [0, 1, 2], [0, 1, 2], [3], 0) == {3}
    assert combinations_proven(pm, [0, 1], [0, 1], [2, 3], 0) == set()    # row 2 is independent of rows 0, 1
    t1 = sp.Symbol("t1", real=True)
    bent = PolyMatrix.from_matrix(M.row_insert(4, M.row(3) + sp.Matrix([[0, 0, 0, 0, sp.sin(t1) ** 2 / 10**12]])))
    assert combinations_proven(bent, [0, 1, 2], [0, 1, 2], [3, 4], 0) == {3}


def test_free_columns_combining_a_few_pivot_columns_get_their_short_vectors(monkeypatch):
    """A dense matrix with a repeated column and one that is cos t1 · column 0 + column 1: the unexpanded route
    gives the vectors e2 − e4 and (cos t1, 1, 0, 0, 0, −1), proven on every row, not Cramer's r x r minors
    times them; the same span as Cramer's (the old route), both checked at 40 digits."""
    from graspsym.algebra import kernel as kmod
    monkeypatch.setattr(minors, "EXPAND_LIMIT", 20)
    t1 = sp.Symbol("t1", real=True)
    A = _dependent_dense(4, 4, 4, 5)
    M = A.row_join(A.col(2)).row_join((sp.cos(t1) * A.col(0) + A.col(1)).applyfunc(sp.expand))
    new = nullspace(M, seed=3)
    assert new.rank == 4 and new.pivot_cols == [0, 1, 2, 3]
    short = {(0, 0, 1, 0, -1, 0), (sp.cos(t1), 1, 0, 0, 0, -1)}
    assert all(tuple(v) in short or tuple(-v) in short for v in new.basis) and len(new.basis) == 2
    _checked_at_40_digits(M, new.basis, 2, 3)
    monkeypatch.setattr(kmod, "short_vectors", lambda *args: {})
    old = nullspace(M, seed=3)
    assert old.rank == 4 and old.pivot_cols == new.pivot_cols
    _checked_at_40_digits(M, old.basis, 2, 3)
    _checked_at_40_digits(M, old.basis + new.basis[:1], 2, 3, spanning=True)     # one span


def test_a_column_that_is_no_combination_gets_no_short_vector():
    """short_vectors on a column changed by a term that vanishes nowhere, or read over a block short of the
    rank: no vector (the exact check on every row refuses the wrong ones)."""
    from graspsym.algebra.kernel import short_vectors
    t1 = sp.Symbol("t1", real=True)
    A = _dependent_dense(4, 4, 4, 5)
    M = A.row_join(A.col(2) + sp.Matrix([0, 0, 0, sp.sin(t1) ** 2 / 10**12])).row_join(A.col(1))
    pm = PolyMatrix.from_matrix(M)
    assert set(short_vectors(pm, [0, 1, 2, 3], [0, 1, 2, 3], [4, 5], 0)) == {5}   # column 4 is not column 2
    assert short_vectors(pm, [0, 1], [0, 1], [2], 0) == {}                # a block short of the rank
