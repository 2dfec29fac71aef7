"""Transforms: glViewport sub-rectangles, matrix stacks, glLoadMatrix/glMultMatrix."""
from conformance.scenes import scene
from conformance.scenes._common import clear, light, lit_view, material, ortho, perspective
from conformance.scenes._geometry import draw_sphere
from conformance.scenes.primitives import MODE_VERTICES, draw_mode


@scene(width=128, height=96)
def viewport_subrects(gl):
    """The same picture in viewports of odd sizes and offsets, one hanging off the window."""
    clear(gl, depth=False)
    ortho(gl)
    for x, y, w, h in ((0, 0, 64, 48), (64, 0, 37, 53), (70, 50, 51, 31), (3, 45, 45, 45),
                       (100, 70, 60, 40)):
        gl.glViewport(x, y, w, h)
        draw_mode(gl, "TRIANGLE_FAN", MODE_VERTICES["TRIANGLE_FAN"])
        draw_mode(gl, "LINE_LOOP", [(-1.0, -1.0), (1.0, -1.0), (0.999, 0.999), (-1.0, 1.0)])


@scene(width=128, height=96)
def push_pop_matrix(gl):
    """A jointed arm: rotate/translate/scale under nested glPushMatrix/glPopMatrix."""
    lit_view(gl, 128, 96, distance=8.0)
    light(gl, 0, position=(1.0, 2.0, 3.0, 0.0))
    gl.glRotatef(20.0, 1.0, 0.0, 0.0)
    gl.glTranslatef(-2.5, -0.5, 0.0)
    for k, angle in enumerate((35.0, -50.0, 40.0, -70.0)):
        gl.glRotatef(angle, 0.0, 0.0, 1.0)
        gl.glPushMatrix()
        gl.glTranslatef(0.8, 0.0, 0.0)
        gl.glScalef(0.8, 0.25, 0.25)
        gl.glEnable(gl.GL_NORMALIZE)
        material(gl, diffuse=(0.3 + 0.2 * k, 0.8 - 0.15 * k, 0.4, 1.0))
        draw_sphere(gl, 1.0, 16, 10)
        gl.glPopMatrix()
        gl.glPushMatrix()
        gl.glScale(0.3, 0.3, 0.3)                # PyOpenGL alias (glScaled)
        draw_sphere(gl, 1.0, 12, 8)
        gl.glPopMatrix()
        gl.glTranslate(1.6, 0.0, 0.0)            # PyOpenGL alias (glTranslated)


@scene(width=80, height=80)
def matrix_load_mult(gl):
    """glLoadMatrixf / glMultMatrixd (column-major lists) and glRotated about a skew axis."""
    clear(gl)
    perspective(gl, 45.0, 1.0, 1.0, 10.0)
    gl.glLoadMatrixf([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.2, -0.1, -4, 1])
    gl.glMultMatrixd([1, 0.3, 0, 0, -0.2, 1, 0.1, 0, 0, 0, 1, 0, 0, 0, 0, 1])
    gl.glRotated(33.0, 1.0, 2.0, 0.5)
    for k, mode in enumerate(("QUADS", "TRIANGLES")):
        gl.glPushMatrix()
        gl.glTranslatef(0.0, 0.0, -0.3 * k)
        draw_mode(gl, mode, MODE_VERTICES[mode])
        gl.glPopMatrix()
