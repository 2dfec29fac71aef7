"""Compressed textures (GL 1.3 3.8.3, ARB_texture_compression): glCompressedTexImage1D/2D,
glCompressedTexSubImage1D/2D, glGetCompressedTexImage with PyOpenGL's signatures (the
image size is the data's byte count: ``glCompressedTexImage2D(target, level,
internalformat, width, height, border, data)``; ``glGetCompressedTexImage(target, level,
img=None)`` writes ``img`` and returns None, as PyOpenGL 3.1 does), and the compressed
internal formats of glTexImage2D / glTexSubImage2D / glCopyTexImage2D /
glCopyTexSubImage2D (so gluBuild2DMipmaps, GL_GENERATE_MIPMAP and glGenerateMipmap too).

Every level keeps the RGBA8 texels the pipeline samples (``CompressedImage.texels``) and
the bytes (``compressed``: as given, or as Mesa encodes them).

glCompressedTexImage2D takes what Mesa 22.3's llvmpipe takes and decodes it as llvmpipe
samples it: S3TC DXT1 RGB / RGBA, DXT3, DXT5 (lp_bld_format_s3tc.c's lerps, below), LATC1 /
LATC2 (RGTC channels decoded as DXT5's alpha), FXT1 RGB / RGBA (pipeline/fxt1_decode.py,
sampled on llvmpipe's float path) and ETC2 / EAC RGB8, RGB8 punchthrough alpha, RGBA8,
R11, RG11, signed R11 / RG11, which Mesa decodes at upload (pipeline/etc_decode.py;
R11 / RG11 are 16-bit channels there, 8-bit texels here: filtered within 1 LSB; a signed
channel's negative values are 0 here, where Mesa filters them into the positive ones).
GL_COMPRESSED_TEXTURE_FORMATS lists Mesa's twelve (FXT1 x2, DXT1 RGB, DXT3, DXT5, the
seven non-sRGB ETC2 / EAC) in its order.

glTexImage2D with a compressed internal format (texcompress_s3tc.c, texcompress_rgtc.c):
the texels encoded by Mesa's libtxc_dxtn encoder (pipeline/s3tc_encode.py, bit-exact but
for the codes of texels outside the image, which Mesa leaves undefined), then decoded;
the generic formats as Mesa chooses (st_format.c, measured with GL_TEXTURE_COMPRESSED and
GL_TEXTURE_INTERNAL_FORMAT): GL_COMPRESSED_RGB -> DXT1 RGB, _RGBA -> DXT5, _LUMINANCE ->
LATC1, _LUMINANCE_ALPHA -> LATC2, _ALPHA and _INTENSITY uncompressed (the query reads
the base format).  Sub-images and copies encode the blocks they cover alone (a DXT5 / LATC
block of one value keeps its byte 1 as it was); GL_GENERATE_MIPMAP of a compressed level
is mipmap.c's software path (``CompressedImage.halve``).

Measured on libosmesa6: no 1D target takes a specific compressed format (GL_INVALID_ENUM;
glTexImage1D of a generic one stores its base format); a border is GL_INVALID_OPERATION for
a specific format, stripped for a generic one; a wrong image size GL_INVALID_VALUE; a
sub-image off the block grid (but at the right / top edge), of another format than the
level's, or into an uncompressed or missing level, GL_INVALID_OPERATION; glTexImage2D of
ETC2 / EAC GL_INVALID_OPERATION; glGetCompressedTexImage of a missing level
GL_INVALID_VALUE, of an uncompressed one GL_INVALID_OPERATION.

glGetTexImage of a compressed level reads the texels as sampled, but where Mesa decodes
in software (``CompressedImage.readback``): LATC2 always, and a level outside the object's
storage (texture.py _store_level, as st_AllocTextureImageBuffer places levels: level 0
of gluBuild2DMipmaps' levels until a draw, measured).

Not implemented (a known gap): the sRGB formats (S3TC sRGB, SRGB8 ETC2, GL_COMPRESSED_SRGB*:
sRGB decoding at sampling; GL_INVALID_ENUM / GL_INVALID_VALUE here), RGTC (GL_RED / GL_RG
textures), glTexImage2D of FXT1 (Mesa's FXT1 encoder; GL_INVALID_VALUE here) and
glTexSubImage2D into an FXT1 / ETC2 level (texels replaced, bytes kept), compressed 3D
images, the storage model for cube map faces (their readback is always as sampled).
"""
import numpy as np

from .. import constants as C
from ._common import ctx, gl_error
from . import proxy as _proxy
from . import texture as _tx
from ..pipeline import etc_decode as ETC
from ..pipeline import fxt1_decode as FXT1
from ..pipeline import s3tc_encode as S3TC_ENCODE

DXT1_RGB, DXT1_RGBA, DXT3, DXT5 = 0x83F0, 0x83F1, 0x83F2, 0x83F3
LATC1, LATC2 = 0x8C70, 0x8C72      # EXT_texture_compression_latc (GL_COMPRESSED_LUMINANCE_(ALPHA_)LATC*)
# format -> (bytes per 4x4 block, base format)
BLOCKS = {DXT1_RGB: (8, C.GL_RGB), DXT1_RGBA: (8, C.GL_RGBA), DXT3: (16, C.GL_RGBA), DXT5: (16, C.GL_RGBA),
          LATC1: (8, C.GL_LUMINANCE), LATC2: (16, C.GL_LUMINANCE_ALPHA)}
# ETC2 / EAC (GL 4.3, ARB_ES3_compatibility): decoded at upload (pipeline/etc_decode.py);
# R11 / RG11 kept as RGB texels (R, 0, 0) / (R, G, 0) of the 16-bit channels rounded to 8 bits
BLOCKS.update({ETC.RGB8_ETC2: (8, C.GL_RGB), ETC.RGB8_PUNCHTHROUGH: (8, C.GL_RGBA), ETC.RGBA8_ETC2_EAC: (16, C.GL_RGBA),
               ETC.R11_EAC: (8, C.GL_RGB), ETC.RG11_EAC: (16, C.GL_RGB), ETC.SIGNED_R11_EAC: (8, C.GL_RGB),
               ETC.SIGNED_RG11_EAC: (16, C.GL_RGB)})
# FXT1 (3DFX_texture_compression_FXT1): 8x4 blocks of 16 bytes (pipeline/fxt1_decode.py)
BLOCKS.update({FXT1.FXT1_RGB: (16, C.GL_RGB), FXT1.FXT1_RGBA: (16, C.GL_RGBA)})
# the formats Mesa's texstore encodes (glTexImage2D of them): pipeline/s3tc_encode.py
ENCODED = (DXT1_RGB, DXT1_RGBA, DXT3, DXT5, LATC1, LATC2)
# what glGetIntegerv(GL_COMPRESSED_TEXTURE_FORMATS) lists: Mesa's twelve, in its order
# (measured; not DXT1 RGBA, LATC, nor the sRGB ones)
LISTED = (FXT1.FXT1_RGB, FXT1.FXT1_RGBA, DXT1_RGB, DXT3, DXT5, ETC.RGB8_ETC2, ETC.RGBA8_ETC2_EAC, ETC.R11_EAC,
          ETC.RG11_EAC, ETC.SIGNED_R11_EAC, ETC.SIGNED_RG11_EAC, ETC.RGB8_PUNCHTHROUGH)


class CompressedImage(_tx.TextureImage):
    """A compressed level: the decoded texels and the bytes (as given, or Mesa's encoding)."""
    __slots__ = ("compressed",)

    def __init__(self, texels, internal_format, base_format, compressed):
        super().__init__(texels, internal_format, base_format)
        self.compressed = compressed

    @property
    def float_sampling(self):
        """llvmpipe samples FXT1 and the R16 / R16G16 R11 / RG11 decode to on its float
        path (lp_bld_sample_soa.c: no AoS for a format util_format_fits_8unorm refuses;
        measured: FXT1's linear filtering exact so, R11 / RG11 within 1 LSB of the
        16-bit values' filter)."""
        return self.internal_format in (FXT1.FXT1_RGB, FXT1.FXT1_RGBA, ETC.R11_EAC, ETC.RG11_EAC)

    def block_error(self, x, y, width, height):
        """True when a sub-image rectangle is not whole blocks (but at the right and top
        edges): GL_INVALID_OPERATION (teximage.c error_check_subtexture_block_alignment)."""
        bw = _block_width(self.internal_format)
        return bool(x % bw or y % 4 or (width % bw and x + width != self.width)
                    or (height % 4 and y + height != self.height))

    @property
    def readback(self):
        """What glGetTexImage reads: the texels as sampled (st_GetTexSubImage's blit
        through llvmpipe), but where Mesa decodes in software (u_format_s3tc /
        u_format_rgtc fetches: the thirds (2 c0 + c1) / 3, the DXT1 average truncated,
        the alpha and RGTC steps with truncating divisions): LATC2 always, the other
        encoded formats for a level outside the object's storage (texture.py
        _store_level: e.g. level 0 of gluBuild2DMipmaps' levels, until a draw)."""
        fmt = self.internal_format
        if fmt != LATC2 and (self.in_storage or fmt not in ENCODED):
            return self.texels
        return _tx._base_texels(decode(fmt, self.compressed, self.width, self.height, _rgtc_channel, software=True),
                                self.base_format)

    @staticmethod
    def halve(texels, width, height):
        """The next level of a compressed texture's GL_GENERATE_MIPMAP / glGenerateMipmap
        (mipmap.c generate_mipmap_compressed -> _mesa_generate_mipmap_level, do_row of
        unsigned bytes): the truncated mean of 2x2 texels, (a + b + c + d) / 4, a side
        that stays 1 pairing each texel with itself, an odd side's last texel left out
        (measured: the bytes of every level of 8x8 DXT1 / DXT5 chains equal)."""
        t = texels.astype(np.int32)
        cols = (np.arange(width) * 2, np.arange(width) * 2 + 1) if t.shape[1] > width else (np.arange(width),) * 2
        rows = (np.arange(height) * 2, np.arange(height) * 2 + 1) if t.shape[0] > height else (np.arange(height),) * 2
        total = sum(t[r][:, c] for r in rows for c in cols)
        return (total // 4).astype(np.uint8)

    def write(self, x, y, texels):
        """glTexSubImage2D / glCopyTexSubImage2D: the RGBA8 ``texels`` (of the base format)
        encoded alone as the blocks they cover (texstore of the sub-image, the blocks'
        bytes as they were for what the encoder leaves alone), then decoded again.  A
        rectangle off the block grid (only a copy clipped by the window makes one) is
        encoded as from the corner of the block it starts in, as Mesa's texstore
        addresses it (measured: glCopyTexImage2D from (-2, -1))."""
        h, w = texels.shape[:2]
        fmt = self.internal_format
        if fmt not in ENCODED:
            # (FXT1 and ETC2 have no encoder here: the texels as given, the bytes kept -- a gap)
            self.texels = self.texels.copy()
            self.texels[y:y + h, x:x + w] = texels
            return
        _replace_blocks(self, fmt, x, y, w, h, lambda previous: S3TC_ENCODE.compress(texels, fmt, previous))
        self.texels = _tx._base_texels(decode(fmt, self.compressed, self.width, self.height), self.base_format)


class _Encoded:
    """glTexImage2D of a compressed internal format (texcompress_s3tc.c): the texels
    encoded as Mesa encodes them (pipeline/s3tc_encode.py), kept decoded as llvmpipe
    samples them; ``stored``: the format Mesa chooses (GL_TEXTURE_INTERNAL_FORMAT)."""

    compressed = True

    def __init__(self, stored):
        self.stored, self.base = stored, BLOCKS[stored][1]

    def image(self, texels):
        h, w = texels.shape[:2]
        raw = S3TC_ENCODE.compress(texels, self.stored)
        return CompressedImage(_tx._base_texels(decode(self.stored, raw, w, h), self.base), self.stored,
                               self.base, raw)


class _Uncompressed:
    """A generic compressed format Mesa stores uncompressed (st_format.c finds no
    compressed format for it): GL_TEXTURE_COMPRESSED 0, GL_TEXTURE_INTERNAL_FORMAT the
    base format (texparam.c: the generic format's base when the storage is not compressed)."""

    compressed = False

    def __init__(self, base):
        self.base = self.stored = base

    def image(self, texels):
        return _tx.TextureImage(texels, self.base, self.base)


def image_size(fmt, width, height):
    bw = _block_width(fmt)
    return ((width + bw - 1) // bw) * ((height + 3) // 4) * BLOCKS[fmt][0]


def _block_width(fmt):
    return 8 if fmt in (FXT1.FXT1_RGB, FXT1.FXT1_RGBA) else 4


def _as_bytes(data):
    if isinstance(data, (bytes, bytearray)):
        return np.frombuffer(bytes(data), np.uint8)
    a = np.ascontiguousarray(np.asarray(data))
    return a.reshape(-1).view(np.uint8)


# --------------------------------------------------------------------------- decoding
def _expand565(c):
    """(n,) uint16 colours -> (n, 3) int64 8-bit channels (the high bits repeated)."""
    c = c.astype(np.int64)
    r, g, b = (c >> 11) & 31, (c >> 5) & 63, c & 31
    return np.stack([(r << 3) | (r >> 2), (g << 2) | (g >> 4), (b << 3) | (b >> 2)], axis=-1)


def _lerp_thirds(v0, v1):
    """llvmpipe's two in-between colours of 8-bit channels (lp_bld_format_s3tc.c lp_build_lerp23,
    measured exact against glGetTexImage): the 16-bit product 85 (v1 - v0), as unsigned,
    shifted right by 8 for the third and by 7 (kept to 8 bits) for the two thirds, added to
    v0 modulo 256 -- not (2 v0 + v1) / 3, which differs by 1 in a fifth of the texels."""
    product = (85 * (v1 - v0)) & 0xFFFF
    return (v0 + (product >> 8)) & 0xFF, (v0 + ((product >> 7) & 0xFF)) & 0xFF


def _color_blocks(blocks, four_colour_always, transparent_black, software=False):
    """(n, 8) colour blocks -> (n, 16, 4) RGBA texels, texel k = row k // 4, column k % 4:
    the 5/6-bit endpoints widened by repeating their top bits; codes 2 and 3 the thirds
    between them, or (DXT1 with c0 <= c1) their average rounded up (pavgb) and black,
    transparent for DXT1 RGBA."""
    c0 = blocks[:, 0].astype(np.int64) | (blocks[:, 1].astype(np.int64) << 8)
    c1 = blocks[:, 2].astype(np.int64) | (blocks[:, 3].astype(np.int64) << 8)
    bits = (blocks[:, 4].astype(np.int64) | (blocks[:, 5].astype(np.int64) << 8)
            | (blocks[:, 6].astype(np.int64) << 16) | (blocks[:, 7].astype(np.int64) << 24))
    e0, e1 = _expand565(c0), _expand565(c1)
    four = (c0 > c1) | four_colour_always
    if software:        # (texcompress_s3tc_tmp.h dxt135_decode_imageblock)
        one_third, two_thirds, average = (2 * e0 + e1) // 3, (e0 + 2 * e1) // 3, (e0 + e1) >> 1
    else:
        (one_third, two_thirds), average = _lerp_thirds(e0, e1), (e0 + e1 + 1) >> 1
    third = np.where(four[:, None], one_third, average)
    last = np.where(four[:, None], two_thirds, 0)
    palette = np.stack([e0, e1, third, last], axis=1)                      # (n, 4, 3)
    alpha = np.full((len(blocks), 4), 255, np.int64)
    if transparent_black:
        alpha[:, 3] = np.where(four, 255, 0)
    codes = (bits[:, None] >> (2 * np.arange(16))) & 3                     # (n, 16)
    rows = np.arange(len(blocks))[:, None]
    return np.concatenate([palette[rows, codes], alpha[rows, codes][..., None]], axis=-1)


def _dxt3_alpha(blocks):
    a = blocks[:, :8].astype(np.int64)
    nibbles = np.stack([a & 15, a >> 4], axis=-1).reshape(len(blocks), 16)
    return nibbles * 17


def _dxt5_alpha(blocks):
    """DXT5's alpha (lp_bld_format_s3tc.c lp_build_lerpdxta, measured exact): codes 0 and 1
    the endpoints; the others a0 + ((a1 - a0) w) / 256 modulo 256, the 16-bit product as
    unsigned, w = 2331 (code - 1) / 64 when a0 > a1 (1/7 steps), else 3264 (code - 1) / 64
    (1/5 steps) with codes 6 and 7 giving 0 and 255."""
    a0, a1 = blocks[:, 0].astype(np.int64)[:, None], blocks[:, 1].astype(np.int64)[:, None]
    bits = np.zeros(len(blocks), np.int64)
    for k in range(6):
        bits |= blocks[:, 2 + k].astype(np.int64) << (8 * k)
    codes = (bits[:, None] >> (3 * np.arange(16))) & 7                     # (n, 16)
    sevenths = a0 > a1
    weight = (np.where(sevenths, 2331, 3264) * (codes - 1)) >> 6
    alpha = (a0 + ((((a1 - a0) * weight) & 0xFFFF) >> 8)) & 0xFF
    alpha = np.where(codes == 0, a0, np.where(codes == 1, a1, alpha))
    alpha = np.where(~sevenths & (codes == 6), 0, alpha)
    return np.where(~sevenths & (codes == 7), 255, alpha)


def _rgtc_channel(blocks):
    """(n, 8) RGTC / LATC channel blocks -> (n, 16) 8-bit values as llvmpipe fetches them
    (texcompress_rgtc_tmp.h fetch_texel_rgtc: codes 0 / 1 the ends, the others
    (a0 (8 - code) + a1 (code - 1)) / 7 when a0 > a1, else (a0 (6 - code) + a1 (code - 1)) / 5
    with codes 6 / 7 giving 0 / 255, divisions truncated)."""
    a0, a1 = blocks[:, 0].astype(np.int64)[:, None], blocks[:, 1].astype(np.int64)[:, None]
    bits = np.zeros(len(blocks), np.int64)
    for k in range(6):
        bits |= blocks[:, 2 + k].astype(np.int64) << (8 * k)
    codes = (bits[:, None] >> (3 * np.arange(16))) & 7
    sevenths = (a0 * (8 - codes) + a1 * (codes - 1)) // 7
    fifths = np.where(codes == 6, 0, np.where(codes == 7, 255, (a0 * (6 - codes) + a1 * (codes - 1)) // 5))
    v = np.where(a0 > a1, sevenths, fifths)
    return np.where(codes == 0, a0, np.where(codes == 1, a1, v))


def decode(fmt, data, width, height, channel=None, software=False):
    """The (height, width, 4) uint8 texels of S3TC ``data`` (rows bottom first, as GL
    stores an image: the first block row is the image's first row)."""
    size, _ = BLOCKS[fmt]
    if fmt in (ETC.R11_EAC, ETC.RG11_EAC, ETC.SIGNED_R11_EAC, ETC.SIGNED_RG11_EAC):
        rg = ETC.decode(fmt, data, width, height).astype(np.int64)
        # (the 16-bit channels as 8-bit texels, a signed one's negative values 0, as the
        # fixed-function colour clamps them: a gap for filtering and GL_ADD)
        if fmt in (ETC.SIGNED_R11_EAC, ETC.SIGNED_RG11_EAC):
            rg8 = (np.maximum(rg, 0) * 255 + 16383) // 32767
        else:
            rg8 = (rg * 255 + 32767) // 65535
        return np.concatenate([rg8, np.zeros((height, width, 1), np.int64),
                               np.full((height, width, 1), 255, np.int64)], axis=-1).astype(np.uint8)
    if fmt in (ETC.RGB8_ETC2, ETC.RGB8_PUNCHTHROUGH, ETC.RGBA8_ETC2_EAC):
        return ETC.decode(fmt, data, width, height)
    if fmt in (FXT1.FXT1_RGB, FXT1.FXT1_RGBA):
        return FXT1.decode(fmt, data, width, height)
    bw, bh = (width + 3) // 4, (height + 3) // 4
    blocks = data[:bw * bh * size].reshape(bw * bh, size)
    if fmt in (LATC1, LATC2):
        # (llvmpipe decodes an RGTC channel as DXT5's alpha: lp_bld_format_s3tc.c)
        channel = channel or _dxt5_alpha
        lum = channel(blocks[:, :8])
        alpha = channel(blocks[:, 8:]) if fmt == LATC2 else np.full_like(lum, 255)
        rgba = np.stack([lum, lum, lum, alpha], axis=-1)
    elif fmt in (DXT1_RGB, DXT1_RGBA):
        rgba = _color_blocks(blocks, False, fmt == DXT1_RGBA, software)
    else:
        rgba = _color_blocks(blocks[:, 8:], True, False, software)
        rgba[..., 3] = _dxt3_alpha(blocks) if fmt == DXT3 else (channel or _dxt5_alpha)(blocks)
    full = rgba.reshape(bh, bw, 4, 4, 4).transpose(0, 2, 1, 3, 4).reshape(bh * 4, bw * 4, 4)
    return np.ascontiguousarray(full[:height, :width]).astype(np.uint8)


# --------------------------------------------------------------------------- commands
def _image_checks(c, func, args, target, level, fmt, width, height, border, data, sub=False):
    """The checks of teximage.c as measured; the bytes, or None after an error."""
    if not _tx._command(c, func, args):
        return None
    if target != C.GL_TEXTURE_2D and target not in _tx.FACES and (sub or target != C.GL_PROXY_TEXTURE_2D):
        return gl_error(c, C.GL_INVALID_ENUM, func, args)
    if fmt not in BLOCKS:
        return gl_error(c, C.GL_INVALID_OPERATION if sub else C.GL_INVALID_ENUM, func, args)
    if not _tx._level_ok(level) or width < 0 or height < 0 or max(width, height) > _tx.MAX_TEXTURE_SIZE >> level:
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    if border != 0:
        return gl_error(c, C.GL_INVALID_OPERATION, func, args)
    raw = _as_bytes(data)
    if raw.size != image_size(fmt, width, height):
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    return raw


def glCompressedTexImage2D(target, level, internalformat, width, height, border, data):
    c = ctx()
    args = (target, level, internalformat, width, height, border)
    raw = _image_checks(c, glCompressedTexImage2D, args, target, level, internalformat, width, height,
                        border, data)
    if raw is None:
        return
    if target == C.GL_PROXY_TEXTURE_2D:         # (no storage: api/proxy.py)
        return _proxy.tex_image(c, target, level, internalformat, BLOCKS[internalformat][1], width, height, 0,
                                _tx.MAX_TEXTURE_SIZE)
    if target in _tx.FACES and width != height:
        return gl_error(c, C.GL_INVALID_VALUE, glCompressedTexImage2D, args)
    texels = _tx._base_texels(decode(internalformat, raw, int(width), int(height)), BLOCKS[internalformat][1])
    obj = _tx.state(c).bound(target)
    _tx._store_level(obj, target, level, CompressedImage(texels, internalformat, BLOCKS[internalformat][1],
                                                         raw.copy()))
    _tx._check_gen_mipmap(obj, level, target)
    _tx._changed(c)


def glCompressedTexSubImage2D(target, level, xoffset, yoffset, width, height, format, data):
    c = ctx()
    args = (target, level, xoffset, yoffset, width, height, format)
    raw = _image_checks(c, glCompressedTexSubImage2D, args, target, level, format, width, height, 0, data,
                        sub=True)
    if raw is None:
        return
    img = _tx.state(c).bound(target).face_images(target).get(int(level))
    if img is None or not isinstance(img, CompressedImage) or img.internal_format != format:
        return gl_error(c, C.GL_INVALID_OPERATION, glCompressedTexSubImage2D, args)
    if xoffset < 0 or yoffset < 0 or xoffset + width > img.width or yoffset + height > img.height:
        return gl_error(c, C.GL_INVALID_VALUE, glCompressedTexSubImage2D, args)
    # (GL 1.3 3.8.3 / S3TC: the region is whole blocks, but for the image's right and top edges)
    if img.block_error(xoffset, yoffset, width, height):
        return gl_error(c, C.GL_INVALID_OPERATION, glCompressedTexSubImage2D, args)
    img.texels = img.texels.copy()
    img.texels[yoffset:yoffset + height, xoffset:xoffset + width] = _tx._base_texels(
        decode(format, raw, int(width), int(height)), img.base_format)
    _replace_blocks(img, format, xoffset, yoffset, width, height, lambda previous: raw)
    _tx._changed(c)


def _replace_blocks(img, fmt, xoffset, yoffset, width, height, new_blocks):
    """The blocks of a width x height rectangle from the block holding (xoffset, yoffset)
    replaced by ``new_blocks(their bytes as they were)`` (those inside the image)."""
    size, bw = BLOCKS[fmt][0], _block_width(fmt)
    grid = img.compressed.reshape(-1, (img.width + bw - 1) // bw, size)
    n_rows, n_cols = (height + 3) // 4, (width + bw - 1) // bw
    old = np.zeros((n_rows, n_cols, size), np.uint8)
    rows = slice(yoffset // 4, min(yoffset // 4 + n_rows, grid.shape[0]))
    cols = slice(xoffset // bw, min(xoffset // bw + n_cols, grid.shape[1]))
    inside = (rows.stop - rows.start, cols.stop - cols.start)
    old[:inside[0], :inside[1]] = grid[rows, cols]
    grid[rows, cols] = new_blocks(old.reshape(-1)).reshape(old.shape)[:inside[0], :inside[1]]


def _no_1d(name):
    def command(*args):
        c = ctx()
        if _tx._command(c, command, args):
            gl_error(c, C.GL_INVALID_ENUM, command, args)
    command.__name__ = command.__qualname__ = name
    command.__doc__ = "No 1D texture takes a compressed format on Mesa 22.3: GL_INVALID_ENUM (measured)."
    return command


glCompressedTexImage1D = _no_1d("glCompressedTexImage1D")
glCompressedTexSubImage1D = _no_1d("glCompressedTexSubImage1D")


def glGetCompressedTexImage(target, level, img=None):
    c = ctx()
    args = (target, level)
    if not _tx.outside_begin_end(c, glGetCompressedTexImage, args, changes_state=False):
        return None
    if target not in _tx._LEVEL_TARGETS or target == C.GL_TEXTURE_1D:
        return gl_error(c, C.GL_INVALID_ENUM, glGetCompressedTexImage, args)
    image = _tx.state(c).bound(target).face_images(target).get(int(level)) if _tx._level_ok(level) else None
    if image is None:
        return gl_error(c, C.GL_INVALID_VALUE, glGetCompressedTexImage, args)
    if not isinstance(image, CompressedImage):
        return gl_error(c, C.GL_INVALID_OPERATION, glGetCompressedTexImage, args)
    if img is not None:
        out = np.asarray(img).reshape(-1).view(np.uint8)
        out[:image.compressed.size] = image.compressed[:out.size]
    return None          # (PyOpenGL 3.1 returns what the C function returns: nothing)


# glTexImage2D / glCopyTexImage2D internal formats (measured on libosmesa6 22.3, with
# GL_TEXTURE_COMPRESSED and GL_TEXTURE_INTERNAL_FORMAT): the S3TC ones encoded; the generic
# GL_COMPRESSED_RGB as DXT1 RGB and GL_COMPRESSED_RGBA as DXT5 (st_format.c's table);
# GL_COMPRESSED_ALPHA and GL_COMPRESSED_INTENSITY uncompressed
_tx.COMPRESSORS.update({f: _Encoded(f) for f in ENCODED})
_tx.COMPRESSORS.update({C.GL_COMPRESSED_RGB: _Encoded(DXT1_RGB), C.GL_COMPRESSED_RGBA: _Encoded(DXT5),
                        C.GL_COMPRESSED_LUMINANCE: _Encoded(LATC1), C.GL_COMPRESSED_LUMINANCE_ALPHA: _Encoded(LATC2),
                        C.GL_COMPRESSED_ALPHA: _Uncompressed(C.GL_ALPHA),
                        C.GL_COMPRESSED_INTENSITY: _Uncompressed(C.GL_INTENSITY)})

_query_getters = {
    C.GL_NUM_COMPRESSED_TEXTURE_FORMATS: lambda c: [len(LISTED)],
    C.GL_COMPRESSED_TEXTURE_FORMATS: lambda c: list(LISTED),
}
_tx._query._GETTERS.update(_query_getters)

__all__ = ["glCompressedTexImage1D", "glCompressedTexImage2D", "glCompressedTexSubImage1D",
           "glCompressedTexSubImage2D", "glGetCompressedTexImage"]
