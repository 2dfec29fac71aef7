# pyfixedgl-compare: frames=1
"""teapots.c (Red Book), smaller: twelve teapots of different materials (emerald, jade,
obsidian, pearl, ruby, turquoise, brass, bronze, chrome, copper, gold, silver); the teapot
is compiled once into a display list."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

teapotList = None

MATERIALS = [
    (0.0215, 0.1745, 0.0215, 0.07568, 0.61424, 0.07568, 0.633, 0.727811, 0.633, 0.6),
    (0.135, 0.2225, 0.1575, 0.54, 0.89, 0.63, 0.316228, 0.316228, 0.316228, 0.1),
    (0.05375, 0.05, 0.06625, 0.18275, 0.17, 0.22525, 0.332741, 0.328634, 0.346435, 0.3),
    (0.25, 0.20725, 0.20725, 1, 0.829, 0.829, 0.296648, 0.296648, 0.296648, 0.088),
    (0.1745, 0.01175, 0.01175, 0.61424, 0.04136, 0.04136, 0.727811, 0.626959, 0.626959, 0.6),
    (0.1, 0.18725, 0.1745, 0.396, 0.74151, 0.69102, 0.297254, 0.30829, 0.306678, 0.1),
    (0.329412, 0.223529, 0.027451, 0.780392, 0.568627, 0.113725, 0.992157, 0.941176, 0.807843,
     0.21794872),
    (0.2125, 0.1275, 0.054, 0.714, 0.4284, 0.18144, 0.393548, 0.271906, 0.166721, 0.2),
    (0.25, 0.25, 0.25, 0.4, 0.4, 0.4, 0.774597, 0.774597, 0.774597, 0.6),
    (0.19125, 0.0735, 0.0225, 0.7038, 0.27048, 0.0828, 0.256777, 0.137622, 0.086014, 0.1),
    (0.24725, 0.1995, 0.0745, 0.75164, 0.60648, 0.22648, 0.628281, 0.555802, 0.366065, 0.4),
    (0.19225, 0.19225, 0.19225, 0.50754, 0.50754, 0.50754, 0.508273, 0.508273, 0.508273, 0.4),
]


def init():
    global teapotList
    ambient = [0.0, 0.0, 0.0, 1.0]
    diffuse = [1.0, 1.0, 1.0, 1.0]
    position = [0.0, 3.0, 3.0, 0.0]
    lmodel_ambient = [0.2, 0.2, 0.2, 1.0]
    local_view = [0.0]
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse)
    glLightfv(GL_LIGHT0, GL_POSITION, position)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient)
    glLightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER, local_view)
    glFrontFace(GL_CW)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    glEnable(GL_DEPTH_TEST)
    teapotList = glGenLists(1)
    glNewList(teapotList, GL_COMPILE)
    glutSolidTeapot(1.0)
    glEndList()


def renderTeapot(x, y, m):
    glPushMatrix()
    glTranslatef(x, y, 0.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT, [m[0], m[1], m[2], 1.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [m[3], m[4], m[5], 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [m[6], m[7], m[8], 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, m[9] * 128.0)
    glCallList(teapotList)
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    for i, m in enumerate(MATERIALS):
        col, row = i // 4, i % 4
        renderTeapot(2.0 + col * 6.0, 14.0 - row * 4.0, m)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(0.0, 16.0, 0.0, 16.0 * h / w, -10.0, 10.0)
    else:
        glOrtho(0.0, 16.0 * w / h, 0.0, 16.0, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(240, 240)
glutInitWindowPosition(50, 50)
glutCreateWindow(sys.argv[0])
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()
