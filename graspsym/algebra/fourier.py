"""Readable closed forms: trigonometric polynomials in sums of angles, factored where that is shorter.

A reduced ring element is a polynomial in the sines and cosines of the basis
angles θ_k.  Writing ``cos θ = (z + 1/z)/2`` and ``sin θ = (z − 1/z)/2i`` with
``z_k = e^{iθ_k}``, every product of them is a sum of exponentials
``e^{i n·θ}``; a real function pairs ``n`` with ``−n``, so it is uniquely

    Σ_n  A_n cos(n·θ) + B_n sin(n·θ),   n with more + than − entries (a tie: first one +),

with A_n, B_n polynomials in the other variables (lengths, constants).  That is
how a textbook writes a planar chain: ``l1 cos q1 + l2 cos(q1 + q2)``.  For a
spatial chain the product form can be shorter (``cos θ1 (cos θ2 + cos(θ2 + θ3))``),
so :func:`readable` takes the shortest of the plain polynomial, the sum of
angles, and the factored form with each factor written in sums of angles.
All are equal as functions (tested).

>>> import sympy as sp
>>> q1, q2, l1, l2 = sp.symbols("q1 q2 l1 l2")
>>> readable(l1*sp.cos(q1) - l2*sp.sin(q1)*sp.sin(q2) + l2*sp.cos(q1)*sp.cos(q2))
l1*cos(q1) + l2*cos(q1 + q2)
"""
from __future__ import annotations

import sympy as sp
from sympy.core.exprtools import decompose_power

from .convert import NotConvertible, from_exprs
from .entries import scalar
from .factor import trig_factors
from .trig import TrigContext

__all__ = ["readable", "sum_of_angles", "readable_matrix", "shown", "minus_sign", "MAX_OPS", "MAX_TERMS"]

#: expressions larger than this are shown as they are (rewriting them would cost more than it shows)
MAX_OPS = 300

_HALF = sp.QQ(1, 2)
# one harmonic of a single angle, e^{inθ} coefficients up to the phase: cos θ = (z + 1/z)/2, and
# sin θ = −i (z − 1/z)/2, so s^a c^b is (−i)^a times the real spectrum of ((z − 1/z)/2)^a ((z + 1/z)/2)^b
_COS = {1: _HALF, -1: _HALF}
_SIN = {1: _HALF, -1: -_HALF}


def _convolve(f, g) -> dict:
    out = {}
    for n, a in f.items():
        for m, b in g.items():
            k = n + m
            out[k] = out.get(k, 0) + a * b
    return {k: v for k, v in out.items() if v}


class _Harmonics:
    """The real spectrum of s^a c^b of one angle (its phase is (−i)^a), cached."""

    def __init__(self):
        self.cache = {(0, 0): {0: sp.QQ(1)}}

    def __call__(self, a: int, b: int) -> dict:
        if (a, b) not in self.cache:
            prev = self(a - 1, b) if a else self(a, b - 1)
            self.cache[(a, b)] = _convolve(prev, _SIN if a else _COS)
        return self.cache[(a, b)]


def _fourier(p, ctx: TrigContext) -> tuple:
    """``(used, {(n, rest monomial): (re, im)})``: p as Σ c·e^{i n·θ}·(monomial in the other generators).

    ``n`` runs over the basis angles ``used`` (those p has: a factor of one finger's minor uses
    its own few of a hand's angles).  A term's coefficients are real numbers times one phase,
    (−i)^(its total degree in the sines): real arithmetic, the phase applied once.
    """
    k = len(ctx.pairs)
    top = list(map(max, zip(*p.itermonoms()))) if p else [0] * (2 * k)      # each generator's top exponent, in C
    used = [j for j in range(k) if top[j] or top[k + j]]
    harm = _Harmonics()
    parts = ({}, {})                                   # real and imaginary parts
    for monom, coeff in p.iterterms():
        sines = sum(monom[j] for j in used)
        spectrum = {(): -coeff if sines % 4 in (1, 2) else coeff}     # (−i)^sines is 1, −i, −1 or i
        for j in used:
            h = harm(monom[j], monom[k + j])
            spectrum = {n + (m,): c * d for n, c in spectrum.items() for m, d in h.items()}
        rest, part = monom[2 * k:], parts[sines % 2]
        for n, c in spectrum.items():
            key = (n, rest)
            part[key] = part.get(key, 0) + c
    re, im = parts
    zero = sp.QQ(0)
    out = {key: (v, im.get(key, zero)) for key, v in re.items()}
    out.update((key, (zero, v)) for key, v in im.items() if key not in re)
    return used, {key: v for key, v in out.items() if v[0] or v[1]}


def _positive(n) -> bool:
    """Which of the angles n·θ and −n·θ is written: more + than − coefficients, else the first one +."""
    plus, minus = sum(x > 0 for x in n), sum(x < 0 for x in n)
    return plus > minus if plus != minus else next((x > 0 for x in n if x), True)


def _to_sum_of_angles(p, ctx: TrigContext, fourier=None) -> sp.Expr:
    """The unique Σ A_n cos(n·θ) + B_n sin(n·θ) form of a reduced ring element (``fourier``: its
    :func:`_fourier`, when already at hand)."""
    k = len(ctx.pairs)
    if not k:
        return ctx.to_expr(p)
    groups = {}
    used, spectrum = fourier or _fourier(p, ctx)
    for (n, rest), (re, im) in spectrum.items():
        if not _positive(n):
            continue
        cos_t, sin_t = groups.setdefault(n, ([], []))
        scale = 1 if not any(n) else 2
        if re:
            cos_t.append((rest, scale * re))
        if im:
            sin_t.append((rest, -scale * im))
    terms = []
    for n in sorted(groups, key=lambda n: (sum(map(abs, n)), [-x for x in n])):
        cos_c, sin_c = (ctx.rest_to_expr(t) for t in groups[n])       # its constants as cosforms shows them
        if not any(n):
            terms.append(cos_c)
            continue
        angle = sp.Add(*[c * ctx.angles[j] for c, j in zip(n, used) if c])
        terms.append(_coefficient(cos_c) * sp.cos(angle) + _coefficient(sin_c) * sp.sin(angle))
    return sp.Add(*terms)


#: ring elements with more terms than this are shown over the basis as they are (the transform would cost more)
MAX_TERMS = 64


def shown(p, ctx: TrigContext) -> sp.Expr:
    """A reduced ring element as an expression: over the basis angles, or in sums of angles when shorter.

    Over a basis of compound angles (θ2 and θ2 + θ3, :mod:`.angles`) an old angle is a difference:
    ``sin θ3`` is ``sin(θ2 + θ3) cos θ2 − cos(θ2 + θ3) sin θ2``, which the sum-of-angles form (unique)
    writes back as ``sin θ3``.  Over the arguments' own angles the basis form is returned.
    """
    if not ctx.compound or len(p) > MAX_TERMS:
        return ctx.to_expr(p)
    # the sum-of-angles form has a cosine and a sine term per harmonic n > 0 (per monomial of the rest):
    # built only when it has fewer terms than the polynomial
    fourier = _fourier(p, ctx)
    terms = sum((re != 0) + (im != 0) if any(n) else 1 for (n, _), (re, im) in fourier[1].items() if _positive(n))
    return _to_sum_of_angles(p, ctx, fourier) if terms < len(p) else ctx.to_expr(p)


def _coefficient(c):
    """A coefficient polynomial, factored when that is shorter."""
    if not c.free_symbols or c.is_Mul or c.is_Symbol:
        return c
    f = sp.factor_terms(c)
    return f if sp.count_ops(f) < sp.count_ops(c) else c


def sum_of_angles(expr) -> sp.Expr:
    """``expr`` (a trigonometric polynomial) written uniquely as Σ A_n cos(n·θ) + B_n sin(n·θ)."""
    expr = scalar(expr, "expr")               # never parsed: strict sympify reads a tuple's strings
    if not expr.has(sp.sin, sp.cos):
        return expr
    ctx, [(num, den)] = from_exprs([expr])
    if den != ctx.ring().one:
        return expr
    return _to_sum_of_angles(num, ctx)


def _forms(p, ctx: TrigContext) -> list:
    """Equal forms of a ring element: plain polynomial, sum of angles, factored (each factor as the shorter)."""
    plain, angles = ctx.to_expr(p), _to_sum_of_angles(p, ctx)
    coeff, factors = trig_factors(p, ctx)
    if len(factors) > 1 or (factors and factors[0][1] > 1) or (factors and coeff != 1):
        shown, sign = [], 1
        for f, e in factors:
            a, b = ctx.to_expr(f), _to_sum_of_angles(f, ctx)
            g = a if sp.count_ops(a) <= sp.count_ops(b) else b
            if minus_sign(g):                                # −(−cos q2 − cos(q2 + q3)) reads as (cos q2 + …)
                g, sign = -g, sign * (-1) ** e
            shown.append(g ** e)
        return [plain, angles, sp.Mul(sign * ctx.ring().domain.to_sympy(coeff), *shown)]
    return [plain, angles]


def readable(expr) -> sp.Expr:
    """The shortest of ``expr``'s exact forms: as given, as a polynomial, in sums of angles, factored.

    Expressions without sin/cos are expanded when that is shorter; expressions
    outside the exact ring, or larger than ``MAX_OPS`` operations (a long basis
    entry is named, not expanded) come back unchanged.
    """
    expr = scalar(expr, "expr")               # never parsed: strict sympify reads a tuple's strings
    if expr.is_Atom or sp.count_ops(expr) > MAX_OPS:
        return expr
    if not expr.has(sp.sin, sp.cos):           # lengths and constants: expanded when that is shorter
        expanded = sp.expand(expr)              # (1/4 + √3(2 − √3/2)/2 is √3 − 1/2)
        return expanded if sp.count_ops(expanded) < sp.count_ops(expr) else expr
    try:
        ctx, [(num, den)] = from_exprs([expr])
    except (NotConvertible, ValueError):
        return expr
    if den != ctx.ring().one or not num:
        return expr if den != ctx.ring().one else sp.Integer(0)
    best = expr
    for form in _forms(num, ctx):
        if sp.count_ops(form) < sp.count_ops(best):
            best = form
    return best


def readable_matrix(M) -> sp.Matrix:
    """:func:`readable` entry by entry (entries without sin/cos untouched)."""
    return sp.Matrix(M.rows, M.cols, [readable(e) for e in M]) if M.has(sp.sin, sp.cos) else sp.Matrix(M)


def minus_sign(g) -> bool:
    """SymPy's ``g.could_extract_minus_sign()``, its tie-break for a sum decided without most of its work.

    A sum with as many negative terms as positive ones is negative, for SymPy, when its sort key is
    below that of its negation −g.  Those keys list the terms as ``as_ordered_terms`` orders them, so
    they first differ at the first terms: g's first term t against −g's first term.  That order puts
    first the term with the lexicographically largest monomial in the non-numeric factors and breaks a
    tie of monomials by the term's coefficient as a complex number (its numeric factors, such as
    cos(π/10)³, evaluated).  When no two terms share a monomial, −g's first term is −t, whose key
    differs from t's only in its rational coefficient: g is negative when t's coefficient is.  Else the
    coefficients are evaluated as SymPy evaluates them (each numeric factor once, remembered) to find
    both first terms, and their own sort keys are compared.  SymPy's sort keys of whole sums evaluated
    every numeric factor of every term anew, for each sum: at twenty fingers a quarter of showing a
    basis.  Left to SymPy: a two-term sum it orders specially (1 − x), a non-commutative factor, or two
    terms whose coefficients evaluate to the same number.
    """
    if not g.is_Add:
        return g.could_extract_minus_sign()
    terms = g.args
    negative = sum(1 for t in terms if _negative(t))
    if 2 * negative != len(terms):
        return 2 * negative > len(terms)
    if len(terms) == 2 and any(isinstance(t, (sp.Number, sp.NumberSymbol)) for t in terms):
        return g.could_extract_minus_sign()
    monomials = []
    for t in terms:
        powers = {}
        for f in sp.Mul.make_args(t.as_coeff_Mul()[1]):
            if not f.is_number:
                if not f.is_commutative:
                    return g.could_extract_minus_sign()
                base, e = decompose_power(f)
                powers[base] = e
        monomials.append(powers)
    gens = sorted({b for m in monomials for b in m}, key=sp.default_sort_key)
    keys = [tuple(-m.get(b, 0) for b in gens) for m in monomials]
    if len(set(keys)) == len(keys):
        first = min(range(len(terms)), key=keys.__getitem__)
        return bool(terms[first].as_coeff_Mul()[0] < 0)
    values = [_coefficient_value(t) for t in terms]
    if None in values or len({(k, v) for k, v in zip(keys, values)}) < len(keys):
        return g.could_extract_minus_sign()

    def order(sign):                          # SymPy's key of a term of sign·g: (−monomial, (), coefficient)
        return lambda i: (keys[i], (), ((bool(sign * values[i].imag), sign * values[i].imag),
                                        (sign * values[i].real, sign * values[i].imag)))
    i = min(range(len(terms)), key=order(1))
    j = min(range(len(terms)), key=order(-1))
    if i == j:
        return bool(terms[i].as_coeff_Mul()[0] < 0)
    return terms[i].sort_key() < (-terms[j]).sort_key()


def _negative(t) -> bool:
    """``t.could_extract_minus_sign()`` for a term of a sum: a product's sign is its rational coefficient's (a
    product with a number first and not equal to its negation, which only zero or an infinity is), a rational's
    its own; SymPy's test builds −t for each."""
    if t.is_Mul:
        c = t.args[0]
        if c.is_Rational:
            return c.p < 0
        if not c.is_Number:
            return False
    elif t.is_Rational:
        return t.p < 0
    return t.could_extract_minus_sign()


#: numeric factors of shown terms and their values as complex numbers, as SymPy's ``as_terms`` finds them
_NUMBER_VALUES: dict = {}


def _coefficient_value(t):
    """The coefficient of term t as SymPy's ``as_terms`` evaluates it (None where it could not)."""
    c, rest = t.as_coeff_Mul()
    # an integer a double holds is itself (SymPy's evalf route takes 20 µs); any other number is evaluated as
    # SymPy evaluates it, which for a fraction is not always the correctly rounded quotient
    value = complex(c.p) if c.is_Integer and abs(c.p) <= 1 << 53 else complex(c)
    for f in sp.Mul.make_args(rest) if rest is not sp.S.One else ():
        if f.is_number:
            v = _NUMBER_VALUES.get(f)
            if v is None:
                try:
                    v = _NUMBER_VALUES[f] = complex(f)
                except (TypeError, ValueError):
                    return None
            value *= v
    return value
