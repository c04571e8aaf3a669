"""Products of ring elements within a budget: FLINT aborts the whole process when it cannot allocate.

Every product the engine forms of two ring elements (FLINT's or SymPy's ``PolyElement`` s) whose size is
not known small goes through :func:`product` or is checked by :func:`product_budget` first;
:func:`terms_budget` refuses a count found another way (the angle-addition formula, a multinomial).  Past
``MAX_PRODUCT_TERMS`` the work is refused with :class:`~graspsym.errors.BudgetExceeded`, named, before the
memory is taken.

>>> import sympy as sp
>>> R, x, y = sp.ring("x y", sp.QQ)
>>> product(x + y, x - y) == x**2 - y**2
True
"""
from __future__ import annotations

from ..errors import BudgetExceeded
from .entries import shown

__all__ = ["product", "product_budget", "terms_budget", "MAX_PRODUCT_TERMS", "PIECES"]

#: the most terms a product of two ring elements may have, bounded by len(a)·len(b) and checked before it is
#: formed: FLINT aborts the whole process when it cannot allocate (a term of a hand's ring is about 100 bytes,
#: so 10⁶ terms about 100 MB; SymPy's own ring takes about 10 s for them); past it the product is refused with
#: BudgetExceeded.  The engine's own products stay far below it (the largest in benchmarks/run.py and
#: scale.py: 1,470 terms; in the tests: 10,224).
MAX_PRODUCT_TERMS = 1_000_000
#: how far past MAX_PRODUCT_TERMS the bound len(a)·len(b) may go for :func:`product` to form the product in
#: pieces and count its true terms (the work: PIECES x MAX_PRODUCT_TERMS term products at most)
PIECES = 4


def product_budget(a, b, what: str = "a product of ring elements", about=None) -> None:
    """Refuse (BudgetExceeded) the product of ring elements ``a``, ``b`` (PolyElements or FLINT elements) when
    it may have more than ``MAX_PRODUCT_TERMS`` terms: ``len(a)·len(b)`` bounds it, read before it is formed.
    ``what`` (and ``about``, an object shown after it, formatted only in the refusal) says where."""
    na, nb = _terms(a), _terms(b)
    if na * nb > MAX_PRODUCT_TERMS:
        terms_budget(na * nb, f"{_where(what, about)}: multiplying polynomials of {na} and {nb} terms")


def product(a, b, what: str = "a product of ring elements", about=None):
    """``a·b`` for ring elements (FLINT or SymPy PolyElements), refused only when the product really has
    more than ``MAX_PRODUCT_TERMS / 2`` terms.

    ``len(a)·len(b)`` often overstates a product four times (a random 7R chain's Cramer products: 1,031 x 974
    terms bound a million, give 257,000).  Within that bound the product is formed at once.  Up to
    ``PIECES`` times past it, ``a`` is cut into pieces whose products with ``b`` have at most
    ``MAX_PRODUCT_TERMS / 2`` terms each, summed one by one, and refused (BudgetExceeded, before the next
    piece) when the sum passes that half: no more than ``MAX_PRODUCT_TERMS`` terms are held at once, the
    bound FLINT's allocation is kept under.  Further past it the product is refused at once, as
    :func:`product_budget` refuses (a 532,617-term minor times 43 terms: its pieces would cost seconds to refuse).
    """
    na, nb = _terms(a), _terms(b)
    if na * nb <= MAX_PRODUCT_TERMS:
        return a * b
    if na < nb:
        a, b, na, nb = b, a, nb, na
    half = MAX_PRODUCT_TERMS // 2
    if nb > half or na * nb > PIECES * MAX_PRODUCT_TERMS:
        product_budget(a, b, what, about)
    step = max(1, half // nb)
    out, used = None, 0
    for piece in _pieces(a, step):
        out = piece * b if out is None else out + piece * b
        used += len(piece)
        if len(out) > half:
            terms_budget(len(out) * na // used, f"{_where(what, about)}: multiplying polynomials of {na} and {nb} terms "
                         f"(the first {used} terms of the first already gave {len(out)})")
    return out


def _where(what: str, about) -> str:
    """Where a refused product was formed: ``what``, and ``about`` (shown, not printed whole) when given."""
    return what if about is None else f"{what} {shown(about, 300)}"


def _pieces(a, step: int):
    """The ring element ``a`` as a sum of elements of at most ``step`` terms each (in its own ring)."""
    if hasattr(a, "context"):                                    # a FLINT mpoly
        ctx, terms = a.context(), list(a.terms())
        return [ctx.from_dict(dict(terms[i:i + step])) for i in range(0, len(terms), step)]
    terms = list(a.items())                                      # a SymPy PolyElement
    return [a.ring.from_dict(dict(terms[i:i + step])) for i in range(0, len(terms), step)]


def _terms(x) -> int:
    """The number of terms of a ring element; 1 for a rational (the ring of a matrix of numbers is QQ)."""
    try:
        return len(x)
    except TypeError:
        return 1


def terms_budget(needed: int, what: str) -> None:
    """Raise BudgetExceeded when ``what`` (a product about to be formed) may have ``needed`` > MAX_PRODUCT_TERMS terms."""
    if needed > MAX_PRODUCT_TERMS:
        raise BudgetExceeded(f"{what} may give {needed} terms (more than MAX_PRODUCT_TERMS = {MAX_PRODUCT_TERMS}; "
                             "set graspsym.algebra.products.MAX_PRODUCT_TERMS higher to allow more, at about 100 "
                             "bytes a term); give some of the symbols numeric values, or use fewer symbolic parameters",
                             "product terms", MAX_PRODUCT_TERMS, needed)
