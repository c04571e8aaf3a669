"""Generic rank: modular points, trig identities, floats refused."""
import importlib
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


# -- the points are drawn unpredictably; a seed (or GRASPSYM_SEED) reproduces them -------------------------
def _crafted(seed: int, trials: int = 3):
    """An entry Π (x − aᵢ) that vanishes at the point each trial of ``rank(..., seed=seed)`` draws for x."""
    from graspsym.algebra.polymatrix import mod_point
    x = sp.Symbol("x")
    ctx = PolyMatrix.from_matrix(sp.Matrix([[x]])).ctx            # the ring of any matrix in x alone
    rng = random.Random(seed)
    values = [mod_point(ctx, rng, seed + trial, seed).point[0] for trial in range(trials)]
    return x, sp.Mul(*[x - a for a in values])


def test_a_crafted_entry_defeats_a_known_seed_but_not_the_default(monkeypatch):
    """The rank at random points is a proven lower bound; its upper bound rests on the points being
    unknown to whoever wrote the matrix.  Knowing them (seed 0 given), an entry can vanish at all of them."""
    monkeypatch.delenv("GRASPSYM_SEED", raising=False)
    x, f = _crafted(0)
    assert rank(sp.Matrix([[f]]), seed=0) == 0                             # the known draw is fooled…
    assert rank(sp.Matrix([[f, 0], [0, 1]]), seed=0) == 1
    assert rank(sp.Matrix([[f]])) == 1 and rank(sp.Matrix([[f, 0], [0, 1]])) == 2     # …the default is not
    from graspsym import nullspace
    assert nullspace(sp.Matrix([[f, 0], [0, 1]]), seed=0).rank == 2            # nullspace proves its rank


def test_draws_are_fresh_unless_a_seed_is_asked_for(monkeypatch):
    R = importlib.import_module("graspsym.algebra.rank")      # (the package exports the function rank)
    monkeypatch.delenv(R.SEED_VARIABLE, raising=False)
    (s1, salt1), (s2, salt2) = R.drawn(), R.drawn()
    assert s1 != s2 and salt1 == salt2 == R._PROCESS_SALT                 # fresh points, the process's primes
    assert R.drawn(5) == (5, 5)
    monkeypatch.setenv(R.SEED_VARIABLE, "12")
    assert R.drawn() == (12, 12) and R.drawn(5) == (5, 5)
    x, f = _crafted(12)
    assert rank(sp.Matrix([[f]])) == 0                                    # GRASPSYM_SEED reproduces seed 12's draw
    monkeypatch.setenv(R.SEED_VARIABLE, "twelve")
    with pytest.raises(ValueError, match="GRASPSYM_SEED: expected an integer"):
        R.drawn()
    with pytest.raises(TypeError, match="seed: expected an integer or None"):
        rank(sp.Matrix([[x]]), seed=1.5)


_q = sp.Symbol("q")


@pytest.mark.parametrize("call, message", [
    (lambda: rank(sp.Matrix([[_q, 1]]), trials="x"), "trials: expected a non-negative integer, got 'x'"),
    (lambda: rank(sp.Matrix([[_q, 1]]), trials=-1), "trials: expected a non-negative integer, got -1"),
    (lambda: __import__("graspsym").nullspace(sp.Matrix([[_q, 1]]), trials=2.5), "trials: expected a non-negative"),
    (lambda: __import__("graspsym").nullspace(sp.Matrix([[_q, 1]]), blocks="x"), "blocks: expected a list"),
    (lambda: __import__("graspsym").nullspace(sp.Matrix([[_q, 1]]), blocks=[([0], [5])]), r"blocks\[0\]: expected "
     r"columns indices in 0..1"),
    (lambda: __import__("graspsym").singular_set(sp.Matrix([[_q, 1]]), trials=[3]), "trials: expected"),
])
def test_bad_trials_and_blocks_are_named(call, message):
    """A count or a block layout that is not one: refused with the argument named, not a TypeError from inside."""
    with pytest.raises((TypeError, ValueError), match=message) as info:
        call()
    assert type(info.value).__module__ == "graspsym.errors"
