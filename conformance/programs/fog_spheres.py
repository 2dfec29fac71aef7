# pyfixedgl-compare: frames=4 keys=1:f,2:f,3:f
"""fog.c (Red Book): five red spheres receding into fog; 'f' cycles the fog mode
GL_EXP -> GL_EXP2 -> GL_LINEAR -> GL_EXP."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

fogMode = GL_EXP


def init():
    global fogMode
    position = [0.5, 0.5, 3.0, 0.0]
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, position)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    mat = [0.1745, 0.01175, 0.01175]
    glMaterialfv(GL_FRONT, GL_AMBIENT, mat)
    mat = [0.61424, 0.04136, 0.04136]
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat)
    mat = [0.727811, 0.626959, 0.626959]
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat)
    glMaterialf(GL_FRONT, GL_SHININESS, 0.6 * 128.0)
    glEnable(GL_FOG)
    fogColor = [0.5, 0.5, 0.5, 1.0]
    fogMode = GL_EXP
    glFogi(GL_FOG_MODE, fogMode)
    glFogfv(GL_FOG_COLOR, fogColor)
    glFogf(GL_FOG_DENSITY, 0.35)
    glHint(GL_FOG_HINT, GL_DONT_CARE)
    glFogf(GL_FOG_START, 1.0)
    glFogf(GL_FOG_END, 5.0)
    glClearColor(0.5, 0.5, 0.5, 1.0)


def renderSphere(x, y, z):
    glPushMatrix()
    glTranslatef(x, y, z)
    glutSolidSphere(0.4, 16, 16)
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    renderSphere(-2., -0.5, -1.0)
    renderSphere(-1., -0.5, -2.0)
    renderSphere(0., -0.5, -3.0)
    renderSphere(1., -0.5, -4.0)
    renderSphere(2., -0.5, -5.0)
    glFlush()
    glutSwapBuffers()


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


def keyboard(key, x, y):
    global fogMode
    if key in (b'f', b'F'):
        if fogMode == GL_EXP:
            fogMode = GL_EXP2
        elif fogMode == GL_EXP2:
            fogMode = GL_LINEAR
        elif fogMode == GL_LINEAR:
            fogMode = GL_EXP
        glFogi(GL_FOG_MODE, fogMode)
        glutPostRedisplay()
    elif key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(250, 150)
glutCreateWindow(b"fog")
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutMainLoop()
