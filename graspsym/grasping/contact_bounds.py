"""How many frictionless contacts it takes to immobilise a body: the theorems, stated as they are.

Each :class:`ContactBound` names the space (planar or spatial), the order (1: form closure; 2: with
the curvature of the surfaces), the number, the statement with its hypotheses, and its source.  The
lower bounds at first order are linear algebra (a positively spanning set of R^d has at least d + 1
vectors: Steinitz); the others are the literature's theorems, cited, and illustrated by the lecture's
examples (:mod:`graspsym.teaching.models.curved_contacts`), not re-proved here.

>>> contact_bound(planar=True, order=2).fewest
3
>>> [b.fewest for b in CONTACT_BOUNDS]
[4, 3, 7, 4]
"""
from __future__ import annotations

from dataclasses import dataclass

from ..errors import InputError
from ..printing.tables import table

__all__ = ["ContactBound", "CONTACT_BOUNDS", "contact_bound", "bounds_table"]


@dataclass(frozen=True)
class ContactBound:
    """One theorem on the number of frictionless contacts that immobilise a body."""

    planar: bool
    order: int
    fewest: int
    statement: str
    source: str


CONTACT_BOUNDS = (
    ContactBound(True, 1, 4,
                 "At first order no planar body is immobilised by fewer than 4 frictionless contacts: form closure "
                 "needs normal wrenches that positively span the 3-dimensional wrench space, and that takes at "
                 "least 3 + 1 vectors. Four suffice for every planar body that is not a disk.",
                 "Markenscoff, Ni & Papadimitriou, \"The geometry of grasping\", Int. J. Robotics Research 9(1), "
                 "1990; Mishra, Schwartz & Sharir, Algorithmica 2, 1987"),
    ContactBound(True, 2, 3,
                 "With second-order (curvature) effects three frictionless fingers immobilise planar bodies that "
                 "first order needs four for: three point fingers immobilise every polygon without parallel edges "
                 "(a parallelogram needs four). Two fingers never do when both contacts are convex "
                 "(at each the fingertip's and the object's radii of curvature sum to more than 0): the turns about every point of their common normal are free at "
                 "first order, and the turns about distant points separate both contacts.",
                 "Czyzowicz, Stojmenovic & Urrutia, \"Immobilizing a shape\", Int. J. Comput. Geom. Appl. 9(2), 1999; "
                 "Rimon & Burdick, \"Mobility of bodies in contact I/II\", IEEE Trans. Robot. Autom. 14(5), 1998"),
    ContactBound(False, 1, 7,
                 "At first order no body in space is immobilised by fewer than 7 frictionless contacts (the "
                 "6-dimensional wrench space needs 6 + 1 positively spanning wrenches). Seven suffice for every "
                 "body that is not a body of revolution.",
                 "Markenscoff, Ni & Papadimitriou 1990; Mishra, Schwartz & Sharir 1987"),
    ContactBound(False, 2, 4,
                 "With second-order effects four frictionless fingers immobilise bodies in space that first order "
                 "needs seven for (for example a tetrahedron held at the feet of the perpendiculars from an "
                 "interior point: the normals meet there, and every turn about it pushes the fingers into the "
                 "faces).",
                 "Rimon & Burdick, \"Mobility of bodies in contact I/II\", IEEE Trans. Robot. Autom. 14(5), 1998"),
)


def contact_bound(planar: bool, order: int) -> ContactBound:
    """The bound for planar (True) or spatial (False) bodies at first (1) or second (2) order."""
    if order not in (1, 2) or not isinstance(planar, bool):
        raise InputError(f"planar, order: expected a bool and 1 or 2, got planar={planar!r}, order={order!r}")
    return next(b for b in CONTACT_BOUNDS if b.planar == planar and b.order == order)


def bounds_table():
    """The four bounds as a table (space, order, fewest contacts, source)."""
    return table(["bodies", "first order", "second order"],
                 [["planar", contact_bound(True, 1).fewest, contact_bound(True, 2).fewest],
                  ["spatial", contact_bound(False, 1).fewest, contact_bound(False, 2).fewest]])
