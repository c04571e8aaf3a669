"""How long the lecture notebooks take to execute (a classroom wants a few seconds each).

    python benchmarks/notebooks.py
"""
import os
import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient

os.environ.setdefault("PYTHONHASHSEED", "0")
os.environ.pop("MPLBACKEND", None)


def main():
    root = Path(__file__).resolve().parent.parent / "notebooks"
    total = 0.0
    for path in sorted(root.glob("[0-9]*.ipynb")):
        nb = nbformat.read(path, as_version=4)
        t = time.perf_counter()
        NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(root)}}).execute()
        dt = time.perf_counter() - t
        total += dt
        print(f"{path.name:<40} {dt:6.1f} s  ({sum(c.cell_type == 'code' for c in nb.cells)} code cells)", flush=True)
    print(f"{'all notebooks':<40} {total:6.1f} s")


if __name__ == "__main__":
    sys.exit(main())
