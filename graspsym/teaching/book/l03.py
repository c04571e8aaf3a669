"""Lecture 3, contact models as selection matrices: the contact frame, H_i, the object's side G_iᵀ."""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ...grasping.analysis import analyze
from ...grasping.grasp import Grasp
from ...hands.hand import Hand
from ...kinematics.contacts import Contact, ContactModel
from .core import Exercise
from .draw import choice

TITLE = "Contact models as selection matrices"

r = sp.Rational

#: rational unit normals for the default-frame exercise, none parallel to ẑ, and the rule each needs:
#: rule 2 (ẑ × n̂ normalised) when |ẑ × n̂| is rational, rule 3 (the reflected frame) otherwise
_NORMALS = ((r(2, 7), r(6, 7), r(3, 7)), (r(6, 7), r(2, 7), r(3, 7)), (r(1, 3), r(2, 3), r(2, 3)),
            (r(2, 3), -r(2, 3), r(1, 3)), (r(3, 5), 0, r(4, 5)), (0, r(4, 5), -r(3, 5)),
            (r(3, 13), r(4, 13), r(12, 13)), (-r(2, 7), r(3, 7), r(6, 7)))


def _inline(v) -> str:
    return "(" + ", ".join(sp.latex(x) for x in v) + ")"


def _frame(n):
    return Contact((0, 0, 0), n, "HF").R


def _frame_explained(n):
    nv = sp.Matrix(n)
    z_cross = sp.Matrix([0, 0, 1]).cross(nv)
    norm2 = sp.expand(z_cross.dot(z_cross))
    R = _frame(n)
    t, o = R[:, 1], R[:, 2]
    if sp.sqrt(norm2).is_rational:
        how = (f"$\\hat z \\times \\hat n = {_inline(z_cross)}$ has length ${sp.latex(sp.sqrt(norm2))}$, "
               f"rational, so rule 2 (the horizontal tangent): $\\hat t = {_inline(t)}$")
    else:
        how = (f"$|\\hat z \\times \\hat n| = {sp.latex(sp.sqrt(norm2))}$ would bring in a new square root, so "
               f"$\\hat t = \\hat y - (\\hat n - \\hat x)\\, n_y/(1 - n_x) = {_inline(t)}$ (rule 3, the "
               "reflected frame)")
    return f"{how}, and $\\hat o = \\hat n \\times \\hat t = {_inline(o)}$: $R_i = {sp.latex(R)}$."


#: contact points for the frictionless-row exercise (the object's reference point at the origin)
_POINTS = ((1, 2, 2), (2, 0, 1), (1, -1, 3), (0, 2, 1), (-2, 1, 1), (3, 1, -1))


def _inward(c, n) -> dict:
    """The contact at ``c`` with the normal ±``n`` that points towards the origin (into the object), not through it."""
    n = tuple(-x for x in n) if sum(a * b for a, b in zip(c, n)) > 0 else tuple(n)
    if sp.Matrix(c).cross(sp.Matrix(n)) == sp.zeros(3, 1):
        n = (n[1], n[2], n[0])
    return {"c": tuple(sp.Integer(x) for x in c), "n": n}


def _pwof_row(c, n):
    """G_iᵀ of a frictionless contact at c with normal n, p = 0 (1 × 6), as graspsym builds it."""
    return Grasp(Hand([]), [Contact(c, n, "PwoF")], p=(0, 0, 0)).G.T


def _pwof_explained(c, n):
    nv, cv = sp.Matrix(n), sp.Matrix(c)
    return (f"$v_{{n,i}} = \\hat n_i^T (v + \\omega \\times c_i) = \\hat n_i^T v + (c_i \\times \\hat n_i)^T \\omega$, "
            f"so $G_i^T = [\\hat n_i^T\\ \\ (c_i \\times \\hat n_i)^T]$ with $c_i \\times \\hat n_i = "
            f"{_inline(cv.cross(nv))}$: $G_i^T = {sp.latex(_pwof_row(c, n))}$.")


@lru_cache(maxsize=None)
def _pinched(model: str) -> int:
    """dim N(Gᵀ) for a ball pinched at two antipodal points by two contacts of ``model``."""
    contacts = [Contact((1, 0, 0), (-1, 0, 0), model), Contact((-1, 0, 0), (1, 0, 0), model)]
    return analyze(Grasp(Hand([]), contacts, p=(0, 0, 0))).dim["N(G^T)"]


def _pinched_all():
    return tuple(_pinched(m) for m in ("PwoF", "HF", "SF"))


def _pinched_explained():
    a, b, c = _pinched_all()
    return (f"Place the contacts at $c = \\pm\\hat x$ (the ball's centre at the origin). PwoF: both rows "
            f"say $v_x = 0$ (a normal through the centre sees no rotation), so ${a}$ motions remain: the two "
            f"translations across the axis and the three rotations — the fingertips slide. HF: both contact points "
            f"stay still, which leaves ${b}$: the spin about the axis through them, which hard fingers cannot stop. "
            f"SF: the spin is the rotation $\\omega_n$ about both normals, which soft fingers forbid: ${c}$.")


def _count_zero(n_contacts):
    """(n_PwoF, n_HF, n_SF) with n_contacts contacts and Σ l_i = 6: the count 6 − Σ l_i is 0."""
    models = ContactModel.PwoF, ContactModel.HF, ContactModel.SF
    for n_p in range(n_contacts + 1):
        for n_h in range(n_contacts + 1 - n_p):
            n_s = n_contacts - n_p - n_h
            if sum(k * m.l() for k, m in zip((n_p, n_h, n_s), models)) == 6:
                return (n_p, n_h, n_s)
    return None


def _count_explained(n_contacts):
    n_p, n_h, n_s = _count_zero(n_contacts)
    return (f"With the palm as ground, $N = 2$ and $J = {n_contacts}$: $F \\ge 6(2 - 1 - {n_contacts}) + "
            f"\\sum_i (6 - l_i) = 6 - \\sum_i l_i$. Zero needs $\\sum_i l_i = 6$ with $l_i \\in \\{{1, 3, 4\\}}$ "
            f"over {n_contacts} contacts: ${n_p}$ PwoF, ${n_h}$ HF, ${n_s}$ SF, the only choice. The count is a bound, "
            "not a mobility: six frictionless contacts on a sphere give 0, yet every normal passes through the "
            "centre and the sphere turns freely (lecture 2: dependent constraints).")


EXERCISES = [
    Exercise(
        key="03-default-frame", title="the default contact frame R_i for the given normal", kind="compute",
        compare="matrix",
        question=lambda n: (f"A contact has the unit normal $\\hat n_i = {_inline(n)}$ (pointing into the object). "
                            "Give the contact frame $R_i = [\\hat n_i\\ \\hat t_i\\ \\hat o_i]$ that the course's rule "
                            "builds (a 3 × 3 matrix)."),
        expected=_frame, explain=_frame_explained,
        params={"n": _NORMALS[0]}, draw=lambda rng: {"n": choice(rng, _NORMALS)}),
    Exercise(
        key="03-pwof-row", title="G_i^T of a frictionless contact in space", kind="derive", compare="matrix",
        question=lambda c, n: (f"A frictionless (PwoF) contact in space sits at $c_i = {_inline(c)}$ with the normal "
                               f"$\\hat n_i = {_inline(n)}$; the object's reference point is $p = 0$. Derive by hand "
                               "$G_i^T = H_i \\tilde G_i^T$ (1 × 6), the row that gives $v_{n,i}$ of the object from "
                               "its twist $\\nu = (v, \\omega)$."),
        expected=_pwof_row, explain=_pwof_explained,
        params={"c": (1, 2, 2), "n": (-r(2, 3), -r(1, 3), -r(2, 3))},
        draw=lambda rng: _inward(choice(rng, _POINTS), choice(rng, _NORMALS))),
    Exercise(
        key="03-pinched-ball", title="the ball's motions between two antipodal contacts, (PwoF, HF, SF)",
        kind="interpret", compare="ordered",
        question=("A ball is pinched between two fingertips at opposite ends of a diameter; the fingers are locked. "
                  "How many independent motions of the ball (twists ν) keep both contacts, when both are PwoF, both "
                  "HF, both SF? Give the three numbers and say which motions they are."),
        expected=_pinched_all, explain=_pinched_explained),
    Exercise(
        key="03-count-zero", title="(n_PwoF, n_HF, n_SF) that make the palm's count zero", kind="design",
        compare="ordered",
        question=lambda n_contacts: (
            f"An object rests on a fixed palm at {n_contacts} contacts and nothing else (no fingers). Seen as joints "
            "(a contact leaves $6 - l_i$ freedoms), the Grübler count is $F \\ge 6(N - 1 - J) + \\sum_i (6 - l_i)$ "
            "with the palm as ground. Choose the models of the contacts so that the count is exactly 0: give "
            "$(n_{\\mathrm{PwoF}}, n_{\\mathrm{HF}}, n_{\\mathrm{SF}})$. Does a count of 0 mean the object cannot move?"),
        expected=_count_zero, explain=_count_explained,
        params={"n_contacts": 3}, draw=lambda rng: {"n_contacts": choice(rng, (2, 3, 4, 6))}),
]
