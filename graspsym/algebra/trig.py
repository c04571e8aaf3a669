"""The trigonometric ring: sin/cos of angles and square roots of primes as polynomial variables.

Joint angles enter grasp matrices through ``sin q`` and ``cos q``.  The ring of
a :class:`TrigContext` has a variable ``s_a`` for ``sin a`` and ``c_a`` for
``cos a`` of every angle ``a``, a variable ``r_p`` for the square root of
every prime ``p``, and the remaining symbols (lengths, positions) as they
are, over QQ.  It works modulo the relations ``s² + c² − 1`` and ``r² − p``:
their leading terms are pairwise coprime, so they form a Gröbner basis and
:meth:`TrigContext.reduce` gives a unique normal form.  A polynomial vanishes
identically exactly when its normal form is zero.  Nothing here calls
``simplify``.

>>> import sympy as sp
>>> from graspsym.algebra.convert import from_exprs
>>> q = sp.Symbol('q')
>>> ctx, [(p, _)] = from_exprs([sp.sin(q)**3 + sp.cos(q)])
>>> ctx.to_expr(p)                         # sin³ = sin·(1 − cos²)
-sin(q)*cos(q)**2 + sin(q) + cos(q)
"""
from __future__ import annotations

import random
from dataclasses import dataclass, field
from functools import cached_property
from math import comb

import sympy as sp
from sympy.polys.domains.domain import Domain

__all__ = ["TrigContext", "sqrt_parts", "prime_radicals"]


def sqrt_parts(n: int) -> tuple:
    """``sqrt(n) = m * sqrt(p1 * p2 * ...)``: ``(m, [p1, p2, ...])`` with distinct primes p."""
    m, ps = 1, []
    for p, e in sp.factorint(n).items():
        m *= p ** (e // 2)
        if e % 2:
            ps.append(p)
    return m, ps


def prime_radicals(primes) -> list:
    """One ``(sqrt(p), r_p, p)`` generator per prime.

    The square roots of distinct primes are independent over QQ, so ``r_p² − p``
    generate every relation among them and normal forms are unique (``sqrt(6)``
    is ``r_2 r_3``, never a generator of its own).
    """
    return [(sp.sqrt(p), sp.Dummy(f"r_{p}"), sp.Integer(p)) for p in sorted(primes)]


@dataclass
class TrigContext:
    """The generators of a trigonometric ring and its reduction.

    ``angles`` lists the trigonometric arguments, ``pairs`` the matching
    ``(s, c)`` symbols, ``others`` the remaining free symbols, ``radicals`` the
    ``(sqrt(p), r, p)`` triples.  ``gens`` orders the generators with every
    ``s`` first, then every ``c``, the other symbols and the radicals.
    """

    angles: list = field(default_factory=list)
    pairs: list = field(default_factory=list)
    others: list = field(default_factory=list)
    radicals: list = field(default_factory=list)

    @property
    def algebraics(self) -> list:
        """The square roots ``sqrt(p)`` the radicals stand for."""
        return [a for a, _, _ in self.radicals]

    @property
    def gens(self) -> list:
        return ([s for s, _ in self.pairs] + [c for _, c in self.pairs] + list(self.others)
                + [r for _, r, _ in self.radicals])

    def ring(self) -> Domain:
        """Polynomial ring over QQ in ``gens`` (QQ itself when there are none)."""
        return sp.QQ[tuple(self.gens)] if self.gens else sp.QQ

    @cached_property
    def _atoms(self) -> list:
        """The expression each generator stands for, in the order of ``gens``."""
        return ([sp.sin(a) for a in self.angles] + [sp.cos(a) for a in self.angles]
                + list(self.others) + [a for a, _, _ in self.radicals])

    def to_expr(self, p) -> sp.Expr:
        """Ring element ``p`` as a SymPy expression in ``sin(a), cos(a)``, the symbols and ``sqrt(p)``.

        Built term by term from the generators' atoms (no substitution pass).
        """
        if not self.gens:
            return p.ring.to_sympy(p) if hasattr(p, "ring") else sp.sympify(p)
        atoms = self._atoms
        to_rational = p.ring.domain.to_sympy
        terms = []
        for monom, coeff in p.iterterms():
            factors = [atoms[i] if e == 1 else sp.Pow(atoms[i], e) for i, e in enumerate(monom) if e]
            terms.append(sp.Mul(to_rational(coeff), *factors))
        return sp.Add(*terms)

    def reduce(self, p, fold_cos: bool = False):
        """Normal form of ring element ``p``: ``s² → 1 − c²`` and ``r² → p`` until degrees are ≤ 1.

        One pass over the terms: ``s^e = s^(e mod 2)·(1 − c²)^(e div 2)`` is
        expanded binomially into a dictionary of monomials (folding an ``s``
        never creates another), so no intermediate ring products are formed.
        ``fold_cos=True`` gives the other representative, ``c² → 1 − s²``
        (equal modulo the relations; it can factor differently, e.g. the
        elbow finger's ``sin θ3 (cos θ2 + cos(θ2 + θ3))``, which in the
        sine-reduced form reads ``(1 + cos θ3)(sin(θ2 + θ3) − sin θ2)``).
        """
        if not (self.pairs or self.radicals) or not p:
            return p
        R = p.ring
        k, nr = len(self.pairs), len(self.radicals)
        folds = list(range(k, 2 * k) if fold_cos else range(k)) + list(range(R.ngens - nr, R.ngens))
        if all(m[i] < 2 for m in p.itermonoms() for i in folds):
            return p
        radicand = {R.ngens - nr + j: int(n) for j, (_, _, n) in enumerate(self.radicals)}
        out = {}
        for monom, coeff in p.iterterms():
            for key, cf in self._fold_term(monom, coeff, folds, k, radicand):
                out[key] = out.get(key, 0) + cf
        return R.dtype({m: c for m, c in out.items() if c})

    @staticmethod
    def _fold_term(monom, coeff, folds, k, radicand) -> list:
        """The monomials of one term after folding every high power (see :meth:`reduce`)."""
        high = [i for i in folds if monom[i] >= 2]
        if not high:
            return [(monom, coeff)]
        partial = [(list(monom), coeff)]
        for i in high:
            e = monom[i]
            h = e // 2
            if i < 2 * k:                      # s^e -> s^(e%2) (1 - c^2)^h (or c <-> s)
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
            else:                              # r^e -> r^(e%2) n^h
                f = radicand[i] ** h
                for ml, _ in partial:
                    ml[i] = e % 2
                partial = [(ml, cf * f) for ml, cf in partial]
        return [(tuple(ml), cf) for ml, cf in partial]

    def random_point(self, rng: random.Random, bound: int = 7) -> dict:
        """An exact point: every (s, c) rational on the unit circle, others rational, r = sqrt(p)."""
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
        for a, r, _ in self.radicals:
            point[r] = a
        return point
