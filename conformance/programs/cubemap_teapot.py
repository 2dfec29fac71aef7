# pyfixedgl-compare: frames=4 keys=1:n,2:r,3:m size=200x160
"""A reflective teapot in the style of the "environment mapping" lectures and the Red
Book's cubemap.c: a glutSolidTeapot with GL_REFLECTION_MAP generated for s, t and r
(GL_TEXTURE_GEN_R) on a cube map made of six procedural faces, GL_MODULATE on the lit
colour, the environment kept still by the texture matrix while the teapot turns; 'n'
switches to GL_NORMAL_MAP, 'r' back to GL_REFLECTION_MAP, 'm' to mipmapped faces
(gluBuild2DMipmaps on each face target, GL_LINEAR_MIPMAP_LINEAR)."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

SIZE = 32
FACES = (GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_X, GL_TEXTURE_CUBE_MAP_POSITIVE_Y,
         GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, GL_TEXTURE_CUBE_MAP_POSITIVE_Z, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
COLORS = ((255, 70, 60), (60, 220, 230), (90, 230, 70), (220, 80, 220), (70, 90, 255), (240, 220, 60))
mode = GL_REFLECTION_MAP
angle = 0.0
mipmapped = False


def face_image(k, n):
    r0, g0, b0 = COLORS[k]
    data = bytearray()
    for i in range(n):
        for j in range(n):
            on = ((i * 8 // n) + (j * 8 // n)) % 2 == 0
            f = 1.0 if on else 0.45
            data += bytes((int(r0 * f), int(g0 * f) ^ (j * 4 % 64), min(255, int(b0 * f) + i * 2)))
    return bytes(data)


def load_faces():
    for k, target in enumerate(FACES):
        if mipmapped:
            gluBuild2DMipmaps(target, GL_RGB, SIZE, SIZE, GL_RGB, GL_UNSIGNED_BYTE, face_image(k, SIZE))
        else:
            glTexImage2D(target, 0, GL_RGB, SIZE, SIZE, 0, GL_RGB, GL_UNSIGNED_BYTE, face_image(k, SIZE))
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER,
                    GL_LINEAR_MIPMAP_LINEAR if mipmapped else GL_LINEAR)


def set_mode():
    for coord in (GL_S, GL_T, GL_R):
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, mode)


def init():
    glClearColor(0.1, 0.1, 0.15, 0.0)
    glEnable(GL_DEPTH_TEST)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    load_faces()
    set_mode()
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glEnable(GL_TEXTURE_GEN_R)
    glEnable(GL_TEXTURE_CUBE_MAP)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)
    glEnable(GL_NORMALIZE)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    # the texture matrix undoes the teapot's turn for the environment
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glRotatef(-angle, 0.0, 1.0, 0.0)
    glMatrixMode(GL_MODELVIEW)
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
    angle = (angle + 15.0) % 360.0
    glutPostRedisplay()


def keyboard(key, x, y):
    global mode, mipmapped
    if key in (b'n', b'N'):
        mode = GL_NORMAL_MAP
        set_mode()
    elif key in (b'r', b'R'):
        mode = GL_REFLECTION_MAP
        set_mode()
    elif key in (b'm', b'M'):
        mipmapped = not mipmapped
        load_faces()
    elif key == b'\x1b':
        sys.exit(0)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(200, 160)
glutCreateWindow(b"cubemap teapot")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutIdleFunc(idle)
glutMainLoop()
