"""Query objects (api/occlusion.py), checked against real Mesa: the same call programs
(test_gl_errors.py) run on llvmpipe and on pyfixedgl, and every error, return value and
count must be the same.  The occlusion scenes draw each primitive kind under one
query, with the per-fragment tests that decide the count (depth, stencil, alpha,
scissor, stipple), so a fragment counted by one side and not the other fails.  The
timer programs compare errors, query states and the types of the results; the times
themselves only for plausibility (real nanoseconds, never equal between two runs).  The
GL_PRIMITIVES_GENERATED programs count every mode through glBegin, arrays and display
lists, clipped, culled, in each polygon mode, and the pixel paths that draw st's quad."""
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


# GL_TIME_ELAPSED, glQueryCounter and GL_TIMESTAMP: errors and states as Mesa; "T" marks
# the records whose value is a time (compared for plausibility only)
T = "T"
U64, I64 = "=glGetQueryObjectui64v", "=glGetQueryObjecti64v"
TIMER_OPS = [
    ["glGenQueries", 6], [T, "=glGetInteger64v", "GL_TIMESTAMP"], ["=glGetIntegerv", "GL_TIMESTAMP"],
    [T, "=glGetDoublev", "GL_TIMESTAMP"], ["=glGetBooleanv", "GL_TIMESTAMP"], ["=glGetInteger64v", "GL_VIEWPORT"],
    ["=glGetInteger64v", "GL_CURRENT_COLOR"], ["=glGetInteger64v", "GL_TEXTURE_2D"], ["?err"],
    ["glBeginQuery", "GL_TIME_ELAPSED", 1], ["?err"], ["=glGetQueryiv", "GL_TIME_ELAPSED", "GL_CURRENT_QUERY"],
    ["glBeginQuery", "GL_SAMPLES_PASSED", 2], ["?err"],          # (a binding of its own)
    ["glBeginQuery", "GL_PRIMITIVES_GENERATED", 3], ["?err"],
    ["glBeginQuery", "GL_TIME_ELAPSED", 4], ["?err"],            # one timer at a time
    ["glQueryCounter", 1, "GL_TIMESTAMP"], ["?err"],             # an active query
    ["glQueryCounter", 4, "GL_TIMESTAMP"], ["?err"],             # while the timer runs: fine
    ["=glGetQueryObjectiv", 1, "GL_QUERY_RESULT"], ["?err"],
    ["glRectf", -0.5, -0.5, 0.5, 0.5],
    ["glEndQuery", "GL_SAMPLES_PASSED"], ["glEndQuery", "GL_PRIMITIVES_GENERATED"], ["glEndQuery", "GL_TIME_ELAPSED"],
    ["?err"], ["glEndQuery", "GL_TIME_ELAPSED"], ["?err"],
    [T, U64, 1, "GL_QUERY_RESULT"], [T, I64, 1, "GL_QUERY_RESULT"], [U64, 1, "GL_QUERY_TARGET"],
    ["=glGetQueryObjectuiv", 1, "GL_QUERY_TARGET"], [U64, 2, "GL_QUERY_RESULT"], [I64, 3, "GL_QUERY_RESULT"],
    [U64, 3, "GL_QUERY_TARGET"], [T, U64, 4, "GL_QUERY_RESULT"], [U64, 4, "GL_QUERY_TARGET"], ["?err"],
    [U64, 5, "GL_QUERY_RESULT"], ["?err"], [I64, 0, "GL_QUERY_RESULT"], ["?err"], [U64, 1, "GL_TEXTURE_2D"], ["?err"],
    ["glQueryCounter", 5, "GL_TIME_ELAPSED"], ["?err"], ["glQueryCounter", 0, "GL_TIMESTAMP"], ["?err"],
    ["glQueryCounter", 1, "GL_TIMESTAMP"], ["?err"],             # a timer query's name
    ["glBeginQuery", "GL_TIME_ELAPSED", 4], ["?err"],            # a timestamp query's name
    ["glBeginQuery", "GL_TIMESTAMP", 5], ["?err"],               # not a glBeginQuery target
    ["glBegin", "GL_POINTS"], ["glQueryCounter", 5, "GL_TIMESTAMP"], ["glEnd"], ["?err"], ["=glIsQuery", 5],
    ["glQueryCounter", 77, "GL_TIMESTAMP"], ["?err"], ["=glIsQuery", 77],
    [T, "=glGetInteger64v", "GL_TIMESTAMP"],
    ["=glGetQueryiv", "GL_TIMESTAMP", "GL_CURRENT_QUERY"], ["=glGetQueryiv", "GL_TIMESTAMP", "GL_QUERY_RESULT"], ["?err"],
] + [["=glGetQueryiv", t, "GL_QUERY_COUNTER_BITS"] for t in (
    "GL_SAMPLES_PASSED", "GL_ANY_SAMPLES_PASSED", "GL_ANY_SAMPLES_PASSED_CONSERVATIVE", "GL_TIME_ELAPSED",
    "GL_TIMESTAMP", "GL_PRIMITIVES_GENERATED")] + [
    ["glBeginQuery", "GL_TIME_ELAPSED", 6], ["glDeleteQueries", 1, [6]], ["?err"],     # deleting ends it
    ["=glGetQueryiv", "GL_TIME_ELAPSED", "GL_CURRENT_QUERY"], ["glEndQuery", "GL_TIME_ELAPSED"], ["?err"]]

# GL_PRIMITIVES_GENERATED: one program of counted draws; each "?n" records the count
FAN7 = [[round(0.8 * np.cos(a), 4), round(0.8 * np.sin(a), 4)] for a in np.linspace(0, 6, 9)]
MODES = ("GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES", "GL_TRIANGLE_STRIP",
         "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON")


def _begin(mode, points):
    return [["glBegin", mode]] + [["glVertex2f", *p] for p in points] + [["glEnd"]]


def _prims_counted(ops):
    return [["glBeginQuery", "GL_PRIMITIVES_GENERATED", 1]] + ops + [
        ["glEndQuery", "GL_PRIMITIVES_GENERATED"], ["=glGetQueryObjectuiv", 1, "GL_QUERY_RESULT"]]


OUTSIDE = [[-3, -3], [3, -3], [3, 3], [-3, 3]]
CW = [[0, 0], [0, 0.8], [0.8, 0.8], [0.8, 0]]
BITMAP = {"np": [0xFF] * 8, "dtype": "uint8"}
PRIM_OPS = [["glGenQueries", 1], ["glPixelStorei", "GL_UNPACK_ALIGNMENT", 1]] + [
    op for mode in MODES for n in (1, 5, 8, 9) for op in _prims_counted(_begin(mode, FAN7[:n]))] + [
    ["glEnableClientState", "GL_VERTEX_ARRAY"], ["glVertexPointer", 2, "GL_FLOAT", 0, {"np": FAN7, "dtype": "float32"}]] + [
    op for mode in MODES for op in _prims_counted([["glDrawArrays", mode, 0, 7]])] + [
    op for mode in ("GL_TRIANGLES", "GL_QUADS", "GL_LINE_LOOP") for op in _prims_counted(
        [["glDrawElements", mode, 8, "GL_UNSIGNED_INT", {"np": [0, 1, 2, 3, 4, 5, 6, 2], "dtype": "uint32"}]])] + [
    ["glDisableClientState", "GL_VERTEX_ARRAY"], ["glNewList", 5, "GL_COMPILE"]] + [
    op for mode in MODES for op in _begin(mode, FAN7[:7])] + [["glEndList"]] + _prims_counted([["glCallList", 5]]) + [
    *_prims_counted(_begin("GL_QUADS", OUTSIDE) + _begin("GL_POLYGON", OUTSIDE)),                 # clipped
    *_prims_counted(_begin("GL_TRIANGLES", [[2, 2], [3, 2], [3, 3]]) + [["glRectf", -2, -2, 2, 2]]),  # out of view
    ["glEnable", "GL_CULL_FACE"], *_prims_counted(_begin("GL_QUADS", CW) + _begin("GL_TRIANGLES", CW[:3])),
    ["glDisable", "GL_CULL_FACE"], *_prims_counted(_begin("GL_TRIANGLES", [[0, 0]] * 3)),         # zero area
    ["glPolygonMode", "GL_FRONT_AND_BACK", "GL_LINE"], *_prims_counted(_begin("GL_QUAD_STRIP", FAN7[:8])),
    ["glPolygonMode", "GL_FRONT_AND_BACK", "GL_POINT"], *_prims_counted(_begin("GL_TRIANGLE_FAN", FAN7[:8])),
    ["glPolygonMode", "GL_FRONT_AND_BACK", "GL_FILL"],
    ["glMap1f", "GL_MAP1_VERTEX_3", 0, 1, [[-1, -1, 0], [0, 1, 0], [1, -1, 0]]], ["glEnable", "GL_MAP1_VERTEX_3"],
    ["glMapGrid1f", 5, 0, 1], *_prims_counted([["glEvalMesh1", "GL_LINE", 0, 5], ["glEvalMesh1", "GL_POINT", 1, 4]]),
    ["glRasterPos2f", 0, 0], *_prims_counted([["glBitmap", 8, 8, 0, 0, 1, 1, BITMAP]] * 2),    # one cache flush
    *_prims_counted([["glBitmap", 8, 8, 0, 0, 1, 1, BITMAP], ["glColor3f", 1, 0, 0], ["glRasterPos2f", 0, 0],
                     ["glBitmap", 8, 8, 0, 0, 1, 1, BITMAP], ["glFlush"]]),
    *_prims_counted([["glDrawPixels", 1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE", {"np": [1, 2, 3, 4], "dtype": "uint8"}],
                     ["glDrawPixels", 1, 1, "GL_STENCIL_INDEX", "GL_UNSIGNED_BYTE", {"np": [1], "dtype": "uint8"}],
                     ["glDrawPixels", 1, 1, "GL_DEPTH_COMPONENT", "GL_FLOAT", {"np": [0.5], "dtype": "float32"}]]),
    *_prims_counted([["glCopyPixels", 0, 0, 2, 2, "GL_COLOR"]]),          # a blit: no quad
    *_prims_counted([["glCopyPixels", 0, 0, 2, 2, "GL_DEPTH"], ["glCopyPixels", 0, 0, 2, 2, "GL_STENCIL"],
                     ["glPixelZoom", 2, 2], ["glCopyPixels", 0, 0, 2, 2, "GL_COLOR"], ["glPixelZoom", 1, 1]]),
    *_prims_counted([["glRasterPos2f", 5, 5], ["glBitmap", 8, 8, 0, 0, 1, 1, BITMAP],          # invalid position
                     ["glDrawPixels", 1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE", {"np": [1, 2, 3, 4], "dtype": "uint8"}]]),
    *_prims_counted([["glClear", "GL_COLOR_BUFFER_BIT"], ["glColorMask", 0, 0, 0, 0], ["glRectf", 0, 0, 1, 1],
                     ["glColorMask", 1, 1, 1, 1]]),
    ["=glSelectBuffer", 16], ["glRenderMode", "GL_SELECT"], *_prims_counted([["glRectf", 0, 0, 1, 1]]),
    ["glRenderMode", "GL_RENDER"], ["?err"]]


@pytest.fixture(scope="module")
def both():
    progs = [{"size": SIZE, "ops": _counted(ops)} for ops in COUNT_CASES.values()]
    progs += [{"size": SIZE, "ops": _counted(ops, "GL_ANY_SAMPLES_PASSED")} for ops in ANY_CASES.values()]
    progs += [{"size": SIZE, "ops": LIST_OPS}, {"size": SIZE, "ops": ERROR_OPS}]
    progs += [{"size": SIZE, "ops": [op[1:] if op[0] == T else op for op in TIMER_OPS]},
              {"size": SIZE, "ops": PRIM_OPS}]
    return run_on_mesa(progs), run_on_ours(progs)


def test_timer_queries_match_mesa(both):
    """Errors, states and result types as Mesa's; the times real nanoseconds of one
    monotonic clock (Mesa's and ours are CLOCK_MONOTONIC: a Mesa run earlier reads less)."""
    mesa, ours = (r[-2] for r in both)
    times = [k for k, op in enumerate(TIMER_OPS) if op[0] == T]
    blank = [dict(r, value=None) if k in times else r for k, r in enumerate(mesa)]
    assert_same_results(blank, [dict(r, value=None) if k in times else r for k, r in enumerate(ours)], "timer")
    t = [ours[k]["value"][0] for k in times]
    ts0, ts0d, elapsed, elapsed64, stamp, ts1 = t
    assert 0 < ts0 <= ts1 and abs(ts0d - ts0) < 1e9 and ts0 <= stamp <= ts1
    assert 0 <= elapsed == elapsed64 < ts1 - ts0, "the timer ran between the two timestamps"
    assert all(mesa[k]["value"][0] <= ts0 for k in times[:2])      # (the same clock: Mesa ran first)


def test_primitives_generated_match_mesa(both):
    mesa, ours = (r[-1] for r in both)
    assert_same_results(mesa, ours, "primitives generated")
    assert sum(r.get("value", [0])[0] or 0 for r in ours if r.get("type") == "uint32") > 100


def test_queries_in_display_lists_match_mesa(both):
    mesa, ours = both
    assert_same_results(mesa[-4], ours[-4], "display list")
    assert ours[-4][-2]["value"][0] > 0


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
    assert_same_results(mesa[-3], ours[-3], "errors")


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
