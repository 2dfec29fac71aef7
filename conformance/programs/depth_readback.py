# pyfixedgl-compare: frames=4 keys=1:d,2:f,3:c size=160x160
"""Depth precision as a GLUT_DEPTH window (no GLUT_STENCIL) has it: on Mesa's GLX that
visual's depth buffer has 32 bits.  A polyoff.c-style wireframe over a filled torus with
glPolygonOffset(1, 1) (the offset's units are the buffer's resolvable step), a decal
square drawn again at the same depth with GL_EQUAL, and then -- 'd' -- the depth buffer
read back with glReadPixels(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT) and shown byte for byte
as colours with glDrawPixels, and -- 'f' -- read back as GL_FLOAT the same way; 'c' first
copies a block of the depth buffer with glCopyPixels(GL_DEPTH) and draws a float depth
ramp with glDrawPixels(GL_DEPTH_COMPONENT) (depth test GL_ALWAYS), then reads back."""
import sys

import numpy
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

show = None
copy = False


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
    if copy:
        glDepthFunc(GL_ALWAYS)
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
        glWindowPos2i(90, 10)
        glCopyPixels(40, 40, 60, 60, GL_DEPTH)
        ramp = numpy.linspace(0.0, 1.0, 50 * 20, dtype=numpy.float32) ** 2
        glWindowPos2i(5, 120)
        glDrawPixels(50, 20, GL_DEPTH_COMPONENT, GL_FLOAT, ramp.tobytes())
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
        glDepthFunc(GL_LESS)
    if show is not None:
        w, h = glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)
        data = glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, show)
        glClear(GL_COLOR_BUFFER_BIT)
        glDisable(GL_DEPTH_TEST)
        glWindowPos2i(0, 0)
        # each 32-bit depth value (or float) as the four bytes of a pixel, its bits rotated
        # left by 4 so that a difference in the lowest bits is a large one in red (the
        # window shows no alpha: bits 20..27 are not seen)
        v = numpy.frombuffer(numpy.asarray(data).tobytes(), numpy.uint32)
        v = (v << numpy.uint32(4)) | (v >> numpy.uint32(28))
        glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, v.tobytes())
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
    global show, copy
    if key == b"c":
        show, copy = GL_UNSIGNED_INT, True
    elif key == b"d":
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
