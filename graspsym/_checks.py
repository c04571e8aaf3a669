"""Input validation shared by every module, and read-only values.

Each helper raises ``TypeError`` or ``ValueError`` with a message that names
the argument, says what was expected and shows what was given.
"""
from __future__ import annotations

import numbers

import sympy as sp

from .algebra import is_zero

__all__ = ["as_vector", "as_expr", "as_nonneg_int", "describe", "vanishes", "ReadOnly", "FLOAT_TOL"]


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
    """Short, readable description of ``value`` for error messages."""
    text = repr(value)
    if len(text) > 80:
        text = text[:77] + "..."
    return f"{text} ({type(value).__name__})"


def as_expr(value, name: str) -> sp.Expr:
    """Sympify a scalar; refuse strings, containers and non-scalars."""
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name}: expected a number or SymPy expression, got the string {value!r}; "
                        "use sympy.Symbol or sympy.Rational instead of text")
    if isinstance(value, (list, tuple, dict, set)) or isinstance(value, sp.MatrixBase):
        raise TypeError(f"{name}: expected a scalar, got {describe(value)}")
    try:
        expr = sp.sympify(value, strict=True)
    except (sp.SympifyError, TypeError) as exc:
        raise TypeError(f"{name}: expected a number or SymPy expression, got {describe(value)}") from exc
    if not isinstance(expr, sp.Expr):
        raise TypeError(f"{name}: expected a scalar expression, got {describe(value)}")
    if expr.is_real is False:
        raise ValueError(f"{name}: expected a real quantity, got {expr}")
    return expr


def as_vector(value, name: str, dims=(2, 3)) -> sp.Matrix:
    """Column vector of one of the lengths in ``dims`` with SymPy entries."""
    if isinstance(dims, int):
        dims = (dims,)
    if isinstance(value, sp.MatrixBase):
        if 1 not in value.shape:
            raise ValueError(f"{name}: expected a vector, got a {value.shape[0]}x{value.shape[1]} matrix")
        items = list(value)
    elif isinstance(value, (list, tuple)):
        items = list(value)
    elif hasattr(value, "tolist") and hasattr(value, "shape"):   # numpy arrays
        items = list(value.tolist())
    else:
        raise TypeError(f"{name}: expected a vector of length {' or '.join(map(str, dims))} "
                        f"(list, tuple or sympy.Matrix), got {describe(value)}")
    if len(items) not in dims:
        raise ValueError(f"{name}: expected a vector of length {' or '.join(map(str, dims))}, "
                         f"got length {len(items)}: {items}")
    return sp.Matrix([as_expr(v, f"{name}[{k}]") for k, v in enumerate(items)])


def as_nonneg_int(value, name: str) -> int:
    """A non-negative Python int (bools refused)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name}: expected a non-negative integer, got {describe(value)}")
    if value < 0:
        raise ValueError(f"{name}: expected a non-negative integer, got {value}")
    return int(value)


#: Tolerance for validating floating-point input (measured geometry): a float
#: quantity that should vanish (|n|² − 1, t·n) may be off by this much.
FLOAT_TOL = 1e-9


def vanishes(expr) -> bool:
    """Does ``expr`` vanish?  Exact for exact input; within FLOAT_TOL for floats."""
    expr = sp.sympify(expr)
    if expr.has(sp.Float) and not expr.free_symbols:
        return abs(complex(expr.evalf())) <= FLOAT_TOL
    return is_zero(expr)
