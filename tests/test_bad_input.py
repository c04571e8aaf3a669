"""Each bad input gets a clear TypeError/ValueError naming the argument."""
import pytest
import sympy as sp

from graspsym import Contact, ContactModel, Finger, Grasp, Hand, Mechanism, grubler


def _raises(exc, match, fn, *a, **k):
    with pytest.raises(exc, match=match):
        fn(*a, **k)


def test_unknown_joint_kind():
    _raises(ValueError, r"joints\[1\]: expected a joint kind", grubler, 3, ["R", "Q"])
    m = Mechanism(planar=True)
    _raises(ValueError, "kind: expected a joint kind", m.add_joint, "X", "ground", "a", point=(0, 0))


def test_spatial_only_joint_in_the_plane():
    _raises(ValueError, "spherical joint .* has no planar version", grubler, 3, ["S"], planar=True)


def test_unknown_contact_model():
    _raises(ValueError, "model: expected a contact model", Contact, (0, 0), (1, 0), "sticky")


def test_soft_finger_in_the_plane_refused_with_reason():
    _raises(ValueError, "soft finger makes no sense in the plane", Contact, (0, 0), (1, 0), "SF")
    _raises(ValueError, "soft finger makes no sense", grubler, 2, ["SF"], planar=True)


def test_zero_and_non_unit_normals():
    _raises(ValueError, "normal: .*zero vector", Contact, (0, 0, 0), (0, 0, 0), "HF")
    _raises(ValueError, r"normal: expected a unit vector .*\|n\|² = 4", Contact, (0, 0), (2, 0), "HF")


def test_symbolic_normal_must_be_unit_too():
    a = sp.Symbol("a", real=True)
    Contact((0, 0), (sp.cos(a), sp.sin(a)), "HF")               # fine: exactly unit
    _raises(ValueError, "normal: expected a unit vector", Contact, (0, 0), (sp.cos(a), sp.cos(a)), "HF")


def test_tangent_not_orthogonal():
    _raises(ValueError, "tangent: expected a vector orthogonal", Contact, (0, 0, 0), (0, 0, 1), "HF", tangent=(0, sp.sqrt(2) / 2, sp.sqrt(2) / 2))
    _raises(ValueError, "tangent: expected a unit vector", Contact, (0, 0, 0), (0, 0, 1), "HF", tangent=(2, 0, 0))


def test_mismatched_dimensions():
    _raises(ValueError, "normal: expected length 3 like point", Contact, (0, 0, 0), (1, 0), "HF")
    f = Finger([(0, 0, 1, 0)])                    # a spatial finger
    _raises(ValueError, "hand: a planar grasp needs a planar hand", Grasp, Hand([f]), [Contact((1, 0), (1, 0), on=(0, 1))])
    _raises(ValueError, "contacts: planar .* cannot be mixed", Grasp, Hand([]), [Contact((1, 0), (1, 0)), Contact((1, 0, 0), (1, 0, 0))])
    _raises(ValueError, "point: expected a vector of length 2 or 3", Contact, (1, 0, 0, 0), (1, 0, 0, 0))


def test_contact_on_missing_link_or_finger():
    f = Finger.planar([1, 1], [0, 0])
    _raises(ValueError, r"contacts\[0\].on: finger 0 has links 1..2, got link 3", Grasp, Hand([f]), [Contact((1, 0), (1, 0), on=(0, 3))])
    _raises(ValueError, r"contacts\[0\].on: the hand has fingers \[0\]", Grasp, Hand([f]), [Contact((1, 0), (1, 0), on=(4, 1))])
    _raises(ValueError, "on: link numbers start at 1", Contact, (1, 0), (1, 0), on=(0, 0))
    _raises(TypeError, "on: expected 'palm' or a \\(finger, link\\) pair", Contact, (1, 0), (1, 0), on=[0, 1])


def test_negative_body_counts():
    _raises(ValueError, "bodies: expected a non-negative integer, got -1", grubler, -1, ["R"])
    _raises(TypeError, "bodies: expected a non-negative integer", grubler, 2.5, ["R"])


def test_dh_row_of_wrong_length():
    _raises(ValueError, r"dh\[1\]: expected a DH row \(θ, d, a, α\) .*got length 3", Finger, [(0, 0, 1, 0), (0, 0, 1)])
    _raises(ValueError, r"dh\[0\]: joint kind must be 'R' or 'P'", Finger, [(0, 0, 1, 0, "S")])
    _raises(TypeError, "dh: expected a sequence of DH rows", Finger, 5)


def test_strings_and_floats_where_exact_needed():
    _raises(TypeError, r"point\[0\]: expected a number or SymPy expression, got the string", Contact, ("1", 0), (1, 0))
    from graspsym import rank
    _raises(TypeError, "use numeric_rank", rank, sp.Matrix([[1.0, 2.0]]))


def test_float_normals_are_accepted_within_tolerance():
    c = Contact((0.0, 0.0), (0.6, 0.8000000000001), "HF")
    assert c.l == 2
    _raises(ValueError, "normal: expected a unit vector", Contact, (0.0, 0.0), (0.6, 0.81), "HF")
