"""1D textures and copies from the framebuffer into textures: errors, state, queries and
the texels a copy stores, checked against real Mesa with the call programs of
test_gl_errors.py (one Mesa subprocess for this file), plus glPushAttrib/glPopAttrib and
display lists on pyfixedgl."""
import numpy as np
import pytest

from test_gl_errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_NO_ERROR
from test_texture import _errors, _program as texture_program, assert_case_matches, assert_drawn_matches, gl, \
    run_cases  # noqa: F401


def _img(n, seed, comps=4):
    rng = np.random.default_rng(seed)
    return {"np": rng.integers(0, 256, n * comps).tolist(), "dtype": "uint8"}


UB = "GL_UNSIGNED_BYTE"
TEX1D = [["glBindTexture", "GL_TEXTURE_1D", 5], ["glPixelStorei", "GL_UNPACK_ALIGNMENT", 1],
         ["glTexImage1D", "GL_TEXTURE_1D", 0, "GL_RGBA", 4, 0, "GL_RGBA", UB, _img(4, 1)]]
TEX2D = [["glBindTexture", "GL_TEXTURE_2D", 6],
         ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 8, 4, 0, "GL_RGBA", UB, _img(32, 2)]]
# the framebuffer copied from: four colours in the quarters of the 8x8 window
FILL = [["glClearColor", 0.2, 0.4, 0.6, 0.8], ["glClear", "GL_COLOR_BUFFER_BIT"], ["glEnable", "GL_SCISSOR_TEST"]]
for _x, _y, _c in ((4, 0, (0.9, 0.5, 0.1, 0.3)), (0, 4, (1.0, 0.0, 0.5, 1.0)), (4, 4, (0.1, 0.7, 0.3, 0.6))):
    FILL += [["glScissor", _x, _y, 4, 4], ["glClearColor", *_c], ["glClear", "GL_COLOR_BUFFER_BIT"]]
FILL += [["glScissor", 2, 1, 1, 5], ["glClearColor", 0.0, 0.0, 1.0, 1.0], ["glClear", "GL_COLOR_BUFFER_BIT"],
         ["glDisable", "GL_SCISSOR_TEST"]]

_LEVEL = ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_INTERNAL_FORMAT", "GL_TEXTURE_BORDER")
QUERIES = [
    ["=glGetIntegerv", "GL_TEXTURE_BINDING_1D"], ["=glGetIntegerv", "GL_TEXTURE_BINDING_2D"],
    *[["=glGetTexParameteriv", "GL_TEXTURE_1D", p] for p in (
        "GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER", "GL_TEXTURE_WRAP_S", "GL_TEXTURE_WRAP_T")],
    ["=glGetTexParameterfv", "GL_TEXTURE_1D", "GL_TEXTURE_BORDER_COLOR"],
    ["=glGetTexParameteriv", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER"],
    ["=glGetTexParameteriv", "GL_TEXTURE_2D", "GL_TEXTURE_WRAP_S"],
    *[["=glGetTexLevelParameteriv", t, k, p] for t in ("GL_TEXTURE_1D", "GL_TEXTURE_2D") for k in (0, 1)
      for p in _LEVEL],
    ["=glIsEnabled", "GL_TEXTURE_1D"], ["=glIsEnabled", "GL_TEXTURE_2D"],
    ["=glIsTexture", 5], ["=glIsTexture", 6],
]


def _tex1d(level, internal, width, border=0, fmt="GL_RGBA", data=None, target="GL_TEXTURE_1D"):
    return ["glTexImage1D", target, level, internal, width, border, fmt, UB,
            _img(max(width, 1), level + 7) if data is None else data]


# (name, setup, [call group, ...]): each group is followed by glGetError and QUERIES
CASES = [
    ("image1d_and_queries", TEX1D, [[]]),
    ("image1d_levels", TEX1D, [[_tex1d(1, "GL_LUMINANCE", 2)], [_tex1d(1, "GL_RGB8", 2)],
                               [_tex1d(0, 3, 0)]]),
    ("image1d_bad_target", [], [
        [_tex1d(0, "GL_RGBA", 4, target="GL_TEXTURE_2D")],
        [["glTexImage2D", "GL_TEXTURE_1D", 0, "GL_RGBA", 4, 1, 0, "GL_RGBA", UB, _img(4, 3)]],
        [_tex1d(0, "GL_RGBA", 4, target=0x1234)]]),
    ("image1d_bad_args", TEX1D, [
        [_tex1d(0, "GL_RGBA", -1)], [_tex1d(0, "GL_RGBA", 4, border=2)], [_tex1d(-1, "GL_RGBA", 4)],
        [_tex1d(15, "GL_RGBA", 1)], [_tex1d(14, "GL_RGBA", 2)], [_tex1d(0, 0x1234, 4)],
        [_tex1d(0, "GL_RGBA", 4, fmt=0x1234)]]),
    ("image1d_inside_begin_end", TEX1D, [[["glBegin", "GL_POINTS"], _tex1d(1, "GL_RGBA", 2), ["glEnd"]]]),
    ("subimage1d", TEX1D, [
        [["glTexSubImage1D", "GL_TEXTURE_1D", 0, 1, 2, "GL_RGBA", UB, _img(2, 4)]],
        [["glTexSubImage1D", "GL_TEXTURE_1D", 1, 0, 1, "GL_RGBA", UB, _img(1, 4)]],
        [["glTexSubImage1D", "GL_TEXTURE_1D", 0, 3, 2, "GL_RGBA", UB, _img(2, 4)]],
        [["glTexSubImage1D", "GL_TEXTURE_1D", 0, -1, 1, "GL_RGBA", UB, _img(1, 4)]],
        [["glTexSubImage1D", "GL_TEXTURE_2D", 0, 0, 1, "GL_RGBA", UB, _img(1, 4)]],
        [["glTexSubImage1D", "GL_TEXTURE_1D", 0, 0, 1, 0x1234, UB, _img(1, 4)]]]),
    ("bind_target_fixed_by_first_bind", TEX2D, [
        [["glBindTexture", "GL_TEXTURE_1D", 6]], [["glBindTexture", "GL_TEXTURE_1D", 5]],
        [["glBindTexture", "GL_TEXTURE_2D", 5]], [["glBindTexture", "GL_TEXTURE_1D", 0]],
        [["glBindTexture", "GL_TEXTURE_2D", 0]]]),
    ("parameters_1d", TEX2D + TEX1D, [
        [["glTexParameteri", "GL_TEXTURE_1D", "GL_TEXTURE_MIN_FILTER", "GL_LINEAR"]],
        [["glTexParameteri", "GL_TEXTURE_1D", "GL_TEXTURE_WRAP_S", "GL_CLAMP"]],
        [["glTexParameteri", "GL_TEXTURE_1D", "GL_TEXTURE_WRAP_T", "GL_CLAMP_TO_EDGE"]],
        [["glTexParameterfv", "GL_TEXTURE_1D", "GL_TEXTURE_BORDER_COLOR", [0.25, 0.5, 2.0, -1.0]]],
        [["glTexParameteri", "GL_TEXTURE_1D", "GL_TEXTURE_MAG_FILTER", "GL_LINEAR_MIPMAP_LINEAR"]]]),
    ("default_objects_per_target", [], [
        [_tex1d(0, "GL_RGBA", 2)], [["glTexParameteri", "GL_TEXTURE_1D", "GL_TEXTURE_MIN_FILTER", "GL_NEAREST"]],
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_WRAP_S", "GL_CLAMP"]]]),
    ("delete_bound_1d", TEX1D, [[["glDeleteTextures", [5]]]]),
    ("enable_1d", [], [[["glEnable", "GL_TEXTURE_1D"]], [["glDisable", "GL_TEXTURE_1D"]]]),
    # ---- glCopyTexImage2D / glCopyTexSubImage2D
    ("copy2d_sizes", FILL + [["glBindTexture", "GL_TEXTURE_2D", 6]], [
        [["glCopyTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 0, 0, 4, 2, 0]],
        [["glCopyTexImage2D", "GL_TEXTURE_2D", 1, "GL_LUMINANCE", 1, 1, 2, 1, 0]],
        [["glCopyTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", -3, 5, 8, 8, 0]],
        [["glCopyTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA8", 0, 0, 6, 6, 1]],
        [["glCopyTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 0, 0, 0, 3, 0]]]),
    ("copy2d_errors", FILL + TEX2D, [
        [["glCopyTexImage2D", "GL_TEXTURE_1D", 0, "GL_RGB", 0, 0, 2, 2, 0]],
        [["glCopyTexImage2D", 0x1234, 0, "GL_RGB", 0, 0, 2, 2, 0]],
        [["glCopyTexImage2D", "GL_TEXTURE_2D", -1, "GL_RGB", 0, 0, 2, 2, 0]],
        [["glCopyTexImage2D", "GL_TEXTURE_2D", 15, "GL_RGB", 0, 0, 1, 1, 0]],
        [["glCopyTexImage2D", "GL_TEXTURE_2D", 14, "GL_RGB", 0, 0, 2, 1, 0]],
        [["glCopyTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 0, 0, 2, 2, 2]],
        [["glCopyTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 0, 0, 2, 2, -1]],
        [["glCopyTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 0, 0, 1, 1, 1]],
        [["glCopyTexImage2D", "GL_TEXTURE_2D", 0, 3, 0, 0, 2, 2, 0]],
        [["glCopyTexImage2D", "GL_TEXTURE_2D", 0, 0x1234, 0, 0, 2, 2, 0]],
        [["glCopyTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 0, 0, -1, 2, 0]],
        [["glCopyTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 0, 0, 2, -2, 0]],
        [["glBegin", "GL_POINTS"], ["glCopyTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 0, 0, 2, 2, 0],
         ["glEnd"]]]),
    ("copysub2d_errors", FILL + TEX2D, [
        [["glCopyTexSubImage2D", "GL_TEXTURE_2D", 0, 1, 1, 0, 0, 4, 2]],
        [["glCopyTexSubImage2D", "GL_TEXTURE_2D", 1, 0, 0, 0, 0, 1, 1]],
        [["glCopyTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 0, 0, -1, 1]],
        [["glCopyTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 0, 0, 1, -1]],
        [["glCopyTexSubImage2D", "GL_TEXTURE_2D", 0, 5, 0, 0, 0, 4, 1]],
        [["glCopyTexSubImage2D", "GL_TEXTURE_2D", 0, 0, -1, 0, 0, 1, 1]],
        [["glCopyTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 3, 0, 0, 1, 2]],
        [["glCopyTexSubImage2D", "GL_TEXTURE_1D", 0, 0, 0, 0, 0, 1, 1]],
        [["glCopyTexSubImage2D", "GL_TEXTURE_2D", -1, 0, 0, 0, 0, 1, 1]],
        [["glBegin", "GL_POINTS"], ["glCopyTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 0, 0, 1, 1], ["glEnd"]]]),
    # ---- glCopyTexImage1D / glCopyTexSubImage1D
    # teximage.c strip_texture_border (llvmpipe's Const.StripTextureBorder): a border of
    # 1 is dropped at upload, the inner image stored as a border-0 one (the level queries,
    # glGetTexImage and the sub-image offsets all see the inner size only)
    ("image_border_stripped", TEX1D[:2] + [["glBindTexture", "GL_TEXTURE_2D", 6]], [
        [["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 6, 6, 1, "GL_RGBA", UB, _img(36, 8)],
         ["=glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", UB]],
        [["glTexSubImage2D", "GL_TEXTURE_2D", 0, 3, 3, 1, 1, "GL_RGBA", UB, _img(1, 9)],
         ["=glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", UB]],
        [["glTexSubImage2D", "GL_TEXTURE_2D", 0, 4, 4, 1, 1, "GL_RGBA", UB, _img(1, 9)]],
        [["glTexSubImage2D", "GL_TEXTURE_2D", 0, -1, 0, 1, 1, "GL_RGBA", UB, _img(1, 9)]],
        [["glTexImage2D", "GL_TEXTURE_2D", 1, "GL_LUMINANCE", 4, 3, 1, "GL_RGB", UB, _img(12, 10, 3)],
         ["=glGetTexImage", "GL_TEXTURE_2D", 1, "GL_RGBA", UB]],
        [["glPixelStorei", "GL_UNPACK_ROW_LENGTH", 7], ["glPixelStorei", "GL_UNPACK_SKIP_PIXELS", 1],
         ["glPixelStorei", "GL_UNPACK_SKIP_ROWS", 2],
         ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 5, 4, 1, "GL_RGBA", UB, _img(49, 11)],
         ["=glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", UB], ["glPixelStorei", "GL_UNPACK_SKIP_ROWS", 0],
         _tex1d(0, "GL_RGBA", 6, 1, data=_img(16, 12)), ["=glGetTexImage", "GL_TEXTURE_1D", 0, "GL_RGBA", UB],
         ["glPixelStorei", "GL_UNPACK_ROW_LENGTH", 0], ["glPixelStorei", "GL_UNPACK_SKIP_PIXELS", 0]],
        [_tex1d(0, "GL_RGBA", 6, 1), ["=glGetTexImage", "GL_TEXTURE_1D", 0, "GL_RGBA", UB]],
        [_tex1d(1, "GL_RGBA", 2, 1)],                          # an empty inner image
        [["glTexImage2D", "GL_TEXTURE_2D", 1, "GL_RGBA", 2, 1, 1, "GL_RGBA", UB, _img(2, 13)]],
        [_tex1d(0, "GL_RGBA", 1, 1)],
        [["glCopyTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 0, 0, 5, 4, 1]]]),
    ("copy1d", FILL + [["glBindTexture", "GL_TEXTURE_1D", 5]], [
        [["glCopyTexImage1D", "GL_TEXTURE_1D", 0, "GL_RGB", 1, 2, 8, 0]],
        [["glCopyTexImage1D", "GL_TEXTURE_1D", 1, "GL_ALPHA", 0, 0, 4, 1]],
        [["glCopyTexImage1D", "GL_TEXTURE_1D", 0, "GL_RGB", 0, 0, 4, 2]],
        [["glCopyTexImage1D", "GL_TEXTURE_2D", 0, "GL_RGB", 0, 0, 4, 0]],
        [["glCopyTexImage1D", "GL_TEXTURE_1D", 0, 4, 0, 0, 4, 0]],
        [["glCopyTexImage1D", "GL_TEXTURE_1D", 0, "GL_RGB", 0, 0, -4, 0]],
        [["glCopyTexSubImage1D", "GL_TEXTURE_1D", 0, 2, -1, 3, 4]],
        [["glCopyTexSubImage1D", "GL_TEXTURE_1D", 0, 6, 0, 0, 4]],
        [["glCopyTexSubImage1D", "GL_TEXTURE_1D", 2, 0, 0, 0, 1]],
        [["glCopyTexSubImage1D", "GL_TEXTURE_2D", 0, 0, 0, 0, 1]]]),
]


def _program(setup, groups):
    return texture_program(setup, groups, QUERIES)


def _shown(ops, target="GL_TEXTURE_2D", linear=False):
    """``ops`` (copies from FILL's framebuffer), then the texture drawn 1:1 over the
    8x8 window with nearest filtering and GL_REPLACE: the pixels are its texels
    (``linear``: with linear filtering and GL_CLAMP, edges blending the border colour)."""
    f = "GL_LINEAR" if linear else "GL_NEAREST"
    draw = [["glTexParameteri", target, "GL_TEXTURE_MIN_FILTER", f],
            ["glTexParameteri", target, "GL_TEXTURE_MAG_FILTER", f]]
    if linear:
        draw += [["glTexParameteri", target, p, "GL_CLAMP"] for p in ("GL_TEXTURE_WRAP_S", "GL_TEXTURE_WRAP_T")]
    draw += [
        ["glEnable", target], ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_REPLACE"],
        ["glClearColor", 0, 0, 0, 0], ["glClear", "GL_COLOR_BUFFER_BIT"],
        ["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glOrtho", 0, 8, 0, 8, -1, 1],
        ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"],
        ["glBegin", "GL_QUADS"], ["glTexCoord2f", 0, 0], ["glVertex2f", 0, 0], ["glTexCoord2f", 1, 0],
        ["glVertex2f", 8, 0], ["glTexCoord2f", 1, 1], ["glVertex2f", 8, 8], ["glTexCoord2f", 0, 1],
        ["glVertex2f", 0, 8], ["glEnd"]]
    return {"size": [8, 8], "ops": FILL + ops + draw + [["?err"], ["?pixels"]]}


def _copy2d(internal, x, y, w, h, border=0):
    return ["glCopyTexImage2D", "GL_TEXTURE_2D", 0, internal, x, y, w, h, border]


# the texels copies store, drawn (rows upside down, a wrong clip offset or base format shows)
DRAWN = {
    "copy_rgba": _shown([["glBindTexture", "GL_TEXTURE_2D", 6], _copy2d("GL_RGBA", 0, 0, 8, 8)]),
    "copy_rgb_offset": _shown([["glBindTexture", "GL_TEXTURE_2D", 6], _copy2d("GL_RGB", 1, 2, 4, 4)]),
    "copy_luminance": _shown([["glBindTexture", "GL_TEXTURE_2D", 6], _copy2d("GL_LUMINANCE", 0, 0, 8, 8)]),
    "copy_intensity_alpha": _shown([["glBindTexture", "GL_TEXTURE_2D", 6], _copy2d("GL_INTENSITY", 0, 0, 8, 8),
                                    ["glEnable", "GL_BLEND"], ["glBlendFunc", "GL_SRC_ALPHA", "GL_ONE"]]),
    "copy_border_1": _shown([["glBindTexture", "GL_TEXTURE_2D", 6], _copy2d("GL_RGBA", 1, 1, 6, 6, 1)]),
    "copy_outside_new": _shown([["glBindTexture", "GL_TEXTURE_2D", 6], _copy2d("GL_RGBA", -2, 5, 4, 4)]),
    "copy_outside_respecified": _shown(TEX2D[1:] + [
        ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 4, 4, 0, "GL_RGBA", UB, _img(16, 5)],
        _copy2d("GL_RGBA8", 5, -1, 4, 4)]),
    "copy_resized_clears": _shown(TEX2D[1:] + [
        ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 4, 4, 0, "GL_RGBA", UB, _img(16, 5)],
        _copy2d("GL_RGBA", 6, 6, 4, 2)]),
    "copysub_outside": _shown(TEX2D + [["glCopyTexSubImage2D", "GL_TEXTURE_2D", 0, 2, 1, -3, 6, 5, 3]]),
    "copysub_luminance": _shown([["glBindTexture", "GL_TEXTURE_2D", 6],
                                 ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_LUMINANCE_ALPHA", 4, 4, 0,
                                  "GL_LUMINANCE_ALPHA", UB, _img(16, 6, 2)],
                                 ["glCopyTexSubImage2D", "GL_TEXTURE_2D", 0, 1, 0, 3, 2, 2, 3]]),
    "copy1d_rows": _shown([["glBindTexture", "GL_TEXTURE_1D", 5],
                           ["glCopyTexImage1D", "GL_TEXTURE_1D", 0, "GL_RGBA", -1, 5, 8, 0],
                           ["glCopyTexSubImage1D", "GL_TEXTURE_1D", 0, 5, 2, 1, 2]], "GL_TEXTURE_1D"),
    # the stripped border's texels are not sampled: GL_CLAMP's linear filter blends the
    # inner image's edge with GL_TEXTURE_BORDER_COLOR (and the image is kept through a list)
    "image_border_sampled": _shown([["glBindTexture", "GL_TEXTURE_2D", 6], ["glNewList", 1, "GL_COMPILE"],
                                    ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 6, 6, 1, "GL_RGBA", UB,
                                     _img(36, 14)], ["glEndList"], ["glCallList", 1],
                                    ["glTexParameterfv", "GL_TEXTURE_2D", "GL_TEXTURE_BORDER_COLOR",
                                     [0.0, 1.0, 0.5, 1.0]]],
                                   linear=True),
    "copy_in_display_list": _shown([["glBindTexture", "GL_TEXTURE_2D", 6], ["glNewList", 1, "GL_COMPILE"],
                                    _copy2d("GL_RGBA", 0, 0, 8, 8), ["glEndList"],
                                    ["glEnable", "GL_SCISSOR_TEST"], ["glScissor", 0, 0, 3, 8],
                                    ["glClearColor", 0.5, 0.25, 1.0, 1.0], ["glClear", "GL_COLOR_BUFFER_BIT"],
                                    ["glDisable", "GL_SCISSOR_TEST"], ["glCallList", 1]]),    # reads at replay
}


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
def test_copied_texels_match_mesa(both, name):
    """The texels a copy stored, drawn 1:1: Mesa's pixels exactly."""
    mesa = assert_drawn_matches(both, CASES, DRAWN, name)
    assert len(set(map(tuple, np.reshape(mesa[-1]["pixels"], (-1, 4))))) > 1, name   # not blank


# --------------------------------------------------------------------------- pyfixedgl only
def test_glerror_names_the_copy_function(gl):
    for call, args in ((gl.glCopyTexImage2D, (gl.GL_TEXTURE_2D, 0, 3, 0, 0, 1, 1, 0)),
                       (gl.glCopyTexImage1D, (0x1234, 0, gl.GL_RGB, 0, 0, 1, 0)),
                       (gl.glTexImage1D, (gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                                          None))):
        with pytest.raises(gl.GLError) as e:
            call(*args)
        assert e.value.err == gl.GL_INVALID_ENUM
        assert e.value.baseOperation.__name__ == call.__name__
    with pytest.raises(gl.GLError) as e:
        gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 0, 0, 1, 1)
    assert e.value.err == gl.GL_INVALID_OPERATION and e.value.baseOperation.__name__ == "glCopyTexSubImage2D"


def test_push_pop_texture_bit_keeps_1d_binding_parameters_and_enable(gl):
    a, b = gl.glGenTextures(2)
    gl.glBindTexture(gl.GL_TEXTURE_1D, a)
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP)
    gl.glEnable(gl.GL_TEXTURE_1D)
    gl.glPushAttrib(gl.GL_TEXTURE_BIT)
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_WRAP_S, gl.GL_REPEAT)
    gl.glBindTexture(gl.GL_TEXTURE_1D, b)
    gl.glDisable(gl.GL_TEXTURE_1D)
    gl.glPopAttrib()
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_1D) == a
    assert gl.glGetTexParameteriv(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_WRAP_S) == gl.GL_CLAMP
    assert gl.glIsEnabled(gl.GL_TEXTURE_1D)
    gl.glPushAttrib(gl.GL_ENABLE_BIT)
    gl.glDisable(gl.GL_TEXTURE_1D)
    gl.glPopAttrib()
    assert gl.glIsEnabled(gl.GL_TEXTURE_1D)


def test_display_list_keeps_the_1d_image_of_compile_time(gl):
    from pyfixedgl.api import texture as T
    c = __import__("pyfixedgl").context.current()
    img = np.full((2, 3), 200, np.uint8)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, img)
    gl.glEndList()
    assert 0 not in T.state(c).bound(gl.GL_TEXTURE_1D).images       # GL_COMPILE: not executed
    img[:] = 7
    gl.glCallList(lst)
    texels = T.state(c).bound(gl.GL_TEXTURE_1D).images[0].texels
    assert texels.shape == (1, 2, 4) and (texels[..., :3] == 200).all() and (texels[..., 3] == 255).all()
