"""GLU_NURBS_TESSELLATOR mode against real libGLU 9.0: the stream of GLU_NURBS_* callbacks.

One subprocess (PYOPENGL_PLATFORM=osmesa, an OSMesa context so that libGLU's autoload
reads real matrices) runs every case through PyOpenGL's OpenGL.GLU with Python callbacks
that record what they are given (the primitive type, the 3 / 4 floats of vertices,
normals and colours, the raw texture-coordinate pointer read for 2 floats, the user data
of the _DATA forms), plus what GL state the calls leave behind.  pyfixedgl.GLU.nurbs then
runs the same case on pyfixedgl.GL and must produce the identical stream: same calls,
same order, bit-identical float32 values.

Run as a script (``python test_glu_nurbs_tess.py OUT.json``) it is the subprocess.
"""
import json
import math
import os
import sys
from pathlib import Path

import numpy as np
import pytest

from test_glu_nurbs import (CIRCLE_K, CURVE, CURVE_K, HILL, HILL_VIEW, K8, NET, NET_SK, NET_TK,
                            TORUS, TORUS_VIEW, CURVE_VIEW, GLU_SAMPLING_TOLERANCE,
                            GLU_DISPLAY_MODE, GLU_SAMPLING_METHOD, GLU_U_STEP, GLU_V_STEP,
                            GLU_OUTLINE_PATCH, GLU_OUTLINE_POLYGON, GLU_DOMAIN_DISTANCE,
                            GLU_PARAMETRIC_ERROR, GLU_CULLING, EDGE_LOOP, RECT_LOOP,
                            SIDES_LOOP, NET_LOOP, run_reference, trim, RECT_NURBS_LOOP,
                            K_SQUARE, view, TRIMC_HOLE, CIRCLE_HOLE, TRIANGLE_HOLE)

GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR = 100160, 100161
BEGIN, VERTEX, NORMAL, COLOR, TEXCOORD, END = 100164, 100165, 100166, 100167, 100168, 100169
DATA = 6
GLU_NURBS_ERROR = 100103
GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4, GL_MAP2_NORMAL = 0x0DB7, 0x0DB8, 0x0DB2
GL_MAP2_COLOR_4, GL_MAP2_TEXTURE_COORD_2 = 0x0DB0, 0x0DB4
GL_QUAD_STRIP = 0x0008
GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP1_COLOR_4, GL_MAP1_NORMAL = 0x0D97, 0x0D98, 0x0D90, 0x0D92
_QUERIED = ('GL_MAP1_VERTEX_3', 'GL_MAP1_VERTEX_4', 'GL_MAP1_COLOR_4', 'GL_MAP1_NORMAL',
            'GL_MAP2_VERTEX_3', 'GL_MAP2_VERTEX_4', 'GL_MAP2_NORMAL')

# a colour map and a normal map over the hill's domain, for the map slots of the evaluator
HILL_COLOR = [[[u / 3.0, v / 3.0, 1.0 - u / 3.0, 0.5 + v / 6.0] for v in range(4)] for u in range(4)]
HILL_NORMAL = [[[0.1 * u, 0.2 * v - 0.3, 1.0] for v in range(4)] for u in range(4)]
HILL_TEX = [[[u / 3.0, v / 3.0] for v in range(4)] for u in range(4)]
_W = math.sqrt(0.5)
CIRCLE4 = [[x, y, 0.0, w] for (x, y, w) in [(1, 0, 1), (_W, _W, _W), (0, 1, 1), (-_W, _W, _W),
                                           (-1, 0, 1), (-_W, -_W, _W), (0, -1, 1), (_W, -_W, _W),
                                           (1, 0, 1)]]
CURVE_COLOR = [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [1, 1, 0, 1], [0, 1, 1, 0.5]]
CURVE_NORMAL = [[0, 0, 1], [0, 1, 1], [1, 1, 1], [1, 0, 1], [0.5, 0.5, 0]]

# degenerate patches: one edge collapsed to a point, so a partial vanishes there
# (libGLU's AVOID_ZERO_NORMAL takes it a little way inside); rational ones too
POLE_U = [[[0.0, -3.0, 0.0] if u == 0 else p for v, p in enumerate(row)] for u, row in enumerate(HILL)]
POLE_V = [[[0.0, 0.0, 3.0] if v == 0 else p for v, p in enumerate(row)] for u, row in enumerate(HILL)]
_WTS = [[1.0, 0.7, 0.7, 1.0], [0.8, 0.5, 0.6, 0.9], [1.0, 0.6, 0.5, 0.8], [1.0, 0.9, 0.7, 1.0]]
POLE_U4 = [[[c * _WTS[u][v] for c in p] + [_WTS[u][v]] for v, p in enumerate(row)]
           for u, row in enumerate(POLE_U)]
POLE_V4 = [[[c * _WTS[u][v] for c in p] + [_WTS[u][v]] for v, p in enumerate(row)]
           for u, row in enumerate(POLE_V)]
ALL = (BEGIN, VERTEX, NORMAL, COLOR, TEXCOORD, END)
ALL_DATA = tuple(w + DATA for w in ALL)


def _surf(view, maps, props=(), cbs=ALL, data=None, trims=()):
    return dict(view, kind='surface', maps=maps, props=list(props), cbs=list(cbs), data=data,
                trims=list(trims))


def _curve(maps, props=(), cbs=ALL, data=None, **view):
    return dict(CURVE_VIEW, kind='curve', maps=maps, props=list(props), cbs=list(cbs),
                data=data, **view)


HILLMAP = (K8, K8, HILL, GL_MAP2_VERTEX_3)
TORUSMAP = (CIRCLE_K, CIRCLE_K, TORUS, GL_MAP2_VERTEX_4)
NETMAP = (NET_SK, NET_TK, NET, GL_MAP2_VERTEX_3)
CURVEMAP = (CURVE_K, CURVE, GL_MAP1_VERTEX_3)
TOL25 = [(GLU_SAMPLING_TOLERANCE, 25.0)]
CASES = {
    # normals from the partials (a normal callback and no normal map)
    'hill-default': _surf(HILL_VIEW, [HILLMAP]),
    'hill-tol25': _surf(HILL_VIEW, [HILLMAP], TOL25),
    'hill-tol200': _surf(HILL_VIEW, [HILLMAP], [(GLU_SAMPLING_TOLERANCE, 200.0)]),
    'hill-no-normal-callback': _surf(HILL_VIEW, [HILLMAP], TOL25, (BEGIN, VERTEX, END)),
    'hill-domain-7x13': _surf(HILL_VIEW, [HILLMAP], [(GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE),
                                                     (GLU_U_STEP, 7), (GLU_V_STEP, 13)]),
    'hill-domain-13x7': _surf(HILL_VIEW, [HILLMAP], [(GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE),
                                                     (GLU_U_STEP, 13), (GLU_V_STEP, 7)]),
    'hill-parametric': _surf(HILL_VIEW, [HILLMAP], [(GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR)]),
    'hill-outline-patch': _surf(HILL_VIEW, [HILLMAP], TOL25 + [(GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH)]),
    'hill-outline-polygon': _surf(HILL_VIEW, [HILLMAP], TOL25 + [(GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON)]),
    # the other map slots: normal map (so no computed normal), colour, texture coordinates
    'hill-maps-data': _surf(HILL_VIEW, [(K8, K8, HILL_TEX, GL_MAP2_TEXTURE_COORD_2), HILLMAP,
                                        (K8, K8, HILL_COLOR, GL_MAP2_COLOR_4),
                                        (K8, K8, HILL_NORMAL, GL_MAP2_NORMAL)], TOL25,
                            ALL_DATA, data='user'),
    'hill-maps-mixed': _surf(HILL_VIEW, [(K8, K8, HILL_COLOR, GL_MAP2_COLOR_4), HILLMAP], TOL25,
                             (BEGIN + DATA, VERTEX, NORMAL + DATA, COLOR, END + DATA), data=7),
    # several patches (knot insertion): the patches come out last first
    'bspline-tol25': _surf(HILL_VIEW, [NETMAP], TOL25),
    'bspline-domain': _surf(HILL_VIEW, [NETMAP], [(GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE),
                                                  (GLU_U_STEP, 3), (GLU_V_STEP, 4)]),
    # rational: partials of (x/w, y/w, z/w), vertices divided by w
    'torus-tol25': _surf(TORUS_VIEW, [TORUSMAP], TOL25),
    'torus-default-vertices': _surf(TORUS_VIEW, [TORUSMAP], [], (BEGIN, VERTEX, END)),
    'pole-u': _surf(HILL_VIEW, [(K8, K8, POLE_U, GL_MAP2_VERTEX_3)], TOL25),
    'pole-v': _surf(HILL_VIEW, [(K8, K8, POLE_V, GL_MAP2_VERTEX_3)], TOL25),
    'pole-u-rational': _surf(HILL_VIEW, [(K8, K8, POLE_U4, GL_MAP2_VERTEX_4)], TOL25),
    'pole-v-rational': _surf(HILL_VIEW, [(K8, K8, POLE_V4, GL_MAP2_VERTEX_4)], TOL25),
    # sampling subdivision: degenerate triangles over split edges, in libGLU's Bin order
    'hill-tol2': _surf(HILL_VIEW, [HILLMAP], [(GLU_SAMPLING_TOLERANCE, 2.0)]),
    'torus-tol5': _surf(TORUS_VIEW, [TORUSMAP], [(GLU_SAMPLING_TOLERANCE, 5.0)]),
    'bspline-tol3': _surf(HILL_VIEW, [NETMAP], [(GLU_SAMPLING_TOLERANCE, 3.0)]),
    # GLU_CULLING with subdivision: the culling points are subdivided with the patch
    'hill-culling-tol1.5': _surf(HILL_VIEW, [HILLMAP], [(GLU_SAMPLING_TOLERANCE, 1.5),
                                                        (GLU_CULLING, 1.0)], (BEGIN, VERTEX, END)),
    'hill-culling-shifted-tol2': _surf(dict(HILL_VIEW, shift=1.6), [HILLMAP],
                                       [(GLU_SAMPLING_TOLERANCE, 2.0), (GLU_CULLING, 1.0)],
                                       (BEGIN, VERTEX, END)),
    # rectangle trims, also cut by breakpoints and by subdivision
    'hill-trim-edge': _surf(HILL_VIEW, [HILLMAP], TOL25, trims=[EDGE_LOOP]),
    'hill-trim-rect': _surf(HILL_VIEW, [HILLMAP], [], trims=[RECT_LOOP]),
    'hill-trim-rect-tol3': _surf(HILL_VIEW, [HILLMAP], [(GLU_SAMPLING_TOLERANCE, 3.0)],
                                 trims=[RECT_LOOP]),
    'hill-trim-sides': _surf(HILL_VIEW, [HILLMAP], [(GLU_SAMPLING_TOLERANCE, 6.0)],
                             trims=[SIDES_LOOP]),
    'hill-trim-outline-patch': _surf(HILL_VIEW, [HILLMAP], [(GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH)],
                                     trims=[RECT_LOOP]),
    'hill-trim-nurbs-rect-tol5': _surf(HILL_VIEW, [HILLMAP], [(GLU_SAMPLING_TOLERANCE, 5.0)],
                                       trims=[RECT_NURBS_LOOP]),
    # a patch 3 wide (edges count as at most 1), a coarse tolerance (the .4 of the range
    # then bounds the step)
    'wide-trim-nurbs-tol200': _surf(HILL_VIEW, [([0, 0, 0, 0, 3, 3, 3, 3],) * 2 + HILLMAP[2:]],
                                    [(GLU_SAMPLING_TOLERANCE, 200.0)],
                                    trims=[[(K_SQUARE, [[3 * x, 3 * y] for x, y in RECT_NURBS_LOOP[0][1]])]]),
    'wide-trim-nurbs-tol8': _surf(HILL_VIEW, [([0, 0, 0, 0, 3, 3, 3, 3],) * 2 + HILLMAP[2:]],
                                  [(GLU_SAMPLING_TOLERANCE, 8.0)],
                                  trims=[[(K_SQUARE, [[3 * x, 3 * y] for x, y in RECT_NURBS_LOOP[0][1]])]]),
    # the same rectangle as a rational (GLU_MAP1_TRIM_3) order-2 curve, weights 2
    'hill-trim-rational-rect-tol8': _surf(HILL_VIEW, [HILLMAP], [(GLU_SAMPLING_TOLERANCE, 8.0)],
                                          trims=[[(K_SQUARE, [[2 * x, 2 * y, 2] for x, y in
                                                              RECT_NURBS_LOOP[0][1]])]]),
    'bspline-trim-nurbs': _surf(HILL_VIEW, [NETMAP], TOL25,
                                trims=[[(K_SQUARE, NET_LOOP[0][:4] + [NET_LOOP[0][0]])]]),
    'bspline-trim-rect-tol4': _surf(HILL_VIEW, [NETMAP], [(GLU_SAMPLING_TOLERANCE, 4.0)],
                                    trims=[NET_LOOP]),
    'curve-default': _curve([CURVEMAP]),
    'curve-tol5': _curve([CURVEMAP], [(GLU_SAMPLING_TOLERANCE, 5.0)]),
    'curve-subdivided': _curve([CURVEMAP], [(GLU_SAMPLING_TOLERANCE, 0.5)]),
    'curve-maps-data': _curve([(CURVE_K, CURVE_COLOR, GL_MAP1_COLOR_4), CURVEMAP,
                               (CURVE_K, CURVE_NORMAL, GL_MAP1_NORMAL)], [], ALL_DATA,
                              data=[1, 2]),
    # a rational curve: libGLU hands the vertex callback x, y, z undivided by w
    'curve-rational-circle': _curve([(CIRCLE_K, CIRCLE4, GL_MAP1_VERTEX_4)],
                                    [(GLU_SAMPLING_TOLERANCE, 10.0)]),
}

# holes: libGLU's regions, grids and nurbtess triangulation are reproduced (not a t split,
# nor sampling subdivision: those are drawn untrimmed); the trim curves are tessellated as
# libGLU does
# (the boundary points below), and loops that are all holes draw nothing, as in libGLU
SMALL_TRIANGLE = [[[0.1, 0.1], [0.15, 0.3], [0.3, 0.1], [0.1, 0.1]]]
INNER_LOOP = [[[0.05, 0.05], [0.95, 0.05]],
              [[0.95, 0.05], [0.95, 0.95], [0.05, 0.95], [0.05, 0.05]]]
CIRCLE4_XYW = [(x, y, w) for x, y, _, w in CIRCLE4]
HOLE_CASES = {
    'trimc-hole-tol25': _surf(HILL_VIEW, [HILLMAP], TOL25, (BEGIN, VERTEX, END),
                              trims=[EDGE_LOOP, TRIMC_HOLE]),
    'trimc-hole-default': _surf(HILL_VIEW, [HILLMAP], [], (BEGIN, VERTEX, END),
                                trims=[EDGE_LOOP, TRIMC_HOLE]),
    'trimc-hole-tol5': _surf(HILL_VIEW, [HILLMAP], [(GLU_SAMPLING_TOLERANCE, 5.0)],
                             (BEGIN, VERTEX, END), trims=[EDGE_LOOP, TRIMC_HOLE]),
    'circle-hole-tol25': _surf(HILL_VIEW, [HILLMAP], TOL25, (BEGIN, VERTEX, END),
                               trims=[EDGE_LOOP, CIRCLE_HOLE]),
    'circle-hole-tol5': _surf(HILL_VIEW, [HILLMAP], [(GLU_SAMPLING_TOLERANCE, 5.0)],
                              (BEGIN, VERTEX, END), trims=[EDGE_LOOP, CIRCLE_HOLE]),
    'triangle-hole': _surf(HILL_VIEW, [HILLMAP], TOL25, (BEGIN, VERTEX, END),
                           trims=[EDGE_LOOP, TRIANGLE_HOLE]),
    # a pwl hole whose leftmost point is its lowest: the cut there touches it, and
    # libGLU breaks the cut's pwl arcs (both sides') at that point
    'quad-hole': _surf(HILL_VIEW, [HILLMAP], TOL25, (BEGIN, VERTEX, END),
                       trims=[EDGE_LOOP, [[[0.238, 0.35], [0.258, 0.392], [0.505, 0.398],
                                           [0.506, 0.391], [0.238, 0.35]]]]),
    # a pwl hole cut three times (its arcs split by Mesa's arc_split: the crossing
    # pieces go through the intersections, ahead of the bottom side in the next split)
    'pwl-hole-3-cuts': _surf(HILL_VIEW, [HILLMAP], TOL25, (BEGIN, VERTEX, END),
                             trims=[EDGE_LOOP, [[[0.745, 0.539], [0.675, 0.5], [0.596, 0.484],
                                                 [0.549, 0.602], [0.617, 0.718], [0.665, 0.705],
                                                 [0.689, 0.744], [0.771, 0.67], [0.745, 0.539]]]]),
    # two pwl holes: a piece between cuts holds two loops, sliced in Bin order
    'two-pwl-holes': _surf(HILL_VIEW, [HILLMAP], [(GLU_SAMPLING_TOLERANCE, 50.0)],
                           (BEGIN, VERTEX, END),
                           trims=[EDGE_LOOP, [[[0.45, 0.467], [0.239, 0.329], [0.23, 0.4],
                                               [0.102, 0.476], [0.195, 0.528], [0.159, 0.535],
                                               [0.219, 0.62], [0.308, 0.605], [0.309, 0.619],
                                               [0.45, 0.467]]],
                                  [[[0.735, 0.541], [0.566, 0.624], [0.758, 0.729], [0.78, 0.726],
                                    [0.809, 0.699], [0.834, 0.676], [0.735, 0.541]]]]),
    # a pwl hole whose thin regions get grids of two lines (sampleMonoPoly's cases for them)
    'thin-regions-hole': _surf(HILL_VIEW, [HILLMAP], [(GLU_SAMPLING_TOLERANCE, 40.0)],
                               (BEGIN, VERTEX, END),
                               trims=[EDGE_LOOP, [[[0.354, 0.288], [0.312, 0.259], [0.226, 0.317],
                                                   [0.279, 0.379], [0.277, 0.378], [0.326, 0.405],
                                                   [0.374, 0.369], [0.378, 0.344], [0.419, 0.334],
                                                   [0.354, 0.288]]]]),
    # a pwl hole where monoTriangulationRecGenOpt meets two u cusps (monoPolyPart)
    'cusps-hole': _surf(HILL_VIEW, [HILLMAP], [(GLU_SAMPLING_TOLERANCE, 50.0)],
                        (BEGIN, VERTEX, END),
                        trims=[EDGE_LOOP, [[[0.767, 0.519], [0.777, 0.487], [0.742, 0.472],
                                            [0.653, 0.444], [0.569, 0.578], [0.603, 0.608],
                                            [0.551, 0.676], [0.747, 0.627], [0.767, 0.519]]]]),
    # a square hole: its sides parallel to t lie on the cuts (partition's unknown arcs)
    'square-hole': _surf(HILL_VIEW, [HILLMAP], TOL25, (BEGIN, VERTEX, END),
                         trims=[EDGE_LOOP, [[[0.3, 0.3], [0.3, 0.6], [0.6, 0.6], [0.6, 0.3],
                                             [0.3, 0.3]]]]),
    # GLU_OUTLINE_PATCH draws the loops (Subdivider::outline), holes too: reproduced
    'trimc-hole-outline': _surf(HILL_VIEW, [HILLMAP],
                                TOL25 + [(GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH)],
                                trims=[EDGE_LOOP, TRIMC_HOLE]),
    'circle-hole-outline': _surf(HILL_VIEW, [HILLMAP], [(GLU_SAMPLING_TOLERANCE, 10.0),
                                                        (GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH)],
                                 trims=[EDGE_LOOP, CIRCLE_HOLE]),
    'two-holes-outline': _surf(HILL_VIEW, [HILLMAP], [(GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH)],
                               trims=[SMALL_TRIANGLE, INNER_LOOP, TRIMC_HOLE]),
    'hole-first-outline': _surf(HILL_VIEW, [HILLMAP], [(GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH)],
                                trims=[TRIMC_HOLE, EDGE_LOOP]),
    'holes-in-edge-outline': _surf(HILL_VIEW, [HILLMAP], [(GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH)],
                                   trims=[EDGE_LOOP, SMALL_TRIANGLE, CIRCLE_HOLE]),
    'triangle-outer-outline': _surf(HILL_VIEW, [HILLMAP], [(GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH)],
                                    trims=[[[[0.05, 0.05], [0.95, 0.05], [0.5, 0.95],
                                             [0.05, 0.05]]], SMALL_TRIANGLE]),
    'lone-hole-outline': _surf(HILL_VIEW, [HILLMAP], [(GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH)],
                               trims=[CIRCLE_HOLE]),
    # only holes
    'lone-trimc-hole': _surf(HILL_VIEW, [HILLMAP], TOL25, trims=[TRIMC_HOLE]),
    'lone-circle': _surf(HILL_VIEW, [HILLMAP], TOL25, trims=[CIRCLE_HOLE]),
    'lone-circles-bspline': _surf(HILL_VIEW, [NETMAP], TOL25,
                                  trims=[[(CIRCLE_K, [[cx * w + 0.2 * x, cy * w - 0.2 * y, w]
                                                      for x, y, w in CIRCLE4_XYW])]
                                         for cx, cy in ((3.5, 2.5), (4.5, 0.5))]),
    'lone-triangle-and-circle': _surf(HILL_VIEW, [HILLMAP], [], trims=[TRIANGLE_HOLE, CIRCLE_HOLE]),
}
HOLE = 'hole:'


def _floats(a, n):
    return [float(np.float32(a[i])) for i in range(n)]


def run_case(GL, GLU, case, ours):
    """Set up HILL_VIEW-like matrices, run the case, return the recorded stream."""
    GL.glViewport(0, 0, *case['size'])
    view(GL, GLU, case)
    log = []
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(nurb, GLU_NURBS_MODE, float(GLU_NURBS_TESSELLATOR))
    for prop, value in case['props']:
        GLU.gluNurbsProperty(nurb, prop, float(value))

    def rec(name, conv):
        def cb(*args):
            log.append([name] + conv(*args))
        return cb

    vec3 = lambda v, *d: _floats(v, 3) + [repr(x) for x in d]
    vec4 = lambda v, *d: _floats(v, 4) + [repr(x) for x in d]
    tex = lambda p, *d: _floats(p, 2) + [repr(x) for x in d]
    plain = lambda *d: [repr(x) for x in d]
    conv = {BEGIN: lambda m, *d: [int(m)] + [repr(x) for x in d], VERTEX: vec3, NORMAL: vec3,
            COLOR: vec4, TEXCOORD: tex, END: plain}
    # keep the callables alive (PyOpenGL keeps the ctypes wrappers on the nurb)
    for which in case['cbs']:
        base = which - DATA if which >= BEGIN + DATA else which
        GLU.gluNurbsCallback(nurb, which, rec(str(which), conv[base]))
    GLU.gluNurbsCallback(nurb, GLU_NURBS_ERROR, rec('error', lambda e: [int(e)]))
    if case['data'] is not None:
        GLU.gluNurbsCallbackData(nurb, case['data'])
    end = (lambda f: f(nurb, GL)) if ours else (lambda f: f(nurb))
    if case['kind'] == 'surface':
        GLU.gluBeginSurface(nurb)
        for sk, tk, ctl, type_ in case['maps']:
            GLU.gluNurbsSurface(nurb, sk, tk, np.array(ctl, np.float32), type_)
        trim(GLU, nurb, case['trims'])
        end(GLU.gluEndSurface)
    else:
        GLU.gluBeginCurve(nurb)
        for k, ctl, type_ in case['maps']:
            GLU.gluNurbsCurve(nurb, k, np.array(ctl, np.float32), type_)
        end(GLU.gluEndCurve)
    # errors go to the GLU_NURBS_ERROR callback, in either mode
    end(GLU.gluEndCurve)
    GLU.gluDeleteNurbsRenderer(nurb)
    state = {name: bool(GL.glIsEnabled(getattr(GL, name))) for name in _QUERIED}
    state['glGetError'] = int(GL.glGetError())
    return {'log': log, 'state': state}


# renderer mode, trims of holes only: what GL state libGLU leaves (it stops before endsurf)
RENDER_HOLES = {
    'fill-in-patch': ('lone-circle', []),
    'outline-polygon-in-patch': ('lone-triangle-and-circle',
                                 [(GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON)]),
    'bspline-across-breakpoints': ('lone-circles-bspline', []),
    'bspline-in-patches': ('lone-circles-bspline', []),
}
RENDER = 'render:'


def render_state(GL, GLU, name, ours):
    """Draw RENDER_HOLES[name] in GLU_NURBS_RENDERER mode after glPolygonMode(GL_FRONT,
    GL_POINT); return the attribute stack growth, the polygon modes, GL_MAP2_VERTEX_3."""
    base, props = RENDER_HOLES[name]
    case = HOLE_CASES[base]
    trims = case['trims']
    if name == 'bspline-across-breakpoints':     # circles over s = 4 and t = 1
        trims = [[(CIRCLE_K, [[cx * w + 0.3 * x, cy * w - 0.3 * y, w] for x, y, w in CIRCLE4_XYW])]
                 for cx, cy in ((4.0, 1.0),)]
    GL.glViewport(0, 0, *case['size'])
    view(GL, GLU, case)
    GL.glPolygonMode(GL.GL_FRONT, GL.GL_POINT)
    depth = int(GL.glGetIntegerv(GL.GL_ATTRIB_STACK_DEPTH))
    nurb = GLU.gluNewNurbsRenderer()
    for prop, value in list(case['props']) + props:
        GLU.gluNurbsProperty(nurb, prop, float(value))
    GLU.gluBeginSurface(nurb)
    for sk, tk, ctl, type_ in case['maps']:
        GLU.gluNurbsSurface(nurb, sk, tk, np.array(ctl, np.float32), type_)
    trim(GLU, nurb, trims)
    GLU.gluEndSurface(nurb, GL) if ours else GLU.gluEndSurface(nurb)
    state = {'pushed': int(GL.glGetIntegerv(GL.GL_ATTRIB_STACK_DEPTH)) - depth,
             'modes': [int(m) for m in np.asarray(GL.glGetIntegerv(GL.GL_POLYGON_MODE)).ravel()],
             'map2': bool(GL.glIsEnabled(GL.GL_MAP2_VERTEX_3)), 'error': int(GL.glGetError())}
    for _ in range(state['pushed']):     # (Mesa 22.3's OSMesaDestroyContext can crash on a
        GL.glPopAttrib()                 # context left with a pushed GL_EVAL_BIT)
    return state


def _worker(out_path):
    assert os.environ.get('PYOPENGL_PLATFORM') == 'osmesa'
    from OpenGL import GL, GLU, arrays, osmesa
    results = {}
    for name, case in list(CASES.items()) + [(HOLE + n, c) for n, c in HOLE_CASES.items()]:
        w, h = case['size']
        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
        buf = arrays.GLubyteArray.zeros((h, w, 4))
        assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, w, h)
        results[name] = run_case(GL, GLU, case, False)
        osmesa.OSMesaDestroyContext(ctx)
    for name in RENDER_HOLES:
        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
        buf = arrays.GLubyteArray.zeros((200, 200, 4))
        assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, 200, 200)
        results[RENDER + name] = render_state(GL, GLU, name, False)
        osmesa.OSMesaDestroyContext(ctx)
    Path(out_path).write_text(json.dumps(results))


@pytest.fixture(scope='module')
def reference(tmp_path_factory):
    out = tmp_path_factory.mktemp('nurbs_tess') / 'libglu.json'
    run_reference(__file__, out)
    return json.loads(out.read_text())


@pytest.fixture(scope='module')
def libglu(reference):
    return {n: r for n, r in reference.items() if not n.startswith((HOLE, RENDER))}


@pytest.fixture(scope='module')
def libglu_holes(reference):
    return {n[len(HOLE):]: r for n, r in reference.items() if n.startswith(HOLE)}


def ours(name, cases=CASES):
    import pyfixedgl
    import pyfixedgl.GL as GL
    import pyfixedgl.GLU as GLU
    case = cases[name]
    pyfixedgl.Context(*case['size'])
    return json.loads(json.dumps(run_case(GL, GLU, case, True)))


@pytest.mark.parametrize('name', [n for n in HOLE_CASES
                                  if n.startswith('lone') and 'outline' not in n])
def test_only_holes_draw_nothing(libglu_holes, name):
    """Trims that are all clockwise loops (holes without an outer boundary): libGLU draws
    nothing and posts no error, whatever the curves (pwl, nurbs, rational)."""
    theirs, mine = libglu_holes[name], ours(name, HOLE_CASES)
    assert [e for e in theirs['log'] if e[0] != 'error'] == []     # (the gluEndCurve error
    assert mine == theirs                                           # run_case provokes)


@pytest.mark.parametrize('name', [n for n in HOLE_CASES if 'outline' in n])
def test_outlined_holes_match_libglu(libglu_holes, name):
    """GLU_OUTLINE_PATCH with holes: the loops' monotone arcs as line strips, in
    libGLU's Bin order, call for call."""
    theirs, mine = libglu_holes[name], ours(name, HOLE_CASES)
    assert len(theirs['log']) > 10
    assert mine['log'] == theirs['log'], _first_difference(theirs['log'], mine['log'])
    assert mine['state'] == theirs['state']


@pytest.mark.parametrize('name', list(RENDER_HOLES))
def test_only_holes_leave_libglus_gl_state(reference, name):
    """libGLU stops drawing a trim of holes only after Backend::bgnsurf: the
    glPushAttrib(GL_EVAL_BIT) stays pushed, both polygon modes stay GL_FILL (GL_LINE for
    GLU_OUTLINE_POLYGON), and the patch holding the holes has its map enabled (none when
    a hole crosses a breakpoint)."""
    import pyfixedgl
    import pyfixedgl.GL as GL
    import pyfixedgl.GLU as GLU
    pyfixedgl.Context(200, 200)
    theirs = reference[RENDER + name]
    assert theirs['pushed'] == 1
    assert render_state(GL, GLU, name, True) == theirs


def _boundary_points(case):
    """Our tessellation of each trim loop of ``case`` (pyfixedgl.GLU.nurbs._loop_points),
    evaluated on the case's single Bezier patch the way the vertex callback gets it."""
    import pyfixedgl
    import pyfixedgl.GL as GL
    import pyfixedgl.GLU as GLU
    from pyfixedgl.GLU import nurbs
    pyfixedgl.Context(*case['size'])
    GL.glViewport(0, 0, *case['size'])
    view(GL, GLU, case)
    nurb = GLU.gluNewNurbsRenderer()
    for prop, value in case['props']:
        GLU.gluNurbsProperty(nurb, prop, float(value))
    nurbs._autoload(nurb, GL)
    sk, tk, ctl, type_ = case['maps'][0]
    q = nurbs._to_bezier([np.asarray(sk, np.float32), np.asarray(tk, np.float32)], [4, 4],
                         np.asarray(ctl, np.float32), type_)
    geo = nurbs._geo_stepsize(nurb, [q], nurbs._range([q], 0)[2], nurbs._range([q], 1)[2])
    GLU.gluBeginSurface(nurb)
    trim(GLU, nurb, case['trims'])
    loops = nurb._loops
    machine = nurbs._EvalMachine((0.0, 0.0), (1.0, 1.0), q.patch((0, 0)))
    return [[_floats(machine.point(u, v), 3) for u, v in nurbs._loop_points(loop, geo)]
            for loop in loops]


@pytest.mark.parametrize('name', [n for n in HOLE_CASES if not n.startswith('lone')
                                  and 'outline' not in n and len(HOLE_CASES[n]['trims']) == 2])
def test_trim_curves_tessellated_as_libglu(libglu_holes, name):
    """trim.c's order-4 curve and pwl, a rational GLU_MAP1_TRIM_3 circle, a pwl triangle:
    every point our arc tessellation (arctess.cc tessellateNonlinear at Quilt::findRates'
    step) puts on the hole's boundary is, evaluated, bit for bit a vertex libGLU emits;
    and as many: a different step would miss some (also where the triangulation is not
    reproduced and the surface is drawn untrimmed)."""
    theirs = {tuple(e[1:4]) for e in libglu_holes[name]['log'] if e[0] == str(VERTEX)}
    outer, hole = _boundary_points(HOLE_CASES[name])
    assert len(hole) >= 4 and len(theirs) > 10 * len(hole)
    missing = [p for p in hole if tuple(p) not in theirs]
    assert not missing, f'{len(missing)} of {len(hole)} boundary points are not libGLU\'s'
    assert all(tuple(p) in theirs for p in outer)


def _prims(log):
    out = []
    for e in log:
        if e[0] == str(BEGIN):
            out.append((e[1], []))
        elif e[0] == str(VERTEX):
            out[-1][1].append(tuple(e[1:4]))
    return out


@pytest.mark.parametrize('name', ['trimc-hole-tol25', 'trimc-hole-default', 'circle-hole-tol25',
                                  'triangle-hole', 'quad-hole', 'pwl-hole-3-cuts',
                                  'two-pwl-holes', 'thin-regions-hole', 'square-hole',
                                  'cusps-hole'])
def test_holes_match_libglu(libglu_holes, name):
    """An outer loop with holes: libGLU's monotone regions and grids, nurbtess's fans
    (sampleMonoPoly) and quad strips per region, and the degenerate triangles monosplitInS
    draws over the split edges, in libGLU's order: the identical stream."""
    theirs, mine = libglu_holes[name], ours(name, HOLE_CASES)
    assert sum(e[0] == str(BEGIN) for e in theirs['log']) > 100
    assert mine['log'] == theirs['log'], _first_difference(theirs['log'], mine['log'])


def test_holes_not_reproduced_are_drawn_untrimmed():
    """What is not reproduced keeps its behaviour: a hole needing sampling subdivision
    (tolerance 5) is drawn as with no trim at all, no GL error."""
    import pyfixedgl
    import pyfixedgl.GL as GL
    import pyfixedgl.GLU as GLU
    case = dict(HOLE_CASES['trimc-hole-tol5'], trims=[])
    pyfixedgl.Context(*case['size'])
    untrimmed = run_case(GL, GLU, case, True)['log']
    pyfixedgl.Context(*case['size'])
    assert run_case(GL, GLU, HOLE_CASES['trimc-hole-tol5'], True)['log'] == untrimmed
    assert GL.glGetError() == 0


def _first_difference(a, b):
    for i, (x, y) in enumerate(zip(a, b)):
        if x != y:
            return f'call {i}: libGLU {x}, pyfixedgl {y}'
    return f'libGLU made {len(a)} calls, pyfixedgl {len(b)}'


@pytest.mark.parametrize('name', list(CASES))
def test_callback_stream_matches_libglu(libglu, name):
    theirs, mine = libglu[name], ours(name)
    assert len(theirs['log']) > 10, 'libGLU called back too little for a test'
    assert mine['log'] == theirs['log'], _first_difference(theirs['log'], mine['log'])
    assert mine['state'] == theirs['state']


def test_streams_differ_between_cases(libglu):
    """The cases do exercise different paths (so equal streams mean something), but for
    GLU_OUTLINE_POLYGON: when calling back, libGLU's polymode() does nothing, so the
    stream is GLU_FILL's, triangles and all."""
    assert libglu['hill-outline-polygon']['log'] == libglu['hill-tol25']['log']
    logs = {json.dumps(r['log']) for n, r in libglu.items() if n != 'hill-outline-polygon'}
    assert len(logs) == len(libglu) - 1


# misplaced trim calls: (libGLU's NURBS errors, how many primitives it still makes)
_SQUARE = [[0.2, 0.2], [0.8, 0.2], [0.8, 0.8], [0.2, 0.8], [0.2, 0.2]]
TRIM_CALLS = {
    'pwl-outside-trim': [('begin',), ('pwl', _SQUARE), ('end',)],
    'trim-outside-surface': [('btrim',), ('etrim',)],
    'endtrim-alone': [('begin',), ('etrim',), ('end',)],
    'endsurface-in-trim': [('begin',), ('btrim',), ('pwl', _SQUARE), ('end',)],
    'empty-trim': [('begin',), ('btrim',), ('etrim',), ('end',)],
    'clockwise-square': [('begin',), ('btrim',), ('pwl', _SQUARE[::-1]), ('etrim',), ('end',)],
    'beyond-the-domain': [('begin',), ('btrim',), ('pwl', [[-1, -1], [2, -1], [2, 0.5], [-1, 0.5],
                                                           [-1, -1]]), ('etrim',), ('end',)],
}


def _trim_calls(glu, nurb, ops, surface, pwl):
    for op, *args in ops:
        if op == 'begin':
            glu.gluBeginSurface(nurb)
            surface()
        elif op == 'pwl':
            pwl(np.asarray(args[0], np.float32))
        else:
            getattr(glu, {'end': 'gluEndSurface', 'btrim': 'gluBeginTrim',
                          'etrim': 'gluEndTrim'}[op])(nurb)


@pytest.mark.parametrize('name', list(TRIM_CALLS))
def test_trim_call_errors_match_libglu(name):
    """The errors (GLU_NURBS_ERROR callback) and what is still drawn, against libGLU
    called through ctypes in tessellator mode (sampling matrices loaded by hand)."""
    import pyfixedgl
    import pyfixedgl.GLU as GLU
    from test_glu_nurbs import _libglu, CULL_MODEL, CULL_PROJ, CULL_VIEW
    ctypes, lib = _libglu()
    P, F = ctypes.c_void_p, ctypes.POINTER(ctypes.c_float)
    lib.gluBeginSurface.argtypes = lib.gluEndSurface.argtypes = [P]
    lib.gluBeginTrim.argtypes = lib.gluEndTrim.argtypes = [P]
    lib.gluPwlCurve.argtypes = [P, ctypes.c_int, F, ctypes.c_int, ctypes.c_uint]
    lib.gluNurbsSurface.argtypes = [P, ctypes.c_int, F, ctypes.c_int, F, ctypes.c_int,
                                    ctypes.c_int, F, ctypes.c_int, ctypes.c_int, ctypes.c_uint]
    keep = []

    def floats(a):
        keep.append(np.ascontiguousarray(a, np.float32))
        return keep[-1].ctypes.data_as(F)

    results = []
    for ours in (False, True):
        errors, prims = [], [0]
        glu = GLU if ours else lib
        if ours:
            pyfixedgl.Context(8, 8)
        nurb = glu.gluNewNurbsRenderer()
        cbs = [lambda e: errors.append(int(e) - 100250),
               lambda m: prims.__setitem__(0, prims[0] + 1)]
        if not ours:
            cbs = [ctypes.CFUNCTYPE(None, ctypes.c_uint)(f) for f in cbs]
            keep.extend(cbs)
            cbs = [ctypes.cast(f, P) for f in cbs]
        glu.gluNurbsCallback(nurb, GLU_NURBS_ERROR, cbs[0])
        glu.gluNurbsCallback(nurb, BEGIN, cbs[1])
        glu.gluNurbsProperty(nurb, GLU_NURBS_MODE, float(GLU_NURBS_TESSELLATOR))
        glu.gluNurbsProperty(nurb, 100200, 0.0)          # GLU_AUTO_LOAD_MATRIX off
        if ours:
            GLU.gluLoadSamplingMatrices(nurb, CULL_MODEL, CULL_PROJ, CULL_VIEW)
            surface = lambda: GLU.gluNurbsSurface(nurb, K8, K8, np.array(HILL, np.float32),
                                                  GL_MAP2_VERTEX_3)
            pwl = lambda pts: GLU.gluPwlCurve(nurb, pts, 100210)
        else:
            view = np.asarray(CULL_VIEW, np.int32)
            lib.gluLoadSamplingMatrices(nurb, floats(CULL_MODEL), floats(CULL_PROJ),
                                        view.ctypes.data_as(ctypes.POINTER(ctypes.c_int)))
            surface = lambda: lib.gluNurbsSurface(nurb, 8, floats(K8), 8, floats(K8), 12, 3,
                                                  floats(HILL), 4, 4, GL_MAP2_VERTEX_3)
            pwl = lambda pts: lib.gluPwlCurve(nurb, len(pts), floats(pts), 2, 100210)
        _trim_calls(glu, nurb, TRIM_CALLS[name], surface, pwl)
        glu.gluDeleteNurbsRenderer(nurb)
        results.append((errors, prims[0]))
    assert results[1] == results[0]


def test_renderer_mode_after_tessellator_mode():
    """Back in GLU_NURBS_RENDERER mode the callbacks are not called and GL draws."""
    import pyfixedgl
    import pyfixedgl.GLU as GLU
    from test_glu_nurbs import _CountingGL
    pyfixedgl.Context(16, 16)
    calls = []
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(nurb, GLU_NURBS_MODE, float(GLU_NURBS_TESSELLATOR))
    GLU.gluNurbsCallback(nurb, BEGIN, calls.append)
    GLU.gluNurbsProperty(nurb, GLU_NURBS_MODE, 100162.0)
    assert GLU.gluGetNurbsProperty(nurb, GLU_NURBS_MODE) == 100162.0
    gl = _CountingGL()
    GLU.gluBeginCurve(nurb)
    GLU.gluNurbsCurve(nurb, CURVE_K, np.array(CURVE, np.float32), GL_MAP1_VERTEX_3)
    GLU.gluEndCurve(nurb, gl)
    assert calls == [] and gl.evals > 0
    with pytest.raises(ValueError):
        GLU.gluNurbsCallback(nurb, 4242, calls.append)


if __name__ == '__main__':
    _worker(sys.argv[1])
