# pyfixedgl-compare: frames=4 keys=1:c,2:c,3:l size=300x300
"""trim.c (Red Book) drawn with GLU_DISPLAY_MODE GLU_OUTLINE_PATCH, as lecture code shows
the trimming curves: surface.c's hill, the outer counter-clockwise pwl square and trim.c's
hole (an order-4 GLU_MAP1_TRIM_2 curve and a pwl curve joined end to end) outlined in
the patch; 'c' cycles the hole to a rational circle (GLU_MAP1_TRIM_3) and to a pwl
triangle, 'l' turns lighting off (glColor3f outlines)."""
import math

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

ctlpoints = [[[2.0 * (u - 1.5), 2.0 * (v - 1.5), 3.0 if (u in (1, 2) and v in (1, 2)) else -3.0]
              for v in range(4)] for u in range(4)]
knots = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
edgePt = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]]
curvePt = [[0.25, 0.5], [0.25, 0.75], [0.75, 0.75], [0.75, 0.5]]
curveKnots = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
pwlPt = [[0.75, 0.5], [0.5, 0.25], [0.25, 0.5]]
# a circle of radius .3 about (.5, .5), run clockwise: nine homogeneous points
# (x, y already times the weight w)
r2 = math.sqrt(0.5)
circleKnots = [0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 4.0, 4.0, 4.0]
circlePt = [[0.5 * w + 0.3 * x, 0.5 * w - 0.3 * y, w]
            for x, y, w in [(1, 0, 1), (r2, r2, r2), (0, 1, 1), (-r2, r2, r2), (-1, 0, 1),
                            (-r2, -r2, r2), (0, -1, 1), (r2, -r2, r2), (1, 0, 1)]]
trianglePt = [[0.3, 0.3], [0.5, 0.7], [0.7, 0.3], [0.3, 0.3]]
theNurb = None
hole = 0


def nurbsError(errorCode):
    print("Nurbs Error: %s" % gluErrorString(errorCode))


def init():
    global theNurb
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.7, 0.7, 0.7, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialfv(GL_FRONT, GL_SHININESS, [100.0])
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    theNurb = gluNewNurbsRenderer()
    gluNurbsProperty(theNurb, GLU_SAMPLING_TOLERANCE, 25.0)
    gluNurbsProperty(theNurb, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH)
    gluNurbsCallback(theNurb, GLU_ERROR, nurbsError)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(330.0, 1.0, 0.0, 0.0)
    glScalef(0.5, 0.5, 0.5)
    gluBeginSurface(theNurb)
    gluNurbsSurface(theNurb, knots, knots, ctlpoints, GL_MAP2_VERTEX_3)
    gluBeginTrim(theNurb)
    gluPwlCurve(theNurb, edgePt, GLU_MAP1_TRIM_2)
    gluEndTrim(theNurb)
    gluBeginTrim(theNurb)
    if hole == 0:
        gluNurbsCurve(theNurb, curveKnots, curvePt, GLU_MAP1_TRIM_2)
        gluPwlCurve(theNurb, pwlPt, GLU_MAP1_TRIM_2)
    elif hole == 1:
        gluNurbsCurve(theNurb, circleKnots, circlePt, GLU_MAP1_TRIM_3)
    else:
        gluPwlCurve(theNurb, trianglePt, GLU_MAP1_TRIM_2)
    gluEndTrim(theNurb)
    gluEndSurface(theNurb)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / h, 3.0, 8.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)


def keyboard(key, x, y):
    global hole
    if key == b'c':
        hole = (hole + 1) % 3
    elif key == b'l':
        glDisable(GL_LIGHTING)
        glColor3f(1.0, 0.8, 0.2)
    elif key == b'\x1b':
        raise SystemExit(0)
    glutPostRedisplay()


def main():
    glutInit()
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(300, 300)
    glutCreateWindow(b"nurbs trim outline")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
