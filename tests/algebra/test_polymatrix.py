"""Ring matrices: conversion with denominators, exact and modular evaluation."""
import random

import pytest
import sympy as sp

from graspsym.algebra.convert import from_exprs
from graspsym.algebra.polymatrix import PRIMES, PolyMatrix, _modular_roots, mod_point

q, a, b = sp.symbols("q a b", real=True)


def test_rows_with_denominators_are_scaled_by_their_lcm():
    M = sp.Matrix([[a / b, 1 / (b * (b + 1))], [sp.cos(q), 1]])
    pm = PolyMatrix.from_matrix(M)
    assert pm.shape == (2, 2)
    assert sp.factor(pm.to_sympy(pm.row_denominators[0]) - b * (b + 1)) == 0
    assert pm.row_denominators[1] == pm.ring.one
    row0 = [pm.to_sympy(p) for p in pm.rows[0]]
    assert sp.expand(row0[0] - a * (b + 1)) == 0 and row0[1] == 1


def test_exact_point_evaluation_matches_substitution():
    M = sp.Matrix([[sp.sin(q) * a + sp.sqrt(2), a**2], [sp.cos(2 * q), 3]])
    pm = PolyMatrix.from_matrix(M)
    pt = pm.ctx.random_point(random.Random(1))
    Mp = pm.at(pt).to_Matrix()
    sub = {sp.sin(q): pt[pm.ctx.pairs[0][0]], sp.cos(q): pt[pm.ctx.pairs[0][1]], a: pt[a]}
    expected = sp.Matrix([[sub[sp.sin(q)] * sub[a] + sp.sqrt(2), sub[a] ** 2],
                          [sub[sp.cos(q)] ** 2 - sub[sp.sin(q)] ** 2, 3]])
    assert (Mp - expected).applyfunc(sp.nsimplify).applyfunc(sp.expand) == sp.zeros(2, 2)


def test_modular_point_evaluation_is_a_ring_homomorphism():
    ctx, [(p1, _), (p2, _)] = from_exprs([sp.sin(q) * a + 1, sp.cos(q) - a**2])
    point = mod_point(ctx, random.Random(2), 0)
    P = point.P
    assert point.value(ctx.reduce(p1 * p2)) == point.value(p1) * point.value(p2) % P
    s, c = (point.powers[i][1] for i in (0, 1))
    assert (s * s + c * c) % P == 1


def test_radicals_map_to_square_roots_mod_P():
    ctx, _ = from_exprs([sp.sqrt(2) * a + sp.sqrt(3) + sp.sqrt(6) + sp.sqrt(12)])
    assert [n for _, _, n in ctx.radicals] == [2, 3]
    for P in PRIMES[:3]:
        r = _modular_roots(ctx, P)
        if r is not None:
            assert [x * x % P for x in r] == [2, 3]


def test_entry_outside_the_ring_is_named():
    M = sp.Matrix([[sp.cos(2 * sp.pi / 5) * a, sp.sin(2 * sp.pi / 5)], [1, a]])
    with pytest.raises(ValueError, match=r"M\[0, 1\].*Nested radicals"):
        PolyMatrix.from_matrix(M)
