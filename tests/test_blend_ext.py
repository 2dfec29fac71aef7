"""GL 1.4 / ARB_imaging blending -- glBlendColor, glBlendEquation, glBlendFuncSeparate,
glBlendEquationSeparate (GL 2.0) and the constant-colour factors -- and GL 1.4 point
parameters (glPointParameter*): state, queries, errors, glPushAttrib/glPopAttrib and display
lists, checked against real Mesa with the call programs of test_gl_errors.py (one Mesa
subprocess for this file); the OpenGL.GL.EXT.blend_* names through the OpenGL shim; and the
conformance scenes of conformance/scenes/blend_ext.py and point_params.py held to exact
equality with llvmpipe."""
import pytest

from conformance.scenes import all_scenes
from test_conformance import assert_scene_is_exact
from test_gl_errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_NO_ERROR, \
    assert_same_results, run_on_mesa, run_on_ours
from test_texture import _errors, _program

QUERIES = ([["=glGetIntegerv", p] for p in ("GL_BLEND_SRC", "GL_BLEND_DST", "GL_BLEND_SRC_RGB", "GL_BLEND_DST_RGB",
                                            "GL_BLEND_SRC_ALPHA", "GL_BLEND_DST_ALPHA", "GL_BLEND_EQUATION",
                                            "GL_BLEND_EQUATION_RGB", "GL_BLEND_EQUATION_ALPHA")]
           + [["=glGetFloatv", "GL_BLEND_COLOR"], ["=glGetIntegerv", "GL_BLEND_COLOR"],
              ["=glGetBooleanv", "GL_BLEND_COLOR"], ["=glGetDoublev", "GL_BLEND_COLOR"]])

SEP = ["glBlendFuncSeparate", "GL_SRC_ALPHA", "GL_ONE_MINUS_CONSTANT_COLOR", "GL_CONSTANT_ALPHA", "GL_DST_COLOR"]
EQS = ["glBlendEquationSeparate", "GL_FUNC_REVERSE_SUBTRACT", "GL_MIN"]
COLOR = ["glBlendColor", 0.25, 0.5, 0.125, 0.75]

CASES = [
    ("defaults", [], []),
    ("blend_color", [], [[COLOR], [["glBlendColor", 2.0, -1.0, 0.5, 1.5]], [["glBlendColor", 0.3, 0.7, 1e-9, 1.0]]]),
    ("equations", [], [[["glBlendEquation", "GL_FUNC_SUBTRACT"]], [["glBlendEquation", "GL_FUNC_REVERSE_SUBTRACT"]],
                       [["glBlendEquation", "GL_MIN"]], [["glBlendEquation", "GL_MAX"]], [EQS],
                       [["glBlendEquation", "GL_FUNC_ADD"]]]),
    ("equation_bad", [EQS], [[["glBlendEquation", "GL_ZERO"]], [["glBlendEquation", "GL_LOGIC_OP"]],
                             [["glBlendEquation", "GL_SRC_ALPHA"]],
                             [["glBlendEquationSeparate", "GL_FUNC_ADD", 0x1234]],
                             [["glBlendEquationSeparate", "GL_BLEND", "GL_MAX"]]]),
    ("func_separate", [], [[SEP], [["glBlendFunc", "GL_CONSTANT_COLOR", "GL_ONE_MINUS_CONSTANT_ALPHA"]],
                           [["glBlendFuncSeparate", "GL_SRC_ALPHA_SATURATE", "GL_SRC_ALPHA_SATURATE",
                             "GL_ONE_MINUS_DST_ALPHA", "GL_SRC_COLOR"]]]),
    ("func_bad", [SEP], [[["glBlendFuncSeparate", "GL_ONE", "GL_ONE", "GL_ONE", 0x1234]],
                         [["glBlendFuncSeparate", 0x8005, "GL_ONE", "GL_ONE", "GL_ONE"]],
                         [["glBlendFuncSeparate", "GL_ONE", "GL_ONE", "GL_BLEND", "GL_ONE"]],
                         [["glBlendFunc", "GL_CONSTANT_COLOR", "GL_FUNC_ADD"]]]),
    ("inside_begin_end", [SEP], [[["glBegin", "GL_POINTS"], COLOR, ["glEnd"]],
                                 [["glBegin", "GL_POINTS"], EQS, ["glEnd"]],
                                 [["glBegin", "GL_POINTS"], ["glBlendEquation", "GL_MAX"], ["glEnd"]],
                                 [["glBegin", "GL_POINTS"], ["glBlendFuncSeparate", "GL_ONE", "GL_ONE", "GL_ONE",
                                                             "GL_ONE"], ["glEnd"]]]),
    ("push_pop_color_bit", [SEP, EQS, COLOR],
     [[["glPushAttrib", "GL_COLOR_BUFFER_BIT"], ["glBlendFunc", "GL_ONE", "GL_ZERO"],
       ["glBlendEquation", "GL_FUNC_ADD"], ["glBlendColor", 1, 1, 1, 1]],
      [["glPopAttrib"]],
      [["glPushAttrib", "GL_ENABLE_BIT"], ["glBlendFunc", "GL_ONE", "GL_ONE"], ["glBlendColor", 0, 1, 0, 1]],
      [["glPopAttrib"]]]),      # (GL_ENABLE_BIT keeps none of it)
    ("display_list", [],
     [[["glNewList", 1, "GL_COMPILE"], SEP, EQS, COLOR, ["glEndList"]],
      [["glCallList", 1]],
      [["glBlendFunc", "GL_ONE", "GL_ZERO"], ["glBlendEquation", "GL_FUNC_ADD"], ["glBlendColor", 0, 0, 0, 0]],
      [["glNewList", 2, "GL_COMPILE_AND_EXECUTE"], ["glBlendEquation", "GL_MAX"],
       ["glBlendFunc", "GL_ZERO", "GL_CONSTANT_COLOR"], ["glEndList"]],
      [["glBlendEquation", "GL_FUNC_ADD"], ["glCallList", 2]],
      # a bad enum in a list is recorded at glCallList (GL 1.5 5.4: errors at execution)
      [["glNewList", 3, "GL_COMPILE"], ["glBlendEquation", "GL_ZERO"], ["glEndList"]],
      [["glCallList", 3]]]),
]


# GL 1.4 point parameters (glPointParameter*), their queries and GL_POINT_BIT
POINT_QUERIES = ([["=glGetFloatv", p] for p in ("GL_POINT_SIZE_MIN", "GL_POINT_SIZE_MAX", "GL_POINT_FADE_THRESHOLD_SIZE",
                                                "GL_POINT_DISTANCE_ATTENUATION", "GL_POINT_SIZE")]
                 + [["=glGetIntegerv", "GL_POINT_DISTANCE_ATTENUATION"], ["=glGetIntegerv", "GL_POINT_SIZE_MAX"],
                    ["=glGetIntegerv", "GL_POINT_SPRITE_COORD_ORIGIN"], ["=glGetBooleanv", "GL_POINT_SIZE_MIN"]])
ATT = ["glPointParameterfv", "GL_POINT_DISTANCE_ATTENUATION", [0.5, 0.25, 0.125]]
LIMITS = [["glPointParameterf", "GL_POINT_SIZE_MIN", 2.5], ["glPointParameterf", "GL_POINT_SIZE_MAX", 40.0],
          ["glPointParameterf", "GL_POINT_FADE_THRESHOLD_SIZE", 3.25]]
POINT_CASES = [
    ("point_defaults", [], []),
    ("point_set", [], [[ATT], LIMITS, [["glPointParameteri", "GL_POINT_SIZE_MAX", 7]],
                       [["glPointParameteriv", "GL_POINT_DISTANCE_ATTENUATION", [1, 2, 3]]],
                       [["glPointParameterf", "GL_POINT_DISTANCE_ATTENUATION", 2.0]],   # (2, 0, 0)
                       [["glPointParameteri", "GL_POINT_SPRITE_COORD_ORIGIN", "GL_LOWER_LEFT"]],
                       [["glPointParameterfv", "GL_POINT_DISTANCE_ATTENUATION", [-1.0, 0.0, -3.0]]],
                       [["glPointParameterf", "GL_POINT_SIZE_MAX", 1000.0]], [["glPointParameterf", "GL_POINT_SIZE_MIN", 0.0]]]),
    ("point_bad", [ATT] + LIMITS,
     [[["glPointParameterf", "GL_POINT_SIZE_MIN", -1.0]], [["glPointParameterf", "GL_POINT_SIZE_MAX", -0.5]],
      [["glPointParameterf", "GL_POINT_FADE_THRESHOLD_SIZE", -2.0]], [["glPointParameterf", 0x1234, 1.0]],
      [["glPointParameteri", "GL_POINT_SIZE", 3]],
      [["glPointParameteri", "GL_POINT_SPRITE_COORD_ORIGIN", "GL_FRONT"]],
      [["glBegin", "GL_POINTS"], ATT, ["glEnd"]],
      [["glBegin", "GL_POINTS"], ["glPointParameteri", "GL_POINT_SIZE_MAX", 3], ["glEnd"]]]),
    ("point_push_pop", [ATT] + LIMITS,
     [[["glPushAttrib", "GL_POINT_BIT"], ["glPointParameterfv", "GL_POINT_DISTANCE_ATTENUATION", [1, 0, 0]],
       ["glPointParameterf", "GL_POINT_SIZE_MIN", 9.0], ["glPointParameterf", "GL_POINT_FADE_THRESHOLD_SIZE", 0.0],
       ["glPointParameteri", "GL_POINT_SPRITE_COORD_ORIGIN", "GL_LOWER_LEFT"], ["glPointSize", 6]],
      [["glPopAttrib"]],
      [["glPushAttrib", "GL_ENABLE_BIT"], ["glPointParameterf", "GL_POINT_SIZE_MAX", 11.0]],
      [["glPopAttrib"]]]),
    ("point_display_list", [],
     [[["glNewList", 1, "GL_COMPILE"], ATT] + LIMITS + [["glEndList"]],
      [["glCallList", 1]],
      [["glNewList", 2, "GL_COMPILE"], ["glPointParameterf", "GL_POINT_SIZE_MIN", -4.0], ["glEndList"]],
      [["glCallList", 2]],
      [["glNewList", 3, "GL_COMPILE_AND_EXECUTE"], ["glPointParameteriv", "GL_POINT_DISTANCE_ATTENUATION", [3, 0, 1]],
       ["glEndList"]]]),
]
ALL_CASES = [(c, QUERIES) for c in CASES] + [(c, POINT_QUERIES) for c in POINT_CASES]


@pytest.fixture(scope="module")
def both():
    """Every case of this file in one Mesa subprocess, each with its own queries."""
    programs = [_program(setup, groups, queries) for (_, setup, groups), queries in ALL_CASES]
    return run_on_mesa(programs), run_on_ours(programs)


@pytest.mark.parametrize("name", [c[0] for c, _ in ALL_CASES])
def test_errors_and_state_match_mesa(both, name):
    """Error codes per call group and every query after each group are Mesa's (a failed
    call leaves the state as it was)."""
    k = [c[0] for c, _ in ALL_CASES].index(name)
    assert_same_results(both[0][k], both[1][k], name, bool_is_int=True)


def test_cases_make_errors(both):
    seen = {e for rec in both[0] for e in _errors(rec)}
    assert {GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_NO_ERROR} <= seen


def test_gl_error_names_the_function():
    """With ERROR_CHECKING on, a GLError names the command that failed."""
    from pyfixedgl import Context, GL
    Context(4, 4).make_current()
    for call, args in ((GL.glBlendEquation, (GL.GL_ZERO,)), (GL.glBlendEquationSeparate, (GL.GL_MIN, 7)),
                       (GL.glBlendFuncSeparate, (GL.GL_ONE, GL.GL_ONE, GL.GL_ONE, 0x1234))):
        with pytest.raises(GL.GLError) as info:
            call(*args)
        assert call.__name__ in str(info.value)
        assert GL.glGetError() == GL.GL_NO_ERROR       # (the raise took the error)


def test_ext_names_through_the_shim():
    """The OpenGL.GL.EXT.blend_* modules PyOpenGL has: their EXT functions and enums are
    the core ones."""
    from pyfixedgl import Context, GL
    from pyfixedgl.compat import opengl_shim
    opengl_shim.install()
    try:
        from OpenGL.GL.EXT.blend_color import GL_CONSTANT_COLOR_EXT, glBlendColorEXT
        from OpenGL.GL.EXT.blend_equation_separate import GL_BLEND_EQUATION_ALPHA_EXT, glBlendEquationSeparateEXT
        from OpenGL.GL.EXT.blend_func_separate import GL_BLEND_SRC_ALPHA_EXT, glBlendFuncSeparateEXT
        from OpenGL.GL.EXT.blend_minmax import GL_MAX_EXT, glBlendEquationEXT
        from OpenGL.GL.EXT.blend_subtract import GL_FUNC_SUBTRACT_EXT
    finally:
        opengl_shim.uninstall()
    Context(4, 4).make_current()
    glBlendColorEXT(0.5, 0.25, 1.0, 0.0)
    glBlendEquationEXT(GL_MAX_EXT)
    glBlendEquationSeparateEXT(GL_FUNC_SUBTRACT_EXT, GL_MAX_EXT)
    glBlendFuncSeparateEXT(GL_CONSTANT_COLOR_EXT, GL.GL_ONE, GL.GL_ZERO, GL_CONSTANT_COLOR_EXT)
    assert list(GL.glGetFloatv(GL.GL_BLEND_COLOR)) == [0.5, 0.25, 1.0, 0.0]
    assert GL.glGetIntegerv(GL_BLEND_EQUATION_ALPHA_EXT) == GL.GL_MAX
    assert GL.glGetIntegerv(GL.GL_BLEND_EQUATION) == GL.GL_FUNC_SUBTRACT
    assert GL.glGetIntegerv(GL_BLEND_SRC_ALPHA_EXT) == GL.GL_ZERO


# --------------------------------------------------------------------------- the scenes
SCENES = sorted(n for n, s in all_scenes().items() if s.family in ("blend_ext", "point_params"))


def test_default_blend_compiles_nothing_new():
    """glBlendFunc pairs lecture code uses keep their compiled kernels; every GL 1.4
    blend state shares the one run-time kernel (the key's blend field is (-1, -1))."""
    from pyfixedgl.pipeline import raster
    from pyfixedgl.pipeline.raster_state import RasterState
    plain = RasterState(blend=True, blend_src=0x0302, blend_dst=0x0303, blend_src_alpha=0x0302, blend_dst_alpha=0x0303)
    assert raster.shade_key(plain)[4] == (0x0302, 0x0303)
    assert raster.shade_key(RasterState())[4] is False
    for rs in (RasterState(blend=True, blend_src=0x0302, blend_dst=0x0303),          # separate alpha
               RasterState(blend=True, blend_equation_rgb=0x8007),
               RasterState(blend=True, blend_src=0x8001, blend_dst=0x8002, blend_src_alpha=0x8001,
                           blend_dst_alpha=0x8002)):
        assert raster.shade_key(rs)[4] == (-1, -1)


@pytest.mark.parametrize("name", SCENES)
def test_scene_is_exact(name):
    assert_scene_is_exact(name)
