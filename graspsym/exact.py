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
from math import comb

import sympy as sp

__all__ = ["TrigContext", "is_zero", "reduce_trig", "circle_points", "algebraic_constants"]


def _sqrt_parts(n: int):
    """``sqrt(n) = m * sqrt(p1 * p2 * ...)``: (m, [p1, p2, ...]) with distinct primes p."""
    m, ps = 1, []
    for p, e in sp.factorint(n).items():
        m *= p ** (e // 2)
        if e % 2:
            ps.append(p)
    return m, ps


def _prime_radicals(primes):
    """One generator per prime: the square roots of distinct primes are independent over QQ,
    so ``r_p**2 - p`` generate every relation among them and normal forms are unique
    (``sqrt(6)`` is ``r_2 r_3``, never a generator of its own)."""
    return [(sp.sqrt(p), sp.Dummy(f"r_{p}"), sp.Integer(p)) for p in sorted(primes)]


class _NotDirect(Exception):
    """An expression outside the direct converter's grammar (see TrigContext._direct)."""


def _linear_form(arg) -> dict:
    """``arg`` as ``{symbol: integer}`` (an integer combination of symbols, no constant), else _NotDirect."""
    out = {}
    for term, k in arg.as_coefficients_dict().items():
        if not (term.is_Symbol and k.is_Integer):
            raise _NotDirect
        out[term] = int(k)
    return out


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
    """Polynomial variables for ``sin(a), cos(a)`` (``s_a, c_a``) and square roots of primes (``r_p``).

    ``angles`` lists the trigonometric arguments found, ``pairs`` the matching
    ``(s, c)`` symbols, ``others`` the remaining free symbols, ``radicals`` the
    ``(sqrt(n), r, n)`` triples.  ``gens`` orders the generators with every ``s``
    first; the relations ``s² + c² − 1`` and ``r² − n`` have pairwise coprime
    leading terms, so they form a Gröbner basis and :meth:`reduce` gives a
    normal form.  Working over QQ with ``r`` as a variable is much faster than
    SymPy's algebraic-field arithmetic; an exact point evaluation puts the real
    ``sqrt(n)`` back.
    """

    angles: list = field(default_factory=list)
    pairs: list = field(default_factory=list)
    others: list = field(default_factory=list)
    radicals: list = field(default_factory=list)
    converted: list = field(default_factory=list)
    polys: list = field(default_factory=list)

    @classmethod
    def from_exprs(cls, exprs) -> "TrigContext":
        exprs = [sp.sympify(e) for e in exprs]
        try:
            return cls._direct(exprs)
        except _NotDirect:
            pass
        exprs = [sp.expand_trig(e) for e in exprs]
        angles = set()
        for e in exprs:
            for f in e.atoms(sp.sin, sp.cos):
                angles.add(f.args[0])
        angles = sorted(angles, key=sp.default_sort_key)
        pairs = [(sp.Dummy(f"s_{a}"), sp.Dummy(f"c_{a}")) for a in angles]
        primes = set()
        for a in algebraic_constants(exprs):
            if a.exp == sp.Rational(1, 2) and a.base.is_Integer and a.base > 0:
                primes.update(_sqrt_parts(int(a.base))[1])
        ctx = cls(angles, pairs, [], _prime_radicals(primes))
        ctx.converted = [ctx._convert(e) for e in exprs]
        free = set()
        for e in ctx.converted:
            free |= e.free_symbols
        special = {s for pair in pairs for s in pair} | {r for _, r, _ in ctx.radicals}
        ctx.others = sorted(free - special, key=sp.default_sort_key)
        return ctx

    @classmethod
    def _direct(cls, exprs) -> "TrigContext":
        """Context and ring elements straight from the expression trees (the common case).

        Entries that are polynomials in symbols, square roots of positive
        integers and ``sin``/``cos`` of integer combinations of symbols are
        converted in one memoised walk: the angle-addition and multiple-angle
        formulas are applied in the ring, never through ``expand_trig`` on
        expressions.  Anything else raises ``_NotDirect`` and the general path
        (``expand_trig``, substitution, ``from_sympy``) takes over.
        """
        angles, others, roots = set(), set(), set()
        seen = set()
        stack = list(exprs)
        while stack:
            e = stack.pop()
            if e in seen:
                continue
            seen.add(e)
            if e.is_Symbol:
                others.add(e)
            elif e.is_Rational:
                pass
            elif e.is_Add or e.is_Mul:
                stack.extend(e.args)
            elif e.is_Pow:
                b, x = e.args
                if x.is_Integer and x >= 0:
                    stack.append(b)
                elif b.is_Integer and b > 0 and x.is_Rational and x.q == 2:
                    roots.update(_sqrt_parts(int(b))[1])
                else:
                    raise _NotDirect
            elif isinstance(e, (sp.sin, sp.cos)):
                for x, k in _linear_form(e.args[0]).items():
                    angles.add(x)
            else:
                raise _NotDirect
        angles = sorted(angles, key=sp.default_sort_key)
        pairs = [(sp.Dummy(f"s_{a}"), sp.Dummy(f"c_{a}")) for a in angles]
        radicals = _prime_radicals(roots)
        ctx = cls(angles, pairs, sorted(others, key=sp.default_sort_key), radicals)
        R = ctx.ring()
        if not ctx.gens:
            ctx.polys = [R.convert(e) for e in exprs]
            return ctx
        gen = dict(zip(ctx.gens, R.gens))
        sym = {x: gen[x] for x in ctx.others}
        sc = {a: (gen[s], gen[c]) for a, (s, c) in zip(angles, pairs)}
        root = {n: gen[r] for _, r, n in radicals}
        memo, multiple = {}, {}

        def sin_cos(arg):
            # sin and cos of an integer combination of angles, by angle addition in the ring
            S, C = R.zero, R.one
            for x, k in _linear_form(arg).items():
                key = (x, k)
                if key not in multiple:
                    s1, c1 = sc[x]
                    sk, ck = R.zero, R.one
                    for _ in range(abs(k)):
                        sk, ck = sk * c1 + ck * s1, ck * c1 - sk * s1
                    multiple[key] = (sk if k > 0 else -sk, ck)
                sk, ck = multiple[key]
                S, C = S * ck + C * sk, C * ck - S * sk
            return S, C

        def conv(e):
            if e in memo:
                return memo[e]
            if e.is_Symbol:
                out = sym[e]
            elif e.is_Rational:
                out = R(sp.QQ(e.p, e.q))
            elif e.is_Add:
                out = R.zero
                for a in e.args:
                    out += conv(a)
            elif e.is_Mul:
                out = R.one
                for a in e.args:
                    out *= conv(a)
            elif e.is_Pow:
                b, x = e.args
                if x.is_Integer:
                    out = conv(b) ** int(x)
                else:                      # n**(k/2) = n**((k-1)/2) * sqrt(n), k odd
                    square, ps = _sqrt_parts(int(b))
                    out = R(sp.QQ(int(b)) ** ((x.p - 1) // 2) * square)
                    for q in ps:
                        out *= root[q]
            elif isinstance(e, sp.sin):
                out = sin_cos(e.args[0])[0]
            else:
                out = sin_cos(e.args[0])[1]
            memo[e] = out
            return out

        ctx.polys = [ctx.reduce(conv(e)) for e in exprs]
        return ctx

    @property
    def algebraics(self) -> list:
        return [a for a, _, _ in self.radicals]

    @property
    def gens(self) -> list:
        return ([s for s, _ in self.pairs] + [c for _, c in self.pairs] + list(self.others)
                + [r for _, r, _ in self.radicals])

    @property
    def relations(self) -> list:
        return [s**2 + c**2 - 1 for s, c in self.pairs] + [r**2 - n for _, r, n in self.radicals]

    def ring(self):
        """Polynomial ring over QQ in ``gens`` (QQ itself when there are none)."""
        return sp.QQ[tuple(self.gens)] if self.gens else sp.QQ

    def _convert(self, expr) -> sp.Expr:
        rep = {}
        for a, (s, c) in zip(self.angles, self.pairs):
            rep[sp.sin(a)] = s
            rep[sp.cos(a)] = c
        out = expr.xreplace(rep)
        if self.radicals:
            out = out.replace(lambda x: x.is_Pow and x.base.is_Integer and x.base > 0 and x.exp.is_Rational
                              and x.exp.q == 2, self._root_power)
        if out.atoms(sp.sin, sp.cos):
            raise ValueError(f"trigonometric term left after substitution in {expr}; "
                             "arguments must be sums of the configuration variables")
        return out

    def _root_power(self, x):
        # n**(k/2) = n**((k-1)/2) * m * prod(r_p), n = m**2 * prod(p)
        square, ps = _sqrt_parts(int(x.base))
        out = sp.Integer(x.base) ** ((x.exp.p - 1) // 2) * square
        for a, r, n in self.radicals:
            if n in ps:
                out *= r
        return out

    def to_poly_expr(self, expr) -> sp.Expr:
        """``expr`` with ``sin(a), cos(a)`` replaced by ``s_a, c_a`` and ``sqrt(n)`` by ``r_n``."""
        return self._convert(sp.expand_trig(sp.sympify(expr)))

    def to_expr(self, p) -> sp.Expr:
        """Ring element ``p`` as a SymPy expression in ``sin(a), cos(a)``, the symbols and ``sqrt(n)``.

        Built term by term from the generators' atoms (no substitution pass).
        """
        if not self.gens:
            return p.ring.to_sympy(p) if hasattr(p, "ring") else sp.sympify(p)
        atoms = self._atoms()
        to_rational = p.ring.domain.to_sympy
        terms = []
        for monom, coeff in p.iterterms():
            factors = [atoms[i] if e == 1 else sp.Pow(atoms[i], e) for i, e in enumerate(monom) if e]
            terms.append(sp.Mul(to_rational(coeff), *factors))
        return sp.Add(*terms)

    def _atoms(self):
        if getattr(self, "_atom_cache", None) is None:
            self._atom_cache = ([sp.sin(a) for a in self.angles] + [sp.cos(a) for a in self.angles]
                                + list(self.others) + [a for a, _, _ in self.radicals])
        return self._atom_cache

    def from_poly_expr(self, expr) -> sp.Expr:
        rep = {}
        for a, (s, c) in zip(self.angles, self.pairs):
            rep[s] = sp.sin(a)
            rep[c] = sp.cos(a)
        for a, r, _ in self.radicals:
            rep[r] = a
        return sp.sympify(expr).xreplace(rep)

    def reduce(self, p, fold_cos: bool = False):
        """Normal form of ring element ``p``: ``s² → 1 − c²`` and ``r² → n`` until degrees are ≤ 1.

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
        k = len(self.pairs)
        nr = len(self.radicals)
        folds = list(range(k, 2 * k) if fold_cos else range(k)) + list(range(R.ngens - nr, R.ngens))
        if all(m[i] < 2 for m in p.itermonoms() for i in folds):
            return p
        radicand = {R.ngens - nr + j: n for j, (_, _, n) in enumerate(self.radicals)}
        out = {}
        for monom, coeff in p.iterterms():
            high = [i for i in folds if monom[i] >= 2]
            if not high:
                out[monom] = out.get(monom, 0) + coeff
                continue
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
                    f = int(radicand[i]) ** h
                    for ml, _ in partial:
                        ml[i] = e % 2
                    partial = [(ml, cf * f) for ml, cf in partial]
            for ml, cf in partial:
                key = tuple(ml)
                out[key] = out.get(key, 0) + cf
        return R.dtype({m: c for m, c in out.items() if c})

    def random_point(self, rng: random.Random, bound: int = 7) -> dict:
        """An exact point: every (s, c) rational on the unit circle, others rational, r = sqrt(n)."""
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
    if ctx.polys:                          # converted directly: already the normal form
        return not ctx.polys[0]
    num = sp.fraction(sp.together(ctx.to_poly_expr(expr)))[0]
    R = ctx.ring()
    try:
        p = R.from_sympy(sp.expand(num))
    except (sp.CoercionFailed, NotImplementedError, sp.polys.polyerrors.GeneratorsError) as exc:
        if expr.is_number and not expr.has(sp.sin, sp.cos):      # e.g. nested radicals: exact algebraic test
            try:
                K = sp.QQ.algebraic_field(*algebraic_constants([num]))
                return K.from_sympy(sp.expand(num)) == K.zero
            except (sp.CoercionFailed, NotImplementedError, ValueError):
                pass
        raise ValueError(f"cannot decide exactly whether {expr} is zero: it is not a polynomial "
                         "in sin/cos of its angles, its symbols and square roots") from exc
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
    if ctx.polys:                          # converted directly: already the normal form
        return ctx.to_expr(ctx.polys[0])
    R = ctx.ring()
    try:
        p = R.from_sympy(sp.expand(ctx.to_poly_expr(expr)))
    except (sp.CoercionFailed, NotImplementedError, sp.polys.polyerrors.GeneratorsError, ValueError):
        return expr
    return ctx.from_poly_expr(R.to_sympy(ctx.reduce(p)))
