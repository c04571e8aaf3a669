"""The public nullspace: verified bases, pivot minors, radicals, bad input."""
import pytest
import sympy as sp

from graspsym import Nullspace, nullspace
from graspsym.algebra import flintring

a, q = sp.symbols("a q", real=True)


def test_basis_is_verified_and_shaped():
    M = sp.Matrix([[sp.sin(q) ** 2 + sp.cos(q) ** 2 - 1, 0], [0, 1]])
    ns = nullspace(M)
    assert isinstance(ns, Nullspace) and ns.basis == [sp.Matrix([1, 0])]
    assert ns.rank == 1 and ns.nullity == 1 and ns.matrix().shape == (2, 1)


def test_dependent_radicals_rank_and_nullspace():
    M = sp.Matrix([[sp.sqrt(2), sp.sqrt(3) * a], [1, sp.sqrt(6) * a / 2]])
    ns = nullspace(M)
    assert ns.rank == 1
    (v,) = ns.basis
    assert (M * v).applyfunc(sp.expand) == sp.zeros(2, 1)


def test_pivot_minor_factors_say_where_the_rank_drops():
    M = sp.Matrix([[sp.cos(q), a], [sp.sin(q), 1]])
    ns = nullspace(M)
    assert ns.nullity == 0
    (f, e), = ns.minor_factors
    assert e == 1 and sp.expand(sp.expand_trig(f) ** 2 - (sp.cos(q) - a * sp.sin(q)) ** 2) == 0


def test_row_denominators_are_reported():
    ns = nullspace(sp.Matrix([[1 / a, 1], [1, a]]))
    assert ns.nullity == 1 and ns.row_denominators == [a]


def test_floats_refused():
    with pytest.raises(TypeError, match="use numeric_rank"):
        nullspace(sp.Matrix([[0.5, 1]]))


@pytest.mark.parametrize("which", ["J", "G"])
def test_nullspace_of_transpose_reuses_the_ring_matrix_and_equals_a_fresh_one(which, monkeypatch):
    from graspsym import models
    from graspsym.algebra import polymatrix
    from graspsym.algebra.nullspace import nullspace_of_transpose
    g = models.fingers_on_sphere(3, ["HF", "SF", "PwoF"], symbolic=True)
    M = getattr(g, which)
    N = nullspace(M)
    fresh = nullspace(M.T)
    reads = []
    read = polymatrix.PolyMatrix.from_matrix.__func__
    monkeypatch.setattr(polymatrix.PolyMatrix, "from_matrix", classmethod(lambda cls, A: reads.append(A) or read(cls, A)))
    T = nullspace_of_transpose(M, N)
    assert reads == []                                            # M's ring matrix, transposed
    assert T.rank == fresh.rank and T.basis == fresh.basis and T.minor_factors == fresh.minor_factors
    other = nullspace_of_transpose(M.T * 1, N)                    # N is not this matrix's nullspace: read afresh
    assert len(reads) == 1 and other.nullity == N.nullity         # N((Mᵀ)ᵀ) = N(M)


def test_nullspace_of_transpose_reads_afresh_when_rows_had_denominators():
    from graspsym.algebra.nullspace import nullspace_of_transpose
    q = sp.Symbol("q")
    M = sp.Matrix([[1 / (1 + sp.cos(q) ** 2), 1], [2 / (1 + sp.cos(q) ** 2), 2]])
    T = nullspace_of_transpose(M, nullspace(M))
    assert T.basis == nullspace(M.T).basis and T.nullity == 1


def test_a_shown_factor_is_remembered_for_either_sign():
    from graspsym.algebra.fourier import shown
    from graspsym.algebra.nullspace import _Shown, _unsigned
    from graspsym.algebra.polymatrix import PolyMatrix
    t1, t2 = sp.symbols("t1 t2", real=True)
    exprs = [-sp.sin(t1), sp.cos(t1) - sp.cos(t2) - 1, sp.cos(t1) - sp.sin(t2), sp.sin(t2) - sp.cos(t1)]
    pm = PolyMatrix.from_matrix(sp.Matrix([exprs]))
    ctx = pm.ctx
    show = _Shown(pm, factor=True)
    f_sin, f_maj, f_tie, f_tie_neg = pm.rows[0]
    assert show.factor_shown(f_sin) == (sp.sin(t1), -1)
    g, s = show.factor_shown(f_maj)                        # two of three terms negative: shown negated
    assert s == -1 and sp.expand(g - (-sp.cos(t1) + sp.cos(t2) + 1)) == 0
    assert f_tie_neg == -f_tie
    first = show.factor_shown(f_tie)
    assert first == _unsigned(shown(f_tie, ctx))            # SymPy's rule, as before the memo
    assert show.factor_shown(f_tie_neg) == (first[0], -first[1]) == _unsigned(shown(f_tie_neg, ctx))
    assert len(show.factors) == 3                          # -f was read from f's entry
    for f in (f_sin, f_maj, f_tie, f_tie_neg):
        g, s = show.factor_shown(f)
        assert sp.expand(s * g - ctx.to_expr(f)) == 0      # the sign taken out is the one put back


def _sums():
    """Sums SymPy's sign rule decides by its tie-break: as many negative terms as positive ones."""
    t1, t2, t3, x = sp.symbols("t1 t2 t3 x", real=True)
    c, r5 = sp.cos(sp.pi / 10), sp.sqrt(5)
    s1, c1, s2, c2, s3 = sp.sin(t1), sp.cos(t1), sp.sin(t2), sp.cos(t2), sp.sin(t3)
    yield from [s1 - c1, c1 - s1, s1 * c2 - c1 * s2 + 3 - x, -c ** 3 * s1 + 2 * c * c2 + r5 * s2 - s3,
                c ** 3 * s1 - 2 * c * c2 - r5 * s2 + s3, 1 - x, x - 1, -1 + x ** 2, r5 - 3, 3 - r5,
                s1 ** 2 * c2 - s1 * c2 ** 2 + x - 1, -(r5 / 8 + sp.Rational(5, 8)) * s1 * s2 + c * c1 + s3 - 2,
                r5 * x - c * x + s1 - 1,                                # two terms in x alone: SymPy decides
                -r5 * x + c * x - s1 + 1, s1 * s2 * s3 - c1 * c2 - x ** 3 + sp.Rational(1, 2)]
    # constants as the bases show them (cosforms): unevaluated cos/sin of rational multiples of π
    k, l = sp.cos(3 * sp.pi / 10, evaluate=False), sp.sin(sp.pi / 10, evaluate=False)
    yield from [k * s1 - l * c1 + 2 * l * s2 - c2, -k * s1 * c2 + l * c1 * c2 + 3 * k - 3 * l, k * x - l * x + s3 - 1]


def test_a_sums_sign_is_decided_as_sympy_decides_it(monkeypatch):
    """The tie of negative and positive terms, broken without SymPy's sort keys of whole sums, the way
    they break it: on hand-made sums (monomials shared or not, numeric factors, two-term sums), and on
    every factor shown in the bases of four grasps."""
    import importlib
    from graspsym import models
    N = importlib.import_module("graspsym.algebra.nullspace")
    F = importlib.import_module("graspsym.algebra.fourier")
    sums = list(_sums())
    sums += [-g for g in sums]
    assert all(N.minus_sign(g) == g.could_extract_minus_sign() for g in sums)
    assert {N.minus_sign(g) for g in sums} == {True, False}
    seen, ours, evaluated = [], N.minus_sign, []
    monkeypatch.setattr(N, "minus_sign", lambda g: seen.append(g) or ours(g))
    value = F._coefficient_value
    monkeypatch.setattr(F, "_coefficient_value", lambda t: evaluated.append(t) or value(t))
    for g in (models.fingers_on_sphere(3, "HF", True), models.fingers_on_sphere(5, "SF", True, joints=2),
              models.three_fingered_on_sphere("SF"), models.fingers_on_sphere(5, "HF", True)):
        nullspace(g.A).basis
    ties = [g for g in seen if g.is_Add and 2 * sum(1 for t in g.args if t.could_extract_minus_sign()) == len(g.args)]
    assert len([g for g in ties if len(g.args) > 2]) >= 1      # (five before the constants were cosforms')
    assert evaluated                                       # terms sharing a monomial: cos(π/10)·x, cos(π/10)³·x
    assert all(ours(g) == g.could_extract_minus_sign() for g in seen)


@pytest.mark.skipif(not flintring.enabled(), reason="the FLINT path is off")
def test_an_entry_held_in_flint_is_shown_as_its_converted_element():
    """A kernel entry still in FLINT is factored there and shown as the converted element would be; equal
    entries and factors are remembered by value (buckets by ring, length and degrees)."""
    from graspsym import models
    from graspsym.algebra.nullspace import _Shown
    from graspsym.grasping.analysis import world_constraints
    Aw, blocks = world_constraints(models.fingers_on_sphere(3, "HF", True, joints=4))
    pm, k, _ = nullspace(Aw, blocks=blocks)._source
    held = [x for vec in k.vectors for x, _ in vec if isinstance(x, flintring.Pending)]
    assert len(held) >= 20
    direct, in_flint = _Shown(pm, factor=True), _Shown(pm, factor=True)
    for x in held:
        assert in_flint(x) == direct(x.force())
        again = flintring.Pending(x.arith, x.arith.div_exact(x.f * 3, x.arith.one * 3))   # equal, another object
        assert in_flint(again) is in_flint(x)
    assert sum(len(b) for b in in_flint.held.values()) == len({x.force() for x in held})
    assert not in_flint.cache                                  # no entry was converted to be shown
    assert len(in_flint.factors) == len(direct.factors)        # each factor converted (and shown) once


def test_a_factors_sign_read_from_its_coefficients_is_sympys():
    """``_unsigned_in`` reads the sign SymPy's rule gives a shown sum from the ring element's coefficients (a
    tie asks :func:`minus_sign`), and shows −f for a negative one: the very expression ``_unsigned`` gives
    (−g flattened by SymPy), by both routes; contexts whose constants could merge in a term, or whose cyclotomic
    constant is shown regrouped into the input's cosines (cos(7π/30): a term's sign is no longer its
    coefficient's), decide on g."""
    import random
    from graspsym.algebra.convert import from_exprs
    from graspsym.algebra.nullspace import _signs_by_coefficients, _unsigned, _unsigned_in
    q = sp.symbols("q1:4", real=True)
    base = [sp.sin(x) for x in q] + [sp.cos(x) for x in q] + [sp.Symbol("l", positive=True)]
    rng = random.Random(5)
    for extra, by_coefficients in (([], True), ([sp.sqrt(2)], True), ([sp.sqrt(2), sp.sqrt(3)], False),
                                   ([sp.cos(q[0] + 7 * sp.pi / 30)], False)):
        ctx, _ = from_exprs([sum(base + extra)])
        assert _signs_by_coefficients(ctx) is by_coefficients
        R, F = ctx.ring(), ctx.flint()
        for _ in range(60):
            f = ctx.reduce(R({tuple(rng.randint(0, 2) if rng.random() < 0.3 else 0 for _ in range(R.ngens)):
                              sp.QQ(rng.choice([-3, -1, 1, 2]), rng.randint(1, 2)) for _ in range(rng.randint(1, 8))}))
            if not f:
                continue
            g, s = _unsigned(ctx.to_expr(f))
            for got in (_unsigned_in(ctx, list(f.itercoeffs()), ctx.to_expr, f),
                        _unsigned_in(ctx, F.to(f).coeffs(), lambda h: ctx.to_expr_in(F, h), F.to(f))):
                assert got[1] == s and got[0] == g and got[0].args == g.args


def test_the_pivot_minors_factors_are_listed_as_without_flint():
    """Factored in FLINT, the pivot minor's factors come in :func:`~.factor.factor`'s order (terms, then the
    ring's sort key), as on the pure-SymPy path: a mechanism's singular conditions print in one order."""
    from graspsym.algebra import flintring
    q = sp.Symbol("q", real=True)
    y, b, c = sp.symbols("y b c", real=True)
    M = sp.Matrix([[y * b * c * (1 + sp.cos(q)), y * b * c * sp.sin(q) * (1 + sp.cos(q))]])
    with_flint = nullspace(M, seed=1)
    with flintring.disabled():
        plain = nullspace(M, seed=1).minor_factors             # (shown when read: inside the block)
    assert len(plain) == 4 and with_flint.minor_factors == plain
