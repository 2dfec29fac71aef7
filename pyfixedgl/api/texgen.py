"""Texture coordinate generation (GL 1.5 spec 2.11.4): glTexGen*, glGetTexGen*, the
GL_TEXTURE_GEN_S/T/R/Q enables and the vertex kernel's ``texgen`` key field.

Validation and state as Mesa's ``src/mesa/main/texgen.c``:

* the mode comes from ``params[0]`` as ``(GLenum)(GLint)`` of a float; a mode equal to the
  current one returns before it is checked; GL_SPHERE_MAP is legal for S and T only,
  GL_REFLECTION_MAP and GL_NORMAL_MAP (GL 1.3) for S, T and R; anything else is
  GL_INVALID_ENUM, and so is an unknown coordinate or pname;
* the scalar forms (glTexGenf/i/d) accept the plane pnames too: they set the plane
  (param, 0, 0, 0), as Mesa's entry points pad their one value with zeros;
* GL_EYE_PLANE is stored times the inverse of the modelview at the time of the call
  (``_mesa_transform_vector``: u_j = p0*inv[4j] + p1*inv[4j+1] + p2*inv[4j+2] +
  p3*inv[4j+3] in float, left to right); glGetTexGen returns it as stored;
* glGetTexGeniv truncates the planes' floats to integers.

Generation is part of the vertex program (``pipeline/vertex.py``, key field ``texgen``),
and Mesa only generates for a texture unit that is enabled with a complete texture
(texstate.c update_texgen walks ``_EnabledCoordUnits``): with texturing off the enables
change nothing, not even whether lighting runs in eye space (``_NeedEyeCoords``).
"""
import numpy as np

from .. import constants as C
from .._coerce import as_array
from ._common import ctx, gl_error, outside_begin_end
from . import query as _query, texture as _texture, multitexture as _mt
from ..pipeline.vertex import (TXG_EYE_LINEAR, TXG_NONE, TXG_NORMAL_MAP, TXG_OBJ_LINEAR, TXG_REFLECTION_MAP,
                               TXG_SPHERE_MAP)

f32 = np.float32
COORDS = (C.GL_S, C.GL_T, C.GL_R, C.GL_Q)
ENABLES = (C.GL_TEXTURE_GEN_S, C.GL_TEXTURE_GEN_T, C.GL_TEXTURE_GEN_R, C.GL_TEXTURE_GEN_Q)

# vertex-kernel key values per coordinate (ffvertex_prog.c translate_texgen)
_TXG = {C.GL_OBJECT_LINEAR: TXG_OBJ_LINEAR, C.GL_EYE_LINEAR: TXG_EYE_LINEAR, C.GL_SPHERE_MAP: TXG_SPHERE_MAP,
        C.GL_REFLECTION_MAP: TXG_REFLECTION_MAP, C.GL_NORMAL_MAP: TXG_NORMAL_MAP}
# the coordinates each mode is legal for (texgen.c texgenfv)
_LEGAL = {C.GL_OBJECT_LINEAR: COORDS, C.GL_EYE_LINEAR: COORDS, C.GL_SPHERE_MAP: (C.GL_S, C.GL_T),
          C.GL_REFLECTION_MAP: COORDS[:3], C.GL_NORMAL_MAP: COORDS[:3]}
# modes whose coordinates need eye coordinates / the transformed normal (TEXGEN_NEED_EYE_COORD,
# TEXGEN_NEED_NORMALS)
NEED_EYE = (TXG_EYE_LINEAR, TXG_SPHERE_MAP, TXG_REFLECTION_MAP, TXG_NORMAL_MAP)
NEED_NORMAL = (TXG_SPHERE_MAP, TXG_REFLECTION_MAP, TXG_NORMAL_MAP)


class TexGenState:
    """The texgen part of gl_fixedfunc_texture_unit (texstate.c init_texture_unit):
    modes GL_EYE_LINEAR, planes S = (1,0,0,0), T = (0,1,0,0), R = Q = 0, object and eye."""

    def __init__(self):
        self.modes = [C.GL_EYE_LINEAR] * 4
        self.planes = np.zeros((8, 4), f32)      # rows 0-3 object planes S..Q, 4-7 eye planes
        self.planes[0, 0] = self.planes[1, 1] = self.planes[4, 0] = self.planes[5, 1] = f32(1.0)

    def copy(self):
        c = TexGenState.__new__(TexGenState)
        c.modes, c.planes = list(self.modes), self.planes.copy()
        return c


def state(c):
    tg = getattr(c, "texgen", None)
    if tg is None:
        tg = c.texgen = TexGenState()
    return tg


def vertex_key(c):
    """The vertex kernel's ``texgen`` field: 0 when nothing is generated, else the
    TXG_* code of S, T, R and Q (ffvertex_prog.c make_state_key); only for a unit enabled
    with a complete texture (texstate.c update_texgen)."""
    key = unit_key(c.caps, state(c).modes)
    if not key or _texture.stage(c) is None:
        return 0
    if c.multi_draw is not None:
        # several units: those after the first that generate follow (each unit's own modes:
        # ffvertex_prog.c make_state_key's unit[i].texgen_mode*, api/multitexture.py gen_units)
        for caps, tg in _mt.gen_units(c):
            key += unit_key(caps, tg.modes)
    return key


def unit_key(caps, modes):
    """One unit's part of ``vertex_key`` (``caps``: its GL_TEXTURE_GEN_* enables, a
    dict), () when it generates nothing."""
    if not any(caps.get(e) for e in ENABLES):
        return ()
    return tuple(_TXG[modes[k]] if caps.get(ENABLES[k]) else TXG_NONE for k in range(4))


def needs_eye_any_unit(c):
    """TEXGEN_NEED_EYE_COORD of any unit enabled with a complete texture (texstate.c
    update_texgen ORs their _GenFlags), outside a draw (glRasterPos)."""
    if c.multi_draw is not None or getattr(c, "texture_units", None) is None or not c.texture_units.image:
        return needs(vertex_key(c))[0]
    per_unit = _mt.each_coord_unit(c)
    for k in _mt.draw_units(c):
        gen = per_unit[k][1] if k < _mt.MAX_TEXTURE_COORDS else None
        if gen is not None and needs(unit_key(dict(zip(ENABLES, gen[0])), gen[1].modes))[0]:
            return True
    return False


def needs(key):
    """(eye coordinates, normals) that the generation of a ``vertex_key`` reads
    (TEXGEN_NEED_EYE_COORD, TEXGEN_NEED_NORMALS): eye coordinates also make Mesa light in
    eye space (light.c _mesa_update_tnl_spaces)."""
    if not key:
        return False, False
    return any(m in NEED_EYE for m in key), any(m in NEED_NORMAL for m in key)


def _texgen(func, coord, pname, params, scalar):
    c = ctx()
    args = (coord, pname, params)
    if not outside_begin_end(c, func, args):
        return
    if _mt.past_coord_units(c):
        return gl_error(c, C.GL_INVALID_OPERATION, func, args)    # texgen.c: no texgen on this unit
    if coord not in COORDS:
        return gl_error(c, C.GL_INVALID_ENUM, func, args)
    p = np.zeros(4, f32)
    if scalar or pname == C.GL_TEXTURE_GEN_MODE:
        p[0] = f32(as_array(params, np.float64).reshape(-1)[0])
    else:
        v = as_array(params, np.float64).reshape(-1)
        p[:min(4, v.size)] = v[:4]
    tg = state(c)
    k = coord - C.GL_S
    if pname == C.GL_TEXTURE_GEN_MODE:
        mode = int(p[0])
        if mode == tg.modes[k]:
            return
        if coord not in _LEGAL.get(mode, ()):
            return gl_error(c, C.GL_INVALID_ENUM, func, args)
        tg.modes[k] = mode
    elif pname == C.GL_OBJECT_PLANE:
        tg.planes[k] = p
    elif pname == C.GL_EYE_PLANE:
        inv = c.modelview.inv
        tg.planes[4 + k] = [p[0] * inv[4 * j] + p[1] * inv[4 * j + 1] + p[2] * inv[4 * j + 2]
                            + p[3] * inv[4 * j + 3] for j in range(4)]
    else:
        gl_error(c, C.GL_INVALID_ENUM, func, args)


def glTexGenf(coord, pname, param): _texgen(glTexGenf, coord, pname, param, True)
def glTexGeni(coord, pname, param): _texgen(glTexGeni, coord, pname, param, True)
def glTexGend(coord, pname, param): _texgen(glTexGend, coord, pname, param, True)
def glTexGenfv(coord, pname, params): _texgen(glTexGenfv, coord, pname, params, False)
def glTexGeniv(coord, pname, params): _texgen(glTexGeniv, coord, pname, params, False)
def glTexGendv(coord, pname, params): _texgen(glTexGendv, coord, pname, params, False)


def _get_texgen(func, coord, pname):
    """The values, or after an error the zeros PyOpenGL hands back (the output array it
    made for the pname, unwritten)."""
    c = ctx()
    unwritten = np.zeros(1 if pname == C.GL_TEXTURE_GEN_MODE else 4)
    if not outside_begin_end(c, func, (coord, pname), changes_state=False):
        return unwritten
    if _mt.past_coord_units(c):
        gl_error(c, C.GL_INVALID_OPERATION, func, (coord, pname))
        return unwritten
    if coord not in COORDS or pname not in (C.GL_TEXTURE_GEN_MODE, C.GL_OBJECT_PLANE, C.GL_EYE_PLANE):
        gl_error(c, C.GL_INVALID_ENUM, func, (coord, pname))
        return unwritten
    tg = state(c)
    k = coord - C.GL_S
    if pname == C.GL_TEXTURE_GEN_MODE:
        return np.array([tg.modes[k]], np.float64)
    return tg.planes[k if pname == C.GL_OBJECT_PLANE else 4 + k].astype(np.float64)


def glGetTexGenfv(coord, pname):
    return _query._shape(_get_texgen(glGetTexGenfv, coord, pname).astype(f32))


def glGetTexGendv(coord, pname):
    return _query._shape(_get_texgen(glGetTexGendv, coord, pname))


def glGetTexGeniv(coord, pname):
    return _query._shape(np.trunc(_get_texgen(glGetTexGeniv, coord, pname)).astype(np.int32))   # (GLint) of a float


# GL_TEXTURE_BIT (attrib.c: the unit's texgen state is part of FixedFuncUnit, copied as is)
def save_texture_bit(c):
    return state(c).copy()


def restore_texture_bit(c, saved):
    c.texgen = saved.copy()


_query._GETTERS.update({e: (lambda c, e=e: [float(bool(c.caps.get(e, False)))]) for e in ENABLES})
