"""The lecture builder's pieces that need no TeX: notebook preparation, log reading, PDF checks."""
from pathlib import Path

import nbformat

from graspsym import lectures

ROOT = Path(__file__).resolve().parent.parent


def test_prepare_drops_setup_cell_and_promotes_headings():
    nb = nbformat.read(ROOT / "notebooks" / "03_contact_models.ipynb", as_version=4)
    out = lectures._prepare(nb, strip_title=True)
    assert not any("setup" in c.metadata.get("tags", []) for c in out.cells)
    first_md = next(c for c in out.cells if c.cell_type == "markdown")
    assert not first_md.source.startswith("# 3")
    assert any(c.source.startswith("# The relative contact twist") for c in out.cells if c.cell_type == "markdown")
    assert nb.cells[0].metadata["tags"] == ["setup"]          # the original is untouched


def test_latex_errors_are_reduced_to_their_lines():
    log = "noise\n" * 50 + "./x.tex:12: Undefined control sequence.\n! Undefined control sequence.\nl.12 \\foo\n\nmore\n" \
          + "Missing character: There is no ω in font lmroman10!\n"
    errs = lectures._latex_errors(log)
    assert errs[0].startswith("! Undefined") and "l.12 \\foo" in errs and any("Missing character" in e for e in errs)


def test_check_pdf_reports_a_missing_file(tmp_path):
    assert lectures.check_pdf(tmp_path / "none.pdf") == [f"{tmp_path / 'none.pdf'}: missing"]


def test_every_notebook_has_key_results_listed():
    names = {p.stem for p in (ROOT / "notebooks").glob("[0-9]*.ipynb")}
    assert names == set(lectures.KEY_RESULTS)
