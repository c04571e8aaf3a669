"""Second-order figures: fingertips as they are, centres of curvature, a motion, distances, a design range."""
import matplotlib
import pytest
import sympy as sp

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from graspsym import Surface, immobility, immobility_range, models  # noqa: E402
from graspsym.teaching.plotting import draw_curvature, plot_design_range, plot_distances  # noqa: E402


def teardown_function(_):
    plt.close("all")


def test_every_fingertip_kind_and_the_centres_are_drawn_with_a_legend():
    g = models.ellipse_pinch(Surface.hollow(1))
    drawn = draw_curvature(g, outline=models.ellipse_outline(), twist=[0, 0, 1])
    assert len(drawn["fingers"]) == 2 and len(drawn["normals"]) == 2
    assert len(drawn["object_centres"]) == 2 and len(drawn["finger_centres"]) == 2 and drawn["centre"] is not None
    labels = [t.get_text() for t in drawn["object"].axes.get_legend().get_texts()]
    assert "centre of the turn" in labels and "after the screw" in labels
    for tip in (0, sp.Rational(1, 2), Surface.flat()):
        assert draw_curvature(models.disk_three_fingers(tip))["object"] is not None


def test_the_curved_path_is_drawn_beside_the_screw():
    r = immobility(models.roof_ellipse())
    drawn = draw_curvature(r.grasp, outline=models.roof_outline(), twist=r.motion.twist,
                           acceleration=r.motion.acceleration)
    assert len(drawn["ghosts"]) == 2
    lines = plot_distances(r.grasp, r.motion.twist, r.motion.acceleration)
    assert len(lines["screw"]) == 3 and len(lines["path"]) == 3
    assert lines["screw"][1].get_ydata()[-1] < 0 < lines["path"][1].get_ydata()[-1]     # the readings differ


def test_the_design_range_is_coloured_by_verdict():
    R = sp.Symbol("R", positive=True)
    out = plot_design_range(immobility_range(models.ellipse_pinch(Surface.hollow(R)), R), upper=3)
    assert set(out["verdicts"]) == {"inconsistent (the surfaces would overlap)", "immobilised at second order",
                                    "undecided at second order", "escapes at second order",
                                    "conforming (the surfaces fit: second order does not apply)"}


def test_refusals():
    with pytest.raises(ValueError, match="planar"):
        draw_curvature(models.tetrahedron_four_fingers())
    with pytest.raises(ValueError, match="carry its surfaces"):
        draw_curvature(models.square_four_contacts())
    with pytest.raises(ValueError, match="penetrates at first order; second order has nothing to add"):
        plot_distances(models.square_four_fingers(), [0, 1, 0])


def test_a_string_in_a_twist_or_an_acceleration_is_never_parsed(tmp_path):
    """twist and acceleration went to sp.N and sympy.Matrix, which parse (and run) a string."""
    mark = tmp_path / "payload_ran"
    payload = f"__import__('pathlib').Path({str(mark)!r}).touch()"
    g = models.square_four_fingers()
    with pytest.raises(TypeError, match=r"twist\[0\]: expected a number or SymPy expression, got the string"):
        draw_curvature(g, twist=[payload, 0, 1])
    with pytest.raises(TypeError, match=r"acceleration\[1\]: expected a scalar, got"):
        draw_curvature(g, twist=[0, 0, 1], acceleration=[0, (payload,), 0])
    with pytest.raises(TypeError, match=r"acceleration\[0\]: expected a number or SymPy expression, got the string"):
        plot_distances(g, [0, 0, 1], acceleration=[payload, 0, 0])
    plt.close("all")
    assert not mark.exists()


@pytest.mark.parametrize("call, message", [
    (lambda g: draw_curvature(g, outline=[("1",)]), r"outline\[0\]: expected 2 numbers"),
    (lambda g: draw_curvature(g, outline="ellipse"), "outline: expected a list of points"),
    (lambda g: draw_curvature(g, arrow="big"), "arrow: expected a real number"),
    (lambda g: draw_curvature(g, centres="no"), "centres: expected True or False"),
    (lambda g: plot_distances(g, [0, 0, 1], t_max="1"), "t_max: expected a real number"),
    (lambda g: plot_distances(g, [0, 0, 1], ax=1), "ax: expected matplotlib axes"),
    (lambda g: plot_design_range("range"), "rng: expected a ImmobilityRange")])
def test_a_bad_argument_of_a_curvature_figure_is_named(call, message):
    with pytest.raises((TypeError, ValueError), match=message):
        call(models.ellipse_pinch(Surface.hollow(1)))
