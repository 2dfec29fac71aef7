"""Antialiased points and lines (GL_POINT_SMOOTH, GL_LINE_SMOOTH): round points of sizes
1 to 12 (and their inside, which llvmpipe's coverage brightens above the colour's alpha),
thin, wide and fractional-width smooth lines at many angles, sub-pixel lines, blending as
lecture code sets it up (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_NICEST hints), the
depth test, line stipple, flat and smooth colours, perspective, and smooth outlines of
polygons in GL_LINE mode.  llvmpipe draws them as the draw module's aapoint / aaline
quads (pipeline/smooth.py).  Then point sprites (GL_POINT_SPRITE, GL_COORD_REPLACE, both
origins, attenuated in perspective), which llvmpipe rasterises as quads itself."""
import math

from conformance.scenes import scene
from conformance.scenes._common import clear, perspective, pixel_ortho

_DARK = (0.08, 0.1, 0.14, 1.0)


def _smooth_blend(gl, points=True, lines=True):
    """What lecture code does for antialiasing."""
    if points:
        gl.glEnable(gl.GL_POINT_SMOOTH)
        gl.glHint(gl.GL_POINT_SMOOTH_HINT, gl.GL_NICEST)
    if lines:
        gl.glEnable(gl.GL_LINE_SMOOTH)
        gl.glHint(gl.GL_LINE_SMOOTH_HINT, gl.GL_NICEST)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)


def _pixel_scene(gl, width, height, background=_DARK, points=True, lines=True):
    """A cleared pixel-aligned scene (no depth) with the lecture's antialiasing set up."""
    clear(gl, background, depth=False)
    pixel_ortho(gl, width, height)
    _smooth_blend(gl, points, lines)


def _star(gl, cx, cy, r, n, phase=0.0, colors=((1.0, 0.9, 0.2, 1.0), (0.2, 0.5, 1.0, 0.9))):
    gl.glBegin(gl.GL_LINES)
    for i in range(n):
        t = phase + 2 * math.pi * i / n
        gl.glColor4f(*colors[0])
        gl.glVertex2f(cx, cy)
        gl.glColor4f(*colors[1])
        gl.glVertex2f(cx + r * math.cos(t), cy + r * 0.93 * math.sin(t))
    gl.glEnd()


@scene(width=160, height=48)
def smooth_points_sizes(gl):
    """Sizes 1, 2, ... 12 (and 1.5 .. 11.5 below), at positions off the pixel grid."""
    _pixel_scene(gl, 160, 48, lines=False)
    x = 5.3
    for k in range(12):
        for row, (y, extra) in enumerate(((34.6, 0.0), (12.2, 0.5))):
            gl.glPointSize(1.0 + k + extra)
            gl.glBegin(gl.GL_POINTS)
            gl.glColor4f(1.0 - 0.06 * k, 0.4 + 0.05 * k, 0.3 + 0.5 * row, 1.0)
            gl.glVertex2f(x + 0.13 * k, y + 0.21 * k * (row - 0.5))
            gl.glEnd()
        x += 3.0 + k + 1.0
    gl.glDisable(gl.GL_BLEND)


@scene(width=96, height=64)
def smooth_points_alpha(gl):
    """Points with alpha below 1 over a two-colour background (their discs' insides take
    more than the colour's alpha, their rims just it), without blending too (alpha
    written)."""
    clear(gl, (0.9, 0.9, 0.85, 1.0), depth=False)
    pixel_ortho(gl, 96, 64)
    gl.glColor3f(0.1, 0.15, 0.5)
    gl.glRectf(0.0, 0.0, 48.0, 64.0)
    _smooth_blend(gl, lines=False)
    for j, size in enumerate((3.0, 5.0, 8.0, 11.0)):
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for i in range(6):
            gl.glColor4f(0.9, 0.3 + 0.1 * i, 0.1, 0.15 + 0.15 * i)
            gl.glVertex2f(8.4 + 15.0 * i, 8.7 + 15.2 * j)
        gl.glEnd()
    gl.glDisable(gl.GL_BLEND)
    gl.glPointSize(6.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glColor4f(0.2, 0.9, 0.4, 0.5)
    gl.glVertex2f(90.5, 58.5)
    gl.glEnd()


@scene(width=96, height=96)
def smooth_lines_thin_angles(gl):
    """36 width-1 lines from the centre at 10 degree steps, colours along them, blended."""
    _pixel_scene(gl, 96, 96, points=False)
    _star(gl, 48.3, 47.8, 44.0, 36, 0.02)


@scene(width=96, height=96)
def smooth_lines_wide_angles(gl):
    """Widths 2.5 (outer) and 4 (inner) at 15 degree steps."""
    _pixel_scene(gl, 96, 96, points=False)
    gl.glLineWidth(2.5)
    _star(gl, 48.0, 48.0, 45.0, 24, 0.1, ((0.9, 0.2, 0.2, 1.0), (0.9, 0.9, 0.3, 0.7)))
    gl.glLineWidth(4.0)
    _star(gl, 48.0, 48.0, 20.0, 12, 0.3, ((0.2, 0.9, 0.4, 1.0), (0.3, 0.4, 1.0, 1.0)))


@scene(width=128, height=64)
def smooth_lines_widths(gl):
    """Widths 0.5 to 6 in quarter steps, nearly horizontal and nearly vertical."""
    _pixel_scene(gl, 128, 64, points=False)
    for k in range(12):
        gl.glLineWidth(0.5 + 0.5 * k)
        gl.glBegin(gl.GL_LINES)
        gl.glColor4f(1.0, 0.6, 0.2, 1.0)
        gl.glVertex2f(4.0 + 10.3 * k, 3.2)
        gl.glColor4f(0.3, 0.8, 1.0, 1.0)
        gl.glVertex2f(7.5 + 10.3 * k, 28.7)
        gl.glColor4f(0.9, 0.9, 0.9, 0.8)
        gl.glVertex2f(3.0 + 10.3 * k, 36.0 + 0.9 * k)
        gl.glVertex2f(9.0 + 10.3 * k, 61.0 - 0.4 * k)
        gl.glEnd()


@scene(width=80, height=80)
def smooth_lines_short(gl):
    """Lines shorter than a pixel up to a few pixels long (the quad's length ramp), and
    smooth points between them."""
    _pixel_scene(gl, 80, 80)
    gl.glBegin(gl.GL_LINES)
    for k in range(64):
        x, y = 5.0 + 9.7 * (k % 8), 5.0 + 9.6 * (k // 8)
        length, t = 0.1 + 0.06 * k, 0.7 * k
        gl.glColor4f(1.0, 1.0 - k / 80.0, 0.3 + k / 100.0, 1.0)
        gl.glVertex2f(x, y)
        gl.glVertex2f(x + length * math.cos(t), y + length * math.sin(t))
    gl.glEnd()
    gl.glPointSize(2.0)
    gl.glBegin(gl.GL_POINTS)
    for k in range(16):
        gl.glColor4f(0.4, 1.0, 0.6, 0.9)
        gl.glVertex2f(9.8 + 19.3 * (k % 4), 9.9 + 19.2 * (k // 4))
    gl.glEnd()


@scene(width=96, height=96)
def smooth_lines_depth(gl):
    """Smooth lines and points against depth-tested triangles (each fragment of the quad
    tested at the line's interpolated depth), in perspective."""
    clear(gl, _DARK)
    perspective(gl, 45.0, 1.0, 1.0, 20.0)
    gl.glTranslatef(0.0, 0.0, -4.0)
    gl.glRotatef(35.0, 1.0, 0.2, 0.0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.3, 0.3, 0.7)
    gl.glVertex3f(-1.3, -1.2, -0.6)
    gl.glVertex3f(1.4, -1.0, 0.5)
    gl.glVertex3f(0.1, 1.3, 0.0)
    gl.glEnd()
    gl.glEnable(gl.GL_LINE_SMOOTH)
    gl.glEnable(gl.GL_POINT_SMOOTH)
    gl.glLineWidth(2.0)
    gl.glBegin(gl.GL_LINES)
    for k in range(9):
        z = -1.0 + 0.25 * k
        gl.glColor4f(1.0, 0.2 + 0.08 * k, 0.2, 1.0)
        gl.glVertex3f(-1.5, -1.1 + 0.28 * k, z)
        gl.glColor4f(0.2, 1.0, 0.3, 1.0)
        gl.glVertex3f(1.5, -1.0 + 0.26 * k, -z)
    gl.glEnd()
    gl.glPointSize(7.0)
    gl.glBegin(gl.GL_POINTS)
    for k in range(5):
        gl.glColor4f(1.0, 1.0, 0.3, 1.0)
        gl.glVertex3f(-1.0 + 0.5 * k, 0.9 - 0.4 * k, 0.6 - 0.3 * k)
    gl.glEnd()


@scene(width=96, height=96)
def smooth_lines_stipple(gl):
    """Stippled smooth strips and loops (the stipple cuts the lines first, measured along
    their length), widths 1 to 3, factors 1 to 3."""
    _pixel_scene(gl, 96, 96, points=False)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    for k, (factor, pattern, width) in enumerate(((1, 0x0F0F, 1.0), (2, 0x33CF, 2.0), (3, 0x5555, 1.5),
                                                  (1, 0xFF00, 3.0))):
        gl.glLineStipple(factor, pattern)
        gl.glLineWidth(width)
        gl.glBegin(gl.GL_LINE_STRIP if k % 2 else gl.GL_LINE_LOOP)
        for j in range(7):
            t = 0.9 * j + 0.4 * k
            gl.glColor4f(0.5 + 0.5 * math.cos(t), 0.5 + 0.5 * math.sin(t), 0.8, 1.0)
            gl.glVertex2f(48.0 + (12 + 9 * k) * math.cos(t), 48.0 + (11 + 9 * k) * math.sin(t))
        gl.glEnd()


@scene(width=96, height=80)
def smooth_lines_flat(gl):
    """Flat-shaded smooth line strips (each piece in its last vertex's colour) next to
    smooth-shaded ones, and flat smooth points."""
    _pixel_scene(gl, 96, 80)
    gl.glLineWidth(1.75)
    for k, model in enumerate((gl.GL_FLAT, gl.GL_SMOOTH)):
        gl.glShadeModel(model)
        gl.glBegin(gl.GL_LINE_STRIP)
        for j in range(9):
            gl.glColor4f((j % 3) / 2.0, ((j + 1) % 3) / 2.0, ((j + 2) % 3) / 2.0, 1.0)
            gl.glVertex2f(4.0 + 11.0 * j, 12.0 + 30.0 * k + 9.0 * (j % 2))
        gl.glEnd()
    gl.glShadeModel(gl.GL_FLAT)
    gl.glPointSize(5.0)
    gl.glBegin(gl.GL_POINTS)
    for j in range(6):
        gl.glColor4f(1.0, j / 5.0, 0.2, 1.0)
        gl.glVertex2f(8.5 + 15.7 * j, 70.3)
    gl.glEnd()


@scene(width=96, height=96)
def smooth_lines_polygon_outline(gl):
    """The lecture's antialiased wireframe: polygons in GL_LINE mode with smooth lines and
    blending (the outline's lines go through the aaline stage too), a lit-looking fan and
    a rotated quad strip, and GL_POINT mode with smooth points."""
    _pixel_scene(gl, 96, 96, (1.0, 1.0, 1.0, 1.0))
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glColor4f(0.1, 0.1, 0.3, 1.0)
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glVertex2f(30.0, 60.0)
    for k in range(11):
        t = 2 * math.pi * k / 10
        gl.glColor4f(0.1 + 0.08 * k, 0.1, 0.4, 1.0)
        gl.glVertex2f(30.0 + 24.0 * math.cos(t), 60.0 + 24.0 * math.sin(t))
    gl.glEnd()
    gl.glLineWidth(1.5)
    gl.glBegin(gl.GL_QUAD_STRIP)
    for k in range(6):
        gl.glColor4f(0.6, 0.2 + 0.1 * k, 0.1, 1.0)
        gl.glVertex2f(58.0 + 6.0 * k, 6.0 + 2.0 * k)
        gl.glVertex2f(62.0 + 6.0 * k, 30.0 + 3.0 * k)
    gl.glEnd()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glPointSize(4.0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(0.2, 0.6, 0.2, 1.0)
    for x, y in ((8.0, 8.0), (40.0, 12.0), (20.0, 30.0)):
        gl.glVertex2f(x + 0.3, y + 0.6)
    gl.glEnd()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)


def _sprite_texture(gl):
    """An 8x8 texture of distinct texels (a ramp in s and t, a dark corner at texel (0, 0))
    so that the sprites' replaced coordinates, their origin and filtering show."""
    texels = []
    for t in range(8):
        for s in range(8):
            texels += [30 * s + 20, 30 * t + 15, 255 - 25 * s, 255] if (s, t) != (0, 0) else [0, 0, 0, 255]
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(texels))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)


@scene(width=128, height=64)
def smooth_point_sprites(gl):
    """Point sprites (GL_POINT_SPRITE) of sizes 1.5 to 15 with GL_COORD_REPLACE: the top
    row with the default upper-left origin, the middle one with GL_LOWER_LEFT, the
    bottom one linear-filtered and blended without replacement (one texel, quad rule)."""
    clear(gl, _DARK, depth=False)
    pixel_ortho(gl, 128, 64)
    _sprite_texture(gl)
    gl.glEnable(gl.GL_POINT_SPRITE)
    gl.glTexEnvi(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE, gl.GL_TRUE)
    for y, origin in ((52.3, gl.GL_UPPER_LEFT), (32.6, gl.GL_LOWER_LEFT)):
        gl.glPointParameteri(gl.GL_POINT_SPRITE_COORD_ORIGIN, origin)
        x = 4.0
        for k in range(8):
            size = 1.5 + 1.9 * k
            gl.glPointSize(size)
            gl.glBegin(gl.GL_POINTS)
            gl.glColor4f(1.0, 1.0 - 0.05 * k, 0.8, 1.0)
            gl.glVertex2f(x + 0.17 * k, y)
            gl.glEnd()
            x += size + 2.5
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE, gl.GL_FALSE)
    _smooth_blend(gl, lines=False)       # (smooth points are off while sprites are on)
    gl.glPointSize(9.5)
    gl.glBegin(gl.GL_POINTS)
    for k in range(6):
        gl.glTexCoord2f(0.1 + 0.15 * k, 0.8 - 0.1 * k)
        gl.glColor4f(1.0, 1.0, 1.0, 0.4 + 0.1 * k)
        gl.glVertex2f(8.3 + 20.0 * k, 10.7)
    gl.glEnd()


@scene(width=96, height=96)
def smooth_point_sprites_perspective(gl):
    """Sprites in perspective with the depth test, attenuated sizes (GL 1.4 point
    parameters) and replaced coordinates: a grid of them receding into the scene."""
    clear(gl, _DARK)
    perspective(gl, 50.0, 1.0, 1.0, 30.0)
    _sprite_texture(gl)
    gl.glEnable(gl.GL_POINT_SPRITE)
    gl.glTexEnvi(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE, gl.GL_TRUE)
    gl.glPointSize(24.0)
    gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.3, 0.02))
    gl.glRotatef(-55.0, 1.0, 0.0, 0.0)
    gl.glTranslatef(0.0, 6.0, -4.0)
    gl.glBegin(gl.GL_POINTS)
    for i in range(6):
        for j in range(6):
            gl.glColor4f(0.5 + 0.1 * i, 1.0 - 0.1 * j, 1.0, 1.0)
            gl.glVertex3f(-2.5 + i, -2.5 + 1.3 * j, 0.3 * ((i + j) % 3))
    gl.glEnd()
