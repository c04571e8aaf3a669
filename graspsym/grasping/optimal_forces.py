"""Grasp force optimisation: the contact forces that hold a load with the largest margin, or the least squeeze.

Of all contact forces λ that balance the external wrench (G λ = −w_ext) inside the friction cones, two are
asked for in practice (Kerr & Roth 1986; Buss, Hashimoto & Moore, IEEE T-RA 12(3) 1996; Boyd & Wegbreit,
"Fast computation of optimal contact forces", IEEE T-RO 23(6) 2007):

* ``objective="margin"`` — the largest **margin** t: every contact keeps t units of normal force to spare,
  λ_i − t n̂_i ∈ F_i (a hard finger ‖f_t‖ ≤ μ (f_n − t): its normal force may drop by t before it slips; a
  frictionless one f_n ≥ t), while no contact pushes harder than ``f_max`` (f_n,i ≤ f_max; without such a
  bound a larger squeeze always adds margin).  t < 0 says the load cannot be held inside the cones with
  f_n ≤ f_max: −t is the normal force missing.
* ``objective="squeeze"`` — the least total normal force Σ f_n,i that holds the load with a margin of at
  least ``margin`` (0: anywhere in the closed cones); for a grasp with one internal force this is
  :func:`~graspsym.grasping.friction.squeeze_to_hold`'s least squeeze.

With frictionless and planar contacts the cones are polyhedral and the problem is a linear program over the
field of the data, solved exactly (:func:`graspsym.algebra.lp_optimum.optimum`: a primal and a dual solution
with equal objectives, checked exactly, so the dual vector proves the optimum); ``cones="inner"``
or ``"outer"`` does the same for spatial contacts with the polyhedral cones inside or around the Coulomb ones
(a lower and an upper bound on the round optimum).  Round cones (``cones="exact"`` in space) make it a
second-order cone program: Clarabel solves it in floating point (:mod:`.conic`), and the answer, flagged
``numeric``, is checked — equilibrium residual and cone slacks within the stated tolerance.  ``numeric=True``
solves everything in floats (HiGHS for linear cones), for measured grasps and float μ.

>>> from graspsym import models
>>> r = optimal_forces(models.disk_two_contacts(), (0, -1, 0), 2, objective="squeeze")
>>> r.forces.T, r.total, r.numeric                 # the least grip that lifts a unit load off the disk's side
(Matrix([[41/12, 25/6, 25/12, -25/6]]), 11/2, False)
"""
from __future__ import annotations

import sympy as sp
from sympy.printing.defaults import Printable

from .._checks import ReadOnly, as_expr, as_matrix, describe
from ..algebra import reduce_trig
from ..algebra import is_zero
from ..algebra.entries import has_floats
from ..algebra.lp import LPError
from ..algebra.lp_optimum import optimum
from ..errors import InputError, InternalError
from ..kinematics.contacts import ContactModel
from ..numeric.evaluate import _as_floats
from ..printing.display import latex
from .cones import FrictionCone, check_edges
from .conic import ConeData, solve
from .grasp import Grasp
from .squeeze import _columns_budget, _grasp, _offsets
from .statics import _wrench

__all__ = ["OptimalForces", "optimal_forces"]


class OptimalForces(ReadOnly, Printable):
    """The answer of :func:`optimal_forces`.

    Attributes
    ----------
    feasible : bool — some λ in the cones balances the load (for ``"margin"``: the load is in the range of G)
    forces : Matrix or None — the optimal λ (exact, or floats when ``numeric``)
    margin : the margin t of the optimum (the normal force every contact has to spare)
    total : Σ f_n,i of the optimum
    torques : Matrix or None — τ = Jᵀλ, the joint torques that hold it
    objective, w_ext, f_max, cones : what was asked, with which cones ("exact", "inner polyhedral, 8 edges", ...)
    numeric : bool; solver, status : who solved it and how it ended; tolerance : the residual it was checked to
        (None for the exact LP, whose answer is checked exactly); residual : ‖Gλ + w‖∞ (0 exact)
    certificate : the exact LP's dual vector (optimality) or Farkas vector y (yᵀGλ ≥ 0 over the cones while
        yᵀw_ext > 0: no λ holds the load); the numeric solvers' equilibrium multipliers
    """

    def __init__(self, grasp, w_ext, objective, feasible, forces, margin, cones, f_max, numeric, solver, status,
                 tolerance, residual, certificate):
        if forces is not None and not isinstance(forces, sp.MatrixBase):   # never a string into SymPy's sums
            forces = as_matrix(forces, "forces")
        self.grasp, self.w_ext, self.objective, self.feasible = grasp, w_ext, objective, feasible
        self.forces, self.margin, self.cones, self.f_max = forces, margin, cones, f_max
        self.numeric, self.solver, self.status, self.tolerance = numeric, solver, status, tolerance
        self.residual, self.certificate = residual, certificate
        self.total = None if forces is None else sum((forces[k] for k in _offsets(grasp)), sp.Integer(0))
        self.torques = None if forces is None else \
            (sp.Matrix(_as_floats(grasp.J).T @ _as_floats(forces)) if numeric
             else (grasp.J.T * forces).applyfunc(reduce_trig))
        self._freeze()

    def _sympystr(self, printer) -> str:
        how = f"{self.solver}, {self.status}" + (f", tolerance {self.tolerance:g}" if self.tolerance else "")
        if not self.feasible:
            return f"no contact forces inside the cones ({self.cones}) hold w_ext = {list(self.w_ext)} ({how})"
        what = "largest margin" if self.objective == "margin" else "least squeeze"
        return (f"{what}: λ = {printer.doprint(list(self.forces))}, margin {printer.doprint(self.margin)}, "
                f"Σ f_n = {printer.doprint(self.total)} ({self.cones}; {how})")

    def _latex(self, printer) -> str:
        if not self.feasible:
            return r"\text{no contact forces inside the cones hold } w_\mathrm{ext} = %s" % latex(self.w_ext.T)
        if not self.numeric:
            return (r"\lambda^{\star T} = %s,\quad t^\star = %s,\quad \textstyle\sum_i f_{n,i} = %s"
                    % (latex(self.forces.T), latex(self.margin), latex(self.total)))
        # floats to 4 significant digits, what the solver's tolerance leaves of them; below it, 0
        scale = max([1.0] + [abs(float(x)) for x in self.forces])
        tiny = 100 * (self.tolerance or 0) * scale

        def num(x):
            x = float(x)
            return "0" if abs(x) <= tiny else f"{x:.4g}"
        row = r"\begin{bmatrix} %s \end{bmatrix}" % " & ".join(num(x) for x in self.forces)
        mantissa, exponent = f"{self.tolerance:.0e}".split("e")
        tol = (r"10^{%d}" % int(exponent)) if mantissa == "1" else r"%s \cdot 10^{%d}" % (mantissa, int(exponent))
        return (r"\begin{gathered}\lambda^{\star T} \approx %s \\ t^\star \approx %s,\quad \textstyle\sum_i f_{n,i} "
                r"\approx %s\quad \text{numerical, to } %s\end{gathered}"
                % (row, num(self.margin), num(self.total), tol))      # the solver is in str() and .solver


def optimal_forces(grasp: Grasp, w_ext, mu, objective: str = "margin", f_max=1, margin=0, mu_torsion=None,
                   cones: str = "exact", edges: int = 8, numeric: bool = False, tol: float | None = None):
    """The contact forces that hold ``w_ext`` with the largest margin, or with the least squeeze (module text).

    Parameters
    ----------
    grasp : Grasp — numbers (``grasp.at({...})`` for symbols)
    w_ext : the external wrench at p (3 planar, 6 spatial components); G λ = −w_ext
    mu, mu_torsion : friction coefficients (μ_τ for soft fingers)
    objective : "margin" (largest t with every f_n ≤ ``f_max``) or "squeeze" (least Σ f_n with t ≥ ``margin``)
    cones : "exact" (PwoF and planar cones exact LP, round ones by Clarabel), "inner" or "outer" (polyhedral
        cones of ``edges`` edges inside or around the round ones: exact LP, bounds on the round optimum)
    numeric : solve in floating point (HiGHS, Clarabel) with tolerance ``tol`` (default 1e-8): measured grasps
        and float μ need it
    """
    if objective not in ("margin", "squeeze"):
        raise InputError(f"objective: expected 'margin' or 'squeeze', got {describe(objective)}")
    if cones not in ("exact", "inner", "outer"):
        raise InputError(f"cones: expected 'exact', 'inner' or 'outer', got {describe(cones)}")
    _grasp_numbers(grasp)
    w = _wrench(grasp, w_ext)
    bound = _scalar(f_max if objective == "margin" else margin, "f_max" if objective == "margin" else "margin")
    floats = has_floats(grasp.G) or has_floats(w) or any(isinstance(x, float) for x in (mu, mu_torsion, f_max, margin))
    if floats and not numeric:
        raise InputError("grasp: the data hold floating-point numbers (measured G, w_ext, μ or f_max), and the "
                         "exact program decides with proven signs; pass numeric=True for HiGHS/Clarabel with a "
                         "stated tolerance, or make the numbers exact (sympy.Rational('…'), sympy.nsimplify)")
    round_cones = not grasp.planar and any(c.model is not ContactModel.PwoF for c in grasp.contacts)
    if numeric or (cones == "exact" and round_cones):
        return _numeric(grasp, w, mu, mu_torsion, objective, bound, tol)
    _grasp(grasp)
    cone_list = [FrictionCone.for_contact(c, mu, mu_torsion) for c in grasp.contacts]
    kind = "inner" if cones == "exact" else cones
    check_edges(edges, "edges")
    _columns_budget(cone_list, edges, "edges")
    text = "exact" if not round_cones else f"{kind} polyhedral, {edges} edges"
    return _exact(grasp, w, cone_list, objective, bound, edges, kind, text)


def _grasp_numbers(grasp) -> None:
    if not isinstance(grasp, Grasp):
        from ..errors import InputTypeError
        raise InputTypeError(f"grasp: expected a Grasp, got {describe(grasp)}")
    if grasp.G.free_symbols:
        raise InputError(f"grasp: optimal forces need numbers, and G has the symbols "
                         f"{sorted(map(str, grasp.G.free_symbols))}: substitute values (grasp.at({{...}}))")


def _scalar(value, name: str):
    e = as_expr(value, name)
    if e.free_symbols or not e.is_number or not e.is_real or e < 0:
        raise InputError(f"{name}: expected a number ≥ 0, got {describe(value)}")
    return e


def _exact(grasp, w, cone_list, objective, bound, edges, kind, text) -> OptimalForces:
    """The exact LP: λ_i = E_i c_i + t n̂_i, c ≥ 0; t = t⁺ − t⁻ and f_n,i + u_i = f_max for the margin."""
    G = sp.Matrix(grasp.G)
    d, nc = G.rows, len(grasp.contacts)
    n = G.cols
    cols = []                                                   # edge columns placed in λ
    for k, cone in zip(_offsets(grasp), cone_list):
        for e in cone.edges(edges, kind):
            v = sp.zeros(n, 1)
            v[k:k + len(e), 0] = e
            cols.append(v)
    L = sp.Matrix.hstack(*cols)                                  # len λ x (edges)
    N = sp.zeros(n, 1)
    for k in _offsets(grasp):
        N[k] = 1                                                 # Σ n̂_i placed in λ
    Nn = sp.Matrix([[1 if j == k else 0 for j in range(n)] for k in _offsets(grasp)])   # rows picking f_n,i
    GL = (G * L).applyfunc(reduce_trig)
    GN = (G * N).applyfunc(reduce_trig)
    ne = L.cols
    if objective == "margin":
        A = sp.Matrix.hstack(GL, GN, -GN, sp.zeros(d, nc)).col_join(
            sp.Matrix.hstack(Nn * L, sp.ones(nc, 1), -sp.ones(nc, 1), sp.eye(nc)))
        b = list(-w) + [bound] * nc
        cost = [0] * ne + [-1, 1] + [0] * nc
    else:
        A = GL
        b = list(-w - bound * GN)
        cost = list(sp.ones(1, nc) * Nn * L)
    try:
        r = optimum(A, b, cost)
    except LPError as exc:
        raise InputError(f"grasp: {exc}") from exc
    if r.status == "infeasible":
        return OptimalForces(grasp, w, objective, False, None, None, text, bound, False, "exact LP", "infeasible",
                             None, None, sp.Matrix(r.farkas[:d]))
    x, y = r.x, r.y
    c = sp.Matrix(x[:ne])
    t = x[ne] - x[ne + 1] if objective == "margin" else bound
    lam = (L * c + t * N).applyfunc(lambda e: sp.radsimp(reduce_trig(e)))
    if not all(is_zero(e) for e in G * lam + w):
        raise InternalError("the exact optimum does not balance the load")
    return OptimalForces(grasp, w, objective, True, lam, sp.radsimp(t), text, bound, False, "exact LP", r.how, None,
                         sp.Integer(0), sp.Matrix(y))


def _cone_data(grasp, mu, mu_torsion) -> list:
    out = []
    for c in grasp.contacts:
        if c.model is ContactModel.PwoF:
            out.append(ConeData("pwof", c.l))
            continue
        m = _float(mu, "mu")
        if c.model is ContactModel.HF:
            out.append(ConeData("planar" if c.planar else "hf", c.l, m))
        else:
            if mu_torsion is None:
                raise InputError("mu_torsion: a soft finger needs the torsional coefficient μ_τ, got None")
            out.append(ConeData("sf", c.l, m, _float(mu_torsion, "mu_torsion")))
    return out


def _float(value, name: str) -> float:
    e = as_expr(value, name)
    if e.free_symbols or not e.is_number or not e.is_real or float(e) < 0:
        raise InputError(f"{name}: expected a friction coefficient ≥ 0 (a number), got {describe(value)}")
    return float(e)


def _numeric(grasp, w, mu, mu_torsion, objective, bound, tol) -> OptimalForces:
    from .measured import _tol
    tol = _tol(tol)
    G, wf = _as_floats(grasp.G), _as_floats(w).ravel()
    cones = _cone_data(grasp, mu, mu_torsion)
    if objective == "margin":
        sol = solve(G, wf, cones, "margin", f_max=float(bound), tol=tol)
    else:
        sol = solve(G, wf, cones, "squeeze", t0=float(bound), tol=tol)
    text = "exact" if all(c.linear for c in cones) else "round (second-order cone program)"
    if sol.status != "optimal":
        return OptimalForces(grasp, w, objective, False, None, None, text, bound, True, sol.solver,
                             sol.solver_status, tol, None, None)
    t = sol.t if objective == "margin" else bound
    return OptimalForces(grasp, w, objective, True, sp.Matrix(sol.lam), t, text, bound, True, sol.solver,
                         sol.solver_status, tol, sol.residual, sp.Matrix(sol.dual))

