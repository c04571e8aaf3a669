"""A grasp's constraints as the analysis reads them: A = [J −G^T] with each contact's rows out of its contact frame.

:func:`world_constraints` gives A_w = Q A (Q orthogonal and constant, so N(A_w) = N(A)) and the finger
blocks that pair each finger's contact rows with its joint columns; :mod:`.analysis` eliminates A_w finger
by finger.  Entries are kept as they are built (products of a number and a long sum unexpanded), with
no ``simplify``.
"""
from __future__ import annotations

import sympy as sp

from .._checks import as_instance
from ..kinematics.contacts import ContactModel
from ..kinematics.spatial import matmul
from .grasp import Grasp

__all__ = ["world_constraints"]


def world_constraints(grasp: Grasp) -> tuple:
    """(A_w, blocks): A with each contact's rows rotated out of its contact frame, and finger blocks.

    A_w = Q A with Q = blkdiag(Q_i) orthogonal and constant, so N(A_w) = N(A).
    Hard- and soft-finger rows are rotated from {C_i} into the frame of the
    finger that touches (its base frame; {N} for the palm and in the plane):
    Q_i = R_bᵀ R_i.  Then a finger's rows on its own joints are the finger's
    local Jacobian, free of the base's position and orientation (and of the
    constants in them, such as cos 2π/5 for an evenly spaced five-finger hand);
    only the object-twist columns carry them.  The soft-finger row n̂ᵀω and
    PwoF rows are unchanged.  ``blocks`` pairs each finger's contact rows with
    its joint columns (palm contacts have none).
    """
    Qs = _rotations(as_instance(grasp, Grasp, "grasp"))
    A = grasp.A
    nonzero = {}                   # row -> {column: entry}
    for (i, j), x in A.todok().items():
        nonzero.setdefault(i, {})[j] = x
    flat = [sp.S.Zero] * (A.rows * A.cols)   # Q A contact by contact, over the columns its rows touch
    r = 0
    for q in Qs:
        m = len(q)
        cols = sorted({j for i in range(r, r + m) for j in nonzero.get(i, ())})
        for a in range(m):
            for j in cols:
                terms = [_scaled(q[a][b], nonzero[r + b][j]) for b in range(m)
                         if q[a][b] and j in nonzero.get(r + b, ())]
                if not terms:
                    continue
                x = terms[0] if len(terms) == 1 else \
                    sum(terms, sp.S.Zero) if all(t.is_Rational for t in terms) else sp.Add(*terms)
                flat[(r + a) * A.cols + j] = x
        r += m
    A_w = sp.Matrix(A.rows, A.cols, flat)
    return A_w, _finger_blocks(grasp)


def _scaled(q, x):
    """q·x, kept as a product when q is a number and x a sum (SymPy would distribute q over every term
    of a long Jacobian entry; the converter reads the product as it is)."""
    if q == 1:
        return x
    if q.is_Number and x.is_Add:
        return sp.Mul(q, x, evaluate=False)
    return q * x


def _rotations(grasp: Grasp) -> list:
    """Q_i for each contact (see :func:`world_constraints`) as rows of entries: the rotation of its rows into
    its finger's frame, block-diagonal with a 1 for a soft finger's normal row.  (Lists: a SymPy matrix's
    product, ``applyfunc`` and ``diag`` cost 1 ms a contact, for a 3×3 product that is most often I.)"""
    Qs, one = [], [[sp.S.One]]
    for c in grasp.contacts:
        if grasp.planar:
            R = [row[:2] for row in c.R.tolist()[:2]]
            Qs.append(R if c.model is ContactModel.HF else _diag(R, one) if c.model is ContactModel.CC else one)
        elif c.model is ContactModel.PwoF:
            Qs.append(one)
        else:
            R = c.R.tolist() if c.on == "palm" else \
                _relative(grasp.hand.fingers[grasp.hand.finger_index(c.on[0])].base[:3, :3], c.R)
            Qs.append(_diag(R, one) if c.model is ContactModel.SF else _diag(R, R) if c.model is ContactModel.CC
                      else R)
    return Qs


def _relative(B, R) -> list:
    """Bᵀ R for rotation matrices, as rows, constant entries expanded (:func:`_tidy`); I when B = R."""
    if B == R:
        return [[sp.S.One if i == j else sp.S.Zero for j in range(3)] for i in range(3)]
    return [[_tidy(x) for x in row] for row in matmul(B.T, R).tolist()]


def _diag(*blocks) -> list:
    """The block-diagonal matrix of square blocks given as rows, as rows."""
    n, out, at = sum(len(b) for b in blocks), [], 0
    for b in blocks:
        for row in b:
            out.append([sp.S.Zero] * at + list(row) + [sp.S.Zero] * (n - at - len(b)))
        at += len(b)
    return out


def _tidy(e):
    """Constant entries expanded (products of algebraic numbers); symbolic ones as they are."""
    return e if e.free_symbols else sp.expand(e)


def _finger_blocks(grasp: Grasp):
    hand = grasp.hand
    rows_of = {k: [] for k in range(len(hand.fingers))}
    r = 0
    for c in grasp.contacts:
        idx = list(range(r, r + c.l))
        if c.on != "palm":
            rows_of[hand.finger_index(c.on[0])] += idx
        r += c.l
    blocks = []
    for k, f in enumerate(hand.fingers):
        off = hand.offset(k)
        blocks.append((rows_of[k], list(range(off, off + f.n))))
    on_fingers = {i for rows, _ in blocks for i in rows}
    palm_rows = [i for i in range(r) if i not in on_fingers]
    if palm_rows:
        blocks.append((palm_rows, []))
    return blocks
