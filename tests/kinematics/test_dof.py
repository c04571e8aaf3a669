"""Grübler–Kutzbach counts: the formula, joint freedoms, display and bad input."""
import pytest
import sympy as sp

from graspsym import HF, PwoF, grubler
from graspsym.kinematics.dof import joint_freedoms


def test_grubler_spatial_and_planar_forms():
    assert grubler(2, ["R"]).raw == 1
    assert grubler(2, ["R"], planar=True).raw == 1
    assert grubler(2, [1]).raw == 6 - 5            # each spatial 1-dof joint imposes 5 constraints
    assert grubler(4, {"R": 4}, planar=True).raw == 1


def test_puma_six_and_fixed_zero():
    assert grubler(7, ["R"] * 6).raw == 6
    assert grubler(6, ["R"] * 6).raw == 0


def test_a_negative_count_gives_only_a_zero_bound():
    g = grubler(4, ["R", "R"] + ["HF"] * 4, planar=True)
    assert g.raw == -3 and g.F == 0          # the lecture writes -1: its arithmetic slips
    assert "F = 0" not in str(g) and "F = 0" not in sp.latex(g)      # a bound F ≥ 0, not F = 0 (Bennett moves)


def test_contact_freedoms_as_joints():
    assert [m.freedoms() for m in (PwoF, HF)] == [5, 3]
    assert [m.freedoms(planar=True) for m in (PwoF, HF)] == [2, 1]
    assert grubler(3, ["R", "PwoF"], planar=True).raw == 3 * (3 - 2 - 1) + 1 + 2
    assert joint_freedoms("soft finger") == 2 and joint_freedoms("S") == 3 and joint_freedoms(2) == 2


def test_unknown_and_impossible_joints():
    with pytest.raises(ValueError, match=r"joints\[1\]: expected a joint kind"):
        grubler(3, ["R", "Q"])
    with pytest.raises(ValueError, match="spherical joint .* has no planar version"):
        grubler(3, ["S"], planar=True)
    with pytest.raises(ValueError, match="soft finger makes no sense"):
        grubler(2, ["SF"], planar=True)
    with pytest.raises(ValueError, match="a joint affords 0..3 freedoms in the plane"):
        grubler(2, [4], planar=True)


def test_negative_body_counts():
    with pytest.raises(ValueError, match="bodies: expected a non-negative integer, got -1"):
        grubler(-1, ["R"])
    with pytest.raises(TypeError, match="bodies: expected a non-negative integer"):
        grubler(2.5, ["R"])


def test_grubler_latex_and_text_show_the_formula():
    g = grubler(7, ["R"] * 6)
    assert sp.latex(g) == r"F \geq 6(7 - 6 - 1) + 6(1) = 6"
    assert str(g) == "F ≥ 6(7 − 6 − 1) + 6(1) = 6"
    assert g._repr_latex_().startswith("$")
    neg = grubler(4, ["R", "R"] + ["HF"] * 4, planar=True)
    assert sp.latex(neg) == r"F \geq 3(4 - 6 - 1) + 2(1) + 4(1) = -3\quad (\text{negative: it gives only } F \geq 0)"
    assert str(neg) == "F ≥ 3(4 − 6 − 1) + 2(1) + 4(1) = −3 (negative: it gives only F ≥ 0)"


@pytest.mark.parametrize("args, error, message", [
    (("x", 4, [1]), ValueError, "m: expected 3 .planar. or 6 .spatial., got 'x'"),
    ((3, "4", [1]), TypeError, "N: expected a non-negative integer, got '4'"),
    ((3, 4, [1, "x"]), TypeError, r"freedoms\[1\]: expected a non-negative integer"),
])
def test_a_count_from_bad_numbers_is_refused(args, error, message):
    from graspsym import GrublerCount
    with pytest.raises(error, match=message):
        GrublerCount(*args)
