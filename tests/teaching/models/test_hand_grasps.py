"""Grasps by hands: the lecture's counts and mobilities, the sphere factory's variants and refusals."""
import pytest
import sympy as sp

from graspsym import analyze, is_zero, models, rank


def test_palm_grasp_counts_and_true_mobility():
    g4 = models.palm_two_fingers(4, "PwoF")
    assert g4.constraint_count().raw == 1
    assert g4.constraint_count().N == 4 and g4.constraint_count().J == 6
    assert g4.A.cols - g4.A.rank() == 1
    g5 = models.palm_two_fingers(5, "PwoF")
    assert g5.constraint_count().raw == 0 and g5.constraint_count().J == 7
    assert g5.A.cols - g5.A.rank() == 0
    ghf = models.palm_two_fingers(4, "HF")
    assert ghf.constraint_count().raw == -3 and ghf.constraint_count().F == 0
    assert ghf.A.cols - ghf.A.rank() == 0


def test_fingers_on_sphere_factory_variants():
    g = models.fingers_on_sphere(5, "SF", symbolic=True, joints=4,
                                 directions=[(1, 0), (sp.Rational(3, 5), sp.Rational(4, 5)),
                                             (-sp.Rational(3, 5), sp.Rational(4, 5)), (-1, 0), (0, -1)])
    assert g.A.shape == (20, 26) and g.nq == 20 and all(f.n == 4 for f in g.hand.fingers)
    lengths = models.fingers_on_sphere(3, "HF", symbolic=True, symbolic_lengths=True)
    names = {str(s) for s in lengths.A.free_symbols}
    assert {"b", "p_x", "a1_2", "a3_3"} <= names and lengths.shape is None
    nominal = models.fingers_on_sphere(4, "HF")
    assert [c.c for c in nominal.contacts][1] == sp.Matrix([0, 1, 1])     # the equator, at 90°
    assert analyze(nominal).dim["N(G)"] == 6


def test_fingers_on_sphere_refuses_bad_requests():
    with pytest.raises(ValueError, match="joints: expected an integer >= 2"):
        models.fingers_on_sphere(3, "HF", joints=4)
    with pytest.raises(ValueError, match="symbolic_lengths: needs symbolic=True"):
        models.fingers_on_sphere(3, "HF", symbolic_lengths=True)
    with pytest.raises(ValueError, match="directions: expected 3"):
        models.fingers_on_sphere(3, "HF", directions=[(1, 0)])
    with pytest.raises(ValueError, match="model: expected one model or 3"):
        models.fingers_on_sphere(3, ["HF", "SF"])


def test_symbolic_sphere_hand_is_singular_where_a_finger_stretches():
    g = models.fingers_on_sphere(3, "HF", symbolic=True)
    th = sp.symbols("theta1_1:4", real=True)
    stretched = g.at({th[2]: 0})
    assert g.J.cols - rank(g.J) == 0 and stretched.J.cols - rank(stretched.J) == 1


def test_closing_hand_holds_a_real_sphere_at_every_pose():
    """Every member of the family: the tips on the sphere's equator, the normals at its centre."""
    g = models.closing_on_sphere()
    (_, centre, radius) = g.shape
    for c in g.contacts:
        r = c.c - sp.Matrix(centre)
        assert is_zero((r.T * r)[0] - radius ** 2)                               # on the sphere
        assert all(is_zero(e) for e in r + radius * c.n)                          # normal into it, at the centre
    nominal = models.closing_on_sphere(q=(sp.pi / 2, -sp.pi / 2))
    assert nominal.G == models.three_finger_sphere("HF").G and nominal.J == models.three_finger_sphere("HF").J


def test_closing_hand_is_singular_where_J_is_and_A_keeps_its_rank():
    a = analyze(models.closing_on_sphere())
    q2, q3 = sp.symbols("q2 q3", real=True)
    assert {f for f, _ in a.N_A.minor_factors} == {sp.cos(q2) + sp.cos(q2 + q3), sp.sin(q3)}
    straight = analyze(models.closing_on_sphere(q=(sp.pi / 3, 0)))
    assert straight.rank_J == 6 and straight.rank_A == 9 and straight.hyperstatic == 0


def test_closing_hand_refuses_poses_without_a_sphere():
    with pytest.raises(ValueError, match=r"q: at q = \(0, 0\).*expected ρ > 0"):
        models.closing_on_sphere(q=(0, 0))                      # the tips meet on the palm's axis
    with pytest.raises(ValueError, match="clear of the palm"):
        models.closing_on_sphere(q=(2 * sp.pi / 3, -sp.pi / 3))  # a sphere of radius 2 at height √3
    with pytest.raises(ValueError, match="q: expected the two flexion angles"):
        models.closing_on_sphere(q=(1,))


def test_box_on_palm_slides_to_finger_1s_knuckle_and_stops():
    g4, g5 = models.box_on_palm(4, "PwoF"), models.box_on_palm(5, "PwoF")
    assert (g4.constraint_count().raw, g5.constraint_count().raw, g5.constraint_count().J) == (1, 0, 7)
    # the one free motion of four contacts is the slide, one finger pushing and the other yielding
    (v,) = analyze(g4).N_A.basis
    assert v[3] == v[4] == 0 and v[2] != 0 and v[0] == v[1] != 0          # ν = (v_x, 0, 0)
    # after sliding left by 1 the box's corner (-2, 0) touches the palm and finger 1's knuckle; every
    # contact is where the box is: tips on its sides, corners on the palm, fingertips at their links' ends
    box = [sp.Matrix(p) for p in g5.shape[1]]
    assert box[0] == sp.Matrix([-2, 0]) and g5.contacts[4].c[:2, 0] == box[0] == g5.contacts[2].c[:2, 0]
    assert [f.tip()[:2, 0].T for f in g5.hand.fingers] == [sp.Matrix([[-2, sp.sqrt(5)]]), sp.Matrix([[0, 1]])]
    assert [f.tip()[:2, 0].T for f in g4.hand.fingers] == [sp.Matrix([[-1, 2]]), sp.Matrix([[1, 2]])]
    assert g5.A.cols - g5.A.rank() == 0 and analyze(g5).dim["N(G)"] == 2
    hf = models.box_on_palm(4, "HF")
    assert hf.constraint_count().raw == -3 and analyze(hf).hyperstatic == 3
    with pytest.raises(ValueError, match="n_contacts: expected 4 or 5"):
        models.box_on_palm(3)


@pytest.mark.parametrize("call, message", [
    (lambda: models.fingers_on_sphere("3"), "n_fingers: expected a positive integer"),
    (lambda: models.fingers_on_sphere(2, directions=[(1,), (0, 1)]), r"directions\[0\]: expected a vector"),
    (lambda: models.fingers_on_sphere(3, symbolic="yes"), "symbolic: expected True or False"),
    (lambda: models.closing_on_sphere(q=("pi/2", 0)), r"q\[0\]: expected a number"),
    (lambda: models.basketball_palming(("HF", "rubber")), r"models\[1\]: expected a contact model"),
    (lambda: models.basketball_palming("HF"), "models: expected two contact models")])
def test_a_bad_argument_of_a_hand_grasp_is_named(call, message):
    with pytest.raises((TypeError, ValueError), match=message):
        call()
