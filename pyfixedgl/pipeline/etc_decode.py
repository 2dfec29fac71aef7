"""ETC2 / EAC decoding as Mesa 22.3 does it for llvmpipe (src/mesa/main/texcompress_etc.c,
util/format/texcompress_etc_tmp.h): llvmpipe samples no ETC format, so the state tracker
decodes the blocks at upload (RGBA8 for the colour formats, 16-bit channels for
R11 / RG11) and samples the result.  One Numba kernel per image, run once.

ETC2 RGB8 (etc2_rgb8_parse_block / etc2_rgb8_fetch_texel): bit 33 (the "diff" bit, or
for RGB8_PUNCHTHROUGH_ALPHA1 the opaque bit) and the three 5+3-bit sums choose
individual (two 4-bit colours), T, H (the base colours of 4 bits, the distance table
index as Mesa computes it: bit 2 of byte 3, bit 0 of byte 3 shifted, and whether the
first colour packed as R << 16 | G << 8 | B is >= the second), planar (the 6/7/6-bit
O, H, V colours, (x (H - O) + y (V - O) + 4 O + 2) >> 2 clamped) or differential mode;
texel (x, y) takes index bit x * 4 + y of the 32-bit MSB / LSB planes.  Punchthrough
alpha: no individual mode; in a non-opaque block index 2 is transparent black and the
modifier tables have 0 for the small steps.  EAC (etc2_alpha8 / etc2_r11): base
codeword + modifier * multiplier, the 3-bit index of texel (x, y) at bit
((3 - y) + (3 - x) * 4) * 3 of the 48-bit big-endian word; R11 as 11 bits
(base * 8 + 4 + modifier * multiplier * 8, or + modifier when the multiplier is 0,
clamped to 0 .. 2047) widened to 16 by bit replication."""
import numpy as np
from numba import njit

RGB8_ETC2, RGB8_PUNCHTHROUGH, RGBA8_ETC2_EAC = 0x9274, 0x9276, 0x9278
R11_EAC, SIGNED_R11_EAC, RG11_EAC, SIGNED_RG11_EAC = 0x9270, 0x9271, 0x9272, 0x9273

_DISTANCE = np.array([3, 6, 11, 16, 23, 32, 41, 64], np.int64)
_ETC1_MODIFIERS = np.array([[2, 8, -2, -8], [5, 17, -5, -17], [9, 29, -9, -29], [13, 42, -13, -42],
                            [18, 60, -18, -60], [24, 80, -24, -80], [33, 106, -33, -106],
                            [47, 183, -47, -183]], np.int64)
_NON_OPAQUE_MODIFIERS = np.array([[0, 8, 0, -8], [0, 17, 0, -17], [0, 29, 0, -29], [0, 42, 0, -42],
                                  [0, 60, 0, -60], [0, 80, 0, -80], [0, 106, 0, -106], [0, 183, 0, -183]],
                                 np.int64)
_EAC_MODIFIERS = np.array([
    [-3, -6, -9, -15, 2, 5, 8, 14], [-3, -7, -10, -13, 2, 6, 9, 12], [-2, -5, -8, -13, 1, 4, 7, 12],
    [-2, -4, -6, -13, 1, 3, 5, 12], [-3, -6, -8, -12, 2, 5, 7, 11], [-3, -7, -9, -11, 2, 6, 8, 10],
    [-4, -7, -8, -11, 3, 6, 7, 10], [-3, -5, -8, -11, 2, 4, 7, 10], [-2, -6, -8, -10, 1, 5, 7, 9],
    [-2, -5, -8, -10, 1, 4, 7, 9], [-2, -4, -8, -10, 1, 3, 7, 9], [-2, -5, -7, -10, 1, 4, 6, 9],
    [-3, -4, -7, -10, 2, 3, 6, 9], [-1, -2, -3, -10, 0, 1, 2, 9], [-4, -6, -8, -9, 3, 5, 7, 8],
    [-3, -5, -7, -9, 2, 4, 6, 8]], np.int64)
_LOOKUP = np.array([0, 1, 2, 3, -4, -3, -2, -1], np.int64)


@njit(cache=True)
def _clamp(v, hi):
    return 0 if v < 0 else (hi if v > hi else v)


@njit(cache=True)
def _ext4(x):
    return (x << 4) | x


@njit(cache=True)
def _ext5(x):
    return (x << 3) | (x >> 2)


@njit(cache=True)
def _rgb_block(b, o, punch, out, y0, x0, height, width):
    """One ETC2 RGB block (8 bytes at b[o:]) into out (RGBA8) at (y0, x0)."""
    s0, s1, s2, s3 = np.int64(b[o]), np.int64(b[o + 1]), np.int64(b[o + 2]), np.int64(b[o + 3])
    src = (s0, s1, s2)
    diff = (s3 & 2) != 0
    opaque = True
    if punch:
        opaque = diff
    rd = (s0 >> 3) + _LOOKUP[s0 & 7]
    gd = (s1 >> 3) + _LOOKUP[s1 & 7]
    bd = (s2 >> 3) + _LOOKUP[s2 & 7]
    base = np.zeros((3, 3), np.int64)
    paint = np.zeros((4, 3), np.int64)
    mode = 0            # 0 individual / differential, 1 T or H (paint colours), 2 planar
    if not diff and not punch:
        for i in range(3):
            base[0, i] = (src[i] & 0xF0) | (src[i] >> 4)
            base[1, i] = ((src[i] & 0xF) << 4) | (src[i] & 0xF)
    elif rd < 0 or rd > 31:          # T mode
        mode = 1
        base[0, 0] = _ext4((((s0 >> 3) & 3) << 2) | (s0 & 3))
        base[0, 1] = _ext4((s1 >> 4) & 0xF)
        base[0, 2] = _ext4(s1 & 0xF)
        base[1, 0] = _ext4((s2 >> 4) & 0xF)
        base[1, 1] = _ext4(s2 & 0xF)
        base[1, 2] = _ext4((s3 >> 4) & 0xF)
        d = _DISTANCE[(((s3 >> 2) & 3) << 1) | (s3 & 1)]
        for i in range(3):
            paint[0, i] = base[0, i]
            paint[1, i] = _clamp(base[1, i] + d, 255)
            paint[2, i] = base[1, i]
            paint[3, i] = _clamp(base[1, i] - d, 255)
    elif gd < 0 or gd > 31:          # H mode
        mode = 1
        base[0, 0] = _ext4((s0 >> 3) & 0xF)
        base[0, 1] = _ext4(((s0 & 7) << 1) | ((s1 >> 4) & 1))
        base[0, 2] = _ext4((s1 & 8) | ((s1 & 3) << 1) | ((s2 >> 7) & 1))
        base[1, 0] = _ext4((s2 >> 3) & 0xF)
        base[1, 1] = _ext4(((s2 & 7) << 1) | ((s3 >> 7) & 1))
        base[1, 2] = _ext4((s3 >> 3) & 0xF)
        v1 = (base[0, 0] << 16) + (base[0, 1] << 8) + base[0, 2]
        v2 = (base[1, 0] << 16) + (base[1, 1] << 8) + base[1, 2]
        d = _DISTANCE[(s3 & 4) | ((s3 & 1) << 1) | (1 if v1 >= v2 else 0)]
        for i in range(3):
            paint[0, i] = _clamp(base[0, i] + d, 255)
            paint[1, i] = _clamp(base[0, i] - d, 255)
            paint[2, i] = _clamp(base[1, i] + d, 255)
            paint[3, i] = _clamp(base[1, i] - d, 255)
    elif bd < 0 or bd > 31:          # planar mode
        mode = 2
        opaque = True
        s4, s5, s6, s7 = np.int64(b[o + 4]), np.int64(b[o + 5]), np.int64(b[o + 6]), np.int64(b[o + 7])
        t = (s0 >> 1) & 0x3F
        base[0, 0] = (t << 2) | (t >> 4)
        t = ((s0 & 1) << 6) | ((s1 >> 1) & 0x3F)
        base[0, 1] = (t << 1) | (t >> 6)
        t = ((s1 & 1) << 5) | (s2 & 0x18) | ((s2 & 3) << 1) | ((s3 >> 7) & 1)
        base[0, 2] = (t << 2) | (t >> 4)
        t = ((s3 & 0x7C) >> 1) | (s3 & 1)
        base[1, 0] = (t << 2) | (t >> 4)
        t = (s4 >> 1) & 0x7F
        base[1, 1] = (t << 1) | (t >> 6)
        t = ((s4 & 1) << 5) | ((s5 >> 3) & 0x1F)
        base[1, 2] = (t << 2) | (t >> 4)
        t = ((s5 & 7) << 3) | ((s6 >> 5) & 7)
        base[2, 0] = (t << 2) | (t >> 4)
        t = ((s6 & 0x1F) << 2) | ((s7 >> 6) & 3)
        base[2, 1] = (t << 1) | (t >> 6)
        t = s7 & 0x3F
        base[2, 2] = (t << 2) | (t >> 4)
    else:                            # differential mode
        for i in range(3):
            base[0, i] = _ext5(src[i] >> 3)
            base[1, i] = _ext5(((src[i] >> 3) + _LOOKUP[src[i] & 7]) & 0x1F)
    table = _ETC1_MODIFIERS if (not punch or opaque) else _NON_OPAQUE_MODIFIERS
    t1, t2 = (s3 >> 5) & 7, (s3 >> 2) & 7
    flipped = (s3 & 1) != 0
    pix = (np.int64(b[o + 4]) << 24) | (np.int64(b[o + 5]) << 16) | (np.int64(b[o + 6]) << 8) | np.int64(b[o + 7])
    for y in range(4):
        for x in range(4):
            if y0 + y >= height or x0 + x >= width:
                continue
            bit = y + x * 4
            idx = ((pix >> (15 + bit)) & 2) | ((pix >> bit) & 1)
            texel = out[y0 + y, x0 + x]
            texel[3] = 255
            if mode != 2 and punch and not opaque and idx == 2:
                texel[0] = texel[1] = texel[2] = texel[3] = 0
                continue
            if mode == 0:
                blk = (1 if y >= 2 else 0) if flipped else (1 if x >= 2 else 0)
                m = table[t1 if blk == 0 else t2, idx]
                for i in range(3):
                    texel[i] = _clamp(base[blk, i] + m, 255)
            elif mode == 1:
                for i in range(3):
                    texel[i] = paint[idx, i]
            else:
                for i in range(3):
                    texel[i] = _clamp((x * (base[1, i] - base[0, i]) + y * (base[2, i] - base[0, i])
                                       + 4 * base[0, i] + 2) >> 2, 255)


@njit(cache=True)
def _eac_block(b, o, r11, out, ch, y0, x0, height, width, signed=False):
    """One EAC block (8 bytes at b[o:]): channel ``ch`` of out, 8-bit alpha (RGBA8_ETC2_EAC)
    or, ``r11``, the 11-bit value widened to 16 bits (out int32; ``signed``:
    etc2_signed_r11_fetch_texel, the base codeword as a signed byte, -128 read as -127,
    clamped to -1023 .. 1023, the magnitude widened)."""
    base = np.int64(b[o])
    if signed:
        base = base - 256 if base > 127 else base
        base = max(base, -127)
    mult = (np.int64(b[o + 1]) >> 4) & 0xF
    table = np.int64(b[o + 1]) & 0xF
    bits = np.int64(0)
    for k in range(6):
        bits = (bits << 8) | np.int64(b[o + 2 + k])
    for y in range(4):
        for x in range(4):
            if y0 + y >= height or x0 + x >= width:
                continue
            idx = (bits >> (((3 - y) + (3 - x) * 4) * 3)) & 7
            m = _EAC_MODIFIERS[table, idx]
            if signed:
                v = (base << 3) + ((m * mult) << 3 if mult != 0 else m)
                v = -1023 if v < -1023 else (1023 if v > 1023 else v)
                mag = abs(v)
                mag = (mag << 5) | (mag >> 5)
                out[y0 + y, x0 + x, ch] = mag if v >= 0 else -mag
            elif r11:
                v = _clamp(((base << 3) | 4) + ((m * mult) << 3 if mult != 0 else m), 2047)
                out[y0 + y, x0 + x, ch] = (v << 5) | (v >> 6)
            else:
                out[y0 + y, x0 + x, ch] = _clamp(base + m * mult, 255)


@njit(cache=True)
def _decode(fmt, data, width, height, out):
    bw = (width + 3) // 4
    size = 16 if fmt == RGBA8_ETC2_EAC or fmt == RG11_EAC or fmt == SIGNED_RG11_EAC else 8
    for by in range((height + 3) // 4):
        for bx in range(bw):
            o = (by * bw + bx) * size
            y0, x0 = by * 4, bx * 4
            if fmt == RGBA8_ETC2_EAC:
                _rgb_block(data, o + 8, False, out, y0, x0, height, width)
                _eac_block(data, o, False, out, 3, y0, x0, height, width)
            elif fmt == R11_EAC or fmt == RG11_EAC or fmt == SIGNED_R11_EAC or fmt == SIGNED_RG11_EAC:
                signed = fmt == SIGNED_R11_EAC or fmt == SIGNED_RG11_EAC
                _eac_block(data, o, True, out, 0, y0, x0, height, width, signed)
                if fmt == RG11_EAC or fmt == SIGNED_RG11_EAC:
                    _eac_block(data, o + 8, True, out, 1, y0, x0, height, width, signed)
            else:
                _rgb_block(data, o, fmt == RGB8_PUNCHTHROUGH, out, y0, x0, height, width)


def decode(fmt, data, width, height):
    """The texels of ETC2 / EAC ``data``: (height, width, 4) uint8 RGBA for the colour
    formats, (height, width, 2) int32 16-bit unorm / snorm values for (SIGNED_) R11 / RG11
    (green 0 for R11)."""
    r11 = fmt in (R11_EAC, RG11_EAC, SIGNED_R11_EAC, SIGNED_RG11_EAC)
    out = np.zeros((height, width, 2 if r11 else 4), np.int32 if r11 else np.uint8)
    _decode(fmt, np.ascontiguousarray(data, np.uint8), width, height, out)
    return out
