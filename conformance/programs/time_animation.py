# pyfixedgl-compare: frames=3
"""Animation from time.time(): a spinning, flat-shaded ring of coloured triangles and a
lit icosahedron; the angle is degrees-per-second times the time since start."""
import math
import sys
import time
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

start = time.time()


def display():
    t = time.time() - start
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)
    glPushMatrix()
    glRotatef(90.0 * t * 6, 0.0, 0.0, 1.0)
    glDisable(GL_LIGHTING)
    glShadeModel(GL_FLAT)
    glBegin(GL_TRIANGLES)
    for k in range(12):
        a0 = k * math.pi / 6
        a1 = a0 + math.pi / 9
        glColor3f(k / 12.0, 1.0 - k / 12.0, 0.5)
        glVertex3f(1.5 * math.cos(a0), 1.5 * math.sin(a0), 0.0)
        glVertex3f(1.9 * math.cos(a1), 1.9 * math.sin(a1), 0.0)
        glVertex3f(1.9 * math.cos(a0), 1.9 * math.sin(a0), 0.0)
    glEnd()
    glPopMatrix()
    glEnable(GL_LIGHTING)
    glShadeModel(GL_SMOOTH)
    glRotatef(40.0 * t * 6, 1.0, 1.0, 0.0)
    glutSolidIcosahedron()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50.0, w / h, 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)


def idle():
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(200, 200)
glutCreateWindow(b"time")
glEnable(GL_DEPTH_TEST)
glEnable(GL_LIGHT0)
glEnable(GL_COLOR_MATERIAL)
glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 0.0, 1.0, 0.0))
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
