"""Second-order mobility along one motion: does an object motion that is free at first order penetrate,
separate or stay undecided once the curvature of the surfaces is counted?

Every contact is taken frictionless (as in form closure): contact i has the signed distance
d_i (positive when apart) and its normal wrench w_i (the f_n column of G, n̂ into the object), so
that along an object path with twist ν and twist acceleration ν̇ (fingers still)

    d_i(t) = t w_iᵀν + ½ t² (w_iᵀν̇ + νᵀH_iν) + O(t³)

(:func:`graspsym.kinematics.curvature.contact_hessian` gives H_i from the two surfaces' curvature).
A twist with w_iᵀν < 0 for some i penetrates at first order; with every w_iᵀν > 0 it separates.
Otherwise the contacts with w_iᵀν = 0 (the *active* ones, I) decide at second order, and the path's
second-order term ν̇ is free to choose: the same first-order twist can be followed along the screw
exp(tν) (ν̇ = (ω × v, 0)) or along a curved path.  Exactly (Farkas' lemma, Motzkin's transposition):

* **separates at second order** iff some ν̇ gives w_iᵀν̇ + νᵀH_iν > 0 for every i ∈ I: a path that
  leaves every contact (the certificate is that ν̇);
* **penetrates at second order** iff there are multipliers μ ≥ 0 on I with Σ μ_i w_i = 0 and
  Σ μ_i νᵀH_iν < 0: then every path with this twist penetrates some contact (certificate: μ);
* **undecided at second order** otherwise: the best path keeps some contact at distance o(t²), and a
  third-order analysis would be needed.

Both are exact linear programs in the field of the data (:func:`graspsym.algebra.lp.feasible`).
The *contact-by-contact screw reading* evaluates each d_i'' along the screw alone; it can report a
penetration where a curved path escapes (Rimon & Burdick, "Mobility of bodies in contact—I/II",
IEEE Trans. Robot. Autom. 14(5), 1998: the second-order test is coordinate-invariant only in its
multiplier form Σ μ_i H_i; each H_i alone depends on the choice of ν̇).  :func:`second_order_motion`
gives both.
"""
from __future__ import annotations

import enum
import numbers

import sympy as sp
from sympy.printing.defaults import Printable

from .._checks import ReadOnly, as_instance, as_vector, describe
from ..algebra.entries import has_floats
from ..algebra.lp import LPError, feasible, sign
from ..errors import InputError, InputTypeError
from ..kinematics.curvature import contact_hessian, screw_acceleration
from ..printing.display import latex
from .grasp import Grasp
from .squeeze import _offsets, _primitive

__all__ = ["MotionVerdict", "SecondOrderMotion", "second_order_motion", "normal_wrenches", "hessians",
           "check_outline"]


class MotionVerdict(enum.Enum):
    """What an object motion does to the contacts, at the first order that decides."""

    PENETRATES_FIRST_ORDER = "penetrates at first order"
    SEPARATES_FIRST_ORDER = "separates at first order"
    PENETRATES = "penetrates at second order"
    SEPARATES = "separates at second order"
    UNDECIDED = "undecided at second order"

    def __str__(self) -> str:
        return self.value


def normal_wrenches(grasp: Grasp) -> sp.Matrix:
    """W: the f_n columns of G (each contact's normal wrench w_i = [n̂_i; (c_i − p) × n̂_i], planar 3 x k).

    >>> from graspsym import models
    >>> normal_wrenches(models.square_four_fingers())[:, 0].T       # the finger on the side x = 1 pushes along −x̂
    Matrix([[-1, 0, 0]])
    """
    as_instance(grasp, Grasp, "grasp")
    return sp.Matrix.hstack(*[grasp.G[:, k] for k in _offsets(grasp)])


def hessians(grasp: Grasp, contacts=None) -> list:
    """H_i of every contact (or of the contacts numbered from 0 in ``contacts``), twists at the grasp's p.

    >>> from graspsym import models
    >>> [H[2, 2] for H in hessians(models.disk_three_fingers())]   # turning a disk about its centre: d'' = 0
    [0, 0, 0]
    """
    as_instance(grasp, Grasp, "grasp")
    n = len(grasp.contacts)
    idx = range(n) if contacts is None else contacts
    if not isinstance(idx, (list, tuple, range)) or not all(
            isinstance(i, numbers.Integral) and not isinstance(i, bool) and 0 <= i < n for i in idx):
        raise InputTypeError(f"contacts: expected a list of contact indices 0..{n - 1}, got {describe(contacts)}")
    return [contact_hessian(grasp.contacts[i], grasp.p) for i in idx]


def check_outline(grasp: Grasp) -> None:
    """Refuse contacts whose declared object surface contradicts the grasp's outline (``shape``): a corner of a
    polygon is not smooth (the object's surface there is a point), its sides are flat, a circle of radius r
    has curvature 1/r.  Contacts off the outline are not checked.

    >>> from graspsym import models
    >>> check_outline(models.square_four_fingers())                 # midpoints of straight sides, declared flat
    """
    shape = as_instance(grasp, Grasp, "grasp").shape
    if shape is None or shape[0] not in ("polygon", "circle"):
        return
    for k, c in enumerate(grasp.contacts):
        s = c.object_surface
        if s is None:
            continue
        x = sp.Matrix(c.point())
        if shape[0] == "circle":
            centre, r = sp.Matrix(shape[1]), sp.sympify(shape[2])
            if sp.cancel((x - centre).dot(x - centre) - r**2) == 0 and (s.is_point or s.k is None or
                                                                       sp.cancel(s.k - 1 / r) != 0):
                raise InputError(f"contacts[{k}]: the contact lies on the outline's circle of radius {r}, whose "
                                 f"curvature is 1/{r}, but its object surface is declared {s}: use Surface.disk({r})")
            continue
        pts = [sp.Matrix(v) for v in shape[1]]
        if any(x == v for v in pts):
            if not s.is_point:
                raise InputError(f"contacts[{k}]: the contact {list(x)} is a corner of the outline, where the object's "
                                 f"boundary is not smooth; declare object_surface=Surface.point() (a vertex against a "
                                 f"smooth fingertip) or move the contact into a side, got {s}")
            continue
        for a, b in zip(pts, pts[1:] + pts[:1]):
            e, d = b - a, x - a
            if sp.cancel(e[0] * d[1] - e[1] * d[0]) == 0 and 0 < sp.cancel(d.dot(e) / e.dot(e)) < 1:
                if s.is_point or s.k is None or s.k != 0:
                    raise InputError(f"contacts[{k}]: the contact {list(x)} lies inside a straight side of the "
                                     f"outline, but its object surface is declared {s}: use Surface.flat()")


def _quad(H, nu) -> sp.Expr:
    return sp.cancel((nu.T * H * nu)[0])


class SecondOrderMotion(ReadOnly, Printable):
    """The answer of :func:`second_order_motion` for one twist ν (at the grasp's p).

    Attributes
    ----------
    twist : Matrix — ν
    verdict : MotionVerdict
    first : tuple — w_iᵀν, contact by contact (> 0 leaves, 0 active, < 0 penetrates)
    active : tuple — the active contacts (numbered from 1)
    curvature : dict — contact (from 1) → νᵀH_iν, for the active ones
    screw : dict — contact → d_i'' along the screw exp(tν): w_iᵀ(ω × v, 0) + νᵀH_iν
    screw_verdict : MotionVerdict — the contact-by-contact reading along the screw
    acceleration : Matrix or None — ν̇ of a path that leaves every active contact (separates), or
        one that keeps every d_i'' ≥ 0 (undecided)
    multipliers : Matrix or None — μ ≥ 0 over the active contacts with Σ μ_i w_i = 0 and
        Σ μ_i νᵀH_iν < 0 (penetrates)
    """

    def __init__(self, grasp, twist, verdict, first, curvature, screw, acceleration, multipliers):
        self.grasp, self.twist, self.verdict, self.first = grasp, twist, verdict, tuple(first)
        self.active = tuple(i + 1 for i, v in enumerate(first) if sign(v) == 0)
        self.curvature, self.screw = curvature, screw
        self.acceleration, self.multipliers = acceleration, multipliers
        self.screw_verdict = _screw_verdict(verdict, screw)
        self._freeze()

    @property
    def readings_differ(self) -> bool:
        """Do the screw reading and the exact (curved-path) reading disagree?"""
        return self.screw_verdict is not self.verdict

    def second_order(self, contact: int) -> sp.Expr:
        """d_i'' of the certificate path (ν̇ = ``acceleration``) at an active ``contact`` (from 1)."""
        if self.acceleration is None:
            raise InputError("contact: this motion has no certificate path (it penetrates or is decided at first "
                             "order)")
        if isinstance(contact, bool) or not isinstance(contact, numbers.Integral) or contact not in self.curvature:
            raise InputError(f"contact: expected an active contact (numbered from 1): one of {sorted(self.curvature)}, "
                             f"got {describe(contact)}")
        w = normal_wrenches(self.grasp)[:, contact - 1]
        return sp.cancel((w.T * self.acceleration)[0] + self.curvature[contact])

    def reason(self) -> str:
        v = self.verdict
        if v is MotionVerdict.PENETRATES_FIRST_ORDER:
            bad = [i + 1 for i, x in enumerate(self.first) if sign(x) < 0]
            return f"ν = {list(self.twist)} penetrates contact{'s' * (len(bad) > 1)} {_join(bad)} at first order"
        if v is MotionVerdict.SEPARATES_FIRST_ORDER:
            return f"ν = {list(self.twist)} leaves every contact at first order"
        head = f"ν = {list(self.twist)} rolls or slides at contacts {_join(self.active)}: "
        if v is MotionVerdict.SEPARATES:
            return head + f"the path with ν̇ = {list(self.acceleration)} leaves every one at second order"
        if v is MotionVerdict.PENETRATES:
            return head + (f"every path with this twist penetrates one (multipliers μ = {list(self.multipliers)}: "
                           "Σ μ_i w_i = 0 and Σ μ_i νᵀH_iν < 0)")
        return head + "no path leaves them all at second order, and none must penetrate: third order decides"

    def _sympystr(self, printer) -> str:
        lines = [self.reason()]
        if self.screw:
            lines.append("contact by contact along the screw exp(tν): " + ", ".join(
                f"d{i}'' = {printer.doprint(s)}" for i, s in self.screw.items()) + f" — {self.screw_verdict}")
            if self.readings_differ:
                lines.append(f"  the readings differ: the screw {self.screw_verdict}, but the motion {self.verdict}")
        return "\n".join(lines)

    def _latex(self, printer) -> str:
        parts = [r"\nu = %s:\ \text{%s}" % (latex(self.twist.T), self.verdict.value)]
        if self.screw:
            parts.append(r"\text{along the screw } e^{t\nu}:\ " + r",\ ".join(
                r"d_{%d}'' = %s" % (i, latex(s)) for i, s in self.screw.items()) + r"\ (\text{%s})" % self.screw_verdict)
        if self.acceleration is not None and self.verdict is MotionVerdict.SEPARATES:
            parts.append(r"\text{a curved path that leaves every contact: } \dot\nu = %s" % latex(self.acceleration.T))
        if self.multipliers is not None:
            parts.append(r"\mu = %s:\ \textstyle\sum_i \mu_i w_i = 0,\ \sum_i \mu_i \nu^T H_i \nu < 0"
                         % latex(self.multipliers.T))
        return r"\begin{array}{l}" + r"\\ ".join(parts) + r"\end{array}"


def _join(items) -> str:
    return ", ".join(map(str, items))


def _screw_verdict(verdict, screw) -> MotionVerdict:
    if not screw:
        return verdict
    signs = [sign(s) for s in screw.values()]
    if min(signs) < 0:
        return MotionVerdict.PENETRATES
    return MotionVerdict.SEPARATES if min(signs) > 0 else MotionVerdict.UNDECIDED


def _twist(grasp, twist) -> sp.Matrix:
    if not isinstance(grasp, Grasp):
        raise InputTypeError(f"grasp: expected a Grasp, got {describe(grasp)}")
    d = 3 if grasp.planar else 6
    nu = as_vector(twist, "twist", d)
    if has_floats(nu) or nu.free_symbols:
        raise InputError(f"twist: expected exact numbers (second-order verdicts are exact), got {list(nu)}")
    if all(x == 0 for x in nu):
        raise InputError("twist: expected a nonzero twist, got zero")
    return nu


def second_order_motion(grasp: Grasp, twist) -> SecondOrderMotion:
    """Penetrates, separates or undecided: the exact second-order verdict of one object twist.

    Parameters
    ----------
    grasp : Grasp — exact, every active contact carrying its surfaces (``object_surface`` and
        ``finger_surface`` of its :class:`Contact`); friction ignored
    twist : 3-vector (planar: v_x, v_y, ω) or 6-vector (v, ω), at the grasp's reference point p

    Returns
    -------
    SecondOrderMotion
        with the certificate of its verdict, and the contact-by-contact screw reading beside it.

    >>> from graspsym import models
    >>> m = second_order_motion(models.square_four_fingers(), [0, 0, 1])    # turn the square about its centre
    >>> m.verdict, m.screw
    (<MotionVerdict.PENETRATES: 'penetrates at second order'>, {1: -1, 2: -1, 3: -1, 4: -1})
    """
    nu = _twist(grasp, twist)
    check_outline(grasp)
    W = normal_wrenches(grasp)
    first = [sp.cancel((W[:, i].T * nu)[0]) for i in range(W.cols)]
    signs = [sign(v) for v in first]
    if min(signs) < 0:
        return SecondOrderMotion(grasp, nu, MotionVerdict.PENETRATES_FIRST_ORDER, first, {}, {}, None, None)
    if min(signs) > 0:
        return SecondOrderMotion(grasp, nu, MotionVerdict.SEPARATES_FIRST_ORDER, first, {}, {}, None, None)
    I = [i for i, s in enumerate(signs) if s == 0]
    H = dict(zip(I, hessians(grasp, I)))
    h = {i: _quad(H[i], nu) for i in I}
    _exact(h)
    acc = screw_acceleration(nu, grasp.planar)
    screw = {i + 1: sp.cancel((W[:, i].T * acc)[0] + h[i]) for i in I}
    curvature = {i + 1: h[i] for i in I}
    WI = W[:, I]
    hv = [h[i] for i in I]
    nudot = _leaving(WI, hv)
    if nudot is not None:
        return SecondOrderMotion(grasp, nu, MotionVerdict.SEPARATES, first, curvature, screw, nudot, None)
    mu = _blocking(WI, hv)
    if mu is not None:
        full = sp.zeros(W.cols, 1)
        for k, i in enumerate(I):
            full[i] = mu[k]
        return SecondOrderMotion(grasp, nu, MotionVerdict.PENETRATES, first, curvature, screw, None, full)
    return SecondOrderMotion(grasp, nu, MotionVerdict.UNDECIDED, first, curvature, screw, _keeping(WI, hv), None)


def _exact(h) -> None:
    floats = [i + 1 for i, v in h.items() if has_floats(sp.Matrix([v]))]
    if floats:
        raise InputError(f"grasp: the curvature at contact {floats[0]} has floating-point numbers; second order is "
                         "decided exactly: give radii as exact numbers (sympy.Rational('…'), sympy.nsimplify)")
    bad = [i + 1 for i, v in h.items() if v.free_symbols]
    if bad:
        sym = sorted(map(str, h[bad[0] - 1].free_symbols))
        raise InputError(f"grasp: the curvature at contact {bad[0]} depends on the symbols {sym}; substitute values "
                         "(grasp.at({...})), or ask graspsym.immobilisation.immobility_range for the whole range")


def _lp(A, b):
    try:
        return feasible(A, b)
    except LPError as exc:
        raise InputError(f"grasp: {exc}") from exc


def _leaving(WI, h):
    """ν̇ with w_iᵀν̇ + h_i > 0 for every active i, or None: x± (ν̇ = (x⁺ − x⁻)/s), s ≥ 0, slacks σ ≥ 0 with
    W_Iᵀ(x⁺ − x⁻) + s h − σ = 1 (s = 0: a Gordan direction g with W_Iᵀg ≥ 1, scaled up)."""
    n, k = WI.shape
    A = sp.Matrix.hstack(WI.T, -WI.T, sp.Matrix(h), -sp.eye(k))
    r = _lp(A, [1] * k)
    if not r.feasible:
        return None
    x = sp.Matrix(r.x)
    g, s = x[:n, 0] - x[n:2 * n, 0], x[2 * n]
    if sign(s) > 0:
        return (g / s).applyfunc(sp.cancel)
    c = 1 + max([0] + [-v for v in h if sign(v) < 0], key=lambda v: sp.N(v, 30))
    return (c * g).applyfunc(sp.cancel)


def _blocking(WI, h):
    """μ ≥ 0 with W_I μ = 0 and hᵀμ = −1, or None."""
    n, k = WI.shape
    A = sp.Matrix.vstack(WI, sp.Matrix([h]))
    r = _lp(A, [0] * n + [-1])
    return _primitive(sp.Matrix(r.x)) if r.feasible else None


def _keeping(WI, h):
    """ν̇ with w_iᵀν̇ + h_i ≥ 0 for every active i (exists when nothing blocks: Farkas)."""
    n, k = WI.shape
    A = sp.Matrix.hstack(WI.T, -WI.T, -sp.eye(k))
    r = _lp(A, [-v for v in h])
    if not r.feasible:                                  # pragma: no cover - excluded by Farkas' lemma
        raise InputError("internal error: no path keeps the active contacts at second order")
    x = sp.Matrix(r.x)
    return (x[:n, 0] - x[n:2 * n, 0]).applyfunc(sp.cancel)
