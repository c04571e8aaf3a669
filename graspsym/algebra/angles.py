"""The angles of a set of expressions, written over one basis that is linearly independent over QQ.

Every argument of ``sin``/``cos`` is decomposed as

    Σ r · b · m  +  r_π · π,        r, r_π rational,

where m is a monomial in the symbols and b ∈ {1, √d, π, π√d} (d squarefree).
Each pair ``(b, m)`` with m ≠ 1, and each ``(b, 1)`` with b ∈ {1, √d}, is a
*direction*; the arguments' coefficients along one direction are integer
multiples of one basis angle ``θ = ρ·b·m`` (ρ the gcd of the coefficients, or 1
when they are all integers), so ``sin(q)`` and ``sin(q/2)`` share ``θ = q/2``,
and ``sin(1/3)`` and ``sin(2/3)`` share ``θ = 1/3``.  The part ``r_π·π``
(rational multiples of π) is a root of unity: it becomes a multiple of 2π/M
(:mod:`.constants`).

Why sin and cos of different basis angles are independent variables (no
relation but ``s² + c² = 1`` each): for symbol directions, the exponentials
``e^{iθ}`` of QQ-linearly independent polynomial functions are algebraically
independent over the polynomial functions; for numeric directions (θ = r or
r√d, an algebraic number), the Lindemann–Weierstrass theorem says that
``e^{iθ_1}, …, e^{iθ_n}`` are algebraically independent over the algebraic
numbers when the θ_k are algebraic and linearly independent over QQ.  Numeric
angles outside that theorem (π√2, e, log 2, π²) are refused: no theorem
decides them.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from math import gcd

import sympy as sp

__all__ = ["AngleBasis", "Direction", "AngleError", "MAX_MULTIPLE"]

#: the largest multiple of a basis angle expanded by the angle-addition formulas (sin(37/100) and
#: sin(1/3) share the basis angle 1/300 with multiples 111 and 100: refused, not expanded)
MAX_MULTIPLE = 64


class AngleError(ValueError):
    """A trigonometric argument graspsym cannot write over an angle basis exactly."""


@dataclass(frozen=True)
class Direction:
    """A QQ-independent direction ``b·m`` (constant b, monomial m) and its basis angle ``ρ·b·m``."""

    b: sp.Expr
    m: sp.Expr
    rho: sp.Rational

    @property
    def angle(self) -> sp.Expr:
        return self.rho * self.b * self.m

    @property
    def numeric(self) -> bool:
        return self.m == 1


def _is_monomial(m) -> bool:
    """A product of symbols to positive integer powers (or 1)."""
    for f in sp.Mul.make_args(m):
        if f.is_Symbol or f == 1:
            continue
        if f.is_Pow and f.base.is_Symbol and f.exp.is_Integer and f.exp > 0:
            continue
        return False
    return True


def _constant_kind(c, arg):
    """``c`` as one of 1, √d, π, π√d (d squarefree): the constant b of a direction, else AngleError."""
    if c == 1 or c == sp.pi:
        return c
    rest = c / sp.pi if c.has(sp.pi) else c
    if rest.is_Pow and rest.base.is_Integer and rest.base > 1 and rest.exp == sp.Rational(1, 2):
        return c
    raise AngleError(f"sin/cos argument {arg}: the constant {c} is neither rational, a rational multiple of π nor "
                     "of the form r·√d; graspsym decides exactly only angles whose numeric part is rational, "
                     "r·√d (algebraic: Lindemann–Weierstrass) or a rational multiple of π (a root of unity)")


def decompose(arg) -> tuple:
    """``({(b, m): r}, r_π)``: ``arg`` along its directions, and its rational multiple of π."""
    terms, r_pi = {}, sp.Integer(0)
    for term in sp.Add.make_args(sp.expand(arg)):
        coeff, rest = term.as_coeff_Mul()
        if not coeff.is_Rational:
            raise AngleError(f"sin/cos argument {arg}: expected exact numbers, got the coefficient {coeff}")
        if rest.free_symbols:
            const, mono = rest.as_independent(*rest.free_symbols, as_Add=False)
        else:
            const, mono = rest, sp.Integer(1)
        if not _is_monomial(mono):
            raise AngleError(f"sin/cos argument {arg}: the term {term} is not a monomial in the symbols; "
                             "arguments must be polynomials in the symbols (joint angles, their sums and multiples)")
        b = _constant_kind(const, arg)
        if mono == 1 and b == sp.pi:
            r_pi += coeff
            continue
        if mono == 1 and b.has(sp.pi):
            raise AngleError(f"sin/cos argument {arg}: the angle {term} (an irrational multiple of π) is "
                             "transcendental, and no theorem decides its relations with the other angles")
        terms[(b, mono)] = terms.get((b, mono), 0) + coeff
    return {k: v for k, v in terms.items() if v != 0}, r_pi


def _rational_gcd(values) -> sp.Rational:
    """The largest positive rational ρ with every value an integer multiple of ρ."""
    fr = [Fraction(int(v.p), int(v.q)) for v in values]
    num = 0
    den = 1
    for f in fr:
        den = den * f.denominator // gcd(den, f.denominator)
    for f in fr:
        num = gcd(num, abs(f.numerator * (den // f.denominator)))
    return sp.Rational(num, den)


class AngleBasis:
    """The basis angles of a set of trigonometric arguments, and each argument over it.

    ``directions`` (sorted), ``pi_parts`` (the rational multiples of π met, for
    the cyclotomic part) and :meth:`express`: an argument as integer multiples
    of the basis angles plus its rational multiple of π.
    """

    def __init__(self, args):
        self._parts = {a: decompose(a) for a in args}
        coeffs = {}
        for terms, _ in self._parts.values():
            for key, r in terms.items():
                coeffs.setdefault(key, set()).add(r)
        directions = []
        for (b, m), values in coeffs.items():
            rho = _rational_gcd(values) if any(not v.is_Integer for v in values) else sp.Integer(1)
            directions.append(Direction(b, m, rho))
        self.directions = sorted(directions, key=lambda d: sp.default_sort_key(d.angle))
        self._index = {(d.b, d.m): k for k, d in enumerate(self.directions)}
        self.pi_parts = sorted({r for _, r in self._parts.values() if r != 0}, key=sp.default_sort_key)
        for arg in args:
            self.express(arg)                 # check every multiple against the budget now

    @property
    def has_numeric(self) -> bool:
        """Is any basis angle a number (an algebraic angle such as 1/3 rad)?"""
        return any(d.numeric for d in self.directions)

    def express(self, arg) -> tuple:
        """``({direction index: integer multiple}, r_π)`` for an argument met at construction."""
        terms, r_pi = self._parts[arg]
        out = {}
        for key, r in terms.items():
            k = self._index[key]
            n = r / self.directions[k].rho
            if abs(n) > MAX_MULTIPLE:
                raise AngleError(f"sin/cos argument {arg}: it is {n} times the basis angle "
                                 f"{self.directions[k].angle} shared with the other arguments; expanding more "
                                 f"than {MAX_MULTIPLE} multiples is refused (use a symbol for this angle)")
            out[k] = int(n)
        return out, r_pi
