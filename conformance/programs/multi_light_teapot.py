# pyfixedgl-compare: frames=2
"""Three coloured point lights with attenuation around a scaled teapot: GL_NORMALIZE with
glScalef, local viewer, separate specular colour; the teapot turns from a timer."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 10.0


def init():
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_NORMALIZE)
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE)
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.1, 0.1, 0.1, 1.0])
    for light, color, pos in ((GL_LIGHT0, [1.0, 0.2, 0.2, 1.0], [3.0, 2.0, 2.0, 1.0]),
                              (GL_LIGHT1, [0.2, 1.0, 0.2, 1.0], [-3.0, 2.0, 2.0, 1.0]),
                              (GL_LIGHT2, [0.3, 0.3, 1.0, 1.0], [0.0, -2.0, 3.0, 1.0])):
        glEnable(light)
        glLightfv(light, GL_DIFFUSE, color)
        glLightfv(light, GL_SPECULAR, color)
        glLightfv(light, GL_POSITION, pos)
        glLightf(light, GL_QUADRATIC_ATTENUATION, 0.02)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, [0.9, 0.9, 0.9, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 80.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(angle, 0.0, 1.0, 0.0)
    glScalef(1.6, 1.6, 1.6)
    glFrontFace(GL_CW)
    glutSolidTeapot(1.0)
    glFrontFace(GL_CCW)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / h, 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 2.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def timer(value):
    global angle
    angle += 35.0
    glutPostRedisplay()
    glutTimerFunc(1000 // 60, timer, 0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(240, 180)
glutCreateWindow(b"three lights")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutTimerFunc(1000 // 60, timer, 0)
glutMainLoop()
