# pyfixedgl-compare: frames=2 keys=1:m
"""The Red Book's mipmap.c: six levels of different solid colours (32x32 yellow down to
1x1 white) loaded with glTexImage2D, GL_NEAREST_MIPMAP_NEAREST, on a quad receding to
z = -6000; beside it (as lecture code does) a checkerboard texture built with
gluBuild2DMipmaps under GL_LINEAR_MIPMAP_LINEAR on a floor.  Key 'm' switches the first
texture to GL_LINEAR_MIPMAP_LINEAR."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

tex = None
COLORS = [(255, 255, 0), (255, 0, 255), (255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 255)]


def solid(size, rgb):
    return bytes(rgb) * (size * size)


def checker(size):
    out = bytearray()
    for i in range(size):
        for j in range(size):
            c = 255 if ((i & 0x4) == 0) ^ ((j & 0x4) == 0) else 30
            out += bytes((c, c, 255 - c // 2))
    return bytes(out)


def init():
    global tex
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_FLAT)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    tex = glGenTextures(2)
    glBindTexture(GL_TEXTURE_2D, tex[0])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST)
    for level, size in enumerate((32, 16, 8, 4, 2, 1)):
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE,
                     solid(size, COLORS[level]))
    glBindTexture(GL_TEXTURE_2D, tex[1])
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, checker(64))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    glEnable(GL_TEXTURE_2D)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glBindTexture(GL_TEXTURE_2D, tex[0])
    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, -1.0, 0.0)
    glTexCoord2f(0.0, 8.0); glVertex3f(-2.0, 1.0, 0.0)
    glTexCoord2f(8.0, 8.0); glVertex3f(2000.0, 1.0, -6000.0)
    glTexCoord2f(8.0, 0.0); glVertex3f(2000.0, -1.0, -6000.0)
    glEnd()
    glBindTexture(GL_TEXTURE_2D, tex[1])
    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(-3.0, -1.5, 1.0)
    glTexCoord2f(6.0, 0.0); glVertex3f(3.0, -1.5, 1.0)
    glTexCoord2f(6.0, 30.0); glVertex3f(3.0, -1.5, -60.0)
    glTexCoord2f(0.0, 30.0); glVertex3f(-3.0, -1.5, -60.0)
    glEnd()
    glFlush()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, w / h, 1.0, 30000.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -3.6)


def keyboard(key, x, y):
    if key == b'm':
        glBindTexture(GL_TEXTURE_2D, tex[0])
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
        glutPostRedisplay()
    elif key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(200, 160)
glutCreateWindow(b"mipmap")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
