"""Antialiased points and lines (GL_POINT_SMOOTH, GL_LINE_SMOOTH) as llvmpipe draws them.

llvmpipe has no antialiased primitives of its own: the draw module's aapoint and aaline
stages (Mesa 22.3 src/gallium/auxiliary/draw/draw_pipe_aapoint.c, draw_pipe_aaline.c)
turn each point or line into a quad of two triangles whose vertices carry one more
generic attribute, and lower the fragment shader so that its alpha output is multiplied
by a coverage computed from that attribute (src/gallium/auxiliary/nir/nir_draw_helpers.c
nir_lower_aapoint_fs / nir_lower_aaline_fs).  The triangles then go through llvmpipe's
ordinary triangle setup (pipeline/raster.py), with culling off (draw_get_rasterizer_no_cull).

This module builds those quads (in C float, as the stages do on the CPU); the coverage
itself is computed per fragment by the shading kernel (raster._shade_kernel ``smooth``).
The extra attribute is ``aa`` = 4 columns appended to the colour array (raster.A_AA).
"""
import numpy as np

f32 = np.float32
_AA_COL = 12          # raster.A_AA - raster.A_COL: the colour-array column of the aa attribute
_COLS = _AA_COL + 4


_FLAT_COLS = 7        # primary rgba and secondary rgb: the attributes the flatshade stage copies


def _expanded(col, src, aa, flat_src=None):
    """The colour array of the quad vertices: vertex ``src[i]``'s attributes (dup_vert),
    its colours from vertex ``flat_src[i]`` if given, and the aa attribute ``aa[i]``
    (a multi-unit draw's columns go on past it: its aa slots are zeros until here)."""
    out = np.zeros((len(src), max(_COLS, col.shape[1])), np.float32)
    out[:, :col.shape[1]] = col[src]
    if flat_src is not None:
        out[:, :_FLAT_COLS] = col[flat_src, :_FLAT_COLS]
    out[:, _AA_COL:_COLS] = aa
    return out


def point_radius(point_size, psize, pts):
    """aapoint_first_point / aapoint_point: half the per-vertex size when the vertex
    program writes one (the point-size attenuation, point_size_per_vertex), else
    half the state's point size, but 1 for sizes up to 2 (a point of size 1 is a disc
    of diameter 2)."""
    if psize is not None:
        return f32(0.5) * psize[pts]
    r = f32(1.0) if point_size <= 2.0 else f32(f32(0.5) * f32(point_size))
    return np.full(len(pts), r, np.float32)


def point_quads(win, col, pts, point_size, psize=None):
    """Each point as the quad (x -+ r, y -+ r) of triangles (0, 1, 2), (0, 2, 3)
    (aapoint_point).  aa = (-1 or 1, -1 or 1, k, 1): the corner's position in the unit
    square and k = (1 - 1/r)^2, the squared distance at which the coverage ramp starts
    (NORMALIZE 0: the shader compares squared distances), in C float: 1 - 2k + k*k."""
    r = point_radius(point_size, psize, pts)
    k = f32(1.0) / r
    k = (f32(1.0) - f32(2.0) * k) + k * k
    n = len(pts)
    src = np.repeat(pts, 4)
    w = win[src].copy()
    sx = np.tile(np.array([-1, 1, 1, -1], np.float32), n)
    sy = np.tile(np.array([-1, -1, 1, 1], np.float32), n)
    rr = np.repeat(r, 4)
    w[:, 0] = np.where(sx < 0, w[:, 0] - rr, w[:, 0] + rr)
    w[:, 1] = np.where(sy < 0, w[:, 1] - rr, w[:, 1] + rr)
    aa = np.stack([sx, sy, np.repeat(k, 4), np.ones(4 * n, np.float32)], axis=1)
    base = 4 * np.arange(n, dtype=np.int32)[:, None]
    tris = (base + np.array([[0, 1, 2], [0, 2, 3]], np.int32).reshape(1, 6)).reshape(-1, 3)
    return w, _expanded(col, src, aa), tris


def line_half_width(line_width):
    """aaline_first_line: 1 for widths up to 1, else w / 2 + 1/2 (the quad is a pixel
    wider than the line: half a pixel of ramp on each side)."""
    return f32(1.0) if line_width <= 1.0 else f32(f32(f32(0.5) * f32(line_width)) + f32(0.5))


def line_quads(win, col, segs, line_width, flat=False):
    """Each line (window positions p0 -> p1) as a quad half_width to each side and half a
    pixel longer at each end (aaline_line), corners 0, 1 at p0 and 2, 3 at p1 (copies of
    their vertex: colours, depth and texture coordinates are not re-interpolated for the
    longer quad), triangles (2, 1, 0), (3, 1, 2).  aa = (-+hw, hw, -+hl, hl) with hl half
    the length plus 1/2.  Lines of zero length are dropped (their direction is 0/0).
    ``flat``: draw_pipe_flatshade.c runs before the aaline stage and gives the first
    vertex the provoking (last) vertex's colours, so the whole quad has them (measured on
    libosmesa6: a flat red-to-green smooth line is all green)."""
    hw = line_half_width(line_width)
    a, b = segs[:, 0], segs[:, 1]
    dx = win[b, 0] - win[a, 0]
    dy = win[b, 1] - win[a, 1]
    length = np.sqrt(dx * dx + dy * dy)
    keep = length != 0
    a, b, dx, dy, length = a[keep], b[keep], dx[keep], dy[keep], length[keep]
    c_a = dx / length
    s_a = dy / length
    hl = f32(0.5) * length + f32(0.5)
    t_l = f32(0.5)
    n = len(a)
    src = np.stack([a, a, b, b], axis=1).ravel()
    w = win[src].copy()
    along = (-t_l * c_a, -t_l * s_a)     # corners 0, 1 back along the line, 2, 3 forward
    fwd = (t_l * c_a, t_l * s_a)
    side_x, side_y = hw * s_a, hw * c_a  # corners 0, 2 to the one side, 1, 3 to the other
    ox = np.stack([along[0] - side_x, along[0] + side_x, fwd[0] - side_x, fwd[0] + side_x], axis=1).ravel()
    oy = np.stack([along[1] + side_y, along[1] - side_y, fwd[1] + side_y, fwd[1] - side_y], axis=1).ravel()
    w[:, 0] += ox
    w[:, 1] += oy
    sgn = np.tile(np.array([-1, 1, -1, 1], np.float32), n)
    hl4 = np.repeat(hl, 4)
    aa = np.stack([sgn * hw, np.full(4 * n, hw, np.float32), np.tile(np.array([-1, -1, 1, 1], np.float32), n) * hl4,
                   hl4], axis=1)
    base = 4 * np.arange(n, dtype=np.int32)[:, None]
    tris = (base + np.array([[2, 1, 0], [3, 1, 2]], np.int32).reshape(1, 6)).reshape(-1, 3)
    return w, _expanded(col, src, aa, np.repeat(b, 4) if flat else None), tris
