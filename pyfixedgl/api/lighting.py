"""Lighting state (GL 1.5 spec 2.14): glLight, glMaterial, glLightModel, glColorMaterial.

Validation as Mesa's ``src/mesa/main/light.c``; positions and spot directions are taken
to eye space with the modelview current at the call (TRANSFORM_POINT / TRANSFORM_DIRECTION,
left-to-right float sums).  The lighting equation itself is in ``pipeline/vertex.py``.
"""
import warnings

import numpy as np

from .. import constants as C
from ..pipeline import vertex as V
from .._coerce import as_array, as_float4
from .. import context as _context
from ._common import ctx, gl_error, outside_begin_end
from . import lists as _lists

f32 = np.float32
_COLOR_PNAMES = {C.GL_AMBIENT: "ambient", C.GL_DIFFUSE: "diffuse", C.GL_SPECULAR: "specular"}
_SCALAR_LIGHT_PNAMES = (C.GL_SPOT_EXPONENT, C.GL_SPOT_CUTOFF, C.GL_CONSTANT_ATTENUATION,
                        C.GL_LINEAR_ATTENUATION, C.GL_QUADRATIC_ATTENUATION)
_MATERIAL_ATTRS = {C.GL_AMBIENT: (V.M_AMB,), C.GL_DIFFUSE: (V.M_DIF,), C.GL_SPECULAR: (V.M_SPEC,),
                   C.GL_EMISSION: (V.M_EMIS,), C.GL_SHININESS: (V.M_SHIN,),
                   C.GL_AMBIENT_AND_DIFFUSE: (V.M_AMB, V.M_DIF)}
_FACES = {C.GL_FRONT: (0,), C.GL_BACK: (1,), C.GL_FRONT_AND_BACK: (0, 1)}
_warned_position3 = False


def _light(c, light, func, args):
    i = light - C.GL_LIGHT0 if isinstance(light, (int, np.integer)) else -1
    if not 0 <= i < 8:
        gl_error(c, C.GL_INVALID_ENUM, func, args)
        return None
    return c.lights[i]


def _set_light(func, light, pname, params, scalar_only):
    c = ctx()
    args = (light, pname, params)
    if not outside_begin_end(c, func, args):
        return
    l = _light(c, light, func, args)
    if l is None:
        return
    p = _params(params, scalar_only)
    if p.size == 0:
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    m = c.modelview.m
    if pname in _COLOR_PNAMES:
        setattr(l, _COLOR_PNAMES[pname], as_float4(p, (0.0, 0.0, 0.0, 1.0)))
    elif pname == C.GL_POSITION:
        if p.size == 3:
            _warn_position3()
        P = as_float4(p, (0.0, 0.0, 0.0, 0.0))   # a 3-element position: w = 0 (see README)
        l.eye_position = np.array([m[j] * P[0] + m[4 + j] * P[1] + m[8 + j] * P[2] + m[12 + j] * P[3]
                                   for j in range(4)], f32)
    elif pname == C.GL_SPOT_DIRECTION:
        d = as_float4(p, (0.0, 0.0, 0.0, 0.0))
        l.spot_direction = np.array([d[0] * m[j] + d[1] * m[4 + j] + d[2] * m[8 + j] for j in range(3)], f32)
    elif pname == C.GL_SPOT_EXPONENT:
        if p[0] < 0.0 or p[0] > 128.0:
            return gl_error(c, C.GL_INVALID_VALUE, func, args)
        l.spot_exponent = f32(p[0])
    elif pname == C.GL_SPOT_CUTOFF:
        if (p[0] < 0.0 or p[0] > 90.0) and p[0] != 180.0:
            return gl_error(c, C.GL_INVALID_VALUE, func, args)
        l.spot_cutoff = f32(p[0])
    elif pname in (C.GL_CONSTANT_ATTENUATION, C.GL_LINEAR_ATTENUATION, C.GL_QUADRATIC_ATTENUATION):
        if p[0] < 0.0:
            return gl_error(c, C.GL_INVALID_VALUE, func, args)
        att = l.attenuation.copy()       # (a new array: Light.packed() sees the change)
        att[pname - C.GL_CONSTANT_ATTENUATION] = p[0]
        l.attenuation = att
    else:
        return gl_error(c, C.GL_INVALID_ENUM, func, args)


def _params(params, scalar_only):
    """The float parameters; the scalar entry points (glLightf, glMaterialf, glLightModelf)
    pass (param, 0, 0, 0), as Mesa's _mesa_Lightf/_mesa_Materialf do, whatever the pname."""
    p = as_array(params, np.float32)
    if scalar_only and p.size:
        return np.array([p[0], 0.0, 0.0, 0.0], np.float32)
    return p


def _warn_position3():
    global _warned_position3
    if not _warned_position3:
        _warned_position3 = True
        warnings.warn("glLightfv(GL_POSITION) given 3 values: pyfixedgl takes w = 0, a directional "
                      "light (what PyOpenGL + Mesa were seen to do; real GL reads past the array)",
                      stacklevel=3)


def glLightfv(light, pname, params): _set_light(glLightfv, light, pname, params, False)
def glLightf(light, pname, param): _set_light(glLightf, light, pname, param, True)


def glLightiv(light, pname, params):
    _set_light(glLightiv, light, pname, as_array(params, np.float64), False)


def glLighti(light, pname, param): _set_light(glLighti, light, pname, param, True)


def glGetLightfv(light, pname):
    return _get_light(glGetLightfv, light, pname)


def _get_light(func, light, pname):
    c = ctx()
    l = _light(c, light, func, (light, pname))
    if l is None:
        return None
    if pname in _COLOR_PNAMES:
        return getattr(l, _COLOR_PNAMES[pname]).astype(np.float32)
    if pname == C.GL_POSITION:
        return l.eye_position.astype(np.float32)
    if pname == C.GL_SPOT_DIRECTION:
        return l.spot_direction.astype(np.float32)
    # one-value queries come back as a float32 scalar, as PyOpenGL returns them
    if pname == C.GL_SPOT_EXPONENT:
        return np.float32(l.spot_exponent)
    if pname == C.GL_SPOT_CUTOFF:
        return np.float32(l.spot_cutoff)
    if pname in (C.GL_CONSTANT_ATTENUATION, C.GL_LINEAR_ATTENUATION, C.GL_QUADRATIC_ATTENUATION):
        return np.float32(l.attenuation[pname - C.GL_CONSTANT_ATTENUATION])
    gl_error(c, C.GL_INVALID_ENUM, func, (light, pname))


def _set_material(func, face, pname, params, scalar_only):
    c = ctx()
    args = (face, pname, params)
    if face not in _FACES:
        return gl_error(c, C.GL_INVALID_ENUM, func, args)
    if pname not in _MATERIAL_ATTRS:
        return gl_error(c, C.GL_INVALID_ENUM, func, args)
    p = _params(params, scalar_only)
    if p.size == 0:
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    if pname == C.GL_SHININESS:
        if p[0] < 0.0 or p[0] > 128.0:
            return gl_error(c, C.GL_INVALID_VALUE, func, args)
        value = np.array([p[0], 0, 0, 0], f32)
    elif p.size == 4 and p.base is None:
        value = p       # a fresh array of its own (not a view of the caller's): kept as is
    else:
        value = as_float4(p, (0.0, 0.0, 0.0, 1.0))
    # vbo: attributes tracked by GL_COLOR_MATERIAL ignore glMaterial
    tracked = c.color_material_mask() if c.color_material else 0
    tracked_faces = c.color_material_faces() if tracked else 0
    b = c.batch
    if b is None:
        # outside Begin/End a material change is a state change: buffered batches are drawn
        # with the material they had (each batch keeps its own: Context.close_segment), and
        # derived state is recomputed
        if c.pending is not None:
            c.close_segment()
        c.state_serial += 1
    else:
        b.mats.append(c.material.copy())
        b.mat_runs.append((b.vertex_count(), len(b.mats) - 1))
        mat = b.mats[-1]
    for f in _FACES[face]:
        for attr in _MATERIAL_ATTRS[pname]:
            if tracked & (1 << attr) and tracked_faces & (1 << f):
                continue
            c.material[f, attr] = value
            if b is not None:
                mat[f, attr] = value
            else:
                c.pending_material[(f, attr)] = value


def _materialfv(face, pname, params): _set_material(glMaterialfv, face, pname, params, False)


_materialfv.__name__ = _materialfv.__qualname__ = "glMaterialfv"
_MATERIALFV = _lists.compiled(_materialfv)       # (recorded while a list is compiled)
# (face, colour pname) -> the (face, attribute) slots it sets
_COLOR_SLOTS = {(face, pname): tuple((f, a) for f in _FACES[face] for a in _MATERIAL_ATTRS[pname])
                for face in _FACES for pname in (C.GL_AMBIENT, C.GL_DIFFUSE, C.GL_SPECULAR, C.GL_EMISSION,
                                                 C.GL_AMBIENT_AND_DIFFUSE)}


def glMaterialfv(face, pname, params):
    """The common case written out (lecture code sets a colour between every two
    objects): a colour pname given four floats as a list, tuple or float32 array, outside
    Begin/End, no list compiled, no GL_COLOR_MATERIAL; the rest is _set_material's.
    This records itself (GL/__init__.py _NOT_COMPILED)."""
    c = _context._current
    slots = _COLOR_SLOTS.get((face, pname))
    if slots is None or c is None or c.batch is not None or c.list_ops is not None or c.color_material:
        return _MATERIALFV(face, pname, params)
    t = type(params)
    if (t is list or t is tuple) and len(params) == 4:
        try:
            value = np.fromiter(params, f32, 4)
        except (TypeError, ValueError):
            return _MATERIALFV(face, pname, params)
    elif t is np.ndarray and params.dtype == f32 and params.shape == (4,):
        value = params.copy()
    else:
        return _MATERIALFV(face, pname, params)
    if c.pending is not None:
        c.close_segment()
    c.state_serial += 1
    material, pending = c.material, c.pending_material
    for slot in slots:
        material[slot] = value
        pending[slot] = value
def glMaterialf(face, pname, param): _set_material(glMaterialf, face, pname, param, True)
def glMaterialiv(face, pname, params): _set_material(glMaterialiv, face, pname, params, False)
def glMateriali(face, pname, param): _set_material(glMateriali, face, pname, param, True)


def glMaterial(face, pname, *args):
    """PyOpenGL's glMaterial: f for one number, fv otherwise (recorded by glMaterialfv)."""
    if len(args) == 1:
        return glMaterialfv(face, pname, args[0])
    return glMaterialfv(face, pname, args)


def glGetMaterialfv(face, pname):
    return _get_material(glGetMaterialfv, face, pname)


def _get_material(func, face, pname):
    c = ctx()
    c.flush_current()
    if face not in (C.GL_FRONT, C.GL_BACK) or pname not in _MATERIAL_ATTRS \
            or pname == C.GL_AMBIENT_AND_DIFFUSE:
        return gl_error(c, C.GL_INVALID_ENUM, func, (face, pname))
    f = 0 if face == C.GL_FRONT else 1
    attr = _MATERIAL_ATTRS[pname][0]
    v = c.material[f, attr].astype(np.float32)
    return np.float32(v[0]) if pname == C.GL_SHININESS else v


def _set_light_model(func, pname, params, scalar_only=False):
    c = ctx()
    args = (pname, params)
    if not outside_begin_end(c, func, args):
        return
    p = _params(params, scalar_only)
    if p.size == 0:
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    if pname == C.GL_LIGHT_MODEL_AMBIENT:
        c.light_model_ambient = as_float4(p, (0.0, 0.0, 0.0, 1.0))
    elif pname == C.GL_LIGHT_MODEL_LOCAL_VIEWER:
        c.light_model_local_viewer = bool(p[0] != 0.0)
    elif pname == C.GL_LIGHT_MODEL_TWO_SIDE:
        c.light_model_two_side = bool(p[0] != 0.0)
    elif pname == C.GL_LIGHT_MODEL_COLOR_CONTROL:
        # light.c compares the float exactly: params[0] == (GLfloat) GL_SINGLE_COLOR
        if p[0] == np.float32(C.GL_SINGLE_COLOR):
            c.light_model_color_control = C.GL_SINGLE_COLOR
        elif p[0] == np.float32(C.GL_SEPARATE_SPECULAR_COLOR):
            c.light_model_color_control = C.GL_SEPARATE_SPECULAR_COLOR
        else:
            return gl_error(c, C.GL_INVALID_ENUM, func, args)
    else:
        return gl_error(c, C.GL_INVALID_ENUM, func, args)


def glLightModelfv(pname, params): _set_light_model(glLightModelfv, pname, params)
def glLightModelf(pname, param): _set_light_model(glLightModelf, pname, param, True)


def glLightModeliv(pname, params):
    _set_light_model(glLightModeliv, pname, as_array(params, np.float64))


def glLightModeli(pname, param): _set_light_model(glLightModeli, pname, param, True)


def glColorMaterial(face, mode):
    c = ctx()
    args = (face, mode)
    if not outside_begin_end(c, glColorMaterial, args):
        return
    if face not in _FACES or mode not in _MATERIAL_ATTRS or mode == C.GL_SHININESS:
        return gl_error(c, C.GL_INVALID_ENUM, glColorMaterial, args)
    c.color_material_face = face
    c.color_material_mode = mode
    if c.color_material:
        c.apply_color_material(np.array(c.current_color, np.float32))


def glShadeModel(mode):
    c = ctx()
    if c.shade_model == mode and not c.in_begin_end:
        return          # light.c: same model, no flush
    if not outside_begin_end(c, glShadeModel, (mode,)):
        return
    if mode not in (C.GL_FLAT, C.GL_SMOOTH):
        return gl_error(c, C.GL_INVALID_ENUM, glShadeModel, (mode,))
    c.shade_model = mode


def _float_to_int(v):
    """Mesa's FLOAT_TO_INT of a colour, (GLint)(2147483647.0 * f): truncated (measured:
    0.5 reads 1073741823, the float 0.2 reads 429496735); out of range the x86
    conversion's INT_MIN."""
    v = np.trunc(np.asarray(v, np.float64) * 2147483647.0)
    return np.where((v >= -2147483648.0) & (v <= 2147483647.0), v, -2147483648.0)


def _as_int(v):
    v = np.asarray(v)
    return v.astype(np.int32) if v.ndim else np.int32(v)


def glGetLightiv(light, pname):
    """light.c _mesa_GetLightiv: the colours through FLOAT_TO_INT, everything else cast to
    GLint, truncated (measured: a position 1.5, 2.5, -3.5 reads 1, 2, -3; a cutoff of 30.6
    reads 30)."""
    v = _get_light(glGetLightiv, light, pname)
    if v is None:
        return None
    return _as_int(_float_to_int(v) if pname in _COLOR_PNAMES else np.trunc(np.asarray(v, np.float64)))


def glGetMaterialiv(face, pname):
    """light.c _mesa_GetMaterialiv: the colours through FLOAT_TO_INT, the shininess rounded
    to nearest (measured: 20.7 reads 21)."""
    v = _get_material(glGetMaterialiv, face, pname)
    if v is None:
        return None
    if pname == C.GL_SHININESS:
        return np.int32(np.floor(np.float64(v) + 0.5))
    return _as_int(_float_to_int(v))


glLight = glLightfv
glLightModel = glLightModelfv
glGetLight = glGetLightfv
glGetMaterial = glGetMaterialfv
