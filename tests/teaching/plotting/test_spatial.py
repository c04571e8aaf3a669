"""3-D views: grasps, hands and chains, their friction cones; what is not a grasp, hand or finger refused."""
import matplotlib
import pytest
import sympy as sp

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.text  # noqa: E402

from graspsym import models  # noqa: E402
from graspsym.teaching.plotting import draw_spatial, figure_grid  # noqa: E402


def teardown_function(_):
    plt.close("all")


def test_spatial_views():
    drawn = draw_spatial(models.three_finger_sphere("HF"))
    assert len(drawn["links"]) == 3 and len(drawn["contacts"]) == 3 and drawn["sphere"] is not None
    assert len(draw_spatial(models.puma560_chain())["links"]) == 1
    fig, axes = figure_grid(3)
    assert len(axes) == 3


def test_drawing_the_wrong_kind_is_refused():
    with pytest.raises(TypeError, match="obj: expected a Grasp, Hand, Finger or a list of Fingers"):
        draw_spatial(models.four_bar())


def test_spatial_friction_cones_drawn_at_each_frictional_contact_and_a_negative_mu_refused():
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    g = models.three_finger_sphere("HF")
    drawn = draw_spatial(g, ax=ax, mu=0.5)
    assert len(drawn["cones"]) == 3 and ax.get_legend() is None          # the plain view: no legend
    plt.close("all")
    with pytest.raises(ValueError, match="mu"):
        draw_spatial(g, ax=plt.figure().add_subplot(projection="3d"), mu=-1)
    plt.close("all")


def test_a_readable_spatial_view_sets_labels_outside_the_object_and_no_text_below_7_pt():
    import numpy as np
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    g = models.three_finger_sphere("HF")
    drawn = draw_spatial(g, ax=ax, mu=sp.Rational(1, 2), readable=True)
    centre = np.array([0.0, 0.0, 1.0])
    for label, c in zip(drawn["labels"], g.contacts):
        x, y, z = label._x, label._y, label._z
        assert np.linalg.norm(np.array([x, y, z]) - centre) > 1.0            # outside the unit sphere
    texts = [t for t in fig.findobj(matplotlib.text.Text) if t.get_text()]
    assert texts and min(t.get_fontsize() for t in texts) >= 7
    # a subscript is set at 0.7 of its text: c_1 must be 10 pt or more for its "1" to reach 7 pt
    assert all(t.get_fontsize() >= 10 for t in texts if "_" in t.get_text())
    assert "1/2" in "".join(t.get_text() for t in ax.get_legend().get_texts()).replace("\\frac{1}{2}", "1/2")


def test_a_chain_gets_its_joint_numbers_base_frame_and_legend_at_readable_sizes():
    ax = plt.figure().add_subplot(projection="3d")
    drawn = draw_spatial(models.puma560_chain(), ax=ax, joint_labels=True, base_frame=0.1, legend=True, ticks=7)
    texts = [t.get_text() for t in drawn["labels"]]
    assert {"joints 1, 2", "joint 3", "joint 4", "joints 5, 6", "$x_N$", "$z_N$"} <= set(texts)
    assert len(drawn["frame"]) == 3 and ax.get_legend() is not None
    assert all(t.get_fontsize() >= 7 for t in drawn["labels"] + ax.get_legend().get_texts())
    assert all(t.get_fontsize() >= 7 for t in ax.xaxis.get_ticklabels())


def test_one_chain_at_several_poses_gets_a_colour_and_a_legend_entry_each():
    ax = plt.figure().add_subplot(projection="3d")
    chains = [models.puma560_chain((0,) * 6), models.puma560_chain((0, 0, 0, 1, 0, -1))]
    drawn = draw_spatial(chains, ax=ax, colors=["C0", "C1"], names=["q = 0", "q4 = -q6 = 1"], legend=True,
                         joint_labels=[0])
    assert len(drawn["links"]) == 2 and drawn["links"][1].get_color() == "C1"
    assert [t.get_text() for t in ax.get_legend().get_texts()][:2] == ["q = 0", "q4 = -q6 = 1"]
    assert "joint 3" in [t.get_text() for t in drawn["labels"]]
    with pytest.raises(ValueError, match="names: expected one per chain"):
        draw_spatial(chains, names=["one"])


def test_axes_are_named_with_their_unit_and_a_unit_must_be_a_name():
    from graspsym import models
    from graspsym.errors import InputTypeError
    from graspsym.teaching.plotting import draw_spatial
    ax = plt.figure().add_subplot(projection="3d")
    draw_spatial(models.three_finger_sphere("HF"), ax=ax, units="mm")
    assert (ax.get_xlabel(), ax.get_ylabel(), ax.get_zlabel()) == ("x (mm)", "y (mm)", "z (mm)")
    with pytest.raises(InputTypeError, match="units"):
        draw_spatial(models.three_finger_sphere("HF"), ax=plt.figure().add_subplot(projection="3d"), units=1)


@pytest.mark.parametrize("bad, message", [
    (dict(ax=plt.figure().add_subplot()), "ax: expected 3-D axes"),
    (dict(elev="22"), "elev: expected a real number"),
    (dict(ticks=0), "ticks: expected a number > 0"),
    (dict(readable=None), "readable: expected True or False"),
    (dict(joint_labels=[[0]]), r"joint_labels\[...\]: expected a non-negative integer"),
    (dict(colors=[("red",)]), r"colors\[0\]: expected a colour"),
    (dict(names=["a", 1]), r"names\[1\]: expected a string")])
def test_a_bad_argument_of_draw_spatial_is_named(bad, message):
    with pytest.raises((TypeError, ValueError), match=message):
        draw_spatial(models.three_finger_sphere(), **bad)
