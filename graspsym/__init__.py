"""graspsym — symbolic kinematics of grasping, after Prattichizzo & Trinkle.

The package, bottom up; each layer imports only from those above it in this list (conventions in
``CONVENTIONS.md``):

* :mod:`graspsym.errors`     — the exception family (each also a ValueError, TypeError, ...)
* :mod:`graspsym.algebra`    — the exact engine: trigonometric ring, proven rank and nullspace, exact LPs
* :mod:`graspsym.numeric`    — floating point: numeric rank, closed forms compiled and evaluated
* :mod:`graspsym.printing`   — matrices typeset readable and fitted to the page, tables
* :mod:`graspsym.kinematics` — frames, contact models (H_i), joints, Grübler counts, mechanisms, mobility
* :mod:`graspsym.hands`      — fingers and hands, URDF files, the catalogue of research hands
* :mod:`graspsym.grasping`   — G̃, J̃, G, J; analysis and classes, statics, closure, quality, compliance
* :mod:`graspsym.teaching`   — the lecture's systems, figures, sliders, exercises, PDF handouts, the CLI

The names a user needs are here at the top (``from graspsym import Grasp, analyze``), and every
module keeps its short name as well: ``graspsym.models``, ``graspsym.quality``, ``graspsym.urdf`` are
:mod:`graspsym.teaching.models`, :mod:`graspsym.grasping.quality`, :mod:`graspsym.hands.urdf`.
"""
from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys

#: every module by its short name (``graspsym.quality``) and where it lives
MODULES = {
    "codegen": "numeric.codegen", "typeset": "printing.typeset", "display": "printing.display",
    "spatial": "kinematics.spatial", "contacts": "kinematics.contacts", "joints": "kinematics.joints",
    "curvature": "kinematics.curvature", "second_order": "grasping.second_order",
    "immobilisation": "grasping.immobilisation",
    "dof": "kinematics.dof", "mechanism": "kinematics.mechanism", "linkage": "kinematics.linkage",
    "mobility": "kinematics.mobility", "urdf": "hands.urdf", "catalogue": "hands.catalogue",
    "grasp": "grasping.grasp", "shapes": "grasping.shapes", "analysis": "grasping.analysis",
    "cones": "grasping.cones", "statics": "grasping.statics", "closure": "grasping.closure",
    "quality": "grasping.quality", "compliance": "grasping.compliance", "models": "teaching.models",
    "plotting": "teaching.plotting", "interactive": "teaching.interactive",
    "exercise_book": "teaching.exercise_book", "exercises": "teaching.exercises",
    "lectures": "teaching.lectures", "notebook": "teaching.notebook", "cli": "teaching.cli",
}


class _ShortNames(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """``import graspsym.quality`` imports :mod:`graspsym.grasping.quality` (the same module object)."""

    @staticmethod
    def _real(fullname: str) -> str | None:
        """``graspsym.plotting.grasps`` → ``graspsym.teaching.plotting.grasps`` (None: not a short name)."""
        head, _, rest = fullname.partition(".")
        short, _, below = rest.partition(".")
        if head != __name__ or short not in MODULES:
            return None
        return f"{__name__}.{MODULES[short]}" + (f".{below}" if below else "")

    def find_spec(self, fullname, path=None, target=None):
        return importlib.util.spec_from_loader(fullname, self) if self._real(fullname) else None

    def create_module(self, spec):
        module = importlib.import_module(self._real(spec.name))
        spec.loader_state = module.__spec__          # its own spec, which the import system overwrites next
        return module

    def exec_module(self, module):
        module.__spec__ = module.__spec__.loader_state        # give the module its own spec back


if not any(isinstance(f, _ShortNames) for f in sys.meta_path):
    sys.meta_path.insert(0, _ShortNames())     # before the path finders: a submodule of a short name too

from . import algebra, errors, numeric  # noqa: E402
from .errors import Undecided  # noqa: E402
from .algebra import Nullspace, is_zero, nullspace, rank, readable, reduce_trig  # noqa: E402
from .grasping import analysis, closure, compliance, cones, grasp, quality, shapes, statics  # noqa: E402
from .grasping.analysis import GraspAnalysis, MotionKind, analyze  # noqa: E402
from .grasping.closure import form_closure, force_closure, frictional_form_closure  # noqa: E402
from .grasping.cones import FrictionCone  # noqa: E402
from .grasping.friction import friction_bounds, friction_threshold, squeeze_to_hold  # noqa: E402
from .grasping.hand_closure import internal_forces  # noqa: E402
from .grasping.grasp import Grasp  # noqa: E402
from .grasping import immobilisation, second_order  # noqa: E402
from .grasping.design_range import ImmobilityRange, immobility_range  # noqa: E402
from .grasping.immobilisation import Immobilisation, Immobility, immobility  # noqa: E402
from .grasping.second_order import MotionVerdict, SecondOrderMotion, second_order_motion  # noqa: E402
from .grasping.statics import equilibrium, joint_torques, least_squeeze  # noqa: E402
from .grasping.optimal_forces import optimal_forces  # noqa: E402
from .hands import catalogue, urdf  # noqa: E402
from .hands.fingers import Finger, dh_transform  # noqa: E402
from .hands.hand import Hand  # noqa: E402
from .hands.urdf import load_urdf  # noqa: E402
from .hands.mjcf import load_mjcf  # noqa: E402
from .kinematics import contacts, curvature, dof, joints, linkage, mechanism, mobility, spatial  # noqa: E402
from .kinematics.curvature import Surface  # noqa: E402
from .kinematics.contacts import CC, HF, SF, Contact, ContactModel, PwoF  # noqa: E402
from .kinematics.dof import GrublerCount, grubler  # noqa: E402
from .kinematics.joints import JointKind  # noqa: E402
from .kinematics.mechanism import Mechanism  # noqa: E402
from .kinematics.mobility import MobilityAnalysis, SecondOrder, mobility_analysis, singular_set  # noqa: E402
from .numeric import codegen, numeric_rank  # noqa: E402
from .printing import display, typeset  # noqa: E402
from .printing.display import show  # noqa: E402
from .printing.tables import table  # noqa: E402
from .teaching import models  # noqa: E402

__all__ = [
    "Contact", "ContactModel", "PwoF", "HF", "SF", "CC", "grubler", "GrublerCount", "JointKind",
    "Mechanism", "Finger", "Hand", "dh_transform", "Grasp",
    "rank", "nullspace", "Nullspace", "is_zero", "reduce_trig", "readable", "numeric_rank", "show", "table",
    "analyze", "GraspAnalysis", "MotionKind", "mobility_analysis", "MobilityAnalysis", "singular_set", "SecondOrder",
    "FrictionCone", "equilibrium", "joint_torques", "least_squeeze", "form_closure", "frictional_form_closure",
    "force_closure",
    "internal_forces", "friction_threshold", "friction_bounds", "squeeze_to_hold", "Undecided", "load_urdf",
    "load_mjcf", "optimal_forces",
    "algebra", "compliance", "display", "errors", "quality", "spatial", "models", "numeric",
    "Surface", "immobility", "Immobility", "Immobilisation", "immobility_range", "ImmobilityRange",
    "second_order_motion", "SecondOrderMotion", "MotionVerdict", "curvature", "second_order", "immobilisation",
]
__version__ = "0.1.0"

#: imported on first use: matplotlib (plotting, interactive), nbconvert (lectures)
_LAZY = ("plotting", "interactive", "exercise_book", "exercises", "lectures", "notebook", "cli")


def __getattr__(name):
    """``graspsym.plotting`` and the other teaching modules that need matplotlib or nbconvert, on first use."""
    if name in _LAZY:
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module 'graspsym' has no attribute {name!r}")
