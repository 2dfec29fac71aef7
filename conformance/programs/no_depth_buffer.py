# pyfixedgl-compare: frames=1
"""A classic student mistake: glEnable(GL_DEPTH_TEST) in a window created without
GLUT_DEPTH.  There is no depth buffer, so the depth test does nothing (GL 1.5 4.1.6) and
the last-drawn sphere covers the nearer one, as it does on Mesa.  Reading, drawing or
copying depth pixels is then an error (GL_INVALID_OPERATION): the program catches the
GLError PyOpenGL raises and shows each error code and GL_DEPTH_BITS as a grey square."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_COLOR_MATERIAL)
    glPushMatrix()
    glTranslatef(-0.3, 0.0, 0.5)          # the nearer sphere, drawn first
    glColor3f(0.9, 0.3, 0.2)
    glutSolidSphere(0.6, 24, 16)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(0.3, 0.0, -0.5)
    glColor3f(0.2, 0.4, 0.9)
    glutSolidSphere(0.6, 24, 16)
    glPopMatrix()
    codes = [glGetIntegerv(GL_DEPTH_BITS)]
    for attempt in (lambda: glReadPixels(0, 0, 4, 4, GL_DEPTH_COMPONENT, GL_FLOAT),
                    lambda: glDrawPixels(2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, b"\0" * 16),
                    lambda: glCopyPixels(0, 0, 4, 4, GL_DEPTH)):
        try:
            attempt()
            codes.append(glGetError())
        except GLError as err:
            codes.append(err.err)
    glDisable(GL_LIGHTING)
    for k, code in enumerate(codes):
        glColor3ub((code & 7) * 32, ((code >> 3) & 7) * 32, 40 if code else 200)
        glRectf(-1.4 + 0.3 * k, -1.4, -1.2 + 0.3 * k, -1.2)
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(128, 128)
glutCreateWindow(b"no depth buffer")
glMatrixMode(GL_PROJECTION)
glOrtho(-1.5, 1.5, -1.5, 1.5, -2.0, 2.0)
glMatrixMode(GL_MODELVIEW)
glutDisplayFunc(display)
glutMainLoop()
