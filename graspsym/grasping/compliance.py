"""Compliant grasps, quasi-static: contact and joint springs, the grasp stiffness and the response.

Contacts deform like springs, Δλ = K_c (J Δq − Gᵀ Δu) (penetration of the hand into the object
at the contacts, in {C_i}); joints follow their references through springs, Δq = Δq_r − K_q⁻¹ Jᵀ Δλ.
Eliminating Δq gives the contact-level grasp stiffness

    K = (K_c⁻¹ + J K_q⁻¹ Jᵀ)⁻¹,        Δλ = K (J Δq_r − Gᵀ Δu),

and the object's equilibrium G Δλ = −Δw the object displacement
Δu = (G K Gᵀ)⁻¹ (G K J Δq_r + Δw) (Prattichizzo, Malvezzi, Gabiccini & Bicchi, "On motion and force
controllability of precision grasps with hands actuated by soft synergies", IEEE T-RO 2013; the
model of SynGrasp, Malvezzi et al., IEEE RA Magazine 2015).  Postural synergies drive the
references, Δq_r = S Δz; when the synergies are soft themselves (K_z), the joints see the series
K_q,eff = (K_q⁻¹ + S K_z⁻¹ Sᵀ)⁻¹ (:func:`synergy_stiffness`, as SynGrasp folds it), and the object
the stiffness K_O = G K Gᵀ (:func:`object_stiffness`).

Exact (rationals) when every input is rational, floating point otherwise.

>>> from graspsym import models
>>> r = quasi_static(models.two_finger_disk("HF"), K_c=10, K_q=1, dw=(1, 0, 0))
>>> r.du.T, r.dlam.T                    # soft joints let the disk slide and turn; the contacts rebalance
(Matrix([[41/20, 0, 1]]), Matrix([[-1/2, 0, 1/2, 0]]))
"""
from __future__ import annotations

import numbers
from dataclasses import dataclass

import numpy as np
import sympy as sp

from .._checks import as_expr, as_instance, as_matrix, as_vector, describe
from ..algebra.entries import has_floats
from ..errors import InputError, InputTypeError
from .grasp import Grasp

__all__ = ["contact_stiffness", "joint_stiffness", "grasp_stiffness", "synergy_stiffness", "object_stiffness",
           "quasi_static", "QuasiStatic"]


def _spd(K, n: int, name: str) -> sp.Matrix:
    """A symmetric positive definite n x n stiffness from a number, a list (diagonal) or a matrix.

    Entries are checked as :func:`graspsym._checks.as_expr` checks them (no strings, NaN, ∞ or complex
    numbers); with no joints (n = 0) a number must still be > 0.
    """
    if K is None or isinstance(K, bool):
        raise InputTypeError(f"{name}: expected a stiffness (a number, {n} diagonal values or a {n} x {n} matrix), "
                             f"got {describe(K)}")
    scalar = isinstance(K, (numbers.Number, sp.Expr, np.generic)) and not isinstance(K, sp.MatrixBase)
    if scalar:
        k = as_expr(K, name)
        if k.is_number and n == 0 and not k > 0:
            raise InputError(f"{name}: expected a positive stiffness, got {describe(K)}")
        K = sp.eye(n) * k
    elif isinstance(K, (list, tuple)) and all(not isinstance(x, (list, tuple)) for x in K):
        K = sp.diag(*[as_expr(x, f"{name}[{i}]") for i, x in enumerate(K)]) if K else sp.zeros(0, 0)
    else:
        K = as_matrix(K, name)
    if K.shape != (n, n):
        raise InputError(f"{name}: expected a {n} x {n} stiffness (or a number, or {n} diagonal values), "
                         f"got shape {K.shape}")
    if K.free_symbols:
        raise InputError(f"{name}: a stiffness must be numbers here, got the symbols {sorted(map(str, K.free_symbols))}")
    if n == 0:
        return K
    try:
        A = np.array(K.evalf(), dtype=float)
    except TypeError:
        raise InputError(f"{name}: expected a real stiffness, got {describe(K.tolist())}") from None
    if not np.allclose(A, A.T, rtol=0, atol=1e-12 * max(1.0, np.abs(A).max())) or \
            np.linalg.eigvalsh((A + A.T) / 2).min() <= 0:
        raise InputError(f"{name}: expected a symmetric positive definite stiffness, got {describe(K.tolist())}")
    return K


def contact_stiffness(grasp: Grasp, K_c) -> sp.Matrix:
    """K_c, block diagonal over the contacts: one number (same everywhere), one per contact, or a matrix."""
    n = as_instance(grasp, Grasp, "grasp").J.rows
    if isinstance(K_c, (list, tuple)) and len(K_c) == len(grasp.contacts) and len(grasp.contacts) != n:
        return sp.diag(*[_spd(k, c.l, f"K_c[{i}]") for i, (k, c) in enumerate(zip(K_c, grasp.contacts))])
    return _spd(K_c, n, "K_c")


def joint_stiffness(grasp: Grasp, K_q) -> sp.Matrix:
    """K_q (n_q x n_q): a number, the diagonal, or a matrix."""
    return _spd(K_q, as_instance(grasp, Grasp, "grasp").nq, "K_q")


def _as_field(*Ms):
    exact = not any(has_floats(M) for M in Ms) and all(x.is_Rational for M in Ms for x in M)
    if exact:
        return True, Ms
    return False, tuple(np.array(sp.Matrix(M).evalf(), dtype=float) for M in Ms)


def grasp_stiffness(grasp: Grasp, K_c, K_q) -> sp.Matrix | np.ndarray:
    """K = (K_c⁻¹ + J K_q⁻¹ Jᵀ)⁻¹ (contact level, len λ x len λ); G K Gᵀ is the object's stiffness."""
    _check(grasp)
    Kc, Kq = contact_stiffness(grasp, K_c), joint_stiffness(grasp, K_q)
    exact, (Kc, Kq, J) = _as_field(Kc, Kq, grasp.J)
    return _series(Kc, Kq, J, exact)


def synergy_stiffness(grasp: Grasp, K_q, S, K_z) -> sp.Matrix | np.ndarray:
    """K_q,eff = (K_q⁻¹ + S K_z⁻¹ Sᵀ)⁻¹ (n_q x n_q): joint springs in series with synergy springs K_z (n_z x n_z)
    acting through q = S z (Prattichizzo, Malvezzi, Gabiccini & Bicchi, IEEE T-RO 29(1), 2013, eq. (14); SynGrasp).

    >>> from graspsym import models
    >>> synergy_stiffness(models.two_finger_disk("HF"), 2, [[1], [1], [0], [0]], 1)
    Matrix([
    [ 6/5, -4/5, 0, 0],
    [-4/5,  6/5, 0, 0],
    [   0,    0, 2, 0],
    [   0,    0, 0, 2]])
    """
    _check(grasp)
    Sm = as_matrix(S, "S")
    if Sm.rows != grasp.nq:
        raise InputError(f"S: expected {grasp.nq} rows (one per joint), got {Sm.rows}")
    Kq, Kz = joint_stiffness(grasp, K_q), _spd(K_z, Sm.cols, "K_z")
    exact, (Kq, Kz, Sm) = _as_field(Kq, Kz, Sm)
    if exact:
        return (Kq.inv() + Sm * Kz.inv() * Sm.T).inv()
    return np.linalg.inv(np.linalg.inv(Kq) + Sm @ np.linalg.inv(Kz) @ Sm.T)


def object_stiffness(grasp: Grasp, K_c, K_q, S=None, K_z=None) -> sp.Matrix | np.ndarray:
    """K_O = G K Gᵀ (d x d), the stiffness the object feels at p: Δw = −K_O Δu with the references held, K the
    grasp stiffness (:func:`grasp_stiffness`); with ``S`` and ``K_z`` the joints' K_q is the series
    :func:`synergy_stiffness` first.  Singular when the springs leave some object motion free.

    >>> from graspsym import models
    >>> object_stiffness(models.two_finger_disk("HF"), K_c=10, K_q=1)
    Matrix([
    [ 420/461,       0, -400/461],
    [       0, 820/461,        0],
    [-400/461,       0,  820/461]])
    """
    _check(grasp)
    if (S is None) != (K_z is None):
        raise InputError("K_z: soft synergies need both S and K_z (or neither)")
    Kc = contact_stiffness(grasp, K_c)
    Kq = joint_stiffness(grasp, K_q) if S is None else synergy_stiffness(grasp, K_q, S, K_z)
    exact, (Kc, Kq, J) = _as_field(Kc, sp.Matrix(Kq), grasp.J)
    K = _series(Kc, Kq, J, exact)
    if exact and not has_floats(grasp.G):                      # K rational, G exact (algebraic entries too)
        return (grasp.G * K * grasp.G.T).applyfunc(sp.expand)
    G = np.array(grasp.G.evalf(), dtype=float)
    return G @ np.asarray(K, dtype=float) @ G.T


def _series(Kc, Kq, J, exact: bool):
    """K = (K_c⁻¹ + J K_q⁻¹ Jᵀ)⁻¹, in exact rationals or in floats."""
    if exact:
        return (Kc.inv() + J * Kq.inv() * J.T).inv()
    return np.linalg.inv(np.linalg.inv(Kc) + J @ np.linalg.inv(Kq) @ J.T)


@dataclass(frozen=True)
class QuasiStatic:
    """The response to ``dq_r`` (or ``S dz``) and ``dw``: object displacement ``du``, contact force
    change ``dlam``, actual joint displacement ``dq``; ``K`` the grasp stiffness used."""

    du: object
    dlam: object
    dq: object
    K: object


def _check(grasp):
    as_instance(grasp, Grasp, "grasp")
    if grasp.G.free_symbols or grasp.J.free_symbols:
        raise InputError("grasp: the quasi-static model needs numbers; G and J have the symbols "
                         f"{sorted(map(str, grasp.G.free_symbols | grasp.J.free_symbols))} (use grasp.at({{...}}))")


def _vector(v, n, name):
    """A column of ``n`` numbers from a list, tuple, vector or array (entries checked: no strings, NaN, ∞)."""
    if v is None:
        return sp.zeros(n, 1)
    if isinstance(v, sp.MatrixBase) and 1 in v.shape or isinstance(v, (list, tuple)) or \
            isinstance(v, np.ndarray) and v.ndim == 1:
        size = len(v)
    else:
        raise InputTypeError(f"{name}: expected a vector of {n} components (list, tuple or sympy.Matrix), "
                             f"got {describe(v)}")
    if size != n:
        raise InputError(f"{name}: expected {n} components, got {size}")
    return as_vector(v, name, (n,)) if n else sp.zeros(0, 1)


def quasi_static(grasp: Grasp, K_c, K_q, dq_r=None, dw=None, S=None, dz=None) -> QuasiStatic:
    """The object's and the contacts' response to a joint reference change and an external wrench.

    ``dq_r`` (n_q) or ``S`` (n_q x n_z) with ``dz`` (postural synergies, Δq_r = S Δz); ``dw``: the
    external wrench increment (planar 3, spatial 6).  Refused when G K Gᵀ is singular (the springs
    do not hold some object motion).
    """
    _check(grasp)
    if S is not None:
        Sm = as_matrix(S, "S")
        if Sm.rows != grasp.nq:
            raise InputError(f"S: expected {grasp.nq} rows (one per joint), got {Sm.rows}")
        if dz is None:
            raise InputError("dz: synergies need the synergy displacement Δz")
        if dq_r is not None:
            raise InputError("dq_r: give either dq_r or S with dz, not both")
        dq_r = Sm * _vector(dz, Sm.cols, "dz")
    dq = _vector(dq_r, grasp.nq, "dq_r")
    w = _vector(dw, grasp.G.rows, "dw")
    Kc, Kq = contact_stiffness(grasp, K_c), joint_stiffness(grasp, K_q)
    exact, (Kc, Kq, G, J, dq, w) = _as_field(Kc, Kq, grasp.G, grasp.J, dq, w)
    K = _series(Kc, Kq, J, exact)
    if exact:
        GKG = G * K * G.T
        if GKG.det() == 0:
            raise InputError("grasp: G K Gᵀ is singular: the springs do not hold some object motion")
        du = GKG.inv() * (G * K * J * dq + w)
        dlam = K * (J * dq - G.T * du)
        return QuasiStatic(du, dlam, dq - Kq.inv() * J.T * dlam, K)
    GKG = G @ K @ G.T
    if np.linalg.matrix_rank(GKG) < GKG.shape[0]:
        raise InputError("grasp: G K Gᵀ is singular: the springs do not hold some object motion")
    dq, w = dq.ravel(), w.ravel()
    du = np.linalg.solve(GKG, G @ K @ J @ dq + w)
    dlam = K @ (J @ dq - G.T @ du)
    return QuasiStatic(du, dlam, dq - np.linalg.solve(Kq, J.T @ dlam), K)
