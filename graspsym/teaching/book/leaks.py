"""An exercise answered on its own sheet: the expected answer printed the ways a sheet prints it, found in a text.

:func:`leaked_answers` takes a student sheet's text (``pdftotext``, or the LaTeX
source) and returns the exercises whose expected answer (at the printed
parameters) appears in it.  An answer is searched in every form a sheet would
print it (:func:`printed_forms`): as SymPy writes it (``8*sqrt(3) + 31/2``), as
the typeset page reads (``8√3 + 31/2``, ``π``, the minus sign ``−``), as LaTeX
(``\\frac{1}{2}``, ``\\sqrt{2}``, ``\\sqrt2``) and, for a number that is not an
integer, in decimals of one to four places that keep at least three significant
digits (``29.4``, ``29.36``; ``0.5`` is too short to mean anything).  A set is
searched in every order of its elements, in braces, brackets or parentheses; a
tuple in parentheses or brackets; a matrix as its entries row after row (as
``pdftotext`` may read it) and as a whole LaTeX matrix
(``\\begin{matrix}1 & 0 \\\\ 0 & 1\\end{matrix}``, also ``bmatrix``, ``pmatrix``); a
vector also as a tuple or transposed (a row of a larger matrix is not the answer).

What is not searched, because it is on any sheet for other reasons: **an answer
that is an integer from −9 to 9** (a count, an index, a dimension), and any
printed form shorter than two characters.  Lines of the text that hold only a
number (page numbers) are dropped first.  A form matches as a whole token:
spaces inside it may be present or not, it is not part of a longer number or
word (``√2`` is not found in ``2√2``, ``1/2`` not in ``11/23``), and the digits
of a number are not spread over a line break.

A hit is a place to look, not a proof: the same value may belong to another
system on the sheet (a table's 1/2 for another grasp); then say the sheet's
value differently or change the exercise's numbers.

>>> printed_forms(sp.sqrt(2))[:3]
['sqrt(2)', '√2', '\\\\sqrt{2}']
>>> leaked_answers("... so σmin (G) = √ 2 for this grasp", keys=["09-disk-sigma"])
{'09-disk-sigma': '√2'}
>>> leaked_answers("σmin (G) = 2√2", keys=["09-disk-sigma"])
{}
"""
from __future__ import annotations

import itertools
import re

import sympy as sp

from ..._checks import describe
from ...algebra.entries import entry
from ...errors import InputTypeError, NotFound
from . import EXERCISES, LECTURES, get

__all__ = ["printed_forms", "leaked_answers", "SMALL_INTEGERS"]

#: integer answers this small are not searched (they are on every sheet)
SMALL_INTEGERS = range(-9, 10)
#: a set with more elements is searched in its own order only (not in every order)
_MAX_PERMUTED = 4


def _unicode(s: str) -> str:
    s = re.sub(r"sqrt\((\w+)\)", r"√\1", s)
    s = s.replace("sqrt(", "√(").replace("pi", "π")
    return re.sub(r"(?<=[\d)])\*(?=[√π(a-zA-Z])", "", s).replace("*", "·")


def _scalar(x, small: bool) -> list:
    """The forms of one number or expression (``small``: search small integers too, inside a tuple)."""
    if isinstance(x, str):                       # a label in an answer (a contact model, "SF"): itself, never parsed
        return [x] * 4
    x = entry(x, "value")                        # anything else never a string: sympify would parse (and run) it
    if not small and x.is_Integer and int(x) in SMALL_INTEGERS:
        return []
    forms = [sp.sstr(x), _unicode(sp.sstr(x))]
    latex = sp.latex(x)
    forms += [latex, re.sub(r"\{(\w)\}", r"\1", latex)]
    if x.is_number and not x.is_Integer and x.is_real:
        v = float(x)
        for d in range(1, 5):
            s = f"{v:.{d}f}"
            if len(s.lstrip("-").replace(".", "").lstrip("0")) >= 3:
                forms.append(s)
    return forms


def _joined(items, style: int, opening: str, closing: str) -> str:
    return opening + ", ".join(_scalar(x, True)[style] for x in items) + closing


def printed_forms(value) -> list:
    """The texts a sheet could print ``value`` as (empty for an answer too small to search), no duplicates."""
    forms = []
    if isinstance(value, sp.MatrixBase):
        entries = list(value)
        forms += [" ".join(_scalar(x, True)[style] for x in entries) for style in (0, 1)]
        bodies = [" \\\\ ".join(" & ".join(_scalar(x, True)[2] for x in value.row(i)) for i in range(value.rows))]
        if 1 in value.shape:                 # a vector: as a tuple, and as its transpose in LaTeX
            forms += [_joined(entries, style, o, c) for style in (0, 1) for o, c in ("()", "[]")]
            bodies.append((" & " if value.rows > 1 else " \\\\ ").join(_scalar(x, True)[2] for x in entries))
        forms += [f"\\begin{{{env}}}{body}\\end{{{env}}}" for body in bodies for env in ("matrix", "bmatrix", "pmatrix")]
    elif isinstance(value, (set, frozenset, sp.FiniteSet)):
        items = list(value)
        orders = itertools.permutations(items) if len(items) <= _MAX_PERMUTED else [items]
        for order in orders:
            forms += [_joined(order, style, o, c) for style in (0, 1) for o, c in ("{}", "[]", "()")]
            forms += [_joined(order, 2, o, c) for o, c in (("\\{", "\\}"), ("\\left\\{", "\\right\\}"))]
    elif isinstance(value, (tuple, list)):
        forms += [_joined(value, style, o, c) for style in (0, 1) for o, c in ("()", "[]")]
    else:
        forms += _scalar(value, False)
    out = []
    for f in forms:
        if len(re.sub(r"\s", "", f)) >= 2 and f not in out:
            out.append(f)
    return out


def _pattern(form: str) -> re.Pattern:
    """Spaces may come and go around signs and symbols (``√ 2``), never inside a number or a word;
    two numbers apart in the form are apart in the text (the entries of a matrix)."""
    body, prev, gap = "", "", False
    for ch in form:
        if ch.isspace():
            gap = True
            continue
        if prev:
            both = prev.isalnum() and ch.isalnum()
            body += (r"\s+" if gap else "") if both else r"\s*"
        body, prev, gap = body + re.escape(ch), ch, False
    return re.compile(r"(?<![\w.])" + body + r"(?![\w]|\.\d)")


def _clean(text: str) -> str:
    text = "\n".join(line for line in text.splitlines() if not re.fullmatch(r"\s*\d+\s*", line))
    return text.replace("−", "-").replace("∗", "*").replace("\u00a0", " ")


def leaked_answers(text: str, lecture: int | None = None, keys=None, seed=None) -> dict:
    """The exercises (of ``lecture``, or ``keys``) whose expected answer appears in ``text``: key → the form found.

    ``seed``: look for that student's variant (default: the printed parameters).
    """
    if not isinstance(text, str):
        raise InputTypeError(f"text: expected the text (a string) to search, got {describe(text)}")
    if lecture is not None and (isinstance(lecture, bool) or not isinstance(lecture, int)):
        raise InputTypeError(f"lecture: expected a lecture's number or None, got {describe(lecture)}")
    if keys is not None:
        if isinstance(keys, str) or not isinstance(keys, (list, tuple, set, frozenset)):
            raise InputTypeError(f"keys: expected a list of exercise keys, got {describe(keys)}")
        for k in keys:
            if not isinstance(k, str) or k not in EXERCISES:
                raise NotFound(f"keys: no exercise {k!r}; known: {sorted(EXERCISES)}")
    if keys is None:
        keys = LECTURES.get(lecture, ()) if lecture is not None else [k for ks in LECTURES.values() for k in ks]
    text = _clean(text)
    found = {}
    for key in keys:
        for form in printed_forms(get(key).answer(seed)):
            if _pattern(form.replace("−", "-")).search(text):
                found[key] = form
                break
    return found
