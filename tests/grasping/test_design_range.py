"""One curvature as a design parameter: the verdict over its whole range, exactly."""
import pytest
import sympy as sp

from graspsym import Immobilisation, Surface, immobility, immobility_range, models
from graspsym.errors import InputError, InputTypeError, NotDecidable
from graspsym.grasping.design_range import CONFORMING, INCONSISTENT

R = sp.Rational


def test_the_hollow_fingertip_that_immobilises_a_pinched_ellipse():
    """Cupped fingertips of radius R on the tips of x²/4 + y² ≤ 1 (tip radius 1/2): overlapping for R < 1/2,
    conforming at 1/2, immobilised for 1/2 < R < 2, undecided at R = 2 (the cup's centre at the ellipse's),
    escaping beyond."""
    Rs = sp.Symbol("R", positive=True)
    rng = immobility_range(models.ellipse_pinch(Surface.hollow(Rs)), Rs)
    assert rng.where(Immobilisation.IMMOBILISED) == sp.Interval.open(R(1, 2), 2)
    assert rng.where(Immobilisation.UNDECIDED) == sp.FiniteSet(2)
    assert rng.where(Immobilisation.MOBILE) == sp.Interval.open(2, sp.oo)
    assert rng.where(INCONSISTENT) == sp.Interval.open(0, R(1, 2))
    assert rng.where(CONFORMING) == sp.FiniteSet(R(1, 2))             # the cup fits the tip: not overlapping
    assert [row[0] for row in rng.rows()][:2] == ["0 < R < 1/2", "R = 1/2"]
    for value in (R(3, 4), R(7, 4), 3):                                 # each cell agrees with a direct call
        expected = immobility(models.ellipse_pinch(Surface.hollow(value))).verdict
        assert value in rng.where(expected)


def test_a_convex_fingertip_on_the_square_holds_for_every_radius():
    r = sp.Symbol("r", positive=True)
    rng = immobility_range(models.square_four_fingers(r), r)
    assert rng.where(Immobilisation.IMMOBILISED) == sp.Interval.open(0, sp.oo)
    assert "immobilised at second order" in sp.latex(rng)


def test_first_order_decides_the_whole_range():
    k = sp.Symbol("k", positive=True)
    g = models.rectangle_five_contacts()
    from graspsym import Contact, Grasp, Hand
    curved = Grasp(Hand([]), [Contact(c.point(), c.normal(), "PwoF", object_surface=Surface.flat(),
                                      finger_surface=Surface.disk(k)) for c in g.contacts], p=(0, 0))
    rng = immobility_range(curved, k)
    assert rng.where(Immobilisation.IMMOBILISED_FIRST_ORDER) == sp.Interval.open(0, sp.oo)


def test_refusals():
    r, q = sp.Symbol("r", positive=True), sp.Symbol("q", positive=True)
    with pytest.raises(InputTypeError, match="Symbol"):
        immobility_range(models.square_four_fingers(r), "r")
    with pytest.raises(InputError, match="besides r"):
        g = models.square_four_fingers(r)
        from graspsym import Grasp, Hand
        immobility_range(Grasp(Hand([]), list(g.contacts[:3]) + list(models.square_four_fingers(q).contacts[3:]),
                               p=(0, 0)), r)
    s = sp.Symbol("s", positive=True)
    with pytest.raises(NotDecidable, match="projection in two parameters"):
        immobility_range(_pencil_grasp(s), s)


def _pencil_grasp(s):
    from graspsym import Contact, Grasp, Hand
    data = [((-2, 0), (1, 0), Surface.disk(s), Surface.hollow(1)), ((2, 0), (-1, 0), Surface.disk(1), Surface.point()),
            ((1, 0), (1, 0), Surface.disk(1), Surface.hollow(3))]
    return Grasp(Hand([]), [Contact(c, n, "PwoF", object_surface=o, finger_surface=f) for c, n, o, f in data], p=(0, 0))
