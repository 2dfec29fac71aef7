"""The accumulation buffer's API against Mesa (llvmpipe through PyOpenGL on OSMesa, one
subprocess, the call programs of test_gl_errors.py): errors with and without an
accumulation buffer, glClearAccum's clamping, the GL_ACCUM_*_BITS and clear-value queries,
glPushAttrib(GL_ACCUM_BUFFER_BIT), glAccum in a display list and in selection mode, and
the pixels of small glAccum sequences (each byte value through LOAD / ACCUM / MULT / ADD /
RETURN, saturation and wrap-around of the 16-bit sums).  The conformance scenes in
conformance/scenes/accum.py draw the Red Book's uses."""
import pytest

from test_gl_errors import run_on_mesa, run_on_ours

QUERIES = [["=glGetIntegerv", "GL_ACCUM_RED_BITS"], ["=glGetIntegerv", "GL_ACCUM_ALPHA_BITS"],
           ["=glGetFloatv", "GL_ACCUM_CLEAR_VALUE"], ["=glGetIntegerv", "GL_ACCUM_CLEAR_VALUE"]]


def _image(w, h):
    """Every byte value, in each channel, in a w x h RGBA image."""
    return {"np": [(7 * i + 31 * c) % 256 for i in range(w * h) for c in range(4)], "dtype": "uint8"}


W, H = 16, 16
DRAW = [["glPixelStorei", "GL_UNPACK_ALIGNMENT", 1], ["glRasterPos2f", -1, -1],
        ["glDrawPixels", W, H, "GL_RGBA", "GL_UNSIGNED_BYTE", _image(W, H)]]
PIXELS = [["?err"], ["?pixels"]]

CASES = {
    "no_accum_buffer": ({}, [["glAccum", "GL_ACCUM", 0.5], ["?err"], ["glAccum", 0x1234, 0.5], ["?err"],
                             ["glClearAccum", 0.5, 0.5, 0.5, 0.5], ["glClear", "GL_ACCUM_BUFFER_BIT"], ["?err"]]
                        + QUERIES),
    "errors": ({"accum": 16}, [["glAccum", 0x1234, 0.5], ["?err"], ["glAccum", "GL_ACCUM", 0.0], ["?err"],
                               ["glBegin", "GL_POINTS"], ["glAccum", "GL_ACCUM", 0.5], ["glEnd"], ["?err"],
                               ["glBegin", "GL_POINTS"], ["glClearAccum", 0.1, 0.2, 0.3, 0.4], ["glEnd"], ["?err"]]
               + QUERIES),
    "clear_value": ({"accum": 16}, [["glClearAccum", -2.0, 0.25, 1.5, -0.125], ["?err"]] + QUERIES
                    + [["glPushAttrib", "GL_ACCUM_BUFFER_BIT"], ["glClearAccum", 0.5, 0.5, 0.5, 0.5]] + QUERIES
                    + [["glPopAttrib"]] + QUERIES),
    "load_return": ({"accum": 16}, DRAW + [["glAccum", "GL_LOAD", 1.0], ["glClear", "GL_COLOR_BUFFER_BIT"],
                                           ["glAccum", "GL_RETURN", 1.0]] + PIXELS),
    "load_fractions": ({"accum": 16}, DRAW + [["glAccum", "GL_LOAD", 0.37], ["glAccum", "GL_ACCUM", 0.21],
                                              ["glAccum", "GL_RETURN", 1.7]] + PIXELS),
    "mult_add": ({"accum": 16}, DRAW + [["glAccum", "GL_LOAD", 0.9], ["glAccum", "GL_MULT", 0.77],
                                        ["glAccum", "GL_ADD", -0.31], ["glAccum", "GL_RETURN", 2.0]] + PIXELS),
    "wrap_around": ({"accum": 16}, DRAW + [["glAccum", "GL_LOAD", 1.0], ["glAccum", "GL_ACCUM", 1.0],
                                           ["glAccum", "GL_ADD", 0.9], ["glAccum", "GL_RETURN", 1.0]] + PIXELS),
    "mult_overflow": ({"accum": 16}, DRAW + [["glAccum", "GL_LOAD", 1.0], ["glAccum", "GL_MULT", 3.5],
                                             ["glAccum", "GL_RETURN", 0.5]] + PIXELS),
    # (the whole buffer is cleared first: Mesa's accumulation buffer starts uninitialised)
    "clear_then_return": ({"accum": 16}, [["glClearAccum", -0.6, 0.9, 0.1, 0.35], ["glClear", "GL_ACCUM_BUFFER_BIT"],
                                          ["glClearAccum", 0.3, -0.4, 0.77, 1.0], ["glEnable", "GL_SCISSOR_TEST"],
                                          ["glScissor", 3, 2, 9, 11], ["glClear", "GL_ACCUM_BUFFER_BIT"],
                                          ["glDisable", "GL_SCISSOR_TEST"],
                                          ["glColorMask", "GL_TRUE", "GL_TRUE", "GL_FALSE", "GL_TRUE"]]
                          + DRAW + [["glAccum", "GL_RETURN", 1.0]] + PIXELS),
    "display_list": ({"accum": 16}, DRAW + [["glNewList", 1, "GL_COMPILE"], ["glAccum", "GL_LOAD", 0.5],
                                            ["glAccum", "GL_RETURN", 1.5], ["glEndList"], ["?err"],
                                            ["glCallList", 1]] + PIXELS),
    "select_mode": ({"accum": 16}, DRAW + [["glAccum", "GL_LOAD", 1.0], ["=glSelectBuffer", 16],
                                           ["=glRenderMode", "GL_SELECT"], ["glAccum", "GL_RETURN", 0.25],
                                           ["=glRenderMode", "GL_RENDER"]] + PIXELS),
}


@pytest.fixture(scope="module")
def both():
    cases = [dict(size=[W, H], ops=ops, **opt) for opt, ops in CASES.values()]
    return run_on_mesa(cases), run_on_ours(cases)


@pytest.mark.parametrize("name", list(CASES))
def test_accum_matches_mesa(both, name):
    k = list(CASES).index(name)
    mesa, ours = both
    assert not [r for r in ours[k] if "exc" in r], ours[k]
    assert len(ours[k]) == len(mesa[k])
    for i, (a, b) in enumerate(zip(mesa[k], ours[k])):
        assert a == b, (name, i, {key: (v if key != "pixels" else "...") for key, v in a.items()},
                        {key: (v if key != "pixels" else "...") for key, v in b.items()})
