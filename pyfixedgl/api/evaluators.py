"""Evaluators (GL 1.5 spec 5.1): glMap1/2, glMapGrid1/2, glEvalCoord1/2, glEvalPoint1/2,
glEvalMesh1/2, glGetMap.

As Mesa: ``src/mesa/main/eval.c`` (validation, control points copied to float, u-major
for 2D maps, ``du = 1/(u2 - u1)``, grid ``du = (u2 - u1)/un``), ``vbo_exec_api.c`` /
``main/draw.c`` (EvalMesh: the parameter *accumulates*, ``u += du``; GL_LINE meshes are
one GL_LINE_STRIP per row then one per column; GL_FILL one GL_TRIANGLE_STRIP per row of
quads with vertices (u, v), (u, v + dv)), ``vbo_exec_eval.c`` (which maps are active: the
4-component vertex / texture map wins over the 3-component one; attribute maps first,
then the vertex; GL_AUTO_NORMAL, when a 2D vertex map is on, replaces the normal by the
de Casteljau normal).  Evaluated attributes belong to that vertex only: Mesa saves the
current attributes before each EvalCoord and restores them after.  The arithmetic is in
``pipeline/evaluate.py``.

A glEvalMesh evaluates all its vertices in one kernel call per map; they enter the
glBegin/glEnd batch through ``api/begin_end.py``'s glColor4f/glNormal3f/glTexCoord4f/glVertex4f.
Texture-coordinate maps feed unit 0 (vbo_exec_eval.c VBO_ATTRIB_TEX0), whichever unit is
active; the other units keep their current coordinates.  Index maps are validated and
stored (and queried), and change no pixel.  GL_AUTO_NORMAL with a map order
of 1 in u or v (Mesa reads outside the control net there) gives the normal (0, 0, 0).
"""
import numpy as np

from .. import constants as C
from .._coerce import as_array
from ..pipeline import evaluate as E
from . import begin_end as _be
from ._common import ctx, gl_error, outside_begin_end
from . import query as _query
from . import multitexture as _mt

f32 = np.float32
MAX_EVAL_ORDER = 30

# target -> (components, initial control point)  (eval.c _mesa_evaluator_components, init_maps)
_MAP1 = {C.GL_MAP1_VERTEX_3: (3, (0, 0, 0)), C.GL_MAP1_VERTEX_4: (4, (0, 0, 0, 1)),
         C.GL_MAP1_INDEX: (1, (1,)), C.GL_MAP1_COLOR_4: (4, (1, 1, 1, 1)),
         C.GL_MAP1_NORMAL: (3, (0, 0, 1)), C.GL_MAP1_TEXTURE_COORD_1: (1, (0,)),
         C.GL_MAP1_TEXTURE_COORD_2: (2, (0, 0)), C.GL_MAP1_TEXTURE_COORD_3: (3, (0, 0, 0)),
         C.GL_MAP1_TEXTURE_COORD_4: (4, (0, 0, 0, 1))}
_MAP2 = {t + (C.GL_MAP2_COLOR_4 - C.GL_MAP1_COLOR_4): v for t, v in _MAP1.items()}


class Map:
    """One map: control points (order..., dim) float32 and the parameter range."""

    def __init__(self, dim, init, two_d):
        self.points = np.array(init, f32).reshape((1, 1, dim) if two_d else (1, dim))
        self.u1, self.u2, self.du = f32(0.0), f32(1.0), f32(1.0)
        self.v1, self.v2, self.dv = f32(0.0), f32(1.0), f32(1.0)


class EvalState:
    """ctx->EvalMap (the maps) and the grids of ctx->Eval (the enables live in ctx.caps)."""

    def __init__(self):
        self.maps = {t: Map(d, i, False) for t, (d, i) in _MAP1.items()}
        self.maps.update({t: Map(d, i, True) for t, (d, i) in _MAP2.items()})
        self.grid1 = (1, f32(0.0), f32(1.0))                                 # un, u1, u2
        self.grid2 = (1, f32(0.0), f32(1.0), 1, f32(0.0), f32(1.0))          # un, u1, u2, vn, v1, v2

    def grid_state(self):                 # what GL_EVAL_BIT saves (api/attrib.py)
        return self.grid1, self.grid2

    def set_grid_state(self, state):
        self.grid1, self.grid2 = state


def state(c):
    ev = getattr(c, "evaluators", None)
    if ev is None:
        ev = c.evaluators = EvalState()
    return ev


def _on(c, cap):
    return bool(c.caps.get(cap, False))


# ------------------------------------------------------------------ glMap
def _map(func, target, args, two_d, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points):
    c = ctx()
    if not outside_begin_end(c, func, args):
        return
    table = _MAP2 if two_d else _MAP1
    u1, u2 = f32(u1), f32(u2)
    v1, v2 = f32(v1), f32(v2)
    if u1 == u2 or (two_d and v1 == v2):
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    if not 1 <= uorder <= MAX_EVAL_ORDER or (two_d and not 1 <= vorder <= MAX_EVAL_ORDER):
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    if target not in table:
        return gl_error(c, C.GL_INVALID_ENUM, func, args)
    dim = table[target][0]
    if ustride < dim or (two_d and vstride < dim):
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    if _mt.units(c).active != 0:
        # eval.c map1 / map2 (GL 1.2.1 spec F.2.13): any target, with another unit active
        # (measured on libosmesa6: GL_MAP1_VERTEX_3 with unit 1 or 9 active)
        return gl_error(c, C.GL_INVALID_OPERATION, func, args)
    p = as_array(points, np.float64).astype(f32)       # GLdouble points: (GLfloat) each
    if two_d:
        idx = (np.arange(uorder)[:, None, None] * ustride + np.arange(vorder)[None, :, None] * vstride
               + np.arange(dim)[None, None, :])
    else:
        idx = np.arange(uorder)[:, None] * ustride + np.arange(dim)[None, :]
    if p.size <= idx.max():
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    m = state(c).maps[target]
    m.points = np.ascontiguousarray(p[idx])
    m.u1, m.u2, m.du = u1, u2, f32(1.0) / f32(u2 - u1)
    if two_d:
        m.v1, m.v2, m.dv = v1, v2, f32(1.0) / f32(v2 - v1)


def glMap1f(target, u1, u2, *rest):
    """PyOpenGL's form ``glMap1f(target, u1, u2, points[order][stride])``, or C's
    ``glMap1f(target, u1, u2, stride, order, points)``."""
    if len(rest) == 1:
        a = np.asarray(rest[0], np.float64)
        stride, order, points = a.shape[1], a.shape[0], a
    else:
        stride, order, points = rest
    _map(glMap1f, target, (target, u1, u2, stride, order), False, u1, u2, int(stride), int(order),
         0.0, 1.0, 0, 1, points)


def glMap2f(target, u1, u2, *rest):
    """PyOpenGL's form ``glMap2f(target, u1, u2, v1, v2, points[uorder][vorder][vstride])``
    (ustride = vstride * vorder), or C's ``glMap2f(target, u1, u2, ustride, uorder, v1, v2,
    vstride, vorder, points)``."""
    if len(rest) == 3:
        v1, v2, points = rest
        a = np.asarray(points, np.float64)
        uorder, vorder, vstride = a.shape
        ustride, points = vstride * vorder, a
    else:
        ustride, uorder, v1, v2, vstride, vorder, points = rest
    _map(glMap2f, target, (target, u1, u2, v1, v2), True, u1, u2, int(ustride), int(uorder),
         v1, v2, int(vstride), int(vorder), points)


glMap1d = glMap1f
glMap2d = glMap2f


def glMapGrid1f(un, u1, u2):
    c = ctx()
    if not outside_begin_end(c, glMapGrid1f, (un, u1, u2)):
        return
    if un < 1:
        return gl_error(c, C.GL_INVALID_VALUE, glMapGrid1f, (un, u1, u2))
    state(c).grid1 = (int(un), f32(u1), f32(u2))


def glMapGrid2f(un, u1, u2, vn, v1, v2):
    c = ctx()
    args = (un, u1, u2, vn, v1, v2)
    if not outside_begin_end(c, glMapGrid2f, args):
        return
    if un < 1 or vn < 1:
        return gl_error(c, C.GL_INVALID_VALUE, glMapGrid2f, args)
    state(c).grid2 = (int(un), f32(u1), f32(u2), int(vn), f32(v1), f32(v2))


glMapGrid1d = glMapGrid1f
glMapGrid2d = glMapGrid2f


# ------------------------------------------------------------------ evaluation
def _active(c, two_d):
    """vbo_exec_eval_update: (vertex map, normal map, colour map, texture map) or None
    each (the texture map of the most components that is enabled: it feeds unit 0's
    coordinates, VBO_ATTRIB_TEX0, whichever unit is active)."""
    base = C.GL_MAP2_COLOR_4 - C.GL_MAP1_COLOR_4 if two_d else 0
    maps = state(c).maps

    def pick(*targets):
        for t in targets:
            if _on(c, t + base):
                return maps[t + base]
        return None
    return (pick(C.GL_MAP1_VERTEX_4, C.GL_MAP1_VERTEX_3), pick(C.GL_MAP1_NORMAL),
            pick(C.GL_MAP1_COLOR_4), pick(C.GL_MAP1_TEXTURE_COORD_4, C.GL_MAP1_TEXTURE_COORD_3,
                                          C.GL_MAP1_TEXTURE_COORD_2, C.GL_MAP1_TEXTURE_COORD_1))


def _filled(n, dim_init):
    out = np.empty((n, 4), f32)
    out[:] = dim_init
    return out


def _evaluate(c, us, vs=None):
    """Evaluate every active map at the parameters; append the vertices to the batch."""
    two_d = vs is not None
    vmap, nmap, cmap, tmap = _active(c, two_d)
    b = c.batch
    n = len(us)
    if b is None or n == 0:
        return           # EvalCoord outside Begin/End: the glVertex it makes is ignored
    us = np.asarray(us, f32)
    vs = None if vs is None else np.asarray(vs, f32)

    def run(m, out, normals=None):
        if two_d:
            E.eval_surf(m.points, m.u1, m.du, m.v1, m.dv, us, vs, normals is not None, out,
                        normals if normals is not None else out)
        else:
            E.eval_curve(m.points, m.u1, m.du, us, out)
        return out

    col = nrm = None
    if cmap is not None:
        col = run(cmap, _filled(n, (0, 0, 0, 1)))
        b.color_varies = True
    if nmap is not None:
        nrm = run(nmap, _filled(n, (0, 0, 0, 1)))[:, :3]
    tex = None
    if tmap is not None:      # (the components past the map's: 0, 0, 1 as vbo_exec_eval.c's data)
        tex = run(tmap, _filled(n, (0, 0, 0, 1)))
    if vmap is None:
        return           # no vertex map: EvalCoord makes no vertex
    pos = _filled(n, (0, 0, 0, 1))
    if two_d and _on(c, C.GL_AUTO_NORMAL):
        normals = np.zeros((n, 3), f32)
        if min(vmap.points.shape[:2]) >= 2:
            run(vmap, pos, normals)
        else:
            run(vmap, pos)
        nrm = normals
    else:
        run(vmap, pos)
    # through begin_end's own entry points; the current colour and normal are put back
    # afterwards (vbo_exec_EvalCoord saves and restores the current vertex)
    saved_color, saved_normal, saved_tex = c.current_color, c.current_normal, c.current_texcoord
    pos = pos.tolist()
    nrm = None if nrm is None else nrm.tolist()
    col = None if col is None else col.tolist()
    tex = None if tex is None else tex.tolist()
    for k in range(n):
        if col is not None:
            _be.glColor4f(*col[k])
        if nrm is not None:
            _be.glNormal3f(*nrm[k])
        if tex is not None:
            _be.glTexCoord4f(*tex[k])
        _be.glVertex4f(*pos[k])
    if col is not None:
        _be.glColor4f(*saved_color)
    if tex is not None:
        _be.glTexCoord4f(*saved_tex)
    c.current_normal = saved_normal


def glEvalCoord1f(u):
    _evaluate(ctx(), [u])


def glEvalCoord2f(u, v):
    _evaluate(ctx(), [u], [v])


def glEvalCoord1fv(u):
    glEvalCoord1f(as_array(u, np.float64)[0])


def glEvalCoord2fv(uv):
    a = as_array(uv, np.float64)
    glEvalCoord2f(a[0], a[1])


glEvalCoord1d = glEvalCoord1f
glEvalCoord2d = glEvalCoord2f
glEvalCoord1dv = glEvalCoord1fv
glEvalCoord2dv = glEvalCoord2fv


def glEvalCoord1(*args):
    glEvalCoord1f(as_array(args if len(args) > 1 else args[0], np.float64)[0])


def glEvalCoord2(*args):
    a = as_array(args if len(args) > 1 else args[0], np.float64)
    glEvalCoord2f(a[0], a[1])


def _grid_step(lo, hi, n):
    return f32(f32(hi - lo) / f32(n))


def glEvalPoint1(i):
    c = ctx()
    un, u1, u2 = state(c).grid1
    _evaluate(c, [f32(f32(i) * _grid_step(u1, u2, un)) + u1])


def glEvalPoint2(i, j):
    c = ctx()
    un, u1, u2, vn, v1, v2 = state(c).grid2
    _evaluate(c, [f32(f32(i) * _grid_step(u1, u2, un)) + u1],
              [f32(f32(j) * _grid_step(v1, v2, vn)) + v1])


def _accumulate(start, step, count):
    """for (x = start, i = 0; i < count; i++, x += step): the float32 sequence."""
    out = np.empty(max(count, 0), f32)
    x = start
    for i in range(count):
        out[i] = x
        x = f32(x + step)
    return out


def glEvalMesh1(mode, i1, i2):
    c = ctx()
    args = (mode, i1, i2)
    prim = {C.GL_POINT: C.GL_POINTS, C.GL_LINE: C.GL_LINE_STRIP}.get(mode)
    if prim is None:
        return gl_error(c, C.GL_INVALID_ENUM, glEvalMesh1, args)
    if not (_on(c, C.GL_MAP1_VERTEX_4) or _on(c, C.GL_MAP1_VERTEX_3)):
        return
    un, u1, u2 = state(c).grid1
    du = _grid_step(u1, u2, un)
    us = _accumulate(f32(u1 + f32(f32(i1) * du)), du, int(i2) - int(i1) + 1)
    _be.glBegin(prim)
    _evaluate(c, us)
    _be.glEnd()


def glEvalMesh2(mode, i1, i2, j1, j2):
    c = ctx()
    args = (mode, i1, i2, j1, j2)
    if mode not in (C.GL_POINT, C.GL_LINE, C.GL_FILL):
        return gl_error(c, C.GL_INVALID_ENUM, glEvalMesh2, args)
    if not (_on(c, C.GL_MAP2_VERTEX_4) or _on(c, C.GL_MAP2_VERTEX_3)):
        return
    un, gu1, gu2, vn, gv1, gv2 = state(c).grid2
    du, dv = _grid_step(gu1, gu2, un), _grid_step(gv1, gv2, vn)
    us = _accumulate(f32(gu1 + f32(f32(i1) * du)), du, int(i2) - int(i1) + 1)
    vs = _accumulate(f32(gv1 + f32(f32(j1) * dv)), dv, int(j2) - int(j1) + 1)
    if mode == C.GL_POINT:
        _be.glBegin(C.GL_POINTS)
        _evaluate(c, np.tile(us, len(vs)), np.repeat(vs, len(us)))
        _be.glEnd()
    elif mode == C.GL_LINE:
        for v in vs:
            _be.glBegin(C.GL_LINE_STRIP)
            _evaluate(c, us, np.full(len(us), v, f32))
            _be.glEnd()
        for u in us:
            _be.glBegin(C.GL_LINE_STRIP)
            _evaluate(c, np.full(len(vs), u, f32), vs)
            _be.glEnd()
    else:
        for v in vs[:-1]:
            _be.glBegin(C.GL_TRIANGLE_STRIP)
            _evaluate(c, np.repeat(us, 2), np.tile(np.array([v, f32(v + dv)], f32), len(us)))
            _be.glEnd()


# ------------------------------------------------------------------ queries
def glGetMapfv(target, query):
    c = ctx()
    if not outside_begin_end(c, glGetMapfv, (target, query)):
        return None
    if target not in _MAP1 and target not in _MAP2:
        return gl_error(c, C.GL_INVALID_ENUM, glGetMapfv, (target, query))
    m = state(c).maps[target]
    two_d = target in _MAP2
    if query == C.GL_COEFF:
        return m.points.reshape(-1).astype(np.float64)
    if query == C.GL_ORDER:
        return np.array(m.points.shape[:2] if two_d else m.points.shape[:1], np.float64)
    if query == C.GL_DOMAIN:
        return np.array([m.u1, m.u2, m.v1, m.v2] if two_d else [m.u1, m.u2], np.float64)
    return gl_error(c, C.GL_INVALID_ENUM, glGetMapfv, (target, query))


def glGetMapdv(target, query):
    return glGetMapfv(target, query)


def glGetMapiv(target, query):
    v = glGetMapfv(target, query)
    return None if v is None else np.round(v).astype(np.int32)


_query._GETTERS.update({
    C.GL_MAP1_GRID_DOMAIN: lambda c: list(state(c).grid1[1:]),
    C.GL_MAP1_GRID_SEGMENTS: lambda c: [state(c).grid1[0]],
    C.GL_MAP2_GRID_DOMAIN: lambda c: [state(c).grid2[i] for i in (1, 2, 4, 5)],
    C.GL_MAP2_GRID_SEGMENTS: lambda c: [state(c).grid2[0], state(c).grid2[3]],
    C.GL_MAX_EVAL_ORDER: lambda c: [MAX_EVAL_ORDER],
})
