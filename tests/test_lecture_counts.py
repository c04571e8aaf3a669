"""Every count and statement of the lecture, computed by the code."""
import sympy as sp
import pytest

from graspsym import grubler, models
from graspsym.contacts import HF, PwoF


def test_free_body_has_three_dof():
    m = models.free_body()
    assert m.grubler().raw == 3 and m.mobility() == 3


def test_revolute_to_ground_two_constraint_equations():
    m = models.pinned_body((0, 0))
    A = m.constraint_matrix()
    assert A.shape == (2, 3)                 # two constraint equations on (v_x, v_y, ω)
    assert m.grubler().raw == 1 and m.mobility() == 1


def test_four_bar_body_by_body_12_minus_11():
    m = models.four_bar()
    A = m.constraint_matrix(ground_as_body=True)
    assert A.shape == (11, 12)               # 4 pins x 2 + ground fixed 3 = 11 on 4 x 3 = 12
    assert A.cols - sp.Matrix(A).rank() == 1
    assert m.grubler().raw == 1 and m.mobility() == 1


def test_grubler_spatial_and_planar_forms():
    assert grubler(2, ["R"]).raw == 1
    assert grubler(2, ["R"], planar=True).raw == 1
    # each spatial 1-dof joint imposes 5 constraints
    assert grubler(2, [1]).raw == 6 - 5


def test_puma_six_and_fixed_zero():
    assert grubler(7, ["R"] * 6).raw == 6
    assert grubler(6, ["R"] * 6).raw == 0
    assert models.puma560().grubler().raw == 6 and models.puma560().mobility() == 6
    fixed = models.puma560_fixed()
    assert fixed.N == 6 and fixed.grubler().raw == 0 and fixed.mobility() == 0


def test_negative_count_means_zero():
    g = grubler(4, ["R", "R"] + ["HF"] * 4, planar=True)
    assert g.raw == -3 and g.F == 0          # the lecture writes -1: its arithmetic slips


@pytest.mark.parametrize("apex, base, mobility", [((1, 1), 2, 0), ((1, 0), 2, 1), ((1, 0), 3, 1), ((2, 1), 3, 0)])
def test_three_bar_cases(apex, base, mobility):
    m = models.three_bar(apex, base)
    assert m.grubler().raw == 0
    assert m.mobility() == mobility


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


def test_contact_freedoms_as_joints():
    assert [m.freedoms() for m in (PwoF, HF)] == [5, 3]
    assert [m.freedoms(planar=True) for m in (PwoF, HF)] == [2, 1]
    assert grubler(3, ["R", "PwoF"], planar=True).raw == 3 * (3 - 2 - 1) + 1 + 2


def test_bennett_count_negative_yet_mobile():
    m = models.bennett_linkage()
    assert m.grubler().raw == -2
    assert m.mobility() == 1
