"""Planar mechanisms: bodies as lines between their joints, pins as circles, ground hatched, a motion as arrows.

Text stays readable in print (at least 8 pt at the figure's own size) and off the links: a link's
name sits beside it on the side away from the mechanism's middle, a joint's name (and its
coordinates, when asked for) outside the mechanism, "ground" under its pivots; the arrows of a
motion get a legend saying what they are.
"""
from __future__ import annotations

import numpy as np
import sympy as sp

from ...errors import InputError, InputTypeError
from ...kinematics.mechanism import GROUND, Mechanism
from ..._checks import describe
from .canvas import COLORS, _ax, _checked_ax, _checked_vector, _f, _options

__all__ = ["draw_mechanism", "draw_planar_body"]

#: the smallest text a mechanism figure prints (points, at the figure's own size)
FONT = 8


def _ground_mark(ax, x, y, size=0.18):
    xs = np.array([x - size, x + size])
    ax.plot(xs, [y - size * 0.9] * 2, color=COLORS["ground"], lw=1.5)
    for k in range(4):
        x0 = x - size + k * size / 1.5
        ax.plot([x0, x0 - size / 2], [y - size * 0.9, y - size * 1.5], color=COLORS["ground"], lw=0.8)


def _point_text(P) -> str:
    """An exact point as the page writes it: (3/5, 4/5), √2 as √2."""
    def one(x):
        s = sp.sstr(sp.nsimplify(x) if isinstance(x, float) else x)
        return s.replace("sqrt(", "√(").replace("√(2)", "√2").replace("√(3)", "√3").replace("-", "−").replace("*", "")
    return "(" + ", ".join(one(x) for x in P) + ")"


def draw_mechanism(mech: Mechanism, ax=None, motion=None, scale: float = 0.5, labels: bool = True,
                   joint_labels=None, coordinates: bool = False, legend: bool = True,
                   motion_label: str = "velocity of a joint centre", fontsize: float = 9) -> dict:
    """Planar mechanism: bodies as lines between their joints, pins as circles, ground hatched.

    ``motion`` (a vector of body twists, e.g. a nullspace basis vector) is drawn as the velocities
    of the joint centres, scaled so that the longest is ``scale`` long (in the mechanism's lengths), with a
    legend entry ``motion_label`` (``legend=False``: none).  ``labels``: each body's name beside it,
    away from the mechanism's middle, and "ground" under the ground pivots.  ``joint_labels``: a
    name per joint (in the mechanism's order, e.g. ``["O", "A", "B", "Q"]``), printed outside the
    mechanism, followed by the joint's exact coordinates when ``coordinates`` is True.  Text is at
    least 8 pt (``fontsize``).
    """
    if not isinstance(mech, Mechanism):
        raise InputTypeError(f"mech: expected a Mechanism, got {type(mech).__name__}")
    if not mech.planar:
        raise InputError("mech: draw_mechanism draws planar mechanisms; use draw_spatial for spatial ones")
    if joint_labels is not None and (isinstance(joint_labels, str) or len(joint_labels) != len(mech.joints)):
        raise InputError(f"joint_labels: expected one name per joint ({len(mech.joints)}), got {joint_labels!r}")
    _checked_vector(motion, "motion"), _checked_ax(ax)
    _options(flags=("labels", "coordinates", "legend"), sizes=("scale", "fontsize"), labels=labels,
             coordinates=coordinates, legend=legend, scale=scale, fontsize=fontsize)
    if not isinstance(motion_label, str):
        raise InputTypeError(f"motion_label: expected a string, got {describe(motion_label)}")
    fontsize = max(FONT, float(fontsize))
    ax = _ax(ax)
    drawn = {"bodies": [], "joints": [], "arrows": [], "labels": []}
    pts = {b: [] for b in mech.bodies}
    for j in mech.joints:
        p = (_f(j.point[0]), _f(j.point[1]))
        pts[j.a].append(p)
        pts[j.b].append(p)
    xs = [_f(j.point[0]) for j in mech.joints] or [0.0]
    ys = [_f(j.point[1]) for j in mech.joints] or [0.0]
    span = max(max(xs) - min(xs), max(ys) - min(ys), 1.0)
    middle = np.array([np.mean(xs), np.mean(ys)])
    for b in mech.bodies[1:]:
        P = pts[b]
        if len(P) >= 2:
            ring = P + ([P[0]] if len(P) > 2 else [])
            line, = ax.plot([x for x, _ in ring], [y for _, y in ring], "-", color=COLORS["link"], lw=3, zorder=2)
            drawn["bodies"].append(line)
            if labels:
                drawn["labels"].append(_label_beside(ax, P, b, middle, fontsize))
        elif len(P) == 1:
            drawn["bodies"].append(ax.plot(*P[0], "s", color=COLORS["link"], ms=14, zorder=2)[0])
    occupied = _draw_joints(ax, mech, pts, span, middle, drawn, labels, fontsize)
    if motion is not None:
        _draw_motion(ax, mech, motion, scale, span, drawn, occupied, motion_label if legend else None, fontsize)
    if joint_labels is not None:
        for k, j in enumerate(mech.joints):
            text = str(joint_labels[k]) + ((" " if joint_labels[k] else "") + _point_text(j.point[:2])
                                           if coordinates else "")
            p = (_f(j.point[0]), _f(j.point[1]))
            drawn["labels"].append(_label_free(ax, p, text, occupied[k], np.array(p) - middle, fontsize))
    cx, cy = (max(xs) + min(xs)) / 2, (max(ys) + min(ys)) / 2
    ax.set_xlim(cx - 0.7 * span, cx + 0.7 * span)
    ax.set_ylim(cy - 0.5 * span, cy + 0.55 * span)      # room below for the ground marks, above for arrows
    ax.set_aspect("equal")
    ax.axis("off")
    return drawn


def _draw_joints(ax, mech, pts, span, middle, drawn, labels, fontsize) -> list:
    """The pins as circles, ground hatched under its pivots and named once; per joint, the directions
    from it that its links (and the hatching) take, for the labels to avoid."""
    grounded, occupied = [], []
    for k, j in enumerate(mech.joints):
        x, y = _f(j.point[0]), _f(j.point[1])
        drawn["joints"].append(ax.plot(x, y, "o", mfc=COLORS["joint"], mec="k", ms=8, zorder=3)[0])
        here = [np.array(q) - (x, y) for body in (j.a, j.b) if body != GROUND for q in pts[body]]
        if GROUND in (j.a, j.b):
            _ground_mark(ax, x, y, 0.07 * span)
            grounded.append((x, y))
            here.append(np.array([0.0, -1.0]))
        occupied.append([d for d in here if np.hypot(*d) > 1e-9])
    if labels and grounded:
        gx, gy = min(grounded, key=lambda p: (p[1], p[0]))
        outward = "right" if gx <= middle[0] else "left"     # from under the pivot away from the links
        drawn["labels"].append(ax.annotate("ground", (gx + (0.08 if outward == "right" else -0.08) * span,
                                                      gy - 0.12 * span), ha=outward, va="top",
                                           fontsize=fontsize, color=COLORS["ground"], style="italic",
                                           annotation_clip=False))
    return occupied


def _draw_motion(ax, mech, motion, scale, span, drawn, occupied, motion_label, fontsize) -> None:
    """A motion as the velocities of the joint centres (the longest ``scale`` long), with a legend
    entry ``motion_label`` (None: none); each arrow is added to its joint's occupied directions."""
    moving = mech.bodies[1:]
    m = [_f(v) for v in motion]
    speeds = []
    for k, j in enumerate(mech.joints):
        body = j.b if j.b != GROUND else j.a
        if body == GROUND:
            continue
        b = moving.index(body)
        vx, vy, w = m[3 * b: 3 * b + 3]
        x, y = _f(j.point[0]), _f(j.point[1])
        speeds.append((k, x, y, vx - w * y, vy + w * x))
    norm = max([1e-12] + [np.hypot(u, v) for *_, u, v in speeds])
    for k, x, y, u, v in speeds:
        u, v = u / norm * scale, v / norm * scale
        if abs(u) + abs(v) > 1e-9 * span:
            drawn["arrows"].append(ax.arrow(x, y, u, v, color=COLORS["motion"], width=0.012 * span,
                                            head_width=0.05 * span, length_includes_head=True, zorder=4))
            occupied[k].append(np.array([u, v]))
    if drawn["arrows"] and motion_label is not None:
        from matplotlib.lines import Line2D
        handle = Line2D([], [], color=COLORS["motion"], lw=2, marker=">", markevery=[1], ms=6)
        ax.legend([handle], [motion_label], loc="upper center", bbox_to_anchor=(0.5, -0.04), frameon=False,
                  fontsize=fontsize, handlelength=2.2)


def _label_beside(ax, P, text, middle, fontsize):
    """A body's name beside it: offset from its middle, normal to its first segment, away from the
    mechanism's middle (so that it is not on another link)."""
    a, b = np.array(P[0], float), np.array(P[1], float)
    mid = np.mean(np.array(P, float), axis=0) if len(P) > 2 else (a + b) / 2
    d = b - a
    normal = np.array([-d[1], d[0]]) / max(1e-12, np.hypot(*d))
    away = mid - middle
    if normal @ away < -1e-9 or (abs(normal @ away) <= 1e-9 and normal[1] > 0):
        normal = -normal                     # away from the middle; on the line through it, below
    ha = "left" if normal[0] > 0.3 else "right" if normal[0] < -0.3 else "center"
    va = "bottom" if normal[1] > 0.3 else "top" if normal[1] < -0.3 else "center"
    return ax.annotate(text, mid, textcoords="offset points", xytext=tuple(7 * normal), fontsize=fontsize,
                       color=COLORS["link"], ha=ha, va=va)


def _label_free(ax, p, text, occupied, away, fontsize):
    """A joint's name next to it, in the direction farthest from what meets it there (its links, an
    arrow, the ground hatching), preferring the side away from the mechanism's middle."""
    dirs = [np.array([np.cos(t), np.sin(t)]) for t in np.linspace(0, 2 * np.pi, 16, endpoint=False)]
    occ = [d / np.hypot(*d) for d in occupied]
    away = away / np.hypot(*away) if np.hypot(*away) > 1e-9 else np.array([0.0, 1.0])

    def score(d):
        clear = min([np.arccos(np.clip(d @ o, -1, 1)) for o in occ] or [np.pi])
        return min(clear, 1.6) + 0.3 * (d @ away) + 0.05 * d[1]
    d = max(dirs, key=score)
    ha = "left" if d[0] > 0.35 else "right" if d[0] < -0.35 else "center"
    va = "bottom" if d[1] > 0.35 else "top" if d[1] < -0.35 else "center"
    return ax.annotate(text, p, textcoords="offset points", xytext=tuple(9 * d), fontsize=fontsize, ha=ha, va=va)


def draw_planar_body(pose=(1.6, 0.9, 0.5), ax=None, pin=None, pinned: bool = False, fontsize: float = 10) -> dict:
    """One planar body with the ground frame {N} and its own frame {B} at ``pose`` = (x, y, θ).

    The position (x, y) of {B}'s origin is drawn as an arrow from {N}'s, the angle θ as an arc from
    the direction of x̂_N; ``pin`` = r (the pin's coordinates in {B}) marks that body point and the
    arrow r to it; ``pinned`` hatches ground under it (then it must sit at the origin of {N}: the
    pose of a body pinned there satisfies (x, y) + R(θ) r = 0).
    """
    import matplotlib.patches as mpatches
    _checked_vector(pose, "pose"), _checked_vector(pin, "pin"), _checked_ax(ax)
    _options(flags=("pinned",), sizes=("fontsize",), pinned=pinned, fontsize=fontsize)
    fontsize = max(FONT, float(fontsize))
    ax = _ax(ax)
    x, y, th = (_f(v) for v in pose)
    R = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
    o = np.array([x, y])
    drawn = {"body": None, "frames": [], "labels": []}
    outline = [(-1.5, -0.7), (0.9, -0.7), (1.2, 0.1), (0.6, 0.7), (-1.3, 0.6)]
    P = np.array([o + R @ np.array(p) for p in outline])
    drawn["body"] = ax.add_patch(mpatches.Polygon(P, closed=True, fc="#dbe6f1", ec=COLORS["link"], lw=1.5, zorder=1))

    def arrow(start, d, colour, text, where):
        ax.annotate("", start + d, start, arrowprops=dict(arrowstyle="-|>", color=colour, lw=1.4), zorder=4)
        drawn["labels"].append(ax.annotate(text, start + d, textcoords="offset points", xytext=where,
                                           fontsize=fontsize, color=colour, ha="center", va="center"))
    arrow(np.zeros(2), np.array([0.8, 0.0]), "k", "$x_N$", (10, -6))
    arrow(np.zeros(2), np.array([0.0, 0.8]), "k", "$y_N$", (-10, 4))
    drawn["labels"].append(ax.annotate(r"$\{N\}$", (0, 0), textcoords="offset points",
                                       xytext=(-24, 4) if pinned else (-16, -12), fontsize=fontsize, ha="center"))
    arrow(o, R @ np.array([0.7, 0.0]), COLORS["link"], "$x_B$", (9, 2))
    arrow(o, R @ np.array([0.0, 0.7]), COLORS["link"], "$y_B$", (-8, 5))
    if not pinned:
        ax.annotate("", o, (0, 0), arrowprops=dict(arrowstyle="-|>", color=COLORS["ghost"], lw=1, ls="--"))
        drawn["labels"].append(ax.annotate("$(x, y)$", o / 2, textcoords="offset points", xytext=(8, -8),
                                           fontsize=fontsize, color=COLORS["ghost"]))
    ax.plot([x, x + 0.9], [y, y], ":", color=COLORS["ghost"], lw=1)
    ax.add_patch(mpatches.Arc(o, 1.1, 1.1, theta1=0, theta2=np.degrees(th), color=COLORS["ghost"], lw=1))
    drawn["labels"].append(ax.annotate(r"$\theta$", o + 0.62 * np.array([np.cos(th / 2), np.sin(th / 2)]),
                                       fontsize=fontsize, color=COLORS["ghost"], ha="left", va="center"))
    if pin is not None:
        r = np.array([_f(v) for v in pin])
        p = o + R @ r
        ax.annotate("", p, o, arrowprops=dict(arrowstyle="-|>", color=COLORS["motion"], lw=1.4), zorder=4)
        drawn["labels"].append(ax.annotate("$r$", (o + p) / 2, textcoords="offset points", xytext=(4, 8),
                                           fontsize=fontsize, color=COLORS["motion"]))
        ax.plot(*p, "o", mfc=COLORS["joint"], mec="k", ms=8, zorder=5)
        if pinned:
            _ground_mark(ax, p[0], p[1], 0.2)
            drawn["labels"].append(ax.annotate("pin at the origin", p, textcoords="offset points", xytext=(0, -26),
                                               fontsize=fontsize, ha="center", va="top", color=COLORS["ground"]))
    pts = np.vstack([P, [[0, 0], [0.9, 0.9], [-0.3, -0.5]]])
    ax.set_xlim(pts[:, 0].min() - 0.3, pts[:, 0].max() + 0.4)
    ax.set_ylim(pts[:, 1].min() - 0.5, pts[:, 1].max() + 0.3)
    ax.set_aspect("equal")
    ax.axis("off")
    return drawn
