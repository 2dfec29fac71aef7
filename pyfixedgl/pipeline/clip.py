"""Clipping: Sutherland-Hodgman in clip space, as Mesa's draw module does it
(``src/gallium/auxiliary/draw/draw_pipe_clip.c``; Mesa reference 4.3).

A triangle whose vertices' clip masks AND to non-zero is dropped, one whose masks OR
to zero passes untouched, and the rest are clipped plane by plane in bit order
(x <= w, x >= -w, y <= w, y >= -w, z >= -w, z <= w, then the user planes).  New
vertices interpolate the clip position and the colours in clip space (perspective
correct); their window position is ``pos * (1/w) * scale + translate`` in C float (no
FMA, unlike the JIT's viewport for original vertices).  The polygon is emitted as a
fan ``(v[i-1], v[i], v[0])`` with the provoking vertex's colours copied to v[0] when
flat shading.
"""
import numpy as np
from numba import njit

from .arith import ZERO, ONE

# draw_context.c: the six frustum planes
FRUSTUM = np.array([[-1, 0, 0, 1], [1, 0, 0, 1], [0, -1, 0, 1], [0, 1, 0, 1],
                    [0, 0, 1, 1], [0, 0, -1, 1]], np.float32)
MAX_POLY = 2 * (6 + 8) + 1


@njit(cache=True, error_model="numpy", inline="always")
def _dot4(v, p):
    return v[0] * p[0] + v[1] * p[1] + v[2] * p[2] + v[3] * p[3]


@njit(cache=True, error_model="numpy")
def _interp(t, out_i, in_i, clip, attr, win, n_v, vp_scale, vp_trans):
    # LINTERP(t, out, in) = out + t * (in - out), for the clip position and every attribute
    for c in range(4):
        clip[n_v, c] = clip[out_i, c] + t * (clip[in_i, c] - clip[out_i, c])
    for c in range(attr.shape[1]):
        attr[n_v, c] = attr[out_i, c] + t * (attr[in_i, c] - attr[out_i, c])
    oow = ONE / clip[n_v, 3]
    for c in range(3):
        win[n_v, c] = clip[n_v, c] * oow * vp_scale[c] + vp_trans[c]
    win[n_v, 3] = oow


@njit(cache=True, error_model="numpy")
def _copy_rows(src, dst, n):
    """dst[:n] = src[:n], as a loop: Numba's slice assignment (broadcasting, overlap
    checks) made clip_triangles several times slower to compile."""
    for i in range(n):
        for c in range(src.shape[1]):
            dst[i, c] = src[i, c]


@njit(cache=True, error_model="numpy")
def _copy_flat(attr, dst, provoking, other, ncolor):
    """Vertex ``dst`` takes the colours of ``provoking`` and the rest from ``other``:
    colours are 8 columns per face, the fog coordinate (each face's 8th) and the texture
    coordinates (after the colour columns) are not flat attributes.  ``ncolor``: how many
    colour columns there are (8 or 16), or -1: the multiple of 8 below the width (fewer
    than 8 texture columns; a multi-unit draw has more and says)."""
    ncol = (attr.shape[1] >> 3) << 3 if ncolor < 0 else ncolor
    for c in range(attr.shape[1]):
        src = provoking if (c < ncol and (c & 7) != 7) else other
        attr[dst, c] = attr[src, c]


@njit(cache=True, error_model="numpy")
def clip_triangles(tris, edges, clipmask, clip_in, attr_in, win_in, planes, vp_scale, vp_trans, flat, ncolor=-1):
    """Clip ``tris`` (m,3). Returns (tris, edges, clip, attr, win, vertex_edgeflag) with new
    vertices appended.  A new vertex on a frustum plane gets edgeflag false, one on a
    user plane true, one coming back in its predecessor's (draw_pipe_clip.c): the unfilled
    stage draws an edge only where the triangle's edge bit and its first vertex's flag
    are both set."""
    m = tris.shape[0]
    n = clip_in.shape[0]
    n_clipped = 0
    for k in range(m):
        a = clipmask[tris[k, 0]]; b = clipmask[tris[k, 1]]; c = clipmask[tris[k, 2]]
        if (a | b | c) != 0 and (a & b & c) == 0:
            n_clipped += 1
    cap_v = n + n_clipped * (MAX_POLY + 2)
    clip = np.empty((cap_v, 4), np.float32)
    attr = np.empty((cap_v, attr_in.shape[1]), np.float32)
    win = np.empty((cap_v, 4), np.float32)
    _copy_rows(clip_in, clip, n); _copy_rows(attr_in, attr, n); _copy_rows(win_in, win, n)
    vflag = np.ones(cap_v, np.bool_)
    out_t = np.empty((m + n_clipped * MAX_POLY, 3), np.int32)
    out_e = np.empty(m + n_clipped * MAX_POLY, np.int8)
    nt = 0
    nv = n
    inl = np.empty(MAX_POLY + 1, np.int32); outl = np.empty(MAX_POLY + 1, np.int32)
    ine = np.empty(MAX_POLY + 1, np.bool_); oute = np.empty(MAX_POLY + 1, np.bool_)
    for k in range(m):
        a = clipmask[tris[k, 0]]; b = clipmask[tris[k, 1]]; c = clipmask[tris[k, 2]]
        mask = a | b | c
        if mask == 0:
            out_t[nt, 0] = tris[k, 0]; out_t[nt, 1] = tris[k, 1]; out_t[nt, 2] = tris[k, 2]
            out_e[nt] = edges[k]; nt += 1
            continue
        if (a & b & c) != 0:
            continue
        for j in range(3):
            inl[j] = tris[k, j]
            ine[j] = (edges[k] >> j) & 1
        cnt = 3
        ok = True
        while mask != 0 and cnt >= 3:
            p = 0
            while not (mask >> p) & 1:
                p += 1
            mask &= ~(1 << p)
            plane = FRUSTUM[p] if p < 6 else planes[p - 6]
            user = p >= 6
            vprev = inl[0]
            eprev = ine[0]
            dprev = _dot4(clip[vprev], plane)
            if not np.isfinite(dprev):
                ok = False
                break
            inl[cnt] = inl[0]; ine[cnt] = ine[0]
            oc = 0
            for i in range(1, cnt + 1):
                v = inl[i]
                e = ine[i]
                d = _dot4(clip[v], plane)
                if not np.isfinite(d):
                    ok = False
                    break
                if dprev >= ZERO:
                    oute[oc] = eprev; outl[oc] = vprev; oc += 1
                    diff = d < ZERO
                else:
                    diff = not (d < ZERO)
                if diff:
                    denom = d - dprev
                    if d < ZERO:      # going out
                        if -d < dprev:
                            _interp(d / denom, v, vprev, clip, attr, win, nv, vp_scale, vp_trans)
                        else:
                            _interp(-dprev / denom, vprev, v, clip, attr, win, nv, vp_scale, vp_trans)
                        oute[oc] = True if user else eprev
                        vflag[nv] = user
                    else:             # coming back in
                        if -dprev < d:
                            _interp(-dprev / denom, vprev, v, clip, attr, win, nv, vp_scale, vp_trans)
                        else:
                            _interp(d / denom, v, vprev, clip, attr, win, nv, vp_scale, vp_trans)
                        oute[oc] = eprev
                        vflag[nv] = vflag[vprev]
                    outl[oc] = nv; oc += 1; nv += 1
                vprev = v; eprev = e; dprev = d
            if not ok:
                break
            for i in range(oc):
                inl[i] = outl[i]; ine[i] = oute[i]
            cnt = oc
        if not ok or cnt < 3:
            continue
        if flat and inl[0] != tris[k, 2]:
            # copy the provoking vertex's (constant) colours to a duplicate of v[0]
            for c4 in range(4):
                clip[nv, c4] = clip[inl[0], c4]; win[nv, c4] = win[inl[0], c4]
            _copy_flat(attr, nv, tris[k, 2], inl[0], ncolor)
            vflag[nv] = vflag[inl[0]]
            inl[0] = nv; nv += 1
        for i in range(2, cnt):
            out_t[nt, 0] = inl[i - 1]; out_t[nt, 1] = inl[i]; out_t[nt, 2] = inl[0]
            # emit_poly edge flags (last-vertex convention): first tri gets v0->v1 edge...
            e = 0
            if ine[i - 1]:
                e |= 1          # edge (v[i-1], v[i])
            if i == cnt - 1 and ine[i]:
                e |= 2          # edge (v[i], v[0])
            if i == 2 and ine[0]:
                e |= 4          # edge (v[0], v[1])
            if i == 2:
                e |= 8          # emit_poly: the clipped polygon restarts the line stipple
            out_e[nt] = e
            nt += 1
    return out_t[:nt], out_e[:nt], clip[:nv], attr[:nv], win[:nv], vflag[:nv]


@njit(cache=True, error_model="numpy")
def clip_lines(segs, clipmask, clip_in, attr_in, win_in, planes, vp_scale, vp_trans, flat, ncolor=-1):
    """draw_pipe_clip.c do_clip_line: parametric clipping of each segment.  Returns the
    segments that remain, the vertex arrays with the new vertices, and for each remaining
    segment the index of the segment it came from (the line stipple's reset flags follow it)."""
    m = segs.shape[0]
    n = clip_in.shape[0]
    cap = n + 2 * m
    clip = np.empty((cap, 4), np.float32)
    attr = np.empty((cap, attr_in.shape[1]), np.float32)
    win = np.empty((cap, 4), np.float32)
    _copy_rows(clip_in, clip, n); _copy_rows(attr_in, attr, n); _copy_rows(win_in, win, n)
    out = np.empty((m, 2), np.int32)
    src = np.empty(m, np.int32)
    ns = 0
    nv = n
    for k in range(m):
        i0 = segs[k, 0]; i1 = segs[k, 1]
        a = clipmask[i0]; b = clipmask[i1]
        if (a | b) == 0:
            out[ns, 0] = i0; out[ns, 1] = i1; src[ns] = k; ns += 1
            continue
        if (a & b) != 0:
            continue
        mask = a | b
        t0 = ZERO; t1 = ZERO
        dead = False
        while mask != 0:
            p = 0
            while not (mask >> p) & 1:
                p += 1
            mask &= ~(1 << p)
            plane = FRUSTUM[p] if p < 6 else planes[p - 6]
            dp0 = _dot4(clip[i0], plane); dp1 = _dot4(clip[i1], plane)
            if not (np.isfinite(dp0) and np.isfinite(dp1)):
                dead = True
                break
            if dp1 < ZERO:
                t = dp1 / (dp1 - dp0)
                t1 = max(t1, t)
            if dp0 < ZERO:
                t = dp0 / (dp0 - dp1)
                t0 = max(t0, t)
            if t0 + t1 >= ONE:
                dead = True
                break
        if dead:
            continue
        j0 = i0; j1 = i1
        if a:
            _interp(t0, i0, i1, clip, attr, win, nv, vp_scale, vp_trans)
            if flat:   # copy_flat: constant colours from the provoking (second) vertex
                _copy_flat(attr, nv, i1, nv, ncolor)
            j0 = nv; nv += 1
        if b:
            _interp(t1, i1, i0, clip, attr, win, nv, vp_scale, vp_trans)
            if flat:   # (the new end vertex too: it is the provoking one, with v1's colours)
                _copy_flat(attr, nv, i1, nv, ncolor)
            j1 = nv; nv += 1
        out[ns, 0] = j0; out[ns, 1] = j1; src[ns] = k; ns += 1
    return out[:ns], clip[:nv], attr[:nv], win[:nv], src[:ns]


def drawn_edges(edges, tris, vflag):
    """The edge bits of clipped triangles ``tris`` that the unfilled stage draws: an edge
    only where its first vertex's edge flag (``vflag`` from clip_triangles) is set too;
    bit 3, the stipple reset, is kept (draw_pipe_unfilled.c)."""
    return edges & (vflag[tris[:, 0]] * 1 | vflag[tris[:, 1]] * 2 | vflag[tris[:, 2]] * 4 | 8).astype(np.int8)
