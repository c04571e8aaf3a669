"""Cyclotomic constants shown as a reader knows them: cos(7π/30), sin(7π/30), √3, not powers of cos(π/30).

The normal form (:mod:`.trig`) holds every cyclotomic constant as a polynomial of degree < D in
w = cos(2π/M) (:mod:`.constants`).  Read that way, the BarrettHand's joint offset 7π/30 (M = 60, D = 8)
makes each cos(θ + 7π/30) a degree-7 polynomial in cos(π/30).  :class:`CosineForms` writes an element
of Q(w) instead as a short rational combination of *atoms*, each an expression with its exact
coordinates in w, in this order:

1. the number 1;
2. for j = 1, 2, …, and each rational r of the input's angles rπ (:attr:`~.constants.Cyclotomic.angles`,
   then those of its nested radicals recognised as cosines, see :func:`_twist`): the values of cos(j·rπ)
   and sin(j·rπ) — products of sines and cosines of rπ are sums of these harmonics — and, after the
   first harmonics, the square roots √p the input holds (Gauss sums: :func:`~.constants.gauss_sum`, the
   coordinates the input's √p were built with);
3. every other cos(2πk/M), 0 < 2πk/M < π/2.

Each value is named by its reference angle φ in (0, π/2): ``cos(φ)``, or ``sin(π/2 − φ)`` when a sine of
the input reached it first (the harmonics of 7π/30 name sin(7π/30), not cos(4π/15)); cos(π/4) and
cos(π/6) are √2/2 and √3/2 (atoms √2 and √3); rational values (1/2, 0) are no atoms, and a value met
twice (√3 and cos(π/6)) is kept once.  The value of atom cos(2πk/M) is row k of the table
:func:`~.constants.cos_table` that the conversion builds the input's constants from, so every
combination equals its element by construction; each is also checked against it, exactly.

**Search.**  The first D independent atoms are a basis of Q(w); an element's unique coordinates there
start the search.  Every other atom a gives a relation a − Σ β_i b_i = 0 (β its coordinates); a *move*
adds the multiple of one relation that cancels one term, and is taken when the combination then has
fewer terms (or as many, of atoms earlier in the order); moves are made until none helps.  That is a
local search (the sparsest combination is not guaranteed), cheap (a few hundred rational operations
per element) and deterministic; each distinct element (up to a rational factor) is searched once.  When
the result has more terms than the power form, the power form is kept: a coefficient is never shown
longer than in powers of cos(2π/M).

>>> from graspsym.algebra.constants import cos_table
>>> import sympy as sp
>>> cyc = cos_table(60, angles=(sp.Rational(7, 30),))
>>> forms = cyc.forms()
>>> [str(forms.atoms[i]) for i in (1, 2, 3, 4)]
['cos(7*pi/30)', 'sin(7*pi/30)', 'cos(7*pi/15)', 'sin(7*pi/15)']
>>> w7 = cyc.cos[7]                                   # cos(7π/30) over w = cos(π/30): T₇(w)
>>> [str(c) for c in w7]
['0', '-7', '0', '56', '0', '-112', '0', '64']
>>> forms.shown(w7)
cos(7*pi/30)
>>> forms.shown([a + 2 * b for a, b in zip(cyc.cos[7], cyc.cos[8])])     # cos(7π/30) + 2 sin(7π/30)
cos(7*pi/30) + 2*sin(7*pi/30)
"""
from __future__ import annotations

from functools import cached_property

import sympy as sp

from .constants import gauss_sum

__all__ = ["CosineForms"]

QQ = sp.QQ


class CosineForms:
    """The atoms of a cyclotomic field ``cyc`` (a :class:`~.constants.Cyclotomic`) and the short
    combinations of them that show its elements (module docstring).

    ``atoms[i]`` is atom i's expression (``atoms[0]`` is 1), ``vectors[i]`` its coordinates in w
    (``D`` elements of QQ); the indices from ``named`` on are the powers w, w², … (the fallback, w under
    its name among the atoms).
    """

    def __init__(self, cyc):
        self.cyc = cyc
        self.M, self.D = cyc.M, cyc.D
        table = [[_qq(c) for c in row] for row in cyc.cos]
        atoms, vectors, seen = [sp.Integer(1)], [table[0]], {_direction(table[0])}

        def add(expr, vec):
            key = _direction(vec)
            if key is not None and key not in seen:
                seen.add(key)
                atoms.append(expr)
                vectors.append(vec)

        for expr, vec in self._named(table):
            add(expr, vec)
        self.named = len(atoms)                        # atoms past this are the powers of w
        unit = [QQ(int(i == 1)) for i in range(self.D)]
        # w under its name here (cos(π/30) is sin(7π/15) beside 7π/30), its powers the fallback
        w = next((a for a, v in zip(atoms, vectors) if v == unit), sp.cos(2 * sp.pi / self.M, evaluate=False))
        for j in range(1, self.D):
            atoms.append(w if j == 1 else sp.Pow(w, j))
            vectors.append([QQ(int(i == j)) for i in range(self.D)])
        self.atoms, self.vectors = atoms, vectors
        self._memo = {}

    def _named(self, table):
        """``(expression, coordinates)`` of the named atoms after 1, in the order of the module docstring."""
        M, quarter = self.M, self.M // 4
        out, named = [], set()

        def value(k, kind):                           # cos(2πk/M), named as cos(φ) or sin(π/2 − φ)
            if k in named or k <= 0 or k >= quarter:
                return
            named.add(k)
            out.append(_atom(k, kind, M, table[k]))

        angles = [sp.Rational(r) for r in self.cyc.angles] + [_twist(r) for r in self.cyc.cosines]
        angles = [r for r in angles if (r * M / 2).is_Integer]   # multiples of 2π/M (the field's; others unnamed)
        for j in range(1, M + 1):
            if len(named) >= quarter - 1:
                break
            for r in angles:
                k = _reference(j * r, M)               # cos(jrπ) = ±cos(2πk/M), sin(jrπ) = ±sin(2πk/M)
                value(k, "cos")
                value(quarter - k, "sin")
            if j == 1:
                for p in self.cyc.roots:
                    out.append((sp.sqrt(int(p)), [_qq(c) for c in gauss_sum(int(p), self.cyc)]))
        for k in range(1, quarter):
            value(k, "cos")
        return [a for a in out if a is not None]

    # -- linear algebra over QQ, once per field -------------------------------------------------------
    @cached_property
    def _basis(self) -> tuple:
        """``(basis, inverse, relations)``: the first D independent named atoms (indices), the matrix
        taking coordinates in w to coordinates over them, and one relation (``{atom: coefficient}``,
        summing to zero) per other named atom."""
        basis, rows = [], []                          # rows: echelon form of the chosen vectors, with their
        for i in range(self.named):                   # combination of the chosen atoms
            if len(basis) == self.D:
                break
            v, comb = list(self.vectors[i]), {i: QQ(1)}
            for piv, (r, rc) in rows:
                if v[piv]:
                    f = v[piv]
                    v = [a - f * b for a, b in zip(v, r)]
                    for a, c in rc.items():
                        comb[a] = comb.get(a, QQ(0)) - f * c
            piv = next((j for j, x in enumerate(v) if x), None)
            if piv is None:
                continue
            f = 1 / v[piv]
            rows.append((piv, ([x * f for x in v], {a: c * f for a, c in comb.items()})))
            basis.append(i)
        if len(basis) < self.D:                       # pragma: no cover - the cosines span the field
            raise ArithmeticError(f"cosforms: the atoms of Q(cos 2π/{self.M}) span less than the field")
        # the unit vector e_j is Σ over rows of its reduction: solve by back substitution, column by column
        inverse = [self._reduce(rows, [QQ(int(i == j)) for i in range(self.D)]) for j in range(self.D)]
        relations = []
        for i in range(self.named):
            if i not in basis:
                beta = self._combine(inverse, self.vectors[i])
                rel = {i: QQ(1)}
                for b, c in beta.items():
                    rel[b] = -c
                relations.append(rel)
        return basis, inverse, relations

    @staticmethod
    def _reduce(rows, v) -> dict:
        """v (coordinates in w) over the chosen atoms, by the echelon ``rows``: ``{atom: coefficient}``."""
        v, out = list(v), {}
        for piv, (r, rc) in rows:
            if v[piv]:
                f = v[piv]
                v = [a - f * b for a, b in zip(v, r)]
                for a, c in rc.items():
                    out[a] = out.get(a, QQ(0)) + f * c
        if any(v):                                    # pragma: no cover - a basis spans everything
            raise ArithmeticError("cosforms: an element outside the span of a basis")
        return {a: c for a, c in out.items() if c}

    @staticmethod
    def _combine(inverse, v) -> dict:
        out = {}
        for j, x in enumerate(v):
            if x:
                for a, c in inverse[j].items():
                    out[a] = out.get(a, QQ(0)) + x * c
        return {a: c for a, c in out.items() if c}

    # -- one element ---------------------------------------------------------------------------------
    def combination(self, coeffs) -> list:
        """An element (coordinates in w, low to high, at most D) as ``[(atom index, coefficient), …]``
        (coefficients in QQ, increasing indices; ``[]`` for zero), checked to be equal to it.

        Remembered per element up to a rational factor (a basis repeats its constants in many entries).
        """
        return self._of(self._reduced([_qq(c) for c in coeffs]))

    def _of(self, v) -> list:
        """:meth:`combination` of D coordinates in QQ."""
        lead = next((c for c in v if c), None)
        if lead is None:
            return []
        unit = [c / lead for c in v]
        key = _key(unit)
        hit = self._memo.get(key)
        if hit is None:
            hit = self._memo[key] = self._search(unit)
        return [(i, c * lead) for i, c in hit]

    def _reduced(self, v) -> list:
        """Coordinates of any length as D coordinates: w^e, e ≥ D, replaced by its remainder modulo ψ."""
        D, psi = self.D, self.cyc.psi
        if len(v) == D:
            return v
        v = v + [QQ(0)] * (D - len(v))
        for e in range(len(v) - 1, D - 1, -1):       # w^e = w^(e−D)·w^D, w^D = −Σ ψ_j w^j
            c = v.pop()
            if c:
                for j in range(D):
                    v[e - D + j] -= c * _qq(psi[j])
        return v

    def _search(self, v) -> list:
        basis, inverse, relations = self._basis
        x = self._combine(inverse, v)
        rank = lambda y: (len(y), sum(y))
        while True:
            best, move = rank(x), None
            for rel in relations:
                for i in x.keys() & rel.keys():
                    lam = -x[i] / rel[i]
                    y = dict(x)
                    for a, c in rel.items():
                        t = y.get(a, QQ(0)) + lam * c
                        if t:
                            y[a] = t
                        else:
                            y.pop(a, None)
                    if rank(y) < best:
                        best, move = rank(y), y
            if move is None:
                break
            x = move
        powers = [(0 if j == 0 else self.named + j - 1, c) for j, c in enumerate(v) if c]
        out = sorted(x.items()) if len(x) <= len(powers) else powers
        self._check(out, v)
        return out

    def _check(self, comb, v) -> None:
        total = [QQ(0)] * self.D
        for i, c in comb:
            total = [t + c * a for t, a in zip(total, self.vectors[i])]
        if total != list(v):                          # pragma: no cover - a safety net: equal by construction
            raise ArithmeticError(f"cosforms: the combination {comb} is not the element {v}")

    def shown(self, coeffs) -> sp.Expr:
        """The element (coordinates in w) as an expression: Σ coefficient·atom."""
        return sp.Add(*[QQ.to_sympy(c) * self.atoms[i] for i, c in self.combination(coeffs)])

    def regroup(self, terms, pos: int) -> list:
        """Terms ``(monomial, coefficient)`` of a polynomial whose exponent at ``pos`` is that of w, as terms
        whose entry at ``pos`` is an atom's index (0: none): those differing only in their power of w,
        one element of the field, written as its :meth:`combination`."""
        groups = {}
        for monom, coeff in terms:
            rest = monom[:pos] + (0,) + monom[pos + 1:]
            vec = groups.get(rest)
            if vec is None:
                vec = groups[rest] = {}
            vec[monom[pos]] = coeff
        out, D, zero = [], self.D, QQ(0)
        for rest, vec in groups.items():
            if len(vec) == 1 and 0 in vec:            # a rational coefficient: as it is
                out.append((rest, vec[0]))
                continue
            top = max(vec)
            if top < D:                               # a normal form's (the terms' coefficients are in QQ)
                v = [zero] * D
                for e, c in vec.items():
                    v[e] = _qq(c)
                comb = self._of(v)
            else:
                comb = self.combination([vec.get(e, 0) for e in range(top + 1)])
            head, tail = rest[:pos], rest[pos + 1:]
            out.extend((head + (i,) + tail, c) for i, c in comb)
        return out


def _key(v) -> tuple:
    """A hashable key of a vector of rationals (numerators, then denominators: hashing an element of QQ
    itself goes through ``Fraction``, some thirty times slower)."""
    return tuple([c.numerator for c in v] + [c.denominator for c in v])


_QQ_TYPE = type(QQ(1))


def _qq(c):
    """c (an int, a SymPy rational or an element of QQ) in QQ."""
    if type(c) is _QQ_TYPE:
        return c
    if isinstance(c, int):
        return QQ(c)
    if isinstance(c, sp.Rational):
        return QQ(int(c.p), int(c.q))
    return QQ.convert(c)


def _direction(vec):
    """``vec`` up to a rational factor (its first non-zero entry made 1), or None for zero."""
    lead = next((c for c in vec if c), None)
    return None if lead is None else tuple(c / lead for c in vec)


def _reference(t, M: int) -> int:
    """k with 2πk/M the reference angle in [0, π/2] of tπ (t rational, tM/2 an integer):
    cos(tπ) = ±cos(2πk/M) and sin(tπ) = ±sin(2πk/M)."""
    k = int(t * M / 2) % M                           # tπ = 2πk/M
    k = min(k, M - k)                                 # cos even, sin odd: [0, π]
    return min(k, M // 2 - k)                         # cos(π − x) = −cos x, sin(π − x) = sin x: [0, π/2]


def _twist(r):
    """The angle named for a nested radical recognised as cos(rπ): its value is cos(φ) and sin(π/2 − φ) (φ the
    reference angle of rπ), and the larger of φ and π/2 − φ is taken — a twist α = 2π/5 reaches the input as
    cos α = (√5 − 1)/4 and sin α = sqrt(5/8 + √5/8), the radical recognised as cos(π/10): named sin(2π/5)."""
    phi = sp.Rational(2 * _reference(sp.Rational(r), 4 * sp.Rational(r).q), 4 * sp.Rational(r).q)
    return max(phi, sp.Rational(1, 2) - phi)


def _atom(k: int, kind: str, M: int, vec) -> tuple:
    """``(expression, coordinates)`` of the value cos(2πk/M) (0 < 2πk/M < π/2), named ``cos(2πk/M)`` or
    ``sin(π/2 − 2πk/M)`` (``kind``), and as √2 or √3 (coordinates doubled) where that value is √2/2 or √3/2."""
    phi = sp.Rational(2 * k, M)                       # the angle φπ
    if phi == sp.Rational(1, 4):
        return sp.sqrt(2), [2 * c for c in vec]
    if phi == sp.Rational(1, 6):
        return sp.sqrt(3), [2 * c for c in vec]
    if kind == "sin":
        return sp.sin((sp.Rational(1, 2) - phi) * sp.pi, evaluate=False), vec
    return sp.cos(phi * sp.pi, evaluate=False), vec
