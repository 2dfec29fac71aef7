# pyfixedgl-compare: frames=3 keys=1:s
"""Planar projected shadows, as graphics courses teach them: the floor written into the
stencil buffer, the object flattened onto it by a shadow matrix (glMultMatrixf) and drawn
dark and blended where the stencil says floor, once per pixel (GL_INCR guard), with
polygon offset against z-fighting; a reflection through glScalef(1, -1, 1) clipped by a
glClipPlane.  's' toggles the reflection.  Idle animation rotates the light."""
import math
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

light_angle = 0.0
reflect = True
floor_plane = (0.0, 1.0, 0.0, 0.0)


def shadow_matrix(plane, light):
    dot = sum(p * l for p, l in zip(plane, light))
    m = [[0.0] * 4 for _ in range(4)]
    for i in range(4):
        for j in range(4):
            m[j][i] = (dot if i == j else 0.0) - light[i] * plane[j]
    return [m[r][c] for r in range(4) for c in range(4)]


def draw_floor():
    glDisable(GL_LIGHTING)
    glBegin(GL_QUADS)
    glColor4f(0.5, 0.55, 0.6, 0.6)
    glVertex3f(-3.0, 0.0, 3.0)
    glVertex3f(3.0, 0.0, 3.0)
    glVertex3f(3.0, 0.0, -3.0)
    glVertex3f(-3.0, 0.0, -3.0)
    glEnd()
    glEnable(GL_LIGHTING)


def draw_object(color=(0.9, 0.5, 0.1, 1.0)):
    glColor4fv(color)         # (GL_COLOR_MATERIAL tracks ambient and diffuse)
    glPushMatrix()
    glTranslatef(0.0, 1.1, 0.0)
    glRotatef(30.0, 1.0, 0.0, 0.0)
    glutSolidTorus(0.25, 0.7, 16, 32)
    glPopMatrix()


def display():
    light = [2.5 * math.cos(light_angle), 4.0, 2.5 * math.sin(light_angle), 1.0]
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 3.5, 6.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, light)
    # the floor into the stencil buffer only
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glDepthMask(GL_FALSE)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 1, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    draw_floor()
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glDepthMask(GL_TRUE)
    glStencilFunc(GL_EQUAL, 1, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    if reflect:
        glPushMatrix()
        glScalef(1.0, -1.0, 1.0)
        glEnable(GL_CLIP_PLANE0)
        glClipPlane(GL_CLIP_PLANE0, (0.0, 1.0, 0.0, 0.0))
        glLightfv(GL_LIGHT0, GL_POSITION, light)
        glEnable(GL_NORMALIZE)
        glFrontFace(GL_CW)
        draw_object()
        glFrontFace(GL_CCW)
        glDisable(GL_CLIP_PLANE0)
        glPopMatrix()
        glLightfv(GL_LIGHT0, GL_POSITION, light)
    glDisable(GL_STENCIL_TEST)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    draw_floor()
    # the shadow, once per floor pixel
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_EQUAL, 1, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(-1.0, -2.0)
    glDisable(GL_LIGHTING)
    glPushMatrix()
    glMultMatrixf(shadow_matrix(floor_plane, light))
    draw_object((0.0, 0.0, 0.0, 0.5))
    glPopMatrix()
    glEnable(GL_LIGHTING)
    glDisable(GL_POLYGON_OFFSET_FILL)
    glDisable(GL_BLEND)
    glDisable(GL_STENCIL_TEST)
    draw_object()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / float(h), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def idle():
    global light_angle
    light_angle += 0.35
    glutPostRedisplay()


def keyboard(key, x, y):
    global reflect
    if key == b"s":
        reflect = not reflect
        glutPostRedisplay()
    elif key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL)
glutInitWindowSize(320, 240)
glutCreateWindow(b"planar shadow")
glClearColor(0.2, 0.25, 0.3, 1.0)
glEnable(GL_DEPTH_TEST)
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glEnable(GL_COLOR_MATERIAL)
glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
glMaterialf(GL_FRONT, GL_SHININESS, 40.0)
glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutKeyboardFunc(keyboard)
glutMainLoop()
