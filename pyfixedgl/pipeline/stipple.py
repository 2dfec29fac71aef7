"""Line stipple (GL 1.5 §3.4.2) as llvmpipe does it: the draw module's stipple stage
(draw_pipe_stipple.c), after clipping and before rasterisation, cuts every line into the
pieces its pattern leaves on, and the rasteriser draws the pieces as ordinary lines.

For each segment: length = max(|dx|, |dy|) in float window coordinates -- the Euclidean
length sqrt(dx*dx + dy*dy) for smooth lines, which st marks line_rectangular
(st_atom_rasterizer.c; the stage's ``rectangular``) -- and pixel i
(0 .. ceil(length) - 1) is on when bit ((counter + i) / factor) mod 16 of the pattern is
set.  An "on" run from pixel a to b becomes a line from t = a / length to b / length of
the segment (the last run ends at t = 1), its new end vertices interpolated linearly in
window space, all attributes included (screen_interp).  The counter runs on across the
segments of a strip or loop and restarts at a segment that carries the reset flag: every
GL_LINES segment, the first segment of a strip or loop (draw_decompose_tmp.h).  Flat
shading copies the provoking (second) vertex's colours first (the flatshade stage comes
before stipple), so the pieces keep the segment's colour.
"""
import numpy as np
from numba import njit

_F0 = np.float32(0.0)
_F1 = np.float32(1.0)


@njit(cache=True, error_model="numpy")
def _runs(x0, y0, x1, y1, counter, pattern, factor, rectangular, starts, ends):
    """The "on" runs of one segment as (t0, t1) in starts/ends (when given room);
    returns (number of runs, pixels walked)."""
    if rectangular:
        ex = np.float32(x1 - x0)
        ey = np.float32(y1 - y0)
        length = np.float32(np.sqrt(np.float32(np.float32(ex * ex) + np.float32(ey * ey))))
    else:
        dx = x0 - x1 if x0 > x1 else x1 - x0
        dy = y0 - y1 if y0 > y1 else y1 - y0
        length = dx if dx > dy else dy
    intlength = 0 if not np.isfinite(length) else int(np.ceil(length))
    state = False
    start = _F0
    nruns = 0
    for i in range(intlength):
        on = ((pattern >> (((counter + i) // factor) & 0xF)) & 1) != 0
        if on != state:
            if state:
                if starts.shape[0] > 0:
                    starts[nruns] = start / length
                    ends[nruns] = np.float32(i) / length
                nruns += 1
            else:
                start = np.float32(i)
            state = on
    if state and start < length:
        if starts.shape[0] > 0:
            starts[nruns] = start / length
            ends[nruns] = _F1
        nruns += 1
    return nruns, intlength


@njit(cache=True, error_model="numpy")
def _interp(win, attr, nv, t, i0, i1, flat, ncolor):
    """Vertex nv = i0 + t (i1 - i0), every component (screen_interp); flat: the colours
    (the first ``ncolor`` values but the fog coordinate, every 8th value from 7; texture
    coordinates follow them) are the provoking vertex's."""
    for c in range(4):
        win[nv, c] = win[i0, c] + t * (win[i1, c] - win[i0, c])
    for c in range(attr.shape[1]):
        if flat and c < ncolor and c % 8 != 7:
            attr[nv, c] = attr[i1, c]
        else:
            attr[nv, c] = attr[i0, c] + t * (attr[i1, c] - attr[i0, c])


@njit(cache=True, error_model="numpy")
def stipple_lines(segs, resets, win_in, attr_in, ncolor, pattern, factor, flat, counter, rectangular=False):
    """The pieces of segments ``segs`` (m, 2) left on by the stipple: (pieces (k, 2),
    win, attr with the new vertices appended, the counter after the last segment).
    ``resets[k]``: segment k restarts the counter; ``ncolor``: attr's colour columns;
    ``rectangular``: smooth lines (Euclidean lengths)."""
    m = segs.shape[0]
    none = np.empty(0, np.float32)
    # first pass: how many pieces, and so how many new vertices at most
    total = 0
    c = counter
    for k in range(m):
        if resets[k]:
            c = 0
        i0 = segs[k, 0]
        i1 = segs[k, 1]
        nruns, walked = _runs(win_in[i0, 0], win_in[i0, 1], win_in[i1, 0], win_in[i1, 1], c, pattern,
                              factor, rectangular, none, none)
        total += nruns
        c += walked
    n = win_in.shape[0]
    win = np.empty((n + 2 * total, 4), np.float32)
    win[:n] = win_in
    attr = np.empty((n + 2 * total, attr_in.shape[1]), np.float32)
    attr[:n] = attr_in
    out = np.empty((total, 2), np.int32)
    starts = np.empty(max(total, 1), np.float32)
    ends = np.empty(max(total, 1), np.float32)
    nv = n
    ns = 0
    for k in range(m):
        if resets[k]:
            counter = 0
        i0 = segs[k, 0]
        i1 = segs[k, 1]
        nruns, walked = _runs(win[i0, 0], win[i0, 1], win[i1, 0], win[i1, 1], counter, pattern, factor,
                              rectangular, starts, ends)
        counter += walked
        for r in range(nruns):
            j0 = i0
            j1 = i1
            if starts[r] > _F0:
                _interp(win, attr, nv, starts[r], i0, i1, flat, ncolor)
                j0 = nv
                nv += 1
            if ends[r] < _F1:
                _interp(win, attr, nv, ends[r], i0, i1, flat, ncolor)
                j1 = nv
                nv += 1
            out[ns, 0] = j0
            out[ns, 1] = j1
            ns += 1
    return out, win[:nv], attr[:nv], counter
