"""Generic rank: minors at random points of the circles, over GF(P) or exactly.

A minor that does not vanish at some point of the circles does not vanish
identically, so the rank found at a point is a proven lower bound for the
generic rank; the maximum over a few points is the generic rank with
overwhelming probability, and :func:`~graspsym.algebra.nullspace.nullspace`
proves it from above by verifying its basis.
"""
from __future__ import annotations

import random
from typing import NamedTuple

import sympy as sp  # noqa: F401  (the doctests use sp)

from .convert import has_floats, matrix_of
from .polymatrix import ModPoint, PolyMatrix, mod_point

__all__ = ["rank", "generic_rank", "Pivots"]


class Pivots(NamedTuple):
    """The rank at a point and where it was found: a non-singular block ``rows × cols``."""

    rank: int
    cols: list
    rows: list


def independent(vectors, P: int) -> list:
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


def _pivots_exact(pm: PolyMatrix) -> tuple:
    """Pivot columns and rows of a matrix of rationals."""
    Mp = pm.at()
    _, col_piv = Mp.rref()
    _, row_piv = Mp.transpose().rref()
    return list(col_piv), list(row_piv)


def _pivots_mod(pm: PolyMatrix, point: ModPoint) -> tuple:
    """Pivot columns and rows at a point over GF(P): a fraction of the cost of exact rationals."""
    M = pm.at_mod(point)
    rows = independent(M, point.P)
    cols = independent([list(col) for col in zip(*M)], point.P) if M else []
    return cols, rows


def generic_rank(pm: PolyMatrix, trials: int, seed: int) -> Pivots:
    """The largest rank over ``trials`` random points (stops early at full rank)."""
    full = min(pm.shape)
    if not pm.ctx.gens:
        cols, rows = _pivots_exact(pm)
        return Pivots(len(cols), cols, rows)
    rng = random.Random(seed)
    best = Pivots(-1, [], [])
    for trial in range(max(1, trials)):
        cols, rows = _pivots_mod(pm, mod_point(pm.ctx, rng, seed + trial))
        if len(cols) > best.rank:
            best = Pivots(len(cols), cols, rows)
        if best.rank == full:
            break
    return best


def refuse_floats(M, name: str = "M") -> None:
    """Exact routines take exact entries; measured data goes to ``numeric_rank``."""
    if has_floats(M):
        raise TypeError(f"{name}: expected exact entries (integers, rationals, symbols, sqrt, sin/cos); "
                        "got floating-point numbers: use numeric_rank(M, rtol=...) from graspsym.numeric "
                        "for measured data")


def rank(M, trials: int = 3, seed: int = 0) -> int:
    """Generic rank of an exact (symbolic or numeric) matrix.

    The maximum rank over ``trials`` random points of the trigonometric
    circles over GF(P), P a large prime at which every algebraic constant has
    an image; it stops early at full rank.  A non-vanishing minor proves the
    generic rank from below; :func:`nullspace` proves it from above.

    Parameters
    ----------
    M : sympy.Matrix (m x n)
        Exact entries: polynomials in sin/cos of its symbols, the symbols and
        square roots of integers.  Float entries are refused (use
        :func:`graspsym.numeric.numeric_rank`).
    trials, seed : int
        Number of random points, and the seed that makes them reproducible.

    Returns
    -------
    int
        The rank for generic values of the symbols, 0 ≤ rank ≤ min(m, n).

    >>> q = sp.Symbol('q')
    >>> rank(sp.Matrix([[sp.sin(q)**2 + sp.cos(q)**2, 1], [1, 1]]))
    1
    """
    M = matrix_of(M)
    refuse_floats(M)
    return generic_rank(PolyMatrix.from_matrix(M), trials, seed).rank
