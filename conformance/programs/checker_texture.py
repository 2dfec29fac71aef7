# pyfixedgl-compare: frames=2 keys=1:b
"""The Red Book's checker.c and texbind.c: a generated 64x64 checkerboard on a flat quad
and on one tilted 45 degrees away, in perspective (GL_NEAREST, GL_REPEAT, GL_DECAL);
texbind's second texture object (a red-striped image, GL_LINEAR, GL_CLAMP) replaces it
on the tilted quad; key 'b' swaps the two bindings and the environment to GL_MODULATE."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

CHECK_W = CHECK_H = 64
tex_names = None
swapped = False


def make_images():
    checker = bytearray()
    stripes = bytearray()
    for i in range(CHECK_H):
        for j in range(CHECK_W):
            c = 255 if ((i & 0x8) == 0) ^ ((j & 0x8) == 0) else 0
            checker += bytes((c, c, c, 255))
            s = 255 if (i & 0x4) == 0 else 0
            stripes += bytes((s, 0, 0, 255)) if s else bytes((0, 0, 255, 255))
    return bytes(checker), bytes(stripes)


def init():
    global tex_names
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)
    glEnable(GL_DEPTH_TEST)
    checker, stripes = make_images()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    tex_names = glGenTextures(2)
    glBindTexture(GL_TEXTURE_2D, tex_names[0])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, CHECK_W, CHECK_H, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker)
    glBindTexture(GL_TEXTURE_2D, tex_names[1])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, CHECK_W, CHECK_H, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripes)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    first, second = (tex_names[1], tex_names[0]) if swapped else (tex_names[0], tex_names[1])
    glColor3f(1.0, 0.6, 0.3)
    glBindTexture(GL_TEXTURE_2D, first)
    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, -1.0, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-2.0, 1.0, 0.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(0.0, 1.0, 0.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(0.0, -1.0, 0.0)
    glEnd()
    glBindTexture(GL_TEXTURE_2D, second)
    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(1.0, 1.0, 0.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(2.41421, 1.0, -1.41421)
    glTexCoord2f(1.0, 0.0); glVertex3f(2.41421, -1.0, -1.41421)
    glEnd()
    glFlush()
    glDisable(GL_TEXTURE_2D)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, w / h, 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -3.6)


def keyboard(key, x, y):
    global swapped
    if key == b'b':
        swapped = not swapped
        glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE if swapped else GL_DECAL)
        glutPostRedisplay()
    elif key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(250, 250)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"checker")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
