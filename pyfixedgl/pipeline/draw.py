"""One batch through the pipeline: vertex stage -> assembly -> clipping -> rasterisation.

Called at glEnd, glDrawArrays/glDrawElements and display-list replay with the batch's
vertex data as numpy arrays.  Mirrors llvmpipe's draw module: every vertex is shaded,
clip-tested and viewport-transformed once; if *any* vertex of the batch has a clip bit
set the batch takes the pipeline path (which changes the quad split, reference 5).
"""
import dataclasses

import numpy as np

from .. import constants as C
from . import assemble, clip, raster
from .vertex import EXACT, MODES, transform_kernel

# batches at least this large are shaded with the parallel vertex kernel (both cores);
# below it the thread start-up costs more than it saves
PARALLEL_MIN_VERTICES = 20000

POINT_MODES = (C.GL_POINTS,)
LINE_MODES = (C.GL_LINES, C.GL_LINE_STRIP, C.GL_LINE_LOOP)


def _derived_state(ctx, mats, color_varies):
    """Everything the vertex stage derives from the GL state on the CPU (Mesa's
    _mesa_update_state), computed again only after a state change: ``ctx.state_serial``
    moves at every FLUSH_VERTICES point, so a run of draws with unchanged state (the
    strips of a GLUT sphere, a display list's batches) pays for it once."""
    per_vertex_material = len(mats) > 1
    cache_key = (ctx.state_serial, color_varies)
    cached = ctx.derived_cache
    if not per_vertex_material and cached is not None and cached[0] == cache_key:
        return cached[1]
    key, lights, invt, nscale, lm_amb = ctx.vertex_setup(mats, per_vertex_material, color_varies)
    planes = ctx.user_clip_planes()
    if len(planes) == 0:
        planes = np.zeros((1, 4), np.float32)
    scale, trans = ctx.viewport_xform()
    mode = MODES[ctx.mode]
    mvp, mv = ctx.mvp(), ctx.modelview.m
    if mode == EXACT:
        # the GL formula in float64 (matrices as built, then promoted)
        lights, invt, nscale, lm_amb, mvp, mv, planes, scale, trans = (
            np.asarray(a, np.float64) for a in (lights, invt, nscale, lm_amb, mvp, mv, planes, scale, trans))
    derived = (key + (mode,), None, lights, invt, nscale, lm_amb, mvp, mv,
               planes, scale, trans, ctx.raster_state())
    if not per_vertex_material:
        ctx.derived_cache = (cache_key, derived)
    return derived


def shade(ctx, pos, nrm, col, mat_index, mats, color_varies=False):
    """Run the vertex stage. Returns clip, win, clipmask, attr (n,8 or 16), vp scale/trans, planes,
    two-sidedness and the raster state."""
    key, _, lights, invt, nscale, lm_amb, mvp, mv, planes, scale, trans, rs = \
        _derived_state(ctx, mats, color_varies)
    n = len(pos)
    kern = transform_kernel(key + (n >= PARALLEL_MIN_VERTICES,))
    if key[-1] == EXACT:
        pos, nrm, col, mats = (np.asarray(a, np.float64) for a in (pos, nrm, col, mats))
    clip_pos = np.empty((n, 4), np.float32)
    win = np.empty((n, 4), np.float32)
    mask = np.empty(n, np.int32)
    two = key[3]
    attr = np.empty((n, 16 if two else 8), np.float32)
    front = attr[:, :8]
    back = attr[:, 8:] if two else front
    kern(pos, nrm, col, mat_index, mats, lm_amb, lights, mvp, mv, invt, nscale, planes,
         scale, trans, clip_pos, win, mask, front, back)
    return clip_pos, win, mask, attr, scale, trans, planes, two, rs


def draw(ctx, mode, pos, nrm, col, mat_index, mats, color_varies=False, indices=None):
    """Draw ``mode`` from per-vertex arrays; ``indices`` (int32) for indexed draws."""
    n = len(pos)
    if n == 0:
        return
    clip_pos, win, mask, attr, scale, trans, planes, two, rs = shade(ctx, pos, nrm, col, mat_index, mats,
                                                                      color_varies)
    fb = ctx.fb
    idx = np.arange(n, dtype=np.int32) if indices is None else indices.astype(np.int32)
    if indices is not None:
        used = mask[idx] if len(idx) else mask[:0]
    else:
        used = mask
    # draw_pt_fetch_shade_pipeline_llvm.c: any clipped vertex, or an unfilled polygon mode
    # (lp_state_rasterizer.c need_pipeline), sends the whole batch down the draw pipeline
    unfilled = tuple(ctx.polygon_mode) != (C.GL_FILL, C.GL_FILL) and mode not in POINT_MODES + LINE_MODES
    pipeline_path = bool(used.any()) or unfilled

    def split(a):
        return (a[:, :8], a[:, 8:]) if two else (a, None)

    if mode in POINT_MODES:
        pts = idx[(mask[idx] == 0) & np.isfinite(win[idx, :2]).all(axis=1)]   # clip_point
        f, b = split(attr)
        raster.draw_points(fb, rs, win, f, b, pts)
        return
    if mode in LINE_MODES:
        segs = idx[assemble.lines(mode, len(idx))]
        if pipeline_path:
            segs, clip_pos, attr, win = clip.clip_lines(segs, mask, clip_pos, attr, win, planes, scale, trans,
                                                         rs.flat)
        segs = segs[np.isfinite(win[:, :2]).all(axis=1)[segs].all(axis=1)]
        f, b = split(attr)
        raster.draw_lines(fb, rs, win, f, b, segs)
        return
    if indices is None:
        tris, edges = assemble.triangles(mode, n, rs.flat, pipeline_path)
    else:
        tris, edges = assemble.index_triangles(mode, idx, rs.flat, pipeline_path)
    if pipeline_path:
        tris, edges, clip_pos, attr, win = clip.clip_triangles(tris, edges, mask, clip_pos, attr, win, planes,
                                                                scale, trans, rs.flat)
    finite = np.isfinite(win[:, :2]).all(axis=1)
    if not finite.all():
        keep = finite[tris].all(axis=1)       # a NaN or infinite window position draws nothing
        tris, edges = tris[keep], edges[keep]
    f, b = split(attr)
    front_mode, back_mode = ctx.polygon_mode
    if front_mode == C.GL_FILL and back_mode == C.GL_FILL:
        raster.draw_triangles(fb, rs, win, f, b, tris)
        return
    _draw_unfilled(ctx, rs, fb, win, f, b, tris, edges)


def _draw_unfilled(ctx, rs, fb, win, f, b, tris, edges):
    """draw_pipe_unfilled.c after draw_pipe_cull.c / draw_pipe_twoside.c (float determinant)."""
    det = assemble.facing_det(win, tris)
    ccw = det < 0
    front = ccw == rs.front_ccw
    keep = det != 0
    keep &= ~((front & rs.cull_front) | (~front & rs.cull_back))
    col = f
    if b is not None:
        # twoside stage: back-facing triangles take the back colours
        col = f.copy()
        # vertices shared by front and back triangles need their own copies
        tris = tris.copy()
        extra = []
        base = len(col)
        remap = {}
        for k in np.nonzero(keep & ~front)[0]:
            for j in range(3):
                v = int(tris[k, j])
                if v not in remap:
                    remap[v] = base + len(extra)
                    extra.append(v)
                tris[k, j] = remap[v]
        if extra:
            extra = np.array(extra, np.int64)
            col = np.vstack([col, b[extra]])
            win = np.vstack([win, win[extra]])
    front_mode, back_mode = ctx.polygon_mode
    rs_lines = dataclasses.replace(rs, cull_front=False, cull_back=False, two_side=False)
    segs, pts = [], []
    for k in np.nonzero(keep)[0]:
        pm = front_mode if front[k] else back_mode
        v0, v1, v2 = (int(x) for x in tris[k])
        e = int(edges[k])
        if pm == C.GL_FILL:
            raster.draw_triangles(fb, rs, win, col, None, tris[k:k + 1])
            continue
        order = ((4, v2, v0), (1, v0, v1), (2, v1, v2))   # draw_pipe_unfilled.c: edges 2, 0, 1
        for bit, a, c in order:
            if e & bit:
                (segs if pm == C.GL_LINE else pts).append((a, c) if pm == C.GL_LINE else a)
    if segs:
        raster.draw_lines(fb, rs_lines, win, col, None, np.array(segs, np.int32).reshape(-1, 2))
    if pts:
        raster.draw_points(fb, rs_lines, win, col, None, np.array(pts, np.int32))
