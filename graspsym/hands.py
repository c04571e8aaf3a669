"""Hands: a fixed palm and fingers that are serial chains of R and P joints.

A finger is built from a standard Denavit–Hartenberg table (rows
``(θ, d, a, α)``, joint ``k`` turning about / sliding along ``z_{k−1}``;
``A_k = Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α)``) or, in the plane, from link
lengths.  Link ``k`` is moved by joints ``1..k``; link 0 is the finger's base,
fixed to the palm.  Forward kinematics is exact; nothing is simplified.
Fingers and hands are read-only values: ``Finger.subs`` and ``Finger.moved``
make new ones.

>>> import sympy as sp
>>> q1, q2 = sp.symbols('q1 q2')
>>> f = Finger.planar([1, 1], [q1, q2])
>>> f.link_point(2, (0, 0, 0)).T
Matrix([[-sin(q1)*sin(q2) + cos(q1)*cos(q2) + cos(q1), sin(q1)*cos(q2) + sin(q1) + sin(q2)*cos(q1), 0]])
"""
from __future__ import annotations

import sympy as sp
from sympy.printing.defaults import Printable

from ._checks import ReadOnly, as_expr, as_rigid, as_values, as_vector, describe
from .joints import JointKind
from .spatial import apply_transform, rot_z, transform

__all__ = ["Finger", "Hand", "dh_transform"]

_FINGER_JOINTS = (JointKind.R, JointKind.P)


def dh_transform(theta, d, a, alpha) -> sp.Matrix:
    """Standard DH link transform Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α) (4x4)."""
    theta, d, a, alpha = (as_expr(v, n) for v, n in zip((theta, d, a, alpha), ("theta", "d", "a", "alpha")))
    ct, st, ca, sa = sp.cos(theta), sp.sin(theta), sp.cos(alpha), sp.sin(alpha)
    return sp.Matrix([[ct, -st * ca, st * sa, a * ct],
                      [st, ct * ca, -ct * sa, a * st],
                      [0, sa, ca, d],
                      [0, 0, 0, 1]])


def _joint_kind(kind, k: int) -> JointKind:
    found = kind if isinstance(kind, JointKind) else JointKind.__members__.get(kind) if isinstance(kind, str) else None
    if found not in _FINGER_JOINTS:
        raise ValueError(f"dh[{k}]: joint kind must be 'R' or 'P' (fingers are serial R/P chains), got {kind!r}")
    return found


class Finger(ReadOnly, Printable):
    """A serial chain of revolute (R) and prismatic (P) joints (read-only once built).

    Parameters
    ----------
    dh : sequence of rows
        Each row ``(θ, d, a, α)`` or ``(θ, d, a, α, kind)`` with kind ``"R"``
        (θ is the joint variable) or ``"P"`` (d is the joint variable), or a
        :class:`~graspsym.joints.JointKind`.
    base : 4x4 transform, optional
        Pose of the finger's frame 0 in the palm frame {N}: a proper rigid
        transform (rotation with det +1, checked exactly).
    name : str, optional
    planar : bool
        True for chains in the xy-plane (joint axes ẑ).

    Attributes: ``kinds`` (a ``JointKind`` per joint), ``q`` (joint variables,
    symbols or numbers), ``n`` (number of joints), ``dh`` (the rows ``(θ, d, a, α)``),
    ``base``, ``frames`` (T_0 … T_n in {N}, ``ImmutableMatrix``).
    """

    def __init__(self, dh, base=None, name=None, planar=False):
        if isinstance(dh, (str, bytes)) or not hasattr(dh, "__iter__"):
            raise TypeError(f"dh: expected a sequence of DH rows (θ, d, a, α[, kind]), got {describe(dh)}")
        kinds, q, table = [], [], []
        for k, row in enumerate(dh):
            if not isinstance(row, (tuple, list)) or len(row) not in (4, 5):
                got = f"length {len(row)}" if isinstance(row, (tuple, list)) else describe(row)
                raise ValueError(f"dh[{k}]: expected a DH row (θ, d, a, α) or (θ, d, a, α, kind), got {got}: {row!r}")
            kind = _joint_kind(row[4] if len(row) == 5 else "R", k)
            theta, d, a, alpha = (as_expr(v, f"dh[{k}][{i}]") for i, v in enumerate(row[:4]))
            kinds.append(kind)
            q.append(theta if kind is JointKind.R else d)
            table.append((theta, d, a, alpha))
        self.kinds, self.q, self.dh = tuple(kinds), tuple(q), tuple(table)
        self.n = len(table)
        base = transform() if base is None else as_rigid(base, "base")
        self.base = sp.ImmutableMatrix(base)
        self.name = name
        self.planar = bool(planar)
        frames = [self.base]
        for theta, d, a, alpha in table:
            frames.append(frames[-1] * dh_transform(theta, d, a, alpha))
        self.frames = tuple(sp.ImmutableMatrix(F) for F in frames)
        self._freeze()

    @classmethod
    def planar(cls, lengths, q, base=(0, 0), base_angle=0, name=None) -> "Finger":
        """A planar chain of revolute joints: link k of length ``lengths[k]``, angle ``q[k]``.

        ``base`` is the first joint's position in the plane, ``base_angle`` the
        direction of link 1 at q = 0.
        """
        lengths, q = list(lengths), list(q)
        if len(lengths) != len(q):
            raise ValueError(f"q: expected one joint variable per link ({len(lengths)}), got {len(q)}")
        bx, by = as_vector(base, "base", 2)
        T = transform(rot_z(base_angle), (bx, by, 0))
        return cls([(qk, 0, lk, 0) for lk, qk in zip(lengths, q)], base=T, name=name, planar=True)

    def subs(self, values: dict) -> "Finger":
        """The finger with symbols replaced in its DH table and base (a configuration, chosen lengths)."""
        values = as_values(values)
        rows = [tuple(sp.sympify(x).subs(values) for x in row) + (kind,) for row, kind in zip(self.dh, self.kinds)]
        return Finger(rows, base=self.base.subs(values), name=self.name, planar=self.planar)

    def moved(self, T) -> "Finger":
        """The finger with its base moved by the rigid transform T (``base → T·base``); a spatial finger."""
        T = as_rigid(T, "T")
        return Finger([(*row, kind) for row, kind in zip(self.dh, self.kinds)], base=T * self.base, name=self.name)

    # -- kinematics -------------------------------------------------------
    def link_frame(self, k: int) -> sp.Matrix:
        """T_k, the pose of link k in {N} (k = 0: the base)."""
        self._check_link(k, allow_zero=True)
        return self.frames[k]

    def link_point(self, k: int, local) -> sp.Matrix:
        """A point fixed in link k, given in link k's frame, expressed in {N} (3x1)."""
        self._check_link(k, allow_zero=True)
        return apply_transform(self.frames[k], _as3(local))

    def tip(self) -> sp.Matrix:
        """Origin of the last link frame in {N} (3x1)."""
        return self.frames[-1][:3, 3]

    def joint_axes(self) -> list:
        """``[(kind, ẑ_j, ζ_j)]``: unit axis and a point on it, in {N}, for each joint."""
        return [(kind, self.frames[j][:3, 2], self.frames[j][:3, 3]) for j, kind in enumerate(self.kinds)]

    def _check_link(self, k, allow_zero=False):
        lo = 0 if allow_zero else 1
        if isinstance(k, bool) or not isinstance(k, int) or not lo <= k <= self.n:
            raise ValueError(f"link: finger {self.name or ''} has links {lo}..{self.n}, got {k!r}")

    def _sympystr(self, printer) -> str:
        head = f"Finger {self.name or ''} ({''.join(k.name for k in self.kinds)}, {self.n} joints)"
        rows = [f"  {j + 1}: {kind.name}  θ={printer.doprint(r[0])}  d={printer.doprint(r[1])}  "
                f"a={printer.doprint(r[2])}  α={printer.doprint(r[3])}" for j, (kind, r) in enumerate(zip(self.kinds, self.dh))]
        return "\n".join([head] + rows)

    def _latex(self, printer) -> str:
        from .display import latex              # lengths as decimals (0.4318), sums positive-first
        body = r"\\[3pt] ".join(r"%d & \mathrm{%s} & %s & %s & %s & %s" % (j + 1, kind.name, *(latex(x) for x in r))
                                for j, (kind, r) in enumerate(zip(self.kinds, self.dh)))
        return (r"\begin{array}{cccccc} j & & \theta_j & d_j & a_j & \alpha_j \\ \hline %s \end{array}" % body)


def _as3(local) -> sp.Matrix:
    v = as_vector(local, "local", (2, 3))
    return v if len(v) == 3 else sp.Matrix([v[0], v[1], 0])


class Hand(ReadOnly, Printable):
    """A fixed palm (frame {N}) and fingers (read-only once built).

    The joint vector ``q`` stacks the fingers' joint variables finger by finger.

    >>> import sympy as sp
    >>> q = sp.symbols('q1:3')
    >>> h = Hand([Finger.planar([1], [q[0]], base=(-1, 0)), Finger.planar([1], [q[1]], base=(1, 0))])
    >>> h.nq, h.q
    (2, (q1, q2))
    """

    def __init__(self, fingers=(), name=None):
        fingers = tuple(fingers)
        for k, f in enumerate(fingers):
            if not isinstance(f, Finger):
                raise TypeError(f"fingers[{k}]: expected a Finger, got {describe(f)}")
        names = [f.name for f in fingers if f.name is not None]
        if len(set(names)) != len(names):
            raise ValueError(f"fingers: finger names must be distinct, got {names}")
        self.fingers = fingers
        self.name = name
        self._freeze()

    @property
    def planar(self) -> bool:
        return all(f.planar for f in self.fingers)

    @property
    def q(self) -> tuple:
        """All joint variables, finger by finger."""
        return tuple(qj for f in self.fingers for qj in f.q)

    @property
    def nq(self) -> int:
        return sum(f.n for f in self.fingers)

    def finger_index(self, key) -> int:
        """Position in ``fingers`` of the finger numbered ``key`` (from 1) or named ``key``."""
        if isinstance(key, int) and not isinstance(key, bool) and 1 <= key <= len(self.fingers):
            return key - 1
        for k, f in enumerate(self.fingers):
            if f.name is not None and f.name == key:
                return k
        raise ValueError(f"finger: the hand has fingers 1..{len(self.fingers)}"
                         f"{' named ' + str([f.name for f in self.fingers]) if any(f.name for f in self.fingers) else ''}, "
                         f"got finger {key!r}")

    def finger(self, key) -> Finger:
        """The finger numbered ``key`` (from 1) or named ``key``."""
        return self.fingers[self.finger_index(key)]

    def offset(self, finger: int) -> int:
        """Column of the finger's first joint in q."""
        return sum(f.n for f in self.fingers[:finger])

    def Z(self, on, c) -> sp.Matrix:
        """Z_i = [[d_i,1 … d_i,nq], [l_i,1 … l_i,nq]] (6 x n_q) for a point c on body ``on``.

        Revolute joint j: d = ẑ_j × (c − ζ_j), l = ẑ_j; prismatic: d = ẑ_j, l = 0;
        zero for joints not between the palm and the touching link.
        """
        Z = sp.zeros(6, self.nq)
        if on == "palm":
            return Z
        fi = self.finger_index(on[0])
        finger = self.fingers[fi]
        if not 1 <= on[1] <= finger.n:
            raise ValueError(f"on: finger {on[0]!r} has links 1..{finger.n}, got link {on[1]}")
        off = self.offset(fi)
        for j, (kind, z, zeta) in enumerate(finger.joint_axes()[: on[1]]):
            if kind is JointKind.R:
                Z[:3, off + j] = z.cross(c - zeta)
                Z[3:, off + j] = z
            else:
                Z[:3, off + j] = z
        return Z

    def _sympystr(self, printer) -> str:
        return "\n".join([f"Hand {self.name or ''}: palm + {len(self.fingers)} fingers, n_q = {self.nq}"]
                         + [printer.doprint(f) for f in self.fingers])

    def _latex(self, printer) -> str:
        return r"\text{Hand: palm} + %d\text{ fingers},\ n_q = %d" % (len(self.fingers), self.nq)
