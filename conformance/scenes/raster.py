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


@scene(width=64, height=64)
def small_draws_interleaved(gl):
    """Many small triangle draws (which pyfixedgl queues and rasterises together) with a
    colour change between each, interleaved with lines, points, a glBitmap, a glDrawPixels,
    a scissored clear and glReadPixels read-backs whose values steer later colours: every
    operation sees exactly the draws made before it."""
    import numpy as np
    clear(gl)
    pixel_ortho(gl, 64, 64)

    def tri(k, x, y, z=0.0):
        gl.glColor3f(*color(k))
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex3f(x, y, z)
        gl.glVertex3f(x + 9.3, y + 1.7, z)
        gl.glVertex3f(x + 3.1, y + 8.6, z)
        gl.glEnd()

    def read(x, y):
        data = gl.glReadPixels(x, y, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
        raw = data if isinstance(data, (bytes, bytearray)) else np.asarray(data).tobytes()
        return np.frombuffer(raw, np.uint8)[:4].astype(float) / 255.0

    for k in range(24):
        tri(k, 2.5 + 7.0 * (k % 8), 2.5 + 7.0 * (k // 8), 0.1 * (k % 3) - 0.1)
    line_colour = read(5, 5) + read(12, 19)      # (read while the draws are queued)
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(*(0.5 * line_colour[:3]))
    gl.glVertex2f(0.5, 12.5)
    gl.glVertex2f(63.5, 20.5)
    gl.glEnd()
    for k in range(24, 32):
        tri(k, 4.5 + 7.0 * (k % 8), 1.0 + 7.0 * (k // 8), 0.5)
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    for k in range(6):
        gl.glColor3f(*color(k + 5))
        gl.glVertex2f(5.5 + 9.0 * k, 30.5)
    gl.glEnd()
    tri(40, 20.0, 27.0, -0.5)
    gl.glColor3f(0.9, 0.9, 0.2)
    gl.glRasterPos2f(30.0, 25.0)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glBitmap(8, 8, 0.0, 0.0, 0.0, 0.0, bytes([0x81, 0x42, 0x24, 0x18, 0x18, 0x24, 0x42, 0x81]))
    tri(41, 31.0, 26.0, -0.6)
    gl.glRasterPos2f(44.0, 24.0)
    gl.glDrawPixels(4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(range(0, 256, 4)))
    tri(42, 45.0, 23.0, -0.7)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(8, 8, 10, 10)
    gl.glClearColor(0.3, 0.0, 0.3, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    # read-backs in the middle of the frame choose the colours of the last row of triangles
    tri(43, 1.0, 36.0, 0.3)
    for k in range(8):
        r, g, b, _ = read(5 + 7 * k, 5 + 7 * (k % 4)) if k else read(3, 38)
        gl.glColor3f(g, b, r)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(1.0 + 7.5 * k, 40.0)
        gl.glVertex2f(8.0 + 7.5 * k, 41.0)
        gl.glVertex2f(3.0 + 7.5 * k, 50.0)
        gl.glEnd()
        tri(k + 50, 2.0 + 7.5 * k, 52.0, -0.2)


def _sphere_arrays(slices, stacks, radius):
    """Positions, unit normals and GL_TRIANGLES indices of a latitude-longitude sphere."""
    import numpy as np
    th = np.linspace(0.0, np.pi, stacks + 1)
    ph = np.linspace(0.0, 2.0 * np.pi, slices + 1)
    t, p = np.meshgrid(th, ph, indexing="ij")
    nrm = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], -1).reshape(-1, 3)
    row = slices + 1
    i, j = np.meshgrid(np.arange(stacks), np.arange(slices), indexing="ij")
    a = (i * row + j).ravel()
    quads = np.stack([a, a + row, a + row + 1, a, a + row + 1, a + 1], -1).reshape(-1, 3)
    return (radius * nrm).astype(np.float32), nrm.astype(np.float32), quads.astype(np.uint32)


@scene(width=320, height=240)
def large_batches_parallel(gl):
    """Draws big enough for pyfixedgl's parallel paths (vertex stage from 20 000 vertices,
    triangle setup from 20 000 triangles, shading from 16 384 bounding-box pixels, with
    the rows dealt out to the threads in blocks): a lit, depth-tested 28 800-triangle
    sphere through glDrawElements, a large blended strip over it, a second sphere
    behind, smooth and flat."""
    from conformance.scenes._common import light, lit_view, material
    lit_view(gl, 320, 240, distance=4.0)
    light(gl, 0, position=(2.0, 3.0, 4.0, 1.0), diffuse=(1.0, 0.95, 0.9, 1.0),
          specular=(1.0, 1.0, 1.0, 1.0), linear_attenuation=0.05)
    light(gl, 1, position=(-1.0, -0.5, 1.0, 0.0), diffuse=(0.2, 0.3, 0.6, 1.0))
    material(gl, ambient=(0.2, 0.1, 0.1, 1.0), diffuse=(0.8, 0.5, 0.3, 1.0),
             specular=(0.6, 0.6, 0.6, 1.0), shininess=40.0)
    pos, nrm, idx = _sphere_arrays(160, 90, 1.3)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    gl.glNormalPointer(gl.GL_FLOAT, 0, nrm)
    gl.glDrawElements(gl.GL_TRIANGLES, idx.size, gl.GL_UNSIGNED_INT, idx)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glTranslatef(1.2, 0.6, -2.5)
    gl.glDrawElements(gl.GL_TRIANGLES, idx.size, gl.GL_UNSIGNED_INT, idx)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -3.0)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glBegin(gl.GL_QUAD_STRIP)
    for k in range(9):
        x = -1.6 + 0.4 * k
        gl.glColor4f(0.2 + 0.1 * k, 0.9 - 0.1 * k, 0.5, 0.35 + 0.05 * k)
        gl.glVertex3f(x, -0.9 + 0.1 * k, 0.3)
        gl.glVertex3f(x + 0.1, 0.7 + 0.05 * k, -0.2)
    gl.glEnd()
    gl.glDisable(gl.GL_BLEND)
