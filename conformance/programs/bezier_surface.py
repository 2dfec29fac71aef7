# pyfixedgl-compare: frames=3 keys=1:w,2:p
"""bezsurf.c / bezmesh.c style: a 4x4 Bezier patch by glMap2f with GL_AUTO_NORMAL, lit,
glMapGrid2f + glEvalMesh2 (GL_FILL; 'w' GL_LINE), its control points drawn as 5-pixel
GL_POINTS and the control net as line strips; a Bezier curve by glMap1f + glEvalMesh1
over glEvalCoord1f points ('p' toggles the curve's points)."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

ctrl = [[[1.5 * (u - 1.5), 1.5 * (v - 1.5), (2.0 if 0 < u < 3 and 0 < v < 3 else -1.0) * (1 if (u + v) % 2 else 0.6)]
         for v in range(4)] for u in range(4)]
curve = [[-3.5, -2.5, 0.0], [-2.0, 3.0, 0.0], [2.0, -3.0, 0.0], [3.5, 2.5, 0.0]]
wire = False
curve_points = True
spin = 0.0


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, ctrl)
    glEnable(GL_MAP2_VERTEX_3)
    glMapGrid2f(16, 0.0, 1.0, 16, 0.0, 1.0)
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, curve)
    glEnable(GL_MAP1_VERTEX_3)
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 0.0, 2.0, 1.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.6, 0.6, 0.6, 1.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 50.0)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(-60.0 + spin, 1.0, 0.3, 0.2)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEvalMesh2(GL_LINE if wire else GL_FILL, 0, 16, 0, 16)
    glDisable(GL_LIGHTING)
    glPointSize(5.0)
    glColor3f(1.0, 1.0, 0.0)
    glBegin(GL_POINTS)
    for row in ctrl:
        for p in row:
            glVertex3fv(p)
    glEnd()
    glColor3f(0.3, 0.6, 1.0)
    for row in ctrl:
        glBegin(GL_LINE_STRIP)
        for p in row:
            glVertex3f(*p)
        glEnd()
    glPopMatrix()
    glPushMatrix()
    glTranslatef(0.0, 0.0, 2.5)
    glScalef(0.5, 0.5, 0.5)
    glColor3f(1.0, 0.4, 0.4)
    glMapGrid1f(30, 0.0, 1.0)
    glEvalMesh1(GL_LINE, 0, 30)
    if curve_points:
        glPointSize(3.0)
        glColor3f(1.0, 1.0, 1.0)
        glBegin(GL_POINTS)
        for i in range(11):
            glEvalCoord1f(i / 10.0)
        glEnd()
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-4.0, 4.0, -4.0 * h / w, 4.0 * h / w, -10.0, 10.0)
    else:
        glOrtho(-4.0 * w / h, 4.0 * w / h, -4.0, 4.0, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global wire, curve_points, spin
    if key == b"w":
        wire = not wire
    elif key == b"p":
        curve_points = not curve_points
        spin += 25.0
    elif key == b"\x1b":
        sys.exit(0)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(300, 300)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0].encode())
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
