"""Checking a student's answer against graspsym.

Answers are SymPy objects, numbers, lists or matrices; a string is read by a
small whitelist parser (:func:`parse_answer`: arithmetic of numbers, π, names
and a few functions) and is never evaluated as Python.  A name is the expected
answer's symbol of that name, or else a new real symbol (so that what a name
means never depends on the answer).  Every answer gets a
:class:`Verdict`: correct, incorrect, or cannot check (with the reason), and
the verdict never shows the expected answer or anything computed from it.

* **Sizes first.**  Before anything is built, the answer's size is bounded
  through its nesting (:mod:`.answers.size`): degree and terms of its expansion,
  digits of its numbers, entries of its lists, radicands graspsym would have to
  factor, the cyclotomic field of its fractions of π.  Past a budget the
  verdict is "too large to check", at once.
* **Typed numbers are exact**: ``0.30000000000000001`` is 30000000000000001/10^17.
* **Equality is decided soundly.**  "correct" only by an exact proof
  (:func:`graspsym.algebra.is_zero`); "not correct" by that proof or by ball
  arithmetic (python-flint's ``acb``) that separates the answer from a real
  expected value at a sample point; otherwise "could not compare" (graspsym
  cannot decide it exactly).

Here: :func:`check` and its :class:`Verdict`; the reading, the size bounds and the comparisons are
:mod:`graspsym.teaching.answers`.

>>> check(None, 6)
Answer: not given yet
>>> check(6, 6)
Answer: correct
>>> check(5, 6, "F for the Puma")
F for the Puma: not correct: 5 was given
>>> check("2*pi/4", sp.pi / 2)
Answer: correct
>>> check("0.30000000000000001", sp.Rational(3, 10))
Answer: not correct: 0.30000000000000001 was given
>>> check("asin(2)", 2).status                 # not real: different from 2, proven by ball arithmetic
'incorrect'
>>> check("((sin(q)**64)**64)**64", 1)
Answer: too large to check: it would expand to degree 4096 (at most 256)
>>> check([sp.Rational(5, 2), sp.Rational(3, 2)], "02-three-bar-base")
The bases that give a three-bar a singular configuration: correct
>>> check("4/3", "08-disk-threshold", seed=1)      # student 1's variant: contacts at (-1, 0), (-7/25, 24/25)
The threshold μ* for force closure of two hard fingers on the disk (variant 1): correct
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp
from sympy.printing.defaults import Printable

from .._checks import describe
from ..errors import BudgetExceeded, InputError, InputTypeError, NotFound
from ..printing.printers import escape_text as _escape_text
from .answers.comparing import compare, same_span
from .answers.reading import parse_answer, read_answer  # noqa: F401 (parse_answer: graspsym.exercises.parse_answer)
from .book import EXERCISES, get
from .book.core import seed_of

__all__ = ["check", "same_span", "Verdict"]


class Verdict(Printable):
    """Outcome of :func:`check`: ``status``, ``ok`` and a ``message``.

    ``status`` is ``"correct"``, ``"incorrect"``, ``"cannot check"`` (not read, too large, or not
    decidable exactly: the message says which and why) or ``"not given"``; ``ok`` is True for
    correct, None when no answer was given, False otherwise.
    """

    _MARKS = {"correct": r"\checkmark", "incorrect": r"\times", "cannot check": "?", "not given": r"\cdot"}

    def __init__(self, ok, message, status: str | None = None):
        if ok is not None and not isinstance(ok, bool):
            raise InputTypeError(f"ok: expected True, False or None, got {describe(ok)}")
        if not isinstance(message, str):
            raise InputTypeError(f"message: expected a string, got {describe(message)}")
        if status is not None and (not isinstance(status, str) or status not in self._MARKS):
            raise InputError(f"status: expected one of {sorted(self._MARKS)} or None, got {describe(status)}")
        self.ok, self.message = ok, message
        self.status = status or {True: "correct", False: "incorrect", None: "not given"}[ok]

    def __bool__(self):
        return bool(self.ok)

    def _sympystr(self, printer):
        return self.message

    def __repr__(self):
        return self.message

    def _latex(self, printer):
        return r"%s\ \text{%s}" % (self._MARKS[self.status], _escape_text(self.message))

    def _repr_latex_(self):
        """Text with the mark as math, so that a long question wraps in the handouts instead of running off."""
        return r"$%s$ %s" % (self._MARKS[self.status], _escape_text(self.message))


def _free_symbols(expected) -> set:
    out = set()
    if isinstance(expected, (list, tuple, set, frozenset, sp.MatrixBase, sp.FiniteSet)):
        for x in expected:
            out |= _free_symbols(x)
    elif isinstance(expected, sp.Basic):
        out |= expected.free_symbols
    return out


def _names(expected) -> dict:
    """The names an answer may give the expected answer's symbols: each symbol's own name and, for a Greek
    letter, the letter itself (``mu`` or ``μ``, ``theta`` or ``θ``)."""
    from sympy.printing.pretty.pretty_symbology import greek_unicode
    names = {}
    for s in sorted(_free_symbols(expected), key=str):
        names[str(s)] = s
        if greek_unicode.get(str(s)):
            names.setdefault(greek_unicode[str(s)], s)
    return names


@lru_cache(maxsize=256)
def _expected(key: str, seed: int | None):
    """An exercise's expected answer for a variant, computed once (exercises are deterministic)."""
    return get(key).answer(seed)


_UNDECIDED = ("graspsym cannot decide exactly whether this is right: it proves equality of fractions, square roots, "
              "π, and sin/cos of symbols and of rational multiples of π; write the answer in those terms")


def check(answer, expected, what: str | None = None, span: bool = False, seed=None) -> Verdict:
    """Compare ``answer`` with an exercise's answer (``expected`` its key) or with a value, exactly.

    With a key of :data:`graspsym.teaching.exercise_book.EXERCISES` the expected answer
    is computed there, out of sight (for the variant of ``seed``, an integer or a
    student id, when given), and compared as the exercise says (its ``compare``): sets
    as sets (any order), ordered answers element by element, matrices entry by
    entry, and property exercises by their test.  With a value: numbers and
    matrices exactly (trigonometric identities and π included); ``span=True``
    compares column spaces.

    Every answer gets a :class:`Verdict`, never an exception: "correct" (proven
    exactly), "not correct" (proven, exactly or by ball arithmetic), or cannot
    check: "not read" (the text is not a formula graspsym reads), "too large to
    check" (a size budget, checked before anything is built), "could not compare"
    (equality is undecidable for these expressions).  The message shows what was
    given and never the expected answer or anything computed from it.
    """
    kind, test = ("span" if span else None), None
    if isinstance(expected, str):
        if expected not in EXERCISES:
            raise NotFound(f"expected: no exercise {expected!r}; known: {sorted(EXERCISES)}")
        ex, seed = EXERCISES[expected], seed_of(seed)
        first = ex.title[0].upper() if ex.title[0].isascii() else ex.title[0]       # "μ* and …" stays μ
        what = what or first + ex.title[1:] + ("" if seed is None else f" (variant {seed})")
        params = ex.variant(seed)
        kind, expected = ex.compare, _expected(ex.key, seed)
        test = None if ex.test is None else (lambda a: ex.test(a, **params))
    elif seed is not None:
        raise InputError(f"seed: a variant is drawn for an exercise of the book; expected: give its key, "
                         f"got the value {expected!r}")
    what = what or "Answer"
    if answer is None:
        return Verdict(None, f"{what}: not given yet")
    typed = " ".join(answer.split()) if isinstance(answer, str) else None
    try:
        value = read_answer(answer, _names(expected))
    except BudgetExceeded as exc:
        return Verdict(False, f"{what}: too large to check: {str(exc).removeprefix('answer: ')}", "cannot check")
    except (TypeError, ValueError) as exc:
        return Verdict(False, f"{what}: not read: {str(exc).removeprefix('answer: ')}", "cannot check")
    except Exception as exc:                                   # never a traceback from deep inside SymPy
        return Verdict(False, f"{what}: not read ({type(exc).__name__})", "cannot check")
    try:
        read_answer(expected, {})                              # the expected value within the same budgets
    except Exception:
        return Verdict(False, f"{what}: could not compare: the expected value is beyond the checker's budgets",
                       "cannot check")
    try:
        ok = compare(value, expected, kind, test)
    except Exception as exc:                                   # its text could quote the expected answer
        return Verdict(False, f"{what}: could not compare: graspsym failed on this answer ({type(exc).__name__})",
                       "cannot check")
    if ok:
        return Verdict(True, f"{what}: correct")
    if ok is None:
        return Verdict(False, f"{what}: could not compare: {_UNDECIDED}", "cannot check")
    shown = typed if typed is not None else sp.sstr(value)
    return Verdict(False, f"{what}: not correct: {shown if len(shown) < 60 else 'your value'} was given")
