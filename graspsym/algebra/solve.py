"""Fraction-free solving in the ring: determinants, Cramer's rule, elimination.

``solve(A, B)`` returns ``(X, den)`` with ``A X = den B``, every entry a ring
element: Cramer's rule for the small pivot blocks of a grasp (r ≤
``CRAMER_MAX``), whose Laplace determinants beat fraction-free elimination's
exact divisions of large multivariate polynomials; elimination in the
subring of the variables used for larger blocks.
"""
from __future__ import annotations

from sympy.polys.matrices import DomainMatrix

from . import minors
from .factor import from_subring, subring, to_subring
from .products import product

__all__ = ["det", "solve", "solve_in", "CRAMER_MAX"]

#: largest pivot block solved by Cramer's rule
CRAMER_MAX = 7


def det(M, R, limit: int | None = None):
    """Determinant of the square matrix M (rows of elements of R) by Laplace expansion.

    Evaluates :func:`~graspsym.algebra.minors.det_tree` (no division; exact in
    any ring; R needs only ``zero``), each minor put in normal form when R has one
    (``normal``: an arithmetic of ``TrigContext.arith``).  Past ``limit`` terms in any
    minor it raises ``TooBig``.
    """
    tree = minors.det_tree(M)
    normal = getattr(R, "normal", None)
    return tree.to_ring(R, limit=limit, normal=normal) if isinstance(tree, minors.Unexpanded) else R.zero + tree


def _cramer(A_rows, B_rows, R, limit=None, keep=None):
    """A X = den B by Cramer's rule in adjugate form: den = det A, X = adj(A) B.

    ``det(A with column i := b) = Σ_j b_j C_ji`` with the cofactors C of A, so the r²
    cofactors are computed once for every right-hand side (Laplace's expansion of each
    replaced determinant would recompute them per column).  ``R`` gives ``zero`` and
    ``one``: a SymPy ring, or a :class:`~graspsym.algebra.flintring.FlintRing` for elements in FLINT.
    ``keep``: a list the cofactors are appended to (``cof[j][i]``, X[i][k] = Σ_j B[j][k] cof[j][i]).
    """
    r = len(A_rows)
    cof = [[R.zero] * r for _ in range(r)]              # cof[j][i] = (−1)^(i+j) det(A without row j, column i)
    for j in range(r):
        rows = [row for a, row in enumerate(A_rows) if a != j]
        for i in range(r):
            c = det([list(row[:i]) + list(row[i + 1:]) for row in rows], R, limit) if r > 1 else R.one
            cof[j][i] = c if (i + j) % 2 == 0 else -c
    den = R.zero
    for j in range(r):
        if A_rows[j][0] and cof[j][0]:
            den += product(A_rows[j][0], cof[j][0], "a determinant (Cramer's rule)")
    _check(den, limit)
    X = [[R.zero] * len(B_rows[0]) for _ in range(r)]
    for k in range(len(B_rows[0])):
        b = [row[k] for row in B_rows]
        if not any(b):
            continue
        for i in range(r):
            acc = R.zero
            for j in range(r):
                if b[j] and cof[j][i]:
                    acc += product(b[j], cof[j][i], "a solution by Cramer's rule")
            X[i][k] = _check(acc, limit)
    if keep is not None:
        keep.append(cof)
    return X, den


def _check(p, limit):
    """``p``, or TooBig when it has more than ``limit`` terms."""
    if limit is not None and len(p) > limit:
        raise minors.TooBig
    return p


def solve_in(F, A_rows, B_rows, ctx, limit: int | None = None, keep=None) -> tuple:
    """:func:`solve` on elements already in the arithmetic ``F`` (``ctx.arith(...)``), results in F.

    Small blocks by Cramer's rule in F; larger ones by elimination in SymPy's ring
    (converted there and back).  ``keep``: a list that gets Cramer's cofactors (in F, normal), if it ran.
    """
    if len(A_rows) <= CRAMER_MAX and ctx.gens:
        X, den = _cramer(A_rows, B_rows, F, limit, keep)
        return [[F.normal(x) for x in row] for row in X], F.normal(den)
    if limit is not None:
        raise minors.TooBig
    X, den = _elimination([[F.back(x) for x in row] for row in A_rows], [[F.back(x) for x in row] for row in B_rows],
                          ctx.ring())
    return [[F.to(ctx.reduce(x)) for x in row] for row in X], F.to(ctx.reduce(den))


def solve(A_rows, B_rows, ctx, limit: int | None = None) -> tuple:
    """``(X, den)`` with ``A X = den B`` (A square and non-singular, rows of ring elements), in normal form.

    ``ctx`` is the rows' :class:`~graspsym.algebra.trig.TrigContext`; the small
    blocks' products run in its arithmetic (FLINT when it is on), and every
    entry comes back reduced.  With ``limit``, a block beyond Cramer's size (or
    a minor past ``limit`` terms) raises ``TooBig``: its minors are to be kept
    unexpanded.
    """
    F = ctx.arith()
    X, den = solve_in(F, [[F.to(x) for x in row] for row in A_rows], [[F.to(x) for x in row] for row in B_rows],
                      ctx, limit)
    return [[F.back(x) for x in row] for row in X], F.back(den)


def _elimination(A_rows, B_rows, R) -> tuple:
    """Fraction-free solve A X = B (ring-element rows) in the small ring of the variables used."""
    shape = lambda rows: (len(rows), len(rows[0]))
    if getattr(R, "ring", None) is None or not getattr(R, "gens", None):
        A, B = DomainMatrix(A_rows, shape(A_rows), R), DomainMatrix(B_rows, shape(B_rows), R)
        X, den = A.solve_den(B)
        return [[X[i, j].element for j in range(X.shape[1])] for i in range(X.shape[0])], den
    P = R.ring
    S, idx = subring([p for row in list(A_rows) + list(B_rows) for p in row], P)
    K = S.to_domain()
    conv = lambda rows: [[to_subring(p, idx, S) for p in row] for row in rows]
    A, B = DomainMatrix(conv(A_rows), shape(A_rows), K), DomainMatrix(conv(B_rows), shape(B_rows), K)
    X, den = A.solve_den(B)
    back = [[from_subring(X[i, j].element, idx, P) for j in range(X.shape[1])] for i in range(X.shape[0])]
    return back, from_subring(den, idx, P)
