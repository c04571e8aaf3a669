"""Test-wide settings: deterministic kernels for nbval, fixed property-test examples, and the ``--fuzz`` flag.

The default suite (what CI runs) draws the property tests' examples from a fixed seed, so a run on a clean
clone tests the same examples every time.  ``--fuzz N`` draws N fresh random examples per fuzzer: that is
the bug hunt, run before a change lands (a failing example prints its ``@reproduce_failure`` blob).
"""
import os

# notebook kernels inherit this: set iteration order (and so printed output) is reproducible
os.environ["PYTHONHASHSEED"] = "0"


def pytest_addoption(parser):
    parser.addoption("--fuzz", action="store", type=int, default=0, metavar="N",
                     help="run the property-based soundness fuzzers with N fresh random examples each "
                          "(default suite: a few hundred, from a fixed seed)")


def pytest_configure(config):
    fuzz = config.getoption("--fuzz")
    if fuzz:
        os.environ["GRASPSYM_FUZZ_EXAMPLES"] = str(fuzz)
    try:
        from hypothesis import settings
    except ImportError:                 # the test extra is not installed: no property tests to configure
        return
    settings.register_profile("fixed", derandomize=True, database=None)
    settings.register_profile("fuzz", derandomize=False)
    settings.load_profile("fuzz" if fuzz else "fixed")
