"""State queries (GL 1.5 spec 6): glGet*, glGetError, glGetString, glReadPixels.

Returns as PyOpenGL: glGet*v give numpy arrays (a scalar state gives a 0-d-like scalar
as PyOpenGL does for size-1 queries), glGetString bytes, glReadPixels bytes for
GL_UNSIGNED_BYTE and a (height, width, components) float32 array for GL_FLOAT.
"""
import numpy as np

from .. import constants as C
from ..framebuffer import depth_max
from ..pipeline import pixel_transfer as _PT
from ._common import ctx, gl_error, gl_time, outside_begin_end
from .state import _CAP_ATTRS, _OTHER_CAPS, glIsEnabled

VENDOR = b"pyfixedgl"
RENDERER = b"pyfixedgl Numba software rasterizer (llvmpipe-exact)"
VERSION = b"1.5 pyfixedgl 0.1.0"


def _mat(c, mode):
    return c.stacks[mode][-1].m.astype(np.float64).reshape(4, 4)   # PyOpenGL returns (4, 4)


# pname -> (function of the context giving a sequence of numbers, is_color)
_GETTERS = {
    C.GL_MODELVIEW_MATRIX: lambda c: _mat(c, C.GL_MODELVIEW),
    C.GL_PROJECTION_MATRIX: lambda c: _mat(c, C.GL_PROJECTION),
    C.GL_TEXTURE_MATRIX: lambda c: _mat(c, C.GL_TEXTURE),
    C.GL_TRANSPOSE_MODELVIEW_MATRIX: lambda c: _mat(c, C.GL_MODELVIEW).T,
    C.GL_TRANSPOSE_PROJECTION_MATRIX: lambda c: _mat(c, C.GL_PROJECTION).T,
    C.GL_TRANSPOSE_TEXTURE_MATRIX: lambda c: _mat(c, C.GL_TEXTURE).T,
    C.GL_MATRIX_MODE: lambda c: [c.matrix_mode],
    C.GL_MODELVIEW_STACK_DEPTH: lambda c: [len(c.stacks[C.GL_MODELVIEW])],
    C.GL_PROJECTION_STACK_DEPTH: lambda c: [len(c.stacks[C.GL_PROJECTION])],
    C.GL_TEXTURE_STACK_DEPTH: lambda c: [len(c.stacks[C.GL_TEXTURE])],
    C.GL_MAX_MODELVIEW_STACK_DEPTH: lambda c: [32],
    C.GL_MAX_PROJECTION_STACK_DEPTH: lambda c: [32],
    C.GL_MAX_TEXTURE_STACK_DEPTH: lambda c: [10],
    C.GL_MAX_LIGHTS: lambda c: [8],
    C.GL_MAX_CLIP_PLANES: lambda c: [8],
    C.GL_MAX_VIEWPORT_DIMS: lambda c: [16384, 16384],
    C.GL_SUBPIXEL_BITS: lambda c: [8],
    C.GL_VIEWPORT: lambda c: list(c.viewport),
    C.GL_DEPTH_RANGE: lambda c: list(c.depth_range),
    C.GL_CURRENT_COLOR: lambda c: list(c.current_color),
    C.GL_CURRENT_NORMAL: lambda c: list(c.current_normal),
    C.GL_CURRENT_TEXTURE_COORDS: lambda c: list(c.current_texcoord),
    C.GL_CURRENT_SECONDARY_COLOR: lambda c: list(c.current_secondary_color),
    C.GL_COLOR_SUM: lambda c: [float(bool(c.caps.get(C.GL_COLOR_SUM)))],
    C.GL_EDGE_FLAG: lambda c: [int(c.current_edge_flag == 1.0)],
    C.GL_SHADE_MODEL: lambda c: [c.shade_model],
    C.GL_LIGHT_MODEL_AMBIENT: lambda c: list(c.light_model_ambient),
    C.GL_LIGHT_MODEL_LOCAL_VIEWER: lambda c: [int(c.light_model_local_viewer)],
    C.GL_LIGHT_MODEL_TWO_SIDE: lambda c: [int(c.light_model_two_side)],
    C.GL_LIGHT_MODEL_COLOR_CONTROL: lambda c: [c.light_model_color_control],
    C.GL_COLOR_MATERIAL_FACE: lambda c: [c.color_material_face],
    C.GL_COLOR_MATERIAL_PARAMETER: lambda c: [c.color_material_mode],
    C.GL_POINT_SIZE: lambda c: [c.point_size],
    C.GL_LINE_WIDTH: lambda c: [c.line_width],
    C.GL_LINE_STIPPLE_PATTERN: lambda c: [c.line_stipple[1]],
    C.GL_LINE_STIPPLE_REPEAT: lambda c: [c.line_stipple[0]],
    C.GL_CULL_FACE_MODE: lambda c: [c.cull_face_mode],
    C.GL_FRONT_FACE: lambda c: [c.front_face],
    C.GL_POLYGON_MODE: lambda c: list(c.polygon_mode),
    C.GL_SCISSOR_BOX: lambda c: list(c.scissor_box),
    C.GL_ALPHA_TEST_FUNC: lambda c: [c.alpha_func],
    C.GL_ALPHA_TEST_REF: lambda c: [c.alpha_ref],
    C.GL_DEPTH_FUNC: lambda c: [c.depth_func],
    C.GL_DEPTH_WRITEMASK: lambda c: [int(c.depth_mask)],
    C.GL_DEPTH_CLEAR_VALUE: lambda c: [c.clear_depth],
    C.GL_BLEND_SRC: lambda c: [c.blend_src],
    C.GL_BLEND_DST: lambda c: [c.blend_dst],
    C.GL_COLOR_WRITEMASK: lambda c: [int(v) for v in c.color_mask],
    C.GL_COLOR_CLEAR_VALUE: lambda c: list(c.clear_color),
    C.GL_PACK_ALIGNMENT: lambda c: [c.pack_alignment],
    C.GL_UNPACK_ALIGNMENT: lambda c: [c.unpack_alignment],
    C.GL_RED_BITS: lambda c: [8], C.GL_GREEN_BITS: lambda c: [8], C.GL_BLUE_BITS: lambda c: [8],
    C.GL_ALPHA_BITS: lambda c: [c.fb.alpha_bits], C.GL_DEPTH_BITS: lambda c: [c.fb.depth_bits],
    C.GL_STENCIL_BITS: lambda c: [c.fb.stencil_bits],
    # stencil state (Mesa get.c: the masks are GLuint, so ~0 reads INT_MAX as an integer
    # and 2^32 as a float; the reference reads clamped, _mesa_get_stencil_ref)
    C.GL_STENCIL_FUNC: lambda c: [c.stencil_func],
    C.GL_STENCIL_REF: lambda c: [c.stencil_ref_clamped()],
    C.GL_STENCIL_VALUE_MASK: lambda c: [c.stencil_value_mask],
    C.GL_STENCIL_WRITEMASK: lambda c: [c.stencil_writemask],
    C.GL_STENCIL_FAIL: lambda c: [c.stencil_ops[0]],
    C.GL_STENCIL_PASS_DEPTH_FAIL: lambda c: [c.stencil_ops[1]],
    C.GL_STENCIL_PASS_DEPTH_PASS: lambda c: [c.stencil_ops[2]],
    C.GL_STENCIL_CLEAR_VALUE: lambda c: [c.clear_stencil],
    C.GL_LOGIC_OP_MODE: lambda c: [c.logic_op],
    C.GL_POLYGON_OFFSET_FACTOR: lambda c: [c.polygon_offset[0]],
    C.GL_POLYGON_OFFSET_UNITS: lambda c: [c.polygon_offset[1]],
    C.GL_RGBA_MODE: lambda c: [1],     # (GL_DOUBLEBUFFER: api/color_buffers.py)
    C.GL_SAMPLE_COVERAGE_VALUE: lambda c: [c.sample_coverage[0]],
    C.GL_SAMPLE_COVERAGE_INVERT: lambda c: [int(c.sample_coverage[1])],
    C.GL_SAMPLE_BUFFERS: lambda c: [0], C.GL_SAMPLES: lambda c: [0],
}
# GL 1.4 blending and point parameters: context attributes read as they are (GL_BLEND_SRC /
# _DST above are the rgb factors, and GL_BLEND_EQUATION is GL 2.0's GL_BLEND_EQUATION_RGB)
_ATTR_PNAMES = {
    C.GL_BLEND_SRC_RGB: "blend_src", C.GL_BLEND_DST_RGB: "blend_dst", C.GL_BLEND_SRC_ALPHA: "blend_src_alpha",
    C.GL_BLEND_DST_ALPHA: "blend_dst_alpha", C.GL_BLEND_EQUATION: "blend_equation_rgb",
    C.GL_BLEND_EQUATION_ALPHA: "blend_equation_alpha", C.GL_BLEND_COLOR: "blend_color",
    C.GL_POINT_SIZE_MIN: "point_size_min", C.GL_POINT_SIZE_MAX: "point_size_max",
    C.GL_POINT_FADE_THRESHOLD_SIZE: "point_fade_threshold", C.GL_POINT_DISTANCE_ATTENUATION: "point_attenuation",
    C.GL_POINT_SPRITE_COORD_ORIGIN: "point_sprite_coord_origin",
}
_GETTERS.update({p: (lambda name: lambda c: list(np.atleast_1d(getattr(c, name))))(a) for p, a in _ATTR_PNAMES.items()})
# GL 3.3 6.1.12: the GL time now, in nanoseconds (api/occlusion.py); glGetIntegerv reads
# INT_MAX (get.c TYPE_INT64 clamped), glGetInteger64v the whole of it
_GETTERS[C.GL_TIMESTAMP] = lambda c: [gl_time()]
_COLOR_PNAMES = (C.GL_CURRENT_COLOR, C.GL_LIGHT_MODEL_AMBIENT, C.GL_COLOR_CLEAR_VALUE)
# colours get.c converts with FLOAT_TO_INT, (GLint)(2147483647.0 * f): truncated
# (measured: 0.5 reads 1073741823; an unclamped secondary colour of 1.5 or -1.5 reads
# INT_MIN, the x86 conversion of an out-of-range double)
_TRUNCATED_COLOR_PNAMES = (C.GL_BLEND_COLOR, C.GL_CURRENT_SECONDARY_COLOR)


INVALID_OPERATION = object()     # a getter's answer for state the current unit does not have


def _values(func, pname):
    c = ctx()
    c.flush_current()
    if not outside_begin_end(c, func, (pname,), changes_state=False):
        return None
    if pname in _GETTERS:
        v = _GETTERS[pname](c)
        if v is INVALID_OPERATION:       # (a per-unit value of a unit that has none)
            gl_error(c, C.GL_INVALID_OPERATION, func, (pname,))
            return None
        return np.asarray(v, np.float64)
    # (every capability is a glGet name too, get.c: measured, GL_INDEX_LOGIC_OP, GL_MAP1_INDEX,
    # GL_DITHER ... read 0 or 1)
    if pname in _CAP_ATTRS or pname in _OTHER_CAPS or C.GL_LIGHT0 <= pname < C.GL_LIGHT0 + 8 \
            or C.GL_CLIP_PLANE0 <= pname < C.GL_CLIP_PLANE0 + 8:
        return np.array([float(glIsEnabled(pname))])
    gl_error(c, C.GL_INVALID_ENUM, func, (pname,))
    return None


def _shape(v):
    return v[0] if v.size == 1 else v


def glGetDoublev(pname):
    v = _values(glGetDoublev, pname)
    return None if v is None else _shape(v.astype(np.float64))


def glGetFloatv(pname):
    v = _values(glGetFloatv, pname)
    return None if v is None else _shape(v.astype(np.float32))


def glGetIntegerv(pname):
    v = _integers(glGetIntegerv, pname)
    # (a GLuint above INT_MAX reads INT_MAX: get.c TYPE_UINT)
    return None if v is None else _shape(np.clip(v, -2147483648, 2147483647).astype(np.int32))


def glGetInteger64v(pname):
    """GL 3.2: glGetIntegerv's values as PyOpenGL's GLint64 (numpy longlong; an array of
    them for several), unclamped: GL_TIMESTAMP's nanoseconds (measured on libosmesa6:
    colours as glGetIntegerv reads them)."""
    v = _integers(glGetInteger64v, pname)
    if v is None:
        return None
    v = v.astype(np.longlong)
    return v[0] if v.size == 1 else v


def _integers(func, pname):
    """The state's values converted to integers as get.c does, as float64 (None: an error)."""
    v = _values(func, pname)
    if v is None:
        return None
    if pname in _COLOR_PNAMES:
        # spec 6.1.2: colours map linearly, 1.0 -> the most positive integer
        v = np.clip(np.round(v * 2147483647.0), -2147483648, 2147483647)
    elif pname in _TRUNCATED_COLOR_PNAMES:
        v = np.trunc(v * 2147483647.0)
        v = np.where((v >= -2147483648.0) & (v <= 2147483647.0), v, -2147483648.0)
    else:
        # get.c IROUND of a float state: half away from zero (measured: a distance
        # attenuation of 0.5 reads 1)
        v = np.where(v >= 0, np.floor(v + 0.5), np.ceil(v - 0.5))
    if pname == C.GL_TIMESTAMP:
        return np.array([gl_time()], np.int64)   # (every nanosecond: not through a float64)
    return np.round(v)


def glGetBooleanv(pname):
    v = _values(glGetBooleanv, pname)
    return None if v is None else _shape((v != 0).astype(np.uint8))   # PyOpenGL: GLboolean = uint8


glGetFloat = glGetFloatv
glGetDouble = glGetDoublev
glGetInteger = glGetIntegerv
glGetBoolean = glGetBooleanv


def glGetError():
    c = ctx()
    if c.in_begin_end:
        # not allowed inside Begin/End: returns 0 and records GL_INVALID_OPERATION (Mesa)
        c.record_error(C.GL_INVALID_OPERATION)
        return C.GL_NO_ERROR
    err = c.error
    c.error = C.GL_NO_ERROR
    return err


def glGetString(name):
    c = ctx()
    table = {C.GL_VENDOR: VENDOR, C.GL_RENDERER: RENDERER, C.GL_VERSION: VERSION, C.GL_EXTENSIONS: b""}
    if name not in table:
        return gl_error(c, C.GL_INVALID_ENUM, glGetString, (name,))
    return table[name]


# (the luminance formats read channel 0 after _luminance has put L there)
_FORMATS = {C.GL_RGBA: [0, 1, 2, 3], C.GL_RGB: [0, 1, 2], C.GL_RED: [0], C.GL_GREEN: [1],
            C.GL_BLUE: [2], C.GL_ALPHA: [3], C.GL_LUMINANCE: [0], C.GL_LUMINANCE_ALPHA: [0, 3]}


def _luminance(rgba):
    """Mesa's readpix.c for a luminance destination: from float RGBA (after the transfer
    operations) L = R + G + B in float, clamped to [0, 1] whatever the type
    (_mesa_pack_luminance_from_rgba_float; measured: 128 + 153 + 26 reads 255, GL_FLOAT
    1.0), put in channel 0."""
    out = rgba.copy()
    out[..., 0] = np.clip((rgba[..., 0] + rgba[..., 1]) + rgba[..., 2], np.float32(0), np.float32(1))
    return out


def shaped_output(result, output_type, width, height):
    """PyOpenGL's ``outputType``: a GL_UNSIGNED_BYTE read comes back as bytes only for
    ``bytes`` (the default); any other value gives the array, shaped (width, height[, n])
    (measured: glReadPixels(0, 0, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, outputType=None) is a
    (4, 3, 4) uint8 array)."""
    if output_type is bytes or not isinstance(result, bytes) or not width * height:
        return result
    a = np.frombuffer(result, np.uint8).copy()
    n = a.size // (width * height)
    return a.reshape((width, height) if n == 1 else (width, height, n))


def glReadPixels(x, y, width, height, format, type, array=None, outputType=bytes):
    if array is None:
        return shaped_output(_glReadPixels(x, y, width, height, format, type), outputType, width, height)
    return _glReadPixels(x, y, width, height, format, type, array)


def _glReadPixels(x, y, width, height, format, type, array=None):
    c = ctx()
    args = (x, y, width, height, format, type)
    from . import pbo
    if pbo.pack_bound(c):         # GL 2.1: into the pack buffer at offset ``array``
        def read():
            return _read_pixels(c, x, y, width, height, format, type, args)
        if array is None:
            return pbo.own_array_with_pack_buffer(c, glReadPixels, args, read)
        pbo.known_type(type)
        return pbo.pack_into_buffer(c, glReadPixels, args, array, lambda: (width, height), pbo.type_size(type), read)
    return _read_pixels(c, x, y, width, height, format, type, args)


def _read_pixels(c, x, y, width, height, format, type, args):
    """glReadPixels into a new image, as PyOpenGL returns it."""
    if not outside_begin_end(c, glReadPixels, args, changes_state=False):
        return None
    if width < 0 or height < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glReadPixels, args)
    if format == C.GL_DEPTH_COMPONENT:
        return _read_depth(c, x, y, width, height, type, args)
    if format == C.GL_STENCIL_INDEX:
        return _read_stencil(c, x, y, width, height, type, args)
    if format == C.GL_COLOR_INDEX and type == C.GL_UNSIGNED_BYTE:
        # no colour indices in an RGBA framebuffer (readpix.c); PyOpenGL hands back
        # the zeroed buffer it allocated
        gl_error(c, C.GL_INVALID_OPERATION, glReadPixels, args)
        c.pack_alignment = 1
        return bytes(width * height)
    from .texture import _GET_TYPES, _convert_unorm8
    if format not in _FORMATS or type not in _GET_TYPES:
        return gl_error(c, C.GL_INVALID_ENUM, glReadPixels, args)
    color = c.fb.read_color
    if color is None:     # readpix.c: glReadBuffer(GL_NONE) leaves no colour to read
        return gl_error(c, C.GL_INVALID_OPERATION, glReadPixels, args)
    # PyOpenGL's glReadPixels sets GL_PACK_ALIGNMENT to 1 before reading (and leaves it so)
    c.pack_alignment = 1
    fb = c.fb
    # GL rows are bottom-up; the colour buffer is stored top row first
    out = np.zeros((height, width, 4), np.uint8)
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + width, fb.width), min(y + height, fb.height)
    if x1 > x0 and y1 > y0:
        rows = color[fb.height - y1:fb.height - y0][::-1]
        out[y0 - y:y1 - y, x0 - x:x1 - x] = rows[:, x0:x1]
    lum = format in (C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA)
    if c.pixel_transfer.color_active or lum:
        # GL 1.5 4.3.2: the transfer operations on the CPU (_mesa_readpixels), floats
        # clamped, then converted back (round half to even)
        rgba = _PT.ubyte_to_float(out)
        if c.pixel_transfer.color_active:
            rgba = _PT.apply_rgba_cpu(rgba, c.pixel_transfer, c.pixel_maps, clamp=type != C.GL_FLOAT)
        if lum:
            rgba = _luminance(rgba)
        if type == C.GL_FLOAT:
            return rgba[:, :, _FORMATS[format]].reshape(_read_shape(width, height, len(_FORMATS[format])))
        out = np.rint(rgba * np.float32(255.0)).astype(np.uint8)
    px = out[:, :, _FORMATS[format]]
    comps = px.shape[2]
    if type != C.GL_UNSIGNED_BYTE:
        # PyOpenGL hands back GL's buffer (rows bottom-up) shaped (width, height[, components]);
        # unorm8 to float as Mesa's unpack does, u * fl32(1 / 255): 51 reads 0.20000002; to
        # the integer types by replicating the bits (measured: 0x33 reads 0x3333 as
        # GL_UNSIGNED_SHORT, 0x1999 as GL_SHORT), as glGetTexImage converts
        return _convert_unorm8(px.astype(np.int64), type, format).reshape(_read_shape(width, height, comps))
    row = width * comps
    pad = (-row) % c.pack_alignment
    if pad:
        px = np.concatenate([px.reshape(height, row), np.zeros((height, pad), np.uint8)], axis=1)
    return px.tobytes()


def _read_shape(width, height, comps):
    """The shape PyOpenGL gives a non-byte read: (width, height), or (width, height, n) for
    formats of n > 1 components (measured: GL_RED reads (w, h), GL_RGB (w, h, 3))."""
    return (width, height) if comps == 1 else (width, height, comps)


def _read_rows(buffer, x, y, width, height, dtype):
    """The rectangle at GL window (x, y) of a top-row-first buffer, bottom row first,
    zeros outside the window."""
    h, w = buffer.shape
    out = np.zeros((height, width), dtype)
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + width, w), min(y + height, h)
    if x1 > x0 and y1 > y0:
        out[y0 - y:y1 - y, x0 - x:x1 - x] = buffer[h - y1:h - y0][::-1][:, x0:x1]
    return out


def _read_stencil(c, x, y, width, height, type, args):
    """GL_STENCIL_INDEX: the 8-bit indices, as bytes for GL_UNSIGNED_BYTE or an array of
    the type (as PyOpenGL returns them)."""
    if not c.fb.stencil_bits:
        return gl_error(c, C.GL_INVALID_OPERATION, glReadPixels, args)
    if type not in _STENCIL_READ_TYPES:
        return gl_error(c, C.GL_INVALID_ENUM, glReadPixels, args)
    s = _read_rows(c.fb.stencil, x, y, width, height, np.uint8)
    if c.pixel_transfer.stencil_active:
        # GL 1.5 4.3.2: shift, offset and GL_MAP_STENCIL (_mesa_pack_stencil_span)
        s = _PT.apply_stencil(s, c.pixel_transfer, c.pixel_maps)
        if type == C.GL_FLOAT:
            return s.astype(np.float32).reshape(width, height)
        s = s.astype(_STENCIL_READ_TYPES[type]) if type != C.GL_UNSIGNED_BYTE else (s & 0xFF).astype(np.uint8)
    if type == C.GL_UNSIGNED_BYTE:
        c.pack_alignment = 1        # (PyOpenGL, as for colours)
        return s.tobytes()
    # PyOpenGL shapes the array (width, height) over GL's bottom-up rows
    return s.astype(_STENCIL_READ_TYPES[type]).reshape(width, height)


_STENCIL_READ_TYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_UNSIGNED_SHORT: np.uint16,
                       C.GL_UNSIGNED_INT: np.uint32, C.GL_INT: np.int32, C.GL_FLOAT: np.float32}


def _read_depth(c, x, y, width, height, type, args):
    """GL_DEPTH_COMPONENT: the Z24 values as PyOpenGL returns them, an array shaped
    (width, height) over GL's bottom-up rows (bytes for GL_UNSIGNED_BYTE).  Mesa's
    read_depth_pixels copies Z24 to GL_UNSIGNED_INT directly (z << 8 | z >> 16) and
    otherwise takes the float depth (z / (2^24 - 1)) through _mesa_pack_depth_span's
    macros: CLAMPED_FLOAT_TO_USHORT (round half to even), FLOAT_TO_UBYTE / _BYTE /
    _SHORT / _INT (C truncations; the signed ones (int(f * 255) - 1) / 2).  A Z32 buffer
    (a GLUT window without GLUT_STENCIL) is copied as it is to GL_UNSIGNED_INT, its float
    depth z / (2^32 - 1).  Without a depth buffer: GL_INVALID_OPERATION (readpix.c)."""
    bits = c.fb.depth_bits
    if type not in _DEPTH_READ_TYPES:
        return gl_error(c, C.GL_INVALID_ENUM, glReadPixels, args)
    if not bits:
        return gl_error(c, C.GL_INVALID_OPERATION, glReadPixels, args)
    d = _read_rows(c.fb.depth, x, y, width, height, np.uint32)
    transfer = c.pixel_transfer.depth_active
    if type == C.GL_UNSIGNED_INT and not transfer:
        if bits == 32:
            out = d.copy()
        else:
            out = (d.astype(np.uint64) << 8 | (d.astype(np.uint64) >> 16)).astype(np.uint32)
    else:
        z = (d.astype(np.float64) / float(depth_max(bits))).astype(np.float32)
        if transfer:
            # GL 1.5 4.3.2: z * GL_DEPTH_SCALE + GL_DEPTH_BIAS, clamped
            # (_mesa_scale_and_bias_depth), then the float conversions; GL_UNSIGNED_INT
            # as FLOAT_TO_UINT, (GLuint)(z * 4294967295.0)
            z = _PT.apply_depth(z, c.pixel_transfer)
        if type == C.GL_UNSIGNED_INT:
            out = np.trunc(z.astype(np.float64) * 4294967295.0).astype(np.uint32)
        elif type == C.GL_FLOAT:
            out = z
        elif type == C.GL_UNSIGNED_SHORT:
            out = np.rint(z * np.float32(65535.0)).astype(np.uint16)
        elif type == C.GL_INT:
            out = np.trunc(z.astype(np.float64) * 2147483647.0).astype(np.int32)
        else:
            scale = np.float32(255.0) if type in (C.GL_UNSIGNED_BYTE, C.GL_BYTE) else np.float32(65535.0)
            v = np.trunc(z * scale).astype(np.int64)
            if type == C.GL_UNSIGNED_BYTE:
                c.pack_alignment = 1        # (PyOpenGL, as for colours)
                return v.astype(np.uint8).tobytes()
            out = (np.fix((v - 1) / 2)).astype(_DEPTH_READ_TYPES[type])    # C division truncates
    return out.reshape(width, height)


_DEPTH_READ_TYPES = {C.GL_FLOAT: np.float32, C.GL_UNSIGNED_INT: np.uint32, C.GL_UNSIGNED_SHORT: np.uint16,
                     C.GL_UNSIGNED_BYTE: np.uint8, C.GL_INT: np.int32, C.GL_SHORT: np.int16, C.GL_BYTE: np.int8}
