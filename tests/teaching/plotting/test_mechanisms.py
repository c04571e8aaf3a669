"""Planar mechanisms drawn: bodies, joints, a motion's arrows; spatial ones refused."""
import matplotlib
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from graspsym import models, nullspace  # noqa: E402
from graspsym.teaching.plotting import draw_mechanism, draw_planar_body  # noqa: E402


def teardown_function(_):
    plt.close("all")


def test_mechanism_with_its_motion():
    fb = models.four_bar()
    drawn = draw_mechanism(fb, motion=nullspace(fb.constraint_matrix()).basis[0])
    assert len(drawn["joints"]) == 4 and len(drawn["bodies"]) == 3 and len(drawn["arrows"]) >= 2


def test_drawing_the_wrong_kind_is_refused():
    with pytest.raises(ValueError, match="mech: draw_mechanism draws planar mechanisms"):
        draw_mechanism(models.puma560())


def test_labels_sit_off_the_links_and_the_arrows_get_a_legend():
    fb = models.four_bar()
    fig, ax = plt.subplots()
    drawn = draw_mechanism(fb, ax=ax, motion=nullspace(fb.constraint_matrix()).basis[0], scale=1,
                           joint_labels=["O", "A", "B", "Q"], coordinates=True)
    texts = [t.get_text() for t in drawn["labels"]]
    assert {"link 1", "link 2", "link 3", "ground", "A (1, 2)", "Q (4, 0)"} <= set(texts)
    assert all(t.get_fontsize() >= 8 for t in drawn["labels"])
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["velocity of a joint centre"]
    fig.canvas.draw()
    boxes = [t.get_window_extent() for t in drawn["labels"]]
    for line in drawn["bodies"]:                      # no label's box holds a point of a link (sampled)
        xy = ax.transData.transform(line.get_xydata())
        for (x0, y0), (x1, y1) in zip(xy, xy[1:]):
            for s in [k / 20 for k in range(21)]:
                p = (x0 + s * (x1 - x0), y0 + s * (y1 - y0))
                assert not any(b.contains(*p) for b in boxes), p
    with pytest.raises(ValueError, match="joint_labels: expected one name per joint"):
        draw_mechanism(fb, joint_labels=["O"])


def test_a_planar_body_shows_its_pose_and_a_pinned_one_its_pin_at_the_origin():
    drawn = draw_planar_body((1.6, 0.9, 0.5), pin=(0.5, 0.2))
    texts = [t.get_text() for t in drawn["labels"]]
    assert {"$x_N$", "$y_N$", "$x_B$", "$(x, y)$", r"$\theta$", "$r$"} <= set(texts)
    assert all(t.get_fontsize() >= 8 for t in drawn["labels"])
    pinned = [t.get_text() for t in draw_planar_body((-0.5, -0.2, 0), pin=(0.5, 0.2), pinned=True)["labels"]]
    assert "pin at the origin" in pinned and "$(x, y)$" not in pinned


def test_a_string_in_a_motion_or_a_pose_is_never_parsed(tmp_path):
    """motion, pose and pin went entry by entry to sp.N, which parses (and runs) a string."""
    mark = tmp_path / "payload_ran"
    payload = f"__import__('pathlib').Path({str(mark)!r}).touch()"
    with pytest.raises(TypeError, match=r"motion\[0\]: expected a number or SymPy expression, got the string"):
        draw_mechanism(models.four_bar(), motion=[payload] + [0] * 8)
    with pytest.raises(TypeError, match=r"pose\[2\]: expected a scalar, got"):
        draw_planar_body(pose=(1, 0, (payload,)))
    with pytest.raises(TypeError, match=r"pin\[0\]: expected a number or SymPy expression, got the string"):
        draw_planar_body(pin=(payload, 0))
    plt.close("all")
    assert not mark.exists()


@pytest.mark.parametrize("call, message", [
    (lambda: draw_mechanism(models.four_bar(), ax="ax"), "ax: expected matplotlib axes"),
    (lambda: draw_mechanism(models.four_bar(), fontsize="9"), "fontsize: expected a real number"),
    (lambda: draw_mechanism(models.four_bar(), scale=0), "scale: expected a number > 0"),
    (lambda: draw_mechanism(models.four_bar(), motion_label=3), "motion_label: expected a string"),
    (lambda: draw_planar_body(pinned="no"), "pinned: expected True or False"),
    (lambda: draw_planar_body(fontsize=[10]), "fontsize: expected a real number")])
def test_a_bad_argument_of_a_mechanism_figure_is_named(call, message):
    with pytest.raises((TypeError, ValueError), match=message):
        call()
