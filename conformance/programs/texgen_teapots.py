# pyfixedgl-compare: frames=3 keys=1:e,2:s size=240x140
"""The Red Book's texgen.c (contour stripes on a lit glutSolidTeapot: object-linear s
with the plane x = 0, 'e' eye linear, 'o' object linear, 's' the slanted plane, 'x' back
to x = 0) with its stripe texture as a 32x1 2D image (1D textures are not
supported), next to a sphere-mapped gluSphere (GL_SPHERE_MAP on s and t, an
environment checkerboard) under a rotation."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

STRIPE_WIDTH = 32
xequalzero = [1.0, 0.0, 0.0, 0.0]
slanted = [1.0, 1.0, 1.0, 0.0]
current_coeff = xequalzero
current_plane = GL_OBJECT_PLANE
current_mode = GL_OBJECT_LINEAR
stripes = env = None
quadric = None


def stripe_image():
    data = bytearray()
    for j in range(STRIPE_WIDTH):
        data += bytes((255 if j <= 4 else 0, 255 if j > 4 else 0, 0, 255))
    return bytes(data)


def env_image(n=32):
    data = bytearray()
    for i in range(n):
        for j in range(n):
            on = ((i // 4) + (j // 4)) % 2 == 0
            data += bytes((230, 230, 200)) if on else bytes((30, 60 + 4 * j, 120 + 3 * i))
    return bytes(data)


def make_texture(width, height, fmt, data):
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, name)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, fmt, width, height, 0, fmt, GL_UNSIGNED_BYTE, data)
    return name


def init():
    global stripes, env, quadric
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    stripes = make_texture(STRIPE_WIDTH, 1, GL_RGBA, stripe_image())
    env = make_texture(32, 32, GL_RGB, env_image())
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, current_mode)
    glTexGenfv(GL_S, current_plane, current_coeff)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0)
    quadric = gluNewQuadric()
    gluQuadricNormals(quadric, GLU_SMOOTH)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(-2.0, 0.0, 0.0)
    glRotatef(45.0, 0.0, 0.0, 1.0)
    glBindTexture(GL_TEXTURE_2D, stripes)
    glEnable(GL_CULL_FACE)
    glFrontFace(GL_CW)
    glutSolidTeapot(1.4)
    glFrontFace(GL_CCW)
    glDisable(GL_CULL_FACE)
    glPopMatrix()
    glPushAttrib(GL_TEXTURE_BIT)
    glBindTexture(GL_TEXTURE_2D, env)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glEnable(GL_TEXTURE_GEN_T)
    glPushMatrix()
    glTranslatef(2.2, 0.0, 0.0)
    glRotatef(-60.0, 1.0, 0.3, 0.0)
    gluSphere(quadric, 1.3, 24, 16)
    glPopMatrix()
    glPopAttrib()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-3.5 * w / h, 3.5 * w / h, -3.5, 3.5, -3.5, 3.5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global current_mode, current_plane, current_coeff
    if key in (b'e', b'E'):
        current_mode, current_plane = GL_EYE_LINEAR, GL_EYE_PLANE
    elif key in (b'o', b'O'):
        current_mode, current_plane = GL_OBJECT_LINEAR, GL_OBJECT_PLANE
    elif key in (b's', b'S'):
        current_coeff = slanted
    elif key in (b'x', b'X'):
        current_coeff = xequalzero
    else:
        return
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, current_mode)
    glTexGenfv(GL_S, current_plane, current_coeff)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(240, 140)
glutCreateWindow(b"texgen")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
