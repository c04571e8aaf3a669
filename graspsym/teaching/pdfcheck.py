"""Checks of a built lecture PDF as a document: its pages, key results, fonts and LaTeX log.

:func:`check_pdf` (used by :func:`graspsym.teaching.pagecheck.check_result` for every sheet): the page
count in range, the lecture's :data:`KEY_RESULTS` in its text (pdftotext), every font embedded
(pdffonts), and a clean log beside it: no LaTeX error, no line wider than the page by more than
:data:`OVERFULL_PT`, no label defined twice, no section level skipped, no Markdown left unconverted.
"""
from __future__ import annotations

import re
import subprocess
from pathlib import Path

__all__ = ["check_pdf", "KEY_RESULTS", "OVERFULL_PT"]

#: a line may stick out of the page by at most this much (LaTeX "Overfull \hbox")
OVERFULL_PT = 3.0
#: Text each lecture PDF must contain (checked with pdftotext): the lecture's key results.
KEY_RESULTS = {
    "01_degrees_of_freedom": ["Grübler", "12 dof", "11 constraints", "1 dof"],
    "02_puma_and_singularities": ["Puma 560", "6(7", "6(6", "= 6", "= 0", "Bennett"],
    "03_contact_models": ["point without friction", "hard finger", "soft finger", "makes no sense in the plane"],
    "04_grasp_modelling": ["Physical interpretation", "transmitted to the object by the hand", "All contacts together"],
    "05_grasp_examples": ["basketball", "= 1", "= −3", "no equilibrium"],
    "06_three_finger_grasp": ["graspable", "hyperstatic", "indeterminate"],
    "07_statics": ["equilibrium", "internal forces", "friction cone", "squeeze"],
    "08_closure": ["form closure", "force closure", "escape", "least μ", "closure is lost"],
    "09_quality_and_compliance": ["isotropy", "Ferrari", "stiffness", "synergy"],
    "10_real_hands": ["product of exponentials", "Allegro", "URDF", "catalogue", "singular"],
    "11_second_order_closure": ["relative curvature form", "immobilised at second order", "curved path",
                                "inscribed disk", "fingertip"],
    "12_optimal_contact_forces": ["least squeeze", "largest margin", "basketball", "three-finger hand",
                                  "joint torques"],
}


def check_pdf(pdf, expected=(), min_pages: int = 2, max_pages: int = 80) -> list:
    """Problems found in a built PDF (empty list: fine).

    Checks: it exists; its page count is within [min_pages, max_pages]; its text
    (pdftotext) contains each of ``expected`` and no unconverted markup; every font is embedded (pdffonts);
    the LaTeX log next to its build has no errors, no missing characters, no line
    wider than the page by more than OVERFULL_PT and no label defined twice; the
    LaTeX source uses no section level before its parent.
    """
    pdf = Path(pdf)
    if not pdf.exists():
        return [f"{pdf}: missing"]
    problems = []
    pages = _pages(pdf)
    if not min_pages <= pages <= max_pages:
        problems.append(f"{pdf.name}: {pages} pages, expected {min_pages}..{max_pages}")
    text = subprocess.run(["pdftotext", str(pdf), "-"], stdout=subprocess.PIPE, text=True).stdout
    flat = re.sub(r"\s+", " ", text)
    for phrase in expected:
        if phrase not in flat:
            problems.append(f"{pdf.name}: text lacks {phrase!r}")
    fonts = subprocess.run(["pdffonts", str(pdf)], stdout=subprocess.PIPE, text=True).stdout.splitlines()[2:]
    for line in fonts:
        cols = line.split()
        # columns: name type [encoding...] emb sub uni object ID; 'emb' is the 5th from the end
        if len(cols) >= 7 and cols[-5] != "yes":
            problems.append(f"{pdf.name}: font not embedded: {cols[0]}")
    log = pdf.parent / "build" / pdf.stem / f"{pdf.stem}.log"
    if log.exists():
        text = log.read_text(encoding="utf-8", errors="replace")
        problems += [f"{pdf.name}: {e}" for e in _latex_errors(text) + _layout_problems(text)]
        tex = log.with_suffix(".tex")
        if tex.exists():
            source = tex.read_text(encoding="utf-8")
            problems += [f"{pdf.name}: {e}" for e in _heading_problems(source) + _markup_problems(source)]
    else:
        problems.append(f"{pdf.name}: no build log at {log}")
    return problems


# -- the exercises of a lecture: how many, in pairs, none answered on the student's sheet ----------

def _pages(pdf: Path) -> int:
    info = subprocess.run(["pdfinfo", str(pdf)], stdout=subprocess.PIPE, text=True).stdout
    m = re.search(r"^Pages:\s+(\d+)", info, flags=re.M)
    return int(m.group(1)) if m else 0


def _latex_errors(log: str, limit: int = 12) -> list:
    lines = log.splitlines()
    out = []
    for i, line in enumerate(lines):
        if line.startswith("!") or re.match(r"^\S*\.tex:\d+: ", line):
            out += lines[i: i + 3]
        elif "Missing character" in line:
            out.append(line)
        if len(out) >= limit:
            break
    return out


def _layout_problems(log: str) -> list:
    """Lines wider than the page (by more than OVERFULL_PT) and labels defined twice, from a LaTeX log."""
    out = []
    for m in re.finditer(r"Overfull \\hbox \(([0-9.]+)pt too wide\)(.*)", log):
        if float(m.group(1)) > OVERFULL_PT:
            out.append(f"a line {float(m.group(1)):.0f}pt wider than the page{m.group(2).strip() and ' (' + m.group(2).strip() + ')'}")
    for m in re.finditer(r"Label `([^']*)' multiply defined", log):
        out.append(f"the label {m.group(1)!r} is defined more than once")
    return out


def _heading_problems(tex: str) -> list:
    """Section levels used before their parent (LaTeX would number them 0.1) or starred beside numbered ones."""
    out, seen = [], set()
    levels = {"section": 1, "subsection": 2, "subsubsection": 3}
    kinds = re.findall(r"\\(section|subsection|subsubsection)(\*?)\{([^}]*)\}", tex)
    for name, star, title in kinds:
        depth = levels[name]
        if depth > 1 and depth - 1 not in seen:
            out.append(f"the heading {title!r} is a {name} before any {'sub' * (depth - 2)}section (it would be numbered 0.x)")
        seen.add(depth)
    if {s for _, s, _ in kinds} == {"", "*"}:
        out.append("numbered and unnumbered headings are mixed")
    return out


_LEFT_MARKUP = {"\\{\\#": "a heading attribute {#…}", "**": "Markdown bold **…**", "\\$\\$": "a display-math $$",
                "\\textbackslash{}": "a LaTeX command (backslash printed)"}


def _markup_problems(tex: str) -> list:
    """Markup printed literally: searched in the LaTeX source outside code listings (Verbatim)."""
    prose = re.sub(r"\\begin\{Verbatim\}.*?\\end\{Verbatim\}", "", tex, flags=re.S)
    out = []
    for mark, what in _LEFT_MARKUP.items():
        k = prose.find(mark)
        if k >= 0:
            excerpt = re.sub(r"\s+", " ", prose[max(0, k - 30):k + 30]).strip()
            out.append(f"{what} printed as text: …{excerpt}…")
    return out


