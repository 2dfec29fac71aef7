"""GL 1.4 secondary colour and fog coordinate: GL_COLOR_SUM with lighting off (the secondary
colour added after texturing, smooth and flat), lit with and without separate specular,
secondary colour and fog coordinate arrays (glDrawArrays, glDrawElements, glArrayElement),
display lists, and GL_FOG_COORD_SRC = GL_FOG_COORD in each fog mode with per-vertex fog
coordinates (negative ones too: the vertex program takes their absolute value).
"""
import numpy as np

from conformance.scenes import scene
from conformance.scenes._common import clear, light, lit_view, material, ortho, perspective
from conformance.scenes._geometry import draw_sphere
from conformance.scenes.texture import checker, texture

# a fan of triangles in perspective: per-vertex primary and secondary colours
_RIM = 10


def _fan_vertices():
    a = np.linspace(0.0, 2.0 * np.pi, _RIM + 1)
    return [(0.0, 0.0, -3.0)] + [(1.6 * np.cos(t), 1.2 * np.sin(t), -3.0 - 1.5 * np.sin(t)) for t in a]


def _fan(gl, textured=False):
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    for k, (x, y, z) in enumerate(_fan_vertices()):
        gl.glColor3f(0.2 + 0.07 * (k % 5), 0.3, 0.5 - 0.04 * k)
        gl.glSecondaryColor3f(0.05 * k, 0.6 - 0.05 * k, 0.3 * (k % 3))
        if textured:
            gl.glTexCoord2f(0.5 + 0.5 * x / 1.6, 0.5 + 0.5 * y / 1.2)
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def _sum_view(gl):
    clear(gl)
    perspective(gl, 50.0, 1.0, 1.0, 20.0)
    gl.glEnable(gl.GL_COLOR_SUM)


@scene(width=96, height=96)
def seccolor_sum_smooth(gl):
    """Unlit: rgb = primary + secondary (clamped after the sum), alpha the primary's."""
    _sum_view(gl)
    _fan(gl)


@scene(width=96, height=96)
def seccolor_sum_flat(gl):
    """Flat shading: both colours from the provoking vertex."""
    _sum_view(gl)
    gl.glShadeModel(gl.GL_FLAT)
    _fan(gl)


@scene(width=96, height=96)
def seccolor_sum_textured(gl):
    """The secondary colour is added after the texture environment (GL 1.4 3.9)."""
    _sum_view(gl)
    texture(gl, checker(32, 4))
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    _fan(gl, textured=True)


@scene(width=96, height=96)
def seccolor_sum_textured_flat(gl):
    _sum_view(gl)
    gl.glShadeModel(gl.GL_FLAT)
    texture(gl, checker(32, 4))
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    _fan(gl, textured=True)


@scene(width=64, height=64)
def seccolor_sum_current(gl):
    """Current colours set outside glBegin/glEnd only (constant inputs), over- and
    under-range secondary values (clamped), and COLOR_SUM off again for the last quad."""
    clear(gl)
    ortho(gl, 0.0, 4.0, 0.0, 4.0)
    gl.glEnable(gl.GL_COLOR_SUM)
    gl.glColor4f(0.3, 0.4, 0.5, 1.0)
    for k, sec in enumerate([(0.5, 0.25, 0.125), (2.0, -1.0, 0.6), (0.0, 0.0, 0.0)]):
        gl.glSecondaryColor3f(*sec)
        gl.glRectf(k + 0.1, 0.5, k + 0.9, 3.5)
    gl.glDisable(gl.GL_COLOR_SUM)
    gl.glSecondaryColor3ub(255, 255, 0)
    gl.glRectf(3.1, 0.5, 3.9, 3.5)


@scene(width=96, height=96)
def seccolor_lit_color_sum(gl):
    """Lit spheres with GL_COLOR_SUM: the current secondary colour is not used; with
    single colour nothing is added, with separate specular the specular colour is."""
    lit_view(gl, 96, 96, distance=4.0, fovy=50.0, global_ambient=(0.1, 0.1, 0.1, 1.0))
    light(gl, 0, position=(0.4, 0.8, 1.0, 0.0), specular=(1.0, 1.0, 1.0, 1.0))
    material(gl, diffuse=(0.6, 0.3, 0.2, 1.0), specular=(0.8, 0.8, 0.8, 1.0), shininess=20.0)
    gl.glEnable(gl.GL_COLOR_SUM)
    gl.glSecondaryColor3f(0.0, 0.0, 0.8)
    gl.glPushMatrix()
    gl.glTranslatef(-0.8, 0.0, 0.0)
    draw_sphere(gl, 0.7, 16, 12)
    gl.glPopMatrix()
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glTranslatef(0.8, 0.0, 0.0)
    draw_sphere(gl, 0.7, 16, 12)


def _grid_arrays(n=6):
    """A perspective grid of n x n vertices: positions, colours (float), secondary colours
    (unsigned byte, size 3) and fog coordinates (float, some negative), and the indices
    of its quads."""
    ys, xs = np.mgrid[0:n, 0:n]
    pos = np.stack([xs * 3.0 / (n - 1) - 1.5, ys * 2.4 / (n - 1) - 1.2, -2.0 - 0.6 * ys], -1)
    col = np.stack([0.2 + 0.1 * xs, 0.25 + 0.0 * xs, 0.6 - 0.08 * ys, 1.0 + 0.0 * xs], -1)
    sec = np.stack([(xs * 50) % 256, (ys * 40 + 30) % 256, ((xs + ys) * 23) % 256], -1)
    fogc = (xs - 2.0) * 1.3 + ys * 0.9
    quads = [(j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i)
             for j in range(n - 1) for i in range(n - 1)]
    return (pos.reshape(-1, 3).astype(np.float32), col.reshape(-1, 4).astype(np.float32),
            sec.reshape(-1, 3).astype(np.uint8), fogc.reshape(-1).astype(np.float32),
            np.array(quads, np.uint16).reshape(-1))


def _enable_arrays(gl, pos, col, sec, fogc):
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, col)
    if sec is not None:
        gl.glEnableClientState(gl.GL_SECONDARY_COLOR_ARRAY)
        gl.glSecondaryColorPointer(3, gl.GL_UNSIGNED_BYTE, 0, sec)
    if fogc is not None:
        gl.glEnableClientState(gl.GL_FOG_COORD_ARRAY)
        gl.glFogCoordPointer(gl.GL_FLOAT, 0, fogc)


def _grid_elements(gl, fog_coords):
    """The grid's quads by glDrawElements with its secondary colours (and fog coordinates)."""
    pos, col, sec, fogc, quads = _grid_arrays()
    _enable_arrays(gl, pos, col, sec, fogc if fog_coords else None)
    gl.glDrawElements(gl.GL_QUADS, len(quads), gl.GL_UNSIGNED_SHORT, quads)


@scene(width=96, height=96)
def seccolor_array_draw_elements(gl):
    _sum_view(gl)
    _grid_elements(gl, False)


@scene(width=96, height=96)
def seccolor_array_draw_arrays_flat(gl):
    """glDrawArrays of a strip, flat, with a float size-4 secondary colour array."""
    _sum_view(gl)
    gl.glShadeModel(gl.GL_FLAT)
    pos, col, _, _, _ = _grid_arrays()
    sec4 = np.ascontiguousarray(col[::-1] * np.float32(0.7))
    _enable_arrays(gl, pos, col, None, None)
    gl.glEnableClientState(gl.GL_SECONDARY_COLOR_ARRAY)
    gl.glSecondaryColorPointer(4, gl.GL_FLOAT, 0, sec4)
    gl.glDrawArrays(gl.GL_TRIANGLE_STRIP, 0, 12)
    gl.glDrawArrays(gl.GL_TRIANGLE_STRIP, 18, 12)


@scene(width=96, height=96)
def seccolor_array_element(gl):
    """glArrayElement inside glBegin/glEnd takes the secondary colour and fog coordinate
    from their arrays."""
    _sum_view(gl)
    _fog(gl, gl.GL_LINEAR, 0.0, 6.0)
    pos, col, sec, fogc, quads = _grid_arrays()
    _enable_arrays(gl, pos, col, sec, fogc)
    gl.glBegin(gl.GL_QUADS)
    for i in quads.tolist():
        gl.glArrayElement(i)
    gl.glEnd()


@scene(width=96, height=96)
def seccolor_display_list(gl):
    """A list with secondary colours inside glBegin/glEnd and a current one outside it,
    called twice (the second call under another modelview)."""
    _sum_view(gl)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glSecondaryColor3f(0.0, 0.4, 0.0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.4, 0.1, 0.1); gl.glVertex3f(-1.0, -1.0, -3.0)
    gl.glColor3f(0.1, 0.4, 0.1); gl.glVertex3f(0.2, -1.0, -3.5)
    gl.glColor3f(0.1, 0.1, 0.4); gl.glVertex3f(-0.4, 0.3, -3.0)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.3, 0.3, 0.3)
    gl.glSecondaryColor3f(0.6, 0.0, 0.0); gl.glVertex3f(0.0, 0.0, -3.0)
    gl.glSecondaryColor3f(0.0, 0.0, 0.6); gl.glVertex3f(1.2, 0.0, -4.0)
    gl.glSecondaryColor3f(0.5, 0.5, 0.0); gl.glVertex3f(0.6, 1.1, -3.0)
    gl.glEnd()
    gl.glEndList()
    gl.glCallList(lst)
    gl.glTranslatef(-0.3, -0.6, -1.0)
    gl.glCallList(lst)


# ------------------------------------------------------------------ fog coordinates

def _fog(gl, mode, start=None, end=None, density=None, color=(0.7, 0.7, 0.75, 1.0)):
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, mode)
    gl.glFogfv(gl.GL_FOG_COLOR, list(color))
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
    if start is not None:
        gl.glFogf(gl.GL_FOG_START, start)
        gl.glFogf(gl.GL_FOG_END, end)
    if density is not None:
        gl.glFogf(gl.GL_FOG_DENSITY, density)


def _fog_quads(gl):
    """Two perspective quads whose corners have their own fog coordinates (the far one
    crossing zero: |c| is interpolated)."""
    clear(gl)
    perspective(gl, 50.0, 1.0, 1.0, 20.0)
    gl.glBegin(gl.GL_QUADS)
    for (x, y, z), fc, col in [((-1.6, -1.4, -3.0), 0.0, (1.0, 0.2, 0.2)), ((0.2, -1.4, -3.0), 2.0, (0.2, 1.0, 0.2)),
                               ((0.2, 0.2, -5.0), 5.0, (0.2, 0.2, 1.0)), ((-1.6, 0.2, -5.0), 0.5, (1.0, 1.0, 0.2)),
                               ((0.0, 0.0, -4.0), -3.0, (0.9, 0.4, 0.1)), ((1.6, 0.0, -4.0), 1.5, (0.1, 0.8, 0.8)),
                               ((1.6, 1.6, -6.0), -0.5, (0.8, 0.1, 0.8)), ((0.0, 1.6, -6.0), 4.0, (0.5, 0.5, 0.5))]:
        gl.glColor3f(*col)
        gl.glFogCoordf(fc)
        gl.glVertex3f(x, y, z)
    gl.glEnd()


@scene(width=96, height=96)
def fogcoord_linear(gl):
    _fog(gl, gl.GL_LINEAR, 0.5, 4.5)
    _fog_quads(gl)


@scene(width=96, height=96)
def fogcoord_exp(gl):
    _fog(gl, gl.GL_EXP, density=0.45)
    _fog_quads(gl)


@scene(width=96, height=96)
def fogcoord_exp2_flat(gl):
    """Flat colours, the fog coordinate still interpolated."""
    _fog(gl, gl.GL_EXP2, density=0.4)
    gl.glShadeModel(gl.GL_FLAT)
    _fog_quads(gl)


@scene(width=96, height=96)
def fogcoord_current_and_depth(gl):
    """The current fog coordinate (set outside glBegin/glEnd), then GL_FRAGMENT_DEPTH again
    for a lit sphere, then the fog coordinate source for a lit one."""
    lit_view(gl, 96, 96, distance=4.0, fovy=50.0)
    light(gl, 0, position=(0.3, 0.5, 1.0, 0.0))
    _fog(gl, gl.GL_LINEAR, 0.0, 3.0)
    gl.glFogCoordf(1.2)
    gl.glPushMatrix()
    gl.glTranslatef(-0.9, 0.5, 0.0)
    draw_sphere(gl, 0.5, 14, 10)
    gl.glFogi(gl.GL_FOG_COORDINATE_SOURCE, gl.GL_FRAGMENT_DEPTH)
    gl.glTranslatef(1.8, 0.0, -1.0)
    draw_sphere(gl, 0.5, 14, 10)
    gl.glPopMatrix()
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORDINATE)
    gl.glFogCoordf(-2.0)
    gl.glTranslatef(0.0, -0.7, 0.0)
    draw_sphere(gl, 0.5, 14, 10)


@scene(width=96, height=96)
def fogcoord_array_draw_elements(gl):
    """Fog coordinate and secondary colour arrays together, GL_COLOR_SUM and EXP fog."""
    _sum_view(gl)
    _fog(gl, gl.GL_EXP, density=0.3)
    _grid_elements(gl, True)


@scene(width=96, height=96)
def fogcoord_array_draw_arrays_double(gl):
    """GL_DOUBLE fog coordinates with a stride, glDrawArrays of points and a strip."""
    clear(gl)
    perspective(gl, 50.0, 1.0, 1.0, 20.0)
    _fog(gl, gl.GL_LINEAR, 0.0, 5.0)
    pos, col, _, fogc, _ = _grid_arrays()
    _enable_arrays(gl, pos, col, None, None)
    pairs = np.zeros((len(fogc), 2), np.float64)
    pairs[:, 0] = fogc
    gl.glEnableClientState(gl.GL_FOG_COORD_ARRAY)
    gl.glFogCoordPointer(gl.GL_DOUBLE, 16, pairs)
    gl.glDrawArrays(gl.GL_TRIANGLE_STRIP, 6, 12)
    gl.glPointSize(3.0)
    gl.glDrawArrays(gl.GL_POINTS, 24, 12)


@scene(width=96, height=96)
def fogcoord_display_list(gl):
    """Fog coordinates inside a list's glBegin/glEnd; the current one outside the list
    for the second batch (not given per vertex there)."""
    clear(gl)
    perspective(gl, 50.0, 1.0, 1.0, 20.0)
    _fog(gl, gl.GL_LINEAR, 0.0, 4.0, color=(0.2, 0.2, 0.2, 1.0))
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.8, 0.2)
    gl.glFogCoordf(0.0); gl.glVertex3f(-1.5, -1.0, -3.0)
    gl.glFogCoordf(3.5); gl.glVertex3f(0.0, -1.0, -3.0)
    gl.glFogCoordf(1.5); gl.glVertex3f(-0.7, 0.4, -3.0)
    gl.glEnd()
    gl.glEndList()
    lst2 = gl.glGenLists(1)
    gl.glNewList(lst2, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.2, 0.8, 1.0)
    gl.glVertex3f(0.2, 0.0, -3.0); gl.glVertex3f(1.5, 0.0, -3.0); gl.glVertex3f(0.9, 1.3, -3.0)
    gl.glEnd()
    gl.glEndList()
    gl.glCallList(lst)
    gl.glCallList(lst2)          # the current fog coordinate: the last one lst gave
    gl.glFogCoordf(2.2)
    gl.glTranslatef(0.0, -0.3, -1.0)
    gl.glCallList(lst2)


@scene(width=96, height=96)
def seccolor_sum_constant_primary(gl):
    """The primary colour current (a constant input of the fragment shader), the
    secondary one per vertex (interpolated)."""
    _sum_view(gl)
    gl.glColor3f(0.3, 0.35, 0.2)
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    for k, (x, y, z) in enumerate(_fan_vertices()):
        gl.glSecondaryColor3f(0.05 * k, 0.6 - 0.05 * k, 0.3 * (k % 3))
        gl.glVertex3f(x, y, z)
    gl.glEnd()


@scene(width=96, height=96)
def seccolor_sum_constant_secondary(gl):
    """The primary colour per vertex, the secondary one current (a constant input)."""
    _sum_view(gl)
    gl.glSecondaryColor3f(0.15, 0.3, 0.05)
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    for k, (x, y, z) in enumerate(_fan_vertices()):
        gl.glColor3f(0.2 + 0.07 * (k % 5), 0.3, 0.5 - 0.04 * k)
        gl.glVertex3f(x, y, z)
    gl.glEnd()


@scene(width=96, height=96)
def seccolor_fogcoord_clipped(gl):
    """Triangles crossing the near plane and a user clip plane: the clipper interpolates
    the secondary colour and the fog coordinate of the new vertices."""
    _sum_view(gl)
    _fog(gl, gl.GL_LINEAR, 0.0, 5.0, color=(0.1, 0.1, 0.1, 1.0))
    gl.glClipPlane(gl.GL_CLIP_PLANE0, [1.0, 0.3, 0.0, 0.9])
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glBegin(gl.GL_TRIANGLES)
    for (x, y, z), fc in [((-2.0, -1.0, -0.2), -1.0), ((1.5, -1.2, -4.0), 4.0), ((0.0, 1.5, -2.5), 2.0),
                          ((-1.0, 0.2, -3.0), 0.5), ((2.0, 0.5, 0.5), 3.0), ((0.5, 1.8, -5.0), -4.0)]:
        gl.glColor3f(0.4 + 0.1 * x, 0.3, 0.2 - 0.05 * z)
        gl.glSecondaryColor3f(0.2 * fc * fc / 4.0, 0.1 + 0.1 * y, 0.3)
        gl.glFogCoordf(fc)
        gl.glVertex3f(x, y, z)
    gl.glEnd()


@scene(width=96, height=96)
def seccolor_many_objects(gl):
    """Small objects, each under its own modelview and with its own current secondary
    colour and fog coordinate (set outside glBegin/glEnd)."""
    _sum_view(gl)
    _fog(gl, gl.GL_EXP, density=0.35)
    for i in range(12):
        gl.glPushMatrix()
        gl.glTranslatef(-1.5 + 0.27 * i, -1.0 + 0.18 * i, -3.0 - 0.1 * i)
        gl.glRotatef(15.0 * i, 0.0, 0.0, 1.0)
        gl.glSecondaryColor3f(0.05 * i, 0.5 - 0.04 * i, 0.2)
        gl.glFogCoordf(0.3 * i)
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3f(0.3, 0.2 + 0.05 * i, 0.4)
        for x, y in ((-0.2, -0.2), (0.2, -0.2), (0.2, 0.2), (-0.2, 0.2)):
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glPopMatrix()


@scene(width=96, height=96)
def seccolor_array_display_list(gl):
    """glDrawElements of secondary colour and fog coordinate arrays compiled into a list
    (the arrays are copied at compile time), called after the arrays changed."""
    _sum_view(gl)
    _fog(gl, gl.GL_EXP2, density=0.3)
    pos, col, sec, fogc, quads = _grid_arrays()
    _enable_arrays(gl, pos, col, sec, fogc)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glDrawElements(gl.GL_QUADS, len(quads), gl.GL_UNSIGNED_SHORT, quads)
    gl.glEndList()
    sec[:] = 0
    fogc[:] = 0.0
    gl.glCallList(lst)


@scene(width=96, height=96)
def seccolor_fogcoord_half_float_arrays(gl):
    """GL_HALF_FLOAT secondary colour (size 4) and fog coordinate arrays."""
    _sum_view(gl)
    _fog(gl, gl.GL_LINEAR, -1.0, 6.0)
    pos, col, sec, fogc, quads = _grid_arrays()
    _enable_arrays(gl, pos, col, None, None)
    gl.glEnableClientState(gl.GL_SECONDARY_COLOR_ARRAY)
    gl.glSecondaryColorPointer(4, gl.GL_HALF_FLOAT, 0, np.ascontiguousarray(col[::-1] * 0.6, np.float16))
    gl.glEnableClientState(gl.GL_FOG_COORD_ARRAY)
    gl.glFogCoordPointer(gl.GL_HALF_FLOAT, 0, fogc.astype(np.float16))
    gl.glDrawElements(gl.GL_QUADS, len(quads), gl.GL_UNSIGNED_SHORT, quads)


@scene(width=96, height=96)
def seccolor_lines_points(gl):
    """GL_COLOR_SUM and fog coordinates on lines (smooth, and flat and wide) and points."""
    _sum_view(gl)
    _fog(gl, gl.GL_LINEAR, 0.0, 4.0, color=(0.0, 0.0, 0.3, 1.0))
    gl.glBegin(gl.GL_LINES)
    for i in range(10):
        gl.glColor3f(0.5, 0.2 + 0.05 * i, 0.1)
        gl.glSecondaryColor3f(0.0, 0.1 * i, 0.4)
        gl.glFogCoordf(0.4 * i)
        gl.glVertex3f(-1.5 + 0.3 * i, -1.2, -3.0)
        gl.glSecondaryColor3f(0.5, 0.0, 0.05 * i)
        gl.glFogCoordf(-3.0)
        gl.glVertex3f(-1.2 + 0.3 * i, 0.4, -4.0)
    gl.glEnd()
    gl.glLineWidth(3.0)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glBegin(gl.GL_LINE_STRIP)
    for i in range(6):
        gl.glColor3f(0.3, 0.1 * i, 0.2)      # (the strip's last segment is clipped: its
        gl.glSecondaryColor3f(0.1 * i, 0.3, 0.0)   # new end takes the provoking colours)
        gl.glFogCoordf(0.6 * i)
        gl.glVertex3f(-1.5 + 0.6 * i, 0.8 + 0.1 * (i % 2), -3.0)
    gl.glEnd()
    gl.glPointSize(4.0)
    gl.glBegin(gl.GL_POINTS)
    for i in range(8):
        gl.glSecondaryColor3f(0.6, 0.1 * i, 0.0)
        gl.glFogCoordf(0.5 * i)
        gl.glVertex3f(-1.4 + 0.4 * i, -1.6, -3.0)
    gl.glEnd()
