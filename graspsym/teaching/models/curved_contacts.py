"""Bodies held by frictionless fingers whose curvature matters (lecture 11, second-order closure).

Every contact carries its two surfaces (:class:`graspsym.kinematics.curvature.Surface`): the
object's (flat, a disk of radius r, …) and the fingertip's (a point, a disk of radius r, a hollow).
The geometry is rational throughout, so every verdict is exact.

* :func:`square_four_fingers` — the square at its side midpoints: free at first order (it may turn),
  immobilised at second order;
* :func:`disk_three_fingers` — a disk held through its centre: never immobilised;
* :func:`triangle_three_fingers` — the 3-4-5 triangle at its incircle's touch points (three fingers
  where first order needs four), or its inscribed disk with the same contacts;
* :func:`roof_ellipse` — a body every screw motion of which penetrates, but which escapes along a
  curved path;
* :func:`ellipse_pinch` — an ellipse pinched at its tips by two fingers of a chosen fingertip;
* :func:`tetrahedron_four_fingers`, :func:`cube_six_fingers`, :func:`sphere_four_fingers` — spatial.

>>> from graspsym import rank
>>> rank(square_four_fingers().G), rank(triangle_three_fingers().G)
(2, 2)
"""
from __future__ import annotations

import sympy as sp

from ..._checks import as_expr, as_positive_int, as_real
from ...grasping.grasp import Grasp
from ...hands.hand import Hand
from ...kinematics.contacts import Contact
from ...kinematics.curvature import Surface

__all__ = ["square_four_fingers", "disk_three_fingers", "triangle_three_fingers", "roof_ellipse", "roof_outline",
           "ellipse_pinch", "ellipse_outline", "tetrahedron_four_fingers", "cube_six_fingers", "sphere_four_fingers"]

R = sp.Rational


def _fingertip(radius, name: str = "radius") -> Surface:
    """A point for radius 0, else a convex disk (sphere) of that radius; a Surface is used as given."""
    if isinstance(radius, Surface):
        return radius
    return Surface.point() if as_expr(radius, name) == 0 else Surface.disk(radius)


def _contacts(data, finger, names=None) -> list:
    return [Contact(c, n, "PwoF", name=(names[k] if names else f"finger {k + 1}"), object_surface=obj,
                    finger_surface=finger) for k, (c, n, obj) in enumerate(data)]


def square_four_fingers(radius=0) -> Grasp:
    """The square [−1, 1]² held by four frictionless fingers at its side midpoints, p at the centre.

    ``radius``: the fingertips' radius (0: point fingers), or a :class:`Surface`.  Every normal passes
    through the centre, so at first order the square may turn (rank W = 2, the free motions are the
    turns ν = (0, 0, ω)); each fingertip sits at distance 1 from the centre on a flat side, and a turn by
    θ pushes it (1 + r)(1 − cos θ) into the side: immobilised at second order.
    """
    flat = Surface.flat()
    data = [((1, 0), (-1, 0), flat), ((0, 1), (0, -1), flat), ((-1, 0), (1, 0), flat), ((0, -1), (0, 1), flat)]
    return Grasp(Hand([]), _contacts(data, _fingertip(radius)), p=(0, 0), name="square, four fingers at the midpoints",
                 shape=("polygon", [(-1, -1), (1, -1), (1, 1), (-1, 1)]))


def disk_three_fingers(radius=0, object_radius=1) -> Grasp:
    """A disk of radius ``object_radius`` about the origin held by three frictionless fingers at
    (−1, 0), (3/5, 4/5), (3/5, −4/5) (times the radius): every normal through the centre.

    The multipliers are λ = (6, 5, 5); the free motions are the turns about the centre, and a turn
    keeps every contact exactly: never immobilised, whatever the fingertips.
    """
    a = as_expr(object_radius, "object_radius")
    obj = Surface.disk(a)
    pts = [(-1, 0), (R(3, 5), R(4, 5)), (R(3, 5), R(-4, 5))]
    data = [((a * x, a * y), (-x, -y), obj) for x, y in pts]
    return Grasp(Hand([]), _contacts(data, _fingertip(radius)), p=(0, 0), name="disk, three fingers",
                 shape=("circle", (0, 0), a))


def triangle_three_fingers(radius=0, disk: bool = False) -> Grasp:
    """The triangle (0, 0), (4, 0), (0, 3) held by three frictionless fingers at the points where its
    incircle (centre (1, 1), radius 1) touches the sides: (1, 0), (0, 1), (8/5, 9/5); p = (1, 1).

    The normals meet at the incentre, so the turns about it are free at first order; the multipliers
    are the side lengths λ = (4, 3, 5).  With ``disk=True`` the body is the inscribed disk itself, with
    the same contact points and normals: the same first-order picture, but the disk is never
    immobilised, while the triangle is, at second order, with three fingers (Czyzowicz, Stojmenovic &
    Urrutia, "Immobilizing a shape", Int. J. Comput. Geom. Appl. 9(2), 1999).
    """
    data = [((1, 0), (0, 1)), ((0, 1), (1, 0)), ((R(8, 5), R(9, 5)), (R(-3, 5), R(-4, 5)))]
    obj = Surface.disk(1) if disk else Surface.flat()
    shape = ("circle", (1, 1), 1) if disk else ("polygon", [(0, 0), (4, 0), (0, 3)])
    return Grasp(Hand([]), _contacts([(c, n, obj) for c, n in data], _fingertip(radius)), p=(1, 1),
                 name="inscribed disk, three fingers" if disk else "triangle, three fingers", shape=shape)


def roof_ellipse() -> Grasp:
    """An ellipse x² + y²/4 ≤ 1 under a roof (cut by the lines 4y = 5 ± 3x), held by three point fingers:
    below its lowest point (0, −2) and on the roof at (∓3/5, 4/5); p at the origin.

    The three normals meet at the origin; the free motions are the turns about it, with multipliers
    λ = (8, 5, 5).  The ellipse's radius of curvature at (0, −2) is 1/2, the turn's centre lies 2 above
    it: along the screw (the pure turn) contact 1 separates (d₁'' = 6ω²) and both roof contacts
    penetrate (d'' = −ω²), so a contact-by-contact reading calls it held; but Σ λ_i d_i'' = 38ω² > 0:
    turning while sinking (ν̇ = (0, −2, 0)) leaves all three.  It escapes at second order.
    """
    flat = Surface.flat()
    data = [((0, -2), (0, 1), Surface.disk(R(1, 2))), ((R(-3, 5), R(4, 5)), (R(3, 5), R(-4, 5)), flat),
            ((R(3, 5), R(4, 5)), (R(-3, 5), R(-4, 5)), flat)]
    return Grasp(Hand([]), _contacts(data, Surface.point()), p=(0, 0), name="ellipse under a roof, three fingers")


def ellipse_outline(a=2, b=1, n: int = 120) -> list:
    """Points (floats) around the ellipse x²/a² + y²/b² = 1, for figures."""
    import math
    as_real(a, "a", positive=True), as_real(b, "b", positive=True), as_positive_int(n, "n")
    return [(float(a) * math.cos(2 * math.pi * k / n), float(b) * math.sin(2 * math.pi * k / n)) for k in range(n)]


def roof_outline(n: int = 160) -> list:
    """Points (floats) around the body of :func:`roof_ellipse`: the ellipse below the two roof lines
    4y = 5 ± 3x, which meet the ellipse at x = ±(15 + 32√3)/73 and at the apex (0, 5/4)."""
    import math
    as_positive_int(n, "n")
    xr = (15 + 32 * math.sqrt(3)) / 73
    yr = (5 - 3 * xr) / 4
    pts = ellipse_outline(1, 2, n)
    below = [k for k, (x, y) in enumerate(pts) if 4 * y <= 5 - 3 * abs(x)]
    k = next(i for i, j in enumerate(below) if j + 1 not in below)          # the last point before the roof
    kept = [pts[j] for j in below]
    return kept[:k + 1] + [(xr, yr), (0.0, 1.25), (-xr, yr)] + kept[k + 1:]


def ellipse_pinch(fingertip=0, a=2, b=1) -> Grasp:
    """The ellipse x²/a² + y²/b² ≤ 1 pinched at its tips (±a, 0) by two frictionless fingers, p at the centre.

    ``fingertip``: 0 (points), a radius r (convex fingertips) or a :class:`Surface` (e.g.
    ``Surface.hollow(R)``, a cupped fingertip).  The radius of curvature at the tips is b²/a.  With
    convex fingertips two fingers never immobilise it (the free motions are 2-dimensional: turns about
    any point of the x-axis and sliding along ŷ; far turn centres separate both contacts); cupped
    fingertips of the right radius do, at second order.
    """
    a, b = as_expr(a, "a"), as_expr(b, "b")
    obj = Surface.disk(b**2 / a)
    data = [((-a, 0), (1, 0), obj), ((a, 0), (-1, 0), obj)]
    return Grasp(Hand([]), _contacts(data, _fingertip(fingertip, "fingertip")), p=(0, 0),
                 name="ellipse pinched at its tips")


def tetrahedron_four_fingers(radius=0) -> Grasp:
    """The tetrahedron x, y, z ≥ 0, 2x + 2y + z ≤ 9 held by four frictionless fingers at the feet of the
    perpendiculars from O = (1, 1, 1) to its faces: (0, 1, 1), (1, 0, 1), (1, 1, 0), (17/9, 17/9, 13/9);
    p = O.  The normals meet at O; multipliers λ = (2, 2, 1, 3); the free motions are the turns about O,
    and the form is Σ λ_i h_i (I − n̂_i n̂_iᵀ) (h_i the distance from O to face i): positive definite,
    immobilised at second order with four fingers where first order needs seven (Rimon & Burdick 1998).
    """
    flat = Surface.flat()
    data = [((0, 1, 1), (1, 0, 0), flat), ((1, 0, 1), (0, 1, 0), flat), ((1, 1, 0), (0, 0, 1), flat),
            ((R(17, 9), R(17, 9), R(13, 9)), (R(-2, 3), R(-2, 3), R(-1, 3)), flat)]
    return Grasp(Hand([]), _contacts(data, _fingertip(radius)), p=(1, 1, 1), name="tetrahedron, four fingers")


def cube_six_fingers(radius=0) -> Grasp:
    """The cube [−1, 1]³ held by six frictionless fingers at its face centres, p at the centre: the turns
    are free at first order; the multipliers form a 3-dimensional cone (one pair of opposite faces per
    axis), no single pair blocks every turn, all three together do (immobilised at second order)."""
    flat = Surface.flat()
    data = []
    for k in range(3):
        for s in (1, -1):
            c = [0, 0, 0]
            c[k] = s
            data.append((tuple(c), tuple(-x for x in c), flat))
    return Grasp(Hand([]), _contacts(data, _fingertip(radius)), p=(0, 0, 0), name="cube, six fingers",
                 shape=None)


def sphere_four_fingers(radius=0) -> Grasp:
    """The unit sphere held by four frictionless fingers at (1, 0, 0), (0, 1, 0), (0, 0, 1) and
    −(2, 2, 1)/3 (multipliers λ = (2, 2, 1, 3)): every normal through the centre, never immobilised."""
    obj = Surface.sphere(1)
    pts = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (R(-2, 3), R(-2, 3), R(-1, 3))]
    data = [(c, tuple(-x for x in c), obj) for c in pts]
    return Grasp(Hand([]), _contacts(data, _fingertip(radius)), p=(0, 0, 0), name="sphere, four fingers",
                 shape=("sphere", (0, 0, 0), 1))
