# pyfixedgl-compare: frames=2 keys=1:t
"""Two-sided lighting: an open gluCylinder seen from above shows its inside (back faces,
yellow) and outside (front faces, blue); 't' toggles GL_LIGHT_MODEL_TWO_SIDE."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

two_side = True
quad = None


def init():
    global quad
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 2.0, 3.0, 0.0])
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, [0.2, 0.4, 1.0, 1.0])
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, [1.0, 0.9, 0.1, 1.0])
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, [0.5, 0.5, 0.5, 1.0])
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0)
    quad = gluNewQuadric()
    gluQuadricNormals(quad, GLU_SMOOTH)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE if two_side else GL_FALSE)
    glPushMatrix()
    glRotatef(-60.0, 1.0, 0.0, 0.0)
    glRotatef(20.0, 0.0, 1.0, 0.0)
    glTranslatef(0.0, 0.0, -1.0)
    gluCylinder(quad, 1.0, 0.8, 2.0, 24, 6)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -6.0)


def keyboard(key, x, y):
    global two_side
    if key == b't':
        two_side = not two_side
        glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(220, 220)
glutCreateWindow(b"two-sided")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
