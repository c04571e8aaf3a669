"""A hand: a fixed palm (frame {N}) and its fingers, with the joint vector, couplings and postures.

The joint vector ``q`` stacks the fingers' joint variables finger by finger (finger 1's first);
a finger is found by its number (from 1) or its name.  ``coupling`` is a synergy matrix S
(q = S z, one row per joint) and ``postures`` names joint vectors.  :meth:`Hand.Z` gives
Z_i for a point on a link, the joint-space block of J̃_i = R̄_iᵀ Z_i (``CONVENTIONS.md``).
Hands are read-only values: ``subs`` and ``moved`` make new ones.
"""
from __future__ import annotations

import numbers

import sympy as sp
from sympy.printing.defaults import Printable

from ..errors import InputError, InputTypeError
from .._checks import ReadOnly, as_expr, as_matrix, as_vector, describe
from ..kinematics.joints import JointKind
from .fingers import Finger

__all__ = ["Hand"]


class Hand(ReadOnly, Printable):
    """A fixed palm (frame {N}) and fingers (read-only once built).

    The joint vector ``q`` stacks the fingers' joint variables finger by finger.

    >>> import sympy as sp
    >>> q = sp.symbols('q1:3')
    >>> h = Hand([Finger.planar([1], [q[0]], base=(-1, 0)), Finger.planar([1], [q[1]], base=(1, 0))])
    >>> h.nq, h.q
    (2, (q1, q2))
    """

    def __init__(self, fingers=(), name=None, coupling=None, postures=None):
        fingers = tuple(fingers)
        for k, f in enumerate(fingers):
            if not isinstance(f, Finger):
                raise InputTypeError(f"fingers[{k}]: expected a Finger, got {describe(f)}")
        names = [f.name for f in fingers if f.name is not None]
        if len(set(names)) != len(names):
            raise InputError(f"fingers: finger names must be distinct, got {names}")
        self.fingers = fingers
        self.name = name
        nq = sum(f.n for f in fingers)
        if coupling is not None:
            coupling = sp.ImmutableMatrix(as_matrix(coupling, "coupling"))
            if coupling.rows != nq:
                raise InputError(f"coupling: expected S with one row per joint ({nq}), got {coupling.shape}")
        self.coupling = coupling
        if postures is not None and not isinstance(postures, dict):
            raise InputTypeError(f"postures: expected a dict {{name: joint values}}, got {describe(postures)}")
        checked = {}
        for key, values in (postures or {}).items():
            if not isinstance(values, (list, tuple)) and not (isinstance(values, sp.MatrixBase) and 1 in values.shape):
                raise InputTypeError(f"postures[{key!r}]: expected {nq} joint values (a list or tuple), "
                                     f"got {describe(values)}")
            values = tuple(as_expr(v, f"postures[{key!r}]") for v in values)
            if len(values) != nq:
                raise InputError(f"postures[{key!r}]: expected {nq} joint values, got {len(values)}")
            checked[key] = values
        self.postures = checked
        self._freeze()

    def posture(self, key) -> dict:
        """The named posture as a substitution {q_j: value} (for ``subs`` and ``Grasp.at``)."""
        try:
            known = key in self.postures
        except TypeError:                                  # unhashable: no posture's name
            known = False
        if not known:
            raise InputError(f"key: the hand has the postures {sorted(self.postures)}, got {key!r}")
        return {qj: v for qj, v in zip(self.q, self.postures[key]) if isinstance(qj, sp.Symbol)}

    def subs(self, values: dict) -> "Hand":
        """The hand with symbols replaced in every finger (coupling and postures kept)."""
        return Hand([f.subs(values) for f in self.fingers], name=self.name, coupling=self.coupling,
                    postures=self.postures if all(isinstance(qj, sp.Symbol) and qj not in values for qj in self.q)
                    else None)

    def moved(self, T) -> "Hand":
        """The hand with every finger's base moved by the rigid transform T."""
        return Hand([f.moved(T) for f in self.fingers], name=self.name, coupling=self.coupling,
                    postures=self.postures)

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
        return self._finger_at(key, "key")

    def _finger_at(self, key, name: str) -> int:
        """:meth:`finger_index`, the argument called ``name`` in an error."""
        if isinstance(key, int) and not isinstance(key, bool) and 1 <= key <= len(self.fingers):
            return key - 1
        for k, f in enumerate(self.fingers):
            if f.name is not None and f.name == key:
                return k
        raise InputError(f"{name}: the hand has fingers 1..{len(self.fingers)}"
                         f"{' named ' + str([f.name for f in self.fingers]) if any(f.name for f in self.fingers) else ''}, "
                         f"got finger {key!r}")

    def finger(self, key) -> Finger:
        """The finger numbered ``key`` (from 1) or named ``key``."""
        return self.fingers[self.finger_index(key)]

    def offset(self, finger: int) -> int:
        """Column of the finger's first joint in q (``finger`` counted from 0, as in ``fingers``)."""
        n = len(self.fingers)
        if isinstance(finger, bool) or not isinstance(finger, numbers.Integral):
            raise InputTypeError(f"finger: expected a finger's position in fingers (an integer 0..{n - 1}), "
                                 f"got {describe(finger)}")
        if not -n <= finger <= n:
            raise InputError(f"finger: expected a finger's position 0..{n - 1} (or {n}, past the last; the hand has {n} "
                             f"fingers), got {finger}")
        return sum(f.n for f in self.fingers[:finger])

    def Z(self, on, c) -> sp.Matrix:
        """Z_i = [[d_i,1 … d_i,nq], [l_i,1 … l_i,nq]] (6 x n_q) for a point c on body ``on``.

        Revolute joint j: d = ẑ_j × (c − ζ_j), l = ẑ_j; prismatic: d = ẑ_j, l = 0;
        zero for joints not between the palm and the touching link.
        """
        if not isinstance(c, sp.MatrixBase):            # (a grasp's contact point is one already)
            c = as_vector(c, "c", 3)
        Z = sp.zeros(6, self.nq)
        if on == "palm":
            return Z
        if not (isinstance(on, (tuple, list)) and len(on) == 2 and isinstance(on[1], numbers.Integral)):
            raise InputTypeError(f"on: expected 'palm' or a pair (finger, link), got {describe(on)}")
        fi = self._finger_at(on[0], "on")
        finger = self.fingers[fi]
        if not 1 <= on[1] <= finger.n:
            raise InputError(f"on: finger {on[0]!r} has links 1..{finger.n}, got link {on[1]}")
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
