"""Scalar arithmetic as llvmpipe's JIT code does it (float32, Mesa reference sections 2.5, 3).

* ``dp3``: NIR's ``lower_reduction`` sums the products z, then y, then x.
* MAD is an unfused multiply then add (llvmpipe sets ``lower_ffma32``); write it as ``a*b + c``.
* ``rsq`` = 1/sqrt(|x|), ``rcp`` = 1/x (both IEEE: the fast paths are disabled in gallivm).
* ``lp_pow``: gallivm's ``lp_build_pow`` = exp2(log2(x)*y) with polynomial log2/exp2 whose
  MADs are fused on FMA hosts (``llvm.fmuladd``), and ``pow(0, y) = 0``.

All functions take and return float32; Numba keeps float32 arithmetic in float32 as
long as no float64 constant is mixed in, hence the ``F(...)`` constants.
"""
import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic

F = np.float32

# lp_bld_arit.c: lp_build_log2_polynomial (LOG_POLY_DEGREE 4) and lp_build_exp2_polynomial
# (EXP_POLY_DEGREE 5), rounded to float32 as lp_build_const_vec does.
LOG2_C0, LOG2_C1, LOG2_C2, LOG2_C3, LOG2_C4 = (F(2.88539009343309178325), F(0.961791550404184197881),
                                                F(0.577440339438736392009), F(0.403343858251329912514),
                                                F(0.406718052498846252698))
EXP2_C0, EXP2_C1, EXP2_C2, EXP2_C3, EXP2_C4, EXP2_C5 = (F(1.0), F(0.693153073200168932794),
                                                        F(0.240153617044375388211),
                                                        F(0.0558263180532956664775),
                                                        F(0.00898934009049466391101),
                                                        F(0.00187757667519147912699))
ZERO = F(0.0)
ONE = F(1.0)


@intrinsic
def fma32(typingctx, a, b, c):
    """Fused a*b + c in float32 (one rounding): llvm.fmuladd is fused on FMA CPUs, as in
    gallivm's polynomials and lp_bld_interp's interpolation (Mesa ref 3.1, 7.2)."""
    sig = types.float32(types.float32, types.float32, types.float32)

    def codegen(context, builder, signature, args):
        f32 = ir.FloatType()
        fn = builder.module.declare_intrinsic("llvm.fma", [f32], ir.FunctionType(f32, [f32] * 3))
        return builder.call(fn, args)
    return sig, codegen


fma = fma32      # the vertex stage's fused MADs (lp_bld_arit.c lp_build_fmuladd)


@intrinsic
def float_bits(typingctx, x):
    """The IEEE bits of a float32 as an int32 (LLVMBuildBitCast), without a temporary array."""
    sig = types.int32(types.float32)

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.IntType(32))
    return sig, codegen


@intrinsic
def bits_float(typingctx, i):
    """The float32 whose IEEE bits are the int32 ``i``."""
    sig = types.float32(types.int32)

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.FloatType())
    return sig, codegen


@njit(cache=True, error_model="numpy")
def dp3(ax, ay, az, bx, by, bz):
    return (az * bz + ay * by) + ax * bx


@njit(cache=True, error_model="numpy")
def rsq(x):
    return ONE / np.sqrt(abs(x))


@njit(cache=True, error_model="numpy", inline="always")
def _log2_safe(x):
    # lp_build_log2_approx with handle_edge_cases: exponent field + polynomial of y = (m-1)/(m+1)
    if x < ZERO or x != x:
        return F(np.nan)
    if x == ZERO:
        return F(-np.inf)
    if x == F(np.inf):
        return F(np.inf)
    bits = float_bits(x)
    logexp = F(((bits >> 23) & 0xFF) - 127)
    mant = bits_float(np.int32((bits & 0x007FFFFF) | 0x3F800000))
    y = (mant - ONE) / (mant + ONE)
    z = y * y
    # lp_build_polynomial: even and odd halves in z^2, each a chain of fused MADs
    z2 = z * z
    even = fma(z2, fma(z2, LOG2_C4, LOG2_C2), LOG2_C0)
    odd = fma(z2, LOG2_C3, LOG2_C1)
    p = fma(odd, z, even)
    return fma(y, p, logexp)


@njit(cache=True, error_model="numpy", inline="always")
def _exp2(x):
    # lp_build_exp2: clamp to [-126.99999, 128], 2^floor(x) from exponent bits times a polynomial
    if x > F(128.0):
        x = F(128.0)
    if x < F(-126.99999):
        x = F(-126.99999)
    ip = np.floor(x)
    fp = x - ip
    expipart = bits_float(np.int32((np.int32(ip) + 127) << 23))
    f2 = fp * fp
    even = fma(f2, fma(f2, EXP2_C4, EXP2_C2), EXP2_C0)
    odd = fma(f2, fma(f2, EXP2_C5, EXP2_C3), EXP2_C1)
    return expipart * fma(odd, fp, even)


@njit(cache=True, error_model="numpy", inline="always")
def lp_pow(x, y):
    """llvmpipe's pow: exp2(log2_safe(x) * y), and exactly 0 when x == 0."""
    if x == ZERO:
        return ZERO
    return _exp2(_log2_safe(x) * y)
