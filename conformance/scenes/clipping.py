"""Clipping: each frustum plane, user clip planes GL_CLIP_PLANE0..5, large perspective
triangles crossing the near plane, flat-shaded clipped primitives, points and lines at
the viewport edges."""
import math

from conformance.scenes import scene
from conformance.scenes._common import (clear, frustum, light, lit_view, material, ortho,
                                        perspective)
from conformance.scenes._geometry import draw_sphere, normal_colors
from conformance.scenes.primitives import color, draw_mode

# One smooth triangle per frustum plane, in eye coordinates (glFrustum near 1, far 6,
# half-width 0.5 at the near plane, so |x|, |y| <= 0.5 * (-z) inside).
FRUSTUM_TRIANGLES = {
    "left": [(-3.0, -0.6, -3.0), (0.8, -0.9, -3.0), (0.2, 1.1, -3.0)],
    "right": [(-0.7, 1.0, -2.5), (-0.9, -1.0, -2.5), (2.6, 0.2, -2.5)],
    "bottom": [(-1.0, 0.9, -3.0), (0.2, -4.0, -3.0), (1.2, 0.6, -3.0)],
    "top": [(-1.2, -1.1, -3.5), (1.1, -1.0, -3.5), (-0.2, 3.9, -3.5)],
    "near": [(-0.9, -0.6, -0.3), (0.9, -0.8, -3.2), (0.1, 1.0, -2.8)],
    "far": [(-1.2, -1.0, -2.0), (1.5, -0.4, -9.0), (-0.3, 1.2, -4.0)],
}


def _frustum_scene(plane):
    def draw(gl):
        clear(gl)
        frustum(gl, -0.5, 0.5, -0.5, 0.5, 1.0, 6.0)
        gl.glBegin(gl.GL_TRIANGLES)
        for k, v in enumerate(FRUSTUM_TRIANGLES[plane]):
            gl.glColor3f(*color(k))
            gl.glVertex3f(*v)
        gl.glEnd()
    return draw


for _plane in FRUSTUM_TRIANGLES:
    scene(80, 80, name=f"clip_frustum_{_plane}")(_frustum_scene(_plane))


def _user_plane_equation(i, offset):
    a = math.radians(60.0 * i + 10.0)
    return [math.cos(a), math.sin(a), 0.4 * (i % 3 - 1), offset + 0.25 * (i % 2)]


def _user_planes(planes, offset=0.0):
    def draw(gl):
        clear(gl)
        perspective(gl, 40.0, 1.0, 1.0, 10.0)
        gl.glTranslatef(0.0, 0.0, -5.0)
        gl.glRotatef(25.0, 1.0, 1.0, 0.0)
        for i in planes:
            gl.glClipPlane(gl.GL_CLIP_PLANE0 + i, _user_plane_equation(i, offset))
            gl.glEnable(gl.GL_CLIP_PLANE0 + i)
        gl.glRotatef(-40.0, 0.0, 1.0, 0.0)     # the planes stay where they were set
        draw_sphere(gl, 1.5, 28, 18, colors=normal_colors)
    return draw


for _i in range(6):
    scene(80, 80, name=f"clip_user_plane{_i}")(_user_planes([_i]))
scene(80, 80, name="clip_user_planes_all")(_user_planes(range(6), offset=0.9))


@scene(width=128, height=96)
def clip_near_large_triangles(gl):
    """A lit floor of big triangles running from behind the eye to the far distance."""
    lit_view(gl, 128, 96, distance=0.0)
    frustum(gl, -0.4, 0.4, -0.3, 0.3, 0.5, 40.0)
    light(gl, 0, position=(0.0, 3.0, -4.0, 1.0), linear_attenuation=0.02)
    material(gl, diffuse=(0.7, 0.7, 0.5, 1.0), specular=(0.3, 0.3, 0.3, 1.0), shininess=10.0)
    gl.glRotatef(12.0, 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 1.0, 0.0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(0.0, 1.0, 0.0)
    for k, (x0, z0) in enumerate(((-30, 10), (-8, 10), (14, 10))):
        for x, z in ((x0, z0), (x0 + 22, z0), (x0 + 11, -35)):
            gl.glColor3f(*color(k))
            gl.glVertex3f(float(x), -1.5, float(z))
    gl.glEnd()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glBegin(gl.GL_TRIANGLES)                  # unlit, smooth, crossing near and far
    for k, v in enumerate(((-2.0, 2.0, 3.0), (3.0, -0.5, -50.0), (-3.0, -0.8, -2.0))):
        gl.glColor3f(*color(k + 3))
        gl.glVertex3f(*v)
    gl.glEnd()


@scene(width=96, height=96)
def clip_flat_shaded(gl):
    """Flat triangles, quads and polygons, both windings, cut by the window edges."""
    clear(gl, depth=False)
    gl.glShadeModel(gl.GL_FLAT)
    ortho(gl)
    draw_mode(gl, "TRIANGLES", [(-1.3, -0.9), (-0.2, -0.8), (-0.7, -0.1),
                                (0.9, -0.4), (1.4, -0.95), (0.2, -0.9)])
    draw_mode(gl, "QUADS", [(-1.2, 0.0), (-0.3, 0.1), (-0.35, 1.3), (-1.1, 0.8)])
    draw_mode(gl, "POLYGON", [(0.1, 0.2), (0.6, -0.05), (1.5, 0.4), (1.2, 1.1), (0.3, 1.25)])


@scene(width=64, height=64)
def clip_points_lines_edges(gl):
    """Points whose centres are just inside/outside the window, lines crossing its edges."""
    clear(gl, depth=False)
    ortho(gl, 0.0, 64.0, 0.0, 64.0)
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    for k, (x, y) in enumerate(((0.2, 10.5), (-0.2, 20.5), (63.8, 30.5), (64.2, 40.5),
                                (20.5, 0.1), (30.5, -0.1), (40.5, 63.9), (50.5, 64.1))):
        gl.glColor3f(*color(k))
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glLineWidth(2.0)
    draw_mode(gl, "LINES", [(-10.0, 5.0), (30.0, 25.0), (50.0, 70.0), (70.0, 40.0),
                            (10.0, 80.0), (25.0, -9.0), (-5.0, 60.0), (66.0, 58.0)])
