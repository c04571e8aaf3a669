"""A robot file's kinematic tree as a hand: the palm, the fingertips a user means, one finger per chain.

What URDF (:mod:`.urdf`) and MJCF (:mod:`.mjcf`) have in common once their files are read: links
joined by joints (``R``, ``P`` or fixed), each joint with an exact origin in its parent link, an
axis, limits and perhaps a coupling to another joint.  This module chooses and builds the fingers:

* **the palm**: the link given, else the file's root; a root that only a floating (free) joint
  joins to the robot gives way to the link that joint moves (a legged robot's ``world``);
* **the fingertips** (``tips=None``): the last link of each chain that has moving joints — the
  child of a moving joint with no moving joint below it.  Frames hanging off it by fixed joints
  fold into it; when they form one chain (Allegro's ``link_3.0`` → ``link_3.0_tip``), the finger
  ends at its last link, when they branch (an arm's ``ee_link`` and ``tool0``) at the moving link
  itself, and the notes name the frames that could end it instead.  Links reached from the palm
  through fixed joints only (an IMU, a camera, a sensor) fold into the palm;
* **one finger per tip**: the fixed joints folded into the neighbouring steps; chains that share a
  moving joint are refused, naming the tips that could be chosen and the link where the chains
  branch (the palm that would separate them);
* **couplings**: a joint that follows another (URDF ``<mimic>``, MJCF ``<equality joint>``) as
  q = S z + o, chains of them resolved; a master that is on no chosen finger is taken along as an
  independent variable of z (it moves a joint of the hand, not a link of it);
* **every link** mapped to (finger number, link number) or ``"palm"``, with its pose in that link.

>>> from graspsym.hands.urdf import load_urdf
>>> u = load_urdf('''<robot name="r"><link name="base"/><link name="imu"/><link name="a"/><link name="ee"/>
...   <link name="tool0"/><joint name="i" type="fixed"><parent link="base"/><child link="imu"/></joint>
...   <joint name="j" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
...     <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
...   <joint name="e" type="fixed"><parent link="a"/><child link="ee"/><origin xyz="0.1 0 0"/></joint>
...   <joint name="t" type="fixed"><parent link="a"/><child link="tool0"/><origin xyz="0.2 0 0"/></joint></robot>''')
>>> [f.name for f in u.hand.fingers], u.finger_link("tool0"), u.finger_link("imu")
(['a'], (1, 1), 'palm')
>>> u.link_frame("tool0")[:3, 3].T
Matrix([[cos(q1)/5, sin(q1)/5, 0]])
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ..errors import InputError, InputTypeError
from .._checks import describe
from .fingers import Finger, _inverse
from .hand import Hand
from .xml import quoted, some
from ..kinematics.spatial import transform

__all__ = ["TreeJoint", "LoadedHand", "build_hand"]


@dataclass
class TreeJoint:
    """One joint of a robot file: ``kind`` "R", "P", "fixed" or the file's name of a joint no finger has.

    ``origin``: the joint frame in the parent link as the loader read it (its ``origins_for`` makes it exact);
    ``axis``: the exact unit axis; ``post``: a fixed transform after the motion (MJCF: back from the joint's
    anchor); ``shift``: the motion is by q + shift (MJCF: qpos − ref); ``limits``: (lower, upper), exact;
    ``mimic``: (master joint, multiplier, offset), q = multiplier · q_master + offset."""

    name: str
    kind: str
    type: str
    parent: str
    child: str
    origin: object = None
    axis: object = None
    limits: tuple = (None, None)
    mimic: tuple | None = None
    post: object = None
    shift: object = 0

    @property
    def moving(self) -> bool:
        return self.kind in ("R", "P")


@dataclass(frozen=True)
class LoadedHand:
    """What a robot file's loader read (:func:`~graspsym.hands.urdf.load_urdf`, :func:`~graspsym.hands.mjcf.load_mjcf`).

    hand : Hand — one finger per tip, in the order of ``tips``; ``hand.coupling`` is S when joints are coupled
    palm : str — the palm link (frame {N}); tips : list — the link (or site) each finger ends at
    joint_names : list of str — the file's joint of each entry of ``hand.q``
    joint_types : dict — joint name → its type in the file ("revolute", "continuous", "hinge", …)
    limits : dict — joint name → (lower, upper), exact (None where the file has none)
    S, offset : Matrix — q = S z + offset; S is n_q x n_z (identity columns for independent joints,
        the multiplier in the row of each coupled joint)
    z : tuple — the independent variables; z_names : their joints (a coupled joint's master that is on
        no finger of the hand included)
    links : dict — link name → (finger number from 1, link number) or "palm", for every link of the hand
    recognised, approximated : the exact readings of the file's angles (:mod:`.origins`)
    notes : list of str — what was ignored, folded or taken along, in words
    """

    hand: Hand
    joint_names: list
    limits: dict
    S: sp.Matrix
    offset: sp.Matrix
    z: tuple
    recognised: list = field(default_factory=list)
    approximated: list = field(default_factory=list)
    palm: str | None = None
    tips: list = field(default_factory=list)
    joint_types: dict = field(default_factory=dict)
    z_names: list = field(default_factory=list)
    links: dict = field(default_factory=dict)
    notes: list = field(default_factory=list)
    _poses: dict = field(default_factory=dict, repr=False)
    _source: object = field(default=None, repr=False)

    def finger_link(self, name: str):
        """The body a contact on link ``name`` of the file touches: (finger number, link number) for
        ``Contact(..., finger=, link=)``, or "palm"."""
        if not isinstance(name, str):
            raise InputTypeError(f"name: expected a link name (a string), got {describe(name)}")
        if name not in self.links:
            why = self._poses.get(("missing", name))
            raise InputError(f"name: link {quoted(name)} is not a link of the hand"
                             f"{' (' + why + ')' if why else ''}; its links: {some(self.links, 8)}")
        return self.links[name]

    def link_frame(self, name: str) -> sp.Matrix:
        """The pose (4x4, in {N}) of the file's link ``name``: its finger link's frame times the fixed offset."""
        on = self.finger_link(name)
        pose = self._poses[name]
        if on == "palm":
            return pose
        f = self.hand.fingers[on[0] - 1]
        return f.frames[on[1]] * pose


def check_choices(palm, name, tips, element: str, tip_elements: str) -> None:
    """The loaders' ``palm``, ``name`` and ``tips``: a name, a name, a list of names (of the file's ``element``
    and ``tip_elements``: "link" in URDF, "body" and "body or site" in MJCF), or None each."""
    for arg, value in (("palm", palm), ("name", name)):
        if value is not None and not isinstance(value, str):
            raise InputTypeError(f"{arg}: expected a {element} name (a string), got {describe(value)}")
    if isinstance(tips, str) or (tips is not None and not all(isinstance(t, str) for t in tips)):
        raise InputTypeError(f"tips: expected a list of {tip_elements} names, got {describe(tips)}")


def _children(joints) -> dict:
    out = {}
    for j in joints.values():
        out.setdefault(j.parent, []).append(j)
    return out


def _below(children, link) -> list:
    """Every joint below ``link``, depth first in file order (no recursion)."""
    out, stack = [], [iter(children.get(link, []))]
    while stack:
        j = next(stack[-1], None)
        if j is None:
            stack.pop()
        else:
            out.append(j)
            stack.append(iter(children.get(j.child, [])))
    return out


def default_palm(label, links, parent_of, children, notes, error):
    """The file's one root link; past a floating joint that joins it to the robot."""
    roots = [lk for lk in links if lk not in parent_of]
    if not links:
        raise error(f"{label}: the file declares no links: no hand to read")
    if len(roots) != 1:
        raise error(f"{label}: palm: the file has {len(roots)} root links ({some(roots)}); name the palm link")
    palm = roots[0]
    below = children.get(palm, [])
    if len(below) == 1 and below[0].kind in ("floating", "free"):
        notes.append(f"palm: {quoted(below[0].child)}, the link the {below[0].kind} joint {quoted(below[0].name)} "
                     f"moves (a floating joint is not part of a finger)")
        palm = below[0].child
    return palm


def default_tips(label, children, palm, notes, error) -> list:
    """The last link of each chain with moving joints (module docstring), depth first in file order."""
    below = _below(children, palm)
    if not below:
        raise error(f"{label}: palm: link {quoted(palm)} has no links below it")
    moving_below = {}
    for j in reversed(below):                       # children before parents
        moving_below[j.child] = any(c.moving or moving_below[c.child] for c in children.get(j.child, []))
    tips = []
    for j in below:
        if not j.moving or moving_below[j.child]:
            continue
        end, hanging = j.child, [c.child for c in _below(children, j.child)]
        chain = all(len(children.get(lk, [])) <= 1 for lk in [end] + hanging)
        if hanging and chain:
            end = hanging[-1]
        elif hanging:
            notes.append(f"tips: {quoted(end)} ends a finger; the frames {some(hanging)} hang off it by fixed "
                         "joints (folded into it: name one in tips= to end the finger there)")
        tips.append(end)
    if not tips:
        raise error(f"{label}: palm: no moving joint below link {quoted(palm)} (every link below it is fixed to it)")
    return tips


def path_to(label, parent_of, palm, tip, error) -> list:
    """The joints from the palm down to the link ``tip``, in order (following the parents up, no recursion)."""
    path, link = [], tip
    while link != palm:
        if link not in parent_of:
            raise error(f"{label}: tips: link {quoted(tip)} is not below the palm {quoted(palm)}")
        path.append(parent_of[link])
        link = parent_of[link].parent
    path.reverse()
    return path


def check_chains(label, chains, parent_of, palm, candidates, kind, error) -> None:
    """No moving joint in two chains, every joint one a finger has, and a moving joint in each chain."""
    used = {}
    for t, path in chains:
        for j in path:
            if not j.moving and j.kind != "fixed":
                raise error(f"{label}: joint {quoted(j.name)} is {j.type!r}: graspsym takes {kind} joints "
                            f"(a {j.type} joint is not part of a finger; choose the link it moves as palm)")
            if j.moving and j.name in used:
                other = used[j.name]
                branch = _branch(parent_of, palm, other, t)
                raise error(f"{label}: the chains to {quoted(other)} and {quoted(t)} share the moving joint "
                            f"{quoted(j.name)}: a hand's fingers branch at the palm. Choose the tips (candidates: "
                            f"{some(candidates, 8)}) or a palm below the shared joints (palm={branch!r}, where "
                            "these chains branch)")
            used.setdefault(j.name, t)
        if not any(j.moving for j in path):
            raise error(f"{label}: tips: the chain to {quoted(t)} has no moving joint")


def _branch(parent_of, palm, a, b) -> str:
    """The deepest link above both ``a`` and ``b`` (their chains' branching link)."""
    up = []
    link = a
    while True:
        up.append(link)
        if link == palm or link not in parent_of:
            break
        link = parent_of[link].parent
    seen = set(up)
    link = b
    while link not in seen and link in parent_of:
        link = parent_of[link].parent
    return link


def build_finger(label, tip, path, transform_of, symbols, names, error) -> Finger:
    """The finger along ``path`` to ``tip``: a step per moving joint, the fixed joints' transforms folded into the
    next step (or the tip's); each moving joint's name appended to ``names``, its variable the next of
    ``symbols`` (default q1, q2, … counted on from ``len(names)``).  ``transform_of(joint)``: its origin, exact."""
    acc, steps = transform(), []
    for j in path:
        T = transform_of(j)
        if not j.moving:
            acc = acc * T
            continue
        count = len(names)
        sym = symbols[count] if symbols is not None else sp.Symbol(f"q{count + 1}", real=True)
        post = transform() if j.post is None else j.post
        steps.append([j.kind, sym, sym + j.shift, acc * T, j.axis, post])
        acc = transform()
        names.append(j.name)
    steps[-1][5] = steps[-1][5] * acc
    return Finger(None, name=tip, _steps=[tuple(st) for st in steps])


def used_joints(chains, children, palm) -> list:
    """The joints whose origins the hand uses: its chains', and the fixed joints of the links that hang off the
    palm or a chain's links (in that order, each once)."""
    out, seen = [], set()
    for _, path in chains:
        for j in path:
            if j.name not in seen:
                seen.add(j.name)
                out.append(j)
    on_hand = {palm} | {j.child for j in out}
    todo = list(on_hand)
    while todo:
        for j in children.get(todo.pop(), []):
            if j.name not in seen and not j.moving:
                seen.add(j.name)
                out.append(j)
                todo.append(j.child)
    return out


def link_map(chains, fingers, children, palm, transform_of) -> tuple:
    """(links, poses): each link below the palm → (finger, link) or "palm", with its pose in that body's frame
    (the finger link's frame; the palm's); links moved by joints of no finger are left out, with the reason."""
    links, poses = {palm: "palm"}, {palm: transform()}
    owner = {}                                      # link → (finger, k, its pose in link k's frame)
    for i, ((tip, path), f) in enumerate(zip(chains, fingers), start=1):
        k, pose, last = 0, transform(), None
        for j in path:
            if j.moving:
                k, pose, last = k + 1, transform(), j
            else:
                pose = pose * transform_of(j)
            if k:                                   # before the first moving joint: fixed to the palm
                owner[j.child] = (i, k, pose)
        # frames[n] is the last moving link's frame times the fixed joints after it (the tip's)
        tail = _inverse(transform() if last.post is None else last.post) * f.steps[-1][5]
        for lk, (fi, kk, ps) in list(owner.items()):
            if fi == i and kk == k:
                owner[lk] = (fi, kk, _inverse(tail) * ps)
    todo = [(palm, "palm", transform())]
    while todo:
        link, on, pose = todo.pop()
        for j in children.get(link, []):
            if j.child in owner:
                fi, kk, ps = owner[j.child]
                links[j.child], poses[j.child] = (fi, kk), ps
                todo.append((j.child, (fi, kk), ps))
            elif not j.moving:
                links[j.child], poses[j.child] = on, pose * transform_of(j)
                todo.append((j.child, on, poses[j.child]))
            else:
                for lk in [j.child] + [c.child for c in _below(children, j.child)]:
                    poses[("missing", lk)] = f"moved by joint {quoted(j.name)}, which no finger of the hand has"
    return links, poses


def coupling(label, names, joints, qs, error) -> tuple:
    """(S, offset, z, z_names, notes) of q = S z + o: each coupled joint resolved to an independent master."""
    index = {nm: k for k, nm in enumerate(names)}
    notes = []

    def master(nm):
        mult, off, seen = sp.Integer(1), sp.Integer(0), [nm]
        while joints[seen[-1]].mimic is not None:
            m, a, b = joints[seen[-1]].mimic
            if m not in joints:
                raise error(f"{label}: joint {quoted(seen[-1])} follows {quoted(m)}, which is not a joint of the file")
            if m in seen:
                raise error(f"{label}: joints {some(seen)} follow each other in a cycle")
            mult, off = mult * a, mult * b + off          # q = mult (a q_m + b) + off
            seen.append(m)
        return seen[-1], mult, off

    resolved = [master(nm) for nm in names]
    z_names = []
    for nm, (m, _, _) in zip(names, resolved):
        if m not in z_names and (m == nm or m not in index):
            z_names.append(m)
    extra = [m for m in z_names if m not in index]
    for m in extra:
        notes.append(f"joint {quoted(m)} drives coupled joints of the hand but is on no chosen finger: taken along "
                     "as an independent variable of z")
    col = {m: c for c, m in enumerate(z_names)}
    S, offset = sp.zeros(len(names), len(z_names)), sp.zeros(len(names), 1)
    for k, (m, mult, off) in enumerate(resolved):
        S[k, col[m]], offset[k] = mult, off
    q = [x for f in qs for x in f]
    z, more = [], len(names)
    for m in z_names:
        if m in index:
            z.append(q[index[m]])
        else:                                      # the next q number: a master off the hand
            more += 1
            z.append(sp.Symbol(f"q{more}", real=True))
    return S, offset, tuple(z), z_names, notes


def build_hand(label, links, joints, palm, tips, origins_for, symbols, name, kind, error, notes=None,
               extra=None, cls=LoadedHand):
    """The :class:`LoadedHand` of a checked tree: ``joints`` by name (their child links distinct), ``links`` in
    file order; ``origins_for(used joints)`` returns the function giving each used joint's exact origin (the
    loader decides there how the angles of all of them are read); ``kind`` names the joint types taken."""
    notes = [] if notes is None else notes
    parent_of = {j.child: j for j in joints.values()}
    children = _children(joints)
    if palm is None:
        palm = default_palm(label, links, parent_of, children, notes, error)
    elif palm not in set(links):
        raise error(f"{label}: palm: no link {quoted(palm)} in the file (links: {some(links, 8)})")
    if tips is None:
        tips = candidates = default_tips(label, children, palm, notes, error)
    else:
        try:
            candidates = default_tips(label, children, palm, [], error)
        except error:
            candidates = []
    known = set(links)
    for t in tips:
        if t not in known:
            raise error(f"{label}: tips: no link {quoted(t)} in the file")
    chains = [(t, path_to(label, parent_of, palm, t, error)) for t in tips]
    check_chains(label, chains, parent_of, palm, candidates, kind, error)
    moving = sum(j.moving for _, path in chains for j in path)
    if symbols is not None and len(symbols) != moving:
        raise InputError(f"q: expected {moving} joint symbols (one per moving joint), got {len(symbols)}")
    transform_of = origins_for(used_joints(chains, children, palm))
    names = []
    fingers = [build_finger(label, t, path, transform_of, symbols, names, error) for t, path in chains]
    S, offset, z, z_names, more = coupling(label, names, joints, [f.q for f in fingers], error)
    notes += more
    coupled = S.shape != (len(names), len(names)) or S != sp.eye(len(names)) or any(offset)
    hand = Hand(fingers, name=name, coupling=S if coupled else None)
    link_of, poses = link_map(chains, fingers, children, palm, transform_of)
    return cls(hand, names, {nm: joints[nm].limits for nm in names}, S, offset, z, palm=palm, tips=list(tips),
               joint_types={nm: joints[nm].type for nm in names}, z_names=z_names, links=link_of, notes=notes,
               _poses=poses, **(extra or {}))
