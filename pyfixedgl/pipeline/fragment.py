"""Per-fragment operations, as llvmpipe does them for an R8G8B8A8_UNORM colour buffer
a Z24 depth buffer and an S8 stencil buffer (GL 1.5 spec section 4.1 order: scissor,
alpha, stencil, depth, blend, colour mask).  The scissor is applied by the rasteriser (llvmpipe folds it into the draw
region, lp_setup_tri.c ``draw_regions``).

Every function here is a Numba kernel helper; ``fragment_op`` takes alpha test / depth
test / blend on or off as arguments that the shading kernel passes from its state key
(closure constants, folded after inlining), so a disabled stage costs nothing.

Numerics (Mesa reference 7.4 and the llvmpipe sources cited per function):
* the fragment colour is clamped to [0, 1] before anything else (st's
  ``nir_lower_clamp_color_outputs``);
* the alpha test compares in the colour buffer's precision: alpha and reference are both
  converted to 8 bits by lp_build_clamped_float_to_unsigned_norm's magic-number path and
  compared as integers (lp_bld_alpha.c lp_build_alpha_test, rgba8 formats);
* float -> unorm8 is ``round_half_even(fl32(c * 255))`` (lp_bld_conv.c);
* blending runs on the 8-bit values (lp_bld_blend_aos.c + lp_bld_blend.c ``lp_build_blend``:
  ``src*sf`` and ``dst*df`` each with ``lp_build_mul_norm``, then the equation: saturating
  add or subtract, min or max; blend_packed);
* depth is ``round_half_even(fl32(clamp(z) * 16777215))`` compared as unsigned integers;
* stencil (lp_bld_depth.c lp_build_depth_stencil_test): ``(ref & valuemask) func
  (s & valuemask)`` on the 8-bit values, ref already clamped to [0, 255]; a fragment that
  fails it takes the sfail op, one that passes it the zfail or zpass op by the depth test
  (zpass when the depth test is off); the result goes through the write mask
  (``(new & writemask) | (s & ~writemask)``); depth is written only where both pass.
"""
import functools

import numpy as np
from numba import njit

from .arith import _exp2 as exp2      # lp_build_exp2 (fog factors)

GL_ZERO, GL_ONE = 0, 1
GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR = 0x0300, 0x0301
GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA = 0x0302, 0x0303
GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA = 0x0304, 0x0305
GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR = 0x0306, 0x0307
GL_SRC_ALPHA_SATURATE = 0x0308
GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR = 0x8001, 0x8002
GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA = 0x8003, 0x8004
GL_FUNC_ADD, GL_MIN, GL_MAX = 0x8006, 0x8007, 0x8008
GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT = 0x800A, 0x800B
# glBlendEquation modes as the small codes the kernels take (blend_params)
EQ_ADD, EQ_SUBTRACT, EQ_REVERSE_SUBTRACT, EQ_MIN, EQ_MAX = range(5)
EQ_CODES = {GL_FUNC_ADD: EQ_ADD, GL_FUNC_SUBTRACT: EQ_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT: EQ_REVERSE_SUBTRACT,
            GL_MIN: EQ_MIN, GL_MAX: EQ_MAX}
# blend_params layout: factors (rgb src, rgb dst, alpha src, alpha dst), equation codes
# (rgb, alpha), the constant colour as unorm8 packed like a pixel
BP_SIZE = 7

_F255 = np.float32(255.0)
_Z24_MAX = np.float32(16777215.0)
_2_POW_31 = np.float32(2.0 ** 31)
_ZERO = np.float32(0.0)
_ONE = np.float32(1.0)


@njit(cache=True, error_model="numpy")
def clamp01(c):
    """fsat lowered as fmin(fmax(c, 0), 1) (lp_screen.c lower_fsat; Mesa ref 7.4)."""
    return min(max(c, _ZERO), _ONE)


@njit(cache=True, error_model="numpy")
def float_to_unorm8(c):
    """lp_bld_conv.c lp_build_conv float->unorm8: iround(min(1, c) * 255), cvtps2dq = RNE."""
    return np.int32(np.rint(np.float32(min(c, _ONE) * _F255)))


_SCALE8 = np.float32(255.0 / 256.0)
_BIAS8 = np.float32(32768.0)
_F256 = np.float32(256.0)


@njit(cache=True, error_model="numpy")
def float_to_unorm8_magic(c):
    """lp_bld_conv.c lp_build_clamped_float_to_unsigned_norm, dst_width 8 <= mantissa:
    the low 8 mantissa bits of fl32(fl32(c * 255/256) + 2^15).  (The subtraction below is
    exact, so it reads those bits.)"""
    s = np.float32(np.float32(c * _SCALE8) + _BIAS8)
    return np.int32(np.float32(s - _BIAS8) * _F256)


@njit(cache=True, error_model="numpy")
def float_to_z24(z):
    """lp_bld_depth.c: z clamped to [0, 1], then lp_build_clamped_float_to_unsigned_norm."""
    return np.uint32(np.rint(np.float32(clamp01(z) * _Z24_MAX)))


@njit(cache=True, error_model="numpy", inline="always")
def float_to_z32(z):
    """The same for a Z32_UNORM buffer: 32 bits are more than a float holds, so
    lp_build_clamped_float_to_unsigned_norm truncates fl32(z * 2^31) to an integer u and
    rescales 2^32 to 2^32 - 1 as (u << 1) - (u >> 31) (1.0 gives 0xFFFFFFFF; measured
    under Xvfb on every value of a scissored clear and of a depth ramp)."""
    u = np.int64(np.float32(clamp01(z) * _2_POW_31))
    return np.uint32(2 * u - (u >> 31))


@njit(cache=True, error_model="numpy", inline="always")
def float_to_depth(z, bits):
    """float_to_z24 or float_to_z32 by the depth buffer's bits (32: Z32, else Z24)."""
    return float_to_z32(z) if bits == 32 else float_to_z24(z)


@njit(cache=True, error_model="numpy")
def compare_passes(func, a, b):
    """GL compare func (GL_NEVER..GL_ALWAYS = 0x200..0x207): the low three bits are
    'pass if less', 'pass if equal', 'pass if greater'."""
    f = func - 0x200
    return ((f & 1) != 0 and a < b) or ((f & 2) != 0 and a == b) or ((f & 4) != 0 and a > b)


@njit(cache=True, error_model="numpy", inline="always")
def fog_blend(mode, z, r, g, b, p):
    """ff_fragment_shader.cpp emit_fog_instructions on the unclamped colour.  ``p`` =
    STATE_FOG_PARAMS_OPTIMIZED (p0..p3) + fog colour rgb; ``mode`` 1 LINEAR ``z*p0 + p1``,
    2 EXP ``exp2(-(z*p2))``, 3 EXP2 ``exp2(-(t*t))`` with ``t = z*p3`` (lp_build_exp2;
    no FMA: llvmpipe lowers ffma); then f = saturate(f) and
    ``rgb = fogcolor*(1-f) + rgb*f`` (two products and a sum).  ``mode`` is a run-time
    value (the kernels are not compiled per fog mode), the same for the whole draw: LLVM
    unswitches the span loop on it, each copy vectorised (measured, 800x600 of fogged
    quads: GL_LINEAR 18-22 ms a frame as when the mode was compiled in, 28-31 ms with the
    three modes computed and one selected)."""
    if mode == 1:
        f = np.float32(np.float32(z * p[0]) + p[1])
    elif mode == 2:
        f = exp2(-np.float32(z * p[2]))
    else:
        t = np.float32(z * p[3])
        f = exp2(-np.float32(t * t))
    f = clamp01(f)
    omf = np.float32(_ONE - f)
    return (np.float32(np.float32(p[4] * omf) + np.float32(r * f)),
            np.float32(np.float32(p[5] * omf) + np.float32(g * f)),
            np.float32(np.float32(p[6] * omf) + np.float32(b * f)))


# glStencilOp operations as the small codes the kernels take (STENCIL_CODES: from the GL enum)
STENCIL_KEEP, STENCIL_ZERO, STENCIL_REPLACE, STENCIL_INCR, STENCIL_DECR, STENCIL_INVERT, \
    STENCIL_INCR_WRAP, STENCIL_DECR_WRAP = range(8)
STENCIL_CODES = {0x1E00: STENCIL_KEEP, 0: STENCIL_ZERO, 0x1E01: STENCIL_REPLACE, 0x1E02: STENCIL_INCR,
                 0x1E03: STENCIL_DECR, 0x150A: STENCIL_INVERT, 0x8507: STENCIL_INCR_WRAP,
                 0x8508: STENCIL_DECR_WRAP}


@njit(cache=True, error_model="numpy", inline="always")
def stencil_op(op, s, ref):
    """lp_bld_depth.c lp_build_stencil_op_single on an 8-bit value s (int32): INCR/DECR
    saturate at 255/0, the _WRAP ops and INVERT keep the low 8 bits.  Written as selects
    (no branch per fragment)."""
    r = s
    r = np.int32(0) if op == STENCIL_ZERO else r
    r = ref if op == STENCIL_REPLACE else r
    r = np.int32(min(s + 1, 255)) if op == STENCIL_INCR else r
    r = np.int32(max(s - 1, 0)) if op == STENCIL_DECR else r
    r = np.int32(~s & 0xFF) if op == STENCIL_INVERT else r
    r = np.int32((s + 1) & 0xFF) if op == STENCIL_INCR_WRAP else r
    r = np.int32((s - 1) & 0xFF) if op == STENCIL_DECR_WRAP else r
    return r


@njit(cache=True, error_model="numpy", inline="always")
def stencil_update(s, s_pass, z_pass, ref, writemask, op_fail, op_zfail, op_zpass):
    """The new stencil value of a fragment that reached the stencil test (GL 1.5 4.1.5):
    sfail, zfail or zpass op by the two tests, through the write mask."""
    op = op_fail if not s_pass else (op_zfail if not z_pass else op_zpass)
    new = stencil_op(op, s, ref)
    return np.uint8(np.int32(new & writemask) | np.int32(s & ~writemask & 0xFF))


def logic_masks(op):
    """glLogicOp ``op`` as four masks: the low 4 bits of GL_CLEAR..GL_SET (0x1500 +
    0..15) are the op's truth table -- bit 0 for (src, dst) = (1, 1), bit 1 for (1, 0), bit 2
    for (0, 1), bit 3 for (0, 0) -- so every op is one branch-free formula (logic_op)."""
    k = int(op) - 0x1500
    return np.array([0xFFFFFFFF if k & (1 << i) else 0 for i in range(4)], np.uint32)


@njit(cache=True, error_model="numpy", inline="always")
def logic_op(s, d, m):
    """lp_bld_logicop.c on the unorm values (packed pixels or single bytes), instead of
    blending (GL 1.5 4.1.10): the truth table of ``logic_masks``."""
    return (m[0] & s & d) | (m[1] & s & ~d) | (m[2] & ~s & d) | (m[3] & ~s & ~d)


@njit(cache=True, error_model="numpy", inline="always")
def fragment_op(alpha_test, depth_test, blend, color, depth, X, Y, r, g, b, a, z, depth_func,
                depth_write, alpha_func, alpha_ref, blendp, cmask, stencil_test, stencil,
                sten, logic, lmask):
    """The per-fragment operations for one fragment; ``alpha_test``, ``depth_test``,
    ``stencil_test``, ``blend`` and ``logic`` say which stages are on (read at run time
    by pipeline/pixels.py rect_fragments); ``depth_test`` is then the depth buffer's
    bits (24 or 32: float_to_depth).
    r,g,b,a are already clamped floats; ``sten``: the stencil state as the shading kernel
    takes it (raster.stencil_params); ``blendp``: blend_params.  Returns whether the
    fragment passed the tests (what an occlusion query counts, GL 1.5 4.1.6)."""
    if alpha_test:
        if not compare_passes(alpha_func, float_to_unorm8_magic(a),
                              float_to_unorm8_magic(clamp01(alpha_ref))):
            return False
    z_pass = True
    if depth_test:          # (the depth buffer's bits: 24 or 32)
        zf = float_to_depth(z, depth_test)
        z_pass = compare_passes(depth_func, zf, depth[Y, X])
    if stencil_test:
        sv = np.int32(stencil[Y, X])
        s_pass = compare_passes(sten[0], sten[1] & sten[2], sv & sten[2])
        stencil[Y, X] = stencil_update(sv, s_pass, z_pass, sten[1], sten[3], sten[4], sten[5], sten[6])
        if not s_pass:
            return False
    if not z_pass:
        return False
    if depth_test and depth_write:
        depth[Y, X] = zf
    src = (float_to_unorm8(r), float_to_unorm8(g), float_to_unorm8(b), float_to_unorm8(a))
    dst = (np.int32(color[Y, X, 0]), np.int32(color[Y, X, 1]),
           np.int32(color[Y, X, 2]), np.int32(color[Y, X, 3]))
    if blend:
        s_rgb, d_rgb, s_alpha, d_alpha, eq_rgb, eq_alpha, const = blend_state(blendp)
        blended = blend_packed(pack8(src), pack8(dst), s_rgb, d_rgb, s_alpha, d_alpha, eq_rgb, eq_alpha, const)
    for ch in range(4):
        if cmask[ch]:
            if blend:
                color[Y, X, ch] = (blended >> (8 * ch)) & 0xFF
            elif logic:
                color[Y, X, ch] = np.uint32(logic_op(np.uint32(src[ch]), np.uint32(dst[ch]), lmask)) & 0xFF
            else:
                color[Y, X, ch] = src[ch]
    return True


# ---------------------------------------------------------------------------------------
# The same operations on packed pixels, without branches, for the shading kernel's span
# loop: a fragment's colour is one uint32 (R in the low byte, as RGBA8 lies in memory on a
# little-endian machine) and every test is a mask, so LLVM can run a whole span in SIMD
# lanes (as llvmpipe runs 4x4 blocks).  The results are those of ``fragment_op`` bit for bit.
# ---------------------------------------------------------------------------------------

@njit(cache=True, error_model="numpy", inline="always")
def compare_bits(func):
    """GL compare func -> its (less, equal, greater) bits, hoisted out of the span loop."""
    f = func - 0x200
    return (f & 1) != 0, (f & 2) != 0, (f & 4) != 0


@njit(cache=True, error_model="numpy", inline="always")
def compare_mask(lt, eq, gt, a, b):
    """``compare_passes`` on hoisted bits: pure bit operations (vector selects)."""
    return (lt & (a < b)) | (eq & (a == b)) | (gt & (a > b))


@njit(cache=True, error_model="numpy", inline="always")
def pack_unorm8(r, g, b, a):
    """float_to_unorm8 of four clamped channels, packed; each channel keeps its low byte
    only, as the byte store of ``fragment_op`` does."""
    return (np.uint32(float_to_unorm8(r) & 0xFF) | (np.uint32(float_to_unorm8(g) & 0xFF) << 8)
            | (np.uint32(float_to_unorm8(b) & 0xFF) << 16) | (np.uint32(float_to_unorm8(a) & 0xFF) << 24))


@njit(cache=True, error_model="numpy", inline="always")
def pack8(c):
    """Four 0..255 channel values packed as a pixel (R in the low byte)."""
    return (np.uint32(c[0] & 0xFF) | (np.uint32(c[1] & 0xFF) << 8) | (np.uint32(c[2] & 0xFF) << 16)
            | (np.uint32(c[3] & 0xFF) << 24))


_FACTOR_TERM = {GL_SRC_COLOR: 0, GL_ONE_MINUS_SRC_COLOR: 0, GL_DST_COLOR: 1, GL_ONE_MINUS_DST_COLOR: 1,
                GL_SRC_ALPHA: 2, GL_ONE_MINUS_SRC_ALPHA: 2, GL_DST_ALPHA: 3, GL_ONE_MINUS_DST_ALPHA: 3}


@njit(cache=True, error_model="numpy", inline="always")
def factor_masks(factor, alpha_channel):
    """The blend factor (lp_bld_blend_aos.c lp_build_blend_factor_unswizzled, with the AAAA
    swizzle for the alpha factors; lp_build_comp(x) = 255 - x for unorm8) as masks, hoisted
    out of the span loop: the factor is ``(sc & m0 | dc & m1 | sa & m2 | da & m3 |
    min(sa, 255 - da) & m4 | cc & m5 | ca & m6) ^ inv`` (every term is 0..255, so ``^ 255``
    is ``255 - x``; cc, ca: the constant colour's channel and alpha) -- the factor table
    without a branch per fragment.  GL_SRC_ALPHA_SATURATE is one on the alpha channel."""
    m0 = m1 = m2 = m3 = m4 = m5 = m6 = inv = 0
    if factor == GL_ONE or (factor == GL_SRC_ALPHA_SATURATE and alpha_channel):
        inv = 255
    elif factor == GL_SRC_COLOR or factor == GL_ONE_MINUS_SRC_COLOR:
        m0 = -1
    elif factor == GL_DST_COLOR or factor == GL_ONE_MINUS_DST_COLOR:
        m1 = -1
    elif factor == GL_SRC_ALPHA or factor == GL_ONE_MINUS_SRC_ALPHA:
        m2 = -1
    elif factor == GL_DST_ALPHA or factor == GL_ONE_MINUS_DST_ALPHA:
        m3 = -1
    elif factor == GL_SRC_ALPHA_SATURATE:
        m4 = -1
    elif factor == GL_CONSTANT_COLOR or factor == GL_ONE_MINUS_CONSTANT_COLOR:
        m5 = -1
    elif factor == GL_CONSTANT_ALPHA or factor == GL_ONE_MINUS_CONSTANT_ALPHA:
        m6 = -1
    if factor in (GL_ONE_MINUS_SRC_COLOR, GL_ONE_MINUS_DST_COLOR, GL_ONE_MINUS_SRC_ALPHA,
                  GL_ONE_MINUS_DST_ALPHA, GL_ONE_MINUS_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA):
        inv = 255
    return (np.int32(m0), np.int32(m1), np.int32(m2), np.int32(m3), np.int32(m4), np.int32(m5), np.int32(m6),
            np.int32(inv))


@njit(cache=True, error_model="numpy", inline="always")
def blend_state(bp):
    """blend_params ``bp`` as blend_packed's arguments after the two pixels: the factor
    masks of the rgb and alpha channels, source and destination, the equation codes and
    the packed constant colour (hoisted out of the span loop)."""
    return (factor_masks(bp[0], False), factor_masks(bp[1], False), factor_masks(bp[2], True),
            factor_masks(bp[3], True), bp[4], bp[5], np.uint32(bp[6]))


# Numba widens int32 arithmetic to int64; every step below is cast back to int32 so that
# LLVM keeps the blend in 32-bit lanes (the values never exceed 16 bits).
@njit(cache=True, error_model="numpy", inline="always")
def _masked_factor(m, sc, dc, sa, da, sat, cc, ca):
    return np.int32(np.int32(np.int32(sc & m[0]) | np.int32(dc & m[1]) | np.int32(sa & m[2])
                             | np.int32(da & m[3]) | np.int32(sat & m[4]) | np.int32(cc & m[5])
                             | np.int32(ca & m[6])) ^ m[7])


@njit(cache=True, error_model="numpy", inline="always")
def _mul_norm8_i32(a, b):
    """lp_bld_arit.c lp_build_mul_norm, 8-bit in 16-bit lanes: (t + (t >> 8) + 0x80) >> 8,
    in int32 arithmetic."""
    t = np.int32(a * b)
    return np.int32(np.int32(np.int32(t + np.int32(t >> 8)) + np.int32(0x80)) >> 8)


@njit(cache=True, error_model="numpy", inline="always")
def blend_equation(eq, s, d):
    """lp_bld_blend.c lp_build_blend_func on unorm8 terms: saturating add and subtracts
    (lp_build_add / lp_build_sub of a normalized unsigned type), min, max.  Selects, no
    branch (``eq`` is loop-invariant)."""
    r = min(np.int32(s + d), np.int32(255))
    r = max(np.int32(s - d), np.int32(0)) if eq == EQ_SUBTRACT else r
    r = max(np.int32(d - s), np.int32(0)) if eq == EQ_REVERSE_SUBTRACT else r
    r = min(s, d) if eq == EQ_MIN else r
    r = max(s, d) if eq == EQ_MAX else r
    return r


@njit(cache=True, error_model="numpy", inline="always")
def blend_packed(src, dst, s_rgb, d_rgb, s_alpha, d_alpha, eq_rgb, eq_alpha, const):
    """lp_bld_blend.c lp_build_blend, unorm8 path, on all four channels of packed pixels:
    ``func(src * sf, dst * df)`` with each product a lp_build_mul_norm.  (llvmpipe's lerp
    rewrite for complementary factors needs lp_build_blend_aos's rgb_alpha_same, i.e.
    src == dst factors, so it never applies to unorm8; with GL_MIN/GL_MAX the factors are
    ONE, set by blend_params as st_atom_blend.c does, and mul_norm(x, 255) = x.)  The
    alpha channel takes the alpha factors and equation (glBlendFuncSeparate,
    glBlendEquationSeparate); the masks come from ``factor_masks``.  The channels are a
    loop (LLVM unrolls it): Numba inlines this function's helpers once, not once per
    channel -- 6 inlined calls in every blending kernel where a helper per channel made
    25, each typed and lowered again (2.1-2.6 s of a blending kernel's compilation)."""
    sa = np.int32(src >> 24)
    da = np.int32(dst >> 24)
    sat = min(sa, np.int32(255 - da))
    ca = np.int32(const >> 24)
    out = np.uint32(0)
    for ch in range(4):
        shift = 8 * ch
        alpha = ch == 3
        sm = s_alpha if alpha else s_rgb
        dm = d_alpha if alpha else d_rgb
        sc = np.int32((src >> shift) & 0xFF)
        dc = np.int32((dst >> shift) & 0xFF)
        cc = np.int32((const >> shift) & 0xFF)
        s = _mul_norm8_i32(sc, _masked_factor(sm, sc, dc, sa, da, sat, cc, ca))
        d = _mul_norm8_i32(dc, _masked_factor(dm, sc, dc, sa, da, sat, cc, ca))
        out |= np.uint32(np.uint32(blend_equation(eq_alpha if alpha else eq_rgb, s, d)) << shift)
    return out


def blend_params(rs):
    """The blend state of RasterState ``rs`` as the int32 array the kernels read
    (BP_SIZE): with GL_MIN / GL_MAX a side's factors are ONE (st_atom_blend.c: the GL
    spec ignores them); the constant colour is converted as lp_setup.c does for unorm8
    targets (float_to_ubyte, measured equal to round-half-even(c * 255) on Mesa)."""
    key = (rs.blend_src, rs.blend_dst, rs.blend_src_alpha, rs.blend_dst_alpha, rs.blend_equation_rgb,
           rs.blend_equation_alpha, rs.blend_color)
    bp = _blend_param_arrays.get(key)
    if bp is None:
        sf, df, sfa, dfa, eq, eqa, cc = key
        if eq in (GL_MIN, GL_MAX):
            sf = df = GL_ONE
        if eqa in (GL_MIN, GL_MAX):
            sfa = dfa = GL_ONE
        c8 = [int(np.rint(np.float32(np.float32(v) * _F255))) for v in cc]
        const = c8[0] | (c8[1] << 8) | (c8[2] << 16) | (c8[3] << 24)
        if len(_blend_param_arrays) > 64:
            _blend_param_arrays.clear()
        bp = _blend_param_arrays[key] = np.array([sf, df, sfa, dfa, EQ_CODES[eq], EQ_CODES[eqa], const], np.int64)
    return bp


_blend_param_arrays = {}


@functools.lru_cache(maxsize=16)
def color_mask_bits(mask):
    """glColorMask (a tuple) as the uint32 of the bytes it lets through."""
    return np.uint32(sum(0xFF << (8 * i) for i in range(4) if mask[i]))
