"""MJCF in: bodies, hinge and slide joints, default classes and childclass, every orientation in the file's angle unit,
joint equalities as S, sites as links; refusals by name; and frames and Jacobians checked against MuJoCo (when
installed: mj_kinematics, mj_jacSite and mj_jacBody at random configurations)."""
import numpy as np
import pytest
import sympy as sp

from graspsym.errors import FileFormatError
from graspsym.hands.mjcf import ADROIT_MJCF, MjcfError, load_mjcf

#: degrees (MJCF's default) and an Euler sequence of fixed and moving axes; nested classes, a childclass, a
#: class on a joint; quat, axisangle, euler, xyaxes and zaxis; two joints in one body (a hinge off its body's
#: origin, then a slide), a ref, a <frame>; a joint equality; sites on bodies and fingertips
FEATURES = """<mujoco model="features">
  <compiler eulerseq="zYx" boundmass="0.001" boundinertia="1e-6"/>
  <default>
    <joint axis="0 1 0" range="-30 60"/>
    <default class="finger"><joint damping="1"/><site size="0.005"/>
      <default class="side"><joint axis="0 0 1" range="-15 15"/></default>
    </default>
  </default>
  <worldbody>
    <light pos="0 0 1"/>
    <body name="palm" pos="0 0 0.1" quat="0.9238795 0 0 0.3826834" childclass="finger">
      <geom type="box" size="0.04 0.04 0.01"/>
      <site name="palm_centre" pos="0 0 0.01"/>
      <body name="f1_base" pos="0.03 0.02 0.01" euler="10 20 -35">
        <joint name="f1_spread" class="side"/>
        <body name="f1_prox" pos="0 0 0.01" axisangle="1 1 0 15">
          <joint name="f1_flex" pos="0 0 0.005" ref="5"/>
          <body name="f1_dist" pos="0 0 0.04" xyaxes="1 0 0.2 0 1 0">
            <joint name="f1_dist" range="0 90"/>
            <site name="f1_tip" pos="0 0 0.03"/>
          </body>
        </body>
      </body>
      <frame pos="-0.03 0 0.01" euler="0 0 90">
        <body name="f2_base" zaxis="0.1 0.2 1">
          <joint name="f2_flex" pos="0.002 0 0"/>
          <joint name="f2_slide" type="slide" axis="0 0 1" range="0 0.02"/>
          <body name="f2_dist" pos="0 0 0.05" euler="0 7.5 0">
            <joint name="f2_dist"/>
            <site name="f2_tip" pos="0 0.001 0.025" euler="0 90 0"/>
            <site name="f2_pad" pos="0.004 0 0.015" euler="0 0.57 0"/>
          </body>
        </body>
      </frame>
    </body>
  </worldbody>
  <equality><joint joint1="f1_dist" joint2="f1_flex" polycoef="0.1 0.5 0 0 0"/></equality>
  <actuator><motor joint="f1_flex"/></actuator>
  <tendon><fixed name="t"><joint joint="f2_flex" coef="1"/></fixed></tendon>
</mujoco>"""


def test_every_feature_reads_in_the_files_angle_unit():
    m = load_mjcf(FEATURES)
    assert m.palm == "world" and m.tips == ["f1_tip", "f2_dist"]          # f2_dist has two sites: it ends there
    assert m.joint_names == ["f1_spread", "f1_flex", "f1_dist", "f2_flex", "f2_slide", "f2_dist"]
    assert m.limits["f1_spread"] == (-sp.pi / 12, sp.pi / 12) and m.limits["f1_dist"] == (0, sp.pi / 2)
    assert m.limits["f2_slide"] == (0, sp.Rational(1, 50)) and m.joint_types["f2_slide"] == "slide"
    q = m.hand.q
    # f1_dist = ref1 + a0 + a1 (f1_flex − ref2): 0 + 1/10 + 1/2 (q − 5°)
    assert m.S[2, 1] == sp.Rational(1, 2) and m.offset[2] == sp.Rational(1, 10) - sp.pi / 72
    assert m.hand.coupling == m.S and m.z == (q[0], q[1], q[3], q[4], q[5])
    assert m.finger_link("f2_pad") == (2, 3) and m.finger_link("palm_centre") == "palm"
    assert set(m.sites) == {"palm_centre", "f1_tip", "f2_tip", "f2_pad"}
    notes = " | ".join(m.notes)
    assert "'f2_tip', 'f2_pad' hang off it" in notes and "<geom> ×1" in notes and "<tendon> ×1" in notes
    rotation = m.link_frame("palm")[:3, :3]
    assert all(x.is_Rational for x in rotation) and rotation.T * rotation == sp.eye(3)     # the quaternion, exactly
    # degrees on the half-degree grid are exact (10°, 20°, −35°, 15°, 7.5°: multiples of π/360); 0.57° is not
    (site, attr, written, used, bound), = m.approximated
    assert (site, attr, written, used[0], used[2]) == ("<f2_pad>", "euler", (0.0, 0.57, 0.0), 0, 0) and bound <= 1e-12
    assert abs(sp.N(used[1] - sp.Rational(57, 100) * sp.pi / 180, 30)) <= bound
    assert m.link_frame("f2_base")[:3, :3] != sp.eye(3) and m.hand.fingers[1].steps[2][3][0, 2] == sp.sin(sp.pi / 24)


def _mujoco_check(text, m, tol, trials=3, seed=0, path=None, only=None):
    mujoco = pytest.importorskip("mujoco")
    model = mujoco.MjModel.from_xml_path(path) if path else mujoco.MjModel.from_xml_string(text)
    data = mujoco.MjData(model)
    rng = np.random.default_rng(seed)
    names = [lk for lk in (only or m.links) if lk != "world"]
    # graspsym's frames and Z, compiled together once (sympy.lambdify evaluates the exact expressions in floats;
    # one cse over all of them: a chain's frames share their products)
    Z = lambda lk: m.hand.Z(m.finger_link(lk), m.link_frame(lk)[:3, 3])
    on = [lk for lk in names if m.finger_link(lk) != "palm"]
    exprs = [m.link_frame(lk) for lk in names] + [Z(lk) for lk in on]
    every = sp.lambdify(m.hand.q, exprs, "numpy", cse=True)
    at = {}                                             # the values at one configuration, computed once

    def compiled(k):
        return lambda *v: at.setdefault(v, every(*v))[k]
    links = {lk: compiled(k) for k, lk in enumerate(names)}
    Zs = {s: compiled(len(names) + k) for k, s in enumerate(on) if s in m.sites}
    Zb = {b: compiled(len(names) + k) for k, b in enumerate(on) if b not in m.sites}
    cols = [model.jnt_dofadr[model.joint(n).id] for n in m.joint_names]
    worst = 0.0
    for _ in range(trials):
        values = rng.uniform(-1.0, 1.0, len(m.joint_names))
        for n, x in zip(m.joint_names, values):
            data.qpos[model.jnt_qposadr[model.joint(n).id]] = x
        mujoco.mj_kinematics(model, data)
        mujoco.mj_comPos(model, data)
        palm = data.body(m.palm)                           # {N}: the palm's frame (the world's by default)
        Rp, pp = palm.xmat.reshape(3, 3), palm.xpos
        for lk, frame in links.items():
            T = np.array(frame(*values), float)
            site = lk in m.sites
            obj = data.site(lk) if site else data.body(lk)
            R, p = Rp.T @ obj.xmat.reshape(3, 3), Rp.T @ (obj.xpos - pp)
            worst = max(worst, np.abs(T[:3, :3] - R).max(), np.abs(T[:3, 3] - p).max())
        for table, jac, lookup in ((Zs, mujoco.mj_jacSite, model.site), (Zb, mujoco.mj_jacBody, model.body)):
            for name, Z in table.items():
                jacp, jacr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
                jac(model, data, jacp, jacr, lookup(name).id)
                ours = np.array(Z(*values), float)             # [d; l]: point velocity, then angular (world axes)
                theirs = np.vstack([Rp.T @ jacp, Rp.T @ jacr])[:, cols]
                worst = max(worst, np.abs(ours - theirs).max())
    assert worst < tol, worst


def test_frames_and_jacobians_equal_mujocos():
    """MuJoCo composes in floating point: the exact frames agree to 1e-12, the site whose 0.57° is approximated
    within its stated 1e-12 bound, to 2e-12."""
    _mujoco_check(FEATURES, load_mjcf(FEATURES), 2e-12)


RADIANS = """<mujoco><compiler angle="radian" eulerseq="XYZ" boundmass="0.001" boundinertia="1e-6"/>
  <worldbody><body name="hand"><freejoint/>
    <body name="a" pos="0.01 0 0" euler="0.1 0.2 0.3"><joint name="a1" axis="1 1 0"/>
      <body name="b" pos="0 0 0.04" axisangle="0 0 1 1.5707963268"><joint name="a2" axis="0 1 0" range="-1 1"/>
        <site name="tip" pos="0 0 0.02"/></body></body>
  </body></worldbody></mujoco>"""


def test_radians_a_free_hand_and_a_half_turn_written_in_decimals():
    m = load_mjcf(RADIANS)
    assert m.palm == "hand" and any("free joint" in n for n in m.notes)       # the free joint moves the palm
    assert m.recognised == [("body 'b'", "axisangle", 1.5707963268, sp.pi / 2)] and m.limits["a2"] == (-1, 1)
    assert m.approximated == []                                             # 0.1, 0.2, 0.3: multiples of 1/10
    fixed = RADIANS.replace("<freejoint/>", "")          # the decimals as written (approximated within 1e-12)
    as_written = load_mjcf(fixed, exact_pi=False)
    assert [a[0] for a in as_written.approximated] == ["a1", "a2"]      # the joints whose origins hold them
    _mujoco_check(fixed, as_written, 2e-12)


def test_the_shipped_adroit_hand_reads_as_a_wrist_and_five_fingers_and_equals_mujoco():
    m = load_mjcf(ADROIT_MJCF, palm="palm")
    assert [f.n for f in m.hand.fingers] == [4, 4, 4, 5, 5] and m.hand.nq == 22
    assert m.tips == ["ffdistal", "mfdistal", "rfdistal", "lfdistal", "thdistal"]
    with pytest.raises(MjcfError, match=r"share the moving joint 'WRJ1'.*palm='palm'"):
        load_mjcf(ADROIT_MJCF)
    _mujoco_check(None, m, 2e-12, trials=1, path=str(ADROIT_MJCF), only=["S_fftip", "S_thtip", "thdistal", "Tch_palm"])


def test_an_include_is_read_beside_the_main_file(tmp_path):
    (tmp_path / "finger.xml").write_text("<mujocoinclude><body name='f' pos='0.1 0 0'><joint name='j'/>"
                                         "<site name='tip' pos='0 0 0.05'/></body></mujocoinclude>")
    main = tmp_path / "hand.xml"
    main.write_text("<mujoco><worldbody><body name='palm'><include file='finger.xml'/></body></worldbody></mujoco>")
    assert load_mjcf(main).tips == ["tip"]
    with pytest.raises(MjcfError, match="an include is found beside the main file"):
        load_mjcf(main.read_text())


@pytest.mark.parametrize("body, match", [
    ("<body name='a'><joint name='j' type='ball'/><body name='b'><joint name='k'/></body></body>", "joint 'j' is 'ball'"),
    ("<body name='a'><joint name='j' type='spiral'/></body>", "type 'spiral' is not an MJCF joint type"),
    ("<body name='a' quat='1 0 0 0' euler='0 0 1'><joint name='j'/></body>", "orientations 'quat', 'euler' given"),
    ("<body name='a' quat='0 0 0 0'><joint name='j'/></body>", "the zero quaternion"),
    ("<body name='a'><joint name='j' class='nope'/></body>", "class 'nope' is not a <default> class"),
    ("<body name='a'><joint name='j' axis='0 0'/></body>", "joint 'j', axis: expected 3 numbers"),
    ("<body name='a'><joint name='j' axis='0 0 0'/></body>", "nonzero direction"),
    ("<composite type='grid' count='2 2 1'/>", "<composite> is not taken"),
    ("<body name='a'><joint name='j'/></body></worldbody><equality><weld body1='a'/></equality><worldbody>",
     "a weld equality closes a loop"),
    ("<body name='a'><joint name='j'/><body name='b'><joint name='k'/></body></body></worldbody><equality>"
     "<joint joint1='k' joint2='j' polycoef='0 1 0.5 0 0'/></equality><worldbody>", "is not linear"),
    ("<body name='a'><joint name='j'/></body></worldbody><equality><joint joint1='j'/></equality><worldbody>",
     "locks joint 'j'"),
])
def test_what_graspsym_cannot_take_is_refused_by_name(body, match):
    with pytest.raises(MjcfError, match=match) as info:
        load_mjcf(f"<mujoco><worldbody>{body}</worldbody></mujoco>")
    assert isinstance(info.value, FileFormatError) and str(info.value).startswith("MJCF text: ")
    with pytest.raises(MjcfError, match="the root element is <robot>; an MJCF's is <mujoco>"):
        load_mjcf("<robot name='r'/>")
    with pytest.raises(MjcfError, match="compiler coordinate='global'"):
        load_mjcf("<mujoco><compiler coordinate='global'/><worldbody/></mujoco>")


@pytest.mark.parametrize("text, match", [
    ("<mujoco><worldbody><body name='a'><joint name='j'/></body><body name='a'/></worldbody></mujoco>",
     "body 'a' is declared twice"),
    ("<mujoco><worldbody><body name='a'><joint name='j'/><body name='b'><joint name='j'/></body></body></worldbody>"
     "</mujoco>", "joint 'j' is declared twice"),
    ("<mujoco><worldbody><body name='a' xyaxes='1 0 0 2 0 0'><joint name='j'/></body></worldbody></mujoco>",
     "xyaxes: the y axis is parallel to the x axis"),
    ("<mujoco><compiler angle='grad'/><worldbody/></mujoco>", "<compiler angle='grad'>: expected 'degree' or 'radian'"),
    ("<mujoco><compiler eulerseq='xyw'/><worldbody/></mujoco>", "eulerseq='xyw'>: expected three of x, y, z"),
    ("<mujoco><worldbody><body name='a'><joint name='j'/></body></worldbody><equality><joint joint1='j' "
     "joint2='nope'/></equality></mujoco>", "no joint 'nope' in the file"),
    ("<mujoco><worldbody/></mujoco>", "palm: link 'world' has no links below it"),
    ("<mujoco><worldbody><body name='a'><joint name='j'/></body></worldbody></mujoco>", None),
])
def test_every_problem_with_a_model_is_an_mjcf_error_naming_the_element(text, match):
    if match is None:                             # the same model, named wrongly in the arguments
        for kwargs, said in (({"exact_pi": "yes"}, "exact_pi: expected True or False"),
                             ({"palm": 3}, "palm: expected a body name"), ({"tips": "a"}, "tips: expected a list")):
            with pytest.raises(TypeError, match=said):
                load_mjcf(text, **kwargs)
        with pytest.raises(MjcfError, match="tips: no link 'b' in the file"):
            load_mjcf(text, tips=["b"])
        return
    with pytest.raises(MjcfError, match=match) as info:
        load_mjcf(text)
    assert str(info.value).startswith("MJCF text: ")


def test_an_include_of_itself_is_refused_not_followed_forever(tmp_path):
    loop = tmp_path / "loop.xml"
    loop.write_text("<mujocoinclude><include file='loop.xml'/></mujocoinclude>")
    main = tmp_path / "main.xml"
    main.write_text("<mujoco><worldbody><include file='loop.xml'/></worldbody></mujoco>")
    with pytest.raises(MjcfError, match="<include> nested more than 20 deep"):
        load_mjcf(main)
    gone = tmp_path / "gone.xml"
    gone.write_text("<mujoco><worldbody><include file='finger.xml'/></worldbody></mujoco>")
    with pytest.raises(MjcfError, match=r"gone\.xml: <include file='finger\.xml'>: no such file beside it"):
        load_mjcf(gone)
    bare = tmp_path / "bare.xml"
    bare.write_text("<mujoco><worldbody><include/></worldbody></mujoco>")
    with pytest.raises(MjcfError, match="<include> without a file attribute"):
        load_mjcf(bare)


def test_the_loaders_and_optimal_forces_are_top_level_names():
    import graspsym
    from graspsym.grasping.optimal_forces import optimal_forces
    assert graspsym.load_mjcf is load_mjcf and graspsym.optimal_forces is optimal_forces
    assert {"load_mjcf", "load_urdf", "optimal_forces"} <= set(graspsym.__all__)
