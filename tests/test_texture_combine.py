"""GL_COMBINE texture environments (GL 1.3 ARB_texture_env_combine and _dot3, GL 1.4
ARB_texture_env_crossbar, and the ATI_texture_env_combine3 / EXT_texture_env_dot3 enums
llvmpipe accepts): glTexEnv / glGetTexEnv of every combine parameter, Mesa's errors and
defaults, per-unit storage, glPushAttrib(GL_TEXTURE_BIT) and display lists, checked
against real Mesa with the call programs of test_gl_errors.py (one Mesa subprocess for
this file); and drawings with a combine on one unit (the one-unit kernels, no kernel
variant of their own) and on two units (the multi-unit kernel, with crossbar sources)
compared pixel-exact with llvmpipe."""
import functools

import numpy as np
import pytest

from test_gl_errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_NO_ERROR
from test_cubemap import CUBE as _CUBE_FACES, _NEAREST as _CUBE_NEAREST, _drawn as _cube_drawn
from test_texture import _errors, _program, assert_case_matches, assert_drawn_matches, gl, run_cases  # noqa: F401

UB = "GL_UNSIGNED_BYTE"
ENV = "GL_TEXTURE_ENV"
PNAMES = ["GL_COMBINE_RGB", "GL_COMBINE_ALPHA", "GL_SOURCE0_RGB", "GL_SOURCE1_RGB", "GL_SOURCE2_RGB",
          "GL_SOURCE0_ALPHA", "GL_SOURCE1_ALPHA", "GL_SOURCE2_ALPHA", "GL_OPERAND0_RGB", "GL_OPERAND1_RGB",
          "GL_OPERAND2_RGB", "GL_OPERAND0_ALPHA", "GL_OPERAND1_ALPHA", "GL_OPERAND2_ALPHA",
          0x8583, 0x858B, 0x8593, 0x859B]          # NV_texture_env_combine4's fourth argument
GL_MODULATE_ADD_ATI, GL_MODULATE_SIGNED_ADD_ATI, GL_MODULATE_SUBTRACT_ATI = 0x8744, 0x8745, 0x8746
GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT = 0x8740, 0x8741
GL_COMBINE4_NV, GL_SOURCE3_RGB_NV, GL_SOURCE3_ALPHA_NV, GL_OPERAND3_RGB_NV = 0x8503, 0x8583, 0x858B, 0x8593


def _unit(u):
    return f"GL_TEXTURE0+{u}"


_PER_UNIT = ([["=glGetTexEnviv", ENV, p] for p in PNAMES] + [["=glGetTexEnviv", ENV, "GL_TEXTURE_ENV_MODE"]]
             + [["=glGetTexEnvfv", ENV, p] for p in ("GL_RGB_SCALE", "GL_ALPHA_SCALE")]
             + [["=glGetTexEnviv", ENV, p] for p in ("GL_RGB_SCALE", "GL_ALPHA_SCALE")])
QUERIES = []
for _u in (1, 0):          # (unit 0 left active)
    QUERIES += [["glActiveTexture", _unit(_u)]] + _PER_UNIT


def _env(**params):
    """glTexEnv calls: GL_TEXTURE_ENV_MODE GL_COMBINE, then each ``pname=value`` (a
    scale as glTexEnvf)."""
    ops = [["glTexEnvi", ENV, "GL_TEXTURE_ENV_MODE", "GL_COMBINE"]]
    for p, v in params.items():
        pname = "GL_" + p
        ops.append(["glTexEnvf", ENV, pname, float(v)] if p.endswith("SCALE") else ["glTexEnvi", ENV, pname, v])
    return ops


def _env4(**params):
    """_env with GL_COMBINE4_NV's mode, then (SOURCE3_RGB, SOURCE3_ALPHA, OPERAND3_RGB)."""
    s3, a3, o3 = params.pop("arg3")
    return _env(**params) + [["glTexEnvi", ENV, "GL_TEXTURE_ENV_MODE", GL_COMBINE4_NV],
                             ["glTexEnvi", ENV, GL_SOURCE3_RGB_NV, s3], ["glTexEnvi", ENV, GL_SOURCE3_ALPHA_NV, a3],
                             ["glTexEnvi", ENV, GL_OPERAND3_RGB_NV, o3]]


def _set(p, v, f="glTexEnvi"):
    return [[f, ENV, p, v]]


_UNIT1 = [["glActiveTexture", _unit(1)]] + _env(
    COMBINE_RGB="GL_DOT3_RGBA", COMBINE_ALPHA="GL_SUBTRACT", SOURCE0_RGB="GL_TEXTURE0+3",
    SOURCE1_RGB="GL_CONSTANT", SOURCE2_RGB="GL_ONE", SOURCE0_ALPHA="GL_PRIMARY_COLOR", OPERAND0_RGB="GL_SRC_ALPHA",
    OPERAND2_ALPHA="GL_ONE_MINUS_SRC_ALPHA", RGB_SCALE=4, ALPHA_SCALE=2)
_CHANGE1 = [["glActiveTexture", _unit(1)]] + _env(COMBINE_RGB="GL_ADD", SOURCE0_RGB="GL_PREVIOUS", RGB_SCALE=1) + [
    ["glTexEnvi", ENV, "GL_TEXTURE_ENV_MODE", "GL_DECAL"], ["glActiveTexture", _unit(0)]] + _env(
    COMBINE_ALPHA="GL_INTERPOLATE", ALPHA_SCALE=4)

CASES = [
    ("defaults", [], [[["glActiveTexture", _unit(5)]]]),
    ("combine_functions", [], [
        _set("GL_COMBINE_RGB", m) + _set("GL_COMBINE_ALPHA", m)
        for m in ("GL_REPLACE", "GL_MODULATE", "GL_ADD", "GL_ADD_SIGNED", "GL_INTERPOLATE", "GL_SUBTRACT",
                  "GL_DOT3_RGB", "GL_DOT3_RGBA", GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT, GL_MODULATE_ADD_ATI,
                  GL_MODULATE_SIGNED_ADD_ATI, GL_MODULATE_SUBTRACT_ATI, "GL_DECAL", "GL_BLEND", "GL_COMBINE")]),
    ("sources", [], [
        _set("GL_SOURCE1_RGB", s) + _set("GL_SOURCE2_ALPHA", s)
        for s in ("GL_CONSTANT", "GL_PRIMARY_COLOR", "GL_PREVIOUS", "GL_TEXTURE", "GL_TEXTURE0", "GL_TEXTURE0+7",
                  "GL_TEXTURE0+8", "GL_TEXTURE0+31", "GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_BLEND")]),
    ("operands", [], [
        _set("GL_OPERAND2_RGB", o) + _set("GL_OPERAND1_ALPHA", o)
        for o in ("GL_ONE_MINUS_SRC_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_SRC_COLOR", "GL_ZERO",
                  "GL_ONE")]),
    ("scales", [], [
        _set("GL_RGB_SCALE", s, "glTexEnvf") + _set("GL_ALPHA_SCALE", s, "glTexEnvf")
        for s in (2.0, 4.0, 1.0, 3.0, 0.0, 8.0, 2.5, 1.9999, -2.0)] + [
        [["glTexEnvi", ENV, "GL_RGB_SCALE", 4]], [["glTexEnviv", ENV, "GL_ALPHA_SCALE", [2]]],
        [["glTexEnvfv", ENV, "GL_RGB_SCALE", [2.0]]]]),
    ("vector_and_float_forms", [], [
        [["glTexEnviv", ENV, "GL_SOURCE0_RGB", ["GL_CONSTANT"]]], [["glTexEnvfv", ENV, "GL_COMBINE_RGB", [260.5]]],
        [["glTexEnvf", ENV, "GL_OPERAND0_ALPHA", 771.75]], [["glTexEnvf", ENV, "GL_TEXTURE_ENV_MODE", 34160.0]]]),
    # GL_SRC0_RGB ... are the same enums as GL_SOURCE0_RGB ...
    ("old_aliases", [], [[["glTexEnvi", ENV, "GL_SRC0_RGB", "GL_CONSTANT"], ["glTexEnvi", ENV, "GL_SRC2_ALPHA",
                                                                             "GL_PREVIOUS"]]]),
    ("nv_fourth_argument", [], [
        _set(0x8583, "GL_ZERO"), _set(0x858B, "GL_TEXTURE0+2"), _set(0x8593, "GL_SRC_ALPHA"),
        _set(0x859B, "GL_SRC_COLOR"), _set(0x8583, "GL_TEXTURE0+8"), _set("GL_TEXTURE_ENV_MODE", GL_COMBINE4_NV)]),
    ("wrong_target_and_begin_end", [], [
        [["glTexEnvi", "GL_TEXTURE_FILTER_CONTROL", "GL_COMBINE_RGB", "GL_ADD"]],
        [["glTexEnvi", "GL_POINT_SPRITE", "GL_COMBINE_RGB", "GL_ADD"]],
        [["glGetTexEnviv", "GL_TEXTURE_FILTER_CONTROL", "GL_SOURCE0_RGB"]],
        [["glBegin", "GL_POINTS"], ["glTexEnvi", ENV, "GL_COMBINE_RGB", "GL_ADD"], ["glEnd"]]]),
    ("per_unit", [], [_UNIT1, [["glActiveTexture", _unit(0)]] + _env(COMBINE_RGB="GL_SUBTRACT", RGB_SCALE=2),
                      [["glActiveTexture", _unit(9)]] + _env(COMBINE_RGB="GL_ADD")]),
    ("push_pop_texture_bit", _UNIT1, [[["glPushAttrib", "GL_TEXTURE_BIT"], *_CHANGE1, ["glPopAttrib"]]]),
    ("push_pop_enable_bit_keeps_changes", _UNIT1, [[["glPushAttrib", "GL_ENABLE_BIT"], *_CHANGE1,
                                                    ["glPopAttrib"]]]),
    ("display_list", [["glNewList", 1, "GL_COMPILE"], *_UNIT1, ["glEndList"]],
     [[["glActiveTexture", _unit(0)]], [["glCallList", 1]]]),
    ("display_list_compile_and_execute", [["glNewList", 1, "GL_COMPILE_AND_EXECUTE"], *_CHANGE1,
                                          ["glTexEnvf", ENV, "GL_RGB_SCALE", 3.0], ["glEndList"]],
     [[["glCallList", 1]]]),
]


# --------------------------------------------------------------------------- drawings
def _img(n, seed, fmt="GL_RGBA"):
    rng = np.random.default_rng(seed)
    return {"np": rng.integers(0, 256, n * n * {"GL_RGBA": 4, "GL_LUMINANCE": 1}[fmt]).tolist(), "dtype": "uint8"}


def _tex(unit, name, seed, n=8, fmt="GL_RGBA", filt="GL_NEAREST"):
    return [["glActiveTexture", _unit(unit)], ["glBindTexture", "GL_TEXTURE_2D", name],
            ["glTexImage2D", "GL_TEXTURE_2D", 0, fmt, n, n, 0, fmt, UB, _img(n, seed, fmt)],
            ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", filt],
            ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER", "GL_NEAREST"],
            ["glEnable", "GL_TEXTURE_2D"],
            ["glTexEnvfv", ENV, "GL_TEXTURE_ENV_COLOR", [0.7 - 0.2 * unit, 0.35, 0.1 + 0.3 * unit, 0.45]]]


_MIP = [["glActiveTexture", _unit(0)], ["glBindTexture", "GL_TEXTURE_2D", 7]] + [
    ["glTexImage2D", "GL_TEXTURE_2D", lv, "GL_RGBA", 16 >> lv, 16 >> lv, 0, "GL_RGBA", UB, _img(16 >> lv, 40 + lv)]
    for lv in range(5)] + [["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_LINEAR_MIPMAP_LINEAR"],
                           ["glEnable", "GL_TEXTURE_2D"]]


def _draw(ops, size=16, scale1=1.0):
    """``ops``, then a smooth-shaded quad over the window (a colour per corner) with unit
    0's coordinates from -0.25 to 1.25 and unit 1's over ``scale1`` times that, turned."""
    draw = [["glClearColor", 0.1, 0.2, 0.3, 0.4], ["glClear", "GL_COLOR_BUFFER_BIT"],
            ["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glOrtho", 0, size, 0, size, -1, 1],
            ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"], ["glBegin", "GL_QUADS"]]
    corners = ((0, 0, -0.25, -0.25), (size, 0, 1.25, -0.25), (size, size, 1.25, 1.25), (0, size, -0.25, 1.25))
    colours = ((0.9, 0.6, 0.3, 0.8), (0.1, 0.8, 0.5, 0.3), (0.6, 0.2, 0.95, 0.6), (0.4, 0.4, 0.1, 1.0))
    for j, (x, y, s, t) in enumerate(corners):
        s1, t1 = corners[(j + 1) % 4][2:]
        draw += [["glColor4f", *colours[j]], ["glMultiTexCoord2f", _unit(0), s, t],
                 ["glMultiTexCoord2f", _unit(1), s1 * scale1, t1 * scale1], ["glVertex2f", x, y]]
    return {"size": [size, size], "ops": ops + draw + [["glEnd"], ["?err"], ["?pixels"]]}


_T0 = _tex(0, 5, 1)
_T1 = _tex(1, 6, 2, n=4, filt="GL_LINEAR")
DRAWN1 = {
    "replace_constant_and_primary_alpha": _draw(_T0 + _env(COMBINE_RGB="GL_REPLACE", SOURCE0_RGB="GL_CONSTANT",
                                                            COMBINE_ALPHA="GL_REPLACE",
                                                            SOURCE0_ALPHA="GL_PRIMARY_COLOR")),
    "modulate_one_minus": _draw(_T0 + _env(OPERAND0_RGB="GL_ONE_MINUS_SRC_COLOR", SOURCE1_RGB="GL_PRIMARY_COLOR",
                                           OPERAND0_ALPHA="GL_ONE_MINUS_SRC_ALPHA", SOURCE1_ALPHA="GL_CONSTANT")),
    "add_alpha_operands": _draw(_T0 + _env(COMBINE_RGB="GL_ADD", OPERAND1_RGB="GL_SRC_ALPHA",
                                           COMBINE_ALPHA="GL_ADD")),
    "add_signed_scales_2_and_4": _draw(_T0 + _env(COMBINE_RGB="GL_ADD_SIGNED", COMBINE_ALPHA="GL_ADD_SIGNED",
                                                  RGB_SCALE=2, ALPHA_SCALE=4)),
    "interpolate": _draw(_T0 + _env(COMBINE_RGB="GL_INTERPOLATE", SOURCE1_RGB="GL_PRIMARY_COLOR",
                                    OPERAND2_RGB="GL_ONE_MINUS_SRC_ALPHA", COMBINE_ALPHA="GL_INTERPOLATE",
                                    OPERAND2_ALPHA="GL_ONE_MINUS_SRC_ALPHA")),
    "interpolate_by_colour_scale_2": _draw(_T0 + _env(COMBINE_RGB="GL_INTERPOLATE", SOURCE0_RGB="GL_CONSTANT",
                                                      SOURCE2_RGB="GL_TEXTURE", OPERAND2_RGB="GL_SRC_COLOR",
                                                      RGB_SCALE=2)),
    "subtract_scale_4": _draw(_T0 + _env(COMBINE_RGB="GL_SUBTRACT", SOURCE1_RGB="GL_CONSTANT", RGB_SCALE=4,
                                         COMBINE_ALPHA="GL_SUBTRACT", SOURCE0_ALPHA="GL_PRIMARY_COLOR",
                                         SOURCE1_ALPHA="GL_TEXTURE")),
    "dot3_rgb": _draw(_T0 + _env(COMBINE_RGB="GL_DOT3_RGB", SOURCE1_RGB="GL_PRIMARY_COLOR",
                                 COMBINE_ALPHA="GL_REPLACE")),
    "dot3_rgb_scale_2": _draw(_T0 + _env(COMBINE_RGB="GL_DOT3_RGB", SOURCE1_RGB="GL_CONSTANT", RGB_SCALE=2,
                                         ALPHA_SCALE=2)),
    "dot3_rgba_alpha_scale_2": _draw(_T0 + _env(COMBINE_RGB="GL_DOT3_RGBA", SOURCE1_RGB="GL_PRIMARY_COLOR",
                                                ALPHA_SCALE=2, COMBINE_ALPHA="GL_REPLACE")),
    "dot3_ext_ignores_scale": _draw(_T0 + _env(COMBINE_RGB=GL_DOT3_RGBA_EXT, SOURCE1_RGB="GL_PRIMARY_COLOR",
                                               RGB_SCALE=4, ALPHA_SCALE=4)),
    "ati_modulate_add_zero_one": _draw(_T0 + _env(COMBINE_RGB=GL_MODULATE_ADD_ATI, SOURCE2_RGB="GL_ONE",
                                                  OPERAND2_RGB="GL_SRC_COLOR", SOURCE1_RGB="GL_ZERO",
                                                  COMBINE_ALPHA=GL_MODULATE_SUBTRACT_ATI)),
    "ati_modulate_signed_add": _draw(_T0 + _env(COMBINE_RGB=GL_MODULATE_SIGNED_ADD_ATI,
                                                SOURCE2_RGB="GL_PRIMARY_COLOR", COMBINE_ALPHA=GL_MODULATE_ADD_ATI)),
    # the crossbar on one unit: its own unit is its texture, a disabled one reads 0
    "crossbar_own_and_disabled_unit": _draw(_T0 + _env(COMBINE_RGB="GL_ADD", SOURCE0_RGB="GL_TEXTURE0",
                                                       SOURCE1_RGB="GL_TEXTURE0+1",
                                                       OPERAND1_RGB="GL_ONE_MINUS_SRC_COLOR",
                                                       COMBINE_ALPHA="GL_REPLACE", SOURCE0_ALPHA="GL_TEXTURE0+2")),
    "crossbar_disabled_unit_alpha_too": _draw(_T0 + _env(COMBINE_RGB="GL_MODULATE", SOURCE0_RGB="GL_TEXTURE0+3",
                                                         OPERAND0_RGB="GL_ONE_MINUS_SRC_COLOR",
                                                         SOURCE1_RGB="GL_TEXTURE",
                                                         COMBINE_ALPHA="GL_ADD", SOURCE0_ALPHA="GL_TEXTURE0+3")),
    # NIR folds (x + 1) - 0.5 to x + 0.5 when an argument is a constant
    "add_signed_constant_arguments": _draw(_T0 + _env(COMBINE_RGB="GL_ADD_SIGNED", SOURCE0_RGB="GL_ONE",
                                                      SOURCE1_RGB="GL_TEXTURE", COMBINE_ALPHA="GL_ADD_SIGNED",
                                                      SOURCE0_ALPHA="GL_TEXTURE", SOURCE1_ALPHA="GL_TEXTURE0+5",
                                                      OPERAND1_ALPHA="GL_ONE_MINUS_SRC_ALPHA")),
    "add_signed_disabled_unit": _draw(_T0 + _env(COMBINE_RGB="GL_ADD_SIGNED", SOURCE1_RGB="GL_TEXTURE0+3",
                                                 OPERAND1_RGB="GL_ONE_MINUS_SRC_COLOR", SOURCE0_RGB="GL_TEXTURE",
                                                 COMBINE_ALPHA="GL_ADD", SOURCE0_ALPHA="GL_TEXTURE0+3")),
    # NV_texture_env_combine4: ADD and ADD_SIGNED of two products, others as GL_COMBINE's
    "combine4_add_products": _draw(_T0 + _env4(COMBINE_RGB="GL_ADD", SOURCE1_RGB="GL_PRIMARY_COLOR",
                                               SOURCE2_RGB="GL_CONSTANT", COMBINE_ALPHA="GL_ADD",
                                               arg3=("GL_TEXTURE", "GL_PRIMARY_COLOR", "GL_ONE_MINUS_SRC_COLOR"))),
    "combine4_add_products_signed": _draw(_T0 + _env4(COMBINE_RGB="GL_ADD_SIGNED", SOURCE1_RGB="GL_PRIMARY_COLOR",
                                                      COMBINE_ALPHA="GL_MODULATE",
                                                      arg3=("GL_PRIMARY_COLOR", "GL_TEXTURE", "GL_SRC_ALPHA"))),
    "unit1_alone_crossbar": _draw(_tex(1, 6, 3) + _env(COMBINE_RGB="GL_SUBTRACT", SOURCE0_RGB="GL_TEXTURE0+1",
                                                       SOURCE1_RGB="GL_TEXTURE0")),
    "luminance_texture": _draw(_tex(0, 5, 4, fmt="GL_LUMINANCE") + _env(COMBINE_RGB="GL_ADD_SIGNED",
                                                                        SOURCE1_RGB="GL_CONSTANT",
                                                                        COMBINE_ALPHA="GL_ADD")),
    "mipmapped": _draw(_MIP + _env(COMBINE_RGB="GL_INTERPOLATE", SOURCE1_RGB="GL_PRIMARY_COLOR",
                                   SOURCE2_RGB="GL_PRIMARY_COLOR", COMBINE_ALPHA="GL_ADD"), size=32),
    "display_list_draw": {"size": [16, 16], "ops": _T0 + [["glNewList", 2, "GL_COMPILE"]] + _env(
        COMBINE_RGB="GL_SUBTRACT", SOURCE0_RGB="GL_CONSTANT", RGB_SCALE=2) + _draw([])["ops"][:-2] + [
        ["glEndList"], ["glTexEnvi", ENV, "GL_TEXTURE_ENV_MODE", "GL_MODULATE"], ["glCallList", 2],
        ["?err"], ["?pixels"]]},
}
# a cube map (the one-unit cube kernel): test_cubemap's six faces, then a combine
_CUBE = _cube_drawn(_CUBE_FACES + _CUBE_NEAREST)
_AT = next(k for k, op in enumerate(_CUBE["ops"]) if op[-1] == "GL_REPLACE") + 1      # (after its GL_REPLACE)
_CUBE["ops"][_AT:_AT] = _env(RGB_SCALE=2, SOURCE1_RGB="GL_CONSTANT", COMBINE_ALPHA="GL_ADD_SIGNED") + [
    ["glTexEnvfv", ENV, "GL_TEXTURE_ENV_COLOR", [0.8, 0.3, 0.6, 0.9]]]
DRAWN1["cube_map"] = _CUBE
_TWO = _T0 + _T1
DRAWN2 = {
    "legacy_then_combine_interpolate": _draw(_TWO + _env(COMBINE_RGB="GL_INTERPOLATE", SOURCE0_RGB="GL_PREVIOUS",
                                                         SOURCE1_RGB="GL_TEXTURE", SOURCE2_RGB="GL_PRIMARY_COLOR",
                                                         COMBINE_ALPHA="GL_MODULATE",
                                                         SOURCE1_ALPHA="GL_PRIMARY_COLOR")),
    "previous_minus_primary_scale_2": _draw(_TWO + [["glActiveTexture", _unit(0)]] + _env(
        COMBINE_RGB="GL_ADD", SOURCE1_RGB="GL_CONSTANT") + [["glActiveTexture", _unit(1)]] + _env(
        COMBINE_RGB="GL_SUBTRACT", SOURCE0_RGB="GL_PREVIOUS", SOURCE1_RGB="GL_PRIMARY_COLOR", RGB_SCALE=2)),
    "crossbar_swapped": _draw(_TWO + [["glActiveTexture", _unit(0)]] + _env(
        COMBINE_RGB="GL_REPLACE", SOURCE0_RGB="GL_TEXTURE0+1", COMBINE_ALPHA="GL_REPLACE",
        SOURCE0_ALPHA="GL_TEXTURE0+1") + [["glActiveTexture", _unit(1)]] + _env(
        COMBINE_RGB="GL_MODULATE", SOURCE0_RGB="GL_TEXTURE0", SOURCE1_RGB="GL_PREVIOUS",
        OPERAND1_RGB="GL_ONE_MINUS_SRC_COLOR")),
    "crossbar_disabled_unit": _draw(_TWO + _env(COMBINE_RGB="GL_MODULATE", SOURCE0_RGB="GL_TEXTURE0+2",
                                                OPERAND0_RGB="GL_ONE_MINUS_SRC_COLOR", SOURCE1_RGB="GL_TEXTURE0",
                                                COMBINE_ALPHA="GL_ADD", SOURCE0_ALPHA="GL_TEXTURE0+3",
                                                OPERAND0_ALPHA="GL_ONE_MINUS_SRC_ALPHA")),
    "crossbar_disabled_unit_replace": _draw(_TWO + _env(COMBINE_RGB="GL_REPLACE", SOURCE0_RGB="GL_TEXTURE0+2",
                                                        OPERAND0_RGB="GL_ONE_MINUS_SRC_COLOR",
                                                        COMBINE_ALPHA="GL_SUBTRACT", SOURCE0_ALPHA="GL_PRIMARY_COLOR",
                                                        SOURCE1_ALPHA="GL_TEXTURE0+4")),
    "dot3_bump_map": _draw(_TWO + [["glActiveTexture", _unit(0)]] + _env(
        COMBINE_RGB="GL_DOT3_RGB", SOURCE1_RGB="GL_CONSTANT") + [["glActiveTexture", _unit(1)]] + _env(
        COMBINE_RGB="GL_MODULATE", SOURCE1_RGB="GL_PREVIOUS", RGB_SCALE=4)),
    "combine4_crossbar_on_unit1": _draw(_TWO + _env4(COMBINE_RGB="GL_ADD_SIGNED", SOURCE0_RGB="GL_TEXTURE0",
                                                     SOURCE1_RGB="GL_PREVIOUS", SOURCE2_RGB="GL_TEXTURE",
                                                     COMBINE_ALPHA="GL_ADD", SOURCE2_ALPHA="GL_TEXTURE0",
                                                     arg3=("GL_PRIMARY_COLOR", "GL_TEXTURE", "GL_SRC_COLOR"))),
    "dot3_rgba_crossbar_mipmapped": _draw(_MIP + _T1 + _env(COMBINE_RGB="GL_DOT3_RGBA", SOURCE0_RGB="GL_TEXTURE0",
                                                            SOURCE1_RGB="GL_TEXTURE"), size=32, scale1=2.0),
}
DRAWN = {**DRAWN1, **DRAWN2}


@pytest.fixture(scope="module")
def both():
    return run_cases(CASES, functools.partial(_program, queries=QUERIES), DRAWN.values())


@pytest.mark.parametrize("name", list(DRAWN))
def test_combine_draws_as_mesa(both, name):
    """A combine on one unit (DRAWN1: the one-unit kernels) or on two (DRAWN2: the
    multi-unit kernel, crossbar sources among them): Mesa's pixels."""
    assert_drawn_matches(both, CASES, DRAWN, name)


@pytest.mark.parametrize("name", [c[0] for c in CASES])
def test_state_and_errors_match_mesa(both, name):
    """Error codes per call group and both units' combine state after each are Mesa's."""
    assert_case_matches(both, CASES, name)


def test_cases_are_not_vacuous(both):
    """Each drawing shows many colours, and the cases make each error on Mesa's side."""
    for k, name in enumerate(DRAWN, len(CASES)):
        px = np.reshape(both[0][k][-1]["pixels"], (-1, 4))
        assert len(set(map(tuple, px))) > (6 if name == "cube_map" else 12), name     # (the cube: 6 faces)
    seen = {e for rec in both[0][:len(CASES)] for e in _errors(rec)}
    assert {GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION, GL_NO_ERROR} <= seen


# --------------------------------------------------------------------------- pyfixedgl only
def test_glerror_names_the_function(gl):
    for call, args, err in ((gl.glTexEnvi, (gl.GL_TEXTURE_ENV, gl.GL_COMBINE_ALPHA, gl.GL_DOT3_RGB),
                             gl.GL_INVALID_ENUM),
                            (gl.glTexEnvf, (gl.GL_TEXTURE_ENV, gl.GL_RGB_SCALE, 3.0), gl.GL_INVALID_VALUE)):
        with pytest.raises(gl.GLError) as e:
            call(*args)
        assert e.value.err == err
        assert e.value.baseOperation.__name__ == call.__name__
    assert gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_ALPHA) == gl.GL_MODULATE
    assert gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_RGB_SCALE) == 1.0


def test_one_unit_combine_uses_the_one_unit_kernel(gl):
    """A combine is run-time codes of the one-unit kernel: no variant of its own."""
    from pyfixedgl.api import texture as T
    c = __import__("pyfixedgl").context.current()
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(4))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    plain = T.stage(c).kernel
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
    assert T.stage(c).kernel is True and plain is True
