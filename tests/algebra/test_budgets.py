"""Budgets are checked before the work: inputs that used to hang, run for minutes or abort the process are
answered or refused within seconds (probed in a subprocess with a time limit), naming the budget."""
import json
import subprocess
import sys
import textwrap

import pytest

from graspsym.errors import BudgetExceeded

#: each probe's answer or refusal must come within this many CPU seconds (the slowest, three fully symbolic
#: 6R fingers analysed, takes about two and a half)
PROBE_SECONDS = 10

_PROBES = textwrap.dedent('''
    import json, sys, time
    import sympy as sp
    from graspsym import Contact, Finger, Grasp, Hand
    from graspsym.algebra import is_zero, nullspace, rank
    from graspsym.algebra.constants import cos_table
    from graspsym.grasping.analysis import analyze

    P30, Q30 = 10**30 + 57, 3 * 10**30 + 91              # a 61-digit semiprime P30·Q30
    x = sp.Symbol("x", real=True)

    def dh_grasp():
        """Three 6R fingers, every DH parameter a symbol: FLINT used to abort ("Unable to allocate memory"), then
        the product budget refused it; the rows turned back into the pivot joints' frames answer it."""
        fingers, contacts = [], []
        for k in range(3):
            f = Finger([sp.symbols(f"th{k}{j} d{k}{j} a{k}{j} al{k}{j}", real=True) for j in range(6)])
            fingers.append(f)
            contacts.append(Contact(f.tip(), (1, 0, 0), "HF", finger=k + 1, link=6))
        return analyze(Grasp(Hand(fingers), contacts, p=(0, 0, 0))).dim

    probes = {
        "cos(pi/1000003)": lambda: is_zero(sp.cos(sp.pi / 1000003)),
        "the table of cos(2πk/4036)": lambda: cos_table(4036),
        "a root of 2 + cos(pi/1000003)": lambda: is_zero(sp.sqrt(sp.cos(sp.pi / 1000003) + 2)),
        "sin(q)**2000": lambda: is_zero(sp.sin(x) ** 2000),
        "rank with pi/1009": lambda: rank(sp.Matrix([[sp.sin(sp.pi / 1009) * x, 1], [1, x]])),
        "semiprime radicand": lambda: is_zero(sp.sqrt(P30 * Q30) ** 3 - P30 * Q30 * sp.sqrt(P30 * Q30)),
        "semiprime radicand in a rank": lambda: rank(sp.Matrix([[sp.sqrt(P30 * Q30), sp.sqrt(P30)],
                                                                [P30 * sp.sqrt(Q30), 1]])),
        "square part of a 61-digit radicand": lambda: is_zero(sp.sqrt(P30**2 * Q30) - P30 * sp.sqrt(Q30)),
        "fully symbolic 6R DH fingers": dh_grasp,
        "sin of a sum of 40 angles": lambda: is_zero(sp.sin(sum(sp.symbols("y1:41")))),
        "a sum of 8 terms to the 60th": lambda: is_zero(sum(sp.symbols("z1:9")) ** 60),
        "finger turned by 100 rad": lambda: Finger.planar([1, 1], sp.symbols("q1 q2", real=True), base_angle=100).n,
    }
    out = {}
    for name, probe in probes.items():
        start = time.process_time()        # CPU seconds: a machine shared by other jobs stretches the wall clock
        try:
            answer = repr(probe())
        except Exception as exc:
            answer = [type(exc).__name__, [c.__name__ for c in type(exc).__mro__], str(exc),
                      getattr(exc, "what", None), getattr(exc, "limit", None), getattr(exc, "needed", None)]
        out[name] = (time.process_time() - start, answer)
    json.dump(out, sys.stdout)
''')


@pytest.fixture(scope="module")
def probed():
    """Every probe run once, in one fresh process (a hang there fails these tests instead of the suite)."""
    done = subprocess.run([sys.executable, "-c", _PROBES], capture_output=True, text=True,
                          timeout=PROBE_SECONDS * 4 + 20)
    assert done.returncode == 0, done.stderr[-2000:]
    return json.loads(done.stdout)


@pytest.mark.parametrize("name, answer", [
    ("semiprime radicand", "True"), ("semiprime radicand in a rank", "2"),
    ("square part of a 61-digit radicand", "True"), ("finger turned by 100 rad", "2"),
    # 18 joints, three hard fingers at independent points: rank J = 9, rank G = 6, so N(A) = 24 − 9
    ("fully symbolic 6R DH fingers", "{'N(A)': 15, 'N(J)': 9, 'N(G^T)': 0, 'N(G)': 3, 'N(J^T)': 0}"),
])
def test_what_is_decidable_is_decided_within_seconds(probed, name, answer):
    seconds, got = probed[name]
    assert got == answer and seconds < PROBE_SECONDS


@pytest.mark.parametrize("name, what, knob", [
    ("cos(pi/1000003)", "cyclotomic degree", "constants.MAX_CYCLOTOMIC_DEGREE"),
    ("the table of cos(2πk/4036)", "cyclotomic degree", "constants.MAX_CYCLOTOMIC_DEGREE"),
    ("a root of 2 + cos(pi/1000003)", "algebraic degree", "constants.MAX_ALGEBRAIC_DEGREE"),
    ("sin(q)**2000", "power", "convert.MAX_POWER"),
    ("rank with pi/1009", "cyclotomic degree", "constants.MAX_CYCLOTOMIC_DEGREE"),
    ("sin of a sum of 40 angles", "product terms", "products.MAX_PRODUCT_TERMS"),
    ("a sum of 8 terms to the 60th", "product terms", "products.MAX_PRODUCT_TERMS"),
])
def test_what_is_past_a_budget_is_refused_within_seconds_naming_it(probed, name, what, knob):
    seconds, (cls, mro, message, got_what, limit, needed) = probed[name]
    assert seconds < PROBE_SECONDS
    assert "BudgetExceeded" in mro and got_what == what and needed > limit
    assert f"set graspsym.algebra.{knob} higher" in message


def test_a_product_past_its_budget_is_refused_before_it_is_formed(monkeypatch):
    """The budget is read when the product is about to be formed (a knob: the module constant)."""
    from graspsym import models
    from graspsym.algebra import nullspace, products
    from graspsym.grasping.analysis import world_constraints
    Aw, blocks = world_constraints(models.fingers_on_sphere(3, "HF", True, joints=3))
    monkeypatch.setattr(products, "MAX_PRODUCT_TERMS", 12)        # (its minors, reduced as they are formed, stay at 18)
    with pytest.raises(BudgetExceeded, match="MAX_PRODUCT_TERMS = 12") as info:
        nullspace(Aw, blocks=blocks)
    assert info.value.what == "product terms" and info.value.limit == 12 and info.value.needed > 12
    monkeypatch.setattr(products, "MAX_PRODUCT_TERMS", 10**6)
    assert nullspace(Aw, blocks=blocks).nullity == Aw.cols - nullspace(Aw).rank
