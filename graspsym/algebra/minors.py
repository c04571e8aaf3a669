"""Unexpanded minors: determinants kept as shared sum-of-products trees.

The coupling system of a many-finger grasp has rows in different fingers'
variables, so its minors expanded are products of every finger's
polynomials (thousands of terms).  Kept as an :class:`Unexpanded` tree — a
Laplace expansion whose subtrees are shared, never copied — they stay as
small as the rows they come from, and are evaluated only where needed:
shown (``to_sympy``), modulo a prime for spot checks (``value``) or expanded
for exact checks (``to_ring``, ``expanded_in``).
"""
from __future__ import annotations

import sympy as sp

from .flintring import force
from .products import product

__all__ = ["Unexpanded", "det_tree", "TooBig", "EXPAND_LIMIT"]

#: an expanded minor with more terms than this is not worth expanding (factoring, showing and
#: compiling it cost more than keeping it as a sum of products of the entries)
EXPAND_LIMIT = 400


class TooBig(Exception):
    """An expanded minor passed its term limit: switch to unexpanded minors."""


class Unexpanded:
    """An unexpanded sum of products over ring elements: ``Σ c · Π factors``.

    ``terms`` is a list of ``(int, tuple of factors)``; a factor is a ring
    element (a small polynomial, kept factored when shown; or such an element still held in
    FLINT, :class:`~graspsym.algebra.flintring.Pending`) or another ``Unexpanded``; subtrees
    are shared, never copied.
    """

    __slots__ = ("terms",)

    def __init__(self, terms):
        self.terms = terms

    def _walk(self, leaf, add, mul, memo):
        key = id(self)
        if key not in memo:
            parts = []
            for c, factors in self.terms:
                vals = [f._walk(leaf, add, mul, memo) if isinstance(f, Unexpanded) else leaf(f) for f in factors]
                parts.append(mul(c, vals))
            memo[key] = add(parts)
        return memo[key]

    def to_sympy(self, leaf, memo=None) -> sp.Expr:
        """The tree as an (unexpanded) SymPy expression, ``leaf`` showing each ring element."""
        return self._walk(leaf, lambda parts: sp.Add(*parts), lambda c, vals: sp.Mul(c, *vals),
                          {} if memo is None else memo)

    def value(self, leaf, P: int, memo=None) -> int:
        """The tree modulo P, ``leaf`` evaluating each ring element there (``memo``: values by subtree id).

        The walk of :meth:`_walk` written out for residues (a spot check evaluates every minor of a
        soft-finger coupling system at two points: its callbacks and lists were most of the time);
        a product stops at a zero factor."""
        memo = {} if memo is None else memo
        key = id(self)
        out = memo.get(key)
        if out is None:
            out = 0
            for c, factors in self.terms:
                t = c % P
                for f in factors:
                    if not t:
                        break
                    t = t * (f.value(leaf, P, memo) if isinstance(f, Unexpanded) else leaf(f)) % P
                out += t
            out %= P
            memo[key] = out
        return out

    def to_ring(self, R, memo=None, limit: int | None = None, normal=None):
        """The expanded ring element; past ``limit`` terms in any subtree, raise :class:`TooBig`.

        ``normal``: a normal form applied to every subtree (``TrigContext.reduce``, or FLINT's
        ``normal`` for FLINT leaves): a minor of a base-frame Jacobian shrinks by two orders of
        magnitude modulo the circle relations (13,568 terms to 19 for a 3 x 3 one of a fully
        symbolic 6R chain), so products of reduced subtrees stay small."""
        def add(parts):
            out = R.zero
            for x in parts:
                out += x
            if normal is not None:
                out = normal(out)
            if limit is not None and len(out) > limit:
                raise TooBig
            return out
        return self._walk(force, add, _product, {} if memo is None else memo)   # a leaf held in FLINT converted

    def expanded_in(self, F, memo=None):
        """The expanded element in the arithmetic ``F`` (``TrigContext.arith()``: FLINT when it is on),
        each leaf converted by ``F.to``; not reduced (products of FLINT elements cost a fraction of the
        ring's PolyElement products in Python)."""
        def add(parts):
            out = F.zero
            for x in parts:
                out += x
            return out
        return self._walk(lambda f: F.to(force(f)), add, _product, {} if memo is None else memo)


def _product(c, vals):
    """c · Π vals (the product of one term of a tree), each multiplication within the budget."""
    out = vals[0]
    for v in vals[1:]:
        out = product(out, v, "expanding a minor")
    return out if c == 1 else -out if c == -1 else out * c


def det_tree(M):
    """Laplace expansion of the square matrix M (rows of ring elements) as a shared tree, or 0.

    Each minor of a row suffix is built once: about r·2^r products.
    """
    r = len(M)
    memo = {}

    def sub(i, cols):
        if i == r:
            return 1
        key = (i, cols)
        if key not in memo:
            terms = []
            sign = 1
            for pos, j in enumerate(cols):
                a = M[i][j]
                if a:
                    m = sub(i + 1, cols[:pos] + cols[pos + 1:])
                    if m is not None:
                        terms.append((sign, (a,) if m == 1 else (a, m)))
                sign = -sign
            memo[key] = Unexpanded(terms) if terms else None
        return memo[key]

    out = sub(0, tuple(range(r)))
    return 0 if out is None else out
