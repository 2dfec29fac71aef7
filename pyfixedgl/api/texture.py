"""1D, 2D, 3D and cube map texturing (GL 1.5 spec 3.8): texture objects, images, copies from the
framebuffer, parameters, the environment.

Validation and defaults as Mesa's ``src/mesa/main/texobj.c``, ``teximage.c``,
``texparam.c`` and ``texenv.c``.  What the pipeline reads is a ``TextureStage``
(``stage()``): the images of the texture used as RGBA8 texels (the base
format's swizzle applied: ALPHA (0,0,0,A), LUMINANCE (L,L,L,1), LUMINANCE_ALPHA
(L,L,L,A), INTENSITY (I,I,I,I), RGB (R,G,B,1)), the filter and wrap codes and the
texture environment as combine codes (``pipeline/texture.py``).  It is built again only
after a texture command or a change of an enable, and it is None when texturing is
off or no enabled target has a complete texture: Mesa's fixed-function path then treats
the unit as disabled (texstate.c update_ff_texture_state).  The texture used is the
bound object of the first *enabled target with a complete texture* of GL_TEXTURE_2D,
GL_TEXTURE_1D (GL 1.5 3.8.15 orders them; Mesa falls back to the 1D texture when the
enabled 2D one is incomplete).

A 1D texture is an image of height 1 (glGetTexLevelParameter GL_TEXTURE_HEIGHT is 1, as
on Mesa), sampled by the 2D samplers and kernels at t = 0 (draw.py interpolates t as 0;
the wrap mode of t is REPEAT: a height-1 image has one row, and t's GL_CLAMP must not
send the texture to the float path).  llvmpipe samples a 1D texture with dims = 1: the
one lerp of the s weights, which the 2D filters give exactly when both rows are the
same row, and a level of detail without no_rho_opt (lp_bld_sample.c lp_build_rho:
rho = max(|ds/dx|, |ds/dy|) * width; lp_build_lod_selector: lp_build_ilog2(rho), the
exponent of rho * sqrt(2), or rho * rho for the other paths).  With t constant that is
the 2D level of detail: max(dsdx^2, dsdy^2) is rho * rho, and the exponent of
fl32(rho * sqrt(2)) equals (exponent(fl32(rho^2)) + 1) >> 1 for every float rho in
[0.25, 65536) (checked exhaustively; outside it both clamp to the same level).  So a
1D texture needs no shading kernel of its own, nor any change to one (checked on
libosmesa6 too: a 1D texture and a 2D one of height 1 with the same levels draw the same
pixels under five min/mag filter pairs on a receding quad).

glCopyTexImage1D/2D and glCopyTexSubImage1D/2D read the colour buffer as glReadPixels
does (RGBA8; luminance and intensity take R, checked on libosmesa6), clipped to the
window as _mesa_clip_copytexsubimage clips it: texels whose source lies outside keep
what they held -- zeros for a new image (llvmpipe zeroes new texture memory), the old
texels when glCopyTexImage re-specifies a level of the same size and base format (Mesa
then copies into the existing storage: teximage.c can_avoid_reallocation, and st reuses
a resource of the same format and size).  A border of 1 is Mesa's: the inner rectangle
becomes a border-0 image (teximage.c copyteximage).

Texel values: an unsigned-byte image is stored as given; any other type is converted
to float, clamped and stored as round-half-even(f * 255) (_mesa_float_to_unorm).

Mipmaps: images of any level, completeness with GL_TEXTURE_BASE_LEVEL / MAX_LEVEL as
Mesa decides it (``TextureObject.levels``), GL_TEXTURE_MIN_LOD / MAX_LOD / LOD_BIAS;
the level of detail is llvmpipe's (pipeline/texture.py).  GL_GENERATE_MIPMAP (a new
base level image regenerates the levels) and glGenerateMipmap make the levels as Mesa's
blit does (pipeline/texture.py generate_level).

Cube maps (GL 1.3): an object first bound to GL_TEXTURE_CUBE_MAP has six faces
(``TextureObject.faces``, PIPE_TEX_FACE order = the GL targets POSITIVE_X .. NEGATIVE_Z);
the 2D image, sub-image and copy commands and the level queries take the face targets
(square faces only: GL_INVALID_VALUE otherwise, as teximage.c), the parameter commands
GL_TEXTURE_CUBE_MAP (not a face: GL_INVALID_ENUM).  GL_TEXTURE_CUBE_MAP comes first in
the enable priority (GL 1.5 3.8.15); a cube map is complete when every face is, with
the same levels, and the base images agree in size and format (``cube_levels``).  The
stage stacks the faces of each level; the sampling is pipeline/texture.py's
texenv_cube / texenv_cube_mip.  Levels that GL_GENERATE_MIPMAP / glGenerateMipmap make
for a face are the 2D filter's: Mesa's blit samples them through a cube sampler at
interpolated directions, which can be 1 LSB away.

3D textures (GL 1.2): glTexImage3D / glTexSubImage3D / glCopyTexSubImage3D on
GL_TEXTURE_3D (GL_PROXY_TEXTURE_3D: api/proxy.py), whose levels hold their ``depth``
slices stacked (``TextureImage``), read through GL_UNPACK_IMAGE_HEIGHT and
GL_UNPACK_SKIP_IMAGES (``_unpack_3d``); any size up to GL_MAX_3D_TEXTURE_SIZE (2048 on
llvmpipe) >> level, powers of two or not (GL 2.0, measured); a border of 1 is stripped
from all three sides.  GL_TEXTURE_3D comes after the cube map and before 2D in the
enable priority (GL 1.5 3.8.15); completeness halves the depth with the other sides; the
stage stacks every level's slices and the rasteriser draws it with kernels of its own
(pipeline/texture.py texenv_3d, texenv_3d_mip).  GL_GENERATE_MIPMAP / glGenerateMipmap
make a 3D texture's levels as Mesa's blit does, through a trilinear sampler
(pipeline/texture.py generate_level_3d: checked on libosmesa6, every texel of 8x4x4 and
5x3x7 chains).  glGetTexImage returns PyOpenGL's (width, height, depth[, n]) arrays.

Not implemented (the calls record GL_INVALID_ENUM / GL_INVALID_VALUE as for an unknown
value): internal formats with fewer than 8 bits per channel and depth textures (also
for copies; compressed formats: api/compressed.py), compressed 3D images.
GL_TEXTURE_CUBE_MAP_SEAMLESS (the enable and the per-texture parameter) is state only:
llvmpipe filters cube maps across faces either way.  glGetTexImage of a 3D level packs
through GL_PACK_IMAGE_HEIGHT and GL_PACK_SKIP_IMAGES too (pbo.volume_layout: into a pack
buffer, or the first bytes of that layout into PyOpenGL's own array).
"""
import math

import numpy as np

from .. import constants as C
from .._coerce import as_array
from ..pipeline import texture as T
from ._common import ctx, gl_error, outside_begin_end
from . import pbo as _pbo
from . import proxy as _proxy
from . import query as _query
from . import combine as _combine
from . import multitexture as _mt

f32 = np.float32
MAX_TEXTURE_SIZE = 16384            # Mesa's llvmpipe: 2**(MAX_TEXTURE_LEVELS - 1)
MAX_TEXTURE_LEVELS = 15

# internal format -> base format (teximage.c _mesa_base_tex_format; the 8-bit sized ones)
_BASE_FORMATS = {
    1: C.GL_LUMINANCE, 2: C.GL_LUMINANCE_ALPHA, 3: C.GL_RGB, 4: C.GL_RGBA,
    C.GL_ALPHA: C.GL_ALPHA, C.GL_ALPHA8: C.GL_ALPHA,
    C.GL_LUMINANCE: C.GL_LUMINANCE, C.GL_LUMINANCE8: C.GL_LUMINANCE,
    C.GL_LUMINANCE_ALPHA: C.GL_LUMINANCE_ALPHA, C.GL_LUMINANCE8_ALPHA8: C.GL_LUMINANCE_ALPHA,
    C.GL_INTENSITY: C.GL_INTENSITY, C.GL_INTENSITY8: C.GL_INTENSITY,
    C.GL_RGB: C.GL_RGB, C.GL_RGB8: C.GL_RGB, C.GL_RGBA: C.GL_RGBA, C.GL_RGBA8: C.GL_RGBA,
}
# compressed internal formats glTexImage2D / glCopyTexImage2D take (api/compressed.py fills
# it): internal format -> an object with ``base`` (the base format) and ``image(texels)``
# (the TextureImage Mesa stores for RGBA8 texels of that base format)
COMPRESSORS = {}
# ARB_texture_compression's generic formats -> their base formats (teximage.c
# _mesa_gl_compressed_format_base_format: what GL_TEXTURE_INTERNAL_FORMAT reads when
# Mesa stores the image uncompressed)
GENERIC_COMPRESSED = {C.GL_COMPRESSED_RGB: C.GL_RGB, C.GL_COMPRESSED_RGBA: C.GL_RGBA, C.GL_COMPRESSED_ALPHA: C.GL_ALPHA,
                      C.GL_COMPRESSED_LUMINANCE: C.GL_LUMINANCE, C.GL_COMPRESSED_LUMINANCE_ALPHA: C.GL_LUMINANCE_ALPHA,
                      C.GL_COMPRESSED_INTENSITY: C.GL_INTENSITY}
_FORMATS = (C.GL_RGBA, C.GL_RGB, C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA, C.GL_ALPHA, C.GL_RED,
            C.GL_GREEN, C.GL_BLUE)
_TYPES = (C.GL_UNSIGNED_BYTE, C.GL_BYTE, C.GL_UNSIGNED_SHORT, C.GL_SHORT, C.GL_UNSIGNED_INT,
          C.GL_INT, C.GL_FLOAT)
# packed pixel types (GL 1.5 3.6.4, table 3.8): bytes a pixel and the fields (mask,
# shift, largest value) in the order of the format's components
PACKED_TYPES = {
    C.GL_UNSIGNED_BYTE_3_3_2: (1, ((0xe0, 5, 7), (0x1c, 2, 7), (0x03, 0, 3))),
    C.GL_UNSIGNED_BYTE_2_3_3_REV: (1, ((0x07, 0, 7), (0x38, 3, 7), (0xc0, 6, 3))),
    C.GL_UNSIGNED_SHORT_5_6_5: (2, ((0xf800, 11, 31), (0x07e0, 5, 63), (0x001f, 0, 31))),
    C.GL_UNSIGNED_SHORT_5_6_5_REV: (2, ((0x001f, 0, 31), (0x07e0, 5, 63), (0xf800, 11, 31))),
    C.GL_UNSIGNED_SHORT_4_4_4_4: (2, ((0xf000, 12, 15), (0x0f00, 8, 15), (0x00f0, 4, 15), (0x000f, 0, 15))),
    C.GL_UNSIGNED_SHORT_4_4_4_4_REV: (2, ((0x000f, 0, 15), (0x00f0, 4, 15), (0x0f00, 8, 15), (0xf000, 12, 15))),
    C.GL_UNSIGNED_SHORT_5_5_5_1: (2, ((0xf800, 11, 31), (0x07c0, 6, 31), (0x003e, 1, 31), (0x0001, 0, 1))),
    C.GL_UNSIGNED_SHORT_1_5_5_5_REV: (2, ((0x001f, 0, 31), (0x03e0, 5, 31), (0x7c00, 10, 31), (0x8000, 15, 1))),
    C.GL_UNSIGNED_INT_8_8_8_8: (4, ((0xff000000, 24, 255), (0x00ff0000, 16, 255), (0x0000ff00, 8, 255),
                                    (0x000000ff, 0, 255))),
    C.GL_UNSIGNED_INT_8_8_8_8_REV: (4, ((0x000000ff, 0, 255), (0x0000ff00, 8, 255), (0x00ff0000, 16, 255),
                                        (0xff000000, 24, 255))),
    C.GL_UNSIGNED_INT_10_10_10_2: (4, ((0xffc00000, 22, 1023), (0x003ff000, 12, 1023), (0x00000ffc, 2, 1023),
                                       (0x00000003, 0, 3))),
    C.GL_UNSIGNED_INT_2_10_10_10_REV: (4, ((0x000003ff, 0, 1023), (0x000ffc00, 10, 1023), (0x3ff00000, 20, 1023),
                                           (0xc0000000, 30, 3))),
}
_FORMATS += (C.GL_BGR, C.GL_BGRA, C.GL_COLOR_INDEX)
_TYPES += tuple(PACKED_TYPES)
_MAG_FILTERS = (C.GL_NEAREST, C.GL_LINEAR)
_MIN_FILTERS = (C.GL_NEAREST, C.GL_LINEAR, C.GL_NEAREST_MIPMAP_NEAREST, C.GL_LINEAR_MIPMAP_NEAREST,
                C.GL_NEAREST_MIPMAP_LINEAR, C.GL_LINEAR_MIPMAP_LINEAR)
_WRAPS = {C.GL_REPEAT: T.WRAP_REPEAT, C.GL_CLAMP: T.WRAP_CLAMP, C.GL_CLAMP_TO_EDGE: T.WRAP_CLAMP_TO_EDGE}
_ENV_MODES = (C.GL_MODULATE, C.GL_DECAL, C.GL_BLEND, C.GL_REPLACE, C.GL_ADD) + _combine.ENV_MODES
# the six cube map faces, in PIPE_TEX_FACE order (POSITIVE_X, NEGATIVE_X, ... NEGATIVE_Z)
FACES = tuple(range(C.GL_TEXTURE_CUBE_MAP_POSITIVE_X, C.GL_TEXTURE_CUBE_MAP_POSITIVE_X + 6))
_TARGETS = (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_CUBE_MAP, C.GL_TEXTURE_3D)      # of parameters
_LEVEL_TARGETS = (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D) + FACES              # of level queries
MAX_3D_TEXTURE_SIZE = 2048          # llvmpipe (measured): 2**(LP_MAX_TEXTURE_3D_LEVELS - 1)
_LOD_PARAMS = {C.GL_TEXTURE_MIN_LOD: "min_lod", C.GL_TEXTURE_MAX_LOD: "max_lod",
               C.GL_TEXTURE_LOD_BIAS: "lod_bias"}      # (GL 1.2, GL 1.4)


class TextureImage:
    """One mipmap level: RGBA8 texels (height, width, 4), rows bottom first (height 1
    for a 1D texture); a 3D texture's level has ``depth`` images (slices) stacked, slice
    k at rows k * height .. (depth * height, width, 4)."""
    __slots__ = ("texels", "internal_format", "base_format", "depth", "empty_height", "in_storage")

    def __init__(self, texels, internal_format, base_format, depth=1, empty_height=0):
        self.texels, self.internal_format, self.base_format = texels, internal_format, base_format
        self.depth = depth
        self.in_storage = True      # (in the object's storage: ``_store_level``)
        self.empty_height = empty_height     # (the height of an image of depth 0)

    @property
    def width(self):
        return self.texels.shape[1]

    @property
    def height(self):
        return self.texels.shape[0] // self.depth if self.depth else self.empty_height


class TextureObject:
    """gl_texture_object (texobj.c _mesa_initialize_texture_object defaults)."""

    def __init__(self, name):
        self.name = name
        self.target = None           # set by the first glBindTexture
        self.images = {}             # level -> TextureImage
        self.min_filter = C.GL_NEAREST_MIPMAP_LINEAR
        self.mag_filter = C.GL_LINEAR
        self.wrap_s = C.GL_REPEAT
        self.wrap_t = C.GL_REPEAT
        self.wrap_r = C.GL_REPEAT      # (GL 1.2; a cube map's third wrap, which llvmpipe ignores)
        self.faces = None              # a cube map's six level -> image dicts (faces[0] is images)
        self.border_color = np.zeros(4, f32)
        self.priority = f32(1.0)
        self.base_level = 0
        self.max_level = 1000
        self.min_lod = f32(-1000.0)
        self.max_lod = f32(1000.0)
        self.lod_bias = f32(0.0)
        self.generate_mipmap = False
        self.storage = None            # (width0, height0, last level, format) of st's pt: _store_level
        self.cube_map_seamless = False   # (ARB_seamless_cubemap_per_texture: state only, as the enable)

    PARAMS = ("min_filter", "mag_filter", "wrap_s", "wrap_t", "wrap_r", "border_color", "priority", "base_level",
              "max_level", "min_lod", "max_lod", "lod_bias", "generate_mipmap", "cube_map_seamless")

    def params(self):
        return {p: (getattr(self, p).copy() if p == "border_color" else getattr(self, p)) for p in self.PARAMS}

    def set_params(self, values):
        for p, v in values.items():
            setattr(self, p, v)

    def mipmapped(self):
        return self.min_filter not in (C.GL_NEAREST, C.GL_LINEAR)

    def make_cube(self):
        """Give the object its six faces (its first binding is to GL_TEXTURE_CUBE_MAP)."""
        if self.faces is None:
            self.faces = [self.images] + [{} for _ in range(5)]

    def face_images(self, target):
        """The level -> image dict that image commands on ``target`` address: a cube map
        face's, or the texture's own."""
        k = target - C.GL_TEXTURE_CUBE_MAP_POSITIVE_X
        return self.faces[k] if 0 <= k < 6 and self.faces is not None else self.images

    def cube_levels(self):
        """The levels of a cube map (texobj.c _mesa_test_texobj_completeness, GL 1.5
        3.8.10 cube completeness): each face complete on its own with the same levels,
        and the base images of all faces of the same size and internal format (faces
        are square: glTexImage2D refuses others); None when not."""
        levels = self.levels()
        if levels is None:
            return None
        base = self.images[self.base_level]
        for images in self.faces[1:]:
            img = images.get(self.base_level)
            if (img is None or img.width != base.width or img.height != base.height
                    or img.internal_format != base.internal_format or self.levels(images) != levels):
                return None
        return levels

    def levels(self, images=None):
        """The levels sampled (texobj.c _mesa_test_texobj_completeness): None when the
        base level is missing or empty (the texture is incomplete for any filter), else
        [base] for a non-mipmapped filter and base .. _MaxLevel for a mipmapped one --
        _MaxLevel = min(MAX_LEVEL, base + floor(log2(max(w, h))), 14) -- or None when one
        of those levels is missing, of another internal format or not half the size of
        the one before (rounded down, at least 1), or MAX_LEVEL < BASE_LEVEL."""
        images = self.images if images is None else images
        base_level = self.base_level
        base = images.get(base_level) if base_level < MAX_TEXTURE_LEVELS else None
        if base is None or base.width == 0 or base.height == 0 or base.depth == 0:
            return None
        if not self.mipmapped():
            return [base_level]
        if self.max_level < base_level:
            return None
        # (a 3D texture: its depth halves too, and counts in the number of levels)
        last = min(self.max_level, base_level + max(base.width, base.height, base.depth).bit_length() - 1,
                   MAX_TEXTURE_LEVELS - 1)
        w, h, d = base.width, base.height, base.depth
        for level in range(base_level + 1, last + 1):
            w, h, d = max(w // 2, 1), max(h // 2, 1), max(d // 2, 1)
            img = images.get(level)
            if (img is None or img.width != w or img.height != h or img.depth != d
                    or img.internal_format != base.internal_format):
                return None
        return list(range(base_level, last + 1))

    def is_complete(self):
        """GL 1.5 3.8.10 as Mesa decides it (``levels``, ``cube_levels``)."""
        return (self.levels() if self.faces is None else self.cube_levels()) is not None


class TextureStage:
    """What the shading kernel reads of an enabled, complete texture (immutable):
    ``texels`` uint8 (rows, w, 4): the levels sampled, from the base level down, stacked
    (level L at rows tp[TP_LEVELS + 3L] ..), ``tp`` int64 codes (pipeline/texture.py
    TP_*), ``tf`` float32 (environment colour, border colour, LOD clamps and bias).

    ``lod``: the texture needs a level of detail: a mipmapped minification filter, or
    minification and magnification filters that differ (llvmpipe then computes the LOD
    to choose between them, lp_build_sample_common) -- the shading kernel for it is a
    separate variant (raster.shade_key).

    ``one_d``: a 1D texture (one row per level; the rasteriser's t is 0 and its wrap
    mode REPEAT).

    ``cube``: a cube map: each level's rows hold its six faces one after the other
    (face f at rows row0 + f * height), its wrap modes are CLAMP_TO_EDGE (llvmpipe's
    lp_build_sample_soa_code forces them on a cube sampler, whatever GL says), and the
    rasteriser interpolates r as well (``ncoords`` 4: s, t, q, r).

    ``three_d``: a 3D texture: each level's slices one after the other from its first
    row (tp TP_3D, TP_DEPTH, TP_WRAP_R, TP_POT_R, TP_DEPTHS), r interpolated too.

    ``kernel``: the shading kernel's texture variant (raster.shade_key): True, 2 with a
    level of detail, 3 for a cube map, 4 for one with a level of detail, 6 for a 3D
    texture, 7 for one with a level of detail."""
    __slots__ = ("texels", "tp", "tf", "lod", "one_d", "cube", "three_d", "ncoords", "kernel", "combine",
                 "combine4", "unit")

    def __init__(self, obj, env_mode, env_color, one_d=False, env_lod_bias=0.0, combine=None, unit=0):
        self.cube = obj.faces is not None
        self.three_d = obj.target == C.GL_TEXTURE_3D
        levels = obj.cube_levels() if self.cube else obj.levels()
        faces = obj.faces if self.cube else [obj.images]
        imgs = [obj.images[level] for level in levels]
        img = imgs[0]
        if obj.target == C.GL_TEXTURE_2D and not self.cube:
            _finalize(obj, levels)
        self.one_d = bool(one_d)
        # a 1D sampler has no t: its wrap mode neither wraps nor decides the sampling path
        wrap_s, wrap_t = obj.wrap_s, C.GL_REPEAT if one_d else obj.wrap_t
        if self.cube:
            wrap_s = wrap_t = C.GL_CLAMP_TO_EDGE
        wrap_r = obj.wrap_r if self.three_d else C.GL_REPEAT
        tp = np.zeros(T.TP_SIZE, np.int64)
        tp[T.TP_WIDTH], tp[T.TP_HEIGHT] = img.width, img.height
        tp[T.TP_LINEAR] = int(obj.mag_filter == C.GL_LINEAR)
        tp[T.TP_WRAP_S], tp[T.TP_WRAP_T] = _WRAPS[wrap_s], _WRAPS[wrap_t]
        tp[T.TP_MIN_LINEAR] = int(obj.min_filter in (C.GL_LINEAR, C.GL_LINEAR_MIPMAP_NEAREST,
                                                     C.GL_LINEAR_MIPMAP_LINEAR))
        tp[T.TP_MIP] = {C.GL_NEAREST_MIPMAP_NEAREST: T.MIP_NEAREST, C.GL_LINEAR_MIPMAP_NEAREST: T.MIP_NEAREST,
                        C.GL_NEAREST_MIPMAP_LINEAR: T.MIP_LINEAR,
                        C.GL_LINEAR_MIPMAP_LINEAR: T.MIP_LINEAR}.get(obj.min_filter, T.MIP_NONE)
        self.lod = bool(tp[T.TP_MIP] != T.MIP_NONE or tp[T.TP_MIN_LINEAR] != tp[T.TP_LINEAR])
        tp[T.TP_LAST] = len(imgs) - 1
        # lp_sampler_static_texture_state: pot_width / pot_height of the texture's level 0
        tp[T.TP_POT_S] = int(img.width & (img.width - 1) == 0)
        tp[T.TP_POT_T] = int(img.height & (img.height - 1) == 0)
        if self.three_d:
            tp[T.TP_3D], tp[T.TP_DEPTH], tp[T.TP_WRAP_R] = 1, img.depth, _WRAPS[wrap_r]
            tp[T.TP_POT_R] = int(img.depth & (img.depth - 1) == 0)
        row = 0
        for k, im in enumerate(imgs):
            tp[T.TP_LEVELS + 3 * k:T.TP_LEVELS + 3 * k + 3] = row, im.width, im.height
            tp[T.TP_DEPTHS + k] = im.depth
            row += im.texels.shape[0] * len(faces)
        if len(imgs) == 1 and not self.cube:
            self.texels = img.texels
        else:
            self.texels = np.zeros((row, img.width, 4), np.uint8)
            for k, level in enumerate(levels):
                r0 = tp[T.TP_LEVELS + 3 * k]
                for f, images in enumerate(faces):
                    im = images[level]
                    n = im.texels.shape[0]          # (a 3D level: all its slices)
                    self.texels[r0 + f * n:r0 + (f + 1) * n, :im.width] = im.texels
        # lp_bld_sample_soa.c: the 8-bit AoS path only for the wraps it has (REPEAT,
        # CLAMP_TO_EDGE: lp_is_simple_wrap_mode) on both axes
        # and for formats that fit 8-bit unorm (util_format_fits_8unorm: not FXT1's layout,
        # api/compressed.py ``float_sampling``)
        tp[T.TP_AOS] = int(wrap_s != C.GL_CLAMP and wrap_t != C.GL_CLAMP   # (dims > 1 for t, > 2 for r)
                           and wrap_r != C.GL_CLAMP and not getattr(img, "float_sampling", False))
        if self.cube and tp[T.TP_MIP] != T.MIP_NONE and tp[T.TP_MIN_LINEAR] != tp[T.TP_LINEAR]:
            # one LOD per pixel (a cube map with a mip filter) and two filters: no AoS
            # (lp_build_sample_soa_code: num_lods > num_quads and min != mag)
            tp[T.TP_AOS] = 0
        # ``combine``: the unit's GL_COMBINE state when that is its mode (a multi-unit draw
        # writes its codes again with the crossbar's rows: api/multitexture.py MultiStage)
        self.combine, self.unit = (combine if env_mode in _combine.ENV_MODES else None), unit
        self.combine4 = env_mode == _combine.GL_COMBINE4_NV
        if self.combine is not None:
            _combine.write_codes(tp, combine, unit, four=self.combine4)
        else:
            tp[T.TP_MODE_RGB], tp[T.TP_MODE_A] = env_codes(env_mode, img.base_format)
        tf = np.zeros(T.TF_SIZE, f32)
        tf[:4] = env_color
        tf[4:8] = border_texel(obj.border_color, img.base_format)
        tp[T.TP_LOD_FLAGS] = lod_flags(obj, tf, env_lod_bias) if self.lod else 0
        # the float path shades two quads' filters together when min and mag differ
        tp[T.TP_PAIR] = int(not tp[T.TP_AOS] and tp[T.TP_MIN_LINEAR] != tp[T.TP_LINEAR])
        self.tp, self.tf = tp, tf
        # (a 3D texture: kernels of its own, 6 and 7, with r interpolated as for a cube map)
        self.ncoords = 4 if self.cube or self.three_d else 3
        tp[T.TP_CUBE] = int(self.cube)
        if self.three_d:
            self.kernel = 7 if self.lod else 6
        else:
            self.kernel = (4 if self.lod else 3) if self.cube else (2 if self.lod else True)


def lod_flags(obj, tf, env_lod_bias=0.0):
    """The sampler's LOD state (st_atom_sampler.c st_convert_sampler: min_lod at least 0,
    min and max swapped when max < min, the bias -- the unit's GL_TEXTURE_LOD_BIAS plus the
    object's, st_update_sampler adds them in float -- clamped to [-16, 16] and rounded to
    1/256 (roundf: found on libosmesa6, where floorf was 1 LSB off); lp_bld_sample.c
    lp_sampler_static_sampler_state: which adjustments the shader
    applies) into tf, the LOD_* flags returned."""
    min_lod, max_lod = max(f32(obj.min_lod), f32(0.0)), f32(obj.max_lod)
    if max_lod < min_lod:
        min_lod, max_lod = max_lod, min_lod
    total = f32(f32(env_lod_bias) + f32(obj.lod_bias))
    scaled = f32(f32(min(max(total, -16.0), 16.0)) * f32(256.0))
    bias = f32(np.copysign(np.floor(abs(scaled) + 0.5), scaled) / f32(256.0))     # roundf
    tf[T.TF_MIN_LOD], tf[T.TF_MAX_LOD], tf[T.TF_LOD_BIAS] = min_lod, max_lod, bias
    flags = T.LOD_BIAS if bias != 0 else 0
    if min_lod == max_lod:
        return flags | T.LOD_EQUAL
    if min_lod > 0:
        flags |= T.LOD_MIN
    if max_lod < T.MAX_LEVELS:         # PIPE_MAX_TEXTURE_LEVELS - 1
        flags |= T.LOD_MAX
    return flags


def env_codes(mode, base):
    """(rgb, alpha) combine codes of a legacy environment mode on a base format
    (texstate.c calculate_derived_texenv; a combine whose first source is the incoming
    colour is a copy of it)."""
    P, TX, M, D, B, A = T.ENV_PREVIOUS, T.ENV_TEXTURE, T.ENV_MODULATE, T.ENV_DECAL, T.ENV_BLEND, T.ENV_ADD
    alpha_only = base == C.GL_ALPHA
    no_alpha = base in (C.GL_LUMINANCE, C.GL_RGB)
    if mode == C.GL_REPLACE:
        return (P if alpha_only else TX), (P if no_alpha else TX)
    if mode == C.GL_MODULATE:
        return (P if alpha_only else M), (P if no_alpha else M)
    if mode == C.GL_DECAL:
        return {C.GL_RGB: TX, C.GL_RGBA: D}.get(base, P), P
    if mode == C.GL_BLEND:
        alpha = B if base == C.GL_INTENSITY else (P if no_alpha else M)
        return (P if alpha_only else B), alpha
    # GL_ADD (GL 1.3): rgb added, alpha modulated (added for intensity)
    alpha = A if base == C.GL_INTENSITY else (P if no_alpha else M)
    return (P if alpha_only else A), alpha


def border_texel(color, base):
    """The border colour as the sampler view's swizzle presents it for the base format."""
    r, g, b, a = (f32(v) for v in color)
    return np.array({C.GL_ALPHA: (0, 0, 0, a), C.GL_LUMINANCE: (r, r, r, 1),
                     C.GL_LUMINANCE_ALPHA: (r, r, r, a), C.GL_INTENSITY: (r, r, r, r),
                     C.GL_RGB: (r, g, b, 1)}.get(base, (r, g, b, a)), f32)


def _default_object(target):
    obj = TextureObject(0)
    obj.target = target
    return obj


class TextureState:
    """ctx->Texture for the one unit: objects by name (0 is the default 2D texture; the
    default 1D one is another object, as Mesa's DefaultTex is per target), the
    GL_TEXTURE_1D / GL_TEXTURE_2D bindings, the environment; ``serial`` moves at every
    change."""

    def __init__(self):
        self.objects = {0: _default_object(C.GL_TEXTURE_2D)}
        self.default_1d = _default_object(C.GL_TEXTURE_1D)
        self.default_cube = _default_object(C.GL_TEXTURE_CUBE_MAP)
        self.default_cube.make_cube()
        self.default_3d = _default_object(C.GL_TEXTURE_3D)
        self.binding_3d = 0
        self.binding_2d = 0
        self.binding_1d = 0
        self.binding_cube = 0
        self.env_mode = C.GL_MODULATE
        self.env_color = np.zeros(4, f32)
        self.env_lod_bias = f32(0.0)     # GL_TEXTURE_FILTER_CONTROL's GL_TEXTURE_LOD_BIAS (GL 1.4)
        self.env_combine = _combine.DEFAULT      # (replaced, never changed in place)
        self.serial = 0
        # unit -> (key, stage): api/multitexture.py swaps the units' fields in and out
        # without a change of ``serial``
        self.stage_cache = {}

    def bound(self, target=C.GL_TEXTURE_2D):
        """The object bound to ``target`` (GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP
        or a face of it)."""
        if target == C.GL_TEXTURE_1D:
            return self.objects[self.binding_1d] if self.binding_1d else self.default_1d
        if target == C.GL_TEXTURE_CUBE_MAP or target in FACES:
            return self.objects[self.binding_cube] if self.binding_cube else self.default_cube
        if target == C.GL_TEXTURE_3D:
            return self.objects[self.binding_3d] if self.binding_3d else self.default_3d
        return self.objects[self.binding_2d]

    def binding(self, target):
        if target == C.GL_TEXTURE_CUBE_MAP:
            return self.binding_cube
        if target == C.GL_TEXTURE_3D:
            return self.binding_3d
        return self.binding_1d if target == C.GL_TEXTURE_1D else self.binding_2d

    def bind(self, target, name):
        if target == C.GL_TEXTURE_1D:
            self.binding_1d = name
        elif target == C.GL_TEXTURE_CUBE_MAP:
            self.binding_cube = name
        elif target == C.GL_TEXTURE_3D:
            self.binding_3d = name
        else:
            self.binding_2d = name


def state(c):
    ts = getattr(c, "texture_state", None)
    if ts is None:
        ts = c.texture_state = TextureState()
    return ts


# the fixed-function targets from the highest priority down (GL 1.5 3.8.15)
_PRIORITY = (C.GL_TEXTURE_CUBE_MAP, C.GL_TEXTURE_3D, C.GL_TEXTURE_2D, C.GL_TEXTURE_1D)


def stage(c):
    """The TextureStage of the current state, or None (texturing off, no enabled target
    with a complete texture); the same object while nothing changed (equal raster states
    stay one object).  The enabled targets are tried in priority order and the first
    complete texture is used (texstate.c update_ff_texture_state)."""
    multi = c.multi_draw
    if multi is not None:
        return multi[0]      # (a draw with several units: api/multitexture.py MultiStage)
    on = tuple(t for t in _PRIORITY if c.caps.get(t, False))
    if not on and getattr(c, "texture_state", None) is None:
        return None
    ts = state(c)
    key = (on, ts.serial)
    unit = c.texture_units.active if getattr(c, "texture_units", None) is not None else 0
    hit = ts.stage_cache.get(unit)
    if hit is not None and hit[0] == key:
        return hit[1]
    st = None
    for target in on:
        obj = ts.bound(target)
        if obj.is_complete():
            st = TextureStage(obj, ts.env_mode, ts.env_color, one_d=target == C.GL_TEXTURE_1D,
                              env_lod_bias=ts.env_lod_bias, combine=ts.env_combine, unit=unit)
            break
    ts.stage_cache[unit] = (key, st)
    return st


def _changed(c):
    state(c).serial += 1


def _command(c, func, args):
    """ASSERT_OUTSIDE_BEGIN_END + FLUSH_VERTICES for a texture command."""
    return outside_begin_end(c, func, args)


# --------------------------------------------------------------------------- objects
def glGenTextures(n):
    """Names not used yet; PyOpenGL returns one name as an int, several as an array."""
    c = ctx()
    if n < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glGenTextures, (n,))
    if not outside_begin_end(c, glGenTextures, (n,), changes_state=False):
        return None
    ts = state(c)
    names = []
    k = 1
    while len(names) < n:
        if k not in ts.objects:
            ts.objects[k] = TextureObject(k)
            names.append(k)
        k += 1
    if n == 1:
        return names[0]
    return np.array(names, np.uint32)


def _names(textures):
    if isinstance(textures, (int, np.integer)):
        return [int(textures)]
    return [int(t) for t in np.asarray(as_array(textures, np.int64)).reshape(-1)]


def glDeleteTextures(textures, n=None):
    """glDeleteTextures(textures) (PyOpenGL) or glDeleteTextures(n, textures) (C order);
    a deleted texture that is bound leaves the binding 0 (texobj.c unbind_texobj_from_texunits)."""
    c = ctx()
    if n is not None:       # C order: (n, textures)
        textures, n = n, textures
        if n < 0:
            return gl_error(c, C.GL_INVALID_VALUE, glDeleteTextures, (n, textures))
    if not _command(c, glDeleteTextures, (textures,)):
        return
    ts = state(c)
    names = _names(textures)
    for name in names[:n] if n is not None else names:
        if name == 0 or name not in ts.objects:
            continue
        del ts.objects[name]
        if ts.binding_2d == name:
            ts.binding_2d = 0
        if ts.binding_1d == name:
            ts.binding_1d = 0
        if ts.binding_cube == name:
            ts.binding_cube = 0
        if ts.binding_3d == name:
            ts.binding_3d = 0
    _changed(c)


def glBindTexture(target, texture):
    c = ctx()
    args = (target, texture)
    if not _command(c, glBindTexture, args):
        return
    if target not in _TARGETS:
        return gl_error(c, C.GL_INVALID_ENUM, glBindTexture, args)
    ts = state(c)
    name = int(texture)
    obj = ts.objects.get(name)
    if name == 0:
        pass                         # the default texture of each target
    elif obj is None:
        obj = ts.objects[name] = TextureObject(name)     # GL 1.x: any unused name makes one
    elif obj.target is not None and obj.target != target:
        return gl_error(c, C.GL_INVALID_OPERATION, glBindTexture, args)
    if name:
        obj.target = target
        if target == C.GL_TEXTURE_CUBE_MAP:
            obj.make_cube()
    ts.bind(target, name)
    _changed(c)


def glIsTexture(texture):
    """True for the name of a texture that has been bound (texobj.c: t && t->Target)."""
    c = ctx()
    if c.in_begin_end:
        gl_error(c, C.GL_INVALID_OPERATION, glIsTexture, (texture,))
        return False
    obj = state(c).objects.get(int(texture))
    return bool(int(texture) != 0 and obj is not None and obj.target is not None)


# --------------------------------------------------------------------------- images
def _unpack(c, width, height, format, type, data):
    """The image as float32 RGBA in [0, 1] (the unpack state applies), None for no data;
    GL_BGR / GL_BGRA groups reordered, packed pixels as unorm8_of_field / 255."""
    from .pixels import _TYPES, unpack_image, unpack_values
    from ..pipeline import pixel_transfer as PT
    if data is None or width == 0 or height == 0:
        return None
    pt = c.pixel_transfer
    if format == C.GL_COLOR_INDEX and type in _TYPES:
        # GL 1.5 3.6.5 Index Lookup: shift and offset, the I_TO_R/G/B/A maps (texstore's
        # _mesa_unpack_color_span_float; measured: no scale and bias after them)
        idx = unpack_values(c, width, height, 1, type, data)[..., 0]
        return PT.index_to_rgba(np.trunc(idx.astype(np.float64)), pt, c.pixel_maps)
    if pt.color_active and type not in PACKED_TYPES:
        # GL 1.5 3.8.1: texture images take the transfer operations (texstore,
        # on the CPU: _mesa_make_temp_float_image)
        rgba = unpack_image(c, width, height, {C.GL_BGR: C.GL_RGB, C.GL_BGRA: C.GL_RGBA}.get(format, format),
                            type, data, raw=True)
        rgba = PT.apply_rgba_cpu(rgba, pt, c.pixel_maps)
        return rgba[..., [2, 1, 0, 3]] if format in (C.GL_BGR, C.GL_BGRA) else rgba
    if format == C.GL_COLOR_INDEX:      # (GL_BITMAP indices: the default 1-entry maps give 0)
        return np.zeros((height, width, 4), f32)
    if type in PACKED_TYPES:
        size, fields = PACKED_TYPES[type]
        word = unpack_values(c, width, height, 1, {1: C.GL_UNSIGNED_BYTE, 2: C.GL_UNSIGNED_SHORT,
                                                   4: C.GL_UNSIGNED_INT}[size], data)[..., 0].astype(np.int64)
        comps = [_unorm8((word & m) >> s, mx) for m, s, mx in fields]
        if len(comps) == 3:
            comps.append(np.full_like(word, 255))
        rgba = (np.stack(comps, -1).astype(f32) / f32(255.0)).astype(f32)
    else:
        rgba = unpack_image(c, width, height, {C.GL_BGR: C.GL_RGB, C.GL_BGRA: C.GL_RGBA}.get(format, format),
                            type, data)
    return rgba[..., [2, 1, 0, 3]] if format in (C.GL_BGR, C.GL_BGRA) else rgba


def _unorm8(x, largest):
    """Mesa's _mesa_unorm_to_unorm (util/format_utils.h) to 8 bits, as its texstore of
    packed pixels into RGBA8 converts (measured on llvmpipe for every 8- and 16-bit
    value): fewer bits replicate (5 bits: x << 3 | x >> 2), more round (x * 255 + half) /
    largest."""
    bits = int(largest).bit_length()
    if bits < 8:
        return x * (255 // largest) + ((x >> (bits - 8 % bits)) if 8 % bits else 0)
    return (x * 255 + (1 << (bits - 1)) - 1) // largest


def _format_type_error(format, type):
    """_mesa_error_check_format_and_type: an unknown format or type is GL_INVALID_ENUM, a
    packed type with a format of another component count GL_INVALID_OPERATION (GL_RGB
    for the 3-component ones, GL_RGBA or GL_BGRA for the 4-component ones); GL_BITMAP
    only with GL_COLOR_INDEX."""
    if type == C.GL_BITMAP:
        return None if format == C.GL_COLOR_INDEX else C.GL_INVALID_ENUM
    if format not in _FORMATS or type not in _TYPES:
        return C.GL_INVALID_ENUM
    if type in PACKED_TYPES and format not in ((C.GL_RGB,) if len(PACKED_TYPES[type][1]) == 3
                                               else (C.GL_RGBA, C.GL_BGRA)):
        return C.GL_INVALID_OPERATION
    return None


def _store_texels(rgba, width, height, base):
    """The RGBA8 texels of an unpacked image (None: undefined contents, zeros) for a
    texture of base format ``base`` (GL 1.5 3.8.1: the groups become RGBA, then the base
    format's components are kept: luminance and intensity from R)."""
    if rgba is None:
        return np.zeros((height, width, 4), np.uint8)
    return _base_texels(np.rint(rgba * f32(255.0)).astype(np.uint8), base)


def _base_texels(u8, base):
    """RGBA8 groups as texels of base format ``base`` (luminance and intensity from R)."""
    out = np.empty(u8.shape, np.uint8)
    r, g, b, a = u8[..., 0], u8[..., 1], u8[..., 2], u8[..., 3]
    if base == C.GL_ALPHA:
        out[..., :3] = 0
        out[..., 3] = a
    elif base in (C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA, C.GL_INTENSITY):
        out[..., 0] = out[..., 1] = out[..., 2] = r
        out[..., 3] = {C.GL_LUMINANCE: 255, C.GL_LUMINANCE_ALPHA: a, C.GL_INTENSITY: r}[base]
    elif base == C.GL_RGB:
        out[..., :3] = u8[..., :3]
        out[..., 3] = 255
    else:
        out[...] = u8
    return np.ascontiguousarray(out)


def _level_ok(level):
    return 0 <= level < MAX_TEXTURE_LEVELS


def _record(c, fn, args, image):
    """Display lists store glTexImage2D / glTexSubImage2D with the image unpacked at
    compile time (dlist.c save_TexImage2D unpacks with the current unpack state); True
    when the command is also to run now (GL_COMPILE_AND_EXECUTE)."""
    if getattr(c, "list_ops", None) is None or c.batch is not None:
        return True
    from . import lists as _lists
    _lists._sync_current(c)
    c.list_ops.append(("call", fn, args + (image,)))
    return c.list_execute


def _unpacked_or_none(c, width, height, format, type, pixels, rows_max=MAX_TEXTURE_SIZE + 2):
    """The unpacked image when the arguments allow one (errors come later, at execution);
    pbo.BAD when it lies outside the pixel unpack buffer bound (api/pbo.py)."""
    # (+ 2: the largest image with a border, proxy.legal_size)
    if (_format_type_error(format, type) is None and 0 < width <= MAX_TEXTURE_SIZE + 2
            and 0 < height <= rows_max):
        if _pbo.bound(c):
            elem = PACKED_TYPES[type][0] if type in PACKED_TYPES else _pbo.type_size(type)
            comps = 1 if type in PACKED_TYPES else _COMPONENTS.get(format, 1)
            pixels = _pbo.unpack_source(c, pixels, int(width), int(height), comps * elem, elem, type == C.GL_BITMAP)
            if pixels is _pbo.BAD:
                return pixels
        return _unpack(c, int(width), int(height), format, type, pixels)
    return None


_COMPONENTS = {C.GL_RGBA: 4, C.GL_BGRA: 4, C.GL_RGB: 3, C.GL_BGR: 3, C.GL_LUMINANCE_ALPHA: 2}


def _unpack_error(c, func, args, image):
    """True after recording GL_INVALID_OPERATION for an image outside the unpack buffer
    (st_TexImage's _mesa_validate_pbo_teximage, after the command's own checks)."""
    if image is _pbo.BAD:
        gl_error(c, C.GL_INVALID_OPERATION, func, args)
        return True
    return False


def _image_call(impl, args, width, height, format, type, pixels, depth=None):
    """glTexImage2D / glTexSubImage2D (and the 3D ones, ``depth`` images): unpack the
    image now (the unpack state of the call), record it in a display list being compiled,
    run ``impl`` unless only compiling."""
    _pbo.refuse_int(pixels, len(args) + 1)
    c = ctx()
    c.pack_alignment = 1     # PyOpenGL's image input converter sets the pack state first (images.py)
    proxy = args[0] in _PROXIES.values()       # (reads no image)
    if proxy:
        image = None
    elif depth is not None:
        image = _unpack_3d(c, width, height, depth, format, type, pixels)
    else:
        image = _unpacked_or_none(c, width, height, format, type, pixels)
    if _record(c, impl, args, image):
        impl(*args, image)


def _target_level_ok(c, func, args, target, level, image_target):
    """Begin/End, target and level checks shared by the image commands (teximage.c)."""
    if not _command(c, func, args):
        return False
    if target != image_target and not (image_target == C.GL_TEXTURE_2D and target in FACES):
        gl_error(c, C.GL_INVALID_ENUM, func, args)      # (a face takes the 2D image commands)
        return False
    if not _level_ok(level):
        gl_error(c, C.GL_INVALID_VALUE, func, args)
        return False
    return True


def glTexImage1D(target, level, internalformat, width, border, format, type, pixels=None):
    """A 1D image: a 2D image of height 1 (GL 1.5 3.8.1: the same unpacking and checks)."""
    _image_call(_tex_image_1d, (target, level, internalformat, width, border, format, type),
                width, 1, format, type, pixels)


def glTexImage2D(target, level, internalformat, width, height, border, format, type, pixels=None):
    _image_call(_tex_image_2d, (target, level, internalformat, width, height, border, format, type),
                width, height, format, type, pixels)


def _tex_image_1d(target, level, internalformat, width, border, format, type, image):
    _tex_image(glTexImage1D, C.GL_TEXTURE_1D, (target, level, internalformat, width, border, format, type),
               level, internalformat, width, 1, border, format, type, image)


def _tex_image_2d(target, level, internalformat, width, height, border, format, type, image):
    _tex_image(glTexImage2D, C.GL_TEXTURE_2D, (target, level, internalformat, width, height, border, format, type),
               level, internalformat, width, height, border, format, type, image)


_PROXIES = {C.GL_TEXTURE_1D: C.GL_PROXY_TEXTURE_1D, C.GL_TEXTURE_2D: C.GL_PROXY_TEXTURE_2D,
            C.GL_TEXTURE_3D: C.GL_PROXY_TEXTURE_3D}


def _tex_image(func, image_target, args, level, internalformat, width, height, border, format, type, image):
    c = ctx()
    proxy = args[0] == _PROXIES[image_target] or (image_target == C.GL_TEXTURE_2D
                                                  and args[0] == C.GL_PROXY_TEXTURE_CUBE_MAP)
    if not _target_level_ok(c, func, args, image_target if proxy else args[0], level, image_target):
        return
    if (_proxy.size_error(width, height, border) if proxy else
            not _proxy.legal_size(image_target == C.GL_TEXTURE_1D, width, height, border,
                                  MAX_TEXTURE_SIZE >> level)):
        # teximage.c: a proxy of sizes that do not fit is no error (only its image is empty)
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    if args[0] in FACES and width != height:      # teximage.c: cube map faces are square
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    base = _checked_base(c, func, args, format, type, internalformat)
    if base is None:
        return
    compressor = COMPRESSORS.get(internalformat) if func is glTexImage2D else None
    if compressor is not None and internalformat not in GENERIC_COMPRESSED and border:
        # (teximage.c: a specific compressed format takes no border; a generic one's is
        # stripped, then the inner image compressed -- measured)
        return gl_error(c, C.GL_INVALID_OPERATION, func, args)
    if proxy:       # (no storage: api/proxy.py; the level reads the format Mesa chooses)
        return _proxy.tex_image(c, args[0], level, compressor.stored if compressor else internalformat, base,
                                width, height, border, MAX_TEXTURE_SIZE)
    if _unpack_error(c, func, args, image):
        return
    width, height, image = _strip_border(image_target, int(width), int(height), int(border), image)
    texels = _store_texels(image, width, height, base)
    obj = state(c).bound(args[0])
    _store_level(obj, args[0], level, compressor.image(texels) if compressor else
                 TextureImage(texels, GENERIC_COMPRESSED.get(internalformat, internalformat), base))
    _check_gen_mipmap(obj, level, args[0])
    _changed(c)


def _checked_base(c, func, args, format, type, internalformat):
    """The base format of ``internalformat`` after the format and type checks (teximage.c
    texture_error_check's order: the format / type error, then an unknown internal
    format GL_INVALID_VALUE), or None with the error recorded."""
    err = _format_type_error(format, type)
    if err:
        return gl_error(c, err, func, args)
    base = _BASE_FORMATS.get(internalformat)
    if base is None and internalformat in COMPRESSORS and func is glTexImage2D:
        base = COMPRESSORS[internalformat].base
    if base is None and func is glTexImage1D and internalformat in GENERIC_COMPRESSED:
        base = GENERIC_COMPRESSED[internalformat]   # (no 1D format compresses: stored as the base format)
    if base is None and C.GL_COMPRESSED_R11_EAC <= internalformat <= C.GL_COMPRESSED_SRGB8_ALPHA8_ETC2_EAC:
        # (teximage.c compressedteximage_only_format: ETC2 / EAC only through
        # glCompressedTexImage2D, measured)
        return gl_error(c, C.GL_INVALID_OPERATION, func, args)
    if base is None:
        # (a specific compressed format of another dimension: GL_INVALID_ENUM, measured)
        return gl_error(c, C.GL_INVALID_ENUM if internalformat in COMPRESSORS else C.GL_INVALID_VALUE, func, args)
    return base


def _new_image(texels, internalformat, base):
    """The level stored for RGBA8 ``texels`` of base format ``base`` (a compressed format's
    encoded and decoded again: api/compressed.py)."""
    if internalformat in COMPRESSORS:
        return COMPRESSORS[internalformat].image(texels)
    return TextureImage(texels, internalformat, base)


def _strip_border(image_target, width, height, border, image):
    """(width, height, image) of the inner image: Mesa 22.3's st sets
    Const.StripTextureBorder, so teximage.c strip_texture_border drops a border of 1
    before storing (its unpack skips one pixel and, in 2D, one row); the level is then a
    border-0 image of the inner size (GL_TEXTURE_WIDTH / _BORDER, glGetTexImage and the
    glTexSubImage offsets see only it) and sampling outside it takes
    GL_TEXTURE_BORDER_COLOR (measured on llvmpipe).  Cropping the unpacked image is the
    same as unpacking with those skips."""
    if border == 0:
        return width, height, image
    rows = 0 if image_target == C.GL_TEXTURE_1D else border
    width, height = width - 2 * border, height - 2 * rows
    if image is not None:
        image = image[rows:rows + height, border:border + width] if width and height else None
    return width, height, image


def glTexSubImage1D(target, level, xoffset, width, format, type, pixels):
    _image_call(_tex_sub_image_1d, (target, level, xoffset, width, format, type), width, 1, format, type, pixels)


def glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, type, pixels):
    _image_call(_tex_sub_image_2d, (target, level, xoffset, yoffset, width, height, format, type),
                width, height, format, type, pixels)


def _tex_sub_image_1d(target, level, xoffset, width, format, type, image):
    _tex_sub_image(glTexSubImage1D, C.GL_TEXTURE_1D, (target, level, xoffset, width, format, type),
                   level, xoffset, 0, width, 1, format, type, image)


def _tex_sub_image_2d(target, level, xoffset, yoffset, width, height, format, type, image):
    _tex_sub_image(glTexSubImage2D, C.GL_TEXTURE_2D, (target, level, xoffset, yoffset, width, height, format, type),
                   level, xoffset, yoffset, width, height, format, type, image)


def _sub_image_target(c, func, args, image_target, level, xoffset, yoffset, width, height):
    """The image a sub-image command writes, after its checks (teximage.c
    texsubimage_error_check / copytexsubimage_error_check: no image at the level is
    GL_INVALID_OPERATION, a negative size or a rectangle outside it GL_INVALID_VALUE),
    or None."""
    img = state(c).bound(args[0]).face_images(args[0]).get(int(level))
    if img is None:
        gl_error(c, C.GL_INVALID_OPERATION, func, args)
        return None
    if (width < 0 or height < 0 or xoffset < 0 or yoffset < 0
            or xoffset + width > img.width or yoffset + height > img.height):
        gl_error(c, C.GL_INVALID_VALUE, func, args)
        return None
    if hasattr(img, "block_error") and img.block_error(xoffset, yoffset, width, height):
        gl_error(c, C.GL_INVALID_OPERATION, func, args)      # (a compressed level: whole blocks)
        return None
    return img


def _write_texels(c, img, x, y, texels):
    """Texels into an image at (x, y) (a stage built before keeps the old array; a
    compressed image encodes them: api/compressed.py)."""
    h, w = texels.shape[:2]
    if w == 0 or h == 0:
        return
    if hasattr(img, "write"):
        img.write(x, y, texels)
        _changed(c)
        return
    out = img.texels.copy()
    out[y:y + h, x:x + w] = texels
    img.texels = out
    _changed(c)


def _tex_sub_image(func, image_target, args, level, xoffset, yoffset, width, height, format, type, image):
    c = ctx()
    if not _target_level_ok(c, func, args, args[0], level, image_target):
        return
    err = _format_type_error(format, type)
    if err:
        return gl_error(c, err, func, args)
    img = _sub_image_target(c, func, args, image_target, level, xoffset, yoffset, width, height)
    if img is None or width == 0 or height == 0 or _unpack_error(c, func, args, image):
        return
    _write_texels(c, img, int(xoffset), int(yoffset),
                  _store_texels(image, int(width), int(height), img.base_format))
    _check_gen_mipmap(state(c).bound(args[0]), level, args[0])


# --------------------------------------------------------------------------- 3D images (GL 1.2)
def _unpack_3d(c, width, height, depth, format, type, pixels):
    """The ``depth`` images of a 3D image unpacked, stacked (depth * height, width, 4);
    None or pbo.BAD as _unpacked_or_none.  GL 1.5 3.6.4 / 3.8.1: image k starts
    SKIP_IMAGES + k images of IMAGE_HEIGHT rows (its height when 0) after the first row,
    so the images are the rows k * image_height .. of one 2D image of
    (depth - 1) * image_height + height rows unpacked SKIP_IMAGES images further
    (_mesa_image_address3d)."""
    if not (0 < depth <= MAX_3D_TEXTURE_SIZE + 2 and 0 < height <= MAX_3D_TEXTURE_SIZE + 2):
        return None
    import dataclasses
    u = c.unpack_store
    ih = u.image_height if u.image_height > 0 else int(height)
    rows = (int(depth) - 1) * ih + int(height)
    c.unpack_store = dataclasses.replace(u, skip_rows=u.skip_rows + u.skip_images * ih)
    try:
        image = _unpacked_or_none(c, width, rows, format, type, pixels, rows_max=rows)
    finally:
        c.unpack_store = u
    if image is None or image is _pbo.BAD:
        return image
    return np.concatenate([image[k * ih:k * ih + int(height)] for k in range(int(depth))])


def glTexImage3D(target, level, internalformat, width, height, depth, border, format, type, pixels=None):
    """A 3D image (GL 1.2; GL 1.5 3.8.1): ``depth`` 2D images of width x height, stored
    slice after slice (TextureImage)."""
    _image_call(_tex_image_3d, (target, level, internalformat, width, height, depth, border, format, type),
                width, height, format, type, pixels, depth=depth)


glTexImage3DEXT = glTexImage3D


def _tex_image_3d(target, level, internalformat, width, height, depth, border, format, type, image):
    """teximage.c teximage with dims 3: the target (GL_INVALID_ENUM), the level, the sizes
    (each 2 * border .. 2 * border + (2048 >> level), any size: non-power-of-two sizes
    are GL 2.0's, measured) and the border (GL_INVALID_VALUE), the format and type, the
    internal format (GL_INVALID_VALUE), as for 2D."""
    c = ctx()
    func, args = glTexImage3D, (target, level, internalformat, width, height, depth, border, format, type)
    proxy = target == C.GL_PROXY_TEXTURE_3D
    if not _target_level_ok(c, func, args, C.GL_TEXTURE_3D if proxy else target, level, C.GL_TEXTURE_3D):
        return
    legal = _proxy.legal_size_3d(width, height, depth, border, MAX_3D_TEXTURE_SIZE >> int(level))
    if (_proxy.size_error(width, height, border) or depth < 0) if proxy else not legal:
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    base = _checked_base(c, func, args, format, type, internalformat)
    if base is None:
        return
    if proxy:
        return _proxy.tex_image_3d(c, level, internalformat, base, width, height, depth, border,
                                   MAX_3D_TEXTURE_SIZE)
    if _unpack_error(c, func, args, image):
        return
    width, height, depth, border = int(width), int(height), int(depth), int(border)
    if border:      # (strip_texture_border: one image off each end of the stack too)
        width, height, depth = width - 2, height - 2, depth - 2
        if image is not None:
            h = height + 2
            image = (np.concatenate([image[k * h + 1:k * h + 1 + height, 1:1 + width] for k in range(1, depth + 1)])
                     if width and height and depth else None)
    texels = _store_texels(image, width, height * depth, base)
    obj = state(c).bound(C.GL_TEXTURE_3D)
    obj.images[int(level)] = TextureImage(texels, internalformat, base, depth, height)
    _check_gen_mipmap(obj, level, C.GL_TEXTURE_3D)
    _changed(c)


def glTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels):
    _image_call(_tex_sub_image_3d, (target, level, xoffset, yoffset, zoffset, width, height, depth, format, type),
                width, height, format, type, pixels, depth=depth)


glTexSubImage3DEXT = glTexSubImage3D


def _sub_image_3d(c, func, args, level, xoffset, yoffset, zoffset, width, height, depth):
    """_sub_image_target with z: the 3D image at ``level`` after the checks, or None."""
    img = state(c).bound(C.GL_TEXTURE_3D).images.get(int(level))
    if img is None:
        gl_error(c, C.GL_INVALID_OPERATION, func, args)
        return None
    if (width < 0 or height < 0 or depth < 0 or xoffset < 0 or yoffset < 0 or zoffset < 0
            or xoffset + width > img.width or yoffset + height > img.height or zoffset + depth > img.depth):
        gl_error(c, C.GL_INVALID_VALUE, func, args)
        return None
    return img


def _tex_sub_image_3d(target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, image):
    c = ctx()
    func = glTexSubImage3D
    args = (target, level, xoffset, yoffset, zoffset, width, height, depth, format, type)
    if not _target_level_ok(c, func, args, target, level, C.GL_TEXTURE_3D):
        return
    err = _format_type_error(format, type)
    if err:
        return gl_error(c, err, func, args)
    img = _sub_image_3d(c, func, args, level, xoffset, yoffset, zoffset, width, height, depth)
    if img is None or width == 0 or height == 0 or depth == 0 or _unpack_error(c, func, args, image):
        return
    texels = _store_texels(image, int(width), int(height) * int(depth), img.base_format)
    for k in range(int(depth)):       # (slice zoffset + k at rows (zoffset + k) * height ..)
        _write_texels(c, img, int(xoffset), (int(zoffset) + k) * img.height + int(yoffset),
                      texels[k * int(height):(k + 1) * int(height)])
    _check_gen_mipmap(state(c).bound(C.GL_TEXTURE_3D), level, C.GL_TEXTURE_3D)


def glCopyTexSubImage3D(target, level, xoffset, yoffset, zoffset, x, y, width, height):
    """The framebuffer rectangle at window (x, y) into slice ``zoffset`` of a 3D image
    (GL 1.5 3.8.2), clipped as glCopyTexSubImage2D."""
    c = ctx()
    args = (target, level, xoffset, yoffset, zoffset, x, y, width, height)
    func = glCopyTexSubImage3D
    if not _target_level_ok(c, func, args, target, level, C.GL_TEXTURE_3D):
        return
    img = _sub_image_3d(c, func, args, level, xoffset, yoffset, zoffset, width, height, 1)
    if img is not None and c.fb.read_color is None:
        return gl_error(c, C.GL_INVALID_OPERATION, func, args)
    if img is not None:
        _copy_into(c, img, int(xoffset), int(zoffset) * img.height + int(yoffset), int(x), int(y),
                   int(width), int(height))
        _check_gen_mipmap(state(c).bound(C.GL_TEXTURE_3D), level, C.GL_TEXTURE_3D)


glCopyTexSubImage3DEXT = glCopyTexSubImage3D


# --------------------------------------------------------------------------- copies
def _read_framebuffer(c, x, y, width, height):
    """(dx, dy, RGBA8 rows bottom first) of the part of the window rectangle at (x, y)
    inside the read framebuffer (image.c _mesa_clip_copytexsubimage), (dx, dy) its place
    in the rectangle; None when none of it is inside.  Flushes the bitmap cache first
    (st_CopyTexSubImage)."""
    from . import pixels as _pixels
    cache = getattr(c, "_bitmap_cache", None)
    if cache is not None and not cache.empty:
        _pixels.flush_bitmap_cache(c)
    fb = c.fb
    x0, y0 = max(x, 0), max(y, 0)
    w, h = min(x + width, fb.width) - x0, min(y + height, fb.height) - y0
    if w <= 0 or h <= 0:
        return None
    return x0 - x, y0 - y, fb.read_color[fb.height - y0 - h:fb.height - y0][::-1, x0:x0 + w]


def _copy_into(c, img, xoffset, yoffset, x, y, width, height):
    """The framebuffer's rectangle into ``img`` at (xoffset, yoffset), in its base format;
    texels whose source lies outside the window are left alone."""
    src = _read_framebuffer(c, x, y, width, height)
    if src is not None:
        dx, dy, rgba = src
        if c.pixel_transfer.color_active:
            # (the transfer operations as glReadPixels applies them: on the CPU)
            from ..pipeline import pixel_transfer as PT
            rgba = np.rint(PT.apply_rgba_cpu(PT.ubyte_to_float(rgba), c.pixel_transfer, c.pixel_maps)
                           * f32(255.0)).astype(np.uint8)
        _write_texels(c, img, xoffset + dx, yoffset + dy, _base_texels(rgba, img.base_format))


# copytexture_error_check: the sized and unsized formats of _BASE_FORMATS but 1 .. 4
_COPY_FORMATS = {f: b for f, b in _BASE_FORMATS.items() if not 1 <= f <= 4}


def glCopyTexImage1D(target, level, internalformat, x, y, width, border):
    """A 1D image from a row of the framebuffer (teximage.c copyteximage, dims 1)."""
    _copy_tex_image(glCopyTexImage1D, C.GL_TEXTURE_1D, (target, level, internalformat, x, y, width, border),
                    level, internalformat, x, y, width, 1, border)


def glCopyTexImage2D(target, level, internalformat, x, y, width, height, border):
    """A 2D image from the framebuffer rectangle at window (x, y) (GL 1.5 3.8.2)."""
    _copy_tex_image(glCopyTexImage2D, C.GL_TEXTURE_2D,
                    (target, level, internalformat, x, y, width, height, border),
                    level, internalformat, x, y, width, height, border)


def _copy_tex_image(func, image_target, args, level, internalformat, x, y, width, height, border):
    """copyteximage: the target (GL_INVALID_ENUM), the level and border (GL_INVALID_VALUE),
    the internal format (GL_INVALID_ENUM: copies take no 1 .. 4), then the size
    (GL_INVALID_VALUE), in that order.  A border of 1 copies the inner rectangle as a
    border-0 image."""
    c = ctx()
    if not _target_level_ok(c, func, args, args[0], level, image_target):
        return
    if border not in (0, 1):
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    base = _COPY_FORMATS.get(internalformat)
    if base is None and internalformat in COMPRESSORS and image_target == C.GL_TEXTURE_2D:
        base = COMPRESSORS[internalformat].base
    if base is None:
        return gl_error(c, C.GL_INVALID_ENUM, func, args)
    if c.fb.read_color is None:
        # glReadBuffer(GL_NONE): no source (GL 3.0 4.3.2; libosmesa6 22.3 itself crashes
        # in glCopyTexImage2D then, so this is glCopyTexSubImage2D's measured error)
        return gl_error(c, C.GL_INVALID_OPERATION, func, args)
    b2 = 2 * border
    if (not _proxy.legal_size(image_target == C.GL_TEXTURE_1D, width, height, border, MAX_TEXTURE_SIZE >> level)
            or (args[0] in FACES and width != height)):
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    x, y, width, height, level = int(x) + border, int(y), int(width) - b2, int(height), int(level)
    if image_target == C.GL_TEXTURE_2D:
        y, height = y + border, height - b2
    obj = state(c).bound(args[0])
    images = obj.face_images(args[0])
    img = images.get(level)
    if (img is None or img.width != width or img.height != height or img.base_format != base
            or internalformat in COMPRESSORS or hasattr(img, "write")):
        # new storage (zeros: llvmpipe clears what it allocates)
        img = _new_image(np.zeros((height, width, 4), np.uint8), internalformat, base)
        _store_level(obj, args[0], level, img)
    else:
        img.internal_format = internalformat
    _changed(c)
    _copy_into(c, img, 0, 0, x, y, width, height)
    _check_gen_mipmap(obj, level, args[0])


def glCopyTexSubImage1D(target, level, xoffset, x, y, width):
    _copy_tex_sub_image(glCopyTexSubImage1D, C.GL_TEXTURE_1D, (target, level, xoffset, x, y, width),
                        level, xoffset, 0, x, y, width, 1)


def glCopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height):
    _copy_tex_sub_image(glCopyTexSubImage2D, C.GL_TEXTURE_2D, (target, level, xoffset, yoffset, x, y, width, height),
                        level, xoffset, yoffset, x, y, width, height)


def _copy_tex_sub_image(func, image_target, args, level, xoffset, yoffset, x, y, width, height):
    c = ctx()
    if not _target_level_ok(c, func, args, args[0], level, image_target):
        return
    img = _sub_image_target(c, func, args, image_target, level, xoffset, yoffset, width, height)
    if img is not None and c.fb.read_color is None:   # glReadBuffer(GL_NONE) (libosmesa6)
        return gl_error(c, C.GL_INVALID_OPERATION, func, args)
    if img is not None:
        _copy_into(c, img, int(xoffset), int(yoffset), int(x), int(y), int(width), int(height))
        _check_gen_mipmap(state(c).bound(args[0]), level, args[0])


# --------------------------------------------------------------------------- mipmap generation
# --------------------------------------------------------------------------- storage
def _store_level(obj, target, level, img):
    """The new image of a level put in place, and whether it lives in the object's storage
    (the pipe resource st_AllocTextureImageBuffer gives it, st_cb_texture.c) or in one of
    its own -- which only glGetTexImage of a compressed level tells apart (Mesa's
    st_GetTexSubImage decodes a level outside the object's storage in software:
    api/compressed.py ``readback``).  2D textures only (the others: always inside)."""
    level = int(level)
    if target is not None:
        obj.face_images(target)[level] = img
    if target != C.GL_TEXTURE_2D:
        return
    if obj.storage is None or obj.storage[2] == 0 or level == 0:
        if not _fits(obj.storage, level, img):
            obj.storage = _guess_storage(obj, level, img)
            for other in obj.images.values():
                other.in_storage = False
    img.in_storage = _fits(obj.storage, level, img)


def _storage_format(img):
    return img.internal_format if getattr(img, "compressed", None) is not None else img.base_format


def _fits(storage, level, img):
    """st_texture_match_image: the level's size and the format of the storage."""
    return (storage is not None and level <= storage[2] and max(storage[0] >> level, 1) == img.width
            and max(storage[1] >> level, 1) == img.height and storage[3] == _storage_format(img))


def _guess_storage(obj, level, img):
    """guess_and_alloc_texture: the level-0 size from the base image when this level is
    its minified size, else from this one doubled (none for a side of 1); every level
    when allocate_full_mipmap says so (a level above 0, GL_GENERATE_MIPMAP, a
    GL_TEXTURE_MAX_LEVEL set above the base, or a mipmap filter other than the default
    GL_NEAREST_MIPMAP_LINEAR), else level 0 only."""
    base = obj.images.get(obj.base_level)
    w0 = h0 = None
    if base is not None and base.width and base.height:
        w0, h0 = base.width << obj.base_level, base.height << obj.base_level
        if (max(w0 >> level, 1), max(h0 >> level, 1)) != (img.width, img.height):
            w0 = h0 = None
    if w0 is None:
        if level and (img.width == 1 or img.height == 1):
            return None
        w0, h0 = img.width << level, img.height << level
    full = (level > 0 or obj.generate_mipmap
            or (obj.max_level < MAX_TEXTURE_LEVELS and obj.max_level - obj.base_level > 0)
            or not (obj.base_level == 0 and obj.max_level == 0)
            and obj.min_filter not in (C.GL_NEAREST, C.GL_LINEAR, C.GL_NEAREST_MIPMAP_LINEAR))
    return w0, h0, max(w0, h0, 1).bit_length() - 1 if full else 0, _storage_format(img)


def _finalize(obj, levels):
    """st_finalize_texture (a draw with the complete texture): every level sampled copied
    into one storage holding them all."""
    base = obj.images[levels[0]]
    last = max(levels[-1], obj.storage[2] if obj.storage else 0)
    obj.storage = (base.width << levels[0], base.height << levels[0], last, _storage_format(base))
    for level in levels:
        obj.images[level].in_storage = True


def _check_gen_mipmap(obj, level, target):
    """teximage.c check_gen_mipmap: with GL_GENERATE_MIPMAP on, a new image for the base
    level (glTexImage*, glTexSubImage*, glCopyTexImage*, glCopyTexSubImage*) regenerates
    the levels below it (of every face of a cube map: Mesa's st_generate_mipmap takes
    the whole texture; measured on libosmesa6, a face's new base image gives the other
    faces their levels too -- here those faces that have a base image)."""
    if obj.generate_mipmap and level == obj.base_level and level < obj.max_level:
        for images in (obj.faces if obj.faces is not None else [obj.face_images(target)]):
            _generate_mipmap(obj, images)


def _generate_mipmap(obj, images):
    """st_generate_mipmap: levels base + 1 .. min(MAX_LEVEL, base + log2 of the larger
    side), each halved (at least 1) from the one above it in the base level's internal
    format (pipeline/texture.py generate_level); nothing for an empty base image.  A
    cube map's levels take the sizes and format of face 0's base image, for every face
    (_mesa_prepare_mipmap_levels sizes them from Image[0][base]; measured on libosmesa6:
    a face of another size, or without a base image, gets face 0's level sizes; the
    texels of a face without a base are zeros here)."""
    base = (obj.faces[0] if obj.faces is not None else images).get(obj.base_level)
    if base is None or base.width == 0 or base.height == 0 or base.depth == 0:
        return
    last = min(obj.max_level, obj.base_level + max(base.width, base.height, base.depth).bit_length() - 1,
               MAX_TEXTURE_LEVELS - 1)
    img = images.get(obj.base_level)
    w, h, d = base.width, base.height, base.depth
    three_d = obj.target == C.GL_TEXTURE_3D
    # a compressed level: Mesa's software path (mipmap.c generate_mipmap_compressed): the
    # base decoded, each level the box filter of the one above *before* its encoding
    halve = getattr(img, "halve", None)
    texels = None if img is None else img.texels
    for level in range(obj.base_level + 1, last + 1):
        w, h, d = max(w // 2, 1), max(h // 2, 1), max(d // 2, 1)
        if img is None:
            texels = np.zeros((d * h, w, 4), np.uint8)
        elif halve is not None:
            texels = halve(texels, w, h)
        elif three_d:       # (the blit through a 3D sampler: generate_level_3d)
            texels = T.generate_level_3d(img.texels, w, h, d, img.depth)
        else:
            texels = T.generate_level(img.texels, w, h)
        new = (_new_image(texels, base.internal_format, base.base_format) if d == 1
               else TextureImage(texels, base.internal_format, base.base_format, d))
        if images is obj.images:
            _store_level(obj, C.GL_TEXTURE_2D if obj.target == C.GL_TEXTURE_2D else None, level, new)
        images[level] = new
        img = None if img is None else images[level]


def glGenerateMipmap(target):
    """glGenerateMipmap (GL 3.0, EXT_framebuffer_object): the levels below the bound
    texture's base level, from it (genmipmap.c: GL_INVALID_ENUM for another target,
    nothing when BASE_LEVEL >= MAX_LEVEL, GL_INVALID_OPERATION without a base image)."""
    c = ctx()
    if not _command(c, glGenerateMipmap, (target,)):
        return
    if target not in _TARGETS:
        return gl_error(c, C.GL_INVALID_ENUM, glGenerateMipmap, (target,))
    obj = state(c).bound(target)
    if obj.base_level >= obj.max_level:
        return
    faces = obj.faces if target == C.GL_TEXTURE_CUBE_MAP else [obj.images]
    base = obj.images.get(obj.base_level)
    if any(images.get(obj.base_level) is None or images[obj.base_level].width != base.width
           or images[obj.base_level].internal_format != base.internal_format for images in faces):
        # (genmipmap.c: a cube map's faces must be "cube complete" at the base level)
        return gl_error(c, C.GL_INVALID_OPERATION, glGenerateMipmap, (target,))
    for images in faces:
        _generate_mipmap(obj, images)
    _changed(c)


glGenerateMipmapEXT = glGenerateMipmap


# --------------------------------------------------------------------------- parameters
def _tex_parameter(func, target, pname, values):
    c = ctx()
    args = (target, pname, values)
    if not _command(c, func, args):
        return
    if target not in _TARGETS:
        return gl_error(c, C.GL_INVALID_ENUM, func, args)
    obj = state(c).bound(target)
    v = values[0]
    if pname == C.GL_TEXTURE_BORDER_COLOR:
        if len(values) < 4:
            return gl_error(c, C.GL_INVALID_ENUM, func, args)
        obj.border_color = np.clip(np.asarray(values[:4], f32), 0.0, 1.0).astype(f32)   # unorm format
    elif pname == C.GL_TEXTURE_PRIORITY:
        obj.priority = f32(min(max(float(v), 0.0), 1.0))
    elif pname in (C.GL_TEXTURE_BASE_LEVEL, C.GL_TEXTURE_MAX_LEVEL):
        if v < 0:                    # texparam.c: negative levels are GL_INVALID_VALUE
            return gl_error(c, C.GL_INVALID_VALUE, func, args)
        setattr(obj, "base_level" if pname == C.GL_TEXTURE_BASE_LEVEL else "max_level", int(v))
    elif pname in _LOD_PARAMS:
        setattr(obj, _LOD_PARAMS[pname], f32(v))
    elif pname == C.GL_GENERATE_MIPMAP:
        obj.generate_mipmap = bool(v)
    elif pname == C.GL_TEXTURE_CUBE_MAP_SEAMLESS:
        # texparam.c: GL_TRUE or GL_FALSE, else GL_INVALID_ENUM, on any target (measured:
        # glTexParameterf of 0.5 sets it: the float rounded)
        flag = math.floor(float(v) + 0.5)
        if flag not in (0, 1):
            return gl_error(c, C.GL_INVALID_ENUM, func, args)
        obj.cube_map_seamless = bool(flag)
    else:
        table = {C.GL_TEXTURE_MIN_FILTER: ("min_filter", _MIN_FILTERS),
                 C.GL_TEXTURE_MAG_FILTER: ("mag_filter", _MAG_FILTERS),
                 C.GL_TEXTURE_WRAP_S: ("wrap_s", tuple(_WRAPS)), C.GL_TEXTURE_WRAP_T: ("wrap_t", tuple(_WRAPS)),
                 C.GL_TEXTURE_WRAP_R: ("wrap_r", tuple(_WRAPS))}
        if pname not in table:
            return gl_error(c, C.GL_INVALID_ENUM, func, args)
        attr, allowed = table[pname]
        if int(v) != v or int(v) not in allowed:
            return gl_error(c, C.GL_INVALID_ENUM, func, args)
        setattr(obj, attr, int(v))
    _changed(c)


def _setters(prefix, impl, color_pname):
    """The f, i, fv and iv entry points of a (target, pname, value) command; the iv form
    maps an integer colour's -2^31..2^31-1 to -1..1 (GL 1.5 2.14.9 table 2.9)."""
    def f(target, pname, param):
        impl(f, target, pname, [param])

    def i(target, pname, param):
        impl(i, target, pname, [param])

    def fv(target, pname, params):
        impl(fv, target, pname, list(as_array(params, np.float64).reshape(-1)))

    def iv(target, pname, params):
        vals = list(as_array(params, np.float64).reshape(-1))
        if pname == color_pname:
            vals = [v / 2147483647.0 for v in vals]
        impl(iv, target, pname, vals)
    for fn, suffix in ((f, "f"), (i, "i"), (fv, "fv"), (iv, "iv")):
        fn.__name__ = fn.__qualname__ = prefix + suffix
    return f, i, fv, iv


glTexParameterf, glTexParameteri, glTexParameterfv, glTexParameteriv = _setters(
    "glTexParameter", _tex_parameter, C.GL_TEXTURE_BORDER_COLOR)


def glTexParameter(target, pname, parameter):
    """PyOpenGL's dispatch on the value: a float to glTexParameterf, an int to
    glTexParameteri, anything else (a sequence) to glTexParameterfv."""
    if isinstance(parameter, float):
        return glTexParameterf(target, pname, parameter)
    if isinstance(parameter, int):
        return glTexParameteri(target, pname, parameter)
    return glTexParameterfv(target, pname, parameter)


def _get_tex_parameter(func, target, pname):
    c = ctx()
    if not outside_begin_end(c, func, (target, pname), changes_state=False):
        return None
    # after an error, the zeros PyOpenGL hands back (the output array it made, unwritten)
    unwritten = np.zeros(4 if pname == C.GL_TEXTURE_BORDER_COLOR else 1)
    if target not in _TARGETS:
        gl_error(c, C.GL_INVALID_ENUM, func, (target, pname))
        return unwritten
    obj = state(c).bound(target)
    table = {C.GL_TEXTURE_MIN_FILTER: lambda: [obj.min_filter], C.GL_TEXTURE_MAG_FILTER: lambda: [obj.mag_filter],
             C.GL_TEXTURE_WRAP_S: lambda: [obj.wrap_s], C.GL_TEXTURE_WRAP_T: lambda: [obj.wrap_t],
             C.GL_TEXTURE_WRAP_R: lambda: [obj.wrap_r],
             C.GL_TEXTURE_BORDER_COLOR: lambda: list(obj.border_color),
             C.GL_TEXTURE_PRIORITY: lambda: [obj.priority], C.GL_TEXTURE_RESIDENT: lambda: [1],
             C.GL_TEXTURE_BASE_LEVEL: lambda: [obj.base_level], C.GL_TEXTURE_MAX_LEVEL: lambda: [obj.max_level],
             C.GL_GENERATE_MIPMAP: lambda: [int(obj.generate_mipmap)],
             C.GL_TEXTURE_CUBE_MAP_SEAMLESS: lambda: [int(obj.cube_map_seamless)]}
    for p, attr in _LOD_PARAMS.items():
        table[p] = lambda attr=attr: [getattr(obj, attr)]
    if pname not in table:
        gl_error(c, C.GL_INVALID_ENUM, func, (target, pname))
        return unwritten
    return np.asarray(table[pname](), np.float64)


def glGetTexParameterfv(target, pname):
    v = _get_tex_parameter(glGetTexParameterfv, target, pname)
    return None if v is None else _query._shape(v.astype(np.float32))


def _integers(v, color):
    """A glGet*iv result: colours map [-1, 1] to the integer range (GL 1.5 6.1.2)."""
    if v is None:
        return None
    if color:
        v = np.clip(np.round(v * 2147483647.0), -2147483648, 2147483647)
    return _query._shape(np.round(v).astype(np.int32))


def glGetTexParameteriv(target, pname):
    return _integers(_get_tex_parameter(glGetTexParameteriv, target, pname), pname == C.GL_TEXTURE_BORDER_COLOR)


def glGetTexLevelParameteriv(target, level, pname):
    return _tex_level_parameter(glGetTexLevelParameteriv, np.int32, target, level, pname)


def glGetTexLevelParameterfv(target, level, pname):
    """The same values as floats (measured: GL_TEXTURE_WIDTH 2 reads 2.0)."""
    return _tex_level_parameter(glGetTexLevelParameterfv, np.float32, target, level, pname)


def _tex_level_parameter(func, dtype, target, level, pname):
    c = ctx()
    args = (target, level, pname)
    if not outside_begin_end(c, func, args, changes_state=False):
        return None
    zero = _query._shape(np.zeros(1, dtype))       # (PyOpenGL's zeroed output after an error)
    if target not in _LEVEL_TARGETS and target not in _proxy.PROXY_TARGETS:
        gl_error(c, C.GL_INVALID_ENUM, func, args)
        return zero
    if not _level_ok(level):
        gl_error(c, C.GL_INVALID_VALUE, func, args)
        return zero
    if target in _proxy.PROXY_TARGETS:
        img = _proxy.images(c, target).get(int(level))
    else:
        img = state(c).bound(target).face_images(target).get(int(level))
    table = {C.GL_TEXTURE_WIDTH: lambda: img.width if img else 0,
             C.GL_TEXTURE_HEIGHT: lambda: img.height if img else 0,
             C.GL_TEXTURE_INTERNAL_FORMAT: lambda: img.internal_format if img else C.GL_RGBA,   # (Mesa)
             C.GL_TEXTURE_DEPTH: lambda: img.depth if img else 0,
             C.GL_TEXTURE_BORDER: lambda: getattr(img, "border", 0),
             C.GL_TEXTURE_COMPRESSED: lambda: int(getattr(img, "compressed", None) is not None
                                                  or getattr(COMPRESSORS.get(getattr(img, "internal_format", None)),
                                                             "compressed", False))}
    if pname == C.GL_TEXTURE_COMPRESSED_IMAGE_SIZE:
        # (of an uncompressed level GL_INVALID_OPERATION, measured: api/compressed.py)
        if getattr(img, "compressed", None) is None:
            gl_error(c, C.GL_INVALID_OPERATION, func, args)
            return zero
        return _query._shape(np.asarray([img.compressed.size], dtype))
    if pname not in table:
        gl_error(c, C.GL_INVALID_ENUM, func, args)
        return zero
    return _query._shape(np.asarray([table[pname]()], dtype))


def glAreTexturesResident(*args):
    """PyOpenGL's forms: (textures), (textures, residences) or (n, textures[, residences]);
    returns the residences array (GLboolean, uint8).  GL: a name 0 or one that is no
    texture is GL_INVALID_VALUE (texobj.c _mesa_AreTexturesResident); Mesa keeps every
    texture resident and then writes nothing.  What PyOpenGL 3.1 returns on Mesa is not
    GL's answer: it fills the array with 1 when its wrapped call's result is true, and
    that result is the residences array (one element: its value, unwritten; several:
    always true) -- measured: [3] reads [0], [3, 4] reads [1, 1], [3, 0] reads [1, 1]
    with the error, a caller's array [5] for [3] reads [1]."""
    if len(args) == 1 or (len(args) == 2 and not isinstance(args[0], (int, np.integer))):
        names, out = args[0], (args[1] if len(args) == 2 else None)
        n = None
    elif len(args) in (2, 3):
        n, names, out = args[0], args[1], (args[2] if len(args) == 3 else None)
    else:
        raise TypeError("Expected 1 to 3 arguments to glAreTexturesResident")
    names = np.asarray(names, np.uint32).reshape(-1)
    n = names.size if n is None else int(n)
    out = np.zeros(max(n, 0), np.uint8) if out is None else np.asarray(out, np.uint8)
    c = ctx()
    call = (n, names)
    if not outside_begin_end(c, glAreTexturesResident, call, changes_state=False):
        return out
    objects = state(c).objects
    if n < 0 or any(int(t) == 0 or int(t) not in objects for t in names[:n]):
        gl_error(c, C.GL_INVALID_VALUE, glAreTexturesResident, call)
    if n >= 2 or (n == 1 and out[0]):
        out[:] = 1
    return out


def glPrioritizeTextures(n, textures, priorities):
    """GL 1.5 3.8.12: each named texture's GL_TEXTURE_PRIORITY, clamped to [0, 1]; names
    that are 0 or no texture are skipped (measured: no error, no texture made); n < 0 is
    GL_INVALID_VALUE (texobj.c _mesa_PrioritizeTextures)."""
    c = ctx()
    args = (n, textures, priorities)
    if not outside_begin_end(c, glPrioritizeTextures, args):
        return
    if n < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glPrioritizeTextures, args)
    names = np.asarray(textures, np.uint32).reshape(-1)[:n]
    values = np.asarray(priorities, np.float32).reshape(-1)[:n]
    objects = state(c).objects
    for t, p in zip(names, values):
        obj = objects.get(int(t)) if t else None
        if obj is not None:
            obj.priority = f32(min(max(float(p), 0.0), 1.0))


glGetTexParameteri = glGetTexParameteriv
glGetTexParameterf = glGetTexParameterfv


# the components of a stored texel glGetTexImage reads, per base format (GL 1.5 table
# 6.1 / Mesa texgetimage.c: luminance and intensity come back in R, with G = B = 0)
_GET_COMPONENTS = {C.GL_RGBA: (0, 1, 2, 3), C.GL_RGB: (0, 1, 2, "1"), C.GL_ALPHA: ("0", "0", "0", 3),
                   C.GL_LUMINANCE: (0, "0", "0", "1"), C.GL_LUMINANCE_ALPHA: (0, "0", "0", 3),
                   C.GL_INTENSITY: (0, "0", "0", "1")}
# the requested format's components (luminance is R: no sum, unlike glReadPixels)
_GET_FORMATS = {C.GL_RGBA: (0, 1, 2, 3), C.GL_RGB: (0, 1, 2), C.GL_BGRA: (2, 1, 0, 3), C.GL_BGR: (2, 1, 0),
                C.GL_RED: (0,), C.GL_GREEN: (1,), C.GL_BLUE: (2,), C.GL_ALPHA: (3,), C.GL_LUMINANCE: (0,),
                C.GL_LUMINANCE_ALPHA: (0, 3)}


def glGetTexImage(target, level, format, type, array=None, outputType=bytes):
    """A level's texels as PyOpenGL returns them: bytes for GL_UNSIGNED_BYTE (rows bottom
    first, packed with alignment 1, which PyOpenGL sets), else an array shaped (width,
    height[, components]) over the same rows; the stored 8-bit values converted as
    Mesa's pack functions convert unorm8 (texgetimage.c get_tex_rgba)."""
    c = ctx()
    args = (target, level, format, type)
    if _pbo.pack_bound(c):     # GL 2.1: into the pack buffer at offset ``array``
        def dims():
            img = state(c).bound(target).images.get(int(level))
            return (0, 0) if img is None else (img.width, img.height, img.depth)   # (3D: pbo.volume_layout)

        def read():
            return _get_tex_image(c, target, level, format, type, args)
        if array is None:
            return _pbo.own_array_with_pack_buffer(c, glGetTexImage, args, read)
        return _pbo.pack_into_buffer(c, glGetTexImage, args, array, dims, _pbo.type_size(type), read)
    r = _get_tex_image(c, target, level, format, type, args)
    if target == C.GL_TEXTURE_3D and r is not None and len(r):
        r = _packed_prefix(c, r, state(c).bound(target).images[int(level)], type)
    img = state(c).bound(target).face_images(target).get(int(level)) \
        if isinstance(r, bytes) and target in _LEVEL_TARGETS else None
    if img is not None and target == C.GL_TEXTURE_3D and outputType is not bytes and r:
        return np.frombuffer(r, np.uint8).reshape(img.width, img.height, img.depth, -1).copy()   # (measured)
    return r if img is None else _query.shaped_output(r, outputType, img.width, img.height)


def _packed_prefix(c, r, img, type):
    """A 3D level laid out through the pack state (GL_PACK_ROW_LENGTH, skips, alignment,
    GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_IMAGES: pbo.volume_layout), cut to the size of
    ``r``: what PyOpenGL's array, allocated for the tightly packed level, receives (on
    libosmesa6 GL writes the rest past its end; measured).  ``r`` unchanged when the state
    packs it tightly."""
    store = c.pack_store
    raw = np.frombuffer(r, np.uint8) if isinstance(r, bytes) else np.ascontiguousarray(r).reshape(-1).view(np.uint8)
    bpp = raw.size // (img.width * img.height * img.depth)
    end = _pbo.volume_layout(store, 1, img.width, img.height, img.depth, bpp)[3]
    if end == raw.size and not store.swap_bytes:
        return r
    out = np.zeros(max(end, raw.size), np.uint8)
    _pbo.pack_volume(store, 1, raw, img.width, img.height, img.depth, _pbo.type_size(type), out)
    out = out[:raw.size]
    return out.tobytes() if isinstance(r, bytes) else out.view(r.dtype).reshape(r.shape)


def _get_tex_image(c, target, level, format, type, args):
    if not outside_begin_end(c, glGetTexImage, args, changes_state=False):
        return None
    if target not in _LEVEL_TARGETS:
        return gl_error(c, C.GL_INVALID_ENUM, glGetTexImage, args)
    if not _level_ok(level):
        return gl_error(c, C.GL_INVALID_VALUE, glGetTexImage, args)
    if format not in _GET_FORMATS or type not in _GET_TYPES:
        return gl_error(c, C.GL_INVALID_ENUM, glGetTexImage, args)
    c.pack_alignment = 1
    img = state(c).bound(target).face_images(target).get(int(level))
    comps = _GET_FORMATS[format]
    if img is None:
        empty = (0, 0, 0) if target == C.GL_TEXTURE_3D else (0, 0)      # (PyOpenGL's, measured)
        return b"" if type == C.GL_UNSIGNED_BYTE else np.zeros(empty + ((len(comps),) if len(comps) > 1 else ()),
                                                                _GET_TYPES[type])
    tex = getattr(img, "readback", img.texels).astype(np.int64)     # (api/compressed.py)
    chans = [tex[..., k] if not isinstance(k, str) else np.full(tex.shape[:2], 255 * int(k), np.int64)
             for k in _GET_COMPONENTS[img.base_format]]
    u8 = np.stack([chans[k] for k in comps], axis=-1)             # (height, width, n)
    if type == C.GL_UNSIGNED_BYTE:
        return u8.astype(np.uint8).tobytes()
    out = _convert_unorm8(u8, type, format)
    # (PyOpenGL sizes the array of a target other than 1D / 2D, a cube map face, with
    # GL_TEXTURE_DEPTH as a third dimension)
    third = (1,) if target in FACES else ((img.depth,) if target == C.GL_TEXTURE_3D else ())
    shape = (img.width, img.height) + third + ((len(comps),) if len(comps) > 1 else ())
    return out.reshape(shape)


def _convert_unorm8(u8, type, format):
    """unorm8 values in another type, as libosmesa6 returns them (texgetimage.c through
    _mesa_format_convert): float as util_format's unorm8 unpack makes it, v * (1/255) in
    float32 (not v / 255: 1 ulp apart for some v); the integer types by replicating the
    bits (v * 257, v * 0x01010101) and halving for the signed ones -- except a luminance
    format in GL_UNSIGNED_INT, which goes through the float: v/255 * 2^32 in float32."""
    f = (u8.astype(np.float32) * (np.float32(1.0) / np.float32(255.0))).astype(np.float32)
    if type == C.GL_FLOAT:
        return f
    if type == C.GL_UNSIGNED_INT and format in (C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA):
        # (1.0 gives 2^32, which the conversion to 32 bits wraps to 0, as on x86)
        return (np.rint((f * np.float32(4294967295.0)).astype(np.float64)).astype(np.int64) & 0xFFFFFFFF).astype(np.uint32)
    wide = u8 * (257 if type in (C.GL_UNSIGNED_SHORT, C.GL_SHORT) else 16843009)
    if type == C.GL_BYTE:
        wide = u8
    if type in (C.GL_BYTE, C.GL_SHORT, C.GL_INT):
        wide = wide >> 1
    return wide.astype(_GET_TYPES[type])


_GET_TYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_BYTE: np.int8, C.GL_UNSIGNED_SHORT: np.uint16,
              C.GL_SHORT: np.int16, C.GL_UNSIGNED_INT: np.uint32, C.GL_INT: np.int32, C.GL_FLOAT: np.float32}


# --------------------------------------------------------------------------- environment
def _tex_env(func, target, pname, values):
    c = ctx()
    args = (target, pname, values)
    if not _command(c, func, args):
        return
    ts = state(c)
    if target == C.GL_TEXTURE_FILTER_CONTROL and pname == C.GL_TEXTURE_LOD_BIAS:
        ts.env_lod_bias = f32(values[0])       # (GL 1.4 3.8.8; texenv.c: not clamped when set)
        return _changed(c)
    if target == C.GL_POINT_SPRITE:
        # texenv.c: GL_COORD_REPLACE only, GL_TRUE or GL_FALSE (else GL_INVALID_VALUE)
        if pname != C.GL_COORD_REPLACE:
            return gl_error(c, C.GL_INVALID_ENUM, func, args)
        if values[0] not in (0, 1):
            return gl_error(c, C.GL_INVALID_VALUE, func, args)
        c.point_coord_replace = bool(values[0])
        return _changed(c)
    if target != C.GL_TEXTURE_ENV:
        return gl_error(c, C.GL_INVALID_ENUM, func, args)
    if _mt.past_coord_units(c):
        return      # texenv.c: no fixed-function unit (_mesa_get_fixedfunc_tex_unit), ignored (measured)
    if pname == C.GL_TEXTURE_ENV_MODE:
        v = values[0]
        if int(v) != v or int(v) not in _ENV_MODES:
            return gl_error(c, C.GL_INVALID_ENUM, func, args)
        ts.env_mode = int(v)
    elif pname == C.GL_TEXTURE_ENV_COLOR:
        if len(values) < 4:
            return gl_error(c, C.GL_INVALID_ENUM, func, args)
        ts.env_color = np.clip(np.asarray(values[:4], f32), 0.0, 1.0).astype(f32)   # texenv.c: EnvColor clamped
    elif _combine.is_pname(pname):
        err = _combine.check(pname, values[0])
        if err is not None:
            return gl_error(c, err, func, args)
        ts.env_combine = {**ts.env_combine, pname: _combine.stored(pname, values[0])}
    else:
        return gl_error(c, C.GL_INVALID_ENUM, func, args)
    _changed(c)


glTexEnvf, glTexEnvi, glTexEnvfv, glTexEnviv = _setters("glTexEnv", _tex_env, C.GL_TEXTURE_ENV_COLOR)


def _get_tex_env(func, target, pname):
    c = ctx()
    if not outside_begin_end(c, func, (target, pname), changes_state=False):
        return None
    ts = state(c)
    if target == C.GL_TEXTURE_FILTER_CONTROL and pname == C.GL_TEXTURE_LOD_BIAS:
        return np.asarray([ts.env_lod_bias], np.float64)
    if target == C.GL_POINT_SPRITE and pname == C.GL_COORD_REPLACE:
        return np.asarray([float(c.point_coord_replace)], np.float64)
    if target != C.GL_TEXTURE_ENV or not (pname in (C.GL_TEXTURE_ENV_MODE, C.GL_TEXTURE_ENV_COLOR)
                                          or _combine.is_pname(pname)):
        return gl_error(c, C.GL_INVALID_ENUM, func, (target, pname))
    if _mt.past_coord_units(c):      # (nothing written: the zeros PyOpenGL's output array holds)
        return np.zeros(4 if pname == C.GL_TEXTURE_ENV_COLOR else 1, np.float64)
    if pname == C.GL_TEXTURE_ENV_MODE:
        return np.asarray([ts.env_mode], np.float64)
    if pname != C.GL_TEXTURE_ENV_COLOR:
        return np.asarray([ts.env_combine[pname]], np.float64)
    return np.asarray(ts.env_color, np.float64)


def glGetTexEnvfv(target, pname):
    v = _get_tex_env(glGetTexEnvfv, target, pname)
    return None if v is None else _query._shape(v.astype(np.float32))


def glGetTexEnviv(target, pname):
    return _integers(_get_tex_env(glGetTexEnviv, target, pname), pname == C.GL_TEXTURE_ENV_COLOR)


# --------------------------------------------------------------------------- attributes
def save_texture_bit(c):
    """What GL_TEXTURE_BIT saves besides the enables (attrib.c: the binding of each
    target, the environment and the bound objects' sampler parameters)."""
    ts = state(c)
    bound = {t: (ts.binding(t), ts.bound(t).params()) for t in _PRIORITY}
    return bound, ts.env_mode, ts.env_color.copy(), ts.env_lod_bias, ts.env_combine


def restore_texture_bit(c, saved):
    ts = state(c)
    bound, mode, color, ts.env_lod_bias, ts.env_combine = saved
    for target, (binding, params) in bound.items():
        if binding == 0 or binding in ts.objects:     # (a texture deleted meanwhile stays deleted)
            ts.bind(target, binding)
            ts.bound(target).set_params(params)
    ts.env_mode, ts.env_color = mode, color
    _changed(c)


_query._GETTERS.update({
    C.GL_TEXTURE_BINDING_2D: lambda c: [state(c).binding_2d],
    C.GL_TEXTURE_BINDING_1D: lambda c: [state(c).binding_1d],
    C.GL_MAX_TEXTURE_SIZE: lambda c: [MAX_TEXTURE_SIZE],
    C.GL_TEXTURE_BINDING_CUBE_MAP: lambda c: [state(c).binding_cube],
    C.GL_MAX_CUBE_MAP_TEXTURE_SIZE: lambda c: [MAX_TEXTURE_SIZE],     # (llvmpipe: the same 16384)
    C.GL_TEXTURE_BINDING_3D: lambda c: [state(c).binding_3d],
    C.GL_MAX_3D_TEXTURE_SIZE: lambda c: [MAX_3D_TEXTURE_SIZE],
})
