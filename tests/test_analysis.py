"""Closed-form analysis: textbook grasps, singular sets, properties, numeric agreement."""
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings, strategies as st, HealthCheck

from graspsym import Contact, Finger, Grasp, Hand, analyze, models, nullspace, rank
from graspsym.analysis import mobility_analysis, singular_set, world_constraints
from graspsym.linalg import numeric_rank
from graspsym.numeric import svd_crosscheck
from graspsym.exact import is_zero


def _kills(A, B):
    """A · B is exactly zero (rational entries, trig identities)."""
    return all(is_zero(e) for e in A * B)


def test_trig_identity_is_zero_in_rank():
    q = sp.Symbol("q", real=True)
    M = sp.Matrix([[sp.sin(q) ** 2 + sp.cos(q) ** 2 - 1, sp.sin(2 * q) - 2 * sp.sin(q) * sp.cos(q)], [sp.cos(q), 1]])
    assert rank(M) == 1
    ns = nullspace(M)
    assert ns.nullity == 1


def test_nonzero_never_taken_for_zero():
    q = sp.Symbol("q", real=True)
    tiny = sp.sin(q) ** 2 + sp.cos(q) ** 2 - 1 + sp.Rational(1, 10**30)
    assert rank(sp.Matrix([[tiny]])) == 1


def test_two_hard_fingers_opposite_on_sphere():
    a = analyze(models.fingers_on_sphere(2, "HF"))
    assert a.rank_G == 5 and a.dim["N(G^T)"] == 1 and a.dim["N(G)"] == 1
    assert "indeterminate" in a.classes
    (w,) = a.N_GT.basis                       # rotation about the contact line (the x axis)
    assert w[:3, :] == sp.zeros(3, 1) and w[4] == 0 and w[5] == 0 and w[3] != 0
    (lam,) = a.N_G.basis                      # squeeze: equal normal components
    assert lam[0] == lam[3] and lam[0] != 0 and all(lam[i] == 0 for i in (1, 2, 4, 5))


def test_two_soft_fingers_are_not_indeterminate():
    a = analyze(models.fingers_on_sphere(2, "SF"))
    assert a.rank_G == 6 and a.dim["N(G^T)"] == 0 and "indeterminate" not in a.classes
    assert a.dim["N(G)"] == 2                 # squeeze and opposed twisting


def test_three_hard_fingers_at_120_degrees():
    a = analyze(models.three_finger_sphere("HF"))
    assert a.rank_G == 6 and a.dim["N(G)"] == 3
    assert a.classes == ["graspable"]


def test_four_frictionless_contacts_on_a_box():
    a = analyze(models.box_four_contacts())
    assert a.rank_G == 3 and a.dim["N(G^T)"] == 3 and a.dim["N(G)"] == 1
    (lam,) = a.N_G.basis
    assert lam[0] * lam[2] < 0                # mixed signs: no squeeze, no form closure


def test_redundant_and_defective_planar_hands():
    q = sp.symbols("q1:4")
    f = Finger.planar([1, 1, 1], [sp.pi / 2, -sp.pi / 2, sp.pi / 2])
    tip = f.tip()[:2, :]
    red = analyze(Grasp(Hand([f]), [Contact(tip, (0, 1), "PwoF", on=(0, 3))], p=(1, 3)))
    assert "redundant" in red.classes and red.dim["N(J)"] == 2
    assert all(kind.startswith("hand only") for kind, _, _ in red.motions()[:2])
    dfc = analyze(models.palm_two_fingers(4, "PwoF"))
    assert "defective" in dfc.classes and dfc.dim["N(J^T)"] == 2


def test_palm_grasp_motions_and_hyperstatic():
    a = analyze(models.palm_two_fingers(4, "PwoF"))
    assert a.dim["N(A)"] == 1 and a.coupled == 1
    kind, qd, nu = a.motions()[0]
    assert kind.startswith("coupled") and nu[1] == 0 and nu[2] == 0 and nu[0] != 0   # slides along x
    hf = analyze(models.palm_two_fingers(4, "HF"))
    assert hf.dim["N(A)"] == 0 and hf.hyperstatic > 0 and "hyperstatic" in hf.classes


def test_three_bar_aligned_found_in_closed_form_and_first_order_only():
    x, y = sp.symbols("x y", real=True)
    generic, conds = singular_set(models.three_bar((x, y)).constraint_matrix())
    assert generic == 0
    assert [(c.condition, c.mobility) for c in conds] == [(y, 1)]
    ma = mobility_analysis(models.three_bar((1, 0)))
    assert ma.generic == 1 and ma.count.raw == 0 and ma.second_order == "does not extend" and ma.finite == 0
    assert mobility_analysis(models.four_bar()).second_order == "extends"


def test_concurrent_normals_and_bennett():
    assert models.concurrent_contacts(True).mobility() == 1
    assert models.concurrent_contacts(False).mobility() == 0
    b = mobility_analysis(models.bennett_linkage())
    assert b.count.raw == -2 and b.generic == 1 and b.exceeds_count


def test_two_finger_singularity_sin_q2():
    q = sp.symbols("q1:3", real=True)
    f = Finger.planar([1, 1], q)
    J = f.link_point(2, (0, 0))[:2, :].jacobian(q)
    generic, conds = singular_set(J)
    assert generic == 0
    assert {c.condition for c in conds} == {sp.sin(q[1])}
    assert all(c.mobility == 1 for c in conds)


def test_world_rotation_keeps_nullspace():
    g = models.fingers_on_sphere(3, ["HF", "SF", "PwoF"])
    Aw, blocks = world_constraints(g)
    assert rank(Aw) == rank(g.A)
    for v in nullspace(Aw, blocks=blocks).basis:
        assert _kills(g.A, v)


def test_symbolic_basis_matches_numeric_svd():
    g = models.two_finger_disk("HF", symbolic=True)
    Aw, blocks = world_constraints(g)
    ns = nullspace(Aw, blocks=blocks)
    check = svd_crosscheck(g.A, ns, samples=6)
    assert check["max_residual"] <= 1e-12 and check["nullity_agrees"]


def test_float_input_numeric_rank_with_tolerance():
    # a four-bar closed by a numeric solver to ~10 digits: exact rank of rounded numbers would be wrong
    m = models.three_bar((sp.Float("1.00000000003"), sp.Float("0.00000000002")))
    assert m.mobility() == 1
    r, sv, thr = numeric_rank(m.constraint_matrix())
    assert r == 5 and sv[-1] < thr


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(st.sampled_from(["PwoF", "HF"]), st.integers(0, 5)), min_size=1, max_size=4))
def test_property_rank_plus_nullity_and_classes(spec):
    f1 = Finger.planar([1, 1], [sp.pi / 3, sp.pi / 6], base=(-2, 0))
    f2 = Finger.planar([2], [2 * sp.pi / 3], base=(2, 0))
    hand = Hand([f1, f2])
    places = [(0, 1), (0, 2), (1, 1), ("palm", 0), (0, 2), (1, 1)]
    normals = [(1, 0), (sp.Rational(3, 5), sp.Rational(4, 5)), (-1, 0), (0, 1), (0, -1), (-sp.Rational(4, 5), sp.Rational(3, 5))]
    contacts = []
    for model, k in spec:
        fi, link = places[k]
        on = "palm" if fi == "palm" else (fi, link)
        c = (sp.Rational(k, 3), 0) if on == "palm" else hand.fingers[fi].link_point(link, (0, 0))[:2, :]
        contacts.append(Contact(c, normals[k], model, on=on))
    g = Grasp(hand, contacts, p=(0, 1))
    a = analyze(g)
    assert a.rank_A + a.dim["N(A)"] == g.A.cols
    assert a.rank_G + a.dim["N(G)"] == g.G.cols
    assert a.rank_G + a.dim["N(G^T)"] == g.G.rows
    assert a.dim["N(A)"] >= a.dim["N(J)"] + a.dim["N(G^T)"]
    assert a.rank_A == numeric_rank(g.A)[0]
    assert ("redundant" in a.classes) == (a.dim["N(J)"] > 0)
    assert ("graspable" in a.classes) == (a.dim["N(G)"] > 0)
    if a.N_A.basis:
        B = a.N_A.matrix()
        assert rank(B) == B.cols
        assert _kills(g.A, B)


def test_elbow_finger_singularities_in_textbook_form():
    # the spatial elbow finger (abduction, two flexion joints, unit links): det J = sin θ3 (cos θ2 + cos(θ2+θ3))
    th = sp.symbols("t1:4", real=True)
    f = Finger([(th[0], 0, 0, sp.pi / 2), (th[1], 0, 1, 0), (th[2], 0, 1, 0)])
    J = f.tip().jacobian(th)
    generic, conds = singular_set(J)
    assert generic == 0
    found = {c.condition for c in conds}
    assert sp.sin(th[2]) in found
    other = [c for c in found if c != sp.sin(th[2])]
    assert len(other) == 1 and is_zero(sp.expand_trig(other[0]**2 - (sp.cos(th[1]) + sp.cos(th[1] + th[2]))**2))
    # stretched (θ3 = 0): one lost direction; folded (θ3 = π) with equal links the tip sits on the
    # abduction axis as well: two
    mob = {c.substitution[th[2]]: c.mobility for c in conds if c.condition == sp.sin(th[2])}
    assert mob == {0: 1, sp.pi: 2}
