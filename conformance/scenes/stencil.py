"""The stencil buffer (GL 1.5 4.1.5): glClearStencil and masked, scissored clears,
glStencilFunc (every compare, reference and value mask), glStencilOp (every op on the
stencil-fail, depth-fail and depth-pass paths, with and without the depth test),
glStencilMask, and the stencil test on triangles, lines, points, glBitmap and
glDrawPixels fragments.

The stencil values are made visible through colour: ``_show_stencil`` adds, for each of
the 8 bits, 2^b / 255 to the red channel of the pixels whose stencil has that bit (a
full-window quad per bit with glStencilFunc(GL_EQUAL, 2^b, 2^b) and additive blending),
so a pixel's red byte is its stencil value; the other channels keep the colours the
stencil-tested draws wrote."""
import numpy as np

from conformance.scenes import scene
from conformance.scenes._common import frustum, light, material, ortho, pixel_ortho
from conformance.scenes._geometry import draw_grid, draw_sphere

W = H = 96


def _quad(gl, x0, y0, x1, y1, z=0.0):
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def _show_stencil(gl, width, height):
    """Red = the stencil value (exact: additive blending of k/255 adds k)."""
    gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    gl.glColorMask(True, False, False, False)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    pixel_ortho(gl, width, height)
    for b in range(8):
        gl.glStencilFunc(gl.GL_EQUAL, 1 << b, 1 << b)
        gl.glColor3f((1 << b) / 255.0, 0.0, 0.0)
        _quad(gl, 0, 0, width, height)
    gl.glPopAttrib()


def _clear_red(gl):
    gl.glClearColor(0.0, 0.3, 0.45, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)


@scene(width=W, height=H)
def stencil_ops_depth(gl):
    """Eight columns, one stencil op each (KEEP, ZERO, REPLACE, INCR, DECR, INVERT,
    INCR_WRAP, DECR_WRAP), applied by three overlapping bands on the sfail, zfail and
    zpass paths against a depth-written block; stencil cleared to 0x5A, then 0xA3 through
    glStencilMask(0x0F) in a scissor box; the last band has its own write mask."""
    _clear_red(gl)
    gl.glClearStencil(0x5A)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(10, 30, 70, 40)
    gl.glStencilMask(0x0F)
    gl.glClearStencil(0xA3)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glStencilMask(0xFF)
    pixel_ortho(gl, W, H)
    gl.glColorMask(False, True, True, True)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glColor4f(0.0, 0.5, 0.5, 1.0)
    _quad(gl, 0, 40, W, 70, -0.5)          # the depth block (window z 0.75): band 2 behind it
    gl.glEnable(gl.GL_STENCIL_TEST)
    ops = (gl.GL_KEEP, gl.GL_ZERO, gl.GL_REPLACE, gl.GL_INCR, gl.GL_DECR, gl.GL_INVERT,
           gl.GL_INCR_WRAP, gl.GL_DECR_WRAP)
    funcs = (gl.GL_NEVER, gl.GL_LESS, gl.GL_EQUAL, gl.GL_LEQUAL, gl.GL_GREATER, gl.GL_NOTEQUAL,
             gl.GL_GEQUAL, gl.GL_ALWAYS)
    for k, op in enumerate(ops):
        x0 = 12 * k
        # band 1: a failing test (GL_NEVER) takes the sfail op
        gl.glStencilFunc(gl.GL_NEVER, 0x33, 0xFF)
        gl.glStencilOp(op, gl.GL_KEEP, gl.GL_KEEP)
        gl.glColor4f(0.0, 0.9, 0.1, 1.0)
        _quad(gl, x0, 2, x0 + 10, 60, 0.5)
        # band 2: every compare against ref 0x5A / 0xA3 under a value mask; zfail over the
        # block (it is in front of this band, window z 0.95), zpass elsewhere
        gl.glStencilFunc(funcs[k], (0x5A, 0xA3, 0x50, 0x5A, 0x13, 0x5A, 0xF3, 300)[k], (0xFF, 0x0F, 0xF0, 0xFF)[k % 4])
        gl.glStencilOp(gl.GL_KEEP, op, ops[7 - k])
        gl.glColor4f(0.0, 0.2 + 0.1 * k, 0.8, 1.0)
        _quad(gl, x0 + 2, 20, x0 + 12, 90, -0.9)
        # band 3: depth test off: zpass, through a write mask
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glStencilMask((0xFF, 0x0F, 0xF0, 0x3C)[k % 4])
        gl.glStencilFunc(gl.GL_ALWAYS, 0xC6, 0xFF)
        gl.glStencilOp(gl.GL_ZERO, gl.GL_ZERO, op)
        gl.glColor4f(0.0, 0.6, 0.3 * (k % 3), 1.0)
        _quad(gl, x0 + 4, 50 + k, x0 + 9, 80 + k, 0.0)
        gl.glStencilMask(0xFF)
        gl.glEnable(gl.GL_DEPTH_TEST)
    _show_stencil(gl, W, H)


@scene(width=W, height=H)
def stencil_points_lines_pixels(gl):
    """Lines, wide points, a glBitmap and a glDrawPixels image through the stencil test
    (INCR where they pass, INVERT where they fail), over a stencil pattern drawn by
    triangles with the colour writes off."""
    _clear_red(gl)
    gl.glClearStencil(1)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    pixel_ortho(gl, W, H)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_STENCIL_TEST)
    # the pattern: a checkerboard of 2s made with REPLACE, colour writes off
    gl.glColorMask(False, False, False, False)
    gl.glStencilFunc(gl.GL_ALWAYS, 2, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    for i in range(6):
        for j in range(6):
            if (i + j) % 2:
                _quad(gl, 16 * i, 16 * j, 16 * i + 16, 16 * j + 16)
    gl.glColorMask(False, True, True, True)
    gl.glStencilFunc(gl.GL_EQUAL, 2, 0x03)
    gl.glStencilOp(gl.GL_INVERT, gl.GL_KEEP, gl.GL_INCR)
    gl.glColor4f(0.0, 1.0, 0.2, 1.0)
    gl.glBegin(gl.GL_LINES)
    for k in range(10):
        gl.glVertex2f(3.5 + 9 * k, 2.5)
        gl.glVertex2f(9.5 + 8 * k, 93.5)
    gl.glEnd()
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    for k in range(12):
        gl.glColor4f(0.0, 0.1 * (k % 10), 0.9, 1.0)
        gl.glVertex2f(5.5 + 7.5 * k, 50.0 + 3 * (k % 5))
    gl.glEnd()
    gl.glStencilFunc(gl.GL_GREATER, 3, 0xFF)     # passes where the stencil is 0, 1 or 2
    gl.glStencilOp(gl.GL_ZERO, gl.GL_KEEP, gl.GL_INCR_WRAP)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    bits = np.random.default_rng(3).integers(0, 256, size=3 * 24, dtype=np.uint8)
    gl.glColor3f(0.0, 0.7, 0.7)
    gl.glRasterPos2i(60, 8)
    gl.glBitmap(24, 24, 0.0, 0.0, 0.0, 0.0, bits)
    img = np.random.default_rng(4).integers(0, 256, size=(20, 28, 4), dtype=np.uint8)
    gl.glStencilFunc(gl.GL_LESS, 1, 0xFF)          # passes where the stencil is above 1
    gl.glStencilOp(gl.GL_DECR, gl.GL_KEEP, gl.GL_REPLACE)
    gl.glRasterPos2i(10, 66)
    gl.glDrawPixels(28, 20, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    _show_stencil(gl, W, H)


@scene(width=W, height=H)
def stencil_reflection(gl):
    """The red book's reflection: the floor marks the stencil (colour and depth writes
    off), the mirrored lit sphere is drawn only there, the floor is blended over it, then
    the sphere itself; depth cleared between, as lecture code does."""
    gl.glClearColor(0.1, 0.15, 0.25, 0.0)
    gl.glClearStencil(0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    frustum(gl, -0.5, 0.5, -0.5, 0.5, 1.0, 12.0)
    gl.glTranslatef(0.0, -0.4, -4.0)
    gl.glRotatef(25.0, 1.0, 0.0, 0.0)
    light(gl, 0, position=[1.0, 2.0, 2.0, 0.0], diffuse=[1.0, 1.0, 1.0, 1.0],
          specular=[1.0, 1.0, 1.0, 1.0])
    material(gl, diffuse=[0.8, 0.3, 0.2, 1.0], specular=[0.6, 0.6, 0.6, 1.0], shininess=30.0)
    gl.glEnable(gl.GL_DEPTH_TEST)

    def floor():
        gl.glPushMatrix()
        gl.glRotatef(-90.0, 1.0, 0.0, 0.0)
        draw_grid(gl, size=2.2, n=4)
        gl.glPopMatrix()

    # the floor into the stencil only
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glColorMask(False, False, False, False)
    gl.glDepthMask(False)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    floor()
    gl.glColorMask(True, True, True, True)
    gl.glDepthMask(True)
    # the reflection where the floor is
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glPushMatrix()
    gl.glScalef(1.0, -1.0, 1.0)
    gl.glTranslatef(0.0, 0.6, 0.0)
    gl.glFrontFace(gl.GL_CW)
    draw_sphere(gl, radius=0.5, slices=20, stacks=12)
    gl.glFrontFace(gl.GL_CCW)
    gl.glPopMatrix()
    gl.glDisable(gl.GL_STENCIL_TEST)
    # the floor, blended
    gl.glDisable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glColor4f(0.7, 0.7, 0.8, 0.6)
    floor()
    gl.glDisable(gl.GL_BLEND)
    # the sphere
    gl.glEnable(gl.GL_LIGHTING)
    gl.glPushMatrix()
    gl.glTranslatef(0.0, 0.6, 0.0)
    draw_sphere(gl, radius=0.5, slices=20, stacks=12)
    gl.glPopMatrix()


@scene(width=64, height=64)
def stencil_copy_and_draw_pixels(gl):
    """Stencil values written by glDrawPixels(GL_STENCIL_INDEX) through glStencilMask and a
    zoom, copied by glCopyPixels(GL_STENCIL) (a blit, then an overlapping copy through the
    write mask), then shown in red."""
    gl.glClearColor(0.0, 0.3, 0.45, 0.0)
    gl.glClearStencil(0x11)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    ortho(gl, 0, 64, 0, 64)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    idx = np.random.default_rng(5).integers(0, 256, size=(10, 13), dtype=np.uint8)
    gl.glRasterPos2i(3, 4)
    gl.glDrawPixels(13, 10, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, idx)
    gl.glStencilMask(0xF0)
    gl.glPixelZoom(2.0, 1.5)
    gl.glRasterPos2i(20, 2)
    gl.glDrawPixels(13, 10, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, idx)
    gl.glPixelZoom(1.0, 1.0)
    gl.glStencilMask(0xFF)
    gl.glRasterPos2i(5, 30)
    gl.glCopyPixels(0, 0, 40, 20, gl.GL_STENCIL)
    gl.glStencilMask(0x3C)
    gl.glRasterPos2i(12, 36)
    gl.glCopyPixels(5, 30, 30, 20, gl.GL_STENCIL)
    gl.glStencilMask(0xFF)
    _show_stencil(gl, 64, 64)


@scene(width=96, height=96)
def stencil_fractional_zoom(gl):
    """glDrawPixels(GL_STENCIL_INDEX) and glCopyPixels(GL_STENCIL) zoomed by non-integer
    factors: each pixel takes the index llvmpipe's textured quad samples (its two
    triangles' texture-coordinate planes, not floor((p + 0.5 - x) / zoom)), the copy's
    texture rows top first; shown in red."""
    gl.glClearColor(0.0, 0.3, 0.45, 0.0)
    gl.glClearStencil(0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    ortho(gl, 0, 96, 0, 96)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    idx = (1 + 16 * (np.arange(10)[:, None] % 8) + np.arange(12)[None, :]).astype(np.uint8)
    gl.glRasterPos2i(0, 0)
    gl.glDrawPixels(12, 10, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, idx)
    for x, y, zx, zy in ((14.0, 2.0, 1.25, 0.75), (36.0, 2.0, 0.5, 1.5), (50.0, 2.0, 1.5, 2.5),
                         (70.0, 2.0, 0.75, 0.3), (40.0, 70.0, -1.5, -1.25), (88.0, 60.0, 1.7, 1.1)):
        gl.glRasterPos2f(x, y)
        gl.glPixelZoom(zx, zy)
        gl.glDrawPixels(12, 10, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, idx)
    for x, y, zx, zy in ((2.0, 40.0, 1.25, 0.75), (50.0, 40.0, 1.5, 1.25), (94.0, 90.0, -0.6, -1.9)):
        gl.glRasterPos2f(x, y)
        gl.glPixelZoom(zx, zy)
        gl.glCopyPixels(0, 0, 12, 10, gl.GL_STENCIL)
    gl.glPixelZoom(1.0, 1.0)
    _show_stencil(gl, 96, 96)
