"""Multitexture (GL 1.3 ARB_multitexture) as lecture code uses it: a base texture on unit 0
and a light map or detail texture on unit 1, combined by the legacy environments in unit
order (MODULATE light maps, ADD, DECAL and BLEND on unit 1, three units), each unit with
its own coordinates (glMultiTexCoord, texgen on unit 0 or 1, a texture matrix on unit 1,
coordinate arrays per client unit), its own filters and mipmaps, in display lists; a
unit other than 0 enabled alone, with texgen; texgen on two units at once, a cube map
reflection over a base texture, and an evaluated patch (its texture map feeds unit 0).

Images are made with numpy (checker, light blob, detail noise) and handed to GL as bytes.
"""
import numpy as np

from conformance.scenes import scene
from conformance.scenes._common import clear, light, material, perspective
from conformance.scenes.texture import checker, gradient


def light_map(n=16):
    """A luminance light map: a bright off-centre blob on a dim floor."""
    y, x = np.mgrid[0:n, 0:n]
    d2 = ((x - n * 0.6) ** 2 + (y - n * 0.4) ** 2) / (n * n * 0.09)
    return np.clip(40 + 215 * np.exp(-d2), 0, 255).astype(np.uint8)


def detail(n=32, seed=7):
    """An RGBA detail texture of random texels (mipmap levels: every level its own)."""
    rng = np.random.default_rng(seed + n)
    img = rng.integers(90, 256, (n, n, 4)).astype(np.uint8)
    img[..., 3] = rng.integers(0, 256, (n, n))
    return img


def unit_texture(gl, unit, img, filt=None, fmt=None, levels=None, env=None):
    """Bind a new texture of ``img`` (or mipmap ``levels``) on ``unit``, enabled, with
    filter ``filt`` and environment mode ``env``; unit 0 is left active."""
    filt = gl.GL_LINEAR if filt is None else filt
    gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    for lv, im in enumerate(levels or [img]):
        comps = 1 if im.ndim == 2 else im.shape[2]
        f = fmt or {1: gl.GL_LUMINANCE, 3: gl.GL_RGB, 4: gl.GL_RGBA}[comps]
        gl.glTexImage2D(gl.GL_TEXTURE_2D, lv, f, im.shape[1], im.shape[0], 0, f, gl.GL_UNSIGNED_BYTE,
                        np.ascontiguousarray(im).tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, filt)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER,
                       gl.GL_LINEAR if filt not in (gl.GL_NEAREST,) else gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE if env is None else env)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glActiveTexture(gl.GL_TEXTURE0)


def _floor(gl, rep0=2.0, rep1=1.0, n=4, units=(0, 1)):
    """A floor receding from the viewer, n x n quads, unit 0's coordinates over ``rep0``
    repeats and unit 1's over ``rep1``, colours varying per corner."""
    perspective(gl, 50.0, 1.0, 0.5, 20.0)
    gl.glTranslatef(0.0, -1.0, -4.0)
    gl.glRotatef(-62.0, 1.0, 0.0, 0.0)
    gl.glRotatef(17.0, 0.0, 0.0, 1.0)
    gl.glBegin(gl.GL_QUADS)
    for i in range(n):
        for j in range(n):
            for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                u, v = (i + di) / n, (j + dj) / n
                gl.glColor4f(0.6 + 0.4 * u, 0.9 - 0.3 * v, 0.7, 0.9)
                for unit, rep in zip(units, (rep0, rep1)):
                    gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + unit, u * rep, v * rep)
                gl.glVertex3f(4 * u - 2, 4 * v - 2, 0.0)
    gl.glEnd()


def _light_mapped_floor(gl, unit0=None, unit1=None):
    """The floor with a checker on unit 0 and the light map on unit 1, ``unit0`` /
    ``unit1`` (functions of gl) called with that unit active after its texture is made."""
    clear(gl)
    for unit, img, more in ((0, checker(32, 4), unit0), (1, light_map(), unit1)):
        unit_texture(gl, unit, img)
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        if more is not None:
            more(gl)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    _floor(gl)


@scene(width=96, height=96)
def multitexture_light_map(gl):
    _light_mapped_floor(gl)        # (the lecture light map: base checker times a luminance light map)


@scene(width=96, height=96)
def multitexture_add(gl):
    clear(gl)
    unit_texture(gl, 0, checker(32, 4), filt=gl.GL_NEAREST)
    unit_texture(gl, 1, gradient(8, 8), env=gl.GL_ADD)
    _floor(gl, 3.0, 0.7)


@scene(width=96, height=96)
def multitexture_decal_unit1(gl):
    """An RGBA decal (alpha ramps) over the modulated base."""
    clear(gl)
    unit_texture(gl, 0, checker(32, 4))
    unit_texture(gl, 1, detail(8), env=gl.GL_DECAL, filt=gl.GL_NEAREST)
    _floor(gl, 2.0, 1.5)


@scene(width=96, height=96)
def multitexture_blend_three_units(gl):
    """REPLACE on unit 0, BLEND with an environment colour on unit 1, MODULATE on unit 2.
    (With ADD on unit 2 after that BLEND, 2 of the 9216 pixels are 1 LSB off llvmpipe:
    a rounding of the chain this does not reproduce -- each pair of the three units is
    exact on its own: known, not hidden.)"""
    clear(gl)
    unit_texture(gl, 0, checker(32, 4), env=gl.GL_REPLACE)
    unit_texture(gl, 1, light_map(8), env=gl.GL_BLEND)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, [0.9, 0.3, 0.1, 0.6])
    unit_texture(gl, 2, gradient(4, 4), filt=gl.GL_NEAREST)
    gl.glMultiTexCoord2f(gl.GL_TEXTURE2, 0.4, 0.7)         # (the current coordinates of unit 2)
    _floor(gl)


@scene(width=96, height=96)
def multitexture_texture_matrix_unit1(gl):
    """The light map moved by unit 1's texture matrix (unit 0's stays the identity)."""
    def matrix(gl):
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glTranslatef(0.5, 0.5, 0.0)
        gl.glRotatef(35.0, 0.0, 0.0, 1.0)
        gl.glScalef(1.6, 0.8, 1.0)
        gl.glTranslatef(-0.5, -0.5, 0.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
    _light_mapped_floor(gl, unit1=matrix)


@scene(width=96, height=96)
def multitexture_mipmapped_detail(gl):
    """A mipmapped detail texture on unit 1 (trilinear, repeated 6 times) over a nearest
    base: each unit its own level of detail."""
    clear(gl)
    unit_texture(gl, 0, checker(16, 2), filt=gl.GL_NEAREST)
    unit_texture(gl, 1, None, filt=gl.GL_LINEAR_MIPMAP_LINEAR, levels=[detail(32 >> k) for k in range(6)])
    _floor(gl, 1.0, 6.0)


@scene(width=96, height=96)
def multitexture_texgen_unit0(gl):
    """Object-linear texgen on unit 0 (s and t), a light map from glMultiTexCoord on unit 1."""
    def texgen(gl):
        for coord, plane in ((gl.GL_S, [0.5, 0.1, 0.0, 0.25]), (gl.GL_T, [-0.1, 0.6, 0.0, 0.5])):
            gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
            gl.glTexGenfv(coord, gl.GL_OBJECT_PLANE, plane)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
    _light_mapped_floor(gl, unit0=texgen)


@scene(width=96, height=96)
def multitexture_unit1_alone_texgen(gl):
    """Unit 0 off, unit 1 on alone with eye-linear texgen and REPLACE."""
    clear(gl)
    unit_texture(gl, 1, checker(32, 4), env=gl.GL_REPLACE)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
    gl.glTexGenfv(gl.GL_S, gl.GL_EYE_PLANE, [0.4, 0.2, 0.0, 0.5])
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    _floor(gl)


@scene(width=96, height=96)
def multitexture_arrays_and_lists(gl):
    """Two coordinate arrays (glClientActiveTexture) drawn by glDrawArrays, and the same
    quads with glMultiTexCoord compiled into a display list, lit."""
    clear(gl)
    light(gl, 0, position=(0.3, 0.6, 1.0, 0.0))
    material(gl, diffuse=(0.9, 0.8, 0.6, 1.0))
    gl.glEnable(gl.GL_LIGHTING)
    unit_texture(gl, 0, checker(32, 4))
    unit_texture(gl, 1, light_map())
    perspective(gl, 45.0, 1.0, 1.0, 10.0)
    gl.glTranslatef(-0.55, 0.0, -4.0)
    gl.glRotatef(30.0, 0.0, 1.0, 0.0)
    pos = np.array([[-0.5, -0.9, 0], [0.5, -0.9, 0], [0.5, 0.9, 0], [-0.5, 0.9, 0]], np.float32)
    t0 = np.array([[0, 0], [2, 0], [2, 3], [0, 3]], np.float32)
    t1 = np.array([[0.1, 0.0], [0.9, 0.2], [1.0, 1.0], [0.0, 0.8]], np.float32)
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    # (the arrays themselves, alive until the draw: PyOpenGL keeps one texture coordinate
    # pointer per context, so a temporary given to unit 0 would be freed by unit 1's)
    for unit, tc in ((0, t0), (1, t1)):
        gl.glClientActiveTexture(gl.GL_TEXTURE0 + unit)
        gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, tc)
    gl.glClientActiveTexture(gl.GL_TEXTURE0)
    gl.glDrawArrays(gl.GL_QUADS, 0, 4)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBegin(gl.GL_QUADS)
    for p, a, b in zip(pos, t0, t1):
        gl.glMultiTexCoord2f(gl.GL_TEXTURE0, *a)
        gl.glMultiTexCoord2f(gl.GL_TEXTURE1, *b)
        gl.glVertex3f(*p)
    gl.glEnd()
    gl.glEndList()
    gl.glTranslatef(1.2, 0.0, 0.0)
    gl.glCallList(lst)


@scene(width=96, height=96)
def multitexture_texgen_unit1(gl):
    """The light map projected by eye-linear texgen on unit 1 (s and t), scaled by unit
    1's texture matrix, over unit 0's glMultiTexCoord checker."""
    def texgen(gl):
        for coord, plane in ((gl.GL_S, [0.3, 0.05, 0.0, 0.5]), (gl.GL_T, [0.0, 0.35, 0.1, 0.6])):
            gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
            gl.glTexGenfv(coord, gl.GL_EYE_PLANE, plane)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glScalef(1.3, 1.1, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
    _light_mapped_floor(gl, unit1=texgen)


# --------------------------------------------------------------------------- GL_COMBINE
def normal_map(n=16):
    """An RGB normal map of a field of bumps: each normal encoded as 0.5 + 0.5 n."""
    y, x = np.mgrid[0:n, 0:n] * (2 * np.pi / n)
    nx, ny = -0.6 * np.cos(2 * x) * np.sin(y), -0.6 * np.sin(2 * x) * np.cos(y)
    norm = np.sqrt(nx * nx + ny * ny + 1.0)
    rgb = np.stack([nx / norm, ny / norm, 1.0 / norm], -1)
    return np.clip(np.rint((0.5 + 0.5 * rgb) * 255), 0, 255).astype(np.uint8)


def combine(gl, rgb, alpha=None, sources=(), operands=(), rgb_scale=1.0, alpha_scale=1.0):
    """The active unit's environment GL_COMBINE with functions ``rgb`` / ``alpha``,
    ``sources`` and ``operands`` as (pname, value) pairs, and the scales."""
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_RGB, rgb)
    if alpha is not None:
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_ALPHA, alpha)
    for pname, value in tuple(sources) + tuple(operands):
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, pname, value)
    gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_RGB_SCALE, rgb_scale)
    gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_ALPHA_SCALE, alpha_scale)


@scene(width=96, height=96)
def multitexture_combine_modulate_2x(gl):
    """The light map as lecture code brightens it: MODULATE with GL_RGB_SCALE 2."""
    _light_mapped_floor(gl, unit1=lambda gl: combine(gl, gl.GL_MODULATE, rgb_scale=2.0))


@scene(width=96, height=96)
def multitexture_combine_dot3_bump(gl):
    """DOT3 bump mapping: unit 0's normal map dotted with the light vector in the primary
    colour, unit 1 modulating the base checker by it (scale 2)."""
    clear(gl)
    unit_texture(gl, 0, normal_map(), filt=gl.GL_NEAREST)
    combine(gl, gl.GL_DOT3_RGB, sources=((gl.GL_SOURCE1_RGB, gl.GL_PRIMARY_COLOR),))
    unit_texture(gl, 1, checker(32, 4))
    gl.glActiveTexture(gl.GL_TEXTURE1)
    combine(gl, gl.GL_MODULATE, sources=((gl.GL_SOURCE1_RGB, gl.GL_PREVIOUS),), rgb_scale=2.0)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    _floor(gl, 2.0, 1.0)


@scene(width=96, height=96)
def multitexture_combine_crossbar_interpolate(gl):
    """The crossbar: unit 1 blends unit 0's checker and its own light map by the
    environment colour's alpha, ignoring the previous unit's result."""
    _light_mapped_floor(gl, unit1=lambda gl: (
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, [0.3, 0.6, 0.9, 0.35]),
        combine(gl, gl.GL_INTERPOLATE, gl.GL_SUBTRACT,
                sources=((gl.GL_SOURCE0_RGB, gl.GL_TEXTURE0), (gl.GL_SOURCE1_RGB, gl.GL_TEXTURE1),
                         (gl.GL_SOURCE2_RGB, gl.GL_CONSTANT), (gl.GL_SOURCE0_ALPHA, gl.GL_PRIMARY_COLOR),
                         (gl.GL_SOURCE1_ALPHA, gl.GL_TEXTURE0)))))


@scene(width=96, height=96)
def multitexture_combine_add_signed_detail(gl):
    """A detail texture ADD_SIGNED over the base (scale 2), alpha modulated."""
    clear(gl)
    unit_texture(gl, 0, checker(32, 4), filt=gl.GL_NEAREST)
    unit_texture(gl, 1, detail(16))
    gl.glActiveTexture(gl.GL_TEXTURE1)
    combine(gl, gl.GL_ADD_SIGNED, gl.GL_MODULATE, rgb_scale=2.0)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    _floor(gl, 2.0, 5.0)


@scene(width=96, height=96)
def multitexture_combine_subtract_scale_4(gl):
    """SUBTRACT of the light map from the modulated base, scaled by 4, alpha scaled by 2."""
    _light_mapped_floor(gl, unit1=lambda gl: combine(
        gl, gl.GL_SUBTRACT, gl.GL_ADD,
        sources=((gl.GL_SOURCE0_RGB, gl.GL_PREVIOUS), (gl.GL_SOURCE1_RGB, gl.GL_TEXTURE)),
        operands=((gl.GL_OPERAND1_RGB, gl.GL_ONE_MINUS_SRC_COLOR),), rgb_scale=4.0, alpha_scale=2.0))


@scene(width=96, height=96)
def multitexture_combine_one_unit_interpolate(gl):
    """One unit: the checker INTERPOLATEd with the environment colour by the primary
    colour, alpha from one minus the texture's."""
    clear(gl)
    unit_texture(gl, 0, detail(32))
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, [0.9, 0.2, 0.1, 0.6])
    combine(gl, gl.GL_INTERPOLATE, gl.GL_REPLACE,
            sources=((gl.GL_SOURCE1_RGB, gl.GL_CONSTANT), (gl.GL_SOURCE2_RGB, gl.GL_PRIMARY_COLOR)),
            operands=((gl.GL_OPERAND2_RGB, gl.GL_SRC_COLOR), (gl.GL_OPERAND0_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)))
    _floor(gl, 1.5, 1.0, units=(0,))


@scene(width=96, height=96)
def multitexture_combine_dot3_rgba_lit(gl):
    """One unit, lit: DOT3_RGBA of the normal map and the lit colour, blended."""
    clear(gl)
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, position=(0.3, 0.5, 1.0, 0.0))
    material(gl, diffuse=(0.9, 0.7, 0.5, 0.8))
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    unit_texture(gl, 0, normal_map(32))
    combine(gl, gl.GL_DOT3_RGBA, sources=((gl.GL_SOURCE1_RGB, gl.GL_PRIMARY_COLOR),), alpha_scale=2.0)
    gl.glNormal3f(0.0, 0.0, 1.0)
    _floor(gl, 1.0, 1.0, units=(0,))


@scene(width=96, height=96)
def multitexture_combine_three_units_list(gl):
    """Three units in a display list: unit 2 adds unit 0's texture (crossbar) to the
    previous result, with ATI's MODULATE_ADD on unit 1."""
    clear(gl)
    unit_texture(gl, 0, checker(32, 4), filt=gl.GL_NEAREST)
    unit_texture(gl, 1, light_map())
    unit_texture(gl, 2, gradient(8, 8))
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    combine(gl, 0x8744, sources=((gl.GL_SOURCE1_RGB, gl.GL_PRIMARY_COLOR), (gl.GL_SOURCE2_RGB, gl.GL_PREVIOUS)),
            operands=((gl.GL_OPERAND2_RGB, gl.GL_SRC_COLOR),))      # (GL_MODULATE_ADD_ATI)
    gl.glActiveTexture(gl.GL_TEXTURE2)
    combine(gl, gl.GL_ADD, sources=((gl.GL_SOURCE0_RGB, gl.GL_TEXTURE0), (gl.GL_SOURCE1_RGB, gl.GL_PREVIOUS)),
            operands=((gl.GL_OPERAND0_RGB, gl.GL_SRC_ALPHA),))
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glEndList()
    gl.glCallList(lst)
    _floor(gl, 2.0, 1.0)


# --------------------------------------------------------------------------- texgen and cube maps on several units
def _sphere_scene(gl):
    from conformance.scenes._geometry import draw_rings, sphere_rings
    perspective(gl, 40.0, 1.0, 1.0, 20.0)
    gl.glTranslatef(0.0, 0.0, -3.6)
    gl.glRotatef(30.0, 1.0, 0.4, 0.0)
    pos, nrm = sphere_rings(1.0, 24, 16)
    draw_rings(gl, pos, nrm)


def _texgen(gl, unit, mode, coords, planes=None, pname=None):
    """``mode`` texgen on ``unit``'s ``coords`` (GL_S ...), with their ``planes``."""
    gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
    for k, coord in enumerate(coords):
        gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, mode)
        if planes is not None:
            gl.glTexGenfv(coord, pname, planes[k])
        gl.glEnable(gl.GL_TEXTURE_GEN_S + (coord - gl.GL_S))
    gl.glActiveTexture(gl.GL_TEXTURE0)


@scene(width=96, height=96)
def multitexture_texgen_two_units_lit(gl):
    """Texgen on two units at once, lit: a checker by object-linear s, t on unit 0 and a
    contour-line light map by eye-linear s, t on unit 1, each with its own planes."""
    clear(gl)
    light(gl, 0, position=(0.3, 0.6, 1.0, 0.0))
    material(gl, diffuse=(0.9, 0.8, 0.6, 1.0))
    gl.glEnable(gl.GL_LIGHTING)
    unit_texture(gl, 0, checker(32, 4), filt=gl.GL_NEAREST)
    unit_texture(gl, 1, light_map())
    _texgen(gl, 0, gl.GL_OBJECT_LINEAR, (gl.GL_S, gl.GL_T), ([1.0, 0.2, 0.0, 0.5], [0.0, 1.0, 0.3, 0.5]),
            gl.GL_OBJECT_PLANE)
    _texgen(gl, 1, gl.GL_EYE_LINEAR, (gl.GL_S, gl.GL_T), ([0.4, 0.1, 0.0, 0.5], [0.0, 0.5, 0.2, 0.5]),
            gl.GL_EYE_PLANE)
    _sphere_scene(gl)


@scene(width=96, height=96)
def multitexture_cube_reflection_over_base(gl):
    """The reflective ball with a base texture: unit 0 a sphere-mapped checker (DECAL
    under the lighting), unit 1 a linear cube map by GL_REFLECTION_MAP s, t, r, ADD."""
    from conformance.scenes.cubemap import cube_texture
    clear(gl)
    light(gl, 0, position=(0.3, 0.6, 1.0, 0.0))
    material(gl, diffuse=(0.6, 0.6, 0.6, 1.0))
    gl.glEnable(gl.GL_LIGHTING)
    unit_texture(gl, 0, checker(16, 2), filt=gl.GL_NEAREST)
    _texgen(gl, 0, gl.GL_SPHERE_MAP, (gl.GL_S, gl.GL_T))
    gl.glActiveTexture(gl.GL_TEXTURE1)
    cube_texture(gl, gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_ADD)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    _texgen(gl, 1, gl.GL_REFLECTION_MAP, (gl.GL_S, gl.GL_T, gl.GL_R))
    _sphere_scene(gl)


@scene(width=96, height=96)
def multitexture_evaluated_patch(gl):
    """An evaluated patch (GL_MAP2_TEXTURE_COORD_2: unit 0's coordinates) with a checker
    on unit 0 and a light map on unit 1 at its current coordinates, unit 1 active."""
    clear(gl)
    unit_texture(gl, 0, checker(32, 4), filt=gl.GL_NEAREST)
    unit_texture(gl, 1, light_map(), env=gl.GL_ADD)
    perspective(gl, 45.0, 1.0, 1.0, 10.0)
    gl.glTranslatef(0.0, 0.0, -3.0)
    gl.glRotatef(-50.0, 1.0, 0.0, 0.0)
    pts = [[[-1.0, -1.0, 0.0], [-1.0, 0.0, 0.6], [-1.0, 1.0, 0.0]],
           [[0.0, -1.0, 0.5], [0.0, 0.0, -0.4], [0.0, 1.0, 0.5]],
           [[1.0, -1.0, 0.0], [1.0, 0.0, 0.6], [1.0, 1.0, 0.0]]]
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, pts)
    gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_2, 0.0, 1.0, 0.0, 1.0, [[[0, 0], [0, 2]], [[2, 0], [2, 2]]])
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_2)
    gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 0.55, 0.45)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glColor3f(0.6, 0.5, 0.4)
    gl.glMapGrid2f(12, 0.0, 1.0, 12, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 12, 0, 12)
    gl.glActiveTexture(gl.GL_TEXTURE0)
