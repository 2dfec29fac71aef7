# pyfixedgl-compare: frames=6 keys=1:5,2:1,3:9,4:e,5:5
"""picksquare.c (Red Book): a 3x3 board of squares picked in selection mode; each pick
cycles the picked square's blue through 0, 1/3, 2/3.  The mouse callback picks at the
click; keys '1'..'9' click the centre of square 1..9 (row by row from the bottom left)
and 'e' the corner shared by four squares (four hits).  A bar at the top shows how many
hits the last pick returned."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

BUFSIZE = 512
board = [[0] * 3 for _ in range(3)]
last_hits = 0


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)


def draw_squares(mode):
    for i in range(3):
        if mode == GL_SELECT:
            glLoadName(i)
        for j in range(3):
            if mode == GL_SELECT:
                glPushName(j)
            glColor3f(i / 3.0, j / 3.0, board[i][j] / 3.0)
            glRecti(i, j, i + 1, j + 1)
            if mode == GL_SELECT:
                glPopName()


def process_hits(hits):
    """Every square under the pick region changes colour (the names are row, column)."""
    global last_hits
    last_hits = len(hits)
    for near, far, names in hits:
        ii, jj = names[0], names[1]
        board[ii][jj] = (board[ii][jj] + 1) % 3


def pick_squares(button, state, x, y):
    if button != GLUT_LEFT_BUTTON or state != GLUT_DOWN:
        return
    viewport = glGetIntegerv(GL_VIEWPORT)
    glSelectBuffer(BUFSIZE)
    glRenderMode(GL_SELECT)
    glInitNames()
    glPushName(0)
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    # a 5 x 5 pixel picking region around the cursor
    gluPickMatrix(x, viewport[3] - y, 5.0, 5.0, viewport)
    gluOrtho2D(0.0, 3.0, 0.0, 3.0)
    draw_squares(GL_SELECT)
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glFlush()
    process_hits(glRenderMode(GL_RENDER))
    glutPostRedisplay()


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    draw_squares(GL_RENDER)
    glColor3f(1.0, 1.0, 1.0)
    glRectf(0.05, 2.9, 0.05 + 0.25 * last_hits, 2.95)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, 3.0, 0.0, 3.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    w, h = glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)
    if key in b"123456789":
        k = int(key) - 1
        col, row = k % 3, k // 3
        pick_squares(GLUT_LEFT_BUTTON, GLUT_DOWN, int((col + 0.5) * w / 3), int(h - (row + 0.5) * h / 3))
    elif key == b"e":
        pick_squares(GLUT_LEFT_BUTTON, GLUT_DOWN, w // 3, h - h // 3)
    elif key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(120, 120)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0])
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMouseFunc(pick_squares)
glutKeyboardFunc(keyboard)
glutMainLoop()
