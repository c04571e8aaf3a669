"""Degrees of freedom by counting: the Grübler–Kutzbach formula.

    F ≥ m (N − 1 − J) + Σ f_j,     m = 3 (planar) or 6 (spatial),

N bodies counting ground (and the grasped object), J joints, f_j the freedoms
joint j affords.  A maintained contact is a joint with f = m − l_i.

The count F_G (``raw``) is the number of velocity variables m(N − 1) minus the
number of constraint rows Σ(m − f_j), so the instantaneous mobility (the nullity
of the constraint matrix, ``Mechanism.mobility``) is never below it; it is above
it exactly when the rows are dependent (a singular configuration or a special
geometry).  A negative count bounds nothing: it gives only F ≥ 0.  A generic
loop with a negative count is rigid, but Bennett's spatial 4R loop has count −2
and moves with one freedom.

>>> g = grubler(7, ["R"] * 6)          # the Puma 560
>>> g.raw, g.F
(6, 6)
>>> print(grubler(4, ["R"] * 4))      # a spatial loop of four revolute joints
F ≥ 6(4 − 4 − 1) + 4(1) = −2 (negative: it gives only F ≥ 0)
"""
from __future__ import annotations

from collections import Counter

from sympy.printing.defaults import Printable

from ..errors import InputError, InputTypeError
from .._checks import as_nonneg_int, describe
from .contacts import ContactModel
from .joints import JointKind

__all__ = ["joint_freedoms", "grubler", "GrublerCount"]


def joint_freedoms(joint, planar: bool = False, name: str = "joint") -> int:
    """Freedoms f_j of a joint given by kind, contact model or plain integer."""
    if isinstance(joint, bool):
        raise InputTypeError(f"{name}: expected a joint kind, contact model or number of freedoms, got {joint!r}")
    if isinstance(joint, int):
        m = 3 if planar else 6
        if not 0 <= joint <= m:
            raise InputError(f"{name}: a joint affords 0..{m} freedoms {'in the plane' if planar else 'in space'}, got {joint}")
        return joint
    model = ContactModel.lookup(joint)
    if model is not None:
        return model.freedoms(planar)
    return JointKind.parse(joint, name).freedoms(planar)


class GrublerCount(Printable):
    """Result of a Grübler–Kutzbach count.

    Attributes: ``m`` (3 or 6), ``N`` (bodies incl. ground), ``J`` (joints),
    ``freedoms`` (f_j in order), ``sum_f``, ``raw`` (the count F_G, may be negative) and
    ``F`` = max(raw, 0), the lower bound F ≥ max(F_G, 0) the count gives on the instantaneous
    mobility: a bound, not the mobility (Bennett's loop has ``raw`` −2, ``F`` 0 and moves with one freedom).
    """

    def __init__(self, m, N, freedoms, kinds=None):
        if m not in (3, 6) or isinstance(m, bool):
            raise InputError(f"m: expected 3 (planar) or 6 (spatial), got {describe(m)}")
        if isinstance(freedoms, (str, bytes)) or not hasattr(freedoms, "__iter__"):
            raise InputTypeError(f"freedoms: expected a list of each joint's freedoms, got {describe(freedoms)}")
        freedoms = list(freedoms)
        for j, f in enumerate(freedoms):
            as_nonneg_int(f, f"freedoms[{j}]")
        as_nonneg_int(N, "N")
        self.m, self.N, self.freedoms = m, N, tuple(freedoms)
        self.kinds = tuple(kinds) if kinds is not None else self.freedoms
        self.J = len(self.freedoms)
        self.sum_f = sum(self.freedoms)
        self.raw = m * (N - 1 - self.J) + self.sum_f
        self.F = max(self.raw, 0)

    @property
    def planar(self) -> bool:
        return self.m == 3

    def terms(self) -> list:
        """Σ f_j grouped by joint kind as (count, f) pairs, in order of first appearance."""
        counts = Counter(self.kinds)
        first = {}
        for kind, f in zip(self.kinds, self.freedoms):
            first.setdefault(kind, f)
        return [(counts[kind], f) for kind, f in first.items()]

    def _formula(self, minus: str, geq: str) -> str:
        sums = " + ".join(f"{k}({f})" for k, f in self.terms()) or "0"
        raw = f"{minus}{-self.raw}" if self.raw < 0 else f"{self.raw}"
        return f"F {geq} {self.m}({self.N} {minus} {self.J} {minus} 1) + {sums} = {raw}"

    def _sympystr(self, printer) -> str:
        text = self._formula("−", "≥")
        if self.raw < 0:
            text += " (negative: it gives only F ≥ 0)"
        return text

    def _latex(self, printer) -> str:
        text = self._formula("-", r"\geq")
        if self.raw < 0:
            text += r"\quad (\text{negative: it gives only } F \geq 0)"
        return text

    def __repr__(self) -> str:
        return f"GrublerCount(m={self.m}, N={self.N}, J={self.J}, sum_f={self.sum_f}, raw={self.raw}, F={self.F})"


def grubler(bodies, joints, planar: bool = False) -> GrublerCount:
    """Grübler–Kutzbach count.

    Parameters
    ----------
    bodies : int
        N, the number of bodies counting ground (and the object).
    joints : sequence or dict
        Each joint as a kind (``"R"``, ``JointKind.S``), a contact model
        (``"PwoF"``, ``ContactModel.HF``; f = m − l_i) or a plain number of
        freedoms; or a dict ``{kind: count}``.
    planar : bool
        m = 3 if True, else 6.

    >>> grubler(4, ["R"] * 4, planar=True).raw      # the four-bar
    1
    """
    N = as_nonneg_int(bodies, "bodies")
    if isinstance(joints, dict):
        seq = []
        for kind, count in joints.items():
            seq += [kind] * as_nonneg_int(count, f"joints[{kind!r}]")
        joints = seq
    if isinstance(joints, (str, bytes)) or not hasattr(joints, "__iter__"):
        raise InputTypeError(f"joints: expected a sequence of joint kinds or a dict {{kind: count}}, got {describe(joints)}")
    joints = list(joints)
    freedoms = [joint_freedoms(j, planar, f"joints[{k}]") for k, j in enumerate(joints)]
    if N < 1 and freedoms:
        raise InputError(f"bodies: joints need bodies to connect; got {N} bodies and {len(freedoms)} joints")
    kinds = [_kind_label(j) for j in joints]
    return GrublerCount(3 if planar else 6, N, freedoms, kinds)


def _kind_label(joint):
    """A hashable label that groups equal joint kinds in the displayed sum."""
    if isinstance(joint, str):
        return ContactModel.lookup(joint) or JointKind.parse(joint)
    return joint
