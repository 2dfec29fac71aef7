#!/usr/bin/env python
"""lightmaterial.py -- Phong lighting and materials, lecture style (PyOpenGL + GLUT).

A 4 x 3 grid of spheres, one material each: plastics of rising shininess (top row), metals
(middle row), stones and gems (bottom row).  Two lights: a white directional key light
(GL_LIGHT0) and a small blue point light (GL_LIGHT1) with attenuation that circles the grid.

Keys: 1 / 2 toggle the lights, s smooth/flat shading, l local viewer, t teapots/spheres,
arrows turn the grid, space stops/starts the light, ESC or q quits.

Runs unchanged on PyOpenGL + freeglut, or headless on pyfixedgl:
    python -m pyfixedgl run demos/lightmaterial.py --out out/
    python -m pyfixedgl run demos/lightmaterial.py --frames 30 --keys "10:2,20:t" --out out/
"""
import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

WIDTH, HEIGHT = 640, 480

#            name        ambient                  diffuse                  specular              shininess
MATERIALS = [
    ("red plastic",    (0.0, 0.0, 0.0, 1.0),    (0.5, 0.0, 0.0, 1.0),    (0.7, 0.6, 0.6, 1.0),    8.0),
    ("green plastic",  (0.0, 0.0, 0.0, 1.0),    (0.1, 0.35, 0.1, 1.0),   (0.45, 0.55, 0.45, 1.0), 24.0),
    ("cyan plastic",   (0.0, 0.1, 0.06, 1.0),   (0.0, 0.51, 0.51, 1.0),  (0.5, 0.5, 0.5, 1.0),    48.0),
    ("white plastic",  (0.0, 0.0, 0.0, 1.0),    (0.55, 0.55, 0.55, 1.0), (0.7, 0.7, 0.7, 1.0),    96.0),
    ("brass",          (0.33, 0.22, 0.03, 1.0), (0.78, 0.57, 0.11, 1.0), (0.99, 0.94, 0.81, 1.0), 27.9),
    ("bronze",         (0.21, 0.13, 0.05, 1.0), (0.71, 0.43, 0.18, 1.0), (0.39, 0.27, 0.17, 1.0), 25.6),
    ("chrome",         (0.25, 0.25, 0.25, 1.0), (0.4, 0.4, 0.4, 1.0),    (0.77, 0.77, 0.77, 1.0), 76.8),
    ("gold",           (0.25, 0.2, 0.07, 1.0),  (0.75, 0.61, 0.23, 1.0), (0.63, 0.56, 0.37, 1.0), 51.2),
    ("ruby",           (0.17, 0.01, 0.01, 1.0), (0.61, 0.04, 0.04, 1.0), (0.73, 0.63, 0.63, 1.0), 76.8),
    ("emerald",        (0.02, 0.17, 0.02, 1.0), (0.08, 0.61, 0.08, 1.0), (0.63, 0.73, 0.63, 1.0), 76.8),
    ("jade",           (0.14, 0.22, 0.16, 1.0), (0.54, 0.89, 0.63, 1.0), (0.32, 0.32, 0.32, 1.0), 12.8),
    ("obsidian",       (0.05, 0.05, 0.07, 1.0), (0.18, 0.17, 0.23, 1.0), (0.33, 0.33, 0.35, 1.0), 38.4),
]

light0_on = True
light1_on = True
smooth = True
local_viewer = False
teapots = False
moving = True
spin_x, spin_y = 15.0, 0.0
quadric = None


def init():
    global quadric
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_NORMALIZE)

    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.15, 0.15, 0.15, 1.0])

    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])

    glLightfv(GL_LIGHT1, GL_AMBIENT, [0.0, 0.0, 0.05, 1.0])
    glLightfv(GL_LIGHT1, GL_DIFFUSE, [0.3, 0.4, 1.0, 1.0])
    glLightfv(GL_LIGHT1, GL_SPECULAR, [0.6, 0.7, 1.0, 1.0])
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1.0)
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.05)
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.01)

    quadric = gluNewQuadric()
    gluQuadricNormals(quadric, GLU_SMOOTH)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / float(h or 1), 1.0, 50.0)
    glMatrixMode(GL_MODELVIEW)


def set_material(ambient, diffuse, specular, shininess):
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse)
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular)
    glMaterialf(GL_FRONT, GL_SHININESS, shininess)


def draw_object():
    if teapots:
        glutSolidTeapot(0.7)
    else:
        gluSphere(quadric, 0.8, 32, 20)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glShadeModel(GL_SMOOTH if smooth else GL_FLAT)
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE if local_viewer else GL_FALSE)

    glLoadIdentity()
    gluLookAt(0.0, 0.0, 12.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)

    # the key light is fixed to the eye; the point light moves with the scene
    t = glutGet(GLUT_ELAPSED_TIME) / 1000.0 if moving else 0.0
    glPushMatrix()
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, [-1.0, 1.0, 1.0, 0.0])
    glPopMatrix()

    glRotatef(spin_x, 1.0, 0.0, 0.0)
    glRotatef(spin_y, 0.0, 1.0, 0.0)
    glLightfv(GL_LIGHT1, GL_POSITION, [4.5 * math.cos(t), 3.0 * math.sin(t), 3.0, 1.0])

    for light, on in ((GL_LIGHT0, light0_on), (GL_LIGHT1, light1_on)):
        if on:
            glEnable(light)
        else:
            glDisable(light)

    for i, (name, ambient, diffuse, specular, shininess) in enumerate(MATERIALS):
        row, col = divmod(i, 4)
        glPushMatrix()
        glTranslatef(-3.3 + 2.2 * col, 2.2 - 2.2 * row, 0.0)
        set_material(ambient, diffuse, specular, shininess)
        draw_object()
        glPopMatrix()

    glutSwapBuffers()


def idle():
    if moving:
        glutPostRedisplay()


def keyboard(key, x, y):
    global light0_on, light1_on, smooth, local_viewer, teapots, moving
    if key in (b'\x1b', b'q'):
        sys.exit(0)
    elif key == b'1':
        light0_on = not light0_on
    elif key == b'2':
        light1_on = not light1_on
    elif key == b's':
        smooth = not smooth
    elif key == b'l':
        local_viewer = not local_viewer
    elif key == b't':
        teapots = not teapots
    elif key == b' ':
        moving = not moving
    glutPostRedisplay()


def special(key, x, y):
    global spin_x, spin_y
    if key == GLUT_KEY_LEFT:
        spin_y -= 10.0
    elif key == GLUT_KEY_RIGHT:
        spin_y += 10.0
    elif key == GLUT_KEY_UP:
        spin_x -= 10.0
    elif key == GLUT_KEY_DOWN:
        spin_x += 10.0
    glutPostRedisplay()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(WIDTH, HEIGHT)
    glutInitWindowPosition(100, 100)
    glutCreateWindow(b"Light and material")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutSpecialFunc(special)
    glutIdleFunc(idle)
    glutMainLoop()


if __name__ == "__main__":
    main()
