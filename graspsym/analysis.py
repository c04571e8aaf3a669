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
from .linalg import Nullspace, PolyMatrix, _generic_rank, nullspace, rank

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
        self.N_J = _null_or_empty(grasp.J, nq, trials)
        self.N_GT = nullspace(grasp.G.T, trials)
        self.N_G = nullspace(grasp.G, trials)
        self.N_JT = _null_or_empty(grasp.J.T, grasp.J.rows, trials)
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

    def _classify(self):
        d = self.dim
        classes, reasons = [], {}
        if d["N(J)"]:
            classes.append("redundant")
            reasons["redundant"] = (f"N(J) has dimension {d['N(J)']}: joint motions that move no constrained "
                                    "contact component (the hand moves, the object stays)")
        if d["N(G^T)"]:
            classes.append("indeterminate")
            reasons["indeterminate"] = (f"N(G^T) has dimension {d['N(G^T)']}: object twists the locked hand "
                                        "allows; wrenches along them cannot be resisted")
        if d["N(G)"]:
            classes.append("graspable")
            reasons["graspable"] = (f"N(G) has dimension {d['N(G)']}: internal forces, contact loads with no "
                                    "net wrench on the object")
        if d["N(J^T)"]:
            classes.append("defective")
            reasons["defective"] = (f"N(J^T) has dimension {d['N(J^T)']}: contact loads the hand's structure "
                                    "carries with no joint torque")
        if self.hyperstatic:
            classes.append("hyperstatic")
            reasons["hyperstatic"] = (f"N(G) ∩ N(J^T) has dimension {self.hyperstatic}: internal forces the "
                                      "joints can neither create nor change")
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
                parts.append(r"%s\ (\text{%s}) = \operatorname{span}\left\{%s\right\}" % (sym, name, vecs))
        parts.append(r"\text{classes: %s}" % (", ".join(self.classes) or "none"))
        return r"\begin{array}{l}" + r" \\[4pt] ".join(parts) + r"\end{array}"


def _null_or_empty(M, ncols, trials) -> Nullspace:
    if M.rows == 0 or M.cols == 0:
        return Nullspace([sp.eye(ncols)[:, k] for k in range(ncols)] if M.rows == 0 else [], 0, ncols, [], [], sp.Integer(1))
    return nullspace(M, trials)


def analyze(grasp: Grasp, trials: int = 3) -> GraspAnalysis:
    """Closed-form analysis of ``grasp`` (see :class:`GraspAnalysis`)."""
    if not isinstance(grasp, Grasp):
        raise TypeError(f"grasp: expected a Grasp, got {type(grasp).__name__}")
    return GraspAnalysis(grasp, trials)
