"""Argument coercion as PyOpenGL does it.

``*v`` / ``*fv`` parameters accept lists, tuples, numpy arrays of any dtype, ctypes
arrays (``GLfloat_4(...)``, ``(GLfloat*4)(...)``), ctypes scalars and bare numbers.
PyOpenGL does not check the length against the pname; neither do we (GL reads what
the pname needs; a short array is padded as documented at each call site).
"""
import ctypes
import numpy as np

_CTYPES_SCALARS = (ctypes.c_float, ctypes.c_double, ctypes.c_int, ctypes.c_uint, ctypes.c_short,
                   ctypes.c_ushort, ctypes.c_byte, ctypes.c_ubyte, ctypes.c_long, ctypes.c_ulong,
                   ctypes.c_longlong, ctypes.c_ulonglong, ctypes.c_bool)


def scalar(x):
    """A number from a Python number, numpy scalar, ctypes scalar or 1-element sequence."""
    if isinstance(x, _CTYPES_SCALARS):
        return x.value
    if isinstance(x, (int, float, bool, np.generic)):
        return x
    return as_array(x, np.float64).reshape(-1)[0]


def as_array(x, dtype=np.float32):
    """A flat numpy array of ``dtype`` from any of PyOpenGL's accepted forms."""
    t = type(x)
    if (t is tuple or t is list) and (dtype is np.float32 or dtype is np.float64):
        # the common case (a tuple or list of numbers) at half np.asarray's cost; nested or
        # odd sequences fall through to np.asarray, which gives the same result or error
        try:
            return np.fromiter(x, dtype, len(x))
        except (TypeError, ValueError):
            pass
    if isinstance(x, np.ndarray):
        return x.astype(dtype, copy=False).reshape(-1)
    if isinstance(x, _CTYPES_SCALARS):
        return np.array([x.value], dtype)
    if isinstance(x, ctypes.Array):
        return np.ctypeslib.as_array(x).astype(dtype).reshape(-1)
    if isinstance(x, (int, float, bool, np.generic)):
        return np.array([x], dtype)
    return np.asarray(x, dtype=dtype).reshape(-1)


def as_float4(x, pad=(0.0, 0.0, 0.0, 1.0)):
    """Up to four floats, missing components filled from ``pad``."""
    a = as_array(x, np.float32)
    if a.size >= 4:
        return a[:4].copy()     # (a copy: ``a`` may be the caller's array)
    out = np.array(pad, np.float32)
    n = min(4, a.size)
    out[:n] = a[:n]
    return out
