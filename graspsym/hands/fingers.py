"""Fingers: serial chains of R and P joints, fixed to a palm at their base (hands: :mod:`.hand`).

A finger is built from a standard Denavit–Hartenberg table (rows
``(θ, d, a, α)``, joint ``k`` turning about / sliding along ``z_{k−1}``;
``A_k = Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α)``), in the plane from link
lengths, or from joint axes: :meth:`Finger.from_axes` (the product of
exponentials, Lynch & Park's space form), :meth:`Finger.modified_dh` (Craig's
convention, as in the BarrettHand manual) and :meth:`Finger.chain` (a joint by
its origin and axis in the parent link, as in URDF).  All three build the same
*chain*: link ``k``'s frame is ``T_k = T_{k−1} · pre_k · M_k(q_k) · post_k`` with
``M_k`` a rotation about (R) or a translation along (P) the unit axis ``a_k``.  Link ``k`` is moved by joints ``1..k``; link 0 is the finger's base,
fixed to the palm.  Forward kinematics is exact; nothing is simplified.
Fingers are read-only values: ``Finger.subs`` and ``Finger.moved``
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

from ..errors import InputError, InputTypeError
from .._checks import ReadOnly, as_expr, as_rigid, as_values, as_vector, describe, substitute
from ..kinematics.joints import JointKind
from ..kinematics.spatial import apply_transform, matmul, rot_axis, rot_x, rot_y, rot_z, transform, unit_vector

__all__ = ["Finger", "dh_transform"]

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
        raise InputError(f"dh[{k}]: joint kind must be 'R' or 'P' (fingers are serial R/P chains), got {kind!r}")
    return found



def _values(values, name: str) -> list:
    """One scalar per joint or link: a list, tuple or vector of numbers or expressions (no strings)."""
    if isinstance(values, sp.MatrixBase) and 1 in values.shape:
        values = list(values)
    elif hasattr(values, "tolist") and getattr(values, "ndim", None) == 1:      # a numpy vector
        values = values.tolist()
    if not isinstance(values, (list, tuple)):
        raise InputTypeError(f"{name}: expected a list of values, one per joint, got {describe(values)}")
    return [as_expr(v, f"{name}[{k}]") for k, v in enumerate(values)]

class Finger(ReadOnly, Printable):
    """A serial chain of revolute (R) and prismatic (P) joints (read-only once built).

    Parameters
    ----------
    dh : sequence of rows
        Each row ``(θ, d, a, α)`` or ``(θ, d, a, α, kind)`` with kind ``"R"``
        (θ is the joint variable) or ``"P"`` (d is the joint variable), or a
        :class:`~graspsym.kinematics.joints.JointKind`.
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

    def __init__(self, dh, base=None, name=None, planar=False, *, _steps=None):
        if _steps is not None:
            self._build_chain(_steps, base, name, planar)
            return
        if isinstance(dh, (str, bytes)) or not hasattr(dh, "__iter__"):
            raise InputTypeError(f"dh: expected a sequence of DH rows (θ, d, a, α[, kind]), got {describe(dh)}")
        kinds, q, table = [], [], []
        for k, row in enumerate(dh):
            if not isinstance(row, (tuple, list)) or len(row) not in (4, 5):
                got = f"length {len(row)}" if isinstance(row, (tuple, list)) else describe(row)
                raise InputError(f"dh[{k}]: expected a DH row (θ, d, a, α) or (θ, d, a, α, kind), got {got}: {row!r}")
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
            frames.append(matmul(frames[-1], dh_transform(theta, d, a, alpha)))
        self.frames = tuple(sp.ImmutableMatrix(F) for F in frames)
        self.steps = None
        self._axes = tuple((kind, self.frames[j][:3, 2], self.frames[j][:3, 3]) for j, kind in enumerate(self.kinds))
        self._freeze()

    # -- chains from joint axes ---------------------------------------------
    def _build_chain(self, steps, base, name, planar):
        kinds, q, checked = [], [], []
        for k, st in enumerate(steps):
            if not isinstance(st, (tuple, list)) or len(st) != 6:
                raise InputError(f"steps[{k}]: expected (kind, q, value, pre, axis, post), got {st!r}")
            kind = _joint_kind(st[0], k)
            qk, value = as_expr(st[1], f"steps[{k}].q"), as_expr(st[2], f"steps[{k}].value")
            pre, post = as_rigid(st[3], f"steps[{k}].pre"), as_rigid(st[5], f"steps[{k}].post")
            axis = unit_vector(st[4], f"steps[{k}].axis")
            if isinstance(qk, sp.Symbol) and sp.expand(sp.diff(value, qk)) != 1:
                raise InputError(f"steps[{k}].value: expected the joint variable plus a constant offset "
                                 f"({qk} + c), got {value} (turn the axis round for −{qk})")
            kinds.append(kind)
            q.append(qk)
            checked.append((kind, qk, value, sp.ImmutableMatrix(pre), sp.ImmutableMatrix(axis), sp.ImmutableMatrix(post)))
        self.kinds, self.q, self.n = tuple(kinds), tuple(q), len(checked)
        self.dh, self.steps = None, tuple(checked)
        self.base = sp.ImmutableMatrix(transform() if base is None else as_rigid(base, "base"))
        self.name, self.planar = name, bool(planar)
        frames, axes = [self.base], []
        for kind, _, value, pre, axis, post in self.steps:
            at = matmul(frames[-1], pre)
            axes.append((kind, matmul(at[:3, :3], axis), at[:3, 3]))
            frames.append(matmul(at, _motion(kind, axis, value), post))
        self.frames = tuple(sp.ImmutableMatrix(F) for F in frames)
        self._axes = tuple(axes)
        self._freeze()

    @classmethod
    def chain(cls, joints, base=None, name=None) -> "Finger":
        """A serial chain given joint by joint as in URDF: ``(kind, q, origin, axis)``, or
        ``(kind, q, origin, axis, offset)``.

        ``origin`` is the joint frame's pose in the parent link's frame (4x4; the parent of
        joint 1 is the finger's base), ``axis`` the joint axis in that joint frame (normalised
        exactly), and the child link's frame is the joint frame moved by ``q + offset`` about
        (R) or along (P) the axis.  ``base``: the base's pose in the palm frame {N}.
        """
        steps = []
        for k, j in enumerate(_rows(joints, "joints")):
            if len(j) not in (4, 5):
                raise InputError(f"joints[{k}]: expected (kind, q, origin, axis[, offset]), got {len(j)} items")
            offset = j[4] if len(j) == 5 else 0
            steps.append((j[0], j[1], as_expr(j[1], f"joints[{k}].q") + as_expr(offset, f"joints[{k}].offset"),
                          j[2], j[3], transform()))
        return cls(None, base=base, name=name, _steps=steps)

    @classmethod
    def from_axes(cls, joints, q, tip, home=None, base=None, name=None) -> "Finger":
        """A finger from its joint axes at the home configuration (product of exponentials).

        Lynch & Park's space form, T_k(q) = e^{[S₁]q₁} ⋯ e^{[S_k]q_k} M_k, with every quantity in
        the finger's base frame at q = 0:

        joints : per joint ``("R", ω, r)`` (unit direction ω — normalised exactly — and a point r
            on the axis) or ``("P", v)`` (the sliding direction)
        q : the joint variables
        tip : the last link's frame at home, M_n: a 4x4 pose or a point (then oriented as the base)
        home : optional poses M_1 … M_{n−1} of the other links' frames at home (default: at the
            next joint's point r, oriented as the base) — a contact "on link k" is fixed to M_k

        The finger is the same chain as its DH description would give (tested): forward
        kinematics, joint axes and Z agree for every q.
        """
        rows = _rows(joints, "joints")
        q = list(q)
        if len(q) != len(rows):
            raise InputError(f"q: expected one joint variable per joint ({len(rows)}), got {len(q)}")
        spec = []
        for k, j in enumerate(rows):
            kind = _joint_kind(j[0] if j else None, k)
            if kind is JointKind.R:
                if len(j) != 3:
                    raise InputError(f"joints[{k}]: a revolute joint is ('R', direction, point), got {j!r}")
                spec.append((kind, unit_vector(j[1], f"joints[{k}].direction"), as_vector(j[2], f"joints[{k}].point", 3)))
            else:
                if len(j) != 2:
                    raise InputError(f"joints[{k}]: a prismatic joint is ('P', direction), got {j!r}")
                spec.append((kind, unit_vector(j[1], f"joints[{k}].direction"), None))
        n = len(spec)
        if isinstance(tip, sp.MatrixBase) and tip.shape == (4, 4) or (isinstance(tip, (list, tuple)) and len(tip) == 4):
            M_tip = as_rigid(tip, "tip")
        else:
            M_tip = transform(p=as_vector(tip, "tip", 3))
        if home is None:
            home = [transform(p=spec[k + 1][2]) if spec[k + 1][2] is not None else transform(p=M_tip[:3, 3])
                    for k in range(n - 1)]
        home = [as_rigid(M, f"home[{k}]") for k, M in enumerate(home)]
        if len(home) != n - 1:
            raise InputError(f"home: expected the poses of links 1..{n - 1} ({n - 1} matrices), got {len(home)}")
        M = [transform()] + home + [M_tip]
        steps = []
        for k, (kind, u, r) in enumerate(spec):
            P = transform(p=r) if kind is JointKind.R else transform()
            Minv = _inverse(M[k])
            steps.append((kind, q[k], q[k], Minv * P, u, _inverse(P) * M[k + 1]))
        return cls(None, base=base, name=name, _steps=steps)

    @classmethod
    def modified_dh(cls, rows, tip=None, base=None, name=None, q=None) -> "Finger":
        """A finger from Craig's (modified) DH table: rows ``(a_{i−1}, α_{i−1}, d_i, θ_i[, kind])``,
        ``T_i = Rot_x(α_{i−1}) Trans_x(a_{i−1}) Rot_z(θ_i) Trans_z(d_i)``; θ_i (R) or d_i (P) holds the
        joint variable (plus any offset: ``q + Φ``).  ``tip``: an optional last row
        ``(a, α, d, θ)`` of constants, the fingertip frame (Craig's tool frame).  ``q``: the joint
        variables, needed when an offset is itself a symbol (``q + φ``: which symbol moves?)."""
        steps, table = [], _rows(rows, "rows")
        if q is not None and len(list(q)) != len(table):
            raise InputError(f"q: expected one joint variable per row ({len(table)}), got {len(list(q))}")
        for k, row in enumerate(table):
            if len(row) not in (4, 5):
                raise InputError(f"rows[{k}]: expected (a, α, d, θ) or (a, α, d, θ, kind), got {row!r}")
            a, alpha, d, theta = (as_expr(v, f"rows[{k}][{i}]") for i, v in enumerate(row[:4]))
            kind = _joint_kind(row[4] if len(row) == 5 else "R", k)
            value = theta if kind is JointKind.R else d
            var = as_expr(list(q)[k], f"q[{k}]") if q is not None else _variable(value, k)
            pre = transform(rot_x(alpha)) * transform(p=(a, 0, 0))
            post = transform(p=(0, 0, d)) if kind is JointKind.R else transform(rot_z(theta))
            axis = (0, 0, 1)
            if isinstance(var, sp.Symbol) and sp.diff(value, var) == -1:
                axis, value = (0, 0, -1), -value           # θ = −q + c: the same motion about −ẑ by q − c
            steps.append((kind, var, value, pre, axis, post))
        if tip is not None:
            a, alpha, d, theta = as_vector(tip, "tip", 4)
            last = transform(rot_x(alpha)) * transform(p=(a, 0, 0)) * transform(rot_z(theta)) * transform(p=(0, 0, d))
            kind, var, value, pre, axis, post = steps[-1]
            steps[-1] = (kind, var, value, pre, axis, post * last)
        return cls(None, base=base, name=name, _steps=steps)

    @classmethod
    def planar(cls, lengths, q, base=(0, 0), base_angle=0, name=None) -> "Finger":
        """A planar chain of revolute joints: link k of length ``lengths[k]``, angle ``q[k]``.

        ``base`` is the first joint's position in the plane, ``base_angle`` the
        direction of link 1 at q = 0.
        """
        lengths, q = _values(lengths, "lengths"), _values(q, "q")
        if len(lengths) != len(q):
            raise InputError(f"q: expected one joint variable per link ({len(lengths)}), got {len(q)}")
        bx, by = as_vector(base, "base", 2)
        T = transform(rot_z(as_expr(base_angle, "base_angle")), (bx, by, 0))
        return cls([(qk, 0, lk, 0) for lk, qk in zip(lengths, q)], base=T, name=name, planar=True)

    def subs(self, values: dict) -> "Finger":
        """The finger with symbols replaced in its DH table or chain and base (a configuration, chosen lengths)."""
        values = as_values(values)
        if self.steps is not None:
            sub = lambda e: substitute(sp.sympify(e, strict=True), values)
            steps = [(kind, sub(qk), sub(v), sub(pre), sub(axis), sub(post)) for kind, qk, v, pre, axis, post in self.steps]
            return Finger(None, base=substitute(self.base, values), name=self.name, planar=self.planar, _steps=steps)
        rows = [tuple(substitute(sp.sympify(x, strict=True), values) for x in row) + (kind,) for row, kind in zip(self.dh, self.kinds)]
        return Finger(rows, base=substitute(self.base, values), name=self.name, planar=self.planar)

    def moved(self, T) -> "Finger":
        """The finger with its base moved by the rigid transform T (``base → T·base``); a spatial finger."""
        T = as_rigid(T, "T")
        if self.steps is not None:
            return Finger(None, base=T * self.base, name=self.name, _steps=self.steps)
        return Finger([(*row, kind) for row, kind in zip(self.dh, self.kinds)], base=T * self.base, name=self.name)

    def as_steps(self) -> tuple:
        """The chain steps ``(kind, q, value, pre, axis, post)`` (see the module docstring); a DH finger's
        joint k turns about ẑ of frame k−1 (slides along it), then its row's constant part follows."""
        if self.steps is not None:
            return self.steps
        out = []
        for (theta, d, a, alpha), kind, qk in zip(self.dh, self.kinds, self.q):
            if kind is JointKind.R:
                out.append((kind, qk, theta, transform(), (0, 0, 1), dh_transform(0, d, a, alpha)))
            else:
                out.append((kind, qk, d, transform(rot_z(theta)), (0, 0, 1), dh_transform(0, 0, a, alpha)))
        return tuple(out)

    def shifted(self, dq) -> "Finger":
        """The finger with every joint moved on by ``dq`` (one value per joint): q_j → q_j + dq_j."""
        dq = _values(dq, "dq")
        if len(dq) != self.n:
            raise InputError(f"dq: expected {self.n} values (one per joint), got {len(dq)}")
        if self.steps is not None:
            steps = [(kind, qk, v + d, pre, axis, post)
                     for (kind, qk, v, pre, axis, post), d in zip(self.steps, dq)]
            return Finger(None, base=self.base, name=self.name, planar=self.planar, _steps=steps)
        rows = [((th + d, dd, a, al) if kind is JointKind.R else (th, dd + d, a, al)) + (kind,)
                for (th, dd, a, al), kind, d in zip(self.dh, self.kinds, dq)]
        return Finger(rows, base=self.base, name=self.name, planar=self.planar)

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

    def skeleton(self) -> list:
        """The points [ζ_1, …, ζ_n, tip] in {N}: link k is the segment from joint k's point to joint k+1's
        (the tip for the last link) — the DH frame origins for a DH finger, the joint points for a chain."""
        return [zeta for _, _, zeta in self._axes] + [self.tip()]

    def segment(self, link: int) -> tuple:
        """(start, end) of link ``link`` (from 1) in {N}: joint ``link``'s point and the next joint's (or the tip)."""
        self._check_link(link)
        pts = self.skeleton()
        return pts[link - 1], pts[link]

    def point_on(self, link: int, fraction) -> sp.Matrix:
        """The point a ``fraction`` of the way along link ``link`` (0: its joint, 1: the next joint or the tip).

        A number must lie in [0, 1] (checked exactly); a symbol is taken as given.  The point is fixed to
        the link: a contact there moves with joints 1..link (``Contact(..., finger=, link=)``)."""
        start, end = self.segment(link)
        t = as_expr(fraction, "fraction")
        if t.is_number and not (sp.sign(t) >= 0 and sp.sign(1 - t) >= 0):
            raise InputError(f"fraction: expected a number in [0, 1] along link {link}, got {t}")
        return start + t * (end - start)

    def joint_axes(self) -> list:
        """``[(kind, ẑ_j, ζ_j)]``: unit axis and a point on it, in {N}, for each joint."""
        return list(self._axes)

    def _check_link(self, k, allow_zero=False):
        lo = 0 if allow_zero else 1
        if isinstance(k, bool) or not isinstance(k, int) or not lo <= k <= self.n:
            raise InputError(f"link: finger {self.name or ''} has links {lo}..{self.n}, got {k!r}")

    def _sympystr(self, printer) -> str:
        head = f"Finger {self.name or ''} ({''.join(k.name for k in self.kinds)}, {self.n} joints)"
        if self.steps is not None:
            home = {qk: 0 for qk in self.q if isinstance(qk, sp.Symbol)}
            rows = [f"  {j + 1}: {kind.name}  axis={list(z.subs(home))}  at={list(zeta.subs(home))} (home)"
                    for j, (kind, z, zeta) in enumerate(self._axes)]
            return "\n".join([head] + rows)
        rows = [f"  {j + 1}: {kind.name}  θ={printer.doprint(r[0])}  d={printer.doprint(r[1])}  "
                f"a={printer.doprint(r[2])}  α={printer.doprint(r[3])}" for j, (kind, r) in enumerate(zip(self.kinds, self.dh))]
        return "\n".join([head] + rows)

    def _latex(self, printer) -> str:
        from ..printing.printers import latex              # lengths as decimals (0.4318), sums positive-first
        if self.steps is not None:
            home = {qk: 0 for qk in self.q if isinstance(qk, sp.Symbol)}
            body = r"\\[3pt] ".join(r"%d & \mathrm{%s} & %s & %s" % (j + 1, kind.name, latex(z.subs(home).T),
                                                                      latex(zeta.subs(home).T))
                                    for j, (kind, z, zeta) in enumerate(self._axes))
            return (r"\begin{array}{cccc} j & & \hat z_j \text{ (home)} & \zeta_j \text{ (home)} \\ \hline %s "
                    r"\end{array}" % body)
        body = r"\\[3pt] ".join(r"%d & \mathrm{%s} & %s & %s & %s & %s" % (j + 1, kind.name, *(latex(x) for x in r))
                                for j, (kind, r) in enumerate(zip(self.kinds, self.dh)))
        return (r"\begin{array}{cccccc} j & & \theta_j & d_j & a_j & \alpha_j \\ \hline %s \end{array}" % body)


def _rows(value, name: str) -> list:
    if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__"):
        raise InputTypeError(f"{name}: expected a sequence of joints, got {describe(value)}")
    rows = list(value)
    for k, r in enumerate(rows):
        if not isinstance(r, (tuple, list)):
            raise InputTypeError(f"{name}[{k}]: expected a tuple, got {describe(r)}")
    if not rows:
        raise InputError(f"{name}: a finger needs at least one joint")
    return rows


def _variable(value, k):
    """The joint variable in ``q + offset``: the one symbol in it, or the value when it has none."""
    syms = sorted(sp.sympify(value, strict=True).free_symbols, key=str)
    if len(syms) > 1:
        raise InputError(f"rows[{k}]: the joint value {value} has the symbols {[str(x) for x in syms]}; name the "
                         "joint variables with q=[...]")
    return syms[0] if syms else value


def _inverse(T) -> sp.Matrix:
    R, p = T[:3, :3], T[:3, 3]
    return transform(R.T, -R.T * p)


def _motion(kind, axis, value) -> sp.Matrix:
    """M(q): rotation by ``value`` about the unit ``axis`` (R), or translation ``value·axis`` (P); a
    coordinate axis ±x̂, ±ŷ, ±ẑ gives the textbook rotation, others Rodrigues' formula."""
    if kind is JointKind.P:
        return transform(p=tuple(value * a for a in axis))
    for k, rot in enumerate((rot_x, rot_y, rot_z)):
        e = [0, 0, 0]
        e[k] = 1
        if list(axis) == e:
            return transform(rot(value))
        if list(axis) == [-x for x in e]:
            return transform(rot(-value))
    return transform(rot_axis(axis, value))


def _as3(local) -> sp.Matrix:
    v = as_vector(local, "local", (2, 3))
    return v if len(v) == 3 else sp.Matrix([v[0], v[1], 0])
