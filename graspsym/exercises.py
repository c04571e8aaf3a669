"""Checking a student's answer against graspsym.

>>> check(None, 6)
Answer: not given yet (replace None with your answer)
>>> check(6, 6)
Answer: correct
>>> check(5, 6, "F for the Puma")
F for the Puma: not correct: 5 was given
"""
from __future__ import annotations

import sympy as sp
from sympy.printing.defaults import Printable

from .algebra import is_zero, rank

__all__ = ["check", "same_span", "Verdict"]


class Verdict(Printable):
    """Outcome of :func:`check`: ``ok`` (True, False or None if no answer) and a message."""

    def __init__(self, ok, message):
        self.ok, self.message = ok, message

    def __bool__(self):
        return bool(self.ok)

    def _sympystr(self, printer):
        return self.message

    def __repr__(self):
        return self.message

    def _latex(self, printer):
        mark = {True: r"\checkmark", False: r"\times", None: r"\cdot"}[self.ok]
        return r"%s\ \text{%s}" % (mark, _escape_text(self.message))


#: LaTeX's special characters inside ``\text{...}``.  SymPy's ``latex_escape`` is not used: it writes
#: ``^`` as ``\textasciicircum`` with no terminator, so "G^T" becomes the undefined ``\textasciicircumT``.
_TEXT_ESCAPES = {"\\": r"\textbackslash{}", "_": r"\_", "^": r"\^{}", "&": r"\&", "%": r"\%", "#": r"\#",
                 "$": r"\$", "{": r"\{", "}": r"\}", "~": r"\~{}"}


def _escape_text(s: str) -> str:
    r"""Escape LaTeX's special characters for use inside ``\text{...}``."""
    return "".join(_TEXT_ESCAPES.get(ch, ch) for ch in s)


def same_span(A, B) -> bool:
    """Do the columns of A and B span the same space (generically, exactly)?"""
    A, B = sp.Matrix(A), sp.Matrix(B)
    if A.rows != B.rows:
        return False
    ra, rb = rank(A), rank(B)
    return ra == rb == rank(A.row_join(B))


def check(answer, expected, what: str = "Answer", span: bool = False) -> Verdict:
    """Compare ``answer`` with ``expected`` (computed by graspsym), exactly.

    Numbers and matrices are compared exactly (trigonometric identities
    included); with ``span=True`` two matrices match when their columns span the
    same space (a nullspace basis is not unique).  The message never reveals the
    expected value.
    """
    if answer is None:
        return Verdict(None, f"{what}: not given yet (replace None with your answer)")
    try:
        if span:
            ok = same_span(answer, expected)
        elif isinstance(expected, (sp.MatrixBase, list, tuple)):
            a, e = sp.Matrix(answer), sp.Matrix(expected)
            ok = a.shape == e.shape and all(is_zero(x - y) for x, y in zip(a, e))
        else:
            ok = is_zero(sp.sympify(answer) - sp.sympify(expected))
    except (TypeError, ValueError, sp.SympifyError) as exc:
        return Verdict(False, f"{what}: could not compare ({exc})")
    if ok:
        return Verdict(True, f"{what}: correct")
    shown = sp.sstr(answer)
    return Verdict(False, f"{what}: not correct: {shown if len(shown) < 60 else 'your value'} was given")
