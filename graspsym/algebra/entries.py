"""Matrix entries as the exact engine takes them: checked, and surveyed in one memoised walk.

:func:`matrix_of` turns a SymPy matrix, nested lists or a numpy array into a SymPy matrix, entry by
entry: strings are refused, never parsed (``sympy.Matrix(["..."])`` would evaluate them), and NaN and
±∞ are refused.  :func:`survey` says what an expression holds that the converter must know first
(floats, non-finite atoms, inverse trigonometric functions, negative powers, whatever may be
complex), remembered per subtree, so that the entries of a grasp's matrix, which share their chains'
sines, cosines and products, are walked once for the whole matrix; :func:`has_floats`,
:func:`finite` and :func:`surely_real` read it.

>>> import sympy as sp
>>> q = sp.Symbol('q', real=True)
>>> matrix_of([[sp.sin(q), 1]], "A")
Matrix([[sin(q), 1]])
>>> has_floats(sp.Matrix([[q, sp.Float(0.5)]])), finite(q + sp.oo), surely_real(sp.sqrt(2) * sp.cos(q))
(True, False, True)
"""
from __future__ import annotations

import numbers

import sympy as sp

from ..errors import InputError, InputTypeError

__all__ = ["matrix_of", "entry", "scalar", "as_int_at_least", "as_nonneg_int", "shown", "SHOWN_NODES", "has_floats",
           "float_in", "shown_float", "survey", "finite", "surely_real", "INVERSE_TRIG"]

_NON_FINITE = (sp.nan, sp.zoo, sp.oo, sp.S.NegativeInfinity)


#: the most nodes of an expression an error message prints (printing a 10⁵-node entry takes minutes)
SHOWN_NODES = 300


def shown(value, chars: int = 80) -> str:
    """``value`` as an error message shows it: its repr, cut to ``chars``; an expression or matrix of more
    than ``SHOWN_NODES`` nodes (or a sequence of more than that many items) is described, not printed.

    >>> q = sp.Symbol("q")
    >>> shown(sp.sin(q) + 1)
    'sin(q) + 1'
    >>> shown(sum(sp.sin(k * q) for k in range(1, 400)))
    'an Add of 399 terms (more than 300 nodes, not printed)'
    """
    if isinstance(value, (sp.Basic, sp.MatrixBase)):
        nodes = 0
        walk = (x for e in value for x in sp.preorder_traversal(e)) if isinstance(value, sp.MatrixBase) else \
            sp.preorder_traversal(value)
        for _ in walk:
            nodes += 1
            if nodes > SHOWN_NODES:
                what = f"a {value.rows} x {value.cols} matrix" if isinstance(value, sp.MatrixBase) else \
                    f"an {type(value).__name__} of {len(value.args)} terms" if isinstance(value, sp.Add) else \
                    f"a {type(value).__name__} of {len(value.args)} arguments"
                return f"{what} (more than {SHOWN_NODES} nodes, not printed)"
    elif isinstance(value, (list, tuple, dict, set)) and len(value) > SHOWN_NODES:
        return f"a {type(value).__name__} of {len(value)} items (not printed)"
    text = repr(value)
    return text if len(text) <= chars else text[:chars - 3] + "..."


def as_int_at_least(value, name: str, low: int) -> int:
    """A Python int ≥ ``low`` (bools refused), else an error naming ``name``: a count such as ``trials`` (0) or
    ``samples`` (1)."""
    what = {0: "a non-negative integer", 1: "a positive integer"}.get(low, f"an integer ≥ {low}")
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise InputTypeError(f"{name}: expected {what}, got {shown(value)} ({type(value).__name__})")
    if value < low:
        raise InputError(f"{name}: expected {what}, got {value}")
    return int(value)


def as_nonneg_int(value, name: str) -> int:
    """A non-negative Python int (bools refused): a count such as ``trials``."""
    return as_int_at_least(value, name, 0)


def scalar(value, where: str):
    """``value`` as strict sympify reads it, never parsing text: a string is refused, and so is a tuple, list,
    dict or set, whose strings strict sympify would still parse (and run); the error names ``where``."""
    if isinstance(value, (str, bytes)):
        raise InputTypeError(f"{where}: expected a number or SymPy expression, got the string {value!r}; strings are "
                             "never parsed or evaluated: use sympy.Symbol, sympy.Rational or sympy.sqrt")
    if isinstance(value, (tuple, list, dict, set, frozenset)):
        raise InputTypeError(f"{where}: expected a number or SymPy expression, got {shown(value)} "
                             f"({type(value).__name__})")
    try:
        return sp.sympify(value, strict=True)
    except (sp.SympifyError, TypeError) as exc:
        raise InputTypeError(f"{where}: expected a number or SymPy expression, got {shown(value)} "
                             f"({type(value).__name__})") from exc


def entry(value, where: str) -> sp.Expr:
    """One matrix entry: never a string (strings are not parsed, :func:`scalar`), always finite."""
    if isinstance(value, sp.Rational):             # SymPy's integers and rationals (most entries): as they are
        return value
    e = scalar(value, where)
    if isinstance(e, sp.Basic) and not finite(e):
        raise InputError(f"{where}: expected a finite value, got {shown(e, 300)}")
    return e


def _row(r) -> list:
    """One row of nested input: a list, tuple, array or matrix; a lone entry is a row of one (a column)."""
    if isinstance(r, sp.MatrixBase):
        return list(r)
    if hasattr(r, "tolist") and not isinstance(r, sp.Basic):
        r = r.tolist()
    return list(r) if isinstance(r, (list, tuple)) else [r]


def matrix_of(M, name: str = "M") -> sp.Matrix:
    """``M`` (a SymPy matrix, nested lists or a numpy array) as a SymPy matrix, checked entry by entry.

    Strings are refused, never parsed (``sympy.Matrix(["..."])`` would evaluate them);
    NaN and ±∞ are refused.
    """
    if isinstance(M, (str, bytes)):
        entry(M, name)
    if isinstance(M, sp.MatrixBase):             # SymPy entries: checked as they are, and the matrix copied
        try:
            if all(isinstance(x, sp.Rational) or entry(x, name) is x for x in M.flat()):
                return M.copy() if isinstance(M, sp.MutableDenseMatrix) else sp.Matrix(M)
        except (TypeError, ValueError):
            pass                                  # named with its index below
        rows = M.tolist()
    elif hasattr(M, "tolist") and hasattr(M, "shape"):          # numpy arrays
        rows = [_row(r) for r in M.tolist()]
    elif isinstance(M, (list, tuple)):
        rows = [_row(r) for r in M]
    else:
        raise InputTypeError(f"{name}: expected a matrix (sympy.Matrix, nested lists or a numpy array), got "
                        f"{type(M).__name__}")
    if len({len(r) for r in rows}) > 1:
        raise InputError(f"{name}: rows of different lengths {[len(r) for r in rows]}")
    cols = len(rows[0]) if rows else 0
    return sp.Matrix(len(rows), cols, [entry(x, f"{name}[{i}, {j}]") for i, r in enumerate(rows) for j, x in enumerate(r)])



def float_in(e):
    """The first floating-point number in ``e`` (in SymPy's sorted order), or None."""
    floats = e.atoms(sp.Float) if isinstance(e, sp.Basic) else ()
    return min(floats, key=sp.default_sort_key) if floats else None


def shown_float(f) -> str:
    """A float as its shortest decimal (0.6, not 0.600000000000000)."""
    return repr(float(f)) if f._prec <= 53 else str(f)


def has_floats(M) -> bool:
    """Does any entry of ``M`` hold a floating-point number?"""
    entries = M.flat() if isinstance(M, sp.MatrixBase) else M      # (indexing a SymPy matrix entry by entry is slow)
    return any(not e.is_Rational and "float" in survey(e) for e in entries)


#: each subtree's survey (expressions are immutable); emptied when it reaches _SURVEYS_MAX entries
_SURVEYS: dict = {}
_SURVEYS_MAX = 1 << 16
_NONE = frozenset()


def survey(e) -> frozenset:
    """What an expression holds that the converter must know first: ``"float"``, ``"non-finite"``,
    ``"inverse trig"``, ``"negative power"``, and ``"maybe complex"`` unless it is a sum of products
    of rationals, floats, π, real symbols, sines and cosines, integer powers and square roots of
    positive rationals (:func:`surely_real`).

    A subtree's survey is its own node's findings and its arguments' surveys, remembered per subtree
    (expressions are immutable): the entries of a grasp's matrix share their chains' sines, cosines
    and products, so each distinct subtree is walked once for the whole matrix (20 fingers: 1,465 of
    the 9,732 an entry-by-entry walk visits), where ``Basic.has`` and ``atoms`` would walk shared
    subtrees again for every path to them.
    """
    hit = _SURVEYS.get(e)
    if hit is not None:
        return hit
    if e.is_Atom:
        return _atom_survey(e)
    if len(_SURVEYS) >= _SURVEYS_MAX:
        _SURVEYS.clear()
    memo = _SURVEYS
    stack = [(e, False)]
    while stack:                                 # post-order without recursion: arguments before their node
        x, ready = stack.pop()
        if not ready:
            if x in memo:
                continue
            stack.append((x, True))
            stack.extend((a, False) for a in x.args if not a.is_Atom and a not in memo)
            continue
        found = set(_node_survey(x))
        for a in x.args:
            found |= _atom_survey(a) if a.is_Atom else memo[a]
        memo[x] = frozenset(found) if found else _NONE
    return memo[e]


def _atom_survey(x) -> frozenset:
    if x.is_Float:
        return frozenset(("float",))
    if x.__class__ in _NON_FINITE_TYPES:
        return frozenset(("non-finite",))
    if not (x.is_Rational or x is sp.pi or (x.is_Symbol and x.is_real)):
        return frozenset(("maybe complex",))
    return _NONE


def _node_survey(x) -> tuple:
    """What a node (not an atom) is, apart from its arguments."""
    if isinstance(x, INVERSE_TRIG):
        return ("inverse trig", "maybe complex")
    if x.is_Pow:
        neg = ("negative power",) if x.exp.is_negative else ()
        if not (x.exp.is_Integer or (x.exp == sp.S.Half and x.base.is_Rational and x.base > 0)):
            return neg + ("maybe complex",)
        return neg
    if not (x.is_Add or x.is_Mul or isinstance(x, (sp.sin, sp.cos))):
        return ("maybe complex",)
    return ()


def finite(e) -> bool:
    """Does ``e`` hold no nan, ±∞ or zoo?  (:func:`survey`'s walk: shared subtrees visited once.)"""
    return "non-finite" not in survey(e)


def surely_real(e) -> bool:
    """Is ``e`` real for every real value of its symbols, by its form alone (no assumption queries)?

    True for sums and products of rationals, floats, π, symbols declared real, sin and cos, integer
    powers and square roots of positive rationals; False means only "not by this rule".
    """
    return "maybe complex" not in survey(e)


_NON_FINITE_TYPES = frozenset(type(x) for x in _NON_FINITE)


INVERSE_TRIG = (sp.atan, sp.asin, sp.acos, sp.atan2, sp.acot)
