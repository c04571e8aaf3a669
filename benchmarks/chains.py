"""General chains (issue 35): twisted DH chains, random and fully symbolic DH tables, a real hand, dense
trigonometric matrices and a planar friction threshold, side by side with plain SymPy in one run.

    python benchmarks/chains.py [--json FILE] [--cap SECONDS] [--ours-cap SECONDS] [--repeats N] [--only NAME ...]

Each case runs in fresh processes (own clock, own peak memory):
  analyse — graspsym's ``analyze(grasp)`` (every subspace, verified); for a bare matrix ``nullspace(M)``;
            for a friction case ``friction_threshold(grasp)``
  show    — then the shown basis of N(A) (``.basis``: SymPy expressions, factored), in the same process
  ring    — the best plain-SymPy route: ``DomainMatrix.from_Matrix(A, composite=True).nullspace()``
            (fraction-free, no trigonometric reduction: its kernel is not proven for the circle relations);
            for a friction case a bisection on SciPy's ``linprog`` (floats, 40 steps)
Every basis graspsym shows is checked at 40 digits at a random point: ‖A·N‖ / (‖A‖‖N‖) < 1e-30, N of full
column rank, and its nullity equal to that of A's SVD there (mpmath); "ok" says so.  "analyse s" and
"show s" are each the fastest of ``--repeats`` fresh processes (this machine's speed varies 1.5-2x); the
ring route runs once; "cpu" is the least CPU time of those processes (what a loaded machine's wall clock
hides).  "x/joint": growth of analyse / show CPU time per added joint within a sweep.
Nothing here is asserted: this is a measurement.
"""
from __future__ import annotations

import argparse
import json
import random
import resource
import sys
import time
from pathlib import Path

import sympy as sp

from run import run, say_machine, start_clock     # benchmarks/run.py: one case in a fresh process (time cap)
from scale import run_two                          # benchmarks/scale.py: the same for a target that reports twice

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from tests.algebra.digits import value_at  # noqa: E402  (the 40-digit evaluator the kernel tests use)

R = sp.Rational
#: DH twists with rational cosines (the random tables' α): ±π/2, ±π/3, ±2π/3, acos(±3/5), acos(4/5)
TWISTS = [sp.pi / 2, -sp.pi / 2, sp.pi / 3, -sp.pi / 3, 2 * sp.pi / 3, sp.acos(R(3, 5)), sp.acos(R(-3, 5)),
          sp.acos(R(4, 5))]
_BASES = [(1, 0), (R(-3, 5), R(4, 5)), (R(-3, 5), R(-4, 5))]


def chain_grasp(joints, model="HF", table="twisted", fingers=3, seed=0):
    """Fingers at 120°-ish round a sphere, each a DH chain of ``joints`` revolute joints, every angle symbolic.
    table: "twisted" (α alternating ±π/2, d = 1/10, a = 1/2), "random" (α from TWISTS, d and a from
    {0, 1/10, 1/2, 1}, seeded) or "symbolic" (all four parameters of every joint symbols)."""
    from graspsym import Contact, Finger, Grasp, Hand
    from graspsym.kinematics.spatial import transform
    rng = random.Random(seed)
    hand, contacts = [], []
    for k, (cb, sb) in enumerate(_BASES[:fingers]):
        base = transform(sp.Matrix([[-cb, sb, 0], [-sb, -cb, 0], [0, 0, 1]]), (2 * cb, 2 * sb, 0))
        th = sp.symbols(f"t{k}_1:{joints + 1}", real=True)
        if table == "symbolic":
            rows = [(th[j], *sp.symbols(f"d{k}{j} a{k}{j} al{k}{j}", real=True)) for j in range(joints)]
        elif table == "random":
            lengths = [0, R(1, 10), R(1, 2), 1]
            rows = [(th[j], rng.choice(lengths), rng.choice(lengths[1:]), rng.choice(TWISTS)) for j in range(joints)]
        else:
            rows = [(th[j], R(1, 10), R(1, 2), sp.pi / 2 * (-1) ** j) for j in range(joints)]
        f = Finger(rows, base=base)
        hand.append(f)
        contacts.append(Contact(f.tip(), (-cb, -sb, 0), model, finger=k + 1, link=joints))
    return Grasp(Hand(hand), contacts, p=(0, 0, 1))


def dense_matrix(rows, cols, angles=4, seed=1):
    """A dense matrix whose entries are a·cos q_i + b·sin q_j + c (small random integers, random angles)."""
    rng = random.Random(seed)
    q = sp.symbols(f"q1:{angles + 1}", real=True)
    pick = lambda: rng.choice(q)
    return sp.Matrix(rows, cols, lambda i, j: rng.randint(-3, 3) * sp.cos(pick()) + rng.randint(-3, 3) * sp.sin(pick())
                     + rng.randint(-2, 2))


def dense_jacobian(rows, cols, angles=7, rank=None, product=False, seed=1):
    """A dense matrix as a dense Jacobian's: entries a·cos q_i cos q_j + b·sin(q_i + q_k) + c·sin q_m + d (random
    small integers, random angles of ``angles``), harder than :func:`dense_matrix`'s.  ``rank`` < rows makes it
    rank-deficient: the last ``rows − rank`` rows are combinations of the first with trigonometric coefficients
    (row_k = cos q_1 · row_0 + row_1 − 2 sin q_2 · row_2, a dependency among a few rows), or with ``product`` the
    matrix is B·C (B rows × rank, C rank × cols: a dependency among all rows)."""
    rng = random.Random(seed)
    q = sp.symbols(f"q1:{angles + 1}", real=True)

    def entry():
        i, j, k, m = (rng.randrange(angles) for _ in range(4))
        return (rng.choice([-3, -2, -1, 1, 2, 3]) * sp.cos(q[i]) * sp.cos(q[j]) + rng.randint(-3, 3) * sp.sin(q[i] + q[k])
                + rng.randint(-2, 2) * sp.sin(q[m]) + rng.randint(-2, 2))
    if rank is None:
        return sp.Matrix(rows, cols, lambda i, j: entry())
    if product:
        B = sp.Matrix(rows, rank, lambda i, j: entry() if i == j or rng.random() < 0.5 else rng.randint(-2, 2))
        return (B * sp.Matrix(rank, cols, lambda i, j: entry())).applyfunc(sp.expand)
    A = sp.Matrix(rank, cols, lambda i, j: entry())
    extra = [(sp.cos(q[(k + 0) % angles]) * A.row(k % rank) + A.row((k + 1) % rank)
              - 2 * sp.sin(q[(k + 1) % angles]) * A.row((k + 2) % rank)).applyfunc(sp.expand) for k in range(rows - rank)]
    return sp.Matrix.vstack(A, *extra)


def redundant_jacobian(rows, independent, combined, seed=4):
    """:func:`dense_jacobian` (rows × independent) with ``combined`` more columns: column 2 again (two parallel
    joint axes), then cos q_1 · column 0 + column 1 (a joint whose axis the first two span)."""
    A = dense_jacobian(rows, independent, seed=seed)
    q1 = sp.Symbol("q1", real=True)
    extra = [A.col(2), (sp.cos(q1) * A.col(0) + A.col(1)).applyfunc(sp.expand)][:combined]
    return A.row_join(sp.Matrix.hstack(*extra))


def disk_grasp(points):
    from graspsym import Contact, Grasp, Hand
    return Grasp(Hand([]), [Contact(p, [-x for x in p], "HF") for p in points], p=(0, 0))


def _barrett():
    from hands import grasp            # benchmarks/hands.py: the catalogue hand at its posture, on a sphere
    return grasp("barrett_hand", "cylinder", "HF")


def _circle(m, first=None):
    from graspsym.grasping.cones import circle_points
    return disk_grasp(circle_points(m)[:first or m])


CASES = {f"twisted 3x{j}R HF": (lambda j=j: chain_grasp(j), "twisted HF", j) for j in (4, 5, 6, 7)}
CASES["twisted 3x5R SF"] = (lambda: chain_grasp(5, "SF"), "twisted SF", 5)
CASES.update({f"random DH 3x{j}R HF": (lambda j=j: chain_grasp(j, table="random", seed=j), "random HF", j)
              for j in (4, 5, 6, 7)})
CASES["BarrettHand HF"] = (_barrett, None, None)
CASES["symbolic DH 1x6R HF"] = (lambda: chain_grasp(6, table="symbolic", fingers=1), None, None)
CASES["symbolic DH 3x6R HF"] = (lambda: chain_grasp(6, table="symbolic"), None, None)
CASES.update({f"dense {r}x{c}": (lambda r=r, c=c: dense_matrix(r, c), None, None) for r, c in ((4, 5), (5, 6), (6, 7))})
CASES.update({f"dense J {r}x{c}": (lambda r=r, c=c: dense_jacobian(r, c), None, None) for r, c in ((4, 5), (5, 6), (6, 7))})
CASES["dense J 6x7 rank 5"] = (lambda: dense_jacobian(6, 7, rank=5), None, None)
CASES["dense J 6x7 rank 4"] = (lambda: dense_jacobian(6, 7, rank=4), None, None)
CASES["dense J 4x5 = BC rank 3"] = (lambda: dense_jacobian(4, 5, rank=3, product=True), None, None)
CASES["dense J 6x7 = BC rank 5"] = (lambda: dense_jacobian(6, 7, rank=5, product=True), None, None)
CASES["dense J 6x7 parallel axes"] = (lambda: redundant_jacobian(6, 6, 1), None, None)
CASES["dense J 6x7 two combined"] = (lambda: redundant_jacobian(6, 5, 2), None, None)
CASES["friction 8 on a disk"] = (lambda: _circle(8), None, None)
CASES["friction 12 on a disk"] = (lambda: _circle(12), None, None)
CASES["friction 12 in an arc"] = (lambda: _circle(48, 12), None, None)


def _point(symbols, seed=7):
    rng = random.Random(seed)
    return {s: sp.Float(rng.uniform(-1.5, 1.5), 50) for s in symbols}


def check(A, basis, nullity) -> bool:
    """The shown basis at 40 digits at a random point: A·N ≈ 0, N of full column rank, nullity as A's SVD."""
    import mpmath
    with mpmath.workdps(40):
        syms = sorted(A.free_symbols.union(*[v.free_symbols for v in basis]), key=str)
        memo = {s: mpmath.mpf(str(v)) for s, v in _point(syms).items()}
        num = lambda M: mpmath.matrix([[value_at(e, memo) for e in M.row(i)] for i in range(M.rows)])
        An = num(A)
        s_A = mpmath.svd_r(An, compute_uv=False)
        tol = mpmath.mpf(10) ** -30 * max(s_A)
        svd_nullity = A.cols - sum(1 for x in s_A if x > tol)
        if not basis:
            return svd_nullity == 0 == nullity
        Nn = num(sp.Matrix.hstack(*basis))
        s_N = mpmath.svd_r(Nn, compute_uv=False)
        resid = mpmath.mnorm(An * Nn, "f") / (mpmath.mnorm(An, "f") * mpmath.mnorm(Nn, "f"))
        return bool(resid < mpmath.mpf(10) ** -30 and min(s_N) > mpmath.mpf(10) ** -20 * max(s_N)
                    and svd_nullity == nullity == len(basis))


def _peak():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def _ours(name, out, verify=True):
    from graspsym.errors import NotDecidable
    t, c = start_clock(), time.process_time()
    try:
        _measure(name, out, verify)
    except NotDecidable as exc:        # a budget's refusal (checked before the work): its time is the answer's
        out.put({"refused": f"{type(exc).__name__}: {str(exc)[:160]}", "seconds": time.perf_counter() - t,
                 "cpu": time.process_time() - c, "show_seconds": 0.0, "show_cpu": 0.0, "peak_mb": _peak()})
        out.put({})


def _measure(name, out, verify):
    from graspsym import analyze
    from graspsym.algebra import nullspace
    from graspsym.grasping.friction import friction_threshold
    made = CASES[name][0]()
    t, c = start_clock(), time.process_time()
    if name.startswith("friction"):
        ft = friction_threshold(made)
        seconds, cpu = time.perf_counter() - t, time.process_time() - c
        g = ft.grasp
        ok = all(e == 0 for e in g.G * ft.internal) and all(ft.internal[k] > 0 for k in range(0, g.G.cols, 2))
        out.put({"seconds": seconds, "cpu": cpu, "show_seconds": 0.0, "show_cpu": 0.0, "peak_mb": _peak(),
                 "mu": str(ft.mu)})
        out.put({"ok": bool(ok)})
        return
    if isinstance(made, sp.MatrixBase):
        A, ns = made, nullspace(made)
    else:
        A, ns = made.A, analyze(made).N_A
    seconds, cpu = time.perf_counter() - t, time.process_time() - c
    t, c = start_clock(), time.process_time()
    basis = ns.basis
    show, show_cpu = time.perf_counter() - t, time.process_time() - c
    out.put({"seconds": seconds, "cpu": cpu, "show_seconds": show, "show_cpu": show_cpu, "peak_mb": _peak(),
             "nullity": ns.nullity, "A": list(A.shape)})
    # a second message, past the timing: the size and the 40-digit check (capped by --check-cap)
    out.put({"ops": int(sum(sp.count_ops(v) for v in basis)), "ok": check(A, basis, ns.nullity)} if verify else {})


def _ours_again(name, out):
    _ours(name, out, verify=False)


def _ring(name, out):
    made = CASES[name][0]()
    if name.startswith("friction"):
        sys.path.insert(0, "tests/grasping")
        from test_planar_threshold import _numeric_threshold       # the tests' independent bisection on linprog
        t = start_clock()
        mu = _numeric_threshold(made)
        out.put({"seconds": time.perf_counter() - t, "mu": mu})
        return
    from sympy.polys.matrices import DomainMatrix
    A = made if isinstance(made, sp.MatrixBase) else made.A
    t = start_clock()
    ns = DomainMatrix.from_Matrix(A, composite=True).nullspace()
    out.put({"seconds": time.perf_counter() - t, "nullity": ns.shape[0]})


def _s(res, key, cap):
    return f"{res[key]:.2f}" if res and res.get(key) is not None else f"> {cap:.0f}"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json")
    ap.add_argument("--cap", type=float, default=20, help="seconds for the plain-SymPy route")
    ap.add_argument("--ours-cap", type=float, default=60, help="seconds for graspsym's analysis and showing")
    ap.add_argument("--check-cap", type=float, default=300, help="seconds for the 40-digit check of a basis")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--only", nargs="*")
    ap.add_argument("--skip-sympy", action="store_true")
    opts = ap.parse_args(argv)
    speed = [say_machine("before the run")]
    print(f"{'case':24s} {'A':>6s} {'analyse s':>9s} {'cpu':>5s} {'show s':>7s} {'cpu':>5s} {'x/joint':>9s} {'MB':>5s} {'ok':>3s} "
          f"{'ring s':>7s}  ring/ours")
    rows, prev = [], {}
    for name in opts.only or CASES:
        _, sweep, joints = CASES[name]
        ours = run_two(_ours, name, opts.ours_cap, opts.check_cap)
        if ours and "error" not in ours:
            again = [r for r in (run(_ours_again, name, opts.ours_cap) for _ in range(opts.repeats - 1))
                     if r and "error" not in r]
            for key in ("seconds", "show_seconds", "cpu", "show_cpu"):
                ours[key + "_all"] = [r[key] for r in [ours] + again]
                ours[key] = min(ours[key + "_all"])
        ok = bool(ours and "error" not in ours)
        if ok and "refused" in ours:
            print(f"  {name}: refused after {ours['seconds']:.2f} s: {ours['refused']}")
        ring = None if opts.skip_sympy else run(_ring, name, opts.cap)
        growth = ""
        if ok and sweep in prev and prev[sweep][0] == joints - 1:
            growth = f"{ours['cpu'] / prev[sweep][1]:.2f}/{ours['show_cpu'] / max(prev[sweep][2], 1e-9):.2f}"
        if ok and sweep:
            prev[sweep] = (joints, ours["cpu"], ours["show_cpu"])
        total = ours["seconds"] + ours["show_seconds"] if ok else None
        ratio = "-" if not ok or opts.skip_sympy else (
            f"{ring['seconds'] / total:.1f}x" if ring and "error" not in ring else f"> {opts.cap / total:.0f}x")
        shape = "x".join(map(str, ours["A"])) if ok and "A" in ours else "-"
        print(f"{name:24s} {shape:>6s} {_s(ours if ok else None, 'seconds', opts.ours_cap):>9s} "
              f"{_s(ours if ok else None, 'cpu', opts.ours_cap):>5s} {_s(ours if ok else None, 'show_seconds', opts.ours_cap):>7s} "
              f"{_s(ours if ok else None, 'show_cpu', opts.ours_cap):>5s} {growth:>9s} "
              f"{ours['peak_mb'] if ok else 0:5.0f} {('ref' if 'refused' in ours else 'yes' if ours.get('ok') else 'NO') if ok else '-':>3s} "
              f"{'-' if opts.skip_sympy else _s(ring if ring and 'error' not in ring else None, 'seconds', opts.cap):>7s}"
              f"  {ratio}", flush=True)
        rows.append({"case": name, "ours": ours, "ring": ring, "growth": growth})
    speed.append(say_machine("after the run"))
    if opts.json:
        with open(opts.json, "w") as fh:
            json.dump({"date": time.strftime("%Y-%m-%d"), "machine_ms": speed, "rows": rows}, fh, indent=1, default=str)


if __name__ == "__main__":
    main()
