"""glPolygonOffset (GL 1.5 3.5.5) as llvmpipe applies it: computed in its triangle setup for
filled polygons (the slope from the plane's dz/dx, dz/dy times the factor, plus units * 2 /
(2^24 - 1)) and added to each fragment's z; and in the draw module's offset stage (per
vertex, clamped to [0, 1]) when the polygons go through the pipeline: glPolygonMode(GL_LINE
/ GL_POINT) outlines with GL_POLYGON_OFFSET_LINE / _POINT, and filled polygons while line
stipple is on."""
from conformance.scenes import scene
from conformance.scenes._common import frustum, light, material
from conformance.scenes._geometry import draw_grid, draw_sphere

W = H = 128


def _outlined_sphere(gl, factor, units, fill_offset=True, line_mode_offset=False):
    """polyoff.c: a lit sphere, then its wireframe (lighting off) on top of it."""
    gl.glEnable(gl.GL_LIGHTING)
    if fill_offset:
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonOffset(factor, units)
    draw_sphere(gl, radius=0.9, slices=14, stacks=9)
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(1.0, 1.0, 0.6)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    if line_mode_offset:
        gl.glEnable(gl.GL_POLYGON_OFFSET_LINE)
        gl.glPolygonOffset(-factor, -units)
    draw_sphere(gl, radius=0.9, slices=14, stacks=9)
    gl.glDisable(gl.GL_POLYGON_OFFSET_LINE)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)


def _lit(gl):
    gl.glClearColor(0.1, 0.15, 0.25, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    frustum(gl, -0.5, 0.5, -0.5, 0.5, 2.0, 8.0)
    light(gl, 0, position=[1.0, 1.0, 2.0, 0.0], diffuse=[1.0, 1.0, 1.0, 1.0],
          specular=[1.0, 1.0, 1.0, 1.0])
    material(gl, diffuse=[0.3, 0.5, 0.9, 1.0], specular=[0.5, 0.5, 0.5, 1.0], shininess=20.0)


def _quadrants(gl, cases):
    for k, draw in enumerate(cases):
        gl.glViewport((k % 2) * W // 2, (k // 2) * H // 2, W // 2, H // 2)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(0.0, 0.0, -4.5)
        gl.glRotatef(30.0 + 25 * k, 1.0, 0.6, 0.2)
        draw()


@scene(width=W, height=H)
def offset_fill_outlined_sphere(gl):
    """Four viewports: factor/units 1/1 (the outline shows), 0/-2 (the fill comes forward
    and hides most of it), 0/0 with the enable on (z-fighting as without), 4/60."""
    _lit(gl)
    _quadrants(gl, [lambda: _outlined_sphere(gl, 1.0, 1.0), lambda: _outlined_sphere(gl, 0.0, -2.0),
                    lambda: _outlined_sphere(gl, 0.0, 0.0), lambda: _outlined_sphere(gl, 4.0, 60.0)])


@scene(width=W, height=H)
def offset_line_point_modes(gl):
    """The draw module's offset stage: GL_POLYGON_OFFSET_LINE pulls a GL_LINE outline in
    front of an unoffset fill (-1/-1), GL_POLYGON_OFFSET_POINT on GL_POINT vertices;
    GL_POLYGON_OFFSET_LINE alone also moves filled polygons (llvmpipe's setup takes the
    offset whichever enable is on); and a filled floor offset while line stipple is on
    (the pipeline's offset, clamped per vertex), crossed by an unoffset one."""
    _lit(gl)

    def point_mode():
        gl.glEnable(gl.GL_LIGHTING)
        draw_sphere(gl, radius=0.9, slices=14, stacks=9)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glColor3f(1.0, 0.3, 0.3)
        gl.glPointSize(2.0)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
        gl.glEnable(gl.GL_POLYGON_OFFSET_POINT)
        gl.glPolygonOffset(-2.0, -4.0)
        draw_sphere(gl, radius=0.9, slices=14, stacks=9)
        gl.glDisable(gl.GL_POLYGON_OFFSET_POINT)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)

    def line_enable_moves_fill():
        gl.glEnable(gl.GL_LIGHTING)
        draw_sphere(gl, radius=0.9, slices=14, stacks=9)
        gl.glEnable(gl.GL_POLYGON_OFFSET_LINE)
        gl.glPolygonOffset(0.0, -3000.0)
        material(gl, diffuse=[0.9, 0.5, 0.2, 1.0])
        draw_sphere(gl, radius=0.9, slices=10, stacks=7)
        gl.glDisable(gl.GL_POLYGON_OFFSET_LINE)
        material(gl, diffuse=[0.3, 0.5, 0.9, 1.0])

    def stippled():
        gl.glDisable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LINE_STIPPLE)
        gl.glColor3f(0.8, 0.8, 0.3)
        draw_grid(gl, size=1.6, n=3, z=0.0)
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonOffset(2.0, -20.0)
        gl.glRotatef(20.0, 0.0, 1.0, 0.0)
        gl.glColor3f(0.3, 0.8, 0.8)
        draw_grid(gl, size=1.6, n=3, z=0.0)
        gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glDisable(gl.GL_LINE_STIPPLE)

    _quadrants(gl, [lambda: _outlined_sphere(gl, 1.0, 1.0, fill_offset=False, line_mode_offset=True),
                    point_mode, line_enable_moves_fill, stippled])


@scene(width=64, height=64)
def offset_units_and_slopes(gl):
    """The offset's exact size: a tilted plane drawn again over itself in strips (depth
    GL_LESS), each strip with its own factor / units, so that the offset decides the
    depth test to the last Z24 step: units of a fraction of the 2 / (2^24 - 1) step (the
    offset is added to each fragment's z, not to the vertices'), factors against the
    plane's slope, in perspective and with a large positive value."""
    gl.glClearColor(0.1, 0.15, 0.25, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    frustum(gl, -0.5, 0.5, -0.5, 0.5, 1.5, 6.0)
    gl.glTranslatef(0.0, 0.0, -2.5)
    gl.glRotatef(35.0, 1.0, 0.2, 0.0)

    def strip(y0, y1):
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((-1.2, y0), (1.2, y0), (1.2, y1), (-1.2, y1)):
            gl.glVertex3f(x, y, 0.3 * x)
        gl.glEnd()

    gl.glColor3f(0.5, 0.5, 0.5)
    strip(-1.2, 1.2)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    cases = [(0.0, -0.2), (0.0, -0.25), (0.0, -0.3), (0.0, -0.5), (0.0, -0.6), (0.0, -1.0),
             (-0.001, 0.0), (-0.01, 0.0), (-0.05, 0.0), (-0.2, 0.5), (-1.0, 1.0), (3.0, -2.0)]
    for k, (factor, units) in enumerate(cases):
        gl.glPolygonOffset(factor, units)
        gl.glColor3f(0.1 + 0.07 * k, 0.9 - 0.06 * k, 0.3 + 0.05 * (k % 4))
        strip(-1.2 + 0.2 * k, -1.0 + 0.2 * k)
