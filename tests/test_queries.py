"""Occlusion queries (api/occlusion.py), checked against real Mesa: the same call programs
(test_gl_errors.py) run on llvmpipe and on pyfixedgl, and every error, return value and
sample count must be the same.  The count scenes draw each primitive kind under one
query, with the per-fragment tests that decide the count (depth, stencil, alpha,
scissor, stipple), so a fragment counted by one side and not the other fails."""
import numpy as np
import pytest

import pyfixedgl
import pyfixedgl.GL as G
from pyfixedgl.pipeline import raster
from test_gl_errors import assert_same_results, run_on_mesa, run_on_ours

SIZE = [24, 20]
R = "=glGetQueryObjectuiv"
QUAD = [["glBegin", "GL_QUADS"]] + [["glVertex3f", x, y, 0.0] for x, y in ((-0.7, -0.6), (0.5, -0.6), (0.5, 0.4), (-0.7, 0.4))] + [["glEnd"]]
NEAR_TRI = [["glBegin", "GL_TRIANGLES"], ["glVertex3f", -1.0, -1.0, -0.5], ["glVertex3f", 0.9, -0.8, 0.3],
            ["glVertex3f", 0.1, 0.95, -0.2], ["glEnd"]]
DEPTH = [["glEnable", "GL_DEPTH_TEST"], ["glClear", "GL_DEPTH_BUFFER_BIT"]]
BITS = {"np": [0b10110011, 0b11000000] * 7, "dtype": "uint8"}      # 10 x 7 bitmap, 2 bytes a row
IMAGE = {"np": list(range(0, 256, 4)) * 3, "dtype": "uint8"}    # 8 x 6 RGBA bytes


def _counted(ops, target="GL_SAMPLES_PASSED"):
    """``ops`` inside a query on a cleared buffer, then its result and availability."""
    return [["glPixelStorei", "GL_UNPACK_ALIGNMENT", 1], ["glClear", "GL_COLOR_BUFFER_BIT"], ["glGenQueries", 1], ["glBeginQuery", target, 1]] + ops + [
        ["glEndQuery", target], ["?err"], [R, 1, "GL_QUERY_RESULT"], [R, 1, "GL_QUERY_RESULT_AVAILABLE"],
        ["=glGetQueryObjectiv", 1, "GL_QUERY_RESULT"], ["?pixels"]]


COUNT_CASES = {
    "triangle": NEAR_TRI,
    "quad_after_triangle_depth": DEPTH + NEAR_TRI + QUAD,
    "depth_func_greater": DEPTH + [["glDepthFunc", "GL_GREATER"], ["glClearDepth", 0.2],
                                   ["glClear", "GL_DEPTH_BUFFER_BIT"]] + NEAR_TRI,
    "depth_mask_off": DEPTH + [["glDepthMask", 0]] + NEAR_TRI + QUAD,
    "color_mask_off": [["glColorMask", 0, 0, 0, 0]] + NEAR_TRI,
    "alpha_test": [["glEnable", "GL_ALPHA_TEST"], ["glAlphaFunc", "GL_GREATER", 0.5],
                   ["glBegin", "GL_TRIANGLES"], ["glColor4f", 1, 1, 1, 0], ["glVertex2f", -1, -1],
                   ["glColor4f", 1, 1, 1, 1], ["glVertex2f", 1, -1], ["glVertex2f", 0, 1], ["glEnd"]],
    "stencil": [["glClearStencil", 0], ["glClear", "GL_STENCIL_BUFFER_BIT"], ["glEnable", "GL_STENCIL_TEST"],
                ["glStencilFunc", "GL_ALWAYS", 1, 255], ["glStencilOp", "GL_KEEP", "GL_KEEP", "GL_REPLACE"]]
    + NEAR_TRI + [["glStencilFunc", "GL_EQUAL", 1, 255]] + QUAD,
    "scissor": [["glEnable", "GL_SCISSOR_TEST"], ["glScissor", 3, 2, 9, 11]] + QUAD,
    "polygon_stipple": [["glEnable", "GL_POLYGON_STIPPLE"],
                        ["glPolygonStipple", {"np": [0xF0, 0x0F, 0x33, 0x55] * 32, "dtype": "uint8"}]] + QUAD,
    "lines": [["glLineWidth", 2.0], ["glBegin", "GL_LINES"], ["glVertex2f", -0.9, -0.8], ["glVertex2f", 0.8, 0.7],
              ["glVertex2f", -0.5, 0.9], ["glVertex2f", -0.5, -0.9], ["glEnd"]],
    "lines_depth": DEPTH + QUAD + [["glBegin", "GL_LINE_STRIP"], ["glVertex3f", -1, -1, 0.5], ["glVertex3f", 1, 1, -0.5],
                                   ["glVertex3f", 1, -1, -0.5], ["glEnd"]],
    "points": [["glPointSize", 3.0], ["glBegin", "GL_POINTS"]] + [["glVertex2f", x / 5, y / 4]
                                                                  for x in range(-4, 5, 2) for y in (-3, 0, 2)] + [["glEnd"]],
    "bitmap": [["glRasterPos2f", -0.5, -0.5], ["glBitmap", 10, 7, 0, 0, 3, 1, BITS], ["glBitmap", 10, 7, 0, 0, 0, 0, BITS]],
    "bitmap_depth": DEPTH + QUAD + [["glRasterPos3f", -0.9, -0.9, 0.5], ["glBitmap", 10, 7, 0, 0, 0, 0, BITS]],
    "drawpixels": [["glRasterPos2f", -0.6, -0.3],
                   ["glPixelZoom", 2.0, 2.0], ["glDrawPixels", 8, 6, "GL_RGBA", "GL_UNSIGNED_BYTE", IMAGE]],
    "drawpixels_alpha_depth": DEPTH + QUAD + [["glEnable", "GL_ALPHA_TEST"], ["glAlphaFunc", "GL_LESS", 0.5],
                                              ["glRasterPos3f", -0.9, -0.2, 0.5],
                                              ["glDrawPixels", 8, 6, "GL_RGBA", "GL_UNSIGNED_BYTE", IMAGE]],
    "copypixels": NEAR_TRI + [["glRasterPos2f", 0.0, 0.0], ["glCopyPixels", 0, 0, 9, 7, "GL_COLOR"]],
    "copypixels_depth_test": DEPTH + NEAR_TRI + [["glRasterPos3f", 0.0, -0.5, 0.9],
                                                 ["glCopyPixels", 2, 2, 9, 7, "GL_COLOR"]],
    "drawpixels_stencil": [["glRasterPos2f", -0.6, -0.3],
                           ["glDrawPixels", 8, 6, "GL_STENCIL_INDEX", "GL_UNSIGNED_BYTE", IMAGE]],
    "clear_scissored_masked": [["glEnable", "GL_SCISSOR_TEST"], ["glScissor", 3, 2, 9, 11], ["glColorMask", 1, 0, 1, 1],
                               ["glClearColor", 1, 1, 1, 1], ["glClear", "GL_COLOR_BUFFER_BIT"]] + QUAD,
    "display_list": [["glNewList", 5, "GL_COMPILE"], ["glBegin", "GL_TRIANGLES"], ["glVertex2f", -1, -1],
                     ["glVertex2f", 1, -1], ["glVertex2f", 1, 1], ["glEnd"], ["glEndList"], ["glCallList", 5],
                     ["glCallList", 5]],
    "nothing": [],
}
ANY_CASES = {"any_samples": NEAR_TRI, "any_samples_none": DEPTH + [["glDepthFunc", "GL_NEVER"]] + NEAR_TRI}

ERROR_OPS = [
    ["=glGenQueries", 1], ["=glGenQueries", 3], ["=glGenQueries", 0], ["?err"], ["glGenQueries", -1], ["?err"],
    ["=glIsQuery", 1], ["=glIsQuery", 77],
    [R, 1, "GL_QUERY_RESULT"], ["?err"],                       # never begun
    ["=glGetQueryiv", "GL_SAMPLES_PASSED", "GL_QUERY_COUNTER_BITS"], ["=glGetQueryiv", "GL_SAMPLES_PASSED", "GL_CURRENT_QUERY"],
    ["=glGetQueryiv", "GL_TEXTURE_2D", "GL_CURRENT_QUERY"], ["?err"],
    ["glBeginQuery", "GL_SAMPLES_PASSED", 0], ["?err"], ["glBeginQuery", "GL_TEXTURE_2D", 1], ["?err"],
    ["glEndQuery", "GL_SAMPLES_PASSED"], ["?err"],             # none active
    ["glBeginQuery", "GL_SAMPLES_PASSED", 2], ["?err"], ["=glIsQuery", 2],
    ["=glGetQueryiv", "GL_SAMPLES_PASSED", "GL_CURRENT_QUERY"],
    ["glBeginQuery", "GL_SAMPLES_PASSED", 3], ["?err"],        # one active already
    ["glBeginQuery", "GL_ANY_SAMPLES_PASSED", 2], ["?err"],    # active on another target
    [R, 2, "GL_QUERY_RESULT"], ["?err"],                       # active
    ["glBegin", "GL_POINTS"], ["glEndQuery", "GL_SAMPLES_PASSED"], ["glEnd"], ["?err"],
    ["glEndQuery", "GL_SAMPLES_PASSED"], ["?err"], ["glEndQuery", "GL_SAMPLES_PASSED"], ["?err"],
    [R, 2, "GL_QUERY_RESULT"], [R, 2, "GL_QUERY_RESULT_AVAILABLE"], [R, 2, "GL_QUERY_COUNTER_BITS"], ["?err"],
    ["=glGetQueryObjectiv", 2, "GL_QUERY_RESULT"], ["=glGetQueryObjectiv", 0, "GL_QUERY_RESULT"], ["?err"],
    ["glBeginQuery", "GL_ANY_SAMPLES_PASSED", 2], ["?err"],    # begun with another target before
    ["glBeginQuery", "GL_SAMPLES_PASSED", 40], ["?err"], ["=glIsQuery", 40],   # a name never generated
    ["glBeginQuery", "GL_ANY_SAMPLES_PASSED", 3], ["?err"],    # two targets at once
    ["=glGetQueryiv", "GL_ANY_SAMPLES_PASSED", "GL_CURRENT_QUERY"],
    ["glDeleteQueries", 1, [40]], ["?err"], ["=glIsQuery", 40],   # deleting an active query ends it
    ["=glGetQueryiv", "GL_SAMPLES_PASSED", "GL_CURRENT_QUERY"], ["glEndQuery", "GL_SAMPLES_PASSED"], ["?err"],
    ["glEndQuery", "GL_ANY_SAMPLES_PASSED"], [R, 3, "GL_QUERY_RESULT"], ["?err"],
    ["glDeleteQueries", -1, [3]], ["?err"], ["glDeleteQueries", 2, [2, 999]], ["?err"], ["=glIsQuery", 2],
    [R, 2, "GL_QUERY_RESULT"], ["?err"],
]


# glBeginQuery / glEndQuery compiled into a display list (dlist.c save_BeginQuery), run twice
LIST_OPS = [["glGenQueries", 1], ["glNewList", 3, "GL_COMPILE"], ["glBeginQuery", "GL_SAMPLES_PASSED", 1]] + QUAD + [
    ["glEndQuery", "GL_SAMPLES_PASSED"], ["glEndList"], ["?err"], ["=glIsQuery", 1],
    ["=glGetQueryiv", "GL_SAMPLES_PASSED", "GL_CURRENT_QUERY"], ["glCallList", 3], ["?err"], [R, 1, "GL_QUERY_RESULT"],
    ["glScalef", 0.5, 0.5, 1.0], ["glCallList", 3], [R, 1, "GL_QUERY_RESULT"], ["=glIsQuery", 1]]


@pytest.fixture(scope="module")
def both():
    progs = [{"size": SIZE, "ops": _counted(ops)} for ops in COUNT_CASES.values()]
    progs += [{"size": SIZE, "ops": _counted(ops, "GL_ANY_SAMPLES_PASSED")} for ops in ANY_CASES.values()]
    progs += [{"size": SIZE, "ops": LIST_OPS}, {"size": SIZE, "ops": ERROR_OPS}]
    return run_on_mesa(progs), run_on_ours(progs)


def test_queries_in_display_lists_match_mesa(both):
    mesa, ours = both
    assert_same_results(mesa[-2], ours[-2], "display list")
    assert ours[-2][-2]["value"][0] > 0


@pytest.mark.parametrize("k, name", enumerate(list(COUNT_CASES) + list(ANY_CASES)))
def test_sample_count_matches_mesa(both, k, name):
    mesa, ours = both
    assert_same_results(mesa[k][-5:-1], ours[k][-5:-1], name)
    m, o = (np.array(r[k][-1]["pixels"], np.int32).reshape(-1, 4) for r in (mesa, ours))
    assert (m.any(axis=1) == o.any(axis=1)).all(), f"{name}: not the same pixels drawn"
    assert np.abs(m - o).max() <= 1, f"{name}: colours differ"    # (glDrawPixels' colours: 1 LSB)
    if name not in ("nothing", "any_samples_none"):
        assert ours[k][-4]["value"][0] > 0, name        # (a scene that counts something)


def test_query_errors_and_returns_match_mesa(both):
    mesa, ours = both
    assert_same_results(mesa[-1], ours[-1], "errors")


def test_no_query_keeps_the_plain_kernel_and_counting_selects_extras():
    from pyfixedgl.pipeline.raster_state import RasterState
    assert raster.shade_key(RasterState(depth_test=True))[-1] is False
    rs = RasterState(depth_test=True, sample_queries=(object(),))
    assert raster.shade_key(rs)[-1] is True
    flags = raster.extra_flags(rs)
    assert flags[raster.X_COUNT] == 1 and not flags[raster.X_COUNT + 1:].any()


def test_query_counts_once_with_two_draw_buffers():
    """GL_FRONT_AND_BACK draws each fragment into both buffers: it passes once."""
    G.ERROR_CHECKING = False
    try:
        pyfixedgl.Context(16, 16, double_buffered=True)
        counts = []
        for buf in (G.GL_BACK, G.GL_FRONT_AND_BACK):
            G.glDrawBuffer(buf)
            q = int(G.glGenQueries(1)[0])
            G.glBeginQuery(G.GL_SAMPLES_PASSED, q)
            G.glRectf(-0.5, -0.5, 0.5, 0.25)
            G.glEndQuery(G.GL_SAMPLES_PASSED)
            counts.append(int(G.glGetQueryObjectuiv(q, G.GL_QUERY_RESULT)))
        assert counts == [8 * 6, 8 * 6]
        assert G.glGetError() == 0
    finally:
        G.ERROR_CHECKING = True


def test_gl_error_raises_naming_the_function():
    pyfixedgl.Context(8, 8)
    with pytest.raises(G.GLError) as e:
        G.glEndQuery(G.GL_SAMPLES_PASSED)
    assert e.value.err == G.GL_INVALID_OPERATION and "glEndQuery" in str(e.value)
    with pytest.raises(G.GLError):
        G.glBeginQuery(G.GL_SAMPLES_PASSED, 0)
    assert G.glGetQueryiv(G.GL_SAMPLES_PASSED, G.GL_CURRENT_QUERY) == 0
