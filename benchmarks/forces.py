"""Optimal contact forces and measured closure against the solvers alone, side by side in one run.

    python benchmarks/forces.py [--json FILE] [--repeat N]

  exact LP — ``optimal_forces`` on polyhedral or planar cones (the exact program over the data's field, its
      optimum proven by a dual vector) against SciPy's ``linprog`` (HiGHS) on the same program written here
      in floats: time, and how far the two optima t* are apart
  round cones — ``optimal_forces`` with Coulomb cones (Clarabel, then the equilibrium residual and every cone
      slack checked) against Clarabel alone on a second-order cone program written here: time and |Δt*|; ours
      also on the same contacts given as floats (no exact G to convert: the measured-grasp case)
  measured closure — ``frictional_form_closure(..., numeric=True)`` (HiGHS, margin and certificate checked)
      against ``linprog`` alone on the squeeze feasibility problem of the same edges

Each time is the fastest of ``--repeat`` runs in one warm process.
"""
from __future__ import annotations

import argparse
import math

import numpy as np
import scipy.sparse as sparse
import sympy as sp
from scipy.optimize import linprog

from _timing import fastest, report
from graspsym import Contact, Grasp, Hand, models
from graspsym.grasping.closure import frictional_form_closure
from graspsym.grasping.cones import FrictionCone
from graspsym.grasping.optimal_forces import optimal_forces
from graspsym.grasping.squeeze import _edge_columns, _offsets


half = sp.Rational(1, 2)


def _edge_data(g, mu, edges):
    """G and the inner edges L (columns placed in λ) in floats: the direct route's input, built before timing."""
    cones = [FrictionCone.for_contact(c, mu) for c in g.contacts]
    L = sp.Matrix.hstack(*[v for _, v in _edge_columns(g, cones, edges, "inner")])
    return np.array(g.G.evalf(), float), np.array(L.evalf(), float)


def _edge_lp(g, G, L, w, f_max):
    """max t: G λ = −w, λ = Σ c_e e + t Σ n̂, c ≥ 0, f_n,i ≤ f_max — on the inner edges, in floats (HiGHS)."""
    n = G.shape[1]
    N = np.zeros(n)
    N[_offsets(g)] = 1
    P = np.eye(n)[_offsets(g)]
    ne = L.shape[1]
    A_eq = np.hstack([G @ L, (G @ N)[:, None]])
    A_ub = np.hstack([P @ L, np.ones((len(g.contacts), 1))])
    cost = np.zeros(ne + 1)
    cost[-1] = -1
    res = linprog(cost, A_ub=A_ub, b_ub=np.full(len(g.contacts), float(f_max)), A_eq=A_eq, b_eq=-np.asarray(w, float),
                  bounds=[(0, None)] * ne + [(None, None)], method="highs")
    return res.x[-1]


def _clarabel_margin(g, G, w, mu, f_max):
    """max t: G λ = −w, μ(f_n − t) ≥ ‖f_t‖, f_n ≤ f_max — Clarabel alone (hard fingers in space; G floats)."""
    import clarabel
    d, n = G.shape
    rows, b, cones = [np.hstack([G, np.zeros((d, 1))])], [-np.asarray(w, float)], [clarabel.ZeroConeT(d)]
    ks = _offsets(g)
    cap = np.zeros((len(ks), n + 1))
    for i, k in enumerate(ks):
        cap[i, k] = 1
    rows.append(cap)
    b.append(np.full(len(ks), float(f_max)))
    cones.append(clarabel.NonnegativeConeT(len(ks)))
    for k in ks:                                          # s = (μ(f_n − t), f_t1, f_t2) = −A x ∈ SOC
        A = np.zeros((3, n + 1))
        A[0, k], A[0, n], A[1, k + 1], A[2, k + 2] = -mu, mu, -1, -1
        rows.append(A)
        b.append(np.zeros(3))
        cones.append(clarabel.SecondOrderConeT(3))
    q = np.zeros(n + 1)
    q[-1] = -1
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    sol = clarabel.DefaultSolver(sparse.csc_matrix((n + 1, n + 1)), q, sparse.csc_matrix(np.vstack(rows)),
                                 np.hstack(b), cones, settings).solve()
    return sol.x[-1]


def _linprog_squeeze(G, L):
    """Is there c ≥ 1 with G L c = 0 (L the inner edges)? linprog alone, floats."""
    W = G @ L
    res = linprog(np.zeros(W.shape[1]), A_eq=W, b_eq=np.zeros(W.shape[0]), bounds=[(1, None)] * W.shape[1],
                  method="highs")
    return res.status == 0


def _tilted_floats():
    """Three hard fingers at 120° on the unit sphere's equator band, normals tilted 36.87° (tan = 3/4), floats."""
    cs = []
    for k in range(3):
        a = 2 * math.pi * k / 3
        c = (math.cos(a) * 0.8, math.sin(a) * 0.8, -0.6)
        cs.append(Contact(c, tuple(-x for x in c), "HF"))
    return Grasp(Hand([]), cs, p=(0.0, 0.0, 0.0))


def _as_measured(g):
    """The same contacts as floats on a hand without joints (a measured grasp: no exact entries to convert)."""
    fl = [Contact(tuple(float(x) for x in c.c), tuple(float(x) for x in c.n), c.model.name) for c in g.contacts]
    return Grasp(Hand([]), fl, p=tuple(float(x) for x in g.p))


def lp_cases(repeat):
    rows = []
    load = (0, 0, -1, 0, 0, 0)
    for name, g, w, mu, edges, f_max in (
            ("disk pair, planar, μ = 2", models.disk_two_contacts(), (0, -1, sp.Rational(1, 3)), 2, 8, 4),
            ("3 fingers on a sphere, μ = 1/2, 8 inner edges", models.three_finger_sphere("HF"), load, half, 8, 1),
            ("basketball, μ = 2, 16 inner edges", models.basketball_palming(), load, 2, 16, 4)):
        G, L = _edge_data(g, mu, edges)
        r, t_ours = fastest(lambda: optimal_forces(g, w, mu, f_max=f_max, cones="inner", edges=edges), repeat)
        ref, t_direct = fastest(lambda: _edge_lp(g, G, L, [float(x) for x in w], f_max), repeat)
        rows.append({"case": name, "ours s": t_ours, "HiGHS s": t_direct, "ratio": t_ours / t_direct,
                     "t* ours": float(r.margin), "|Δt*|": abs(float(r.margin) - ref)})
    return rows


def round_cases(repeat):
    rows = []
    load = (0, 0, -1, 0, 0, 0)
    for name, g, mu, f_max in (("3 fingers on a sphere, μ = 1/2", models.three_finger_sphere("HF"), 0.5, 1),
                               ("basketball, μ = 2", models.basketball_palming(), 2.0, 4),
                               ("5 fingers on a sphere, μ = 1/2", models.fingers_on_sphere(5, "HF"), 0.5, 1)):
        G = np.array(g.G.evalf(), float)
        r, t_ours = fastest(lambda: optimal_forces(g, load, mu, f_max=f_max, numeric=True), repeat)
        ref, t_direct = fastest(lambda: _clarabel_margin(g, G, load, mu, f_max), repeat)
        fl = _as_measured(g)
        _, t_float = fastest(lambda: optimal_forces(fl, load, mu, f_max=f_max, numeric=True), repeat)
        rows.append({"case": name, "ours s": t_ours, "ours, float grasp s": t_float, "Clarabel s": t_direct,
                     "ratio": t_ours / t_direct, "ratio, float grasp": t_float / t_direct,
                     "t* ours": float(r.margin), "|Δt*|": abs(float(r.margin) - ref), "residual": r.residual})
    return rows


def measured_cases(repeat):
    rows = []
    for name, g, mu in (("disk pair at (0.6, 0.8), μ = 0.6", Grasp(Hand([]), [Contact((-1, 0), (1, 0), "HF"),
                         Contact((0.6, 0.8), (-0.6, -0.8), "HF")], p=(0, 0)), 0.6),
                        ("tilted three (floats), μ = 0.8", _tilted_floats(), 0.8)):
        G, L = _edge_data(g, sp.Rational(str(mu)), 8)
        r, t_ours = fastest(lambda: frictional_form_closure(g, mu, numeric=True).holds, repeat)
        ref, t_direct = fastest(lambda: _linprog_squeeze(G, L), repeat)
        rows.append({"case": name, "ours s": t_ours, "linprog s": t_direct, "ratio": t_ours / t_direct,
                     "ours": r, "linprog": ref})
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", default=None)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    import clarabel  # noqa: F401  (imported before timing)
    optimal_forces(models.disk_two_contacts(), (0, -1, 0), 2)     # warm caches
    out = {"exact LP": lp_cases(args.repeat), "round cones": round_cases(args.repeat),
           "measured closure": measured_cases(args.repeat)}
    report(out, args.json, ".3g")


if __name__ == "__main__":
    main()
