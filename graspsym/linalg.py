"""Exact rank and nullspace of symbolic matrices, without ``simplify``.

SymPy's ``Matrix.rank``/``nullspace`` decide pivots with heuristic zero tests
and can take ``sin(q)**2 + cos(q)**2 - 1`` for a pivot.  Here every entry is
mapped into an explicit polynomial ring (``s = sin q``, ``c = cos q`` as
variables, square roots of primes as variables, see :mod:`graspsym.exact`)
and:

* the rank is read at random points of the circles ``s, c = 2t/(1+t²),
  (1−t²)/(1+t²)`` over GF(P), P a 61-bit prime (an exact rational point when
  a radicand is not a square mod P): a non-vanishing minor there is not in the
  ideal of the circle relations, which proves the generic rank from below;
* the nullspace is solved fraction-free on the pivot block (Cramer for small
  blocks, elimination in the subring of the variables used otherwise),
  reduced modulo ``s² + c² − 1`` and verified: the pivot rows vanish by the
  adjugate identity, every dependent row is reduced exactly to zero (this
  proves the rank from above), and all rows are spot-checked modulo P;
* for a block-angular matrix (a grasp, finger by finger: ``blocks=``) each
  block is solved on its own and the leftover rows form a small coupling
  system on the shared columns (the object twist).  When its rows belong to
  different fingers, its minors are kept unexpanded as sums of products of
  the rows' small polynomials (``_Expr``), which is what keeps a three-finger
  soft-contact grasp at a fraction of a second instead of minutes;
* entries are shown factored: after reduction every ``s`` has degree ≤ 1, so
  ``p = a·x + b`` splits off ``p / gcd(a, b)`` irreducibly with one gcd.

The symbols of a matrix are treated as independent (joint angles, lengths);
the generic rank holds away from the singular set that ``nullspace`` reports.

>>> import sympy as sp
>>> q = sp.Symbol('q')
>>> M = sp.Matrix([[sp.sin(q)**2 + sp.cos(q)**2 - 1, 0], [0, 1]])
>>> rank(M)
1
>>> res = nullspace(M); res.basis
[Matrix([
[1],
[0]])]
"""
from __future__ import annotations

import random
from dataclasses import dataclass, field

import sympy as sp
from sympy.polys.matrices import DomainMatrix

from .exact import TrigContext

__all__ = ["rank", "nullspace", "Nullspace", "PolyMatrix", "numeric_rank", "has_floats"]


def has_floats(M) -> bool:
    return any(e.has(sp.Float) for e in M)


class PolyMatrix:
    """A matrix whose entries live in the ring of a :class:`TrigContext`.

    Rows are scaled by the lcm of their denominators (which does not change
    the nullspace); ``row_denominators`` keeps those factors.
    """

    def __init__(self, M: sp.Matrix, ctx: TrigContext | None = None):
        M = sp.Matrix(M)
        self.shape = M.shape
        self.ctx = ctx or TrigContext.from_exprs(list(M))
        self.ring = self.ctx.ring()
        R = self.ring
        if ctx is None and len(self.ctx.polys) == M.rows * M.cols:      # converted directly, no fractions
            self.rows = [self.ctx.polys[i * M.cols:(i + 1) * M.cols] for i in range(M.rows)]
            self.row_denominators = [sp.Integer(1)] * M.rows
            return
        rows, self.row_denominators = [], []
        conv = self.ctx.converted if (ctx is None and len(self.ctx.converted) == M.rows * M.cols) else \
            [self.ctx.to_poly_expr(e) for e in M]
        for i in range(M.rows):
            nums, dens = [], []
            for j in range(M.cols):
                e = conv[i * M.cols + j]
                if any(p.exp.is_negative for p in e.atoms(sp.Pow)):
                    num, den = sp.fraction(sp.together(e))
                else:
                    num, den = e, sp.Integer(1)
                nums.append(num)
                dens.append(den)
            lcm = sp.lcm_list(dens) if any(d != 1 for d in dens) else sp.Integer(1)
            self.row_denominators.append(lcm)
            row = []
            for j, (num, den) in enumerate(zip(nums, dens)):
                factor = sp.cancel(lcm / den) if lcm != 1 else 1
                try:
                    p = R.from_sympy(num * factor if factor != 1 else num)
                except (sp.CoercionFailed, ValueError, sp.polys.polyerrors.GeneratorsError) as exc:
                    raise ValueError(
                        f"M[{i}, {j}]: expected a polynomial (or ratio of polynomials) in sin/cos of the "
                        "symbols, the symbols and square roots of integers, which graspsym handles "
                        f"exactly; got {M[i, j]}. Nested radicals such as cos(2*pi/5) are not supported: "
                        "use geometry with rational sines and cosines (e.g. 3/5, 4/5) or a symbol") from exc
                row.append(self.ctx.reduce(p))
            rows.append(row)
        self.rows = rows

    @classmethod
    def from_rows(cls, rows, ctx: TrigContext) -> "PolyMatrix":
        """Wrap ring-element rows (already reduced) sharing ``ctx``."""
        pm = cls.__new__(cls)
        pm.ctx, pm.ring = ctx, ctx.ring()
        pm.rows = [list(r) for r in rows]
        pm.shape = (len(pm.rows), len(pm.rows[0]) if pm.rows else 0)
        pm.row_denominators = [sp.Integer(1)] * len(pm.rows)
        return pm

    def at(self, point: dict):
        """The matrix at an exact point, over QQ (or QQ<sqrt n, ...> when there are radicals)."""
        gens = self.ctx.gens
        if not gens:
            return DomainMatrix([list(row) for row in self.rows], self.shape, sp.QQ)
        # term by term with cached powers: much faster than PolyElement.__call__, which
        # substitutes one generator at a time through intermediate polynomials
        K = sp.QQ.algebraic_field(*self.ctx.algebraics) if self.ctx.radicals else sp.QQ
        vals = [K.from_sympy(sp.sympify(point[g])) for g in gens]
        cache = {}

        def power(i, e):
            if (i, e) not in cache:
                cache[(i, e)] = vals[i] ** e
            return cache[(i, e)]

        data = []
        for row in self.rows:
            out = []
            for p in row:
                acc = K.zero
                for monom, coeff in p.iterterms():
                    term = K.convert_from(coeff, sp.QQ)
                    for i, e in enumerate(monom):
                        if e:
                            term = term * power(i, e)
                    acc += term
                out.append(acc)
            data.append(out)
        return DomainMatrix(data, self.shape, K)

    def to_sympy(self, p) -> sp.Expr:
        return self.ctx.to_expr(p) if self.ctx.gens else self.ring.to_sympy(p)


def _pivots_at(pm: PolyMatrix, point: dict):
    Mp = pm.at(point)
    _, col_piv = Mp.rref()
    _, row_piv = Mp.transpose().rref()
    return list(col_piv), list(row_piv)


_PRIMES = (2**61 - 1, 2**59 - 55, 2**57 - 13, 2**55 - 55, 2**53 - 111, 2**51 - 129)


def _independent(vectors, P):
    """Indices of the first maximal linearly independent subset of ``vectors`` over GF(P)."""
    basis = {}                      # pivot position -> reduced vector with 1 there
    chosen = []
    for k, v in enumerate(vectors):
        v = list(v)
        for j, b in basis.items():
            if v[j]:
                f = v[j]
                v = [(x - f * y) % P for x, y in zip(v, b)]
        lead = next((j for j, x in enumerate(v) if x), None)
        if lead is None:
            continue
        inv = pow(v[lead], -1, P)
        basis[lead] = [x * inv % P for x in v]
        chosen.append(k)
    return chosen


def _modular_roots(ctx, P: int):
    """Square roots modulo P of the context's radicands (distinct primes), or None if one has none.

    The square roots of distinct primes are independent over QQ, so any choice
    of signs is an embedding of QQ(√p₁, …) and maps to GF(P) when each p is a
    square there.
    """
    from sympy.ntheory import sqrt_mod
    roots = []
    for _, _, n in ctx.radicals:
        if pow(int(n) % P, (P - 1) // 2, P) != 1:
            return None
        roots.append(int(sqrt_mod(int(n), P)))
    return roots


class _ModPoint:
    """A random point of the circles over GF(P): ``s, c = 2t/(1+t²), (1−t²)/(1+t²)``, others random.

    ``value(p)`` evaluates a ring element there (coefficients and powers cached).
    A polynomial that is non-zero at such a point is not in the ideal of the
    circle relations (dividing by the monic ``s² + c² − 1`` keeps P-integral
    coefficients), so it does not vanish identically.
    """

    def __init__(self, ctx, rng: random.Random, P: int, roots=()):
        self.P = P
        vals = []
        for _ in ctx.pairs:
            while True:
                t = rng.randrange(1, P)
                d = (1 + t * t) % P
                if d:
                    break
            inv = pow(d, -1, P)
            vals.append((2 * t * inv % P, (1 - t * t) * inv % P))
        point = ([v[0] for v in vals] + [v[1] for v in vals] + [rng.randrange(1, P) for _ in ctx.others]
                 + list(roots))
        self.powers = [[1, v] for v in point]
        self.coeffs = {}

    def value(self, poly) -> int:
        P, coeffs, powers = self.P, self.coeffs, self.powers
        acc = 0
        for monom, coeff in poly.iterterms():
            if coeff not in coeffs:
                num, den = int(coeff.numerator), int(coeff.denominator)
                coeffs[coeff] = num * pow(den, -1, P) % P
            term = coeffs[coeff]
            for i, e in enumerate(monom):
                if e:
                    pw = powers[i]
                    while len(pw) <= e:
                        pw.append(pw[-1] * pw[1] % P)
                    term = term * pw[e]
            acc = (acc + term) % P
        return acc


def _mod_point(ctx, rng: random.Random, trial: int):
    """A :class:`_ModPoint` for trial number ``trial``, or None when radicals rule out GF(P)."""
    P = _PRIMES[trial % len(_PRIMES)]
    roots = _modular_roots(ctx, P)
    return None if roots is None else _ModPoint(ctx, rng, P, roots)


def _rows_at(pm: PolyMatrix, point: _ModPoint):
    """The matrix's entries at ``point``, as residues modulo point.P."""
    return [[point.value(p) if p else 0 for p in row] for row in pm.rows]


def _pivots_mod(pm: PolyMatrix, point: _ModPoint):
    """Pivot columns and rows of ``pm`` at a point over GF(P) (see :class:`_ModPoint`).

    A minor non-zero there does not vanish identically: the rank found is a
    proven lower bound for the generic rank, as with a rational point, at a
    fraction of the cost (machine-size integers instead of growing rationals).
    """
    M = _rows_at(pm, point)
    rows = _independent(M, point.P)
    cols = _independent([list(col) for col in zip(*M)], point.P) if M else []
    return cols, rows


def rank(M, trials: int = 3, seed: int = 0) -> int:
    """Generic rank of ``M`` (exact input).

    The maximum rank over ``trials`` random points of the trigonometric circles
    over GF(P) (exact rational points when a square root has no image mod P);
    it stops early at full rank.  A non-vanishing minor proves the generic
    rank from below; :func:`nullspace` proves it from above.  Float entries
    are refused: use :func:`numeric_rank`.
    """
    M = sp.Matrix(M)
    if has_floats(M):
        raise TypeError("M: expected exact entries (integers, rationals, symbols, sqrt, sin/cos); "
                        "got floating-point numbers: use numeric_rank(M, rtol=...) for measured data")
    pm = PolyMatrix(M)
    return _generic_rank(pm, trials, seed)[0]


def _generic_rank(pm: PolyMatrix, trials: int, seed: int):
    full = min(pm.shape)
    if not pm.ctx.gens:
        cols, rows = _pivots_at(pm, {})
        return len(cols), cols, rows
    rng = random.Random(seed)
    best = (-1, None, None)
    for trial in range(max(1, trials)):
        point = _mod_point(pm.ctx, rng, seed + trial)
        if point is not None:
            cols, rows = _pivots_mod(pm, point)
        else:
            cols, rows = _pivots_at(pm, pm.ctx.random_point(rng))
        if len(cols) > best[0]:
            best = (len(cols), cols, rows)
        if best[0] == full:
            break
    return best


@dataclass
class Nullspace:
    """A verified nullspace basis.

    Attributes
    ----------
    basis : list of n x 1 sympy.Matrix
        Columns spanning N(M) generically; entries polynomial in sin/cos and the
        symbols, factored.
    rank : int
        Generic rank; ``len(basis) == ncols - rank``.
    pivot_rows, pivot_cols : lists
        The non-singular block used; its determinant is ``pivot_minor``.
    pivot_minor : sympy expression
        Factored determinant (up to a constant) of the pivot block: the rank
        can drop only where it vanishes (necessary, not sufficient).  For a
        block-angular solve, the product of every block's and the coupling
        system's minors.
    minor_factors : list of (expression, multiplicity)
        The irreducible factors of ``pivot_minor`` (constants dropped).
    verified : str
        How ``M * basis == 0`` was checked.
    """

    basis: list
    rank: int
    ncols: int
    pivot_rows: list
    pivot_cols: list
    pivot_minor: sp.Expr
    row_denominators: list = field(default_factory=list)
    verified: str = ""
    minor_factors: list = field(default_factory=list)

    @property
    def nullity(self) -> int:
        return self.ncols - self.rank

    def matrix(self) -> sp.Matrix:
        """The basis as the columns of one n x nullity matrix."""
        return sp.Matrix.hstack(*self.basis) if self.basis else sp.zeros(self.ncols, 0)


def _content_free(vec, R):
    """Divide a ring vector by the gcd of its entries and fix the sign."""
    g = R.zero
    for p in vec:
        if p != R.zero:
            try:
                g = p if g == R.zero else _gcd(g, p)
            except (NotImplementedError, sp.polys.polyerrors.DomainError):
                return vec
    if g == R.zero or g.is_ground:
        return vec
    out = [R.exquo(p, g) if p != R.zero else p for p in vec]
    lead = next((p for p in out if p != R.zero), None)
    if lead is not None and R.domain in (sp.QQ, sp.ZZ) and lead.LC < 0:
        out = [-p for p in out]
    return out


_SUBRINGS: dict = {}


def _subring(polys, P, domain=None):
    """The small ring on the generators of P that ``polys`` actually use: (S, idx).

    SymPy's multivariate algorithms (gcd, factor, solve) work on dense
    recursive representations whose cost grows with every generator of the
    ring, used or not; a grasp's ring has dozens, one element a handful.
    """
    from sympy.polys.rings import PolyRing
    used = set()
    for p in polys:
        for m in p.itermonoms():
            used.update(i for i, e in enumerate(m) if e)
    idx = sorted(used) or [0]
    syms = tuple(P.symbols[i] for i in idx)
    dom = domain or P.domain
    key = (syms, dom)
    if key not in _SUBRINGS:
        _SUBRINGS[key] = PolyRing(syms, dom, P.order)
    return _SUBRINGS[key], idx


def _zz_coeff(c):
    return sp.ZZ.convert_from(c, sp.QQ)


def _qq_coeff(c):
    return sp.QQ.convert_from(c, sp.ZZ)


def _gcd(a, b):
    """gcd of two ring elements, computed in the small ring of the variables they use.

    Over QQ the multivariate gcd runs a slow pseudo-remainder sequence; over ZZ
    with only the variables present it uses the fast heuristic gcd.
    """
    P = a.ring
    if not a or not b:
        return b if not a else a
    if a.is_ground or b.is_ground:
        return P.one
    if P.domain == sp.QQ:
        S, idx = _subring((a, b), P, sp.ZZ)
        a, b = a.clear_denoms()[1], b.clear_denoms()[1]
        g = _to_subring(a, idx, S, _zz_coeff).gcd(_to_subring(b, idx, S, _zz_coeff))
        return _from_subring(g, idx, P, _qq_coeff)
    S, idx = _subring((a, b), P)
    g = _to_subring(a, idx, S).gcd(_to_subring(b, idx, S))
    return _from_subring(g, idx, P).monic()


def _factor(p):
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
    if any(low):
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
        degs = f.degrees()
        lin = next((i for i, d in enumerate(degs) if d == 1), None)
        if lin is None:
            c, fs = _full_factor(f)
            coeff = coeff * c
            for g, e in fs:
                add(g, e)
            continue
        a, b = {}, {}
        for m, c in f.iterterms():
            if m[lin]:
                a[m[:lin] + (0,) + m[lin + 1:]] = c
            else:
                b[m] = c
        a, b = P.dtype(a), P.dtype(b)
        g = _gcd(a, b)
        if g.is_ground:
            add(f)
        else:
            add(f.exquo(g))
            stack.append(g)
    return coeff, sorted(found.items(), key=lambda t: (len(t[0]), t[0].sort_key()))


def _trig_factors(p, ctx):
    """Irreducible factors of ``p`` from whichever representative factors further.

    Modulo ``s² + c² − 1`` a trigonometric polynomial has several polynomial
    representatives; the sine-reduced normal form and its cosine-reduced twin
    are equal as functions but can split differently.  The one with more
    non-constant factors (then fewer terms) is kept: singular conditions read
    ``sin θ3 = 0`` rather than ``1 + cos θ3 = 0`` times a longer factor.
    """
    best = None
    for fold_cos in ((False, True) if ctx.pairs else (False,)):
        q = ctx.reduce(p, fold_cos=True) if fold_cos else p
        coeff, fs = _factor(q)
        key = (-sum(e for f, e in fs if not f.is_ground), sum(len(f) for f, _ in fs))
        if best is None or key < best[0]:
            best = (key, (coeff, fs))
    return best[1]


def _full_factor(p):
    """``p.factor_list()`` computed in the small ZZ ring of the variables p uses."""
    P = p.ring
    S, idx = _subring((p,), P, sp.ZZ)
    den, pz = p.clear_denoms()
    coeff, factors = _to_subring(pz, idx, S, _zz_coeff).factor_list()
    return (sp.QQ(coeff) / den, [(_from_subring(f, idx, P, _qq_coeff), e) for f, e in factors])


class _TooBig(Exception):
    """An expanded minor passed EXPAND_LIMIT terms: switch to unexpanded minors."""


#: an expanded minor with more terms than this is not worth expanding (factoring, showing and
#: compiling it cost more than keeping it as a sum of products of the entries)
EXPAND_LIMIT = 400


def _det(M, R, limit=None):
    """Determinant in R by Laplace expansion over column subsets (no division; exact in any ring).

    The expansion tree of :func:`_expr_det`, evaluated: each minor of a row
    suffix is computed once, about r·2^r products, which beats fraction-free
    elimination's exact divisions of large multivariate polynomials on the
    small pivot blocks of a grasp (r ≤ 7).  Past ``limit`` terms in any minor
    it raises _TooBig.
    """
    tree = _expr_det(M)
    return tree.to_ring(R, limit=limit) if isinstance(tree, _Expr) else R(tree)


CRAMER_MAX = 7


def _cramer_solve(A_rows, B_rows, R, limit=None):
    """A X = den B by Cramer's rule: den = det A, X[:, k]_i = det(A with column i := B[:, k])."""
    den = _det(A_rows, R, limit)
    r = len(A_rows)
    X = [[R.zero] * len(B_rows[0]) for _ in range(r)]
    for k in range(len(B_rows[0])):
        b = [row[k] for row in B_rows]
        if all(x == R.zero for x in b):
            continue
        for i in range(r):
            Mi = [list(row[:i]) + [b[a]] + list(row[i + 1:]) for a, row in enumerate(A_rows)]
            X[i][k] = _det(Mi, R, limit)
    return X, den


def _subring_solve(A_rows, B_rows, R, limit=None):
    if len(A_rows) <= CRAMER_MAX and hasattr(R, "gens") and getattr(R, "gens", None):
        return _cramer_solve(A_rows, B_rows, R, limit)
    if limit is not None:      # a large symbolic pivot block: its minors stay unexpanded
        raise _TooBig
    return _elimination_solve(A_rows, B_rows, R)


def _elimination_solve(A_rows, B_rows, R):
    """Fraction-free solve A X = B (ring-element rows) in the small ring of the variables used.

    Returns (X as nested lists of elements of R, den in R).
    """
    if not hasattr(R, "ring") or R.ring is None or not getattr(R, "gens", None):
        A = DomainMatrix(A_rows, (len(A_rows), len(A_rows[0])), R)
        B = DomainMatrix(B_rows, (len(B_rows), len(B_rows[0])), R)
        X, den = A.solve_den(B)
        return [[X[i, j].element for j in range(X.shape[1])] for i in range(X.shape[0])], den
    P = R.ring
    S, idx = _subring([p for row in list(A_rows) + list(B_rows) for p in row], P)
    K = S.to_domain()
    conv = lambda rows: [[_to_subring(p, idx, S) for p in row] for row in rows]
    A = DomainMatrix(conv(A_rows), (len(A_rows), len(A_rows[0])), K)
    B = DomainMatrix(conv(B_rows), (len(B_rows), len(B_rows[0])), K)
    X, den = A.solve_den(B)
    back = [[_from_subring(X[i, j].element, idx, P) for j in range(X.shape[1])] for i in range(X.shape[0])]
    return back, _from_subring(den, idx, P)


def _to_subring(p, idx, S, coeff=None):
    """Map p to the subring S on generators ``idx``; coefficients pass unchanged unless ``coeff`` maps them."""
    if coeff is None:
        return S.dtype({tuple(m[i] for i in idx): c for m, c in p.iterterms()})
    return S.dtype({tuple(m[i] for i in idx): coeff(c) for m, c in p.iterterms()})


def _from_subring(p, idx, P, coeff=None):
    """Inverse of :func:`_to_subring`: back to the full ring P."""
    n = P.ngens
    out = {}
    for m, c in p.iterterms():
        full = [0] * n
        for i, e in zip(idx, m):
            full[i] = e
        out[tuple(full)] = c if coeff is None else coeff(c)
    return P.dtype(out)


def _cancel(nums, den, R):
    """Divide ``nums`` and ``den`` by their common polynomial factor."""
    g = den
    for p in nums:
        if g == R.one:
            break
        if p != R.zero:
            g = _gcd(g, p)
    if g.is_ground:
        return nums, den
    return [R.exquo(p, g) if p != R.zero else p for p in nums], R.exquo(den, g)


def _kernel(pm: PolyMatrix, trials: int, seed: int):
    """Ring-level kernel of ``pm``: (basis of (num, den) vectors, rank, pivot rows, pivot cols, pivot minor)."""
    R = pm.ring
    try:
        return _expanded_kernel(pm, trials, seed)
    except _TooBig:
        # expanded minors would be products of many large entries: keep them as trees
        vecs, den, r, rows, cols = _structured_kernel(pm, trials, seed)
        basis = [[(R.zero if (not isinstance(x, _Expr) and not x) else x, R.one) for x in v] for v in vecs]
        if not _spot_check(pm, basis, seed):                # pragma: no cover - safety net
            raise RuntimeError("nullspace: could not verify a kernel basis; please report this matrix")
        return basis, r, rows, cols, den


def _expanded_kernel(pm: PolyMatrix, trials: int, seed: int):
    """:func:`_kernel` with every minor expanded and reduced; raises _TooBig past EXPAND_LIMIT terms."""
    n = pm.shape[1]
    R = pm.ring
    limit = EXPAND_LIMIT if pm.ctx.gens else None
    for attempt in range(4):
        r, cols, rows = _generic_rank(pm, trials + 2 * attempt, seed + attempt)
        free = [j for j in range(n) if j not in cols]
        basis_ring, den = [], R.one
        if free and r > 0:
            X, den = _subring_solve([[pm.rows[i][j] for j in cols] for i in rows],
                                    [[-pm.rows[i][j] for j in free] for i in rows], R, limit)
            den = pm.ctx.reduce(den)
            for k, f in enumerate(free):
                vec = [R.zero] * n
                for i, j in enumerate(cols):
                    vec[j] = pm.ctx.reduce(X[i][k])
                vec[f] = den
                basis_ring.append(_content_free(vec, R) if pm.ctx.gens else vec)
        elif free:
            for f in free:
                vec = [R.zero] * n
                vec[f] = R.one
                basis_ring.append(vec)
        elif r > 0:            # full column rank: the pivot minor is the block's determinant
            rows_ = [[pm.rows[i][j] for j in cols] for i in rows]
            _, den = _subring_solve(rows_, [[R.zero] for _ in rows], R, limit)
            den = pm.ctx.reduce(den)
        basis = [[(x, R.one) for x in v] for v in basis_ring]
        # pivot rows vanish by the adjugate identity; the dependent rows are what prove rank <= r
        dependent = [i for i in range(pm.shape[0]) if i not in rows]
        if _verify(pm, basis, dependent) and _spot_check(pm, basis, seed + attempt):
            return basis, r, rows, cols, den
    raise RuntimeError("nullspace: could not verify a kernel basis; please report this matrix")  # pragma: no cover


class _Expr:
    """An unexpanded sum of products over ring elements: ``Σ c · Π factors``.

    A factor is a ring element (a small polynomial, kept factored when shown)
    or another ``_Expr``; subtrees are shared, never copied.  The coupling
    system of a many-finger grasp has rows in different fingers' variables, so
    its minors expanded are products of every finger's polynomials (thousands
    of terms); kept as this tree they stay as small as the rows they come from.
    Interpreters: ``to_sympy`` (shown), ``value`` (modulo P, for spot checks)
    and ``to_ring`` (the expanded polynomial, for exact checks).
    """

    __slots__ = ("terms",)

    def __init__(self, terms):
        self.terms = terms            # list of (int, tuple of factors)

    def _walk(self, leaf, add, mul, memo):
        key = id(self)
        if key not in memo:
            parts = []
            for c, factors in self.terms:
                vals = [f._walk(leaf, add, mul, memo) if isinstance(f, _Expr) else leaf(f) for f in factors]
                parts.append(mul(c, vals))
            memo[key] = add(parts)
        return memo[key]

    def to_sympy(self, leaf, memo=None):
        return self._walk(leaf, lambda parts: sp.Add(*parts), lambda c, vals: sp.Mul(c, *vals),
                          {} if memo is None else memo)

    def value(self, leaf, P, memo=None):
        def mul(c, vals):
            out = c % P
            for v in vals:
                out = out * v % P
            return out
        return self._walk(leaf, lambda parts: sum(parts) % P, mul, {} if memo is None else memo)

    def to_ring(self, R, memo=None, limit=None):
        """The expanded ring element; past ``limit`` terms in any subtree, raise _TooBig."""
        def mul(c, vals):
            out = vals[0]
            for v in vals[1:]:
                out = out * v
            return out if c == 1 else -out if c == -1 else out * c
        def add(parts):
            out = R.zero
            for x in parts:
                out += x
            if limit is not None and len(out) > limit:
                raise _TooBig
            return out
        return self._walk(lambda f: f, add, mul, {} if memo is None else memo)


def _expr_det(M):
    """Laplace expansion of the square matrix M (ring elements) as a shared :class:`_Expr` tree, or 0."""
    r = len(M)
    memo = {}

    def sub(i, cols):
        if i == r:
            return 1
        key = (i, cols)
        if key not in memo:
            terms = []
            sign = 1
            for pos, j in enumerate(cols):
                a = M[i][j]
                if a:
                    m = sub(i + 1, cols[:pos] + cols[pos + 1:])
                    if m is not None:
                        terms.append((sign, (a,) if m == 1 else (a, m)))
                sign = -sign
            memo[key] = _Expr(terms) if terms else None
        return memo[key]

    out = sub(0, tuple(range(r)))
    return 0 if out is None else out


def _structured_kernel(E: PolyMatrix, trials: int, seed: int):
    """Kernel of E with entries as unexpanded minors: (basis of entry lists, minor as _Expr).

    Cramer on a non-singular pivot block I × C: for each free column f,
    ``s_f = det E_IC`` and ``s_C[i] = det(E_IC with column i := −E_If)``; the
    pivot rows vanish by the Laplace identity (a determinant with a repeated
    row).  Dependent rows are checked exactly on the expanded products.
    """
    for attempt in range(4):
        out = _structured_attempt(E, trials + 2 * attempt, seed + attempt)
        if out is not None:
            return out
    raise RuntimeError("nullspace: could not verify a kernel basis; please report this matrix")  # pragma: no cover


def _structured_attempt(E: PolyMatrix, trials: int, seed: int):
    R = E.ring
    # each row divided by the gcd of its entries (the kernel is unchanged; the minors shrink)
    E = PolyMatrix.from_rows([_content_free(row, R) for row in E.rows], E.ctx)
    m = E.shape[1]
    r, cols, rows = _generic_rank(E, trials, seed)
    free = [j for j in range(m) if j not in cols]
    block = [[E.rows[i][j] for j in cols] for i in rows]
    den = _expr_det(block)
    basis = []
    for f in free:
        vec = [0] * m
        vec[f] = den
        for a, c in enumerate(cols):
            Ma = [list(row[:a]) + [-E.rows[i][f]] + list(row[a + 1:]) for i, row in zip(rows, block)]
            vec[c] = _expr_det(Ma)
        basis.append(vec)
    dependent = [i for i in range(E.shape[0]) if i not in rows]
    for vec in basis if dependent else []:
        memo = {}
        expanded = [x.to_ring(R, memo) if isinstance(x, _Expr) else x for x in vec]
        for i in dependent:
            acc = R.zero
            for a, x in zip(E.rows[i], expanded):
                if a and x:
                    acc += a * x
            if E.ctx.reduce(acc):
                return None                 # the point missed the generic rank: try again
    return basis, den, r, rows, cols


def _block_kernel(pm: PolyMatrix, blocks, trials: int, seed: int):
    """Kernel of a block-angular matrix, eliminating block by block.

    ``blocks`` lists ``(rows, private_cols)``; the columns in no block are shared
    (the object twist of a grasp: each finger's rows touch its own joints and ν).
    Each block's private pivots are solved fraction-free on its own small ring
    block; the rows left over give constraints on the shared columns alone, whose
    small system is solved last.  Returns the same tuple as :func:`_kernel`.
    """
    R, ctx = pm.ring, pm.ctx
    n = pm.shape[1]
    in_block = {j for _, cols in blocks for j in cols}
    shared = [j for j in range(n) if j not in in_block]
    rng_seed = seed
    solved = []              # (cols C_k, free F_k, X_k, d_k) per block
    coupling = []            # rows of constraints on the shared columns
    covered = set()
    for rows_k, priv in blocks:
        covered |= set(rows_k)
        if not priv:
            coupling += [[pm.rows[i][j] for j in shared] for i in rows_k]
            continue
        sub = PolyMatrix.from_rows([[pm.rows[i][j] for j in priv] for i in rows_k], ctx)
        r_k, piv_c, piv_r = _generic_rank(sub, trials, rng_seed)
        rng_seed += 1
        Ck = [priv[c] for c in piv_c]
        Fk = [j for j in priv if j not in Ck]
        Ik = [rows_k[i] for i in piv_r]
        rest = [i for i in rows_k if i not in Ik]
        if r_k == 0:
            solved.append((Ck, Fk, None, R.one))
            coupling += [[pm.rows[i][j] for j in shared] for i in rows_k]
            continue
        rhs_cols = Fk + shared
        X, d = _subring_solve([[pm.rows[i][j] for j in Ck] for i in Ik],
                              [[-pm.rows[i][j] for j in rhs_cols] for i in Ik], R)
        d = ctx.reduce(d)
        Xe = [[ctx.reduce(X[a][b]) for b in range(len(rhs_cols))] for a in range(len(Ck))]
        solved.append((Ck, Fk, Xe, d))
        for i in rest:        # residual of a dependent row after substituting the pivots
            res = []
            for b, j in enumerate(rhs_cols):
                acc = d * pm.rows[i][j]
                for a, c in enumerate(Ck):
                    if pm.rows[i][c] != R.zero and Xe[a][b] != R.zero:
                        acc += pm.rows[i][c] * Xe[a][b]
                res.append(ctx.reduce(acc))
            if any(x != R.zero for x in res[: len(Fk)]):
                return _kernel(pm, trials, seed)          # unlucky point: fall back
            coupling.append(res[len(Fk):])
    coupling += [[pm.rows[i][j] for j in shared] for i in range(pm.shape[0]) if i not in covered]
    coupling = [row for row in coupling if any(x != R.zero for x in row)]
    if coupling:
        # rows in different fingers' variables: if their minors grow large, _kernel keeps them unexpanded
        E = PolyMatrix.from_rows(coupling, ctx)
        E_basis, _, _, _, E_minor = _kernel(E, trials, rng_seed)
        shared_basis = [[x for x, _ in v] for v in E_basis]
    else:
        shared_basis = [[R.one if a == b else R.zero for a in range(len(shared))] for b in range(len(shared))]
    basis = []            # entries as (numerator, denominator) ring pairs
    for k, (Ck, Fk, Xe, d) in enumerate(solved):           # motions of one block, shared at rest
        for b, f in enumerate(Fk):
            vec = [R.zero] * n
            vec[f] = d
            for a, c in enumerate(Ck):
                vec[c] = Xe[a][b]
            vec = _content_free(vec, R) if ctx.gens else vec
            basis.append([(x, R.one) for x in vec])
    for s in shared_basis:                                  # shared motions, each block following
        # block k follows with x_C = N_k / d_k, N_k = X_k[:, shared] s, cancelled per block
        # (small gcds in that finger's variables); denominators stay per block
        vec = [(R.zero, R.one)] * n
        for j, x in zip(shared, s):
            vec[j] = (x, R.one)
        lazy = any(isinstance(x, _Expr) for x in s)
        for Ck, Fk, Xe, d in solved:
            if Xe is None:
                continue
            Nk = []
            for a in range(len(Ck)):
                if lazy:              # N_k = Σ_b X_k[a, b] s_b, with the s_b trees shared
                    terms = [(1, (Xe[a][len(Fk) + b], x)) for b, x in enumerate(s)
                             if Xe[a][len(Fk) + b] and (isinstance(x, _Expr) or x)]
                    Nk.append(_Expr(terms) if terms else R.zero)
                    continue
                acc = R.zero
                for b, x in enumerate(s):
                    if x != R.zero and Xe[a][len(Fk) + b] != R.zero:
                        acc += Xe[a][len(Fk) + b] * x
                Nk.append(ctx.reduce(acc))
            # cancel common factors only when the shared motion is constant (no coupling rows):
            # then N_k and d_k live in the finger's own variables and the gcd is cheap
            constant = (not ctx.gens) or (not lazy and all(x.is_ground for x in s))
            Nk, dk = _cancel(Nk, d, R) if (ctx.gens and constant) else (Nk, d)
            for c, x in zip(Ck, Nk):
                vec[c] = (x, dk)
        basis.append(vec)
    # every row is zero by construction: pivot rows by each block's adjugate identity, dependent
    # rows because their residuals form E and E·s = 0 was verified; spot-check the whole
    if not _spot_check(pm, basis, seed):                    # pragma: no cover - safety net
        return _kernel(pm, trials, seed)
    # the rank can drop only where a block's pivot minor or the coupling system's vanishes;
    # kept as a list of factors (their product is never expanded)
    if not ctx.gens:
        minor = R.one
        for (_, _, Xe, d) in solved:
            minor *= d
        return basis, n - len(basis), [], [], minor
    minor = [d for (_, _, Xe, d) in solved if Xe is not None and not d.is_ground]
    if coupling and (isinstance(E_minor, _Expr) or not E_minor.is_ground):
        minor.append(E_minor)
    return basis, n - len(basis), [], [], minor


def _verify(pm: PolyMatrix, basis, only=None) -> bool:
    """Exact check of M · v = 0 for vectors of (numerator, denominator) ring pairs.

    Each row is multiplied by the product of the distinct denominators it meets
    (per block in a block-angular basis, 1 elsewhere) and reduced exactly.
    ``only``: the row indices to check (default all).
    """
    R, ctx = pm.ring, pm.ctx
    check = range(pm.shape[0]) if only is None else only
    for vec in basis:
        memo = {}                         # unexpanded entries are expanded once per vector
        vec = [(num.to_ring(R, memo) if isinstance(num, _Expr) else num, den) for num, den in vec]
        for i in check:
            row = pm.rows[i]
            dens = {vec[j][1] for j, a in enumerate(row) if a != R.zero and vec[j][0] != R.zero} - {R.one}
            common = R.one
            for dd in dens:
                common *= dd
            acc = R.zero
            for j, a in enumerate(row):
                num, den = vec[j]
                if a != R.zero and num != R.zero:
                    acc += a * num * (common if den == R.one else R.exquo(common, den))
            if ctx.gens:
                acc = ctx.reduce(acc)
            if acc != R.zero:
                return False
    return True


def _spot_check(pm: PolyMatrix, basis, seed: int, points: int = 2) -> bool:
    """M · v ≡ 0 for every row at ``points`` random points over GF(P) (a safety net, not a proof).

    The rows a solve makes zero by the adjugate identity need no symbolic
    check; this catches a programming error in that construction with
    probability about 1 − deg/P per point.
    """
    if not pm.ctx.gens:
        return _verify(pm, basis)
    rng = random.Random(seed + 7919)
    done = 0
    for trial in range(4 * points):
        point = _mod_point(pm.ctx, rng, seed + trial)
        if point is None:
            continue
        P = point.P
        M = _rows_at(pm, point)
        cache, memo = {}, {}
        ok_point = True
        vals = []
        for vec in basis:
            v = []
            for num, den in vec:
                lazy = isinstance(num, _Expr)
                if not lazy and not num:
                    v.append(0)
                    continue
                if den not in cache:
                    cache[den] = point.value(den)
                if cache[den] == 0:
                    ok_point = False
                    break
                x = num.value(point.value, P, memo) if lazy else point.value(num)
                v.append(x * pow(cache[den], -1, P) % P)
            if not ok_point:
                break
            vals.append(v)
        if not ok_point:
            continue
        for v in vals:
            for row in M:
                if sum(a * x for a, x in zip(row, v)) % P:
                    return False
        done += 1
        if done == points:
            return True
    return _verify(pm, basis)          # no usable modular point (radicals): check exactly


VERIFIED = ("exactly: the pivot rows by the adjugate identity (fraction-free solve in the ring), every "
            "dependent row reduced to zero modulo sin²+cos²=1; all rows spot-checked at 2 random points mod p")


def nullspace(M, trials: int = 3, seed: int = 0, factor: bool = True, blocks=None) -> Nullspace:
    """Verified generic nullspace basis of an exact symbolic matrix.

    Free columns are those off the pivot block found at a random circle point;
    each basis vector has the pivot determinant in its free entry and solves
    the block fraction-free (minors past ``EXPAND_LIMIT`` terms stay
    unexpanded).  Checked: pivot rows vanish by the adjugate identity, every
    dependent row of ``M * v`` reduces exactly to zero modulo the circle
    relations, and all rows are spot-checked modulo a large prime
    (``Nullspace.verified`` says so).

    ``blocks`` (optional): ``[(rows, private_cols), ...]`` of a block-angular
    matrix (see :func:`_block_kernel`); much faster for grasps with many fingers.
    """
    M = sp.Matrix(M)
    if has_floats(M):
        raise TypeError("M: expected exact entries; got floating-point numbers: use numeric_rank(M)")
    pm = PolyMatrix(M)
    return _finish(pm, *( _block_kernel(pm, blocks, trials, seed) if blocks else _kernel(pm, trials, seed)), factor=factor)


def _finish(pm, basis_ring, r, rows, cols, den, factor=True) -> Nullspace:
    R, n = pm.ring, pm.shape[1]
    poly = bool(pm.ctx.gens)

    def show(p):
        if not (factor and poly):
            return pm.to_sympy(p)
        # factor in the ring (no round trip through expressions), then rebuild
        coeff, factors = _trig_factors(p, pm.ctx)
        return sp.Mul(R.domain.to_sympy(coeff), *[pm.ctx.to_expr(f) ** e for f, e in factors])

    cache, trees = {}, {}

    def shown(p):
        if isinstance(p, _Expr):            # unexpanded minors: leaves shown (factored) once each
            return p.to_sympy(shown, trees)
        if p not in cache:
            cache[p] = show(p)
        return cache[p]

    basis = []
    for vec in basis_ring:
        entries = []
        for num, d in vec:
            if not isinstance(num, _Expr) and num == R.zero:
                entries.append(sp.Integer(0))
                continue
            entries.append(shown(num) / shown(d) if d != R.one else shown(num))
        basis.append(sp.Matrix(entries))
    minor_factors = {}
    for d in (den if isinstance(den, list) else [den]):
        if isinstance(d, _Expr):
            key = shown(d)
            minor_factors[key] = minor_factors.get(key, 0) + 1
        elif poly:
            _, fs = _trig_factors(d, pm.ctx)
            for f, e in fs:
                key = pm.ctx.to_expr(f)
                minor_factors[key] = minor_factors.get(key, 0) + e
        elif d == R.zero:
            minor_factors[sp.Integer(0)] = 1
    minor = sp.Mul(*[f**e for f, e in minor_factors.items()]) if poly else (
        pm.to_sympy(den) if not isinstance(den, list) else sp.Integer(1))
    how = VERIFIED if pm.ctx.gens else "exactly: M·v is the zero vector over QQ"
    return Nullspace(basis, r, n, rows, cols, minor, [d for d in pm.row_denominators if d != 1], how,
                     list(minor_factors.items()))


def numeric_rank(M, rtol: float = 1e-9, atol: float = 0.0):
    """Rank of a numeric matrix by SVD, with a stated tolerance.

    A singular value σ counts when σ > max(atol, rtol · σ_max).  The default
    ``rtol = 1e-9`` accepts data accurate to about 10 digits (a linkage closed
    by a numeric solver) while rounding errors of 1e-10 do not create rank.
    Returns ``(rank, singular_values, threshold)``.
    """
    import numpy as np
    A = np.array(sp.Matrix(M).evalf(), dtype=float) if isinstance(M, sp.MatrixBase) else np.asarray(M, dtype=float)
    if A.size == 0:
        return 0, np.zeros(0), 0.0
    sv = np.linalg.svd(A, compute_uv=False)
    threshold = max(atol, rtol * (sv[0] if sv.size else 0.0))
    return int((sv > threshold).sum()), sv, threshold
