"""Exact feasibility: certificates checked by the test, answers compared with SymPy's own simplex."""
import random

import pytest
import sympy as sp

from graspsym.algebra.lp import LPError, feasible, sign


def _brute_force_feasible(A, b) -> bool:
    """Fundamental theorem of LP: feasible iff some set of independent columns solves A x = b with x ≥ 0."""
    from itertools import combinations
    M, B = sp.Matrix(A), sp.Matrix(b)
    if B == sp.zeros(*B.shape):
        return True
    for k in range(1, min(M.shape) + 1):
        for S in combinations(range(M.cols), k):
            MS = M[:, list(S)]
            if MS.rank() < k:
                continue
            x = (MS.T * MS).inv() * MS.T * B
            if MS * x == B and all(v >= 0 for v in x):
                return True
    return False


def test_random_rational_systems_agree_with_sympy_and_their_certificates_check():
    rng = random.Random(5)
    for _ in range(150):
        m, n = rng.randint(1, 4), rng.randint(1, 5)
        A = [[sp.Rational(rng.randint(-4, 4), rng.randint(1, 3)) for _ in range(n)] for _ in range(m)]
        b = [rng.randint(-3, 3) for _ in range(m)]
        r = feasible(A, b)
        assert r.feasible == _brute_force_feasible(A, b)
        M = sp.Matrix(A)
        if r.feasible:
            assert all(x >= 0 for x in r.x) and M * sp.Matrix(r.x) == sp.Matrix(b)
        else:
            y = sp.Matrix([r.y])
            assert all(v >= 0 for v in y * M) and (y * sp.Matrix(b))[0] < 0


def test_algebraic_data_in_their_number_field():
    s3, s2 = sp.sqrt(3), sp.sqrt(2)
    r = feasible([[s3, -1], [1, s2]], [1, 2])
    assert r.feasible and "sqrt" in r.field
    assert all(sign(x) >= 0 for x in r.x)
    assert sp.expand(s3 * r.x[0] - r.x[1] - 1) == 0 and sp.expand(r.x[0] + s2 * r.x[1] - 2) == 0
    r = feasible([[s3 - sp.Rational(17, 10)]], [1])           # √3 − 1.7 > 0: x = 1/(√3 − 1.7)
    assert r.feasible
    r = feasible([[sp.Rational(173, 100) - s3]], [1])         # 1.73 − √3 < 0 by 5e-4: no x ≥ 0
    assert not r.feasible and sign(r.y[0] * (sp.Rational(173, 100) - s3)) >= 0


def test_refuses_what_it_cannot_decide():
    with pytest.raises(LPError, match="symbols"):
        feasible([[sp.Symbol("a"), 1]], [1])
    with pytest.raises(LPError, match="floats"):
        feasible([[0.5, 1]], [1])
    with pytest.raises(LPError, match="degree up to 64"):           # six square roots: refused at once
        feasible([[sp.sqrt(p) for p in (2, 3, 5, 7, 11, 13)]], [1])
    with pytest.raises(LPError, match="b: expected 2"):
        feasible([[1], [2]], [1])
    assert sign(sp.cos(sp.pi / 7) - sp.Rational(9, 10)) == 1 and sign(2 * sp.cos(sp.pi / 3) - 1) == 0


def test_a_system_sympys_simplex_gets_wrong():
    """SymPy 1.14's ``linprog`` returns x = (2/3, 4/3) for this system, which violates row 2 (−20/3 ≠ −2)."""
    A = [[-3, 3], [-2, -4], [-1, -1], [1, sp.Rational(4, 3)]]
    b = [2, -2, -2, 2]
    r = feasible(A, b)
    assert not r.feasible and not _brute_force_feasible(A, b)
    y = sp.Matrix([r.y])
    assert all(v >= 0 for v in y * sp.Matrix(A)) and (y * sp.Matrix(b))[0] < 0


def test_sign_never_parses_the_strings_of_a_container(tmp_path):
    """Strict sympify turns a tuple into a SymPy Tuple by parsing (running) its strings."""
    from graspsym.algebra.lp import sign
    mark = tmp_path / "payload_ran"
    payload = f"__import__('pathlib').Path({str(mark)!r}).touch()"
    for bad in ((payload,), {payload}, payload):
        with pytest.raises(TypeError, match="value: expected a number or SymPy expression, got"):
            sign(bad)
    assert not mark.exists()
