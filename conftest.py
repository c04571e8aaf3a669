"""Test-wide settings: deterministic kernels for nbval, no GUI backend for library tests."""
import os

# notebook kernels inherit this: set iteration order (and so printed output) is reproducible
os.environ["PYTHONHASHSEED"] = "0"
