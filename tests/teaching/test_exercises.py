"""The exercise checker: exact comparisons, spans, sizes bounded before anything is built, a verdict
for every answer, and messages that never reveal the answer."""
import json
import subprocess
import sys
import textwrap

import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings, strategies as st

from graspsym.teaching.exercise_book import EXERCISES
from graspsym.teaching.exercises import Verdict, check

STATUSES = {"correct", "incorrect", "cannot check", "not given"}


def test_numbers_and_matrices_compare_exactly():
    q = sp.Symbol("q")
    assert check(6, 6).ok is True and check(5, 6).ok is False and check(None, 6).ok is None
    assert check(sp.sin(2 * q), 2 * sp.sin(q) * sp.cos(q)).ok
    assert check(sp.Matrix([1, 2]), [1, 2]).ok and not check(sp.Matrix([1, 3]), [1, 2]).ok
    assert check("2*sin(q)*cos(q)", sp.sin(2 * q)).status == "correct"
    assert check("sin(q)", sp.sin(2 * q)).status == "incorrect"


def test_message_never_shows_the_expected_value():
    v = check(5, 6, "F for the Puma")
    assert str(v) == "F for the Puma: not correct: 5 was given" and "6" not in v.message


def test_latex_escapes_the_label():
    # "^" must end as \^{} (SymPy's latex_escape would write the undefined \textasciicircumT)
    v = Verdict(None, "J qdot = G^T nu: not given yet")
    assert sp.latex(v) == r"\cdot\ \text{J qdot = G\^{}T nu: not given yet}"
    assert sp.latex(Verdict(True, "a_b & 50%")) == r"\checkmark\ \text{a\_b \& 50\%}"
    assert sp.latex(Verdict(False, "x", "cannot check")) == r"?\ \text{x}"


# -- the inputs that hung, aborted or raised, and others of the same kinds: in a child process, each
# under a watchdog (faulthandler ends the child after 20 s even inside GMP); all must be refused at once
SEMIPRIME = 1000000000000000000000000000057 * 2000000000000000000000000000071           # 61 digits, two primes
TOO_LARGE = {
    "(((1+sqrt(2))**64)**64)**64": "degree", "((sin(q)**64)**64)**64": "degree", "((q+1)**64)**64": "degree",
    "cos(pi/1000003)": "cyclotomic degree", "cos(pi/49)": "cyclotomic degree", "sin(pi/7)*cos(pi/9)*sin(pi/11)":
    "cyclotomic degree", f"sqrt({SEMIPRIME})": "radicand bits", "sqrt(1000000007*1000000009)": "radicand bits",
    f"sqrt(1/{SEMIPRIME})": "radicand bits", "[0]*10**8": "entries", "[0]*10**9": "entries",
    "[[0]*1000]*1000": "entries", "10**8*[0]": "entries", "10**10**10": "bits", "9**9**9": "bits",
    "(10**150)**64": "bits", "[0]*((2**64)**64)**64": "bits", "2**(10**100)": "bits", "1e99999999": "digits",
    "1" * 250: "digits", "sin(q/1000) + sin(q)": "multiple", "sin(1/1000) + sin(1)": "multiple",
    "sqrt(1+sqrt(2+sqrt(3+sqrt(5+sqrt(7)))))": "nested degree", "(1+sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7))**40": "terms",
    "(sin(q)+cos(q)+sin(r))**64": "terms", " + ".join(f"1/(q+{k})" for k in range(1, 40)): "denominator degree",
    "-" * 250 + "1": "depth", "sin(" * 70 + "1" + ")" * 70: "depth", "+".join(["1"] * 400): "parts",
    "q**100": "exponent",
}
_CHILD = textwrap.dedent("""
    import faulthandler, json, sys
    import sympy as sp
    from graspsym.errors import BudgetExceeded
    from graspsym.teaching.answers.reading import parse_answer
    from graspsym.teaching.exercises import check
    out = {}
    for text in json.loads(sys.stdin.read()):
        faulthandler.dump_traceback_later(20, exit=True)      # per input: a hang or a stall ends the child
        try:
            parse_answer(text)
            what = None
        except BudgetExceeded as exc:
            what = exc.what
        verdicts = [check(text, 2), check(text, "07-ball-finger"), check([text], "02-three-bar-base")]
        out[text] = [what] + [[v.status, v.message] for v in verdicts]
        faulthandler.cancel_dump_traceback_later()
    q = sp.Symbol("q")
    for name, obj in [("tower", (1 + sp.sqrt(2)) ** (64 ** 3)), ("trig tower", sp.sin(q) ** (64 ** 3)),
                      ("huge integer", sp.Integer(10) ** 10 ** 5), ("long list", [0] * 10 ** 6),
                      ("unevaluated", sp.Pow(2, 10 ** 100, evaluate=False)),
                      ("semiprime root", sp.Pow(int(sys.argv[1]), sp.S.Half, evaluate=False)),
                      ("cyclotomic", sp.cos(sp.pi / 1000003))]:
        faulthandler.dump_traceback_later(20, exit=True)
        v = check(obj, 2)
        out[name] = [None, [v.status, v.message]]
        faulthandler.cancel_dump_traceback_later()
    print(json.dumps(out))
""")


@pytest.fixture(scope="module")
def refused():
    proc = subprocess.run([sys.executable, "-c", _CHILD, str(SEMIPRIME)], input=json.dumps(list(TOO_LARGE)), capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return json.loads(proc.stdout)


@pytest.mark.parametrize("text", sorted(TOO_LARGE))
def test_inputs_past_a_budget_are_refused_before_they_are_built(refused, text):
    what, *verdicts = refused[text]
    assert what == TOO_LARGE[text]
    for status, message in verdicts:
        assert status == "cannot check" and ": too large to check: " in message, message


def test_sympy_answers_past_a_budget_are_refused_too(refused):
    for name in ("tower", "trig tower", "huge integer", "long list", "unevaluated", "semiprime root", "cyclotomic"):
        status, message = refused[name][1]
        assert status == "cannot check" and "too large to check" in message, (name, message)


def test_answers_outside_the_algebraic_numbers_get_a_verdict():
    # these raised NotAlgebraic; now ball arithmetic proves them different from 2 (asin(2) is not real)
    for text in ("asin(2)", "sin(1) + pi", "atan(1/2)", "sqrt(-1)", "acos(3) + 1"):
        v = check(text, 2)
        assert v.status == "incorrect" and v.message == f"Answer: not correct: {text} was given"
    assert check("asin(1/2)", sp.pi / 6).status == "correct"
    assert check("sin(2*atan(3))", sp.Rational(3, 5)).status == "correct"
    # right to any precision, but no exact proof: "cannot decide", never "correct"
    v = check("4*atan(1/5) - atan(1/239)", sp.pi / 4)
    assert v.status == "cannot check" and "cannot decide" in v.message and v.ok is False
    assert check("cos(1)**2 + sin(1)**2", 1).status == "correct"


def test_sets_need_the_same_elements_both_ways():
    # {3/2}, not {3/2, 5/2}
    assert check("[3/2, (1+sqrt(2))**2 - 3/2 - 2*sqrt(2)]", "02-three-bar-base").status == "incorrect"
    assert check("{5/2, 3/2}", "02-three-bar-base").status == "correct"
    assert check("[3/2, 5/2, 7/2]", "02-three-bar-base").status == "incorrect"


def test_property_answers_are_tested_exactly():
    assert check("[0, (1+sqrt(2))**2 - 2*sqrt(2) - 2, 0, -1]", "04-disk-translation").status == "correct"
    assert check("[[0], [1], [0], [-1]]", "04-disk-translation").status == "correct"
    assert check("[0, 1, 0]", "04-disk-translation").status == "incorrect"
    assert check("{0, 1, -1}", "04-disk-translation").status == "incorrect"


#: for every exercise: its answer typed, and a plausible wrong one
ANSWERS = {
    "01-five-bar": ("2", "3"), "01-pin-matrix": ("[[1, 0, 2], [0, 1, 3]]", "[[1, 0, -2], [0, 1, 3]]"),
    "01-rssr": ("(2, 1)", "(2, 2)"), "01-pins-for-a-count": ("7", "8"),
    "02-three-bar-det": ("3*sin(q)", "3*cos(q)"), "02-three-bar-base": ("[3/2, 5/2]", "[3/2, 7/2]"),
    "02-puma-rank": ("{4, 6}", "{5, 6}"), "02-stretched-four-bar": ("(1, 2)", "(1, 1)"),
    "03-default-frame": ("[[2/7, 6/7, -3/7], [6/7, -1/35, 18/35], [3/7, -18/35, -26/35]]",
                         "[[2/7, -3/7, 0], [6/7, 1/7, 0], [3/7, 0, 1]]"),
    "03-pwof-row": ("[[-2/3, -1/3, -2/3, -2/3, -2/3, 1]]", "[[-2/3, -1/3, -2/3, 0, 0, 0]]"),
    "03-pinched-ball": ("(5, 1, 0)", "(3, 1, 0)"), "03-count-zero": ("(2, 0, 1)", "(0, 2, 1)"),
    "04-finger-jacobian": ("[[-sqrt(3)/2, sqrt(3)/2, sqrt(3)/2], [5/2, 3/2, 1/2]]",
                           "[[-sqrt(3)/2, sqrt(3)/2, sqrt(3)/2], [5/2, 3/2, 1]]"),
    "04-pwof-disk": ("(2, 2, 1, 0)", "(2, 1, 1, 0)"), "04-disk-translation": ("[0, 1, 0, -1]", "[0, 1, 0, 1]"),
    "04-squeeze-torques": ("[-6, 0, 6, 0]", "[-3, 0, 3, 0]"),
    "05-palm-hf": ("(-1, 0)", "(0, 0)"), "05-ball-jacobian": ("[[1, 0], [1, 1]]", "[[1, 0], [0, 1]]"),
    "05-finger-angle": ("2*pi/3", "pi/2"), "05-stop-the-spin": ("(4, 3)", "(3, 3)"),
    "05-hyperstatic-force": ("[0, 0, 0, 0, 0, -1, 0, 1]", "[0, 0, 0, 0, -1, 0, 1, 0]"),
    "06-friction-of-internal": ("sqrt(3)/6", "sqrt(3)/3"), "06-four-fingers-internal": ("8", "6"),
    "06-structural-load": ("[0, 0, 0, 0, 0, 0, 1, 0]", "[0, 0, 0, 1, 0, 0, 0, 0]"),
    "06-four-fingers-design": ("[SF, HF, PwoF, PwoF]", "[HF, HF, PwoF, PwoF]"),
    "07-disk-push": ("7/6", "2/3"), "07-ball-finger": ("4 + 2*sqrt(3)", "2 + 2*sqrt(3)"),
    "07-sphere-tips": ("[0, 0, -3/4, 3*sqrt(3)/4, -3/4, 0]", "[0, 0, -3/4, 0, 0, 0]"),
    "07-disk-no-base-torque": ("1/4", "1/2"),
    "08-disk-threshold": ("1/3", "sqrt(5)/5"), "09-disk-sigma": ("sqrt(2)", "1.41421356"),
    "08-disk-threshold-formula": ("t", "2*t"), "08-soft-palm": ("(sqrt(3), 0)", "(sqrt(3), 1)"),
    "08-four-contacts": ("(3/4, -1/4)", "(1/2, -1/2)"), "09-synergy-squeeze": ("4/41", "2/41"),
    "09-translate-wrench": ("[41, 0, -40]", "[1, 0, 0]"), "09-still-synergy": ("[-81, 1, 81, -1]", "[1, 0, -1, 0]"),
    "10-index-tip": ("[37*sqrt(3)/2, 0, -127/2]", "[37*sqrt(3)/2, 0, 127/2]"),
    "10-finger-singular": ("[0, pi/2, pi]", "[0, pi]"), "10-soft-count": ("(3, 3)", "(2, 3)"),
    "10-fewest-components": ("(4, 3, 1)", "(3, 3, 1)"),
    "11-rectangle-fingertips": ("(14/3, 8/3)", "(8/3, 14/3)"),
    "11-point-on-disk": ("sqrt(r_o**2 - 2*rho*(r_o - rho)*(1 - cos(theta))) - r_o", "r_o - r_o*cos(theta)"),
    "11-triangle-incircle": ("(60, 0)", "(60, 60)"), "11-pinch-hollow": ("(4/3, 3)", "(1/2, 2)"),
    "11-roof-fingertips": ("7/5", "19/5"),
}

ANSWERS.update({
    "12-push-margin": ("1 - sqrt(127)/15", "0.2487"), "12-equator-squeeze": ("(1, (mu + 1)/(mu - 1))", "(1, 3)"),
    "12-ball-slip": ("(1, 1)", "(2, 1)"), "12-twist-friction": ("10*sqrt(2)/27", "sqrt(2)/3"),
})


def test_every_exercise_takes_its_answer_and_refuses_a_wrong_one():
    assert set(ANSWERS) == set(EXERCISES)
    for key, (right, wrong) in ANSWERS.items():
        assert check(right, key).status == "correct", key
        v = check(wrong, key)
        assert v.status == "incorrect" and v.message.endswith(f": not correct: {wrong} was given"), (key, v)
    assert check(sp.sqrt(2), "09-disk-sigma").ok and check((3, 3), "10-soft-count").ok


#: answers of every kind of verdict: wrong, undecidable, unreadable, too large, exceptions of old
PROBES = ["2", "0", "asin(2)", "sin(1) + pi", "atan(1/2)", "4*atan(1/5) - atan(1/239)", "x", "q + 1", "1e400",
          "[0]*10**9", "(((1+sqrt(2))**64)**64)**64", "cos(pi/1000003)", "__import__('os')", "2^3", "1/0", "[1, 2",
          "sqrt(-2)", "[0, pi]", "(2, 3)", "[[1, 0], [0, 1]]", "{1, 2}", "tan(pi/7)", "sqrt(1+sqrt(2))"]


def test_no_verdict_reveals_the_answer():
    # the message after the question depends only on the answer given and the verdict's status:
    # answers that get the same status from different exercises get the same words
    for probe in PROBES:
        said = {}
        for key, ex in EXERCISES.items():
            v = check(probe, key)
            title = (ex.title[0].upper() if ex.title[0].isascii() else ex.title[0]) + ex.title[1:]   # μ* stays μ*
            assert v.status in STATUSES and v.message.startswith(title + ": ")
            said.setdefault(v.status, set()).add(v.message.split(": ", 1)[1])
        for status, bodies in said.items():
            assert len(bodies) == 1, (probe, status, bodies)
    q = sp.Symbol("q")
    for expected in (q + 2, 8 * sp.sqrt(3) + sp.Rational(31, 2), sp.Matrix([q, 1])):
        for probe in PROBES:
            message = check(probe, expected).message
            assert str(expected) not in message and "- 2" not in message and "31/2" not in message, message


_ALPHABET = "0123456789.+-*/() [],{}^eqpisnrtcoa_x"
_PIECES = ["1", "2", "0.5", "pi", "q", "sqrt(2)", "sin(q)", "cos(pi/7)", "asin(2)", "atan(3)", "10**8", "64"]


@st.composite
def _formulas(draw, depth=3):
    if depth == 0 or draw(st.booleans()):
        return draw(st.sampled_from(_PIECES))
    op = draw(st.sampled_from(["+", "-", "*", "/", "**", "f", "[]"]))
    a, b = draw(_formulas(depth=depth - 1)), draw(_formulas(depth=depth - 1))
    if op == "f":
        return f"{draw(st.sampled_from(['sin', 'cos', 'tan', 'sqrt', 'asin', 'atan']))}({a})"
    if op == "[]":
        return f"[{a}, {b}]*{draw(st.sampled_from(['2', '10**9', '3']))}"
    return f"({a}){op}({draw(st.sampled_from(['2', '64', '-1', '1/2', b]))})" if op == "**" else f"({a}){op}({b})"


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(st.text(_ALPHABET, max_size=30), _formulas()),
       st.sampled_from(["07-ball-finger", "02-three-bar-base", "03-default-frame", "04-disk-translation"]))
def test_every_string_gets_a_verdict(text, key):
    v = check(text, key)
    assert isinstance(v, Verdict) and v.status in STATUSES - {"not given"}
    assert (v.ok is True) == (v.status == "correct")


def test_a_symbol_is_the_exercises_symbol_of_its_name_whatever_its_assumptions():
    """A student's sp.Symbol("mu") (or μ) is the exercise's positive μ; θ, ρ and r_o those of 11.2."""
    mu, mu_greek = sp.Symbol("mu"), sp.Symbol("μ", real=True)
    assert check((1, (mu + 1) / (mu - 1)), "12-equator-squeeze").ok
    assert check((1, (mu_greek + 1) / (mu_greek - 1)), "12-equator-squeeze").ok
    assert check("(1, (μ + 1)/(μ - 1))", "12-equator-squeeze").ok
    assert not check((1, (mu + 2) / (mu - 1)), "12-equator-squeeze").ok
    th, rho, ro = sp.symbols("θ ρ r_o")
    assert check(sp.sqrt(ro**2 - 2 * rho * (ro - rho) * (1 - sp.cos(th))) - ro, "11-point-on-disk").ok
    assert check(ro - ro * sp.cos(th), "11-point-on-disk").status == "incorrect"
    assert check(None, "12-equator-squeeze").message.startswith("μ* and the least squeeze")


@pytest.mark.parametrize("args, message", [
    (("yes", "fine"), "ok: expected True, False or None"),
    ((True, 3), "message: expected a string"),
    ((False, "x", "wrong"), "status: expected one of")])
def test_a_bad_verdict_is_named(args, message):
    with pytest.raises((TypeError, ValueError), match=message):
        Verdict(*args)
