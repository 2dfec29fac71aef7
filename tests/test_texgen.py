"""Texture coordinate generation against Mesa (llvmpipe through PyOpenGL on OSMesa, one
subprocess for this file, the call programs of test_gl_errors.py).

* errors and state: glTexGen* / glGetTexGen* validation, defaults, the eye plane taken
  through the inverse modelview, the scalar forms with plane pnames, the enables,
  glPushAttrib(GL_TEXTURE_BIT / GL_ENABLE_BIT), display lists;
* arithmetic: feedback mode (GL_4D_COLOR_TEXTURE) reports the vertex program's texture
  coordinates as floats, so every generated coordinate (object and eye linear, sphere,
  reflection and normal maps, through the texture matrix, clipped) is compared bit for
  bit with Mesa's; with texturing off nothing is generated and the vertex's own
  coordinates come through.
"""
import math

import pytest

from test_gl_errors import run_on_mesa, run_on_ours
from test_texture import _errors, _program as texture_program, assert_same_records

COORDS = ("GL_S", "GL_T", "GL_R", "GL_Q")
QUERIES = [[g, c, p] for c in COORDS for g, p in (
    ("=glGetTexGeniv", "GL_TEXTURE_GEN_MODE"), ("=glGetTexGenfv", "GL_OBJECT_PLANE"),
    ("=glGetTexGendv", "GL_EYE_PLANE"))] + [
    ["=glGetTexGeniv", "GL_S", "GL_EYE_PLANE"], ["=glGetTexGenfv", "GL_T", "GL_TEXTURE_GEN_MODE"],
    ["=glGetTexGendv", "GL_Q", "GL_OBJECT_PLANE"]] + [
    ["=glIsEnabled", "GL_TEXTURE_GEN_" + c[-1]] for c in COORDS] + [
    ["=glGetBooleanv", "GL_TEXTURE_GEN_S"], ["=glGetIntegerv", "GL_TEXTURE_GEN_Q"]]

MV = [["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"], ["glTranslatef", 0.5, -1.25, 3.0],
      ["glRotatef", 33.0, 1.0, 2.0, 0.5], ["glScalef", 1.5, 0.75, 2.0]]

CASES = [
    ("defaults", [], []),
    ("modes", [], [
        [["glTexGeni", "GL_S", "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR"]],
        [["glTexGenf", "GL_T", "GL_TEXTURE_GEN_MODE", "GL_SPHERE_MAP"]],
        [["glTexGend", "GL_R", "GL_TEXTURE_GEN_MODE", "GL_REFLECTION_MAP"]],
        [["glTexGeniv", "GL_Q", "GL_TEXTURE_GEN_MODE", [0x2401]]],
        [["glTexGenfv", "GL_R", "GL_TEXTURE_GEN_MODE", [0x8511]]]]),
    ("bad_modes", [], [
        [["glTexGeni", "GL_R", "GL_TEXTURE_GEN_MODE", "GL_SPHERE_MAP"]],
        [["glTexGeni", "GL_Q", "GL_TEXTURE_GEN_MODE", "GL_SPHERE_MAP"]],
        [["glTexGeni", "GL_Q", "GL_TEXTURE_GEN_MODE", "GL_REFLECTION_MAP"]],
        [["glTexGeni", "GL_Q", "GL_TEXTURE_GEN_MODE", "GL_NORMAL_MAP"]],
        [["glTexGeni", "GL_S", "GL_TEXTURE_GEN_MODE", 0x1234]],
        [["glTexGeni", "GL_S", "GL_TEXTURE_GEN_MODE", "GL_EYE_LINEAR"]],     # the current mode
        [["glTexGeni", "GL_S", 0x1234, "GL_EYE_LINEAR"]],
        [["glTexGeni", 0x1234, "GL_TEXTURE_GEN_MODE", "GL_EYE_LINEAR"]],
        [["glTexGenfv", "GL_TEXTURE_GEN_S", "GL_OBJECT_PLANE", [1, 2, 3, 4]]],
        [["glBegin", "GL_POINTS"], ["glTexGeni", "GL_S", "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR"],
         ["glEnd"]]]),
    ("planes", MV, [
        [["glTexGenfv", "GL_S", "GL_OBJECT_PLANE", [1.5, -2.25, 3.0, 0.125]]],
        [["glTexGendv", "GL_T", "GL_OBJECT_PLANE", [0.1, 0.2, 0.3, 0.4]]],
        [["glTexGeniv", "GL_R", "GL_OBJECT_PLANE", [3, -4, 5, 7]]],
        [["glTexGenfv", "GL_S", "GL_EYE_PLANE", [1.5, -2.25, 3.0, 0.125]]],
        [["glTexGendv", "GL_Q", "GL_EYE_PLANE", [0.3, 0.7, -0.1, 2.0]]],
        [["glTexGeniv", "GL_T", "GL_EYE_PLANE", [2, 1, -3, 5]]],
        [["glTexGenf", "GL_R", "GL_OBJECT_PLANE", 2.5]],          # Mesa: plane (2.5, 0, 0, 0)
        [["glTexGeni", "GL_Q", "GL_EYE_PLANE", 3]],
        [["glTexGenfv", "GL_S", "GL_OBJECT_PLANE", {"np": [9.75, 8.5, -7.25, 6.0], "dtype": "float64"}]]]),
    ("enables", [], [
        [["glEnable", "GL_TEXTURE_GEN_S"], ["glEnable", "GL_TEXTURE_GEN_Q"]],
        [["glDisable", "GL_TEXTURE_GEN_S"], ["glEnable", "GL_TEXTURE_GEN_T"], ["glEnable", "GL_TEXTURE_GEN_R"]]]),
    ("get_bad", [], [
        [["=glGetTexGenfv", 0x1234, "GL_EYE_PLANE"]], [["=glGetTexGeniv", "GL_TEXTURE_GEN_S", "GL_TEXTURE_GEN_MODE"]],
        [["glBegin", "GL_POINTS"], ["=glGetTexGendv", "GL_S", "GL_EYE_PLANE"], ["glEnd"]]]),
    ("push_pop_texture_bit", [], [
        [["glEnable", "GL_TEXTURE_GEN_S"], ["glPushAttrib", "GL_TEXTURE_BIT"],
         ["glTexGeni", "GL_S", "GL_TEXTURE_GEN_MODE", "GL_SPHERE_MAP"], ["glDisable", "GL_TEXTURE_GEN_S"],
         ["glEnable", "GL_TEXTURE_GEN_R"], ["glTexGenfv", "GL_T", "GL_EYE_PLANE", [1, 2, 3, 4]]],
        MV + [["glPopAttrib"]],
        [["glPushAttrib", "GL_ENABLE_BIT"], ["glDisable", "GL_TEXTURE_GEN_S"], ["glEnable", "GL_TEXTURE_GEN_T"]],
        [["glPopAttrib"]]]),
    ("display_list", [], [
        [["glNewList", 1, "GL_COMPILE"], ["glTexGeni", "GL_S", "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR"],
         ["glTexGenfv", "GL_S", "GL_EYE_PLANE", [1, 2, 3, 4]], ["glEnable", "GL_TEXTURE_GEN_S"], ["glEndList"]],
        MV + [["glCallList", 1]]]),
]


def _program(setup, groups):
    return texture_program(setup, groups, QUERIES)


# ----------------------------------------------------------------------------- feedback
W, H = 48, 40
TEXTURE = [["glBindTexture", "GL_TEXTURE_2D", 5],
           ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 2, 2, 0, "GL_RGBA", "GL_UNSIGNED_BYTE",
            {"np": list(range(16)), "dtype": "uint8"}],
           ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_NEAREST"],
           ["glEnable", "GL_TEXTURE_2D"]]
VIEW = [["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glFrustum", -1, 1, -0.8, 0.8, 1, 10],
        ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"], ["glTranslatef", 0.1, -0.2, -3.0],
        ["glRotatef", 37.0, 0.3, 1.0, 0.2]]


def _mesh(scale=1.0, normalize_normals=False):
    """A fan of triangles around a bumpy cap, with unnormalised normals and texcoords."""
    ops = [["glBegin", "GL_TRIANGLE_FAN"], ["glNormal3f", 0.1, 0.2, 1.3], ["glTexCoord4f", 0.5, 0.5, 0.25, 1.0],
           ["glVertex3f", 0.0, 0.0, 0.6 * scale]]
    for k in range(9):
        a = 2 * math.pi * k / 8
        x, y = math.cos(a), math.sin(a)
        ops += [["glNormal3f", x * 0.9, y * 1.1, 0.45 + 0.1 * k], ["glTexCoord4f", x, y, 0.1 * k, 1.0 + 0.05 * k],
                ["glVertex3f", 1.1 * x * scale, 0.9 * y * scale, 0.2 * math.sin(3 * a) * scale]]
    return ops + [["glEnd"]]


def _gen(coord, mode, plane=None):
    ops = [["glTexGeni", coord, "GL_TEXTURE_GEN_MODE", mode], ["glEnable", "GL_TEXTURE_GEN_" + coord[-1]]]
    if plane is not None:
        pname = "GL_OBJECT_PLANE" if mode == "GL_OBJECT_LINEAR" else "GL_EYE_PLANE"
        ops.append(["glTexGenfv", coord, pname, plane])
    return ops


def feedback(ops, textured=True, lit=False):
    pre = [["glLightfv", "GL_LIGHT0", "GL_POSITION", [0.3, 0.4, 1.0, 0.0]], ["glEnable", "GL_LIGHTING"],
           ["glEnable", "GL_LIGHT0"]] if lit else []
    return {"size": [W, H], "ops": (TEXTURE if textured else []) + pre + VIEW
            + [["=glFeedbackBuffer", 4096, "GL_4D_COLOR_TEXTURE"], ["=glRenderMode", "GL_FEEDBACK"]]
            + ops + [["~glRenderMode", "GL_RENDER"], ["?err"]]}


TEXMAT = [["glMatrixMode", "GL_TEXTURE"], ["glTranslatef", 0.5, 0.25, 0.0], ["glRotatef", 20.0, 0.2, 0.3, 1.0],
          ["glScalef", 0.5, 1.5, 0.75], ["glMatrixMode", "GL_MODELVIEW"]]
EYE_PLANE_UNDER_MV = [["glPushMatrix"], ["glRotatef", -25.0, 1.0, 0.0, 0.0], ["glScalef", 1.0, 2.0, 0.5]] \
    + _gen("GL_T", "GL_EYE_LINEAR", [0.25, 1.0, -0.5, 0.75]) + [["glPopMatrix"]]
FEEDBACK = {
    "object_linear": feedback(_gen("GL_S", "GL_OBJECT_LINEAR", [1.0, 1.0, 1.0, 0.0])
                              + _gen("GL_T", "GL_OBJECT_LINEAR", [0.3, -0.7, 2.5, 0.125])
                              + _gen("GL_Q", "GL_OBJECT_LINEAR", [0.1, 0.2, 0.3, 1.5]) + _mesh()),
    "eye_linear": feedback(EYE_PLANE_UNDER_MV + _gen("GL_S", "GL_EYE_LINEAR", [1.0, 0.5, 0.25, -0.5])
                           + _gen("GL_R", "GL_EYE_LINEAR", [0.0, 0.0, 1.0, 3.0]) + _mesh()),
    "default_planes": feedback([["glEnable", "GL_TEXTURE_GEN_S"], ["glEnable", "GL_TEXTURE_GEN_T"],
                                ["glEnable", "GL_TEXTURE_GEN_R"]] + _mesh()),
    "sphere_map": feedback(_gen("GL_S", "GL_SPHERE_MAP") + _gen("GL_T", "GL_SPHERE_MAP") + _mesh()),
    "sphere_map_normalize_scaled": feedback([["glEnable", "GL_NORMALIZE"], ["glScalef", 1.3, 0.7, 1.1]]
                                            + _gen("GL_S", "GL_SPHERE_MAP") + _gen("GL_T", "GL_SPHERE_MAP")
                                            + _mesh()),
    "sphere_map_rescale": feedback([["glEnable", "GL_RESCALE_NORMAL"], ["glScalef", 1.5, 1.5, 1.5]]
                                   + _gen("GL_S", "GL_SPHERE_MAP") + _gen("GL_T", "GL_SPHERE_MAP") + _mesh()),
    "sphere_map_lit": feedback(_gen("GL_S", "GL_SPHERE_MAP") + _gen("GL_T", "GL_SPHERE_MAP") + _mesh(), lit=True),
    "reflection_normal_map": feedback(_gen("GL_S", "GL_REFLECTION_MAP") + _gen("GL_T", "GL_NORMAL_MAP")
                                      + _gen("GL_R", "GL_REFLECTION_MAP") + _mesh()),
    "texture_matrix": feedback(TEXMAT + _gen("GL_S", "GL_SPHERE_MAP") + _gen("GL_T", "GL_OBJECT_LINEAR", [0, 1, 1, 0])
                               + _mesh()),
    "texture_matrix_no_texgen": feedback(TEXMAT + _mesh()),
    "clipped": feedback(_gen("GL_S", "GL_SPHERE_MAP") + _gen("GL_T", "GL_EYE_LINEAR", [0.5, 0.5, 0.5, 0.5])
                        + _mesh(scale=2.6)),
    "untextured_no_texgen": feedback(TEXMAT + _gen("GL_S", "GL_SPHERE_MAP") + _mesh(), textured=False),
}


@pytest.fixture(scope="module")
def both():
    cases = [_program(setup, groups) for _, setup, groups in CASES] + list(FEEDBACK.values())
    return run_on_mesa(cases), run_on_ours(cases)


@pytest.mark.parametrize("name", [c[0] for c in CASES])
def test_errors_and_state_match_mesa(both, name):
    """Error codes per call group and every texgen query after each group are Mesa's."""
    k = [c[0] for c in CASES].index(name)
    # (dtype too: glIsEnabled is PyOpenGL's int, our bool)
    assert_same_records(both[0][k], both[1][k], name, ("value", "shape", "dtype"))


def test_cases_make_errors(both):
    mesa, _ = both
    names = [c[0] for c in CASES]
    assert any(_errors(mesa[names.index("bad_modes")])) and any(_errors(mesa[names.index("get_bad")]))


@pytest.mark.parametrize("name", list(FEEDBACK))
def test_feedback_coordinates_match_mesa(both, name):
    """The feedback records, texture coordinates included, are Mesa's exact floats."""
    k = len(CASES) + list(FEEDBACK).index(name)
    mesa, ours = both
    assert ours[k] == mesa[k], name
