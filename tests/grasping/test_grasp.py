"""The grasp: G̃, J̃, planar/spatial agreement, frame invariance, read-only values, at/moved, bad input."""
import random

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings, strategies as st, HealthCheck

from graspsym import Contact, Finger, Grasp, Hand, is_zero, models, nullspace, numeric_rank, rank
from graspsym.kinematics.spatial import L_select, rot_axis, transform


def _num(M):
    """An exact constant matrix in floats: each sin/cos atom once to 30 digits, then float arithmetic."""
    M = sp.Matrix(M)
    atoms = {a: sp.Float(a.evalf(30), 30) for a in M.atoms(sp.sin, sp.cos)}
    return np.array(M.xreplace(atoms).evalf(20).tolist(), dtype=float)


def test_G_tilde_T_is_object_velocity_at_contact_in_contact_frame():
    """Finite differences of a moving rigid body, point c_i, expressed in {C_i}."""
    rng = random.Random(1)
    for _ in range(5):
        c = [rng.uniform(-2, 2) for _ in range(3)]
        n = np.array([rng.uniform(-1, 1) for _ in range(3)]); n /= np.linalg.norm(n)
        p = sp.Matrix([rng.uniform(-1, 1) for _ in range(3)])
        contact = Contact(sp.Matrix(c).applyfunc(sp.nsimplify), [sp.Float(x, 30) for x in n], "SF")
        g = Grasp(Hand([]), [contact], p=p)
        v = np.array([rng.uniform(-1, 1) for _ in range(3)])
        w = np.array([rng.uniform(-1, 1) for _ in range(3)])
        nu = np.concatenate([v, w])
        # motion of the body point at c: x(t) = p + t v + Rot(w t) (c - p)
        h = 1e-6
        wn = np.linalg.norm(w)

        def x(t):
            Rt = _num(rot_axis(sp.Matrix(w / wn), wn * t))
            return _num(p).ravel() + t * v + Rt @ (np.array(c, float) - _num(p).ravel())

        vel = (x(h) - x(-h)) / (2 * h)
        R = _num(contact.R)
        expected = np.concatenate([R.T @ vel, R.T @ w])
        got = _num(g.G_tilde_i(0)).T @ nu
        assert np.allclose(got, expected, atol=1e-7)


def _random_dh_finger(rng, n, symbolic_q=None):
    rows = []
    for j in range(n):
        kind = rng.choice("RRRP")
        theta = symbolic_q[j] if (symbolic_q and kind == "R") else sp.Rational(rng.randint(-30, 30), 10)
        d = symbolic_q[j] if (symbolic_q and kind == "P") else sp.Rational(rng.randint(-10, 10), 10)
        rows.append((theta, d, sp.Rational(rng.randint(1, 10), 10), sp.Rational(rng.randint(-30, 30), 10), kind))
    return Finger(rows, base=transform(_cayley(rng), (sp.Rational(1, 3), sp.Rational(-1, 2), 1)))


def _cayley(rng):
    """A random proper rotation with rational entries: (I − S)(I + S)⁻¹ for a rational skew S."""
    a, b, c = (sp.Rational(rng.randint(-9, 9), rng.randint(1, 5)) for _ in range(3))
    S = sp.Matrix([[0, -c, b], [c, 0, -a], [-b, a, 0]])
    return (sp.eye(3) - S) * (sp.eye(3) + S).inv()


def test_J_tilde_is_derivative_of_contact_forward_kinematics_numeric():
    """Finite differences at random configurations and random proper bases: R_i J̃_i = [∂c/∂q; ω per joint rate]."""
    rng = random.Random(7)
    for trial in range(3):                  # 3, 2 and 4 joints (numeric angles are slow in SymPy's own arithmetic)
        n = rng.randint(2, 4)
        q = sp.symbols(f"q1:{n + 1}", real=True)
        finger = _random_dh_finger(rng, n, symbolic_q=q)
        local = (sp.Rational(1, 5), sp.Rational(-1, 4), sp.Rational(1, 3))
        c_q = finger.link_point(n, local)
        Rn_q = finger.link_frame(n)[:3, :3]
        q0 = {qj: sp.Rational(rng.randint(-30, 30), 10) for qj in q}
        c0 = c_q.subs(q0)
        contact = Contact(c0, (0, 0, 1), "SF", tangent=(1, 0, 0), finger=1, link=n)
        g = Grasp(Hand([finger.subs(q0)]), [contact])
        Jt = _num(g.J_tilde)
        R = _num(contact.R)
        f = sp.lambdify(q, c_q, "numpy")
        fR = sp.lambdify(q, Rn_q, "numpy")
        x0 = np.array([float(q0[qj]) for qj in q])
        h = 1e-6
        for j in range(n):
            e = np.zeros(n); e[j] = h
            dc = (np.array(f(*(x0 + e)), float) - np.array(f(*(x0 - e)), float)).ravel() / (2 * h)
            dR = (np.array(fR(*(x0 + e)), float) - np.array(fR(*(x0 - e)), float)) / (2 * h)
            W = dR @ np.array(fR(*x0), float).T
            w = np.array([W[2, 1], W[0, 2], W[1, 0]])
            assert np.allclose(R @ Jt[:3, j], dc, atol=1e-6)
            assert np.allclose(R @ Jt[3:, j], w, atol=1e-6)


def test_J_tilde_is_derivative_of_contact_forward_kinematics_symbolic():
    q = sp.symbols("q1:4", real=True)
    finger = Finger([(q[0], 0, 0, sp.pi / 2), (q[1], 0, 1, 0), (q[2], 0, sp.Rational(1, 2), 0)])
    c = finger.link_point(3, (0, 0, 0))
    contact = Contact(c, (0, 0, 1), "SF", tangent=(1, 0, 0), finger=1, link=3)
    g = Grasp(Hand([finger]), [contact])
    dc = c.jacobian(q)
    world = contact.R * g.J_tilde[:3, :]            # R_i J̃_i (translational rows) = ∂c/∂q
    for i in range(3):
        for j in range(3):
            assert is_zero(world[i, j] - dc[i, j])
    assert not is_zero(world[0, 0])


def test_planar_and_spatial_routes_agree():
    L = L_select()
    for g in (models.palm_two_fingers(4, "HF"), models.two_finger_disk("HF"), models.two_finger_disk("PwoF", symbolic=True)):
        g3 = g.spatial()
        for i in range(g.nc):
            assert (L * g3.G_tilde_i(i).T * L.T - g.G_tilde_i(i).T).applyfunc(sp.expand) == sp.zeros(3)
            assert (L * g3.J_tilde_i(i) - g.J_tilde_i(i)).applyfunc(sp.expand) == sp.zeros(3, g.nq)
        # planar H_i L J̃_i is J_i
        for i in range(g.nc):
            assert (g.contacts[i].H * L * g3.J_tilde_i(i) - g.J_i(i)).applyfunc(sp.expand) == sp.zeros(g.l[i], g.nq)


def test_frame_invariance():
    """Moving the grasp by (R_T, p_T): G̃ → blkdiag(R_T, R_T) G̃, J̃ unchanged, ranks unchanged."""
    RT = sp.Matrix([[sp.Rational(3, 5), -sp.Rational(4, 5), 0], [sp.Rational(4, 5), sp.Rational(3, 5), 0], [0, 0, 1]])
    RT = RT * sp.Matrix([[1, 0, 0], [0, 0, -1], [0, 1, 0]])
    T = transform(RT, (1, -2, sp.Rational(1, 2)))
    for g in (models.three_finger_sphere("HF"), models.basketball_palming(("HF", "PwoF")), models.palm_two_fingers(5).spatial()):
        gm = g.moved(T)
        assert (gm.G_tilde - sp.diag(RT, RT) * g.G_tilde).applyfunc(sp.expand) == sp.zeros(*g.G_tilde.shape)
        assert (gm.J_tilde - g.J_tilde).applyfunc(sp.expand) == sp.zeros(*g.J_tilde.shape)
        assert rank(gm.G) == rank(g.G) and rank(gm.J) == rank(g.J) and rank(gm.A) == rank(g.A)


def test_G_and_J_are_selections_and_constraint_matrix_is_J_minus_GT():
    g = models.fingers_on_sphere(3, ["HF", "SF", "PwoF"])
    assert g.G == g.G_tilde * g.H.T and g.J == g.H * g.J_tilde
    assert g.A == g.J.row_join(-g.G.T)
    assert g.G.shape == (6, 3 + 4 + 1) and g.J.shape == (8, 9)
    assert g.G_i(1) == g.G[:, 3:7] and g.J_i(2) == g.J[7:8, :]
    assert g.constraint_labels()[:4] == ["v_n,1", "v_t,1", "v_o,1", "v_n,2"]


# -- property-based ---------------------------------------------------------------
UNIT2 = [(1, 0), (0, 1), (-1, 0), (0, -1), (sp.Rational(3, 5), sp.Rational(4, 5)), (-sp.Rational(4, 5), sp.Rational(3, 5)),
         (sp.Rational(5, 13), -sp.Rational(12, 13))]
ANGLES = [0, sp.pi / 2, sp.pi / 3, -sp.pi / 4, sp.pi / 6, 2 * sp.pi / 3]


@st.composite
def planar_grasps(draw):
    nf = draw(st.integers(1, 3))
    fingers = []
    for k in range(nf):
        n = draw(st.integers(1, 3))
        lengths = [sp.Rational(draw(st.integers(1, 5)), 2) for _ in range(n)]
        q = [draw(st.sampled_from(ANGLES)) for _ in range(n)]
        fingers.append(Finger.planar(lengths, q, base=(draw(st.integers(-3, 3)), 0)))
    hand = Hand(fingers)
    contacts = []
    for k in range(draw(st.integers(1, 4))):
        fk = draw(st.integers(0, nf - 1))
        link = draw(st.integers(1, fingers[fk].n))
        c = fingers[fk].link_point(link, (0, 0))[:2, :]
        contacts.append(Contact(c, draw(st.sampled_from(UNIT2)), draw(st.sampled_from(["PwoF", "HF"])), finger=fk + 1, link=link))
    return Grasp(hand, contacts, p=(draw(st.integers(-2, 2)), draw(st.integers(0, 3))))


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(planar_grasps())
def test_random_planar_grasps_shapes_ranks_and_kernels(g):
    nl = sum(g.l)
    assert g.G.shape == (3, nl) and g.J.shape == (nl, g.nq) and g.A.shape == (nl, g.nq + 3)
    r = rank(g.A)
    assert r == numeric_rank(g.A)[0]
    ns = nullspace(g.A)
    assert ns.rank == r and len(ns.basis) == g.A.cols - r
    for v in ns.basis:
        assert (g.A * v).applyfunc(lambda e: sp.expand(e)) == sp.zeros(nl, 1)
    if ns.basis:
        assert rank(ns.matrix()) == len(ns.basis)
    # planar construction = selection of the spatial one
    g3 = g.spatial()
    L = L_select()
    assert (L * g3.G_tilde_i(0).T * L.T - g.G_tilde_i(0).T).applyfunc(sp.expand) == sp.zeros(3)


def test_at_nominal_configuration_equals_the_numeric_model():
    gs_ = models.fingers_on_sphere(3, "HF", symbolic=True)
    nominal = {}
    for k in range(3):
        t = sp.symbols(f"theta{k + 1}_1:4", real=True)
        nominal.update({t[0]: 0, t[1]: sp.pi / 2, t[2]: -sp.pi / 2})
    g_at = gs_.at(nominal)
    g_num = models.fingers_on_sphere(3, "HF")
    for M, N in ((g_at.G, g_num.G), (g_at.J, g_num.J)):
        assert M.shape == N.shape and all(is_zero(a - b) for a, b in zip(M, N))


def test_at_planar_keeps_the_grasp_planar_and_refuses_bad_values():
    g = models.two_finger_disk("HF", symbolic=True)
    syms = sorted(g.A.free_symbols, key=str)
    g2 = g.at({syms[0]: 1})
    assert g2.planar and g2.A.shape == g.A.shape and syms[0] not in g2.A.free_symbols
    with pytest.raises(TypeError, match="values: expected a dict"):
        g.at([1, 2])
    with pytest.raises(TypeError, match="values: keys must be SymPy symbols"):
        g.at({"q1": 0})


def test_grasp_is_read_only_and_consistent():
    g = models.two_finger_disk("HF")
    with pytest.raises(AttributeError, match="Grasp is read-only"):
        g.contacts = ()
    with pytest.raises(TypeError):
        g.G[0, 0] = 1
    assert isinstance(g.contacts, tuple) and g.A == g.J.row_join(-g.G.T)


def test_moved_keeps_names_and_moves_every_part():
    g = models.two_finger_disk("HF")
    T = transform(sp.eye(3), (0, 0, 5))
    gm = g.moved(T)
    assert not gm.planar and gm.p == sp.Matrix([0, 2, 5])
    assert [c.name for c in gm.contacts] == [c.name for c in g.contacts]
    assert [f.tip() - sp.Matrix([0, 0, 5]) for f in gm.hand.fingers] == [f.tip() for f in g.hand.fingers]


def test_mismatched_dimensions():
    f = Finger([(0, 0, 1, 0)])                    # a spatial finger
    with pytest.raises(ValueError, match="hand: a planar grasp needs a planar hand"):
        Grasp(Hand([f]), [Contact((1, 0), (1, 0), finger=1, link=1)])
    with pytest.raises(ValueError, match="contacts: planar .* cannot be mixed"):
        Grasp(Hand([]), [Contact((1, 0), (1, 0)), Contact((1, 0, 0), (1, 0, 0))])
    with pytest.raises(ValueError, match="contacts: expected at least one Contact"):
        Grasp(Hand([]), [])
    with pytest.raises(TypeError, match=r"contacts\[0\]: expected a Contact"):
        Grasp(Hand([]), ["tip"])


def test_contact_on_missing_link_or_finger():
    f = Finger.planar([1, 1], [0, 0])
    with pytest.raises(ValueError, match=r"contacts\[0\].link: finger 1 has links 1..2, got link 3"):
        Grasp(Hand([f]), [Contact((1, 0), (1, 0), finger=1, link=3)])
    with pytest.raises(ValueError, match=r"contacts\[0\].finger: the hand has fingers 1..1, got finger 5"):
        Grasp(Hand([f]), [Contact((1, 0), (1, 0), finger=5, link=1)])


def test_grasp_shows_contacts_and_block_labelled_matrices():
    g = models.palm_two_fingers(4, "PwoF")
    text = str(g)
    assert "PwoF contact at [-1, 1], n = [1, 0], on finger 1, link 1" in text
    assert "G (columns by contact: PwoF×1 | PwoF×1 | PwoF×1 | PwoF×1)" in text
    assert "J (rows v_n,1, v_n,2, v_n,3, v_n,4)" in text
    tex = sp.latex(g)
    assert r"G &= \left[\begin{array}{c|c|c|c}" in tex and r"J &= \left[\begin{array}{c|c}" in tex
    assert r"\hline" in tex and r"\text{tip 1, PwoF on finger 1, link 1: }" in tex


def test_wide_symbolic_matrices_are_split_to_fit_and_stay_equal():
    from graspsym.printing.display import WIDTH, width
    g = models.two_finger_disk("HF", symbolic=True)
    shown = g.show("A")
    assert len(shown.lines) > 1                                   # split by finger and object twist
    for line in shown._repr_latex_().split(r"\\")[:-1]:
        assert width(line) <= WIDTH + 10
    rebuilt = sp.Matrix.hstack(*[M for _, M, _ in shown.lines]).xreplace(dict(shown.where))
    assert all(is_zero(a - b) for a, b in zip(rebuilt, g.A))


def test_reflections_and_non_rotations_are_refused():
    reflect = sp.diag(1, 1, -1)
    with pytest.raises(ValueError, match="base\\[:3, :3\\]: expected a proper rotation \\(det R = \\+1\\)"):
        Finger([(0, 0, 1, 0)], base=sp.diag(reflect, 1))
    with pytest.raises(ValueError, match="R: expected a rotation"):
        transform(sp.Matrix([[1, 1, 0], [0, 1, 0], [0, 0, 1]]))
    with pytest.raises(ValueError, match="R_obj: expected a proper rotation"):
        Grasp(Hand([]), [Contact((0, 0, 0), (1, 0, 0))], R_obj=reflect)
    g = models.three_finger_sphere("HF")
    with pytest.raises(ValueError, match="T\\[:3, :3\\]: expected a proper rotation"):
        g.moved(sp.diag(reflect, 1))
    with pytest.raises(ValueError, match="T: expected a homogeneous transform with bottom row"):
        g.contacts[0].moved(sp.Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 1]]))
    q = sp.Symbol("q", real=True)
    assert Finger([(0, 0, 1, 0)], base=transform(rot_axis((0, 0, 1), q))).n == 1     # symbolic rotations pass exactly


def test_moved_by_a_rotation_keeps_J_tilde_equal_to_the_derivative():
    rng = random.Random(11)
    q = sp.symbols("q1:3", real=True)
    f = Finger([(q[0], 0, 1, sp.pi / 3), (q[1], sp.Rational(1, 2), 1, 0)])
    T = transform(_cayley(rng), (1, 2, 3))
    moved = f.moved(T)
    c = moved.tip()
    contact = Contact(c, (0, 0, 1), "HF", tangent=(1, 0, 0), finger=1, link=2)
    g = Grasp(Hand([moved]), [contact])
    world = contact.R * g.J_tilde[:3, :]
    dc = c.jacobian(q)
    assert all(is_zero(world[i, j] - dc[i, j]) for i in range(3) for j in range(2))


def test_contacts_shape_palm_and_name_are_checked_and_named():
    from graspsym.errors import InputError, InputTypeError
    g = models.two_finger_disk("HF")
    c = g.contacts[0]
    for bad, what in ((None, "got None"), (c, "one Contact"), (5, "got 5"), ({c: 1}, "dict"), ("ab", "str")):
        with pytest.raises(InputTypeError, match=f"^contacts: expected a list of Contact.*{what}"):
            Grasp(g.hand, bad)
    assert Grasp(g.hand, (x for x in [c])).nc == 1                          # any other iterable is a sequence
    with pytest.raises(InputTypeError, match="^name: "):
        Grasp(g.hand, [c], name=5)
    with pytest.raises(InputError, match=r"^shape: expected \('circle', centre, r\) or \('polygon', points\)"):
        Grasp(g.hand, [c], shape="circle")
    with pytest.raises(TypeError, match=r"^shape\[1\]\[1\]: .*string"):
        Grasp(g.hand, [c], shape=("circle", (0, "a"), 1))            # never parsed (Grasp.at would sympify it)
    with pytest.raises(TypeError, match=r"^palm\[0\]\[1\]\[1\]: .*string"):
        Grasp(g.hand, [c], palm=[[(0, 0), (1, "x"), (0, 1)]])
    with pytest.raises(InputError, match=r"^palm: expected \('plane', point, normal, size\)"):
        sphere = models.three_finger_sphere("HF")
        Grasp(sphere.hand, sphere.contacts, palm=[[(0, 0), (1, 0), (0, 1)]])


def test_at_keeps_an_outline_of_vertices():
    """A polygon's vertices are substituted point by point (they used to reach as_vector as a sympy Tuple)."""
    import sympy as sp
    from graspsym import models
    a = sp.Symbol("a", positive=True)
    square = models.square_four_contacts()
    assert square.at({a: 1}).shape == ("polygon", ((-1, -1), (1, -1), (1, 1), (-1, 1)))


@pytest.mark.parametrize("method", ["G_i", "J_i", "G_tilde_i", "J_tilde_i"])
@pytest.mark.parametrize("i, error, message", [("x", TypeError, r"i: expected a contact index \(an integer 0..1\)"),
                                               (2, ValueError, "i: expected a contact index 0..1 .*, got 2")])
def test_a_contact_index_is_checked(method, i, error, message):
    with pytest.raises(error, match=message):
        getattr(models.disk_two_contacts(), method)(i)


@pytest.mark.parametrize("call, message", [
    (lambda g: __import__("graspsym").analyze(g, trials="3"), "trials: expected a non-negative integer"),
    (lambda g: __import__("graspsym").GraspAnalysis("g"), "grasp: expected a Grasp, got 'g'"),
    (lambda g: __import__("graspsym").internal_forces(g, trials=None), "trials: expected a non-negative integer"),
    (lambda g: __import__("graspsym").second_order.normal_wrenches("g"), "grasp: expected a Grasp"),
    (lambda g: __import__("graspsym").compliance.joint_stiffness("g", 2), "grasp: expected a Grasp"),
])
def test_grasp_functions_name_a_bad_argument(call, message):
    with pytest.raises(TypeError, match=message):
        call(models.disk_two_contacts())
