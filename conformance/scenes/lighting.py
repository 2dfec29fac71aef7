"""Fixed-function lighting: each parameter alone, then in combination, then lecture-like.

Lights are set with the camera translation current unless a scene says otherwise, so a
positional light's coordinates are world coordinates 5 units in front of the eye.
"""
from conformance.scenes import scene
from conformance.scenes._common import BLACK, light, lit_view, material
from conformance.scenes._geometry import cylinder_rings, draw_grid, draw_rings, draw_sphere

ZERO_AMBIENT = (0.0, 0.0, 0.0, 1.0)


# ------------------------------------------------------------------ one parameter alone
@scene(width=96, height=96)
def lighting_default_light0(gl):
    """The lecture classic: LIGHTING + LIGHT0, every parameter left at its default."""
    lit_view(gl, 96, 96)
    gl.glEnable(gl.GL_LIGHT0)
    draw_sphere(gl, 1.4, 32, 20)


# One lit sphere, one parameter at a time: name -> (size, light model, material, LIGHT0).
# The global ambient is black unless the light model sets it.
ONE_SPHERE = {
    "lighting_diffuse_directional": (
        96, {}, dict(ambient=BLACK, diffuse=(0.2, 0.6, 1.0, 1.0)),
        dict(position=(1.0, 1.0, 1.0, 0.0), diffuse=(1.0, 0.8, 0.6, 1.0), specular=BLACK)),
    "lighting_ambient": (
        80, {}, dict(ambient=(1.0, 0.7, 0.4, 1.0), diffuse=BLACK),
        dict(ambient=(0.3, 0.5, 0.7, 1.0), diffuse=BLACK, specular=BLACK)),
    "lighting_emission": (
        80, {}, dict(emission=(0.3, 0.1, 0.0, 1.0), ambient=BLACK, diffuse=(0.3, 0.3, 0.8, 1.0)),
        dict(position=(-1.0, 0.5, 1.0, 0.0))),
    # shininess 0: the specular term is 1 wherever N.L > 0 (N.H = 0 is the edge case)
    "lighting_specular_shininess_zero": (
        80, {}, dict(ambient=BLACK, diffuse=(0.1, 0.1, 0.3, 1.0), specular=(0.5, 0.4, 0.2, 1.0),
                     shininess=0.0),
        dict(position=(-0.5, 0.3, 1.0, 0.0), diffuse=(1.0, 1.0, 1.0, 1.0))),
    "lighting_positional": (
        96, {}, dict(diffuse=(0.9, 0.9, 0.5, 1.0), specular=(0.5, 0.5, 0.5, 1.0), shininess=20.0),
        dict(position=(0.8, 1.2, 2.0, 1.0))),
    "lighting_local_viewer": (
        96, {"LOCAL_VIEWER": "TRUE"},
        dict(diffuse=(0.4, 0.2, 0.2, 1.0), specular=(1.0, 1.0, 1.0, 1.0), shininess=30.0),
        dict(position=(1.0, 1.0, 2.0, 0.0))),
    # a saturating diffuse plus specular: separate specular is added after clamping
    "lighting_separate_specular": (
        96, {"COLOR_CONTROL": "SEPARATE_SPECULAR_COLOR"},
        dict(diffuse=(1.0, 0.5, 0.2, 1.0), specular=(0.3, 0.6, 1.0, 1.0), shininess=12.0),
        dict(position=(0.5, 0.8, 1.0, 0.0), diffuse=(1.3, 1.3, 1.3, 1.0))),
}


def _one_sphere(size, model, mat, light0):
    def draw(gl):
        for pname, value in model.items():
            gl.glLightModeli(getattr(gl, "GL_LIGHT_MODEL_" + pname), getattr(gl, "GL_" + value))
        lit_view(gl, size, size, global_ambient=ZERO_AMBIENT)
        light(gl, 0, **light0)
        material(gl, **mat)
        draw_sphere(gl, 1.4, 32, 20)
    return draw


for _name, _args in ONE_SPHERE.items():
    scene(_args[0], _args[0], name=_name)(_one_sphere(*_args))


@scene(width=80, height=80)
def lighting_global_ambient(gl):
    """No light enabled: the scene colour is emission + global ambient x material ambient."""
    lit_view(gl, 80, 80, global_ambient=(0.4, 0.25, 0.6, 1.0))
    material(gl, ambient=(0.5, 1.0, 0.8, 1.0), diffuse=(1.0, 1.0, 1.0, 1.0))
    draw_sphere(gl, 1.4, 24, 16)


@scene(width=160, height=64)
def lighting_specular_shininess(gl):
    """Five spheres, shininess 0, 1, 8, 40, 128 (0 exposes the pow(0, 0) convention)."""
    lit_view(gl, 160, 64, distance=6.0, fovy=30.0, global_ambient=ZERO_AMBIENT)
    light(gl, 0, position=(0.3, 0.6, 1.0, 0.0), specular=(1.0, 1.0, 1.0, 1.0))
    for i, shininess in enumerate((0.0, 1.0, 8.0, 40.0, 128.0)):
        gl.glPushMatrix()
        gl.glTranslatef(-3.2 + 1.6 * i, 0.0, 0.0)
        material(gl, diffuse=(0.3, 0.1, 0.1, 1.0), specular=(0.9, 0.9, 0.9, 1.0),
                 shininess=shininess)
        draw_sphere(gl, 0.7, 24, 16)
        gl.glPopMatrix()


def _attenuation_scene(pname, value):
    def draw(gl):
        lit_view(gl, 96, 96, distance=4.0, global_ambient=ZERO_AMBIENT)
        gl.glRotatef(-50.0, 1.0, 0.0, 0.0)
        params = {"constant_attenuation": 1.0, pname: value}
        light(gl, 0, position=(0.3, -0.2, 0.6, 1.0), ambient=(0.2, 0.2, 0.2, 1.0), **params)
        material(gl, diffuse=(0.9, 0.9, 0.9, 1.0), ambient=(1.0, 1.0, 1.0, 1.0))
        draw_grid(gl, 3.0, 24)
    return draw


for _pname, _value in (("constant_attenuation", 2.5), ("linear_attenuation", 1.5),
                       ("quadratic_attenuation", 3.0)):
    scene(96, 96, name=f"lighting_{_pname}")(_attenuation_scene(_pname, _value))


def _spot_scene(cutoff, exponent, w):
    def draw(gl):
        lit_view(gl, 96, 96, distance=4.0, global_ambient=ZERO_AMBIENT)
        gl.glRotatef(-40.0, 1.0, 0.0, 0.0)
        light(gl, 0, position=(0.0, 0.0, 1.2, w), spot_direction=(0.3, 0.2, -1.0),
              spot_cutoff=cutoff, spot_exponent=exponent, ambient=(0.2, 0.0, 0.2, 1.0))
        material(gl, diffuse=(0.8, 0.9, 0.6, 1.0), ambient=(1.0, 1.0, 1.0, 1.0))
        draw_grid(gl, 3.0, 32)
    return draw


scene(96, 96, name="lighting_spot_cutoff")(_spot_scene(30.0, 0.0, 1.0))
scene(96, 96, name="lighting_spot_exponent")(_spot_scene(60.0, 24.0, 1.0))
# A directional light still gets the spot factor (piglit's infinite-spot-light).
scene(96, 96, name="lighting_spot_directional")(_spot_scene(70.0, 2.0, 0.0))


# ------------------------------------------------------------------ lights and their number
@scene(width=128, height=128)
def lighting_eight_lights(gl):
    """LIGHT0..7, each its own colour and kind (directional, positional, spot)."""
    lit_view(gl, 128, 128, global_ambient=(0.05, 0.05, 0.05, 1.0))
    colors = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1),
              (0.5, 0.5, 0.5), (1, 0.5, 0)]
    for i, (r, g, b) in enumerate(colors):
        x, y = (-1.5, 0.0, 1.5)[i % 3], (1.5, -1.5, 0.0)[i % 3] * (1 if i < 4 else -1)
        params = dict(diffuse=(r * 0.6, g * 0.6, b * 0.6, 1.0),
                      specular=(r * 0.5, g * 0.5, b * 0.5, 1.0),
                      position=(x, y, 1.5, float(i % 2)))
        if i >= 6:
            params.update(spot_direction=(-x, -y, -1.5), spot_cutoff=25.0 + 5 * i)
        light(gl, i, **params)
    material(gl, diffuse=(0.9, 0.9, 0.9, 1.0), specular=(0.6, 0.6, 0.6, 1.0), shininess=16.0)
    draw_sphere(gl, 1.5, 36, 24)


@scene(width=128, height=96)
def lighting_light_after_rotation(gl):
    """Lecture-like: camera rotation, then a positional light, then objects pushed/popped."""
    lit_view(gl, 128, 96, distance=7.0)
    gl.glRotatef(25.0, 1.0, 0.0, 0.0)
    gl.glRotatef(-35.0, 0.0, 1.0, 0.0)
    gl.glPushMatrix()
    gl.glRotatef(130.0, 0.0, 1.0, 0.0)         # the light orbits the scene
    gl.glTranslatef(2.5, 1.0, 0.0)
    light(gl, 0, position=(0.0, 0.0, 0.0, 1.0), specular=(1.0, 1.0, 1.0, 1.0))
    gl.glPopMatrix()
    light(gl, 1, position=(0.0, 1.0, 0.0, 0.0), diffuse=(0.2, 0.2, 0.4, 1.0))
    for x, color in ((-1.6, (0.8, 0.2, 0.2, 1)), (0.0, (0.2, 0.8, 0.2, 1)),
                     (1.6, (0.2, 0.3, 0.9, 1))):
        gl.glPushMatrix()
        gl.glTranslatef(x, 0.0, 0.0)
        material(gl, diffuse=color, specular=(0.7, 0.7, 0.7, 1.0), shininess=40.0)
        draw_sphere(gl, 0.7, 24, 16)
        gl.glPopMatrix()


# Red Book "teapots"-style materials: ambient, diffuse, specular, shininess (x128).
MATERIALS = (
    ((0.0215, 0.1745, 0.0215), (0.07568, 0.61424, 0.07568), (0.633, 0.727811, 0.633), 0.6),
    ((0.1745, 0.01175, 0.01175), (0.61424, 0.04136, 0.04136), (0.727811, 0.626959, 0.626959),
     0.6),
    ((0.329412, 0.223529, 0.027451), (0.780392, 0.568627, 0.113725),
     (0.992157, 0.941176, 0.807843), 0.21794872),
    ((0.25, 0.25, 0.25), (0.4, 0.4, 0.4), (0.774597, 0.774597, 0.774597), 0.6),
    ((0.0, 0.0, 0.0), (0.5, 0.0, 0.0), (0.7, 0.6, 0.6), 0.25),
    ((0.0, 0.1, 0.06), (0.0, 0.50980392, 0.50980392), (0.50196078, 0.50196078, 0.50196078),
     0.25),
    ((0.05, 0.05, 0.0), (0.5, 0.5, 0.4), (0.7, 0.7, 0.04), 0.078125),
    ((0.19125, 0.0735, 0.0225), (0.7038, 0.27048, 0.0828), (0.256777, 0.137622, 0.086014),
     0.1),
    ((0.1, 0.18725, 0.1745), (0.396, 0.74151, 0.69102), (0.297254, 0.30829, 0.306678), 0.1),
    ((0.2125, 0.1275, 0.054), (0.714, 0.4284, 0.18144), (0.393548, 0.271906, 0.166721), 0.2),
    ((0.0, 0.0, 0.0), (0.01, 0.01, 0.01), (0.5, 0.5, 0.5), 0.25),
    ((0.02, 0.02, 0.02), (0.1, 0.35, 0.1), (0.45, 0.55, 0.45), 0.25),
)


@scene(width=128, height=96)
def lighting_material_grid(gl):
    """A 4 x 3 grid of spheres in classic materials under one positional white light."""
    lit_view(gl, 128, 96, distance=9.0, global_ambient=(0.2, 0.2, 0.2, 1.0))
    light(gl, 0, position=(0.0, 3.0, 3.0, 1.0), ambient=(0.1, 0.1, 0.1, 1.0))
    for k, (amb, dif, spec, shine) in enumerate(MATERIALS):
        gl.glPushMatrix()
        gl.glTranslatef(-3.0 + 2.0 * (k % 4), 2.0 - 2.0 * (k // 4), 0.0)
        material(gl, gl.GL_FRONT, ambient=amb + (1.0,), diffuse=dif + (1.0,),
                 specular=spec + (1.0,))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, shine * 128.0)
        draw_sphere(gl, 0.8, 20, 14)
        gl.glPopMatrix()


# ------------------------------------------------------------------ two-sided lighting
def _two_sided(two_side):
    def draw(gl):
        lit_view(gl, 112, 96, distance=6.0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE if two_side else gl.GL_FALSE)
        light(gl, 0, position=(1.5, 1.0, 6.0, 1.0), specular=(1.0, 1.0, 1.0, 1.0))
        material(gl, gl.GL_FRONT, diffuse=(0.1, 0.8, 0.2, 1.0), specular=(0.5, 0.5, 0.5, 1.0),
                 shininess=20.0)
        material(gl, gl.GL_BACK, diffuse=(0.2, 0.3, 0.9, 1.0), ambient=(0.3, 0.1, 0.1, 1.0),
                 specular=(0.9, 0.9, 0.2, 1.0), shininess=5.0)
        gl.glRotatef(30.0, 1.0, 0.0, 0.0)
        gl.glRotatef(-20.0, 0.0, 1.0, 0.0)
        p, n = cylinder_rings(1.3, 2.2, 28, 3, arc=3.6)     # an open shell: inside = back
        draw_rings(gl, p, n)
    return draw


scene(112, 96, name="lighting_two_sided")(_two_sided(True))
scene(112, 96, name="lighting_two_sided_off")(_two_sided(False))


# ------------------------------------------------------------------ everything at once
@scene(width=128, height=128)
def lighting_combined(gl):
    """Spot + attenuation + local viewer + separate specular + emission + global ambient."""
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    lit_view(gl, 128, 128, distance=5.0, global_ambient=(0.15, 0.1, 0.05, 1.0))
    light(gl, 0, position=(1.0, 1.5, 2.5, 1.0), spot_direction=(-0.4, -0.6, -1.0),
          spot_cutoff=35.0, spot_exponent=6.0, constant_attenuation=0.5,
          linear_attenuation=0.2, quadratic_attenuation=0.05, specular=(1.0, 0.9, 0.8, 1.0))
    light(gl, 1, position=(-1.0, -0.5, 0.5, 0.0), diffuse=(0.2, 0.2, 0.5, 1.0),
          specular=(0.3, 0.3, 0.6, 1.0))
    material(gl, emission=(0.05, 0.0, 0.1, 1.0), ambient=(0.4, 0.4, 0.4, 1.0),
             diffuse=(0.8, 0.6, 0.3, 0.9), specular=(0.8, 0.8, 0.8, 1.0), shininess=25.0)
    draw_sphere(gl, 1.5, 40, 28)
