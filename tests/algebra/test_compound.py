"""Compound angles: a chain's sums of angles found by their spectra, taken as basis angles, converted exactly."""
import sympy as sp

from graspsym.algebra.angles import AngleBasis
from graspsym.algebra.compound import compound_angles
from graspsym.algebra.convert import from_exprs
from graspsym.algebra.identities import is_zero

l = sp.Symbol("l", real=True)
t1, t2, t3, t4 = sp.symbols("theta1:5", real=True)


def _planar_chain(angles, lengths):
    """Forward kinematics of a planar chain as SymPy's matrix products give it (expanded products)."""
    T = sp.eye(3)
    for a, l_ in zip(angles, lengths):
        T = T * sp.Matrix([[sp.cos(a), -sp.sin(a), l_ * sp.cos(a)], [sp.sin(a), sp.cos(a), l_ * sp.sin(a)], [0, 0, 1]])
    return T


def test_a_chain_of_parallel_joints_takes_its_sums_as_basis_angles():
    T = _planar_chain([t2, t3, t4], [1, 1, 1])
    exprs = list(T[:2, :])
    basis = AngleBasis(sorted({f.args[0] for e in exprs for f in e.atoms(sp.sin, sp.cos)}, key=sp.default_sort_key))
    taken = basis.rebase(compound_angles(exprs, basis))
    assert set(basis.angles) == {t2, t2 + t3, t2 + t3 + t4}
    assert len(taken) == 2
    # every old angle is an integer combination of the new ones, and the coordinates say which
    for arg in (t2, t3, t4):
        mult, _ = basis.express(arg)
        assert sp.expand(sum(m * basis.angles[k] for k, m in mult.items()) - arg) == 0
    # in the ring, cos(θ2 + θ3 + θ4) (8 products of sines and cosines as given) is one generator
    ctx, [(x, _)] = from_exprs([T[0, 0]], compound=True)
    assert len(x) == 1 and ctx.to_expr(x) == sp.cos(t2 + t3 + t4)
    # unless asked, the basis is the joint angles (reduce_trig writes in them): four products
    ctx, [(x, _)] = from_exprs([T[0, 0]])
    assert len(x) == 4 and ctx.angles == [t2, t3, t4]


def test_compound_angles_are_ordered_by_length_then_by_how_many_entries_hold_them():
    x, y = sp.symbols("x y", real=True)
    shared = sp.cos(t1 + t2)
    exprs = [shared * x + sp.sin(t3 + t4), shared * y, (shared + 1) ** 2, sp.cos(t1 + t2 + t3) * x, sp.cos(t3 + t4)]
    args = lambda es: sorted({f.args[0] for e in es for f in sp.sympify(e).atoms(sp.sin, sp.cos)}, key=sp.default_sort_key)
    basis = AngleBasis(args(exprs))
    # θ1+θ2+θ3 is longest; θ1+θ2 is in three entries (once each, however often inside), θ3+θ4 in two
    assert compound_angles(exprs, basis) == [(1, 1, 1, 0), (1, 1, 0, 0), (0, 0, 1, 1)]
    assert compound_angles(exprs[::-1], basis) == compound_angles(exprs, basis)
    # c1·c2 − s1·s2 is cos(θ1 + θ2) itself: a sum met as one harmonic counts like the cosine
    expanded = sp.cos(t1) * sp.cos(t2) - sp.sin(t1) * sp.sin(t2)
    exprs = [expanded * x, expanded + sp.cos(t3 - t4)]
    assert compound_angles(exprs, AngleBasis(args(exprs))) == [(1, 1, 0, 0), (0, 0, 1, -1)]


def test_conversion_over_compound_angles_is_exact():
    # identities hold and non-identities are not reported as zero, whichever basis the expressions choose
    T = _planar_chain([t1, t2, t3], [l, 2, 1])
    x = T[0, 2]
    ctx, pairs = from_exprs([x - (l * sp.cos(t1) + 2 * sp.cos(t1 + t2) + sp.cos(t1 + t2 + t3)),
                             T[0, 0] ** 2 + T[1, 0] ** 2 - 1, x], compound=True)
    assert ctx.compound and not pairs[0][0] and not pairs[1][0] and len(pairs[2][0]) == 3
    assert is_zero(x - (l * sp.cos(t1) + 2 * sp.cos(t1 + t2) + sp.cos(t1 + t2 + t3)))
    assert not is_zero(x - (l * sp.cos(t1) + 2 * sp.cos(t1 + t2) + sp.cos(t1 + t2 - t3)))
    assert is_zero(T[0, 0] ** 2 + T[1, 0] ** 2 - 1)
    assert not is_zero(T[0, 0] * T[1, 1] - T[0, 1] * T[1, 0] - 1 + sp.sin(t3) ** 2)


def test_spectrum_modulus_and_packed_harmonics():
    """The spectrum's prime has a square root of −1 (coefficients of GF(P)[i] map into GF(P)), and a
    packed harmonic vector adds as its integer and unpacks to its (direction, multiple) pairs."""
    from graspsym.algebra import compound
    assert sp.isprime(compound._P) and compound._P % 4 == 1 and compound._I ** 2 % compound._P == compound._P - 1
    a, b = {0: 3, 2: -5, 7: 1}, {0: -3, 2: 2, 5: -(2 ** 30)}
    assert compound._unpacked(compound._packed(a)) == ((0, 3), (2, -5), (7, 1))
    assert compound._unpacked(compound._packed(a) + compound._packed(b)) == ((2, -3), (5, -(2 ** 30)), (7, 1))
    assert compound._unpacked(-compound._packed(a)) == ((0, -3), (2, 5), (7, -1))


def test_a_products_spectrum_is_the_convolution_of_its_factors_spectra():
    """Constant factors are taken as one scalar, not convolved: the same coefficients as convolving every
    factor, a zero factor gives the zero spectrum, and a product past the cap of harmonics gives None."""
    import random
    from graspsym.algebra import compound
    x, y = sp.symbols("x y", real=True)
    a, b = sp.symbols("a b")
    basis = AngleBasis([x, y, x + y, 2 * x])
    spec = compound._Spectrum(basis, random.Random(1))

    def convolved(factors):
        out = {0: 1}
        for f in factors:
            out = compound._convolve(out, spec(f))
        return out
    rng = random.Random(2)
    atoms = [a, b, sp.Rational(3, 7), sp.sin(x), sp.cos(y), sp.cos(x + y), sp.sin(2 * x), a + sp.sin(y)]
    for _ in range(200):
        factors = [rng.choice(atoms) for _ in range(rng.randrange(2, 5))]
        e = sp.Mul(*factors, evaluate=False)
        assert spec(e) == convolved(factors), e
    zero = sp.sin(x) ** 2 + sp.cos(x) ** 2 - 1                     # identically zero: the empty spectrum
    assert spec(zero) == {} and spec(sp.Mul(a, zero, sp.cos(y), evaluate=False)) == {}
    assert spec(sp.Mul(*[sp.cos(x) + sp.cos(y)] * 5, evaluate=False)) is None     # 32 harmonics > the cap


def _dense_entries(seed=3, n=24, angles=7):
    """Entries of a dense Jacobian: a·cos q_i cos q_j + b·sin(q_i + q_k) + c (many pair sums, each met once or twice)."""
    import random
    rng = random.Random(seed)
    q = sp.symbols(f"q1:{angles + 1}", real=True)
    pick = lambda: q[rng.randrange(angles)]
    return q, [rng.choice([-2, 1, 3]) * sp.cos(pick()) * sp.cos(pick()) + rng.choice([-1, 2]) * sp.sin(pick() + pick())
               + rng.randint(-2, 2) for _ in range(n)]


def test_a_dense_matrix_keeps_its_own_angles_where_pair_sums_would_lengthen_its_entries():
    q, exprs = _dense_entries()
    ctx, fractions = from_exprs(exprs, compound=True)
    assert ctx.angles == list(q)                       # the directions, not a basis of pair sums
    plain_ctx, plain = from_exprs(exprs)
    assert [len(n) for n, _ in fractions] == [len(n) for n, _ in plain]
    for e, (n, _) in zip(exprs, fractions):            # and exact
        assert is_zero(sp.expand(ctx.to_expr(n) - e))

