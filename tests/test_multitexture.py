"""Texture units (GL 1.3 ARB_multitexture): glActiveTexture, glClientActiveTexture,
glMultiTexCoord*, the per-unit state (bindings, environment, enables, texgen, texture
matrix stack, current coordinates, coordinate arrays), its queries, errors, attribute
stacks and display lists, checked against real Mesa with the call programs of
test_gl_errors.py (one Mesa subprocess for this file); drawings with one enabled unit
(whichever) and with two or three combined units compared pixel-exact with llvmpipe;
on pyfixedgl, what a draw whose units are not combined does (a warning); and the
conformance scenes of conformance/scenes/multitexture.py held byte-exact."""
import warnings

import numpy as np
import pytest

from test_gl_errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_NO_ERROR
from test_texture import _errors, _program, assert_case_matches, assert_drawn_matches, gl, run_cases  # noqa: F401

UB = "GL_UNSIGNED_BYTE"


def _img(n, seed):
    rng = np.random.default_rng(seed)
    return {"np": rng.integers(0, 256, n * 4).tolist(), "dtype": "uint8"}


def _unit(u):
    return f"GL_TEXTURE0+{u}"


# per-unit state, read on units 0, 1 and 7 (the query list leaves unit 7 active)
_PER_UNIT = [
    ["=glGetIntegerv", "GL_TEXTURE_BINDING_2D"], ["=glGetIntegerv", "GL_TEXTURE_BINDING_1D"],
    ["=glGetTexEnviv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE"],
    ["=glGetTexEnvfv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR"],
    ["=glGetTexEnvfv", "GL_TEXTURE_FILTER_CONTROL", "GL_TEXTURE_LOD_BIAS"],
    ["=glIsEnabled", "GL_TEXTURE_2D"], ["=glIsEnabled", "GL_TEXTURE_1D"], ["=glIsEnabled", "GL_TEXTURE_GEN_S"],
    ["=glGetTexGeniv", "GL_S", "GL_TEXTURE_GEN_MODE"], ["=glGetTexGenfv", "GL_T", "GL_OBJECT_PLANE"],
    ["=glGetFloatv", "GL_TEXTURE_MATRIX"], ["=glGetIntegerv", "GL_TEXTURE_STACK_DEPTH"],
    ["=glGetFloatv", "GL_CURRENT_TEXTURE_COORDS"],
]
QUERIES = [["=glGetIntegerv", "GL_ACTIVE_TEXTURE"], ["=glGetIntegerv", "GL_CLIENT_ACTIVE_TEXTURE"],
           ["=glGetIntegerv", "GL_MATRIX_MODE"], ["=glIsEnabled", "GL_TEXTURE_COORD_ARRAY"]]
for _u in (0, 1, 7):
    QUERIES += [["glActiveTexture", _unit(_u)]] + _PER_UNIT

_TEX5 = [["glBindTexture", "GL_TEXTURE_2D", 5],
         ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 2, 2, 0, "GL_RGBA", UB, _img(4, 1)]]
# state on unit 1 (and some on unit 2) to save and restore
_UNIT1 = [["glActiveTexture", _unit(1)], *_TEX5, ["glEnable", "GL_TEXTURE_2D"],
          ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_ADD"],
          ["glTexEnvfv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR", [0.25, 0.5, 0.75, 1.0]],
          ["glTexEnvf", "GL_TEXTURE_FILTER_CONTROL", "GL_TEXTURE_LOD_BIAS", 1.5],
          ["glTexGeni", "GL_S", "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR"],
          ["glTexGenfv", "GL_T", "GL_OBJECT_PLANE", [1, 2, 3, 4]], ["glEnable", "GL_TEXTURE_GEN_S"],
          ["glMatrixMode", "GL_TEXTURE"], ["glTranslatef", 1, 2, 3], ["glMatrixMode", "GL_MODELVIEW"],
          ["glMultiTexCoord4f", _unit(1), 5, 6, 7, 8]]
_CHANGE1 = [["glActiveTexture", _unit(1)], ["glBindTexture", "GL_TEXTURE_2D", 0], ["glDisable", "GL_TEXTURE_2D"],
            ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_DECAL"],
            ["glTexEnvf", "GL_TEXTURE_FILTER_CONTROL", "GL_TEXTURE_LOD_BIAS", -2.0],
            ["glTexGeni", "GL_S", "GL_TEXTURE_GEN_MODE", "GL_EYE_LINEAR"], ["glDisable", "GL_TEXTURE_GEN_S"],
            ["glMatrixMode", "GL_TEXTURE"], ["glLoadIdentity"], ["glMultiTexCoord2f", _unit(1), 9, 9],
            ["glActiveTexture", _unit(7)], ["glEnable", "GL_TEXTURE_1D"], ["glActiveTexture", _unit(3)]]

CASES = [
    ("active_texture_range", [], [
        [["glActiveTexture", _unit(7)]], [["glActiveTexture", _unit(8)]], [["glActiveTexture", _unit(191)]],
        [["glActiveTexture", _unit(192)]], [["glActiveTexture", 0x1234]], [["glActiveTexture", _unit(2)]],
        [["glBegin", "GL_POINTS"], ["glActiveTexture", _unit(1)], ["glEnd"]]]),
    ("client_active_texture_range", [], [
        [["glClientActiveTexture", _unit(7)]], [["glClientActiveTexture", _unit(8)]],
        [["glClientActiveTexture", 0x1234]], [["glClientActiveTexture", _unit(1)]]]),
    ("limits", [], [[["=glGetIntegerv", "GL_MAX_TEXTURE_UNITS"], ["=glGetIntegerv", "GL_MAX_TEXTURE_COORDS"],
                     ["=glGetIntegerv", "GL_MAX_TEXTURE_IMAGE_UNITS"],
                     ["=glGetIntegerv", "GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS"],
                     ["=glGetFloatv", "GL_MAX_TEXTURE_LOD_BIAS"]]]),
    ("per_unit_state", [], [[*_UNIT1], [["glActiveTexture", _unit(0)], *_TEX5[:1], ["glEnable", "GL_TEXTURE_1D"],
                                        ["glMatrixMode", "GL_TEXTURE"], ["glScalef", 2, 2, 2], ["glPushMatrix"]]]),
    ("multi_tex_coord_forms", [], [
        [["glMultiTexCoord1f", _unit(1), 2]], [["glMultiTexCoord2d", _unit(1), 2, 3]],
        [["glMultiTexCoord3i", _unit(1), 2, 3, 4]], [["glMultiTexCoord4s", _unit(1), 2, 3, 4, 5]],
        [["glMultiTexCoord2fv", _unit(1), [6, 7]]], [["glMultiTexCoord4dv", _unit(7), [1, 2, 3, 4]]],
        [["glMultiTexCoord3f", _unit(0), 8, 9, 10]], [["glMultiTexCoord2fv", _unit(1), [11, 12]]],
        [["glTexCoord2f", 13, 14]]]),
    ("multi_tex_coord_unit_is_target_and_7", [], [     # (vbo: no error, unit target & 7)
        [["glMultiTexCoord2f", _unit(9), 1, 2]], [["glMultiTexCoord2f", _unit(15), 3, 4]],
        [["glMultiTexCoord2f", 0x1234, 5, 6]], [["glMultiTexCoord2f", _unit(32), 7, 8]]]),
    ("units_past_the_fixed_function_ones", [], [
        [["glActiveTexture", _unit(8)], *_TEX5, ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_ADD"],
         ["=glGetIntegerv", "GL_TEXTURE_BINDING_2D"], ["=glGetTexEnviv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE"]],
        [["glActiveTexture", _unit(20)], ["glEnable", "GL_TEXTURE_2D"], ["=glIsEnabled", "GL_TEXTURE_2D"]],
        [["glActiveTexture", _unit(20)], ["glEnable", "GL_TEXTURE_GEN_S"]],
        [["glActiveTexture", _unit(20)], ["glTexGeni", "GL_S", "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR"]],
        [["glActiveTexture", _unit(20)], ["glGetTexGeniv", "GL_S", "GL_TEXTURE_GEN_MODE"]],
        [["glActiveTexture", _unit(20)], ["glGetFloatv", "GL_TEXTURE_MATRIX"]],
        [["glActiveTexture", _unit(20)], ["glGetIntegerv", "GL_TEXTURE_STACK_DEPTH"]],
        [["glActiveTexture", _unit(20)], ["glGetFloatv", "GL_CURRENT_TEXTURE_COORDS"]],
        # glMatrixMode(GL_TEXTURE) keeps addressing unit 2's stack (the last one below 8)
        [["glActiveTexture", _unit(2)], ["glMatrixMode", "GL_TEXTURE"], ["glActiveTexture", _unit(20)],
         ["glTranslatef", 4, 5, 6], ["glActiveTexture", _unit(0)], ["glTranslatef", 1, 0, 0],
         ["glMatrixMode", "GL_MODELVIEW"]]]),
    ("lod_bias_env_errors", [], [
        [["glTexEnvi", "GL_TEXTURE_FILTER_CONTROL", "GL_TEXTURE_ENV_MODE", "GL_ADD"]],
        [["glTexEnvf", "GL_TEXTURE_ENV", "GL_TEXTURE_LOD_BIAS", 1.0]],
        [["glGetTexEnvfv", "GL_TEXTURE_FILTER_CONTROL", "GL_TEXTURE_ENV_MODE"]],
        [["glTexEnvf", "GL_TEXTURE_FILTER_CONTROL", "GL_TEXTURE_LOD_BIAS", 40.0]]]),
    ("push_pop_texture_bit", _UNIT1, [
        [["glPushAttrib", "GL_TEXTURE_BIT"], *_CHANGE1, ["glPopAttrib"]]]),
    ("push_pop_enable_bit", _UNIT1, [
        [["glPushAttrib", "GL_ENABLE_BIT"], *_CHANGE1, ["glPopAttrib"]]]),
    ("push_pop_transform_bit", _UNIT1, [
        [["glActiveTexture", _unit(1)], ["glMatrixMode", "GL_TEXTURE"], ["glPushAttrib", "GL_TRANSFORM_BIT"],
         *_CHANGE1, ["glPopAttrib"]]]),
    # (the other units' current coordinates: see test_current_bit_restores_every_unit)
    ("push_pop_current_bit", _UNIT1, [
        [["glActiveTexture", _unit(1)], ["glMultiTexCoord4f", _unit(1), 5, 6, 7, 8],
         ["glPushAttrib", "GL_CURRENT_BIT"], ["glMultiTexCoord2f", _unit(1), 9, 9], ["glTexCoord2f", 3, 3],
         ["glActiveTexture", _unit(3)], ["glPopAttrib"]]]),
    ("push_pop_all_bits", _UNIT1, [
        [["glPushAttrib", "GL_ALL_ATTRIB_BITS"], *_CHANGE1[:9], *_CHANGE1[10:], ["glPopAttrib"]]]),
    ("push_pop_client_bit", [["glClientActiveTexture", _unit(1)], ["glEnableClientState", "GL_TEXTURE_COORD_ARRAY"]], [
        [["glPushClientAttrib", "GL_CLIENT_VERTEX_ARRAY_BIT"], ["glDisableClientState", "GL_TEXTURE_COORD_ARRAY"],
         ["glClientActiveTexture", _unit(2)], ["glEnableClientState", "GL_TEXTURE_COORD_ARRAY"],
         ["glPopClientAttrib"]],
        [["glClientActiveTexture", _unit(2)]], [["glClientActiveTexture", _unit(1)]]]),
    ("client_arrays_per_unit", [], [
        [["glClientActiveTexture", _unit(1)], ["glEnableClientState", "GL_TEXTURE_COORD_ARRAY"]],
        [["glClientActiveTexture", _unit(0)]], [["glClientActiveTexture", _unit(1)]],
        [["glActiveTexture", _unit(3)]]]),
    ("display_lists", [["glNewList", 1, "GL_COMPILE"], ["glActiveTexture", _unit(2)],
                       ["glMultiTexCoord2f", _unit(3), 7, 8], ["glClientActiveTexture", _unit(4)],
                       ["glEnable", "GL_TEXTURE_2D"], ["glEndList"]], [
        [["glActiveTexture", _unit(0)], ["glCallList", 1]], [["glActiveTexture", _unit(3)]],
        [["glActiveTexture", _unit(2)]]]),
]


def _quad(ops, tc=("glMultiTexCoord2f", _unit(1)), size=8):
    """``ops``, then a quad over the window with texture coordinates from -0.3 to 1.7
    given by ``tc`` (colour (0.9, 0.6, 0.3, 0.8))."""
    c = list(tc)
    draw = [["glClearColor", 0.1, 0.2, 0.3, 0.4], ["glClear", "GL_COLOR_BUFFER_BIT"],
            ["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glOrtho", 0, size, 0, size, -1, 1],
            ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"], ["glColor4f", 0.9, 0.6, 0.3, 0.8],
            ["glBegin", "GL_QUADS"],
            c + [-0.3, -0.3], ["glVertex2f", 0, 0], c + [1.7, -0.3], ["glVertex2f", size, 0],
            c + [1.7, 1.7], ["glVertex2f", size, size], c + [-0.3, 1.7], ["glVertex2f", 0, size], ["glEnd"]]
    return {"size": [size, size], "ops": ops + draw + [["?err"], ["?pixels"]]}


def _tex(unit, name=5, n=4, seed=3, filt="GL_NEAREST"):
    return [["glActiveTexture", _unit(unit)], ["glBindTexture", "GL_TEXTURE_2D", name],
            ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", n, n, 0, "GL_RGBA", UB, _img(n * n, seed)],
            ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", filt],
            ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER", "GL_NEAREST"],
            ["glEnable", "GL_TEXTURE_2D"]]


_MIP = [["glActiveTexture", _unit(1)], ["glBindTexture", "GL_TEXTURE_2D", 6]] + [
    ["glTexImage2D", "GL_TEXTURE_2D", lv, "GL_RGBA", 16 >> lv, 16 >> lv, 0, "GL_RGBA", UB,
     _img((16 >> lv) ** 2, 20 + lv)] for lv in range(5)] + [
    ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_LINEAR_MIPMAP_LINEAR"],
    ["glEnable", "GL_TEXTURE_2D"]]
_ARRAYS = [["glClientActiveTexture", _unit(1)], ["glEnableClientState", "GL_TEXTURE_COORD_ARRAY"],
           ["glTexCoordPointer", 2, "GL_FLOAT", 0, {"np": [-0.2, 0.1, 1.4, -0.1, 1.2, 1.3, 0.0, 1.1],
                                                    "dtype": "float32"}],
           ["glClientActiveTexture", _unit(0)], ["glEnableClientState", "GL_VERTEX_ARRAY"],
           ["glVertexPointer", 2, "GL_FLOAT", 0, {"np": [0, 0, 8, 0, 8, 8, 0, 8], "dtype": "float32"}],
           ["glClearColor", 0, 0, 0, 0], ["glClear", "GL_COLOR_BUFFER_BIT"],
           ["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glOrtho", 0, 8, 0, 8, -1, 1],
           ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"]]
DRAWN = {
    # unit 1 alone, drawn with unit 1 active and with unit 0 active
    "unit1_modulate": _quad(_tex(1)),
    "unit1_drawn_from_unit0": _quad(_tex(1) + [["glActiveTexture", _unit(0)]]),
    "unit1_add_coords_of_unit0_ignored": _quad(
        _tex(1) + [["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_ADD"],
                   ["glActiveTexture", _unit(0)], ["glTexCoord2f", 0.6, 0.1]],
        tc=("glMultiTexCoord2f", _unit(2))),       # unit 1's coordinates stay the current ones
    "unit3_decal_current_coords": _quad(
        _tex(3) + [["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_DECAL"],
                   ["glMultiTexCoord2f", _unit(3), 0.3, 0.8]], tc=("glTexCoord2f",)),
    "unit0_while_unit1_active": _quad(_tex(0) + [["glActiveTexture", _unit(1)]], tc=("glTexCoord2f",)),
    "unit1_texture_matrix": _quad(_tex(1) + [["glMatrixMode", "GL_TEXTURE"], ["glRotatef", 30, 0, 0, 1],
                                             ["glScalef", 1.5, 0.5, 1], ["glMatrixMode", "GL_MODELVIEW"],
                                             ["glActiveTexture", _unit(0)], ["glMatrixMode", "GL_TEXTURE"],
                                             ["glScalef", 3, 3, 3], ["glMatrixMode", "GL_MODELVIEW"]]),
    "unit1_texgen": _quad(_tex(1) + [["glTexGeni", "GL_S", "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR"],
                                     ["glTexGenfv", "GL_S", "GL_OBJECT_PLANE", [0.1, 0.05, 0, 0.2]],
                                     ["glEnable", "GL_TEXTURE_GEN_S"], ["glActiveTexture", _unit(0)],
                                     ["glEnable", "GL_TEXTURE_GEN_T"]]),
    "unit1_mipmap_lod_bias": _quad(_MIP + [["glTexEnvf", "GL_TEXTURE_FILTER_CONTROL", "GL_TEXTURE_LOD_BIAS", 1.25],
                                           ["glActiveTexture", _unit(0)]], size=16),
    "unit1_coordinate_array": {"size": [8, 8], "ops": _tex(1) + _ARRAYS + [
        ["glDrawArrays", "GL_QUADS", 0, 4], ["?err"], ["?pixels"]]},
    "unit1_array_element": {"size": [8, 8], "ops": _tex(1) + _ARRAYS + [
        ["glBegin", "GL_QUADS"], ["glArrayElement", 0], ["glArrayElement", 1], ["glArrayElement", 2],
        ["glArrayElement", 3], ["glEnd"], ["?err"], ["?pixels"]]},
    "unit1_display_list": {"size": [8, 8], "ops": _tex(1) + [
        ["glNewList", 1, "GL_COMPILE"]] + _quad([])["ops"][:-2] + [["glEndList"], ["glCallList", 1],
                                                                    ["?err"], ["?pixels"]]},
}



def _quad2(ops, size=8, env1="GL_MODULATE", env0="GL_MODULATE", scale1=1.0):
    """``ops`` (the units' textures), the environments of units 0 and 1, then a quad with
    unit 0's coordinates from -0.3 to 1.7 and unit 1's over ``scale1`` times that, turned."""
    env = [["glActiveTexture", _unit(0)], ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", env0],
           ["glActiveTexture", _unit(1)], ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", env1]]
    draw = [["glClearColor", 0.1, 0.2, 0.3, 0.4], ["glClear", "GL_COLOR_BUFFER_BIT"],
            ["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glOrtho", 0, size, 0, size, -1, 1],
            ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"], ["glColor4f", 0.9, 0.6, 0.3, 0.8],
            ["glBegin", "GL_QUADS"]]
    corners = ((0, 0, -0.3, -0.3), (size, 0, 1.7, -0.3), (size, size, 1.7, 1.7), (0, size, -0.3, 1.7))
    for j, (x, y, s, t) in enumerate(corners):
        s1, t1 = corners[(j + 1) % 4][2:]
        draw += [["glMultiTexCoord2f", _unit(0), s, t], ["glMultiTexCoord2f", _unit(1), s1 * scale1, t1 * scale1],
                 ["glVertex2f", x, y]]
    return {"size": [size, size], "ops": ops + env + draw + [["glEnd"], ["?err"], ["?pixels"]]}


_TWO = _tex(0, 5, 4, 3) + _tex(1, 6, 2, 4, "GL_LINEAR")
_MIP1 = [["glActiveTexture", _unit(1)], ["glBindTexture", "GL_TEXTURE_2D", 7]] + [
    ["glTexImage2D", "GL_TEXTURE_2D", lv, "GL_RGBA", 16 >> lv, 16 >> lv, 0, "GL_RGBA", UB,
     _img((16 >> lv) ** 2, 30 + lv)] for lv in range(5)] + [
    ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_LINEAR_MIPMAP_LINEAR"],
    ["glEnable", "GL_TEXTURE_2D"]]
_LUM1 = [["glActiveTexture", _unit(1)], ["glBindTexture", "GL_TEXTURE_2D", 8],
         ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_LUMINANCE", 4, 4, 0, "GL_RGBA", UB, _img(16, 9)],
         ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_LINEAR"], ["glEnable", "GL_TEXTURE_2D"]]
DRAWN2 = {
    "two_modulate_light_map": _quad2(_TWO),
    "two_add": _quad2(_TWO, env1="GL_ADD"),
    "two_decal_on_unit1": _quad2(_TWO, env1="GL_DECAL"),
    "two_replace_then_blend": _quad2(_TWO + [["glTexEnvfv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR",
                                              [0.2, 0.9, 0.4, 0.5]]], env0="GL_REPLACE", env1="GL_BLEND"),
    "two_luminance_unit1": _quad2(_tex(0, 5, 4, 3) + _LUM1, env1="GL_ADD"),
    "two_mipmapped_unit1": _quad2(_tex(0, 5, 4, 3) + _MIP1, size=16, scale1=3.0),
    "two_texture_matrix_unit1": _quad2(_TWO + [["glMatrixMode", "GL_TEXTURE"], ["glRotatef", 40, 0, 0, 1],
                                               ["glScalef", 2, 1.5, 1], ["glMatrixMode", "GL_MODELVIEW"]]),
    "two_texgen_unit0": _quad2(_TWO + [["glActiveTexture", _unit(0)],
                                       ["glTexGeni", "GL_S", "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR"],
                                       ["glTexGenfv", "GL_S", "GL_OBJECT_PLANE", [0.1, 0.05, 0, 0.2]],
                                       ["glEnable", "GL_TEXTURE_GEN_S"]]),
    "units_0_and_3": _quad2(_tex(0, 5, 4, 3) + [["glActiveTexture", _unit(3)], ["glBindTexture", "GL_TEXTURE_2D", 6],
                                                 ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 2, 2, 0, "GL_RGBA",
                                                  UB, _img(4, 4)], ["glEnable", "GL_TEXTURE_2D"],
                                                 ["glMultiTexCoord2f", _unit(3), 0.25, 0.75]]),
    "two_texgen_unit1": _quad2(_TWO + [["glActiveTexture", _unit(1)],
                                       ["glTexGeni", "GL_T", "GL_TEXTURE_GEN_MODE", "GL_EYE_LINEAR"],
                                       ["glTexGenfv", "GL_T", "GL_EYE_PLANE", [0.05, 0.2, 0, 0.1]],
                                       ["glEnable", "GL_TEXTURE_GEN_T"], ["glMatrixMode", "GL_TEXTURE"],
                                       ["glScalef", 1.5, 1, 1], ["glMatrixMode", "GL_MODELVIEW"]]),
    "three_units_texgen_unit2": _quad2(_TWO + _tex(2, 9, 2, 11) + [
        ["glTexGeni", "GL_S", "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR"], ["glEnable", "GL_TEXTURE_GEN_S"],
        ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_DECAL"], ["glActiveTexture", _unit(0)],
        ["glMatrixMode", "GL_TEXTURE"], ["glTranslatef", 0.3, 0.1, 0], ["glMatrixMode", "GL_MODELVIEW"]]),
    "three_units": _quad2(_TWO + _tex(2, 9, 2, 11) + [["glMultiTexCoord2f", _unit(2), 0.7, 0.2],
                                                      ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE",
                                                       "GL_ADD"]]),
}
# a floor clipped by the frustum's sides with one colour: the raster state is flat, and the
# clipper's new vertices keep every unit's coordinates (clip.py _copy_flat's colour columns)
_FLOOR = [["glBegin", "GL_QUADS"]]
for (_x, _z), (_u, _v) in zip(((-2, 1), (2, 1), (2, -3), (-2, -3)), ((0, 0), (1, 0), (1, 1), (0, 1))):
    _FLOOR += [["glMultiTexCoord2f", _unit(0), _u * 3, _v * 3], ["glMultiTexCoord2f", _unit(1), _u, _v],
               ["glVertex3f", _x, -1, _z]]
DRAWN2["two_units_clipped_floor"] = {"size": [32, 32], "ops": _TWO + [
    ["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glFrustum", -0.3, 0.3, -0.3, 0.3, 0.5, 30],
    ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"], ["glTranslatef", 0, -0.5, -4]] + _FLOOR + [
    ["glEnd"], ["?err"], ["?pixels"]]}


def _prims2(mode, state, size=16):
    """Lines or points with two units' coordinates per vertex, after ``state``: the raster
    records of a multi-unit draw are wider than the one-unit ones for these too."""
    verts = ((1, 2, 0.0, 0.1), (14, 5, 1.2, 0.9), (3, 13, 0.4, 1.6), (12, 14, 1.9, 0.2), (7, 1, 0.8, 1.1),
             (2, 9, 1.5, 0.3))
    ops = [["glClearColor", 0.1, 0.2, 0.3, 0.4], ["glClear", "GL_COLOR_BUFFER_BIT"],
           ["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glOrtho", 0, size, 0, size, -1, 1],
           ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"], ["glColor4f", 0.9, 0.6, 0.3, 0.8]] + state
    ops.append(["glBegin", mode])
    for x, y, s, t in verts:
        ops += [["glMultiTexCoord2f", _unit(0), s, t], ["glMultiTexCoord2f", _unit(1), t, s],
                ["glVertex2f", x + 0.3, y + 0.6]]
    return {"size": [size, size], "ops": _TWO + ops + [["glEnd"], ["?err"], ["?pixels"]]}


DRAWN2["two_units_wide_lines"] = _prims2("GL_LINE_STRIP", [["glLineWidth", 2.0]])
DRAWN2["two_units_points"] = _prims2("GL_POINTS", [["glPointSize", 3.0]])
DRAWN2["two_units_smooth_lines"] = _prims2("GL_LINES", [
    ["glEnable", "GL_LINE_SMOOTH"], ["glEnable", "GL_BLEND"],
    ["glBlendFunc", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"], ["glLineWidth", 1.5]])
DRAWN2["two_units_smooth_points"] = _prims2("GL_POINTS", [
    ["glEnable", "GL_POINT_SMOOTH"], ["glEnable", "GL_BLEND"],
    ["glBlendFunc", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"], ["glPointSize", 4.0]])
DRAWN.update(DRAWN2)


@pytest.fixture(scope="module")
def both():
    return run_cases(CASES, lambda setup, groups: _program(setup, groups, QUERIES), DRAWN.values())


@pytest.mark.parametrize("name", [c[0] for c in CASES])
def test_errors_and_state_match_mesa(both, name):
    """Error codes per call group and every unit's state after each group are Mesa's."""
    assert_case_matches(both, CASES, name)


def test_cases_make_errors(both):
    """The cases make each error on Mesa's side (the comparisons are not vacuous)."""
    seen = {e for rec in both[0][:len(CASES)] for e in _errors(rec)}
    assert {GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_NO_ERROR} <= seen


@pytest.mark.parametrize("name", [d for d in DRAWN if d not in DRAWN2])
def test_one_unit_draws_as_mesa(both, name):
    """One enabled unit, whichever it is and whichever is active: Mesa's pixels."""
    assert_drawn_matches(both, CASES, DRAWN, name)


@pytest.mark.parametrize("name", list(DRAWN2))
def test_units_combine_as_mesa(both, name):
    """Several enabled units, each environment applied to the previous unit's result:
    Mesa's pixels."""
    assert_drawn_matches(both, CASES, DRAWN, name)


def test_drawn_units_are_textured(both):
    """(not vacuous: the unit-1 quad shows several texels, and differs from the untextured one)"""
    k = len(CASES) + list(DRAWN).index("unit1_modulate")
    px = np.reshape(both[0][k][-1]["pixels"], (-1, 4))
    assert len(set(map(tuple, px))) > 8


# --------------------------------------------------------------------------- pyfixedgl only
def test_glerror_names_the_function(gl):
    for call, args, err in ((gl.glActiveTexture, (gl.GL_TEXTURE0 + 192,), gl.GL_INVALID_ENUM),
                            (gl.glClientActiveTexture, (gl.GL_TEXTURE0 + 8,), gl.GL_INVALID_ENUM)):
        with pytest.raises(gl.GLError) as e:
            call(*args)
        assert e.value.err == err
        assert e.value.baseOperation.__name__ == call.__name__
    gl.glActiveTexture(gl.GL_TEXTURE9)
    with pytest.raises(gl.GLError) as e:
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    assert e.value.err == gl.GL_INVALID_OPERATION and e.value.baseOperation.__name__ == "glTexGeni"
    assert gl.glGetIntegerv(gl.GL_ACTIVE_TEXTURE) == gl.GL_TEXTURE9


def _two_units(gl):
    for unit, name in ((gl.GL_TEXTURE0, 1), (gl.GL_TEXTURE1, 2)):
        gl.glActiveTexture(unit)
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        bytes([200 * (name == 1), 200 * (name == 2), 0, 255]))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_2D)


def _draw_quad(gl):
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    return gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)


def test_units_not_combined_warn_and_draw_the_lowest(gl):
    """Not implemented for several units: a cube map, texgen on more than one unit.
    Such a draw says so (MultitextureWarning) and textures with the lowest unit alone;
    two 2D units combine without a warning (modulated: red times green is black)."""
    from pyfixedgl.api.multitexture import MultitextureWarning
    _two_units(gl)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert bytes(_draw_quad(gl))[:3] == bytes([0, 0, 0])
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glEnable(gl.GL_TEXTURE_GEN_S)             # (on unit 1: combined)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert bytes(_draw_quad(gl))[:3] == bytes([0, 0, 0])
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glEnable(gl.GL_TEXTURE_GEN_S)             # (and on unit 0)
    with pytest.warns(MultitextureWarning, match=r"units \[0, 1\]"):
        assert bytes(_draw_quad(gl))[:3] == bytes([200, 0, 0])
    gl.glDisable(gl.GL_TEXTURE_GEN_S)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glDisable(gl.GL_TEXTURE_GEN_S)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 3)
    for f in range(6):
        gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, bytes([0, 0, 200, 255]))
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    with pytest.warns(MultitextureWarning, match="cube map"):
        assert bytes(_draw_quad(gl))[:3] == bytes([200, 0, 0])
    gl.glDisable(gl.GL_TEXTURE_CUBE_MAP)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glDisable(gl.GL_TEXTURE_2D)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert bytes(_draw_quad(gl))[:3] == bytes([0, 200, 0])      # unit 1 alone: no warning


def test_one_unit_draws_use_the_one_unit_kernels(gl):
    """A unit other than 0 is drawn by the same stage as unit 0 (no kernel variant of its
    own): its TextureStage has the one-unit kernel codes."""
    from pyfixedgl.api import texture as T
    c = __import__("pyfixedgl").context.current()
    _two_units(gl)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    assert T.stage(c).kernel is True
    gl.glActiveTexture(gl.GL_TEXTURE0)
    assert T.stage(c) is None


def test_arb_multitexture_module(tmp_path):
    """``from OpenGL.GL.ARB.multitexture import *`` (older lecture code) gives the ARB
    names PyOpenGL's module defines, with the core functions' behaviour and the core values."""
    from pyfixedgl import constants as C
    from test_shim import S, opengl_shim, star
    S.begin_session(S.Session(frames=1, out=tmp_path))
    opengl_shim.install()
    try:
        ns = star("OpenGL.GL.ARB.multitexture")
        gl = star("OpenGL.GL")
    finally:
        opengl_shim.uninstall()
        S.end_session()
    assert ns["GL_TEXTURE1_ARB"] == C.GL_TEXTURE1 and ns["GL_MAX_TEXTURE_UNITS_ARB"] == C.GL_MAX_TEXTURE_UNITS
    assert ns["glInitMultitextureARB"]()
    assert "glActiveTextureARB" not in gl and "glActiveTexture" in gl       # (as PyOpenGL's OpenGL.GL)
    import pyfixedgl
    pyfixedgl.Context(4, 4)
    ns["glActiveTextureARB"](C.GL_TEXTURE2)
    ns["glMultiTexCoord2fARB"](C.GL_TEXTURE2, 0.5, 0.25)
    assert gl["glGetIntegerv"](C.GL_ACTIVE_TEXTURE) == C.GL_TEXTURE2
    assert list(gl["glGetFloatv"](C.GL_CURRENT_TEXTURE_COORDS)) == [0.5, 0.25, 0.0, 1.0]


def test_current_bit_restores_every_unit(gl):
    """GL_CURRENT_BIT saves every unit's current coordinates (GL 1.5 table 6.5) and
    glPopAttrib restores them.  (Mesa 22.3 does so in the order push_pop_current_bit
    checks; after ``glMultiTexCoord(unit 1); glPushAttrib; glMultiTexCoord(unit 1);
    glPopAttrib`` with unit 0 active it reads the second value back -- vbo's copy of the
    attribute is written over the restored one at the next flush, measured -- which this
    does not reproduce.)"""
    gl.glMultiTexCoord4f(gl.GL_TEXTURE1, 5, 6, 7, 8)
    gl.glPushAttrib(gl.GL_CURRENT_BIT)
    gl.glMultiTexCoord2f(gl.GL_TEXTURE1, 9, 9)
    gl.glPopAttrib()
    gl.glActiveTexture(gl.GL_TEXTURE1)
    assert list(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)) == [5, 6, 7, 8]


@pytest.mark.parametrize("name", [n for n in __import__("test_conformance").SCENES if n.startswith("multitexture_")])
def test_multitexture_scenes_are_exact(name):
    """conformance/scenes/multitexture.py: every byte llvmpipe's."""
    from test_conformance import assert_scene_is_exact
    assert_scene_is_exact(name)
