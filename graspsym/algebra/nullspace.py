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
from sympy.core.exprtools import decompose_power

from . import flintring
from .blocks import block_kernel
from .convert import matrix_of
from .factor import trig_factors
from .fourier import shown as _short
from .kernel import VERIFIED, Kernel, kernel
from .minors import Unexpanded
from .polymatrix import PolyMatrix
from .rank import refuse_floats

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


def nullspace(M, trials: int = 3, seed: int = 0, factor: bool = True, blocks=None) -> Nullspace:
    """Verified generic nullspace basis of an exact symbolic matrix.

    Checked: pivot rows vanish by the adjugate identity, every dependent row
    of ``M * v`` reduces exactly to zero modulo the circle relations, and all
    rows are spot-checked modulo a large prime (``Nullspace.verified`` says
    so).  Minors past ``EXPAND_LIMIT`` terms stay unexpanded.

    Parameters
    ----------
    M : sympy.Matrix (m x n)
        Exact entries (floats are refused: see :func:`graspsym.numeric.numeric_rank`).
    trials, seed : int
        Random points for the rank, and the seed that makes them reproducible.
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
    return _solved(PolyMatrix.from_matrix(M), trials, seed, factor, blocks, given)


def _solved(pm: PolyMatrix, trials, seed, factor, blocks, matrix=None) -> "_Deferred":
    """The verified kernel of a ring matrix, shown when read (``matrix``: the one it was read from)."""
    with flintring.memo():
        k = block_kernel(pm, blocks, trials, seed) if blocks else kernel(pm, trials, seed)
    return _Deferred(pm, k, factor, matrix)


def nullspace_of_transpose(M, of: Nullspace, trials: int = 3, seed: int = 0, factor: bool = True,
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
    return _solved(pm, trials, seed, factor, blocks)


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
        return sum(size(flintring.force(num)) + size(d) for vec in k.vectors for num, d in vec)

    def _full(self) -> Nullspace:
        if self._shown is None:
            self._shown = _present(*self._source)
        return self._shown

    basis = property(lambda self: self._full().basis)
    pivot_minor = property(lambda self: self._full().pivot_minor)
    minor_factors = property(lambda self: self._full().minor_factors)


class _Shown:
    """Ring elements and trees as SymPy expressions, each leaf factored and shown once."""

    def __init__(self, pm: PolyMatrix, factor: bool):
        self.pm, self.factor = pm, factor
        self.poly = bool(pm.ctx.gens)
        self.cache, self.trees, self.factors = {}, {}, {}

    def _show(self, p):
        pm = self.pm
        if not (self.factor and self.poly):
            return pm.to_sympy(p)
        # factor in the ring (no round trip through expressions), then rebuild
        coeff, factors = trig_factors(p, pm.ctx)
        sign, shown = 1, []
        for f, e in factors:
            g, s = self.factor_shown(f)
            shown.append(g ** e)
            sign *= s ** e
        return sp.Mul(sign * pm.ring.domain.to_sympy(coeff), *shown)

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
            hit = self.factors[f] = _unsigned(_short(f, self.pm.ctx))
        return hit

    def __call__(self, p):
        if isinstance(p, Unexpanded):            # unexpanded minors: leaves shown (factored) once each
            return p.to_sympy(self, self.trees)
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
        for f, e in trig_factors(d, pm.ctx)[1]:
            key = shown.factor_shown(f)[0]            # a factor's sign is no part of where it vanishes
            factors[key] = factors.get(key, 0) + e
    return sp.Mul(*[f**e for f, e in factors.items()]), list(factors.items())


def _unsigned(g) -> tuple:
    """``(g, 1)``, or ``(−g, −1)`` when g reads with a leading minus (−sin θ3 is shown as sin θ3)."""
    return (-g, -1) if _minus_sign(g) else (g, 1)


def _minus_sign(g) -> bool:
    """SymPy's ``g.could_extract_minus_sign()``, its tie-break for a sum decided without most of its work.

    A sum with as many negative terms as positive ones is negative, for SymPy, when its sort key is
    below that of its negation −g.  Those keys list the terms as ``as_ordered_terms`` orders them, so
    they first differ at the first terms: g's first term t against −g's first term.  That order puts
    first the term with the lexicographically largest monomial in the non-numeric factors and breaks a
    tie of monomials by the term's coefficient as a complex number (its numeric factors, such as
    cos(π/10)³, evaluated).  When no two terms share a monomial, −g's first term is −t, whose key
    differs from t's only in its rational coefficient: g is negative when t's coefficient is.  Else the
    coefficients are evaluated as SymPy evaluates them (each numeric factor once, remembered) to find
    both first terms, and their own sort keys are compared.  SymPy's sort keys of whole sums evaluated
    every numeric factor of every term anew, for each sum: at twenty fingers a quarter of showing a
    basis.  Left to SymPy: a two-term sum it orders specially (1 − x), a non-commutative factor, or two
    terms whose coefficients evaluate to the same number.
    """
    if not g.is_Add:
        return g.could_extract_minus_sign()
    terms = g.args
    negative = sum(1 for t in terms if t.could_extract_minus_sign())
    if 2 * negative != len(terms):
        return 2 * negative > len(terms)
    if len(terms) == 2 and any(isinstance(t, (sp.Number, sp.NumberSymbol)) for t in terms):
        return g.could_extract_minus_sign()
    monomials = []
    for t in terms:
        powers = {}
        for f in sp.Mul.make_args(t.as_coeff_Mul()[1]):
            if not f.is_number:
                if not f.is_commutative:
                    return g.could_extract_minus_sign()
                base, e = decompose_power(f)
                powers[base] = e
        monomials.append(powers)
    gens = sorted({b for m in monomials for b in m}, key=sp.default_sort_key)
    keys = [tuple(-m.get(b, 0) for b in gens) for m in monomials]
    if len(set(keys)) == len(keys):
        first = min(range(len(terms)), key=keys.__getitem__)
        return bool(terms[first].as_coeff_Mul()[0] < 0)
    values = [_coefficient_value(t) for t in terms]
    if None in values or len({(k, v) for k, v in zip(keys, values)}) < len(keys):
        return g.could_extract_minus_sign()

    def order(sign):                          # SymPy's key of a term of sign·g: (−monomial, (), coefficient)
        return lambda i: (keys[i], (), ((bool(sign * values[i].imag), sign * values[i].imag),
                                        (sign * values[i].real, sign * values[i].imag)))
    i = min(range(len(terms)), key=order(1))
    j = min(range(len(terms)), key=order(-1))
    if i == j:
        return bool(terms[i].as_coeff_Mul()[0] < 0)
    return terms[i].sort_key() < (-terms[j]).sort_key()


#: numeric factors of shown terms and their values as complex numbers, as SymPy's ``as_terms`` finds them
_NUMBER_VALUES: dict = {}


def _coefficient_value(t):
    """The coefficient of term t as SymPy's ``as_terms`` evaluates it (None where it could not)."""
    c, rest = t.as_coeff_Mul()
    value = complex(c)
    for f in sp.Mul.make_args(rest) if rest is not sp.S.One else ():
        if f.is_number:
            v = _NUMBER_VALUES.get(f)
            if v is None:
                try:
                    v = _NUMBER_VALUES[f] = complex(f)
                except (TypeError, ValueError):
                    return None
            value *= v
    return value


def _present(pm: PolyMatrix, k: Kernel, factor: bool = True) -> Nullspace:
    """The ring kernel as a :class:`Nullspace` of SymPy expressions."""
    R = pm.ring
    shown = _Shown(pm, factor)
    basis = []
    for vec in k.vectors:
        entries = []
        for num, d in vec:
            num = flintring.force(num)
            if not isinstance(num, Unexpanded) and num == R.zero:
                entries.append(sp.Integer(0))
                continue
            entries.append(shown(num) / shown(d) if d != R.one else shown(num))
        basis.append(sp.Matrix(entries))
    minor, factors = _minor(pm, k, shown)
    return Nullspace(basis, k.rank, pm.shape[1], k.pivot_rows, k.pivot_cols, minor, _denominators(pm), _how(pm),
                     factors)


def _how(pm: PolyMatrix) -> str:
    return VERIFIED if pm.ctx.gens else "exactly: M·v is the zero vector over QQ"


def _denominators(pm: PolyMatrix) -> list:
    return [pm.to_sympy(d) for d in pm.row_denominators if d != pm.ring.one]
