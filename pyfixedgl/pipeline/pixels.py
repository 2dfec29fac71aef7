"""Pixel rectangles: the textured quad llvmpipe draws for glBitmap and glDrawPixels.

Mesa's state tracker draws both as a window-aligned quad (st_cb_bitmap.c
draw_bitmap_quad, st_cb_drawpixels.c draw_textured_quad) with a nearest-filtered
texture, a constant depth and the current per-fragment operations.  The quad covers
the pixels whose centres lie in [x0, x1) x [y0, y1) (bottom-left fill rule); each covered
pixel takes one texel (nearest).  With an integral zoom the caller resolves it per column
and per row; with another the quad's two triangles pick it pixel by pixel
(zoomed_texels) and the images are gathered into the destination's shape first, so the
kernel below only walks the rectangle:

* ``cols[i]`` / ``rows[j]``: the texel column / row of destination column i / row j
  (gallium rows, y down), or -1 to skip that column / row;
* bitmap: ``mask[row, col]`` says whether the fragment survives the KIL of the bitmap
  shader; the colour is the constant raster colour;
* drawpixels: every fragment survives and takes ``image[row, col]``.

Colours arrive clamped to [0, 1] (st's colour clamp) as float32; the depth is the
quad's window z (``fl32(fl32(z * 2 - 1) * 0.5) + 0.5``, the viewport of
cso_set_viewport_dims), converted to Z24 by the fragment operations.
"""
import math

import numpy as np
from numba import njit

from . import clip as _clip, fragment, raster, texture
from .arith import fma32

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


def _axis(start, length, zoom, lo, hi, margin=0):
    """Texel index per destination pixel along one axis (GL coordinates, y up for rows).

    The quad spans [start, start + length * zoom) (either order when zoom < 0); pixel p is
    covered when its centre p + 0.5 lies inside (a centre on the low edge is in, on the high
    edge out) and takes texel floor((p + 0.5 - start) / zoom).  Returns (first pixel,
    texel per pixel), the pixels kept to [lo, hi]; ``margin`` more pixels each side."""
    end = start + length * zoom
    a, b = (start, end) if end >= start else (end, start)
    first = int(np.ceil(a - 0.5)) - margin
    last = int(np.ceil(b - 0.5)) - 1 + margin
    first, last = max(first, lo), min(last, hi)     # (the pixels outside are not drawn)
    if last < first:
        return first, np.zeros(0, np.int64)
    p = np.arange(first, last + 1, dtype=np.int64)
    if zoom == 1.0:
        tex = p - int(start)
    else:
        tex = np.floor((p + 0.5 - start) / zoom).astype(np.int64)
    return first, np.clip(tex, 0, length - 1)


_QUAD_TRIS = np.array([[0, 1, 2], [0, 2, 3]], np.int32)    # the fan's triangles (draw's decomposition)
_QUAD_EDGES = np.zeros(2, np.int8)
_NO_PLANES = np.zeros((0, 4), np.float32)


@njit(cache=True, error_model="numpy")
def zoomed_texels(clip, vp_scale, vp_trans, attrs, width, height, x0, top, tcol, trow, held):
    """The texel (tcol, trow) of each pixel of the destination rectangle under a
    non-integer zoom, as llvmpipe picks it: the quad is a fan of two triangles
    (st_draw_quad), clipped to the window by the draw module where it sticks out
    (clip.clip_triangles), each triangle set up as any other
    (raster.setup_triangle_range: fixed-point edges, float attribute planes), its
    normalised texture coordinates interpolated at the pixel (attribs_update_simple) and
    sampled nearest with CLAMP_TO_EDGE (texture._wrap_nearest).  The planes of the two
    triangles round differently, so the texel depends on which one holds the pixel: the
    choice is not separable per axis.  ``held``: the pixels a triangle holds (to the
    fixed-point fill rule: the coverage too), of the rectangle whose top-left pixel is
    (x0, top), gallium rows.  ``clip``: the four vertices' clip positions (w = 1), through
    the window's viewport (draw_llvm's fma, y flipped to gallium rows); ``attrs``: their
    attribute columns, s, t and q where the triangle setup reads them."""
    win = np.zeros((4, 4), np.float32)
    mask = np.zeros(4, np.int32)
    for v in range(4):
        for c in range(3):
            win[v, c] = fma32(clip[v, c], vp_scale[c], vp_trans[c])
        win[v, 3] = np.float32(1.0)
        cx, cy, cw = clip[v, 0], clip[v, 1], clip[v, 3]
        mask[v] = (1 if cx > cw else 0) | (2 if -cw > cx else 0) | (4 if cy > cw else 0) | (8 if -cw > cy else 0)
    tris, _e, _c, vattr, vwin, _f = _clip.clip_triangles(_QUAD_TRIS, _QUAD_EDGES, mask, clip, attrs, win,
                                                         _NO_PLANES, vp_scale, vp_trans, False)
    nt = tris.shape[0]
    planes = np.zeros((nt, 4, 3), np.int64)
    box = np.zeros((nt, 4), np.int64)
    coef = np.zeros((nt, 3, raster.NCOEF), np.float32)
    region = np.array([0, 0, 1 << 20, 1 << 20], np.int64)
    n = raster.setup_triangle_range(vwin, vattr, vattr, False, tris, 0, nt, False, True, False, False,
                                    region, planes, box, coef, raster.NATTR_TEX, np.float32(0.0),
                                    np.float32(0.0))
    for j in range(held.shape[0]):
        Y = top + j
        py = np.float32(Y)
        for i in range(held.shape[1]):
            X = x0 + i
            for k in range(n):
                if min(planes[k, 0, 0] - planes[k, 0, 1] * X + planes[k, 0, 2] * Y,
                       planes[k, 1, 0] - planes[k, 1, 1] * X + planes[k, 1, 2] * Y,
                       planes[k, 2, 0] - planes[k, 2, 1] * X + planes[k, 2, 2] * Y) > 0:
                    s, t = raster._tex_coord_at(
                        np.float32(X), py, coef[k, 0, raster.A_W], coef[k, 1, raster.A_W],
                        coef[k, 2, raster.A_W], coef[k, 0, raster.A_TEX], coef[k, 1, raster.A_TEX],
                        coef[k, 2, raster.A_TEX], coef[k, 0, raster.A_TEX + 1], coef[k, 1, raster.A_TEX + 1],
                        coef[k, 2, raster.A_TEX + 1], coef[k, 0, raster.A_TEX + 2],
                        coef[k, 1, raster.A_TEX + 2], coef[k, 2, raster.A_TEX + 2])
                    tcol[j, i] = texture._wrap_nearest(s, width, texture.WRAP_CLAMP_TO_EDGE, False)
                    trow[j, i] = texture._wrap_nearest(t, height, texture.WRAP_CLAMP_TO_EDGE, False)
                    held[j, i] = True
                    break


def _quad_vertices(fb, x, y, width, height, zoom_x, zoom_y, top_first):
    """The quad of st_cb_drawpixels.c draw_textured_quad: corners x, x + width * zoom (and
    y likewise, in GL rows: st does not flip OSMesa's framebuffer here) in float, to clip
    coordinates as v / fb size * 2 - 1; st_draw_quad's vertex order (x0, y1), (x1, y1),
    (x1, y0), (x0, y0) with texture coordinates 0..1, t = 1 at y1 for glDrawPixels (its
    texture holds the image bottom row first), t = 0 there with ``top_first``
    (st_CopyPixels: invertTex, its texture a blit of the window's rows, top first).
    Checked on libosmesa6: a GL_TRIANGLE_FAN of these vertices through identity matrices,
    textured nearest, draws what glDrawPixels does, pixel for pixel."""
    f32 = np.float32
    gx0, gy0 = f32(x), f32(y)
    gx1 = f32(gx0 + f32(f32(width) * f32(zoom_x)))
    gy1 = f32(gy0 + f32(f32(height) * f32(zoom_y)))

    def ndc(v, size):
        return f32(f32(f32(v / f32(size)) * f32(2.0)) - f32(1.0))

    cx0, cx1, cy0, cy1 = ndc(gx0, fb.width), ndc(gx1, fb.width), ndc(gy0, fb.height), ndc(gy1, fb.height)
    clip = np.array([[cx0, cy1, 0, 1], [cx1, cy1, 0, 1], [cx1, cy0, 0, 1], [cx0, cy0, 0, 1]], np.float32)
    attrs = np.zeros((4, raster.NATTR_TEX - raster.A_COL), np.float32)
    t0, t1 = (0, 1) if top_first else (1, 0)
    attrs[:, raster.A_TEX - raster.A_COL:] = [[0, t0, 1], [1, t0, 1], [1, t1, 1], [0, t1, 1]]
    vp_scale = np.array([fb.width / 2.0, -(fb.height / 2.0), 0.5], np.float32)
    vp_trans = np.array([fb.width / 2.0, fb.height / 2.0, 0.5], np.float32)
    return clip, vp_scale, vp_trans, attrs


def _zoomed_rect(fb, rs, x, y, width, height, zoom_x, zoom_y, top_first):
    """The destination of a pixel rectangle under a non-integer zoom, pixel by pixel:
    (first column, column per column, top gallium row, row per row, texel rows (bottom
    row first) and texel columns per pixel, pixels drawn), the per-pixel images indexed
    by destination column and row; None when nothing is covered.  The
    triangles decide the coverage too: a quad edge on a pixel centre is in or out by the
    24.8 snap of its vertex (glPixelZoom(0.9, 0.3) of 15 rows ends at 100.5000002 in
    float, which llvmpipe leaves out), so the rectangle looked at is a pixel wider each
    side than the float quad."""
    axes = _rect_axes(fb, rs, x, y, width, height, zoom_x, zoom_y, margin=1)
    if axes is None:
        return None
    x0, cols, top, rows = axes
    quad = _quad_vertices(fb, x, y, width, height, zoom_x, zoom_y, top_first)
    tcol = np.zeros((rows.size, cols.size), np.int64)
    trow = np.zeros((rows.size, cols.size), np.int64)
    held = np.zeros((rows.size, cols.size), np.bool_)
    zoomed_texels(*quad, int(width), int(height), x0, top, tcol, trow, held)
    if not held.any():
        return None
    if top_first:
        trow = height - 1 - trow
    return x0, np.arange(cols.size), top, np.arange(rows.size), trow, tcol, held


def _pixel_rect(fb, rs, x, y, width, height, zoom_x, zoom_y, top_first=False):
    """(first column, cols, top row, rows, per-pixel texel map or None): the per-axis
    texel choice for an integral zoom, where the pixel centre never falls on a texel edge
    and floor((p + 0.5 - start) / zoom) is what llvmpipe picks; otherwise _zoomed_rect."""
    if float(zoom_x).is_integer() and float(zoom_y).is_integer():
        axes = _rect_axes(fb, rs, x, y, width, height, zoom_x, zoom_y)
        return None if axes is None else (*axes, None)
    zoomed = _zoomed_rect(fb, rs, x, y, width, height, zoom_x, zoom_y, top_first)
    return None if zoomed is None else (*zoomed[:4], zoomed[4:])


def _rect_axes(fb, rs, x, y, width, height, zoom_x, zoom_y, margin=0):
    """The destination of a pixel rectangle: (first column, texel column per column,
    top gallium row, texel row per row from the top), or None when nothing is covered;
    ``margin``: that many more columns and rows each side."""
    xlo, xhi, ylo, yhi = 0, fb.width - 1, 0, fb.height - 1      # GL coordinates
    if rs.scissor_test:
        sx, sy, sw, sh = (int(v) for v in rs.scissor)
        xlo, xhi = max(xlo, sx), min(xhi, sx + sw - 1)
        ylo, yhi = max(ylo, sy), min(yhi, sy + sh - 1)
    if xlo > xhi or ylo > yhi:
        return None
    x0, cols = _axis(float(x), width, float(zoom_x), xlo, xhi, margin)
    y0, rows = _axis(float(y), height, float(zoom_y), ylo, yhi, margin)
    if cols.size == 0 or rows.size == 0:
        return None
    # GL rows y0 .. y0+n-1 are gallium rows H-1-y0 down to H-n-y0: walk them top first
    return x0, cols, fb.height - 1 - (y0 + rows.size - 1), np.ascontiguousarray(rows[::-1])


def draw_stencil_rect(fb, rs, x, y, width, height, zoom_x, zoom_y, values, writemask, copy=False):
    """Stencil indices (uint8, bottom row first) written at GL window (x, y) through the
    scissor and ``writemask``, nothing else: llvmpipe draws them as a quad whose shader
    exports stencil with the test ALWAYS / REPLACE and no colour or depth writes
    (st_cb_drawpixels.c draw_textured_quad, write_stencil); ``copy``: glCopyPixels' quad
    (as draw_rect's)."""
    if width <= 0 or height <= 0 or not fb.stencil_bits:
        return
    rect = _pixel_rect(fb, rs, x, y, width, height, zoom_x, zoom_y, copy)
    if rect is None:
        return
    x0, cols, top, rows, texels = rect
    ci, ri = cols >= 0, rows >= 0
    dst = fb.stencil[top:top + rows.size, x0:x0 + cols.size]
    write = ri[:, None] & ci[None, :]
    if texels is not None:
        trow, tcol, held = texels
        src = values[trow, tcol]
        write &= held
    else:
        src = values[np.clip(rows, 0, None)][:, np.clip(cols, 0, None)]
    m = np.uint8(int(writemask) & 0xFF)
    dst[write] = (dst[write] & ~m) | (src[write] & m)
    if rs.sample_queries:     # (llvmpipe's quad: every covered fragment passes)
        raster.count_samples(rs, int(write.sum()))


def draw_rect(fb, rs, x, y, width, height, zoom_x, zoom_y, z, mask=None, image=None, const=None,
              zimage=None, copy=False):
    """Draw a ``width`` x ``height`` pixel rectangle with its lower-left corner at GL window
    (x, y).  ``mask``/``image``/``zimage`` rows are bottom row first, as GL images are;
    ``zimage``: a window z per pixel instead of ``z`` (glCopyPixels of depth); ``copy``:
    glCopyPixels' quad (its texture coordinates run top down)."""
    if width <= 0 or height <= 0:
        return
    if not all(math.isfinite(float(v)) for v in (x, y, zoom_x, zoom_y)):
        return        # a NaN or infinite corner or zoom covers no pixel centre (robustness)
    rect = _pixel_rect(fb, rs, x, y, width, height, zoom_x, zoom_y, copy)
    if rect is None:
        return
    x0, cols, top, rows, texels = rect
    if texels is not None:
        # a texel per pixel: the images gathered into the destination's shape, walked one
        # to one by the same kernel, the pixels no triangle holds masked off
        trow, tcol, held = texels
        image = None if image is None else np.asarray(image)[trow, tcol]
        zimage = None if zimage is None else np.asarray(zimage)[trow, tcol]
        mask = held if mask is None else np.asarray(mask)[trow, tcol] & held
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
    stages = (bool(rs.alpha_test), rs.depth_bits if rs.depth_test else 0, bool(rs.blend), rs.stencil is not None,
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
