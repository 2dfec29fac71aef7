"""Selection and feedback modes against Mesa (llvmpipe through PyOpenGL on OSMesa).

Every case is a call program (tests/test_gl_errors.py's interpreter) run on Mesa and on
pyfixedgl; what glRenderMode returns (PyOpenGL's GLSelectRecord lists and feedback token
tuples, with each number's type), the buffers GL wrote, GL errors and the selection state
queries must be identical: hit depths as the exact integers of the buffer, feedback values
as the exact float32s.  Scenes: the Red Book's select.c, picksquare.c, pickdepth.c and
feedback.c, each primitive mode, clipping, culling, polygon modes, two-sided lighting,
depth ranges, display lists, vertex arrays, raster positions and pixel rectangles,
buffer overflow, the errors, and seeded random scenes.
"""
import math

import numpy as np
import pytest

from test_gl_errors import run_on_mesa, run_on_ours

W, H = 64, 48
END = [["~glRenderMode", "GL_RENDER"], ["?err"]]
STATE = [["=glGetIntegerv", q] for q in ("GL_RENDER_MODE", "GL_NAME_STACK_DEPTH", "GL_MAX_NAME_STACK_DEPTH",
                                         "GL_SELECTION_BUFFER_SIZE", "GL_FEEDBACK_BUFFER_SIZE",
                                         "GL_FEEDBACK_BUFFER_TYPE")] + [["?err"]]


def prim(mode, verts, colors=None):
    ops = [["glBegin", mode]]
    for i, v in enumerate(verts):
        if colors is not None:
            ops.append(["glColor4f", *colors[i % len(colors)]])
        ops.append(["glVertex%df" % len(v), *v])
    return ops + [["glEnd"]]


def ring(n, r=0.5, z=0.0, cx=0.0, cy=0.0):
    return [(cx + r * math.cos(2 * math.pi * i / n), cy + r * math.sin(2 * math.pi * i / n), z) for i in range(n)]


def rect(x0, y0, x1, y1, z):
    return prim("GL_QUADS", [(x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)])


def select(ops, size=256):
    return [["=glSelectBuffer", size], ["=glRenderMode", "GL_SELECT"], ["glInitNames"]] + ops + END + [["?buffer"]]


def feedback(ops, type_="GL_3D_COLOR", size=2048):
    return [["=glFeedbackBuffer", size, type_], ["=glRenderMode", "GL_FEEDBACK"]] + ops + END + [["?buffer"]]


def ortho(l, r, b, t, n, f, pick=None):
    ops = [["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"]]
    if pick:
        ops.append(["gluPickMatrix", *pick, [0, 0, W, H]])
    return ops + [["glOrtho", l, r, b, t, n, f], ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"]]


def perspective(pick=None):
    ops = [["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"]]
    if pick:
        ops.append(["gluPickMatrix", *pick, [0, 0, W, H]])
    return ops + [["glFrustum", -1, 1, -0.75, 0.75, 1, 10], ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"]]


# ----------------------------------------------------------------------------- selection
def _select_c():
    """Red Book select.c: names 1-3 for triangles in and out of the view volume."""
    tri = lambda x1, y1, x2, y2, x3, y3, z: prim("GL_TRIANGLES", [(x1, y1, z), (x2, y2, z), (x3, y3, z)])
    return select([["glPushName", 0]] + ortho(0, 5, 0, 5, 0, 10)
                  + [["glLoadName", 1]] + tri(2, 2, 3, 2, 2.5, 3, -5)
                  + [["glLoadName", 2]] + tri(2, 7, 3, 7, 2.5, 8, -5)
                  + [["glLoadName", 3]] + tri(2, 2, 3, 2, 2.5, 3, 0) + tri(2, 2, 3, 2, 2.5, 3, -10))


def _picksquare(x, y):
    """Red Book picksquare.c: a 3x3 grid, names row then column, picked at (x, y)."""
    ops = [["glPushName", 0]] + ortho(0, 3, 0, 3, -1, 1, pick=(x, y, 5, 5))
    for i in range(3):
        ops.append(["glLoadName", i])
        for j in range(3):
            ops += [["glPushName", j]] + rect(i, j, i + 1, j + 1, 0) + [["glPopName"]]
    return select(ops)


def _pickdepth(x, y):
    """Red Book pickdepth.c: three overlapping rectangles at depths 0, -1, -2."""
    ops = ortho(0, 8, 0, 8, -0.5, 2.5, pick=(x, y, 5, 5))
    for name, (x0, y0, x1, y1, z) in enumerate(((2, 0, 6, 4, 0), (3, 2, 7, 6, -1), (0, 2, 4, 6, -2)), 1):
        ops += [["glLoadName", name]] + rect(x0, y0, x1, y1, z)
    return select([["glPushName", 0]] + ops)


SELECT_CASES = {
    "select_c": _select_c(),
    "picksquare_centre": _picksquare(W / 2, H / 2),
    "picksquare_corner": _picksquare(3, 3),
    "picksquare_edge": _picksquare(W / 3, H / 3),
    "picksquare_miss": _picksquare(-20, -20),
    "pickdepth_overlap": _pickdepth(30, 24),
    "pickdepth_two": _pickdepth(20, 12),
    "pickdepth_one": _pickdepth(5, 5),
    "z_extremes_and_far_plane": select([["glPushName", 1]] + prim("GL_POINTS", [(0, 0, 1.0)]) + [["glLoadName", 2]]
                                       + prim("GL_POINTS", [(0, 0, -1.0)]) + [["glLoadName", 3]]
                                       + prim("GL_TRIANGLES", [(-.5, -.5, .3), (.5, -.5, -1), (0, .5, .9)])
                                       + [["glLoadName", 4]] + prim("GL_LINES", [(-.5, 0, 0.999999), (.5, 0, 0.25)])),
    "depth_range": select([["glDepthRange", 0.2, 0.7], ["glPushName", 1]]
                          + prim("GL_TRIANGLES", [(-.5, -.5, .3), (.5, -.5, -.7), (0, .5, .9)])
                          + [["glDepthRange", 1.0, 0.0], ["glLoadName", 2]]
                          + prim("GL_TRIANGLES", [(-.5, -.5, .3), (.5, -.5, -.7), (0, .5, .9)])),
    "clipped_perspective": select(perspective() + [["glPushName", 1]]
                                  + prim("GL_TRIANGLES", [(-0.5, -0.2, -0.5), (0.6, 0.1, -3.0), (0.0, 0.4, -12.0)])
                                  + [["glLoadName", 2]] + prim("GL_LINE_STRIP", [(-3, 0, -2), (0.2, 0.1, -2.5), (0.1, 5, -2)])
                                  + [["glLoadName", 3]] + prim("GL_POINTS", [(0.1, 0.1, -0.5), (0.1, 0.1, -11), (3, 0, -2)])
                                  + [["glLoadName", 4]] + prim("GL_POINTS", [(0.1, 0.1, -0.5), (0.2, 0.1, -2)])
                                  + [["glLoadName", 5]] + prim("GL_QUADS", [(-2, -2, -0.9), (2, -2, -0.9), (2, 2, -11), (-2, 2, -11)])),
    "wholly_outside": select([["glPushName", 1]] + prim("GL_TRIANGLES", [(2, 2, 0), (3, 2, 0), (2, 3, 0)])
                             + prim("GL_LINES", [(-2, 2, 0), (-2, -2, 0)]) + [["glLoadName", 2]]
                             + prim("GL_TRIANGLES", [(-2, -2, 0), (3, -2, 0), (0, 3, 0)])),
    "culling": select([["glEnable", "GL_CULL_FACE"], ["glPushName", 1]] + prim("GL_TRIANGLES", ring(3)[::-1])
                      + [["glLoadName", 2]] + prim("GL_TRIANGLES", ring(3))
                      + [["glCullFace", "GL_FRONT"], ["glLoadName", 3]] + prim("GL_TRIANGLES", ring(3))
                      + [["glFrontFace", "GL_CW"], ["glLoadName", 4]] + prim("GL_TRIANGLES", ring(3))
                      + [["glCullFace", "GL_FRONT_AND_BACK"], ["glLoadName", 5]] + prim("GL_POLYGON", ring(5))
                      + [["glLoadName", 6]] + prim("GL_LINES", ring(2)) + prim("GL_POINTS", ring(1))),
    "polygon_modes": select([["glPolygonMode", "GL_FRONT", "GL_LINE"], ["glPushName", 1]]
                            + prim("GL_POLYGON", ring(5, z=0.5)) + [["glLoadName", 2]]
                            + [["glPolygonMode", "GL_BACK", "GL_POINT"]] + prim("GL_QUADS", ring(4, z=-0.5)[::-1])
                            + [["glLoadName", 3], ["glEnable", "GL_CULL_FACE"]] + prim("GL_QUADS", ring(4, z=-0.5)[::-1])),
    "name_stack_nesting": select([["glPushName", 10], ["glPushName", 20], ["glPushName", 4294967295]]
                                 + prim("GL_POINTS", [(0, 0, 0.5)]) + [["glPopName"]]
                                 + prim("GL_POINTS", [(0, 0, -0.5)]) + [["glPopName"], ["glLoadName", 11]]
                                 + prim("GL_POINTS", [(0, 0, 0)]) + [["glInitNames"]]
                                 + prim("GL_POINTS", [(0, 0, 0.25)]) + [["glPushName", 5], ["glInitNames"],
                                                                        ["glPushName", 6]]),
    "hit_without_names_change": select(prim("GL_POINTS", [(0, 0, 0.5)])),
    "no_hit_no_record": select([["glPushName", 1], ["glPushName", 2], ["glPopName"], ["glLoadName", 3]]),
    "batches_split_by_names": select([["glPushName", 1]] + prim("GL_TRIANGLES", ring(3, z=0.1))
                                     + [["glLoadName", 2]] + prim("GL_TRIANGLES", ring(3, z=0.2))
                                     + prim("GL_TRIANGLES", ring(3, z=-0.3)) + [["glLoadName", 3]]
                                     + prim("GL_QUADS", ring(4, z=0.6)) + prim("GL_QUADS", ring(4, z=0.7))),
    "display_list_names": [["glNewList", 1, "GL_COMPILE"], ["glLoadName", 7]] + prim("GL_POINTS", [(0, 0, 0.5)])
    + [["glPushName", 8]] + prim("GL_TRIANGLES", ring(3, z=-0.25)) + [["glPopName"], ["glEndList"], ["?err"]]
    + select([["glPushName", 1], ["glCallList", 1], ["glLoadName", 2], ["glCallList", 1]]),
    "display_list_render_mode_not_compiled": [["=glSelectBuffer", 64], ["glNewList", 1, "GL_COMPILE"],
                                              ["=glRenderMode", "GL_SELECT"], ["glEndList"]] + STATE
    + [["glInitNames"], ["glPushName", 3], ["glCallList", 1]] + prim("GL_POINTS", [(0, 0, 0)]) + END + STATE,
    "vertex_arrays": select([["glPushName", 1], ["glEnableClientState", "GL_VERTEX_ARRAY"],
                             ["glVertexPointer", 3, "GL_FLOAT", 0,
                              {"np": [-.5, -.5, .2, .5, -.5, -.4, .5, .5, .6, -.5, .5, .9]}],
                             ["glDrawArrays", "GL_QUADS", 0, 4], ["glLoadName", 2],
                             ["glDrawElements", "GL_TRIANGLES", 3, "GL_UNSIGNED_INT", {"np": [0, 1, 2], "dtype": "uint32"}],
                             ["glLoadName", 3], ["glDrawArrays", "GL_LINE_LOOP", 1, 3]]),
    "raster_positions": select([["glPushName", 1], ["glRasterPos3f", 0.1, 0.1, 0.5], ["glLoadName", 2],
                                ["glRasterPos3f", 3, 0.1, 0.5], ["glLoadName", 3], ["glWindowPos3f", 3, 4, 0.25],
                                ["glLoadName", 4], ["glBitmap", 8, 8, 0, 0, 1, 1, {"np": [255] * 8, "dtype": "uint8"}],
                                ["glDrawPixels", 1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE", {"np": [255] * 4, "dtype": "uint8"}],
                                ["glCopyPixels", 0, 0, 2, 2, "GL_COLOR"],
                ["glLoadName", 5], ["glRasterPos2f", 0.5, 0.5], ["glRasterPos2f", -0.5, 0.25]]),
    "overflow_partial_record": [["=glSelectBuffer", 6], ["=glRenderMode", "GL_SELECT"], ["glInitNames"],
                                ["glPushName", 1]] + prim("GL_POINTS", [(0, 0, 0)]) + [["glPushName", 2]]
    + prim("GL_POINTS", [(0, 0, 0.5)]) + END + [["?buffer"]] + STATE,
    "ctypes_buffer": [["=glSelectBuffer", 32, {"ct": "GLuint", "v": [0] * 32}], ["=glRenderMode", "GL_SELECT"],
                      ["glInitNames"], ["glPushName", 5]] + prim("GL_POINTS", [(0, 0, 0.5)]) + END + [["?buffer"]],
    "overflow_exact_fit": [["=glSelectBuffer", 4], ["=glRenderMode", "GL_SELECT"], ["glInitNames"],
                           ["glPushName", 1]] + prim("GL_POINTS", [(0, 0, 0)]) + END + [["?buffer"]],
    "select_again_while_selecting": [["=glSelectBuffer", 64], ["=glRenderMode", "GL_SELECT"], ["glInitNames"],
                                     ["glPushName", 1]] + prim("GL_POINTS", [(0, 0, 0)])
    + [["~glRenderMode", "GL_SELECT"]] + STATE + prim("GL_POINTS", [(0, 0, 0)]) + END + STATE,
}


# ----------------------------------------------------------------------------- feedback
def _feedback_c():
    """Red Book feedback.c: a lit line strip, points, pass-through markers."""
    geom = (prim("GL_LINE_STRIP", [(30, 30, 0), (50, 60, 0), (70, 40, 0)]) + [["glPassThrough", 1.0]]
            + prim("GL_POINTS", [(-100, -100, -100)]) + [["glPassThrough", 2.0]]
            + prim("GL_POINTS", [(50, 60, 0)]))
    return (ortho(0, 100, 0, 100, 0, 1) + [["glEnable", "GL_LIGHTING"], ["glEnable", "GL_LIGHT0"]]
            + feedback(geom, "GL_3D_COLOR", 1024))


MODES = ("GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES", "GL_TRIANGLE_STRIP",
         "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON")
COLORS = [(1, 0, 0, 1), (0, 1, 0, 0.5), (0, 0, 1, 1), (1, 1, 0, 0.25), (2.0, -1.0, 0.5, 1.5)]

FEEDBACK_CASES = {"feedback_c": _feedback_c()}
for _mode in MODES:
    _m = _mode[3:].lower()
    FEEDBACK_CASES["mode_" + _m] = feedback(prim(_mode, ring(8, z=0.3), COLORS))
    FEEDBACK_CASES["line_mode_" + _m] = feedback([["glPolygonMode", "GL_FRONT_AND_BACK", "GL_LINE"]]
                                                 + prim(_mode, ring(8, z=-0.3)), "GL_2D")
    FEEDBACK_CASES["point_mode_" + _m] = feedback([["glPolygonMode", "GL_FRONT_AND_BACK", "GL_POINT"]]
                                                  + prim(_mode, ring(8)), "GL_3D")
    FEEDBACK_CASES["clipped_" + _m] = feedback(prim(_mode, ring(7, r=1.3, z=0.2, cx=0.4)), "GL_3D")
    FEEDBACK_CASES["clipped_line_mode_" + _m] = feedback([["glPolygonMode", "GL_FRONT_AND_BACK", "GL_LINE"]]
                                                         + prim(_mode, ring(7, r=1.3, cx=-0.4)), "GL_2D")
for _t in ("GL_2D", "GL_3D", "GL_3D_COLOR", "GL_3D_COLOR_TEXTURE", "GL_4D_COLOR_TEXTURE"):
    FEEDBACK_CASES["type_" + _t[3:].lower()] = (
        perspective() + [["glTexCoord2f", 0.1, 0.2]]
        + feedback(prim("GL_TRIANGLES", [(-0.5, -0.2, -1.5), (0.6, 0.1, -3.0), (0.0, 0.4, -12.0)], COLORS)
                   + prim("GL_LINES", [(-0.5, -0.2, -1.5), (0.6, 0.1, -3.0)]) + prim("GL_POINTS", [(0.1, 0.2, -2.5)]),
                   _t))
FEEDBACK_CASES.update({
    # flat shading: every vertex keeps its colour (no flat-shading stage); clipped flat
    # primitives only by position (Mesa leaves the new vertices' colours uninitialised)
    "flat_colors": feedback([["glShadeModel", "GL_FLAT"]] + prim("GL_TRIANGLES", ring(3), COLORS)
                            + prim("GL_QUADS", ring(4), COLORS) + prim("GL_LINE_STRIP", ring(4), COLORS)),
    "flat_clipped": feedback([["glShadeModel", "GL_FLAT"]] + prim("GL_QUADS", ring(4, r=1.2, cx=0.5), COLORS)
                             + prim("GL_LINE_STRIP", ring(4, r=1.2, cx=-0.5), COLORS), "GL_3D"),
    "culling_and_two_sided_lighting": [["glEnable", "GL_LIGHTING"], ["glEnable", "GL_LIGHT0"],
                                       ["glLightModeli", "GL_LIGHT_MODEL_TWO_SIDE", 1],
                                       ["glMaterialfv", "GL_BACK", "GL_DIFFUSE", [0.1, 0.9, 0.3, 0.7]],
                                       ["glNormal3f", 0.3, 0.4, 0.866]]
    + feedback(prim("GL_TRIANGLES", ring(3)) + prim("GL_TRIANGLES", ring(3)[::-1])
               + [["glEnable", "GL_CULL_FACE"]] + prim("GL_QUADS", ring(4)) + prim("GL_QUADS", ring(4)[::-1])
               + [["glCullFace", "GL_FRONT"], ["glPolygonMode", "GL_BACK", "GL_LINE"]] + prim("GL_POLYGON", ring(5)[::-1])),
    "pixel_tokens": [["glColor4f", 0.25, 0.5, 0.75, 1.0], ["glTexCoord2f", 0.5, 0.25]] + perspective()
    + feedback([["glPassThrough", 3.5], ["glRasterPos3f", 0.1, 0.2, -2.0],
                ["glBitmap", 8, 8, 0, 0, 3, 4, {"np": [255] * 8, "dtype": "uint8"}],
                ["glDrawPixels", 1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE", {"np": [255, 0, 0, 255], "dtype": "uint8"}],
                ["glBitmap", 0, 0, 0, 0, -1.5, 2.25, None], ["glRasterPos3f", 30, 0.2, -2.0],
                ["glBitmap", 8, 8, 0, 0, 3, 4, {"np": [255] * 8, "dtype": "uint8"}], ["glWindowPos3f", 5, 6, 0.5],
                ["glBitmap", 0, 0, 0, 0, 1, 1, None], ["glCopyPixels", 0, 0, 2, 2, "GL_COLOR"],
                ["glCopyPixels", 0, 0, 0, 2, "GL_COLOR"], ["glCopyPixels", 1, 1, 3, 3, "GL_STENCIL"],
                ["glCopyPixels", 1, 1, 3, 3, "GL_DEPTH"], ["glPassThrough", -1]], "GL_4D_COLOR_TEXTURE")
    + [["=glGetFloatv", "GL_CURRENT_RASTER_POSITION"]],
    "texture_matrix": [["glMatrixMode", "GL_TEXTURE"], ["glScalef", 2, 0.5, 4], ["glMatrixMode", "GL_MODELVIEW"],
                       ["glTexCoord2f", 0.25, 0.5]] + feedback(prim("GL_POINTS", [(0, 0, 0)]), "GL_3D_COLOR_TEXTURE"),
    "overflow": feedback(prim("GL_TRIANGLES", ring(3)), "GL_2D", 5) + STATE,
    "ctypes_buffer_feedback": [["=glFeedbackBuffer", 16, "GL_3D", {"ct": "GLfloat", "v": [0] * 16}],
                               ["=glRenderMode", "GL_FEEDBACK"]] + prim("GL_LINES", ring(2, z=0.5)) + END + [["?buffer"]],
    "exact_fit": feedback(prim("GL_TRIANGLES", ring(3)), "GL_2D", 8),
    "display_list_pass_through": [["glNewList", 1, "GL_COMPILE"], ["glPassThrough", 9.0]] + prim("GL_POINTS", [(0, 0, 0)])
    + [["glEndList"]] + feedback([["glCallList", 1], ["glPassThrough", 10.0]], "GL_2D"),
})


# ----------------------------------------------------------------------------- errors
ERROR_CASES = {
    "names_outside_select_ignored": [["glPushName", 1], ["?err"], ["glLoadName", 1], ["?err"], ["glPopName"], ["?err"],
                                     ["glInitNames"], ["?err"], ["glPassThrough", 1.0], ["?err"]] + STATE,
    "name_stack_errors": [["=glSelectBuffer", 16], ["=glRenderMode", "GL_SELECT"], ["glLoadName", 1], ["?err"],
                          ["glPopName"], ["?err"]] + [["glPushName", k] for k in range(64)] + STATE
    + [["glPushName", 99], ["?err"]] + STATE + [["glLoadName", 5], ["?err"], ["glPopName"], ["?err"]] + STATE
    + [["=glRenderMode", "GL_RENDER"]] + STATE,
    "buffer_errors": [["=glSelectBuffer", -1], ["?err"], ["=glSelectBuffer", 8], ["=glRenderMode", "GL_SELECT"],
                      ["=glSelectBuffer", 4], ["?err"]] + STATE + [["~glRenderMode", "GL_RENDER"]]
    + [["=glFeedbackBuffer", 8, 0x1234], ["?err"], ["=glFeedbackBuffer", -1, "GL_2D"], ["?err"]] + STATE
    + [["=glFeedbackBuffer", 8, "GL_3D"], ["=glRenderMode", "GL_FEEDBACK"], ["=glFeedbackBuffer", 4, "GL_2D"],
       ["?err"]] + STATE + [["~glRenderMode", "GL_RENDER"]] + STATE,
    # (glRenderMode(GL_SELECT) without a select buffer fails but enters select mode on Mesa;
    # leaving it again makes PyOpenGL read a select buffer it keeps per context pointer,
    # which a later context may or may not share with an earlier one: the case ends there)
    "render_mode_errors": [["=glRenderMode", 0x1234], ["?err"]] + STATE
    + [["=glRenderMode", "GL_SELECT"], ["?err"]] + STATE,
    "render_mode_errors_feedback": [["=glRenderMode", "GL_FEEDBACK"], ["?err"]] + STATE
    + [["~glRenderMode", "GL_RENDER"], ["?err"]]
    + [["=glSelectBuffer", 8], ["=glRenderMode", "GL_SELECT"], ["~glRenderMode", 0x1234], ["?err"]] + STATE,
    "inside_begin_end": [["=glSelectBuffer", 8], ["=glRenderMode", "GL_SELECT"], ["glInitNames"], ["glPushName", 1]]
    + [["glBegin", "GL_POINTS"]] + [[op, *a] for op, *a in (("glPushName", 2), ("glLoadName", 3), ("glPopName",),
                                                             ("glInitNames",), ("glPassThrough", 1.0))]
    + [["glVertex2f", 0, 0], ["glEnd"], ["?err"]] + STATE
    + [["glBegin", "GL_POINTS"], ["=glSelectBuffer", 4], ["glEnd"], ["?err"], ["glBegin", "GL_POINTS"],
       ["=glRenderMode", "GL_RENDER"], ["glEnd"], ["?err"], ["glBegin", "GL_POINTS"],
       ["=glFeedbackBuffer", 4, "GL_2D"], ["glEnd"], ["?err"]] + STATE + END,
}


# ----------------------------------------------------------------------------- random scenes
def _random_scene(seed):
    rng = np.random.default_rng(seed)
    r = lambda *a: [round(float(v), 4) for v in rng.uniform(*a)]
    ops = [["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"]]
    if rng.random() < 0.5:
        ops.append(["gluPickMatrix", *r(0, W, 1), *r(0, H, 1), *r(2, 30, 2), [0, 0, W, H]])
    if rng.random() < 0.6:
        ops.append(["glFrustum", -1, 1, -0.75, 0.75, 1, 6])
        z0 = -3.0
    else:
        ops.append(["glOrtho", -1.5, 1.5, -1, 1, -2, 2])
        z0 = 0.0
    ops += [["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"], ["glTranslatef", 0, 0, z0],
            ["glRotatef", *r(-180, 180, 1), *r(-1, 1, 3)]]
    if rng.random() < 0.3:
        ops.append(["glDepthRange", *r(0, 1, 2)])
    if rng.random() < 0.4:
        ops += [["glEnable", "GL_CULL_FACE"], ["glCullFace", ["GL_BACK", "GL_FRONT"][int(rng.integers(2))]]]
    if rng.random() < 0.3:
        pm = ["GL_FILL", "GL_LINE", "GL_POINT"]
        ops.append(["glPolygonMode", "GL_FRONT", pm[int(rng.integers(3))]])
        ops.append(["glPolygonMode", "GL_BACK", pm[int(rng.integers(3))]])
    if rng.random() < 0.3:
        ops.append(["glShadeModel", "GL_FLAT"])
    body = []
    depth = 0
    for _ in range(int(rng.integers(3, 9))):
        k = rng.random()
        if k < 0.3 and depth < 5:
            body.append(["glPushName", int(rng.integers(0, 2 ** 32))])
            depth += 1
        elif k < 0.45 and depth:
            body.append(["glPopName"])
            depth -= 1
        elif k < 0.6 and depth:
            body.append(["glLoadName", int(rng.integers(0, 1000))])
        mode = MODES[int(rng.integers(len(MODES)))]
        n = int(rng.integers(1, 9))
        verts = [tuple(r(-1.6, 1.6, 3)) for _ in range(n)]
        cols = [tuple(r(0, 1, 4)) for _ in range(n)]
        body += prim(mode, verts, cols)
    types = ("GL_2D", "GL_3D", "GL_3D_COLOR", "GL_4D_COLOR_TEXTURE")
    if ["glShadeModel", "GL_FLAT"] in ops:
        # Mesa's clipper leaves the colours of the vertices it makes uninitialised when
        # shading is flat (pipeline/select.py): compare positions only
        types = ("GL_2D", "GL_3D")
    fb_body = [op for op in body if op[0] not in ("glPushName", "glPopName", "glLoadName")]
    return {"random_select_%d" % seed: ops + select(body, 512),
            "random_feedback_%d" % seed: ops + feedback(fb_body, types[seed % len(types)], 4096)}


RANDOM_CASES = {}
for _seed in range(40):
    RANDOM_CASES.update(_random_scene(_seed))

CASES = {**SELECT_CASES, **FEEDBACK_CASES, **ERROR_CASES, **RANDOM_CASES}


@pytest.fixture(scope="module")
def results():
    progs = [{"size": [W, H], "ops": ops} for ops in CASES.values()]
    return dict(zip(CASES, zip(run_on_mesa(progs), run_on_ours(progs))))


def _comparable(r):
    """A result without the exception message (PyOpenGL's GLError text is its own): the
    exception's type and GL error stay."""
    return {k: v for k, v in r.items() if k != "exc"}


@pytest.mark.parametrize("name", list(CASES))
def test_against_mesa(results, name):
    mesa, ours = results[name]
    ops = CASES[name]
    assert len(mesa) == len(ours)
    for op, m, o in zip(ops, mesa, ours):
        assert _comparable(o) == _comparable(m), f"{name}: {op}:\nMesa {m}\nours {o}"


def test_cases_record_something(results):
    """The comparisons are not vacuous: Mesa reported hits and feedback in most scenes."""
    def hits(res):
        return sum(len(r.get("items", ())) for r in res if isinstance(r, dict))
    selected = [n for n in SELECT_CASES if hits(results[n][0]) > 0]
    fed = [n for n in FEEDBACK_CASES if hits(results[n][0]) > 0]
    rand = [n for n in RANDOM_CASES if hits(results[n][0]) > 0]
    assert len(selected) >= len(SELECT_CASES) - 4, selected
    assert len(fed) >= len(FEEDBACK_CASES) - 3, fed
    assert len(rand) >= len(RANDOM_CASES) // 2, rand
