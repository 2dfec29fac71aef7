# pyfixedgl-compare: frames=4 keys=1:s,2:e,3:sE
"""robot.c (Red Book): a two-segment arm of scaled wire cubes in a push/pop hierarchy;
's'/'S' turn the shoulder, 'e'/'E' the elbow."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

shoulder = 0
elbow = 0


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(-1.0, 0.0, 0.0)
    glRotatef(shoulder, 0.0, 0.0, 1.0)
    glTranslatef(1.0, 0.0, 0.0)
    glPushMatrix()
    glScalef(2.0, 0.4, 1.0)
    glutWireCube(1.0)
    glPopMatrix()
    glTranslatef(1.0, 0.0, 0.0)
    glRotatef(elbow, 0.0, 0.0, 1.0)
    glTranslatef(1.0, 0.0, 0.0)
    glPushMatrix()
    glScalef(2.0, 0.4, 1.0)
    glutWireCube(1.0)
    glPopMatrix()
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(65.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)


def keyboard(key, x, y):
    global shoulder, elbow
    if key == b's':
        shoulder = (shoulder + 5) % 360
    elif key == b'S':
        shoulder = (shoulder - 5) % 360
    elif key == b'e':
        elbow = (elbow + 5) % 360
    elif key == b'E':
        elbow = (elbow - 5) % 360
    else:
        return
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(250, 250)
glutCreateWindow(b"robot")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
