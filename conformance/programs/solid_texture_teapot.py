# pyfixedgl-compare: frames=4 keys=1:m,2:s,3:c size=200x160
"""A "solid texture" teapot in the style of the procedural-texture lectures (wood / marble
carved out of a volume): a 32^3 wood-ring volume made in Python (rings around the z
axis, perturbed by a little noise), loaded with glTexImage3D (GL 1.2, GL_TEXTURE_3D),
object-linear texgen on s, t and r (GL_TEXTURE_GEN_R) so that the teapot is cut out of
the block, GL_MODULATE on the lit colour, trilinear filtering; 'm' rebuilds the volume
with gluBuild3DMipmaps and GL_LINEAR_MIPMAP_LINEAR, 's' shows volume slices (quads at
several r, blended) beside the teapot, 'c' switches the r wrap to GL_CLAMP with a
border colour."""
import math
import random
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

N = 32
angle = 0.0
mipmapped = False
slices = False
clamp = False


def wood_volume(n):
    random.seed(7)
    noise = [random.random() for _ in range(n * n)]
    data = bytearray()
    for k in range(n):
        for j in range(n):
            for i in range(n):
                x, y = (i - n / 2) / n, (j - n / 2) / n
                ring = math.sqrt(x * x + y * y) * 9.0 + 0.15 * noise[(j * n + i) % (n * n)] + k * 0.04
                f = ring - math.floor(ring)
                f = f * f * (3 - 2 * f)
                data += bytes((int(150 + 90 * f), int(90 + 60 * f), int(40 + 30 * f)))
    return bytes(data)


VOLUME = wood_volume(N)


def load_volume():
    if mipmapped:
        gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGB, N, N, N, GL_RGB, GL_UNSIGNED_BYTE, VOLUME)
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    else:
        glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, N, N, N, 0, GL_RGB, GL_UNSIGNED_BYTE, VOLUME)
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)


def init():
    glClearColor(0.15, 0.15, 0.2, 0.0)
    glEnable(GL_DEPTH_TEST)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_3D, tex)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_REPEAT)
    glTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_BORDER_COLOR, (0.2, 0.6, 0.9, 1.0))
    load_volume()
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    for coord, plane in ((GL_S, (0.45, 0.0, 0.0, 0.5)), (GL_T, (0.0, 0.45, 0.0, 0.5)),
                         (GL_R, (0.0, 0.0, 0.45, 0.5))):
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
        glTexGenfv(coord, GL_OBJECT_PLANE, plane)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.5, 2.0, 0.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.4, 0.4, 0.4, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)
    glEnable(GL_NORMALIZE)


def draw_slices():
    glDisable(GL_LIGHTING)
    glDisable(GL_TEXTURE_GEN_S)
    glDisable(GL_TEXTURE_GEN_T)
    glDisable(GL_TEXTURE_GEN_R)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glDepthMask(GL_FALSE)
    glColor4f(1.0, 1.0, 1.0, 0.5)
    glPushMatrix()
    glTranslatef(1.6, 0.0, 0.0)
    for k in range(5):
        r = -0.1 + 0.3 * k
        z = -0.6 + 0.3 * k
        glBegin(GL_QUADS)
        for s, t in ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)):
            glTexCoord3f(s, t, r)
            glVertex3f(s - 0.5, t - 0.5, z)
        glEnd()
    glPopMatrix()
    glDepthMask(GL_TRUE)
    glDisable(GL_BLEND)
    glEnable(GL_LIGHTING)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_TEXTURE_3D)
    glPushMatrix()
    if slices:
        glTranslatef(-0.6, 0.0, 0.0)
    glRotatef(angle, 0.0, 1.0, 0.0)
    glRotatef(15.0, 1.0, 0.0, 0.0)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glEnable(GL_TEXTURE_GEN_R)
    glFrontFace(GL_CW)
    glutSolidTeapot(0.9)
    glFrontFace(GL_CCW)
    glPopMatrix()
    if slices:
        draw_slices()
    glDisable(GL_TEXTURE_3D)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 1.0, 4.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def idle():
    global angle
    angle = (angle + 20.0) % 360.0
    glutPostRedisplay()


def keyboard(key, x, y):
    global mipmapped, slices, clamp
    if key in (b'm', b'M'):
        mipmapped = not mipmapped
        load_volume()
    elif key in (b's', b'S'):
        slices = not slices
    elif key in (b'c', b'C'):
        clamp = not clamp
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP if clamp else GL_REPEAT)
    elif key == b'\x1b':
        sys.exit(0)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(200, 160)
glutCreateWindow(b"solid texture teapot")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutIdleFunc(idle)
glutMainLoop()
