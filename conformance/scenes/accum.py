"""The accumulation buffer (contexts with 16-bit accumulation channels): the Red Book's
accanti.c / accpersp.c antialiasing (the scene drawn under sub-pixel jittered frustums,
each pass accumulated with 1/8), dof.c's depth of field (eye jitter about a focal
plane), motion blur (GL_MULT then GL_ACCUM per step), and the operations one by one:
GL_LOAD, GL_ADD (negative too), GL_MULT, GL_RETURN above 1 (saturated), a signed
glClearAccum, the scissor box on glAccum and on the accumulation clear, and the colour
mask on GL_RETURN.
"""
import math

from conformance.scenes import scene
from conformance.scenes._common import clear, light, material
from conformance.scenes._geometry import draw_rings, sphere_rings

# jitter.h's j8: eight sub-pixel sample offsets
J8 = ((-0.334818, 0.435331), (0.286438, -0.393495), (0.459462, 0.141540), (-0.414498, -0.192829),
      (-0.183790, 0.082102), (-0.079263, -0.317383), (0.102254, 0.299133), (0.164216, -0.054399))


def acc_frustum(gl, size, left, right, bottom, top, near, far, pixdx, pixdy, eyedx=0.0, eyedy=0.0, focus=1.0):
    """accpersp.c's accFrustum: the frustum moved by (pixdx, pixdy) pixels and the eye by
    (eyedx, eyedy) about the plane at ``focus``; leaves the modelview current."""
    w, h = size
    dx = -(pixdx * (right - left) / w + eyedx * near / focus)
    dy = -(pixdy * (top - bottom) / h + eyedy * near / focus)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(left + dx, right + dx, bottom + dy, top + dy, near, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(-eyedx, -eyedy, 0.0)


def _objects(gl, spin=0.0):
    """Three lit spheres at different depths and a thin bar, in accanti.c's colours."""
    for (x, y, z), col, r in (((-0.8, -0.4, -5.0), (0.8, 0.1, 0.1, 1.0), 0.7),
                              ((0.3, 0.2, -7.0), (0.1, 0.7, 0.2, 1.0), 0.9),
                              ((1.1, -0.6, -4.0), (0.2, 0.3, 0.9, 1.0), 0.5)):
        gl.glPushMatrix()
        gl.glTranslatef(x, y, z)
        gl.glRotatef(spin, 0.0, 1.0, 0.0)
        material(gl, diffuse=col, specular=(0.6, 0.6, 0.6, 1.0), shininess=30.0)
        pos, nrm = sphere_rings(r, 16, 10)
        draw_rings(gl, pos, nrm)
        gl.glPopMatrix()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(1.0, 0.9, 0.3)
    gl.glPushMatrix()
    gl.glTranslatef(0.0, 0.0, -5.5)
    gl.glRotatef(17.0 + spin, 0.0, 0.0, 1.0)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((-1.8, -0.05), (1.8, -0.05), (1.8, 0.05), (-1.8, 0.05)):
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()
    gl.glPopMatrix()
    gl.glEnable(gl.GL_LIGHTING)


def _lit(gl):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, 0, position=(0.0, 0.0, 10.0, 1.0))
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.2, 0.2, 0.2, 1.0])


@scene(width=96, height=96, accum=True)
def accum_antialias(gl):
    """accanti.c: eight passes, each under a frustum jittered by j8 and accumulated with
    1/8, then GL_RETURN 1.0."""
    gl.glClearColor(0.1, 0.15, 0.25, 0.0)
    gl.glClearAccum(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    _lit(gl)
    for dx, dy in J8:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        acc_frustum(gl, (96, 96), -1.0, 1.0, -1.0, 1.0, 2.0, 20.0, dx, dy)
        _objects(gl)
        gl.glAccum(gl.GL_ACCUM, 1.0 / len(J8))
    gl.glAccum(gl.GL_RETURN, 1.0)


@scene(width=96, height=96, accum=True)
def accum_depth_of_field(gl):
    """dof.c: the eye moved on a circle about a focal plane at the middle sphere, with a
    sub-pixel jitter, six passes loaded/accumulated with 1/6."""
    gl.glClearColor(0.1, 0.15, 0.25, 0.0)
    _lit(gl)
    for k in range(6):
        a = 2.0 * math.pi * k / 6
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        acc_frustum(gl, (96, 96), -1.0, 1.0, -1.0, 1.0, 2.0, 20.0, J8[k][0], J8[k][1],
                    0.18 * math.cos(a), 0.18 * math.sin(a), 7.0)
        _objects(gl)
        gl.glAccum(gl.GL_LOAD if k == 0 else gl.GL_ACCUM, 1.0 / 6.0)
    gl.glAccum(gl.GL_RETURN, 1.0)


@scene(width=96, height=96, accum=True)
def accum_motion_blur(gl):
    """Motion blur: for each of five steps of a spinning scene, GL_MULT 0.6 then
    GL_ACCUM 0.4 (older positions fade), then GL_RETURN 1.1 (slightly over, saturating)."""
    gl.glClearColor(0.05, 0.05, 0.1, 0.0)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    _lit(gl)
    for k in range(5):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        acc_frustum(gl, (96, 96), -1.0, 1.0, -1.0, 1.0, 2.0, 20.0, 0.0, 0.0)
        _objects(gl, spin=25.0 * k)
        gl.glAccum(gl.GL_MULT, 0.6)
        gl.glAccum(gl.GL_ACCUM, 0.4)
    gl.glAccum(gl.GL_RETURN, 1.1)


@scene(width=64, height=64, accum=True)
def accum_operations(gl):
    """Each operation on a smooth-shaded quad's colours (every byte value and many ties of
    the conversions): a signed glClearAccum cleared inside a scissor box, GL_LOAD 0.7,
    GL_ADD -0.1, GL_MULT 1.3, GL_ACCUM 0.45 of a second image, GL_ADD 0.05 inside another
    scissor box, then GL_RETURN 1.6 with the green channel masked, and GL_RETURN 0.9 of
    the unmasked rest inside a third box."""
    clear(gl, depth=False)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()

    def ramp(colors):
        gl.glBegin(gl.GL_QUADS)
        for (x, y), col in zip(((-1, -1), (1, -1), (1, 1), (-1, 1)), colors):
            gl.glColor4f(*col)
            gl.glVertex2f(x, y)
        gl.glEnd()

    gl.glClearAccum(0.2, 0.4, 0.6, 0.8)              # (Mesa's buffer starts uninitialised)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    gl.glClearAccum(-0.3, 0.25, 2.0, 0.5)            # clamped to [-1, 1]
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(4, 40, 30, 20)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    ramp(((0.0, 0.2, 1.0, 1.0), (1.0, 0.0, 0.5, 0.3), (0.6, 1.0, 0.0, 0.0), (0.2, 0.7, 0.9, 0.8)))
    gl.glScissor(0, 0, 64, 36)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glAccum(gl.GL_LOAD, 0.7)
    gl.glAccum(gl.GL_ADD, -0.1)
    gl.glAccum(gl.GL_MULT, 1.3)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    ramp(((1.0, 1.0, 0.0, 1.0), (0.0, 0.5, 1.0, 1.0), (0.3, 0.0, 0.6, 1.0), (0.9, 0.4, 0.2, 1.0)))
    gl.glAccum(gl.GL_ACCUM, 0.45)
    gl.glScissor(20, 10, 30, 44)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glAccum(gl.GL_ADD, 0.05)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glAccum(gl.GL_RETURN, 1.6)
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glScissor(10, 30, 40, 24)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glAccum(gl.GL_RETURN, 0.9)
