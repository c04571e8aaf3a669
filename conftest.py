"""Test-wide settings: deterministic kernels for nbval, no GUI backend, and the ``--fuzz`` flag."""
import os

from hypothesis import settings

# notebook kernels inherit this: set iteration order (and so printed output) is reproducible
os.environ["PYTHONHASHSEED"] = "0"

settings.register_profile("fuzz", max_examples=3000, deadline=None)


def pytest_addoption(parser):
    parser.addoption("--fuzz", action="store_true", help="run the property-based soundness fuzzers long (3000 examples)")


def pytest_configure(config):
    if config.getoption("--fuzz"):
        settings.load_profile("fuzz")
