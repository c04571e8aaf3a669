"""Instructions, not seconds: graspsym's analysis of one case at two commits, counted by valgrind, side by side.

    python benchmarks/instructions.py [--base REV] [--cases CASE ...] [--json FILE]

On this VM one case's wall clock differs up to 2-3x between fresh processes (the machine's speed
drifts on a scale of seconds; ``run.py`` prints its gauge), so a 10 % change is invisible in a
timing.  The count of instructions executed is steadier: valgrind's cachegrind counts them for the
same analysis the other benchmarks time (``world_constraints`` + ``nullspace(blocks=...)``),
less the same process that only builds the grasp (Python, SymPy and the model).  Even with
``PYTHONHASHSEED=0`` addresses differ between processes, and what is ordered or remembered by ``id``
with them: the same code read 103-135 million instructions for "spatial 3x3R HF" and 584-696 for
"fingers:3:HF:8" in separate runs (2026-12-21), so a difference of under 10-15 % needs reruns.
The base commit is checked out in a temporary git worktree; the working tree is the new side.
Both run at once (two processes: one each), roughly 40x slower than natively (a minute or two a case).

A case is a name from ``run.py`` (``"spatial 3x3R SF"``) or ``fingers:N:MODEL:JOINTS`` for
``models.fingers_on_sphere(N, MODEL, True, joints=JOINTS)`` (``fingers:20:HF:3``).  Fewer
instructions is not the same as less time (a cache miss costs more than an add), but the two moved
together in every change measured here; this is a measurement, nothing is asserted.
"""
from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CASES = ["spatial 3x3R HF", "spatial 3x3R SF, lengths symbolic", "spatial 5x4R SF, cos 2pi/5", "fingers:3:HF:8",
         "fingers:20:HF:3"]

_CHILD = """
import sys
sys.path.insert(0, sys.argv[1] + "/benchmarks")
import run as RUN
from graspsym import models
from graspsym.analysis import world_constraints
from graspsym.algebra import nullspace
name = sys.argv[2]
if name.startswith("fingers:"):
    _, n, m, j = name.split(":")
    g = models.fingers_on_sphere(int(n), m, True, joints=int(j))
else:
    g = RUN.build(name)
if sys.argv[3] == "1":
    Aw, blocks = world_constraints(g)
    nullspace(Aw, blocks=blocks)
"""


def _count(tree: Path, case: str, analyse: bool) -> int:
    """Instructions valgrind counts for building the case (and analysing it, with ``analyse``) in ``tree``."""
    env = dict(os.environ, PYTHONPATH=str(tree), PYTHONHASHSEED="0", MPLBACKEND="Agg")
    out = subprocess.run(["valgrind", "--tool=cachegrind", "--cache-sim=no", "--cachegrind-out-file=/dev/null",
                          sys.executable, "-c", _CHILD, str(tree), case, "1" if analyse else "0"],
                         capture_output=True, text=True, env=env, cwd=tempfile.gettempdir())
    hit = re.search(r"I\s+refs:\s+([\d,]+)", out.stderr)
    if out.returncode or not hit:
        raise RuntimeError(f"{case} in {tree}: valgrind failed\n{out.stderr[-2000:]}")
    return int(hit.group(1).replace(",", ""))


def analysis_instructions(tree: Path, case: str) -> int:
    """Instructions of the analysis alone: the process that analyses, less the one that only builds."""
    return _count(tree, case, True) - _count(tree, case, False)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--base", default="HEAD", help="the commit to compare the working tree with (default HEAD)")
    ap.add_argument("--cases", nargs="*", default=CASES)
    ap.add_argument("--json", default=None, help="write the counts to this file")
    args = ap.parse_args(argv)
    if shutil.which("valgrind") is None:
        sys.exit("instructions.py: valgrind is not installed (Debian: apt-get install valgrind)")
    base = subprocess.run(["git", "rev-parse", "--short", args.base], cwd=ROOT, capture_output=True, text=True,
                          check=True).stdout.strip()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        old = Path(tmp) / "base"
        subprocess.run(["git", "worktree", "add", "--detach", str(old), base], cwd=ROOT, check=True,
                       capture_output=True)
        try:
            print(f"{'case':<36} {'base ' + base:>14} {'working tree':>13} {'new/base':>9}   (millions of instructions)")
            for case in args.cases:
                with ThreadPoolExecutor(2) as pool:
                    a, b = pool.map(lambda tree: analysis_instructions(tree, case), [old, ROOT])
                rows.append({"case": case, "base": base, "base_instructions": a, "new_instructions": b})
                print(f"{case:<36} {a / 1e6:>14.0f} {b / 1e6:>13.0f} {b / a:>9.3f}", flush=True)
        finally:
            subprocess.run(["git", "worktree", "remove", "--force", str(old)], cwd=ROOT, capture_output=True)
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1) + "\n")


if __name__ == "__main__":
    main()
