"""Measures and wrench spaces: manipulability ellipses and ellipsoids, a quality measure over an angle with
its exact singular configurations, and the slice m_z = 0 of a planar grasp's wrench space with its ε ball.
"""
from __future__ import annotations

import numpy as np
import sympy as sp

from ...errors import InputError, InputTypeError
from ..._checks import as_expr, as_matrix, as_positive_int, as_values, describe
from ...algebra.entries import matrix_of
from ...grasping.grasp import Grasp
from .canvas import COLORS, _ax, _checked_ax, _checked_vector, _f, _options

__all__ = ["draw_ellipse", "draw_ellipsoid", "draw_wrench_space", "plot_measure"]


def _checked_shape(ax, M, centre, scale, three_d: bool = False) -> None:
    """An ellipse's or ellipsoid's arguments: axes (given: they are drawn on), a matrix, a centre, a scale > 0."""
    if ax is None:
        raise InputTypeError("ax: expected the matplotlib axes to draw on, got None")
    _checked_ax(ax, three_d=three_d), as_matrix(M, "M"), _checked_vector(centre, "centre")
    _options(sizes=("scale",), scale=scale)


def draw_ellipse(ax, M, centre, scale: float = 1.0, **style):
    """The ellipse {x : (x − c)ᵀ M (x − c) ≤ scale²} of a 2 x 2 symmetric positive definite ``M`` (e.g. a
    manipulability ellipsoid's translational part), drawn as an outline at ``centre``."""
    _checked_shape(ax, M, centre, scale)
    M = np.array(M, dtype=float)
    if M.shape != (2, 2) or not np.allclose(M, M.T) or np.linalg.eigvalsh(M).min() <= 0:
        raise InputError(f"M: expected a symmetric positive definite 2 x 2 matrix, got {M.tolist()}")
    w, V = np.linalg.eigh(M)
    t = np.linspace(0, 2 * np.pi, 120)
    pts = V @ (scale / np.sqrt(w)[:, None] * np.vstack([np.cos(t), np.sin(t)]))
    c = np.array([_f(x) for x in centre], dtype=float)
    style = {"color": COLORS["motion"], "lw": 1.4, **style}
    return ax.plot(c[0] + pts[0], c[1] + pts[1], **style)[0]


def draw_wrench_space(grasp: Grasp, mu, ax=None, kind: str = "L1", edges: int = 8, rho=None) -> dict:
    """The slice m_z = 0 of a planar grasp's wrench space (the forces it resists with no moment) and
    the slice of the Ferrari–Canny ball, a circle of radius ε (:mod:`graspsym.grasping.quality`)."""
    from scipy.spatial import ConvexHull, HalfspaceIntersection

    from ...grasping import quality
    if not isinstance(grasp, Grasp) or not grasp.planar:
        raise InputError(f"grasp: draw_wrench_space draws planar grasps (a slice of the 3-D wrench space), "
                         f"got {grasp!r}")
    _checked_ax(ax)
    hull = quality.wrench_space(grasp, mu, edges=edges, kind=kind, rho=rho)
    ax = _ax(ax)
    eps = quality.epsilon(hull)                              # from the same hull: Qhull runs once
    drawn = {"hull": hull, "eps": eps, "slice": None, "ball": None}
    if hull is not None:
        planes = hull.equations[:, [0, 1, 3]]                 # n·(f_x, f_y, 0) + b ≤ 0
        inside = np.zeros(2) if eps > 0 else hull.points[hull.vertices][:, :2].mean(axis=0)
        try:
            corners = HalfspaceIntersection(planes, inside).intersections
            ring = corners[ConvexHull(corners).vertices]
            drawn["slice"] = ax.fill(ring[:, 0], ring[:, 1], color=COLORS["object"], alpha=0.6, ec="#555555", lw=0.8,
                                     label="wrench space, $m_z = 0$")[0]
        except Exception:                                    # pragma: no cover - an empty or flat slice
            pass
    if eps > 0:
        t = np.linspace(0, 2 * np.pi, 100)
        drawn["ball"] = ax.plot(eps * np.cos(t), eps * np.sin(t), color=COLORS["normal"], lw=1.2,
                                label=r"$\varepsilon$ ball")[0]
    ax.plot([0], [0], "+", color="#333333", ms=6)
    ax.set_aspect("equal")
    ax.set_xlabel("$f_x$")
    ax.set_ylabel("$f_y$")
    return drawn


def plot_measure(M, q, at=None, span=(0, 2 * sp.pi), measure: str = "sigma_min", ax=None, samples: int = 400) -> dict:
    """A quality measure of the symbolic matrix ``M`` (a grasp's G, J or a finger's block) over the
    angle ``q``, with the configurations where M loses rank marked (exact, from
    :func:`graspsym.kinematics.mobility.singular_set`, repeated with period 2π across ``span``).

    ``at``: values for M's other symbols; ``measure``: ``"sigma_min"`` or ``"isotropy"``.
    Returns ``{"line", "singular": [exact angles], "marks"}``.
    """
    from ...kinematics.mobility import singular_set
    if measure not in ("sigma_min", "isotropy"):
        raise InputError(f"measure: expected 'sigma_min' or 'isotropy', got {measure!r}")
    _checked_ax(ax), as_positive_int(samples, "samples")
    if not isinstance(span, (list, tuple)) or len(span) != 2:
        raise InputTypeError(f"span: expected two angles (lo, hi), got {describe(span)}")
    M = matrix_of(M, "M").subs(as_values(at or {}, "at"))       # (strings refused: never parsed)
    if not isinstance(q, sp.Symbol):
        raise InputTypeError(f"q: expected the SymPy symbol of an angle, got {q!r}")
    rest = M.free_symbols - {q}
    if rest:
        raise InputError(f"at: give values for every symbol but q; still free: {sorted(map(str, rest))}")
    lo, hi = (as_expr(x, f"span[{k}]") for k, x in enumerate(span))
    generic, conds = singular_set(M)
    roots = set()
    for cond in conds:
        if cond.singular and set(cond.substitution) == {q}:
            base = cond.substitution[q]
            k0 = int(np.floor(float((lo - base) / (2 * sp.pi))))
            for k in range(k0, k0 + int(np.ceil(float((hi - lo) / (2 * sp.pi)))) + 2):
                x = base + 2 * k * sp.pi
                if lo <= x <= hi:
                    roots.add(x)
    roots = sorted(roots, key=float)
    from ...numeric.evaluate import lambdify_args
    args, entries = lambdify_args(M, [q])          # q by position: no name from M reaches the generated code
    f = sp.lambdify(args, sp.Matrix(M.rows, M.cols, entries), modules="numpy")
    xs = np.linspace(float(lo), float(hi), samples)

    def value(x):
        s = np.linalg.svd(np.array(f(x), float), compute_uv=False)
        return s.min() if measure == "sigma_min" else (s.min() / s.max() if s.max() > 0 else 0.0)
    ax = _ax(ax)
    line = ax.plot(xs, [value(x) for x in xs], color=COLORS["link"])[0]
    marks = [ax.axvline(float(r), color=COLORS["normal"], ls="--", lw=1) for r in roots]
    ax.set_xlabel(f"${sp.latex(q)}$")
    ax.set_ylabel(r"$\sigma_{min}$" if measure == "sigma_min" else r"$\sigma_{min}/\sigma_{max}$")
    ticks = sorted({float(lo), float(hi), *map(float, roots)})
    if all((sp.nsimplify(t / np.pi, rational=True, tolerance=1e-12)).q <= 4 for t in ticks):
        ax.set_xticks(ticks, [f"${sp.latex(sp.nsimplify(t / np.pi, rational=True, tolerance=1e-12) * sp.pi)}$"
                              for t in ticks])
    return {"line": line, "singular": roots, "marks": marks}


def draw_ellipsoid(ax, M, centre, scale: float = 1.0, **style):
    """The ellipsoid {x : (x − c)ᵀ M (x − c) ≤ scale²} of a 3 x 3 symmetric positive definite ``M`` (e.g. the
    translational shadow of a spatial manipulability ellipsoid), as a wire frame at ``centre`` on 3-D axes.

    With a ``label`` the ellipsoid joins the axes' legend (the one :func:`draw_spatial` drew, if any)."""
    _checked_shape(ax, M, centre, scale, three_d=True)
    M = np.array(M, dtype=float)
    if M.shape != (3, 3) or not np.allclose(M, M.T) or np.linalg.eigvalsh(M).min() <= 0:
        raise InputError(f"M: expected a symmetric positive definite 3 x 3 matrix, got {M.tolist()}")
    w, V = np.linalg.eigh(M)
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 25), np.linspace(0, np.pi, 13))
    unit = np.stack([np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v)])          # 3 x 13 x 25
    pts = np.einsum("ij,jkl->ikl", V @ np.diag(scale / np.sqrt(w)), unit)
    c = np.array([_f(x) for x in centre], dtype=float)
    style = {"color": COLORS["motion"], "lw": 0.6, **style}
    wire = ax.plot_wireframe(c[0] + pts[0], c[1] + pts[1], c[2] + pts[2], **style)
    old = ax.get_legend()
    if style.get("label") and old is not None:      # the legend's entries and this one, above the axes (clear of the scene)
        from matplotlib.lines import Line2D
        swatch = Line2D([], [], color=style["color"], lw=1.5, label=style["label"])    # the wire itself is too faint
        ax.legend(handles=list(old.legend_handles) + [swatch], loc="lower center", bbox_to_anchor=(0.5, 0.98),
                  frameon=False, fontsize=old.get_texts()[0].get_fontsize(), borderaxespad=0.0)
    return wire
