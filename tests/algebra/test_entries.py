"""Matrix entries as the engine takes them: checked copies, floats found, the memoised survey."""
import pytest
import sympy as sp

from graspsym.algebra.entries import has_floats, matrix_of


def test_has_floats():
    assert has_floats(sp.Matrix([[1, sp.Float(0.5)]])) and not has_floats(sp.Matrix([[1, sp.Rational(1, 2)]]))


def test_matrix_of_a_sympy_matrix_is_a_checked_copy():
    """A SymPy matrix is checked entry by entry without being rebuilt: the result is a mutable copy
    (changing it leaves the input alone), and a bad entry is named by its index."""
    q = sp.Symbol("q")
    for M in (sp.Matrix([[sp.sin(q), 0], [1, q]]), sp.ImmutableMatrix([[sp.sin(q), 0], [1, q]]),
              sp.SparseMatrix([[sp.sin(q), 0], [1, q]])):
        out = matrix_of(M, "A")
        assert isinstance(out, sp.MutableDenseMatrix) and out == M and out is not M
        out[0, 1] = 7
        assert M[0, 1] == 0
    for bad, why in ((sp.oo, "expected a finite value"), (sp.nan, "expected a finite value")):
        with pytest.raises(ValueError, match=rf"A\[1, 0\]: {why}"):
            matrix_of(sp.Matrix([[q, 1], [q + bad, 2]]), "A")


def _walked(e) -> set:
    """What ``survey`` reports, found by a plain walk of every path (no memo): the reference."""
    out = set()
    for x in sp.preorder_traversal(e):
        if x.is_Atom:
            if x.is_Float:
                out.add("float")
            elif x in (sp.nan, sp.zoo, sp.oo, sp.S.NegativeInfinity):
                out.add("non-finite")
            elif not (x.is_Rational or x is sp.pi or (x.is_Symbol and x.is_real)):
                out.add("maybe complex")
        elif isinstance(x, (sp.atan, sp.asin, sp.acos, sp.atan2, sp.acot)):
            out |= {"inverse trig", "maybe complex"}
        elif x.is_Pow:
            if x.exp.is_negative:
                out.add("negative power")
            if not (x.exp.is_Integer or (x.exp == sp.S.Half and x.base.is_Rational and x.base > 0)):
                out.add("maybe complex")
        elif not (x.is_Add or x.is_Mul or isinstance(x, (sp.sin, sp.cos))):
            out.add("maybe complex")
    return out


def test_a_subtree_surveyed_once_still_marks_every_expression_that_holds_it():
    # subtrees are remembered across expressions: a float, a negative power or a complex atom deep in a
    # shared subtree must reach every expression built on it, surveyed before or after the subtree itself
    import random
    from graspsym.algebra import entries as E
    q1, q2 = sp.symbols("q1 q2", real=True)
    w = sp.Symbol("w")                              # no assumptions: maybe complex
    rng = random.Random(3)
    leaves = [q1, q2, sp.sin(q1), sp.cos(q1 + q2), sp.pi, sp.Rational(2, 3), sp.Float(0.25), w, 1 / (q1 + 2),
              sp.sqrt(3), sp.atan(q2), sp.exp(q1)]
    pool = list(leaves)
    for _ in range(300):                           # random trees sharing earlier trees as subtrees
        a, b = rng.choice(pool), rng.choice(pool)
        pool.append(rng.choice([sp.Add, sp.Mul])(a, b) if rng.random() < 0.8 else sp.cos(a))
    E._SURVEYS.clear()
    order = pool[::-1]                             # big trees first, then their subtrees; then again
    for e in order + pool:
        assert E.survey(e) == _walked(e), e
    assert E.survey(sp.Float(0.5) * sp.sin(q1) + q2) == {"float"}
    assert E.survey(sp.sin(q1) * q2 + 1) == frozenset()


def test_a_refusal_describes_a_large_entry_instead_of_printing_it():
    # printing a 10⁵-node entry into a refusal took minutes (a fuzzed hand: 200 s for a 10-million-character
    # message); the message now says what the entry is
    from graspsym.algebra import rank
    from graspsym.algebra.entries import SHOWN_NODES, shown
    from graspsym.errors import NotDecidable
    q = sp.Symbol("q", real=True)
    big = sum(sp.sin(k * q) * sp.sqrt(1 + q ** 2) for k in range(1, 200))      # a root of a symbol: refused
    assert shown(big) == f"an Add of 199 terms (more than {SHOWN_NODES} nodes, not printed)"
    assert shown(sp.Matrix([[big]])) == f"a 1 x 1 matrix (more than {SHOWN_NODES} nodes, not printed)"
    assert shown(sp.sin(q) + 1) == "sin(q) + 1"
    with pytest.raises(NotDecidable) as info:
        rank(sp.Matrix([[big, 1], [1, q]]))
    assert "M[0, 0]" in str(info.value) and "not printed" in str(info.value) and len(str(info.value)) < 2000
