# pyfixedgl-compare: frames=3 keys=
"""Screenshots and buffer selection in a GLUT_DOUBLE window, as lecture code takes them:
frame by frame a lit sphere and cone are drawn after a depth-only pass
(glDrawBuffer(GL_NONE), then the colour pass with GL_LEQUAL); before the swap the back
buffer is read (glReadBuffer(GL_BACK), glReadPixels) and kept as a texture, and after the
swap the front buffer too (glReadBuffer(GL_FRONT): on Mesa GLX it is not the frame just
swapped but a buffer of its own, black here); the next frame shows both screenshots on
quads and a glCopyTexSubImage2D of the back buffer.  glLoadTransposeMatrixf places the
scene."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

W, H = 160, 120
TW, TH = 64, 64
frame = 0
textures = None
shots = {}


def init():
    global textures
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.5, 1.0, 1.0, 0.0])
    textures = glGenTextures(3)
    for t in textures:
        glBindTexture(GL_TEXTURE_2D, t)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, TW, TH, 0, GL_RGB, GL_UNSIGNED_BYTE, None)


def scene():
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50.0, W / float(H), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    # a translation by (0, 0, -6) and a shear, given row by row
    glLoadTransposeMatrixf([1.0, 0.2, 0.0, 0.0,
                            0.0, 1.0, 0.0, 0.0,
                            0.0, 0.0, 1.0, -6.0,
                            0.0, 0.0, 0.0, 1.0])
    glRotatef(25.0 * frame, 0.0, 1.0, 0.0)
    glEnable(GL_LIGHTING)
    glPushMatrix()
    glTranslatef(-0.9, 0.0, 0.0)
    glutSolidSphere(0.9, 20, 16)
    glPopMatrix()
    glTranslatef(1.0, -0.5, 0.0)
    glRotatef(-90.0, 1.0, 0.0, 0.0)
    glutSolidCone(0.7, 1.6, 16, 8)
    glDisable(GL_LIGHTING)


def quads():
    """The screenshots kept so far, on quads along the top."""
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, W, 0, H)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    for k, t in enumerate(textures):
        glBindTexture(GL_TEXTURE_2D, t)
        x = 4 + 52 * k
        glBegin(GL_QUADS)
        glTexCoord2f(0, 0); glVertex2f(x, 70)
        glTexCoord2f(1, 0); glVertex2f(x + 48, 70)
        glTexCoord2f(1, 1); glVertex2f(x + 48, 116)
        glTexCoord2f(0, 1); glVertex2f(x, 116)
        glEnd()
    glDisable(GL_TEXTURE_2D)


def display():
    global frame
    glClearColor(0.3, 0.3, 0.35, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    # depth-only pass, then the colour pass on the same depths
    glDrawBuffer(GL_NONE)
    scene()
    glDrawBuffer(GL_BACK)
    glDepthFunc(GL_LEQUAL)
    scene()
    glDepthFunc(GL_LESS)
    glDisable(GL_DEPTH_TEST)
    quads()
    glEnable(GL_DEPTH_TEST)
    # the screenshot of the back buffer, before the swap
    glReadBuffer(GL_BACK)
    glPixelStorei(GL_PACK_ALIGNMENT, 1)
    back = glReadPixels(40, 20, TW, TH, GL_RGB, GL_UNSIGNED_BYTE)
    glBindTexture(GL_TEXTURE_2D, textures[0])
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, TW, TH, GL_RGB, GL_UNSIGNED_BYTE, back)
    glBindTexture(GL_TEXTURE_2D, textures[2])
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 80, 0, TW, TH)
    glutSwapBuffers()
    # ... and of the front buffer, after it
    glReadBuffer(GL_FRONT)
    front = glReadPixels(40, 20, TW, TH, GL_RGB, GL_UNSIGNED_BYTE)
    glReadBuffer(GL_BACK)
    glBindTexture(GL_TEXTURE_2D, textures[1])
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, TW, TH, GL_RGB, GL_UNSIGNED_BYTE, front)
    frame += 1


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(W, H)
glutCreateWindow(b"screenshots")
init()
glutDisplayFunc(display)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
