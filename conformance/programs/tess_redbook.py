# pyfixedgl-compare: frames=3 keys=1:w,2:w size=500x250
"""tess.c (Red Book) with tesswind.c's key: a rectangle with a triangular hole (GLU tess
callbacks glBegin / glVertex3dv / glEnd, GL_FLAT) and a self-intersecting star whose
combine callback interpolates a per-vertex colour (GL_SMOOTH), both compiled into display
lists; 'w' re-tessellates the star under the next winding rule (POSITIVE -> ODD ->
NONZERO -> ...) and, for the ODD rule, the rectangle with GLU_TESS_BOUNDARY_ONLY."""
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

rect = [[50.0, 50.0, 0.0], [200.0, 50.0, 0.0], [200.0, 200.0, 0.0], [50.0, 200.0, 0.0]]
tri = [[75.0, 75.0, 0.0], [125.0, 175.0, 0.0], [175.0, 75.0, 0.0]]
star = [[250.0, 50.0, 0.0, 1.0, 0.0, 1.0],
        [325.0, 200.0, 0.0, 1.0, 1.0, 0.0],
        [400.0, 50.0, 0.0, 0.0, 1.0, 1.0],
        [250.0, 150.0, 0.0, 1.0, 0.0, 0.0],
        [400.0, 150.0, 0.0, 0.0, 1.0, 0.0]]
rules = [GLU_TESS_WINDING_POSITIVE, GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO]
current = 0
startList = None
tobj = None


def beginCallback(which):
    glBegin(which)


def errorCallback(errorCode):
    print("Tessellation Error: %s" % gluErrorString(errorCode), file=sys.stderr)
    sys.exit(1)


def endCallback():
    glEnd()


def vertexCallback(vertex):
    glColor3dv(vertex[3:6])
    glVertex3dv(vertex[0:3])


def combineCallback(coords, vertex_data, weight):
    vertex = [coords[0], coords[1], coords[2]]
    for i in range(3, 6):
        value = 0.0
        for j in range(4):
            if vertex_data[j] is not None:
                value += weight[j] * vertex_data[j][i]
        vertex.append(value)
    return vertex


def compile_lists():
    boundary = rules[current] == GLU_TESS_WINDING_ODD
    gluTessCallback(tobj, GLU_TESS_VERTEX, glVertex3dv)
    gluTessCallback(tobj, GLU_TESS_BEGIN, beginCallback)
    gluTessCallback(tobj, GLU_TESS_END, endCallback)
    gluTessCallback(tobj, GLU_TESS_ERROR, errorCallback)
    gluTessProperty(tobj, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD)
    gluTessProperty(tobj, GLU_TESS_BOUNDARY_ONLY, GL_TRUE if boundary else GL_FALSE)

    glNewList(startList, GL_COMPILE)
    glShadeModel(GL_FLAT)
    gluTessBeginPolygon(tobj, None)
    gluTessBeginContour(tobj)
    for v in rect:
        gluTessVertex(tobj, v, v)
    gluTessEndContour(tobj)
    gluTessBeginContour(tobj)
    for v in tri:
        gluTessVertex(tobj, v, v)
    gluTessEndContour(tobj)
    gluTessEndPolygon(tobj)
    glEndList()

    gluTessProperty(tobj, GLU_TESS_BOUNDARY_ONLY, GL_FALSE)
    gluTessCallback(tobj, GLU_TESS_VERTEX, vertexCallback)
    gluTessCallback(tobj, GLU_TESS_COMBINE, combineCallback)

    glNewList(startList + 1, GL_COMPILE)
    glShadeModel(GL_SMOOTH)
    gluTessProperty(tobj, GLU_TESS_WINDING_RULE, rules[current])
    gluTessBeginPolygon(tobj, None)
    gluTessBeginContour(tobj)
    for v in star:
        gluTessVertex(tobj, v[0:3], v)
    gluTessEndContour(tobj)
    gluTessEndPolygon(tobj)
    glEndList()


def init():
    global startList, tobj
    glClearColor(0.0, 0.0, 0.0, 0.0)
    startList = glGenLists(2)
    tobj = gluNewTess()
    compile_lists()


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glCallList(startList)
    glCallList(startList + 1)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, float(w), 0.0, float(h))


def keyboard(key, x, y):
    global current
    if key == b'w':
        current = (current + 1) % len(rules)
        compile_lists()
        glutPostRedisplay()
    elif key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(500, 250)
glutCreateWindow(b"tess")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
