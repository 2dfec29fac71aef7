"""Pixel rectangles: the textured quad llvmpipe draws for glBitmap and glDrawPixels.

Mesa's state tracker draws both as a window-aligned quad (st_cb_bitmap.c
draw_bitmap_quad, st_cb_drawpixels.c draw_textured_quad) with a nearest-filtered
texture, a constant depth and the current per-fragment operations.  The quad covers
the pixels whose centres lie in [x0, x1) x [y0, y1) (bottom-left fill rule); each covered
pixel takes one texel (nearest), which the caller resolves per column and per row, so
the kernel below only walks the rectangle:

* ``cols[i]`` / ``rows[j]``: the texel column / row of destination column i / row j
  (gallium rows, y down), or -1 when that column / row is outside the draw region;
* bitmap: ``mask[row, col]`` says whether the fragment survives the KIL of the bitmap
  shader; the colour is the constant raster colour;
* drawpixels: every fragment survives and takes ``image[row, col]``.

Colours arrive clamped to [0, 1] (st's colour clamp) as float32; the depth is the
quad's window z (``fl32(fl32(z * 2 - 1) * 0.5) + 0.5``, the viewport of
cso_set_viewport_dims), converted to Z24 by the fragment operations.
"""
import numpy as np
from numba import njit

from . import fragment, raster

@njit(cache=True, error_model="numpy")
def rect_fragments(alpha_test, depth_test, blend, stencil_test, logic, color, depth, x0, y0, cols, rows,
                   mask, image, const, use_image, masked, z, zimage, use_zimage, depth_func, depth_write,
                   alpha_func, alpha_ref, blendp, cmask, stencil, sten, lmask):
    """The fragments of one rectangle through the per-fragment operations.  The stages
    that are on (``alpha_test`` ... ``logic``) are read at run time: one kernel serves
    every state.  (It was compiled per combination of them, 10-25 s each, for a loop
    that cannot vectorise anyway: its fragments are skipped one by one.)  Returns how
    many fragments passed (for an occlusion query)."""
    passed = 0
    for j in range(rows.size):
        ty = rows[j]
        if ty < 0:
            continue
        Y = y0 + j
        for i in range(cols.size):
            tx = cols[i]
            if tx < 0:
                continue
            if use_image:
                if masked and not mask[ty, tx]:
                    continue
                r, g, b, a = image[ty, tx, 0], image[ty, tx, 1], image[ty, tx, 2], image[ty, tx, 3]
            else:
                if not mask[ty, tx]:
                    continue
                r, g, b, a = const[0], const[1], const[2], const[3]
            fz = zimage[ty, tx] if use_zimage else z
            passed += fragment.fragment_op(alpha_test, depth_test, blend, color, depth, x0 + i, Y,
                                 r, g, b, a, fz, depth_func, depth_write, alpha_func,
                                 alpha_ref, blendp, cmask, stencil_test, stencil, sten,
                                 logic, lmask)
    return passed


def quad_depth(z):
    """Window z of the quad: st converts the raster z to NDC (``z * 2.0f - 1.0f``) and the
    viewport of cso_set_viewport_dims maps it back (scale 0.5, translate 0.5)."""
    f32 = np.float32
    zn = f32(f32(f32(z) * f32(2.0)) - f32(1.0))
    return f32(f32(zn * f32(0.5)) + f32(0.5))


def _axis(start, length, zoom, lo, hi):
    """Texel index per destination pixel along one axis (GL coordinates, y up for rows).

    The quad spans [start, start + length * zoom) (either order when zoom < 0); pixel p is
    covered when its centre p + 0.5 lies inside (a centre on the low edge is in, on the high
    edge out) and takes texel floor((p + 0.5 - start) / zoom).  Returns (first pixel,
    texel per pixel with -1 outside [lo, hi])."""
    end = start + length * zoom
    a, b = (start, end) if end >= start else (end, start)
    first = int(np.ceil(a - 0.5))
    last = int(np.ceil(b - 0.5)) - 1
    if last < first:
        return first, np.zeros(0, np.int64)
    p = np.arange(first, last + 1, dtype=np.int64)
    if zoom == 1.0:
        tex = p - int(start)
    else:
        tex = np.floor((p + 0.5 - start) / zoom).astype(np.int64)
    tex = np.clip(tex, 0, length - 1)
    tex[(p < lo) | (p > hi)] = -1
    return first, tex


def _rect_axes(fb, rs, x, y, width, height, zoom_x, zoom_y):
    """The destination of a pixel rectangle: (first column, texel column per column,
    top gallium row, texel row per row from the top), or None when nothing is covered."""
    xlo, xhi, ylo, yhi = 0, fb.width - 1, 0, fb.height - 1      # GL coordinates
    if rs.scissor_test:
        sx, sy, sw, sh = (int(v) for v in rs.scissor)
        xlo, xhi = max(xlo, sx), min(xhi, sx + sw - 1)
        ylo, yhi = max(ylo, sy), min(yhi, sy + sh - 1)
    if xlo > xhi or ylo > yhi:
        return None
    x0, cols = _axis(float(x), width, float(zoom_x), xlo, xhi)
    y0, rows = _axis(float(y), height, float(zoom_y), ylo, yhi)
    if cols.size == 0 or rows.size == 0:
        return None
    # GL rows y0 .. y0+n-1 are gallium rows H-1-y0 down to H-n-y0: walk them top first
    return x0, cols, fb.height - 1 - (y0 + rows.size - 1), np.ascontiguousarray(rows[::-1])


def draw_stencil_rect(fb, rs, x, y, width, height, zoom_x, zoom_y, values, writemask):
    """Stencil indices (uint8, bottom row first) written at GL window (x, y) through the
    scissor and ``writemask``, nothing else: llvmpipe draws them as a quad whose shader
    exports stencil with the test ALWAYS / REPLACE and no colour or depth writes
    (st_cb_drawpixels.c draw_textured_quad, write_stencil)."""
    if width <= 0 or height <= 0 or not fb.stencil_bits:
        return
    axes = _rect_axes(fb, rs, x, y, width, height, zoom_x, zoom_y)
    if axes is None:
        return
    x0, cols, top, rows = axes
    ci, ri = cols >= 0, rows >= 0
    dst = fb.stencil[top:top + rows.size, x0:x0 + cols.size]
    src = values[np.clip(rows, 0, None)][:, np.clip(cols, 0, None)]
    write = ri[:, None] & ci[None, :]
    m = np.uint8(int(writemask) & 0xFF)
    dst[write] = (dst[write] & ~m) | (src[write] & m)
    if rs.sample_queries:     # (llvmpipe's quad: every covered fragment passes)
        raster.count_samples(rs, int(write.sum()))


def draw_rect(fb, rs, x, y, width, height, zoom_x, zoom_y, z, mask=None, image=None, const=None,
              zimage=None):
    """Draw a ``width`` x ``height`` pixel rectangle with its lower-left corner at GL window
    (x, y).  ``mask``/``image``/``zimage`` rows are bottom row first, as GL images are;
    ``zimage``: a window z per pixel instead of ``z`` (glCopyPixels of depth)."""
    if width <= 0 or height <= 0:
        return
    axes = _rect_axes(fb, rs, x, y, width, height, zoom_x, zoom_y)
    if axes is None:
        return
    x0, cols, top, rows = axes
    use_image = image is not None
    if use_image:
        image = np.ascontiguousarray(image, np.float32)
        # (glCopyPixels: ``mask`` false where the source lies outside the window)
        masked = mask is not None
        mask = np.ascontiguousarray(mask, np.bool_) if masked else np.zeros((1, 1), np.bool_)
        const = np.zeros(4, np.float32)
    else:
        masked = True
        mask = np.ascontiguousarray(mask, np.bool_)
        image = np.zeros((1, 1, 4), np.float32)
        const = np.ascontiguousarray(const, np.float32)
    use_zimage = zimage is not None
    zimage = np.ascontiguousarray(zimage, np.float32) if use_zimage else np.zeros((1, 1), np.float32)
    stages = (bool(rs.alpha_test), bool(rs.depth_test), bool(rs.blend), rs.stencil is not None,
              rs.logic_op is not None)
    rest = (fb.depth, x0, top, cols, rows, mask, image, const, use_image, masked,
            quad_depth(z), zimage, use_zimage,
            int(rs.depth_func), bool(rs.depth_mask), int(rs.alpha_func), np.float32(rs.alpha_ref),
            fragment.blend_params(rs), np.array(rs.color_mask, np.bool_),
            *raster.stencil_buffers(fb, rs), raster.logic_masks(rs))
    counted = []

    def draw():
        n = rect_fragments(*stages, fb.color, *rest)
        if rs.sample_queries and not counted:    # (counted in the first draw buffer only)
            counted.append(n)
            raster.count_samples(rs, n)
    fb.each_draw_buffer(draw)
