"""Polygon stipple (glPolygonStipple, GL_POLYGON_STIPPLE): the Red Book's polys.c patterns,
the 32-pixel period at odd window offsets and heights that are not a multiple of 32 (which
row of the pattern a window row takes), the unpack state, stipple with depth test,
blending and stencil, lines, points and outlines left unstippled, glPushAttrib/glPopAttrib
and display lists."""
from conformance.scenes import scene
from conformance.scenes._common import clear, pixel_ortho
from conformance.scenes.primitives import color

# polys.c (OpenGL Programming Guide): a fly and a halftone, 32 rows of 4 bytes, bottom row first
FLY = bytes((
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03, 0x80, 0x01, 0xC0, 0x06, 0xC0, 0x03, 0x60,
    0x04, 0x60, 0x06, 0x20, 0x04, 0x30, 0x0C, 0x20, 0x04, 0x18, 0x18, 0x20, 0x04, 0x0C, 0x30, 0x20,
    0x04, 0x06, 0x60, 0x20, 0x44, 0x03, 0xC0, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22,
    0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22,
    0x66, 0x01, 0x80, 0x66, 0x33, 0x01, 0x80, 0xCC, 0x19, 0x81, 0x81, 0x98, 0x0C, 0xC1, 0x83, 0x30,
    0x07, 0xE1, 0x87, 0xE0, 0x03, 0x3F, 0xFC, 0xC0, 0x03, 0x31, 0x8C, 0xC0, 0x03, 0x33, 0xCC, 0xC0,
    0x06, 0x64, 0x26, 0x60, 0x0C, 0xCC, 0x33, 0x30, 0x18, 0xCC, 0x33, 0x18, 0x10, 0xC4, 0x23, 0x08,
    0x10, 0x63, 0xC6, 0x08, 0x10, 0x30, 0x0C, 0x08, 0x10, 0x18, 0x18, 0x08, 0x10, 0x00, 0x00, 0x08))
HALFTONE = bytes((0xAA, 0xAA, 0xAA, 0xAA, 0x55, 0x55, 0x55, 0x55) * 16)


def ramp(seed, n=128):
    """``n`` bytes with no symmetry (every row, column and bit order tells apart)."""
    return bytes((37 * k * k + 11 * k + seed) & 0xFF for k in range(n))


def rect(gl, x0, y0, x1, y1, rgb):
    gl.glColor3f(*rgb)
    gl.glRectf(x0, y0, x1, y1)


@scene(width=112, height=45)
def pstipple_polys_fly_halftone(gl):
    """polys.c: a solid rectangle, then the fly and the halftone, in flat shading; the
    window is 45 rows high, so the pattern's bottom row is not the window's top row mod 32."""
    clear(gl, depth=False)
    pixel_ortho(gl, 112, 45)
    gl.glShadeModel(gl.GL_FLAT)
    rect(gl, 2, 3, 36, 42, (1, 1, 1))
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glPolygonStipple(FLY)
    rect(gl, 38, 3, 74, 42, (1, 0.9, 0.2))
    gl.glPolygonStipple(list(HALFTONE))
    rect(gl, 76, 3, 110, 42, (0.3, 0.9, 1))
    gl.glDisable(gl.GL_POLYGON_STIPPLE)


@scene(width=70, height=53)
def pstipple_odd_offsets_smooth(gl):
    """An asymmetric pattern over smooth triangles, a strip and a quad at odd window
    positions (a viewport at (3, 5)), crossing the 32-pixel period in x and y; a quad
    with four different colours (whose diagonal the draw pipeline chooses); a culled and
    a kept triangle.  Lines, points and GL_LINE outlines drawn meanwhile are not
    stippled."""
    clear(gl, depth=False)
    gl.glViewport(3, 5, 64, 47)
    pixel_ortho(gl, 64, 47)
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glPolygonStipple(ramp(5))
    gl.glBegin(gl.GL_TRIANGLES)
    for k, (x, y) in enumerate(((1.3, 1.6), (40.7, 2.2), (20.4, 45.1))):
        gl.glColor3f(*color(k))
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    for k, (x, y) in enumerate(((30.5, 20.25), (62.0, 24.0), (60.5, 45.5), (34.0, 41.0))):
        gl.glColor3f(*color(k + 3))
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glBegin(gl.GL_TRIANGLE_STRIP)     # the second triangle faces back and is culled
    for k, (x, y) in enumerate(((44.0, 2.0), (62.0, 3.0), (45.0, 17.0), (63.0, 12.0), (55.0, 19.0))):
        gl.glColor3f(*color(k + 1))
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glDisable(gl.GL_CULL_FACE)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glLineWidth(2.0)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(2.5, 30.25)
    gl.glVertex2f(28.5, 44.75)
    gl.glEnd()
    gl.glPointSize(5.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(8.0, 40.0)
    gl.glEnd()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glBegin(gl.GL_TRIANGLES)
    for x, y in ((4.25, 20.5), (26.5, 22.75), (12.5, 38.5)):
        gl.glVertex2f(x, y)
    gl.glEnd()


@scene(width=64, height=40)
def pstipple_unpack_modes(gl):
    """The pattern through the unpack state: GL_UNPACK_LSB_FIRST, then a row length of 40
    pixels (8-byte rows at alignment 4) with skipped rows and pixels, then alignment 8 (a
    32-pixel row still takes 8 bytes), each over its own rectangle."""
    clear(gl, depth=False)
    pixel_ortho(gl, 64, 40)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, gl.GL_TRUE)
    gl.glPolygonStipple(ramp(9))
    rect(gl, 1, 1, 31, 19, (1, 0.5, 0.2))
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, gl.GL_FALSE)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 40)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 2)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 3)
    gl.glPolygonStipple(ramp(77, 8 * 34))
    rect(gl, 33, 1, 63, 19, (0.2, 1, 0.5))
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 0)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 0)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 0)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 8)
    gl.glPolygonStipple(ramp(140, 8 * 32))
    rect(gl, 1, 21, 63, 39, (0.5, 0.3, 1))


@scene(width=64, height=64)
def pstipple_depth_blend_stencil(gl):
    """A stippled, translucent quad in front of an opaque one: its holes write no depth and
    no stencil (llvmpipe discards them before the tests), so a third quad drawn between
    the two shows through the holes only, and a last quad where the stencil is still 0."""
    clear(gl)
    pixel_ortho(gl, 64, 64)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glClearStencil(0)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)

    def quad(x0, y0, x1, y1, z, rgba):
        gl.glColor4f(*rgba)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
            gl.glVertex3f(x, y, z)
        gl.glEnd()

    quad(4, 4, 44, 44, -0.5, (0.9, 0.2, 0.2, 1.0))      # opaque, at the back (glOrtho: -z is far)
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glPolygonStipple(FLY)
    quad(14, 14, 60, 60, 0.5, (0.2, 0.4, 1.0, 0.6))     # stippled, translucent, in front
    gl.glDisable(gl.GL_POLYGON_STIPPLE)
    quad(8, 30, 62, 40, 0.0, (0.2, 1.0, 0.3, 1.0))      # between: through the holes only
    gl.glStencilFunc(gl.GL_EQUAL, 0, 0xFF)
    gl.glDisable(gl.GL_DEPTH_TEST)
    quad(0, 50, 64, 58, 0.0, (1.0, 1.0, 0.2, 1.0))      # where no fragment touched the stencil


@scene(width=64, height=48)
def pstipple_attrib_and_lists(gl):
    """glPushAttrib(GL_POLYGON_STIPPLE_BIT | GL_ENABLE_BIT) and glPopAttrib restore the
    pattern and the enable, GL_POLYGON_BIT the enable; stipple off draws solid again; a
    display list compiled under GL_UNPACK_LSB_FIRST keeps the pattern it was given."""
    clear(gl, depth=False)
    pixel_ortho(gl, 64, 48)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glPolygonStipple(FLY)
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    rect(gl, 1, 1, 21, 15, (1, 1, 1))
    gl.glPushAttrib(gl.GL_POLYGON_STIPPLE_BIT | gl.GL_ENABLE_BIT)
    gl.glPolygonStipple(HALFTONE)
    rect(gl, 22, 1, 42, 15, (1, 0.6, 0.2))
    gl.glDisable(gl.GL_POLYGON_STIPPLE)
    rect(gl, 43, 1, 63, 15, (0.2, 0.6, 1))              # solid
    gl.glPopAttrib()                                    # the fly, enabled
    rect(gl, 1, 16, 21, 31, (0.4, 1, 0.4))
    gl.glPushAttrib(gl.GL_POLYGON_BIT)
    gl.glDisable(gl.GL_POLYGON_STIPPLE)
    gl.glPopAttrib()                                    # enabled again
    rect(gl, 22, 16, 42, 31, (1, 0.3, 0.8))
    lst = gl.glGenLists(1)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, gl.GL_TRUE)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glPolygonStipple(ramp(3))
    gl.glEndList()
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, gl.GL_FALSE)
    rect(gl, 43, 16, 63, 31, (0.9, 0.9, 0.3))           # still the fly: GL_COMPILE only
    gl.glCallList(lst)
    rect(gl, 1, 32, 63, 47, (0.6, 0.6, 1))
