"""Fraction-free solves: Cramer for small blocks, elimination beyond, both exact."""
import random

import sympy as sp

from graspsym import nullspace
from graspsym.algebra.convert import from_exprs
from graspsym.algebra.solve import CRAMER_MAX, det, solve
from graspsym.algebra.trig import TrigContext

q1, q2, a = sp.symbols("q1 q2 a", real=True)


def test_cramer_solve_is_exact():
    A = sp.Matrix([[sp.cos(q1), a], [1, sp.sin(q2)]])
    B = sp.Matrix([[1], [a]])
    ctx, fr = from_exprs(list(A) + list(B))
    R = ctx.ring()
    rows = [[fr[0][0], fr[1][0]], [fr[2][0], fr[3][0]]]
    X, den = solve(rows, [[fr[4][0]], [fr[5][0]]], ctx)
    for i in range(2):                             # A X = den B, exactly, modulo the circles
        lhs = sum((rows[i][k] * X[k][0] for k in range(2)), R.zero)
        assert ctx.reduce(lhs - den * [fr[4][0], fr[5][0]][i]) == R.zero
    assert ctx.reduce(den - det(rows, R)) == R.zero


def test_large_pivot_block_uses_elimination():
    n = CRAMER_MAX + 2
    rnd = random.Random(5)
    M = sp.Matrix(n - 1, n, lambda i, j: rnd.randint(-2, 2) + (sp.cos(q1) if i == j == 0 else 0)
                  + (a * sp.sin(q2) if (i, j) == (3, 4) else 0))
    ns = nullspace(M)
    assert ns.rank == n - 1 and ns.nullity == 1
    (v,) = ns.basis
    assert (M * v).applyfunc(lambda e: sp.expand(sp.expand_trig(e))) == sp.zeros(n - 1, 1)


def test_numeric_solve_over_QQ():
    X, den = solve([[sp.QQ(2), sp.QQ(1)], [sp.QQ(1), sp.QQ(3)]], [[sp.QQ(1)], [sp.QQ(0)]], TrigContext())
    assert [x / den for x in (X[0][0], X[1][0])] == [sp.QQ(3, 5), sp.QQ(-1, 5)]
