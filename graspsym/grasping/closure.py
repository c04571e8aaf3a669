"""Form closure, frictional form closure and force closure, decided exactly with a certificate.

A grasp is in **form closure** (first order) when frictionless contacts alone
immobilise the object: the wrench matrix W of the contact normals (the f_n columns
of G) spans every wrench and some strictly positive combination of its columns is
zero (Murray, Li & Sastry, *A Mathematical Introduction to Robotic Manipulation*,
§5.3; Lynch & Park, *Modern Robotics*, §12.1).  It is in **frictional form closure**
when the same holds for the wrenches of every force in the friction cones — what
Murray, Li & Sastry and Lynch & Park call force closure.  Prattichizzo & Trinkle
(Springer Handbook of Robotics, ch. "Grasping", §28.4 of 2008, §38.4 of 2016) keep
**force closure** for frictional form closure *and* a hand that controls the internal
forces: N(G) ∩ N(Jᵀ) = 0 (with coupled joints q = S z, N(G) ∩ N((J S)ᵀ) = 0), so that
the joint torques τ = Jᵀλ produce the squeeze λ and determine it (:mod:`.hand_closure`).
graspsym names them as the Handbook does: :func:`frictional_form_closure` looks at the
object only, :func:`force_closure` at the hand as well.  A grasp of fixed contacts (no
joint acts on them) has frictional form closure at best, never force closure.

The object's questions are the exact linear program of :func:`graspsym.algebra.lp.feasible`;
the answer carries its proof:

* closure: contact forces λ > 0 (in every cone's interior direction) with G λ = 0 —
  a squeeze, which can be scaled to resist any wrench; for force closure also the torques
  τ = Jᵀλ that produce it;
* no closure: an object twist ν that no contact force resists: either Wᵀν = 0 (the
  contacts let it slide) or Wᵀν ≥ 0 with some component > 0 (the object leaves those
  contacts and slides at the rest); for force closure, or a hyperstatic internal force h
  with the step t at which λ + t h (held by the same torques) leaves a cone.

Coulomb cones in space are round: closure with the polyhedral cone *inside* each one
(:meth:`FrictionCone.edges` ``"inner"``) proves closure, failure with the one
*around* it proves its absence; between the two the edges double (to ``max_edges``),
and a grasp still undecided is refused, never guessed.  Planar cones are exact.
Measured grasps (floating-point data or μ) are decided numerically with ``numeric=True``
(:mod:`.measured`: HiGHS through SciPy, the margin and tolerance in the answer); without it
floats are refused.

The least friction coefficient closure needs is :mod:`.friction`'s (``friction_threshold``,
``friction_bounds``, ``squeeze_to_hold``, importable from here as well); the linear program
over the cones' edges, :mod:`.squeeze`'s.

>>> from graspsym import models
>>> form_closure(models.box_four_contacts()).holds
False
>>> pair = models.disk_two_contacts()                   # two fixed contacts, μ* = 4/3
>>> frictional_form_closure(pair, 2).holds, force_closure(pair, 2).holds
(True, False)
>>> force_closure(models.two_finger_disk("HF"), 1).torques.T     # two 2R fingers squeeze: τ = Jᵀλ
Matrix([[-2, 0, 2, 0]])
"""
from __future__ import annotations

import sympy as sp
from sympy.printing.defaults import Printable

from .._checks import ReadOnly, describe
from ..errors import InputError, Undecided
from ..algebra import nullspace, rank, reduce_trig
from ..algebra.lp import sign
from .cones import FrictionCone, check_edges
from ..kinematics.contacts import ContactModel
from ..printing.display import latex
from .squeeze import MAX_LP_COLUMNS, _columns_budget, _edge_columns, _exact_grasp, _offsets, _primitive, _squeeze
# the least friction coefficient lives in .friction; notebooks import it from here (graspsym.closure.squeeze_to_hold)
from .friction import (MAX_BISECTIONS, MAX_MINORS, FrictionThreshold, friction_bounds,  # noqa: F401
                       friction_threshold, squeeze_to_hold)
from .grasp import Grasp
from .hand_closure import InternalForces, hand_latex, hand_reason, internal_forces, leaving

__all__ = ["Closure", "ForceClosure", "form_closure", "frictional_form_closure", "force_closure", "FrictionThreshold",
           "friction_threshold", "friction_bounds", "squeeze_to_hold", "internal_forces", "InternalForces", "Undecided",
           "MAX_MINORS", "MAX_LP_COLUMNS", "MAX_BISECTIONS"]


class Closure(ReadOnly, Printable):
    """The answer to a closure question, with its certificate.

    Attributes
    ----------
    kind : "form", "frictional form" or "force" (:class:`ForceClosure` for the last)
    holds : bool
    forces : Matrix or None — when it holds: λ (the grasp's contact force components,
        contact by contact, ordered as H selects them) with G λ = 0, inside every cone
        and strictly positive along every edge used
    escape : Matrix or None — when it does not: an object twist ν (at p) no contact resists
    leaves : list of int — contacts (from 1) the escape twist separates; the others slide
    cones : str — the cones used (exact, or inner/outer polyhedral with m edges)
    numeric : bool — decided numerically (measured data, :mod:`.measured`): then ``forces`` and ``escape`` are
        floats, ``margin`` the least edge coefficient of the normalised squeeze (Σ = 1) and ``tolerance``
        the margin below which the answer is "no"
    """

    def __init__(self, grasp, kind, holds, forces, escape, leaves, cones, numeric=False, tolerance=None, margin=None):
        self.grasp, self.kind, self.holds = grasp, kind, holds
        self.forces, self.escape, self.leaves, self.cones = forces, escape, leaves, cones
        self.numeric, self.tolerance, self.margin = numeric, tolerance, margin
        self._freeze()

    def reason(self) -> str:
        return self._reason() + (f" — decided numerically: margin {self.margin:.3g}, tolerance "
                                 f"{self.tolerance:.3g}" if self.numeric else "")

    def _reason(self) -> str:
        if self.holds:
            return (f"{self.kind} closure: the contact forces λ = {list(self.forces)} balance (G λ = 0) "
                    f"strictly inside their cones ({self.cones}), so scaled up they resist any wrench")
        if self.escape is None:
            return f"no {self.kind} closure: no squeeze clears the tolerance, and no escape twist is found either"
        if self.leaves:
            how = f"leaves contact{'s' if len(self.leaves) > 1 else ''} {', '.join(map(str, self.leaves))}"
            return f"no {self.kind} closure: the object can move with ν = {list(self.escape)}: it {how}"
        return (f"no {self.kind} closure: the contacts do not resist ν = {list(self.escape)} at all: every velocity "
                f"component they transmit is zero under it (it neither leaves nor pushes into any contact)")

    def _sympystr(self, printer) -> str:
        return self.reason()

    def _latex(self, printer) -> str:
        if self.holds:
            return (r"\text{%s closure: } G\lambda = 0 \text{ with } \lambda = %s \text{ inside the cones}"
                    % (self.kind, latex(self.forces.T)))
        if self.escape is None:
            return r"\text{no %s closure (numeric: no squeeze clears the tolerance)}" % self.kind
        tail = (r"\text{, leaving contact%s %s}" % ("s" if len(self.leaves) > 1 else "", ", ".join(map(str, self.leaves)))
                if self.leaves else r"\text{, which no contact resists}")
        return r"\text{no %s closure: the object escapes with } \nu = %s%s" % (self.kind, latex(self.escape.T), tail)


def _decide(grasp, kind, columns, cones_text) -> Closure:
    """columns: list of (contact index, λ-vector of that column) — W = G · [λ columns]."""
    G = grasp.G
    d = G.rows
    if not columns:
        return Closure(grasp, kind, False, None, sp.eye(d)[:, 0], [], cones_text)
    L = sp.Matrix.hstack(*[lam for _, lam in columns])             # len λ x k
    W = (G * L).applyfunc(reduce_trig)
    if rank(W) < d:
        # prefer a motion the contacts do not constrain at all (N(Gᵀ)); else one the cones leave free
        free = nullspace(G.T).basis or nullspace(W.T).basis
        return Closure(grasp, kind, False, None, _primitive(free[0]), [], cones_text)
    forces, y = _squeeze(L, W)
    if forces is not None:
        return Closure(grasp, kind, True, forces, None, [], cones_text)
    nu = _primitive(sp.Matrix(y))                                   # yᵀW ≥ 0, yᵀW1 > 0
    normal = [(G[:, k].T * nu)[0] for k in _offsets(grasp)]
    leaves = [i + 1 for i, v in enumerate(normal) if sign(reduce_trig(v)) > 0]
    return Closure(grasp, kind, False, None, nu, leaves, cones_text)


def form_closure(grasp: Grasp, numeric: bool = False, tol: float | None = None) -> Closure:
    """First-order form closure: do the contact normals alone immobilise the object?

    Every contact counts as frictionless (its f_n column of G); friction is ignored
    whatever the model.  Needs at least 4 contacts in the plane and 7 in space.
    ``numeric=True``: a measured grasp decided by HiGHS with the margin ``tol`` (:mod:`.measured`).
    """
    if numeric is not False:
        from .measured import numeric_closure
        return numeric_closure(grasp, "form", None, None, 8, numeric, tol)
    _exact_grasp(grasp, "form closure")
    n = sum(c.l for c in grasp.contacts)
    columns = [(i, sp.eye(n)[:, k]) for i, k in enumerate(_offsets(grasp))]
    return _decide(grasp, "form", columns, "frictionless")


def frictional_form_closure(grasp: Grasp, mu, mu_torsion=None, edges: int = 8, max_edges: int = 64,
                            numeric: bool = False, tol: float | None = None) -> Closure:
    """Frictional form closure with friction coefficient ``mu`` (and ``mu_torsion`` for soft fingers): G has full
    rank and an internal force lies strictly inside every cone (the object only; Prattichizzo & Trinkle's name,
    force closure in Murray, Li & Sastry and Lynch & Park).  Until graspsym 0.1 this was ``force_closure``.

    Exact for planar grasps; in space decided with polyhedral cones inside and around the Coulomb cones, doubling
    ``edges`` up to ``max_edges`` (then :class:`Undecided`).  ``numeric=True``: a measured grasp (floats in G or μ)
    decided by HiGHS with the margin ``tol`` (:func:`graspsym.grasping.measured.numeric_closure`).

    >>> from graspsym import models
    >>> frictional_form_closure(models.disk_two_contacts(), sp.Rational(3, 2))
    frictional form closure: the contact forces λ = [3, 4, 3, -4] balance (G λ = 0) strictly inside their cones (exact), so scaled up they resist any wrench
    """
    if numeric is not False:
        from .measured import numeric_closure
        return numeric_closure(grasp, "frictional form", mu, mu_torsion, edges, numeric, tol)
    _exact_grasp(grasp, "frictional form closure")
    cones = _exact_cones(grasp, mu, mu_torsion, "frictional_form_closure")
    check_edges(edges, "edges")
    check_edges(max_edges, "max_edges")
    exact = grasp.planar or all(c.model is ContactModel.PwoF for c in grasp.contacts)
    m = edges
    while True:
        _columns_budget(cones, m, "edges" if m == edges else "max_edges",
                        "" if m == edges else f"the test is undecided with {m // 2} edges per cone")
        inner = _decide(grasp, "frictional form", _edge_columns(grasp, cones, m, "inner"),
                        "exact" if exact else f"inner polyhedral, {m} edges")
        if inner.holds or exact:
            return inner
        outer = _decide(grasp, "frictional form", _edge_columns(grasp, cones, m, "outer"),
                        f"outer polyhedral, {m} edges")
        if not outer.holds:
            return outer
        if 2 * m > max_edges:
            raise Undecided(f"grasp: frictional form closure with μ = {mu} is undecided with {m} edges per cone (inner "
                            f"cones fail, outer cones close): μ is within a few percent of the threshold; "
                            f"raise max_edges (now {max_edges}) or move μ")
        m *= 2


def _exact_cones(grasp, mu, mu_torsion, what: str) -> list:
    cones = [FrictionCone.for_contact(c, mu, mu_torsion) for c in grasp.contacts]
    if any(cn.mu.free_symbols for cn in cones) or any(cn.mu_torsion is not None and cn.mu_torsion.free_symbols
                                                      for cn in cones):
        raise InputError(f"mu: {what} needs a number, got {describe(mu)}; "
                         "friction_threshold() gives the least μ in closed form")
    return cones


class ForceClosure(Closure):
    """Force closure as the Handbook defines it: frictional form closure and a hand that controls the squeeze.

    The attributes of :class:`Closure` (``kind`` is ``"force"``; ``forces``, ``escape`` and ``leaves`` as the
    frictional test found them), and

    frictional : Closure — the object's half, frictional form closure
    internal : InternalForces — N(G) split into active and hyperstatic internal forces (:mod:`.hand_closure`)
    torques : Matrix or None — τ = Jᵀλ, the joint torques that hold the squeeze λ (when it holds)
    efforts : Matrix or None — σ = Sᵀτ = (J S)ᵀλ, the motors' efforts, for a coupled hand (S ≠ I)
    indeterminate : tuple or None — ``(h, t, i)`` when the hand fails: a hyperstatic internal force h, and a
        step t at which λ + t h, held by the same torques, is outside cone i (from 1)
    """

    def __init__(self, frictional, internal, torques, efforts, indeterminate):
        f = frictional
        self.frictional, self.internal, self.torques, self.efforts = f, internal, torques, efforts
        self.indeterminate = indeterminate
        super().__init__(f.grasp, "force", f.holds and internal.controllable, f.forces, f.escape, f.leaves, f.cones,
                         f.numeric, f.tolerance, f.margin)

    def _reason(self) -> str:
        f = self.frictional
        if not f.holds:
            return "no force closure: " + f._reason().replace("no frictional form closure: ", "", 1)
        if self.holds:
            tail = (f" (motor efforts σ = Sᵀτ = {list(self.efforts)})" if self.efforts is not None else "")
            return (f"force closure: the squeeze λ = {list(f.forces)} lies strictly inside the cones ({f.cones}), and "
                    f"the hand controls every internal force (N(G) ∩ N((J S)ᵀ) = 0, {self.internal.actuation}): the "
                    f"torques τ = Jᵀλ = {list(self.torques)}{tail} produce it and no other")
        h, t, i = self.indeterminate
        return "no force closure: " + hand_reason(self.grasp, self.internal, f.forces, (t, i))

    def _latex(self, printer) -> str:
        f = self.frictional
        if not f.holds:
            return f._latex(printer).replace("frictional form", "force", 1)
        if self.holds:
            return (r"\text{force closure: } \lambda = %s \in \operatorname{int} F,\ G\lambda = 0,\ "
                    r"N(G)\cap N((JS)^T) = 0,\ \tau = J^T\lambda = %s" % (latex(f.forces.T), latex(self.torques.T)))
        h, t, i = self.indeterminate
        return hand_latex(self.grasp, self.internal, (t, i))


def force_closure(grasp: Grasp, mu, mu_torsion=None, edges: int = 8, max_edges: int = 64, S=None,
                  numeric: bool = False, tol: float | None = None) -> ForceClosure:
    """Force closure (Prattichizzo & Trinkle, Handbook "Grasping" §28.4/§38.4): frictional form closure, and the
    hand controls the internal forces — N(G) ∩ N((J S)ᵀ) = 0, so that the torques τ = Jᵀλ produce the squeeze λ
    and determine it.

    ``S`` is the actuation q = S z: ``None`` takes the hand's coupling (``hand.coupling``: the BarrettHand's
    4 motors for 8 joints) when it has one, else every joint a motor; pass a matrix for synergies, ``sp.eye(n_q)``
    for a coupled hand driven joint by joint.  A grasp of fixed contacts (no joint acts on them) is never in
    force closure: nothing produces its squeeze (:func:`frictional_form_closure` is its question).  The other
    arguments are :func:`frictional_form_closure`'s.  Certificates: λ, τ (and σ = Sᵀτ) when it holds; the
    frictional escape twist, or a hyperstatic internal force h with the step at which λ + t h leaves a cone.

    Since graspsym 0.2 this is the Handbook's force closure; until then ``force_closure`` was what is now
    :func:`frictional_form_closure`, and the two differ exactly for the grasps whose internal forces are
    hyperstatic (fixed contacts; palms that press against each other; coupled fingers that cannot squeeze).

    >>> from graspsym import models
    >>> r = force_closure(models.three_finger_sphere("HF"), sp.Rational(1, 2))
    >>> r.holds, r.internal.dims["hyperstatic"]
    (True, 0)
    """
    frictional = frictional_form_closure(grasp, mu, mu_torsion, edges, max_edges, numeric, tol)
    if frictional.numeric:
        from .measured import numeric_hand
        return numeric_hand(frictional, S, tol, mu, mu_torsion)
    split = internal_forces(grasp, S)
    if not frictional.holds:
        return ForceClosure(frictional, split, None, None, None)
    lam = frictional.forces
    if split.hyperstatic:
        cones = [FrictionCone.for_contact(c, mu, mu_torsion) for c in grasp.contacts]
        h = split.hyperstatic[0]
        t, i = leaving(grasp, lam, h, cones)
        return ForceClosure(frictional, split, None, None, (h, t, i))
    tau = (grasp.J.T * lam).applyfunc(reduce_trig)
    sigma = None if split.S == sp.eye(grasp.nq) else (split.S.T * tau).applyfunc(reduce_trig)
    return ForceClosure(frictional, split, tau, sigma, None)
