"""Texture sampling and the texture environment as llvmpipe computes them (GL 1.5 spec
3.8.8 - 3.8.13, Mesa 22.3 gallivm).

The texture arrives as ``texels`` (height, width, 4) uint8, RGBA after the base format's
expansion (ALPHA (0,0,0,A), LUMINANCE (L,L,L,1), RGB (R,G,B,1), ...: the swizzles of the
sampler view), and ``tp`` int64[TP_SIZE] (sizes, filter, wraps, sampling path, env
combine modes).  ``tf`` float32[8] holds the environment colour and the border colour.

Two sampling paths, as lp_bld_sample_soa.c chooses (``use_aos``): an 8-bit format whose
wrap modes are both GL_REPEAT or GL_CLAMP_TO_EDGE is sampled by lp_bld_sample_aos.c in
integers (linear filtering with 8-bit weights on unorm8 texels, lp_build_lerp with
prescaled weights, rounded: ``v0 + ((w * (v1 - v0) + 128) >> 8)``); GL_CLAMP on either
axis needs the border colour, which only the float (SoA) path has: texels converted to
float, float weights, ``fma(w, v1 - v0, v0)`` (lp_build_lerp on floats, llvm.fmuladd).
Either way a texel becomes float as lp_build_unsigned_norm_to_float does,
``i * fl32(1/255)`` (checked on all 256 values against libosmesa6 with a float buffer).

The environment (texstate.c calculate_derived_texenv: each legacy mode becomes a combine
mode per base format; a combine whose first source is the incoming colour is a plain
copy) is two small codes, ``tp[TP_MODE_RGB]`` and ``tp[TP_MODE_A]`` (ENV_* below), set up
by ``api/texture.py``; INTERPOLATE is GLSL's lrp lowered by NIR as ``x*(1-a) + y*a``.
"""
import numpy as np
from numba import njit

from .arith import fma32

TP_WIDTH, TP_HEIGHT, TP_LINEAR, TP_WRAP_S, TP_WRAP_T, TP_AOS, TP_MODE_RGB, TP_MODE_A = range(8)
TP_SIZE = 8
# wrap codes (PIPE_TEX_WRAP_*)
WRAP_REPEAT, WRAP_CLAMP, WRAP_CLAMP_TO_EDGE = 0, 1, 2
# combine codes: the incoming fragment colour (PREVIOUS), the texture, their product,
# lrp(Cf, Ct, At) (GL_DECAL on RGBA), lrp(Cf, Cc, Ct) (GL_BLEND), lrp(Af, Ac, At) (GL_BLEND
# alpha of an intensity texture), their sum (GL_ADD, saturated as emit_texenv saturates)
ENV_PREVIOUS, ENV_TEXTURE, ENV_MODULATE, ENV_DECAL, ENV_BLEND, ENV_ADD = range(6)

_ONE = np.float32(1.0)
_ZERO = np.float32(0.0)
_HALF = np.float32(0.5)
_INV255 = np.float32(1.0 / 255.0)
_F256 = np.float32(256.0)
_BELOW_ONE = np.float32(0.99999994)     # lp_build_fract_safe: the largest float below 1


@njit(cache=True, error_model="numpy", inline="always")
def unorm8_to_float(v):
    """lp_build_unsigned_norm_to_float for 8 bits: SIToFP then a multiply by fl32(1/255)."""
    return np.float32(np.float32(v) * _INV255)


@njit(cache=True, error_model="numpy", inline="always")
def _ifloor(x):
    return np.int64(np.floor(x))


@njit(cache=True, error_model="numpy", inline="always")
def _fract(x):
    return np.float32(x - np.float32(np.floor(x)))


@njit(cache=True, error_model="numpy", inline="always")
def _is_pot(n):
    return (n & (n - 1)) == 0


@njit(cache=True, error_model="numpy", inline="always")
def _wrap_nearest(coord, length, wrap):
    """Texel index for nearest filtering along one axis, ``coord`` normalised
    (lp_build_sample_wrap_nearest_int / lp_build_sample_wrap_nearest): REPEAT of a power
    of two masks floor(s*len), of another size truncates fract(s)*len (fract_safe keeps it
    below 1); the clamps truncate s*len and clamp to [0, len - 1] (GL_CLAMP with nearest
    filtering reaches no border texel)."""
    scaled = np.float32(coord * np.float32(length))
    if wrap == WRAP_REPEAT:
        if _is_pot(length):
            return _ifloor(scaled) & (length - 1)
        f = min(_fract(coord), _BELOW_ONE)
        return np.int64(np.float32(f * np.float32(length)))
    if not (scaled == scaled):
        return 0
    i = np.int64(max(min(scaled, np.float32(1 << 30)), np.float32(-(1 << 30))))   # itrunc
    return min(max(i, 0), length - 1)


@njit(cache=True, error_model="numpy", inline="always")
def _wrap_linear_int(coord, length, wrap):
    """(i0, i1, weight 0..255) for the 8-bit linear path along one axis
    (lp_build_sample_image_linear + lp_build_sample_wrap_linear_int, block length 1):
    s*len*256 rounded half to even, minus 128 (half a texel), >> 8 and & 255."""
    if wrap == WRAP_REPEAT and not _is_pot(length):
        # lp_build_coord_repeat_npot_linear_int: the weight from fract(s)*len*256
        lf = np.float32(length)
        c = np.int64(np.rint(np.float32(np.float32(_fract(coord) * lf) * _F256))) - 128
        w = c & 255
        i0 = c >> 8
        if i0 < 0:
            i0 = length - 1
        i0 = min(i0, length - 1)
        i1 = i0 + 1 if i0 != length - 1 else 0
        return i0, i1, w
    c = np.int64(np.rint(np.float32(coord * np.float32(length * 256)))) - 128
    w = c & 255
    i0 = c >> 8
    if wrap == WRAP_REPEAT:
        i0 &= length - 1
        i1 = (i0 + 1) & (length - 1)
        return i0, i1, w
    # GL_CLAMP_TO_EDGE: the second texel is the next one only when the first is inside
    # [0, len - 2]; both are then clamped
    inside = i0 >= 0 and i0 < length - 1
    i0 = min(max(i0, 0), length - 1)
    i1 = i0 + 1 if inside else i0
    return i0, i1, w


@njit(cache=True, error_model="numpy", inline="always")
def _lerp8(w, v0, v1):
    """lp_build_lerp on unorm8 with prescaled weights, rounded: v0 + (w*(v1 - v0) + 128) >> 8
    (fitted on libosmesa6: 256 of 256 float-buffer pixels over random texels, where the
    truncating form matched 56)."""
    return v0 + ((w * (v1 - v0) + 128) >> 8)


@njit(cache=True, error_model="numpy", inline="always")
def _wrap_linear_float(coord, length, wrap):
    """(i0, i1, weight) for the float linear path (lp_build_sample_wrap_linear); an index
    outside [0, len - 1] (GL_CLAMP only) reads the border colour."""
    lf = np.float32(length)
    if wrap == WRAP_REPEAT:
        x = np.float32(np.float32(coord * lf) - _HALF)
        i0 = _ifloor(x)
        w = np.float32(x - np.float32(i0))
        if _is_pot(length):
            return i0 & (length - 1), (i0 + 1) & (length - 1), w
        i0 = (i0 + 1024 * length) % length
        return i0, (i0 + 1 if i0 != length - 1 else 0), w
    x = np.float32(coord * lf)
    if wrap == WRAP_CLAMP_TO_EDGE:
        x = min(x, lf)
        x = max(np.float32(x - _HALF), _ZERO)
        i0 = _ifloor(x)
        w = np.float32(x - np.float32(i0))
        return i0, min(i0 + 1, length - 1), w
    # GL_CLAMP: clamp to [0, len], half a texel back: the border is half a texel away
    x = np.float32(min(max(x, _ZERO), lf) - _HALF)
    i0 = _ifloor(x)
    w = np.float32(x - np.float32(i0))
    return i0, i0 + 1, w


@njit(cache=True, error_model="numpy", inline="always")
def _texel_float(texels, tf, i, j, ch, width, height):
    """A texel as float, the border colour outside the image (GL_CLAMP)."""
    if i < 0 or j < 0 or i >= width or j >= height:
        return tf[4 + ch]
    return unorm8_to_float(texels[j, i, ch])


@njit(cache=True, error_model="numpy", inline="always")
def sample(texels, tp, tf, s, t, ch):
    """Channel ``ch`` of the filtered texel at normalised (s, t) (image row 0 = t near 0)."""
    width, height = tp[TP_WIDTH], tp[TP_HEIGHT]
    if not (s == s):
        s = _ZERO
    if not (t == t):
        t = _ZERO
    if tp[TP_LINEAR] == 0:
        i = _wrap_nearest(s, width, tp[TP_WRAP_S])
        j = _wrap_nearest(t, height, tp[TP_WRAP_T])
        return unorm8_to_float(texels[j, i, ch])
    if tp[TP_AOS]:
        i0, i1, ws = _wrap_linear_int(s, width, tp[TP_WRAP_S])
        j0, j1, wt = _wrap_linear_int(t, height, tp[TP_WRAP_T])
        lo = _lerp8(ws, np.int64(texels[j0, i0, ch]), np.int64(texels[j0, i1, ch]))
        hi = _lerp8(ws, np.int64(texels[j1, i0, ch]), np.int64(texels[j1, i1, ch]))
        return unorm8_to_float(_lerp8(wt, lo, hi))
    i0, i1, ws = _wrap_linear_float(s, width, tp[TP_WRAP_S])
    j0, j1, wt = _wrap_linear_float(t, height, tp[TP_WRAP_T])
    v00 = _texel_float(texels, tf, i0, j0, ch, width, height)
    v01 = _texel_float(texels, tf, i1, j0, ch, width, height)
    v10 = _texel_float(texels, tf, i0, j1, ch, width, height)
    v11 = _texel_float(texels, tf, i1, j1, ch, width, height)
    lo = fma32(ws, np.float32(v01 - v00), v00)
    hi = fma32(ws, np.float32(v11 - v10), v10)
    return fma32(wt, np.float32(hi - lo), lo)


@njit(cache=True, error_model="numpy", inline="always")
def _lrp(x, y, a):
    """GLSL lrp(x, y, a) as NIR lowers it for llvmpipe: x*(1-a) + y*a."""
    return np.float32(np.float32(x * np.float32(_ONE - a)) + np.float32(y * a))


@njit(cache=True, error_model="numpy", inline="always")
def _combine(mode, cf, ct, cc, at):
    if mode == ENV_PREVIOUS:
        return cf
    if mode == ENV_TEXTURE:
        return ct
    if mode == ENV_MODULATE:
        return np.float32(ct * cf)
    if mode == ENV_DECAL:
        return _lrp(cf, ct, at)
    if mode == ENV_ADD:
        return min(max(np.float32(ct + cf), _ZERO), _ONE)
    return _lrp(cf, cc, ct)          # ENV_BLEND: the texture colour weighs the env colour


@njit(cache=True, error_model="numpy")
def texenv(texels, tp, tf, s, t, r, g, b, a):
    """The fragment colour after the texture environment (ff_fragment_shader.cpp
    emit_texenv; the results of [0, 1] inputs stay in [0, 1], so its saturate changes
    nothing)."""
    tr = sample(texels, tp, tf, s, t, 0)
    tg = sample(texels, tp, tf, s, t, 1)
    tb = sample(texels, tp, tf, s, t, 2)
    ta = sample(texels, tp, tf, s, t, 3)
    m = tp[TP_MODE_RGB]
    r2 = _combine(m, r, tr, tf[0], ta)
    g2 = _combine(m, g, tg, tf[1], ta)
    b2 = _combine(m, b, tb, tf[2], ta)
    ma = tp[TP_MODE_A]
    if ma == ENV_BLEND:          # intensity: INTERPOLATE(constant, previous, texture alpha)
        a2 = _lrp(a, tf[3], ta)
    else:
        a2 = _combine(ma, a, ta, tf[3], ta)
    return r2, g2, b2, a2
