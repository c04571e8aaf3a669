"""Tables: typeset as math arrays, split into column blocks when wide, rows checked."""
import pytest
import sympy as sp

from graspsym.printing.tables import table


def test_table_typesets_as_an_array_and_splits_when_wide():
    t = table(["grasp", "rank $G$", "class"], [["a", 3, "force closure"], ["b", sp.Symbol("q") ** 2, "—"]], note="n")
    tex = t._repr_latex_()
    assert r"\begin{array}{l|cl}\text{grasp} & \text{rank }G & \text{class}" in tex and r"q^{2}" in tex   # words flush left
    assert str(t).splitlines()[0].split() == ["grasp", "rank", "G", "class"]
    wide = table(["name"] + [f"column number {k}" for k in range(12)], [["x"] + list(range(12))])
    assert wide._repr_latex_().count(r"\begin{array}") >= 2
    with pytest.raises(ValueError, match="rows: expected 3 cells"):
        table(["a", "b", "c"], [[1, 2]])


@pytest.mark.parametrize("header, rows, message", [
    ("ab", [[1, 2]], "header: expected a list of cells, got 'ab'"),
    (["a", "b"], [(1, 2), 3], r"rows\[1\]: expected a list of cells, got 3"),
    (["a", "b"], "xy", "rows: expected a list of rows"),
])
def test_bad_header_or_rows_are_named(header, rows, message):
    with pytest.raises(TypeError, match=message):
        table(header, rows)
