# pyfixedgl-compare: frames=2 keys=1:o size=160x160
"""Red Book stencil.c: a diamond drawn into the stencil buffer (GLUT_STENCIL) masks two
lit scenes -- a torus-like ring of spheres inside the diamond, a sphere outside -- and
'o' toggles a polyoff.c-style wireframe over the sphere with GL_POLYGON_OFFSET_FILL."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

outline = False
YELLOWMAT, BLUEMAT = 1, 2


def init():
    glNewList(YELLOWMAT, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.7, 0.7, 0.0, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0)
    glEndList()
    glNewList(BLUEMAT, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.1, 0.1, 0.7, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.1, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 45.0)
    glEndList()
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHTING)
    glEnable(GL_DEPTH_TEST)
    glClearStencil(0x0)
    glEnable(GL_STENCIL_TEST)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    # draw the ring only where the stencil is 1
    glStencilFunc(GL_EQUAL, 0x1, 0x1)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    glCallList(BLUEMAT)
    for k in range(8):
        glPushMatrix()
        glRotatef(45.0 * k, 0.0, 0.0, 1.0)
        glTranslatef(0.6, 0.0, 0.0)
        glutSolidSphere(0.25, 12, 8)
        glPopMatrix()
    # and the sphere where it is not
    glStencilFunc(GL_NOTEQUAL, 0x1, 0x1)
    glCallList(YELLOWMAT)
    glPushMatrix()
    glRotatef(45.0, 0.0, 0.0, 1.0)
    glRotatef(-60.0, 1.0, 0.0, 0.0)
    if outline:
        glEnable(GL_POLYGON_OFFSET_FILL)
        glPolygonOffset(1.0, 1.0)
    glutSolidSphere(0.5, 16, 12)
    if outline:
        glDisable(GL_POLYGON_OFFSET_FILL)
        glDisable(GL_LIGHTING)
        glColor3f(1.0, 1.0, 1.0)
        glutWireSphere(0.5, 16, 12)
        glEnable(GL_LIGHTING)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    # the diamond-shaped stencil area
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(-3.0, 3.0, -3.0, 3.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClear(GL_STENCIL_BUFFER_BIT)
    glStencilFunc(GL_ALWAYS, 0x1, 0x1)
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)
    glBegin(GL_QUADS)
    glVertex2f(-1.0, 0.0)
    glVertex2f(0.0, 1.0)
    glVertex2f(1.0, 0.0)
    glVertex2f(0.0, -1.0)
    glEnd()
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / h, 3.0, 7.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)


def keyboard(key, x, y):
    global outline
    if key == b"o":
        outline = not outline
        glutPostRedisplay()
    elif key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL)
glutInitWindowSize(160, 160)
glutCreateWindow(b"stencil")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
