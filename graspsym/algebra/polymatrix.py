"""The polynomial matrix: a SymPy matrix in the trigonometric ring, evaluated exactly or modulo a prime.

A :class:`PolyMatrix` holds rows of ring elements (normal forms) sharing one
:class:`~graspsym.algebra.trig.TrigContext`.  Rows with denominators are
scaled by the lcm of their denominators, which leaves the nullspace
unchanged.  Two evaluators put numbers in: :meth:`PolyMatrix.at` at an exact
point (over QQ, or QQ(√p, …)), and :class:`ModPoint` at a random point of the
circles over GF(P), P a prime of about 61 bits, where arithmetic stays on
machine-size integers.
"""
from __future__ import annotations

import random

import sympy as sp
from sympy.ntheory import sqrt_mod
from sympy.polys.matrices import DomainMatrix

from .convert import NotConvertible, from_exprs
from .trig import TrigContext

__all__ = ["PolyMatrix", "ModPoint", "mod_point", "PRIMES"]

#: primes tried in turn for modular ranks and spot checks
PRIMES = (2**61 - 1, 2**59 - 55, 2**57 - 13, 2**55 - 55, 2**53 - 111, 2**51 - 129)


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
        M = sp.Matrix(M)
        try:
            ctx, fractions = from_exprs(list(M))
        except NotConvertible as exc:
            i, j = divmod(exc.index, M.cols)
            raise ValueError(
                f"M[{i}, {j}]: expected a polynomial (or ratio of polynomials) in sin/cos of the "
                "symbols, the symbols and square roots of integers, which graspsym handles "
                f"exactly; got {M[i, j]}. Nested radicals such as cos(2*pi/5) are not supported: "
                "use geometry with rational sines and cosines (e.g. 3/5, 4/5) or a symbol") from exc
        R = ctx.ring()
        rows, dens = [], []
        for i in range(M.rows):
            row = fractions[i * M.cols:(i + 1) * M.cols]
            if all(d == R.one for _, d in row):
                rows.append([n for n, _ in row])
                dens.append(R.one)
                continue
            lcm = _lcm([d for _, d in row], R)
            rows.append([ctx.reduce(n * R.exquo(lcm, d)) for n, d in row])
            dens.append(lcm)
        return cls(rows, ctx, dens, ncols=M.cols)

    def at(self, point: dict) -> DomainMatrix:
        """The matrix at an exact point, over QQ (or QQ<sqrt p, ...> when there are radicals)."""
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

    def at_mod(self, point: "ModPoint") -> list:
        """The entries at a modular point, as residues modulo ``point.P`` (rows of ints)."""
        return [[point.value(p) if p else 0 for p in row] for row in self.rows]

    def to_sympy(self, p) -> sp.Expr:
        return self.ctx.to_expr(p) if self.ctx.gens else self.ring.to_sympy(p)


def _lcm(dens, R):
    """lcm of ring elements, normalised as SymPy's ``lcm_list`` of the expressions is."""
    return R.from_sympy(sp.expand(sp.lcm_list([R.to_sympy(d) for d in dens])))


def _modular_roots(ctx: TrigContext, P: int):
    """Square roots modulo P of the context's radicands (distinct primes), or None if one has none.

    The square roots of distinct primes are independent over QQ, so any choice
    of signs is an embedding of QQ(√p₁, …) and maps to GF(P) when each p is a
    square there.
    """
    roots = []
    for _, _, n in ctx.radicals:
        if pow(int(n) % P, (P - 1) // 2, P) != 1:
            return None
        roots.append(int(sqrt_mod(int(n), P)))
    return roots


class ModPoint:
    """A random point of the circles over GF(P): ``s, c = 2t/(1+t²), (1−t²)/(1+t²)``, others random.

    ``value(p)`` evaluates a ring element there (coefficients and powers cached).
    A polynomial that is non-zero at such a point is not in the ideal of the
    circle relations (dividing by the monic ``s² + c² − 1`` keeps P-integral
    coefficients), so it does not vanish identically.
    """

    def __init__(self, ctx: TrigContext, rng: random.Random, P: int, roots=()):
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


def mod_point(ctx: TrigContext, rng: random.Random, trial: int) -> ModPoint | None:
    """A :class:`ModPoint` for trial number ``trial``, or None when radicals rule out GF(P)."""
    P = PRIMES[trial % len(PRIMES)]
    roots = _modular_roots(ctx, P)
    return None if roots is None else ModPoint(ctx, rng, P, roots)
