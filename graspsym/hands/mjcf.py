"""Hands from MuJoCo's MJCF files: bodies, hinge and slide joints, default classes, sites, joint equalities.

What is read (MuJoCo's XML reference):

* ``<compiler angle eulerseq>``: angles in degrees unless ``angle="radian"`` (MJCF's default is
  degrees), Euler sequences as written (lowercase: about the moving axes, uppercase: the fixed ones);
* ``<default>`` classes, nested, and ``class`` / ``childclass``: a joint's or site's attributes are its
  class's, the class found on it or its nearest body's ``childclass``, else ``main``;
* ``<worldbody>`` and its bodies (and ``<frame>`` s), each at ``pos`` with one of ``quat``,
  ``axisangle``, ``euler``, ``xyaxes``, ``zaxis``; ``<include file>`` beside the main file;
* ``<joint>`` of type ``hinge`` and ``slide`` at ``pos`` about or along ``axis``, in the body's frame
  (several in one body apply one after the other, as in MuJoCo), with ``range`` and ``ref``: the
  joint variable is MuJoCo's ``qpos`` (the motion is by qpos − ref);
* ``<site>``: each a link of its own, fixed to its body — a candidate contact point and a possible tip;
* ``<equality><joint joint1 joint2 polycoef>`` with a linear polynomial: the coupling
  q₁ = ref₁ + a₀ + a₁ (q₂ − ref₂) in S (as URDF's mimic joints).

The world is the palm by default ({N} is MuJoCo's world frame; a free joint at the top gives way to
the body it moves).  Fingertips, palm and couplings follow :mod:`graspsym.hands.tree`.  Refused by
name: ``ball`` joints (and ``free`` ones below the palm), ``connect``/``weld``/``tendon`` equalities
(closed loops), polynomial couplings, a joint equality without ``joint2``, ``coordinate="global"``,
and the model-composition elements ``composite``, ``flexcomp``, ``replicate``, ``attach``.  Geometry,
inertia, actuators, sensors, tendons, assets are not kinematics: ignored, and the notes say so.

Exact numbers as in URDF (:mod:`.origins`): decimals are the rationals they spell; a quaternion's
rotation is exactly that of the rational quaternion (normalised exactly); degrees on the half-degree
grid are exact multiples of π, other degrees general angles; radians a multiple of π where plainly
meant.  General angles are kept when the engine takes them together, else approximated within
:data:`~graspsym.hands.origins.APPROXIMATION` (``approximated`` says which).

>>> m = load_mjcf('''<mujoco><worldbody><body name="palm"><body name="f" pos="0.1 0 0">
...   <joint name="j" axis="0 0 1" range="-90 90"/><site name="tip" pos="0.05 0 0"/></body></body>
...   </worldbody></mujoco>''')
>>> m.tips, m.limits["j"], m.hand.fingers[0].tip().T
(['tip'], (-pi/2, pi/2), Matrix([[cos(q1)/20 + 1/10, sin(q1)/20, 0]]))
"""
from __future__ import annotations

import os
from pathlib import Path

import sympy as sp

from ..errors import FileFormatError, InputTypeError
from .._checks import describe
from .origins import _general, _kept_exactly, _multiple_of_pi, rotation_origin
from .tree import LoadedHand, TreeJoint, build_hand, check_choices
from .xml import exact_number, numbers, parse, quoted, read_source, some
from ..kinematics.spatial import transform, unit_vector

__all__ = ["load_mjcf", "MjcfHand", "MjcfError", "ADROIT_MJCF"]

#: the Adroit hand (Vikash Kumar; Apache 2.0), kinematics only, shipped with graspsym (``graspsym/data/README.md``)
ADROIT_MJCF = Path(__file__).resolve().parents[1] / "data" / "adroit_hand.xml"


class MjcfError(FileFormatError):
    """The MJCF describes something graspsym does not take (with the reason, the file and the element)."""


class MjcfHand(LoadedHand):
    """What :func:`load_mjcf` read (the fields of :class:`~graspsym.hands.tree.LoadedHand`; ``links`` holds the
    bodies and the sites, ``sites`` the names of the sites among them, ``limits`` the ranges in radians;
    ``approximated`` names the joint whose origin holds the orientation — a body's first joint, or
    ``<body>`` for a body without joints and ``<site>`` for a site)."""

    @property
    def sites(self) -> list:
        return list(self._poses.get(("sites",), []))


_ORIENTATIONS = ("quat", "axisangle", "euler", "xyaxes", "zaxis")
_COUNTS = {"pos": 3, "quat": 4, "axisangle": 4, "euler": 3, "xyaxes": 6, "zaxis": 3, "axis": 3, "range": 2,
           "ref": 1, "polycoef": 5}
_REFUSED = ("composite", "flexcomp", "replicate", "attach")
_LENGTH, _ANGLE = (1e6, "lengths in metres"), (1e6, "angles")


class _Reader:
    """One file's reading state: its label, angle unit, Euler sequence, classes and the exact readings."""

    def __init__(self, label, exact_pi):
        self.label, self.exact_pi = label, exact_pi
        self.degrees, self.seq = True, "xyz"
        self.classes = {"main": {}}
        self.recognised, self.notes, self.ignored = [], [], {}

    def nums(self, el, attr, where, values=None):
        text = (values if values is not None else el.attrib).get(attr)
        if text is None:
            return None
        bound = _LENGTH if attr in ("pos", "xyaxes", "zaxis", "axis") else _ANGLE
        return numbers(text, _COUNTS[attr], f"{self.label}: {where}, {attr}", bound, MjcfError)

    def angle(self, x: float, where: tuple):
        """An angle of the file in its unit, exactly: degrees on the half-degree grid are multiples of π."""
        if self.degrees:
            d = exact_number(x, MjcfError)
            value = d * sp.pi / 180
            return value                          # off the half-degree grid: approximated (origins._off_grid)
        value = _multiple_of_pi(x) if self.exact_pi else None
        if value is None:
            return exact_number(x, MjcfError)
        self.recognised.append((*where, x, value))
        return value

    # -- defaults ------------------------------------------------------------------
    def read_defaults(self, root):
        todo = [(d, "main") for d in root.findall("default")]
        while todo:
            el, parent = todo.pop(0)
            name = el.get("class", "main")
            merged = {tag: dict(attrs) for tag, attrs in self.classes.get(parent, {}).items()}
            for sub in el:
                if sub.tag == "default":
                    todo.append((sub, name))
                else:
                    merged.setdefault(sub.tag, {}).update({k: v for k, v in sub.attrib.items() if k not in ("name", "class")})
            self.classes[name] = merged

    def attrs(self, el, cls: str) -> dict:
        """The element's attributes over its class's defaults."""
        name = el.get("class", cls)
        if name not in self.classes:
            raise MjcfError(f"{self.label}: <{el.tag} name={quoted(el.get('name', ''))}>: class {quoted(name)} is not "
                            f"a <default> class of the file (classes: {some(self.classes)})")
        out = dict(self.classes[name].get(el.tag, {}))
        out.update(el.attrib)
        return out

    # -- poses -------------------------------------------------------------------------
    def pose(self, values, where: str):
        """(exact xyz, rotation factors, written numbers, attribute, R0) of an element's position and orientation."""
        xyz = [exact_number(v, MjcfError) for v in (self.nums(None, "pos", where, values) or (0, 0, 0))]
        given = [a for a in _ORIENTATIONS if a in values]
        if len(given) > 1:
            raise MjcfError(f"{self.label}: {where}: orientations {some(given)} given together; MJCF takes one")
        if not given:
            return xyz, [], (), "", None
        attr = given[0]
        v = self.nums(None, attr, where, values)
        if attr == "quat":
            return xyz, [], tuple(v), attr, _quat_rotation(v, self.label, where)
        if attr in ("xyaxes", "zaxis"):
            return xyz, [], tuple(v), attr, _axes_rotation(attr, v, self.label, where)
        if attr == "axisangle":
            axis = _unit(v[:3], self.label, f"{where}, axisangle")
            return xyz, [(0, _coordinate(axis), self.angle(v[3], (where, attr)))], (v[3],), attr, None
        factors = []
        for k, letter in enumerate(self.seq):          # lowercase: about the moving axes (post-multiplied)
            f = (k, "xyz".index(letter.lower()), self.angle(v[k], (where, attr)))
            factors = factors + [f] if letter.islower() else [f] + factors
        return xyz, factors, tuple(v), attr, None


def _quat_rotation(v, label, where) -> sp.Matrix:
    """The rotation of the quaternion (w, x, y, z) as written, normalised exactly: rational."""
    w, x, y, z = (exact_number(c, MjcfError) for c in v)
    n = w * w + x * x + y * y + z * z
    if n == 0:
        raise MjcfError(f"{label}: {where}, quat: the zero quaternion is no rotation")
    return sp.Matrix([[w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
                      [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
                      [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z]]) / n


def _unit(v, label, where) -> sp.Matrix:
    try:
        return unit_vector([exact_number(c, MjcfError) for c in v], "axis")
    except ValueError as exc:
        raise MjcfError(f"{label}: {where}: {exc}") from None


def _coordinate(axis):
    """0, 1, 2 for x̂, ŷ, ẑ; the unit vector otherwise."""
    for k in range(3):
        if list(axis) == [int(j == k) for j in range(3)]:
            return k
    return axis


def _axes_rotation(attr, v, label, where) -> sp.Matrix:
    """xyaxes (x, then y made orthogonal to it, z = x × y) or zaxis (the least rotation taking ẑ to it), exactly."""
    if attr == "xyaxes":
        x = _unit(v[:3], label, f"{where}, xyaxes")
        y = sp.Matrix([exact_number(c, MjcfError) for c in v[3:]])
        y = sp.expand(y - x.dot(y) * x)
        try:
            y = unit_vector(y, "xyaxes")
        except ValueError:
            raise MjcfError(f"{label}: {where}, xyaxes: the y axis is parallel to the x axis") from None
        return sp.Matrix.hstack(x, y, x.cross(y)).applyfunc(sp.radsimp)
    zv = _unit(v, label, f"{where}, zaxis")
    c = zv[2]
    if c == 1:
        return sp.eye(3)
    if c == -1:
        return sp.diag(1, -1, -1)                        # MuJoCo: a half turn about x̂
    k = sp.Matrix([-zv[1], zv[0], 0])                    # ẑ × v, of length sin θ
    K = sp.Matrix([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return (sp.eye(3) + K + K * K / (1 + c)).applyfunc(lambda e: sp.radsimp(sp.expand(e)))


# ---------------------------------------------------------------- the file
def _includes(root, label, base, depth=0):
    """The tree with each ``<include file>`` replaced by the children of the file it names (beside ``base``)."""
    if depth > 20:
        raise MjcfError(f"{label}: <include> nested more than 20 deep (a file including itself?)")
    for parent in list(root.iter()):
        for k, el in enumerate(list(parent)):
            if el.tag != "include":
                continue
            name = el.get("file")
            if base is None:
                raise MjcfError(f"{label}: <include file={quoted(name)}>: an include is found beside the main file; "
                                "give load_mjcf the file's path, not its text")
            if not name:
                raise MjcfError(f"{label}: <include> without a file attribute (expected <include file=\"...\"/>)")
            path = os.path.join(base, name)
            if not os.path.isfile(path):
                raise MjcfError(f"{label}: <include file={quoted(name)}>: no such file beside it (looked for "
                                f"{quoted(path)})")
            sub_label, text = read_source(path, "MJCF", MjcfError)
            sub = _includes(parse(text, sub_label, "MJCF", MjcfError), sub_label, os.path.dirname(path), depth + 1)
            parent.remove(el)
            for i, child in enumerate(list(sub)):
                parent.insert(k + i, child)
    return root


def _compiler(reader, root):
    for el in root.findall("compiler"):
        angle = el.get("angle")
        if angle is not None:
            if angle not in ("degree", "radian"):
                raise MjcfError(f"{reader.label}: <compiler angle={quoted(angle)}>: expected 'degree' or 'radian'")
            reader.degrees = angle == "degree"
        seq = el.get("eulerseq")
        if seq is not None:
            if len(seq) != 3 or any(c not in "xyzXYZ" for c in seq):
                raise MjcfError(f"{reader.label}: <compiler eulerseq={quoted(seq)}>: expected three of x, y, z, X, Y, Z")
            reader.seq = seq
        if el.get("coordinate", "local") != "local":
            raise MjcfError(f"{reader.label}: <compiler coordinate={quoted(el.get('coordinate'))}>: graspsym reads "
                            "local coordinates only (MuJoCo 2.1 and later have no other)")


def _walk(reader, world):
    """(links, joints by name, sites, readings by joint name) of the world body's tree."""
    links, joints, sites, readings = ["world"], {}, [], {}
    todo = [(world, "world", "main", None)]
    while todo:
        el, parent, cls, frame = todo.pop(0)
        for child in el:
            tag = child.tag
            if tag in _REFUSED:
                raise MjcfError(f"{reader.label}: <{tag}> is not taken (model composition: expand it in MuJoCo and "
                                "save the model, mj_saveLastXML)")
            if tag == "frame":
                values = reader.attrs(child, cls)
                todo.insert(0, (child, parent, child.get("childclass", cls), _compose(frame, reader.pose(values, "<frame>"))))
            elif tag == "body":
                _body(reader, child, parent, cls, frame, links, joints, readings, todo)
            elif tag == "site":
                name = child.get("name") or f"{parent} site {len(sites) + 1}"
                values = reader.attrs(child, cls)
                link = name if name not in links else f"site {name}"
                links.append(link)
                sites.append(link)
                joints[f"<{link}>"] = TreeJoint(f"<{link}>", "fixed", "site", parent, link)
                readings[f"<{link}>"] = _compose(frame, reader.pose(values, f"site {quoted(name)}"))
            elif isinstance(tag, str) and tag not in ("joint", "freejoint"):      # joints: read with their body
                reader.ignored[f"<{tag}>"] = reader.ignored.get(f"<{tag}>", 0) + 1
    return links, joints, sites, readings


def _compose(frame, pose):
    """A pose inside a <frame>: the frame's pose, then its own (a list of poses, applied in order)."""
    return ([] if frame is None else list(frame)) + [pose]


def _body(reader, el, parent, cls, frame, links, joints, readings, todo):
    name = el.get("name") or f"{parent} body {len(links)}"
    if name in links:
        raise MjcfError(f"{reader.label}: body {quoted(name)} is declared twice")
    inner = el.get("childclass", cls)
    where = f"body {quoted(name)}"
    pose = _compose(frame, reader.pose(el.attrib, where))
    moving = [j for j in el if j.tag in ("joint", "freejoint")]
    link, key = parent, f"<{name}>"
    if not moving:
        joints[key] = TreeJoint(key, "fixed", "body", parent, name)
        readings[key] = pose
    for k, j in enumerate(moving):
        values = {"type": "free"} if j.tag == "freejoint" else reader.attrs(j, inner)
        jname = j.get("name") or f"{name} joint {k + 1}"
        if jname in joints:
            raise MjcfError(f"{reader.label}: joint {quoted(jname)} is declared twice")
        kind = {"hinge": "R", "slide": "P"}.get(values.get("type", "hinge"), values.get("type"))
        if kind not in ("R", "P", "free", "ball"):
            raise MjcfError(f"{reader.label}: joint {quoted(jname)}: type {quoted(values.get('type'))} is not an MJCF "
                            "joint type (hinge, slide, ball, free)")
        child = name if k == len(moving) - 1 else f"{name} (after {jname})"
        at = [exact_number(v, MjcfError) for v in (reader.nums(None, "pos", f"joint {quoted(jname)}", values) or (0, 0, 0))]
        axis = _unit(reader.nums(None, "axis", f"joint {quoted(jname)}", values) or (0, 0, 1), reader.label,
                     f"joint {quoted(jname)}, axis") if kind in ("R", "P") else None
        joints[jname] = TreeJoint(jname, kind, values.get("type", "hinge"), link,
                                  child, axis=axis, limits=_range(reader, values, kind, jname),
                                  post=transform(p=[-c for c in at]), shift=-_ref(reader, values, kind, jname))
        readings[jname] = (pose if k == 0 else []) + [(at, [], (), "", None)]
        if child != name:
            links.append(child)
        link = child
    links.append(name)
    todo.insert(0, (el, name, inner, None))


def _range(reader, values, kind, name) -> tuple:
    if kind not in ("R", "P") or "range" not in values or values.get("limited") == "false":
        return (None, None)
    lo, hi = reader.nums(None, "range", f"joint {quoted(name)}", values)
    if kind == "P" or not reader.degrees:
        return exact_number(lo, MjcfError), exact_number(hi, MjcfError)
    return tuple(exact_number(v, MjcfError) * sp.pi / 180 for v in (lo, hi))


def _ref(reader, values, kind, name):
    ref = reader.nums(None, "ref", f"joint {quoted(name)}", values)
    if ref is None or kind not in ("R", "P"):
        return sp.Integer(0)
    value = exact_number(ref[0], MjcfError)
    return value * sp.pi / 180 if kind == "R" and reader.degrees else value


def _equalities(reader, root, joints):
    """``<equality joint>`` as couplings (TreeJoint.mimic); the other equalities refused by name."""
    for eq in root.findall("equality"):
        for el in eq:
            what = f"<equality><{el.tag} name={quoted(el.get('name', ''))}>"
            if el.get("active", "true") == "false":
                reader.notes.append(f"{what} is inactive: ignored")
                continue
            if el.tag != "joint":
                raise MjcfError(f"{reader.label}: {what}: a {el.tag} equality closes a loop (or couples a tendon), "
                                "which a hand of serial fingers cannot hold")
            j1, j2 = el.get("joint1"), el.get("joint2")
            for j in (j1, j2):
                if j is not None and j not in joints:
                    raise MjcfError(f"{reader.label}: {what}: no joint {quoted(j)} in the file")
            if j2 is None:
                raise MjcfError(f"{reader.label}: {what}: locks joint {quoted(j1)} (no joint2); remove the joint instead")
            a = [exact_number(v, MjcfError) for v in (reader.nums(el, "polycoef", what) or (0, 1, 0, 0, 0))]
            if any(a[2:]):
                raise MjcfError(f"{reader.label}: {what}: polycoef {a} is not linear; graspsym couples joints linearly")
            ref1, ref2 = -joints[j1].shift, -joints[j2].shift
            joints[j1].mimic = (j2, a[1], ref1 + a[0] - a[1] * ref2)


def load_mjcf(source, tips=None, palm=None, exact_pi: bool = True, q=None, name=None) -> MjcfHand:
    """Read an MJCF model (a path, the XML text or its bytes) into an :class:`MjcfHand`.

    palm : a body (default: the world, or the body a free joint at the top moves); tips : bodies or sites,
    one finger each (default: the last body of each chain with moving joints, sites and bodies fixed to it
    folded in: :mod:`graspsym.hands.tree`); q : the joint symbols (default q1, q2, … in finger order).
    The joint variables are MuJoCo's qpos; {N} is the palm's frame (the world's by default).
    """
    if not isinstance(exact_pi, bool):
        raise InputTypeError(f"exact_pi: expected True or False, got {describe(exact_pi)}")
    check_choices(palm, name, tips, "body", "body or site")
    label, text = read_source(source, "MJCF", MjcfError)
    reader = _Reader(label, exact_pi)
    root = parse(text, label, "MJCF", MjcfError, reader.notes)
    if root.tag != "mujoco":
        raise MjcfError(f"{label}: the root element is <{quoted(root.tag)[1:-1]}>; an MJCF's is <mujoco>")
    base = os.path.dirname(os.fspath(source)) if label not in ("MJCF text", "MJCF bytes") else None
    root = _includes(root, label, base)
    _compiler(reader, root)
    reader.read_defaults(root)
    links, joints, sites, readings = [], {}, [], {}
    for world in root.findall("worldbody"):
        more = _walk(reader, world)
        links += [lk for lk in more[0] if lk not in links]
        joints.update(more[1])
        sites += more[2]
        readings.update(more[3])
    _equalities(reader, root, joints)
    for el in root:
        if el.tag not in ("worldbody", "default", "compiler", "equality") and isinstance(el.tag, str):
            reader.ignored[f"<{el.tag}>"] = reader.ignored.get(f"<{el.tag}>", 0) + 1
    if reader.ignored:
        reader.notes.append("ignored (not kinematics): " + ", ".join(f"{k} ×{n}" for k, n in reader.ignored.items()))
    approximated = []

    def origins_for(used):
        general = [a for j in used for (_, factors, _, _, _) in readings.get(j.name, []) for (_, _, a) in factors
                   if _general(a)]
        approximate = not _kept_exactly(general)
        made = {}

        def transform_of(j):
            if j.name not in made:
                T = transform()
                for xyz, factors, written, attr, R0 in readings.get(j.name, []):
                    T = T * rotation_origin(xyz, factors, written, attr, approximate, approximated, j.name, R0)
                made[j.name] = T
            return made[j.name]
        return transform_of
    hand = build_hand(label, links, joints, palm, None if tips is None else list(tips), origins_for, None if q is None else list(q),
                      name or root.get("model"), "hinge and slide", MjcfError, reader.notes,
                      extra={"recognised": reader.recognised, "approximated": approximated}, cls=MjcfHand)
    virtual = {lk for lk in links if " (after " in lk}
    for lk in virtual:
        hand.links.pop(lk, None)
    hand._poses[("sites",)] = [s for s in sites if s in hand.links]
    return hand

