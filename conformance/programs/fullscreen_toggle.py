# pyfixedgl-compare: frames=6 keys=1:f,3:f,4:r
"""Full screen by key, as course code does it: glutFullScreen at start-up, 'f'
glutFullScreenToggle, 'r' glutReshapeWindow; the reshape callback keeps the aspect
(gluPerspective) and the frame counter shows which size each display saw."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

frame = 0


def display():
    global frame
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glRotatef(20.0 * frame, 0.0, 1.0, 0.0)
    glutSolidTeapot(1.0)
    glDisable(GL_LIGHTING)
    glColor3f(1.0, 1.0, 0.0)
    glWindowPos2i(10, 10)
    w, h = glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)
    glutBitmapString(GLUT_BITMAP_9_BY_15, ("frame %d: %d x %d" % (frame, w, h)).encode())
    glEnable(GL_LIGHTING)
    frame += 1
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / float(h), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def keyboard(key, x, y):
    if key == b"f":
        glutFullScreenToggle()
    elif key == b"r":
        glutReshapeWindow(300, 200)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(240, 180)
glutCreateWindow(b"full screen")
glutFullScreen()
glClearColor(0.1, 0.1, 0.2, 1.0)
glEnable(GL_DEPTH_TEST)
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
