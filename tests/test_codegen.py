"""Closed forms compiled to C agree with SymPy's own evaluation, and refuse bad calls clearly."""
import numpy as np
import pytest
import sympy as sp

from graspsym import codegen, models
from graspsym.algebra import nullspace
from graspsym.analysis import world_constraints
from graspsym.numeric import compile_batch, compile_matrix, random_configuration

pytestmark = pytest.mark.skipif(codegen.compiler() is None, reason="no C compiler")


@pytest.fixture(autouse=True)
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("GRASPSYM_CACHE", str(tmp_path))


def _basis():
    g = models.fingers_on_sphere(3, "HF", symbolic=True)
    Aw, blocks = world_constraints(g)
    B = nullspace(Aw, blocks=blocks).matrix()
    return g, B, sorted(g.A.free_symbols | B.free_symbols, key=str)


def test_compiled_basis_matches_sympy_and_spans_the_nullspace():
    g, B, syms = _basis()
    one, _ = compile_matrix(B, syms, backend="c")
    many, _ = compile_batch(B, syms, backend="c")
    points = [random_configuration(syms, seed) for seed in range(5)]
    V = np.array([[p[s] for s in syms] for p in points])
    batch = many(V)
    for k, p in enumerate(points):
        exact = np.array(B.subs(p).evalf(), dtype=float)
        assert np.allclose(one(*V[k]), exact, rtol=1e-12, atol=1e-12)
        assert np.allclose(batch[k], exact, rtol=1e-12, atol=1e-12)
        A = np.array(g.A.subs(p).evalf(), dtype=float)
        assert np.linalg.norm(A @ batch[k]) < 1e-9 * np.linalg.norm(A) * np.linalg.norm(batch[k])


def test_constants_zeros_and_no_symbols():
    q = sp.Symbol("q")
    M = sp.Matrix([[sp.sqrt(3) * sp.cos(q), 0], [sp.Rational(1, 3), sp.sin(q) ** 3]])
    one, _ = compile_matrix(M, [q], backend="c")
    assert np.allclose(one(0.7), np.array(M.subs(q, 0.7).evalf(), dtype=float), rtol=1e-14)
    const, _ = compile_matrix(sp.Matrix([[1, 2]]), [], backend="c")
    assert const().tolist() == [[1.0, 2.0]]


def test_bad_calls_name_the_argument():
    q = sp.Symbol("q")
    one, _ = compile_matrix(sp.Matrix([[sp.cos(q)]]), [q], backend="c")
    many, _ = compile_batch(sp.Matrix([[sp.cos(q)]]), [q], backend="c")
    with pytest.raises(ValueError, match="expected 1 numbers, got 2"):
        one(1.0, 2.0)
    with pytest.raises(TypeError):
        one("a")
    with pytest.raises(ValueError, match=r"values: expected an array of shape \(N, 1\)"):
        many(np.zeros((3, 2)))
    with pytest.raises(ValueError, match="backend"):
        compile_matrix(sp.Matrix([[q]]), [q], backend="fortran")


def test_no_compiler_is_said(monkeypatch):
    monkeypatch.setattr(codegen, "compiler", lambda: None)
    q = sp.Symbol("q")
    with pytest.raises(codegen.CompilerMissing, match="no C compiler"):
        compile_matrix(sp.Matrix([[sp.cos(q) + 7]]), [q], backend="c")
