"""Enables and rasterisation / per-fragment state (GL 1.5 spec 3, 4), glClear, glFlush."""
import numpy as np

from .. import constants as C
from .._coerce import as_array
from ._common import ctx, gl_error, outside_begin_end

# glEnable capabilities that map onto a context attribute
_CAP_ATTRS = {
    C.GL_LIGHTING: "lighting", C.GL_NORMALIZE: "normalize", C.GL_RESCALE_NORMAL: "rescale_normal",
    C.GL_COLOR_MATERIAL: "color_material", C.GL_CULL_FACE: "cull_face", C.GL_DEPTH_TEST: "depth_test",
    C.GL_BLEND: "blend", C.GL_ALPHA_TEST: "alpha_test", C.GL_SCISSOR_TEST: "scissor_test",
    C.GL_STENCIL_TEST: "stencil_test",
}
# capabilities GL 1.x knows that do not change pixels here yet (state is kept and queried)
_UNIT_CAPS = (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_CUBE_MAP, C.GL_TEXTURE_3D, C.GL_TEXTURE_GEN_S,
              C.GL_TEXTURE_GEN_T,
              C.GL_TEXTURE_GEN_R, C.GL_TEXTURE_GEN_Q)
MAX_TEXTURE_UNITS = 8      # (api/multitexture.py)
_OTHER_CAPS = (
    C.GL_DITHER, C.GL_POINT_SMOOTH, C.GL_LINE_SMOOTH, C.GL_POLYGON_SMOOTH, C.GL_LINE_STIPPLE,
    C.GL_POLYGON_STIPPLE, C.GL_POLYGON_OFFSET_FILL, C.GL_POLYGON_OFFSET_LINE, C.GL_POLYGON_OFFSET_POINT,
    C.GL_FOG, C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_CUBE_MAP, C.GL_TEXTURE_3D, C.GL_COLOR_LOGIC_OP,
    C.GL_INDEX_LOGIC_OP, C.GL_AUTO_NORMAL, C.GL_MAP1_VERTEX_3, C.GL_MAP1_VERTEX_4, C.GL_MAP2_VERTEX_3,
    C.GL_MAP2_VERTEX_4, C.GL_MAP1_COLOR_4, C.GL_MAP2_COLOR_4, C.GL_MAP1_NORMAL, C.GL_MAP2_NORMAL,
    C.GL_MAP1_TEXTURE_COORD_1, C.GL_MAP1_TEXTURE_COORD_2, C.GL_MAP1_TEXTURE_COORD_3,
    C.GL_MAP1_TEXTURE_COORD_4, C.GL_MAP2_TEXTURE_COORD_1, C.GL_MAP2_TEXTURE_COORD_2,
    C.GL_MAP2_TEXTURE_COORD_3, C.GL_MAP2_TEXTURE_COORD_4, C.GL_MAP1_INDEX, C.GL_MAP2_INDEX,
    C.GL_TEXTURE_GEN_S, C.GL_TEXTURE_GEN_T, C.GL_TEXTURE_GEN_R, C.GL_TEXTURE_GEN_Q, C.GL_MULTISAMPLE,
    C.GL_SAMPLE_ALPHA_TO_COVERAGE, C.GL_SAMPLE_ALPHA_TO_ONE, C.GL_SAMPLE_COVERAGE, C.GL_COLOR_SUM,
    C.GL_POINT_SPRITE,
    # GL 3.2 seamless cube map filtering: llvmpipe filters cube maps across faces with it
    # on or off (measured on libosmesa6: the same pixels), so it is state only
    C.GL_TEXTURE_CUBE_MAP_SEAMLESS,
)
_CLIENT_STATES = (C.GL_VERTEX_ARRAY, C.GL_NORMAL_ARRAY, C.GL_COLOR_ARRAY, C.GL_INDEX_ARRAY,
                  C.GL_TEXTURE_COORD_ARRAY, C.GL_EDGE_FLAG_ARRAY, C.GL_SECONDARY_COLOR_ARRAY,
                  C.GL_FOG_COORD_ARRAY)
_COMPARE_FUNCS = (C.GL_NEVER, C.GL_LESS, C.GL_EQUAL, C.GL_LEQUAL, C.GL_GREATER, C.GL_NOTEQUAL,
                  C.GL_GEQUAL, C.GL_ALWAYS)
# (GL 1.4 adds the constant-colour factors to both sides; Mesa's blend.c legal_src_factor /
# legal_dst_factor take GL_SRC_ALPHA_SATURATE as a destination factor too on desktop GL)
_BLEND_SRC = (C.GL_ZERO, C.GL_ONE, C.GL_DST_COLOR, C.GL_ONE_MINUS_DST_COLOR, C.GL_SRC_ALPHA,
              C.GL_ONE_MINUS_SRC_ALPHA, C.GL_DST_ALPHA, C.GL_ONE_MINUS_DST_ALPHA, C.GL_SRC_ALPHA_SATURATE,
              C.GL_SRC_COLOR, C.GL_ONE_MINUS_SRC_COLOR, C.GL_CONSTANT_COLOR, C.GL_ONE_MINUS_CONSTANT_COLOR,
              C.GL_CONSTANT_ALPHA, C.GL_ONE_MINUS_CONSTANT_ALPHA)
_BLEND_EQUATIONS = (C.GL_FUNC_ADD, C.GL_FUNC_SUBTRACT, C.GL_FUNC_REVERSE_SUBTRACT, C.GL_MIN, C.GL_MAX)
_BLEND_DST = _BLEND_SRC
_STENCIL_OPS = (C.GL_KEEP, C.GL_ZERO, C.GL_REPLACE, C.GL_INCR, C.GL_DECR, C.GL_INVERT, C.GL_INCR_WRAP,
                C.GL_DECR_WRAP)


def _set_cap(func, cap, value):
    c = ctx()
    if c.in_begin_end:
        return gl_error(c, C.GL_INVALID_OPERATION, func, (cap,))
    if cap in _UNIT_CAPS and c.texture_units is not None and c.texture_units.active >= MAX_TEXTURE_UNITS:
        # enable.c on a unit past the fixed-function ones (measured): a texture target is
        # ignored without an error, a texgen enable is GL_INVALID_OPERATION
        if cap in _UNIT_CAPS[4:]:
            gl_error(c, C.GL_INVALID_OPERATION, func, (cap,))
        return
    if _cap_known(cap) and _cap_value(c, cap) == value:
        return          # enable.c: no change, no FLUSH_VERTICES (buffered batches keep merging)
    outside_begin_end(c, func, (cap,))
    if cap in _CAP_ATTRS:
        setattr(c, _CAP_ATTRS[cap], value)
        if cap == C.GL_COLOR_MATERIAL and value:
            c.apply_color_material(np.array(c.current_color, np.float32))   # enable.c
    elif C.GL_LIGHT0 <= cap < C.GL_LIGHT0 + 8:
        c.lights[cap - C.GL_LIGHT0].enabled = value
    elif C.GL_CLIP_PLANE0 <= cap < C.GL_CLIP_PLANE0 + 8:
        c.clip_plane_enabled[cap - C.GL_CLIP_PLANE0] = value
    elif cap in _OTHER_CAPS:
        c.caps[cap] = value
    else:
        gl_error(c, C.GL_INVALID_ENUM, func, (cap,))


def glEnable(cap): _set_cap(glEnable, cap, True)
def glDisable(cap): _set_cap(glDisable, cap, False)


def _cap_known(cap):
    return (cap in _CAP_ATTRS or C.GL_LIGHT0 <= cap < C.GL_LIGHT0 + 8
            or C.GL_CLIP_PLANE0 <= cap < C.GL_CLIP_PLANE0 + 8 or cap in _OTHER_CAPS)


def glIsEnabled(cap):
    c = ctx()
    return _cap_value(c, cap)


def _cap_value(c, cap):
    if cap in _CAP_ATTRS:
        return bool(getattr(c, _CAP_ATTRS[cap]))
    if C.GL_LIGHT0 <= cap < C.GL_LIGHT0 + 8:
        return c.lights[cap - C.GL_LIGHT0].enabled
    if C.GL_CLIP_PLANE0 <= cap < C.GL_CLIP_PLANE0 + 8:
        return c.clip_plane_enabled[cap - C.GL_CLIP_PLANE0]
    if cap in _OTHER_CAPS:
        return bool(c.caps.get(cap, cap in (C.GL_DITHER, C.GL_MULTISAMPLE)))
    if cap in _CLIENT_STATES:
        return bool(getattr(c, "client_state", {}).get(cap, False))
    gl_error(c, C.GL_INVALID_ENUM, glIsEnabled, (cap,))
    return False


def _simple(func, args, check, apply):
    c = ctx()
    if not outside_begin_end(c, func, args):
        return
    err = check(*args)
    if err:
        return gl_error(c, err, func, args)
    apply(c, *args)


def glDepthFunc(func):
    _simple(glDepthFunc, (func,), lambda f: 0 if f in _COMPARE_FUNCS else C.GL_INVALID_ENUM,
            lambda c, f: setattr(c, "depth_func", f))


def glAlphaFunc(func, ref):
    def apply(c, f, r):
        c.alpha_func = f
        c.alpha_ref = float(np.float32(min(max(float(r), 0.0), 1.0)))
    _simple(glAlphaFunc, (func, ref), lambda f, r: 0 if f in _COMPARE_FUNCS else C.GL_INVALID_ENUM, apply)


def glDepthMask(flag):
    _simple(glDepthMask, (flag,), lambda f: 0, lambda c, f: setattr(c, "depth_mask", bool(f)))


def glBlendFunc(sfactor, dfactor):
    """GL 1.4 4.1.8: the same factors for rgb and alpha."""
    _blend_func(glBlendFunc, (sfactor, dfactor), sfactor, dfactor, sfactor, dfactor)


def glBlendFuncSeparate(srcRGB, dstRGB, srcAlpha, dstAlpha):
    """GL 1.4 4.1.8: rgb and alpha factors of their own."""
    _blend_func(glBlendFuncSeparate, (srcRGB, dstRGB, srcAlpha, dstAlpha), srcRGB, dstRGB, srcAlpha, dstAlpha)


def _blend_func(func, args, s, d, sa, da):
    def apply(c, *_):
        c.blend_src, c.blend_dst, c.blend_src_alpha, c.blend_dst_alpha = s, d, sa, da
    _simple(func, args, lambda *_: 0 if (s in _BLEND_SRC and d in _BLEND_DST and sa in _BLEND_SRC
                                         and da in _BLEND_DST) else C.GL_INVALID_ENUM, apply)


def glBlendEquationSeparate(modeRGB, modeAlpha):
    """GL 2.0 4.1.8 (GL 1.4's glBlendEquation for rgb and alpha apart)."""
    _blend_equation(glBlendEquationSeparate, (modeRGB, modeAlpha), modeRGB, modeAlpha)


def glBlendEquation(mode):
    """GL 1.4 4.1.8 (ARB_imaging): the equation of rgb and alpha."""
    _blend_equation(glBlendEquation, (mode,), mode, mode)


def _blend_equation(func, args, rgb, alpha):
    def apply(c, *_):
        c.blend_equation_rgb, c.blend_equation_alpha = rgb, alpha
    _simple(func, args, lambda *_: 0 if rgb in _BLEND_EQUATIONS and alpha in _BLEND_EQUATIONS
            else C.GL_INVALID_ENUM, apply)


def glBlendColor(red, green, blue, alpha):
    """GL 1.4 4.1.8: the constant colour, clamped to [0, 1] when it is specified (as the
    fixed-point colour buffer has it; Mesa returns it clamped from glGet)."""
    def apply(c, *rgba):
        c.blend_color = tuple(float(np.float32(min(max(float(v), 0.0), 1.0))) for v in rgba)
    _simple(glBlendColor, (red, green, blue, alpha), lambda *rgba: 0, apply)


def glStencilFunc(func, ref, mask):
    """GL 1.5 4.1.5: ref and mask kept as given (the ref is clamped to the buffer's range
    where it is used and queried, Context.stencil_ref_clamped)."""
    def apply(c, f, r, m):
        c.stencil_func, c.stencil_ref, c.stencil_value_mask = f, int(r), int(m) & 0xFFFFFFFF
    _simple(glStencilFunc, (func, ref, mask), lambda f, r, m: 0 if f in _COMPARE_FUNCS else C.GL_INVALID_ENUM,
            apply)


def glStencilOp(fail, zfail, zpass):
    _simple(glStencilOp, (fail, zfail, zpass),
            lambda *ops: 0 if all(op in _STENCIL_OPS for op in ops) else C.GL_INVALID_ENUM,
            lambda c, *ops: setattr(c, "stencil_ops", tuple(int(op) for op in ops)))


def glStencilMask(mask):
    _simple(glStencilMask, (mask,), lambda m: 0,
            lambda c, m: setattr(c, "stencil_writemask", int(m) & 0xFFFFFFFF))


def glClearStencil(s):
    _simple(glClearStencil, (s,), lambda v: 0, lambda c, v: setattr(c, "clear_stencil", int(v)))


def glPolygonOffset(factor, units):
    _simple(glPolygonOffset, (factor, units), lambda f, u: 0,
            lambda c, f, u: setattr(c, "polygon_offset", (float(np.float32(f)), float(np.float32(u)))))


def glLogicOp(opcode):
    _simple(glLogicOp, (opcode,), lambda op: 0 if 0x1500 <= op <= 0x150F else C.GL_INVALID_ENUM,
            lambda c, op: setattr(c, "logic_op", int(op)))


def glColorMask(r, g, b, a):
    _simple(glColorMask, (r, g, b, a), lambda *v: 0,
            lambda c, *v: setattr(c, "color_mask", tuple(bool(x) for x in v)))


def glScissor(x, y, width, height):
    _simple(glScissor, (x, y, width, height), lambda x, y, w, h: C.GL_INVALID_VALUE if (w < 0 or h < 0) else 0,
            lambda c, *v: setattr(c, "scissor_box", tuple(int(t) for t in v)))


def glClearColor(r, g, b, a):
    _simple(glClearColor, (r, g, b, a), lambda *v: 0,
            lambda c, *v: setattr(c, "clear_color", tuple(float(np.float32(t)) for t in v)))


def glSampleCoverage(value, invert):
    """GL 1.3 4.1.3: the value clamped to [0, 1] (measured: 1.5 reads 1.0, -1.5 reads 0.0);
    with no multisample buffer (GL_SAMPLE_BUFFERS 0, as on llvmpipe here) nothing drawn
    depends on it."""
    _simple(glSampleCoverage, (value, invert), lambda v, i: 0,
            lambda c, v, i: setattr(c, "sample_coverage", (min(max(float(np.float32(v)), 0.0), 1.0), bool(i))))


def glClearDepth(depth):
    _simple(glClearDepth, (depth,), lambda d: 0,
            lambda c, d: setattr(c, "clear_depth", min(max(float(d), 0.0), 1.0)))


def glCullFace(mode):
    _simple(glCullFace, (mode,),
            lambda m: 0 if m in (C.GL_FRONT, C.GL_BACK, C.GL_FRONT_AND_BACK) else C.GL_INVALID_ENUM,
            lambda c, m: setattr(c, "cull_face_mode", m))


def glFrontFace(mode):
    _simple(glFrontFace, (mode,), lambda m: 0 if m in (C.GL_CW, C.GL_CCW) else C.GL_INVALID_ENUM,
            lambda c, m: setattr(c, "front_face", m))


def glPolygonMode(face, mode):
    def apply(c, f, m):
        if f in (C.GL_FRONT, C.GL_FRONT_AND_BACK):
            c.polygon_mode[0] = m
        if f in (C.GL_BACK, C.GL_FRONT_AND_BACK):
            c.polygon_mode[1] = m

    def check(f, m):
        if f not in (C.GL_FRONT, C.GL_BACK, C.GL_FRONT_AND_BACK) or m not in (C.GL_POINT, C.GL_LINE, C.GL_FILL):
            return C.GL_INVALID_ENUM
        return 0
    _simple(glPolygonMode, (face, mode), check, apply)


def glLineStipple(factor, pattern):
    """GL 1.5 §3.4.2: the factor is clamped to [1, 256]; the pattern's low 16 bits are used."""
    _simple(glLineStipple, (factor, pattern), lambda f, p: 0,
            lambda c, f, p: setattr(c, "line_stipple", (min(max(int(f), 1), 256), int(p) & 0xFFFF)))


def glPointSize(size):
    _simple(glPointSize, (size,), lambda s: C.GL_INVALID_VALUE if s <= 0 else 0,
            lambda c, s: setattr(c, "point_size", float(np.float32(s))))


def _point_parameter(func, pname, params):
    """GL 1.4 3.3 (Mesa point.c _mesa_PointParameterfv): the limits and the threshold
    must not be negative (GL_INVALID_VALUE); the attenuation takes any three numbers (a
    scalar call sets (param, 0, 0)); the sprite origin is GL_LOWER_LEFT or GL_UPPER_LEFT."""
    c = ctx()
    args = (pname, params)
    if not outside_begin_end(c, func, args):
        return
    p = np.zeros(3, np.float64)
    v = as_array(params, np.float64).ravel()[:3]
    p[:v.size] = v
    p = p.astype(np.float32)
    v = float(p[0])
    if pname == C.GL_POINT_DISTANCE_ATTENUATION:
        c.point_attenuation = tuple(float(x) for x in p)
    elif pname in _POINT_LIMITS:
        if v < 0.0:
            return gl_error(c, C.GL_INVALID_VALUE, func, args)
        setattr(c, _POINT_LIMITS[pname], v)
    elif pname == C.GL_POINT_SPRITE_COORD_ORIGIN:
        if v not in (C.GL_LOWER_LEFT, C.GL_UPPER_LEFT):
            return gl_error(c, C.GL_INVALID_VALUE, func, args)
        c.point_sprite_coord_origin = int(v)
    else:
        gl_error(c, C.GL_INVALID_ENUM, func, args)


_POINT_LIMITS = {C.GL_POINT_SIZE_MIN: "point_size_min", C.GL_POINT_SIZE_MAX: "point_size_max",
                 C.GL_POINT_FADE_THRESHOLD_SIZE: "point_fade_threshold"}


def glPointParameterf(pname, param): _point_parameter(glPointParameterf, pname, [param])
def glPointParameteri(pname, param): _point_parameter(glPointParameteri, pname, [param])
def glPointParameterfv(pname, params): _point_parameter(glPointParameterfv, pname, params)
def glPointParameteriv(pname, params):
    """Compiled into a display list, it keeps its first value only: Mesa's dlist.c
    save_PointParameteriv stores (params[0], 0, 0) (measured: [3, 0, 1] in a list sets the
    attenuation to (3, 0, 0), executed as well as replayed), so it records itself."""
    c = ctx()
    if getattr(c, "list_ops", None) is not None and c.batch is None:
        from .lists import compiled
        v = as_array(params, np.float64).ravel()
        return compiled(glPointParameterfv)(pname, [v[0] if v.size else 0.0, 0.0, 0.0])
    _point_parameter(glPointParameteriv, pname, params)


def glLineWidth(width):
    _simple(glLineWidth, (width,), lambda w: C.GL_INVALID_VALUE if w <= 0 else 0,
            lambda c, w: setattr(c, "line_width", float(np.float32(w))))


_HINT_TARGETS = (C.GL_PERSPECTIVE_CORRECTION_HINT, C.GL_POINT_SMOOTH_HINT, C.GL_LINE_SMOOTH_HINT,
                 C.GL_POLYGON_SMOOTH_HINT, C.GL_FOG_HINT)


def glHint(target, mode):
    _simple(glHint, (target, mode),
            lambda t, m: C.GL_INVALID_ENUM if (t not in _HINT_TARGETS or
                                               m not in (C.GL_FASTEST, C.GL_NICEST, C.GL_DONT_CARE)) else 0,
            lambda c, t, m: c.hints.__setitem__(t, m))


def glPixelStorei(pname, param):
    def check(p, v):
        if p not in (C.GL_PACK_ALIGNMENT, C.GL_UNPACK_ALIGNMENT):
            return 0 if p in (C.GL_PACK_ROW_LENGTH, C.GL_UNPACK_ROW_LENGTH, C.GL_PACK_SWAP_BYTES,
                              C.GL_UNPACK_SWAP_BYTES, C.GL_PACK_LSB_FIRST, C.GL_UNPACK_LSB_FIRST,
                              C.GL_PACK_SKIP_ROWS, C.GL_PACK_SKIP_PIXELS, C.GL_UNPACK_SKIP_ROWS,
                              C.GL_UNPACK_SKIP_PIXELS, C.GL_PACK_IMAGE_HEIGHT, C.GL_PACK_SKIP_IMAGES,
                              C.GL_UNPACK_IMAGE_HEIGHT, C.GL_UNPACK_SKIP_IMAGES) else C.GL_INVALID_ENUM
        return 0 if int(v) in (1, 2, 4, 8) else C.GL_INVALID_VALUE

    def apply(c, p, v):
        if p == C.GL_PACK_ALIGNMENT:
            c.pack_alignment = int(v)
        elif p == C.GL_UNPACK_ALIGNMENT:
            c.unpack_alignment = int(v)
    _simple(glPixelStorei, (pname, param), check, apply)


glPixelStoref = glPixelStorei


def glClear(mask):
    c = ctx()
    if not outside_begin_end(c, glClear, (mask,), changes_state=False):
        return
    allowed = C.GL_COLOR_BUFFER_BIT | C.GL_DEPTH_BUFFER_BIT | C.GL_STENCIL_BUFFER_BIT | C.GL_ACCUM_BUFFER_BIT
    if int(mask) & ~allowed:
        return gl_error(c, C.GL_INVALID_VALUE, glClear, (mask,))
    color = c.clear_color if mask & C.GL_COLOR_BUFFER_BIT else None
    if color is not None:
        color = tuple(min(max(v, 0.0), 1.0) for v in color)
    depth = c.clear_depth if mask & C.GL_DEPTH_BUFFER_BIT and c.depth_mask else None
    stencil = c.clear_stencil if mask & C.GL_STENCIL_BUFFER_BIT else None
    scissor = tuple(c.scissor_box) if c.scissor_test else None
    if mask & C.GL_ACCUM_BUFFER_BIT:
        from .accum import clear as clear_accum
        clear_accum(c)
    if color is None and depth is None and stencil is None:
        return
    c.fb.clear(color, depth, scissor, c.fb.write_mask(c.color_mask), stencil, c.stencil_writemask)


def glFlush():
    c = ctx()
    if outside_begin_end(c, glFlush, changes_state=False):
        c.fb.flush()        # the triangle draws queued for rasterisation (pipeline/raster.py)


def glFinish():
    c = ctx()
    if outside_begin_end(c, glFinish, changes_state=False):
        c.fb.flush()
