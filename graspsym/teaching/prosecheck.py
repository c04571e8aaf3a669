"""Code in a sheet's prose: what of a Markdown text or a LaTeX output is prose, and the code-like words in it.

:func:`code_words` names software (:data:`SOFTWARE_NAMES`), snake_case names, ``name=``, calls and inline
code spans that are Python names; :data:`ALLOWED_CODE_WORDS` are the exceptions (a data file's names).
:func:`graspsym.teaching.pagecheck.check_code_in_prose` runs it over a built sheet's notebook and figures.
"""
from __future__ import annotations

import re

__all__ = ["SOFTWARE_NAMES", "ALLOWED_CODE_WORDS", "code_words", "prose_of_markdown", "text_of_latex",
           "software_in"]

#: software named in prose: the sheets speak about the mechanics, the code cells about the software
SOFTWARE_NAMES = ("graspsym", "SymPy", "NumPy", "SciPy", "matplotlib", "Clarabel", "HiGHS", "Pinocchio",
                  "python-flint", "Jupyter", "ROS")
#: code-like words a sheet may print in its prose: names a data file gives (a URDF's links and joints)
ALLOWED_CODE_WORDS = (re.compile(r"^(link|joint)_[\d.]+(_tip)?$"),)
_SOFTWARE = re.compile(r"(?<![\w-])(%s)(?![\w-])" % "|".join(re.escape(n) for n in SOFTWARE_NAMES), re.I)
#: (pattern, what) for code in prose, the first that matches a word names it
_CODE_WORDS = [
    (re.compile(r"(?<![\w.])[A-Za-z][A-Za-z0-9]*\.[A-Za-z_]\w*\("), "a method call"),
    (re.compile(r"(?<![\w.])[A-Za-z_]\w*\(\)"), "a call"),
    (re.compile(r"(?<![\w.])[A-Za-z_][A-Za-z0-9_]+=(?!=)"), "a keyword argument"),
    (re.compile(r"(?<![\w\\])[A-Za-z][A-Za-z0-9]*(?:_[A-Za-z0-9.]*[A-Za-z0-9])+(?![\w])"), "a snake_case name"),
]
#: an inline code span in Markdown that is a Python name (`theta`, `r_o`, `g.show`): code, not prose
_CODE_SPAN = re.compile(r"`([^`\n]+)`")
_PY_NAME = re.compile(r"^[A-Za-z_][\w.]*(\(.*\))?(=.*)?$")


def prose_of_markdown(text: str, answers: bool) -> str:
    """What of a Markdown text is prose: mathematics, fenced code, links' targets and (``answers`` False)
    the worked solutions' boxes left out; an inline code span that is a Python name is kept marked."""
    if not answers:
        text = re.sub(r"\\gsAnswerBegin.*?\\gsAnswerEnd", " ", text, flags=re.S)
    text = re.sub(r"```.*?```", " ", text, flags=re.S)
    text = re.sub(r"\$\$.*?\$\$", " ", text, flags=re.S)
    text = re.sub(r"(?<!\\)\$.*?(?<!\\)\$", " ", text, flags=re.S)
    text = re.sub(r"\]\([^)]*\)|<https?://[^>]*>|https?://\S+", " ", text)
    text = re.sub(r"\\begin\{[^}]*\}|\\end\{[^}]*\}|\\(gsAnswerBegin|gsAnswerEnd)\b", " ", text)
    return _CODE_SPAN.sub(lambda m: " `%s` " % m.group(1) if _PY_NAME.match(m.group(1).strip()) else " %s "
                          % m.group(1), text)


def text_of_latex(latex: str) -> str:
    """The words of a LaTeX output: the contents of its ``\\text{…}`` (``\\texttt``, ``\\textrm`` …) and
    what stands outside its mathematics (a check's verdict, ``$\\cdot$ The margin …``), unescaped."""
    out = []
    for m in re.finditer(r"\\text(tt|rm|it|bf)?\{", latex):
        depth, k = 1, m.end()
        while k < len(latex) and depth:
            depth += {"{": 1, "}": -1}.get(latex[k], 0) if latex[k - 1] != "\\" else 0
            k += 1
        out.append(latex[m.end():k - 1])
    outside = re.sub(r"\$\$.*?\$\$|(?<!\\)\$.*?(?<!\\)\$", " ", latex, flags=re.S)
    outside = re.sub(r"\\begin\{(\w+\*?)\}.*?\\end\{\1\}", " ", outside, flags=re.S)
    return re.sub(r"\\([_&%#$])", r"\1", " ".join(out + [outside]))


def _unwrapped(word: str) -> str:
    """A word without the punctuation around it, its own brackets kept: "(analyze()," is "analyze()"."""
    word = word.strip(",;:!?.\"'*_[]")
    while word.startswith("(") and word.count("(") > word.count(")"):
        word = word[1:].strip(",;:!?.\"'*_[]")
    while word.endswith(")") and word.count(")") > word.count("("):
        word = word[:-1].strip(",;:!?.\"'*_[]")
    return word


def code_words(text: str) -> list:
    """``[(what, word)]``: the code in a prose text — software named, snake_case names, ``name=``,
    calls, and inline code spans that are Python names (the allowed words apart).

    >>> code_words("graspsym reads it (`exact_pi=False` keeps the decimals); the tip link_3.0_tip")
    [('software named', 'graspsym'), ('code in backticks', 'exact_pi=False')]
    >>> code_words("the normal force f_n, the rule of lecture 3 (Rimon and Burdick), d(θ) = 0")
    [('a snake_case name', 'f_n')]
    """
    out = [("software named", m.group(1)) for m in _SOFTWARE.finditer(text)]
    spans = [m.group(1).strip() for m in _CODE_SPAN.finditer(text)]
    out += [("code in backticks", s) for s in spans if _PY_NAME.match(s)]
    rest = _CODE_SPAN.sub(" ", text)
    for word in rest.split():
        word = _unwrapped(word)
        if not word or any(a.match(word) for a in ALLOWED_CODE_WORDS):
            continue
        what = next((w for pattern, w in _CODE_WORDS if pattern.search(word)), None)
        if what:
            out.append((what, word))
    return out


def software_in(text: str) -> list:
    """The software names in ``text`` (a figure's characters, say)."""
    return [m.group(1) for m in _SOFTWARE.finditer(text)]

