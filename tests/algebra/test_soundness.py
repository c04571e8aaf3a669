"""Soundness: exact ranks and nullspaces of tricky matrices and grasps against a 50-digit SVD.

Entries mix related angles (q and q/2, q ± r and q, 2q), rational multiples of π (cos π/7,
sin(q + π/3), the nested radical sin 2π/5), algebraic angles (sin 1/3 and cos 2/3), several
square roots, and rows built as combinations of other rows, so that ranks drop for reasons a
heuristic zero test misses.  The reference is the numeric rank of the matrix evaluated at a
random point with 50 digits (mpmath), σ counted when σ > 1e-30·max(1, σ_max).  Any disagreement fails.
Run more examples with ``pytest --fuzz N`` (N examples per fuzzer).
"""
import os
import random

import mpmath
import sympy as sp
from hypothesis import HealthCheck, given, settings, strategies as st

from graspsym import Contact, Finger, Grasp, Hand, analyze, nullspace, rank

q, r = sp.symbols("q r", real=True)
pi = sp.pi
ATOMS = [sp.sin(q), sp.cos(q), sp.sin(q / 2), sp.cos(q / 2), sp.sin(2 * q), sp.cos(q + r), sp.sin(q - r), sp.sin(r),
         q, r, sp.Integer(1), sp.sqrt(2), sp.sqrt(3), sp.sqrt(6), sp.sin(sp.Rational(1, 3)), sp.cos(sp.Rational(2, 3))]
#: rational multiples of π, one family per example (sevenths; fifths with the nested radical sin 2π/5; thirds)
FAMILIES = [[sp.cos(pi / 7), sp.cos(2 * pi / 7), sp.sin(q + 3 * pi / 7)],
            [sp.sin(2 * pi / 5), sp.cos(2 * pi / 5), sp.sin(pi / 5), sp.cos(q + pi / 5)],
            [sp.sin(q + pi / 3), sp.cos(q + 2 * pi / 3), sp.sin(pi / 3)]]
SPECIAL = [None, None, None, 0, pi, pi / 2, pi / 3]
FUZZ = int(os.environ.get("GRASPSYM_FUZZ_EXAMPLES", "0"))
#: equal forms over other angles: a dependent row written with these is the same function in other words
REWRITE = {sp.sin(q): 2 * sp.sin(q / 2) * sp.cos(q / 2), sp.cos(q): 1 - 2 * sp.sin(q / 2) ** 2,
           sp.cos(sp.Rational(2, 3)): 2 * sp.cos(sp.Rational(1, 3)) ** 2 - 1,
           sp.cos(2 * pi / 7): 2 * sp.cos(pi / 7) ** 2 - 1, sp.sin(2 * q): 4 * sp.sin(q / 2) * sp.cos(q / 2) ** 3
           - 4 * sp.sin(q / 2) ** 3 * sp.cos(q / 2), sp.cos(q + r): sp.cos(q) * sp.cos(r) - sp.sin(q) * sp.sin(r)}


def _rewritten(e):
    """``e`` with its angles written over others (q over q/2, 2/3 over 1/3, 2π/7 over π/7)."""
    return e.xreplace(REWRITE).xreplace({sp.sin(q): REWRITE[sp.sin(q)], sp.cos(q): REWRITE[sp.cos(q)]})


def _at(M, point, digits):
    """M at ``point`` as an mpmath matrix: q, r as ``digits`` + 10 digit floats, each entry evaluated to that precision."""
    N = M.xreplace({k: sp.Float(v, digits + 10) for k, v in point.items()})
    with mpmath.workdps(digits):
        return mpmath.matrix([[mpmath.mpf(N[i, j].evalf(digits + 10)) for j in range(N.cols)] for i in range(N.rows)])


def _reference(M, seed: int, digits: int = 50):
    """(numeric rank at a random point, the point): 50-digit SVD."""
    rng = random.Random(seed)
    point = {q: sp.Rational(rng.randint(-3000, 3000), 997), r: sp.Rational(rng.randint(-3000, 3000), 991)}
    with mpmath.workdps(digits):
        sv = mpmath.svd_r(_at(M, point, digits), compute_uv=False)
        # relative to the data's scale, at least 1: an exact zero evaluates to ~1e-50, not to 0
        scale = max([abs(x) for x in sv] + [mpmath.mpf(1)])
        return sum(1 for x in sv if abs(x) > mpmath.mpf(10) ** -30 * scale), point


def _residual(M, basis, point, digits: int = 50):
    """max ‖M v‖ / ‖v‖ over the basis, at ``point``, with ``digits`` digits."""
    if not basis:
        return mpmath.mpf(0)
    with mpmath.workdps(digits):
        A, B = _at(M, point, digits), _at(sp.Matrix.hstack(*basis), point, digits)
        R = A * B
        return max(mpmath.norm(R[:, k]) / mpmath.norm(B[:, k]) for k in range(B.cols))


@st.composite
def tricky_matrices(draw):
    rows, cols = draw(st.integers(1, 3)), draw(st.integers(1, 4))
    coeff = st.integers(-2, 2)
    atoms = st.sampled_from(ATOMS + draw(st.sampled_from(FAMILIES)))

    def entry():
        terms = draw(st.lists(st.tuples(coeff, atoms, atoms), min_size=1, max_size=3))
        return sum(c * a * b for c, a, b in terms)

    M = [[entry() for _ in range(cols)] for _ in range(rows)]
    for _ in range(draw(st.integers(0, 2))):                  # dependent rows through tricky multipliers
        a, b = draw(atoms), draw(atoms)
        i, j = draw(st.integers(0, len(M) - 1)), draw(st.integers(0, len(M) - 1))
        M.append([_rewritten(a * x + b * y) if draw(st.booleans()) else a * x + b * y for x, y in zip(M[i], M[j])])
    M = sp.Matrix(M)
    special = draw(st.sampled_from(SPECIAL))
    numeric_angles = any(not f.args[0].free_symbols and not f.args[0].has(pi) for f in M.atoms(sp.sin, sp.cos))
    # q = π/2 makes π polynomial beside sin(1/3): undecidable, refused (tested in test_convert)
    return M.subs(q, special) if special is not None and not numeric_angles else M


@settings(max_examples=FUZZ or 200, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(tricky_matrices(), st.integers(0, 10**6))
def test_exact_rank_and_nullspace_agree_with_a_50_digit_svd(M, seed):
    expected, point = _reference(M, seed)
    assert rank(M) == expected
    ns = nullspace(M)
    assert ns.rank == expected and len(ns.basis) == M.cols - expected
    assert _residual(M, ns.basis, point) < mpmath.mpf(10) ** -35


ANGLES = [q, q / 2, 2 * q, -q, q + r, sp.Integer(0), pi, pi / 2, pi / 3, 2 * pi / 5, sp.Rational(1, 3)]


@st.composite
def tricky_grasps(draw):
    """Planar grasps whose joint angles and contact normals are related in the ways above."""
    fingers = []
    for k in range(draw(st.integers(1, 2))):
        n = draw(st.integers(1, 3))
        fingers.append(Finger.planar([draw(st.sampled_from([1, 2, sp.sqrt(2)])) for _ in range(n)],
                                     [draw(st.sampled_from(ANGLES)) for _ in range(n)], base=(3 * k - 1, 0)))
    hand = Hand(fingers)
    contacts = []
    for _ in range(draw(st.integers(1, 3))):
        k = draw(st.integers(0, len(fingers) - 1))
        link = draw(st.integers(1, fingers[k].n))
        c = fingers[k].link_point(link, (0, 0))[:2, :]
        phi = draw(st.sampled_from(ANGLES))
        contacts.append(Contact(c, (sp.cos(phi), sp.sin(phi)), draw(st.sampled_from(["PwoF", "HF"])), finger=k + 1, link=link))
    return Grasp(hand, contacts, p=(draw(st.integers(-1, 1)), 2))


@settings(max_examples=FUZZ or 40, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(tricky_grasps(), st.integers(0, 10**6))
def test_grasp_ranks_agree_with_a_50_digit_svd(g, seed):
    a = analyze(g)
    for M, got in ((g.G, a.rank_G), (g.J, a.rank_J), (g.A, a.rank_A)):
        if M.rows and M.cols:
            assert got == _reference(M, seed)[0]


def test_the_issues_examples_have_their_true_ranks():
    assert rank(sp.Matrix([[sp.sin(q), 1], [2 * sp.sin(q / 2) * sp.cos(q / 2), 1]])) == 1
    q1, q2 = sp.symbols("q1 q2")
    f = Finger.planar([1, 1], [q1, q2])
    c = f.tip()[:2, 0]
    g = Grasp(Hand([f]), [Contact(c, (sp.cos(q1 + q2), sp.sin(q1 + q2)), "PwoF", finger=1, link=2),
                          Contact(c, tuple(f.frames[2][:2, 0]), "PwoF", finger=1, link=2)], p=(3, 0))
    assert analyze(g.at({q1: sp.Rational(1, 3), q2: sp.Rational(1, 3)})).rank_G == 1
    assert rank(sp.Matrix([[sp.cos(2 * pi / 7), 1], [2 * sp.cos(pi / 7) ** 2 - 1, 1]])) == 1
    assert rank(sp.Matrix([[sp.sqrt(2), sp.sqrt(5), sp.sqrt(13), sp.sqrt(17), sp.sqrt(29)]])) == 1
    M = sp.Matrix([[sp.sqrt(2), sp.sqrt(5), sp.sqrt(13), sp.sqrt(17), sp.sqrt(29)],
                   [sp.sqrt(10), 5, sp.sqrt(65), sp.sqrt(85), sp.sqrt(145)]])       # row 2 = √5 · row 1
    assert rank(M) == 1 and nullspace(M).nullity == 4


def test_a_grasp_whose_one_angle_sum_no_basis_change_can_take_is_analysed():
    # the fuzzer's case: the only candidate sum, 2/3 − 2q over the directions (1/3, q), has no entry ±1,
    # so no basis change takes it, and the estimate of the change must not be read from a basis never made
    third = sp.Rational(1, 3)
    f = Finger.planar([1, 1], [third, third], base=(-1, 0))
    g = Grasp(Hand([f]), [Contact(f.link_point(2, (0, 0))[:2, :], (sp.cos(2 * q), sp.sin(2 * q)), "PwoF",
                                  finger=1, link=2)], p=(0, 2))
    a = analyze(g)
    assert (a.rank_G, a.rank_J, a.rank_A) == (1, 1, 1)
    for M, got in ((g.G, a.rank_G), (g.J, a.rank_J), (g.A, a.rank_A)):
        assert got == _reference(M, 0)[0]
