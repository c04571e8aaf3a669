"""Object shapes that give contact normals: a sphere, a box and a cylinder, and grasps at fingertips.

A shape answers one question exactly: the unit normal *into the object* at a point of its surface
(``normal(point)``), after checking that the point is on the surface (exact numbers: exactly;
floats: to 1e-9 relative); ``direction(point)`` is the same check and a vector along that normal,
not yet divided by its length (what a rational normal is found from: dividing by an exact length
is where the radicals and their costly simplification come in).  :func:`grasp_at_tips` puts a
contact at every fingertip of a hand in a posture, with the shape's normals there: the way a
research hand is set on an object.

A sphere without a radius is the sphere about its centre through the point asked about: one
point is always on one.  Several contacts claim one surface only if they are equally far from the
centre, and :func:`grasp_at_tips` refuses fingertips that are not (the fingertips of a posture
seldom lie on one sphere).  SynGrasp's "spherical object", normals aimed at a centre whatever the
distances, is :class:`AimedAt`: it claims no surface and draws none.  Exact
normals bring the square roots of the distances; ``rational=ε`` replaces each by the rational
unit vector nearest to it within ε radians (its deviation is returned in ``Grasp.name``'s note
and checked), which keeps the engine in ℚ.

>>> Sphere((0, 0, 0), 5).normal((3, 4, 0)).T
Matrix([[-3/5, -4/5, 0]])
>>> Box((0, 0, 0), (1, 2, 3)).normal((1, 0, 0)).T
Matrix([[-1, 0, 0]])
"""
from __future__ import annotations

import math
import numbers

import sympy as sp

from ..errors import InputError, InputTypeError
from .._checks import ReadOnly, as_expr, as_matrix, as_values, as_vector, describe, substitute
from ..kinematics.contacts import Contact
from .grasp import Grasp
from ..algebra import is_zero
from ..hands.hand import Hand
from ..kinematics.spatial import unit_vector

__all__ = ["Sphere", "Box", "Cylinder", "AimedAt", "grasp_at_tips", "rational_direction"]


def _same(a, b, what: str) -> None:
    """a = b exactly (numbers), to 1e-9 relative (floats); symbols refused."""
    d = sp.expand(sp.sympify(a, strict=True) - b)
    if d.free_symbols:
        raise InputError(f"point: {what} needs numbers, got symbols {sorted(map(str, d.free_symbols))}")
    if d.has(sp.Float):
        if abs(float(d)) > 1e-9 * max(1.0, abs(float(b))):
            raise InputError(f"point: not on the surface ({what}: off by {float(d):.3g})")
    elif not is_zero(d):                                     # exact, in the engine's ring: no simplify()
        raise InputError(f"point: not on the surface ({what}: off by {d} ≈ {float(d):.3g})")


def _angle(value, name: str) -> float:
    """A positive, finite tolerance in radians, as a float."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real) or not 0 < float(value) < math.inf:
        raise InputTypeError(f"{name}: expected a positive number (radians), got {describe(value)}")
    return float(value)


def rational_direction(v, within: float) -> sp.Matrix:
    """A rational unit vector within ``within`` radians of the direction of ``v`` (3-vector of numbers).

    The inverse stereographic projection of a rational point is a rational unit vector; the point
    is the projection of v/‖v‖ rounded to finer and finer grids until the angle is small enough.
    """
    within = _angle(within, "within")
    x = [float(sp.N(c)) for c in as_vector(v, "v", 3)]
    n = math.sqrt(sum(c * c for c in x))
    if n == 0:
        raise InputError("v: expected a nonzero direction")
    u = [c / n for c in x]
    pole = -1 if u[2] > 0 else 1                         # project from the pole far from u
    s = [u[0] / (1 - pole * u[2]), u[1] / (1 - pole * u[2])]
    for digits in range(1, 12):
        a, b = (sp.Rational(round(c * 10 ** digits), 10 ** digits) for c in s)
        d = 1 + a * a + b * b
        w = sp.Matrix([2 * a / d, 2 * b / d, pole * (a * a + b * b - 1) / d])
        cos = sum(float(wi) * ui for wi, ui in zip(w, u))
        if math.acos(max(-1.0, min(1.0, cos))) <= within:
            return w
    raise InputError(f"within: no rational direction within {within} rad found with 11 digits")


class Sphere(ReadOnly):
    """A ball with ``center`` and ``radius`` (None: the sphere about ``center`` through the point asked
    about; :func:`grasp_at_tips` then needs every fingertip at one distance from the centre)."""

    def __init__(self, center, radius=None):
        self.center = as_vector(center, "center", 3)
        self.radius = None if radius is None else as_expr(radius, "radius")
        if self.radius is not None and self.radius.is_number and not self.radius > 0:
            raise InputError(f"radius: expected a length > 0, got {self.radius}")
        self._freeze()

    @classmethod
    def through(cls, points) -> "Sphere":
        """The sphere through four points not in one plane (exact for exact points): the one ball a
        grasp of four fingertips can hold with every tip on its surface.

        >>> s = Sphere.through([(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, 0, 1)])
        >>> s.center.T, s.radius
        (Matrix([[0, 0, 0]]), 1)
        """
        pts = [as_vector(q, f"points[{k}]", 3) for k, q in enumerate(points)] if hasattr(points, "__iter__") else []
        if len(pts) != 4:
            raise InputError(f"points: expected four points (a sphere through them is unique), got {len(pts)}")
        A = sp.Matrix([list(2 * (q - pts[0]).T) for q in pts[1:]])
        b = sp.Matrix([sp.expand(q.dot(q) - pts[0].dot(pts[0])) for q in pts[1:]])
        det = sp.expand(A.det())
        if det.free_symbols:
            raise InputError("points: a sphere through points is found from numbers; got symbols")
        if is_zero(det) if not det.has(sp.Float) else abs(float(det)) < 1e-12:
            raise InputError("points: the four points lie in one plane (or on one circle): no sphere, or many, "
                             "pass through them")
        centre = (A.adjugate() * b).applyfunc(lambda x: sp.radsimp(sp.expand(x) / det))
        d = centre - pts[0]
        return cls(centre, sp.sqrt(sp.radsimp(sp.expand(d.dot(d)))))

    def direction(self, point) -> sp.Matrix:
        d = self.center - as_vector(point, "point", 3)
        if self.radius is not None:
            _same(d.dot(d), self.radius ** 2, f"distance² from the centre vs radius² {self.radius ** 2}")
        return d

    def normal(self, point) -> sp.Matrix:
        return unit_vector(self.direction(point), "point", zero="point: at the shape's centre there is no normal")

    def drawing(self):
        return ("sphere", tuple(self.center), self.radius) if self.radius is not None else None


class AimedAt(ReadOnly):
    """Not a surface: every normal points at ``center``, whatever the distance (SynGrasp's spherical
    object).  The contacts it gives lie on no common rigid surface unless they happen to be equally far
    from the centre; use a :class:`Sphere` (with its radius) for a grasp of a ball.

    >>> AimedAt((0, 0, 0)).normal((0, 3, 4)).T
    Matrix([[0, -3/5, -4/5]])
    """

    def __init__(self, center):
        self.center = as_vector(center, "center", 3)
        self._freeze()

    def direction(self, point) -> sp.Matrix:
        return self.center - as_vector(point, "point", 3)

    def normal(self, point) -> sp.Matrix:
        return unit_vector(self.direction(point), "point", zero="point: at the centre there is no normal")


def _on_one_sphere(sphere: Sphere, tips: list, names: list):
    """The common distance of ``tips`` from a radius-less ``sphere``'s centre, or an InputError naming them."""
    d2 = [sp.expand((sphere.center - t).dot(sphere.center - t)) for t in tips]
    for t, d, k in zip(tips, d2, names):
        if d.free_symbols:
            raise InputError(f"shape: finger {k}'s tip depends on {sorted(map(str, d.free_symbols))} in this "
                             "posture: a sphere without a radius is checked at numbers")
    try:
        for d in d2[1:]:
            _same(d, d2[0], "")
    except InputError:
        far = ", ".join(f"{k} {math.sqrt(float(d)):.4g}" for k, d in zip(names, d2))
        raise InputError(f"shape: the fingertips are not on one sphere about {list(sphere.center)}: their distances "
                         f"from it are {far}. Give the radius of a sphere they lie on (Sphere(center, radius)), "
                         "a posture that puts them on one, or AimedAt(center) for normals aimed at the centre "
                         "with no surface claimed") from None
    return sp.sqrt(d2[0]) if not d2[0].has(sp.Float) else sp.Float(math.sqrt(float(d2[0])))


class Box(ReadOnly):
    """A box with ``center``, half-sizes ``half`` along its axes, and orientation ``R`` (columns: its axes)."""

    def __init__(self, center, half, R=None):
        self.center = as_vector(center, "center", 3)
        self.half = as_vector(half, "half", 3)
        self.R = sp.eye(3) if R is None else as_matrix(R, "R", (3, 3))
        self._freeze()

    def direction(self, point) -> sp.Matrix:
        return self.normal(point)                          # a face's normal is one of R's unit columns

    def normal(self, point) -> sp.Matrix:
        u = self.R.T * (as_vector(point, "point", 3) - self.center)
        faces = []
        for k in range(3):
            for side in (1, -1):
                d = sp.expand(u[k] - side * self.half[k])
                if d.free_symbols:
                    raise InputError("point: a box's face is found from numbers; got symbols")
                if (d == 0) or (d.has(sp.Float) and abs(float(d)) < 1e-9 * max(1.0, abs(float(self.half[k])))):
                    faces.append((k, side))
        if not faces:
            raise InputError(f"point: not on the box's surface (in box coordinates {list(u)}, half-sizes "
                             f"{list(self.half)})")
        if len(faces) > 1:
            raise InputError(f"point: on an edge or corner of the box (faces {faces}); give the normal yourself")
        k, side = faces[0]
        for j in range(3):
            if j != k and sp.N(abs(u[j]) - self.half[j]) > 1e-9:
                raise InputError(f"point: on the plane of a face but outside the box (coordinate {j}: {u[j]})")
        return -side * self.R[:, k]


class Cylinder(ReadOnly):
    """A cylinder: ``center``, unit ``axis``, ``radius`` and half-length ``half_length`` (None: unbounded)."""

    def __init__(self, center, axis, radius, half_length=None):
        self.center = as_vector(center, "center", 3)
        a = as_vector(axis, "axis", 3)
        self.axis = unit_vector(a, "axis")
        self.radius = as_expr(radius, "radius")
        self.half_length = None if half_length is None else as_expr(half_length, "half_length")
        self._freeze()

    def direction(self, point) -> sp.Matrix:
        u = as_vector(point, "point", 3) - self.center
        along = sp.expand(u.dot(self.axis))
        radial = u - along * self.axis
        r2 = sp.expand(radial.dot(radial))
        if self.half_length is not None and sp.N(abs(along) - self.half_length) > -1e-12 and \
                sp.N(r2 - self.radius ** 2) < -1e-12:
            _same(abs(along), self.half_length, "distance along the axis vs half-length")
            return -sp.sign(along) * self.axis                 # an end face: the unit axis
        _same(r2, self.radius ** 2, f"distance² from the axis vs radius² {self.radius ** 2}")
        return -radial

    def normal(self, point) -> sp.Matrix:
        return unit_vector(self.direction(point), "point", zero="point: on the cylinder's axis there is no normal")


def grasp_at_tips(hand: Hand, shape, model="HF", posture=None, fingers=None, symbolic: bool = True,
                  rational=None, name=None) -> Grasp:
    """A contact at the tip of each finger (or of ``fingers``, numbered from 1 or named), normals from
    ``shape`` at the tips in ``posture`` (a name of ``hand.postures`` or a substitution).

    symbolic=True: the contacts sit at the symbolic fingertips (J and G̃ keep every joint angle), with
    the posture's normals — the symbolic analysis of that grasp; False: the grasp at the posture.
    rational=ε: each normal replaced by a rational one within ε radians (see the module docstring).
    The object's reference point p is the shape's centre.  A :class:`Sphere` without a radius needs every
    tip at one distance from its centre (exactly; floats to 1e-9 relative) and is refused otherwise.
    """
    if not isinstance(hand, Hand):
        raise InputTypeError(f"hand: expected a Hand, got {describe(hand)}")
    if not hasattr(shape, "normal"):
        raise InputTypeError(f"shape: expected a Sphere, Box, Cylinder or AimedAt, got {describe(shape)}")
    if rational is not None:
        _angle(rational, "rational")
    if isinstance(posture, str) and posture not in hand.postures:
        raise InputError(f"posture: the hand has the postures {sorted(hand.postures)}, got {posture!r}")
    if not isinstance(posture, (str, dict, type(None))):
        raise InputTypeError(f"posture: expected a posture's name or a dict {{symbol: value}}, got {describe(posture)}")
    values = hand.posture(posture) if isinstance(posture, str) else as_values(dict(posture or {}), "posture")
    if not symbolic and values:
        hand, values = hand.subs(values), {}        # the hand in the posture: nothing symbolic is built
    picked = range(1, len(hand.fingers) + 1) if fingers is None else [hand._finger_at(k, "fingers") + 1 for k in fingers]
    models = [model] * len(picked) if isinstance(model, str) or not hasattr(model, "__iter__") else list(model)
    if len(models) != len(picked):
        raise InputError(f"model: expected one model or {len(picked)}, got {len(models)}")
    if isinstance(shape, Sphere) and shape.radius is None and picked:
        radius = _on_one_sphere(shape, [substitute(hand.fingers[k - 1].tip(), values) for k in picked],
                                [hand.fingers[k - 1].name or k for k in picked])
        drawing = ("sphere", tuple(shape.center), radius)
    else:
        drawing = shape.drawing() if hasattr(shape, "drawing") else None
    contacts = []
    for k, m in zip(picked, models):
        f = hand.fingers[k - 1]
        at = substitute(f.tip(), values)
        if rational is None:
            n = shape.normal(at)
        else:                                  # from the unnormalised direction: no radicals to simplify
            d = shape.direction(at) if hasattr(shape, "direction") else shape.normal(at)
            d = [float(sp.N(x)) for x in d]            # what rational_direction reads of it
            if math.hypot(*d) < 1e-12:
                raise InputError(f"shape: no normal at finger {k}'s tip {list(at)} (on the shape's centre or axis)")
            n = rational_direction(d, float(rational))
        contacts.append(Contact(f.tip() if symbolic else at, n, m, finger=k, link=f.n,
                                name=f"tip {f.name or k}"))
    g = Grasp(hand, contacts, p=shape.center, name=name or f"{hand.name or 'hand'} at its fingertips",
              shape=drawing)
    return g
