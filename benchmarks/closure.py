"""Closure, ε and thresholds against the obvious direct routes, side by side in one run.

    python benchmarks/closure.py [--json FILE]

  form/force closure — graspsym's exact simplex with certificates (``form_closure``,
      ``frictional_form_closure``) against SymPy's ``linprog`` on the same wrench matrix W
      (feasibility of W λ = 0, λ ≥ 1): time and whether the answers agree
  ε (Ferrari–Canny L1) — the Qhull hull (``quality.ferrari_canny``) against the support
      function sampled in 20,000 random directions with numpy (which bounds ε from above)
  threshold μ* — ``friction_threshold`` (graspsym's verified nullspace and the ratio
      ‖d_t‖/d_n) against SymPy's ``G.nullspace(simplify=True)`` and ``simplify`` of the ratios
"""
from __future__ import annotations

import argparse

import numpy as np
import sympy as sp
from sympy.solvers.simplex import InfeasibleLPError, linprog

from _timing import fastest, report
from graspsym import models
from graspsym.algebra import reduce_trig
from graspsym.grasping.closure import form_closure, frictional_form_closure
from graspsym.grasping.cones import FrictionCone
from graspsym.grasping.friction import friction_threshold
from graspsym.grasping.quality import ferrari_canny, primitive_wrenches
from graspsym.grasping.squeeze import _edge_columns, _offsets


def _sympy_closure(W: sp.Matrix):
    """The direct route: is there λ ≥ 1 with W λ = 0 (and W of full row rank)?"""
    if W.rank() < W.rows:
        return False
    ones = sp.ones(W.cols, 1)
    try:
        linprog(sp.zeros(1, W.cols), sp.zeros(1, W.cols), sp.Matrix([0]), W, -W * ones)
        return True
    except InfeasibleLPError:
        return False
    except TypeError:                    # linprog takes rationals and floats only
        return "refused (algebraic data)"


def _wrench_matrix(g, mu=None, edges=8):
    if mu is None:
        n = sum(c.l for c in g.contacts)
        cols = [sp.eye(n)[:, k] for k in _offsets(g)]
    else:
        cones = [FrictionCone.for_contact(c, mu) for c in g.contacts]
        cols = [v for _, v in _edge_columns(g, cones, edges, "inner")]
    return (g.G * sp.Matrix.hstack(*cols)).applyfunc(reduce_trig)


def closure_cases():
    rows = []
    cases = [("cube, 7 frictionless (form)", models.cube_seven_contacts(), None),
             ("palm + 2 fingers, 5 PwoF (form)", models.palm_two_fingers(5), None),
             ("disk pair, μ = 3/2 (force, exact cones)", models.disk_two_contacts(), sp.Rational(3, 2)),
             ("3 fingers on a sphere, μ = 1/2 (force, 8 edges)", models.three_finger_sphere("HF"), sp.Rational(1, 2))]
    for name, g, mu in cases:
        ours, t_ours = fastest(lambda: (form_closure(g) if mu is None else frictional_form_closure(g, mu, edges=8)).holds)
        W = _wrench_matrix(g, mu)
        direct, t_direct = fastest(lambda: _sympy_closure(W))
        rows.append({"case": name, "ours s": t_ours, "direct s": t_direct, "ours": ours, "direct": direct,
                     "agree": ours == direct if isinstance(direct, bool) else "n/a", "W": f"{W.rows}x{W.cols}"})
    return rows


def epsilon_cases():
    rows = []
    for name, g, mu in (("disk pair, μ = 2", models.disk_two_contacts(), 2),
                        ("3 fingers on a sphere, μ = 1/2", models.three_finger_sphere("HF"), sp.Rational(1, 2))):
        eps, t_ours = fastest(lambda: ferrari_canny(g, mu))

        def sampled():
            pts = np.array([w for ws in primitive_wrenches(g, mu) for w in ws])
            U = np.random.default_rng(0).normal(size=(20000, pts.shape[1]))
            U /= np.linalg.norm(U, axis=1)[:, None]
            return max(0.0, (U @ pts.T).max(axis=1).min())
        est, t_direct = fastest(sampled)
        rows.append({"case": name, "ours s": t_ours, "direct s": t_direct, "ε hull": eps, "ε sampled (≥ ε)": est})
    return rows


def threshold_cases():
    rows = []
    for name, g in (("basketball, 2 HF", models.basketball_palming()), ("disk pair", models.disk_two_contacts())):
        ours, t_ours = fastest(lambda: friction_threshold(g).mu)

        def direct():
            d = g.G.nullspace(simplify=True)[0]
            ratios = []
            for c, k in zip(g.contacts, _offsets(g)):
                tang = sum(d[k + j] ** 2 for j in range(1, c.l))
                ratios.append(sp.simplify(sp.sqrt(tang) / sp.Abs(d[k])))
            return sp.simplify(sp.Max(*ratios))
        ref, t_direct = fastest(direct)
        rows.append({"case": name, "ours s": t_ours, "direct s": t_direct, "μ* ours": str(ours), "μ* direct": str(ref),
                     "agree": sp.simplify(ours - ref) == 0})
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    import scipy.spatial  # noqa: F401  (imported once before timing, not inside the first ε)
    form_closure(models.square_four_contacts())                      # warm both routes' caches
    _sympy_closure(_wrench_matrix(models.square_four_contacts()))
    out = {"closure": closure_cases(), "epsilon": epsilon_cases(), "threshold": threshold_cases()}
    report(out, args.json, ".4f")


if __name__ == "__main__":
    main()
