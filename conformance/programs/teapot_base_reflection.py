# pyfixedgl-compare: frames=3 keys=1:d,2:b size=200x160
"""The reflective teapot with a base texture, as multitexture lectures build it: unit 0
a checker put on the teapot by object-linear texgen (s, t), unit 1 a six-face cube map
by GL_REFLECTION_MAP (s, t, r) added on top (GL_ADD), the environment held still by unit
1's texture matrix while the teapot turns; 'd' makes unit 1 GL_DECAL, 'b' switches the
base texture on unit 0 off and on."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

SIZE = 16
FACES = (GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_X, GL_TEXTURE_CUBE_MAP_POSITIVE_Y,
         GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, GL_TEXTURE_CUBE_MAP_POSITIVE_Z, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
COLORS = ((120, 30, 20), (20, 90, 100), (40, 100, 30), (90, 30, 90), (30, 40, 120), (100, 90, 20))
angle = 0.0
base_on = True


def face_image(k, n):
    r0, g0, b0 = COLORS[k]
    data = bytearray()
    for i in range(n):
        for j in range(n):
            f = 1.0 if (i * 4 // n + j * 4 // n) % 2 == 0 else 0.5
            data += bytes((int(r0 * f), int(g0 * f), min(255, int(b0 * f) + 4 * i)))
    return bytes(data)


def checker(n):
    data = bytearray()
    for i in range(n):
        for j in range(n):
            v = 230 if (i // 2 + j // 2) % 2 == 0 else 60
            data += bytes((v, v, 200 - v // 2))
    return bytes(data)


def init():
    glClearColor(0.1, 0.1, 0.15, 0.0)
    glEnable(GL_DEPTH_TEST)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    # unit 0: the base texture, generated from object coordinates
    glActiveTexture(GL_TEXTURE0)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, checker(16))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
    glTexGenfv(GL_S, GL_OBJECT_PLANE, (1.5, 0.0, 0.3, 0.5))
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
    glTexGenfv(GL_T, GL_OBJECT_PLANE, (0.0, 1.5, 0.0, 0.5))
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_TEXTURE_2D)
    # unit 1: the environment
    glActiveTexture(GL_TEXTURE1)
    glBindTexture(GL_TEXTURE_CUBE_MAP, glGenTextures(1))
    for k, target in enumerate(FACES):
        glTexImage2D(target, 0, GL_RGB, SIZE, SIZE, 0, GL_RGB, GL_UNSIGNED_BYTE, face_image(k, SIZE))
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    for coord, enable in ((GL_S, GL_TEXTURE_GEN_S), (GL_T, GL_TEXTURE_GEN_T), (GL_R, GL_TEXTURE_GEN_R)):
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)
        glEnable(enable)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD)
    glEnable(GL_TEXTURE_CUBE_MAP)
    glActiveTexture(GL_TEXTURE0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.8, 0.8, 1.0))
    glEnable(GL_NORMALIZE)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glActiveTexture(GL_TEXTURE1)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glRotatef(-angle, 0.0, 1.0, 0.0)
    glMatrixMode(GL_MODELVIEW)
    glActiveTexture(GL_TEXTURE0)
    glPushMatrix()
    glRotatef(angle, 0.0, 1.0, 0.0)
    glRotatef(20.0, 1.0, 0.0, 0.0)
    glFrontFace(GL_CW)
    glutSolidTeapot(1.0)
    glFrontFace(GL_CCW)
    glPopMatrix()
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
    global base_on
    if key in (b'd', b'D'):
        glActiveTexture(GL_TEXTURE1)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
        glActiveTexture(GL_TEXTURE0)
    elif key in (b'b', b'B'):
        base_on = not base_on
        (glEnable if base_on else glDisable)(GL_TEXTURE_2D)
    elif key == b'\x1b':
        sys.exit(0)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(200, 160)
glutCreateWindow(b"teapot with a base texture")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutIdleFunc(idle)
glutMainLoop()
