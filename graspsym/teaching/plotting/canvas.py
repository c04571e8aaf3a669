"""What every figure shares: the colours, axes made when none are given, exact numbers as floats.

A figure is drawn from exact geometry evaluated to floats (15 digits) only for drawing.  The planar
figures also share their coordinate axes (:func:`_unit_axes`) and where a name goes, clear of what is
drawn (:func:`_free_spot`).
"""
from __future__ import annotations

import numpy as np
import sympy as sp

from ..._checks import as_expr, as_flag, as_positive_int, as_real, as_vector, describe
from ...algebra.entries import scalar
from ...errors import InputTypeError

__all__ = ["COLORS", "figure_grid"]

COLORS = {"link": "#1f4e79", "joint": "#ffffff", "ground": "#555555", "object": "#f2c14e",
          "normal": "#c0392b", "tangent": "#2e86c1", "motion": "#27ae60", "ghost": "#7f8c8d", "cone": "#e67e22"}


def _f(x, name: str = "value") -> float:
    """An exact number (or a float) as the float drawn.  Never parsed: ``sp.N(text)`` runs text as Python, and
    even strict sympify reads a tuple's or a dict's strings, so only scalars reach it."""
    return float(sp.N(scalar(x, name), 15))


def _checked_vector(value, name: str):
    """``value`` itself (None too) once :func:`graspsym._checks.as_vector` has checked it: a list, tuple, array
    or sympy vector of numbers or expressions, no strings (a figure draws it as given)."""
    if value is not None:
        n = len(value) if isinstance(value, (list, tuple, sp.MatrixBase, np.ndarray)) else 0
        as_vector(value, name, dims=(n,) if n else (2, 3))
    return value


def _checked_scalar(value, name: str):
    """``value`` itself (None too) once :func:`graspsym._checks.as_expr` has checked it: no string."""
    if value is not None:
        as_expr(value, name)
    return value


def _options(flags=(), sizes=(), reals=(), **given) -> None:
    """A figure's options checked by name: ``flags`` True or False, ``sizes`` numbers > 0 (lengths, points),
    ``reals`` any finite real number (``None`` allowed where the option's default is None)."""
    for name in flags:
        as_flag(given[name], name)
    for names, positive in ((sizes, True), (reals, False)):
        for name in names:
            if given[name] is not None:
                as_real(given[name], name, positive=positive)


def _checked_reals(value, name: str, n: int, positive: bool = False):
    """``value`` itself when it is ``n`` real numbers (a list, tuple or array; each > 0 where ``positive``)."""
    if not isinstance(value, (list, tuple, np.ndarray)) or len(value) != n:
        raise InputTypeError(f"{name}: expected {n} numbers (a list or tuple), got {describe(value)}")
    for k, v in enumerate(value):
        as_real(v, f"{name}[{k}]", positive=positive)
    return value


def _checked_ax(ax, name: str = "ax", three_d: bool = False):
    """``ax`` itself when it is None or matplotlib axes (3-D ones where ``three_d``), else an error naming ``name``."""
    if ax is None:
        return ax
    from matplotlib.axes import Axes
    if not isinstance(ax, Axes):
        raise InputTypeError(f"{name}: expected matplotlib axes or None, got {describe(ax)}")
    if three_d and getattr(ax, "name", None) != "3d":
        raise InputTypeError(f"{name}: expected 3-D axes (add_subplot(projection='3d')) or None, got {describe(ax)}")
    return ax


def _ax(ax, three_d=False):
    import matplotlib.pyplot as plt
    if _checked_ax(ax, three_d=three_d) is not None:
        return ax
    fig = plt.figure(figsize=(5, 4))
    return fig.add_subplot(projection="3d") if three_d else fig.add_subplot()


def figure_grid(n: int, width: float = 4.0, height: float = 3.4) -> tuple:
    """A row of ``n`` axes, equal aspect: ``(fig, axes)``."""
    import matplotlib.pyplot as plt
    as_positive_int(n, "n"), as_real(width, "width", positive=True), as_real(height, "height", positive=True)
    fig, axes = plt.subplots(1, n, figsize=(width * n, height))
    return fig, list(np.atleast_1d(axes))


def _unit_axes(ax) -> None:
    """x and y axes with ticks at the integers (half-integers when the view is small), light grid."""
    from matplotlib.ticker import MultipleLocator
    lo, hi = ax.get_xlim()
    step = 1.0 if hi - lo > 3 else 0.5
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_locator(MultipleLocator(step))
    ax.tick_params(labelsize=9, length=2, pad=1)
    ax.grid(True, lw=0.3, color="#dddddd", zorder=0)
    ax.set_axisbelow(True)
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)
    ax.set_xlabel("$x$", fontsize=9, labelpad=1)
    ax.set_ylabel("$y$", fontsize=9, labelpad=1, rotation=0)


def _segment_distance(x, a, b) -> float:
    a, b = np.array(a, float), np.array(b, float)
    d = b - a
    s = 0.0 if not d.any() else float(np.clip(np.dot(x - a, d) / np.dot(d, d), 0.0, 1.0))
    return float(np.hypot(*(x - a - s * d)))


def _inside(x, shape) -> bool:
    if shape is None:
        return False
    if shape[0] == "circle":   # ("circle", centre, r) or ("polygon", points)
        return float(np.hypot(x[0] - _f(shape[1][0]), x[1] - _f(shape[1][1]))) < _f(shape[2])
    from matplotlib.path import Path
    return bool(Path([(_f(a), _f(b)) for a, b in shape[1]]).contains_point(tuple(x)))


def _free_spot(c, segments, r, shapes, own=(), rivals=()):
    """Where a contact's label goes: of 16 spots at distance r (or 1.5 r) around it, the one farthest
    from every drawn segment (links, its arrows, the ground), outside the object and the palm, and, given
    ``rivals`` (other contacts' arrows from the same point), nearer its ``own`` arrows than to theirs."""
    best, score = None, -np.inf
    for radius, penalty in ((r, 0.0), (1.5 * r, 0.3 * r)):
        for k in range(16):
            a = 2 * np.pi * k / 16
            x = c + radius * np.array([np.cos(a), np.sin(a)])
            d = min([_segment_distance(x, *seg) for seg in segments] + [np.inf]) - penalty
            d -= r if any(_inside(x, sh) for sh in shapes) else 0.0
            if rivals and own and min(_segment_distance(x, *s) for s in rivals) < min(_segment_distance(x, *s) for s in own) + r / 4:
                d -= r                                  # read as the other contact's label
            if d > score + 1e-9:
                best, score = x, d
    return best


def mu_text(mu) -> str:
    """μ as a legend writes it, in mathtext: a fraction inline (2/5, not a stacked \\frac whose digits
    print at 60 %), a float as written."""
    if isinstance(mu, (str, bytes, tuple, list, dict, set)):      # never parsed (the figures check mu first)
        return str(mu)
    try:
        e = sp.nsimplify(mu) if isinstance(mu, float) else sp.sympify(mu, strict=True)
        return sp.latex(e, fold_short_frac=True).replace(" / ", "/")
    except (sp.SympifyError, TypeError):
        return str(mu)
