"""Kernels of block-angular matrices, block by block.

A grasp's constraint matrix is block-angular: each finger's rows touch its
own joint columns and the shared object twist.  :func:`block_kernel` solves
each block's private pivots fraction-free in the block's own small ring;
the rows left over give constraints on the shared columns alone (the
coupling system), solved last by :func:`~graspsym.algebra.kernel.kernel`.
When the coupling rows belong to different fingers, their minors stay
unexpanded, which is what keeps a three-finger soft-contact grasp at a
fraction of a second instead of minutes.
"""
from __future__ import annotations

import random
from dataclasses import dataclass, field

from .factor import cancel_in, content_free_in
from .flintring import FlintRing, pending, used_generators
from .products import product_budget
from .frames import turned_rows
from .kernel import Kernel, kernel, spot_check
from .minors import Unexpanded
from .polymatrix import PolyMatrix, mod_point
from .rank import det_mod, generic_rank
from .solve import solve_in

__all__ = ["block_kernel"]


@dataclass
class _Block:
    """One block solved: pivot columns, free private columns, X (pivots in terms of the rest), den."""

    cols: list
    free: list
    X: list | None                 # in the block's arithmetic (its FLINT subring when FLINT is on)
    den: object                    # a ring element (the block's pivot minor)
    arith: object = None           # the block's arithmetic
    den_in: object = None          # den in that arithmetic
    cramer: tuple | None = None    # (cofactors, right-hand sides) in F: X[a][b] = Σ_j B[j][b] cof[j][a]
    converted: dict = field(default_factory=dict, repr=False)

    def held(self, a, b):
        """X[a][b] as a leaf of an unexpanded entry: still in the block's arithmetic (a
        :class:`~graspsym.algebra.flintring.Pending` when FLINT is on), one object for every shared motion
        (a spot check evaluates each leaf once per point, from its FLINT form; showing factors it there)."""
        out = self.converted.get((a, b))
        if out is None:
            out = self.converted[(a, b)] = pending(self.arith, self.X[a][b])
        return out

    def shown(self, a, b):
        """X[a][b] as a kernel entry: Cramer's products Σ_j B[j][b]·cof[j][a] kept unexpanded where
        :meth:`_cramer_entries` chose them (each factor small, factored alone when shown: a twisted 6R finger's
        entries of 600 terms are sums of three products of a 2 x 2 cofactor and a Jacobian entry), else
        :meth:`held`.  The same value: X[a][b] is that sum in normal form."""
        key = (a, b, "cramer")
        out = self.converted.get(key)
        if out is None:
            out = self.held(a, b)
            if (a, b) in self._cramer_entries():
                cof, B = self.cramer
                out = Unexpanded([(1, (self._leaf(("B", j, b), B[j][b]), self._leaf(("cof", j, a), cof[j][a])))
                                  for j in range(len(B)) if B[j][b] and cof[j][a]])
            self.converted[key] = out
        return out

    def _cramer_entries(self) -> set:
        """The entries (a, b) of more than :data:`EXPANDED` terms shown as Cramer's products: those whose products'
        leaves not yet shown have no more terms than the expanded entry (a one-term right-hand side counts none),
        chosen until none is left (a cofactor recurs in the entry of every right-hand side, and is shown once:
        a twisted soft finger's 28 entries of 170-590 terms are 16 cofactors of 26-231 terms, mostly shown
        already when an entry cancels part of its products)."""
        hit = self.converted.get("cramer entries")
        if hit is None:
            hit, counted, left = set(), set(), []
            cof, B = self.cramer if self.cramer is not None else ((), ())
            for a, row in enumerate(self.X if self.cramer is not None else ()):
                for b, x in enumerate(row):
                    js = [j for j in range(len(B)) if B[j][b] and cof[j][a]]
                    leaves = [(("B", j, b), len(B[j][b]) if len(B[j][b]) > 1 else 0) for j in js] + \
                        [(("cof", j, a), len(cof[j][a])) for j in js]
                    if len(x) > EXPANDED:
                        left.append(((a, b), len(x), leaves))
            while left:
                chosen = [t for t in left if sum(n for k, n in t[2] if k not in counted) <= t[1]]
                for ab, _, leaves in chosen:
                    hit.add(ab)
                    counted.update(k for k, _ in leaves)
                left = [t for t in left if t[0] not in hit] if chosen else []
            self.converted["cramer entries"] = hit
        return hit

    def _leaf(self, key, x):
        """x (of F) as one leaf object for every entry it occurs in."""
        out = self.converted.get(key)
        if out is None:
            out = self.converted[key] = pending(self.arith, x)
        return out

    def entry_in(self, a, b, G):
        """X[a][b] in the arithmetic G, the full ring's that the block's ring is cut from (relabelled in C
        under FLINT, no PolyElement between), once for every shared motion."""
        key = (a, b, "full")
        out = self.converted.get(key)
        if out is None:
            x = self.X[a][b]
            out = G.relabel(self.arith, x) if isinstance(G, FlintRing) else G.to(self.arith.back(x))
            self.converted[key] = out
        return out


#: a block's kernel entry with more terms than this is shown as Cramer's products where they are smaller
EXPANDED = 64


class _Unlucky(Exception):
    """A random point missed a block's generic rank: solve the whole matrix instead."""


def _solve_block(pm: PolyMatrix, rows_k, priv, shared, trials, seed, salt) -> tuple:
    """``(_Block, coupling rows)``: the block's pivots solved, and its residual rows on the shared columns."""
    R, ctx = pm.ring, pm.ctx
    sub = PolyMatrix.from_rows([[pm.rows[i][j] for j in priv] for i in rows_k], ctx)
    # the block's arithmetic: FLINT's ring of the generators its rows use (a finger's angles and the constants)
    F = ctx.arith([pm.rows[i][j] for i in rows_k for j in priv + shared if pm.rows[i][j]])
    conv = {}

    def at(i, j):                                          # entries in F's arithmetic, each converted once
        if (i, j) not in conv:
            conv[(i, j)] = F.to(pm.rows[i][j])
        return conv[(i, j)]
    for i in rows_k:                                       # (their FLINT forms evaluate the points below, in C)
        for j in priv:
            if pm.rows[i][j]:
                at(i, j)
    piv = generic_rank(sub, trials, seed, salt, tail=True)
    if piv.rank == 0:
        F = ctx.arith()
        return _Block([], list(priv), None, R.one, F, F.one), [[pm.rows[i][j] for j in shared] for i in rows_k]
    rows, cols = _pivot_block(sub, piv, seed, salt)
    Ik, Ck = [rows_k[i] for i in rows], [priv[c] for c in cols]
    Fk = [j for j in priv if j not in Ck]
    rhs_cols = Fk + shared
    if len(Ik) == len(rows_k) >= 3 and isinstance(F, FlintRing):     # no dependent rows: turn them back
        _turn_back(F, ctx, at, conv, Ik, Ck, rhs_cols)
    B, keep = [[-at(i, j) for j in rhs_cols] for i in Ik], []
    X, d = solve_in(F, [[at(i, j) for j in Ck] for i in Ik], B, ctx, keep=keep)
    coupling = []
    for i in (i for i in rows_k if i not in Ik):       # residual of a dependent row after substituting the pivots
        res = []
        for b, j in enumerate(rhs_cols):
            acc = F.zero
            if pm.rows[i][j]:
                product_budget(d, at(i, j), "a block's residual row")
                acc = d * at(i, j)
            for a, c in enumerate(Ck):
                if pm.rows[i][c] and X[a][b]:
                    product_budget(at(i, c), X[a][b], "a block's residual row")
                    acc += at(i, c) * X[a][b]
            res.append(F.normal(acc))
        if any(res[: len(Fk)]):
            raise _Unlucky
        coupling.append([F.back(x) for x in res[len(Fk):]])
    # X stays in F: the shared columns' entries are only ever used there (in _follow)
    return _Block(Ck, Fk, X, F.back(d), F, d, (keep[0], B) if keep else None), coupling


def _turn_back(F, ctx, at, conv, rows, pivots, rest) -> None:
    """The block's rows, where three of them turn with an angle, turned back into the frame of the pivot joints
    (:mod:`.frames`): ``conv`` (the entries in F by (row, column)) updated in place."""
    cols = list(pivots) + list(rest)
    m = sum(1 for i in F.gens_idx if i < len(ctx.pairs))
    found = turned_rows(F, [[at(i, j) for j in cols] for i in rows], list(range(len(pivots))), m)
    if found is None:
        return
    which, turned = found
    for k, r in enumerate(which):
        for j, x in zip(cols, turned[k]):
            conv[(rows[r], j)] = x


def _pivot_block(sub: PolyMatrix, piv, seed: int, salt: int) -> tuple:
    """``(rows, cols)`` of a block's pivots: its first independent rows and columns, or its last where the
    pivot minor then depends on fewer angles.

    Any of them are non-singular together (:class:`~.rank.Pivots`).  Every entry of the block's kernel is
    a minor over the pivot columns and one more, so a pivot minor in fewer variables makes a smaller
    basis.  A serial chain's minors on its last joints depend only on the angles after the first of them
    (a minor of the tip's Jacobian is the same in every frame): for a 6R chain with twisted axes the last
    three columns' minor depends on 2 angles and has 8 terms, the first three's on 5 with 323, and the
    kernel has a quarter of the terms; its transpose (N(Jᵀ)) has the joints as rows.  The angles a
    minor depends on are read modulo a prime: its values at a random point and at that point with one
    angle drawn anew differ (the normal form is unique; equal values for an angle it has happen with
    probability about deg/P, and would only make the choice less good).  A tie keeps the first.
    """
    options = []
    for rc in ((r, c) for r in (piv.rows, piv.tail_rows or piv.rows) for c in (piv.cols, piv.tail_cols or piv.cols)):
        if rc not in options:
            options.append(rc)
    if len(options) == 1:
        return options[0]
    ctx = sub.ctx
    k = len(ctx.pairs)
    used = used_generators([x for row in sub.rows for x in row if x])
    variables = sorted({(i, i + k) if i < k else (i - k, i) for i in used if i < 2 * k})      # the angles
    rng = random.Random(seed + 104729)
    base = mod_point(ctx, rng, seed, salt)
    points = [base] + [base.varied(rng, v) for v in variables]
    values = [sub.at_mod(pt) for pt in points]
    P = base.P

    def count(rc):
        rows, cols = rc
        dets = [det_mod([[M[i][j] for j in cols] for i in rows], P) for M in values]
        return sum(1 for d in dets[1:] if d != dets[0])
    return min(options, key=count)          # min keeps the first of equal counts


def _follow(s, blocks, n, shared, R, ctx) -> list:
    """A shared motion ``s`` with every block following: ``x_C = N_k / d_k``, ``N_k = X_k[:, shared] s``."""
    vec = [(R.zero, R.one)] * n
    for j, x in zip(shared, s):
        vec[j] = (x, R.one)
    lazy = any(isinstance(x, Unexpanded) for x in s)
    # a constant shared motion (no coupling rows) keeps N_k in the finger's own variables: its ring,
    # no reduction (constants times normal forms), and a cheap gcd to cancel with d_k
    constant = (not ctx.gens) or (not lazy and all(x.is_ground for x in s))
    if not lazy:
        # s in the arithmetic the products run in, once for every block: a constant s_b as a scalar (converting
        # it into each finger's ring was a third of this loop), else in the full ring's, which every block shares
        full = ctx.arith()
        sb = [full.scalar(x.LC) if x else None for x in s] if constant and ctx.gens else [full.to(x) for x in s]
    for blk in blocks:
        if blk.X is None:
            continue
        nf = len(blk.free)
        if lazy:                  # N_k = Σ_b X_k[a, b] s_b, with the s_b trees shared
            for a, c in enumerate(blk.cols):
                terms = [(1, (blk.shown(a, nf + b), x)) for b, x in enumerate(s)
                         if blk.X[a][nf + b] and (isinstance(x, Unexpanded) or x)]
                vec[c] = (Unexpanded(terms) if terms else R.zero, blk.den)
            continue
        F = blk.arith
        G = F if constant else full
        Nk = []
        for a in range(len(blk.cols)):
            acc = G.zero
            for b, x in enumerate(s):
                if x and blk.X[a][nf + b]:
                    xab = blk.X[a][nf + b] if G is F else blk.entry_in(a, nf + b, G)
                    if not constant:                  # (a constant s_b is a scalar)
                        product_budget(xab, sb[b], "a block following a shared motion")
                    acc += xab * sb[b]
            Nk.append(acc if constant else G.normal(acc))
        if constant and ctx.gens:
            Nk, dk = cancel_in(F, Nk, blk.den_in)
            Nk = _cramer_form(blk, s, nf, Nk) if dk is blk.den_in else Nk
            dk = blk.den if dk is blk.den_in else F.back(dk)
        else:                                 # (a matrix of numbers: its elements are rationals)
            Nk, dk = (Nk if constant else _products_form(blk, s, nf, Nk)), blk.den
        for c, x in zip(blk.cols, Nk):
            vec[c] = (x if isinstance(x, Unexpanded) else pending(G, x) if x else R.zero, dk)
    return vec


def _products_form(blk, s, nf, Nk) -> list:
    """``Nk`` (Σ_b X[a, nf + b]·s_b, normal forms) with each entry of more than :data:`EXPANDED` terms kept as that
    unexpanded sum where its leaves (X's entries as :meth:`_Block.shown`, and s's, each one object however many
    entries read it) have no more terms: a BarrettHand finger following its coupled motion has entries of
    1,500 terms that are sums of two products of about 110 and 60."""
    out = []
    for a, x in enumerate(Nk):
        bs = [b for b, y in enumerate(s) if y and blk.X[a][nf + b]]
        if len(x) > EXPANDED and sum(len(blk.X[a][nf + b]) + len(s[b]) for b in bs) <= len(x):
            x = Unexpanded([(1, (blk.shown(a, nf + b), s[b])) for b in bs])
        out.append(x)
    return out


def _cramer_form(blk, s, nf, Nk) -> list:
    """``Nk`` (Σ_b s_b X[a, nf + b] for a constant, integral shared motion s) with each entry whose X's are shown
    as Cramer's products (:meth:`_Block.shown`) kept as their unexpanded sum."""
    coeffs = [(b, x.LC) for b, x in enumerate(s) if x]
    if not all(c.denominator == 1 for _, c in coeffs):
        return Nk
    out = []
    for a, x in enumerate(Nk):
        parts = [(int(c.numerator), blk.shown(a, nf + b)) for b, c in coeffs if blk.X[a][nf + b]]
        out.append(Unexpanded([(c, (t,)) for c, t in parts]) if x and any(isinstance(t, Unexpanded) for _, t in parts)
                   else x)
    return out


def block_kernel(pm: PolyMatrix, blocks, trials: int, seed: int, salt: int = 0) -> Kernel:
    """Kernel of a block-angular matrix, eliminating block by block.

    ``blocks`` lists ``(rows, private_cols)``; the columns in no block are
    shared.  Falls back to :func:`kernel` of the whole matrix when a random
    point misses a block's generic rank.
    """
    R, ctx = pm.ring, pm.ctx
    n = pm.shape[1]
    in_block = {j for _, cols in blocks for j in cols}
    shared = [j for j in range(n) if j not in in_block]
    solved, coupling, covered = [], [], set()
    block_seed = seed
    try:
        for rows_k, priv in blocks:
            covered |= set(rows_k)
            if not priv:
                coupling += [[pm.rows[i][j] for j in shared] for i in rows_k]
                continue
            blk, rows = _solve_block(pm, rows_k, priv, shared, trials, block_seed, salt)
            block_seed += 1
            solved.append(blk)
            coupling += rows
    except _Unlucky:
        return kernel(pm, trials, seed, salt=salt)
    coupling += [[pm.rows[i][j] for j in shared] for i in range(pm.shape[0]) if i not in covered]
    coupling = [row for row in coupling if any(row)]                  # a ring element is false when zero
    minors = [blk.den for blk in solved]
    if coupling:
        # rows in different fingers' variables: if their minors grow large, kernel() keeps them unexpanded;
        # its dependent rows are reduced exactly there, all of E's rows spot-checked with the whole below
        E = kernel(PolyMatrix.from_rows(coupling, ctx), trials, block_seed, spot=False, salt=salt)
        shared_basis = [[x for x, _ in v] for v in E.vectors]
        minors += E.minors
    else:
        shared_basis = [[R.one if a == b else R.zero for a in range(len(shared))] for b in range(len(shared))]
    vectors = []
    for blk in solved:                     # motions of one block, the shared columns at rest (in its arithmetic)
        F = blk.arith
        for b, f in enumerate(blk.free):
            vec = {f: blk.den_in}
            for a, c in enumerate(blk.cols):
                vec[c] = blk.X[a][b]
            keys = sorted(vec)              # column order: content_free fixes the sign of the first entry
            plain = [vec[j] for j in keys]
            vals = content_free_in(F, plain) if ctx.gens else plain
            full = [(R.zero, R.one)] * n
            for j, x in zip(keys, vals):
                full[j] = (pending(F, x) if x else R.zero, R.one)
            if vals is plain and ctx.gens:  # no common factor taken out: large entries as Cramer's products
                for a, c in enumerate(blk.cols):
                    if blk.X[a][b]:
                        full[c] = (blk.shown(a, b), R.one)
            vectors.append(full)
    vectors += [_follow(s, solved, n, shared, R, ctx) for s in shared_basis]
    # every row is zero by construction: pivot rows by each block's adjugate identity, dependent
    # rows because their residuals form E and E·s = 0 was verified; spot-check the whole
    if not spot_check(pm, vectors, seed, salt=salt):         # pragma: no cover - safety net
        return kernel(pm, trials, seed, salt=salt)
    return Kernel(vectors, n - len(vectors), [], [], minors)
