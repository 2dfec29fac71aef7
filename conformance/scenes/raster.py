"""Rasterisation rules at ties: points and lines of sizes 1-4 on pixel centres and edges,
triangles with vertices on centres, edges and 1/256 snapping ties, shared-edge overdraw."""
from conformance.scenes import scene
from conformance.scenes._common import clear, pixel_ortho
from conformance.scenes.primitives import color

# Sub-pixel offsets from a pixel corner: corner, quarter, centre, three quarters, and
# values that sit exactly on or next to a 1/256 snapping tie (RNE decides those).
OFFSETS = (0.0, 0.25, 0.5, 0.75, 0.5 + 1 / 512, 0.5 - 1 / 512, 1 / 512, 0.99)
CELL = 9


def _points(gl, size):
    clear(gl, depth=False)
    pixel_ortho(gl, 96, 96)
    gl.glPointSize(size)
    gl.glBegin(gl.GL_POINTS)
    for i, ox in enumerate(OFFSETS):
        for j, oy in enumerate(OFFSETS):
            gl.glColor3f(*color(i + 3 * j))
            gl.glVertex2f(10 + CELL * i + ox, 10 + CELL * j + oy)
    gl.glEnd()


for _size in (1, 2, 3, 4):
    scene(96, 96, name=f"points_ties_size{_size}")(lambda gl, s=float(_size): _points(gl, s))


def _lines(gl, width):
    clear(gl, depth=False)
    pixel_ortho(gl, 96, 96)
    gl.glLineWidth(width)
    gl.glBegin(gl.GL_LINES)
    k = 0
    for i, o in enumerate(OFFSETS):
        for x0, y0, x1, y1 in (
                (4 + o, 6 + 5 * i + o, 40 + o, 6 + 5 * i + o),            # horizontal
                (50 + 5 * i + o, 4 + o, 50 + 5 * i + o, 44 - o),           # vertical
                (4 + 5 * i + o, 50 + o, 24 + 5 * i + o, 70 + o),           # 45 degrees
                (50 + o, 50 + 5 * i + o, 92 - o, 58 + 5 * i + 0.5 * o),    # shallow
                (8 + 3 * i, 92 - o, 11 + 3 * i + o, 76 + o)):              # steep
            gl.glColor3f(*color(k))
            gl.glVertex2f(x0, y0)
            gl.glColor3f(*color(k + 4))
            gl.glVertex2f(x1, y1)
            k += 1
    gl.glEnd()


for _width in (1, 2, 3, 4):
    scene(96, 96, name=f"lines_ties_width{_width}")(lambda gl, w=float(_width): _lines(gl, w))


@scene(width=64, height=64)
def triangles_ties_overdraw(gl):
    """Triangles sharing edges through pixel centres, added with blending: a pixel drawn
    twice is brighter, one drawn by nobody is background (fill rule, no gaps, no overlap)."""
    clear(gl, (0.0, 0.0, 0.0, 0.0), depth=False)
    pixel_ortho(gl, 64, 64)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    cx, cy = 32.5, 31.5                       # the fan centre is a pixel centre
    rim = [(0.5, 0.5), (20.5, 0.5), (40.0, 0.5), (63.5, 0.5), (63.5, 20.5), (63.5, 40.0),
           (63.5, 63.5), (40.5, 63.5), (20.0, 63.5), (0.5, 63.5), (0.5, 40.5), (0.5, 20.0)]
    gl.glBegin(gl.GL_TRIANGLES)
    for k, (x0, y0) in enumerate(rim):
        x1, y1 = rim[(k + 1) % len(rim)]
        gl.glColor4f(0.25 + 0.05 * (k % 3), 0.25, 0.25 - 0.05 * (k % 2), 0.25)
        for x, y in ((cx, cy), (x0, y0), (x1, y1)):
            gl.glVertex2f(x, y)
    gl.glEnd()


@scene(width=64, height=64)
def triangles_subpixel_snapping(gl):
    """Thin triangles whose vertices sit on or next to 1/256-pixel rounding ties."""
    clear(gl, depth=False)
    pixel_ortho(gl, 64, 64)
    gl.glBegin(gl.GL_TRIANGLES)
    for k in range(16):
        t = k / 512.0
        x, y = 4 + (k % 4) * 15, 4 + (k // 4) * 15
        gl.glColor3f(*color(k))
        gl.glVertex2f(x + 0.5 + t, y + 0.5)
        gl.glColor3f(*color(k + 1))
        gl.glVertex2f(x + 12.5 - t, y + 1.5 + t)
        gl.glColor3f(*color(k + 2))
        gl.glVertex2f(x + 2.5 + 3 * t, y + 12.5 - 1 / 512)
    gl.glEnd()
