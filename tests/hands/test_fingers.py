"""Fingers (DH and planar chains, joint axes, Craig's table): kinematics, read-only values, subs/moved."""
import pytest
import sympy as sp

from graspsym import Finger, Hand, JointKind, is_zero
from graspsym.kinematics.spatial import rot_z, transform

q1, q2, d = sp.symbols("q1 q2 d", real=True)


def test_planar_chain_forward_kinematics():
    f = Finger.planar([1, 2], [q1, q2], base=(1, 0))
    tip = f.tip()
    assert is_zero(tip[0] - (1 + sp.cos(q1) + 2 * sp.cos(q1 + q2)))
    assert is_zero(tip[1] - (sp.sin(q1) + 2 * sp.sin(q1 + q2)))
    assert f.kinds == (JointKind.R, JointKind.R) and f.q == (q1, q2) and f.planar


def test_dh_row_of_wrong_length_or_kind():
    with pytest.raises(ValueError, match=r"dh\[1\]: expected a DH row \(θ, d, a, α\) .*got length 3"):
        Finger([(0, 0, 1, 0), (0, 0, 1)])
    with pytest.raises(ValueError, match=r"dh\[0\]: joint kind must be 'R' or 'P'"):
        Finger([(0, 0, 1, 0, "S")])
    with pytest.raises(TypeError, match="dh: expected a sequence of DH rows"):
        Finger(5)
    with pytest.raises(ValueError, match="q: expected one joint variable per link"):
        Finger.planar([1, 1], [q1])


def test_links_checked():
    f = Finger.planar([1, 1], [q1, q2], name="index")
    with pytest.raises(ValueError, match="link: finger index has links 0..2, got 3"):
        f.link_point(3, (0, 0))


def test_fingers_and_hands_are_read_only():
    f = Finger.planar([1, 1], [q1, q2])
    h = Hand([f])
    with pytest.raises(AttributeError, match="Finger is read-only"):
        f.base = sp.eye(4)
    with pytest.raises(AttributeError, match="Hand is read-only"):
        h.fingers = ()
    with pytest.raises(TypeError):
        f.frames[1][0, 3] = 7


def test_subs_and_moved():
    f = Finger.planar([1, 1], [q1, q2], name="index")
    g = f.subs({q1: 0, q2: sp.pi / 2})
    assert g.tip() == sp.Matrix([1, 1, 0]) and g.name == "index" and g.planar and g.q == (0, sp.pi / 2)
    T = transform(rot_z(sp.pi / 2), (0, 0, 1))
    m = g.moved(T)
    assert m.tip() == sp.Matrix([-1, 1, 1]) and not m.planar
    assert m.kinds == g.kinds and m.dh == g.dh


def test_display():
    f = Finger([(q1, 0, 1, 0), (0, d, 0, 0, "P")], name="f")
    assert str(f).splitlines()[0] == "Finger f (RP, 2 joints)"
    assert r"\mathrm{P}" in sp.latex(f)
    assert str(Hand([f])).startswith("Hand : palm + 1 fingers, n_q = 2")


def _numbers(M, values):
    import numpy as np
    return np.array(M.subs(values).evalf(), float)


def _same_chain(f, g, q, trials=3, seed=0, links="all"):
    """Frames (every link's, or the last one's: ``links="tip"``, for conventions that put the
    intermediate frames elsewhere on the same links) and Z of two fingers agree at random joint values."""
    import numpy as np
    rng = np.random.default_rng(seed)
    hf, hg = Hand([f]), Hand([g])
    for _ in range(trials):
        v = {x: rng.uniform(-3, 3) for x in q}
        for A, B in (zip(f.frames, g.frames) if links == "all" else [(f.frames[-1], g.frames[-1])]):
            assert np.abs(_numbers(A, v) - _numbers(B, v)).max() < 1e-10
        c = f.tip()
        assert np.abs(_numbers(hf.Z((1, f.n), c), v) - _numbers(hg.Z((1, g.n), c), v)).max() < 1e-10


def test_a_finger_from_its_joint_axes_is_the_same_as_from_its_dh_table():
    """The paradigmatic hand's index finger (SynGrasp): DH table, then product of exponentials from the
    DH finger's own home axes and link frames, then URDF-style joints — one chain, three descriptions."""
    q = sp.symbols("q1:5", real=True)
    B = sp.Matrix([[0, -1, 0, -24], [1, 0, 0, 73], [0, 0, 1, 0], [0, 0, 0, 1]])
    dh = Finger([(q[0], 0, 0, -sp.pi / 2), (q[1], 0, 37, 0), (q[2], 0, 30, 0), (q[3], 0, 15, 0)], base=B)
    home = {x: 0 for x in q}
    Binv = B.inv()
    joints = [("R", Binv[:3, :3] * z.subs(home), (Binv * sp.Matrix([*zeta.subs(home), 1]))[:3, 0])
              for _, z, zeta in dh.joint_axes()]
    frames = [Binv * F.subs(home) for F in dh.frames[1:]]
    poe = Finger.from_axes(joints, q, tip=frames[-1], home=frames[:-1], base=B)
    _same_chain(dh, poe, q)
    # URDF-style: the joint frame in the parent link (DH: Rot_z(θ) first, so origin = the previous DH
    # row's constant part), axis ẑ
    from graspsym.hands import dh_transform
    origins = [transform()] + [dh_transform(0, 0, a, al) for (_, _, a, al) in dh.dh[:-1]]
    urdf = Finger.chain([("R", q[k], origins[k], (0, 0, 1)) for k in range(4)], base=B * transform())
    tip = dh_transform(0, 0, *dh.dh[-1][2:])
    urdf_tip = Finger(None, base=B, _steps=[*urdf.steps[:-1], (*urdf.steps[-1][:5], tip)])
    _same_chain(dh, urdf_tip, q, links="tip")         # URDF's link frames sit at the joints, DH's at the next


def test_prismatic_joints_and_oblique_axes_from_axes():
    """A PR chain with an oblique revolute axis: the product of exponentials by hand at one configuration."""
    d, t = sp.symbols("d t", real=True)
    u = (1, 1, 0)                                                   # normalised exactly to (1, 1, 0)/√2
    f = Finger.from_axes([("P", (0, 0, 2)), ("R", u, (1, 0, 0))], [d, t], tip=(1, 0, 1))
    assert f.kinds == (JointKind.P, JointKind.R)
    axis = f.joint_axes()[1][1]
    assert list(axis) == [sp.sqrt(2) / 2, sp.sqrt(2) / 2, 0]
    # at t = π the tip (1, 0, 1) turns about the axis through (1, 0, 0) along (1, 1, 0)/√2: (1, 0, −1),
    # then the slide lifts it by d
    assert list(f.tip().subs({t: sp.pi, d: 3})) == [1, 0, 2]


def test_craigs_modified_dh_matches_the_standard_table():
    """A planar 2R arm in Craig's convention (a_{i−1}, α_{i−1}, d_i, θ_i) with the tool row, against Finger.planar."""
    q1, q2 = sp.symbols("q1 q2", real=True)
    craig = Finger.modified_dh([(0, 0, 0, q1), (2, 0, 0, q2)], tip=(1, 0, 0, 0))
    _same_chain(Finger.planar([2, 1], [q1, q2]), craig, (q1, q2), links="tip")   # Craig's frame i is at joint i


def test_chains_refuse_what_is_not_a_chain():
    q = sp.Symbol("q")
    with pytest.raises(ValueError, match="nonzero direction"):
        Finger.from_axes([("R", (0, 0, 0), (0, 0, 0))], [q], tip=(1, 0, 0))
    with pytest.raises(ValueError, match="one joint variable per joint"):
        Finger.from_axes([("R", (0, 0, 1), (0, 0, 0))], [q, q], tip=(1, 0, 0))
    with pytest.raises(ValueError, match="R' or 'P"):
        Finger.chain([("S", q, transform(), (0, 0, 1))])
    with pytest.raises(ValueError, match="home"):
        Finger.from_axes([("R", (0, 0, 1), (0, 0, 0))] * 2, [q, q], tip=(1, 0, 0), home=[])
    with pytest.raises(ValueError, match="rotation|det|orthogonal"):
        Finger.chain([("R", q, sp.diag(1, 1, -1, 1), (0, 0, 1))])
    g = Finger.from_axes([("R", (0, 0, 1), (0, 0, 0))], [q], tip=(1, 0, 0))
    assert g.subs({q: sp.pi / 2}).tip().T == sp.Matrix([[0, 1, 0]])
    assert g.moved(transform(p=(0, 0, 5))).tip()[2] == 5
    assert "axis=[0, 0, 1]" in str(g) and r"\hat z_j" in sp.latex(g)


@pytest.mark.parametrize("call, error, message", [
    (lambda f: f.shifted([1, "x"]), TypeError, r"dq\[1\]: expected a number or SymPy expression, got the string 'x'"),
    (lambda f: f.shifted("xy"), TypeError, "dq: expected a list of values"),
    (lambda f: Finger.planar([1], [sp.Symbol("q")], base_angle="x"), TypeError, "base_angle: expected a number"),
    (lambda f: Finger.planar("12", [1, 2]), TypeError, "lengths: expected a list of values"),
    (lambda f: Finger.modified_dh([(0, 0, 0, sp.Symbol("q"))], tip={1: 2}), TypeError, "tip: expected a vector of "
     "length 4"),
])
def test_bad_arguments_are_named(call, error, message):
    with pytest.raises(error, match=message):
        call(Finger.planar([1, 1], sp.symbols("q1 q2")))
