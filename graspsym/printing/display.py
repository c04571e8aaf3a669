"""Showing derived matrices as a textbook prints them: readable entries, and every line fits the page.

:func:`show` returns an object that typesets itself (Jupyter, and the LaTeX of
the lecture PDFs): entries in their readable form (sums of angles, factored
where shorter: :func:`graspsym.algebra.readable`), columns packed into lines
that fit the page (split by contact block, or in column groups, each labelled),
and entries too long for a line named ``k_1, k_2, …`` and given under "where",
each broken at its top-level sums.  The text form is the same content for a
terminal.  Nothing shown is re-derived: the readable forms are equal to the
exact entries (tested).

>>> import sympy as sp
>>> q1, q2 = sp.symbols("q1 q2")
>>> print(show(sp.Matrix([[sp.cos(q1)*sp.cos(q2) - sp.sin(q1)*sp.sin(q2), 1]]), "M"))
M = [cos(q1 + q2), 1]
"""
from __future__ import annotations

import math
import numbers

import sympy as sp
from sympy.printing.defaults import Printable

from ..errors import InputError, InputTypeError
from .._checks import as_matrix, describe
from ..algebra import readable
from ..algebra.entries import entry
from .printers import _Latex, _Str, latex, name_latex  # (latex: the notebooks write gs.display.latex)
from .typeset import TEXT_WIDTH, matrix_width, width

__all__ = ["show", "Shown", "WIDTH", "latex"]

#: points of a handout's line a shown matrix may use (the line is 472 pt: a little is kept free)
WIDTH = TEXT_WIDTH - 12


class Shown(Printable):
    """A matrix (or expression) ready to print: readable entries, fitted lines, named long entries.

    Build with :func:`show`.  ``lines`` holds the pieces ``(label, matrix, rule sizes)``;
    ``where`` the named sub-expressions ``(k_i, expression)``; ``factor`` the
    rational number pulled out in front (1 if none): ``M = factor · entries``
    with the ``where`` names substituted.
    """

    def __init__(self, M, name=None, col_groups=None, col_labels=None, row_groups=None, row_labels=None,
                 budget: float = WIDTH, text_name=None, cse: bool = False, common_factor: bool = False):
        self.M = as_matrix(M, "M") if not isinstance(M, sp.MatrixBase) else M
        _check_layout(self.M.shape, name=name, text_name=text_name, budget=budget, col_groups=col_groups,
                      row_groups=row_groups, col_labels=col_labels, row_labels=row_labels)
        self.name, self.budget = name, budget
        self.text_name = text_name or name
        self.factor = _rational_content(self.M) if common_factor else sp.Integer(1)
        self.where, self.lines, self.entries = [], [], self.M
        if 0 in self.M.shape:                           # J of a palm-only grasp: no joints, nothing to fit
            return
        entries = sp.Matrix(self.M.rows, self.M.cols, [readable(e / self.factor) for e in self.M])
        self.where = []
        if cse and sp.count_ops(entries) > 60:          # small bases read better without names
            entries = self._shared(entries)
        self._head = self._lhs_width(name, col_labels)
        self._ruled = col_groups is not None
        groups = col_groups or [[j] for j in range(entries.cols)]
        shared = list(self.where)
        for _ in range(4):   # align* gives every line the widest left side: name and pack again until it fits
            self.where = list(shared)
            self.entries = self._name_long(entries)
            self.lines = self._pack(self.entries, groups, col_labels, row_groups, row_labels)
            head = max(self._line_head(name, label) for label, _, _ in self.lines)
            if head <= self._head:
                break
            self._head = head

    def _shared(self, E):
        """Common sub-expressions named k_1, k_2, … (defined under "where"), as in a textbook derivation."""
        subs, (reduced,) = sp.cse([E], symbols=(sp.Symbol(f"k_{n}") for n in range(1, 10**6)))
        self.where += [(k, readable(e)) for k, e in subs]
        return reduced

    @staticmethod
    def _lhs_width(name, labels) -> float:
        """Points the left-hand side takes (the widest name with a label; align* gives every line that much)."""
        if not name:
            return 4.0
        longest = max([len(str(x)) for x in labels or []] + [len("columns 10–12")])
        return width(name_latex(name)) + 0.72 * 5.1 * longest + 14.0

    @staticmethod
    def _line_head(name, label) -> float:
        if not name:
            return 4.0 + (width(r"\text{%s: }" % label) if label else 0.0)
        return width(name_latex(name)) + (0.72 * width(r"\text{%s}" % label) if label else 0.0) + 14.0

    @property
    def ops(self) -> int:
        """Size of what is shown: operations in the entries and the named sub-expressions."""
        return int(sp.count_ops(self.entries) + sum(sp.count_ops(e) for _, e in self.where))

    def _name_long(self, E):
        """Entries too wide for a line even alone become k_1, k_2, … (given under "where")."""
        limit = self.budget - self._head - matrix_width([0], E.rows)
        seen = {}
        out = []
        first = len(self.where) + 1
        for e in E:
            if width(latex(e)) > limit:
                if e not in seen:
                    seen[e] = sp.Symbol(f"k_{len(seen) + first}")
                    self.where.append((seen[e], e))
                out.append(seen[e])
            else:
                out.append(e)
        return sp.Matrix(E.rows, E.cols, out)

    def _pack(self, E, groups, labels, row_groups, row_labels):
        """Consecutive column groups per line, as many as fit (each line labelled when there are several)."""
        col_w = [max([width(latex(E[i, j])) for i in range(E.rows)] + [6.0]) for j in range(E.cols)]
        groups, labels = self._split_wide_groups(groups, labels, col_w, E.rows)
        lines, current = [], []
        for k, g in enumerate(groups):
            cols = [j for n in current + [k] for j in groups[n]]
            if current and self._head + matrix_width([col_w[j] for j in cols], E.rows) > self.budget:
                lines.append(current)
                current = []
            current.append(k)
        if current:
            lines.append(current)
        out = []
        for line in lines:
            cols = [j for k in line for j in groups[k]]
            label = self._label([(labels[k] if labels else None, groups[k]) for k in line]) if len(lines) > 1 else None
            sizes = self._sizes(line, groups, labels) if self._ruled else [len(cols)]
            out.append((label, E.extract(list(range(E.rows)), cols), sizes))
        self._row_groups, self._row_labels = row_groups, row_labels
        return out

    @staticmethod
    def _sizes(line, groups, labels) -> list:
        """Columns between the vertical rules of one line: the pieces of one split group stay together."""
        sizes, parents = [], []
        for k in line:
            parent = labels[k][0] if labels and isinstance(labels[k], tuple) else None
            if sizes and parent is not None and parents[-1] == parent:
                sizes[-1] += len(groups[k])
            else:
                sizes.append(len(groups[k]))
                parents.append(parent)
        return sizes

    @staticmethod
    def _label(pieces) -> str:
        """One line's label: its groups' labels, the columns of a split group as a range ("contact 1, columns 2–3")."""
        parts = []
        for label, cols in pieces:
            parent, within = label if isinstance(label, tuple) else (label, None)
            if parts and parent is not None and parts[-1][0] == parent and within is not None:
                parts[-1][1].extend(within)
            else:
                parts.append((parent, list(within) if within is not None else None, cols))
        out = []
        for parent, within, cols in parts:
            if parent is None:
                out.append(_column_range(within if within is not None else cols))
            else:
                out.append(parent if within is None else f"{parent}, {_column_range(within)}")
        return ", ".join(out) if parts[0][0] is not None else _column_range([j for _, c in pieces for j in c])

    def _split_wide_groups(self, groups, labels, col_w, rows):
        """A group (a contact's or a finger's columns) wider than a line is shown column by column.

        A split group's pieces are labelled ``(group label, [column within the group])``.
        """
        out_g, out_l = [], []
        for k, g in enumerate(groups):
            if len(g) > 1 and self._head + matrix_width([col_w[j] for j in g], rows) > self.budget:
                out_g += [[j] for j in g]
                out_l += [(labels[k] if labels else None, [n]) for n in range(len(g))]
            else:
                out_g.append(g)
                out_l.append(labels[k] if labels else None)
        return out_g, (out_l if labels else None)

    # -- LaTeX ----------------------------------------------------------------------
    def _matrix_latex(self, M, sizes, printer) -> str:
        spec = "|".join("c" * s for s in sizes)
        rows = []
        groups = self._row_groups or [list(range(M.rows))]
        for k, g in enumerate(groups):
            for n, i in enumerate(g):
                line = " & ".join(printer.doprint(M[i, j]) for j in range(M.cols))
                if n == len(g) - 1 and k < len(groups) - 1:
                    line += r" \\ \hline"
                rows.append(line)
        body = r" \\ ".join(rows).replace(r"\\ \hline \\", r"\\ \hline")
        return r"\left[\begin{array}{%s}%s\end{array}\right]" % (spec, body)

    def _latex_lines(self, printer=None) -> list:
        printer = _Latex()                  # the entries' own order (positive terms first), whatever called
        name = name_latex(self.name) if self.name else ""
        if 0 in self.M.shape:
            return [(name + " &\\in " if name else "& ") + r"\mathbb{R}^{%d \times %d}\ \text{(empty)}" % self.M.shape]
        out = []
        for label, M, sizes in self.lines:
            # the {} keeps the group a list: TeX unpacks a group holding one accent (\tilde J_1 → double subscript)
            lhs = (r"{%s{}}" % name + (r"_{\text{%s}}" % label) if label else name) if name else \
                (r"\text{%s: }" % label if label else "")
            factor = "" if self.factor == 1 else printer.doprint(self.factor) + " "
            out.append((lhs + " &= " if lhs else "& ") + factor + self._matrix_latex(M, sizes, printer))
        if self.where:
            out.append(r"&\text{where}")
            for k, e in self.where:
                out += self._broken(printer.doprint(k), e, printer)
        return out

    def _broken(self, lhs, e, printer) -> list:
        """``lhs = e`` over as many lines as it needs, broken between top-level terms."""
        terms = sp.Add.make_args(e) if e.is_Add else (e,)
        lines, current = [], []
        for t in terms:
            trial = current + [t]
            if current and self._head + width(printer.doprint(sp.Add(*trial, evaluate=False))) > self.budget:
                lines.append(current)
                current = [t]
            else:
                current = trial
        lines.append(current)
        out = []
        for n, chunk in enumerate(lines):
            text = printer.doprint(sp.Add(*chunk, evaluate=False)) if len(chunk) > 1 else printer.doprint(chunk[0])
            if n and not text.startswith("-"):
                text = "+ " + text
            out.append((lhs + " &= " if n == 0 else r"&\quad ") + text)
        return out

    def _latex(self, printer) -> str:
        return r"\begin{aligned}" + r" \\ ".join(self._latex_lines(printer)) + r"\end{aligned}"

    def _repr_latex_(self) -> str:
        # a display of its own: align* breaks across pages in print, MathJax shows it in the notebook
        lines = self._latex_lines()
        return r"\begin{align*}" + r" \\ ".join(lines) + r"\end{align*}"

    # -- text ---------------------------------------------------------------------------
    def _sympystr(self, printer=None) -> str:
        printer, out = _Str(), []
        if 0 in self.M.shape:
            return f"{self.text_name or 'M'} = (empty {self.M.rows}x{self.M.cols} matrix)"
        for label, M, _ in self.lines:
            head = (self.text_name or "") + (f" ({label})" if label else "")
            rows = [printer.doprint(list(M.row(i))) for i in range(M.rows)]
            body = rows[0] if len(rows) == 1 else "[" + ",\n ".join(rows) + "]"
            body = body if self.factor == 1 else f"{printer.doprint(self.factor)} * {body}"
            out.append(f"{head} = {body}" if head else body)
        if self.where:
            out.append("where")
            out += [f"  {printer.doprint(k)} = {printer.doprint(e)}" for k, e in self.where]
        return "\n".join(out)


def _content(entries) -> sp.Rational:
    """The positive rational that divides the entries to integer content (1/4 for [1/4, √3/4]); 1 if all zero."""
    nums, dens = [], []
    for e in entries:
        if e != 0:
            c = sp.Rational(e.as_content_primitive()[0])
            nums.append(c.p)
            dens.append(c.q)
    return sp.Rational(math.gcd(*nums), math.lcm(*dens)) if nums else sp.Integer(1)


def common_factor(v) -> tuple:
    """``(c, w)`` with ``v = c · w``: the rational content and the monomial every entry of ``v`` shares.

    >>> g, m = sp.symbols("g m", positive=True)
    >>> common_factor(sp.Matrix([-7 * g * m / 8, sp.sqrt(3) * g * m / 8, 0]))
    (g*m/8, Matrix([
    [     -7],
    [sqrt(3)],
    [      0]]))
    """
    v = sp.Matrix(v)
    if all(e == 0 for e in v):
        return sp.Integer(1), v
    tags = sp.symbols(f"_tag0:{len(v)}", cls=sp.Dummy)
    outer = sp.factor_terms(sp.Add(*[t * e for t, e in zip(tags, v)]))
    c, rest = outer.as_independent(*tags, as_Add=False)
    if c == 0 or c.has(*tags):
        return sp.Integer(1), v
    c = -c if c.could_extract_minus_sign() else c
    return c, v.applyfunc(lambda e: sp.expand(e / c) if e != 0 else e)


def _rational_content(M) -> sp.Rational:
    """The factor to pull out in front of ``M``: the content its columns all share (else 1).

    [1/4, √3/4]ᵀ becomes ¼·[1, √3]ᵀ; a basis whose columns have different contents
    ([1, 1]ᵀ beside [1/4, −1/4]ᵀ) is left alone, since pulling ¼ out would make the first column 4s.
    """
    contents = {_content(M.col(j)) for j in range(M.cols) if any(e != 0 for e in M.col(j))}
    return contents.pop() if len(contents) == 1 else sp.Integer(1)


def _column_range(cols) -> str:
    a, b = cols[0] + 1, cols[-1] + 1
    return f"column {a}" if a == b else f"columns {a}–{b}"


def _check_layout(shape, budget, col_groups, row_groups, **texts) -> None:
    """Shown's layout options checked: names and labels text, groups lists of indices, a positive budget."""
    for what, text in texts.items():
        labels = text if what.endswith("labels") else [text]
        if what.endswith("labels") and text is not None and not isinstance(text, (list, tuple)):
            raise InputTypeError(f"{what}: expected a list of strings (one per group), got {describe(text)}")
        for k, t in enumerate(labels or ()):
            if t is not None and not isinstance(t, str):
                raise InputTypeError(f"{what}{f'[{k}]' if what.endswith('labels') else ''}: expected a string "
                                     f"(LaTeX) or None, got {describe(t)}")
    if isinstance(budget, bool) or not isinstance(budget, numbers.Real) or not budget > 0:
        raise InputTypeError(f"budget: expected a positive number (points per line), got {describe(budget)}")
    for what, groups, n in (("col_groups", col_groups, shape[1]), ("row_groups", row_groups, shape[0])):
        if groups is None:
            continue
        if not isinstance(groups, (list, tuple)) or not all(isinstance(g, (list, tuple, range)) for g in groups):
            raise InputTypeError(f"{what}: expected a list of lists of indices, got {describe(groups)}")
        for k, g in enumerate(groups):
            if not all(isinstance(i, numbers.Integral) and not isinstance(i, bool) and 0 <= i < n for i in g):
                raise InputError(f"{what}[{k}]: expected indices in 0..{n - 1}, got {describe(g)}")


def show(M, name: str | None = None, **layout) -> Shown:
    """``M`` (a matrix or an expression) ready to typeset: readable, fitted to the page, long entries named.

    ``layout``: ``col_groups`` (lists of column indices kept together, e.g. a
    contact's columns), ``col_labels`` (one per group, used when the matrix is
    split over lines), ``row_groups`` (rows separated by a rule), ``common_factor``
    (pull a rational factor of every entry out in front), ``budget``
    (characters per line), ``text_name`` (the name in the text form, when
    ``name`` is LaTeX).
    """
    if not isinstance(M, sp.MatrixBase):
        M = sp.Matrix([[entry(M, "M")]])
    return Shown(M, name, **layout)
