"""GLU's matrix helpers, computed as libGLU 9.0 (SGI/Mesa) computes them.

gluPerspective works in double and ends in glMultMatrixd; gluLookAt works in
float (libGLU's `float` vectors) and ends in glMultMatrixf + glTranslated;
gluPickMatrix ends in glTranslatef + glScalef; gluOrtho2D is glOrtho(..., -1, 1).
gluProject/gluUnProject are pure double arithmetic, evaluated here in the same
order as libGLU so results agree to the bit.  The call signatures and return
values follow PyOpenGL (tuples; ValueError when the projection fails).
"""
import math

import numpy as np

__all__ = ['gluOrtho2D', 'gluPerspective', 'gluLookAt', 'gluPickMatrix',
           'gluProject', 'gluUnProject', 'gluUnProject4']

f32 = np.float32
GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_VIEWPORT = 0x0BA6, 0x0BA7, 0x0BA2


def _namespace(gl):
    if gl is None:
        from pyfixedgl import GL as gl
    return gl


def gluOrtho2D(left, right, bottom, top, gl=None):
    _namespace(gl).glOrtho(left, right, bottom, top, -1.0, 1.0)


def gluPerspective(fovy, aspect, zNear, zFar, gl=None):
    fovy, aspect, zNear, zFar = float(fovy), float(aspect), float(zNear), float(zFar)
    radians = fovy / 2 * math.pi / 180
    delta_z = zFar - zNear
    if not math.isfinite(radians):        # C's sin and cos of inf / NaN: NaN (Python raises)
        sine = cosine = math.nan
    else:
        sine, cosine = math.sin(radians), math.cos(radians)
    if delta_z == 0 or sine == 0 or aspect == 0:
        return
    cotangent = cosine / sine
    m = [0.0] * 16                                  # column-major
    m[0] = cotangent / aspect
    m[5] = cotangent
    m[10] = -(zFar + zNear) / delta_z
    m[11] = -1.0
    m[14] = -2 * zNear * zFar / delta_z
    _namespace(gl).glMultMatrixd(m)


def _normalized(v):
    r = f32(math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]))
    if r == 0.0:
        return v
    return [v[0] / r, v[1] / r, v[2] / r]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def gluLookAt(eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ, gl=None):
    eye = [float(eyeX), float(eyeY), float(eyeZ)]
    forward = _normalized([f32(float(c) - e) for c, e in zip((centerX, centerY, centerZ), eye)])
    up = [f32(upX), f32(upY), f32(upZ)]
    side = _normalized(_cross(forward, up))
    up = _cross(side, forward)
    m = np.zeros(16, dtype=f32)                     # column-major: rows side, up, -forward
    m[0:12:4], m[1:12:4], m[2:12:4] = side, up, [-c for c in forward]
    m[15] = 1
    gl = _namespace(gl)
    gl.glMultMatrixf(m)
    gl.glTranslated(-eye[0], -eye[1], -eye[2])


def gluPickMatrix(x, y, deltaX, deltaY, viewport, gl=None):
    x, y, dx, dy = float(x), float(y), float(deltaX), float(deltaY)
    vx, vy, vw, vh = (int(v) for v in np.asarray(viewport).reshape(-1)[:4])
    if dx <= 0 or dy <= 0:
        return
    gl = _namespace(gl)
    gl.glTranslatef(float(f32((vw - 2 * (x - vx)) / dx)), float(f32((vh - 2 * (y - vy)) / dy)), 0.0)
    gl.glScalef(float(f32(vw / dx)), float(f32(vh / dy)), 1.0)


# -- double-precision helpers ------------------------------------------------

def _matrix(m):
    return [float(v) for v in np.asarray(m, dtype=np.float64).reshape(-1)[:16]]


def _transform(m, v):
    """out[i] = v0*m[i] + v1*m[4+i] + v2*m[8+i] + v3*m[12+i] (column-major m)."""
    return [v[0] * m[i] + v[1] * m[4 + i] + v[2] * m[8 + i] + v[3] * m[12 + i] for i in range(4)]


def _multiply(a, b):
    """r[i*4+j] = sum_k a[i*4+k] * b[k*4+j], summed k = 0..3 left to right."""
    return [a[i * 4] * b[j] + a[i * 4 + 1] * b[4 + j] + a[i * 4 + 2] * b[8 + j]
            + a[i * 4 + 3] * b[12 + j] for i in range(4) for j in range(4)]


# The inverse by cofactors, term by term in libGLU's order (each term is
# sign * m[a] * m[b] * m[c], summed left to right).
_COFACTOR_TERMS = """
 0 +5.10.15 -5.11.14 -9.6.15 +9.7.14 +13.6.11 -13.7.10
 1 -1.10.15 +1.11.14 +9.2.15 -9.3.14 -13.2.11 +13.3.10
 2 +1.6.15 -1.7.14 -5.2.15 +5.3.14 +13.2.7 -13.3.6
 3 -1.6.11 +1.7.10 +5.2.11 -5.3.10 -9.2.7 +9.3.6
 4 -4.10.15 +4.11.14 +8.6.15 -8.7.14 -12.6.11 +12.7.10
 5 +0.10.15 -0.11.14 -8.2.15 +8.3.14 +12.2.11 -12.3.10
 6 -0.6.15 +0.7.14 +4.2.15 -4.3.14 -12.2.7 +12.3.6
 7 +0.6.11 -0.7.10 -4.2.11 +4.3.10 +8.2.7 -8.3.6
 8 +4.9.15 -4.11.13 -8.5.15 +8.7.13 +12.5.11 -12.7.9
 9 -0.9.15 +0.11.13 +8.1.15 -8.3.13 -12.1.11 +12.3.9
10 +0.5.15 -0.7.13 -4.1.15 +4.3.13 +12.1.7 -12.3.5
11 -0.5.11 +0.7.9 +4.1.11 -4.3.9 -8.1.7 +8.3.5
12 -4.9.14 +4.10.13 +8.5.14 -8.6.13 -12.5.10 +12.6.9
13 +0.9.14 -0.10.13 -8.1.14 +8.2.13 +12.1.10 -12.2.9
14 -0.5.14 +0.6.13 +4.1.14 -4.2.13 -12.1.6 +12.2.5
15 +0.5.10 -0.6.9 -4.1.10 +4.2.9 +8.1.6 -8.2.5
"""
_COFACTORS = [[(1.0 if t[0] == '+' else -1.0, *map(int, t[1:].split('.'))) for t in line.split()[1:]]
              for line in _COFACTOR_TERMS.strip().splitlines()]


def _inverse(m):
    inv = []
    for terms in _COFACTORS:
        acc = 0.0
        for k, (sign, a, b, c) in enumerate(terms):
            p = m[a] * m[b] * m[c]
            acc = sign * p if k == 0 else (acc + p if sign > 0 else acc - p)
        inv.append(acc)
    det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12]
    if det == 0:
        return None
    det = 1.0 / det
    return [v * det for v in inv]


def _current(gl, model, proj, view):
    if model is None or proj is None or view is None:
        gl = _namespace(gl)
        model = gl.glGetDoublev(GL_MODELVIEW_MATRIX) if model is None else model
        proj = gl.glGetDoublev(GL_PROJECTION_MATRIX) if proj is None else proj
        view = gl.glGetIntegerv(GL_VIEWPORT) if view is None else view
    return _matrix(model), _matrix(proj), [int(v) for v in np.asarray(view).reshape(-1)[:4]]


def gluProject(objX, objY, objZ, model=None, proj=None, view=None, gl=None):
    """-> (winX, winY, winZ); ValueError if the point projects to w == 0."""
    model, proj, view = _current(gl, model, proj, view)
    v = _transform(proj, _transform(model, [float(objX), float(objY), float(objZ), 1.0]))
    if v[3] == 0.0:
        raise ValueError('Projection failed!')
    x, y, z = (c / v[3] * 0.5 + 0.5 for c in v[:3])
    return x * view[2] + view[0], y * view[3] + view[1], z


def _unproject(win, model, proj, view, near=None, far=None):
    inv = _inverse(_multiply(model, proj))
    if inv is None:
        raise ValueError('Projection failed!')
    x = (win[0] - view[0]) / view[2]
    y = (win[1] - view[1]) / view[3]
    z = win[2] if near is None else (win[2] - near) / (far - near)
    out = _transform(inv, [x * 2 - 1, y * 2 - 1, z * 2 - 1, win[3]])
    if out[3] == 0.0:
        raise ValueError('Projection failed!')
    return out


def gluUnProject(winX, winY, winZ, model=None, proj=None, view=None, gl=None):
    """-> (objX, objY, objZ); ValueError if the matrices are singular."""
    model, proj, view = _current(gl, model, proj, view)
    out = _unproject([float(winX), float(winY), float(winZ), 1.0], model, proj, view)
    return out[0] / out[3], out[1] / out[3], out[2] / out[3]


def gluUnProject4(winX, winY, winZ, clipW, model=None, proj=None, view=None,
                  near=0.0, far=1.0, gl=None):
    """-> (objX, objY, objZ, objW)."""
    model, proj, view = _current(gl, model, proj, view)
    out = _unproject([float(winX), float(winY), float(winZ), float(clipW)], model, proj, view,
                     float(near), float(far))
    return tuple(out)
