"""Normals from shapes (exact, on the surface or refused), rational directions, grasps at fingertips;
contacts on a link by a fraction; the welded (CC) contact."""
import math

import numpy as np
import pytest
import sympy as sp

from graspsym import CC, Contact, Grasp, analyze, catalogue, models
from graspsym.algebra import is_zero
from graspsym.grasping.shapes import AimedAt, Box, Cylinder, Sphere, grasp_at_tips, rational_direction


def test_sphere_box_cylinder_normals_point_into_the_object():
    assert Sphere((1, 1, 1), 3).normal((1, 1, 4)).T == sp.Matrix([[0, 0, -1]])
    assert Sphere((0, 0, 0)).normal((1, 1, 0)).T == sp.Matrix([[-sp.sqrt(2) / 2, -sp.sqrt(2) / 2, 0]])
    assert Box((0, 0, 0), (1, 2, 3)).normal((sp.Rational(1, 2), -2, 1)).T == sp.Matrix([[0, 1, 0]])
    cyl = Cylinder((0, 0, 0), (0, 0, 2), 5, half_length=4)
    assert cyl.normal((3, 4, 1)).T == sp.Matrix([[-sp.Rational(3, 5), -sp.Rational(4, 5), 0]])
    assert cyl.normal((1, 1, 4)).T == sp.Matrix([[0, 0, -1]])


@pytest.mark.parametrize("shape, point, match", [
    (Sphere((0, 0, 0), 5), (3, 4, 1), "not on the surface"),
    (Box((0, 0, 0), (1, 1, 1)), (1, 1, 0), "edge"),
    (Box((0, 0, 0), (1, 1, 1)), (sp.Rational(1, 2), 0, 0), "not on the box"),
    (Cylinder((0, 0, 0), (0, 0, 1), 1), (2, 0, 0), "not on the surface"),
    (Sphere((0, 0, 0)), (0, 0, 0), "centre"),
])
def test_points_off_the_surface_are_refused(shape, point, match):
    with pytest.raises(ValueError, match=match):
        shape.normal(point)


def test_rational_directions_are_unit_and_close():
    rng = np.random.default_rng(0)
    for _ in range(20):
        v = rng.normal(size=3)
        w = rational_direction(sp.Matrix(v), 1e-6)
        assert all(x.is_Rational for x in w) and sp.expand(w.dot(w)) == 1
        assert math.acos(min(1.0, float(np.dot(np.array(w, float).ravel(), v / np.linalg.norm(v))))) <= 1e-6


def test_a_research_hand_on_a_sphere_at_its_fingertips():
    h = catalogue.three_fingered_hand()
    g = grasp_at_tips(h, Sphere((0, 0, -120)), "HF", posture="closed", rational=1e-6)
    assert g.nc == 3 and g.J.free_symbols == set(h.q)          # contacts at the symbolic fingertips
    at = g.at(h.posture("closed"))
    for c, f in zip(at.contacts, at.hand.fingers):
        radial = np.array((sp.Matrix([0, 0, -120]) - f.tip()).evalf(), float).ravel()
        assert math.acos(float(np.dot(np.array(c.n.evalf(), float).ravel(), radial / np.linalg.norm(radial)))) < 1e-6
    a = analyze(at)
    A = np.array(at.A.evalf(), float)
    assert a.dim["N(A)"] == A.shape[1] - np.linalg.matrix_rank(A)


@pytest.mark.parametrize("shape, point", [
    (Sphere((0, 0, 0)), (1, sp.sqrt(2), sp.sqrt(3) / 2)),
    (Sphere((1, 2, 3), 3), (3, 3, 5)),
    (Cylinder((0, 0, 0), (1, 1, 0), 2), (1 + sp.sqrt(2), 1 - sp.sqrt(2), 0)),
    (Cylinder((0, 0, 0), (0, 0, 1), 1, half_length=2), (0, sp.Rational(1, 2), 2)),
    (Box((0, 0, 0), (1, 2, 3)), (1, 1, 1)),
])
def test_a_direction_is_the_normal_not_yet_divided_by_its_length(shape, point):
    d, n = shape.direction(point), shape.normal(point)
    assert sp.expand(n.dot(n)) == 1 and is_zero(sp.expand(d.cross(n).dot(d.cross(n))))
    assert float(d.dot(n)) > 0                                   # the same side: into the object
    w = rational_direction(d, 1e-6)                              # what grasp_at_tips(rational=) takes
    assert w == rational_direction(n, 1e-6)


def test_a_rational_grasp_at_tips_takes_the_normal_from_the_direction_alone(monkeypatch):
    h = catalogue.paradigmatic_hand()
    sphere = AimedAt((0, 60, 40))
    exact = [rational_direction(sphere.normal(f.tip().subs(h.posture("curled"))), 1e-6) for f in h.fingers]
    monkeypatch.setattr(AimedAt, "normal", lambda self, point: pytest.fail("the exact normal was built"))
    g = grasp_at_tips(h, sphere, "HF", posture="curled", rational=1e-6)
    assert [c.n for c in g.contacts] == exact
    with pytest.raises(ValueError, match="finger 1's tip"):
        grasp_at_tips(h, AimedAt(h.fingers[0].tip().subs(h.posture("curled"))), "HF", posture="curled",
                      rational=1e-6)
    with pytest.raises(TypeError, match="posture: keys must be SymPy symbols"):
        grasp_at_tips(h, sphere, "HF", posture={"q": 0}, rational=1e-6)


def test_fingertips_off_the_sphere_they_claim_are_refused():
    h = catalogue.paradigmatic_hand()
    with pytest.raises(ValueError, match=r"not on one sphere about \[-8, 110, -53\].*thumb 50.5.*index 19.97"):
        grasp_at_tips(h, Sphere((-8, 110, -53)), "HF", posture="curled", symbolic=False, rational=1e-6)
    with pytest.raises(ValueError, match="not on the surface"):               # a radius: each tip checked
        grasp_at_tips(h, Sphere((-8, 110, -53), 20), "HF", posture="curled", symbolic=False, rational=1e-6)
    aimed = grasp_at_tips(h, AimedAt((-8, 110, -53)), "HF", posture="curled", symbolic=False, rational=1e-6)
    assert aimed.nc == 5 and aimed.shape is None                              # claims no surface, draws none


def test_fingertips_on_one_sphere_are_grasped_and_the_sphere_drawn():
    h = catalogue.three_fingered_hand()
    r = 50 + 25 * sp.sqrt(2)                          # the tips of the closed posture are on this sphere
    for shape in (Sphere((0, 0, -r)), Sphere((0, 0, -r), r)):
        g = grasp_at_tips(h, shape, "HF", posture="closed", symbolic=False)
        kind, centre, radius = g.shape
        assert kind == "sphere" and is_zero(sp.expand(radius ** 2 - r ** 2))
        for c in g.contacts:
            assert is_zero(sp.expand((c.c - g.p).dot(c.c - g.p) - r ** 2))
    one = grasp_at_tips(catalogue.paradigmatic_hand(), Sphere((-8, 110, -53)), "HF", posture="curled",
                        fingers=["index"], symbolic=False, rational=1e-6)
    assert one.nc == 1                                # one tip is always on the sphere about a centre


def test_contact_a_fraction_along_a_link():
    q1, q2 = sp.symbols("q1 q2", real=True)
    from graspsym import Finger
    f = Finger.planar([2, 1], [q1, q2])
    assert f.point_on(1, sp.Rational(1, 2)).subs({q1: 0}).T == sp.Matrix([[1, 0, 0]])
    assert f.point_on(2, 1) == f.tip()
    with pytest.raises(ValueError, match=r"\[0, 1\]"):
        f.point_on(1, sp.Rational(3, 2))
    with pytest.raises(ValueError, match="links 1..2"):
        f.point_on(3, 0)
    chain = catalogue.barrett_hand().fingers[0]
    start, end = chain.segment(chain.n)
    assert end == chain.tip() and start == chain.joint_axes()[-1][2]


def test_a_welded_contact_constrains_every_component():
    assert CC.H() == sp.eye(6) and CC.H(planar=True) == sp.eye(3) and CC.freedoms() == 0
    g = models.two_finger_disk("HF")
    c = g.contacts
    welded = Grasp(g.hand, [Contact(c[0].c[:2, 0], c[0].n[:2, 0], "welded", finger=1, link=2), c[1]], p=g.p[:2, 0])
    a = analyze(welded)
    A, G = np.array(welded.A.evalf(), float), np.array(welded.G.evalf(), float)
    assert a.dim["N(A)"] == A.shape[1] - np.linalg.matrix_rank(A) == 2
    assert a.dim["N(G)"] == G.shape[1] - np.linalg.matrix_rank(G) == 2
    from graspsym import FrictionCone
    with pytest.raises(ValueError, match="no friction cone"):
        FrictionCone("CC", 1)


def test_the_sphere_through_four_points_and_its_refusals():
    s = Sphere.through([(3, 0, 1), (-1, 0, 1), (1, 2, 1), (1, 0, 3)])
    assert s.center.T == sp.Matrix([[1, 0, 1]]) and s.radius == 2
    with pytest.raises(ValueError, match="one plane"):
        Sphere.through([(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0)])
    with pytest.raises(ValueError, match="four points"):
        Sphere.through([(0, 0, 0), (1, 0, 0), (0, 1, 0)])


def test_a_rotation_or_a_direction_given_as_text_is_refused_not_run(tmp_path):
    """Box's R went to sympy.Matrix and rational_direction's v to sp.N: both parse (and run) a string."""
    mark = tmp_path / "payload_ran"
    payload = f"__import__('pathlib').Path({str(mark)!r}).touch()"
    with pytest.raises(TypeError, match=r"R\[0, 0\]: expected a number or SymPy expression, got the string"):
        Box((0, 0, 0), (1, 2, 3), R=[[payload, 0, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(TypeError, match=r"v\[0\]: expected a number or SymPy expression, got the string"):
        rational_direction([payload, 0.8, 0], 1e-6)
    with pytest.raises(TypeError, match=r"v\[0\]: expected a scalar, got"):
        rational_direction([(payload,), 0.8, 0], 1e-6)
    assert not mark.exists()
