# pyfixedgl-compare: frames=3 keys=1:t,2:m size=300x300
"""surface.c's hill (Red Book) trimmed as trim.c begins: the outer loop of the domain
as one gluPwlCurve; 't' cuts a rectangular window out of the patch instead (a
counter-clockwise pwl rectangle, two of its sides with extra points); 'm' switches the
renderer to GLU_NURBS_TESSELLATOR, whose callbacks draw with glBegin / glNormal3fv /
glVertex3fv / glEnd, at a sampling tolerance fine enough for libGLU to subdivide the
patch."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

ctlpoints = [[[2.0 * (u - 1.5), 2.0 * (v - 1.5), 3.0 if (u in (1, 2) and v in (1, 2)) else -3.0]
              for v in range(4)] for u in range(4)]
knots = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
edgePt = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]]
windowPt = [[0.2, 0.15], [0.5, 0.15], [0.85, 0.15], [0.85, 0.7], [0.5, 0.7], [0.2, 0.7],
            [0.2, 0.15]]
theNurb = None
window = False
tessellate = False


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
    gluNurbsProperty(theNurb, GLU_DISPLAY_MODE, GLU_FILL)
    gluNurbsCallback(theNurb, GLU_ERROR, nurbsError)
    gluNurbsCallback(theNurb, GLU_NURBS_BEGIN, glBegin)
    gluNurbsCallback(theNurb, GLU_NURBS_NORMAL, glNormal3fv)
    gluNurbsCallback(theNurb, GLU_NURBS_VERTEX, glVertex3fv)
    gluNurbsCallback(theNurb, GLU_NURBS_END, glEnd)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(330.0, 1.0, 0.0, 0.0)
    glScalef(0.5, 0.5, 0.5)
    gluBeginSurface(theNurb)
    gluNurbsSurface(theNurb, knots, knots, ctlpoints, GL_MAP2_VERTEX_3)
    gluBeginTrim(theNurb)
    gluPwlCurve(theNurb, windowPt if window else edgePt, GLU_MAP1_TRIM_2)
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
    global window, tessellate
    if key == b't':
        window = not window
    elif key == b'm':
        tessellate = not tessellate
        gluNurbsProperty(theNurb, GLU_NURBS_MODE,
                         GLU_NURBS_TESSELLATOR if tessellate else GLU_NURBS_RENDERER)
        gluNurbsProperty(theNurb, GLU_SAMPLING_TOLERANCE, 4.0 if tessellate else 25.0)
    elif key == b'\x1b':
        raise SystemExit(0)
    glutPostRedisplay()


def main():
    glutInit()
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(300, 300)
    glutCreateWindow(b"nurbs trim window")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()
