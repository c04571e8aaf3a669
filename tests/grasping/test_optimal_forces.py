"""Grasp force optimisation (Boyd & Wegbreit 2007; Buss, Hashimoto & Moore 1996): optima checked against independent
solutions — SciPy's linprog on a formulation written here, the closed-form least squeeze, polyhedral bounds around the
round optimum, a sampled lower bound — and every optimum in equilibrium and inside its cones."""
import numpy as np
import pytest
import sympy as sp

from graspsym import models
from graspsym.errors import InputError, SolverError
from graspsym.grasping.cones import FrictionCone
from graspsym.grasping.friction import friction_threshold, squeeze_to_hold
from graspsym.grasping.optimal_forces import optimal_forces
from graspsym.grasping.statics import equilibrium

half = sp.Rational(1, 2)


def _planar_linprog(g, w, mu, objective, bound):
    """The same programs written directly in λ and t with |f_t| ≤ μ(f_n − t), solved by HiGHS: an independent route."""
    from scipy.optimize import linprog
    G = np.array(g.G, float)
    n = G.shape[1]
    rows, rhs = [], []
    for k in range(0, n, 2):
        for s in (1, -1):                                     # s f_t − μ f_n + μ t ≤ 0
            r = np.zeros(n + 1)
            r[k], r[k + 1], r[n] = -mu, s, mu
            rows.append(r)
            rhs.append(0.0)
        if objective == "margin":
            r = np.zeros(n + 1)
            r[k] = 1
            rows.append(r)
            rhs.append(bound)
    A_eq = np.hstack([G, np.zeros((3, 1))])
    b_eq = -np.array(w, float)
    if objective == "squeeze":
        A_eq = np.vstack([A_eq, np.eye(n + 1)[n]])
        b_eq = np.append(b_eq, bound)
        cost = np.array([1.0 if k % 2 == 0 else 0.0 for k in range(n)] + [0.0])
    else:
        cost = np.eye(n + 1)[n] * -1
    return linprog(cost, A_ub=np.array(rows), b_ub=rhs, A_eq=A_eq, b_eq=b_eq, bounds=[(None, None)] * (n + 1),
                   method="highs")


def _in_cones(g, lam, mu, margin=0):
    k = 0
    for c in g.contacts:
        part = list(lam[k:k + c.l])
        part[0] -= margin
        assert FrictionCone.for_contact(c, mu).contains(part)
        k += c.l


@pytest.mark.parametrize("objective, bound", [("squeeze", 0), ("squeeze", sp.Rational(1, 4)), ("margin", 3)])
def test_exact_planar_optimum_matches_an_independent_linprog(objective, bound):
    g, w, mu = models.disk_two_contacts(), (0, -1, sp.Rational(1, 3)), 2
    r = optimal_forces(g, w, mu, objective=objective, f_max=bound, margin=bound)
    ref = _planar_linprog(g, [0, -1, 1 / 3], 2.0, objective, float(bound))
    assert r.feasible and not r.numeric and ref.status == 0
    value = r.total if objective == "squeeze" else r.margin
    assert abs(float(value) - (ref.fun if objective == "squeeze" else -ref.fun)) < 1e-9
    assert g.G * r.forces + sp.Matrix(w) == sp.zeros(3, 1)                   # exactly in equilibrium
    _in_cones(g, r.forces, mu, r.margin)                                     # exactly inside, with its margin
    assert r.torques == g.J.T * r.forces


def test_least_squeeze_of_the_basketball_is_the_closed_form_of_squeeze_to_hold():
    """dim N(G) = 1: λ = λ_p + s d with every d_n > 0, so the least Σ f_n is at the least s (lecture 7's formula)."""
    bb, w, mu = models.basketball_palming(), (0, 0, -1, 0, 0, 0), 2
    s = squeeze_to_hold(bb, w, mu)
    lam = equilibrium(bb, w).particular + s * friction_threshold(bb).internal
    closed = sp.radsimp(lam[0] + lam[3])
    exact = optimal_forces(bb, w, mu, objective="squeeze", cones="inner", edges=8)   # the optimum lies in the xz plane
    assert sp.radsimp(exact.total - closed) == 0 and exact.total == 7 + 4 * sp.sqrt(3)
    socp = optimal_forces(bb, w, mu, objective="squeeze")                         # round cones: Clarabel
    assert socp.numeric and socp.solver == "Clarabel" and abs(float(socp.total) - float(closed)) < 1e-6
    assert socp.residual <= 1e-6


def test_the_round_optimum_lies_between_the_inner_and_outer_polyhedral_optima():
    g, w, mu = models.three_finger_sphere("HF"), (sp.Rational(1, 2), 0, -1, 0, 0, 0), half
    inner = optimal_forces(g, w, mu, f_max=3, cones="inner", edges=8)
    outer = optimal_forces(g, w, mu, f_max=3, cones="outer", edges=8)
    round_ = optimal_forces(g, w, mu, f_max=3)
    assert float(inner.margin) - 1e-7 <= round_.margin <= float(outer.margin) + 1e-7
    assert inner.margin < outer.margin                                        # the polygons differ here
    lam = np.array(round_.forces, float).ravel()
    assert np.abs(np.array(g.G, float) @ lam + np.array(w, float)).max() < 1e-6
    for k in range(0, 9, 3):                                                  # inside each round cone, margin kept
        assert np.hypot(lam[k + 1], lam[k + 2]) <= 0.5 * (lam[k] - round_.margin) + 1e-6 and lam[k] <= 3 + 1e-7


def test_no_sampled_force_beats_the_optimal_margin():
    """A brute-force lower bound: λ = λ_p + y d over a grid of squeezes y; the best sampled margin approaches it."""
    g, w, mu, fmax = models.two_finger_disk("HF"), (0, -1, 0), 1, 2
    r = optimal_forces(g, w, mu, f_max=fmax)
    eq = equilibrium(g, w)
    d = np.array(eq.internal.basis[0], float).ravel()
    lp = np.array(eq.particular, float).ravel()
    best = -np.inf
    for y in np.linspace(-5, 5, 20001):
        lam = lp + y * d
        if max(lam[0], lam[2]) > fmax:
            continue
        best = max(best, min(lam[0] - abs(lam[1]) / mu, lam[2] - abs(lam[3]) / mu))
    assert best <= float(r.margin) + 1e-12 and float(r.margin) - best < 1e-3


def test_too_little_friction_is_infeasible_with_a_farkas_certificate():
    g, w = models.disk_two_contacts(), (1, 0, 0)                  # a push along +x the left contact cannot take
    r = optimal_forces(g, w, sp.Rational(1, 10), objective="squeeze")
    assert not r.feasible and r.forces is None
    y = r.certificate
    for c, k in zip(g.contacts, (0, 2)):                           # yᵀ G λ ≥ 0 on every cone edge, yᵀ(−w) < 0
        for e in FrictionCone.for_contact(c, sp.Rational(1, 10)).edges():
            assert (y.T * g.G[:, k:k + 2] * e)[0] >= 0
    assert (y.T * -sp.Matrix(w))[0] < 0


def test_floats_are_refused_in_exact_mode_and_solved_with_numeric():
    g = models.disk_two_contacts()
    with pytest.raises(InputError, match="numeric=True"):
        optimal_forces(g, (0, -1, 0), 2.0)
    r = optimal_forces(g, (0, -1.0, 0), 2.0, objective="squeeze", numeric=True)
    assert r.numeric and r.solver == "HiGHS" and abs(float(r.total) - 5.5) < 1e-7 and r.tolerance == 1e-8


def test_a_solver_that_stops_early_is_a_solver_error(monkeypatch):
    import clarabel
    real = clarabel.DefaultSettings

    def one_step():
        s = real()
        s.max_iter = 1
        return s
    monkeypatch.setattr(clarabel, "DefaultSettings", one_step)
    with pytest.raises(SolverError, match="Clarabel did not solve") as info:
        optimal_forces(models.three_finger_sphere("HF"), (0, 0, -1, 0, 0, 0), half)
    assert "MaxIterations" in info.value.status


def test_bad_input_names_the_argument():
    g = models.disk_two_contacts()
    with pytest.raises(InputError, match="^objective: "):
        optimal_forces(g, (0, -1, 0), 2, objective="best")
    with pytest.raises(InputError, match="^cones: "):
        optimal_forces(g, (0, -1, 0), 2, cones="round")
    with pytest.raises(InputError, match="^f_max: "):
        optimal_forces(g, (0, -1, 0), 2, f_max=-1)
    with pytest.raises(InputError, match="^w_ext: "):
        optimal_forces(g, (0, -1), 2)


def test_a_numeric_optimum_carries_float_torques_and_shows_rounded_numbers():
    """τ = Jᵀλ of a round-cone optimum is floats (J's √3 evaluated), equal to numpy's Jᵀλ; the typeset answer shows
    4 significant digits and the tolerance, never 15-digit floats or solver noise (1e-17) as entries."""
    g = models.three_finger_sphere("HF")
    r = optimal_forces(g, (0, 0, -1, 0, 0, 1), half)
    tau = np.array(r.torques, float).ravel()
    assert all(isinstance(x, sp.Float) for x in r.torques)
    assert np.allclose(tau, np.array(g.J.evalf(), float).T @ np.array(r.forces, float).ravel())
    text = r._repr_latex_()
    assert "0.3333" in text and "0.33333" not in text and "e-17" not in text and "10^{-8}" in text and "numerical" in text
    assert "Clarabel" not in text and "Clarabel" in str(r)             # the page states a fact, str() the solver
