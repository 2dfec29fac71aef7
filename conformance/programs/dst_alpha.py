# pyfixedgl-compare: frames=2 keys=1:a
"""Destination alpha, as a blending lecture demonstrates the factors: a clear alpha,
glColorMask on alpha, GL_DST_ALPHA / GL_ONE_MINUS_DST_ALPHA blends, the alpha read back.
A GLUT window without GLUT_ALPHA has no alpha bits (GL_ALPHA_BITS 0 on Mesa's GLX), so
destination alpha is 1 everywhere; 'a' redraws (the window with GLUT_ALPHA: run with
the argument "alpha")."""
import sys
from OpenGL.GL import *
from OpenGL.GLUT import *
mode_alpha = "alpha" in sys.argv
step = 0
def quad(x0, y0, x1, y1):
    glBegin(GL_QUADS); glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1); glVertex2f(x0, y1); glEnd()
def display():
    glClearColor(0.2, 0.3, 0.4, 0.25)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glDisable(GL_BLEND)
    glColor4f(0.9, 0.1, 0.1, 0.5)
    quad(-0.9, -0.9, 0.0, 0.9)          # writes alpha 0.5 where there is alpha
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE)
    glColor4f(0.1, 0.9, 0.1, 0.8)
    quad(-0.9, -0.9, -0.5, 0.0)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glEnable(GL_BLEND)
    glBlendFunc(GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA)
    glColor4f(1.0, 1.0, 0.2, 1.0)
    quad(-0.5, -0.5, 0.9, 0.5)
    glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA)
    glColor4f(0.2, 0.2, 1.0, 0.3)
    quad(-0.2, 0.6, 0.9, 0.9)
    # the alpha read back, shown as a grey bar: 1.0 without alpha bits
    a = glReadPixels(40, 40, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE)
    glDisable(GL_BLEND)
    g = bytearray(a)[3] / 255.0
    glColor3f(g, g, g)
    quad(-0.95, -0.98, 0.95, -0.92)
    bits = glGetIntegerv(GL_ALPHA_BITS)
    glColor3f(0.0, 1.0 if bits else 0.0, 1.0)
    quad(0.92, 0.92, 0.98, 0.98)
    glutSwapBuffers()
def keyboard(key, x, y):
    glutPostRedisplay()
glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH | (GLUT_ALPHA if mode_alpha else 0))
glutInitWindowSize(160, 120)
glutCreateWindow(b"dst alpha")
glEnable(GL_DEPTH_TEST)
glDepthFunc(GL_ALWAYS)
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
