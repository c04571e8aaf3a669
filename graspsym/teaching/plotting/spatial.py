"""3-D views of spatial grasps, hands and serial chains: links and joint axes, contacts and their cones, palm, sphere.

Three ticks per axis and equal aspect around what is drawn.
"""
from __future__ import annotations

import numpy as np

from ..._checks import as_nonneg_int, describe
from ...errors import InputError, InputTypeError
from ...grasping.grasp import Grasp
from ...hands.fingers import Finger
from ...hands.hand import Hand
from .canvas import COLORS, _ax, _checked_ax, _checked_scalar, _options, _checked_vector, _f, mu_text
from .fingers import finger_points, off_link

__all__ = ["draw_spatial"]


def draw_spatial(obj, ax=None, sphere=None, elev: float = 22, azim: float = -60, mu=None,
                 readable: bool = False, joint_labels=False, base_frame=None, legend: bool = False, colors=None,
                 names=None, ticks: float | None = None, units: str | None = None) -> dict:
    """3-D view of a spatial grasp, hand or serial chain (e.g. the Puma 560).

    Links as lines between frame origins with each joint's axis drawn short,
    joints as dots and each finger's base as a square, contacts with their
    normals and names, the palm as a surface (a grasp's ``palm``), and an optional
    sphere ``(centre, radius)`` (taken from the grasp's shape when it has one), drawn
    light so that what lies behind it stays visible.
    ``mu`` draws the Coulomb cone of every hard or soft finger, opening into the object.
    ``readable=True``, for print: arrows, cones and names scaled to the scene, each contact's
    name outside the object, above the contact and clear of its link, a legend for the arrows
    (and the cones), a lighter sphere, and no text below 7 pt at natural size (a name at 11 pt:
    its subscript, at 0.7, is 7.7 pt).

    ``obj`` may also be a list of chains (one mechanism at several poses): ``colors`` gives each its
    colour and ``names`` its legend entry.  ``joint_labels``: each joint's number beside it (joints at
    one point share a label, "5, 6"), True for every chain or the indices of the chains to label;
    ``base_frame``: the axes x̂, ŷ, ẑ of {N} at the origin, drawn that long; ``legend``: what the
    lines, segments and markers are.  Three ticks per axis, their labels ``ticks`` points (default 7: a
    handout prints nothing below 7 pt), equal aspect; labels with a subscript at 10 pt (the
    subscript prints at 7).  ``units``: the length unit the axes are named with ("mm": "x (mm)").
    """
    _checked_scalar(mu, "mu"), _checked_scalar(base_frame, "base_frame"), _checked_ax(ax, three_d=True)
    _options(flags=("readable", "legend"), reals=("elev", "azim"), sizes=("ticks",), readable=readable, legend=legend,
             elev=elev, azim=azim, ticks=ticks)
    _checked_chain_options(joint_labels, colors, names)
    _checked_sphere(sphere)
    if units is not None and not isinstance(units, str):
        raise InputTypeError(f"units: expected a unit's name such as 'mm', got {describe(units)}")
    ax = _ax(ax, three_d=True)
    drawn = {"links": [], "contacts": [], "sphere": None, "palm": None, "axes": [], "cones": [], "labels": [],
             "frame": []}
    fingers, contacts, sphere = _scene(obj, sphere)
    for what, given in (("colors", colors), ("names", names)):
        if given is not None and len(given) != len(fingers):
            raise InputError(f"{what}: expected one per chain ({len(fingers)}), got {len(given)}")
    labelled = set(range(len(fingers))) if joint_labels is True else set(joint_labels or ())
    allp = []
    for k, f in enumerate(fingers):
        allp += _draw_chain(ax, f, drawn, COLORS["link"] if colors is None else colors[k])
        if k in labelled:
            allp += _label_joints(ax, f, drawn)          # the frame holds the labels too
    if base_frame is not None:
        allp += _base_frame(ax, _f(base_frame), drawn)
    if mu is not None and _f(mu) < 0:
        raise InputError(f"mu: expected a friction coefficient ≥ 0, got {mu}")
    scale = _scene_size(allp, sphere)
    for i, c in enumerate(contacts):
        x = np.array([_f(v) for v in c.c])
        n = np.array([_f(v) for v in c.n])
        allp.append(x)
        _draw_contact(ax, c, i, x, n, mu, scale, readable, drawn)
        off = off_link(obj, c) if isinstance(obj, Grasp) else None
        if off is not None:
            ax.plot(*[[off[0][k], off[1][k]] for k in range(3)], ":", color=COLORS["link"], lw=1.5)
    if isinstance(obj, Grasp) and obj.palm and obj.palm[0] == "plane":
        drawn["palm"], corners = _plane(ax, *obj.palm[1:])
        allp += corners
    if sphere is not None:
        allp += _draw_sphere(ax, sphere, readable, drawn)
    _frame_3d(ax, allp, elev, azim, 7 if ticks is None else ticks, units)
    if readable and contacts:
        _legend_3d(ax, mu if drawn["cones"] else None)
    if legend:
        _legend(ax, drawn, names, colors)
    return drawn


def _checked_sphere(sphere) -> None:
    """``sphere`` None or ``(centre, radius)``, a vector and a scalar."""
    if sphere is not None:
        if not isinstance(sphere, (tuple, list)) or len(sphere) != 2:
            raise InputTypeError(f"sphere: expected (centre, radius), got {describe(sphere)}")
        _checked_vector(sphere[0], "sphere[0]"), _checked_scalar(sphere[1], "sphere[1]")


def _checked_chain_options(joint_labels, colors, names) -> None:
    """draw_spatial's per-chain options: ``joint_labels`` True, False or chain indices; ``colors`` colours;
    ``names`` strings (their number is checked against the chains later)."""
    from matplotlib.colors import is_color_like
    if not isinstance(joint_labels, bool) and joint_labels is not None:
        if not isinstance(joint_labels, (list, tuple, set, range)):
            raise InputTypeError(f"joint_labels: expected True, False or a list of chain indices, got "
                                 f"{describe(joint_labels)}")
        for k in joint_labels:
            as_nonneg_int(k, "joint_labels[...]")
    for what, given, ok, expected in (("colors", colors, is_color_like, "a colour"),
                                      ("names", names, lambda x: isinstance(x, str), "a string")):
        if given is None:
            continue
        if isinstance(given, str) or not isinstance(given, (list, tuple)):
            raise InputTypeError(f"{what}: expected a list, one per chain, got {describe(given)}")
        for k, x in enumerate(given):
            if not ok(x):
                raise InputTypeError(f"{what}[{k}]: expected {expected}, got {describe(x)}")


def _scene(obj, sphere):
    """What ``obj`` holds: its chains, its contacts and the sphere to draw (a grasp's shape by default)."""
    if isinstance(obj, Grasp):
        shape = getattr(obj, "shape", None)
        if sphere is None and shape is not None and shape[0] == "sphere":
            sphere = (shape[1], shape[2])
        return obj.hand.fingers, obj.contacts, sphere
    if isinstance(obj, Hand):
        return obj.fingers, [], sphere
    if isinstance(obj, Finger):
        return [obj], [], sphere
    if isinstance(obj, (list, tuple)) and obj and all(isinstance(f, Finger) for f in obj):
        return list(obj), [], sphere
    raise InputTypeError(f"obj: expected a Grasp, Hand, Finger or a list of Fingers, got {type(obj).__name__}")


def _draw_sphere(ax, sphere, readable, drawn) -> list:
    """The sphere ``(centre, radius)`` as a light wireframe; returns its bounding corners."""
    (cx, cy, cz), r = [_f(v) for v in sphere[0]], _f(sphere[1])
    u, v = np.mgrid[0:2 * np.pi:19j, 0:np.pi:10j] if readable else np.mgrid[0:2 * np.pi:24j, 0:np.pi:12j]
    style = dict(lw=0.5, alpha=0.7) if readable else dict(lw=0.6)
    drawn["sphere"] = ax.plot_wireframe(cx + r * np.cos(u) * np.sin(v), cy + r * np.sin(u) * np.sin(v),
                                        cz + r * np.cos(v), color=COLORS["object"], **style)
    return [np.array([cx - r, cy - r, cz - r]), np.array([cx + r, cy + r, cz + r])]


def _draw_contact(ax, c, i, x, n, mu, scale, readable, drawn) -> None:
    """Contact ``i`` at ``x`` with normal ``n``: its arrow, its cone (``mu``), its name."""
    if readable:
        drawn["contacts"].append(ax.quiver(*x, *(0.4 * scale * n), color=COLORS["normal"], lw=1.8,
                                           arrow_length_ratio=0.35, zorder=8))
        if mu is not None and c.model.name in ("HF", "SF"):
            drawn["cones"].append(_cone_3d(ax, c, _f(mu), 0.3 * scale))
        at = x - 0.12 * scale * n + np.array([0, 0, 0.16 * scale])      # outside the object, above its link
        drawn["labels"].append(ax.text(*at, f"$c_{{{i + 1}}}$", fontsize=11, ha="center", va="bottom",
                                       zorder=10, bbox=dict(boxstyle="round,pad=0.12", fc="white", ec="none",
                                                            alpha=0.8)))
    else:                                       # the plain view the other lectures' figures were drawn with
        arrow = 0.4 * n
        drawn["contacts"].append(ax.quiver(*x, *arrow, color=COLORS["normal"]))
        if mu is not None and c.model.name in ("HF", "SF"):
            drawn["cones"].append(_cone_3d(ax, c, _f(mu), 0.85))
        at = (x[0] - 0.35 * arrow[0], x[1] - 0.35 * arrow[1], x[2] - 0.35 * arrow[2] + 0.08)
        drawn["labels"].append(ax.text(*at, f"$c_{{{i + 1}}}$", fontsize=9))


def _scene_size(points, sphere) -> float:
    """A length for arrows and labels: the sphere's radius, else a fifth of the scene's extent."""
    if sphere is not None and _f(sphere[1]) > 0:
        return _f(sphere[1])
    A = np.array(points) if points else np.zeros((1, 3))
    return max(1e-9, float((A.max(axis=0) - A.min(axis=0)).max()) / 5) if len(A) > 1 else 1.0


def _legend_3d(ax, mu) -> None:
    """Name the arrows (and the cones): what a reader cannot guess from the picture."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    handles = [Line2D([], [], color=COLORS["normal"], lw=1.8, label=r"contact normal $\hat n$ (into the object)")]
    if mu is not None:
        handles.append(Patch(color="#d35400", alpha=0.6, label=r"friction cone, $\mu = %s$" % mu_text(mu)))
    ax.legend(handles=handles, loc="upper left", fontsize=9, frameon=False, borderaxespad=0.2)




def _label_joints(ax, f, drawn) -> list:
    """Joint numbers beside the joints, one label for joints at one point ("1, 2"), offset from it;
    returns where the labels sit."""
    groups = []
    for k, (_, z, zeta) in enumerate(f.joint_axes()):
        p = np.array([_f(x) for x in zeta])
        for g in groups:
            if np.linalg.norm(g[0] - p) < 1e-9:
                g[1].append(k + 1)
                break
        else:
            groups.append((p, [k + 1]))
    P = np.array(finger_points(f))
    middle = P.mean(axis=0)
    size = max(1e-9, np.ptp(P, axis=0).max())
    where = []
    for p, ks in groups:
        d = p - middle
        d = d / np.linalg.norm(d) if np.linalg.norm(d) > 1e-9 else np.array([0.0, 0.0, 1.0])
        at = p + 0.09 * size * d + np.array([0.0, 0.0, 0.04 * size])
        text = ("joint " if len(ks) == 1 else "joints ") + ", ".join(map(str, ks))
        drawn["labels"].append(ax.text(*at, text, fontsize=8, ha="center", va="bottom", zorder=10,
                                       bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.8)))
        where.append(at + np.array([0.0, 0.0, 0.06 * size]))
    return where


def _base_frame(ax, length: float, drawn) -> list:
    """The axes x̂, ŷ, ẑ of {N} at the origin, as arrows labelled x, y, z."""
    ends = []
    for k, (name, colour) in enumerate((("x", "#c0392b"), ("y", "#27ae60"), ("z", "#2e86c1"))):
        e = np.zeros(3)
        e[k] = length
        drawn["frame"].append(ax.quiver(0, 0, 0, *e, color=colour, lw=1.5, arrow_length_ratio=0.2))
        drawn["labels"].append(ax.text(*(1.15 * e), f"${name}_N$", fontsize=10, color=colour, ha="center",
                                       va="center"))
        ends.append(1.15 * e)
    return ends


def _legend(ax, drawn, names=None, colors=None) -> None:
    from matplotlib.lines import Line2D
    if names is not None:
        chains = [Line2D([], [], color=COLORS["link"] if colors is None else c, lw=3, marker="o", ms=4, label=n)
                  for n, c in zip(names, colors or [None] * len(names))]
    else:
        chains = [Line2D([], [], color=COLORS["link"], lw=3, marker="o", ms=4, label="link, joint")]
    handles = chains + [Line2D([], [], color=COLORS["ghost"], lw=2, label="joint axis"),
                        Line2D([], [], color=COLORS["ground"], lw=0, marker="s", ms=6, label="base (ground)")]
    if drawn["frame"]:
        handles.append(Line2D([], [], color="#555555", lw=1.5, marker=">", markevery=[1], ms=5,
                              label="base frame {N}"))
    if drawn["contacts"]:
        handles.append(Line2D([], [], color=COLORS["normal"], lw=1.5, label="contact normal"))
    size = 10 if any("_" in h.get_label() for h in handles) else 8     # a subscript prints at 70 %: 7 pt
    ax.legend(handles=handles, loc="center left", fontsize=size, frameon=False, bbox_to_anchor=(1.16, 0.5),
              handlelength=1.8)


def _cone_3d(ax, contact, mu: float, length: float):
    """The Coulomb cone at a contact: the surface swept by n̂ + μ(cos θ t̂ + sin θ ô), scaled to ``length``."""
    c = np.array([_f(v) for v in contact.c])
    n, t, o = (np.array([_f(v) for v in contact.R[:, k]]) for k in range(3))
    theta, r = np.meshgrid(np.linspace(0, 2 * np.pi, 25), np.linspace(0, length / np.hypot(1, mu), 2))
    P = [c[k] + r * (n[k] + mu * (np.cos(theta) * t[k] + np.sin(theta) * o[k])) for k in range(3)]
    return ax.plot_surface(*P, color="#d35400", alpha=0.6, lw=0, zorder=6)


def _draw_chain(ax, f, drawn, color=COLORS["link"]) -> list:
    """One finger: links, joints, a short segment along each joint axis, the base as a square."""
    P = finger_points(f)
    drawn["links"].append(ax.plot([p[0] for p in P], [p[1] for p in P], [p[2] for p in P], "-o",
                                  color=color, lw=3, ms=4)[0])
    B = np.array([_f(x) for x in f.base[:3, 3]])
    if np.linalg.norm(B - P[0]) > 1e-9:                 # a chain's first joint off its base: the palm's part
        ax.plot(*[[B[i], P[0][i]] for i in range(3)], "-", color=COLORS["ground"], lw=1.5)
    ax.plot(*B, "s", color=COLORS["ground"], ms=7)
    span = max(1e-9, max(np.linalg.norm(b - a) for a, b in zip(P, P[1:])) if len(P) > 1 else 1.0)
    for k, (_, z, zeta) in enumerate(f.joint_axes()):
        zv, p = np.array([_f(x) for x in z]), np.array([_f(x) for x in zeta])
        a, b = p - 0.12 * span * zv, p + 0.12 * span * zv
        drawn["axes"].append(ax.plot(*[[a[i], b[i]] for i in range(3)], "-", color=COLORS["ghost"], lw=2)[0])
    return P


def _plane(ax, point, normal, size) -> tuple:
    """A square patch of the plane through ``point`` normal to ``normal``, half-side ``size``."""
    p, n = np.array([_f(x) for x in point]), np.array([_f(x) for x in normal])
    n = n / np.linalg.norm(n)
    u = np.cross(n, [1.0, 0, 0] if abs(n[0]) < 0.9 else [0, 1.0, 0])
    u /= np.linalg.norm(u)
    w = np.cross(n, u)
    s = _f(size)
    corners = [p + s * (a * u + b * w) for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    X = np.array([[corners[0], corners[1]], [corners[3], corners[2]]])
    surf = ax.plot_surface(X[..., 0], X[..., 1], X[..., 2], color="#cccccc", alpha=0.45, linewidth=0)
    return surf, corners


def _frame_3d(ax, points, elev, azim, ticks: float = 6, units: str | None = None) -> None:
    """Equal aspect around the points, three ticks per axis (no overprinted labels), axes named with ``units``."""
    from matplotlib.ticker import MaxNLocator
    A = np.array(points) if points else np.zeros((1, 3))
    mid = (A.max(axis=0) + A.min(axis=0)) / 2
    extent = A.max(axis=0) - A.min(axis=0)
    half = np.maximum(extent, 0.4 * max(1e-9, extent.max())) / 2 * 1.08     # a flat scene keeps some depth
    for setter, c, h in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), mid, half):
        setter(c - h, c + h)
    ax.set_box_aspect(tuple(half), zoom=1.15)          # equal scale on the three axes, the box fitted to the scene
    ax.view_init(elev=elev, azim=azim)
    for axis, name in ((ax.xaxis, "x"), (ax.yaxis, "y"), (ax.zaxis, "z")):
        axis.set_major_locator(MaxNLocator(3))
        axis.set_tick_params(labelsize=ticks, pad=0)
        axis.set_label_text(name if units is None else f"{name} ({units})", fontsize=max(8, ticks + 1))
        if ticks >= 7:
            axis.labelpad = -2        # a handout's figure: the axis names close to their larger ticks
