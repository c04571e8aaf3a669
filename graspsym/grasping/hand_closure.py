"""The hand's part in force closure: which internal forces the actuators create, change or cannot touch.

Prattichizzo & Trinkle (Springer Handbook of Robotics, ch. "Grasping": §28.4 of the 2008 edition,
§38.4 of 2016) separate two notions that textbooks of fixtures (Murray, Li & Sastry §5.3; Lynch & Park
§12.2) call by one name:

* **frictional form closure** — the object alone: G has full rank and some internal force
  λ ∈ N(G) lies strictly inside the friction cones (:func:`~graspsym.grasping.closure.frictional_form_closure`);
* **force closure** — frictional form closure *and* a hand that controls the internal forces
  (:func:`~graspsym.grasping.closure.force_closure`).  The Handbook states the test as rank G = n_ν,
  N(G) ∩ N(Jᵀ) = 0 and a λ ∈ int F with G λ = 0.

Why N(G) ∩ N(Jᵀ): at rest the joints hold the contact forces with τ = Jᵀ λ and the object with
G λ = −w.  Two contact forces with the same τ and w differ by a vector of N(G) ∩ N(Jᵀ): such an
internal force is **hyperstatic** (lecture 6's class) — the joints can neither create nor change it,
it is whatever preload, fit and compliance make it (Bicchi, "On the closure properties of robotic
grasping", IJRR 14(4), 1995, calls these internal forces passive).  Every other internal force is
**active**: its torques Jᵀ λ determine it.  So with N(G) ∩ N(Jᵀ) = 0 the torques τ = Jᵀ λ* produce the
squeeze λ* and nothing else; with a hyperstatic h ≠ 0 the same torques also hold λ* + t h for every t,
which leaves some cone for t large enough, so the grasp is not guaranteed.

A hand whose joints are coupled, q = S z (a tendon or linkage with n_z < n_q motors, the BarrettHand's
4 motors for 8 joints, or postural synergies), is driven by the efforts σ = Sᵀ τ = (J S)ᵀ λ (power
σᵀż = τᵀq̇), so J S takes the place of J: the hyperstatic internal forces are N(G) ∩ N((J S)ᵀ), which
contains N(G) ∩ N(Jᵀ) (coupling can only lose control).  With soft synergies and contact stiffness K,
the subspace of controllable internal forces R((I − K Gᵀ(G K Gᵀ)⁻¹ G) K J S) of Prattichizzo, Malvezzi,
Gabiccini & Bicchi (IEEE T-RO 2013) has the same dimension, dim N(G) − dim N(G) ∩ N((JS)ᵀ).

:func:`internal_forces` splits N(G) accordingly, exactly and in closed form (symbols allowed, generic
ranks as :func:`graspsym.algebra.nullspace` proves them):

* ``hyperstatic`` — a basis of N(G) ∩ N((J S)ᵀ) (passive: neither created nor changed);
* ``active`` — a basis of its orthogonal complement in N(G), the internal forces the efforts determine
  (with isotropic contact stiffness, exactly those joint motions create);
* ``still`` — a basis of N(G) ∩ R(J S): the internal forces joint motions create while the object stays
  still (Δλ = K J S Δz with Δu = 0), a subspace of the active ones.

>>> from graspsym import models
>>> split = internal_forces(models.disk_two_contacts())     # two fixed contacts: no joint reaches them
>>> split.dims
{'N(G)': 1, 'hyperstatic': 1, 'active': 0, 'still': 0}
>>> internal_forces(models.two_finger_disk("HF")).dims       # two 2R fingers squeeze the disk
{'N(G)': 1, 'hyperstatic': 0, 'active': 1, 'still': 1}
"""
from __future__ import annotations

import sympy as sp
from sympy.printing.defaults import Printable

from .._checks import ReadOnly, as_instance, as_matrix, as_nonneg_int, describe
from ..algebra import nullspace, rank, reduce_trig
from ..errors import InputError, InputTypeError
from ..kinematics.contacts import ContactModel
from ..printing.display import latex
from .grasp import Grasp
from .squeeze import _offsets, _primitive

__all__ = ["InternalForces", "internal_forces", "actuation"]


def actuation(grasp: Grasp, S=None) -> tuple:
    """``(S, text)``: the actuation matrix (q = S z, n_q x n_z) and how it was chosen.

    ``S=None`` takes the hand's own coupling (``hand.coupling``, e.g. the BarrettHand's) when it has one and
    every joint as a motor otherwise (S = I); a matrix (or nested list) is taken as given, one row per joint.
    """
    as_instance(grasp, Grasp, "grasp")
    nq = grasp.nq
    if S is None:
        if grasp.hand.coupling is not None:
            Sm = sp.Matrix(grasp.hand.coupling)
            return Sm, f"the hand's coupling q = S z ({nq} joints, {Sm.cols} motors)"
        return sp.eye(nq), f"every joint actuated ({nq} joints)"
    if isinstance(S, (str, bytes, bool, int, float)):
        raise InputTypeError(f"S: expected the actuation matrix (q = S z, {nq} rows), got {describe(S)}")
    Sm = as_matrix(S, "S")
    if Sm.rows != nq:
        raise InputError(f"S: expected one row per joint ({nq}), got shape {Sm.shape}")
    if Sm == sp.eye(nq):
        return Sm, f"every joint actuated ({nq} joints)"
    return Sm, f"q = S z ({nq} joints, {Sm.cols} motors or synergies)"


class InternalForces(ReadOnly, Printable):
    """The internal forces N(G) of a grasp split by what its actuators can do to them (:func:`internal_forces`).

    Attributes
    ----------
    internal : Nullspace — N(G) (vectors of length len λ, contact by contact)
    hyperstatic : list of Matrix — a basis of N(G) ∩ N((J S)ᵀ): neither created nor changed by the actuators
    active : list of Matrix — a basis of the orthogonal complement of ``hyperstatic`` in N(G): determined
        by the actuator efforts σ = (J S)ᵀ λ
    still : list of Matrix or None — a basis of N(G) ∩ R(J S): created by joint motion with the object still
        (None for a symbolic grasp whose J S does not span every contact force: ``dims`` has its dimension)
    S : Matrix — the actuation q = S z used (the identity: every joint a motor); ``actuation`` says which
    dims : dict — the dimensions of N(G) and of the three subspaces
    """

    def __init__(self, grasp, S, text, internal, hyperstatic, active, still):
        self.grasp, self.S, self.actuation = grasp, S, text
        dim_still = still if isinstance(still, int) else len(still)
        still = None if isinstance(still, int) else still
        self.internal, self.hyperstatic, self.active, self.still = internal, hyperstatic, active, still
        self.dims = {"N(G)": internal.nullity, "hyperstatic": len(hyperstatic), "active": len(active),
                     "still": dim_still}
        self._freeze()

    @property
    def controllable(self) -> bool:
        """Whether the actuators control every internal force (no hyperstatic one): the hand's half of force closure."""
        return not self.hyperstatic

    def _sympystr(self, printer) -> str:
        d = self.dims
        return (f"N(G) of dimension {d['N(G)']} = {d['active']} active (the efforts (J S)ᵀλ determine them) + "
                f"{d['hyperstatic']} hyperstatic (neither created nor changed); {d['still']} created with the "
                f"object still; actuation: {self.actuation}")

    def _latex(self, printer) -> str:
        d = self.dims
        return (r"\dim N(G) = %d = \underbrace{%d}_{\text{active}} + \underbrace{%d}_{N(G)\cap N((JS)^T)},\quad "
                r"\dim N(G)\cap R(JS) = %d" % (d["N(G)"], d["active"], d["hyperstatic"], d["still"]))


def internal_forces(grasp: Grasp, S=None, trials: int = 3) -> InternalForces:
    """N(G) split into the internal forces the actuators determine, those they create with the object still,
    and the hyperstatic ones they can neither create nor change (see the module's text).

    Exact and in closed form: symbolic grasps get generic bases (valid off the singular sets their
    nullspaces report).  ``S``: the actuation q = S z (default: the hand's coupling, else every joint).
    ``dims['hyperstatic']`` equals ``analyze(grasp).hyperstatic`` for a fully actuated hand.

    >>> from graspsym import models
    >>> split = internal_forces(models.three_finger_sphere("HF"))
    >>> split.dims, split.controllable
    ({'N(G)': 3, 'hyperstatic': 0, 'active': 3, 'still': 3}, True)
    """
    Sm, text = actuation(grasp, S)
    trials = as_nonneg_int(trials, "trials")
    G, J = sp.Matrix(grasp.G), sp.Matrix(grasp.J)
    NG = nullspace(G, trials)
    JS = (J * Sm).applyfunc(reduce_trig) if J.cols and Sm.cols else sp.zeros(J.rows, 0)
    if not NG.nullity:
        return InternalForces(grasp, Sm, text, NG, [], [], [])
    hyper = _hyperstatic(G, JS, NG, trials)
    if hyper:
        active = [_primitive(v) for v in nullspace(G.col_join(sp.Matrix.hstack(*hyper).T), trials).basis]
    else:
        active = [_primitive(v) for v in NG.basis]
    return InternalForces(grasp, Sm, text, NG, hyper, active, _still(G, JS, NG, trials))


def _hyperstatic(G, JS, NG, trials) -> list:
    """A basis of N(G) ∩ N((J S)ᵀ) = N([G; (J S)ᵀ]): all of N(G) without actuators, none when the stack has full
    column rank (decided by rank first: the nullspace of a symbolic stack costs far more than its rank)."""
    if not JS.cols:
        return [_primitive(v) for v in NG.basis]
    stacked = G.col_join(JS.T)
    if rank(stacked, trials) == stacked.cols:
        return []
    return [_primitive(v) for v in nullspace(stacked, trials).basis]


def _still(G, JS, NG, trials) -> list:
    """A basis of N(G) ∩ R(J S): all of N(G) when J S spans every contact force, else J S N(G J S) thinned to
    independent vectors; for a grasp with symbols then only its dimension rank(J S) − rank(G J S), an int."""
    if not JS.cols:
        return []
    if rank(JS, trials) == JS.rows:
        return [_primitive(v) for v in NG.basis]
    if G.free_symbols or JS.free_symbols:                 # its dimension only: a symbolic N(G J S) is costly
        return rank(JS, trials) - rank((G * JS).applyfunc(reduce_trig), trials)
    still = []
    for x in nullspace((G * JS).applyfunc(reduce_trig), trials).basis:
        v = (JS * x).applyfunc(reduce_trig)
        if any(e != 0 for e in v) and rank(sp.Matrix.hstack(*(still + [v])), trials) == len(still) + 1:
            still.append(_primitive(v))
    return still


def leaving(grasp: Grasp, lam, h, cones) -> tuple | None:
    """``(t, i)``: a step t and a contact i (from 1) where λ + t h is outside cone i — exactly, checked; None if h = 0.

    The contact forces λ (inside the cones) and λ + t h balance the same load with the same torques when h is
    hyperstatic, so this is the proof that the rigid model does not determine the grasp's forces.
    """
    for i, (c, k, cone) in enumerate(zip(grasp.contacts, _offsets(grasp), cones)):
        fn, hn = lam[k], reduce_trig(h[k])
        if hn != 0:
            t = -2 * fn / hn                                  # f_n + t h_n = −f_n < 0: the contact pulls
        else:
            j = next((j for j in range(1, c.l) if reduce_trig(h[k + j]) != 0), None)
            if j is None:
                continue
            hj = reduce_trig(h[k + j])
            bound = cone.mu_torsion if (c.model is ContactModel.SF and j == 3) else cone.mu
            t = 2 * (bound * fn + sp.Abs(lam[k + j])) / hj    # |λ_j + t h_j| > bound · f_n: it slips
        moved = [reduce_trig(lam[k + j] + t * h[k + j]) for j in range(c.l)]
        if not cone.contains(moved):
            return sp.radsimp(t), i + 1
    return None


def _is_fixture(grasp: Grasp) -> bool:
    """No joint acts on any contact (fixed supports, or a palm alone): J is zero."""
    return grasp.J.cols == 0 or all(e == 0 for e in grasp.J)


def hand_reason(grasp, split, lam, witness) -> str:
    """Why the hand does not control the squeeze ``lam`` (text for the force-closure answer)."""
    h, (t, i) = split.hyperstatic[0], witness
    if _is_fixture(grasp):
        head = "no joint acts on the contacts, so nothing produces or controls the squeeze"
    else:
        head = (f"the internal force h = {list(h)} lies in N(G) ∩ N((J S)ᵀ) (hyperstatic, dimension "
                f"{len(split.hyperstatic)}): the actuators can neither create nor change it")
    return (f"{head}; the same efforts hold λ + t h for every t, and at t = {t} contact {i} leaves its cone "
            f"(frictional form closure holds with λ = {list(lam)})")


def hand_latex(grasp, split, witness) -> str:
    h, (t, i) = split.hyperstatic[0], witness
    if _is_fixture(grasp):
        return r"\text{no force closure: no joint acts on the contacts (frictional form closure only)}"
    return (r"\text{no force closure: } h = %s \in N(G)\cap N((JS)^T),\ \lambda + %s\,h \text{ leaves cone } %d"
            % (latex(h.T), latex(t), i))

