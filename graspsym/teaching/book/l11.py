"""Lecture 11, second-order closure: the relative curvature form of held bodies, by hand and by graspsym."""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ...grasping.design_range import immobility_range
from ...grasping.grasp import Grasp
from ...grasping.immobilisation import Immobilisation, immobility
from ...hands.hand import Hand
from ...kinematics.contacts import Contact
from ...kinematics.curvature import Surface
from .. import models
from .core import Exercise
from .draw import choice, rational

TITLE = "Second-order closure"

R = sp.Rational


def _point(c) -> str:
    return "(" + ", ".join(sp.latex(x) for x in c) + ")"


# -- 11.1 the rectangle held at its side midpoints by round fingertips -------------------------------------

def _rectangle(a, b, r) -> Grasp:
    """The rectangle [−a, a] × [−b, b], fingertips of radius r at its side midpoints (right, top, left, bottom)."""
    tip, flat = Surface.disk(r), Surface.flat()
    data = [((a, 0), (-1, 0)), ((0, b), (0, -1)), ((-a, 0), (1, 0)), ((0, -b), (0, 1))]
    return Grasp(Hand([]), [Contact(c, n, "PwoF", name=f"finger {k + 1}", object_surface=flat, finger_surface=tip)
                            for k, (c, n) in enumerate(data)], p=(0, 0), name="rectangle at its side midpoints")


@lru_cache(maxsize=None)
def _rectangle_forms(a, b, r) -> tuple:
    """P(λ) for λ = (1, 0, 1, 0) and for λ = (0, 1, 0, 1), from the rays graspsym finds (scaled to those λ)."""
    res = immobility(_rectangle(a, b, r))
    out = []
    for want in ((1, 0, 1, 0), (0, 1, 0, 1)):
        want = sp.Matrix(want)
        for lam, form in zip(res.multipliers, res.forms):
            k = next(i for i in range(4) if want[i] != 0)
            if lam * want[k] == want * lam[k]:                 # the same ray
                out.append(sp.nsimplify(form[0, 0] * want[k] / lam[k]))
                break
    return tuple(out)


def _rectangle_question(a, b, r) -> str:
    return (f"The rectangle $[-{sp.latex(a)}, {sp.latex(a)}] \\times [-{sp.latex(b)}, {sp.latex(b)}]$ is held by "
            f"four frictionless fingers at the midpoints of its sides, $c_1 = ({sp.latex(a)}, 0)$, "
            f"$c_2 = (0, {sp.latex(b)})$, $c_3 = (-{sp.latex(a)}, 0)$, $c_4 = (0, -{sp.latex(b)})$, with round "
            f"fingertips of radius $r_f = {sp.latex(r)}$; $p$ is the centre. Give the relative curvature form $P$ "
            "(a number: $M$ is one-dimensional) for $\\lambda = (1, 0, 1, 0)$ and for $\\lambda = (0, 1, 0, 1)$, "
            "in that order, and say what they mean for the rectangle.")


def _rectangle_explained(a, b, r) -> str:
    pa, pb = _rectangle_forms(a, b, r)
    return ("All four normals pass through the centre: $\\operatorname{rank} W = 2$, $M$ is spanned by the turn "
            "$\\nu = (0, 0, 1)$ and $\\Lambda$ by $(1, 0, 1, 0)$ and $(0, 1, 0, 1)$. Every fingertip touches a flat "
            "side ($r_o \\to \\infty$), where the rule becomes $d_i'' = -(\\rho_i + r_f)\\,\\omega^2$: the fingers on the "
            f"sides $x = \\pm {sp.latex(a)}$ are at $\\rho = {sp.latex(a)}$, those on $y = \\pm {sp.latex(b)}$ at "
            f"$\\rho = {sp.latex(b)}$. So $P(1, 0, 1, 0) = 2({sp.latex(a)} + {sp.latex(r)}) = {sp.latex(pa)}$ and "
            f"$P(0, 1, 0, 1) = 2({sp.latex(b)} + {sp.latex(r)}) = {sp.latex(pb)}$. Either is positive: each pair of "
            "fingers alone already pushes into the turning rectangle, which is immobilised at second order "
            "(not at first: the turn is free there).")


# -- 11.2 a point finger on a turning disk -----------------------------------------------------------------

_RHO, _RO, _THETA = sp.symbols("rho r_o theta", positive=True)


def _disk_distance():
    """d(θ) for a point finger at the origin, the disk's centre at (0, r_o), turned by θ about (0, ρ)."""
    centre_turned = sp.Matrix([0, _RHO]) + sp.rot_axis3(-_THETA)[:2, :2] * sp.Matrix([0, _RO - _RHO])
    return sp.sqrt(sp.factor_terms(sp.trigsimp(sp.expand(centre_turned.dot(centre_turned))))) - _RO


def _disk_distance_test(answer):
    """Residuals: (d + r_o)² against the squared distance of the turned centre, and d(0) = 0 (the right root)."""
    if not isinstance(answer, sp.Expr):
        return None
    target = (_disk_distance() + _RO) ** 2
    return [sp.expand(sp.expand_trig((answer + _RO) ** 2 - target)),
            sp.nsimplify(answer.subs({_THETA: 0, _RHO: R(1, 3), _RO: 1}))]


def _disk_distance_explained() -> str:
    from ...kinematics.curvature import contact_hessian
    c = Contact((0, 0), (0, 1), "PwoF", object_surface=Surface.disk(_RO), finger_surface=Surface.point())
    h = sp.factor(contact_hessian(c, (0, _RHO))[2, 2])
    return ("Put the contact at the origin, $\\hat n = \\hat y$, the turn's centre at $O = (0, \\rho)$ and the disk's "
            "centre at $b = (0, r_o)$. After a turn by $\\theta$ about $O$ the centre is at $O + R(\\theta)(b - O)$, so "
            "$|b(\\theta) - c|^2 = \\rho^2 + (r_o - \\rho)^2 + 2\\rho(r_o - \\rho)\\cos\\theta "
            "= r_o^2 - 2\\rho(r_o - \\rho)(1 - \\cos\\theta)$, and the finger is a point: "
            f"$d(\\theta) = {sp.latex(_disk_distance())}$. With $1 - \\cos\\theta \\approx \\theta^2/2$ and "
            "$\\sqrt{r_o^2 - x} \\approx r_o - x/(2r_o)$, $d \\approx -\\rho(r_o - \\rho)\\,\\theta^2/(2r_o)$; with "
            f"$\\theta = \\omega t$, $d'' = {sp.latex(h)}\\,\\omega^2$ (the contact's $\\nu^T H \\nu$ for the turn, §2): the rule "
            "with $r_f = 0$. The finger is pushed in for $0 < \\rho < r_o$ (the turn's centre between the contact and "
            "the disk's centre), $d'' = 0$ at $\\rho = r_o$ (the disk turns about its own centre) and the disk lifts "
            "off beyond.")


# -- 11.3 a right triangle and its incircle ----------------------------------------------------------------

#: right triangles with integer sides and an integer inradius (legs a, b; hypotenuse c)
_TRIANGLES = ((3, 4, 5), (5, 12, 13), (6, 8, 10), (8, 15, 17), (7, 24, 25), (9, 12, 15), (20, 21, 29))


def _inradius(a, b, c):
    return sp.Rational(a + b - c, 2)


def _triangle_contacts(a, b, c) -> list:
    """The touch points of the incircle of the triangle (0, 0), (a, 0), (0, b) and the inward normals."""
    r = _inradius(a, b, c)
    n3 = (-R(b, c), -R(a, c))                                 # inward normal of the hypotenuse bx + ay = ab
    return [((r, 0), (0, 1)), ((0, r), (1, 0)), ((r - r * n3[0], r - r * n3[1]), n3)]


def _incircle_grasp(a, b, c, disk: bool) -> Grasp:
    r = _inradius(a, b, c)
    obj = Surface.disk(r) if disk else Surface.flat()
    return Grasp(Hand([]), [Contact(p, n, "PwoF", name=f"finger {k + 1}", object_surface=obj,
                                    finger_surface=Surface.point())
                            for k, (p, n) in enumerate(_triangle_contacts(a, b, c))], p=(r, r))


@lru_cache(maxsize=None)
def _incircle_forms(sides) -> tuple:
    """P for the triangle and for its incircle, both at λ = the side lengths (a, b, c)."""
    a, b, c = sides
    out = []
    for disk in (False, True):
        res = immobility(_incircle_grasp(a, b, c, disk))
        lam, form = res.multipliers[0], res.forms[0]
        out.append(sp.nsimplify(form[0, 0] * a / lam[0]))
    return tuple(out)


def _incircle_question(sides) -> str:
    a, b, c = sides
    r = _inradius(a, b, c)
    p3 = _triangle_contacts(a, b, c)[2][0]
    return (f"The right triangle $(0, 0)$, $({a}, 0)$, $(0, {b})$ and its inscribed disk (centre $({r}, {r})$, "
            f"radius ${r}$) are each held by three frictionless point fingers at $({r}, 0)$, $(0, {r})$ and "
            f"${_point(p3)}$, with the same inward normals. Which quantities of the first-order analysis are the "
            "same for the two bodies, and why? Give $P$ for the triangle and for the disk, in that order, both for "
            f"$\\lambda$ equal to the side lengths $({a}, {b}, {c})$, and the verdicts they give.")


def _incircle_explained(sides) -> str:
    a, b, c = sides
    r = _inradius(a, b, c)
    pt, pd = _incircle_forms(sides)
    return ("First order sees only the contact points and normals: the normal wrenches "
            "$w_i = [\\hat n_i;\\ (c_i - p) \\times \\hat n_i]$ are built from them alone, so $W$, "
            "$\\operatorname{rank} W = 2$, $M$ (the turns about the incentre, where the normals meet) and $\\Lambda$ "
            f"are the same. The side lengths times the inward normals sum to zero, so $\\lambda = ({a}, {b}, {c})$ "
            "balances them. The bodies differ in their curvature at the contacts ($\\kappa_o = 0$ on a side, "
            f"$1/{r}$ on the disk), which enters $H_i$ and so $P$. On the triangle every finger is at $\\rho = {r}$ "
            f"from the turn's centre on a flat side: $d_i'' = -{r}\\,\\omega^2$ and "
            f"$P = {r}({a} + {b} + {c}) = {sp.latex(pt)} > 0$ (twice the area): immobilised at second order with "
            f"three fingers. For the disk the turn's centre is its own centre of curvature ($\\rho = r_o = {r}$): "
            f"$d_i'' = 0$, $P = {sp.latex(pd)}$, undecided at second order; and the disk really turns in place, at "
            "every order.")


# -- 11.4 cupped fingertips pinching an ellipse -------------------------------------------------------------

_R_CUP = sp.Symbol("R", positive=True)


@lru_cache(maxsize=None)
def _pinch_interval(a, b) -> tuple:
    """The ends of the open interval of R where hollow fingertips of radius R immobilise the ellipse."""
    held = immobility_range(models.ellipse_pinch(Surface.hollow(_R_CUP), a, b), _R_CUP).where(
        Immobilisation.IMMOBILISED)
    return (held.start, held.end)


def _pinch_question(a, b) -> str:
    return (f"Two frictionless fingers with hollow (cupped) fingertips of radius $R$ pinch the ellipse "
            f"$x^2/{a**2} + y^2/{b**2} \\le 1$ at its tips $(\\pm {a}, 0)$. Choose $R$: for which $R$ is the ellipse "
            "immobilised at second order? Give the ends $(R_{\\min}, R_{\\max})$ of that interval, and say what "
            "happens at each end, beyond it, and with round (convex) fingertips.")


def _pinch_explained(a, b) -> str:
    lo, hi = _pinch_interval(a, b)
    ro = sp.Rational(b**2, a)
    mid = (lo + hi) / 2
    return (f"The tip's radius of curvature is $r_o = b^2/a = {sp.latex(ro)}$; a cup has $r_f = -R$, and the contact "
            "is consistent only if $\\kappa_o + \\kappa_f = 1/r_o - 1/R > 0$, i.e. $R > r_o$. Both normals lie on "
            "the $x$-axis, so $M$ is two-dimensional (sliding along $\\hat y$, turns about points of the axis) and "
            "$\\lambda = (1, 1)$. By symmetry $P$ is diagonal in (sliding, turn about the centre). Sliding gives "
            "$d'' = 1/(r_o - R) < 0$ per contact; the turn about the centre ($\\rho = a$ from each tip) gives "
            "$d'' = (a - R)(a - r_o)/(r_o - R)$, negative iff $R < a$. So "
            "$P = \\operatorname{diag}\\bigl(2/(R - r_o),\\ 2(a - R)(a - r_o)/(R - r_o)\\bigr)$ is positive definite iff "
            f"${sp.latex(lo)} < R < {sp.latex(hi)}$ (e.g. $R = {sp.latex(mid)}$). At $R = r_o$ the cup has the tip's "
            "curvature, $\\kappa_o + \\kappa_f = 0$, and the second-order contact model breaks down; at $R = a$ the cup's centre is the ellipse's "
            "centre and the tip turns inside it (undecided), a wider cup lets it escape. Convex fingertips never "
            "hold it: turns about distant points of the axis lift both tips.")


# -- 11.5 round fingertips on the roof ----------------------------------------------------------------------

_R_ROOF = sp.Symbol("r", positive=True)


def _roof(bottom, roof) -> Grasp:
    """The ellipse x² + y²/4 ≤ 1 under the roof 4y = 5 ± 3x: a fingertip of radius ``bottom`` at (0, −2) (0: a
    point) and fingertips of radius ``roof`` on the roof at (∓3/5, 4/5); p at the origin."""
    tip = lambda r: Surface.point() if r == 0 else Surface.disk(r)
    data = [((0, -2), (0, 1), Surface.disk(R(1, 2)), tip(bottom)),
            ((R(-3, 5), R(4, 5)), (R(3, 5), R(-4, 5)), Surface.flat(), tip(roof)),
            ((R(3, 5), R(4, 5)), (R(-3, 5), R(-4, 5)), Surface.flat(), tip(roof))]
    return Grasp(Hand([]), [Contact(c, n, "PwoF", name=f"finger {k + 1}", object_surface=o, finger_surface=f)
                            for k, (c, n, o, f) in enumerate(data)], p=(0, 0))


@lru_cache(maxsize=None)
def _roof_threshold(bottom):
    """The least radius of the roof fingertips above which the ellipse is immobilised at second order."""
    held = immobility_range(_roof(bottom, _R_ROOF), _R_ROOF).where(Immobilisation.IMMOBILISED)
    return held.start


def _roof_question(bottom) -> str:
    return ("The ellipse $x^2 + y^2/4 \\le 1$ under the roof of §6 escapes at second order when its three fingers are "
            f"points. Put a round fingertip of radius $r_b = {sp.latex(bottom)}$ below it at $(0, -2)$, and give the two "
            "roof fingers at $(\\mp\\tfrac35, \\tfrac45)$ round fingertips of radius $r$ (they stay clear of each other "
            "while $r \\le \\tfrac32$). Choose $r$: above which radius is the ellipse immobilised at second order? Why "
            "does a larger roof fingertip help, though it touches a flat face?")


def _roof_explained(bottom) -> str:
    r_star = _roof_threshold(bottom)
    d1 = sp.Rational(3, 2) * (2 + bottom) / (bottom + R(1, 2))
    return ("$W$ does not change with the fingertips: the turn about the origin is the only first-order free motion and "
            "$\\lambda = (8, 5, 5)$. Along it the bottom finger is at $\\rho = 2$ from the turn's centre on the ellipse's "
            "tip ($r_o = \\tfrac12$): the rule gives $d_1'' = (2 + r_b)(2 - \\tfrac12)/(r_b + \\tfrac12) = "
            f"{sp.latex(d1)}$ (per $\\omega^2$), with $r_b = {sp.latex(bottom)}$. The roof fingers sit on flat faces at "
            "$\\rho = 1$: $d_2'' = d_3'' = -(1 + r)$, a larger fingertip is pushed in deeper because its centre, at "
            "$\\rho = -r$, lies further from the turn's centre. So "
            f"$P = -\\sum_i \\lambda_i d_i'' = 10(1 + r) - 8 \\cdot {sp.latex(d1)}$, positive iff "
            f"$r > {sp.latex(r_star)}$: immobilised at second order above that radius, escaping below it, and "
            "undecided at second order exactly at it. The bottom fingertip matters: with a point finger there "
            f"($d_1'' = 6$) the least radius would be ${sp.latex(_roof_threshold(sp.Integer(0)))}$, and roof fingertips "
            "that large would overlap each other.")


EXERCISES = [
    Exercise(
        key="11-rectangle-fingertips", title="the relative curvature forms of the rectangle at its side midpoints",
        kind="compute", compare="ordered",
        question=_rectangle_question, expected=lambda a, b, r: _rectangle_forms(a, b, r),
        explain=_rectangle_explained,
        params={"a": sp.Integer(2), "b": sp.Integer(1), "r": R(1, 3)},
        draw=lambda rng: {"a": choice(rng, [sp.Integer(2), sp.Integer(3), R(3, 2)]),
                          "b": choice(rng, [sp.Integer(1), R(1, 2)]),
                          "r": rational(rng, R(1, 5), 2, denominators=(2, 3, 5))}),
    Exercise(
        key="11-point-on-disk", title="the distance of a point finger from a turning disk", kind="derive",
        compare="property",
        question=("A point finger touches a disk of radius $r_o$ at $c$. The disk turns by $\\theta$ about the point "
                  "$O$ at distance $\\rho$ from $c$ along the inward normal. Derive the distance $d(\\theta)$ between "
                  "the finger and the turned disk exactly, as a function of $\\theta$, $\\rho$ and $r_o$; expand it to "
                  "second order in $\\theta$ and compare with Rimon and Burdick's rule. For which $\\rho$ does the "
                  "turn push the finger in?"),
        expected=_disk_distance, explain=_disk_distance_explained, test=lambda answer: _disk_distance_test(answer)),
    Exercise(
        key="11-triangle-incircle", title="the triangle and its inscribed disk at second order", kind="interpret",
        compare="ordered",
        question=_incircle_question, expected=_incircle_forms, explain=_incircle_explained,
        params={"sides": (5, 12, 13)}, draw=lambda rng: {"sides": choice(rng, _TRIANGLES)}),
    Exercise(
        key="11-pinch-hollow", title="the radii of cupped fingertips that immobilise the pinched ellipse",
        kind="design", compare="ordered",
        question=_pinch_question, expected=_pinch_interval, explain=_pinch_explained,
        params={"a": sp.Integer(3), "b": sp.Integer(2)},
        draw=lambda rng: choice(rng, [{"a": sp.Integer(a), "b": sp.Integer(b)}
                                      for a in (2, 3, 4, 5) for b in range(1, a)])),
    Exercise(
        key="11-roof-fingertips", title="the roof fingertips' radius that immobilises the ellipse", kind="design",
        compare="value",
        question=_roof_question, expected=_roof_threshold, explain=_roof_explained,
        params={"bottom": sp.Integer(1)},
        # bottom fingertips for which the least roof radius is below 3/2 (the roof fingertips clear of each other)
        draw=lambda rng: {"bottom": choice(rng, [sp.Integer(1), R(3, 2), sp.Integer(2), sp.Integer(3)])}),
]
