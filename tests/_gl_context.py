"""A fresh current pyfixedgl context with PyOpenGL's error raising off, so that tests
read errors with glGetError (shared by the fog, attrib and evaluator tests)."""
import pytest

import pyfixedgl
import pyfixedgl.GL as G


def context_fixture(width=16, height=16):
    @pytest.fixture
    def ctx():
        G.ERROR_CHECKING = False
        c = pyfixedgl.Context(width, height)
        yield c
        G.ERROR_CHECKING = True
    return ctx
