"""Stencil, polygon offset and logic op API: errors, state, queries and stencil reads,
checked against real Mesa with the call programs of test_gl_errors.py (one Mesa
subprocess for this file), plus glPushAttrib/glPopAttrib and display-list recording on
pyfixedgl."""
import pytest

from test_gl_errors import GL_INVALID_ENUM, GL_NO_ERROR, assert_same_results
from test_texture import _errors, gl, run_both  # noqa: F401  (gl: the pyfixedgl fixture)

QUERIES = [["=glGetIntegerv", p] for p in (
    "GL_STENCIL_BITS", "GL_STENCIL_FUNC", "GL_STENCIL_REF", "GL_STENCIL_VALUE_MASK", "GL_STENCIL_WRITEMASK",
    "GL_STENCIL_FAIL", "GL_STENCIL_PASS_DEPTH_FAIL", "GL_STENCIL_PASS_DEPTH_PASS", "GL_STENCIL_CLEAR_VALUE")] + [
    ["=glGetFloatv", "GL_STENCIL_VALUE_MASK"], ["=glGetFloatv", "GL_STENCIL_REF"],
    ["=glGetFloatv", "GL_POLYGON_OFFSET_FACTOR"], ["=glGetFloatv", "GL_POLYGON_OFFSET_UNITS"],
    ["=glGetIntegerv", "GL_LOGIC_OP_MODE"],
    ["=glIsEnabled", "GL_STENCIL_TEST"], ["=glIsEnabled", "GL_POLYGON_OFFSET_FILL"],
    ["=glIsEnabled", "GL_COLOR_LOGIC_OP"]]
# the stencil values of the 8x8 window, as glReadPixels returns them
READ = [["=glReadPixels", 0, 0, 8, 8, "GL_STENCIL_INDEX", "GL_UNSIGNED_BYTE"]]
QUAD = [["glBegin", "GL_QUADS"], ["glVertex2f", -0.5, -0.75], ["glVertex2f", 0.75, -0.75],
        ["glVertex2f", 0.75, 0.5], ["glVertex2f", -0.5, 0.5], ["glEnd"]]

CASES = [
    ("defaults", [], []),
    ("func_bad", [], [[["glStencilFunc", 0x1234, 1, 0xFF]], [["glStencilFunc", "GL_KEEP", 1, 0xFF]]]),
    ("func_ref_clamped_masks_kept", [], [[["glStencilFunc", "GL_LESS", 300, 0x1FF]],
                                         [["glStencilFunc", "GL_GEQUAL", -5, 0xFFFFFFFF]],
                                         [["glStencilMask", 0x123]], [["glClearStencil", 0x1FF]],
                                         [["glClearStencil", -1]]]),
    ("op_bad", [], [[["glStencilOp", 0x1234, "GL_KEEP", "GL_KEEP"]], [["glStencilOp", "GL_KEEP", "GL_LESS", "GL_KEEP"]],
                    [["glStencilOp", "GL_KEEP", "GL_KEEP", "GL_ONE"]]]),
    ("op_all_ok", [], [[["glStencilOp", "GL_INCR_WRAP", "GL_DECR_WRAP", "GL_INVERT"]],
                       [["glStencilOp", "GL_ZERO", "GL_REPLACE", "GL_INCR"]], [["glStencilOp", "GL_DECR", "GL_KEEP", "GL_ZERO"]]]),
    ("inside_begin_end", [], [[["glBegin", "GL_POINTS"], ["glStencilFunc", "GL_LESS", 1, 1], ["glEnd"]],
                              [["glBegin", "GL_POINTS"], ["glPolygonOffset", 1.0, 2.0], ["glEnd"]]]),
    ("polygon_offset", [], [[["glPolygonOffset", 1.5, -2.25]], [["glEnable", "GL_POLYGON_OFFSET_FILL"]],
                            [["glPolygonOffset", "nan", 1e30]]]),
    ("logic_op", [], [[["glLogicOp", "GL_XOR"]], [["glLogicOp", 0x1234]], [["glLogicOp", "GL_LESS"]],
                      [["glEnable", "GL_COLOR_LOGIC_OP"]]]),
    ("push_pop_stencil_bit", [["glStencilFunc", "GL_EQUAL", 3, 0x0F], ["glEnable", "GL_STENCIL_TEST"]],
     [[["glPushAttrib", "GL_STENCIL_BUFFER_BIT"], ["glStencilFunc", "GL_NEVER", 9, 1], ["glStencilMask", 2],
       ["glStencilOp", "GL_ZERO", "GL_ZERO", "GL_ZERO"], ["glClearStencil", 5], ["glDisable", "GL_STENCIL_TEST"]],
      [["glPopAttrib"]]]),
    # (one group pushed at a time: Mesa 22.3 skips restoring a group that changed under a
    # nested push -- attrib.c's PopAttribState bookkeeping --, which is not modelled)
    ("push_pop_polygon_and_color_bits", [["glPolygonOffset", 2.0, 3.0], ["glLogicOp", "GL_OR"]],
     [[["glPushAttrib", "GL_POLYGON_BIT"], ["glPolygonOffset", 0.0, 0.0], ["glEnable", "GL_POLYGON_OFFSET_LINE"]],
      [["glPopAttrib"]],
      [["glPushAttrib", "GL_COLOR_BUFFER_BIT"], ["glLogicOp", "GL_NAND"], ["glEnable", "GL_COLOR_LOGIC_OP"]],
      [["glPopAttrib"]]]),
    # stencil values: clears (scissor, write mask), a quad's ops, glReadPixels of them
    ("clear_and_read", [], [
        [["glClearStencil", 0x1A5], ["glClear", "GL_STENCIL_BUFFER_BIT"]] + READ,
        [["glEnable", "GL_SCISSOR_TEST"], ["glScissor", 2, 1, 4, 5], ["glStencilMask", 0xF0], ["glClearStencil", 0x3C],
         ["glClear", "GL_STENCIL_BUFFER_BIT"]] + READ,
        [["glDisable", "GL_SCISSOR_TEST"], ["glStencilMask", 0xFF], ["glEnable", "GL_STENCIL_TEST"],
         ["glStencilFunc", "GL_NOTEQUAL", 0x35, 0x0F], ["glStencilOp", "GL_INVERT", "GL_KEEP", "GL_INCR"]] + QUAD + READ,
        [["=glReadPixels", 1, 2, 3, 2, "GL_STENCIL_INDEX", "GL_UNSIGNED_INT"]],
        [["=glReadPixels", 1, 2, 3, 2, "GL_STENCIL_INDEX", "GL_FLOAT"]]]),
    ("draw_and_copy_stencil", [["glPixelStorei", "GL_UNPACK_ALIGNMENT", 1]], [
        [["glRasterPos2f", -1.0, -1.0],
         ["glDrawPixels", 3, 2, "GL_STENCIL_INDEX", "GL_UNSIGNED_BYTE", {"np": [1, 2, 3, 250, 251, 252], "dtype": "uint8"}]]
        + READ,
        [["glRasterPos2f", 0.0, 0.0], ["glStencilMask", 0x0F], ["glCopyPixels", 0, 0, 3, 2, "GL_STENCIL"]] + READ,
        [["glDrawPixels", 1, 1, "GL_STENCIL_INDEX", "GL_FLOAT", {"np": [1.0], "dtype": "float32"}]]]),
]


@pytest.fixture(scope="module")
def both():
    return run_both(CASES, QUERIES)


@pytest.mark.parametrize("name", [c[0] for c in CASES])
def test_errors_and_state_match_mesa(both, name):
    """Error codes per call group, every query after each group, and the stencil values
    read back are Mesa's (a failed call leaves the state as it was)."""
    k = [c[0] for c in CASES].index(name)
    assert_same_results(both[0][k], both[1][k], name, bool_is_int=True)     # (glIsEnabled: int on PyOpenGL)


def test_cases_make_errors(both):
    seen = {e for rec in both[0] for e in _errors(rec)}
    assert GL_INVALID_ENUM in seen and GL_NO_ERROR in seen


# --------------------------------------------------------------------------- pyfixedgl only
def test_display_list_records_stencil_offset_and_logic_state(gl):
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glStencilFunc(gl.GL_GREATER, 7, 0x3F)
    gl.glStencilOp(gl.GL_REPLACE, gl.GL_INCR_WRAP, gl.GL_DECR)
    gl.glStencilMask(0x0E)
    gl.glClearStencil(9)
    gl.glPolygonOffset(1.0, 2.0)
    gl.glLogicOp(gl.GL_XOR)
    gl.glEndList()
    assert gl.glGetIntegerv(gl.GL_STENCIL_FUNC) == gl.GL_ALWAYS       # GL_COMPILE: not executed
    gl.glCallList(lst)
    assert gl.glGetIntegerv(gl.GL_STENCIL_FUNC) == gl.GL_GREATER
    assert gl.glGetIntegerv(gl.GL_STENCIL_REF) == 7
    assert gl.glGetIntegerv(gl.GL_STENCIL_PASS_DEPTH_PASS) == gl.GL_DECR
    assert gl.glGetIntegerv(gl.GL_STENCIL_WRITEMASK) == 0x0E
    assert gl.glGetIntegerv(gl.GL_STENCIL_CLEAR_VALUE) == 9
    assert gl.glGetFloatv(gl.GL_POLYGON_OFFSET_UNITS) == 2.0
    assert gl.glGetIntegerv(gl.GL_LOGIC_OP_MODE) == gl.GL_XOR


def test_window_without_stencil_passes_and_writes_nothing():
    """A context with no stencil buffer (a GLUT window without GLUT_STENCIL): the test
    always passes, GL_STENCIL_BITS is 0 (GL 1.5 4.1.5)."""
    import numpy as np
    import pyfixedgl
    from pyfixedgl import GL
    pyfixedgl.Context(8, 8, stencil_bits=0)
    assert GL.glGetIntegerv(GL.GL_STENCIL_BITS) == 0
    GL.glEnable(GL.GL_STENCIL_TEST)
    GL.glStencilFunc(GL.GL_NEVER, 0, 0xFF)
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        GL.glVertex2f(x, y)
    GL.glEnd()
    px = np.frombuffer(GL.glReadPixels(0, 0, 8, 8, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE), np.uint8)
    assert (px == 255).all()
