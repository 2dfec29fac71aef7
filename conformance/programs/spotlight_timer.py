# pyfixedgl-compare: frames=3
"""A spot light sweeping over a tessellated floor and a sphere, moved by glutTimerFunc;
local light with attenuation, spot cutoff and exponent."""
import math
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 0.0


def init():
    glClearColor(0.05, 0.05, 0.1, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 0.95, 0.8, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.1, 0.1, 0.1, 1.0))
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 25.0)
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8.0)
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0)
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.05)
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.01)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)


def floor(n=16, size=4.0):
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.6, 0.6, 0.6, 1.0))
    step = 2 * size / n
    glNormal3f(0.0, 1.0, 0.0)
    for i in range(n):
        glBegin(GL_QUAD_STRIP)
        for j in range(n + 1):
            glVertex3f(-size + (i + 1) * step, 0.0, -size + j * step)
            glVertex3f(-size + i * step, 0.0, -size + j * step)
        glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 4.0, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    x, z = 2.0 * math.cos(math.radians(angle)), 2.0 * math.sin(math.radians(angle))
    glLightfv(GL_LIGHT0, GL_POSITION, (x, 3.0, z, 1.0))
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, (-x * 0.5, -3.0, -z * 0.5))
    floor()
    glPushMatrix()
    glTranslatef(0.0, 0.7, 0.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.8, 0.2, 0.2, 1.0))
    glutSolidSphere(0.7, 24, 18)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(w) / float(h), 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)


def timer(value):
    global angle
    angle += 40.0
    glutPostRedisplay()
    glutTimerFunc(16, timer, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(256, 192)
glutCreateWindow(b"spot light")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutTimerFunc(16, timer, 0)
glutMainLoop()
