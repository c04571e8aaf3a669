"""Lecture 8, form and force closure: thresholds of friction, a soft contact on the basketball, four contacts."""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ...algebra import nullspace, rank
from ...grasping.closure import form_closure
from ...grasping.friction import friction_threshold
from .. import models
from .core import Exercise
from .draw import choice, unit_point

TITLE = "Form and force closure"


def _threshold(point):
    return friction_threshold(models.disk_two_contacts(point)).mu


def _inline(point) -> str:
    return "(" + ", ".join(sp.latex(x) for x in point) + ")"


def _threshold_explained(point) -> str:
    a, b = point
    d = (a + 1, b)                                       # the chord from (−1, 0) to the second contact
    return (f"The one internal force is the squeeze along the chord from $(-1, 0)$ to ${_inline(point)}$, "
            f"direction ${_inline(d)}$; against the normal $\\hat x$ at the first contact it leans by "
            f"$\\tan\\theta = {sp.latex(abs(d[1]) / d[0])}$, and by the same angle at the second (a chord meets "
            "the circle at equal angles at its two ends): force closure iff "
            f"$\\mu > {sp.latex(_threshold(point))}$.")


# -- 8.2: where closure is lost, as the second contact moves round the disk ---------------------------------

_t = sp.Symbol("t", positive=True)


def _moving_threshold():
    point = ((1 - _t ** 2) / (1 + _t ** 2), 2 * _t / (1 + _t ** 2))
    return friction_threshold(models.disk_two_contacts(point)).mu


def _moving_explained() -> str:
    return ("The chord from $(-1, 0)$ to $c_2$ has direction $c_2 - c_1 = \\bigl(2/(1 + t^2),\\ 2t/(1 + t^2)\\bigr)"
            " \\propto (1, t)$, so it leans from the normal $\\hat x$ at $c_1$ by $\\tan\\theta = t$ (and by the "
            "same angle at $c_2$). The squeeze along the chord is the one internal force; it lies strictly inside "
            f"both cones iff $\\mu > t$: $\\mu^* = {sp.latex(_moving_threshold())}$ (and $|t|$ in the lower half, by symmetry). Closure is lost where the "
            "second contact is $2\\arctan\\mu$ from the point $(1, 0)$ opposite the first; as $t \\to 0$ (antipodal "
            "contacts) any $\\mu > 0$ will do.")


# -- 8.3: a soft contact on the basketball ---------------------------------------------------------------------

#: which contact of the basketball is the soft finger, and how the question names it
_SOFT = {"palm": ("SF", "HF"), "finger": ("HF", "SF")}


@lru_cache(maxsize=None)
def _soft_ball(soft):
    return models.basketball_palming(_SOFT[soft])


@lru_cache(maxsize=None)
def _soft_squeeze(soft):
    """The one internal force of the grasp with a soft contact, and where in λ the soft and the hard contact's
    components start (the soft one's torsion m_n is its fourth)."""
    g = _soft_ball(soft)
    basis = nullspace(g.G).basis
    if len(basis) != 1:
        raise AssertionError(f"the basketball with a soft {soft} has {len(basis)} internal forces, not one")
    d = basis[0]
    d = d if d[0] > 0 else -d
    starts = [sum(c.l for c in g.contacts[:k]) for k in range(g.nc)]
    i = 0 if soft == "palm" else 1
    return d, starts[i], starts[1 - i]


def _soft_thresholds(soft):
    d, at_soft, _ = _soft_squeeze(soft)
    if d[at_soft + 3] != 0:
        raise AssertionError("the squeeze of the basketball carries a torsion: the threshold is no longer a pair")
    mu = friction_threshold(_soft_ball(soft), mu_torsion=sp.Integer(1)).mu
    return (mu, sp.Integer(0))


def _soft_question(soft) -> str:
    other = "finger" if soft == "palm" else "palm"
    return ("The basketball of lectures 5 and 7: the unit ball centred at $p = (0, 0, 0)$, the palm touching it at "
            "$c_1 = (0, 0, 1)$ with $\\hat n_1 = -\\hat z$, the finger at $c_2 = (\\sqrt 3/2, 0, 1/2)$ with "
            "$\\hat n_2 = -c_2$. With two hard fingers it is in force closure for no $\\mu$. Now make the "
            f"{soft}'s contact a soft finger, with torsional friction $\\mu_\\tau$ (the cone of lecture 7, §2), and "
            f"keep the {other}'s a hard finger, both with friction $\\mu$. For which $\\mu$ and $\\mu_\\tau$ "
            "is it in force closure? Answer with $(\\mu^*, \\mu_\\tau^*)$: closure exactly when $\\mu > \\mu^*$ "
            "and $\\mu_\\tau > \\mu_\\tau^*$.")


def _soft_explained(soft) -> str:
    g = _soft_ball(soft)
    c1, c2 = (c.c for c in g.contacts)
    i = 0 if soft == "palm" else 1
    n = g.contacts[i].n
    chord = c2 - c1
    along = sp.expand(chord.dot(n)) / sp.sqrt(sp.expand(chord.dot(chord)))
    d, _, j = _soft_squeeze(soft)
    mu, mu_t = _soft_thresholds(soft)
    lean = sp.sqrt(d[j + 1] ** 2 + d[j + 2] ** 2) / d[j]                 # at the hard contact: (f_n, f_t, f_o)
    hard = rank(models.basketball_palming(("HF", "HF")).G)
    k = i + 1
    return (f"With two hard fingers $\\operatorname{{rank}} G = {hard}$: nothing resists the spin about the "
            "line $c_1 c_2$ (lecture 5, §1), since forces at $c_1$ and $c_2$ have no moment about it. The soft "
            f"contact adds its torsion $m_{{n,{k}}}$, a moment about $\\hat n_{k}$, and the unit vector along the "
            f"chord has the component ${sp.latex(along)} \\ne 0$ along $\\hat n_{k}$: that spin would twist the "
            f"soft contact, and $m_{{n,{k}}}$ resists it. Now $\\operatorname{{rank}} G = {rank(g.G)}$ with "
            f"{g.G.cols} components, so $N(G)$ has one internal force, the squeeze along the chord, "
            f"$\\lambda = {sp.latex(d.T, mat_str='smallmatrix', mat_delim='[')}$: its torsion is 0. It leans from "
            f"both normals as before (tangential ${sp.latex(lean)}$ times normal), so it lies strictly inside the "
            f"cones iff $\\mu > {sp.latex(mu)}$, and any $\\mu_\\tau > 0$ does for the torsion: "
            f"$(\\mu^*, \\mu_\\tau^*) = ({sp.latex(mu)}, {sp.latex(mu_t)})$. With $\\mu_\\tau = 0$ the contact is a "
            f"hard finger again and the spin is free; with $\\mu > {sp.latex(mu)}$ and $\\mu_\\tau > 0$ the grasp "
            "resists every wrench, a moment about the chord included.")


# -- 8.4: four contacts on the square ---------------------------------------------------------------------------

def _four(left, bottom, answer):
    return models.square_side_contacts(left, answer[0], bottom, answer[1])


def _four_test(answer, left, bottom):
    if not isinstance(answer, (list, tuple)) or len(answer) != 2:
        return None
    try:
        right, top = (sp.Rational(sp.nsimplify(x)) for x in answer)
    except (TypeError, ValueError, AttributeError):
        return None
    if not (-1 < right < 1 and -1 < top < 1):                # on a side, not at a corner
        return None
    return [0 if form_closure(_four(left, bottom, (right, top))).holds else 1]


def _four_example(left, bottom):
    """A right answer (offsets in [−½, ½]): the right contact ¼ above the left one (below it when the left one
    is low), the top one ¼ from the bottom one the same way, so that right − left and bottom − top have
    opposite signs."""
    q = sp.Rational(1, 4) if left >= 0 else -sp.Rational(1, 4)
    return (left + q, bottom + q)


def _four_explained(left, bottom) -> str:
    right, top = _four_example(left, bottom)
    r = form_closure(_four(left, bottom, (right, top)))
    s, u, y, x = sp.symbols("s u y_r x_t")
    balance = s * (y - left) + u * (bottom - x)
    return ("The four normals push along $+\\hat x$, $-\\hat x$, $+\\hat y$, $-\\hat y$; balance of forces needs "
            "$f_{n,1} = f_{n,2} = s$ and $f_{n,3} = f_{n,4} = u$. Their moments about the centre are "
            f"${sp.latex(-left * s)}$ (left), $y_r\\,s$ (right), ${sp.latex(bottom * u)}$ (bottom) and $-x_t\\,u$ (top), "
            f"so ${sp.latex(balance)} = 0$ with $s, u > 0$: the two brackets "
            "must be nonzero and of opposite signs (both zero: nothing resists a turn, rank $G = 2$; the same "
            "sign: no positive balance, and the square escapes, as the pinwheel does). For example "
            f"$y_r = {sp.latex(right)}$, $x_t = {sp.latex(top)}$, balanced by $\\lambda = {sp.latex(r.forces.T, mat_str='smallmatrix', mat_delim='[')}$: "
            "first-order form closure with four contacts, the fewest in the plane.")


def _offset(rng):
    return choice(rng, [-sp.Rational(1, 2), sp.Integer(0), sp.Rational(1, 2)])


EXERCISES = [
    Exercise(
        key="08-disk-threshold", title="the threshold μ* for force closure of two hard fingers on the disk",
        kind="compute", compare="value",
        question=lambda point: (f"Two hard fingers hold the unit disk (centre $p = (0, 0)$) at $(-1, 0)$ and "
                                f"${_inline(point)}$. Find the threshold $\\mu^*$: the pair is in force closure "
                                "exactly when $\\mu > \\mu^*$."),
        expected=_threshold, explain=_threshold_explained,
        params={"point": (sp.Rational(4, 5), sp.Rational(3, 5))},
        # the second contact where the threshold is at most 2 (not next to the first contact)
        draw=lambda rng: {"point": unit_point(rng, lambda a, b: b / (1 + a) <= 2)}),
    Exercise(
        key="08-disk-threshold-formula", title="the threshold μ*(t) as the second contact moves round the disk",
        kind="derive", compare="value",
        question=("Keep the first finger at $(-1, 0)$ and put the second at the rational point "
                  "$\\bigl((1 - t^2)/(1 + t^2),\\ 2t/(1 + t^2)\\bigr)$ of the unit circle, $t > 0$ (the upper half). Derive "
                  "$\\mu^*(t)$ by hand, and say where on the circle closure is lost for a given $\\mu$."),
        expected=_moving_threshold, explain=_moving_explained),
    Exercise(
        key="08-soft-palm", title="the friction a soft contact needs to hold the basketball in force closure",
        kind="interpret", compare="ordered",
        question=_soft_question, expected=_soft_thresholds, explain=_soft_explained,
        params={"soft": "palm"}, draw=lambda rng: {"soft": choice(rng, ["palm", "finger"])}),
    Exercise(
        key="08-four-contacts", title="four frictionless contacts that hold the square", kind="design",
        compare="property", test=_four_test,
        question=lambda left, bottom: (
            "The square $[-1, 1]^2$ has a frictionless contact on its left side at "
            f"${_inline((-1, left))}$ and one on its bottom side at ${_inline((bottom, -1))}$, normals into the "
            "square. Place a third on the right side at $(1, y_r)$ and a fourth on the top side at $(x_t, 1)$ "
            "so that the four are in form closure (to first order). Answer with $(y_r, x_t)$."),
        expected=_four_example, explain=_four_explained,
        params={"left": sp.Rational(1, 2), "bottom": -sp.Rational(1, 2)},
        draw=lambda rng: {"left": _offset(rng), "bottom": _offset(rng)}),
]
