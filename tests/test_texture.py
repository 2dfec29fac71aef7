"""Texture API: errors, state, queries and object lifetime, checked against real Mesa
with the call programs of test_gl_errors.py (one Mesa subprocess for this file), plus
GLError naming, glPushAttrib/glPopAttrib and display-list recording on pyfixedgl."""
import numpy as np
import pytest

from test_gl_errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_NO_ERROR, \
    run_on_mesa, run_on_ours

IMG = {"np": list(range(4 * 4 * 4)), "dtype": "uint8"}     # a 4x4 RGBA image
TEX = [["glBindTexture", "GL_TEXTURE_2D", 5],
       ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 4, 4, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", IMG]]
# texture state read after every call group (what a failed call must leave alone)
QUERIES = [
    ["=glGetIntegerv", "GL_TEXTURE_BINDING_2D"],
    ["=glGetTexParameteriv", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER"],
    ["=glGetTexParameteriv", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER"],
    ["=glGetTexParameteriv", "GL_TEXTURE_2D", "GL_TEXTURE_WRAP_S"],
    ["=glGetTexParameteriv", "GL_TEXTURE_2D", "GL_TEXTURE_WRAP_T"],
    ["=glGetTexParameterfv", "GL_TEXTURE_2D", "GL_TEXTURE_BORDER_COLOR"],
    ["=glGetTexEnviv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE"],
    ["=glGetTexEnvfv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR"],
    ["=glGetTexLevelParameteriv", "GL_TEXTURE_2D", 0, "GL_TEXTURE_WIDTH"],
    ["=glGetTexLevelParameteriv", "GL_TEXTURE_2D", 0, "GL_TEXTURE_HEIGHT"],
    ["=glIsEnabled", "GL_TEXTURE_2D"],
    ["=glIsTexture", 5], ["=glIsTexture", 6],
]

# (name, setup, [call group, ...]): each group is followed by glGetError and QUERIES.
# (Not here: a negative glGenTextures count and an unknown glTexImage2D type, which
# PyOpenGL rejects with a Python exception before GL sees the call.)
CASES = [
    ("bind_bad_target", [], [[["glBindTexture", 0x1234, 1]]]),
    ("bind_creates_and_is_texture", [], [[["glBindTexture", "GL_TEXTURE_2D", 6]]]),
    ("bind_wrong_target", [["glBindTexture", "GL_TEXTURE_1D", 6]], [[["glBindTexture", "GL_TEXTURE_2D", 6]]]),
    ("bind_inside_begin_end", [], [[["glBegin", "GL_POINTS"], ["glBindTexture", "GL_TEXTURE_2D", 6], ["glEnd"]]]),
    ("gen_not_yet_a_texture", [], [[["=glGenTextures", 1]], [["=glGenTextures", 3]]]),
    ("delete_bound_rebinds_zero", TEX, [[["glDeleteTextures", [5]]], [["glDeleteTextures", [0, 77]]]]),
    ("image_bad_target", [], [[["glTexImage2D", 0x1234, 0, "GL_RGBA", 4, 4, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", IMG]]]),
    ("image_negative_size", TEX, [
        [["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", -1, 4, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", None]],
        [["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 4, -2, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", None]]]),
    ("image_negative_level", TEX, [
        [["glTexImage2D", "GL_TEXTURE_2D", -1, "GL_RGBA", 4, 4, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", IMG]]]),
    ("image_bad_border", TEX, [
        [["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 4, 4, 2, "GL_RGBA", "GL_UNSIGNED_BYTE", IMG]]]),
    ("image_bad_format", TEX, [
        [["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 4, 4, 0, 0x1234, "GL_UNSIGNED_BYTE", IMG]]]),
    ("image_bad_internal_format", TEX, [
        [["glTexImage2D", "GL_TEXTURE_2D", 0, 0x1234, 4, 4, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", IMG]],
        [["glTexImage2D", "GL_TEXTURE_2D", 0, 5, 4, 4, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", IMG]]]),
    ("image_npot_is_legal", TEX, [
        [["glTexImage2D", "GL_TEXTURE_2D", 0, 3, 3, 5, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", IMG]]]),
    ("image_inside_begin_end", TEX, [[["glBegin", "GL_POINTS"], TEX[1], ["glEnd"]]]),
    ("subimage_no_image", [["glBindTexture", "GL_TEXTURE_2D", 6]], [
        [["glTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE", IMG]]]),
    ("subimage_outside", TEX, [
        [["glTexSubImage2D", "GL_TEXTURE_2D", 0, 3, 0, 2, 1, "GL_RGBA", "GL_UNSIGNED_BYTE", IMG]],
        [["glTexSubImage2D", "GL_TEXTURE_2D", 0, -1, 0, 1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE", IMG]],
        [["glTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 1, -1, "GL_RGBA", "GL_UNSIGNED_BYTE", IMG]]]),
    ("subimage_bad_format", TEX, [
        [["glTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 1, 1, 0x1234, "GL_UNSIGNED_BYTE", IMG]]]),
    ("parameter_values", TEX, [
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_LINEAR"]],
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER", "GL_NEAREST"]],
        [["glTexParameterf", "GL_TEXTURE_2D", "GL_TEXTURE_WRAP_S", "GL_CLAMP"]],
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_WRAP_T", "GL_CLAMP_TO_EDGE"]],
        [["glTexParameterfv", "GL_TEXTURE_2D", "GL_TEXTURE_BORDER_COLOR", [0.25, 0.5, 2.0, -1.0]]]]),
    ("parameter_bad", TEX, [
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER", "GL_LINEAR_MIPMAP_LINEAR"]],
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", 0x1234]],
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_WRAP_S", "GL_LINEAR"]],
        [["glTexParameteri", "GL_TEXTURE_2D", 0x1234, "GL_LINEAR"]],
        [["glTexParameteri", 0x1234, "GL_TEXTURE_MIN_FILTER", "GL_LINEAR"]]]),
    ("env_values", [], [
        [["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_DECAL"]],
        [["glTexEnvf", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_BLEND"]],
        [["glTexEnvfv", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR", [0.1, 0.2, 1.5, -0.5]]]]),
    ("env_bad", [], [
        [["glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", 0x1234]],
        [["glTexEnvi", 0x1234, "GL_TEXTURE_ENV_MODE", "GL_DECAL"]],
        [["glTexEnvi", "GL_TEXTURE_ENV", 0x1234, "GL_DECAL"]]]),
    ("enable_texture_2d", [], [[["glEnable", "GL_TEXTURE_2D"]], [["glDisable", "GL_TEXTURE_2D"]]]),
]

# glGetTexImage of each base format in every format and type (values, shapes, and the
# Python types PyOpenGL returns: test_get_tex_image_types), a missing level, errors
_GET_TEXEL_IMG = {"np": [7, 200, 31, 255, 128, 0, 64, 1, 250, 90, 13, 77, 0, 255, 129, 127, 33, 66, 99, 132,
                         180, 5, 254, 17], "dtype": "uint8"}     # 3x2 RGBA
_GET_FORMATS = ("GL_RGBA", "GL_RGB", "GL_BGRA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_ALPHA", "GL_GREEN")
_GET_TYPES = ("GL_UNSIGNED_BYTE", "GL_FLOAT", "GL_UNSIGNED_SHORT", "GL_BYTE", "GL_SHORT", "GL_UNSIGNED_INT", "GL_INT")
CASES.append(("get_tex_image", [["glPixelStorei", "GL_UNPACK_ALIGNMENT", 1]], [
    [["glBindTexture", "GL_TEXTURE_2D", 20 + k],
     ["glTexImage2D", "GL_TEXTURE_2D", 0, internal, 3, 2, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", _GET_TEXEL_IMG]]
    + [["=glGetTexImage", "GL_TEXTURE_2D", 0, f, t] for f in _GET_FORMATS for t in _GET_TYPES]
    for k, internal in enumerate(("GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_INTENSITY",
                                  "GL_ALPHA"))] + [
    [["=glGetTexImage", "GL_TEXTURE_2D", 1, "GL_RGBA", "GL_FLOAT"]],          # no such level
    [["glGetTexImage", "GL_TEXTURE_2D", -1, "GL_RGBA", "GL_UNSIGNED_BYTE"]],
    [["glGetTexImage", 0x1234, 0, "GL_RGBA", "GL_UNSIGNED_BYTE"]]]))
# (an unknown format: PyOpenGL raises ValueError before calling GL)


def _program(setup, groups, queries=QUERIES):
    """``setup`` then each call group, each followed by glGetError and ``queries``
    (tests/test_stencil.py uses it with its own queries)."""
    ops = list(setup) + [["?err"]] + queries
    for g in groups:
        ops += g + [["?err"]] + queries
    return {"size": [8, 8], "ops": ops}


def run_cases(cases, program=_program, extra=()):
    """(Mesa's records, pyfixedgl's) of the call programs of ``cases`` ((name, setup,
    groups), ...) made by ``program``, then of the ``extra`` programs (one Mesa
    subprocess; shared by the texture, mipmap and 1D texture tests)."""
    programs = [program(setup, groups) for _, setup, groups in cases] + list(extra)
    return run_on_mesa(programs), run_on_ours(programs)


def assert_case_matches(both, cases, name):
    """Case ``name`` of ``cases`` (its records in ``both``, from run_cases) is Mesa's."""
    k = [c[0] for c in cases].index(name)
    assert_same_records(both[0][k], both[1][k], name)


def run_both(cases, queries=QUERIES):
    """run_cases with each case's program querying ``queries`` (test_stencil and
    test_buffers use it)."""
    return run_cases(cases, lambda setup, groups: _program(setup, groups, queries))


@pytest.fixture(scope="module")
def both():
    return run_cases(CASES)


def _errors(records):
    return [r["err"] for r in records if "err" in r]


def assert_drawn_matches(both, cases, drawn, name):
    """The drawn program ``name`` of ``drawn`` (run after ``cases`` by run_cases): no
    exception or error in pyfixedgl nor on Mesa, and Mesa's pixels (shared by the 1D
    texture, mipmap and cube map tests); returns Mesa's records."""
    k = len(cases) + list(drawn).index(name)
    mesa, ours = both
    assert not [r for r in ours[k] if "exc" in r], [r for r in ours[k] if "exc" in r]
    assert _errors(ours[k]) == _errors(mesa[k]) == [GL_NO_ERROR]
    assert mesa[k][-1]["pixels"] == ours[k][-1]["pixels"], name
    return mesa[k]


def assert_same_records(mesa, ours, name, fields=("value", "shape")):
    """One call program's records: the same GL errors, no exception in pyfixedgl, and every
    query result equal to Mesa's in ``fields`` (shared by the texture, mipmap and texgen
    tests)."""
    assert [hex(e) for e in _errors(ours)] == [hex(e) for e in _errors(mesa)], name
    exc = [r for r in ours if "exc" in r]
    assert not exc, exc
    m = [r for r in mesa if "err" not in r and "ok" not in r]
    o = [r for r in ours if "err" not in r and "ok" not in r]
    assert len(m) == len(o)
    for i, (a, b) in enumerate(zip(m, o)):
        assert all(a[f] == b[f] for f in fields), (name, i, a, b)


@pytest.mark.parametrize("name", [c[0] for c in CASES])
def test_errors_and_state_match_mesa(both, name):
    """Error codes per call group, and every query after each group (a failed call leaves
    the state as it was, as on Mesa), are Mesa's."""
    assert_case_matches(both, CASES, name)


def test_get_tex_image_types(both):
    """glGetTexImage returns what PyOpenGL returns on Mesa: bytes or arrays of the type."""
    k = [c[0] for c in CASES].index("get_tex_image")
    ops = _program(*CASES[k][1:])["ops"]
    checked = 0
    for op, m, o in zip(ops, both[0][k], both[1][k]):
        if op[0] == "=glGetTexImage":
            assert (o["type"], o["dtype"]) == (m["type"], m["dtype"]), (op, m, o)
            checked += 1
    assert checked > 250


def test_cases_make_errors(both):
    """The cases above make each error on Mesa's side (the comparisons are not vacuous)."""
    codes = {GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION}
    seen = {e for rec in both[0] for e in _errors(rec)}
    assert codes <= seen and GL_NO_ERROR in seen


# --------------------------------------------------------------------------- pyfixedgl only
@pytest.fixture
def gl():
    import pyfixedgl
    from pyfixedgl import GL
    pyfixedgl.Context(8, 8)
    old = GL.ERROR_CHECKING
    GL.ERROR_CHECKING = True
    yield GL
    GL.ERROR_CHECKING = old


def test_glerror_names_the_function(gl):
    for call, args in ((gl.glTexImage2D, (0x1234, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)),
                       (gl.glTexParameteri, (gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, 0x1234)),
                       (gl.glTexEnvi, (gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, 0x1234)),
                       (gl.glBindTexture, (0x1234, 1))):
        with pytest.raises(gl.GLError) as e:
            call(*args)
        assert e.value.err == gl.GL_INVALID_ENUM
        assert e.value.baseOperation.__name__ == call.__name__
    assert gl.glGetError() == gl.GL_NO_ERROR      # the raise consumed it


def test_push_pop_texture_and_enable_bits(gl):
    a, b = gl.glGenTextures(2)
    gl.glBindTexture(gl.GL_TEXTURE_2D, a)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
    gl.glPushAttrib(gl.GL_TEXTURE_BIT)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glBindTexture(gl.GL_TEXTURE_2D, b)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glPopAttrib()
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == a
    assert gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER) == gl.GL_LINEAR
    assert gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE) == gl.GL_DECAL
    assert not gl.glIsEnabled(gl.GL_TEXTURE_2D)
    gl.glPushAttrib(gl.GL_ENABLE_BIT)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glPopAttrib()
    assert not gl.glIsEnabled(gl.GL_TEXTURE_2D)


def test_display_list_keeps_the_image_of_compile_time(gl):
    """glTexImage2D in a list is unpacked when compiled: later changes to the caller's
    array or to GL_UNPACK_ALIGNMENT do not reach the replay."""
    from pyfixedgl.api import texture as T
    c = __import__("pyfixedgl").context.current()
    img = np.full((2, 2, 3), 200, np.uint8)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, img)
    gl.glEndList()
    assert 0 not in T.state(c).bound().images          # GL_COMPILE: not executed
    img[:] = 7
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 8)
    gl.glCallList(lst)
    texels = T.state(c).bound().images[0].texels
    assert (texels[..., :3] == 200).all() and (texels[..., 3] == 255).all()
