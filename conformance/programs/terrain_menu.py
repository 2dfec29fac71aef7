# pyfixedgl-compare: frames=3 keys=1:f,2:l
"""A height-field terrain from a seeded value-noise grid, as course projects draw one:
glColorMaterial with per-vertex colours by height, per-vertex normals from central
differences, GL_TRIANGLE_STRIPs through glInterleavedArrays(GL_C4F_N3F_V3F) +
glDrawArrays, GL_LINEAR fog ('f' cycles the fog mode), a glutBitmapString HUD drawn in a
glOrtho overlay with glRasterPos2i, a right-button GLUT menu (glutCreateMenu,
glutAddMenuEntry, glutAddSubMenu, glutAttachMenu) and 'l' for wireframe through
glPolygonMode."""
import math
import random
import sys
import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

G = 33
random.seed(3)
fog_modes = [GL_LINEAR, GL_EXP, GL_EXP2]
fog_index = 0
wire = False
width, height = 320, 240
strips = []


def noise_grid():
    coarse = [[random.random() for _ in range(5)] for _ in range(5)]
    h = np.zeros((G, G))
    for i in range(G):
        for j in range(G):
            u, v = i / (G - 1) * 4, j / (G - 1) * 4
            i0, j0 = min(int(u), 3), min(int(v), 3)
            fu, fv = u - i0, v - j0
            fu, fv = fu * fu * (3 - 2 * fu), fv * fv * (3 - 2 * fv)
            a = coarse[i0][j0] * (1 - fu) + coarse[i0 + 1][j0] * fu
            b = coarse[i0][j0 + 1] * (1 - fu) + coarse[i0 + 1][j0 + 1] * fu
            h[i, j] = (a * (1 - fv) + b * fv) * 1.6
    return h


def build():
    h = noise_grid()
    xs = np.linspace(-4.0, 4.0, G)
    for i in range(G - 1):
        rows = []
        for j in range(G):
            for ii in (i + 1, i):
                hx = h[min(ii + 1, G - 1), j] - h[max(ii - 1, 0), j]
                hz = h[ii, min(j + 1, G - 1)] - h[ii, max(j - 1, 0)]
                n = np.array([-hx, 2 * 8.0 / (G - 1), -hz])
                n /= np.linalg.norm(n)
                t = h[ii, j] / 1.6
                col = (0.2 + 0.6 * t, 0.5 + 0.3 * (1 - abs(t - 0.5)), 0.2 + 0.2 * (1 - t), 1.0)
                rows.append(list(col) + list(n) + [xs[ii], h[ii, j], xs[j]])
        strips.append(np.array(rows, np.float32))


def menu(value):
    global fog_index, wire
    if value < 3:
        fog_index = value
    elif value == 3:
        wire = not wire
    elif value == 9:
        sys.exit(0)
    glutPostRedisplay()
    return 0


def hud():
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    glOrtho(0, width, 0, height, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()
    glDisable(GL_LIGHTING)
    glDisable(GL_FOG)
    glDisable(GL_DEPTH_TEST)
    glColor3f(1.0, 1.0, 0.6)
    glRasterPos2i(8, height - 20)
    name = {GL_LINEAR: "LINEAR", GL_EXP: "EXP", GL_EXP2: "EXP2"}[fog_modes[fog_index]]
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, ("fog: %s" % name).encode())
    glRasterPos2i(8, 8)
    glutBitmapString(GLUT_BITMAP_8_BY_13, b"right button: menu")
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glPopMatrix()
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 4.0, 7.5, 0.0, 0.3, 0.0, 0.0, 1.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, (-0.5, 1.0, 0.3, 0.0))
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, fog_modes[fog_index])
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE if wire else GL_FILL)
    for s in strips:
        glInterleavedArrays(GL_C4F_N3F_V3F, 0, s)
        glDrawArrays(GL_TRIANGLE_STRIP, 0, len(s))
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    hud()
    glutSwapBuffers()


def reshape(w, h):
    global width, height
    width, height = w, h
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(h), 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)


def keyboard(key, x, y):
    global fog_index, wire
    if key == b"f":
        fog_index = (fog_index + 1) % 3
    elif key == b"l":
        wire = not wire
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(width, height)
glutCreateWindow(b"terrain")
build()
glClearColor(0.6, 0.7, 0.8, 1.0)
glEnable(GL_DEPTH_TEST)
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glEnable(GL_COLOR_MATERIAL)
glEnable(GL_NORMALIZE)
glFogfv(GL_FOG_COLOR, (0.6, 0.7, 0.8, 1.0))
glFogf(GL_FOG_START, 4.0)
glFogf(GL_FOG_END, 14.0)
glFogf(GL_FOG_DENSITY, 0.12)
glHint(GL_FOG_HINT, GL_NICEST)
fog_sub = glutCreateMenu(menu)
glutAddMenuEntry("linear", 0)
glutAddMenuEntry("exp", 1)
glutAddMenuEntry("exp2", 2)
glutCreateMenu(menu)
glutAddSubMenu("fog", fog_sub)
glutAddMenuEntry("wireframe", 3)
glutAddMenuEntry("quit", 9)
glutAttachMenu(GLUT_RIGHT_BUTTON)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
