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

Mipmaps (``texenv_mip``): the levels sampled are stacked in ``texels`` (the base level
first) and listed in ``tp``.  The level of detail is llvmpipe's with Mesa 22.3's default
GALLIVM_PERF (lp_bld_sample.c): one LOD per 2x2 quad from the differences of the quad's
top-left pixel's coordinates to its right and lower neighbours' (``quad_rho2``),
rho^2 = max(dsdx^2 + dtdx^2, dsdy^2 + dtdy^2) in texels of the base level without a
square root, then ``lod_levels``: the exponent of rho^2 for a nearest mip filter, else
half of gallivm's piecewise-linear fast log2; minified when lod > 0 (c = 0 for every
filter pair, not GL 1.5's c = 0.5).  The 8-bit path blends two levels with an 8-bit
weight, the float path with the float one (``sample_mip``).

Cube maps (``texenv_cube``, ``texenv_cube_mip``): the face and its (s, t) from the
direction as lp_build_cube_lookup computes them, then the face sampled as a 2D level with
CLAMP_TO_EDGE (non-seamless, the legacy default); with a level of detail, one per pixel
from the quad's per-pixel derivatives through the lookup's quotient rule (a mip filter)
or the quad's top-left pixel's (none).

3D textures (``texenv_3d``, ``texenv_3d_mip``): each level's slices stacked; nearest, or
the trilinear filter of lp_bld_sample_aos.c / lp_bld_sample_soa.c with dims = 3 (the
bilinear lerp of slice k0, of slice k1, then the lerp of the two by the r weight, in
8-bit fixed point on the AoS path, fused in float on the SoA one, which GL_CLAMP on any
axis chooses); the level of detail one per quad from the 3D rho (lp_build_rho: the r
difference times the depth, squared, added after s and t).  Checked on libosmesa6:
every filter pair, wrap and border of tests/test_texture3d.py exact.

The environment (texstate.c calculate_derived_texenv: each legacy mode becomes a combine
mode per base format; a combine whose first source is the incoming colour is a plain
copy) is two small codes, ``tp[TP_MODE_RGB]`` and ``tp[TP_MODE_A]`` (ENV_* below), set up
by ``api/texture.py``; INTERPOLATE is GLSL's lrp lowered by NIR as ``x*(1-a) + y*a``.
A GL_COMBINE environment is ENV_COMBINE with its functions, sources, operands and scales
in ``tp[TP_COMB:]`` (api/combine.py), computed by ``combine_env`` as the fixed-function
program does (one_unit_combine on one unit, raster._multi_combine on several).
"""
import numpy as np
from numba import njit

from .arith import bits_float, float_bits, fma32

TP_WIDTH, TP_HEIGHT, TP_LINEAR, TP_WRAP_S, TP_WRAP_T, TP_AOS, TP_MODE_RGB, TP_MODE_A = range(8)
# the level-of-detail part (read only by the mipmap kernels): the minification image
# filter, the mip filter (MIP_*), the last level (levels 0 .. last, relative to
# GL_TEXTURE_BASE_LEVEL), whether the base level's width / height are powers of two (the
# sampler's static pot_width / pot_height, which decide the wrap code of every level),
# the LOD_* adjustments, whether the LOD of the other quad of a 4x2 vector matters (the
# float path with different min and mag filters: sample_mip), then per level its first
# row in the stacked texels, width, height
TP_MIN_LINEAR, TP_MIP, TP_LAST, TP_POT_S, TP_POT_T, TP_LOD_FLAGS, TP_PAIR = range(8, 15)
TP_SLOT = 15       # a multi-unit draw: which of the rasteriser's coordinate slots is the unit's
TP_LEVELS = 16
MAX_LEVELS = 15
# a GL_COMBINE environment (tp[TP_MODE_RGB] == ENV_COMBINE; api/texture.py combine_codes):
# the RGB and alpha functions (CM_*), their scales as the shifts Mesa emits them
# (ff_fragment_shader.cpp emit_texenv: 0 for the EXT dot3 functions' ignored scales), then
# the four RGB sources (SRC_*) and operands (OP_*), then the four alpha ones (the fourth:
# NV_texture_env_combine4's, read by the ADD_PRODUCTS functions only)
TP_COMB = TP_LEVELS + 3 * MAX_LEVELS
TP_CM_RGB, TP_CM_A, TP_SHIFT_RGB, TP_SHIFT_A = TP_COMB, TP_COMB + 1, TP_COMB + 2, TP_COMB + 3
# (_arg: an operand 4 after its source)
TP_SRC_RGB, TP_OP_RGB, TP_SRC_A, TP_OP_A = TP_COMB + 4, TP_COMB + 8, TP_COMB + 12, TP_COMB + 16
TP_CROSSBAR = TP_COMB + 20     # some source names another unit's texture (a multi-unit draw)
# ADD_SIGNED with argument 0 or 1 a compile-time constant (GL_ZERO, GL_ONE, a unit not
# drawn): 1 + that argument, else 0, for RGB and alpha (_function)
TP_FOLD_RGB, TP_FOLD_A = TP_COMB + 21, TP_COMB + 22
TP_MULTI_COMBINE = TP_COMB + 23  # (row 0 of a multi-unit draw) some unit is GL_COMBINE
TP_CUBE = TP_COMB + 24         # a cube map (read by a multi-unit draw: raster._unit_sample)
# a 3D texture (GL 1.2; raster's kernels 6 and 7: texenv_3d, texenv_3d_mip; a multi-unit
# draw's row: raster._unit_sample, texel_3d, texel_3d_mip): a flag, the
# base level's depth, the r wrap, whether the depth is a power of two
# (pot_depth), then each level's depth (its slices one after the other from its first
# row, slice k at rows row0 + k * height)
TP_3D = TP_COMB + 25
TP_DEPTH, TP_WRAP_R, TP_POT_R = TP_COMB + 26, TP_COMB + 27, TP_COMB + 28
TP_DEPTHS = TP_COMB + 29
TP_SIZE = TP_DEPTHS + MAX_LEVELS
# tf: environment colour, border colour, then min_lod, max_lod, lod_bias (st_convert_sampler)
TF_MIN_LOD, TF_MAX_LOD, TF_LOD_BIAS = 8, 9, 10
TF_SIZE = 11
MIP_NONE, MIP_NEAREST, MIP_LINEAR = 0, 1, 2
# lp_sampler_static_sampler_state: lod_bias_non_zero, apply_min_lod, apply_max_lod,
# min_max_lod_equal
LOD_BIAS, LOD_MIN, LOD_MAX, LOD_EQUAL = 1, 2, 4, 8
# wrap codes (PIPE_TEX_WRAP_*)
WRAP_REPEAT, WRAP_CLAMP, WRAP_CLAMP_TO_EDGE = 0, 1, 2
# combine codes: the incoming fragment colour (PREVIOUS), the texture, their product,
# lrp(Cf, Ct, At) (GL_DECAL on RGBA), lrp(Cf, Cc, Ct) (GL_BLEND), lrp(Af, Ac, At) (GL_BLEND
# alpha of an intensity texture), their sum (GL_ADD, saturated as emit_texenv saturates)
ENV_PREVIOUS, ENV_TEXTURE, ENV_MODULATE, ENV_DECAL, ENV_BLEND, ENV_ADD = range(6)
ENV_COMBINE = 6        # GL_COMBINE: the TP_COMB codes (combine_env)
# combine functions (GL 1.5 table 3.20; ATI_texture_env_combine3's three; GL_COMBINE4_NV's
# ADD and ADD_SIGNED of two products)
(CM_REPLACE, CM_MODULATE, CM_ADD, CM_ADD_SIGNED, CM_INTERPOLATE, CM_SUBTRACT, CM_DOT3_RGB, CM_DOT3_RGBA,
 CM_MODULATE_ADD, CM_MODULATE_SIGNED_ADD, CM_MODULATE_SUBTRACT, CM_ADD_PRODUCTS, CM_ADD_PRODUCTS_SIGNED) = range(13)
# combine sources: the unit's texture, its environment colour, the primary colour, the
# previous unit's result, GL_ZERO, GL_ONE, a crossbar source naming a unit that is not
# drawn (SRC_NONE: _rgb_arg), then SRC_UNIT + i: row i of a multi-unit draw (the
# crossbar, GL 1.5 table 3.21)
SRC_TEXTURE, SRC_CONSTANT, SRC_PRIMARY, SRC_PREVIOUS, SRC_ZERO, SRC_ONE, SRC_NONE, SRC_UNIT = range(8)
OP_COLOR, OP_ONE_MINUS_COLOR, OP_ALPHA, OP_ONE_MINUS_ALPHA = range(4)

_ONE = np.float32(1.0)
_ZERO = np.float32(0.0)
_HALF = np.float32(0.5)
_TWO = np.float32(2.0)
_INV255 = np.float32(1.0 / 255.0)
_F256 = np.float32(256.0)
_BELOW_ONE = np.float32(0.99999994)     # lp_build_fract_safe: the largest float below 1

# The helpers below are ordinary Numba calls, not ``inline="always"``: Numba's own inlining
# types and lowers a helper again at every call site (four channels times the wraps,
# texel fetches and filters: a textured shading kernel took 270 s to compile on the
# loaded 2-core machine), while LLVM inlines the small calls itself at no such cost
# (35 s, the same pixels, a frame no slower: the texture lookups do not vectorise anyway).


@njit(cache=True, error_model="numpy")
def unorm8_to_float(v):
    """lp_build_unsigned_norm_to_float for 8 bits: SIToFP then a multiply by fl32(1/255)."""
    return np.float32(np.float32(v) * _INV255)


@njit(cache=True, error_model="numpy")
def _ifloor(x):
    return np.int64(np.floor(x))


@njit(cache=True, error_model="numpy")
def _fract(x):
    return np.float32(x - np.float32(np.floor(x)))


@njit(cache=True, error_model="numpy")
def _wrap_nearest(coord, length, wrap, pot):
    """Texel index for nearest filtering along one axis, ``coord`` normalised
    (lp_build_sample_wrap_nearest_int / lp_build_sample_wrap_nearest): REPEAT of a power
    of two masks floor(s*len), of another size truncates fract(s)*len (fract_safe keeps it
    below 1); the clamps truncate s*len and clamp to [0, len - 1] (GL_CLAMP with nearest
    filtering reaches no border texel)."""
    scaled = np.float32(coord * np.float32(length))
    if wrap == WRAP_REPEAT:
        if pot:
            return _ifloor(scaled) & (length - 1)
        f = min(_fract(coord), _BELOW_ONE)
        return np.int64(np.float32(f * np.float32(length)))
    if not (scaled == scaled):
        return 0
    i = np.int64(max(min(scaled, np.float32(1 << 30)), np.float32(-(1 << 30))))   # itrunc
    return min(max(i, 0), length - 1)


@njit(cache=True, error_model="numpy")
def _wrap_linear_int(coord, length, wrap, pot):
    """(i0, i1, weight 0..255) for the 8-bit linear path along one axis
    (lp_build_sample_image_linear + lp_build_sample_wrap_linear_int, block length 1):
    s*len*256 rounded half to even, minus 128 (half a texel), >> 8 and & 255."""
    if wrap == WRAP_REPEAT and not pot:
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


@njit(cache=True, error_model="numpy")
def _lerp8(w, v0, v1):
    """lp_build_lerp on unorm8 with prescaled weights, rounded: v0 + (w*(v1 - v0) + 128) >> 8
    (fitted on libosmesa6: 256 of 256 float-buffer pixels over random texels, where the
    truncating form matched 56)."""
    return v0 + ((w * (v1 - v0) + 128) >> 8)


@njit(cache=True, error_model="numpy")
def _wrap_linear_float(coord, length, wrap, pot):
    """(i0, i1, weight) for the float linear path (lp_build_sample_wrap_linear); an index
    outside [0, len - 1] (GL_CLAMP only) reads the border colour."""
    lf = np.float32(length)
    if wrap == WRAP_REPEAT:
        x = np.float32(np.float32(coord * lf) - _HALF)
        i0 = _ifloor(x)
        w = np.float32(x - np.float32(i0))
        if pot:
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


@njit(cache=True, error_model="numpy")
def _texel_float(texels, tf, i, j, ch, row0, width, height):
    """A texel of the level at rows row0.. as float, the border colour outside the image
    (GL_CLAMP)."""
    if i < 0 or j < 0 or i >= width or j >= height:
        return tf[4 + ch]
    return unorm8_to_float(texels[row0 + j, i, ch])


@njit(cache=True, error_model="numpy")
def _sample_unorm8(texels, tp, s, t, ch, row0, width, height, linear):
    """The 8-bit (AoS) filtered texel of one level: nearest, or llvmpipe's integer
    bilinear filter (lp_bld_sample_aos.c)."""
    if not linear:
        i = _wrap_nearest(s, width, tp[TP_WRAP_S], tp[TP_POT_S])
        j = _wrap_nearest(t, height, tp[TP_WRAP_T], tp[TP_POT_T])
        return np.int64(texels[row0 + j, i, ch])
    i0, i1, ws = _wrap_linear_int(s, width, tp[TP_WRAP_S], tp[TP_POT_S])
    j0, j1, wt = _wrap_linear_int(t, height, tp[TP_WRAP_T], tp[TP_POT_T])
    lo = _lerp8(ws, np.int64(texels[row0 + j0, i0, ch]), np.int64(texels[row0 + j0, i1, ch]))
    hi = _lerp8(ws, np.int64(texels[row0 + j1, i0, ch]), np.int64(texels[row0 + j1, i1, ch]))
    return _lerp8(wt, lo, hi)


@njit(cache=True, error_model="numpy")
def _sample_float(texels, tp, tf, s, t, ch, row0, width, height, linear, as_nearest):
    """The float (SoA) filtered texel of one level (lp_bld_sample_soa.c); ``as_nearest``:
    the linear filter standing in for the nearest one, each weight made 1 above 0.5 and
    0 otherwise (lp_build_sample_image_linear with a linear_mask)."""
    if not linear:
        i = _wrap_nearest(s, width, tp[TP_WRAP_S], tp[TP_POT_S])
        j = _wrap_nearest(t, height, tp[TP_WRAP_T], tp[TP_POT_T])
        return unorm8_to_float(texels[row0 + j, i, ch])
    i0, i1, ws = _wrap_linear_float(s, width, tp[TP_WRAP_S], tp[TP_POT_S])
    j0, j1, wt = _wrap_linear_float(t, height, tp[TP_WRAP_T], tp[TP_POT_T])
    if as_nearest:
        ws = _ONE if ws > _HALF else _ZERO
        wt = _ONE if wt > _HALF else _ZERO
    v00 = _texel_float(texels, tf, i0, j0, ch, row0, width, height)
    v01 = _texel_float(texels, tf, i1, j0, ch, row0, width, height)
    v10 = _texel_float(texels, tf, i0, j1, ch, row0, width, height)
    v11 = _texel_float(texels, tf, i1, j1, ch, row0, width, height)
    lo = fma32(ws, np.float32(v01 - v00), v00)
    hi = fma32(ws, np.float32(v11 - v10), v10)
    return fma32(wt, np.float32(hi - lo), lo)


@njit(cache=True, error_model="numpy")
def _no_nan(s, t):
    if not (s == s):
        s = _ZERO
    if not (t == t):
        t = _ZERO
    return s, t


@njit(cache=True, error_model="numpy")
def sample(texels, tp, tf, s, t, ch):
    """Channel ``ch`` of the filtered texel at normalised (s, t) (image row 0 = t near 0)
    of a texture without mipmaps (the one level, one filter)."""
    s, t = _no_nan(s, t)
    width, height, linear = tp[TP_WIDTH], tp[TP_HEIGHT], tp[TP_LINEAR]
    row0 = tp[TP_LEVELS]       # (0 but for a unit after the first of a multi-unit draw)
    if tp[TP_AOS] or not linear:
        return unorm8_to_float(_sample_unorm8(texels, tp, s, t, ch, row0, width, height, linear))
    return _sample_float(texels, tp, tf, s, t, ch, row0, width, height, linear, False)


# ---------------------------------------------------------------------------------------
# level of detail (lp_bld_sample.c lp_build_rho / lp_build_lod_selector, Mesa 22.3 with
# the default GALLIVM_PERF: no rho approximation, no brilinear filtering, one LOD per
# 2x2 quad)
# ---------------------------------------------------------------------------------------

@njit(cache=True, error_model="numpy")
def quad_rho2(s00, t00, s10, t10, s01, t01, width, height):
    """rho squared of a 2x2 quad from its top-left, top-right and bottom-left pixels'
    coordinates (lp_build_packed_ddx_ddy_twocoord: the differences to the top-left
    pixel, for the whole quad), scaled by the base level's size, squared, summed per
    direction and the larger taken (lp_build_rho, no_rho_opt: no square root)."""
    fw, fh = np.float32(width), np.float32(height)
    dsdx = np.float32(np.float32(s10 - s00) * fw)
    dsdy = np.float32(np.float32(s01 - s00) * fw)
    dtdx = np.float32(np.float32(t10 - t00) * fh)
    dtdy = np.float32(np.float32(t01 - t00) * fh)
    rx = np.float32(np.float32(dsdx * dsdx) + np.float32(dtdx * dtdx))
    ry = np.float32(np.float32(dsdy * dsdy) + np.float32(dtdy * dtdy))
    return rx if rx > ry else ry          # maxps


@njit(cache=True, error_model="numpy")
def _exponent(x):
    """lp_build_extract_exponent with bias 0: the biased exponent field minus 127."""
    return ((np.int64(float_bits(x)) >> 23) & 255) - 127


@njit(cache=True, error_model="numpy")
def _fast_log2(x):
    """lp_build_fast_log2: (exponent - 1) + the mantissa as a float in [1, 2)."""
    mant = bits_float(np.int32((float_bits(x) & 0x7FFFFF) | 0x3F800000))
    return np.float32(np.float32(_exponent(x) - 1) + mant)


@njit(cache=True, error_model="numpy", nogil=True)
def lod_levels(tp, tf, rho2):
    """(level0, level1, level weight, minified) from rho squared (lp_build_lod_selector,
    lp_build_nearest_mip_level, lp_build_linear_mip_levels).  With no LOD bias or clamp
    and no linear mip filter, the level is iround(log2(rho)) straight from the exponent
    of rho^2 (lp_build_ilog2_sqrt) and the texture is minified when rho^2 > 1; otherwise
    lod = fast_log2(rho^2) / 2 (+ bias, clamped to [min_lod, max_lod]) is minified when
    > 0, and a linear mip filter takes floor and fraction, a nearest one rounds it
    (half to even: cvtps2dq)."""
    mip, last, flags = tp[TP_MIP], tp[TP_LAST], tp[TP_LOD_FLAGS]
    if flags == 0 and mip != MIP_LINEAR:
        level = (_exponent(rho2) + 1) >> 1
        return min(max(level, 0), last), 0, _ZERO, rho2 > _ONE
    if flags & LOD_EQUAL:
        lod = tf[TF_MIN_LOD]
    else:
        lod = np.float32(_fast_log2(rho2) * _HALF)
        if flags & LOD_BIAS:
            lod = np.float32(lod + tf[TF_LOD_BIAS])
        if flags & LOD_MAX:
            lod = min(lod, tf[TF_MAX_LOD])
        if flags & LOD_MIN:
            lod = max(lod, tf[TF_MIN_LOD])
    minified = lod > _ZERO
    if mip == MIP_LINEAR:
        fl = np.float32(np.floor(lod))
        level0 = np.int64(fl)
        weight = np.float32(lod - fl)
        if level0 < 0:
            return 0, 0, _ZERO, minified
        if level0 >= last:
            return last, last, _ZERO, minified
        return level0, level0 + 1, weight, minified
    level = np.int64(np.rint(lod))
    return min(max(level, 0), last), 0, _ZERO, minified


# the samplers of one level, for the two-level sampler (once separate copies compiled
# without inlining; now that the samplers are ordinary calls, the same functions)
_level_unorm8 = _sample_unorm8
_level_float = _sample_float


@njit(cache=True, error_model="numpy")
def _pair_filter(tp, linear, pair_minified):
    """(filter, as_nearest) of the float path when two quads are shaded together
    (TP_PAIR: sample_mip): a nearest quad whose pair wants the linear filter is
    filtered linearly with its weights rounded."""
    if tp[TP_PAIR] and linear == 0:
        pair_linear = tp[TP_MIN_LINEAR] if pair_minified else tp[TP_LINEAR]
        return pair_linear, pair_linear != 0
    return linear, False


@njit(cache=True, error_model="numpy", nogil=True)
def sample_mip(texels, tp, tf, s, t, ch, level0, level1, weight, minified, pair_minified):
    """Channel ``ch`` of a texture sampled with a level of detail: the minification
    filter on level0 (and level1 blended by ``weight`` with a linear mip filter) when
    minified, the magnification filter on the base level otherwise (lp_build_sample_aos /
    lp_build_sample_mipmap).  The 8-bit path blends the levels with the weight in 8-bit
    fixed point, truncated (lod_fpart.fixed16: fptosi(weight * 256)); the float path with
    fma(weight, c1 - c0, c0).  The float path with different minification and
    magnification filters shades the 4x2 pixels of a vector (two quads) together
    (lp_build_sample_general): when either quad needs the linear filter both are
    filtered linearly, the one wanting nearest with its weights rounded to 0 or 1
    (``pair_minified``: the other quad's switch)."""
    s, t = _no_nan(s, t)
    base = TP_LEVELS + 3 * level0
    row0, width, height = tp[base], tp[base + 1], tp[base + 2]
    if not minified:
        level0, weight = 0, _ZERO
        row0, width, height = tp[TP_LEVELS], tp[TP_WIDTH], tp[TP_HEIGHT]     # (the base level's rows)
        linear = tp[TP_LINEAR]
    else:
        linear = tp[TP_MIN_LINEAR]
    b1 = TP_LEVELS + 3 * level1
    if tp[TP_AOS]:
        c0 = _level_unorm8(texels, tp, s, t, ch, row0, width, height, linear)
        w8 = np.int64(np.float32(weight * _F256))
        if w8 > 0:
            c1 = _level_unorm8(texels, tp, s, t, ch, tp[b1], tp[b1 + 1], tp[b1 + 2], linear)
            c0 = _lerp8(w8, c0, c1)
        return unorm8_to_float(c0)
    linear, as_nearest = _pair_filter(tp, linear, pair_minified)
    c0 = _level_float(texels, tp, tf, s, t, ch, row0, width, height, linear, as_nearest)
    if weight > _ZERO:
        c1 = _level_float(texels, tp, tf, s, t, ch, tp[b1], tp[b1 + 1], tp[b1 + 2], linear, as_nearest)
        c0 = fma32(weight, np.float32(c1 - c0), c0)
    return c0


@njit(cache=True, error_model="numpy")
def _lrp(x, y, a):
    """GLSL lrp(x, y, a) as NIR lowers it for llvmpipe: x*(1-a) + y*a."""
    return np.float32(np.float32(x * np.float32(_ONE - a)) + np.float32(y * a))


@njit(cache=True, error_model="numpy")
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
def _arg(tp, at, j, tex, cc, prim, prev, xt):
    """Argument j of the RGB (``at`` TP_SRC_RGB) or alpha (TP_SRC_A) function: its source
    (ff_fragment_shader.cpp get_source) through its operand (emit_combine_source: 1 - x,
    the alpha smeared), as RGB (an alpha argument is its first).  A unit that is not
    drawn is ff_fragment_shader.cpp's scalar constant 0 in place of its texture: 1 - that
    is the scalar 1, which the RGB functions read as (1, 0, 0) (measured on libosmesa6:
    REPLACE, ADD, MODULATE, SUBTRACT and ADD_SIGNED change red alone) -- unless an alpha
    argument reads the same unit's alpha, when it is (1, 1, 1) (measured; api/combine.py
    gives that source SRC_ZERO).  (One function for all of it: each Numba function costs
    its own compile.)"""
    src, op = tp[at + j], tp[at + 4 + j]
    if src >= SRC_UNIT:         # the crossbar: another drawn unit's texel
        i = src - SRC_UNIT
        c = (xt[i, 0], xt[i, 1], xt[i, 2], xt[i, 3])
    elif src == SRC_ONE:
        c = (_ONE, _ONE, _ONE, _ONE)
    elif src >= SRC_ZERO:       # (or SRC_NONE)
        c = (_ZERO, _ZERO, _ZERO, _ZERO)
    else:                       # SRC_TEXTURE, SRC_CONSTANT, SRC_PRIMARY, SRC_PREVIOUS
        c = (tex, cc, prim, prev)[src]
    if op == OP_COLOR:
        return c[0], c[1], c[2]
    if op == OP_ONE_MINUS_COLOR and src == SRC_NONE:
        return _ONE, _ZERO, _ZERO
    if op == OP_ONE_MINUS_COLOR:
        return np.float32(_ONE - c[0]), np.float32(_ONE - c[1]), np.float32(_ONE - c[2])
    if op == OP_ALPHA:
        return c[3], c[3], c[3]
    x = np.float32(_ONE - c[3])
    return x, x, x


@njit(cache=True, error_model="numpy")
def _function(mode, x0, x1, x2, x3, fold, shift, clamp):
    """One channel of a combine function as emit_combine writes it (unfused float32:
    INTERPOLATE x0*x2 + x1*(1-x2) is _lrp; DOT3 (x0, x1 the dot product already) as it
    is; emit_combine's ADD_SIGNED (x0 + x1) + -0.5 is reassociated by NIR's algebraic
    pass to (x0 + -0.5) + x1, the signed ATI and NV functions likewise (measured on
    libosmesa6 with a float colour buffer: 4096 texels against a varying colour exact,
    the written order missed 1437), and with a constant argument c (``fold`` 1 + its
    index) to x + (c - 0.5)), then the scale (emit_texenv: saturate(v * 2^shift) when
    a scale is set; with none, saturated where need_saturate says the function can leave
    [0, 1]: ``clamp``)."""
    if mode == CM_ADD_SIGNED and fold:
        c, x = (x0, x1) if fold == 1 else (x1, x0)
        v = np.float32(x + np.float32(c - _HALF))
    elif mode == CM_REPLACE or mode == CM_DOT3_RGB or mode == CM_DOT3_RGBA:
        v = x0
    elif mode == CM_MODULATE:
        v = np.float32(x0 * x1)
    elif mode == CM_ADD:
        v = np.float32(x0 + x1)
    elif mode == CM_ADD_SIGNED:
        v = np.float32(np.float32(x0 - _HALF) + x1)
    elif mode == CM_INTERPOLATE:
        v = _lrp(x1, x0, x2)
    elif mode == CM_SUBTRACT:
        v = np.float32(x0 - x1)
    elif mode == CM_MODULATE_ADD:
        v = np.float32(np.float32(x0 * x2) + x1)
    elif mode == CM_MODULATE_SIGNED_ADD:
        v = np.float32(np.float32(np.float32(x0 * x2) - _HALF) + x1)
    elif mode == CM_ADD_PRODUCTS:
        v = np.float32(np.float32(x0 * x1) + np.float32(x2 * x3))
    elif mode == CM_ADD_PRODUCTS_SIGNED:
        v = np.float32(np.float32(np.float32(x0 * x1) - _HALF) + np.float32(x2 * x3))
    else:                                               # CM_MODULATE_SUBTRACT
        v = np.float32(np.float32(x0 * x2) - x1)
    if shift:
        v = np.float32(v * np.float32(1 << shift))
    return min(max(v, _ZERO), _ONE) if clamp else v


@njit(cache=True, error_model="numpy")
def _dot3(u, v):
    """emit_combine's DOT3: dot(2u - 1, 2v - 1) over RGB, summed z + y then + x
    (matched on libosmesa6 with a float colour buffer: 4096 random texel pairs exact; the
    x + y + z order missed 584)."""
    p0 = np.float32(np.float32(np.float32(_TWO * u[0]) - _ONE) * np.float32(np.float32(_TWO * v[0]) - _ONE))
    p1 = np.float32(np.float32(np.float32(_TWO * u[1]) - _ONE) * np.float32(np.float32(_TWO * v[1]) - _ONE))
    p2 = np.float32(np.float32(np.float32(_TWO * u[2]) - _ONE) * np.float32(np.float32(_TWO * v[2]) - _ONE))
    return np.float32(np.float32(p2 + p1) + p0)


@njit(cache=True, error_model="numpy")
def combine_env(tp, tf, tex, prim, prev, xt):
    """GL_COMBINE (GL 1.5 3.8.13, tables 3.19-3.21) as ff_fragment_shader.cpp emit_texenv
    emits it: the RGB and alpha functions of their arguments, then the scales.  ``tex``
    the unit's texel, ``prim`` the primary colour, ``prev`` the previous unit's result (or
    the primary colour), ``xt`` the drawn units' texels (read for SRC_UNIT sources only)."""
    cc = (tf[0], tf[1], tf[2], tf[3])
    mr, ma = tp[TP_CM_RGB], tp[TP_CM_A]
    sr, sa = tp[TP_SHIFT_RGB], tp[TP_SHIFT_A]
    any_shift = sr != 0 or sa != 0
    # need_saturate: REPLACE, MODULATE and INTERPOLATE keep [0, 1]
    clamp_rgb = any_shift or not (mr == CM_REPLACE or mr == CM_MODULATE or mr == CM_INTERPOLATE)
    clamp_a = any_shift or not (ma == CM_REPLACE or ma == CM_MODULATE or ma == CM_INTERPOLATE)
    x0 = _arg(tp, TP_SRC_RGB, 0, tex, cc, prim, prev, xt)
    x1 = _arg(tp, TP_SRC_RGB, 1, tex, cc, prim, prev, xt)
    x2 = _arg(tp, TP_SRC_RGB, 2, tex, cc, prim, prev, xt)
    x3 = _arg(tp, TP_SRC_RGB, 3, tex, cc, prim, prev, xt) if mr >= CM_ADD_PRODUCTS else x2
    if mr == CM_DOT3_RGB or mr == CM_DOT3_RGBA:
        d = _dot3(x0, x1)
        x0 = (d, d, d)
        if mr == CM_DOT3_RGBA:   # (the dot smeared into alpha too, with alpha's scale)
            v = _function(mr, d, d, d, d, 0, sr, clamp_rgb)
            return v, v, v, _function(mr, d, d, d, d, 0, sa, True)
    fr = tp[TP_FOLD_RGB]
    r = _function(mr, x0[0], x1[0], x2[0], x3[0], fr, sr, clamp_rgb)
    g = _function(mr, x0[1], x1[1], x2[1], x3[1], fr, sr, clamp_rgb)
    b = _function(mr, x0[2], x1[2], x2[2], x3[2], fr, sr, clamp_rgb)
    a0 = _arg(tp, TP_SRC_A, 0, tex, cc, prim, prev, xt)[0]
    a1 = _arg(tp, TP_SRC_A, 1, tex, cc, prim, prev, xt)[0]
    a2 = _arg(tp, TP_SRC_A, 2, tex, cc, prim, prev, xt)[0]
    a3 = _arg(tp, TP_SRC_A, 3, tex, cc, prim, prev, xt)[0] if ma >= CM_ADD_PRODUCTS else a2
    return r, g, b, _function(ma, a0, a1, a2, a3, tp[TP_FOLD_A], sa, clamp_a)


@njit(cache=True, error_model="numpy", nogil=True)
def one_unit_combine(tp, tf, tr, tg, tb, ta, r, g, b, a):
    """combine_env on one unit: the previous colour is the primary one, and a crossbar
    source is this unit's texture or 0 (api/combine.py), so ``xt`` is never read (tf's
    first eight floats stand in for it).  (Called by the texenv functions before _env,
    not from it: inside _env the combine made every plain textured draw about 15 %
    slower.)"""
    c = (r, g, b, a)
    return combine_env(tp, tf, (tr, tg, tb, ta), c, c, tf[:8].reshape(2, 4))


@njit(cache=True, error_model="numpy")
def _cube_env(tp, tf, tr, tg, tb, ta, r, g, b, a):
    """_env or one_unit_combine, for the cube map functions."""
    if tp[TP_MODE_RGB] == ENV_COMBINE:
        return one_unit_combine(tp, tf, tr, tg, tb, ta, r, g, b, a)
    return _env(tp, tf, tr, tg, tb, ta, r, g, b, a)


@njit(cache=True, error_model="numpy")
def _env(tp, tf, tr, tg, tb, ta, r, g, b, a):
    """The fragment colour after the texture environment (ff_fragment_shader.cpp
    emit_texenv; the results of [0, 1] inputs stay in [0, 1], so its saturate changes
    nothing).  (GL_COMBINE: one_unit_combine.)"""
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


@njit(cache=True, error_model="numpy", nogil=True)
def env(tp, tf, tr, tg, tb, ta, r, g, b, a):
    """_env for a multi-unit draw's legacy units (raster._multi_texenv)."""
    return _env(tp, tf, tr, tg, tb, ta, r, g, b, a)


@njit(cache=True, error_model="numpy", nogil=True)
def texel(texels, tp, tf, s, t):
    """The RGBA texel at (s, t) of a texture without mipmaps (a multi-unit draw's)."""
    return (sample(texels, tp, tf, s, t, 0), sample(texels, tp, tf, s, t, 1),
            sample(texels, tp, tf, s, t, 2), sample(texels, tp, tf, s, t, 3))


@njit(cache=True, error_model="numpy", nogil=True)
def texel_mip(texels, tp, tf, s, t, rho2, pair_rho2):
    """The RGBA texel at (s, t) with the level of detail of texenv_mip."""
    l0, l1, w, minified = lod_levels(tp, tf, rho2)
    pm = lod_levels(tp, tf, pair_rho2)[3]
    return (sample_mip(texels, tp, tf, s, t, 0, l0, l1, w, minified, pm),
            sample_mip(texels, tp, tf, s, t, 1, l0, l1, w, minified, pm),
            sample_mip(texels, tp, tf, s, t, 2, l0, l1, w, minified, pm),
            sample_mip(texels, tp, tf, s, t, 3, l0, l1, w, minified, pm))


@njit(cache=True, error_model="numpy", nogil=True)
def texenv(texels, tp, tf, s, t, r, g, b, a):
    """The environment applied to the texel at (s, t) of a texture without mipmaps.
    (A function of its own, not inlined into the shading kernels: four inlined samplers
    made every textured kernel take about two minutes to compile.)"""
    if tp[TP_MODE_RGB] == ENV_COMBINE:
        c = texel(texels, tp, tf, s, t)
        return one_unit_combine(tp, tf, c[0], c[1], c[2], c[3], r, g, b, a)
    return _env(tp, tf, sample(texels, tp, tf, s, t, 0), sample(texels, tp, tf, s, t, 1),
                sample(texels, tp, tf, s, t, 2), sample(texels, tp, tf, s, t, 3), r, g, b, a)


@njit(cache=True, error_model="numpy", nogil=True)
def texenv_mip(texels, tp, tf, s, t, rho2, pair_rho2, r, g, b, a):
    """The environment applied to the texel at (s, t) sampled with the level of detail of
    the pixel's quad (rho squared: quad_rho2; ``pair_rho2``: the other quad's of the
    4x2 pixels, read only by the float path with different min and mag filters)."""
    # (not inlined into the shading kernel, nor sample_mip into this: Numba's inlining
    # of four copies of the two-level sampler took minutes to compile)
    c = texel_mip(texels, tp, tf, s, t, rho2, pair_rho2)
    if tp[TP_MODE_RGB] == ENV_COMBINE:
        return one_unit_combine(tp, tf, c[0], c[1], c[2], c[3], r, g, b, a)
    return _env(tp, tf, c[0], c[1], c[2], c[3], r, g, b, a)



# ---------------------------------------------------------------------------------------
# cube maps (GL 1.5 3.8.6; lp_bld_sample.c lp_build_cube_lookup)
# ---------------------------------------------------------------------------------------

@njit(cache=True, error_model="numpy")
def cube_coords(s, t, r, derivs=False):
    """(face, s', t') of the direction (s, t, r) as llvmpipe's lp_build_cube_lookup
    without derivatives: the major axis is z when |r| >= max(|s|, |t|), else x when
    |s| > |t|, else y; the face is the axis's positive face plus the sign bit of the
    major coordinate ma (PIPE_TEX_FACE_* = the GL target order POSITIVE_X ..
    NEGATIVE_Z; -0 counts as negative); the minor coordinates (sc, tc) are
    x: (-r, -t), y: (s, r), z: (s, -t), sc of x and z and tc of y negated for a negative
    ma (a sign-bit xor); s' = sc * (0.5 / |ma|) + 0.5 (0 for |ma| = 0), a multiply and
    an add, unfused.  ``derivs``: the lookup that also transforms derivatives (a level
    of detail) scales by |0.5 * (1 / ma)| instead, rounded twice."""
    as_, at, ar = abs(s), abs(t), abs(r)
    neg_s = float_bits(s) < 0
    neg_t = float_bits(t) < 0
    neg_r = float_bits(r) < 0
    if ar >= max(as_, at):
        face, ma, neg = 4, ar, neg_r
        sc = -s if neg else s
        tc = -t
    elif as_ > at:
        face, ma, neg = 0, as_, neg_s
        sc = r if neg else -r
        tc = -t
    else:
        face, ma, neg = 2, at, neg_t
        sc = s
        tc = -r if neg else r
    if derivs:
        ima = abs(np.float32(_HALF * np.float32(_ONE / ma)))
    else:
        ima = np.float32(_HALF / ma) if ma > _ZERO else _ZERO
    fs = np.float32(np.float32(sc * ima) + _HALF)
    ft = np.float32(np.float32(tc * ima) + _HALF)
    return face + np.int64(neg), fs, ft


@njit(cache=True, error_model="numpy", nogil=True)
def texenv_cube(texels, tp, tf, s, t, r, cr, cg, cb, ca):
    """The environment applied to the texel of a cube map (no level of detail: one
    level, one filter) in direction (s, t, r): cube_texel."""
    tr, tg, tb, ta = cube_texel(texels, tp, tf, s, t, r)
    return _cube_env(tp, tf, tr, tg, tb, ta, cr, cg, cb, ca)


@njit(cache=True, error_model="numpy", nogil=True)
def cube_texel(texels, tp, tf, s, t, r):
    """The RGBA texel of a cube map (one level, one filter) in direction (s, t, r): the
    face's image (faces stacked, face f at rows row0 + f * height, row0 0 but for a unit
    after the first of a multi-unit draw) sampled as a 2D texture at (s', t') of
    ``cube_coords``.  The 8-bit (AoS) path: llvmpipe forces CLAMP_TO_EDGE on a cube
    sampler (lp_build_sample_soa_code).  Not llvmpipe's own filter for GL_LINEAR:
    measured on libosmesa6, it filters across the faces' edges (an all-red face next to an
    all-blue one blends within half a texel of the edge) with GL_TEXTURE_CUBE_MAP_SEAMLESS
    on or off alike, and its texels inside a face can be 1 LSB from these (a float
    filter); this clamps each face to its own edge."""
    face, fs, ft = cube_coords(s, t, r)
    fs, ft = _no_nan(fs, ft)
    width, height, linear = tp[TP_WIDTH], tp[TP_HEIGHT], tp[TP_LINEAR]
    row0 = tp[TP_LEVELS] + face * height
    return (unorm8_to_float(_sample_unorm8(texels, tp, fs, ft, 0, row0, width, height, linear)),
            unorm8_to_float(_sample_unorm8(texels, tp, fs, ft, 1, row0, width, height, linear)),
            unorm8_to_float(_sample_unorm8(texels, tp, fs, ft, 2, row0, width, height, linear)),
            unorm8_to_float(_sample_unorm8(texels, tp, fs, ft, 3, row0, width, height, linear)))



@njit(cache=True, error_model="numpy")
def _cube_minor(s, t, r, face):
    """(sc, tc): the minor coordinates of (s, t, r) on face ``face`` (cube_coords)."""
    neg = (face & 1) != 0
    axis = face >> 1
    if axis == 2:
        return (-s if neg else s), -t
    if axis == 0:
        return (r if neg else -r), -t
    return s, (-r if neg else r)


@njit(cache=True, error_model="numpy")
def cube_rho2_fine(s, t, r, dsx, dtx, drx, dsy, dty, dry, size):
    """rho squared of one pixel of a cube map from its own direction and the direction's
    differences along its row and column in its quad (lp_build_ddx / lp_build_ddy) by
    the quotient rule of lp_build_cube_lookup: d(s') = 0.5 (d(sc) - sc d(ma) / ma) / ma
    as (dsc - (dma * (1/ma)) * sc) * (0.5 * (1/ma)), then lp_build_rho: each times the
    size, squared, s + t per screen direction, the larger."""
    face = cube_coords(s, t, r)[0]
    axis = face >> 1
    ma = r if axis == 2 else (s if axis == 0 else t)
    madx = drx if axis == 2 else (dsx if axis == 0 else dtx)
    mady = dry if axis == 2 else (dsy if axis == 0 else dty)
    ima = np.float32(_ONE / ma)
    imahalf = np.float32(_HALF * ima)
    sc, tc = _cube_minor(s, t, r, face)
    scx, tcx = _cube_minor(dsx, dtx, drx, face)
    scy, tcy = _cube_minor(dsy, dty, dry, face)
    fs = np.float32(size)
    mx = np.float32(madx * ima)
    my = np.float32(mady * ima)
    d0 = np.float32(fs * np.float32(np.float32(scx - np.float32(mx * sc)) * imahalf))
    d1 = np.float32(fs * np.float32(np.float32(tcx - np.float32(mx * tc)) * imahalf))
    e0 = np.float32(fs * np.float32(np.float32(scy - np.float32(my * sc)) * imahalf))
    e1 = np.float32(fs * np.float32(np.float32(tcy - np.float32(my * tc)) * imahalf))
    rx = np.float32(np.float32(d0 * d0) + np.float32(d1 * d1))
    ry = np.float32(np.float32(e0 * e0) + np.float32(e1 * e1))
    return rx if rx > ry else ry


@njit(cache=True, error_model="numpy")
def _cube_mip_unorm8(texels, tp, s, t, ch, face, level0, level1, weight, minified):
    """sample_mip's 8-bit path on face ``face`` of a mipmapped cube map (each level's
    faces one after the other from its first row)."""
    if not minified:
        h = tp[TP_HEIGHT]
        return _level_unorm8(texels, tp, s, t, ch, tp[TP_LEVELS] + face * h, tp[TP_WIDTH], h, tp[TP_LINEAR])
    b0, b1 = TP_LEVELS + 3 * level0, TP_LEVELS + 3 * level1
    linear = tp[TP_MIN_LINEAR]
    c0 = _level_unorm8(texels, tp, s, t, ch, tp[b0] + face * tp[b0 + 2], tp[b0 + 1], tp[b0 + 2], linear)
    w8 = np.int64(np.float32(weight * _F256))
    if w8 > 0:
        c1 = _level_unorm8(texels, tp, s, t, ch, tp[b1] + face * tp[b1 + 2], tp[b1 + 1], tp[b1 + 2], linear)
        c0 = _lerp8(w8, c0, c1)
    return c0


@njit(cache=True, error_model="numpy")
def _cube_mip_float(texels, tp, tf, s, t, ch, face, level0, level1, weight, minified, block_linear):
    """sample_mip's float path on face ``face`` of a mipmapped cube map whose
    minification and magnification filters differ (lp_build_sample_general with one LOD
    per pixel: when any pixel of the 4x2 vector, ``block_linear``, needs the linear
    filter, all are filtered linearly, the others with their weights rounded to 0 or 1)."""
    linear = tp[TP_MIN_LINEAR] if minified else tp[TP_LINEAR]
    as_nearest = block_linear and not linear
    b0, b1 = TP_LEVELS + 3 * level0, TP_LEVELS + 3 * level1
    c0 = _level_float(texels, tp, tf, s, t, ch, tp[b0] + face * tp[b0 + 2], tp[b0 + 1], tp[b0 + 2],
                      block_linear, as_nearest)
    if weight > _ZERO:
        c1 = _level_float(texels, tp, tf, s, t, ch, tp[b1] + face * tp[b1 + 2], tp[b1 + 1], tp[b1 + 2],
                          block_linear, as_nearest)
        c0 = fma32(weight, np.float32(c1 - c0), c0)
    return c0


@njit(cache=True, error_model="numpy", nogil=True)
def texenv_cube_mip(texels, tp, tf, s, t, r, rho2, block_linear, cr, cg, cb, ca):
    """texenv_cube for a cube map with a level of detail, one per pixel (llvmpipe's
    lp_build_sample_soa_code makes the LOD per pixel for a cube map with a mip filter;
    ``rho2``: cube_rho2_fine): the levels and weight as for a 2D texture (lod_levels),
    on the 8-bit path (still AoS when the minification and magnification filters are
    the same), else (TP_PAIR) the float one (``block_linear``: _cube_mip_float)."""
    tr, tg, tb, ta = cube_texel_mip(texels, tp, tf, s, t, r, rho2, block_linear)
    return _cube_env(tp, tf, tr, tg, tb, ta, cr, cg, cb, ca)


@njit(cache=True, error_model="numpy", nogil=True)
def cube_texel_mip(texels, tp, tf, s, t, r, rho2, block_linear):
    """The RGBA texel of texenv_cube_mip."""
    face, fs, ft = cube_coords(s, t, r, True)
    fs, ft = _no_nan(fs, ft)
    l0, l1, w, minified = lod_levels(tp, tf, rho2)
    if tp[TP_PAIR]:
        return (_cube_mip_float(texels, tp, tf, fs, ft, 0, face, l0, l1, w, minified, block_linear),
                _cube_mip_float(texels, tp, tf, fs, ft, 1, face, l0, l1, w, minified, block_linear),
                _cube_mip_float(texels, tp, tf, fs, ft, 2, face, l0, l1, w, minified, block_linear),
                _cube_mip_float(texels, tp, tf, fs, ft, 3, face, l0, l1, w, minified, block_linear))
    return (unorm8_to_float(_cube_mip_unorm8(texels, tp, fs, ft, 0, face, l0, l1, w, minified)),
            unorm8_to_float(_cube_mip_unorm8(texels, tp, fs, ft, 1, face, l0, l1, w, minified)),
            unorm8_to_float(_cube_mip_unorm8(texels, tp, fs, ft, 2, face, l0, l1, w, minified)),
            unorm8_to_float(_cube_mip_unorm8(texels, tp, fs, ft, 3, face, l0, l1, w, minified)))




@njit(cache=True, error_model="numpy")
def generate_level(src, width, height):
    """The next mipmap level (``width`` x ``height``) of the RGBA8 texels ``src`` as Mesa
    generates it for GL_GENERATE_MIPMAP and glGenerateMipmap: st_generate_mipmap ->
    util_gen_mipmap blits the level above onto this one through a linear,
    clamp-to-edge sampler, so each texel is llvmpipe's 8-bit bilinear filter
    (_wrap_linear_int, _lerp8: horizontally, then vertically) at the texel's centre,
    s = i * (1/width) + (1/width) / 2 in float32 (the blit's interpolated coordinate).
    A 2x reduction takes the four texels below with weights of one half each; other
    sizes (an odd side) take the texels the centre falls between.  Checked on
    libosmesa6: every texel of every level of RGBA/RGB/L/LA/A/I textures 8x8 to 16x16,
    12x10, 9x7, 13x3 and 5x1 (glGetTexImage)."""
    h0, w0 = src.shape[0], src.shape[1]
    out = np.empty((height, width, 4), np.uint8)
    xs = np.empty((width, 3), np.int64)
    ys = np.empty((height, 3), np.int64)
    for axis in range(2):
        n, n_src, tab = (width, w0, xs) if axis == 0 else (height, h0, ys)
        d = np.float32(np.float32(1.0) / np.float32(n))
        half = np.float32(_HALF * d)
        for i in range(n):
            s = np.float32(np.float32(d * np.float32(i)) + half)
            i0, i1, w = _wrap_linear_int(s, n_src, WRAP_CLAMP_TO_EDGE, False)
            tab[i, 0], tab[i, 1], tab[i, 2] = i0, i1, w
    for j in range(height):
        j0, j1, wt = ys[j, 0], ys[j, 1], ys[j, 2]
        for i in range(width):
            i0, i1, ws = xs[i, 0], xs[i, 1], xs[i, 2]
            for ch in range(4):
                lo = _lerp8(ws, np.int64(src[j0, i0, ch]), np.int64(src[j0, i1, ch]))
                hi = _lerp8(ws, np.int64(src[j1, i0, ch]), np.int64(src[j1, i1, ch]))
                out[j, i, ch] = _lerp8(wt, lo, hi)
    return out


# ---------------------------------------------------------------------------------------
# 3D textures (GL 1.2, GL 1.5 3.8.8: trilinear filtering; lp_bld_sample_aos.c and
# lp_bld_sample_soa.c with dims = 3)
# ---------------------------------------------------------------------------------------

@njit(cache=True, error_model="numpy")
def _sample3_unorm8(texels, tp, s, t, r, ch, row0, width, height, depth, linear):
    """The 8-bit (AoS) filtered texel of one level of a 3D texture (its slices one after
    the other from row0): nearest, or the trilinear filter of lp_build_sample_image_linear
    -- each axis's index and 8-bit weight as in 2D (the r axis with block length 1 like
    s), then lp_build_lerp_3d: the bilinear lerp of slice k0, of slice k1, and a lerp of
    the two by the r weight, each rounded (_lerp8)."""
    if not linear:
        i = _wrap_nearest(s, width, tp[TP_WRAP_S], tp[TP_POT_S])
        j = _wrap_nearest(t, height, tp[TP_WRAP_T], tp[TP_POT_T])
        k = _wrap_nearest(r, depth, tp[TP_WRAP_R], tp[TP_POT_R])
        return np.int64(texels[row0 + k * height + j, i, ch])
    i0, i1, ws = _wrap_linear_int(s, width, tp[TP_WRAP_S], tp[TP_POT_S])
    j0, j1, wt = _wrap_linear_int(t, height, tp[TP_WRAP_T], tp[TP_POT_T])
    k0, k1, wr = _wrap_linear_int(r, depth, tp[TP_WRAP_R], tp[TP_POT_R])
    a, b = row0 + k0 * height, row0 + k1 * height
    lo = _lerp8(ws, np.int64(texels[a + j0, i0, ch]), np.int64(texels[a + j0, i1, ch]))
    hi = _lerp8(ws, np.int64(texels[a + j1, i0, ch]), np.int64(texels[a + j1, i1, ch]))
    v0 = _lerp8(wt, lo, hi)
    lo = _lerp8(ws, np.int64(texels[b + j0, i0, ch]), np.int64(texels[b + j0, i1, ch]))
    hi = _lerp8(ws, np.int64(texels[b + j1, i0, ch]), np.int64(texels[b + j1, i1, ch]))
    return _lerp8(wr, v0, _lerp8(wt, lo, hi))


@njit(cache=True, error_model="numpy")
def _texel3_float(texels, tf, i, j, k, ch, row0, width, height, depth):
    """A texel of a 3D level as float, the border colour outside it (GL_CLAMP)."""
    if k < 0 or k >= depth:
        return tf[4 + ch]
    return _texel_float(texels, tf, i, j, ch, row0 + k * height, width, height)


@njit(cache=True, error_model="numpy")
def _sample3_float(texels, tp, tf, s, t, r, ch, row0, width, height, depth, linear, as_nearest):
    """The float (SoA) filtered texel of one level of a 3D texture: _sample_float with
    the r axis, lerped last (lp_build_lerp_3d, fused multiply-adds)."""
    if not linear:
        return unorm8_to_float(_sample3_unorm8(texels, tp, s, t, r, ch, row0, width, height, depth, False))
    i0, i1, ws = _wrap_linear_float(s, width, tp[TP_WRAP_S], tp[TP_POT_S])
    j0, j1, wt = _wrap_linear_float(t, height, tp[TP_WRAP_T], tp[TP_POT_T])
    k0, k1, wr = _wrap_linear_float(r, depth, tp[TP_WRAP_R], tp[TP_POT_R])
    if as_nearest:
        ws = _ONE if ws > _HALF else _ZERO
        wt = _ONE if wt > _HALF else _ZERO
        wr = _ONE if wr > _HALF else _ZERO
    v = _ZERO
    for n in range(2):
        k = k0 if n == 0 else k1
        v00 = _texel3_float(texels, tf, i0, j0, k, ch, row0, width, height, depth)
        v01 = _texel3_float(texels, tf, i1, j0, k, ch, row0, width, height, depth)
        v10 = _texel3_float(texels, tf, i0, j1, k, ch, row0, width, height, depth)
        v11 = _texel3_float(texels, tf, i1, j1, k, ch, row0, width, height, depth)
        lo = fma32(ws, np.float32(v01 - v00), v00)
        hi = fma32(ws, np.float32(v11 - v10), v10)
        c = fma32(wt, np.float32(hi - lo), lo)
        v = c if n == 0 else fma32(wr, np.float32(c - v), v)
    return v


@njit(cache=True, error_model="numpy")
def _no_nan3(s, t, r):
    s, t = _no_nan(s, t)
    return s, t, (r if r == r else _ZERO)


@njit(cache=True, error_model="numpy")
def _sample3(texels, tp, tf, s, t, r, ch):
    """``sample`` for a 3D texture without mipmaps."""
    width, height, linear = tp[TP_WIDTH], tp[TP_HEIGHT], tp[TP_LINEAR]
    row0 = tp[TP_LEVELS]       # (0 but for a unit after the first of a multi-unit draw)
    if tp[TP_AOS] or not linear:
        return unorm8_to_float(_sample3_unorm8(texels, tp, s, t, r, ch, row0, width, height, tp[TP_DEPTH], linear))
    return _sample3_float(texels, tp, tf, s, t, r, ch, row0, width, height, tp[TP_DEPTH], linear, False)


@njit(cache=True, error_model="numpy", nogil=True)
def texel_3d(texels, tp, tf, s, t, r):
    """The RGBA texel at (s, t, r) of a 3D texture without a level of detail (a
    multi-unit draw's, raster._unit_sample; texenv_3d's)."""
    s, t, r = _no_nan3(s, t, r)
    return (_sample3(texels, tp, tf, s, t, r, 0), _sample3(texels, tp, tf, s, t, r, 1),
            _sample3(texels, tp, tf, s, t, r, 2), _sample3(texels, tp, tf, s, t, r, 3))


@njit(cache=True, error_model="numpy", nogil=True)
def texenv_3d(texels, tp, tf, s, t, r, cr, cg, cb, ca):
    """The environment applied to the texel at (s, t, r) of a 3D texture without a level
    of detail (raster's kernel 6)."""
    c = texel_3d(texels, tp, tf, s, t, r)
    return _cube_env(tp, tf, c[0], c[1], c[2], c[3], cr, cg, cb, ca)


@njit(cache=True, error_model="numpy")
def quad_rho2_3d(s00, t00, r00, s10, t10, r10, s01, t01, r01, width, height, depth):
    """quad_rho2 with r (lp_build_rho, dims 3, no_rho_opt: the r difference scaled by the
    depth, squared, added after s + t per screen direction)."""
    fd = np.float32(depth)
    drdx = np.float32(np.float32(r10 - r00) * fd)
    drdy = np.float32(np.float32(r01 - r00) * fd)
    fw, fh = np.float32(width), np.float32(height)
    dsdx = np.float32(np.float32(s10 - s00) * fw)
    dsdy = np.float32(np.float32(s01 - s00) * fw)
    dtdx = np.float32(np.float32(t10 - t00) * fh)
    dtdy = np.float32(np.float32(t01 - t00) * fh)
    rx = np.float32(np.float32(np.float32(dsdx * dsdx) + np.float32(dtdx * dtdx)) + np.float32(drdx * drdx))
    ry = np.float32(np.float32(np.float32(dsdy * dsdy) + np.float32(dtdy * dtdy)) + np.float32(drdy * drdy))
    return rx if rx > ry else ry


@njit(cache=True, error_model="numpy")
def _sample3_mip(texels, tp, tf, s, t, r, ch, level0, level1, weight, minified, pair_minified):
    """sample_mip for a 3D texture (each level's depth at TP_DEPTHS)."""
    base = TP_LEVELS + 3 * level0
    row0, width, height, depth = tp[base], tp[base + 1], tp[base + 2], tp[TP_DEPTHS + level0]
    if not minified:
        weight = _ZERO
        row0, width, height, depth = tp[TP_LEVELS], tp[TP_WIDTH], tp[TP_HEIGHT], tp[TP_DEPTH]
        linear = tp[TP_LINEAR]
    else:
        linear = tp[TP_MIN_LINEAR]
    b1 = TP_LEVELS + 3 * level1
    d1 = tp[TP_DEPTHS + level1]
    if tp[TP_AOS]:
        c0 = _sample3_unorm8(texels, tp, s, t, r, ch, row0, width, height, depth, linear)
        w8 = np.int64(np.float32(weight * _F256))
        if w8 > 0:
            c1 = _sample3_unorm8(texels, tp, s, t, r, ch, tp[b1], tp[b1 + 1], tp[b1 + 2], d1, linear)
            c0 = _lerp8(w8, c0, c1)
        return unorm8_to_float(c0)
    linear, as_nearest = _pair_filter(tp, linear, pair_minified)
    c0 = _sample3_float(texels, tp, tf, s, t, r, ch, row0, width, height, depth, linear, as_nearest)
    if weight > _ZERO:
        c1 = _sample3_float(texels, tp, tf, s, t, r, ch, tp[b1], tp[b1 + 1], tp[b1 + 2], d1, linear, as_nearest)
        c0 = fma32(weight, np.float32(c1 - c0), c0)
    return c0


@njit(cache=True, error_model="numpy", nogil=True)
def texel_3d_mip(texels, tp, tf, s, t, r, rho2, pair_rho2):
    """The RGBA texel at (s, t, r) of a 3D texture with the level of detail of
    texenv_3d_mip."""
    s, t, r = _no_nan3(s, t, r)
    l0, l1, w, minified = lod_levels(tp, tf, rho2)
    pm = lod_levels(tp, tf, pair_rho2)[3]
    return (_sample3_mip(texels, tp, tf, s, t, r, 0, l0, l1, w, minified, pm),
            _sample3_mip(texels, tp, tf, s, t, r, 1, l0, l1, w, minified, pm),
            _sample3_mip(texels, tp, tf, s, t, r, 2, l0, l1, w, minified, pm),
            _sample3_mip(texels, tp, tf, s, t, r, 3, l0, l1, w, minified, pm))


@njit(cache=True, error_model="numpy", nogil=True)
def texenv_3d_mip(texels, tp, tf, s, t, r, rho2, pair_rho2, cr, cg, cb, ca):
    """texenv_mip for a 3D texture: one LOD per 2x2 quad (quad_rho2_3d; a 3D sampler,
    unlike a cube map's, keeps rho per quad)."""
    c = texel_3d_mip(texels, tp, tf, s, t, r, rho2, pair_rho2)
    return _cube_env(tp, tf, c[0], c[1], c[2], c[3], cr, cg, cb, ca)


@njit(cache=True, error_model="numpy")
def generate_level_3d(src, width, height, depth, src_depth):
    """The next mipmap level (``width`` x ``height`` x ``depth``, slices stacked) of a 3D
    texture: util_gen_mipmap blits each slice of the new level from the level above
    through a linear, clamp-to-edge 3D sampler at r = the slice's centre, so each texel
    is the trilinear 8-bit filter at the texel's centre (generate_level's coordinates,
    along r as well)."""
    h0, w0 = src.shape[0] // src_depth, src.shape[1]
    out = np.empty((depth * height, width, 4), np.uint8)
    tab = np.empty((3, max(width, height, depth), 3), np.int64)
    for axis in range(3):
        n = (width, height, depth)[axis]
        n_src = (w0, h0, src_depth)[axis]
        d = np.float32(np.float32(1.0) / np.float32(n))
        half = np.float32(_HALF * d)
        for i in range(n):
            s = np.float32(np.float32(d * np.float32(i)) + half)
            i0, i1, w = _wrap_linear_int(s, n_src, WRAP_CLAMP_TO_EDGE, False)
            tab[axis, i, 0], tab[axis, i, 1], tab[axis, i, 2] = i0, i1, w
    for k in range(depth):
        a, b, wr = tab[2, k, 0] * h0, tab[2, k, 1] * h0, tab[2, k, 2]
        for j in range(height):
            j0, j1, wt = tab[1, j, 0], tab[1, j, 1], tab[1, j, 2]
            for i in range(width):
                i0, i1, ws = tab[0, i, 0], tab[0, i, 1], tab[0, i, 2]
                for ch in range(4):
                    lo = _lerp8(ws, np.int64(src[a + j0, i0, ch]), np.int64(src[a + j0, i1, ch]))
                    hi = _lerp8(ws, np.int64(src[a + j1, i0, ch]), np.int64(src[a + j1, i1, ch]))
                    v0 = _lerp8(wt, lo, hi)
                    lo = _lerp8(ws, np.int64(src[b + j0, i0, ch]), np.int64(src[b + j0, i1, ch]))
                    hi = _lerp8(ws, np.int64(src[b + j1, i0, ch]), np.int64(src[b + j1, i1, ch]))
                    out[k * height + j, i, ch] = _lerp8(wr, v0, _lerp8(wt, lo, hi))
    return out
