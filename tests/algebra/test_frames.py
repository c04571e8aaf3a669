"""A block's rows turned back into the frame of its pivot joints: the angle removed, the kernel the same vectors."""

import pytest
import sympy as sp

from graspsym import Contact, Finger, Grasp, Hand, analyze, models
from graspsym.algebra import blocks, flintring
from graspsym.algebra.frames import turned_rows
from graspsym.algebra.polymatrix import PolyMatrix
from graspsym.kinematics.spatial import transform

pytestmark = pytest.mark.skipif(not flintring.enabled(), reason="turning runs in FLINT's rings")


def _twisted(joints, model="HF", symbolic=False):
    """Three fingers whose DH twists alternate ±π/2 (a 7-DOF arm's pattern), offsets d and a nonzero;
    ``symbolic``: every DH parameter a symbol."""
    fingers, contacts = [], []
    for k, (cb, sb) in enumerate([(1, 0), (sp.Rational(-3, 5), sp.Rational(4, 5)), (sp.Rational(-3, 5), sp.Rational(-4, 5))]):
        base = transform(sp.Matrix([[-cb, sb, 0], [-sb, -cb, 0], [0, 0, 1]]), (2 * cb, 2 * sb, 0))
        th = sp.symbols(f"t{k}_1:{joints + 1}", real=True)
        if symbolic:
            rows = [(th[j], *sp.symbols(f"d{k}{j} a{k}{j} al{k}{j}", real=True)) for j in range(joints)]
        else:
            rows = [(th[j], sp.Rational(1, 10), sp.Rational(1, 2), sp.pi / 2 * (-1) ** j) for j in range(joints)]
        f = Finger(rows, base=base)
        fingers.append(f)
        contacts.append(Contact(f.tip(), (-cb, -sb, 0), model, finger=k + 1, link=joints))
    return Grasp(Hand(fingers), contacts, p=(0, 0, 1))


def test_rows_turning_with_an_angle_are_turned_back():
    """Rz(q)·B: every column turns with q about ẑ, so the rows come back as B (q gone), in F."""
    q = sp.Symbol("q")
    Rz = sp.Matrix([[sp.cos(q), -sp.sin(q), 0], [sp.sin(q), sp.cos(q), 0], [0, 0, 1]])
    B = sp.Matrix([[1, 0, 2, 1], [0, 1, 0, 2], [3, 0, 1, 3]])
    pm = PolyMatrix.from_matrix(Rz * B)
    F = pm.ctx.arith()
    which, rows = turned_rows(F, [[F.to(x) for x in row] for row in pm.rows], [0, 1, 2], 1)
    assert which == (0, 1, 2) and sp.Matrix([[pm.ctx.to_expr(F.back(x)) for x in row] for row in rows]) == B
    # a column that does not turn with q (the fourth, constant) keeps the pivots from turning
    M = (Rz * B).row_join(sp.Matrix([1, 0, 0]))
    pm = PolyMatrix.from_matrix(M)
    F = pm.ctx.arith()
    assert turned_rows(F, [[F.to(x) for x in row] for row in pm.rows], [0, 4], 1) is None


@pytest.mark.parametrize("grasp", [lambda: _twisted(4), lambda: _twisted(3, "SF"), lambda: _twisted(3, symbolic=True),
                                   lambda: models.fingers_on_sphere(3, "HF", True, joints=4)],
                         ids=["twisted 4R HF", "twisted 3R SF", "symbolic DH 3R", "sphere 4R"])
def test_turning_back_leaves_every_basis_and_minor_as_it_was(grasp, monkeypatch):
    """adj(Rᵀ J_C) Rᵀ B = adj(J_C) B: the analysis is the same with the rows turned back or not (same seed)."""
    monkeypatch.setenv("GRASPSYM_SEED", "5")
    monkeypatch.setattr(blocks, "EXPANDED", 10**9)      # every entry expanded: Cramer's products differ by frame
    g = grasp()
    turned = analyze(g)
    monkeypatch.setattr(blocks, "_turn_back", lambda *args: None)
    plain = analyze(g)
    for name in ("N_A", "N_J", "N_G", "N_GT", "N_JT"):
        a, b = getattr(turned, name), getattr(plain, name)
        assert a.basis == b.basis and a.pivot_minor == b.pivot_minor, name


def test_the_pivot_joints_of_a_twisted_chain_are_its_last():
    """A twisted 6R finger's hand-only motions: pivots on the last three joints, whose minor (8 terms) depends
    on two angles; the first three's would depend on five (323 terms)."""
    a = analyze(_twisted(6))
    minor = a.N_J.minor_factors
    used = set().union(*[f.free_symbols for f, _ in minor])
    assert used <= {sp.Symbol(f"t{k}_{j}", real=True) for k in range(3) for j in (5, 6)}


def test_large_block_entries_are_shown_as_cramers_products_of_the_same_value():
    """A twisted 5R finger's kernel entries (hundreds of terms) are shown as Σ_j B_jb·cof_ja: fewer
    operations, and at a random point (40 digits) every entry equals the expanded one's."""
    from graspsym.algebra import nullspace
    from graspsym.grasping.analysis import world_constraints
    Aw, blk = world_constraints(_twisted(5))
    cramer = nullspace(Aw, blocks=blk).basis
    expanded_at = blocks.EXPANDED
    try:
        blocks.EXPANDED = 10**9
        expanded = nullspace(Aw, blocks=blk).basis
    finally:
        blocks.EXPANDED = expanded_at
    assert sum(sp.count_ops(v) for v in cramer) < 0.8 * sum(sp.count_ops(v) for v in expanded)
    point = {x: sp.Rational(k + 3, 7 + k) for k, x in enumerate(sorted(Aw.free_symbols, key=str))}
    both = sp.Matrix.hstack(*cramer, *expanded)
    values = {f: sp.Float(sp.N(f.xreplace(point), 45), 45) for f in both.atoms(sp.sin, sp.cos)}
    at = both.xreplace(values)
    n = len(cramer)
    assert n and all(abs(at[i, j] - at[i, j + n]) < sp.Float(10, 45) ** -30 * (1 + abs(at[i, j + n]))
                     for i in range(at.rows) for j in range(n))


def test_a_cofactor_shared_by_a_soft_fingers_entries_is_counted_once(monkeypatch):
    """An entry is shown as Cramer's products when the leaves not shown yet have no more terms than it: a twisted
    soft finger's cofactors are shared by the entries of every right-hand side and counted once, so some
    entries are shown so though their own products are longer than they are (their value is the entry's:
    the test above)."""
    from graspsym.algebra import nullspace
    from graspsym.grasping.analysis import world_constraints
    chosen, choose = {}, blocks._Block._cramer_entries
    monkeypatch.setattr(blocks._Block, "_cramer_entries", lambda self: chosen.setdefault(id(self), self) and choose(self))
    Aw, blk = world_constraints(_twisted(4, "SF"))
    basis = nullspace(Aw, blocks=blk).basis

    def own(b, a, c):                         # the terms of entry X[a][c]'s products, none shown before
        cof, B = b.cramer
        return sum(len(cof[j][a]) + (len(B[j][c]) if len(B[j][c]) > 1 else 0) for j in range(len(B))
                   if B[j][c] and cof[j][a])
    for b in chosen.values():
        picked = choose(b)
        assert picked and any(own(b, a, c) > len(b.X[a][c]) for a, c in picked)
        assert all(len(b.X[a][c]) <= blocks.EXPANDED for a, row in enumerate(b.X) for c, _ in enumerate(row)
                   if (a, c) not in picked and own(b, a, c) <= len(b.X[a][c]))
    assert len(chosen) == 3
    assert len(basis) == Aw.cols - 12 and all(v.has(sp.sin) for v in basis)
