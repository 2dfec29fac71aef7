"""Pixel rectangles: glRasterPos / glWindowPos, glBitmap and glDrawPixels, with the
unpack state, the raster position's transform, clipping and lighting, pixel zoom and the
per-fragment operations that apply to them."""
import numpy as np

from conformance.scenes import scene
from conformance.scenes._common import clear, frustum, light, material, pixel_ortho

W = H = 64
RNG_SEED = 7


def _pattern(width, height, seed, align=1):
    """A bitmap of ``width`` x ``height`` bits, rows padded to ``align`` bytes."""
    rng = np.random.default_rng(seed)
    row = -(-((width + 7) // 8) // align) * align
    return rng.integers(0, 256, size=row * height, dtype=np.uint8)


def _glyph_grid(gl, xorigs, yorigs, positions):
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    k = 0
    for (x, y) in positions:
        gl.glColor3f(0.2 + 0.1 * (k % 7), 1.0 - 0.08 * (k % 9), 0.3 + 0.05 * (k % 5))
        gl.glRasterPos2f(x, y)
        xo, yo = xorigs[k % len(xorigs)], yorigs[k % len(yorigs)]
        gl.glBitmap(7, 6, xo, yo, 0.0, 0.0, _pattern(7, 6, k))
        k += 1


@scene(width=W, height=H)
def bitmap_origins_and_ties(gl):
    """Bitmaps at fractional raster positions and origins: ifloor(x + 1e-4 - xorig)."""
    clear(gl, depth=False)
    pixel_ortho(gl, W, H)
    fracs = (0.0, 0.25, 0.5, 0.99995, 0.99999, 0.7)
    pos = [(2 + 10 * i + fracs[i], 2 + 10 * j + fracs[j]) for i in range(6) for j in range(6)]
    _glyph_grid(gl, (0.0, 0.5, 1.0, -0.75, 0.00005, 2.25), (0.0, -0.5, 0.25, 1.0), pos)


@scene(width=W, height=H)
def bitmap_advance_string(gl):
    """A run of glyphs drawn with one glRasterPos and the advances (fractional too),
    including a newline-like negative move, glWindowPos and a colour change mid-run."""
    clear(gl, depth=False)
    pixel_ortho(gl, W, H)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glColor3f(1.0, 0.9, 0.2)
    gl.glRasterPos2i(1, 50)
    for k in range(9):
        gl.glBitmap(6, 9, 0.0, 2.0, 6.5, 0.0, _pattern(6, 9, 100 + k))
    gl.glBitmap(0, 0, 0.0, 0.0, -58.5, -12.0, None)     # back to the line start, down
    for k in range(9):
        if k == 4:
            gl.glColor3f(0.2, 0.8, 1.0)                  # no effect until the next RasterPos
        gl.glBitmap(6, 9, 0.0, 2.0, 6.0, 0.25, _pattern(6, 9, 200 + k))
    gl.glColor3f(0.9, 0.3, 0.6)
    gl.glWindowPos2f(3.6, 10.4)
    for k in range(6):
        gl.glBitmap(9, 7, 0.5, 0.0, 10.0, 0.0, _pattern(9, 7, 300 + k))


@scene(width=W, height=H)
def bitmap_unpack_modes(gl):
    """GL_UNPACK_ALIGNMENT 1/2/4/8, LSB_FIRST, ROW_LENGTH, SKIP_PIXELS, SKIP_ROWS."""
    clear(gl, depth=False)
    pixel_ortho(gl, W, H)
    cases = [dict(align=1), dict(align=2), dict(align=4), dict(align=8), dict(align=1, lsb=1),
             dict(align=4, lsb=1), dict(align=1, row=19), dict(align=2, row=13, skip_pixels=5),
             dict(align=4, skip_rows=3), dict(align=1, skip_pixels=11, skip_rows=2, lsb=1),
             dict(align=8, row=21, skip_pixels=3, skip_rows=1), dict(align=2, lsb=1, row=10)]
    for k, cs in enumerate(cases):
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, cs["align"])
        gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, cs.get("lsb", 0))
        gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, cs.get("row", 0))
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, cs.get("skip_pixels", 0))
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, cs.get("skip_rows", 0))
        gl.glColor3f(0.3 + 0.05 * k, 0.9 - 0.05 * k, 0.5)
        gl.glRasterPos2i(2 + 15 * (k % 4), 2 + 20 * (k // 4))
        gl.glBitmap(11, 14, 0.0, 0.0, 0.0, 0.0, _pattern(24, 20, 400 + k, 8))
    for pname in (gl.GL_UNPACK_LSB_FIRST, gl.GL_UNPACK_ROW_LENGTH, gl.GL_UNPACK_SKIP_PIXELS,
                  gl.GL_UNPACK_SKIP_ROWS):
        gl.glPixelStorei(pname, 0)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)


@scene(width=W, height=H)
def bitmap_clipping_and_validity(gl):
    """A raster position outside the view volume is invalid: glBitmap draws nothing and
    does not move it; a valid one near the edge draws a bitmap partly off the window;
    glWindowPos is always valid, even off the window."""
    clear(gl, depth=False)
    pixel_ortho(gl, W, H)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    bits = _pattern(16, 16, 500)
    gl.glColor3f(1.0, 0.4, 0.1)
    gl.glRasterPos2f(60.0, 60.0)
    gl.glBitmap(16, 16, 0.0, 0.0, 10.0, 0.0, bits)    # partly outside on the right/top
    gl.glBitmap(16, 16, 0.0, 0.0, 0.0, 0.0, bits)     # raster x = 70: still valid
    gl.glRasterPos2f(-0.5, 30.0)                       # outside: invalid
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glBitmap(16, 16, 0.0, 0.0, 20.0, 0.0, bits)
    gl.glRasterPos2f(64.0, 20.0)                       # x == w: inside (inclusive)
    gl.glBitmap(16, 16, 20.0, 0.0, 0.0, 0.0, bits)
    gl.glRasterPos3f(20.0, 20.0, 1.5)                  # beyond far: invalid
    gl.glBitmap(16, 16, 0.0, 0.0, 0.0, 0.0, bits)
    gl.glColor3f(0.3, 0.6, 1.0)
    gl.glWindowPos2i(-6, -5)
    gl.glBitmap(16, 16, 0.0, 0.0, 0.0, 0.0, bits)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(30, 30, 9, 7)
    gl.glWindowPos2i(27, 28)
    gl.glBitmap(16, 16, 0.0, 0.0, 0.0, 0.0, _pattern(16, 16, 501))
    gl.glDisable(gl.GL_SCISSOR_TEST)


@scene(width=W, height=H)
def bitmap_depth_blend_alpha(gl):
    """Bitmaps go through the depth test at the raster z (and write it), blending with the
    raster colour's alpha, the alpha test and the colour mask."""
    clear(gl)
    pixel_ortho(gl, W, H)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(0.4, 0.4, 0.4)
    for x, y in ((8, 8), (56, 8), (56, 56), (8, 56)):
        gl.glVertex3f(x, y, 0.0)               # window z 0.5
    gl.glEnd()
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    bits = _pattern(20, 20, 600)
    gl.glColor3f(1.0, 0.2, 0.2)
    gl.glRasterPos3f(4.0, 4.0, 0.5)            # in front (window z 0.25)
    gl.glBitmap(20, 20, 0.0, 0.0, 0.0, 0.0, bits)
    gl.glColor3f(0.2, 1.0, 0.2)
    gl.glRasterPos3f(40.0, 4.0, -0.5)          # behind (window z 0.75)
    gl.glBitmap(20, 20, 0.0, 0.0, 0.0, 0.0, bits)
    gl.glDepthFunc(gl.GL_EQUAL)
    gl.glColor3f(0.2, 0.2, 1.0)
    gl.glRasterPos3f(40.0, 40.0, 0.0)          # equal to the quad: passes
    gl.glBitmap(20, 20, 0.0, 0.0, 0.0, 0.0, bits)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glColor4f(1.0, 1.0, 0.0, 0.37)
    gl.glRasterPos3f(4.0, 40.0, 0.9)
    gl.glBitmap(20, 20, 0.0, 0.0, 0.0, 0.0, bits)
    gl.glDisable(gl.GL_BLEND)
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GREATER, 0.5)
    gl.glColor4f(1.0, 0.0, 1.0, 0.4)           # rejected
    gl.glRasterPos3f(24.0, 24.0, 0.95)
    gl.glBitmap(20, 20, 0.0, 0.0, 0.0, 0.0, bits)
    gl.glDisable(gl.GL_ALPHA_TEST)
    gl.glColorMask(True, False, True, True)
    gl.glColor4f(0.8, 0.8, 0.8, 1.0)
    gl.glRasterPos3f(24.0, 2.0, 0.95)
    gl.glBitmap(20, 10, 0.0, 0.0, 0.0, 0.0, bits)
    gl.glColorMask(True, True, True, True)
    # the depth written by the red bitmap hides this quad where its bits were set
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(0.0, 0.8, 0.8)
    for x, y in ((2, 2), (30, 2), (30, 30), (2, 30)):
        gl.glVertex3f(x, y, 0.2)
    gl.glEnd()


def _lit_raster_scene(gl, setup):
    clear(gl)
    frustum(gl, -0.6, 0.6, -0.6, 0.6, 1.0, 10.0)
    gl.glTranslatef(0.1, -0.05, -3.0)
    gl.glRotatef(23.0, 0.3, 1.0, 0.2)
    gl.glEnable(gl.GL_LIGHTING)
    setup(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    bits = np.full(4 * 5, 0xff, np.uint8)        # 5x5 solid blocks
    k = 0
    for i in range(7):
        for j in range(7):
            x, y = -0.9 + 0.3 * i, -0.9 + 0.3 * j
            z = 0.25 * np.sin(1.7 * i + 0.9 * j)
            n = (np.sin(0.8 * i), np.cos(0.6 * j), 0.7 + 0.2 * np.sin(i * j))
            gl.glNormal3f(*n)
            gl.glColor4f(0.3 + 0.1 * (k % 7), 0.8 - 0.1 * (k % 5), 0.5, 0.9)
            gl.glRasterPos3f(x, y, z)
            gl.glBitmap(5, 5, 2.0, 2.0, 0.0, 0.0, bits)
            k += 1


@scene(width=W, height=H)
def rasterpos_lit_directional(gl):
    """The raster colour is lit like a vertex (Mesa's shade_rastpos on the CPU: powf)."""
    def setup(gl):
        light(gl, 0, position=(0.4, 0.7, 1.0, 0.0), diffuse=(0.9, 0.8, 0.7, 1.0),
              specular=(1.0, 1.0, 1.0, 1.0), ambient=(0.1, 0.1, 0.15, 1.0))
        material(gl, ambient=(0.3, 0.2, 0.2, 1.0), diffuse=(0.7, 0.5, 0.3, 0.8),
                 specular=(0.8, 0.8, 0.8, 1.0), shininess=37.3)
    _lit_raster_scene(gl, setup)


@scene(width=W, height=H)
def rasterpos_lit_spot_local(gl):
    """Positional attenuated spot light, local viewer, colour material, two lights."""
    def setup(gl):
        light(gl, 0, position=(0.5, 0.5, 2.0, 1.0), diffuse=(1.0, 0.9, 0.6, 1.0),
              specular=(0.9, 0.9, 0.9, 1.0), spot_direction=(-0.2, -0.2, -1.0),
              spot_cutoff=40.0, spot_exponent=3.5, linear_attenuation=0.2)
        light(gl, 1, position=(-1.0, 0.3, 0.5, 0.0), diffuse=(0.2, 0.3, 0.8, 1.0),
              specular=(0.3, 0.3, 0.3, 1.0))
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
        material(gl, specular=(0.6, 0.6, 0.6, 1.0), shininess=12.0, emission=(0.05, 0.0, 0.05, 1.0))
        gl.glColorMaterial(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
    _lit_raster_scene(gl, setup)


@scene(width=W, height=H)
def rasterpos_perspective_unlit(gl):
    """Raster positions through a perspective projection (P * (MV * v)), unlit colours,
    raster positions behind the eye / beyond near are invalid, user clip plane."""
    clear(gl)
    frustum(gl, -0.5, 0.45, -0.4, 0.55, 1.0, 6.0)
    gl.glTranslatef(-0.13, 0.07, -2.5)
    gl.glRotatef(31.0, 1.0, 0.4, 0.1)
    gl.glScalef(1.1, 0.9, 1.2)
    eq = np.array([0.3, -1.0, 0.0, 0.6], np.float64)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, eq)
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    bits = _pattern(3, 3, 700)
    rng = np.random.default_rng(RNG_SEED)
    for k in range(160):
        x, y, z = rng.uniform(-1.2, 1.2, 3)
        gl.glColor3f(*rng.uniform(0.2, 1.0, 3))
        gl.glRasterPos3f(x, y, z)
        gl.glBitmap(3, 3, 1.0, 1.0, 0.0, 0.0, bits)
    gl.glDisable(gl.GL_CLIP_PLANE0)


def _image(w, h, comps, seed, dtype=np.uint8):
    rng = np.random.default_rng(seed)
    if dtype == np.uint8:
        return rng.integers(0, 256, size=(h, w, comps), dtype=np.uint8)
    return rng.uniform(-0.2, 1.2, size=(h, w, comps)).astype(np.float32)


@scene(width=W, height=H)
def drawpixels_formats(gl):
    """RGBA/RGB/LUMINANCE as unsigned bytes and floats (out-of-range floats clamp),
    GL_UNPACK_ALIGNMENT 4 with rows that need padding, fractional raster positions
    (lroundf)."""
    clear(gl, depth=False)
    pixel_ortho(gl, W, H)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glRasterPos2f(1.5, 1.49)
    gl.glDrawPixels(13, 11, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _image(13, 11, 4, 1))
    gl.glRasterPos2f(17.4, 2.5)
    gl.glDrawPixels(13, 11, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, _image(13, 11, 3, 2))
    gl.glRasterPos2f(33.0, 2.0)
    gl.glDrawPixels(13, 11, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, _image(13, 11, 1, 3))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)   # 13*3 bytes rows padded to 40
    gl.glRasterPos2i(48, 2)
    data = np.zeros(40 * 11, np.uint8)
    data[:] = np.random.default_rng(4).integers(0, 256, size=data.size)
    gl.glDrawPixels(13, 11, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data)
    gl.glRasterPos2i(2, 20)
    gl.glDrawPixels(13, 11, gl.GL_RGBA, gl.GL_FLOAT, _image(13, 11, 4, 5, np.float32))
    gl.glRasterPos2i(18, 20)
    gl.glDrawPixels(13, 11, gl.GL_RGB, gl.GL_FLOAT, _image(13, 11, 3, 6, np.float32))
    gl.glRasterPos2i(34, 20)
    gl.glDrawPixels(13, 11, gl.GL_LUMINANCE, gl.GL_FLOAT, _image(13, 11, 1, 7, np.float32))
    # every unorm8 tie (k + 0.5) / 255 as a float pixel: round half to even
    ties = ((np.arange(256, dtype=np.float64) + 0.5) / 255.0).astype(np.float32)
    gl.glRasterPos2i(0, 36)
    gl.glDrawPixels(16, 16, gl.GL_LUMINANCE, gl.GL_FLOAT, ties.reshape(16, 16))
    gl.glRasterPos2i(20, 36)
    rgba = np.stack([ties, ties[::-1], np.roll(ties, 77), np.full(256, 0.5, np.float32)], -1)
    gl.glDrawPixels(16, 16, gl.GL_RGBA, gl.GL_FLOAT, rgba.reshape(16, 16, 4))
    gl.glWindowPos2i(56, 58)                        # partly off the window
    gl.glDrawPixels(13, 11, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _image(13, 11, 4, 8))


@scene(width=W, height=H)
def drawpixels_zoom_and_fragment_ops(gl):
    """glPixelZoom 2, 3x1, -1 (mirrored), with the depth test at the raster z, blending,
    the scissor test and an invalid raster position."""
    clear(gl)
    pixel_ortho(gl, W, H)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(0.3, 0.3, 0.35)
    for x, y in ((20, 20), (44, 20), (44, 44), (20, 44)):
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()
    img = _image(9, 7, 4, 10)
    gl.glPixelZoom(2.0, 2.0)
    gl.glRasterPos3f(2.0, 2.0, -0.5)           # behind the quad
    gl.glDrawPixels(9, 7, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glPixelZoom(3.0, 1.0)
    gl.glRasterPos3f(30.0, 30.0, 0.5)          # in front
    gl.glDrawPixels(9, 7, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glPixelZoom(-1.0, -1.0)
    gl.glRasterPos3f(60.0, 16.0, 0.5)
    gl.glDrawPixels(9, 7, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glPixelZoom(1.0, 1.0)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glRasterPos3f(14.0, 40.0, 0.9)
    gl.glDrawPixels(9, 7, gl.GL_RGBA, gl.GL_FLOAT, _image(9, 7, 4, 11, np.float32))
    gl.glDisable(gl.GL_BLEND)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(4, 52, 5, 4)
    gl.glRasterPos3f(2.0, 50.0, 0.9)
    gl.glDrawPixels(9, 7, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glRasterPos3f(-3.0, 50.0, 0.9)          # invalid: nothing
    gl.glDrawPixels(9, 7, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)


@scene(width=W, height=H)
def bitmap_cache_overlap_and_deferred(gl):
    """Mesa's bitmap cache: overlapping bitmaps of one run are merged (blended once),
    and the run is drawn later with the state of the last glBitmap call, here after
    the depth test and blending were changed and geometry is drawn."""
    clear(gl)
    pixel_ortho(gl, W, H)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE)
    gl.glColor4f(0.6, 0.3, 0.2, 0.5)
    gl.glRasterPos2i(4, 4)
    for k in range(8):                               # each overlaps the previous by 5 columns
        gl.glBitmap(12, 12, 0.0, 0.0, 7.0, 1.0, _pattern(12, 12, 800 + k))
    gl.glDisable(gl.GL_BLEND)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glColor3f(0.9, 0.9, 0.2)
    gl.glRasterPos3f(6.0, 40.0, 0.8)                 # "HUD text" drawn without depth test...
    for k in range(6):
        gl.glBitmap(8, 13, 0.0, 0.0, 8.0, 0.0, _pattern(8, 13, 900 + k))
    gl.glEnable(gl.GL_DEPTH_TEST)                    # ... then the scene with it on
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.2, 0.5, 0.9)
    gl.glVertex3f(2.0, 30.0, 0.5)
    gl.glVertex3f(60.0, 34.0, 0.5)
    gl.glVertex3f(30.0, 62.0, 0.5)
    gl.glEnd()


@scene(width=W, height=H)
def copypixels_image_c(gl):
    """glCopyPixels (Red Book image.c): a drawn pattern copied to the raster position,
    overlapping itself, zoomed 2 and -1, through blending and the depth test, partly from
    outside the window (those source pixels are not drawn), in a display list, with an
    invalid raster position."""
    clear(gl)
    pixel_ortho(gl, W, H)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glRasterPos2i(1, 1)
    gl.glDrawPixels(13, 11, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _image(13, 11, 4, 21))
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.9, 0.2, 0.1)
    gl.glVertex3f(2, 14, 0.2)
    gl.glColor3f(0.1, 0.9, 0.3)
    gl.glVertex3f(20, 15, -0.3)
    gl.glColor3f(0.2, 0.3, 0.9)
    gl.glVertex3f(9, 28, 0.0)
    gl.glEnd()
    gl.glRasterPos2i(20, 2)
    gl.glCopyPixels(0, 0, 22, 30, gl.GL_COLOR)
    gl.glRasterPos2i(5, 6)                      # overlapping its own source
    gl.glCopyPixels(1, 1, 10, 8, gl.GL_COLOR)
    gl.glPixelZoom(2.0, 2.0)
    gl.glRasterPos2i(42, 2)
    gl.glCopyPixels(2, 14, 10, 10, gl.GL_COLOR)
    gl.glPixelZoom(-1.0, -1.0)
    gl.glRasterPos2i(40, 60)
    gl.glCopyPixels(0, 0, 18, 26, gl.GL_COLOR)
    gl.glPixelZoom(1.0, 1.0)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glRasterPos3f(2.0, 34.0, 0.5)
    gl.glCopyPixels(1, 1, 13, 11, gl.GL_COLOR)
    gl.glDisable(gl.GL_BLEND)
    gl.glRasterPos3f(10.0, 40.0, -0.9)          # in front of nothing: depth test passes
    gl.glCopyPixels(-6, 50, 20, 20, gl.GL_COLOR)   # partly outside the window
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glCopyPixels(20, 2, 8, 8, gl.GL_COLOR)
    gl.glEndList()
    gl.glRasterPos2i(54, 40)
    gl.glCallList(lst)
    gl.glRasterPos3f(-3.0, 50.0, 0.9)          # invalid: nothing
    gl.glCopyPixels(0, 0, 20, 20, gl.GL_COLOR)


@scene(width=W, height=H)
def copypixels_outside_blit(gl):
    """glCopyPixels with no per-fragment operation (Mesa blits): a source partly outside
    the window is clipped, and the scissor applies."""
    clear(gl, depth=False)
    pixel_ortho(gl, W, H)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glRasterPos2i(0, 0)
    gl.glDrawPixels(20, 20, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _image(20, 20, 4, 31))
    gl.glRasterPos2i(30, 30)
    gl.glCopyPixels(-8, -5, 20, 20, gl.GL_COLOR)
    gl.glRasterPos2i(50, 2)
    gl.glCopyPixels(56, 0, 12, 12, gl.GL_COLOR)    # the right part lies outside
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(5, 40, 8, 30)
    gl.glRasterPos2i(2, 40)
    gl.glCopyPixels(0, 0, 20, 20, gl.GL_COLOR)


def _window_quad(gl, x0, y0, x1, y1, z):
    """A quad (x0, y0) .. (x1, y1) at depth z, counter-clockwise from its lower left."""
    gl.glBegin(gl.GL_QUADS)
    for vx, vy in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        gl.glVertex3f(vx, vy, z)
    gl.glEnd()


@scene(width=W, height=H)
def copypixels_depth(gl):
    """glCopyPixels(GL_DEPTH): fragments of the raster colour at the source's depth, through
    the depth test.  Sixteen quads of different constant depths are copied, then the same
    quads are drawn again over the copies with GL_EQUAL: they show only where the copied
    depth is exactly the quad's (the Z24 -> z -> Z24 round trip).  A sloped triangle's
    depth is copied too, then overdrawn by a mid-depth quad with GL_LESS."""
    clear(gl)
    pixel_ortho(gl, W, H)
    depths = [-0.93 + 0.121 * k + 0.0007 * k * k for k in range(16)]
    for k, z in enumerate(depths):
        x, y = 4 * (k % 8), 4 * (k // 8)
        gl.glColor3f(0.1 + 0.05 * k, 0.2, 0.3)
        gl.glBegin(gl.GL_QUADS)
        for vx, vy in ((x, y), (x + 4, y), (x + 4, y + 4), (x, y + 4)):
            gl.glVertex3f(vx, vy, z)
        gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.8, 0.8, 0.2)
    gl.glVertex3f(0, 10, -0.9)
    gl.glVertex3f(30, 12, 0.7)
    gl.glVertex3f(6, 30, 0.1)
    gl.glEnd()
    gl.glColor3f(1.0, 0.0, 0.5)               # the raster colour of the depth fragments
    gl.glRasterPos3f(34.0, 2.0, 0.0)
    gl.glCopyPixels(0, 0, 32, 8, gl.GL_DEPTH)
    gl.glRasterPos3f(34.0, 12.0, 0.0)
    gl.glCopyPixels(0, 10, 30, 20, gl.GL_DEPTH)
    gl.glDepthFunc(gl.GL_EQUAL)
    for k, z in enumerate(depths):
        x, y = 34 + 4 * (k % 8), 2 + 4 * (k // 8)
        gl.glColor3f(0.2, 0.9, 0.1 + 0.05 * k)
        gl.glBegin(gl.GL_QUADS)
        for vx, vy in ((x, y), (x + 4, y), (x + 4, y + 4), (x, y + 4)):
            gl.glVertex3f(vx, vy, z)
        gl.glEnd()
    gl.glDepthFunc(gl.GL_LESS)
    gl.glColor3f(0.3, 0.6, 1.0)
    _window_quad(gl, 34, 12, 64, 32, 0.05)
    gl.glDisable(gl.GL_DEPTH_TEST)            # no depth test: only the colour is drawn
    gl.glRasterPos2i(2, 40)
    gl.glCopyPixels(0, 0, 20, 12, gl.GL_DEPTH)


def _texel_codes(w, h):
    """An RGBA image whose texel (col, row) reads R = 20 col, G = 20 row: a pixel showing
    the wrong texel (one column or row off) changes colour."""
    img = np.zeros((h, w, 4), np.uint8)
    img[:, :, 0] = 20 * np.arange(w)[None, :]
    img[:, :, 1] = 20 * np.arange(h)[:, None]
    img[:, :, 2] = 128
    img[:, :, 3] = 255
    return img


# (raster x, y, zoom x, y): non-integer zooms whose pixel centres fall on texel edges
# (1.25, 0.75, 0.5, 1.5 ...: llvmpipe's two triangles round them differently), shrinking
# (0.3), mirrored, a quad end on a pixel centre (10 rows x 0.45 = 4.5), a quad past the
# window's edges (clipped by the draw module: other triangles, other planes)
_FRACTIONAL_ZOOMS = ((2.0, 2.0, 1.25, 0.75), (20.0, 2.0, 1.5, 2.5), (50.0, 3.0, 0.5, 0.3),
                     (70.0, 2.0, 0.75, 1.5), (40.0, 60.0, -1.5, -1.25), (60.0, 40.0, 1.7, 1.1),
                     (2.4, 40.0, 2.2, 1.9), (84.0, 80.0, 1.5, 1.25), (30.0, 86.0, 0.9, 0.45),
                     (94.6, 20.0, -0.6, 1.33), (3.0, 94.0, 1.1, -0.7))


@scene(width=96, height=96)
def drawpixels_fractional_zoom(gl):
    """glDrawPixels zoomed by non-integer factors: each pixel takes the texel llvmpipe's
    textured quad (two triangles, float texture-coordinate planes) samples, which is not
    floor((p + 0.5 - x) / zoom) where a pixel centre falls on a texel edge.  Then through
    the scissor and blending (the same texels)."""
    clear(gl, depth=False)
    pixel_ortho(gl, 96, 96)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    img = _texel_codes(12, 10)
    for x, y, zx, zy in _FRACTIONAL_ZOOMS:
        gl.glRasterPos2f(x, y)
        gl.glPixelZoom(zx, zy)
        gl.glDrawPixels(12, 10, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(62, 60, 13, 9)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glRasterPos2i(58, 58)
    gl.glPixelZoom(1.25, 1.75)
    gl.glDrawPixels(12, 10, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img // 2)
    gl.glPixelZoom(1.0, 1.0)


@scene(width=96, height=96)
def copypixels_fractional_zoom(gl):
    """glCopyPixels zoomed by non-integer factors (its quad samples a copy of the window
    rows, top row first: texture coordinates the other way up from glDrawPixels', so other
    ties), one through blending, one of a source partly outside the window."""
    clear(gl, depth=False)
    pixel_ortho(gl, 96, 96)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glRasterPos2i(0, 0)
    gl.glDrawPixels(12, 10, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _texel_codes(12, 10))
    for x, y, zx, zy in _FRACTIONAL_ZOOMS[:-1]:
        gl.glRasterPos2f(x + (14.0 if x < 14 and y < 14 else 0.0), y)
        gl.glPixelZoom(zx, zy)
        gl.glCopyPixels(0, 0, 12, 10, gl.GL_COLOR)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glRasterPos2i(60, 60)
    gl.glPixelZoom(0.75, 1.25)
    gl.glCopyPixels(0, 0, 12, 10, gl.GL_COLOR)
    gl.glDisable(gl.GL_BLEND)
    gl.glRasterPos2i(76, 2)
    gl.glPixelZoom(1.5, 0.5)
    gl.glCopyPixels(-4, -3, 12, 10, gl.GL_COLOR)       # partly below / left of the window
    gl.glPixelZoom(1.0, 1.0)


@scene(width=96, height=96)
def drawpixels_fractional_zoom_depth(gl):
    """glDrawPixels(GL_DEPTH_COMPONENT) and glCopyPixels(GL_DEPTH) zoomed by non-integer
    factors (the same quad as colour images), shown by a quad at z = 0 drawn with GL_LESS
    over a depth checkerboard: one texel off flips the square a pixel shows."""
    clear(gl)
    pixel_ortho(gl, 96, 96)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glDepthFunc(gl.GL_ALWAYS)
    gl.glColor3f(0.9, 0.4, 0.1)                      # the depth fragments' colour
    checker = np.where((np.arange(12)[None, :] + np.arange(10)[:, None]) % 2, 0.3, 0.7).astype(np.float32)
    for x, y, zx, zy in _FRACTIONAL_ZOOMS[:6]:
        gl.glRasterPos2f(x, y)
        gl.glPixelZoom(zx, zy)
        gl.glDrawPixels(12, 10, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, checker)
    gl.glPixelZoom(1.0, 1.0)
    gl.glRasterPos2i(0, 30)
    gl.glDrawPixels(12, 10, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, checker)
    for x, y, zx, zy in _FRACTIONAL_ZOOMS[6:9]:
        gl.glRasterPos2f(x, y)
        gl.glPixelZoom(zx, zy)
        gl.glCopyPixels(0, 30, 12, 10, gl.GL_DEPTH)
    gl.glPixelZoom(1.0, 1.0)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glColor3f(0.2, 0.6, 1.0)
    _window_quad(gl, 0, 0, 96, 96, 0.0)
