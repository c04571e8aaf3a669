"""The design question: for which values of one curvature parameter (a fingertip radius, say) is the
object immobilised?

The contact geometry (points, normals) is numeric, so the first-order free motions M and the
equilibrium multipliers do not depend on the parameter s; the relative curvature form P(s) does,
rationally.  Its inertia, and the contacts' consistency (K_obj + K_fgr ≻ 0), can change only where
a denominator, det P(s) (or, for dim M = 1, each P_j(s)) or a leading minor of K_obj + K_fgr
vanishes.  :func:`immobility_range` isolates the real roots of those polynomials exactly
(:func:`graspsym.algebra.definite.sign_cells`), decides each open cell at a rational sample with
:func:`graspsym.immobilisation.immobility` (what holds there holds on the whole cell), and each root
by substituting it exactly (rationals and quadratic surds; a root of higher degree is reported
undecided by this routine, not guessed).  With a cone of multipliers of two or more directions and
dim M ≥ 2 the cells would need a projection in (s, t) as well, and the question is refused.

>>> import sympy as sp
>>> from graspsym import Surface, models
>>> R = sp.Symbol("R", positive=True)
>>> rng = immobility_range(models.ellipse_pinch(Surface.hollow(R)), R)
>>> rng.where("immobilised at second order")
Interval.open(1/2, 2)
"""
from __future__ import annotations

import sympy as sp
from sympy.printing.defaults import Printable

from .._checks import ReadOnly, describe
from ..algebra import nullspace
from ..algebra.definite import Cell, leading_minors, sign_cells
from ..algebra.lp import feasible
from ..errors import InputError, InputTypeError, NotDecidable
from .grasp import Grasp
from .second_order import hessians, normal_wrenches

__all__ = ["ImmobilityRange", "immobility_range"]

INCONSISTENT = "inconsistent (the surfaces would overlap)"
#: K_obj + K_fgr singular and not indefinite: the finger fits the object (a cup of the tip's own radius), they
#: touch along a curve, and the second-order model of a contact at a point does not apply
CONFORMING = "conforming (the surfaces fit: second order does not apply)"


class ImmobilityRange(ReadOnly, Printable):
    """The verdict of :func:`~graspsym.immobilisation.immobility` over the range of one parameter.

    ``pieces``: list of ``(Cell, verdict)`` in increasing order, a verdict being an
    :class:`~graspsym.immobilisation.Immobilisation`, :data:`INCONSISTENT`, :data:`CONFORMING`, or None (a root
    not decided here).
    """

    def __init__(self, grasp, symbol, pieces):
        self.grasp, self.symbol, self.pieces = grasp, symbol, tuple(pieces)
        self._freeze()

    def where(self, verdict) -> sp.Set:
        """The set of values with this verdict (an Immobilisation or its text), as a SymPy set."""
        text = str(verdict)
        parts = []
        for cell, v in self.pieces:
            if str(v) == text:
                parts.append(sp.FiniteSet(cell.sample) if cell.kind == "point" else
                             sp.Interval.open(-sp.oo if cell.lower is None else cell.lower,
                                              sp.oo if cell.upper is None else cell.upper))
        return sp.Union(*parts) if parts else sp.EmptySet

    def rows(self) -> list:
        """``[value or interval (text), verdict (text)]``, one per piece."""
        s = self.symbol
        out = []
        for cell, v in self.pieces:
            if cell.kind == "point":
                where = f"{s} = {cell.sample}"
            else:
                lo = "" if cell.lower is None else f"{cell.lower} < "
                hi = "" if cell.upper is None else f" < {cell.upper}"
                where = f"{lo}{s}{hi}"
            out.append([where, "not decided here" if v is None else str(v)])
        return out

    def _sympystr(self, printer) -> str:
        return "\n".join(f"{a}: {b}" for a, b in self.rows())

    def _latex(self, printer) -> str:
        s = printer.doprint(self.symbol)
        lines = []
        for cell, v in self.pieces:
            if cell.kind == "point":
                where = r"%s = %s" % (s, printer.doprint(cell.sample))
            else:
                lo = "" if cell.lower is None else printer.doprint(cell.lower) + " < "
                hi = "" if cell.upper is None else " < " + printer.doprint(cell.upper)
                where = lo + s + hi
            lines.append(r"%s & \text{%s}" % (where, "not decided here" if v is None else v))
        return r"\begin{array}{ll}" + r"\\ ".join(lines) + r"\end{array}"


def immobility_range(grasp: Grasp, symbol) -> ImmobilityRange:
    """Immobilised, escaping or undecided, over every value of one curvature parameter ``symbol``.

    Parameters
    ----------
    grasp : Grasp — exact numeric contact geometry; the curvatures may depend on ``symbol`` alone
    symbol : Symbol — declared ``positive=True`` for a radius (the range is then s > 0)

    Returns
    -------
    ImmobilityRange — the exact cells of the parameter line, each with its verdict.
    """
    from .immobilisation import _rays, immobility
    if not isinstance(grasp, Grasp):
        raise InputTypeError(f"grasp: expected a Grasp, got {describe(grasp)}")
    if not isinstance(symbol, sp.Symbol):
        raise InputTypeError(f"symbol: expected a SymPy Symbol, got {describe(symbol)}")
    if grasp.G.free_symbols:
        raise InputError(f"grasp: the contact geometry has the symbols {sorted(map(str, grasp.G.free_symbols))}; "
                         "immobility_range varies one curvature, with points and normals numeric")
    H = hessians(grasp)
    others = set().union(*[h.free_symbols for h in H]) - {symbol}
    if others:
        raise InputError(f"grasp: the curvatures depend on {sorted(map(str, others))} besides {symbol}; substitute them")
    polys = _consistency_polys(grasp, symbol)
    W = normal_wrenches(grasp)
    basis = nullspace(W.T).basis
    if basis and len(basis) < W.rows:
        polys += _form_polys(H, W, basis, symbol, _rays)
    lower = sp.Integer(0) if symbol.is_nonnegative else None
    upper = sp.Integer(0) if symbol.is_nonpositive else None
    pieces = [(cell, _verdict(grasp, symbol, cell, immobility)) for cell in sign_cells(polys, symbol, lower, upper)]
    return ImmobilityRange(grasp, symbol, pieces)


def _numerators_denominators(exprs, symbol) -> list:
    out = []
    for e in exprs:
        n, d = sp.fraction(sp.cancel(sp.together(e)))
        out += [p for p in (n, d) if sp.sympify(p).has(symbol)]
    return out


def _consistency_polys(grasp, symbol) -> list:
    exprs = []
    for c in grasp.contacts:
        forms = c.curvature_forms()
        if forms is None:
            continue
        KB, KA = forms
        exprs += [x for K in (KB, KA) if K is not None for x in K]
        if KB is not None and KA is not None:
            exprs += leading_minors(KB + KA)
    return _numerators_denominators(exprs, symbol)


def _form_polys(H, W, basis, symbol, rays_of) -> list:
    """The polynomials whose roots may change the second-order verdict: det P(s) and the entries'
    denominators (dim M = 1: every P_j(s))."""
    from .immobilisation import _form
    from .squeeze import _squeeze
    if _squeeze(sp.eye(W.cols), W)[0] is None:
        if feasible(sp.Matrix.vstack(W, sp.ones(1, W.cols)), [0] * W.rows + [1]).feasible:
            raise NotDecidable("grasp: some contact carries no force in any equilibrium; immobility_range needs "
                               "every contact to carry force (call immobility() at values of the parameter)")
        return []                              # no equilibrium at all: it escapes at first order, whatever s
    rays = rays_of(W)
    B = sp.Matrix.hstack(*[sp.Matrix(b) for b in basis])
    forms = [_form(H, lam, B) for lam in rays]
    if B.cols == 1:
        return _numerators_denominators([f[0, 0] for f in forms], symbol)
    if len(rays) > 1:
        raise NotDecidable(f"grasp: the equilibrium multipliers form a cone with {len(rays)} extreme rays and the "
                           f"first-order free motions are {B.cols}-dimensional: the verdict over {symbol} would need "
                           "a projection in two parameters, which is not done here; substitute values of "
                           f"{symbol} and call immobility()")
    P = forms[0]
    return _numerators_denominators(list(P) + [P.det(method="berkowitz")], symbol)


def _verdict(grasp, symbol, cell: Cell, immobility):
    value = cell.sample
    if isinstance(value, sp.CRootOf) or value.has(sp.CRootOf):
        return None
    try:                                       # the contacts rebuilt (their checks run again); the outline kept
        g = Grasp(grasp.hand, [c.subs({symbol: value}) for c in grasp.contacts],
                  p=grasp.p[:2 if grasp.planar else 3, :], shape=grasp.shape, name=grasp.name)
    except InputError:
        return _inconsistency(grasp, symbol, value)
    try:
        return immobility(g).verdict
    except NotDecidable:
        return None


def _inconsistency(grasp, symbol, value) -> str:
    """Why the contacts at ``value`` are refused: some K_obj + K_fgr indefinite (the surfaces overlap), or
    only singular (a finger fits its object exactly: :data:`CONFORMING`)."""
    singular = False
    for c in grasp.contacts:
        forms = c.curvature_forms()
        if forms is None or forms[0] is None or forms[1] is None:
            continue
        for m in leading_minors(forms[0] + forms[1]):
            m = sp.cancel(sp.sympify(m).subs(symbol, value))
            if m.is_negative:
                return INCONSISTENT
            singular = singular or m.is_zero
    return CONFORMING if singular else INCONSISTENT
