"""Cube map textures (GL 1.3): errors, state and queries checked against real Mesa with
the call programs of test_gl_errors.py (one Mesa subprocess for this file) -- the face
targets of the image and copy commands, square faces, the targets the parameter and
level queries take, completeness (an incomplete cube map samples as if disabled),
GL_TEXTURE_CUBE_MAP over GL_TEXTURE_2D, glCopyTexImage2D / glCopyTexSubImage2D into
faces, glGetTexImage of faces, glGenerateMipmap -- plus GLError naming,
glPushAttrib/glPopAttrib and display-list recording on pyfixedgl."""
import numpy as np
import pytest

from test_gl_errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_NO_ERROR
from test_texture import _errors, _program as texture_program, assert_case_matches, assert_drawn_matches, gl, \
    run_cases  # noqa: F401

UB = "GL_UNSIGNED_BYTE"
FACES = ["GL_TEXTURE_CUBE_MAP_POSITIVE_X", "GL_TEXTURE_CUBE_MAP_NEGATIVE_X", "GL_TEXTURE_CUBE_MAP_POSITIVE_Y",
         "GL_TEXTURE_CUBE_MAP_NEGATIVE_Y", "GL_TEXTURE_CUBE_MAP_POSITIVE_Z", "GL_TEXTURE_CUBE_MAP_NEGATIVE_Z"]


def _img(n, seed):
    rng = np.random.default_rng(seed)
    return {"np": rng.integers(0, 256, n * 4).tolist(), "dtype": "uint8"}


def _face(k, size=2, level=0, internal="GL_RGBA", seed=None, height=None):
    h = size if height is None else height
    return ["glTexImage2D", FACES[k], level, internal, size, h, 0, "GL_RGBA", UB,
            _img(size * h, abs(k + 10 * level) if seed is None else seed)]


CUBE = [["glBindTexture", "GL_TEXTURE_CUBE_MAP", 5], ["glPixelStorei", "GL_UNPACK_ALIGNMENT", 1]] + \
    [_face(k) for k in range(6)]

_LEVEL = ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_INTERNAL_FORMAT")
QUERIES = [
    ["=glGetIntegerv", "GL_TEXTURE_BINDING_CUBE_MAP"], ["=glGetIntegerv", "GL_TEXTURE_BINDING_2D"],
    ["=glGetIntegerv", "GL_MAX_CUBE_MAP_TEXTURE_SIZE"],
    *[["=glGetTexParameteriv", "GL_TEXTURE_CUBE_MAP", p] for p in (
        "GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER", "GL_TEXTURE_WRAP_S", "GL_TEXTURE_WRAP_T",
        "GL_TEXTURE_WRAP_R", "GL_TEXTURE_BASE_LEVEL", "GL_TEXTURE_MAX_LEVEL")],
    ["=glGetTexParameteriv", "GL_TEXTURE_2D", "GL_TEXTURE_WRAP_R"],
    *[["=glGetTexLevelParameteriv", f, k, p] for f in (FACES[0], FACES[3], FACES[5]) for k in (0, 1)
      for p in _LEVEL],
    ["=glIsEnabled", "GL_TEXTURE_CUBE_MAP"], ["=glIsEnabled", "GL_TEXTURE_2D"], ["=glIsTexture", 5],
    ["=glIsEnabled", "GL_TEXTURE_CUBE_MAP_SEAMLESS"], ["=glGetIntegerv", "GL_TEXTURE_CUBE_MAP_SEAMLESS"],
    ["=glGetTexParameteriv", "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_CUBE_MAP_SEAMLESS"],
    ["=glGetTexParameterfv", "GL_TEXTURE_2D", "GL_TEXTURE_CUBE_MAP_SEAMLESS"],
]


def _program(setup, groups):
    return texture_program(setup, groups, QUERIES)


# (name, setup, [call group, ...]): each group is followed by glGetError and QUERIES
S = "GL_TEXTURE_CUBE_MAP_SEAMLESS"
CASES = [
    ("cube_faces_and_queries", CUBE, [[]]),
    # GL 3.2's enable and ARB_seamless_cubemap_per_texture's parameter (state only: no
    # attribute group saves the enable; the parameter takes GL_TRUE / GL_FALSE on any target)
    ("seamless", CUBE, [[["glEnable", S]], [["glDisable", S]],
                        [["glPushAttrib", "GL_ALL_ATTRIB_BITS"], ["glEnable", S], ["glPopAttrib"]],
                        [["glPushAttrib", "GL_ENABLE_BIT"], ["glDisable", S], ["glPopAttrib"]],
                        [["glTexParameteri", "GL_TEXTURE_CUBE_MAP", S, 1]], [["glTexParameteri", "GL_TEXTURE_CUBE_MAP", S, 2]],
                        [["glTexParameterf", "GL_TEXTURE_2D", S, 0.5]], [["glTexParameteri", "GL_TEXTURE_2D", S, -1]],
                        [["glNewList", 1, "GL_COMPILE"], ["glEnable", S], ["glEndList"]], [["glCallList", 1]],
                        [["glBegin", "GL_POINTS"], ["glDisable", S], ["glEnd"]]]),
    ("bind_then_other_target", CUBE, [[["glBindTexture", "GL_TEXTURE_2D", 5]],
                                      [["glBindTexture", "GL_TEXTURE_CUBE_MAP", 0]],
                                      [["glBindTexture", "GL_TEXTURE_CUBE_MAP", 5]]]),
    ("face_image_errors", CUBE, [
        [_face(1, 4, height=2)],                        # not square
        [["glTexImage2D", "GL_TEXTURE_CUBE_MAP", 0, "GL_RGBA", 2, 2, 0, "GL_RGBA", UB, _img(4, 1)]],
        [["glTexImage1D", FACES[0], 0, "GL_RGBA", 2, 0, "GL_RGBA", UB, _img(2, 1)]],
        [_face(2, 4, level=-1)], [_face(2, 2, internal=0x1234)],
        [_face(4, 4, level=1)], [_face(3, 1, level=1)]]),
    ("face_subimage", CUBE, [
        [["glTexSubImage2D", FACES[2], 0, 1, 0, 1, 2, "GL_RGBA", UB, _img(2, 3)]],
        [["glTexSubImage2D", FACES[2], 0, 1, 0, 2, 1, "GL_RGBA", UB, _img(2, 3)]],
        [["glTexSubImage2D", "GL_TEXTURE_CUBE_MAP", 0, 0, 0, 1, 1, "GL_RGBA", UB, _img(1, 3)]],
        [["glTexSubImage2D", FACES[4], 1, 0, 0, 1, 1, "GL_RGBA", UB, _img(1, 3)]],
        [["=glGetTexImage", FACES[2], 0, "GL_RGBA", UB]], [["=glGetTexImage", FACES[5], 0, "GL_RGB", "GL_FLOAT"]],
        [["glGetTexImage", "GL_TEXTURE_CUBE_MAP", 0, "GL_RGBA", UB]]]),
    ("parameters", CUBE, [
        [["glTexParameteri", "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_WRAP_R", "GL_CLAMP"]],
        [["glTexParameteri", "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_WRAP_R", "GL_LINEAR"]],
        [["glTexParameteri", "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_MIN_FILTER", "GL_LINEAR_MIPMAP_LINEAR"]],
        [["glTexParameteri", FACES[0], "GL_TEXTURE_MAG_FILTER", "GL_NEAREST"]],
        [["=glGetTexParameteriv", FACES[0], "GL_TEXTURE_WRAP_S"]],
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_WRAP_R", "GL_CLAMP_TO_EDGE"]],
        [["glGetTexLevelParameteriv", "GL_TEXTURE_CUBE_MAP", 0, "GL_TEXTURE_WIDTH"]]]),
    ("enable_and_texgen", [], [
        [["glEnable", "GL_TEXTURE_CUBE_MAP"]], [["glDisable", "GL_TEXTURE_CUBE_MAP"]],
        [["glTexGeni", "GL_R", "GL_TEXTURE_GEN_MODE", "GL_REFLECTION_MAP"],
         ["=glGetTexGeniv", "GL_R", "GL_TEXTURE_GEN_MODE"]],
        [["glTexGeni", "GL_Q", "GL_TEXTURE_GEN_MODE", "GL_NORMAL_MAP"]]]),
    ("generate_mipmap", [["glBindTexture", "GL_TEXTURE_CUBE_MAP", 5]] + [_face(k, 4) for k in range(5)], [
        [["glGenerateMipmap", "GL_TEXTURE_CUBE_MAP"]],            # a face missing
        [_face(5, 4), ["glGenerateMipmap", "GL_TEXTURE_CUBE_MAP"]]]),
    ("generate_mipmap_parameter", CUBE, [
        [["glTexParameteri", "GL_TEXTURE_CUBE_MAP", "GL_GENERATE_MIPMAP", 1],
         ["glTexSubImage2D", FACES[0], 0, 0, 0, 1, 1, "GL_RGBA", UB, _img(1, 4)]],     # every face's levels
        [_face(3, 4)]]),
    ("copy_into_faces", CUBE, [
        [["glCopyTexImage2D", FACES[1], 0, "GL_RGB", 0, 0, 4, 2, 0]],      # not square
        [["glCopyTexImage2D", "GL_TEXTURE_CUBE_MAP", 0, "GL_RGB", 0, 0, 2, 2, 0]],
        [["glCopyTexImage2D", FACES[1], 0, "GL_RGB", 0, 0, 4, 4, 0]],
        [["glCopyTexSubImage2D", FACES[3], 0, 0, 1, 0, 0, 2, 1]],
        [["glCopyTexSubImage2D", FACES[3], 0, 0, 0, 0, 0, 3, 1]],
        [["glCopyTexSubImage2D", "GL_TEXTURE_CUBE_MAP", 0, 0, 0, 0, 0, 1, 1]]]),
]


def _drawn(ops, rs=((1, 0.2, -0.3), (-1, 0.3, 0.2), (0.1, 1, -0.4), (0.2, -1, 0.3), (-0.3, 0.1, 1),
                    (0.2, 0.4, -1))):
    """``ops``, then six 2x1 rectangles textured with one direction each (one per face,
    nearest, GL_REPLACE; the default colour where texturing is off): the pixels show
    which texture was sampled and which face."""
    draw = [["glEnable", "GL_TEXTURE_CUBE_MAP"], ["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_REPLACE"],
            ["glClearColor", 0, 0, 0, 0], ["glClear", "GL_COLOR_BUFFER_BIT"], ["glColor3f", 0.5, 0.25, 1.0],
            ["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glOrtho", 0, 8, 0, 8, -1, 1],
            ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"], ["glBegin", "GL_QUADS"]]
    for k, r in enumerate(rs):
        x, y = 2 * (k % 3), 3 * (k // 3)
        draw += [["glTexCoord3f", *r], ["glVertex2f", x, y], ["glVertex2f", x + 2, y],
                 ["glVertex2f", x + 2, y + 2], ["glVertex2f", x, y + 2]]
    return {"size": [8, 8], "ops": ops + draw + [["glEnd"], ["?err"], ["?pixels"]]}


_NEAREST = [["glTexParameteri", "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_MIN_FILTER", "GL_NEAREST"],
            ["glTexParameteri", "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_MAG_FILTER", "GL_NEAREST"]]
_TEX2D = [["glBindTexture", "GL_TEXTURE_2D", 6],
          ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 1, 1, 0, "GL_RGBA", UB, _img(1, 99)],
          ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_NEAREST"], ["glEnable", "GL_TEXTURE_2D"]]
DRAWN = {
    "complete": _drawn(CUBE + _NEAREST),
    "seamless_nearest": _drawn(CUBE + _NEAREST + [["glEnable", "GL_TEXTURE_CUBE_MAP_SEAMLESS"]]),
    "over_2d": _drawn(_TEX2D + CUBE + _NEAREST),
    "face_missing_uses_2d": _drawn(_TEX2D + CUBE[:-1] + _NEAREST),
    "face_size_differs": _drawn(CUBE[:-1] + [_face(5, 4)] + _NEAREST),
    "face_format_differs": _drawn(CUBE[:-1] + [_face(5, internal="GL_RGB")] + _NEAREST),
    "mipmap_filter_no_levels": _drawn(CUBE),             # default min filter: incomplete
    "copied_face": _drawn(CUBE + _NEAREST + [
        ["glClearColor", 0.9, 0.1, 0.4, 1.0], ["glClear", "GL_COLOR_BUFFER_BIT"],
        ["glCopyTexSubImage2D", FACES[4], 0, 1, 0, 3, 3, 1, 2]]),
}
# (Not here: the texels of generated cube map levels.  Mesa's blit samples the face
# through a cube sampler at interpolated directions, which this does not reproduce:
# up to 1 LSB off; the levels' sizes are checked in generate_mipmap.)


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
def test_sampled_texture_matches_mesa(both, name):
    """Which texture (cube map, the 2D one, none) and which face is sampled: Mesa's pixels."""
    assert_drawn_matches(both, CASES, DRAWN, name)


def test_complete_cube_shows_six_faces(both):
    """(not vacuous: the complete cube map's six rectangles differ from each other)"""
    px = np.reshape(both[0][len(CASES)][-1]["pixels"], (-1, 4))
    assert len(set(map(tuple, px))) == 7          # (one texel each, and the cleared background)


# --------------------------------------------------------------------------- pyfixedgl only
def test_glerror_names_the_function(gl):
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 3)
    for call, args, err in (
            (gl.glTexImage2D, (gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, gl.GL_RGBA, 4, 2, 0, gl.GL_RGBA,
                               gl.GL_UNSIGNED_BYTE, None), gl.GL_INVALID_VALUE),
            (gl.glTexImage2D, (gl.GL_TEXTURE_CUBE_MAP, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA,
                               gl.GL_UNSIGNED_BYTE, None), gl.GL_INVALID_ENUM),
            (gl.glTexParameteri, (gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR),
             gl.GL_INVALID_ENUM),
            (gl.glBindTexture, (gl.GL_TEXTURE_2D, 3), gl.GL_INVALID_OPERATION)):
        with pytest.raises(gl.GLError) as e:
            call(*args)
        assert e.value.err == err
        assert e.value.baseOperation.__name__ == call.__name__
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_CUBE_MAP) == 3


def assert_push_pop_keeps(gl, target, binding):
    """GL_TEXTURE_BIT restores ``target``'s binding (query ``binding``) and its object's
    GL_TEXTURE_WRAP_R; GL_TEXTURE_BIT and GL_ENABLE_BIT its enable (test_texture3d too)."""
    a, b = gl.glGenTextures(2)
    gl.glBindTexture(target, a)
    gl.glTexParameteri(target, gl.GL_TEXTURE_WRAP_R, gl.GL_CLAMP)
    gl.glEnable(target)
    gl.glPushAttrib(gl.GL_TEXTURE_BIT)
    gl.glTexParameteri(target, gl.GL_TEXTURE_WRAP_R, gl.GL_REPEAT)
    gl.glBindTexture(target, b)
    gl.glDisable(target)
    gl.glPopAttrib()
    assert gl.glGetIntegerv(binding) == a
    assert gl.glGetTexParameteriv(target, gl.GL_TEXTURE_WRAP_R) == gl.GL_CLAMP
    assert gl.glIsEnabled(target)
    gl.glPushAttrib(gl.GL_ENABLE_BIT)
    gl.glDisable(target)
    assert not gl.glIsEnabled(target)
    gl.glPopAttrib()
    assert gl.glIsEnabled(target)


def test_push_pop_texture_and_enable_bits_keep_the_cube_map(gl):
    assert_push_pop_keeps(gl, gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_BINDING_CUBE_MAP)


def test_display_list_keeps_the_face_image_of_compile_time(gl):
    from pyfixedgl.api import texture as T
    c = __import__("pyfixedgl").context.current()
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 4)
    img = np.full((2, 2, 3), 200, np.uint8)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, img)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    gl.glEndList()
    cube = T.state(c).bound(gl.GL_TEXTURE_CUBE_MAP)
    assert 0 not in cube.faces[5] and not gl.glIsEnabled(gl.GL_TEXTURE_CUBE_MAP)     # GL_COMPILE
    img[:] = 7
    gl.glCallList(lst)
    texels = cube.faces[5][0].texels
    assert texels.shape == (2, 2, 4) and (texels[..., :3] == 200).all() and 0 not in cube.faces[4]
    assert gl.glIsEnabled(gl.GL_TEXTURE_CUBE_MAP)
    assert gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, gl.GL_TEXTURE_WIDTH) == 2
    assert gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 0, gl.GL_TEXTURE_WIDTH) == 0


def test_cube_kernels_only_for_cube_maps(gl):
    """A cube map selects its own kernel variant (texture.kernel 3, 4 with a level of
    detail); a 2D texture keeps the 2D ones (the cube code costs them nothing)."""
    from pyfixedgl.api import texture as T
    c = __import__("pyfixedgl").context.current()
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(16))
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    assert T.stage(c).kernel is True and T.stage(c).ncoords == 3
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 2)
    for f in range(6):
        gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, bytes(16))
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    assert T.stage(c).kernel is True and T.stage(c).ncoords == 3     # (mipmap-incomplete: the 2D one)
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    assert T.stage(c).kernel == 3 and T.stage(c).ncoords == 4
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    assert T.stage(c).kernel == 4


def test_arb_texture_cube_map_module(tmp_path):
    """``from OpenGL.GL.ARB.texture_cube_map import *`` (older lecture code) gives the
    ARB names PyOpenGL's module defines, with the core values."""
    from pyfixedgl import constants as C
    from test_shim import S, opengl_shim, star
    S.begin_session(S.Session(frames=1, out=tmp_path))
    opengl_shim.install()
    try:
        ns = star("OpenGL.GL.ARB.texture_cube_map")
    finally:
        opengl_shim.uninstall()
        S.end_session()
    names = {n for n in ns if n.startswith("GL_")}
    assert len(names) == 12 and ns["glInitTextureCubeMapARB"]()
    assert ns["GL_TEXTURE_CUBE_MAP_ARB"] == C.GL_TEXTURE_CUBE_MAP
    assert ns["GL_TEXTURE_CUBE_MAP_NEGATIVE_Z_ARB"] == C.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z
    assert ns["GL_REFLECTION_MAP_ARB"] == C.GL_REFLECTION_MAP and ns["GL_NORMAL_MAP_ARB"] == C.GL_NORMAL_MAP
