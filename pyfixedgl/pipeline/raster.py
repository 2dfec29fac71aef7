"""Rasterisation as llvmpipe does it: fixed-point setup, edge planes, the bottom-left fill
rule, setup coefficients and per-pixel fma interpolation (Mesa reference sections 6-8).

Every primitive (triangle, line, point) becomes one *raster record*:
* ``planes[k, i] = (c, dcdx, dcdy)`` for 4 edge planes (int64, dcdx/dcdy scaled by
  FIXED_ONE): pixel (X, Y) (gallium coordinates, y down) is inside when
  ``c - dcdx*X + dcdy*Y > 0`` for every plane (lp_rast_tri_tmp.h: mask on ``c - 1 >= 0``);
  a triangle's 4th plane is always true;
* ``box[k] = (x0, y0, x1, y1)``: llvmpipe's inclusive bounding box, intersected with the
  draw region (framebuffer and scissor);
* ``coef[k, j, a]``: a0 / dadx / dady of attribute ``a`` in ATTR order: z, w (= 1/w_clip),
  primary rgba, secondary rgb, fog coordinate, and for a textured draw the texture
  coordinates s, t, q (then r for a cube map); with glPolygonOffset, ``coef[k, 0, A_ZOFF]`` the triangle's offset. Perspective attributes are premultiplied by w
  (lp_state_setup.c ``apply_perspective_corr``); flat ones are constants.  The fog
  coordinate is a generic varying: perspective even when the colours are flat.

Setup runs in Numba kernels over the whole batch; shading runs in one kernel per state key
(``_shade_kernel``), looping primitives in order for every pixel of a band of rows.
"""
import numpy as np
from numba import njit

from .. import _vector_width
from . import compile_ahead, fragment, smooth, texture, threads
from .arith import fma32

FIXED_ORDER = 8
FIXED_ONE = 1 << FIXED_ORDER
NATTR = 10                     # z, w, r, g, b, a, sr, sg, sb, fog
NATTR_TEX = 13                 # ... and s, t, q when texturing (the colour array has 11 columns)
A_Z, A_W, A_COL, A_FOG, A_TEX = 0, 1, 2, 9, 10
A_TEX_R = NATTR_TEX            # ... and r after them for a cube map (TextureStage.ncoords 4)
A_AA = NATTR_TEX + 1           # 4 more for an antialiased point's or line's quad (pipeline/smooth.py)
A_ZOFF = A_AA + 4              # coef[k, 0, A_ZOFF]: a triangle's polygon offset (not interpolated)
NCOEF = A_ZOFF + 1
# a draw with several texture units (api/multitexture.py MultiStage): coordinate slot 0's
# s, t, q at A_TEX and its r at A_TEX_R, the aa and offset slots as they are, and slot
# j >= 1's s, t, q, r from A_UNITS + UNIT_COORDS * (j - 1) (the records then have that
# many more coefficients; r is read only for a cube map)
A_UNITS = NCOEF
UNIT_COORDS = 4
_ALWAYS_PLANE = (1, 0, 0)      # c = 1, no gradient: always inside
_EMPTY_BOX = np.array([1, 1, 0, 0], np.int64)   # x0 > x1: no pixel (what the shading loop skips)
FILL_TAIL_MAX = 1 << 14        # a parallel setup's unused records filled with empty boxes (at most)

_HALF = np.float32(0.5)
_F0 = np.float32(0.0)
_F1 = np.float32(1.0)
_F256 = np.float32(FIXED_ONE)


# ---------------------------------------------------------------------------------------
# float32 helpers with llvmpipe's rounding
# ---------------------------------------------------------------------------------------

@njit(cache=True, error_model="numpy")
def snap_rne(v):
    """lp_setup_tri.c calc_fixed_position (SSE): cvtps2dq((v - 0.5f) * 256), round half even."""
    return np.int64(np.rint(np.float32(np.float32(v - _HALF) * _F256)))


@njit(cache=True, error_model="numpy")
def util_iround(f):
    """u_math.h util_iround on x86-64: (int)(f + 0.5f), half away from zero, float add."""
    if f >= _F0:
        return np.int64(np.float32(f + _HALF))     # int() truncates toward zero
    return np.int64(np.float32(f - _HALF))


@njit(cache=True, error_model="numpy")
def subpixel_snap(v):
    """lp_setup_line.c / lp_setup_point.c subpixel_snap: util_iround(FIXED_ONE * v)."""
    return util_iround(np.float32(_F256 * v))


@njit(cache=True, error_model="numpy")
def set_plane(planes, k, i, x0, y0, x1, y1):
    """One edge plane from fixed-point (x0, y0) to (x1, y1), with the bottom-left fill
    rule bias (lp_setup_tri.c do_triangle_ccw, bottom_edge_rule = 1)."""
    dcdx = y0 - y1
    dcdy = x0 - x1
    c = dcdx * x0 - dcdy * y0
    if dcdx < 0 or (dcdx == 0 and dcdy < 0):
        c += 1
    planes[k, i, 0] = c
    planes[k, i, 1] = dcdx << FIXED_ORDER
    planes[k, i, 2] = dcdy << FIXED_ORDER


@njit(cache=True, error_model="numpy")
def set_box(box, k, x0, y0, x1, y1, region):
    """Intersect the inclusive bbox with the draw region; False when nothing is left."""
    box[k, 0] = max(x0, region[0])
    box[k, 1] = max(y0, region[1])
    box[k, 2] = min(x1, region[2])
    box[k, 3] = min(y1, region[3])
    return box[k, 0] <= box[k, 2] and box[k, 1] <= box[k, 3]


# ---------------------------------------------------------------------------------------
# triangles (lp_setup_tri.c, lp_state_setup.c)
# ---------------------------------------------------------------------------------------

@njit(cache=True, error_model="numpy", inline="always")
def vertex_attr(win, col, v, j):
    """Attribute j of vertex v in ATTR order (colours not yet premultiplied)."""
    if j == A_Z:
        return win[v, 2]
    if j == A_W:
        return win[v, 3]
    return col[v, j - A_COL]


def offset_units(units, depth_bits=24):
    """The units term of a polygon offset: ``(float)(units * mrd * 2)``, in double
    (lp_state_setup.c lp_make_setup_variant_key, draw_pipe_offset.c), mrd the depth
    buffer's minimum resolvable depth 1 / (2^bits - 1) (u_format.c
    util_get_depth_format_mrd: Z24's without a depth buffer)."""
    mrd = 1.0 / (2.0 ** (depth_bits or 24) - 1.0)
    return np.float32(float(np.float32(units)) * mrd * 2)


@njit(cache=True, error_model="numpy", inline="always")
def max_slope_offset(dx01, dy01, dz01, dx20, dy20, dz20, ooa, scale, units):
    """The polygon offset of a triangle (GL 1.5 3.5.5: m * factor + r * units) as
    llvmpipe's setup computes it (lp_state_setup.c lp_do_offset_tri), in float32:
    dz/dx and dz/dy from the cross product of the edges, times 1/area, their larger
    (an unordered compare: a NaN slope picks dz/dx) times the factor, plus the units term."""
    dzdx = abs(np.float32(np.float32(np.float32(dz20 * dy01) - np.float32(dy20 * dz01)) * ooa))
    dzdy = abs(np.float32(np.float32(np.float32(dx20 * dz01) - np.float32(dz20 * dx01)) * ooa))
    m = dzdx if not (dzdx <= dzdy) else dzdy
    return np.float32(units + np.float32(m * scale))


@njit(cache=True, error_model="numpy", inline="always")
def triangle_coefs(win, col, v0, v1, v2, flat, coef, k, na, offset_scale, offset_units):
    """lp_state_setup.c init_args / calc_coef4: float positions, separate mul/sub/add;
    colours perspective (premultiplied by w) or, when flat, constants of v2.  Only the
    first ``na`` attributes are set up (the shading kernel reads no others: no secondary
    colour without separate specular, no fog coordinate without fog).  Inlined, reading
    the vertex arrays directly: a helper call per vertex, or a scratch array, cost more
    than the arithmetic."""
    x0c = np.float32(win[v0, 0] - _HALF)
    y0c = np.float32(win[v0, 1] - _HALF)
    dx01 = np.float32(win[v0, 0] - win[v1, 0])
    dy01 = np.float32(win[v0, 1] - win[v1, 1])
    dx20 = np.float32(win[v2, 0] - win[v0, 0])
    dy20 = np.float32(win[v2, 1] - win[v0, 1])
    ooa = np.float32(_F1 / np.float32(np.float32(dx01 * dy20) - np.float32(dy01 * dx20)))
    dx20o, dy20o = np.float32(dx20 * ooa), np.float32(dy20 * ooa)
    dx01o, dy01o = np.float32(dx01 * ooa), np.float32(dy01 * ooa)
    w0, w1, w2 = win[v0, 3], win[v1, 3], win[v2, 3]
    if offset_scale != _F0 or offset_units != _F0:
        # glPolygonOffset: llvmpipe 22.3 adds the triangle's offset to each fragment's
        # interpolated z (the plane stays the unmoved one's: checked on libosmesa6, where
        # moving the vertices instead misses by one Z24 step at some pixels)
        coef[k, 0, A_ZOFF] = max_slope_offset(dx01, dy01, np.float32(win[v0, 2] - win[v1, 2]), dx20, dy20,
                                              np.float32(win[v2, 2] - win[v0, 2]), ooa, offset_scale,
                                              offset_units)
    for j in range(na):
        if j == A_ZOFF:
            continue          # (the offset, not an attribute: a multi-unit draw's na passes it)
        if flat and A_COL <= j < A_FOG:
            coef[k, 0, j] = vertex_attr(win, col, v2, j)
            coef[k, 1, j] = _F0
            coef[k, 2, j] = _F0
            continue
        a0, a1, a2 = vertex_attr(win, col, v0, j), vertex_attr(win, col, v1, j), vertex_attr(win, col, v2, j)
        if j >= A_COL:   # apply_perspective_corr
            a0 = np.float32(a0 * w0)
            a1 = np.float32(a1 * w1)
            a2 = np.float32(a2 * w2)
        da01 = np.float32(a0 - a1)
        da20 = np.float32(a2 - a0)
        dadx = np.float32(np.float32(da01 * dy20o) - np.float32(da20 * dy01o))
        dady = np.float32(np.float32(da20 * dx01o) - np.float32(da01 * dx20o))
        coef[k, 0, j] = np.float32(a0 - np.float32(np.float32(dadx * x0c) + np.float32(dady * y0c)))
        coef[k, 1, j] = dadx
        coef[k, 2, j] = dady


@njit(cache=True, error_model="numpy")
def misses_all_pixels(planes, box, k):
    """True when triangle record k's box holds one or two pixels (its corners) and
    neither is inside the three edges (the shading kernel's exact test, c - dcdx*X +
    dcdy*Y > 0), so dropping the record changes no pixel.  Sub-pixel triangles whose box
    holds a pixel centre mostly miss it (61 % of those of a 1M-triangle sphere): they
    then cost no coefficient setup and no shading."""
    if (box[k, 2] - box[k, 0]) + (box[k, 3] - box[k, 1]) > 1:
        return False
    for corner in range(2):
        X, Y = box[k, 2 * corner], box[k, 2 * corner + 1]
        if min(planes[k, 0, 0] - planes[k, 0, 1] * X + planes[k, 0, 2] * Y,
               planes[k, 1, 0] - planes[k, 1, 1] * X + planes[k, 1, 2] * Y,
               planes[k, 2, 0] - planes[k, 2, 1] * X + planes[k, 2, 2] * Y) > 0:
            return False
    return True


@njit(cache=True, error_model="numpy", nogil=True)
def setup_triangle_range(win, col, bcol, two_side, tris, t0, t1, flat, front_ccw, cull_front,
                         cull_back, region, planes, box, coef, na, offset_scale, offset_units):
    """lp_setup_tri.c triangle_both/ccw/cw for triangles t0 .. t1 - 1: area sign in 24.8
    fixed point, zero area dropped, CW reordered to (v1, v0, v2), facing/culling from that
    sign, two-sided colour chosen by it (lp_state_setup.c lp_twoside).  The records of
    the triangles that draw something go to t0, t0 + 1, ... (returns how many).
    (One loop with the setup written out: as an inlined per-triangle helper returning
    early, Numba's code was half as fast.)"""
    n = 0
    for t in range(t0, t1):
        slot = t0 + n
        v0, v1, v2 = tris[t, 0], tris[t, 1], tris[t, 2]
        x0, y0 = snap_rne(win[v0, 0]), snap_rne(win[v0, 1])
        x1, y1 = snap_rne(win[v1, 0]), snap_rne(win[v1, 1])
        x2, y2 = snap_rne(win[v2, 0]), snap_rne(win[v2, 1])
        area = (x0 - x1) * (y2 - y0) - (x2 - x0) * (y0 - y1)
        if area == 0:
            continue
        front = front_ccw if area > 0 else not front_ccw
        if (front and cull_front) or (not front and cull_back):
            continue
        if area < 0:   # rotate_fixed_position_01: last-vertex convention keeps v2
            v0, v1 = v1, v0
            x0, y0, x1, y1 = x1, y1, x0, y0
        # llvmpipe's box (lp_setup_tri.c: x0 = minx >> 8, y0 = (miny + 1) >> 8, x1 =
        # (maxx - 1) >> 8, y1 = maxy >> 8) with its left and top sides moved in to the
        # first pixel centre (X * 256 in 24.8) not left of / above every vertex: a centre
        # outside the triangle has an edge value below zero, which no fill-rule bias
        # brings above it, so llvmpipe draws no pixel there either.  A sub-pixel triangle
        # between pixel centres then has an empty box and costs no plane or coefficient
        # setup and no shading (a third of a 1M-triangle sphere's front faces).
        if not set_box(box, slot, (min(x0, x1, x2) + FIXED_ONE - 1) >> FIXED_ORDER,
                       (min(y0, y1, y2) + FIXED_ONE - 1) >> FIXED_ORDER,
                       (max(x0, x1, x2) - 1) >> FIXED_ORDER, max(y0, y1, y2) >> FIXED_ORDER, region):
            continue
        set_plane(planes, slot, 0, x0, y0, x1, y1)
        set_plane(planes, slot, 1, x1, y1, x2, y2)
        set_plane(planes, slot, 2, x2, y2, x0, y0)
        if misses_all_pixels(planes, box, slot):
            continue
        planes[slot, 3, 0], planes[slot, 3, 1], planes[slot, 3, 2] = _ALWAYS_PLANE
        triangle_coefs(win, bcol if (two_side and not front) else col, v0, v1, v2, flat, coef, slot, na,
                       offset_scale, offset_units)
        n += 1
    return n


# ---------------------------------------------------------------------------------------
# lines (lp_setup_line.c try_setup_line, non-rectangular: no MSAA, no line smooth)
# ---------------------------------------------------------------------------------------

@njit(cache=True, error_model="numpy")
def fracf(f):
    return np.float32(f - np.float32(np.floor(f)))


@njit(cache=True, error_model="numpy")
def sign(x):
    return x >= _F0


@njit(cache=True, error_model="numpy")
def diamond_x_major(dx, dy, x1diff, y1diff, x2diff, y2diff, p1y, p2y):
    """Diamond-exit tests of an x-major line's start and end (try_setup_line)."""
    dydx = np.float32(dy / dx)
    if abs(x1diff) + abs(y1diff) < _HALF:
        draw_start = True
    elif sign(x1diff) == sign(-dx):
        draw_start = False
    elif sign(-y1diff) != sign(dy):
        draw_start = True
    else:
        t = np.float32(fracf(p1y) + np.float32(x1diff * dydx))
        draw_start = _F0 < t < _F1
    if abs(x2diff) + abs(y2diff) < _HALF:
        draw_end = False
    elif sign(x2diff) != sign(-dx):
        draw_end = False
    elif sign(-y2diff) == sign(dy):
        draw_end = True
    else:
        t = np.float32(fracf(p2y) + np.float32(x2diff * dydx))
        draw_end = _F0 < t < _F1
    return draw_start, draw_end


@njit(cache=True, error_model="numpy")
def diamond_y_major(dx, dy, x1diff, y1diff, x2diff, y2diff, p1x, p2x):
    """Diamond-exit tests of a y-major line (note the end test's ``>= 0``)."""
    dxdy = np.float32(dx / dy)
    if abs(x1diff) + abs(y1diff) < _HALF:
        draw_start = True
    elif sign(-y1diff) == sign(dy):
        draw_start = False
    elif sign(x1diff) != sign(-dx):
        draw_start = True
    else:
        t = np.float32(fracf(p1x) + np.float32(y1diff * dxdy))
        draw_start = _F0 < t < _F1
    if abs(x2diff) + abs(y2diff) < _HALF:
        draw_end = False
    elif sign(-y2diff) != sign(dy):
        draw_end = False
    elif sign(x2diff) == sign(-dx):
        draw_end = True
    else:
        t = np.float32(fracf(p2x) + np.float32(y2diff * dxdy))
        draw_end = _F0 <= t < _F1
    return draw_start, draw_end


@njit(cache=True, error_model="numpy")
def line_corners(win, v1, v2, fixed_width, xs, ys):
    """Fixed-point corners of the line parallelogram; returns (info_dx, info_dy), the
    interpolation direction after the 'preferred wide-lines formula'."""
    p1x, p1y, p2x, p2y = win[v1, 0], win[v1, 1], win[v2, 0], win[v2, 1]
    dx = np.float32(p1x - p2x)
    dy = np.float32(p1y - p2y)
    x1diff = np.float32(np.float32(p1x - np.float32(np.floor(p1x))) - _HALF)
    y1diff = np.float32(np.float32(p1y - np.float32(np.floor(p1y))) - _HALF)
    x2diff = np.float32(np.float32(p2x - np.float32(np.floor(p2x))) - _HALF)
    y2diff = np.float32(np.float32(p2y - np.float32(np.floor(p2y))) - _HALF)
    xo = yo = xo_end = yo_end = _F0
    half_w = fixed_width // 2
    if abs(dx) >= abs(dy):   # x-major
        dydx = np.float32(dy / dx)
        if y2diff == -_HALF and dy < _F0:
            y2diff = _HALF
        draw_start, draw_end = diamond_x_major(dx, dy, x1diff, y1diff, x2diff, y2diff, p1y, p2y)
        info_dx, info_dy = np.float32(dx * np.float32(_F1 + np.float32(dydx * dydx))), _F0
        if dx < _F0:
            p1x, p1y, p2x, p2y = p2x, p2y, p1x, p1y
            if (x1diff <= _F0) != draw_start:
                xo_end = np.float32(-x1diff - _HALF)
                yo_end = np.float32(xo_end * dydx)
            if (x2diff > _F0) != draw_end:
                xo = np.float32(-x2diff - _HALF)
                yo = np.float32(xo * dydx)
        else:
            if (x1diff > _F0) != draw_start:
                xo = np.float32(-x1diff + _HALF)
                yo = np.float32(xo * dydx)
            if (x2diff <= _F0) != draw_end:
                xo_end = np.float32(-x2diff + _HALF)
                yo_end = np.float32(xo_end * dydx)
        wx, wy = 0, half_w
    else:                    # y-major
        dxdy = np.float32(dx / dy)
        if x2diff == -_HALF and dx < _F0:
            x2diff = _HALF
        draw_start, draw_end = diamond_y_major(dx, dy, x1diff, y1diff, x2diff, y2diff, p1x, p2x)
        info_dx, info_dy = _F0, np.float32(dy * np.float32(_F1 + np.float32(dxdy * dxdy)))
        if dy > _F0:
            p1x, p1y, p2x, p2y = p2x, p2y, p1x, p1y
            if (y1diff >= _F0) != draw_start:     # bottom_edge_rule
                yo_end = np.float32(-y1diff + _HALF)
                xo_end = np.float32(yo_end * dxdy)
            if (y2diff < _F0) != draw_end:
                yo = np.float32(-y2diff + _HALF)
                xo = np.float32(yo * dxdy)
        else:
            if (y1diff < _F0) != draw_start:
                yo = np.float32(-y1diff - _HALF)
                xo = np.float32(yo * dxdy)
            if (y2diff >= _F0) != draw_end:
                yo_end = np.float32(-y2diff - _HALF)
                xo_end = np.float32(yo_end * dxdy)
        wx, wy = half_w, 0
    sx1 = subpixel_snap(np.float32(np.float32(p1x + xo) - _HALF))
    sy1 = subpixel_snap(np.float32(np.float32(p1y + yo) - _HALF))
    sx2 = subpixel_snap(np.float32(np.float32(p2x + xo_end) - _HALF))
    sy2 = subpixel_snap(np.float32(np.float32(p2y + yo_end) - _HALF))
    xs[0], xs[1], xs[2], xs[3] = sx1 - wx, sx2 - wx, sx2 + wx, sx1 + wx
    ys[0], ys[1], ys[2], ys[3] = sy1 - wy, sy2 - wy, sy2 + wy, sy1 + wy
    return info_dx, info_dy


@njit(cache=True, error_model="numpy")
def line_coefs(win, col, v1, v2, info_dx, info_dy, ooa, flat, coef, k):
    """lp_setup_line.c linear_coef / perspective_coef / constant_coef (v2 provokes)."""
    x1c = np.float32(win[v1, 0] - _HALF)
    y1c = np.float32(win[v1, 1] - _HALF)
    for j in range(col.shape[1] + A_COL):      # (texture coordinates after the fog coordinate)
        if j == A_Z or j == A_W:
            a1, a2 = win[v1, 2 + j], win[v2, 2 + j]
        elif flat and j < A_FOG:
            coef[k, 0, j], coef[k, 1, j], coef[k, 2, j] = col[v2, j - A_COL], _F0, _F0
            continue
        else:
            a1 = np.float32(col[v1, j - A_COL] * win[v1, 3])
            a2 = np.float32(col[v2, j - A_COL] * win[v2, 3])
        da21 = np.float32(a1 - a2)
        dadx = np.float32(np.float32(da21 * info_dx) * ooa)
        dady = np.float32(np.float32(da21 * info_dy) * ooa)
        coef[k, 0, j] = np.float32(a1 - np.float32(np.float32(dadx * x1c) + np.float32(dady * y1c)))
        coef[k, 1, j] = dadx
        coef[k, 2, j] = dady


@njit(cache=True, error_model="numpy", nogil=True)
def setup_lines(win, col, segs, s0, s1, flat, line_width, region, planes, box, coef):
    """Segments s0 .. s1 - 1 (lp_setup_line.c); the records of those that draw something
    go to s0, s0 + 1, ... (returns how many)."""
    fixed_width = util_iround(max(_F1, line_width)) * FIXED_ONE
    xs = np.empty(4, np.int64)
    ys = np.empty(4, np.int64)
    n = s0
    for s in range(s0, s1):
        v1, v2 = segs[s, 0], segs[s, 1]
        dx = np.float32(win[v1, 0] - win[v2, 0])
        dy = np.float32(win[v1, 1] - win[v2, 1])
        area = np.float32(np.float32(dx * dx) + np.float32(dy * dy))
        if area == _F0:
            continue
        info_dx, info_dy = line_corners(win, v1, v2, fixed_width, xs, ys)
        # (the corners' extremes written out: xs.min() etc. were four fifths of the setup)
        xmin, xmax = min(xs[0], xs[1], xs[2], xs[3]), max(xs[0], xs[1], xs[2], xs[3])
        ymin, ymax = min(ys[0], ys[1], ys[2], ys[3]), max(ys[0], ys[1], ys[2], ys[3])
        if not set_box(box, n, (xmin + FIXED_ONE - 1) >> FIXED_ORDER, (ymin + FIXED_ONE) >> FIXED_ORDER,
                       ((xmax + FIXED_ONE - 1) >> FIXED_ORDER) - 1,
                       ((ymax + FIXED_ONE) >> FIXED_ORDER) - 1, region):
            continue
        for i in range(4):
            set_plane(planes, n, i, xs[i], ys[i], xs[(i + 1) % 4], ys[(i + 1) % 4])
        line_coefs(win, col, v1, v2, info_dx, info_dy, np.float32(_F1 / area), flat, coef, n)
        n += 1
    return n - s0


# ---------------------------------------------------------------------------------------
# points (lp_setup_point.c, legacy GL points: no sprites, no MSAA)
# ---------------------------------------------------------------------------------------

@njit(cache=True, error_model="numpy", nogil=True)
def setup_points(win, col, pts, p0, p1, flat, sizes, region, planes, box, coef):
    """GL 2.1 3.3.1 via try_setup_point: integer size, odd sizes centred on the pixel of
    the snapped position, even sizes on the nearest pixel corner.  Colours: constant
    coefficients, premultiplied by w when perspective (point_persp_coeff).  ``sizes``:
    one size for all points, or one per vertex (the vertex program's point size output,
    which llvmpipe reads per point: GL 1.4 distance attenuation).  Points p0 .. p1 - 1;
    the records of those that draw something go to p0, p0 + 1, ... (returns how many)."""
    n = p0
    for p in range(p0, p1):
        v = pts[p]
        point_size = sizes[v] if sizes.shape[0] > 1 else sizes[0]
        fixed_width = max(FIXED_ONE, (subpixel_snap(point_size) + FIXED_ONE // 2 - 1) & ~(FIXED_ONE - 1))
        int_width = fixed_width >> FIXED_ORDER
        x0 = subpixel_snap(win[v, 0])
        y0 = subpixel_snap(win[v, 1]) - 1              # adj: bottom_edge_rule
        if int_width == 1:
            bx0, by0 = x0 >> FIXED_ORDER, y0 >> FIXED_ORDER
        elif int_width & 1:
            bx0 = (x0 >> FIXED_ORDER) - (int_width - 1) // 2
            by0 = (y0 >> FIXED_ORDER) - (int_width - 1) // 2
        else:
            bx0 = ((x0 + FIXED_ONE // 2) >> FIXED_ORDER) - int_width // 2
            by0 = ((y0 + FIXED_ONE // 2) >> FIXED_ORDER) - int_width // 2
        if not set_box(box, n, bx0, by0, bx0 + int_width - 1, by0 + int_width - 1, region):
            continue
        for i in range(4):
            planes[n, i, 0], planes[n, i, 1], planes[n, i, 2] = _ALWAYS_PLANE
        point_coefs(win, col, v, flat, coef, n)
        n += 1
    return n - p0


@njit(cache=True, error_model="numpy", inline="always")
def point_coefs(win, col, v, flat, coef, n):
    """A point's coefficients: constants, premultiplied by w when perspective
    (point_persp_coeff), flat colours as they are (constant_coef)."""
    for j in range(col.shape[1] + A_COL):
        if j == A_Z or j == A_W:
            a = win[v, 2 + j]
        elif flat and j < A_FOG:
            a = col[v, j - A_COL]
        else:
            a = np.float32(col[v, j - A_COL] * win[v, 3])
        coef[n, 0, j], coef[n, 1, j], coef[n, 2, j] = a, _F0, _F0


@njit(cache=True, error_model="numpy")
def setup_sprites(win, col, pts, flat, sizes, region, replace, lower_left, planes, box, coef):
    """Point sprites (GL_POINT_SPRITE on: st's point_quad_rasterization, so not
    legacy_points): try_setup_point's quad, ``size`` wide in 24.8 (at least one pixel,
    not rounded to whole pixels), centred on the snapped position less the pixel offset,
    with the fill rule's left and bottom edges in (lp_setup_point.c).  Colours as for
    points (setup_points).  ``replace`` (GL_COORD_REPLACE, with a texture): texcoord_coef,
    s and t 0 -> 1 across the quad, t downwards in gallium rows (GL_UPPER_LEFT) or upwards
    (``lower_left``), r 0, q 1, premultiplied by w (the texture coordinates are
    perspective); the vertex's coordinates unused."""
    n = 0
    for p in range(pts.shape[0]):
        v = pts[p]
        point_size = sizes[v] if sizes.shape[0] > 1 else sizes[0]
        fixed_width = max(FIXED_ONE, subpixel_snap(point_size))
        x0 = subpixel_snap(np.float32(win[v, 0] - _HALF)) - fixed_width // 2
        y0 = subpixel_snap(np.float32(win[v, 1] - _HALF)) - fixed_width // 2
        x1, y1 = x0 + fixed_width, y0 + fixed_width
        if not set_box(box, n, x0 >> FIXED_ORDER, (y0 + 1) >> FIXED_ORDER,
                       ((x1 + FIXED_ONE - 1) >> FIXED_ORDER) - 1, ((y1 + FIXED_ONE) >> FIXED_ORDER) - 1, region):
            continue
        # the four edges, clamped to the (clipped) box; left and bottom (adj = 1) inclusive
        planes[n, 0, 0], planes[n, 0, 1], planes[n, 0, 2] = -max(x0, box[n, 0] << FIXED_ORDER) + 1, -FIXED_ONE, 0
        planes[n, 1, 0], planes[n, 1, 1], planes[n, 1, 2] = min(x1, (box[n, 2] + 1) << FIXED_ORDER), FIXED_ONE, 0
        planes[n, 2, 0], planes[n, 2, 1], planes[n, 2, 2] = -max(y0, (box[n, 1] << FIXED_ORDER) - 1), 0, FIXED_ONE
        planes[n, 3, 0], planes[n, 3, 1], planes[n, 3, 2] = min(y1, (box[n, 3] + 1) << FIXED_ORDER) + 1, 0, -FIXED_ONE
        point_coefs(win, col, v, flat, coef, n)
        if replace:
            w0 = win[v, 3]
            step = np.float32(_F256 / np.float32(fixed_width))
            xc = np.float32(win[v, 0] - _HALF)
            yc = np.float32(win[v, 1] - _HALF)
            dt = -step if lower_left else step
            coef[n, 0, A_TEX] = np.float32(np.float32(_HALF - np.float32(step * xc)) * w0)
            coef[n, 1, A_TEX] = np.float32(step * w0)
            coef[n, 0, A_TEX + 1] = np.float32(np.float32(_HALF - np.float32(dt * yc)) * w0)
            coef[n, 2, A_TEX + 1] = np.float32(dt * w0)
            coef[n, 0, A_TEX + 2] = w0
            if col.shape[1] + A_COL > A_TEX_R:
                coef[n, 0, A_TEX_R] = _F0
        n += 1
    return n


# ---------------------------------------------------------------------------------------
# shading: coverage, interpolation (lp_bld_interp.c), fragment operations
# ---------------------------------------------------------------------------------------

_shade_kernels = {}
# primitives whose bounding boxes add up to this many pixels are shaded on all cores
PARALLEL_MIN_PIXELS = 16384
# batches of at least this many triangles are set up on all cores
PARALLEL_MIN_TRIANGLES = 20000
PARALLEL_MIN_LINES_POINTS = 8192     # (10 000 lines: 1.5 ms of setup on one core)
# spans are shaded in whole vectors of this many pixels (8 float32 lanes with AVX2, 16
# with AVX-512: see pyfixedgl/_vector_width.py)
LANES = _vector_width.LANES
# glBlendFunc pairs compiled into their own shading kernels (the ones lecture code uses:
# transparency, additive glow, both); others share one kernel reading the factors
COMPILED_BLEND_FUNCS = frozenset({(fragment.GL_SRC_ALPHA, fragment.GL_ONE_MINUS_SRC_ALPHA),
                                  (fragment.GL_ONE, fragment.GL_ONE),
                                  (fragment.GL_SRC_ALPHA, fragment.GL_ONE)})
# the parallel shading kernel deals rows out to the cores in blocks of 2**BAND_SHIFT rows
BAND_SHIFT = 4
BAND_MASK = (1 << BAND_SHIFT) - 1
# Tiled shading (the kernel's ``tiled``): a draw whose bounding boxes cover the window
# TILE_MIN_OVERDRAW times or more, in a window of at least TILE_MIN_PIXELS (whose colour
# and depth buffers no longer fit in the core's cache), of at most TILE_MAX_PRIMITIVES
# (binned per block of rows: _tile_bins), is shaded a block of rows at a time: two dozen
# full-window quads at 2048x2048 otherwise stream 32 MB of buffers through memory per
# quad, and the time per pixel grew with the window size.  The same fragments in the same
# order per pixel: the same pixels.
# ... and whose primitives' bounding boxes are on average at least TILE_MIN_MEAN_BOX pixels:
# small primitives are near one another in the order they come, and binning them and
# starting each again in every block cost more than the cache saves (measured on the
# benchmark's scenes, kernel CPU time: 32 768 cells of a 512x512 grid 2.3 ms untiled,
# 4.0 tiled; 10 000 lines 4.6 and 11.3; 200 small cubes the same both ways)
TILE_MIN_PIXELS = 1 << 18
TILE_MIN_OVERDRAW = 2
TILE_MAX_PRIMITIVES = 1 << 16
TILE_MIN_MEAN_BOX = 4096
# spans of up to this many pixels are not widened to whole vectors (below: LLVM's
# vectorised loop runs spans of fewer than 4 in its scalar loop, of 4 in a 4-lane one)
NARROW_SPAN = 4


@njit(cache=True, error_model="numpy", inline="always")
def floor_div(v, den):
    """v // den for int64 v, den > 0 with |v| < 2**53 (the edge values of a 2048-pixel
    framebuffer in 24.8 fixed point are below 2**42): the float64 quotient is within one
    of the floor, and the remainder corrects it -- several times faster than a 64-bit
    integer division, which a small triangle needs on every row of every edge."""
    q = np.int64(np.floor(np.float64(v) / np.float64(den)))
    r = v - q * den
    if r < 0:
        q -= 1
    elif r >= den:
        q += 1
    return q


@njit(cache=True, error_model="numpy", nogil=True)
def _edge_start(c, dcdx, dcdy, Y):
    """An edge's floor quotient at row Y, its remainder, and the per-row steps of both
    (the divisor is |dcdx|); zeros for an edge with dcdx == 0, which _edge_clip tests
    directly."""
    if dcdx == 0:
        return np.int64(0), np.int64(0), np.int64(0), np.int64(0)
    den = dcdx if dcdx > 0 else -dcdx
    v = c + dcdy * Y - 1
    q = floor_div(v, den)
    sq = floor_div(dcdy, den)
    return q, v - q * den, sq, dcdy - sq * den


@njit(cache=True, error_model="numpy", nogil=True)
def _edge_clip(c, dcdx, dcdy, Y, incremental, q, r, sq, sr, xlo, xhi):
    """Row Y's span [xlo, xhi] clipped to one edge: c - dcdx*X + dcdy*Y > 0, i.e.
    X <= floor((c + dcdy*Y - 1) / dcdx) for dcdx > 0 (X >= -floor(...) / -dcdx for
    dcdx < 0); ``incremental``: the floor quotient ``q`` and remainder ``r`` carried from
    row to row (_edge_start), returned stepped on to row Y + 1 without a branch."""
    if dcdx == 0:
        if c + dcdy * Y <= 0:
            xhi = xlo - 1
        return q, r, xlo, xhi
    den = dcdx if dcdx > 0 else -dcdx
    if incremental:
        bound = q
        r += sr
        wrap = np.int64(r >= den)
        r -= wrap * den
        q += sq + wrap
    else:
        bound = floor_div(c + dcdy * Y - 1, den)
    if dcdx > 0:
        xhi = min(xhi, bound)
    else:
        xlo = max(xlo, -bound)
    return q, r, xlo, xhi


@njit(cache=True, error_model="numpy", inline="always")
def _block_span(box, k, row0, row1):
    """(first, end): the blocks of 2**BAND_SHIFT rows that primitive k's rows in
    row0 .. row1 - 1 reach (none: first == end)."""
    y0, yend = max(box[k, 1], row0), min(box[k, 3] + 1, row1)
    if y0 >= yend or box[k, 0] > box[k, 2]:
        return 0, 0
    return y0 >> BAND_SHIFT, ((yend - 1) >> BAND_SHIFT) + 1


@njit(cache=True, error_model="numpy", nogil=True)
def _tile_bins(box, n, row0, row1, nbands, band):
    """The work of band ``band`` in tiled order: (primitive, block) pairs for each of its
    blocks of 2**BAND_SHIFT rows in turn (block b is band b % nbands's, as the interleaved
    bands share rows out), with the primitives whose rows reach that block in their
    order -- so each pixel still sees the primitives in GL order."""
    nblocks = ((row1 + BAND_MASK) >> BAND_SHIFT) + 1
    # whether each block is this band's (a table: an integer modulo per primitive and
    # block made the binning of 32 768 small triangles cost as much as shading them)
    mine = np.zeros(nblocks, np.int64)
    for block in range(band, nblocks, nbands):
        mine[block] = 1
    start = np.zeros(nblocks + 1, np.int64)
    for k in range(n):                       # count, then place
        first, end = _block_span(box, k, row0, row1)
        for block in range(first, end):
            start[block + 1] += mine[block]
    for block in range(nblocks):
        start[block + 1] += start[block]
    work_prim = np.empty(start[nblocks], np.int64)
    work_block = np.empty(start[nblocks], np.int64)
    for k in range(n):
        first, end = _block_span(box, k, row0, row1)
        for block in range(first, end):
            if mine[block]:
                work_prim[start[block]] = k
                work_block[start[block]] = block
                start[block] += 1
    return work_prim, work_block


@njit(cache=True, error_model="numpy")
def box_pixels(box, n, enough):
    """The pixels inside the first n bounding boxes (what decides serial or parallel),
    counted until there are ``enough``."""
    total = 0
    for k in range(n):
        total += max(box[k, 2] - box[k, 0] + 1, 0) * max(box[k, 3] - box[k, 1] + 1, 0)
        if total >= enough:
            break
    return total


@njit(cache=True, error_model="numpy", inline="always")
def _tex_coord_at(px, py, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tq0, tqx, tqy):
    """The projected texture coordinates (s/q, t/q) at pixel (px, py), interpolated as
    for the pixel's own fragment."""
    oow = np.float32(_F1 / fma32(wy, py, fma32(wx, px, w0)))
    ts = np.float32(fma32(tsy, py, fma32(tsx, px, ts0)) * oow)
    tt = np.float32(fma32(tty, py, fma32(ttx, px, tt0)) * oow)
    rq = np.float32(_F1 / np.float32(fma32(tqy, py, fma32(tqx, px, tq0)) * oow))
    return np.float32(ts * rq), np.float32(tt * rq)


@njit(cache=True, error_model="numpy", inline="always")
def _quad_rho2_at(qx, qy, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tq0, tqx, tqy, tp):
    """rho squared of the 2x2 quad whose top-left pixel is (qx, qy): from its top-left,
    top-right and bottom-left pixels (texture.quad_rho2), which llvmpipe shades whether or
    not they are inside the primitive."""
    qx1, qy1 = np.float32(qx + _F1), np.float32(qy + _F1)
    s00, t00 = _tex_coord_at(qx, qy, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tq0, tqx, tqy)
    s10, t10 = _tex_coord_at(qx1, qy, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tq0, tqx, tqy)
    s01, t01 = _tex_coord_at(qx, qy1, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tq0, tqx, tqy)
    return texture.quad_rho2(s00, t00, s10, t10, s01, t01, tp[texture.TP_WIDTH], tp[texture.TP_HEIGHT])


@njit(cache=True, error_model="numpy", inline="always")
def _cube_coord_at(px, py, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y, tq0, tqx, tqy):
    """The projected direction (s/q, t/q, r/q) of a cube map at pixel (px, py)."""
    oow = np.float32(_F1 / fma32(wy, py, fma32(wx, px, w0)))
    ts = np.float32(fma32(tsy, py, fma32(tsx, px, ts0)) * oow)
    tt = np.float32(fma32(tty, py, fma32(ttx, px, tt0)) * oow)
    tr = np.float32(fma32(tr_y, py, fma32(trx, px, tr0)) * oow)
    rq = np.float32(_F1 / np.float32(fma32(tqy, py, fma32(tqx, px, tq0)) * oow))
    return np.float32(ts * rq), np.float32(tt * rq), np.float32(tr * rq)


@njit(cache=True, error_model="numpy", inline="always")
def _quad_rho2_3d_at(qx, qy, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y, tq0, tqx, tqy, tp):
    """_quad_rho2_at for a 3D texture (texture.quad_rho2_3d: r too)."""
    qx1, qy1 = np.float32(qx + _F1), np.float32(qy + _F1)
    s00, t00, r00 = _cube_coord_at(qx, qy, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y, tq0, tqx, tqy)
    s10, t10, r10 = _cube_coord_at(qx1, qy, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y, tq0, tqx, tqy)
    s01, t01, r01 = _cube_coord_at(qx, qy1, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y, tq0, tqx, tqy)
    return texture.quad_rho2_3d(s00, t00, r00, s10, t10, r10, s01, t01, r01, tp[texture.TP_WIDTH],
                                tp[texture.TP_HEIGHT], tp[texture.TP_DEPTH])


@njit(cache=True, error_model="numpy", inline="always")
def _cube_fine_rho2_at(X, Y, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y, tq0, tqx, tqy, tp):
    """texture.cube_rho2_fine of pixel (X, Y): the differences along its row and column
    of its 2x2 quad."""
    px, py = np.float32(X), np.float32(Y)
    qx, qy = np.float32(X & ~1), np.float32(Y & ~1)
    qx1, qy1 = np.float32(qx + _F1), np.float32(qy + _F1)
    s, t, r = _cube_coord_at(px, py, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y, tq0, tqx, tqy)
    sl, tl, rl = _cube_coord_at(qx, py, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y, tq0, tqx, tqy)
    sr, tr_, rr = _cube_coord_at(qx1, py, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y, tq0, tqx, tqy)
    su, tu, ru = _cube_coord_at(px, qy, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y, tq0, tqx, tqy)
    sd, td, rd = _cube_coord_at(px, qy1, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y, tq0, tqx, tqy)
    return texture.cube_rho2_fine(s, t, r, np.float32(sr - sl), np.float32(tr_ - tl), np.float32(rr - rl),
                                  np.float32(sd - su), np.float32(td - tu), np.float32(rd - ru), tp[texture.TP_WIDTH])


@njit(cache=True, error_model="numpy")
def _cube_block_linear(X, Y, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y, tq0, tqx, tqy, tp, tf):
    """Does any pixel of the 4x2 vector of pixel (X, Y) (two quads side by side, as
    llvmpipe shades 8 lanes) need a linear filter: its own LOD's filter (minification
    when lod > 0)?  For a mipmapped cube map with different min and mag filters."""
    x0, y0 = X & ~3, Y & ~1
    for k in range(8):
        rho2 = _cube_fine_rho2_at(x0 + (k & 3), y0 + (k >> 2), w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty,
                                  tr0, trx, tr_y, tq0, tqx, tqy, tp)
        if texture.lod_levels(tp, tf, rho2)[3]:
            if tp[texture.TP_MIN_LINEAR]:
                return True
        elif tp[texture.TP_LINEAR]:
            return True
    return False


@njit(cache=True, error_model="numpy", inline="always")
def _cube_lod(X, Y, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y, tq0, tqx, tqy, tp, tf):
    """(rho squared, the 4x2 vector's linear filter: _cube_block_linear) of pixel (X, Y)
    of a cube map with a level of detail: one LOD per pixel with a mip filter, else the
    quad's top-left pixel's (lp_build_rho: rho_per_quad)."""
    lx, ly = (X, Y) if tp[texture.TP_MIP] != texture.MIP_NONE else (X & ~1, Y & ~1)
    rho2 = _cube_fine_rho2_at(lx, ly, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y, tq0, tqx, tqy, tp)
    block_linear = False
    if tp[texture.TP_PAIR]:
        block_linear = _cube_block_linear(X, Y, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y,
                                          tq0, tqx, tqy, tp, tf)
    return rho2, block_linear


def _shade_kernel(flat, separate_specular, alpha_test, depth_test, blend, fog=0, textured=False, extras=False,
                  smooth=0):
    """The per-pixel kernel for one state key (closure constants, memoised).
    ``blend``: False, or the (source, destination) glBlendFunc factors: compiled in (as
    llvmpipe compiles the blend state into its fragment function, so that the factor
    selection folds away) for the pairs in COMPILED_BLEND_FUNCS with the same alpha
    factors and GL_FUNC_ADD, (-1, -1) for any other blend state (other pairs, separate
    alpha factors, other equations, constant-colour factors), which is then read at run
    time from ``blendp`` (fragment.blend_params: one kernel serves them all, so that a
    program trying many pairs or equations does not compile one kernel each).
    ``fog``: fog on or off; its mode (api/fog.py FOG_LINEAR/EXP/EXP2) is read at run
    time (``fog_mode``: fragment.fog_blend), as the kind of ``smooth`` coverage: with them
    compiled in, a cold test run compiled ~20 more per-pixel kernels, ~95 s of CPU (the
    pytest plugin of vertex.compiled_key).
    ``textured``: GL_TEXTURE_2D on with a complete texture: the texture environment
    (pipeline/texture.py) between the interpolated colour and the secondary colour sum
    (GL 1.5 3.9; ff_fragment_shader.cpp); its filter, wraps and modes are read at run
    time (``tp``), so one kernel serves every texture of a state key.  ``textured == 2``:
    the texture needs a level of detail (a mipmapped minification filter, or different
    minification and magnification filters): the pixel's 2x2 quad's top-left, top-right
    and bottom-left texture coordinates are interpolated as llvmpipe interpolates them
    for those pixels (``_quad_rho2_at``), and their differences give rho; only these
    kernels pay for it.  3 and 4: a cube map without and with a level of detail; 5: a
    multi-unit draw; 6 and 7: a 3D texture without and with one (texture.texenv_3d,
    texenv_3d_mip: r interpolated as for a cube map).
    ``extras``: any of the four rarely used stages below is on.  One kernel per key has
    them all compiled in and switches each at run time (``xflags``, extra_flags), so that
    they add one variant to a key, not up to sixteen (each a kernel compilation of
    several seconds); a key without them compiles none of their code (the ``if extras``
    blocks are pruned), so the common kernels are as fast to compile and to run as before.
    The stages (their X_* flag):
    stencil (X_STENCIL): GL_STENCIL_TEST on with a stencil buffer (GL 1.5 4.1.5, between
    the alpha and the depth test; fragment.stencil_update); its state (``sten``,
    stencil_params) is read at run time.
    logic op (X_LOGIC): GL_COLOR_LOGIC_OP on with an op other than GL_COPY, in place of
    blending (fragment.logic_op; the op's masks ``lmask`` are read at run time).
    polygon offset (X_OFFSET): triangles with a polygon offset, added to the interpolated z
    (A_ZOFF, written by the setup only for such triangles, so read only with the flag).
    stipple (X_STIPPLE): triangles with GL_POLYGON_STIPPLE on: the fragment at (X, Y) is kept only
    where bit 31 - X mod 32 of ``pstip[Y mod 32]`` is set (GL 1.5 3.5.2, the rows already
    in gallium row order: Context.stipple_rows).  llvmpipe samples a 32x32 texture at
    gl_FragCoord / 32 and discards before anything else in the fragment shader
    (nir_draw_helpers.c nir_lower_pstipple_fs), so a killed fragment reaches neither the
    alpha, stencil nor depth test and writes nothing: here it is a coverage mask (applied
    in every ``extras`` kernel: without a stipple, ``pstip`` is all ones).
    occlusion query (X_COUNT): with a GL_SAMPLES_PASSED query active, every ``extras``
    kernel counts the fragments whose mask survives the depth and stencil tests
    (GL 1.5 4.1.6: after the alpha test, stipple and scissor too) into
    ``xflags[X_COUNT + 1 + band]``: ``xflags`` is longer than X_COUNT only then
    (counting_flags).
    ``smooth``: the triangles are an antialiased point's or line's quad
    (pipeline/smooth.py; which one, SMOOTH_POINT or SMOOTH_LINE, is ``aa_kind``, read at
    run time): the aa attribute (A_AA) gives a coverage that multiplies the alpha after
    the colour clamp (_aa_point_coverage, _aa_line_coverage).
    So the closure constants -- the variant selectors -- are the fields whose code is
    costly per pixel or makes the span loop vectorise differently: flat/perspective
    colours, separate specular, alpha and depth test, the blend pair, fog,
    texturing and its level of detail, ``extras``.  Everything else (depth/alpha/stencil
    functions, masks, fog mode and parameters, texture parameters, the run-time blend state, the extras
    flags) is read at run time from the arguments.
    On all cores, rows are shared out in interleaved blocks of 2**BAND_SHIFT rows, the
    ``nbands`` bands: each call shades the bands band_first .. band_end - 1, one call per
    thread (nogil: pipeline/threads.py), so a small primitive is mostly one core's; every
    call walks the primitives in order, so each pixel sees them in GL order (same output).
    ``tiled`` (a large window drawn over several times by large primitives:
    TILE_MIN_OVERDRAW, TILE_MIN_MEAN_BOX) reorders a call's work block by block of rows,
    each block's primitives still in order (_tile_bins), so that the block's buffers stay
    in the cache.

    The span loop has no branches: every fragment of the span is interpolated, the alpha
    and depth tests give a mask, and the colour and depth stores write the old value where
    the mask is off -- so LLVM vectorises it (AVX2/AVX-512 lanes along the row), as
    llvmpipe shades whole 4x4 blocks and masks the result.  The arithmetic per fragment is
    the scalar code's, so the pixels are the same."""
    fog, smooth = bool(fog), bool(smooth)
    key = (flat, separate_specular, alpha_test, depth_test, blend, fog, textured, extras, smooth)
    if key in _shade_kernels:
        return _shade_kernels[key]
    SFACTOR, DFACTOR = blend if blend else (1, 0)
    blend = bool(blend)
    PERSPECTIVE = not flat            # colours divided by the interpolated w
    TEXTURED = bool(textured)
    MIPMAPPED = textured == 2
    CUBE = textured == 3 or textured == 4     # a cube map: s, t, r (and q) interpolated
    CUBE_LOD = textured == 4          # ... with a level of detail
    MULTI = textured == 5 or textured == 8      # several units (_multi_texenv)
    # 8: ... one of them a 3D texture.  The 3D sampling is compiled only into these kernels
    # (an argument of None prunes it from _unit_sample: it made every multi-unit kernel's
    # compilation 14-27 s longer)
    UNIT3D = True if textured == 8 else None
    # a 3D texture (s, t, r, q), 7 with a level of detail: kernels of their own (in the
    # cube map kernels behind a run-time switch, the 3D samplers made every cube map
    # kernel take ~8 s longer to compile, measured)
    TEX3D = textured == 6 or textured == 7
    TEX3D_LOD = textured == 7
    WITH_R = textured >= 3            # r interpolated (a cube map, a 3D texture; a multi-unit draw's slot)
    SMOOTH = smooth
    # fog, texture coordinates and the aa attribute are perspective
    NEED_W = PERSPECTIVE or fog or textured or smooth
    Z32 = depth_test == 32            # a 32-bit depth buffer (True: Z24)

    @njit(cache=True, error_model="numpy", nogil=True)
    def shade(color, depth, planes, box, coef, n, row0, row1, depth_func, depth_write,
              alpha_func, alpha_ref, blendp, cmask, fogp, texels, tp, tf, stencil, sten,
              lmask, pstip, xflags, fog_mode, aa_kind, nbands, band_first, band_end, tiled):
        zlt, zeq, zgt = fragment.compare_bits(depth_func)
        alt, aeq, agt = fragment.compare_bits(alpha_func)
        ref8 = fragment.float_to_unorm8_magic(fragment.clamp01(alpha_ref))
        keep = ~cmask
        width = color.shape[1]
        aa_line = aa_kind == SMOOTH_LINE
        # the blend state compiled in (GL_FUNC_ADD, no constant colour), or read at run time
        if SFACTOR >= 0:
            s_rgb, d_rgb, s_alpha, d_alpha, eq_rgb, eq_alpha, bconst = (
                fragment.factor_masks(SFACTOR, False), fragment.factor_masks(DFACTOR, False),
                fragment.factor_masks(SFACTOR, True), fragment.factor_masks(DFACTOR, True),
                fragment.EQ_ADD, fragment.EQ_ADD, np.uint32(0))
        else:
            s_rgb, d_rgb, s_alpha, d_alpha, eq_rgb, eq_alpha, bconst = fragment.blend_state(blendp)
        if extras:        # which of the rarely used stages are on (extra_flags)
            stencil_test, logic = xflags[X_STENCIL] != 0, xflags[X_LOGIC] != 0
            offset = xflags[X_OFFSET] != 0
            slt, seq, sgt = fragment.compare_bits(sten[0])
            sref, svm, swm, sop_fail, sop_zfail, sop_zpass = sten[1], sten[2], sten[3], sten[4], sten[5], sten[6]
            counting = xflags.shape[0] > X_COUNT and xflags[X_COUNT] != 0   # (counting_flags)
        if MULTI:     # the units' texels of a pixel, for a crossbar (_multi_texenv)
            xt = np.zeros((tp.shape[0], 4), np.float32)
        for band in range(band_first, band_end):
            if extras:
                samples = np.int64(0)             # this band's fragments that passed
            # tiled: this band's blocks of rows one after the other, each with the
            # primitives that reach it in order (_tile_bins), so that a block's colour and
            # depth rows stay in the cache while every primitive is drawn into them;
            # else every primitive's rows in turn (interleaved: only this band's)
            nwork = n
            if tiled:
                work_prim, work_block = _tile_bins(box, n, row0, row1, nbands, band)
                nwork = work_prim.shape[0]
            interleaved = nbands > 1 and not tiled
            for kk in range(nwork):
                if tiled:
                    k = work_prim[kk]
                    block = work_block[kk]
                    y0 = max(box[k, 1], row0, block << BAND_SHIFT)
                    yend = min(box[k, 3] + 1, row1, (block + 1) << BAND_SHIFT)
                else:
                    k = kk
                    y0 = max(box[k, 1], row0)
                    yend = min(box[k, 3] + 1, row1)
                if y0 >= yend or box[k, 0] > box[k, 2]:
                    continue      # nothing to draw (or a primitive setup dropped)
                owner = band      # the thread whose block of rows row Y is in
                if interleaved:
                    owner = (y0 >> BAND_SHIFT) % nbands
                    if owner != band and (y0 >> BAND_SHIFT) == ((yend - 1) >> BAND_SHIFT):
                        continue      # all its rows in another band's block
                # the primitive's coefficients as scalars (loop invariants in registers)
                z0, zx, zy = coef[k, 0, A_Z], coef[k, 1, A_Z], coef[k, 2, A_Z]
                w0, wx, wy = coef[k, 0, A_W], coef[k, 1, A_W], coef[k, 2, A_W]
                r0, rx, ry = coef[k, 0, A_COL], coef[k, 1, A_COL], coef[k, 2, A_COL]
                g0, gx, gy = coef[k, 0, A_COL + 1], coef[k, 1, A_COL + 1], coef[k, 2, A_COL + 1]
                b0, bx, by = coef[k, 0, A_COL + 2], coef[k, 1, A_COL + 2], coef[k, 2, A_COL + 2]
                a0, ax, ay = coef[k, 0, A_COL + 3], coef[k, 1, A_COL + 3], coef[k, 2, A_COL + 3]
                s0, sx, sy = coef[k, 0, A_COL + 4], coef[k, 1, A_COL + 4], coef[k, 2, A_COL + 4]
                t0, tx, ty = coef[k, 0, A_COL + 5], coef[k, 1, A_COL + 5], coef[k, 2, A_COL + 5]
                u0, ux, uy = coef[k, 0, A_COL + 6], coef[k, 1, A_COL + 6], coef[k, 2, A_COL + 6]
                f0, fx, fy = coef[k, 0, A_FOG], coef[k, 1, A_FOG], coef[k, 2, A_FOG]
                if extras:
                    zoff = coef[k, 0, A_ZOFF]      # (stale unless offset: read only then)
                if TEXTURED:
                    ts0, tsx, tsy = coef[k, 0, A_TEX], coef[k, 1, A_TEX], coef[k, 2, A_TEX]
                    tt0, ttx, tty = coef[k, 0, A_TEX + 1], coef[k, 1, A_TEX + 1], coef[k, 2, A_TEX + 1]
                    tq0, tqx, tqy = coef[k, 0, A_TEX + 2], coef[k, 1, A_TEX + 2], coef[k, 2, A_TEX + 2]
                    if WITH_R:
                        tr0, trx, try_ = coef[k, 0, A_TEX_R], coef[k, 1, A_TEX_R], coef[k, 2, A_TEX_R]
                if SMOOTH:
                    c0, cx, cy = coef[k, 0, A_AA], coef[k, 1, A_AA], coef[k, 2, A_AA]
                    d0, dx, dy = coef[k, 0, A_AA + 1], coef[k, 1, A_AA + 1], coef[k, 2, A_AA + 1]
                    e0, ex, ey = coef[k, 0, A_AA + 2], coef[k, 1, A_AA + 2], coef[k, 2, A_AA + 2]
                    h0, hx, hy = coef[k, 0, A_AA + 3], coef[k, 1, A_AA + 3], coef[k, 2, A_AA + 3]
                # The span of a row inside all four edges: c - dcdx*X + dcdy*Y > 0 solved
                # for X exactly in integers (lp_rast_tri_tmp.h masks c - 1 >= 0), i.e.
                # X <= floor((c + dcdy*Y - 1) / dcdx) for dcdx > 0 (a lower bound for
                # dcdx < 0).  The floor quotient is carried from row to row as quotient and
                # remainder (two divisions per edge per primitive, not one per row) when
                # the primitive has more than a few rows.  With the rows shared out, a
                # thread visits only its own blocks of rows, starting the quotients again
                # at each.  (The owner of the row's block is counted on from block to
                # block: a division per row cost as much as the span of a thin primitive.)
                incremental = yend - y0 > 3
                # the four edges' planes, and their quotient / remainder state, as scalars
                # (kept in arrays they were loads and stores with a branch on the remainder
                # every row; the rows outside the pixel loop were 1.3 of 2.0 ms of 200
                # small cubes' kernel time, and the kernel takes 1.5 ms now)
                ca, xa, ya = planes[k, 0, 0], planes[k, 0, 1], planes[k, 0, 2]
                cb, xb, yb = planes[k, 1, 0], planes[k, 1, 1], planes[k, 1, 2]
                cc, xc, yc = planes[k, 2, 0], planes[k, 2, 1], planes[k, 2, 2]
                cd, xd, yd = planes[k, 3, 0], planes[k, 3, 1], planes[k, 3, 2]
                qa = ra = sqa = sra = qb = rb = sqb = srb = np.int64(0)
                qc = rc = sqc = src = qd = rd = sqd = srd = np.int64(0)
                for Y in range(y0, yend):
                    if interleaved:
                        if (Y & BAND_MASK) == 0 and Y != y0:
                            owner = owner + 1 if owner + 1 < nbands else 0
                        if owner != band:
                            continue      # another thread's row
                    if incremental and (Y == y0 or (interleaved and (Y & BAND_MASK) == 0)):
                        qa, ra, sqa, sra = _edge_start(ca, xa, ya, Y)
                        qb, rb, sqb, srb = _edge_start(cb, xb, yb, Y)
                        qc, rc, sqc, src = _edge_start(cc, xc, yc, Y)
                        qd, rd, sqd, srd = _edge_start(cd, xd, yd, Y)
                    xlo = box[k, 0]
                    xhi = box[k, 2]
                    qa, ra, xlo, xhi = _edge_clip(ca, xa, ya, Y, incremental, qa, ra, sqa, sra, xlo, xhi)
                    qb, rb, xlo, xhi = _edge_clip(cb, xb, yb, Y, incremental, qb, rb, sqb, srb, xlo, xhi)
                    qc, rc, xlo, xhi = _edge_clip(cc, xc, yc, Y, incremental, qc, rc, sqc, src, xlo, xhi)
                    qd, rd, xlo, xhi = _edge_clip(cd, xd, yd, Y, incremental, qd, rd, sqd, srd, xlo, xhi)
                    py = np.float32(Y)
                    if xhi < xlo:
                        continue
                    if extras:
                        srow = pstip[Y & 31]     # all ones without a stipple (_NO_STIPPLE)
                    # The span as slices indexed from 0 (no negative-index wrap-around in the
                    # addresses: consecutive vector loads and stores), widened to whole
                    # vectors of LANES pixels inside the row so that no pixel runs in the
                    # slow scalar remainder loop; the pixels outside [xlo, xhi] are masked
                    # off (they store back what they load).  A span of at most NARROW_SPAN
                    # pixels (a thin line's, a point's) stays as it is: one to three pixels
                    # in the scalar loop cost less than a vector of LANES (the same
                    # arithmetic per fragment, so the same pixels).
                    x0 = xlo
                    x1 = xhi + 1
                    if x1 - x0 > NARROW_SPAN:
                        x1 += (xlo - xhi - 1) & (LANES - 1)
                    if x1 > width:
                        x0 = max(x0 - (x1 - width), 0)
                        x1 = width
                    cspan = color[Y, x0:x1]
                    dspan = depth[Y, x0:x1]
                    if extras:
                        # (the placeholder stencil is 1x1: its row 0, never written, when off)
                        sspan = stencil[Y, x0:x1] if stencil_test else stencil[0, 0:1]
                    for i in range(cspan.shape[0]):
                        X = x0 + i
                        px = np.float32(X)
                        # attribs_update_simple: a = fma(dady, y, fma(dadx, x, a0)); flat
                        # colours have zero gradients, so they are a0 (up to the sign of a
                        # zero, which the conversion to unorm8 does not see)
                        if NEED_W:      # LP_INTERP_PERSPECTIVE: a * (1 / w)
                            oow = np.float32(_F1 / fma32(wy, py, fma32(wx, px, w0)))
                        if PERSPECTIVE:
                            r = np.float32(fma32(ry, py, fma32(rx, px, r0)) * oow)
                            g = np.float32(fma32(gy, py, fma32(gx, px, g0)) * oow)
                            b = np.float32(fma32(by, py, fma32(bx, px, b0)) * oow)
                            a = np.float32(fma32(ay, py, fma32(ax, px, a0)) * oow)
                        else:
                            r, g, b, a = r0, g0, b0, a0
                        if TEXTURED:
                            # TXP: the interpolated s, t divided by the interpolated q
                            # (nir_lower_tex lower_txp: a multiply by 1/q)
                            ts = np.float32(fma32(tsy, py, fma32(tsx, px, ts0)) * oow)
                            tt = np.float32(fma32(tty, py, fma32(ttx, px, tt0)) * oow)
                            tq = np.float32(fma32(tqy, py, fma32(tqx, px, tq0)) * oow)
                            rq = np.float32(_F1 / tq)
                            if MULTI:
                                r, g, b, a = _multi_texenv(texels, tp, tf, coef, k, X, Y, px, py, oow,
                                                           np.float32(ts * rq), np.float32(tt * rq), r, g, b, a,
                                                           xt, UNIT3D)
                            elif MIPMAPPED:
                                # rho of the pixel's quad (and of the other quad of its 4x2
                                # pixels where that matters: TP_PAIR)
                                qx, qy = np.float32(X & ~1), np.float32(Y & ~1)
                                rho2 = _quad_rho2_at(qx, qy, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty,
                                                     tq0, tqx, tqy, tp)
                                pair_rho2 = rho2
                                if tp[texture.TP_PAIR]:
                                    pair_rho2 = _quad_rho2_at(np.float32((X & ~1) ^ 2), qy, w0, wx, wy, ts0,
                                                              tsx, tsy, tt0, ttx, tty, tq0, tqx, tqy, tp)
                                r, g, b, a = texture.texenv_mip(texels, tp, tf, np.float32(ts * rq),
                                                                np.float32(tt * rq), rho2, pair_rho2,
                                                                r, g, b, a)
                            elif TEX3D_LOD:
                                # a 3D texture with a level of detail: one LOD per quad, as
                                # texenv_mip's, with r
                                tr = np.float32(fma32(try_, py, fma32(trx, px, tr0)) * oow)
                                qx, qy = np.float32(X & ~1), np.float32(Y & ~1)
                                rho2 = _quad_rho2_3d_at(qx, qy, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty,
                                                        tr0, trx, try_, tq0, tqx, tqy, tp)
                                pair_rho2 = rho2
                                if tp[texture.TP_PAIR]:
                                    pair_rho2 = _quad_rho2_3d_at(np.float32((X & ~1) ^ 2), qy, w0, wx, wy, ts0,
                                                                 tsx, tsy, tt0, ttx, tty, tr0, trx, try_,
                                                                 tq0, tqx, tqy, tp)
                                r, g, b, a = texture.texenv_3d_mip(texels, tp, tf, np.float32(ts * rq),
                                                                   np.float32(tt * rq), np.float32(tr * rq),
                                                                   rho2, pair_rho2, r, g, b, a)
                            elif TEX3D:
                                tr = np.float32(fma32(try_, py, fma32(trx, px, tr0)) * oow)
                                r, g, b, a = texture.texenv_3d(texels, tp, tf, np.float32(ts * rq),
                                                               np.float32(tt * rq), np.float32(tr * rq),
                                                               r, g, b, a)
                            elif CUBE_LOD:
                                tr = np.float32(fma32(try_, py, fma32(trx, px, tr0)) * oow)
                                rho2, block_linear = _cube_lod(X, Y, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty,
                                                               tr0, trx, try_, tq0, tqx, tqy, tp, tf)
                                r, g, b, a = texture.texenv_cube_mip(texels, tp, tf, np.float32(ts * rq),
                                                                     np.float32(tt * rq), np.float32(tr * rq), rho2,
                                                                     block_linear, r, g, b, a)
                            elif CUBE:
                                # (TXP on a cube map: s, t and r times 1/q)
                                tr = np.float32(fma32(try_, py, fma32(trx, px, tr0)) * oow)
                                r, g, b, a = texture.texenv_cube(texels, tp, tf, np.float32(ts * rq),
                                                                 np.float32(tt * rq), np.float32(tr * rq),
                                                                 r, g, b, a)
                            else:
                                r, g, b, a = texture.texenv(texels, tp, tf, np.float32(ts * rq),
                                                            np.float32(tt * rq), r, g, b, a)
                        if separate_specular:   # ff_fragment_shader: spec_result.xyz = cf + COL1
                            if PERSPECTIVE:
                                r = np.float32(r + np.float32(fma32(sy, py, fma32(sx, px, s0)) * oow))
                                g = np.float32(g + np.float32(fma32(ty, py, fma32(tx, px, t0)) * oow))
                                b = np.float32(b + np.float32(fma32(uy, py, fma32(ux, px, u0)) * oow))
                            else:
                                r = np.float32(r + s0)
                                g = np.float32(g + t0)
                                b = np.float32(b + u0)
                        if fog:                 # emit_fog_instructions, before the clamp
                            fc = np.float32(fma32(fy, py, fma32(fx, px, f0)) * oow)
                            r, g, b = fragment.fog_blend(fog_mode, fc, r, g, b, fogp)
                        r, g = fragment.clamp01(r), fragment.clamp01(g)
                        b, a = fragment.clamp01(b), fragment.clamp01(a)
                        ok = (X >= xlo) & (X <= xhi)
                        if SMOOTH:
                            # the aa lowering rewrites the shader's final colour store, after
                            # the colour clamp (st's, at shader creation)
                            aa_x = np.float32(fma32(cy, py, fma32(cx, px, c0)) * oow)
                            aa_y = np.float32(fma32(dy, py, fma32(dx, px, d0)) * oow)
                            aa_z = np.float32(fma32(ey, py, fma32(ex, px, e0)) * oow)
                            aa_w = np.float32(fma32(hy, py, fma32(hx, px, h0)) * oow)
                            # both coverages, one selected (no branch in the span loop)
                            cov_p, inside = _aa_point_coverage(aa_x, aa_y, aa_z, aa_w)
                            cov_l = _aa_line_coverage(aa_x, aa_y, aa_z, aa_w)
                            ok = ok & (inside | aa_line)
                            cov = cov_l if aa_line else cov_p
                            a = fragment.clamp01(np.float32(a * cov))
                        if extras:
                            ok = ok & (((srow >> (31 - (X & 31))) & 1) != 0)
                        if alpha_test:
                            ok = ok & fragment.compare_mask(alt, aeq, agt, fragment.float_to_unorm8_magic(a), ref8)
                        z_pass = True
                        if depth_test:
                            zi = fma32(zy, py, fma32(zx, px, z0))
                            if extras:
                                if offset:
                                    zi = np.float32(zi + zoff)
                            zf = fragment.float_to_z32(zi) if Z32 else fragment.float_to_z24(zi)
                            d = dspan[i]
                            z_pass = fragment.compare_mask(zlt, zeq, zgt, zf, d)
                        if extras:
                            if stencil_test:
                                sv = np.int32(sspan[i])
                                s_pass = fragment.compare_mask(slt, seq, sgt, sref & svm, sv & svm)
                                sspan[i] = fragment.stencil_update(sv, s_pass, z_pass, sref, swm, sop_fail,
                                                                   sop_zfail, sop_zpass) if ok else sspan[i]
                                ok = ok & s_pass
                        ok = ok & z_pass
                        if extras:
                            samples += ok       # (one vector add: cheaper than a branch)
                        if depth_test and depth_write:
                            dspan[i] = zf if ok else d
                        dst = cspan[i]
                        out = fragment.pack_unorm8(r, g, b, a)
                        if blend:
                            out = fragment.blend_packed(out, dst, s_rgb, d_rgb, s_alpha, d_alpha, eq_rgb,
                                                        eq_alpha, bconst)
                        if extras:
                            if logic:
                                out = fragment.logic_op(out, dst, lmask)
                        out = (out & cmask) | (dst & keep)
                        cspan[i] = out if ok else dst
            if extras:
                if counting:
                    xflags[X_COUNT + 1 + band] += samples

    _shade_kernels[key] = shade
    return shade


@njit(cache=True, error_model="numpy", nogil=True)
def _multi_texenv(texels, tp, tf, coef, k, X, Y, px, py, oow, s0, t0, r, g, b, a, xt, unit3d):
    """The environments of several texture units, each applied to the previous unit's
    result in unit order (GL 1.5 3.8.13; ff_fragment_shader.cpp emits one texenv per
    enabled unit, the previous unit's result as GL_PREVIOUS), each unit sampled as the
    one-unit kernels sample it: ``tp`` / ``tf`` one row per unit (api/multitexture.py
    MultiStage: the levels of every unit in ``texels``), the projected coordinates of
    the unit in coordinate slot 0 (TP_SLOT: the unit whose state was in place for the
    vertex stage) ``s0``, ``t0`` (the kernel's own), slot j's interpolated at
    A_UNITS + UNIT_COORDS (j - 1); a cube map (TP_CUBE) or 3D (TP_3D) unit reads its r too.  GL_COMBINE units (texture.combine_env) read the primary colour
    as well; with a crossbar source (TP_CROSSBAR) every unit's texel is sampled first into
    ``xt`` (a row per unit), as the program's texture loads come before its texenvs."""
    if tp[0, texture.TP_MULTI_COMBINE]:
        return _multi_combine(texels, tp, tf, coef, k, X, Y, px, py, oow, s0, t0, r, g, b, a, xt, unit3d)
    for u in range(tp.shape[0]):
        r, g, b, a = _unit_sample(texels, tp, tf, coef, k, X, Y, px, py, oow, s0, t0, u, r, g, b, a, False, unit3d)
    return r, g, b, a


@njit(cache=True, error_model="numpy", nogil=True)
def _multi_combine(texels, tp, tf, coef, k, X, Y, px, py, oow, s0, t0, r, g, b, a, xt, unit3d):
    """_multi_texenv with a GL_COMBINE unit (a function of its own: in _multi_texenv's
    loop the combine code made every multi-unit draw about 13 % slower)."""
    crossbar = tp[0, texture.TP_CROSSBAR] != 0
    if crossbar:
        for u in range(tp.shape[0]):
            xt[u, 0], xt[u, 1], xt[u, 2], xt[u, 3] = _unit_sample(texels, tp, tf, coef, k, X, Y, px, py, oow,
                                                                  s0, t0, u, r, g, b, a, True, unit3d)
    prim = (r, g, b, a)
    for u in range(tp.shape[0]):
        tpu, tfu = tp[u], tf[u]
        combine = tpu[texture.TP_MODE_RGB] == texture.ENV_COMBINE
        if not (crossbar or combine):   # (a legacy environment: sampled and applied as before)
            r, g, b, a = _unit_sample(texels, tp, tf, coef, k, X, Y, px, py, oow, s0, t0, u, r, g, b, a, False, unit3d)
            continue
        if crossbar:
            tex = (xt[u, 0], xt[u, 1], xt[u, 2], xt[u, 3])
        else:
            tex = _unit_sample(texels, tp, tf, coef, k, X, Y, px, py, oow, s0, t0, u, r, g, b, a, True, unit3d)
        if combine:
            r, g, b, a = texture.combine_env(tpu, tfu, tex, prim, (r, g, b, a), xt)
        else:
            r, g, b, a = texture.env(tpu, tfu, tex[0], tex[1], tex[2], tex[3], r, g, b, a)
    return r, g, b, a


@njit(cache=True, error_model="numpy", nogil=True)
def _unit_sample(texels, tp, tf, coef, k, X, Y, px, py, oow, s0, t0, u, r, g, b, a, raw, unit3d):
    """Row ``u``'s texel at the pixel (``raw``), or its legacy environment applied to
    (r, g, b, a), sampled as the one-unit kernels sample it."""
    w0, wx, wy = coef[k, 0, A_W], coef[k, 1, A_W], coef[k, 2, A_W]
    slot = tp[u, texture.TP_SLOT]
    c = A_TEX if slot == 0 else A_UNITS + UNIT_COORDS * (slot - 1)
    ts0, tsx, tsy = coef[k, 0, c], coef[k, 1, c], coef[k, 2, c]
    tt0, ttx, tty = coef[k, 0, c + 1], coef[k, 1, c + 1], coef[k, 2, c + 1]
    tq0, tqx, tqy = coef[k, 0, c + 2], coef[k, 1, c + 2], coef[k, 2, c + 2]
    tpu, tfu = tp[u], tf[u]
    if tpu[texture.TP_CUBE] or (unit3d is not None and tpu[texture.TP_3D]):
        # a cube map or a 3D texture: s, t, r over q as the one-unit cube and 3D kernels
        # interpolate them (r at A_TEX_R for slot 0, after q for the others), its face or
        # slices and LOD as theirs (``unit3d`` None: no 3D unit, its code pruned)
        c = A_TEX_R if slot == 0 else c + 3
        tr0, trx, tr_y = coef[k, 0, c], coef[k, 1, c], coef[k, 2, c]
        lod = tpu[texture.TP_MIP] != texture.MIP_NONE or tpu[texture.TP_MIN_LINEAR] != tpu[texture.TP_LINEAR]
        three_d = False
        if unit3d is not None:
            if tpu[texture.TP_3D]:
                tex = _unit_texel_3d(texels, tpu, tfu, X, Y, px, py, oow, w0, wx, wy, ts0, tsx, tsy, tt0, ttx,
                                     tty, tr0, trx, tr_y, tq0, tqx, tqy, lod)
                three_d = True
        if not three_d:
            cs, ct, cr = _cube_coord_at(px, py, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y,
                                        tq0, tqx, tqy)
            if lod:
                rho2, block_linear = _cube_lod(X, Y, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y,
                                               tq0, tqx, tqy, tpu, tfu)
                tex = texture.cube_texel_mip(texels, tpu, tfu, cs, ct, cr, rho2, block_linear)
            else:
                tex = texture.cube_texel(texels, tpu, tfu, cs, ct, cr)
        if raw:
            return tex
        return texture.env(tpu, tfu, tex[0], tex[1], tex[2], tex[3], r, g, b, a)
    if slot == 0:
        s, t = s0, t0
    else:
        ts = np.float32(fma32(tsy, py, fma32(tsx, px, ts0)) * oow)
        tt = np.float32(fma32(tty, py, fma32(ttx, px, tt0)) * oow)
        tq = np.float32(fma32(tqy, py, fma32(tqx, px, tq0)) * oow)
        rq = np.float32(_F1 / tq)
        s, t = np.float32(ts * rq), np.float32(tt * rq)
    if tpu[texture.TP_MIP] != texture.MIP_NONE or tpu[texture.TP_MIN_LINEAR] != tpu[texture.TP_LINEAR]:
        qx, qy = np.float32(X & ~1), np.float32(Y & ~1)
        rho2 = _quad_rho2_at(qx, qy, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tq0, tqx, tqy, tpu)
        pair_rho2 = rho2
        if tpu[texture.TP_PAIR]:
            pair_rho2 = _quad_rho2_at(np.float32((X & ~1) ^ 2), qy, w0, wx, wy, ts0, tsx, tsy, tt0, ttx,
                                      tty, tq0, tqx, tqy, tpu)
        if raw:
            return texture.texel_mip(texels, tpu, tfu, s, t, rho2, pair_rho2)
        return texture.texenv_mip(texels, tpu, tfu, s, t, rho2, pair_rho2, r, g, b, a)
    if raw:
        return texture.texel(texels, tpu, tfu, s, t)
    return texture.texenv(texels, tpu, tfu, s, t, r, g, b, a)


@njit(cache=True, error_model="numpy", nogil=True)
def _unit_texel_3d(texels, tpu, tfu, X, Y, px, py, oow, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y,
                   tq0, tqx, tqy, lod):
    """A 3D unit's texel in a multi-unit draw: s, t, r over q as kernels 6 and 7
    interpolate them, one LOD per quad as theirs (``lod``: texel_3d_mip)."""
    ts = np.float32(fma32(tsy, py, fma32(tsx, px, ts0)) * oow)
    tt = np.float32(fma32(tty, py, fma32(ttx, px, tt0)) * oow)
    tq = np.float32(fma32(tqy, py, fma32(tqx, px, tq0)) * oow)
    tr = np.float32(fma32(tr_y, py, fma32(trx, px, tr0)) * oow)
    rq = np.float32(_F1 / tq)
    s, t, q3 = np.float32(ts * rq), np.float32(tt * rq), np.float32(tr * rq)
    if not lod:
        return texture.texel_3d(texels, tpu, tfu, s, t, q3)
    qx, qy = np.float32(X & ~1), np.float32(Y & ~1)
    rho2 = _quad_rho2_3d_at(qx, qy, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty, tr0, trx, tr_y, tq0, tqx, tqy, tpu)
    pair_rho2 = rho2
    if tpu[texture.TP_PAIR]:
        pair_rho2 = _quad_rho2_3d_at(np.float32((X & ~1) ^ 2), qy, w0, wx, wy, ts0, tsx, tsy, tt0, ttx, tty,
                                     tr0, trx, tr_y, tq0, tqx, tqy, tpu)
    return texture.texel_3d_mip(texels, tpu, tfu, s, t, q3, rho2, pair_rho2)


SMOOTH_POINT, SMOOTH_LINE = 1, 2


@njit(cache=True, error_model="numpy", inline="always")
def _aa_point_coverage(x, y, k, one):
    """nir_lower_aapoint_fs (Mesa 22.3): d = x*x + y*y, the fragment killed when
    one < d; coverage (1 - d) * (1 / (1 - k)) -- but selected where k >= d, and 1 beyond
    (the select is the other way round from the TGSI version it was ported from, so
    the disc's inside gets the ramp, up to 1/(1-k) > 1 at the centre, and its rim full
    alpha: measured on libosmesa6 with a float buffer, alpha 0.25 gives 0.51 at the
    centre of a size-7 point and 0.25 at its rim).  ``one`` is the interpolated 1."""
    d = np.float32(np.float32(x * x) + np.float32(y * y))
    cov = np.float32(np.float32(_F1 / np.float32(one - k)) * np.float32(one - d))
    sel = cov if k >= d else one
    return sel, not (one < d)


@njit(cache=True, error_model="numpy", inline="always")
def _aa_line_coverage(x, hw, z, hl):
    """nir_lower_aaline_fs: sat(hw - |x|) * min(sat(hl - |z|), 2 * hl - 1): a pixel's
    ramp across the line (hw - |x|: 1 within hw - 1 of the centre line) times the ramp
    at the ends, which a line shorter than a pixel (2 * hl - 1 = its length) caps."""
    across = fragment.clamp01(np.float32(hw - abs(x)))
    along = fragment.clamp01(np.float32(hl - abs(z)))
    length = np.float32(np.float32(hl * np.float32(2.0)) - _F1)
    if length < _F1:
        along = np.float32(along * np.float32(length / hl))
    return np.float32(across * along)


def draw_region(fb, rs):
    """Framebuffer intersected with the scissor, inclusive, gallium rows (y down)."""
    x0, y0, x1, y1 = 0, 0, fb.width - 1, fb.height - 1
    if rs.scissor_test:
        sx, sy, sw, sh = (int(v) for v in rs.scissor)
        x0, x1 = max(x0, sx), min(x1, sx + sw - 1)
        y0, y1 = max(y0, fb.height - (sy + sh)), min(y1, fb.height - sy - 1)
    return np.array([x0, y0, x1, y1], np.int64)


def shade_key(rs, flat=None, triangles=True):
    """The _shade_kernel key for raster state ``rs`` (``flat``: the primitive's own
    flatness when it is not rs.flat: points and lines, which have no polygon offset)."""
    blend = False
    if rs.blend:
        blend = (int(rs.blend_src), int(rs.blend_dst))
        if (blend not in COMPILED_BLEND_FUNCS or blend != (rs.blend_src_alpha, rs.blend_dst_alpha)
                or rs.blend_equation_rgb != fragment.GL_FUNC_ADD or rs.blend_equation_alpha != fragment.GL_FUNC_ADD):
            blend = (-1, -1)
    tex = rs.texture
    return (bool(rs.flat if flat is None else flat), bool(rs.separate_specular), bool(rs.alpha_test),
            (32 if rs.depth_bits == 32 else True) if rs.depth_test else False, blend, bool(rs.fog),
            False if tex is None else tex.kernel, extra_flags(rs, triangles) is not _NO_EXTRAS)


def _shade(fb, rs, planes, box, coef, n, flat, triangles=False, smooth=0):
    if n == 0:
        return
    pixels = fb.width * fb.height
    tileable = pixels >= TILE_MIN_PIXELS and n <= TILE_MAX_PRIMITIVES
    tile_min = max(TILE_MIN_OVERDRAW * pixels, TILE_MIN_MEAN_BOX * n)
    covered = box_pixels(box, n, max(PARALLEL_MIN_PIXELS, tile_min) if tileable else PARALLEL_MIN_PIXELS)
    parallel = threads.THREADS > 1 and covered >= PARALLEL_MIN_PIXELS
    tiled = tileable and covered >= tile_min
    tex = rs.texture
    kernel = _shade_kernel(*shade_key(rs, flat, triangles), smooth)
    fogp = _NO_FOG
    if rs.fog:
        fogp = np.asarray(rs.fog_params, np.float32)
    xflags = extra_flags(rs, triangles)
    args = (None, fb.depth, planes, box, coef, n, 0, fb.height,
            int(rs.depth_func), bool(rs.depth_mask), int(rs.alpha_func),
            np.float32(rs.alpha_ref), fragment.blend_params(rs),
            fragment.color_mask_bits(rs.color_mask), fogp,
            *((tex.texels, tex.tp, tex.tf) if tex is not None else _NO_TEXTURE), *stencil_buffers(fb, rs),
            logic_masks(rs), stipple_rows(rs) if triangles else _NO_STIPPLE, xflags, int(rs.fog or 0), smooth)

    def shade():      # (into each draw buffer: Framebuffer.each_draw_buffer)
        a = (fb.color32,) + args[1:]
        if parallel:
            nbands = threads.THREADS
            threads.run_parts(lambda k: kernel(*a, nbands, k, k + 1, tiled), nbands)
        else:
            kernel(*a, 1, 0, 1, tiled)
        if len(xflags) > X_COUNT and xflags[X_COUNT]:
            count_samples(rs, int(xflags[X_COUNT + 1:].sum()))
            xflags[X_COUNT] = 0     # (a second draw buffer sees the same fragments: counted once)
    fb.each_draw_buffer(shade)


def count_samples(rs, n):
    """Add ``n`` passing fragments to the active occlusion queries of ``rs``."""
    for q in rs.sample_queries:
        q.samples += n


# the texture arguments of an untextured kernel (never read)
_NO_TEXTURE = (np.zeros((1, 1, 4), np.uint8), np.zeros(texture.TP_SIZE, np.int64),
               np.zeros(texture.TF_SIZE, np.float32))
_NO_STENCIL = (np.zeros((1, 1), np.uint8), np.zeros(7, np.int32))
_NO_FOG = np.zeros(7, np.float32)
_NO_STIPPLE = np.full(32, 0xFFFFFFFF, np.int64)
# extra_flags: which of the stages the ``extras`` kernels switch at run time are on
X_STENCIL, X_LOGIC, X_OFFSET, X_STIPPLE, X_COUNT = range(5)
_NO_EXTRAS = np.zeros(4, np.int64)
_extra_arrays = {}


def extra_flags(rs, triangles=True):
    """The ``xflags`` a kernel takes: per X_* stage 1 when it is on for ``rs`` (polygon
    offset and stipple only for triangles), or _NO_EXTRAS itself when none is, which
    selects a kernel without them (shade_key)."""
    flags = (int(rs.stencil is not None), int(rs.logic_op is not None),
             int(triangles and rs.offset is not None), int(triangles and rs.polygon_stipple is not None))
    if rs.sample_queries:
        return counting_flags(flags)
    if not any(flags):
        return _NO_EXTRAS
    arr = _extra_arrays.get(flags)
    if arr is None:
        arr = _extra_arrays[flags] = np.array(flags, np.int64)
    return arr


def counting_flags(flags):
    """``flags`` with the occlusion counter: X_COUNT set and a zeroed count per band
    after it (a new array per draw: the kernel writes the counts into it)."""
    arr = np.zeros(X_COUNT + 2 + threads.THREADS, np.int64)
    arr[:X_COUNT] = flags[:X_COUNT]
    arr[X_COUNT] = 1
    return arr


_stipple_arrays = {}


def stipple_rows(rs):
    """The polygon stipple rows a kernel takes (int64, by gallium row mod 32), or all
    ones, never read, when it is off."""
    rows = rs.polygon_stipple
    if rows is None:
        return _NO_STIPPLE
    arr = _stipple_arrays.get(rows)
    if arr is None:
        if len(_stipple_arrays) > 64:
            _stipple_arrays.clear()
        arr = _stipple_arrays[rows] = np.array(rows, np.int64)
    return arr


def stencil_buffers(fb, rs):
    """The stencil buffer and state a kernel takes: ``sten`` = (func, ref, valuemask,
    writemask, sfail, zfail, zpass op codes) -- rs.stencil, made by Context.raster_state --
    or, with the test off, placeholders that are never read."""
    if rs.stencil is None:
        return _NO_STENCIL
    return fb.stencil, np.array(rs.stencil, np.int32)


_COPY_MASKS = fragment.logic_masks(0x1503)


def logic_masks(rs):
    """The glLogicOp masks a kernel takes (GL_COPY's, never read, when it is off)."""
    return _COPY_MASKS if rs.logic_op is None else fragment.logic_masks(rs.logic_op)


_record_pool = [None]    # raster records kept between draws (setup fills them, shading reads)
_POOL_MAX = 1 << 22       # records worth keeping (about 1 GB would be too much to hold on to)


def _records(fb, m, ncoef=NCOEF):
    """Records for m primitives: views of buffers kept between draws, so that a large
    draw does not page-fault fresh memory in every frame (draws run one at a time: the
    draws queued on ``fb`` are rasterised first, as they use the same buffers).
    ``ncoef``: more coefficients than NCOEF (a multi-unit draw): arrays of their own."""
    fb.flush()
    if ncoef > NCOEF:
        return (np.empty((m, 4, 3), np.int64), np.empty((m, 4), np.int64), np.empty((m, 3, ncoef), np.float32))
    pool = _record_pool[0]
    if pool is None or len(pool[1]) < m:
        if m > _POOL_MAX:
            return (np.empty((m, 4, 3), np.int64), np.empty((m, 4), np.int64),
                    np.empty((m, 3, NCOEF), np.float32))
        size = max(m, 1024)
        pool = _record_pool[0] = (np.empty((size, 4, 3), np.int64), np.empty((size, 4), np.int64),
                                  np.empty((size, 3, NCOEF), np.float32))
    return pool[0][:m], pool[1][:m], pool[2][:m]


def _prepare(win, col):
    win = np.ascontiguousarray(win, np.float32)
    col = np.ascontiguousarray(col, np.float32)
    return win, col


# Draws of fewer triangles than this wait on the framebuffer (TriangleQueue) to be
# rasterised with the following draws of the same raster state: 200 small objects then
# cost one setup and one shading call, not 200 of each
QUEUE_MAX_TRIANGLES = 4096


class TriangleQueue:
    """Triangle draws of one raster state, in order, not yet rasterised.

    Rasterising them as one batch gives the same pixels as one draw after the other:
    setup is per triangle, and the shading kernels visit the primitives in order for
    every pixel (as one large draw does).  The framebuffer flushes the queue before its
    buffers are used by anything else (framebuffer.py); a draw of another raster state,
    or a large draw, flushes it first (draw_triangles)."""
    __slots__ = ("rs", "parts", "triangles")

    def __init__(self, rs):
        self.rs, self.parts, self.triangles = rs, [], 0

    def flush(self, fb):
        parts = self.parts
        if len(parts) == 1:
            win, col, bcol, tris = parts[0]
        else:
            base = np.cumsum([0] + [len(p[0]) for p in parts[:-1]])
            win = np.concatenate([p[0] for p in parts])
            col = np.concatenate([p[1] for p in parts])
            bcol = None if parts[0][2] is None else np.concatenate([p[2] for p in parts])
            tris = np.concatenate([p[3] + np.int32(b) for p, b in zip(parts, base.tolist())])
        _draw_triangles_now(fb, self.rs, win, col, bcol, tris)


def draw_triangles(fb, rs, win, col, bcol, tris):
    """Rasterise triangles ``tris`` (indices into win/col/bcol), now or queued."""
    win, col = _prepare(win, col)
    tris = np.ascontiguousarray(tris, np.int32).reshape(-1, 3)
    if rs.two_side:     # (no back colours given: the back faces take the front ones)
        bcol = col if bcol is None else np.ascontiguousarray(bcol, np.float32)
    else:
        bcol = None
    q = fb.pending
    if q is not None and (q.rs is not rs or q.triangles + len(tris) > QUEUE_MAX_TRIANGLES):
        fb.flush()
        q = None
    if len(tris) >= QUEUE_MAX_TRIANGLES:
        _draw_triangles_now(fb, rs, win, col, bcol, tris)
        return
    if q is None:
        q = fb.pending = TriangleQueue(rs)
    q.parts.append((win, col, bcol, tris))
    q.triangles += len(tris)


def _draw_triangles_now(fb, rs, win, col, bcol, tris):
    if compile_ahead._jobs:
        compile_ahead.wait(rs)      # its kernels may be compiling in another process
    two_side = bcol is not None
    bcol = bcol if two_side else col
    m = len(tris)
    na = NATTR_TEX + rs.texture.ncoords - 3 if rs.texture is not None else (
        NATTR if rs.fog else (A_FOG if rs.separate_specular else A_COL + 4))
    planes, box, coef = _records(fb, m, na)
    state = (bool(rs.flat), bool(rs.front_ccw), bool(rs.cull_front), bool(rs.cull_back), draw_region(fb, rs),
             planes, box, coef, na,
             *((np.float32(rs.offset[0]), offset_units(rs.offset[1], rs.depth_bits)) if rs.offset else (_F0, _F0)))
    _set_up_and_shade(fb, rs, m, PARALLEL_MIN_TRIANGLES, (planes, box, coef), True,
                      lambda lo, hi: setup_triangle_range(win, col, bcol, two_side, tris, lo, hi, *state))


def _set_up_and_shade(fb, rs, m, parallel_min, records, triangles, setup):
    """Set up primitives 0 .. m - 1 (``setup(lo, hi)``: the records of those of lo .. hi - 1
    that draw something, compacted at lo, lo + 1, ...; returns how many) and shade them.
    From ``parallel_min`` primitives on, the setup runs in parts on all cores; a part's
    unused tail is given empty boxes (the shading loop skips them) when it is short, else
    the records before it are shaded first and the next part's after them -- the
    primitives drawn in order either way, so the pixels are the same.  (Filling every
    tail, as before, cost a 1M-triangle sphere with its back faces culled ~5 ms a frame,
    filling and skipping ~250k records a part; a second shading call costs a wake-up of
    the other thread, ~0.1-0.25 ms here: about what filling 16k costs.)"""
    planes, box, coef = records
    flat = rs.flat
    if m < parallel_min or threads.THREADS <= 1:
        _shade(fb, rs, planes, box, coef, setup(0, m), flat, triangles)
        return
    first = end = 0
    for lo, hi, count in threads.run_ranges(setup, m):
        if lo - end > FILL_TAIL_MAX:
            _shade(fb, rs, planes[first:], box[first:], coef[first:], end - first, flat, triangles)
            first = lo
        else:
            box[end:lo] = _EMPTY_BOX
        end = lo + count
    _shade(fb, rs, planes[first:], box[first:], coef[first:], end - first, flat, triangles)


def draw_lines(fb, rs, win, col, bcol, segs):
    """Points and lines are never culled and always use the front colours."""
    win, col = _prepare(win, col)
    segs = np.ascontiguousarray(segs, np.int32).reshape(-1, 2)
    if rs.line_smooth:
        _draw_smooth(fb, rs, *smooth.line_quads(win, col, segs, rs.line_width, rs.flat), SMOOTH_LINE)
        return
    records = _records(fb, len(segs), col.shape[1] + A_COL)
    flat, width, region = bool(rs.flat), np.float32(rs.line_width), draw_region(fb, rs)
    _set_up_and_shade(fb, rs, len(segs), PARALLEL_MIN_LINES_POINTS, records, False,
                      lambda lo, hi: setup_lines(win, col, segs, lo, hi, flat, width, region, *records))


def draw_points(fb, rs, win, col, bcol, pts, psize=None):
    """``psize``: None, or the per-vertex point sizes (pipeline/vertex.point_sizes)."""
    win, col = _prepare(win, col)
    pts = np.ascontiguousarray(pts, np.int32).ravel()
    if rs.point_smooth:
        _draw_smooth(fb, rs, *smooth.point_quads(win, col, pts, rs.point_size, psize), SMOOTH_POINT)
        return
    planes, box, coef = _records(fb, len(pts), col.shape[1] + A_COL)
    sizes = np.full(1, rs.point_size, np.float32) if psize is None else psize
    if rs.point_sprite:
        n = setup_sprites(win, col, pts, bool(rs.flat), sizes, draw_region(fb, rs),
                          rs.sprite_replace and rs.texture is not None, rs.sprite_lower_left, planes, box, coef)
        _shade(fb, rs, planes, box, coef, n, rs.flat)
        return
    flat, region = bool(rs.flat), draw_region(fb, rs)
    _set_up_and_shade(fb, rs, len(pts), PARALLEL_MIN_LINES_POINTS, (planes, box, coef), False,
                      lambda lo, hi: setup_points(win, col, pts, lo, hi, flat, sizes, region, planes, box, coef))


def _draw_smooth(fb, rs, win, col, tris, kind):
    """The quads of antialiased points or lines (pipeline/smooth.py) through llvmpipe's
    triangle setup -- the draw module binds a rasterizer state without culling, offset or
    stipple for them (draw_get_rasterizer_no_cull), one-sided: the twoside stage ran
    before -- and shaded with the coverage of ``kind`` (SMOOTH_POINT / SMOOTH_LINE).
    Colours are flat from each triangle's last vertex when flat-shaded (all of a quad's
    vertices have the same ones, draw_pipe_flatshade.c having run before)."""
    if compile_ahead._jobs:
        compile_ahead.wait(rs)
    m = len(tris)
    if m == 0:
        return
    na = col.shape[1] + A_COL      # (A_AA + 4, or a multi-unit draw's further coordinates)
    planes, box, coef = _records(fb, m, na)
    n = setup_triangle_range(win, col, col, False, tris, 0, m, bool(rs.flat), True, False, False,
                             draw_region(fb, rs), planes, box, coef, na, _F0, _F0)
    _shade(fb, rs, planes, box, coef, n, rs.flat, False, kind)
