"""The payload's target: ``hit(tag)`` leaves a marker file and the graspsym stack that read the string.

The probe passes its private directory in ``GRASPSYM_PROBE_DIR``; stacks are relative to the repository.
"""
import json
import os
import traceback

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def hit(tag):
    where = os.environ["GRASPSYM_PROBE_DIR"]
    frames = [f"{os.path.relpath(f.filename, ROOT)}:{f.lineno} {f.name}"
              for f in traceback.extract_stack() if f"{os.sep}graspsym{os.sep}" in f.filename]
    with open(os.path.join(where, f"hit_{tag}.json"), "w") as fh:
        json.dump(frames, fh)
    return 0
