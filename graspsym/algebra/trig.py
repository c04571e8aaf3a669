"""The trigonometric ring: sin/cos of basis angles and algebraic constants as polynomial variables.

The ring of a :class:`TrigContext` has a variable ``s`` for ``sin θ`` and ``c``
for ``cos θ`` of every basis angle θ (:mod:`.angles`), the remaining symbols
(lengths, positions) as they are, and generators for the algebraic constants
(:mod:`.constants`): ``r_n`` for the square roots of the radicands n, ``w =
cos(2π/M)`` for the cyclotomic numbers and one ``b`` per other algebraic
number, over QQ.  It works modulo the relations ``s² + c² − 1``,
``r_n² − n``, ``ψ(w)`` and ``f(b)``: their leading terms are pairwise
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

import sympy as sp
from sympy.polys.domains.domain import Domain

from . import flintring
from .circlefold import _fold_circle, _PowerTable
from .constants import Cyclotomic, Radicands, modular_primes
from .factor import RingArith, from_subring
from .showing import Showing

__all__ = ["TrigContext", "PlainArith", "sqrt_parts"]


def sqrt_parts(n: int) -> tuple:
    """``sqrt(n) = m * sqrt(b1 * b2 * ...)``: ``(m, [b1, b2, ...])`` over the radicands of n alone
    (:class:`~.constants.Radicands`: the primes below its trial-division bound, the rest unfactored).

    >>> sqrt_parts(12), sqrt_parts(1000003**2 * 1000033)
    ((2, [3]), (1, [1000039000207000297]))
    """
    return Radicands([n]).split(n)


@dataclass
class TrigContext(Showing):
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
    # how to_expr shows: each power by (generator, exponent), its rank, each monomial's part (:meth:`_part`)
    _powers: dict = field(default_factory=dict, init=False, repr=False, compare=False)
    _ranks: dict = field(default_factory=dict, init=False, repr=False, compare=False)
    _parts_of: dict = field(default_factory=dict, init=False, repr=False, compare=False)
    _fkeys: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    @property
    def constants(self) -> list:
        """The constant generators, in order."""
        return [r for _, r, _ in self.radicals] + ([self.u] if self.u is not None else []) \
            + [b for _, b, _ in self.algebraics]

    @cached_property
    def gens(self) -> list:
        return ([s for s, _ in self.pairs] + [c for _, c in self.pairs] + list(self.others) + self.constants)

    @cached_property
    def compound(self) -> bool:
        """Are some basis angles sums of angles (θ2 + θ3)?  Then a factor such as sin θ3 is
        two terms over the basis, and is shown in sums of angles (:func:`.fourier.shown`)."""
        return any(a.is_Add for a in self.angles)

    def ring(self) -> Domain:
        """Polynomial ring over QQ in ``gens`` (QQ itself when there are none); built once."""
        if "_ring" not in self.__dict__:       # SymPy's own ring cache hashes every generator on each lookup
            self.__dict__["_ring"] = sp.QQ[tuple(self.gens)] if self.gens else sp.QQ
        return self.__dict__["_ring"]

    def restricted(self, idx) -> tuple:
        """``(sub, embed)``: the context of the basis angles ``idx`` only, and the map of its ring into this one.

        ``sub`` keeps every symbol and constant and the angles ``idx`` (in that order); its ring is
        the subring of elements using no other angle, with the same relations, so a normal form
        there is one here.  ``embed`` puts a ``sub`` ring element in this ring (exponents moved to
        their generators' places).  A grasp's entries each use one finger's angles: built in the
        finger's ring, every product pays for a dozen exponents rather than every finger's.
        """
        idx = list(idx)
        sub = TrigContext([self.angles[i] for i in idx], [self.pairs[i] for i in idx], self.others,
                          self.radicals, self.cyclotomic, self.u, self.algebraics)
        k, ks = len(self.pairs), len(idx)
        shift = 2 * (k - ks)
        sub.__dict__["_relations"] = {i - shift: rule for i, rule in self._relations.items()}
        pos = self.restricted_gens(idx)
        R = self.ring()
        return sub, lambda p: from_subring(p, pos, R)

    def restricted_gens(self, idx) -> list:
        """Where the generators of :meth:`restricted` ``(idx)`` are among this context's: the angles' s,
        their c, then every symbol and constant (increasing, so both rings order monomials alike)."""
        idx, k = list(idx), len(self.pairs)
        return idx + [k + i for i in idx] + list(range(2 * k, len(self.gens)))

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
        circle, pick, bounds = self._limits(fold_cos)
        # the largest exponent of each generator a relation bounds (s, or c, and the constants)
        if all(t < d for t, d in zip(map(max, zip(*map(pick, p.itermonoms()))), bounds)):
            return p
        if flintring.enabled() and len(p) > _SMALL:
            F = self._flint_for([p])
            if not fold_cos:
                return F.back(F.normal(F.to(p)))
            # c² → 1 − s² is s² → 1 − c² with every s and c swapped (the relation is symmetric)
            swap = self._swap_gens(F)
            return F.back(F.normal(F.to(p).compose(*swap)).compose(*swap))
        out = {}
        for monom, coeff in p.iterterms():
            for m1, c1 in _fold_circle(monom, coeff, circle, k):
                for key, cf in self._fold_constants(m1, c1):
                    out[key] = out.get(key, 0) + cf
        return R.dtype({m: c for m, c in out.items() if c})

    def fold_cos_in(self, F, f):
        """:meth:`reduce` with ``fold_cos=True`` of a normal form held in FLINT: f, an element of F (a ring of
        :meth:`arith`, each angle's ``s`` and ``c`` together), folded in F; f itself when it has no ``c²``."""
        m = sum(1 for i in F.gens_idx if i < len(self.pairs))
        if not m or max(f.degrees()[m:2 * m]) < 2:
            return f
        swap = self._swap_gens(F)
        return F.normal(f.compose(*swap)).compose(*swap)

    def _limits(self, fold_cos: bool) -> tuple:
        """``(circle, pick, bounds)``: the generators folded (each s, or each c), a reader of the exponents
        the relations bound from a monomial, and those bounds (2 for a circle's, d for a constant's); once."""
        key = "_limits_cos" if fold_cos else "_limits_sin"
        hit = self.__dict__.get(key)
        if hit is None:
            k = len(self.pairs)
            circle = list(range(k, 2 * k) if fold_cos else range(k))
            limits = [(i, 2) for i in circle] + [(i, d) for i, (d, _) in self._relations.items()]
            hit = self.__dict__[key] = (circle, flintring.tuple_getter([i for i, _ in limits]),
                                        tuple(d for _, d in limits))
        return hit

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

    def _swap_gens(self, F) -> list:
        """FLINT's generators with each angle's s and c exchanged (an involution; in a ring cut to some
        angles, their s come first and their c next in the same order, as in the full ring)."""
        gens, k = list(F.ctx.gens()), len(self.pairs)
        m = sum(1 for i in F.gens_idx if i < k)
        return gens[m:2 * m] + gens[:m] + gens[2 * m:]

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
        return self._flint_for(polys)

    def _flint_for(self, polys):
        """FLINT's ring cut to the generators ``polys`` use, each angle's ``s`` and ``c`` together."""
        k = len(self.pairs)
        partners = lambda used: {i + k for i in used if i < k} | {i - k for i in used if k <= i < 2 * k}
        return self.flint().used_by(polys, together=partners)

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
        """:meth:`primes_for` salt 0 (a fixed draw: for tests and examples)."""
        return self.primes_for(0)

    def primes_for(self, salt: int) -> list:
        """Primes for modular evaluation with the constants' images, drawn with ``salt``
        (see :func:`.constants.modular_primes`)."""
        return modular_primes(self.cyclotomic.M if self.u is not None else 0,
                              tuple(int(p) for _, _, p in self.radicals),
                              tuple(tuple(f) for _, _, f in self.algebraics), salt=salt)


#: fewer terms than this are reduced in Python: FLINT's conversion, per exponent of every generator, would
#: cost more than the fold (a product of two chain entries over a hand's hundred generators)
_SMALL = 16


class PlainArith(RingArith):
    """The pure-SymPy twin of :class:`~graspsym.algebra.flintring.FlintRing`: elements stay PolyElements,
    the normal form is :meth:`TrigContext.reduce`."""

    def __init__(self, ctx: TrigContext):
        R = ctx.ring()
        super().__init__(R)
        self.normal, self.div_exact = ctx.reduce, R.exquo
