"""Enumerate graspsym's public callables: functions, classes (constructors, classmethods, methods)."""
import importlib
import inspect

import graspsym

EXTRA = ["grasping.friction", "grasping.hand_closure", "grasping.design_range", "grasping.optimal_forces",
         "hands.mjcf", "hands.fingers", "hands.hand", "printing.tables", "numeric.evaluate", "algebra",
         "kinematics.contacts", "teaching.answers.reading"]
SKIP_MODULES = {"lectures", "cli", "notebook"}   # they build PDFs and run the command line


def modules():
    out = [("graspsym", graspsym)]
    for short, real in graspsym.MODULES.items():
        if short in SKIP_MODULES:
            continue
        out.append((short, importlib.import_module("graspsym." + real)))
    for real in EXTRA:
        out.append((real, importlib.import_module("graspsym." + real)))
    return out


def public(m):
    names = getattr(m, "__all__", None)
    if names is None:
        names = [k for k, v in vars(m).items() if not k.startswith("_") and getattr(v, "__module__", None) == m.__name__]
    return [(n, getattr(m, n)) for n in names if hasattr(m, n)]


def entry_points():
    """(qualified name, callable, owner class or None, kind) for every public callable, deduplicated."""
    seen, out = set(), []
    for mname, m in modules():
        for name, obj in public(m):
            if inspect.ismodule(obj):
                continue
            if inspect.isclass(obj):
                if issubclass(obj, BaseException) or not obj.__module__.startswith("graspsym"):
                    continue
                key = ("class", obj)
                if key in seen:
                    continue
                seen.add(key)
                out.append((f"{obj.__module__}.{obj.__qualname__}", obj, None, "ctor"))
                for an, av in vars(obj).items():
                    if an.startswith("_"):
                        continue
                    if isinstance(av, (classmethod, staticmethod)):
                        out.append((f"{obj.__module__}.{obj.__qualname__}.{an}", getattr(obj, an), obj, "static"))
                    elif inspect.isfunction(av):
                        out.append((f"{obj.__module__}.{obj.__qualname__}.{an}", av, obj, "method"))
            elif callable(obj) and (inspect.isfunction(obj) or inspect.isbuiltin(obj)):
                if not getattr(obj, "__module__", "").startswith("graspsym"):
                    continue
                if ("f", obj) in seen:
                    continue
                seen.add(("f", obj))
                out.append((f"{obj.__module__}.{obj.__qualname__}", obj, None, "func"))
    return out


if __name__ == "__main__":
    for q, f, owner, kind in entry_points():
        try:
            sig = inspect.signature(f)
        except (TypeError, ValueError):
            sig = "?"
        print(kind, q, sig)
