"""FXT1 decoding (3DFX_texture_compression_FXT1) as Mesa 22.3 fetches it
(util/format/u_format_fxt1.c fxt1_decode_1): 8x4 texel blocks of 16 bytes, the mode in
the top 3 bits (00x HI, 010 CHROMA, 011 ALPHA, 1xx MIXED), the 5-bit colours widened by
the tables _rgb_scale_5 / _rgb_scale_6 (round(c * 255 / 31), round(c * 255 / 63)), the
in-between colours LERP(n, t, c0, c1) = ((n - t) c0 + t c1 + n / 2) / n in integers.
Texel (i, j) of a block is t = i + 4 j for the left 4x4 half, 16 + (i - 4) + 4 j for
the right.  Words are read little-endian from any byte offset as the C code reads them
(a read that runs past the block sees the next block's bytes, never used bits)."""
import numpy as np
from numba import njit

FXT1_RGB, FXT1_RGBA = 0x86B0, 0x86B1


@njit(cache=True)
def _up5(c):
    c &= 31
    return (c * 255 + 15) // 31


@njit(cache=True)
def _up6(c, b):
    c = ((c & 31) << 1) | (b & 1)
    return (c * 255 + 31) // 63


@njit(cache=True)
def _lerp(n, t, c0, c1):
    return ((n - t) * c0 + t * c1 + n // 2) // n


@njit(cache=True)
def _word(d, o):
    return np.int64(d[o]) | (np.int64(d[o + 1]) << 8) | (np.int64(d[o + 2]) << 16) | (np.int64(d[o + 3]) << 24)


@njit(cache=True)
def _sel(d, o, which):
    """CC_SEL: word which / 32 of the block shifted by which % 32."""
    return _word(d, o + 4 * (which // 32)) >> (which & 31)


@njit(cache=True)
def _texel(d, o, t, rgba):
    mode = (_word(d, o + 12) >> 29) & 7
    if mode < 2:                                   # HI
        t3 = t * 3
        idx = (_word(d, o + t3 // 8) >> (t3 & 7)) & 7
        if idx == 7:
            rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0
            return
        cc = _word(d, o + 12)
        b0, g0, r0 = _up5(cc), _up5(cc >> 5), _up5(cc >> 10)
        b1, g1, r1 = _up5(cc >> 15), _up5(cc >> 20), _up5(cc >> 25)
        if idx == 0:
            rgba[0], rgba[1], rgba[2] = r0, g0, b0
        elif idx == 6:
            rgba[0], rgba[1], rgba[2] = r1, g1, b1
        else:
            rgba[0], rgba[1], rgba[2] = _lerp(6, idx, r0, r1), _lerp(6, idx, g0, g1), _lerp(6, idx, b0, b1)
        rgba[3] = 255
    elif mode == 2:                                # CHROMA
        w = o + 4 if t & 16 else o
        idx = (_word(d, w) >> ((t & 15) * 2)) & 3
        k = idx * 15
        kk = _word(d, o + 8 + k // 8) >> (k & 7)
        rgba[0], rgba[1], rgba[2], rgba[3] = _up5(kk >> 10), _up5(kk >> 5), _up5(kk), 255
    elif mode == 3:                                # ALPHA
        if _sel(d, o, 124) & 1:
            if t & 16:
                idx = (_word(d, o + 4) >> ((t & 15) * 2)) & 3
                c0b, c0g, c0r, c0a = _word(d, o + 11) >> 6, _sel(d, o, 99), _sel(d, o, 104), _sel(d, o, 119)
            else:
                idx = (_word(d, o) >> (t * 2)) & 3
                c0b, c0g, c0r, c0a = _sel(d, o, 64), _sel(d, o, 69), _sel(d, o, 74), _sel(d, o, 109)
            c1b, c1g, c1r, c1a = _sel(d, o, 79), _sel(d, o, 84), _sel(d, o, 89), _sel(d, o, 114)
            if idx == 0:
                r, g, b, a = _up5(c0r), _up5(c0g), _up5(c0b), _up5(c0a)
            elif idx == 3:
                r, g, b, a = _up5(c1r), _up5(c1g), _up5(c1b), _up5(c1a)
            else:
                r = _lerp(3, idx, _up5(c0r), _up5(c1r))
                g = _lerp(3, idx, _up5(c0g), _up5(c1g))
                b = _lerp(3, idx, _up5(c0b), _up5(c1b))
                a = _lerp(3, idx, _up5(c0a), _up5(c1a))
        else:
            w = o + 4 if t & 16 else o
            idx = (_word(d, w) >> ((t & 15) * 2)) & 3
            if idx == 3:
                r = g = b = a = 0
            else:
                a = _up5(_word(d, o + 12) >> (idx * 5 + 13))
                k = idx * 15
                kk = _word(d, o + 8 + k // 8) >> (k & 7)
                r, g, b = _up5(kk >> 10), _up5(kk >> 5), _up5(kk)
        rgba[0], rgba[1], rgba[2], rgba[3] = r, g, b, a
    else:                                          # MIXED
        if t & 16:
            idx = (_word(d, o + 4) >> ((t & 15) * 2)) & 3
            c0b, c0g, c0r = _word(d, o + 11) >> 6, _sel(d, o, 99), _sel(d, o, 104)
            c1b, c1g, c1r = _sel(d, o, 109), _sel(d, o, 114), _sel(d, o, 119)
            glsb, selb = _sel(d, o, 126), _sel(d, o, 33)
        else:
            idx = (_word(d, o) >> (t * 2)) & 3
            c0b, c0g, c0r = _sel(d, o, 64), _sel(d, o, 69), _sel(d, o, 74)
            c1b, c1g, c1r = _sel(d, o, 79), _sel(d, o, 84), _sel(d, o, 89)
            glsb, selb = _sel(d, o, 125), _sel(d, o, 1)
        if _sel(d, o, 124) & 1:                    # alpha[0] = 1: three colours and transparent
            if idx == 3:
                rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0
                return
            if idx == 0:
                r, g, b = _up5(c0r), _up5(c0g), _up5(c0b)
            elif idx == 2:
                r, g, b = _up5(c1r), _up6(c1g, glsb), _up5(c1b)
            else:
                r = (_up5(c0r) + _up5(c1r)) // 2
                g = (_up5(c0g) + _up6(c1g, glsb)) // 2
                b = (_up5(c0b) + _up5(c1b)) // 2
        else:
            if idx == 0:
                r, g, b = _up5(c0r), _up6(c0g, glsb ^ selb), _up5(c0b)
            elif idx == 3:
                r, g, b = _up5(c1r), _up6(c1g, glsb), _up5(c1b)
            else:
                r = _lerp(3, idx, _up5(c0r), _up5(c1r))
                g = _lerp(3, idx, _up6(c0g, glsb ^ selb), _up6(c1g, glsb))
                b = _lerp(3, idx, _up5(c0b), _up5(c1b))
        rgba[0], rgba[1], rgba[2], rgba[3] = r, g, b, 255


@njit(cache=True)
def _decode(d, width, height, out):
    bw = (width + 7) // 8
    for y in range(height):
        for x in range(width):
            o = ((y // 4) * bw + x // 8) * 16
            i = x & 7
            t = i + 12 if i & 4 else i
            _texel(d, o, t + (y & 3) * 4, out[y, x])


def decode(fmt, data, width, height):
    """The (height, width, 4) uint8 RGBA texels of FXT1 ``data`` (rows bottom first)."""
    out = np.zeros((height, width, 4), np.uint8)
    n = ((width + 7) // 8) * ((height + 3) // 4) * 16
    padded = np.zeros(n + 4, np.uint8)          # (the reads past the last block)
    padded[:n] = data[:n]
    _decode(padded, width, height, out)
    return out
