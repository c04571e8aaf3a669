"""Grasps by hands (lectures 4–10): fingers of revolute joints holding an object at their contacts.

The basketball palmed, the planar palm and two fingers, two 2R fingers on a disk (numeric or
symbolic), fingers spaced round a sphere (any number, symbolic angles and lengths), the same
fingers closing together on spheres of every size, and SynGrasp's three-fingered hand on a sphere.  Every factory returns a fresh, exact
:class:`graspsym.grasping.grasp.Grasp`; each docstring says what geometry was chosen.

>>> g = palm_two_fingers()
>>> g.constraint_count().raw, len(g.contacts)
(1, 4)
"""
from __future__ import annotations

import sympy as sp

from ..._checks import as_expr, as_flag, as_positive_int, as_vector, describe
from ...errors import InputError, InputTypeError
from ...grasping.grasp import Grasp
from ...hands.catalogue import three_fingered_hand
from ...hands.fingers import Finger
from ...hands.hand import Hand
from ...kinematics.contacts import Contact, ContactModel
from ...kinematics.spatial import rot_x, transform

__all__ = ["basketball_palming", "palm_two_fingers", "two_finger_disk", "fingers_on_sphere", "three_finger_sphere",
           "three_fingered_on_sphere", "closing_on_sphere", "box_on_palm"]

half = sp.Rational(1, 2)
pi = sp.pi


def basketball_palming(models=("HF", "HF")) -> Grasp:
    """Palming a basketball: the palm on top of the ball and one finger at its side.

    Ball of radius 1 centred at the origin (p).  Contact 1: the palm (plane
    z = 1) at (0, 0, 1), normal (0, 0, −1).  Contact 2: the tip of a planar 2R
    finger hanging from the palm at (2, 0, 1), at (√3/2, 0, 1/2), 30° above the
    equator, normal towards the centre.  With two hard fingers friction can
    balance the load; with one contact frictionless (``models=("HF", "PwoF")``)
    the kinematic model still maintains both contacts, but equilibrium fails:
    the frictionless force passes through the centre, so the other must too, and
    its horizontal component can then be balanced by nothing.
    """
    if not isinstance(models, (list, tuple)) or len(models) != 2:
        raise InputTypeError(f"models: expected two contact models (the palm's, the finger's), got {describe(models)}")
    for k, m in enumerate(models):
        ContactModel.parse(m, f"models[{k}]")
    s3 = sp.sqrt(3)
    base = transform(rot_x(-pi / 2), (2, 0, 1))            # finger plane = world xz, y_base = −z
    finger = Finger([(pi / 2, 0, half, 0), (pi / 2, 0, 2 - s3 / 2, 0)], base=base, name="finger")
    c2 = sp.Matrix([s3 / 2, 0, half])
    contacts = [Contact((0, 0, 1), (0, 0, -1), models[0], on="palm", name="palm"),
                Contact(c2, -c2, models[1], finger="finger", link=2, name="finger")]
    return Grasp(Hand([finger], name="palm + finger"), contacts, p=(0, 0, 0), name="palming a basketball",
                 shape=("sphere", (0, 0, 0), 1), palm=("plane", (1, 0, 1), (0, 0, 1), 1.6))


def palm_two_fingers(n_contacts: int = 4, model="PwoF") -> Grasp:
    """The planar palm-and-two-fingers grasp of the lecture.

    ::

            finger 1        finger 2
                 \\  +-----+  /
                  \\ |  o  | /          box [−1, 1] × [0, 2], p = (0, 1)
                   \\|     |/
              ------o-----o------ palm (y = 0), pivots at (∓2, 0)

    N = 4 (palm/ground, two one-joint fingers, object).  Contacts: the fingertips
    at (∓1, 1) on the box's sides and the box's corners (∓1, 0) on the palm.
    With 4 PwoF contacts F ≥ 3(4 − 6 − 1) + 2(1) + 4(2) = 1: the box can slide
    sideways, one finger pushing, the other yielding.  After sliding left it meets
    a ledge of the palm at (−1, 1/2) (``n_contacts=5``): F ≥ 3(4 − 7 − 1) + 2 + 10 = 0.
    With HF contacts (``model="HF"``, 4 contacts) the count is
    3(4 − 6 − 1) + 2(1) + 4(1) = −3 (the lecture writes −1), so F = 0.
    """
    if n_contacts not in (4, 5):
        raise InputError(f"n_contacts: expected 4 or 5, got {n_contacts!r}")
    s2 = sp.sqrt(2)
    f1 = Finger.planar([s2], [pi / 4], base=(-2, 0), name="finger 1")
    f2 = Finger.planar([s2], [3 * pi / 4], base=(2, 0), name="finger 2")
    contacts = [Contact((-1, 1), (1, 0), model, finger="finger 1", link=1, name="tip 1"),
                Contact((1, 1), (-1, 0), model, finger="finger 2", link=1, name="tip 2"),
                Contact((-1, 0), (0, 1), model, on="palm", name="palm L"),
                Contact((1, 0), (0, 1), model, on="palm", name="palm R")]
    ledge = []
    if n_contacts == 5:
        contacts.append(Contact((-1, half), (1, 0), model, on="palm", name="ledge"))
        ledge = [[(-sp.Rational(7, 5), 0), (-1, 0), (-1, half), (-sp.Rational(7, 5), half)]]
    return Grasp(Hand([f1, f2], name="palm + two fingers"), contacts, p=(0, 1), name="palm and two fingers",
                 shape=("polygon", [(-1, 0), (1, 0), (1, 2), (-1, 2)]), palm=ledge or None)


def two_finger_disk(model="HF", symbolic: bool = False) -> Grasp:
    """A planar hand of two 2R fingers holding a disk between its fingertips.

    Numeric (default): disk of radius 1 at p = (0, 2); finger bases (∓2, 0), links
    2 and 1; q = (π/2, −π/2) and (π/2, π/2) put the tips at (∓1, 2), normals (±1, 0).
    ``symbolic=True``: joint angles q1..q4, lengths l1..l4, contact normals
    (cos φ_i, sin φ_i) and p = (p_x, p_y) symbolic, contacts at the fingertips.
    """
    if symbolic:
        q = sp.symbols("q1:5", real=True)
        l = sp.symbols("l1:5", positive=True)
        phi = sp.symbols("phi1:3", real=True)
        p = sp.symbols("p_x p_y", real=True)
        f1 = Finger.planar(l[:2], q[:2], base=(-2, 0), name="finger 1")
        f2 = Finger.planar(l[2:], q[2:], base=(2, 0), name="finger 2")
        normals = [(sp.cos(phi[0]), sp.sin(phi[0])), (sp.cos(phi[1]), sp.sin(phi[1]))]
    else:
        f1 = Finger.planar([2, 1], [pi / 2, -pi / 2], base=(-2, 0), name="finger 1")
        f2 = Finger.planar([2, 1], [pi / 2, pi / 2], base=(2, 0), name="finger 2")
        normals = [(1, 0), (-1, 0)]
        p = (0, 2)
    contacts = [Contact(f.tip()[:2, 0], n, model, finger=k + 1, link=2, name=f"tip {k + 1}")
                for k, (f, n) in enumerate(zip((f1, f2), normals))]
    return Grasp(Hand([f1, f2], name="two 2R fingers"), contacts, p=p, name="two fingers on a disk",
                 shape=None if symbolic else ("circle", (0, 2), 1))


def fingers_on_sphere(n_fingers: int = 3, model="HF", symbolic: bool = False, joints: int = 3,
                      symbolic_lengths: bool = False, directions=None) -> Grasp:
    """Fingers of revolute joints spaced evenly around a sphere, touching its equator.

    ::

              z
              |   sphere, radius 1, centre p = (0, 0, 1)
            .-+-.
           (  |  )<-- tip k on the equator, normal -(cos β_k, sin β_k, 0)
            `-+-'  \
        ------o-----o------ palm (z = 0); finger k's base at radius 2, angle β_k

    Finger k's base is at radius 2 on the palm, at angle β_k = 2πk/n (or the
    given ``directions``); joint 1 turns about the vertical (abduction), the
    others flex in the finger's vertical plane with unit links (DH (θ1, 0, 0, π/2),
    (θj, 0, 1, 0)).  With three joints at θ = (0, π/2, −π/2) the tip touches the
    sphere at its equator with the inward normal.

    Parameters
    ----------
    n_fingers : int
    model : contact model, or one per finger
    symbolic : bool
        Every joint angle a symbol θ_k,j; the contacts sit at the symbolic
        fingertips with the normals of the nominal pose.
    joints : int
        Joints per finger (≥ 2; numeric poses exist for 3 only).
    symbolic_lengths : bool
        With ``symbolic``: every link length a_k,j, the base radius b and the
        object position (p_x, p_y, p_z) are symbols too.
    directions : list of (cos β_k, sin β_k), optional
        Base directions, e.g. rational ones (3/5, 4/5) where cos(2π/5) would
        bring in nested radicals.
    """
    models, directions = _sphere_request(n_fingers, model, symbolic, joints, symbolic_lengths, directions)
    radius = sp.Symbol("b", positive=True) if symbolic_lengths else 2
    fingers, contacts = [], []
    for k, (cb, sb) in enumerate(directions):
        rot = sp.Matrix([[-cb, sb, 0], [-sb, -cb, 0], [0, 0, 1]])          # rot_z(β_k + π)
        base = transform(rot, (radius * cb, radius * sb, 0))
        th = sp.symbols(f"theta{k + 1}_1:{joints + 1}", real=True) if symbolic else (0, pi / 2, -pi / 2)
        ls = sp.symbols(f"a{k + 1}_2:{joints + 1}", positive=True) if symbolic_lengths else [1] * (joints - 1)
        dh = [(th[0], 0, 0, pi / 2)] + [(th[j], 0, ls[j - 1], 0) for j in range(1, joints)]
        f = Finger(dh, base=base, name=f"finger {k + 1}")
        fingers.append(f)
        contacts.append(Contact(f.tip(), (-cb, -sb, 0), models[k], finger=k + 1, link=joints, name=f"tip {k + 1}"))
    p = sp.symbols("p_x p_y p_z", real=True) if symbolic_lengths else (0, 0, 1)
    return Grasp(Hand(fingers, name=f"{n_fingers} fingers"), contacts, p=p, name="fingers on a sphere",
                 shape=None if symbolic_lengths else ("sphere", (0, 0, 1), 1),
                 palm=None if symbolic_lengths else ("plane", (0, 0, 0), (0, 0, 1), 2.4))


def _sphere_request(n_fingers, model, symbolic, joints, symbolic_lengths, directions) -> tuple:
    """Check a :func:`fingers_on_sphere` request: ``(models, directions)``, one per finger."""
    as_positive_int(n_fingers, "n_fingers")
    as_flag(symbolic, "symbolic"), as_flag(symbolic_lengths, "symbolic_lengths")
    models = [model] * n_fingers if isinstance(model, str) or not hasattr(model, "__iter__") else list(model)
    if len(models) != n_fingers:
        raise InputError(f"model: expected one model or {n_fingers}, got {len(models)}")
    if not isinstance(joints, int) or joints < 2 or (joints != 3 and not symbolic):
        raise InputError(f"joints: expected an integer >= 2 (and 3 unless symbolic=True: the nominal pose is for "
                         f"three joints), got {joints!r}")
    if symbolic_lengths and not symbolic:
        raise InputError("symbolic_lengths: needs symbolic=True (a numeric pose of a symbolic-length finger "
                         "does not touch the sphere)")
    if directions is None:
        directions = [(sp.cos(2 * pi * k / n_fingers), sp.sin(2 * pi * k / n_fingers)) for k in range(n_fingers)]
    if not isinstance(directions, (list, tuple)):
        raise InputTypeError(f"directions: expected {n_fingers} (cos, sin) pairs, got {describe(directions)}")
    if len(directions) != n_fingers:
        raise InputError(f"directions: expected {n_fingers} (cos, sin) pairs, got {len(directions)}")
    for k, d in enumerate(directions):
        as_vector(d, f"directions[{k}]", dims=2)
    return models, list(directions)


def three_finger_sphere(model="HF", symbolic: bool = False) -> Grasp:
    """Three 3R fingers at 120° on a sphere (see :func:`fingers_on_sphere`)."""
    return fingers_on_sphere(3, model, symbolic)


def three_fingered_on_sphere(model="HF", symbolic: bool = True) -> Grasp:
    """SynGrasp's three-fingered hand (:func:`graspsym.hands.catalogue.three_fingered_hand`) in its closed posture,
    holding at its fingertips the sphere through them: centre on the palm's axis at the tips' height
    z = −(50 + 25√2), radius 50 + 25√2, normals horizontal (−1, 0, 0) and (1/2, ∓√3/2, 0).
    ``symbolic``: the contacts at the symbolic fingertips, every joint angle a symbol."""
    from ...grasping.shapes import Sphere, grasp_at_tips
    h = three_fingered_hand()
    r = 50 + 25 * sp.sqrt(2)
    return grasp_at_tips(h, Sphere((0, 0, -r), r), model, posture="closed", symbolic=symbolic,
                         name="three-fingered hand on a sphere")


def closing_on_sphere(model="HF", q=None, n_fingers: int = 3) -> Grasp:
    """The fingers of :func:`fingers_on_sphere` closing together on the sphere their tips touch.

    Every finger k has the same joint angles q_k = (0, q_2, q_3) (no abduction; flexion angles
    measured from the palm's plane, unit links), so by symmetry its tip lies at the distance
    ρ = 2 − cos q_2 − cos(q_2 + q_3) from the palm's axis, at the height h = sin q_2 + sin(q_2 + q_3).
    The object is the sphere of radius ρ centred at p = (0, 0, h): the tips touch it on its equator,
    and the contact normals −(cos β_k, sin β_k, 0) point at its centre.  So each (q_2, q_3) is a
    grasp of a real sphere (for ρ > 0 and h ≥ ρ: the sphere clear of the palm), the object
    riding with the fingertips as the hand closes; q = (π/2, −π/2) is :func:`three_finger_sphere`.

    ``q``: None for the symbols q2, q3 (a family: ranks and singular sets in closed form), or a
    pair of exact angles (refused where there is no sphere, ρ ≤ 0, or where it would cut the palm).

    >>> g = closing_on_sphere(q=(sp.pi / 3, 0))          # straight fingers, 60° up: sphere of radius 1
    >>> g.p.T, g.shape[2]
    (Matrix([[0, 0, sqrt(3)]]), 1)
    """
    as_positive_int(n_fingers, "n_fingers")
    if q is None:
        q = sp.symbols("q2 q3", real=True)
        symbolic = True
    else:
        if not isinstance(q, (tuple, list)) or len(q) != 2:
            raise InputError(f"q: expected the two flexion angles (q_2, q_3) every finger shares, got {q!r}")
        q = tuple(as_expr(x, f"q[{k}]") for k, x in enumerate(q))
        if any(x.free_symbols or not x.is_real for x in q):
            raise InputError(f"q: expected two exact real angles (or None for the symbols q2, q3), got {q!r}")
        symbolic = False
    reach = sp.cos(q[0]) + sp.cos(q[0] + q[1])
    rho, h = 2 - reach, sp.sin(q[0]) + sp.sin(q[0] + q[1])
    if not symbolic and not (bool(rho > 0) and bool(h - rho >= 0)):
        raise InputError(f"q: at q = {q} the tips are at ρ = {sp.radsimp(rho)} from the palm's axis, height "
                         f"h = {sp.radsimp(h)}: expected ρ > 0 (a sphere through them) and h ≥ ρ (clear of the palm)")
    g = fingers_on_sphere(n_fingers, model, symbolic=True)
    values = {}
    for k in range(n_fingers):
        th = sp.symbols(f"theta{k + 1}_1:4", real=True)
        values.update({th[0]: 0, th[1]: q[0], th[2]: q[1]})
    moved = g.at(values)
    p = sp.Matrix([0, 0, h])
    return Grasp(moved.hand, moved.contacts, p=p, name="fingers closing on a sphere",
                 shape=("sphere", (0, 0, h), rho), palm=("plane", (0, 0, 0), (0, 0, 1), 2.4))


def box_on_palm(n_contacts: int = 4, model="PwoF") -> Grasp:
    """Lecture 5's palm and two one-joint fingers holding a box, before and after it slides.

    ::

                 +-----+                      +-----+
            f1  /|  p  |\\  f2                 |  p  |\\  f2 (tip at (0, 1))
               / |     | \\                f1 ||     | \\
          ----o--+-----+--o----          ----o+-----+--o----  palm (y = 0)
            (-2,0)       (2,0)             (-2,0)        (2,0)

    Both fingers are one link of length √5 turning about a pivot on the palm, finger 1 at
    (−2, 0) and finger 2 at (2, 0); the box is 2 wide and 5/2 tall, p its centre.

    ``n_contacts=4``: the box [−1, 1] × [0, 5/2], p = (0, 5/4); the fingertips at (∓1, 2)
    on its sides (finger 1 at q_1 = arctan 2, finger 2 at q_2 = π − arctan 2), normals (±1, 0),
    and its corners (∓1, 0) on the palm, normals (0, 1).  With frictionless contacts
    F ≥ 3(4 − 6 − 1) + 2(1) + 4(2) = 1: the box slides sideways, one finger pushing, the other yielding.
    Sliding left by 1, finger 1 turns up to the vertical and the box's corner meets its knuckle.

    ``n_contacts=5``: that pose.  The box [−2, 0] × [0, 5/2], p = (−1, 5/4); finger 1 upright
    (q_1 = π/2) against the box's left side, its tip at (−2, √5); finger 2 at q_2 = π − arctan ½,
    its tip at (0, 1); the corners (−2, 0) and (0, 0) on the palm; and a fifth contact, the
    corner (−2, 0) against finger 1 at its knuckle, normal (1, 0).  The box touches finger 1
    and the palm at one point: the lecture's "count twice (on finger & palm)".
    F ≥ 3(4 − 7 − 1) + 2(1) + 5(2) = 0.  With hard fingers (``model="HF"``, 4 contacts) the
    count is 3(4 − 6 − 1) + 2(1) + 4(1) = −3 (the lecture writes −1).
    """
    if n_contacts not in (4, 5):
        raise InputError(f"n_contacts: expected 4 or 5, got {n_contacts!r}")
    s5 = sp.sqrt(5)
    if n_contacts == 4:
        q1, q2, left, tip1, tip2 = sp.atan(2), pi - sp.atan(2), -1, (-1, 2), (1, 2)
    else:
        q1, q2, left, tip1, tip2 = pi / 2, pi - sp.atan(half), -2, (-2, s5), (0, 1)
    f1 = Finger.planar([s5], [q1], base=(-2, 0), name="finger 1")
    f2 = Finger.planar([s5], [q2], base=(2, 0), name="finger 2")
    right = left + 2
    contacts = [Contact(tip1, (1, 0), model, finger="finger 1", link=1, name="tip 1"),
                Contact(tip2, (-1, 0), model, finger="finger 2", link=1, name="tip 2"),
                Contact((left, 0), (0, 1), model, on="palm", name="palm L"),
                Contact((right, 0), (0, 1), model, on="palm", name="palm R")]
    if n_contacts == 5:
        contacts.append(Contact((-2, 0), (1, 0), model, finger="finger 1", link=1, name="knuckle 1"))
    box = [(left, 0), (right, 0), (right, sp.Rational(5, 2)), (left, sp.Rational(5, 2))]
    return Grasp(Hand([f1, f2], name="palm + two fingers"), contacts, p=(left + 1, sp.Rational(5, 4)),
                 name="box on the palm", shape=("polygon", box))
