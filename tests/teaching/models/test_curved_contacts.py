"""The curved-contact models take their radii as numbers or expressions, never as text."""
import pytest

from graspsym import Surface, models


def test_a_radius_given_as_text_is_refused_not_run(tmp_path):
    """radius, object_radius, a, b and fingertip went to sympify, which parses (and runs) a string."""
    mark = tmp_path / "payload_ran"
    payload = f"__import__('pathlib').Path({str(mark)!r}).touch()"
    calls = [("radius", models.square_four_fingers), ("radius", models.triangle_three_fingers),
             ("radius", models.tetrahedron_four_fingers), ("radius", models.cube_six_fingers),
             ("radius", models.sphere_four_fingers), ("radius", models.disk_three_fingers),
             ("object_radius", lambda s: models.disk_three_fingers(object_radius=s)),
             ("fingertip", models.ellipse_pinch), ("a", lambda s: models.ellipse_pinch(a=s)),
             ("b", lambda s: models.ellipse_pinch(b=s))]
    for name, make in calls:
        with pytest.raises(TypeError, match=rf"^{name}: expected a number or SymPy expression, got the string"):
            make(payload)
        with pytest.raises(TypeError, match=rf"^{name}: expected a scalar, got"):
            make((payload,))
    assert not mark.exists()
    hollow = Surface.hollow(3)
    assert models.ellipse_pinch(hollow).contacts[0].finger_surface is hollow          # a Surface as given


@pytest.mark.parametrize("call, message", [
    (lambda: models.ellipse_outline(a="2"), "a: expected a real number"),
    (lambda: models.ellipse_outline(b=0), "b: expected a number > 0"),
    (lambda: models.ellipse_outline(n=2.5), "n: expected a positive integer"),
    (lambda: models.roof_outline("160"), "n: expected a positive integer"),
    (lambda: models.square_hard_fingers({"top"}), "third: expected None, 'top' or 'left'")])
def test_a_bad_argument_of_an_outline_or_model_is_named(call, message):
    with pytest.raises((TypeError, ValueError), match=message):
        call()
