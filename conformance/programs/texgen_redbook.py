# pyfixedgl-compare: frames=4 keys=1:s,2:e,3:x
"""The Red Book's texgen.c as written: a 32-texel 1D stripe texture (glTexImage1D,
GL_TEXTURE_1D enabled) mapped by object-linear s on a lit glutSolidTeapot (the plane
x = 0), 'e' eye linear, 'o' object linear, 's' the slanted plane, 'x' back to x = 0."""
import sys
from OpenGL.GL import *
from OpenGL.GLUT import *

stripeImageWidth = 32
xequalzero = [1.0, 0.0, 0.0, 0.0]
slanted = [1.0, 1.0, 1.0, 0.0]
currentCoeff = xequalzero
currentGenMode = GL_OBJECT_LINEAR
currentPlane = GL_OBJECT_PLANE
texName = None


def makeStripeImage():
    image = bytearray()
    for j in range(stripeImageWidth):
        image += bytes((255 if j <= 4 else 0, 255 if j > 4 else 0, 0, 255))
    return bytes(image)


def init():
    global texName
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)

    stripeImage = makeStripeImage()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)

    texName = glGenTextures(1)
    glBindTexture(GL_TEXTURE_1D, texName)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, stripeImageWidth, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripeImage)

    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, currentGenMode)
    glTexGenfv(GL_S, currentPlane, currentCoeff)

    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_1D)
    glEnable(GL_CULL_FACE)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    glFrontFace(GL_CW)
    glCullFace(GL_BACK)
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(45.0, 0.0, 0.0, 1.0)
    glBindTexture(GL_TEXTURE_1D, texName)
    glutSolidTeapot(2.0)
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-3.5, 3.5, -3.5 * h / w, 3.5 * h / w, -3.5, 3.5)
    else:
        glOrtho(-3.5 * w / h, 3.5 * w / h, -3.5, 3.5, -3.5, 3.5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global currentGenMode, currentPlane, currentCoeff
    if key in (b'e', b'E'):
        currentGenMode, currentPlane = GL_EYE_LINEAR, GL_EYE_PLANE
    elif key in (b'o', b'O'):
        currentGenMode, currentPlane = GL_OBJECT_LINEAR, GL_OBJECT_PLANE
    elif key in (b's', b'S'):
        currentCoeff = slanted
    elif key in (b'x', b'X'):
        currentCoeff = xequalzero
    elif key == b'\x1b':
        sys.exit(0)
    else:
        return
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, currentGenMode)
    glTexGenfv(GL_S, currentPlane, currentCoeff)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(256, 256)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0])
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
