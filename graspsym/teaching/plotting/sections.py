"""A spatial grasp seen in a coordinate plane: its section (the palmed basketball in y = 0).

* :func:`draw_section`: the object's section, the palm plane as a hatched line, the finger links and
  joints, each contact with its frame (an axis across the plane as ⊙ or ⊗), the names placed clear of
  what is drawn, and a legend.
"""
from __future__ import annotations

import numpy as np

from ..._checks import as_instance, describe
from ...errors import InputError, InputTypeError
from ...grasping.grasp import Grasp
from .canvas import COLORS, _ax, _checked_ax, _checked_vector, _f, _free_spot, _options, _unit_axes

__all__ = ["draw_section"]

#: a section's axes: the plane's two coordinates and the one out of the page (right × up), with its sign
_SECTIONS = {"xz": (0, 2, 1, -1), "xy": (0, 1, 2, 1), "yz": (1, 2, 0, 1)}
_AXIS_COLORS = ("normal", "tangent", "other")


def draw_section(grasp: Grasp, plane: str = "xz", ax=None, arrow: float = 0.4, legend: bool = True,
                 axes: bool = True, frames: bool = True, names: bool = False, label_size: float = 10.5,
                 points=()) -> dict:
    """A spatial grasp seen in the section through one coordinate plane (``"xz"``, ``"xy"`` or ``"yz"``).

    For a grasp whose fingers, contacts and object centre lie in that plane (the palmed basketball in
    y = 0): the object's section (a sphere's great circle), the palm plane as a hatched line, the
    finger links and their joints (an axis across the plane as a circle), and each contact with its
    frame — n̂ red, t̂ blue, ô purple (``names``: each named beside its tip); an axis across the plane
    as ⊙ (out of the page) or ⊗ (into it).  With ``axes`` the plane's coordinates are ticked (the geometry can be
    read off).  ``points``: ``(name, point)`` pairs to mark and name as well (a joint ζ_1, say).
    Refuses a planar grasp and a grasp that leaves the plane.
    """
    as_instance(grasp, Grasp, "grasp"), _checked_ax(ax), _checked_points(points)
    _options(flags=("legend", "axes", "frames", "names"), sizes=("arrow", "label_size"), legend=legend, axes=axes,
             frames=frames, names=names, arrow=arrow, label_size=label_size)
    if not isinstance(plane, str):
        raise InputTypeError(f"plane: expected one of {sorted(_SECTIONS)}, got {describe(plane)}")
    if grasp.planar:
        raise InputError("grasp: draw_section draws a section of a spatial grasp; use draw_grasp for a planar one")
    if plane not in _SECTIONS:
        raise InputError(f"plane: expected one of {sorted(_SECTIONS)}, got {plane!r}")
    i, j, k, out_sign = _SECTIONS[plane]
    inside = [c.c for c in grasp.contacts] + [P for f in grasp.hand.fingers for P in f.skeleton()] + [grasp.p]
    off = [list(P) for P in inside if abs(_f(P[k])) > 1e-9]
    if off:
        raise InputError(f"grasp: draw_section draws grasps that lie in the plane {plane} = 0; the point "
                         f"{off[0]} is off it")
    ax = _ax(ax)
    drawn = {"links": [], "joints": [], "contacts": [], "frames": [], "object": None, "palm": None, "labels": []}
    xy = lambda P: (_f(P[i]), _f(P[j]))
    colours = _frame_colours()
    segments = _section_body(ax, grasp, xy, i, j, drawn)
    tags, marks = _section_frames(ax, grasp, xy, (i, j, k, out_sign), arrow, frames, colours, drawn, segments)
    named = [(at, f"$c_{{{n}}}$") for at, n in drawn["labels"]] + [(xy(P), name) for name, P in points]
    _section_names(ax, tags if names else (), marks, named, segments, arrow, names, label_size, drawn)
    ax.set_aspect("equal")
    ax.margins(0.12)
    names_ij = ("x", "y", "z")
    if axes:
        _unit_axes(ax)
        ax.set_xlabel(f"${names_ij[i]}$", fontsize=9, labelpad=1)
        ax.set_ylabel(f"${names_ij[j]}$", fontsize=9, labelpad=1, rotation=0)
    else:
        ax.axis("off")
    if legend:
        out = "−" + names_ij[k] if out_sign < 0 else names_ij[k]
        drawn["legend"] = _section_legend(ax, colours, out, axes)
    return drawn


def _checked_points(points) -> None:
    """``points`` as :func:`draw_section` takes them: ``(name, point)`` pairs, a name a string, a point a 3-vector."""
    if not isinstance(points, (list, tuple)):
        raise InputTypeError(f"points: expected a list of (name, point) pairs, got {describe(points)}")
    for k, pair in enumerate(points):
        if not isinstance(pair, (list, tuple)) or len(pair) != 2 or not isinstance(pair[0], str):
            raise InputTypeError(f"points[{k}]: expected a (name, point) pair, got {describe(pair)}")
        _checked_vector(pair[1], f"points[{k}][1]")


def _frame_colours() -> dict:
    """A contact frame's colours: n̂ and t̂ as in every figure, ô purple."""
    return {"normal": COLORS["normal"], "tangent": COLORS["tangent"], "other": "#8e44ad"}


def _section_body(ax, grasp, xy, i, j, drawn) -> list:
    """The object's section, its centre, the palm and the fingers (links, joints).  Returns the segments
    drawn (palm line and band, links), for the names to keep clear of."""
    import matplotlib.patches as mp
    shape = getattr(grasp, "shape", None)
    if shape is not None and shape[0] == "sphere":
        drawn["object"] = ax.add_patch(mp.Circle(xy(shape[1]), _f(shape[2]), fc=COLORS["object"], ec="k", lw=1.2,
                                                 alpha=0.8, zorder=2))
    ax.plot(*xy(grasp.p), "+", color="k", ms=8, zorder=5)
    if grasp.palm and grasp.palm[0] == "plane":
        drawn["palm"] = _palm_section(ax, grasp.palm[1:], i, j)
    for f in grasp.hand.fingers:
        P = [xy(Q) for Q in f.skeleton()]
        drawn["links"].append(ax.plot(*zip(*P), "-", color=COLORS["link"], lw=4, solid_capstyle="round", zorder=3)[0])
        for _, z, zeta in f.joint_axes():
            drawn["joints"].append(ax.plot(*xy(zeta), "o", mfc="w", mec="k", ms=7, zorder=4)[0])
    segments = []
    if drawn["palm"] is not None:                    # the palm line and its hatched band
        line, band = drawn["palm"]
        segments += [line, band]
    for f in grasp.hand.fingers:
        P = [xy(Q) for Q in f.skeleton()]
        segments += list(zip(P[:-1], P[1:]))
    return segments


def _section_frames(ax, grasp, xy, section, arrow, frames, colours, drawn, segments) -> tuple:
    """Each contact as a dot and (``frames``) its frame: arrows in the plane (added to ``segments``), an axis
    across it kept as a mark (⊙ or ⊗) to place.  Returns the arrows' names to place, ``(tip, name, colour)``,
    and the marks, ``(contact, mark, name, colour)``."""
    i, j, k, out_sign = section
    tags, marks = [], []
    for n, c in enumerate(grasp.contacts, start=1):
        at = xy(c.c)
        drawn["contacts"].append(ax.plot(*at, "o", color="k", ms=5, zorder=6)[0])
        for col, axis, letter in zip(_AXIS_COLORS, (c.R[:, 0], c.R[:, 1], c.R[:, 2]), "nto") if frames else ():
            u, v, w = _f(axis[i]), _f(axis[j]), _f(axis[k])
            tag = r"$\hat %s_{%d}$" % (letter, n)
            if abs(w) > 0.99:                          # across the plane: ⊙ out of the page, ⊗ into it
                marks.append((at, "⊙" if w * out_sign > 0 else "⊗", tag, colours[col]))
                continue
            end = (at[0] + arrow * u, at[1] + arrow * v)
            drawn["frames"].append(ax.annotate("", end, at, arrowprops=dict(arrowstyle="-|>", color=colours[col],
                                                                            lw=1.6, shrinkA=0, shrinkB=0), zorder=7))
            segments.append((at, end))
            tags.append((np.array(end), tag, colours[col]))
        drawn["labels"].append((at, n))
    return tags, marks


def _section_names(ax, tags, marks, named, segments, arrow, names, label_size, drawn) -> None:
    """The arrows' names, the marks across the plane (named with ``names``), then the contacts' and points'
    names, each where it is clear of the arrows, links and names placed so far."""
    taken = []
    for end, tag, colour in tags:
        spot = _free_spot(end, segments + taken, 0.4 * arrow, [])
        taken.append((tuple(spot), tuple(spot)))
        ax.annotate(tag, tuple(spot), color=colour, fontsize=label_size - 1, ha="center", va="center", zorder=8)
    for at, mark, tag, colour in marks:
        spot = _free_spot(np.array(at), segments + taken, 0.5 * arrow, [])
        taken.append((tuple(spot), tuple(spot)))
        drawn["frames"].append(ax.annotate(mark, tuple(spot), color=colour, fontsize=label_size + 2, ha="center",
                                           va="center", zorder=8))
        if names:
            ax.annotate(tag, (spot[0] + 0.22 * arrow, spot[1]), color=colour, fontsize=label_size - 1, ha="left",
                        va="center", zorder=8)
            taken.append(((spot[0] + 0.4 * arrow, spot[1]), (spot[0] + 0.4 * arrow, spot[1])))
    for at, name in named:
        spot = _free_spot(np.array(at), segments + taken, 0.8 * arrow, [])
        taken.append((tuple(spot), tuple(spot)))
        ax.annotate(name, tuple(spot), fontsize=label_size, ha="center", va="center", zorder=8)
        ax.update_datalim([tuple(spot)])


def _section_legend(ax, colours, out, axes):
    """The frame's arrows and the mark out of the page (``out``: the axis it is), below the axes."""
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], color=colours["normal"], lw=2, label=r"$\hat n$: normal, into the object"),
               Line2D([], [], color=colours["tangent"], lw=2, label=r"$\hat t$: tangent"),
               Line2D([], [], color=colours["other"], lw=2, label=r"$\hat o = \hat n \times \hat t$"),
               Line2D([], [], ls="", marker="$⊙$", color="k", ms=9, label=f"out of the page (${out}$)")]
    return ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.2 if axes else 0.0),
                     ncol=2, fontsize=8, frameon=False, handlelength=1.4, columnspacing=1.0)


def _palm_section(ax, palm, i, j):
    """The palm plane (point, normal, half-size) cut by the section: a thick line, hatched on its far side.
    Returns the line and the hatched band's far edge as segments (None: the palm is parallel to the section)."""
    point, normal, size = palm
    p = np.array([_f(point[i]), _f(point[j])])
    nrm = np.array([_f(normal[i]), _f(normal[j])])
    if np.linalg.norm(nrm) < 1e-9:
        return None
    nrm = nrm / np.linalg.norm(nrm)
    along = np.array([-nrm[1], nrm[0]])
    s = _f(size)
    a, b = p - s * along, p + s * along
    ax.plot([a[0], b[0]], [a[1], b[1]], color=COLORS["ground"], lw=3, zorder=1)
    for t in np.linspace(0, 1, 16):
        x = a + t * (b - a)
        y = x + 0.15 * nrm - 0.1 * along
        ax.plot([x[0], y[0]], [x[1], y[1]], color=COLORS["ground"], lw=0.8, zorder=1)
    return (tuple(a), tuple(b)), (tuple(a + 0.12 * nrm), tuple(b + 0.12 * nrm))


