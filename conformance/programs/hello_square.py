# pyfixedgl-compare: frames=1
"""The Red Book's first program (hello.c): a white square in glOrtho(0, 1, 0, 1, -1, 1),
drawn with GL_POLYGON, plus a coloured GL_QUADS border and GL_TRIANGLE_FAN disc."""
import math
import sys
from OpenGL.GL import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glBegin(GL_POLYGON)
    glVertex3f(0.25, 0.25, 0.0)
    glVertex3f(0.75, 0.25, 0.0)
    glVertex3f(0.75, 0.75, 0.0)
    glVertex3f(0.25, 0.75, 0.0)
    glEnd()
    glBegin(GL_QUADS)
    glColor3f(1.0, 0.0, 0.0)
    glVertex2f(0.05, 0.05)
    glColor3f(0.0, 1.0, 0.0)
    glVertex2f(0.95, 0.05)
    glColor3f(0.0, 0.0, 1.0)
    glVertex2f(0.95, 0.15)
    glColor3f(1.0, 1.0, 0.0)
    glVertex2f(0.05, 0.15)
    glEnd()
    glBegin(GL_TRIANGLE_FAN)
    glColor3f(1.0, 0.5, 0.0)
    glVertex2f(0.5, 0.5)
    glColor3f(0.2, 0.0, 0.6)
    for k in range(25):
        a = 2 * math.pi * k / 24
        glVertex2f(0.5 + 0.15 * math.cos(a), 0.5 + 0.15 * math.sin(a))
    glEnd()
    glFlush()


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(200, 200)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"hello")
init()
glutDisplayFunc(display)
glutMainLoop()
