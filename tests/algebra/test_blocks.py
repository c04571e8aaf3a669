"""Block-angular kernels: finger by finger, with unexpanded coupling minors."""
import random

import pytest
import sympy as sp

from graspsym import models, nullspace, rank
from graspsym.algebra.blocks import block_kernel
from graspsym.algebra.minors import Unexpanded
from graspsym.algebra.polymatrix import PolyMatrix
from graspsym.grasping.analysis import world_constraints
from graspsym.numeric import svd_crosscheck


def _exact_point_check(A, basis, seed=0):
    """A·v at an exact rational point of the circles, evaluated through cse (exact numbers)."""
    rng = random.Random(seed)
    atoms = {f for e in list(A) + [x for v in basis for x in v] for f in e.atoms(sp.sin, sp.cos)}
    angles = sorted({s for f in atoms for s in f.args[0].free_symbols}, key=sp.default_sort_key)
    base = {}
    for ang in angles:
        t = sp.Rational(rng.randint(1, 9), rng.randint(1, 9))
        base[sp.sin(ang)] = 2 * t / (1 + t**2)
        base[sp.cos(ang)] = (1 - t**2) / (1 + t**2)
    # sums of angles (the basis may be written over θ2 + θ3): by the addition formulas at the same point
    rep = {f: sp.expand_trig(f).xreplace(base) for f in atoms}
    B = sp.Matrix.hstack(*basis).xreplace(rep)          # the point first: cse would take sums of angles apart
    subs, (Bc,) = sp.cse([B])
    values = {}
    for sym, e in subs:
        values[sym] = sp.expand(e.xreplace(values))
    Bx = Bc.xreplace(values).applyfunc(sp.expand)
    return (A.xreplace(rep) * Bx).applyfunc(lambda e: sp.expand(sp.radsimp(e)))


def test_soft_fingers_on_a_sphere_structured_kernel():
    # three 3R fingers with soft contacts, every joint angle symbolic: the coupling system's
    # minors mix all three fingers and are kept unexpanded (this case did not finish in 150 s
    # when expanded)
    g = models.fingers_on_sphere(3, "SF", symbolic=True)
    Aw, blocks = world_constraints(g)
    ns = nullspace(Aw, blocks=blocks)
    assert ns.nullity == 3 and ns.rank == rank(g.A) == 12
    k = block_kernel(PolyMatrix.from_matrix(Aw), blocks, 3, 0)
    assert any(isinstance(num, Unexpanded) for vec in k.vectors for num, _ in vec)
    assert any(isinstance(m, Unexpanded) for m in k.minors)
    check = svd_crosscheck(g.A, ns, samples=4)
    assert check["max_residual"] <= 1e-12 and check["nullity_agrees"]
    assert _exact_point_check(g.A, ns.basis) == sp.zeros(g.A.rows, ns.nullity)
    assert "adjugate" in ns.verified


def test_mixed_contacts_symbolic():
    g = models.fingers_on_sphere(3, ["HF", "SF", "PwoF"], symbolic=True)
    Aw, blocks = world_constraints(g)
    ns = nullspace(Aw, blocks=blocks)
    assert ns.nullity == g.A.cols - rank(g.A)
    check = svd_crosscheck(g.A, ns, samples=4)
    assert check["max_residual"] <= 1e-12 and check["nullity_agrees"]


def test_block_and_whole_matrix_solves_agree():
    g = models.two_finger_disk("HF", symbolic=True)
    Aw, blocks = world_constraints(g)
    by_block, whole = nullspace(Aw, blocks=blocks), nullspace(Aw)
    assert by_block.nullity == whole.nullity
    assert rank(by_block.matrix().row_join(whole.matrix())) == whole.nullity


def test_unexpanded_entries_hold_their_leaves_in_flint_once():
    """A soft-finger grasp's shared motions are unexpanded: their leaves X_k[a, b] stay in the block's
    FLINT ring (no conversion), one object however many shared motions read them; expanding a tree
    (``to_ring``) converts them, and the result is the kernel vector (A_w · v = 0 exactly)."""
    from graspsym.algebra import flintring
    from graspsym.algebra.kernel import verify
    if not flintring.enabled():
        pytest.skip("the FLINT path is off")
    g = models.fingers_on_sphere(3, "SF", symbolic=True)
    Aw, blocks = world_constraints(g)
    pm = PolyMatrix.from_matrix(Aw)
    k = block_kernel(pm, blocks, 3, 0)
    trees = [num for vec in k.vectors for num, _ in vec if isinstance(num, Unexpanded)]
    leaves = {}
    for t in trees:
        for _, factors in t.terms:
            for f in factors:
                if not isinstance(f, Unexpanded):
                    leaves.setdefault(id(f), f)
    held = [f for f in leaves.values() if isinstance(f, flintring.Pending)]
    assert len(trees) >= 9 and len(held) >= 9
    # the same leaf object in the trees of different shared motions
    per_tree = [{id(f) for _, fs in t.terms for f in fs if isinstance(f, flintring.Pending)} for t in trees]
    assert any(a & b for i, a in enumerate(per_tree) for b in per_tree[i + 1:])
    R = pm.ring
    assert all(type(t.to_ring(R)) is type(R.zero) for t in trees)      # PolyElements, the leaves converted
    assert verify(pm, k.vectors)                                       # exact, through to_ring


def test_a_finger_following_a_coupled_motion_keeps_its_large_entries_as_products(monkeypatch):
    """BarrettHand at its cylinder grasp (its 2R finger couples the shared motions): a finger following a coupled
    motion s has entries of up to 1,500 terms, kept as Σ_b X[a, b]·s_b where its leaves have no more terms (some
    a fifth as many); each such sum, expanded and reduced, is the entry the solve found."""
    from graspsym import catalogue, shapes
    from graspsym.algebra import blocks as blocks_module, flintring
    if not flintring.enabled():
        pytest.skip("the FLINT path is off")
    h = catalogue.barrett_hand()
    tips = [f.tip().xreplace(h.posture("cylinder")) for f in h.fingers]
    centre = sp.Matrix([round(float(sum(t[k] for t in tips) / len(tips))) for k in range(3)])
    g = shapes.grasp_at_tips(h, shapes.AimedAt(centre), "HF", posture="cylinder", rational=1e-6)
    Aw, blocks = world_constraints(g)
    pm = PolyMatrix.from_matrix(Aw)
    seen, form = [], blocks_module._products_form
    monkeypatch.setattr(blocks_module, "_products_form", lambda *args: seen.append((args[3], form(*args))) or seen[-1][1])
    block_kernel(pm, blocks, 3, 0)
    kept = [(x, y) for Nk, out in seen for x, y in zip(Nk, out) if isinstance(y, Unexpanded)]
    assert len(kept) >= 4 and all(len(x) > blocks_module.EXPANDED for x, _ in kept)
    F = pm.ctx.arith()
    size = lambda t: sum(size(f) if isinstance(f, Unexpanded) else len(flintring.force(f)) for _, fs in t.terms for f in fs)
    assert all(size(y) <= len(x) for x, y in kept)
    assert max(len(x) for x, _ in kept) > 1000 and any(4 * size(y) < len(x) for x, y in kept)
    for x, y in kept:
        assert F.normal(y.expanded_in(F)) == x


def test_a_grasp_of_numbers_follows_its_coupled_motions():
    """A grasp whose matrix is all numbers (two planar 2R fingers on a disk at a posture): its fingers follow the
    coupled shared motions with rational entries (the products' form is for ring elements only)."""
    from graspsym import analyze
    g = models.two_finger_disk("HF")
    N = analyze(g).N_A
    assert not g.A.free_symbols and N.nullity and (g.A * N.matrix()).is_zero_matrix
