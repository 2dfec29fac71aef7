"""Colour-index commands in an RGBA context (GL 1.5 spec 2.7, 4.2.2, 4.2.3), as Mesa keeps
them: the state is held and queried, and draws nothing (an RGBA framebuffer has no
indices; llvmpipe ignores the current index and the index array).

Measured on libosmesa6 22.3: the current index is a float (glIndexi(-5) reads -5.0,
glGetIntegerv rounds half away from zero: 2.5 reads 3); glClearIndex keeps the integer
part (3.6 reads 3.0, -2.5 reads -2.0); the index write mask reads as a signed integer
(0xFFFFFFFF reads -1, also as a float).
"""
import numpy as np

from .. import constants as C
from ._common import ctx, outside_begin_end
from .._coerce import as_array
from . import query as _query


def _set_index(value):
    c = ctx()
    c.current_index = float(np.float32(value))     # (allowed inside glBegin/glEnd: spec 2.6.3)


def _scalar_command(name):
    def index(value):
        _set_index(value)
    index.__name__ = index.__qualname__ = name
    return index


def _vector_command(name):
    def index(values):
        _set_index(as_array(values, np.float64).reshape(-1)[0])
    index.__name__ = index.__qualname__ = name
    return index


_SUFFIXES = ("d", "f", "i", "s", "ub")
for _s in _SUFFIXES:
    globals()["glIndex" + _s] = _scalar_command("glIndex" + _s)
    globals()["glIndex" + _s + "v"] = _vector_command("glIndex" + _s + "v")


def _wrap_int32(v):
    v = int(v) & 0xFFFFFFFF
    return v - (1 << 32) if v & 0x80000000 else v


def glIndexMask(mask):
    c = ctx()
    if outside_begin_end(c, glIndexMask, (mask,)):
        c.index_mask = _wrap_int32(mask)


def glClearIndex(c_value):
    c = ctx()
    if outside_begin_end(c, glClearIndex, (c_value,)):
        c.clear_index = float(int(np.float32(c_value)))     # (truncated to an integer, as Mesa stores it)


_query._GETTERS.update({
    C.GL_CURRENT_INDEX: lambda c: [c.current_index],
    C.GL_INDEX_WRITEMASK: lambda c: [c.index_mask],
    C.GL_INDEX_CLEAR_VALUE: lambda c: [c.clear_index],
    # an RGBA visual: no index bits, no index mode (get.c: GL_INDEX_MODE is false)
    C.GL_INDEX_BITS: lambda c: [0],
    C.GL_INDEX_MODE: lambda c: [0],
})

__all__ = sorted(n for n in dir() if n.startswith("gl") and callable(globals()[n]))
