"""GL 1.4 / ARB_imaging blending: glBlendEquation (every equation), the constant-colour
factors with glBlendColor, glBlendFuncSeparate and glBlendEquationSeparate (the alpha
channel is in the image), the blend colour clamped, glPushAttrib(GL_COLOR_BUFFER_BIT) and
display lists, and glDrawPixels through the same blend.  Every blend meets an already
drawn, smoothly varying background (colour and alpha), so each pixel blends other bytes
and a rounding mistake in the 8-bit products shows."""
from conformance.scenes import scene
from conformance.scenes._common import clear, ortho

EQUATIONS = ("FUNC_ADD", "FUNC_SUBTRACT", "FUNC_REVERSE_SUBTRACT", "MIN", "MAX")
CONSTANT_FACTORS = ("CONSTANT_COLOR", "ONE_MINUS_CONSTANT_COLOR", "CONSTANT_ALPHA", "ONE_MINUS_CONSTANT_ALPHA")


def background(gl, columns, rows=1.0):
    """A smooth quad under everything, drawn without blending: every colour and alpha
    byte differs from its neighbours'."""
    gl.glDisable(gl.GL_BLEND)
    gl.glBegin(gl.GL_QUADS)
    for x, y, c in ((0, 0, (0.9, 0.1, 0.3, 0.2)), (columns, 0, (0.1, 0.8, 0.9, 0.95)),
                    (columns, rows, (0.6, 0.95, 0.05, 0.55)), (0, rows, (0.05, 0.35, 0.7, 0.0))):
        gl.glColor4f(*c)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glEnable(gl.GL_BLEND)


def cell(gl, x, y, w=1.0, h=1.0):
    """A smooth quad inside cell (x, y), colours and alpha across the whole range."""
    gl.glBegin(gl.GL_QUADS)
    for px, py, c in ((x + 0.08 * w, y + 0.08 * h, (0.2, 0.9, 0.6, 0.1)),
                      (x + 0.92 * w, y + 0.08 * h, (0.95, 0.25, 0.4, 0.9)),
                      (x + 0.92 * w, y + 0.92 * h, (0.5, 0.5, 1.0, 0.6)),
                      (x + 0.08 * w, y + 0.92 * h, (1.0, 0.75, 0.05, 0.35))):
        gl.glColor4f(*c)
        gl.glVertex2f(px, py)
    gl.glEnd()


def setup(gl, columns, rows):
    clear(gl, depth=False)
    ortho(gl, 0.0, columns, 0.0, rows)
    background(gl, columns, rows)


@scene(width=150, height=96)
def blend_ext_equations(gl):
    """Each equation (columns) with four factor pairs (rows): transparency, additive, the
    colours themselves and a constant-colour pair; MIN and MAX ignore the factors."""
    pairs = (("SRC_ALPHA", "ONE_MINUS_SRC_ALPHA"), ("ONE", "ONE"), ("SRC_COLOR", "DST_COLOR"),
             ("CONSTANT_COLOR", "ONE_MINUS_SRC_ALPHA"))
    setup(gl, len(EQUATIONS), len(pairs))
    gl.glBlendColor(0.3, 0.75, 0.55, 0.4)
    for j, (s, d) in enumerate(pairs):
        gl.glBlendFunc(getattr(gl, "GL_" + s), getattr(gl, "GL_" + d))
        for k, eq in enumerate(EQUATIONS):
            gl.glBlendEquation(getattr(gl, "GL_" + eq))
            cell(gl, k, j)


@scene(width=160, height=100)
def blend_ext_constant_factors(gl):
    """The four constant-colour factors as the source factor (first four columns) and as
    the destination factor (last four), each against the others and GL_ZERO / GL_ONE /
    GL_SRC_ALPHA (rows), with a blend colour of every channel different."""
    others = ("ZERO", "ONE", "SRC_ALPHA", "DST_COLOR", "ONE_MINUS_DST_ALPHA")
    setup(gl, 2 * len(CONSTANT_FACTORS), len(others))
    gl.glBlendColor(0.3, 0.75, 0.55, 0.4)
    for j, other in enumerate(others):
        for k, f in enumerate(CONSTANT_FACTORS):
            gl.glBlendFunc(getattr(gl, "GL_" + f), getattr(gl, "GL_" + other))
            cell(gl, k, j)
            gl.glBlendFunc(getattr(gl, "GL_" + other), getattr(gl, "GL_" + CONSTANT_FACTORS[(k + j) % 4]))
            cell(gl, k + 4, j)


@scene(width=150, height=90)
def blend_ext_separate(gl):
    """glBlendFuncSeparate (rgb and alpha factors apart) and glBlendEquationSeparate (rgb
    and alpha equations apart); the alpha channel is part of the image."""
    funcs = (("SRC_ALPHA", "ONE_MINUS_SRC_ALPHA", "ONE", "ZERO"),
             ("ONE", "ONE", "ZERO", "ONE_MINUS_SRC_ALPHA"),
             ("CONSTANT_ALPHA", "DST_ALPHA", "SRC_ALPHA_SATURATE", "CONSTANT_COLOR"))
    setup(gl, len(EQUATIONS), len(funcs))
    gl.glBlendColor(0.65, 0.2, 0.85, 0.7)
    for j, f in enumerate(funcs):
        gl.glBlendFuncSeparate(*(getattr(gl, "GL_" + x) for x in f))
        for k, eq in enumerate(EQUATIONS):
            gl.glBlendEquationSeparate(getattr(gl, "GL_" + eq), getattr(gl, "GL_" + EQUATIONS[(k + 2 + j) % 5]))
            cell(gl, k, j)


@scene(width=120, height=64)
def blend_ext_color_clamp_state(gl):
    """A blend colour out of [0, 1] (clamped), the blend state saved and restored by
    glPushAttrib(GL_COLOR_BUFFER_BIT), recorded in a display list, and glDrawPixels
    blended by it."""
    setup(gl, 4, 2)
    gl.glBlendColor(1.7, -0.4, 0.5, 2.0)
    gl.glBlendFunc(gl.GL_CONSTANT_COLOR, gl.GL_ONE_MINUS_CONSTANT_ALPHA)
    cell(gl, 0, 0)
    gl.glPushAttrib(gl.GL_COLOR_BUFFER_BIT)
    gl.glBlendColor(0.1, 0.9, 0.3, 0.6)
    gl.glBlendEquation(gl.GL_FUNC_REVERSE_SUBTRACT)
    gl.glBlendFuncSeparate(gl.GL_ONE, gl.GL_CONSTANT_COLOR, gl.GL_CONSTANT_ALPHA, gl.GL_ONE)
    cell(gl, 1, 0)
    gl.glPopAttrib()
    cell(gl, 2, 0)                     # the first state again
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glBlendColor(0.8, 0.45, 0.15, 0.25)
    gl.glBlendEquationSeparate(gl.GL_FUNC_SUBTRACT, gl.GL_MAX)
    gl.glBlendFunc(gl.GL_ONE_MINUS_CONSTANT_COLOR, gl.GL_CONSTANT_ALPHA)
    gl.glEndList()
    cell(gl, 3, 0)                     # not yet the list's state
    gl.glCallList(1)
    cell(gl, 0, 1)
    # glDrawPixels through the same blend (the rectangle path's fragment operations)
    pixels = bytes((7 * i * i + 31 * i) & 0xFF for i in range(20 * 14 * 4))
    gl.glRasterPos2f(1.2, 1.2)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, pixels)
    gl.glBlendEquation(gl.GL_MIN)
    gl.glRasterPos2f(2.2, 1.2)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, pixels)
    gl.glBlendEquation(gl.GL_FUNC_ADD)
    gl.glBlendFuncSeparate(gl.GL_CONSTANT_ALPHA, gl.GL_ONE_MINUS_CONSTANT_COLOR, gl.GL_ZERO, gl.GL_CONSTANT_COLOR)
    cell(gl, 3, 1)
