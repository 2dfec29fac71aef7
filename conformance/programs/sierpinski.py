# pyfixedgl-compare: frames=1
"""Angel's Sierpinski gasket: 5000 points by the chaos game (a seeded random generator),
gluOrtho2D, single buffer and glFlush."""
import random
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def myinit():
    glClearColor(1.0, 1.0, 1.0, 1.0)
    glColor3f(1.0, 0.0, 0.0)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, 500.0, 0.0, 500.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    vertices = [[0.0, 0.0], [250.0, 500.0], [500.0, 0.0]]
    p = [75.0, 50.0]
    rng = random.Random(1)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_POINTS)
    for k in range(5000):
        j = rng.randrange(3)
        p[0] = (p[0] + vertices[j][0]) / 2.0
        p[1] = (p[1] + vertices[j][1]) / 2.0
        glVertex2fv(p)
    glEnd()
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(250, 250)
glutInitWindowPosition(0, 0)
glutCreateWindow(b"Sierpinski Gasket")
glutDisplayFunc(display)
myinit()
glutMainLoop()
