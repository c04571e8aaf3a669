"""Expressions evaluated at 40 digits with mpmath, the independent check of shown bases.

A shown basis is a tree whose factors and sub-minors recur in many entries (Cramer's products, Laplace
trees): :func:`value_at` evaluates each distinct subexpression once, where SymPy's ``evalf`` of the whole
took 30 s on such trees.  Used by the kernel tests and by ``benchmarks/chains.py``.
"""
from __future__ import annotations

import mpmath
import sympy as sp

_FUNCS = {sp.cos: "cos", sp.sin: "sin", sp.acos: "acos", sp.asin: "asin", sp.tan: "tan", sp.atan: "atan"}


def value_at(e, memo):
    """``e`` in mpmath at the point of ``memo`` (symbols to mpmath numbers; the values of the subexpressions
    met are added to it), at mpmath's working precision."""
    out = memo.get(e)
    if out is None:
        if e.is_Add:
            out = mpmath.fsum(value_at(a, memo) for a in e.args)
        elif e.is_Mul:
            out = mpmath.fprod(value_at(a, memo) for a in e.args)
        elif e.is_Pow:
            out = value_at(e.base, memo) ** value_at(e.exp, memo)
        elif e.is_Rational:
            out = mpmath.mpf(e.p) / e.q
        elif e.func in _FUNCS:
            out = getattr(mpmath, _FUNCS[e.func])(value_at(e.args[0], memo))
        else:
            out = mpmath.mpf(sp.N(e, mpmath.mp.dps + 5))    # π, a radical's base, an unknown function: evalf
        memo[e] = out
    return out
