"""Reading answers: typed numbers exactly, text by a whitelist parser whose refusals name what was not read."""
import pytest
import sympy as sp

from graspsym.errors import BudgetExceeded, InputError
from graspsym.teaching.answers.reading import parse_answer
from graspsym.teaching.exercises import check


def test_typed_decimals_are_exact_decimal_rationals():
    v = check("0.30000000000000001", sp.Rational(3, 10))
    assert v.status == "incorrect" and "0.30000000000000001 was given" in v.message
    for same in ("0.3", "0.30", ".3", "3e-1", "30E-2", "0.0_3e1"):
        assert check(same, sp.Rational(3, 10)).status == "correct", same
    assert parse_answer("0.30000000000000001") == sp.Rational(30000000000000001, 10 ** 17)
    assert parse_answer("[1_000.5, 1e3, 2.5e-3]") == [sp.Rational(2001, 2), 1000, sp.Rational(1, 400)]
    assert check(0.5, sp.Rational(1, 2)).status == "cannot check"          # a Python float is inexact
    assert "floating-point" in check(0.5, sp.Rational(1, 2)).message


def test_parse_errors_name_what_was_not_read():
    with pytest.raises(InputError, match="not a function graspsym reads"):
        parse_answer("exp(1)")
    with pytest.raises(InputError, match=r"\^ is not a power"):
        parse_answer("2^3")
    with pytest.raises(BudgetExceeded, match="entries") as exc:
        parse_answer("[0]*401")
    assert exc.value.what == "entries" and exc.value.limit == 400 and exc.value.needed == 401
    assert parse_answer("x + y", [sp.Symbol("x", positive=True)]).free_symbols \
        == {sp.Symbol("x", positive=True), sp.Symbol("y", real=True)}


def test_an_answer_never_runs_the_strings_of_a_container(tmp_path):
    """A dict (or a tuple inside one) reached strict sympify, which parses (and runs) the strings inside."""
    from graspsym.teaching.answers.reading import read_answer
    mark = tmp_path / "payload_ran"
    payload = f"__import__('pathlib').Path({str(mark)!r}).touch()"
    q = sp.Symbol("q")
    for bad in ({q: (payload,)}, {payload: 1}, {q: payload}):
        with pytest.raises(TypeError, match="answer: expected a number or SymPy expression, got dict"):
            read_answer(bad, {})
        assert check(bad, "08-disk-threshold").status == "cannot check"
    assert not mark.exists()
    assert check(sp.Rational(1, 3), "08-disk-threshold").ok
