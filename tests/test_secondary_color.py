"""GL 1.4 secondary colour and fog coordinate (EXT_secondary_color, EXT_fog_coord): the
current values and their conversions, GL_FOG_COORD_SRC, the array pointers, errors,
glPushAttrib groups and display lists, checked against real Mesa with the call programs
of test_gl_errors.py (one Mesa subprocess for this file); that draws without the features
keep their vertex kernels.  The pixels: conformance/scenes/secondary_color.py (held to
exact equality with llvmpipe by tests/test_conformance.py)."""
import numpy as np
import pytest

from test_gl_errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_NO_ERROR, \
    assert_same_results, run_on_mesa, run_on_ours
from test_texture import _errors, _program

QUERIES = ([["=glGetFloatv", "GL_CURRENT_SECONDARY_COLOR"], ["=glGetIntegerv", "GL_CURRENT_SECONDARY_COLOR"],
            ["=glGetFloatv", "GL_CURRENT_FOG_COORD"], ["=glGetIntegerv", "GL_CURRENT_FOG_COORD"],
            ["=glGetFloatv", "GL_CURRENT_COLOR"]]
           + [["=glGetIntegerv", p] for p in ("GL_FOG_COORD_SRC", "GL_SECONDARY_COLOR_ARRAY_SIZE",
                                              "GL_SECONDARY_COLOR_ARRAY_TYPE", "GL_SECONDARY_COLOR_ARRAY_STRIDE",
                                              "GL_FOG_COORD_ARRAY_TYPE", "GL_FOG_COORD_ARRAY_STRIDE")]
           + [["=glIsEnabled", p] for p in ("GL_COLOR_SUM", "GL_SECONDARY_COLOR_ARRAY", "GL_FOG_COORD_ARRAY")]
           + [["=glGetBooleanv", "GL_COLOR_SUM"]])

SEC = ["glSecondaryColor3f", 0.25, -0.5, 1.5]
FOGC = ["glFogCoordf", -2.5]
SRC = ["glFogi", "GL_FOG_COORD_SRC", "GL_FOG_COORD"]
FLOATS = {"np": [0.0] * 16, "dtype": "float32"}
POINTERS = [["glSecondaryColorPointer", 4, "GL_UNSIGNED_SHORT", 12, FLOATS], ["glFogCoordPointer", "GL_DOUBLE", 8, FLOATS]]

CASES = [
    ("defaults", [], []),
    ("current_forms", [], [
        [SEC], [["glSecondaryColor3d", 0.1, 0.2, 0.3]], [["glSecondaryColor3fv", [0.7, 0.8, 0.9]]],
        [["glSecondaryColor3dv", [1.0, 2.0, 3.0]]],
        [["glSecondaryColor3ub", 255, 128, 0]], [["glSecondaryColor3ubv", [1, 2, 3]]],
        [["glSecondaryColor3b", 127, -128, 0]], [["glSecondaryColor3bv", [-1, 5, 64]]],
        [["glSecondaryColor3us", 65535, 1, 32768]], [["glSecondaryColor3usv", [7, 9, 11]]],
        [["glSecondaryColor3s", 32767, -32768, -1]], [["glSecondaryColor3sv", [100, -100, 0]]],
        [["glSecondaryColor3ui", 4294967295, 0, 2147483648]], [["glSecondaryColor3uiv", [1, 2, 3]]],
        [["glSecondaryColor3i", 2147483647, -2147483648, 0]], [["glSecondaryColor3iv", [-5, 5, 1000]]],
        [FOGC], [["glFogCoordd", 3.25]], [["glFogCoordfv", [0.5]]], [["glFogCoorddv", [-7.0]]]]),
    ("inside_begin_end", [], [
        [["glBegin", "GL_TRIANGLES"], SEC, ["glVertex3f", 0, 0, 0], ["glSecondaryColor3f", 0.5, 0.5, 0.5],
         FOGC, ["glVertex3f", 1, 0, 0], ["glFogCoordf", 4.0], ["glVertex3f", 0, 1, 0], ["glEnd"],
         # (without a flush, libosmesa6 crashes in OSMesaDestroyContext with these
         # vertices still buffered)
         ["glFinish"]]]),
    ("fog_source", [], [
        [SRC], [["glFogi", "GL_FOG_COORDINATE_SOURCE", "GL_FRAGMENT_DEPTH"]],
        [["glFogf", "GL_FOG_COORD_SRC", "GL_FOG_COORDINATE"]],
        [["glFogi", "GL_FOG_COORD_SRC", "GL_FOG"]], [["glFogi", "GL_FOG_COORD_SRC", "GL_EYE_PLANE"]],
        [["glBegin", "GL_POINTS"], ["glFogi", "GL_FOG_COORD_SRC", "GL_FRAGMENT_DEPTH"], ["glEnd"]]]),
    ("pointers", [], [
        [["glSecondaryColorPointer", 3, "GL_BYTE", 0, FLOATS]], [POINTERS[0]], [POINTERS[1]],
        [["glSecondaryColorPointer", 3, "GL_HALF_FLOAT", 0, FLOATS]], [["glFogCoordPointer", "GL_HALF_FLOAT", 4, FLOATS]],
        [["glEnableClientState", "GL_SECONDARY_COLOR_ARRAY"], ["glEnableClientState", "GL_FOG_COORD_ARRAY"]],
        [["glDisableClientState", "GL_FOG_COORDINATE_ARRAY"]],
        # from a buffer object (GL 1.5): the array's binding is the buffer's
        [["glBindBuffer", "GL_ARRAY_BUFFER", 1], ["glSecondaryColorPointer", 3, "GL_FLOAT", 16, {"vp": 4}],
         ["glFogCoordPointer", "GL_FLOAT", 0, {"vp": 8}], ["glBindBuffer", "GL_ARRAY_BUFFER", 0],
         ["=glGetIntegerv", "GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING"],
         ["=glGetIntegerv", "GL_FOG_COORD_ARRAY_BUFFER_BINDING"]]]),
    ("pointer_errors", POINTERS, [
        [["glSecondaryColorPointer", 2, "GL_FLOAT", 0, FLOATS]], [["glSecondaryColorPointer", 5, "GL_FLOAT", 0, FLOATS]],
        [["glSecondaryColorPointer", 3, "GL_RGB", 0, FLOATS]], [["glFogCoordPointer", "GL_INT", 0, FLOATS]],
        [["glFogCoordPointer", "GL_SHORT", 0, FLOATS]], [["glFogCoordPointer", "GL_UNSIGNED_BYTE", 0, FLOATS]]]),
    ("push_pop", [SEC, FOGC, SRC, ["glEnable", "GL_COLOR_SUM"]], [
        [["glPushAttrib", "GL_CURRENT_BIT"], ["glSecondaryColor3f", 0, 0, 0], ["glFogCoordf", 1.0],
         ["glFogi", "GL_FOG_COORD_SRC", "GL_FRAGMENT_DEPTH"], ["glDisable", "GL_COLOR_SUM"]],
        [["glPopAttrib"]],
        [["glPushAttrib", "GL_FOG_BIT"], ["glFogi", "GL_FOG_COORD_SRC", "GL_FRAGMENT_DEPTH"], ["glFogCoordf", 9.0]],
        [["glPopAttrib"]],
        [["glPushAttrib", "GL_ENABLE_BIT"], ["glEnable", "GL_COLOR_SUM"], ["glSecondaryColor3f", 1, 1, 1]],
        [["glPopAttrib"]],
        [["glPushAttrib", "GL_ENABLE_BIT"], ["glDisable", "GL_COLOR_SUM"]],
        [["glPopAttrib"]],
        [["glPushClientAttrib", "GL_CLIENT_VERTEX_ARRAY_BIT"]] + POINTERS
        + [["glEnableClientState", "GL_SECONDARY_COLOR_ARRAY"]],
        [["glPopClientAttrib"]]]),
    ("display_list", [], [
        # GL_COMPILE: nothing changes until the list is called
        [["glNewList", 1, "GL_COMPILE"], SEC, FOGC, SRC, ["glEnable", "GL_COLOR_SUM"], ["glEndList"]],
        [["glCallList", 1]],
        [["glSecondaryColor3f", 0, 0, 0], ["glFogCoordf", 0.0]],
        # values given inside glBegin/glEnd become current when the list is called
        [["glNewList", 2, "GL_COMPILE"], ["glBegin", "GL_POINTS"], ["glSecondaryColor3ub", 10, 20, 30],
         ["glFogCoordf", 6.0], ["glVertex2f", 0, 0], ["glEnd"], ["glEndList"]],
        [["glCallList", 2]],
        [["glSecondaryColor3f", 1, 1, 1], ["glFogCoordf", 1.0]],
        [["glNewList", 3, "GL_COMPILE_AND_EXECUTE"], ["glSecondaryColor3s", 7, 8, 9], ["glFogCoordd", 2.0],
         ["glEndList"]],
        [["glSecondaryColor3f", 0, 0, 0], ["glCallList", 3]],
        # a bad source in a list is an error at glCallList
        [["glNewList", 4, "GL_COMPILE"], ["glFogi", "GL_FOG_COORD_SRC", "GL_LINEAR"], ["glEndList"]],
        [["glCallList", 4]]]),
]


@pytest.fixture(scope="module")
def both():
    programs = [_program(setup, groups, QUERIES) for _, setup, groups in CASES]
    return run_on_mesa(programs), run_on_ours(programs)


@pytest.mark.parametrize("name", [c[0] for c in CASES])
def test_errors_and_state_match_mesa(both, name):
    """Error codes per call group and every query after each group are Mesa's."""
    k = [c[0] for c in CASES].index(name)
    assert_same_results(both[0][k], both[1][k], name, bool_is_int=True)


def test_cases_make_errors(both):
    seen = {e for rec in both[0] for e in _errors(rec)}
    assert {GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_NO_ERROR} <= seen


def test_gl_error_names_the_function():
    from pyfixedgl import Context, GL
    Context(4, 4).make_current()
    for call, args in ((GL.glSecondaryColorPointer, (2, GL.GL_FLOAT, 0, [0.0] * 8)),
                       (GL.glFogCoordPointer, (GL.GL_INT, 0, [0] * 4)),
                       (GL.glFogi, (GL.GL_FOG_COORD_SRC, GL.GL_LINEAR))):
        with pytest.raises(GL.GLError) as info:
            call(*args)
        assert call.__name__ in str(info.value)
        assert GL.glGetError() == GL.GL_NO_ERROR


def test_unused_features_keep_the_vertex_kernels():
    """Without GL_COLOR_SUM (lighting off) or GL_FOG_COORD the vertex kernel gets the
    primary colours as they are, under the key it had before; with them, a key of its own."""
    from pyfixedgl import Context, GL
    from pyfixedgl.api import fog as fogmod
    from pyfixedgl.pipeline import draw
    from pyfixedgl.pipeline.vertex import KEY_FOG, KEY_SEPARATE_SPECULAR
    c = Context(4, 4)
    col = np.ones((3, 4), np.float32)
    key = c.vertex_setup(c.material[None], False, c.vertex_setup_base(False))[0] + (0,)   # (+ the mode)
    assert not key[KEY_SEPARATE_SPECULAR] and key[KEY_FOG] == 0
    assert draw.vertex_colors(c, key, col, None, None) is col
    GL.glEnable(GL.GL_FOG)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_COLOR_SUM)          # (lit, single colour: adds zero, no variant)
    key = c.vertex_setup(c.material[None], False, c.vertex_setup_base(False))[0] + (0,)   # (+ the mode)
    assert not key[KEY_SEPARATE_SPECULAR] and key[KEY_FOG] == fogmod.FOG_EYE_PLANE_ABS
    assert draw.vertex_colors(c, key, col, None, None) is col and not c.raster_state().separate_specular
    GL.glDisable(GL.GL_LIGHTING)
    GL.glFogi(GL.GL_FOG_COORD_SRC, GL.GL_FOG_COORD)
    GL.glSecondaryColor3f(0.5, 2.0, -1.0)
    GL.glFogCoordf(-3.0)
    key = c.vertex_setup(c.material[None], False, c.vertex_setup_base(False))[0] + (0,)   # (+ the mode)
    assert key[KEY_SEPARATE_SPECULAR] and key[KEY_FOG] == fogmod.FOG_FROM_COORD
    wide = draw.vertex_colors(c, key, col, None, None)
    assert wide.shape == (3, 8) and wide[0].tolist() == [1, 1, 1, 1, 0.5, 2.0, -1.0, -3.0]
    fogc = np.array([1.0, 2.0, 3.0], np.float32)
    assert draw.vertex_colors(c, key, col, None, fogc)[:, 7].tolist() == [1.0, 2.0, 3.0]


def test_batch_keeps_each_vertex_value():
    """Inside glBegin/glEnd the values are runs; a batch given one value for all its
    vertices draws with the current one (no per-vertex array)."""
    from pyfixedgl import Context, GL
    from pyfixedgl.api.begin_end import Primitive
    c = Context(4, 4)
    GL.glSecondaryColor3f(0.1, 0.2, 0.3)
    GL.glBegin(GL.GL_LINES)
    GL.glVertex2f(0, 0)
    GL.glSecondaryColor3f(0.4, 0.5, 0.6)
    GL.glFogCoordf(2.0)
    GL.glVertex2f(1, 0)
    prim = Primitive.from_batch(c.batch)
    GL.glEnd()
    assert prim.sec[:, :3].tolist() == np.float32([[0.1, 0.2, 0.3], [0.4, 0.5, 0.6]]).tolist()
    assert prim.fogc.tolist() == [0.0, 2.0]
    GL.glFlush()      # (else the next glBegin adds to the buffered batch: begin_end._open_part)
    GL.glBegin(GL.GL_POINTS)
    GL.glVertex2f(0, 0)
    prim = Primitive.from_batch(c.batch)
    GL.glEnd()
    assert prim.sec is None and prim.fogc is None


def test_ext_names_through_the_shim():
    """OpenGL.GL.EXT.secondary_color / fog_coord, which PyOpenGL has: their EXT functions
    and enums are the core ones (OpenGL.GL's star import has no EXT names)."""
    from pyfixedgl import Context, GL
    from pyfixedgl.compat import opengl_shim
    opengl_shim.install()
    try:
        from OpenGL.GL.EXT.fog_coord import GL_FOG_COORDINATE_EXT, GL_FOG_COORDINATE_SOURCE_EXT, glFogCoordfEXT
        from OpenGL.GL.EXT.secondary_color import GL_COLOR_SUM_EXT, GL_CURRENT_SECONDARY_COLOR_EXT, \
            glSecondaryColor3ubEXT
    finally:
        opengl_shim.uninstall()
    assert not hasattr(GL, "glSecondaryColor3fEXT")
    Context(4, 4).make_current()
    glSecondaryColor3ubEXT(255, 0, 51)
    glFogCoordfEXT(2.5)
    GL.glFogi(GL_FOG_COORDINATE_SOURCE_EXT, GL_FOG_COORDINATE_EXT)
    GL.glEnable(GL_COLOR_SUM_EXT)
    assert list(GL.glGetFloatv(GL_CURRENT_SECONDARY_COLOR_EXT)) == [1.0, 0.0, 0.2, 1.0]
    assert GL.glGetFloatv(GL.GL_CURRENT_FOG_COORD) == 2.5
    assert GL.glGetIntegerv(GL.GL_FOG_COORD_SRC) == GL.GL_FOG_COORD and GL.glIsEnabled(GL.GL_COLOR_SUM)
