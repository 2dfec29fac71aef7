"""glLogicOp / GL_COLOR_LOGIC_OP (GL 1.5 4.1.10): the 16 ops on the colour buffer's bytes,
replacing blending (which stays enabled underneath), through the colour mask; XOR
rubber-banding (a line drawn twice disappears) on lines, points and a glDrawPixels image."""
import numpy as np

from conformance.scenes import scene
from conformance.scenes._common import pixel_ortho

W = H = 96


def _smooth_quad(gl, x0, y0, x1, y1):
    gl.glBegin(gl.GL_QUADS)
    gl.glColor4f(1.0, 0.2, 0.6, 1.0)
    gl.glVertex2f(x0, y0)
    gl.glColor4f(0.1, 0.9, 0.3, 0.5)
    gl.glVertex2f(x1, y0)
    gl.glColor4f(0.4, 0.5, 1.0, 0.8)
    gl.glVertex2f(x1, y1)
    gl.glColor4f(0.9, 0.9, 0.1, 0.2)
    gl.glVertex2f(x0, y1)
    gl.glEnd()


@scene(width=W, height=H)
def logic_op_all_ops(gl):
    """A 4x4 grid: each cell a background of stripes, then a smooth quad under one of the
    16 ops (blending left enabled: the logic op wins); the last row through a colour mask."""
    gl.glClearColor(0.3, 0.6, 0.1, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    pixel_ortho(gl, W, H)
    for i in range(12):                      # stripes under everything
        gl.glColor4f(0.1 * (i % 5), 0.8 - 0.06 * i, 0.5 + 0.04 * i, 1.0)
        gl.glRecti(8 * i, 0, 8 * i + 4, H)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glEnable(gl.GL_COLOR_LOGIC_OP)
    for k in range(16):
        gl.glLogicOp(gl.GL_CLEAR + k)
        if k >= 12:
            gl.glColorMask(k % 2 == 0, True, k % 3 == 0, False)
        x, y = 24 * (k % 4), 24 * (k // 4)
        _smooth_quad(gl, x + 2, y + 2, x + 22, y + 22)
    gl.glColorMask(True, True, True, True)


@scene(width=64, height=64)
def logic_op_xor_rubber_band(gl):
    """XOR rubber-banding: lines and points drawn twice vanish, once stay; a glDrawPixels
    image XORed in; GL_INVERT over a corner."""
    gl.glClearColor(0.2, 0.4, 0.6, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    pixel_ortho(gl, 64, 64)
    gl.glColor3f(0.9, 0.5, 0.1)
    gl.glRecti(10, 10, 50, 40)
    gl.glEnable(gl.GL_COLOR_LOGIC_OP)
    gl.glLogicOp(gl.GL_XOR)
    gl.glColor3f(1.0, 1.0, 1.0)
    for rep in range(2):
        for k in range(4):
            gl.glBegin(gl.GL_LINE_LOOP)
            gl.glVertex2f(5.5 + 3 * k, 5.5 + 2 * k)
            gl.glVertex2f(40.5 + 4 * k, 8.5)
            gl.glVertex2f(30.5, 50.5 - 3 * k)
            gl.glEnd()
            if rep == 1 and k == 2:
                break
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    for k in range(8):
        gl.glColor3f(0.1 * k, 0.9, 0.5)
        gl.glVertex2f(6.5 + 7 * k, 58.5)
    gl.glEnd()
    img = np.random.default_rng(6).integers(0, 256, size=(12, 16, 4), dtype=np.uint8)
    gl.glRasterPos2i(40, 40)
    gl.glDrawPixels(16, 12, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glLogicOp(gl.GL_INVERT)
    gl.glRecti(0, 44, 20, 64)
