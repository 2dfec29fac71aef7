"""Fog (GL 1.5 spec 3.10): glFog*, the fog state and the values the pipeline reads.

Validation and defaults as Mesa's ``src/mesa/main/fog.c``.  How llvmpipe fogs:

* vertex stage (``ffvertex_prog.c build_fog``): the fog coordinate is a varying written
  per vertex, by the fog *distance mode* (NV_fog_distance, default
  GL_EYE_PLANE_ABSOLUTE_NV): ``|z_eye|``; GL_EYE_PLANE: ``z_eye``; GL_EYE_RADIAL_NV:
  ``sqrt(|dot(eye, eye)|)``.  No fog factor is computed per vertex and GL_FOG_HINT changes
  nothing (``pipeline/vertex.py``, key field ``fog``);
* the coordinate is interpolated perspective-correctly even when flat shading;
* fragment stage (``ff_fragment_shader.cpp emit_fog_instructions``), after the secondary
  colour sum and before the colour clamp, with ``STATE_FOG_PARAMS_OPTIMIZED`` (below):
  LINEAR ``f = c*p0 + p1``; EXP ``f = exp2(-(c*p2))``; EXP2 ``t = c*p3; f = exp2(-(t*t))``;
  ``f = clamp(f, 0, 1)``; ``rgb = fogcolor.rgb*(1-f) + rgb*f``; alpha untouched
  (``pipeline/fragment.py fog_blend``).

GL_FOG itself is a capability in ``ctx.caps`` (``api/state.py``).  GL_FOG_COORD_SRC =
GL_FOG_COORD (GL 1.4 3.10) takes the fog coordinate of each vertex (glFogCoord, the fog
coordinate array) instead of the distance, whatever the distance mode; it is written as
``|fogcoord|`` (measured on libosmesa6: -1 and 1 fog alike, as build_fog's ABS) and then
interpolated and used as the distance is.  glFogCoord* and glFogCoordPointer are in
``api/begin_end.py`` and ``api/arrays.py``.
"""
import math

import numpy as np

from .. import constants as C
from .._coerce import as_array
from ._common import ctx, gl_error, outside_begin_end
from . import query as _query
from ..pipeline.vertex import FOG_EYE_PLANE_ABS, FOG_EYE_PLANE, FOG_EYE_RADIAL, FOG_FROM_COORD

f32 = np.float32
GL_FOG_DISTANCE_MODE_NV = 0x855A
GL_EYE_RADIAL_NV = 0x855B
GL_EYE_PLANE_ABSOLUTE_NV = 0x855C
GL_FRAGMENT_DEPTH = 0x8452
GL_FOG_COORD = 0x8451
ONE_DIV_SQRT_LN2 = 1.201122408786449815        # macros.h

# vertex-kernel key values: pipeline/vertex.py's FOG_* (0 = no fog coordinate)
# fragment-kernel key values (RasterState.fog): 0 = fog off
FOG_LINEAR, FOG_EXP, FOG_EXP2 = 1, 2, 3
_MODES = {C.GL_LINEAR: FOG_LINEAR, C.GL_EXP: FOG_EXP, C.GL_EXP2: FOG_EXP2}
_DISTANCE = {GL_EYE_PLANE_ABSOLUTE_NV: FOG_EYE_PLANE_ABS, C.GL_EYE_PLANE: FOG_EYE_PLANE,
             GL_EYE_RADIAL_NV: FOG_EYE_RADIAL}


class FogState:
    """ctx->Fog (fog.c _mesa_init_fog); ``color`` is clamped, as Mesa's Fog.Color."""

    def __init__(self):
        self.mode = C.GL_EXP
        self.density = f32(1.0)
        self.start = f32(0.0)
        self.end = f32(1.0)
        self.index = f32(0.0)
        self.color = np.zeros(4, f32)
        self.coord_src = GL_FRAGMENT_DEPTH
        self.distance_mode = GL_EYE_PLANE_ABSOLUTE_NV

    def copy(self):
        c = FogState.__new__(FogState)
        c.__dict__ = {k: (v.copy() if isinstance(v, np.ndarray) else v) for k, v in self.__dict__.items()}
        return c


def enabled(c):
    return bool(c.caps.get(C.GL_FOG, False))


def vertex_mode(c):
    """The vertex kernel's ``fog`` key field: which fog coordinate to write (0: none)."""
    if not enabled(c):
        return 0
    return FOG_FROM_COORD if c.fog.coord_src == GL_FOG_COORD else _DISTANCE[c.fog.distance_mode]


def raster_fog(c):
    """(RasterState.fog, RasterState.fog_params): the fragment kernel's fog mode (0: off)
    and (p0, p1, p2, p3, r, g, b) = STATE_FOG_PARAMS_OPTIMIZED + the clamped fog colour
    (prog_statevars.c: p0 = -1/(end-start) or 1 if end == start, p1 = end * -p0,
    p2 = fl32(density * log2(e)), p3 = fl32(density / sqrt(ln 2)), the last two in double)."""
    if not enabled(c):
        return 0, ()
    fs = c.fog
    if fs.end == fs.start:
        p0 = f32(1.0)
    else:
        p0 = f32(-1.0) / f32(fs.end - fs.start)
    p1 = f32(fs.end * -p0)
    p2 = f32(float(fs.density) * (1.0 / math.log(2.0)))
    p3 = f32(float(fs.density) * ONE_DIV_SQRT_LN2)
    return _MODES[fs.mode], (p0, p1, p2, p3) + tuple(fs.color[:3])


def _int_to_float(i):
    """INT_TO_FLOAT (macros.h): (2i + 1) / (2^32 - 2)."""
    return f32((2.0 * float(i) + 1.0) * (1.0 / 4294967294.0))


def _fog(func, pname, params, ints):
    c = ctx()
    args = (pname, params)
    if not outside_begin_end(c, func, args):
        return
    p = as_array(params, np.float64)
    if p.size == 0:
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    fs = c.fog
    v = p[0]
    if pname == C.GL_FOG_MODE:
        if int(v) not in _MODES:
            return gl_error(c, C.GL_INVALID_ENUM, func, args)
        fs.mode = int(v)
    elif pname == C.GL_FOG_DENSITY:
        if v < 0.0:
            return gl_error(c, C.GL_INVALID_VALUE, func, args)
        fs.density = f32(v)
    elif pname == C.GL_FOG_START:
        fs.start = f32(v)
    elif pname == C.GL_FOG_END:
        fs.end = f32(v)
    elif pname == C.GL_FOG_INDEX:
        fs.index = f32(v)
    elif pname == C.GL_FOG_COLOR:
        rgba = np.zeros(4, np.float64)
        rgba[:min(4, p.size)] = p[:4]
        col = np.array([_int_to_float(x) for x in rgba], f32) if ints else rgba.astype(f32)
        fs.color = np.clip(col, f32(0.0), f32(1.0))
    elif pname == C.GL_FOG_COORD_SRC:
        if int(v) not in (GL_FRAGMENT_DEPTH, GL_FOG_COORD):
            return gl_error(c, C.GL_INVALID_ENUM, func, args)
        fs.coord_src = int(v)
    elif pname == GL_FOG_DISTANCE_MODE_NV:
        if int(v) not in _DISTANCE:
            return gl_error(c, C.GL_INVALID_ENUM, func, args)
        fs.distance_mode = int(v)
    else:
        gl_error(c, C.GL_INVALID_ENUM, func, args)


def glFogf(pname, param): _fog(glFogf, pname, [param], False)
def glFogi(pname, param): _fog(glFogi, pname, [param], True)
def glFogfv(pname, params): _fog(glFogfv, pname, params, False)
def glFogiv(pname, params): _fog(glFogiv, pname, params, True)


def glFog(pname, params):
    """PyOpenGL's glFog: a sequence goes to glFogfv, a number to glFogf."""
    if isinstance(params, (int, float, np.generic)):
        return glFogf(pname, params)
    return glFogfv(pname, params)


# glGet for the fog state (registered with api/query.py's table)
_query._GETTERS.update({
    C.GL_FOG: lambda c: [float(enabled(c))],
    C.GL_FOG_MODE: lambda c: [c.fog.mode],
    C.GL_FOG_DENSITY: lambda c: [c.fog.density],
    C.GL_FOG_START: lambda c: [c.fog.start],
    C.GL_FOG_END: lambda c: [c.fog.end],
    C.GL_FOG_INDEX: lambda c: [c.fog.index],
    C.GL_FOG_COLOR: lambda c: list(c.fog.color),
    C.GL_FOG_COORD_SRC: lambda c: [c.fog.coord_src],
    GL_FOG_DISTANCE_MODE_NV: lambda c: [c.fog.distance_mode],
    C.GL_FOG_HINT: lambda c: [c.hints.get(C.GL_FOG_HINT, C.GL_DONT_CARE)],
    C.GL_CURRENT_FOG_COORD: lambda c: [c.current_fog_coord],
})
_query._COLOR_PNAMES = _query._COLOR_PNAMES + (C.GL_FOG_COLOR,)
