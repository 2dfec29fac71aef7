"""Texturing: a checkerboard and a gradient texture on perspective and ortho quads,
nearest and linear filtering, the wrap modes with coordinates outside [0, 1], each
environment mode on lit and coloured fragments, the base formats, glTexSubImage2D, the
texture matrix, blending with an RGBA texture, a display list, a textured sphere.

Images are made with numpy and handed to GL as bytes (unsigned byte) or float32 arrays,
so both renderers receive identical data.
"""
import math

import numpy as np

from conformance.scenes import scene
from conformance.scenes._common import clear, light, lit_view, material, ortho, perspective
from conformance.scenes._geometry import sphere_rings


def checker(size=64, cell=8, rgba=True):
    """Red Book checker.c's image: white and black cells of ``cell`` texels, with a
    colour tint per quadrant so that orientation and wrap errors show."""
    i = np.arange(size)
    c = (((i[:, None] // cell) + (i[None, :] // cell)) % 2).astype(np.uint8) * 255
    img = np.empty((size, size, 4), np.uint8)
    img[..., 0] = c
    img[..., 1] = np.where(i[:, None] < size // 2, c, 128)
    img[..., 2] = np.where(i[None, :] < size // 2, c, 64)
    img[..., 3] = 255
    return img if rgba else np.ascontiguousarray(img[..., :3])


def gradient(w=8, h=8):
    """A small image with smooth ramps and an alpha ramp: linear filtering shows its weights."""
    y, x = np.mgrid[0:h, 0:w]
    img = np.empty((h, w, 4), np.uint8)
    img[..., 0] = (x * 255) // (w - 1)
    img[..., 1] = (y * 255) // (h - 1)
    img[..., 2] = ((x + y) * 37) % 256
    img[..., 3] = 255 - (x * 20 + y * 9)
    return img


def texture(gl, img, fmt=None, internal=None, filt=None, wrap=None, name=None):
    """Make (or reuse ``name``) a texture of ``img`` (h, w, c) uint8 or float32."""
    filt = gl.GL_NEAREST if filt is None else filt
    wrap = gl.GL_REPEAT if wrap is None else wrap
    h, w = img.shape[:2]
    comps = img.shape[2] if img.ndim == 3 else 1
    fmt = fmt if fmt is not None else {1: gl.GL_LUMINANCE, 2: gl.GL_LUMINANCE_ALPHA, 3: gl.GL_RGB,
                                       4: gl.GL_RGBA}[comps]
    internal = internal if internal is not None else fmt
    if name is None:
        name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    typ = gl.GL_FLOAT if img.dtype == np.float32 else gl.GL_UNSIGNED_BYTE
    data = img if typ == gl.GL_FLOAT else np.ascontiguousarray(img).tobytes()
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, w, h, 0, fmt, typ, data)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, filt)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, filt)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, wrap)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, wrap)
    gl.glEnable(gl.GL_TEXTURE_2D)
    return name


def quad(gl, corners, tex=((0, 0), (1, 0), (1, 1), (0, 1)), colors=None, normal=None):
    gl.glBegin(gl.GL_QUADS)
    if normal is not None:
        gl.glNormal3f(*normal)
    for k, (p, t) in enumerate(zip(corners, tex)):
        if colors is not None:
            gl.glColor4f(*colors[k])
        gl.glTexCoord2f(*t)
        gl.glVertex3f(*p)
    gl.glEnd()


def _checker_view(gl):
    """checker.c: a flat quad and one tilted away at 45 degrees, in perspective."""
    clear(gl)
    perspective(gl, 60.0, 1.0, 1.0, 30.0)
    gl.glTranslatef(0.0, 0.0, -3.6)
    gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)


def _checker_quads(gl):
    quad(gl, [(-2.0, -1.0, 0.0), (0.0, -1.0, 0.0), (0.0, 1.0, 0.0), (-2.0, 1.0, 0.0)])
    quad(gl, [(1.0, -1.0, 0.0), (2.41421, -1.0, -1.41421), (2.41421, 1.0, -1.41421), (1.0, 1.0, 0.0)])


@scene(width=128, height=96)
def texture_checker_nearest(gl):
    _checker_view(gl)
    texture(gl, checker())
    _checker_quads(gl)


@scene(width=128, height=96)
def texture_checker_linear(gl):
    _checker_view(gl)
    texture(gl, checker(), filt=gl.GL_LINEAR)
    _checker_quads(gl)


def _gradient_quads(gl, filt, wrap, lo=-0.75, hi=1.75, border=None):
    clear(gl)
    ortho(gl)
    texture(gl, gradient(), filt=filt, wrap=wrap)
    if border is not None:
        gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, list(border))
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    t = ((lo, lo), (hi, lo), (hi, hi), (lo, hi))
    quad(gl, [(-0.95, -0.95, 0), (0.95, -0.95, 0), (0.95, 0.95, 0), (-0.95, 0.95, 0)], tex=t)


@scene(width=96, height=96)
def texture_linear_magnified(gl):
    _gradient_quads(gl, gl.GL_LINEAR, gl.GL_REPEAT, 0.0, 1.0)


@scene(width=96, height=96)
def texture_wrap_repeat_nearest(gl):
    _gradient_quads(gl, gl.GL_NEAREST, gl.GL_REPEAT)


@scene(width=96, height=96)
def texture_wrap_repeat_linear(gl):
    _gradient_quads(gl, gl.GL_LINEAR, gl.GL_REPEAT)


@scene(width=96, height=96)
def texture_wrap_clamp_nearest(gl):
    _gradient_quads(gl, gl.GL_NEAREST, gl.GL_CLAMP)


@scene(width=96, height=96)
def texture_wrap_clamp_linear(gl):
    _gradient_quads(gl, gl.GL_LINEAR, gl.GL_CLAMP, border=(0.9, 0.2, 0.6, 0.5))


@scene(width=96, height=96)
def texture_wrap_clamp_to_edge_linear(gl):
    _gradient_quads(gl, gl.GL_LINEAR, gl.GL_CLAMP_TO_EDGE)


@scene(width=96, height=96)
def texture_wrap_npot_linear(gl):
    """A 6x5 image (not a power of two: legal in GL 2.0, Mesa's wrap paths differ)."""
    clear(gl)
    ortho(gl)
    texture(gl, gradient(6, 5), filt=gl.GL_LINEAR, wrap=gl.GL_REPEAT)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    t = ((-0.6, -0.3), (1.6, -0.3), (1.6, 1.4), (-0.6, 1.4))
    quad(gl, [(-0.95, -0.95, 0), (0.95, -0.95, 0), (0.95, 0.95, 0), (-0.95, 0.95, 0)], tex=t)


def _env_scene(gl, mode, img, env_color=None):
    """Four lit quads in perspective, smooth vertex colours via colour material."""
    lit_view(gl, 112, 112, distance=4.0, fovy=45.0, global_ambient=(0.2, 0.2, 0.2, 1.0))
    light(gl, 0, position=(0.3, 0.5, 1.0, 0.0), diffuse=(0.9, 0.9, 0.8, 1.0))
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    texture(gl, img, filt=gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, mode)
    if env_color is not None:
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, list(env_color))
    gl.glRotatef(-35.0, 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 1.0, 0.0)
    cols = [(1.0, 0.3, 0.2, 1.0), (0.2, 1.0, 0.4, 0.8), (0.3, 0.4, 1.0, 0.6), (1.0, 1.0, 0.3, 0.9)]
    quad(gl, [(-1.2, -1.2, 0), (1.2, -1.2, 0), (1.2, 1.2, 0), (-1.2, 1.2, 0)],
         tex=((0, 0), (2, 0), (2, 2), (0, 2)), colors=cols, normal=(0, 0, 1))


def _rgba_checker():
    img = checker(16, 4)
    img[..., 3] = np.where(img[..., 0] > 0, 230, 40)
    return img


@scene(width=112, height=112)
def texture_env_modulate_lit(gl):
    _env_scene(gl, gl.GL_MODULATE, _rgba_checker())


@scene(width=112, height=112)
def texture_env_replace_lit(gl):
    _env_scene(gl, gl.GL_REPLACE, _rgba_checker())


@scene(width=112, height=112)
def texture_env_decal_lit(gl):
    _env_scene(gl, gl.GL_DECAL, _rgba_checker())


@scene(width=112, height=112)
def texture_env_blend_lit(gl):
    _env_scene(gl, gl.GL_BLEND, _rgba_checker(), env_color=(0.2, 0.5, 0.9, 0.7))


@scene(width=112, height=112)
def texture_env_add_lit(gl):
    """GL_ADD (GL 1.3): colours added and saturated, alpha modulated."""
    _env_scene(gl, gl.GL_ADD, _rgba_checker())


@scene(width=112, height=112)
def texture_env_modulate_rgb(gl):
    _env_scene(gl, gl.GL_MODULATE, np.ascontiguousarray(_rgba_checker()[..., :3]))


@scene(width=112, height=112)
def texture_env_modulate_luminance(gl):
    _env_scene(gl, gl.GL_MODULATE, np.ascontiguousarray(gradient(8, 8)[..., :1]))


@scene(width=112, height=112)
def texture_env_blend_luminance_alpha(gl):
    _env_scene(gl, gl.GL_BLEND, np.ascontiguousarray(gradient(8, 8)[..., 2:]), env_color=(0.9, 0.3, 0.1, 0.4))


@scene(width=112, height=112)
def texture_env_replace_alpha(gl):
    """An alpha texture: REPLACE keeps the fragment colour, takes the texture's alpha."""
    _env_scene(gl, gl.GL_REPLACE, np.ascontiguousarray(gradient(8, 8)[..., 3:]))

@scene(width=112, height=112)
def texture_env_modulate_float_intensity(gl):
    """GL_FLOAT data into an intensity texture (stored as round-half-even(f * 255))."""
    img = gradient(8, 8)[..., :1].astype(np.float32) / np.float32(251.0)
    lit_view(gl, 112, 112, distance=4.0, fovy=45.0)
    light(gl, 0, position=(0.3, 0.5, 1.0, 0.0))
    texture(gl, img, fmt=gl.GL_LUMINANCE, internal=gl.GL_INTENSITY, filt=gl.GL_NEAREST)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    quad(gl, [(-1.2, -1.2, 0), (1.2, -1.2, 0), (1.2, 1.2, 0), (-1.2, 1.2, 0)], normal=(0, 0, 1))


@scene(width=112, height=112)
def texture_separate_specular(gl):
    """Specular is added after texturing (GL 1.2 3.9) and fog after that."""
    lit_view(gl, 112, 112, distance=4.0, fovy=45.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    light(gl, 0, position=(0.0, 0.0, 1.0, 0.0), specular=(1.0, 1.0, 1.0, 1.0))
    material(gl, specular=(0.8, 0.8, 0.8, 1.0), shininess=12.0)
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, 3.0)
    gl.glFogf(gl.GL_FOG_END, 6.0)
    texture(gl, checker(16, 2), filt=gl.GL_NEAREST)
    gl.glRotatef(-50.0, 1.0, 0.0, 0.0)
    quad(gl, [(-1.3, -1.3, 0), (1.3, -1.3, 0), (1.3, 1.3, 0), (-1.3, 1.3, 0)], normal=(0, 0, 1))


@scene(width=96, height=96)
def texture_subimage(gl):
    clear(gl)
    ortho(gl)
    texture(gl, checker(16, 4))
    patch = np.zeros((6, 5, 3), np.uint8)
    patch[..., 0] = 250
    patch[..., 1] = np.arange(5)[None, :] * 60
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)       # rows of 15 bytes padded to 16
    padded = np.zeros((6, 16), np.uint8)
    padded[:, :15] = patch.reshape(6, 15)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 3, 7, 5, 6, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, padded.tobytes())
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    quad(gl, [(-0.9, -0.9, 0), (0.9, -0.9, 0), (0.9, 0.9, 0), (-0.9, 0.9, 0)])


@scene(width=96, height=96)
def texture_matrix(gl):
    clear(gl)
    perspective(gl, 50.0, 1.0, 1.0, 10.0)
    gl.glTranslatef(0.0, 0.0, -2.5)
    gl.glRotatef(-30.0, 1.0, 0.0, 0.0)
    texture(gl, checker(32, 4), filt=gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(0.5, 0.5, 0.0)
    gl.glRotatef(30.0, 0.0, 0.0, 1.0)
    gl.glScalef(1.7, 1.3, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glColor3f(0.9, 0.8, 0.6)
    quad(gl, [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)])


@scene(width=96, height=96)
def texture_blend_rgba(gl):
    """An RGBA texture with varying alpha blended over a smooth background quad."""
    clear(gl, depth=False)
    ortho(gl)
    gl.glBegin(gl.GL_QUADS)
    for (x, y), col in zip(((-1, -1), (1, -1), (1, 1), (-1, 1)),
                           ((1, 0, 0, 1), (0, 1, 0, 1), (0, 0, 1, 1), (1, 1, 1, 1))):
        gl.glColor4f(*col)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glColor4f(1.0, 1.0, 1.0, 0.8)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    texture(gl, gradient(), filt=gl.GL_LINEAR, wrap=gl.GL_CLAMP_TO_EDGE)
    quad(gl, [(-0.8, -0.7, 0), (0.7, -0.8, 0), (0.8, 0.8, 0), (-0.7, 0.7, 0)])


@scene(width=96, height=96)
def texture_display_list(gl):
    """A list with glBindTexture and textured quads, called twice with other colours and
    matrices (the list's texture coordinates and bindings replayed)."""
    clear(gl)
    ortho(gl)
    a = texture(gl, checker(16, 4))
    b = texture(gl, gradient(), filt=gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBindTexture(gl.GL_TEXTURE_2D, a)
    quad(gl, [(-0.9, -0.9, 0), (-0.1, -0.9, 0), (-0.1, -0.1, 0), (-0.9, -0.1, 0)], tex=((0, 0), (2, 0), (2, 2), (0, 2)))
    gl.glBindTexture(gl.GL_TEXTURE_2D, b)
    quad(gl, [(0.1, -0.9, 0), (0.9, -0.9, 0), (0.9, -0.1, 0), (0.1, -0.1, 0)])
    gl.glEndList()
    gl.glColor3f(1.0, 0.7, 0.5)
    gl.glCallList(lst)
    gl.glTranslatef(0.0, 1.0, 0.0)
    gl.glColor3f(0.5, 0.8, 1.0)
    gl.glCallList(lst)


@scene(width=112, height=112)
def texture_sphere_lit(gl):
    """A lit sphere with (s, t) = (longitude, latitude) texture coordinates, clipped by
    the near plane on one side (clipped texture coordinates)."""
    lit_view(gl, 112, 112, distance=3.2, fovy=50.0)
    light(gl, 0, position=(0.5, 0.7, 1.0, 0.0))
    texture(gl, checker(32, 4), filt=gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glRotatef(-70.0, 1.0, 0.0, 0.0)
    gl.glTranslatef(0.0, 0.8, 0.0)
    textured_sphere(gl, 1.4, 20, 12)


def textured_sphere(gl, radius, slices, stacks, s_repeat=1.0):
    """Quad strips of a sphere with (s, t) = (longitude * s_repeat, latitude)."""
    pos, nrm = sphere_rings(radius, slices, stacks)
    for i in range(stacks):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(slices + 1):
            for k in (i, i + 1):
                gl.glNormal3f(*nrm[k, j])
                gl.glTexCoord2f(s_repeat * j / slices, 1.0 - k / stacks)
                gl.glVertex3f(*pos[k, j])
        gl.glEnd()


@scene(width=96, height=96)
def texture_disabled_incomplete(gl):
    """The default minification filter needs mipmaps: with level 0 only the texture is
    incomplete and the unit is off (the quad keeps its colour)."""
    clear(gl)
    ortho(gl)
    texture(gl, checker(16, 4))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST_MIPMAP_LINEAR)
    gl.glColor3f(0.3, 0.7, 0.2)
    quad(gl, [(-0.9, -0.9, 0), (0.9, -0.9, 0), (0.9, 0.9, 0), (-0.9, 0.9, 0)])



@scene(width=96, height=96)
def texture_lines_points(gl):
    """Textured lines (coordinates interpolated along the major axis) and points (the
    vertex's coordinates), in perspective, with a clipped line."""
    clear(gl)
    perspective(gl, 50.0, 1.0, 1.0, 10.0)
    gl.glTranslatef(0.0, 0.0, -3.0)
    gl.glRotatef(-40.0, 1.0, 0.0, 0.0)
    texture(gl, gradient(), filt=gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glColor3f(1.0, 0.9, 0.8)
    gl.glBegin(gl.GL_LINES)
    for k in range(9):
        x = -1.2 + 0.3 * k
        gl.glTexCoord2f(k / 8.0, 0.0)
        gl.glVertex3f(x, -1.2, 0.0)
        gl.glTexCoord2f(1.0 - k / 8.0, 1.0)
        gl.glVertex3f(x * 0.5, 1.2, 0.3 * k - 1.0)
    gl.glTexCoord2f(-0.5, 0.2)
    gl.glVertex3f(-3.0, 0.0, 2.9)          # beyond the near plane: clipped
    gl.glTexCoord2f(1.5, 0.7)
    gl.glVertex3f(1.0, 0.2, 0.0)
    gl.glEnd()
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    for k in range(12):
        gl.glTexCoord2f(k / 11.0, (k % 4) / 3.0)
        gl.glVertex3f(-1.1 + 0.2 * k, 0.3 * math.sin(k), 0.1 * k)
    gl.glEnd()
