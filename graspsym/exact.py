"""Exact arithmetic on trigonometric polynomials.

Joint angles enter grasp matrices through ``sin q`` and ``cos q``.  graspsym
treats ``s = sin q`` and ``c = cos q`` as polynomial variables and works modulo
the circle relations ``s**2 + c**2 - 1``.  Those relations form a Gröbner
basis (their leading terms ``s**2`` are pairwise coprime), so reduction gives a
unique normal form: an expression is identically zero exactly when its normal
form is zero.  Nothing here calls ``simplify``.

Algebraic constants such as ``sqrt(3)`` are kept exact by building the
coefficient field explicitly (``QQ<sqrt(3)>``), never SymPy's slow ``EX``.

>>> import sympy as sp
>>> q = sp.Symbol('q')
>>> is_zero(sp.sin(q)**2 + sp.cos(q)**2 - 1)
True
>>> is_zero(sp.sin(2*q) - 2*sp.sin(q)*sp.cos(q))
True
>>> is_zero(sp.sin(q)**2 - 1)
False
"""
from __future__ import annotations

import random
from dataclasses import dataclass, field

import sympy as sp

__all__ = ["TrigContext", "is_zero", "reduce_trig", "circle_points", "algebraic_constants"]


def algebraic_constants(exprs) -> list:
    """Irrational algebraic numbers such as ``sqrt(2)`` appearing in ``exprs``."""
    found = set()
    for e in exprs:
        for p in sp.sympify(e).atoms(sp.Pow):
            if p.base.is_Rational and p.exp.is_Rational and not p.exp.is_Integer:
                found.add(sp.Pow(p.base, sp.Rational(1, p.exp.q)))
    return sorted(found, key=sp.default_sort_key)


@dataclass
class TrigContext:
    """Replacement of ``sin(a), cos(a)`` by polynomial variables ``s_a, c_a``.

    ``angles`` lists the trigonometric arguments found, ``pairs`` the matching
    ``(s, c)`` symbols, ``others`` the remaining free symbols.  ``gens`` orders
    all generators with every ``s`` first, which makes the circle relations a
    Gröbner basis for lex order.
    """

    angles: list = field(default_factory=list)
    pairs: list = field(default_factory=list)
    others: list = field(default_factory=list)
    algebraics: list = field(default_factory=list)

    @classmethod
    def from_exprs(cls, exprs) -> "TrigContext":
        exprs = [sp.expand_trig(sp.sympify(e)) for e in exprs]
        angles = set()
        for e in exprs:
            for f in e.atoms(sp.sin, sp.cos):
                angles.add(f.args[0])
        angles = sorted(angles, key=sp.default_sort_key)
        pairs = [(sp.Dummy(f"s_{a}"), sp.Dummy(f"c_{a}")) for a in angles]
        ctx = cls(angles, pairs, [], algebraic_constants(exprs))
        free = set()
        for e in exprs:
            free |= ctx.to_poly_expr(e).free_symbols
        trig_syms = {s for pair in pairs for s in pair}
        ctx.others = sorted(free - trig_syms, key=sp.default_sort_key)
        return ctx

    @property
    def gens(self) -> list:
        return [s for s, _ in self.pairs] + [c for _, c in self.pairs] + list(self.others)

    @property
    def relations(self) -> list:
        return [s**2 + c**2 - 1 for s, c in self.pairs]

    def ring(self):
        """Polynomial ring over QQ (or QQ<algebraics>) in ``gens``."""
        base = sp.QQ.algebraic_field(*self.algebraics) if self.algebraics else sp.QQ
        return base[tuple(self.gens)] if self.gens else base

    def to_poly_expr(self, expr) -> sp.Expr:
        """``expr`` with ``sin(a), cos(a)`` replaced by ``s_a, c_a``."""
        expr = sp.expand_trig(sp.sympify(expr))
        rep = {}
        for a, (s, c) in zip(self.angles, self.pairs):
            rep[sp.sin(a)] = s
            rep[sp.cos(a)] = c
        out = expr.xreplace(rep)
        if out.atoms(sp.sin, sp.cos):
            raise ValueError(f"trigonometric term left after substitution in {expr}; "
                             "arguments must be sums of the configuration variables")
        return out

    def from_poly_expr(self, expr) -> sp.Expr:
        rep = {}
        for a, (s, c) in zip(self.angles, self.pairs):
            rep[s] = sp.sin(a)
            rep[c] = sp.cos(a)
        return sp.sympify(expr).xreplace(rep)

    def reduce(self, p):
        """Normal form of ring element ``p`` modulo the circle relations.

        Every ``s**2`` is replaced by ``1 - c**2`` until ``s`` has degree <= 1.
        """
        if not self.pairs:
            return p
        R = p.ring
        for k, (s, c) in enumerate(self.pairs):
            gs, gc = R.gens[k], R.gens[len(self.pairs) + k]
            i = k
            if p == p.ring.zero:
                return p
            if max((m[i] for m in p.monoms()), default=0) < 2:
                continue
            # split p = sum_j a_j(s-free) * s**j and fold s**2 -> 1 - c**2
            out = R.zero
            one_minus = R.one - gc**2
            for monom, coeff in p.terms():
                e = monom[i]
                rest = list(monom)
                rest[i] = e % 2
                term = R({tuple(rest): coeff})
                out += term * one_minus ** (e // 2)
            p = out
        return p

    def random_point(self, rng: random.Random, bound: int = 7) -> dict:
        """An exact rational point: every (s, c) on the unit circle, others rational."""
        point = {}
        for s, c in self.pairs:
            while True:
                t = sp.Rational(rng.randint(-bound, bound), rng.randint(1, bound))
                if t != 0:
                    break
            point[s] = 2 * t / (1 + t**2)
            point[c] = (1 - t**2) / (1 + t**2)
        for x in self.others:
            value = sp.Rational(rng.randint(1, 4 * bound), rng.randint(1, bound))
            positive = x.is_positive or x.is_nonnegative
            point[x] = value if positive else value * rng.choice((1, -1))
        return point


def circle_points(ctx: TrigContext, count: int, seed: int = 0) -> list:
    """``count`` reproducible exact rational points for ``ctx`` (see ``random_point``)."""
    rng = random.Random(seed)
    return [ctx.random_point(rng) for _ in range(count)]


def is_zero(expr) -> bool:
    """Exact test: is ``expr`` identically zero as a function of its symbols?

    Trigonometric terms are reduced modulo ``sin**2 + cos**2 = 1``; algebraic
    constants are handled in their number field.  A non-zero expression is
    never reported as zero.
    """
    expr = sp.sympify(expr)
    ctx = TrigContext.from_exprs([expr])
    num = sp.fraction(sp.together(ctx.to_poly_expr(expr)))[0]
    R = ctx.ring()
    try:
        p = R.from_sympy(sp.expand(num))
    except (sp.CoercionFailed, NotImplementedError, sp.polys.polyerrors.GeneratorsError) as exc:
        raise ValueError(f"cannot decide exactly whether {expr} is zero: it is not a polynomial "
                         "in sin/cos of its angles, its symbols and algebraic numbers") from exc
    if not ctx.gens:
        return p == R.zero
    return ctx.reduce(p) == R.zero


def reduce_trig(expr) -> sp.Expr:
    """Normal form of a polynomial in sin/cos modulo sin² + cos² = 1 (degree ≤ 1 in each sin).

    Expressions without trigonometric terms, or that are not polynomial in
    them, are returned unchanged.

    >>> a = sp.Symbol('a')
    >>> reduce_trig(sp.cos(a)**2 + sp.sin(a)**2)
    1
    """
    expr = sp.sympify(expr)
    if not expr.has(sp.sin, sp.cos):
        return expr
    ctx = TrigContext.from_exprs([expr])
    R = ctx.ring()
    try:
        p = R.from_sympy(sp.expand(ctx.to_poly_expr(expr)))
    except (sp.CoercionFailed, NotImplementedError, sp.polys.polyerrors.GeneratorsError, ValueError):
        return expr
    return ctx.from_poly_expr(R.to_sympy(ctx.reduce(p)))
