"""Objects held by fixed contacts, no finger joints (lectures 8–9, closure and quality): squares, boxes, a cube, disks.

Frictionless contacts that do or do not reach form closure (the square at its side midpoints, the
pinwheel, five contacts on a square, seven on a cube), hard fingers on a square and on the unit disk
(force closure when μ exceeds a threshold), and three tilted hard fingers whose least μ is a cone
program.  Every factory returns a fresh, exact :class:`graspsym.grasping.grasp.Grasp`.

>>> from graspsym import rank
>>> rank(square_four_contacts().G), rank(rectangle_five_contacts().G)     # four normals through the centre
(2, 3)
"""
from __future__ import annotations

import sympy as sp

from ..._checks import as_expr
from ...errors import InputError
from ...grasping.grasp import Grasp
from ...hands.hand import Hand
from ...kinematics.contacts import Contact

__all__ = ["box_four_contacts", "square_four_contacts", "square_side_contacts", "rectangle_five_contacts", "square_hard_fingers",
           "cube_seven_contacts", "disk_two_contacts", "tilted_three_contacts"]

half = sp.Rational(1, 2)


def box_four_contacts() -> Grasp:
    """Four frictionless contacts on a box from fixed supports (no finger joints): a pinwheel.

    Box [−1, 1]³, p at its centre; contacts on the faces x = ∓1 at y = ∓1/2 and
    on the faces y = ∓1 at x = ±1/2, normals inward.  The contact forces span
    (f_x, f_y, m_z) only: rank G = 3, so the box is free to translate along ẑ and
    turn about x̂ and ŷ (indeterminate), and the one internal force has mixed
    signs, so it cannot be a squeeze (no form closure).
    """
    pts = [((-1, -half, 0), (1, 0, 0)), ((1, half, 0), (-1, 0, 0)),
           ((half, -1, 0), (0, 1, 0)), ((-half, 1, 0), (0, -1, 0))]
    return Grasp(Hand([]), [Contact(c, n, "PwoF", name=f"face {k + 1}") for k, (c, n) in enumerate(pts)],
                 p=(0, 0, 0), name="box with four frictionless contacts")


def square_four_contacts(pinwheel: bool = False) -> Grasp:
    """A square [−1, 1]² held by four frictionless fixed contacts, one per side (closure lecture).

    At the side midpoints every normal passes through the centre, so nothing resists a turn;
    ``pinwheel=True`` moves each contact half a side off centre so that all four push the same way
    round: a turn one way is resisted, the other way leaves all four.  Neither is form closure.
    """
    pts = ([((-1, -half), (1, 0)), ((1, half), (-1, 0)), ((half, -1), (0, 1)), ((-half, 1), (0, -1))] if pinwheel
           else [((-1, 0), (1, 0)), ((1, 0), (-1, 0)), ((0, -1), (0, 1)), ((0, 1), (0, -1))])
    square = ("polygon", [(-1, -1), (1, -1), (1, 1), (-1, 1)])
    return Grasp(Hand([]), [Contact(c, n, "PwoF", name=f"side {k + 1}") for k, (c, n) in enumerate(pts)], p=(0, 0),
                 name="square, four frictionless contacts" + (" (pinwheel)" if pinwheel else ""), shape=square)


def square_side_contacts(left=0, right=half, bottom=0, top=half) -> Grasp:
    """The square [−1, 1]² with one frictionless contact on each side, normals into the square: at
    (−1, ``left``), (1, ``right``), (``bottom``, −1) and (``top``, 1), each offset in [−1, 1].

    The moments about the centre are −left, right, bottom and −top; the four are in first-order form
    closure exactly when right − left and bottom − top are nonzero and of opposite signs (the default:
    λ = (1, 1, 1, 1) balances), the fewest frictionless contacts that can hold a planar body.

    >>> from graspsym import form_closure
    >>> form_closure(square_side_contacts()).holds, form_closure(square_side_contacts(0, 0, 0, 0)).holds
    (True, False)
    """
    offsets = []
    for name, v in (("left", left), ("right", right), ("bottom", bottom), ("top", top)):
        v = as_expr(v, name)
        if not (v.is_number and -1 <= v <= 1):
            raise InputError(f"{name}: expected an offset along the side in [-1, 1], got {v}")
        offsets.append(v)
    a, b, c, d = offsets
    pts = [((-1, a), (1, 0)), ((1, b), (-1, 0)), ((c, -1), (0, 1)), ((d, 1), (0, -1))]
    square = ("polygon", [(-1, -1), (1, -1), (1, 1), (-1, 1)])
    return Grasp(Hand([]), [Contact(p, n, "PwoF", name=f"c{k + 1}") for k, (p, n) in enumerate(pts)], p=(0, 0),
                 name="square, four frictionless contacts, one per side", shape=square)


def rectangle_five_contacts() -> Grasp:
    """The square with five frictionless contacts in planar form closure: two on the left side at y = ±½,
    one at the centre of each other side (λ = (1, 1, 2, 1, 1) balances)."""
    pts = [((-1, half), (1, 0)), ((-1, -half), (1, 0)), ((1, 0), (-1, 0)), ((0, -1), (0, 1)), ((0, 1), (0, -1))]
    square = ("polygon", [(-1, -1), (1, -1), (1, 1), (-1, 1)])
    return Grasp(Hand([]), [Contact(c, n, "PwoF") for c, n in pts], p=(0, 0),
                 name="square, five frictionless contacts", shape=square)


def square_hard_fingers(third: str | None = None) -> Grasp:
    """The square [−1, 1]² between two hard fingers on opposite sides, at (−1, ½) and (1, −½); the
    squeeze between them leans by tan θ = ½ from both normals (closure lecture).

    ``third="top"`` adds a hard finger at (−½, 1) pushing down; ``third="left"`` one at (−1, −½)
    beside the first.  With two the grasp has one internal force, with three it has three.
    """
    pts = [((-1, half), (1, 0)), ((1, -half), (-1, 0))]
    extra = {"top": ((-half, 1), (0, -1)), "left": ((-1, -half), (1, 0))}
    if third is not None:
        if not isinstance(third, str) or third not in extra:
            raise InputError(f"third: expected None, 'top' or 'left', got {third!r}")
        pts.append(extra[third])
    square = ("polygon", [(-1, -1), (1, -1), (1, 1), (-1, 1)])
    return Grasp(Hand([]), [Contact(c, n, "HF") for c, n in pts], p=(0, 0),
                 name="square, two hard fingers" + (f" and one {third}" if third else ""), shape=square)


def cube_seven_contacts() -> Grasp:
    """The cube [−1, 1]³ in form closure with seven frictionless contacts (the fewest in space).

    One contact on each face, off centre so that their torques point different ways, and a
    seventh on the face x = +1; found by search and certified by :func:`graspsym.form_closure`.
    """
    data = [((-1, 0, half), (1, 0, 0)), ((1, -half, 0), (-1, 0, 0)), ((-half, -1, -half), (0, 1, 0)),
            ((-half, 1, 0), (0, -1, 0)), ((half, 0, -1), (0, 0, 1)), ((0, half, 1), (0, 0, -1)),
            ((1, half, half), (-1, 0, 0))]
    return Grasp(Hand([]), [Contact(c, n, "PwoF") for c, n in data], p=(0, 0, 0),
                 name="cube, seven frictionless contacts")


def disk_two_contacts(point=(-sp.Rational(7, 25), sp.Rational(24, 25)), model="HF") -> Grasp:
    """Two fixed contacts on the unit disk: at (−1, 0) and at ``point`` on the circle, normals inward.

    The chord between them makes the angle θ with each normal, and two hard fingers are in
    force closure exactly when μ > tan θ (for the default point, tan θ = 4/3).
    """
    c2 = sp.Matrix([as_expr(x, "point") for x in point])
    return Grasp(Hand([]), [Contact((-1, 0), (1, 0), model), Contact(c2, -c2, model)], p=(0, 0),
                 name="disk, two contacts", shape=("circle", (0, 0), 1))


def tilted_three_contacts() -> Grasp:
    """Three hard fingers on the unit circle in the plane z = 0 (at 0 and ±126.87°), normals tilted up by α out
    of the horizontal (cos α = 4/5): every internal force has some contact pushing with f_z ≤ 0, at least α from
    its normal, and the radial squeeze reaches that bound, so μ* = tan α = 3/4 — with three internal forces, a
    case where the least μ is a second-order cone program (closure lecture). Each tangent is turned so that the
    squeeze's tangential part points between the polygon's vertices."""
    f = sp.Rational
    contacts = []
    for x, y in [(1, 0), (f(-3, 5), f(4, 5)), (f(-3, 5), f(-4, 5))]:
        n = sp.Matrix([-f(4, 5) * x, -f(4, 5) * y, f(3, 5)])
        a = sp.Matrix([-y, x, 0])                                   # horizontal tangent
        e = sp.Matrix([-f(3, 5) * x, -f(3, 5) * y, -f(4, 5)])      # the squeeze's tangential direction
        contacts.append(Contact((x, y, 0), n, "HF", tangent=f(3, 5) * a + f(4, 5) * e))
    return Grasp(Hand([]), contacts, p=(0, 0, 0), name="three tilted contacts")
