"""Generic rank: modular points, trig identities, floats refused."""
import random

import numpy as np
import pytest
import sympy as sp

from graspsym import numeric_rank, rank
from graspsym.algebra.polymatrix import PolyMatrix
from graspsym.algebra.rank import generic_rank, independent


def test_trig_identity_is_zero_in_rank():
    q = sp.Symbol("q", real=True)
    M = sp.Matrix([[sp.sin(q) ** 2 + sp.cos(q) ** 2 - 1, sp.sin(2 * q) - 2 * sp.sin(q) * sp.cos(q)], [sp.cos(q), 1]])
    assert rank(M) == 1


def test_nonzero_never_taken_for_zero():
    q = sp.Symbol("q", real=True)
    tiny = sp.sin(q) ** 2 + sp.cos(q) ** 2 - 1 + sp.Rational(1, 10**30)
    assert rank(sp.Matrix([[tiny]])) == 1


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


def test_pivots_are_a_nonsingular_block():
    a = sp.Symbol("a")
    M = sp.Matrix([[1, a, 2], [2, 2 * a, 4], [0, 1, a]])
    piv = generic_rank(PolyMatrix.from_matrix(M), 3, 0)
    assert piv.rank == 2 and len(piv.rows) == len(piv.cols) == 2
    assert sp.simplify(M.extract(piv.rows, piv.cols).det()) != 0


def test_independent_over_GF_P():
    P = 101
    assert independent([[1, 2], [2, 4], [0, 1]], P) == [0, 2]


def test_floats_are_refused_with_the_way_out():
    with pytest.raises(TypeError, match="use numeric_rank"):
        rank(sp.Matrix([[1.0, 2.0]]))
