"""1D textures and copies from the framebuffer into textures.

1D: glTexImage1D / glTexSubImage1D images under nearest and linear filtering with every
wrap mode (GL_CLAMP's border colour on llvmpipe's float path), with t varying wildly and
GL_TEXTURE_WRAP_T = GL_CLAMP (a 1D texture has no t: neither may change a pixel),
mipmapped 1D levels on a receding quad under the four mipmapped filters (llvmpipe's 1D
level of detail: rho = max(|ds/dx|, |ds/dy|) * width, not squared), texgen.c's stripe on
lit spheres (object and eye linear s), and the target precedence (GL_TEXTURE_2D over
GL_TEXTURE_1D when both are enabled, 1D when the enabled 2D texture is incomplete).

Copies: glCopyTexImage2D render-to-texture (draw, copy, clear, draw with the texture),
glCopyTexSubImage2D into part of a texture (RGB and luminance), source rectangles partly
outside the window (a new image, and a re-specified one of the same size that keeps its
old texels there), glCopyTexImage1D / glCopyTexSubImage1D.
"""
import numpy as np

from conformance.scenes import scene
from conformance.scenes._common import clear, light, lit_view, material, ortho, perspective
from conformance.scenes._geometry import draw_rings, sphere_rings
from conformance.scenes.mipmap import MIN_FILTERS
from conformance.scenes.texture import checker, quad, texture

FULL = [(-0.95, -0.95, 0.0), (0.95, -0.95, 0.0), (0.95, 0.95, 0.0), (-0.95, 0.95, 0.0)]


def ramp(n=8):
    """An n-texel row with ramps in each channel and a varying alpha."""
    j = np.arange(n)
    img = np.empty((n, 4), np.uint8)
    img[:, 0] = (j * 255) // (n - 1)
    img[:, 1] = 255 - (j * 29) % 256
    img[:, 2] = (j * 97) % 256
    img[:, 3] = 255 - j * 13
    return img


def stripe(n=32):
    """texgen.c's stripeImage: red for texels 0-4, green after (a blue ramp added so that
    every texel differs)."""
    img = np.zeros((n, 4), np.uint8)
    j = np.arange(n)
    img[:, 0] = np.where(j <= 4, 255, 0)
    img[:, 1] = np.where(j > 4, 255, 0)
    img[:, 2] = (j * 7) % 256
    img[:, 3] = 255
    return img


def texture_1d(gl, row, min_filter, mag_filter=None, wrap=None, name=None, internal=None):
    """Make (or reuse ``name``) a 1D texture of ``row`` (n, 4) uint8; GL_TEXTURE_WRAP_T is
    GL_CLAMP, which a 1D texture must ignore."""
    name = gl.glGenTextures(1) if name is None else name
    gl.glBindTexture(gl.GL_TEXTURE_1D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, internal or gl.GL_RGBA, row.shape[0], 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(row).tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, min_filter)
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MAG_FILTER, mag_filter or min_filter)
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_WRAP_S, wrap or gl.GL_REPEAT)
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP)
    gl.glEnable(gl.GL_TEXTURE_1D)
    return name


def _bands(gl, filt, border):
    """Three horizontal bands, GL_REPEAT, GL_CLAMP (with a border colour) and
    GL_CLAMP_TO_EDGE, s from -0.8 to 1.9 and t from -3 to 7 across each."""
    clear(gl)
    ortho(gl)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    for k, wrap in enumerate((gl.GL_REPEAT, gl.GL_CLAMP, gl.GL_CLAMP_TO_EDGE)):
        texture_1d(gl, ramp(), filt, wrap=wrap)
        gl.glTexParameterfv(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_BORDER_COLOR, list(border))
        y0, y1 = 0.95 - 0.63 * k, 0.95 - 0.63 * k - 0.58
        quad(gl, [(-0.95, y1, 0.0), (0.95, y1, 0.0), (0.95, y0, 0.0), (-0.95, y0, 0.0)],
             tex=((-0.8, -3.0), (1.9, 7.0), (1.9, 5.0), (-0.8, -1.5)))


@scene(width=96, height=96)
def texture1d_nearest_wraps(gl):
    _bands(gl, gl.GL_NEAREST, (0.9, 0.2, 0.6, 0.5))


@scene(width=96, height=96)
def texture1d_linear_wraps(gl):
    """Linear filtering: the 8-bit path for GL_REPEAT and GL_CLAMP_TO_EDGE (wrap t's
    GL_CLAMP must not send a 1D texture to the float path), the float path and the
    border colour for GL_CLAMP."""
    _bands(gl, gl.GL_LINEAR, (0.9, 0.2, 0.6, 0.5))


@scene(width=96, height=96)
def texture1d_subimage_lit(gl):
    """glTexSubImage1D over part of a 1D texture, GL_MODULATE on a lit, perspective
    quad (the colour of the lit fragments times the texel), GL_LUMINANCE internal format."""
    lit_view(gl, 96, 96, distance=3.0, fovy=45.0)
    light(gl, 0, position=(0.3, 0.5, 1.0, 0.0), diffuse=(0.9, 0.8, 0.7, 1.0))
    material(gl, diffuse=(0.8, 0.9, 1.0, 1.0))
    texture_1d(gl, ramp(16), gl.GL_LINEAR)
    gl.glTexSubImage1D(gl.GL_TEXTURE_1D, 0, 5, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                       np.ascontiguousarray(stripe(4)[:, [1, 0, 2, 3]]).tobytes())
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glRotatef(-50.0, 1.0, 0.0, 0.0)
    quad(gl, FULL, tex=((0.0, 0.0), (2.0, 0.0), (2.0, 9.0), (0.0, 9.0)), normal=(0.0, 0.0, 1.0))
    texture_1d(gl, ramp(8), gl.GL_NEAREST, internal=gl.GL_LUMINANCE)
    gl.glTranslatef(0.0, 0.0, 0.6)
    gl.glScalef(0.4, 0.4, 1.0)
    quad(gl, FULL, tex=((-1.0, 0.3), (1.0, 0.3), (1.0, 0.3), (-1.0, 0.3)), normal=(0.0, 0.0, 1.0))


# ------------------------------------------------------------------------------ mipmaps
LEVEL_COLORS = [(255, 255, 0), (255, 0, 255), (255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 255)]


def _mip_1d(gl, min_filter, size=32):
    """Levels size .. 1 of solid colours (mipmap.c's, one per level) with a dark texel
    every other one, so that filtering inside a level shows too."""
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_1D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    level, n = 0, size
    while n >= 1:
        row = np.empty((n, 3), np.uint8)
        row[:] = LEVEL_COLORS[level % len(LEVEL_COLORS)]
        if n > 1:
            row[1::2] = row[1::2] // 3 + 30
        gl.glTexImage1D(gl.GL_TEXTURE_1D, level, gl.GL_RGB, n, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, row.tobytes())
        level, n = level + 1, n // 2
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, min_filter)
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_1D)


@scene(width=128, height=128)
def texture1d_mipmap_receding(gl):
    """mipmap.c's receding quad with 1D levels, one mipmapped minification filter per
    quarter of the window; s runs along the quad and across it (both derivatives count),
    t changes fast (it must not)."""
    clear(gl)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
    for k, f in enumerate(MIN_FILTERS):
        gl.glViewport((k % 2) * 64, (k // 2) * 64, 64, 64)
        _mip_1d(gl, getattr(gl, f))
        perspective(gl, 60.0, 1.0, 1.0, 30000.0)
        gl.glTranslatef(0.0, 0.0, -3.6)
        gl.glRotatef(17.0, 0.0, 0.0, 1.0)
        quad(gl, [(-2.0, -1.0, 0.0), (-2.0, 1.0, 0.0), (2000.0, 1.0, -6000.0), (2000.0, -1.0, -6000.0)],
             tex=((0.0, 0.0), (1.5, 40.0), (8.0, 90.0), (7.0, -20.0)))


@scene(width=96, height=96)
def texture1d_mipmap_lod_clamp(gl):
    """A mipmapped 1D texture with GL_TEXTURE_MIN_LOD / MAX_LOD / LOD_BIAS (the general
    level-of-detail path, where rho is squared first) on a tilted quad."""
    clear(gl)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    perspective(gl, 50.0, 1.0, 0.5, 100.0)
    gl.glTranslatef(0.0, -0.3, -2.0)
    gl.glRotatef(-70.0, 1.0, 0.0, 0.0)
    gl.glRotatef(23.0, 0.0, 0.0, 1.0)
    _mip_1d(gl, gl.GL_NEAREST_MIPMAP_NEAREST)
    gl.glTexParameterf(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_LOD_BIAS, 0.4)
    quad(gl, [(-3.0, -3.0, 0.0), (0.0, -3.0, 0.0), (0.0, 12.0, 0.0), (-3.0, 12.0, 0.0)],
         tex=((0.0, 0.0), (2.0, 0.0), (2.0, 0.0), (0.0, 0.0)))
    _mip_1d(gl, gl.GL_LINEAR_MIPMAP_LINEAR)
    gl.glTexParameterf(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_LOD, 0.5)
    gl.glTexParameterf(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MAX_LOD, 3.5)
    quad(gl, [(0.0, -3.0, 0.0), (3.0, -3.0, 0.0), (3.0, 12.0, 0.0), (0.0, 12.0, 0.0)],
         tex=((0.0, 0.0), (2.0, 0.0), (5.0, 3.0), (0.0, 7.5)))


# ------------------------------------------------------------------------------ texgen
def _sphere(gl, radius, slices=18, stacks=12):
    pos, nrm = sphere_rings(radius, slices, stacks)
    draw_rings(gl, pos, nrm)


@scene(width=112, height=112)
def texture1d_texgen_planes(gl):
    """texgen.c with its 1D stripe: object-linear s on the plane x = 0 and on the slanted
    plane, then eye-linear s, on lit spheres under rotations (GL_MODULATE, linear)."""
    lit_view(gl, 112, 112, distance=5.0, fovy=45.0)
    light(gl, 0, position=(0.4, 0.6, 1.0, 0.0))
    material(gl, diffuse=(0.9, 0.9, 0.9, 1.0), specular=(0.5, 0.5, 0.5, 1.0), shininess=64.0)
    texture_1d(gl, stripe(), gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, [1.0, 0.0, 0.0, 0.0])
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glTexCoord2f(0.3, 0.7)          # (t is the current one: ignored by a 1D texture)
    for k, (x, y, plane) in enumerate(((-1.0, 0.9, None), (1.0, 0.9, (1.0, 1.0, 1.0, 0.0)),
                                       (0.0, -0.95, "eye"))):
        if plane == "eye":
            gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
            gl.glTexGenfv(gl.GL_S, gl.GL_EYE_PLANE, [1.0, 1.0, 1.0, 0.0])
        elif plane is not None:
            gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, list(plane))
        gl.glPushMatrix()
        gl.glTranslatef(x, y, 0.0)
        gl.glRotatef(45.0 + 30.0 * k, 0.0, 0.0, 1.0)
        gl.glRotatef(-50.0, 1.0, 0.0, 0.0)
        _sphere(gl, 0.85)
        gl.glPopMatrix()


# ------------------------------------------------------------------------------ precedence
@scene(width=96, height=96)
def texture1d_2d_precedence(gl):
    """Left: 1D and 2D enabled, the 2D texture complete -- it is used.  Middle: the
    enabled 2D texture incomplete (a mipmapped filter, one level) -- the 1D one is used
    (texstate.c update_ff_texture_state).  Right: only 1D enabled, 2D bound."""
    clear(gl)
    ortho(gl)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    texture_1d(gl, ramp(), gl.GL_NEAREST)
    tex2d = texture(gl, checker(16, 2), filt=gl.GL_NEAREST)       # binds and enables GL_TEXTURE_2D
    corners = lambda x0, x1: [(x0, -0.9, 0.0), (x1, -0.9, 0.0), (x1, 0.9, 0.0), (x0, 0.9, 0.0)]
    st = ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0))
    quad(gl, corners(-0.95, -0.35), tex=st)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
    quad(gl, corners(-0.3, 0.3), tex=st)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex2d)
    quad(gl, corners(0.35, 0.95), tex=st)


# ------------------------------------------------------------------------------ copies
def _draw_source(gl):
    """Something to copy: a smooth triangle and a flat quad over the clear colour."""
    clear(gl, (0.3, 0.2, 0.1, 1.0))
    ortho(gl)
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(1.0, 0.0, 0.0, 1.0)
    gl.glVertex2f(-0.9, -0.9)
    gl.glColor4f(0.0, 1.0, 0.0, 0.5)
    gl.glVertex2f(0.6, -0.7)
    gl.glColor4f(0.0, 0.2, 1.0, 0.8)
    gl.glVertex2f(-0.5, 0.8)
    gl.glEnd()
    gl.glColor4f(0.9, 0.9, 0.2, 1.0)
    gl.glRectf(0.2, 0.1, 0.9, 0.9)
    gl.glColor4f(1.0, 1.0, 1.0, 1.0)


def _show(gl, corners, tex=((0, 0), (1, 0), (1, 1), (0, 1))):
    gl.glEnable(gl.GL_TEXTURE_2D)
    quad(gl, corners, tex=tex)


@scene(width=96, height=96)
def copytex_render_to_texture(gl):
    """Draw, glCopyTexImage2D the lower-left 64x64 (GL_RGB), clear, and draw the texture
    on a perspective quad, linear filtering (the copy's rows must not be upside down)."""
    _draw_source(gl)
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 0, 0, 64, 64, 0)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    clear(gl)
    perspective(gl, 45.0, 1.0, 1.0, 20.0)
    gl.glTranslatef(0.0, 0.0, -2.6)
    gl.glRotatef(-35.0, 1.0, 0.2, 0.0)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    _show(gl, FULL)


@scene(width=96, height=96)
def copytex_subimage(gl):
    """glCopyTexSubImage2D into the middle of a checker texture (RGBA) and into a
    luminance texture (L from R), each then drawn with GL_REPLACE / GL_MODULATE."""
    _draw_source(gl)
    rgba = texture(gl, checker(32, 4), filt=gl.GL_NEAREST)
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 6, 10, 20, 30, 20, 16)
    lum = texture(gl, checker(16, 2)[..., 0].copy(), filt=gl.GL_NEAREST)       # GL_LUMINANCE
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 3, 2, 40, 50, 12, 9)
    clear(gl)
    ortho(gl)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glBindTexture(gl.GL_TEXTURE_2D, rgba)
    _show(gl, [(-0.95, -0.95, 0.0), (0.0, -0.95, 0.0), (0.0, 0.95, 0.0), (-0.95, 0.95, 0.0)])
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glColor4f(0.9, 0.6, 1.0, 1.0)
    gl.glBindTexture(gl.GL_TEXTURE_2D, lum)
    _show(gl, [(0.05, -0.95, 0.0), (0.95, -0.95, 0.0), (0.95, 0.95, 0.0), (0.05, 0.95, 0.0)])


@scene(width=96, height=96)
def copytex_outside_window(gl):
    """Source rectangles partly outside the window: a new image (texels from outside are
    zeros), an image re-specified by glCopyTexImage2D at its own size and format (they
    keep the old texels), and glCopyTexSubImage2D (they keep theirs)."""
    _draw_source(gl)
    a = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, a)
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, -10, 70, 32, 32, 0)
    b = texture(gl, checker(32, 4), filt=gl.GL_NEAREST)
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA8, 80, -12, 32, 32, 0)
    c = texture(gl, checker(32, 8), filt=gl.GL_NEAREST)
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 4, 4, -6, -9, 24, 20)
    clear(gl)
    ortho(gl)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    for k, name in enumerate((a, b, c)):
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        x0 = -0.95 + 0.65 * k
        _show(gl, [(x0, -0.6, 0.0), (x0 + 0.6, -0.6, 0.0), (x0 + 0.6, 0.6, 0.0), (x0, 0.6, 0.0)])


@scene(width=96, height=96)
def copytex_1d(gl):
    """glCopyTexImage1D of a row (GL_RGB, and a border of 1: the inner texels), then
    glCopyTexSubImage1D of another row into part of it, drawn as 1D textures."""
    _draw_source(gl)
    a = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_1D, a)
    gl.glCopyTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 4, 30, 64, 0)
    gl.glCopyTexSubImage1D(gl.GL_TEXTURE_1D, 0, 40, 10, 70, 20)
    b = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_1D, b)
    gl.glCopyTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 20, 60, 34, 1)
    clear(gl)
    ortho(gl)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_1D)
    for k, name in enumerate((a, b)):
        gl.glBindTexture(gl.GL_TEXTURE_1D, name)
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        y0 = 0.05 - 1.0 * k
        quad(gl, [(-0.95, y0, 0.0), (0.95, y0, 0.0), (0.95, y0 + 0.9, 0.0), (-0.95, y0 + 0.9, 0.0)])
