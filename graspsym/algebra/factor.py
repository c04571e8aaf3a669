"""gcd and factoring in small subrings, and the content of vectors.

SymPy's multivariate algorithms (gcd, factor, solve) work on dense recursive
representations whose cost grows with every generator of the ring, used or
not; a grasp's ring has dozens of generators, one element a handful.  So each
operation maps its operands to the ring of the variables they use
(:func:`subring`), works there (over ZZ where possible, which has the fast
heuristic gcd) and maps back.
"""
from __future__ import annotations

import sympy as sp
from sympy.polys.polyerrors import DomainError
from sympy.polys.rings import PolyRing

from . import flintring

__all__ = ["subring", "to_subring", "from_subring", "gcd", "exquo", "factor", "factor_in", "trig_factors", "trig_factors_in",
           "content_free", "cancel", "content_free_in", "cancel_in", "RingArith"]

_SUBRINGS: dict = {}


def subring(polys, P, domain=None) -> tuple:
    """``(S, idx)``: the ring on the generators ``idx`` of P that ``polys`` actually use."""
    idx = sorted(flintring.used_generators(polys)) or [0]
    syms = tuple(P.symbols[i] for i in idx)
    dom = domain or P.domain
    key = (syms, dom)
    if key not in _SUBRINGS:
        _SUBRINGS[key] = PolyRing(syms, dom, P.order)
    return _SUBRINGS[key], idx


def to_subring(p, idx, S, coeff=None):
    """Map p to the subring S on generators ``idx``; coefficients pass unchanged unless ``coeff`` maps them."""
    if coeff is None:
        return S.dtype({tuple(m[i] for i in idx): c for m, c in p.iterterms()})
    return S.dtype({tuple(m[i] for i in idx): coeff(c) for m, c in p.iterterms()})


def from_subring(p, idx, P, coeff=None):
    """Inverse of :func:`to_subring`: back to the full ring P."""
    n = P.ngens
    out = {}
    for m, c in p.iterterms():
        full = [0] * n
        for i, e in zip(idx, m):
            full[i] = e
        out[tuple(full)] = c if coeff is None else coeff(c)
    return P.dtype(out)


def _zz_coeff(c):
    return sp.ZZ.convert_from(c, sp.QQ)


def _qq_coeff(c):
    return sp.QQ.convert_from(c, sp.ZZ)


def gcd(a, b):
    """gcd of two ring elements, computed in the small ring of the variables they use.

    Over QQ the multivariate gcd runs a slow pseudo-remainder sequence; over ZZ
    with only the variables present it uses the fast heuristic gcd.
    """
    P = a.ring
    if not a or not b:
        return b if not a else a
    if a.is_ground or b.is_ground:
        return P.one
    if P.domain == sp.QQ and flintring.enabled():
        return flintring.FlintRing.of(P).gcd(a, b)
    if P.domain == sp.QQ:
        S, idx = subring((a, b), P, sp.ZZ)
        a, b = a.clear_denoms()[1], b.clear_denoms()[1]
        g = to_subring(a, idx, S, _zz_coeff).gcd(to_subring(b, idx, S, _zz_coeff))
        return from_subring(g, idx, P, _qq_coeff)
    S, idx = subring((a, b), P)
    g = to_subring(a, idx, S).gcd(to_subring(b, idx, S))
    return from_subring(g, idx, P).monic()


def _full_factor(p):
    """``p.factor_list()`` computed in the small ZZ ring of the variables p uses."""
    P = p.ring
    S, idx = subring((p,), P, sp.ZZ)
    den, pz = p.clear_denoms()
    coeff, factors = to_subring(pz, idx, S, _zz_coeff).factor_list()
    return (sp.QQ(coeff) / den, [(from_subring(f, idx, P, _qq_coeff), e) for f, e in factors])


def exquo(a, b):
    """a / b for ring elements when b divides a (FLINT's exact division when it is on)."""
    P = a.ring
    if P.domain == sp.QQ and flintring.enabled():
        return flintring.FlintRing.of(P).exquo(a, b)
    return a.exquo(b)


def _split_linear(f, lin):
    """``f = a·x + b`` for the generator ``x`` of index ``lin`` (f has degree 1 in x): ``(a, b)``."""
    P = f.ring
    a, b = {}, {}
    for m, c in f.iterterms():
        if m[lin]:
            a[m[:lin] + (0,) + m[lin + 1:]] = c
        else:
            b[m] = c
    return P.dtype(a), P.dtype(b)


def factor(p) -> tuple:
    """Irreducible factorisation ``(coeff, [(factor, multiplicity), ...])`` of a ring element.

    After reduction modulo ``s² + c² − 1`` every ``s`` has degree ≤ 1, and so do
    lengths, positions and the object twist: most entries are linear in some
    variable x.  Then ``p = a·x + b``, and ``p / gcd(a, b)`` is irreducible
    (a factor free of x would divide a and b), so one cheap gcd splits off an
    irreducible factor; only polynomials of degree ≥ 2 in every variable go to
    SymPy's full factoriser.  The result is the same factorisation (unique up
    to sign, normalised to positive leading coefficients), found much faster.
    """
    P = p.ring
    if not p or p.is_ground:
        return (p.LC if p else P.domain.zero), []
    if P.domain not in (sp.QQ, sp.ZZ):
        return p.factor_list()
    if P.domain == sp.QQ and flintring.enabled():           # in FLINT, normalised alike
        F = flintring.FlintRing.of(P).used_by([p])
        coeff, fs = factor_in(F, F.to(p))
        return coeff, sorted([(F.back(g), e) for g, e in fs], key=lambda t: (len(t[0]), t[0].sort_key()))
    coeff, q = p.primitive()
    found = {}

    def add(f, e=1):
        nonlocal coeff
        if f.LC < 0:
            f = -f
            coeff = coeff * (-1) ** e
        found[f] = found.get(f, 0) + e

    monoms = list(q.itermonoms())
    low = [min(m[i] for m in monoms) for i in range(P.ngens)]
    if any(low):                       # monomial content: powers of single generators
        for i, e in enumerate(low):
            if e:
                add(P.gens[i], e)
        q = P.dtype({tuple(a - b for a, b in zip(m, low)): c for m, c in q.iterterms()})
    stack = [q]
    while stack:
        f = stack.pop()
        if f.is_ground:
            coeff = coeff * f.LC
            continue
        lin = next((i for i, d in enumerate(f.degrees()) if d == 1), None)
        if lin is None:
            c, fs = _full_factor(f)
            coeff = coeff * c
            for g, e in fs:
                add(g, e)
            continue
        g = gcd(*_split_linear(f, lin))
        if g.is_ground:
            add(f)
        else:
            add(exquo(f, g))
            stack.append(g)
    return coeff, sorted(found.items(), key=lambda t: (len(t[0]), t[0].sort_key()))


def factor_in(F, f) -> tuple:
    """``F.factor_in(f)`` (f in a FLINT ring F: ``(coeff, [(factor, multiplicity)])``, factors primitive with a
    positive leading coefficient), split as :func:`factor` splits: while f is linear in a generator x,
    ``f = a·x + b`` and ``f / gcd(a, b)`` is irreducible (primitive of degree 1 in x), the gcd free of x goes
    on; only what is linear in no generator goes to FLINT's factoriser.  The same factors (unique, and
    normalised alike), without factoring the large ones: a reduced entry is linear in every sine, and a
    kernel entry of a twisted chain, hundreds of terms, is mostly irreducible (a gcd proves it in a tenth
    of FLINT's factoring time)."""
    found, rest = [], f
    while not rest.is_constant():
        x = next((i for i, d in enumerate(rest.degrees()) if d == 1), None)
        if x is None:
            break
        a = rest.derivative(x)
        h = a.gcd(rest - a * F.ctx.gens()[x])
        found.append(rest / h)
        rest = h
    out = F.factor_in(rest)[1] if not rest.is_constant() else []
    out += [(F._primitive_in(g), 1) for g in found]
    # f = coeff·Π factors: the leading coefficients multiply (a monomial order is multiplicative)
    return F.P.domain.convert(f.leading_coefficient() / _lead(out)), out


def _lead(factors):
    """The product of the factors' leading coefficients (to their multiplicities)."""
    out = 1
    for g, e in factors:
        out = out * g.leading_coefficient() ** e
    return out


def _preference(factors, constant) -> tuple:
    """How a representative splits, smaller first: more non-constant factors (``constant(f)`` tells), then
    fewer terms in all of them (the rule :func:`trig_factors` and :func:`trig_factors_in` choose by)."""
    return (-sum(e for f, e in factors if not constant(f)), sum(len(f) for f, _ in factors))


def trig_factors(p, ctx) -> tuple:
    """Irreducible factors of ``p`` from whichever representative factors further.

    Modulo ``s² + c² − 1`` a trigonometric polynomial has several polynomial
    representatives; the sine-reduced normal form and its cosine-reduced twin
    are equal as functions but can split differently.  The one with more
    non-constant factors (then fewer terms) is kept: singular conditions read
    ``sin θ3 = 0`` rather than ``1 + cos θ3 = 0`` times a longer factor.
    ``ctx`` is p's :class:`~graspsym.algebra.trig.TrigContext` (trig builds on this module, not the reverse).
    """
    best = None
    for fold_cos in ((False, True) if ctx.pairs else (False,)):
        q = ctx.reduce(p, fold_cos=True) if fold_cos else p
        if fold_cos and q == p:                  # no c² to fold: the same polynomial, factored already
            break
        coeff, fs = factor(q)
        key = _preference(fs, lambda f: f.is_ground)
        if best is None or key < best[0]:
            best = (key, (coeff, fs))
    return best[1]


def trig_factors_in(F, f, ctx) -> tuple:
    """:func:`trig_factors` of an element held in FLINT, in FLINT: ``(coeff, ring, [(factor, multiplicity)])``.

    ``f`` is a normal form in F, a ring of ``ctx.arith`` (a kernel entry not yet converted,
    :class:`~graspsym.algebra.flintring.Pending`); the factors are FLINT elements of ``ring`` (the
    generators the chosen representative uses), normalised as :func:`factor` normalises, in no
    particular order.  The same factorisation as ``trig_factors`` of the converted element, without
    converting it, its folded twin or the factors of the representative not kept.
    """
    best = None
    for fold_cos in ((False, True) if ctx.pairs else (False,)):
        q = ctx.fold_cos_in(F, f) if fold_cos else f
        if fold_cos and q == f:
            break
        ring, g = F.cut_to_used(q)
        coeff, fs = factor_in(ring, g)
        key = _preference(fs, lambda h: h.is_constant())
        if best is None or key < best[0]:
            best = (key, (coeff, ring, fs))
    return best[1]


class RingArith:
    """A SymPy polynomial ring's own arithmetic, in the interface of ``TrigContext.arith()``: elements stay
    PolyElements; gcds and exact quotients as :func:`gcd` and :func:`exquo` give them."""

    def __init__(self, R):
        self.zero, self.one = R.zero, R.one

    @staticmethod
    def to(p):
        return p

    @staticmethod
    def back(p):
        return p

    @staticmethod
    def gcd_in(a, b):
        return gcd(a, b)

    @staticmethod
    def div_exact(a, b):
        return exquo(a, b)

    @staticmethod
    def scalar(q):
        """A rational of the ring's domain, as it is (PolyElements are multiplied by domain elements)."""
        return q

    @staticmethod
    def lead_negative(p) -> bool:
        return p.ring.domain in (sp.QQ, sp.ZZ) and p.LC < 0

    @staticmethod
    def is_constant(p) -> bool:
        return p.is_ground if hasattr(p, "is_ground") else True


def content_free(vec, R) -> list:
    """Divide a ring vector by the gcd of its entries and fix the sign (unchanged where no gcd is defined)."""
    try:
        return content_free_in(RingArith(R), vec)
    except (NotImplementedError, DomainError):
        return vec


def cancel(nums, den, R) -> tuple:
    """Divide ``nums`` and ``den`` by their common polynomial factor: ``(nums, den)``."""
    return cancel_in(RingArith(R), nums, den)


def content_free_in(F, vec) -> list:
    """A vector of elements of the arithmetic F (``TrigContext.arith``, :class:`RingArith`) divided by the gcd
    of its entries, the first non-zero entry's leading coefficient made positive; in F."""
    g = None
    for p in vec:
        if p:
            g = p if g is None else F.gcd_in(g, p)
    if g is None or F.is_constant(g):
        return vec
    out = [F.div_exact(p, g) if p else p for p in vec]
    lead = next((p for p in out if p), None)
    return [-p for p in out] if lead is not None and F.lead_negative(lead) else out


def cancel_in(F, nums, den) -> tuple:
    """``nums`` and ``den`` (elements of the arithmetic F) divided by their common factor, in F."""
    g = den
    for p in nums:
        if F.is_constant(g):
            break
        if p:
            g = F.gcd_in(g, p)
    if F.is_constant(g):
        return nums, den
    return [F.div_exact(p, g) if p else p for p in nums], F.div_exact(den, g)
