"""Exact rank and nullspace of symbolic matrices, without ``simplify``.

SymPy's ``Matrix.rank``/``nullspace`` decide pivots with heuristic zero tests
and can take ``sin(q)**2 + cos(q)**2 - 1`` for a pivot.  Here every entry is
mapped into an explicit polynomial ring (``s = sin q``, ``c = cos q`` as
variables, algebraic constants in their number field, see :mod:`graspsym.exact`)
and:

* the rank is read at exact rational points on the trigonometric circle
  (``s, c = 2t/(1+t²), (1−t²)/(1+t²)``): a non-vanishing minor there proves
  the generic rank from below;
* the nullspace is solved fraction-free on the pivot block, reduced modulo
  ``s² + c² − 1`` and verified exactly (``M · basis`` reduces to zero), which
  proves the rank from above.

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
        rows, self.row_denominators = [], []
        for i in range(M.rows):
            nums, dens = [], []
            for j in range(M.cols):
                num, den = sp.fraction(sp.together(self.ctx.to_poly_expr(M[i, j])))
                nums.append(num)
                dens.append(den)
            lcm = sp.lcm_list(dens) if any(d != 1 for d in dens) else sp.Integer(1)
            self.row_denominators.append(lcm)
            row = []
            for num, den in zip(nums, dens):
                factor = sp.cancel(lcm / den) if lcm != 1 else 1
                row.append(self.ctx.reduce(R.from_sympy(sp.expand(num * factor))))
            rows.append(row)
        self.rows = rows

    def at(self, point: dict):
        """The matrix at an exact point, over QQ or the algebraic field."""
        gens = self.ctx.gens
        K = self.ring.domain if gens else self.ring
        vals = [point[g] for g in gens]
        data = [[K.convert(p(*vals)) if gens else p for p in row] for row in self.rows]
        return DomainMatrix(data, self.shape, K)

    def block(self, rows, cols):
        R = self.ring
        return DomainMatrix([[self.rows[i][j] for j in cols] for i in rows], (len(rows), len(cols)), R)

    def to_sympy(self, p) -> sp.Expr:
        return self.ctx.from_poly_expr(self.ring.to_sympy(p)) if self.ctx.gens else self.ring.to_sympy(p)


def _pivots_at(pm: PolyMatrix, point: dict):
    Mp = pm.at(point)
    _, col_piv = Mp.rref()
    _, row_piv = Mp.transpose().rref()
    return list(col_piv), list(row_piv)


def rank(M, trials: int = 3, seed: int = 0) -> int:
    """Generic rank of ``M`` (exact input).

    The maximum rank over ``trials`` exact rational points (on the circle for
    trigonometric variables); it stops early at full rank.  This proves the
    generic rank from below; :func:`nullspace` proves it from above.  Float
    entries are refused: use :func:`numeric_rank`.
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
    for _ in range(max(1, trials)):
        point = pm.ctx.random_point(rng)
        cols, rows = _pivots_at(pm, point)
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
        can drop only where it vanishes (necessary, not sufficient).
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
                g = p if g == R.zero else R.gcd(g, p)
            except (NotImplementedError, sp.polys.polyerrors.DomainError):
                return vec
    if g == R.zero or g == R.one:
        return vec
    out = [R.exquo(p, g) if p != R.zero else p for p in vec]
    lead = next((p for p in out if p != R.zero), None)
    if lead is not None and R.domain in (sp.QQ, sp.ZZ) and lead.LC < 0:
        out = [-p for p in out]
    return out


def nullspace(M, trials: int = 3, seed: int = 0, factor: bool = True) -> Nullspace:
    """Verified generic nullspace basis of an exact symbolic matrix.

    Free columns are those off the pivot block found at a rational point; each
    basis vector has the pivot determinant in its free entry and solves the
    block fraction-free.  The result is reduced modulo the circle relations and
    checked: ``M * v`` reduces exactly to zero for every basis vector.
    """
    M = sp.Matrix(M)
    if has_floats(M):
        raise TypeError("M: expected exact entries; got floating-point numbers: use numeric_rank(M)")
    pm = PolyMatrix(M)
    n = M.cols
    for attempt in range(4):
        r, cols, rows = _generic_rank(pm, trials + 2 * attempt, seed + attempt)
        free = [j for j in range(n) if j not in cols]
        R = pm.ring
        basis_ring = []
        if free and r > 0:
            A = pm.block(rows, cols)
            B = -pm.block(rows, free)
            X, den = A.solve_den(B)
            den = pm.ctx.reduce(den) if pm.ctx.gens else den
            for k, f in enumerate(free):
                vec = [R.zero] * n
                for i, j in enumerate(cols):
                    x = X[i, k].element
                    vec[j] = pm.ctx.reduce(x) if pm.ctx.gens else x
                vec[f] = den
                basis_ring.append(_content_free(vec, R) if pm.ctx.gens else vec)
        elif free:
            den = R.one
            for f in free:
                vec = [R.zero] * n
                vec[f] = R.one
                basis_ring.append(vec)
        else:
            den = R.one
        if _verify(pm, basis_ring):
            break
    else:   # pragma: no cover - would mean a wrong rank survived every retry
        raise RuntimeError("nullspace: could not verify a kernel basis; please report this matrix")
    minor = pm.to_sympy(den) if r > 0 else sp.Integer(1)
    basis = []
    for vec in basis_ring:
        entries = []
        for p in vec:
            if factor and p != R.zero and pm.ctx.gens:
                e = pm.ctx.from_poly_expr(sp.factor(R.to_sympy(p)))
            else:
                e = pm.to_sympy(p)
            entries.append(e)
        basis.append(sp.Matrix(entries))
    if factor and pm.ctx.gens and minor != 0:
        minor = pm.ctx.from_poly_expr(sp.factor(R.to_sympy(den)))
    how = ("exactly: M·v reduced modulo sin²+cos²=1 is the zero polynomial"
           if pm.ctx.pairs else "exactly: M·v is the zero polynomial")
    return Nullspace(basis, r, n, rows, cols, minor,
                     [d for d in pm.row_denominators if d != 1], how)


def _verify(pm: PolyMatrix, basis_ring) -> bool:
    R = pm.ring
    for vec in basis_ring:
        for row in pm.rows:
            acc = R.zero
            for a, b in zip(row, vec):
                if a != R.zero and b != R.zero:
                    acc += a * b
            if pm.ctx.gens:
                acc = pm.ctx.reduce(acc)
            if acc != R.zero:
                return False
    return True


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
