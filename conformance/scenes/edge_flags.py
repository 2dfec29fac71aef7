"""Edge flags (GL 1.5 spec 2.6.2, 3.5.4): glEdgeFlag inside and outside Begin/End, the edge
flag array (client memory and a buffer object), in GL_LINE and GL_POINT polygon modes,
for triangles, quads and polygons and for strips and fans (which Mesa's draw module
flags as well), clipped by the near plane and a user plane, two-sided with one side
filled, in display lists; and the GL 1.2/1.4 draw calls glDrawRangeElements,
glMultiDrawArrays and glMultiDrawElements."""
import ctypes
import math

import numpy as np

from conformance.scenes import scene
from conformance.scenes._common import clear, frustum, pixel_ortho
from conformance.scenes.primitives import color

W = H = 64


def _shape(gl, mode, verts, flags, shade=0):
    """One glBegin/glEnd of ``verts`` (x, y[, z]); ``flags[i]`` (None: no call) before
    vertex i; a colour per vertex."""
    gl.glBegin(mode)
    for i, (v, f) in enumerate(zip(verts, flags)):
        if f is not None:
            gl.glEdgeFlag(f)
        gl.glColor3f(*color(i + shade))
        gl.glVertex3f(*(tuple(v) + (0.0,) * (3 - len(v))))
    gl.glEnd()


def _ngon(n, r, cx, cy, phase=0.3):
    return [(cx + r * math.cos(phase + 2 * math.pi * k / n), cy + r * math.sin(phase + 2 * math.pi * k / n))
            for k in range(n)]


def _quads(x0, y0):
    return [(x0, y0), (x0 + 12.5, y0 + 1.25), (x0 + 11.75, y0 + 12.5), (x0 + 0.5, y0 + 11.5)]


def _immediate(gl, shift=0):
    _shape(gl, gl.GL_POLYGON, _ngon(6, 12.3, 16.2, 47.1), [1, 0, 1, 1, 0, 1], shift)
    _shape(gl, gl.GL_TRIANGLES, [(35.3, 36.2), (60.1, 38.4), (47.7, 61.2), (40.2, 30.1), (61.4, 8.3), (36.6, 20.7)],
           [0, 1, None, 1, 0, None], shift)
    _shape(gl, gl.GL_QUADS, _quads(3.3, 3.6) + _quads(18.2, 5.1), [None, 0, 1, 0, 1, 1, 0, None], shift)
    # a fan and a strip: Mesa applies the flags to each of their triangles too
    _shape(gl, gl.GL_TRIANGLE_FAN, [(50.2, 4.1), (62.3, 14.2), (56.7, 24.4), (44.1, 26.3), (36.3, 14.7)],
           [1, 0, 1, 0, 1], shift)
    gl.glEdgeFlag(gl.GL_TRUE)


@scene(width=W, height=H)
def edgeflag_line_mode_immediate(gl):
    """GL_LINE: a polygon, triangles, quads and a fan with per-vertex flags set inside
    Begin/End (vertices before the first glEdgeFlag take the current flag)."""
    clear(gl, depth=False)
    pixel_ortho(gl, W, H)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    _immediate(gl)


@scene(width=W, height=H)
def edgeflag_point_mode_immediate(gl):
    """GL_POINT, size 3: only the vertices that start a flagged edge are drawn; flat
    shading; the current flag false before the first batch."""
    clear(gl, depth=False)
    pixel_ortho(gl, W, H)
    gl.glPointSize(3.0)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glEdgeFlag(gl.GL_FALSE)
    _immediate(gl, 2)


@scene(width=W, height=H)
def edgeflag_current_false(gl):
    """A false current edge flag and no per-vertex flags: nothing is outlined (Mesa culls
    the polygons, st_update_edgeflags), points mode neither; lines still draw; a front
    face in GL_FILL with GL_LINE backs is still filled."""
    clear(gl, depth=False)
    pixel_ortho(gl, W, H)
    gl.glEdgeFlag(gl.GL_FALSE)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    _shape(gl, gl.GL_QUADS, _quads(3.3, 3.6), [None] * 4)
    _shape(gl, gl.GL_LINES, [(2.5, 40.5), (30.5, 60.5)], [None] * 2)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    _shape(gl, gl.GL_TRIANGLES, [(35.3, 36.2), (60.1, 38.4), (47.7, 61.2)], [None] * 3)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_FILL)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
    _shape(gl, gl.GL_QUADS, _quads(40.2, 4.4) + _quads(22.1, 20.3)[::-1], [None] * 8)


def _edge_array_scene(gl, source):
    clear(gl, depth=False)
    pixel_ortho(gl, W, H)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    verts = np.array(_quads(3.3, 3.6) + _quads(18.2, 5.1) + _ngon(5, 11.1, 16.3, 44.2)
                     + _ngon(6, 10.4, 46.1, 45.3, 0.1) + _ngon(4, 9.2, 48.3, 16.1, 0.7), np.float32)
    n = len(verts)
    flags = np.array([(k * 7 + 3) % 3 != 0 for k in range(n)], np.uint8)
    cols = np.array([color(k) for k in range(n)], np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, verts)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, cols)
    keep = source(gl, flags)
    gl.glEnableClientState(gl.GL_EDGE_FLAG_ARRAY)
    gl.glDrawArrays(gl.GL_QUADS, 0, 8)
    gl.glDrawArrays(gl.GL_POLYGON, 8, 5)
    gl.glDrawArrays(gl.GL_TRIANGLE_STRIP, 13, 6)
    gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_INT, np.array([19, 20, 21, 21, 22, 19], np.uint32))
    gl.glDisableClientState(gl.GL_EDGE_FLAG_ARRAY)
    gl.glTranslatef(1.0, -1.0, 0.0)
    gl.glDrawArrays(gl.GL_POLYGON, 8, 5)          # no array: the current flag (true)
    return keep


@scene(width=W, height=H)
def edgeflag_array_client(gl):
    """glEdgeFlagPointer on client memory (uint8, stride 0) with glDrawArrays (quads,
    polygon, strip) and glDrawElements; then the array disabled."""
    _edge_array_scene(gl, lambda gl, flags: gl.glEdgeFlagPointer(0, flags))


@scene(width=W, height=H)
def edgeflag_array_buffer(gl):
    """The edge flags in a buffer object, 3 bytes apart from byte offset 5."""
    def source(gl, flags):
        raw = np.zeros(5 + 3 * len(flags), np.uint8)
        raw[5::3] = flags
        raw[6::3] = 1 - flags           # (bytes between the flags, which must not be read)
        vbo = gl.glGenBuffers(1)
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, vbo)
        gl.glBufferData(gl.GL_ARRAY_BUFFER, raw.nbytes, raw, gl.GL_STATIC_DRAW)
        gl.glEdgeFlagPointer(3, ctypes.c_void_p(5))
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
        return vbo
    _edge_array_scene(gl, source)


@scene(width=W, height=H)
def edgeflag_clipped(gl):
    """GL_LINE polygons crossing the near plane (perspective) and a user clip plane: the
    edges the frustum clipper makes are not drawn, those a user plane makes are (Mesa's
    draw_pipe_clip.c), and the flags of the clipped polygon's own edges still hold."""
    clear(gl, depth=False)
    frustum(gl, -1.0, 1.0, -1.0, 1.0, 1.0, 10.0)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    # near-plane crossing: z from -0.3 (in front of the near plane) to -4
    near = [(-0.9, -0.8, -0.3), (0.2, -0.9, -3.0), (0.5, 0.1, -4.0), (-0.6, 0.7, -2.2), (-0.95, 0.2, -0.5)]
    _shape(gl, gl.GL_POLYGON, near, [1, 0, 1, 1, 1])
    _shape(gl, gl.GL_QUADS, [(0.1, -0.2, -0.4), (0.9, -0.3, -2.5), (0.8, 0.7, -2.6), (0.2, 0.8, -0.6)],
           [1, 1, 0, 1], 3)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.35, 0.0, 0.5))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    _shape(gl, gl.GL_TRIANGLES, [(-0.9, 0.9, -2.0), (-0.1, 0.3, -2.1), (-0.8, -0.2, -1.9)], [0, 1, 1], 5)
    _shape(gl, gl.GL_POLYGON, [(-0.3, -0.9, -1.5), (0.6, -0.8, -1.4), (0.1, -0.1, -1.6), (-0.7, -0.3, -1.5)],
           [1, 1, 1, 0], 1)
    gl.glDisable(gl.GL_CLIP_PLANE0)
    gl.glEdgeFlag(gl.GL_TRUE)


@scene(width=W, height=H)
def edgeflag_two_sided_lit(gl):
    """Two-sided lighting, front faces GL_FILL and back faces GL_LINE with flags; and
    front GL_LINE with back GL_POINT."""
    clear(gl, depth=False)
    pixel_ortho(gl, W, H)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_FILL)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
    _shape(gl, gl.GL_QUADS, _quads(3.3, 3.6) + _quads(18.2, 5.1)[::-1], [1, 0, 1, 1, 0, 1, 1, 0])
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_POINT)
    gl.glPointSize(2.0)
    _shape(gl, gl.GL_POLYGON, _ngon(6, 12.3, 16.2, 47.1), [1, 1, 0, 1, 0, 1])
    _shape(gl, gl.GL_POLYGON, _ngon(6, 12.3, 46.2, 44.1)[::-1], [1, 1, 0, 1, 0, 1])
    gl.glEdgeFlag(gl.GL_TRUE)


@scene(width=W, height=H)
def edgeflag_display_list(gl):
    """A list keeps the flags given inside Begin/End; glEdgeFlag outside Begin/End is
    recorded as a command; a list drawn without flags takes the current one at the call;
    the list's last vertex leaves its flag current."""
    clear(gl, depth=False)
    pixel_ortho(gl, W, H)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glNewList(1, gl.GL_COMPILE)
    _shape(gl, gl.GL_QUADS, _quads(3.3, 3.6), [1, 0, 1, 0])
    gl.glEndList()
    gl.glNewList(2, gl.GL_COMPILE)
    _shape(gl, gl.GL_POLYGON, _ngon(5, 10.2, 0.0, 0.0), [None] * 5)
    gl.glEndList()
    gl.glNewList(3, gl.GL_COMPILE)
    gl.glEdgeFlag(gl.GL_FALSE)
    _shape(gl, gl.GL_TRIANGLES, [(35.3, 36.2), (60.1, 38.4), (47.7, 61.2)], [None, 1, None])
    gl.glEndList()
    gl.glCallList(1)                  # leaves the current flag false (its last vertex)
    gl.glTranslatef(16.0, 46.0, 0.0)
    gl.glCallList(2)                  # current false: nothing
    gl.glEdgeFlag(gl.GL_TRUE)
    gl.glTranslatef(25.0, -26.0, 0.0)
    gl.glCallList(2)                  # current true: the whole outline
    gl.glLoadIdentity()
    gl.glCallList(3)
    gl.glTranslatef(0.0, -30.0, 0.0)
    gl.glCallList(2 if gl.glGetBooleanv(gl.GL_EDGE_FLAG) else 1)   # (3 left the flag true)
    gl.glEdgeFlag(gl.GL_TRUE)


def _range_arrays(gl):
    verts = np.array(_ngon(6, 9.0, 12.2, 12.1) + _ngon(6, 9.0, 40.2, 14.1, 0.1) + _ngon(6, 9.0, 14.3, 44.2, 0.5)
                     + _ngon(6, 9.0, 46.2, 46.1, 0.2), np.float32)
    cols = np.array([color(k) for k in range(len(verts))], np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, verts)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, cols)


@scene(width=W, height=H)
def multidraw_range_elements(gl):
    """glDrawRangeElements (GL 1.2), glMultiDrawArrays and glMultiDrawElements (GL 1.4,
    the indices as a ctypes array of pointers), filled and outlined."""
    clear(gl, depth=False)
    pixel_ortho(gl, W, H)
    _range_arrays(gl)
    gl.glDrawRangeElements(gl.GL_TRIANGLE_FAN, 0, 5, 6, gl.GL_UNSIGNED_SHORT, np.arange(6, dtype=np.uint16))
    gl.glMultiDrawArrays(gl.GL_POLYGON, np.array([6, 12], np.int32), np.array([6, 5], np.int32), 2)
    a = np.array([18, 19, 20, 18, 20, 21], np.uint32)
    b = np.array([21, 22, 23], np.uint32)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glMultiDrawElements(gl.GL_TRIANGLES, np.array([6, 3], np.int32), gl.GL_UNSIGNED_INT,
                           (ctypes.c_void_p * 2)(a.ctypes.data, b.ctypes.data), 2)
    gl.glTranslatef(1.0, 1.0, 0.0)
    gl.glMultiDrawArrays(gl.GL_LINE_LOOP, np.array([0, 6], np.int32), np.array([6, 6], np.int32), 2)


@scene(width=W, height=H)
def multidraw_buffers_and_lists(gl):
    """The draw calls with an element buffer (offsets), and compiled into a list."""
    clear(gl, depth=False)
    pixel_ortho(gl, W, H)
    _range_arrays(gl)
    idx = np.array([0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11], np.uint16)     # (one leading pad)
    ibo = gl.glGenBuffers(1)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, ibo)
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, idx.nbytes, idx, gl.GL_STATIC_DRAW)
    gl.glDrawRangeElements(gl.GL_POLYGON, 0, 5, 6, gl.GL_UNSIGNED_SHORT, ctypes.c_void_p(2))
    gl.glMultiDrawElements(gl.GL_TRIANGLE_FAN, np.array([6], np.int32), gl.GL_UNSIGNED_SHORT,
                           (ctypes.c_void_p * 1)(14), 1)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 0)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glMultiDrawArrays(gl.GL_TRIANGLE_FAN, np.array([12, 18], np.int32), np.array([6, 6], np.int32), 2)
    gl.glDrawRangeElements(gl.GL_LINE_LOOP, 0, 5, 6, gl.GL_UNSIGNED_INT, np.arange(6, dtype=np.uint32))
    gl.glEndList()
    gl.glTranslatef(2.0, -2.0, 0.0)
    gl.glCallList(1)


@scene(width=W, height=H)
def edgeflag_array_lists_and_elements(gl):
    """Array draws with the edge flag array compiled into a display list (the list keeps
    the flags as they were: the array is changed before the call), and glArrayElement
    inside Begin/End taking each element's flag."""
    clear(gl, depth=False)
    pixel_ortho(gl, W, H)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    verts = np.array(_ngon(6, 12.1, 16.2, 16.3) + _ngon(5, 11.3, 46.4, 17.1, 0.2), np.float32)
    cols = np.array([color(k + 1) for k in range(len(verts))], np.float32)
    flags = np.array([1, 0, 1, 1, 0, 1, 0, 1, 1, 0, 1], np.uint8)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glEnableClientState(gl.GL_EDGE_FLAG_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, verts)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, cols)
    gl.glEdgeFlagPointer(0, flags)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glDrawArrays(gl.GL_POLYGON, 0, 6)
    gl.glDrawElements(gl.GL_TRIANGLE_FAN, 5, gl.GL_UNSIGNED_INT, np.arange(6, 11, dtype=np.uint32))
    gl.glEndList()
    flags[:] = 1 - flags
    gl.glCallList(1)
    gl.glTranslatef(0.0, 31.0, 0.0)
    gl.glBegin(gl.GL_POLYGON)
    for i in range(6):
        gl.glArrayElement(i)
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    for i in (6, 7, 8, 9):
        gl.glArrayElement(i)
    gl.glEnd()
    gl.glEdgeFlag(gl.GL_TRUE)
