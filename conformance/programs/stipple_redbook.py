# pyfixedgl-compare: frames=2 keys=1:s
"""Red Book lines.c: glLineStipple patterns (dotted, dashed, dash/dot/dash), wide stippled
lines, a stippled GL_LINE_STRIP whose pattern runs on across segments, and separate
GL_LINES segments restarting it; 's' switches the outlines of a polygon to stippled."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

outline_stipple = False


def draw_one_line(x1, y1, x2, y2):
    glBegin(GL_LINES)
    glVertex2f(x1, y1)
    glVertex2f(x2, y2)
    glEnd()


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)                 # all lines in white
    glEnable(GL_LINE_STIPPLE)
    # 1st row, 3 lines, each with a different stipple
    glLineStipple(1, 0x0101)                 # dotted
    draw_one_line(50.0, 125.0, 150.0, 125.0)
    glLineStipple(1, 0x00FF)                 # dashed
    draw_one_line(150.0, 125.0, 250.0, 125.0)
    glLineStipple(1, 0x1C47)                 # dash/dot/dash
    draw_one_line(250.0, 125.0, 350.0, 125.0)
    # 2nd row, 3 wide lines, each with a different stipple
    glLineWidth(5.0)
    glLineStipple(1, 0x0101)
    draw_one_line(50.0, 100.0, 150.0, 100.0)
    glLineStipple(1, 0x00FF)
    draw_one_line(150.0, 100.0, 250.0, 100.0)
    glLineStipple(1, 0x1C47)
    draw_one_line(250.0, 100.0, 350.0, 100.0)
    glLineWidth(1.0)
    # 3rd row, 6 lines, with dash/dot/dash stipple as part of a single connected line strip
    glLineStipple(1, 0x1C47)
    glBegin(GL_LINE_STRIP)
    for i in range(7):
        glColor3f(1.0, 0.3 + 0.1 * i, 0.2 * i / 2.0)
        glVertex2f(50.0 + i * 50.0, 75.0)
    glEnd()
    # 4th row, 6 independent lines with the same stipple
    for i in range(6):
        glColor3f(0.2 + 0.15 * i, 1.0, 0.5)
        draw_one_line(50.0 + i * 50.0, 50.0, 50.0 + (i + 1) * 50.0, 50.0)
    # 5th row, 1 line, with dash/dot/dash stipple and a stipple repeat factor of 5
    glLineStipple(5, 0x1C47)
    glColor3f(0.4, 0.6, 1.0)
    draw_one_line(50.0, 25.0, 350.0, 25.0)
    # a polygon outline, stippled after 's'
    if not outline_stipple:
        glDisable(GL_LINE_STIPPLE)
    glLineStipple(2, 0x0F0F)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glColor3f(1.0, 0.8, 0.0)
    glBegin(GL_POLYGON)
    for x, y in ((120, 140), (280, 140), (330, 150), (200, 148), (70, 150)):
        glVertex2f(x, y)
    glEnd()
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    glDisable(GL_LINE_STIPPLE)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, float(w), 0.0, float(h))


def keyboard(key, x, y):
    global outline_stipple
    if key == b"s":
        outline_stipple = not outline_stipple
        glutPostRedisplay()
    elif key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(400, 160)
glutInitWindowPosition(100, 100)
glutCreateWindow(b"lines")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
