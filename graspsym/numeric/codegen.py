"""Closed forms compiled to C: a matrix of expressions becomes a small Python extension module.

``numeric.compile_matrix(M, backend="c")`` evaluates a closed form (a
nullspace basis, a Jacobian) at native speed: the entries, with their common
subexpressions shared (``sympy.cse``), are printed as C99 by SymPy's code
printer inside a generated extension module (its function reads the float
arguments directly and returns a new NumPy array), built by the system's C
compiler (``$CC``, else ``cc``) against Python's and NumPy's headers.  One
configuration costs 0.3–2.5 µs for the benchmark bases.  ``eval_many`` in the
same library, called through ctypes, loops over a batch in C
(``numeric.compile_batch(M, backend="c")``); built with ``lanes=True``, it
evaluates eight configurations at once in AVX-512 lanes, or four in AVX2 lanes,
on x86-64 Linux, by what the CPU has (:mod:`.lanes`: sin and cos from glibc's
libmvec; an output past :data:`.lanes.STREAM_BYTES` written around the caches)
— elsewhere, or for an entry it cannot print in lanes, the same scalar loop.
A module is named by the hash of its source, the build flags and the
Python/NumPy/SymPy versions, and built once per user and machine in a private
cache, from which only what this user built is loaded (:mod:`.cache`:
:class:`UnsafeCache` for a cache another user could write to).  Without a
compiler the call raises :class:`CompilerMissing`; ``backend="math"`` is the
pure-Python path.

Only names graspsym makes reach the generated source (:func:`.arguments.positional`):
every symbol of the matrix is passed by position (``x[0]``, ``x[1]``, …), never
spelled by its name, and an undefined function, a symbol not in ``symbols`` or
anything the printer cannot write as a known function is refused, naming the
entry.

>>> import sympy as sp
>>> q = sp.Symbol("q")
>>> one, batch = compile_c(sp.Matrix([[sp.cos(q), 2 * sp.sin(q)]]), [q])
>>> one(0.0).tolist()
[[1.0, 0.0]]
"""
from __future__ import annotations

import ctypes
import hashlib
import numbers
import sys

import numpy as np
import sympy as sp
from sympy.printing.c import C99CodePrinter

from .._checks import describe
from ..algebra.entries import matrix_of
from ..errors import CompilerMissing, InputError, InputTypeError, UnsafeCache
from .arguments import positional, symbol_list
from .cache import cached_module
from .lanes import WIDTHS, _lane_flags, lane_section, lane_width

__all__ = ["c_source", "compile_c", "output_array", "CompilerMissing", "UnsafeCache"]


class _NotReal(Exception):
    """An entry holds the imaginary unit: C evaluates in doubles (the caller names the entry)."""


def _float_constants(e, memo: dict):
    """e with each constant part that is not rational made one Float of 17 digits (a double's worth).

    ``cos(π/10)**3*x + 2*cos(π/10)*x`` becomes ``1.6...*x``: SymPy then merges the coefficients, so
    the generated C multiplies once where it would have multiplied by each constant factor in turn
    (a fifth fewer operations for the cyclotomic benchmark bases).  Each constant is rounded once,
    from SymPy's evaluation to 17 digits, instead of being built from rounded pieces in C.
    """
    if e.is_Rational or e.is_Symbol:
        return e
    if e in memo:
        return memo[e]
    if e is sp.I:
        raise _NotReal
    if e.is_Atom:                         # pi, E
        folded = sp.Float(e.evalf(17), 17) if e.is_number else e
    else:
        args = [_float_constants(a, memo) for a in e.args]
        new = e.func(*args) if any(a is not b for a, b in zip(args, e.args)) else e
        folded = new if new.is_Rational or not all(a.is_Number for a in args) else sp.Float(new.evalf(17), 17)
    memo[e] = folded
    return folded


def _real_entries(M: sp.Matrix, symbols, printer) -> tuple:
    """``(entries, n_in)``: M's entries in the arguments ``x[k]``, checked (:func:`.positional`), real, constants folded."""
    x = []                                     # the arguments: x[0], x[1], ...
    renamed = positional(M, symbols, lambda k, s: x.append(sp.Symbol(f"x[{k}]")) or x[-1], printer, "c")
    memo, entries = {}, []
    for k, e in enumerate(renamed):
        try:
            entries.append(_float_constants(e, memo))
        except _NotReal:
            raise InputError(f"M[{k // M.cols}, {k % M.cols}]: expected a real expression (the C code computes "
                             f"in doubles), got {M[k]}") from None
    return entries, len(x)


#: what every generated source starts with: Python's and NumPy's headers, libm, malloc and memcpy
_INCLUDES = ["#define PY_SSIZE_T_CLEAN",
             "#include <Python.h>",
             "#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION",
             "#include <numpy/arrayobject.h>",
             "#include <math.h>",
             "#include <stdlib.h>",
             "#include <string.h>"]


def _eval_body(subs, reduced, printer) -> list:
    """``eval_body(x, out)``: one configuration, the shared subexpressions first, then the entries, row-major."""
    return [
        "static inline void eval_body(const double *x, double *out) {",
        "    (void)x;",
        *[f"    const double {t} = {printer.doprint(e)};" for t, e in subs],
        *[f"    out[{k}] = {printer.doprint(e) if e != 0 else '0.0'};" for k, e in enumerate(reduced)],
        "}"]


def _eval_many(dispatch: list, n_in: int, n_out: int) -> list:
    """``eval_many(X, n, out)``, called through ctypes: n configurations, in lanes where ``dispatch`` sends them."""
    return [
        "void eval_many(const double *X, long n, double *out) {",
        *dispatch,
        f"    for (long i = 0; i < n; ++i) eval_body(X + i * {n_in}, out + i * {n_out});",
        "}"]


def _python_module(module: str, n_in: int, shape: tuple) -> list:
    """The module ``module``: its function ``one(*values)`` (floats read directly, a new array returned) and init."""
    rows, cols = shape
    return [
        "static PyObject *one(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {",
        f"    double x[{max(n_in, 1)}];",
        f"    if (nargs != {n_in}) {{",
        f'        PyErr_Format(PyExc_ValueError, "values: expected {n_in} numbers, got %zd", nargs);',
        "        return NULL;",
        "    }",
        "    for (Py_ssize_t i = 0; i < nargs; ++i) {",
        "        x[i] = PyFloat_AsDouble(args[i]);",
        "        if (x[i] == -1.0 && PyErr_Occurred()) return NULL;",
        "    }",
        f"    npy_intp dims[2] = {{{rows}, {cols}}};",
        "    PyObject *out = PyArray_SimpleNew(2, dims, NPY_DOUBLE);",
        "    if (out == NULL) return NULL;",
        "    eval_body(x, (double *)PyArray_DATA((PyArrayObject *)out));",
        "    return out;",
        "}",
        "static PyMethodDef methods[] = {",
        '    {"one", (PyCFunction)(void (*)(void))one, METH_FASTCALL, "M at one configuration"},',
        "    {NULL, NULL, 0, NULL}};",
        f'static struct PyModuleDef definition = {{PyModuleDef_HEAD_INIT, "{module}", NULL, -1, methods}};',
        f"PyMODINIT_FUNC PyInit_{module}(void) {{",
        "    import_array();",
        "    return PyModule_Create(&definition);",
        "}"]


def c_source(M: sp.Matrix, symbols, module: str = "closed", lanes: bool | int = False) -> str:
    """C99 source of a Python extension module ``module`` evaluating M.

    It holds ``eval_body(x, out)`` (``x[k]`` is ``symbols[k]``, out row-major), the
    module function ``one(*values)`` (a new array; arguments read with
    ``PyFloat_AsDouble``, so no Python-level packing), and the plain C function
    ``eval_many(X, n, out)`` for ``n`` configurations stored one after another
    (called through ctypes).  With ``lanes`` (a width of :data:`WIDTHS`, or True for
    this machine's :func:`lane_width`), ``eval_many`` runs ``eval_lanes`` on that many
    configurations at a time (the last ones padded with copies of the last
    configuration) when the source is built with ``-DGRASPSYM_LANES`` and the CPU has
    the width's instructions, and ``eval_body`` otherwise.
    """
    if not isinstance(lanes, numbers.Integral):                  # (bools are integers: False, True)
        raise InputTypeError(f"lanes: expected False, True or one of {sorted(WIDTHS)}; got {describe(lanes)}")
    L = lane_width() if lanes is True else int(lanes)
    if L and L not in WIDTHS:
        raise InputError(f"lanes: expected False, True or one of {sorted(WIDTHS)}; got {lanes!r}")
    if not (isinstance(module, str) and module.isascii() and module.isidentifier()):
        raise InputError(f"module: expected a C identifier (letters, digits, _), got {module!r}")
    M = matrix_of(M)
    printer = C99CodePrinter()                 # strict: a function it does not know raises, never printed by name
    entries, n_in = _real_entries(M, symbols, printer)
    subs, reduced = sp.cse(entries, symbols=sp.numbered_symbols("t"))
    body = _eval_body(subs, reduced, printer)
    lane_code, dispatch = lane_section(subs, reduced, n_in, len(entries), L)
    return "\n".join([*_INCLUDES, *body, *lane_code, *_eval_many(dispatch, n_in, len(entries)),
                      *_python_module(module, n_in, M.shape), ""])


_MARK = "graspsym_module_name_"      # stands for the module's name in a source before it is hashed


def _module(M, symbols, lanes: bool | int = False) -> tuple:
    """``(name, source, flags)`` of the module evaluating M: named by the hash of its source, flags and ABI."""
    abi = f"{sys.version}|{np.__version__}|{sp.__version__}"
    template = c_source(M, symbols, _MARK, lanes)    # cse and printing once; the name goes in after hashing
    extra = _lane_flags() if "GRASPSYM_LANES" in template else []
    name = "closed_" + hashlib.sha256((abi + " ".join(extra) + template).encode()).hexdigest()[:20]
    return name, template.replace(_MARK, name), extra


def output_array(out, shape: tuple) -> np.ndarray:
    """``out`` checked to be a writeable C-contiguous float64 array of ``shape`` (a new one when None).

    >>> output_array(None, (2, 1, 3)).shape
    (2, 1, 3)
    >>> output_array(np.zeros((2, 3)), (2, 1, 3))
    Traceback (most recent call last):
    ...
    graspsym.errors.InputError: out: expected a writeable C-contiguous float64 array of shape (2, 1, 3); got float64 of shape (2, 3)
    """
    if out is None:
        return np.empty(shape)
    if not (isinstance(out, np.ndarray) and out.shape == shape and out.dtype == np.float64
            and out.flags.c_contiguous and out.flags.writeable):
        got = f"{out.dtype} of shape {out.shape}" if isinstance(out, np.ndarray) else type(out).__name__
        if isinstance(out, np.ndarray) and out.shape == shape and out.dtype == np.float64:
            got += " (not C-contiguous)" if not out.flags.c_contiguous else " (read-only)"
        raise InputError(f"out: expected a writeable C-contiguous float64 array of shape {shape}; got {got}")
    return out


def compile_c(M, symbols, lanes: bool | int = False) -> tuple:
    """``(one, many)`` for the matrix M of expressions in ``symbols``, compiled to C.

    ``one(*values)`` → (rows, cols) array at one configuration; ``many(V)`` → (N, rows,
    cols) for V of shape (N, len(symbols)); ``many(V, out=A)`` writes into A (C-contiguous
    float64 of that shape) and returns it: a batch evaluated again and again needs no fresh
    array (a fresh one past glibc's 32 MB mmap threshold is new pages each call, which the
    kernel faults in and zeroes: 0.2 µs a configuration of 286 doubles here, as much as
    evaluating them).  ``lanes``: ``many`` evaluates several
    configurations at once where it can (True: as many as this machine's :func:`lane_width`;
    or a width of :data:`WIDTHS`; see :mod:`.lanes`; ``many.lanes`` says how many it
    does: 8 or 4, or 1 for the scalar loop); a larger source, which takes the compiler about
    twice as long.
    """
    M = matrix_of(M)                      # (strings refused: sympy.Matrix would parse them)
    if isinstance(symbols, (str, bytes, sp.Basic)) or not hasattr(symbols, "__iter__"):
        symbol_list(symbols)              # refused, named
    symbols = list(symbols)               # (each checked with M's entries, by positional)
    module, lib = cached_module(*_module(M, symbols, lanes))
    dbl = ctypes.POINTER(ctypes.c_double)
    lib.eval_many.argtypes, lib.eval_many.restype = [dbl, ctypes.c_long, dbl], None
    shape, n_in = M.shape, len(symbols)
    dummy = (ctypes.c_double * 1)()

    def many(values, out=None):
        V = np.ascontiguousarray(values, dtype=float)
        if V.ndim != 2 or V.shape[1] != n_in:
            raise InputError(f"values: expected an array of shape (N, {n_in}) (one configuration per row, "
                             f"symbols {symbols}); got shape {V.shape}")
        out = output_array(out, (V.shape[0],) + shape)
        if V.shape[0]:
            lib.eval_many(V.ctypes.data_as(dbl) if n_in else dummy, V.shape[0], out.ctypes.data_as(dbl))
        return out

    many.lib = lib                        # keep the library loaded as long as the function lives
    many.lanes = lib.lanes()              # configurations evaluated at once (1: the scalar loop)
    return module.one, many
