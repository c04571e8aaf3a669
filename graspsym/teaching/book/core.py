"""One exercise of the book: what it asks, of which kind, how its answer is compared, its parameters.

An :class:`Exercise` holds functions, never results: ``question``, ``expected``,
``explain`` (and ``test`` for a property) take the exercise's parameters as
keyword arguments and compute from them with graspsym, so a student's variant
(:meth:`Exercise.variant`, drawn from a seed) gets its own text, answer and
worked solution.  An exercise without parameters has functions of no argument.

>>> ex = Exercise(key="01-n-bar", title="the count of a planar loop of n bodies", kind="compute",
...               compare="value", question=lambda n: f"A loop of {n} bodies and {n} pins: what is F?",
...               expected=lambda n: 3 * (n - n - 1) + n, explain=lambda n: f"$3(-1) + {n}$.",
...               params={"n": 5}, draw=lambda rng: {"n": rng.randint(4, 8)})
>>> ex.ask(), ex.answer()
('A loop of 5 bodies and 5 pins: what is F?', 2)
>>> ex.variant(17) == ex.variant(17)
True
>>> Exercise(key="01-x", title="x", kind="value", compare="value", question="?", expected=lambda: 1,
...          explain=lambda: "1")
Traceback (most recent call last):
    ...
graspsym.errors.InputError: kind: 'value' is a comparison: give it as compare='value' and say which kind of \
exercise this is: kind one of ('compute', 'derive', 'interpret', 'design')
"""
from __future__ import annotations

import hashlib
import inspect
import random
import re
from dataclasses import dataclass, field
from typing import Callable, Mapping

import sympy as sp

from ..._checks import as_expr, describe
from ...algebra.entries import matrix_of
from ...errors import InputError, InputTypeError

__all__ = ["Exercise", "KINDS", "COMPARES", "student_seed", "tex"]

#: what the student does: compute a number with graspsym or by hand, derive a formula or a result by hand,
#: interpret a result physically, design (choose contacts, models or a configuration to reach a property)
KINDS = ("compute", "derive", "interpret", "design")
#: how an answer is compared: exactly, as a set (any order), element by element, entry by entry, or by a test
COMPARES = ("value", "set", "ordered", "matrix", "property")

_KEY = re.compile(r"^(\d\d)-[a-z0-9]+(-[a-z0-9]+)*$")


def tex(x) -> str:
    """``x`` as inline math for a question or a solution: ``tex(sp.sqrt(2))`` is ``'$\\\\sqrt{2}$'``.

    >>> tex(sp.Rational(3, 5))
    '$\\\\frac{3}{5}$'
    """
    return "$" + sp.latex(x) + "$"


def column_answer(answer, n: int):
    """A student's answer as an n x 1 column (a row or a list is fine), or None for another form
    (the exercise's check then says the answer has the wrong form)."""
    if not isinstance(answer, (list, tuple, sp.MatrixBase)):
        return None
    try:
        v = matrix_of(answer, "answer")
    except (TypeError, ValueError):
        return None
    v = v.T if v.shape == (1, n) else v
    return v if v.shape == (n, 1) else None


def student_seed(student: str) -> int:
    """The seed of a student id: the first 8 hex digits of its SHA-256 (stable across runs and machines).

    >>> student_seed("s1234567")
    2184681076
    """
    if not isinstance(student, str) or not student.strip():
        raise InputTypeError(f"student: expected a non-empty id (a string), got {student!r}")
    return int(hashlib.sha256(student.strip().encode("utf-8")).hexdigest()[:8], 16)


def seed_of(seed) -> int | None:
    """A seed as given to :meth:`Exercise.variant`: None (the printed sheet), an int ≥ 0 or a student id."""
    if seed is None:
        return None
    if isinstance(seed, str):
        return int(seed) if seed.isdigit() else student_seed(seed)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise InputError(f"seed: expected None, an integer ≥ 0 or a student id (a string), got {seed!r}")
    return seed


def _like(value, printed, name: str) -> None:
    """``value`` of the printed parameter's kind: a string for a string, a tuple of as many for a tuple (each
    alike), else a number or expression (:func:`graspsym._checks.as_expr`); an error naming ``name`` otherwise."""
    if isinstance(printed, str):
        if not isinstance(value, str):
            raise InputTypeError(f"{name}: expected a string like {printed!r}, got {describe(value)}")
    elif isinstance(printed, (tuple, list)):
        if not isinstance(value, (tuple, list)) or len(value) != len(printed):
            raise InputTypeError(f"{name}: expected {len(printed)} values like {printed!r}, got {describe(value)}")
        for k, (v, p) in enumerate(zip(value, printed)):
            _like(v, p, f"{name}[{k}]")
    else:
        as_expr(value, name)


def _inexact(value):
    """The first floating-point number inside ``value`` (None: all exact)."""
    if isinstance(value, (float, sp.Float)):
        return value
    if isinstance(value, (tuple, list, set, frozenset)):
        return next((x for x in map(_inexact, value) if x is not None), None)
    if isinstance(value, Mapping):
        return _inexact(list(value.values()))
    if isinstance(value, sp.Basic):
        return next(iter(value.atoms(sp.Float)), None)
    return None


def _takes(fn, names, what: str, extra: tuple = ()):
    """``fn`` must accept the parameters as keyword arguments (after ``extra`` positional ones)."""
    try:
        inspect.signature(fn).bind(*extra, **{n: None for n in names})
    except TypeError:
        want = ", ".join(["answer"] * len(extra) + list(names)) or "no argument"
        raise InputError(f"{what}: expected a function of ({want}) — the exercise's parameters by name — "
                         f"got {fn!r} with signature {inspect.signature(fn)}") from None
    except ValueError:                                          # a builtin without a signature: accept it
        pass


@dataclass(frozen=True, eq=False, kw_only=True)
class Exercise:
    """One exercise of the book (see the recipe in :mod:`graspsym.teaching.book`).

    ``key``: ``"NN-short-name"``, NN the lecture.  ``title``: a few words naming it in a verdict
    ("the least μ for force closure of the disk").  ``kind``: one of :data:`KINDS`.  ``compare``: one
    of :data:`COMPARES` (``"property"`` needs ``test(answer, **params)``, the expressions that all vanish
    for a right answer, or None for one of the wrong form).  ``question(**params)``: the Markdown the
    student reads (a plain string when there are no parameters).  ``expected(**params)``: the answer,
    computed by graspsym.  ``explain(**params)``: the worked solution, Markdown, computed too.
    ``params``: the values of the printed sheet; ``draw(rng)``: a student's values, a dict with the same
    names, drawn with ``rng`` (a :class:`random.Random`) only.  Parameters are exact (a float is refused).
    """

    key: str
    title: str
    kind: str
    compare: str
    question: str | Callable[..., str]
    expected: Callable
    explain: Callable[..., str]
    test: Callable | None = None
    params: Mapping = field(default_factory=dict)
    draw: Callable[[random.Random], dict] | None = None

    def __post_init__(self):
        if not isinstance(self.key, str) or not _KEY.match(self.key):
            raise InputError(f"key: expected 'NN-short-name' (NN the lecture, lower-case words joined by '-'), "
                             f"got {self.key!r}")
        where = f"exercise {self.key}"
        if not isinstance(self.title, str) or not self.title.strip():
            raise InputError(f"{where}: title: expected a few words naming the exercise, got {self.title!r}")
        if self.kind in COMPARES:
            raise InputError(f"kind: {self.kind!r} is a comparison: give it as compare={self.kind!r} and say which "
                             f"kind of exercise this is: kind one of {KINDS}")
        if self.kind not in KINDS:
            raise InputError(f"{where}: kind: expected one of {KINDS}, got {self.kind!r}")
        if self.compare not in COMPARES:
            raise InputError(f"{where}: compare: expected one of {COMPARES}, got {self.compare!r}")
        if (self.compare == "property") != (self.test is not None):
            raise InputError(f"{where}: test: a property exercise needs test(answer, **params) and only it has one "
                             f"(compare={self.compare!r}, test={self.test!r})")
        if not isinstance(self.params, Mapping) or not all(isinstance(k, str) and k.isidentifier()
                                                           for k in self.params):
            raise InputError(f"{where}: params: expected a dict of parameter names to values, got {self.params!r}")
        object.__setattr__(self, "params", dict(self.params))
        if _inexact(self.params) is not None:
            raise InputError(f"{where}: params: expected exact values (integers, sp.Rational, sp.pi/3), "
                             f"got the float {_inexact(self.params)!r}")
        names = tuple(self.params)
        if isinstance(self.question, str):
            if names:
                raise InputError(f"{where}: question: a fixed text cannot show the parameters {list(names)}; "
                                 "give a function of them")
        elif callable(self.question):
            _takes(self.question, names, f"{where}: question")
        else:
            raise InputTypeError(f"{where}: question: expected Markdown text or a function, got {self.question!r}")
        _takes(self.expected, names, f"{where}: expected")
        _takes(self.explain, names, f"{where}: explain")
        if self.test is not None:
            _takes(self.test, names, f"{where}: test", extra=(None,))
        if self.draw is not None and (not callable(self.draw) or not names):
            raise InputError(f"{where}: draw: expected a function of rng for an exercise with parameters, "
                             f"got {self.draw!r} with params {self.params!r}")

    @property
    def lecture(self) -> int:
        """The lecture number, from the key."""
        return int(self.key[:2])

    def variant(self, seed=None) -> dict:
        """The parameters of a student's variant: the printed values for ``seed=None``, else drawn.

        ``seed`` is an int ≥ 0 or a student id (:func:`student_seed`); the draw uses
        ``random.Random`` seeded by the seed and the key, so that a variant does not depend
        on which other exercises are on the sheet, nor on the process (no global state).
        """
        seed = seed_of(seed)
        if seed is None or self.draw is None:
            return dict(self.params)
        drawn = self.draw(random.Random(f"graspsym-exercise/{seed}/{self.key}"))
        if not isinstance(drawn, Mapping) or set(drawn) != set(self.params):
            raise InputError(f"exercise {self.key}: draw: expected a dict with the names {sorted(self.params)}, "
                             f"got {drawn!r}")
        if _inexact(drawn) is not None:
            raise InputError(f"exercise {self.key}: draw: expected exact values (integers, sp.Rational, sp.pi/3), "
                             f"got the float {_inexact(drawn)!r}")
        return dict(drawn)

    def _params(self, seed, params) -> dict:
        if params is None:
            return self.variant(seed)
        if not isinstance(params, Mapping) or set(params) != set(self.params):
            raise InputError(f"params: expected a dict with the names {sorted(self.params)}, got {describe(params)}")
        for name, value in params.items():
            _like(value, self.params[name], f"params[{name!r}]")
        return dict(params)

    def ask(self, seed=None, params=None) -> str:
        """The question as Markdown, for ``seed`` (or explicit ``params``)."""
        if isinstance(self.question, str):
            return self.question
        return self.question(**self._params(seed, params))

    def answer(self, seed=None, params=None):
        """The expected answer, computed by graspsym."""
        return self.expected(**self._params(seed, params))

    def solution(self, seed=None, params=None) -> str:
        """The worked solution as Markdown (for the instructor's sheet)."""
        return self.explain(**self._params(seed, params))

    def residuals(self, answer, seed=None, params=None):
        """A property exercise's test of ``answer``: the expressions that vanish if it is right (None: wrong form)."""
        return self.test(answer, **self._params(seed, params))
