"""Selection and feedback (GL 1.5 spec 5.2, 5.3): what replaces rasterisation when the
render mode is GL_SELECT or GL_FEEDBACK.

Mesa's state tracker (st_cb_feedback.c) then draws through its own instance of the draw
module with a last stage that records instead of rasterising, so the primitives it sees
are those of the draw *pipeline* (checked against libosmesa6 22.3.6):

* assembly is the pipeline decomposition (draw_decompose_tmp.h) whether or not anything
  is clipped: QUADS (0,1,3),(1,2,3), QUAD_STRIP (2,0,3),(0,1,3), POLYGON (k+1,k+2,0);
* points with a clip bit set are dropped, lines and triangles are clipped
  (draw_pipe_clip.c, emitted as a fan), back or front faces culled (draw_pipe_cull.c),
  back faces take the back colours with two-sided lighting (draw_pipe_twoside.c), and
  glPolygonMode turns triangles into their flagged edges or vertices (draw_pipe_unfilled.c:
  lines v2-v0, v0-v1, v1-v2; points v0, v1, v2); there is no flat-shading stage, so every
  feedback vertex keeps its own colour;
* selection (select_point/line/tri) takes each vertex's window z into the hit's minimum
  and maximum (main/feedback.c _mesa_update_hitflag, C float compares);
* feedback writes GL_POINT_TOKEN, GL_LINE_TOKEN or GL_POLYGON_TOKEN 3 with each vertex:
  window x, y (GL's y up: height - gallium y), z, w = 1 / (1/w_clip), the clamped COL0
  and the texture coordinate (s, t, r, q, interpolated by the clipper).  GL_LINE_RESET_TOKEN replaces GL_LINE_TOKEN for the first
  line after a triangle carrying DRAW_PIPE_RESET_STIPPLE: every triangle of GL_TRIANGLES,
  strips and fans, the first of each quad, the first of a polygon, and the first piece
  of every clipped triangle (draw_pipe_clip.c emit_poly), when that triangle is drawn as
  lines (draw_pipe_unfilled.c).  Lines of line primitives are always GL_LINE_TOKEN.
* with flat shading the clipper does not interpolate the colours of the vertices it
  makes: Mesa's feedback colours for those are uninitialised memory (seen: zeros and
  denormal garbage), ours the provoking vertex's or the interpolated ones.

Hit records (main/feedback.c update_hit_record): name-stack depth, then min and max z as
``(GLuint)((GLfloat)0xffffffff * z)``: the float product (2^32 * z in float32) converted
by a 64-bit truncation whose low 32 bits are kept, so z = 1.0 gives 0.  Values past the
buffer's end are counted but not written; glRenderMode then returns -1.
"""
import numpy as np

from .. import constants as C
from . import assemble, clip

f32 = np.float32
MAX_NAME_STACK_DEPTH = 64         # Mesa's MAX_NAME_STACK_DEPTH
_Z_SCALE = f32(4294967295.0)      # (GLfloat) ~0u, which rounds to 2^32

# feedback types (main/feedback.c _mesa_FeedbackBuffer): (z, w, colour, texture) present
FEEDBACK_TYPES = {C.GL_2D: (False, False, False, False), C.GL_3D: (True, False, False, False),
                  C.GL_3D_COLOR: (True, False, True, False),
                  C.GL_3D_COLOR_TEXTURE: (True, False, True, True),
                  C.GL_4D_COLOR_TEXTURE: (True, True, True, True)}


class Selection:
    """ctx->Select: the buffer GL writes, the name stack and the pending hit."""

    def __init__(self):
        self.buffer = None          # numpy uint32 array GL writes into
        self.size = 0
        self.count = 0              # values written or, past the end, counted
        self.hits = 0
        self.names = []
        self.reset_hit()

    def reset_hit(self):
        self.hit = False
        self.zmin = f32(1.0)
        self.zmax = f32(0.0)

    def update_hit(self, z):
        """_mesa_update_hitflag for every z of ``z`` (float32): NaN compares false."""
        self.hit = True
        z = z[~np.isnan(z)]
        if len(z):
            self.zmin = min(self.zmin, f32(z.min()))
            self.zmax = max(self.zmax, f32(z.max()))

    def write(self, value):
        if self.count < self.size:
            self.buffer[self.count] = value
        self.count += 1

    def write_hit_record(self):
        """update_hit_record: one record if anything was hit since the last one."""
        if not self.hit:
            return
        self.write(len(self.names))
        self.write(scaled_depth(self.zmin))
        self.write(scaled_depth(self.zmax))
        for name in self.names:
            self.write(name)
        self.hit = False
        self.zmin, self.zmax = f32(1.0), f32(-1.0)
        self.hits += 1


def scaled_depth(z):
    """(GLuint)((GLfloat)0xffffffff * z) as x86-64 compiles it: float32 product, cvttss2si
    to 64 bits, low 32 bits kept (so 1.0 -> 2^32 -> 0; NaN -> 0)."""
    v = f32(_Z_SCALE * f32(z))
    if not np.isfinite(v):
        return 0
    return int(v) & 0xFFFFFFFF


class Feedback:
    """ctx->Feedback: the buffer GL writes, its type and the count of values."""

    def __init__(self):
        self.buffer = None          # numpy float32 array GL writes into
        self.size = 0
        self.count = 0
        self.type = C.GL_2D
        self.line_reset = False     # feedback_reset_stipple_counter: next line is a reset line

    def write(self, values):
        """_mesa_feedback_token for each value, in order."""
        values = np.asarray(values, f32).ravel()
        n = len(values)
        room = min(max(self.size - self.count, 0), n)
        if room:
            self.buffer[self.count:self.count + room] = values[:room]
        self.count += n

    def vertex_values(self, win, color, tex):
        """_mesa_feedback_vertex: the values of one vertex for this buffer's type (win:
        GL window x, y, z, w)."""
        has_z, has_w, has_color, has_tex = FEEDBACK_TYPES[self.type]
        out = [win[0], win[1]]
        if has_z:
            out.append(win[2])
        if has_w:
            out.append(win[3])
        if has_color:
            out.extend(color[:4])
        if has_tex:
            out.extend(tex[:4])
        return out


# ---------------------------------------------------------------------------------------
# primitives of a draw
# ---------------------------------------------------------------------------------------
def draw(ctx, s, prims, indices, planes, scale, trans, flat, eflags=None):
    """Select or feed back the primitives ``prims`` ((mode, first, count), sharing the
    shaded vertices of ``s``; ``indices`` for an indexed draw; ``eflags``: the vertices'
    edge flags, None when they all draw, pipeline/draw.py _edge_flags)."""
    planes, scale, trans = (np.asarray(a, np.float32) for a in (planes, scale, trans))
    out = _Selector(ctx) if ctx.render_mode == C.GL_SELECT else _FeedbackWriter(ctx)
    for mode, first, count in prims:
        idx = np.arange(first, first + count, dtype=np.int32) if indices is None else indices
        if mode == C.GL_POINTS:
            pts = idx[s.mask[idx] == 0]                      # draw_pipe_clip.c clip_point
            out.points(s.win, s.attr, pts)
        elif mode in (C.GL_LINES, C.GL_LINE_STRIP, C.GL_LINE_LOOP):
            segs = idx[assemble.lines(mode, len(idx))]
            if len(segs) and s.mask[segs].any():
                segs, s.clip, s.attr, s.win, _ = clip.clip_lines(segs, s.mask, s.clip, s.attr, s.win,
                                                                  planes, scale, trans, flat)
                s.mask = _extend_mask(s.mask, len(s.win))
            out.lines(s.win, s.attr, segs)
        else:
            _triangles(ctx, s, out, mode, idx, planes, scale, trans, flat, eflags)


def _extend_mask(mask, n):
    """Clip masks for vertices the clipper appended (inside every plane)."""
    return np.concatenate([mask, np.zeros(n - len(mask), np.int32)]) if n > len(mask) else mask


def _triangles(ctx, s, out, mode, idx, planes, scale, trans, flat, eflags):
    t, edges = assemble.triangles(mode, len(idx), flat, True)
    tris = idx[t]
    if eflags is not None:
        edges = clip.drawn_edges(edges, tris, eflags)    # (as pipeline/draw.py _draw_group)
    if len(tris) and s.mask[tris].any():
        tris, edges, s.clip, s.attr, s.win, vflag = clip.clip_triangles(
            tris, edges, s.mask, s.clip, s.attr, s.win, planes, scale, trans, flat)
        s.mask = _extend_mask(s.mask, len(s.win))
        edges = clip.drawn_edges(edges, tris, vflag)
    resets = (edges & assemble.RESET_STIPPLE) != 0     # DRAW_PIPE_RESET_STIPPLE
    if not len(tris):
        return
    rs = ctx.raster_state()
    det = assemble.facing_det(s.win, tris)            # draw_pipe_cull.c, float determinant
    front = (det < 0) == rs.front_ccw
    keep = (det != 0) & ~((front & rs.cull_front) | (~front & rs.cull_back))
    front_mode, back_mode = ctx.polygon_mode
    for k in np.nonzero(keep)[0]:
        colors = 0 if (front[k] or not s.two) else 8          # draw_pipe_twoside.c
        pm = front_mode if front[k] else back_mode
        v = tris[k]
        if pm == C.GL_LINE and resets[k]:
            out.reset_lines()       # draw_pipe_unfilled.c lines(): only triangles drawn as lines
        if pm == C.GL_FILL:
            out.triangle(s.win, s.attr, v, colors)
            continue
        e = int(edges[k])
        if pm == C.GL_LINE:
            for bit, a, b in ((4, v[2], v[0]), (1, v[0], v[1]), (2, v[1], v[2])):
                if e & bit:
                    out.lines(s.win, s.attr, np.array([[a, b]], np.int32), colors)
        else:
            pts = [v[j] for j, bit in enumerate((1, 2, 4)) if e & bit]
            out.points(s.win, s.attr, np.array(pts, np.int32), colors)


class _Selector:
    """select_point / select_line / select_tri: every vertex's window z is a hit."""

    def __init__(self, ctx):
        self.sel = ctx.selection

    def points(self, win, attr, pts, colors=0):
        if len(pts):
            self.sel.update_hit(win[pts, 2])

    lines = points

    def triangle(self, win, attr, v, colors=0):
        self.sel.update_hit(win[v, 2])

    def reset_lines(self):
        pass


class _FeedbackWriter:
    """feedback_point / feedback_line / feedback_tri (st_cb_feedback.c)."""

    def __init__(self, ctx):
        self.fb = ctx.feedback
        self.height = f32(ctx.height)

    def _vertex(self, win, attr, v, colors):
        # ffvertex_prog's TEX0 output, which feedback mode always asks for: the last four
        # attribute columns (pipeline/draw.py: generated and through the texture matrix
        # for an enabled texture unit, else the vertex's coordinates as given)
        w = win[v]
        gl_win = (w[0], f32(self.height - w[1]), w[2], f32(f32(1.0) / w[3]))
        return self.fb.vertex_values(gl_win, attr[v, colors:colors + 4], attr[v, -4:])

    def points(self, win, attr, pts, colors=0):
        for v in pts:
            self.fb.write([C.GL_POINT_TOKEN] + self._vertex(win, attr, v, colors))

    def lines(self, win, attr, segs, colors=0):
        for a, b in segs:
            token = C.GL_LINE_RESET_TOKEN if self.fb.line_reset else C.GL_LINE_TOKEN
            self.fb.line_reset = False
            self.fb.write([token] + self._vertex(win, attr, a, colors) + self._vertex(win, attr, b, colors))

    def triangle(self, win, attr, v, colors=0):
        self.fb.write([C.GL_POLYGON_TOKEN, 3] + self._vertex(win, attr, v[0], colors)
                      + self._vertex(win, attr, v[1], colors) + self._vertex(win, attr, v[2], colors))

    def reset_lines(self):
        self.fb.line_reset = True


# ---------------------------------------------------------------------------------------
# raster position, bitmaps and pixel rectangles
# ---------------------------------------------------------------------------------------
def raster_pos_hit(ctx):
    """rastpos.c: in selection mode a valid raster position is a hit at its window z."""
    rp = ctx.raster_pos
    if ctx.render_mode == C.GL_SELECT and rp.valid:
        ctx.selection.update_hit(np.array([rp.position[2]], f32))


def pixel_token(ctx, token):
    """drawpix.c: glBitmap/glDrawPixels/glCopyPixels at a valid raster position write
    their token and the raster position in feedback mode, and nothing in selection
    mode (GL 1.5 spec 5.3; the spec's appendix B corollary)."""
    rp = ctx.raster_pos
    if ctx.render_mode == C.GL_FEEDBACK and rp.valid:
        fb = ctx.feedback
        fb.write([token] + fb.vertex_values(rp.position, rp.color, rp.texcoord))
