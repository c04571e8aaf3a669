"""Contact models and one contact on paper: the contact frame and what each model leaves free, the one-contact sketch.

* :func:`draw_contact_models`: the contact frame and what PwoF, HF and SF leave free.
* :func:`draw_one_contact`: a planar 2R finger touching an object, every quantity labelled.
"""
from __future__ import annotations

import numpy as np

from ...errors import InputError, InputTypeError
from ..._checks import describe
from .canvas import COLORS, _ax, _checked_ax, _checked_reals, _options

__all__ = ["draw_contact_models", "draw_one_contact"]

#: an oblique view of a contact: the tangent plane drawn flat, what points out of the page down and to the left
_VIEW = np.array([[1.0, -0.42, 0.0], [0.0, -0.28, 1.0]])


def _project(v) -> np.ndarray:
    """A point (t, o, −n) in the contact's own axes, as drawn: t̂ to the right, ô out of the page (towards the
    reader: n̂ × t̂ with n̂ down), n̂ down."""
    return _VIEW @ np.asarray(v, float)


def draw_contact_models(models=("PwoF", "HF", "SF"), axes=None, label_size: float = 10.5) -> dict:
    """The contact frame {C_i} and what each contact model leaves free, one panel a model.

    Each panel shows a fingertip (grey) touching the object's surface (yellow, its tangent plane) at
    c_i, with n̂_i (red, into the object), t̂_i (blue) and ô_i (purple); in green the relative motions
    of hand and object the model leaves free — sliding along t̂_i, ô_i, spinning about n̂_i, rolling
    about t̂_i and ô_i — and under it the components it sets to zero (H_i v_cc,i = 0).
    """
    import matplotlib.pyplot as plt
    from ...kinematics.contacts import ContactModel
    if isinstance(models, (str, bytes)) or not isinstance(models, (list, tuple)):
        raise InputTypeError(f"models: expected a list of contact models (e.g. ['PwoF', 'HF']), got {describe(models)}")
    kinds = [ContactModel.parse(m, "models") for m in models]
    _options(sizes=("label_size",), label_size=label_size)
    if axes is not None:
        for k, a in enumerate(np.ravel(axes) if isinstance(axes, np.ndarray) else
                              axes if isinstance(axes, (list, tuple)) else [axes]):
            _checked_ax(a, f"axes[{k}]")
    if axes is None:
        _, axes = plt.subplots(1, len(kinds), figsize=(1.95 * len(kinds), 2.2))
        axes[0].figure.subplots_adjust(wspace=0.02, left=0.0, right=1.0)
    axes = list(np.atleast_1d(axes))
    if len(axes) != len(kinds):
        raise InputError(f"axes: expected {len(kinds)} axes (one per model), got {len(axes)}")
    colours = {"n": COLORS["normal"], "t": COLORS["tangent"], "o": "#8e44ad", "free": COLORS["motion"]}
    drawn = {"panels": []}
    for ax, kind in zip(axes, kinds):
        _contact_panel(ax, kind, colours, label_size)
        drawn["panels"].append(ax)
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], color=colours["n"], lw=2, label=r"$\hat n$: normal, into the object"),
               Line2D([], [], color=colours["t"], lw=2, label=r"$\hat t$: tangent"),
               Line2D([], [], color=colours["o"], lw=2, label=r"$\hat o = \hat n \times \hat t$"),
               Line2D([], [], color=colours["free"], lw=2, label="relative motion left free")]
    fig = axes[0].figure
    drawn["legend"] = fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.1), ncol=2,
                                 fontsize=8, frameon=False, handlelength=1.4, columnspacing=1.0)
    return drawn


def _contact_panel(ax, kind, colours, size) -> None:
    """One model: surface, fingertip, frame, the free motions (a slide beside its axis, a turn as a curl round
    it), and what H_i sets to zero.  Drawn in the contact's axes: n̂ down into the object, t̂ to the right,
    ô = n̂ × t̂ out of the page."""
    import matplotlib.patches as mp
    plane = [_project(p) for p in ((-0.95, -0.8, 0), (1.1, -0.8, 0), (1.1, 0.9, 0), (-0.95, 0.9, 0))]
    ax.add_patch(mp.Polygon(plane, closed=True, fc=COLORS["object"], ec="k", lw=0.8, alpha=0.8, zorder=1))
    ax.add_patch(mp.Circle(tuple(_project((0, 0, 0.45))), 0.45, fc="#d5d8dc", ec="#566573", lw=1, alpha=0.7,
                           zorder=2))
    ax.text(*_project((0, 0, 0.5)), "hand", ha="center", va="center", fontsize=size - 1, color="#566573", zorder=3)
    ax.text(1.42, -0.42, "object", ha="right", va="center", fontsize=size - 1, color="#7d6608", zorder=3)
    origin = _project((0, 0, 0))
    axes3 = {"n": np.array([0, 0, -1.0]), "t": np.array([1.0, 0, 0]), "o": np.array([0, 1.0, 0])}
    length = {"n": 0.8, "t": 1.0, "o": 1.35}
    for key, name in (("n", r"\hat n_i"), ("t", r"\hat t_i"), ("o", r"\hat o_i")):
        end = _project(length[key] * axes3[key])
        ax.annotate("", end, origin, arrowprops=dict(arrowstyle="-|>", color=colours[key], lw=1.6, shrinkA=0,
                                                     shrinkB=0), zorder=6)
        nudge = {"n": (0.2, 0.0), "t": (0.14, -0.13), "o": (-0.05, -0.15)}[key]
        ax.annotate(f"${name}$", (end[0] + nudge[0], end[1] + nudge[1]), color=colours[key], fontsize=size,
                    ha="center", va="center", zorder=7)
    ax.plot(*origin, "o", color="k", ms=4, zorder=7)
    ax.annotate("$c_i$", tuple(origin + np.array([0.17, -0.13])), fontsize=size, ha="center", va="center", zorder=7)
    free = [c for c in ("v_t", "v_o", "ω_n", "ω_t", "ω_o") if c not in kind.constrained()]
    green = colours["free"]
    if "v_t" in free:                                  # a slide: an arrow beside its axis, in the tangent plane
        _arrow(ax, _project((0.3, -0.55, 0)), _project((1.0, -0.55, 0)), green)
    if "v_o" in free:
        _arrow(ax, _project((-0.6, 0.1, 0)), _project((-0.6, 0.85, 0)), green)
    for comp, key, at in (("ω_n", "n", 0.5), ("ω_t", "t", 0.62), ("ω_o", "o", 0.75)):
        if comp in free:                               # a turn: a curl round its axis
            _arc(ax, at * axes3[key], axes3[key], 0.14, green)
    zero = ", ".join("$%s$" % c.replace("ω", r"\omega") for c in kind.constrained())
    ax.set_title(f"{kind.name}: $l_i = {kind.l()}$", fontsize=size + 1, pad=2)
    ax.text(0.5, 0.02, f"zero: {zero}", transform=ax.transAxes, ha="center", va="top", fontsize=size)
    ax.set_xlim(-1.35, 1.5)
    ax.set_ylim(-0.95, 0.95)
    ax.set_aspect("equal")
    ax.axis("off")


def _arrow(ax, a, b, colour) -> None:
    ax.annotate("", tuple(b), tuple(a), arrowprops=dict(arrowstyle="-|>", color=colour, lw=1.6, shrinkA=0, shrinkB=0),
                zorder=5)


def _arc(ax, centre, axis, r, colour) -> None:
    """A turn about ``axis`` through ``centre`` (contact coordinates): an arc of 300° with an arrowhead."""
    a = np.asarray(axis, float)
    u = np.cross(a, (0, 0, 1.0) if abs(a[2]) < 0.9 else (1.0, 0, 0))
    u /= np.linalg.norm(u)
    w = np.cross(a, u)
    th = np.linspace(0.25, 2 * np.pi * 0.85, 40)
    P = np.array([_project(np.asarray(centre) + r * (np.cos(t) * u + np.sin(t) * w)) for t in th])
    ax.plot(P[:-1, 0], P[:-1, 1], color=colour, lw=1.5, zorder=5)
    _arrow(ax, P[-3], P[-1], colour)


def draw_one_contact(ax=None, lengths=(2.0, 1.4), q=(0.95, -1.25), phi=-0.5, label_size: float = 10.5) -> dict:
    """Lecture 4's one-contact example as a labelled sketch: a planar 2R finger touching an object.

    The base O at the origin with the x, y axes; link 1 of length l_1 at angle q_1 from x̂, link 2 of
    length l_2 at q_2 from link 1; its tip c_1 on the object's boundary, the inward normal n̂_1 at the
    angle φ from x̂ and t̂_1 = ẑ × n̂_1; the object's reference point p.  The numbers only place the
    drawing (radians); every label is symbolic.
    """
    import matplotlib.patches as mp
    _checked_ax(ax), _checked_reals(lengths, "lengths", 2, positive=True), _checked_reals(q, "q", 2)
    _options(reals=("phi",), sizes=("label_size",), phi=phi, label_size=label_size)
    ax = _ax(ax)
    l1, l2 = (float(v) for v in lengths)
    q1, q2, phi = float(q[0]), float(q[1]), float(phi)
    O = np.zeros(2)
    A = O + l1 * np.array([np.cos(q1), np.sin(q1)])
    C = A + l2 * np.array([np.cos(q1 + q2), np.sin(q1 + q2)])
    n = np.array([np.cos(phi), np.sin(phi)])
    t = np.array([-n[1], n[0]])
    R = 1.3
    centre = C + R * n
    drawn = {"object": ax.add_patch(mp.Ellipse(tuple(centre + 0.25 * n), 2 * R + 0.5, 2 * R, angle=np.degrees(phi),
                                               fc=COLORS["object"], ec="k", lw=1.2, alpha=0.8, zorder=1))}
    p = centre + np.array([0.15, 0.3])
    ax.plot(*p, "+", color="k", ms=9, zorder=5)
    ax.annotate("$p$", tuple(p + np.array([0.18, 0.12])), fontsize=label_size, zorder=8)
    drawn["links"] = ax.plot([O[0], A[0], C[0]], [O[1], A[1], C[1]], "-", color=COLORS["link"], lw=4,
                             solid_capstyle="round", zorder=3)
    for P in (O, A):
        ax.plot(*P, "o", mfc="w", mec="k", ms=7, zorder=4)
    ax.plot(*C, "o", color="k", ms=5, zorder=6)
    for a, b, name, side in ((O, A, "$l_1$", 1), (A, C, "$l_2$", -1)):   # a link's name beside it, not on it
        d = (b - a) / np.linalg.norm(b - a)
        ax.annotate(name, tuple((a + b) / 2 + 0.28 * side * np.array([-d[1], d[0]])), fontsize=label_size,
                    ha="center", va="center", zorder=8)
    for start, end, colour in ((C, C + 0.7 * n, COLORS["normal"]), (C, C + 0.7 * t, COLORS["tangent"])):
        ax.annotate("", tuple(end), tuple(start), arrowprops=dict(arrowstyle="-|>", color=colour, lw=1.8,
                                                                  shrinkA=0, shrinkB=0), zorder=7)
    ax.annotate(r"$\hat n_1$", tuple(C + 0.7 * n + np.array([-0.05, -0.28])), color=COLORS["normal"],
                fontsize=label_size, zorder=8)
    ax.annotate(r"$\hat t_1$", tuple(C + 0.8 * t + np.array([-0.25, 0.05])), color=COLORS["tangent"],
                fontsize=label_size, zorder=8)
    ax.annotate("$c_1$", tuple(C + np.array([-0.3, -0.45])), fontsize=label_size, zorder=8)
    # the angles: q_1 from x̂, q_2 from link 1's direction, φ from x̂ (dashed references)
    _angle(ax, O, 0.0, q1, 0.6, "$q_1$", label_size, ref=1.0)
    _angle(ax, A, q1, q1 + q2, 0.5, "$q_2$", label_size, ref=0.8)
    _angle(ax, C, 0.0, phi, 0.45, r"$\varphi$", label_size, ref=0.9, out=0.3)
    ax.annotate("", (1.0, 0.0), (0.0, 0.0), arrowprops=dict(arrowstyle="-|>", color="k", lw=1), zorder=2)
    ax.annotate("", (0.0, 1.0), (0.0, 0.0), arrowprops=dict(arrowstyle="-|>", color="k", lw=1), zorder=2)
    ax.annotate("$x$", (1.05, -0.2), fontsize=label_size - 1)
    ax.annotate("$y$", (-0.25, 0.95), fontsize=label_size - 1)
    ax.annotate("$O$", (-0.3, -0.3), fontsize=label_size - 1)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.margins(0.08)
    ax.axis("off")
    return drawn


def _angle(ax, at, a0, a1, r, name, size, ref=0.0, out=0.22) -> None:
    """An arc from direction a0 to a1 (radians) at ``at``, named; ``ref``: a dashed reference ray along a0."""
    if ref:
        ax.plot([at[0], at[0] + ref * np.cos(a0)], [at[1], at[1] + ref * np.sin(a0)], "--", color=COLORS["ghost"],
                lw=0.8, zorder=2)
    th = np.linspace(a0, a1, 30)
    ax.plot(at[0] + r * np.cos(th), at[1] + r * np.sin(th), color="k", lw=0.8, zorder=5)
    mid = (a0 + a1) / 2
    ax.annotate(name, (at[0] + (r + out) * np.cos(mid), at[1] + (r + out) * np.sin(mid)), fontsize=size,
                ha="center", va="center", zorder=8)
