# pyfixedgl-compare: frames=2 keys=1:m
"""Lecture-style textured solids: a lit glutSolidTeapot (freeglut's teapot texture
coordinates) and a gluSphere with gluQuadricTexture, both with a generated RGB
checkerboard (GL_LINEAR, GL_MODULATE) and specular highlights; 'm' switches the
environment to GL_REPLACE and the texture matrix to a scaled, rotated one."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

SIZE = 32
quadric = None
replace = False


def make_texture():
    data = bytearray()
    for i in range(SIZE):
        for j in range(SIZE):
            on = ((i // 4) + (j // 4)) % 2 == 0
            data += bytes((240, 200, 60)) if on else bytes((40, 90, 200))
    return bytes(data)


def init():
    global quadric
    glClearColor(0.1, 0.1, 0.15, 0.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 2.0, 0.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.6, 0.6, 0.6, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, SIZE, SIZE, 0, GL_RGB, GL_UNSIGNED_BYTE, make_texture())
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_TEXTURE_2D)
    quadric = gluNewQuadric()
    gluQuadricTexture(quadric, GL_TRUE)
    gluQuadricNormals(quadric, GLU_SMOOTH)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    if replace:
        glRotatef(20.0, 0.0, 0.0, 1.0)
        glScalef(2.0, 2.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glTranslatef(-0.9, 0.0, 0.0)
    glRotatef(30.0, 1.0, 0.0, 0.0)
    glutSolidTeapot(0.6)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(1.0, 0.0, 0.0)
    glRotatef(-60.0, 1.0, 0.0, 0.0)
    gluSphere(quadric, 0.7, 24, 16)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.5, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def keyboard(key, x, y):
    global replace
    if key == b'm':
        replace = not replace
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE if replace else GL_MODULATE)
        glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(240, 180)
glutCreateWindow(b"textured solids")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
