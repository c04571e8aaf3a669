"""The curvature of the two surfaces at a contact, and what it does to the contact at second order.

A :class:`Surface` is one body's surface at the contact point, to second order: a **point** (a
fingertip point, or a vertex of the object), or a smooth surface with its **curvature form** K
(the second fundamental form in the contact's tangent basis (t̂, ô); a number in the plane).

Sign convention (CONVENTIONS.md, "Curvature at a contact"): each body's curvature is positive
where its surface is **convex towards the other body**.  Near c, with z the coordinate along n̂
(into the object) and y ∈ the tangent plane, the object fills z ≥ ½ yᵀK_obj y and the finger
fills z ≤ −½ yᵀK_fgr y.  So a disk or sphere of radius r has curvature 1/r, a flat face 0, a
hollow (concave) fingertip of radius r has −1/r, and a point has infinite curvature.  The two
surfaces touch at one isolated point without overlapping near it iff **K_obj + K_fgr is positive
definite**; a pair for which it is not (a hollow fingertip more curved than the object, two flat
faces, a fingertip that fits its object exactly) is refused, and so is a point against a point
(no normal is defined there).

:func:`contact_hessian` is the second-order term of the contact's signed distance d (positive when
the bodies are apart) along an object motion with twist ν and twist acceleration ν̇ = (a, α) (a the
acceleration of the reference point p, α the angular acceleration), the finger held still:

    d(t) = t wᵀν + ½ t² (wᵀν̇ + νᵀ H ν) + O(t³),   valid where wᵀν = 0,

w the contact's normal wrench (the f_n column of G).  With u = Tᵀ(v + ω × (c − p)) the tangential
velocity of the object at c, ψ = Tᵀ(n̂ × ω) its rate of tilt and S = K_fgr + K_obj:

    νᵀHν = n̂·(ω × (ω × (c − p))) + uᵀK_fgr u − (ψ + K_fgr u)ᵀ S⁻¹ (ψ + K_fgr u)

(point finger: n̂·(ω×(ω×r)) + uᵀK_obj u − 2ψᵀu; vertex of the object: n̂·(ω×(ω×r)) + uᵀK_fgr u).
For a rotation ω about a point at distance ρ along n̂ from c in the plane this is Rimon and Burdick's
ω² (ρ + r_f)(ρ − r_o)/(r_f + r_o), r_f, r_o the radii of curvature (Rimon & Burdick, "Mobility of
bodies in contact I", IEEE Trans. Robot. Autom. 14(5), 1998).  A screw motion exp(tν) has
ν̇ = (ω × v, 0) (:func:`screw_acceleration`).

>>> import sympy as sp
>>> r = sp.Symbol("r", positive=True)
>>> Surface.disk(r).k, Surface.hollow(r).k, Surface.flat().k, Surface.point().is_point
(1/r, -1/r, 0, True)
>>> Surface.disk(-1)
Traceback (most recent call last):
...
graspsym.errors.InputError: r: a radius is positive (a disk of radius r has curvature 1/r > 0), got -1; a concave (hollow) surface of radius r is Surface.hollow(r), curvature -1/r
"""
from __future__ import annotations

import sympy as sp
from sympy.printing.defaults import Printable

from .._checks import ReadOnly, as_expr, as_matrix, as_values, as_vector, describe, substitute, vanishes
from ..errors import InputError, InputTypeError

__all__ = ["Surface", "tangent_forms", "contact_hessian", "screw_acceleration", "relative_curvature"]


class Surface(ReadOnly, Printable):
    """One body's surface at a contact, to second order (read-only; build with the class methods).

    ``is_point``: a point (infinite curvature: a fingertip point or the object's vertex); otherwise
    ``k`` (isotropic curvature, a number or expression; None when anisotropic) or the anisotropic
    ``principal`` = (k₁ along ``direction``, k₂ across it).  Signs: convex towards the other body
    positive, concave negative, flat 0.
    """

    def __init__(self, kind, k=None, principal=None, direction=None, label=""):
        self.kind, self.k, self.principal, self.direction, self.label = kind, k, principal, direction, label
        self._freeze()

    @property
    def is_point(self) -> bool:
        return self.kind == "point"

    @classmethod
    def point(cls) -> "Surface":
        """A point: a point fingertip, or a vertex of the object (infinite curvature)."""
        return cls("point", label="point")

    @classmethod
    def flat(cls) -> "Surface":
        """A flat face (curvature 0)."""
        return cls("smooth", k=sp.Integer(0), label="flat")

    @classmethod
    def disk(cls, r) -> "Surface":
        """A convex disk (plane) or sphere (space) of radius ``r`` > 0: curvature 1/r."""
        r = _radius(r, "r")
        return cls("smooth", k=1 / r, label=f"radius {r}")

    sphere = disk

    @classmethod
    def hollow(cls, r) -> "Surface":
        """A concave (hollow) disk or sphere of radius ``r`` > 0, cupping the other body: curvature −1/r."""
        r = _radius(r, "r", hollow=True)
        return cls("smooth", k=-1 / r, label=f"hollow, radius {r}")

    @classmethod
    def curved(cls, k) -> "Surface":
        """An isotropic surface of signed curvature ``k`` (convex > 0, concave < 0, flat 0)."""
        return cls("smooth", k=as_expr(k, "k"), label=f"curvature {as_expr(k, 'k')}")

    @classmethod
    def cylinder(cls, r, axis) -> "Surface":
        """A convex cylinder of radius ``r`` > 0 whose axis runs along ``axis`` (in {N}, tangent at the
        contact): curvature 0 along the axis, 1/r across it.  Spatial contacts only."""
        r = _radius(r, "r")
        return cls("smooth", principal=(sp.Integer(0), 1 / r), direction=_direction(axis, "axis"),
                   label=f"cylinder, radius {r}")

    @classmethod
    def principal_curvatures(cls, k1, k2, direction) -> "Surface":
        """An anisotropic surface: curvature ``k1`` along ``direction`` (in {N}, tangent at the contact)
        and ``k2`` across it.  Spatial contacts only."""
        return cls("smooth", principal=(as_expr(k1, "k1"), as_expr(k2, "k2")),
                   direction=_direction(direction, "direction"), label=f"curvatures {k1}, {k2}")

    def subs(self, values: dict) -> "Surface":
        """The same surface with symbols replaced (radii checked again by the caller's contact)."""
        if self.is_point:
            return self
        values = as_values(values)                      # a value is never a string: subs would parse (and run) it
        k = None if self.k is None else substitute(sp.sympify(self.k, strict=True), values)
        pr = None if self.principal is None else tuple(substitute(sp.sympify(x, strict=True), values)
                                                       for x in self.principal)
        return Surface(self.kind, k, pr, self.direction, self.label)

    def moved(self, Rm) -> "Surface":
        """The same surface after the rotation ``Rm`` of the whole grasp (its direction turns with it)."""
        if self.direction is None:
            return self
        return Surface(self.kind, self.k, self.principal, sp.ImmutableMatrix(Rm * self.direction), self.label)

    def form(self, n, T, planar: bool):
        """K in the tangent basis T = [t̂ ô] (2x2; planar 1x1 along t̂), or None for a point."""
        if self.is_point:
            return None
        if self.k is not None:
            return sp.Matrix([[self.k]]) if planar else self.k * sp.eye(2)
        if planar:
            raise InputError(f"surface: a {self.label} has two principal curvatures; in the plane a surface has "
                             "one (use Surface.disk, .hollow, .flat or .curved)")
        d = self.direction
        if not vanishes(d.dot(n)):
            raise InputError(f"surface: the direction {list(d)} of the {self.label} must lie in the tangent plane "
                             f"at the contact (orthogonal to n̂ = {list(n)}), got d·n̂ = {sp.expand(d.dot(n))}")
        k1, k2 = self.principal
        P = sp.eye(3) - n * n.T
        Kw = k2 * P + (k1 - k2) * (d * d.T) / d.dot(d)
        return (T.T * Kw * T).applyfunc(sp.cancel)

    def _sympystr(self, printer) -> str:
        return self.label

    def _latex(self, printer) -> str:
        if self.is_point:
            return r"\text{point}"
        if self.k is not None:
            return r"\kappa = %s" % printer.doprint(self.k)
        return r"\kappa = (%s, %s)" % tuple(printer.doprint(x) for x in self.principal)


def _radius(r, name: str, hollow: bool = False) -> sp.Expr:
    r = as_expr(r, name)
    what = "a concave (hollow) surface of radius r has curvature −1/r" if hollow else \
        "a disk of radius r has curvature 1/r > 0"
    if r.is_zero:
        raise InputError(f"{name}: a radius 0 is a point: use Surface.point(), got {r}")
    if r.is_number:
        if r.is_positive is False or (r.is_real and r < 0):
            tail = "; a convex one is Surface.disk(r)" if hollow else \
                "; a concave (hollow) surface of radius r is Surface.hollow(r), curvature -1/r"
            raise InputError(f"{name}: a radius is positive ({what}), got {r}{tail}")
        return r
    if r.is_positive is not True:
        raise InputError(f"{name}: a radius must be positive, and {r} is not known to be: declare its symbols "
                         f"positive (sympy.Symbol('{sorted(map(str, r.free_symbols))[0]}', positive=True)); "
                         "a concave surface is Surface.hollow(r)")
    return r


def _direction(d, name: str) -> sp.ImmutableMatrix:
    v = as_vector(d, name, 3)
    if all(vanishes(x) for x in v):
        raise InputError(f"{name}: expected a nonzero direction, got {list(v)}")
    return sp.ImmutableMatrix(v)


def tangent_forms(object_surface, finger_surface, n, R, planar: bool) -> tuple:
    """``(K_obj, K_fgr)`` in the tangent basis of the contact frame R = [n̂ t̂ ô] (None for a point),
    after the checks: both are Surfaces, not both points, and K_obj + K_fgr positive definite
    (decided exactly for numbers; refused when provably not, kept as a condition when it depends
    on symbols).

    >>> tangent_forms(Surface.disk(2), Surface.point(), sp.Matrix([1, 0, 0]), sp.eye(3), planar=True)
    (Matrix([[1/2]]), None)
    """
    for s, name in ((object_surface, "object_surface"), (finger_surface, "finger_surface")):
        if not isinstance(s, Surface):
            raise InputTypeError(f"{name}: expected a graspsym Surface (Surface.point(), .flat(), .disk(r), "
                                 f".hollow(r), …), got {describe(s)}")
    if object_surface.is_point and finger_surface.is_point:
        raise InputError("object_surface, finger_surface: a point against a point is not a smooth contact (no "
                         "normal is defined there): one of the two surfaces must be smooth")
    R = R if isinstance(R, sp.MatrixBase) else as_matrix(R, "R", (3, 3))
    T = R[:, 1:2] if planar else R[:, 1:3]
    KB = object_surface.form(n, T, planar)
    KA = finger_surface.form(n, T, planar)
    if KA is not None and KB is not None:
        _check_pair(KB + KA, object_surface, finger_surface)
    return KB, KA


def _check_pair(S, obj, fgr) -> None:
    """K_obj + K_fgr must be positive definite: refuse what is provably not."""
    minors = [S[0, 0]] if S.rows == 1 else [S[0, 0], sp.cancel(S.det())]
    for m in minors:
        m = sp.cancel(m)
        if m.is_number and not m.is_positive or m.is_nonpositive:
            why = ("the finger fits the object exactly (a conforming contact, not an isolated point)"
                   if m.is_zero else "the two surfaces overlap near the contact point")
            raise InputError(f"object_surface, finger_surface: the object ({obj}) and the finger ({fgr}) cannot touch "
                             f"at one point: K_obj + K_fgr must be positive definite, and it is not ({why}); a hollow "
                             "fingertip must be less curved than the object it cups, and two flat faces meet along "
                             "a line or a face")


def relative_curvature(KB, KA):
    """The contact's relative curvature (the curvature of the configuration-space obstacle for
    translations): K_fgr (K_fgr + K_obj)⁻¹ K_obj; for a point finger K_obj, for a vertex K_fgr.
    In the plane 1/(r_f + r_o).

    >>> relative_curvature(sp.Matrix([[1]]), sp.Matrix([[sp.Rational(1, 2)]]))     # r_o = 1, r_f = 2: 1/3
    Matrix([[1/3]])
    """
    KB, KA = (K if K is None or isinstance(K, sp.MatrixBase) else as_matrix(K, name)
              for K, name in ((KB, "KB"), (KA, "KA")))
    if KA is None:
        return KB
    if KB is None:
        return KA
    return (KA * (KA + KB).inv() * KB).applyfunc(sp.cancel)


def screw_acceleration(nu, planar: bool) -> sp.Matrix:
    """ν̇ of the screw motion exp(tν): (ω × v, 0); in the plane (−ω v_y, ω v_x, 0).

    The same second-order kinematics as the mechanisms' test (:mod:`graspsym.kinematics.mobility`, whose
    body point p accelerates by ω ẑ × v − ω² p along exp(sξ), twist at the origin), here referred to the
    reference point of the twist.

    >>> screw_acceleration([1, 0, 2], planar=True).T              # turning at ω = 2 while sliding along x̂
    Matrix([[0, 2, 0]])
    """
    nu = nu if isinstance(nu, sp.MatrixBase) else as_vector(nu, "nu", (3, 6))
    if planar:
        vx, vy, w = nu
        return sp.Matrix([-w * vy, w * vx, 0])
    v, w = nu[:3, 0], nu[3:, 0]
    return sp.Matrix.vstack(w.cross(v), sp.zeros(3, 1))


def contact_hessian(contact, p) -> sp.Matrix:
    """H with d'' = wᵀν̇ + νᵀHν for the contact's signed distance (module docstring), twists at ``p``.

    ``contact`` carries ``object_surface`` and ``finger_surface``; H is 3x3 in the plane
    ((v_x, v_y, ω)), 6x6 in space ((v, ω)), symmetric.  Meaningful on wᵀν = 0 only.

    >>> from graspsym import Contact
    >>> side = Contact((1, 0), (-1, 0), "PwoF", object_surface=Surface.flat(), finger_surface=Surface.point())
    >>> contact_hessian(side, (0, 0))[2, 2]          # a point on a flat side at distance 1: d'' = −ω²
    -1
    """
    if not hasattr(contact, "curvature_forms"):          # (Contact itself imports this module)
        raise InputTypeError(f"contact: expected a Contact, got {describe(contact)}")
    if contact.object_surface is None:
        who = f"contact {contact.name!r}" if contact.name else "contact"
        raise InputError(f"{who}: carries no curvature; build it with object_surface= and finger_surface= "
                         "(Surface.point(), .flat(), .disk(r), .hollow(r), …)")
    KB, KA = contact.curvature_forms()
    n3, c3 = sp.Matrix(contact.n), sp.Matrix(contact.c)
    from .spatial import embed_point
    r = c3 - embed_point(as_vector(p, "p", (2, 3)))
    if contact.planar:
        t = sp.Matrix(contact.t)
        b = sp.Matrix([t[0], t[1], -t[0] * r[1] + t[1] * r[0]])       # u = bᵀν (t̂·(v + ω ẑ × r))
        c = sp.Matrix([0, 0, -1])                                      # ψ = t̂·(n̂ × ω ẑ) = −ω
        Om = sp.zeros(3, 3)
        Om[2, 2] = -(n3.dot(r))                                        # n̂·(ω × (ω × r)) = −ω² n̂·r
        B, C = b.T, c.T
    else:
        from .spatial import skew
        T = sp.Matrix(contact.R)[:, 1:3]
        B = T.T * sp.Matrix.hstack(sp.eye(3), -skew(r))                # u = Tᵀ(v − r × ω)
        C = T.T * sp.Matrix.hstack(sp.zeros(3, 3), skew(n3))           # ψ = Tᵀ(n̂ × ω)
        Om = sp.zeros(6, 6)
        Om[3:, 3:] = (n3 * r.T + r * n3.T) / 2 - n3.dot(r) * sp.eye(3)
    if KA is None:                                                     # a point fingertip
        H = Om + B.T * KB * B - (B.T * C + C.T * B)
    elif KB is None:                                                   # a vertex of the object
        H = Om + B.T * KA * B
    else:
        X = C + KA * B
        H = Om + B.T * KA * B - X.T * (KA + KB).inv() * X
    return H.applyfunc(sp.cancel)
