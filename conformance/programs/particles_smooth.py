# pyfixedgl-compare: frames=4 keys=2:a
"""A particle fountain: 600 seeded particles integrated in the idle callback, drawn as
round GL_POINT_SMOOTH points of several sizes with additive blending (GL_SRC_ALPHA,
GL_ONE) and the depth mask off, fading by alpha; a smooth, 2-pixel GL_LINE_SMOOTH trail
for a few; a lit ground disc by gluDisk.  'a' switches to GL_ONE_MINUS_SRC_ALPHA blending
and square points."""
import random
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

random.seed(7)
N = 600
parts = []
additive = True
quad = None


def spawn():
    return [random.uniform(-0.05, 0.05), 0.0, random.uniform(-0.05, 0.05),
            random.uniform(-0.6, 0.6), random.uniform(2.5, 4.0), random.uniform(-0.6, 0.6),
            random.uniform(0.0, 1.0)]


def init():
    global quad
    for _ in range(N):
        p = spawn()
        for _ in range(random.randint(0, 60)):
            step(p, 1.0 / 60.0)
        parts.append(p)
    glClearColor(0.02, 0.02, 0.05, 1.0)
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 3.0, 2.0, 0.0))
    glEnable(GL_LIGHT0)
    quad = gluNewQuadric()


def step(p, dt):
    p[4] -= 4.0 * dt
    p[0] += p[3] * dt
    p[1] += p[4] * dt
    p[2] += p[5] * dt
    p[6] += 0.4 * dt
    if p[1] < 0.0 or p[6] > 1.0:
        p[:] = spawn()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 1.8, 5.0, 0.0, 1.2, 0.0, 0.0, 1.0, 0.0)
    glEnable(GL_LIGHTING)
    glPushMatrix()
    glRotatef(-90.0, 1.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.3, 0.4, 0.3, 1.0))
    gluDisk(quad, 0.0, 2.5, 32, 4)
    glPopMatrix()
    glDisable(GL_LIGHTING)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE if additive else GL_ONE_MINUS_SRC_ALPHA)
    glDepthMask(GL_FALSE)
    if additive:
        glEnable(GL_POINT_SMOOTH)
    else:
        glDisable(GL_POINT_SMOOTH)
    for size, lo, hi in ((2.0, 0, 200), (4.0, 200, 400), (6.5, 400, N)):
        glPointSize(size)
        glBegin(GL_POINTS)
        for p in parts[lo:hi]:
            glColor4f(1.0, 0.5 + 0.5 * p[6], 0.2, 1.0 - p[6])
            glVertex3f(p[0], p[1], p[2])
        glEnd()
    glDisable(GL_POINT_SMOOTH)
    glEnable(GL_LINE_SMOOTH)
    glLineWidth(2.0)
    glBegin(GL_LINES)
    for p in parts[:40]:
        glColor4f(0.4, 0.7, 1.0, 0.8)
        glVertex3f(p[0], p[1], p[2])
        glColor4f(0.4, 0.7, 1.0, 0.0)
        glVertex3f(p[0] - 0.1 * p[3], p[1] - 0.1 * p[4], p[2] - 0.1 * p[5])
    glEnd()
    glDisable(GL_LINE_SMOOTH)
    glDepthMask(GL_TRUE)
    glDisable(GL_BLEND)
    glutSwapBuffers()


def idle():
    for p in parts:
        step(p, 1.0 / 60.0)
    glutPostRedisplay()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50.0, w / float(h), 0.5, 50.0)
    glMatrixMode(GL_MODELVIEW)


def keyboard(key, x, y):
    global additive
    if key == b"a":
        additive = not additive
    elif key in (b"q", b"\x1b"):
        sys.exit(0)


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH)
glutInitWindowSize(320, 240)
glutCreateWindow("particles")
init()
glutDisplayFunc(display)
glutIdleFunc(idle)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
