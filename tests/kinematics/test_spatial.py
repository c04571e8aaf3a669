"""Spatial algebra: S(·), rotations, P_i, R̄_i, L, default tangents and frames."""
import numpy as np
import pytest
import sympy as sp

from graspsym.kinematics.spatial import (L_select, P_matrix, R_bar, apply_transform, contact_frame, default_tangent,
                              perpendicular_pair, rot_axis, rot_x, rot_y, rot_z, skew, transform, transform_parts)

a, b, c = sp.symbols("a b c", real=True)


def test_skew_is_the_cross_product():
    r, x = sp.Matrix([a, b, c]), sp.Matrix([1, -2, 3])
    assert skew(r) * x == r.cross(x) and skew(r).T == -skew(r)


def test_rotations_are_orthonormal_and_agree_with_rodrigues():
    t = sp.Symbol("t", real=True)
    for R, axis in ((rot_x(t), (1, 0, 0)), (rot_y(t), (0, 1, 0)), (rot_z(t), (0, 0, 1))):
        assert (R.T * R).applyfunc(sp.trigsimp) == sp.eye(3)
        assert (R - rot_axis(axis, t)).applyfunc(sp.expand) == sp.zeros(3)


def test_P_transposed_moves_a_twist_to_the_contact_point():
    cpt, p = sp.Matrix([1, 2, 3]), sp.Matrix([0, 1, -1])
    v, w = sp.Matrix([a, b, c]), sp.Matrix([1, 0, 2])
    moved = P_matrix(cpt, p).T * sp.Matrix.vstack(v, w)
    assert moved[:3, :] == v + w.cross(cpt - p) and moved[3:, :] == w
    assert R_bar(rot_z(a)).shape == (6, 6)


def test_transform_parts_and_application():
    T = transform(rot_z(sp.pi / 2), (1, 0, 0))
    R, p = transform_parts(T)
    assert apply_transform(T, (1, 0, 0)) == sp.Matrix([1, 1, 0]) and p == sp.Matrix([1, 0, 0]) and R.det() == 1


def test_L_selects_v_n_v_t_omega_o():
    twist = sp.Matrix(sp.symbols("v_n v_t v_o w_n w_t w_o"))
    assert list(L_select() * twist) == [twist[0], twist[1], twist[5]]


def test_default_tangent_is_the_planar_rule_and_frames_are_right_handed():
    n = sp.Matrix([sp.cos(a), sp.sin(a), 0])
    t = default_tangent(n)
    assert t == sp.Matrix([-sp.sin(a), sp.cos(a), 0])
    R = contact_frame(n, t)
    assert R[:, 2] == sp.Matrix([0, 0, 1])
    assert default_tangent((0, 0, -1)) == sp.Matrix([1, 0, 0])


def test_a_symbolic_normal_gets_a_tangent_without_a_new_root_and_its_grasp_is_analysed():
    # rule 2 would divide by ‖ẑ × n̂‖ = √(1 − cos²a) = |sin a|: a root no exact rank test reads
    from graspsym import Contact, Grasp, Hand, analyze
    for n in ([sp.sin(a), 0, sp.cos(a)], [sp.cos(a) * sp.cos(b), sp.sin(a) * sp.cos(b), sp.sin(b)]):
        t = default_tangent(n)
        assert not any(p.exp == sp.S.Half for e in t for p in e.atoms(sp.Pow))
        assert sp.expand(sp.cancel(t.dot(sp.Matrix(n))).rewrite(sp.exp)) == 0
        assert sp.expand(sp.cancel(t.dot(t) - 1).rewrite(sp.exp)) == 0
        for x in (0.3, -0.7, 2.0):                                   # unit and ⊥ n̂ at points, both signs of sin a
            at = {a: x, b: 0.4}
            tn, nn = np.array(t.subs(at), dtype=float).ravel(), np.array(sp.Matrix(n).subs(at), dtype=float).ravel()
            assert abs(tn @ nn) < 1e-12 and abs(tn @ tn - 1) < 1e-12
    g = Grasp(Hand([]), [Contact((sp.sin(a), 0, sp.cos(a)), (-sp.sin(a), 0, -sp.cos(a)), "HF"),   # n̂ into the ball
                         Contact((0, 0, -1), (0, 0, 1), "HF")], p=(0, 0, 0))
    assert analyze(g).rank_G == 5                 # two hard fingers on a ball: all but the turn about the chord


def test_perpendicular_pair_spans_the_normal_plane():
    u = sp.Matrix([1, 2, 2])
    w1, w2 = perpendicular_pair(u)
    assert w1.dot(u) == 0 and w2.dot(u) == 0 and w1.cross(w2) != sp.zeros(3, 1)


def test_matmul_equals_sympys_product_entry_for_entry_and_skips_zeros():
    from graspsym.kinematics.spatial import matmul
    a, b, q = sp.symbols("a b q", real=True)
    rng = np.random.default_rng(3)
    pool = [0, 0, 1, -1, sp.Rational(2, 3), sp.sqrt(2) / 2, a, sp.cos(q) * b + a, sp.sin(q) - 2 * a * b]
    for _ in range(30):
        m, k, n = (int(x) for x in rng.integers(0, 5, size=3))
        A = sp.Matrix(m, k, [pool[int(i)] for i in rng.integers(0, len(pool), size=m * k)])
        B = sp.Matrix(k, n, [pool[int(i)] for i in rng.integers(0, len(pool), size=k * n)])
        C = sp.Matrix(n, 2, [pool[int(i)] for i in rng.integers(0, len(pool), size=2 * n)])
        assert matmul(A, B).shape == (m, n)
        assert sp.srepr(matmul(A, B)) == sp.srepr(A * B)                 # the same trees, not only equal
        assert sp.srepr(matmul(A, B, C)) == sp.srepr(A * B * C)
    with pytest.raises(ValueError, match="a 2x3 matrix times a 2x2 one"):
        matmul(sp.ones(2, 3), sp.ones(2, 2))
