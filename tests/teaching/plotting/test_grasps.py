"""Planar grasps drawn: a ghosted motion, connectors to links, friction cones; spatial grasps refused."""
import matplotlib
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from graspsym import analyze, models  # noqa: E402
from graspsym.teaching.plotting import draw_grasp  # noqa: E402


def teardown_function(_):
    plt.close("all")


def test_planar_grasp_with_a_ghosted_motion():
    g = models.palm_two_fingers(4, "PwoF")
    drawn = draw_grasp(g, motion=analyze(g).N_A.basis[0])
    # frictionless contacts show n̂ only: they constrain (and transmit) nothing along t̂
    assert len(drawn["contacts"]) == 4 and len(drawn["frames"]) == 4
    assert drawn["object"] is not None and len(drawn["ghost"]) == 3      # two fingers and the object arrow
    labels = [t.get_text() for t in drawn["legend"].get_texts()]
    assert labels == [r"$\hat n$: normal, into the object", "displaced pose", "motion of the object"]


def test_drawing_the_wrong_kind_is_refused():
    with pytest.raises(ValueError, match="grasp: draw_grasp draws planar grasps"):
        draw_grasp(models.three_finger_sphere())


def test_a_contact_off_its_links_segment_is_joined_to_it():
    import sympy as sp
    from graspsym import Contact, Finger, Grasp, Hand
    f = Finger.planar([2], [0])
    on_segment = Grasp(Hand([f]), [Contact((1, 0), (0, 1), "HF", finger=1, link=1)], p=(1, 1))
    off = Grasp(Hand([f]), [Contact((1, sp.Rational(1, 4)), (0, 1), "HF", finger=1, link=1)], p=(1, 1))
    assert draw_grasp(on_segment)["connectors"] == [] and len(draw_grasp(off)["connectors"]) == 1


def test_friction_cones_drawn_at_hard_finger_contacts_only():
    import numpy as np
    import sympy as sp
    g = models.disk_two_contacts()
    fig, ax = plt.subplots()
    drawn = draw_grasp(g, ax=ax, mu=sp.Rational(3, 2))
    assert len(drawn["cones"]) == 2
    xy = drawn["cones"][0].get_xy()
    # the wedge opens by 2 atan μ around the normal at contact 1 (x̂ at (−1, 0))
    a, b = xy[1] - xy[0], xy[2] - xy[0]
    angle = np.degrees(np.arccos(np.dot(a, b) / np.linalg.norm(a) / np.linalg.norm(b)))
    assert abs(angle - 2 * np.degrees(np.arctan(1.5))) < 1e-6
    pw = draw_grasp(models.square_four_contacts(), ax=plt.subplots()[1], mu=1)
    assert pw["cones"] == []
    plt.close("all")


def test_contact_names_keep_clear_of_every_arrow_and_of_each_other():
    import numpy as np
    g = models.box_on_palm(5, "PwoF")                    # c3 and c5 at one point, c1's arrow beside the link
    drawn = draw_grasp(g, axes=True, mu=1)
    spots = np.array(drawn["labels"])
    gaps = [np.linalg.norm(a - b) for k, a in enumerate(spots) for b in spots[k + 1:]]
    assert min(gaps) > 0.2 and drawn["legend"] is not None and drawn["cones"] == []
    hf = draw_grasp(models.two_finger_disk("HF"), ax=plt.subplots()[1], mu=1)
    assert len(hf["frames"]) == 4 and len(hf["cones"]) == 2            # n̂ and t̂ at each hard finger
    assert "friction cone, $\\mu = 1$" in [t.get_text() for t in hf["legend"].get_texts()]


def test_contacts_at_one_point_are_named_beside_their_own_arrows():
    import numpy as np
    from graspsym.teaching.plotting.canvas import _segment_distance
    g = models.box_on_palm(5, "PwoF")                    # c3 (palm, n̂ up) and c5 (finger 1, n̂ along x) at (−2, 0)
    drawn = draw_grasp(g, axes=True)
    at = np.array([-2.0, 0.0])
    arrow = {k: (at, at + 0.45 * np.array([float(v) for v in g.contacts[k].n[:2]])) for k in (2, 4)}
    for own, other in ((2, 4), (4, 2)):
        label = np.array(drawn["labels"][own])
        assert _segment_distance(label, *arrow[own]) < _segment_distance(label, *arrow[other]), own + 1


def test_the_basketball_in_section_with_its_frames():
    from graspsym.teaching.plotting import draw_section
    ball = models.basketball_palming()
    drawn = draw_section(ball, points=[("$\\zeta_1$", (2, 0, 1))])
    # in y = 0 each contact has two axes in the plane and one across it (ô_1 = −ŷ and t̂_2 = −ŷ: out of the page)
    marks = [a.get_text() for a in drawn["frames"] if hasattr(a, "get_text") and a.get_text()]
    assert len(drawn["contacts"]) == 2 and len(drawn["frames"]) == 6 and marks == ["⊙", "⊙"]
    assert drawn["object"] is not None and len(drawn["joints"]) == 2
    with pytest.raises(ValueError, match="grasp: draw_section draws grasps that lie in the plane xy = 0"):
        draw_section(ball, plane="xy")
    with pytest.raises(ValueError, match="plane: expected one of"):
        draw_section(ball, plane="x")
    with pytest.raises(ValueError, match="use draw_grasp for a planar one"):
        draw_section(models.two_finger_disk())


def test_the_contact_models_figure_shows_what_each_model_leaves_free():
    from graspsym.teaching.plotting import draw_contact_models, draw_one_contact
    drawn = draw_contact_models()
    green = [len([ln for ln in ax.lines if ln.get_color() == "#27ae60"]) for ax in drawn["panels"]]
    assert green == [3, 3, 2]                   # curls for the free turns: ω_n, ω_t, ω_o; ω_t, ω_o; ω_t, ω_o
    titles = [ax.get_title() for ax in drawn["panels"]]
    assert titles == ["PwoF: $l_i = 1$", "HF: $l_i = 3$", "SF: $l_i = 4$"]
    with pytest.raises(ValueError, match="models: expected a contact model"):
        draw_contact_models(("PwoF", "rubber"))
    assert draw_one_contact()["object"] is not None


def test_draw_grasp_and_draw_spatial_never_parse_a_string(tmp_path):
    """mu went to sympify (the legend) and sp.N (the cone), motion and base_frame to sp.N: each parsed and ran
    a string; a tuple's string ran too (even strict sympify reads a tuple's entries)."""
    from graspsym.teaching.plotting import draw_spatial
    mark = tmp_path / "payload_ran"
    payload = f"__import__('pathlib').Path({str(mark)!r}).touch()"
    disk, ball = models.disk_two_contacts(), models.three_finger_sphere("HF")
    calls = [(r"mu: expected a number or SymPy expression, got the string", lambda: draw_grasp(disk, mu=payload)),
             (r"mu: expected a scalar, got", lambda: draw_grasp(disk, mu=(payload,))),
             (r"motion\[0\]: expected a number", lambda: draw_grasp(disk, motion=[payload, 0, 1])),
             (r"motion\[0\]: expected a scalar", lambda: draw_grasp(disk, motion=[(payload,), 0, 1])),
             (r"mu: expected a number or SymPy expression, got the string", lambda: draw_spatial(ball, mu=payload)),
             (r"base_frame: expected a number", lambda: draw_spatial(ball, base_frame=payload)),
             (r"sphere\[0\]\[0\]: expected a scalar", lambda: draw_spatial(ball, sphere=([(payload,), 0, 0], 1)))]
    for message, call in calls:
        with pytest.raises(TypeError, match=message):
            call()
        plt.close("all")
    assert not mark.exists()


BAD_PLANAR = [("grasp", dict(grasp="disk"), "grasp: expected a Grasp"),
              ("ax", dict(ax="axes"), "ax: expected matplotlib axes"),
              ("arrow", dict(arrow="0.4"), "arrow: expected a real number"),
              ("arrow", dict(arrow=-1), "arrow: expected a number > 0"),
              ("label_size", dict(label_size=[10]), "label_size: expected a real number"),
              ("frames", dict(frames="yes"), "frames: expected True or False"),
              ("eps", dict(eps=float("nan")), "eps: expected a finite number")]


@pytest.mark.parametrize("name, bad, message", BAD_PLANAR, ids=[f"{b[0]}-{i}" for i, b in enumerate(BAD_PLANAR)])
def test_a_bad_argument_of_draw_grasp_is_named(name, bad, message):
    kwargs = {"grasp": models.disk_two_contacts(), **bad}
    with pytest.raises((TypeError, ValueError), match=message):
        draw_grasp(**kwargs)


@pytest.mark.parametrize("bad, message", [
    (dict(plane={"xz"}), "plane: expected one of"),
    (dict(points=[("z1",)]), r"points\[0\]: expected a \(name, point\) pair"),
    (dict(points=[("z1", ("0", 0, 0))]), r"points\[0\]\[1\]\[0\]: expected a number"),
    (dict(label_size="big"), "label_size: expected a real number"),
    (dict(names=1), "names: expected True or False")])
def test_a_bad_argument_of_draw_section_is_named(bad, message):
    from graspsym.teaching.plotting import draw_section
    with pytest.raises((TypeError, ValueError), match=message):
        draw_section(models.basketball_palming(), **bad)


@pytest.mark.parametrize("call, message", [
    (lambda f: f.draw_one_contact(lengths=("2", 1)), r"lengths\[0\]: expected a real number"),
    (lambda f: f.draw_one_contact(q=(1,)), "q: expected 2 numbers"),
    (lambda f: f.draw_one_contact(phi="x"), "phi: expected a real number"),
    (lambda f: f.draw_contact_models(axes=["ax"]), r"axes\[0\]: expected matplotlib axes"),
    (lambda f: f.draw_contact_models("HF"), "models: expected a list of contact models"),
    (lambda f: f.figure_grid("2"), "n: expected a positive integer"),
    (lambda f: f.figure_grid(2, width=0), "width: expected a number > 0")])
def test_a_bad_argument_of_the_sketches_is_named(call, message):
    from graspsym.teaching import plotting
    with pytest.raises((TypeError, ValueError), match=message):
        call(plotting)
