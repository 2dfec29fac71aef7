# pyfixedgl-compare: frames=3 keys=2:c
"""A PyOpenGL-tutorial lit torus from buffer objects: the vertices (position, normal,
colour interleaved, 36 bytes each) in an OpenGL.arrays.vbo.VBO bound with ``with``,
glVertexPointer(..., vbo), glNormalPointer(..., vbo + 12), glColorPointer(..., vbo + 24)
under GL_COLOR_MATERIAL; the quad indices in a buffer made with glGenBuffers /
glBufferData(target, data, usage) and drawn with glDrawElements(..., None). Key 'c'
recolours half of the rings through ``vbo[a:b] = ...`` (copied at the next bind). The
idle callback spins the torus."""
import sys
import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
from OpenGL.arrays import vbo

RINGS, SIDES, R, r = 24, 12, 1.0, 0.4
angle = 20.0


def torus():
    u = np.linspace(0.0, 2.0 * np.pi, RINGS + 1)[:, None]
    v = np.linspace(0.0, 2.0 * np.pi, SIDES + 1)[None, :]
    n = np.stack(np.broadcast_arrays(np.cos(u) * np.cos(v), np.sin(u) * np.cos(v), np.sin(v) + 0 * u), -1)
    centre = np.stack(np.broadcast_arrays(R * np.cos(u), R * np.sin(u), 0 * u + 0 * v), -1)
    p = centre + r * n
    c = np.stack(np.broadcast_arrays(0.5 + 0.5 * np.cos(u), 0.4 + 0 * v, 0.5 + 0.5 * np.sin(v)), -1)
    verts = np.concatenate([p, n, c], axis=-1).reshape(-1, 9).astype(np.float32)
    w = SIDES + 1
    quads = []
    for i in range(RINGS):
        for j in range(SIDES):
            a, b = i * w + j, (i + 1) * w + j
            quads += [a, b, b + 1, a + 1]
    return verts, np.array(quads, dtype=np.uint32)


vertices, indices = torus()
vertex_buffer = None
index_buffer = None


def init():
    global vertex_buffer, index_buffer
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 2.0, 3.0, 0.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.6, 0.6, 0.6, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)
    glEnable(GL_COLOR_MATERIAL)
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)
    vertex_buffer = vbo.VBO(vertices, usage='GL_STATIC_DRAW')
    index_buffer = glGenBuffers(1)
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer)
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices, GL_STATIC_DRAW)
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, -3.0, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)
    glRotatef(angle, 0.3, 0.2, 1.0)
    with vertex_buffer:
        glEnableClientState(GL_VERTEX_ARRAY)
        glEnableClientState(GL_NORMAL_ARRAY)
        glEnableClientState(GL_COLOR_ARRAY)
        glVertexPointer(3, GL_FLOAT, 36, vertex_buffer)
        glNormalPointer(GL_FLOAT, 36, vertex_buffer + 12)
        glColorPointer(3, GL_FLOAT, 36, vertex_buffer + 24)
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer)
        glDrawElements(GL_QUADS, len(indices), GL_UNSIGNED_INT, None)
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0)
        glDisableClientState(GL_COLOR_ARRAY)
        glDisableClientState(GL_NORMAL_ARRAY)
        glDisableClientState(GL_VERTEX_ARRAY)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(h), 0.5, 20.0)
    glMatrixMode(GL_MODELVIEW)


def keyboard(key, x, y):
    if key == b'c':
        half = (RINGS // 2) * (SIDES + 1)
        recoloured = vertices[half:].copy()
        recoloured[:, 6:9] = [0.9, 0.8, 0.2]
        vertex_buffer[half:] = recoloured
        glutPostRedisplay()
    elif key == b'\x1b':
        vertex_buffer.delete()
        glDeleteBuffers(1, [index_buffer])
        sys.exit(0)


def idle():
    global angle
    angle += 25.0
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(200, 200)
glutCreateWindow(b"vbo tutorial")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutIdleFunc(idle)
glutMainLoop()
