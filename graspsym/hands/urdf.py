"""Hands from URDF files: each chain from the palm link to a fingertip link becomes a ``Finger``.

The file is read by ``urdf_parser_py`` (ROS's reference URDF parser, on PyPI as
``urdf-parser-py``).  It keeps every ``<origin xyz rpy>`` as the numbers written in the
file, which is what an exact model needs; yourdfpy and Pinocchio compose the 4x4 matrices
in floating point while parsing, and the decimals are gone.

Exact numbers.  A decimal in the file becomes the rational it spells (``0.0435`` →
435/10000: the float's shortest repr is the written decimal).  An angle becomes a rational
multiple of π when the file plainly means one (``-0.08726646255`` → −π/36, ``1.5708`` → π/2),
each such reading listed in :attr:`UrdfHand.recognised`; ``exact_pi=False`` keeps every angle as
its decimal.  The other nonzero (general) angles are kept as written when the exact engine takes
them together (all integer multiples of one basis angle, ``0.1`` and ``0.52`` of 1/50); otherwise
every general angle is approximated by one whose sine and cosine are rational, each origin's
rotation then within :data:`APPROXIMATION` = 1e-12 rad of the written one, and
:attr:`UrdfHand.approximated` lists each origin so changed with the bound achieved (the rules in
full: :mod:`graspsym.hands.origins`).  Translations, axes, limits and mimic coefficients are always
exact.

Joints: ``revolute`` and ``continuous`` → R, ``prismatic`` → P, ``fixed`` → folded into
the neighbouring transforms; ``floating`` and ``planar`` joints, links with two parents
(closed loops) and chains that share joints below the palm are refused with the reason.
``<mimic joint multiplier offset>`` keeps the mimic joint's own variable and records the
coupling q = S z + o (:attr:`UrdfHand.S`, as a postural synergy), z being the independent
joints.  Limits are kept per joint name.

The file (read by :mod:`graspsym.hands.xml`).  A path, the URDF text or its bytes.  Bytes are
decoded as the file says (a byte-order mark, else the ``<?xml … encoding="…"?>`` declaration, else
UTF-8), bytes that are not in that encoding are refused with their line and column.  XML entity
declarations (``<!ENTITY``) are refused: they can expand to gigabytes or read other files, and URDF
does not use them.  Every problem with the file — XML, what urdf_parser_py refuses, a missing or
undeclared link, a number that is not finite or not plausible (an angle beyond ±1000 rad, a length
beyond ±10⁶ m) — is a :class:`UrdfError` naming the file (its path, or "URDF text") and the joint
or link; a list of names in a message shows a few and the count.

>>> text = '''<robot name="pair"><link name="palm"/><link name="a"/><link name="tip"/>
... <joint name="j1" type="revolute"><parent link="palm"/><child link="a"/>
...   <origin xyz="0.1 0 0" rpy="0 0 1.5707963268"/><axis xyz="0 0 1"/>
...   <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
... <joint name="t" type="fixed"><parent link="a"/><child link="tip"/><origin xyz="0.05 0 0"/></joint>
... </robot>'''
>>> h = load_urdf(text)
>>> h.hand.fingers[0].tip().T
Matrix([[1/10 - sin(q1)/20, cos(q1)/20, 0]])
>>> h.recognised
[('j1', 'rpy', 1.5707963268, pi/2)]
>>> h = load_urdf(text.replace("0 0 1.5707963268", "0.123 0.456 0"))    # two general angles
>>> joint, _, written, used, bound = h.approximated[0]
>>> joint, written, used, bound < 1e-12
('j1', (0.123, 0.456, 0.0), (2*atan(49625/805893), 2*atan(330271/1423369), 0), True)
"""
from __future__ import annotations

import contextlib
import io
import math
from pathlib import Path
from xml.etree import ElementTree as ET

import numpy as np
import sympy as sp

from ..errors import FileFormatError, InputError, InputTypeError
from .._checks import describe
from .fingers import Finger, _motion
from .hand import Hand
from .tree import LoadedHand, TreeJoint, build_hand, check_choices
from .origins import APPROXIMATION, _general, _kept_exactly, _multiple_of_pi, _origin
from .xml import exact_number, numbers, parse, quoted, read_source, some
from ..kinematics.spatial import unit_vector

__all__ = ["load_urdf", "to_urdf", "urdf_tag", "UrdfHand", "UrdfError", "ALLEGRO_URDF", "APPROXIMATION"]

#: Wonik Robotics' Allegro Hand (right), a published URDF shipped with graspsym (``graspsym/data/README.md``)
ALLEGRO_URDF = Path(__file__).resolve().parents[1] / "data" / "allegro_right_hand.urdf"

_KINDS = {"revolute": "R", "continuous": "R", "prismatic": "P"}
#: the numbers of a joint's elements graspsym reads: element → attribute → how many numbers
_NUMBERS = {"origin": {"xyz": 3, "rpy": 3}, "axis": {"xyz": 3},
            "limit": {"lower": 1, "upper": 1, "effort": 1, "velocity": 1}, "mimic": {"multiplier": 1, "offset": 1}}
#: the plausible range of an origin's numbers (an angle beyond it means no rotation a file intends)
_BOUNDS = {("origin", "rpy"): (1e3, "angles in radians"), ("origin", "xyz"): (1e6, "lengths in metres")}


class UrdfError(FileFormatError):
    """The URDF describes something graspsym does not take (with the reason, the file and the joint or link)."""


class UrdfHand(LoadedHand):
    """What :func:`load_urdf` read (the fields of :class:`~graspsym.hands.tree.LoadedHand`).

    recognised : list — (joint, "rpy", value in the file, exact value) for each angle read as a multiple of π
    approximated : list — (joint, "rpy", (roll, pitch, yaw) in the file, (roll, pitch, yaw) used exactly,
        bound) for each origin whose general angles were approximated (:mod:`.origins`): its rotation is
        exactly Rz(yaw) Ry(pitch) Rx(roll) of the angles used, within ``bound`` radians of the written one;
        empty when every angle is kept as written
    """


def _exact(x: float) -> sp.Rational:
    """The decimal the file wrote, exactly (the numbers were checked finite by :func:`_check_joints`)."""
    return exact_number(x, UrdfError)


def _angle(x: float, exact_pi: bool, note: list, where: tuple):
    """An angle in radians: a multiple of π when the file plainly writes one (:mod:`.origins`), else its decimal."""
    value = _multiple_of_pi(x) if exact_pi else None
    if value is None:
        return _exact(x)
    note.append((*where, x, value))
    return value


def _reading(origin, exact_pi: bool, note: list, joint: str):
    """An origin as read: its exact translation, the angles in the file and their exact readings."""
    if origin is None:
        return None
    xyz = [_exact(v) for v in (origin.xyz or (0, 0, 0))]
    written = [float(v) for v in (origin.rpy or (0, 0, 0))]
    return xyz, written, [_angle(v, exact_pi, note, (joint, "rpy")) for v in written]


# ---------------------------------------------------------------- the file
def _joint_label(name, k: int) -> str:
    return f"joint {quoted(name)}" if name is not None else f"joint #{k + 1} (no name)"


def _check_joints(root, label: str) -> None:
    """Every joint's <parent> and <child> name a link (urdf_parser_py reads a missing one as the link 'None'),
    and every number graspsym reads from a joint is a finite number, as many as expected, in a plausible range."""
    for k, joint in enumerate(root.findall("joint")):
        who = _joint_label(joint.get("name"), k)
        for role in ("parent", "child"):
            if any(element.get("link") is None for element in joint.findall(role)):
                raise UrdfError(f"{label}: {who}: <{role}> names no link (expected <{role} link=\"…\"/>)")
        for tag, attrs in _NUMBERS.items():
            for element in joint.findall(tag):
                for attr, count in attrs.items():
                    text = element.get(attr)
                    if text is None:
                        continue
                    numbers(text, count, f"{label}: {who}, <{tag} {attr}>", _BOUNDS.get((tag, attr)), UrdfError)


_XACRO = ("http://www.ros.org/wiki/xacro", "http://ros.org/wiki/xacro", "http://wiki.ros.org/xacro")


def _xacro_parts(root) -> list:
    """What in the tree is xacro, not URDF: elements in xacro's namespace and ``${…}`` / ``$(…)`` substitutions."""
    found = []
    for el in root.iter():
        if isinstance(el.tag, str) and el.tag.startswith("{") and el.tag[1:].split("}")[0] in _XACRO:
            found.append(f"<xacro:{el.tag.split('}')[1]}>")
        found += [f"{quoted(v)}" for v in el.attrib.values() if "${" in v or "$(" in v]
    return found


def _expand_xacro(label: str, root, source, xacro: bool):
    """The URDF text a xacro file expands to (``xacro=True``, a path), else the refusal with the advice."""
    parts = _xacro_parts(root)
    path_like = isinstance(source, (str, Path)) and not str(source).lstrip().startswith("<")
    if not parts and not (path_like and str(source).endswith(".xacro")):
        return None
    advice = ("expand it first (pip install xacro; xacro FILE.xacro > FILE.urdf), or load_urdf(path, xacro=True), "
              "which runs the xacro package on it — xacro evaluates the file's ${…} expressions with Python's eval, "
              "so only for files you trust")
    if not xacro:
        raise UrdfError(f"{label}: a xacro file, not a URDF ({some(parts) or 'named .xacro'}): {advice}")
    if not path_like:
        raise UrdfError(f"{label}: xacro=True needs the file's path (its includes are found from it), not its text")
    try:
        import xacro as xacro_package
    except ImportError:
        raise UrdfError(f"{label}: xacro=True needs the xacro package (pip install xacro)") from None
    quiet = io.StringIO()
    try:
        with contextlib.redirect_stderr(quiet), contextlib.redirect_stdout(quiet):
            return xacro_package.process_file(str(source)).toxml()
    except Exception as exc:
        raise UrdfError(f"{label}: xacro could not expand the file ({type(exc).__name__}: {str(exc)[:300]})") from None


#: the elements of a joint that are kinematics; everything else in a URDF is left out (and said so)
_KINEMATIC = ("origin", "parent", "child", "axis", "limit", "mimic")


def _kinematics(root, notes: list):
    """The tree with only the robot's name, its links' names and its joints' kinematic elements (what is left
    out listed in ``notes``): textures, meshes, transmissions and the like are not the parser's business here."""
    out = ET.Element("robot", {"name": root.get("name") or "robot"})
    if root.get("name") is None:
        notes.append("the <robot> has no name: called 'robot'")
    ignored = {}
    for el in root:
        if el.tag == "link":
            out.append(ET.Element("link", {k: v for k, v in el.attrib.items() if k == "name"}))
            for sub in el:
                ignored[f"<{sub.tag}> of links"] = ignored.get(f"<{sub.tag}> of links", 0) + 1
        elif el.tag == "joint":
            j = ET.SubElement(out, "joint", dict(el.attrib))
            for sub in el:
                if sub.tag in _KINEMATIC:
                    copy = ET.SubElement(j, sub.tag, dict(sub.attrib))
                    if sub.tag == "limit":            # effort and velocity are dynamics: the parser wants them
                        copy.attrib.setdefault("effort", "0")
                        copy.attrib.setdefault("velocity", "0")
                else:
                    ignored[f"<{sub.tag}> of joints"] = ignored.get(f"<{sub.tag}> of joints", 0) + 1
        elif isinstance(el.tag, str):
            ignored[f"<{el.tag}>"] = ignored.get(f"<{el.tag}>", 0) + 1
    if ignored:
        notes.append("ignored (not kinematics): " + ", ".join(f"{k} ×{n}" for k, n in ignored.items()))
    return out


def _read(source, xacro: bool = False) -> tuple:
    """(label, the urdf_parser_py robot, notes) of a path, text or bytes; every problem with the file a UrdfError."""
    try:
        from urdf_parser_py.urdf import URDF
        from urdf_parser_py.xml_reflection.core import ParseError, Path as XmlPath
    except ImportError as exc:                                      # pragma: no cover - a dependency
        raise ImportError("load_urdf needs urdf-parser-py (pip install urdf-parser-py)") from exc
    notes = []
    label, text = read_source(source, "URDF", UrdfError)
    root = parse(text, label, "URDF", UrdfError, notes)
    expanded = _expand_xacro(label, root, source, xacro)
    if expanded is not None:
        notes.append("expanded by the xacro package")
        root = parse(expanded, label, "URDF", UrdfError, notes)
    if root.tag != "robot":
        raise UrdfError(f"{label}: the root element is <{quoted(root.tag)[1:-1]}>; a URDF's is <robot>")
    _check_joints(root, label)
    root = _kinematics(root, notes)
    quiet = io.StringIO()
    try:
        with contextlib.redirect_stderr(quiet):                     # the parser prints unknown tags
            # URDF.from_xml_string(text) but for the tree: parsed above, with entities refused
            robot = URDF.from_xml(root, XmlPath(URDF.XML_REFL.tag, tree=ET.ElementTree(root)))
            robot.kinematic_xml = {el.get("name"): el for el in root.findall("joint")}
            return label, robot, notes
    except ParseError as exc:
        raise UrdfError(f"{label}: {str(exc.path)[:300]}: {str(exc.e)[:300]}") from None
    except Exception as exc:
        raise UrdfError(f"{label}: not a URDF the parser reads ({type(exc).__name__}: {str(exc)[:300]})") from None


def _tree(robot, label: str) -> tuple:
    """(links, joints by name as :class:`TreeJoint`), checked: names declared once, every link declared, one
    parent per link, no loop of joints."""
    links, joints, parent_of, children = [], {}, {}, {}
    seen = set()
    for lk in robot.links:
        if lk.name in seen:
            raise UrdfError(f"{label}: link {quoted(lk.name)} is declared twice")
        seen.add(lk.name)
        links.append(lk.name)
    for k, j in enumerate(robot.joints):
        who = _joint_label(j.name, k)
        if j.name in joints:
            raise UrdfError(f"{label}: {who} is declared twice")
        for role, link in (("parent", j.parent), ("child", j.child)):
            if link not in seen:
                raise UrdfError(f"{label}: {who}: its {role} link {quoted(link)} is not declared in the file")
        if j.child in parent_of:
            raise UrdfError(f"{label}: link {quoted(j.child)} has two parents ({quoted(parent_of[j.child])} and "
                            f"{quoted(j.name)}): a closed loop, which a hand of serial fingers cannot hold")
        parent_of[j.child] = j.name
        children.setdefault(j.parent, []).append(j.child)
        joints[j.name] = _joint(j, label)
    # each link has at most one parent: a link that no root reaches lies on (or below) a loop of joints
    reached, todo = set(), [lk for lk in links if lk not in parent_of]
    while todo:
        link = todo.pop()
        reached.add(link)
        todo += children.get(link, [])
    looped = [lk for lk in links if lk not in reached]
    if looped:
        raise UrdfError(f"{label}: links {some(looped)} lie on a loop of joints (following the parents never "
                        "reaches a root link)")
    return links, joints


def _joint(j, label: str) -> TreeJoint:
    """The parser's joint as a :class:`TreeJoint` (axis, limits and mimic exact; the origin still as read)."""
    kind = _KINDS.get(j.type, "fixed" if j.type == "fixed" else j.type)
    axis = _axis(label, j) if kind in ("R", "P") else None
    m = j.mimic
    mimic = None if m is None else (m.joint, _exact(m.multiplier if m.multiplier is not None else 1.0),
                                    _exact(m.offset if m.offset is not None else 0.0))
    return TreeJoint(j.name, kind, j.type, j.parent, j.child, origin=j.origin, axis=axis, limits=_limits(j),
                     mimic=mimic)


def load_urdf(source, tips=None, palm=None, exact_pi: bool = True, q=None, name=None,
              xacro: bool = False) -> UrdfHand:
    """Read a URDF (a path, the XML text or its bytes) into a :class:`UrdfHand`.

    palm : the palm link (default: the root, or the link a floating joint at the root moves); tips : the
    fingertip links, one finger each (default: the last link of each chain with moving joints, frames fixed
    to it folded in: :mod:`graspsym.hands.tree`); q : the joint symbols (default q1, q2, … in finger order).
    General angles are kept as written or approximated within :data:`APPROXIMATION`
    (:mod:`graspsym.hands.origins`; :attr:`UrdfHand.approximated` says which).  What is not kinematics
    (geometry, inertia, materials, transmissions, …) is ignored and :attr:`UrdfHand.notes` says so.
    xacro : a ``.xacro`` file is refused unless True: then the xacro package (``pip install xacro``)
    expands it first — it evaluates the file's ``${…}`` expressions with Python, so only for files you trust.
    """
    for arg, value in (("exact_pi", exact_pi), ("xacro", xacro)):
        if not isinstance(value, bool):
            raise InputTypeError(f"{arg}: expected True or False, got {describe(value)}")
    check_choices(palm, name, tips, "link", "link")
    label, robot, notes = _read(source, xacro)
    links, joints = _tree(robot, label)
    note, approximated = [], []

    def origins_for(used):
        readings = {j.name: _reading(j.origin, exact_pi, note, j.name) for j in used}
        general = [a for r in readings.values() if r is not None for a in r[2] if _general(a)]
        approximate = not _kept_exactly(general)
        made = {}

        def transform_of(j):
            if j.name not in made:
                try:
                    made[j.name] = _origin(readings[j.name], approximate, approximated, j.name)
                except Exception as exc:                            # pragma: no cover - a safety net
                    raise UrdfError(f"{label}: joint {quoted(j.name)}: its <origin> is not a rigid transform "
                                    f"graspsym takes ({type(exc).__name__}: {str(exc)[:200]})") from exc
            return made[j.name]
        return transform_of
    symbols = list(q) if q is not None else None
    return build_hand(label, links, joints, palm, None if tips is None else list(tips), origins_for, symbols,
                      name or robot.name, "revolute, continuous, prismatic and fixed", UrdfError, notes,
                      extra={"recognised": note, "approximated": approximated, "_source": (joints, robot.kinematic_xml)}, cls=UrdfHand)


def _axis(label: str, joint) -> sp.Matrix:
    """The joint's axis as a unit vector, exactly (URDF's default: x̂)."""
    axis = [_exact(v) for v in (joint.axis if joint.axis is not None else (1, 0, 0))]
    try:
        return unit_vector(axis, "axis")
    except ValueError as exc:
        raise UrdfError(f"{label}: joint {quoted(joint.name)}, <axis xyz>: {exc}") from None


def _limits(joint) -> tuple:
    """(lower, upper), exact; None where the file has none (a continuous joint has none)."""
    lim = joint.limit
    return ((None, None) if joint.type == "continuous" or lim is None else
            (None if lim.lower is None else _exact(lim.lower), None if lim.upper is None else _exact(lim.upper)))


def _rpy(R) -> tuple:
    """URDF's roll, pitch, yaw of a numeric rotation (R = Rz(y) Ry(p) Rx(r))."""
    R = np.array(R, dtype=float)
    pitch = math.atan2(-R[2, 0], math.hypot(R[2, 1], R[2, 2]))
    if math.hypot(R[2, 1], R[2, 2]) < 1e-12:                      # gimbal lock: put it all in yaw
        return 0.0, pitch, math.atan2(-R[0, 1], R[1, 1])
    return math.atan2(R[2, 1], R[2, 2]), pitch, math.atan2(R[1, 0], R[0, 0])


def _origin_xml(T) -> str:
    M = np.array(sp.Matrix(T).evalf(30), dtype=float)
    xyz = " ".join(repr(float(v)) for v in M[:3, 3])
    rpy = " ".join(repr(float(v)) for v in _rpy(M[:3, :3]))
    return f'<origin xyz="{xyz}" rpy="{rpy}"/>'


def urdf_tag(finger: Finger, k: int) -> str:
    """The name :func:`to_urdf` gives finger ``k`` (from 0): its joints are ``<tag>_j1…``, its tip link ``<tag>_tip``."""
    return (finger.name or f"finger{k + 1}").replace(" ", "_").replace("/", "_")


def _loaded_urdf(u: UrdfHand) -> str:
    """A loaded hand's links and joints as the file wrote them (their kinematic elements)."""
    joints, written = u._source
    parent_of = {j.child: j for j in joints.values()}
    keep = [lk for lk in u.links if lk != u.palm]
    for m in u.z_names:                             # a master taken along: its chain, so that it is in the file
        link = joints[m].child
        while link != u.palm and link in parent_of and link not in keep:
            keep.append(link)
            link = parent_of[link].parent
    out = [f'<robot name="{_escape(u.hand.name or "robot")}">', f'<link name="{_escape(u.palm)}"/>']
    out += [f'<link name="{_escape(lk)}"/>' for lk in keep]
    out += [ET.tostring(written[parent_of[lk].name], encoding="unicode") for lk in keep]
    out.append("</robot>")
    return "\n".join(out)


def _escape(name: str) -> str:
    return name.replace("&", "&amp;").replace('"', "&quot;").replace("<", "&lt;")


def to_urdf(hand, palm: str = "palm") -> str:
    """The hand as URDF text.

    A :class:`UrdfHand` (what :func:`load_urdf` read) is written as its file had it: the palm, every link of
    the hand, and their joints with the origins, axes, limits, types and ``<mimic>`` as written (a master
    taken along from off the hand comes with its chain) — ``load_urdf(to_urdf(u), tips=u.tips)`` reads the
    same hand, exactly.  A :class:`Hand` is written in floating point: one chain per finger from ``palm``
    to a link named after the finger's tip (``<finger>_tip``), joints ``<finger>_j<k>`` (a Hand has no
    limits: −10..10 is written) — what Pinocchio and other tools read.  Its joint variables must be
    symbols (a configuration is the tools' input).

    >>> u = load_urdf(ALLEGRO_URDF)
    >>> again = load_urdf(to_urdf(u))
    >>> again.hand.fingers[0].frames[-1] == u.hand.fingers[0].frames[-1], again.limits == u.limits
    (True, True)
    """
    if isinstance(hand, UrdfHand):
        return _loaded_urdf(hand)
    if not isinstance(hand, Hand):
        raise InputTypeError(f"hand: expected a Hand or a UrdfHand, got {describe(hand)}")
    out = [f'<robot name="{(hand.name or "hand").replace(" ", "_")}">', f'<link name="{palm}"/>']
    for k, f in enumerate(hand.fingers):
        tag = urdf_tag(f, k)
        if not all(isinstance(qj, sp.Symbol) for qj in f.q):
            raise InputError(f"hand: finger {tag!r} has joint values {f.q}; to_urdf needs every joint a symbol")
        steps = f.as_steps()
        parent, carry = palm, f.base
        for j, (kind, qk, value, pre, axis, post) in enumerate(steps):
            offset = sp.expand(value - qk)
            if offset != 0:                      # M(q + c) = M(c) M(q) about a fixed axis: c goes into the origin
                pre = pre * _motion(kind, sp.Matrix(axis), offset)
            child = f"{tag}_l{j + 1}"
            kind_name = "revolute" if kind.name == "R" else "prismatic"
            ax = " ".join(repr(float(v)) for v in sp.Matrix(axis).evalf(30))
            out.append(f'<link name="{child}"/>')
            out.append(f'<joint name="{tag}_j{j + 1}" type="{kind_name}"><parent link="{parent}"/>'
                       f'<child link="{child}"/>{_origin_xml(carry * pre)}<axis xyz="{ax}"/>'
                       f'<limit lower="-10" upper="10" effort="1" velocity="1"/></joint>')
            parent, carry = child, post
        out.append(f'<link name="{tag}_tip"/>')
        out.append(f'<joint name="{tag}_fix" type="fixed"><parent link="{parent}"/><child link="{tag}_tip"/>'
                   f'{_origin_xml(carry)}</joint>')
    out.append("</robot>")
    return "\n".join(out)
