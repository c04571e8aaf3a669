"""Re-execute the lecture notebooks in place, so that their stored outputs are what graspsym now computes.

    .venv/bin/python tools/run_notebooks.py [NAME.ipynb ...]      (or: make notebooks)

Deterministic: a fixed hash seed and SOURCE_DATE_EPOCH (figure metadata), no
timing metadata in the cells, so a re-run without a change in the library
leaves the files byte-identical (nbval then compares the outputs in CI).
"""
import os
import pathlib
import sys
import time

os.environ["PYTHONHASHSEED"] = "0"
os.environ["SOURCE_DATE_EPOCH"] = "0"
os.environ.pop("MPLBACKEND", None)

import nbformat  # noqa: E402
from nbclient import NotebookClient  # noqa: E402

root = pathlib.Path(__file__).resolve().parent.parent / "notebooks"
for name in sys.argv[1:] or sorted(p.name for p in root.glob("[0-9]*.ipynb")):
    nb = nbformat.read(root / name, as_version=4)
    t = time.time()
    NotebookClient(nb, timeout=900, kernel_name="python3", record_timing=False,
                   resources={"metadata": {"path": str(root)}}).execute()
    for cell in nb.cells:
        cell.metadata.pop("execution", None)
    nbformat.write(nb, root / name)
    print(f"{name}: {time.time() - t:.1f} s", flush=True)
