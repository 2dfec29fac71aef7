# pyfixedgl-compare: frames=3
"""A gluLookAt camera orbiting a small scene (teapot, torus, cone, cube on a floor) driven
by GLUT_ELAPSED_TIME from the idle callback; two lights, one coloured and local."""
import math
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [0.8, 0.8, 0.8, 1.0])
    glLightfv(GL_LIGHT1, GL_DIFFUSE, [0.9, 0.4, 0.1, 1.0])
    glLightfv(GL_LIGHT1, GL_SPECULAR, [1.0, 0.6, 0.3, 1.0])
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.2)
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, [0.7, 0.7, 0.7, 1.0])
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 60.0)


def material(r, g, b):
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, [r, g, b, 1.0])


def display():
    t = glutGet(GLUT_ELAPSED_TIME) / 1000.0
    a = 0.6 + 2.0 * t
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(6.0 * math.sin(a), 3.0, 6.0 * math.cos(a), 0.0, 0.3, 0.0, 0.0, 1.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 5.0, 2.0, 0.0])
    glLightfv(GL_LIGHT1, GL_POSITION, [2.0, 1.5, -1.0, 1.0])
    material(0.5, 0.5, 0.5)
    glBegin(GL_QUADS)
    glNormal3f(0.0, 1.0, 0.0)
    glVertex3f(-3.0, -0.5, 3.0)
    glVertex3f(3.0, -0.5, 3.0)
    glVertex3f(3.0, -0.5, -3.0)
    glVertex3f(-3.0, -0.5, -3.0)
    glEnd()
    material(0.8, 0.7, 0.2)
    glutSolidTeapot(0.6)
    glPushMatrix()
    glTranslatef(1.8, 0.0, 1.0)
    material(0.2, 0.5, 0.9)
    glutSolidTorus(0.15, 0.4, 12, 24)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(-1.8, -0.5, 0.5)
    glRotatef(-90.0, 1.0, 0.0, 0.0)
    material(0.2, 0.8, 0.3)
    glutSolidCone(0.5, 1.2, 16, 2)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(0.0, 0.0, -1.8)
    glRotatef(30.0, 0.0, 1.0, 0.0)
    material(0.8, 0.2, 0.3)
    glutSolidCube(0.8)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(h), 0.5, 30.0)
    glMatrixMode(GL_MODELVIEW)


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH)
glutInitWindowSize(256, 192)
glutCreateWindow("orbit")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
