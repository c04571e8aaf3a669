"""The public nullspace: verified bases, pivot minors, radicals, bad input."""
import pytest
import sympy as sp

from graspsym import Nullspace, nullspace

a, q = sp.symbols("a q", real=True)


def test_basis_is_verified_and_shaped():
    M = sp.Matrix([[sp.sin(q) ** 2 + sp.cos(q) ** 2 - 1, 0], [0, 1]])
    ns = nullspace(M)
    assert isinstance(ns, Nullspace) and ns.basis == [sp.Matrix([1, 0])]
    assert ns.rank == 1 and ns.nullity == 1 and ns.matrix().shape == (2, 1)


def test_dependent_radicals_rank_and_nullspace():
    M = sp.Matrix([[sp.sqrt(2), sp.sqrt(3) * a], [1, sp.sqrt(6) * a / 2]])
    ns = nullspace(M)
    assert ns.rank == 1
    (v,) = ns.basis
    assert (M * v).applyfunc(sp.expand) == sp.zeros(2, 1)


def test_pivot_minor_factors_say_where_the_rank_drops():
    M = sp.Matrix([[sp.cos(q), a], [sp.sin(q), 1]])
    ns = nullspace(M)
    assert ns.nullity == 0
    (f, e), = ns.minor_factors
    assert e == 1 and sp.expand(sp.expand_trig(f) ** 2 - (sp.cos(q) - a * sp.sin(q)) ** 2) == 0


def test_row_denominators_are_reported():
    ns = nullspace(sp.Matrix([[1 / a, 1], [1, a]]))
    assert ns.nullity == 1 and ns.row_denominators == [a]


def test_floats_refused():
    with pytest.raises(TypeError, match="use numeric_rank"):
        nullspace(sp.Matrix([[0.5, 1]]))
