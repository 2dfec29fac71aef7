"""The S3TC (DXT1 / DXT3 / DXT5) and LATC encoders of Mesa 22.3: what glTexImage2D,
glTexSubImage2D and glCopyTexImage2D with a compressed internal format store
(texcompress_s3tc.c _mesa_texstore_rgb_dxt1 & co -> texcompress_s3tc_tmp.h
tx_compress_dxtn, the integrated libtxc_dxtn encoder).  A texture-upload cost: one
Numba kernel per image, run once.

Per 4x4 block (the texels of the block inside the image only; a block at the right or
top edge of an image whose side is no multiple of 4 has fewer):

* colour (encodedxtcolorblockfaster): the two base colours start as the texels with the
  smallest and largest weighted square length 4 r^2 + 16 g^2 + b^2 (DXT1 RGBA leaves
  out texels of alpha <= 127, ALPHACUT); ``fancybasecolorsearch`` moves each by the mean
  signed error of the texels mapped to it (weights 3 / 2 / 1 of the four-colour
  palette, C's truncating division), clamps, pushes two colours that would pack alike
  apart, and orders them -- the last comparison with libtxc_dxtn's misplaced
  parenthesis, ``(r1 << 8 | g1 << 3 | b1) >> 3``, kept; ``storedxtencodedblock``
  truncates them to 5/6/5 bits (the palette of the *truncated* 8-bit values, not
  the bit-replicated ones), picks each texel's nearest of the four colours (the first
  of equals), and for DXT1 also of the three-colour palette (the average, black for
  transparent texels), keeping the smaller total error (the three-colour one whenever a
  texel is transparent);
* DXT3 alpha: the high nibble of each alpha;
* DXT5 alpha (encodedxt5alpha): a block of only 0s or only 255s is the first texel's
  alpha with byte 1 left as it was (zeros for new storage) and no codes; otherwise the
  best of three encodings by squared error: seven steps between the smallest and largest
  alpha (0 and 255 when present), five steps between the inner extremes with codes 6 / 7
  for 0 / 255, and the five-step one with the ends refined by the mean error.

LATC (what Mesa chooses for GL_COMPRESSED_LUMINANCE / _LUMINANCE_ALPHA:
texcompress_rgtc.c -> texcompress_rgtc_tmp.h encode_rgtc_ubyte) is the DXT5 alpha
encoder on the luminance (and then the alpha) channel, with one more shortcut: a block of
a single value other than 0 and 255 is that value, byte 1 left as it was.

Texel codes of texels outside the image are undefined on Mesa (libtxc_dxtn leaves the
arrays they come from uninitialised); they are 0 here."""
import numpy as np
from numba import njit

DXT1_RGB, DXT1_RGBA, DXT3, DXT5 = 0x83F0, 0x83F1, 0x83F2, 0x83F3
LATC1, LATC2 = 0x8C70, 0x8C72          # EXT_texture_compression_latc (unsigned)
_RW, _GW, _BW = 4, 16, 1
_ALPHACUT = 127


@njit(cache=True)
def _cdiv(a, b):
    """C's integer division (truncating toward zero)."""
    q = abs(a) // abs(b)
    return q if (a >= 0) == (b > 0) else -q


@njit(cache=True)
def _pack565_trunc(c):
    return ((c[0] & 0xF8) << 8) | ((c[1] & 0xFC) << 3) | (c[2] >> 3)


@njit(cache=True)
def _four_colours(c0, c1):
    """The four-colour palette of two 8-bit colours: the ends, then the thirds (truncated)."""
    cv = np.empty((4, 3), np.int64)
    for i in range(3):
        cv[0, i] = c0[i]
        cv[1, i] = c1[i]
        cv[2, i] = (c0[i] * 2 + c1[i]) // 3
        cv[3, i] = (c0[i] + c1[i] * 2) // 3
    return cv


@njit(cache=True)
def _nearest(src, j, i, cv, n):
    """(index, error) of the first of the ``n`` palette colours nearest texel (j, i) by
    the weighted squared distance 4 dr^2 + 16 dg^2 + db^2."""
    best_err = 0xFFFFFFFF
    enc = 0
    for k in range(n):
        dr = src[j, i, 0] - cv[k, 0]
        dg = src[j, i, 1] - cv[k, 1]
        db = src[j, i, 2] - cv[k, 2]
        e = dr * dr * _RW + dg * dg * _GW + db * db * _BW
        if e < best_err:
            best_err = e
            enc = k
    return enc, best_err


@njit(cache=True)
def _fancy_base_colour_search(src, nx, ny, best):
    """fancybasecolorsearch: ``best`` (2, 3) int64 refined in place."""
    test = np.empty((2, 3), np.int64)
    if _pack565_trunc(best[0]) < _pack565_trunc(best[1]):
        test[0, :] = best[0]
        test[1, :] = best[1]
    else:
        test[0, :] = best[1]
        test[1, :] = best[0]
    cv = _four_colours(test[0], test[1])
    errlin = np.zeros((2, 3), np.int64)
    nr = np.zeros(2, np.int64)
    for j in range(ny):
        for i in range(nx):
            enc = _nearest(src, j, i, cv, 4)[0]
            # the weights of the texel's error on each base colour (3 for an end, 2 / 1 between)
            w0 = (3, 0, 2, 1)[enc]
            for z in range(3):
                errlin[0, z] += w0 * (src[j, i, z] - cv[enc, z])
                errlin[1, z] += (3 - w0) * (src[j, i, z] - cv[enc, z])
            nr[0] += w0
            nr[1] += 3 - w0
    for k in range(2):
        if nr[k] == 0:
            nr[k] = 1
    for j in range(2):
        for i in range(3):
            v = test[j, i] + _cdiv(errlin[j, i], nr[j])
            test[j, i] = 0 if v <= 0 else (255 if v >= 255 else v)
    if (abs(test[0, 0] - test[1, 0]) < 8 and abs(test[0, 1] - test[1, 1]) < 4
            and abs(test[0, 2] - test[1, 2]) < 8):
        # so close that they might pack to the same 16-bit value: pushed apart
        dred = abs(test[0, 0] - test[1, 0])
        dgreen = 2 * abs(test[0, 1] - test[1, 1])
        dblue = abs(test[0, 2] - test[1, 2])
        dmax = max(dred, dgreen, dblue)
        if dmax > 0:
            factor = 2 if dmax > 4 else (3 if dmax > 2 else 4)
            if test[1, 1] >= test[0, 1]:
                ind1, ind0 = 1, 0
            else:
                ind1, ind0 = 0, 1
            test[ind1, 1] = min(test[ind1, 1] + factor * dgreen, 255)
            # (libtxc_dxtn compares red with the other colour's green here)
            k = ind1 if test[ind1, 0] - test[ind0, 1] > 0 else ind0
            test[k, 0] = min(test[k, 0] + factor * dred, 255)
            k = ind1 if test[ind1, 2] - test[ind0, 2] > 0 else ind0
            test[k, 2] = min(test[k, 2] + factor * dblue, 255)
    right = (((test[1, 0] & 0xF8) << 8) | ((test[1, 1] & 0xFC) << 3) | test[1, 2]) >> 3
    if _pack565_trunc(test[0]) < right:
        best[0, :] = test[0]
        best[1, :] = test[1]
    else:
        best[0, :] = test[1]
        best[1, :] = test[0]


@njit(cache=True)
def _store_encoded_block(out, o, src, nx, ny, best, fmt, have_alpha):
    """storedxtencodedblock: the 8 colour bytes at out[o:o + 8]."""
    for k in range(2):
        best[k, 0] &= 0xF8
        best[k, 1] &= 0xFC
        best[k, 2] &= 0xF8
    color0 = (best[0, 0] << 8) | (best[0, 1] << 3) | (best[0, 2] >> 3)
    color1 = (best[1, 0] << 8) | (best[1, 1] << 3) | (best[1, 2] >> 3)
    b0, b1 = best[0].copy(), best[1].copy()
    if color0 < color1:
        color0, color1 = color1, color0
        b0, b1 = b1, b0
    cv = _four_colours(b0, b1)
    err = 0
    bits = 0
    for j in range(ny):
        for i in range(nx):
            enc, best_err = _nearest(src, j, i, cv, 4)
            err += best_err
            bits |= enc << (2 * (j * 4 + i))
    err2 = 0xFFFFFFFF
    bits2 = 0
    if fmt == DXT1_RGB or fmt == DXT1_RGBA:
        for i in range(3):
            cv[2, i] = (b0[i] + b1[i]) // 2
            cv[3, i] = 0
        err2 = 0
        for j in range(ny):
            for i in range(nx):
                if fmt == DXT1_RGBA and src[j, i, 3] <= _ALPHACUT:
                    enc, best_err = 3, 0
                else:
                    enc, best_err = _nearest(src, j, i, cv, 3)
                    enc = enc if enc > 1 else enc ^ 1      # (the colours are exchanged)
                err2 += best_err
                bits2 |= enc << (2 * (j * 4 + i))
    if err > err2 or have_alpha:
        first, second, code = color1, color0, bits2
    else:
        first, second, code = color0, color1, bits
    out[o] = first & 0xFF
    out[o + 1] = first >> 8
    out[o + 2] = second & 0xFF
    out[o + 3] = second >> 8
    for k in range(4):
        out[o + 4 + k] = (code >> (8 * k)) & 0xFF


@njit(cache=True)
def _weighted(src, j, i):
    return src[j, i, 0] * src[j, i, 0] * _RW + src[j, i, 1] * src[j, i, 1] * _GW + src[j, i, 2] * src[j, i, 2] * _BW


@njit(cache=True)
def _colour_block(out, o, src, nx, ny, fmt):
    """encodedxtcolorblockfaster."""
    best = np.empty((2, 3), np.int64)
    low = high = _weighted(src, 0, 0)
    lj, li, hj, hi = 0, 0, 0, 0
    have_alpha = False
    for j in range(ny):
        for i in range(nx):
            if fmt != DXT1_RGBA or src[j, i, 3] > _ALPHACUT:
                t = _weighted(src, j, i)
                if t > high:
                    high, hj, hi = t, j, i
                elif t < low:
                    low, lj, li = t, j, i
            else:
                have_alpha = True
    for c in range(3):
        best[0, c] = src[lj, li, c]
        best[1, c] = src[hj, hi, c]
    _fancy_base_colour_search(src, nx, ny, best)
    _store_encoded_block(out, o, src, nx, ny, best, fmt, have_alpha)


@njit(cache=True)
def _write_alpha_block(out, o, a0, a1, enc):
    out[o] = a0 & 0xFF
    out[o + 1] = a1 & 0xFF
    bits = 0
    for k in range(16):
        bits |= (enc[k] & 7) << (3 * k)
    for k in range(6):
        out[o + 2 + k] = (bits >> (8 * k)) & 0xFF


@njit(cache=True)
def _five_step_codes(src, nx, ny, ch, lo, hi, enc, zero_one_ends):
    """The five-step DXT5 alpha codes between ``lo`` and ``hi`` and their squared error;
    ``zero_one_ends`` (the refined encoding): texels near 0 / 255 take codes 6 / 7 by
    the halfway tests, else (the plain one) exactly 0 / 255 do."""
    cut = np.empty(5, np.int64)
    for a in range(5):
        cut[a] = ((lo * (10 - (2 * a + 1)) + hi * (2 * a + 1)) // 10) & 0xFF
    err = 0
    for j in range(ny):
        for i in range(nx):
            v = src[j, i, ch]
            if zero_one_ends and v <= _cdiv(lo, 2):
                code, dist = 6, v
            elif zero_one_ends and v > _cdiv(255 + hi, 2):
                code, dist = 7, 255 - v
            elif not zero_one_ends and v == 0:
                code, dist = 6, 0
            elif not zero_one_ends and v == 255:
                code, dist = 7, 0
            elif v <= cut[0]:
                code, dist = 0, v - lo
            elif v <= cut[1]:
                code, dist = 2, v - _cdiv(lo * 4 + hi * 1, 5)
            elif v <= cut[2]:
                code, dist = 3, v - _cdiv(lo * 3 + hi * 2, 5)
            elif v <= cut[3]:
                code, dist = 4, v - _cdiv(lo * 2 + hi * 3, 5)
            elif v <= cut[4]:
                code, dist = 5, v - _cdiv(lo * 1 + hi * 4, 5)
            else:
                code, dist = 1, v - hi
            enc[4 * j + i] = code
            dist = ((dist + 32768) & 0xFFFF) - 32768       # (GLshort)
            err += dist * dist
    return err


@njit(cache=True)
def _channel_block(out, o, src, nx, ny, ch, rgtc):
    """encodedxt5alpha (DXT5's alpha, ``ch`` 3) or texcompress_rgtc_tmp.h
    encode_rgtc_ubyte (``rgtc``: LATC's luminance and alpha, the same but for one more
    shortcut, a block of a single value other than 0 and 255): the 8 bytes of channel
    ``ch`` at out[o:o + 8]."""
    base0, base1 = 0xFF, 0
    absmin = absmax = False
    for j in range(ny):
        for i in range(nx):
            v = src[j, i, ch]
            if v == 0:
                absmin = True
            elif v == 255:
                absmax = True
            else:
                base1 = max(base1, v)
                base0 = min(base0, v)
    if (base0 > base1 and not (absmin and absmax)) or (rgtc and base0 == base1 and not absmin and not absmax):
        # only 0s or only 255s: byte 1 is left as it was
        out[o] = src[0, 0, ch]
        for k in range(2, 8):
            out[o + k] = 0
        return
    use0 = 0 if absmin else base0
    use1 = 255 if absmax else base1
    cut = np.empty(7, np.int64)
    for a in range(7):
        cut[a] = ((use0 * (2 * a + 1) + use1 * (14 - (2 * a + 1))) // 14) & 0xFF
    enc1 = np.zeros(16, np.int64)
    enc2 = np.zeros(16, np.int64)
    enc3 = np.zeros(16, np.int64)
    err1 = 0
    for j in range(ny):
        for i in range(nx):
            v = src[j, i, ch]
            code, step = 1, 0          # step: sevenths of use1 (7 = use1, 0 = use0)
            for a in range(7):
                if v > cut[a]:
                    code, step = (0, 7) if a == 0 else (a + 1, 7 - a)
                    break
            dist = v - (use1 * step + use0 * (7 - step)) // 7
            enc1[4 * j + i] = code
            err1 += dist * dist
    err2 = err3 = 0xFFFFFFFF
    t0 = t1 = 0
    if err1 >= 32:
        err2 = _five_step_codes(src, nx, ny, ch, base0, base1, enc2, False)
        if err2 > 96 and err1 > 96:
            t0, t1 = 0xFF, 0
            spread = (base1 - base0) // 28
            for j in range(ny):
                for i in range(nx):
                    v = src[j, i, ch]
                    if v > t1 and v < 255 - spread:
                        t1 = v
                    if v < t0 and v > spread:
                        t0 = v
            if t1 <= t0:
                t0, t1 = 1, 254
            cut5 = np.empty(5, np.int64)
            for a in range(5):
                cut5[a] = ((t0 * (10 - (2 * a + 1)) + t1 * (2 * a + 1)) // 10) & 0xFF
            lin1 = lin2 = 0
            n_low = n_high = 0
            for j in range(ny):
                for i in range(nx):
                    v = src[j, i, ch]
                    if v <= t0 // 2 or v > (255 + t1) // 2:
                        continue
                    if v <= cut5[0]:
                        lin1 += v - t0
                        n_low += 1
                    elif v <= cut5[4]:
                        k = 1 if v <= cut5[1] else (2 if v <= cut5[2] else (3 if v <= cut5[3] else 4))
                        d = v - (t0 * (5 - k) + t1 * k) // 5
                        lin1 += d
                        lin2 += d
                        n_low += 1
                        n_high += 1
                    else:
                        lin2 += v - t1
                        n_high += 1
            n_low = max(n_low, 1)
            n_high = max(n_high, 1)
            t0 = max(t0 + _cdiv(lin1, n_low), 0)
            t1 = min(t1 + _cdiv(lin2, n_high), 255)
            err3 = _five_step_codes(src, nx, ny, ch, t0, t1, enc3, True)
    if err1 <= err2 and err1 <= err3:
        _write_alpha_block(out, o, use1, use0, enc1)
    elif err2 <= err3:
        _write_alpha_block(out, o, base0, base1, enc2)
    else:
        _write_alpha_block(out, o, t0, t1, enc3)


@njit(cache=True)
def _compress(texels, fmt, out):
    height, width = texels.shape[0], texels.shape[1]
    size = 8 if fmt == DXT1_RGB or fmt == DXT1_RGBA or fmt == LATC1 else 16
    src = np.zeros((4, 4, 4), np.int64)
    o = 0
    for y in range(0, height, 4):
        ny = min(4, height - y)
        for x in range(0, width, 4):
            nx = min(4, width - x)
            for j in range(ny):
                for i in range(nx):
                    for c in range(4):
                        src[j, i, c] = texels[y + j, x + i, c]
            if fmt == DXT3:
                for j in range(4):
                    for i in range(0, 4, 2):
                        a0 = src[j, i, 3] if i < nx and j < ny else 0
                        a1 = src[j, i + 1, 3] if i + 1 < nx and j < ny else 0
                        out[o + 2 * j + i // 2] = (a0 >> 4) | (a1 & 0xF0)
                _colour_block(out, o + 8, src, nx, ny, fmt)
            elif fmt == DXT5:
                _channel_block(out, o, src, nx, ny, 3, False)
                _colour_block(out, o + 8, src, nx, ny, fmt)
            elif fmt == LATC1:
                _channel_block(out, o, src, nx, ny, 0, True)
            elif fmt == LATC2:
                _channel_block(out, o, src, nx, ny, 0, True)
                _channel_block(out, o + 8, src, nx, ny, 3, True)
            else:
                _colour_block(out, o, src, nx, ny, fmt)
            o += size


def compress(texels, fmt, previous=None):
    """The S3TC blocks of the RGBA8 ``texels`` (height, width, 4), rows bottom first, as
    uint8 bytes; ``previous``: the bytes the storage held (what a DXT5 block of only 0 or
    only 255 alpha keeps in its byte 1), zeros when None."""
    h, w = texels.shape[:2]
    n = ((w + 3) // 4) * ((h + 3) // 4) * (8 if fmt in (DXT1_RGB, DXT1_RGBA, LATC1) else 16)
    out = np.zeros(n, np.uint8) if previous is None else previous.copy()
    if n:
        _compress(np.ascontiguousarray(texels, np.uint8), fmt, out)
    return out
