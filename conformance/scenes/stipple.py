"""Line stipple (glLineStipple, GL_LINE_STIPPLE): patterns and repeat factors on lines of
every slope, the counter across strips and loops, flat shading, wide lines, clipped and
perspective lines (Red Book lines.c and its variations)."""
import math

from conformance.scenes import scene
from conformance.scenes._common import clear, perspective, pixel_ortho
from conformance.scenes.primitives import color

PATTERNS = ((1, 0x0101), (1, 0x00FF), (1, 0x1C47), (2, 0x1C47), (3, 0xAAAA), (5, 0x3F07), (1, 0x8001),
            (256, 0x0F0F))


@scene(width=128, height=128)
def stipple_lines_patterns(gl):
    """GL_LINES (the counter restarts at every segment) at eight patterns and factors,
    horizontal, vertical, steep and shallow, smooth colours, endpoints off pixel centres."""
    clear(gl, depth=False)
    pixel_ortho(gl, 128, 128)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    k = 0
    for i, (factor, pattern) in enumerate(PATTERNS):
        gl.glLineStipple(factor, pattern)
        o = 0.125 * i
        gl.glBegin(gl.GL_LINES)
        for x0, y0, x1, y1 in ((3 + o, 4 + 7 * i + o, 60 + o, 4 + 7 * i),
                               (68 + 7 * i + o, 3, 68 + 7 * i, 60 + o),
                               (3 + 7 * i, 66 + o, 30 + 7 * i + o, 124),
                               (64 + o, 66 + 7 * i, 125, 80 + 7 * i + o)):
            gl.glColor3f(*color(k))
            gl.glVertex2f(x0, y0)
            gl.glColor3f(*color(k + 3))
            gl.glVertex2f(x1, y1)
            k += 1
        gl.glEnd()


@scene(width=96, height=96)
def stipple_strip_and_loop(gl):
    """The counter runs on across the segments of a strip and a loop, restarting at each
    glBegin; the stipple state changes between primitives."""
    clear(gl, depth=False)
    pixel_ortho(gl, 96, 96)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    for j, (factor, pattern, mode) in enumerate(((1, 0x1C47, gl.GL_LINE_STRIP), (2, 0x00FF, gl.GL_LINE_LOOP),
                                                 (3, 0x0101, gl.GL_LINE_STRIP), (1, 0x3333, gl.GL_LINE_LOOP))):
        gl.glLineStipple(factor, pattern)
        cx, cy = 24 + 48 * (j % 2), 24 + 48 * (j // 2)
        gl.glBegin(mode)
        for k in range(7):
            a = 2 * math.pi * k / 7 + 0.3 * j
            r = 20 if k % 2 else 11
            gl.glColor3f(*color(k + j))
            gl.glVertex2f(cx + r * math.cos(a), cy + r * math.sin(a))
        gl.glEnd()


@scene(width=96, height=96)
def stipple_flat_wide(gl):
    """Flat shading (the pieces keep the provoking vertex's colour) and widths 1-3."""
    clear(gl, depth=False)
    pixel_ortho(gl, 96, 96)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(2, 0x0F3F)
    for w in (1.0, 2.0, 3.0):
        gl.glLineWidth(w)
        gl.glBegin(gl.GL_LINE_STRIP)
        for k in range(6):
            gl.glColor3f(*color(k + int(w)))
            gl.glVertex2f(6 + 16 * k + w, 10 + 28 * (w - 1) + (9 if k % 2 else 0))
        gl.glEnd()


@scene(width=96, height=96)
def stipple_clipped_perspective(gl):
    """Perspective lines crossing the near plane and the window's edges: the stipple runs
    on the clipped segments' window positions."""
    clear(gl)
    perspective(gl, 60.0, 1.0, 0.5, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(1, 0x1C47)
    gl.glBegin(gl.GL_LINES)
    for k in range(10):
        a = 2 * math.pi * k / 10
        gl.glColor3f(*color(k))
        gl.glVertex3f(3 * math.cos(a), 3 * math.sin(a), -6.0)
        gl.glColor3f(*color(k + 5))
        gl.glVertex3f(0.4 * math.cos(a + 0.5), 0.4 * math.sin(a + 0.5), 1.0)   # behind the eye
    gl.glEnd()
    gl.glLineStipple(2, 0x00FF)
    gl.glBegin(gl.GL_LINE_STRIP)
    for k in range(8):
        gl.glColor3f(*color(k + 2))
        gl.glVertex3f(-5.0 + 1.5 * k, -2.0 + (1.5 if k % 2 else 0), -4.0 - 0.7 * k)
    gl.glEnd()


@scene(width=64, height=64)
def stipple_state(gl):
    """Push/pop of GL_LINE_BIT restores pattern, factor and the enable; a display list
    records glLineStipple; factors outside [1, 256] are clamped."""
    clear(gl, depth=False)
    pixel_ortho(gl, 64, 64)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(1, 0x00FF)
    gl.glPushAttrib(gl.GL_LINE_BIT)
    gl.glLineStipple(0, 0x0F0F)        # factor 0: clamped to 1
    gl.glDisable(gl.GL_LINE_STIPPLE)
    gl.glPopAttrib()
    gl.glColor3f(1.0, 0.8, 0.2)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(2, 5.5)
    gl.glVertex2f(62, 5.5)
    gl.glEnd()
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glLineStipple(300, 0x5555)      # clamped to 256
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(2, 15.5)
    gl.glVertex2f(62, 15.5)
    gl.glEnd()
    gl.glLineStipple(3, 0x5555)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(2, 25.5)
    gl.glVertex2f(62, 25.5)
    gl.glEnd()
    gl.glEndList()
    gl.glCallList(lst)
    gl.glLineStipple(4, 0x0F0F)
    gl.glBegin(gl.GL_LINES)            # glLineStipple(0, ...) clamped to 1
    gl.glVertex2f(2, 35.5)
    gl.glVertex2f(62, 35.5)
    gl.glEnd()


def _outlines(gl, modes, offset):
    from conformance.scenes.primitives import MODE_VERTICES, draw_mode
    for mode, (dx, dy) in zip(modes, offset):
        draw_mode(gl, mode, [(0.45 * x + dx, 0.45 * y + dy) for x, y in MODE_VERTICES[mode]])


@scene(width=128, height=128)
def stipple_polygon_outlines(gl):
    """glPolygonMode(GL_LINE) outlines are stippled too; the counter restarts at each
    triangle of a list, strip or fan, at each quad, once per polygon, and after a filled
    back face."""
    from conformance.scenes._common import ortho
    clear(gl, depth=False)
    ortho(gl)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(2, 0x1C47)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_FILL)
    _outlines(gl, ("TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN", "QUADS", "QUAD_STRIP", "POLYGON"),
              ((-0.55, -0.55), (0.1, -0.6), (0.6, -0.45), (-0.5, 0.2), (0.1, 0.3), (0.55, 0.55)))


@scene(width=96, height=96)
def stipple_polygon_outlines_clipped(gl):
    """Outlines of polygons cut by the window's edges: a clipped triangle's pieces restart
    the counter (emit_poly)."""
    from conformance.scenes._common import ortho
    clear(gl, depth=False)
    ortho(gl)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(1, 0x0F0F)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    _outlines(gl, ("QUADS", "POLYGON", "TRIANGLE_FAN"), ((-0.9, -0.3), (0.85, 0.2), (0.0, 0.95)))
