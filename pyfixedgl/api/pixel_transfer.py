"""glPixelTransfer and the pixel maps (GL 1.5 spec 3.6.3, 3.6.5): glPixelTransferf/i,
glPixelMapfv/uiv/usv, glGetPixelMapfv/uiv/usv and their glGet* queries.  The operations
themselves are pipeline/pixel_transfer.py's.

Measured on Mesa 22.3 (libosmesa6) through PyOpenGL (main/pixel.c):

* glPixelTransfer: GL_MAP_COLOR / GL_MAP_STENCIL store ``param != 0``, GL_INDEX_SHIFT /
  GL_INDEX_OFFSET ``(GLint) param`` (truncated: 2.7 -> 2, -3.5 -> -3), the scales and
  biases the float; any other pname is GL_INVALID_ENUM.
* glPixelMap*(map, mapsize, values): mapsize outside 1..256 (GL_MAX_PIXEL_MAP_TABLE) or,
  for GL_PIXEL_MAP_I_TO_* and S_TO_S, not a power of two is GL_INVALID_VALUE; an
  unknown map GL_INVALID_ENUM.  Colour maps (all but I_TO_I and S_TO_S) are clamped to
  [0, 1], S_TO_S values rounded to integers (7.6 -> 8); uiv values become ``u * (1 / 4294967295)`` and usv ``u / 65535`` for colour
  maps, the plain value for the index maps.
* glGetPixelMapuiv: colour maps and I_TO_I as FLOAT_TO_UINT, ``(GLuint)(v * 4294967295.0)``
  in double (x86-64: a 64-bit truncation kept to 32 bits); S_TO_S as the float's *bits*
  (pixel.c copies the GLfloat table into the GLuint array).  glGetPixelMapusv: colour
  maps round half to even of ``v * 65535``, the index maps ``clamp(v, 0, 65535)``
  truncated.  PyOpenGL sizes the result by the map's GL_PIXEL_MAP_*_SIZE (a numpy scalar
  for one entry) and raises KeyError for an unknown map without calling GL.
* glPushAttrib(GL_PIXEL_MODE_BIT) saves the transfer state, not the maps (no attribute
  bit does: attrib.c); display lists store glPixelTransfer and glPixelMap (the values
  converted to floats when compiled: dlist.c save_PixelMapfv).
"""
import dataclasses

import numpy as np

from .. import constants as C
from .._coerce import as_array
from ..pipeline import pixel_transfer as PT
from . import attrib as _attrib
from . import query as _query
from ._common import ctx, gl_error, outside_begin_end

f32 = np.float32

_FLAGS = {C.GL_MAP_COLOR: "map_color", C.GL_MAP_STENCIL: "map_stencil"}
_INTS = {C.GL_INDEX_SHIFT: "index_shift", C.GL_INDEX_OFFSET: "index_offset"}
_SCALES = {C.GL_RED_SCALE: 0, C.GL_GREEN_SCALE: 1, C.GL_BLUE_SCALE: 2, C.GL_ALPHA_SCALE: 3}
_BIASES = {C.GL_RED_BIAS: 0, C.GL_GREEN_BIAS: 1, C.GL_BLUE_BIAS: 2, C.GL_ALPHA_BIAS: 3}
_DEPTH = {C.GL_DEPTH_SCALE: "depth_scale", C.GL_DEPTH_BIAS: "depth_bias"}
_SIZE_PNAMES = {C.GL_PIXEL_MAP_I_TO_I_SIZE + (m - PT.I_TO_I): m for m in PT.MAPS}


def _replace_component(t, k, v):
    return tuple(v if i == k else x for i, x in enumerate(t))


def glPixelTransferf(pname, param):
    c = ctx()
    args = (pname, param)
    if not outside_begin_end(c, glPixelTransferf, args):
        return
    pt, p = c.pixel_transfer, float(param)
    if pname in _FLAGS:
        new = dataclasses.replace(pt, **{_FLAGS[pname]: p != 0.0})
    elif pname in _INTS:
        new = dataclasses.replace(pt, **{_INTS[pname]: int(p)})       # (GLint) param
    elif pname in _SCALES:
        new = dataclasses.replace(pt, scale=_replace_component(pt.scale, _SCALES[pname], float(f32(p))))
    elif pname in _BIASES:
        new = dataclasses.replace(pt, bias=_replace_component(pt.bias, _BIASES[pname], float(f32(p))))
    elif pname in _DEPTH:
        new = dataclasses.replace(pt, **{_DEPTH[pname]: float(f32(p))})
    else:
        return gl_error(c, C.GL_INVALID_ENUM, glPixelTransferf, args)
    c.pixel_transfer = new


def glPixelTransferi(pname, param):
    glPixelTransferf(pname, float(int(param)))


# --------------------------------------------------------------------------- maps
def _values(values, n, dtype):
    """``n`` values of ``dtype`` (PyOpenGL does not check the length: missing ones read 0)."""
    v = np.zeros(n, dtype)
    if values is not None and n > 0:
        a = np.ravel(as_array(values, dtype))[:n]
        v[:a.size] = a
    return v


def glPixelMapfv(map, mapsize, values):
    _record_or_set(glPixelMapfv, map, mapsize, _values(values, max(int(mapsize), 0), np.float64).astype(f32))


def glPixelMapuiv(map, mapsize, values):
    u = _values(values, max(int(mapsize), 0), np.uint32)
    if map in PT.INDEX_MAPS:
        v = u.astype(f32)
    else:                                       # UINT_TO_FLOAT
        v = (u.astype(f32) * f32(1.0 / 4294967295.0)).astype(f32)
    _record_or_set(glPixelMapuiv, map, mapsize, v)


def glPixelMapusv(map, mapsize, values):
    u = _values(values, max(int(mapsize), 0), np.uint16)
    v = u.astype(f32) if map in PT.INDEX_MAPS else (u.astype(f32) / f32(65535.0)).astype(f32)
    _record_or_set(glPixelMapusv, map, mapsize, v)


def _record_or_set(func, map, mapsize, values):
    """A list being compiled stores the floats (dlist.c save_PixelMapfv); the
    validation happens when the map is set."""
    from .pixels import _list_compiling, _record
    c = ctx()
    if _list_compiling(c) and not _record(c, _set_map, (func, map, mapsize, values)):
        return
    _set_map(func, map, mapsize, values)


def _set_map(func, map, mapsize, values):
    c = ctx()
    args = (map, mapsize)
    if not outside_begin_end(c, func, args):
        return
    mapsize = int(mapsize)
    if mapsize < 1 or mapsize > PT.MAX_PIXEL_MAP_TABLE:
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    if map in PT.POWER_OF_TWO_MAPS and mapsize & (mapsize - 1):
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    if map not in PT.MAPS:
        return gl_error(c, C.GL_INVALID_ENUM, func, args)
    v = np.array(values, f32)
    if map == PT.S_TO_S:          # pixel.c store_pixelmap: IROUND (half away from zero)
        v = np.where(v >= 0, np.floor(v + f32(0.5)), np.ceil(v - f32(0.5))).astype(f32)
    elif map not in PT.INDEX_MAPS:
        v = np.clip(v, f32(0), f32(1)).astype(f32)
    maps = dict(c.pixel_maps)
    maps[map] = v
    c.pixel_maps = maps


def _get_map(func, map):
    c = ctx()
    if map not in PT.MAPS:
        if map not in _query._GETTERS:
            # PyOpenGL sizes the output by glGet's table: it raises before calling GL
            raise KeyError(f"Unknown specifier {int(map)}")
        # (a glGet pname it knows, one value: GL refuses the map, the zeroed output returns)
        gl_error(c, C.GL_INVALID_ENUM, func, (map,))
        return np.zeros(1, f32)
    if not outside_begin_end(c, func, (map,), changes_state=False):
        return None
    return c.pixel_maps[map]


def _shaped(v):
    return v[0] if v.size == 1 else v


def glGetPixelMapfv(map, values=None):
    v = _get_map(glGetPixelMapfv, map)
    return None if v is None else _shaped(v.astype(f32))


def glGetPixelMapuiv(map, values=None):
    v = _get_map(glGetPixelMapuiv, map)
    if v is None:
        return None
    if map == PT.S_TO_S:
        return _shaped(v.astype(f32).view(np.uint32).copy())
    # FLOAT_TO_UINT: a double product truncated to 64 bits (out of range: INT64_MIN), kept to 32
    d = v.astype(np.float64) * 4294967295.0
    with np.errstate(invalid="ignore"):
        ok = np.abs(d) < 9.2e18
        i = np.where(ok, np.trunc(np.where(ok, d, 0.0)), 0).astype(np.int64)
    i = np.where(ok, i, np.int64(-(2 ** 63)))
    return _shaped((i & 0xFFFFFFFF).astype(np.uint32))


def glGetPixelMapusv(map, values=None):
    v = _get_map(glGetPixelMapusv, map)
    if v is None:
        return None
    if map in PT.INDEX_MAPS:
        return _shaped(np.trunc(np.clip(v, 0, 65535)).astype(np.uint16))
    return _shaped(np.rint((v * f32(65535.0)).astype(f32)).astype(np.uint16))


# --------------------------------------------------------------------------- queries
def _getters():
    g = {p: (lambda a: lambda c: [float(getattr(c.pixel_transfer, a))])(a)
         for p, a in {**_FLAGS, **_INTS, **_DEPTH}.items()}
    g.update({p: (lambda k: lambda c: [c.pixel_transfer.scale[k]])(k) for p, k in _SCALES.items()})
    g.update({p: (lambda k: lambda c: [c.pixel_transfer.bias[k]])(k) for p, k in _BIASES.items()})
    g.update({p: (lambda m: lambda c: [c.pixel_maps[m].size])(m) for p, m in _SIZE_PNAMES.items()})
    g[C.GL_MAX_PIXEL_MAP_TABLE] = lambda c: [PT.MAX_PIXEL_MAP_TABLE]
    return g


_query._GETTERS.update(_getters())

# attrib.c: GL_PIXEL_MODE_BIT saves ctx->Pixel (the transfer state); the maps are in no group
_pm_attrs, _pm_caps = _attrib.GROUPS.get(C.GL_PIXEL_MODE_BIT, ((), ()))
if "pixel_transfer" not in _pm_attrs:
    _attrib.GROUPS[C.GL_PIXEL_MODE_BIT] = (tuple(_pm_attrs) + ("pixel_transfer",), _pm_caps)

__all__ = [n for n in dir() if n.startswith("gl") and callable(globals()[n])]
