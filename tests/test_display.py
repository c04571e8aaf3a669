"""Objects typeset themselves (SymPy printing protocol) and print readable summaries."""
import sympy as sp

from graspsym import Contact, grubler, models


def test_grubler_latex_and_text_show_the_formula():
    g = grubler(7, ["R"] * 6)
    assert sp.latex(g) == r"F \geq 6(7 - 6 - 1) + 6(1) = 6"
    assert str(g) == "F ≥ 6(7 − 6 − 1) + 6(1) = 6"
    assert g._repr_latex_().startswith("$")
    neg = grubler(4, ["R", "R"] + ["HF"] * 4, planar=True)
    assert sp.latex(neg) == r"F \geq 3(4 - 6 - 1) + 2(1) + 4(1) = -3\;\Rightarrow\; F = 0 \text{ (negative count)}"


def test_grasp_shows_contacts_and_block_labelled_matrices():
    g = models.palm_two_fingers(4, "PwoF")
    text = str(g)
    assert "PwoF contact at [-1, 1], n = [1, 0], on finger 1, link 1" in text
    assert "G (columns by contact: PwoF×1 | PwoF×1 | PwoF×1 | PwoF×1)" in text
    assert "J (rows v_n,1, v_n,2, v_n,3, v_n,4)" in text
    tex = sp.latex(g)
    assert r"\begin{array}{c|c|c|c}" in tex and r"G = " in tex and r"J = " in tex
    assert r"\hline" in tex


def test_contact_and_mechanism_display():
    c = Contact((1, 0), (-1, 0), "HF", on=(0, 2), name="tip")
    assert str(c) == "tip: HF contact at [1, 0], n = [-1, 0], on finger 0, link 2"
    assert "HF on finger 0, link 2" in sp.latex(c)
    m = models.four_bar()
    assert "Planar mechanism four-bar: 4 bodies (ground included), 4 joints" in str(m)
    assert "F ≥ 3(4 − 4 − 1) + 4(1) = 1" in str(m)


def test_long_symbolic_bases_are_summarised_in_latex():
    from graspsym import analyze, models
    a = analyze(models.fingers_on_sphere(3, "SF", symbolic=True))
    text = sp.latex(a)
    assert len(text) < 3000 and r"\texttt{.N\_G.basis}" in text
    assert len(a.N_G.basis) == 6                       # the basis itself is all there
