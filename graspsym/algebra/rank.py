"""Generic rank: minors at random points of the circles, over GF(P) or exactly.

A minor that does not vanish at some point of the circles does not vanish
identically, so the rank found at a point is a proven lower bound for the
generic rank; the maximum over a few points is the generic rank with
overwhelming probability (the bound is in CONVENTIONS.md, "Exactness"), and
:func:`~graspsym.algebra.nullspace.nullspace` proves it from above by
verifying its basis.

The points are drawn unpredictably: without a ``seed`` each call draws its
own from ``os.urandom``, and the primes P from a salt drawn
once per process, so that no entry can be built to vanish at them (a product of
(x − aᵢ) over known points, or a multiple of known primes).  A ``seed`` makes
the points and the primes reproducible, and so does the environment variable
``GRASPSYM_SEED`` (an integer) for every call that gives none.
"""
from __future__ import annotations

import os
import random
from typing import NamedTuple

import sympy as sp  # noqa: F401  (the doctests use sp)

from ..errors import InexactInput, InputError, InputTypeError
from .entries import as_nonneg_int, float_in, has_floats, matrix_of, shown_float
from .polymatrix import ModPoint, PolyMatrix, mod_point

__all__ = ["rank", "generic_rank", "Pivots", "drawn", "det_mod", "SEED_VARIABLE"]

#: the environment variable that fixes every draw the exact engine makes without a ``seed`` (an integer)
SEED_VARIABLE = "GRASPSYM_SEED"


def _environment_seed():
    text = os.environ.get(SEED_VARIABLE)
    if text is None or not text.strip():
        return None
    try:
        return int(text.strip())
    except ValueError:
        raise InputError(f"{SEED_VARIABLE}: expected an integer (a seed for reproducible draws), got "
                         f"{text!r}") from None


def _urandom64() -> int:
    """64 bits from ``os.urandom`` (the operating system's generator; ``secrets`` would load OpenSSL for it)."""
    return int.from_bytes(os.urandom(8), "big")


#: the primes' salt of the calls without a seed: drawn once per process (or GRASPSYM_SEED's)
_PROCESS_SALT = _urandom64()


def drawn(seed=None) -> tuple:
    """``(seed, salt)`` for one exact computation: the points' seed and the primes' salt.

    With a ``seed`` (an integer), both are that seed: the computation is reproducible.  Without
    one, ``GRASPSYM_SEED`` when it is set, else a fresh seed from ``os.urandom`` and the salt this
    process drew once (so its primes are computed once per ring).

    >>> drawn(7)
    (7, 7)
    """
    if seed is None:
        seed = _environment_seed()
        if seed is None:
            return _urandom64(), _PROCESS_SALT
    if isinstance(seed, bool) or not isinstance(seed, int):
        raise InputTypeError(f"seed: expected an integer or None, got {seed!r} ({type(seed).__name__})")
    return seed, seed


class Pivots(NamedTuple):
    """The rank at a point and where it was found: a non-singular block ``rows × cols``.

    ``tail_cols``, ``tail_rows``: the last independent columns and rows at the same point (searched from
    the end), or None when not asked for; any of the two column sets with any of the two row sets is a
    non-singular block too (independent rows and independent columns of a matrix of rank r meet in an
    invertible r x r block).  A serial chain's minors on its last joints depend on fewer angles
    (:func:`~graspsym.algebra.blocks.block_kernel` chooses among them)."""

    rank: int
    cols: list
    rows: list
    tail_cols: list | None = None
    tail_rows: list | None = None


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


def det_mod(M, P: int) -> int:
    """The determinant of a square matrix of residues modulo the prime P (Gaussian elimination)."""
    M = [list(row) for row in M]
    r, out = len(M), 1
    for k in range(r):
        piv = next((i for i in range(k, r) if M[i][k] % P), None)
        if piv is None:
            return 0
        if piv != k:
            M[k], M[piv] = M[piv], M[k]
            out = -out
        out = out * M[k][k] % P
        inv = pow(M[k][k], -1, P)
        for i in range(k + 1, r):
            f = M[i][k] * inv % P
            if f:
                M[i] = [(x - f * y) % P for x, y in zip(M[i], M[k])]
    return out % P


def _pivots_exact(pm: PolyMatrix) -> tuple:
    """Pivot columns and rows of a matrix of rationals."""
    Mp = pm.at()
    _, col_piv = Mp.rref()
    _, row_piv = Mp.transpose().rref()
    return list(col_piv), list(row_piv)


def _pivots_mod(pm: PolyMatrix, point: ModPoint, tail: bool = False) -> tuple:
    """Pivot columns and rows at a point over GF(P): a fraction of the cost of exact rationals
    (``tail``: also the last independent columns and rows, else None)."""
    M = pm.at_mod(point)
    rows = independent(M, point.P)
    cols = [list(col) for col in zip(*M)] if M else []
    first = independent(cols, point.P) if M else []
    if not (tail and M):
        return first, rows, None, None
    last = lambda vectors: sorted(len(vectors) - 1 - j for j in independent(vectors[::-1], point.P))
    return first, rows, last(cols), last(M)


def generic_rank(pm: PolyMatrix, trials: int, seed: int, salt: int = 0, tail: bool = False) -> Pivots:
    """The largest rank over ``trials`` random points (stops early at full rank): ``seed`` draws the
    points, ``salt`` the primes (:func:`drawn`); ``tail`` asks for :attr:`Pivots.tail_cols` and ``tail_rows``."""
    full = min(pm.shape)
    if not pm.ctx.gens:
        cols, rows = _pivots_exact(pm)
        return Pivots(len(cols), cols, rows)
    rng = random.Random(seed)
    best = Pivots(-1, [], [])
    for trial in range(max(1, trials)):
        cols, rows, last_cols, last_rows = _pivots_mod(pm, mod_point(pm.ctx, rng, seed + trial, salt), tail)
        if len(cols) > best.rank:
            best = Pivots(len(cols), cols, rows, last_cols, last_rows)
        if best.rank == full:
            break
    return best


def refuse_floats(M, name: str = "M") -> None:
    """Exact routines take exact entries; measured data goes to ``numeric_rank`` (the entry is named)."""
    if has_floats(M):
        k, x = next((k, x) for k, x in enumerate(M.flat()) if float_in(x) is not None)
        f = shown_float(float_in(x))
        got = f"the floating-point number {f}" if x.is_Float else f"{x}, which holds the floating-point number {f}"
        raise InexactInput(f"{name}[{k // M.cols}, {k % M.cols}]: expected exact entries (integers, rationals, "
                           f"symbols, sqrt, sin/cos), got {got}: use numeric_rank(M, rtol=...) from "
                           "graspsym.numeric for measured data, or write the number exactly "
                           f"(sympy.Rational('{f}'), sympy.nsimplify)")


def rank(M, trials: int = 3, seed: int | None = None) -> int:
    """Generic rank of an exact (symbolic or numeric) matrix.

    The maximum rank over ``trials`` random points of the trigonometric
    circles over GF(P), P a large prime at which every algebraic constant has
    an image; it stops early at full rank.  A non-vanishing minor proves the
    generic rank from below; the upper bound holds with overwhelming
    probability (CONVENTIONS.md, "Exactness"); :func:`nullspace` proves it.

    Parameters
    ----------
    M : sympy.Matrix (m x n)
        Exact entries: polynomials in sin/cos of its symbols, the symbols and
        square roots of integers.  Float entries are refused (use
        :func:`graspsym.numeric.numeric_rank`).
    trials : int
        Number of random points.
    seed : int, optional
        Makes the points reproducible; without it they are drawn from
        ``os.urandom`` (or from ``GRASPSYM_SEED`` when that is set).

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
    trials = as_nonneg_int(trials, "trials")
    seed, salt = drawn(seed)
    return generic_rank(PolyMatrix.from_matrix(M), trials, seed, salt).rank
