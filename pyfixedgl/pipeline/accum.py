"""The accumulation buffer's per-pixel operations (Mesa's accum.c on an RGBA16_SNORM
buffer; api/accum.py says what each does).

accum.c reads and writes the colour buffer through its format's unpack and pack
functions (_mesa_unpack_rgba_row, _mesa_pack_float_rgba_row), whatever
GL_FRAMEBUFFER_SRGB says.  OSMesa's buffer is plain RGBA8; the colour buffer of the GLX
visual a GLUT window gets on Mesa (llvmpipe, Xvfb) is an sRGB format, so there glAccum
turns the window's bytes into linear values (util_format's 256-entry table) and
GL_RETURN encodes them again (util_format_linear_float_to_srgb_8unorm: a table of 104
bucket lines, interpolated) -- measured: accumulating two ramps at 0.5 and returning
them is exact on all 768 values with this and off by up to 61 without it.
"""
import math

import numpy as np
from numba import njit

LOAD, ACCUM, ADD, MULT, RETURN = range(5)


def _srgb_to_linear(x):
    return x / 12.92 if x <= 0.04045 else math.pow((x + 0.055) / 1.055, 2.4)


# util_format_srgb_8unorm_to_linear_float_table: the double values printed with eight
# significant digits (u_format_srgb.py '%.7e') and read back as floats
SRGB8_TO_LINEAR = np.array([float("%.7e" % _srgb_to_linear(i / 255.0)) for i in range(256)], np.float32)

# util_format_linear_to_srgb_helper_table: for each of 104 buckets (13 binary exponents
# below 1.0, 3 mantissa bits each) the least-squares line through 255 * srgb(x) + 0.5
# over the bucket's floats (every 32nd), as (bias << 16) | scale in 16.16 fixed point
# (computed with u_format_srgb.py's sums, sequential in double, and checked against
# llvmpipe's glAccum results)
LINEAR_TO_SRGB8_LINES = np.array([
    0x0073000d, 0x007a000d, 0x0080000d, 0x0087000d, 0x008d000d, 0x0094000d, 0x009a000d, 0x00a1000d,
    0x00a7001a, 0x00b4001a, 0x00c1001a, 0x00ce001a, 0x00da001a, 0x00e7001a, 0x00f4001a, 0x0101001a,
    0x010e0033, 0x01280033, 0x01410033, 0x015b0033, 0x01750033, 0x018f0033, 0x01a80033, 0x01c20033,
    0x01dc0067, 0x020f0067, 0x02430067, 0x02760067, 0x02aa0067, 0x02dd0067, 0x03110067, 0x03440067,
    0x037800ce, 0x03df00ce, 0x044600ce, 0x04ad00ce, 0x051400ce, 0x057b00c5, 0x05dd00bc, 0x063b00b5,
    0x06970158, 0x07420142, 0x07e30130, 0x087b0120, 0x090b0112, 0x09940106, 0x0a1700fc, 0x0a9500f2,
    0x0b0f01cb, 0x0bf401ae, 0x0ccb0195, 0x0d950180, 0x0e56016e, 0x0f0d015e, 0x0fbc0150, 0x10630143,
    0x11070264, 0x1238023e, 0x1357021d, 0x14660201, 0x156601e9, 0x165a01d3, 0x174401c0, 0x182401af,
    0x18fe0331, 0x1a9602fe, 0x1c1502d2, 0x1d7e02ad, 0x1ed4028d, 0x201a0270, 0x21520256, 0x227d0240,
    0x239f0443, 0x25c003fe, 0x27bf03c4, 0x29a10392, 0x2b6a0367, 0x2d1d0341, 0x2ebe031f, 0x304d0300,
    0x31d105b0, 0x34a80555, 0x37520507, 0x39d504c5, 0x3c37048b, 0x3e7c0458, 0x40a8042a, 0x42bd0401,
    0x44c20798, 0x488e071e, 0x4c1c06b6, 0x4f76065d, 0x52a50610, 0x55ac05cc, 0x5892058f, 0x5b590559,
    0x5e0c0a23, 0x631c0980, 0x67db08f6, 0x6c55087f, 0x70940818, 0x74a007bd, 0x787d076c, 0x7c330723,
], np.uint32)


@njit(cache=True, inline="always")
def _wrap16(i):
    """A C int stored into a GLshort: the low 16 bits, signed."""
    return ((i + 32768) & 0xFFFF) - 32768


@njit(cache=True, inline="always")
def _short(v):
    """(GLshort) of a float as x86 code does it: cvttss2si to a 32-bit int (0x80000000,
    low bits 0, when out of range), then the low 16 bits."""
    if not (v > np.float32(-2147483648.0) and v < np.float32(2147483648.0)):
        return np.int32(0)
    return _wrap16(np.int32(v))


@njit(cache=True, inline="always")
def _ubyte(f):
    """util_format's float_to_ubyte: 0 for f <= 0 or NaN, 255 from 1 on, else the low byte
    of the bits of f * (255/256) + 32768 (whose ulp is 1/256: a round to nearest even)."""
    if not (f > np.float32(0.0)):
        return np.uint8(0)
    if f >= np.float32(1.0):
        return np.uint8(255)
    t = f * np.float32(255.0 / 256.0) + np.float32(32768.0)
    return np.uint8(np.int64(t * np.float32(256.0)) & 0xFF)


_SRGB_MIN_BITS = (127 - 13) << 23       # 2^-13, the table's first bucket: 0 below it
_SRGB_MIN = np.float32(2.0 ** -13)
_SRGB_ALMOST_ONE = np.uint32(0x3F7FFFFF).view(np.float32)


@njit(cache=True, inline="always")
def _linear_to_srgb8(x, lines, scratch, scratch_bits):
    """util_format_linear_float_to_srgb_8unorm: x clamped to [2^-13, 1 - ulp] (a NaN to
    the bottom), its bucket's line evaluated at the next 8 mantissa bits (the float's
    bits read through ``scratch``, a float32[1], and ``scratch_bits``, its uint32 view)."""
    if not (x > _SRGB_MIN):
        x = _SRGB_MIN
    if x > _SRGB_ALMOST_ONE:
        x = _SRGB_ALMOST_ONE
    scratch[0] = x
    u = np.int64(scratch_bits[0])
    tab = np.int64(lines[(u - _SRGB_MIN_BITS) >> 20])
    bias = (tab >> 16) << 9
    scale = tab & 0xFFFF
    return np.uint8(((bias + scale * ((u >> 12) & 0xFF)) >> 16) & 0xFF)


@njit(cache=True)
def accum_kernel(op, value, acc, color, x0, y0, x1, y1, mask, srgb, lin, lines):
    """One glAccum on rows y0..y1-1, columns x0..x1-1 (``acc`` int16 (h, w, 4) and
    ``color`` uint8 (h, w, 4), both top row first); ``mask`` the colour write mask;
    ``srgb``: the colour buffer has an sRGB format (red, green and blue through ``lin``,
    SRGB8_TO_LINEAR, and ``lines``, LINEAR_TO_SRGB8_LINES)."""
    scale = value * np.float32(32767.0)
    inv = value / np.float32(32767.0)
    scratch = np.empty(1, np.float32)
    scratch_bits = scratch.view(np.uint32)
    incr = _short(scale)
    for y in range(y0, y1):
        for x in range(x0, x1):
            for c in range(4):
                a = np.int32(acc[y, x, c])
                if op == RETURN:
                    if mask[c]:
                        f = np.float32(a) * inv
                        color[y, x, c] = _linear_to_srgb8(f, lines, scratch, scratch_bits) if srgb and c < 3 else _ubyte(f)
                    continue
                if op == LOAD or op == ACCUM:
                    if srgb and c < 3:
                        f = lin[color[y, x, c]]
                    else:
                        f = np.float32(color[y, x, c]) * np.float32(1.0 / 255.0)
                    s = _short(f * scale)
                    a = s if op == LOAD else a + s
                elif op == ADD:
                    a = a + incr
                else:
                    a = _short(np.float32(a) * value)
                acc[y, x, c] = _wrap16(a)
