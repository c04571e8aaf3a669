"""Physical reading of a grasp: motions, internal forces, classes, singular configurations.

``analyze(grasp)`` computes, exactly and in closed form,

* N(A), A = [J −G^T]: every (q̇, ν) that keeps all contacts; split into hand
  motions with the object still (N(J) × 0), object motions with the hand
  locked (0 × N(G^T)) and coupled motions;
* N(G): internal forces; N(J^T): contact loads carried by the structure;
* the grasp classes of ``CONVENTIONS.md`` (redundant, indeterminate, graspable,
  defective, hyperstatic) with the reason for each.

Speed comes from structure, not from ``simplify``: each contact's rows are
rotated back to {N} (which leaves N(A) unchanged and removes the contact frame
from hard-finger rows), and A is eliminated finger by finger
(:func:`graspsym.linalg.nullspace` with ``blocks``).

>>> from graspsym import models
>>> a = analyze(models.fingers_on_sphere(2, "HF"))
>>> a.rank_G, a.dim["N(G)"], a.dim["N(G^T)"], a.classes
(5, 1, 1, ['indeterminate', 'graspable'])
"""
from __future__ import annotations

import sympy as sp
from sympy.printing.defaults import Printable

from .grasp import Grasp
from .linalg import Nullspace, nullspace, rank

__all__ = ["world_constraints", "analyze", "GraspAnalysis", "singular_set", "SingularCondition",
           "mobility_analysis", "MobilityAnalysis"]


def world_constraints(grasp: Grasp):
    """(A_w, blocks): A with each contact's rows rotated back to {N}, and finger blocks.

    A_w = Q A with Q = blkdiag(Q_i) orthogonal, so N(A_w) = N(A).  For HF the
    rows become [world translational velocity]; for SF the rotational row n̂^T ω
    stays; PwoF rows are unchanged.  ``blocks`` pairs each finger's contact rows
    with its joint columns (palm contacts have none).
    """
    Qs = []
    for c in grasp.contacts:
        if grasp.planar:
            Qs.append(c.R[:2, :2] if c.model.name == "HF" else sp.eye(1))
        elif c.model.name == "PwoF":
            Qs.append(sp.eye(1))
        else:
            Qs.append(sp.diag(c.R, *([1] if c.model.name == "SF" else [])))
    A_w = sp.diag(*Qs) * grasp.A
    return A_w, _finger_blocks(grasp)


def _finger_blocks(grasp: Grasp):
    hand = grasp.hand
    rows_of = {k: [] for k in range(len(hand.fingers))}
    r = 0
    for c in grasp.contacts:
        idx = list(range(r, r + c.l))
        if c.on != "palm":
            rows_of[hand.finger_index(c.on[0])] += idx
        r += c.l
    blocks = []
    for k, f in enumerate(hand.fingers):
        off = hand.offset(k)
        blocks.append((rows_of[k], list(range(off, off + f.n))))
    palm_rows = [i for i in range(r) if not any(i in b[0] for b in blocks)]
    if palm_rows:
        blocks.append((palm_rows, []))
    return blocks


class GraspAnalysis(Printable):
    """Ranks, nullspaces and classes of a grasp (see :func:`analyze`).

    Attributes: ``rank_G``, ``rank_J``, ``rank_A``; ``N_A``, ``N_J``, ``N_GT``,
    ``N_G``, ``N_JT`` (:class:`Nullspace`); ``dim`` (dict of their dimensions);
    ``coupled`` (dim N(A) − dim N(J) − dim N(G^T)); ``classes``; ``reasons``.
    """

    def __init__(self, grasp: Grasp, trials: int = 3):
        self.grasp = grasp
        A_w, blocks = world_constraints(grasp)
        self.N_A = nullspace(A_w, trials, blocks=blocks)
        nq, nn = grasp.nq, grasp.n_nu
        # J is block-diagonal by finger (rows: that finger's contacts, columns: its joints)
        fingers = [(rows, cols) for rows, cols in blocks if cols]
        self.N_J = _null_or_empty(grasp.J, nq, trials, fingers)
        self.N_GT = nullspace(grasp.G.T, trials)
        self.N_G = nullspace(grasp.G, trials)
        self.N_JT = _null_or_empty(grasp.J.T, grasp.J.rows, trials, [(cols, rows) for rows, cols in fingers])
        self.rank_A = self.N_A.rank
        self.rank_G = self.N_G.rank
        self.rank_J = self.N_J.rank
        self.dim = {"N(A)": self.N_A.nullity, "N(J)": self.N_J.nullity, "N(G^T)": self.N_GT.nullity,
                    "N(G)": self.N_G.nullity, "N(J^T)": self.N_JT.nullity}
        self.coupled = self.dim["N(A)"] - self.dim["N(J)"] - self.dim["N(G^T)"]
        self.hyperstatic = self._hyperstatic_dim(trials)
        self.classes, self.reasons = self._classify()

    def _hyperstatic_dim(self, trials) -> int:
        """dim N(G) ∩ N(J^T) = dim N([G; J^T])."""
        if not self.dim["N(G)"] or not self.dim["N(J^T)"]:
            return 0
        stacked = self.grasp.G.col_join(self.grasp.J.T) if self.grasp.J.cols else self.grasp.G
        return stacked.cols - rank(stacked, trials)

    #: bases longer than this (characters of LaTeX) are summarised in the display, not printed
    DISPLAY_CHARS = 4000

    #: (class, subspace dimension key, what a non-zero subspace means), in CONVENTIONS.md's order
    _CLASSES = (
        ("redundant", "N(J)", "joint motions that move no constrained contact component (the hand moves, the object stays)"),
        ("indeterminate", "N(G^T)", "object twists the locked hand allows; wrenches along them cannot be resisted"),
        ("graspable", "N(G)", "internal forces, contact loads with no net wrench on the object"),
        ("defective", "N(J^T)", "contact loads the hand's structure carries with no joint torque"),
        ("hyperstatic", "N(G) ∩ N(J^T)", "internal forces the joints can neither create nor change"),
    )

    def _classify(self):
        dims = dict(self.dim, **{"N(G) ∩ N(J^T)": self.hyperstatic})
        classes, reasons = [], {}
        for name, key, meaning in self._CLASSES:
            if dims[key]:
                classes.append(name)
                reasons[name] = f"{key} has dimension {dims[key]}: {meaning}"
        return classes, reasons

    # -- reading the motions ----------------------------------------------------
    def motions(self) -> list:
        """N(A) basis split as (q̇, ν) pairs with a label: 'hand only', 'object only' or 'coupled'."""
        nq = self.grasp.nq
        out = []
        for v in self.N_A.basis:
            qd, nu = v[:nq, :], v[nq:, :]
            if all(e == 0 for e in nu):
                kind = "hand only (object still)"
            elif all(e == 0 for e in qd):
                kind = "object only (hand locked)"
            else:
                kind = "coupled (hand drives object)"
            out.append((kind, qd, nu))
        return out

    def summary(self) -> str:
        g = self.grasp
        lines = [f"rank G = {self.rank_G}, rank J = {self.rank_J}, rank [J −G^T] = {self.rank_A}",
                 f"mobility dim N([J −G^T]) = {self.dim['N(A)']} = {self.dim['N(J)']} (hand only) + "
                 f"{self.dim['N(G^T)']} (object only) + {self.coupled} (coupled)",
                 f"internal forces dim N(G) = {self.dim['N(G)']}; structural loads dim N(J^T) = {self.dim['N(J^T)']}",
                 "classes: " + (", ".join(self.classes) if self.classes else "none (neither redundant, indeterminate, graspable nor defective)")]
        lines += [f"  {c}: {r}" for c, r in self.reasons.items()]
        return "\n".join(lines)

    def _sympystr(self, printer) -> str:
        return self.summary()

    def _latex(self, printer) -> str:
        g = self.grasp
        parts = [r"\operatorname{rank} G = %d,\ \operatorname{rank} J = %d,\ \operatorname{rank}\,[J\ -G^T] = %d"
                 % (self.rank_G, self.rank_J, self.rank_A)]
        parts.append(r"\dim N([J\ -G^T]) = %d = \underbrace{%d}_{N(J)\times 0} + \underbrace{%d}_{0\times N(G^T)} + \underbrace{%d}_{\text{coupled}}"
                     % (self.dim["N(A)"], self.dim["N(J)"], self.dim["N(G^T)"], self.coupled))
        for name, ns, sym in (("internal forces", self.N_G, r"N(G)"), ("object motions, hand locked", self.N_GT, r"N(G^T)"),
                              ("hand motions, object still", self.N_J, r"N(J)")):
            if ns.basis:
                vecs = r",\ ".join(printer.doprint(v) for v in ns.basis)
                if len(vecs) > self.DISPLAY_CHARS:      # unreadable in a notebook or a handout
                    vecs = (r"\text{%d vectors, %d characters of LaTeX: see }\texttt{.%s.basis}"
                            % (len(ns.basis), len(vecs), {"N(G)": r"N\_G", "N(G^T)": r"N\_GT", "N(J)": r"N\_J"}[sym]))
                parts.append(r"%s\ (\text{%s}) = \operatorname{span}\left\{%s\right\}" % (sym, name, vecs))
        parts.append(r"\text{classes: %s}" % (", ".join(self.classes) or "none"))
        return r"\begin{array}{l}" + r" \\[4pt] ".join(parts) + r"\end{array}"


def _null_or_empty(M, ncols, trials, blocks=None) -> Nullspace:
    if M.rows == 0 or M.cols == 0:
        return Nullspace([sp.eye(ncols)[:, k] for k in range(ncols)] if M.rows == 0 else [], 0, ncols, [], [], sp.Integer(1))
    return nullspace(M, trials, blocks=blocks or None)


def analyze(grasp: Grasp, trials: int = 3) -> GraspAnalysis:
    """Closed-form analysis of ``grasp`` (see :class:`GraspAnalysis`)."""
    if not isinstance(grasp, Grasp):
        raise TypeError(f"grasp: expected a Grasp, got {type(grasp).__name__}")
    return GraspAnalysis(grasp, trials)


# -- singular configurations and true mobility ---------------------------------------
class SingularCondition(Printable):
    """One factor of the pivot minor, with the mobility on its zero set.

    ``condition`` is the factor (= 0); ``substitution`` the branch tried (e.g.
    ``{q: 0}``); ``mobility`` the generic mobility there, or None when the
    factor could not be solved for one variable (then it is only a candidate).
    """

    def __init__(self, condition, substitution, mobility, generic):
        self.condition, self.substitution, self.mobility, self.generic = condition, substitution, mobility, generic

    @property
    def singular(self):
        return None if self.mobility is None else self.mobility > self.generic

    def _sympystr(self, printer):
        where = ", ".join(f"{printer.doprint(k)} = {printer.doprint(v)}" for k, v in self.substitution.items())
        if self.mobility is None:
            return f"{printer.doprint(self.condition)} = 0: candidate (not solved for one variable)"
        verdict = "singular" if self.singular else "not singular (a pivot artefact)"
        return f"{printer.doprint(self.condition)} = 0 (at {where}): mobility {self.mobility}, {verdict}"

    def _latex(self, printer):
        if self.mobility is None:
            return r"%s = 0:\ \text{candidate}" % printer.doprint(self.condition)
        where = r",\ ".join(r"%s = %s" % (printer.doprint(k), printer.doprint(v)) for k, v in self.substitution.items())
        return r"%s = 0\ (%s):\ \text{mobility } %d" % (printer.doprint(self.condition), where, self.mobility)


def _branches(factor):
    """Substitutions that make ``factor`` vanish, one variable at a time (exact)."""
    f = sp.sympify(factor)
    if isinstance(f, sp.sin):
        a = f.args[0]
        x = sorted(a.free_symbols, key=str)[0] if a.free_symbols else None
        if x is not None and sp.degree(a, x) == 1:
            return [{x: sp.solve(sp.Eq(a, v), x)[0]} for v in (0, sp.pi)]
    if isinstance(f, sp.cos):
        a = f.args[0]
        x = sorted(a.free_symbols, key=str)[0] if a.free_symbols else None
        if x is not None and sp.degree(a, x) == 1:
            return [{x: sp.solve(sp.Eq(a, v), x)[0]} for v in (sp.pi / 2, -sp.pi / 2)]
    for x in sorted(f.free_symbols, key=str):
        if not f.has(sp.sin(x), sp.cos(x)) and f.is_polynomial(x) and sp.degree(f, x) == 1:
            sol = sp.solve(f, x)
            if sol:
                return [{x: sol[0]}]
    return []


def singular_set(M, trials: int = 3):
    """Generic mobility (nullity) of a symbolic matrix and the factored conditions where it grows.

    The rank can drop only where the pivot minor vanishes; each irreducible
    factor is solved for one variable where possible and the nullity there is
    computed exactly.  Returns ``(generic_nullity, [SingularCondition, ...])``.
    """
    M = sp.Matrix(M)
    ns = nullspace(M, trials)
    generic = ns.nullity
    conds = []
    if ns.pivot_minor.free_symbols:
        for f, _ in ns.minor_factors:
            if not f.free_symbols:
                continue
            branches = _branches(f)
            if not branches:
                conds.append(SingularCondition(f, {}, None, generic))
            for sub in branches:
                Ms = M.subs(sub)
                conds.append(SingularCondition(f, sub, Ms.cols - rank(Ms, trials), generic))
    return generic, conds


class MobilityAnalysis(Printable):
    """Count, instantaneous mobility and singular set of a mechanism.

    ``count`` (GrublerCount), ``generic`` (instantaneous mobility), ``conditions``
    (SingularCondition list, symbolic geometry only) and ``second_order``: for a
    planar mechanism of revolute joints with exact geometry and a one-dimensional
    instantaneous motion, whether that motion extends to second order
    ("extends", or "does not extend": instantaneous mobility 1, finite mobility 0),
    else "not decided".
    """

    def __init__(self, mechanism, trials=3):
        self.mechanism = mechanism
        self.count = mechanism.grubler()
        A = mechanism.constraint_matrix()
        if A.free_symbols:
            self.generic, self.conditions = singular_set(A, trials)
        else:
            self.generic, self.conditions = mechanism.mobility(), []
        self.second_order = _second_order(mechanism) if not A.free_symbols else "not decided"
        exceeds = self.generic > self.count.F
        self.finite = 0 if self.second_order == "does not extend" else None
        self.exceeds_count = exceeds

    def _sympystr(self, printer):
        lines = [printer.doprint(self.count), f"instantaneous mobility (rank-based): {self.generic}"]
        if self.exceeds_count:
            lines.append(f"  exceeds the count F = {self.count.F}: a singular configuration or overconstrained geometry")
        if self.second_order == "does not extend":
            lines.append("  the instantaneous motion does not extend to second order: finite mobility 0")
        elif self.second_order == "extends":
            lines.append("  the instantaneous motion extends to second order")
        lines += ["  singular where " + printer.doprint(c) for c in self.conditions]
        return "\n".join(lines)

    def _latex(self, printer):
        parts = [printer.doprint(self.count), r"\text{instantaneous mobility } = %d" % self.generic]
        if self.second_order == "does not extend":
            parts.append(r"\text{first-order motion only: finite mobility } 0")
        parts += [printer.doprint(c) for c in self.conditions]
        return r"\begin{array}{l}" + r"\\ ".join(parts) + r"\end{array}"


def mobility_analysis(mechanism, trials: int = 3) -> MobilityAnalysis:
    """Count vs. true mobility of a :class:`~graspsym.mechanism.Mechanism` (see MobilityAnalysis)."""
    return MobilityAnalysis(mechanism, trials)


def _second_order(mech) -> str:
    """Second-order test for planar revolute mechanisms with a 1-D instantaneous motion.

    Along exp(s ξ) the body point p accelerates by ω ẑ × v − ω² p (twist (v, ω) at
    the origin); a pin's second-order constraint is A ξ₂ + b(ξ) = 0 with b the
    difference of those accelerations.  Solvable iff b ∈ range(A).
    """
    from .dof import JointKind
    if not mech.planar or any(j.kind is not JointKind.R for j in mech.joints):
        return "not decided"
    A = mech.constraint_matrix()
    ns = nullspace(A)
    if ns.nullity != 1:
        return "not decided"
    xi = ns.basis[0]
    moving = mech.bodies[1:]

    def acc(body, p):
        if body not in moving:
            return sp.zeros(2, 1)
        k = moving.index(body)
        vx, vy, w = xi[3 * k], xi[3 * k + 1], xi[3 * k + 2]
        return sp.Matrix([-w * vy - w**2 * p[0], w * vx - w**2 * p[1]])

    b = sp.Matrix.vstack(*[acc(j.b, j.point) - acc(j.a, j.point) for j in mech.joints])
    return "extends" if rank(A.row_join(b)) == rank(A) else "does not extend"
