"""What the side-by-side benchmarks share: the best wall time of a few runs, and the printed and JSON report.

Run as scripts (``python benchmarks/closure.py``), so this directory is on ``sys.path``.
"""
from __future__ import annotations

import json
import math
import time


def fastest(f, repeat: int = 1):
    """``(f(), seconds)``: the result of the last call and the least wall time of ``repeat`` calls."""
    best, out = math.inf, None
    for _ in range(max(1, repeat)):
        t = time.perf_counter()
        out = f()
        best = min(best, time.perf_counter() - t)
    return out, best


def report(out: dict, json_path=None, fmt: str = ".4f") -> None:
    """Print ``{part: [row dict, ...]}`` part by part (floats as ``fmt``) and write it to ``json_path`` if given."""
    for part, rows in out.items():
        print(f"\n{part}")
        for r in rows:
            print("  " + ", ".join(f"{k}: {v:{fmt}}" if isinstance(v, float) else f"{k}: {v}" for k, v in r.items()))
    if json_path:
        with open(json_path, "w") as fh:
            json.dump(out, fh, indent=1, default=str)
