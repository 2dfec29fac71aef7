"""Edge flags and the GL 1.2/1.4 array draw calls, against real Mesa: glEdgeFlag /
glEdgeFlagv and GL_EDGE_FLAG, glPushAttrib(GL_CURRENT_BIT), display lists, the edge flag
array (glEdgeFlagPointer, its enable, stride, buffer binding and glPushClientAttrib),
glGetPointerv, the errors of glDrawRangeElements / glMultiDrawArrays /
glMultiDrawElements, and feedback and selection in GL_LINE / GL_POINT polygon modes
(call programs of test_gl_errors.py, one Mesa subprocess); and the scenes of
conformance/scenes/edge_flags.py held to exact equality with llvmpipe."""
import pytest

from conformance.scenes import all_scenes
from test_conformance import assert_scene_is_exact
from test_gl_errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, assert_same_results, \
    run_on_mesa, run_on_ours
from test_texture import _errors

QUERIES = [["=glGetBooleanv", "GL_EDGE_FLAG"], ["=glGetIntegerv", "GL_EDGE_FLAG"], ["=glGetFloatv", "GL_EDGE_FLAG"],
           ["=glGetIntegerv", "GL_EDGE_FLAG_ARRAY"], ["=glIsEnabled", "GL_EDGE_FLAG_ARRAY"],
           ["=glGetIntegerv", "GL_EDGE_FLAG_ARRAY_STRIDE"], ["=glGetIntegerv", "GL_EDGE_FLAG_ARRAY_BUFFER_BINDING"]]
FLAGS = {"np": [1, 0, 1, 1], "dtype": "uint8"}
VERTS = {"np": [0.5, 0.5, 6.5, 0.5, 6.5, 6.5, 0.5, 6.5], "dtype": "float32"}
IDX = {"np": [0, 1, 2, 0, 2, 3], "dtype": "uint32"}


def _tri(mode="GL_TRIANGLES", flags=(None, None, None)):
    ops = [["glBegin", mode]]
    for f, (x, y) in zip(flags, ((-0.5, -0.5), (0.5, -0.5), (0.0, 0.5))):
        if f is not None:
            ops.append(["glEdgeFlag", f])
        ops.append(["glVertex2f", x, y])
    return ops + [["glEnd"]]


ARRAYS = [["glEnableClientState", "GL_VERTEX_ARRAY"], ["glVertexPointer", 2, "GL_FLOAT", 0, VERTS],
          ["glMatrixMode", "GL_PROJECTION"], ["glOrtho", 0, 8, 0, 8, -1, 1], ["glMatrixMode", "GL_MODELVIEW"]]

CASES = [
    ("defaults", [], []),
    ("set_forms", [], [[["glEdgeFlag", "GL_FALSE"]], [["glEdgeFlag", 1]], [["glEdgeFlagv", [0]]],
                       [["glEdgeFlagv", {"np": [1], "dtype": "uint8"}]], [["glEdgeFlag", 2]]]),
    # inside Begin/End: per vertex, and the last one given stays current
    ("inside_begin_end", [], [_tri(flags=(None, 0, None)), _tri(flags=(1, None, 0)), _tri()]),
    ("push_pop_current_bit", [["glEdgeFlag", 0]],
     [[["glPushAttrib", "GL_CURRENT_BIT"], ["glEdgeFlag", 1]], [["glPopAttrib"]],
      [["glPushAttrib", "GL_LINE_BIT"], ["glEdgeFlag", 1]], [["glPopAttrib"]]]),
    ("display_list_compile", [],
     [[["glNewList", 1, "GL_COMPILE"], ["glEdgeFlag", 0]] + _tri(flags=(None, 1, 0)) + [["glEndList"]],
      [["glCallList", 1]],
      [["glEdgeFlag", 1], ["glNewList", 2, "GL_COMPILE"]] + _tri(flags=(0, None, None)) + [["glEndList"]],
      [["glCallList", 2]],
      [["glEdgeFlag", 1], ["glNewList", 3, "GL_COMPILE_AND_EXECUTE"], ["glEdgeFlag", 0], ["glEndList"]],
      [["glEdgeFlag", 1], ["glNewList", 4, "GL_COMPILE"], ["glEdgeFlag", 0], ["glEndList"], ["glCallList", 4]]]),
    ("edge_array_state", [],
     [[["glEdgeFlagPointer", 0, FLAGS]], [["glEnableClientState", "GL_EDGE_FLAG_ARRAY"]],
      [["glEdgeFlagPointer", 3, FLAGS]],
      [["glEdgeFlagPointerb", FLAGS]], [["glDisableClientState", "GL_EDGE_FLAG_ARRAY"]]]),
    ("edge_array_buffer", [["=glGenBuffers", 1], ["glBindBuffer", "GL_ARRAY_BUFFER", 1],
                           ["glBufferData", "GL_ARRAY_BUFFER", 16, None, "GL_STATIC_DRAW"]],
     [[["glEdgeFlagPointer", 2, {"vp": 4}]], [["=glGetPointerv", "GL_EDGE_FLAG_ARRAY_POINTER"]],
      [["glBindBuffer", "GL_ARRAY_BUFFER", 0], ["glEdgeFlagPointer", 0, FLAGS]]]),
    ("push_pop_client", [["glEdgeFlagPointer", 2, FLAGS], ["glEnableClientState", "GL_EDGE_FLAG_ARRAY"]],
     [[["glPushClientAttrib", "GL_CLIENT_VERTEX_ARRAY_BIT"], ["glEdgeFlagPointer", 0, FLAGS],
       ["glDisableClientState", "GL_EDGE_FLAG_ARRAY"]], [["glPopClientAttrib"]]]),
    ("get_pointer", [],
     [[["=glGetPointerv", "GL_EDGE_FLAG_ARRAY_POINTER"], ["=glGetPointerv", "GL_VERTEX_ARRAY_POINTER"],
       ["=glGetPointerv", "GL_FEEDBACK_BUFFER_POINTER"], ["=glGetPointerv", "GL_SELECTION_BUFFER_POINTER"]],
      [["=glGetPointerv", "GL_VERTEX_ARRAY"]],
      [["glBegin", "GL_POINTS"], ["=glGetPointerv", "GL_COLOR_ARRAY_POINTER"], ["glEnd"]]]),
    ("draw_range_elements_errors", ARRAYS,
     [[["glDrawRangeElements", "GL_TRIANGLES", 3, 1, 3, "GL_UNSIGNED_INT", IDX]],
      [["glDrawRangeElements", "GL_TRIANGLES", 0, 3, -1, "GL_UNSIGNED_INT", IDX]],
      [["glDrawRangeElements", "GL_TRIANGLES", 0, 3, 3, "GL_FLOAT", {"np": [0, 1, 2]}]],
      [["glDrawRangeElements", 0x20, 0, 3, 3, "GL_UNSIGNED_INT", IDX]],
      [["glDrawRangeElements", "GL_TRIANGLES", 0, 1, 6, "GL_UNSIGNED_INT", IDX]],     # out of range: drawn
      [["glDrawRangeElements", 0x20, 3, 1, -1, "GL_FLOAT", IDX]],
      [["glBegin", "GL_POINTS"], ["glDrawRangeElements", "GL_TRIANGLES", 0, 3, 3, "GL_UNSIGNED_INT", IDX],
       ["glEnd"]]]),
    ("multi_draw_arrays_errors", ARRAYS,
     [[["glMultiDrawArrays", "GL_TRIANGLES", [0, 1], [3, -1], 2]],
      [["glMultiDrawArrays", "GL_TRIANGLES", [0], [3], -1]],
      [["glMultiDrawArrays", 0x20, [0], [3], 1]],
      [["glMultiDrawArrays", "GL_TRIANGLES", [0, 1], [3, 3], 0]],
      [["glMultiDrawArrays", "GL_TRIANGLE_FAN", {"np": [0], "dtype": "int32"}, {"np": [4], "dtype": "int32"}, 1]],
      [["glBegin", "GL_POINTS"], ["glMultiDrawArrays", "GL_TRIANGLES", [0], [3], 1], ["glEnd"]]]),
    ("multi_draw_elements_errors", ARRAYS,
     [[["glMultiDrawElements", "GL_TRIANGLES", [3], "GL_UNSIGNED_INT", {"ct": "GLuint", "v": [0]}, -1]],
      [["glMultiDrawElements", "GL_TRIANGLES", [-3], "GL_UNSIGNED_INT", {"ct": "GLuint", "v": [0]}, 1]],
      [["glMultiDrawElements", "GL_TRIANGLES", [3], "GL_FLOAT", {"ct": "GLuint", "v": [0]}, 1]],
      [["glMultiDrawElements", 0x20, [3], "GL_UNSIGNED_INT", {"ct": "GLuint", "v": [0]}, 1]]]),
]


def _program(setup, groups):
    ops = list(setup) + [["?err"]] + QUERIES
    for g in groups:
        ops += g + [["?err"]] + QUERIES
    # (libosmesa6 22.3.6 crashes when a context is destroyed with vertices that carry edge
    # flags still buffered: glFinish draws them first)
    return {"size": [8, 8], "ops": ops + [["glFinish"]]}


def _feedback(mode, front, back, draw):
    """Feedback (or selection) of ``draw`` in polygon modes ``front``/``back``."""
    buf = ["=glFeedbackBuffer", 400, "GL_3D_COLOR"] if mode == "GL_FEEDBACK" else ["=glSelectBuffer", 64]
    ops = [buf, ["glRenderMode", mode], ["glInitNames"], ["glPushName", 7],
           ["glPolygonMode", "GL_FRONT", front], ["glPolygonMode", "GL_BACK", back]] + draw
    return {"size": [8, 8], "ops": ops + [["~glRenderMode", "GL_RENDER"], ["?err"], ["glFinish"]]}


_QUAD = [["glBegin", "GL_QUADS"], ["glColor3f", 1, 0, 0], ["glEdgeFlag", 0], ["glVertex2f", -0.5, -0.5],
         ["glEdgeFlag", 1], ["glVertex2f", 0.5, -0.5], ["glColor3f", 0, 1, 0], ["glVertex2f", 0.5, 0.5],
         ["glEdgeFlag", 0], ["glVertex2f", -0.5, 0.5], ["glEnd"]]
_NEAR = [["glMatrixMode", "GL_PROJECTION"], ["glFrustum", -1, 1, -1, 1, 1, 10], ["glMatrixMode", "GL_MODELVIEW"],
         ["glBegin", "GL_POLYGON"], ["glVertex3f", -0.5, -0.5, -0.5], ["glEdgeFlag", 0],
         ["glVertex3f", 0.5, -0.5, -3], ["glEdgeFlag", 1], ["glVertex3f", 0.5, 0.5, -3],
         ["glVertex3f", -0.5, 0.5, -0.5], ["glEnd"]]
_USER = [["glClipPlane", "GL_CLIP_PLANE0", [1, 0, 0, 0.2]], ["glEnable", "GL_CLIP_PLANE0"]] + _QUAD
FEEDBACK = {
    "line_quad": _feedback("GL_FEEDBACK", "GL_LINE", "GL_LINE", _QUAD),
    "point_quad": _feedback("GL_FEEDBACK", "GL_POINT", "GL_POINT", _QUAD),
    "line_current_false": _feedback("GL_FEEDBACK", "GL_LINE", "GL_LINE", [["glEdgeFlag", 0]] + _tri()),
    "fill_front_line_back_false": _feedback("GL_FEEDBACK", "GL_FILL", "GL_LINE", [["glEdgeFlag", 0]] + _tri()),
    "line_near_clipped": _feedback("GL_FEEDBACK", "GL_LINE", "GL_LINE", _NEAR),
    "line_user_clipped": _feedback("GL_FEEDBACK", "GL_LINE", "GL_LINE", _USER),
    "select_line_current_false": _feedback("GL_SELECT", "GL_LINE", "GL_LINE", [["glEdgeFlag", 0]] + _tri()),
    "select_line_flags": _feedback("GL_SELECT", "GL_LINE", "GL_LINE", _tri(flags=(0, 0, 1))),
    "line_all_flags_set": _feedback("GL_FEEDBACK", "GL_LINE", "GL_LINE", _tri(flags=(1, 1, 1))),
    "point_all_flags_set": _feedback("GL_FEEDBACK", "GL_POINT", "GL_POINT", _tri(flags=(1, 1, 1))),
    "fill_front_line_back_flags": _feedback("GL_FEEDBACK", "GL_FILL", "GL_LINE", _tri(flags=(1, 1, 1)) + [
        ["glBegin", "GL_TRIANGLES"], ["glEdgeFlag", 1], ["glVertex2f", 0, 0.5], ["glVertex2f", 0.5, -0.5],
        ["glVertex2f", -0.5, -0.5], ["glEnd"]]),
    # consecutive batches merged into one draw, none with flags of its own: all outlined
    "line_merged_batches": _feedback("GL_FEEDBACK", "GL_LINE", "GL_POINT", _tri() + _tri("GL_POLYGON")),
    "line_array_flags": _feedback("GL_FEEDBACK", "GL_LINE", "GL_LINE", [
        ["glEnableClientState", "GL_VERTEX_ARRAY"], ["glVertexPointer", 2, "GL_FLOAT", 0,
                                                     {"np": [-0.5, -0.5, 0.5, -0.5, 0.5, 0.5, -0.5, 0.5]}],
        ["glEnableClientState", "GL_EDGE_FLAG_ARRAY"], ["glEdgeFlagPointer", 0, FLAGS],
        ["glDrawArrays", "GL_POLYGON", 0, 4], ["glDrawElements", "GL_TRIANGLES", 6, "GL_UNSIGNED_INT", IDX]]),
}


# A negative stride is GL_INVALID_VALUE; libosmesa6 then reads that stride back from
# GL_EDGE_FLAG_ARRAY_STRIDE all the same (as for glVertexPointer / glColorPointer), where
# pyfixedgl leaves the array as it was: only the error is compared.
FEEDBACK["negative_stride"] = {"size": [8, 8], "ops": [["glEdgeFlagPointer", -1, FLAGS], ["?err"],
                                                        ["glEdgeFlagPointer", -4, {"vp": 0}], ["?err"]]}


@pytest.fixture(scope="module")
def both():
    programs = [_program(setup, groups) for _, setup, groups in CASES] + list(FEEDBACK.values())
    return run_on_mesa(programs), run_on_ours(programs)


def _masked_pointers(records):
    """glGetPointerv's addresses differ between processes: keep their type and whether
    they are 0 (unset, or inside Begin/End) or not."""
    out = []
    for r in records:
        if r.get("type") == "uint64" and r.get("value"):
            r = dict(r, value=[r["value"][0] != 0])
        out.append(r)
    return out


@pytest.mark.parametrize("name", [c[0] for c in CASES])
def test_state_and_errors_match_mesa(both, name):
    """Errors per call group and every edge-flag query after each (types included) are
    Mesa's; glGetPointerv's type and whether it is null."""
    k = [c[0] for c in CASES].index(name)
    assert_same_results(_masked_pointers(both[0][k]), _masked_pointers(both[1][k]), name, bool_is_int=True)


def test_buffer_offset_pointer_is_the_offset(both):
    k = [c[0] for c in CASES].index("edge_array_buffer")
    got = [r for r in both[1][k] if r.get("type") == "uint64"]
    assert got and got[0]["value"] == [4.0] and got == [r for r in both[0][k] if r.get("type") == "uint64"]


def test_cases_make_errors(both):
    seen = {e for rec in both[0][:len(CASES)] for e in _errors(rec)}
    assert {GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION} <= seen


@pytest.mark.parametrize("name", list(FEEDBACK))
def test_feedback_and_selection_match_mesa(both, name):
    """The feedback tokens (GL_LINE_RESET_TOKEN / GL_LINE_TOKEN / GL_POINT_TOKEN per
    flagged edge or vertex) and selection hits are Mesa's."""
    k = len(CASES) + list(FEEDBACK).index(name)
    assert_same_results(both[0][k], both[1][k], name)


def test_feedback_programs_record_something(both):
    """(The feedback programs are not vacuous: the flagged quad gives line tokens.)"""
    k = len(CASES) + list(FEEDBACK).index("line_quad")
    assert "LINE" in repr(both[0][k]) or len(repr(both[0][k])) > 200


# --------------------------------------------------------------------------- the scenes
SCENES = sorted(n for n, s in all_scenes().items() if s.family == "edge_flags")


def test_scenes_exist():
    assert len(SCENES) >= 8


@pytest.mark.parametrize("name", SCENES)
def test_scene_is_exact(name):
    ref, background = assert_scene_is_exact(name)
    assert (ref != background).any(axis=-1).sum() > 20, f"{name}: the scene draws almost nothing"
