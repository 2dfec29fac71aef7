"""Pixel buffer objects (GL 2.1) and occlusion queries (GL 1.5), as PyOpenGL programs use
them: images unpacked from a GL_PIXEL_UNPACK_BUFFER by glDrawPixels, glBitmap,
glPolygonStipple and glTexImage2D (offsets as ``ctypes.c_void_p``), a glReadPixels into a
GL_PIXEL_PACK_BUFFER drawn back from the same buffer, glMapBufferRange writes and
glCopyBufferSubData; and a picture drawn from occlusion query counts (each bar as long as
the samples of its object that passed), so a count that differs changes pixels.
"""
import ctypes

import numpy as np

from conformance.scenes import scene
from conformance.scenes._common import clear, ortho

W = H = 64


def _ramp_image(w, h):
    """An RGBA image of distinct, exactly representable colours."""
    y, x = np.mgrid[0:h, 0:w]
    img = np.stack([x * 255 // max(w - 1, 1), y * 255 // max(h - 1, 1), (x ^ y) * 37 % 256,
                    np.full_like(x, 255)], -1)
    return img.astype(np.uint8)


def _buffer(gl, target, data, usage=None):
    buf = gl.glGenBuffers(1)
    gl.glBindBuffer(target, buf)
    gl.glBufferData(target, data.nbytes, data, usage or gl.GL_STATIC_DRAW)
    return buf


@scene(width=W, height=H)
def pbo_unpack_drawpixels_bitmap_stipple(gl):
    """One unpack buffer holding a 12 x 10 RGBA image after 16 bytes, a bitmap and a
    polygon stipple: glDrawPixels with row length and skips, glDrawPixels zoomed x2,
    glBitmap twice (moving the raster position), then a stippled rectangle."""
    clear(gl, depth=False)
    ortho(gl, 0, W, 0, H)
    img = _ramp_image(12, 10)
    bits = np.array([0b11001010, 0b01110000] * 9, np.uint8)           # 12 x 9, 2 bytes a row
    stipple = np.tile(np.array([0xF0, 0x0F, 0xAA, 0x55], np.uint8), 32)
    data = np.concatenate([np.full(16, 7, np.uint8), img.ravel(), bits, stipple])
    pbo = _buffer(gl, gl.GL_PIXEL_UNPACK_BUFFER, data)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glWindowPos2i(2, 3)
    gl.glDrawPixels(12, 10, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, ctypes.c_void_p(16))
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 12)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 2)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 3)
    gl.glPixelZoom(2.0, 2.0)
    gl.glWindowPos2i(20, 4)
    gl.glDrawPixels(7, 6, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, ctypes.c_void_p(16))
    gl.glPixelZoom(1.0, 1.0)
    for p in (gl.GL_UNPACK_ROW_LENGTH, gl.GL_UNPACK_SKIP_ROWS, gl.GL_UNPACK_SKIP_PIXELS):
        gl.glPixelStorei(p, 0)
    gl.glColor3f(1.0, 0.9, 0.2)
    gl.glWindowPos2i(40, 40)
    off = 16 + img.nbytes
    gl.glBitmap(12, 9, 0, 0, 13, 2, ctypes.c_void_p(off))
    gl.glBitmap(12, 9, 0, 0, 0, 0, ctypes.c_void_p(off))
    gl.glPolygonStipple(ctypes.c_void_p(off + bits.nbytes))
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glColor3f(0.3, 0.8, 1.0)
    gl.glRectf(4, 30, 34, 60)
    gl.glDisable(gl.GL_POLYGON_STIPPLE)
    gl.glBindBuffer(gl.GL_PIXEL_UNPACK_BUFFER, 0)
    gl.glDeleteBuffers(1, [pbo])


@scene(width=W, height=H)
def pbo_readback_texture_map_range_copy(gl):
    """Triangles read into a pack buffer (glReadPixels at an offset, pack alignment 8 and
    row length), glCopyBufferSubData of the rows into a second buffer, a glMapBufferRange
    write over part of it, then both drawn back from the unpack binding and one used as
    a glTexImage2D source for a textured quad."""
    clear(gl, depth=False)
    ortho(gl, 0, W, 0, H)
    gl.glBegin(gl.GL_TRIANGLES)
    for (x, y), col in zip(((2, 2), (30, 6), (10, 28)), ((1, 0, 0), (0, 1, 0), (0, 0, 1))):
        gl.glColor3f(*col)
        gl.glVertex2f(x, y)
    gl.glEnd()
    w, h = 24, 20
    size = 64 + 32 * h * 4
    pack = _buffer(gl, gl.GL_PIXEL_PACK_BUFFER, np.zeros(size, np.uint8), gl.GL_STREAM_READ)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 8)
    gl.glPixelStorei(gl.GL_PACK_ROW_LENGTH, 32)
    gl.glReadPixels(2, 2, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, ctypes.c_void_p(64))
    gl.glPixelStorei(gl.GL_PACK_ROW_LENGTH, 0)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 4)
    gl.glBindBuffer(gl.GL_PIXEL_PACK_BUFFER, 0)
    copy = _buffer(gl, gl.GL_COPY_WRITE_BUFFER, np.zeros(size, np.uint8))
    gl.glBindBuffer(gl.GL_COPY_READ_BUFFER, pack)
    gl.glCopyBufferSubData(gl.GL_COPY_READ_BUFFER, gl.GL_COPY_WRITE_BUFFER, 64, 0, 32 * h * 4)
    addr = gl.glMapBufferRange(gl.GL_COPY_WRITE_BUFFER, 32 * 4 * 5, 32 * 4 * 3,
                               gl.GL_MAP_WRITE_BIT | gl.GL_MAP_FLUSH_EXPLICIT_BIT)
    stripe = (ctypes.c_ubyte * (32 * 4 * 3)).from_buffer_copy(bytes([255, 128, 0, 255]) * (32 * 3))
    ctypes.memmove(addr, stripe, len(stripe))
    gl.glFlushMappedBufferRange(gl.GL_COPY_WRITE_BUFFER, 0, 32 * 4 * 3)
    gl.glUnmapBuffer(gl.GL_COPY_WRITE_BUFFER)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 32)
    gl.glBindBuffer(gl.GL_PIXEL_UNPACK_BUFFER, pack)
    gl.glWindowPos2i(36, 2)
    gl.glDrawPixels(w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, ctypes.c_void_p(64))
    gl.glBindBuffer(gl.GL_PIXEL_UNPACK_BUFFER, copy)
    gl.glWindowPos2i(36, 30)
    gl.glDrawPixels(w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 32)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 16, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 0)
    gl.glBindBuffer(gl.GL_PIXEL_UNPACK_BUFFER, 0)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glBegin(gl.GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(2 + 30 * s, 32 + 30 * t)
    gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glDeleteTextures([tex])
    gl.glDeleteBuffers(2, [pack, copy])


def _samples(gl, draw):
    q = int(gl.glGenQueries(1)[0])
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, q)
    draw()
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    n = int(gl.glGetQueryObjectuiv(q, gl.GL_QUERY_RESULT))
    gl.glDeleteQueries(1, [q])
    return n


@scene(width=W, height=H)
def occlusion_query_bars(gl):
    """An occluder, then six objects behind and in front of it -- a triangle, a wide
    line, points, a bitmap, a glDrawPixels image and a glCopyPixels -- each inside an
    occlusion query with depth writes off; each object's count is then drawn as a bar
    (two bars, n mod 61 and n // 61), so the counts are compared pixel by pixel."""
    clear(gl)
    ortho(gl, 0, W, 0, H, -1, 1)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glColor3f(0.4, 0.4, 0.4)
    gl.glRectf(10, 20, 40, 50)               # (at z = 0)
    gl.glDepthMask(gl.GL_FALSE)
    gl.glColorMask(False, False, False, False)
    img = _ramp_image(9, 7)
    bits = np.array([0b10110110, 0b10000000] * 8, np.uint8)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)

    def tri():
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex3f(2, 22, 0.5)
        gl.glVertex3f(50, 30, -0.5)
        gl.glVertex3f(20, 60, 0.2)
        gl.glEnd()

    def line():
        gl.glLineWidth(3.0)
        gl.glBegin(gl.GL_LINES)
        gl.glVertex3f(0, 35, 0.5)
        gl.glVertex3f(60, 40, -0.8)
        gl.glEnd()

    def points():
        gl.glPointSize(4.0)
        gl.glBegin(gl.GL_POINTS)
        for k in range(8):
            gl.glVertex3f(6 + 7 * k, 45 - 2 * k, 0.9 - 0.25 * k)
        gl.glEnd()

    def bitmap():
        gl.glRasterPos3f(30, 44, 0.3)
        gl.glBitmap(9, 8, 0, 0, 0, 0, bits)

    def pixels():
        gl.glRasterPos3f(36, 18, -0.3)
        gl.glDrawPixels(9, 7, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)

    def copy():
        gl.glRasterPos3f(5, 40, 0.1)
        gl.glCopyPixels(12, 22, 10, 12, gl.GL_COLOR)
    counts = [_samples(gl, f) for f in (tri, line, points, bitmap, pixels, copy)]
    gl.glColorMask(True, True, True, True)
    gl.glDepthMask(gl.GL_TRUE)
    gl.glDisable(gl.GL_DEPTH_TEST)
    for k, n in enumerate(counts):      # n as two bars: n mod 61 + 1 and n // 61 + 1 pixels
        gl.glColor3f(1.0, 0.2 + 0.13 * k, 0.1)
        gl.glRectf(1, 1 + 2 * k, 2 + n % 61, 2 + 2 * k)
        gl.glRectf(1, 52 + 2 * k, 2 + n // 61, 53 + 2 * k)
