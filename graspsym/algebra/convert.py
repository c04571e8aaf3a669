"""From SymPy expressions to the trigonometric ring, and the exact tests built on it.

:func:`from_exprs` maps expressions into the ring of a :class:`TrigContext`
(sin/cos and square roots of primes as variables).  Entries that are
polynomials in symbols, square roots of positive integers and ``sin``/``cos``
of integer combinations of symbols (the common case) are converted in one
memoised walk of the expression trees: the angle-addition and multiple-angle
formulas are applied in the ring, never through ``expand_trig``.  Anything
else goes through a general path (``expand_trig``, substitution,
``from_sympy``), which also takes rational functions.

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

import sympy as sp
from sympy.polys.polyerrors import CoercionFailed, GeneratorsError

from .trig import TrigContext, prime_radicals, sqrt_parts

__all__ = ["from_exprs", "is_zero", "reduce_trig", "has_floats", "NotConvertible"]

_RING_ERRORS = (CoercionFailed, NotImplementedError, GeneratorsError, ValueError)


class NotConvertible(ValueError):
    """Entry ``index`` (the expression ``expr``) is not a polynomial or rational function in the ring."""

    def __init__(self, index: int, expr, cause: Exception):
        super().__init__(f"entry {index} ({expr}) is not a polynomial in sin/cos of its angles, its symbols "
                         f"and square roots of integers: {cause}")
        self.index, self.expr, self.cause = index, expr, cause


class _NotDirect(Exception):
    """An expression outside the direct converter's grammar."""


def has_floats(M) -> bool:
    """Does any entry of ``M`` hold a floating-point number?"""
    return any(e.has(sp.Float) for e in M)


def from_exprs(exprs) -> tuple:
    """``(ctx, fractions)``: the context of ``exprs`` and each one as a ring fraction.

    Every fraction is a pair ``(num, den)`` of ring elements; ``num`` is in
    normal form (:meth:`TrigContext.reduce`) whenever ``den`` is 1, which it
    is for every polynomial entry.  Raises :class:`NotConvertible` (naming the
    entry) for an expression outside the ring, e.g. a nested radical.
    """
    exprs = [sp.sympify(e) for e in exprs]
    try:
        ctx, polys = _direct(exprs)
    except _NotDirect:
        return _general(exprs)
    one = ctx.ring().one
    return ctx, [(p, one) for p in polys]


# -- the direct walk -------------------------------------------------------------------
def _linear_form(arg) -> dict:
    """``arg`` as ``{symbol: integer}`` (an integer combination of symbols, no constant), else _NotDirect."""
    out = {}
    for term, k in arg.as_coefficients_dict().items():
        if not (term.is_Symbol and k.is_Integer):
            raise _NotDirect
        out[term] = int(k)
    return out


def _scan(exprs) -> TrigContext:
    """The context of expressions in the direct grammar (raises _NotDirect outside it)."""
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
                roots.update(sqrt_parts(int(b))[1])
            else:
                raise _NotDirect
        elif isinstance(e, (sp.sin, sp.cos)):
            angles.update(_linear_form(e.args[0]))
        else:
            raise _NotDirect
    angles = sorted(angles, key=sp.default_sort_key)
    pairs = [(sp.Dummy(f"s_{a}"), sp.Dummy(f"c_{a}")) for a in angles]
    return TrigContext(angles, pairs, sorted(others, key=sp.default_sort_key), prime_radicals(roots))


class _Builder:
    """Ring elements from expression trees of the direct grammar, memoised per subtree."""

    def __init__(self, ctx: TrigContext):
        self.R = R = ctx.ring()
        gen = dict(zip(ctx.gens, R.gens))
        self.sym = {x: gen[x] for x in ctx.others}
        self.sc = {a: (gen[s], gen[c]) for a, (s, c) in zip(ctx.angles, ctx.pairs)}
        self.root = {int(n): gen[r] for _, r, n in ctx.radicals}
        self.memo, self.multiple = {}, {}

    def sin_cos(self, arg) -> tuple:
        """sin and cos of an integer combination of angles, by angle addition in the ring."""
        R = self.R
        S, C = R.zero, R.one
        for x, k in _linear_form(arg).items():
            key = (x, k)
            if key not in self.multiple:
                s1, c1 = self.sc[x]
                sk, ck = R.zero, R.one
                for _ in range(abs(k)):
                    sk, ck = sk * c1 + ck * s1, ck * c1 - sk * s1
                self.multiple[key] = (sk if k > 0 else -sk, ck)
            sk, ck = self.multiple[key]
            S, C = S * ck + C * sk, C * ck - S * sk
        return S, C

    def __call__(self, e):
        if e in self.memo:
            return self.memo[e]
        R = self.R
        if e.is_Symbol:
            out = self.sym[e]
        elif e.is_Rational:
            out = R(sp.QQ(e.p, e.q))
        elif e.is_Add:
            out = R.zero
            for a in e.args:
                out += self(a)
        elif e.is_Mul:
            out = R.one
            for a in e.args:
                out *= self(a)
        elif e.is_Pow:
            b, x = e.args
            if x.is_Integer:
                out = self(b) ** int(x)
            else:                      # n**(k/2) = n**((k-1)/2) * sqrt(n), k odd
                square, ps = sqrt_parts(int(b))
                out = R(sp.QQ(int(b)) ** ((x.p - 1) // 2) * square)
                for q in ps:
                    out *= self.root[q]
        elif isinstance(e, sp.sin):
            out = self.sin_cos(e.args[0])[0]
        else:
            out = self.sin_cos(e.args[0])[1]
        self.memo[e] = out
        return out


def _direct(exprs) -> tuple:
    """``(ctx, polys)`` straight from the expression trees (normal forms), or _NotDirect."""
    ctx = _scan(exprs)
    R = ctx.ring()
    if not ctx.gens:
        return ctx, [R.convert(e) for e in exprs]
    build = _Builder(ctx)
    return ctx, [ctx.reduce(build(e)) for e in exprs]


# -- the general path ---------------------------------------------------------------------
def _algebraic_constants(exprs) -> list:
    """Irrational algebraic numbers such as ``sqrt(2)`` appearing in ``exprs``."""
    found = set()
    for e in exprs:
        for p in sp.sympify(e).atoms(sp.Pow):
            if p.base.is_Rational and p.exp.is_Rational and not p.exp.is_Integer:
                found.add(sp.Pow(p.base, sp.Rational(1, p.exp.q)))
    return sorted(found, key=sp.default_sort_key)


def _root_power(x, radicals):
    # n**(k/2) = n**((k-1)/2) * m * prod(r_p), n = m**2 * prod(p)
    square, ps = sqrt_parts(int(x.base))
    out = sp.Integer(x.base) ** ((x.exp.p - 1) // 2) * square
    for _, r, n in radicals:
        if n in ps:
            out *= r
    return out


def _substitute(ctx: TrigContext, expr) -> sp.Expr:
    """``expr`` (trig-expanded) with ``sin(a), cos(a)`` replaced by ``s_a, c_a`` and ``sqrt(n)`` by ``r``'s."""
    rep = {}
    for a, (s, c) in zip(ctx.angles, ctx.pairs):
        rep[sp.sin(a)] = s
        rep[sp.cos(a)] = c
    out = expr.xreplace(rep)
    if ctx.radicals:
        out = out.replace(lambda x: x.is_Pow and x.base.is_Integer and x.base > 0 and x.exp.is_Rational
                          and x.exp.q == 2, lambda x: _root_power(x, ctx.radicals))
    if out.atoms(sp.sin, sp.cos):
        raise ValueError(f"trigonometric term left after substitution in {expr}; "
                         "arguments must be sums of the configuration variables")
    return out


def _general(exprs) -> tuple:
    """``(ctx, fractions)`` through ``expand_trig`` and substitution, for entries outside the direct grammar."""
    exprs = [sp.expand_trig(e) for e in exprs]
    angles = sorted({f.args[0] for e in exprs for f in e.atoms(sp.sin, sp.cos)}, key=sp.default_sort_key)
    pairs = [(sp.Dummy(f"s_{a}"), sp.Dummy(f"c_{a}")) for a in angles]
    primes = set()
    for a in _algebraic_constants(exprs):
        if a.exp == sp.Rational(1, 2) and a.base.is_Integer and a.base > 0:
            primes.update(sqrt_parts(int(a.base))[1])
    ctx = TrigContext(angles, pairs, [], prime_radicals(primes))
    converted = [_substitute(ctx, e) for e in exprs]
    special = {s for pair in pairs for s in pair} | {r for _, r, _ in ctx.radicals}
    ctx.others = sorted(set().union(*[e.free_symbols for e in converted]) - special, key=sp.default_sort_key)
    R = ctx.ring()
    fractions = []
    for k, e in enumerate(converted):
        if any(p.exp.is_negative for p in e.atoms(sp.Pow)):
            num, den = sp.fraction(sp.together(e))
        else:
            num, den = e, sp.Integer(1)
        try:
            num, den = R.from_sympy(sp.expand(num)), R.from_sympy(sp.expand(den))
        except _RING_ERRORS as exc:
            raise NotConvertible(k, exprs[k], exc) from exc
        fractions.append((ctx.reduce(num) if den == R.one and ctx.gens else num, den))
    return ctx, fractions


# -- exact tests --------------------------------------------------------------------------
def is_zero(expr) -> bool:
    """Exact test: is ``expr`` identically zero as a function of its symbols?

    Trigonometric terms are reduced modulo ``sin² + cos² = 1``, square roots
    modulo their squares.  A non-zero expression is never reported as zero;
    an expression outside the ring raises ``ValueError``.

    Returns
    -------
    bool
    """
    expr = sp.sympify(expr)
    try:
        ctx, [(num, _)] = from_exprs([expr])
    except NotConvertible as exc:
        if expr.is_number and not expr.has(sp.sin, sp.cos):      # e.g. nested radicals: exact algebraic test
            num = sp.fraction(sp.together(expr))[0]
            try:
                K = sp.QQ.algebraic_field(*_algebraic_constants([num]))
                return K.from_sympy(sp.expand(num)) == K.zero
            except (CoercionFailed, NotImplementedError, ValueError):
                pass
        raise ValueError(f"cannot decide exactly whether {expr} is zero: it is not a polynomial "
                         "in sin/cos of its angles, its symbols and square roots") from exc
    if ctx.gens:
        num = ctx.reduce(num)
    return not num


def reduce_trig(expr) -> sp.Expr:
    """Normal form of a polynomial in sin/cos modulo sin² + cos² = 1 (degree ≤ 1 in each sin).

    Expressions without trigonometric terms, or that are not polynomial in
    them, are returned unchanged.

    >>> a = sp.Symbol('a')
    >>> reduce_trig(sp.cos(a)**2 + sp.sin(a)**2)
    1

    Returns
    -------
    sympy.Expr
        Equal to ``expr`` as a function; each ``sin`` to degree ≤ 1.
    """
    expr = sp.sympify(expr)
    if not expr.has(sp.sin, sp.cos):
        return expr
    try:
        ctx, [(num, den)] = from_exprs([expr])
    except ValueError:                     # outside the ring (NotConvertible) or not substitutable
        return expr
    if den != ctx.ring().one:
        return expr
    return ctx.to_expr(num)
