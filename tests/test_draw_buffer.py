"""glDrawBuffer / glReadBuffer and the transpose-matrix commands, checked against real Mesa
with the call programs of test_gl_errors.py (one Mesa subprocess for this file).

The Mesa side is OSMesa's context: single-buffered (GL_DOUBLEBUFFER false), and yet it
accepts GL_BACK -- Mesa names the front buffer by it then (buffers.c
_mesa_back_to_front_if_single_buffered) -- so ``pyfixedgl.Context`` is single-buffered by
default too.  The double-buffered behaviour (a GLUT_DOUBLE window's front and back
buffers, what a swap does to them) is measured on Mesa GLX by the whole programs
conformance/programs/front_overlay.py and screenshot_read_buffer.py
(tests/test_programs.py), and held here to those measurements on ``Context(...,
double_buffered=True)``."""
import numpy as np
import pytest

from test_gl_errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_NO_ERROR, assert_same_results, \
    run_on_mesa, run_on_ours

QUERIES = [["=glGetIntegerv", p] for p in ("GL_DRAW_BUFFER", "GL_READ_BUFFER", "GL_DOUBLEBUFFER",
                                           "GL_STEREO", "GL_AUX_BUFFERS")]
MATRICES = [["=glGetFloatv", p] for p in ("GL_MODELVIEW_MATRIX", "GL_TRANSPOSE_MODELVIEW_MATRIX",
                                          "GL_TRANSPOSE_PROJECTION_MATRIX", "GL_TRANSPOSE_TEXTURE_MATRIX")]
MATRICES += [["=glGetDoublev", "GL_TRANSPOSE_MODELVIEW_MATRIX"], ["=glGetFloatv", "GL_PROJECTION_MATRIX"]]

VALID = ["GL_NONE", "GL_FRONT_LEFT", "GL_BACK_LEFT", "GL_FRONT", "GL_BACK", "GL_LEFT", "GL_FRONT_AND_BACK"]
MISSING = ["GL_RIGHT", "GL_FRONT_RIGHT", "GL_BACK_RIGHT", "GL_AUX0", "GL_AUX3", "GL_COLOR_ATTACHMENT0",
           "GL_COLOR_ATTACHMENT0+8", "GL_COLOR_ATTACHMENT0+31"]
BAD = ["GL_TEXTURE_2D", "GL_DEPTH", "GL_COLOR", 0x1234, "GL_AUX0+4", "GL_FRONT_AND_BACK+8",
       "GL_COLOR_ATTACHMENT0+32", 1]
M = [float(k + 1) for k in range(16)]
N = [2.0, 0.0, 0.0, 1.0, 0.0, 0.5, 0.0, 2.0, 0.0, 0.0, 1.0, 3.0, 0.0, 0.0, 0.0, 1.0]


def _each(fn, modes):
    return [[[fn, m]] for m in modes]


def _restored(fn, modes):
    """Each mode, then the default back (so that every group starts from GL_FRONT)."""
    return [[[fn, m], ["?err"], *QUERIES, [fn, "GL_FRONT"]] for m in modes]


CASES = [
    ("defaults", [], []),
    ("draw_buffer_modes", [], _restored("glDrawBuffer", VALID)),
    ("draw_buffer_missing", [], _each("glDrawBuffer", MISSING)),
    ("draw_buffer_bad_enum", [], _each("glDrawBuffer", BAD)),
    ("read_buffer_modes", [], _restored("glReadBuffer", VALID)),
    ("read_buffer_missing", [], _each("glReadBuffer", MISSING)),
    ("read_buffer_bad_enum", [], _each("glReadBuffer", BAD)),
    ("inside_begin_end", [],
     [[["glBegin", "GL_POINTS"], ["glDrawBuffer", "GL_NONE"], ["glEnd"]],
      [["glBegin", "GL_POINTS"], ["glReadBuffer", "GL_NONE"], ["glEnd"]],
      [["glBegin", "GL_POINTS"], ["glLoadTransposeMatrixf", M], ["glEnd"]]]),
    # the draw buffer is GL_COLOR_BUFFER_BIT's, the read buffer GL_PIXEL_MODE_BIT's
    ("push_pop", [],
     [[["glPushAttrib", "GL_COLOR_BUFFER_BIT"], ["glDrawBuffer", "GL_NONE"], ["glReadBuffer", "GL_BACK"]],
      [["glPopAttrib"]],
      [["glPushAttrib", "GL_PIXEL_MODE_BIT"], ["glDrawBuffer", "GL_BACK"], ["glReadBuffer", "GL_NONE"]],
      [["glPopAttrib"]],
      [["glPushAttrib", "GL_ALL_ATTRIB_BITS"], ["glDrawBuffer", "GL_FRONT_AND_BACK"], ["glReadBuffer", "GL_LEFT"]],
      [["glPopAttrib"]]]),
    # both are compiled into lists, and checked when the list runs
    ("display_list", [],
     [[["glNewList", 1, "GL_COMPILE"], ["glDrawBuffer", "GL_NONE"], ["glReadBuffer", "GL_BACK"], ["glEndList"]],
      [["glCallList", 1]],
      [["glNewList", 2, "GL_COMPILE"], ["glDrawBuffer", "GL_AUX1"], ["glReadBuffer", 0x1234], ["glEndList"]],
      [["glCallList", 2]],
      [["glNewList", 3, "GL_COMPILE_AND_EXECUTE"], ["glDrawBuffer", "GL_FRONT"], ["glEndList"]]]),
]

MATRIX_CASES = [
    ("transpose_load_mult", [],
     [[["glLoadTransposeMatrixf", M]], [["glMultTransposeMatrixd", N]], [["glLoadTransposeMatrixd", N]],
      [["glMultTransposeMatrixf", {"np": M, "dtype": "float64"}]],
      [["glMatrixMode", "GL_PROJECTION"], ["glLoadTransposeMatrixf", N], ["glMatrixMode", "GL_TEXTURE"],
       ["glMultTransposeMatrixf", M], ["glMatrixMode", "GL_MODELVIEW"]]]),
    ("transpose_display_list", [],
     [[["glNewList", 1, "GL_COMPILE"], ["glLoadTransposeMatrixf", M], ["glMultTransposeMatrixd", N],
       ["glEndList"]],
      [["glCallList", 1]],
      [["glLoadIdentity"], ["glNewList", 2, "GL_COMPILE_AND_EXECUTE"], ["glMultTransposeMatrixf", N],
       ["glEndList"]]]),
]

# --------------------------------------------------------------------------- pixels
SQUARE = [["glBegin", "GL_QUADS"], ["glVertex3f", -0.5, -0.5, 0.25], ["glVertex3f", 0.5, -0.5, 0.25],
          ["glVertex3f", 0.5, 0.5, 0.25], ["glVertex3f", -0.5, 0.5, 0.25], ["glEnd"]]
TRI = [["glBegin", "GL_TRIANGLES"], ["glVertex3f", -1, -1, -0.5], ["glVertex3f", 1, -1, -0.5],
       ["glVertex3f", 0, 1, 0.9], ["glEnd"]]
DEPTH = [["=glReadPixels", 0, 0, 8, 8, "GL_DEPTH_COMPONENT", "GL_FLOAT"]]
# (OSMesa's depth and accumulation buffers hold no defined values before a clear)
RED = [["glClearColor", 1, 0, 0, 1], ["glClear", "GL_COLOR_BUFFER_BIT"], ["glClear", "GL_DEPTH_BUFFER_BIT"]]

DRAWINGS = {
    # a depth-only pass (lecture code: glDrawBuffer(GL_NONE)), then colour where depth is equal
    "depth_only_pass": [["glEnable", "GL_DEPTH_TEST"], ["glDrawBuffer", "GL_NONE"], *RED,
                        ["glColor3f", 0, 1, 0], *TRI, ["?err"], *DEPTH, ["?pixels"],
                        ["glDrawBuffer", "GL_BACK"], ["glDepthFunc", "GL_LEQUAL"], ["glColor3f", 0, 0, 1],
                        *SQUARE, *TRI],
    "front_and_back_blend": [*RED, ["glDrawBuffer", "GL_FRONT_AND_BACK"], ["glEnable", "GL_BLEND"],
                             ["glBlendFunc", "GL_ONE", "GL_ONE"], ["glColor3f", 0, 0.5, 0], *SQUARE,
                             ["glClearColor", 0, 0, 0.25, 1], ["glEnable", "GL_SCISSOR_TEST"],
                             ["glScissor", 0, 0, 3, 3], ["glClear", "GL_COLOR_BUFFER_BIT"]],
    # nothing reaches a GL_NONE draw buffer (clear, pixels, copies, bitmaps, accum return)
    "draw_none_pixel_ops": [*RED, ["glDrawBuffer", "GL_NONE"], ["glClearColor", 0, 1, 0, 1],
                            ["glClear", "GL_COLOR_BUFFER_BIT"], ["?err"],
                            ["glDrawPixels", 2, 2, "GL_RGBA", "GL_UNSIGNED_BYTE", [255] * 16], ["?err"],
                            ["glCopyPixels", 0, 0, 4, 4, "GL_COLOR"], ["?err"],
                            ["glBitmap", 8, 1, 0, 0, 0, 0, [255]], ["?err"],
                            ["glRasterPos2f", -0.5, -0.5], ["glCopyPixels", 0, 0, 2, 2, "GL_DEPTH"], ["?err"],
                            ["glDrawBuffer", "GL_FRONT"], ["glRasterPos2f", 0, 0],
                            ["glDrawPixels", 2, 2, "GL_RGBA", "GL_UNSIGNED_BYTE", [255] * 16],
                            ["glRasterPos2f", -1, 0], ["glCopyPixels", 4, 4, 2, 2, "GL_COLOR"]],
    # with no read buffer: colour reads fail, depth reads do not
    "read_none": [*RED, ["glReadBuffer", "GL_NONE"],
                  ["glReadPixels", 0, 0, 8, 8, "GL_RGBA", "GL_UNSIGNED_BYTE"], ["?err"], *DEPTH, ["?err"],
                  ["glRasterPos2f", 0, 0], ["glCopyPixels", 0, 0, 2, 2, "GL_COLOR"], ["?err"],
                  ["glCopyPixels", 0, 0, 2, 2, "GL_DEPTH"], ["?err"],
                  # (glCopyTexImage2D: libosmesa6 22.3 crashes with no read buffer)
                  ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 4, 4, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", None],
                  ["glCopyTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 0, 0, 2, 2], ["?err"],
                  ["glReadBuffer", "GL_BACK"], ["glCopyTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 0, 0, 2, 2],
                  ["?err"], ["glReadBuffer", "GL_FRONT"]],
}
ACCUM_DRAWINGS = {
    "accum_read_none_draw_none": [*RED, ["glClear", "GL_ACCUM_BUFFER_BIT"], ["glReadBuffer", "GL_NONE"], ["glAccum", "GL_LOAD", 1.0], ["?err"],
                                  ["glReadBuffer", "GL_FRONT"], ["glAccum", "GL_ACCUM", 0.5], ["?err"],
                                  ["glDrawBuffer", "GL_NONE"], ["glAccum", "GL_RETURN", 1.0], ["?err"],
                                  ["glDrawBuffer", "GL_FRONT_AND_BACK"], ["glEnable", "GL_SCISSOR_TEST"],
                                  ["glScissor", 0, 0, 4, 4], ["glAccum", "GL_RETURN", 0.75]],
}


def _program(setup, groups, queries):
    ops = list(setup) + [["?err"]] + queries
    for g in groups:
        ops += g + [["?err"]] + queries
    return {"size": [8, 8], "ops": ops}


def _drawing(ops, accum=0):
    return {"size": [8, 8], "accum": accum, "ops": ops + [["?err"], ["?pixels"]]}


@pytest.fixture(scope="module")
def both():
    programs = ([_program(s, g, QUERIES) for _, s, g in CASES]
                + [_program(s, g, MATRICES) for _, s, g in MATRIX_CASES]
                + [_drawing(ops) for ops in DRAWINGS.values()]
                + [_drawing(ops, 16) for ops in ACCUM_DRAWINGS.values()])
    mesa, ours = run_on_mesa(programs), run_on_ours(programs)
    names = [c[0] for c in CASES + MATRIX_CASES] + list(DRAWINGS) + list(ACCUM_DRAWINGS)
    return dict(zip(names, zip(mesa, ours)))


ALL = [c[0] for c in CASES + MATRIX_CASES] + list(DRAWINGS) + list(ACCUM_DRAWINGS)


@pytest.mark.parametrize("name", ALL)
def test_matches_mesa(both, name):
    """Every GL error, query result (type, dtype, shape, value) and pixel is Mesa's."""
    mesa, ours = both[name]
    assert_same_results(mesa, ours, name)


def test_cases_make_every_error(both):
    seen = {r["err"] for m, _ in both.values() for r in m if "err" in r}
    assert {GL_NO_ERROR, GL_INVALID_ENUM, GL_INVALID_OPERATION} <= seen


def test_drawings_draw_something(both):
    """(So that the pixel comparisons can fail.)"""
    for name in list(DRAWINGS) + list(ACCUM_DRAWINGS):
        px = np.array(both[name][0][-1]["pixels"], np.uint8).reshape(8, 8, 4)
        assert len(np.unique(px.reshape(-1, 4), axis=0)) >= 2, name


# --------------------------------------------------------------------------- double-buffered
def _read(GL, mode):
    GL.glReadBuffer(mode)
    return np.frombuffer(GL.glReadPixels(0, 0, 2, 1, GL.GL_RGB, GL.GL_UNSIGNED_BYTE), np.uint8).tolist()


def test_double_buffered_front_and_back_as_mesa_glx():
    """What Mesa GLX (llvmpipe under Xvfb, a GLUT_DOUBLE window) gave for the same calls
    (measured with a probe program; conformance/programs/front_overlay.py checks it as a
    whole program): the defaults are GL_BACK; the front buffer starts black; each buffer
    takes only what is drawn into it; GL_FRONT_AND_BACK draws into both; and the frame
    the window shows (Context.pixels) is the back buffer."""
    import pyfixedgl
    from pyfixedgl import GL
    ctx = pyfixedgl.Context(2, 1, double_buffered=True).make_current()
    assert [int(GL.glGetIntegerv(p)) for p in (GL.GL_DRAW_BUFFER, GL.GL_READ_BUFFER, GL.GL_DOUBLEBUFFER)] \
        == [GL.GL_BACK, GL.GL_BACK, 1]
    assert ctx.fb._other is None          # no front buffer until one is drawn or read
    GL.glClearColor(1, 0, 0, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    assert ctx.fb._other is None
    assert (_read(GL, GL.GL_FRONT), _read(GL, GL.GL_BACK)) == ([0] * 6, [255, 0, 0] * 2)
    GL.glDrawBuffer(GL.GL_FRONT)
    GL.glClearColor(0, 0, 1, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    assert (_read(GL, GL.GL_FRONT), _read(GL, GL.GL_BACK)) == ([0, 0, 255] * 2, [255, 0, 0] * 2)
    GL.glDrawBuffer(GL.GL_FRONT_AND_BACK)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glBegin(GL.GL_POINTS)
    GL.glColor3f(0, 1, 0)
    GL.glVertex2f(-0.5, 0)
    GL.glEnd()
    assert (_read(GL, GL.GL_FRONT), _read(GL, GL.GL_BACK)) == ([0, 255, 0, 0, 0, 255], [0, 255, 0, 255, 0, 0])
    GL.glReadBuffer(GL.GL_LEFT)               # (reads the front-left buffer)
    assert np.frombuffer(GL.glReadPixels(0, 0, 2, 1, GL.GL_RGB, GL.GL_UNSIGNED_BYTE), np.uint8).tolist() \
        == [0, 255, 0, 0, 0, 255]
    assert ctx.pixels()[0, :, :3].ravel().tolist() == [0, 255, 0, 255, 0, 0]
