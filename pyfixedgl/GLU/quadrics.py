"""GLU quadrics, call for call as libGLU 9.0 (SGI/Mesa, quad.c) draws them.

libGLU draws quadrics in immediate mode: glBegin(GL_QUAD_STRIP |
GL_TRIANGLE_FAN | GL_LINE_STRIP | GL_POINTS), then per vertex an optional
glNormal3f, an optional glTexCoord2f and glVertex3f, then glEnd; a few
glNormal3f calls come before glBegin.  Its sin/cos tables are float (GLfloat)
values of the C library's double sin/cos of a float angle, and its radii and
heights mix float and double in a fixed way; this module reproduces that
arithmetic with numpy float32/float64 so that the values passed to GL are the
same floats, in the same order.

The computed call list is cached per (quadric state, arguments); drawing
replays it through the ``gl`` namespace (default ``pyfixedgl.GL``).

Where libGLU reads table entries it never wrote (uninitialised stack memory),
its output is undefined; this module then uses the values the table would hold
if it had been filled (see _tables) and 0.0 past its end.  Those cases are:
GLU_FLAT normals with GLU_POINT or GLU_SILHOUETTE (sphere and cylinder), and
the south-pole normal of a filled smooth sphere with stacks > slices.
"""
import math
from functools import lru_cache

import numpy as np

from ._constants import (GLU_SMOOTH, GLU_FLAT, GLU_NONE, GLU_OUTSIDE, GLU_INSIDE, GLU_POINT,
                         GLU_LINE, GLU_FILL, GLU_SILHOUETTE, GLU_ERROR, GLU_INVALID_ENUM,
                         GLU_INVALID_VALUE)

__all__ = ['GLUQuadric', 'GLUquadric', 'gluNewQuadric', 'gluDeleteQuadric', 'gluQuadricCallback',
           'gluQuadricNormals', 'gluQuadricTexture', 'gluQuadricOrientation',
           'gluQuadricDrawStyle', 'gluCylinder', 'gluDisk', 'gluPartialDisk', 'gluSphere']

f32 = np.float32
GL_POINTS, GL_LINE_STRIP, GL_TRIANGLE_FAN, GL_QUAD_STRIP = 0, 3, 6, 8
CACHE_SIZE = 240                     # libGLU clamps slices (and sphere stacks) below this
PI = math.pi


def _namespace(gl):
    if gl is None:
        from pyfixedgl import GL as gl
    return gl


class GLUQuadric:
    """Quadric state: normals, texture coordinates, orientation, draw style."""

    def __init__(self):
        self.normals = GLU_SMOOTH
        self.textureCoords = False
        self.orientation = GLU_OUTSIDE
        self.drawStyle = GLU_FILL
        self.errorCallback = None

    def _error(self, which):
        if self.errorCallback is not None:
            self.errorCallback(which)

    def _key(self):
        return (self.normals, bool(self.textureCoords), self.orientation, self.drawStyle)


GLUquadric = GLUQuadric


def gluNewQuadric():
    return GLUQuadric()


def gluDeleteQuadric(quad):
    pass


def gluQuadricCallback(quad, which=GLU_ERROR, function=None):
    if which != GLU_ERROR:
        quad._error(GLU_INVALID_ENUM)
        return
    quad.errorCallback = function


def _set(quad, attr, value, allowed):
    if value not in allowed:
        quad._error(GLU_INVALID_ENUM)
        return
    setattr(quad, attr, int(value))


def gluQuadricNormals(quad, normals):
    _set(quad, 'normals', normals, (GLU_SMOOTH, GLU_FLAT, GLU_NONE))


def gluQuadricOrientation(quad, orientation):
    _set(quad, 'orientation', orientation, (GLU_OUTSIDE, GLU_INSIDE))


def gluQuadricDrawStyle(quad, drawStyle):
    _set(quad, 'drawStyle', drawStyle, (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE))


def gluQuadricTexture(quad, textureCoords):
    quad.textureCoords = bool(textureCoords)


# -- the call list ------------------------------------------------------------
# A call list is a tuple of items: ('n', (x, y, z)) for a glNormal3f outside
# glBegin/glEnd, or (mode, vertices, normals, texcoords) for one primitive, where
# vertices is a list of (x, y, z), normals a same-length list of (x, y, z) or
# None (no glNormal3f before that vertex) or None for none at all, and
# texcoords a list of (s, t) or None.

class _Calls:
    def __init__(self):
        self.items = []

    def normal(self, n):
        self.items.append(('n', tuple(float(c) for c in n)))

    def prim(self, mode, verts, norms=None, norm_mask=None, tex=None):
        verts = np.asarray(verts, f32).reshape(-1, 3).tolist()
        nl = None
        if norms is not None:
            nl = np.broadcast_to(np.asarray(norms, f32), (len(verts), 3)).tolist()
            if norm_mask is not None:
                nl = [n if keep else None for n, keep in zip(nl, norm_mask)]
        tl = None if tex is None else np.asarray(tex, f32).reshape(-1, 2).tolist()
        self.items.append((mode, verts, nl, tl))


def _emit(gl, items):
    for item in items:
        if item[0] == 'n':
            gl.glNormal3f(*item[1])
            continue
        mode, verts, norms, tex = item
        gl.glBegin(mode)
        for k, v in enumerate(verts):
            if norms is not None and norms[k] is not None:
                gl.glNormal3f(*norms[k])
            if tex is not None:
                gl.glTexCoord2f(*tex[k])
            gl.glVertex3f(*v)
        gl.glEnd()


def _sincos(angles):
    """float32 angles -> float32 sin, cos (the C library's double functions)."""
    return (np.array([math.sin(a) for a in angles.tolist()], f32),
            np.array([math.cos(a) for a in angles.tolist()], f32))


def _f32_angles(numerators, denominator):
    return np.array([n / denominator for n in numerators], dtype=np.float64).astype(f32)


def _ratio(i, n):
    """(float) i / n, in float32."""
    return np.asarray(i, f32) / f32(n)


def _lerp_radius(r0, delta, j, n):
    """r0 - delta * ((float) j / n): float32 product, double difference, float32."""
    return (float(r0) - (delta * _ratio(j, n)).astype(np.float64)).astype(f32)


def _pad(a):
    out = np.zeros(CACHE_SIZE, f32)
    out[:len(a)] = a
    return out


def _interleave(a, b):
    return np.stack([a, b], axis=1).reshape(-1, a.shape[-1])


def _xyz(x, y, z):
    x, y, z = np.broadcast_arrays(np.asarray(x, f32), np.asarray(y, f32), np.asarray(z, f32))
    return np.stack([x, y, z], axis=-1)


# -- cylinder -------------------------------------------------------------------

def gluCylinder(quad, base, top, height, slices, stacks, gl=None):
    base, top, height, slices, stacks = float(base), float(top), float(height), int(slices), int(stacks)
    slices = min(slices, CACHE_SIZE - 1)
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        quad._error(GLU_INVALID_VALUE)
        return
    delta = f32(base - top)
    length = f32(math.sqrt(float(delta * delta) + height * height))
    if length == 0.0:
        quad._error(GLU_INVALID_VALUE)
        return
    _emit(_namespace(gl), _cylinder_calls(quad._key(), base, top, height, slices, stacks))


@lru_cache(maxsize=64)
def _cylinder_calls(key, base, top, height, slices, stacks):
    normals, tex, orientation, style = key
    delta = f32(base - top)
    length = f32(math.sqrt(float(delta * delta) + height * height))
    z_normal = delta / length
    xy_ratio = float(f32(height / float(length)))
    if orientation != GLU_OUTSIDE:
        xy_ratio = -xy_ratio
    ang = _f32_angles([2 * PI * i for i in range(slices)], slices)
    ang3 = _f32_angles([2 * PI * (i - 0.5) for i in range(slices)], slices)
    sin_c, cos_c = _sincos(ang)
    # normal tables: float(ratio * double sin(angle)), one rounding
    sin2 = np.array([xy_ratio * math.sin(a) for a in ang.tolist()], f32)
    cos2 = np.array([xy_ratio * math.cos(a) for a in ang.tolist()], f32)
    sin3 = np.array([xy_ratio * math.sin(a) for a in ang3.tolist()], f32)
    cos3 = np.array([xy_ratio * math.cos(a) for a in ang3.tolist()], f32)
    sin_c, cos_c, sin2, cos2, sin3, cos3 = (np.append(a, a[0]) for a in
                                            (sin_c, cos_c, sin2, cos2, sin3, cos3))
    if normals == GLU_FLAT:
        face_n = _xyz(sin3, cos3, z_normal)
    elif normals == GLU_SMOOTH:
        face_n = _xyz(sin2, cos2, z_normal)
    else:
        face_n = None
    vert_n = None if normals == GLU_NONE else _xyz(sin2, cos2, z_normal)

    def z_at(j):
        return f32(j * height / stacks)

    def ring(j):
        r = _lerp_radius(base, delta, j, stacks)
        return _xyz(r * sin_c, r * cos_c, z_at(j))

    s_tex = f32(1) - _ratio(np.arange(slices + 1), slices)

    def ring_tex(j):
        return _xyz(s_tex, _ratio(j, stacks), 0)[:, :2]

    calls = _Calls()
    if style == GLU_FILL:
        for j in range(stacks):
            lo, hi = ring(j), ring(j + 1)
            tl, th = ring_tex(j), ring_tex(j + 1)
            first, second = (lo, hi) if orientation == GLU_OUTSIDE else (hi, lo)
            t1, t2 = (tl, th) if orientation == GLU_OUTSIDE else (th, tl)
            norms = None if face_n is None else _interleave(face_n, face_n)
            mask = [k % 2 == 0 for k in range(2 * (slices + 1))]
            calls.prim(GL_QUAD_STRIP, _interleave(first, second), norms, mask,
                       _interleave(t1, t2) if tex else None)
    elif style == GLU_POINT:
        verts = np.stack([ring(j)[:slices] for j in range(stacks + 1)], axis=1)
        texs = np.stack([ring_tex(j)[:slices] for j in range(stacks + 1)], axis=1)
        norms = None if vert_n is None else np.repeat(vert_n[:slices], stacks + 1, axis=0)
        mask = [k % (stacks + 1) == 0 for k in range(slices * (stacks + 1))]
        calls.prim(GL_POINTS, verts, norms, mask, texs.reshape(-1, 2) if tex else None)
    else:
        rings = list(range(1, stacks)) if style == GLU_LINE else []
        for j in rings + [0, stacks]:
            calls.prim(GL_LINE_STRIP, ring(j), face_n, None, ring_tex(j) if tex else None)
        all_rings = np.stack([ring(j) for j in range(stacks + 1)], axis=1)
        all_tex = np.stack([ring_tex(j) for j in range(stacks + 1)], axis=1)
        for i in range(slices):
            if vert_n is not None:
                calls.normal((sin2[i], cos2[i], 0.0))
            calls.prim(GL_LINE_STRIP, all_rings[i], None, None, all_tex[i] if tex else None)
    return tuple(calls.items)


# -- disks ----------------------------------------------------------------------

def gluDisk(quad, inner, outer, slices, loops, gl=None):
    gluPartialDisk(quad, inner, outer, slices, loops, 0.0, 360.0, gl=gl)


def gluPartialDisk(quad, inner, outer, slices, loops, start, sweep, gl=None):
    inner, outer, slices, loops = float(inner), float(outer), int(slices), int(loops)
    start, sweep = float(start), float(sweep)
    slices = min(slices, CACHE_SIZE - 1)
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        quad._error(GLU_INVALID_VALUE)
        return
    if sweep < -360.0 or sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start, sweep = start + sweep, -sweep
    _emit(_namespace(gl), _disk_calls(quad._key(), inner, outer, slices, loops, start, sweep))


@lru_cache(maxsize=64)
def _disk_calls(key, inner, outer, slices, loops, start, sweep):
    normals, tex, orientation, style = key
    full = sweep == 360.0
    slices2 = slices if full else slices + 1
    delta = f32(outer - inner)
    offset = float(f32(start / 180.0 * PI))
    step = (PI * sweep) / 180.0
    angles = np.array([offset + step * i / slices for i in range(slices + 1)]).astype(f32)
    sin_c, cos_c = _sincos(angles)
    if full:
        sin_c[slices], cos_c[slices] = sin_c[0], cos_c[0]
    calls = _Calls()
    if normals != GLU_NONE:
        calls.normal((0.0, 0.0, 1.0 if orientation == GLU_OUTSIDE else -1.0))
    outside = orientation == GLU_OUTSIDE

    def radius(j):
        return _lerp_radius(outer, delta, j, loops)

    def loop(r, idx=slice(None)):
        return _xyz(r * sin_c[idx], r * cos_c[idx], 0)

    def loop_tex(r, idx=slice(None)):
        t = (np.asarray(r, np.float64) / outer / 2).astype(f32)
        s = ((t * sin_c[idx]).astype(np.float64) + 0.5).astype(f32)
        u = ((t * cos_c[idx]).astype(np.float64) + 0.5).astype(f32)
        return np.stack(np.broadcast_arrays(s, u), axis=-1)

    def spoke(i):
        r = radius(np.arange(loops + 1))
        return _xyz(r * sin_c[i], r * cos_c[i], 0), loop_tex(r, i)

    if style == GLU_FILL:
        finish = loops
        if inner == 0.0:
            finish = loops - 1
            r = radius(loops - 1)
            order = slice(None, None, -1) if outside else slice(None)
            verts = np.concatenate([[[0, 0, 0]], loop(r)[order]])
            texs = np.concatenate([[[0.5, 0.5]], loop_tex(r)[order]])
            calls.prim(GL_TRIANGLE_FAN, verts, tex=texs if tex else None)
        for j in range(finish):
            lo, hi = radius(j), radius(j + 1)
            first, second = (lo, hi) if outside else (hi, lo)
            calls.prim(GL_QUAD_STRIP, _interleave(loop(first), loop(second)),
                       tex=_interleave(loop_tex(first), loop_tex(second)) if tex else None)
    elif style == GLU_POINT:
        pts = [spoke(i) for i in range(slices2)]
        calls.prim(GL_POINTS, np.concatenate([p[0] for p in pts]),
                   tex=np.concatenate([p[1] for p in pts]) if tex else None)
    elif style == GLU_LINE:
        if inner == outer:
            s = ((sin_c / f32(2)).astype(np.float64) + 0.5).astype(f32)
            u = ((cos_c / f32(2)).astype(np.float64) + 0.5).astype(f32)
            verts = _xyz((inner * sin_c.astype(np.float64)).astype(f32),
                         (inner * cos_c.astype(np.float64)).astype(f32), 0)
            calls.prim(GL_LINE_STRIP, verts, tex=np.stack([s, u], -1) if tex else None)
            return tuple(calls.items)
        for j in range(loops + 1):
            r = radius(j)
            calls.prim(GL_LINE_STRIP, loop(r), tex=loop_tex(r) if tex else None)
        for i in range(slices2):
            v, t = spoke(i)
            calls.prim(GL_LINE_STRIP, v, tex=t if tex else None)
    elif style == GLU_SILHOUETTE:
        if sweep < 360.0:
            for i in (0, slices):
                v, t = spoke(i)
                calls.prim(GL_LINE_STRIP, v, tex=t if tex else None)
        for j in (0, loops):
            r = radius(j)
            calls.prim(GL_LINE_STRIP, loop(r), tex=loop_tex(r) if tex else None)
            if inner == outer:
                break
    return tuple(calls.items)


# -- sphere ---------------------------------------------------------------------

def gluSphere(quad, radius, slices, stacks, gl=None):
    radius, slices, stacks = float(radius), int(slices), int(stacks)
    slices = min(slices, CACHE_SIZE - 1)
    stacks = min(stacks, CACHE_SIZE - 1)
    if slices < 2 or stacks < 1 or radius < 0.0:
        quad._error(GLU_INVALID_VALUE)
        return
    _emit(_namespace(gl), _sphere_calls(quad._key(), radius, slices, stacks))


@lru_cache(maxsize=64)
def _sphere_calls(key, radius, slices, stacks):
    normals, tex, orientation, style = key
    outside = orientation == GLU_OUTSIDE
    sgn = 1.0 if outside else -1.0
    a_ang = _f32_angles([2 * PI * i for i in range(slices)], slices)
    b_ang = _f32_angles([PI * j for j in range(stacks + 1)], stacks)
    sin1a, cos1a = _sincos(a_ang)
    b_list = b_ang.tolist()
    sin2b = np.array([sgn * math.sin(a) for a in b_list], f32)
    cos2b = np.array([sgn * math.cos(a) for a in b_list], f32)
    sin1b = np.array([radius * math.sin(a) for a in b_list], f32)
    cos1b = np.array([radius * math.cos(a) for a in b_list], f32)
    sin1b[0] = sin1b[stacks] = 0
    sin3a, cos3a = _sincos(_f32_angles([2 * PI * (i - 0.5) for i in range(slices)], slices))
    b3 = _f32_angles([PI * (j - 0.5) for j in range(stacks + 1)], stacks).tolist()
    sin3b = np.array([sgn * math.sin(a) for a in b3], f32)
    cos3b = np.array([sgn * math.cos(a) for a in b3], f32)
    sin1a, cos1a, sin3a, cos3a = (np.append(a, a[0]) for a in (sin1a, cos1a, sin3a, cos3a))
    sin2a, cos2a = sin1a, cos1a
    smooth, flat = normals == GLU_SMOOTH, normals == GLU_FLAT
    calls = _Calls()
    s_tex = f32(1) - _ratio(np.arange(slices + 1), slices)

    def ring(st, z, n=slice(None)):
        return _xyz(st * sin1a[n], st * cos1a[n], z)

    def tex_row(j, n=slice(None)):
        return _xyz(s_tex[n], f32(1) - _ratio(j, stacks), 0)[:, :2]

    def ring_normals(sa, ca, st, ct):
        return _xyz(sa * st, ca * st, ct)

    if style == GLU_FILL:
        start, finish = 0, stacks
        if not tex:
            start, finish = 1, stacks - 1
            for pole in (0, 1):
                j = 1 if pole == 0 else stacks - 1
                st2, z = sin1b[j], cos1b[j]
                if flat:
                    st3, ct3 = (sin3b[1], cos3b[1]) if pole == 0 else (sin3b[stacks], cos3b[stacks])
                elif smooth:
                    st3, ct3 = sin2b[j], cos2b[j]
                    p = 0 if pole == 0 else stacks
                    sa = _pad(sin2a)[p], _pad(cos2a)[p]
                    calls.normal((sa[0] * sin2b[p], sa[1] * sin2b[p], cos2b[p]))
                # north fan runs backwards outside, south fan backwards inside
                backwards = outside if pole == 0 else not outside
                order = np.arange(slices, -1, -1) if backwards else np.arange(slices + 1)
                apex = [[0.0, 0.0, float(f32(radius if pole == 0 else -radius))]]
                verts = np.concatenate([apex, ring(st2, z)[order]])
                norms, mask = None, None
                if smooth:
                    norms = np.concatenate([[[0, 0, 0]], ring_normals(sin2a, cos2a, st3, ct3)[order]])
                    mask = [False] + [True] * (slices + 1)
                elif flat:
                    shift = order + 1 if backwards else order
                    fn = ring_normals(np.append(sin3a, 0)[shift], np.append(cos3a, 0)[shift], st3, ct3)
                    norms = np.concatenate([[[0, 0, 0]], fn])
                    mask = [False] + [not (backwards and i == slices) for i in order]
                calls.prim(GL_TRIANGLE_FAN, verts, norms, mask)
        for j in range(start, finish):
            lo, hi = ring(sin1b[j], cos1b[j]), ring(sin1b[j + 1], cos1b[j + 1])
            t_lo, t_hi = tex_row(j), tex_row(j + 1)
            first, t_first = (hi, t_hi) if outside else (lo, t_lo)
            second, t_second = (lo, t_lo) if outside else (hi, t_hi)
            norms, mask = None, None
            if smooth:
                st3, ct3, st4, ct4 = ((sin2b[j + 1], cos2b[j + 1], sin2b[j], cos2b[j]) if outside
                                      else (sin2b[j], cos2b[j], sin2b[j + 1], cos2b[j + 1]))
                norms = _interleave(ring_normals(sin2a, cos2a, st3, ct3),
                                    ring_normals(sin2a, cos2a, st4, ct4))
            elif flat:
                fn = ring_normals(sin3a, cos3a, sin3b[j + 1], cos3b[j + 1])
                norms = _interleave(fn, fn)
                mask = [k % 2 == 1 for k in range(2 * (slices + 1))]
            calls.prim(GL_QUAD_STRIP, _interleave(first, second), norms, mask,
                       _interleave(t_first, t_second) if tex else None)
    elif style == GLU_POINT:
        n = slice(0, slices)
        verts = np.concatenate([ring(sin1b[j], cos1b[j], n) for j in range(stacks + 1)])
        texs = np.concatenate([tex_row(j, n) for j in range(stacks + 1)])
        norms = None
        if normals != GLU_NONE:
            norms = np.concatenate([ring_normals(sin2a[n], cos2a[n], sin2b[j], cos2b[j])
                                    for j in range(stacks + 1)])
        calls.prim(GL_POINTS, verts, norms, None, texs if tex else None)
    else:                                   # GLU_LINE and GLU_SILHOUETTE draw the same
        sa, ca = (sin3a, cos3a) if flat else (sin2a, cos2a)
        for j in range(1, stacks):
            norms = None if normals == GLU_NONE else ring_normals(sa, ca, sin2b[j], cos2b[j])
            calls.prim(GL_LINE_STRIP, ring(sin1b[j], cos1b[j]), norms, None,
                       tex_row(j) if tex else None)
        sb, cb = (sin3b, cos3b) if flat else (sin2b, cos2b)
        t_col = _ratio(np.arange(stacks + 1), stacks)
        for i in range(slices):
            norms = None if normals == GLU_NONE else _xyz(sin2a[i] * sb, cos2a[i] * sb, cb)
            texs = _xyz(s_tex[i], f32(1) - t_col, 0)[:, :2]
            calls.prim(GL_LINE_STRIP, _xyz(sin1a[i] * sin1b, cos1a[i] * sin1b, cos1b), norms,
                       None, texs if tex else None)
    return tuple(calls.items)
