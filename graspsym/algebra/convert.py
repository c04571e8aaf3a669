"""From SymPy expressions to the trigonometric ring: each expression a fraction of ring elements.

:func:`from_exprs` maps expressions into the ring of a :class:`TrigContext` in
one memoised walk of their trees.  It takes polynomials (and ratios of
polynomials) in the symbols, in ``sin``/``cos`` of polynomial arguments, in π,
and in algebraic constants.  A first pass (:mod:`.scan`) reads what they hold
and chooses the ring: the arguments are written over one angle basis
(:mod:`.angles`: ``sin q`` and ``sin(q/2)`` share ``q/2``), rational multiples
of π and the constants over generators with their minimal polynomials
(:mod:`.constants`).  Then the entries are built, the angle-addition and
multiple-angle formulas applied in the ring, never through ``expand_trig``
(in FLINT where it is on, a finger's entries in the ring of its own angles).
Whatever cannot be decided exactly (floats, ``I``, ``e``, ``log``, a constant
whose relations with the others cannot be proven) raises
:class:`NotConvertible` naming it.  The exact tests built on it are in
:mod:`.identities`.

>>> import sympy as sp
>>> q = sp.Symbol('q', real=True)
>>> ctx, [(num, den)] = from_exprs([sp.sin(2*q) / (1 + sp.cos(q))])
>>> ctx.angles, ctx.to_expr(num), ctx.to_expr(den)
([q], 2*sin(q)*cos(q), cos(q) + 1)
"""
from __future__ import annotations

from math import comb

import sympy as sp

from ..errors import BudgetExceeded, NotDecidable
from . import flintring, products
from .angles import AngleBasis, AngleError
from .constants import ConstantError, gauss_sum
from .entries import entry, shown
from .scan import Refused, Scan, as_fraction, ring_context
from .trig import TrigContext

__all__ = ["from_exprs", "NotConvertible"]

_ONE = sp.S.One            # a denominator of 1 (SymPy's singleton: as_fraction gives it, and `is` is cheaper than ==)


class NotConvertible(NotDecidable):
    """Entry ``index`` (the expression ``expr``) is outside what the ring decides exactly; ``reason`` says why."""

    def __init__(self, index: int, expr, reason: str):
        super().__init__(f"entry {index} ({shown(expr, 300)}): {reason}")
        self.index, self.expr, self.reason = index, expr, reason

    def renamed(self, message: str) -> "NotConvertible":
        """The same refusal (same class and attributes) with ``message``: the caller names the entry its way."""
        out = self.__class__.__new__(self.__class__, message)
        out.__dict__.update(self.__dict__)
        out.args = (message,)
        return out


class NotConvertibleBudget(NotConvertible, BudgetExceeded):
    """:class:`NotConvertible` because deciding the entry would pass a budget (``what``, ``limit``, ``needed``)."""

    def __init__(self, index: int, expr, reason: str, what=None, limit=None, needed=None):
        NotConvertible.__init__(self, index, expr, reason)
        self.what, self.limit, self.needed = what, limit, needed


def _refusal(index: int, expr, exc) -> NotConvertible:
    """The :class:`NotConvertible` for entry ``index``: a budget's refusal stays a :class:`BudgetExceeded`."""
    reason = getattr(exc, "reason", None) or str(exc)
    if isinstance(exc, BudgetExceeded):
        return NotConvertibleBudget(index, expr, reason, exc.what, exc.limit, exc.needed)
    return NotConvertible(index, expr, reason)


class _Builder:
    """Ring elements from expression trees, memoised per subtree."""

    def __init__(self, ctx: TrigContext, basis: AngleBasis, tables: dict, angles=None, compound=None,
                 supports=None, arith=None):
        """``angles``: the basis angles' indices of ``ctx.pairs`` when ``ctx`` is a restricted context
        (:meth:`TrigContext.restricted`); ``compound``: whether the full basis has sums of angles;
        ``supports``: a memo of :meth:`_support` to share (supports are over the basis, not the ring);
        ``arith``: a FLINT ring on ``ctx``'s generators, in their order, to build in (else ``ctx``'s ring)."""
        self.ctx, self.basis, self.t = ctx, basis, tables
        self.R = R = ctx.ring() if arith is None else _InFlint(arith)
        gen = dict(zip(ctx.gens, R.gens)) if ctx.gens else {}
        self.sym = {x: gen[x] for x in ctx.others}
        self.sc = dict(zip(range(len(ctx.pairs)) if angles is None else angles,
                           [(gen[s], gen[c]) for s, c in ctx.pairs]))
        self.root = {int(n): gen[r] for _, r, n in ctx.radicals}
        self.alg = {a: gen[b] for a, b, _ in ctx.algebraics}
        self.u = gen.get(ctx.u) if ctx.u is not None else None
        self.memo, self.multiple, self.cyc = {}, {}, {}
        # over compound angles an old angle is a difference (θ3 = φ3 − φ2): products are reduced as they
        # are formed, so that c2·c3 − s2·s3 is c_φ3 at once rather than a pile of unreduced s² + c² factors
        self.fold = (ctx.reduce if arith is None else arith.normal) \
            if (ctx.compound if compound is None else compound) else None
        self.supports = {} if supports is None else supports
        self.sized = bool(ctx.gens)                 # elements are polynomials (else rationals)

    def _in_u(self, coeffs):
        out = self.R.zero
        for j, c in enumerate(coeffs):
            if c:
                out += self.R(sp.QQ(int(c.p), int(c.q))) * (self.u ** j if j else self.R.one)
        return out

    def _cyclotomic(self, k: int) -> tuple:
        """(sin, cos) of 2πk/M as ring elements."""
        M = self.t["M"]
        k %= M
        if k not in self.cyc:
            table = self.t["cyc"].cos
            self.cyc[k] = (self._in_u(table[(M // 4 - k) % M]), self._in_u(table[k]))
        return self.cyc[k]

    def _sqrt_prime(self, p: int):
        if p in self.t["inside"]:
            return self._in_u(gauss_sum(p, self.t["cyc"]))
        return self.root[p]

    def sin_cos(self, arg) -> tuple:
        """sin and cos of an argument, by angle addition in the ring over the basis angles and 2π/M."""
        R = self.R
        mult, r_pi = self.basis.express(arg)
        if self.sized and len(mult) > 1:
            # sin/cos(n₁θ₁ + …) has at most Π (|n_j| + 1) terms over the basis: checked before it is expanded
            needed = 1
            for n in mult.values():
                needed *= abs(n) + 1
            if needed > products.MAX_PRODUCT_TERMS:
                products.terms_budget(needed, f"the angle-addition formula for sin/cos({arg})")
        S, C = R.zero, R.one
        for j, n in mult.items():
            key = (j, n)
            if key not in self.multiple:
                s1, c1 = self.sc[j]
                sk, ck = R.zero, R.one
                for _ in range(abs(n)):
                    sk, ck = sk * c1 + ck * s1, ck * c1 - sk * s1
                self.multiple[key] = (sk if n > 0 else -sk, ck)
            sk, ck = self.multiple[key]
            S, C = S * ck + C * sk, C * ck - S * sk
        if r_pi:
            sk, ck = self._cyclotomic(int(r_pi * self.t["M"] / 2))
            S, C = S * ck + C * sk, C * ck - S * sk
        return S, C

    def _atom(self, a):
        if a in self.t["denested"]:
            return self(self.t["denested"][a])
        if a in self.t["cosines"]:
            return self._cyclotomic(int(self.t["cosines"][a] * self.t["M"] / 2))[1]
        if a in self.t["rational"]:
            q = self.t["rational"][a]
            return self.R(sp.QQ(int(q.p), int(q.q)))
        return self.alg[a]

    def __call__(self, e):
        if e in self.memo:
            return self.memo[e]
        R = self.R
        if e.is_Symbol or e is sp.pi:
            out = self.sym[e]
        elif e.is_Rational:
            out = R(sp.QQ(int(e.p), int(e.q)))
        elif e.is_Add:
            out = R.zero
            for a in e.args:
                out += self(a)
        elif e.is_Mul:
            out = R.one
            for a in e.args:
                x = self(a)
                if self.sized:
                    products.product_budget(out, x, "converting", e)
                out *= x
            if self.fold is not None and self._overlap(e.args):
                out = self.fold(out)
        elif e.is_Pow:
            out = self._power(e)
            if self.fold is not None and self._support(e):
                out = self.fold(out)
        elif isinstance(e, sp.sin):
            out = self.sin_cos(e.args[0])[0]
        elif isinstance(e, sp.cos):
            out = self.sin_cos(e.args[0])[1]
        else:
            out = self._atom(e)
        self.memo[e] = out
        return out

    def _overlap(self, factors) -> bool:
        """Do two factors share an angle (or a constant)?  Only then can their product leave the normal form."""
        seen, total = 0, 0
        for a in factors:
            sa = self._support(a)
            seen |= sa
            total += sa.bit_count()
        return total > seen.bit_count()

    def _support(self, e) -> int:
        """The basis angles (and any constant) whose generators ``e`` converts into, as a bit set, memoised:
        bit 0 for a constant, bit j + 1 for basis angle j (:func:`support_angles` lists them)."""
        hit = self.supports.get(e)
        if hit is not None:
            return hit
        if e.is_Symbol or e.is_Rational or e is sp.pi:
            out = 0
        elif isinstance(e, (sp.sin, sp.cos)):
            mult, r_pi = self.basis.express(e.args[0])
            out = 1 if r_pi else 0
            for j in mult:
                out |= 2 << j
        elif e.is_Add or e.is_Mul or (e.is_Pow and e.exp.is_Integer):
            out = 0
            for a in e.args:
                out |= self._support(a)
        else:
            out = 1
        self.supports[e] = out
        return out

    def _power(self, e):
        b, x = e.args
        if x.is_Integer:
            base = self(b)
            if self.sized and x > 1:
                _power_budget(base, int(x), e)
            return base ** int(x)
        if b.is_Integer and x.q == 2:            # n**(k/2) = n**((k-1)/2) * m * Π sqrt(b), n = m² Π b
            square, ps = self.t["roots"].split(int(b))
            out = self.R(sp.QQ(int(b)) ** ((int(x.p) - 1) // 2) * square)
            for q in ps:
                out *= self._sqrt_prime(q)
            return out
        return self._atom(sp.Pow(b, sp.Rational(1, x.q))) ** int(x.p)


#: the largest integer power of a non-constant expression taken (sin(q)**2000 is refused: its normal form's
#: binomial coefficients alone would take minutes); the grasps' entries have powers below 10
MAX_POWER = 1024


def _power_budget(base, k: int, e) -> None:
    """Refuse ``base**k`` past ``MAX_POWER``, or past ``products.MAX_PRODUCT_TERMS`` terms: a sum of n terms to
    the k-th power has at most C(n + k − 1, k) (the monomials of degree k in n letters); before it is expanded."""
    if k > MAX_POWER and not (base.is_constant() if hasattr(base, "is_constant") else base.is_ground):
        raise BudgetExceeded(f"{shown(e, 300)}: the power {k} of a non-constant expression (more than MAX_POWER = {MAX_POWER}; "
                             "set graspsym.algebra.convert.MAX_POWER higher to allow more)", "power", MAX_POWER, k)
    if len(base) > 1:
        products.terms_budget(comb(len(base) + k - 1, k), f"expanding {e}, a sum of {len(base)} terms to the power {k},")


def support_angles(bits: int) -> list:
    """The basis angles, increasing, of a :meth:`_Builder._support` bit set (its constant bit left out).

    >>> support_angles(0b1011)          # a constant (bit 0), basis angles 0 and 2 (bits 1 and 3)
    [0, 2]
    """
    out, bits = [], bits >> 1
    while bits:                                  # one step per angle: the lowest set bit, then cleared
        low = bits & -bits
        out.append(low.bit_length() - 1)
        bits ^= low
    return out


def from_exprs(exprs, compound: bool = False) -> tuple:
    """``(ctx, fractions)``: the context of ``exprs`` and each one as a ring fraction.

    With ``compound=True`` the angle basis may take sums of angles the expressions are built
    from (a chain's θ2 + θ3 + θ4: :func:`.compound.compound_angles`), which keeps a long chain's
    entries a few generators each; the kernel engine asks for it.  Without it, the basis angles
    are the arguments' own directions (so :func:`reduce_trig` writes in the joint angles).

    Every fraction is a pair ``(num, den)`` of ring elements in normal form
    (:meth:`TrigContext.reduce`); ``den`` is 1 for every polynomial entry.  With FLINT on
    (:mod:`.flintring`) and ``compound=True``, the entries are built in FLINT — a finger's in the
    subring of its angles — and put back as ring elements, the same ones (normal forms are
    unique); inside :func:`.flintring.memo` each keeps the FLINT form it was built as.
    Raises :class:`NotConvertible` (naming the entry) for an expression outside
    the ring: floats, complex numbers, transcendental constants other than π,
    roots of symbols, or constants whose relations cannot be proven complete.
    """
    exprs = [e if isinstance(e, sp.Rational) else entry(e, f"exprs[{k}]") for k, e in enumerate(exprs)]
    split, scan, plain = [], Scan(), {}
    for k, e in enumerate(exprs):
        if e.is_Rational:                                # numbers (most entries of a grasp's matrix are 0)
            pair = plain.get(e)                          # one (e, 1) per number: a 20-finger matrix has 7,544
            if pair is None:                             # zeros, each pair a tuple the cyclic GC would carry
                pair = plain[e] = (e, _ONE)
            split.append(pair)
            continue
        try:
            num, den = as_fraction(e)
            scan.walk(num)
            scan.walk(den)
        except Refused as exc:
            raise NotConvertible(k, e, exc.reason) from None
        split.append((num, den))
    try:
        ctx, basis, tables = ring_context(scan, [x for pair in split for x in pair] if compound else ())
    except (Refused, AngleError, ConstantError) as exc:
        raise _refusal(_culprit(exprs, exc), _culprit_expr(exprs, exc), exc) from None
    build = _Builder(ctx, basis, tables)
    R = ctx.ring()
    out = []
    builders = _by_angles(ctx, basis, tables, build, split)
    if builders is None and compound and ctx.gens and flintring.enabled():
        # the kernel engine's matrix (compound=True) in one ring: built in FLINT, put back as PolyElements
        F = ctx.flint()
        whole = (_Builder(ctx, basis, tables, arith=F, supports=build.supports), F.normal, F.back)
    else:
        whole = (build, ctx.reduce if ctx.gens else None, None)
    numbers, one = {}, R.one
    for k, (num, den) in enumerate(split):
        if num.is_Rational and den is _ONE:           # one (element, 1) per number (elements are never mutated)
            pair = numbers.get(num)
            if pair is None:
                c = R(sp.QQ(int(num.p), int(num.q))) if ctx.gens else sp.QQ(int(num.p), int(num.q))
                pair = numbers[num] = (c, one)
            out.append(pair)
            continue
        b, norm, embed = builders[k] if builders else whole
        try:
            n = b(num) if norm is None else norm(b(num))
            d = one if den is _ONE else (b(den) if norm is None else norm(b(den)))
        except BudgetExceeded as exc:                 # a product past its budget (products.MAX_PRODUCT_TERMS)
            raise _refusal(k, exprs[k], exc) from None
        if embed is not None:
            n, d = embed(n), (one if den is _ONE else embed(d))
        if not d:
            raise NotConvertible(k, exprs[k], f"its denominator {shown(den, 300)} is identically zero")
        out.append((n, d))
    return ctx, out


class _InFlint:
    """A FLINT ring seen as the builder sees a PolyRing: ``zero``, ``one``, ``gens`` and rationals called in."""

    def __init__(self, F):
        self.zero, self.one, self.gens = F.zero, F.one, F.ctx.gens()
        self.constant = F.ctx.constant

    def __call__(self, q):
        return self.constant(q)


#: a ring with fewer angles than this builds every entry in it: a restricted ring saves little, and
#: its making (a ring of its own, with every symbol of the lengths) costs more than it saves
_GROUP_MIN = 12


def _by_angles(ctx, basis, tables, build, split):
    """Per expression, ``(builder, normal form, embedding)`` in the ring of its group of angles; or None.

    Expressions are grouped by the basis angles they share (connected components: a finger's
    rows are one group, unless a shared angle ties fingers together); each group is built in
    its restricted ring (:meth:`TrigContext.restricted`) and embedded.  Only for a ring of many
    angles with at least two groups; otherwise None (everything built in the full ring).
    """
    if len(ctx.pairs) < _GROUP_MIN:
        return None
    parent = {}

    def find(a):
        while parent.setdefault(a, a) != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a
    supports = []
    for num, den in split:
        if num.is_Rational and den is _ONE:       # a number: from_exprs takes it as it is, in no group
            supports.append(())
            continue
        angles = support_angles(build._support(num) | build._support(den))
        supports.append(angles)
        for j in angles[1:]:
            ra, rb = find(angles[0]), find(j)
            if ra != rb:
                parent[rb] = ra
    roots = {}
    for a in parent:
        roots.setdefault(find(a), []).append(a)
    if len(roots) < 2:
        return None
    made, out = {}, []
    plain = (build, ctx.reduce, None)          # one for every number (7,544 of a 20-finger matrix's entries)
    for angles in supports:
        if not angles:
            out.append(plain)
            continue
        r = find(angles[0])
        if r not in made:
            idx = sorted(roots[r])
            sub, embed = ctx.restricted(idx)
            F, norm = None, sub.reduce
            if flintring.enabled():
                # built in FLINT on the group's generators (products and normal forms in C), and put in the
                # full ring by `back` (inside flintring.memo, its FLINT form is kept for the kernel's solve)
                F = ctx.flint().sub(ctx.restricted_gens(idx))
                norm, embed = F.normal, F.back
            made[r] = (_Builder(sub, basis, tables, angles=idx, compound=ctx.compound, supports=build.supports,
                                arith=F), norm, embed)
        out.append(made[r])
    return out


def _culprit(exprs, exc) -> int:
    """Index of the first expression that mentions what the error names (0 if none does)."""
    text = str(exc)
    for k, e in enumerate(exprs):
        for a in e.atoms(sp.sin, sp.cos, sp.Pow, sp.CRootOf):
            if str(a.args[0] if isinstance(a, (sp.sin, sp.cos)) else a) in text:
                return k
    return 0


def _culprit_expr(exprs, exc):
    return exprs[_culprit(exprs, exc)] if exprs else None
