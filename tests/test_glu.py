"""GLU against real libGLU 9.0 on Mesa: quadrics pixel- and depth-identical,
matrices bit-identical, gluProject/gluUnProject results bit-identical.

Expected values come from libGLU at test time (tests/_glut_reference.py runs
both in one GLX context under Xvfb)."""
import itertools

import pytest

import pyfixedgl.GLU as G
from _glut_reference import pyfixedgl_gl_or_skip, run_cases, xvfb_server  # noqa: F401

GL_MODELVIEW, GL_PROJECTION = 0x1700, 0x1701
NORMALS = {'smooth': G.GLU_SMOOTH, 'flat': G.GLU_FLAT, 'none': G.GLU_NONE}
ORIENT = {'out': G.GLU_OUTSIDE, 'in': G.GLU_INSIDE}
STYLES = {'fill': G.GLU_FILL, 'line': G.GLU_LINE, 'silhouette': G.GLU_SILHOUETTE,
          'point': G.GLU_POINT}
QUADRICS = [
    ('gluSphere', (1.0, 16, 12)), ('gluSphere', (0.8, 5, 3)), ('gluSphere', (1.1, 3, 1)),
    ('gluCylinder', (0.9, 0.4, 1.6, 11, 3)), ('gluCylinder', (0.5, 0.5, 1.0, 4, 1)),
    ('gluCylinder', (0.0, 1.0, 1.2, 7, 2)),
    ('gluDisk', (0.0, 1.2, 12, 3)), ('gluDisk', (0.4, 1.0, 7, 2)), ('gluDisk', (1.0, 1.0, 9, 2)),
    ('gluPartialDisk', (0.3, 1.2, 10, 3, 30.0, 200.0)),
    ('gluPartialDisk', (0.0, 1.0, 6, 2, 45.0, -120.0)),
    ('gluPartialDisk', (0.2, 1.1, 8, 1, 10.0, 360.0)),
]

# libGLU reads never-written table entries here (undefined output; see quadrics.py)
def _undefined(name, normals, style, args):
    if name in ('gluSphere', 'gluCylinder') and normals == 'flat' and style in ('point', 'silhouette'):
        return True
    return name == 'gluSphere' and normals == 'smooth' and style == 'fill' and args[2] > args[1]


def _degenerate(name, style, args):
    """Zero-area fills: libGLU draws them, nothing shows (checked equal anyway)."""
    return style == 'fill' and ((name == 'gluSphere' and args[2] == 1)
                                or (name == 'gluDisk' and args[0] == args[1]))


CASES, UNDEFINED, DEGENERATE = [], set(), set()
for (name, args), n, o, s, t in itertools.product(QUADRICS, NORMALS, ORIENT, STYLES, (0, 1)):
    cid = '%s%r %s/%s/%s%s' % (name, args, n, o, s, '/tex' if t else '')
    CASES.append(['draw', cid, 'glu', name, list(args),
                  [NORMALS[n], ORIENT[o], STYLES[s], t], bool(t)])
    if _undefined(name, n, s, args):
        UNDEFINED.add(cid)
    if _degenerate(name, s, args):
        DEGENERATE.add(cid)

MATRIX_CASES = [
    (GL_PROJECTION, 'gluPerspective', (45.0, 1.3333, 0.1, 100.0)),
    (GL_PROJECTION, 'gluPerspective', (60.0, 1.0, 1.0, 20.0)),
    (GL_PROJECTION, 'gluPerspective', (33.3, 0.71, 0.37, 1234.5)),
    (GL_MODELVIEW, 'gluPerspective', (90.0, 2.0, 2.0, 3.0)),
    (GL_MODELVIEW, 'gluLookAt', (0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)),
    (GL_MODELVIEW, 'gluLookAt', (3.1, 2.2, -4.7, 0.3, -0.1, 0.2, 0.1, 1.0, 0.3)),
    (GL_MODELVIEW, 'gluLookAt', (1e-3, 7.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)),
    (GL_MODELVIEW, 'gluLookAt', (1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1.0, 0.0)),
    (GL_PROJECTION, 'gluOrtho2D', (-1.5, 2.5, -0.7, 3.3)),
    (GL_PROJECTION, 'gluOrtho2D', (0.0, 640.0, 0.0, 480.0)),
    (GL_PROJECTION, 'gluPickMatrix', (100.3, 80.6, 5.0, 7.0, [0, 0, 160, 160])),
    (GL_PROJECTION, 'gluPickMatrix', (10.0, 20.0, 3.0, 3.0, [5, 7, 300, 200])),
]
CASES += [['matrix', '%s%r@%x' % (name, args, mode), mode, name, list(args)]
          for mode, name, args in MATRIX_CASES]

_M = [0.9, 0.1, -0.3, 0.0, -0.2, 0.8, 0.4, 0.0, 0.31, -0.42, 0.77, 0.0, 0.5, -1.25, -6.1, 1.0]
_P = [1.81, 0.0, 0.0, 0.0, 0.0, 2.41, 0.0, 0.0, 0.013, -0.02, -1.002, -1.0, 0.0, 0.0, -0.2002, 0.0]
_V = [3, 5, 640, 480]
CALL_CASES = [
    ('gluProject', (0.3, -0.7, 1.1, _M, _P, _V)), ('gluProject', (1e5, 2.0, -3.0, _M, _P, _V)),
    ('gluProject', (1.0, 1.0, 1.0, _M, [0.0] * 16, _V)),
    ('gluUnProject', (320.5, 240.25, 0.5, _M, _P, _V)), ('gluUnProject', (0.0, 479.0, 0.999, _M, _P, _V)),
    ('gluUnProject', (1.0, 2.0, 0.5, _M, [0.0] * 16, _V)),
    ('gluUnProject4', (320.5, 240.25, 0.5, 1.0, _M, _P, _V, 0.1, 0.9)),
    ('gluGetString', (G.GLU_VERSION,)), ('gluGetString', (G.GLU_EXTENSIONS,)),
    ('gluGetString', (12345,)),
] + [('gluErrorString', (code,)) for code in
     [0, 0x500, 0x501, 0x502, 0x503, 0x504, 0x505, 0x506, 0x8031, 0x507, 100900, 100901, 100902,
      100903, 100904, 100905] + list(range(100250, 100289)) + list(range(100150, 100158))]
CASES += [['call', '%s%r' % (name, args[:4]), name, list(args)] for name, args in CALL_CASES]


@pytest.fixture(scope='module')
def reference(xvfb_server):  # noqa: F811
    return run_cases(xvfb_server, CASES)


def _params(kind):
    out = []
    for c in CASES:
        if c[0] != kind:
            continue
        marks = [pytest.mark.xfail(reason='libGLU reads uninitialised tables here', strict=False)] \
            if c[1] in UNDEFINED else []
        out.append(pytest.param(c[1], marks=marks))
    return out


@pytest.mark.parametrize('cid', _params('draw'))
def test_quadric_matches_libglu(reference, cid):
    result = reference[cid]
    assert 'error' not in result, result.get('error')
    assert result['pixels'] > 0 or cid in DEGENERATE, 'nothing drawn'
    assert result['color_diff'] == 0 and result['depth_diff'] == 0, result


@pytest.mark.parametrize('cid', _params('matrix'))
def test_matrix_matches_libglu(reference, cid):
    result = reference[cid]
    assert 'error' not in result, result.get('error')
    assert result['equal'], result


@pytest.mark.parametrize('cid', _params('call'))
def test_call_matches_libglu(reference, cid):
    result = reference[cid]
    assert 'error' not in result, result.get('error')
    assert result['real'] == result['mine']


def test_constants_match_pyopengl():
    import OpenGL.raw.GLU as raw
    names = [n for n in dir(raw) if n.startswith('GLU_')]
    assert names
    for n in names:
        assert getattr(G, n) == getattr(raw, n), n


def test_invalid_arguments_report_through_callback():
    errors, calls = [], []

    class Rec:
        def __getattr__(self, name):
            return lambda *a: calls.append(name)
    q = G.gluNewQuadric()
    G.gluQuadricCallback(q, G.GLU_ERROR, errors.append)
    G.gluSphere(q, -1.0, 8, 8, gl=Rec())
    G.gluCylinder(q, 1.0, 1.0, 1.0, 1, 1, gl=Rec())
    G.gluDisk(q, 2.0, 1.0, 8, 1, gl=Rec())
    G.gluQuadricDrawStyle(q, 1234)
    assert errors == [G.GLU_INVALID_VALUE] * 3 + [G.GLU_INVALID_ENUM]
    assert calls == [] and q.drawStyle == G.GLU_FILL


GL_FUNCTIONS_USED = ('glBegin', 'glEnd', 'glNormal3f', 'glTexCoord2f', 'glVertex3f',
                     'glMultMatrixd', 'glMultMatrixf', 'glTranslated', 'glTranslatef', 'glScalef',
                     'glOrtho', 'glGetDoublev', 'glGetIntegerv')


def test_draws_through_pyfixedgl_if_available():
    GL = pyfixedgl_gl_or_skip(GL_FUNCTIONS_USED)
    q = G.gluNewQuadric()
    for normals, style, tex in itertools.product(NORMALS.values(), STYLES.values(), (0, 1)):
        G.gluQuadricNormals(q, normals)
        G.gluQuadricDrawStyle(q, style)
        G.gluQuadricTexture(q, tex)
        for name, args in QUADRICS:
            getattr(G, name)(q, *args)
    GL.glMatrixMode(GL.GL_PROJECTION)
    G.gluPerspective(45.0, 1.0, 0.5, 10.0)
    G.gluPickMatrix(30.0, 30.0, 4.0, 4.0, [0, 0, 64, 64])
    G.gluOrtho2D(0.0, 1.0, 0.0, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    G.gluLookAt(1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    win = G.gluProject(0.1, 0.2, 0.3)
    obj = G.gluUnProject(*win)
    assert all(abs(a - b) < 1e-3 for a, b in zip(obj, (0.1, 0.2, 0.3)))
