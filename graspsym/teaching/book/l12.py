"""Lecture 12, optimal contact forces: the least squeeze and the largest margin."""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ...errors import InternalError
from ...grasping.friction import friction_threshold, squeeze_to_hold
from ...grasping.grasp import Grasp
from ...grasping.optimal_forces import optimal_forces
from ...grasping.statics import equilibrium
from ...hands.hand import Hand
from ...kinematics.contacts import Contact
from .. import models
from .core import Exercise
from .draw import choice

TITLE = "Optimal contact forces"

_WEIGHT = (0, 0, -1, 0, 0, 0)
_HALF = sp.Rational(1, 2)


@lru_cache(maxsize=None)
def _hand():
    return models.three_finger_sphere("HF")


def _round_margin(w, mu, closed):
    """The round cones' largest margin (Clarabel) must agree with the closed form ``closed``, or the book is wrong."""
    r = optimal_forces(_hand(), w, mu, f_max=1)
    if abs(float(r.margin) - float(closed)) > 1e-6:
        raise InternalError(f"lecture 12: the closed form {closed} of the margin disagrees with the solver's "
                            f"{float(r.margin):.8f} for w_ext = {w}, mu = {mu}")
    return r


# 12.1 (compute): the push along x ----------------------------------------------------------------------------

def _push(p):
    return (p, 0, -1, 0, 0, 0)


def _push_margin(p):
    """t* = f_max − √((mg/3)² + (p/√3)²)/μ: fingers 2, 3 carry the push, f_t = ∓p/√3 (solver-checked)."""
    t = 1 - sp.sqrt(sp.Rational(1, 9) + p ** 2 / 3) / _HALF
    _round_margin(_push(p), _HALF, t)
    return t


def _push_question(p) -> str:
    return (f"Lecture 6's three-finger hand (§4) holds its weight $mg = 1$ and a horizontal push along $x$, "
            f"$w_\\mathrm{{ext}} = ({sp.latex(p)}, 0, -1, 0, 0, 0)$, with $\\mu = \\tfrac12$ and "
            "$f_\\mathrm{max} = 1$. "
            "Compute the largest margin $t^\\star$ with the round cones and the optimal forces. Which force "
            "components carry the push? From the forces, find the exact value of $t^\\star$.")


def _push_explained(p) -> str:
    t = _push_margin(p)
    r = optimal_forces(_hand(), _push(p), _HALF, f_max=1)
    ft = sp.radsimp(p / sp.sqrt(3))
    return ("Finger 1's tangent $\\hat t_1 = (0, -1, 0)$ is perpendicular to the push; fingers 2 and 3 have "
            "$\\hat t_2 = (\\tfrac{\\sqrt3}{2}, \\tfrac12, 0)$, $\\hat t_3 = (-\\tfrac{\\sqrt3}{2}, \\tfrac12, 0)$. "
            f"The numerical optimum has $f_{{t,2}} = -f_{{t,3}} \\approx {float(r.forces[4]):.4f}$, that is "
            f"$f_{{t,2}} = -{sp.latex(ft)}$: the two add ${sp.latex(-p)}$ along $x$, cancel along $y$, and their moments about the "
            "centre cancel; every finger still carries a third of the weight along $\\hat o_k$, "
            "$f_{o,k} = \\tfrac13$, and pushes $f_{n,k} = f_\\mathrm{max} = 1$. Fingers 2 and 3 limit the margin: "
            f"$\\mu(1 - t) \\ge \\sqrt{{\\tfrac19 + {sp.latex(ft ** 2)}}}$, so "
            f"$t^\\star = {sp.latex(t)} \\approx {float(t):.5f}$ (numerically: ${float(r.margin):.5f}$).")


# 12.2 (derive): the basketball with the finger at the equator ------------------------------------------------

_MU = sp.Symbol("mu", positive=True)


@lru_cache(maxsize=None)
def _equator():
    """(μ*, least Σ f_n as a function of μ, in units of m g) with the finger at c_2 = (1, 0, 0)."""
    g = Grasp(Hand([]), [Contact((0, 0, 1), (0, 0, -1), "HF"), Contact((1, 0, 0), (-1, 0, 0), "HF")], p=(0, 0, 0))
    ft = friction_threshold(g)
    lam = equilibrium(g, _WEIGHT).particular + squeeze_to_hold(g, _WEIGHT, _MU) * ft.internal
    return ft.mu, sp.factor(sp.radsimp(lam[0] + lam[3]))


def _equator_explained() -> str:
    mu_star, total = _equator()
    return ("The weight acts along the $z$-axis through $c_1$; about $c_1$ the finger's force has no moment, so "
            "it acts along the chord: $F_2 = a(-1, 0, 1)/\\sqrt2$, $45°$ from $\\hat n_2$, and "
            f"$\\mu^* = \\tan 45° = {sp.latex(mu_star)}$. The palm pushes $F_1 = (0, 0, mg) - F_2$: normal force "
            "$a/\\sqrt2 - mg$, tangential $a/\\sqrt2$, inside its cone when $a/\\sqrt2 \\ge mg\\,\\mu/(\\mu - 1)$. "
            "The finger's normal force is $a/\\sqrt2$, so $\\sum_i f_{n,i} = 2a/\\sqrt2 - mg$, least at "
            f"$\\sum_i f_{{n,i}}^\\star = {sp.latex(total)}\\,mg$; at $\\mu = 2$ that is "
            f"${sp.latex(total.subs(_MU, 2))}\\,mg$ (the exact linear program with 16-edge pyramids gives the same).")


# 12.3 (interpret): which contact is about to slip ------------------------------------------------------------

@lru_cache(maxsize=None)
def _ball_optimum(mu):
    """The basketball's least-squeeze forces with friction ``mu``: the 16-edge pyramids touch the round cones in
    the directions the forces lean (t̂_1, ô_2), so the exact LP gives the round optimum."""
    x = optimal_forces(models.basketball_palming(), _WEIGHT, mu, objective="squeeze", cones="inner", edges=16).forces
    ratios = [sp.radsimp(sp.sqrt(x[3 * i + 1] ** 2 + x[3 * i + 2] ** 2) / x[3 * i]) for i in (0, 1)]
    spare = [sp.radsimp(x[3 * i] - sp.sqrt(x[3 * i + 1] ** 2 + x[3 * i + 2] ** 2) / mu) for i in (0, 1)]
    return x, ratios, spare


def _mg(x) -> str:
    """``x`` times m g as inline LaTeX: "mg", "3\\,mg", "(2 + \\sqrt{3})\\,mg"."""
    if x == 1:
        return "mg"
    body = sp.latex(x)
    return (body if x.is_Rational else f"\\left({body}\\right)") + "\\,mg"


def _slip_question(mu) -> str:
    return (f"At the basketball's least squeeze for $\\mu = {sp.latex(mu)}$, which contact is on the boundary of its "
            "cone? How much normal force could the other contact lose before it slips (in units of $mg$)? What "
            "happens if the hand applies exactly these forces and the friction at the palm turns out a little lower "
            f"than ${sp.latex(mu)}$? Answer: (the contact on the boundary, the other's spare normal force).")


def _slip(mu):
    """(the contact on the boundary of its cone, the other's spare normal force in units of mg)."""
    _, _, spare = _ball_optimum(mu)
    if spare[0] != 0 or not spare[1].is_positive:
        raise InternalError(f"lecture 12: at mu = {mu} the palm should be on its cone's boundary, the finger "
                            f"inside; the spare normal forces are {spare}")
    return 1, spare[1]


def _slip_explained(mu) -> str:
    x, ratios, spare = _ball_optimum(mu)
    a = sp.radsimp(2 * mu / (mu - sp.sqrt(3)))
    return (f"The least squeeze makes the chord force $a$ as small as the palm's cone allows, $a = {_mg(a)}$ "
            f"(the basketball above), so contact {_slip(mu)[0]}, the palm, ends on its boundary: "
            f"$\\|(f_{{t,1}}, f_{{o,1}})\\|/f_{{n,1}} = {sp.latex(ratios[0])} = \\mu$. The finger's force lies "
            f"along the chord, $60°$ from its normal: ratio ${sp.latex(ratios[1])}$, inside any cone with "
            f"$\\mu > \\sqrt3$. Its normal force is $f_{{n,2}} = {_mg(sp.radsimp(x[3]))}$ and it could lose "
            f"$f_{{n,2}} - \\|(f_{{t,2}}, f_{{o,2}})\\|/\\mu = {_mg(spare[1])}$, whatever $\\mu$ is: "
            "$f_{n,2} = a/2$ and its tangential force is $\\tfrac{\\sqrt3}{2}a$ with "
            "$a(\\mu - \\sqrt3) = 2\\mu\\,mg$. With the palm's friction a little lower the palm's force lies "
            "outside its cone: the palm slips and the ball is not held. The least squeeze has no margin at the "
            "palm; a hand that wants robustness asks for the largest margin instead, or squeezes harder, which "
            "keeps every contact strictly inside.")


# 12.4 (design): friction for a twisted load ------------------------------------------------------------------

def _twist_mu(mz, t):
    """The least μ with t* ≥ t: from t* = f_max − √((mg)² + m_z²)/(3μ), checked against the solver."""
    mu = sp.radsimp(sp.sqrt(1 + mz ** 2) / (3 * (1 - t)))
    _round_margin((0, 0, -1, 0, 0, mz), mu, t)
    return mu


def _twist_question(mz, t) -> str:
    return (f"Lecture 6's three-finger hand (§4) must hold its weight ($mg = 1$) and a twisting moment "
            f"$m_z = {sp.latex(mz)}$ with a margin $t^\\star \\ge {sp.latex(t)}$, with $f_\\mathrm{{max}} = 1$. What "
            "friction coefficient must the fingertips have at least?")


def _twist_explained(mz, t) -> str:
    mu = _twist_mu(mz, t)
    lo = optimal_forces(_hand(), (0, 0, -1, 0, 0, mz), float(mu) * 0.98, f_max=1, numeric=True).margin
    hi = optimal_forces(_hand(), (0, 0, -1, 0, 0, mz), float(mu) * 1.02, f_max=1, numeric=True).margin
    return ("By the symmetry of the grasp every finger carries a third of the weight along $\\hat o_k$ and a third of "
            "the twist along $\\hat t_k$, with $f_{n,k} = f_\\mathrm{max}$: "
            f"$t^\\star = 1 - \\sqrt{{1 + m_z^2}}/(3\\mu)$. $t^\\star \\ge {sp.latex(t)}$ holds when "
            f"$\\mu \\ge \\sqrt{{1 + {sp.latex(mz ** 2)}}}/(3 \\cdot {sp.latex(1 - t)}) = {sp.latex(mu)} \\approx "
            f"{float(mu):.4f}$. The numerical optimum confirms it: 2 % below this $\\mu$ the margin is ${float(lo):.4f}$, "
            f"2 % above it ${float(hi):.4f}$.")


EXERCISES = [
    Exercise(
        key="12-push-margin", title="the largest margin of the three-finger hand under a horizontal push",
        kind="compute", compare="value",
        question=_push_question, expected=_push_margin, explain=_push_explained,
        params={"p": sp.Rational(3, 10)},
        # small pushes: every finger stays at f_max and fingers 2, 3 limit the margin (t* > 0)
        draw=lambda rng: {"p": choice(rng, [sp.Rational(1, 10), sp.Rational(1, 5), sp.Rational(3, 10),
                                            sp.Rational(2, 5)])}),
    Exercise(
        key="12-equator-squeeze",
        title="μ* and the least squeeze of the basketball held at the equator, as a function of μ",
        kind="derive", compare="ordered",
        question=("Move the basketball's fingertip to the equator, $c_2 = (1, 0, 0)$, $\\hat n_2 = (-1, 0, 0)$, "
                  "keeping the palm at $c_1 = (0, 0, 1)$, $\\hat n_1 = (0, 0, -1)$ (both hard fingers, the load its "
                  "weight). Derive $\\mu^*$ and the least squeeze $\\sum_i f_{n,i}^\\star$ (in units of $mg$) as a "
                  "function of $\\mu$, "
                  "and evaluate it at $\\mu = 2$. Answer: $\\mu^*$ and $\\sum_i f_{n,i}^\\star(\\mu)$, in that order."),
        expected=_equator, explain=_equator_explained),
    Exercise(
        key="12-ball-slip", title="which contact of the basketball is about to slip at the least squeeze",
        kind="interpret", compare="ordered",
        question=_slip_question, expected=_slip,
        explain=_slip_explained,
        # the palm's cone can hold the ball only for μ > √3
        params={"mu": sp.Integer(2)},
        draw=lambda rng: {"mu": choice(rng, [sp.Integer(2), sp.Rational(5, 2), sp.Integer(3), sp.Integer(4)])}),
    Exercise(
        key="12-twist-friction", title="the least friction coefficient for the twisted load with a given margin",
        kind="design", compare="value",
        question=_twist_question, expected=_twist_mu, explain=_twist_explained,
        params={"mz": sp.Integer(1), "t": sp.Rational(1, 10)},
        # margins below f_max, twists up to twice the weight
        draw=lambda rng: {"mz": choice(rng, [sp.Rational(1, 2), sp.Integer(1), sp.Rational(3, 2), sp.Integer(2)]),
                          "t": choice(rng, [sp.Rational(1, 10), sp.Rational(1, 5), sp.Rational(1, 4)])}),
]
