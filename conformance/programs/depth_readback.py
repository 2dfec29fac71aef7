# pyfixedgl-compare: frames=3 keys=1:d,2:f size=160x160
"""Depth precision as a GLUT_DEPTH window (no GLUT_STENCIL) has it: on Mesa's GLX that
visual's depth buffer has 32 bits.  A polyoff.c-style wireframe over a filled torus with
glPolygonOffset(1, 1) (the offset's units are the buffer's resolvable step), a decal
square drawn again at the same depth with GL_EQUAL, and then -- 'd' -- the depth buffer
read back with glReadPixels(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT) and shown byte for byte
as colours with glDrawPixels, and -- 'f' -- read back as GL_FLOAT the same way."""
import sys

import numpy
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

show = None


def init():
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.2, 0.6, 0.9, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)


def scene():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(30.0, 1.0, 0.0, 0.0)
    glRotatef(20.0, 0.0, 1.0, 0.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(1.0, 1.0)
    glutSolidTorus(0.35, 1.0, 16, 24)
    glDisable(GL_POLYGON_OFFSET_FILL)
    glDisable(GL_LIGHTING)
    glColor3f(1.0, 1.0, 1.0)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glutSolidTorus(0.35, 1.0, 16, 24)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    glPopMatrix()
    # a square, then a decal over it at the same depths (only equal depths pass)
    glPushMatrix()
    glTranslatef(0.0, 0.0, 1.2)
    glRotatef(35.0, 1.0, 1.0, 0.0)
    glColor3f(0.8, 0.2, 0.2)
    glRectf(-0.5, -0.5, 0.5, 0.5)
    glDepthFunc(GL_EQUAL)
    glColor3f(0.2, 0.9, 0.2)
    glRectf(-0.3, -0.3, 0.3, 0.3)
    glDepthFunc(GL_LESS)
    glPopMatrix()


def display():
    scene()
    if show is not None:
        w, h = glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)
        data = glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, show)
        glClear(GL_COLOR_BUFFER_BIT)
        glDisable(GL_DEPTH_TEST)
        glWindowPos2i(0, 0)
        # each 32-bit depth value (or float) as the four bytes of a pixel
        glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, numpy.asarray(data).tobytes())
        glEnable(GL_DEPTH_TEST)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / h, 2.0, 12.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)


def keyboard(key, x, y):
    global show
    if key == b"d":
        show = GL_UNSIGNED_INT
    elif key == b"f":
        show = GL_FLOAT
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 160)
glutCreateWindow(b"depth readback")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
