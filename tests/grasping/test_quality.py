"""Quality measures against direct numpy computations from their definitions."""
import random

import numpy as np
import pytest
import sympy as sp

from graspsym import Contact, Grasp, Hand, models
from graspsym.grasping.closure import frictional_form_closure
from graspsym.grasping.quality import (ellipsoid_volume, ferrari_canny, isotropy, manipulability, primitive_wrenches,
                              sigma_min, singular_values, wrench_space_volume)


def _random_planar(rng, n):
    """n hard fingers on the unit circle at rational points, normals inward."""
    contacts = []
    for _ in range(n):
        u = sp.Rational(rng.randint(-30, 30), rng.randint(1, 9))
        c = sp.Matrix([(1 - u ** 2) / (1 + u ** 2), 2 * u / (1 + u ** 2)])
        contacts.append(Contact(c, -c, "HF"))
    return Grasp(Hand([]), contacts, p=(sp.Rational(rng.randint(-3, 3), 10), 0), shape=("circle", (0, 0), 1))


def test_algebraic_measures_match_numpy_svd_at_random_grasps():
    rng = random.Random(3)
    for _ in range(8):
        g = _random_planar(rng, rng.randint(2, 4))
        s = np.linalg.svd(np.array(g.G.evalf(), float), compute_uv=False)
        assert abs(float(sigma_min(g.G)) - s.min()) < 1e-9
        assert abs(float(isotropy(g.G)) - s.min() / s.max()) < 1e-9
        assert abs(float(ellipsoid_volume(g.G)) - np.prod(s)) < 1e-9
        assert np.allclose([float(v) for v in singular_values(g.G)], s)


def test_closed_forms_for_small_G():
    g = models.two_finger_disk("HF")
    assert singular_values(g.G) == [sp.sqrt(2)] * 3
    assert isotropy(g.G) == 1 and ellipsoid_volume(g.G) == 2 * sp.sqrt(2)
    l, phi = sp.symbols("l phi", positive=True)
    G = sp.Matrix([[1, 0], [0, 1], [0, l]])
    assert sp.simplify(sigma_min(G) - 1) == 0 or sigma_min(G) == sp.Min(1, sp.sqrt(l ** 2 + 1))


def _support_min(points, samples=40000, seed=0):
    """min over unit directions u of max_j u·w_j: the distance from 0 to the hull's boundary (from outside: ≥ ε)."""
    rng = np.random.default_rng(seed)
    U = rng.normal(size=(samples, points.shape[1]))
    U /= np.linalg.norm(U, axis=1)[:, None]
    return (U @ points.T).max(axis=1).min()


@pytest.mark.parametrize("mu", [sp.Rational(3, 2), 2, 3])
def test_ferrari_canny_is_the_inscribed_ball_of_the_hull(mu):
    g = models.disk_two_contacts()
    eps = ferrari_canny(g, mu)
    pts = np.array([w for ws in primitive_wrenches(g, mu) for w in ws] + [np.zeros(3)])
    est = _support_min(pts)
    assert 0 < eps <= est + 1e-12 and est - eps < 0.02
    assert ferrari_canny(g, mu, kind="Linf") >= eps - 1e-12          # W_L1 ⊆ W_L∞
    assert wrench_space_volume(g, mu, kind="Linf") >= wrench_space_volume(g, mu) - 1e-12


def test_epsilon_vanishes_exactly_without_force_closure():
    g = models.disk_two_contacts()                                 # μ* = 4/3 (planar cones are exact)
    for mu in (sp.Rational(1, 2), 1, sp.Rational(5, 4)):
        assert not frictional_form_closure(g, mu).holds and ferrari_canny(g, mu) == 0
    for mu in (sp.Rational(3, 2), 2):
        assert frictional_form_closure(g, mu).holds and ferrari_canny(g, mu) > 0
    assert ferrari_canny(models.three_finger_sphere("HF"), sp.Rational(1, 2)) > 0


def test_manipulability_ellipsoids():
    g = models.three_finger_sphere("HF")
    E = manipulability(g)
    G, J = np.array(g.G.evalf(), float), np.array(g.J.evalf(), float)
    rng = np.random.default_rng(1)
    for _ in range(5):
        nu = rng.normal(size=6)
        qd = np.linalg.pinv(J) @ G.T @ nu                          # the joint speeds that give ν
        assert np.isclose(qd @ qd, nu @ E["velocity"] @ nu)
    assert np.allclose(E["force"] @ E["velocity"], np.eye(6))


def test_bad_input_names_the_argument():
    g = models.disk_two_contacts()
    with pytest.raises(ValueError, match="kind"):
        ferrari_canny(g, 2, kind="L2")
    with pytest.raises(ValueError, match="rho"):
        ferrari_canny(g, 2, rho=0)
    with pytest.raises(ValueError, match="mu"):
        ferrari_canny(g, -1)
    q = sp.Symbol("q")
    with pytest.raises(ValueError, match="symbols"):
        singular_values(sp.Matrix([[q, 1], [0, 2], [1, 1], [3, 3]]), exact=False)
    with pytest.raises(TypeError, match="grasp"):
        manipulability(g.G)


def test_exact_singular_values_of_random_small_matrices_match_numpy():
    """Irreducible cubics (casus irreducibilis) come out as exact real roots, algebraic ones fall back to floats
    unless exact=True is asked for — never a complex number and never a wrong value."""
    import numpy as np
    import sympy as sp
    from graspsym.grasping.quality import singular_values
    rng = np.random.default_rng(7)
    for _ in range(8):
        M = sp.Matrix(3, 4, [int(v) for v in rng.integers(-3, 4, 12)])
        if np.linalg.matrix_rank(np.array(M, float)) < 3:
            continue
        ours = [complex(sp.N(v, 30)) for v in singular_values(M)]
        assert all(abs(v.imag) < 1e-25 for v in ours)
        assert np.allclose([v.real for v in ours], np.linalg.svd(np.array(M, float), compute_uv=False), atol=1e-12)
    M = sp.Matrix([[1, sp.sqrt(3), 0, 1], [0, 1, 3, 1], [2, 0, 1, sp.sqrt(3)]])
    assert np.allclose(singular_values(M), np.linalg.svd(np.array(M.evalf(), float), compute_uv=False))
    with pytest.raises(ValueError, match="exact=False"):
        singular_values(M, exact=True)


def test_a_hull_qhull_fails_on_is_built_on_joggled_input_never_turned_into_zero():
    """Three soft fingers, 6 edges, L∞: Qhull's default run raises (coplanar sums); the joggled hull's ε is a
    distance the exact points support: every facet normal n has max_w n·w within 1e-6 of its offset."""
    from scipy.spatial import ConvexHull, QhullError
    from graspsym.grasping import quality
    from graspsym.grasping.quality import epsilon, wrench_space
    g = models.fingers_on_sphere(3, "SF")
    # the edges at rational circle points (the cones' exact edges), whose sums Qhull's default run cannot build;
    # the exact angles 2πk/m happen not to trip it
    rational = lambda cone, m: np.array([[float(x) for x in e] for e in cone.edges(m, "inner")])
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(quality, "_edge_forces", rational)
        hull = wrench_space(g, 1, 1, edges=6, kind="Linf")
    with pytest.raises(QhullError):
        ConvexHull(hull.points)                                     # the case the retry is for
    eps = epsilon(hull)
    assert abs(eps - ferrari_canny(g, 1, 1, edges=6, kind="Linf")) < 1e-3 and eps > 1
    support = (hull.equations[:, :-1] @ hull.points.T).max(axis=1)
    assert abs(support.min() - eps) < 1e-6 and eps <= _support_min(hull.points) + 1e-9


def test_a_hull_qhull_cannot_build_is_a_solver_error(monkeypatch):
    import scipy.spatial
    from scipy.spatial import QhullError
    from graspsym.errors import SolverError

    def refuses(points, qhull_options=None):
        raise QhullError(f"QH6271 qhull topology error (options {qhull_options})")
    monkeypatch.setattr(scipy.spatial, "ConvexHull", refuses)
    with pytest.raises(SolverError, match="joggled") as info:
        ferrari_canny(models.disk_two_contacts(), 2)
    assert "QH6271" in info.value.status


def test_hull_budgets_are_checked_before_any_edge_or_point(monkeypatch):
    """The issue's inputs: 5 fingers, 8 edges, L∞ hand Qhull 9⁵ points (83 s joggled), 8 fingers 9⁸; 10⁴ edges."""
    from graspsym import cones, quality
    from graspsym.errors import BudgetExceeded
    monkeypatch.setattr(quality, "_wrenches", lambda *a: pytest.fail("wrenches computed"))
    monkeypatch.setattr(cones, "circle_points", lambda m: pytest.fail("edges built"))
    for n, needed in ((5, 9 ** 5), (8, 9 ** 8)):
        with pytest.raises(BudgetExceeded, match=f"^edges: .*{needed} points.*4000") as info:
            ferrari_canny(models.fingers_on_sphere(n, "HF"), 1, edges=8, kind="Linf")
        assert (info.value.needed, info.value.limit) == (needed, quality.MAX_HULL_POINTS["Linf", 6])
    g = models.three_finger_sphere("HF")
    with pytest.raises(BudgetExceeded, match="^edges: 10000 edges per cone"):
        ferrari_canny(g, sp.Rational(1, 2), edges=10 ** 4)
    with pytest.raises(BudgetExceeded, match="^edges: 10000 edges per cone"):
        primitive_wrenches(g, sp.Rational(1, 2), edges=10 ** 4)
    with pytest.raises(BudgetExceeded, match=r"^edges: .*300 points \(100 \+ 100 \+ 100 edges\).*256"):
        ferrari_canny(g, sp.Rational(1, 2), edges=100)


def test_isotropy_of_a_zero_matrix_is_zero_and_empty_matrices_are_refused():
    from graspsym.errors import InputError
    assert isotropy(sp.zeros(2, 2)) == 0 and isotropy(sp.zeros(2, 3)) == 0
    assert isotropy(np.zeros((2, 2))) == 0 and isotropy(sp.Matrix([[0.0, 0], [0, 0]])) == 0
    for f in (sigma_min, isotropy, ellipsoid_volume, singular_values):
        with pytest.raises(InputError, match=r"^M: expected a matrix with entries, got shape \(0, 3\)"):
            f(sp.zeros(0, 3))


def test_measures_take_a_float_mu_and_refuse_what_is_not_a_number():
    from graspsym.errors import InputTypeError
    from graspsym.grasping.quality import epsilon
    g = models.disk_two_contacts()
    assert ferrari_canny(g, 2.5) == ferrari_canny(g, sp.Rational(5, 2))      # measured μ: its decimal
    with pytest.raises(TypeError, match=r"^M\[0, 0\]: .*string '1\+1'"):
        singular_values([["1+1", 0], [0, 1]])                              # never parsed
    with pytest.raises(InputTypeError, match="^exact: "):
        singular_values(sp.eye(2), exact="yes")
    for name, kwargs in (("mu", {"mu": float("nan")}), ("mu", {"mu": sp.Symbol("m")}), ("rho", {"rho": float("inf")}),
                         ("rho", {"rho": -1}), ("rho", {"rho": sp.I})):
        with pytest.raises(ValueError, match=f"^{name}: "):
            ferrari_canny(g, **{"mu": 2, **kwargs})
    for name, kwargs in (("mu", {"mu": "2"}), ("rho", {"rho": "1"}), ("edges", {"edges": 8.0}), ("edges", {"edges": True})):
        with pytest.raises(TypeError, match=f"^{name}: "):
            ferrari_canny(g, **{"mu": 2, **kwargs})
    with pytest.raises(InputTypeError, match="^hull: "):
        epsilon("hull")


def test_closed_forms_over_symbols_past_a_cubic_are_refused_before_the_expansion():
    from graspsym.errors import BudgetExceeded
    with pytest.raises(BudgetExceeded, match="^M: .*degree 4.*budget of 3"):
        singular_values(sp.Matrix(4, 4, sp.symbols("a:16")), exact=True)        # a symbolic quartic: no end
    with pytest.raises(BudgetExceeded, match="^M: .*6 x 6 Gram matrix"):
        ellipsoid_volume(models.fingers_on_sphere(3, "HF", symbolic=True).G)
    assert ellipsoid_volume(sp.Matrix([[1], [sp.Symbol("q")], [2]])) == 0      # rank 1 < 3 rows: flat


def test_spatial_edges_lie_at_the_exact_angles_and_graspit_scaling_scales_every_edge():
    """Edges at 2πk/m on the Coulomb cone (Ferrari & Canny's polyhedral approximation): in the contact frame every
    edge's tangential direction is at angle 2πk/m to 1e-15 and its slope is μ; GraspIt!'s unit-normal edges are the
    unit ones times √(1 + μ²), so with hard fingers only the whole L1 and L∞ spaces, and ε, scale by it."""
    from graspsym.grasping.quality import _edge_forces
    from graspsym.grasping.cones import FrictionCone
    from graspsym.kinematics.contacts import ContactModel
    for m in (3, 5, 8, 12):
        E = _edge_forces(FrictionCone(ContactModel.HF, sp.Rational(3, 5)), m)
        angles = np.mod(np.arctan2(E[:, 2], E[:, 1]), 2 * np.pi)
        assert np.allclose(angles, 2 * np.pi * np.arange(m) / m, atol=1e-15, rtol=0)
        assert np.allclose(np.hypot(E[:, 1], E[:, 2]) / E[:, 0], 0.6, atol=1e-15, rtol=0)
    g = models.three_finger_sphere("HF")
    for kind in ("L1", "Linf"):
        unit, normal = (ferrari_canny(g, 0.5, edges=6, kind=kind, edge_scaling=s) for s in ("unit", "normal"))
        assert unit > 0 and abs(normal - np.sqrt(1.25) * unit) < 1e-9
    with pytest.raises(ValueError, match="^edge_scaling: .*'unit'.*'normal'"):
        ferrari_canny(g, 0.5, edge_scaling="GraspIt")


def test_measures_divided_by_the_characteristic_length_do_not_depend_on_the_unit():
    """The same grasp in metres and in millimetres: σ_min and the isotropy of the scaled G, and ε, agree."""
    from graspsym.grasping.quality import characteristic_length, scaled_grasp_matrix

    def grasp(s):
        s = sp.Integer(s)
        pts = [(1, 0), (sp.Rational(-3, 5), sp.Rational(4, 5)), (0, -1)]
        cs = [Contact(sp.Matrix(c) * s, -sp.Matrix(c), "HF") for c in pts]
        return Grasp(Hand([]), cs, p=(s / 10, 0), shape=("circle", (0, 0), s))
    m, mm = grasp(1), grasp(1000)
    assert characteristic_length(mm) == 1000 * characteristic_length(m)
    assert sp.nsimplify(sigma_min(m.G)) != sp.nsimplify(sigma_min(mm.G))          # raw G: the unit shows
    for f in (sigma_min, isotropy):
        assert abs(float(f(scaled_grasp_matrix(m))) - float(f(scaled_grasp_matrix(mm)))) < 1e-12
    assert abs(ferrari_canny(m, 1) - ferrari_canny(mm, 1)) < 1e-12 and ferrari_canny(m, 1) > 0
    with pytest.raises(ValueError, match="^rho: "):
        scaled_grasp_matrix(m, rho=-2)
