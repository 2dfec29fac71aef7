"""Evaluator arithmetic as Mesa does it (``src/mesa/math/m_eval.c``), in float32.

* ``horner_curve``: a Bezier curve by Horner's scheme, ``out = s*out + (C(n,i)*t^i)*cp[i]``
  with s = 1 - t and the binomial coefficient built up as ``c *= (n - i); c *= 1/i``
  (1/i from a float table);
* ``horner_surf``: a tensor-product patch: first curves along the *shorter* order
  direction (u when vorder > uorder, else v), then one curve through those points;
* ``de_casteljau_surf``: point and the two (unscaled) partial derivatives for
  GL_AUTO_NORMAL, with m_eval.c's case split (min order < 3 / equal orders / u or v
  shorter) since each case rounds differently;
* ``eval_curve``/``eval_surf``: whole arrays of parameters at once (what
  ``api/evaluators.py`` calls), including vbo_exec_eval.c's rational correction of the
  derivatives for 4-component vertex maps, ``CROSS3`` and ``NORMALIZE_3FV``.

Every C expression is evaluated left to right with one float32 rounding per operation
and no FMA (Mesa's C code in the Debian build has no FMA contraction).
"""
import numpy as np
from numba import njit

F = np.float32
ONE = F(1.0)
ZERO = F(0.0)
MAX_EVAL_ORDER = 30
INV_TAB = np.array([0.0] + [np.float32(1.0) / np.float32(i) for i in range(1, MAX_EVAL_ORDER)],
                   np.float32)


@njit(cache=True, error_model="numpy")
def horner_curve(cp, t, out):
    """cp: (order, dim) control points; out[:dim] = the curve at t."""
    order, dim = cp.shape
    if order < 2:
        for k in range(dim):
            out[k] = cp[0, k]
        return
    bincoeff = F(order - 1)
    s = ONE - t
    bt = bincoeff * t
    for k in range(dim):
        out[k] = s * cp[0, k] + bt * cp[1, k]
    powert = t * t
    for i in range(2, order):
        bincoeff = bincoeff * F(order - i)
        bincoeff = bincoeff * INV_TAB[i]
        bp = bincoeff * powert
        for k in range(dim):
            out[k] = s * out[k] + bp * cp[i, k]
        powert = powert * t


@njit(cache=True, error_model="numpy")
def horner_surf(cn, u, v, out):
    """cn: (uorder, vorder, dim); out[:dim] = the patch at (u, v)."""
    uorder, vorder, dim = cn.shape
    if vorder > uorder:
        if uorder < 2:
            horner_curve(cn[0], v, out)
            return
        cp = np.empty((vorder, dim), np.float32)
        for j in range(vorder):
            # the control polygon's point j: the u-curve through cn[:, j]
            bincoeff = F(uorder - 1)
            s = ONE - u
            bu = bincoeff * u
            for k in range(dim):
                cp[j, k] = s * cn[0, j, k] + bu * cn[1, j, k]
            poweru = u * u
            for i in range(2, uorder):
                bincoeff = bincoeff * F(uorder - i)
                bincoeff = bincoeff * INV_TAB[i]
                bp = bincoeff * poweru
                for k in range(dim):
                    cp[j, k] = s * cp[j, k] + bp * cn[i, j, k]
                poweru = poweru * u
        horner_curve(cp, v, out)
    else:
        if vorder < 2:
            horner_curve(cn[:, 0, :], u, out)
            return
        cp = np.empty((uorder, dim), np.float32)
        for i in range(uorder):
            horner_curve(cn[i], v, cp[i])
        horner_curve(cp, u, out)


@njit(cache=True, error_model="numpy")
def de_casteljau_surf(cn, u, v, out, du, dv):
    """Point and derivative directions (m_eval.c _math_de_casteljau_surf); orders >= 2."""
    uorder, vorder, dim = cn.shape
    us = ONE - u
    vs = ONE - v
    mn = min(uorder, vorder)
    D = np.empty((uorder, vorder), np.float32)
    for k in range(dim):
        if mn < 3:
            if uorder == vorder:
                du[k] = vs * (cn[1, 0, k] - cn[0, 0, k]) + v * (cn[1, 1, k] - cn[0, 1, k])
                dv[k] = us * (cn[0, 1, k] - cn[0, 0, k]) + u * (cn[1, 1, k] - cn[1, 0, k])
                out[k] = us * (vs * cn[0, 0, k] + v * cn[0, 1, k]) + \
                    u * (vs * cn[1, 0, k] + v * cn[1, 1, k])
            elif mn == uorder:
                D[1, 0] = cn[1, 0, k] - cn[0, 0, k]
                D[0, 0] = us * cn[0, 0, k] + u * cn[1, 0, k]
                for j in range(vorder - 1):
                    D[1, j + 1] = cn[1, j + 1, k] - cn[0, j + 1, k]
                    D[1, j] = vs * D[1, j] + v * D[1, j + 1]
                    D[0, j + 1] = us * cn[0, j + 1, k] + u * cn[1, j + 1, k]
                    D[0, j] = vs * D[0, j] + v * D[0, j + 1]
                for h in range(mn, vorder - 1):
                    for j in range(vorder - h):
                        D[1, j] = vs * D[1, j] + v * D[1, j + 1]
                        D[0, j] = vs * D[0, j] + v * D[0, j + 1]
                dv[k] = D[0, 1] - D[0, 0]
                du[k] = vs * D[1, 0] + v * D[1, 1]
                out[k] = vs * D[0, 0] + v * D[0, 1]
            else:
                D[0, 1] = cn[0, 1, k] - cn[0, 0, k]
                D[0, 0] = vs * cn[0, 0, k] + v * cn[0, 1, k]
                for i in range(uorder - 1):
                    D[i + 1, 1] = cn[i + 1, 1, k] - cn[i + 1, 0, k]
                    D[i, 1] = us * D[i, 1] + u * D[i + 1, 1]
                    D[i + 1, 0] = vs * cn[i + 1, 0, k] + v * cn[i + 1, 1, k]
                    D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
                for h in range(mn, uorder - 1):
                    for i in range(uorder - h):
                        D[i, 1] = us * D[i, 1] + u * D[i + 1, 1]
                        D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
                du[k] = D[1, 0] - D[0, 0]
                dv[k] = us * D[0, 1] + u * D[1, 1]
                out[k] = us * D[0, 0] + u * D[1, 0]
            continue
        # first bilinear step, then bilinear steps down to a 2x2 (or 2xN / Nx2) net
        for i in range(uorder - 1):
            D[i, 0] = us * cn[i, 0, k] + u * cn[i + 1, 0, k]
            for j in range(vorder - 1):
                D[i, j + 1] = us * cn[i, j + 1, k] + u * cn[i + 1, j + 1, k]
                D[i, j] = vs * D[i, j] + v * D[i, j + 1]
        for h in range(2, mn - 1):
            for i in range(uorder - h):
                D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
                for j in range(vorder - h):
                    D[i, j + 1] = us * D[i, j + 1] + u * D[i + 1, j + 1]
                    D[i, j] = vs * D[i, j] + v * D[i, j + 1]
        if uorder == vorder:
            du[k] = vs * (D[1, 0] - D[0, 0]) + v * (D[1, 1] - D[0, 1])
            dv[k] = us * (D[0, 1] - D[0, 0]) + u * (D[1, 1] - D[1, 0])
            out[k] = us * (vs * D[0, 0] + v * D[0, 1]) + u * (vs * D[1, 0] + v * D[1, 1])
        elif mn == uorder:
            D[2, 0] = D[1, 0] - D[0, 0]
            D[0, 0] = us * D[0, 0] + u * D[1, 0]
            for j in range(vorder - 1):
                D[2, j + 1] = D[1, j + 1] - D[0, j + 1]
                D[2, j] = vs * D[2, j] + v * D[2, j + 1]
                D[0, j + 1] = us * D[0, j + 1] + u * D[1, j + 1]
                D[0, j] = vs * D[0, j] + v * D[0, j + 1]
            for h in range(mn, vorder - 1):
                for j in range(vorder - h):
                    D[2, j] = vs * D[2, j] + v * D[2, j + 1]
                    D[0, j] = vs * D[0, j] + v * D[0, j + 1]
            dv[k] = D[0, 1] - D[0, 0]
            du[k] = vs * D[2, 0] + v * D[2, 1]
            out[k] = vs * D[0, 0] + v * D[0, 1]
        else:
            D[0, 2] = D[0, 1] - D[0, 0]
            D[0, 0] = vs * D[0, 0] + v * D[0, 1]
            for i in range(uorder - 1):
                D[i + 1, 2] = D[i + 1, 1] - D[i + 1, 0]
                D[i, 2] = us * D[i, 2] + u * D[i + 1, 2]
                D[i + 1, 0] = vs * D[i + 1, 0] + v * D[i + 1, 1]
                D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
            for h in range(mn, uorder - 1):
                for i in range(uorder - h):
                    D[i, 2] = us * D[i, 2] + u * D[i + 1, 2]
                    D[i, 0] = us * D[i, 0] + u * D[i + 1, 0]
            du[k] = D[1, 0] - D[0, 0]
            dv[k] = us * D[0, 2] + u * D[1, 2]
            out[k] = us * D[0, 0] + u * D[1, 0]


@njit(cache=True, error_model="numpy")
def eval_curve(points, u1, du, us, out):
    """out[n, :dim] (pre-filled with (0, 0, 0, 1)) for parameters us: uu = (u - u1) * du."""
    for n in range(us.shape[0]):
        horner_curve(points, (us[n] - u1) * du, out[n])


@njit(cache=True, error_model="numpy")
def eval_surf(points, u1, du, v1, dv, us, vs, auto_normal, out, normals):
    """out[n, :dim] for (us[n], vs[n]); with ``auto_normal`` also normals[n] =
    NORMALIZE_3FV(CROSS3(du, dv)), the derivatives made rational for 4-component maps."""
    dim = points.shape[2]
    a = np.zeros(4, np.float32)
    b = np.zeros(4, np.float32)
    for n in range(us.shape[0]):
        uu = (us[n] - u1) * du
        vv = (vs[n] - v1) * dv
        p = out[n]
        if not auto_normal:
            horner_surf(points, uu, vv, p)
            continue
        de_casteljau_surf(points, uu, vv, p, a, b)
        if dim == 4:
            for k in range(3):
                a[k] = a[k] * p[3] - a[3] * p[k]
            for k in range(3):
                b[k] = b[k] * p[3] - b[3] * p[k]
        nx = a[1] * b[2] - a[2] * b[1]
        ny = a[2] * b[0] - a[0] * b[2]
        nz = a[0] * b[1] - a[1] * b[0]
        ln = nx * nx + ny * ny + nz * nz
        if ln != ZERO:
            ln = ONE / np.sqrt(ln)
            nx = nx * ln; ny = ny * ln; nz = nz * ln
        normals[n, 0] = nx; normals[n, 1] = ny; normals[n, 2] = nz
