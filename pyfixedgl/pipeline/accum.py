"""The accumulation buffer's per-pixel operations (Mesa's accum.c on an RGBA16_SNORM
buffer; api/accum.py says what each does)."""
import numpy as np
from numba import njit

LOAD, ACCUM, ADD, MULT, RETURN = range(5)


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


@njit(cache=True)
def accum_kernel(op, value, acc, color, x0, y0, x1, y1, mask):
    """One glAccum on rows y0..y1-1, columns x0..x1-1 (``acc`` int16 (h, w, 4) and
    ``color`` uint8 (h, w, 4), both top row first); ``mask`` the colour write mask."""
    scale = value * np.float32(32767.0)
    inv = value / np.float32(32767.0)
    incr = _short(scale)
    for y in range(y0, y1):
        for x in range(x0, x1):
            for c in range(4):
                a = np.int32(acc[y, x, c])
                if op == RETURN:
                    if mask[c]:
                        color[y, x, c] = _ubyte(np.float32(a) * inv)
                    continue
                if op == LOAD or op == ACCUM:
                    s = _short((np.float32(color[y, x, c]) * np.float32(1.0 / 255.0)) * scale)
                    a = s if op == LOAD else a + s
                elif op == ADD:
                    a = a + incr
                else:
                    a = _short(np.float32(a) * value)
                acc[y, x, c] = _wrap16(a)
