"""Immobilisation at first and second order: the literature's known answers, the refusals, and the verdicts
checked against the contacts' distances computed directly along the motions (numeric, with margins)."""
import random

import pytest
import sympy as sp
from hypothesis import example, HealthCheck, given, settings, strategies as st

from graspsym import Contact, Grasp, Hand, Immobilisation, Surface, immobility, models
from graspsym.errors import InputError, NotDecidable, Undecided
from graspsym.grasping.contact_bounds import CONTACT_BOUNDS, bounds_table, contact_bound
from graspsym.grasping.second_order import MotionVerdict, normal_wrenches, second_order_motion
from graspsym.kinematics.curvature import screw_acceleration

from ..kinematics.osculating import second_derivative

R = sp.Rational


# -- known answers -------------------------------------------------------------------------------------

def test_square_at_its_midpoints_is_free_at_first_order_and_immobilised_at_second():
    """Four frictionless point fingers at the side midpoints: the turn is free at first order, and every
    turn pushes the fingers into the sides (Rimon & Burdick 1998; Czyzowicz et al. 1999: a parallelogram
    needs four points)."""
    g = models.square_four_fingers()
    assert not gs_form_closure(g)
    r = immobility(g)
    assert r.verdict is Immobilisation.IMMOBILISED and r.immobilised and r.order == 2 and r.index == 0
    assert r.free_motions == (sp.Matrix([0, 0, 1]),)
    assert sorted(map(list, r.multipliers)) == [[0, 1, 0, 1], [1, 0, 1, 0]]
    assert r.form == sp.Matrix([[2]]) and r.minors() == [2]


def gs_form_closure(g):
    from graspsym import form_closure
    return form_closure(g).holds


def test_a_disk_held_through_its_centre_is_never_immobilised():
    for tip in (0, R(1, 2), Surface.hollow(3)):
        r = immobility(models.disk_three_fingers(tip))
        assert r.verdict is Immobilisation.UNDECIDED and r.immobilised is None and r.index == 1
        assert r.form == sp.Matrix([[0]]) and r.motion.verdict is MotionVerdict.UNDECIDED
    sphere = immobility(models.sphere_four_fingers())
    assert sphere.verdict is Immobilisation.UNDECIDED and sphere.index == 3 and sphere.form == sp.zeros(3, 3)


def test_three_fingers_immobilise_a_triangle_but_not_its_inscribed_disk():
    """Czyzowicz, Stojmenovic & Urrutia: three points immobilise a polygon without parallel edges, where
    first order needs four; the inscribed disk with the same contacts and normals is not immobilised."""
    tri = immobility(models.triangle_three_fingers())
    assert tri.verdict is Immobilisation.IMMOBILISED and tri.multiplier == sp.Matrix([4, 3, 5])
    assert tri.form == sp.Matrix([[12]])                   # Σ (side length)(distance to the incentre) = 2·area
    disk = immobility(models.triangle_three_fingers(disk=True))
    assert disk.verdict is Immobilisation.UNDECIDED
    assert normal_wrenches(models.triangle_three_fingers()) == normal_wrenches(models.triangle_three_fingers(disk=True))


def test_the_curved_path_escapes_where_every_screw_penetrates_some_contact():
    r = immobility(models.roof_ellipse())
    assert r.verdict is Immobilisation.MOBILE and r.immobilised is False
    assert r.form == sp.Matrix([[-38]])                    # −Σ λ_i d_i'' = −(8·6 − 5 − 5)
    m = r.motion
    assert m.twist == sp.Matrix([0, 0, 1]) and m.screw_verdict is MotionVerdict.PENETRATES
    assert m.verdict is MotionVerdict.SEPARATES and m.readings_differ
    assert "contact by contact along the screw the same twist penetrates" in str(r)


def test_two_convex_fingers_never_immobilise_but_hollow_ones_can():
    """Rimon & Burdick: with convex contacts the turns about distant points of the common normal separate
    both; a hollow fingertip of radius R cupping the ellipse's tip (radius b²/a = 1/2) immobilises it for
    1/2 < R < a = 2 (a turn about the centre rides the tip up the cup's wall)."""
    for tip in (0, R(1, 3), 1, 5):
        assert immobility(models.ellipse_pinch(tip)).verdict is Immobilisation.MOBILE
    got = {Rv: immobility(models.ellipse_pinch(Surface.hollow(Rv))).verdict for Rv in (R(3, 5), 1, R(19, 10), 2, 3)}
    assert got == {R(3, 5): Immobilisation.IMMOBILISED, 1: Immobilisation.IMMOBILISED,
                   R(19, 10): Immobilisation.IMMOBILISED, 2: Immobilisation.UNDECIDED, 3: Immobilisation.MOBILE}


def test_four_fingers_immobilise_a_tetrahedron_in_space():
    g = models.tetrahedron_four_fingers()
    r = immobility(g)
    assert r.verdict is Immobilisation.IMMOBILISED and len(r.free_motions) == 3 and r.index == 0
    assert all(m > 0 for m in r.minors())
    _check_against_distances(g, r, random.Random(0))


def test_a_cone_of_multipliers_the_cube():
    """Six face-centre fingers: three rays (one per pair of faces), none alone blocks every turn; together they do."""
    r = immobility(models.cube_six_fingers())
    assert len(r.multipliers) == 3 and r.verdict is Immobilisation.IMMOBILISED
    assert r.multiplier == sp.ones(6, 1) and r.form == 4 * sp.eye(3)
    _check_against_distances(r.grasp, r, random.Random(0))
    from graspsym.algebra.definite import inertia
    assert all(inertia(f).definite != 1 for f in r.forms)


def test_a_pencil_of_two_rays_is_decided_exactly():
    """Three contacts on one line (two pushing one way, one the other): Λ a 2-dimensional cone and the free
    motions 2-dimensional, so the pencil (1 − t)P₁ + tP₂ decides."""
    g = _collinear(R(1, 2), R(3, 2), Surface.hollow(1), Surface.hollow(3))
    r = immobility(g)
    assert len(r.multipliers) == 2 and len(r.free_motions) == 2
    assert r.verdict in (Immobilisation.IMMOBILISED, Immobilisation.MOBILE, Immobilisation.UNDECIDED)
    _check_against_distances(g, r, random.Random(1))


def _collinear(r1, r2, f1, f3):
    obj = Surface.disk
    data = [((-2, 0), (1, 0), obj(r1), f1), ((2, 0), (-1, 0), obj(r2), Surface.point()), ((1, 0), (1, 0), obj(r2), f3)]
    return Grasp(Hand([]), [Contact(c, n, "PwoF", object_surface=o, finger_surface=f) for c, n, o, f in data], p=(0, 0))


def test_first_order_verdicts_need_no_curvature():
    assert immobility(models.rectangle_five_contacts()).verdict is Immobilisation.IMMOBILISED_FIRST_ORDER
    r = immobility(models.square_four_contacts(pinwheel=True))
    assert r.verdict is Immobilisation.MOBILE_FIRST_ORDER and r.immobilised is False and r.order == 1
    assert all(x > 0 for x in normal_wrenches(models.square_four_contacts(pinwheel=True)).T * r.escape)


def test_an_idle_contact_does_not_change_what_the_others_decide():
    g = models.square_four_fingers()
    extra = Contact((1, R(1, 2)), (-1, 0), "PwoF", object_surface=Surface.flat(), finger_surface=Surface.point())
    r = immobility(Grasp(Hand([]), list(g.contacts) + [extra], p=(0, 0)))
    assert r.verdict is Immobilisation.IMMOBILISED_FIRST_ORDER or r.verdict is Immobilisation.IMMOBILISED


def test_refusals():
    with pytest.raises(InputError, match="carries no curvature"):
        immobility(models.square_four_contacts())
    r = sp.Symbol("r", positive=True)
    with pytest.raises(InputError, match="immobility_range"):
        immobility(models.square_four_fingers(r))
    q = sp.Symbol("q")
    c = Contact((1, q), (-1, 0), "PwoF", object_surface=Surface.flat(), finger_surface=Surface.point())
    with pytest.raises(InputError, match="needs numbers"):
        immobility(Grasp(Hand([]), [c], p=(0, 0)))


def test_the_bounds_are_stated_as_theorems():
    assert [(b.planar, b.order, b.fewest) for b in CONTACT_BOUNDS] == [(True, 1, 4), (True, 2, 3), (False, 1, 7),
                                                                      (False, 2, 4)]
    assert "Markenscoff" in contact_bound(True, 1).source and "Czyzowicz" in contact_bound(True, 2).source
    assert "parallelogram needs four" in contact_bound(True, 2).statement
    assert "first order" in str(bounds_table())
    with pytest.raises(InputError):
        contact_bound(True, 3)


def test_latex_shows_the_form_as_a_matrix():
    text = sp.latex(immobility(models.tetrahedron_four_fingers()))
    assert r"P(\lambda) = \left[\begin{matrix}" in text and r"\text{immobilised at second order}" in text
    assert r"M = \operatorname{range} B" in text


# -- the verdicts against the distances themselves -------------------------------------------------------

def _params(rng, planar):
    return tuple((rng.randint(-9, 9), rng.randint(1, 4)) for _ in range(1 if planar else 2))


def _unit(params):
    """The rational unit vector of stereographic parameters (numerator, denominator) pairs."""
    a = [R(p, q) for p, q in params]
    d = 1 + sum(x**2 for x in a)
    return sp.Matrix([2 * x / d for x in a] + [(1 - sum(x**2 for x in a)) / d])


def _unit_float(params):
    import numpy as np
    a = np.array([p / q for p, q in params])
    d = 1 + a @ a
    return np.append(2 * a / d, (1 - a @ a) / d)


def _surfaces(rng, planar, n, c):
    """A random consistent (object, fingertip) pair."""
    k = lambda: R(rng.randint(1, 6), rng.randint(1, 3))
    kinds = ["point-flat", "point-disk", "point-hollow", "disk-flat", "disk-disk", "disk-hollow", "vertex-disk"]
    kind = rng.choice(kinds)
    r1, r2 = 1 / k(), 1 / k()
    return {"point-flat": (Surface.flat(), Surface.point()), "point-disk": (Surface.disk(r1), Surface.point()),
            "point-hollow": (Surface.hollow(r1), Surface.point()), "disk-flat": (Surface.flat(), Surface.disk(r1)),
            "disk-disk": (Surface.disk(r1), Surface.disk(r2)),
            "disk-hollow": (Surface.disk(min(r1, r2)), Surface.hollow(max(r1, r2) + 1)),
            "vertex-disk": (Surface.point(), Surface.disk(r1))}[kind]


def _concurrent(rng, planar):
    """Contacts whose normals meet at the origin and positively span (3 planar, 4 spatial): an equilibrium.
    Half the time every face is flat and every finger sits beyond the origin's side (ρ > 0): often held."""
    import numpy as np
    k = 3 if planar else 4
    while True:
        params = [_params(rng, planar) for _ in range(k)]
        ns = [_unit_float(q) for q in params]
        A = np.array(ns[:-1]).T
        if abs(np.linalg.det(A)) < 1e-3:
            continue
        lam = np.linalg.solve(A, -ns[-1])
        if (lam > 1e-3).all():                                     # λ = (lam, 1) > 0: they positively span
            break
    ns = [_unit(q) for q in params]
    flat = rng.random() < 0.5
    contacts = []
    for n in ns:
        rho = R(rng.choice([1, 2, 3, 4] if flat else [-3, -2, -1, 1, 2, 3, 4]), rng.randint(1, 2))
        c = -rho * n
        obj, fgr = (Surface.flat(), rng.choice([Surface.point(), Surface.disk(R(1, 2))])) if flat else \
            _surfaces(rng, planar, n, c)
        contacts.append(Contact(list(c), list(n), "PwoF", object_surface=obj, finger_surface=fgr))
    return Grasp(Hand([]), contacts, p=(0,) * (2 if planar else 3))


def _terms(grasp, nu, nudot):
    """2 d_i(ε)/ε² of every contact, computed directly along the path (ν, ν̇).

    The third-order term grows with |ν||ν̇| (an escape's acceleration can be in the thousands): the step
    shrinks with it so that 2 d(ε)/ε² stays within a small fraction of its limit (seed 6624816: at a
    fixed ε = 1e-4 it read −7.8 where the limit, and graspsym's exact value, is 4.76)."""
    size = 1.0 + float(sp.Matrix(nu).norm()) * float(sp.Matrix(nudot).norm())
    eps = 1e-4 / size ** 0.5
    return [second_derivative(c, grasp.p[:2 if grasp.planar else 3, 0], nu, nudot, eps) for c in grasp.contacts]


def _check_against_distances(grasp, r, rng):
    """The verdict's meaning, checked on the distances: an escape's path leaves every contact; an
    immobilised grasp's every path (screws and curved ones) penetrates at least as deep as P says."""
    if r.verdict is Immobilisation.MOBILE and r.motion is not None:
        m = r.motion
        exact = [m.second_order(i) for i in m.active]
        numeric = _terms(grasp, m.twist, m.acceleration)
        assert min(exact) > 0 and all(x > 0.5 * float(min(exact)) for x in numeric), (exact, numeric)
    if r.verdict is Immobilisation.IMMOBILISED:
        lam = [float(x) for x in r.multiplier]
        B = sp.Matrix.hstack(*r.free_motions)
        for _ in range(6):
            x = sp.Matrix([R(rng.randint(-4, 4), rng.randint(1, 3)) for _ in range(B.cols)])
            if not any(x):
                continue
            nu = B * x
            bound = -float((x.T * r.form * x)[0]) / sum(lam)           # min_i d_i'' ≤ weighted mean = this < 0
            for nudot in (screw_acceleration(nu, grasp.planar),
                          sp.Matrix([R(rng.randint(-6, 6), rng.randint(1, 2)) for _ in range(len(nu))])):
                numeric = _terms(grasp, nu, nudot)
                assert min(numeric) <= bound + 1e-2 * (1 + abs(bound)), (list(nu), list(nudot), numeric, bound)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 10**9), st.booleans())
@example(6624816, False)                        # an escape whose acceleration is in the thousands
def test_verdicts_agree_with_the_distances_along_the_motions(seed, planar):
    rng = random.Random(seed)
    g = _concurrent(rng, planar)
    try:
        r = immobility(g)
    except (Undecided, NotDecidable):
        return
    assert r.order == 2
    _check_against_distances(g, r, rng)
    if r.motion is not None and r.motion.verdict is MotionVerdict.SEPARATES:
        assert second_order_motion(g, r.motion.twist).verdict is MotionVerdict.SEPARATES


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 10**9))
def test_two_convex_contacts_never_immobilise_a_planar_body(seed):
    """Rimon & Burdick's lower bound, on random convex pairs along one normal line: never immobilised."""
    rng = random.Random(seed)
    k = lambda: R(rng.randint(1, 6), rng.randint(1, 3))
    pair = []
    for c, n in (((-1, 0), (1, 0)), ((rng.randint(1, 4), 0), (-1, 0))):
        obj, fgr = rng.choice([(Surface.disk(1 / k()), Surface.point()), (Surface.disk(1 / k()), Surface.disk(1 / k())),
                               (Surface.flat(), Surface.disk(1 / k())), (Surface.flat(), Surface.point())])
        pair.append(Contact(c, n, "PwoF", object_surface=obj, finger_surface=fgr))
    r = immobility(Grasp(Hand([]), pair, p=(0, 0)))
    assert r.immobilised is not True and r.index >= 1            # escapes, or (flat against points) slides freely
    _check_against_distances(r.grasp, r, rng)


def test_floating_point_radii_are_refused_naming_the_contact():
    with pytest.raises(InputError, match="curvature at contact 1 has floating-point numbers"):
        immobility(models.square_four_fingers(0.25))
    with pytest.raises(InputError, match="curvature at contact 1 has floating-point numbers"):
        second_order_motion(models.square_four_fingers(0.25), [0, 0, 1])


def test_surds_in_the_curvature_are_exact():
    r = immobility(models.ellipse_pinch(Surface.hollow(sp.sqrt(2))))            # 1/2 < √2 < 2
    assert r.verdict is Immobilisation.IMMOBILISED and all(x.is_positive for x in r.minors())


def test_friction_is_ignored_as_in_form_closure():
    """Hard fingers with the same surfaces: the normal wrenches are the f_n columns of G, the verdict the same."""
    sq = models.square_four_fingers()
    hard = Grasp(Hand([]), [Contact(c.point(), c.normal(), "HF", object_surface=c.object_surface,
                                    finger_surface=c.finger_surface) for c in sq.contacts], p=(0, 0))
    assert normal_wrenches(hard) == normal_wrenches(sq)
    assert immobility(hard).form == immobility(sq).form
