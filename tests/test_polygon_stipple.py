"""Polygon stipple: glPolygonStipple / glGetPolygonStipple through the unpack and pack
state, the enable and its queries, errors, glPushAttrib/glPopAttrib and display lists,
checked against real Mesa with the call programs of test_gl_errors.py (one Mesa
subprocess for this file); and the conformance scenes of conformance/scenes/
polygon_stipple.py held to exact equality with llvmpipe (the suite-wide criterion of
tests/test_conformance.py allows 0.1 % of the pixels to differ)."""
import pytest

from conformance.scenes import all_scenes
from conformance.scenes.polygon_stipple import FLY, ramp
from test_conformance import assert_scene_is_exact      # Mesa's images, as the conformance test has them
from test_gl_errors import GL_INVALID_OPERATION, GL_NO_ERROR, assert_same_results
from test_texture import _errors, run_both

QUERIES = [["=glGetPolygonStipple"], ["=glIsEnabled", "GL_POLYGON_STIPPLE"],
           ["=glGetIntegerv", "GL_POLYGON_STIPPLE"]]
PACK_QUERIES = [["=glGetIntegerv", p] for p in ("GL_PACK_LSB_FIRST", "GL_UNPACK_LSB_FIRST", "GL_UNPACK_ROW_LENGTH")]
A, B = list(ramp(5)), {"np": list(FLY), "dtype": "uint8"}
UNPACK_LONG = list(ramp(77, 8 * 34))


def _store(*pairs):
    return [["glPixelStorei", p, v] for p, v in pairs]


CASES = [
    ("defaults", [], []),
    ("set_list_numpy_null", [], [[["glPolygonStipple", A]], [["glPolygonStipple", B]], [["glPolygonStipple", None]]]),
    ("enable_disable", [], [[["glEnable", "GL_POLYGON_STIPPLE"]], [["glDisable", "GL_POLYGON_STIPPLE"]]]),
    ("unpack_lsb_first", _store(("GL_UNPACK_LSB_FIRST", 1)), [[["glPolygonStipple", A]]]),
    # 40-pixel rows (5 bytes, 6 at alignment 2), 2 rows and 3 pixels skipped
    ("unpack_row_length_skips", _store(("GL_UNPACK_ROW_LENGTH", 40), ("GL_UNPACK_SKIP_ROWS", 2),
                                       ("GL_UNPACK_SKIP_PIXELS", 3), ("GL_UNPACK_ALIGNMENT", 2)),
     [[["glPolygonStipple", UNPACK_LONG]], _store(("GL_UNPACK_LSB_FIRST", 1)) + [["glPolygonStipple", UNPACK_LONG]]]),
    # (only pack modes that keep the result in 128 bytes: PyOpenGL's output buffer)
    ("pack_lsb_first", [["glPolygonStipple", A]], [_store(("GL_PACK_LSB_FIRST", 1)), _store(("GL_PACK_ALIGNMENT", 2))]),
    ("inside_begin_end", [["glPolygonStipple", A]],
     [[["glBegin", "GL_TRIANGLES"], ["glPolygonStipple", B], ["glEnd"]],
      [["glBegin", "GL_TRIANGLES"], ["glEnable", "GL_POLYGON_STIPPLE"], ["glEnd"]],
      [["glBegin", "GL_POINTS"], ["glGetPolygonStipple"], ["glEnd"]]]),
    ("push_pop_stipple_bit", [["glPolygonStipple", A], ["glEnable", "GL_POLYGON_STIPPLE"]],
     [[["glPushAttrib", "GL_POLYGON_STIPPLE_BIT"], ["glPolygonStipple", B], ["glDisable", "GL_POLYGON_STIPPLE"]],
      [["glPopAttrib"]],                      # the pattern back, the enable not (GL_POLYGON_BIT's)
      [["glPushAttrib", "GL_ENABLE_BIT"], ["glEnable", "GL_POLYGON_STIPPLE"], ["glPolygonStipple", B]],
      [["glPopAttrib"]]]),
    ("push_pop_polygon_bit", [["glEnable", "GL_POLYGON_STIPPLE"]],
     [[["glPushAttrib", "GL_POLYGON_BIT"], ["glDisable", "GL_POLYGON_STIPPLE"], ["glPolygonStipple", A]],
      [["glPopAttrib"]]]),
    # a list keeps the pattern as unpacked when it was compiled
    ("display_list", _store(("GL_UNPACK_LSB_FIRST", 1)),
     [[["glNewList", 1, "GL_COMPILE"], ["glPolygonStipple", A], ["glEnable", "GL_POLYGON_STIPPLE"], ["glEndList"]],
      _store(("GL_UNPACK_LSB_FIRST", 0)) + [["glCallList", 1]],
      [["glPolygonStipple", B]],
      [["glNewList", 2, "GL_COMPILE_AND_EXECUTE"], ["glPolygonStipple", A], ["glEndList"]],
      [["glPolygonStipple", B], ["glCallList", 2]]]),
]


@pytest.fixture(scope="module")
def both():
    return run_both(CASES, QUERIES + PACK_QUERIES)


@pytest.mark.parametrize("name", [c[0] for c in CASES])
def test_errors_and_state_match_mesa(both, name):
    """Error codes per call group and every query after each group (the pattern as
    glGetPolygonStipple returns it: type, dtype, shape and bytes) are Mesa's."""
    k = [c[0] for c in CASES].index(name)
    assert_same_results(both[0][k], both[1][k], name, bool_is_int=True)     # (glIsEnabled: int on PyOpenGL)


def test_cases_make_errors(both):
    seen = {e for rec in both[0] for e in _errors(rec)}
    assert GL_INVALID_OPERATION in seen and GL_NO_ERROR in seen


# --------------------------------------------------------------------------- the scenes
SCENES = sorted(n for n, s in all_scenes().items() if s.family == "polygon_stipple")


@pytest.mark.parametrize("name", SCENES)
def test_scene_is_exact(name):
    assert_scene_is_exact(name)
