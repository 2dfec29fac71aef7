"""Per-fragment operations and buffers: depth functions, depth mask, clear depth,
glDepthRange, face culling and glFrontFace, every GL 1.1 blend factor, alpha test,
scissor, colour mask."""
from conformance.scenes import scene
from conformance.scenes._common import clear, ortho
from conformance.scenes.primitives import MODE_VERTICES, color, draw_mode

DEPTH_FUNCS = ("NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS")


def _tilted_quad(gl, rgb0, rgb1, z0, z1, x0=-0.9, x1=0.9, y0=-0.8, y1=0.8):
    """A quad whose depth runs from z0 (left) to z1 (right); ortho near -1 far 1."""
    gl.glBegin(gl.GL_QUADS)
    for x, y, z, rgb in ((x0, y0, z0, rgb0), (x1, y0, z1, rgb1), (x1, y1, z1, rgb1),
                         (x0, y1, z0, rgb0)):
        gl.glColor3f(*rgb)
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def _depth_scene(func, mask=True, clear_depth=1.0):
    def draw(gl):
        gl.glClearDepth(clear_depth)
        clear(gl)
        ortho(gl)
        _tilted_quad(gl, (0.9, 0.2, 0.2), (0.9, 0.6, 0.2), -0.8, 0.8)
        gl.glDepthFunc(getattr(gl, "GL_" + func))
        gl.glDepthMask(gl.GL_TRUE if mask else gl.GL_FALSE)
        _tilted_quad(gl, (0.2, 0.3, 0.9), (0.2, 0.9, 0.7), 0.6, -0.6, -0.7, 0.95)
        # a band in the plane of the first quad: equal depths where interpolation agrees
        _tilted_quad(gl, (0.8, 0.8, 0.8), (0.5, 0.5, 0.5), -0.8, 0.8, y0=-0.3, y1=0.35)
        gl.glDepthFunc(gl.GL_LESS)
        draw_mode(gl, "TRIANGLE_FAN", [(0.5 * x, 0.5 * y) for x, y in
                                        MODE_VERTICES["TRIANGLE_FAN"]])
    return draw


for _func in DEPTH_FUNCS:
    scene(64, 64, name=f"depth_func_{_func.lower()}")(_depth_scene(_func))
scene(64, 64, name="depth_mask_off")(_depth_scene("LESS", mask=False))
scene(64, 64, name="depth_clear_value")(_depth_scene("LESS", clear_depth=0.55))


@scene(width=96, height=64)
def depth_range(gl):
    """glDepthRange halves swap the order of two interpenetrating quads; then reversed."""
    clear(gl)
    ortho(gl)
    for k, (near, far) in enumerate(((0.5, 1.0), (0.0, 0.5), (1.0, 0.0), (0.25, 0.75))):
        gl.glDepthRange(near, far)
        gl.glViewport(0 if k < 2 else 48, 0, 48, 64)
        _tilted_quad(gl, color(k), color(k + 1), -0.5 + 0.3 * k, 0.4)
    gl.glDepthRange(0.0, 1.0)
    gl.glViewport(0, 0, 96, 64)
    _tilted_quad(gl, (1, 1, 1), (0.2, 0.2, 0.2), 0.9, -0.9, -0.95, 0.95)


# ------------------------------------------------------------------ culling
def _cull_scene(face, front):
    def draw(gl):
        clear(gl, depth=False)
        ortho(gl)
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(getattr(gl, "GL_" + face))
        gl.glFrontFace(getattr(gl, "GL_" + front))
        for mode in ("TRIANGLES", "TRIANGLE_STRIP", "QUADS", "LINE_LOOP", "POINTS"):
            draw_mode(gl, mode, MODE_VERTICES[mode])      # both windings; lines never culled
    return draw


for _face, _front in (("BACK", "CCW"), ("FRONT", "CCW"), ("BACK", "CW"), ("FRONT", "CW"),
                      ("FRONT_AND_BACK", "CCW")):
    scene(64, 64, name=f"cull_{_face.lower()}_{_front.lower()}")(_cull_scene(_face, _front))


# ------------------------------------------------------------------ blending
SRC_FACTORS = ("ZERO", "ONE", "DST_COLOR", "ONE_MINUS_DST_COLOR", "SRC_ALPHA",
               "ONE_MINUS_SRC_ALPHA", "DST_ALPHA", "ONE_MINUS_DST_ALPHA", "SRC_ALPHA_SATURATE")
DST_FACTORS = ("ZERO", "ONE", "SRC_COLOR", "ONE_MINUS_SRC_COLOR", "SRC_ALPHA",
               "ONE_MINUS_SRC_ALPHA", "DST_ALPHA", "ONE_MINUS_DST_ALPHA")


def _blend_scene(src):
    """One column per destination factor: a smooth RGBA destination, then a source on top."""
    def draw(gl):
        clear(gl, (0.3, 0.3, 0.3, 0.6), depth=False)
        ortho(gl, 0.0, 8.0, 0.0, 1.0)
        gl.glBegin(gl.GL_QUADS)                  # destination: rgba ramps, alpha 1 -> 0
        for x, y, c in ((0, 0, (1, 0, 0, 1)), (8, 0, (0, 1, 0, 0.5)), (8, 1, (0, 0, 1, 0)),
                        (0, 1, (1, 1, 0, 0.25))):
            gl.glColor4f(*c)
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glEnable(gl.GL_BLEND)
        for k, dst in enumerate(DST_FACTORS):
            gl.glBlendFunc(getattr(gl, "GL_" + src), getattr(gl, "GL_" + dst))
            gl.glBegin(gl.GL_QUADS)
            for x, y, c in ((k + 0.1, 0.05, (0.2, 0.9, 0.6, 0.1)),
                            (k + 0.9, 0.05, (0.9, 0.2, 0.4, 0.9)),
                            (k + 0.9, 0.95, (0.5, 0.5, 1.0, 0.6)),
                            (k + 0.1, 0.95, (1.0, 0.8, 0.1, 0.3))):
                gl.glColor4f(*c)
                gl.glVertex2f(x, y)
            gl.glEnd()
    return draw


for _src in SRC_FACTORS:
    scene(128, 40, name=f"blend_src_{_src.lower()}")(_blend_scene(_src))


# ------------------------------------------------------------------ alpha, scissor, mask
@scene(width=128, height=32)
def alpha_test_funcs(gl):
    """Each alpha function against ref 0.4 on an alpha ramp with a constant-0.4 band."""
    clear(gl, depth=False)
    ortho(gl, 0.0, 8.0, 0.0, 1.0)
    gl.glEnable(gl.GL_ALPHA_TEST)
    for k, func in enumerate(DEPTH_FUNCS):
        gl.glAlphaFunc(getattr(gl, "GL_" + func), 0.4)
        gl.glBegin(gl.GL_QUADS)
        for x, y, a in ((k, 0.0, 0.0), (k + 1, 0.0, 0.0), (k + 1, 0.7, 1.0), (k, 0.7, 1.0),
                        (k, 0.75, 0.4), (k + 1, 0.75, 0.4), (k + 1, 1.0, 0.4), (k, 1.0, 0.4)):
            gl.glColor4f(0.2 + 0.1 * k, 1.0 - 0.1 * k, 0.5, a)
            gl.glVertex2f(x, y)
        gl.glEnd()


@scene(width=80, height=64)
def scissor_test(gl):
    """Scissored clears and draws, one box partly outside the window."""
    clear(gl, depth=False)
    ortho(gl)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    for k, box in enumerate(((5, 4, 30, 20), (30, 15, 40, 37), (60, 50, 40, 40))):
        gl.glScissor(*box)
        gl.glClearColor(*color(k), 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glClearColor(0.1, 0.15, 0.25, 0.0)    # keep the recorded background
        draw_mode(gl, "POLYGON", MODE_VERTICES["POLYGON"], lambda i, k=k: color(i + k))


@scene(width=64, height=64)
def color_mask(gl):
    """glColorMask per channel, on draws and on a clear."""
    clear(gl, depth=False)
    ortho(gl)
    for k, mask in enumerate(((1, 0, 0, 1), (0, 1, 1, 0), (1, 1, 0, 0), (0, 0, 0, 1))):
        gl.glColorMask(*mask)
        gl.glPushMatrix()
        gl.glTranslatef(-0.5 + (k % 2), -0.5 + (k // 2), 0.0)
        gl.glScalef(0.45, 0.45, 1.0)
        draw_mode(gl, "TRIANGLE_FAN", MODE_VERTICES["TRIANGLE_FAN"], lambda i: (1, 1, 1))
        gl.glPopMatrix()
    gl.glColorMask(gl.GL_FALSE, gl.GL_TRUE, gl.GL_FALSE, gl.GL_FALSE)
    gl.glClearColor(0.0, 0.5, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColorMask(1, 1, 1, 1)
    gl.glClearColor(0.1, 0.5, 0.25, 0.0)     # what the background now is (coverage)
