# pyfixedgl-compare: frames=1
"""2D line art with gluOrtho2D: GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_POINTS,
a star polygon and a spiral; single-buffered, ends with glFlush."""
import math
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

W, H = 240, 200


def init():
    glClearColor(1.0, 1.0, 1.0, 0.0)
    glMatrixMode(GL_PROJECTION)
    gluOrtho2D(0.0, W, 0.0, H)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(0.0, 0.0, 0.0)
    glBegin(GL_LINES)                       # a grid
    for x in range(10, W, 20):
        glVertex2i(x, 5)
        glVertex2i(x, 45)
    glEnd()
    glColor3f(0.8, 0.0, 0.0)
    glBegin(GL_LINE_LOOP)                   # a five-pointed star
    for k in range(5):
        a = math.pi / 2 + k * 4 * math.pi / 5
        glVertex2f(60 + 45 * math.cos(a), 120 + 45 * math.sin(a))
    glEnd()
    glColor3f(0.0, 0.4, 0.0)
    glBegin(GL_LINE_STRIP)                  # a spiral
    for i in range(200):
        t = i * 0.1
        glVertex2f(170 + 2.5 * t * math.cos(t), 120 + 2.5 * t * math.sin(t))
    glEnd()
    glPointSize(3.0)
    glColor3f(0.0, 0.0, 1.0)
    glBegin(GL_POINTS)                      # a sine curve of dots
    for x in range(0, W, 6):
        glVertex2f(x + 0.5, 60 + 10 * math.sin(x / 15.0))
    glEnd()
    glPointSize(1.0)
    glBegin(GL_LINES)                       # diagonals through the corners
    glColor3f(0.5, 0.0, 0.5)
    glVertex2f(0.0, 0.0)
    glColor3f(0.0, 0.5, 0.5)
    glVertex2f(W, H)
    glEnd()
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(W, H)
glutInitWindowPosition(100, 150)
glutCreateWindow(b"lines")
glutDisplayFunc(display)
init()
glutMainLoop()
