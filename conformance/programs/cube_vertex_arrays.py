# pyfixedgl-compare: frames=3
"""A colour cube from vertex arrays: glVertexPointer/glColorPointer with numpy arrays and
glDrawElements(GL_QUADS, ...); rotated by the idle callback; back faces culled."""
import sys
import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

vertices = np.array([[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1],
                     [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]], dtype=np.float32)
colors = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0],
                   [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], dtype=np.float32)
indices = np.array([0, 3, 2, 1, 2, 3, 7, 6, 0, 4, 7, 3, 1, 2, 6, 5, 4, 5, 6, 7, 0, 1, 5, 4],
                   dtype=np.uint8)
theta = [0.0, 0.0, 0.0]
axis = 2


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glRotatef(theta[0], 1.0, 0.0, 0.0)
    glRotatef(theta[1], 0.0, 1.0, 0.0)
    glRotatef(theta[2], 0.0, 0.0, 1.0)
    glDrawElements(GL_QUADS, 24, GL_UNSIGNED_BYTE, indices)
    glutSwapBuffers()


def spinCube():
    theta[axis] += 20.0
    theta[0] += 7.0
    glutPostRedisplay()


def myReshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-2.0, 2.0, -2.0 * h / w, 2.0 * h / w, -10.0, 10.0)
    else:
        glOrtho(-2.0 * w / h, 2.0 * w / h, -2.0, 2.0, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(200, 200)
glutCreateWindow(b"colorcube")
glutReshapeFunc(myReshape)
glutDisplayFunc(display)
glutIdleFunc(spinCube)
glEnable(GL_DEPTH_TEST)
glEnable(GL_CULL_FACE)
glEnableClientState(GL_COLOR_ARRAY)
glEnableClientState(GL_VERTEX_ARRAY)
glVertexPointer(3, GL_FLOAT, 0, vertices)
glColorPointer(3, GL_FLOAT, 0, colors)
glClearColor(1.0, 1.0, 1.0, 1.0)
glColor3f(1.0, 1.0, 1.0)
glutMainLoop()
