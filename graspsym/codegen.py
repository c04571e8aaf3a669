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
evaluates four configurations at once in AVX2 lanes (GCC's vector extensions;
sin and cos of lanes from glibc's vector math library, libmvec, documented to
within 4 ulp where libm's scalar sin is within 1) on x86-64 Linux when the CPU
has AVX2 — elsewhere, or for an entry it cannot print in lanes (any function
but sin and cos of a configuration-dependent argument, a non-integer power),
the same scalar loop.  A lane batch whose output passes :data:`STREAM_BYTES`
is written with non-temporal stores (around the caches).  Modules are cached
by the hash of their source, the build flags and the Python/NumPy/SymPy
versions (``$GRASPSYM_CACHE``, else a folder in the temporary directory), so a
closed form is compiled once per machine.  Without a compiler the call raises
:class:`CompilerMissing`; ``backend="math"`` is the pure-Python path.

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
import platform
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


#: configurations evaluated at once by the lane body (AVX2: four doubles)
LANES = 4

#: a lane batch whose output is larger than this (bytes) is written with non-temporal stores: past
#: the caches, an ordinary store first reads the line it writes (5-20 % of a 20,000-configuration
#: batch of the benchmark bases); a smaller output stays in cache for what reads it next
STREAM_BYTES = 4 << 20


class _NotInLanes(Exception):
    """An entry the lane body cannot print (the batch then runs the scalar loop)."""


class _LanePrinter(C99CodePrinter):
    """C over GCC vector types: a name in ``lanes`` holds :data:`LANES` configurations' values.

    Expressions without such names print as plain C (a double, broadcast where it meets lanes).
    With them, only sums, products, integer powers (repeated products) and sin/cos (libmvec's
    ``_ZGVdN4v_sin``/``_cos``) are printed; anything else raises :class:`_NotInLanes`.
    """

    def __init__(self, lanes: set):
        super().__init__()
        self.lanes = lanes

    def in_lanes(self, e) -> bool:
        return bool(e.free_symbols & self.lanes)

    def doprint(self, e, assign_to=None):
        for x in sp.preorder_traversal(e):
            if self.in_lanes(x) and not (x.is_Symbol or x.is_Add or x.is_Mul or isinstance(x, (sp.sin, sp.cos))
                                         or (x.is_Pow and x.exp.is_Integer)):
                raise _NotInLanes(x)
        return super().doprint(e, assign_to)

    def _print_sin(self, e):
        return f"VSIN({self._print(e.args[0])})" if self.in_lanes(e) else super()._print_sin(e)

    def _print_cos(self, e):
        return f"VCOS({self._print(e.args[0])})" if self.in_lanes(e) else super()._print_cos(e)

    def _print_Pow(self, e):
        if not self.in_lanes(e):
            return super()._print_Pow(e)
        n = int(e.exp)
        product = "*".join([f"({self._print(e.base)})"] * abs(n)) or "1.0"
        return f"({product})" if n > 0 else f"(1.0/({product}))"


def _lane_body(subs, reduced, n_in: int) -> list:
    """The statements of ``eval_lanes(X, out)``: LANES configurations (X[l * n_in + k]) at once."""
    names = {sp.Symbol(f"x[{k}]"): sp.Symbol(f"x{k}") for k in range(n_in)}
    printer = _LanePrinter(set(names.values()))
    n_out, L = len(reduced), LANES
    body = [f"    const v4d x{k} = {{" + ", ".join(f"X[{l * n_in + k}]" for l in range(L)) + "};"
            for k in range(n_in)]
    for t, e in subs:
        e = e.xreplace(names)
        lanes = printer.in_lanes(e)
        if lanes:
            printer.lanes.add(t)
        body.append(f"    const {'v4d' if lanes else 'double'} {t} = {printer.doprint(e)};")
    for j, e in enumerate(reduced):
        e = e.xreplace(names)
        if e == 0:
            body.append("    " + " ".join(f"out[{l * n_out + j}] = 0.0;" for l in range(L)))
        else:
            lanes = printer.in_lanes(e)
            body.append(f"    {{ const {'v4d' if lanes else 'double'} r = {printer.doprint(e)}; "
                        + " ".join(f"out[{l * n_out + j}] = r{f'[{l}]' if lanes else ''};" for l in range(L)) + " }")
    return body


def c_source(M: sp.Matrix, symbols, module: str = "closed", lanes: bool = False) -> str:
    """C99 source of a Python extension module ``module`` evaluating M.

    It holds ``eval_body(x, out)`` (``x[k]`` is ``symbols[k]``, out row-major), the
    module function ``one(*values)`` (a new array; arguments read with
    ``PyFloat_AsDouble``, so no Python-level packing), and the plain C function
    ``eval_many(X, n, out)`` for ``n`` configurations stored one after another
    (called through ctypes).  With ``lanes``, ``eval_many`` runs ``eval_lanes`` on
    :data:`LANES` configurations at a time (the last ones padded with copies of the
    last configuration) when the source is built with ``-DGRASPSYM_LANES`` and the
    CPU has AVX2, and ``eval_body`` otherwise.
    """
    printer = C99CodePrinter()
    names = {s: sp.Symbol(f"x[{k}]") for k, s in enumerate(symbols)}
    entries = [sp.sympify(e).xreplace(names) for e in M]
    subs, reduced = sp.cse(entries, symbols=sp.numbered_symbols("t"))
    body = [f"    const double {t} = {printer.doprint(e)};" for t, e in subs]
    body += [f"    out[{k}] = {printer.doprint(e) if e != 0 else '0.0'};" for k, e in enumerate(reduced)]
    n_in, n_out = len(symbols), len(entries)
    rows, cols = M.shape
    try:
        lane_body = _lane_body(subs, reduced, n_in) if lanes and n_in else None
    except _NotInLanes:
        lane_body = None
    many = [f"    for (long i = 0; i < n; ++i) eval_body(X + i * {n_in}, out + i * {n_out});"]
    if lane_body is not None:
        L = LANES
        lane_code = [
            "#if defined(GRASPSYM_LANES)",
            "#include <emmintrin.h>",
            "#include <stdint.h>",
            f"typedef double v4d __attribute__((vector_size({8 * L})));",
            "extern v4d _ZGVdN4v_sin(v4d);",
            "extern v4d _ZGVdN4v_cos(v4d);",
            "#define VSIN(a) _ZGVdN4v_sin(a)",
            "#define VCOS(a) _ZGVdN4v_cos(a)",
            '__attribute__((target("avx2"))) static void eval_lanes(const double *X, double *out) {',
            *lane_body,
            "}",
            "static int use_lanes(void) { return __builtin_cpu_supports(\"avx2\"); }",
            f"#define STREAM_BYTES {STREAM_BYTES}",
            "/* 0 when it could not run (no memory for its buffer): the scalar loop then does the batch */",
            '__attribute__((target("avx2"))) static int many_lanes(const double *X, long n, double *out) {',
            "    long i = 0;",
            f"    double *buffer = malloc(sizeof(double) * {L * n_out});",
            "    if (buffer == NULL)",
            "        return 0;",
            "    /* an output past the caches is written around them (non-temporal stores: no line read first) */",
            f"    const int stream = n * {n_out} * sizeof(double) > STREAM_BYTES && (uintptr_t)out % 16 == 0;",
            f"    for (; i + {L} <= n; i += {L}) {{          /* in cache, then one contiguous copy */",
            f"        eval_lanes(X + i * {n_in}, buffer);",
            "        if (stream)",
            f"            for (long k = 0; k < {L * n_out}; k += 2)",
            f"                _mm_stream_pd(out + i * {n_out} + k, _mm_load_pd(buffer + k));",
            "        else",
            f"            memcpy(out + i * {n_out}, buffer, sizeof(double) * {L * n_out});",
            "    }",
            "    if (stream)",
            "        _mm_sfence();",
            "    if (i < n) {                            /* the last ones, padded with the last configuration */",
            f"        double x[{L * n_in}];",
            f"        for (long l = 0; l < {L}; ++l)",
            f"            memcpy(x + l * {n_in}, X + (i + l < n ? i + l : n - 1) * {n_in}, sizeof(double) * {n_in});",
            "        eval_lanes(x, buffer);",
            f"        memcpy(out + i * {n_out}, buffer, sizeof(double) * {n_out} * (n - i));",
            "    }",
            "    free(buffer);",
            "    return 1;",
            "}",
            "#endif"]
        many = ["#if defined(GRASPSYM_LANES)",
                "    if (use_lanes() && many_lanes(X, n, out))",
                "        return;",
                "#endif"] + many
        lane_code += ["int lanes(void) {",
                      "#if defined(GRASPSYM_LANES)",
                      f"    return use_lanes() ? {L} : 1;",
                      "#else",
                      "    return 1;",
                      "#endif",
                      "}"]
    else:
        lane_code = ["int lanes(void) { return 1; }"]
    return "\n".join([
        "#define PY_SSIZE_T_CLEAN",
        "#include <Python.h>",
        "#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION",
        "#include <numpy/arrayobject.h>",
        "#include <math.h>",
        "#include <stdlib.h>",
        "#include <string.h>",
        "static inline void eval_body(const double *x, double *out) {",
        "    (void)x;",
        *body,
        "}",
        *lane_code,
        "void eval_many(const double *X, long n, double *out) {",
        *many,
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


def _lane_flags() -> list:
    """Build flags for the lane body: x86-64 Linux with glibc's libmvec only (else none)."""
    if sys.platform.startswith("linux") and platform.machine() in ("x86_64", "AMD64"):
        return ["-DGRASPSYM_LANES", "-lmvec"]
    return []


def _build(M, symbols, lanes: bool = False) -> tuple:
    """``(module, library)``: build once (cached by the hash of the source, flags and ABI) and load."""
    abi = f"{sys.version}|{np.__version__}|{sp.__version__}"
    template = c_source(M, symbols, _MARK, lanes)    # cse and printing once; the name goes in after hashing
    extra = _lane_flags() if "GRASPSYM_LANES" in template else []
    key = hashlib.sha256((abi + " ".join(extra) + template).encode()).hexdigest()[:20]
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
        done = subprocess.run(cmd[:-1] + extra + cmd[-1:], capture_output=True, text=True)
        if done.returncode != 0 and extra:           # no libmvec (musl, an old glibc): the scalar loop
            done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            raise CompilerMissing(f'backend="c": {cc} could not build the closed form (are the Python headers '
                                  f'installed?):\n{done.stderr[-1500:]}')
        os.replace(tmp, path)                        # atomic: a parallel build never loads half a file
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module, ctypes.CDLL(str(path))


def compile_c(M, symbols, lanes: bool = False) -> tuple:
    """``(one, many)`` for the matrix M of expressions in ``symbols``, compiled to C.

    ``one(*values)`` → (rows, cols) array at one configuration; ``many(V)`` → (N, rows,
    cols) for V of shape (N, len(symbols)).  ``lanes``: ``many`` evaluates :data:`LANES`
    configurations at once where it can (see the module's text; ``many.lanes`` says how
    many it does: 4, or 1 for the scalar loop); a larger source, which takes the compiler
    about twice as long.
    """
    M = sp.Matrix(M)
    symbols = list(symbols)
    module, lib = _build(M, symbols, lanes)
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
    many.lanes = lib.lanes()              # configurations evaluated at once (1: the scalar loop)
    return module.one, many
