"""GL 1.4 point parameters (glPointParameter): distance attenuation at several eye
distances and with each of its three terms, the size clamped by GL_POINT_SIZE_MIN /
GL_POINT_SIZE_MAX with and without attenuation, the fade threshold with blending (which
llvmpipe does not draw: the sizes stay and alpha is untouched), points at an angle
(the distance is |z_eye|, not the Euclidean one), a rotated modelview, and the state
through glPushAttrib(GL_POINT_BIT) and a display list."""
from conformance.scenes import scene
from conformance.scenes._common import clear


def frustum(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1.0, 1.0, -0.6, 0.6, 1.0, 60.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def row(gl, y, depths, x0=-0.85, step=None):
    """Points at eye depths ``depths`` spread along a row at height y (in units of the
    near plane, so that they keep their place on the screen), colours and alpha varying."""
    step = step if step is not None else 1.7 / max(len(depths) - 1, 1)
    gl.glBegin(gl.GL_POINTS)
    for k, d in enumerate(depths):
        gl.glColor4f(0.3 + 0.7 * (k % 3) / 2, 1.0 - 0.1 * k, 0.2 + 0.08 * k, 0.4 + 0.06 * k)
        gl.glVertex3f((x0 + k * step) * d, y * d, -d)
    gl.glEnd()


DEPTHS = (1.3, 1.9, 2.6, 3.4, 4.7, 6.1, 8.3, 11.0, 17.0, 29.0)


@scene(width=160, height=96)
def point_params_attenuation(gl):
    """Rows: quadratic attenuation, linear, constant + linear + quadratic, a constant term
    only (a uniform size), then quadratic under a rotated and scaled modelview."""
    clear(gl, depth=False)
    frustum(gl)
    gl.glPointSize(14.0)
    for y, att in ((0.45, (0.0, 0.0, 1.0)), (0.25, (0.0, 1.0, 0.0)), (0.05, (0.35, 0.2, 0.05)),
                   (-0.15, (4.0, 0.0, 0.0))):
        gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, att)
        row(gl, y, DEPTHS)
    gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.0, 1.0))
    gl.glPushMatrix()
    gl.glRotatef(25.0, 0.0, 1.0, 0.0)
    gl.glScalef(1.0, 1.3, 1.0)
    row(gl, -0.35, DEPTHS[:8])
    gl.glPopMatrix()
    gl.glPointSize(31.0)
    row(gl, -0.5, (2.9, 3.7, 4.4, 5.3, 6.6, 9.5))


@scene(width=150, height=90)
def point_params_clamp(gl):
    """GL_POINT_SIZE_MIN and _MAX: clamping attenuated sizes from both sides (rows 1-2),
    clamping a point size without attenuation (row 3), a minimum below 1 (row 4)."""
    clear(gl, depth=False)
    frustum(gl)
    gl.glPointSize(20.0)
    gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.0, 1.0))
    gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, 4.0)
    gl.glPointParameterf(gl.GL_POINT_SIZE_MAX, 9.0)
    row(gl, 0.42, DEPTHS)
    gl.glPointParameteri(gl.GL_POINT_SIZE_MIN, 2)
    gl.glPointParameteri(gl.GL_POINT_SIZE_MAX, 12)
    row(gl, 0.2, DEPTHS)
    gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (1.0, 0.0, 0.0))
    gl.glPointSize(16.0)
    row(gl, -0.05, DEPTHS[:4])          # 16 clamped to 12
    gl.glPointSize(1.0)
    gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, 6.0)
    row(gl, -0.05, DEPTHS[4:], x0=0.0, step=0.15)   # 1 raised to 6
    gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, 0.25)
    gl.glPointSize(9.0)
    gl.glPointParameteriv(gl.GL_POINT_DISTANCE_ATTENUATION, (0, 1, 1))
    row(gl, -0.35, DEPTHS)


@scene(width=150, height=80)
def point_params_fade_blend(gl):
    """A fade threshold above the derived sizes with blending on, over a background:
    llvmpipe neither raises the size to the threshold nor fades alpha; then the state
    saved by glPushAttrib(GL_POINT_BIT) and set by a display list."""
    clear(gl, depth=False)
    frustum(gl)
    gl.glBegin(gl.GL_QUADS)
    for x, y, c in ((-1, -1, (0.1, 0.2, 0.6, 0.3)), (1, -1, (0.7, 0.1, 0.2, 0.9)), (1, 1, (0.2, 0.8, 0.3, 0.5)),
                    (-1, 1, (0.9, 0.9, 0.1, 0.0))):
        gl.glColor4f(*c)
        gl.glVertex3f(x, y, -1.01)
    gl.glEnd()
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glPointSize(12.0)
    gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.0, 1.0))
    gl.glPointParameterf(gl.GL_POINT_FADE_THRESHOLD_SIZE, 8.0)
    row(gl, 0.4, DEPTHS)
    gl.glPushAttrib(gl.GL_POINT_BIT)
    gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.5, 0.0))
    gl.glPointParameterf(gl.GL_POINT_SIZE_MAX, 5.0)
    row(gl, 0.15, DEPTHS)
    gl.glPopAttrib()
    row(gl, -0.1, DEPTHS)               # the quadratic attenuation again
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (0.5, 0.0, 0.3))
    gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, 3.0)
    gl.glEndList()
    gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (1.0, 0.0, 0.0))
    row(gl, -0.3, DEPTHS[:5])           # no attenuation: all 12
    gl.glCallList(1)
    row(gl, -0.3, DEPTHS[5:], x0=0.0, step=0.17)
    gl.glDisable(gl.GL_BLEND)
