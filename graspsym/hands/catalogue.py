"""Research hands from their published kinematic data, every joint angle a symbol.

Each function returns a :class:`~graspsym.hands.Hand` with named fingers, its joint
coupling where the real hand has one (``hand.coupling``: q̇ = S ż, as a postural synergy)
and named postures (``hand.posture("…")``).  Lengths are in millimetres, as published.

* :func:`paradigmatic_hand` — the 20-joint anthropomorphic model of SynGrasp
  (``SGparadigmatic``; Gabiccini, Bicchi, Prattichizzo & Malvezzi, "On the role of hand
  synergies in the optimal choice of grasping forces", *Autonomous Robots* 31, 2011).
* :func:`three_fingered_hand` — SynGrasp's three-fingered hand (``SG3Fingered``), links of 50.
* :func:`dlr_hit_ii_hand` — the DLR/HIT Hand II, five identical fingers of 55, 25, 25 with the
  distal joint coupled 1:1 to the middle one (Liu et al., "Multisensory five-finger dexterous hand:
  the DLR/HIT Hand II", IROS 2008), finger bases as in SynGrasp's ``SGDLRHandII``.
* :func:`barrett_hand` — the BarrettHand BH8-280: Craig's DH table of its manual (Barrett
  Technology, "BH8-280 kinematics, joint ranges, conversion factors"), Aw = 25, A1 = 50, A2 = 70,
  A3 = 50, Dw = 76, D3 = 9.5, Φ2 = 0, Φ3 = 42°; the spread of F1 and F2 is one motor, and each
  finger's distal joint turns 125/93.75 = 4/3 as fast as its proximal one (the TorqueSwitch ratios).

Where a published table is not a proper rigid motion or not exact, graspsym says what it changed:

* ``SG3Fingered``'s bases of fingers 2 and 3 are reflections (det = −1).  graspsym uses the proper
  rotation with the same x̂ and ẑ (ŷ reversed) and twist −π/2 for +π/2: the fingertips are where
  SynGrasp puts them, with q₁ of those fingers counted the other way (tested).
* ``SGDLRHandII`` gives its finger bases to six decimals, orthonormal only to 7e-7 (the largest
  entry of RᵀR − I).  graspsym uses a rational rotation near each through the Cayley map (entries within 1e-5 of the published
  ones, exactly orthogonal, det +1), so that everything stays exact and in ℚ; the signed
  permutation of the middle finger is kept as it is.

>>> h = paradigmatic_hand()
>>> h.nq, [f.name for f in h.fingers]
(20, ['thumb', 'index', 'middle', 'ring', 'little'])
>>> h.fingers[1].tip().subs(h.posture("open")).T
Matrix([[-24, 155, 0]])
"""
from __future__ import annotations

import numpy as np
import sympy as sp

from ..errors import InputError, InputTypeError
from .._checks import as_expr, as_matrix, describe, written_decimal
from .fingers import Finger
from .hand import Hand
from ..kinematics.spatial import rot_z, transform

__all__ = ["paradigmatic_hand", "three_fingered_hand", "dlr_hit_ii_hand", "barrett_hand", "cayley_rotation"]

pi = sp.pi


def _symbols(prefix: str, n: int) -> tuple:
    return sp.symbols(f"{prefix}1:{n + 1}", real=True)


# ---------------------------------------------------------------- the paradigmatic hand
# SynGrasp rows [α, a, θ, d] with θ = q; base: Rot_z(π/2) at (x, y, 0)
_PARADIGMATIC = {
    "thumb": ((-37, 45), [(-pi / 2, 0), (0, 25), (pi / 2, 15), (0, 10)]),
    "index": ((-24, 73), [(-pi / 2, 0), (0, 37), (0, 30), (0, 15)]),
    "middle": ((-8, 73), [(-pi / 2, 0), (0, 40), (0, 35), (0, 17)]),
    "ring": ((8, 73), [(-pi / 2, 0), (0, 37), (0, 30), (0, 15)]),
    "little": ((24, 73), [(-pi / 2, 0), (0, 27), (0, 25), (0, 10)]),
}


def paradigmatic_hand() -> Hand:
    """SynGrasp's paradigmatic hand: five fingers of four revolute joints (20 in all).

    Per finger: abduction (twist −π/2; the thumb's third joint twists back by π/2), then flexion
    of the three phalanges.  Joint symbols ``q<finger initial><j>``: q_t1…q_t4, q_i1…, q_m…,
    q_r…, q_l….  Postures (graspsym's, not SynGrasp's): ``"open"`` (every q = 0, fingers along
    +y), ``"curled"`` (flexion π/6 at every flexion joint), ``"pinch"`` (thumb and index
    flexed π/4, the others open).
    """
    fingers, open_, curled, pinch = [], [], [], []
    for name, ((x, y), rows) in _PARADIGMATIC.items():
        q = _symbols(f"q_{name[0]}", len(rows))
        dh = [(qj, 0, a, alpha) for qj, (alpha, a) in zip(q, rows)]
        fingers.append(Finger(dh, base=transform(rot_z(pi / 2), (x, y, 0)), name=name))
        open_ += [0] * 4
        curled += [0] + [pi / 6] * 3
        pinch += [0] + [pi / 4 if name in ("thumb", "index") else 0] * 3
    return Hand(fingers, name="paradigmatic hand", postures={"open": open_, "curled": curled, "pinch": pinch})


# ---------------------------------------------------------------- SynGrasp's three-fingered hand
def three_fingered_hand() -> Hand:
    """SynGrasp's three-fingered hand: finger 1 a planar 2R (links 50) at (50, 0, 0); fingers 2 and 3
    an abduction joint and two flexion joints (links 50, 50, 50) at the centre, turned by ±2π/3.

    Bases 2 and 3 are made proper (module docstring), so their joints count the other way:
    graspsym's q = −(SynGrasp's q) there.  Postures ``"open"`` (q = 0) and ``"closed"`` (SynGrasp's
    flexion π/4 at every flexion joint: every fingertip bends below the palm)."""
    base1 = sp.Matrix([[1, 0, 0, 50], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]])
    fingers = [Finger([(qj, 0, 50, 0) for qj in _symbols("q_a", 2)], base=base1, name="finger 1")]
    for k, (angle, tag) in enumerate(((2 * pi / 3, "b"), (-2 * pi / 3, "c"))):
        # SynGrasp: [[c, −s, 0], [s, c, 0], [0, 0, −1]] (det −1) = proper · diag(1, −1, 1)
        proper = transform(rot_z(angle) * sp.diag(1, -1, -1))
        q = _symbols(f"q_{tag}", 3)
        fingers.append(Finger([(q[0], 0, 50, -pi / 2), (q[1], 0, 50, 0), (q[2], 0, 50, 0)], base=proper,
                              name=f"finger {k + 2}"))
    return Hand(fingers, name="three-fingered hand",
                postures={"open": [0] * 8, "closed": [pi / 4] * 2 + [0, -pi / 4, -pi / 4] * 2})


# ---------------------------------------------------------------- DLR/HIT II
_DLR_BASES = {   # SynGrasp's SGDLRHandII bases (before H = diag(1, −1, −1)), six decimals as published
    "thumb": ([[0.429051, -0.571047, -0.699872], [0.187173, 0.814200, -0.549586], [0.883675, 0.104803, 0.456218]],
              (62.569057, 44.544548, 80.044647)),
    "index": ([[0, -0.087156, 0.996195], [0, -0.996195, -0.087156], [1, 0, 0]], (-2.529881, 36.800135, 108.743545)),
    "middle": ([[0, 0, 1], [0, -1, 0], [1, 0, 0]], (-3.7, 10, 119.043545)),
    "ring": ([[0, 0.087156, 0.996195], [0, -0.996195, 0.087156], [1, 0, 0]], (-2.529881, -16.800135, 114.043545)),
    "little": ([[0, 0.173648, 0.984808], [0, -0.984808, 0.173648], [1, 0, 0]], (0.971571, -43.396309, 95.043545)),
}


def cayley_rotation(R, digits: int = 3) -> sp.Matrix:
    """An exact rational rotation near the numeric ``R`` (3x3): the Cayley parameters A of the rotation
    nearest to R, rounded to ``digits`` + 2 decimals, give Q = (I − A)(I + A)⁻¹ — orthogonal and proper
    by construction, within about 10^−(digits+2) of R plus R's own departure from a rotation.

    >>> Q = cayley_rotation([[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    >>> Q, Q.T * Q == sp.eye(3)
    (Matrix([
    [0, -1, 0],
    [1,  0, 0],
    [0,  0, 1]]), True)
    """
    exact = as_matrix(R, "R", (3, 3))
    if exact.free_symbols:
        raise InputError(f"R: expected numbers, got the symbols {sorted(map(str, exact.free_symbols))}")
    M = np.array([[float(x) for x in row] for row in exact.tolist()], dtype=float)
    if M.shape != (3, 3) or abs(np.linalg.det(M) - 1) > 1e-3 or np.abs(M.T @ M - np.eye(3)).max() > 1e-3:
        raise InputError(f"R: expected a 3x3 rotation to a few digits, got {M.tolist()}")
    exact = sp.Matrix(3, 3, [written_decimal(v, "R") for v in M.flat])
    if exact.T * exact == sp.eye(3) and exact.det() == 1:
        return exact                                   # already an exact rotation (e.g. a signed permutation)
    I3 = np.eye(3)
    if np.linalg.cond(I3 + M) > 1e8:                   # a half turn: Cayley's map is singular there
        raise InputError("R: a rotation by π has no Cayley parameters; give it exactly")
    U, _, Vt = np.linalg.svd(M)
    M = U @ Vt                                          # the nearest rotation first (polar factor)
    A = (I3 - M) @ np.linalg.inv(I3 + M)               # skew: R = (I − A)(I + A)⁻¹
    a = [sp.Rational(round(v * 10 ** (digits + 2)), 10 ** (digits + 2)) for v in (A[2, 1], A[0, 2], A[1, 0])]
    As = sp.Matrix([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return (sp.eye(3) - As) * (sp.eye(3) + As).inv()


def dlr_hit_ii_hand() -> Hand:
    """The DLR/HIT Hand II: five identical fingers, abduction (twist π/2) then links 55, 25, 25; the
    distal joint coupled 1:1 to the middle one (``hand.coupling``, 20 x 15).  Bases as in SynGrasp,
    each rotation made exact (module docstring); positions exact decimals.  Postures ``"open"`` and
    ``"curled"`` (flexion π/6, the coupled pair equal)."""
    H = sp.diag(1, -1, -1)
    fingers, S = [], sp.zeros(20, 15)
    for k, (name, (R, p)) in enumerate(_DLR_BASES.items()):
        Rx = cayley_rotation(R)
        P = sp.Matrix([written_decimal(v, "p") for v in p])
        base = transform(H * Rx, H * P)
        q = _symbols(f"q_{name[0]}", 4)
        fingers.append(Finger([(q[0], 0, 0, pi / 2), (q[1], 0, 55, 0), (q[2], 0, 25, 0), (q[3], 0, 25, 0)],
                              base=base, name=name))
        S[4 * k, 3 * k], S[4 * k + 1, 3 * k + 1], S[4 * k + 2, 3 * k + 2], S[4 * k + 3, 3 * k + 2] = 1, 1, 1, 1
    return Hand(fingers, name="DLR/HIT Hand II", coupling=S,
                postures={"open": [0] * 20, "curled": [0, pi / 6, pi / 6, pi / 6] * 5})


# ---------------------------------------------------------------- BarrettHand
BARRETT = {"Aw": 25, "A1": 50, "A2": 70, "A3": 50, "Dw": 76, "D3": sp.Rational(19, 2), "phi2": 0,
           "phi3": sp.Rational(42, 180) * pi}


def barrett_hand(dims: dict | None = None) -> Hand:
    """The BarrettHand: three fingers F1, F2, F3 from the manual's table (Craig's convention),

    ====  ========  ======  ====  ==========================
    i     a_{i−1}   α_{i−1}  d_i   θ_i
    ====  ========  ======  ====  ==========================
    1     r·Aw      0       Dw    r·Θ_k1 − j·π/2
    2     A1        π/2     0     Θ_k2 + Φ2
    3     A2        0       0     Θ_k3 + Φ3
    tip   A3        −π/2    D3    0
    ====  ========  ======  ====  ==========================

    with r = (−1, 1, 0) and j = (1, 1, −1) for F1, F2, F3: F3 has no spread joint (its first row is
    fixed).  Joints: F1 (spread, Θ12, Θ13), F2 (spread, Θ22, Θ23), F3 (Θ32, Θ33).  Coupling (4
    motors): one spread for F1 and F2, and per finger Θ_k3 = (4/3) Θ_k2.  ``dims`` overrides
    :data:`BARRETT`.  Postures ``"open"`` and ``"cylinder"`` (spread 0, Θ_k2 = π/4, Θ_k3 = π/3).
    """
    if dims is not None and not isinstance(dims, dict):
        raise InputTypeError(f"dims: expected a dict overriding some of {sorted(BARRETT)}, got {describe(dims)}")
    unknown = [k for k in dims or {} if k not in BARRETT]
    if unknown:
        raise InputError(f"dims: expected keys among {sorted(BARRETT)}, got {unknown[0]!r}")
    for k, v in (dims or {}).items():
        as_expr(v, f"dims[{k!r}]")
    d = dict(BARRETT, **(dims or {}))
    fingers = []
    for k, (r, j) in enumerate(((-1, 1), (1, 1), (0, -1))):
        q2, q3 = sp.symbols(f"q_{k + 1}2 q_{k + 1}3", real=True)
        rows = [(d["A1"], pi / 2, 0, q2 + d["phi2"]), (d["A2"], 0, 0, q3 + d["phi3"])]
        tip = (d["A3"], -pi / 2, d["D3"], 0)
        first = (r * d["Aw"], 0, d["Dw"], -j * pi / 2)
        if r == 0:
            base = transform(p=(0, 0, d["Dw"])) * transform(rot_z(first[3]))
            fingers.append(Finger.modified_dh(rows, tip=tip, base=base, name=f"F{k + 1}", q=(q2, q3)))
        else:
            qk = sp.Symbol(f"q_{k + 1}1", real=True)
            fingers.append(Finger.modified_dh([(first[0], 0, d["Dw"], r * qk + first[3])] + rows, tip=tip,
                                              name=f"F{k + 1}", q=(qk, q2, q3)))
    S = sp.zeros(8, 4)
    S[0, 0] = S[3, 0] = 1                                   # the spread: F1 and F2 on one motor
    for row, col in ((1, 1), (4, 2), (6, 3)):
        S[row, col], S[row + 1, col] = 1, sp.Rational(4, 3)  # Θ_k3 = (125/93.75) Θ_k2
    return Hand(fingers, name="BarrettHand", coupling=S,
                postures={"open": [0] * 8, "cylinder": [0, pi / 4, pi / 3, 0, pi / 4, pi / 3, pi / 4, pi / 3]})
