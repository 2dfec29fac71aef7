"""Texture units (GL 1.3 ARB_multitexture): glActiveTexture, glClientActiveTexture,
glMultiTexCoord*, the per-unit state (bindings, environment, enables, texgen, texture
matrix stack, current coordinates, coordinate arrays), its queries, errors, attribute
stacks and display lists, checked against real Mesa with the call programs of
test_gl_errors.py (one Mesa subprocess for this file); drawings with one enabled unit
(whichever) and with two or three combined units compared pixel-exact with llvmpipe;
texgen on several units, cube maps among several units, evaluated texture coordinates
(unit 0's), every unit's raster texture coordinates, feedback's unit 0 coordinates and
glMap's error with another unit active, all against Mesa; and the conformance scenes of
conformance/scenes/multitexture.py held byte-exact."""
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


# --------------------------------------------------------------------------- texgen, cube maps
def _mesh(state, size=24, lit=False):
    """``state``, then a bumpy 5x5-quad patch in perspective with a normal and unit 0's and
    unit 1's coordinates per vertex (the texgen modes reading eye positions and normals
    see them vary), lit with ``lit``."""
    ops = [["glClearColor", 0.1, 0.2, 0.3, 0.4], ["glClear", "GL_COLOR_BUFFER_BIT"],
           ["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glFrustum", -0.5, 0.5, -0.5, 0.5, 1, 10],
           ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"], ["glTranslatef", 0.1, -0.05, -2.2],
           ["glRotatef", 25, 1, 0.3, 0], ["glColor4f", 0.9, 0.7, 0.5, 0.8]]
    if lit:
        ops += [["glEnable", "GL_LIGHTING"], ["glEnable", "GL_LIGHT0"], ["glEnable", "GL_NORMALIZE"]]
    ops.append(["glBegin", "GL_QUADS"])
    n = 5
    for i in range(n):
        for j in range(n):
            for a, b in ((i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)):
                x, y = -1 + 2 * a / n, -1 + 2 * b / n
                ops += [["glNormal3f", -0.4 * np.cos(2 * x) * np.cos(1.5 * y), 0.3 * np.sin(2 * x) * np.sin(1.5 * y), 1],
                        ["glMultiTexCoord2f", _unit(0), a / n, b / n], ["glMultiTexCoord2f", _unit(1), 2 * b / n, a / n],
                        ["glVertex3f", x, y, 0.2 * np.sin(2 * x) * np.cos(1.5 * y)]]
    return {"size": [size, size], "ops": state + ops + [["glEnd"], ["?err"], ["?pixels"]]}


def _gen(unit, coord, mode, plane=None, pname="GL_OBJECT_PLANE"):
    ops = [["glActiveTexture", _unit(unit)], ["glTexGeni", coord, "GL_TEXTURE_GEN_MODE", mode]]
    if plane is not None:
        ops.append(["glTexGenfv", coord, pname, plane])
    return ops + [["glEnable", "GL_TEXTURE_GEN_" + coord[-1]]]


_CUBE_FACES = ["GL_TEXTURE_CUBE_MAP_" + f for f in ("POSITIVE_X", "NEGATIVE_X", "POSITIVE_Y", "NEGATIVE_Y",
                                                    "POSITIVE_Z", "NEGATIVE_Z")]


def _cube(unit, name=11, size=4, mip=False, min_filter="GL_NEAREST", mag="GL_NEAREST"):
    ops = [["glActiveTexture", _unit(unit)], ["glBindTexture", "GL_TEXTURE_CUBE_MAP", name]]
    for lv in range(size.bit_length() if mip else 1):
        n = size >> lv
        ops += [["glTexImage2D", f, lv, "GL_RGBA", n, n, 0, "GL_RGBA", UB, _img(n * n, 40 + k + 7 * lv)]
                for k, f in enumerate(_CUBE_FACES)]
    return ops + [["glTexParameteri", "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_MIN_FILTER", min_filter],
                  ["glTexParameteri", "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_MAG_FILTER", mag],
                  ["glEnable", "GL_TEXTURE_CUBE_MAP"]]


def _env(unit, mode):
    return [["glActiveTexture", _unit(unit)], ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", mode]]


_MAT1 = [["glActiveTexture", _unit(1)], ["glMatrixMode", "GL_TEXTURE"], ["glRotatef", 30, 0, 0, 1],
         ["glScalef", 2, 1.5, 1], ["glMatrixMode", "GL_MODELVIEW"]]
_LINEAR2 = (_TWO + _gen(0, "GL_S", "GL_OBJECT_LINEAR", [0.5, 0.1, 0, 0.5])
            + _gen(1, "GL_T", "GL_EYE_LINEAR", [0.2, 0.6, 0.1, 0.3], "GL_EYE_PLANE")
            + _gen(1, "GL_S", "GL_OBJECT_LINEAR", [0.3, -0.4, 0.2, 0.1]))
_SPHERE0 = _gen(0, "GL_S", "GL_SPHERE_MAP") + _gen(0, "GL_T", "GL_SPHERE_MAP")
_REFLECT1 = [op for c in ("GL_S", "GL_T", "GL_R") for op in _gen(1, c, "GL_REFLECTION_MAP")]
_NORMAL0 = [op for c in ("GL_S", "GL_T", "GL_R") for op in _gen(0, c, "GL_NORMAL_MAP")]
_T0 = _tex(0, 5, 4, 3)
DRAWN_GEN = {
    # texgen on several units, each with its own modes, planes and matrix
    "texgen_two_units_linear": _mesh(_LINEAR2 + _MAT1),
    "texgen_two_units_linear_lit": _mesh(_LINEAR2, lit=True),
    "texgen_sphere_and_object": _mesh(_TWO + _SPHERE0 + _gen(1, "GL_S", "GL_OBJECT_LINEAR", [1.5, 0.2, 0, 0])),
    "texgen_sphere_and_reflection_lit": _mesh(_TWO + _SPHERE0 + _REFLECT1, lit=True),
    "texgen_eye_and_normal_map": _mesh(_TWO + _gen(0, "GL_S", "GL_EYE_LINEAR", [0.5, 0.1, 0, 0.5], "GL_EYE_PLANE")
                                       + _gen(1, "GL_S", "GL_NORMAL_MAP") + _gen(1, "GL_T", "GL_NORMAL_MAP") + _MAT1),
    "texgen_three_units_lit": _mesh(_TWO + _tex(2, 9, 2, 11) + _env(2, "GL_ADD") + _gen(2, "GL_T", "GL_SPHERE_MAP")
                                    + _gen(0, "GL_T", "GL_OBJECT_LINEAR", [0.1, 0.9, 0.3, 0.2])
                                    + _gen(1, "GL_S", "GL_SPHERE_MAP"), lit=True),
    "texgen_unit1_sphere_lights_unit0_in_eye_space": _mesh(_TWO + _gen(1, "GL_S", "GL_SPHERE_MAP"), lit=True),
    # a cube map among several units
    "cube_reflection_decal_over_2d": _mesh(_T0 + _cube(1) + _REFLECT1 + _env(1, "GL_DECAL"), lit=True),
    "cube_reflection_linear_modulate": _mesh(_T0 + _cube(1, min_filter="GL_LINEAR", mag="GL_LINEAR") + _REFLECT1),
    "cube_mipmapped_add": _mesh(_T0 + _cube(1, size=8, mip=True, min_filter="GL_LINEAR_MIPMAP_LINEAR",
                                            mag="GL_LINEAR") + _REFLECT1 + _env(1, "GL_ADD"), size=32),
    "cube_mipmapped_two_filters": _mesh(_T0 + _cube(1, size=8, mip=True, min_filter="GL_NEAREST_MIPMAP_LINEAR",
                                                    mag="GL_LINEAR") + _REFLECT1, size=32),
    "cube_in_slot_1": _mesh(_T0 + _gen(0, "GL_S", "GL_OBJECT_LINEAR", [0.5, 0.2, 0, 0.5])
                            + _cube(1, size=8, mip=True, min_filter="GL_LINEAR_MIPMAP_NEAREST", mag="GL_LINEAR")
                            + _REFLECT1, size=32),
    "cube_unit0_normal_map_2d_unit1": _mesh(_cube(0, min_filter="GL_LINEAR", mag="GL_LINEAR") + _NORMAL0
                                            + _tex(1, 6, 2, 4, "GL_LINEAR") + _env(1, "GL_ADD")),
    "cube_unit0_coordinates_2d_unit1": _mesh(_cube(0) + _tex(1, 6, 2, 4, "GL_LINEAR")),
    "two_cube_maps": _mesh(_cube(0, 12, size=2) + _NORMAL0 + _cube(1) + _REFLECT1 + _env(1, "GL_ADD")),
    "cube_combine_interpolate_unit0": _mesh(_T0 + _cube(1) + _REFLECT1 + [
        ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_COMBINE"],
        ["glTexEnvi", "GL_TEXTURE_ENV", "GL_COMBINE_RGB", "GL_INTERPOLATE"],
        ["glTexEnvi", "GL_TEXTURE_ENV", "GL_SOURCE2_RGB", "GL_TEXTURE0"],
        ["glTexEnvi", "GL_TEXTURE_ENV", "GL_OPERAND2_RGB", "GL_SRC_ALPHA"]]),
    "cube_between_two_2d_units": _mesh(_T0 + _cube(1) + _REFLECT1 + _tex(2, 9, 2, 11) + _env(2, "GL_ADD")
                                       + [["glMultiTexCoord2f", _unit(2), 0.7, 0.2]]),
}


def _eval_mesh(state, active=0):
    """``state``, then a 6x6 evaluated mesh with a GL_MAP2_TEXTURE_COORD_2 map (set with
    unit 0 active: glMap with another is GL_INVALID_OPERATION), drawn with ``active``
    active and unit 1's current coordinates (0.3, 0.7)."""
    pts = [[[-0.8, -0.8, 0], [-0.8, 0.8, 0.2]], [[0.8, -0.8, -0.1], [0.8, 0.8, 0.3]]]
    tex = [[[0, 0], [0, 1.5]], [[1.5, 0], [1.2, 1.4]]]
    return {"size": [16, 16], "ops": state + [
        ["glActiveTexture", _unit(0)], ["glClearColor", 0.1, 0.2, 0.3, 0.4], ["glClear", "GL_COLOR_BUFFER_BIT"],
        ["glMap2f", "GL_MAP2_VERTEX_3", 0, 1, 0, 1, pts], ["glMap2f", "GL_MAP2_TEXTURE_COORD_2", 0, 1, 0, 1, tex],
        ["glEnable", "GL_MAP2_VERTEX_3"], ["glEnable", "GL_MAP2_TEXTURE_COORD_2"], ["glMapGrid2f", 6, 0, 1, 6, 0, 1],
        ["glMultiTexCoord2f", _unit(1), 0.3, 0.7], ["glActiveTexture", _unit(active)],
        ["glColor4f", 0.9, 0.7, 0.5, 0.8], ["glEvalMesh2", "GL_FILL", 0, 6, 0, 6], ["?err"], ["?pixels"]]}


DRAWN_GEN.update({
    # the evaluators feed unit 0 (vbo_exec_eval.c VBO_ATTRIB_TEX0), whichever unit is active
    "eval_texture_map_unit0": _eval_mesh(_T0),
    "eval_texture_map_unit0_unit1_active": _eval_mesh(_T0, 1),
    "eval_texture_map_unit1_alone": _eval_mesh(_tex(1, 6, 4, 4), 1),
    "eval_texture_map_two_units": _eval_mesh(_T0 + _tex(1, 6, 2, 4, "GL_LINEAR"), 1),
})
DRAWN2.update(DRAWN_GEN)
DRAWN.update(DRAWN2)

# programs whose records (queries, feedback buffers, errors) are compared with Mesa's
_RASTER_Q = [op for u in (0, 1, 2, 3) for op in (["glActiveTexture", _unit(u)],
                                                 ["=glGetFloatv", "GL_CURRENT_RASTER_TEXTURE_COORDS"])]
_RASTER_STATE = [["glMultiTexCoord4f", _unit(0), 0.3, 0.6, 0.2, 1.0], ["glMultiTexCoord4f", _unit(1), 0.7, 0.1, 0.5, 2],
                 ["glMultiTexCoord2f", _unit(3), 0.25, 0.75], ["glNormal3f", 0.3, 0.5, 0.8],
                 ["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glFrustum", -0.5, 0.5, -0.5, 0.5, 1, 10],
                 ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"], ["glTranslatef", 0.1, -0.05, -2.2],
                 ["glRotatef", 25, 1, 0.3, 0]]
_RASTER_GEN = (_gen(0, "GL_S", "GL_OBJECT_LINEAR", [0.5, 0.1, 0, 0.5])
               + _gen(1, "GL_T", "GL_EYE_LINEAR", [0.2, 0.6, 0.1, 0.3], "GL_EYE_PLANE") + _gen(1, "GL_S", "GL_SPHERE_MAP")
               + _gen(3, "GL_R", "GL_REFLECTION_MAP") + _gen(3, "GL_S", "GL_NORMAL_MAP"))


def _raster_pos(state, pos=("glRasterPos3f", 0.2, 0.3, 0.1)):
    return {"size": [8, 8], "ops": state + _RASTER_STATE + [list(pos)] + _RASTER_Q + [["?err"]]}


_FEEDBACK_TRI = [["glBegin", "GL_TRIANGLES"]]
for (_x, _y), (_s, _t) in zip(((-0.5, -0.5), (0.5, -0.4), (0.1, 0.6)), ((0, 0), (1, 0.2), (0.4, 1))):
    _FEEDBACK_TRI += [["glMultiTexCoord4f", _unit(0), _s, _t, 0.5, 1], ["glMultiTexCoord4f", _unit(1), _t + 2, _s + 3, 0.25, 2],
                      ["glVertex3f", _x, _y, 0.2]]
_FEEDBACK_TRI += [["glEnd"], ["glRasterPos2f", 0.1, 0.1]]
_TEXMAT = [["glMatrixMode", "GL_TEXTURE"], ["glTranslatef", 0.5, 0.25, 0], ["glMatrixMode", "GL_MODELVIEW"]]


def _feedback(state, type_="GL_4D_COLOR_TEXTURE"):
    return {"size": [8, 8], "ops": state + [["=glFeedbackBuffer", 512, type_], ["=glRenderMode", "GL_FEEDBACK"]]
            + _FEEDBACK_TRI + [["~glRenderMode", "GL_RENDER"], ["?buffer"], ["?err"]]}


def _mesh_feedback(state):
    """_mesh's patch fed back (GL_4D_COLOR_TEXTURE: unit 0's s, t, r, q as the vertex
    program made them, to the last bit)."""
    ops = _mesh(state)["ops"][:-3]
    k = ops.index(["glBegin", "GL_QUADS"])
    return {"size": [24, 24], "ops": ops[:k] + [["=glFeedbackBuffer", 20000, "GL_4D_COLOR_TEXTURE"],
                                                ["=glRenderMode", "GL_FEEDBACK"]] + ops[k:]
            + [["glEnd"], ["~glRenderMode", "GL_RENDER"], ["?buffer"], ["?err"]]}


_T1 = _tex(1, 6, 2, 4)
RECORDED = {
    # the sphere map's 1/m takes the form of its own unit's R (a reflection map on R: rz + 1
    # as written, else NIR's folded sum), not another unit's
    "feedback_sphere_unit0_reflection_on_unit1": _mesh_feedback(_TWO + _SPHERE0 + _REFLECT1),
    "feedback_sphere_and_reflection_r_unit0": _mesh_feedback(_TWO + _SPHERE0 + _gen(0, "GL_R", "GL_REFLECTION_MAP")
                                                             + _gen(1, "GL_S", "GL_SPHERE_MAP")),
    # every coordinate unit's raster coordinates: its texgen (enabled texture or not), its matrix
    "raster_pos_current_coordinates": _raster_pos([]),
    "raster_pos_texture_matrix": _raster_pos(_MAT1),
    "raster_pos_texgen_units_disabled": _raster_pos(_RASTER_GEN + _MAT1),
    "raster_pos_texgen_units_enabled": _raster_pos(_TWO + _RASTER_GEN + _MAT1),
    "raster_pos_texgen_lit": _raster_pos(_TWO + _RASTER_GEN + _MAT1 + [["glEnable", "GL_LIGHTING"],
                                                                      ["glEnable", "GL_LIGHT0"]]),
    "window_pos_current_coordinates": _raster_pos(_MAT1, ("glWindowPos2f", 2, 3)),
    # feedback reports unit 0's coordinates (through its matrix only when it is enabled)
    "feedback_unit1_alone": _feedback(_T1 + _TEXMAT + [["glActiveTexture", _unit(0)]] + _TEXMAT),
    "feedback_unit1_alone_active": _feedback([["glActiveTexture", _unit(0)]] + _TEXMAT + _T1 + _TEXMAT),
    "feedback_two_units": _feedback(_TWO + _TEXMAT + [["glActiveTexture", _unit(0)], ["glMatrixMode", "GL_TEXTURE"],
                                                      ["glScalef", 2, 2, 2], ["glMatrixMode", "GL_MODELVIEW"]]),
    "feedback_two_units_texgen_unit1": _feedback(_TWO + _gen(1, "GL_S", "GL_OBJECT_LINEAR", [1, 2, 3, 4])
                                                 + [["glActiveTexture", _unit(0)]] + _TEXMAT, "GL_3D_COLOR_TEXTURE"),
    "feedback_two_units_texgen_both": _feedback(_TWO + _gen(1, "GL_S", "GL_OBJECT_LINEAR", [1, 2, 3, 4])
                                                + _gen(0, "GL_T", "GL_OBJECT_LINEAR", [0.5, 0, 1, 0]) + _TEXMAT),
    "feedback_texgen_on_disabled_unit0": _feedback(_T1 + _gen(0, "GL_T", "GL_OBJECT_LINEAR", [0.5, 0, 1, 0]) + _TEXMAT),
    # glMap1 / glMap2 with another unit active: GL_INVALID_OPERATION, after the enum and value checks
    "map_with_unit1_active": {"size": [4, 4], "ops": [["glActiveTexture", _unit(1)]] + [
        op for call in (["glMap2f", "GL_MAP2_VERTEX_3", 0, 1, 0, 1, [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]]],
                        ["glMap1f", "GL_MAP1_TEXTURE_COORD_2", 0, 1, [[0, 0], [1, 1]]],
                        ["glMap1f", 0x1234, 0, 1, [[0, 0, 0], [1, 1, 1]]],
                        ["glMap1f", "GL_MAP1_TEXTURE_COORD_2", 1, 1, [[0, 0], [1, 1]]],
                        ["glActiveTexture", _unit(9)], ["glMap1f", "GL_MAP1_COLOR_4", 0, 1, [[0, 0, 0, 1], [1, 1, 1, 1]]],
                        ["glActiveTexture", _unit(0)], ["glMap1f", "GL_MAP1_COLOR_4", 0, 1, [[0, 0, 0, 1], [1, 1, 1, 1]]])
        for op in (call, ["?err"])]},
}


@pytest.fixture(scope="module")
def both():
    return run_cases(CASES, lambda setup, groups: _program(setup, groups, QUERIES),
                     list(DRAWN.values()) + list(RECORDED.values()))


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


@pytest.mark.parametrize("name", list(RECORDED))
def test_unit_records_match_mesa(both, name):
    """Raster texture coordinates of every unit, feedback's unit 0 coordinates, glMap's
    errors with another unit active: Mesa's records (values, buffers, errors)."""
    k = len(CASES) + len(DRAWN) + list(RECORDED).index(name)
    mesa, ours = both[0][k], both[1][k]
    assert not [r for r in ours if "exc" in r]
    assert ours == mesa, name


def test_recorded_programs_are_not_vacuous(both):
    """(the raster coordinates differ between the units, the feedback buffers hold
    texture coordinates, and the glMap program makes GL_INVALID_OPERATION on Mesa)"""
    base = len(CASES) + len(DRAWN)
    names = list(RECORDED)
    rp = [r["value"] for r in both[0][base + names.index("raster_pos_texgen_units_enabled")] if "value" in r]
    assert len({tuple(v) for v in rp if isinstance(v, list) and len(v) == 4}) >= 4
    assert GL_INVALID_OPERATION in _errors(both[0][base + names.index("map_with_unit1_active")])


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


def test_texgen_and_cube_units_combine_without_warning(gl):
    """Texgen on several units and a cube map among several units are combined (no
    MultitextureWarning; their pixels: test_units_combine_as_mesa): unit 0 red, unit 1 a
    cube map in blue, modulated, with texgen on both units, draws black."""
    _two_units(gl)
    for unit in (gl.GL_TEXTURE0, gl.GL_TEXTURE1):
        gl.glActiveTexture(unit)
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 3)
    for f in range(6):
        gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, bytes([0, 0, 200, 255]))
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert bytes(_draw_quad(gl))[:3] == bytes([0, 0, 0])
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glDisable(gl.GL_TEXTURE_2D)
        assert bytes(_draw_quad(gl))[:3] == bytes([0, 0, 200])      # the cube map alone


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
