# pyfixedgl-compare: frames=1 size=200x200
"""Red Book accpersp.c: scene antialiasing with the accumulation buffer (GLUT_ACCUM) --
the scene of five lit solids drawn eight times under a perspective frustum jittered by
sub-pixel offsets, each pass added with glAccum(GL_ACCUM, 1/8), the sum returned with
glAccum(GL_RETURN).  A GLUT_DEPTH window without GLUT_STENCIL: a 32-bit depth buffer on
Mesa's GLX."""
import math
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

# the Red Book's jitter.h j8 table (pixel offsets in [0, 1))
J8 = [(0.5625, 0.4375), (0.0625, 0.9375), (0.3125, 0.6875), (0.6875, 0.8125),
      (0.8125, 0.1875), (0.9375, 0.5625), (0.4375, 0.0625), (0.1875, 0.3125)]


def acc_frustum(left, right, bottom, top, near, far, pixdx, pixdy, eyedx, eyedy, focus):
    viewport = glGetIntegerv(GL_VIEWPORT)
    xwsize, ywsize = right - left, top - bottom
    dx = -(pixdx * xwsize / viewport[2] + eyedx * near / focus)
    dy = -(pixdy * ywsize / viewport[3] + eyedy * near / focus)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(left + dx, right + dx, bottom + dy, top + dy, near, far)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(-eyedx, -eyedy, 0.0)


def acc_perspective(fovy, aspect, near, far, pixdx, pixdy, eyedx, eyedy, focus):
    fov2 = ((fovy * math.pi) / 180.0) / 2.0
    top = near / (math.cos(fov2) / math.sin(fov2))
    bottom = -top
    right = top * aspect
    left = -right
    acc_frustum(left, right, bottom, top, near, far, pixdx, pixdy, eyedx, eyedy, focus)


def init():
    glMaterialfv(GL_FRONT, GL_AMBIENT, [1.0, 1.0, 1.0, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 10.0, 1.0])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.2, 0.2, 0.2, 1.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_FLAT)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearAccum(0.0, 0.0, 0.0, 0.0)


def display_objects():
    glPushMatrix()
    glTranslatef(0.0, 0.0, -5.0)
    glRotatef(30.0, 1.0, 0.0, 0.0)

    glPushMatrix()
    glTranslatef(-0.80, 0.35, 0.0)
    glRotatef(100.0, 1.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.7, 0.7, 0.0, 1.0])
    glutSolidTorus(0.275, 0.85, 16, 16)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(-0.75, -0.50, 0.0)
    glRotatef(45.0, 0.0, 0.0, 1.0)
    glRotatef(45.0, 1.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.0, 0.7, 0.7, 1.0])
    glutSolidCube(1.5)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(0.75, 0.60, 0.0)
    glRotatef(30.0, 1.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.7, 0.0, 0.7, 1.0])
    glutSolidSphere(1.0, 16, 16)
    glPopMatrix()

    glPushMatrix()
    glTranslatef(0.70, -0.90, 0.25)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.7, 0.4, 0.4, 1.0])
    glutSolidOctahedron()
    glPopMatrix()

    glPopMatrix()


def display():
    viewport = glGetIntegerv(GL_VIEWPORT)
    glClear(GL_ACCUM_BUFFER_BIT)
    for jx, jy in J8:
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        acc_perspective(50.0, viewport[2] / viewport[3], 1.0, 15.0, jx, jy, 0.0, 0.0, 1.0)
        display_objects()
        glAccum(GL_ACCUM, 1.0 / len(J8))
    glAccum(GL_RETURN, 1.0)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH)
glutInitWindowSize(200, 200)
glutCreateWindow(b"accpersp")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()
