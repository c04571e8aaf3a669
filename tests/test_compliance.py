"""Compliance: the grasp stiffness and the quasi-static response satisfy the model's equations."""
import numpy as np
import pytest
import sympy as sp

from graspsym import models
from graspsym.compliance import grasp_stiffness, quasi_static


@pytest.mark.parametrize("exact", [True, False])
def test_response_satisfies_springs_and_equilibrium(exact):
    g = models.two_finger_disk("HF")
    Kc, Kq = ([10, 20, 30, 5], [2, 3, 1, 4]) if exact else ([10.0, 20, 30, 5], [2.0, 3, 1, 4])
    r = quasi_static(g, Kc, Kq, dq_r=(1, -1, 2, 0), dw=(1, 2, -1))
    G, J = (g.G, g.J) if exact else (np.array(g.G, float), np.array(g.J, float))
    KC, KQ = (sp.diag(*Kc), sp.diag(*Kq)) if exact else (np.diag(Kc), np.diag(Kq))
    dq_r, dw = (sp.Matrix([1, -1, 2, 0]), sp.Matrix([1, 2, -1]))
    if exact:
        assert G * r.dlam == -dw                                       # object equilibrium
        assert r.dlam == KC * (J * r.dq - G.T * r.du)                  # contact springs
        assert r.dq == dq_r - KQ.inv() * J.T * r.dlam                  # joint springs
        assert r.K == r.K.T
    else:
        dq_r, dw = np.array(list(dq_r), float), np.array(list(dw), float)
        assert np.allclose(G @ r.dlam, -dw)
        assert np.allclose(r.dlam, KC @ (J @ r.dq - G.T @ r.du))
        assert np.allclose(r.dq, dq_r - np.linalg.solve(KQ, J.T @ r.dlam))


def test_springs_in_series_and_rigid_limits():
    g = models.two_finger_disk("HF")
    K = grasp_stiffness(g, 10, 1)
    J = g.J
    assert K == (sp.eye(4) / 10 + J * J.T).inv()
    # rigid joints: the grasp stiffness tends to K_c
    Kr = grasp_stiffness(g, 10, 10**9)
    assert np.allclose(np.array(Kr, float), 10 * np.eye(4), atol=1e-6)


def test_synergies_drive_the_references():
    g = models.two_finger_disk("HF")
    S = sp.Matrix([[1], [0], [-1], [0]])                               # one synergy: both first joints
    a = quasi_static(g, 10, 2, S=S, dz=[sp.Rational(1, 2)])
    b = quasi_static(g, 10, 2, dq_r=(sp.Rational(1, 2), 0, -sp.Rational(1, 2), 0))
    assert a.du == b.du and a.dlam == b.dlam


def test_bad_input_names_the_argument():
    g = models.two_finger_disk("HF")
    with pytest.raises(ValueError, match="K_c: expected a symmetric positive definite"):
        quasi_static(g, [[1, 2, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], 1)
    with pytest.raises(ValueError, match="K_q: expected a symmetric positive definite"):
        quasi_static(g, 1, -1)
    with pytest.raises(ValueError, match="K_q: expected a 4 x 4"):
        quasi_static(g, 1, sp.eye(3))
    with pytest.raises(ValueError, match="dw: expected 3 components"):
        quasi_static(g, 1, 1, dw=(1, 0, 0, 0, 0, 0))
    with pytest.raises(ValueError, match="S: expected 4 rows"):
        quasi_static(g, 1, 1, S=sp.eye(3), dz=[1, 0, 0])
