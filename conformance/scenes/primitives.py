"""Primitive modes, smooth and flat shading (provoking vertex), quad splitting, glRect,
glPolygonMode."""
import math

from conformance.scenes import scene
from conformance.scenes._common import clear, ortho

PALETTE = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 1.0, 0.0),
           (0.0, 1.0, 1.0), (1.0, 0.0, 1.0), (1.0, 0.5, 0.0), (0.5, 0.0, 1.0),
           (1.0, 1.0, 1.0), (0.3, 0.6, 0.2), (0.6, 0.3, 0.1))


def color(i):
    return PALETTE[i % len(PALETTE)]


def _ring(n, r, phase=0.0, cx=0.0, cy=0.0):
    return [(cx + r * math.cos(phase + 2 * math.pi * k / n),
             cy + r * math.sin(phase + 2 * math.pi * k / n)) for k in range(n)]


def _strip(n, y0=-0.5, y1=0.5, bend=0.25):
    """A bent ribbon of 2n vertices, top then bottom at each step (CCW-front for strips)."""
    out = []
    for k in range(n):
        x = -0.85 + 1.7 * k / (n - 1)
        dy = bend * math.sin(3.0 * x)
        out += [(x, y1 + dy), (x + 0.07 * math.cos(5 * x), y0 + dy)]
    return out


# Vertices for each mode, in [-1, 1]^2 (GL window y up).
MODE_VERTICES = {
    "POINTS": [(-0.83 + 0.17 * i + 0.013 * j, -0.8 + 0.21 * j + 0.007 * i)
               for i in range(11) for j in range(8)],
    "LINES": [(-0.9, -0.8), (0.85, -0.55), (-0.7, 0.9), (-0.55, -0.9), (-0.2, 0.8),
              (0.9, 0.1), (0.3, -0.9), (0.33, 0.87), (-0.9, 0.3), (0.2, 0.33)],
    "LINE_STRIP": [(-0.9 + 0.2 * k, 0.7 * math.sin(1.3 * k) - 0.05 * k) for k in range(10)],
    "LINE_LOOP": [_ring(7, 0.85, 0.3)[(3 * k) % 7] for k in range(7)],
    "TRIANGLES": [(-0.9, -0.9), (0.1, -0.7), (-0.6, 0.2),          # CCW
                  (0.2, -0.2), (0.9, 0.6), (0.95, -0.85),          # CW
                  (-0.8, 0.35), (0.4, 0.5), (-0.2, 0.95)],
    "TRIANGLE_STRIP": _strip(7),
    "TRIANGLE_FAN": [(0.05, -0.02)] + _ring(11, 0.88, 0.2)[:10],
    "QUADS": [(-0.9, -0.9), (-0.1, -0.8), (0.0, -0.05), (-0.85, -0.2),
              (0.1, -0.9), (0.9, -0.95), (0.75, -0.1), (0.15, 0.0),
              (-0.9, 0.1), (-0.05, 0.15), (-0.2, 0.9), (-0.7, 0.75),
              (0.2, 0.2), (0.9, 0.1), (0.8, 0.9), (0.05, 0.6)],
    "QUAD_STRIP": _strip(6, bend=-0.3),
    "POLYGON": _ring(9, 0.9, 0.1, 0.03, -0.04),
}


def draw_mode(gl, mode, vertices, colors=color):
    gl.glBegin(getattr(gl, "GL_" + mode))
    for i, (x, y) in enumerate(vertices):
        gl.glColor3f(*colors(i))
        gl.glVertex2f(x, y)
    gl.glEnd()


def _mode_scene(mode):
    def draw(gl):
        clear(gl, depth=False)
        ortho(gl)
        gl.glPointSize(2.0 if mode == "POINTS" else 1.0)
        draw_mode(gl, mode, MODE_VERTICES[mode])
    return draw


for _mode in MODE_VERTICES:
    scene(80, 80, name=f"prim_{_mode.lower()}")(_mode_scene(_mode))


def _all_modes(shade):
    def draw(gl):
        clear(gl, depth=False)
        gl.glShadeModel(shade(gl))
        ortho(gl)
        for k, mode in enumerate(MODE_VERTICES):
            gl.glViewport(48 * (k % 5), 48 * (k // 5), 48, 48)
            draw_mode(gl, mode, MODE_VERTICES[mode])
    return draw


scene(240, 96, name="shade_flat_all_modes")(_all_modes(lambda gl: gl.GL_FLAT))
scene(240, 96, name="shade_smooth_all_modes")(_all_modes(lambda gl: gl.GL_SMOOTH))


# ------------------------------------------------------------------ quads and clipping
QUAD_GRID = [[(x + dx, y + dy) for dx, dy in ((0, 0), (0.5, 0.05), (0.55, 0.6), (-0.05, 0.5))]
             for x in (-0.9, -0.25, 0.4) for y in (-0.85, -0.1)]
CLIPPED_QUAD = [(0.5, 0.55), (1.3, 0.6), (1.25, 1.2), (0.45, 0.95)]   # crosses x = 1 and y = 1


def _quads(extra, same_batch, between=None):
    """The quad grid, plus ``extra`` in the same glBegin/glEnd or in the next one (with
    ``between(gl)`` called in between).  Mesa merges consecutive glBegin/glEnd pairs of the
    same mode into one draw until a state change, and the draw is what gets clipped."""
    def draw(gl):
        clear(gl, depth=False)
        ortho(gl)
        quads = QUAD_GRID + ([extra] if extra and same_batch else [])
        draw_mode(gl, "QUADS", [v for q in quads for v in q])
        if between:
            between(gl)
        if extra and not same_batch:
            draw_mode(gl, "QUADS", extra)
    return draw


scene(96, 96, name="quads_batch_unclipped")(_quads(None, True))
scene(96, 96, name="quads_batch_one_clipped")(_quads(CLIPPED_QUAD, True))
scene(96, 96, name="quads_clipped_separate_batch")(_quads(CLIPPED_QUAD, False))
scene(96, 96, name="quads_clipped_batch_after_state_change")(
    _quads(CLIPPED_QUAD, False, lambda gl: gl.glPointSize(3.0)))


@scene(width=96, height=96)
def quads_flat_batch_one_clipped(gl):
    """Flat quads: the 4th vertex's colour, whatever the split and the clipping."""
    gl.glShadeModel(gl.GL_FLAT)
    _quads(CLIPPED_QUAD, True)(gl)


# ------------------------------------------------------------------ glRect, glPolygonMode
@scene(width=64, height=64)
def rect_variants(gl):
    """glRectf, glRecti, glRectd, glRectfv, one of them given right-to-left (CW)."""
    clear(gl, depth=False)
    ortho(gl, 0.0, 64.0, 0.0, 64.0)
    gl.glColor3f(1.0, 0.2, 0.2)
    gl.glRectf(2.5, 3.25, 29.5, 30.0)
    gl.glColor3f(0.2, 1.0, 0.2)
    gl.glRecti(34, 2, 62, 29)
    gl.glColor3f(0.2, 0.4, 1.0)
    gl.glRectd(30.5, 33.5, 3.0, 61.75)            # x1 < x0: clockwise
    gl.glColor3f(1.0, 1.0, 0.3)
    gl.glRectfv([35.0, 34.0], [60.6, 60.4])


@scene(width=64, height=64)
def rect_culled_clockwise(gl):
    gl.glEnable(gl.GL_CULL_FACE)
    rect_variants(gl)


def _polygon_mode(front, back, point_size=1.0, line_width=1.0):
    def draw(gl):
        clear(gl, depth=False)
        ortho(gl)
        gl.glPolygonMode(gl.GL_FRONT, getattr(gl, "GL_" + front))
        gl.glPolygonMode(gl.GL_BACK, getattr(gl, "GL_" + back))
        gl.glPointSize(point_size)
        gl.glLineWidth(line_width)
        for mode, (dx, dy) in (("TRIANGLES", (-0.5, -0.5)), ("QUADS", (0.5, -0.5)),
                               ("POLYGON", (0.0, 0.5))):
            draw_mode(gl, mode, [(0.5 * x + dx, 0.5 * y + dy) for x, y in MODE_VERTICES[mode]])
    return draw


scene(96, 96, name="polygon_mode_line")(_polygon_mode("LINE", "LINE"))
scene(96, 96, name="polygon_mode_point")(_polygon_mode("POINT", "POINT", point_size=3.0))
scene(96, 96, name="polygon_mode_fill_front_line_back")(_polygon_mode("FILL", "LINE",
                                                                      line_width=2.0))


# ------------------------------------------------------------------ strips buffered together
STRIP_A = [(-0.9, -0.6), (-0.9, 0.6), (-0.3, -0.55), (-0.35, 0.65), (0.2, -0.5), (0.15, 0.7)]
STRIP_CLIPPED = [(0.3, -0.5), (0.35, 0.6), (0.8, -0.45), (0.85, 0.55), (1.3, -0.4), (1.25, 0.5)]


def _strips(in_list):
    """Quads and strips in separate glBegin/glEnd pairs with no state change between them
    (vbo buffers them as one vertex buffer of several primitives, not merged across the
    strip): the clipped quads take the pipeline path, the unclipped ones must not."""
    def draw(gl):
        clear(gl, depth=False)
        ortho(gl)
        if in_list:
            lst = gl.glGenLists(1)
            gl.glNewList(lst, gl.GL_COMPILE)
        draw_mode(gl, "QUADS", [v for q in QUAD_GRID[:3] for v in q])   # unclipped: split 0-2
        draw_mode(gl, "QUAD_STRIP", STRIP_A)
        draw_mode(gl, "QUADS", CLIPPED_QUAD)          # its own draw: only it is split 1-3
        draw_mode(gl, "QUAD_STRIP", STRIP_CLIPPED)
        draw_mode(gl, "TRIANGLE_STRIP", [(x, y - 0.3) for x, y in STRIP_A])
        draw_mode(gl, "LINE_STRIP", [(x, y + 0.2) for x, y in STRIP_CLIPPED])
        draw_mode(gl, "QUAD_STRIP", [(x + 0.1, y * 0.5) for x, y in STRIP_A])
        if in_list:
            gl.glEndList()
            gl.glCallList(lst)
    return draw


scene(96, 96, name="strips_buffered_one_clipped")(_strips(False))
scene(96, 96, name="strips_display_list_one_clipped")(_strips(True))
