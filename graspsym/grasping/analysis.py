"""Physical reading of a grasp: motions, internal forces, grasp classes.

``analyze(grasp)`` computes, exactly and in closed form,

* N(A), A = [J −G^T]: every (q̇, ν) that keeps all contacts; split into hand
  motions with the object still (N(J) × 0), object motions with the hand
  locked (0 × N(G^T)) and coupled motions;
* N(G): internal forces; N(J^T): contact forces that need no joint torque (the
  hand's structure carries them);
* the grasp classes of ``CONVENTIONS.md`` (redundant, indeterminate, graspable,
  defective, hyperstatic) with the reason for each.

It displays itself (notebook, handout) as a textbook writes these results: the
ranks; dim N([J −G^T]) split into hand-only, object-only and coupled motions;
each non-zero N(J), N(G^T), N(G) as a span of basis vectors, each vector scaled
to integer content with no factor pulled out (``N(G) = span{(1, 0, 1, 0)}``;
vectors with symbols, or too wide for a line as tuples, as the columns b_1 … b_k
of a matrix); the zero subspaces as ``= {0}``; dim N(J^T) and dim N(G) ∩ N(J^T);
and the classes, each with the subspace that makes it (``graspable (N(G) ≠ 0)``).

Mechanism mobility (counts against ranks, singular sets) is in :mod:`graspsym.kinematics.mobility`.

Speed comes from structure, not from ``simplify``: each contact's rows are
rotated back to {N} (which leaves N(A) unchanged and removes the contact frame
from hard-finger rows: :func:`world_constraints`, in :mod:`.constraints`), and A is
eliminated finger by finger (:func:`graspsym.algebra.nullspace` with ``blocks``).

>>> from graspsym import models
>>> a = analyze(models.fingers_on_sphere(2, "HF"))
>>> a.rank_G, a.dim["N(G)"], a.dim["N(G^T)"], a.classes
(5, 1, 1, ['indeterminate', 'graspable'])
"""
from __future__ import annotations

import enum
import math
import re

import sympy as sp
from sympy.printing.defaults import Printable

import numpy as np

from ..errors import InputError, InputTypeError
from ..algebra import Nullspace, nullspace, rank
from ..algebra.entries import has_floats
from ..algebra.nullspace import nullspace_of_transpose
from ..algebra import readable
from .._checks import as_instance, as_nonneg_int
from ..printing.display import WIDTH, show
from ..printing.printers import latex, wrap
from ..printing.typeset import width
from .constraints import world_constraints  # noqa: F401 (world_constraints kept here too)
from .grasp import Grasp
from ..numeric.evaluate import DEFAULT_RTOL, numeric_nullspace, numeric_rank

__all__ = ["world_constraints", "analyze", "GraspAnalysis", "MotionKind"]


class MotionKind(enum.Enum):
    """How a motion in N([J −G^T]) involves hand and object."""

    HAND_ONLY = "hand only (object still)"
    OBJECT_ONLY = "object only (hand locked)"
    COUPLED = "coupled (hand drives object)"

    def __str__(self) -> str:
        return self.value

    def __format__(self, spec: str) -> str:
        return format(self.value, spec)


class GraspAnalysis(Printable):
    """Ranks, nullspaces and classes of a grasp (see :func:`analyze`).

    Attributes: ``rank_G``, ``rank_J``, ``rank_A``; ``N_A``, ``N_J``, ``N_GT``,
    ``N_G``, ``N_JT`` (:class:`Nullspace`); ``dim`` (dict of their dimensions);
    ``coupled`` (dim N(A) − dim N(J) − dim N(G^T)); ``classes``; ``reasons``;
    ``numeric``: True for a measured (floating-point) grasp, whose ranks are SVD
    ranks with relative tolerance ``rtol`` (each Nullspace keeps the singular
    values that decided it).
    """

    def __init__(self, grasp: Grasp, trials: int = 3, rtol: float = DEFAULT_RTOL):
        self.grasp = as_instance(grasp, Grasp, "grasp")
        trials = as_nonneg_int(trials, "trials")
        self.numeric = has_floats(grasp.A)
        self.rtol = rtol if self.numeric else None
        if self.numeric:
            self._measured(grasp, rtol)
        else:
            self._exact(grasp, trials)
        self.rank_A = self.N_A.rank
        self.rank_G = self.N_G.rank
        self.rank_J = self.N_J.rank
        self.dim = {"N(A)": self.N_A.nullity, "N(J)": self.N_J.nullity, "N(G^T)": self.N_GT.nullity,
                    "N(G)": self.N_G.nullity, "N(J^T)": self.N_JT.nullity}
        self.coupled = self.dim["N(A)"] - self.dim["N(J)"] - self.dim["N(G^T)"]
        self.hyperstatic = self._hyperstatic_dim(trials)
        self.classes, self.reasons = self._classify()

    def _exact(self, grasp: Grasp, trials: int) -> None:
        A_w, blocks = world_constraints(grasp)
        self.N_A = nullspace(A_w, trials, blocks=blocks)
        nq = grasp.nq
        # J is block-diagonal by finger (rows: that finger's contacts, columns: its joints)
        fingers = [(rows, cols) for rows, cols in blocks if cols]
        self.N_J = _null_or_empty(grasp.J, nq, trials, fingers)
        self.N_G = nullspace(grasp.G, trials)
        # N(Gᵀ) = N(Q Gᵀ): A_w's object columns are −Q Gᵀ, each contact's rows out of its contact frame — no
        # normals in them, so the minors that prove a rank-deficient Gᵀ's dependent rows (two contacts: the
        # spin about the line through them) stay small (two Allegro tips: 0.34 s → 0.05 s, the basis 30x smaller)
        self.N_GT = nullspace(A_w[:, nq:], trials)
        self.N_JT = _null_or_empty(grasp.J.T, grasp.J.rows, trials, [(cols, rows) for rows, cols in fingers],
                                   transpose_of=(grasp.J, self.N_J))                 # J read once

    def _measured(self, grasp: Grasp, rtol: float) -> None:
        """SVD nullspaces; N(A)'s basis is hand-only motions, object-only motions, then coupled ones."""
        if grasp.A.free_symbols:
            raise InputError(f"grasp: mixes floating-point numbers with the symbols "
                             f"{sorted(map(str, grasp.A.free_symbols))}: substitute numbers for the symbols "
                             "(grasp.at({...})) for a numeric analysis, or make the numbers exact with "
                             "sympy.nsimplify for a closed-form one")
        numeric = lambda M, n: numeric_nullspace(M, rtol) if M.rows and M.cols else _null_or_empty(M, n, 1)
        self.N_J, self.N_GT = numeric(grasp.J, grasp.nq), numeric(grasp.G.T, grasp.n_nu)
        self.N_G, self.N_JT = numeric(grasp.G, grasp.G.cols), numeric(grasp.J.T, grasp.J.rows)
        raw = numeric(grasp.A, grasp.A.cols)
        hand = [v.col_join(sp.zeros(grasp.n_nu, 1)) for v in self.N_J.basis]
        obj = [sp.zeros(grasp.nq, 1).col_join(v) for v in self.N_GT.basis]
        coupled = _complement(raw.basis, hand + obj)
        self.N_A = Nullspace(hand + obj + coupled, raw.rank, raw.ncols, [], [], sp.Integer(1), [], raw.verified,
                             [], raw.singular_values, raw.threshold)

    def _hyperstatic_dim(self, trials) -> int:
        """dim N(G) ∩ N(J^T) = dim N([G; J^T])."""
        if not self.dim["N(G)"] or not self.dim["N(J^T)"]:
            return 0
        stacked = self.grasp.G.col_join(self.grasp.J.T) if self.grasp.J.cols else self.grasp.G
        if self.numeric:
            return stacked.cols - numeric_rank(stacked, self.rtol)[0]
        return stacked.cols - rank(stacked, trials)

    #: (class, subspace dimension key, what a non-zero subspace means), in CONVENTIONS.md's order
    _CLASSES = (
        ("redundant", "N(J)", "joint motions that move no constrained contact component (the hand moves, the object stays)"),
        ("indeterminate", "N(G^T)", "object twists the locked hand allows; wrenches along them cannot be resisted"),
        ("graspable", "N(G)", "internal forces, contact loads with no net wrench on the object"),
        ("defective", "N(J^T)", "contact loads the hand's structure carries with no joint torque"),
        ("hyperstatic", "N(G) ∩ N(J^T)", "internal forces the joints can neither create nor change"),
    )

    def _classify(self):
        dims = dict(self.dim, **{"N(G) ∩ N(J^T)": self.hyperstatic})
        classes, reasons = [], {}
        for name, key, meaning in self._CLASSES:
            if dims[key]:
                classes.append(name)
                reasons[name] = f"{key} has dimension {dims[key]}: {meaning}"
        return classes, reasons

    # -- reading the motions ----------------------------------------------------
    def motions(self) -> list:
        """N(A) basis split as ``(MotionKind, q̇, ν)``: hand only, object only or coupled.

        Returns
        -------
        list of (MotionKind, n_q x 1 Matrix, 6 x 1 (planar 3 x 1) Matrix), one per basis vector of N(A).
        """
        nq = self.grasp.nq
        out = []
        for v in self.N_A.basis:
            qd, nu = v[:nq, :], v[nq:, :]
            if all(e == 0 for e in nu):
                kind = MotionKind.HAND_ONLY
            elif all(e == 0 for e in qd):
                kind = MotionKind.OBJECT_ONLY
            else:
                kind = MotionKind.COUPLED
            out.append((kind, qd, nu))
        return out

    def summary(self) -> str:
        lines = [f"rank G = {self.rank_G}, rank J = {self.rank_J}, rank [J −G^T] = {self.rank_A}",
                 f"mobility dim N([J −G^T]) = {self.dim['N(A)']} = {self.dim['N(J)']} (hand only) + "
                 f"{self.dim['N(G^T)']} (object only) + {self.coupled} (coupled)",
                 f"internal forces dim N(G) = {self.dim['N(G)']}; contact forces that need no joint torque "
                 f"dim N(J^T) = {self.dim['N(J^T)']}",
                 "classes: " + (", ".join(self.classes) if self.classes else "none (neither redundant, indeterminate, graspable nor defective)")]
        lines += [f"  {c}: {r}" for c, r in self.reasons.items()]
        return "\n".join(lines + self._evidence())

    def _evidence(self) -> list:
        """For a measured grasp: the tolerance, and the singular values that decided each rank."""
        if not self.numeric:
            return []
        out = [f"numerical (measured data): SVD ranks, σ counted when σ > {self.rtol:g}·σ_max"]
        for name, ns in (("G", self.N_G), ("J", self.N_J), ("[J −G^T]", self.N_A)):
            if ns.singular_values:
                out.append(f"  σ({name}) = " + ", ".join(f"{x:.3g}" for x in ns.singular_values)
                           + f"  (cut-off {ns.threshold:.3g})")
        return out

    def _sympystr(self, printer) -> str:
        return self.summary()

    #: bases whose shown form (entries and shared sub-expressions) passes this many operations are summarised
    DISPLAY_OPS = 400
    #: bases whose ring trees hold more sums and products than this (about 5x as many operations shown) are
    #: summarised before their expressions are built or counted: a research hand's internal forces
    DISPLAY_TREE = 20000

    #: the subspaces printed as spans, in the order of the grasp classes: (what they hold, its symbol, attribute)
    _SPANS = (("hand motions with the object still", "N(J)", "N_J"),
              ("object motions with the hand locked", "N(G^T)", "N_GT"),
              ("internal forces", "N(G)", "N_G"))

    def _span_lines(self, printer) -> list:
        """Each non-zero subspace as a span of basis vectors, each scaled to integer content (no factor in front):
        ``N(G) = span{(1, 0, 1, 0)}`` when the vectors fit the line as tuples, else the vectors as the columns
        b_1 … b_k of a matrix (long entries named); a basis far too long to print is only counted."""
        out, zero = [], []
        for meaning, sym, attr in self._SPANS:
            ns = getattr(self, attr)
            if not ns.nullity:
                zero.append(sym)
                continue
            head = r"&\text{%s: } %s = " % (meaning, sym)
            tree = getattr(ns, "tree_size", 0)
            if tree > self.DISPLAY_TREE:          # far past what is shown: not built, not counted (seconds)
                out.append(_unprinted(meaning, sym, ns.nullity))
                continue
            tree_ops = sum(sp.count_ops(v) for v in ns.basis)
            vectors = [_primitive(v) for v in ns.basis] if tree_ops <= 20 * self.DISPLAY_OPS else None
            tuples = _tuple_lines(head, vectors) if vectors is not None else None
            if tuples is not None:
                out += tuples
                continue
            names = "b_1" if ns.nullity == 1 else r"b_1, \dots, b_{%d}" % ns.nullity
            shown = None if vectors is None else \
                show(sp.Matrix.hstack(*vectors), "b_1" if ns.nullity == 1 else r"[b_1\ \cdots\ b_{%d}]" % ns.nullity,
                     cse=True)
            if shown is None or shown.ops > self.DISPLAY_OPS:
                out.append(_unprinted(meaning, sym, ns.nullity))
            else:
                out.append(head + r"\operatorname{span}\{%s\}" % names)
                out += shown._latex_lines(printer)
        if not self.dim["N(J^T)"]:
            zero.append("N(J^T)")
        if zero:
            out.append("&" + ",\\ ".join(r"%s = \{0\}" % z for z in zero))
        return out

    def _loads_lines(self) -> list:
        """dim N(J^T) (contact forces that need no joint torque) and, when any, the hyperstatic ones (none:
        N(J^T) = {0} is printed with the other zero subspaces)."""
        n = self.dim["N(J^T)"]
        if not n:
            return []
        line = r"&\dim N(J^T) = %d\ \text{(contact forces that need no joint torque)}" % n
        if self.hyperstatic:
            line += r",\quad \dim\,(N(G) \cap N(J^T)) = %d" % self.hyperstatic
        return [line]

    def _classes_lines(self) -> list:
        """The classes with the subspace that makes each: three to a line."""
        if not self.classes:
            return [r"&\text{classes: none}"]
        keys = {name: key for name, key, _ in self._CLASSES}
        parts = [r"\text{%s } (%s \ne 0)" % (c, _MATH_IN_TEXT[keys[c]].strip("$")) for c in self.classes]
        lines = [parts[k:k + 3] for k in range(0, len(parts), 3)]
        return [(r"&\text{classes: }" if k == 0 else r"&\qquad ") + r",\ ".join(chunk) + ("," if k < len(lines) - 1 else "")
                for k, chunk in enumerate(lines)]

    def _latex_lines(self, printer) -> list:
        lines = [r"&\operatorname{rank} G = %d,\quad \operatorname{rank} J = %d,\quad "
                 r"\operatorname{rank}\,[J\ \ {-G^T}] = %d" % (self.rank_G, self.rank_J, self.rank_A),
                 r"&\dim N([J\ \ {-G^T}]) = %d = \underbrace{%d}_{\text{hand only}} + \underbrace{%d}_{\text{object only}}"
                 r" + \underbrace{%d}_{\text{coupled}}" % (self.dim["N(A)"], self.dim["N(J)"], self.dim["N(G^T)"], self.coupled)]
        lines += self._span_lines(printer)
        lines += self._loads_lines()
        lines += self._classes_lines()
        for line in self._evidence():
            lines += [r"&\text{%s}" % _text(part) for part in wrap(line.strip(), 70)]
        return lines

    def _latex(self, printer) -> str:
        return r"\begin{aligned}" + r" \\[3pt] ".join(self._latex_lines(printer)) + r"\end{aligned}"

    def _repr_latex_(self) -> str:
        from sympy.printing.latex import LatexPrinter
        return r"\begin{align*}" + r" \\[3pt] ".join(self._latex_lines(LatexPrinter())) + r"\end{align*}"


def _unprinted(meaning: str, sym: str, dim: int) -> str:
    """A subspace whose basis is too long for a page: its dimension, and why the vectors are not shown."""
    return r"&\text{%s: } \dim %s = %d\ \text{(a basis with long entries, not printed)}" % (meaning, sym, dim)


def _primitive(v) -> sp.Matrix:
    """``v`` scaled by a positive number to integer content, the same direction: ¼(1, √3) → (1, √3);
    measured (floating-point) entries rounded to four digits instead."""
    if has_floats(v):
        return v.applyfunc(lambda e: sp.Float(e, 4) if e.is_number else e)
    nonzero = [e for e in v if e != 0]
    if not nonzero:
        return v
    parts = [e.as_content_primitive() for e in nonzero]
    c = sp.Rational(math.gcd(*[sp.Rational(k).p for k, _ in parts]), math.lcm(*[sp.Rational(k).q for k, _ in parts]))
    if c == 1:
        return v
    scaled = iter([sp.Rational(k) / c * e for k, e in parts])
    return sp.Matrix(v.rows, 1, [next(scaled) if e != 0 else e for e in v])


def _tuple_lines(head: str, vectors) -> list | None:
    """``head`` + span{(…), (…)} over as many lines as the tuples need (None: a tuple alone is too wide, or an
    entry holds a symbol: then the vectors are printed as columns)."""
    if any(e.free_symbols for v in vectors for e in v):
        return None
    tuples = [r"(%s)" % ", ".join(latex(readable(e)) for e in v) for v in vectors]
    budget = WIDTH - 20.0
    first = width(head + r"\operatorname{span}\{")
    if max(width(t) for t in tuples) + 40.0 > budget:
        return None
    lines, current, at = [], [], first
    for t in tuples:
        w = width(t) + 10.0
        if current and at + w > budget:
            lines.append(current)
            current, at = [], 40.0
        current.append(t)
        at += w
    lines.append(current)
    out = []
    for k, chunk in enumerate(lines):
        body = r",\ ".join(chunk)
        start = head + r"\operatorname{span}\{" if k == 0 else r"&\qquad "
        out.append(start + body + (r"\}" if k == len(lines) - 1 else ","))
    return out


_MATH_IN_TEXT = {"N(G) ∩ N(J^T)": r"$N(G) \cap N(J^T)$", "N(G^T)": "$N(G^T)$", "N(J^T)": "$N(J^T)$", "N(G)": "$N(G)$",
                 "N(J)": "$N(J)$", "[J −G^T]": r"$[J\ \ {-G^T}]$", "−": "-", "σ": r"$\sigma$", "·": r"$\cdot$"}
_MATH_PATTERN = re.compile("|".join(re.escape(k) for k in sorted(_MATH_IN_TEXT, key=len, reverse=True)))


def _text(s: str) -> str:
    """Plain text for \\text{…}, the subspace names in it as mathematics (one pass: no nesting)."""
    return _MATH_PATTERN.sub(lambda m: _MATH_IN_TEXT[m.group(0)], s)


def _complement(basis, sub) -> list:
    """An orthonormal basis of span(basis) ⊖ span(sub) (floats; sub ⊂ span(basis))."""
    if not basis:
        return []
    Z = np.array(sp.Matrix.hstack(*basis).evalf(), dtype=float)
    if sub:
        S = np.array(sp.Matrix.hstack(*sub).evalf(), dtype=float)
        Q, _ = np.linalg.qr(S)
        Z = Z - Q @ (Q.T @ Z)
    k = len(basis) - len(sub)
    if k <= 0:
        return []
    U, _, _ = np.linalg.svd(Z, full_matrices=False)
    return [sp.Matrix([sp.Float(x, 15) for x in U[:, j]]) for j in range(k)]


def _null_or_empty(M, ncols, trials, blocks=None, transpose_of=None) -> Nullspace:
    """N(M) for M with possibly no rows (everything) or no columns (nothing).

    ``transpose_of=(B, N(B))`` when M = Bᵀ: B's ring matrix is reused (:func:`nullspace_of_transpose`).
    """
    if M.rows == 0 or M.cols == 0:
        return Nullspace([sp.eye(ncols)[:, k] for k in range(ncols)] if M.rows == 0 else [], 0, ncols, [], [], sp.Integer(1))
    if transpose_of is not None:
        return nullspace_of_transpose(*transpose_of, trials, blocks=blocks or None)
    return nullspace(M, trials, blocks=blocks or None)


def analyze(grasp: Grasp, trials: int = 3, rtol: float = DEFAULT_RTOL) -> GraspAnalysis:
    """Closed-form analysis of ``grasp``: ranks, nullspaces, motions and grasp classes.

    Every joint of the hand counts as free, as in the Handbook's J: a hand's coupling q̇ = S ż
    (``hand.coupling``, e.g. the BarrettHand's) is not applied here.  The coupled hand's actuated
    Jacobian is J S; :func:`~graspsym.grasping.hand_closure.internal_forces` and the closure tests take it.

    Parameters
    ----------
    grasp : Grasp
        Exact (symbolic or numeric) geometry.
    trials : int
        Random points for each generic rank.
    rtol : float
        For a measured (floating-point) grasp only: the relative tolerance of
        its SVD ranks (σ counts when σ > rtol·σ_max).

    Returns
    -------
    GraspAnalysis
        ``rank_G``, ``rank_J``, ``rank_A``; verified nullspaces ``N_A`` (of
        A = [J −G^T], vectors (q̇; ν) of length n_q + 6, planar n_q + 3), ``N_J``
        (length n_q), ``N_GT`` (length 6, planar 3), ``N_G`` and ``N_JT``
        (length Σl_i); ``dim`` (their dimensions), ``coupled``, ``hyperstatic``,
        ``classes`` and ``reasons``; ``motions()`` splits N(A).  For a measured
        grasp the same attributes, from SVDs (``numeric``, ``rtol``, and each
        Nullspace's ``singular_values`` and ``threshold``).
    """
    if not isinstance(grasp, Grasp):
        raise InputTypeError(f"grasp: expected a Grasp, got {type(grasp).__name__}")
    return GraspAnalysis(grasp, trials, rtol)
