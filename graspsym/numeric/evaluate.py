"""Numbers when wanted: compiled evaluation of derived matrices, numeric ranks and SVD cross-checks.

>>> import sympy as sp
>>> from graspsym import models, nullspace
>>> g = models.two_finger_disk("HF", symbolic=True)
>>> ns = nullspace(g.A)
>>> check = svd_crosscheck(g.A, ns, samples=3)
>>> check["max_residual"] < 1e-12, check["nullity_agrees"]
(True, True)
"""
from __future__ import annotations

import math
import numbers
import random

import numpy as np
import sympy as sp

from .._checks import as_positive_int, describe
from ..algebra import Nullspace
from ..algebra.entries import matrix_of
from ..errors import InputError, InputTypeError

__all__ = ["numeric_rank", "numeric_nullspace", "compile_matrix", "compile_batch", "lambdify_args",
           "random_configuration", "svd_crosscheck", "DEFAULT_RTOL"]

#: relative tolerance of numeric ranks: data accurate to about 10 digits
DEFAULT_RTOL = 1e-9


def _tolerance(value, name: str) -> float:
    """A tolerance: a finite real number ≥ 0 (NaN, ∞, negatives, bools and non-numbers refused, naming it)."""
    if isinstance(value, bool) or not isinstance(value, (numbers.Real, sp.Number)):
        raise InputTypeError(f"{name}: expected a finite number ≥ 0, got {describe(value)}")
    try:
        x = float(value)
    except TypeError:                     # (zoo)
        x = math.nan
    if not (math.isfinite(x) and x >= 0):
        raise InputError(f"{name}: expected a finite number ≥ 0, got {value}")
    return x


def _arguments(M, symbols) -> list:
    """The symbols given (a list of distinct symbols, else refused), or M's free symbols sorted by name."""
    from .arguments import symbol_list
    return sorted(M.free_symbols, key=str) if symbols is None else symbol_list(symbols)


def lambdify_args(M, symbols, modules: str = "numpy") -> tuple:
    """``(args, entries)`` to give ``sympy.lambdify``: M's entries in positional arguments, checked.

    The Python that ``lambdify`` writes spells every name in the expression: a symbol named
    ``__import__('os')...`` not among the arguments, or an undefined function named
    ``(lambda *a: ...)``, would run.  Here every free symbol of M must be one of ``symbols``, and is
    renamed to a generated argument ``_x0``, ``_x1``, … (its assumptions kept); undefined functions
    and anything ``modules``' printer cannot write as a known function are refused, naming the entry
    (:func:`graspsym.numeric.arguments.positional`).  ``entries``: M's entries, row by row.

    >>> q = sp.Symbol('q')
    >>> args, entries = lambdify_args(sp.Matrix([[sp.cos(q), 2]]), [q])
    >>> args, entries
    ([_x0], [cos(_x0), 2])
    >>> sp.lambdify(args, entries, "math")(0.0)
    [1.0, 2]
    >>> lambdify_args(sp.Matrix([[sp.Function('f')(q)]]), [q])
    Traceback (most recent call last):
    ...
    graspsym.errors.InputError: M[0, 0]: the undefined function f (in f(q)) cannot be compiled: only SymPy's own functions can; write it out as an expression, or substitute it (backend='numpy')
    """
    from sympy.printing.numpy import NumPyPrinter
    from sympy.printing.pycode import PythonCodePrinter

    from .arguments import positional
    printers = {"numpy": NumPyPrinter, "math": PythonCodePrinter}
    if modules not in printers:
        raise InputError(f"modules: expected 'numpy' or 'math', got {modules!r}")
    # the printer lambdify uses, but strict: a function it cannot write raises instead of printing its name
    printer = printers[modules]({"fully_qualified_modules": False, "inline": True, "allow_unknown_functions": False,
                                 "strict": True})
    args = []

    def name(k, s):
        args.append(sp.Symbol(f"_x{k}", **s.assumptions0))
        return args[-1]
    entries = positional(M, symbols, name, printer, modules)
    return args, entries


def numeric_rank(M, rtol: float = DEFAULT_RTOL, atol: float = 0.0) -> tuple:
    """Rank of a numeric matrix by SVD, with a stated tolerance.

    A singular value σ counts when σ > max(atol, rtol · σ_max).  The default
    ``rtol = 1e-9`` accepts data accurate to about 10 digits (a linkage closed
    by a numeric solver) while rounding errors of 1e-10 do not create rank.

    Parameters
    ----------
    M : sympy.Matrix or array-like (m x n)
        Numbers (floats or exact numbers, evaluated to floats).

    Returns
    -------
    (rank, singular_values, threshold)
        ``rank`` an int; ``singular_values`` a numpy array of the min(m, n)
        singular values, largest first; ``threshold`` the cut-off used.

    >>> numeric_rank([[1.0, 2.0], [2.0, 4.0 + 1e-12]])[0]
    1
    """
    rtol, atol = _tolerance(rtol, "rtol"), _tolerance(atol, "atol")
    if isinstance(M, np.ndarray) and M.dtype.kind in "fiu":
        A = M.astype(float)
    else:
        S = matrix_of(M)
        if S.free_symbols:
            raise InputTypeError(f"M: expected numbers, got the symbols {sorted(map(str, S.free_symbols))}: substitute "
                            "values first, or use graspsym.rank for the generic rank")
        A = np.array(S.evalf(), dtype=float) if S.rows and S.cols else np.zeros(S.shape)
    if not np.isfinite(A).all():
        bad = tuple(int(i) for i in np.argwhere(~np.isfinite(A))[0])
        raise InputError(f"M{list(bad)}: expected finite numbers, got {A[bad]}")
    if A.size == 0:
        return 0, np.zeros(0), 0.0
    sv = np.linalg.svd(A, compute_uv=False)
    threshold = max(atol, rtol * (sv[0] if sv.size else 0.0))
    return int((sv > threshold).sum()), sv, threshold


def _as_floats(M) -> np.ndarray:
    if isinstance(M, np.ndarray) and M.dtype.kind in "fiu":
        return M.astype(float)
    return np.array(matrix_of(M).evalf(), dtype=float)


def numeric_nullspace(M, rtol: float = DEFAULT_RTOL, atol: float = 0.0) -> Nullspace:
    """Nullspace of a numeric matrix by SVD, as a :class:`~graspsym.algebra.Nullspace` with its evidence.

    The rank counts the singular values σ > max(atol, rtol·σ_max); the basis is the
    right singular vectors of the others (orthonormal, floats).  ``singular_values``
    and ``threshold`` say what decided the rank; ``verified`` says how.

    >>> ns = numeric_nullspace([[1.0, 1.0], [2.0, 2.0 + 1e-13]])
    >>> ns.rank, len(ns.basis), ns.threshold > ns.singular_values[1]
    (1, 1, True)
    """
    r, sv, thr = numeric_rank(M, rtol, atol)
    A = _as_floats(M)
    n = A.shape[1] if A.ndim == 2 else 0
    if A.size:
        _, _, vt = np.linalg.svd(A)
        null = vt[r:].T
    else:
        null = np.eye(n)
    basis = [sp.Matrix([sp.Float(x, 15) for x in null[:, k]]) for k in range(null.shape[1])]
    how = (f"numerically: SVD, σ counted when σ > {thr:.3g} (rtol {rtol:g} × σ_max); singular values "
           + ", ".join(f"{x:.3g}" for x in sv))
    return Nullspace(basis, r, n, [], [], sp.Integer(1), [], how, [], tuple(float(x) for x in sv), float(thr))


def compile_matrix(M, symbols=None, backend: str = "numpy") -> tuple:
    """``(f, symbols)``: ``f(*values)`` → numpy array of M, compiled with ``lambdify``.

    ``symbols`` defaults to M's free symbols sorted by name; every free symbol of M
    must be among them (f takes them by position: their names never reach the
    generated code), and an undefined function, or one the backend cannot
    evaluate, is refused naming the entry (:func:`lambdify_args`).  ``backend="numpy"``
    accepts arrays (broadcasting); ``backend="math"`` is for one configuration
    of Python floats at a time and is several times faster there (``math.sin``
    on a float, one flat list, one reshape); ``backend="c"`` compiles M to C
    (:mod:`graspsym.numeric.codegen`: the system's C compiler, cached; about a
    microsecond a configuration) and raises ``CompilerMissing`` where there is
    no compiler.  For many configurations at once use :func:`compile_batch`.

    >>> import sympy as sp
    >>> q = sp.Symbol('q')
    >>> f, _ = compile_matrix(sp.Matrix([[sp.cos(q), 2]]), backend="math")
    >>> f(0.0).tolist()
    [[1.0, 2.0]]
    """
    M = matrix_of(M)
    syms = _arguments(M, symbols)
    if backend not in ("numpy", "math", "c"):
        raise InputError(f"backend: expected 'numpy', 'math' or 'c', got {backend!r}")
    if backend == "c":
        from .codegen import compile_c
        return compile_c(M, syms)[0], syms
    args, entries = lambdify_args(M, syms, backend)
    if backend == "numpy":
        return sp.lambdify(args, sp.Matrix(M.rows, M.cols, entries), modules="numpy", cse=True), syms
    flat = sp.lambdify(args, entries, modules="math", cse=True)
    shape = M.shape

    def f(*values):
        return np.array(flat(*values), dtype=float).reshape(shape)

    return f, syms


def compile_batch(M, symbols=None, chunk: int = 2048, backend: str = "numpy") -> tuple:
    """``(f, symbols)``: f(values) → array (N, rows, cols) of M at N configurations at once.

    ``values`` has shape (N, len(symbols)), one configuration per row; ``f(values, out=A)``
    writes into A (a C-contiguous float64 array of that shape) and returns it, so a batch
    evaluated repeatedly reuses its memory instead of a fresh array each call.  The
    non-zero entries are compiled together with common subexpressions shared
    (``lambdify(..., cse=True)``) and evaluated on whole columns of
    configurations, so the interpreter's cost per operation is paid once per
    batch, not once per configuration.  Configurations are processed ``chunk``
    at a time, which bounds the memory of the intermediate arrays.
    ``backend="c"``: one compiled C loop over the configurations instead
    (:mod:`graspsym.numeric.codegen`), eight configurations at once in AVX-512 lanes or
    four in AVX2 lanes where the machine has them (x86-64 Linux; sin and cos
    then from libmvec, within 4 ulp).

    >>> import sympy as sp
    >>> q = sp.Symbol('q')
    >>> f, syms = compile_batch(sp.Matrix([[sp.cos(q), 0], [sp.sin(q), 1]]))
    >>> f([[0.0], [sp.pi.evalf() / 2]]).round(12).tolist()
    [[[1.0, 0.0], [0.0, 1.0]], [[0.0, 0.0], [1.0, 1.0]]]
    """
    M = matrix_of(M)
    syms = _arguments(M, symbols)
    if backend == "c":
        from .codegen import compile_c
        return compile_c(M, syms, lanes=True)[1], syms
    if backend != "numpy":
        raise InputError(f"backend: expected 'numpy' or 'c', got {backend!r}")
    chunk = as_positive_int(chunk, "chunk")
    args, entries = lambdify_args(M, syms, "numpy")
    where = [(i, j) for i in range(M.rows) for j in range(M.cols) if M[i, j] != 0]
    g = sp.lambdify(args, [entries[i * M.cols + j] for i, j in where], modules="numpy", cse=True)
    rows_idx = np.array([i for i, _ in where], dtype=int)
    cols_idx = np.array([j for _, j in where], dtype=int)
    shape = M.shape

    def f(values, out=None):
        V = np.asarray(values, dtype=float)
        if V.ndim != 2 or V.shape[1] != len(syms):
            raise InputError(f"values: expected an array of shape (N, {len(syms)}) (one configuration per "
                             f"row, symbols {syms}); got shape {V.shape}")
        if out is None:
            out = np.zeros((V.shape[0],) + shape)
        else:
            from .codegen import output_array
            out = output_array(out, (V.shape[0],) + shape)
            out.fill(0.0)
        if where:
            # in chunks: every shared subexpression is an array alive until the call returns
            for a in range(0, V.shape[0], chunk):
                part = V[a:a + chunk]
                vals = g(*part.T)
                out[a:a + chunk, rows_idx, cols_idx] = np.stack(
                    [np.broadcast_to(np.asarray(v, dtype=float), part.shape[:1]) for v in vals], axis=1)
        return out

    return f, syms


def random_configuration(symbols, seed: int = 0) -> dict:
    """Random float values: angles in (−π, π), positive symbols in (0.5, 2)."""
    rng = random.Random(seed)
    out = {}
    for s in symbols:
        out[s] = rng.uniform(0.5, 2.0) if s.is_positive else rng.uniform(-np.pi, np.pi)
    return out


def svd_crosscheck(M, ns, samples: int = 5, seed: int = 0, rtol: float = 1e-9) -> dict:
    """Check a closed-form :class:`~graspsym.algebra.Nullspace` against numbers.

    At ``samples`` random configurations: relative residual ‖M B‖ / (‖M‖ ‖B‖)
    of the evaluated basis B, and numeric nullity (SVD, ``rtol``) vs len(basis).
    """
    samples = as_positive_int(samples, "samples")
    rtol = _tolerance(rtol, "rtol")
    M = matrix_of(M)
    B = ns.matrix()
    syms = sorted(M.free_symbols | B.free_symbols, key=str)
    fM, _ = compile_matrix(M, syms)
    fB, _ = compile_matrix(B, syms) if B.cols else (None, None)
    worst, agree = 0.0, True
    for k in range(samples):
        point = random_configuration(syms, seed + k)
        vals = [point[s] for s in syms]
        Mn = np.asarray(fM(*vals), dtype=float)
        r, sv, _ = numeric_rank(Mn, rtol)
        agree &= (Mn.shape[1] - r) == B.cols
        if B.cols:
            Bn = np.asarray(fB(*vals), dtype=float)
            res = np.linalg.norm(Mn @ Bn) / (np.linalg.norm(Mn) * np.linalg.norm(Bn))
            worst = max(worst, float(res))
            agree &= np.linalg.matrix_rank(Bn) == B.cols
    return {"max_residual": worst, "nullity_agrees": bool(agree), "samples": samples}
