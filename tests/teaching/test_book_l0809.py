"""Lectures 8 and 9's exercises: the property checks accept every right answer and refuse the wrong ones."""
import sympy as sp

from graspsym.teaching.book import EXERCISES
from graspsym.teaching.exercises import check


def test_a_soft_contact_closes_the_basketball_above_the_printed_thresholds_and_not_below():
    from graspsym.grasping.closure import frictional_form_closure
    from graspsym.teaching import models
    ex = EXERCISES["08-soft-palm"]
    for soft, contacts in (("palm", ("SF", "HF")), ("finger", ("HF", "SF"))):
        mu, mu_t = ex.answer(params={"soft": soft})
        assert (mu, mu_t) == (sp.sqrt(3), 0) and check(f"({mu}, {mu_t})", "08-soft-palm").ok
        worked = ex.solution(params={"soft": soft})
        assert "(tangential $\\sqrt{3}$ times normal)" in worked and "infty" not in worked
        ball = models.basketball_palming(contacts)
        assert frictional_form_closure(ball, 2, sp.Rational(1, 100)).holds            # any torsional friction
        assert not frictional_form_closure(ball, sp.Rational(3, 2), 1).holds          # μ below √3: none
    assert not check("(sqrt(3), 1)", "08-soft-palm").ok


def test_four_contacts_in_closure_are_accepted_and_corners_or_a_pinwheel_refused():
    key = "08-four-contacts"                          # left contact at (-1, 1/2), bottom one at (-1/2, -1)
    assert check((sp.Rational(3, 4), 0), key).ok and check((0, -sp.Rational(3, 4)), key).ok
    assert not check((1, -sp.Rational(1, 4)), key).ok                # the right contact at a corner
    assert not check((0, 0), key).ok                                 # both brackets of one sign: escapes
    assert not check((sp.Rational(1, 2), -sp.Rational(1, 2)), key).ok  # no moment at all: rank G = 2


def test_the_disk_wrench_and_synergy_checks_follow_the_object_stiffness():
    w = EXERCISES["09-translate-wrench"].answer()
    assert check(list(3 * w), "09-translate-wrench").ok and not check([1, 0, 0], "09-translate-wrench").ok
    S = EXERCISES["09-still-synergy"].answer()
    assert check([-x for x in S], "09-still-synergy").ok is False            # the opposite sign releases
    assert not check([1, 0, -1, 0], "09-still-synergy").ok                   # squeezes, but the disk moves
