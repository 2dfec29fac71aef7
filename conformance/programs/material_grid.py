# pyfixedgl-compare: frames=1
"""material.c (Red Book): twelve spheres, three rows by four columns of material settings:
no ambient / grey ambient / coloured ambient, then diffuse only, + specular low shininess,
+ specular high shininess, + emission."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    ambient = [0.0, 0.0, 0.0, 1.0]
    diffuse = [1.0, 1.0, 1.0, 1.0]
    position = [0.0, 3.0, 2.0, 0.0]
    lmodel_ambient = [0.4, 0.4, 0.4, 1.0]
    local_view = [0.0]
    glClearColor(0.0, 0.1, 0.1, 0.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse)
    glLightfv(GL_LIGHT0, GL_POSITION, position)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient)
    glLightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER, local_view)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)


no_mat = [0.0, 0.0, 0.0, 1.0]
mat_ambient = [0.7, 0.7, 0.7, 1.0]
mat_ambient_color = [0.8, 0.8, 0.2, 1.0]
mat_diffuse = [0.1, 0.5, 0.8, 1.0]
mat_specular = [1.0, 1.0, 1.0, 1.0]
no_shininess = [0.0]
low_shininess = [5.0]
high_shininess = [100.0]
mat_emission = [0.3, 0.2, 0.2, 0.0]


def sphere(x, y, ambient, specular, shininess, emission):
    glPushMatrix()
    glTranslatef(x, y, 0.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse)
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular)
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess)
    glMaterialfv(GL_FRONT, GL_EMISSION, emission)
    glutSolidSphere(1.0, 16, 16)
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    for row, (y, amb) in enumerate(((3.0, no_mat), (0.0, mat_ambient), (-3.0, mat_ambient_color))):
        sphere(-3.75, y, amb, no_mat, no_shininess, no_mat)
        sphere(-1.25, y, amb, mat_specular, low_shininess, no_mat)
        sphere(1.25, y, amb, mat_specular, high_shininess, no_mat)
        sphere(3.75, y, amb, no_mat, no_shininess, mat_emission)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-6.0, 6.0, -3.0 * (h * 2) / w, 3.0 * (h * 2) / w, -10.0, 10.0)
    else:
        glOrtho(-6.0, 6.0, -6.0 * h / w, 6.0 * h / w, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(320, 240)
glutCreateWindow(b"material")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()
