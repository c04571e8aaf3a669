"""Planar grasps on paper: palm, fingers, object, contacts with their frames and cones, a motion.

* :func:`draw_grasp`: a planar grasp — palm, finger links and joints, the object, contacts with their
  frames and friction cones, a legend for the arrows and (``axes=True``) coordinates to read the geometry
  from.  A motion (a vector of N([J −G^T])) is drawn as a ghosted pose and the object's velocity; each
  contact's name is placed where it is clear of the links, every arrow, the other names, the ground, the
  object and the palm.

A spatial grasp's section (:func:`draw_section`) is in :mod:`.sections`, the contact models and the
one-contact sketch (:func:`draw_contact_models`, :func:`draw_one_contact`) in :mod:`.contact_figures`;
their names are here as well.
"""
from __future__ import annotations

import numpy as np

from ..._checks import as_instance
from ...errors import InputError
from ...grasping.grasp import Grasp
from .canvas import (COLORS, _ax, _checked_ax, _checked_scalar, _checked_vector, _f, _free_spot, _options, _unit_axes,
                     mu_text)
from .contact_figures import draw_contact_models, draw_one_contact
from .fingers import displaced_finger, finger_points, off_link
from .sections import draw_section

__all__ = ["draw_grasp", "draw_section", "draw_contact_models", "draw_one_contact"]


def draw_grasp(grasp: Grasp, ax=None, motion=None, eps: float = 0.25, frames: bool = True, labels: bool = True,
               arrow: float = 0.45, mu=None, legend: bool = True, axes: bool = False, label_size: float = 10.5) -> dict:
    """Planar grasp: palm, finger links and joints, the object, contacts with n̂ (red) and t̂ (blue).

    ``motion`` = (q̇; ν) (e.g. a basis vector of N([J −G^T])) adds a ghosted pose
    displaced by ``eps`` times the normalised motion and the object's velocity arrow.
    ``mu`` shades the friction cone n̂ ± μ t̂ of every hard-finger contact (the forces it can
    apply to the object).  t̂ is drawn only where the contact constrains v_t (hard fingers, welds):
    a frictionless contact transmits no tangential force.  ``legend`` says what the arrows, the
    cones and the ghost are (below the drawing); ``axes`` keeps the x, y axes with unit ticks, so
    that the geometry can be read off the figure.  Contact names are ``label_size`` points, placed
    clear of the links, the arrows, the other names, the ground, the object and the palm.
    """
    as_instance(grasp, Grasp, "grasp"), _checked_ax(ax)
    _checked_vector(motion, "motion"), _checked_scalar(mu, "mu")        # never parsed: sp.N(text) runs it
    _options(flags=("frames", "labels", "legend", "axes"), sizes=("arrow", "label_size"), reals=("eps",),
             frames=frames, labels=labels, legend=legend, axes=axes, arrow=arrow, label_size=label_size, eps=eps)
    if not grasp.planar:
        raise InputError("grasp: draw_grasp draws planar grasps; use draw_spatial for spatial ones")
    ax = _ax(ax)
    drawn = {"links": [], "joints": [], "contacts": [], "frames": [], "object": None, "ghost": [], "labels": []}
    shape = getattr(grasp, "shape", None)
    m = None
    if motion is not None:
        m = np.array([_f(v) for v in motion])
        m = m / max(1e-12, np.abs(m).max())
    _draw_object(ax, grasp, shape, drawn, None)
    drawn["palm"] = _draw_palm(ax, grasp.palm or [])
    fingers_drawn, xs = _draw_fingers(ax, grasp, drawn, m, eps)
    xs += [_f(c.c[0]) for c in grasp.contacts]
    ground = (min(xs), max(xs)) if xs else (-1, 1)
    if grasp.hand.fingers:                      # the fingers' ground; contacts from fixed supports have none
        _draw_ground(ax, *ground)
    drawn["connectors"], drawn["cones"] = [], []
    arrows = []
    for c in grasp.contacts:
        at = (_f(c.c[0]), _f(c.c[1]))
        _draw_contact(ax, grasp, c, at, drawn, frames, arrow, mu)
        arrows.append([(at, (at[0] + arrow * _f(v[0]), at[1] + arrow * _f(v[1]))) for v in _frame_vectors(c, frames)])
    if labels:
        placed = []
        for i, c in enumerate(grasp.contacts):
            at = (_f(c.c[0]), _f(c.c[1]))
            placed.append(_label_contact(ax, grasp, i, c, at, fingers_drawn, ground, arrow, shape, arrows, placed,
                                         label_size))
        drawn["labels"] = placed
    if m is not None:
        _draw_object_motion(ax, grasp, shape, drawn, m[grasp.nq:], eps)
    ax.set_aspect("equal")
    ax.margins(0.15)
    if axes:
        _unit_axes(ax)
    else:
        ax.axis("off")
    if legend:
        drawn["legend"] = _legend(ax, grasp, frames, mu, m, below=0.2 if axes else 0.0)
    return drawn


def _frame_vectors(c, frames) -> list:
    """The frame arrows a contact shows: n̂, and t̂ where the model constrains v_t."""
    if not frames:
        return []
    return [c.n, c.t] if c.model.name in ("HF", "CC") else [c.n]


def _legend(ax, grasp, frames, mu, m, below: float = 0.0):
    """What the colours mean, below the drawing: only the things drawn."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    handles = []
    if frames and grasp.contacts:
        handles.append(Line2D([], [], color=COLORS["normal"], lw=2, label=r"$\hat n$: normal, into the object"))
        if any(c.model.name in ("HF", "CC") for c in grasp.contacts):
            handles.append(Line2D([], [], color=COLORS["tangent"], lw=2, label=r"$\hat t$: tangent"))
    if mu is not None and any(c.model.name == "HF" for c in grasp.contacts):
        handles.append(Patch(color=COLORS["cone"], alpha=0.3, label=r"friction cone, $\mu = %s$" % mu_text(mu)))
    if m is not None:
        handles.append(Line2D([], [], color=COLORS["ghost"], lw=1.5, ls="--", label="displaced pose"))
        if np.abs(m[grasp.nq:]).max() > 1e-9:
            handles.append(Line2D([], [], color=COLORS["motion"], lw=2, label="motion of the object"))
    if not handles:
        return None
    return ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -below), ncol=min(3, len(handles)),
                     fontsize=8, frameon=False, handlelength=1.6, columnspacing=1.2)




def _draw_fingers(ax, grasp, drawn, m, eps) -> tuple:
    """Each finger's links and joints and, with a motion ``m``, its pose displaced by ``eps`` q̇ (dashed).

    Returns ``(each finger's points (x, y), the x of every point)``.
    """
    xs, fingers_drawn = [], []
    for k, f in enumerate(grasp.hand.fingers):
        P = finger_points(f)
        fingers_drawn.append([(p[0], p[1]) for p in P])
        xs += [p[0] for p in P]
        line, = ax.plot([p[0] for p in P], [p[1] for p in P], "-", color=COLORS["link"], lw=4, solid_capstyle="round", zorder=3)
        drawn["links"].append(line)
        for p in P[:-1]:
            drawn["joints"].append(ax.plot(p[0], p[1], "o", mfc="w", mec="k", ms=7, zorder=4)[0])
        if m is not None:
            off = grasp.hand.offset(k)
            G = displaced_finger(f, eps * m[off: off + f.n])
            drawn["ghost"].append(ax.plot([p[0] for p in G], [p[1] for p in G], "--", color=COLORS["ghost"], lw=2, zorder=2)[0])
    return fingers_drawn, xs


def _draw_ground(ax, lo, hi):
    """The ground line y = 0 under the fingers' bases, from ``lo`` − ½ to ``hi`` + ½, hatched."""
    ax.plot([lo - 0.5, hi + 0.5], [0, 0], color=COLORS["ground"], lw=3, zorder=1)
    for x0 in np.linspace(lo - 0.5, hi + 0.5, 14):
        ax.plot([x0, x0 - 0.15], [0, -0.15], color=COLORS["ground"], lw=0.8, zorder=1)


def _draw_contact(ax, grasp, c, at, drawn, frames, arrow, mu):
    """One contact at ``at``: its friction cone (hard fingers, with ``mu``), the point, a dotted joint to its
    link when it is off the link's segment, and its frame n̂, t̂ as arrows of length ``arrow``."""
    cx, cy = at
    if mu is not None and c.model.name == "HF":
        drawn["cones"].append(_draw_cone(ax, (cx, cy), c, _f(mu), 1.6 * arrow))
    drawn["contacts"].append(ax.plot(cx, cy, "o", color="k", ms=5, zorder=6)[0])
    off = off_link(grasp, c)
    if off is not None:
        drawn["connectors"].append(ax.plot([off[0][0], off[1][0]], [off[0][1], off[1][1]], ":", color=COLORS["link"],
                                           lw=1.5, zorder=3)[0])
    for vec in _frame_vectors(c, frames):
        col = COLORS["normal"] if vec is c.n else COLORS["tangent"]
        drawn["frames"].append(ax.arrow(cx, cy, arrow * _f(vec[0]), arrow * _f(vec[1]), color=col, width=0.015,
                                        head_width=0.07, length_includes_head=True, zorder=7))


def _label_contact(ax, grasp, i, c, at, fingers_drawn, ground, arrow, shape, arrows, placed, size):
    """The name c_i of contact ``i`` at the spot round it farthest from the links, every contact's arrows
    (``arrows[k]``: contact k's), the names already placed, the ground (``(lo, hi)``, when there are fingers)
    and the palm's edges, outside the object and the palm; where other contacts share its point, nearer its
    own arrows than theirs (a palm contact and a finger's at one corner).  Returns the spot."""
    cx, cy = at
    lo, hi = ground
    avoid = [seg for P in fingers_drawn for seg in zip(P[:-1], P[1:])]
    avoid += [seg for segs in arrows for seg in segs]
    shared = [k for k, d in enumerate(grasp.contacts) if k != i and np.hypot(_f(d.c[0]) - cx, _f(d.c[1]) - cy) < 1e-9]
    rivals = [seg for k in shared for seg in arrows[k]]
    avoid += [(p, p) for p in placed]
    avoid += [((_f(d.c[0]), _f(d.c[1])), (_f(d.c[0]), _f(d.c[1]))) for d in grasp.contacts if d is not c]
    avoid += [((lo - 0.5, 0.0), (hi + 0.5, 0.0))] if grasp.hand.fingers else []
    for poly in list(grasp.palm or []) + [_outline(shape)]:
        pts = [(_f(x), _f(y)) for x, y in poly]
        avoid += list(zip(pts, pts[1:] + pts[:1]))
    spot = _free_spot(np.array([cx, cy]), avoid, 0.65 * arrow, [shape] + [("polygon", P) for P in grasp.palm or []],
                      own=arrows[i], rivals=rivals)
    ax.annotate(f"$c_{{{i + 1}}}$", tuple(spot), fontsize=size, ha="center", va="center", zorder=8,
                annotation_clip=False)
    ax.update_datalim([tuple(spot)])                 # the label counts when the view is fitted
    return tuple(spot)


def _outline(shape) -> list:
    """The object's outline as a polygon (a circle as 32 points; none: no points)."""
    if shape is None:
        return []
    if shape[0] == "circle":
        cx, cy, r = _f(shape[1][0]), _f(shape[1][1]), _f(shape[2])
        return [(cx + r * np.cos(a), cy + r * np.sin(a)) for a in np.linspace(0, 2 * np.pi, 32, endpoint=False)]
    return list(shape[1])


def _draw_object_motion(ax, grasp, shape, drawn, nu, eps):
    """The object's motion ν = (v_x, v_y, ω): its outline displaced by ``eps`` ν (dashed), the velocity of p
    as an arrow and the turn as ↺ or ↻."""
    _draw_object(ax, grasp, shape, drawn, eps * nu)
    px, py = _f(grasp.p[0]), _f(grasp.p[1])
    if abs(nu[0]) + abs(nu[1]) > 1e-9:
        drawn["ghost"].append(ax.arrow(px, py, 0.6 * nu[0], 0.6 * nu[1], color=COLORS["motion"], width=0.03,
                                       length_includes_head=True, zorder=8))
    if abs(nu[2]) > 1e-9:
        drawn["ghost"].append(ax.annotate("↺" if nu[2] > 0 else "↻", (px, py), fontsize=18, color=COLORS["motion"],
                                          ha="center", va="center", zorder=8))


def _draw_cone(ax, c, contact, mu: float, length: float):
    """The planar friction cone at ``c``: the wedge between n̂ − μ t̂ and n̂ + μ t̂, shaded."""
    if mu < 0:
        raise InputError(f"mu: expected a friction coefficient ≥ 0, got {mu}")
    n = np.array([_f(contact.n[0]), _f(contact.n[1])])
    t = np.array([_f(contact.t[0]), _f(contact.t[1])])
    ends = [np.array(c) + length * (n + s * mu * t) / np.hypot(1, mu) for s in (-1, 1)]
    return ax.fill([c[0], ends[0][0], ends[1][0]], [c[1], ends[0][1], ends[1][1]], color=COLORS["cone"],
                   alpha=0.3, lw=0.8, zorder=5)[0]


def _draw_palm(ax, polygons) -> list:
    """Parts of the palm the object touches (a ledge), hatched like ground."""
    import matplotlib.patches as mp
    return [ax.add_patch(mp.Polygon([(_f(x), _f(y)) for x, y in poly], closed=True, fc="#cccccc", ec=COLORS["ground"],
                                    hatch="////", lw=1, zorder=1)) for poly in polygons]


def _draw_object(ax, grasp, shape, drawn, disp):
    import matplotlib.patches as mp
    if shape is None:
        return
    kind = shape[0]
    ghost = disp is not None
    style = dict(fc="none", ec=COLORS["ghost"], ls="--", lw=1.5, zorder=2) if ghost else \
        dict(fc=COLORS["object"], ec="k", lw=1.2, alpha=0.8, zorder=2)
    px, py = _f(grasp.p[0]), _f(grasp.p[1])
    dx, dy, dth = (disp if ghost else (0.0, 0.0, 0.0))
    rot = np.array([[np.cos(dth), -np.sin(dth)], [np.sin(dth), np.cos(dth)]])

    def move(pt):
        r = np.array(pt) - (px, py)
        return (px + dx, py + dy) + rot @ r

    if kind == "circle":
        cx, cy, r = (_f(v) for v in (shape[1][0], shape[1][1], shape[2]))
        patch = mp.Circle(tuple(move((cx, cy))), r, **style)
    else:
        pts = [move((_f(x), _f(y))) for x, y in shape[1]]
        patch = mp.Polygon(pts, closed=True, **style)
    ax.add_patch(patch)
    if not ghost:
        drawn["object"] = patch
        ax.plot(px, py, "+", color="k", ms=8, zorder=5)
