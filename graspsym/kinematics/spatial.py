"""Spatial algebra: rotations, S(·), homogeneous transforms, twist transforms.

Conventions (see ``CONVENTIONS.md`` in the repository root, after
Prattichizzo & Trinkle, Handbook of Robotics): twists are ``[v; ω]`` with the translational part first; every
matrix is a ``sympy.Matrix`` with exact entries.  Nothing is simplified.

>>> import sympy as sp
>>> skew([1, 2, 3]) * sp.Matrix([4, 5, 6]) == sp.Matrix([1, 2, 3]).cross(sp.Matrix([4, 5, 6]))
True
>>> rot_z(sp.pi/2)
Matrix([
[0, -1, 0],
[1,  0, 0],
[0,  0, 1]])
"""
from __future__ import annotations

import sympy as sp

from ..errors import InputError
from .._checks import as_expr, as_matrix, as_rotation, as_vector, vanishes
from ..algebra import reduce_trig

__all__ = [
    "skew", "rot_x", "rot_y", "rot_z", "rot_axis", "transform", "transform_parts",
    "apply_transform", "P_matrix", "R_bar", "embed_point",
    "L_select", "perpendicular_pair", "default_tangent", "contact_frame", "unit_vector", "matmul",
]

E3 = sp.eye(3)


def skew(r) -> sp.Matrix:
    """The 3x3 skew matrix S(r) with S(r) x = r × x."""
    x, y, z = as_vector(r, "r", 3)
    return sp.Matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])


def rot_x(theta) -> sp.Matrix:
    """Rotation by ``theta`` about x̂ (3x3)."""
    t = as_expr(theta, "theta")
    c, s = sp.cos(t), sp.sin(t)
    return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(theta) -> sp.Matrix:
    """Rotation by ``theta`` about ŷ (3x3)."""
    t = as_expr(theta, "theta")
    c, s = sp.cos(t), sp.sin(t)
    return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(theta) -> sp.Matrix:
    """Rotation by ``theta`` about ẑ (3x3)."""
    t = as_expr(theta, "theta")
    c, s = sp.cos(t), sp.sin(t)
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def rot_axis(axis, theta) -> sp.Matrix:
    """Rotation by ``theta`` about the unit vector ``axis`` (Rodrigues' formula)."""
    u = as_vector(axis, "axis", 3)
    if not vanishes(u.dot(u) - 1, "axis"):
        raise InputError(f"axis: expected a unit vector, got {list(u)} with |axis|² = {sp.expand(u.dot(u))}")
    t = as_expr(theta, "theta")
    K = skew(u)
    return E3 + sp.sin(t) * K + (1 - sp.cos(t)) * K * K


def transform(R=None, p=(0, 0, 0)) -> sp.Matrix:
    """Homogeneous transform [[R, p], [0, 1]] (4x4) of a proper rotation R (checked exactly) and a translation p."""
    R = E3 if R is None else as_rotation(R, "R")
    p = as_vector(p, "p", 3)
    T = sp.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return T


def matmul(*factors) -> sp.Matrix:
    """The product of exact matrices, left to right, with the zero entries skipped: ``A * B * …``.

    Equal entry for entry to SymPy's product for finite entries (an entry of a grasp never is
    infinite).  SymPy's product of expression matrices multiplies every zero too, because 0·∞ must
    give nan, and asks each nonzero entry whether it is finite — on a research hand's R̄ᵢᵀ Zᵢ
    3-4x the cost of the product itself.

    >>> matmul(rot_z(sp.pi / 2), sp.Matrix([1, 0, 0])).T
    Matrix([[0, 1, 0]])
    """
    M = factors[0]
    for B in factors[1:]:
        if M.cols != B.rows:
            raise InputError(f"matmul: a {M.rows}x{M.cols} matrix times a {B.rows}x{B.cols} one")
        rows, cols = M.tolist(), B.T.tolist()                # B.T: its columns, also for a 0 x n B
        cols = [[(k, b) for k, b in enumerate(col) if b != 0] for col in cols]
        out = []
        for row in rows:
            a = {k: x for k, x in enumerate(row) if x != 0}
            out.extend(sp.Add(*[a[k] * b for k, b in col if k in a]) for col in cols)
        M = sp.Matrix(M.rows, B.cols, out)
    return M


def transform_parts(T) -> tuple:
    """``(R, p)`` of a 4x4 homogeneous transform."""
    T = as_matrix(T, "T", (4, 4))
    return T[:3, :3], T[:3, 3]


def apply_transform(T, point) -> sp.Matrix:
    """The image of a 3-D ``point`` under the homogeneous transform ``T``."""
    R, p = transform_parts(T)
    return R * as_vector(point, "point", 3) + p


def P_matrix(c, p) -> sp.Matrix:
    """P_i = [[I, 0], [S(c − p), I]] (6x6): a contact load at c to a wrench about p.

    ``P_matrix(c, p).T * [v; ω]`` is the twist ``[v + ω × (c − p); ω]`` of the
    same rigid motion referred to the point c.
    """
    P = sp.eye(6)
    P[3:, :3] = skew(as_vector(c, "c", 3) - as_vector(p, "p", 3))
    return P


def R_bar(R) -> sp.Matrix:
    """R̄_i = blkdiag(R_i, R_i) (6x6)."""
    R = as_matrix(R, "R", (3, 3))
    return sp.diag(R, R)


def embed_point(p2) -> sp.Matrix:
    """A planar point (x, y) as the spatial point (x, y, 0); 3-vectors pass through."""
    p = as_vector(p2, "point", (2, 3))
    return p if len(p) == 3 else sp.Matrix([p[0], p[1], 0])


def L_select() -> sp.Matrix:
    """The planar selection L (3x6): keeps (v_n, v_t, ω_o) of a contact twist.

    The lecture writes its shape as 6x3; acting on a 6-vector it is 3x6, and
    its transpose embeds a planar twist (v_x, v_y, ω_z) in space.
    """
    L = sp.zeros(3, 6)
    L[0, 0] = L[1, 1] = L[2, 5] = 1
    return L


def unit_vector(v, name: str, zero: str | None = None) -> sp.Matrix:
    """``v`` (3-vector) divided by its exact length — unchanged when that is 1, else radicals rationalised;
    the zero vector is refused (``zero``: the message, else "expected a nonzero direction")."""
    u = as_vector(v, name, 3)
    n2 = sp.expand(u.dot(u))
    if n2 == 0 or (n2.is_number and abs(complex(sp.N(n2))) < 1e-300):
        raise InputError(zero or f"{name}: expected a nonzero direction, got {list(u)}")
    return u if n2 == 1 else (u / sp.sqrt(n2)).applyfunc(sp.radsimp)


def _norm_exact(v: sp.Matrix) -> sp.Expr:
    """‖v‖ with the square reduced exactly (so ‖(cos a, sin a, 0)‖ is 1, not a sqrt)."""
    return sp.sqrt(reduce_trig(sp.expand(v.dot(v))))


def _irrationals(exprs) -> set:
    """The irrational algebraic atoms (roots) of ``exprs``."""
    return {a for e in exprs for a in sp.sympify(e, strict=True).atoms(sp.Pow) if a.exp.is_Rational and not a.exp.is_Integer}


def default_tangent(n) -> sp.Matrix:
    """The default tangent t̂ for a unit normal n̂, with no square root that n̂ does not have.

    t̂ = ẑ × n̂ / ‖ẑ × n̂‖, which is the planar rule t̂ = ẑ × n̂ for normals in the
    xy-plane; where n̂ is parallel to ẑ, t̂ = x̂.  When that normalisation would
    bring in a new square root (a rational normal such as (2/3, 1/3, 2/3) gives
    ‖ẑ × n̂‖ = √5/3; a symbolic one such as (sin φ, 0, cos φ) gives √(1 − cos²φ),
    which no exact rank test reads), t̂ is the second column of the Householder
    reflection through n̂ − x̂, t̂ = ŷ − (n̂ − x̂) n_y / (1 − n_x): unit, orthogonal to
    n̂, and in the field of n̂'s entries (rational for a rational normal, rational in
    its sines and cosines for a symbolic one).  One test decides, for numbers and
    symbols alike: no new square root.  (No continuous rule serves every normal:
    a continuous tangent field on the sphere vanishes somewhere.  A symbolic frame
    taken at a value where its rule divides by zero is refused there.)

    >>> default_tangent((sp.Rational(2, 3), sp.Rational(1, 3), sp.Rational(2, 3))).T
    Matrix([[1/3, 2/3, -2/3]])
    >>> phi = sp.Symbol("phi", real=True)
    >>> default_tangent((sp.sin(phi), 0, sp.cos(phi))).T
    Matrix([[0, 1, 0]])
    >>> default_tangent((sp.cos(phi), sp.sin(phi), 0)).T
    Matrix([[-sin(phi), cos(phi), 0]])
    """
    n = as_vector(n, "normal", 3)
    if vanishes(n[0]) and vanishes(n[1]):
        return sp.Matrix([1, 0, 0])
    t = sp.Matrix([0, 0, 1]).cross(n)
    norm = _norm_exact(t)
    t = t if norm == 1 else t / norm
    if _irrationals(t) <= _irrationals(n):
        return t
    v = n - sp.Matrix([1, 0, 0])
    return (sp.Matrix([0, 1, 0]) - v * n[1] / (1 - n[0])).applyfunc(lambda e: sp.expand(sp.radsimp(e)))


def perpendicular_pair(u) -> tuple:
    """Two vectors spanning the plane orthogonal to the (non-zero) vector ``u``.

    Not normalised: they serve as constraint directions, where only the span matters.
    """
    u = as_vector(u, "axis", 3)
    if vanishes(u[0]) and vanishes(u[1]):
        a = sp.Matrix([1, 0, 0])
    else:
        a = sp.Matrix([0, 0, 1]).cross(u)
    return a, u.cross(a)


def contact_frame(n, t) -> sp.Matrix:
    """R_i = [n̂ t̂ ô] with ô = n̂ × t̂ (columns in {N})."""
    n = as_vector(n, "normal", 3)
    t = as_vector(t, "tangent", 3)
    o = n.cross(t).applyfunc(lambda e: reduce_trig(e) if e.free_symbols else sp.expand(e))
    return sp.Matrix.hstack(n, t, o)
