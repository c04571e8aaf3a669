"""Hands: Z_i of a point on a link (zero off its chain), finger names and types checked."""
import pytest
import sympy as sp

from graspsym import Finger, Hand, JointKind

q1, q2, d = sp.symbols("q1 q2 d", real=True)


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


def test_hand_finger_names_and_types_checked():
    f = Finger.planar([1, 1], [q1, q2], name="index")
    with pytest.raises(ValueError, match="fingers: finger names must be distinct"):
        Hand([f, Finger.planar([1], [q1], name="index")])
    with pytest.raises(TypeError, match=r"fingers\[0\]: expected a Finger"):
        Hand(["index"])


def test_a_coupling_or_a_point_given_as_text_is_refused_not_run(tmp_path):
    """coupling went to sympy.ImmutableMatrix and Z's c into SymPy arithmetic: both parse (and run) a string."""
    import numpy as np
    mark = tmp_path / "payload_ran"
    payload = f"__import__('pathlib').Path({str(mark)!r}).touch()"
    q1, q2 = sp.symbols("q1 q2")
    f = Finger.planar([1, 1], [q1, q2])
    with pytest.raises(TypeError, match=r"coupling\[0, 0\]: expected a number or SymPy expression, got the string"):
        Hand([f], coupling=[[payload], [1]])
    with pytest.raises(TypeError, match=r"coupling\[0, 0\]: expected a number or SymPy expression, got"):
        Hand([f], coupling=[[(payload,)], [1]])
    with pytest.raises(TypeError, match=r"c\[0\]: expected a number or SymPy expression, got the string"):
        Hand([f]).Z((1, 2), np.array([payload, 0, 0], dtype=object))
    assert not mark.exists()
    assert Hand([f]).Z((1, 2), (2, 0, 0)) == Hand([f]).Z((1, 2), sp.Matrix([2, 0, 0]))


@pytest.mark.parametrize("call, error, message", [
    (lambda h: h.offset("x"), TypeError, "finger: expected a finger's position in fingers"),
    (lambda h: h.offset(7), ValueError, "finger: expected a finger's position 0..4"),
    (lambda h: h.posture({"open"}), ValueError, r"key: the hand has the postures \['curled', 'open', 'pinch'\]"),
    (lambda h: h.finger("x"), ValueError, "key: the hand has fingers 1..5"),
    (lambda h: h.Z({1, 3}, (0, 0, 0)), TypeError, r"on: expected 'palm' or a pair \(finger, link\)"),
    (lambda h: h.Z(("x", 1), (0, 0, 0)), ValueError, "on: the hand has fingers 1..5"),
    (lambda h: Hand(h.fingers, postures="open"), TypeError, "postures: expected a dict"),
    (lambda h: Hand(h.fingers, postures={"open": "0"}), TypeError, r"postures\['open'\]: expected 20 joint values"),
])
def test_bad_arguments_are_named(call, error, message):
    from graspsym import catalogue
    with pytest.raises(error, match=message):
        call(catalogue.paradigmatic_hand())
