"""An answer as a tree of small tuples, read before anything is built.

The nodes::

  ("n", Fraction)          a rational number            ("s", Symbol)   a symbol
  ("pi",)  ("i",)          π and the imaginary unit     ("+", (a, ...)) ("*", (a, ...))
  ("^", a, Fraction e)     a power, e rational          ("f", name, a)  sin cos tan asin acos atan (exp log)
  ("float", x)             a floating-point number      ("?", expr)     any other SymPy object
  ("[]", kind, (a, ...))   a list, tuple or set of answers

Here: the tree's exact value when it is a rational constant (its sizes checked before each
operation), its nodes, SymPy objects (or Python numbers) as trees, and the tree built as SymPy
objects once its size is known to be within the budgets.
"""
from __future__ import annotations

import math
from fractions import Fraction

import sympy as sp

from ...errors import InputError, InputTypeError
from .budgets import MAX_BITS, MAX_DEPTH, MAX_NODES, bits_exceeded, bits_of, too_large

__all__ = ["TRIG", "FUNCTIONS", "exact_value", "nodes_of", "from_sympy", "build"]

TRIG = ("sin", "cos", "tan")
FUNCTIONS = {"sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "asin": sp.asin, "acos": sp.acos, "atan": sp.atan}
_NUMERIC_ONLY = {"exp": sp.exp, "log": sp.log}          # in SymPy answers: evaluated in balls, never decided exactly


def exact_value(v, memo: dict):
    """The exact value (a Fraction) of a rational constant, or None; sizes checked before each operation."""
    key = id(v)
    if key in memo:
        return memo[key][1]
    op, out = v[0], None
    if op == "n":
        out = v[1]
    elif op in ("+", "*"):
        vals = [exact_value(x, memo) for x in v[1]]
        if all(x is not None for x in vals):
            out = Fraction(0) if op == "+" else Fraction(1)
            for x in vals:
                if op == "*" and bits_of(out) + bits_of(x) > MAX_BITS:
                    raise bits_exceeded(bits_of(out) + bits_of(x))
                out = out + x if op == "+" else out * x
    elif op == "^":
        b, e = exact_value(v[1], memo), v[2]
        if b is not None:
            if e.denominator == 1:
                if b == 0 and e < 0:
                    raise InputError("answer: it divides by zero")
                if abs(b) != 1 and b != 0 and bits_of(b) * abs(e.numerator) > MAX_BITS:
                    raise bits_exceeded(bits_of(b) * abs(e.numerator))
                out = b ** int(e)
            elif b >= 0:                                 # a half power: rational only for squares
                p, q = math.isqrt(b.numerator), math.isqrt(b.denominator)
                if p * p == b.numerator and q * q == b.denominator:
                    root = Fraction(p, q)
                    if root == 0 and e < 0:
                        raise InputError("answer: it divides by zero")
                    out = root ** int(e * 2)
    memo[key] = (v, out)                                  # (the node kept alive: ids stay unique)
    return out


def nodes_of(v):
    """The distinct nodes of a tree, without recursion."""
    seen, stack = set(), [v]
    while stack:
        x = stack.pop()
        if id(x) in seen:
            continue
        seen.add(id(x))
        yield x
        if x[0] in ("+", "*"):
            stack.extend(x[1])
        elif x[0] in ("^", "f"):
            stack.append(x[1] if x[0] == "^" else x[2])
        elif x[0] == "[]":
            stack.extend(x[2])


def from_sympy(e, budget: list, depth: int = 0):
    """A SymPy expression (or Python number) as a tree, for its size and its numeric value."""
    budget[0] -= 1
    if budget[0] < 0 or depth > 4 * MAX_DEPTH:
        raise too_large(f"more than {MAX_NODES * 10} parts", "parts", MAX_NODES * 10, None)
    if isinstance(e, bool):
        raise InputError(f"answer: {e} is not a number")
    if isinstance(e, int):
        if e.bit_length() > MAX_BITS:
            raise bits_exceeded(e.bit_length())
        return ("n", Fraction(e))
    if isinstance(e, float):
        return ("float", e)
    if isinstance(e, Fraction):
        return ("n", e)
    if isinstance(e, (str, bytes, tuple, list, dict, set, frozenset)):    # strict sympify parses their strings
        raise InputTypeError(f"answer: expected a number or SymPy expression, got {type(e).__name__}")
    if not isinstance(e, sp.Basic):
        try:
            e = sp.sympify(e, strict=True)
        except (sp.SympifyError, TypeError, ValueError):
            raise InputError(f"answer: expected a number, got {type(e).__name__}") from None
    if isinstance(e, sp.MatrixBase) or not isinstance(e, sp.Expr):
        raise InputError(f"answer: expected a number, got {type(e).__name__}")
    if e.is_Rational:
        if max(int(e.p).bit_length(), int(e.q).bit_length()) > MAX_BITS:
            raise bits_exceeded(max(int(e.p).bit_length(), int(e.q).bit_length()))
        return ("n", Fraction(int(e.p), int(e.q)))
    if e.is_Float:
        return ("float", e)
    if e.is_Atom and e in (sp.oo, sp.S.NegativeInfinity, sp.zoo, sp.nan):
        raise InputError(f"answer: {e} is not a finite number")
    if e.is_Symbol:
        return ("s", e)
    if e is sp.pi:
        return ("pi",)
    if e is sp.I:
        return ("i",)
    if e is sp.E:
        return ("f", "exp", ("n", Fraction(1)))
    if e.is_Add or e.is_Mul:
        return ("+" if e.is_Add else "*", tuple(from_sympy(a, budget, depth + 1) for a in e.args))
    if e.is_Pow and e.exp.is_Rational:
        x = e.exp
        if max(int(x.p).bit_length(), int(x.q).bit_length()) > MAX_BITS:
            raise bits_exceeded(int(x.p).bit_length())
        return ("^", from_sympy(e.base, budget, depth + 1), Fraction(int(x.p), int(x.q)))
    for name, f in FUNCTIONS.items() | _NUMERIC_ONLY.items():
        if isinstance(e, f):
            return ("f", name, from_sympy(e.args[0], budget, depth + 1))
    return ("?", e)


def build(v, memo: dict):
    """The tree as SymPy objects (only once its size is known to be within the budgets)."""
    hit = memo.get(id(v))
    if hit is not None:
        return hit[1]
    op = v[0]
    if op == "n":
        out = sp.Rational(v[1].numerator, v[1].denominator)
    elif op == "s":
        out = v[1]
    elif op == "pi":
        out = sp.pi
    elif op == "+":
        out = sp.Add(*[build(a, memo) for a in v[1]])
    elif op == "*":
        out = sp.Mul(*[build(a, memo) for a in v[1]])
    elif op == "^":
        out = sp.Pow(build(v[1], memo), sp.Rational(v[2].numerator, v[2].denominator))
    elif op == "f":
        out = FUNCTIONS[v[1]](build(v[2], memo))
    else:
        items = [build(a, memo) for a in v[2]]
        out = {"list": list, "tuple": tuple, "set": set}[v[1]](items)
    memo[id(v)] = (v, out)
    return out
