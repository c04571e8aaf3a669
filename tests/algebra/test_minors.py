"""Unexpanded determinants: the three interpreters agree with the expanded determinant."""
import random

import numpy as np
import sympy as sp

from graspsym.algebra.convert import from_exprs
from graspsym.algebra.minors import TooBig, Unexpanded, det_tree
from graspsym.algebra.polymatrix import mod_point


def _ring_matrix(n, seed):
    qs = sp.symbols(f"t1:{n + 1}", real=True)
    rnd = random.Random(seed)
    M = sp.Matrix(n, n, lambda i, j: rnd.randint(-2, 2) * sp.sin(qs[(i + j) % n]) + rnd.randint(-1, 1) * sp.cos(qs[i]))
    ctx, fr = from_exprs(list(M))
    return M, ctx, [[fr[i * n + j][0] for j in range(n)] for i in range(n)]


def test_tree_expands_to_the_determinant():
    M, ctx, rows = _ring_matrix(4, 1)
    tree = det_tree(rows)
    assert isinstance(tree, Unexpanded)
    expanded = ctx.reduce(tree.to_ring(ctx.ring()))
    t = {sp.Symbol(f"t{k}", real=True): 0.3 * k - 0.7 for k in range(1, 5)}
    d_sympy = float(np.linalg.det(np.array(M.subs(t), dtype=float)))
    assert abs(d_sympy - float(tree.to_sympy(ctx.to_expr).subs(t))) < 1e-9
    assert abs(d_sympy - float(ctx.to_expr(expanded).subs(t))) < 1e-9


def test_modular_value_matches_the_expanded_ring_element():
    M, ctx, rows = _ring_matrix(3, 2)
    tree = det_tree(rows)
    point = mod_point(ctx, random.Random(0), 0)
    assert tree.value(point.value, point.P) == point.value(tree.to_ring(ctx.ring()))


def test_limit_raises_too_big():
    _, ctx, rows = _ring_matrix(4, 3)
    try:
        det_tree(rows).to_ring(ctx.ring(), limit=3)
    except TooBig:
        return
    raise AssertionError("a 4x4 trigonometric determinant has more than 3 terms")


def test_singular_pattern_gives_zero():
    assert det_tree([[0, 0], [0, 0]]) == 0


def test_modular_value_of_shared_subtrees_and_a_vanishing_factor():
    """Residues of a tree whose subtree recurs and whose leaf a is 0 at the point (a product stops there)."""
    a, b, c = object(), object(), object()                   # leaves: only the values below are read
    vals, seen = {id(a): 0, id(b): 7, id(c): 5}, []
    leaf = lambda x: seen.append(x) or vals[id(x)]
    P = 101
    inner = Unexpanded([(1, (a, b)), (-1, (c,))])            # 0·7 − 5
    tree = Unexpanded([(2, (b, inner)), (3, (a, c, inner)), (-1, (inner, inner))])
    v = (0 * 7 - 5) % P
    memo = {}
    assert tree.value(leaf, P, memo) == (2 * 7 * v + 3 * 0 * 5 * v - v * v) % P
    assert memo[id(inner)] == v and len(memo) == 2           # each subtree valued once
    assert tree.value(leaf, P, memo) == (2 * 7 * v - v * v) % P and len(seen) == 4
