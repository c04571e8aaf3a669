"""The mechanisms of lectures 1–2: bodies joined by joints, counted (Grübler) and against their rank.

Planar: a free and a pinned body, the four-bar, the three-bar (rigid, or instantaneously mobile
when its joints line up), a body on three frictionless contacts.  Spatial: the Puma 560 (standard DH,
free or with its end effector fixed) and Bennett's overconstrained 4R loop.  Every factory returns a
fresh, exact :class:`graspsym.kinematics.mechanism.Mechanism`; each docstring says what geometry
was chosen so that the lecture's statements come out true.

>>> four_bar().grubler().raw, four_bar().mobility()
(1, 1)
>>> puma560_fixed().grubler().raw, puma560_fixed().mobility()
(0, 0)
"""
from __future__ import annotations

import sympy as sp

from ...errors import InputError
from ..._checks import as_expr, as_vector
from ...hands.fingers import Finger, dh_transform
from ...kinematics.mechanism import GROUND, Mechanism

__all__ = ["free_body", "pinned_body", "four_bar", "three_bar", "PUMA560_DH", "PUMA560_CONFIG", "puma560_chain",
           "puma560", "puma560_fixed", "bennett_linkage", "concurrent_contacts", "bennett", "bennett_angles",
           "bennett_chain", "bennett_closure", "bennett_constant", "spatial_four_r"]

pi = sp.pi


def free_body() -> Mechanism:
    """One free planar body: N = 2 (ground and the body), no joint, F = 3."""
    m = Mechanism(planar=True, name="free body")
    m.add_body("body")
    return m


def pinned_body(p=(0, 0)) -> Mechanism:
    """A planar body with a revolute joint to ground at ``p``: 3 dof − 2 constraints = 1 dof.

    The joint's two constraint equations are the rows of the constraint matrix:
    the velocity of the body point at ``p`` vanishes (the lecture's p_x = p_y = 0).
    """
    m = Mechanism(planar=True, bodies=["body"], name="pinned body")
    m.add_joint("R", GROUND, "body", point=p)
    return m


def four_bar(O=(0, 0), A=(1, 2), B=(4, 3), Q=(4, 0)) -> Mechanism:
    """The planar four-bar: ground pivots O, Q; crank O–A, coupler A–B, rocker B–Q.

    ::

              A o---------o B
               /           \\
              /             \\
           O o               o Q
          /////////////////////

    Links are numbered as in the lecture: 1 crank, 2 coupler, 3 rocker, 4 ground.
    Counted body by body: 4 bodies × 3 = 12 dof, 4 pins × 2 + 3 (ground fixed) = 11
    constraints, 1 dof.  The default geometry is a generic (non-singular) one.
    """
    for name, P in (("O", O), ("A", A), ("B", B), ("Q", Q)):
        as_vector(P, name, dims=2)
    m = Mechanism(planar=True, bodies=["link 1", "link 2", "link 3"], name="four-bar")
    m.add_joint("R", GROUND, "link 1", point=O)
    m.add_joint("R", "link 1", "link 2", point=A)
    m.add_joint("R", "link 2", "link 3", point=B)
    m.add_joint("R", "link 3", GROUND, point=Q)
    return m


def three_bar(apex=(1, 1), base=2) -> Mechanism:
    """Two links pinned to ground at (0, 0) and (base, 0) and to each other at ``apex``.

    ::

                 apex
                  o
                 / \\            aligned:   o------o------o
                /   \\                    (0,0)  apex   (base,0)
        (0,0)  o     o (base,0)
              /////////

    N = 3, J = 3: F ≥ 3(3 − 3 − 1) + 3 = 0.  Generic apex: rigid (mobility 0).
    ``apex`` on the base line (``three_bar((1, 0))``, or the "spread base"
    ``three_bar((1, 0), 3)`` with links 1 and 2): the joint centres line up,
    the apex may move instantaneously normal to the line, mobility 1, though
    the links cannot actually move (finite mobility 0).
    """
    as_vector(apex, "apex", dims=2), as_expr(base, "base")
    m = Mechanism(planar=True, bodies=["link A", "link B"], name="three-bar")
    m.add_joint("R", GROUND, "link A", point=(0, 0))
    m.add_joint("R", "link A", "link B", point=apex)
    m.add_joint("R", "link B", GROUND, point=(base, 0))
    return m


#: Standard DH table of the Puma 560, rows (θ, d, a, α) in metres (Corke,
#: Robotics Toolbox ``Puma560``, after Armstrong, Khatib & Burdick 1986).
PUMA560_DH = (
    (0, 0, 0, pi / 2),
    (0, 0, sp.Rational("0.4318"), 0),
    (0, sp.Rational("0.15005"), sp.Rational("0.0203"), -pi / 2),
    (0, sp.Rational("0.4318"), 0, pi / 2),
    (0, 0, 0, -pi / 2),
    (0, 0, 0, 0),
)

#: A generic (non-singular) configuration used by default.
PUMA560_CONFIG = (0, pi / 4, pi / 6, pi / 3, pi / 4, 0)


def puma560_chain(q=PUMA560_CONFIG) -> Finger:
    """The Puma 560 as a serial R chain (standard DH) at joint values ``q``."""
    q = list(q)
    if len(q) != 6:
        raise InputError(f"q: the Puma 560 has 6 joints, got {len(q)} values")
    return Finger([(qk, d, a, al) for qk, (_, d, a, al) in zip(q, PUMA560_DH)], name="Puma 560")


def _serial_mechanism(chain: Finger, name: str, fixed_end: bool) -> Mechanism:
    names = [GROUND] + [f"link {k}" for k in range(1, chain.n + 1)]
    if fixed_end:
        names[-1] = GROUND
    m = Mechanism(bodies=[b for b in names if b != GROUND], name=name)
    for k, (kind, z, zeta) in enumerate(chain.joint_axes()):
        m.add_joint(kind, names[k], names[k + 1], point=zeta, axis=z)
    return m


def puma560(q=PUMA560_CONFIG) -> Mechanism:
    """The Puma 560 as a spatial mechanism: N = 7, six R joints, F = 6(7 − 6 − 1) + 6 = 6."""
    return _serial_mechanism(puma560_chain(q), "Puma 560", fixed_end=False)


def puma560_fixed(q=PUMA560_CONFIG) -> Mechanism:
    """The Puma with its end effector fixed to ground: link 6 becomes ground, N = 6, F = 0.

    Zero freedom: at a generic pose the inverse-kinematics solutions are isolated.
    """
    return _serial_mechanism(puma560_chain(q), "Puma 560, end effector fixed", fixed_end=True)


def bennett_linkage(theta1=pi / 2) -> Mechanism:
    """Bennett's overconstrained spatial 4R loop: count 6(4 − 4 − 1) + 4 = −2, yet it moves.

    Links alternate (a, α) = (2, π/2) and (b, β) = (1, π/6), satisfying Bennett's
    condition a / sin α = b / sin β.  Closure: θ3 = −θ1, θ4 = −θ2 with
    tan(θ1/2) tan(θ2/2) = sin((β + α)/2) / sin((β − α)/2) = −√3; the default θ1 = π/2
    gives θ2 = −2π/3.
    """
    a, al, b, be = 2, pi / 2, 1, pi / 6
    t1 = as_expr(theta1, "theta1")
    t2 = 2 * sp.atan(-sp.sqrt(3) / sp.tan(t1 / 2))
    rows = [(t1, a, al), (t2, b, be), (-t1, a, al), (-t2, b, be)]
    frames = [sp.eye(4)]
    for t, length, twist in rows[:3]:
        frames.append(frames[-1] * dh_transform(t, 0, length, twist))
    names = [GROUND, "link 1", "link 2", "link 3", GROUND]
    m = Mechanism(bodies=names[1:4], name="Bennett linkage")
    for k in range(4):
        m.add_joint("R", names[k], names[k + 1], point=frames[k][:3, 3], axis=frames[k][:3, 2])
    return m


def concurrent_contacts(concurrent: bool = True) -> Mechanism:
    """A planar body touching ground at three frictionless points (PwoF contacts as joints).

    Count: 3(2 − 3 − 1) + 3·2 = 0.  With the three normals meeting at the origin
    the body can rotate instantaneously about that point (mobility 1); moving the
    third contact off the common point makes it immobile (mobility 0).
    """
    r = sp.sqrt(2) / 2
    m = Mechanism(planar=True, bodies=["body"], name="three frictionless contacts")
    m.add_joint("PwoF", GROUND, "body", point=(2, 0), normal=(-1, 0))
    m.add_joint("PwoF", GROUND, "body", point=(0, 2), normal=(0, -1))
    m.add_joint("PwoF", GROUND, "body", point=(1, 1) if concurrent else (1, 2), normal=(-r, -r))
    return m


# -- Bennett's linkage for any geometry, its closure along the one-parameter family; a spatial 4R loop ------

def _dh_cs(c, s, d, a, alpha) -> sp.Matrix:
    """The standard DH transform with the joint angle given by its cosine and sine (exact, no trigonometry)."""
    ca, sa = sp.cos(alpha), sp.sin(alpha)
    return sp.Matrix([[c, -s * ca, s * sa, a * c], [s, c * ca, -c * sa, a * s], [0, sa, ca, d], [0, 0, 0, 1]])


def _bennett_geometry(a, alpha, b, beta):
    from ...algebra import is_zero
    a, alpha, b, beta = (as_expr(v, n) for v, n in ((a, "a"), (alpha, "alpha"), (b, "b"), (beta, "beta")))
    for v, n in ((a, "a"), (b, "b")):
        if not (v.is_positive or v.free_symbols):
            raise InputError(f"{n}: expected a link length > 0, got {v}")
    for v, n in ((alpha, "alpha"), (beta, "beta")):
        if v.is_number and not (0 < v < pi):
            raise InputError(f"{n}: expected a twist angle in (0, π), got {v}")
    if alpha.is_number and beta.is_number and is_zero(alpha - beta):
        raise InputError(f"alpha, beta: Bennett's loop needs two different twists, got α = β = {alpha}")
    if not is_zero(a * sp.sin(beta) - b * sp.sin(alpha)):
        raise InputError(f"a, alpha, b, beta: Bennett's condition a/sin α = b/sin β fails: a/sin α = "
                         f"{a / sp.sin(alpha)}, b/sin β = {b / sp.sin(beta)}; choose b = a sin β / sin α = "
                         f"{a * sp.sin(beta) / sp.sin(alpha)}")
    return a, alpha, b, beta


def bennett_constant(alpha=pi / 2, beta=pi / 6):
    """The constant of Bennett's closure relation tan(θ₁/2) tan(θ₂/2) = sin((β + α)/2) / sin((β − α)/2).

    >>> bennett_constant()
    -sqrt(3)
    """
    alpha, beta = as_expr(alpha, "alpha"), as_expr(beta, "beta")
    return sp.sin((beta + alpha) / 2) / sp.sin((beta - alpha) / 2)


def _half_angle(u):
    """(cos θ, sin θ) of θ = 2 atan u, rationally; u = ∞ (zoo) is θ = π."""
    if u is sp.zoo or u == sp.oo or u == -sp.oo:
        return sp.Integer(-1), sp.Integer(0)
    return (1 - u ** 2) / (1 + u ** 2), 2 * u / (1 + u ** 2)


def _bennett_frames(a, alpha, b, beta, theta1=None, u=None):
    """The four DH transforms of the loop at θ₁ (or at u = tan(θ₁/2)), θ₃ = −θ₁, θ₄ = −θ₂."""
    k = bennett_constant(alpha, beta)
    if u is None:
        u = sp.tan(as_expr(theta1, "theta1") / 2)
    if u is sp.zoo:
        v = sp.Integer(0)
    elif u == 0:
        v = sp.zoo
    else:
        v = k / u if u.free_symbols else sp.radsimp(k / u)
    (c1, s1), (c2, s2) = _half_angle(u), _half_angle(v)
    return [_dh_cs(c1, s1, 0, a, alpha), _dh_cs(c2, s2, 0, b, beta), _dh_cs(c1, -s1, 0, a, alpha),
            _dh_cs(c2, -s2, 0, b, beta)], v


def bennett_angles(theta1=pi / 2, alpha=pi / 2, beta=pi / 6) -> tuple:
    """The joint angles (θ₁, θ₂, θ₃, θ₄) of Bennett's loop closed at θ₁: θ₂ = 2 atan(k / tan(θ₁/2)) with
    k = :func:`bennett_constant`, θ₃ = −θ₁, θ₄ = −θ₂.

    >>> bennett_angles(sp.pi / 2)
    (pi/2, -2*pi/3, -pi/2, 2*pi/3)
    """
    t1 = as_expr(theta1, "theta1")
    u = sp.tan(t1 / 2)
    k = bennett_constant(alpha, beta)
    t2 = sp.Integer(0) if u is sp.zoo else sp.pi if u == 0 else 2 * sp.atan(sp.radsimp(k / u))
    return t1, t2, -t1, -t2


def bennett(a=2, alpha=pi / 2, b=1, beta=pi / 6, theta1=pi / 2) -> Mechanism:
    """Bennett's spatial 4R loop with links (a, α), (b, β), (a, α), (b, β) (no offsets), closed at θ₁.

    Bennett's condition a/sin α = b/sin β is checked exactly (refused otherwise).  Links 1 and 3
    have length a and twist α, link 2 and the ground link length b and twist β; the loop closes for
    every θ₁ with θ₂ from tan(θ₁/2) tan(θ₂/2) = sin((β + α)/2)/sin((β − α)/2), θ₃ = −θ₁, θ₄ = −θ₂
    (:func:`bennett_closure` proves it).  Count 6(4 − 4 − 1) + 4 = −2, instantaneous mobility 1.
    The defaults are :func:`bennett_linkage`'s geometry.

    >>> m = bennett(a=sp.Rational(3, 2), alpha=sp.pi / 3, b=sp.sqrt(3), beta=sp.pi / 2, theta1=sp.pi / 3)
    >>> m.grubler().raw, m.mobility()
    (-2, 1)
    """
    a, alpha, b, beta = _bennett_geometry(a, alpha, b, beta)
    rows, _ = _bennett_frames(a, alpha, b, beta, theta1=theta1)
    frames = [sp.eye(4)]
    for T in rows[:3]:
        frames.append(frames[-1] * T)
    names = [GROUND, "link 1", "link 2", "link 3", GROUND]
    m = Mechanism(bodies=names[1:4], name="Bennett linkage")
    for k in range(4):
        m.add_joint("R", names[k], names[k + 1], point=frames[k][:3, 3].applyfunc(sp.radsimp),
                    axis=frames[k][:3, 2].applyfunc(sp.radsimp))
    return m


def bennett_chain(a=2, alpha=pi / 2, b=1, beta=pi / 6, theta1=pi / 2) -> Finger:
    """Bennett's loop cut open at ground: the serial chain of its four DH rows at θ₁ (:func:`bennett_angles`).

    Its tip frame is its base frame exactly when the loop closes, so that drawing it draws the
    closed loop (the fourth link returns to the first joint).
    """
    a, alpha, b, beta = _bennett_geometry(a, alpha, b, beta)
    t = bennett_angles(theta1, alpha, beta)
    return Finger([(t[0], 0, a, alpha), (t[1], 0, b, beta), (t[2], 0, a, alpha), (t[3], 0, b, beta)],
                  name="Bennett loop")


def bennett_closure(a=2, alpha=pi / 2, b=1, beta=pi / 6, u=None) -> sp.Matrix:
    """T₁T₂T₃T₄ of Bennett's loop along its whole family, as an exact function of u = tan(θ₁/2).

    Each joint's cosine and sine are written rationally in u (θ₂ through tan(θ₂/2) = k/u), so the
    product is a matrix of rational functions; each entry is brought to lowest terms.  It is the
    identity for every u: the loop closes along the one-parameter family, not only at the poses
    one tries.

    >>> bennett_closure() == sp.eye(4)
    True
    """
    a, alpha, b, beta = _bennett_geometry(a, alpha, b, beta)
    u = sp.Symbol("u", real=True) if u is None else as_expr(u, "u")
    rows, _ = _bennett_frames(a, alpha, b, beta, u=u)
    T = rows[0] * rows[1] * rows[2] * rows[3]
    return T.applyfunc(lambda e: sp.cancel(sp.together(e)))


def spatial_four_r(points=((0, 0, 0), (1, 2, 0), (4, 3, 0), (4, 0, 0)), axes=((0, 0, 1),) * 4) -> Mechanism:
    """A spatial loop of four revolute joints through the given axes: ground–link 1–link 2–link 3–ground.

    Joint j is the line through ``points[j]`` along ``axes[j]``.  Count 6(4 − 4 − 1) + 4 = −2.  The
    default is the planar four-bar's pins with all axes along ẑ: parallel axes, and the loop moves in
    its plane (instantaneous mobility 1); tilt one axis and a generic loop is rigid (mobility 0).

    >>> spatial_four_r().mobility(), spatial_four_r(axes=((0, 0, 1),) * 3 + ((0, 1, 1),)).mobility()
    (1, 0)
    """
    if len(points) != 4 or len(axes) != 4:
        raise InputError(f"points, axes: expected four joints (a point and an axis each), got {len(points)} points "
                         f"and {len(axes)} axes")
    names = [GROUND, "link 1", "link 2", "link 3", GROUND]
    m = Mechanism(bodies=names[1:4], name="spatial 4R loop")
    for k in range(4):
        m.add_joint("R", names[k], names[k + 1], point=points[k], axis=axes[k])
    return m
