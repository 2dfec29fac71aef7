# pyfixedgl-compare: frames=4 keys=1:x,2:y,3:i
"""torus.c (Red Book): a torus built with GL_QUAD_STRIP in a display list; 'x' and 'y'
rotate it, 'i' resets the rotation."""
import math
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

theTorus = None


def torus(numc, numt):
    twopi = 2 * math.pi
    for i in range(numc):
        glBegin(GL_QUAD_STRIP)
        for j in range(numt + 1):
            for k in (1, 0):
                s = (i + k) % numc + 0.5
                t = j % numt
                x = (1 + .1 * math.cos(s * twopi / numc)) * math.cos(t * twopi / numt)
                y = (1 + .1 * math.cos(s * twopi / numc)) * math.sin(t * twopi / numt)
                z = .1 * math.sin(s * twopi / numc)
                glVertex3f(x, y, z)
        glEnd()


def init():
    global theTorus
    theTorus = glGenLists(1)
    glNewList(theTorus, GL_COMPILE)
    torus(8, 25)
    glEndList()
    glShadeModel(GL_FLAT)
    glClearColor(0.0, 0.0, 0.0, 0.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glCallList(theTorus)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(30, w / h, 1.0, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 0, 10, 0, 0, 0, 0, 1, 0)


def keyboard(key, x, y):
    if key in (b'x', b'X'):
        glRotatef(30., 1.0, 0.0, 0.0)
        glutPostRedisplay()
    elif key in (b'y', b'Y'):
        glRotatef(30., 0.0, 1.0, 0.0)
        glutPostRedisplay()
    elif key in (b'i', b'I'):
        glLoadIdentity()
        gluLookAt(0, 0, 10, 0, 0, 0, 0, 1, 0)
        glutPostRedisplay()
    elif key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitWindowSize(200, 200)
glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE)
glutCreateWindow(sys.argv[0])
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutMainLoop()
