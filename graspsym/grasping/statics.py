"""Contact forces and statics: G λ = −w_ext for the object, τ = Jᵀ λ for the hand.

λ stacks the contact forces contact by contact, each in its frame {C_i} with the
components ``H_i`` selects (:mod:`graspsym.grasping.cones` names them: f_n, f_t, f_o, m_n;
f_n pushes into the object).  ``G λ`` is the wrench the contacts apply to the
object at p, so equilibrium under an external wrench ``w_ext`` (gravity, a load)
is ``G λ = −w_ext``, and the joints hold it with ``τ = Jᵀ λ`` (duality of
``v_hnd = J q̇`` and ``v_obj = Gᵀ ν``; Prattichizzo & Trinkle, Handbook ch. "Grasping").

Every solution is ``λ = λ_p + N(G) y``: the particular part ``λ_p = −G⁺ w_ext``
(the least-norm one, orthogonal to N(G)) plus any internal force (contact forces
that balance each other).  The coefficients y are measured in force: the internal
forces are written ``d_1, …, d_k`` with unit normal force at one contact each (and
none at the others so chosen), so that ``y_k`` is the normal force ``d_k`` adds there
(:attr:`Equilibrium.directions`, :attr:`Equilibrium.measures`).  When ``w_ext`` is
outside the range of G no contact force balances it; then a twist ν ∈ N(Gᵀ) with
νᵀ w_ext ≠ 0 shows why: the contacts cannot resist the motion ν along which the load
does work.  :func:`least_squeeze` gives the least squeeze that holds a load inside the
friction cones (one internal force), as the contacts' normal forces.

>>> from graspsym import models
>>> eq = equilibrium(models.two_finger_disk("HF"), (0, -1, 0))      # unit weight on the disk
>>> eq.balanced, eq.particular.T, [v.T for v in eq.directions]
(True, Matrix([[0, 1/2, 0, -1/2]]), [Matrix([[1, 0, 1, 0]])])
>>> eq.measures                                     # y is the normal force of both fingers
[['f_n,1', 'f_n,2']]
>>> (eq.grasp.G * eq.particular).T                                   # = −w_ext: friction lifts it
Matrix([[0, 1, 0]])
"""
from __future__ import annotations

import numpy as np
import sympy as sp
from sympy.printing.defaults import Printable

from .._checks import ReadOnly, as_vector, describe
from ..algebra import nullspace, rank, reduce_trig
from ..algebra.entries import has_floats
from ..printing.display import common_factor
from ..printing.printers import latex
from ..errors import InputError, InputTypeError, InternalError
from .grasp import Grasp
from .squeeze import _offsets
from ..numeric.evaluate import _as_floats, numeric_nullspace

__all__ = ["Equilibrium", "equilibrium", "force_labels", "joint_torques", "LeastSqueeze", "least_squeeze"]


def _grasp(grasp) -> None:
    if not isinstance(grasp, Grasp):
        raise InputTypeError(f"grasp: expected a Grasp, got {describe(grasp)}")


def _column(value, n: int, name: str, what: str) -> sp.Matrix:
    """``value`` as a column of ``n`` entries (list, tuple, vector or 1-D array), each checked by as_expr
    (no strings, NaN or ∞); ``what`` names the components in the length message."""
    if isinstance(value, sp.MatrixBase) and 1 in value.shape or isinstance(value, (list, tuple)) or \
            isinstance(value, np.ndarray) and value.ndim == 1:
        if len(value) != n:
            raise InputError(f"{name}: expected {what}, got {len(value)} components: {describe(value)}")
        return as_vector(value, name, (n,)) if n else sp.zeros(0, 1)
    raise InputTypeError(f"{name}: expected {what} (a list, tuple or sympy.Matrix), got {describe(value)}")


def force_labels(grasp: Grasp) -> list:
    """The names of λ's components in order: ``f_n,1``, ``f_t,1``, … (text) — contacts numbered from 1."""
    _grasp(grasp)
    names = ("f_n", "f_t", "m_o") if grasp.planar else ("f_n", "f_t", "f_o", "m_n", "m_t", "m_o")
    return [f"{names[k]},{i + 1}" for i, c in enumerate(grasp.contacts) for k in range(c.l)]


def _wrench(grasp: Grasp, w_ext) -> sp.Matrix:
    d = grasp.G.rows
    return _column(w_ext, d, "w_ext", f"an object wrench of {d} components "
                   f"({'(f_x, f_y, m_z)' if grasp.planar else '(f_x, f_y, f_z, m_x, m_y, m_z)'} at p)")


class Equilibrium(ReadOnly, Printable):
    """All contact forces that hold the object under ``w_ext``: ``λ = particular + Σ directions[k] · y_k``.

    Attributes
    ----------
    w_ext : d x 1 Matrix — the external wrench at p (d = 3 planar, 6 spatial)
    balanced : bool — whether some λ gives G λ = −w_ext
    particular : Matrix (len λ x 1) or None — λ_p = −G⁺ w_ext, orthogonal to N(G)
    internal : Nullspace — N(G), the internal forces
    directions : list of Matrix — a basis of N(G) measured in force: d_k has a unit normal force at the
        contact ``pivots[k]`` names and none at the other pivots, so y_k is the normal force d_k adds there
        (a tangential component or a torsion when no normal force is left to measure by)
    pivots : list of int — the component of λ each y_k measures (indices into λ)
    measures : list of list of str — per y_k, the components of λ that y_k increases one for one
        (``["f_n,1", "f_n,2"]``: a squeeze pushing equally at both contacts)
    escape : Matrix or None — when not balanced, ν ∈ N(Gᵀ) with νᵀ w_ext ≠ 0
    labels : list of str — the components of λ
    """

    def __init__(self, grasp, w_ext, balanced, particular, internal, escape):
        self.grasp, self.w_ext, self.balanced = grasp, w_ext, balanced
        self.particular, self.internal, self.escape = particular, internal, escape
        self.labels = force_labels(grasp)
        self.directions, self.pivots = _in_force(grasp, internal.basis)
        self.measures = [[self.labels[i] for i in _measured_by(self.directions, k)]
                         for k in range(len(self.directions))]
        self._freeze()

    def _names(self) -> list:
        k = len(self.directions)
        return ["y"] if k == 1 else [f"y_{j + 1}" for j in range(k)]

    def general(self, y=None) -> sp.Matrix:
        """λ_p + Σ d_k y_k for the coefficients ``y`` (default: the symbol y, or y_1 … y_k), d_k the
        :attr:`directions` (each y_k a normal force)."""
        if not self.balanced:
            raise InputError("the load is not balanced by any contact force (see .escape)")
        k = self.internal.nullity
        if y is None:
            y = sp.symbols(" ".join(self._names()), seq=True) if k else []
        y = list(_column(y, k, "y", f"{k} coefficients (one per internal force)"))
        lam = self.particular
        for yk, v in zip(y, self.directions):
            lam = lam + yk * v
        return lam

    def _sympystr(self, printer) -> str:
        if not self.balanced:
            return (f"no contact force balances w_ext = {printer.doprint(list(self.w_ext))}: "
                    f"the contacts do not resist the twist ν = {printer.doprint(list(self.escape))}")
        k = self.internal.nullity
        return (f"λ = λ_p + N(G) y, λ_p = {printer.doprint(list(self.particular))} "
                f"({', '.join(self.labels)}); {k} internal force{'s' if k != 1 else ''}")

    def _latex(self, printer) -> str:
        if not self.balanced:
            return (r"\text{no contact force balances } w_{ext}:\ \text{the contacts do not resist } \nu = %s"
                    % latex(self.escape.T))
        parts = [] if all(e == 0 for e in self.particular) else [_factored(self.particular)]
        for v, y in zip(self.directions, self._names()):
            parts.append(r"%s\,%s" % (_factored(v), _sub(y)))
        line = r"\lambda = " + (" + ".join(parts) if parts else "0")
        said = self._what_y_is()
        return line if not said else r"\begin{gathered}%s \\ %s\end{gathered}" % (line, said)

    def _what_y_is(self) -> str:
        """``y = f_{n,1} = f_{n,2}``: each y_k as the contact forces it adds to (less λ_p's share), one line."""
        out = []
        for y, idx in zip(self._names(), [_measured_by(self.directions, k) for k in range(len(self.directions))]):
            sides = []
            for i in idx:
                force = _label_latex(self.labels[i])
                base = self.particular[i]
                sides.append(force if base == 0 else latex(sp.Symbol(force) - base))
            if sides:
                out.append(" = ".join([_sub(y)] + sides))
        return r",\qquad ".join(out)


def _sub(name: str) -> str:
    """``y_1`` as LaTeX ``y_{1}``."""
    head, _, tail = name.partition("_")
    return head if not tail else "%s_{%s}" % (head, tail)


def _label_latex(label: str) -> str:
    """A component's label as LaTeX: ``f_n,1`` → ``f_{n,1}``, ``m_n,2`` → ``m_{n,2}``."""
    head, _, tail = label.partition("_")
    return "%s_{%s}" % (head, tail)


def _in_force(grasp: Grasp, basis) -> tuple:
    """A basis of the span of ``basis`` measured in force, and the component each coefficient measures.

    Pivot components are chosen greedily, the contacts' normal forces first (contact by contact), then
    the other components in order, keeping those that raise the rank of the chosen rows; the basis is
    then the dual one, ``D = B P⁻¹`` (P the chosen rows), so that d_k is 1 at its own pivot and 0 at
    the others.  A basis with symbols or floats is kept as it is (its pivots could vanish or be noise).
    """
    basis = list(basis)
    if not basis:
        return [], []
    B = sp.Matrix.hstack(*basis)
    if B.free_symbols or has_floats(B):
        pivots = [next(i for i in range(B.rows) if v[i] != 0) for v in basis]
        return basis, pivots
    normals = _offsets(grasp)
    order = normals + [i for i in range(B.rows) if i not in normals]
    cols, pivots = list(range(B.cols)), []
    for i in order:
        if rank(B.extract(pivots + [i], cols)) == len(pivots) + 1:
            pivots.append(i)
        if len(pivots) == B.cols:
            break
    P = B.extract(pivots, cols)
    D = (B * P.inv()).applyfunc(lambda e: sp.radsimp(e) if e != 0 else e)
    return [D[:, k] for k in range(D.cols)], pivots


def _measured_by(directions, k: int) -> list:
    """The components that y_k changes one for one and no other y changes: d_k = 1 there, d_j = 0."""
    if not directions:
        return []
    return [i for i in range(directions[k].rows)
            if directions[k][i] == 1 and all(directions[j][i] == 0 for j in range(len(directions)) if j != k)]


def _factored(v) -> str:
    """A column with its common factor in front, as a textbook writes it: (g m/8)[−7, √3, …]ᵀ."""
    c, w = common_factor(v)
    if c == 1:
        return latex(w)
    head = latex(c)
    return (r"\left(%s\right)" % head if isinstance(c, sp.Add) else head) + r"\," + latex(w)


def equilibrium(grasp: Grasp, w_ext) -> Equilibrium:
    """Contact forces in equilibrium with the external wrench ``w_ext`` (G λ = −w_ext).

    Exact for exact grasps (``w_ext`` may hold symbols such as a weight m g), numeric
    (SVD, pseudo-inverse) for measured ones.  The particular part is the least-norm
    solution: λ_p = Gᵀ z with G Gᵀ z = −w_ext, solved exactly as a nullspace.
    """
    _grasp(grasp)
    w = _wrench(grasp, w_ext)
    G = grasp.G
    if has_floats(G) or has_floats(w):
        return _numeric(grasp, G, w)
    NG = nullspace(G)
    NGT = nullspace(G.T)
    for v in NGT.basis:                                     # w must be orthogonal to N(Gᵀ)
        work = reduce_trig((v.T * w)[0])
        if work != 0:
            return Equilibrium(grasp, w, False, None, NG, v)
    GGt = G * G.T
    aug = nullspace(GGt.row_join(w))
    sol = next((v for v in aug.basis if reduce_trig(v[-1]) != 0), None)
    if sol is None:
        raise InternalError("a wrench orthogonal to N(Gᵀ) has no least-norm solution")
    z = sol[:-1, :]
    t = sol[-1]
    lam = (G.T * z).applyfunc(lambda e: sp.cancel(reduce_trig(e / t)) if e != 0 else e)   # G Gᵀ z = −w t
    return Equilibrium(grasp, w, True, lam, NG, None)


def _numeric(grasp, G, w) -> Equilibrium:
    Gn, wn = _as_floats(G), _as_floats(w)
    NG = numeric_nullspace(G)
    lam = -np.linalg.pinv(Gn) @ wn
    resid = np.linalg.norm(Gn @ lam + wn) / max(1.0, np.linalg.norm(wn))
    if resid > 1e-9:
        NGT = numeric_nullspace(G.T)
        v = max(NGT.basis, key=lambda b: abs(float((b.T * w).evalf()[0])))
        return Equilibrium(grasp, w, False, None, NG, v)
    return Equilibrium(grasp, w, True, sp.Matrix(lam), NG, None)


def joint_torques(grasp: Grasp, lam) -> sp.Matrix:
    """τ = Jᵀ λ: the joint torques that hold the contact forces ``lam`` (length of λ)."""
    _grasp(grasp)
    lam = _column(lam, grasp.J.rows, "lam",
                  f"{grasp.J.rows} contact force components ({', '.join(force_labels(grasp))})")
    if grasp.J.free_symbols:                                # symbolic geometry: its reduced trigonometric form
        return (grasp.J.T * lam).applyfunc(reduce_trig)
    return (grasp.J.T * lam).applyfunc(lambda e: sp.expand(e))     # numbers: a sum in the loads' symbols


class LeastSqueeze(ReadOnly, Printable):
    """The least squeeze that holds a load inside every friction cone, as the contact forces it takes.

    Attributes
    ----------
    equilibrium : Equilibrium — the load's solutions λ = λ_p + d y (one internal force d, unit normal force)
    mu : the friction coefficient (a number or a symbol)
    y : the least y (the cones hold λ for every y ≥ y*, strictly inside them for y > y*)
    forces : Matrix — λ at y = y*
    normal_forces : list — f_n at each contact at y = y*, contacts from 1 (each grows one for one with y)
    edge : list of int — the contacts whose force lies on its cone's boundary at y* (they slip first)
    """

    def __init__(self, equilibrium, mu, y, forces, normal_forces, edge):
        self.equilibrium, self.mu, self.y, self.forces = equilibrium, mu, y, forces
        self.normal_forces, self.edge = normal_forces, edge
        self._freeze()

    def _sympystr(self, printer) -> str:
        fn = ", ".join(f"f_n,{i + 1} = {printer.doprint(f)}" for i, f in enumerate(self.normal_forces))
        edge = ", ".join(map(str, self.edge))
        word = "contact" if len(self.edge) == 1 else "contacts"
        return f"y >= {printer.doprint(self.y)}: {fn}; on the cone's edge: {word} {edge}"

    def _latex(self, printer) -> str:
        fn = r",\ ".join(r"f_{n,%d} = %s" % (i + 1, latex(f)) for i, f in enumerate(self.normal_forces))
        names = list(map(str, self.edge))
        edge = names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]
        where = ("contact %s on its cone's edge" if len(self.edge) == 1 else "contacts %s on their cones' edges") % edge
        return (r"y \ge %s:\quad \text{at the least squeeze } %s;\ \ \text{%s}"
                % (latex(self.y), fn, where))


def least_squeeze(grasp: Grasp, w_ext, mu) -> LeastSqueeze:
    """The least squeeze that holds ``w_ext`` with friction ``mu``, measured in normal force.

    For a grasp with one internal force d (hard and frictionless contacts), every solution of
    G λ = −w_ext is λ = λ_p + d y with d scaled to unit normal force (:attr:`Equilibrium.directions`,
    so y is the normal force the squeeze adds); the cones hold λ for y ≥ y*.  Returned: y*, λ there,
    each contact's normal force there, and the contacts that are then on the edge of their cones.
    Exact, or in closed form in ``mu`` (a symbol) and the load's symbols, for μ above the threshold
    (:func:`graspsym.grasping.friction.friction_threshold`).

    >>> import sympy as sp
    >>> from graspsym import models
    >>> mg = sp.Symbol("m g", positive=True)
    >>> hold = least_squeeze(models.two_finger_disk("HF"), (0, -mg, 0), sp.Rational(1, 2))
    >>> hold.y, hold.normal_forces, hold.edge             # each finger pushes with mg/(2μ)
    (m g, [m g, m g], [1, 2])
    """
    from .friction import friction_threshold, squeeze_to_hold
    _grasp(grasp)
    eq = equilibrium(grasp, w_ext)
    if not eq.balanced:
        raise InputError(f"w_ext: no contact force balances it (the contacts do not resist ν = {list(eq.escape)})")
    if eq.internal.nullity != 1:
        raise InputError(f"grasp: least_squeeze needs exactly one internal force; this grasp has dim N(G) = "
                         f"{eq.internal.nullity} (choose the squeeze among them, e.g. equal normal forces, and "
                         "check the cones with FrictionCone.contains)")
    s = squeeze_to_hold(grasp, w_ext, mu)                     # along the threshold's d, whatever its scale
    t = friction_threshold(grasp)
    d, k = eq.directions[0], eq.pivots[0]
    y = _tidy(s * t.internal[k] / d[k])
    lam = (eq.particular + y * d).applyfunc(_tidy)
    offsets = _offsets(grasp)
    normals = [lam[i] for i in offsets]
    mu = sp.sympify(mu)
    edge = []
    for n, (c, i) in enumerate(zip(grasp.contacts, offsets)):
        block = [lam[i + j] for j in range(c.l)]
        slack = block[0] if c.l == 1 else mu ** 2 * block[0] ** 2 - sum(x ** 2 for x in block[1:3])
        if _tidy(slack) == 0:
            edge.append(n + 1)
    return LeastSqueeze(eq, mu, y, lam, normals, edge)


def _tidy(e):
    """An exact expression in lowest terms: a number with its radicals out of the denominator, an
    expression factored over its own radicals ((√3μ + 3)/(μ² − 3) is √3/(μ − √3))."""
    from .friction import _tidy_bound
    e = sp.radsimp(sp.cancel(sp.sympify(e)))
    return _tidy_bound(e) if e.free_symbols else e
