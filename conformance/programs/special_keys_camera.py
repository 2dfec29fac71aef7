# pyfixedgl-compare: frames=5 keys=1:KEY_LEFT,2:KEY_UP,3:KEY_PAGE_UP,4:KEY_F1
"""Arrow keys (glutSpecialFunc) orbit and tilt a camera around a ring of lit tori and cones;
Page Up zooms, F1 toggles wireframe (glutWire*)."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

yaw, pitch, dist = 20.0, 25.0, 8.0
wire = False


def init():
    glClearColor(0.15, 0.15, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    glEnable(GL_COLOR_MATERIAL)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -dist)
    glRotatef(pitch, 1.0, 0.0, 0.0)
    glRotatef(yaw, 0.0, 1.0, 0.0)
    for i in range(6):
        glPushMatrix()
        glRotatef(i * 60.0, 0.0, 1.0, 0.0)
        glTranslatef(2.5, 0.0, 0.0)
        glColor3f(0.3 + 0.1 * i, 0.9 - 0.12 * i, 0.5)
        if i % 2:
            glRotatef(-90.0, 1.0, 0.0, 0.0)
            (glutWireCone if wire else glutSolidCone)(0.5, 1.0, 12, 3)
        else:
            (glutWireTorus if wire else glutSolidTorus)(0.15, 0.45, 8, 16)
        glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50.0, w / h, 1.0, 50.0)
    glMatrixMode(GL_MODELVIEW)


def special(key, x, y):
    global yaw, pitch, dist, wire
    if key == GLUT_KEY_LEFT:
        yaw -= 15.0
    elif key == GLUT_KEY_RIGHT:
        yaw += 15.0
    elif key == GLUT_KEY_UP:
        pitch += 10.0
    elif key == GLUT_KEY_DOWN:
        pitch -= 10.0
    elif key == GLUT_KEY_PAGE_UP:
        dist -= 1.5
    elif key == GLUT_KEY_PAGE_DOWN:
        dist += 1.5
    elif key == GLUT_KEY_F1:
        wire = not wire
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(240, 180)
glutCreateWindow(b"camera")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutSpecialFunc(special)
glutMainLoop()
