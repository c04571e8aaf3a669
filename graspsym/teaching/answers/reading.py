"""Reading an answer: typed text by a whitelist parser, SymPy objects and containers, all within the budgets.

Text is parsed by :mod:`ast` and read node by node into the tree of :mod:`.tree` (numbers exactly,
from their own characters; names, ``pi``, ``+ - * / **``, six functions and ``sqrt``, lists); nothing
is evaluated as Python.  Its size is bounded (:mod:`.size`) before it is built.
"""
from __future__ import annotations

import ast
import math
import re
from fractions import Fraction

import sympy as sp

from ...algebra.entries import matrix_of
from ...errors import InputError
from .budgets import MAX_CHARS, MAX_DEPTH, MAX_DIGITS, MAX_ENTRIES, MAX_EXPONENT, MAX_NODES, shown_count, too_large
from .size import estimate_all
from .tree import FUNCTIONS, build, exact_value, from_sympy, nodes_of

__all__ = ["parse_answer", "read_answer"]

_CALLS = set(FUNCTIONS) | {"sqrt"}
_FAMILY = {ast.Add: "+", ast.Sub: "+", ast.Mult: "*", ast.Div: "*"}
_RESERVED = {"e", "E", "I", "i", "j", "J", "oo", "inf", "infinity", "nan", "exp", "log", "ln", "abs", "sqrt"} \
    | set(FUNCTIONS)
_MINUS = ("n", Fraction(-1))
_HALF = Fraction(1, 2)
_DECIMAL = re.compile(r"(?P<int>\d[\d_]*)?(?:\.(?P<frac>\d[\d_]*)?)?(?:[eE](?P<exp>[+-]?\d[\d_]*))?\Z")


def _literal(node, text: str) -> tuple:
    """A typed number, exactly: its own characters are read (a float would have rounded them)."""
    v = node.value
    if isinstance(v, bool) or not isinstance(v, (int, float, complex)):
        raise InputError(f"answer: {ast.unparse(node)} is not a number")
    if isinstance(v, complex):
        raise InputError(f"answer: {ast.unparse(node)} is complex; answers here are real numbers")
    if isinstance(v, int):
        if v.bit_length() > MAX_DIGITS * 10 // 3:
            raise too_large(f"a number with more than {MAX_DIGITS} digits", "digits", MAX_DIGITS, None)
        return ("n", Fraction(v))
    seg = ast.get_source_segment(text, node) or ""
    m = _DECIMAL.match(seg.strip())
    if not m or not (m.group("int") or m.group("frac")):
        raise InputError(f"answer: could not read the number {seg!r}")
    whole, frac = (m.group("int") or "").replace("_", ""), (m.group("frac") or "").replace("_", "")
    exp = m.group("exp").replace("_", "") if m.group("exp") else "0"
    if len(exp) > 6:
        raise too_large(f"the number {seg} has an exponent of {len(exp)} digits", "digits", MAX_DIGITS, None)
    shift = int(exp) - len(frac)
    digits = (whole + frac).lstrip("0") or "0"
    if len(digits) + max(shift, 0) > MAX_DIGITS or -shift > MAX_DIGITS:
        raise too_large(f"a number with more than {MAX_DIGITS} digits", "digits", MAX_DIGITS, None)
    return ("n", Fraction(int(digits)) * Fraction(10) ** shift)


class _Reader:
    """Typed text into a tree (:mod:`.tree`): whitelisted syntax only, exponents and repetitions evaluated exactly."""

    def __init__(self, text: str, names: dict):
        self.text, self.names, self.values = text, names, {}

    def __call__(self, node):
        if isinstance(node, ast.Constant):
            return _literal(node, self.text)
        if isinstance(node, ast.Name):
            return self._name(node.id)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            v = self._scalar(node.operand, "a sign")
            if isinstance(node.op, ast.UAdd):
                return v
            return ("n", -v[1]) if v[0] == "n" else ("*", (_MINUS, v))
        if isinstance(node, ast.BinOp):
            return self._binary(node)
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in _CALLS:
            name = node.func.id
            if len(node.args) != 1 or node.keywords or isinstance(node.args[0], ast.Starred):
                raise InputError(f"answer: {name} takes one argument: {ast.unparse(node)!r}")
            arg = self._scalar(node.args[0], name)
            return ("^", arg, _HALF) if name == "sqrt" else ("f", name, arg)
        if isinstance(node, (ast.List, ast.Tuple, ast.Set)):
            if any(isinstance(e, ast.Starred) for e in node.elts):
                raise InputError(f"answer: {ast.unparse(node)!r} is not a formula graspsym reads")
            kind = {ast.List: "list", ast.Tuple: "tuple", ast.Set: "set"}[type(node)]
            return ("[]", kind, tuple(self(e) for e in node.elts))
        if isinstance(node, ast.Call):
            what = ast.unparse(node.func)
            raise InputError(f"answer: {what!r} is not a function graspsym reads (sqrt, sin, cos, tan, asin, "
                             "acos, atan)")
        raise InputError(f"answer: {ast.unparse(node)!r} is not a formula graspsym reads (numbers, + - * / **, "
                         "pi, names, sqrt/sin/cos/tan/asin/acos/atan, lists)")

    def _name(self, name: str):
        if name in ("pi", "π"):
            return ("pi",)
        if name in self.names:
            return ("s", self.names[name])
        if name in _RESERVED:
            kind = "a function: write it with its argument, sqrt(2)" if name in FUNCTIONS or name == "sqrt" \
                else "not a name graspsym reads (e, I, ∞, exp and log are not part of these answers)"
            raise InputError(f"answer: {name!r} is {kind}")
        if name.startswith("_"):
            raise InputError(f"answer: {name!r} is not a name graspsym reads")
        return ("s", sp.Symbol(name, real=True))

    def _scalar(self, node, where: str):
        v = self(node)
        if v[0] == "[]":
            raise InputError(f"answer: a list where a number was expected ({where}: {ast.unparse(node)!r})")
        return v

    def _binary(self, node):
        op = type(node.op)
        if op is ast.BitXor:
            raise InputError(f"answer: ^ is not a power here: write ** ({ast.unparse(node).replace('^', '**')!r})")
        if op not in (ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow):
            raise InputError(f"answer: {ast.unparse(node)!r} is not a formula graspsym reads (numbers, + - * / **, "
                             "pi, names, sqrt/sin/cos/tan/asin/acos/atan, lists)")
        if op is ast.Pow:
            return self._power(node, self(node.left), self(node.right))
        # a chain a + b - c + ... (or a * b / c ...) is read along its spine without recursing down it
        spine, family = [node], _FAMILY[op]
        while isinstance(spine[-1].left, ast.BinOp) and _FAMILY.get(type(spine[-1].left.op)) == family:
            spine.append(spine[-1].left)
        acc = self(spine[-1].left)
        for n in reversed(spine):
            acc = self._combine(n, acc, self(n.right))
        return acc

    def _combine(self, node, a, b):
        """``a op b`` for one link of a chain, sums and products kept flat (n-ary, as SymPy's)."""
        op = type(node.op)
        if a[0] == "[]" or b[0] == "[]":
            return self._lists(node, op, a, b)
        if op is ast.Sub:
            b = ("n", -b[1]) if b[0] == "n" else ("*", (_MINUS, b))
        elif op is ast.Div:
            if exact_value(b, self.values) == 0:
                raise InputError(f"answer: {ast.unparse(node)!r} divides by zero")
            b = ("^", b, Fraction(-1))
        family = _FAMILY[op]
        return (family, (a[1] if a[0] == family else (a,)) + (b,))

    def _power(self, node, a, b):
        if a[0] == "[]" or b[0] == "[]":
            return self._lists(node, ast.Pow, a, b)
        e = exact_value(b, self.values)
        shown = ast.unparse(node.right)
        if e is None or e.denominator > 2:
            raise InputError(f"answer: the exponent {shown} is not an integer or half")
        if abs(e) > MAX_EXPONENT and exact_value(a, self.values) is None:  # a number's power: its digits bound it
            raise too_large(f"the exponent {shown} is more than {MAX_EXPONENT}", "exponent", MAX_EXPONENT, None)
        if e < 0 and exact_value(a, self.values) == 0:
            raise InputError(f"answer: {ast.unparse(node)!r} divides by zero")
        return ("^", a, e)

    def _lists(self, node, op, a, b):
        """``list + list`` joins, ``list * n`` repeats (its size checked first); nothing else takes a list."""
        if op is ast.Add and a[0] == b[0] == "[]" and a[1] == b[1] and a[1] != "set":
            return ("[]", a[1], a[2] + b[2])
        if op is ast.Mult and (a[0] == "[]") != (b[0] == "[]"):
            seq, n = (a, b) if a[0] == "[]" else (b, a)
            k = exact_value(n, self.values)
            if k is None or k.denominator != 1 or k < 0:
                raise InputError(f"answer: a list can only be repeated a whole number of times: {ast.unparse(node)!r}")
            if seq[1] == "set":
                raise InputError(f"answer: a set cannot be repeated: {ast.unparse(node)!r}")
            needed = _entries(seq) * int(k)
            if needed > MAX_ENTRIES:
                raise too_large(f"{shown_count(needed)} entries (at most {MAX_ENTRIES})", "entries", MAX_ENTRIES, needed)
            return ("[]", seq[1], seq[2] * int(k))
        raise InputError(f"answer: {ast.unparse(node)!r} mixes a list with arithmetic; compute each entry")


def _entries(v) -> int:
    """Scalar entries of a tree of lists (at most MAX_ENTRIES are ever built)."""
    return sum(_entries(x) for x in v[2]) if v[0] == "[]" else 1


def _read_text(text: str, names: dict):
    if not isinstance(text, str):
        raise InputError(f"answer: expected text, got {type(text).__name__}")
    if len(text) > MAX_CHARS:
        raise too_large(f"{len(text)} characters (at most {MAX_CHARS})", "characters", MAX_CHARS, len(text))
    src = text.strip()
    try:
        tree = ast.parse(src, mode="eval")
    except SyntaxError as exc:
        raise InputError(f"answer: could not read {text!r} as a formula ({exc.msg})") from None
    except (ValueError, RecursionError, MemoryError, OverflowError):
        raise InputError(f"answer: could not read {text!r} as a formula") from None
    nodes, deepest, stack = 0, 0, [(tree.body, 1)]
    while stack and nodes <= MAX_NODES:           # sizes before any recursion: parts, and depth
        node, depth = stack.pop()                 # (a chain a + b + c is one level, as it is read)
        nodes, deepest = nodes + 1, max(deepest, depth)
        for c in ast.iter_child_nodes(node):
            if isinstance(c, ast.expr):
                chain = isinstance(node, ast.BinOp) and c is node.left and isinstance(c, ast.BinOp) \
                    and _FAMILY.get(type(c.op), 0) == _FAMILY.get(type(node.op))
                stack.append((c, depth if chain else depth + 1))
    if nodes > MAX_NODES:
        raise too_large(f"more than {MAX_NODES} parts (write it with fewer terms)", "parts", MAX_NODES, None)
    if deepest > MAX_DEPTH:
        raise too_large(f"nested more than {MAX_DEPTH} deep", "depth", MAX_DEPTH, deepest)
    return _Reader(src, names)(tree.body)


def parse_answer(text: str, symbols=()) -> object:
    """A typed answer as SymPy objects, by a whitelist parser (nothing is evaluated as Python).

    Allowed: integers and decimals (read exactly: ``0.1`` is 1/10), ``+ - * / **``,
    parentheses, ``pi``, names (those of ``symbols`` are those symbols, any other a new real
    symbol), ``sqrt sin cos tan asin acos atan`` of one argument, and lists, tuples or sets
    of these (``[0]*3`` repeats).  Exponents are integers or halves of at most 64.  The size
    of the answer is bounded before it is built (:mod:`.size`): past a budget it raises
    :class:`graspsym.errors.BudgetExceeded`; text it does not read raises
    :class:`graspsym.errors.InputError` (both ValueErrors).

    >>> q = sp.Symbol("q")
    >>> parse_answer("[0, pi/2, sin(q)**2, 0.25]", [q])
    [0, pi/2, sin(q)**2, 1/4]
    >>> parse_answer("[0]*10**9")
    Traceback (most recent call last):
    ...
    graspsym.errors.BudgetExceeded: answer: 1000000000 entries (at most 400)
    """
    tree = _read_text(text, {str(s): s for s in symbols})
    values = {}
    estimate_all(tree, values)
    return build(tree, {})


def read_answer(answer, names: dict):
    """The answer as SymPy objects, its size checked first: strings parsed (never evaluated),
    containers entry by entry."""
    if isinstance(answer, str):
        tree = _read_text(answer, names)
        values = {}
        estimate_all(tree, values)
        return build(tree, {})
    if isinstance(answer, (bytes, bytearray)):
        raise InputError("answer: bytes are not an answer")
    if isinstance(answer, (list, tuple, set, frozenset, sp.FiniteSet, sp.Tuple)):
        if len(answer) > MAX_ENTRIES:
            raise too_large(f"{shown_count(len(answer))} entries (at most {MAX_ENTRIES})", "entries", MAX_ENTRIES,
                            len(answer))
        kind = frozenset if isinstance(answer, frozenset) else set if isinstance(answer, (set, sp.FiniteSet)) \
            else tuple if isinstance(answer, (tuple, sp.Tuple)) else list
        return kind(read_answer(a, names) for a in answer)
    if isinstance(answer, sp.MatrixBase) or hasattr(answer, "shape"):
        size = math.prod(getattr(answer, "shape", ()) or (0,))
        if size > MAX_ENTRIES:
            raise too_large(f"{shown_count(size)} entries (at most {MAX_ENTRIES})", "entries", MAX_ENTRIES, size)
        M = matrix_of(answer, "answer")
        return M.applyfunc(lambda x: read_answer(x, names)) if M.shape != (0, 0) else M
    tree = from_sympy(answer, [MAX_NODES * 10])
    if any(x[0] == "float" for x in nodes_of(tree)):
        raise InputError(f"answer: {answer} is a floating-point number (inexact); type it as text, "
                         f"'{answer}', or exactly, sp.Rational(...)")
    estimate_all(tree, {})
    value = sp.sympify(answer, strict=True)
    # a symbol is the expected answer's symbol of its name, whatever its assumptions (sp.Symbol("mu") for
    # the exercise's positive μ), as for an answer typed as text
    same = {x: names[x.name] for x in value.free_symbols if isinstance(x, sp.Symbol) and x.name in names}
    return value.xreplace({x: y for x, y in same.items() if x != y}) if same else value
