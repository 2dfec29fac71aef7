# pyfixedgl-compare: frames=2 keys=1:t
"""alpha.c (Red Book): two overlapping translucent triangles blended with
GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA; 't' swaps the drawing order."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

leftFirst = True


def init():
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glShadeModel(GL_FLAT)
    glClearColor(0.0, 0.0, 0.0, 0.0)


def drawLeftTriangle():
    glBegin(GL_TRIANGLES)
    glColor4f(1.0, 1.0, 0.0, 0.75)
    glVertex3f(0.1, 0.9, 0.0)
    glVertex3f(0.1, 0.1, 0.0)
    glVertex3f(0.7, 0.5, 0.0)
    glEnd()


def drawRightTriangle():
    glBegin(GL_TRIANGLES)
    glColor4f(0.0, 1.0, 1.0, 0.75)
    glVertex3f(0.9, 0.9, 0.0)
    glVertex3f(0.3, 0.5, 0.0)
    glVertex3f(0.9, 0.1, 0.0)
    glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    if leftFirst:
        drawLeftTriangle()
        drawRightTriangle()
    else:
        drawRightTriangle()
        drawLeftTriangle()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        gluOrtho2D(0.0, 1.0, 0.0, 1.0 * h / w)
    else:
        gluOrtho2D(0.0, 1.0 * w / h, 0.0, 1.0)


def keyboard(key, x, y):
    global leftFirst
    if key in (b't', b'T'):
        leftFirst = not leftFirst
        glutPostRedisplay()
    elif key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(200, 200)
glutCreateWindow(sys.argv[0])
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutMainLoop()
