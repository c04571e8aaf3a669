"""The trigonometric ring: normal forms, the cosine-reduced twin, exact points."""
import pytest
import sympy as sp

from graspsym.algebra.convert import from_exprs
from graspsym.algebra.identities import is_zero
from graspsym.algebra.trig import TrigContext, sqrt_parts

q1, q2, a = sp.symbols("q1 q2 a", real=True)


def test_reduction_is_a_normal_form():
    ctx, [(p, _)] = from_exprs([sp.sin(q1) ** 5 * sp.cos(q2) + sp.sqrt(3) * sp.sin(q2) ** 4])
    k = len(ctx.pairs)
    assert all(m[i] < 2 for m in p.itermonoms() for i in range(k))
    assert all(m[-1] < 2 for m in p.itermonoms())          # sqrt(3) to degree <= 1
    assert ctx.reduce(p) == p


def test_cosine_reduced_twin_is_the_same_function():
    ctx, [(p, _)] = from_exprs([sp.sin(q1) ** 2 * sp.cos(q1) ** 3 + a * sp.cos(q2) ** 2])
    twin = ctx.reduce(p, fold_cos=True)
    k = len(ctx.pairs)
    assert twin != p and all(m[i] < 2 for m in twin.itermonoms() for i in range(k, 2 * k))
    back, back_twin = ctx.to_expr(p), ctx.to_expr(twin)
    for t1, t2, av in ((0.3, -1.2, 2.0), (2.1, 0.4, -0.5)):
        pt = {q1: t1, q2: t2, a: av}
        assert abs(float(back.subs(pt)) - float(back_twin.subs(pt))) < 1e-12


def test_sqrt_parts_split_square_factors_and_primes():
    assert sqrt_parts(12) == (2, [3])
    assert sqrt_parts(30) == (1, [2, 3, 5])
    assert sqrt_parts(49) == (7, [])


def test_constants_reduce_modulo_their_minimal_polynomials():
    ctx, [(p, _)] = from_exprs([sp.cos(sp.pi / 7) ** 5 + sp.sqrt(2) ** 3 * a + 2 ** sp.Rational(1, 3) * a ** 2])
    degrees = {str(g): max(m[i] for m in p.itermonoms()) for i, g in enumerate(ctx.gens)}
    assert ctx.cyclotomic.M == 28 and ctx.cyclotomic.D == 6
    assert max(m[ctx.gens.index(ctx.u)] for m in p.itermonoms()) < 6
    assert all(m[ctx.gens.index(r)] < 2 for m in p.itermonoms() for _, r, _ in ctx.radicals)
    assert ctx.reduce(p) == p and degrees
    value = ctx.to_expr(p)
    pt = {a: 0.7}
    expected = sp.cos(sp.pi / 7) ** 5 + sp.sqrt(2) ** 3 * a + 2 ** sp.Rational(1, 3) * a ** 2
    assert abs(float(value.subs(pt)) - float(expected.subs(pt))) < 1e-12


def test_ring_without_generators_is_QQ():
    ctx = TrigContext()
    assert ctx.ring() == sp.QQ and ctx.gens == []


def test_powers_are_ranked_in_sympys_order_whatever_order_they_come_in():
    """``to_expr`` places each new power by bisection: the ranks are ``_mulsort``'s order of all of them,
    and the expressions are SymPy's own (``Mul`` of the factors)."""
    import random
    from sympy.core.mul import _mulsort
    qs = sp.symbols("q1:7", real=True)
    b = sp.Symbol("b", positive=True)
    atoms = [sp.sin(x) for x in qs] + [sp.cos(x) for x in qs] + [b, sp.sqrt(3)]
    ctx, pairs = from_exprs([sum(atoms)])
    R = ctx.ring()
    rng = random.Random(5)
    for _ in range(40):
        m = [0] * R.ngens
        for i in rng.sample(range(R.ngens), 3):
            m[i] = rng.randint(1, 3)
        p = R({tuple(m): sp.QQ(rng.randint(-5, 5) or 1, rng.randint(1, 4))})
        p = ctx.reduce(p)
        assert ctx.to_expr(p) == sp.Add(*[sp.Mul(R.domain.to_sympy(c), *[a ** e for a, e in zip(ctx._atoms, mm)])
                                          for mm, c in p.iterterms()])
    ordered = list(ctx._by_rank)
    _mulsort(ordered)
    assert ordered == ctx._by_rank and len(ordered) > 20
    numbers = [ctx._rank_of[x] for x in ordered]                 # increasing along the order, with gaps
    assert numbers == sorted(set(numbers))
    assert all(ctx._rank_of[ctx._powers[k]] == r for k, r in ctx._ranks.items())


@pytest.mark.parametrize("gap", [None, 2])
def test_sums_are_sympys_own_add_of_their_terms(gap, monkeypatch):
    """``to_expr`` sums its terms without ``Add``'s flattening: the result must be the very expression
    ``sp.Add`` gives (equal, same hash, same arguments in the same order: a structurally different sum
    would compare unequal to an equal one later).  Random polynomials in sines, cosines (a sum of angles
    among them), symbols and constants (two radicals, whose product merges), read one after another in
    one context (new powers met on the way are ranked; with gaps of 2 between the ranks' numbers they are
    numbered anew again and again), by both routes (PolyElement, FLINT)."""
    import random
    from graspsym.algebra import showing
    if gap:
        monkeypatch.setattr(showing, "_GAP", gap)
    rng = random.Random(11)
    qs = sp.symbols("q1:5", real=True)
    atoms = ([sp.sin(x) for x in qs] + [sp.cos(x) for x in qs] + [sp.cos(qs[0] + qs[1]), sp.Symbol("l", positive=True),
             a, sp.sqrt(2), sp.sqrt(3), sp.cos(sp.pi / 7)])
    coeffs = [sp.QQ(1), sp.QQ(-1), sp.QQ(2), sp.QQ(1, 2), sp.QQ(-5, 3), sp.QQ(10**30 + 1)]
    for pick in (slice(0, 10), slice(None)):
        ctx, _ = from_exprs([sum(atoms[pick])])
        R, F = ctx.ring(), ctx.flint()
        for _ in range(40):
            terms = {}
            for _ in range(rng.randint(1, 40)):
                m = [0] * R.ngens
                for i in rng.sample(range(R.ngens), rng.randint(0, 4)):
                    m[i] = rng.randint(1, 3)
                terms[tuple(m)] = rng.choice(coeffs)
            p = ctx.reduce(R(terms))
            powers = sp.Add(*[sp.Mul(R.domain.to_sympy(c), *[x ** e for x, e in zip(ctx._atoms, mm)])
                              for mm, c in p.iterterms()])     # the element in powers of the generators' atoms
            cut = F.used_by([p])
            shown = ctx.to_expr(p)
            # the very expression SymPy's own Add and Mul build of the shown terms (constants as the input
            # names them: cos(π/7)'s field shows sin(3π/7), not powers of cos(π/14)), and the element's value
            expected = sp.Add(*[sp.Mul(*t.args) if t.is_Mul else t for t in sp.Add.make_args(shown)])
            assert is_zero(shown - powers)
            for got in (shown, ctx.to_expr_in(F, F.to(p)), ctx.to_expr_in(cut, cut.to(p))):
                assert got == expected and hash(got) == hash(expected)
                assert type(got) is type(expected) and got.args == expected.args
