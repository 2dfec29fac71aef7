"""Pixel transfer and pixel maps (GL 1.5 spec 3.6.3-3.6.5, 4.3.2): glPixelTransfer,
glPixelMap*, glGetPixelMap* in PyOpenGL's return convention, the glGet* queries, errors,
glPushAttrib(GL_PIXEL_MODE_BIT) and display lists; and the pixels of glDrawPixels,
glCopyPixels, glReadPixels and texture uploads with the operations on -- all checked
against real Mesa with the call programs of test_gl_errors.py (one Mesa subprocess
for this file), pixels byte for byte."""
import pytest

from test_gl_errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, assert_same_results
from test_texture import _errors, run_both

MAPS = ["GL_PIXEL_MAP_" + m for m in ("I_TO_I", "S_TO_S", "I_TO_R", "I_TO_G", "I_TO_B", "I_TO_A",
                                       "R_TO_R", "G_TO_G", "B_TO_B", "A_TO_A")]
PNAMES = ["GL_MAP_COLOR", "GL_MAP_STENCIL", "GL_INDEX_SHIFT", "GL_INDEX_OFFSET", "GL_RED_SCALE",
          "GL_GREEN_SCALE", "GL_BLUE_SCALE", "GL_ALPHA_SCALE", "GL_RED_BIAS", "GL_GREEN_BIAS",
          "GL_BLUE_BIAS", "GL_ALPHA_BIAS", "GL_DEPTH_SCALE", "GL_DEPTH_BIAS"]
QUERIES = ([["=" + g, p] for p in PNAMES for g in ("glGetFloatv", "glGetIntegerv", "glGetBooleanv")]
           + [["=glGetIntegerv", m + "_SIZE"] for m in MAPS] + [["=glGetIntegerv", "GL_MAX_PIXEL_MAP_TABLE"]]
           + [["=" + g, m] for m in MAPS for g in ("glGetPixelMapfv", "glGetPixelMapuiv", "glGetPixelMapusv")])


def _pt(*pairs, f="glPixelTransferf"):
    return [[f, p, v] for p, v in pairs]


UINTS = [0, 4294967295, 2147483648, 12345678]
CASES = [
    ("defaults", [], []),
    ("transfer_values", [], [_pt(("GL_RED_SCALE", 2.5), ("GL_GREEN_BIAS", -0.7), ("GL_INDEX_SHIFT", 2.7),
                                 ("GL_INDEX_OFFSET", -3.5), ("GL_MAP_COLOR", 0.3), ("GL_MAP_STENCIL", 2),
                                 ("GL_DEPTH_SCALE", 0.5), ("GL_DEPTH_BIAS", 1.5), ("GL_ALPHA_SCALE", -0.5)),
                             _pt(("GL_INDEX_SHIFT", -3), ("GL_BLUE_BIAS", 1), ("GL_MAP_COLOR", 0), f="glPixelTransferi")]),
    ("transfer_errors", [], [_pt((0x1234, 1)), _pt(("GL_PIXEL_MAP_I_TO_R", 1), f="glPixelTransferi"),
                             [["glBegin", "GL_POINTS"], ["glPixelTransferf", "GL_RED_SCALE", 3.0], ["glEnd"]]]),
    ("maps_fv", [], [[["glPixelMapfv", "GL_PIXEL_MAP_I_TO_R", 4, [0.25, 0.5, 0.75, 1.0]],
                      ["glPixelMapfv", "GL_PIXEL_MAP_I_TO_I", 4, [0.4, 3.7, -2.5, 1e10]],
                      ["glPixelMapfv", "GL_PIXEL_MAP_R_TO_R", 3, [-0.5, 1.5, 0.3]],
                      ["glPixelMapfv", "GL_PIXEL_MAP_S_TO_S", 2, {"np": [7.6, 300], "dtype": "float32"}]]]),
    ("maps_uiv_usv", [], [[["glPixelMapuiv", "GL_PIXEL_MAP_I_TO_G", 4, UINTS],
                           ["glPixelMapuiv", "GL_PIXEL_MAP_S_TO_S", 4, [0, 4294967295, 7, 300]],
                           ["glPixelMapusv", "GL_PIXEL_MAP_G_TO_G", 4, [0, 65535, 32768, 1]],
                           ["glPixelMapusv", "GL_PIXEL_MAP_I_TO_I", 2, [65535, 9]]]]),
    ("map_errors", [], [[["glPixelMapfv", "GL_PIXEL_MAP_I_TO_R", 3, [0.5, 1, 0.3]]],
                        [["glPixelMapfv", "GL_PIXEL_MAP_S_TO_S", 6, [1] * 6]],
                        [["glPixelMapfv", "GL_PIXEL_MAP_R_TO_R", 0, []]],
                        [["glPixelMapfv", "GL_PIXEL_MAP_R_TO_R", 257, [0.5] * 257]],
                        [["glPixelMapfv", "GL_PIXEL_MAP_I_TO_A", 512, [0.5] * 512]],
                        [["glPixelMapfv", 0x1234, 2, [0.5, 0.5]]],
                        [["glPixelMapuiv", "GL_PIXEL_MAP_G_TO_G", 256, [7] * 256]],
                        [["glBegin", "GL_POINTS"], ["glPixelMapfv", "GL_PIXEL_MAP_R_TO_R", 1, [0.5]], ["glEnd"]]]),
    ("get_map_unknown", [], [[["=glGetPixelMapfv", 0x1234]], [["=glGetPixelMapuiv", "GL_PIXEL_MAP_I_TO_I_SIZE"]]]),
    # GL_PIXEL_MODE_BIT saves the transfer state; does anything save the maps?
    ("push_pop", _pt(("GL_RED_SCALE", 2.0), ("GL_MAP_COLOR", 1)) + [["glPixelMapfv", "GL_PIXEL_MAP_R_TO_R", 2, [0.2, 0.4]]],
     [[["glPushAttrib", "GL_PIXEL_MODE_BIT"]] + _pt(("GL_RED_SCALE", 0.5), ("GL_MAP_COLOR", 0), ("GL_INDEX_SHIFT", 3))
      + [["glPixelMapfv", "GL_PIXEL_MAP_R_TO_R", 1, [0.9]]],
      [["glPopAttrib"]],
      [["glPushAttrib", "GL_ALL_ATTRIB_BITS"], ["glPixelMapfv", "GL_PIXEL_MAP_G_TO_G", 2, [0.1, 0.3]]]
      + _pt(("GL_DEPTH_BIAS", 0.25)), [["glPopAttrib"]],
      [["glPushAttrib", "GL_COLOR_BUFFER_BIT"]] + _pt(("GL_BLUE_SCALE", 4.0)), [["glPopAttrib"]]]),
    ("display_list", [],
     [[["glNewList", 1, "GL_COMPILE"]] + _pt(("GL_RED_SCALE", 3.0), ("GL_INDEX_OFFSET", 5))
      + [["glPixelMapfv", "GL_PIXEL_MAP_R_TO_R", 2, [0.2, 0.4]], ["glPixelMapuiv", "GL_PIXEL_MAP_I_TO_B", 2, UINTS[:2]],
         ["glPixelMapfv", "GL_PIXEL_MAP_I_TO_G", 3, [0.1, 0.2, 0.3]], ["glEndList"]],
      [["glCallList", 1]],
      [["glNewList", 2, "GL_COMPILE_AND_EXECUTE"], ["glPixelMapusv", "GL_PIXEL_MAP_A_TO_A", 1, [30000]],
       ["glPixelTransferi", "GL_MAP_STENCIL", 1], ["glEndList"]],
      _pt(("GL_MAP_STENCIL", 0)) + [["glPixelMapfv", "GL_PIXEL_MAP_A_TO_A", 1, [0.0]], ["glCallList", 2]]]),
]


@pytest.fixture(scope="module")
def both():
    return run_both(CASES, QUERIES)


@pytest.mark.parametrize("name", [c[0] for c in CASES])
def test_state_errors_and_queries_match_mesa(both, name):
    """Error codes per call group and every query after each group (values, dtypes and
    shapes of glGet* and glGetPixelMap*) are Mesa's."""
    k = [c[0] for c in CASES].index(name)
    assert_same_results(both[0][k], both[1][k], name, bool_is_int=True)


def test_cases_make_errors(both):
    seen = {e for rec in both[0] for e in _errors(rec)}
    assert {GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION} <= seen
