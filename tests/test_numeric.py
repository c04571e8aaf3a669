"""Numbers: numeric rank with a stated tolerance, compiled evaluation, SVD cross-checks."""
import numpy as np
import pytest
import sympy as sp

from graspsym import models, nullspace
from graspsym.analysis import world_constraints
from graspsym.numeric import compile_batch, compile_matrix, numeric_rank, random_configuration, svd_crosscheck


def test_numeric_rank_states_its_tolerance():
    r, sv, thr = numeric_rank(sp.Matrix([[1, 2], [2, 4 + sp.Rational(1, 10**12)]]))
    assert r == 1 and thr == pytest.approx(1e-9 * sv[0]) and sv[1] < thr
    assert numeric_rank(np.zeros((0, 3)))[0] == 0


def test_compile_batch_matches_one_at_a_time():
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


def test_math_backend_equals_numpy_backend():
    g = models.fingers_on_sphere(3, "HF", symbolic=True)
    syms = sorted(g.A.free_symbols, key=str)
    vals = list(random_configuration(syms, 1).values())
    fn, _ = compile_matrix(g.A, syms)
    fm, _ = compile_matrix(g.A, syms, backend="math")
    assert np.allclose(np.asarray(fn(*vals), dtype=float), fm(*vals), rtol=1e-14, atol=1e-14)
    with pytest.raises(ValueError, match="backend: expected 'numpy', 'math' or 'c', got 'cuda'"):
        compile_matrix(g.A, syms, backend="cuda")


def test_crosscheck_catches_a_wrong_basis():
    g = models.two_finger_disk("HF", symbolic=True)
    ns = nullspace(g.A)
    assert svd_crosscheck(g.A, ns, samples=3)["max_residual"] < 1e-12
    ns.basis[0] = ns.basis[0] + sp.Matrix([1] + [0] * (g.A.cols - 1))
    assert svd_crosscheck(g.A, ns, samples=3)["max_residual"] > 1e-6
