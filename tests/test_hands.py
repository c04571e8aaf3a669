"""Fingers (DH and planar chains) and hands: kinematics, Z_i, read-only values, subs/moved."""
import pytest
import sympy as sp

from graspsym import Finger, Hand, JointKind, is_zero
from graspsym.spatial import rot_z, transform

q1, q2, d = sp.symbols("q1 q2 d", real=True)


def test_planar_chain_forward_kinematics():
    f = Finger.planar([1, 2], [q1, q2], base=(1, 0))
    tip = f.tip()
    assert is_zero(tip[0] - (1 + sp.cos(q1) + 2 * sp.cos(q1 + q2)))
    assert is_zero(tip[1] - (sp.sin(q1) + 2 * sp.sin(q1 + q2)))
    assert f.kinds == (JointKind.R, JointKind.R) and f.q == (q1, q2) and f.planar


def test_prismatic_joint_in_Z():
    f = Finger([(0, d, 0, 0, "P"), (q1, 0, 1, 0, JointKind.R)])
    h = Hand([f])
    Z = h.Z((1, 2), f.tip())
    assert Z[:3, 0] == sp.Matrix([0, 0, 1]) and Z[3:, 0] == sp.zeros(3, 1)      # slides along z_0
    assert Z[3:, 1] == sp.Matrix([0, 0, 1])
    assert f.q == (d, q1)


def test_Z_is_zero_off_the_chain():
    f1, f2 = Finger.planar([1], [q1]), Finger.planar([1], [q2], base=(3, 0))
    h = Hand([f1, f2])
    Z = h.Z((2, 1), f2.tip())
    assert Z[:, 0] == sp.zeros(6, 1) and Z[:, 1] != sp.zeros(6, 1) and h.Z("palm", f2.tip()) == sp.zeros(6, 2)


def test_dh_row_of_wrong_length_or_kind():
    with pytest.raises(ValueError, match=r"dh\[1\]: expected a DH row \(θ, d, a, α\) .*got length 3"):
        Finger([(0, 0, 1, 0), (0, 0, 1)])
    with pytest.raises(ValueError, match=r"dh\[0\]: joint kind must be 'R' or 'P'"):
        Finger([(0, 0, 1, 0, "S")])
    with pytest.raises(TypeError, match="dh: expected a sequence of DH rows"):
        Finger(5)
    with pytest.raises(ValueError, match="q: expected one joint variable per link"):
        Finger.planar([1, 1], [q1])


def test_links_and_hand_names_checked():
    f = Finger.planar([1, 1], [q1, q2], name="index")
    with pytest.raises(ValueError, match="link: finger index has links 0..2, got 3"):
        f.link_point(3, (0, 0))
    with pytest.raises(ValueError, match="fingers: finger names must be distinct"):
        Hand([f, Finger.planar([1], [q1], name="index")])
    with pytest.raises(TypeError, match=r"fingers\[0\]: expected a Finger"):
        Hand(["index"])


def test_fingers_and_hands_are_read_only():
    f = Finger.planar([1, 1], [q1, q2])
    h = Hand([f])
    with pytest.raises(AttributeError, match="Finger is read-only"):
        f.base = sp.eye(4)
    with pytest.raises(AttributeError, match="Hand is read-only"):
        h.fingers = ()
    with pytest.raises(TypeError):
        f.frames[1][0, 3] = 7


def test_subs_and_moved():
    f = Finger.planar([1, 1], [q1, q2], name="index")
    g = f.subs({q1: 0, q2: sp.pi / 2})
    assert g.tip() == sp.Matrix([1, 1, 0]) and g.name == "index" and g.planar and g.q == (0, sp.pi / 2)
    T = transform(rot_z(sp.pi / 2), (0, 0, 1))
    m = g.moved(T)
    assert m.tip() == sp.Matrix([-1, 1, 1]) and not m.planar
    assert m.kinds == g.kinds and m.dh == g.dh


def test_display():
    f = Finger([(q1, 0, 1, 0), (0, d, 0, 0, "P")], name="f")
    assert str(f).splitlines()[0] == "Finger f (RP, 2 joints)"
    assert r"\mathrm{P}" in sp.latex(f)
    assert str(Hand([f])).startswith("Hand : palm + 1 fingers, n_q = 2")
