"""Primitive assembly: glBegin modes -> points, line segments, triangles (Mesa reference 5).

Which vertex order llvmpipe's setup receives decides pixels (setup uses the emitted v0
as its reference), and the *path* decides the quad diagonal:

* no vertex of the batch clipped -> ``lp_setup_vbuf.c`` (``lp_setup_draw_arrays``):
  smooth QUADS split (0,1,2),(0,2,3); flat QUADS (0,1,3),(1,2,3); QUAD_STRIP (0,1,3),(2,0,3).
* any vertex of the batch clipped -> the draw pipeline (``draw_decompose_tmp.h``):
  QUADS (0,1,3),(1,2,3); QUAD_STRIP (2,0,3),(0,1,3).
* indexed draws always use the pipeline-style quad split (``lp_setup_draw_elements``).

The provoking vertex (GL's: last for triangles/strips/fans, 4th for quads, 2i+3 for quad
strips, first for polygons) always ends up *last* in each emitted triangle, so the
rasteriser reads flat colours from ``tris[:, 2]``.  ``edges`` holds the edge flags
(bit i: edge from vertex i to vertex i+1 of the triangle) for glPolygonMode LINE/POINT,
and bit 3 (RESET_STIPPLE) where draw_decompose_tmp.h sets DRAW_PIPE_RESET_STIPPLE: the
line stipple restarts at that triangle's outline (every triangle of a list, strip or
fan; the first of each quad; the first of a polygon).
"""
import numpy as np

from .. import constants as C

ALL_EDGES = 7
RESET_STIPPLE = 8

# independent primitives and the vertex count of one (vbo_merge_draws: the modes whose
# consecutive draws merge)
INDEPENDENT = {C.GL_POINTS: 1, C.GL_LINES: 2, C.GL_TRIANGLES: 3, C.GL_QUADS: 4}


def primitive_count(mode, n):
    """How many primitives ``n`` vertices of ``mode`` make, as GL_PRIMITIVES_GENERATED
    counts them (u_prim.h u_decomposed_prims_for_vertices; measured on libosmesa6): a quad
    and a polygon are one each, an incomplete primitive none."""
    if mode in INDEPENDENT:
        return n // INDEPENDENT[mode]
    if mode == C.GL_LINE_STRIP:
        return max(n - 1, 0)
    if mode == C.GL_LINE_LOOP:
        return n if n >= 2 else 0
    if mode in (C.GL_TRIANGLE_STRIP, C.GL_TRIANGLE_FAN):
        return max(n - 2, 0)
    if mode == C.GL_QUAD_STRIP:
        return (n - 2) // 2 if n >= 4 else 0
    return int(n >= 3)       # GL_POLYGON


def continues(prev, mode, first):
    """Does a primitive of ``mode`` starting at vertex ``first`` continue ``prev``
    (mode, first, count) -- the same independent mode, right after a whole number of its
    primitives -- so that both assemble as one (the same primitives in the same order:
    an independent primitive does not depend on its neighbours)?"""
    pm, pf, pc = prev
    unit = INDEPENDENT.get(mode)
    return pm == mode and unit is not None and pc % unit == 0 and pf + pc == first


def _quad_tris(n, smooth_split):
    q = np.arange(0, n - n % 4, 4, dtype=np.int32)[:, None]
    if smooth_split:
        a = np.hstack([q, q + 1, q + 2]); b = np.hstack([q, q + 2, q + 3])
        ea, eb = 0b1011, 0b110     # (0,1,2): edges 01,12 ; (0,2,3): edges 23,30
    else:
        a = np.hstack([q, q + 1, q + 3]); b = np.hstack([q + 1, q + 2, q + 3])
        ea, eb = 0b1101, 0b011     # (0,1,3): 01, 30 ; (1,2,3): 12, 23
    return _interleave(a, b), np.tile(np.array([ea, eb], np.int8), len(q))


def _interleave(a, b):
    out = np.empty((2 * len(a), 3), np.int32)
    out[0::2] = a
    out[1::2] = b
    return out


def triangles(mode, n, flat, pipeline, indexed=False):
    """(tris int32 (m,3), edges int8 (m,)) for ``n`` vertices of ``mode``."""
    if mode == C.GL_TRIANGLES:
        t = np.arange(n - n % 3, dtype=np.int32).reshape(-1, 3)
        return t, np.full(len(t), ALL_EDGES | RESET_STIPPLE, np.int8)
    if mode == C.GL_TRIANGLE_STRIP:
        k = np.arange(max(n - 2, 0), dtype=np.int32)
        odd = k & 1
        t = np.stack([k + odd, k + 1 - odd, k + 2], axis=1).astype(np.int32)
        return t, np.full(len(t), ALL_EDGES | RESET_STIPPLE, np.int8)
    if mode == C.GL_TRIANGLE_FAN:
        k = np.arange(max(n - 2, 0), dtype=np.int32)
        t = np.stack([np.zeros_like(k), k + 1, k + 2], axis=1).astype(np.int32)
        return t, np.full(len(t), ALL_EDGES | RESET_STIPPLE, np.int8)
    if mode == C.GL_QUADS:
        return _quad_tris(n, smooth_split=not (flat or pipeline or indexed))
    if mode == C.GL_QUAD_STRIP:
        q = np.arange(0, 2 * ((n - 2) // 2), 2, dtype=np.int32)[:, None] if n >= 4 else np.zeros((0, 1), np.int32)
        if pipeline or indexed:
            a = np.hstack([q + 2, q, q + 3]); b = np.hstack([q, q + 1, q + 3])
            ea, eb = 0b1101, 0b011
        else:
            a = np.hstack([q, q + 1, q + 3]); b = np.hstack([q + 2, q, q + 3])
            ea, eb = 0b1011, 0b101
        return _interleave(a, b), np.tile(np.array([ea, eb], np.int8), len(q))
    if mode == C.GL_POLYGON:
        k = np.arange(max(n - 2, 0), dtype=np.int32)
        t = np.stack([k + 1, k + 2, np.zeros_like(k)], axis=1).astype(np.int32)
        # edges: (k+1,k+2) always; (0,k+1) only for the first; (k+2,0) only for the last
        e = np.full(len(t), 0b001, np.int8)
        if len(t):
            e[0] |= 0b100 | RESET_STIPPLE
            e[-1] |= 0b010
        return t, e
    raise ValueError(mode)


def lines(mode, n):
    """Segments int32 (m,2) for the line modes; the provoking vertex is the second."""
    if mode == C.GL_LINES:
        return np.arange(n - n % 2, dtype=np.int32).reshape(-1, 2)
    k = np.arange(max(n - 1, 0), dtype=np.int32)
    s = np.stack([k, k + 1], axis=1)
    if mode == C.GL_LINE_LOOP and n >= 2:
        s = np.vstack([s, np.array([[n - 1, 0]], np.int32)])
    return s.astype(np.int32)


def index_triangles(mode, idx, flat, pipeline):
    """Triangles for an index list (glDrawElements): assembled on positions, then mapped."""
    if mode == C.GL_TRIANGLES:     # the list itself, three at a time
        n = len(idx) - len(idx) % 3
        return idx[:n].reshape(-1, 3), np.full(n // 3, ALL_EDGES | RESET_STIPPLE, np.int8)
    t, e = triangles(mode, len(idx), flat, pipeline, indexed=True)
    return idx[t], e


def facing_det(win, tris):
    """draw_pipe_cull.c: det = ex*fy - ey*fx from float window positions (gallium y down)."""
    v0 = win[tris[:, 0]]; v1 = win[tris[:, 1]]; v2 = win[tris[:, 2]]
    ex = v0[:, 0] - v2[:, 0]; ey = v0[:, 1] - v2[:, 1]
    fx = v1[:, 0] - v2[:, 0]; fy = v1[:, 1] - v2[:, 1]
    return ex * fy - ey * fx
