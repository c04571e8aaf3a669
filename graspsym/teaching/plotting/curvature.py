"""Second-order closure drawn: fingertips with their curvature, the centres of curvature, a turn's centre,
the object moved along a screw or a curved path, and the contacts' distances along a motion.

* :func:`draw_curvature` — a planar grasp whose contacts carry surfaces: the object (its outline, or
  points given), each fingertip as what it is (a point, a disk, a cup, a flat pad), the normals, the
  centres of curvature of object (×) and fingertip (+), and optionally a motion: the turn's centre and
  the object displaced along the screw (dashed) or along a curved path with twist acceleration ν̇
  (dotted); a legend names every mark and arrow;
* :func:`plot_distances` — d_i(t) ≈ ½ t² d_i'' for every contact along the screw and along a curved path
  (exact second-order coefficients from :func:`graspsym.second_order_motion`);
* :func:`plot_design_range` — the verdict of :func:`graspsym.immobility_range` along the parameter.
"""
from __future__ import annotations

import numpy as np
import sympy as sp

from ..._checks import as_instance, describe
from ...errors import InputError, InputTypeError
from ...grasping.design_range import ImmobilityRange
from ...grasping.grasp import Grasp
from .canvas import COLORS, _ax, _checked_ax, _checked_reals, _checked_vector, _f, _options

__all__ = ["draw_curvature", "plot_distances", "plot_design_range", "VERDICT_COLORS"]

#: colours of the verdicts in the figures
VERDICT_COLORS = {"immobilised at first order (form closure)": "#1e8449", "immobilised at second order": "#27ae60",
                  "undecided at second order": "#f39c12", "escapes at second order": "#c0392b",
                  "escapes at first order": "#922b21", "inconsistent (the surfaces would overlap)": "#aaaaaa",
                  "conforming (the surfaces fit: second order does not apply)": "#555555"}
FINGER = "#5d6d7e"
CENTRE_OBJ, CENTRE_FGR = "#8e44ad", "#34495e"


def _outline(grasp, outline):
    """The object's outline as an (n, 2) array (or a circle as ('circle', centre, r)), or None."""
    if outline is not None:
        if not isinstance(outline, (list, tuple, np.ndarray)):
            raise InputTypeError(f"outline: expected a list of points (x, y), got {describe(outline)}")
        for k, pt in enumerate(outline):
            _checked_reals(pt, f"outline[{k}]", 2)
        return np.array([(float(x), float(y)) for x, y in outline])
    shape = grasp.shape
    if shape is None:
        return None
    if shape[0] == "circle":
        t = np.linspace(0, 2 * np.pi, 200)
        c, r = (_f(shape[1][0]), _f(shape[1][1])), _f(shape[2])
        return np.column_stack([c[0] + r * np.cos(t), c[1] + r * np.sin(t)])
    return np.array([(_f(x), _f(y)) for x, y in shape[1]])


def _moved(points, p, nu, nudot, t):
    """Points of the object after time t along the path (ν, ν̇) (reference point p)."""
    v, w = np.array(nu[:2]), nu[2]
    a, al = np.array(nudot[:2]), nudot[2]
    P = p + t * v + 0.5 * t * t * a
    th = t * w + 0.5 * t * t * al
    R = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
    return P + (points - p) @ R.T


def _fingertip(ax, c, n, t, surface, size):
    """One fingertip at contact point c (the finger lies on the side −n̂)."""
    import matplotlib.patches as mp
    if surface.is_point:
        tip = c - 0.9 * size * n
        ax.plot([c[0], tip[0]], [c[1], tip[1]], color=FINGER, lw=3, solid_capstyle="butt", zorder=4)
        return ax.plot(c[0], c[1], "o", color=FINGER, ms=4, zorder=5)[0]
    k = _f(surface.k) if surface.k is not None else 0.0
    if k == 0:                                                   # a flat pad
        a, b = c - 0.6 * size * t, c + 0.6 * size * t
        pad = mp.Polygon([a, b, b - 0.25 * size * n, a - 0.25 * size * n], closed=True, fc=FINGER, ec="k", lw=0.8,
                         zorder=4)
        return ax.add_patch(pad)
    r = 1 / abs(k)
    if k > 0:                                                    # a round fingertip: the disk behind the contact
        return ax.add_patch(mp.Circle(tuple(c - r * n), r, fc=FINGER, ec="k", lw=0.8, alpha=0.85, zorder=4))
    centre = c + r * n                                           # a cup: an arc of the circle round the object
    half = min(np.pi / 2.2, 1.1 * size / r)
    base = np.arctan2(-n[1], -n[0])
    ang = np.linspace(base - half, base + half, 60)
    arc = np.column_stack([centre[0] + r * np.cos(ang), centre[1] + r * np.sin(ang)])
    outer = np.column_stack([centre[0] + (r + 0.25 * size) * np.cos(ang[::-1]),
                             centre[1] + (r + 0.25 * size) * np.sin(ang[::-1])])
    return ax.add_patch(mp.Polygon(np.vstack([arc, outer]), closed=True, fc=FINGER, ec="k", lw=0.8, zorder=4))


def _reach(surface, size) -> float:
    """How far the drawn fingertip reaches from the contact along −n̂."""
    if surface.is_point:
        return 0.9 * size
    k = _f(surface.k) if surface.k is not None else 0.0
    return min(2 / k, 3 * size) if k > 0 else 0.25 * size


def _vec(v):
    return np.array([_f(v[0]), _f(v[1])])


def _centres(ax, contacts, size, show_finger=True):
    """The centres of curvature of the object (×) and of the fingertips (+), joined to their contacts."""
    marks = {"object": [], "finger": []}
    for c in contacts:
        x, n = _vec(c.c), _vec(c.n)
        for who, s, sign, col, mk in (("object", c.object_surface, 1, CENTRE_OBJ, "x"),
                                      ("finger", c.finger_surface, -1, CENTRE_FGR, "+")):
            if s.is_point or s.k is None or _f(s.k) == 0 or (who == "finger" and not show_finger):
                continue
            o = x + sign * n / _f(s.k)
            if np.linalg.norm(o - x) > 12 * size:
                continue
            ax.plot([x[0], o[0]], [x[1], o[1]], ":", color=col, lw=1, zorder=3)
            marks[who].append(ax.plot(o[0], o[1], mk, color=col, ms=7, mew=1.6, zorder=6)[0])
    return marks


def draw_curvature(grasp: Grasp, ax=None, outline=None, twist=None, acceleration=None, eps: float = 0.25,
                   centres: bool = True, labels: bool = True, legend: bool = True, arrow: float | None = None) -> dict:
    """A planar grasp with curved contacts: object, fingertips, normals, centres of curvature, a motion.

    Parameters
    ----------
    grasp : planar Grasp whose contacts carry surfaces
    outline : optional points (x, y) of the object's outline (else the grasp's ``shape``)
    twist : optional ν = (v_x, v_y, ω): its turn's centre is marked and the object is drawn displaced by
        ``eps`` along the screw exp(tν) (dashed)
    acceleration : optional ν̇: the object displaced along the curved path (ν, ν̇) as well (dotted)
    """
    if not isinstance(grasp, Grasp) or not grasp.planar:
        raise InputError(f"grasp: draw_curvature draws planar grasps, got {grasp!r}")
    if any(c.object_surface is None for c in grasp.contacts):
        raise InputError("grasp: draw_curvature needs every contact to carry its surfaces (object_surface=, "
                         "finger_surface=)")
    import matplotlib.patches as mp
    _checked_vector(twist, "twist"), _checked_vector(acceleration, "acceleration"), _checked_ax(ax)
    _options(flags=("centres", "labels", "legend"), reals=("eps",), sizes=("arrow",), centres=centres, labels=labels,
             legend=legend, eps=eps, arrow=arrow)
    ax = _ax(ax)
    drawn = {"object": None, "fingers": [], "normals": [], "ghosts": [], "centre": None}
    pts = _outline(grasp, outline)
    p = _vec(grasp.p)
    if arrow is None:                                    # a size for arrows and fingertips: an eighth of the body
        ext = np.ptp(pts, axis=0).max() if pts is not None else 2.0
        arrow = 0.14 * ext
    if pts is not None:
        drawn["object"] = ax.add_patch(mp.Polygon(pts, closed=True, fc=COLORS["object"], ec="k", lw=1.2, alpha=0.8,
                                                  zorder=2))
    ax.plot(p[0], p[1], "+", color="k", ms=7, zorder=5)
    for i, c in enumerate(grasp.contacts):
        x, n, t = _vec(c.c), _vec(c.n), _vec(c.t)
        drawn["fingers"].append(_fingertip(ax, x, n, t, c.finger_surface, arrow))
        drawn["normals"].append(ax.arrow(x[0], x[1], arrow * n[0], arrow * n[1], color=COLORS["normal"], width=0.012,
                                         head_width=0.06, length_includes_head=True, zorder=7))
        if labels:
            q = x - (_reach(c.finger_surface, arrow) + 0.4 * arrow) * n + 0.95 * arrow * t   # beside the fingertip
            ax.annotate(f"$c_{{{i + 1}}}$", tuple(q), fontsize=11, ha="center", va="center", zorder=8)
    marks = _centres(ax, grasp.contacts, arrow) if centres else {"object": [], "finger": []}
    drawn["object_centres"], drawn["finger_centres"] = marks["object"], marks["finger"]
    if twist is not None:
        _draw_motion(ax, drawn, pts, p, twist, acceleration, eps)
    if legend:
        _legend(ax, drawn, twist is not None, acceleration is not None)
    ax.set_aspect("equal")
    ax.margins(0.12)
    ax.axis("off")
    return drawn


def _draw_motion(ax, drawn, pts, p, twist, acceleration, eps):
    nu = np.array([_f(x) for x in twist])
    nu = nu / max(1e-12, np.abs(nu).max())
    scale = 1 / max(1e-12, np.abs(np.array([_f(x) for x in twist])).max())
    nd = np.zeros(3) if acceleration is None else np.array([_f(x) for x in acceleration]) * scale**2
    if abs(nu[2]) > 1e-12:                               # the turn's centre: where the velocity vanishes
        centre = p + np.array([-nu[1], nu[0]]) / nu[2]
        drawn["centre"] = ax.plot(centre[0], centre[1], "o", mfc="none", mec=COLORS["motion"], ms=9, mew=2, zorder=8)[0]
        ax.annotate("↺" if nu[2] > 0 else "↻", tuple(centre + np.array([0.18, 0.18])), fontsize=14,
                    color=COLORS["motion"], ha="center", va="center", zorder=8)
    if pts is not None:
        g = _moved(pts, p, nu, np.zeros(3), eps)
        drawn["ghosts"].append(ax.plot(*np.vstack([g, g[:1]]).T, "--", color=COLORS["ghost"], lw=1.3, zorder=3)[0])
        if acceleration is not None:
            g = _moved(pts, p, nu, nd, eps)
            drawn["ghosts"].append(ax.plot(*np.vstack([g, g[:1]]).T, ":", color=COLORS["motion"], lw=1.8, zorder=3)[0])


def _legend(ax, drawn, motion: bool, path: bool):
    """A legend naming every kind of mark and arrow drawn, below the axes."""
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], color=COLORS["normal"], marker=r"$\rightarrow$", ms=12, ls="none",
                      label=r"normal $\hat n$"),
               Line2D([], [], color=FINGER, marker="s", ms=7, ls="none", label="fingertip")]
    if drawn["object_centres"]:
        handles.append(Line2D([], [], color=CENTRE_OBJ, marker="x", ms=7, mew=1.6, ls="none",
                              label="object's curvature centre"))
    if drawn["finger_centres"]:
        handles.append(Line2D([], [], color=CENTRE_FGR, marker="+", ms=8, mew=1.6, ls="none",
                              label="fingertip's curvature centre"))
    if drawn["centre"] is not None:
        handles.append(Line2D([], [], color=COLORS["motion"], marker="o", mfc="none", ms=8, mew=2, ls="none",
                              label="centre of the turn"))
    if motion and drawn["ghosts"]:
        handles.append(Line2D([], [], color=COLORS["ghost"], ls="--", lw=1.3, label="after the screw"))
    if path and len(drawn["ghosts"]) > 1:
        handles.append(Line2D([], [], color=COLORS["motion"], ls=":", lw=1.8, label="after the curved path"))
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.02), ncol=2, fontsize=7.5, frameon=False,
              handlelength=1.6, columnspacing=1.0)
    return handles


def plot_distances(grasp: Grasp, twist, acceleration=None, ax=None, t_max: float = 0.5) -> dict:
    """The contacts' distances to second order, d_i(t) ≈ ½ t² d_i'', along the screw exp(tν) (left of the
    legend: solid) and along the curved path with twist acceleration ν̇ (dashed), one colour per contact.

    The coefficients are exact (:func:`graspsym.second_order_motion`): d_i'' = w_iᵀν̇ + νᵀH_iν.
    """
    from ...grasping.second_order import normal_wrenches, second_order_motion
    _checked_vector(acceleration, "acceleration"), _checked_ax(ax)
    _options(sizes=("t_max",), t_max=t_max)
    m = second_order_motion(grasp, twist)
    if not m.screw:
        raise InputError(f"twist: the motion {m.verdict}; second order has nothing to add, nothing to plot")
    from matplotlib.lines import Line2D
    ax = _ax(ax)
    t = np.linspace(0, t_max, 80)
    W = normal_wrenches(grasp)
    lines, handles = {"screw": [], "path": []}, []
    colours = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b", "#e377c2"]
    nd = None if acceleration is None else sp.Matrix(acceleration)
    low = 0.0
    for k, i in enumerate(m.active):
        col = colours[k % len(colours)]
        s = _f(m.screw[i])
        lines["screw"].append(ax.plot(t, 0.5 * s * t**2, "-", color=col, lw=1.6, zorder=3)[0])
        # no subscripts (readable at print size); the double prime ″ of the text font, not mathtext's
        text = f"contact {i}: $d″ = {sp.sstr(m.screw[i])}$ (screw)"
        low = min(low, 0.5 * s * t_max**2)
        if nd is not None:
            c = sp.cancel((W[:, i - 1].T * nd)[0] + m.curvature[i])
            lines["path"].append(ax.plot(t, 0.5 * _f(c) * t**2, "--", color=col, lw=1.6, zorder=3)[0])
            text += f", ${sp.sstr(c)}$ (path)"
            low = min(low, 0.5 * _f(c) * t_max**2)
        handles.append(Line2D([], [], color=col, lw=2, label=text))
    handles.append(Line2D([], [], color="k", lw=1.4, label="along the screw"))
    if nd is not None:
        handles.append(Line2D([], [], color="k", lw=1.4, ls="--", label="along the curved path"))
    ax.axhline(0, color="k", lw=0.8)
    bottom = ax.get_ylim()[0] if low < 0 else -0.1 * ax.get_ylim()[1]
    ax.set_ylim(bottom, ax.get_ylim()[1])
    ax.axhspan(bottom, 0, color="#f5b7b1", alpha=0.35, zorder=0)
    ax.set_xlim(0, t_max)
    ax.set_xlabel("$t$")
    # sub- and superscripts ≥ 7 pt in print; ″ (U+2033) is the text font's: mathtext's own prime is drawn
    # from a font without a date, which the PDF writer warns about
    ax.set_ylabel("$d_i(t) \\approx ½\\, d″_i\\, t^2$", fontsize=11)
    ax.legend(handles=handles, fontsize=8, frameon=False, loc="upper center", bbox_to_anchor=(0.5, -0.22))
    ax.text(0.03, 0.03, "penetration", transform=ax.transAxes, ha="left", va="bottom", fontsize=8, color="#922b21")
    return lines


def plot_design_range(rng, ax=None, upper: float | None = None) -> dict:
    """The verdict of :func:`graspsym.immobility_range` along its parameter: coloured bars for the open cells,
    dots for the isolated values, a legend of the verdicts."""
    from matplotlib.lines import Line2D
    as_instance(rng, ImmobilityRange, "rng"), _checked_ax(ax)
    _options(sizes=("upper",), upper=upper)
    ax = _ax(ax)
    finite = [_f(c.sample) for c, _ in rng.pieces if c.kind == "point"]
    hi = upper if upper is not None else (1.5 * max(finite) if finite else 2.0)
    lo = 0.0 if rng.pieces[0][0].lower is not None and _f(rng.pieces[0][0].lower) == 0 else -hi
    seen, bars = {}, []
    for cell, v in rng.pieces:
        text = "not decided here" if v is None else str(v)
        col = VERDICT_COLORS.get(text, "#dddddd")
        seen[text] = col
        if cell.kind == "point":
            x = _f(cell.sample)
            if lo <= x <= hi:
                bars.append(ax.plot(x, 0, "o", color=col, ms=8, mec="k", zorder=4)[0])
                ax.annotate(sp.sstr(cell.sample), (x, 0.25), ha="center", fontsize=9)
            continue
        a = lo if cell.lower is None else max(lo, _f(cell.lower))
        b = hi if cell.upper is None else min(hi, _f(cell.upper))
        if b > a:
            bars.append(ax.barh(0, b - a, left=a, height=0.3, color=col, ec="k", lw=0.6, zorder=2))
    ax.set_ylim(-0.4, 0.5)
    ax.set_xlim(lo, hi)
    ax.set_yticks([])
    ax.set_xlabel(f"${sp.latex(rng.symbol)}$")
    for side in ("left", "right", "top"):
        ax.spines[side].set_visible(False)
    ax.legend(handles=[Line2D([], [], color=c, marker="s", ms=8, ls="none", label=t) for t, c in seen.items()],
              loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=2, fontsize=7.5, frameon=False)
    return {"bars": bars, "verdicts": seen}
