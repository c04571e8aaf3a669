"""The exercise book: exercises validated, variants drawn reproducibly, every answer computed and checked,
the answer-leak finder, the notebooks' exercise cells, and a student's sheet built by the command line."""
import json
import random
import re
from pathlib import Path

import pytest
import sympy as sp

from graspsym import lectures
from graspsym.errors import InputError, InputTypeError, NotFound
from graspsym.teaching import exercise_book
from graspsym.teaching.book import EXERCISES, KINDS, LECTURES, Exercise, exercise_counts, number, student_seed
from graspsym.teaching.book.draw import EXACT_ANGLES, UNIT_POINTS, angle, rational, unit_point
from graspsym.teaching.book.leaks import leaked_answers, printed_forms
from graspsym.teaching.book.sheets import Question, notebook_cells, sheet_markdown, sheet_notebook
from graspsym.teaching.exercises import check

ROOT = Path(__file__).resolve().parents[2]
SEEDS = (1, 2, 3, 4, 5)


def _exercise(**change):
    fields = dict(key="01-toy", title="a toy", kind="compute", compare="value",
                  question=lambda a: f"What is {a} + 1?", expected=lambda a: a + 1, explain=lambda a: f"{a + 1}.",
                  params={"a": sp.Integer(1)}, draw=lambda rng: {"a": sp.Integer(rng.randint(1, 50))})
    fields.update(change)
    return Exercise(**fields)


def test_an_exercise_is_validated_when_it_is_written():
    assert _exercise().ask() == "What is 1 + 1?" and _exercise().answer() == 2
    for change, words in [({"kind": "calculate"}, "kind: expected one of ('compute'"),
                          ({"kind": "set"}, "'set' is a comparison: give it as compare='set'"),
                          ({"compare": "approx"}, "compare: expected one of ('value'"),
                          ({"key": "toy"}, "key: expected 'NN-short-name'"),
                          ({"key": "01_Toy"}, "key: expected 'NN-short-name'"),
                          ({"title": " "}, "title: expected a few words"),
                          ({"compare": "property"}, "a property exercise needs test(answer, **params)"),
                          ({"test": lambda answer, a: [answer - a]}, "a property exercise needs test"),
                          ({"expected": lambda b: b}, "expected: expected a function of (a)"),
                          ({"explain": lambda: "x"}, "explain: expected a function of (a)"),
                          ({"question": "What is a + 1?"}, "a fixed text cannot show the parameters ['a']"),
                          ({"params": {}, "question": "?", "expected": lambda: 1, "explain": lambda: "1"},
                           "draw: expected a function of rng for an exercise with parameters")]:
        with pytest.raises(InputError, match=re.escape(words)):
            _exercise(**change)
    with pytest.raises(InputTypeError, match="question: expected Markdown text or a function"):
        _exercise(question=3)
    with pytest.raises(InputError, match=r"draw: expected a dict with the names \['a'\]"):
        _exercise(draw=lambda rng: {"b": 1}).variant(1)
    with pytest.raises(InputError, match="params: expected exact values"):
        _exercise(params={"a": 0.5})
    with pytest.raises(InputError, match=r"draw: expected exact values .* got the float 0.25"):
        _exercise(draw=lambda rng: {"a": (1, sp.Float(0.25))}).variant(1)
    for ex in EXERCISES.values():
        assert ex.kind in KINDS and ex.title and ex.key in LECTURES[ex.lecture]


def test_variants_are_reproducible_per_seed_and_differ_across_seeds():
    toy = _exercise()
    assert toy.variant() == {"a": 1} and toy.variant(None) == toy.params
    assert toy.variant(7) == toy.variant(7) == toy.variant("7")
    assert len({toy.variant(s)["a"] for s in range(10)}) > 1
    random.seed(0)
    first = toy.variant(3)
    random.seed(1)                                         # the global generator plays no part
    assert toy.variant(3) == first
    assert toy.variant("s1234567") == toy.variant(student_seed("s1234567")) and student_seed(" s1234567") == \
        student_seed("s1234567")
    for bad in (-1, 1.5, True, [1]):
        with pytest.raises(InputError, match="seed: expected None, an integer ≥ 0 or a student id"):
            toy.variant(bad)
    drawn = [k for k, ex in EXERCISES.items() if ex.draw is not None]
    assert len(drawn) >= 4
    for key in drawn:
        ex = EXERCISES[key]
        assert len({repr(ex.variant(s)) for s in range(12)}) > 1, key
        assert Question(key, 5).text == Question(key, 5).text


def _perturbed(value, compare):
    """A wrong answer near the right one: one more in a number, an element or an entry; one more element."""
    if compare == "set":
        return list(value) + [max(value, key=lambda x: float(x)) + 1]
    if isinstance(value, sp.MatrixBase):
        m = sp.Matrix(value)
        m[0] += 1
        return m
    if isinstance(value, (tuple, list)):
        first = value[0] + "x" if isinstance(value[0], str) else value[0] + 1      # a name: one that is not
        return type(value)([first, *value[1:]])
    return value + 1


@pytest.mark.parametrize("key", sorted(EXERCISES))
def test_every_exercise_computes_and_checks_at_its_defaults_and_drawn_variants(key):
    ex, seen = EXERCISES[key], set()
    for seed in (None, *SEEDS):
        params = ex.variant(seed)
        if repr(params) in seen:                           # an exercise without parameters: once is enough
            continue
        seen.add(repr(params))
        value = ex.answer(seed)
        assert ex.ask(seed).strip() and ex.solution(seed).strip(), key
        assert check(value, key, seed=seed).status == "correct", (key, seed, value)
        wrong = check(_perturbed(value, ex.compare), key, seed=seed)
        assert wrong.status == "incorrect", (key, seed, wrong)


def test_a_students_answer_is_checked_against_their_variant():
    key = "08-disk-threshold"
    other = next(s for s in range(50) if EXERCISES[key].answer(s) != EXERCISES[key].answer())
    mine = EXERCISES[key].answer(other)
    assert check(mine, key, seed=other).ok and not check(mine, key).ok
    assert check(mine, key, seed=other).message.startswith(f"The threshold μ* for force closure of two hard fingers "
                                                             f"on the disk (variant {other}): ")
    with pytest.raises(InputError, match="seed: a variant is drawn for an exercise of the book"):
        check(1, 2, seed=3)


def test_the_front_module_and_the_book_agree():
    assert exercise_book.EXERCISES is EXERCISES and exercise_book.solution("09-disk-sigma") == \
        EXERCISES["09-disk-sigma"].solution()
    assert exercise_book.solution("08-disk-threshold", 9) == EXERCISES["08-disk-threshold"].solution(9)
    with pytest.raises(NotFound, match="key: no exercise 'no-such'"):
        exercise_book.exercise("no-such")
    counts = exercise_counts()
    assert set(counts) == set(range(1, 13)) and sum(counts.values()) == len(EXERCISES)
    assert number(LECTURES[2][1]) == "2.2"
    q = exercise_book.exercise("02-puma-rank")
    assert q._repr_markdown_().startswith("**Exercise 2.3** (interpret). With its end effector fixed") and str(q) == q.markdown()


def test_random_helpers_draw_exact_values_in_range():
    rng = random.Random(4)
    for _ in range(20):
        r = rational(rng, sp.Rational(1, 2), 3, denominators=(1, 2, 3))
        assert isinstance(r, sp.Rational) and sp.Rational(1, 2) <= r <= 3 and r.q in (1, 2, 3)
        assert angle(rng) in EXACT_ANGLES
        a, b = unit_point(rng, lambda a, b: a > 0)
        assert a > 0 and b > 0 and a ** 2 + b ** 2 == 1
    assert all(a ** 2 + b ** 2 == 1 for a, b in UNIT_POINTS)
    with pytest.raises(InputError, match="no fraction with denominators"):
        rational(rng, sp.Rational(1, 3), sp.Rational(2, 5), denominators=(1,))


def test_the_leak_finder_reads_a_sheet_the_ways_it_prints():
    sheet = ("1 Friction\nThe finger pushes with f = 2√3 + 4 ≈ 7.5 m g for μ = 2.\n"
             "so σmin (G) = √ 2 and the bases are {5/2, 3/2}.\n"
             "The angle is 1/3 here, G = −2/3 −1/3 −2/3\n−2/3 −2/3 1\n14\n")
    found = leaked_answers(sheet, keys=["07-ball-finger", "09-disk-sigma", "02-three-bar-base",
                                        "03-pwof-row", "08-disk-threshold", "06-four-fingers-internal"])
    assert found == {"07-ball-finger": "2√3 + 4", "09-disk-sigma": "√2", "02-three-bar-base": "{5/2, 3/2}",
                     "03-pwof-row": "-2/3 -1/3 -2/3 -2/3 -2/3 1",
                     "08-disk-threshold": "1/3"}          # "8" (06-four-fingers-internal) is too short to search
    assert leaked_answers("≈ 7.46 mg", keys=["07-ball-finger"]) == {"07-ball-finger": "7.46"}
    assert leaked_answers(r"$f = 2 \sqrt{3} + 4$", keys=["07-ball-finger"])
    # whole tokens only: not inside a longer number or product, not a page number, not a small integer
    clean = "σ = 2√2, ratio 11/23, 0.5, 17.46 and 7.45\n7\n8 internal forces"
    assert leaked_answers(clean, keys=["09-disk-sigma", "08-disk-threshold", "07-ball-finger", "02-puma-rank",
                                       "06-four-fingers-internal"]) == {}
    assert leaked_answers("joints {6, 4} share an axis", lecture=2) == {"02-puma-rank": "{6, 4}"}
    tex = r"G_i^T = \left[\begin{matrix}- \frac{2}{3} & - \frac{1}{3} & - \frac{2}{3} & - \frac{2}{3} & " \
          r"- \frac{2}{3} & 1\end{matrix}\right]"
    assert set(leaked_answers(tex, keys=["03-pwof-row"])) == {"03-pwof-row"}
    assert set(leaked_answers(r"\dot q = \left[\begin{matrix}0 & 1 & 0 & -1\end{matrix}\right]^T",
                              keys=["04-disk-translation"])) == {"04-disk-translation"}
    assert printed_forms(sp.Integer(6)) == [] and "0.50" not in printed_forms(sp.Rational(1, 2))
    assert "(2, 3)" in printed_forms((2, 3)) and "[0, 1, 0, -1]" in printed_forms(sp.Matrix([0, 1, 0, -1]))


def test_the_lecture_check_counts_exercises_and_finds_leaks(tmp_path):
    import nbformat
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("## Exercises"), *notebook_cells("08-disk-threshold", 1)]
    assert "08_closure: 1 exercise, at least 4 needed" in lectures.exercise_problems(nb, "08_closure")
    nb.cells = nb.cells[:2] + [nbformat.v4.new_code_cell("x", metadata={"graspsym": {"exercise": "08-nope"}})]
    problems = lectures.exercise_problems(nb, "08_closure")
    assert any("is not followed by its check cell" in p for p in problems)
    assert any("'08-nope', which the exercise book does not have" in p for p in problems)
    assert any("the exercise book has 08-disk-threshold, 08-disk-threshold-formula, 08-soft-palm, 08-four-contacts "
               "for this lecture, not on its sheet" in p for p in problems)
    for path in sorted((ROOT / "notebooks").glob("[0-9]*.ipynb")):
        problems = lectures.exercise_problems(path, path.stem)
        assert all("exercises, at least" in p or "1 exercise, at least" in p for p in problems), problems


def test_the_notebooks_show_their_exercises_from_the_book():
    shown = []
    for path in sorted((ROOT / "notebooks").glob("[0-9]*.ipynb")):
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        for i, cell in enumerate(cells):
            meta = cell["metadata"].get("graspsym", {})
            if meta.get("question"):
                key = meta["question"]
                assert "hide-input" in cell["metadata"]["tags"] and "".join(cell["source"]) == f'exercise("{key}")'
                (out,) = cell["outputs"]
                assert "".join(out["data"]["text/markdown"]) == Question(key).markdown(), key
                assert cells[i + 1]["metadata"]["graspsym"]["exercise"] == key
                assert 'check(answer_' in "".join(cells[i + 1]["source"]) and key in "".join(cells[i + 1]["source"])
                shown.append(key)
    assert sorted(shown) == sorted(EXERCISES)


def test_the_handouts_print_the_question_and_turn_the_check_into_the_answer_space():
    import nbformat
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("# T\n\n## Exercises"), *notebook_cells("08-disk-threshold", 1, seed=6)]
    nb.cells[1].outputs = [nbformat.v4.new_output("display_data", {"text/markdown": "stale"})]
    student, teacher = (lectures._prepare(nb, True, v) for v in ("student", "instructor"))
    assert [c.cell_type for c in student.cells] == ["markdown"] * 3
    assert student.cells[1].source == Question("08-disk-threshold", 6).markdown() == teacher.cells[1].source
    # one answer space on both sheets (they paginate alike); the student's PDF prints ruled lines in it
    assert student.cells[2].source == teacher.cells[2].source == \
        lectures.answer_block(EXERCISES["08-disk-threshold"].solution(6))


def test_a_students_sheet_is_the_same_for_the_same_seed():
    one, again, other = sheet_markdown(11), sheet_markdown(11), sheet_markdown(12)
    assert one == again and one != other and "variant 11" in one
    key = sheet_markdown(11, variant="instructor")
    assert key.count("**Solution.**") == len(EXERCISES) and "**Solution.**" not in one
    assert one.count("**Your answer:**") == len(EXERCISES)
    assert sheet_markdown(None, student="ada") == sheet_markdown(student_seed("ada"), student="ada")
    nb = sheet_notebook(11, lectures=[8])
    keys = [c.metadata["graspsym"].get("exercise") for c in nb.cells if "graspsym" in c.metadata]
    assert [k for k in keys if k] == list(LECTURES[8]) and all(c.metadata["graspsym"].get("seed") == 11 for c in
                                                                nb.cells if "graspsym" in c.metadata)
    with pytest.raises(InputError, match="lecture: expected a lecture number"):
        sheet_markdown(1, lectures=[13])


def test_printed_forms_never_parse_a_string(tmp_path):
    """printed_forms sympified every value (not strict): a string, or one inside a tuple or matrix, ran."""
    mark = tmp_path / "payload_ran"
    payload = f"__import__('pathlib').Path({str(mark)!r}).touch()"
    assert printed_forms(payload)[0] == payload                  # a label (an answer's "SF"): itself, never run
    assert printed_forms(("SF", 1))[0] == "(SF, 1)"
    for bad in (((payload,), 1), [sp.Matrix([[1]]), {payload: 1}]):
        with pytest.raises(InputTypeError, match=r"value: expected a number or SymPy expression, got"):
            printed_forms(bad)
    assert not mark.exists()
    assert "1/3" in printed_forms(sp.Rational(1, 3))


@pytest.mark.parametrize("call, message", [
    (lambda ex: ex.ask(params={"x": 1}), "params: expected a dict with the names"),
    (lambda ex: ex.answer(params="n=5"), "params: expected a dict with the names"),
    (lambda ex: ex.solution(params={k: "1" for k in ex.params}), r"params\['.*'\]: expected"),
    (lambda ex: leaked_answers(("text",)), "text: expected the text"),
    (lambda ex: leaked_answers("", lecture="8"), "lecture: expected a lecture's number"),
    (lambda ex: leaked_answers("", keys=["no-such-key"]), "keys: no exercise")])
def test_a_bad_argument_of_the_book_is_named(call, message):
    ex = next(e for e in EXERCISES.values() if e.params and not isinstance(e.question, str)
              and not any(isinstance(v, str) for v in e.params.values()))
    with pytest.raises((TypeError, ValueError, KeyError), match=message):
        call(ex)


def test_the_leak_finder_reads_every_exercises_answer():
    # an answer holding a label ("SF") was refused as text by the leak finder, which stopped the page check
    for lecture in range(1, 13):
        assert leaked_answers("a sheet with no answer on it", lecture) == {}
