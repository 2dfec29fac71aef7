"""Per-fragment operations (pipeline/fragment.py) and clears (Framebuffer.clear) against
real Mesa llvmpipe, pixel for pixel (colour and Z24 depth).  Expected images come from Mesa
at test time; when Mesa cannot render, these tests fail.
"""
import numpy as np

import _mesa_window_space as M
from _mesa_window_space import background, case, draw_op, random_vertices
from test_raster import assert_identical


def _layers(rng, W, H, n_layers, state, grid=None):
    """Overlapping random triangle layers drawn with the same state."""
    return [draw_op(rng, "triangles", random_vertices(rng, W, H, 12, grid), state)
            for _ in range(n_layers)]


def test_depth_funcs_and_depth_mask():
    rng = np.random.default_rng(20)
    cases = []
    for func in M.DEPTH_FUNCS:
        for mask in (True, False):
            first = draw_op(rng, "triangles", random_vertices(rng, 32, 24, 12), {"depth": [M.GL_LESS]})
            cases.append(case(32, 24, first, *_layers(rng, 32, 24, 3,
                                                      {"depth": [func], "depth_mask": mask})))
    # equal depths: the same triangles drawn twice with different colours
    for func in (M.GL_EQUAL, M.GL_LEQUAL, M.GL_LESS, M.GL_NOTEQUAL):
        v = random_vertices(rng, 32, 24, 12, 4, True)
        cases.append(case(32, 24, draw_op(rng, "triangles", v, {"depth": [M.GL_ALWAYS]}),
                          draw_op(rng, "triangles", v, {"depth": [func]})))
    assert_identical(cases, "depth")


def test_blend_every_factor_pair():
    rng = np.random.default_rng(21)
    cases = []
    for src in M.BLEND_FACTORS:
        for dst in M.BLEND_FACTORS:
            cases.append(case(16, 16, background(rng),
                              draw_op(rng, "triangles", random_vertices(rng, 16, 16, 6),
                                      {"blend": [src, dst]})))
    assert_identical(cases, "blend")


def test_alpha_test_funcs_with_ties():
    rng = np.random.default_rng(22)
    cases = []
    for func in M.DEPTH_FUNCS:
        for ref in (0.0, 0.5, 128 / 255, 1.0, float(rng.uniform())):
            smooth = draw_op(rng, "triangles", random_vertices(rng, 24, 16, 9),
                             {"alpha": [func, ref]})
            # flat triangles whose alpha equals the reference exactly
            flat = draw_op(rng, "triangles", random_vertices(rng, 24, 16, 6),
                           {"alpha": [func, ref], "flat": True})
            for c in flat["col"]:
                c[3] = ref
            cases.append(case(24, 16, smooth, flat))
    assert_identical(cases, "alpha test")


def test_scissor_and_colour_mask():
    rng = np.random.default_rng(23)
    cases = []
    for scissor in ([3, 2, 17, 11], [0, 0, 32, 24], [10, 5, 1, 1], [-4, 20, 50, 10]):
        for mask in ([1, 1, 1, 1], [1, 0, 1, 0], [0, 0, 0, 1]):
            st = {"scissor": scissor, "color_mask": mask, "depth": [M.GL_LESS]}
            cases.append(case(32, 24, background(rng),
                              *_layers(rng, 32, 24, 2, st),
                              draw_op(rng, "lines", random_vertices(rng, 32, 24, 8), st),
                              draw_op(rng, "points", random_vertices(rng, 32, 24, 8, margin=0.5),
                                      dict(st, point_size=3))))
    assert_identical(cases, "scissor / colour mask")


def test_clears_values_scissor_and_mask():
    rng = np.random.default_rng(24)
    ties = [(k + 0.5) / 255 for k in range(255)] + [float(v) for v in rng.uniform(0, 1, 61)]
    depths = [float(v) for v in rng.uniform(0, 1, 40)] + [0.0, 1.0, 0.5, 1 / 3]
    cases = []
    for i in range(0, len(ties), 4):
        for scissor, mask in ((None, [1, 1, 1, 1]), ([1, 1, 5, 2], [1, 1, 1, 1]),
                              (None, [1, 0, 1, 0]), ([0, 0, 8, 4], [1, 1, 1, 1])):
            z = depths[(i // 4) % len(depths)]
            cases.append(case(8, 4, {"op": "clear", "color": ties[i:i + 4], "depth": z,
                                     "scissor": scissor, "mask": mask}))
    # a clear of only one buffer, between draws
    cases.append(case(16, 12, background(rng, {"depth": [M.GL_ALWAYS]}),
                      {"op": "clear", "color": None, "depth": 0.25, "scissor": [2, 2, 9, 7],
                       "mask": [1, 1, 1, 1]},
                      {"op": "clear", "color": [0.2, 0.4, 0.6, 0.8], "depth": None,
                       "scissor": [5, 0, 20, 5], "mask": [0, 1, 1, 1]},
                      *_layers(rng, 16, 12, 2, {"depth": [M.GL_LESS]})))
    assert_identical(cases, "clears")
