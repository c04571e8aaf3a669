"""Verified nullspaces of exact symbolic matrices: :func:`nullspace` and its result :class:`Nullspace`.

Free columns are those off a pivot block found at a random circle point;
each basis vector solves the block fraction-free in the ring
(:mod:`~graspsym.algebra.kernel`, or block by block for a block-angular matrix,
:mod:`~graspsym.algebra.blocks`), is verified, and is shown factored: after
reduction every ``s`` has degree ≤ 1, so most entries split with one gcd
(:func:`~graspsym.algebra.factor.factor`).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ..errors import InputError, InputTypeError
from . import flintring
from .blocks import block_kernel
from .entries import as_nonneg_int, matrix_of
from .factor import trig_factors, trig_factors_in
from .fourier import MAX_TERMS, minus_sign, shown as _short
from .kernel import VERIFIED, Kernel, kernel
from .minors import Unexpanded
from .polymatrix import PolyMatrix, is_one
from .rank import drawn, refuse_floats

__all__ = ["Nullspace", "nullspace"]


@dataclass
class Nullspace:
    """A verified nullspace basis of an m x n matrix M.

    Attributes
    ----------
    basis : list of n x 1 sympy.Matrix
        Columns spanning N(M) for generic values of the symbols; entries
        polynomial (or, in block solves, rational) in sin/cos and the symbols,
        factored.
    rank : int
        Generic rank; ``len(basis) == ncols - rank``.
    ncols : int
        n.
    pivot_rows, pivot_cols : lists of int
        The non-singular block used (empty for block-angular solves).
    pivot_minor : sympy expression
        Factored determinant (up to a constant) of the pivot block: the rank
        can drop only where it vanishes (necessary, not sufficient).  For a
        block-angular solve, the product of every block's and the coupling
        system's minors.  For a matrix of numbers, the determinant itself.
    row_denominators : list of sympy expressions
        Factors rows were multiplied by to clear their denominators (≠ 1 only).
    verified : str
        How ``M * basis == 0`` was checked.
    minor_factors : list of (expression, multiplicity)
        The irreducible factors of ``pivot_minor`` (constants dropped).
    singular_values, threshold
        For a numeric (SVD) nullspace only: the singular values, largest first,
        and the cut-off that decided the rank (σ counts when σ > threshold).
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
    singular_values: tuple = ()
    threshold: float | None = None

    @property
    def nullity(self) -> int:
        """n − rank = len(basis)."""
        return self.ncols - self.rank

    def matrix(self) -> sp.Matrix:
        """The basis as the columns of one n x nullity matrix."""
        return sp.Matrix.hstack(*self.basis) if self.basis else sp.zeros(self.ncols, 0)


def nullspace(M, trials: int = 3, seed: int | None = None, factor: bool = True, blocks=None) -> Nullspace:
    """Verified generic nullspace basis of an exact symbolic matrix.

    Checked: pivot rows vanish by the adjugate identity, every dependent row
    of ``M * v`` reduces exactly to zero modulo the circle relations, and all
    rows are spot-checked modulo a large prime (``Nullspace.verified`` says
    so).  Minors past ``EXPAND_LIMIT`` terms stay unexpanded.

    Parameters
    ----------
    M : sympy.Matrix (m x n)
        Exact entries (floats are refused: see :func:`graspsym.numeric.numeric_rank`).
    trials : int
        Random points for the rank.
    seed : int, optional
        Makes the points (and so the pivots chosen) reproducible; without it they are drawn from
        ``os.urandom`` (or ``GRASPSYM_SEED``).  The result is proven either way.
    factor : bool
        Show entries factored (default) or expanded.
    blocks : list of (rows, private_cols), optional
        The blocks of a block-angular matrix (a grasp, finger by finger: each
        block's rows touch only its private columns and the shared ones);
        much faster for grasps with many fingers.

    Returns
    -------
    Nullspace
        ``basis``: ``n - rank`` column vectors (n x 1) with ``M * v = 0``; ``rank``;
        ``pivot_minor`` and ``minor_factors``: where the rank can drop.

    >>> q = sp.Symbol('q')
    >>> M = sp.Matrix([[sp.sin(q)**2 + sp.cos(q)**2 - 1, 0], [0, 1]])
    >>> nullspace(M).basis
    [Matrix([
    [1],
    [0]])]
    """
    given = M
    M = matrix_of(M)
    refuse_floats(M)
    trials, blocks = as_nonneg_int(trials, "trials"), _blocks(blocks, M.shape)
    with flintring.memo():             # the FLINT forms the conversion builds serve the solve
        return _solved(PolyMatrix.from_matrix(M), trials, seed, factor, blocks, given)


def _blocks(blocks, shape) -> list | None:
    """``blocks`` checked: pairs (rows, private columns) of indices into a matrix of ``shape``."""
    if blocks is None:
        return None
    if not isinstance(blocks, (list, tuple)):
        raise InputTypeError(f"blocks: expected a list of (rows, private_cols), got {type(blocks).__name__}")
    for k, blk in enumerate(blocks):
        if not (isinstance(blk, (list, tuple)) and len(blk) == 2
                and all(isinstance(ix, (list, tuple, range)) for ix in blk)):
            raise InputTypeError(f"blocks[{k}]: expected a pair (rows, private_cols) of index lists, got {blk!r}"[:200])
        for ix, n, what in zip(blk, shape, ("rows", "columns")):
            if not all(isinstance(i, int) and not isinstance(i, bool) and 0 <= i < n for i in ix):
                raise InputError(f"blocks[{k}]: expected {what} indices in 0..{n - 1}, got {list(ix)!r}"[:200])
    return list(blocks)


def _solved(pm: PolyMatrix, trials, seed, factor, blocks, matrix=None) -> "_Deferred":
    """The verified kernel of a ring matrix, shown when read (``matrix``: the one it was read from)."""
    seed, salt = drawn(seed)
    with flintring.memo():
        k = block_kernel(pm, blocks, trials, seed, salt) if blocks else kernel(pm, trials, seed, salt=salt)
    return _Deferred(pm, k, factor, matrix)


def nullspace_of_transpose(M, of: Nullspace, trials: int = 3, seed: int | None = None, factor: bool = True,
                           blocks=None) -> Nullspace:
    """``nullspace(M.T)``, reusing the ring matrix of ``of`` when it is ``nullspace(M)`` (the same M).

    Reading expressions into the ring is most of a nullspace's time, and an analysis asks for N(J)
    and N(Jᵀ), N(Gᵀ) and N(G).  The transpose of M's ring matrix is Mᵀ's (same elements, same
    context); when M's rows were scaled by denominators, or ``of`` is not M's, Mᵀ is read afresh.
    The result is verified as :func:`nullspace`'s is.
    """
    pm = of._source[0].T if isinstance(of, _Deferred) and of._matrix is M else None
    if pm is None:
        return nullspace(M.T, trials, seed, factor, blocks)
    return _solved(pm, as_nonneg_int(trials, "trials"), seed, factor, _blocks(blocks, pm.shape))


class _Deferred(Nullspace):
    """A verified :class:`Nullspace` whose SymPy forms (basis, pivot minor and its factors) are built from
    the ring kernel when first read: the rank, nullity and pivots are known at once, and converting large
    unexpanded minors into expressions — most of the time of a research hand — is paid only when shown."""

    def __init__(self, pm: PolyMatrix, k: Kernel, factor: bool, matrix=None):   # noqa: D107 - fields as in Nullspace
        # matrix: the SymPy matrix pm was read from (nullspace_of_transpose reuses pm only for that one)
        self._source, self._shown, self._matrix = (pm, k, factor), None, matrix
        self.rank, self.ncols = k.rank, pm.shape[1]
        self.pivot_rows, self.pivot_cols = k.pivot_rows, k.pivot_cols
        self.verified, self.row_denominators = _how(pm), _denominators(pm)
        self.singular_values, self.threshold = (), None

    @property
    def tree_size(self) -> int:
        """Sums and products in the basis as trees (a shared minor counted wherever it occurs), read from
        the ring kernel without building an expression: each ring element counts one.  The SymPy
        trees of the shown basis take about five times as many operations (``count_ops``)."""
        memo = {}

        def size(x):
            if not isinstance(x, Unexpanded):
                return 1
            if id(x) not in memo:
                memo[id(x)] = sum(1 + sum(size(f) for f in fs) for _, fs in x.terms)
            return memo[id(x)]
        k = self._source[1]
        # an entry held in FLINT counts one, unconverted
        return sum(size(num) + size(d) for vec in k.vectors for num, d in vec)

    def _full(self) -> Nullspace:
        if self._shown is None:
            self._shown = _present(*self._source)
        return self._shown

    basis = property(lambda self: self._full().basis)
    pivot_minor = property(lambda self: self._full().pivot_minor)
    minor_factors = property(lambda self: self._full().minor_factors)


class _Shown:
    """Ring elements and trees as SymPy expressions, each leaf factored and shown once.

    A kernel entry still held in FLINT (:class:`~graspsym.algebra.flintring.Pending`) is factored
    there (:func:`~graspsym.algebra.factor.trig_factors_in`): it is never converted, only the factors
    first met are, to be shown.  Such entries and factors are remembered by value in buckets keyed by
    ring, length and degrees (FLINT's elements have no hash; a PolyElement's hashes every coefficient).
    """

    def __init__(self, pm: PolyMatrix, factor: bool):
        self.pm, self.factor = pm, factor
        self.poly = bool(pm.ctx.gens)
        self.cache, self.trees, self.factors = {}, {}, {}
        self.held, self.held_factors, self.by_id = {}, {}, {}

    def _product(self, coeff, ring, factors):
        ctx = self.pm.ctx
        if len(factors) == 1 and factors[0][1] == 1 and (not ctx.compound or len(factors[0][0]) > MAX_TERMS):
            # one factor shown over the basis (fourier.shown): c·(±g) is SymPy's c·f distributed over its terms,
            # which is f·c read term by term (no minus-sign test, no negated or distributed copy of a long sum)
            f = factors[0][0]
            return ctx.to_expr(f * coeff) if ring is None else ctx.to_expr_in(ring, f * ring.scalar(coeff))
        sign, shown = 1, []
        for f, e in factors:
            g, s = self.unsigned(ring, f)
            shown.append(g ** e)
            sign *= s ** e
        return sp.Mul(sign * self.pm.ring.domain.to_sympy(coeff), *shown)

    def _show(self, p):
        pm = self.pm
        if not (self.factor and self.poly):
            return pm.to_sympy(p)
        # factor in the ring (no round trip through expressions), then rebuild
        return self._product(*self.factored(p))

    def factored(self, p) -> tuple:
        """``(coeff, ring, factors)`` of ring element p: :func:`trig_factors_in` in FLINT (p converted once, its
        twin folded and both factored there, factors kept in ``ring``), else :func:`trig_factors` (ring None);
        once per element (a block's pivot minor is shown and is a factor of the pivot minor)."""
        hit = self.by_id.get(id(p))
        if hit is None or hit[0] is not p:
            ctx = self.pm.ctx
            if flintring.enabled():
                F = ctx.arith([p])
                coeff, ring, fs = trig_factors_in(F, F.to(p), ctx)
                out = (coeff, ring, _ordered(ring, fs))
            else:
                coeff, fs = trig_factors(p, ctx)
                out = (coeff, None, fs)
            hit = self.by_id[id(p)] = (p, out)
        return hit[1]

    def unsigned(self, ring, f) -> tuple:
        """:meth:`factor_shown` of factor f (of ``ring``: :meth:`_held_factor`, or a PolyElement: ring None)."""
        return self.factor_shown(f) if ring is None else self._held_factor(ring, f)

    @staticmethod
    def _find(buckets, ring, f) -> tuple:
        """``(key, value)`` of FLINT element f of ``ring`` in ``buckets`` (value None when absent)."""
        key = (ring.key, len(f), tuple(f.degrees()))
        return key, next((v for g, v in buckets.get(key, ()) if g == f), None)

    def _held_factor(self, ring, f) -> tuple:
        """:meth:`factor_shown` of an irreducible factor held in FLINT (shown from there the first time it is met)."""
        key, hit = self._find(self.held_factors, ring, f)
        if hit is None:
            ctx = self.pm.ctx
            hit = self.factor_shown(ring.back(f)) if ctx.compound and len(f) <= MAX_TERMS else \
                _unsigned_in(ctx, f.coeffs(), lambda h: ctx.to_expr_in(ring, h), f)
            self.held_factors.setdefault(key, []).append((f, hit))
        return hit

    def factor_shown(self, f) -> tuple:
        """``(g, s)``: the irreducible factor f shown as ``s·g`` with g read without a leading minus.

        Remembered per factor, and for −f as ``(g, −s)``: a finger's factors recur in many entries
        (SymPy's sign rule alone, sort keys of g and −g with every numeric coefficient evaluated,
        was a fifth of the time of showing a twenty-finger basis)."""
        hit = self.factors.get(f)
        if hit is None:
            hit = self.factors.get(-f)
            if hit is not None:
                return hit[0], -hit[1]
            ctx = self.pm.ctx
            hit = _unsigned(_short(f, ctx)) if ctx.compound and len(f) <= MAX_TERMS else \
                _unsigned_in(ctx, list(f.itercoeffs()), ctx.to_expr, f)
            self.factors[f] = hit
        return hit

    def __call__(self, p):
        if isinstance(p, Unexpanded):            # unexpanded minors: leaves shown (factored) once each
            return p.to_sympy(self, self.trees)
        if isinstance(p, flintring.Pending):
            if not (self.factor and self.poly):
                return self(p.force())
            key, hit = self._find(self.held, p.arith, p.f)
            if hit is None:
                hit = self._product(*trig_factors_in(p.arith, p.f, self.pm.ctx))
                self.held.setdefault(key, []).append((p.f, hit))
            return hit
        if p not in self.cache:
            self.cache[p] = self._show(p)
        return self.cache[p]


def _minor(pm: PolyMatrix, k: Kernel, shown: _Shown) -> tuple:
    """``(pivot_minor, minor_factors)`` from the kernel's list of minors."""
    R = pm.ring
    if not shown.poly:
        value = R.one
        for d in k.minors:
            value *= d
        return pm.to_sympy(value), ([(sp.Integer(0), 1)] if value == R.zero else [])
    factors = {}
    for d in k.minors:
        if isinstance(d, Unexpanded):
            key = shown(d)
            factors[key] = factors.get(key, 0) + 1
            continue
        _, ring, fs = shown.factored(d)
        for f, e in fs:
            key = shown.unsigned(ring, f)[0]          # a factor's sign is no part of where it vanishes
            factors[key] = factors.get(key, 0) + e
    return sp.Mul(*[f**e for f, e in factors.items()]), list(factors.items())


def _ordered(ring, fs) -> list:
    """FLINT factors in :func:`~.factor.factor`'s order (terms, then the PolyElement's sort key): the order the
    pivot minor's factors are listed in (where the rank drops, printed)."""
    lengths = [len(f) for f, _ in fs]
    if len(set(lengths)) == len(lengths):
        return sorted(fs, key=lambda t: len(t[0]))
    return sorted(fs, key=lambda t: (len(t[0]), ring.back(t[0]).sort_key()))


def _unsigned(g) -> tuple:
    """``(g, 1)``, or ``(−g, −1)`` when g reads with a leading minus (−sin θ3 is shown as sin θ3)."""
    return (-g, -1) if minus_sign(g) else (g, 1)


def _unsigned_in(ctx, coeffs, show, f) -> tuple:
    """``_unsigned(show(f))`` for a ring element f shown term by term (``show``: ``ctx.to_expr`` or its FLINT twin),
    −f shown as it is rather than its expression negated (SymPy's ``-g`` flattens every term again).

    When no two constants of ``ctx`` can merge in a term, no atom reads negative and no cyclotomic
    constant is regrouped into the input's cosines (:mod:`.cosforms`), the terms of ``show(f)`` are f's, each negative exactly when its coefficient is: SymPy's rule (more negative
    terms than positive ones) is read from ``coeffs``, and only a tie builds g to ask :func:`minus_sign`.
    ``show(−f)`` is ``−show(f)``: both are the canonical sum of the same terms (tested)."""
    if _signs_by_coefficients(ctx):
        negative = 2 * sum(1 for c in coeffs if c < 0)
        if negative != len(coeffs):
            return (show(-f), -1) if negative > len(coeffs) else (show(f), 1)
    g = show(f)
    return (show(-f), -1) if minus_sign(g) else (g, 1)


def _signs_by_coefficients(ctx) -> bool:
    """Is every shown term of ctx's elements negative exactly when its coefficient is (see :func:`_unsigned_in`)?"""
    hit = ctx.__dict__.get("_signs_by_coefficients")
    if hit is None:
        k = 2 * len(ctx.pairs)
        hit = ctx.__dict__["_signs_by_coefficients"] = (
            ctx.u is None
            and sum(1 for i, a in enumerate(ctx._atoms) if i >= k and not isinstance(a, sp.Symbol)) <= 1
            and not any(a.could_extract_minus_sign() for a in ctx._atoms))
    return hit


def _present(pm: PolyMatrix, k: Kernel, factor: bool = True) -> Nullspace:
    """The ring kernel as a :class:`Nullspace` of SymPy expressions."""
    shown = _Shown(pm, factor)
    basis = []
    for vec in k.vectors:
        entries = []
        for num, d in vec:
            if not num:                             # a ring element, a held one or a tree (never false)
                entries.append(sp.Integer(0))
                continue
            entries.append(shown(num) if is_one(d) else shown(num) / shown(d))
        basis.append(sp.Matrix(entries))
    minor, factors = _minor(pm, k, shown)
    return Nullspace(basis, k.rank, pm.shape[1], k.pivot_rows, k.pivot_cols, minor, _denominators(pm), _how(pm),
                     factors)


def _how(pm: PolyMatrix) -> str:
    return VERIFIED if pm.ctx.gens else "exactly: M·v is the zero vector over QQ"


def _denominators(pm: PolyMatrix) -> list:
    return [pm.to_sympy(d) for d in pm.row_denominators if not is_one(d)]
