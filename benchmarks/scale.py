"""How the exact nullspace scales: joints per finger and fingers per hand, side by side in one run.

    python benchmarks/scale.py [--json FILE] [--cap SECONDS] [--ours-cap SECONDS] [--joints 2 3 ...] [--fingers 2 5 ...]

Every case is ``models.fingers_on_sphere`` with every joint angle symbolic (three fingers of 2R…8R, HF and SF;
then 2…20 fingers of 3R, HF), solved in a fresh process per route:
  flint  — graspsym: ``world_constraints`` + ``nullspace(blocks=…)`` (verified), FLINT arithmetic on
  plain  — the same with FLINT switched off (``flintring.disabled()``): the pure-SymPy path
  ring   — the best plain-SymPy route: ``DomainMatrix.from_Matrix(A, composite=True)``, its fraction-free
           ``nullspace()`` (no trigonometric reduction: its kernel is not proven for the circle relations)
  naive  — ``A.nullspace()`` of SymPy
"flint s" is the fastest of ``--repeats`` fresh processes (default 3; one timing varies 1.5-2x on this
machine), every other route one run; "cpu s" the least CPU time of those processes for the same analysis
(wall clock less what the VM gave to others). "show s" is the time to then build the shown basis (SymPy expressions, factored) — paid only when the basis
is read (the nullspace defers it; capped by --show-cap); "x/joint" the growth of the flint time per added joint; "MB" the peak
resident memory of the flint process (Python, SymPy and graspsym loaded: about 150 MB of it).
Routes past their cap print "> cap".  Every clock starts with no cyclic-GC collection owed (``run.start_clock``).
Nothing here is asserted: this is a measurement.
"""
from __future__ import annotations

import argparse
import contextlib
import json
import resource
import time

import multiprocessing as mp
import queue

from run import fastest, run, say_machine, start_clock, timed_nullspace     # benchmarks/run.py: one case in a fresh process (time cap); the fastest of several


def run_two(target, case, cap, show_cap):
    """Like ``run``, for a target that reports twice: the analysis (within cap), then its shown forms."""
    q = mp.Queue()
    p = mp.Process(target=target, args=(case, q))
    p.start()
    try:
        first = q.get(timeout=cap)
    except queue.Empty:
        first = None
    if first is not None:
        try:
            first.update(q.get(timeout=show_cap))
        except queue.Empty:
            first["show_seconds"] = None
    p.kill()
    p.join()
    return first


def _grasp(case):
    from graspsym import models
    fingers, joints, model = case
    return models.fingers_on_sphere(fingers, model, True, joints=joints)


def _ours(case, out, flint=True):
    from graspsym.algebra import flintring
    g = _grasp(case)
    with flintring.disabled() if not flint else contextlib.nullcontext():
        _, ns, seconds, cpu = timed_nullspace(g)
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
        out.put({"seconds": seconds, "cpu_seconds": cpu, "peak_mb": peak, "nullity": ns.nullity,
                 "A": list(g.A.shape), "flint": flintring.enabled()})
        t = start_clock()
        ns.basis
        out.put({"show_seconds": time.perf_counter() - t})     # a second message: the shown forms


def _ours_seconds(case, out):
    """graspsym's analysis alone, timed in a fresh process: the repeats of ``_ours``."""
    _, _, seconds, cpu = timed_nullspace(_grasp(case))
    out.put({"seconds": seconds, "cpu_seconds": cpu})


def _plain(case, out):
    _ours(case, out, flint=False)


def _ring(case, out):
    from sympy.polys.matrices import DomainMatrix
    g = _grasp(case)
    t = start_clock()
    dM = DomainMatrix.from_Matrix(g.A, composite=True)
    ns = dM.nullspace()                     # fraction-free over a ring domain
    out.put({"seconds": time.perf_counter() - t, "nullity": ns.shape[0]})


def _naive(case, out):
    g = _grasp(case)
    t = start_clock()
    ns = g.A.nullspace()
    out.put({"seconds": time.perf_counter() - t, "nullity": len(ns)})


def _show(res, cap):
    if not res:
        return "-"
    return f"{res['show_seconds']:.2f}" if res.get("show_seconds") is not None else f"> {cap:.0f}"


def _cell(res, cap):
    return f"{res['seconds']:.2f}" if res and "error" not in res else f"> {cap:.0f}"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json")
    ap.add_argument("--cap", type=float, default=30, help="seconds for each plain-SymPy route")
    ap.add_argument("--ours-cap", type=float, default=120, help="seconds for graspsym's analysis")
    ap.add_argument("--show-cap", type=float, default=120, help="seconds for building the shown basis")
    ap.add_argument("--joints", type=int, nargs="*", default=[2, 3, 4, 5, 6, 7, 8])
    ap.add_argument("--fingers", type=int, nargs="*", default=[2, 5, 10, 20])
    ap.add_argument("--skip-sympy", action="store_true", help="only graspsym's two paths")
    ap.add_argument("--repeats", type=int, default=3,
                    help="fresh processes timing graspsym's analysis (flint); the fastest is reported (default 3)")
    opts = ap.parse_args(argv)
    cases = [(3, j, m) for m in ("HF", "SF") for j in opts.joints] + [(n, 3, "HF") for n in opts.fingers]
    rows, prev = [], {}
    speed = [say_machine("before the run")]
    print(f"{'case':14s} {'A':>7s} {'flint s':>8s} {'cpu s':>6s} {'show s':>7s} {'x/joint':>7s} {'MB':>5s} {'plain s':>8s} "
          f"{'ring s':>7s} {'naive s':>8s}  plain/flint  ring/flint")
    for case in cases:
        fingers, joints, model = case
        flint = fastest(run_two(_ours, case, opts.ours_cap, opts.show_cap), _ours_seconds, case, opts.ours_cap,
                        opts.repeats, also=("cpu_seconds",))
        plain = run_two(_plain, case, opts.ours_cap, 0.001)
        ring = None if opts.skip_sympy else run(_ring, case, opts.cap)
        naive = None if opts.skip_sympy else run(_naive, case, opts.cap)
        ok = flint and "error" not in flint
        key = (fingers, model)
        growth = (flint["seconds"] / prev[key]) if ok and key in prev and joints == prev.get((key, "j"), 0) + 1 else None
        if ok:
            prev[key], prev[(key, "j")] = flint["seconds"], joints
        ratio = lambda other, cap: ((f"{other['seconds'] / flint['seconds']:.1f}x" if other and "error" not in other
                                     else f"> {cap / flint['seconds']:.0f}x") if ok else "-")
        label = f"{fingers}x{joints}R {model}"
        print(f"{label:14s} {'x'.join(map(str, flint['A'])) if ok else '-':>7s} {_cell(flint, opts.ours_cap):>8s} "
              f"{flint['cpu_seconds'] if ok else 0:6.2f} {_show(flint, opts.show_cap):>7s} {f'{growth:.2f}' if growth else '':>7s} "
              f"{flint['peak_mb'] if ok else 0:5.0f} {_cell(plain, opts.ours_cap):>8s} "
              f"{'-' if opts.skip_sympy else _cell(ring, opts.cap):>7s} {'-' if opts.skip_sympy else _cell(naive, opts.cap):>8s}"
              f"  {ratio(plain, opts.ours_cap):>11s}  {'-' if opts.skip_sympy else ratio(ring, opts.cap):>10s}",
              flush=True)
        rows.append({"case": label, "fingers": fingers, "joints": joints, "model": model, "flint": flint,
                     "plain": plain, "ring": ring, "naive": naive, "growth_per_joint": growth,
                     "cap": opts.cap, "ours_cap": opts.ours_cap})
    speed.append(say_machine("after the run"))
    if opts.json:
        with open(opts.json, "w") as fh:
            json.dump({"date": time.strftime("%Y-%m-%d"), "machine_ms": speed, "rows": rows}, fh,
                      indent=1, default=str)


if __name__ == "__main__":
    main()
