"""Input validation shared by every module, and read-only values.

Each helper raises ``TypeError`` or ``ValueError`` with a message that names
the argument, says what was expected and shows what was given.
"""
from __future__ import annotations

import math
import numbers

import sympy as sp

from .errors import InputError, InputTypeError
from .algebra import is_zero
from .algebra.entries import as_int_at_least, as_nonneg_int, finite, matrix_of, shown, surely_real

__all__ = ["as_vector", "as_expr", "as_matrix", "as_rotation", "as_rigid", "as_values", "as_nonneg_int", "as_instance",
           "as_real", "as_positive_int", "as_flag",
           "describe", "vanishes", "substitute", "ReadOnly", "FLOAT_TOL"]


class ReadOnly:
    """A value that cannot go stale: its attributes are fixed when ``__init__`` calls ``_freeze()``.

    Derived quantities (a grasp's G and J) are computed once from the inputs;
    changing an input afterwards would leave them inconsistent, so assignment
    is refused.  Build a new value instead (``subs``, ``moved``, ``at``).
    """

    __slots__ = ()

    def __setattr__(self, name, value):
        if self.__dict__.get("_frozen"):
            raise AttributeError(f"{type(self).__name__} is read-only: {name!r} was fixed when it was built; "
                                 "make a new one instead (e.g. with .subs(), .moved() or .at())")
        object.__setattr__(self, name, value)

    def __delattr__(self, name):
        if self.__dict__.get("_frozen"):
            raise AttributeError(f"{type(self).__name__} is read-only: {name!r} cannot be deleted")
        object.__delattr__(self, name)

    def _freeze(self) -> None:
        object.__setattr__(self, "_frozen", True)


def describe(value) -> str:
    """Short, readable description of ``value`` for error messages (a large expression described, not
    printed: :func:`~graspsym.algebra.entries.shown`)."""
    return f"{shown(value)} ({type(value).__name__})"


def as_expr(value, name: str) -> sp.Expr:
    """Sympify a scalar; refuse strings, containers and non-scalars."""
    if isinstance(value, (str, bytes)):
        raise InputTypeError(f"{name}: expected a number or SymPy expression, got the string {value!r}; "
                        "use sympy.Symbol or sympy.Rational instead of text")
    if isinstance(value, (list, tuple, dict, set)) or isinstance(value, sp.MatrixBase):
        raise InputTypeError(f"{name}: expected a scalar, got {describe(value)}")
    try:
        expr = sp.sympify(value, strict=True)
    except (sp.SympifyError, TypeError) as exc:
        raise InputTypeError(f"{name}: expected a number or SymPy expression, got {describe(value)}") from exc
    if not isinstance(expr, sp.Expr):
        raise InputTypeError(f"{name}: expected a scalar expression, got {describe(value)}")
    if not finite(expr):
        raise InputError(f"{name}: expected a finite number or expression, got {expr}")
    if not surely_real(expr) and expr.is_real is False:     # (asking SymPy walks its assumptions: costly)
        raise InputError(f"{name}: expected a real quantity, got {expr}")
    return expr


def as_vector(value, name: str, dims=(2, 3)) -> sp.Matrix:
    """Column vector of one of the lengths in ``dims`` with SymPy entries."""
    if isinstance(dims, int):
        dims = (dims,)
    if isinstance(value, sp.MatrixBase):
        if 1 not in value.shape:
            raise InputError(f"{name}: expected a vector, got a {value.shape[0]}x{value.shape[1]} matrix")
        items = list(value)
    elif isinstance(value, (list, tuple)):
        items = list(value)
    elif hasattr(value, "tolist") and hasattr(value, "shape"):   # numpy arrays
        items = list(value.tolist())
    else:
        raise InputTypeError(f"{name}: expected a vector of length {' or '.join(map(str, dims))} "
                        f"(list, tuple or sympy.Matrix), got {describe(value)}")
    if len(items) not in dims:
        raise InputError(f"{name}: expected a vector of length {' or '.join(map(str, dims))}, "
                         f"got length {len(items)}: {items}")
    return sp.Matrix([as_expr(v, f"{name}[{k}]") for k, v in enumerate(items)])


def as_matrix(value, name: str, shape=None) -> sp.Matrix:
    """A SymPy matrix (from a matrix, nested lists or an array) with finite, non-string entries and ``shape``."""
    try:
        M = matrix_of(value, name)
    except TypeError as exc:
        raise InputTypeError(str(exc)) from None
    if shape is not None and M.shape != tuple(shape):
        raise InputError(f"{name}: expected a {shape[0]}x{shape[1]} matrix, got shape {M.shape}")
    return M


def as_rotation(value, name: str) -> sp.Matrix:
    """A proper rotation R (3x3, RᵀR = I, det R = +1), checked exactly (within FLOAT_TOL for floats)."""
    R = as_matrix(value, name, (3, 3))
    RtR = R.T * R
    bad = [(i, j) for i, j in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))
           if not vanishes(RtR[i, j] - (1 if i == j else 0), name)]
    if bad:
        raise InputError(f"{name}: expected a rotation (RᵀR = I), got {R.tolist()} with (RᵀR){bad[0]} = "
                         f"{sp.expand(RtR[bad[0]])}")
    if not vanishes(R.det() - 1, name):
        raise InputError(f"{name}: expected a proper rotation (det R = +1), got det R = {sp.expand(R.det())}: a "
                         "reflection turns the frame inside out and flips the sign of the Jacobian's columns")
    return R


def as_rigid(value, name: str) -> sp.Matrix:
    """A proper rigid transform [[R, p], [0 0 0 1]] (4x4), its rotation checked by :func:`as_rotation`."""
    T = as_matrix(value, name, (4, 4))
    if list(T[3, :]) != [0, 0, 0, 1] and not all(vanishes(x - y, name) for x, y in zip(T[3, :], (0, 0, 0, 1))):
        raise InputError(f"{name}: expected a homogeneous transform with bottom row (0, 0, 0, 1), got {list(T[3, :])}")
    as_rotation(T[:3, :3], f"{name}[:3, :3]")
    return T


def as_values(values, name: str = "values") -> dict:
    """A substitution ``{symbol: value}``: keys SymPy symbols, values checked by :func:`as_expr` (no strings)."""
    if not isinstance(values, dict):
        raise InputTypeError(f"{name}: expected a dict {{symbol: value}}, got {describe(values)}")
    bad = [k for k in values if not isinstance(k, sp.Symbol)]
    if bad:
        raise InputTypeError(f"{name}: keys must be SymPy symbols, got {bad[0]!r} ({describe(bad[0])})")
    return {k: as_expr(v, f"{name}[{k}]") for k, v in values.items()}


def substitute(obj, values: dict):
    """``obj.subs(values)`` for an expression or matrix and a checked substitution (:func:`as_values`).

    When no value mentions a key (the substitution of a configuration: numbers, or other symbols),
    replacing every key at once gives what ``subs`` gives, and ``xreplace`` does it without ``subs``'s
    comparison of every subtree with every key: a research hand's fingertip 25x faster.  Otherwise
    (a value in terms of a key: ``subs`` substitutes one after another) ``subs`` itself.

    >>> q1, q2 = sp.symbols("q1 q2")
    >>> substitute(sp.cos(q1) + q2, {q1: sp.pi / 3, q2: 1})
    3/2
    >>> substitute(q1 + q2, {q1: q2, q2: 1})        # one after another, as subs does
    2
    """
    if not values:
        return obj
    values = {k: sp.sympify(v, strict=True) for k, v in values.items()}        # a posture's plain 0 becomes Integer(0)
    keys = set(values)
    if any(v.free_symbols & keys for v in values.values()):
        return obj.subs(values)
    return obj.xreplace(values)


def written_decimal(x, name: str) -> sp.Rational:
    """The decimal a float was written as — its shortest repr, which reads back to it — as an exact rational
    (``0.0435`` → 87/2000); NaN and ∞ refused."""
    x = float(x)
    if not math.isfinite(x):
        raise InputError(f"{name}: expected a finite number, got {x}")
    return sp.Integer(int(x)) if x == int(x) else sp.Rational(repr(x))


def as_instance(value, cls, name: str):
    """``value`` itself when it is a ``cls`` (a Grasp, a Contact ...), else an error naming ``name``."""
    if not isinstance(value, cls):
        raise InputTypeError(f"{name}: expected a {cls.__name__}, got {describe(value)}")
    return value


def as_real(value, name: str, positive: bool = False):
    """``value`` itself when it is a finite real number (an int, a float, a NumPy or a SymPy number such as
    ``pi/4``; bools and text refused), and, with ``positive``, > 0; else an error naming ``name``.

    >>> as_real(0.25, "eps"), as_real(sp.pi / 4, "phi")
    (0.25, pi/4)
    >>> as_real("0.25", "eps")
    Traceback (most recent call last):
    ...
    graspsym.errors.InputTypeError: eps: expected a real number, got '0.25' (str)
    """
    if isinstance(value, bool) or not (isinstance(value, numbers.Real) or isinstance(value, sp.Expr)):
        raise InputTypeError(f"{name}: expected a real number, got {describe(value)}")
    if isinstance(value, sp.Expr) and not (value.is_number and value.is_real):
        raise InputTypeError(f"{name}: expected a real number, got {describe(value)}")
    x = float(value)
    if not math.isfinite(x):
        raise InputError(f"{name}: expected a finite number, got {value}")
    if positive and not x > 0:
        raise InputError(f"{name}: expected a number > 0, got {value}")
    return value


def as_positive_int(value, name: str) -> int:
    """A count of at least one (bools and non-integers refused, naming it)."""
    return as_int_at_least(value, name, 1)


def as_flag(value, name: str):
    """``value`` itself when it is True or False (a NumPy bool too), else an error naming ``name``."""
    if not (isinstance(value, bool) or type(value).__name__ == "bool_"):
        raise InputTypeError(f"{name}: expected True or False, got {describe(value)}")
    return value


#: Tolerance for validating floating-point input (measured geometry): a float
#: quantity that should vanish (|n|² − 1, t·n) may be off by this much.
FLOAT_TOL = 1e-9


def vanishes(expr, name: str = "value") -> bool:
    """Does ``expr`` vanish?  Exact for exact input; within FLOAT_TOL for floats."""
    expr = sp.sympify(expr, strict=True)
    if expr.has(sp.Float):
        if expr.free_symbols:
            raise InputError(f"{name}: mixes floating-point numbers with symbols ({expr}), which can be decided "
                             "neither exactly nor numerically: substitute numbers for the symbols first (e.g. "
                             "Grasp.at), or make the numbers exact with sympy.nsimplify")
        return abs(complex(expr.evalf())) <= FLOAT_TOL
    return is_zero(expr)
