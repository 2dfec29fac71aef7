# pyfixedgl-compare: frames=3 keys=
"""Front-buffer drawing in a GLUT_DOUBLE window, as rubber-band and overlay lecture code
does it: each frame draws a lit, rotating torus into the back buffer, then an XOR
rubber-band rectangle straight into the front buffer (glDrawBuffer(GL_FRONT), glLogicOp
GL_XOR, glFlush), a banner into both buffers (GL_FRONT_AND_BACK), and copies the lower-
left part of what the front buffer holds into the back buffer (glReadBuffer(GL_FRONT),
glCopyPixels) so that the frame shows it.  On Mesa GLX the front buffer GL reads is its
own buffer, black at first, which glutSwapBuffers leaves alone: the rubber bands XORed in
earlier frames pile up (and cancel) there."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

W, H = 200, 150
frame = 0


def init():
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 2.0, 0.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.9, 0.5, 0.2, 1.0])


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(h), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def rubber_band(x0, y0, x1, y1):
    """An XOR rectangle in window coordinates, straight into the front buffer."""
    glDrawBuffer(GL_FRONT)
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glEnable(GL_COLOR_LOGIC_OP)
    glLogicOp(GL_XOR)
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    gluOrtho2D(0, W, 0, H)
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()
    glColor3f(1.0, 1.0, 1.0)
    glBegin(GL_LINE_LOOP)
    glVertex2f(x0 + 0.5, y0 + 0.5)
    glVertex2f(x1 + 0.5, y0 + 0.5)
    glVertex2f(x1 + 0.5, y1 + 0.5)
    glVertex2f(x0 + 0.5, y1 + 0.5)
    glEnd()
    glRecti(x0 + 4, y0 + 4, x0 + 24, y0 + 14)
    glDisable(GL_COLOR_LOGIC_OP)
    # a banner in both buffers
    glDrawBuffer(GL_FRONT_AND_BACK)
    glColor3f(0.2, 0.8, 0.3)
    glRecti(0, H - 12, W, H)
    glPopMatrix()
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)
    glFlush()
    glDrawBuffer(GL_BACK)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)


def display():
    global frame
    glClearColor(0.1, 0.1, 0.25, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0, 0, 6, 0, 0, 0, 0, 1, 0)
    glRotatef(30.0 * frame, 0.0, 1.0, 0.3)
    glutSolidTorus(0.5, 1.3, 16, 24)
    rubber_band(20 + 15 * frame, 20 + 5 * frame, 150 - 10 * frame, 110)
    # what the front buffer holds, into the lower left of the frame
    glReadBuffer(GL_FRONT)
    glWindowPos2i(0, 0)
    glDisable(GL_DEPTH_TEST)
    glCopyPixels(0, 0, W // 2, H // 2, GL_COLOR)
    glEnable(GL_DEPTH_TEST)
    glReadBuffer(GL_BACK)
    glutSwapBuffers()
    frame += 1


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(W, H)
glutCreateWindow(b"front overlay")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
