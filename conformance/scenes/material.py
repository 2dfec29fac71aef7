"""Materials: colour material modes, glMaterial inside Begin/End, normal scaling."""
import numpy as np

from conformance.scenes import scene
from conformance.scenes._common import BLACK, light, lit_view, material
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
