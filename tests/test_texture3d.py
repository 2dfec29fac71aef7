"""3D textures (GL 1.2) against real Mesa (one Mesa subprocess for this file, the call
programs of test_gl_errors.py): the image, sub-image and copy commands and their errors
(a bad depth, a non-power-of-two size, which GL 2 Mesa takes), the queries
(GL_TEXTURE_DEPTH, GL_TEXTURE_BINDING_3D, GL_MAX_3D_TEXTURE_SIZE, GL_TEXTURE_WRAP_R),
GL_PROXY_TEXTURE_3D, GL_UNPACK_IMAGE_HEIGHT / SKIP_IMAGES, generated levels
(GL_GENERATE_MIPMAP, glGenerateMipmap), the enable priority, and the pixels of every
filter and wrap, mipmapped 3D with a texture matrix, texgen R; plus glPushAttrib /
glPopAttrib, display lists and the multi-unit warning on pyfixedgl."""
import warnings

import numpy as np
import pytest

from test_gl_errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_NO_ERROR
from test_texture import _errors, _program as texture_program, assert_case_matches, assert_drawn_matches, gl, \
    run_cases  # noqa: F401

UB = "GL_UNSIGNED_BYTE"
T3 = "GL_TEXTURE_3D"


def _img(n, seed, comps=4):
    rng = np.random.default_rng(seed)
    return {"np": rng.integers(0, 256, n * comps).tolist(), "dtype": "uint8"}


def _image(w, h, d, level=0, internal="GL_RGBA", seed=1, border=0):
    return ["glTexImage3D", T3, level, internal, w, h, d, border, "GL_RGBA", UB, _img(max(w * h * d, 1), seed)]


TEX = [["glBindTexture", T3, 5], ["glPixelStorei", "GL_UNPACK_ALIGNMENT", 1], _image(4, 2, 3)]
_LEVEL = ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_DEPTH", "GL_TEXTURE_INTERNAL_FORMAT")
QUERIES = [
    ["=glGetIntegerv", "GL_TEXTURE_BINDING_3D"], ["=glGetIntegerv", "GL_MAX_3D_TEXTURE_SIZE"],
    *[["=glGetTexParameteriv", T3, p] for p in (
        "GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_WRAP_S", "GL_TEXTURE_WRAP_R", "GL_GENERATE_MIPMAP")],
    *[["=glGetTexLevelParameteriv", T3, k, p] for k in (0, 1, 2) for p in _LEVEL],
    *[["=glGetTexLevelParameteriv", "GL_PROXY_TEXTURE_3D", 0, p] for p in _LEVEL],
    ["=glGetTexLevelParameteriv", "GL_TEXTURE_2D", 0, "GL_TEXTURE_DEPTH"],
    ["=glIsEnabled", T3], ["=glIsTexture", 5],
    *[["=glGetIntegerv", p] for p in ("GL_UNPACK_IMAGE_HEIGHT", "GL_UNPACK_SKIP_IMAGES", "GL_PACK_IMAGE_HEIGHT",
                                      "GL_PACK_SKIP_IMAGES")],
]


def _program(setup, groups):
    return texture_program(setup, groups, QUERIES)


def _proxy(w, h, d, internal="GL_RGBA", level=0, border=0):
    return ["glTexImage3D", "GL_PROXY_TEXTURE_3D", level, internal, w, h, d, border, "GL_RGBA", UB, None]


_GET = [["=glGetTexImage", T3, k, f, t] for k in (0, 1) for f, t in (("GL_RGBA", UB), ("GL_RGB", "GL_FLOAT"))]

# (name, setup, [call group, ...]): each group is followed by glGetError and QUERIES
CASES = [
    ("image_and_queries", TEX, [[], _GET]),
    ("image_errors", TEX, [
        [_image(4, 2, -1)], [["glTexImage3D", T3, 0, "GL_RGBA", 4, 2, 4000, 0, "GL_RGBA", UB, None]],
        [_image(4, 2, 2, border=2)], [_image(4, 2, 2, level=-1)],
        [_image(4, 2, 2, level=12)], [_image(4, 2, 2, internal=5)], [_image(4, 2, 2, internal=0x1234)],
        [["glTexImage3D", "GL_TEXTURE_2D", 0, "GL_RGBA", 2, 2, 2, 0, "GL_RGBA", UB, _img(8, 1)]],
        [["glTexImage3D", T3, 0, "GL_RGBA", 2, 2, 2, 0, 0x1234, UB, _img(8, 1)]],
        [["glBegin", "GL_POINTS"], _image(2, 2, 2), ["glEnd"]]]),
    ("npot_and_border", TEX, [[_image(3, 5, 7)], [_image(5, 4, 3, border=1)], _GET, [_image(4, 4, 0)]]),
    ("bind_targets", TEX, [[["glBindTexture", "GL_TEXTURE_2D", 5]], [["glBindTexture", T3, 0]],
                           [["glBindTexture", T3, 5]], [["glDeleteTextures", [5]]]]),
    ("subimage", TEX, [
        [["glTexSubImage3D", T3, 0, 1, 0, 1, 2, 2, 2, "GL_RGBA", UB, _img(8, 7)]] + _GET,
        [["glTexSubImage3D", T3, 0, 0, 0, 2, 1, 1, 2, "GL_RGBA", UB, _img(2, 7)]],     # past the depth
        [["glTexSubImage3D", T3, 0, 0, 0, -1, 1, 1, 1, "GL_RGBA", UB, _img(1, 7)]],
        [["glTexSubImage3D", T3, 1, 0, 0, 0, 1, 1, 1, "GL_RGBA", UB, _img(1, 7)]],     # no level 1
        [["glTexSubImage3D", "GL_TEXTURE_2D", 0, 0, 0, 0, 1, 1, 1, "GL_RGBA", UB, _img(1, 7)]],
        [["glTexSubImage3D", T3, 0, 0, 0, 0, 0, 0, 0, "GL_RGBA", UB, None]]]),
    ("copy", TEX + [["glClearColor", 0.9, 0.2, 0.4, 0.6], ["glClear", "GL_COLOR_BUFFER_BIT"]], [
        [["glCopyTexSubImage3D", T3, 0, 1, 0, 2, 0, 0, 3, 2]] + _GET,
        [["glCopyTexSubImage3D", T3, 0, 0, 0, 3, 0, 0, 1, 1]],
        [["glCopyTexSubImage3D", T3, 0, 2, 1, 1, 6, 7, 2, 1]] + _GET,     # partly outside the window
        [["glCopyTexSubImage3D", T3, 1, 0, 0, 0, 0, 0, 1, 1]],
        [["glCopyTexSubImage3D", "GL_TEXTURE_2D", 0, 0, 0, 0, 0, 0, 1, 1]]]),
    ("proxy", [], [
        [_proxy(64, 32, 16)], [_proxy(4096, 4, 4)], [_proxy(2048, 2048, 112)], [_proxy(2048, 2048, 113)],
        [_proxy(1024, 1024, 447)], [_proxy(1024, 1024, 448)], [_proxy(1024, 1024, 1024, "GL_LUMINANCE")],
        [_proxy(1024, 1024, 512, "GL_LUMINANCE_ALPHA")], [_proxy(1024, 1024, 256, level=1)],
        [_proxy(4, 4, -1)], [_proxy(4, 4, 4, border=3)], [_proxy(4, 4, 4, internal=0x1234)]]),
    ("parameters", TEX, [
        [["glTexParameteri", T3, "GL_TEXTURE_WRAP_R", "GL_CLAMP"]],
        [["glTexParameteri", T3, "GL_TEXTURE_WRAP_R", "GL_CLAMP_TO_EDGE"]],
        [["glTexParameteri", T3, "GL_TEXTURE_WRAP_R", "GL_LINEAR"]],
        [["glTexParameteri", T3, "GL_TEXTURE_MIN_FILTER", "GL_LINEAR"]],
        [["glEnable", T3]], [["glDisable", T3]]]),
    ("pixel_store", [], [
        [["glPixelStorei", "GL_UNPACK_IMAGE_HEIGHT", 3]], [["glPixelStorei", "GL_UNPACK_SKIP_IMAGES", 2]],
        [["glPixelStorei", "GL_PACK_IMAGE_HEIGHT", 5]], [["glPixelStorei", "GL_PACK_SKIP_IMAGES", 1]],
        [["glPixelStorei", "GL_UNPACK_IMAGE_HEIGHT", -1]], [["glPixelStorei", "GL_PACK_SKIP_IMAGES", -2]]]),
    ("image_height_skip_images", [["glBindTexture", T3, 5], ["glPixelStorei", "GL_UNPACK_ALIGNMENT", 1]], [
        [["glPixelStorei", "GL_UNPACK_IMAGE_HEIGHT", 3],
         ["glTexImage3D", T3, 0, "GL_RGBA", 2, 2, 3, 0, "GL_RGBA", UB, _img(2 * 8, 4)]] + _GET,
        [["glPixelStorei", "GL_UNPACK_SKIP_IMAGES", 1], ["glPixelStorei", "GL_UNPACK_ALIGNMENT", 4],
         ["glPixelStorei", "GL_UNPACK_SKIP_ROWS", 1],
         ["glTexImage3D", T3, 0, "GL_RGB", 3, 2, 2, 0, "GL_RGB", UB, _img(40, 5, 3)]] + _GET,
        [["glPixelStorei", "GL_UNPACK_IMAGE_HEIGHT", 0],
         ["glTexSubImage3D", T3, 0, 1, 0, 0, 2, 1, 2, "GL_RGB", UB, _img(12, 6, 3)]] + _GET]),
    ("generate_mipmap", [["glBindTexture", T3, 5], ["glPixelStorei", "GL_UNPACK_ALIGNMENT", 1]], [
        [_image(8, 4, 4, seed=8), ["glGenerateMipmap", T3]] + _GET
        + [["=glGetTexImage", T3, k, "GL_RGBA", UB] for k in (2, 3)],
        [_image(5, 3, 7, seed=9), ["glGenerateMipmap", T3]] + _GET
        + [["=glGetTexImage", T3, k, "GL_RGBA", UB] for k in (2,)],
        [["glTexParameteri", T3, "GL_GENERATE_MIPMAP", 1], _image(4, 4, 2, internal="GL_LUMINANCE", seed=3)]
        + _GET,
        [["glTexSubImage3D", T3, 0, 0, 0, 1, 2, 2, 1, "GL_RGBA", UB, _img(4, 11)]] + _GET]),
]


def _quad(x, y, w, h, coords):
    """A w x h quad at (x, y) with the texture coordinates ``coords`` (four (s, t, r))."""
    ops = []
    for (vx, vy), tc in zip(((x, y), (x + w, y), (x + w, y + h), (x, y + h)), coords):
        ops += [["glTexCoord3f", *tc], ["glVertex2f", vx, vy]]
    return ops


_COORDS = ((-0.3, -0.2, -0.15), (1.3, -0.1, 0.4), (1.2, 1.25, 1.3), (-0.2, 1.1, 0.7))


def _drawn(ops, coords=_COORDS, size=16, draw=None):
    """``ops``, then a textured quad over the window (GL_REPLACE; the coordinates
    reach beyond [0, 1] on every axis, so the wraps show), and the pixels."""
    setup = [["glEnable", T3], ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_REPLACE"],
             ["glClearColor", 0, 0, 0, 0], ["glClear", "GL_COLOR_BUFFER_BIT"], ["glColor3f", 0.5, 0.25, 1.0],
             ["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glOrtho", 0, size, 0, size, -1, 1],
             ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"]]
    body = draw if draw is not None else [["glBegin", "GL_QUADS"]] + _quad(0, 0, size, size, coords) + [["glEnd"]]
    return {"size": [size, size], "ops": ops + setup + body + [["?err"], ["?pixels"]]}


def _filters(mn, mg):
    return [["glTexParameteri", T3, "GL_TEXTURE_MIN_FILTER", mn], ["glTexParameteri", T3, "GL_TEXTURE_MAG_FILTER", mg]]


def _wraps(s, t, r):
    return [["glTexParameteri", T3, "GL_TEXTURE_WRAP_S", s], ["glTexParameteri", T3, "GL_TEXTURE_WRAP_T", t],
            ["glTexParameteri", T3, "GL_TEXTURE_WRAP_R", r]]


_BORDER = [["glTexParameterfv", T3, "GL_TEXTURE_BORDER_COLOR", [0.2, 0.9, 0.4, 0.7]]]
_TEX = [["glBindTexture", T3, 5], ["glPixelStorei", "GL_UNPACK_ALIGNMENT", 1]]
_POT = _TEX + [_image(4, 4, 4, seed=21)]
_NPOT = _TEX + [_image(5, 3, 6, seed=22)]
# a full mipmap chain of 8x8x8 with levels of unrelated texels (so the level chosen shows)
_MIPS = _TEX + [_image(max(8 >> k, 1), max(8 >> k, 1), max(8 >> k, 1), level=k, seed=30 + k) for k in range(4)]
_MIPS_NPOT = _TEX + [_image(max(8 >> k, 1), max(4 >> k, 1), max(16 >> k, 1), level=k, seed=40 + k) for k in range(5)]
# a receding quad under a perspective projection, with a texture matrix (scale and shear of r)
_PERSPECTIVE = [["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glFrustum", -1, 1, -1, 1, 1, 20],
                ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"],
                ["glMatrixMode", "GL_TEXTURE"], ["glLoadIdentity"], ["glScalef", 3, 2, 2.5],
                ["glRotatef", 20, 0, 0, 1], ["glMatrixMode", "GL_MODELVIEW"],
                ["glBegin", "GL_QUADS"], ["glTexCoord3f", 0, 0, 0], ["glVertex3f", -1, -1, -1.2],
                ["glTexCoord3f", 1, 0, 0.3], ["glVertex3f", 1, -1, -1.2], ["glTexCoord3f", 1, 1, 1],
                ["glVertex3f", 1.5, 1, -15], ["glTexCoord3f", 0, 1, 0.6], ["glVertex3f", -1.5, 1, -15], ["glEnd"]]
# texgen on s, t and r (object linear) from a quad's positions: a "solid texture"
_TEXGEN = [["glTexGeni", c, "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR"] for c in ("GL_S", "GL_T", "GL_R")] + [
    ["glTexGenfv", "GL_S", "GL_OBJECT_PLANE", [0.07, 0.01, 0, 0.1]],
    ["glTexGenfv", "GL_T", "GL_OBJECT_PLANE", [0.0, 0.06, 0.0, -0.05]],
    ["glTexGenfv", "GL_R", "GL_OBJECT_PLANE", [0.03, 0.04, 0.0, 0.2]],
    ["glEnable", "GL_TEXTURE_GEN_S"], ["glEnable", "GL_TEXTURE_GEN_T"], ["glEnable", "GL_TEXTURE_GEN_R"]]
_TEX2D = [["glBindTexture", "GL_TEXTURE_2D", 6],
          ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 1, 1, 0, "GL_RGBA", UB, _img(1, 99)],
          ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_NEAREST"], ["glEnable", "GL_TEXTURE_2D"]]
_NEAREST = _filters("GL_NEAREST", "GL_NEAREST")
_LINEAR = _filters("GL_LINEAR", "GL_LINEAR")
DRAWN = {
    "nearest_repeat": _drawn(_POT + _NEAREST),
    "linear_repeat": _drawn(_POT + _LINEAR),
    "nearest_npot_repeat": _drawn(_NPOT + _NEAREST),
    "linear_npot_repeat": _drawn(_NPOT + _LINEAR),
    "linear_clamp_to_edge": _drawn(_POT + _LINEAR + _wraps("GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_EDGE",
                                                           "GL_CLAMP_TO_EDGE")),
    "linear_clamp_r_only": _drawn(_POT + _LINEAR + _BORDER + _wraps("GL_REPEAT", "GL_REPEAT", "GL_CLAMP")),
    "linear_clamp": _drawn(_NPOT + _LINEAR + _BORDER + _wraps("GL_CLAMP", "GL_CLAMP", "GL_CLAMP")),
    "nearest_clamp": _drawn(_POT + _NEAREST + _BORDER + _wraps("GL_CLAMP", "GL_REPEAT", "GL_CLAMP")),
    "linear_mixed_wraps_npot": _drawn(_NPOT + _LINEAR + _wraps("GL_CLAMP_TO_EDGE", "GL_REPEAT", "GL_REPEAT")),
    "luminance_modulate": _drawn(_TEX + [["glTexImage3D", T3, 0, "GL_LUMINANCE", 4, 2, 4, 0, "GL_LUMINANCE", UB,
                                          _img(32, 23, 1)], ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE",
                                                              "GL_MODULATE"]] + _LINEAR),
    "over_2d": _drawn(_TEX2D + _POT + _NEAREST),
    "incomplete_uses_2d": _drawn(_TEX2D + _POT),             # default min filter, no levels
    "mip_linear_linear": _drawn(_MIPS + _filters("GL_LINEAR_MIPMAP_LINEAR", "GL_LINEAR"), draw=_PERSPECTIVE),
    "mip_nearest_nearest": _drawn(_MIPS + _filters("GL_NEAREST_MIPMAP_NEAREST", "GL_NEAREST"), draw=_PERSPECTIVE),
    "mip_linear_nearest_mag_nearest": _drawn(_MIPS + _filters("GL_LINEAR_MIPMAP_NEAREST", "GL_NEAREST"),
                                             draw=_PERSPECTIVE),
    "mip_nearest_linear_clamp": _drawn(_MIPS + _BORDER + _filters("GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR")
                                       + _wraps("GL_CLAMP", "GL_CLAMP", "GL_CLAMP"), draw=_PERSPECTIVE),
    "mip_npot_chain": _drawn(_MIPS_NPOT + _filters("GL_LINEAR_MIPMAP_LINEAR", "GL_LINEAR"), draw=_PERSPECTIVE),
    "min_linear_mag_nearest": _drawn(_MIPS + _filters("GL_LINEAR", "GL_NEAREST"), draw=_PERSPECTIVE),
    "mip_lod_bias": _drawn(_MIPS + _filters("GL_LINEAR_MIPMAP_LINEAR", "GL_LINEAR")
                           + [["glTexParameterf", T3, "GL_TEXTURE_LOD_BIAS", 0.7],
                              ["glTexParameterf", T3, "GL_TEXTURE_MAX_LOD", 2.2]], draw=_PERSPECTIVE),
    "generated_mipmaps": _drawn(_TEX + [["glTexParameteri", T3, "GL_GENERATE_MIPMAP", 1], _image(8, 8, 8, seed=50)]
                                + _filters("GL_LINEAR_MIPMAP_LINEAR", "GL_LINEAR"), draw=_PERSPECTIVE),
    "texgen_r": _drawn(_NPOT + _LINEAR + _TEXGEN),
    "alpha_decal_blend": _drawn(_TEX + [["glTexImage3D", T3, 0, "GL_LUMINANCE_ALPHA", 4, 4, 2, 0,
                                         "GL_LUMINANCE_ALPHA", UB, _img(32, 24, 2)],
                                        ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_BLEND"],
                                        ["glTexEnvfv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR", [0.9, 0.3, 0.1, 0.6]]]
                                + _LINEAR + _wraps("GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_REPEAT") + _BORDER),
    "combine": _drawn(_NPOT + _LINEAR + [
        ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_COMBINE"],
        ["glTexEnvi", "GL_TEXTURE_ENV", "GL_COMBINE_RGB", "GL_ADD_SIGNED"],
        ["glTexEnvi", "GL_TEXTURE_ENV", "GL_SOURCE1_RGB", "GL_PRIMARY_COLOR"]]),
    "border_image": _drawn(_TEX + [_image(6, 4, 4, border=1, seed=25)] + _LINEAR + _BORDER
                           + _wraps("GL_CLAMP", "GL_CLAMP", "GL_CLAMP")),
    "mip_nearest_clamp_to_edge_npot": _drawn(_MIPS_NPOT + _filters("GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR")
                                             + _wraps("GL_CLAMP_TO_EDGE", "GL_CLAMP", "GL_CLAMP_TO_EDGE")
                                             + _BORDER, draw=_PERSPECTIVE),
    "mip_large_window": _drawn(_MIPS + _filters("GL_LINEAR_MIPMAP_LINEAR", "GL_NEAREST"), draw=_PERSPECTIVE,
                               size=48),
    "q_not_one": _drawn(_POT + _LINEAR, draw=[["glBegin", "GL_QUADS"]] + [
        op for (x, y), (s, t, r), q in zip(((0, 0), (16, 0), (16, 16), (0, 16)),
                                           ((-0.3, -0.2, 0.1), (1.3, -0.1, 0.4), (1.2, 1.25, 1.3), (-0.2, 1.1, 0.7)),
                                           (1.0, 2.0, 0.5, 1.5))
        for op in (["glTexCoord4f", s * q, t * q, r * q, q], ["glVertex2f", x, y])] + [["glEnd"]]),
    "sub_image_and_copy": _drawn(_POT + _NEAREST + [
        ["glTexSubImage3D", T3, 0, 1, 1, 1, 2, 2, 2, "GL_RGBA", UB, _img(8, 60)],
        ["glClearColor", 0.9, 0.1, 0.4, 1.0], ["glClear", "GL_COLOR_BUFFER_BIT"],
        ["glCopyTexSubImage3D", T3, 0, 0, 2, 3, 0, 0, 3, 2]]),
}


# a 3D texture among several units (raster._unit_sample's TP_3D row): unit 0's and unit 1's
# own coordinates (glMultiTexCoord), the 3D unit before or after a 2D one, two 3D units
def _unit(k, ops):
    return [["glActiveTexture", f"GL_TEXTURE0+{k}"]] + ops


def _multi_quad(coords0, coords1, z=None):
    ops = [["glBegin", "GL_QUADS"]]
    for j, (x, y) in enumerate(((0, 0), (16, 0), (16, 16), (0, 16))):
        ops += [["glMultiTexCoord3f", "GL_TEXTURE0", *coords0[j]], ["glMultiTexCoord3f", "GL_TEXTURE1", *coords1[j]],
                ["glVertex3f", x, y, 0] if z is None else ["glVertex3f", x / 8 - 1, y / 8 - 1, z[j]]]
    return ops + [["glEnd"]]


_MODULATE = [["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_MODULATE"]]
_TEX2D_4 = [["glBindTexture", "GL_TEXTURE_2D", 6],
            ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 4, 4, 0, "GL_RGBA", UB, _img(16, 98)],
            ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_LINEAR"], ["glEnable", "GL_TEXTURE_2D"]]
_REVERSED = tuple((1.1 - s, t * 0.8 + 0.1, 1.2 - r) for s, t, r in _COORDS)
_RECEDING = [["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glFrustum", -1, 1, -1, 1, 1, 20],
             ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"]]
DRAWN.update({
    "unit1_3d_over_unit0_2d": _drawn(_TEX2D_4 + _unit(1, _POT + _LINEAR + [["glEnable", T3]] + _MODULATE)
                                     + _unit(0, []),
                                     draw=_multi_quad(_REVERSED, _COORDS)),
    "unit0_3d_under_unit1_2d_combine": _drawn(_NPOT + _NEAREST + _unit(1, _TEX2D_4 + [
        ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_COMBINE"],
        ["glTexEnvi", "GL_TEXTURE_ENV", "GL_COMBINE_RGB", "GL_INTERPOLATE"],
        ["glTexEnvi", "GL_TEXTURE_ENV", "GL_SOURCE0_RGB", "GL_TEXTURE0"],
        ["glTexEnvi", "GL_TEXTURE_ENV", "GL_SOURCE1_RGB", "GL_PREVIOUS"],
        ["glTexEnvi", "GL_TEXTURE_ENV", "GL_SOURCE2_RGB", "GL_TEXTURE"]]) + _unit(0, []),
        draw=_multi_quad(_COORDS, _REVERSED)),
    "two_3d_units_mip_perspective_texgen": _drawn(
        _MIPS + _filters("GL_LINEAR_MIPMAP_LINEAR", "GL_LINEAR") + _unit(1, [
            ["glBindTexture", T3, 7], _image(5, 3, 6, seed=61)] + _filters("GL_LINEAR", "GL_LINEAR")
            + [["glEnable", T3]] + _MODULATE + _TEXGEN) + _unit(0, []),
        draw=_RECEDING + _multi_quad(_COORDS, _COORDS, z=(-1.2, -1.2, -15, -15))),
})


@pytest.fixture(scope="module")
def both():
    return run_cases(CASES, _program, DRAWN.values())


@pytest.mark.parametrize("name", [c[0] for c in CASES])
def test_errors_and_state_match_mesa(both, name):
    """Error codes per call group and every query after each group are Mesa's."""
    assert_case_matches(both, CASES, name)


def test_cases_make_errors(both):
    """The cases make each error on Mesa's side (the comparisons are not vacuous)."""
    seen = {e for rec in both[0][:len(CASES)] for e in _errors(rec)}
    assert {GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION, GL_NO_ERROR} <= seen


@pytest.mark.parametrize("name", list(DRAWN))
def test_drawn_matches_mesa(both, name):
    """Every pixel of the drawn program is Mesa's."""
    mesa = assert_drawn_matches(both, CASES, DRAWN, name)
    px = np.reshape(mesa[-1]["pixels"], (-1, 4))
    if name == "incomplete_uses_2d":     # (the 2D texture's one texel everywhere, not the background)
        assert len(set(map(tuple, px))) == 1 and tuple(px[0]) != (0, 0, 0, 0)
    else:
        assert len(set(map(tuple, px))) > 4        # (not vacuous: the texture shows)


# --------------------------------------------------------------------------- pyfixedgl only
def _texture(gl, name=3, size=(2, 2, 2)):
    gl.glBindTexture(gl.GL_TEXTURE_3D, name)
    w, h, d = size
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, w, h, d, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    bytes(range(4 * w * h * d)))


def test_glerror_names_the_function(gl):
    _texture(gl)
    for call, args, err in (
            (gl.glTexImage3D, (gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 2, 2, -1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None),
             gl.GL_INVALID_VALUE),
            (gl.glTexSubImage3D, (gl.GL_TEXTURE_3D, 0, 0, 0, 1, 1, 1, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                                  bytes(8)), gl.GL_INVALID_VALUE),
            (gl.glCopyTexSubImage3D, (gl.GL_TEXTURE_2D, 0, 0, 0, 0, 0, 0, 1, 1), gl.GL_INVALID_ENUM),
            (gl.glBindTexture, (gl.GL_TEXTURE_2D, 3), gl.GL_INVALID_OPERATION)):
        with pytest.raises(gl.GLError) as e:
            call(*args)
        assert e.value.err == err
        assert e.value.baseOperation.__name__ == call.__name__
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_3D) == 3


def test_push_pop_texture_and_enable_bits_keep_the_3d_texture(gl):
    from test_cubemap import assert_push_pop_keeps
    assert_push_pop_keeps(gl, gl.GL_TEXTURE_3D, gl.GL_TEXTURE_BINDING_3D)


def test_display_list_keeps_the_image_of_compile_time(gl):
    from pyfixedgl.api import texture as T
    c = __import__("pyfixedgl").context.current()
    gl.glBindTexture(gl.GL_TEXTURE_3D, 4)
    img = np.full((2, 2, 2, 3), 200, np.uint8)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGB, 2, 2, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, img)
    gl.glEnable(gl.GL_TEXTURE_3D)
    gl.glEndList()
    obj = T.state(c).bound(gl.GL_TEXTURE_3D)
    assert 0 not in obj.images and not gl.glIsEnabled(gl.GL_TEXTURE_3D)     # GL_COMPILE
    img[:] = 7
    gl.glCallList(lst)
    assert obj.images[0].texels.shape == (4, 2, 4) and (obj.images[0].texels[..., :3] == 200).all()
    assert gl.glIsEnabled(gl.GL_TEXTURE_3D)
    assert gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_3D, 0, gl.GL_TEXTURE_DEPTH) == 2


def test_3d_texture_kernels(gl):
    """A 3D texture selects its own kernel variants (6, 7 with a level of detail; r
    interpolated as for a cube map), so that the cube map kernels do not compile its
    samplers."""
    from pyfixedgl.api import texture as T
    from pyfixedgl.pipeline import texture as PT
    c = __import__("pyfixedgl").context.current()
    _texture(gl)
    gl.glEnable(gl.GL_TEXTURE_3D)
    assert T.stage(c) is None                                  # mipmap-incomplete
    gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    st = T.stage(c)
    assert st.kernel == 6 and st.ncoords == 4 and st.tp[PT.TP_3D] == 1 and st.tp[PT.TP_DEPTH] == 2
    gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    assert T.stage(c).kernel == 7


def test_multi_unit_kernel_compiles_3d_sampling_only_with_a_3d_unit(gl):
    """A draw with several units selects kernel 8 when one of them is a 3D texture and 5
    otherwise: raster._unit_sample then gets ``unit3d`` None, which prunes its 3D
    sampling (it made every multi-unit kernel's compilation 14-27 s longer)."""
    from pyfixedgl.api import multitexture as M
    c = __import__("pyfixedgl").context.current()
    _texture(gl)
    gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 5)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(range(16)))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glEnable(gl.GL_TEXTURE_2D)            # (unit 0: its 2D target is incomplete, 3D off)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 5)
    assert M._multi_state(c, (0, 1))[0].kernel == 5
    gl.glEnable(gl.GL_TEXTURE_3D)            # (unit 0 now samples its 3D texture)
    assert M._multi_state(c, (0, 1))[0].kernel == 8


# --------------------------------------------------------------------------- gluBuild3DMipmaps
# (against the real libGLU 9.0: PyOpenGL's GLU in the Mesa subprocess)
_rng = np.random.default_rng(20261225)
_GLU_BUFFER = 8192


def _glu_data(type):
    if type == "GL_FLOAT":     # (floats in [0, 1]: libGLU's conversion of others is undefined C)
        return {"ct": "GLubyte", "v": np.frombuffer(_rng.random(_GLU_BUFFER // 4).astype(np.float32).tobytes(),
                                                    np.uint8).tolist()}
    return {"ct": "GLubyte", "v": _rng.integers(0, 256, _GLU_BUFFER).tolist()}


def _glu_store(alignment=4, row_length=0, skip_rows=0, skip_pixels=0, skip_images=0, image_height=0, swap=0):
    return [["glPixelStorei", f"GL_UNPACK_{p}", v] for p, v in (
        ("ALIGNMENT", alignment), ("ROW_LENGTH", row_length), ("SKIP_ROWS", skip_rows),
        ("SKIP_PIXELS", skip_pixels), ("SKIP_IMAGES", skip_images), ("IMAGE_HEIGHT", image_height),
        ("SWAP_BYTES", swap))]


def _glu(call, store=()):
    """The builder's call, its return code, then every level's texels and sizes and the
    unpack state it must leave."""
    reads = [["=glGetTexImage", T3, k, "GL_RGBA", UB] for k in range(5)] + [["?err"]] + [
        ["=glGetTexLevelParameteriv", T3, k, p] for k in range(6)
        for p in ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_DEPTH")]
    after = [["=glGetIntegerv", f"GL_UNPACK_{p}"] for p in (
        "ALIGNMENT", "ROW_LENGTH", "SKIP_ROWS", "SKIP_PIXELS", "SKIP_IMAGES", "IMAGE_HEIGHT", "SWAP_BYTES")]
    return {"size": [4, 4], "ops": [["glBindTexture", T3, 3]] + list(store) + [call, ["?err"]] + reads + after}


def _build3d(fmt, type, w, h, d, store=(), levels=None, internal="GL_RGBA"):
    if levels is None:
        return _glu(["=gluBuild3DMipmaps", T3, internal, w, h, d, fmt, type, _glu_data(type)], store)
    return _glu(["=gluBuild3DMipmapLevels", T3, internal, w, h, d, fmt, type, *levels, _glu_data(type)], store)


GLU_BUILDS = {
    "ubyte_rgba_pot": _build3d("GL_RGBA", UB, 4, 4, 4),
    "ubyte_rgba_slices": _build3d("GL_RGBA", UB, 8, 2, 4),          # the 2x1x2 / 1x2x2 boxes, then pairs
    "ubyte_rgba_columns": _build3d("GL_RGBA", UB, 2, 1, 8),
    "ubyte_rgba_flat": _build3d("GL_RGBA", UB, 8, 4, 1),             # depth 1: the 2D halving
    "ubyte_rgba_depth_first": _build3d("GL_RGBA", UB, 1, 4, 16),
    "ubyte_rgb_npot": _build3d("GL_RGB", UB, 5, 3, 6, store=_glu_store(alignment=1)),
    "ubyte_rgba_npot_cube": _build3d("GL_RGBA", UB, 3, 3, 3),
    # (alignment 1: libGLU loads its levels tightly packed under the caller's alignment,
    # so GL would read the rows of a narrow luminance level partly from the heap)
    "ubyte_luminance": _build3d("GL_LUMINANCE", UB, 4, 8, 2, store=_glu_store(alignment=1), internal="GL_LUMINANCE"),
    "byte_rgba": _build3d("GL_RGBA", "GL_BYTE", 4, 2, 4),
    "ushort_rgba_npot": _build3d("GL_RGBA", "GL_UNSIGNED_SHORT", 6, 4, 3),
    "short_rgba": _build3d("GL_RGBA", "GL_SHORT", 4, 4, 2),
    "uint_rgba": _build3d("GL_RGBA", "GL_UNSIGNED_INT", 2, 4, 4),
    "int_rgba_npot": _build3d("GL_RGBA", "GL_INT", 3, 2, 5),
    "float_rgba": _build3d("GL_RGBA", "GL_FLOAT", 4, 4, 4),
    "float_rgb_npot": _build3d("GL_RGB", "GL_FLOAT", 7, 3, 2),
    "ubyte_store_skips": _build3d("GL_RGBA", UB, 4, 2, 4, store=_glu_store(4, 6, 1, 2, 1, 3)),
    "ubyte_store_npot_skips": _build3d("GL_RGBA", UB, 3, 2, 3, store=_glu_store(8, 5, 1, 1, 2, 4)),
    "ushort_swapped": _build3d("GL_RGBA", "GL_UNSIGNED_SHORT", 4, 2, 2, store=_glu_store(2, swap=1)),
    "levels": _build3d("GL_RGBA", UB, 8, 4, 2, levels=(1, 2, 3)),
    "levels_all": _build3d("GL_RGBA", UB, 4, 4, 8, levels=(0, 0, 3)),
    "levels_illegal": _build3d("GL_RGBA", UB, 4, 4, 4, levels=(2, 1, 3)),
    "levels_too_many": _build3d("GL_RGBA", UB, 4, 4, 4, levels=(0, 0, 3)),
    "bad_format": _build3d(0x1234, UB, 4, 4, 4),
    "zero_depth": _build3d("GL_RGBA", UB, 4, 4, 0),
    "bitmap": _build3d("GL_COLOR_INDEX", "GL_BITMAP", 4, 4, 4),
    # packed pixel types (halveImagePackedPixel3D / Slice, the 2D halving at depth 1,
    # gluScaleImage3D of an image of another size), read back from Mesa's RGBA8 levels
    "packed_332_pot": _build3d("GL_RGB", "GL_UNSIGNED_BYTE_3_3_2", 4, 4, 4, store=_glu_store(alignment=1)),
    # (alignments that make GL read no level's rows past libGLU's buffer: a narrow
    # level is loaded tightly packed under the caller's alignment)
    "packed_233rev_slices": _build3d("GL_RGB", "GL_UNSIGNED_BYTE_2_3_3_REV", 2, 4, 8, store=_glu_store(alignment=1)),
    "packed_565_columns": _build3d("GL_RGB", "GL_UNSIGNED_SHORT_5_6_5", 2, 1, 8, store=_glu_store(alignment=2)),
    # (the vertical and horizontal slices' walks read past the image: the caller's bytes)
    "packed_565rev_vertical": _build3d("GL_RGB", "GL_UNSIGNED_SHORT_5_6_5_REV", 1, 4, 4, store=_glu_store(alignment=2)),
    "packed_4444_horizontal": _build3d("GL_RGBA", "GL_UNSIGNED_SHORT_4_4_4_4", 8, 1, 2, store=_glu_store(alignment=2)),
    "packed_4444_flat": _build3d("GL_RGBA", "GL_UNSIGNED_SHORT_4_4_4_4", 8, 4, 1),
    "packed_4444rev_npot": _build3d("GL_RGBA", "GL_UNSIGNED_SHORT_4_4_4_4_REV", 5, 3, 6, store=_glu_store(alignment=2)),
    "packed_5551_skips": _build3d("GL_RGBA", "GL_UNSIGNED_SHORT_5_5_5_1", 4, 2, 4, store=_glu_store(4, 6, 1, 2, 1, 3)),
    "packed_1555rev_bgra": _build3d("GL_BGRA", "GL_UNSIGNED_SHORT_1_5_5_5_REV", 4, 4, 2),
    "packed_8888": _build3d("GL_RGBA", "GL_UNSIGNED_INT_8_8_8_8", 4, 4, 8),
    "packed_8888rev_npot_skips": _build3d("GL_BGRA", "GL_UNSIGNED_INT_8_8_8_8_REV", 3, 2, 3,
                                          store=_glu_store(8, 5, 1, 1, 2, 4)),
    "packed_1010102_levels": _build3d("GL_RGBA", "GL_UNSIGNED_INT_10_10_10_2", 8, 4, 2, levels=(1, 2, 3)),
    "packed_2101010rev_depth_first": _build3d("GL_RGBA", "GL_UNSIGNED_INT_2_10_10_10_REV", 1, 4, 16),
    "packed_bad_format": _build3d("GL_RGBA", "GL_UNSIGNED_BYTE_3_3_2", 4, 4, 4),
}


# glGetTexImage of a 3D level into a pack buffer through GL_PACK_IMAGE_HEIGHT /
# GL_PACK_SKIP_IMAGES (and the 2D pack state), then the buffer's bytes; ours also without a
# buffer (PyOpenGL's array: the first bytes of that layout; not run on Mesa, which writes
# the rest past the array's end)
_PACK = "GL_PIXEL_PACK_BUFFER"


def _pack_read(image_height=0, skip_images=0, skip_rows=0, skip_pixels=0, row_length=0, alignment=4,
               fmt="GL_RGBA", type=UB):
    store = [["glPixelStorei", f"GL_PACK_{p}", v] for p, v in (
        ("IMAGE_HEIGHT", image_height), ("SKIP_IMAGES", skip_images), ("SKIP_ROWS", skip_rows),
        ("SKIP_PIXELS", skip_pixels), ("ROW_LENGTH", row_length), ("ALIGNMENT", alignment))]
    return {"size": [4, 4], "ops": [["glBindTexture", T3, 3], ["glPixelStorei", "GL_UNPACK_ALIGNMENT", 1],
                                    _image(3, 2, 3, seed=70)] + store + [
        ["glGenBuffers", 1], ["glBindBuffer", _PACK, 1], ["glBufferData", _PACK, 1024, None, "GL_STREAM_READ"],
        ["glGetTexImage", T3, 0, fmt, type, 4], ["?err"], ["=glGetBufferSubData", _PACK, 0, 1024],
        ["glBufferData", _PACK, 64, None, "GL_STREAM_READ"],
        ["glGetTexImage", T3, 0, fmt, type, 4], ["?err"],       # (past the buffer's end)
        ["glBindBuffer", _PACK, 0]]}


PACK_READS = {
    "tight": _pack_read(),
    "image_height": _pack_read(image_height=3),
    "skip_images": _pack_read(skip_images=2),
    "image_height_skip_images_rows_pixels": _pack_read(4, 1, 1, 2, 5, alignment=8),
    "float_rgb": _pack_read(3, 1, fmt="GL_RGB", type="GL_FLOAT"),
}


@pytest.fixture(scope="module")
def glu_both():
    from test_gl_errors import run_on_mesa, run_on_ours
    programs = list(GLU_BUILDS.values()) + list(PACK_READS.values())
    out = dict(zip(list(GLU_BUILDS) + list(PACK_READS), zip(run_on_mesa(programs), run_on_ours(programs))))
    return out


@pytest.mark.parametrize("name", list(PACK_READS))
def test_get_tex_image_3d_packs_images_as_mesa(glu_both, name):
    """The pack buffer's bytes and the errors are Mesa's; without a buffer our return is
    the first bytes of the same layout."""
    mesa, ours = glu_both[name]
    assert mesa == ours, [(i, m, o) for i, (m, o) in enumerate(zip(mesa, ours)) if m != o][:2]
    laid = np.array(mesa[-5]["value"], np.uint8)        # (the layout from offset 4)
    assert laid.any()
    import pyfixedgl
    import pyfixedgl.GL as G
    pyfixedgl.Context(4, 4)
    ops = [op for op in PACK_READS[name]["ops"] if op[0] == "glPixelStorei" or op[0] == "glBindTexture"
           or op[0] == "glTexImage3D"]
    from test_gl_errors import _decode
    for op in ops:
        getattr(G, op[0])(*[_decode(G, a) for a in op[1:]])
    fmt, typ = (_decode(G, a) for a in PACK_READS[name]["ops"][-7][3:5])
    r = G.glGetTexImage(G.GL_TEXTURE_3D, 0, fmt, typ)
    raw = np.frombuffer(bytes(r) if isinstance(r, bytes) else np.ascontiguousarray(r).tobytes(), np.uint8)
    assert (raw == laid[4:4 + raw.size]).all()


@pytest.mark.parametrize("name", list(GLU_BUILDS))
def test_glu_build_3d_mipmaps_match_libglu(glu_both, name):
    """The return code, every level's texels and sizes, the GL errors and the unpack state
    afterwards are libGLU's on Mesa."""
    mesa, ours = glu_both[name]
    assert not [r for r in ours if "exc" in r], [r for r in ours if "exc" in r]
    assert len(mesa) == len(ours)
    for i, (m, o) in enumerate(zip(mesa, ours)):
        if m != o and isinstance(m.get("value"), list) and isinstance(o.get("value"), list) \
                and len(m["value"]) == len(o["value"]):
            diff = [(j, a, b) for j, (a, b) in enumerate(zip(m["value"], o["value"])) if a != b]
            raise AssertionError(f"{name} record {i}: {len(diff)} values differ (index, Mesa, ours): {diff[:8]}")
        assert m == o, (name, i, m, o)


def test_glu_builds_are_not_vacuous(glu_both):
    """(the builds load levels, and the error cases return their codes)"""
    def code(name):
        return next(r["value"][0] for r in glu_both[name][0] if "value" in r)
    codes = {n: code(n) for n in glu_both}
    assert codes["ubyte_rgba_pot"] == 0 and len(glu_both["ubyte_rgba_pot"][0][3]["value"]) == 4 * 4 * 4 * 4
    assert codes["levels_illegal"] == codes["zero_depth"] == 100901 and codes["bad_format"] == 100900


# --------------------------------------------------------------------------- conformance scenes
@pytest.mark.parametrize("name", [n for n in __import__("conformance.scenes", fromlist=["all_scenes"]).all_scenes()
                                  if n.startswith("texture3d_")])
def test_conformance_scene_is_exact(name):
    """The 3D texture scenes (conformance/scenes/texture3d.py): every byte llvmpipe's."""
    from test_conformance import assert_scene_is_exact
    assert_scene_is_exact(name)
