"""libGLU 9.0's generic image path (src/libutil/mipmap.c) and gluScaleImage.

gluScaleImage, gluBuild1DMipmap* and the GL_BITMAP case of gluBuild2DMipmaps do not
work in the caller's type: the image is read through the GL_UNPACK_* state into
unsigned shorts (fill_image: each type has its own "rough" conversion, e.g. a byte
times 516, a short times 2, an int >> 15), scaled there by a centred box filter with
wrap-around (scale_internal: (sum + 0.5) / area), and written back through the
GL_PACK_* state (empty_image: the inverse conversions, e.g. >> 8 for unsigned bytes).
Packed pixel types unpack to float components in [0, 1] (extract332 ...: field / max
in double), stored as ushort by * 65535 in float, and pack back by c * max + 0.5
(shove332 ...).

GL_UNPACK_SWAP_BYTES: libGLU's __GLU_SWAP_2_BYTES / _4_BYTES macros build the value
from its bytes in little-endian order, which on a little-endian host is no swap.  So
wherever libGLU "swaps" with them (extract565 and the other packed unpackers, the
halveImage_* and scale_internal_* swap paths) the bytes are read as they are; only
fill_image's and empty_image's plain types (a union's bytes reordered) really swap.
"""
import numpy as np
from numba import njit

from .. import constants as C
from ..api.texture import PACKED_TYPES
from ._constants import GLU_INVALID_ENUM, GLU_INVALID_OPERATION, GLU_INVALID_VALUE

__all__ = ["gluScaleImage"]

f32 = np.float32
LEGAL_FORMATS = (C.GL_COLOR_INDEX, C.GL_STENCIL_INDEX, C.GL_DEPTH_COMPONENT, C.GL_RED, C.GL_GREEN,
                 C.GL_BLUE, C.GL_ALPHA, C.GL_RGB, C.GL_RGBA, C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA,
                 C.GL_BGR, C.GL_BGRA)
PLAIN_TYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_BYTE: np.int8, C.GL_UNSIGNED_SHORT: np.uint16,
               C.GL_SHORT: np.int16, C.GL_UNSIGNED_INT: np.uint32, C.GL_INT: np.int32, C.GL_FLOAT: np.float32}
# packed types: (bytes, fields (mask, shift, largest) in component order, whether the
# shove multiplies in double: shove233rev and shove565rev write "* 7.0", the others "* 7")
PACKED = {t: (size, fields, t in (C.GL_UNSIGNED_BYTE_2_3_3_REV, C.GL_UNSIGNED_SHORT_5_6_5_REV))
          for t, (size, fields) in PACKED_TYPES.items()}
LEGAL_TYPES = (C.GL_BITMAP,) + tuple(PLAIN_TYPES) + tuple(PACKED)
_UINT_TYPE = {1: np.uint8, 2: np.uint16, 4: np.uint32}


def format_components(format):
    """elements_per_group(format, 0)."""
    return {C.GL_RGB: 3, C.GL_BGR: 3, C.GL_LUMINANCE_ALPHA: 2, C.GL_RGBA: 4, C.GL_BGRA: 4}.get(format, 1)


def elements_per_group(format, type):
    """elements_per_group: 1 for a packed type (one element holds the group)."""
    return 1 if type in PACKED else format_components(format)


def legal_packed_format(format, type):
    """isLegalFormatForPackedPixelType: 3-component packed types want GL_RGB, the
    4-component ones GL_RGBA or GL_BGRA."""
    if type not in PACKED:
        return True
    return format == C.GL_RGB if len(PACKED[type][1]) == 3 else format in (C.GL_RGBA, C.GL_BGRA)


def check_mipmap_args(format, type):
    """checkMipmapArgs: GLU_INVALID_ENUM, GLU_INVALID_OPERATION or 0."""
    if format not in LEGAL_FORMATS or type not in LEGAL_TYPES or format == C.GL_STENCIL_INDEX:
        return GLU_INVALID_ENUM
    if not legal_packed_format(format, type):
        return GLU_INVALID_OPERATION
    return 0


_STORE = ("ALIGNMENT", "ROW_LENGTH", "SKIP_ROWS", "SKIP_PIXELS", "SWAP_BYTES", "LSB_FIRST")


def store_modes(gl, prefix):
    """retrieveStoreModes: the GL_UNPACK_* (``prefix`` "UNPACK") or GL_PACK_* state."""
    return {p: int(gl.glGetIntegerv(getattr(gl, f"GL_{prefix}_{p}"))) for p in _STORE}


def as_bytes(data, dtype=np.uint8):
    """The caller's image memory as uint8: the bytes of anything with a buffer (bytes,
    numpy and ctypes arrays: libGLU takes a void pointer), a sequence's values as
    ``dtype`` elements."""
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(data, np.uint8)
    try:
        return np.frombuffer(memoryview(np.ascontiguousarray(data) if isinstance(data, np.ndarray) else data)
                             .cast("B"), np.uint8)
    except TypeError:
        return np.ascontiguousarray(np.asarray(data, dtype)).reshape(-1).view(np.uint8)


def _layout(psm, width, comps, type):
    """(row stride, first byte, bytes of a row's groups) in the user's memory."""
    groups = psm["ROW_LENGTH"] or width
    if type == C.GL_BITMAP:
        rowsize = (groups * comps + 7) // 8
    else:
        size = PACKED[type][0] if type in PACKED else np.dtype(PLAIN_TYPES[type]).itemsize
        rowsize = groups * size * comps
    pad = rowsize % psm["ALIGNMENT"]
    if pad:
        rowsize += psm["ALIGNMENT"] - pad
    if type == C.GL_BITMAP:
        return rowsize, psm["SKIP_ROWS"] * rowsize + psm["SKIP_PIXELS"] * comps // 8, None
    return rowsize, psm["SKIP_ROWS"] * rowsize + psm["SKIP_PIXELS"] * size * comps, width * size * comps


def _elements(type, swap):
    size = PACKED[type][0] if type in PACKED else np.dtype(PLAIN_TYPES[type]).itemsize
    dt = np.dtype(_UINT_TYPE[size] if type in PACKED else PLAIN_TYPES[type])
    return dt.newbyteorder(">" if swap and size > 1 else "<") if size > 1 else dt


def _bits(psm, width, height, comps, raw):
    """The GL_BITMAP elements (height, width * comps) as 0/1 (GL_UNPACK_LSB_FIRST)."""
    rowsize, start, _ = _layout(psm, width, comps, C.GL_BITMAP)
    raw = padded(raw, start + rowsize * (height + 1))
    first = psm["SKIP_PIXELS"] * comps % 8
    n = width * comps
    out = np.empty((height, n), np.uint16)
    idx = first + np.arange(n)
    for r in range(height):
        byte = raw[start + r * rowsize + idx // 8]
        bit = idx % 8 if psm["LSB_FIRST"] else 7 - idx % 8
        out[r] = (byte >> bit) & 1
    return out


def fill_image(psm, width, height, format, type, data):
    """fill_image: the user's image as (height, width * components) unsigned shorts."""
    raw = as_bytes(data, _elements(type, False) if type != C.GL_BITMAP else np.uint8)
    index = format in (C.GL_COLOR_INDEX, C.GL_STENCIL_INDEX)
    comps = elements_per_group(format, type)
    if type == C.GL_BITMAP:
        bits = _bits(psm, width, height, comps, raw)
        return bits if index else bits * np.uint16(65535)
    rowsize, start, span = _layout(psm, width, comps, type)
    raw = padded(raw, start + rowsize * height + span)
    rows = np.stack([raw[start + r * rowsize:start + r * rowsize + span] for r in range(height)])
    # (extract565 ... "swap" with __GLU_SWAP_2_BYTES, which assembles the bytes little-endian:
    # on x86 no swap at all; only the plain types' widget really swaps)
    swap = psm["SWAP_BYTES"] and type not in PACKED
    v = np.ascontiguousarray(rows).view(_elements(type, swap)).astype(
        np.float32 if type == C.GL_FLOAT else np.int64)
    if type in PACKED:
        return _f32_to_u16(extract_packed(v, type) * f32(65535.0)).reshape(height, -1)
    if index:
        return _f32_to_u16(v) if type == C.GL_FLOAT else (v & 0xFFFF).astype(np.uint16)
    scale = {C.GL_UNSIGNED_BYTE: lambda x: x * 257, C.GL_BYTE: lambda x: x * 516,
             C.GL_UNSIGNED_SHORT: lambda x: x, C.GL_SHORT: lambda x: x * 2,
             C.GL_UNSIGNED_INT: lambda x: x >> 16, C.GL_INT: lambda x: x >> 15}
    if type == C.GL_FLOAT:
        with np.errstate(over="ignore", invalid="ignore"):
            return _f32_to_u16(f32(65535.0) * v)
    return (scale[type](v) & 0xFFFF).astype(np.uint16)


def extract_packed(words, type):
    """extract332 ...: the fields of packed pixels as float components (field / largest
    in double, stored as float), one more axis of them."""
    return np.stack([f32((words & m) >> s) / np.float64(mx) if mx != 1 else f32((words & m) >> s)
                     for m, s, mx in PACKED[type][1]], axis=-1).astype(f32)


def shove_packed(comps, type):
    """shove332 ...: float components (last axis) back into packed pixels, each field
    (GLuint)(c * largest + 0.5) (the product in float, or double for the two "* 7.0"
    ones) masked into place.  (For gluScaleImage's c = ushort / 65535.0 the two products
    round alike for all 65536 values; the mipmap builders' box means need not.)"""
    _, fields, double = PACKED[type]
    word = np.zeros(comps.shape[:-1], np.int64)
    for k, (m, s, mx) in enumerate(fields):
        c = comps[..., k]
        ck = c.astype(np.float64) * mx if double else (c * f32(mx)).astype(np.float64)
        word |= (np.trunc(ck + 0.5).astype(np.int64) << s) & m
    return word


def _f32_to_u16(x):
    """C's float -> unsigned short on x86-64: cvttss2si to a 32-bit int (0x80000000 out of
    range or NaN), low 16 bits kept."""
    t = np.trunc(np.asarray(x, np.float64))
    with np.errstate(invalid="ignore"):
        ok = (t >= -2147483648.0) & (t < 2147483648.0)
        return (np.where(ok, t, 0.0).astype(np.int64) & 0xFFFF).astype(np.uint16)


def padded(raw, need):
    """The caller's bytes, zeros past their end up to ``need`` (libGLU reads what its
    layout says, whatever the buffer)."""
    if len(raw) >= need:
        return raw
    out = np.zeros(need, np.uint8)
    out[:len(raw)] = raw
    return out


def empty_image(psm, width, height, format, type, image, out):
    """empty_image: write the (height, width * components) unsigned shorts ``image`` into
    ``out`` (uint8, writable) through the GL_PACK_* state ``psm``; bytes between rows
    and bits outside the image are left alone."""
    index = format in (C.GL_COLOR_INDEX, C.GL_STENCIL_INDEX)
    comps = elements_per_group(format, type)
    v = image.astype(np.int64)
    if type == C.GL_BITMAP:
        rowsize, start, _ = _layout(psm, width, comps, C.GL_BITMAP)
        on = (v & 1) if index else (v > 32767)
        idx = psm["SKIP_PIXELS"] * comps % 8 + np.arange(width * comps)
        for r in range(height):
            pos = start + r * rowsize + idx // 8
            mask = (1 << (idx % 8 if psm["LSB_FIRST"] else 7 - idx % 8)).astype(np.uint8)
            for p, m, b in zip(pos, mask, on[r]):
                out[p] = (out[p] | m) if b else (out[p] & ~m & 0xFF)
        return
    if type in PACKED:
        vals = shove_packed((v.reshape(height, width, -1) / 65535.0).astype(f32), type)
    elif type == C.GL_FLOAT:
        vals = v.astype(f32) if index else (v.astype(f32) / f32(65535.0)).astype(f32)
    elif index:
        vals = v
    else:
        vals = {C.GL_UNSIGNED_BYTE: lambda x: x >> 8, C.GL_BYTE: lambda x: x >> 9,
                C.GL_UNSIGNED_SHORT: lambda x: x, C.GL_SHORT: lambda x: x >> 1,
                C.GL_UNSIGNED_INT: lambda x: x * 65537, C.GL_INT: lambda x: (x * 65537) // 2}[type](v)
    dt = _elements(type, psm["SWAP_BYTES"])      # integers wrap as C's conversions do
    rows = np.ascontiguousarray(vals.astype(dt)).view(np.uint8).reshape(height, -1)
    rowsize, start, span = _layout(psm, width, comps, type)
    for r in range(height):
        out[start + r * rowsize:start + r * rowsize + span] = rows[r]


@njit(cache=True, error_model="numpy", inline="always")
def _box_ends(conv, n, shrinking):
    """scale_internal: output pixel ``n``'s box along one axis, centred at conv * (n + 0.5),
    conv wide when shrinking, else 1 (float32, the + 0.5 in double as C promotes it)."""
    c = np.float32(np.float64(conv) * (n + 0.5))
    if shrinking:
        half = np.float32(conv / np.float32(2.0))
        return np.float32(c - half), np.float32(c + half)
    return np.float32(np.float64(c) - 0.5), np.float32(np.float64(c) + 0.5)


@njit(cache=True, error_model="numpy", inline="always")
def _covered(pos, cell, high):
    """scale_internal: how much of texel ``cell`` the box covers from ``pos`` (float32)."""
    if high < np.float32(cell + 1):
        return np.float32(high - pos)
    return np.float32(np.float32(cell + 1) - pos)


@njit(cache=True, error_model="numpy")
def scale_internal(src, comps, wout, hout):
    """scale_internal: each output element the box of the input it covers (the output
    pixel's footprint, or a 1-pixel box when enlarging), centred on it, wrapping around
    the edges, every covered texel weighted by its covered area in float32; the
    result (sum + 0.5) / area in double, truncated to unsigned short.  An exact
    halving is halveImage: (a + b + c + d + 2) / 4."""
    hin, wc = src.shape
    win = wc // comps
    out = np.empty((hout, wout * comps), np.uint16)
    if win == 2 * wout and hin == 2 * hout:
        for i in range(hout):
            for j in range(wout * comps):
                jj = (j // comps) * 2 * comps + j % comps
                s = (np.int64(src[2 * i, jj]) + np.int64(src[2 * i, jj + comps]) + np.int64(src[2 * i + 1, jj])
                     + np.int64(src[2 * i + 1, jj + comps]) + 2)
                out[i, j] = s // 4
        return out
    convy = np.float32(np.float32(hin) / np.float32(hout))
    convx = np.float32(np.float32(win) / np.float32(wout))
    totals = np.zeros(4, np.float32)
    for i in range(hout):
        lowy, highy = _box_ends(convy, i, hin > hout)
        for j in range(wout):
            lowx, highx = _box_ends(convx, j, win > wout)
            totals[:] = 0
            area = np.float32(0.0)
            y = lowy
            yint = int(np.floor(np.float64(y)))
            while y < highy:
                yindex = (yint + hin) % hin
                ypercent = _covered(y, yint, highy)
                x = lowx
                xint = int(np.floor(np.float64(x)))
                while x < highx:
                    xindex = (xint + win) % win
                    xpercent = _covered(x, xint, highx)
                    percent = np.float32(xpercent * ypercent)
                    area = np.float32(area + percent)
                    for k in range(comps):
                        totals[k] = np.float32(totals[k] + np.float32(np.float32(src[yindex, xindex * comps + k])
                                                                      * percent))
                    xint += 1
                    x = np.float32(xint)
                yint += 1
                y = np.float32(yint)
            for k in range(comps):
                out[i, j * comps + k] = np.int64((np.float64(totals[k]) + 0.5) / np.float64(area)) & 0xFFFF
    return out


def gluScaleImage(format, wIn, hIn, typeIn, dataIn, wOut, hOut, typeOut, dataOut=None, gl=None):
    """PyOpenGL's gluScaleImage (the raw C call): writes the scaled image into ``dataOut``
    (a ctypes array, bytearray or writable numpy array, as large as the GL_PACK_* state
    needs) and returns libGLU's code.  Without ``dataOut`` (our extension) the image is
    returned as bytes instead (tightly packed only when the pack state is the default)."""
    from .mipmap import _gl
    gl = _gl(gl)
    if wIn == 0 or hIn == 0 or wOut == 0 or hOut == 0:
        return 0
    if wIn < 0 or hIn < 0 or wOut < 0 or hOut < 0:
        return GLU_INVALID_VALUE
    if format not in LEGAL_FORMATS or typeIn not in LEGAL_TYPES or typeOut not in LEGAL_TYPES:
        return GLU_INVALID_ENUM
    if not legal_packed_format(format, typeIn) or not legal_packed_format(format, typeOut):
        return GLU_INVALID_OPERATION
    wIn, hIn, wOut, hOut = int(wIn), int(hIn), int(wOut), int(hOut)
    before = fill_image(store_modes(gl, "UNPACK"), wIn, hIn, format, typeIn, dataIn)
    after = scale_internal(before, format_components(format), wOut, hOut)
    pack = store_modes(gl, "PACK")
    if dataOut is None:
        rowsize, start, _ = _layout(pack, wOut, elements_per_group(format, typeOut), typeOut)
        out = np.zeros(start + rowsize * hOut, np.uint8)
        empty_image(pack, wOut, hOut, format, typeOut, after, out)
        return out.tobytes()
    out = as_bytes(dataOut)
    if not out.flags.writeable:
        raise TypeError("gluScaleImage: dataOut must be writable")
    empty_image(pack, wOut, hOut, format, typeOut, after, out)
    return 0
