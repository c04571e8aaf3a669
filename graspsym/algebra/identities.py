"""Exact tests built on the ring: is an expression identically zero, and the normal form of a sin/cos polynomial.

:func:`is_zero` converts the expression (:mod:`.convert`) and asks whether its numerator is the
ring's zero: trigonometric terms reduced modulo ``sin² + cos² = 1`` over one basis of angles,
algebraic constants modulo their minimal polynomials, so a non-zero expression is never reported
as zero.  :func:`reduce_trig` writes the normal form back as an expression.

>>> import sympy as sp
>>> q = sp.Symbol('q')
>>> is_zero(sp.sin(q)**2 + sp.cos(q)**2 - 1)
True
>>> is_zero(sp.sin(q) - 2*sp.sin(q/2)*sp.cos(q/2))
True
>>> is_zero(sp.cos(2*sp.pi/7) - 2*sp.cos(sp.pi/7)**2 + 1)
True
>>> is_zero(sp.sin(q)**2 - 1)
False
"""
from __future__ import annotations

import sympy as sp
from sympy.polys.polyerrors import BasePolynomialError

from ..errors import InexactInput
from .constants import MAX_ALGEBRAIC_DEGREE, algebraic_by_form, degree_bound
from .convert import NotConvertible, from_exprs
from .entries import entry, float_in, shown, shown_float

__all__ = ["is_zero", "reduce_trig"]


def is_zero(expr, name: str = "expr") -> bool:
    """Exact test: is ``expr`` identically zero as a function of its symbols?

    Trigonometric terms are reduced modulo ``sin² + cos² = 1`` over one basis of
    angles, algebraic constants modulo their minimal polynomials.  A non-zero
    expression is never reported as zero; an expression outside the ring
    raises :class:`~graspsym.errors.NotDecidable` naming ``name`` (a
    :class:`~graspsym.errors.BudgetExceeded` when a budget is what stops it;
    :class:`InexactInput` for a floating-point number).  A number of radicals
    outside the ring is decided by its minimal polynomial when that is small
    enough.

    >>> is_zero(sp.sin(1)**2 + sp.cos(1)**2 - 1), is_zero(sp.sqrt(1000003**2 * 1000033) - 1000003*sp.sqrt(1000033))
    (True, True)

    Returns
    -------
    bool
    """
    expr = entry(expr, name)
    try:
        ctx, [(num, _)] = from_exprs([expr])
    except NotConvertible as exc:
        decided = _by_minimal_polynomial(expr)
        if decided is not None:
            return decided
        f = float_in(expr)
        if f is not None:
            got = f"the floating-point number {shown_float(f)}" if expr == f else \
                f"{expr}, which holds the floating-point number {shown_float(f)}"
            raise InexactInput(f"{name}: expected an exact number or expression, got {got}: the exact engine decides "
                               f"only exact numbers (write it exactly, e.g. sympy.Rational('{shown_float(f)}'), or "
                               "use sympy.nsimplify)") from exc
        raise exc.renamed(f"{name}: cannot decide exactly whether {shown(expr, 300)} is zero: {exc.reason}") from exc
    return not num


def _by_minimal_polynomial(expr):
    """Is the number ``expr``, built from rationals, radicals and ``CRootOf`` alone, zero?  By SymPy's
    minimal polynomial (the polynomial x is zero's), when its degree is within ``MAX_ALGEBRAIC_DEGREE``; None when
    ``expr`` is of another kind (sin, π, floats: nothing that SymPy could take minutes or a guess over) or
    the polynomial cannot be found."""
    if not expr.is_number or expr.has(sp.sin, sp.cos) or not algebraic_by_form(expr) \
            or degree_bound(expr) > MAX_ALGEBRAIC_DEGREE:
        return None
    try:
        return sp.minimal_polynomial(expr, sp.Dummy("x")).is_Symbol
    except (BasePolynomialError, NotImplementedError, ValueError):
        return None


def reduce_trig(expr) -> sp.Expr:
    """Normal form of a polynomial in sin/cos modulo sin² + cos² = 1 (degree ≤ 1 in each sin).

    Expressions without trigonometric terms, or that are not polynomial in
    them, are returned unchanged.

    >>> a = sp.Symbol('a')
    >>> reduce_trig(sp.cos(a)**2 + sp.sin(a)**2)
    1

    Returns
    -------
    sympy.Expr
        Equal to ``expr`` as a function; each ``sin`` to degree ≤ 1.
    """
    expr = entry(expr, "expr")
    if not expr.has(sp.sin, sp.cos):
        return expr
    try:
        ctx, [(num, den)] = from_exprs([expr])
    except ValueError:                     # outside the ring (NotConvertible)
        return expr
    if den != ctx.ring().one:
        return expr
    return ctx.to_expr(num)
