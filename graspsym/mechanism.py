"""Mechanisms with geometry: bodies, joints at a configuration, and their mobility.

Each non-ground body has a twist referred to the origin of {N}: planar
``(v_x, v_y, ω)``, spatial ``(v, ω)`` with ``v`` the velocity of the body point
at the origin.  A joint between bodies a and b constrains the relative twist
``t_b − t_a``; its rows (m − f of them) stack into the joint-constraint matrix
``A`` (Σ(m − f_j) x m(N − 1)).  The instantaneous mobility is ``nullity(A)``;
Grübler's count is ``m(N − 1) − Σ(m − f_j)``, the nullity when all rows are
independent.

>>> m = Mechanism(planar=True)
>>> m.add_joint("R", "ground", "link", point=(0, 0))
>>> m.grubler().raw, m.mobility()
(1, 1)
>>> m.constraint_matrix()
Matrix([
[1, 0, 0],
[0, 1, 0]])
"""
from __future__ import annotations

import sympy as sp
from sympy.printing.defaults import Printable

from ._checks import as_expr, as_vector, describe, vanishes
from .contacts import ContactModel
from .dof import GrublerCount, JointKind
from .spatial import R_bar, contact_frame, default_tangent, embed_point, perpendicular_pair, skew

__all__ = ["Mechanism", "Joint", "GROUND"]

GROUND = "ground"


def _velocity_rows(p) -> sp.Matrix:
    """[I, −S(p)] (3x6): the velocity of the point p from a twist referred to the origin."""
    return sp.Matrix.hstack(sp.eye(3), -skew(p))


class Joint(Printable):
    """A joint between bodies ``a`` and ``b`` with its geometry.

    ``kind`` is a :class:`JointKind` or a :class:`ContactModel` (a maintained
    contact as a joint).  Geometry: ``point`` (R, P, H, C, E, contacts: a point
    on the axis or the contact point; S, U: the centre), ``axis`` (R, P, H, C, E:
    the unit direction or plane normal; U: two axes ``(u_a, u_b)``), ``pitch`` (H),
    ``normal`` and optional ``tangent`` (contacts).
    """

    def __init__(self, kind, a, b, planar, point=None, axis=None, pitch=None, normal=None, tangent=None, name=None):
        self.planar = planar
        self.a, self.b, self.name = a, b, name
        if isinstance(kind, ContactModel) or (isinstance(kind, str) and _is_contact(kind)):
            self.kind = ContactModel.parse(kind, "kind")
        else:
            self.kind = JointKind.parse(kind, "kind")
        dims = 2 if planar else 3
        where = "planar" if planar else "spatial"
        if point is None and not (self.kind is JointKind.P or self.kind is JointKind.E):
            raise ValueError(f"point: a {self._title()} joint needs a point ({dims}-vector), got None")
        self.point = embed_point(as_vector(point, "point", dims)) if point is not None else sp.zeros(3, 1)
        self.axis = None
        self.f = self.kind.freedoms(planar)
        if isinstance(self.kind, ContactModel):
            if normal is None:
                raise ValueError(f"normal: a contact joint needs its unit normal ({dims}-vector), got None")
            n = embed_point(as_vector(normal, "normal", dims))
            if not vanishes(n.dot(n) - 1):
                raise ValueError(f"normal: expected a unit vector, got {list(n)[:dims]}")
            t = default_tangent(n) if tangent is None else embed_point(as_vector(tangent, "tangent", dims))
            if not vanishes(t.dot(n)):
                raise ValueError(f"tangent: expected a vector orthogonal to the normal, got {list(t)[:dims]}")
            self.normal, self.R = n, contact_frame(n, t)
        elif self.kind is JointKind.U:
            if not (isinstance(axis, (tuple, list)) and len(axis) == 2):
                raise ValueError(f"axis: a universal joint needs two axes (u_a, u_b), got {describe(axis)}")
            self.axis = tuple(as_vector(u, "axis", 3) for u in axis)
            if all(vanishes(x) for x in self.axis[0].cross(self.axis[1])):
                raise ValueError("axis: the two axes of a universal joint must not be parallel")
        elif self.kind in (JointKind.P, JointKind.H, JointKind.C, JointKind.E) or (self.kind is JointKind.R and not planar):
            if axis is None:
                raise ValueError(f"axis: a {where} {self._title()} joint needs an axis ({dims}-vector), got None")
            u = embed_point(as_vector(axis, "axis", dims))
            if all(vanishes(x) for x in u):
                raise ValueError(f"axis: expected a non-zero direction, got {list(u)[:dims]}")
            self.axis = u
        if self.kind is JointKind.H:
            self.pitch = as_expr(pitch if pitch is not None else 0, "pitch")

    def _title(self) -> str:
        return self.kind.value if isinstance(self.kind, ContactModel) else self.kind.title

    def rows(self) -> sp.Matrix:
        """Constraint rows C (l x m) with C (t_b − t_a) = 0."""
        p, u = self.point, self.axis
        k = self.kind
        if self.planar:
            return _planar_rows(self)
        Z = sp.zeros(1, 3)
        if isinstance(k, ContactModel):
            G_t = R_bar(self.R).T * sp.Matrix.vstack(_velocity_rows(p), sp.Matrix.hstack(sp.zeros(3), sp.eye(3)))
            return k.H() * G_t
        if k is JointKind.S:
            return _velocity_rows(p)
        if k is JointKind.U:
            w = self.axis[0].cross(self.axis[1])
            return sp.Matrix.vstack(_velocity_rows(p), sp.Matrix.hstack(Z, w.T))
        w1, w2 = perpendicular_pair(u)
        ang = sp.Matrix.vstack(sp.Matrix.hstack(Z, w1.T), sp.Matrix.hstack(Z, w2.T))
        V = _velocity_rows(p)
        if k is JointKind.R:
            return sp.Matrix.vstack(V, ang)
        if k is JointKind.P:
            return sp.Matrix.vstack(sp.Matrix.hstack(sp.zeros(3), sp.eye(3)),
                                    sp.Matrix.hstack(w1.T, Z), sp.Matrix.hstack(w2.T, Z))
        if k is JointKind.C:
            return sp.Matrix.vstack(w1.T * V, w2.T * V, ang)
        if k is JointKind.H:
            along = u.T * V - self.pitch * sp.Matrix.hstack(Z, u.T)
            return sp.Matrix.vstack(w1.T * V, w2.T * V, ang, along)
        if k is JointKind.E:
            return sp.Matrix.vstack(ang, u.T * V)
        raise AssertionError(k)   # pragma: no cover

    def _sympystr(self, printer) -> str:
        return f"{self.kind.name} joint {self.a}–{self.b} at {printer.doprint(list(self.point)[: 2 if self.planar else 3])}"

    def _latex(self, printer) -> str:
        return r"\text{%s joint %s--%s at } %s" % (self.kind.name, self.a, self.b,
                                                   printer.doprint(sp.Matrix(list(self.point)[: 2 if self.planar else 3]).T))


def _is_contact(kind: str) -> bool:
    try:
        ContactModel.parse(kind)
        return True
    except ValueError:
        return False


def _planar_rows(j: Joint) -> sp.Matrix:
    px, py = j.point[0], j.point[1]
    k = j.kind
    if isinstance(k, ContactModel):
        rows = []
        for d in (j.R[:, 0], j.R[:, 1])[: k.l(planar=True)]:
            rows.append([d[0], d[1], -d[0] * py + d[1] * px])     # d · (v + ω ẑ × c)
        return sp.Matrix(rows)
    if k is JointKind.R:
        return sp.Matrix([[1, 0, -py], [0, 1, px]])
    if k is JointKind.P:
        ux, uy = j.axis[0], j.axis[1]
        return sp.Matrix([[0, 0, 1], [-uy, ux, 0]])
    raise AssertionError(k)   # pragma: no cover


class Mechanism(Printable):
    """Bodies (ground included) and joints with geometry at one configuration.

    >>> m = Mechanism(planar=True)            # the aligned three-bar
    >>> m.add_joint("R", "ground", "A", point=(0, 0))
    >>> m.add_joint("R", "A", "B", point=(1, 0))
    >>> m.add_joint("R", "B", "ground", point=(2, 0))
    >>> m.grubler().raw, m.mobility()
    (0, 1)
    """

    def __init__(self, planar: bool = False, bodies=(), name: str | None = None):
        self.planar = bool(planar)
        self.m = 3 if self.planar else 6
        self.bodies = [GROUND]
        self.joints: list[Joint] = []
        self.name = name
        for b in bodies:
            self.add_body(b)

    def add_body(self, name) -> str:
        if not isinstance(name, str) or not name:
            raise TypeError(f"name: expected a non-empty body name (str), got {describe(name)}")
        if name not in self.bodies:
            self.bodies.append(name)
        return name

    def add_joint(self, kind, a, b, **geometry) -> None:
        """Add a joint of ``kind`` between bodies ``a`` and ``b`` (created if new)."""
        if a == b:
            raise ValueError(f"b: a joint connects two different bodies, got a = b = {a!r}")
        self.add_body(a)
        self.add_body(b)
        self.joints.append(Joint(kind, a, b, self.planar, **geometry))

    @property
    def N(self) -> int:
        return len(self.bodies)

    def grubler(self) -> GrublerCount:
        """The Grübler–Kutzbach count of this mechanism."""
        return GrublerCount(self.m, self.N, [j.f for j in self.joints], [j.kind for j in self.joints])

    def constraint_matrix(self, ground_as_body: bool = False) -> sp.Matrix:
        """A (Σ(m − f_j) x m(N − 1)): joint rows acting on the stacked body twists.

        ``ground_as_body=True`` counts body by body as the lecture does: ground
        gets its own m columns (first) and m extra rows fix it, giving
        (Σ(m − f_j) + m) x mN.
        """
        moving = self.bodies if ground_as_body else self.bodies[1:]
        blocks = []
        for j in self.joints:
            C = j.rows()
            row = sp.zeros(C.rows, self.m * len(moving))
            for body, sign in ((j.b, 1), (j.a, -1)):
                if body in moving:
                    k = moving.index(body)
                    row[:, self.m * k: self.m * (k + 1)] += sign * C
            blocks.append(row)
        if ground_as_body:
            blocks.append(sp.eye(self.m).row_join(sp.zeros(self.m, self.m * (len(moving) - 1))))
        if not blocks:
            return sp.zeros(0, self.m * len(moving))
        return sp.Matrix.vstack(*blocks)

    def twist_labels(self, ground_as_body: bool = False) -> list:
        """Column labels of the constraint matrix, e.g. ``v_x[link 1]``."""
        comps = ("v_x", "v_y", "ω") if self.planar else ("v_x", "v_y", "v_z", "ω_x", "ω_y", "ω_z")
        bodies = self.bodies if ground_as_body else self.bodies[1:]
        return [f"{c}[{b}]" for b in bodies for c in comps]

    def mobility(self, rtol: float = 1e-9) -> int:
        """Instantaneous mobility: nullity of the constraint matrix.

        Exact for exact input (generic value for symbolic geometry, see
        :func:`graspsym.analysis.mobility_analysis` for the singular set);
        float input gets an SVD rank with relative tolerance ``rtol``.
        """
        from .linalg import has_floats, numeric_rank, rank
        A = self.constraint_matrix()
        if A.rows == 0:
            return A.cols
        r = numeric_rank(A, rtol)[0] if has_floats(A) else rank(A)
        return A.cols - r

    def _sympystr(self, printer) -> str:
        head = f"{'Planar' if self.planar else 'Spatial'} mechanism{(' ' + self.name) if self.name else ''}: " \
               f"{self.N} bodies (ground included), {len(self.joints)} joints"
        return "\n".join([head] + ["  " + printer.doprint(j) for j in self.joints] + ["  " + printer.doprint(self.grubler())])

    def _latex(self, printer) -> str:
        lines = [r"\text{%s mechanism: } N = %d,\ J = %d" % ("Planar" if self.planar else "Spatial", self.N, len(self.joints))]
        lines += [printer.doprint(j) for j in self.joints]
        lines.append(printer.doprint(self.grubler()))
        return r"\begin{array}{l}" + r"\\ ".join(lines) + r"\end{array}"
