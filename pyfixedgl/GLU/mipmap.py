"""gluBuild1DMipmaps*, gluBuild2DMipmaps* as libGLU 9.0 builds them (src/libutil/mipmap.c).

gluBuild2DMipmaps* work in the caller's element type (gluBuild2DMipmapLevelsCore):
* the size: each side to libGLU's nearest power of two (``nearest_power``: 3 * 2^k
  rounds up), halved together while level 1 of it would not fit (closestFit asks a
  proxy texture; Mesa's proxy check for level 1 is the maximum texture size >> 1);
* an image not of that size is rescaled by an area-weighted box filter in float32
  (scale_internal_ubyte and its siblings: the weight of each covered texel, summed in
  the order libGLU sums them, divided by the box area, truncated to the type);
* every next level is a 2x2 box, or a pair once one side is 1 (halveImage_*,
  halve1Dimage_*), each type with its own arithmetic (``_mean4`` / ``_mean2``);
  packed pixels are filtered as float components and packed again at every level
  (halveImagePackedPixel, scaleInternalPackedPixel);
* each level goes to glTexImage2D in the caller's format and type.
gluBuild1DMipmaps* and GL_BITMAP images go through images.py's unsigned shorts instead
(gluBuild1DMipmapLevelsCore, bitmapBuild2DMipmaps: fill_image, scale_internal for every
level, glTexImage* of GL_UNSIGNED_SHORT).
"""
import numpy as np
from numba import njit

from .. import constants as C
from ._constants import GLU_INVALID_VALUE
from .images import (PACKED, PLAIN_TYPES, as_bytes, check_mipmap_args, elements_per_group, extract_packed,
                     fill_image, format_components, padded, scale_internal, shove_packed)

__all__ = ["gluBuild1DMipmaps", "gluBuild1DMipmapLevels", "gluBuild2DMipmaps", "gluBuild2DMipmapLevels"]

f32 = np.float32


def _gl(gl):
    if gl is None:
        from .. import GL as gl
    return gl


def nearest_power(value):
    """libGLU nearestPower: the power of two nearest ``value`` (3 * 2^k goes up)."""
    i = 1
    while True:
        if value == 1:
            return i
        if value == 3:
            return i * 4
        value >>= 1
        i *= 2


def _log2(value):
    """computeLog: log2 of a power of two."""
    return int(value).bit_length() - 1


def closest_fit(gl, width, height, target=C.GL_TEXTURE_2D, internal=None, format=None, type=None):
    """closestFit: both sides at their nearest power of two, halved together while level
    1 of them is larger than a proxy texture accepts (Mesa: GL_MAX_TEXTURE_SIZE >> 1).
    The proxy glTexImage of level 1 is made too, for the GL error it may leave (a
    GL_BITMAP image of colour format: GL_INVALID_ENUM; libGLU then takes the same sizes,
    clamped to GL_MAX_TEXTURE_SIZE)."""
    if internal is not None:
        w1, h1 = max(nearest_power(width) >> 1, 1), max(nearest_power(height) >> 1, 1)
        if target in (C.GL_TEXTURE_1D, C.GL_PROXY_TEXTURE_1D):
            gl.glTexImage1D(C.GL_PROXY_TEXTURE_1D, 1, internal, w1, 0, format, type, None)
        else:
            gl.glTexImage2D(C.GL_PROXY_TEXTURE_2D, 1, internal, w1, h1, 0, format, type, None)
    limit = int(gl.glGetIntegerv(gl.GL_MAX_TEXTURE_SIZE)) >> 1
    w, h = nearest_power(width), nearest_power(height)
    while True:
        w1, h1 = (w >> 1 if w > 1 else w), (h >> 1 if h > 1 else h)
        if w1 <= limit and h1 <= limit:
            return w, h
        if w == 1 and h == 1:
            return w, h
        w, h = w1, h1


# --------------------------------------------------------------------------- filters
# element kinds of the caller's type, for libGLU's per-type arithmetic
KIND_FLOAT, KIND_SMALL, KIND_UINT, KIND_INT = 0, 1, 2, 3


@njit(cache=True, error_model="numpy", inline="always")
def _c_div(n, d):
    """C's integer division (truncates toward zero, as halveImage_byte's (sum + 2) / 4)."""
    q = abs(n) // d
    return -q if n < 0 else q


@njit(cache=True, error_model="numpy", inline="always")
def _mean2(a, b, kind):
    """halve1Dimage_*: (a + b) / 2 in the type's arithmetic."""
    if kind == KIND_SMALL:
        return float(_c_div(int(a) + int(b), 2))
    if kind == KIND_UINT:                   # ((double)a + (double)b) / 2.0, truncated
        return float(np.int64((a + b) / 2.0))
    if kind == KIND_INT:
        # halve1Dimage_int reads the ints as GLuint: ((float)ua + (float)ub) / 2.0, and the
        # double -> GLint conversion of x86-64 (cvttsd2si) gives INT_MIN out of range
        ua, ub = np.float32(a + 4294967296.0 if a < 0 else a), np.float32(b + 4294967296.0 if b < 0 else b)
        v = np.float64(np.float32(ua + ub)) / 2.0
        return -2147483648.0 if v >= 2147483648.0 else float(np.int64(v))
    s = np.float32(np.float32(a) + np.float32(b))
    return float(np.float32(np.float64(s) / 2.0))


@njit(cache=True, error_model="numpy", inline="always")
def _mean4(a, b, c, d, kind):
    """halveImage_*: the 2x2 box in the type's arithmetic."""
    if kind == KIND_SMALL:                  # ubyte, byte, ushort, short: (a + b + c + d + 2) / 4
        return float(_c_div(int(a) + int(b) + int(c) + int(d) + 2, 4))
    if kind == KIND_UINT:                   # in double: sum / 4 + 0.5, truncated
        return float(np.int64((a + b + c + d) / 4.0 + 0.5))
    s = np.float32(np.float32(np.float32(np.float32(a) + np.float32(b)) + np.float32(c)) + np.float32(d))
    if kind == KIND_INT:                    # a float sum / 4, + 0.5 in double, truncated toward 0
        return float(np.int64(np.float64(np.float32(s / np.float32(4.0))) + 0.5))
    return float(np.float32(s / np.float32(4.0)))


@njit(cache=True, error_model="numpy")
def halve(src, comps, kind):
    """halveImage_* / halve1Dimage_* on (h, w * comps) elements as float64 holding the
    type's values: 2x2 boxes, or pairs along the one side longer than 1."""
    h, wc = src.shape
    w = wc // comps
    if w == 1 or h == 1:
        n = max(w, h) // 2
        out = np.empty((1 if h == 1 else n, comps if h != 1 else n * comps))
        for i in range(n):
            for k in range(comps):
                if h == 1:
                    out[0, i * comps + k] = _mean2(src[0, 2 * i * comps + k], src[0, (2 * i + 1) * comps + k], kind)
                else:
                    out[i, k] = _mean2(src[2 * i, k], src[2 * i + 1, k], kind)
        return out
    nw, nh = w // 2, h // 2
    out = np.empty((nh, nw * comps))
    for i in range(nh):
        for j in range(nw):
            for k in range(comps):
                out[i, j * comps + k] = _mean4(src[2 * i, 2 * j * comps + k], src[2 * i, (2 * j + 1) * comps + k],
                                               src[2 * i + 1, 2 * j * comps + k],
                                               src[2 * i + 1, (2 * j + 1) * comps + k], kind)
    return out


@njit(cache=True, error_model="numpy", inline="always")
def _box_line(src, totals, comps, fixed, lo, hi, p_lo, p_mid, p_hi, along_x):
    """Add one row (``along_x``) or column of a box to ``totals``: its first element
    weighted ``p_lo``, the inner ones ``p_mid``, the last ``p_hi``, in that order."""
    for n in range(lo, hi + 1):
        p = p_lo if n == lo else (p_hi if n == hi else p_mid)
        for k in range(comps):
            v = src[fixed, n * comps + k] if along_x else src[n, fixed * comps + k]
            totals[k] += np.float32(np.float32(v) * p)


@njit(cache=True, error_model="numpy")
def scale_box(src, comps, wout, hout, kind):
    """scale_internal_ubyte / _ushort / _float: the area-weighted box filter of libGLU in
    float32, each output the sum of its covered input elements times their coverage in
    libGLU's order (first row, last row, first and last columns, the body), divided by
    the box area; truncated for the integer types (scale_internal_uint clamps at
    UINT_MAX)."""
    hin, wc = src.shape
    win = wc // comps
    one = np.float32(1.0)
    convy = np.float32(np.float32(hin) / np.float32(hout))
    convx = np.float32(np.float32(win) / np.float32(wout))
    convy_int = np.int64(np.floor(convy))
    convy_float = np.float32(convy - np.float32(convy_int))
    convx_int = np.int64(np.floor(convx))
    convx_float = np.float32(convx - np.float32(convx_int))
    area = np.float32(convx * convy)
    out = np.empty((hout, wout * comps))
    totals = np.zeros(4, np.float32)
    lowy_int, lowy_float = 0, np.float32(0.0)
    highy_int, highy_float = convy_int, convy_float
    for i in range(hout):
        if highy_int >= hin:
            highy_int = hin - 1
        lowx_int, lowx_float = 0, np.float32(0.0)
        highx_int, highx_float = convx_int, convx_float
        for j in range(wout):
            totals[:] = 0
            left_x = np.float32(one - lowx_float)
            if highy_int > lowy_int and highx_int > lowx_int:
                y_percent = np.float32(one - lowy_float)
                _box_line(src, totals, comps, lowy_int, lowx_int, highx_int, np.float32(y_percent * left_x),
                          y_percent, np.float32(y_percent * highx_float), True)
                _box_line(src, totals, comps, highy_int, lowx_int, highx_int,
                          np.float32(highy_float * left_x), highy_float, np.float32(highy_float * highx_float), True)
                for m in range(lowy_int + 1, highy_int):
                    for k in range(comps):
                        left = np.float32(np.float32(src[m, lowx_int * comps + k]) * left_x)
                        right = np.float32(np.float32(src[m, highx_int * comps + k]) * highx_float)
                        totals[k] += np.float32(left + right)
            elif highy_int > lowy_int:
                x_percent = np.float32(highx_float - lowx_float)
                _box_line(src, totals, comps, lowx_int, lowy_int, highy_int,
                          np.float32(np.float32(one - lowy_float) * x_percent), x_percent,
                          np.float32(x_percent * highy_float), False)
            elif highx_int > lowx_int:
                y_percent = np.float32(highy_float - lowy_float)
                _box_line(src, totals, comps, lowy_int, lowx_int, highx_int, np.float32(left_x * y_percent),
                          y_percent, np.float32(y_percent * highx_float), True)
            else:
                percent = np.float32(np.float32(highy_float - lowy_float) * np.float32(highx_float - lowx_float))
                for k in range(comps):
                    totals[k] += np.float32(np.float32(src[lowy_int, lowx_int * comps + k]) * percent)
            for m in range(lowy_int + 1, highy_int):
                for l in range(lowx_int + 1, highx_int):
                    for k in range(comps):
                        totals[k] += np.float32(src[m, l * comps + k])
            for k in range(comps):
                v = np.float32(totals[k] / area)
                if kind == KIND_FLOAT:
                    out[i, j * comps + k] = float(v)
                elif kind == KIND_UINT and v >= np.float32(4294967296.0):   # scale_internal_uint clamps
                    out[i, j * comps + k] = 4294967295.0
                else:                           # the C conversion: truncated toward 0
                    out[i, j * comps + k] = float(np.int64(v))
            lowx_int, lowx_float = highx_int, highx_float
            highx_int += convx_int
            highx_float = np.float32(highx_float + convx_float)
            if highx_float > one:
                highx_float = np.float32(highx_float - one)
                highx_int += 1
        lowy_int, lowy_float = highy_int, highy_float
        highy_int += convy_int
        highy_float = np.float32(highy_float + convy_float)
        if highy_float > one:
            highy_float = np.float32(highy_float - one)
            highy_int += 1
    return out


# --------------------------------------------------------------------------- the user's image
_STORE = ("GL_UNPACK_ALIGNMENT", "GL_UNPACK_SKIP_ROWS", "GL_UNPACK_SKIP_PIXELS", "GL_UNPACK_ROW_LENGTH",
          "GL_UNPACK_SWAP_BYTES")
_KINDS = {C.GL_UNSIGNED_BYTE: KIND_SMALL, C.GL_BYTE: KIND_SMALL, C.GL_UNSIGNED_SHORT: KIND_SMALL,
          C.GL_SHORT: KIND_SMALL, C.GL_UNSIGNED_INT: KIND_UINT, C.GL_INT: KIND_INT, C.GL_FLOAT: KIND_FLOAT}


def _store_modes(gl):
    """retrieveStoreModes: the unpack state libGLU reads the image with and restores
    (and GL_PACK_ALIGNMENT, which our glTexImage* sets as PyOpenGL's image converter
    does; libGLU's C calls leave it)."""
    modes = {p: int(gl.glGetIntegerv(getattr(gl, p))) for p in _STORE}
    modes["GL_PACK_ALIGNMENT"] = int(gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT))
    return modes


def _restore(gl, psm):
    for p, v in psm.items():
        gl.glPixelStorei(getattr(gl, p), v)


def _read_image(psm, width, height, comps, dtype, data):
    """The caller's image as (height, width * comps) elements (float64 holding the
    type's values), read as libGLU reads it: rows of GL_UNPACK_ROW_LENGTH groups padded
    to GL_UNPACK_ALIGNMENT, after the skipped rows and pixels, bytes swapped on request."""
    raw = as_bytes(data, dtype)
    item = np.dtype(dtype).itemsize
    group = item * comps
    rowsize = (psm["GL_UNPACK_ROW_LENGTH"] or width) * group
    align = psm["GL_UNPACK_ALIGNMENT"]
    if rowsize % align:
        rowsize += align - rowsize % align
    start = psm["GL_UNPACK_SKIP_ROWS"] * rowsize + psm["GL_UNPACK_SKIP_PIXELS"] * group
    raw = padded(raw, start + rowsize * height + width * group)
    rows = np.empty((height, width * group), np.uint8)
    for r in range(height):
        rows[r] = raw[start + r * rowsize:start + r * rowsize + width * group]
    swap = psm["GL_UNPACK_SWAP_BYTES"] and item > 1
    return rows.view(np.dtype(dtype).newbyteorder("S" if swap else "=")).astype(np.float64)


def _glu_store(psm):
    """fill_image's view of the unpack state (images.store_modes' keys)."""
    return {"ALIGNMENT": psm["GL_UNPACK_ALIGNMENT"], "ROW_LENGTH": psm["GL_UNPACK_ROW_LENGTH"],
            "SKIP_ROWS": psm["GL_UNPACK_SKIP_ROWS"], "SKIP_PIXELS": psm["GL_UNPACK_SKIP_PIXELS"],
            "SWAP_BYTES": psm["GL_UNPACK_SWAP_BYTES"], "LSB_FIRST": 0}


def _ushort_levels(gl, target, internal, width, height, wpot, hpot, format, type, user_level, base_level,
                   max_level, data, gl_lsb_first):
    """gluBuild1DMipmapLevelsCore and bitmapBuild2DMipmaps: the image through fill_image
    into unsigned shorts, every level scale_internal of the one before (the first of it
    rescaled to wpot x hpot unless it has that size), loaded as GL_UNSIGNED_SHORT with
    GL_UNPACK_ALIGNMENT 2.  ``cmpts`` is elements_per_group(format, type), 1 for a
    packed type although fill_image made 3 or 4 shorts a pixel: libGLU then scales only
    the first shorts (what it leaves of a new buffer is malloc's; zeros here)."""
    psm = _store_modes(gl)
    store = _glu_store(psm)
    store["LSB_FIRST"] = gl_lsb_first
    image = fill_image(store, width, height, format, type, data)
    cmpts = elements_per_group(format, type)
    fmt_comps = format_components(format)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)
    for p in _STORE[1:]:
        gl.glPixelStorei(getattr(gl, p), 0)
    one_d = target in (C.GL_TEXTURE_1D, C.GL_PROXY_TEXTURE_1D)
    levels = max(_log2(wpot), _log2(hpot)) + user_level
    try:
        w, h = width, height
        for level in range(user_level, levels + 1):
            if (w, h) != (wpot, hpot):
                if cmpts == fmt_comps:
                    image = scale_internal(image, cmpts, wpot, hpot)
                else:
                    flat = image.reshape(h, -1)[:, :w * cmpts]
                    scaled = np.zeros((hpot, wpot * fmt_comps), np.uint16)
                    scaled[:, :wpot * cmpts] = scale_internal(np.ascontiguousarray(flat), cmpts, wpot, hpot)
                    image = scaled
                w, h = wpot, hpot
            if base_level <= level <= max_level:
                pixels = np.ascontiguousarray(image, np.uint16).tobytes()
                if one_d:
                    gl.glTexImage1D(target, level, internal, w, 0, format, C.GL_UNSIGNED_SHORT, pixels)
                else:
                    gl.glTexImage2D(target, level, internal, w, h, 0, format, C.GL_UNSIGNED_SHORT, pixels)
            wpot, hpot = max(wpot // 2, 1), max(hpot // 2, 1)
    finally:
        _restore(gl, psm)
    return 0


def _extracted(words, type):
    """Packed pixels (h, w) as their float components (h, w * n), as float64."""
    h, w = words.shape
    return extract_packed(words.astype(np.int64), type).reshape(h, -1).astype(np.float64)


def _shoved(image, type):
    """Float components (h, w * n) as packed pixels (h, w)."""
    h = image.shape[0]
    return shove_packed(image.astype(f32).reshape(h, -1, len(PACKED[type][1])), type)


def _build_levels(gl, target, internal, width, height, wpot, hpot, format, type, user_level,
                  base_level, max_level, data):
    """gluBuild2DMipmapLevelsCore: level ``user_level`` is the image (rescaled to wpot x
    hpot unless it has that size), each next one the halved one before, down to 1x1;
    the levels in [base_level, max_level] are loaded."""
    if type == C.GL_BITMAP:      # bitmapBuild2DMipmaps: levels 0 .. of closestFit's size, all loaded
        wpot, hpot = closest_fit(gl, width, height, target, internal, format, type)
        return _ushort_levels(gl, target, internal, width, height, wpot, hpot, format, type, 0, 0, 1000, data,
                              int(gl.glGetIntegerv(gl.GL_UNPACK_LSB_FIRST)))
    packed = type in PACKED
    kind = KIND_FLOAT if packed else _KINDS[type]
    dtype = np.dtype({1: np.uint8, 2: np.uint16, 4: np.uint32}[PACKED[type][0]]) if packed else PLAIN_TYPES[type]
    comps = len(PACKED[type][1]) if packed else format_components(format)
    levels = max(_log2(wpot), _log2(hpot)) + user_level
    psm = _store_modes(gl)
    # the levels are computed from the bytes as they are (halveImage_* / scale_internal_*
    # "swap" with __GLU_SWAP_*_BYTES, no swap on x86: see images.py), but a power-of-two
    # image is loaded as level user_level by the caller's own glTexImage2D, swapped
    direct = _read_image(psm, width, height, 1 if packed else comps, dtype, data)
    image = _read_image(dict(psm, GL_UNPACK_SWAP_BYTES=0), width, height, 1 if packed else comps, dtype, data)
    if packed:      # halveImagePackedPixel / scaleInternalPackedPixel: float components of each level
        image = _extracted(image, type)
    for p in _STORE:
        gl.glPixelStorei(getattr(gl, p), 1 if p == "GL_UNPACK_ALIGNMENT" else 0)
    try:
        w, h = width, height
        if (w, h) != (wpot, hpot):
            if w == 2 * wpot and h == 2 * hpot:     # scale_internal_*: a plain halving
                image = halve(image, comps, kind)
            else:
                image = scale_box(image, comps, wpot, hpot, kind)
            w, h = wpot, hpot
            if packed:                              # shoved into the level's pixels and read back
                image = _extracted(_shoved(image, type), type)
        for level in range(user_level, levels + 1):
            if level > user_level:
                image = halve(image, comps, kind)
                w, h = max(w // 2, 1), max(h // 2, 1)
                if packed:
                    image = _extracted(_shoved(image, type), type)
            if base_level <= level <= max_level:
                if level == user_level and (w, h) == (width, height):
                    pixels = direct
                else:
                    pixels = _shoved(image, type) if packed else image
                raw = np.ascontiguousarray(pixels.astype(dtype)).tobytes()
                # gluBuild2DMipmapLevelsCore loads the first level it computed (the rescaled
                # image, or the power-of-two image's first halving) tightly packed but under
                # the caller's GL_UNPACK_ALIGNMENT, unlike the later ones it pads: GL reads its
                # rows at the aligned stride (and past the buffer's end: zeros here)
                first = level == (user_level + 1 if (width, height) == (wpot, hpot) else user_level)
                align = psm["GL_UNPACK_ALIGNMENT"] if first else 1
                if align > 1:
                    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, align)
                    raw += bytes(h * align)
                gl.glTexImage2D(target, level, internal, w, h, 0, format, type, raw)
                if align > 1:
                    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    finally:
        _restore(gl, psm)
    return 0


def _args_error(format, type, *sides):
    """The builders' first checks: checkMipmapArgs, then a side below 1 GLU_INVALID_VALUE."""
    return check_mipmap_args(format, type) or (GLU_INVALID_VALUE if min(sides) < 1 else 0)


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data, gl=None):
    """Levels 0 .. log2(longer side) of ``data`` rescaled to libGLU's power of two."""
    gl = _gl(gl)
    rc = _args_error(format, type, width, height)
    if rc:
        return rc
    if type == C.GL_BITMAP:             # (bitmapBuild2DMipmaps makes its own closestFit)
        return _build_levels(gl, target, internalFormat, int(width), int(height), 1, 1, format, type, 0, 0, 0, data)
    wpot, hpot = closest_fit(gl, int(width), int(height), target, internalFormat, format, type)
    levels = max(_log2(wpot), _log2(hpot))
    return _build_levels(gl, target, internalFormat, int(width), int(height), wpot, hpot, format, type,
                         0, 0, levels, data)


def gluBuild2DMipmapLevels(target, internalFormat, width, height, format, type, userLevel, baseLevel,
                           maxLevel, data, gl=None):
    """Levels ``userLevel`` .. of an image taken as it is (no rescaling), loading only
    ``baseLevel`` .. ``maxLevel`` (isLegalLevels checks them)."""
    gl = _gl(gl)
    rc = _args_error(format, type, width, height)
    if rc:
        return rc
    levels = max(_compute_log(width), _compute_log(height)) + userLevel
    if not _legal_levels(userLevel, baseLevel, maxLevel, levels):
        return GLU_INVALID_VALUE
    return _build_levels(gl, target, internalFormat, int(width), int(height), int(width), int(height),
                         format, type, userLevel, baseLevel, maxLevel, data)


def _legal_levels(user_level, base_level, max_level, levels):
    """isLegalLevels."""
    return not (base_level < 0 or base_level < user_level or max_level < base_level or levels < max_level)


def gluBuild1DMipmaps(target, internalFormat, width, format, type, data, gl=None):
    """Levels 0 .. of ``data`` rescaled to libGLU's power of two (closestFit of width x 1),
    through unsigned shorts (gluBuild1DMipmapLevelsCore)."""
    gl = _gl(gl)
    rc = _args_error(format, type, width)
    if rc:
        return rc
    wpot, _ = closest_fit(gl, int(width), 1, target, internalFormat, format, type)
    return _ushort_levels(gl, target, internalFormat, int(width), 1, wpot, 1, format, type, 0, 0, _log2(wpot),
                          data, 0)


def gluBuild1DMipmapLevels(target, internalFormat, width, format, type, userLevel, baseLevel, maxLevel, data,
                           gl=None):
    """Levels ``userLevel`` .. of a 1D image taken at its width (a width not a power of
    two makes computeLog -1: only isLegalLevels' checks tell)."""
    gl = _gl(gl)
    rc = _args_error(format, type, width)
    if rc:
        return rc
    levels = _compute_log(width) + userLevel
    if not _legal_levels(userLevel, baseLevel, maxLevel, levels):
        return GLU_INVALID_VALUE
    return _ushort_levels(gl, target, internalFormat, int(width), 1, int(width), 1, format, type, userLevel,
                          baseLevel, maxLevel, data, 0)


def _compute_log(value):
    """computeLog: log2 of a power of two, -1 for any other size."""
    value = int(value)
    return _log2(value) if value > 0 and value & (value - 1) == 0 else -1
