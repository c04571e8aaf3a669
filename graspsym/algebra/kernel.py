"""Kernels in the ring, and their verification.

A kernel vector solves the pivot block fraction-free: for a free column f,
``v_f = det M_IC`` and ``v_C = −adj(M_IC) M_If``.  The pivot rows I then
vanish by the adjugate identity; what proves the rank from above is that
every *dependent* row of ``M v`` reduces exactly to zero modulo the circle
relations (:func:`verify`).  All rows are also spot-checked at random points
modulo a large prime (:func:`spot_check`), a safety net against a
programming error in the construction.

Two constructions: :func:`kernel` expands every minor and reduces it; when a
minor would pass ``EXPAND_LIMIT`` terms it keeps them unexpanded
(:class:`~graspsym.algebra.minors.Unexpanded`) instead.
"""
from __future__ import annotations

import random
from dataclasses import dataclass, field

from ..errors import BudgetExceeded, InternalError
from . import minors
from .factor import content_free
from .flintring import force
from .products import product_budget
from .minors import TooBig, Unexpanded, det_tree
from .polymatrix import PolyMatrix, is_one, mod_point
from .rank import generic_rank, independent
from .solve import CRAMER_MAX, solve, solve_in

__all__ = ["Kernel", "kernel", "verify", "spot_check", "VERIFIED"]

VERIFIED = ("exactly: the pivot rows by the adjugate identity (fraction-free solve in the ring), every "
            "dependent row reduced to zero modulo sin²+cos²=1 (or proven a combination of fewer pivot rows, y·M "
            "reduced to zero); all rows spot-checked at 2 random points mod p")


@dataclass
class Kernel:
    """A verified kernel basis in the ring, before it is shown.

    ``vectors``: each a list of ``(numerator, denominator)`` pairs, the
    numerator a ring element, an :class:`Unexpanded` tree or (block solves with
    FLINT) a :class:`~graspsym.algebra.flintring.Pending` one, the denominator a
    ring element (1 except in block solves, where each finger's entries share
    its pivot minor).  ``rank``: the generic rank.  ``pivot_rows``,
    ``pivot_cols``: the non-singular block (empty for block solves).
    ``minors``: factors whose product is the pivot minor (ring elements or
    trees; constants included): the rank can drop only where one vanishes.
    """

    vectors: list
    rank: int
    pivot_rows: list = field(default_factory=list)
    pivot_cols: list = field(default_factory=list)
    minors: list = field(default_factory=list)


def kernel(pm: PolyMatrix, trials: int, seed: int, spot: bool = True, salt: int = 0) -> Kernel:
    """Verified kernel of ``pm``: expanded minors, or unexpanded trees when they grow large.

    ``spot=False`` leaves out the spot check of the pivot rows (:func:`spot_check`), for a caller that
    spot-checks a larger matrix built from this kernel (:func:`~.blocks.block_kernel`: every row of its
    coupling system is a combination of the grasp's rows, which it checks with the finished vectors).
    ``seed`` draws the points, ``salt`` the primes (:func:`~.rank.drawn`).
    """
    R = pm.ring
    try:
        return _expanded(pm, trials, seed, spot, salt)
    except TooBig:
        # expanded minors would be products of many large entries: keep them as trees
        k = _structured(pm, trials, seed, salt)
        k.vectors = [[(R.zero if (not isinstance(x, Unexpanded) and not x) else x, R.one) for x in v]
                     for v in k.vectors]
        if spot and not spot_check(pm, k.vectors, seed, salt=salt):       # pragma: no cover - safety net
            raise InternalError("nullspace: could not verify a kernel basis; please report this matrix")
        return k


def _solved_vectors(pm: PolyMatrix, piv, limit) -> tuple:
    """Kernel vectors from the pivot block ``piv`` (fraction-free), and the block's determinant."""
    n, R, ctx = pm.shape[1], pm.ring, pm.ctx
    cols, rows = piv.cols, piv.rows
    free = [j for j in range(n) if j not in cols]
    block = [[pm.rows[i][j] for j in cols] for i in rows]
    if free and piv.rank > 0:
        X, den = solve(block, [[-pm.rows[i][j] for j in free] for i in rows], ctx, limit)
        vectors = []
        for k, f in enumerate(free):
            vec = [R.zero] * n
            for i, j in enumerate(cols):
                vec[j] = X[i][k]
            vec[f] = den
            vectors.append(content_free(vec, R) if ctx.gens else vec)
        return vectors, den
    if free:                       # rank 0: the unit vectors
        return [[R.one if j == f else R.zero for j in range(n)] for f in free], R.one
    if piv.rank > 0:               # full column rank: the pivot minor is the block's determinant
        _, den = solve(block, [[R.zero] for _ in rows], ctx, limit)
        return [], den
    return [], R.one


def _expanded(pm: PolyMatrix, trials: int, seed: int, spot: bool = True, salt: int = 0) -> Kernel:
    """:func:`kernel` with every minor expanded and reduced; raises TooBig past EXPAND_LIMIT terms."""
    R = pm.ring
    limit = minors.EXPAND_LIMIT if pm.ctx.gens else None
    for attempt in range(4):
        piv = generic_rank(pm, trials + 2 * attempt, seed + attempt, salt)
        vectors, den = _solved_vectors(pm, piv, limit)
        pairs = [[(x, R.one) for x in v] for v in vectors]
        # pivot rows vanish by the adjugate identity; the dependent rows are what prove rank <= r
        dependent = [i for i in range(pm.shape[0]) if i not in piv.rows]
        if verify(pm, pairs, dependent) and (not spot or spot_check(pm, pairs, seed + attempt, salt=salt)):
            return Kernel(pairs, piv.rank, piv.rows, piv.cols, [den])
    raise InternalError("nullspace: could not verify a kernel basis; please report this matrix")  # pragma: no cover


def _structured(E: PolyMatrix, trials: int, seed: int, salt: int = 0) -> Kernel:
    """Kernel of E with entries as unexpanded minors (vectors of entries, not yet pairs).

    Cramer on a non-singular pivot block I × C: for each free column f,
    ``s_f = det E_IC`` and ``s_C[i] = det(E_IC with column i := −E_If)``; the
    pivot rows vanish by the Laplace identity (a determinant with a repeated
    row).  Dependent rows are checked exactly on the expanded products, in the
    context's arithmetic (FLINT when it is on, as :func:`verify`): for a
    rank-deficient matrix such as two contacts' G (6×6, rank 5) the unreduced
    expansion of the minors is most of the work, and in SymPy's ring it took
    30-40x longer (issue 34).
    """
    for attempt in range(4):
        out = _structured_attempt(E, trials + 2 * attempt, seed + attempt, salt)
        if out is not None:
            return out
    raise InternalError("nullspace: could not verify a kernel basis; please report this matrix")  # pragma: no cover


def _structured_attempt(E: PolyMatrix, trials: int, seed: int, salt: int = 0) -> Kernel | None:
    R = E.ring
    # each row divided by the gcd of its entries (the kernel is unchanged; the minors shrink)
    E = PolyMatrix.from_rows([content_free(row, R) for row in E.rows], E.ctx)
    m = E.shape[1]
    piv = generic_rank(E, trials, seed, salt)
    cols, rows = piv.cols, piv.rows
    free = [j for j in range(m) if j not in cols]
    block = [[E.rows[i][j] for j in cols] for i in rows]
    den = det_tree(block)
    short = short_vectors(E, rows, cols, free, seed, salt) if free else {}
    vectors = []
    for f in free:
        if f in short:
            continue
        vec = [0] * m
        vec[f] = den
        neg = [-E.rows[i][f] for i in rows]      # one column −E_If for every minor (the same leaves, evaluated once)
        for a, c in enumerate(cols):
            Ma = [list(row[:a]) + [x] + list(row[a + 1:]) for x, row in zip(neg, block)]
            vec[c] = det_tree(Ma)
        vectors.append(vec)
    dependent = [i for i in range(E.shape[0]) if i not in rows] if vectors else []
    if dependent:                           # the rows proven combinations of fewer pivot rows need no expansion
        proven = combinations_proven(E, rows, cols, dependent, seed, salt)
        dependent = [d for d in dependent if d not in proven]
        if not dependent:
            return Kernel(_in_order(free, short, vectors), piv.rank, rows, cols, [den])
    F = E.ctx.arith()                       # FLINT when it is on: the minors expanded there, not in SymPy's ring
    for vec in vectors if dependent else []:
        memo = {}
        expanded = [None if not x else x.expanded_in(F, memo) if isinstance(x, Unexpanded) else
                    F.one * x if isinstance(x, int) else F.to(x) for x in vec]       # det of an empty block: 1
        for i in dependent:
            acc = F.zero
            for a, x in zip(E.rows[i], expanded):
                if a and x is not None:
                    fa = F.to(a)
                    product_budget(fa, x, "checking a kernel vector")
                    acc += fa * x
            if F.normal(acc):
                return None                 # the point missed the generic rank: try again
    return Kernel(_in_order(free, short, vectors), piv.rank, rows, cols, [den])


def _in_order(free, short, cramer) -> list:
    """The kernel's vectors in the order of the free columns: ``short[f]`` where there is one, else the next
    of ``cramer`` (made in that order for the others)."""
    rest = iter(cramer)
    return [short[f] if f in short else next(rest) for f in free]


def short_vectors(E: PolyMatrix, rows, cols, free, seed: int, salt: int = 0) -> dict:
    """``{f: vector}``: kernel vectors for the free columns that are combinations of a few pivot columns.

    Cramer's vector for free column f has r x r minors in every pivot column; when column f is a
    combination of a few columns S (a dense Jacobian with two parallel joint axes: column 7 = column 3),
    the vector that combines only those, ``v_S = −adj(B) E[R, f]``, ``v_f = det B`` (B = E[R, S], R rows
    independent there), is its content-free part and is found directly: S is read at a point over GF(P)
    (the coefficients of column f over the pivot columns), and E·v = 0 is reduced exactly on every row.
    v_f ≠ 0 and v is zero on the other free columns, so these and Cramer's vectors for the remaining free
    columns are independent: n − r of them, a basis (the rank is proven ≥ r by the pivot minor).  A column
    whose support is more than about half the pivot columns, or missed at the point, or past a limit
    or budget, is left to Cramer's rule: only speed and the form of the basis depend on it.
    """
    F, found = _short_combinations(E, True, cols, rows, free, 130363, seed, salt)
    R, n = E.ring, E.shape[1]
    return {f: content_free([F.back(v[j]) if j in v else R.zero for j in range(n)], R) for f, v in found.items()}


#: the most terms of a minor of a row combination (:func:`combinations_proven`; past it, the dependent rows are
#: multiplied out with the kernel's minors instead): y = det B · y₀, the short null vector y₀ times a minor of
#: the few rows it combines (3 x 3 minors of a dense Jacobian's entries: about 1,000 terms)
COMBINATION_LIMIT = 20_000


def combinations_proven(E: PolyMatrix, rows, cols, dependent, seed: int, salt: int = 0) -> set:
    """The dependent rows proven combinations of a few of the pivot rows, by short left null vectors.

    Every vector the pivot rows annihilate (Cramer's, by the Laplace identity) is then annihilated by such
    a row, which need not be multiplied out with the kernel's minors: for a dense matrix those are r x r
    minors of tens of thousands of terms each (the 6 x 7 of benchmarks/chains.py of rank 5 asks 22 million
    terms), where a row that is ``cos q1 · row_0 + row_1 − 2 sin q2 · row_2`` has a null vector of 3 x 3
    minors.  For each dependent row d: at a point over GF(P) row d is ``Σ λ_i row_i`` over the pivot rows I;
    S, the rows with λ_i ≠ 0, give the block ``B = E[S, C']`` (C' columns independent there);
    ``y_d = det B`` and ``y_S`` solve ``y_S B = −y_d E[d, C']`` fraction-free (Cramer in the context's
    arithmetic, each minor within ``COMBINATION_LIMIT`` terms), and ``y · E = 0`` is reduced exactly on
    every column.  ``y_d`` is non-zero (B is non-singular at the point), so row d is a combination of the
    rows S over the ring's fractions (a domain).  A row whose support is more than about half the pivot rows
    (minors nearly as large as the kernel's: a grasp's 9 x 6 G of rank 6 has supports of 5, and checking
    them cost 5x its old route), missed at the point, or past a limit or budget is left out, for the
    caller's expansion: only speed depends on it.
    """
    return set(_short_combinations(E, False, rows, cols, dependent, 104729, seed, salt)[1])


def _short_combinations(E: PolyMatrix, by_columns: bool, lines, across, targets, offset: int, seed: int,
                        salt: int) -> dict:
    """``(F, {t: v})`` for the targets proven combinations of a few of the pivot ``lines``: ``Σ_l v[l]·line_l = 0``
    over the lines l of v, t among them with ``v[t] ≠ 0``, reduced exactly at every position across.  Lines
    are E's columns (``by_columns``: :func:`short_vectors`) or its rows (:func:`combinations_proven`);
    ``across`` are the pivot positions that decide the coefficients at a point drawn from ``seed + offset``;
    v's entries are elements of F, the context's arithmetic."""
    point = mod_point(E.ctx, random.Random(seed + offset), seed, salt)
    P, M = point.P, E.at_mod(point)
    n_other = E.shape[0] if by_columns else E.shape[1]
    entry = (lambda l, k: E.rows[k][l]) if by_columns else (lambda l, k: E.rows[l][k])
    at = [list(col) for col in zip(*M)] if by_columns else M          # the lines at the point
    coeffs = _row_coefficients([at[l] for l in lines], [at[t] for t in targets], across, P)
    F, found = E.ctx.arith(), {}
    if coeffs is None:
        return F, found
    for t, lam in zip(targets, coeffs):
        S = [l for l, x in zip(lines, lam) if x]
        if 2 * len(S) > len(lines) + 1 or len(S) > CRAMER_MAX:      # minors nearly the kernel's: no gain
            continue
        picked = independent([[at[l][k] for l in S] for k in range(n_other)], P)[:len(S)] if S else []
        if len(picked) < len(S):                        # pragma: no cover - independent at the point
            continue
        try:
            if S:
                X, den = solve_in(F, [[F.to(entry(l, k)) for l in S] for k in picked],
                                  [[F.to(-entry(t, k))] for k in picked], E.ctx, COMBINATION_LIMIT)
            else:
                X, den = [], F.one
            v = {t: den, **{l: x[0] for l, x in zip(S, X) if x[0]}}
            if all(_vanishes(F, [(entry(l, k), x) for l, x in v.items()]) for k in range(n_other)):
                found[t] = v
        except (minors.TooBig, BudgetExceeded):
            continue
    return F, found


def _vanishes(F, pairs) -> bool:
    """Is ``Σ a·x`` over ``pairs`` (a a ring element of the matrix, x an element of F) zero, reduced exactly in F?"""
    acc = F.zero
    for a, x in pairs:
        if a:
            fa = F.to(a)
            product_budget(fa, x, "checking a short null vector")
            acc += fa * x
    return not F.normal(acc)


def _row_coefficients(pivots, others, cols, P):
    """For each row of ``others``: λ with ``Σ λ_i pivots[i] = row`` modulo P (the pivot rows independent on
    ``cols``, which decide λ), or None when the pivot block is singular there."""
    r = len(pivots)
    # Gauss-Jordan on [Bᵀ | rhs], B = pivots on cols (r x r): the unknowns are λ, the equations the columns
    aug = [[pivots[i][c] for i in range(r)] + [row[c] for row in others] for c in cols]
    for k in range(r):
        piv = next((i for i in range(k, r) if aug[i][k] % P), None)
        if piv is None:
            return None
        aug[k], aug[piv] = aug[piv], aug[k]
        inv = pow(aug[k][k], -1, P)
        aug[k] = [x * inv % P for x in aug[k]]
        for i in range(r):
            if i != k and aug[i][k]:
                f = aug[i][k]
                aug[i] = [(x - f * y) % P for x, y in zip(aug[i], aug[k])]
    return [[aug[i][r + t] for i in range(r)] for t in range(len(others))]


def verify(pm: PolyMatrix, vectors, only=None) -> bool:
    """Exact check of M · v = 0 for vectors of (numerator, denominator) ring pairs.

    Each row is multiplied by the product of the distinct denominators it meets
    (per block in a block-angular basis, 1 elsewhere) and reduced exactly, in
    the context's arithmetic (FLINT when it is on).  ``only``: the row indices
    to check (default all).
    """
    R, F = pm.ring, pm.ctx.arith()
    check = range(pm.shape[0]) if only is None else only
    rows = {i: [F.to(a) if a else None for a in pm.rows[i]] for i in check}
    for vec in vectors:
        memo = {}                         # unexpanded entries are expanded once per vector
        vec = [(num.to_ring(R, memo) if isinstance(num, Unexpanded) else num, den) for num, den in vec]
        if not _verify_in(F, rows, vec, R):
            return False
    return True


def _verify_in(F, rows, vec, R) -> bool:
    """:func:`verify` of one vector, rows and entries in the arithmetic F (reduced there)."""
    conv = {}                              # each distinct numerator and denominator converted once
    fvec = []
    for num, den in vec:
        if not num:
            fvec.append(None)
            continue
        fvec.append((F.to(force(num)), den))
    for i, row in rows.items():
        dens = {fvec[j][1] for j, a in enumerate(row) if a is not None and fvec[j] is not None} - {R.one}
        common = F.one
        for dd in dens:
            if dd not in conv:
                conv[dd] = F.to(dd)
            product_budget(common, conv[dd], "checking a kernel vector")
            common = common * conv[dd]
        acc = F.zero
        for j, a in enumerate(row):
            if a is not None and fvec[j] is not None:
                num, den = fvec[j]
                scale = common if is_one(den) else F.div_exact(common, conv[den])
                product_budget(a, num, "checking a kernel vector")
                t = a * num
                product_budget(t, scale, "checking a kernel vector")
                acc += t * scale
        if F.normal(acc):
            return False
    return True


def _values_at(point, vectors, cache, memo):
    """The vectors' entries at a modular point, or None when a denominator vanishes there."""
    P = point.P
    vals = []
    for vec in vectors:
        v = []
        for num, den in vec:
            lazy = isinstance(num, Unexpanded)
            if not lazy and not num:
                v.append(0)
                continue
            if den not in cache:                 # the inverse of its value (None where it vanishes)
                d = point.value(den)
                cache[den] = pow(d, -1, P) if d else None
            if cache[den] is None:
                return None
            x = num.value(point.value, P, memo) if lazy else point.value(num)
            v.append(x * cache[den] % P)
        vals.append(v)
    return vals


def spot_check(pm: PolyMatrix, vectors, seed: int, points: int = 2, salt: int = 0) -> bool:
    """M · v ≡ 0 for every row at ``points`` random points over GF(P) (a safety net, not a proof).

    The rows a solve makes zero by the adjugate identity need no symbolic
    check; this catches a programming error in that construction with
    probability about 1 − deg/P per point.
    """
    if not pm.ctx.gens:
        return verify(pm, vectors)
    rng = random.Random(seed + 7919)
    done = 0
    for trial in range(4 * points):
        point = mod_point(pm.ctx, rng, seed + trial, salt)
        vals = _values_at(point, vectors, {}, {})
        if vals is None:
            continue
        rows = [[(j, a) for j, a in enumerate(row) if a] for row in pm.at_mod(point)]     # a grasp's are sparse
        for v in vals:
            for row in rows:
                if sum(a * v[j] for j, a in row) % point.P:
                    return False
        done += 1
        if done == points:
            return True
    return verify(pm, vectors)          # a denominator vanished at every point tried: check exactly
