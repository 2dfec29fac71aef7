"""Antialiased points and lines (GL_POINT_SMOOTH, GL_LINE_SMOOTH) pixel for pixel against
Mesa's llvmpipe, with the call programs of test_gl_errors.py (one Mesa subprocess for the
file): round points of sizes 1 to 12, thin, wide and sub-pixel lines at many angles, flat
and smooth colours, blending, the alpha and depth tests, line stipple, perspective,
clipping, polygon modes GL_LINE / GL_POINT, point-size attenuation, texturing, fog,
lighting (separate specular, two-sided outlines), the scissor, display lists, vertex
arrays and the smooth hints; plus the aliased paths left as they were when the enables
are off.  Then the smooth conformance scenes, held exact."""
import math

import numpy as np
import pytest

from conformance.scenes import all_scenes
from test_conformance import assert_scene_is_exact
from test_gl_errors import run_on_mesa, run_on_ours

W = H = 32
_ORTHO = [["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glOrtho", 0, W, 0, H, -1, 1],
          ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"]]
_BLEND = [["glEnable", "GL_BLEND"], ["glBlendFunc", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"]]
_POINTS = [["glEnable", "GL_POINT_SMOOTH"]]
_LINES = [["glEnable", "GL_LINE_SMOOTH"]]


def _prim(mode, vertices, colors=None, vertex="glVertex2f"):
    ops = [["glBegin", mode]]
    for i, v in enumerate(vertices):
        if colors:
            ops.append(["glColor4f", *colors[i % len(colors)]])
        ops.append([vertex, *v])
    return ops + [["glEnd"]]


def _star(n=16, r=13.0, phase=0.05):
    vs = []
    for i in range(n):
        t = i * math.pi / (n / 2) + phase
        vs += [(16, 16), (16 + (r + 1) * math.cos(t), 16 + r * math.sin(t))]
    return vs


def _short_lines(seed, count=12):
    """Lines of 0.05 to 1.2 pixels in any direction (the length ramp of the aaline quad)."""
    rng = np.random.default_rng(seed)
    vs = []
    for _ in range(count):
        x, y = rng.uniform(2, 30, 2)
        length, t = rng.uniform(0.05, 1.2), rng.uniform(0, 2 * math.pi)
        vs += [(float(x), float(y)), (float(x + length * math.cos(t)), float(y + length * math.sin(t)))]
    return vs


_TWO = [(1, 0, 0, 1), (0, 1, 0.5, 0.8)]
_SPOTS = [(5.3, 5.6), (16, 16), (25.5, 8.25), (9.75, 24.1), (20.5, 25.5)]
_TRI = [(3, 3), (29, 6), (14, 28)]
_RGB = [(1, 0, 0, 1), (0, 1, 0, 1), (0, 0, 1, 1)]
_TEXTURE = [["glBindTexture", "GL_TEXTURE_2D", 1],
            ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 4, 4, 0, "GL_RGBA", "GL_UNSIGNED_BYTE",
             {"np": np.random.default_rng(5).integers(0, 256, 64).tolist(), "dtype": "uint8"}],
            ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_NEAREST"],
            ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER", "GL_NEAREST"],
            ["glEnable", "GL_TEXTURE_2D"]]

# triangles in GL_POINT mode at three depths (ortho: d = |z_eye|), sizes attenuated
_POLY_POINT_ATT = [["glPointSize", 9], ["glPointParameterfv", "GL_POINT_DISTANCE_ATTENUATION", [1, 0.5, 0.1]],
                   ["glPolygonMode", "GL_FRONT_AND_BACK", "GL_POINT"]] + _prim(
    "GL_TRIANGLES", [(6, 6, 0), (26, 8, 0.5), (14, 26, -1.0), (20, 18, 0.9), (28, 28, 0.2), (4, 20, -0.4)], _RGB,
    "glVertex3f")

DRAWN = {}
for _size in (1, 2, 3, 4, 4.5, 5, 6, 7, 8, 10, 12):
    DRAWN[f"point_size_{_size}"] = _POINTS + [["glPointSize", _size], ["glColor4f", 1, 0.5, 0.2, 0.7]] + \
        _prim("GL_POINTS", _SPOTS)
DRAWN.update({
    # (the coverage of a point may exceed 1 inside its disc: alpha below 1 shows it)
    "point_alpha_quarter": _POINTS + [["glPointSize", 7], ["glColor4f", 0.3, 0.9, 0.6, 0.25]]
    + _prim("GL_POINTS", _SPOTS),
    "point_flat": [["glShadeModel", "GL_FLAT"]] + _POINTS + [["glPointSize", 3.5]] + _prim("GL_POINTS", _SPOTS, _TWO),
    "point_attenuated": _POINTS + [["glPointSize", 9], ["glPointParameterfv", "GL_POINT_DISTANCE_ATTENUATION",
                                                       [1, 0.5, 0.1]]]
    + _prim("GL_POINTS", [(8, 8, 0), (20, 10, 0.5), (16, 24, -1.0)], vertex="glVertex3f"),
    "point_hint_fastest": [["glHint", "GL_POINT_SMOOTH_HINT", "GL_FASTEST"]] + _POINTS + [["glPointSize", 5]]
    + _prim("GL_POINTS", _SPOTS, _TWO),
    "point_textured": _TEXTURE + _POINTS + [["glPointSize", 6], ["glTexCoord2f", 0.4, 0.6]]
    + _prim("GL_POINTS", _SPOTS),
    "line_width_1": _LINES + _prim("GL_LINES", _star(), _TWO),
    "line_width_1_5": _LINES + [["glLineWidth", 1.5]] + _prim("GL_LINES", _star(12, 12, 0.3), _TWO),
    "line_width_3_3": _LINES + [["glLineWidth", 3.3]] + _prim("GL_LINES", _star(), [(1, 1, 0, 1), (0, 0.5, 1, 0.6)]),
    "line_width_0_5": _LINES + [["glLineWidth", 0.5]] + _prim("GL_LINE_STRIP", _star(6), _TWO),
    "line_short_1": _LINES + _prim("GL_LINES", _short_lines(1), _TWO),
    "line_short_2": _LINES + [["glLineWidth", 2.5]] + _prim("GL_LINES", _short_lines(2), _TWO),
    "line_flat": [["glShadeModel", "GL_FLAT"]] + _LINES + [["glLineWidth", 1.5]] + _prim("GL_LINES", _star(), _TWO),
    "line_blend_nicest": [["glHint", "GL_LINE_SMOOTH_HINT", "GL_NICEST"], ["glClearColor", 0.2, 0.3, 0.4, 1],
                          ["glClear", "GL_COLOR_BUFFER_BIT"]] + _BLEND + _LINES
    + _prim("GL_LINES", _star(), [(1, 1, 0, 1), (0, 0.5, 1, 1)]),
    "line_strip_loop": _LINES + [["glLineWidth", 2]] + _prim("GL_LINE_LOOP", [(3, 3), (28, 5), (25, 27), (6, 20)], _RGB),
    "line_stipple": _LINES + [["glEnable", "GL_LINE_STIPPLE"], ["glLineStipple", 2, 0x33CF], ["glLineWidth", 2]]
    + _prim("GL_LINE_STRIP", [(2, 2), (30, 9), (3, 29), (28, 28)], _TWO),
    "line_textured": _TEXTURE + _LINES + [["glLineWidth", 2], ["glBegin", "GL_LINES"], ["glTexCoord2f", 0, 0],
                                          ["glVertex2f", 3, 4], ["glTexCoord2f", 1, 1], ["glVertex2f", 29, 26],
                                          ["glEnd"]],
    "alpha_test": [["glEnable", "GL_ALPHA_TEST"], ["glAlphaFunc", "GL_GREATER", 0.4]] + _LINES + _POINTS
    + [["glLineWidth", 3.3], ["glPointSize", 7]] + _prim("GL_LINES", _star(8), _TWO)
    + _prim("GL_POINTS", _SPOTS),
    "depth_test": [["glEnable", "GL_DEPTH_TEST"], ["glClear", "GL_DEPTH_BUFFER_BIT"]] + _LINES + _POINTS
    + [["glPointSize", 6], ["glLineWidth", 2]]
    + _prim("GL_TRIANGLES", [(0, 0, 0.5), (32, 0, -0.5), (16, 32, 0)], [(0.2, 0.2, 0.8, 1)], "glVertex3f")
    + _prim("GL_LINES", [(2, 16, -0.9), (30, 18, 0.9)], [(1, 0, 0, 1)], "glVertex3f")
    + _prim("GL_POINTS", [(8, 8, 0.6), (24, 8, -0.6)], [(0, 1, 0, 1)], "glVertex3f"),
    "perspective": [["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glFrustum", -1, 1, -1, 1, 1, 10],
                    ["glMatrixMode", "GL_MODELVIEW"], ["glTranslatef", 0, 0, -3], ["glRotatef", 60, 1, 0.3, 0]]
    + _LINES + _POINTS + [["glPointSize", 5], ["glLineWidth", 2.2]]
    + _prim("GL_LINE_LOOP", [(-1, -1), (1, -1), (1, 1), (-1, 1)], [(1, 0, 0, 1), (0, 1, 0, 0.5), (0, 0, 1, 1)])
    + _prim("GL_POINTS", [(-0.5, -0.5), (0.5, 0.5), (0, 0)], [(1, 1, 1, 0.7)]),
    "clipped": _LINES + _POINTS + [["glPointSize", 4], ["glLineWidth", 1.5]]
    + _prim("GL_LINES", [(-5, 3), (40, 20), (10, -4), (20, 40)], _TWO)
    + _prim("GL_POINTS", [(0.5, 10), (31.8, 20), (-0.2, 5)]),
    "polygon_mode_line": _LINES + [["glPolygonMode", "GL_FRONT_AND_BACK", "GL_LINE"]]
    + _prim("GL_TRIANGLES", _TRI, _RGB),
    "polygon_mode_point": _POINTS + [["glPointSize", 4], ["glPolygonMode", "GL_FRONT_AND_BACK", "GL_POINT"]]
    + _prim("GL_TRIANGLES", _TRI, _RGB),
    "fog": [["glEnable", "GL_FOG"], ["glFogi", "GL_FOG_MODE", "GL_LINEAR"], ["glFogf", "GL_FOG_START", -1.0],
            ["glFogf", "GL_FOG_END", 1.0], ["glFogfv", "GL_FOG_COLOR", [0.2, 0.4, 0.9, 1]]] + _LINES + _POINTS
    + [["glLineWidth", 2], ["glPointSize", 6]]
    + _prim("GL_LINES", [(2, 3, 0.9), (30, 28, -0.9)], [(1, 0, 0, 1)], "glVertex3f")
    + _prim("GL_POINTS", [(8, 20, 0.5), (24, 10, -0.5)], vertex="glVertex3f"),
    "lit_separate_specular": [["glEnable", "GL_LIGHTING"], ["glEnable", "GL_LIGHT0"],
                              ["glLightModeli", "GL_LIGHT_MODEL_COLOR_CONTROL", "GL_SEPARATE_SPECULAR_COLOR"],
                              ["glMaterialfv", "GL_FRONT_AND_BACK", "GL_SPECULAR", [1, 1, 1, 1]],
                              ["glMaterialf", "GL_FRONT_AND_BACK", "GL_SHININESS", 10],
                              ["glLightfv", "GL_LIGHT0", "GL_POSITION", [0.3, 0.2, 1, 0]]] + _LINES
    + [["glLineWidth", 2.5], ["glBegin", "GL_LINES"]]
    + [op for n, v in zip([(0, 0, 1), (0.5, 0.3, 0.8), (-0.4, 0.2, 0.9), (0.1, 0.7, 0.7)],
                          [(3, 3), (29, 25), (3, 28), (28, 4)]) for op in (["glNormal3f", *n], ["glVertex2f", *v])]
    + [["glEnd"]],
    "two_sided_outline": [["glEnable", "GL_LIGHTING"], ["glEnable", "GL_LIGHT0"],
                          ["glLightModeli", "GL_LIGHT_MODEL_TWO_SIDE", 1],
                          ["glMaterialfv", "GL_BACK", "GL_DIFFUSE", [0.1, 0.9, 0.2, 1]]] + _LINES
    + [["glPolygonMode", "GL_FRONT_AND_BACK", "GL_LINE"], ["glNormal3f", 0, 0, 1]]
    + _prim("GL_TRIANGLES", [(3, 3), (14, 28), (29, 6), (3, 3), (29, 6), (30, 30)]),
    "display_list": [["glNewList", 1, "GL_COMPILE"]] + _LINES + [["glLineWidth", 3.3]]
    + _prim("GL_LINES", _star(), _TWO) + [["glEndList"], ["glDisable", "GL_LINE_SMOOTH"], ["glCallList", 1]],
    "scissor": [["glEnable", "GL_SCISSOR_TEST"], ["glScissor", 5, 7, 18, 15]] + _LINES + _POINTS
    + [["glLineWidth", 3.3], ["glPointSize", 12]] + _prim("GL_LINES", _star(), _TWO) + _prim("GL_POINTS", _SPOTS),
    "vertex_array": _LINES + [["glEnableClientState", "GL_VERTEX_ARRAY"],
                              ["glVertexPointer", 2, "GL_FLOAT", 0,
                               {"np": [float(c) for p in _star() for c in p], "dtype": "float32"}],
                              ["glDrawArrays", "GL_LINES", 0, 32]],
    # point sprites: quads of the unrounded size, coordinates replaced with GL_COORD_REPLACE
    **{f"sprite_size_{size}": [["glEnable", "GL_POINT_SPRITE"], ["glPointSize", size]] + _prim("GL_POINTS", _SPOTS, _TWO)
       for size in (1, 2.5, 4, 7.3, 10)},
    **{f"sprite_replace_{size}": _TEXTURE + [["glEnable", "GL_POINT_SPRITE"],
                                             ["glTexEnvi", "GL_POINT_SPRITE", "GL_COORD_REPLACE", 1],
                                             ["glPointSize", size]] + _prim("GL_POINTS", _SPOTS)
       for size in (2.5, 4, 7.3, 10)},
    "sprite_origin_lower_left": _TEXTURE + [["glEnable", "GL_POINT_SPRITE"],
                                            ["glPointParameteri", "GL_POINT_SPRITE_COORD_ORIGIN", "GL_LOWER_LEFT"],
                                            ["glTexEnvi", "GL_POINT_SPRITE", "GL_COORD_REPLACE", 1],
                                            ["glPointSize", 8]] + _prim("GL_POINTS", _SPOTS),
    "sprite_over_smooth_linear": _TEXTURE + [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER", "GL_LINEAR"]]
    + _POINTS + [["glEnable", "GL_POINT_SPRITE"], ["glTexEnvi", "GL_POINT_SPRITE", "GL_COORD_REPLACE", 1],
                 ["glPointSize", 9]] + _prim("GL_POINTS", _SPOTS),
    "sprite_perspective": _TEXTURE + [["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"],
                                      ["glFrustum", -1, 1, -1, 1, 1, 10], ["glMatrixMode", "GL_MODELVIEW"],
                                      ["glEnable", "GL_POINT_SPRITE"],
                                      ["glTexEnvi", "GL_POINT_SPRITE", "GL_COORD_REPLACE", 1], ["glPointSize", 7]]
    + _prim("GL_POINTS", [(-1, -1, -3), (0.5, 0.2, -2), (2, 1.5, -6)], vertex="glVertex3f"),
    "sprite_without_replace": _TEXTURE + [["glEnable", "GL_POINT_SPRITE"], ["glPointSize", 5],
                                          ["glTexCoord2f", 0.6, 0.3]] + _prim("GL_POINTS", _SPOTS),
    # glPolygonMode(GL_POINT) with point parameters: the vertices' attenuated sizes (the
    # vertex stage's, clip-made vertices interpolate them), clamped, each kind of point
    **{f"polygon_point_attenuated_{kind}": ops + _POLY_POINT_ATT for kind, ops in (
        ("aliased", []), ("smooth", _POINTS), ("sprite", [["glEnable", "GL_POINT_SPRITE"]]),
        ("sprite_replace", _TEXTURE + [["glEnable", "GL_POINT_SPRITE"],
                                       ["glTexEnvi", "GL_POINT_SPRITE", "GL_COORD_REPLACE", 1]]))},
    "polygon_point_size_limits": [["glPointParameterf", "GL_POINT_SIZE_MIN", 3.5],
                                  ["glPointParameterf", "GL_POINT_SIZE_MAX", 6.0],
                                  ["glPointParameterf", "GL_POINT_FADE_THRESHOLD_SIZE", 5.0]] + _POLY_POINT_ATT,
    "polygon_point_clipped": [["glPointSize", 7], ["glPointParameterfv", "GL_POINT_DISTANCE_ATTENUATION", [0.5, 0.2, 0.05]],
                              ["glPolygonMode", "GL_FRONT_AND_BACK", "GL_POINT"]]
    + _prim("GL_TRIANGLES", [(-6, 4, 2.0), (40, 12, -3.0), (12, 26, 0.5)], _RGB, "glVertex3f"),
    "polygon_point_back_line_front": [["glPointSize", 6], ["glPointParameterfv", "GL_POINT_DISTANCE_ATTENUATION", [1, 0.3, 0]],
                                      ["glPolygonMode", "GL_BACK", "GL_POINT"], ["glPolygonMode", "GL_FRONT", "GL_LINE"]]
    + _prim("GL_QUADS", [(3, 3, 0.5), (14, 3, -0.5), (14, 14, 0.9), (3, 14, 0), (28, 18, 0.3), (18, 18, -0.7),
                         (18, 29, 0.9), (28, 29, 0)], _RGB, "glVertex3f"),
    "polygon_point_list_array": [["glPointSize", 8], ["glPointParameterfv", "GL_POINT_DISTANCE_ATTENUATION", [0.2, 0.4, 0]],
                                 ["glPolygonMode", "GL_FRONT_AND_BACK", "GL_POINT"], ["glNewList", 1, "GL_COMPILE"]]
    + _prim("GL_TRIANGLE_FAN", [(16, 16, 0), (28, 10, 1), (24, 26, 2), (8, 28, 0.5)], _TWO, "glVertex3f")
    + [["glEndList"], ["glCallList", 1], ["glEnableClientState", "GL_VERTEX_ARRAY"],
       ["glVertexPointer", 3, "GL_FLOAT", 0, {"np": [2, 2, 1.5, 10, 3, 0, 5, 10, 2.5], "dtype": "float32"}],
       ["glDrawArrays", "GL_TRIANGLES", 0, 3]],
    # the enables off again: the aliased paths
    "aliased_after_disable": _LINES + _POINTS + [["glDisable", "GL_LINE_SMOOTH"], ["glDisable", "GL_POINT_SMOOTH"],
                                                 ["glPointSize", 5], ["glLineWidth", 2]]
    + _prim("GL_LINES", _star(8), _TWO) + _prim("GL_POINTS", _SPOTS),
})


def _program(ops):
    return {"size": [W, H], "ops": _ORTHO + ops + [["?err"], ["?pixels"]]}


@pytest.fixture(scope="module")
def both():
    programs = [_program(ops) for ops in DRAWN.values()]
    return dict(zip(DRAWN, zip(run_on_mesa(programs), run_on_ours(programs))))


def _pixels(records):
    return np.array(records[-1]["pixels"], np.int32).reshape(H, W, 4)


@pytest.mark.parametrize("name", list(DRAWN))
def test_drawn_matches_mesa(both, name):
    """No exception or GL error, and exactly Mesa's pixels."""
    mesa, ours = both[name]
    assert not [r for r in ours if "exc" in r], [r for r in ours if "exc" in r]
    assert ours[-2] == mesa[-2] == {"err": 0}
    m, o = _pixels(mesa), _pixels(ours)
    bad = np.argwhere((m != o).any(axis=2))[:, ::-1]
    assert not len(bad), f"{name}: {len(bad)} pixels differ, e.g. (x, y) {bad[:6].tolist()}: " \
                         f"Mesa {[m[y, x].tolist() for x, y in bad[:3]]}, ours {[o[y, x].tolist() for x, y in bad[:3]]}"


def test_smooth_differs_from_aliased(both):
    """The comparisons are not vacuous: Mesa's smooth lines have partly covered pixels
    (alpha strictly between 0 and the colour's), its smooth points alphas above the
    colour's inside the disc (alpha 0.7: 178) and no pixel at the corners of their
    squares, which its aliased ones have not."""
    smooth = _pixels(both["line_width_3_3"][0])[..., 3]
    assert ((smooth > 0) & (smooth < 150)).sum() > 50
    point = _pixels(both["point_size_12"][0])[..., 3]
    assert (point > 178).sum() > 8
    assert point[10, 10] == 0 and point[15, 15] == 255     # (the point at (16, 16), radius 6)
    aliased = _pixels(both["aliased_after_disable"][0])[..., 3]
    assert aliased[aliased > 0].min() >= 204


@pytest.mark.parametrize("name", [n for n, s in all_scenes().items() if s.family == "smooth"])
def test_smooth_scene_is_exact(name):
    """conformance/scenes/smooth.py: every byte and the coverage of llvmpipe's image."""
    assert_scene_is_exact(name)


# glTexEnv / glGetTexEnv of GL_POINT_SPRITE, glIsEnabled and GL_POINT_BIT: Mesa's errors and values
_SPRITE_STATE = [["glTexEnvi", "GL_POINT_SPRITE", "GL_COORD_REPLACE", 1], ["?err"],
                 ["=glGetTexEnviv", "GL_POINT_SPRITE", "GL_COORD_REPLACE"],
                 ["glTexEnvi", "GL_POINT_SPRITE", "GL_COORD_REPLACE", 2], ["?err"],
                 ["glTexEnvi", "GL_POINT_SPRITE", "GL_TEXTURE_ENV_MODE", "GL_REPLACE"], ["?err"],
                 ["=glGetTexEnviv", "GL_POINT_SPRITE", "GL_COORD_REPLACE"], ["?err"],
                 ["glEnable", "GL_POINT_SPRITE"], ["?err"], ["=glIsEnabled", "GL_POINT_SPRITE"],
                 ["glPushAttrib", "GL_POINT_BIT"], ["glDisable", "GL_POINT_SPRITE"],
                 ["glTexEnvi", "GL_POINT_SPRITE", "GL_COORD_REPLACE", 0],
                 ["=glGetTexEnviv", "GL_POINT_SPRITE", "GL_COORD_REPLACE"], ["=glIsEnabled", "GL_POINT_SPRITE"],
                 ["glPopAttrib"], ["?err"], ["=glIsEnabled", "GL_POINT_SPRITE"],
                 ["=glGetTexEnviv", "GL_POINT_SPRITE", "GL_COORD_REPLACE"],
                 ["=glIsEnabled", "GL_POINT_SMOOTH"], ["glEnable", "GL_POINT_SMOOTH"],
                 ["=glIsEnabled", "GL_POINT_SMOOTH"], ["?err"]]


def test_sprite_state_matches_mesa():
    mesa, ours = (r[0] for r in (run_on_mesa([{"size": [4, 4], "ops": _SPRITE_STATE}]),
                                 run_on_ours([{"size": [4, 4], "ops": _SPRITE_STATE}])))
    assert not [r for r in ours if "exc" in r], [r for r in ours if "exc" in r]
    assert [r.get("err") for r in mesa] == [r.get("err") for r in ours]
    assert [r.get("value") for r in mesa] == [r.get("value") for r in ours]
    assert {r["err"] for r in mesa if "err" in r} == {0, 0x0500, 0x0501}    # not vacuous


def test_sprite_coordinates_are_replaced(both):
    """Mesa's sprites with GL_COORD_REPLACE show several texels each, without it one."""
    replaced = _pixels(both["sprite_replace_10"][0])[11:21, 11:21]
    plain = _pixels(both["sprite_without_replace"][0])[13:18, 13:18]
    assert len(np.unique(replaced.reshape(-1, 4), axis=0)) >= 4
    assert len(np.unique(plain.reshape(-1, 4), axis=0)) == 1
