"""The raster position and pixel rectangles (GL 1.5 spec 2.13, 3.6, 3.7):
glRasterPos*, glWindowPos* (GL 1.4), glBitmap, glDrawPixels, glPixelZoom, and the
GL_UNPACK_* pixel-store state glBitmap/glDrawPixels read.

How Mesa 22.3 (st/mesa + llvmpipe) does it, checked against libosmesa6 22.3.6:

* glRasterPos with fixed-function vertex processing takes the *CPU* path
  (st_cb_rasterpos.c st_RasterPos -> main/rastpos.c _mesa_RasterPos), not the vertex
  shader: ``eye = MV * v``, ``clip = P * eye`` (two products, not ``(P*MV) * v``), clip
  tests ``-w <= x, y, z <= w`` (x/y inclusive, z near/far separately), user planes
  ``dot < 0`` clipped, ``ndc = clip * (1/w)``, window = ``ndc * scale + translate`` of the
  unflipped viewport transform (GL window coordinates, y up); distance
  ``sqrtf(eye . eye)``; colour from ``shade_rastpos`` (C float, libm ``powf``, front
  material only, the *object* position as the vertex) when lighting is on, else the
  current colour as is.  200/200 random raster positions matched this model bit for bit;
  the vertex-program model ``(P*MV) * v`` matched 104/200.
* glWindowPos: ``z = clamp(z) * (far - near) + near``, colour = clamped current colour,
  distance 0, always valid.
* glBitmap (main/drawpix.c): nothing when the raster position is invalid; the image's
  lower-left corner is ``(ifloor(rx + 1e-4f - xorig), ifloor(ry + 1e-4f - yorig))``; then
  the raster position moves by (xmove, ymove).  st_cb_bitmap.c draws the set bits as a
  textured quad at the raster z with the raster colour, through the current scissor,
  alpha test, depth test, blending and colour mask (st_cb_bitmap.c setup_render_state
  saves only the rasteriser, shaders, samplers and viewport).
* glDrawPixels: the image's lower-left corner is ``lroundf`` of the raster position,
  the quad spans ``width * zoom_x`` by ``height * zoom_y``; bytes become an RGBA8
  texture and floats an RGBA32F one (st_cb_drawpixels.c internal_format), missing
  components are 0 (rgb) and 1 (alpha), luminance is replicated; per-fragment
  operations as for glBitmap.
* glCopyPixels: drawn like glDrawPixels from the window's own pixels (see glCopyPixels
  for the blit / textured-quad split and the depth round trip).
* Unpacking (main/image.c _mesa_expand_bitmap, _mesa_image_address): row length
  (GL_UNPACK_ROW_LENGTH or the width), skip pixels/rows, alignment, LSB first for bitmaps.

* Mesa's bitmap cache (st_cb_bitmap.c) is modelled (``BitmapCache``): runs of small
  glBitmaps merge and are drawn later with the state of the last glBitmap call.
  Display lists store glBitmap/glDrawPixels with the image unpacked at compile time.

The pixel transfer operations (glPixelTransfer, glPixelMap) of colours are applied on
st/mesa's GPU path (pipeline/pixel_transfer.py apply_rgba_gpu) by glDrawPixels and
glCopyPixels.  Not modelled: fog, texturing and separate specular on pixel rectangles,
GL_UNPACK_SWAP_BYTES for glBitmap (no effect on bytes anyway).
In feedback mode glBitmap, glDrawPixels and glCopyPixels write their token and the raster
position, in selection mode nothing, and a valid glRasterPos/glWindowPos is a hit
(pipeline/select.py).
"""
import ctypes
import dataclasses
import math

import numpy as np

from .. import constants as C
from .._coerce import as_array
from ..matrix import cosf, sqrtf
from ..pipeline import pixel_transfer as _PT
from ..pipeline import pixels as _px
from ..pipeline import select as _select
from . import attrib as _attrib
from . import query as _query
from . import occlusion as _occlusion
from . import state as _state
from ._common import INT_MIN, c_floor, ctx, gl_error, outside_begin_end
from . import pbo as _pbo
from . import multitexture as _mt

f32 = np.float32
_EPS = f32(0.0001)


# --------------------------------------------------------------------------- state
class RasterPosState:
    """ctx->Current.RasterPos* (main/rastpos.c _mesa_init_rastpos)."""

    def __init__(self):
        self.position = np.array([0, 0, 0, 1], f32)
        self.valid = True
        self.color = np.array([1, 1, 1, 1], f32)
        self.secondary = np.array([0, 0, 0, 1], f32)
        self.distance = f32(0.0)
        self.texcoord = np.array([0, 0, 0, 1], f32)     # unit 0's (feedback reports these)
        # every coordinate unit's (GL_CURRENT_RASTER_TEXTURE_COORDS of the active one)
        self.texcoords = [self.texcoord] * _mt.MAX_TEXTURE_COORDS


@dataclasses.dataclass(frozen=True)
class UnpackState:
    """GL_UNPACK_* besides the alignment (kept on Context.unpack_alignment), and as
    Context.pack_store the GL_PACK_* ones (glGetPolygonStipple reads them); immutable so
    that glPushClientAttrib's (shallow) copy is a snapshot."""
    swap_bytes: bool = False
    lsb_first: bool = False
    row_length: int = 0
    skip_rows: int = 0
    skip_pixels: int = 0
    image_height: int = 0        # GL 1.2: the rows of each image of a 3D image (0: its height)
    skip_images: int = 0


_UNPACK_FIELDS = {C.GL_UNPACK_SWAP_BYTES: "swap_bytes", C.GL_UNPACK_LSB_FIRST: "lsb_first",
                  C.GL_UNPACK_ROW_LENGTH: "row_length", C.GL_UNPACK_SKIP_ROWS: "skip_rows",
                  C.GL_UNPACK_SKIP_PIXELS: "skip_pixels", C.GL_UNPACK_IMAGE_HEIGHT: "image_height",
                  C.GL_UNPACK_SKIP_IMAGES: "skip_images"}
_PACK_FIELDS = {C.GL_PACK_SWAP_BYTES: "swap_bytes", C.GL_PACK_LSB_FIRST: "lsb_first",
                C.GL_PACK_ROW_LENGTH: "row_length", C.GL_PACK_SKIP_ROWS: "skip_rows",
                C.GL_PACK_SKIP_PIXELS: "skip_pixels", C.GL_PACK_IMAGE_HEIGHT: "image_height",
                C.GL_PACK_SKIP_IMAGES: "skip_images"}


def _rp(c):
    return c.raster_pos


# --------------------------------------------------------------------------- float helpers
def _tp(m, v):
    """TRANSFORM_POINT (m_xform.h): column-major m times v, C float, left to right."""
    return np.array([f32(f32(f32(f32(m[i] * v[0]) + f32(m[4 + i] * v[1])) + f32(m[8 + i] * v[2]))
                         + f32(m[12 + i] * v[3])) for i in range(4)], f32)


def _dot3(a, b):
    return f32(f32(f32(a[0] * b[0]) + f32(a[1] * b[1])) + f32(a[2] * b[2]))


def _normalize3(v):
    """NORMALIZE_3FV (macros.h): len = x*x+y*y+z*z; if len: v *= 1/sqrtf(len)."""
    v = np.array(v[:3], f32)
    ln = _dot3(v, v)
    if ln != 0.0:
        v = v * (f32(1.0) / sqrtf(ln))
    return v


def _transform_normal(n, m):
    """TRANSFORM_NORMAL(TO, N, MAT): TO[i] = N . (MAT[4i], MAT[4i+1], MAT[4i+2])."""
    return np.array([_dot3(n, m[4 * i:4 * i + 3]) for i in range(3)], f32)


def _powf(x, y):
    with np.errstate(all="ignore"):
        return f32(np.power(f32(x), f32(y)))


# --------------------------------------------------------------------------- raster position
def _viewport_xform(c):
    """_mesa_get_viewport_xform without st's y flip (GL window coordinates)."""
    x, y, w, h = c.viewport
    n, fr = (float(f32(v)) for v in c.depth_range)   # GLfloat state, used as double
    hw, hh = f32(f32(0.5) * f32(w)), f32(f32(0.5) * f32(h))
    scale = np.array([hw, hh, 0.5 * (fr - n)], f32)
    trans = np.array([f32(hw + f32(x)), f32(hh + f32(y)), 0.5 * (n + fr)], f32)
    return scale, trans


def _shade_rastpos(c, vertex, normal):
    """main/rastpos.c shade_rastpos: front material, C float, powf."""
    mat = c.material[0]
    from ..pipeline import vertex as V
    amb, dif, spec, emis = mat[V.M_AMB], mat[V.M_DIF], mat[V.M_SPEC], mat[V.M_EMIS]
    shine = mat[V.M_SHIN][0]
    base = (emis[:3] + amb[:3] * c.light_model_ambient[:3]).astype(f32)   # _BaseColor[0]
    diffuse = np.array([*base, min(max(dif[3], f32(0)), f32(1))], f32)
    specular = np.array([0, 0, 0, 1], f32)
    need_eye = c.need_eye_coords()
    mv = c.modelview
    if need_eye:
        eye_z = np.array([0, 0, 1], f32)
    else:
        m = mv.m
        eye_z = np.array([m[2], m[6], m[10]], f32)
    separate = c.light_model_color_control == C.GL_SEPARATE_SPECULAR_COLOR
    vertex = np.asarray(vertex, f32)
    for l in c.lights:
        if not l.enabled:
            continue
        mat_amb = (l.ambient[:3] * amb[:3]).astype(f32)
        mat_dif = (l.diffuse[:3] * dif[:3]).astype(f32)
        mat_spec = (l.specular[:3] * spec[:3]).astype(f32)
        pos = l.eye_position.copy() if need_eye else _tp(mv.inv, l.eye_position)
        positional = l.eye_position[3] != 0.0
        spot = l.spot_cutoff != 180.0
        cos_cut = max(f32(cosf(float(l.spot_cutoff) * math.pi / 180.0)), f32(0.0))
        if spot:
            if need_eye:
                sd = _normalize3(l.spot_direction)
            else:
                sd = _transform_normal(_normalize3(l.spot_direction), mv.m)
            sd = _normalize3(sd)
        if not positional:
            VP = _normalize3(pos)
            h_inf = _normalize3((VP + eye_z).astype(f32))
            att = f32(1.0)
            if spot:
                pv = -_dot3(VP, sd)
                att = _powf(pv, l.spot_exponent) if pv > cos_cut else f32(0.0)
        else:
            winv = f32(1.0) / pos[3]
            p3 = (pos[:3] * winv).astype(f32)
            VP = (p3 - vertex[:3]).astype(f32)
            d = sqrtf(_dot3(VP, VP))
            if d > f32(1.0e-6):
                VP = (VP * (f32(1.0) / d)).astype(f32)
            k0, k1, k2 = (f32(a) for a in l.attenuation)
            att = f32(f32(1.0) / f32(k0 + f32(d * f32(k1 + f32(d * k2)))))
            if spot:
                pv = -_dot3(VP, sd)
                if pv < cos_cut:
                    continue
                att = f32(att * _powf(pv, l.spot_exponent))
        if att < f32(1e-3):
            continue
        n_dot_vp = _dot3(normal, VP)
        if n_dot_vp < 0.0:
            diffuse[:3] = diffuse[:3] + (att * mat_amb).astype(f32)
            continue
        contrib = (mat_amb + (n_dot_vp * mat_dif).astype(f32)).astype(f32)
        spec_contrib = np.zeros(3, f32)
        if c.light_model_local_viewer:
            v = _normalize3(vertex[:3])
            h = _normalize3((VP - v).astype(f32))
        elif positional:
            h = _normalize3((VP + eye_z).astype(f32))
        else:
            h = h_inf
        n_dot_h = _dot3(normal, h)
        if n_dot_h > 0.0:
            coef = _powf(n_dot_h, shine)
            if coef > f32(1.0e-10):
                if separate:
                    spec_contrib = (spec_contrib + (coef * mat_spec).astype(f32)).astype(f32)
                else:
                    contrib = (contrib + (coef * mat_spec).astype(f32)).astype(f32)
        diffuse[:3] = diffuse[:3] + (att * contrib).astype(f32)
        specular[:3] = specular[:3] + (att * spec_contrib).astype(f32)
    return np.clip(diffuse, 0, 1).astype(f32), np.clip(specular, 0, 1).astype(f32)


def _set_raster_pos(func, x, y, z, w):
    c = ctx()
    args = (x, y, z, w)
    if not outside_begin_end(c, func, args, changes_state=False):
        return
    v = np.array([x, y, z, w], f32)
    rp = _rp(c)
    eye = _tp(c.modelview.m, v)
    clip = _tp(c.projection.m, eye)
    cx, cy, cz, cw = clip
    if cz < -cw or cz > cw or cx > cw or cx < -cw or cy > cw or cy < -cw:
        rp.valid = False
        return
    planes = c.user_clip_planes()
    for p in planes:
        dot = f32(f32(f32(f32(cx * p[0]) + f32(cy * p[1])) + f32(cz * p[2])) + f32(cw * p[3]))
        if dot < 0.0:
            rp.valid = False
            return
    d = f32(1.0) if cw == 0.0 else f32(f32(1.0) / cw)
    ndc = (clip[:3] * d).astype(f32)
    scale, trans = _viewport_xform(c)
    rp.position = np.array([*(ndc * scale + trans).astype(f32), cw], f32)
    rp.distance = sqrtf(_dot3(eye, eye))
    units = _mt.each_coord_unit(c)
    norm = None
    if c.lighting or any(gen is not None for _tc, gen, _m in units):
        # the transformed normal, for lighting or texgen (rastpos.c: eye space with _NeedEyeCoords)
        objn = np.array(c.current_normal, f32)
        norm = _transform_normal(objn, c.modelview.inv) if c.need_eye_coords() else objn
    if c.lighting:
        rp.color, rp.secondary = _shade_rastpos(c, v, norm)
    else:
        rp.color = np.array(c.current_color, f32)
        rp.secondary = np.array([0, 0, 0, 1], f32)
    # every coordinate unit's, enabled or not: its texgen when on, then its texture matrix
    rp.texcoords = [_tp(matrix.m, _rastpos_texgen(tc, gen, v, eye, norm)) for tc, gen, matrix in units]
    rp.texcoord = rp.texcoords[0]
    rp.valid = True
    if c.render_mode == C.GL_SELECT:
        _select.raster_pos_hit(c)


def _dot4(a, b):
    """DOT4 (macros.h): left to right in C float."""
    return f32(f32(f32(f32(a[0] * b[0]) + f32(a[1] * b[1])) + f32(a[2] * b[2])) + f32(a[3] * b[3]))


def _rastpos_texgen(tc, gen, obj, eye, normal):
    """rastpos.c compute_texgen: the coordinates of ``tc`` whose generation is on
    (``gen``: (enables S..Q, TexGenState) or None) replaced, in C float: the plane DOT4s,
    or from u = normalize(eye.xyz), two_nu = 2 n.u, r = u - n two_nu, m = rx^2 + ry^2 +
    (rz + 1)^2, the sphere map r * (0.5 * (1 / sqrtf(m))) + 0.5 (0 for m <= 0), the
    reflection vector or the normal."""
    tc = np.array(tc, f32)
    if gen is None:
        return tc
    enables, tg = gen
    u = _normalize3(np.array(eye[:3], f32))
    two_nu = f32(f32(2.0) * _dot3(normal, u))
    r = np.array([f32(u[j] - f32(normal[j] * two_nu)) for j in range(3)], f32)
    rz1 = f32(r[2] + f32(1.0))
    m = f32(f32(f32(r[0] * r[0]) + f32(r[1] * r[1])) + f32(rz1 * rz1))
    m_inv = f32(f32(0.5) * f32(f32(1.0) / sqrtf(m))) if m > 0 else f32(0.0)
    for j, on in enumerate(enables):
        if not on:
            continue
        mode = tg.modes[j]
        if mode == C.GL_OBJECT_LINEAR:
            tc[j] = _dot4(obj, tg.planes[j])
        elif mode == C.GL_EYE_LINEAR:
            tc[j] = _dot4(eye, tg.planes[4 + j])
        elif mode == C.GL_SPHERE_MAP:
            tc[j] = f32(f32(r[j] * m_inv) + f32(0.5))
        elif mode == C.GL_REFLECTION_MAP:
            tc[j] = r[j]
        elif mode == C.GL_NORMAL_MAP:
            tc[j] = normal[j]
    return tc


def _set_window_pos(func, x, y, z):
    c = ctx()
    if not outside_begin_end(c, func, (x, y, z), changes_state=False):
        return
    n, fr = (f32(v) for v in c.depth_range)           # ViewportArray[0].Near/Far are GLfloat
    zc = min(max(f32(z), f32(0.0)), f32(1.0))
    rp = _rp(c)
    rp.position = np.array([f32(x), f32(y), f32(f32(zc * f32(fr - n)) + n), 1.0], f32)
    rp.valid = True
    rp.distance = f32(0.0)
    rp.color = np.clip(np.array(c.current_color, f32), 0, 1).astype(f32)
    rp.secondary = np.array([0, 0, 0, 1], f32)
    rp.texcoords = [np.array(tc, f32) for tc, _gen, _matrix in _mt.each_coord_unit(c)]   # (as they are)
    rp.texcoord = rp.texcoords[0]
    if c.render_mode == C.GL_SELECT:
        _select.raster_pos_hit(c)


def _v(a, n):
    return [float(t) for t in as_array(a, np.float64)[:n]]


def glRasterPos2f(x, y): _set_raster_pos(glRasterPos2f, x, y, 0.0, 1.0)
def glRasterPos3f(x, y, z): _set_raster_pos(glRasterPos3f, x, y, z, 1.0)
def glRasterPos4f(x, y, z, w): _set_raster_pos(glRasterPos4f, x, y, z, w)
def glRasterPos2fv(v): glRasterPos2f(*_v(v, 2))
def glRasterPos3fv(v): glRasterPos3f(*_v(v, 3))
def glRasterPos4fv(v): glRasterPos4f(*_v(v, 4))


def _int_args(*a):
    return [float(int(t)) for t in a]


def glRasterPos2i(x, y): _set_raster_pos(glRasterPos2i, *_int_args(x, y), 0.0, 1.0)
def glRasterPos3i(x, y, z): _set_raster_pos(glRasterPos3i, *_int_args(x, y, z), 1.0)
def glRasterPos4i(x, y, z, w): _set_raster_pos(glRasterPos4i, *_int_args(x, y, z, w))


glRasterPos2d, glRasterPos3d, glRasterPos4d = glRasterPos2f, glRasterPos3f, glRasterPos4f
glRasterPos2s, glRasterPos3s, glRasterPos4s = glRasterPos2i, glRasterPos3i, glRasterPos4i
glRasterPos2dv, glRasterPos3dv, glRasterPos4dv = glRasterPos2fv, glRasterPos3fv, glRasterPos4fv


def glRasterPos2iv(v): glRasterPos2i(*[int(t) for t in as_array(v, np.int64)[:2]])
def glRasterPos3iv(v): glRasterPos3i(*[int(t) for t in as_array(v, np.int64)[:3]])
def glRasterPos4iv(v): glRasterPos4i(*[int(t) for t in as_array(v, np.int64)[:4]])


glRasterPos2sv, glRasterPos3sv, glRasterPos4sv = glRasterPos2iv, glRasterPos3iv, glRasterPos4iv


def glRasterPos(*args):
    """PyOpenGL's dispatcher: by the number of arguments (or of the one sequence)."""
    if len(args) == 1:
        args = _v(args[0], 4)
    {2: glRasterPos2f, 3: glRasterPos3f, 4: glRasterPos4f}[len(args)](*args)


def glWindowPos2f(x, y): _set_window_pos(glWindowPos2f, x, y, 0.0)
def glWindowPos3f(x, y, z): _set_window_pos(glWindowPos3f, x, y, z)
def glWindowPos2i(x, y): _set_window_pos(glWindowPos2i, *_int_args(x, y), 0.0)
def glWindowPos3i(x, y, z): _set_window_pos(glWindowPos3i, *_int_args(x, y, z))
def glWindowPos2fv(v): glWindowPos2f(*_v(v, 2))
def glWindowPos3fv(v): glWindowPos3f(*_v(v, 3))
def glWindowPos2iv(v): glWindowPos2i(*[int(t) for t in as_array(v, np.int64)[:2]])
def glWindowPos3iv(v): glWindowPos3i(*[int(t) for t in as_array(v, np.int64)[:3]])


glWindowPos2d, glWindowPos3d, glWindowPos2s, glWindowPos3s = glWindowPos2f, glWindowPos3f, glWindowPos2i, glWindowPos3i
glWindowPos2dv, glWindowPos3dv = glWindowPos2fv, glWindowPos3fv
glWindowPos2sv, glWindowPos3sv = glWindowPos2iv, glWindowPos3iv


# --------------------------------------------------------------------------- pixel store
def glPixelStorei(pname, param):
    """state.glPixelStorei (validation, alignments), plus the GL_UNPACK_* fields that
    glBitmap/glDrawPixels/glPolygonStipple read and the GL_PACK_* ones of
    glGetPolygonStipple."""
    c = ctx()
    before = c.error
    _state.glPixelStorei(pname, param)
    if c.error != before and c.error != 0:
        return
    store = "unpack_store" if pname in _UNPACK_FIELDS else "pack_store"
    field = _UNPACK_FIELDS.get(pname) or _PACK_FIELDS.get(pname)
    if field is not None and not c.in_begin_end:
        v = bool(param) if field in ("swap_bytes", "lsb_first") else int(param)
        if not isinstance(v, bool) and v < 0:
            return gl_error(c, C.GL_INVALID_VALUE, glPixelStorei, (pname, param))
        setattr(c, store, dataclasses.replace(getattr(c, store), **{field: v}))


glPixelStoref = glPixelStorei


def glPixelZoom(xfactor, yfactor):
    c = ctx()
    if outside_begin_end(c, glPixelZoom, (xfactor, yfactor)):
        c.pixel_zoom = (float(f32(xfactor)), float(f32(yfactor)))


# --------------------------------------------------------------------------- unpacking
def _raw_bytes(data, dtype=np.uint8):
    if data is None:
        return None
    if isinstance(data, str):
        data = data.encode("latin-1")
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(bytes(data), np.uint8)
    if isinstance(data, ctypes.Array):      # PyOpenGL passes a ctypes array's memory as it is
        return np.frombuffer(memoryview(data).cast("B"), np.uint8).copy()
    arr = np.ascontiguousarray(as_array(data, dtype))
    return arr.view(np.uint8).reshape(-1)


def _bitmap_layout(store, align, width, height):
    """Where a bitmap's rows lie in client memory (_mesa_image_address2d for
    GL_COLOR_INDEX / GL_BITMAP): (first byte, row stride, bytes a row spans, bytes needed)."""
    row_len = store.row_length if store.row_length > 0 else width
    stride = -(-((row_len + 7) // 8) // align) * align
    start = store.skip_rows * stride + store.skip_pixels // 8
    span = ((store.skip_pixels & 7) + width + 7) // 8
    return start, stride, span, start + (height - 1) * stride + span


def unpack_bitmap(c, width, height, data):
    """(height, width) bool, bottom row first (_mesa_expand_bitmap)."""
    u = c.unpack_store
    raw = _raw_bytes(data, np.uint8)
    start, stride, span, need = _bitmap_layout(u, c.unpack_alignment, width, height)
    buf = np.zeros(max(need, 0), np.uint8)
    if raw is not None:
        buf[:min(len(raw), len(buf))] = raw[:len(buf)]
    rows = np.stack([buf[start + r * stride: start + r * stride + span] for r in range(height)])
    bits = np.unpackbits(rows, axis=1, bitorder="little" if u.lsb_first else "big")
    off = u.skip_pixels & 7
    return bits[:, off:off + width].astype(np.bool_)


def pack_bitmap(c, mask, out):
    """Write the (height, width) bool ``mask`` (bottom row first) into the bytes ``out``
    through the pack state (_mesa_pack_bitmap: row length, skips, alignment, LSB first).
    Each row's bytes are written whole: the bits before the first pixel (a skip that is
    no multiple of 8) and after the last are zeros, as _mesa_pack_bitmap clears each
    byte it starts (measured through a pack buffer of other bytes)."""
    p = c.pack_store
    height, width = mask.shape
    start, stride, span, _ = _bitmap_layout(p, c.pack_alignment, width, height)
    off = p.skip_pixels & 7
    order = "little" if p.lsb_first else "big"
    bits = np.zeros(span * 8, np.uint8)
    for r in range(min(height, max(0, (len(out) - start - span) // stride + 1))):
        bits[off:off + width] = mask[r]
        out[start + r * stride: start + r * stride + span] = np.packbits(bits, bitorder=order)


_TYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_FLOAT: np.float32, C.GL_BYTE: np.int8,
          C.GL_UNSIGNED_SHORT: np.uint16, C.GL_SHORT: np.int16, C.GL_UNSIGNED_INT: np.uint32,
          C.GL_INT: np.int32}
_FORMATS = {C.GL_RGBA: 4, C.GL_RGB: 3, C.GL_LUMINANCE: 1, C.GL_LUMINANCE_ALPHA: 2,
            C.GL_RED: 1, C.GL_GREEN: 1, C.GL_BLUE: 1, C.GL_ALPHA: 1}


def unpack_values(c, width, height, comps, type, data):
    """(height, width, comps) values of GL type ``type`` as stored, bottom row first,
    through the unpack state (alignment, row length, skips, byte swapping)."""
    u = c.unpack_store
    dt = np.dtype(_TYPES[type])
    raw = _raw_bytes(data, dt)
    elem = dt.itemsize
    # (an alignment below the element size pads nothing: rows are whole elements)
    start, stride, need = _pbo.image_layout(u, max(c.unpack_alignment, elem), width, height, comps * elem)
    buf = np.zeros(max(need, 0), np.uint8)
    if raw is not None:
        buf[:min(len(raw), len(buf))] = raw[:len(buf)]
    rows = np.stack([buf[start + r * stride: start + r * stride + width * comps * elem]
                     for r in range(height)])
    return rows.view(dt.newbyteorder(">") if (u.swap_bytes and elem > 1) else dt).reshape(height, width, comps)


def unpack_image(c, width, height, format, type, data, raw=False):
    """(height, width, 4) float32 RGBA in [0, 1], bottom row first: the texel values the
    drawpixels texture holds (unorm bytes as b/255, floats as given, then clamped by
    the fragment colour clamp).  ``raw``: for the pixel transfer operations, which
    take the colours unclamped and bytes as pipeline/pixel_transfer.ubyte_to_float
    reads them."""
    dt = np.dtype(_TYPES[type])
    vals = unpack_values(c, width, height, _FORMATS[format], type, data)
    if type == C.GL_FLOAT:
        v = vals.astype(f32)
    elif raw and type == C.GL_UNSIGNED_BYTE:
        v = _PT.ubyte_to_float(vals)
    elif type == C.GL_UNSIGNED_BYTE:
        v = (vals.astype(f32) / f32(255.0)).astype(f32)
    else:
        info = np.iinfo(dt)
        v = (vals.astype(np.float64) / float(info.max)).astype(f32)
    out = np.zeros((height, width, 4), f32)
    out[..., 3] = 1.0
    if format == C.GL_RGBA:
        out[...] = v
    elif format == C.GL_RGB:
        out[..., :3] = v
    elif format == C.GL_LUMINANCE:
        out[..., :3] = v[..., :1]
    elif format == C.GL_LUMINANCE_ALPHA:
        out[..., :3] = v[..., :1]
        out[..., 3] = v[..., 1]
    elif format == C.GL_ALPHA:
        out[..., :3] = 0.0
        out[..., 3] = v[..., 0]
    else:
        out[..., {C.GL_RED: 0, C.GL_GREEN: 1, C.GL_BLUE: 2}[format]] = v[..., 0]
    if raw:
        return out
    with np.errstate(invalid="ignore"):
        return np.clip(out, f32(0), f32(1)).astype(f32)


# --------------------------------------------------------------------------- drawing
def _list_compiling(c):
    return getattr(c, "list_ops", None) is not None and c.batch is None


def _record(c, fn, args):
    """Display lists store glBitmap/glDrawPixels with the image already unpacked
    (dlist.c save_Bitmap / save_DrawPixels unpack at compile time)."""
    from . import lists as _lists
    _lists._sync_current(c)
    c.list_ops.append(("call", fn, args))
    return c.list_execute


def _unpack_buffer_source(c, func, args, pixels, width, height, bpp=None, elem=1, bitmap=False):
    """The image's source with a pixel unpack buffer bound (api/pbo.py), BAD after
    GL_INVALID_OPERATION.  Mesa checks the buffer only where the image is used: at a
    valid raster position in GL_RENDER mode, or compiled into a display list
    (_mesa_DrawPixels, _mesa_Bitmap, dlist.c unpack_image); elsewhere nothing is read."""
    if not _pbo.bound(c) or not (width > 0 and height > 0):
        return pixels
    if not _list_compiling(c) and (not _rp(c).valid or c.render_mode != C.GL_RENDER):
        return b""
    src = _pbo.unpack_source(c, pixels, int(width), int(height), bpp, elem, bitmap)
    if src is _pbo.BAD:
        gl_error(c, C.GL_INVALID_OPERATION, func, args)
    return src


def glBitmap(width, height, xorig, yorig, xmove, ymove, bitmap=None):
    _pbo.refuse_int(bitmap, 7)
    c = ctx()
    args = (width, height, xorig, yorig, xmove, ymove)
    if width < 0 or height < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glBitmap, args)
    bitmap = _unpack_buffer_source(c, glBitmap, args, bitmap, width, height, bitmap=True)
    if bitmap is _pbo.BAD:
        return
    mask = unpack_bitmap(c, int(width), int(height), bitmap) if width > 0 and height > 0 else None
    if _list_compiling(c) and not _record(c, _bitmap, (int(width), int(height), xorig, yorig, xmove,
                                                        ymove, mask, True)):
        return
    if not outside_begin_end(c, glBitmap, args, changes_state=False):
        return
    _bitmap(int(width), int(height), xorig, yorig, xmove, ymove, mask)


class BitmapCache:
    """st_cb_bitmap.c's bitmap cache: glBitmap calls accumulate into a 512 x 32 mask and
    are drawn as one quad when the cache is flushed: by the next glBitmap that does not
    fit or changes colour, z or the scissor enable, and before draws, glClear,
    glReadPixels, glDrawPixels, glFinish/glFlush and the frame read -- but not by state
    changes.  Every flush happens before the flushing command validates its state, so the
    quad is drawn with the per-fragment state of the *last glBitmap call* (verified
    against llvmpipe: bitmap_depth_blend_alpha)."""
    W, H = 512, 32
    Z_EPSILON = 1e-06

    def __init__(self):
        self.empty = True
        self.mask = np.zeros((self.H, self.W), np.bool_)
        self.xpos = self.ypos = 0
        self.zpos = f32(0.0)
        self.color = None
        self.scissor_enabled = False


def _cache(c):
    cache = getattr(c, "_bitmap_cache", None)
    if cache is None:
        cache = c._bitmap_cache = BitmapCache()
    return cache


def validate(c):
    """st_validate_state: the per-fragment state a later cache flush draws with."""
    rs = c.raster_state()
    c._bitmap_validated = rs
    return rs


def flush_bitmap_cache(c, rs=None):
    """st_flush_bitmap_cache; ``rs`` the validated state (default: the last validated)."""
    cache = getattr(c, "_bitmap_cache", None)
    if cache is None or cache.empty:
        return
    if rs is None:
        rs = getattr(c, "_bitmap_validated", None) or validate(c)
    rs = dataclasses.replace(rs, scissor_test=cache.scissor_enabled)
    mask, cache.mask = cache.mask, np.zeros((cache.H, cache.W), np.bool_)
    cache.empty = True
    _px.draw_rect(c.fb, rs, cache.xpos, cache.ypos, cache.W, cache.H, 1.0, 1.0, cache.zpos,
                  mask=mask, const=np.clip(cache.color, 0, 1).astype(f32))
    _quad_drawn(c)


def _quad_drawn(c):
    """st draws glBitmap's, glDrawPixels' and a non-blit glCopyPixels' image as a quad:
    two triangles for GL_PRIMITIVES_GENERATED (measured on libosmesa6)."""
    _occlusion.count_primitives(c, 2)


def _accumulate(c, rs, x, y, width, height, mask):
    """accum_bitmap: False when the bitmap is too big for the cache."""
    cache = _cache(c)
    if width > cache.W or height > cache.H:
        return False
    rp = _rp(c)
    z = rp.position[2]
    scissor = bool(c.scissor_test)
    if not cache.empty:
        px, py = x - cache.xpos, y - cache.ypos
        if (px < 0 or px + width > cache.W or py < 0 or py + height > cache.H
                or not np.array_equal(rp.color, cache.color) or scissor != cache.scissor_enabled
                or abs(float(f32(z - cache.zpos))) > cache.Z_EPSILON):
            flush_bitmap_cache(c, rs)
    if cache.empty:
        px, py = 0, (cache.H - height) // 2
        cache.xpos, cache.ypos, cache.zpos = x, y - py, z
        cache.empty = False
        cache.color = rp.color.copy()
        cache.scissor_enabled = scissor
    cache.mask[py:py + height, px:px + width] |= mask
    return True


def _bitmap(width, height, xorig, yorig, xmove, ymove, mask, from_list=False):
    c = ctx()
    rp = _rp(c)
    if not rp.valid:
        return
    if c.render_mode != C.GL_RENDER:
        _select.pixel_token(c, C.GL_BITMAP_TOKEN)     # drawpix.c: the raster position still moves
    elif mask is not None:
        x = c_floor(f32(f32(rp.position[0] + _EPS) - f32(xorig)))
        y = c_floor(f32(f32(rp.position[1] + _EPS) - f32(yorig)))
        if from_list:                 # a list's bitmap is a texture: flush, then draw now
            flush_bitmap_cache(c)
        rs = validate(c)
        if from_list or not _accumulate(c, rs, x, y, width, height, mask):
            const = np.clip(rp.color, 0, 1).astype(f32)
            _px.draw_rect(c.fb, rs, x, y, width, height, 1.0, 1.0, rp.position[2], mask=mask,
                          const=const)
            _quad_drawn(c)
    p = rp.position.copy()
    p[0] = f32(p[0] + f32(xmove))
    p[1] = f32(p[1] + f32(ymove))
    rp.position = p


def glDrawPixels(width, height, format, type, pixels):
    _pbo.refuse_int(pixels, 5)
    c = ctx()
    args = (width, height, format, type)
    # PyOpenGL's image input converter resets the *pack* state first (images.py)
    c.pack_alignment = 1
    if width < 0 or height < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glDrawPixels, args)
    stencil = format == C.GL_STENCIL_INDEX
    # (GL_BITMAP: colour indices only here; Mesa takes GL_STENCIL_INDEX bitmaps too, but
    # libosmesa6 22.3 then loops printing "Unsupported format/type", so they stay refused)
    bitmap = type == C.GL_BITMAP and format == C.GL_COLOR_INDEX
    if ((format not in _FORMATS and format not in _INDEX_DEPTH and not stencil)
            or (type not in _TYPES and not bitmap)):
        return gl_error(c, C.GL_INVALID_ENUM, glDrawPixels, args)
    if (stencil and not c.fb.stencil_bits) or (format == C.GL_DEPTH_COMPONENT and not c.fb.depth_bits):
        return gl_error(c, C.GL_INVALID_OPERATION, glDrawPixels, args)      # (drawpix.c: no such buffer)
    elem = 1 if bitmap else np.dtype(_TYPES[type]).itemsize
    pixels = _unpack_buffer_source(c, glDrawPixels, args, pixels, width, height, _FORMATS.get(format, 1) * elem, elem,
                                   bitmap)
    if pixels is _pbo.BAD:
        return
    if not (width and height):
        img = None
    elif format == C.GL_COLOR_INDEX:
        img = _color_index_image(c, int(width), int(height), type, pixels)
    elif format == C.GL_DEPTH_COMPONENT:
        img = _DepthImage(_depth_values(c, int(width), int(height), type, pixels))
    elif stencil:      # the indices (floats truncated) to 8 bits: _mesa_unpack_stencil_span, a ubyte texture
        # (measured on llvmpipe: GL_INDEX_SHIFT/OFFSET and GL_MAP_STENCIL change nothing here,
        # though GL 1.5 3.6.5 applies them; glReadPixels does apply them)
        img = (unpack_values(c, int(width), int(height), 1, type, pixels)[..., 0].astype(np.int64)
               & 0xFF).astype(np.uint8)
    else:
        # with transfer operations on, the raw colours (applied when drawn, as st's
        # drawpixels shader applies them)
        # (a display list keeps both: the operations apply when it is called, dlist.c
        # save_DrawPixels storing the client's image)
        raw = c.pixel_transfer.color_active or _list_compiling(c)
        img = unpack_image(c, int(width), int(height), format, type, pixels, raw=raw)
        if raw:
            plain = unpack_image(c, int(width), int(height), format, type, pixels) if _list_compiling(c) else None
            img = _RawColors(img, plain)
    if _list_compiling(c) and not _record(c, _draw_pixels, (int(width), int(height), img)):
        return
    if not outside_begin_end(c, glDrawPixels, args, changes_state=False):
        return
    _draw_pixels(int(width), int(height), img)


class _RawColors:
    """A glDrawPixels image unpacked for the pixel transfer operations, and (in a
    display list) as drawn without them."""
    def __init__(self, rgba, plain=None):
        self.rgba, self.plain = rgba, plain


class _DepthImage:
    """A glDrawPixels depth image: window z per pixel, the transfer operations applied."""
    def __init__(self, z):
        self.z = z


_INDEX_DEPTH = (C.GL_COLOR_INDEX, C.GL_DEPTH_COMPONENT)


def _color_index_image(c, width, height, type, data):
    """GL_COLOR_INDEX in RGBA mode (GL 1.5 3.6.5 Index Lookup): the I_TO_R/G/B/A maps at
    index & (size - 1).  Measured on llvmpipe: GL_INDEX_SHIFT and GL_INDEX_OFFSET change
    nothing here (texture uploads do apply them), nor do the colour scale, bias and
    GL_MAP_COLOR afterwards."""
    idx = np.trunc(_index_run(c, width, height, type, data).astype(np.float64))
    return _skipped_again(c, _PT.index_to_rgba(idx, _PT.PixelTransferState(), c.pixel_maps))


def _skipped_again(c, rgba):
    """texstore_rgba then reads the temporary RGBA8 image of those width * height colours
    with the client's unpack state once more (its skips, row length and alignment, the
    temporary's rows width pixels long): measured on llvmpipe, e.g. GL_UNPACK_SKIP_PIXELS
    2 starts the image at the fifth index.  Past the temporary's end Mesa reads
    uninitialised memory: zeros here."""
    u = c.unpack_store
    height, width = rgba.shape[:2]
    if not (u.skip_pixels or u.skip_rows or u.row_length):
        return rgba
    start, stride, _ = _pbo.image_layout(u, c.unpack_alignment, width, height, 4)
    flat = np.zeros((start // 4 + (height - 1) * (stride // 4) + width + 1, 4), rgba.dtype)
    n = min(len(flat), width * height)
    flat[:n] = rgba.reshape(-1, 4)[:n]
    rows = [flat[start // 4 + r * (stride // 4):][:width] for r in range(height)]
    return np.stack(rows)


def _index_run(c, width, height, type, data):
    """(height, width) colour indices as st's drawpixels texstore reads them
    (_mesa_unpack_color_index_to_rgba_float: width * height indices extracted in one run
    from the image's first pixel, so the skips place the start but rows are neither
    padded to the alignment nor GL_UNPACK_ROW_LENGTH apart; measured on llvmpipe).
    GL_BITMAP: a run of bits from bit GL_UNPACK_SKIP_PIXELS % 8 of the first byte, in
    GL_UNPACK_LSB_FIRST order (extract_uint_indexes)."""
    u, n = c.unpack_store, width * height
    if type == C.GL_BITMAP:
        start = _bitmap_layout(u, c.unpack_alignment, width, height)[0]
        off = u.skip_pixels & 7
        run = _bytes_from(data, np.uint8, start, (off + n + 7) // 8)
        return np.unpackbits(run, bitorder="little" if u.lsb_first else "big")[off:off + n].reshape(height, width)
    dt = np.dtype(_TYPES[type])
    start = _pbo.image_layout(u, max(c.unpack_alignment, dt.itemsize), width, height, dt.itemsize)[0]
    run = _bytes_from(data, dt, start, n * dt.itemsize)
    return run.view(dt.newbyteorder(">") if (u.swap_bytes and dt.itemsize > 1) else dt).reshape(height, width)


def _bytes_from(data, dtype, start, count):
    """``count`` bytes of the client image from byte ``start`` (zeros past its end)."""
    raw = _raw_bytes(data, dtype)
    out = np.zeros(count, np.uint8)
    if raw is not None:
        part = raw[start:start + count]
        out[:len(part)] = part
    return out


def _depth_values(c, width, height, type, data):
    """Depth images as window z: GL_DEPTH_SCALE and GL_DEPTH_BIAS (4.3.2's
    _mesa_scale_and_bias_depth) and the clamp to [0, 1] after the conversion to float:
    unsigned integers normalised (GL 1.5 table 3.6), signed ones as Mesa's image.c
    conversion, (2 v + 1) / (2^n - 1) with 0 kept 0 (measured: a byte 1 writes 3 / 255),
    negatives clamped only after the scale and bias (_mesa_unpack_depth_span).
    GL_UNSIGNED_SHORT images go through st's Z16 drawpixels texture: with a scale or
    bias, _mesa_unpack_depth_span stores (GLushort)(z * 65535.0f), which llvmpipe reads
    back as u * (1 / 65535.0f) (measured exact); without, the values are copied."""
    vals = unpack_values(c, width, height, 1, type, data)[..., 0]
    pt = c.pixel_transfer
    if type == C.GL_FLOAT:
        z = vals.astype(f32)
    elif type == C.GL_UNSIGNED_BYTE:
        z = _PT.ubyte_to_float(vals)
    elif type == C.GL_UNSIGNED_SHORT:
        z = (vals.astype(f32) * f32(1.0 / 65535.0)).astype(f32)
        if not pt.depth_active:
            return z
        u16 = np.trunc(_PT.apply_depth(z, pt) * f32(65535.0))
        return (u16.astype(f32) * f32(1.0 / 65535.0)).astype(f32)
    elif np.iinfo(vals.dtype).min == 0:
        z = (vals.astype(np.float64) / float(np.iinfo(vals.dtype).max)).astype(f32)
    else:
        z = (f32(2.0) * vals.astype(f32) + f32(1.0)) * f32(1.0 / (2.0 * np.iinfo(vals.dtype).max + 1.0))
        z = np.where(vals == 0, f32(0), z).astype(f32)    # (clamped after the scale and bias)
    return _PT.apply_depth(z, pt)


def _lround(v):
    """lroundf (half away from zero): where glDrawPixels / glCopyPixels put the image's
    lower-left corner from the raster position."""
    v = float(v)
    if not math.isfinite(v):
        return INT_MIN        # (c_floor: far outside the window)
    return int(math.copysign(math.floor(abs(v) + 0.5), v))


def _draw_pixels(width, height, img):
    c = ctx()
    rp = _rp(c)
    if not rp.valid or img is None:
        return
    if c.render_mode != C.GL_RENDER:
        return _select.pixel_token(c, C.GL_DRAW_PIXEL_TOKEN)
    x, y = _lround(rp.position[0]), _lround(rp.position[1])
    flush_bitmap_cache(c)
    zx, zy = c.pixel_zoom
    _quad_drawn(c)      # (every format: llvmpipe exports stencil from the shader)
    if isinstance(img, _DepthImage):
        # GL 1.5 4.3.1: depth fragments with the raster colour (st_cb_drawpixels.c
        # draw_textured_quad writing depth from the texture)
        _px.draw_rect(c.fb, validate(c), x, y, width, height, zx, zy, rp.position[2],
                      mask=np.ones(img.z.shape, np.bool_), const=np.clip(rp.color, 0, 1).astype(f32),
                      zimage=img.z)
        return
    if isinstance(img, _RawColors):
        if c.pixel_transfer.color_active or img.plain is None:
            # GL 1.5 3.6.5 on the GPU path (st_cb_drawpixels.c's shader; pipeline/pixel_transfer.py)
            img = _PT.apply_rgba_gpu(img.rgba, c.pixel_transfer, c.pixel_maps)
        else:
            img = img.plain
    if img.dtype == np.uint8:     # stencil indices
        _px.draw_stencil_rect(c.fb, validate(c), x, y, width, height, zx, zy, img, c.stencil_writemask)
        return
    _px.draw_rect(c.fb, validate(c), x, y, width, height, zx, zy, rp.position[2], image=img)


# (the typed forms, glDrawPixelsub and the others: api/typed.py)


# --------------------------------------------------------------------------- polygon stipple
def glPolygonStipple(mask):
    """GL 1.5 3.5.2: a 32x32 bitmap, unpacked as glBitmap's image is (main/polygon.c
    _mesa_unpack_polygon_stipple); ``None`` (a NULL pointer) changes nothing.  A display
    list stores the pattern unpacked (dlist.c save_PolygonStipple)."""
    _pbo.refuse_int(mask, 1)
    c = ctx()
    if _pbo.bound(c):        # (a NULL pointer is offset 0: main/polygon.c _mesa_map_validate_pbo_source)
        mask = _pbo.unpack_source(c, mask, 32, 32, bitmap=True)
        if mask is _pbo.BAD:
            return gl_error(c, C.GL_INVALID_OPERATION, glPolygonStipple, ())
    rows = None if mask is None else _stipple_words(unpack_bitmap(c, 32, 32, mask))
    if _list_compiling(c) and not _record(c, _polygon_stipple, (rows,)):
        return
    _polygon_stipple(rows)


def _stipple_words(bits):
    """32 rows of a (32, 32) bitmap as 32-bit words, the leftmost pixel in bit 31."""
    return tuple(int(w) for w in np.packbits(bits, axis=1).view(">u4").ravel())


def _polygon_stipple(rows):
    c = ctx()
    if outside_begin_end(c, glPolygonStipple, ()) and rows is not None:
        c.polygon_stipple = rows


def glGetPolygonStipple(mask=None):
    """The pattern packed through the pack state (_mesa_pack_polygon_stipple), as
    PyOpenGL returns it: 128 unsigned bytes."""
    _pbo.refuse_int(mask, 1)
    c = ctx()
    if _pbo.pack_bound(c):
        if mask is None:
            return _pbo.own_array_with_pack_buffer(c, glGetPolygonStipple, (),
                                                   lambda: glGetPolygonStipple(np.zeros(128, np.uint8)))
        if _pbo.is_offset(mask):
            # GL 2.1: ``mask`` is an offset into the pack buffer (PyOpenGL returns it)
            if outside_begin_end(c, glGetPolygonStipple, (), changes_state=False):
                _pbo.pack_bitmap_into_buffer(c, glGetPolygonStipple, (), mask, 32, 32,
                                             lambda out: pack_bitmap(c, _stipple_bits(c), out))
            return mask
    out = np.zeros(128, np.uint8) if mask is None else np.ascontiguousarray(as_array(mask, np.uint8))
    if not outside_begin_end(c, glGetPolygonStipple, (), changes_state=False):
        return out
    pack_bitmap(c, _stipple_bits(c), out)
    return out


def _stipple_bits(c):
    """The (32, 32) bool pattern, bottom row first, leftmost pixel first."""
    words = np.array(c.polygon_stipple, ">u4").view(np.uint8).reshape(32, 4)
    return np.unpackbits(words, axis=1).astype(np.bool_)


glGetPolygonStippleub = glGetPolygonStipple


def sampled_depth(d, bits):
    """Depth values as llvmpipe's sampler reads them from a depth texture of the buffer's
    format (lp_build_unsigned_norm_to_float): Z24 as float(d) * float(1 / (2^24 - 1)); Z32,
    wider than a float's mantissa, from its top 23 bits: (d >> 9) / 2^23 made exact by
    the float bit trick, times float(2^23 / (2^23 - 1))."""
    f32 = np.float32
    if bits == 32:
        return ((d >> 9).astype(np.float32) * f32(2.0 ** -23)) * f32(2.0 ** 23 / (2.0 ** 23 - 1.0))
    return d.astype(np.float32) * f32(1.0 / 16777215.0)


def glCopyPixels(x, y, width, height, type):
    """GL 1.5 §4.3.3: the rectangle at window (x, y) drawn again at the raster position,
    as glDrawPixels would draw it.  st_cb_drawpixels.c st_CopyPixels blits when the zoom
    is 1 and no per-fragment operation applies (blit_copy_pixels: no blending, alpha
    test, depth test (unless GL_ALWAYS without depth writes) or fog), else it draws a
    textured quad; the pixels are the same, except where the source lies outside the
    window: the blit clips those away, the quad draws its texture's zeros there.
    GL_STENCIL copies stencil values and draws no colour, through glStencilMask (checked
    on libosmesa6: also where st's blit_copy_pixels could blit), the scissor and the zoom,
    the source outside the window reading 0.
    The colour blit also needs no logic op and a stencil test, if on, that keeps the
    stencil on every path -- it is then not applied (blit_copy_pixels)."""
    c = ctx()
    args = (x, y, width, height, type)
    if not outside_begin_end(c, glCopyPixels, args, changes_state=False):
        return
    if width < 0 or height < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glCopyPixels, args)
    if type not in (C.GL_COLOR, C.GL_DEPTH, C.GL_STENCIL):
        return gl_error(c, C.GL_INVALID_ENUM, glCopyPixels, args)
    rp = _rp(c)
    if c.render_mode != C.GL_RENDER:
        if width and height:         # drawpix.c: a token in feedback mode, nothing in selection
            _select.pixel_token(c, C.GL_COPY_PIXEL_TOKEN)
        return
    if not rp.valid or width == 0 or height == 0:
        return
    if (type == C.GL_STENCIL and not c.fb.stencil_bits) or (type == C.GL_DEPTH and not c.fb.depth_bits):
        return gl_error(c, C.GL_INVALID_OPERATION, glCopyPixels, args)
    if type == C.GL_COLOR and c.fb.read_color is None:    # glReadBuffer(GL_NONE) (libosmesa6)
        return gl_error(c, C.GL_INVALID_OPERATION, glCopyPixels, args)
    flush_bitmap_cache(c)
    x, y, width, height = int(x), int(y), int(width), int(height)
    fb = c.fb
    # the source rows, bottom row first, with what lies outside the window marked
    gx = np.arange(x, x + width)
    gy = np.arange(y, y + height)
    inside = ((gy >= 0) & (gy < fb.height))[:, None] & ((gx >= 0) & (gx < fb.width))[None, :]
    rows = np.clip(fb.height - 1 - gy, 0, fb.height - 1)
    cols = np.clip(gx, 0, fb.width - 1)
    dx, dy = _lround(rp.position[0]), _lround(rp.position[1])
    zx, zy = c.pixel_zoom
    rs = validate(c)
    if type != C.GL_COLOR:
        _quad_drawn(c)
    if type == C.GL_STENCIL:
        src = np.where(inside, fb.stencil[rows][:, cols], 0).astype(np.uint8)
        _px.draw_stencil_rect(fb, rs, dx, dy, width, height, zx, zy, src, c.stencil_writemask, copy=True)
        return
    if type == C.GL_DEPTH:
        # GL 1.5 §4.3.3: depth fragments take the raster colour; their window z is the
        # source's as llvmpipe samples a Z24 texture: float(d) * float(1 / (2^24 - 1)),
        # which does not always convert back to d: about a third of the Z24 values above
        # 2^22 * 1.5 come back one higher (checked on libosmesa6).  Outside the window the
        # source reads as 0.
        zimg = sampled_depth(np.where(inside, fb.depth[rows][:, cols], 0), fb.depth_bits)
        _px.draw_rect(fb, rs, dx, dy, width, height, zx, zy, rp.position[2], mask=np.ones_like(inside),
                      const=np.clip(np.asarray(rp.color, np.float32), 0.0, 1.0), zimage=zimg, copy=True)
        return
    transfer = c.pixel_transfer.color_active
    if transfer:       # the copy goes through st's drawpixels shader: never a blit
        img = _PT.ubyte_to_float(np.where(inside[..., None], fb.read_color[rows][:, cols], 0))
        img = _PT.apply_rgba_gpu(img, c.pixel_transfer, c.pixel_maps, top_first=True)
    else:
        img = fb.read_color[rows][:, cols].astype(np.float32) / np.float32(255.0)
    blit = not transfer and (zx == 1.0 and zy == 1.0 and not rs.blend and not rs.alpha_test and not rs.fog
            and (not rs.depth_test or (rs.depth_func == C.GL_ALWAYS and not rs.depth_mask))
            and rs.logic_op is None and (not c.stencil_test or c.stencil_ops == (C.GL_KEEP,) * 3)
            and not _copy_overlaps(fb, rs, x, y, width, height, dx, dy))
    if blit:       # (a stencil test whose ops all keep does not stop the blit, nor apply)
        rs = dataclasses.replace(rs, stencil=None)
    else:
        _quad_drawn(c)
    mask = None
    if not inside.all():
        if blit:
            mask = inside
        elif not transfer:
            img[~inside] = 0.0
    _px.draw_rect(fb, rs, dx, dy, width, height, zx, zy, rp.position[2], image=img, mask=mask, copy=True)


def _copy_overlaps(fb, rs, x, y, width, height, dx, dy):
    """Do the source and destination of a glCopyPixels overlap, once clipped (the source
    to the window, the destination to the window and the scissor, each clip applied to
    the other: _mesa_clip_blit)?  Mesa then copies through a texture instead of blitting
    (blit_copy_pixels, _mesa_regions_overlap)."""
    xlo, ylo, xhi, yhi = 0, 0, fb.width, fb.height           # the destination's bounds
    if rs.scissor_test:
        sx, sy, sw, sh = (int(v) for v in rs.scissor)
        xlo, ylo, xhi, yhi = max(xlo, sx), max(ylo, sy), min(xhi, sx + sw), min(yhi, sy + sh)
    # the part of the source inside the window whose destination is inside the bounds
    x0 = max(x, 0, x + (xlo - dx))
    y0 = max(y, 0, y + (ylo - dy))
    x1 = min(x + width, fb.width, x + (xhi - dx))
    y1 = min(y + height, fb.height, y + (yhi - dy))
    if x1 <= x0 or y1 <= y0:
        return False
    ox, oy = dx - x, dy - y
    return x0 < x1 + ox and x0 + ox < x1 and y0 < y1 + oy and y0 + oy < y1


# --------------------------------------------------------------------------- cache flushes
def _flushing(fn):
    """``fn`` with the bitmap cache flushed first (st_Clear, st_ReadPixels, st_glFlush,
    prepare_draw: before they validate, so with the state of the last glBitmap)."""
    def command(*args, **kw):
        c = ctx()
        if getattr(c, "_bitmap_cache", None) is not None and not c._bitmap_cache.empty \
                and not c.in_begin_end and not _list_compiling(c):
            flush_bitmap_cache(c)
        return fn(*args, **kw)
    command.__name__ = command.__qualname__ = fn.__name__
    command.__doc__ = fn.__doc__
    command.__wrapped__ = fn
    return command


def _flush_wrappers():
    from . import arrays as _arrays, lists as _lists
    return {n: _flushing(getattr(mod, n))
            for mod, names in ((_state, ("glClear", "glFinish", "glFlush")), (_query, ("glReadPixels",)),
                               (_arrays, ("glDrawArrays", "glDrawElements")),
                               (_lists, ("glCallList", "glCallLists")))
            for n in names}


globals().update(_flush_wrappers())


# --------------------------------------------------------------------------- queries
def _color_query(v):
    return [float(t) for t in v]


_query._GETTERS.update({
    C.GL_CURRENT_RASTER_POSITION: lambda c: _color_query(c.raster_pos.position),
    C.GL_CURRENT_RASTER_POSITION_VALID: lambda c: [int(c.raster_pos.valid)],
    C.GL_CURRENT_RASTER_COLOR: lambda c: _color_query(c.raster_pos.color),
    C.GL_CURRENT_RASTER_DISTANCE: lambda c: [float(c.raster_pos.distance)],
    # (the active unit's: get.c, GL_INVALID_OPERATION past the coordinate units as the
    # other per-unit coordinate state, api/multitexture.py)
    C.GL_CURRENT_RASTER_TEXTURE_COORDS: lambda c: _query.INVALID_OPERATION if _mt.past_coord_units(c) else
    _color_query(_rp(c).texcoords[_mt.coord_unit(c)]),
    C.GL_CURRENT_RASTER_INDEX: lambda c: [1],
    C.GL_ZOOM_X: lambda c: [c.pixel_zoom[0]],
    C.GL_ZOOM_Y: lambda c: [c.pixel_zoom[1]],
    C.GL_UNPACK_SWAP_BYTES: lambda c: [int(c.unpack_store.swap_bytes)],
    C.GL_UNPACK_LSB_FIRST: lambda c: [int(c.unpack_store.lsb_first)],
    C.GL_UNPACK_ROW_LENGTH: lambda c: [c.unpack_store.row_length],
    C.GL_UNPACK_SKIP_ROWS: lambda c: [c.unpack_store.skip_rows],
    C.GL_UNPACK_SKIP_PIXELS: lambda c: [c.unpack_store.skip_pixels],
    C.GL_PACK_SWAP_BYTES: lambda c: [int(c.pack_store.swap_bytes)],
    C.GL_PACK_LSB_FIRST: lambda c: [int(c.pack_store.lsb_first)],
    C.GL_PACK_ROW_LENGTH: lambda c: [c.pack_store.row_length],
    C.GL_PACK_SKIP_ROWS: lambda c: [c.pack_store.skip_rows],
    C.GL_PACK_SKIP_PIXELS: lambda c: [c.pack_store.skip_pixels],
    C.GL_UNPACK_IMAGE_HEIGHT: lambda c: [c.unpack_store.image_height],
    C.GL_UNPACK_SKIP_IMAGES: lambda c: [c.unpack_store.skip_images],
    C.GL_PACK_IMAGE_HEIGHT: lambda c: [c.pack_store.image_height],
    C.GL_PACK_SKIP_IMAGES: lambda c: [c.pack_store.skip_images],
    C.GL_POLYGON_STIPPLE: lambda c: [int(bool(c.caps.get(C.GL_POLYGON_STIPPLE)))],
})
# glGetIntegerv maps colours linearly (1.0 -> INT_MAX)
_query._COLOR_PNAMES = tuple(_query._COLOR_PNAMES) + (C.GL_CURRENT_RASTER_COLOR,)

# attribute groups (attrib.c): the raster position is GL_CURRENT_BIT, the zoom
# GL_PIXEL_MODE_BIT, the unpack state GL_CLIENT_PIXEL_STORE_BIT
_cur_attrs, _cur_caps = _attrib.GROUPS[C.GL_CURRENT_BIT]
if "raster_pos" not in _cur_attrs:
    _attrib.GROUPS[C.GL_CURRENT_BIT] = (tuple(_cur_attrs) + ("raster_pos",), _cur_caps)
_pm_attrs, _pm_caps = _attrib.GROUPS.get(C.GL_PIXEL_MODE_BIT, ((), ()))
if "pixel_zoom" not in _pm_attrs:
    # (attrib.c: the read buffer is GL_PIXEL_MODE_BIT's, api/color_buffers.py)
    _attrib.GROUPS[C.GL_PIXEL_MODE_BIT] = (tuple(_pm_attrs) + ("pixel_zoom", "read_buffer"), _pm_caps)
if "unpack_store" not in _attrib.CLIENT_GROUPS[C.GL_CLIENT_PIXEL_STORE_BIT]:
    _attrib.CLIENT_GROUPS[C.GL_CLIENT_PIXEL_STORE_BIT] = (
        tuple(_attrib.CLIENT_GROUPS[C.GL_CLIENT_PIXEL_STORE_BIT]) + ("unpack_store", "pack_store"))

__all__ = [n for n in dir() if n.startswith("gl") and callable(globals()[n])]
