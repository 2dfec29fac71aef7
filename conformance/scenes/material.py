"""Materials: colour material modes, glMaterial inside Begin/End, normal scaling."""
import numpy as np

from conformance.scenes import scene
from conformance.scenes._common import BLACK, clear, light, lit_view, material, perspective
from conformance.scenes._geometry import draw_rings, draw_sphere, normal_colors, sphere_rings

SPHERE = dict(radius=1.4, slices=28, stacks=18)


def _lit_sphere(gl, w=88, h=88, **sphere):
    lit_view(gl, w, h, global_ambient=(0.3, 0.3, 0.3, 1.0))
    light(gl, 0, position=(0.6, 0.8, 1.0, 0.0), ambient=(0.2, 0.2, 0.2, 1.0),
          specular=(1.0, 1.0, 1.0, 1.0))
    material(gl, ambient=(0.2, 0.2, 0.2, 1.0), diffuse=(0.4, 0.4, 0.4, 1.0),
             specular=(0.3, 0.3, 0.3, 1.0), emission=BLACK, shininess=30.0)
    draw_sphere(gl, **dict(SPHERE, **sphere))


# ------------------------------------------------------------------ glColorMaterial
def _color_material(mode):
    def draw(gl):
        gl.glColorMaterial(gl.GL_FRONT_AND_BACK, getattr(gl, "GL_" + mode))
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        _lit_sphere(gl, colors=lambda n: 0.8 * normal_colors(n))
    return draw


for _mode in ("AMBIENT", "DIFFUSE", "AMBIENT_AND_DIFFUSE", "SPECULAR", "EMISSION"):
    scene(88, 88, name=f"colormaterial_{_mode.lower()}")(_color_material(_mode))


@scene(width=88, height=88)
def colormaterial_default(gl):
    """COLOR_MATERIAL enabled without glColorMaterial; glColor set once, before enabling."""
    gl.glColor3f(0.9, 0.3, 0.1)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    lit_view(gl, 88, 88)
    gl.glEnable(gl.GL_LIGHT0)
    draw_sphere(gl, **SPHERE)


@scene(width=88, height=88)
def colormaterial_translucent(gl):
    """The vertex alpha becomes the diffuse alpha, hence the fragment alpha."""
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE)
    _lit_sphere(gl, colors=lambda n: np.concatenate(
        [normal_colors(n) * (1.0, 0.9, 0.2), 0.2 + 0.6 * normal_colors(n)[..., :1]], axis=-1))


# ------------------------------------------------------------------ glMaterial per vertex
@scene(width=96, height=64)
def material_in_begin_end(gl):
    """glMaterialfv between glBegin and glEnd, per vertex, smooth (top) and flat (bottom)."""
    lit_view(gl, 96, 64, distance=4.0)
    light(gl, 0, position=(0.0, 0.0, 1.0, 0.0))
    for row, shade in ((0.55, gl.GL_SMOOTH), (-0.55, gl.GL_FLAT)):
        gl.glShadeModel(shade)
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        gl.glNormal3f(0.0, 0.0, 1.0)
        for i in range(8):
            x = -1.9 + 3.8 * (i // 2) / 3.0
            y = row + (0.4 if i % 2 else -0.4)
            c = ((i * 0.37) % 1.0, (i * 0.61) % 1.0, (i * 0.23 + 0.3) % 1.0, 1.0)
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, list(c))
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_EMISSION, [0.1 * (i % 3), 0.0, 0.0, 1.0])
            gl.glVertex3f(x, y, 0.0)
        gl.glEnd()


# ------------------------------------------------------------------ normals and scaling
def _scaled_sphere(normalize, rescale, scale, normal_length=1.0):
    def draw(gl):
        lit_view(gl, 88, 88, global_ambient=(0.1, 0.1, 0.1, 1.0))
        light(gl, 0, position=(0.6, 0.8, 1.0, 0.0), specular=(1.0, 1.0, 1.0, 1.0))
        material(gl, diffuse=(0.3, 0.7, 0.9, 1.0), specular=(0.8, 0.8, 0.8, 1.0),
                 shininess=25.0)
        for cap, on in ((gl.GL_NORMALIZE, normalize), (gl.GL_RESCALE_NORMAL, rescale)):
            (gl.glEnable if on else gl.glDisable)(cap)
        gl.glScalef(*scale)
        p, n = sphere_rings(1.0, 28, 18)
        draw_rings(gl, p, n * normal_length)
    return draw


scene(88, 88, name="normals_normalize_nonuniform_scale")(
    _scaled_sphere(True, False, (1.6, 0.9, 1.2)))
scene(88, 88, name="normals_rescale_uniform_scale")(
    _scaled_sphere(False, True, (1.5, 1.5, 1.5)))
scene(88, 88, name="normals_rescale_uniform_shrink")(
    _scaled_sphere(False, True, (0.8, 0.8, 0.8)))
scene(88, 88, name="normals_normalize_and_rescale")(
    _scaled_sphere(True, True, (1.6, 0.9, 1.2), normal_length=0.5))
scene(88, 88, name="normals_scaled_neither")(
    _scaled_sphere(False, False, (1.4, 1.4, 1.4)))
scene(88, 88, name="normals_non_unit_neither")(
    _scaled_sphere(False, False, (1.4, 1.4, 1.4), normal_length=0.6))


# ------------------------------------------------------------------ many small objects
_CUBE = (((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
         ((0, 0, -1), ((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1))),
         ((0, 1, 0), ((-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1))),
         ((0, -1, 0), ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1))),
         ((1, 0, 0), ((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1))),
         ((-1, 0, 0), ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1))))


def _small_object(gl, i, s):
    """Object ``i`` of size ``s``: a cube in GL_QUADS, its faces as GL_TRIANGLES, a
    GL_TRIANGLE_STRIP band or a GL_POLYGON, by i % 4."""
    kind = i % 4
    if kind == 0:
        gl.glBegin(gl.GL_QUADS)
        for n, vs in _CUBE:
            gl.glNormal3f(*n)
            for v in vs:
                gl.glVertex3f(s * v[0], s * v[1], s * v[2])
        gl.glEnd()
    elif kind == 1:
        gl.glBegin(gl.GL_TRIANGLES)
        for n, vs in _CUBE[:4]:
            gl.glNormal3f(*n)
            for j in (0, 1, 2, 0, 2, 3):
                gl.glVertex3f(s * vs[j][0], s * vs[j][1], s * vs[j][2])
        gl.glEnd()
    elif kind == 2:
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for k in range(9):
            a = 2 * np.pi * k / 8
            gl.glNormal3f(float(np.cos(a)), float(np.sin(a)), 0.0)
            gl.glVertex3f(float(s * np.cos(a)), float(s * np.sin(a)), -s)
            gl.glVertex3f(float(s * np.cos(a)), float(s * np.sin(a)), s)
        gl.glEnd()
    else:
        gl.glBegin(gl.GL_POLYGON)
        gl.glNormal3f(0.0, 0.0, 1.0)
        for k in range(6):
            a = 2 * np.pi * k / 6 + 0.3
            gl.glVertex3f(float(s * np.cos(a)), float(s * np.sin(a)), 0.0)
        gl.glEnd()


@scene(width=96, height=96)
def objects_own_matrix_and_material(gl):
    """30 small objects, each after a glMaterial and inside glPushMatrix/glPopMatrix with
    its own translation and rotation (the benchmark's many_objects pattern): some with a
    non-uniform scale (eye-space lighting then) or zero specular (other light kinds), so
    that four vertex kernels take turns (few, for the suite's compile time), a glMaterial
    inside Begin/End, a point light with attenuation and a spot light, objects cut by the
    view volume, then, under the directional light alone (object-space lighting while the
    modelview is length preserving), a row of cubes with the modelview moved on in place
    between them and a non-uniform scale from the third on (eye space from there)."""
    lit_view(gl, 96, 96, distance=6.0)
    gl.glEnable(gl.GL_RESCALE_NORMAL)     # (it scales the normals of the scaled objects only)
    light(gl, 0, position=(0.5, 1.0, 1.5, 0.0), specular=(1.0, 1.0, 1.0, 1.0))
    light(gl, 1, position=(-1.0, 0.5, 2.0, 1.0), diffuse=(0.6, 0.5, 0.3, 1.0), specular=(0.5, 0.5, 0.5, 1.0),
          linear_attenuation=0.3)
    light(gl, 2, position=(0.0, 0.0, 3.0, 1.0), spot_direction=(0.0, 0.0, -1.0), spot_cutoff=25.0,
          spot_exponent=4.0, diffuse=(0.3, 0.3, 0.6, 1.0))
    for i in range(30):
        h = i / 30.0 * 2 * np.pi
        rgb = [0.5 + 0.45 * float(np.cos(h + k * 2.1)) for k in range(3)]
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, rgb + [1.0])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.0] * 3 + [1.0] if i % 5 == 3 else [0.6] * 3 + [1.0])
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 8.0 + 3 * i)
        gl.glPushMatrix()
        gl.glTranslatef(-2.2 + 4.4 * (i % 6) / 5.0, -2.0 + 4.0 * (i // 6) / 4.0, 0.3 * (i % 3))
        gl.glRotatef(11.0 * i, 1.0, 1.0, 0.2)
        if i % 6 == 4:
            gl.glScalef(1.4, 0.7, 1.0)
        if i == 13:
            gl.glBegin(gl.GL_TRIANGLES)      # a per-vertex material inside one object
            gl.glNormal3f(0.0, 0.0, 1.0)
            for k, (x, y) in enumerate(((-0.4, -0.4), (0.4, -0.4), (0.0, 0.4))):
                gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.3 * k, 1.0 - 0.3 * k, 0.5, 1.0])
                gl.glVertex3f(x, y, 0.0)
            gl.glEnd()
        else:
            _small_object(gl, i, 0.42 if i % 6 in (0, 5) else 0.3)
        gl.glPopMatrix()
    # lecture style: the modelview moved on in place between objects, no push/pop
    gl.glDisable(gl.GL_LIGHT1)
    gl.glDisable(gl.GL_LIGHT2)
    gl.glTranslatef(-1.9, 2.35, 0.5)
    for i in range(4):
        if i == 2:
            gl.glScalef(1.0, 1.5, 0.6)
        _small_object(gl, 4 * i, 0.2)
        gl.glTranslatef(0.9, 0.0, 0.0)
        gl.glRotatef(30.0, 0.0, 1.0, 0.0)


@scene(width=80, height=80)
def objects_own_matrix_unlit_colors(gl):
    """Unlit objects, each under its own matrix: ten fans with a colour per vertex, then
    ten objects in one colour set before them (which the fragment stage takes as a
    constant; a glColor outside Begin/End after buffered vertices draws them, as Mesa's
    vertex format upgrade does), flat shading for the last five."""
    clear(gl)
    perspective(gl)
    gl.glTranslatef(0.0, 0.0, -6.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    for i in range(20):
        if i == 10:
            gl.glColor3f(0.9, 0.6, 0.2)
        if i == 15:
            gl.glShadeModel(gl.GL_FLAT)
        gl.glPushMatrix()
        gl.glTranslatef(-1.8 + 3.6 * (i % 5) / 4.0, -1.6 + 3.2 * (i // 5) / 3.0, 0.0)
        gl.glRotatef(17.0 * i, 0.3, 1.0, 0.5)
        if i >= 10:
            _small_object(gl, i, 0.4)
        else:
            gl.glBegin(gl.GL_TRIANGLE_FAN)
            for k in range(7):
                a = 2 * np.pi * k / 7
                gl.glColor3f(0.5 + 0.5 * float(np.cos(a)), 0.5 + 0.5 * float(np.sin(a)), 0.1 * (k % 3))
                gl.glVertex3f(0.45 * float(np.cos(a)), 0.45 * float(np.sin(a)), 0.1 * k)
            gl.glEnd()
        gl.glPopMatrix()
