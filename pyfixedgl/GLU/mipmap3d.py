"""gluBuild3DMipmaps and gluBuild3DMipmapLevels as libGLU 9.0 builds them
(src/libutil/mipmap.c gluBuild3DMipmapLevelsCore), in the caller's element type:

* the size (gluBuild3DMipmaps): each side to libGLU's nearest power of two, all three
  halved together while a proxy texture refuses level 1 of them (closestFit3D asks
  GL_PROXY_TEXTURE_3D itself: llvmpipe's proxy, api/proxy.py);
* the caller's image is addressed with GL_UNPACK_ROW_LENGTH, ALIGNMENT, SKIP_ROWS,
  SKIP_PIXELS, SKIP_IMAGES and IMAGE_HEIGHT (its bytes never swapped for the filters:
  libGLU's swap macros read little-endian, a no-op on x86); libGLU then sets the unpack skips, row
  length and image height to 0 but leaves the alignment (and, until the first level is
  loaded, the byte swapping), so the levels it passes are read by GL at the caller's
  alignment;
* a power-of-two image is level userLevel as it is; an image of another size is
  rescaled by gluScaleImage3D: through unsigned shorts (fill_image), a 3D box filter in
  float32 (scaleInternal3D: the covered volume of each texel, (sum + 0.5) / volume in
  double, truncated) and back through the GL_PACK_* state (empty_image);
* every next level is halveImage3D while the depth is above 1 -- the mean of a 2x2x2
  box in double, of 2x1x2 / 1x2x2 boxes once the width or height is 1
  (halveImageSlice), of pairs along the depth at 1x1 -- truncated into the type (no
  rounding: (GLubyte)(sum / 8.0)), and the 2D halveImage_* (mipmap.halve) once the depth
  is 1.
Packed pixel types (GL_UNSIGNED_BYTE_3_3_2 ... GL_UNSIGNED_INT_2_10_10_10_REV) go the same
way in their packed words, each halving on the pixels' float components (extract332 ...,
images.extract_packed) and packed again (shove332 ...): halveImagePackedPixel3D, its 2x2x2
box summed in float32 in libGLU's order and divided by 8.0f (2x1x2 / 1x2x2 boxes by 4.0f
and depth pairs by 2.0f: halveImagePackedPixelSlice, whose pointer walk reads past the
first slice: ``halve_3d_packed``), the 2D halveImagePackedPixel once the depth is 1
(mipmap.halve in float); gluScaleImage3D scales their format's components.
"""
import numpy as np
from numba import njit

from .. import constants as C
from ._constants import GLU_INVALID_ENUM, GLU_INVALID_VALUE
from .images import PACKED, PLAIN_TYPES, _box_ends, _covered, as_bytes, elements_per_group, empty_image, \
    extract_packed, fill_image, format_components, padded, shove_packed
from .mipmap import KIND_FLOAT, _KINDS, _args_error, _compute_log, _gl, _legal_levels, _log2, halve, nearest_power

__all__ = ["gluBuild3DMipmaps", "gluBuild3DMipmapLevels"]

_UNPACK = ("ALIGNMENT", "SKIP_ROWS", "SKIP_PIXELS", "ROW_LENGTH", "SWAP_BYTES", "SKIP_IMAGES", "IMAGE_HEIGHT")
_PACK = ("ALIGNMENT", "SKIP_ROWS", "SKIP_PIXELS", "ROW_LENGTH", "SWAP_BYTES")


def _modes(gl):
    """retrieveStoreModes3D (the unpack state, and the pack state emptyImage3D writes
    with), plus GL_PACK_ALIGNMENT to restore (our glTexImage3D sets it as PyOpenGL's image
    converter does; libGLU's C calls leave it)."""
    unpack = {p: int(gl.glGetIntegerv(getattr(gl, "GL_UNPACK_" + p))) for p in _UNPACK}
    pack = {p: int(gl.glGetIntegerv(getattr(gl, "GL_PACK_" + p))) for p in _PACK}
    return unpack, pack


def _restore(gl, unpack, pack):
    for p, v in unpack.items():
        gl.glPixelStorei(getattr(gl, "GL_UNPACK_" + p), v)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, pack["ALIGNMENT"])


def closest_fit_3d(gl, width, height, depth, internal, format, type):
    """closestFit3D: the three nearest powers of two, halved together while the proxy
    texture of their level 1 has width 0 (1x1x1 always fits)."""
    w, h, d = nearest_power(width), nearest_power(height), nearest_power(depth)
    while True:
        w1, h1, d1 = (w >> 1 if w > 1 else w), (h >> 1 if h > 1 else h), (d >> 1 if d > 1 else d)
        gl.glTexImage3D(C.GL_PROXY_TEXTURE_3D, 1, internal, w1, h1, d1, 0, format, type, None)
        if int(gl.glGetTexLevelParameteriv(C.GL_PROXY_TEXTURE_3D, 1, C.GL_TEXTURE_WIDTH)) != 0:
            return w, h, d
        if w == h == d == 1:
            return 1, 1, 1
        w, h, d = w1, h1, d1


@njit(cache=True, error_model="numpy", inline="always")
def _shove(v, is_float):
    """shoveUbyte ... shoveFloat: the double into the type (truncated; a float rounded)."""
    return np.float64(np.float32(v)) if is_float else np.trunc(v)


@njit(cache=True, error_model="numpy")
def halve_3d(src, comps, width, height, depth, row, image, is_float):
    """halveImage3D / halveImageSlice on the elements ``src`` (float64 holding the type's
    values), walking them as libGLU walks its byte pointer: ``row`` and ``image`` are its
    row and image strides in elements (rowPadBytes and imagePadBytes skipped as it skips
    them).  Each output element the double mean of its box, in libGLU's order."""
    hw, hh, hd = width // 2, height // 2, depth // 2
    row_pad = row - width * comps
    image_pad = image - width * height * comps
    s = 0
    o = 0
    if width == 1 and height == 1:             # a 1-pixel column: pairs along the depth
        out = np.empty(hd * comps)
        for _ in range(hd):
            for _c in range(comps):
                out[o] = _shove((0.0 + src[s] + src[s + image]) / 2.0, is_float)
                o += 1
                s += 1
            s += row
        return out
    if width == 1 or height == 1:
        # a horizontal slice (2x1x2 boxes: the next pixel, two rows on per slice) or a
        # vertical one (1x2x2 boxes: the next row, two images on per slice)
        n, step, after_pair, after_slice = ((hw, comps, comps, row_pad + row) if height == 1 else
                                            (hh, row, row_pad + row, image_pad + image))
        out = np.empty(n * hd * comps)
        for _ in range(hd):
            for _j in range(n):
                for _c in range(comps):
                    t = 0.0 + src[s] + src[s + step] + src[s + image] + src[s + image + step]
                    out[o] = _shove(t / 4.0, is_float)
                    o += 1
                    s += 1
                s += after_pair
            s += after_slice
        return out
    out = np.empty(hw * hh * hd * comps)
    for _ in range(hd):
        for _i in range(hh):
            for _j in range(hw):
                for _c in range(comps):
                    t = 0.0 + src[s] + src[s + comps] + src[s + row] + src[s + row + comps]
                    t = t + src[s + image] + src[s + comps + image] + src[s + row + image]
                    t = t + src[s + row + comps + image]
                    out[o] = _shove(t / 8.0, is_float)
                    o += 1
                    s += 1
                s += comps
            s += row_pad + row
        s += image_pad + image
    return out


@njit(cache=True, error_model="numpy", inline="always")
def _px(px, i, k):
    """Component k of pixel i, 0 past the end (libGLU reads on into whatever follows)."""
    return px[i, k] if i < px.shape[0] else np.float32(0.0)


@njit(cache=True, error_model="numpy")
def halve_3d_packed(px, width, height, depth, row, image):
    """halveImagePackedPixel3D / halveImagePackedPixelSlice on the float32 components ``px``
    (pixels, n) of packed pixels (``row`` and ``image``: libGLU's strides, in pixels): each
    output pixel's components the float32 sum of its box in libGLU's order (totals = 0,
    += each pixel's) divided by the box's size in float, the boxes where libGLU's pointer
    walk puts them, which is not always where they belong (measured against libGLU 9.0):
    the 2x2x2 walk steps one image on after each slice's rows, without the image padding
    (IMAGE_HEIGHT above the height); the slices step two images on after every box
    (a 2x1x2 or 1x2x2 box), so past the first slice they read the next images' boxes and
    then past the image: what follows it is read (the caller's buffer at the first
    halving, zeros here past it)."""
    n = px.shape[1]
    hw, hh, hd = width // 2, height // 2, depth // 2
    zero = np.float32(0.0)
    s = 0
    if width == 1 or height == 1:
        # a 1-pixel column (pairs along the depth), a horizontal (2x1x2) or vertical
        # (1x2x2) slice; every box two images after the one before
        m = hd * (1 if width == height else (hw if height == 1 else hh))
        step = 0 if width == height else (1 if height == 1 else row)
        div = np.float32(2.0 if width == height else 4.0)
        out = np.empty((m, n), np.float32)
        for o in range(m):
            for k in range(n):
                t = np.float32(zero + _px(px, s, k))
                if step:
                    t = np.float32(t + _px(px, s + step, k))
                t = np.float32(t + _px(px, s + image, k))
                if step:
                    t = np.float32(t + _px(px, s + image + step, k))
                out[o, k] = np.float32(t / div)
            s += 2 * image
        return out
    out = np.empty((hw * hh * hd, n), np.float32)
    o = 0
    for _ in range(hd):
        for _i in range(hh):
            for _j in range(hw):
                for k in range(n):
                    t = np.float32(zero + _px(px, s, k))
                    for q in (s + 1, s + row, s + row + 1, s + image, s + 1 + image, s + row + image,
                              s + row + 1 + image):
                        t = np.float32(t + _px(px, q, k))
                    out[o, k] = np.float32(t / np.float32(8.0))
                o += 1
                s += 2
            s += row - 2 * hw + row        # (padBytes, then the second row of the pair)
        s += image
    return out


@njit(cache=True, error_model="numpy")
def scale_internal_3d(src, comps, win, hin, din, wout, hout, dout):
    """scaleInternal3D on unsigned shorts (din * hin, win * comps): each output element
    the box of the input its footprint covers (a 1-texel box along an axis that grows),
    centred on it, wrapping at the edges, every covered texel weighted by the covered
    volume (x * y, then * z, in float32), summed in float32; (sum + 0.5) / volume in
    double, truncated."""
    out = np.empty((dout * hout, wout * comps), np.uint16)
    convz = np.float32(np.float32(din) / np.float32(dout))
    convy = np.float32(np.float32(hin) / np.float32(hout))
    convx = np.float32(np.float32(win) / np.float32(wout))
    totals = np.zeros(4, np.float32)
    for d in range(dout):
        lowz, highz = _box_ends(convz, d, din > dout)       # (scale_internal's boxes, in 3D)
        for i in range(hout):
            lowy, highy = _box_ends(convy, i, hin > hout)
            for j in range(wout):
                lowx, highx = _box_ends(convx, j, win > wout)
                totals[:] = 0
                volume = np.float32(0.0)
                z = lowz
                zint = int(np.floor(np.float64(z)))
                while z < highz:
                    zindex = (zint + din) % din
                    zp = _covered(z, zint, highz)
                    y = lowy
                    yint = int(np.floor(np.float64(y)))
                    while y < highy:
                        yindex = (yint + hin) % hin
                        yp = _covered(y, yint, highy)
                        x = lowx
                        xint = int(np.floor(np.float64(x)))
                        while x < highx:
                            xindex = (xint + win) % win
                            xp = _covered(x, xint, highx)
                            percent = np.float32(np.float32(xp * yp) * zp)
                            volume = np.float32(volume + percent)
                            r = zindex * hin + yindex
                            for k in range(comps):
                                totals[k] = np.float32(totals[k] + np.float32(np.float32(src[r, xindex * comps + k])
                                                                              * percent))
                            xint += 1
                            x = np.float32(xint)
                        yint += 1
                        y = np.float32(yint)
                    zint += 1
                    z = np.float32(zint)
                for k in range(comps):
                    out[d * hout + i, j * comps + k] = np.int64((np.float64(totals[k]) + 0.5)
                                                                / np.float64(volume)) & 0xFFFF
    return out


def _elements(raw, dtype, swap, count):
    """The first ``count`` elements of the bytes ``raw`` as float64 (zeros past its end)."""
    item = np.dtype(dtype).itemsize
    raw = padded(raw, count * item)[:count * item]
    dt = np.dtype(dtype).newbyteorder("S") if swap and item > 1 else np.dtype(dtype)
    return np.frombuffer(raw.tobytes(), dt).astype(np.float64)


def _halved(src, comps, w, h, d, row, image, kind, is_float, type):
    """One halving of a level (elements ``src`` at strides ``row`` / ``image``): 3D while
    the depth is above 1, else halveImage_* of the one image; a packed ``type``'s words
    through their float components (halveImagePackedPixel3D)."""
    if type in PACKED:
        px = extract_packed(src.astype(np.int64), type)
        if d > 1:
            out = halve_3d_packed(np.ascontiguousarray(px, np.float32), w, h, d, row, image)
        else:
            n = px.shape[1]
            rows = np.stack([px[r * row:r * row + w].reshape(-1) for r in range(h)]).astype(np.float64)
            out = halve(np.ascontiguousarray(rows), n, KIND_FLOAT).reshape(-1, n).astype(np.float32)
        return shove_packed(out, type).astype(np.float64)
    if d > 1:
        return halve_3d(src, comps, w, h, d, row, image, is_float)
    rows = np.stack([src[r * row:r * row + w * comps] for r in range(h)])
    return halve(np.ascontiguousarray(rows), comps, kind).reshape(-1)


def _build_3d(gl, target, internal, width, height, depth, wpot, hpot, dpot, format, type, user_level,
              base_level, max_level, data, modes):
    """gluBuild3DMipmapLevelsCore."""
    unpack, pack = modes
    packed = type in PACKED
    dtype = {1: np.uint8, 2: np.uint16, 4: np.uint32}[PACKED[type][0]] if packed else PLAIN_TYPES[type]
    item = np.dtype(dtype).itemsize
    kind = KIND_FLOAT if packed else _KINDS[type]
    is_float = type == C.GL_FLOAT
    comps = elements_per_group(format, type)      # (1 for a packed type: one word a pixel)
    # (computeLog: -1 for a side not a power of two, gluBuild3DMipmapLevels's sizes)
    levels = max(_compute_log(wpot), _compute_log(hpot), _compute_log(dpot)) + user_level
    group = item * comps
    row_size = (unpack["ROW_LENGTH"] or width) * group
    if row_size % unpack["ALIGNMENT"]:
        row_size += unpack["ALIGNMENT"] - row_size % unpack["ALIGNMENT"]
    image_size = (unpack["IMAGE_HEIGHT"] or height) * row_size
    start = unpack["SKIP_ROWS"] * row_size + unpack["SKIP_PIXELS"] * group + unpack["SKIP_IMAGES"] * image_size
    raw = as_bytes(data, dtype)
    users = padded(raw, start)[start:]
    # (extractUshort ... "swap" with __GLU_SWAP_*_BYTES, which assemble the bytes
    # little-endian: no swap on x86, as in the 2D builders; GL swaps the user's level)
    swap = False
    for p in ("SKIP_ROWS", "SKIP_PIXELS", "ROW_LENGTH", "SKIP_IMAGES", "IMAGE_HEIGHT"):
        gl.glPixelStorei(getattr(gl, "GL_UNPACK_" + p), 0)

    def load(level, w, h, d, pixels):
        if base_level <= level <= max_level:
            gl.glTexImage3D(target, level, internal, w, h, d, 0, format, type, pixels)
    try:
        level = user_level
        if (width, height, depth) == (wpot, hpot, dpot):
            load(level, width, height, depth, users.tobytes())
            if levels == 0:
                return 0
            count = (depth - 1) * (image_size // item) + (height - 1) * (row_size // item) + width * comps
            # (a packed slice's walk reads on past the image: the caller's bytes after it)
            count = len(users) // item if packed else count + image_size // item + row_size // item
            src = _halved(_elements(users, dtype, swap, count), comps,
                          width, height, depth, row_size // item, image_size // item, kind, is_float, type)
            w, h, d = max(width // 2, 1), max(height // 2, 1), max(depth // 2, 1)
            level += 1
        else:
            # gluScaleImage3D: read with the unpack state left (the alignment, the swap),
            # written through the pack state, then taken as tightly packed
            store = {"ALIGNMENT": unpack["ALIGNMENT"], "ROW_LENGTH": 0, "SKIP_ROWS": 0, "SKIP_PIXELS": 0,
                     "SWAP_BYTES": unpack["SWAP_BYTES"], "LSB_FIRST": 0}
            shorts = fill_image(store, width, height * depth, format, type, users)
            scaled = scale_internal_3d(np.ascontiguousarray(shorts, np.uint16), format_components(format),
                                       width, height, depth, wpot, hpot, dpot)   # (elements_per_group(format, 0))
            out = np.zeros((wpot * group + 8) * hpot * dpot + 64, np.uint8)
            empty_image(dict(pack, LSB_FIRST=0), wpot, hpot * dpot, format, type, scaled, out)
            src = _elements(out, dtype, False, wpot * hpot * dpot * comps)
            w, h, d = wpot, hpot, dpot
        gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, 0)
        load(level, w, h, d, src.astype(dtype).tobytes())
        row, image = w * comps, w * comps * h
        for level in range(level + 1, levels + 1):
            src = _halved(src, comps, w, h, d, row, image, kind, is_float, type)
            # libGLU's strides after each halving: the image size is recomputed only when the
            # height halves, so once the height is 1 a halving width leaves it twice the
            # row (a packed slice then reads every other image: halve_3d_packed reads past
            # the level as zeros; the plain types keep the true size, their halve_3d has no
            # such guard)
            if w > 1:
                w, row = w // 2, row // 2
            if h > 1:
                h = h // 2
                image = row * h
            d = max(d // 2, 1)
            if not packed:
                image = row * h
            load(level, w, h, d, src.astype(dtype).tobytes())
    finally:
        _restore(gl, unpack, pack)
    return 0


def _args_error_3d(format, type, width, height, depth):
    """The 3D builders' checks: checkMipmapArgs, a side below 1, then GL_BITMAP
    (GLU_INVALID_ENUM: no 3D bitmaps)."""
    return _args_error(format, type, width, height, depth) or (GLU_INVALID_ENUM if type == C.GL_BITMAP else 0)


def gluBuild3DMipmaps(target, internalFormat, width, height, depth, format, type, data, gl=None):
    """Levels 0 .. log2(longest side) of ``data`` rescaled to libGLU's powers of two."""
    gl = _gl(gl)
    rc = _args_error_3d(format, type, width, height, depth)
    if rc:
        return rc
    modes = _modes(gl)
    wpot, hpot, dpot = closest_fit_3d(gl, int(width), int(height), int(depth), internalFormat, format, type)
    levels = max(_log2(wpot), _log2(hpot), _log2(dpot))
    return _build_3d(gl, target, internalFormat, int(width), int(height), int(depth), wpot, hpot, dpot, format,
                     type, 0, 0, levels, data, modes)


def gluBuild3DMipmapLevels(target, internalFormat, width, height, depth, format, type, userLevel, baseLevel,
                           maxLevel, data, gl=None):
    """Levels ``userLevel`` .. of an image taken at its size, loading ``baseLevel`` ..
    ``maxLevel`` (isLegalLevels checks them)."""
    gl = _gl(gl)
    rc = _args_error_3d(format, type, width, height, depth)
    if rc:
        return rc
    levels = max(_compute_log(width), _compute_log(height), _compute_log(depth)) + userLevel
    if not _legal_levels(userLevel, baseLevel, maxLevel, levels):
        return GLU_INVALID_VALUE
    return _build_3d(gl, target, internalFormat, int(width), int(height), int(depth), int(width), int(height),
                     int(depth), format, type, userLevel, baseLevel, maxLevel, data, _modes(gl))
