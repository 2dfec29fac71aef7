# pyfixedgl-compare: frames=1
"""quadric.c (Red Book): gluSphere (GLU_FILL, smooth normals, lit), gluCylinder (GLU_FILL,
flat normals, lit), gluDisk (GLU_LINE, unlit) and gluPartialDisk (GLU_SILHOUETTE), each
in a display list."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

startList = None


def init():
    global startList
    mat_ambient = [0.5, 0.5, 0.5, 1.0]
    mat_specular = [1.0, 1.0, 1.0, 1.0]
    mat_shininess = [50.0]
    light_position = [1.0, 1.0, 1.0, 0.0]
    model_ambient = [0.5, 0.5, 0.5, 1.0]
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient)
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular)
    glMaterialfv(GL_FRONT, GL_SHININESS, mat_shininess)
    glLightfv(GL_LIGHT0, GL_POSITION, light_position)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)

    startList = glGenLists(4)
    qobj = gluNewQuadric()
    gluQuadricDrawStyle(qobj, GLU_FILL)
    gluQuadricNormals(qobj, GLU_SMOOTH)
    glNewList(startList, GL_COMPILE)
    gluSphere(qobj, 0.75, 15, 10)
    glEndList()

    gluQuadricDrawStyle(qobj, GLU_FILL)
    gluQuadricNormals(qobj, GLU_FLAT)
    glNewList(startList + 1, GL_COMPILE)
    gluCylinder(qobj, 0.5, 0.3, 1.0, 15, 5)
    glEndList()

    gluQuadricDrawStyle(qobj, GLU_LINE)
    gluQuadricNormals(qobj, GLU_NONE)
    glNewList(startList + 2, GL_COMPILE)
    gluDisk(qobj, 0.25, 1.0, 20, 4)
    glEndList()

    gluQuadricDrawStyle(qobj, GLU_SILHOUETTE)
    gluQuadricNormals(qobj, GLU_NONE)
    glNewList(startList + 3, GL_COMPILE)
    gluPartialDisk(qobj, 0.0, 1.0, 20, 4, 0.0, 225.0)
    glEndList()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()

    glEnable(GL_LIGHTING)
    glShadeModel(GL_SMOOTH)
    glTranslatef(-1.0, -1.0, 0.0)
    glCallList(startList)

    glShadeModel(GL_FLAT)
    glTranslatef(0.0, 2.0, 0.0)
    glPushMatrix()
    glRotatef(300.0, 1.0, 0.0, 0.0)
    glCallList(startList + 1)
    glPopMatrix()

    glDisable(GL_LIGHTING)
    glColor3f(0.0, 1.0, 1.0)
    glTranslatef(2.0, -2.0, 0.0)
    glCallList(startList + 2)

    glColor3f(1.0, 1.0, 0.0)
    glTranslatef(0.0, 2.0, 0.0)
    glCallList(startList + 3)

    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-2.5, 2.5, -2.5 * h / w, 2.5 * h / w, -10.0, 10.0)
    else:
        glOrtho(-2.5 * w / h, 2.5 * w / h, -2.5, 2.5, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(250, 250)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0])
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
