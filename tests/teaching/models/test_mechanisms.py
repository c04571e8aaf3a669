"""The mechanisms of lectures 1–2: every count and mobility the lecture states, computed by the code."""
import pytest
import sympy as sp

from graspsym import grubler, models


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


def test_puma_six_and_fixed_zero():
    assert grubler(7, ["R"] * 6).raw == 6
    assert grubler(6, ["R"] * 6).raw == 0
    assert models.puma560().grubler().raw == 6 and models.puma560().mobility() == 6
    fixed = models.puma560_fixed()
    assert fixed.N == 6 and fixed.grubler().raw == 0 and fixed.mobility() == 0


@pytest.mark.parametrize("apex, base, mobility", [((1, 1), 2, 0), ((1, 0), 2, 1), ((1, 0), 3, 1), ((2, 1), 3, 0)])
def test_three_bar_cases(apex, base, mobility):
    m = models.three_bar(apex, base)
    assert m.grubler().raw == 0
    assert m.mobility() == mobility


def test_bennett_count_negative_yet_mobile():
    m = models.bennett_linkage()
    assert m.grubler().raw == -2
    assert m.mobility() == 1


def test_bennett_closes_along_its_family_and_moves_against_a_count_of_minus_two():
    from graspsym import is_zero
    assert models.bennett_closure() == sp.eye(4)         # T1 T2 T3 T4 = I for every u = tan(θ1/2)
    for t1 in (sp.pi / 3, 2 * sp.pi / 3):
        tip = models.bennett_chain(theta1=t1).frames[-1]
        assert all(is_zero(sp.expand_trig(e)) for e in tip - sp.eye(4))
        m = models.bennett(theta1=t1)
        assert m.grubler().raw == -2 and m.mobility() == 1
    assert models.bennett_angles(sp.pi / 2) == (sp.pi / 2, -2 * sp.pi / 3, -sp.pi / 2, 2 * sp.pi / 3)
    assert models.bennett_constant() == -sp.sqrt(3)
    with pytest.raises(ValueError, match=r"Bennett's condition a/sin α = b/sin β fails.*choose b = a sin β / sin α = 1$"):
        models.bennett(a=2, alpha=sp.pi / 2, b=3, beta=sp.pi / 6)
    with pytest.raises(ValueError, match="two different twists"):
        models.bennett(alpha=sp.pi / 6, b=2)
    with pytest.raises(ValueError, match="alpha: expected a twist angle in"):
        models.bennett(alpha=4)


def test_a_spatial_four_r_loop_moves_with_parallel_axes_and_is_rigid_when_one_tilts():
    flat = models.spatial_four_r()
    assert flat.grubler().raw == -2 and flat.mobility() == 1
    assert models.spatial_four_r(axes=((0, 0, 1),) * 3 + ((0, 1, 1),)).mobility() == 0
    with pytest.raises(ValueError, match="points, axes: expected four joints"):
        models.spatial_four_r(points=((0, 0, 0),) * 3)


@pytest.mark.parametrize("call, message", [
    (lambda: models.four_bar(A=("1", 2)), r"A\[0\]: expected a number"),
    (lambda: models.four_bar(Q=(4, 0, 0)), "Q: expected a vector of length 2"),
    (lambda: models.three_bar(apex="apex"), "apex: expected a vector"),
    (lambda: models.three_bar(base=[2]), "base: expected a scalar")])
def test_a_bad_point_of_a_lecture_mechanism_is_named(call, message):
    with pytest.raises((TypeError, ValueError), match=message):
        call()
