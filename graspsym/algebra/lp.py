"""Exact linear feasibility over ℚ or a real algebraic number field: the engine of closure tests.

The one question closure asks is whether a system ``A x = b, x ≥ 0`` has a solution,
and if not, why.  :func:`feasible` answers it exactly with a two-phase simplex
(Bland's rule, so it cannot cycle) in the field the data live in: ℚ for rational
data, ℚ(α) for data with square roots or cosines of rational multiples of π
(SymPy's ``AlgebraicField``, built by ``construct_domain(..., extension=True)``).
Zero tests are exact; the sign of a nonzero field element is read from its value
to 30 digits and more until the error bound excludes zero, so every comparison is
proven.  The answer carries its certificate, checked exactly before it is returned:

* feasible: ``x`` with ``A x = b`` and ``x ≥ 0``;
* infeasible: ``y`` with ``yᵀA ≥ 0`` and ``yᵀb < 0`` (Farkas' lemma).

SymPy has an exact simplex (``sympy.solvers.simplex``), but SymPy 1.14's returns a point
that violates an equality on some infeasible systems (sympy/sympy#28089; one such system
is a regression test in ``tests/algebra/test_lp.py``), works on expressions rather than in a
field, and returns no Farkas vector; hence this one.

>>> r = feasible([[1, 1]], [1])
>>> r.feasible, r.x
(True, [1, 0])
>>> r = feasible([[1, 1]], [-1])
>>> r.feasible, r.y
(False, [1])
>>> feasible([[sp.sqrt(3), -1]], [1]).x          # √3 x₁ − x₂ = 1, solved in ℚ(√3)
[sqrt(3)/3, 0]
"""
from __future__ import annotations

from dataclasses import dataclass
from math import lcm

import sympy as sp
from sympy.polys.constructor import construct_domain

from ..errors import NotDecidable
from .constants import cyclotomic_degree
from .entries import has_floats, scalar
from .identities import is_zero

__all__ = ["Feasibility", "feasible", "LPError", "MAX_DEGREE", "sign"]

#: largest degree of the number field the data may need (k independent square roots need 2^k)
MAX_DEGREE = 32


class LPError(NotDecidable):
    """The data are outside what the exact simplex decides (symbols, floats, too large a field)."""


@dataclass(frozen=True)
class Feasibility:
    """The answer of :func:`feasible`: ``x`` (when feasible) or the Farkas vector ``y`` (when not)."""

    feasible: bool
    x: list | None
    y: list | None
    field: str


def sign(value, digits: int = 30, name: str = "value") -> int:
    """The exact sign of a real algebraic constant known to be nonzero or exactly zero (SymPy expression).

    A value outside the exact engine (a float, a transcendental constant) is refused naming ``name``
    (:func:`~graspsym.algebra.identities.is_zero`).

    >>> sign(sp.sqrt(2) - sp.Rational(99, 70)), sign(sp.Integer(0))      # 99/70 = 1.41428… > √2
    (-1, 0)
    """
    value = scalar(value, name)                 # never parsed: strict sympify reads a tuple's strings
    if value.is_Rational:
        return int(sp.sign(value))
    if is_zero(value, name):
        return 0
    for prec in (digits, 2 * digits, 4 * digits, 8 * digits):
        v = value.evalf(prec)
        if v.is_Float or v.is_Rational:
            # evalf guarantees ``prec`` significant digits, so a nonzero result has the right sign
            return 1 if v > 0 else -1
    raise LPError(f"sign: could not separate {value} from zero with {8 * digits} digits")


class _Field:
    """Exact arithmetic in the field of the data, with proven signs."""

    def __init__(self, entries):
        entries = [sp.sympify(e, strict=True) for e in entries]
        if any(e.free_symbols for e in entries):
            bad = next(e for e in entries if e.free_symbols)
            raise LPError(f"the data must be numbers; got {bad} with symbols "
                          f"{sorted(map(str, bad.free_symbols))} (substitute values first, e.g. g.at({{...}}))")
        if has_floats(sp.Matrix([entries])):
            raise LPError("the data must be exact numbers; got floats (use nsimplify, or the numeric route)")
        if not entries:
            entries = [sp.Integer(0)]
        # bound the field's degree before SymPy builds it (the product of its generators' degrees):
        # a primitive element of many radicals is exactly the 2^k search the engine never runs
        gens = {a for e in entries for a in e.atoms(sp.Pow, sp.sin, sp.cos) if not a.is_Rational}
        bound = 1
        for a in sorted(gens, key=str):
            if isinstance(a, (sp.sin, sp.cos)):              # a root of unity's part, or transcendental
                r = a.args[0] / sp.pi
                if not r.is_Rational:
                    raise LPError(f"the data must be algebraic numbers; {a} is not (sin and cos of a nonzero "
                                  "algebraic angle are transcendental, Lindemann–Weierstrass)")
                cyclotomic_degree(lcm(4, 2 * int(r.q)))       # its field's degree, before SymPy's work
            bound *= sp.degree(sp.minimal_polynomial(a, sp.Dummy("x")))
            if bound > MAX_DEGREE:
                raise LPError(f"the data need a number field of degree up to {bound} > {MAX_DEGREE} "
                              f"(generators {sorted(map(str, gens))[:6]}…); substitute fewer distinct radicals")
        K, values = construct_domain(entries, extension=True)
        if not (K.is_QQ or K.is_ZZ or K.is_AlgebraicField):
            raise LPError(f"the data must be real algebraic numbers; their domain is {K}")
        if K.is_AlgebraicField and K.ext.minpoly.degree() > MAX_DEGREE:
            raise LPError(f"the data need the field {K} of degree {K.ext.minpoly.degree()} > {MAX_DEGREE}")
        if K.is_ZZ:
            K = sp.QQ
            values = [K.convert(v) for v in values]
        self.K, self.values = K, values

    def sign(self, a) -> int:
        if a == self.K.zero:
            return 0
        if self.K.is_QQ:
            return 1 if a > 0 else -1
        return sign(self.K.to_sympy(a))

    def sympy(self, a) -> sp.Expr:
        return self.K.to_sympy(a)


def _simplex_phase(T, basis, cost_row, F, ncols):
    """Pivot the tableau ``T`` (rows: constraints, last column: rhs) to optimality of ``cost_row``
    (minimisation; reduced costs in ``T[cost_row]``), Bland's rule over columns ``< ncols``."""
    K = F.K
    m = cost_row
    while True:
        col = next((j for j in range(ncols) if F.sign(T[cost_row][j]) < 0), None)
        if col is None:
            return
        best, row = None, None
        for i in range(m):
            if F.sign(T[i][col]) > 0:
                ratio = K.quo(T[i][-1], T[i][col])
                if best is None or F.sign(ratio - best) < 0 or (F.sign(ratio - best) == 0 and basis[i] < basis[row]):
                    best, row = ratio, i
        if row is None:
            raise LPError("unbounded phase in a feasibility problem (internal error)")
        _pivot(T, row, col, K)
        basis[row] = col


def _pivot(T, row, col, K):
    p = T[row][col]
    T[row] = [K.quo(v, p) for v in T[row]]
    for i in range(len(T)):
        if i != row and T[i][col] != K.zero:
            f = T[i][col]
            T[i] = [a - f * b for a, b in zip(T[i], T[row])]


def feasible(A, b) -> Feasibility:
    """Is there ``x ≥ 0`` with ``A x = b``?  Exact, with a checked certificate either way.

    Parameters
    ----------
    A : m x n matrix (sequence of rows or ``sympy.Matrix``) of exact real algebraic numbers
    b : length-m sequence

    Returns
    -------
    Feasibility
        ``feasible`` with ``x`` (length n, every entry ≥ 0, ``A x = b`` exactly), or ``y``
        (length m) with ``yᵀ A ≥ 0`` entrywise and ``yᵀ b < 0`` — no ``x ≥ 0`` can solve it.
    """
    A = sp.Matrix(A)
    b = list(b)
    m, n = A.shape
    if len(b) != m:
        raise LPError(f"b: expected {m} entries (one per row of A), got {len(b)}")
    F = _Field(list(A) + b)
    K = F.K
    vals = iter(F.values)
    Ak = [[next(vals) for _ in range(n)] for _ in range(m)]
    bk = [next(vals) for _ in range(m)]
    # rows with b < 0 flipped so the artificial basis starts feasible; remember the flips for y
    flip = [F.sign(v) < 0 for v in bk]
    rows = [[-a for a in r] + [-v] if f else list(r) + [v] for r, v, f in zip(Ak, bk, flip)]
    # tableau: [A | I_art | b]; phase-1 cost = sum of artificials, written in reduced form
    T = [r[:n] + [K.one if k == i else K.zero for k in range(m)] + [r[n]] for i, r in enumerate(rows)]
    cost = [K.zero] * (n + m + 1)
    for r in T:
        cost = [c - v for c, v in zip(cost, r)]
    for j in range(n, n + m):
        cost[j] = K.zero
    T.append(cost)
    basis = list(range(n, n + m))
    _simplex_phase(T, basis, m, F, n + m)
    if F.sign(T[m][-1]) == 0:                    # optimum 0: artificials out (or at zero)
        x = [K.zero] * n
        for i, j in enumerate(basis):
            if j < n:
                x[j] = T[i][-1]
        x = [F.sympy(v) for v in x]
        _check_x(A, b, x)
        return Feasibility(True, x, None, str(K))
    # infeasible: phase-1 duals y' of the flipped rows satisfy y'ᵀA' ≤ 0 and y'ᵀb' > 0; the reduced
    # cost of artificial k is 1 − y'_k, so z = −y' = (reduced cost − 1) is the Farkas vector of the
    # flipped system, and flipping back gives the one of A x = b
    y = []
    for k in range(m):
        z = T[m][n + k] - K.one
        y.append(-z if flip[k] else z)
    y = [F.sympy(v) for v in y]
    y = _oriented_farkas(A, b, y)
    return Feasibility(False, None, y, str(K))


def _check_x(A, b, x) -> None:
    if any(sign(v) < 0 for v in x) or any(not is_zero(e) for e in (A * sp.Matrix(x) - sp.Matrix(b))):
        raise LPError("internal error: the simplex solution does not check")


def _oriented_farkas(A, b, y) -> list:
    """``y`` or ``−y``, whichever satisfies yᵀA ≥ 0 and yᵀb < 0; checked exactly."""
    Y = sp.Matrix([y])
    for s in (1, -1):
        row, rhs = (s * Y * A), (s * Y * sp.Matrix(b))[0]
        if all(sign(v) >= 0 for v in row) and sign(rhs) < 0:
            return [s * v for v in y]
    raise LPError("internal error: the Farkas certificate does not check")
