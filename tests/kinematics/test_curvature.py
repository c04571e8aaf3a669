"""The two surfaces at a contact: their sign convention, the refusals, and the second-order term of the
contact's distance checked against the distance itself, computed directly along the motion."""
import random

import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings, strategies as st

from graspsym import Contact, Surface
from graspsym.errors import InputError, InputTypeError
from graspsym.kinematics.curvature import contact_hessian, relative_curvature, screw_acceleration

from .osculating import second_derivative

R = sp.Rational


# -- the sign convention and the refusals ---------------------------------------------------------------

def test_curvature_signs_follow_the_convention():
    r = sp.Symbol("r", positive=True)
    assert Surface.disk(3).k == R(1, 3) and Surface.sphere(r).k == 1 / r
    assert Surface.hollow(2).k == R(-1, 2) and Surface.flat().k == 0 and Surface.curved(-5).k == -5
    assert Surface.point().is_point and not Surface.flat().is_point


@pytest.mark.parametrize("make, message", [
    (lambda: Surface.disk(-1), "a radius is positive .*Surface.hollow"),
    (lambda: Surface.hollow(-1), "a radius is positive .*Surface.disk"),
    (lambda: Surface.disk(0), "a radius 0 is a point: use Surface.point"),
    (lambda: Surface.disk(sp.Symbol("r")), "not known to be: declare its symbols positive"),
    (lambda: Surface.cylinder(1, (0, 0, 0)), "axis: expected a nonzero direction"),
    (lambda: Surface.disk("1"), "the string '1'"),
])
def test_wrong_radii_are_refused_with_the_reason(make, message):
    with pytest.raises((InputError, InputTypeError), match=message):
        make()


@pytest.mark.parametrize("obj, fgr, message", [
    (Surface.point(), Surface.point(), "a point against a point is not a smooth contact"),
    (Surface.flat(), Surface.flat(), "two flat faces meet along a line"),
    (Surface.flat(), Surface.hollow(2), "overlap near the contact point"),
    (Surface.disk(1), Surface.hollow(R(1, 2)), "overlap near the contact point"),
    (Surface.disk(1), Surface.hollow(1), "fits the object exactly"),
    (Surface.hollow(1), Surface.hollow(3), "overlap"),
])
def test_inconsistent_pairs_are_refused(obj, fgr, message):
    with pytest.raises(InputError, match=message):
        Contact((1, 0), (-1, 0), "PwoF", object_surface=obj, finger_surface=fgr)


def test_one_surface_alone_or_a_wrong_type_is_refused():
    with pytest.raises(InputError, match="give both surfaces"):
        Contact((1, 0), (-1, 0), "PwoF", object_surface=Surface.flat())
    with pytest.raises(InputTypeError, match="finger_surface: expected a graspsym Surface"):
        Contact((1, 0), (-1, 0), "PwoF", object_surface=Surface.flat(), finger_surface=0)


def test_anisotropic_surfaces_need_a_tangent_direction_and_space():
    with pytest.raises(InputError, match="in the plane a surface has one"):
        Contact((1, 0), (-1, 0), "PwoF", object_surface=Surface.cylinder(1, (0, 1, 0)), finger_surface=Surface.point())
    with pytest.raises(InputError, match="must lie in the tangent plane"):
        Contact((1, 0, 0), (-1, 0, 0), "PwoF", object_surface=Surface.cylinder(1, (1, 1, 0)),
                finger_surface=Surface.point())
    c = Contact((1, 0, 0), (-1, 0, 0), "PwoF", object_surface=Surface.cylinder(2, (0, 0, 1)),
                finger_surface=Surface.point())
    KB, KA = c.curvature_forms()
    assert KA is None and sorted(KB.eigenvals()) == [0, R(1, 2)] and KB[1, 1] == 0      # ô = ẑ lies along the axis


def test_a_symbolic_hollow_is_kept_as_a_condition_and_checked_once_substituted():
    R_ = sp.Symbol("R", positive=True)
    c = Contact((1, 0), (-1, 0), "PwoF", object_surface=Surface.disk(1), finger_surface=Surface.hollow(R_))
    assert c.subs({R_: 2}).curvature_forms()[1] == sp.Matrix([[R(-1, 2)]])
    with pytest.raises(InputError, match="overlap"):
        c.subs({R_: R(1, 2)})


def test_surfaces_travel_with_subs_and_moved_and_show_in_the_text():
    c = Contact((1, 0, 0), (-1, 0, 0), "PwoF", object_surface=Surface.cylinder(1, (0, 0, 1)),
                finger_surface=Surface.sphere(2))
    turn = sp.Matrix([[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    m = c.moved(turn)
    assert m.object_surface.direction == sp.Matrix([0, 0, 1]) and m.curvature_forms() == c.curvature_forms()
    assert "object cylinder, radius 1, finger radius 2" in str(c)
    assert "finger" not in str(Contact((1, 0), (-1, 0), "PwoF"))


# -- the second-order term: closed forms ----------------------------------------------------------------

def test_rimon_burdick_planar_turn_formula():
    """A turn about the point at distance ρ along n̂: d'' = ω² (ρ + r_f)(ρ − r_o)/(r_f + r_o) (Rimon & Burdick 1998)."""
    rf, ro, rho = sp.symbols("r_f r_o rho", positive=True)
    c = Contact((0, 0), (0, 1), "PwoF", object_surface=Surface.disk(ro), finger_surface=Surface.disk(rf))
    H = contact_hessian(c, (0, rho))                       # p at the turn's centre: the turn is ν = (0, 0, 1)
    assert sp.cancel(H[2, 2] - (rho + rf) * (rho - ro) / (rf + ro)) == 0
    point = Contact((0, 0), (0, 1), "PwoF", object_surface=Surface.disk(ro), finger_surface=Surface.point())
    assert sp.cancel(contact_hessian(point, (0, rho))[2, 2] - rho * (rho - ro) / ro) == 0
    flat = Contact((0, 0), (0, 1), "PwoF", object_surface=Surface.flat(), finger_surface=Surface.disk(rf))
    assert sp.cancel(contact_hessian(flat, (0, rho))[2, 2] + (rho + rf)) == 0


def test_relative_curvature_and_screw_acceleration():
    assert relative_curvature(sp.Matrix([[1]]), sp.Matrix([[1]])) == sp.Matrix([[R(1, 2)]])   # 1/(r_f + r_o)
    assert relative_curvature(sp.Matrix([[3]]), None) == sp.Matrix([[3]])
    assert screw_acceleration([1, 2, 3], planar=True) == sp.Matrix([-6, 3, 0])
    assert screw_acceleration([1, 0, 0, 0, 0, 1], planar=False) == sp.Matrix([0, 1, 0, 0, 0, 0])


def test_a_contact_without_surfaces_is_named():
    with pytest.raises(InputError, match="contact 'c1': carries no curvature"):
        contact_hessian(Contact((1, 0), (-1, 0), "PwoF", name="c1"), (0, 0))


# -- the second-order term against the distance itself -------------------------------------------------

def _unit(rng, planar):
    """A rational unit vector (stereographic projection of rational points)."""
    a, b = R(rng.randint(-6, 6), rng.randint(1, 5)), R(rng.randint(-6, 6), rng.randint(1, 5))
    if planar:
        return ((1 - a**2) / (1 + a**2), 2 * a / (1 + a**2))
    d = 1 + a**2 + b**2
    return (2 * a / d, 2 * b / d, (1 - a**2 - b**2) / d)


def _pair(rng, planar):
    """A consistent (object, finger) pair the direct distance models."""
    k = lambda: R(rng.randint(1, 6), rng.randint(1, 4))
    kinds = ["point-flat", "point-disk", "point-hollow", "disk-flat", "disk-disk", "disk-hollow", "flat-disk",
             "vertex-disk", "vertex-flat", "vertex-hollow"] + ([] if planar else ["point-cylinder", "disk-cylinder"])
    kind = rng.choice(kinds)
    r1, r2 = 1 / k(), 1 / k()
    if kind == "point-flat":
        return Surface.flat(), Surface.point()
    if kind == "point-disk":
        return Surface.disk(r1), Surface.point()
    if kind == "point-hollow":
        return Surface.hollow(r1), Surface.point()
    if kind == "disk-flat":
        return Surface.flat(), Surface.disk(r1)
    if kind == "disk-disk":
        return Surface.disk(r1), Surface.disk(r2)
    if kind == "disk-hollow":                                 # a fingertip cupping a smaller round object
        return Surface.disk(min(r1, r2)), Surface.hollow(max(r1, r2) + 1)
    if kind == "flat-disk":
        return Surface.disk(r1), Surface.flat()
    if kind == "vertex-disk":
        return Surface.point(), Surface.disk(r1)
    if kind == "vertex-flat":
        return Surface.point(), Surface.flat()
    if kind == "vertex-hollow":
        return Surface.point(), Surface.hollow(r1)
    return Surface.cylinder(r1, None or (0, 0, 1)), (Surface.point() if kind == "point-cylinder" else Surface.disk(r2))


def _random_case(seed, planar):
    rng = random.Random(seed)
    n = _unit(rng, planar)
    c = tuple(R(rng.randint(-4, 4), rng.randint(1, 3)) for _ in n)
    obj, fgr = _pair(rng, planar)
    if obj.direction is not None:                             # a cylinder: its axis along the contact's t̂
        t = Contact(c, n, "PwoF").t
        obj = Surface.cylinder(1 / obj.principal[1], t)
    contact = Contact(c, n, "PwoF", object_surface=obj, finger_surface=fgr)
    d = 3 if planar else 6
    p = tuple(R(rng.randint(-3, 3), rng.randint(1, 2)) for _ in c)
    nu = sp.Matrix([R(rng.randint(-5, 5), rng.randint(1, 3)) for _ in range(d)])
    w = contact.G_tilde(p)[:, 0]                              # the normal wrench
    nu = nu - (w.T * nu)[0] / (w.T * w)[0] * w                # roll or slide at first order: wᵀν = 0
    nudot = sp.Matrix([R(rng.randint(-5, 5), rng.randint(1, 3)) for _ in range(d)])
    return contact, p, nu, nudot, w


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 10**9), st.booleans())
def test_second_order_term_is_the_second_derivative_of_the_distance(seed, planar):
    """d'' = wᵀν̇ + νᵀHν, exactly, against 2 d(ε)/ε² of the distance between the osculating bodies."""
    contact, p, nu, nudot, w = _random_case(seed, planar)
    exact = float((w.T * nudot)[0] + (nu.T * contact_hessian(contact, p) * nu)[0])
    numeric = second_derivative(contact, p, nu, nudot, 1e-4)
    scale = 1 + float(sum(abs(x) for x in nu)) ** 2 * 10 + float(sum(abs(x) for x in nudot))
    assert abs(numeric - exact) <= 2e-3 * scale, (contact, list(nu), list(nudot), exact, numeric)


def test_a_value_given_as_text_is_refused_not_run(tmp_path):
    """Surface.subs's values went to subs, tangent_forms's R and screw_acceleration's ν to sympy.Matrix,
    relative_curvature's arrays into SymPy arithmetic: each parses (and runs) a string."""
    import numpy as np
    from graspsym.kinematics.curvature import tangent_forms
    mark = tmp_path / "payload_ran"
    payload = f"__import__('pathlib').Path({str(mark)!r}).touch()"
    r = sp.Symbol("r", positive=True)
    with pytest.raises(TypeError, match=r"values\[r\]: expected a number or SymPy expression, got the string"):
        Surface.disk(r).subs({r: payload})
    with pytest.raises(TypeError, match=r"R\[0, 0\]: expected a number or SymPy expression, got the string"):
        tangent_forms(Surface.disk(2), Surface.point(), sp.Matrix([1, 0, 0]),
                      [[payload, 0, 0], [0, 1, 0], [0, 0, 1]], planar=True)
    with pytest.raises(TypeError, match=r"nu\[0\]: expected a number or SymPy expression, got the string"):
        screw_acceleration([payload, 0, 1], planar=True)
    with pytest.raises(TypeError, match=r"nu\[0\]: expected a scalar, got"):
        screw_acceleration([(payload,), 0, 1], planar=True)
    with pytest.raises(TypeError, match=r"KA\[0, 0\]: expected a number or SymPy expression, got the string"):
        relative_curvature(sp.Matrix([[1]]), np.array([[payload]], dtype=object))
    assert not mark.exists()
    assert Surface.disk(r).subs({r: 2}).k == sp.Rational(1, 2)
