"""Pixel transfer (GL 1.5 spec 3.6.5 "Pixel Transfer Operations", 4.3.2, 3.8.1): colour
scale and bias, the colour lookup maps (GL_MAP_COLOR), index shift and offset, the
stencil map (GL_MAP_STENCIL) and depth scale and bias -- the one place every pixel path
(glDrawPixels, glCopyPixels, glReadPixels, glTexImage*/glTexSubImage*/glCopyTex*) takes
them from.  Plain numpy: one vectorised pass per call, no kernel.

``PixelTransferState`` is immutable (glPushAttrib's copy is a snapshot); ``active``
is False when every operation is at its default, and then no caller calls anything here:
the paths run exactly as they do without this module.

Mesa 22.3 (st/mesa + llvmpipe) applies the colour operations in two ways, measured on
libosmesa6 22.3.6 with ramps of all 256 byte values:

* on the CPU (main/pixeltransfer.c _mesa_apply_rgba_transfer_ops, reached from
  _mesa_readpixels and texstore's _mesa_make_temp_float_image): ``c * scale + bias``
  as two float32 operations, clamp to [0, 1], then ``map[round(c * (size - 1))]``
  (half to even); glReadPixels and texture uploads;
* on the GPU (st_cb_drawpixels.c: the glDrawPixels / glCopyPixels fragment shader with
  scale and bias, and st_atom_pixeltransfer.c's 256-texel RGBA8 colour-map texture
  looked up with nearest filtering): the same scale and bias, then texel
  ``floor(c * 256)`` (clamped to 255) whose value is map entry ``texel * size // 256``
  stored as a byte (round half to even) -- for red and green; blue and alpha see
  apply_rgba_gpu.  So a map of 3 or 5 entries does not pick the
  entries the CPU path picks (GL 1.5 3.6.5 says ``round(c * (size - 1))``); sizes that
  are powers of two mostly agree.
A byte colour arrives as ``fl32(u * fl32(1 / 255))`` on both paths (llvmpipe's unorm8
fetch; texstore's UBYTE_TO_FLOAT table has the same values): 256/256 ramp values matched
this and not ``u / 255`` (one division), which missed ties such as 25 * 0.5.
"""
import dataclasses

import numpy as np

f32 = np.float32
_INV255 = f32(1.0) / f32(255.0)

MAX_PIXEL_MAP_TABLE = 256            # Mesa's MAX_PIXEL_MAP_TABLE (config.h)
COLOR_MAP_TEXTURE_SIZE = 256          # st_atom_pixeltransfer.c's colour-map texture


@dataclasses.dataclass(frozen=True)
class PixelTransferState:
    """glPixelTransfer's state (ctx->Pixel's transfer fields, GL 1.5 table 6.17)."""
    map_color: bool = False
    map_stencil: bool = False
    index_shift: int = 0
    index_offset: int = 0
    scale: tuple = (1.0, 1.0, 1.0, 1.0)      # GL_RED/GREEN/BLUE/ALPHA_SCALE, float32 values
    bias: tuple = (0.0, 0.0, 0.0, 0.0)
    depth_scale: float = 1.0
    depth_bias: float = 0.0

    @property
    def scale_or_bias(self):
        return self.scale != (1.0, 1.0, 1.0, 1.0) or self.bias != (0.0, 0.0, 0.0, 0.0)

    @property
    def color_active(self):
        """Do colours change (Mesa's IMAGE_SCALE_BIAS_BIT / IMAGE_MAP_COLOR_BIT)?"""
        return self.map_color or self.scale_or_bias

    @property
    def depth_active(self):
        return self.depth_scale != 1.0 or self.depth_bias != 0.0

    @property
    def stencil_active(self):
        return self.map_stencil or self.index_shift != 0 or self.index_offset != 0


# the maps (GL 1.5 table 3.3): name -> (the value kind, the initial table)
I_TO_I, S_TO_S = 0x0C70, 0x0C71
I_TO_R, I_TO_G, I_TO_B, I_TO_A = 0x0C72, 0x0C73, 0x0C74, 0x0C75
R_TO_R, G_TO_G, B_TO_B, A_TO_A = 0x0C76, 0x0C77, 0x0C78, 0x0C79
MAPS = (I_TO_I, S_TO_S, I_TO_R, I_TO_G, I_TO_B, I_TO_A, R_TO_R, G_TO_G, B_TO_B, A_TO_A)
INDEX_MAPS = (I_TO_I, S_TO_S)                  # values are indices, not clamped colours
POWER_OF_TWO_MAPS = (I_TO_I, S_TO_S, I_TO_R, I_TO_G, I_TO_B, I_TO_A)    # sizes 2^n (3.6.3)
RGBA_MAPS = (R_TO_R, G_TO_G, B_TO_B, A_TO_A)
INDEX_TO_RGBA_MAPS = (I_TO_R, I_TO_G, I_TO_B, I_TO_A)


def initial_maps():
    """Every map holds one entry, 0 (GL 1.5 table 6.18; Mesa init_pixelmaps)."""
    return {m: np.zeros(1, f32) for m in MAPS}


def ubyte_to_float(u):
    """Bytes as both of Mesa's paths read them: fl32(u * fl32(1/255))."""
    return (np.asarray(u).astype(f32) * _INV255).astype(f32)


def _scale_bias(rgba, pt):
    with np.errstate(invalid="ignore", over="ignore"):
        return (rgba * np.asarray(pt.scale, f32)).astype(f32) + np.asarray(pt.bias, f32)


def apply_rgba_cpu(rgba, pt, maps, clamp=True):
    """_mesa_apply_rgba_transfer_ops: (..., 4) float32 RGBA -> RGBA (GL 1.5 3.6.5: scale
    and bias, then each component through its map at round-half-even(c * (size - 1)),
    c clamped: a float of 0.5 into a 2-entry map picks entry 0).  ``clamp``: clamp the
    result to [0, 1] (glReadPixels of GL_FLOAT does not: 1.7 reads 1.7)."""
    out = _scale_bias(rgba, pt)
    if clamp or pt.map_color:
        out = np.clip(out, f32(0), f32(1)).astype(f32)
    if pt.map_color:
        for k, m in enumerate(RGBA_MAPS):
            table = maps[m]
            i = np.rint((out[..., k] * f32(table.size - 1)).astype(f32)).astype(np.int64)
            out[..., k] = table[np.clip(i, 0, table.size - 1)]
    return out


def _texel(c, n):
    """Nearest texel index of coordinate ``c`` in a texture ``n`` wide, clamped to the edge."""
    with np.errstate(invalid="ignore"):
        return np.clip(np.floor((np.nan_to_num(c) * f32(n)).astype(f32)), 0, n - 1).astype(np.int64)


def apply_rgba_gpu(rgba, pt, maps, top_first=False):
    """What st/mesa's glDrawPixels/glCopyPixels shader does to the (height, width, 4)
    image ``rgba`` (its texture): scale and bias, then with GL_MAP_COLOR red and green
    from the colour-map texture (``color_map_texture``) at texel floor(c * 256) (nearest,
    clamped to the edge); then the fragment colour clamp.

    Blue and alpha do *not* go through their maps on llvmpipe: measured, they come out
    as the red and green of the pixel image's own texture sampled (nearest) at
    (s, t) = (blue, alpha) after scale and bias -- the second lookup reads the wrong
    sampler.  (A 256 x 256 image with blue = column, alpha = row passes through
    unchanged whatever the B_TO_B and A_TO_A maps hold.)  ``top_first``: that texture's
    rows run from the top (glCopyPixels' copy of the window, gallium's y-down rows)."""
    out = _scale_bias(rgba, pt)
    if pt.map_color:
        tex = color_map_texture(maps)
        h, w = rgba.shape[:2]
        col, row = _texel(out[..., 2], w), _texel(out[..., 3], h)
        ba = rgba[h - 1 - row if top_first else row, col][..., :2]
        for k in range(2):
            out[..., k] = tex[_texel(out[..., k], COLOR_MAP_TEXTURE_SIZE), k]
        out[..., 2:] = ba
    with np.errstate(invalid="ignore"):
        return np.clip(out, f32(0), f32(1)).astype(f32)


def color_map_texture(maps):
    """st_atom_pixeltransfer.c load_color_map_texture's contents as one row per
    component: texel i holds map entry i * size // 256 as an unsigned byte (float to
    unorm8, round half to even), read back as a float."""
    n = COLOR_MAP_TEXTURE_SIZE
    tex = np.zeros((n, 4), f32)
    i = np.arange(n)
    for k, m in enumerate(RGBA_MAPS):
        table = maps[m]
        tex[:, k] = table[(i * table.size) // n]
    return ubyte_to_float(np.rint(np.clip(tex, 0, 1) * f32(255.0)))


def shift_offset(index, pt):
    """GL 1.5 3.6.5 "Arithmetic on Indices": shifted left by index_shift (right when
    negative), plus index_offset, on integers (Mesa _mesa_shift_and_offset_ci)."""
    index = np.asarray(index, np.int64)
    s = pt.index_shift
    index = index << s if s >= 0 else index >> (-s)
    return index + pt.index_offset


def apply_stencil(index, pt, maps):
    """_mesa_apply_stencil_transfer_ops: shift and offset, then GL_PIXEL_MAP_S_TO_S at
    index & (size - 1) when GL_MAP_STENCIL (the map's values truncated to integers)."""
    index = shift_offset(index, pt)
    if pt.map_stencil:
        table = maps[S_TO_S]
        index = table[index & (table.size - 1)].astype(np.int64)
    return index


def index_to_rgba(index, pt, maps):
    """GL_COLOR_INDEX images in RGBA mode (GL 1.5 3.6.5 "Index Lookup";
    _mesa_map_ci_to_rgba): shift and offset, then the I_TO_R/G/B/A maps at
    index & (size - 1), always (GL_MAP_COLOR does not matter).  Mesa applies no colour
    scale and bias after the lookup (measured: GL_RED_SCALE 0.5 left a texture's red
    as the map gave it)."""
    index = shift_offset(index, pt)
    out = np.empty(index.shape + (4,), f32)
    for k, m in enumerate(INDEX_TO_RGBA_MAPS):
        table = maps[m]
        out[..., k] = table[index & (table.size - 1)]
    return out


def apply_depth(z, pt):
    """_mesa_scale_and_bias_depth: z * depth_scale + depth_bias, clamped to [0, 1]."""
    with np.errstate(invalid="ignore", over="ignore"):
        d = (np.asarray(z, f32) * f32(pt.depth_scale)).astype(f32) + f32(pt.depth_bias)
        return np.clip(d, f32(0), f32(1)).astype(f32)
