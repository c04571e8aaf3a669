"""Closed forms compiled to C: a matrix of expressions becomes a small Python extension module.

``numeric.compile_matrix(M, backend="c")`` evaluates a closed form (a
nullspace basis, a Jacobian) at native speed: the entries, with their common
subexpressions shared (``sympy.cse``), are printed as C99 by SymPy's code
printer inside a generated extension module (its function reads the float
arguments directly and returns a new NumPy array), built by the system's C
compiler (``$CC``, else ``cc``) against Python's and NumPy's headers.  One
configuration costs 0.5–3.5 µs for the benchmark bases (9 µs for the largest, 10,000
operations after cse); ``eval_many`` in the same library,
called through ctypes, loops over a batch in C.  Modules are cached by the
hash of their source and the Python/NumPy/SymPy versions (``$GRASPSYM_CACHE``,
else a folder in the temporary directory), so a closed form is compiled once
per machine.  Without a compiler the call raises :class:`CompilerMissing`;
``backend="math"`` is the pure-Python path.

>>> import sympy as sp
>>> q = sp.Symbol("q")
>>> one, batch = compile_c(sp.Matrix([[sp.cos(q), 2 * sp.sin(q)]]), [q])
>>> one(0.0).tolist()
[[1.0, 0.0]]
"""
from __future__ import annotations

import ctypes
import hashlib
import importlib.machinery
import importlib.util
import os
import shutil
import subprocess
import sys
import sysconfig
import tempfile
from pathlib import Path

import numpy as np
import sympy as sp
from sympy.printing.c import C99CodePrinter

__all__ = ["c_source", "compile_c", "compiler", "CompilerMissing"]


class CompilerMissing(RuntimeError):
    """No C compiler on this machine: backend="c" cannot be used."""


def compiler() -> str | None:
    """The C compiler to use: ``$CC``, else ``cc`` or ``gcc`` on the PATH (None when there is none)."""
    cc = os.environ.get("CC")
    return cc if cc and shutil.which(cc) else shutil.which("cc") or shutil.which("gcc")


def c_source(M: sp.Matrix, symbols, module: str = "closed") -> str:
    """C99 source of a Python extension module ``module`` evaluating M.

    It holds ``eval_body(x, out)`` (``x[k]`` is ``symbols[k]``, out row-major), the
    module function ``one(*values)`` (a new array; arguments read with
    ``PyFloat_AsDouble``, so no Python-level packing), and the plain C function
    ``eval_many(X, n, out)`` for ``n`` configurations stored one after another
    (called through ctypes).
    """
    printer = C99CodePrinter()
    names = {s: sp.Symbol(f"x[{k}]") for k, s in enumerate(symbols)}
    entries = [sp.sympify(e).xreplace(names) for e in M]
    subs, reduced = sp.cse(entries, symbols=sp.numbered_symbols("t"))
    body = [f"    const double {t} = {printer.doprint(e)};" for t, e in subs]
    body += [f"    out[{k}] = {printer.doprint(e) if e != 0 else '0.0'};" for k, e in enumerate(reduced)]
    n_in, n_out = len(symbols), len(entries)
    rows, cols = M.shape
    return "\n".join([
        "#define PY_SSIZE_T_CLEAN",
        "#include <Python.h>",
        "#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION",
        "#include <numpy/arrayobject.h>",
        "#include <math.h>",
        "static inline void eval_body(const double *x, double *out) {",
        "    (void)x;",
        *body,
        "}",
        "void eval_many(const double *X, long n, double *out) {",
        f"    for (long i = 0; i < n; ++i) eval_body(X + i * {n_in}, out + i * {n_out});",
        "}",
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
        "}",
        ""])


def _cache_dir() -> Path:
    d = Path(os.environ.get("GRASPSYM_CACHE") or Path(tempfile.gettempdir()) / f"graspsym-{os.getuid()}")
    d.mkdir(parents=True, exist_ok=True)
    return d


_MARK = "graspsym_module_name_"      # stands for the module's name in a source before it is hashed


def _build(M, symbols) -> tuple:
    """``(module, library)``: build once (cached by the hash of the source and the ABI) and load."""
    abi = f"{sys.version}|{np.__version__}|{sp.__version__}"
    template = c_source(M, symbols, _MARK)           # cse and printing once; the name goes in after hashing
    key = hashlib.sha256((abi + template).encode()).hexdigest()[:20]
    name = f"closed_{key}"
    path = _cache_dir() / (name + importlib.machinery.EXTENSION_SUFFIXES[0])
    if not path.exists():
        cc = compiler()
        if cc is None:
            raise CompilerMissing('backend="c": no C compiler found (set $CC, or install gcc); '
                                  'backend="math" evaluates in Python')
        src = path.with_name(name + ".c")
        src.write_text(template.replace(_MARK, name))
        tmp = path.with_name(path.name + f".{os.getpid()}.tmp")
        cmd = [cc, "-O2", "-shared", "-fPIC", f"-I{sysconfig.get_paths()['include']}", f"-I{np.get_include()}",
               "-o", str(tmp), str(src), "-lm"]
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            raise CompilerMissing(f'backend="c": {cc} could not build the closed form (are the Python headers '
                                  f'installed?):\n{done.stderr[-1500:]}')
        os.replace(tmp, path)                        # atomic: a parallel build never loads half a file
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module, ctypes.CDLL(str(path))


def compile_c(M, symbols) -> tuple:
    """``(one, many)`` for the matrix M of expressions in ``symbols``, compiled to C.

    ``one(*values)`` → (rows, cols) array at one configuration; ``many(V)`` → (N, rows,
    cols) for V of shape (N, len(symbols)).
    """
    M = sp.Matrix(M)
    symbols = list(symbols)
    module, lib = _build(M, symbols)
    dbl = ctypes.POINTER(ctypes.c_double)
    lib.eval_many.argtypes, lib.eval_many.restype = [dbl, ctypes.c_long, dbl], None
    shape, n_in = M.shape, len(symbols)
    dummy = (ctypes.c_double * 1)()

    def many(values):
        V = np.ascontiguousarray(values, dtype=float)
        if V.ndim != 2 or V.shape[1] != n_in:
            raise ValueError(f"values: expected an array of shape (N, {n_in}) (one configuration per row, "
                             f"symbols {symbols}); got shape {V.shape}")
        out = np.empty((V.shape[0],) + shape)
        if V.shape[0]:
            lib.eval_many(V.ctypes.data_as(dbl) if n_in else dummy, V.shape[0], out.ctypes.data_as(dbl))
        return out

    many.lib = lib                        # keep the library loaded as long as the function lives
    return module.one, many
