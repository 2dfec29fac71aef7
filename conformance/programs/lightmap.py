# pyfixedgl-compare: frames=3 keys=2:m
"""Light-mapped room in the style of course code on multitexture: a checker-textured floor
and wall (unit 0) times a luminance light map (unit 1) with its own coordinates
(glMultiTexCoord2f), the light map sliding by unit 1's texture matrix each frame (idle);
key 'm' switches unit 1 from GL_MODULATE to GL_ADD."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

textures = None
frame = 0
add_mode = False


def make_images():
    checker = bytearray()
    for i in range(32):
        for j in range(32):
            c = 230 if ((i // 4) + (j // 4)) % 2 else 90
            checker += bytes((c, (c * 3) // 4, (c + i * 4) % 256, 255))
    light = bytearray()
    for i in range(16):
        for j in range(16):
            d2 = (i - 8.5) ** 2 + (j - 6.5) ** 2
            light.append(max(30, min(255, int(255 - d2 * 4))))
    return bytes(checker), bytes(light)


def init():
    global textures
    glClearColor(0.1, 0.1, 0.15, 0.0)
    glEnable(GL_DEPTH_TEST)
    checker, light = make_images()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    textures = glGenTextures(2)
    for unit, name, size, fmt, filt, wrap, pixels in (
            (GL_TEXTURE0, textures[0], 32, GL_RGBA, GL_NEAREST, GL_REPEAT, checker),
            (GL_TEXTURE1, textures[1], 16, GL_LUMINANCE, GL_LINEAR, GL_CLAMP_TO_EDGE, light)):
        glActiveTexture(unit)
        glBindTexture(GL_TEXTURE_2D, name)
        for pname, value in ((GL_TEXTURE_MIN_FILTER, filt), (GL_TEXTURE_MAG_FILTER, filt),
                             (GL_TEXTURE_WRAP_S, wrap), (GL_TEXTURE_WRAP_T, wrap)):
            glTexParameteri(GL_TEXTURE_2D, pname, value)
        glTexImage2D(GL_TEXTURE_2D, 0, fmt, size, size, 0, fmt, GL_UNSIGNED_BYTE, pixels)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
        glEnable(GL_TEXTURE_2D)
    glActiveTexture(GL_TEXTURE0)


def panel(corners, rep):
    glBegin(GL_QUADS)
    for (x, y, z), (u, v) in zip(corners, ((0, 0), (1, 0), (1, 1), (0, 1))):
        glMultiTexCoord2f(GL_TEXTURE0, u * rep, v * rep)
        glMultiTexCoord2f(GL_TEXTURE1, u, v)
        glVertex3f(x, y, z)
    glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    # (the camera set every frame, from the window's size)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(55.0, glutGet(GLUT_WINDOW_WIDTH) / glutGet(GLUT_WINDOW_HEIGHT), 0.5, 30.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 1.2, 3.5, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0)
    glActiveTexture(GL_TEXTURE1)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glTranslatef(0.1 * frame, 0.05 * frame, 0.0)
    glMatrixMode(GL_MODELVIEW)
    glActiveTexture(GL_TEXTURE0)
    glColor3f(1.0, 0.9, 0.8)
    glPushMatrix()
    glRotatef(20.0, 0.0, 1.0, 0.0)
    panel(((-2, -1, 1), (2, -1, 1), (2, -1, -3), (-2, -1, -3)), 3.0)        # floor
    panel(((-2, -1, -3), (2, -1, -3), (2, 2, -3), (-2, 2, -3)), 2.0)        # wall
    glPopMatrix()
    glutSwapBuffers()


def idle():
    global frame
    frame += 1
    glutPostRedisplay()


def keyboard(key, x, y):
    global add_mode
    if key == b'm':
        add_mode = not add_mode
        glActiveTexture(GL_TEXTURE1)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD if add_mode else GL_MODULATE)
        glActiveTexture(GL_TEXTURE0)
        glutPostRedisplay()
    elif key == b'\x1b':
        sys.exit(0)


if __name__ == "__main__":
    glutInit(sys.argv)
    glutInitWindowSize(200, 200)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutCreateWindow(b"lightmap")
    init()
    glutIdleFunc(idle)
    glutKeyboardFunc(keyboard)
    glutDisplayFunc(display)
    glutMainLoop()
