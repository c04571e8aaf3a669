"""Lecture 10, real hands: a finger from its joint axes, a finger's singular set, the count against the
rank, and the contact models a grasp of the three-fingered hand needs."""
from __future__ import annotations

from functools import lru_cache
from itertools import product

import sympy as sp

from ...algebra.identities import reduce_trig
from ...grasping.analysis import analyze
from ...grasping.grasp import Grasp
from ...hands import catalogue
from ...hands.fingers import Finger
from ...hands.hand import Hand
from ...kinematics.contacts import Contact
from ...algebra.rank import rank
from .. import models
from .core import Exercise
from .draw import choice

TITLE = "Real hands"


def _angles(q) -> str:
    return "(" + ", ".join(sp.latex(x) for x in q) + ")"


# -- 10.1 the index finger's tip from its joint axes --------------------------------------------------------

_Q = sp.symbols("q1:5", real=True)
#: the paradigmatic hand's index finger in its own base frame: abduction about ẑ, flexion about ŷ
_AXES = [("R", (0, 0, 1), (0, 0, 0)), ("R", (0, 1, 0), (0, 0, 0)), ("R", (0, 1, 0), (37, 0, 0)),
         ("R", (0, 1, 0), (67, 0, 0))]


def _index_tip(q) -> sp.Matrix:
    finger = Finger.from_axes(_AXES, _Q, tip=(82, 0, 0))
    return sp.Matrix([sp.expand(reduce_trig(x)) for x in finger.tip().subs(dict(zip(_Q, q)))])


def _index_tip_question(q) -> str:
    return ("The index finger of §1, in its own base frame: joint 1 turns about $\\hat z$ through the origin, joints "
            "2, 3 and 4 about $\\hat y$ through $(0, 0, 0)$, $(37, 0, 0)$ and $(67, 0, 0)$ mm; at $q = 0$ the tip is at "
            f"$(82, 0, 0)$. Where is the tip at $q = {_angles(q)}$? Give it as a column, in mm, in the base frame.")


def _index_tip_explained(q) -> str:
    _, q2, q3, q4 = q
    tip = _index_tip(q)
    return ("Joint 1 is at $0$, so the finger stays in the $xz$-plane, a planar chain of links 37, 30 and 15 mm. A "
            "turn by $\\phi$ about $\\hat y$ takes $\\hat x$ to $(\\cos\\phi, 0, -\\sin\\phi)$, and the angles add along "
            f"the chain: with $\\phi_2 = {sp.latex(q2)}$, $\\phi_3 = {sp.latex(q2 + q3)}$, $\\phi_4 = {sp.latex(q2 + q3 + q4)}$, "
            "the tip is $\\sum_j l_j (\\cos\\phi_j, 0, -\\sin\\phi_j)$ = "
            f"${sp.latex(tip.T)}^T$ (the product of exponentials of §1 gives the same).")


# -- 10.2 where finger 2 of the three-fingered hand loses a freedom ------------------------------------------

@lru_cache(maxsize=None)
def _finger2_minor():
    """Finger 2's 3 × 3 position block (hard-finger rows, its three joints) and its determinant, factored."""
    hand = catalogue.three_fingered_hand()
    f2 = hand.fingers[1]
    block = hand.Z((2, 3), f2.tip())[:3, 2:5]
    _, q2, q3 = f2.q
    det = reduce_trig(block.det())
    factored = 125000 * sp.sin(q3) * (1 + sp.cos(q2) + sp.cos(q2 + q3))
    if reduce_trig(det - factored) != 0:       # the factorisation the solution rests on
        raise AssertionError("finger 2's minor is not 125000 sin q3 (1 + cos q2 + cos(q2 + q3))")
    return q2, q3, det


@lru_cache(maxsize=None)
def _finger2_singular(q2) -> frozenset:
    """Every q_b3 in (−π, π] where finger 2's block is singular at q_b2 = ``q2``, each checked on the minor."""
    q2_value = q2
    q2, q3, det = _finger2_minor()
    found = {sp.Integer(0), sp.pi}                            # sin q3 = 0
    c = -1 - sp.cos(q2_value)                                 # cos(q2 + q3) = c: the tip on the abduction axis
    if abs(c) <= 1:
        for s in {sp.acos(c), -sp.acos(c)}:
            x = sp.nsimplify(s - q2_value)
            while x <= -sp.pi:
                x += 2 * sp.pi
            while x > sp.pi:
                x -= 2 * sp.pi
            found.add(x)
    for x in found:
        if sp.simplify(sp.expand_trig(det.subs({q2: q2_value, q3: x}))) != 0:
            raise AssertionError(f"q_b3 = {x} does not make finger 2's minor vanish")
    return frozenset(found)


def _finger2_question(q2) -> str:
    return ("Finger 2 of the three-fingered hand: an abduction joint $q_{b1}$ about the vertical axis, then two "
            "flexion joints $q_{b2}$, $q_{b3}$; the first flexion axis is 50 mm from the abduction axis, and both "
            "links are 50 mm long. Show by hand that the fingertip's distance from the abduction axis is "
            "$50\\,(1 + \\cos q_{b2} + \\cos(q_{b2} + q_{b3}))$, and find every $q_{b3}$ in $(-\\pi, \\pi]$ where the "
            f"finger's $3 \\times 3$ position Jacobian is singular when $q_{{b2}} = {sp.latex(q2)}$. What does the finger "
            "look like there?")


def _finger2_explained(q2) -> str:
    found = sorted(_finger2_singular(q2), key=lambda x: float(x))
    axis = [x for x in found if x not in (0, sp.pi)]
    on_axis = (f"and the tip is on the abduction axis for $q_{{b3}} = {', '.join(sp.latex(x) for x in axis)}$ "
               "(turning about that axis no longer moves the tip)") if axis else (
        f"and $1 + \\cos q_{{b2}} + \\cos(q_{{b2}} + q_{{b3}}) = 0$ has no solution: $|-1 - \\cos q_{{b2}}| > 1$ at "
        f"$q_{{b2}} = {sp.latex(q2)}$")
    return ("In the plane of the flexion joints the tip is at $50\\cos q_{b2} + 50\\cos(q_{b2} + q_{b3})$ beyond the "
            "first flexion axis, which is 50 mm from the abduction axis: the distance is "
            "$r = 50(1 + \\cos q_{b2} + \\cos(q_{b2} + q_{b3}))$. Abduction moves the tip by $r$ per radian "
            "perpendicular to the finger's plane; the two flexion joints move it in that plane, and their columns are "
            "parallel when the outer link is aligned with the inner one. The minor is "
            "$125000 \\sin q_{b3}\\,(1 + \\cos q_{b2} + \\cos(q_{b2} + q_{b3}))$: it vanishes for $q_{b3} = 0$ (straight) "
            f"and $q_{{b3}} = \\pi$ (folded back), {on_axis}. All together: "
            f"$q_{{b3}} \\in \\{{{', '.join(sp.latex(x) for x in found)}\\}}$.")


# -- 10.3 the count and the rank with soft fingers ----------------------------------------------------------

@lru_cache(maxsize=None)
def _soft_closed(hard=1):
    models_ = tuple("HF" if k == hard else "SF" for k in (1, 2, 3))
    g = models.three_fingered_on_sphere(models_, symbolic=False)
    return g, analyze(g), g.constraint_count()


def _count_and_rank(hard=1):
    g, a, count = _soft_closed(hard)
    return (count.raw, a.dim["N(A)"])


def _count_question(hard=1) -> str:
    soft = " and ".join(str(k) for k in (1, 2, 3) if k != hard)
    return (f"Give the three-fingered hand soft fingers (SF) on the sphere at fingers {soft}, and keep finger "
            f"{hard}'s contact a hard finger (HF), at the closed posture. Compute Grübler's count $F_G$ (each "
            "contact a joint, as in §6) and the instantaneous mobility $\\dim N([J\\ \\ {-G^T}])$, in that "
            "order. With soft fingers at all three tips the count falls one below the mobility (lecture 6, §3 "
            "reasons why for its hand). What happens here, and why?")


def _count_explained(hard=1) -> str:
    g, a, count = _soft_closed(hard)
    fg, dim = _count_and_rank(hard)
    rows = sum(c.l for c in g.contacts)
    cols = g.hand.nq + g.G.rows
    free = " + ".join(str(6 - c.l) for c in g.contacts)
    soft = [k for k in (1, 2, 3) if k != hard]
    return (f"A soft finger leaves $6 - 4 = 2$ relative freedoms, a hard one $6 - 3 = 3$: "
            f"$F_G = 6(10 - 11 - 1) + 8 + {free} = {fg}$. $A = [J\\ \\ {{-G^T}}]$ has ${rows}$ rows and "
            f"${cols}$ columns (8 joint rates, 6 twist components); at the closed posture its rank is "
            f"${cols - dim}$, every row independent, so $\\dim N(A) = {cols} - {cols - dim} = {dim} = F_G$: the "
            "count is reached. No finger can spin about its contact normal (its joint axes are vertical or "
            "perpendicular to the finger's plane, which contains the normal), so each soft finger's spin row says "
            f"$\\omega^T \\hat n_i = 0$ for the sphere. The two rows $\\omega^T \\hat n_{{{soft[0]}}} = 0$ and "
            f"$\\omega^T \\hat n_{{{soft[1]}}} = 0$ are independent, since the two horizontal normals are not "
            "parallel. A third soft finger adds $\\omega^T \\hat n_{" + str(hard) + "} = 0$, which follows from "
            "the other two because the three normals at 120° sum to zero: one dependent constraint, so the count "
            "falls one below the mobility there. The count is a lower bound, $F \\ge F_G$, reached exactly when "
            "the constraints are independent.")


# -- 10.4 the fewest transmitted components that hold the sphere ------------------------------------------

#: the number of contact-force components of each model
_COMPONENTS = {1: "PwoF", 3: "HF", 4: "SF"}


@lru_cache(maxsize=None)
def _closed_contacts() -> tuple:
    """The three contact points and normals of the three-fingered hand on the sphere, closed posture."""
    g = models.three_fingered_on_sphere("HF", symbolic=False)
    return tuple((tuple(c.c), tuple(c.n)) for c in g.contacts), tuple(g.p)


def _rank_G(ls) -> int:
    contacts, p = _closed_contacts()
    return rank(Grasp(Hand([]), [Contact(c, n, _COMPONENTS[l]) for (c, n), l in zip(contacts, ls)], p=p).G)


@lru_cache(maxsize=None)
def _fewest():
    """The fewest components (l_1, l_2, l_3) with rank G = 6, searched in order of their sum."""
    for ls in sorted(product(sorted(_COMPONENTS), repeat=3), key=lambda ls: (sum(ls), ls)):
        if sum(ls) >= 6 and _rank_G(ls) == 6:
            return ls
    raise AssertionError("no choice of models gives rank G = 6")


def _fewest_test(answer):
    """Residuals: rank G − 6 and the sum against the fewest; [1] for a choice that is not three models."""
    if not isinstance(answer, (tuple, list, sp.MatrixBase)) or len(answer) != 3:
        return None
    ls = tuple(answer)
    if not all(l in _COMPONENTS for l in ls):
        return [sp.Integer(1)]
    return [sp.Integer(_rank_G(ls) - 6), sp.Integer(sum(ls) - sum(_fewest()))]


def _fewest_explained() -> str:
    ls = _fewest()
    models_ = ", ".join(_COMPONENTS[l] for l in ls)
    return ("$G$ must have rank 6, so at least 6 components; but the three tips lie on the sphere's equator and every "
            "normal is horizontal. Two hard fingers leave the spin about the chord $c_1c_2$ free (rank 5), and a "
            "frictionless third finger cannot stop it: the spin moves $c_3$ vertically, along its tangent plane. So "
            "(3, 3, 1), (4, 1, 1) and every choice of 7 or fewer components give rank 5 at most; a soft finger resists "
            f"the spin about its own normal, and ({', '.join(map(str, ls))}) = ({models_}) gives rank 6 with "
            f"{sum(ls)} components (any order of the three models does).")


EXERCISES = [
    Exercise(
        key="10-index-tip", title="the index fingertip from the joint axes", kind="compute", compare="matrix",
        question=_index_tip_question, expected=_index_tip, explain=_index_tip_explained,
        params={"q": (0, sp.pi / 6, sp.pi / 3, 0)},
        draw=lambda rng: {"q": (0, choice(rng, [0, sp.pi / 6, sp.pi / 4, sp.pi / 3, sp.pi / 2]),
                                choice(rng, [sp.pi / 6, sp.pi / 4, sp.pi / 3, sp.pi / 2]),
                                choice(rng, [0, sp.pi / 6, sp.pi / 3]))}),
    Exercise(
        key="10-finger-singular", title="the singular angles of finger 2", kind="derive", compare="set",
        question=_finger2_question, expected=_finger2_singular, explain=_finger2_explained,
        params={"q2": sp.pi / 2},
        draw=lambda rng: {"q2": choice(rng, [sp.pi / 3, sp.pi / 2, 2 * sp.pi / 3, -sp.pi / 2, -2 * sp.pi / 3])}),
    Exercise(
        key="10-soft-count", title="the count and the rank of the soft-finger grasp of the sphere", kind="interpret",
        compare="ordered",
        question=_count_question, expected=_count_and_rank, explain=_count_explained, params={"hard": 1},
        draw=lambda rng: {"hard": choice(rng, [1, 2, 3])}),
    Exercise(
        key="10-fewest-components", title="contact models with the fewest components that hold the sphere",
        kind="design", compare="property",
        question=("At the closed posture, choose a contact model for each fingertip of the three-fingered hand on the "
                  "sphere, PwoF, HF or SF, so that $G$ has full rank 6 (every wrench on the sphere is balanced by some "
                  "contact forces) with as few force components in all as possible. Answer with the numbers of "
                  "components $(l_1, l_2, l_3)$, 1 for PwoF, 3 for HF, 4 for SF."),
        expected=_fewest, explain=_fewest_explained, test=lambda answer: _fewest_test(answer)),
]
