"""Mipmap API: level images, GL_TEXTURE_BASE_LEVEL / MAX_LEVEL / MIN_LOD / MAX_LOD /
LOD_BIAS / GL_GENERATE_MIPMAP parameters, glGetTexLevelParameteriv of any level, and
gluBuild2DMipmaps' levels and return codes, checked against real Mesa and libGLU with
the call programs of test_gl_errors.py (one Mesa subprocess for this file)."""
import numpy as np
import pytest

from test_gl_errors import GL_INVALID_VALUE, GL_NO_ERROR
from test_texture import _errors, _program as texture_program, assert_case_matches, run_cases


def _img(w, h, seed):
    rng = np.random.default_rng(seed)
    return {"np": rng.integers(0, 256, w * h * 3).tolist(), "dtype": "uint8"}


LEVELS = [["glBindTexture", "GL_TEXTURE_2D", 3], ["glPixelStorei", "GL_UNPACK_ALIGNMENT", 1]] + [
    ["glTexImage2D", "GL_TEXTURE_2D", k, "GL_RGB", 8 >> k, 4 >> k if k < 3 else 1, 0, "GL_RGB",
     "GL_UNSIGNED_BYTE", _img(8 >> k, 4 >> k if k < 3 else 1, k)] for k in range(4)]
LEVEL_QUERIES = [["=glGetTexLevelParameteriv", "GL_TEXTURE_2D", k, p]
                 for k in range(5) for p in ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_INTERNAL_FORMAT")]
PARAM_QUERIES = [["=glGetTexParameteriv", "GL_TEXTURE_2D", p] for p in (
    "GL_TEXTURE_BASE_LEVEL", "GL_TEXTURE_MAX_LEVEL", "GL_GENERATE_MIPMAP", "GL_TEXTURE_MIN_FILTER")] + [
    ["=glGetTexParameterfv", "GL_TEXTURE_2D", p] for p in (
        "GL_TEXTURE_MIN_LOD", "GL_TEXTURE_MAX_LOD", "GL_TEXTURE_LOD_BIAS")]

CASES = [
    ("levels_and_defaults", LEVELS, [[]]),
    ("parameters", LEVELS, [
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_BASE_LEVEL", 2]],
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAX_LEVEL", 5]],
        [["glTexParameterf", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_LOD", -2.5]],
        [["glTexParameterf", "GL_TEXTURE_2D", "GL_TEXTURE_MAX_LOD", 3.25]],
        [["glTexParameterf", "GL_TEXTURE_2D", "GL_TEXTURE_LOD_BIAS", 0.75]],
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_GENERATE_MIPMAP", 1]],
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_LINEAR_MIPMAP_NEAREST"]]]),
    ("bad_levels", LEVELS, [
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_BASE_LEVEL", -1]],
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAX_LEVEL", -3]],
        [["glTexImage2D", "GL_TEXTURE_2D", 15, "GL_RGB", 1, 1, 0, "GL_RGB", "GL_UNSIGNED_BYTE", None]],
        [["glTexImage2D", "GL_TEXTURE_2D", 14, "GL_RGB", 2, 1, 0, "GL_RGB", "GL_UNSIGNED_BYTE", None]],
        [["glTexSubImage2D", "GL_TEXTURE_2D", 4, 0, 0, 1, 1, "GL_RGB", "GL_UNSIGNED_BYTE", _img(1, 1, 9)]]]),
]


# GL_GENERATE_MIPMAP and glGenerateMipmap: a 12x10 base level (odd sides below it)
def _base(w=12, h=10, seed=5):
    return [["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", w, h, 0, "GL_RGB", "GL_UNSIGNED_BYTE", _img(w, h, seed)]]


GEN_SETUP = [["glBindTexture", "GL_TEXTURE_2D", 3], ["glPixelStorei", "GL_UNPACK_ALIGNMENT", 1]]
CASES += [
    ("generate_mipmap_parameter", GEN_SETUP, [
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_GENERATE_MIPMAP", 1]] + _base(),
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAX_LEVEL", 2]] + _base(9, 7, 6),   # levels 1, 2 only
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_BASE_LEVEL", 1]] + _base(9, 7, 7)]),  # not the base
    ("generate_mipmap_call", GEN_SETUP + _base(), [
        [["glGenerateMipmap", "GL_TEXTURE_2D"]],
        [["glGenerateMipmap", 0x1234]],
        [["glBindTexture", "GL_TEXTURE_2D", 4], ["glGenerateMipmap", "GL_TEXTURE_2D"]],    # no base image
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAX_LEVEL", 0], ["glGenerateMipmap", "GL_TEXTURE_2D"]],
        [["glBegin", "GL_POINTS"], ["glGenerateMipmap", "GL_TEXTURE_2D"], ["glEnd"]]]),
]


def _program(setup, groups):
    return texture_program(setup, groups, LEVEL_QUERIES + PARAM_QUERIES)


def _drawn(min_filter, params):
    """The 8x4 texture above drawn on an 8x4-pixel quad (lod 0) and a 4x2-pixel one
    (lod 1) of a 16x8 window: which levels a filter and its parameters use."""
    ops = LEVELS + [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", min_filter]]
    ops += [["glTexParameterf", "GL_TEXTURE_2D", p, v] for p, v in params]
    ops += [["glEnable", "GL_TEXTURE_2D"], ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_REPLACE"],
            ["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glOrtho", 0, 16, 0, 8, -1, 1],
            ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"]]
    for x0, x1, y1 in ((0, 8, 4), (10, 14, 2)):
        ops += [["glBegin", "GL_QUADS"], ["glTexCoord2f", 0, 0], ["glVertex2f", x0, 0],
                ["glTexCoord2f", 1, 0], ["glVertex2f", x1, 0], ["glTexCoord2f", 1, 1], ["glVertex2f", x1, y1],
                ["glTexCoord2f", 0, 1], ["glVertex2f", x0, y1], ["glEnd"]]
    return {"size": [16, 8], "ops": ops + [["?err"], ["?pixels"]]}


DRAWN = {
    "nearest_mipmap_nearest": _drawn("GL_NEAREST_MIPMAP_NEAREST", []),
    "linear_mipmap_linear": _drawn("GL_LINEAR_MIPMAP_LINEAR", []),
    "base_level_1": _drawn("GL_NEAREST_MIPMAP_LINEAR", [("GL_TEXTURE_BASE_LEVEL", 1)]),
    "max_level_1": _drawn("GL_LINEAR_MIPMAP_NEAREST", [("GL_TEXTURE_MAX_LEVEL", 1)]),
    "missing_level_incomplete": _drawn("GL_LINEAR_MIPMAP_LINEAR", [("GL_TEXTURE_MAX_LEVEL", 6)]),
    "max_below_base_incomplete": _drawn("GL_LINEAR_MIPMAP_LINEAR", [("GL_TEXTURE_BASE_LEVEL", 2),
                                                                     ("GL_TEXTURE_MAX_LEVEL", 1)]),
    "min_lod_max_lod": _drawn("GL_LINEAR_MIPMAP_LINEAR", [("GL_TEXTURE_MIN_LOD", 1.25), ("GL_TEXTURE_MAX_LOD", 1.75)]),
    "lod_bias": _drawn("GL_NEAREST_MIPMAP_LINEAR", [("GL_TEXTURE_LOD_BIAS", 0.6)]),
}


def _generated(setup):
    """A 12x10 texture whose levels ``setup`` generates, each level shown on its own quad
    (BASE_LEVEL = MAX_LEVEL = k, nearest filters, 2x2 pixels a texel) of a 64x24 window:
    every texel of every level is compared."""
    ops = GEN_SETUP + setup + [
        ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER", "GL_NEAREST"],
        ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_NEAREST_MIPMAP_NEAREST"],
        ["glEnable", "GL_TEXTURE_2D"], ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_REPLACE"],
        ["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glOrtho", 0, 64, 0, 24, -1, 1],
        ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"]]
    x0 = 0
    for k, (w, h) in enumerate(((12, 10), (6, 5), (3, 2), (1, 1))):
        ops += [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_BASE_LEVEL", k],
                ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAX_LEVEL", k],
                ["glBegin", "GL_QUADS"], ["glTexCoord2f", 0, 0], ["glVertex2f", x0, 0],
                ["glTexCoord2f", 1, 0], ["glVertex2f", x0 + 2 * w, 0], ["glTexCoord2f", 1, 1],
                ["glVertex2f", x0 + 2 * w, 2 * h], ["glTexCoord2f", 0, 1], ["glVertex2f", x0, 2 * h], ["glEnd"]]
        x0 += 2 * w + 2
    return {"size": [64, 24], "ops": ops + [["?err"], ["?pixels"]]}


DRAWN.update({
    "generated_by_parameter": _generated([["glTexParameteri", "GL_TEXTURE_2D", "GL_GENERATE_MIPMAP", 1]] + _base()),
    # a glTexSubImage2D of the base level regenerates the levels under GL_GENERATE_MIPMAP
    "regenerated_by_sub_image": _generated(
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_GENERATE_MIPMAP", 1]] + _base()
        + [["glTexSubImage2D", "GL_TEXTURE_2D", 0, 3, 2, 5, 4, "GL_RGB", "GL_UNSIGNED_BYTE", _img(5, 4, 8)]]),
    "generated_by_call": _generated(_base(12, 10, 9) + [["glGenerateMipmap", "GL_TEXTURE_2D"]]),
})
# (the 5th level 1x1 is missing: MAX_LEVEL 6 leaves the texture incomplete, as the
# default MAX_LEVEL 1000 does not: 8x4 has levels 0 .. 3)


@pytest.fixture(scope="module")
def both():
    return run_cases(CASES, _program, DRAWN.values())


@pytest.mark.parametrize("name", [c[0] for c in CASES])
def test_errors_and_state_match_mesa(both, name):
    assert_case_matches(both, CASES, name)


def test_cases_make_errors(both):
    seen = {e for rec in both[0][:len(CASES)] for e in _errors(rec)}
    assert GL_INVALID_VALUE in seen and GL_NO_ERROR in seen


@pytest.mark.parametrize("name", list(DRAWN))
def test_levels_drawn_match_mesa(both, name):
    """Which levels each filter, level range and LOD clamp samples: the pixels are Mesa's."""
    k = len(CASES) + list(DRAWN).index(name)
    mesa, ours = both
    assert not [r for r in ours[k] if "exc" in r]
    assert _errors(ours[k]) == _errors(mesa[k])
    assert mesa[k][-1]["pixels"] == ours[k][-1]["pixels"], name


# --------------------------------------------------------------------------- gluBuild2DMipmaps
def test_glu_return_codes_match_libglu():
    """Bad format, bad type and sizes below 1 give libGLU's codes, before any GL call."""
    from _libglu import require
    import ctypes
    lib = require()
    import pyfixedgl
    from pyfixedgl import GL, GLU
    pyfixedgl.Context(4, 4)
    data = (ctypes.c_ubyte * 64)()
    for args in ((GL.GL_TEXTURE_2D, 3, 2, 2, 0x1234, GL.GL_UNSIGNED_BYTE),
                 (GL.GL_TEXTURE_2D, 3, 2, 2, GL.GL_RGB, 0x1234),
                 (GL.GL_TEXTURE_2D, 3, 0, 2, GL.GL_RGB, GL.GL_UNSIGNED_BYTE),
                 (GL.GL_TEXTURE_2D, 3, 2, -1, GL.GL_RGB, GL.GL_UNSIGNED_BYTE),
                 (GL.GL_TEXTURE_2D, 3, 2, 2, GL.GL_STENCIL_INDEX, GL.GL_UNSIGNED_BYTE)):
        # these return before libGLU touches GL, so no context is needed on its side
        assert GLU.gluBuild2DMipmaps(*args, bytes(64)) == lib.gluBuild2DMipmaps(*args, data), args


def test_nearest_power_and_fit():
    from pyfixedgl.GLU import mipmap
    assert [mipmap.nearest_power(v) for v in (1, 2, 3, 5, 6, 7, 9, 11, 12, 13, 24, 40, 48, 300)] == \
        [1, 2, 4, 4, 8, 8, 8, 8, 16, 16, 32, 32, 64, 256]
