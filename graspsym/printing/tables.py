"""Tables of short cells (text, numbers, SymPy objects), typeset as math arrays at natural widths.

A table wider than a handout's line (:data:`graspsym.printing.display.WIDTH`) is split into column
blocks, each repeating the first (label) column; text cells may hold ``$…$`` mathematics.

>>> print(table(["grasp", "rank $G$"], [["two fingers", 3]]))
grasp        rank G
-----------  ------
two fingers  3
"""
from __future__ import annotations

from sympy.printing.defaults import Printable

from ..errors import InputError, InputTypeError
from .._checks import describe
from .display import WIDTH
from .printers import _Latex, escape_text, wrap
from .typeset import width

__all__ = ["table", "Table"]


class Table(Printable):
    """A table of short cells typeset as a math array: natural column widths in the notebook and in print.

    Cells are text, numbers or SymPy objects; text may hold ``$…$`` mathematics.
    """

    def __init__(self, header, rows, note: str | None = None):
        for what, cells in [("header", header), ("rows", rows)] + [(f"rows[{k}]", r) for k, r in enumerate(
                rows if isinstance(rows, (list, tuple)) else ())]:
            if not isinstance(cells, (list, tuple)):
                raise InputTypeError(f"{what}: expected a list of {'rows' if what == 'rows' else 'cells'}, "
                                     f"got {describe(cells)}")
        if note is not None and not isinstance(note, str):
            raise InputTypeError(f"note: expected a string or None, got {describe(note)}")
        self.header, self.rows, self.note = list(header), [list(r) for r in rows], note
        if any(len(r) != len(self.header) for r in self.rows):
            raise InputError(f"rows: expected {len(self.header)} cells per row (one per header cell), got {[len(r) for r in self.rows]}")

    @staticmethod
    def _cell(x, printer) -> str:
        if isinstance(x, str):
            parts = x.split("$")
            return "".join(r"\text{%s}" % escape_text(p) if k % 2 == 0 and p else p
                           for k, p in enumerate(parts)) or r"\text{—}"
        return printer.doprint(x)

    def _blocks(self, printer) -> list:
        """Column blocks that fit a line, each repeating the first (label) column."""
        printer = _Latex({"fold_short_frac": True})     # π/3 on one line: rows of a table stay apart
        cells = [[self._cell(x, printer) for x in r] for r in [self.header] + self.rows]
        col_w = [max(width(r[k]) for r in cells) + 10.0 for k in range(len(self.header))]
        blocks, current = [], [0]
        for k in range(1, len(self.header)):
            if len(current) > 1 and sum(col_w[j] for j in current + [k]) + 8.0 > WIDTH:
                blocks.append(current)
                current = [0]
            current.append(k)
        return blocks + [current], cells

    def _latex_blocks(self, printer) -> list:
        blocks, cells = self._blocks(printer)
        out = []
        words = [all(isinstance(r[k], str) and "$" not in r[k] for r in self.rows) for k in range(len(self.header))]
        for cols in blocks:
            spec = "l|" + "".join("l" if words[k] else "c" for k in cols[1:])   # words flush left, numbers centred
            head = " & ".join(cells[0][k] for k in cols)
            body = r" \\[2pt] ".join(" & ".join(r[k] for k in cols) for r in cells[1:])
            out.append(r"\begin{array}{%s}%s \\ \hline %s\end{array}" % (spec, head, body))
        if self.note:
            out += [r"\text{%s}" % escape_text(part) for part in wrap(self.note)]
        return out

    def _latex(self, printer) -> str:
        return r"\begin{aligned}&" + r" \\[6pt] &".join(self._latex_blocks(printer)) + r"\end{aligned}"

    def _repr_latex_(self) -> str:
        return r"\begin{align*}&" + r" \\[6pt] &".join(self._latex_blocks(_Latex())) + r"\end{align*}"

    def _sympystr(self, printer) -> str:
        rows = [self.header] + self.rows
        cells = [[x.replace("$", "") if isinstance(x, str) else printer.doprint(x) for x in r] for r in rows]
        widths = [max(len(r[k]) for r in cells) for k in range(len(self.header))]
        out = ["  ".join(c.ljust(w) for c, w in zip(r, widths)) for r in cells]
        return "\n".join(out[:1] + ["  ".join("-" * w for w in widths)] + out[1:] + ([self.note.replace("$", "")] if self.note else []))


def table(header, rows, note: str | None = None) -> Table:
    """A table (header and rows of short cells) that typesets at natural widths: see :class:`Table`."""
    return Table(header, rows, note)
