"""Mipmapping: llvmpipe's level of detail (rho per 2x2 quad, its log2, the min/mag
switch, nearest and linear level choice, the 8-bit and float level blends), mipmap
completeness with GL_TEXTURE_BASE_LEVEL / MAX_LEVEL and the LOD clamps and bias, and
gluBuild2DMipmaps (on Mesa the real libGLU through PyOpenGL's GLU, on pyfixedgl its
own) on odd sizes, formats and types.

Red Book mipmap.c's receding quad with one solid colour per level shows exactly where
the level boundaries and blend weights fall.
"""
import numpy as np

from conformance.scenes import scene
from conformance.scenes._common import clear, light, lit_view, ortho, perspective
from conformance.scenes.texture import checker, quad, textured_sphere

# mipmap.c's level colours (32x32 yellow, magenta, red, green, blue, 1x1 white)
LEVEL_COLORS = [(255, 255, 0), (255, 0, 255), (255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 255)]
MIN_FILTERS = ("GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST", "GL_NEAREST_MIPMAP_LINEAR",
               "GL_LINEAR_MIPMAP_LINEAR")


def glu(gl):
    """The GLU that goes with the scene's GL: libGLU through PyOpenGL on Mesa."""
    if gl._module.__name__.startswith("pyfixedgl"):
        import pyfixedgl.GLU as GLU
    else:
        import OpenGL.GLU as GLU
    return GLU


def _level_images(size=32, pattern=False):
    """One image per level down to 1x1: solid colours, or (``pattern``) a checker of the
    level's colour and a darker version of it, so that filtering inside a level shows."""
    out, k = [], 0
    while True:
        c = np.array(LEVEL_COLORS[k % len(LEVEL_COLORS)], np.uint8)
        img = np.empty((size, size, 3), np.uint8)
        img[...] = c
        if pattern and size > 1:
            i = np.arange(size)
            dark = ((i[:, None] // 2 + i[None, :] // 2) % 2) == 1
            img[dark] = (c.astype(np.int32) * 3 // 8 + 40).astype(np.uint8)
        out.append(img)
        if size == 1:
            return out
        size //= 2
        k += 1


def _mip_texture(gl, images, min_filter, mag_filter, wrap=None):
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    for level, img in enumerate(images):
        h, w = img.shape[:2]
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGB, w, h, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                        np.ascontiguousarray(img).tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, min_filter)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, mag_filter)
    if wrap is not None:
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, wrap)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, wrap)
    gl.glEnable(gl.GL_TEXTURE_2D)
    return name


def _receding_quad(gl):
    """mipmap.c: a quad from z = 0 to z = -6000 with texture coordinates up to 8."""
    quad(gl, [(-2.0, -1.0, 0.0), (-2.0, 1.0, 0.0), (2000.0, 1.0, -6000.0), (2000.0, -1.0, -6000.0)],
         tex=((0.0, 0.0), (0.0, 8.0), (8.0, 8.0), (8.0, 0.0)))


def _four_filters(gl, w, h, mag, pattern, draw):
    """The four mipmapped minification filters, one per quarter of the window."""
    clear(gl)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
    images = _level_images(32, pattern)
    for k, f in enumerate(MIN_FILTERS):
        gl.glViewport((k % 2) * (w // 2), (k // 2) * (h // 2), w // 2, h // 2)
        _mip_texture(gl, images, getattr(gl, f), mag)
        draw(gl)


def _redbook_view(gl):
    perspective(gl, 60.0, 1.0, 1.0, 30000.0)
    gl.glTranslatef(0.0, 0.0, -3.6)
    _receding_quad(gl)


@scene(width=128, height=128)
def mipmap_redbook_levels(gl):
    """mipmap.c under each mipmapped minification filter, magnification GL_NEAREST (so
    the filters differ and the min/mag switch is at lod > 0), solid level colours."""
    _four_filters(gl, 128, 128, gl.GL_NEAREST, False, _redbook_view)


def _tilted_view(gl):
    """A plane tilted away and turned about its normal: derivatives in both directions
    and unequal, with texture coordinates repeating and magnified near the eye."""
    perspective(gl, 50.0, 1.0, 0.5, 100.0)
    gl.glTranslatef(0.0, -0.4, -2.2)
    gl.glRotatef(-72.0, 1.0, 0.0, 0.0)
    gl.glRotatef(27.0, 0.0, 0.0, 1.0)
    quad(gl, [(-3.0, -3.0, 0.0), (3.0, -3.0, 0.0), (3.0, 12.0, 0.0), (-3.0, 12.0, 0.0)],
         tex=((0.0, 0.0), (3.0, 0.0), (3.0, 7.5), (0.0, 7.5)))


@scene(width=128, height=128)
def mipmap_tilted_patterned(gl):
    """Patterned levels on a tilted, turned plane, magnification GL_LINEAR: filtering
    inside and between levels (8-bit path), magnified near the eye."""
    _four_filters(gl, 128, 128, gl.GL_LINEAR, True, _tilted_view)


@scene(width=128, height=128)
def mipmap_clamp_float_path(gl):
    """GL_CLAMP (llvmpipe's float path: float level blend) with linear and nearest mip
    filters and magnification GL_LINEAR, coordinates beyond [0, 1] on the tilted plane."""
    _four_filters(gl, 128, 128, gl.GL_LINEAR, True, lambda g: (
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_WRAP_S, g.GL_CLAMP),
        g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_WRAP_T, g.GL_CLAMP_TO_EDGE),
        g.glTexParameterfv(g.GL_TEXTURE_2D, g.GL_TEXTURE_BORDER_COLOR, [0.2, 0.9, 0.6, 1.0]),
        _tilted_view(g)))


def _non_square_levels():
    """A 32x8 texture: levels 16x4, 8x2, 4x1, 2x1, 1x1 (the short side stays 1)."""
    out, (w, h), k = [], (32, 8), 0
    while True:
        img = np.empty((h, w, 3), np.uint8)
        img[...] = LEVEL_COLORS[k]
        img[:, ::2] = np.array(LEVEL_COLORS[k]) // 2
        out.append(img)
        if w == 1 and h == 1:
            return out
        w, h, k = max(w // 2, 1), max(h // 2, 1), k + 1


@scene(width=128, height=96)
def mipmap_non_square_mag_min(gl):
    """A non-square mipmapped texture on a plane seen from close up to far away:
    magnified, then minified through every level (linear mip filter, the min filter
    differing from the magnification filter), and on a second quad rotated in the
    screen plane with GL_NEAREST_MIPMAP_LINEAR."""
    clear(gl)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glColor3f(1.0, 0.9, 0.8)
    perspective(gl, 55.0, 128.0 / 96.0, 0.2, 200.0)
    _mip_texture(gl, _non_square_levels(), gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_NEAREST)
    gl.glPushMatrix()
    gl.glTranslatef(-0.6, -0.5, -1.0)
    gl.glRotatef(-80.0, 1.0, 0.0, 0.0)
    quad(gl, [(-0.5, 0.0, 0.0), (0.5, 0.0, 0.0), (0.5, 60.0, 0.0), (-0.5, 60.0, 0.0)],
         tex=((0.0, 0.0), (1.0, 0.0), (1.0, 20.0), (0.0, 20.0)))
    gl.glPopMatrix()
    _mip_texture(gl, _non_square_levels(), gl.GL_NEAREST_MIPMAP_LINEAR, gl.GL_LINEAR)
    gl.glTranslatef(0.7, 0.0, -3.0)
    gl.glRotatef(35.0, 0.0, 0.0, 1.0)
    gl.glRotatef(-60.0, 1.0, 0.0, 0.0)
    quad(gl, [(-0.6, -1.0, 0.0), (0.6, -1.0, 0.0), (0.6, 1.5, 0.0), (-0.6, 1.5, 0.0)],
         tex=((0.0, 0.0), (6.0, 0.0), (6.0, 9.0), (0.0, 9.0)))


@scene(width=128, height=128)
def mipmap_level_range_lod(gl):
    """GL_TEXTURE_BASE_LEVEL / MAX_LEVEL (levels 1 .. 3 of the six), GL_TEXTURE_MIN_LOD /
    MAX_LOD, GL_TEXTURE_LOD_BIAS, and a MAX_LEVEL below BASE_LEVEL (incomplete: the quad
    keeps its colour), on mipmap.c's receding quad."""
    clear(gl)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glColor3f(0.9, 0.9, 0.9)
    images = _level_images(32)
    settings = [
        (gl.GL_LINEAR_MIPMAP_LINEAR, [(gl.GL_TEXTURE_BASE_LEVEL, 1), (gl.GL_TEXTURE_MAX_LEVEL, 3)]),
        (gl.GL_NEAREST_MIPMAP_LINEAR, [(gl.GL_TEXTURE_MIN_LOD, 0.7), (gl.GL_TEXTURE_MAX_LOD, 3.4)]),
        (gl.GL_LINEAR_MIPMAP_NEAREST, [(gl.GL_TEXTURE_LOD_BIAS, 1.3)]),
        (gl.GL_LINEAR_MIPMAP_LINEAR, [(gl.GL_TEXTURE_LOD_BIAS, -0.8), (gl.GL_TEXTURE_MIN_LOD, 1.5),
                                      (gl.GL_TEXTURE_MAX_LOD, 1.5)]),
    ]
    for k, (f, params) in enumerate(settings):
        gl.glViewport((k % 2) * 64, (k // 2) * 64, 64, 64)
        _mip_texture(gl, images, f, gl.GL_LINEAR)
        for pname, value in params:
            gl.glTexParameterf(gl.GL_TEXTURE_2D, pname, value)
        _redbook_view(gl)
    # levels 2 .. 1: incomplete, the unit is off
    gl.glViewport(40, 40, 48, 48)
    _mip_texture(gl, images, gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BASE_LEVEL, 2)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_LEVEL, 1)
    gl.glColor3f(0.3, 0.6, 0.3)
    ortho(gl)
    quad(gl, [(-0.5, -0.5, 0), (0.5, -0.5, 0), (0.5, 0.5, 0), (-0.5, 0.5, 0)])


# ---------------------------------------------------------------------------- gluBuild2DMipmaps
def _build(gl, img, fmt, typ, internal):
    """gluBuild2DMipmaps of ``img`` (h, w, c) in a new texture object."""
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    h, w = img.shape[:2]
    rc = glu(gl).gluBuild2DMipmaps(gl.GL_TEXTURE_2D, internal, w, h, fmt, typ, np.ascontiguousarray(img))
    assert rc == 0, rc
    return name


def _odd_images():
    """(image, format, type, internal format) of odd sizes, formats and types."""
    rng = np.random.default_rng(7)
    u8 = lambda h, w, c: rng.integers(0, 256, (h, w, c), dtype=np.uint8)   # noqa: E731
    return [
        (u8(13, 7, 3), "GL_RGB", "GL_UNSIGNED_BYTE", "GL_RGB"),
        (u8(9, 5, 4), "GL_RGBA", "GL_UNSIGNED_BYTE", "GL_RGBA"),
        (u8(3, 11, 1), "GL_LUMINANCE", "GL_UNSIGNED_BYTE", "GL_LUMINANCE"),
        (u8(16, 16, 3), "GL_RGB", "GL_UNSIGNED_BYTE", "GL_RGB"),
        (u8(6, 10, 2), "GL_LUMINANCE_ALPHA", "GL_UNSIGNED_BYTE", "GL_LUMINANCE_ALPHA"),
        (rng.random((7, 12, 3), dtype=np.float32), "GL_RGB", "GL_FLOAT", "GL_RGB"),
        (rng.integers(0, 65536, (5, 6, 4), dtype=np.uint16), "GL_RGBA", "GL_UNSIGNED_SHORT", "GL_RGBA"),
        (u8(1, 9, 3), "GL_RGB", "GL_UNSIGNED_BYTE", "GL_RGB"),
    ]


@scene(width=128, height=96)
def mipmap_glu_build_levels(gl):
    """Every level gluBuild2DMipmaps makes of odd-sized images (RGB, RGBA, luminance,
    luminance-alpha; unsigned byte, unsigned short and float; rescaled to the libGLU
    power of two, then halved), each shown texel for texel with GL_TEXTURE_BASE_LEVEL
    and GL_NEAREST: one row of levels per image."""
    clear(gl, depth=False)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 128, 0, 96, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    y = 1
    for img, fmt, typ, internal in _odd_images():
        name = _build(gl, img, getattr(gl, fmt), getattr(gl, typ), getattr(gl, internal))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        x, level, row_h = 1, 0, 0
        while True:
            w = gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, level, gl.GL_TEXTURE_WIDTH)
            h = gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, level, gl.GL_TEXTURE_HEIGHT)
            if not w:
                break
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BASE_LEVEL, level)
            quad(gl, [(x, y, 0), (x + w, y, 0), (x + w, y + h, 0), (x, y + h, 0)])
            x += w + 1
            row_h = max(row_h, h)
            level += 1
        gl.glDeleteTextures([name])
        y += row_h + 1


@scene(width=128, height=112)
def mipmap_glu_checker_plane_sphere(gl):
    """gluBuild2DMipmaps of a 64x64 checkerboard (the lecture's texture) with
    GL_LINEAR_MIPMAP_LINEAR on a receding floor and on a lit, textured sphere, and of a
    non-power-of-two 40x24 image (rescaled by libGLU) with GL_LINEAR_MIPMAP_NEAREST."""
    lit_view(gl, 128, 112, distance=4.0, fovy=50.0)
    light(gl, 0, position=(0.4, 0.8, 1.0, 0.0))
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    _build(gl, checker(64, 4), gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, gl.GL_RGBA)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
    gl.glPushMatrix()
    gl.glTranslatef(0.0, -1.0, 0.0)
    gl.glNormal3f(0.0, 1.0, 0.0)
    quad(gl, [(-3.0, 0.0, 1.5), (3.0, 0.0, 1.5), (3.0, 0.0, -30.0), (-3.0, 0.0, -30.0)],
         tex=((0.0, 0.0), (3.0, 0.0), (3.0, 16.0), (0.0, 16.0)), normal=(0.0, 1.0, 0.0))
    gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glTranslatef(-0.5, 0.4, 0.0)
    gl.glRotatef(-60.0, 1.0, 0.0, 0.0)
    textured_sphere(gl, 0.9, 24, 14, s_repeat=2.0)
    gl.glPopMatrix()
    y, x = np.mgrid[0:24, 0:40]
    img = np.stack([(x * 6) % 256, (y * 10) % 256, ((x + y) * 5) % 256], -1).astype(np.uint8)
    _build(gl, img, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, gl.GL_RGB)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_NEAREST)
    gl.glTranslatef(1.2, 0.5, -1.0)
    gl.glRotatef(-50.0, 1.0, 0.0, 0.0)
    quad(gl, [(-0.7, -0.7, 0.0), (0.7, -0.7, 0.0), (0.7, 0.7, 0.0), (-0.7, 0.7, 0.0)],
         tex=((0.0, 0.0), (5.0, 0.0), (5.0, 5.0), (0.0, 5.0)), normal=(0.0, 0.0, 1.0))
