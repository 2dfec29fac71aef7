"""Fog: each mode on lit spheres receding in depth, perspective and ortho, with blending,
separate specular, flat shading, a radial distance, and unlit primitives.

The fog coordinate is |z_eye| per vertex, the factor is computed per fragment (Mesa's
ff_fragment_shader), so large triangles crossing the fog range show its curvature.
"""
from conformance.scenes import scene
from conformance.scenes._common import BLACK, clear, light, lit_view, material, ortho
from conformance.scenes._geometry import draw_grid, draw_sphere

FOG_COLOR = (0.6, 0.65, 0.7, 1.0)
ZERO_AMBIENT = (0.0, 0.0, 0.0, 1.0)


def _fog(gl, mode, start=None, end=None, density=None, color=FOG_COLOR):
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, mode)
    gl.glFogfv(gl.GL_FOG_COLOR, list(color))
    if start is not None:
        gl.glFogf(gl.GL_FOG_START, start)
    if end is not None:
        gl.glFogf(gl.GL_FOG_END, end)
    if density is not None:
        gl.glFogf(gl.GL_FOG_DENSITY, density)


def _receding_spheres(gl, n=5, dz=-2.2, dx=0.9, radius=0.8):
    """Spheres from 4 to ~13 units in front of the eye, staggered left to right."""
    for i in range(n):
        gl.glPushMatrix()
        gl.glTranslatef(-1.8 + dx * i, 0.3 * (i % 2), dz * i)
        material(gl, diffuse=(0.9, 0.4 - 0.06 * i, 0.2 + 0.15 * i, 1.0),
                 specular=(0.6, 0.6, 0.6, 1.0), shininess=24.0)
        draw_sphere(gl, radius, 20, 14)
        gl.glPopMatrix()


def _lit_spheres(gl, w, h, fog_args, model=None):
    lit_view(gl, w, h, distance=4.0, fovy=50.0, global_ambient=(0.1, 0.1, 0.1, 1.0))
    if model is not None:
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, model)
    light(gl, 0, position=(0.4, 0.8, 1.0, 0.0), specular=(1.0, 1.0, 1.0, 1.0))
    _fog(gl, *fog_args)
    _receding_spheres(gl)


@scene(width=128, height=96)
def fog_linear_perspective(gl):
    _lit_spheres(gl, 128, 96, (gl.GL_LINEAR, 3.0, 14.0))


@scene(width=128, height=96)
def fog_exp_perspective(gl):
    _lit_spheres(gl, 128, 96, (gl.GL_EXP, None, None, 0.12))


@scene(width=128, height=96)
def fog_exp2_perspective(gl):
    _lit_spheres(gl, 128, 96, (gl.GL_EXP2, None, None, 0.11))


@scene(width=128, height=96)
def fog_default_exp(gl):
    """GL_FOG alone: EXP, density 1, black fog colour (0, 0, 0, 0)."""
    lit_view(gl, 128, 96, distance=1.5, fovy=50.0)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_FOG)
    _receding_spheres(gl, dz=-0.4, radius=0.3, dx=0.5)


@scene(width=128, height=96)
def fog_separate_specular(gl):
    """The secondary colour is added before fog, the clamp comes after it."""
    _lit_spheres(gl, 128, 96, (gl.GL_LINEAR, 2.0, 16.0), gl.GL_SEPARATE_SPECULAR_COLOR)


@scene(width=128, height=96)
def fog_linear_ortho(gl):
    """Ortho: w = 1, the fog coordinate is linear in screen space."""
    clear(gl)
    ortho(gl, -3.0, 3.0, -2.25, 2.25, 0.0, 20.0)
    gl.glTranslatef(0.0, 0.0, -3.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, list(ZERO_AMBIENT))
    light(gl, 0, position=(0.4, 0.8, 1.0, 0.0))
    _fog(gl, gl.GL_LINEAR, 2.0, 12.0, color=(0.2, 0.3, 0.5, 1.0))
    _receding_spheres(gl, dz=-2.0)


@scene(width=96, height=96)
def fog_linear_tilted_plane(gl):
    """One grid plane going from near to past the fog end (f clamps to 0 at the back)."""
    lit_view(gl, 96, 96, distance=3.0, fovy=60.0, global_ambient=ZERO_AMBIENT)
    gl.glRotatef(-75.0, 1.0, 0.0, 0.0)
    light(gl, 0, position=(0.0, 0.3, 1.0, 0.0))
    material(gl, diffuse=(0.9, 0.8, 0.3, 1.0), ambient=BLACK)
    _fog(gl, gl.GL_LINEAR, 2.5, 7.0, color=(0.3, 0.3, 0.35, 1.0))
    draw_grid(gl, 12.0, 8)


@scene(width=96, height=96)
def fog_exp2_unlit_quads(gl):
    """Unlit colours (DP4 eye z) on two big quads; fog start/end ignored by EXP2."""
    clear(gl)
    from conformance.scenes._common import perspective
    perspective(gl, 60.0, 1.0, 0.5, 30.0)
    _fog(gl, gl.GL_EXP2, 100.0, -5.0, 0.25, color=(1.0, 1.0, 1.0, 1.0))
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1.0, 0.0, 0.0); gl.glVertex3f(-3.0, -1.0, -1.0)
    gl.glColor3f(0.0, 1.0, 0.0); gl.glVertex3f(3.0, -1.0, -1.0)
    gl.glColor3f(0.0, 0.0, 1.0); gl.glVertex3f(3.0, -1.0, -12.0)
    gl.glColor3f(1.0, 1.0, 0.0); gl.glVertex3f(-3.0, -1.0, -12.0)
    gl.glColor3f(0.2, 0.8, 0.8); gl.glVertex3f(-1.0, 0.0, -3.0)
    gl.glColor3f(0.8, 0.2, 0.8); gl.glVertex3f(1.5, 0.0, -6.0)
    gl.glColor3f(0.8, 0.8, 0.2); gl.glVertex3f(1.5, 2.0, -6.0)
    gl.glColor3f(0.2, 0.2, 0.2); gl.glVertex3f(-1.0, 2.0, -3.0)
    gl.glEnd()


@scene(width=128, height=96)
def fog_blend(gl):
    """Fogged translucent spheres over an opaque fogged floor (fog before blending)."""
    _lit_spheres(gl, 128, 96, (gl.GL_LINEAR, 3.0, 14.0))
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glDepthMask(gl.GL_FALSE)
    material(gl, diffuse=(0.2, 0.9, 0.3, 0.5))
    gl.glPushMatrix()
    gl.glTranslatef(0.5, -0.3, -3.0)
    draw_sphere(gl, 1.3, 20, 14)
    gl.glPopMatrix()


@scene(width=128, height=96)
def fog_flat_shaded(gl):
    """Flat colours, but the fog coordinate is still interpolated per fragment."""
    gl.glShadeModel(gl.GL_FLAT)
    _lit_spheres(gl, 128, 96, (gl.GL_EXP, None, None, 0.15))


@scene(width=128, height=96)
def fog_positional_light(gl):
    """A positional light: the fog coordinate reuses the lighting's eye position z."""
    lit_view(gl, 128, 96, distance=4.0, fovy=50.0, global_ambient=(0.1, 0.1, 0.1, 1.0))
    light(gl, 0, position=(1.0, 1.5, 1.0, 1.0), specular=(1.0, 1.0, 1.0, 1.0))
    _fog(gl, gl.GL_LINEAR, 1.0, 13.0)
    _receding_spheres(gl)


@scene(width=96, height=96)
def fog_lines_points(gl):
    """Fogged lines and points (the coordinate is interpolated along lines too)."""
    clear(gl)
    from conformance.scenes._common import perspective
    perspective(gl, 60.0, 1.0, 0.5, 30.0)
    _fog(gl, gl.GL_LINEAR, 1.0, 15.0, color=(0.0, 0.0, 0.0, 1.0))
    gl.glBegin(gl.GL_LINES)
    for i in range(12):
        gl.glColor3f(1.0, 0.5 + 0.04 * i, 0.2)
        gl.glVertex3f(-2.0 + 0.35 * i, -1.5, -1.0)
        gl.glVertex3f(-2.0 + 0.35 * i, 1.0, -16.0)
    gl.glEnd()
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    for i in range(10):
        gl.glColor3f(0.3, 1.0, 0.9)
        gl.glVertex3f(-1.5 + 0.3 * i, -0.2 + 0.1 * i, -1.5 - 1.5 * i)
    gl.glEnd()
