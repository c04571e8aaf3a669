"""Products of ring elements within a budget: in pieces past the naive bound, refused on their true size."""
import pytest
import sympy as sp

from graspsym.algebra import flintring, products


@pytest.mark.parametrize("use_flint", [True, False])
def test_a_product_past_the_naive_bound_is_formed_in_pieces_and_refused_only_past_its_true_size(monkeypatch, use_flint):
    from graspsym.errors import BudgetExceeded
    if use_flint and not flintring.enabled():
        pytest.skip("python-flint is not in use")
    R, x, y = sp.ring("x y", sp.QQ)
    a = sum((x ** i for i in range(40)), R.zero) * (1 + y)                   # 80 terms
    b = sum((x ** i for i in range(30)), R.zero)                             # 30 terms
    c = sum((y ** (2 * j) for j in range(30)), R.zero)                       # 30 terms, none shared with a's
    if use_flint:
        F = flintring.FlintRing.of(R)
        a, b, c = F.to(a), F.to(b), F.to(c)
    ab = a * b                                 # 138 terms (a · c: 2,400); 80 · 30 = 2,400 bounds both
    monkeypatch.setattr(products, "MAX_PRODUCT_TERMS", 1000)                # pieces of 500 terms at most
    assert products.product(a, b) == ab and products.product(b, a) == ab
    with pytest.raises(BudgetExceeded, match="the first 32 terms of the first already gave 960"):   # 2,400 > 500: true size
        products.product(a, c, "a test product")
    monkeypatch.setattr(products, "MAX_PRODUCT_TERMS", 200)                 # 2,400 > 4 · 200: refused at once
    with pytest.raises(BudgetExceeded, match="multiplying polynomials of 80 and 30 terms may give 2400"):
        products.product(a, b, "a test product")
