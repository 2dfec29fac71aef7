"""GLU NURBS against real libGLU 9.0 on Mesa.

One subprocess (PYOPENGL_PLATFORM=osmesa, an OSMesa RGBA context with a 24-bit depth
buffer) draws every case twice through the same Mesa: with the real libGLU
(OpenGL.GLU.gluNurbsSurface ...) and with pyfixedgl.GLU.nurbs making its GL calls
through PyOpenGL's OpenGL.GL.  Same GL calls with the same floats => same pixels, so
those must be identical.  Then pyfixedgl itself draws the case (pyfixedgl.GL) and is
held to the conformance thresholds against the real libGLU image.

Run as a script (``python test_glu_nurbs.py OUT.npz``) it is the subprocess.
"""
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

EXACT_MIN_PCT, OVER_1_MAX_PCT = 99.9, 0.05        # conformance/compare.py

GLU_SAMPLING_TOLERANCE, GLU_DISPLAY_MODE, GLU_SAMPLING_METHOD = 100203, 100204, 100205
GLU_U_STEP, GLU_V_STEP = 100206, 100207
GLU_OUTLINE_POLYGON, GLU_OUTLINE_PATCH, GLU_DOMAIN_DISTANCE = 100240, 100241, 100217
GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4, GL_MAP1_VERTEX_3 = 0x0DB7, 0x0DB8, 0x0D97
GLU_PARAMETRIC_TOLERANCE, GLU_PARAMETRIC_ERROR = 100202, 100216
GLU_OBJECT_PARAMETRIC_ERROR, GLU_OBJECT_PATH_LENGTH = 100208, 100209
GLU_CULLING = 100201
GLU_MAP1_TRIM_2, GLU_MAP1_TRIM_3 = 100210, 100211

# -- geometry -----------------------------------------------------------------------------
HILL = [[[2.0 * (u - 1.5), 2.0 * (v - 1.5), 3.0 if (u in (1, 2) and v in (1, 2)) else -3.0]
         for v in range(4)] for u in range(4)]          # Red Book surface.c
K8 = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
NET = [[[1.28 * (u - 2.5), 1.6 * (v - 2), math.sin(u * 1.3) * math.cos(v * 0.9)]
        for v in range(5)] for u in range(6)]           # needs knot insertion
NET_SK, NET_TK = list(range(10)), [0, 0, 0, 1, 2, 3, 3, 3]
_W = math.sqrt(0.5)
_CIRCLE = [(1, 0, 1), (_W, _W, _W), (0, 1, 1), (-_W, _W, _W), (-1, 0, 1), (-_W, -_W, _W),
           (0, -1, 1), (_W, -_W, _W), (1, 0, 1)]
CIRCLE_K = [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]
TORUS = [[[cu * (1.2 * wv + 0.45 * cv) * wu, su * (1.2 * wv + 0.45 * cv) * wu, 0.45 * sv * wu,
           wu * wv] for (cv, sv, wv) in _CIRCLE] for (cu, su, wu) in _CIRCLE]
CURVE = [[-2, -1, 0], [-1, 1.5, 0], [0, -1.5, 0.3], [1, 1.2, 0], [2, -0.8, 0]]
CURVE_K = [0, 0, 0, 0, 0.4, 1, 1, 1, 1]

HILL_VIEW = dict(size=(200, 200), rot=330.0, scale=0.5)
TORUS_VIEW = dict(size=(200, 160), rot=300.0, scale=1.0)
CURVE_VIEW = dict(size=(200, 200), rot=0.0, scale=1.0)


def _surf(view, ctl, sk, tk, type_, props, trims=()):
    return dict(view, kind='surface', ctl=ctl, sk=sk, tk=tk, type=type_, props=props,
                trims=list(trims))


def _curve(props, **view):
    return dict(CURVE_VIEW, kind='curve', ctl=CURVE, sk=CURVE_K, type=GL_MAP1_VERTEX_3,
                props=props, **view)


# trimming loops (lists of pwl curves in (s, t)): ones libGLU draws by its rectangle path
EDGE_LOOP = [[[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]]                 # trim.c's outer loop
RECT_LOOP = [[[0.2, 0.15], [0.85, 0.15], [0.85, 0.7], [0.2, 0.7], [0.2, 0.15]]]
SIDES_LOOP = [[[0.1, 0.3], [0.7, 0.3]], [[0.7, 0.3], [0.7, 0.6], [0.7, 0.9]],
              [[0.7, 0.9], [0.4, 0.9], [0.1, 0.9]], [[0.1, 0.9], [0.1, 0.3]]]  # 4 curves
# the same as order-2 nurbs curves: libGLU tessellates them at its geometric step
K_SQUARE = [0, 0, 1, 2, 3, 4, 4]
RECT_NURBS_LOOP = [(K_SQUARE, RECT_LOOP[0])]
MIXED_LOOP = [([0, 0, 1, 1], [[0.1, 0.3], [0.7, 0.3]]), [[0.7, 0.3], [0.7, 0.9], [0.1, 0.9]],
              ([0, 0, 1, 1], [[0.1, 0.9], [0.1, 0.3]])]
NET_LOOP = [[[3.5, 0.5], [5.5, 0.5], [5.5, 2.25], [3.5, 2.25], [3.5, 0.5]]]  # over 6 patches
# holes (clockwise loops inside EDGE_LOOP), which libGLU triangulates with nurbtess:
# trim.c's (an order-4 GLU_MAP1_TRIM_2 curve and a pwl curve end to end), a rational circle
# (GLU_MAP1_TRIM_3, radius .25) and a pwl triangle
TRIMC_HOLE = [([0, 0, 0, 0, 1, 1, 1, 1], [[0.25, 0.5], [0.25, 0.75], [0.75, 0.75], [0.75, 0.5]]),
              [[0.75, 0.5], [0.5, 0.25], [0.25, 0.5]]]
CIRCLE_HOLE = [(CIRCLE_K, [[0.5 * w + 0.25 * x, 0.5 * w - 0.25 * y, w] for x, y, w in _CIRCLE])]
TRIANGLE_HOLE = [[[0.3, 0.3], [0.5, 0.7], [0.7, 0.3], [0.3, 0.3]]]
CASES = {
    'hill-tol25': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3, [(GLU_SAMPLING_TOLERANCE, 25.0)]),
    'hill-default': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3, []),
    'hill-tol200': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3, [(GLU_SAMPLING_TOLERANCE, 200.0)]),
    'hill-tol5': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3, [(GLU_SAMPLING_TOLERANCE, 5.0)]),
    'hill-outline-polygon': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3,
                                  [(GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON)]),
    'hill-outline-patch': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3,
                                [(GLU_SAMPLING_TOLERANCE, 25.0), (GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH)]),
    'hill-domain-7x13': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3,
                              [(GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE), (GLU_U_STEP, 7),
                               (GLU_V_STEP, 13)]),
    'bspline-knot-insertion': _surf(HILL_VIEW, NET, NET_SK, NET_TK, GL_MAP2_VERTEX_3,
                                    [(GLU_SAMPLING_TOLERANCE, 25.0)]),
    'torus-rational-tol25': _surf(TORUS_VIEW, TORUS, CIRCLE_K, CIRCLE_K, GL_MAP2_VERTEX_4,
                                  [(GLU_SAMPLING_TOLERANCE, 25.0)]),
    'torus-rational-default': _surf(TORUS_VIEW, TORUS, CIRCLE_K, CIRCLE_K, GL_MAP2_VERTEX_4, []),
    'torus-domain-4x6': _surf(TORUS_VIEW, TORUS, CIRCLE_K, CIRCLE_K, GL_MAP2_VERTEX_4,
                              [(GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE), (GLU_U_STEP, 4),
                               (GLU_V_STEP, 6)]),
    # GLU_PARAMETRIC_ERROR: steps from the second partials (patch.cc), the parametric tolerance
    'hill-parametric-default': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3,
                                     [(GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR)]),
    'hill-parametric-tol2': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3,
                                  [(GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR),
                                   (GLU_PARAMETRIC_TOLERANCE, 2.0)]),
    'hill-parametric-tol25': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3,
                                   [(GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR),
                                    (GLU_PARAMETRIC_TOLERANCE, 25.0)]),
    'bspline-parametric': _surf(HILL_VIEW, NET, NET_SK, NET_TK, GL_MAP2_VERTEX_3,
                                [(GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR),
                                 (GLU_PARAMETRIC_TOLERANCE, 1.0)]),
    'torus-parametric': _surf(TORUS_VIEW, TORUS, CIRCLE_K, CIRCLE_K, GL_MAP2_VERTEX_4,
                              [(GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR)]),
    'hill-object-parametric': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3,
                                    [(GLU_SAMPLING_METHOD, GLU_OBJECT_PARAMETRIC_ERROR),
                                     (GLU_PARAMETRIC_TOLERANCE, 0.02)]),
    'hill-object-path-length': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3,
                                     [(GLU_SAMPLING_METHOD, GLU_OBJECT_PATH_LENGTH),
                                      (GLU_SAMPLING_TOLERANCE, 1.0)]),
    # GLU_CULLING: patches / curve pieces wholly outside one clip plane are not drawn
    # (partly off-screen here: culling must drop only what cannot show)
    'bspline-culling-shifted': _surf(dict(HILL_VIEW, shift=2.2), NET, NET_SK, NET_TK,
                                     GL_MAP2_VERTEX_3, [(GLU_CULLING, 1.0),
                                                        (GLU_SAMPLING_TOLERANCE, 25.0)]),
    'torus-culling-shifted': _surf(dict(TORUS_VIEW, shift=-2.5), TORUS, CIRCLE_K, CIRCLE_K,
                                   GL_MAP2_VERTEX_4, [(GLU_CULLING, 1.0)]),
    'bspline-culling-shifted-tol3': _surf(dict(HILL_VIEW, shift=2.2), NET, NET_SK, NET_TK,
                                          GL_MAP2_VERTEX_3, [(GLU_CULLING, 1.0),
                                                             (GLU_SAMPLING_TOLERANCE, 3.0)]),
    'curve-culling-shifted': _curve([(GLU_CULLING, 1.0), (GLU_SAMPLING_TOLERANCE, 0.5)],
                                    shift=-2.3),
    # sampling subdivision (libGLU's samplingSplit: halves, t first, degenerate triangles
    # over the split edges)
    'hill-tol2': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3, [(GLU_SAMPLING_TOLERANCE, 2.0)]),
    'torus-rational-tol5': _surf(TORUS_VIEW, TORUS, CIRCLE_K, CIRCLE_K, GL_MAP2_VERTEX_4,
                                 [(GLU_SAMPLING_TOLERANCE, 5.0)]),
    'bspline-tol4': _surf(HILL_VIEW, NET, NET_SK, NET_TK, GL_MAP2_VERTEX_3,
                          [(GLU_SAMPLING_TOLERANCE, 4.0)]),
    # trimming by one counter-clockwise axis-aligned pwl rectangle
    'hill-trim-edge': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3, [(GLU_SAMPLING_TOLERANCE, 25.0)],
                            trims=[EDGE_LOOP]),
    'hill-trim-rect': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3, [], trims=[RECT_LOOP]),
    'hill-trim-rect-tol4': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3,
                                 [(GLU_SAMPLING_TOLERANCE, 4.0)], trims=[RECT_LOOP]),
    'hill-trim-sides-outline': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3,
                                     [(GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON)], trims=[SIDES_LOOP]),
    'hill-trim-nurbs-rect': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3,
                                  [(GLU_SAMPLING_TOLERANCE, 25.0)], trims=[RECT_NURBS_LOOP]),
    'hill-trim-mixed-tol5': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3,
                                  [(GLU_SAMPLING_TOLERANCE, 5.0)], trims=[MIXED_LOOP]),
    # trim.c: its outer pwl square and its hole (an order-4 curve and a pwl curve)
    'hill-trim-c-hole': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3,
                              [(GLU_SAMPLING_TOLERANCE, 25.0)], trims=[EDGE_LOOP, TRIMC_HOLE]),
    # GLU_OUTLINE_PATCH outlines the loops, holes too (reproduced)
    'hill-trim-c-hole-outline': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3,
                                      [(GLU_SAMPLING_TOLERANCE, 25.0),
                                       (GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH)],
                                      trims=[EDGE_LOOP, TRIMC_HOLE]),
    'hill-trim-circle-outline': _surf(HILL_VIEW, HILL, K8, K8, GL_MAP2_VERTEX_3,
                                      [(GLU_SAMPLING_TOLERANCE, 10.0),
                                       (GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH)],
                                      trims=[EDGE_LOOP, CIRCLE_HOLE,
                                             [[[0.1, 0.1], [0.15, 0.3], [0.3, 0.1], [0.1, 0.1]]]]),
    'bspline-trim-rect': _surf(HILL_VIEW, NET, NET_SK, NET_TK, GL_MAP2_VERTEX_3,
                               [(GLU_SAMPLING_TOLERANCE, 10.0)], trims=[NET_LOOP]),
    'curve-default': _curve([]),
    'curve-parametric': _curve([(GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR)]),
    'curve-parametric-tol2': _curve([(GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR),
                                     (GLU_SAMPLING_TOLERANCE, 2.0)]),
    # the object-space methods sample a curve at the fixed rate (curve.cc)
    'curve-object-path-length': _curve([(GLU_SAMPLING_METHOD, GLU_OBJECT_PATH_LENGTH),
                                        (GLU_U_STEP, 7)]),
    'curve-tol5': _curve([(GLU_SAMPLING_TOLERANCE, 5.0)]),
    'curve-subdivided': _curve([(GLU_SAMPLING_TOLERANCE, 0.5)]),
}
XFAIL = {}


def trim(glu, nurb, loops):
    """One gluBeginTrim ... gluEndTrim per loop, a gluPwlCurve per list of points in it,
    a gluNurbsCurve per (knots, points): GLU_MAP1_TRIM_3 for 3-coordinate points."""
    for loop in loops:
        glu.gluBeginTrim(nurb)
        for curve in loop:
            if isinstance(curve, tuple):
                pts = np.array(curve[1], np.float32)
                glu.gluNurbsCurve(nurb, curve[0], pts,
                                  GLU_MAP1_TRIM_3 if pts.shape[1] == 3 else GLU_MAP1_TRIM_2)
            else:
                glu.gluPwlCurve(nurb, np.array(curve, np.float32), GLU_MAP1_TRIM_2)
        glu.gluEndTrim(nurb)


def view(GL, glu, case):
    """surface.c's projection and modelview for the case's window size, rotation, scale
    and sideways shift."""
    w, h = case['size']
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    glu.gluPerspective(45.0, w / h, 3.0, 8.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(case.get('shift', 0.0), 0.0, -5.0)
    GL.glRotatef(case['rot'], 1.0, 0.0, 0.0)
    GL.glScalef(case['scale'], case['scale'], case['scale'])


def draw(GL, glu, case, gl_arg):
    """The scene: surface.c's lights and view; ``gl_arg`` is passed to gluEnd* (None for
    the real libGLU)."""
    w, h = case['size']
    GL.glViewport(0, 0, w, h)
    GL.glClearColor(0.0, 0.0, 0.0, 0.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    view(GL, glu, case)
    GL.glEnable(GL.GL_DEPTH_TEST)
    nurb = glu.gluNewNurbsRenderer()
    for prop, value in case['props']:
        glu.gluNurbsProperty(nurb, prop, float(value))
    end = (lambda f: f(nurb)) if gl_arg is None else (lambda f: f(nurb, gl_arg))
    ctl = np.array(case['ctl'], np.float32)
    if case['kind'] == 'surface':
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [0.7, 0.7, 0.7, 1.0])
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_SHININESS, [100.0])
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glEnable(GL.GL_AUTO_NORMAL)
        GL.glEnable(GL.GL_NORMALIZE)
        glu.gluBeginSurface(nurb)
        glu.gluNurbsSurface(nurb, case['sk'], case['tk'], ctl, case['type'])
        trim(glu, nurb, case['trims'])
        end(glu.gluEndSurface)
    else:
        GL.glColor3f(1.0, 0.8, 0.2)
        glu.gluBeginCurve(nurb)
        glu.gluNurbsCurve(nurb, case['sk'], ctl, case['type'])
        end(glu.gluEndCurve)
    glu.gluDeleteNurbsRenderer(nurb)
    GL.glFinish()


# -- the Mesa subprocess ------------------------------------------------------------------
def _worker(out_path):
    assert os.environ.get('PYOPENGL_PLATFORM') == 'osmesa'
    from OpenGL import GL, GLU, arrays, osmesa
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    import pyfixedgl.GLU.nurbs as mine

    class Mine:                          # our NURBS, PyOpenGL's GL and gluPerspective
        gluPerspective = staticmethod(GLU.gluPerspective)

        def __getattr__(self, name):
            return getattr(mine, name)

    images = {}
    for name, case in CASES.items():
        for tag, glu, gl_arg in (('real', GLU, None), ('mine', Mine(), GL)):
            w, h = case['size']
            ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
            buf = arrays.GLubyteArray.zeros((h, w, 4))
            assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, w, h)
            draw(GL, glu, case, gl_arg)
            data = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
            images[f'{tag}:{name}'] = np.frombuffer(data, np.uint8).reshape(h, w, 4)[::-1].copy()
            osmesa.OSMesaDestroyContext(ctx)
    np.savez(out_path, **images)


def run_reference(script, out):
    """Run ``script OUT`` as the Mesa subprocess (PyOpenGL over OSMesa)."""
    env = dict(os.environ, PYOPENGL_PLATFORM='osmesa')
    proc = subprocess.run([sys.executable, script, str(out)], env=env, capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, ('Mesa/PyOpenGL reference failed (needs libosmesa6, '
                                  'libglu1-mesa and PyOpenGL):\n' + proc.stderr[-3000:])


@pytest.fixture(scope='module')
def mesa(tmp_path_factory):
    out = tmp_path_factory.mktemp('nurbs') / 'mesa.npz'
    run_reference(__file__, out)
    with np.load(out) as f:
        return {k: f[k] for k in f.files}


def _params():
    return [pytest.param(n, marks=[pytest.mark.xfail(strict=True, reason=XFAIL[n])]
                         if n in XFAIL else []) for n in CASES]


def _stats(ref, img):
    d = np.abs(ref.astype(np.int16) - img.astype(np.int16)).max(axis=-1)
    return 100.0 * np.count_nonzero(d == 0) / d.size, 100.0 * np.count_nonzero(d > 1) / d.size


@pytest.mark.parametrize('name', _params())
def test_same_gl_calls_same_pixels_as_libglu(mesa, name):
    """pyfixedgl.GLU.nurbs through PyOpenGL+Mesa vs libGLU through the same Mesa."""
    real, ours = mesa[f'real:{name}'], mesa[f'mine:{name}']
    assert np.count_nonzero(real[..., :3]) > 0, 'libGLU drew nothing'
    exact, _ = _stats(real, ours)
    assert np.array_equal(real, ours), f'{100 - exact:.3f} % of pixels differ'


@pytest.mark.parametrize('name', _params())
def test_pyfixedgl_matches_libglu_on_mesa(mesa, name):
    """pyfixedgl end to end (its GL, its GLU NURBS) vs libGLU on Mesa."""
    import pyfixedgl
    import pyfixedgl.GL as GL
    import pyfixedgl.GLU as GLU
    case = CASES[name]
    ctx = pyfixedgl.Context(*case['size'])
    draw(GL, GLU, case, GL)
    image = np.asarray(ctx.pixels(), np.uint8)
    exact, over1 = _stats(mesa[f'real:{name}'], image)
    assert exact >= EXACT_MIN_PCT and over1 <= OVER_1_MAX_PCT, \
        f'{exact:.3f} % exact, {over1:.3f} % off by > 1 LSB'


class _CountingGL:
    """pyfixedgl.GL, counting the evaluator calls that draw (glEvalMesh*, glEvalCoord*)."""

    def __init__(self):
        import pyfixedgl.GL as GL
        self._gl, self.evals = GL, 0

    def __getattr__(self, name):
        fn = getattr(self._gl, name)
        if not name.startswith('glEval'):
            return fn

        def counted(*args):
            self.evals += 1
            return fn(*args)
        return counted


@pytest.mark.parametrize('name', ['bspline-culling-shifted', 'torus-culling-shifted',
                                  'curve-culling-shifted'])
def test_culling_drops_what_is_outside(name):
    """With GLU_CULLING the off-screen pieces make no evaluator calls (the pixels are
    checked against libGLU above); moved wholly off-screen nothing is evaluated."""
    import pyfixedgl
    import pyfixedgl.GLU as GLU

    def evals(case):
        pyfixedgl.Context(*case['size'])
        gl = _CountingGL()
        draw(gl, GLU, case, gl)
        return gl.evals

    case = CASES[name]
    unculled = dict(case, props=[p for p in case['props'] if p[0] != GLU_CULLING])
    assert 0 < evals(case) < evals(unculled)
    assert evals(dict(case, shift=40.0)) == 0 < evals(dict(unculled, shift=40.0))


# -- culling decisions against libGLU's own ------------------------------------------------
# Culling never changes pixels (what it drops is outside the view), so the decisions are
# compared directly: libGLU in GLU_NURBS_TESSELLATOR mode (through ctypes, no GL context
# needed with the sampling matrices loaded by hand) calls GLU_NURBS_BEGIN once per curve
# piece it evaluates; pyfixedgl makes one glEvalMesh1 per piece.
_PERSPECTIVE_F = 1.0 / math.tan(math.radians(22.5))
CULL_PROJ = [_PERSPECTIVE_F, 0, 0, 0, 0, _PERSPECTIVE_F, 0, 0, 0, 0, -11.0 / 5.0, -1, 0, 0,
             -48.0 / 5.0, 0]                               # gluPerspective(45, 1, 3, 8)
CULL_MODEL = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1]
CULL_VIEW = [0, 0, 200, 200]


def _libglu():
    import ctypes
    import _libglu
    lib = _libglu.require()
    P, F, I = ctypes.c_void_p, ctypes.POINTER(ctypes.c_float), ctypes.POINTER(ctypes.c_int)
    lib.gluNewNurbsRenderer.restype = P
    lib.gluNurbsProperty.argtypes = [P, ctypes.c_uint, ctypes.c_float]
    lib.gluNurbsCallback.argtypes = [P, ctypes.c_uint, P]
    lib.gluLoadSamplingMatrices.argtypes = [P, F, F, I]
    lib.gluBeginCurve.argtypes = lib.gluEndCurve.argtypes = lib.gluDeleteNurbsRenderer.argtypes = [P]
    lib.gluNurbsCurve.argtypes = [P, ctypes.c_int, F, ctypes.c_int, F, ctypes.c_int, ctypes.c_uint]
    return ctypes, lib


def _libglu_pieces(ctypes, lib, knots, ctl, order, props, model=CULL_MODEL, proj=CULL_PROJ):
    floats = lambda a: np.ascontiguousarray(a, np.float32).ctypes.data_as(ctypes.POINTER(ctypes.c_float))
    n = lib.gluNewNurbsRenderer()
    pieces = [0]
    callbacks = (ctypes.CFUNCTYPE(None, ctypes.c_uint)(lambda mode: pieces.__setitem__(0, pieces[0] + 1)),
                 ctypes.CFUNCTYPE(None, ctypes.POINTER(ctypes.c_float))(lambda v: None),
                 ctypes.CFUNCTYPE(None)(lambda: None))
    lib.gluNurbsProperty(n, 100160, 100161.0)          # GLU_NURBS_MODE: GLU_NURBS_TESSELLATOR
    lib.gluNurbsProperty(n, 100200, 0.0)               # GLU_AUTO_LOAD_MATRIX off
    for prop, value in props:
        lib.gluNurbsProperty(n, prop, value)
    for which, cb in zip((100164, 100165, 100169), callbacks):   # BEGIN, VERTEX, END
        lib.gluNurbsCallback(n, which, ctypes.cast(cb, ctypes.c_void_p))
    view = np.asarray(CULL_VIEW, np.int32)
    lib.gluLoadSamplingMatrices(n, floats(model), floats(proj),
                                view.ctypes.data_as(ctypes.POINTER(ctypes.c_int)))
    lib.gluBeginCurve(n)
    lib.gluNurbsCurve(n, len(knots), floats(knots), 3, floats(ctl), order, GL_MAP1_VERTEX_3)
    lib.gluEndCurve(n)
    lib.gluDeleteNurbsRenderer(n)
    return pieces[0]


def _our_pieces(knots, ctl, props, model=CULL_MODEL, proj=CULL_PROJ):
    import pyfixedgl
    import pyfixedgl.GLU as GLU
    pyfixedgl.Context(8, 8)
    gl = _CountingGL()
    n = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(n, GLU.GLU_AUTO_LOAD_MATRIX, 0.0)
    for prop, value in props:
        GLU.gluNurbsProperty(n, prop, value)
    GLU.gluLoadSamplingMatrices(n, model, proj, CULL_VIEW)
    GLU.gluBeginCurve(n)
    GLU.gluNurbsCurve(n, knots, np.asarray(ctl, np.float32), GL_MAP1_VERTEX_3)
    GLU.gluEndCurve(n, gl)
    return gl.evals


def test_culling_decisions_match_libglu():
    """Random curves of order 2-4, one to three pieces, around and behind the eye (clip w
    of either sign), at sampling tolerances that do and do not subdivide: the pieces
    evaluated with GLU_CULLING on are libGLU's, piece for piece in number."""
    ctypes, lib = _libglu()
    rng = np.random.default_rng(3)
    culled_some = 0
    for _ in range(300):
        order, nseg = int(rng.integers(2, 5)), int(rng.integers(1, 4))
        ncp = order + nseg - 1
        knots = [0.0] * order + sorted(rng.uniform(0, 1, nseg - 1).round(3).tolist()) + [1.0] * order
        ctl = np.column_stack([rng.uniform(-9, 9, ncp), rng.uniform(-9, 9, ncp),
                               rng.uniform(-12, 12, ncp)])
        tol = (GLU_SAMPLING_TOLERANCE, float(rng.choice([0.5, 5.0, 50.0])))
        props = [(GLU_CULLING, 1.0), tol]
        theirs = _libglu_pieces(ctypes, lib, knots, ctl, order, props)
        assert _our_pieces(knots, ctl, props) == theirs, (order, knots, ctl.tolist(), props)
        culled_some += theirs < _libglu_pieces(ctypes, lib, knots, ctl, order, [tol])
    assert culled_some > 100          # the cases do exercise culling


def test_culling_at_the_clip_planes_matches_libglu():
    """Control points exactly on a clip plane (x == w, ...) count as inside it, as libGLU's
    clipbits compare with <= and >=: for each of the six planes, with clip w of either
    sign, a curve whose nearest control point lies on the plane is kept and one just
    beyond it is culled, as libGLU decides."""
    ctypes, lib = _libglu()
    identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
    negative_w = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1]   # clip w = -1
    knots = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0]
    props = [(GLU_CULLING, 1.0), (GLU_SAMPLING_TOLERANCE, 50.0)]
    decisions = []
    for proj in (identity, negative_w):
        for axis in range(3):
            for side in (1.0, -1.0):
                for nearest in (1.0, 1.0 + 2.0 ** -20):
                    ctl = np.full((3, 3), 0.25)
                    ctl[:, axis] = side * np.array([nearest, 1.5, 3.0])
                    theirs = _libglu_pieces(ctypes, lib, knots, ctl, 3, props, identity, proj)
                    assert _our_pieces(knots, ctl, props, identity, proj) == theirs, (proj, axis, side, nearest)
                    decisions.append((nearest == 1.0, theirs))
    # on the plane: drawn; beyond it: culled (so both outcomes are tested)
    assert all((pieces > 0) == on_plane for on_plane, pieces in decisions), decisions


@pytest.mark.parametrize('name', [n for n in CASES
                                  if CASES[n]['kind'] == 'surface' and n not in XFAIL])
def test_cases_are_reproduced_not_approximated(name):
    """Every case above but the XFAIL ones is one pyfixedgl.GLU.nurbs claims to
    reproduce: nurb.unsupported stays None (trim.c's hole too)."""
    import pyfixedgl
    import pyfixedgl.GL as GL
    import pyfixedgl.GLU as GLU
    made = []
    new = GLU.gluNewNurbsRenderer
    GLU.gluNewNurbsRenderer = lambda: made.append(new()) or made[-1]
    try:
        pyfixedgl.Context(*CASES[name]['size'])
        draw(GL, GLU, CASES[name], GL)
    finally:
        GLU.gluNewNurbsRenderer = new
    assert made[0].unsupported is None


def test_hole_needing_sampling_subdivision_is_flagged():
    """trim.c's hole at tolerance 5, where libGLU subdivides the patch for sampling (not
    reproduced with holes): drawn untrimmed and flagged, without a GL error; at 25 it is
    reproduced (test_cases_are_reproduced_not_approximated)."""
    import pyfixedgl
    import pyfixedgl.GL as GL
    import pyfixedgl.GLU as GLU
    case = CASES['hill-trim-c-hole']
    pyfixedgl.Context(*case['size'])
    view(GL, GLU, case)
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 5.0)
    GLU.gluBeginSurface(nurb)
    GLU.gluNurbsSurface(nurb, K8, K8, np.array(HILL, np.float32), GL_MAP2_VERTEX_3)
    trim(GLU, nurb, [EDGE_LOOP, TRIMC_HOLE])
    GLU.gluEndSurface(nurb)
    assert 'trimming' in nurb.unsupported
    assert GL.glGetError() == 0


def test_properties_and_errors():
    import pyfixedgl.GLU as GLU
    errors = []
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsCallback(nurb, GLU.GLU_ERROR, errors.append)
    GLU.gluNurbsProperty(nurb, GLU.GLU_SAMPLING_TOLERANCE, 25.0)
    assert GLU.gluGetNurbsProperty(nurb, GLU.GLU_SAMPLING_TOLERANCE) == 25.0
    GLU.gluNurbsProperty(nurb, GLU.GLU_DISPLAY_MODE, 12345)
    GLU.gluNurbsProperty(nurb, 4242, 1.0)
    assert errors == [GLU.GLU_INVALID_VALUE, GLU.GLU_INVALID_ENUM]


if __name__ == '__main__':
    _worker(sys.argv[1])
