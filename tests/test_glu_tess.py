"""pyfixedgl.GLU's tessellator against the real libGLU, callback for callback.

Each case is a script of tessellator calls run twice: on libGLU 9.0 through ctypes (no GL
context needed: every output callback is registered, vertex data are small integer
pointers) and on pyfixedgl.GLU.tess with PyOpenGL's Python conventions.  Both record the
whole callback stream -- begin types, vertex ids, edge flags, combine calls (coordinates
and weights as exact float bits, the ids passed, the id returned), errors, ends, and the
polygon data each data callback saw -- and the two streams must be identical.
"""
import ctypes
import math
import random
import sys

import pytest

from pyfixedgl import GLU as G
from pyfixedgl.GLU import tess as T

import _libglu

_LIB = _libglu.LIB


def needs_libglu(test):
    """The reference comparisons fail (not skip) without libGLU, naming the package."""
    import functools

    @functools.wraps(test)
    def run(*args, **kwargs):
        _libglu.require()
        return test(*args, **kwargs)
    return run

POLY = 777          # the polygon-data pointer given to gluTessBeginPolygon on the C side
FIRST_NEW = 10000   # ids the combine callbacks hand out

_c = ctypes
if _LIB is not None:
    _LIB.gluNewTess.restype = _c.c_void_p
    _LIB.gluDeleteTess.argtypes = [_c.c_void_p]
    _LIB.gluTessProperty.argtypes = [_c.c_void_p, _c.c_uint, _c.c_double]
    _LIB.gluGetTessProperty.argtypes = [_c.c_void_p, _c.c_uint, _c.POINTER(_c.c_double)]
    _LIB.gluTessNormal.argtypes = [_c.c_void_p, _c.c_double, _c.c_double, _c.c_double]
    _LIB.gluTessCallback.argtypes = [_c.c_void_p, _c.c_uint, _c.c_void_p]
    _LIB.gluTessBeginPolygon.argtypes = [_c.c_void_p, _c.c_void_p]
    _LIB.gluTessVertex.argtypes = [_c.c_void_p, _c.POINTER(_c.c_double), _c.c_void_p]
    for _name in ('gluTessBeginContour', 'gluTessEndContour', 'gluTessEndPolygon',
                  'gluBeginPolygon', 'gluEndPolygon'):
        getattr(_LIB, _name).argtypes = [_c.c_void_p]
    _LIB.gluNextContour.argtypes = [_c.c_void_p, _c.c_uint]

_BEGIN_D = _c.CFUNCTYPE(None, _c.c_uint, _c.c_void_p)
_VERTEX_D = _c.CFUNCTYPE(None, _c.c_void_p, _c.c_void_p)
_END_D = _c.CFUNCTYPE(None, _c.c_void_p)
_EDGE_D = _c.CFUNCTYPE(None, _c.c_ubyte, _c.c_void_p)
_ERROR_D = _c.CFUNCTYPE(None, _c.c_uint, _c.c_void_p)
_COMBINE_D = _c.CFUNCTYPE(None, _c.POINTER(_c.c_double), _c.POINTER(_c.c_void_p),
                          _c.POINTER(_c.c_float), _c.POINTER(_c.c_void_p), _c.c_void_p)
_BEGIN = _c.CFUNCTYPE(None, _c.c_uint)
_VERTEX = _c.CFUNCTYPE(None, _c.c_void_p)
_END = _c.CFUNCTYPE(None)
_EDGE = _c.CFUNCTYPE(None, _c.c_ubyte)
_ERROR = _c.CFUNCTYPE(None, _c.c_uint)
_COMBINE = _c.CFUNCTYPE(None, _c.POINTER(_c.c_double), _c.POINTER(_c.c_void_p),
                        _c.POINTER(_c.c_float), _c.POINTER(_c.c_void_p))


def _bits(x):
    return float(x).hex()


class _Recorder:
    """The callback stream of one run; ``combine`` hands out new ids (or None)."""

    def __init__(self, combine_result=True):
        self.log = []
        self.next_id = FIRST_NEW
        self.combine_result = combine_result

    def new_id(self):
        if not self.combine_result:
            return None
        self.next_id += 1
        return self.next_id - 1


def run_libglu(script, callbacks='data', combine=True, edge_flag=False, combine_result=True):
    """Run ``script`` on libGLU; the recorded stream."""
    rec = _Recorder(combine_result)
    log = rec.log

    def pd(p):
        return {None: None, POLY: 'P'}.get(p, ('bad', p))

    def vid(p):
        return None if p is None else p - 1

    def combine_c(coords, data, weights, out, p=None, with_data=False):
        new = rec.new_id()
        entry = ('combine', tuple(_bits(coords[i]) for i in range(3)),
                 tuple(vid(data[i]) for i in range(4)),
                 tuple(_bits(weights[i]) for i in range(4)), new)
        log.append(entry + ((pd(p),) if with_data else ()))
        if new is not None:
            out[0] = new + 1

    keep = []
    if callbacks == 'data':
        keep += [(G.GLU_TESS_BEGIN_DATA, _BEGIN_D(lambda ty, p: log.append(('begin', ty, pd(p))))),
                 (G.GLU_TESS_VERTEX_DATA, _VERTEX_D(lambda v, p: log.append(('vertex', vid(v), pd(p))))),
                 (G.GLU_TESS_END_DATA, _END_D(lambda p: log.append(('end', pd(p))))),
                 (G.GLU_TESS_ERROR_DATA, _ERROR_D(lambda e, p: log.append(('error', e, pd(p)))))]
        if edge_flag:
            keep.append((G.GLU_TESS_EDGE_FLAG_DATA,
                         _EDGE_D(lambda f, p: log.append(('edge', f, pd(p))))))
        if combine:
            keep.append((G.GLU_TESS_COMBINE_DATA, _COMBINE_D(
                lambda c, d, w, o, p: combine_c(c, d, w, o, p, True))))
    else:
        keep += [(G.GLU_BEGIN, _BEGIN(lambda ty: log.append(('begin', ty)))),
                 (G.GLU_VERTEX, _VERTEX(lambda v: log.append(('vertex', vid(v))))),
                 (G.GLU_END, _END(lambda: log.append(('end',)))),
                 (G.GLU_ERROR, _ERROR(lambda e: log.append(('error', e))))]
        if edge_flag:
            keep.append((G.GLU_EDGE_FLAG, _EDGE(lambda f: log.append(('edge', f)))))
        if combine:
            keep.append((G.GLU_TESS_COMBINE, _COMBINE(combine_c)))
    tess = _LIB.gluNewTess()
    try:
        for which, fn in keep:
            _LIB.gluTessCallback(tess, which, _c.cast(fn, _c.c_void_p))
        for op in script:
            name, args = op[0], op[1:]
            if name == 'vertex':
                xyz, ident = args
                arr = (_c.c_double * 3)(*xyz)
                _LIB.gluTessVertex(tess, arr, None if ident is None else ident + 1)
            elif name == 'begin_polygon':
                _LIB.gluTessBeginPolygon(tess, POLY if not args else args[0])
            elif name == 'get':
                value = _c.c_double(-1.0)
                _LIB.gluGetTessProperty(tess, args[0], _c.byref(value))
                log.append(('get', args[0], _bits(value.value)))
            elif name == 'delete':
                _LIB.gluDeleteTess(tess)
                tess = None
            else:
                _C_OPS[name](tess, *args)
    finally:
        if tess is not None:
            _LIB.gluDeleteTess(tess)
    return log


_C_OPS = {
    'property': lambda t, w, v: _LIB.gluTessProperty(t, w, v),
    'normal': lambda t, x, y, z: _LIB.gluTessNormal(t, x, y, z),
    'begin_contour': lambda t: _LIB.gluTessBeginContour(t),
    'end_contour': lambda t: _LIB.gluTessEndContour(t),
    'end_polygon': lambda t: _LIB.gluTessEndPolygon(t),
    'old_begin': lambda t: _LIB.gluBeginPolygon(t),
    'next_contour': lambda t: _LIB.gluNextContour(t, G.GLU_UNKNOWN),
    'old_end': lambda t: _LIB.gluEndPolygon(t),
}


def run_ours(script, callbacks='data', combine=True, edge_flag=False, combine_result=True):
    """Run ``script`` on pyfixedgl.GLU with PyOpenGL-style callbacks; the recorded stream."""
    rec = _Recorder(combine_result)
    log = rec.log

    def pd(p):
        return {None: None, 'poly': 'P'}.get(p, ('bad', p))

    def combine_py(coords, data, weights, *p):
        assert coords.dtype.name == 'float64' and weights.dtype.name == 'float32'
        new = rec.new_id()
        log.append(('combine', tuple(_bits(c) for c in coords), tuple(data),
                    tuple(_bits(w) for w in weights), new) + tuple(pd(x) for x in p))
        return new

    tess = G.gluNewTess()
    if callbacks == 'data':
        G.gluTessCallback(tess, G.GLU_TESS_BEGIN_DATA, lambda ty, p: log.append(('begin', ty, pd(p))))
        # PyOpenGL calls a VERTEX_DATA callback without the polygon data when it is NULL
        G.gluTessCallback(tess, G.GLU_TESS_VERTEX_DATA,
                          lambda v, p=None: log.append(('vertex', v, pd(p))))
        G.gluTessCallback(tess, G.GLU_TESS_END_DATA, lambda p: log.append(('end', pd(p))))
        G.gluTessCallback(tess, G.GLU_TESS_ERROR_DATA, lambda e, p: log.append(('error', e, pd(p))))
        if edge_flag:
            G.gluTessCallback(tess, G.GLU_TESS_EDGE_FLAG_DATA,
                              lambda f, p: log.append(('edge', f, pd(p))))
        if combine:
            G.gluTessCallback(tess, G.GLU_TESS_COMBINE_DATA, combine_py)
    else:
        G.gluTessCallback(tess, G.GLU_BEGIN, lambda ty: log.append(('begin', ty)))
        G.gluTessCallback(tess, G.GLU_VERTEX, lambda v: log.append(('vertex', v)))
        G.gluTessCallback(tess, G.GLU_END, lambda: log.append(('end',)))
        G.gluTessCallback(tess, G.GLU_ERROR, lambda e: log.append(('error', e)))
        if edge_flag:
            G.gluTessCallback(tess, G.GLU_EDGE_FLAG, lambda f: log.append(('edge', f)))
        if combine:
            G.gluTessCallback(tess, G.GLU_TESS_COMBINE, combine_py)
    for op in script:
        name, args = op[0], op[1:]
        if name == 'vertex':
            G.gluTessVertex(tess, args[0], args[1])
        elif name == 'begin_polygon':
            G.gluTessBeginPolygon(tess, 'poly')
        elif name == 'get':
            log.append(('get', args[0], _bits(G.gluGetTessProperty(tess, args[0]))))
        elif name == 'delete':
            G.gluDeleteTess(tess)
        else:
            _PY_OPS[name](tess, *args)
    return log


_PY_OPS = {
    'property': G.gluTessProperty, 'normal': G.gluTessNormal,
    'begin_contour': G.gluTessBeginContour, 'end_contour': G.gluTessEndContour,
    'end_polygon': G.gluTessEndPolygon, 'old_begin': G.gluBeginPolygon,
    'next_contour': lambda t: G.gluNextContour(t, G.GLU_UNKNOWN), 'old_end': G.gluEndPolygon,
}


def polygon(contours, rule=None, normal=None, boundary=False, ids=None):
    """The script of one polygon: contours of 2D or 3D points, ids numbered in order."""
    script = []
    if rule is not None:
        script.append(('property', G.GLU_TESS_WINDING_RULE, rule))
    if boundary:
        script.append(('property', G.GLU_TESS_BOUNDARY_ONLY, 1.0))
    if normal is not None:
        script.append(('normal',) + tuple(normal))
    script.append(('begin_polygon',))
    n = 0
    for contour in contours:
        script.append(('begin_contour',))
        for p in contour:
            xyz = tuple(float(c) for c in p) + (0.0,) * (3 - len(p))
            script.append(('vertex', xyz, n if ids is None else ids[n]))
            n += 1
        script.append(('end_contour',))
    script.append(('end_polygon',))
    return script


def check(script, **kw):
    expected = run_libglu(script, **kw)
    got = run_ours(script, **kw)
    assert got == expected
    return expected


RULES = (G.GLU_TESS_WINDING_ODD, G.GLU_TESS_WINDING_NONZERO, G.GLU_TESS_WINDING_POSITIVE,
         G.GLU_TESS_WINDING_NEGATIVE, G.GLU_TESS_WINDING_ABS_GEQ_TWO)

SQUARE = [(0, 0), (4, 0), (4, 4), (0, 4)]
CONCAVE = [(0, 0), (6, 0), (6, 6), (3, 2), (0, 6)]
HOLE = [(1, 1), (2, 3), (3, 1)]
STAR = [(2.5, 0.5), (4, 4.5), (0.5, 2), (4.5, 2), (1, 4.5)]
RECT = [(50, 50), (200, 50), (200, 200), (50, 200)]
TRI = [(75, 75), (125, 175), (175, 75)]


def rotate3d(points, ax=0.7, ay=-0.4, shift=(0.25, -1.5, 3.0)):
    out = []
    ca, sa, cb, sb = math.cos(ax), math.sin(ax), math.cos(ay), math.sin(ay)
    for p in points:
        x, y = p[0], p[1]
        z = p[2] if len(p) > 2 else 0.0
        y, z = y * ca - z * sa, y * sa + z * ca
        x, z = x * cb + z * sb, -x * sb + z * cb
        out.append((x + shift[0], y + shift[1], z + shift[2]))
    return out


# ---------------------------------------------------------------- fixed cases

@needs_libglu
@pytest.mark.parametrize('callbacks', ['data', 'plain'])
@pytest.mark.parametrize('contours', [
    [SQUARE], [SQUARE[::-1]], [CONCAVE], [CONCAVE[::-1]], [[(0, 0), (1, 0), (0, 1)]],
    [SQUARE, HOLE], [RECT, TRI], [RECT, TRI[::-1]], [STAR], [STAR[::-1]],
    [[(0, 0), (2, 2), (2, 0), (0, 2)]],                     # bowtie
    [SQUARE, [(2, 2), (6, 2), (6, 6), (2, 6)]],             # two overlapping
    [SQUARE, SQUARE], [SQUARE, SQUARE[::-1]],               # identical contours
    [[(0, 0), (10, 0), (10, 10), (5, 5), (0, 10)], [(5, 5), (7, 8), (3, 8)]],  # shared vertex
    [[(i, (i * 7) % 5) for i in range(12)]],                # zig-zag
], ids=lambda c: f'{len(c)}c{sum(len(x) for x in c)}v')
def test_fixed_polygons_every_rule(contours, callbacks):
    for rule in RULES:
        check(polygon(contours, rule), callbacks=callbacks)


@needs_libglu
@pytest.mark.parametrize('contours', [[SQUARE], [CONCAVE], [SQUARE, HOLE], [STAR], [RECT, TRI],
                                      [SQUARE, [(2, 2), (6, 2), (6, 6), (2, 6)]]])
def test_boundary_only_and_edge_flags(contours):
    for rule in RULES:
        check(polygon(contours, rule, boundary=True))
        check(polygon(contours, rule), edge_flag=True)
        check(polygon(contours, rule, boundary=True), edge_flag=True)


@needs_libglu
@pytest.mark.parametrize('normal', [None, (0, 0, 1), (0, 0, -1), (1, 0, 0), (0, -1, 0),
                                    (0.3, 0.2, 0.9), (-1, -1, -1), (1e-300, 0, 0)])
def test_tess_normal(normal):
    for contours in ([SQUARE], [CONCAVE], [STAR], [SQUARE, HOLE]):
        for rule in (G.GLU_TESS_WINDING_ODD, G.GLU_TESS_WINDING_POSITIVE):
            check(polygon(contours, rule, normal))
            check(polygon([rotate3d(c) for c in contours], rule, normal))


@needs_libglu
@pytest.mark.parametrize('contours', [
    [[(0, 0), (1, 1), (2, 2), (3, 3)]],                 # collinear
    [[(1, 1), (1, 1), (1, 1)]],                          # one point repeated
    [[(0, 0), (2, 0), (2, 0), (2, 2), (0, 2), (0, 0)]],   # repeated points
    [[(0, 0), (2, 0), (1, 0)]],                          # zero area
    [[(0, 0), (2, 0)]], [[(3, 3)]], [[]], [],           # too few vertices
    [[(0, 0), (4, 0), (4, 4), (2, 0), (0, 4)]],          # touches its own edge
    [[(0, 0), (4, 0), (2, 0), (4, 4), (0, 4)]],
    [[(0, 0), (2, 0), (2, 2), (0, 2)], [(0, 0), (2, 0)]],  # degenerate second contour
    [[(0, 0), (0, 0, 1), (0, 0, 2)]],                     # collinear along z
])
def test_degenerate_input(contours):
    for rule in RULES:
        check(polygon(contours, rule))
        check(polygon([rotate3d(c) for c in contours], rule))
        check(polygon(contours, rule, boundary=True))


@needs_libglu
def test_large_single_contour_leaves_the_cache():
    # 100 vertices stay in the render cache; the 101st moves them into the mesh
    for n in (99, 100, 101, 150):
        pts = [(math.cos(2 * math.pi * k / n) * 10, math.sin(2 * math.pi * k / n) * 10)
               for k in range(n)]
        check(polygon([pts]))
        check(polygon([pts[::2] + pts[1::2]]))   # star-like: many intersections


@needs_libglu
@pytest.mark.parametrize('scale', [1e151, 1e149, 1e-300, 3.5e-323])
def test_coordinate_extremes(scale):
    # near and past GLU_TESS_MAX_COORD (clamped, with GLU_TESS_COORD_TOO_LARGE), and tiny
    # or subnormal coordinates
    rng = random.Random(int(math.log10(scale)))
    for _ in range(15):
        contours = [[(rng.uniform(-1, 1) * scale, rng.uniform(-1, 1) * scale)
                     for _ in range(rng.randint(3, 8))] for _ in range(rng.randint(1, 3))]
        check(polygon(contours, rng.choice(RULES)))


@needs_libglu
def test_tolerance_property_and_get():
    script = [('get', G.GLU_TESS_TOLERANCE), ('get', G.GLU_TESS_WINDING_RULE),
              ('get', G.GLU_TESS_BOUNDARY_ONLY), ('get', 12345),
              ('property', G.GLU_TESS_TOLERANCE, 0.5), ('get', G.GLU_TESS_TOLERANCE),
              ('property', G.GLU_TESS_TOLERANCE, 1.5), ('property', G.GLU_TESS_TOLERANCE, -0.1),
              ('get', G.GLU_TESS_TOLERANCE), ('property', G.GLU_TESS_TOLERANCE, float('nan')),
              ('property', G.GLU_TESS_TOLERANCE, 0.25)]
    script += polygon([STAR], G.GLU_TESS_WINDING_NONZERO)
    script += [('get', G.GLU_TESS_TOLERANCE), ('get', G.GLU_TESS_WINDING_RULE)]
    check(script)


@needs_libglu
def test_property_errors():
    script = [('property', 99999, 1.0),
              ('property', G.GLU_TESS_WINDING_RULE, G.GLU_TESS_WINDING_ODD + 0.5),
              ('property', G.GLU_TESS_WINDING_RULE, -1.0),
              ('property', G.GLU_TESS_WINDING_RULE, 2.0 ** 32 + G.GLU_TESS_WINDING_ODD),
              ('property', G.GLU_TESS_WINDING_RULE, float('inf')),
              ('property', G.GLU_TESS_WINDING_RULE, float('nan')),
              ('get', G.GLU_TESS_BOUNDARY_ONLY), ('get', G.GLU_TESS_WINDING_RULE),
              # an integral value that is no rule falls through to GLU_TESS_BOUNDARY_ONLY
              ('property', G.GLU_TESS_WINDING_RULE, 5.0), ('get', G.GLU_TESS_BOUNDARY_ONLY),
              ('property', G.GLU_TESS_WINDING_RULE, 0.0), ('get', G.GLU_TESS_BOUNDARY_ONLY),
              ('property', G.GLU_TESS_BOUNDARY_ONLY, 2.0), ('get', G.GLU_TESS_BOUNDARY_ONLY),
              ('property', G.GLU_TESS_BOUNDARY_ONLY, 0.0), ('get', G.GLU_TESS_BOUNDARY_ONLY),
              ('property', G.GLU_TESS_WINDING_RULE, float(G.GLU_TESS_WINDING_NEGATIVE)),
              ('get', G.GLU_TESS_WINDING_RULE)]
    log = check(script)
    assert ('error', G.GLU_INVALID_ENUM, None) in log and ('error', G.GLU_INVALID_VALUE, None) in log


@needs_libglu
@pytest.mark.parametrize('callbacks', ['data', 'plain'])
def test_missing_combine_callback(callbacks):
    for contours in ([STAR], [[(0, 0), (2, 2), (2, 0), (0, 2)]], [SQUARE, SQUARE],
                     [[(0, 0), (2, 0), (2, 0), (2, 2), (0, 2)]]):
        check(polygon(contours, G.GLU_TESS_WINDING_ODD), combine=False, callbacks=callbacks)
        check(polygon(contours, G.GLU_TESS_WINDING_ODD), combine=False, edge_flag=True)
    log = check(polygon([STAR]), combine=False, callbacks=callbacks)
    assert log[0][:2] == ('error', G.GLU_TESS_NEED_COMBINE_CALLBACK) and len(log) == 1


@needs_libglu
def test_combine_returning_null():
    # a C combine that leaves outData NULL: a needed vertex is a fatal error, a merged
    # duplicate keeps the first vertex's data.  (A Python combine under PyOpenGL always
    # returns a non-NULL handle, even for None; ours then fails only when it raises.)
    class Fails(Exception):
        pass
    for contours in ([STAR], [[(0, 0), (2, 0), (2, 0), (2, 2), (0, 2)]], [SQUARE, SQUARE]):
        expected = [e[:4] + (None,) + e[5:] if e[0] == 'combine' else e
                    for e in run_libglu(polygon(contours), combine_result=False)]
        tess = G.gluNewTess()
        log = []
        G.gluTessCallback(tess, G.GLU_TESS_BEGIN_DATA, lambda ty, p: log.append(('begin', ty, 'P')))
        G.gluTessCallback(tess, G.GLU_TESS_VERTEX_DATA, lambda v, p: log.append(('vertex', v, 'P')))
        G.gluTessCallback(tess, G.GLU_TESS_END_DATA, lambda p: log.append(('end', 'P')))
        G.gluTessCallback(tess, G.GLU_TESS_ERROR_DATA, lambda e, p: log.append(('error', e, 'P')))

        def combine(c, d, w, p):
            log.append(('combine', tuple(_bits(x) for x in c), tuple(d),
                        tuple(_bits(x) for x in w), None, 'P'))
            raise Fails()
        G.gluTessCallback(tess, G.GLU_TESS_COMBINE_DATA, combine)
        T_report, T._report = T._report, lambda fn: None
        try:
            G.gluTessBeginPolygon(tess, 'poly')
            n = 0
            for contour in contours:
                G.gluTessBeginContour(tess)
                for p in contour:
                    G.gluTessVertex(tess, (p[0], p[1], 0.0), n)
                    n += 1
                G.gluTessEndContour(tess)
            G.gluTessEndPolygon(tess)
        finally:
            T._report = T_report
        assert log == expected


@needs_libglu
@pytest.mark.parametrize('script', [
    [('begin_contour',), ('vertex', (0, 0, 0), 0), ('vertex', (1, 0, 0), 1),
     ('vertex', (0, 1, 0), 2), ('end_polygon',)],
    [('vertex', (0, 0, 0), 0), ('vertex', (1, 0, 0), 1), ('vertex', (0, 1, 0), 2),
     ('end_contour',), ('end_polygon',)],
    [('begin_polygon',), ('vertex', (0, 0, 0), 0), ('vertex', (1, 0, 0), 1),
     ('vertex', (0, 1, 0), 2), ('end_polygon',)],
    [('begin_polygon',), ('begin_contour',), ('vertex', (0, 0, 0), 0),
     ('vertex', (1, 0, 0), 1), ('vertex', (0, 1, 0), 2), ('begin_polygon',),
     ('vertex', (0, 0, 0), 3), ('vertex', (2, 0, 0), 4), ('vertex', (0, 2, 0), 5),
     ('end_polygon',)],
    [('end_contour',), ('end_polygon',), ('end_polygon',), ('begin_contour',),
     ('begin_contour',), ('end_contour',), ('end_contour',), ('delete',)],
    [('begin_polygon',), ('begin_contour',), ('vertex', (0, 0, 0), 0), ('delete',)],
    [('begin_polygon',), ('begin_contour',), ('vertex', (0, 0, 0), 0),
     ('vertex', (1, 0, 0), 1), ('vertex', (0, 1, 0), 2), ('end_contour',),
     ('begin_contour',), ('vertex', (0.2, 0.2, 0), 3), ('vertex', (0.5, 0.2, 0), 4),
     ('vertex', (0.2, 0.5, 0), 5), ('delete',)],
    [('begin_polygon',), ('begin_contour',), ('vertex', (0, 0, 0), 0),
     ('vertex', (1e151, 0, 0), 1), ('vertex', (0, -1e200, 0), 2), ('end_contour',),
     ('end_polygon',)],
], ids=['no-begin-polygon', 'no-begins', 'no-begin-contour', 'nested-begin-polygon',
        'ends-without-begins', 'delete-in-contour', 'delete-in-polygon', 'coord-too-large'])
def test_state_machine_errors(script):
    check(script)
    check(script, callbacks='plain')


@needs_libglu
def test_obsolete_api():
    script = [('old_begin',)] + [('vertex', p + (0.0,), i) for i, p in enumerate(SQUARE)]
    script += [('next_contour',)] + [('vertex', p + (0.0,), 10 + i) for i, p in enumerate(HOLE)]
    script += [('next_contour',), ('next_contour',)]
    script += [('vertex', (float(x), float(y), 0.0), 20 + i) for i, (x, y) in enumerate(STAR)]
    script += [('old_end',)]
    for callbacks in ('data', 'plain'):
        check(script, callbacks=callbacks)
        check([('old_begin',)] + [('vertex', p + (0.0,), i) for i, p in enumerate(CONCAVE)]
              + [('old_end',)], callbacks=callbacks)


# ---------------------------------------------------------------- random polygons

def random_polygon(rng):
    kind = rng.random()
    contours = []
    for _ in range(rng.choice([1, 1, 1, 2, 2, 3, 4])):
        n = rng.randint(3, 12)
        if kind < 0.4:       # small grid: many coincident and collinear vertices
            g = rng.choice([2, 3, 4])
            pts = [(rng.randint(0, g), rng.randint(0, g)) for _ in range(n)]
        elif kind < 0.6:     # star-ish around a centre, sometimes with repeats
            cx, cy = rng.uniform(-2, 2), rng.uniform(-2, 2)
            pts = []
            for k in range(n):
                a = 2 * math.pi * k * rng.choice([1, 2, 3]) / n
                r = rng.uniform(0.5, 3)
                pts.append((cx + r * math.cos(a), cy + r * math.sin(a)))
                if rng.random() < 0.1:
                    pts.append(pts[-1])
        else:                # arbitrary doubles
            pts = [(rng.uniform(-5, 5), rng.uniform(-5, 5)) for _ in range(n)]
        contours.append(pts)
    if rng.random() < 0.3:
        contours = [rotate3d(c, rng.uniform(-3, 3), rng.uniform(-3, 3)) for c in contours]
    rule = rng.choice(RULES)
    normal = None
    r = rng.random()
    if r < 0.15:
        normal = (0.0, 0.0, rng.choice([1.0, -1.0]))
    elif r < 0.25:
        normal = (rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))
    return polygon(contours, rule, normal, boundary=rng.random() < 0.2)


@needs_libglu
@pytest.mark.parametrize('seed', range(10))
def test_random_polygons(seed):
    rng = random.Random(seed)
    for _ in range(40):
        script = random_polygon(rng)
        check(script, edge_flag=rng.random() < 0.2)


@needs_libglu
def test_random_polygons_hypothesis():
    hypothesis = pytest.importorskip('hypothesis')
    st = hypothesis.strategies
    coord = st.integers(-3, 3) | st.floats(-4, 4, allow_nan=False, width=32)
    contour = st.lists(st.tuples(coord, coord), min_size=0, max_size=9)

    @hypothesis.settings(max_examples=150, deadline=None, derandomize=True)
    @hypothesis.given(st.lists(contour, min_size=1, max_size=3), st.sampled_from(RULES),
                      st.booleans())
    def run(contours, rule, boundary):
        check(polygon(contours, rule, boundary=boundary))
    run()


# ---------------------------------------------------------------- PyOpenGL's conventions

def test_pyopengl_conventions():
    tess = G.gluNewTess()
    log = []
    G.gluTessCallback(tess, G.GLU_TESS_VERTEX, log.append)
    G.gluTessCallback(tess, G.GLU_TESS_BEGIN, lambda ty: log.append(('begin', ty)))
    G.gluTessCallback(tess, G.GLU_TESS_END, lambda: log.append('end'))
    G.gluTessBeginPolygon(tess, None)
    G.gluTessBeginContour(tess)
    G.gluTessVertex(tess, [0, 0, 0])                      # no data: the callback gets None
    G.gluTessVertex(tess, (1, 0, 0), 'b')
    import numpy as np
    G.gluTessVertex(tess, np.array([0, 1, 0], dtype=np.float32), 'c')
    G.gluTessEndContour(tess)
    G.gluTessEndPolygon(tess)
    assert log == [('begin', T.GL_TRIANGLES), None, 'b', 'c', 'end']
    with pytest.raises(ValueError):
        G.gluTessVertex(tess, (1, 2), 'x')
    with pytest.raises(ValueError):
        G.gluTessCallback(tess, 12345, print)
    with pytest.raises(TypeError):
        G.gluTessCallback(tess, G.GLU_TESS_BEGIN, None)
    with pytest.raises(TypeError):
        G.gluTessCallback(tess, G.GLU_TESS_VERTEX_DATA, 5)
    assert G.gluGetTessProperty(tess, G.GLU_TESS_WINDING_RULE) == float(G.GLU_TESS_WINDING_ODD)
    import ctypes as c
    out = c.c_double()
    assert G.gluGetTessProperty(tess, G.GLU_TESS_WINDING_RULE, out) is None
    assert out.value == float(G.GLU_TESS_WINDING_ODD)
    G.gluDeleteTess(tess)
    assert G.GLUtesselator is G.GLUtesselatorObj


def test_vertex_data_callback_without_polygon_data():
    # gluBeginPolygon passes NULL polygon data: PyOpenGL then calls VERTEX_DATA with one
    # argument, and BEGIN_DATA / END_DATA with None
    tess = G.gluNewTess()
    log = []
    G.gluTessCallback(tess, G.GLU_TESS_VERTEX_DATA, lambda *a: log.append(a))
    G.gluTessCallback(tess, G.GLU_TESS_BEGIN_DATA, lambda *a: log.append(a))
    G.gluBeginPolygon(tess)
    for i, p in enumerate([(0, 0, 0), (1, 0, 0), (0, 1, 0)]):
        G.gluTessVertex(tess, p, i)
    G.gluEndPolygon(tess)
    G.gluTessBeginPolygon(tess, None)
    G.gluTessBeginContour(tess)
    for i, p in enumerate([(0, 0, 0), (1, 0, 0), (0, 1, 0)]):
        G.gluTessVertex(tess, p, i)
    G.gluTessEndContour(tess)
    G.gluTessEndPolygon(tess)
    assert log == [(4, None), (0,), (1,), (2,), (4, None), (0, None), (1, None), (2, None)]


def test_callback_exceptions_are_printed_and_ignored(capsys):
    tess = G.gluNewTess()
    seen = []

    def bad_vertex(v):
        seen.append(v)
        raise RuntimeError('boom')
    G.gluTessCallback(tess, G.GLU_TESS_VERTEX, bad_vertex)
    G.gluTessCallback(tess, G.GLU_TESS_END, lambda: seen.append('end'))
    G.gluBeginPolygon(tess)
    for i, p in enumerate(SQUARE):
        G.gluTessVertex(tess, (p[0], p[1], 0), i)
    G.gluEndPolygon(tess)
    assert seen == [0, 1, 2, 3, 'end']
    assert 'boom' in capsys.readouterr().err
    # sys.exit() in an error callback does not end the program under PyOpenGL either
    G.gluTessCallback(tess, G.GLU_TESS_ERROR, lambda code: sys.exit(1))
    G.gluTessEndPolygon(tess)
    assert 'SystemExit' in capsys.readouterr().err


def test_gl_functions_as_callbacks():
    """Lecture code passes glBegin / glVertex3dv / glEnd themselves; a rectangle with a
    triangular hole, compiled into a display list, drawn into a pyfixedgl context."""
    import pyfixedgl
    from pyfixedgl import GL
    pyfixedgl.Context(64, 64)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, 250, 0, 250, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glClearColor(0, 0, 0, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glColor3f(1, 1, 1)
    tess = G.gluNewTess()
    G.gluTessCallback(tess, G.GLU_TESS_BEGIN, GL.glBegin)
    G.gluTessCallback(tess, G.GLU_TESS_VERTEX, GL.glVertex3dv)
    G.gluTessCallback(tess, G.GLU_TESS_END, GL.glEnd)
    GL.glNewList(1, GL.GL_COMPILE)
    G.gluTessBeginPolygon(tess, None)
    for contour in (RECT, TRI):
        G.gluTessBeginContour(tess)
        for p in contour:
            v = (float(p[0]), float(p[1]), 0.0)
            G.gluTessVertex(tess, v, v)
        G.gluTessEndContour(tess)
    G.gluTessEndPolygon(tess)
    GL.glEndList()
    GL.glCallList(1)
    assert GL.glGetError() == GL.GL_NO_ERROR
    pixels = GL.glReadPixels(0, 0, 64, 64, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
    import numpy as np
    img = np.frombuffer(bytes(pixels), dtype=np.uint8).reshape(64, 64, 3)
    scale = 64 / 250
    inside = img[int(60 * scale), int(60 * scale)]
    hole = img[int(110 * scale), int(125 * scale)]
    outside = img[int(20 * scale), int(20 * scale)]
    assert tuple(inside) == (255, 255, 255) and tuple(hole) == (0, 0, 0) == tuple(outside)


def test_exports():
    import pyfixedgl.GLU
    for name in T.__all__:
        assert getattr(pyfixedgl.GLU, name) is getattr(T, name)
    for name in ('GLU_TESS_ERROR7', 'GLU_TESS_ERROR8', 'GLU_TESS_MISSING_BEGIN_POLYGON',
                 'GLU_TESS_NEED_COMBINE_CALLBACK', 'GLU_TESS_WINDING_ABS_GEQ_TWO',
                 'GLU_TESS_MAX_COORD', 'GLU_BEGIN', 'GLU_EDGE_FLAG', 'GLU_UNKNOWN'):
        assert hasattr(pyfixedgl.GLU, name), name


@needs_libglu
def test_error_strings_match_libglu():
    _LIB.gluErrorString.restype = ctypes.c_char_p
    _LIB.gluErrorString.argtypes = [ctypes.c_uint]
    for code in list(range(G.GLU_TESS_ERROR1 - 1, G.GLU_TESS_ERROR8 + 2)) + [
            G.GLU_INVALID_ENUM, G.GLU_INVALID_VALUE]:
        assert G.gluErrorString(code) == _LIB.gluErrorString(code), code
