"""Grasp analysis: textbook grasps, motions, classes, properties, numeric agreement, display."""
import pytest
import sympy as sp
from hypothesis import given, settings, strategies as st, HealthCheck

from graspsym import Contact, Finger, Grasp, Hand, MotionKind, analyze, is_zero, models, nullspace, numeric_rank, rank
from graspsym.grasping.constraints import _rotations, world_constraints
from graspsym.numeric import svd_crosscheck


def _kills(A, B):
    """A · B is exactly zero (rational entries, trig identities)."""
    return all(is_zero(e) for e in A * B)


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
    f = Finger.planar([1, 1, 1], [sp.pi / 2, -sp.pi / 2, sp.pi / 2])
    tip = f.tip()[:2, :]
    red = analyze(Grasp(Hand([f]), [Contact(tip, (0, 1), "PwoF", finger=1, link=3)], p=(1, 3)))
    assert "redundant" in red.classes and red.dim["N(J)"] == 2
    assert all(kind is MotionKind.HAND_ONLY for kind, _, _ in red.motions()[:2])
    dfc = analyze(models.palm_two_fingers(4, "PwoF"))
    assert "defective" in dfc.classes and dfc.dim["N(J^T)"] == 2


def test_palm_grasp_motions_and_hyperstatic():
    a = analyze(models.palm_two_fingers(4, "PwoF"))
    assert a.dim["N(A)"] == 1 and a.coupled == 1
    kind, qd, nu = a.motions()[0]
    assert kind is MotionKind.COUPLED and str(kind) == "coupled (hand drives object)" and nu[1] == 0 and nu[2] == 0 and nu[0] != 0   # slides along x
    hf = analyze(models.palm_two_fingers(4, "HF"))
    assert hf.dim["N(A)"] == 0 and hf.hyperstatic > 0 and "hyperstatic" in hf.classes


def test_world_rotation_keeps_nullspace():
    g = models.fingers_on_sphere(3, ["HF", "SF", "PwoF"])
    Aw, blocks = world_constraints(g)
    assert rank(Aw) == rank(g.A)
    for v in nullspace(Aw, blocks=blocks).basis:
        assert _kills(g.A, v)


def _hand_grasp():
    """A catalogue hand at its closed posture, rational contact frames (sums times rationals in Q·A)."""
    from graspsym import catalogue, shapes
    h = catalogue.three_fingered_hand()
    return shapes.grasp_at_tips(h, shapes.Sphere((0, 0, -120)), "SF", posture="closed", rational=1e-6)


@pytest.mark.parametrize("grasp", [
    lambda: models.fingers_on_sphere(3, ["HF", "SF", "PwoF"]),
    lambda: models.fingers_on_sphere(5, "SF", True, joints=2),
    lambda: models.two_finger_disk("HF", symbolic=True),
    lambda: models.palm_two_fingers(4, "HF"),
    lambda: _hand_grasp(),
])
def test_world_constraints_is_block_diagonal_rotation_of_A(grasp):
    """A_w, computed contact by contact over the nonzero columns, is exactly diag(Q_i) A."""
    g = grasp()
    Aw, _ = world_constraints(g)
    Qs = [sp.Matrix(q) for q in _rotations(g)]
    dense = sp.diag(*Qs) * g.A
    assert Aw.shape == g.A.shape
    assert all(is_zero(x) for x in Aw - dense)
    for c, Q in zip(g.contacts, Qs):       # each Q_i is R_bᵀ R_i (I when the frames agree), orthogonal
        assert all(is_zero(x) for x in Q * Q.T - sp.eye(Q.rows))
        if not g.planar and c.model.name in ("HF", "SF"):
            B = c.R if c.on == "palm" else g.hand.fingers[g.hand.finger_index(c.on[0])].base[:3, :3]
            assert all(is_zero(x) for x in Q[:3, :3] - B.T * c.R)


def test_symbolic_basis_matches_numeric_svd():
    g = models.two_finger_disk("HF", symbolic=True)
    Aw, blocks = world_constraints(g)
    ns = nullspace(Aw, blocks=blocks)
    check = svd_crosscheck(g.A, ns, samples=6)
    assert check["max_residual"] <= 1e-12 and check["nullity_agrees"]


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
        body = {} if fi == "palm" else {"finger": fi + 1, "link": link}
        c = (sp.Rational(k, 3), 0) if fi == "palm" else hand.fingers[fi].link_point(link, (0, 0))[:2, :]
        contacts.append(Contact(c, normals[k], model, **body))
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


@pytest.fixture(scope="module")
def soft_sphere_analysis():
    return analyze(models.fingers_on_sphere(3, "SF", symbolic=True))


def test_analyze_symbolic_soft_finger_hand(soft_sphere_analysis):
    a = soft_sphere_analysis
    # each 3-joint finger cannot produce the 4 components a soft contact transmits: one load per
    # finger is carried by the structure; 12 contact components on 6 object freedoms: 6 internal forces
    assert a.dim == {"N(A)": 3, "N(J)": 0, "N(G^T)": 0, "N(G)": 6, "N(J^T)": 3}
    assert a.classes == ["graspable", "defective"]


def test_long_symbolic_bases_are_summarised_in_latex(soft_sphere_analysis):
    a = soft_sphere_analysis
    text = sp.latex(a)
    assert len(text) < 3000 and r"\dim N(G) = 6\ \text{(a basis with long entries, not printed)}" in text
    assert "basis}" not in text and "texttt" not in text          # the page speaks of the mechanics
    assert len(a.N_G.basis) == 6                       # the basis itself is all there


def test_summary_names_every_class_with_its_reason():
    text = str(analyze(models.palm_two_fingers(4, "HF")))
    assert "classes: graspable, defective, hyperstatic" in text
    assert "hyperstatic: N(G) ∩ N(J^T) has dimension" in text


def test_analyze_refuses_what_is_not_a_grasp():
    with pytest.raises(TypeError, match="grasp: expected a Grasp, got Mechanism"):
        analyze(models.four_bar())



def _measured(g):
    """The same grasp with every number a float (measured data)."""
    import math
    fl = lambda v: tuple(float(x) for x in v)
    fingers = [Finger([tuple(float(x) for x in row) + (k,) for row, k in zip(f.dh, f.kinds)],
                      base=f.base.evalf(), name=f.name, planar=f.planar) for f in g.hand.fingers]
    contacts = [Contact(fl(c.point()), fl(c.normal()), c.model, tangent=fl(c.t[:2, :] if c.planar else c.t), finger=c.finger, link=c.link)
                for c in g.contacts]
    assert math.isfinite(float(g.p[0]))
    return Grasp(Hand(fingers), contacts, p=fl(g.p[:2, :] if g.planar else g.p))


@pytest.mark.parametrize("make", [lambda: models.palm_two_fingers(4, "PwoF"), lambda: models.palm_two_fingers(5, "HF"),
                                  lambda: models.three_finger_sphere("SF"), lambda: models.fingers_on_sphere(2, "HF"),
                                  lambda: models.basketball_palming(("HF", "PwoF"))])
def test_measured_grasps_get_the_same_analysis_numerically(make):
    g = make()
    exact, measured = analyze(g), analyze(_measured(g))
    assert measured.numeric and not exact.numeric
    assert measured.dim == exact.dim and measured.classes == exact.classes and measured.hyperstatic == exact.hyperstatic
    kinds = [k for k, _, _ in measured.motions()]
    assert kinds.count(MotionKind.HAND_ONLY) == exact.dim["N(J)"] and kinds.count(MotionKind.OBJECT_ONLY) == exact.dim["N(G^T)"]
    assert len(measured.N_G.singular_values) == min(g.G.shape) and "numerically: SVD" in measured.N_G.verified
    assert "σ counted when σ > 1e-09·σ_max" in str(measured)
    import numpy as np
    A = np.array(measured.grasp.A.evalf(), dtype=float)
    for v in measured.N_A.basis:
        assert np.linalg.norm(A @ np.array(v.evalf(), dtype=float)) < 1e-9


def test_mixed_floats_and_symbols_say_how_to_proceed():
    q = sp.Symbol("q", real=True)
    f = Finger.planar([1.5], [q])
    g = Grasp(Hand([f]), [Contact(f.tip()[:2, :], (1.0, 0.0), "HF", finger=1, link=1)])
    with pytest.raises(ValueError, match=r"grasp: mixes floating-point numbers with the symbols \['q'\].*grasp.at"):
        analyze(g)


def test_a_basis_far_past_what_is_shown_is_summarised_without_being_built(monkeypatch):
    from graspsym.grasping.analysis import GraspAnalysis
    a = analyze(models.three_finger_sphere("HF", symbolic=True))
    tree = a.N_G.tree_size
    assert tree > 1000                                    # three fingers' coupled minors, as ring trees
    monkeypatch.setattr(GraspAnalysis, "DISPLAY_TREE", 1000)
    text = a._repr_latex_()
    assert r"\dim N(G) = 3\ \text{(a basis with long entries, not printed)}" in text
    assert a.N_G._shown is None                            # its expressions were never built
    monkeypatch.setattr(GraspAnalysis, "DISPLAY_TREE", 10 ** 9)
    monkeypatch.setattr(GraspAnalysis, "DISPLAY_OPS", 10)
    assert "not printed" in a._repr_latex_() and a.N_G._shown is not None     # counted as before


def test_nullspaces_print_as_spans_of_vectors_with_integer_content():
    ball = analyze(models.basketball_palming(("HF", "HF")))
    tex = ball._repr_latex_()
    # N(G) = span{¼(1, √3, 0, 1, 0, √3)}: no factor in front, the vector scaled to integer content
    assert r"N(G) = \operatorname{span}\{(1, \sqrt{3}, 0, 1, 0, \sqrt{3})\}" in tex
    assert r"N(G^T) = \operatorname{span}\{(0, \sqrt{3}, 0, \sqrt{3}, 0, -1)\}" in tex      # the spin about c1c2
    assert r"\frac{1}{4}" not in tex and r"N(J) = \{0\}" in tex
    assert r"\text{indeterminate } (N(G^T) \ne 0)" in tex and r"\text{defective } (N(J^T) \ne 0)" in tex
    assert ball.N_G.basis[0][0] == sp.Rational(1, 4)           # the basis itself is unchanged
    five = analyze(models.palm_two_fingers(5, "PwoF"))._repr_latex_()
    assert r"\operatorname{span}\{(1, 1, 0, 0, 0),\ (-4, 0, 1, -1, 4)\}" in five
    hf = analyze(models.palm_two_fingers(4, "HF"))._repr_latex_()
    assert r"\dim\,(N(G) \cap N(J^T)) = 3" in hf and r"\text{hyperstatic } (N(G) \cap N(J^T) \ne 0)" in hf
    assert hf.count(r"\operatorname{span}") == 1 and hf.count(r"&\qquad (") == 1     # five tuples on two lines


def test_a_symbolic_basis_prints_as_named_columns():
    tex = analyze(models.two_finger_disk("HF", symbolic=True))._repr_latex_()
    assert r"N(G) = \operatorname{span}\{b_1\}" in tex and "b_{1} &= " in tex
