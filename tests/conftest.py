"""Test set-up: make the repository root importable (the ``conformance`` package), and
no compile-ahead children (pipeline/compile_ahead.py) in the test processes and the
programs they start: the suite's workers already keep both cores busy compiling, and a
child per new raster state only added processes (tests/test_compile_ahead.py turns it
back on for the children it tests)."""
import os
import sys
from pathlib import Path

os.environ.setdefault("PYFIXEDGL_COMPILE_AHEAD", "0")

ROOT = str(Path(__file__).resolve().parent.parent)
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)
