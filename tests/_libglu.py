"""The real libGLU 9.0 (Debian's libglu1-mesa), for the tests that compare with it call
for call through ctypes: loaded once; without it those tests fail naming the package."""
import ctypes

import pytest

try:
    LIB = ctypes.CDLL('libGLU.so.1')
except OSError:                                   # pragma: no cover
    LIB = None


def require():
    """libGLU, or fail the calling test with what to install (the project's rule: a
    missing reference is a failure, not a skip)."""
    if LIB is None:
        pytest.fail('libGLU.so.1 is missing: apt-get install libglu1-mesa', pytrace=False)
    return LIB
