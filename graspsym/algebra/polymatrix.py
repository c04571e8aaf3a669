"""The polynomial matrix: a SymPy matrix in the trigonometric ring, evaluated exactly or modulo a prime.

A :class:`PolyMatrix` holds rows of ring elements (normal forms) sharing one
:class:`~graspsym.algebra.trig.TrigContext`.  Rows with denominators are
scaled by the lcm of their denominators, which leaves the nullspace
unchanged.  Two evaluators put numbers in: :meth:`PolyMatrix.at` for a matrix
of rationals, and :class:`ModPoint` at a random point of the circles over
GF(P), P a prime of about 61 bits chosen so that every constant generator has
an image there (:func:`~graspsym.algebra.constants.modular_primes`): the
evaluation is a ring homomorphism, and arithmetic stays on machine-size
integers.  No algebraic number field is ever built.
"""
from __future__ import annotations

import random
from itertools import compress

import sympy as sp
from sympy.polys.matrices import DomainMatrix

from ..errors import InputError
from . import flintring
from .convert import NotConvertible, from_exprs
from .entries import shown
from .trig import TrigContext

__all__ = ["PolyMatrix", "ModPoint", "mod_point", "is_one"]


class PolyMatrix:
    """A matrix whose entries live in the ring of a :class:`TrigContext`.

    ``rows`` are lists of ring elements; ``row_denominators`` the factor each
    row of the original matrix was multiplied by (ring elements, 1 for most).
    Build one with :meth:`from_matrix` (conversion) or :meth:`from_rows`.
    """

    def __init__(self, rows, ctx: TrigContext, row_denominators=None, ncols: int | None = None):
        self.ctx, self.ring = ctx, ctx.ring()
        self.rows = [list(r) for r in rows]
        self.shape = (len(self.rows), len(self.rows[0]) if self.rows else (ncols or 0))
        self.row_denominators = list(row_denominators) if row_denominators is not None \
            else [self.ring.one] * len(self.rows)

    @classmethod
    def from_rows(cls, rows, ctx: TrigContext) -> "PolyMatrix":
        """Wrap ring-element rows (already reduced) sharing ``ctx``."""
        return cls(rows, ctx)

    @classmethod
    def from_matrix(cls, M) -> "PolyMatrix":
        """Convert a SymPy matrix; ``ValueError`` names an entry outside the ring."""
        if not isinstance(M, sp.MatrixBase):      # (a SymPy matrix is only read: not copied, 2 ms at 20 fingers)
            M = sp.Matrix(M)
        try:
            ctx, fractions = from_exprs(M.flat(), compound=True)
        except NotConvertible as exc:              # (a NotDecidable, a ValueError; a budget's stays a BudgetExceeded)
            i, j = divmod(exc.index, M.cols)
            raise exc.renamed(f"M[{i}, {j}]: expected a polynomial (or ratio of polynomials) in sin/cos of the "
                              f"symbols, the symbols and algebraic numbers; got {shown(M[i, j], 300)}: {exc.reason}") from exc
        R = ctx.ring()
        rows, dens = [], []
        for i in range(M.rows):
            row = fractions[i * M.cols:(i + 1) * M.cols]
            if all(is_one(d) for _, d in row):
                rows.append([n for n, _ in row])
                dens.append(R.one)
                continue
            lcm = _lcm([d for _, d in row], R)
            rows.append([ctx.reduce(n * R.exquo(lcm, d)) for n, d in row])
            dens.append(lcm)
        return cls(rows, ctx, dens, ncols=M.cols)

    @property
    def T(self) -> "PolyMatrix | None":
        """The transpose (same ring elements), or None when rows were scaled by denominators (scaling
        rows of M is not scaling rows of Mᵀ: that matrix is converted afresh)."""
        if not all(is_one(d) for d in self.row_denominators):
            return None
        return PolyMatrix([list(col) for col in zip(*self.rows)], self.ctx, ncols=self.shape[0])

    def at(self) -> DomainMatrix:
        """The matrix over QQ, when it has no generators (entries rational)."""
        if self.ctx.gens:
            raise InputError("at: the matrix has symbols or constants; evaluate it at a ModPoint")
        return DomainMatrix([list(row) for row in self.rows], self.shape, sp.QQ)

    def at_mod(self, point: "ModPoint") -> list:
        """The entries at a modular point, as residues modulo ``point.P`` (rows of ints)."""
        return [[point.value(p) if p else 0 for p in row] for row in self.rows]

    def to_sympy(self, p) -> sp.Expr:
        return self.ctx.to_expr(p) if self.ctx.gens else self.ring.to_sympy(p)


def is_one(p) -> bool:
    """Is ring element (or rational) p the constant 1?  (``p == R.one`` builds R.one and compares the rings'
    generators, 121 of them at 20 fingers, for each of a matrix's entries.)"""
    if not hasattr(p, "ring"):
        return p == 1
    return len(p) == 1 and p.get(p.ring.zero_monom) == 1


def _lcm(dens, R):
    """lcm of ring elements, normalised as SymPy's ``lcm_list`` of the expressions is."""
    return R.from_sympy(sp.expand(sp.lcm_list([R.to_sympy(d) for d in dens])))


class ModPoint:
    """A random point of the circles over GF(P): ``s, c = 2t/(1+t²), (1−t²)/(1+t²)``, others random.

    ``value(p)`` evaluates a ring element there (coefficients and powers cached).
    A polynomial that is non-zero at such a point is not in the ideal of the
    circle relations (dividing by the monic ``s² + c² − 1`` keeps P-integral
    coefficients), so it does not vanish identically.
    """

    def __init__(self, ctx: TrigContext, rng: random.Random, prime: tuple):
        P, u, roots, others = prime
        self.P = P
        ts, ds = [], []
        for _ in ctx.pairs:
            while True:
                t = rng.randrange(1, P)
                d = (1 + t * t) % P
                if d:
                    break
            ts.append(t)
            ds.append(d)
        vals = [(2 * t * inv % P, (1 - t * t) * inv % P) for t, inv in zip(ts, _inverses(ds, P))]
        point = ([v[0] for v in vals] + [v[1] for v in vals] + [rng.randrange(1, P) for _ in ctx.others]
                 + [roots[int(p)] for _, _, p in ctx.radicals] + ([u] if ctx.u is not None else []) + list(others))
        self.point = point
        self.powers = [[1, v] for v in point]
        self.coeffs = {}
        self._restricted, self._values = {}, {}

    def varied(self, rng: random.Random, angle: tuple) -> "ModPoint":
        """This point with one angle drawn anew on its circle (``angle``: the indices of its ``s`` and ``c``), the
        other values kept: an element depends on that angle when its values at the two points differ."""
        new = object.__new__(ModPoint)
        new.P, new.point, new.coeffs = self.P, list(self.point), self.coeffs
        while True:
            t = rng.randrange(1, self.P)
            d = (1 + t * t) % self.P
            if d:
                break
        inv = pow(d, -1, self.P)
        new.point[angle[0]], new.point[angle[1]] = 2 * t * inv % self.P, (1 - t * t) * inv % self.P
        new.powers = [[1, v] for v in new.point]
        new._restricted, new._values = {}, {}
        return new

    def restricted(self, idx: tuple) -> tuple:
        """The point's values at the generators ``idx`` (cached: one FLINT subring's point)."""
        if idx not in self._restricted:
            self._restricted[idx] = tuple(self.point[i] for i in idx)
        return self._restricted[idx]

    def value(self, poly) -> int:
        """``poly`` at this point, modulo P (each element evaluated once: trees repeat their leaves)."""
        hit = self._values.get(id(poly))
        if hit is not None and hit[0] is poly:
            return hit[1]
        v = self._value(poly)
        self._values[id(poly)] = (poly, v)              # poly kept alive, so its id is not reused
        return v

    def _value(self, poly) -> int:
        P = self.P
        # a FLINT form at hand (a kernel entry, or an element the solve computed) is evaluated exactly
        # at the residues, in C; the rational value reduced mod P is the same.  Else the loop below.
        v = flintring.value_at(poly, self) if flintring.enabled() else None
        if v is not None:
            q = int(v.q)
            return int(v.p) % P if q == 1 else int(v.p) * pow(q, -1, P) % P
        coeffs, powers = self.coeffs, self.powers
        acc = 0
        for monom, coeff in poly.iterterms():
            num, den = int(coeff.numerator), int(coeff.denominator)
            if den == 1:
                term = num
            else:
                if den not in coeffs:
                    coeffs[den] = pow(den, -1, P)
                term = num * coeffs[den]
            for i in compress(range(len(monom)), monom):      # the generators the term has (skipped in C)
                e, pw = monom[i], powers[i]
                while len(pw) <= e:
                    pw.append(pw[-1] * pw[1] % P)
                term = term * pw[e]
            acc = (acc + term) % P
        return acc


def _inverses(ds, P) -> list:
    """The inverses of the non-zero residues ``ds`` modulo the prime P, with one modular inversion
    (Montgomery's trick: the inverse of the product, then back through the prefix products)."""
    prefix, acc = [], 1
    for d in ds:
        acc = acc * d % P
        prefix.append(acc)
    inv = pow(acc, -1, P) if ds else 1
    out = [0] * len(ds)
    for i in range(len(ds) - 1, 0, -1):
        out[i] = inv * prefix[i - 1] % P
        inv = inv * ds[i] % P
    if ds:
        out[0] = inv
    return out


def mod_point(ctx: TrigContext, rng: random.Random, trial: int, salt: int = 0) -> ModPoint:
    """A :class:`ModPoint` for trial number ``trial``: the context's primes drawn with ``salt`` in turn
    (:meth:`~.trig.TrigContext.primes_for`), the point drawn by ``rng``."""
    primes = ctx.primes_for(salt)
    return ModPoint(ctx, rng, primes[trial % len(primes)])
