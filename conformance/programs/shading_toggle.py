# pyfixedgl-compare: frames=4 keys=1:s,2:l,3:ls
"""Keyboard-driven state: 's' toggles glShadeModel GL_SMOOTH/GL_FLAT, 'l' toggles
GL_LIGHTING (unlit it shows glColor). A dodecahedron, a sphere and a cone."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

smooth = True
lighting = True


def init():
    glClearColor(0.9, 0.9, 0.9, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glLightfv(GL_LIGHT0, GL_POSITION, [-2.0, 2.0, 3.0, 0.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.8, 0.8, 0.8, 1.0])
    glMaterialfv(GL_FRONT, GL_SHININESS, 40.0)
    glEnable(GL_COLOR_MATERIAL)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glShadeModel(GL_SMOOTH if smooth else GL_FLAT)
    if lighting:
        glEnable(GL_LIGHTING)
    else:
        glDisable(GL_LIGHTING)
    glPushMatrix()
    glTranslatef(-1.6, 0.0, 0.0)
    glRotatef(25.0, 1.0, 1.0, 0.0)
    glScalef(0.5, 0.5, 0.5)
    glColor3f(0.9, 0.3, 0.1)
    glutSolidDodecahedron()
    glPopMatrix()
    glColor3f(0.2, 0.7, 0.3)
    glutSolidSphere(0.7, 12, 8)
    glPushMatrix()
    glTranslatef(1.6, -0.5, 0.0)
    glRotatef(-80.0, 1.0, 0.0, 0.0)
    glColor3f(0.2, 0.3, 0.9)
    glutSolidCone(0.6, 1.4, 16, 4)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-2.6, 2.6, -2.6 * h / w, 2.6 * h / w, -5.0, 5.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global smooth, lighting
    if key == b's':
        smooth = not smooth
    elif key == b'l':
        lighting = not lighting
    elif key == b'\x1b':
        sys.exit(0)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(300, 150)
glutCreateWindow(b"shading")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
