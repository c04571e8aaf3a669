"""The grasp: object, contacts and hand → G̃, J̃, H, G, J and [J −G^T].

Conventions (Prattichizzo & Trinkle; see ``CONVENTIONS.md`` in the repository root):

* object twist ν = [v; ω] (v: velocity of the reference point p);
* ``G_tilde`` (6 x 6n_c): G̃_i = P_i R̄_i, so G̃_i^T ν is the object's twist at
  c_i in {C_i};
* ``J_tilde`` (6n_c x n_q): J̃_i = R̄_i^T Z_i, the hand's twist at c_i in {C_i};
* ``H`` = blkdiag(H_1 … H_nc); ``G`` = G̃ H^T; ``J`` = H J̃;
* contact constraints ``[J −G^T] [q̇; ν] = 0``; rows are stacked contact by
  contact.

A planar grasp (2-D contact data) has ν = (v_x, v_y, ω_z); its G̃_i^T (3x3) and
J̃_i (3 x n_q) are built directly in the plane and equal L G̃_i^T L^T and L J̃_i of
the spatial construction (a tested identity).

>>> import sympy as sp
>>> from graspsym import Contact, Finger, Hand, Grasp
>>> q1, q2 = sp.symbols('q1 q2')
>>> hand = Hand([Finger.planar([1], [q1], base=(-2, 0)), Finger.planar([1], [q2], base=(2, 0), base_angle=sp.pi)])
>>> g = Grasp(hand, [Contact(hand.fingers[0].tip()[:2, 0], (1, 0), "HF", finger=1, link=1),
...                  Contact(hand.fingers[1].tip()[:2, 0], (-1, 0), "HF", finger=2, link=1)])
>>> g.G.shape, g.J.shape, g.A.shape
((3, 4), (4, 2), (4, 5))
"""
from __future__ import annotations

import numbers

import sympy as sp
from sympy.printing.defaults import Printable

from .._checks import ReadOnly, as_expr, as_rigid, as_rotation, as_values, as_vector, describe, substitute
from ..kinematics.contacts import Contact
from ..printing.display import Shown, show
from ..kinematics.dof import GrublerCount
from ..errors import InputError, InputTypeError
from ..hands.hand import Hand
from ..kinematics.spatial import R_bar, embed_point, matmul

__all__ = ["Grasp"]


class Grasp(ReadOnly, Printable):
    """A hand holding an object through contacts (read-only once built: G, J, A match the inputs).

    Parameters
    ----------
    hand : Hand
    contacts : sequence of Contact
        All planar (2-D data) or all spatial.
    p : vector, optional
        Object reference point (default: the origin).
    R_obj : 3x3, optional
        Object orientation (kept for display and drawing; G̃ and J̃ are in {N}).
    shape : tuple, optional
        Outline for figures only: ``("circle", centre, r)``, ``("polygon", points)``
        or ``("sphere", centre, r)``.
    palm : optional
        The palm's outline for figures only: planar, a list of polygons (e.g. a
        ledge the object rests against); spatial, ``("plane", point, normal, size)``.

    Attributes (all ``sympy.ImmutableMatrix``, exact, never simplified)
    -------------------------------------------------------------------
    G_tilde : complete grasp matrix, 6 x 6n_c (planar 3 x 3n_c)
    J_tilde : complete hand Jacobian, 6n_c x n_q (planar 3n_c x n_q)
    H : selection, Σl_i x 6n_c (planar Σl_i x 3n_c)
    G : grasp matrix G̃ H^T, 6 x Σl_i (planar 3 x Σl_i)
    J : hand Jacobian H J̃, Σl_i x n_q
    A : constraint matrix [J, −G^T], Σl_i x (n_q + 6) (planar n_q + 3)
    """

    def __init__(self, hand, contacts, p=None, R_obj=None, name=None, shape=None, palm=None):
        if hand is None:
            hand = Hand([])
        if not isinstance(hand, Hand):
            raise InputTypeError(f"hand: expected a Hand (or None: the palm alone), got {describe(hand)}")
        if isinstance(contacts, Contact):
            raise InputTypeError(f"contacts: expected a list of Contact, got one Contact ({contacts.name or 'unnamed'}); "
                                 "put it in a list: [contact]")
        if contacts is None or isinstance(contacts, (str, bytes, dict, set, frozenset)) or \
                not hasattr(contacts, "__iter__"):
            raise InputTypeError(f"contacts: expected a list of Contact, got {describe(contacts)}")
        contacts = list(contacts)
        if not contacts:
            raise InputError("contacts: expected at least one Contact, got none")
        for k, c in enumerate(contacts):
            if not isinstance(c, Contact):
                raise InputTypeError(f"contacts[{k}]: expected a Contact, got {describe(c)}")
        planar = {c.planar for c in contacts}
        if len(planar) != 1:
            raise InputError("contacts: planar (2-D) and spatial (3-D) contacts cannot be mixed in one grasp; "
                             f"got planar flags {[c.planar for c in contacts]}")
        self.planar = planar.pop()
        if self.planar and not hand.planar:
            raise InputError("hand: a planar grasp needs a planar hand (fingers built with Finger.planar or "
                             "planar=True); got a spatial hand")
        dims = 2 if self.planar else 3
        self.p = sp.ImmutableMatrix(embed_point(as_vector(p if p is not None else [0] * dims, "p", dims)))
        R_obj = sp.eye(3) if R_obj is None else as_rotation(R_obj, "R_obj")
        self.R_obj = sp.ImmutableMatrix(R_obj)
        _check_bodies(hand, contacts)
        if name is not None and not isinstance(name, str):
            raise InputTypeError(f"name: expected a string or None, got {describe(name)}")
        _check_outline(shape, palm, self.planar)
        self.hand, self.contacts, self.name = hand, tuple(contacts), name
        #: optional outline for drawing: ("circle", centre, r), ("polygon", points), ("sphere", centre, r)
        self.shape = shape
        self.palm = palm
        self._build()
        self._freeze()

    # -- per-contact blocks -------------------------------------------------
    def _contact(self, i) -> Contact:
        """Contact ``i`` (counted from 0, as in ``contacts``), the index checked."""
        n = len(self.contacts)
        if isinstance(i, bool) or not isinstance(i, numbers.Integral):
            raise InputTypeError(f"i: expected a contact index (an integer 0..{n - 1}), got {describe(i)}")
        if not -n <= i < n:
            raise InputError(f"i: expected a contact index 0..{n - 1} (the grasp has {n} contacts), got {i}")
        return self.contacts[i]

    def G_tilde_i(self, i: int) -> sp.Matrix:
        """G̃_i: 6x6 (P_i R̄_i), planar 3x3."""
        return self._contact(i).G_tilde(self.p)

    def J_tilde_i(self, i: int) -> sp.Matrix:
        """J̃_i: 6 x n_q (R̄_i^T Z_i), planar 3 x n_q."""
        c = self._contact(i)
        if self.planar:
            return self._planar_Jt(c)
        return matmul(R_bar(c.R).T, self.hand.Z(c.on, c.c))

    def G_i(self, i: int) -> sp.Matrix:
        """G_i = G̃_i H_i^T."""
        return matmul(self.G_tilde_i(i), self._contact(i).H.T)

    def J_i(self, i: int) -> sp.Matrix:
        """J_i = H_i J̃_i."""
        return matmul(self._contact(i).H, self.J_tilde_i(i))

    def _planar_Jt(self, c) -> sp.Matrix:
        Z = self.hand.Z(c.on, c.c)                   # world-frame d (rows 0..2) and l (rows 3..5)
        n, t = c.n, c.t
        rows = [[n[0] * Z[0, j] + n[1] * Z[1, j] for j in range(Z.cols)],
                [t[0] * Z[0, j] + t[1] * Z[1, j] for j in range(Z.cols)],
                [Z[5, j] for j in range(Z.cols)]]
        return sp.Matrix(rows) if Z.cols else sp.zeros(3, 0)

    def _build(self):
        nc = len(self.contacts)
        G_tilde = sp.Matrix.hstack(*[self.G_tilde_i(i) for i in range(nc)])
        J_tilde = sp.Matrix.vstack(*[self.J_tilde_i(i) for i in range(nc)])
        H = sp.diag(*[c.H for c in self.contacts])
        G, J = matmul(G_tilde, H.T), matmul(H, J_tilde)
        for name, M in (("G_tilde", G_tilde), ("J_tilde", J_tilde), ("H", H), ("G", G), ("J", J),
                        ("A", sp.Matrix.hstack(J, -G.T))):
            setattr(self, name, sp.ImmutableMatrix(M))

    # -- sizes and labels ---------------------------------------------------
    @property
    def nc(self) -> int:
        return len(self.contacts)

    @property
    def nq(self) -> int:
        return self.hand.nq

    @property
    def n_nu(self) -> int:
        """Dimension of the object twist: 3 planar, 6 spatial."""
        return 3 if self.planar else 6

    @property
    def l(self) -> list:
        """Rows per contact, l_i."""
        return [c.l for c in self.contacts]

    def constraint_labels(self) -> list:
        """Row labels of J, G^T and A: the constrained component and its contact."""
        return [f"{name},{i + 1}" for i, c in enumerate(self.contacts) for name in c.model.constrained(self.planar)]

    def constraint_count(self) -> GrublerCount:
        """Grübler count with each contact as a joint (fingers' joints + contacts)."""
        m = self.n_nu
        links = sum(f.n for f in self.hand.fingers)
        kinds = [k for f in self.hand.fingers for k in f.kinds]
        freedoms = [1] * len(kinds) + [c.model.freedoms(self.planar) for c in self.contacts]
        return GrublerCount(m, 2 + links, freedoms, kinds + [c.model for c in self.contacts])

    def spatial(self) -> "Grasp":
        """This grasp seen in space: 3-D contacts (t̂ = ẑ × n̂, ô = ẑ) and spatial fingers.

        For a planar grasp, ``L G̃_i^T L^T`` and ``L J̃_i`` of the result equal the
        planar G̃_i^T and J̃_i (the planar simplification of the lecture).
        """
        return self.moved(sp.eye(4))

    def at(self, values) -> "Grasp":
        """The grasp with symbols replaced by values: a configuration, or chosen lengths.

        ``values`` maps symbols (joint angles, link lengths, contact or object
        coordinates) to expressions, usually exact numbers.  Fingers, contacts
        (point, normal, tangent), p and R_obj are substituted and the grasp is
        rebuilt, so every check of the constructors runs again (a normal must
        still be a unit vector).

        >>> import sympy as sp
        >>> from graspsym import models, rank
        >>> g = models.fingers_on_sphere(3, "HF", symbolic=True)
        >>> th = sp.symbols("theta1_1:4", real=True)
        >>> stretched = g.at({th[2]: 0})             # finger 1 straight: its Jacobian loses rank
        >>> g.J.cols - rank(g.J), stretched.J.cols - rank(stretched.J)
        (0, 1)
        """
        vals = as_values(values)

        def sub(e):                       # an outline's parameters: numbers, points, lists of vertices
            if isinstance(e, (tuple, list)):
                return tuple(sub(x) for x in e)
            return substitute(sp.sympify(e, strict=True), vals)
        shape = self.shape
        if shape is not None:
            shape = (shape[0],) + tuple(sub(a) for a in shape[1:])
        d = 2 if self.planar else 3
        return Grasp(self.hand.subs(vals),
                     [c.subs(vals) for c in self.contacts], p=substitute(self.p, vals)[:d, :],
                     R_obj=substitute(self.R_obj, vals), name=self.name, shape=shape, palm=self.palm)

    def moved(self, T) -> "Grasp":
        """The grasp after moving everything by the rigid transform T (4x4); spatial result.

        G̃ becomes blkdiag(R_T, R_T) G̃ and J̃ is unchanged: contact-frame components
        do not depend on where the grasp stands.
        """
        T = as_rigid(T, "T")
        return Grasp(self.hand.moved(T),
                     [c.moved(T) for c in self.contacts],
                     p=T[:3, :3] * self.p + T[:3, 3], R_obj=T[:3, :3] * self.R_obj, name=self.name)

    # -- display --------------------------------------------------------------
    def show(self, which: str = "A", contact: int | None = None) -> Shown:
        """A matrix of this grasp ready to print, split by contact and finger, with labels.

        ``which``: ``"G"``, ``"J"``, ``"A"``, ``"H"``, ``"G_tilde"``, ``"J_tilde"``, ``"GT"`` (G^T);
        ``contact`` (numbered from 1) picks one contact's block of ``G_tilde``,
        ``J_tilde``, ``G``, ``J``, ``GT`` or ``A``.  Entries are shown readable
        (sums of angles) and every line fits a handout page.
        """
        names = {"G": "G", "J": "J", "A": r"[J\ \ {-G^T}]", "H": "H", "G_tilde": r"\tilde G", "J_tilde": r"\tilde J",
                 "GT": "G^T"}
        texts = {"G": "G", "J": "J", "A": "[J −G^T]", "H": "H", "G_tilde": "G̃", "J_tilde": "J̃", "GT": "G^T"}
        if not isinstance(which, str) or which not in names:
            raise InputError(f"which: expected one of {sorted(names)}, got {which!r}")
        if contact is not None:
            if isinstance(contact, bool) or not isinstance(contact, int) or not 1 <= contact <= self.nc:
                raise InputError(f"contact: contacts are numbered 1..{self.nc}, got {contact!r}")
            i = contact - 1
            block = {"G_tilde": self.G_tilde_i(i), "J_tilde": self.J_tilde_i(i), "G": self.G_i(i), "J": self.J_i(i),
                     "GT": self.G_i(i).T, "A": self.J_i(i).row_join(-self.G_i(i).T), "H": self.contacts[i].H}[which]
            sub = names[which].replace("G", "G_%d" % contact, 1) if which in ("G", "GT") else \
                names[which] + "_%d" % contact if which != "A" else r"[J_%d\ \ {-G_%d^T}]" % (contact, contact)
            text = f"{texts[which]} of contact {contact}"
            return show(block, sub, text_name=text, **self._layout(which, rows_only=True))
        M = {"G": self.G, "J": self.J, "A": self.A, "H": self.H, "G_tilde": self.G_tilde, "J_tilde": self.J_tilde,
             "GT": self.G.T}[which]
        return show(M, names[which], text_name=texts[which], **self._layout(which))

    def _layout(self, which: str, rows_only: bool = False) -> dict:
        """Column groups and labels (by contact for G, by finger and ν for J and A), row groups by contact."""
        per = [c.l for c in self.contacts] if which in ("G", "J", "A", "H", "GT") else [self.n_nu if self.planar else 6] * self.nc
        rows_by_contact = [list(range(sum(per[:k]), sum(per[:k + 1]))) for k in range(self.nc)]
        fingers = [list(range(self.hand.offset(k), self.hand.offset(k) + f.n)) for k, f in enumerate(self.hand.fingers)]
        labels = [f"finger {k + 1}" for k in range(len(fingers))]
        if rows_only:
            return {}
        if which in ("G", "G_tilde"):
            return {"col_groups": rows_by_contact, "col_labels": [f"contact {k + 1}" for k in range(self.nc)]}
        if which in ("J", "J_tilde"):
            return {"col_groups": [g for g in fingers if g] or None, "col_labels": labels, "row_groups": rows_by_contact}
        if which == "A":
            nu = [list(range(self.nq, self.nq + self.n_nu))]
            return {"col_groups": [g for g in fingers if g] + nu, "col_labels": labels + ["ν"],
                    "row_groups": rows_by_contact}
        if which == "GT":
            return {"row_groups": rows_by_contact}
        return {"row_groups": rows_by_contact}

    def _latex_lines(self, printer) -> list:
        kind = "Planar" if self.planar else "Spatial"
        lines = [r"&\text{%s grasp: } n_c = %d,\ n_q = %d,\ p = %s^T" % (
            kind, self.nc, self.nq, printer.doprint(self.p[: (2 if self.planar else 3), :].T))]
        lines += [r"&%d:\ " % (i + 1) + printer.doprint(c) for i, c in enumerate(self.contacts)]
        return lines + self.show("G")._latex_lines(printer) + self.show("J")._latex_lines(printer)

    def _latex(self, printer) -> str:
        return r"\begin{aligned}" + r" \\[2pt] ".join(self._latex_lines(printer)) + r"\end{aligned}"

    def _repr_latex_(self) -> str:
        from sympy.printing.latex import LatexPrinter
        return r"\begin{align*}" + r" \\[2pt] ".join(self._latex_lines(LatexPrinter())) + r"\end{align*}"

    def _sympystr(self, printer) -> str:
        kind = "Planar" if self.planar else "Spatial"
        out = [f"{kind} grasp: {self.nc} contacts, n_q = {self.nq}, p = {list(self.p[: (2 if self.planar else 3), 0])}"]
        out += [f"  {i + 1}. {printer.doprint(c)}" for i, c in enumerate(self.contacts)]
        out.append("G (columns by contact: " + " | ".join(f"{c.model.name}×{c.l}" for c in self.contacts) + ")")
        out.append(printer.doprint(self.show("G")))
        out.append("J (rows " + ", ".join(self.constraint_labels()) + ")")
        out.append(printer.doprint(self.show("J")))
        return "\n".join(out)


def _check_outline(shape, palm, planar: bool) -> None:
    """The drawing-only ``shape`` and ``palm`` have the forms Grasp documents, with numbers (no strings)."""
    d = 2 if planar else 3

    def point(v, name):
        as_vector(v, name, (d,))

    if shape is not None:
        kinds = ("circle", "polygon") if planar else ("sphere",)
        if not isinstance(shape, (tuple, list)) or not shape or shape[0] not in kinds:
            raise InputError(f"shape: expected {' or '.join(_OUTLINES[k] for k in kinds)} for a "
                             f"{'planar' if planar else 'spatial'} grasp, got {describe(shape)}")
        if len(shape) != (2 if shape[0] == "polygon" else 3):
            raise InputError(f"shape: expected {_OUTLINES[shape[0]]}, got {describe(shape)}")
        if shape[0] == "polygon":
            if not isinstance(shape[1], (tuple, list)) or len(shape[1]) < 3:
                raise InputError(f"shape[1]: expected a polygon's points (3 or more), got {describe(shape[1])}")
            for k, v in enumerate(shape[1]):
                point(v, f"shape[1][{k}]")
        else:
            point(shape[1], "shape[1]")
            as_expr(shape[2], "shape[2]")
    if palm is None:
        return
    if planar:
        if not isinstance(palm, (tuple, list)) or not all(isinstance(P, (tuple, list)) for P in palm):
            raise InputError(f"palm: expected a list of polygons (lists of points) for a planar grasp, "
                             f"got {describe(palm)}")
        for i, P in enumerate(palm):
            for k, v in enumerate(P):
                point(v, f"palm[{i}][{k}]")
    else:
        if not isinstance(palm, (tuple, list)) or len(palm) != 4 or palm[0] != "plane":
            raise InputError(f"palm: expected ('plane', point, normal, size) for a spatial grasp, got {describe(palm)}")
        point(palm[1], "palm[1]")
        point(palm[2], "palm[2]")
        as_expr(palm[3], "palm[3]")


_OUTLINES = {"circle": "('circle', centre, r)", "polygon": "('polygon', points)", "sphere": "('sphere', centre, r)"}


def _check_bodies(hand: Hand, contacts) -> None:
    """Every contact's body exists: the palm, or a link of one of the hand's fingers."""
    for k, c in enumerate(contacts):
        if c.on == "palm":
            continue
        try:
            fi = hand._finger_at(c.on[0], "finger")
        except ValueError as exc:
            raise InputError(f"contacts[{k}].{exc}") from None
        if c.on[1] > hand.fingers[fi].n:
            raise InputError(f"contacts[{k}].link: finger {c.on[0]!r} has links 1..{hand.fingers[fi].n}, "
                             f"got link {c.on[1]}")
