"""A slider view for class: move the joint angles, watch the figure, the ranks and the classes follow.

``explore(system)`` takes a planar mechanism or grasp whose geometry has
symbols (joint angles, positions).  Each symbol gets a slider; each move
redraws the system at those values, computes the ranks numerically (SVD) and
flags the configuration when a rank drops below the generic one — a singular
configuration, found as you move into it.  It needs ``ipywidgets`` (the
``notebooks`` extra) and a live kernel: the lecture notebooks tag the cell
``interactive`` (left out of the handouts) and ``nbval-skip``; without
ipywidgets it draws the system once at the given values.

``frames(system, values, ranges)`` is the same view without a kernel: the
figure drawn at evenly spaced values of each symbol (the others held at
``values``), each frame with its reading, as self-contained HTML whose slider
switches the precomputed SVG frames and marks the singular ones.  The course
website shows it where a notebook calls ``explore`` (``GRASPSYM_EXPLORE=frames``
makes ``explore`` return it).
"""
from __future__ import annotations

import html
import io
import os

import numpy as np
import sympy as sp

from .._checks import as_real, describe
from ..errors import InputError, InputTypeError
from ..algebra import rank
from ..grasping.analysis import analyze
from ..grasping.grasp import Grasp
from ..kinematics.mechanism import Mechanism
from ..numeric.evaluate import numeric_rank

__all__ = ["explore", "reading", "frames", "FrameStrip"]


def reading(system, values: dict) -> dict:
    """Ranks at ``values`` (numeric), the generic ranks, and whether the configuration is singular."""
    if values is None:
        raise InputTypeError("values: expected a dict {symbol: number}, got None")
    _checked_at(values, "values")
    if isinstance(system, Mechanism):
        A = system.constraint_matrix()
        at = A.subs(values)
        here, generic = numeric_rank(at)[0], rank(A)
        return {"mobility": A.cols - here, "generic mobility": A.cols - generic, "singular": here < generic}
    if isinstance(system, Grasp):
        measured = analyze(system.at({k: sp.Float(v) for k, v in values.items()}))
        generic = {name: rank(M) for name, M in (("G", system.G), ("J", system.J), ("A", system.A))}
        here = {"G": measured.rank_G, "J": measured.rank_J, "A": measured.rank_A}
        return {"ranks": here, "generic ranks": generic, "classes": measured.classes,
                "singular": any(here[k] < generic[k] for k in here)}
    raise InputTypeError(f"system: expected a Mechanism or a Grasp, got {type(system).__name__}")


def explore(system, values: dict | None = None, ranges: dict | None = None):
    """Sliders for the symbols of a planar ``system``; returns the widget (or draws once without ipywidgets)."""
    import matplotlib.pyplot as plt
    if os.environ.get("GRASPSYM_EXPLORE") == "frames":      # the website: no kernel behind the page
        return frames(system, values, ranges)
    symbols, values, ranges = _sliders(system, values, ranges)

    def draw(**kw):
        _figure(system, {s: kw[str(s)] for s in symbols})
        plt.show()

    try:
        import ipywidgets as w
    except ImportError:
        draw(**{str(s): v for s, v in values.items()})
        return None
    sliders = {str(s): w.FloatSlider(value=values[s], min=ranges.get(s, (-np.pi, np.pi))[0],
                                     max=ranges.get(s, (-np.pi, np.pi))[1], step=0.01, description=str(s))
               for s in symbols}
    return w.interactive(draw, **sliders)


def _sliders(system, values, ranges):
    """The system's symbols (sorted by name), their starting values and slider ranges."""
    if not isinstance(system, (Mechanism, Grasp)):
        raise InputTypeError(f"system: expected a Mechanism or a Grasp, got {type(system).__name__}")
    A = system.constraint_matrix() if isinstance(system, Mechanism) else system.A
    symbols = sorted(A.free_symbols, key=str)
    _checked_at(values, "values", symbols), _checked_at(ranges, "ranges", symbols, pairs=True)
    values = {s: float((values or {}).get(s, 0.4)) for s in symbols}
    return symbols, values, {s: (ranges or {}).get(s, (-np.pi, np.pi)) for s in symbols}


def _checked_at(given, name: str, symbols=None, pairs: bool = False) -> None:
    """``values`` ({symbol: number}) or ``ranges`` ({symbol: (lo, hi)}), None too: keys SymPy symbols, among
    ``symbols`` when given (another would be ignored without a word), values real numbers."""
    if given is None:
        return
    if not isinstance(given, dict):
        raise InputTypeError(f"{name}: expected a dict {{symbol: {'(lo, hi)' if pairs else 'number'}}}, "
                             f"got {describe(given)}")
    for k, v in given.items():
        if not isinstance(k, sp.Symbol):
            raise InputTypeError(f"{name}: keys must be SymPy symbols, got {describe(k)}")
        if symbols is not None and k not in symbols:
            raise InputError(f"{name}: {describe(k)} is not a symbol of the system; its symbols: "
                             f"{[str(s) for s in symbols]}")
        if not pairs:
            as_real(v, f"{name}[{k}]")
        elif not isinstance(v, (list, tuple)) or len(v) != 2:
            raise InputTypeError(f"{name}[{k}]: expected a range (lo, hi), got {describe(v)}")
        else:
            as_real(v[0], f"{name}[{k}][0]"), as_real(v[1], f"{name}[{k}][1]")


def _figure(system, at: dict):
    """The system drawn at numeric values, titled with its reading; returns (figure, reading)."""
    from . import plotting
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(4.5, 3))
    if isinstance(system, Mechanism):
        plotting.draw_mechanism(_mechanism_at(system, at), ax=ax)
    else:
        plotting.draw_grasp(system.at({k: sp.Float(v) for k, v in at.items()}), ax=ax)
    r = reading(system, at)
    ax.set_title(("SINGULAR: " if r["singular"] else "") + ", ".join(f"{k} {v}" for k, v in r.items()
                                                                    if k != "singular"), fontsize=8)
    return fig, r


class FrameStrip:
    """Precomputed frames of a slider view: ``frames[name]`` is a list of ``(value, svg, singular)``.

    Displays itself as HTML (one ``<input type=range>`` per symbol and a few lines of JavaScript that
    show the frame under the slider); the singular frames are listed beside the slider and marked."""

    def __init__(self, frames: dict, values: dict):
        self.frames, self.values = frames, values

    def singular(self, name: str) -> list:
        """The slider values of ``name`` at which the configuration is singular."""
        return [v for v, _svg, sing in self.frames[name] if sing]

    def _repr_html_(self) -> str:
        parts = ['<div class="gs-frames">']
        for name, strip in self.frames.items():
            start = min(range(len(strip)), key=lambda k: abs(strip[k][0] - self.values[name]))
            sing = ", ".join(f"{v:.2f}" for v, _s, flag in strip if flag) or "none in this range"
            label = html.escape(name)
            parts.append(f'<div class="gs-strip"><label>Drag {label}: <input type="range" min="0" '
                         f'max="{len(strip) - 1}" value="{start}" step="1" oninput="'
                         "var f=this.closest('.gs-strip').querySelectorAll('.gs-frame');"
                         "for(var k=0;k<f.length;k++){f[k].style.display=(k==this.value)?'block':'none';}"
                         "this.nextElementSibling.textContent=f[this.value].dataset.value;"
                         f'"><output>{strip[start][0]:.2f}</output></label>'
                         f'<p class="gs-singular">Singular at {label} = {sing}.</p>')
            for k, (v, svg, flag) in enumerate(strip):
                shown = "block" if k == start else "none"
                mark = " gs-singular-frame" if flag else ""
                parts.append(f'<div class="gs-frame{mark}" data-value="{v:.2f}" style="display:{shown}">{svg}</div>')
            parts.append("</div>")
        return "".join(parts + ["</div>"])


def frames(system, values: dict | None = None, ranges: dict | None = None, n: int = 25) -> FrameStrip:
    """The slider view of :func:`explore` precomputed: ``n`` frames per symbol over its range (default
    (−π, π)), the other symbols at ``values``; each frame an SVG with its reading, singular ones marked.

    >>> import sympy as sp
    >>> from graspsym.teaching import models
    >>> x, y = sp.symbols("x y")
    >>> strip = frames(models.three_bar((x, y), 2), {x: 1.0, y: 0.3}, n=5)
    >>> [round(v, 2) for v in strip.singular("y")]
    [0.0]
    """
    import matplotlib.pyplot as plt
    if not isinstance(n, int) or isinstance(n, bool) or not 2 <= n <= 200:
        raise InputTypeError(f"n: expected an integer number of frames from 2 to 200, got {n!r}")
    symbols, values, ranges = _sliders(system, values, ranges)
    out = {}
    for s in symbols:
        strip = []
        for v in np.linspace(*ranges[s], n):
            fig, r = _figure(system, {**values, s: float(v)})
            buf = io.StringIO()
            fig.savefig(buf, format="svg", bbox_inches="tight")
            plt.close(fig)
            svg = buf.getvalue()
            strip.append((float(v), svg[svg.index("<svg"):], bool(r["singular"])))
        out[str(s)] = strip
    return FrameStrip(out, {str(s): v for s, v in values.items()})


def _mechanism_at(m: Mechanism, values: dict) -> Mechanism:
    """The same mechanism with its joints' geometry at numeric values (for drawing)."""
    out = Mechanism(planar=m.planar, bodies=m.bodies[1:], name=m.name)
    for j in m.joints:
        geom = {}
        if j.contact is None:
            geom["point"] = tuple(sp.Float(sp.sympify(x, strict=True).subs(values)) for x in j.point[: 2 if m.planar else 3])
        else:
            geom["point"] = tuple(sp.Float(sp.sympify(x, strict=True).subs(values)) for x in j.contact.point())
            geom["normal"] = tuple(sp.Float(sp.sympify(x, strict=True).subs(values)) for x in j.contact.normal())
        if j.axis is not None and not isinstance(j.axis, tuple):
            geom["axis"] = tuple(sp.Float(sp.sympify(x, strict=True).subs(values)) for x in j.axis[: 2 if m.planar else 3])
        out.add_joint(j.kind, j.a, j.b, **geom)
    return out
