"""FLINT under the ring: products, normal forms, gcds and factors in C, the same elements out.

The engine's ring elements are SymPy ``PolyElement`` s (dictionaries from
exponent tuples to rationals), and every algorithm is written for them.  The
heavy steps — the products of a Cramer solve, the normal form modulo
``s² + c² − 1``, gcds and factoring — run 20–100× faster in python-flint's
``fmpq_mpoly`` (FLINT's multivariate polynomials over QQ, in C).  This module
maps an element there and back; the engine calls it where it pays and keeps
the pure-SymPy path where python-flint is absent.  Both paths give the same
elements: normal forms are unique (:mod:`.trig`), gcds and factors are
normalised here to SymPy's convention (primitive over ZZ, positive leading
coefficient in the ring's order).

When python-flint is installed SymPy itself uses it for its rationals (its
``GROUND_TYPES`` is ``"flint"``), so coefficients pass unconverted; with other
ground types this module stays off.  ``GRASPSYM_FLINT=0`` in the environment, or
:func:`disabled`, turns it off (the tests compare both paths).

>>> import sympy as sp
>>> R, x, y = sp.ring("x y", sp.QQ)
>>> F = FlintRing.of(R) if enabled() else None
>>> F is None or F.back(F.to(x + y) * F.to(x - y)) == x**2 - y**2
True
"""
from __future__ import annotations

import os
from contextlib import contextmanager
from operator import itemgetter
from math import gcd, lcm

try:                                  # optional: the pure-SymPy path runs without it
    import flint
except ImportError:                   # pragma: no cover - python-flint is a dependency
    flint = None

from sympy.external.gmpy import GROUND_TYPES

__all__ = ["enabled", "disabled", "memo", "FlintRing", "SubRing", "Pending", "pending", "force", "tuple_getter"]

_OFF = [os.environ.get("GRASPSYM_FLINT", "1") == "0"]

def enabled() -> bool:
    """Whether the FLINT path is on: python-flint present, SymPy on its ground types, not switched off."""
    return flint is not None and GROUND_TYPES == "flint" and not _OFF[-1]


@contextmanager
def disabled():
    """Run the pure-SymPy path inside the block (for tests and benchmarks)."""
    _OFF.append(True)
    try:
        yield
    finally:
        _OFF.pop()


_SCOPES: list = []


def tuple_getter(indices):
    """``m ↦ (m[i] for i in indices)`` as a tuple, in C (``itemgetter``, which returns a bare item for one index)."""
    get = itemgetter(*indices)
    return get if len(indices) > 1 else (lambda m: (get(m),))


def _integer_content(f) -> tuple:
    """``(L, g)``: L the lcm of f's denominators, g the gcd of the integers L·f's coefficients."""
    coeffs = f.coeffs()
    L = lcm(*[int(c.q) for c in coeffs]) if coeffs else 1
    return L, gcd(*[int(c.p) * (L // int(c.q)) for c in coeffs]) if coeffs else 1


@contextmanager
def memo():
    """Inside the block each ring element is converted to FLINT once (the engine does not mutate elements).

    Every FLINT form of an element met inside (its conversion, or the FLINT result it was
    converted back from) is kept, so a later request for another ring's form is a
    relabelling of generators in C (:meth:`FlintRing.relabel`), not a new conversion.  Inside an
    open scope a nested ``memo()`` is that scope (what the outer block converted stays at hand).
    """
    if _SCOPES:
        yield
        return
    _SCOPES.append({})
    try:
        yield
    finally:
        _SCOPES.pop()


def _forms(p, create: bool = True):
    """The FLINT forms ``{ring key: (ring, f)}`` of ring element p in the current scope (None outside one;
    without ``create``, None also when p has none)."""
    if not _SCOPES:
        return None
    hit = _SCOPES[-1].get(id(p))
    if hit is None or hit[0] is not p:
        if not create:
            return None
        hit = (p, {})
        _SCOPES[-1][id(p)] = hit              # p is kept alive, so its id is not reused meanwhile
    return hit[1]


def value_at(p, point):
    """p at a :class:`~graspsym.algebra.polymatrix.ModPoint` from a FLINT form at hand, or None when there is none.

    ``p`` is a :class:`Pending` kernel entry, or an element with a form kept in the current :func:`memo`
    (the smallest ring's); ``point.restricted(idx)`` gives the values at a ring's generators.
    """
    if isinstance(p, Pending):
        return p.f(*point.restricted(p.arith.gens_idx))
    forms = _forms(p, create=False)
    if not forms:
        return None
    ring, f = min(forms.values(), key=lambda t: len(t[0].gens_idx))
    return f(*point.restricted(ring.gens_idx))


class Pending:
    """A kernel entry (or a leaf of an unexpanded one) still in FLINT: converted to a PolyElement when
    first read as one (:func:`force`).

    A large kernel's entries are evaluated (spot checks: in C, from the FLINT form) and, when
    the basis is read, factored (``factor.trig_factors_in``: in FLINT too), so the conversion,
    a Python loop over every exponent of every term, is paid only by what needs the element
    itself: an exact check expanding a tree, the pure-SymPy showing.
    """

    __slots__ = ("arith", "f", "_p")

    def __init__(self, arith, f):
        self.arith, self.f, self._p = arith, f, None

    def __bool__(self) -> bool:
        return not self.f.is_zero()

    def force(self):
        if self._p is None:
            self._p = self.arith._unconvert(self.f)
        return self._p


def used_generators(polys) -> set:
    """Indices of the generators the ring elements ``polys`` use (each generator's top exponent over all
    their monomials, read in one C-level pass)."""
    monoms = [m for p in polys for m in p.itermonoms()]
    return {i for i, e in enumerate(map(max, zip(*monoms))) if e} if monoms else set()


def pending(F, f):
    """f (an element of the arithmetic F) as a kernel entry: :class:`Pending` for FLINT, itself otherwise."""
    return Pending(F, f) if isinstance(F, FlintRing) else f


def force(p):
    """The PolyElement of a kernel entry (a :class:`Pending` converted, anything else as it is)."""
    return p.force() if isinstance(p, Pending) else p


class FlintRing:
    """A SymPy polynomial ring over QQ mirrored in FLINT: the same generators, in the same order.

    ``to(p)`` and ``back(f)`` convert (about 1 µs a term each way); ``zero``
    and ``one`` are FLINT's.  The FLINT context orders monomials
    lexicographically, as SymPy's default ring does, so that in each
    relation ``s² + c² − 1`` (every ``s`` before every ``c``) and ``x^d +
    …`` of a constant the leading term is the one the normal form removes.
    """

    _cache: dict = {}

    def __init__(self, P):
        self.P = P
        self.ctx = flint.fmpq_mpoly_ctx.get(tuple(f"x{i}" for i in range(P.ngens)), "lex")
        self.zero, self.one = self.ctx.from_dict({}), self.ctx.from_dict({(0,) * P.ngens: 1})
        self.gens_idx = tuple(range(P.ngens))       # the full ring's generators these are
        self._relations = None
        self._relation_dicts, self._relation_gens = [], []     # none until set_relations

    @property
    def key(self) -> tuple:
        return (id(self.P), self.gens_idx)

    @classmethod
    def of(cls, P) -> "FlintRing":
        """The mirror of PolyRing ``P`` (cached)."""
        if P not in cls._cache:
            cls._cache[P] = cls(P)
        return cls._cache[P]

    def to(self, p):
        """PolyElement → fmpq_mpoly (inside :func:`memo`: once per element and ring)."""
        forms = _forms(p)
        if forms is None:
            return self._convert(p)
        if self.key in forms:
            return forms[self.key][1]
        # another ring's form: relabel its generators in C (FLINT's cost per term grows with the generators,
        # so from the smallest ring's form, and a sub-ring reads a full-ring element's exponents instead)
        small = min(forms.values(), key=lambda t: len(t[0].gens_idx)) if forms else None
        if small is not None and (isinstance(small[0], SubRing) or not isinstance(self, SubRing)):
            g = self.relabel(*small)
        else:
            g = self._convert(p)
        forms[self.key] = (self, g)
        return g

    def back(self, f):
        """fmpq_mpoly → PolyElement (inside :func:`memo`, f is kept as its form)."""
        p = self._unconvert(f)
        forms = _forms(p)
        if forms is not None:
            forms[self.key] = (self, f)
        return p

    def _convert(self, p):
        return self.ctx.from_dict(dict(p))

    def _unconvert(self, f):
        return self.P.dtype(zip(f.monoms(), f.coeffs()))

    def relabel(self, ring: "FlintRing", f):
        """f, an element of ``ring`` (this ring's parent, child or sibling), written in this ring.

        Each generator of ``ring`` becomes the same generator here; the element must use
        only generators this ring has (an unused one is sent anywhere).
        """
        cache = self.__dict__.setdefault("_images", {})
        images = cache.get(ring.gens_idx)
        if images is None:                      # the generators' images, made once per pair of rings
            gens = self.ctx.gens()
            pos = {g: k for k, g in enumerate(self.gens_idx)}
            images = cache[ring.gens_idx] = [gens[pos[i]] if i in pos else gens[0] for i in ring.gens_idx]
        return f.compose(*images, ctx=self.ctx) if images else self.ctx.from_dict(f.to_dict())

    def exquo(self, a, b):
        """a / b for PolyElements when b divides a exactly (FLINT raises otherwise)."""
        return self.back(self.to(a) / self.to(b))

    @staticmethod
    def div_exact(f, g):
        """f / g for FLINT elements when g divides f."""
        return f / g

    # -- the normal form -------------------------------------------------------------------------
    def set_relations(self, relations) -> None:
        """The relations of a :class:`~graspsym.algebra.trig.TrigContext`, as ``{monomial: coefficient}`` dicts.

        Their leading terms (in lex order) are pairwise coprime powers, so
        dividing by each in turn leaves the unique normal form.
        """
        self._relation_dicts = list(relations)
        # the generators each relation involves (a block's subring keeps those inside it)
        self._relation_gens = [frozenset(i for m in r for i, e in enumerate(m) if e) for r in self._relation_dicts]
        self._relations = []
        for r in relations:
            lead = max(r)                                     # lex: the power of one generator
            i = next(k for k, e in enumerate(lead) if e)
            self._relations.append((i, lead[i], self.ctx.from_dict(r)))

    def normal(self, f):
        """The normal form of ``f`` modulo the relations (remainder of the division by each it needs).

        Dividing by one relation raises no other relation's generator (a
        circle's ``s²`` becomes ``1 − c²``, a constant's power its remainder),
        so the degrees read once tell which divisions are needed.
        """
        if f.is_zero():
            return f
        degrees = f.degrees()
        for i, d, r in self._relations:
            if degrees[i] >= d:
                f = divmod(f, r)[1]
        return f

    def used_by(self, polys, together=None) -> "FlintRing":
        """The ring cut to the generators ``polys`` use (:class:`SubRing`, cached per set), or this ring
        when they use more than half of them.  FLINT pays per generator in every term, and a hand's
        element uses one or two fingers' of them.  ``together(used)``: generators that must come along
        (an angle's ``s`` with its ``c``, for its relation)."""
        used = used_generators(polys)
        if together is not None:
            used |= together(used)
        return self.ring_of(used)

    def ring_of(self, used) -> "FlintRing":
        """The ring cut to the generators ``used`` (:meth:`sub`), or this ring when there are none or they
        are more than half of its generators (the cut would save little)."""
        if 2 * len(used) > len(self.gens_idx) or not used:
            return self
        return self.sub(used)

    def sub(self, idx) -> "SubRing":
        """The ring of the generators ``idx`` only (with the relations among them): see :class:`SubRing`;
        one per set of generators (a finger's entries are built in it, then solved in it)."""
        key = tuple(sorted(idx))
        subs = self.__dict__.setdefault("_subs", {})
        if key not in subs:
            subs[key] = SubRing(self, key)
        return subs[key]

    # -- gcd and factors, in SymPy's normalisation --------------------------------------------------
    def _primitive_in(self, f):
        """``f`` scaled to integer coprime coefficients and a positive leading coefficient (FLINT element)."""
        lcm_, content = _integer_content(f)
        scale = flint.fmpq(lcm_, content)
        return f * (-scale if f.leading_coefficient() < 0 else scale)

    def _primitive(self, f):
        """:meth:`_primitive_in`, as a PolyElement."""
        return self.back(self._primitive_in(f))

    def gcd_in(self, fa, fb):
        """gcd of FLINT elements as SymPy's ZZ gcd of their cleared forms gives it (see :meth:`gcd`)."""
        k = gcd(_integer_content(fa)[1], _integer_content(fb)[1])
        g = self._primitive_in(fa.gcd(fb))
        return g if k == 1 else g * k

    def gcd(self, a, b):
        """gcd of PolyElements a, b as SymPy's ZZ gcd of their cleared forms gives it.

        That is: each cleared of denominators, the gcd of their integer contents
        times their primitive gcd with positive leading coefficient.
        """
        return self.back(self.gcd_in(self.to(a), self.to(b)))

    @staticmethod
    def scalar(q):
        """A rational of the ring's domain (QQ) as FLINT's ``fmpq``: a constant to multiply elements by."""
        return flint.fmpq(int(q.numerator), int(q.denominator))

    @staticmethod
    def lead_negative(f) -> bool:
        return f.leading_coefficient() < 0

    @staticmethod
    def is_constant(f) -> bool:
        return f.is_constant()

    def factor_list(self, p) -> tuple:
        """``(coeff, [(factor, multiplicity)])`` of a PolyElement, factors primitive with positive leading coefficient."""
        coeff, fs = self.factor_in(self.to(p))
        return coeff, [(self.back(g), e) for g, e in fs]

    def factor_in(self, f) -> tuple:
        """:meth:`factor_list` of a FLINT element: the factors stay FLINT elements, ``coeff`` in the ring's domain."""
        c, fs = f.factor()
        K = self.P.domain
        coeff, out = K.convert(c), []
        for h, e in fs:
            g = self._primitive_in(h)
            # h = λ g, λ the ratio of leading coefficients (lexicographic in every ring here)
            coeff = coeff * (K.convert(h.leading_coefficient()) / K.convert(g.leading_coefficient())) ** e
            out.append((g, e))
        return coeff, out

    def root(self) -> "FlintRing":
        """The full ring this one is (or is cut from)."""
        return self

    def cut_to_used(self, f) -> tuple:
        """``(ring, g)``: f, an element of this ring, in the ring of the generators it uses (as :meth:`used_by`
        cuts: kept whole when f uses more than half of the full ring's generators)."""
        ring = self.root().ring_of([self.gens_idx[i] for i, d in enumerate(f.degrees()) if d])
        return (self, f) if ring is self else (ring, ring.relabel(self, f))


class SubRing(FlintRing):
    """The FLINT ring on a few of a :class:`FlintRing`'s generators, ``idx`` (a finger's, in a block solve).

    FLINT's cost per term grows with the number of generators (exponent
    vectors), and a grasp's ring has every finger's: a block's elements use a
    dozen.  ``to`` keeps the exponents at ``idx`` (the element must use no
    other generator), ``back`` puts them back in place; the relations are the
    full ring's whose generators all lie in ``idx`` (an angle's ``s`` and ``c``
    come together), so normal forms agree.
    """

    def __init__(self, full: FlintRing, idx):
        self.full, self.gens_idx, self.P = full, tuple(idx), full.P
        self.ctx = flint.fmpq_mpoly_ctx.get(tuple(f"x{i}" for i in range(len(self.gens_idx))), "lex")
        self.zero, self.one = self.ctx.from_dict({}), self.ctx.from_dict({(0,) * len(self.gens_idx): 1})
        pos = {g: k for k, g in enumerate(self.gens_idx)}
        kept = []
        for r, used in zip(full._relation_dicts, full._relation_gens):
            if used <= pos.keys():
                kept.append({tuple(m[i] for i in self.gens_idx): c for m, c in r.items()})
        self.set_relations(kept)

    def root(self) -> FlintRing:
        return self.full

    def _convert(self, p):
        pick = self.__dict__.get("_pick")
        if pick is None:                        # the exponents at idx, read in C
            pick = self._pick = tuple_getter(self.gens_idx)
        return self.ctx.from_dict({pick(m): c for m, c in p.items()})

    def _unconvert(self, f):
        place = self.__dict__.get("_place")
        if place is None:                       # each full-ring exponent read from the sub-ring's (or a 0), in C
            at = {g: k for k, g in enumerate(self.gens_idx)}
            place = self._place = tuple_getter([at.get(i, len(self.gens_idx)) for i in range(self.P.ngens)])
        return self.P.dtype({place(m + (0,)): c for m, c in zip(f.monoms(), f.coeffs())})
