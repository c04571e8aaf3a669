"""The trigonometric ring: sin/cos of basis angles and algebraic constants as polynomial variables.

The ring of a :class:`TrigContext` has a variable ``s`` for ``sin θ`` and ``c``
for ``cos θ`` of every basis angle θ (:mod:`.angles`), the remaining symbols
(lengths, positions) as they are, and generators for the algebraic constants
(:mod:`.constants`): ``r_p`` for the square roots of primes, ``w =
cos(2π/M)`` for the cyclotomic numbers and one ``b`` per other algebraic
number, over QQ.  It works modulo the relations ``s² + c² − 1``,
``r_p² − p``, ``ψ(w)`` and ``f(b)``: their leading terms are pairwise
coprime, so they form a Gröbner basis and :meth:`TrigContext.reduce` gives a
unique normal form.  The constants were chosen so that the relations
generate every relation among them, and the angles so that their sines and
cosines are independent; so a polynomial vanishes identically exactly when
its normal form is zero.  Nothing here calls ``simplify``.

>>> import sympy as sp
>>> from graspsym.algebra.convert import from_exprs
>>> q = sp.Symbol('q')
>>> ctx, [(p, _)] = from_exprs([sp.sin(q)**3 + sp.cos(q)])
>>> ctx.to_expr(p)                         # sin³ = sin·(1 − cos²)
-sin(q)*cos(q)**2 + sin(q) + cos(q)
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from math import comb

import sympy as sp
from sympy.polys.domains.domain import Domain

from . import flintring
from .constants import Cyclotomic, modular_primes

__all__ = ["TrigContext", "PlainArith", "sqrt_parts"]


def sqrt_parts(n: int) -> tuple:
    """``sqrt(n) = m * sqrt(p1 * p2 * ...)``: ``(m, [p1, p2, ...])`` with distinct primes p."""
    m, ps = 1, []
    for p, e in sp.factorint(n).items():
        m *= p ** (e // 2)
        if e % 2:
            ps.append(p)
    return m, ps


@dataclass
class TrigContext:
    """The generators of a trigonometric ring and its reduction.

    ``angles`` lists the basis angles, ``pairs`` the matching ``(s, c)``
    symbols, ``others`` the symbols that enter polynomially (π too, when it
    does), ``radicals`` the ``(sqrt(p), r, p)`` triples of square roots kept as
    generators, ``cyclotomic`` the field of ``w = cos(2π/M)`` (or None) with its
    generator ``u``, ``algebraics`` the ``(number, b, minimal polynomial)`` triples
    of the other constants.  ``gens`` orders the generators: every ``s``, every
    ``c``, the other symbols, the radicals, u, the other constants.
    """

    angles: list = field(default_factory=list)
    pairs: list = field(default_factory=list)
    others: list = field(default_factory=list)
    radicals: list = field(default_factory=list)
    cyclotomic: Cyclotomic | None = None
    u: sp.Dummy | None = None
    algebraics: list = field(default_factory=list)

    @property
    def constants(self) -> list:
        """The constant generators, in order."""
        return [r for _, r, _ in self.radicals] + ([self.u] if self.u is not None else []) \
            + [b for _, b, _ in self.algebraics]

    @property
    def gens(self) -> list:
        return ([s for s, _ in self.pairs] + [c for _, c in self.pairs] + list(self.others) + self.constants)

    def ring(self) -> Domain:
        """Polynomial ring over QQ in ``gens`` (QQ itself when there are none)."""
        return sp.QQ[tuple(self.gens)] if self.gens else sp.QQ

    @cached_property
    def _atoms(self) -> list:
        """The expression each generator stands for, in the order of ``gens``."""
        # kept as the cosine (SymPy would rewrite cos(π/10) as a nested radical, slow to multiply and to read)
        cyc = [sp.cos(2 * sp.pi / self.cyclotomic.M, evaluate=False)] if self.u is not None else []
        return ([sp.sin(a) for a in self.angles] + [sp.cos(a) for a in self.angles] + list(self.others)
                + [a for a, _, _ in self.radicals] + cyc + [a for a, _, _ in self.algebraics])

    @cached_property
    def _relations(self) -> dict:
        """For each constant generator's index: (degree d, rule giving x^e, e ≥ d, as {j: coeff}, j < d)."""
        n = len(self.gens) - len(self.constants)
        rules = {}
        for k, (_, _, p) in enumerate(self.radicals):
            rules[n + k] = (2, lambda e, p=int(p): {e % 2: sp.QQ(p) ** (e // 2)})
        n += len(self.radicals)
        if self.u is not None:
            rules[n] = (self.cyclotomic.D, _PowerTable([sp.QQ(int(c.p), int(c.q)) for c in self.cyclotomic.psi]))
            n += 1
        for k, (_, _, f) in enumerate(self.algebraics):
            rules[n + k] = (len(f) - 1, _PowerTable([sp.QQ(int(c.p), int(c.q)) for c in f]))
        return rules

    def to_expr(self, p) -> sp.Expr:
        """Ring element ``p`` as a SymPy expression in sin/cos of the basis angles, the symbols and the constants.

        Built term by term from the generators' atoms (no substitution pass).
        """
        if not self.gens:
            return p.ring.to_sympy(p) if hasattr(p, "ring") else sp.sympify(p)
        atoms, powers = self._atoms, self._powers
        to_rational = p.ring.domain.to_sympy
        terms = []
        for monom, coeff in p.iterterms():
            factors = []
            for i, e in enumerate(monom):
                if e:
                    if (i, e) not in powers:
                        powers[(i, e)] = atoms[i] if e == 1 else sp.Pow(atoms[i], e)
                    factors.append(powers[(i, e)])
            terms.append(sp.Mul(to_rational(coeff), *factors))
        return sp.Add(*terms)

    @cached_property
    def _powers(self) -> dict:
        return {}

    def reduce(self, p, fold_cos: bool = False):
        """Normal form of ring element ``p``: ``s² → 1 − c²``, constants below their degrees.

        One pass over the terms: ``s^e = s^(e mod 2)·(1 − c²)^(e div 2)`` is
        expanded binomially into a dictionary of monomials (folding an ``s``
        never creates another), then each constant's high powers are replaced
        by their remainders modulo its minimal polynomial.  ``fold_cos=True``
        gives the other representative, ``c² → 1 − s²`` (equal modulo the
        relations; it can factor differently, e.g. the elbow finger's
        ``sin θ3 (cos θ2 + cos(θ2 + θ3))``, which in the sine-reduced form reads
        ``(1 + cos θ3)(sin(θ2 + θ3) − sin θ2)``).
        """
        if not (self.pairs or self._relations) or not p:
            return p
        R = p.ring
        k = len(self.pairs)
        circle = list(range(k, 2 * k) if fold_cos else range(k))
        limits = [(i, 2) for i in circle] + [(i, d) for i, (d, _) in self._relations.items()]
        if all(m[i] < d for m in p.itermonoms() for i, d in limits):
            return p
        if not fold_cos and flintring.enabled():
            F = self.flint()
            return F.back(F.normal(F.to(p)))
        out = {}
        for monom, coeff in p.iterterms():
            for m1, c1 in _fold_circle(monom, coeff, circle, k):
                for key, cf in self._fold_constants(m1, c1):
                    out[key] = out.get(key, 0) + cf
        return R.dtype({m: c for m, c in out.items() if c})

    def relation_polys(self) -> list:
        """The relations as ``{exponents: coefficient}`` dicts: ``s² + c² − 1`` for each angle, then each constant's."""
        n, k = len(self.gens), len(self.pairs)
        unit = lambda i, e: tuple(e if j == i else 0 for j in range(n))
        out = [{unit(i, 2): 1, unit(k + i, 2): 1, (0,) * n: -1} for i in range(k)]
        for i, (d, rule) in self._relations.items():
            top = {unit(i, d): 1}
            for j, c in rule(d).items():                # x^d = Σ c_j x^j
                top[unit(i, j)] = top.get(unit(i, j), 0) - c
            out.append({m: c for m, c in top.items() if c})
        return out

    def flint(self) -> "flintring.FlintRing":
        """The ring mirrored in FLINT, with these relations (built once): see :mod:`.flintring`."""
        if "_flint" not in self.__dict__:
            F = flintring.FlintRing(self.ring())
            F.set_relations(self.relation_polys())
            self.__dict__["_flint"] = F
        return self.__dict__["_flint"]

    def arith(self, polys=None):
        """Where products and normal forms run: :meth:`flint` when FLINT is on, else :class:`PlainArith`.

        Both have ``to`` (ring element in), ``back`` (out), ``normal``, ``zero`` and ``one``.  With
        ``polys``, FLINT's ring is cut to the generators they use (each angle's ``s`` and ``c``
        together): every element passed to ``to`` must then be one of them or their product.
        """
        if not (flintring.enabled() and self.gens):
            return PlainArith(self)
        if polys is None:
            return self.flint()
        used = set()
        for p in polys:
            for m in p.itermonoms():
                used.update(i for i, e in enumerate(m) if e)
        k = len(self.pairs)
        used |= {i + k for i in used if i < k} | {i - k for i in used if k <= i < 2 * k}
        return self.flint().sub(sorted(used) or [0])

    def _fold_constants(self, monom, coeff) -> list:
        terms = [(monom, coeff)]
        for i, (d, rule) in self._relations.items():
            nxt = []
            for m, c in terms:
                if m[i] < d:
                    nxt.append((m, c))
                    continue
                for j, cj in rule(m[i]).items():
                    nxt.append((m[:i] + (j,) + m[i + 1:], c * cj))
            terms = nxt
        return terms

    @cached_property
    def primes(self) -> list:
        """Primes for modular evaluation with the constants' images (see :func:`.constants.modular_primes`)."""
        return modular_primes(self.cyclotomic.M if self.u is not None else 0,
                              tuple(int(p) for _, _, p in self.radicals),
                              tuple(tuple(f) for _, _, f in self.algebraics))


class PlainArith:
    """The pure-SymPy twin of :class:`~graspsym.algebra.flintring.FlintRing`: elements stay PolyElements."""

    def __init__(self, ctx: TrigContext):
        R = ctx.ring()
        self.zero, self.one, self.normal, self.div_exact = R.zero, R.one, ctx.reduce, R.exquo

    @staticmethod
    def to(p):
        return p

    @staticmethod
    def back(p):
        return p


def _fold_circle(monom, coeff, circle, k) -> list:
    """The monomials of one term after ``s^e → s^(e%2)(1 − c²)^(e//2)`` (or c ↔ s) for every high power."""
    high = [i for i in circle if monom[i] >= 2]
    if not high:
        return [(monom, coeff)]
    partial = [(list(monom), coeff)]
    for i in high:
        e = monom[i]
        h = e // 2
        j = k + i if i < k else i - k
        nxt = []
        for ml, cf in partial:
            for m in range(h + 1):
                ml2 = list(ml)
                ml2[i] = e % 2
                ml2[j] += 2 * m
                b = comb(h, m)
                nxt.append((ml2, cf * b if m % 2 == 0 else -cf * b))
        partial = nxt
    return [(tuple(ml), cf) for ml, cf in partial]


class _PowerTable:
    """x^e modulo a monic polynomial f (coefficients low to high), cached: ``table(e) -> {j: coeff}``."""

    def __init__(self, f):
        self.f, self.d = f, len(f) - 1
        self.cache = {}

    def __call__(self, e: int) -> dict:
        if e < self.d:
            return {e: sp.QQ(1)}
        if e not in self.cache:
            prev = self(e - 1)                        # x^e = x · x^(e−1)
            out = {}
            for j, c in prev.items():
                if j + 1 < self.d:
                    out[j + 1] = out.get(j + 1, 0) + c
                else:                                 # x^d = −Σ f_j x^j
                    for i in range(self.d):
                        out[i] = out.get(i, 0) - c * self.f[i]
            self.cache[e] = {j: c for j, c in out.items() if c}
        return self.cache[e]
