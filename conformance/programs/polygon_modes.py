# pyfixedgl-compare: frames=4 keys=1:m,2:m,3:c
"""glPolygonMode: front faces filled, back faces as lines (then points, then fill);
'm' cycles the back-face mode, 'c' toggles face culling. Flat-shaded lit icosahedron,
octahedron and a wire torus."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

modes = [GL_LINE, GL_POINT, GL_FILL]
mode = 0
cull = False


def init():
    glClearColor(0.2, 0.2, 0.2, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, [2.0, 3.0, 4.0, 0.0])
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glShadeModel(GL_FLAT)
    glPointSize(2.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPolygonMode(GL_FRONT, GL_FILL)
    glPolygonMode(GL_BACK, modes[mode])
    if cull:
        glEnable(GL_CULL_FACE)
    else:
        glDisable(GL_CULL_FACE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.2, 0.6, 1.0, 1.0])
    glMaterialfv(GL_BACK, GL_DIFFUSE, [1.0, 0.8, 0.2, 1.0])
    glPushMatrix()
    glTranslatef(-1.2, 0.0, 0.0)
    glRotatef(30.0, 1.0, 1.0, 0.0)
    glScalef(0.9, 0.9, 0.9)
    glutSolidIcosahedron()
    glPopMatrix()
    glPushMatrix()
    glTranslatef(1.2, 0.0, 0.0)
    glRotatef(20.0, 0.0, 1.0, 1.0)
    glFrontFace(GL_CW)                  # seen from inside: back faces show
    glutSolidOctahedron()
    glFrontFace(GL_CCW)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def keyboard(key, x, y):
    global mode, cull
    if key == b'm':
        mode = (mode + 1) % len(modes)
    elif key == b'c':
        cull = not cull
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(280, 160)
glutCreateWindow(b"polygon modes")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
