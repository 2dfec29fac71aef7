# pyfixedgl-compare: frames=4 keys=1:d,2:y,3:dddY
"""planet.c (Red Book) with a moon: wire spheres in a glPushMatrix hierarchy; 'd'/'D'
turn the day, 'y'/'Y' the year."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

year = 0
day = 0


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 0.0)
    glPushMatrix()
    glutWireSphere(1.0, 20, 16)        # sun
    glRotatef(year, 0.0, 1.0, 0.0)
    glTranslatef(2.0, 0.0, 0.0)
    glRotatef(day, 0.0, 1.0, 0.0)
    glColor3f(0.3, 0.5, 1.0)
    glutWireSphere(0.2, 10, 8)         # planet
    glPushMatrix()
    glRotatef(day * 2.0, 0.0, 1.0, 0.0)
    glTranslatef(0.4, 0.0, 0.0)
    glColor3f(0.8, 0.8, 0.8)
    glutWireSphere(0.06, 6, 5)         # moon
    glPopMatrix()
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, float(w) / float(h), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def keyboard(key, x, y):
    global day, year
    if key == b'd':
        day = (day + 10) % 360
    elif key == b'D':
        day = (day - 10) % 360
    elif key == b'y':
        year = (year + 5) % 360
    elif key == b'Y':
        year = (year - 5) % 360
    elif key == b'\x1b':
        sys.exit(0)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(250, 250)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"planet")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
