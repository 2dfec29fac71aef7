# pyfixedgl-compare: frames=3 keys=1:i,2:t
"""image.c (Red Book) with pixel transfer: a generated checkerboard drawn by glDrawPixels,
copied zoomed with glCopyPixels; 'i' inverts the image with glPixelMapfv colour maps
(GL_MAP_COLOR), 't' tints it with GL_RED/GREEN/BLUE_SCALE and _BIAS, which glCopyPixels
and a glReadPixels screenshot (drawn back with the transfer off) go through too."""
import numpy as np

from OpenGL.GL import *
from OpenGL.GLUT import *

W, H = 200, 150
IW, IH = 64, 64
invert = False
tint = False


def make_image():
    """The checkerboard of image.c, with a colour gradient in it."""
    y, x = np.mgrid[0:IH, 0:IW]
    check = ((x & 8) == 0) ^ ((y & 8) == 0)
    img = np.zeros((IH, IW, 3), np.uint8)
    img[..., 0] = np.where(check, 255, x * 3)
    img[..., 1] = np.where(check, 255 - y * 2, y)
    img[..., 2] = np.where(check, 128, (x + y) * 2)
    return img


IMAGE = make_image()


def init():
    glClearColor(0.1, 0.1, 0.2, 0.0)
    glShadeModel(GL_FLAT)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    ramp = [1.0 - k / 15.0 for k in range(16)]
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 16, ramp)
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 16, ramp)
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 16, ramp)


def transfer(on):
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE if (on and invert) else GL_FALSE)
    if on and tint:
        glPixelTransferf(GL_RED_SCALE, 1.2)
        glPixelTransferf(GL_GREEN_SCALE, 0.6)
        glPixelTransferf(GL_BLUE_SCALE, 0.3)
        glPixelTransferf(GL_BLUE_BIAS, 0.1)
    else:
        for p in (GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE):
            glPixelTransferf(p, 1.0)
        glPixelTransferf(GL_BLUE_BIAS, 0.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glPixelZoom(1.0, 1.0)
    transfer(False)
    glRasterPos2i(0, 0)
    glDrawPixels(IW, IH, GL_RGB, GL_UNSIGNED_BYTE, IMAGE)
    transfer(True)
    glRasterPos2i(IW + 4, 0)
    glDrawPixels(IW, IH, GL_RGB, GL_UNSIGNED_BYTE, IMAGE)
    # a screenshot of the plain image through the transfer operations, drawn back plain
    shot = glReadPixels(0, 0, IW, IH, GL_RGB, GL_UNSIGNED_BYTE)
    if tint:
        glRasterPos2i(0, IH + 4)
        glCopyPixels(0, 0, IW // 2, IH // 2, GL_COLOR)
    transfer(False)
    glRasterPos2i(2 * IW + 8, 0)
    glDrawPixels(IW, IH, GL_RGB, GL_UNSIGNED_BYTE, shot)
    glPixelZoom(2.0, 2.0)
    glRasterPos2i(IW + 4, IH + 4)
    glCopyPixels(IW + 4, 0, IW, IH // 2, GL_COLOR)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, w, 0.0, h, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


TOGGLES = {b"i": "invert", b"t": "tint"}


def keyboard(key, x, y):
    name = TOGGLES.get(key)
    if name:
        globals()[name] = not globals()[name]
        glutPostRedisplay()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
    glutInitWindowSize(W, H)
    glutCreateWindow(b"image transfer")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


main()
