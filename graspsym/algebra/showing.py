"""Ring elements shown as SymPy expressions, built in SymPy's canonical order without re-flattening.

:class:`Showing` is the part of :class:`~graspsym.algebra.trig.TrigContext` that turns a normal form back
into an expression: each generator becomes its atom (``sin θ``, ``cos θ``, a symbol, a constant), each
monomial its powers in the order ``Basic.compare`` gives ``Mul``'s arguments (ranked once per context), and
the terms are summed in ``Add``'s own order without ``Add.flatten``: the same expression ``sp.Add`` would
build (equal, same hash, same arguments; tested), at a fraction of the cost.  Cyclotomic constants are shown
as the input names them (:mod:`.cosforms`).

>>> import sympy as sp
>>> from graspsym.algebra.convert import from_exprs
>>> q = sp.Symbol('q')
>>> ctx, [(p, _)] = from_exprs([2 * sp.cos(q) ** 2 + sp.sqrt(2) * sp.sin(q)])
>>> ctx.to_expr(p)
sqrt(2)*sin(q) + 2*cos(q)**2
"""
from __future__ import annotations

from functools import cached_property, lru_cache

import sympy as sp

__all__ = ["Showing"]


class Showing:
    """How a :class:`~graspsym.algebra.trig.TrigContext` shows its ring elements (mixed into it; it reads the
    context's ``gens``, ``pairs``, ``u``, ``cyclotomic``, ``_atoms`` and the dataclass fields ``_powers``,
    ``_ranks``, ``_parts_of`` and ``_fkeys``)."""

    def to_expr(self, p) -> sp.Expr:
        """Ring element ``p`` as a SymPy expression in sin/cos of the basis angles, the symbols and the constants.

        Built term by term from the generators' atoms (no substitution pass).  A term of sines,
        cosines, symbols and at most one constant is assembled in SymPy's canonical order
        directly (its factors' order is read once from SymPy's own comparison), skipping
        ``Mul``'s flattening, which here could change nothing; terms with two constants
        (√2·√3 = √6) go through ``Mul``.  The terms are sorted in ``Basic.compare``'s order and summed
        without ``Add``'s flattening (:func:`_sorted_sum`; with a merged term, by ``Add``).  Each
        monomial's factors are read once per context (a basis repeats a finger's monomials in many entries).
        Cyclotomic constants are shown as the input names them (cos(7π/30), not powers of
        cos(π/30)): :meth:`_shown_constants`.
        """
        if not self.gens:
            return p.ring.to_sympy(p) if hasattr(p, "ring") else sp.sympify(p)
        parts = self.__dict__.setdefault("_parts", {})
        used_of = lambda monom: [(i, e) for i, e in enumerate(monom) if e]
        return self._assembled(self._shown_constants(p.iterterms(), self._u_at), parts, used_of, p.ring.domain)

    def to_expr_in(self, F, f) -> sp.Expr:
        """:meth:`to_expr` of an element held in FLINT: f in F, a ring of :meth:`arith` (its generators
        ``F.gens_idx`` of this context's), read term by term in place (no PolyElement between)."""
        if not self.gens:
            return sp.Rational(int(f.leading_coefficient().p), int(f.leading_coefficient().q)) if not f.is_zero() \
                else sp.Integer(0)
        parts = self.__dict__.setdefault("_parts_in", {}).setdefault(F.gens_idx, {})
        idx = F.gens_idx
        used_of = lambda monom: [(idx[i], e) for i, e in enumerate(monom) if e]
        pos = idx.index(self._u_at) if self._u_at in idx else None
        return self._assembled(self._shown_constants(zip(f.monoms(), f.coeffs()), pos), parts, used_of,
                               self.ring().domain)

    def rest_to_expr(self, terms) -> sp.Expr:
        """The sum of ``terms`` (monomial over the generators after the angles' — the symbols and the
        constants —, coefficient in QQ) as an expression, its constants shown as in :meth:`to_expr`."""
        k = 2 * len(self.pairs)
        parts = self.__dict__.setdefault("_parts_rest", {})
        used_of = lambda monom: [(k + i, e) for i, e in enumerate(monom) if e]
        pos = None if self._u_at is None else self._u_at - k
        return self._assembled(self._shown_constants(terms, pos), parts, used_of, sp.QQ)

    @cached_property
    def _u_at(self):
        """The index of the cyclotomic generator u among ``gens`` (None without one)."""
        return None if self.u is None else self.gens.index(self.u)

    def _shown_constants(self, terms, pos):
        """``terms`` with their powers of u (at ``pos`` in a monomial) written as the cyclotomic constants a
        reader knows (:mod:`.cosforms`): the exponent at ``pos`` becomes an atom's index there (read by
        :meth:`_part`).  ``terms`` as they are without u."""
        return terms if pos is None else self.cyclotomic.forms().regroup(terms, pos)

    def _assembled(self, terms, parts, used_of, domain) -> sp.Expr:
        """The sum of ``terms`` (monomial, coefficient): each monomial's part read from ``parts`` (made by
        :meth:`_part` from ``used_of(monomial)``, its (generator, exponent) pairs, the first time it is met)."""
        rationals = self.__dict__.setdefault("_rationals", {})
        found = []
        for monom, coeff in terms:
            part = parts.get(monom)
            if part is None or part[0] != self._generation:
                part = parts[monom] = self._part(used_of(monom))
            found.append((monom, coeff, part))
        generation = self._generation          # a power first met above ranked anew: earlier keys are stale
        keyed, merged = [], False
        for monom, coeff, part in found:
            if part[0] != generation:
                part = parts[monom] = self._part(used_of(monom))
            q = (coeff.numerator, coeff.denominator)          # (FLINT's rationals hash through Python's Fraction)
            c = rationals.get(q)
            if c is None:
                r = domain.to_sympy(coeff)
                c = rationals[q] = (r, (_class_key(type(r)), r._hashable_content()))
            _, merge, factors, fkeys = part
            if merge is not None:                              # two constants may merge (√2·√3 = √6)
                term = sp.Mul(c[0], *merge)
                keyed.append((self._key(term), term))
                merged = True
            elif not factors:
                keyed.append((c[1], c[0]))
            elif coeff == 1:
                keyed.append((fkeys[0], factors[0]) if len(factors) == 1
                             else ((_MUL_KEY, (len(factors),) + fkeys), sp.Mul._from_args(factors, True)))
            else:
                keyed.append(((_MUL_KEY, (len(factors) + 1, c[1]) + fkeys), sp.Mul._from_args((c[0],) + factors, True)))
        try:
            keyed.sort(key=lambda t: t[0])
        except TypeError:                    # pragma: no cover - a key of another shape: Add sorts them all
            merged = True
        if merged:                           # a merged term's key is a hint (its coefficient may have changed)
            return sp.Add(*[t for _, t in keyed])
        return _sorted_sum([t for _, t in keyed])

    def _part(self, used) -> tuple:
        """``(generation, merge, factors, keys)`` of a monomial given as (generator, exponent) pairs: its powers
        in canonical order with their sort keys, or ``merge`` (the powers) when two constants may merge.
        Remembered by the pairs (a basis meets one monomial in many rings cut to the generators used)."""
        key = tuple(used)
        known = self._parts_of.get(key)
        if known is not None and known[0] == self._generation:
            return known
        powers, ranks = self._powers, self._ranks
        new = [k for k in used if k not in ranks]
        if new:
            for i, e in new:
                if (i, e) not in powers:
                    if i == self._u_at:            # u's exponent is an atom's index (_shown_constants)
                        powers[(i, e)] = self.cyclotomic.forms().atoms[e]
                    else:
                        powers[(i, e)] = self._atoms[i] if e == 1 else sp.Pow(self._atoms[i], e)
            self._rank(new)
        plain = self._plain
        if sum(1 for i, _ in used if not plain[i]) > 1:
            out = (self._generation, [powers[k] for k in used], (), ())
        else:
            order = sorted(used, key=ranks.__getitem__)
            out = (self._generation, None, tuple(map(powers.__getitem__, order)),
                   tuple(map(self._fkeys.__getitem__, order)))
        self._parts_of[key] = out
        return out

    @property
    def _generation(self) -> int:
        """How many times the powers were numbered anew (a monomial's keys from an earlier numbering are stale)."""
        return self.__dict__.get("_ranked", 0)

    @cached_property
    def _plain(self) -> list:
        """Per generator: is it a sine, cosine or symbol (which ``Mul`` never merges with another factor)?  A constant
        keeps its place beside a rational coefficient and such factors (tested); two constants may merge."""
        k = 2 * len(self.pairs)
        return [i < k or isinstance(a, sp.Symbol) for i, a in enumerate(self._atoms)]

    def _rank(self, more) -> None:
        """Rank the powers ``more`` among every power seen so far, in SymPy's canonical order of ``Mul``
        arguments (``Basic.compare``): a number between its neighbours' numbers.

        Inserted by bisection (``compare`` orders distinct expressions totally: this is ``_mulsort``'s order
        of the whole list), where sorting all again for each new finger's powers grew with the square of the
        fingers.  The numbers leave gaps (:data:`_GAP`): a new power leaves the others' numbers, and the keys
        of the monomials read, as they were, until a gap is used up (then all are numbered anew).
        """
        ordered = self.__dict__.setdefault("_by_rank", [])
        rank_of = self.__dict__.setdefault("_rank_of", {})
        for k in more:
            x = self._powers[k]
            if x in rank_of:
                self._ranks[k], self._fkeys[k] = rank_of[x], (_class_key(type(x)), (rank_of[x],))
                continue
            lo, hi = 0, len(ordered)
            while lo < hi:
                mid = (lo + hi) // 2
                if x.compare(ordered[mid]) < 0:
                    hi = mid
                else:
                    lo = mid + 1
            below = rank_of[ordered[lo - 1]] if lo else 0
            above = rank_of[ordered[lo]] if lo < len(ordered) else below + 2 * _GAP
            ordered.insert(lo, x)
            if above - below < 2:                  # no number left between them: all numbered anew
                rank_of.update((o, (r + 1) * _GAP) for r, o in enumerate(ordered))
                self._ranks.update({j: rank_of[self._powers[j]] for j in self._ranks})
                self._fkeys.update({j: (_class_key(type(self._powers[j])), (r,)) for j, r in self._ranks.items()})
                self.__dict__["_ranked"] = self._generation + 1
            else:
                rank_of[x] = (below + above) // 2
            self._ranks[k] = rank_of[x]
            self._fkeys[k] = (_class_key(type(x)), (rank_of[x],))

    def _key(self, x) -> tuple:
        """A sort key for ``x`` close to ``Basic.compare``'s order (a hint for ``Add``'s sort, not relied on)."""
        if x.is_Number:
            return (_class_key(type(x)), x._hashable_content())
        rank_of = self.__dict__.get("_rank_of", {})
        if x in rank_of:
            return (_class_key(type(x)), (rank_of[x],))
        if x.is_Mul:
            return (_MUL_KEY, (len(x.args),) + tuple(self._key(a) for a in x.args))
        return (_class_key(type(x)), ())


@lru_cache(maxsize=None)
def _class_key(cls) -> tuple:
    """The order of SymPy classes in ``Basic.compare`` (``ordering_of_classes``, then names)."""
    from sympy.core.basic import ordering_of_classes
    name = cls.__name__
    try:
        return (ordering_of_classes.index(name), "")
    except ValueError:
        return (len(ordering_of_classes) + 1, name)


_MUL_KEY = _class_key(sp.Mul)
#: the spacing of the powers' rank numbers (:meth:`TrigContext._rank`): room for 40 insertions in one gap
_GAP = 1 << 40


def _sorted_sum(terms) -> sp.Expr:
    """``sp.Add(*terms)`` of distinct canonical terms in ``Basic.compare``'s order, without ``Add.flatten``: the
    same expression (equal, same hash and arguments; tested).  :meth:`TrigContext._assembled`'s keys are that
    order: the class first (``_class_key`` is ``_cmp_name``'s), then the number of arguments and the arguments
    in turn (a power by its rank, a coefficient by numerator and denominator); a rational sorts first, where
    ``flatten`` puts it.  ``flatten`` split, hashed, rebuilt and re-sorted every term: half of showing a basis.
    """
    if len(terms) < 2:
        return terms[0] if terms else sp.Integer(0)
    return sp.Add._from_args(terms, True)
