"""Measures drawn: ellipses and ellipsoids of their matrices, a measure over an angle, wrench-space slices."""
import matplotlib
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from graspsym import models  # noqa: E402


def teardown_function(_):
    plt.close("all")


def test_ellipse_has_the_semi_axes_of_its_matrix():
    import numpy as np
    from graspsym.teaching.plotting import draw_ellipse
    fig, ax = plt.subplots()
    line = draw_ellipse(ax, [[4, 0], [0, 1]], (1, 2), scale=2)        # semi-axes 2/2 = 1 along x, 2 along y
    x, y = line.get_data()
    assert np.isclose(x.max() - 1, 1, atol=1e-3) and np.isclose(y.max() - 2, 2, atol=1e-3)
    with pytest.raises(ValueError, match="M: expected a symmetric positive definite"):
        draw_ellipse(ax, [[1, 2], [0, 1]], (0, 0))
    plt.close("all")


def test_measure_over_an_angle_marks_the_exact_singular_configurations():
    import numpy as np
    import sympy as sp
    from graspsym.teaching.plotting import plot_measure
    g = models.two_finger_disk("HF", symbolic=True)
    block = g.J[:2, :2]
    s = {x.name: x for x in block.free_symbols}
    at = {s["q1"]: sp.pi / 2, s["l1"]: 2, s["l2"]: 1, s["phi1"]: 0}
    drawn = plot_measure(block, s["q2"], at=at, span=(-sp.pi, 3 * sp.pi))
    assert drawn["singular"] == [-sp.pi, 0, sp.pi, 2 * sp.pi, 3 * sp.pi]        # l1 l2 sin q2 = 0
    x, y = drawn["line"].get_data()
    k = int(np.argmin(np.abs(x - np.pi / 2)))
    M = np.array(block.subs(at).subs(s["q2"], x[k]).evalf(), float)
    assert abs(y[k] - np.linalg.svd(M, compute_uv=False).min()) < 1e-12
    assert len(drawn["marks"]) == 5
    with pytest.raises(ValueError, match="still free"):
        plot_measure(block, s["q2"])
    with pytest.raises(ValueError, match="measure"):
        plot_measure(block, s["q2"], at=at, measure="volume")


def test_wrench_space_slice_contains_the_epsilon_ball():
    import numpy as np
    from graspsym import quality
    from graspsym.teaching.plotting import draw_wrench_space
    pair = models.disk_two_contacts()
    drawn = draw_wrench_space(pair, 2)
    assert drawn["eps"] == pytest.approx(quality.ferrari_canny(pair, 2))
    ring = drawn["slice"].get_xy()
    a, b = ring[:-1], np.roll(ring[:-1], -1, axis=0)
    edge = np.abs(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]) / np.hypot(*(b - a).T)   # origin to each side
    assert edge.min() >= drawn["eps"] - 1e-9                # the ball's slice lies inside the slice
    assert draw_wrench_space(pair, 1)["ball"] is None       # μ = 1 < 4/3: no force closure, no ball
    with pytest.raises(ValueError, match="planar"):
        draw_wrench_space(models.three_finger_sphere("HF"), 1)


def test_ellipsoid_has_the_semi_axes_of_its_matrix():
    import numpy as np
    from graspsym.teaching.plotting import draw_ellipsoid
    ax = plt.figure().add_subplot(projection="3d")
    M = np.diag([1 / 4, 1, 1 / 9])                                 # semi-axes 2, 1, 3
    wire = draw_ellipsoid(ax, M, (1, 0, 0))
    pts = np.concatenate([seg for seg in wire._segments3d]) - np.array([1, 0, 0])
    assert np.abs(np.einsum("ij,jk,ik->i", pts, M, pts) - 1).max() < 1e-9     # every drawn point on the surface
    assert np.abs(pts).max(axis=0) == pytest.approx([2, 1, 3], abs=0.05)
    with pytest.raises(ValueError, match="positive definite"):
        draw_ellipsoid(ax, np.diag([1, -1, 1]), (0, 0, 0))


def test_a_labelled_ellipsoid_joins_the_scenes_legend():
    import numpy as np
    from graspsym.teaching.plotting import draw_ellipsoid, draw_spatial
    ax = plt.figure().add_subplot(projection="3d")
    draw_spatial(models.three_finger_sphere("HF"), ax=ax, readable=True)
    draw_ellipsoid(ax, np.eye(3), (0, 0, 0), label="velocity shadow")
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    assert len(texts) == 2 and "normal" in texts[0] and texts[1] == "velocity shadow"


def test_plot_measure_never_parses_a_string(tmp_path):
    """``M``, ``at`` and ``span`` went through sympy.Matrix / subs / sympify, which parse (and run) strings."""
    import sympy as sp
    from graspsym.teaching.plotting import plot_measure
    mark = tmp_path / "payload_ran"
    payload = f"__import__('pathlib').Path({str(mark)!r}).touch()"
    q, r = sp.symbols("q r")
    with pytest.raises(TypeError, match=r"M\[0, 0\]: expected a number or SymPy expression, got the string"):
        plot_measure([[payload, 0], [0, 1]], q)
    with pytest.raises(TypeError, match=r"at\[r\]: expected a number or SymPy expression, got the string"):
        plot_measure(sp.Matrix([[sp.cos(q), r]]), q, at={r: payload})
    with pytest.raises(TypeError, match=r"span\[1\]: expected a number or SymPy expression, got the string"):
        plot_measure(sp.Matrix([[sp.cos(q), 1]]), q, span=(0, payload))
    assert not mark.exists()


def test_draw_ellipse_never_parses_a_string(tmp_path):
    """The centre went entry by entry to sp.N, which parses (and runs) a string; M's strings numpy read as floats."""
    from graspsym.teaching.plotting import draw_ellipse, draw_ellipsoid
    mark = tmp_path / "payload_ran"
    payload = f"__import__('pathlib').Path({str(mark)!r}).touch()"
    ax = plt.figure().add_subplot()
    with pytest.raises(TypeError, match=r"centre\[0\]: expected a number or SymPy expression, got the string"):
        draw_ellipse(ax, [[1, 0], [0, 2]], (payload, 0))
    with pytest.raises(TypeError, match=r"M\[0, 0\]: expected a number or SymPy expression, got the string '1'"):
        draw_ellipse(ax, [["1", 0], [0, 2]], (0, 0))
    with pytest.raises(TypeError, match=r"centre\[0\]: expected a scalar, got"):
        draw_ellipsoid(plt.figure().add_subplot(projection="3d"), [[1, 0, 0], [0, 2, 0], [0, 0, 3]], ((payload,), 0, 0))
    plt.close("all")
    assert not mark.exists()


@pytest.mark.parametrize("call, message", [
    (lambda p, ax: p.draw_ellipse(ax, [[1, 0], [0, 1]], (0, 0), scale="2"), "scale: expected a real number"),
    (lambda p, ax: p.draw_ellipse(None, [[1, 0], [0, 1]], (0, 0)), "ax: expected the matplotlib axes"),
    (lambda p, ax: p.draw_ellipsoid(ax, [[1, 0, 0], [0, 1, 0], [0, 0, 1]], (0, 0, 0)), "ax: expected 3-D axes"),
    (lambda p, ax: p.draw_wrench_space(models.disk_two_contacts(), 1, ax="ax"), "ax: expected matplotlib axes"),
    (lambda p, ax: p.plot_measure([[1]], None, samples="400"), "samples: expected a positive integer"),
    (lambda p, ax: p.plot_measure([[1]], None, span=(0,)), r"span: expected two angles")])
def test_a_bad_argument_of_a_measure_figure_is_named(call, message):
    from graspsym.teaching import plotting
    with pytest.raises((TypeError, ValueError), match=message):
        call(plotting, plt.figure().add_subplot())
