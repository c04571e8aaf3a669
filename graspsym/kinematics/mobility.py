"""Mechanism mobility: the count against the instantaneous mobility, singular sets and the second-order test.

Grübler's count F_G is a lower bound on the instantaneous mobility, the dimension of the
velocity nullspace at a configuration.  :func:`mobility_analysis` compares it with the
instantaneous mobility of a :class:`~graspsym.kinematics.mechanism.Mechanism`,
finds in closed form where a symbolic geometry is singular
(:func:`singular_set`: the factored pivot minor, each factor solved and the
mobility computed on its zero set), and for planar revolute mechanisms
decides whether an instantaneous motion extends to second order.

>>> import sympy as sp
>>> from graspsym import models
>>> x, y = sp.symbols("x y", real=True)
>>> generic, conditions = singular_set(models.three_bar((x, y)).constraint_matrix())
>>> generic, [(c.condition, c.mobility) for c in conditions]
(0, [(y, 1)])
"""
from __future__ import annotations

import enum

import sympy as sp
from sympy.printing.defaults import Printable

from ..errors import InputError, InputTypeError
from ..algebra import nullspace, rank, readable
from ..algebra.entries import has_floats, matrix_of
from .._checks import as_instance, as_nonneg_int
from .joints import JointKind
from .mechanism import Mechanism
from ..numeric.evaluate import DEFAULT_RTOL, numeric_rank

__all__ = ["singular_set", "SingularCondition", "mobility_analysis", "MobilityAnalysis", "SecondOrder"]


class SecondOrder(enum.Enum):
    """Verdict of the second-order test on a one-dimensional instantaneous motion."""

    EXTENDS = "extends"
    DOES_NOT_EXTEND = "does not extend"
    NOT_DECIDED = "not decided"

    def __str__(self) -> str:
        return self.value


class SingularCondition(Printable):
    """One factor of the pivot minor, with the mobility on its zero set.

    ``condition`` is the factor (= 0); ``substitution`` the branch tried (e.g.
    ``{q: 0}``); ``mobility`` the generic mobility there, or None when the
    factor could not be solved for one variable (then it is only a candidate).
    """

    def __init__(self, condition, substitution, mobility, generic):
        self.condition, self.substitution, self.mobility, self.generic = condition, substitution, mobility, generic

    @property
    def singular(self) -> bool | None:
        return None if self.mobility is None else self.mobility > self.generic

    def _same_as_condition(self) -> bool:
        """Is the branch just "the factor = 0" (y = 0 for the factor y)?"""
        return len(self.substitution) == 1 and all(sp.sympify(k - v, strict=True) == self.condition or sp.sympify(v - k, strict=True) == self.condition
                                                    for k, v in self.substitution.items())

    def _sympystr(self, printer):
        where = ", ".join(f"{printer.doprint(k)} = {printer.doprint(v)}" for k, v in self.substitution.items())
        if self.mobility is None:
            return f"{printer.doprint(self.condition)} = 0: candidate (not solved for one variable)"
        verdict = "singular" if self.singular else "not singular (a pivot artefact)"
        at = "" if self._same_as_condition() else f" (at {where})"
        return f"{printer.doprint(self.condition)} = 0{at}: mobility {self.mobility}, {verdict}"

    def _latex(self, printer):
        from ..printing.printers import latex as readable_latex      # sums of angles: cos(q₂ + q₃), not products
        if self.mobility is None:
            return r"%s = 0:\ \text{candidate (not solved for one variable)}" % readable_latex(_shown(self.condition))
        where = r",\ ".join(r"%s = %s" % (printer.doprint(k), printer.doprint(v)) for k, v in self.substitution.items())
        at = "" if self._same_as_condition() else r"\ (\text{at } %s)" % where
        verdict = r"\text{singular}" if self.singular else r"\text{not singular (a pivot artefact)}"
        return r"%s = 0%s:\ \text{mobility } %d,\ %s" % (readable_latex(_shown(self.condition)), at, self.mobility, verdict)


def _shown(condition):
    """A condition "= 0" as read: sums of angles, and with a leading plus when every term is negative."""
    e = readable(condition)
    return -e if isinstance(e, sp.Add) and all(t.could_extract_minus_sign() for t in e.args) else e


def _branches(factor):
    """Substitutions that make ``factor`` vanish, one variable at a time (exact)."""
    f = sp.sympify(factor, strict=True)
    if isinstance(f, sp.sin):
        a = f.args[0]
        x = sorted(a.free_symbols, key=str)[0] if a.free_symbols else None
        if x is not None and sp.degree(a, x) == 1:
            return [{x: sp.solve(sp.Eq(a, v), x)[0]} for v in (0, sp.pi)]
    if isinstance(f, sp.cos):
        a = f.args[0]
        x = sorted(a.free_symbols, key=str)[0] if a.free_symbols else None
        if x is not None and sp.degree(a, x) == 1:
            return [{x: sp.solve(sp.Eq(a, v), x)[0]} for v in (sp.pi / 2, -sp.pi / 2)]
    for x in sorted(f.free_symbols, key=str):
        if not f.has(sp.sin(x), sp.cos(x)) and f.is_polynomial(x) and sp.degree(f, x) == 1:
            sol = sp.solve(f, x)
            if sol:
                return [{x: sol[0]}]
    return []


def singular_set(M, trials: int = 3) -> tuple:
    """Generic mobility (nullity) of a symbolic matrix and the factored conditions where it grows.

    The rank can drop only where the pivot minor vanishes; each irreducible
    factor is solved for one variable where possible and the nullity there is
    computed exactly.

    Parameters
    ----------
    M : sympy.Matrix (m x n)
        Exact entries, e.g. a mechanism's constraint matrix or a Jacobian.

    Returns
    -------
    (generic, conditions)
        ``generic``: the nullity n − rank for generic values of the symbols;
        ``conditions``: a :class:`SingularCondition` per factor of the pivot
        minor (and per branch of its zero set), with the nullity there.
    """
    M = matrix_of(M)
    ns = nullspace(M, as_nonneg_int(trials, "trials"))
    generic = ns.nullity
    conds = []
    if ns.pivot_minor.free_symbols:
        for f, _ in ns.minor_factors:
            if not f.free_symbols:
                continue
            branches = _branches(f)
            if not branches:
                conds.append(SingularCondition(f, {}, None, generic))
            for sub in branches:
                Ms = M.subs(sub)
                conds.append(SingularCondition(f, sub, Ms.cols - rank(Ms, trials), generic))
    return generic, conds


class MobilityAnalysis(Printable):
    """Count, instantaneous mobility and singular set of a mechanism.

    ``count`` (GrublerCount), ``generic`` (instantaneous mobility), ``conditions``
    (SingularCondition list, symbolic geometry only) and ``second_order``: for a
    planar mechanism of revolute joints with exact geometry and a one-dimensional
    instantaneous motion, whether that motion extends to second order
    (:class:`SecondOrder`: ``EXTENDS``, or ``DOES_NOT_EXTEND``: instantaneous
    mobility 1, finite mobility 0), else ``NOT_DECIDED``.  ``finite`` is 0 when
    the test proves the mechanism rigid, else None; ``exceeds_count`` says
    whether the instantaneous mobility exceeds the count.  For measured
    (floating-point) geometry: ``numeric`` is True, the mobility is an SVD
    nullity with relative tolerance ``rtol`` and ``singular_values`` /
    ``threshold`` say what decided it; the second-order test is not decided.
    """

    def __init__(self, mechanism, trials=3, rtol: float = DEFAULT_RTOL):
        self.mechanism = as_instance(mechanism, Mechanism, "mechanism")
        trials = as_nonneg_int(trials, "trials")
        self.count = mechanism.grubler()
        A = mechanism.constraint_matrix()
        self.numeric, self.rtol, self.singular_values, self.threshold = has_floats(A), None, (), None
        if self.numeric:
            if A.free_symbols:
                raise InputError(f"mechanism: mixes floating-point numbers with the symbols "
                                 f"{sorted(map(str, A.free_symbols))}: substitute numbers for the symbols, or make "
                                 "the numbers exact with sympy.nsimplify")
            r, sv, self.threshold = numeric_rank(A, rtol)
            self.rtol, self.singular_values = rtol, tuple(float(x) for x in sv)
            self.generic, self.conditions = A.cols - r, []
        elif A.free_symbols:
            self.generic, self.conditions = singular_set(A, trials)
        else:
            self.generic, self.conditions = mechanism.mobility(), []
        exact = not (A.free_symbols or self.numeric)
        self.second_order = _second_order(mechanism) if exact else SecondOrder.NOT_DECIDED
        self.finite = 0 if self.second_order is SecondOrder.DOES_NOT_EXTEND else None
        self.exceeds_count = self.generic > self.count.F

    def _sympystr(self, printer):
        lines = [printer.doprint(self.count), f"instantaneous mobility: {self.generic}"]
        if self.exceeds_count:
            lines.append("  above the count's bound: the constraints are dependent here (a singular configuration "
                         "or a special geometry)")
        if self.second_order is SecondOrder.DOES_NOT_EXTEND:
            lines.append("  the instantaneous motion does not extend to second order: finite mobility 0")
        elif self.second_order is SecondOrder.EXTENDS:
            lines.append("  the instantaneous motion extends to second order")
        lines += ["  where " + _condition_text(c, printer) for c in self.conditions]
        if self.numeric:
            lines.append(f"  numerical (measured data): SVD, σ counted when σ > {self.rtol:g}·σ_max; smallest σ = "
                         + ", ".join(f"{x:.3g}" for x in self.singular_values[-3:]) + f" (cut-off {self.threshold:.3g})")
        return "\n".join(lines)

    def _latex(self, printer):
        mob = r"\text{instantaneous mobility} = %d" % self.generic
        if self.exceeds_count:
            mob += r"\quad (\text{above the count's bound: the constraints are dependent here})"
        parts = [printer.doprint(self.count), mob]
        if self.second_order is SecondOrder.DOES_NOT_EXTEND:
            parts.append(r"\text{the motion does not extend to second order: finite mobility } 0")
        elif self.second_order is SecondOrder.EXTENDS and self.exceeds_count:
            parts.append(r"\text{the motion extends to second order (a finite motion is not excluded)}")
        parts += [_condition_latex(c) for c in self.conditions]
        return r"\begin{array}{l}" + r"\\ ".join(parts) + r"\end{array}"


def _condition_text(c, printer) -> str:
    """One factor of the pivot minor in a mechanism's words: the instantaneous mobility on its zero set."""
    if c.mobility is None:
        return f"{printer.doprint(c.condition)} = 0: not solved for one variable; the rank may drop there"
    where = ", ".join(f"{printer.doprint(k)} = {printer.doprint(v)}" for k, v in c.substitution.items())
    at = "" if c._same_as_condition() else f" (at {where})"
    verdict = "singular" if c.singular else "no extra freedom"
    return f"{printer.doprint(c.condition)} = 0{at}: instantaneous mobility {c.mobility}, {verdict}"


def _condition_latex(c) -> str:
    from ..printing.printers import latex as readable_latex      # sums of angles: cos(q₂ + q₃), not products
    shown = readable_latex(_shown(c.condition))
    if c.mobility is None:
        return r"%s = 0:\ \text{not solved for one variable; the rank may drop there}" % shown
    where = r",\ ".join(r"%s = %s" % (readable_latex(k), readable_latex(v)) for k, v in c.substitution.items())
    at = "" if c._same_as_condition() else r"\ (\text{at } %s)" % where
    verdict = r"\text{singular}" if c.singular else r"\text{no extra freedom}"
    return r"%s = 0%s:\ \text{instantaneous mobility } %d,\ %s" % (shown, at, c.mobility, verdict)


def mobility_analysis(mechanism: Mechanism, trials: int = 3, rtol: float = DEFAULT_RTOL) -> MobilityAnalysis:
    """The count against the instantaneous mobility of a :class:`~graspsym.kinematics.mechanism.Mechanism`.

    Returns
    -------
    MobilityAnalysis
        ``count`` (the Grübler count), ``generic`` (instantaneous mobility, an
        int: the nullity of the m(N − 1)-column constraint matrix), ``conditions``
        (where a symbolic geometry is singular), ``second_order``, ``finite``,
        ``exceeds_count``.

    >>> from graspsym import models
    >>> mobility_analysis(models.three_bar((1, 0))).second_order
    <SecondOrder.DOES_NOT_EXTEND: 'does not extend'>
    """
    if not isinstance(mechanism, Mechanism):
        raise InputTypeError(f"mechanism: expected a Mechanism, got {type(mechanism).__name__}")
    return MobilityAnalysis(mechanism, trials, rtol)


def _second_order(mech) -> SecondOrder:
    """Second-order test for planar revolute mechanisms with a 1-D instantaneous motion.

    Along exp(s ξ) the body point p accelerates by ω ẑ × v − ω² p (twist (v, ω) at
    the origin); a pin's second-order constraint is A ξ₂ + b(ξ) = 0 with b the
    difference of those accelerations.  Solvable iff b ∈ range(A).
    """
    if not mech.planar or any(j.kind is not JointKind.R for j in mech.joints):
        return SecondOrder.NOT_DECIDED
    A = mech.constraint_matrix()
    ns = nullspace(A)
    if ns.nullity != 1:
        return SecondOrder.NOT_DECIDED
    xi = ns.basis[0]
    moving = mech.bodies[1:]

    def acc(body, p):
        if body not in moving:
            return sp.zeros(2, 1)
        k = moving.index(body)
        vx, vy, w = xi[3 * k], xi[3 * k + 1], xi[3 * k + 2]
        return sp.Matrix([-w * vy - w**2 * p[0], w * vx - w**2 * p[1]])

    b = sp.Matrix.vstack(*[acc(j.b, j.point) - acc(j.a, j.point) for j in mech.joints])
    return SecondOrder.EXTENDS if rank(A.row_join(b)) == rank(A) else SecondOrder.DOES_NOT_EXTEND
