"""Test-wide settings: deterministic kernels for nbval, and the ``--fuzz`` flag."""
import os

# notebook kernels inherit this: set iteration order (and so printed output) is reproducible
os.environ["PYTHONHASHSEED"] = "0"


def pytest_addoption(parser):
    parser.addoption("--fuzz", action="store", type=int, default=0, metavar="N",
                     help="run the property-based soundness fuzzers with N examples each (default suite: a few hundred)")


def pytest_configure(config):
    if config.getoption("--fuzz"):
        os.environ["GRASPSYM_FUZZ_EXAMPLES"] = str(config.getoption("--fuzz"))
