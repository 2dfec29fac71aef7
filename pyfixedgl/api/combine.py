"""GL_COMBINE texture environments (GL 1.3 ARB_texture_env_combine / dot3, GL 1.4
ARB_texture_env_crossbar; GL 1.5 spec 3.8.13 tables 3.19-3.21): the state glTexEnv sets
and glGetTexEnv reads, and the codes the shading kernels read (pipeline/texture.py
TP_COMB ..., combine_env).

Mesa's texenv.c, probed on libosmesa6 22.3.6 (llvmpipe also exposes
ATI_texture_env_combine3, EXT_texture_env_dot3 and NV_texture_env_combine4, whose enums
it accepts here too): GL_COMBINE_RGB takes REPLACE, MODULATE, ADD, ADD_SIGNED,
INTERPOLATE, SUBTRACT, DOT3_RGB(A) and their EXT forms, MODULATE_ADD / SIGNED_ADD /
SUBTRACT_ATI; GL_COMBINE_ALPHA the same but the dot3 ones (GL_INVALID_ENUM); a source
is GL_TEXTURE, GL_TEXTURE0..7, CONSTANT, PRIMARY_COLOR, PREVIOUS, ZERO or ONE
(GL_TEXTURE8 is GL_INVALID_ENUM); an RGB operand one of the four colour / alpha ones, an
alpha operand SRC_ALPHA or ONE_MINUS_SRC_ALPHA; a scale exactly 1, 2 or 4, else
GL_INVALID_VALUE; an enum given as a float is truncated (260.5 is GL_ADD).  The fourth
argument of NV_texture_env_combine4 (GL_SOURCE3_RGB_NV ...) is read by its mode
GL_COMBINE4_NV's ADD and ADD_SIGNED (arg0 * arg1 + arg2 * arg3, texstate.c 4 arguments);
its other functions are GL_COMBINE's.
"""
from .. import constants as C
from ..pipeline import texture as T

GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT = 0x8740, 0x8741
GL_MODULATE_ADD_ATI, GL_MODULATE_SIGNED_ADD_ATI, GL_MODULATE_SUBTRACT_ATI = 0x8744, 0x8745, 0x8746
GL_SOURCE3_RGB_NV, GL_SOURCE3_ALPHA_NV, GL_OPERAND3_RGB_NV, GL_OPERAND3_ALPHA_NV = 0x8583, 0x858B, 0x8593, 0x859B
GL_COMBINE4_NV = 0x8503
ENV_MODES = (C.GL_COMBINE, GL_COMBINE4_NV)
# GL_COMBINE4_NV's functions of four arguments (ff_fragment_shader.cpp translate_mode)
_PRODUCTS = {C.GL_ADD: T.CM_ADD_PRODUCTS, C.GL_ADD_SIGNED: T.CM_ADD_PRODUCTS_SIGNED}

_MODES = {C.GL_REPLACE: T.CM_REPLACE, C.GL_MODULATE: T.CM_MODULATE, C.GL_ADD: T.CM_ADD,
          C.GL_ADD_SIGNED: T.CM_ADD_SIGNED, C.GL_INTERPOLATE: T.CM_INTERPOLATE, C.GL_SUBTRACT: T.CM_SUBTRACT,
          GL_MODULATE_ADD_ATI: T.CM_MODULATE_ADD, GL_MODULATE_SIGNED_ADD_ATI: T.CM_MODULATE_SIGNED_ADD,
          GL_MODULATE_SUBTRACT_ATI: T.CM_MODULATE_SUBTRACT}
_DOT3 = {C.GL_DOT3_RGB: T.CM_DOT3_RGB, C.GL_DOT3_RGBA: T.CM_DOT3_RGBA,
         GL_DOT3_RGB_EXT: T.CM_DOT3_RGB, GL_DOT3_RGBA_EXT: T.CM_DOT3_RGBA}
_SOURCES = {C.GL_TEXTURE: T.SRC_TEXTURE, C.GL_CONSTANT: T.SRC_CONSTANT, C.GL_PRIMARY_COLOR: T.SRC_PRIMARY,
            C.GL_PREVIOUS: T.SRC_PREVIOUS, C.GL_ZERO: T.SRC_ZERO, C.GL_ONE: T.SRC_ONE}
MAX_CROSSBAR_UNITS = 8        # GL_TEXTURE0 .. 7: the fixed-function units (texenv.c)
_RGB_OPERANDS = {C.GL_SRC_COLOR: T.OP_COLOR, C.GL_ONE_MINUS_SRC_COLOR: T.OP_ONE_MINUS_COLOR,
                 C.GL_SRC_ALPHA: T.OP_ALPHA, C.GL_ONE_MINUS_SRC_ALPHA: T.OP_ONE_MINUS_ALPHA}
_ALPHA_OPERANDS = {C.GL_SRC_ALPHA: T.OP_ALPHA, C.GL_ONE_MINUS_SRC_ALPHA: T.OP_ONE_MINUS_ALPHA}

SOURCES_RGB = (C.GL_SOURCE0_RGB, C.GL_SOURCE1_RGB, C.GL_SOURCE2_RGB, GL_SOURCE3_RGB_NV)
SOURCES_A = (C.GL_SOURCE0_ALPHA, C.GL_SOURCE1_ALPHA, C.GL_SOURCE2_ALPHA, GL_SOURCE3_ALPHA_NV)
OPERANDS_RGB = (C.GL_OPERAND0_RGB, C.GL_OPERAND1_RGB, C.GL_OPERAND2_RGB, GL_OPERAND3_RGB_NV)
OPERANDS_A = (C.GL_OPERAND0_ALPHA, C.GL_OPERAND1_ALPHA, C.GL_OPERAND2_ALPHA, GL_OPERAND3_ALPHA_NV)
SCALES = (C.GL_RGB_SCALE, C.GL_ALPHA_SCALE)

# texstate.c init_texture_unit's defaults (GL 1.5 table 6.22), queried on Mesa (the NV fourth
# argument: GL_CONSTANT, GL_SRC_ALPHA)
DEFAULT = {C.GL_COMBINE_RGB: C.GL_MODULATE, C.GL_COMBINE_ALPHA: C.GL_MODULATE,
           C.GL_SOURCE0_RGB: C.GL_TEXTURE, C.GL_SOURCE1_RGB: C.GL_PREVIOUS, C.GL_SOURCE2_RGB: C.GL_CONSTANT,
           GL_SOURCE3_RGB_NV: C.GL_CONSTANT,
           C.GL_SOURCE0_ALPHA: C.GL_TEXTURE, C.GL_SOURCE1_ALPHA: C.GL_PREVIOUS,
           C.GL_SOURCE2_ALPHA: C.GL_CONSTANT, GL_SOURCE3_ALPHA_NV: C.GL_CONSTANT,
           C.GL_OPERAND0_RGB: C.GL_SRC_COLOR, C.GL_OPERAND1_RGB: C.GL_SRC_COLOR,
           C.GL_OPERAND2_RGB: C.GL_SRC_ALPHA, GL_OPERAND3_RGB_NV: C.GL_SRC_ALPHA,
           C.GL_OPERAND0_ALPHA: C.GL_SRC_ALPHA, C.GL_OPERAND1_ALPHA: C.GL_SRC_ALPHA,
           C.GL_OPERAND2_ALPHA: C.GL_SRC_ALPHA, GL_OPERAND3_ALPHA_NV: C.GL_SRC_ALPHA,
           C.GL_RGB_SCALE: 1.0, C.GL_ALPHA_SCALE: 1.0}


def is_pname(pname):
    return pname in DEFAULT


def check(pname, value):
    """The GL error of setting ``pname`` to ``value`` (a number), or None."""
    if pname in SCALES:
        return None if value in (1.0, 2.0, 4.0) else C.GL_INVALID_VALUE
    v = int(value)
    if pname == C.GL_COMBINE_RGB:
        ok = v in _MODES or v in _DOT3
    elif pname == C.GL_COMBINE_ALPHA:
        ok = v in _MODES
    elif pname in SOURCES_RGB or pname in SOURCES_A:
        ok = v in _SOURCES or 0 <= v - C.GL_TEXTURE0 < MAX_CROSSBAR_UNITS
    elif pname in OPERANDS_RGB:
        ok = v in _RGB_OPERANDS
    else:
        ok = v in _ALPHA_OPERANDS
    return None if ok else C.GL_INVALID_ENUM


def stored(pname, value):
    return float(value) if pname in SCALES else int(value)


def _source_code(src, unit, rows):
    """A source's code: a crossbar GL_TEXTUREn is this unit's texture, row i of a
    multi-unit draw (SRC_UNIT + i), or SRC_NONE for a unit that is not drawn (disabled or
    incomplete: ff_fragment_shader.cpp's texture of a unit without coordinates is the
    scalar constant 0; pipeline/texture.py _rgb_arg)."""
    if src in _SOURCES:
        return _SOURCES[src]
    n = src - C.GL_TEXTURE0
    if rows is None:
        return T.SRC_TEXTURE if n == unit else T.SRC_NONE
    return T.SRC_UNIT + rows.index(n) if n in rows else T.SRC_NONE


def write_codes(tp, state, unit, rows=None, four=False):
    """Set tp's combine codes from the unit's combine ``state``; ``rows``: the units of a
    multi-unit draw in row order (None: the unit is drawn alone); ``four``: the mode is
    GL_COMBINE4_NV."""
    tp[T.TP_MODE_RGB] = tp[T.TP_MODE_A] = T.ENV_COMBINE
    mode_rgb = state[C.GL_COMBINE_RGB]
    shift_rgb = {1.0: 0, 2.0: 1, 4.0: 2}[state[C.GL_RGB_SCALE]]
    shift_a = {1.0: 0, 2.0: 1, 4.0: 2}[state[C.GL_ALPHA_SCALE]]
    # emit_texenv: the EXT dot3 functions ignore RGB_SCALE, DOT3_RGBA_EXT ALPHA_SCALE too
    if mode_rgb in (GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT):
        shift_rgb = 0
        if mode_rgb == GL_DOT3_RGBA_EXT:
            shift_a = 0
    tp[T.TP_CM_RGB] = _DOT3.get(mode_rgb, _MODES.get(mode_rgb))
    tp[T.TP_CM_A] = _MODES[state[C.GL_COMBINE_ALPHA]]
    if four:
        tp[T.TP_CM_RGB] = _PRODUCTS.get(mode_rgb, tp[T.TP_CM_RGB])
        tp[T.TP_CM_A] = _PRODUCTS.get(state[C.GL_COMBINE_ALPHA], tp[T.TP_CM_A])
    tp[T.TP_SHIFT_RGB], tp[T.TP_SHIFT_A] = shift_rgb, shift_a
    crossbar = False
    tp[T.TP_FOLD_RGB] = tp[T.TP_FOLD_A] = 0
    for j in range(4):
        for srcs, ops, at, op_at, table in ((SOURCES_RGB, OPERANDS_RGB, T.TP_SRC_RGB, T.TP_OP_RGB, _RGB_OPERANDS),
                                           (SOURCES_A, OPERANDS_A, T.TP_SRC_A, T.TP_OP_A, _ALPHA_OPERANDS)):
            code = _source_code(state[srcs[j]], unit, rows)
            if code == T.SRC_NONE and any(state[SOURCES_A[i]] == state[srcs[j]] and
                                          state[OPERANDS_A[i]] == C.GL_SRC_ALPHA for i in range(3 + four)):
                code = T.SRC_ZERO      # (its alpha read too: 1 - 0 is (1, 1, 1), measured)
            crossbar |= code >= T.SRC_UNIT
            tp[at + j] = code
            fold = T.TP_FOLD_RGB if at == T.TP_SRC_RGB else T.TP_FOLD_A
            if j < 2 and code in (T.SRC_ZERO, T.SRC_ONE, T.SRC_NONE) and not tp[fold] and not four:
                tp[fold] = 1 + j      # (a constant argument: pipeline/texture.py _function)
            tp[op_at + j] = table[state[ops[j]]]
    return crossbar
