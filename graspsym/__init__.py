"""graspsym — symbolic kinematics of grasping, after Prattichizzo & Trinkle.

Modules, one concept each:

* :mod:`graspsym.spatial`   — rotations, S(·), transforms, P_i, R̄_i, L
* :mod:`graspsym.contacts`  — PwoF/HF/SF as selection matrices H_i, ``Contact``
* :mod:`graspsym.dof`       — Grübler–Kutzbach counts
* :mod:`graspsym.mechanism` — bodies and joints with geometry, instantaneous mobility
* :mod:`graspsym.hands`     — fingers (DH or planar chains) and hands
* :mod:`graspsym.grasp`     — G̃, J̃, H, G, J and [J −G^T]
* :mod:`graspsym.exact`, :mod:`graspsym.linalg` — exact zero tests, rank, nullspace
* :mod:`graspsym.analysis`  — physical reading: motions, internal forces, classes, singularities
* :mod:`graspsym.models`    — the lecture's systems, ready made
"""
from .contacts import HF, SF, Contact, ContactModel, PwoF
from .dof import GrublerCount, JointKind, grubler
from .grasp import Grasp
from .hands import Finger, Hand, dh_transform
from .linalg import nullspace, numeric_rank, rank
from .mechanism import Mechanism

__all__ = ["Contact", "ContactModel", "PwoF", "HF", "SF", "grubler", "GrublerCount", "JointKind",
           "Mechanism", "Finger", "Hand", "dh_transform", "Grasp", "rank", "nullspace", "numeric_rank"]
__version__ = "0.1.0"
from .analysis import analyze  # noqa: E402

__all__.append("analyze")
from . import exact, models, spatial  # noqa: E402,F401


def __getattr__(name):
    """Import the matplotlib-based ``plotting`` (and ``numeric``) module on first use."""
    if name in ("plotting", "numeric", "exercises"):
        import importlib
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module 'graspsym' has no attribute {name!r}")
