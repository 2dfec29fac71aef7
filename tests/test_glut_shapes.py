"""GLUT shapes against real freeglut 3.4 on Mesa: identical pixels and depth.

Expected images come from freeglut itself, drawn in the same GLX context (Xvfb)
as pyfixedgl's reimplementation drawn through PyOpenGL (tests/_glut_reference.py).
"""
from fractions import Fraction

import numpy as np
import pytest

from _glut_reference import pyfixedgl_gl_or_skip, run_cases, xvfb_server  # noqa: F401
from pyfixedgl.GLUT import shapes, teapot_data

SHAPE_CASES = [
    ('glutSolidSphere', (1.0, 16, 12)), ('glutSolidSphere', (0.7, 7, 5)),
    ('glutSolidSphere', (1.2, 3, 2)), ('glutWireSphere', (1.0, 16, 12)),
    ('glutWireSphere', (0.7, 7, 5)),
    ('glutSolidTorus', (0.3, 1.0, 12, 20)), ('glutSolidTorus', (0.5, 1.1, 5, 7)),
    ('glutWireTorus', (0.3, 1.0, 12, 20)), ('glutWireTorus', (0.5, 1.1, 5, 7)),
    ('glutSolidCone', (1.0, 2.0, 10, 4)), ('glutSolidCone', (0.8, 1.3, 5, 1)),
    ('glutWireCone', (1.0, 2.0, 10, 4)), ('glutWireCone', (0.8, 1.3, 5, 1)),
    ('glutSolidCylinder', (0.8, 1.7, 9, 3)), ('glutSolidCylinder', (1.0, 0.5, 4, 1)),
    ('glutWireCylinder', (0.8, 1.7, 9, 3)), ('glutWireCylinder', (1.0, 0.5, 4, 1)),
    ('glutSolidCube', (1.0,)), ('glutSolidCube', (1.7,)), ('glutWireCube', (1.0,)),
    ('glutWireCube', (1.3,)),
    ('glutSolidTeapot', (0.5,)), ('glutSolidTeapot', (1.0,)), ('glutWireTeapot', (1.0,)),
    ('glutWireTeapot', (0.6,)),
    ('glutSolidTeacup', (1.5,)), ('glutWireTeacup', (1.5,)),
    ('glutSolidTeaspoon', (2.0,)), ('glutWireTeaspoon', (2.0,)),
    ('glutSolidSierpinskiSponge', (3, (0.1, -0.2, 0.05), 1.3)),
    ('glutWireSierpinskiSponge', (2, (0.0, 0.0, 0.0), 1.5)),
]
for _n in ('Tetrahedron', 'Octahedron', 'Dodecahedron', 'Icosahedron', 'RhombicDodecahedron'):
    SHAPE_CASES += [('glutSolid' + _n, ()), ('glutWire' + _n, ())]
CASES = [['draw', '%s%r' % (name, args), 'glut', name, list(args), None, False]
         for name, args in SHAPE_CASES]
# textured: the solid teaset's texture coordinates
CASES += [['draw', 'textured glutSolidTeapot(1.0,)', 'glut', 'glutSolidTeapot', [1.0], None, True],
          ['draw', 'textured glutSolidTeacup(1.5,)', 'glut', 'glutSolidTeacup', [1.5], None, True]]


@pytest.fixture(scope='module')
def reference(xvfb_server):  # noqa: F811
    return run_cases(xvfb_server, CASES)


@pytest.mark.parametrize('cid', [c[1] for c in CASES])
def test_shape_matches_freeglut(reference, cid):
    result = reference[cid]
    assert 'error' not in result, result.get('error')
    assert result['pixels'] > 50, 'nothing drawn'
    assert result['color_diff'] == 0 and result['depth_diff'] == 0, result


def _exact_f32(literal):
    """float32 nearest to the decimal literal (what a C compiler makes of `1.5f`)."""
    x = Fraction(str(literal))
    f = np.float32(float(literal))
    near = (np.nextafter(f, np.float32(-np.inf)), f, np.nextafter(f, np.float32(np.inf)))
    return min(near, key=lambda c: abs(Fraction(float(c)) - x))


def test_float_literals_round_like_c():
    literals = [v for cps in (teapot_data.CONTROL_POINTS_TEAPOT, teapot_data.CONTROL_POINTS_TEACUP,
                              teapot_data.CONTROL_POINTS_TEASPOON) for p in cps for v in p]
    for table in (shapes._CUBE, shapes._DODECAHEDRON, shapes._ICOSAHEDRON, shapes._OCTAHEDRON,
                  shapes._RHOMBIC_DODECAHEDRON, shapes._TETRAHEDRON):
        literals += [v for part in table[:2] for p in part for v in p]
    for v in literals:
        assert np.float32(v) == _exact_f32(v), v


class _Recorder:
    def __init__(self):
        self.calls = []

    def __getattr__(self, name):
        return lambda *args: self.calls.append((name,) + args)


def test_call_sequence_of_solid_sphere():
    rec = _Recorder()
    shapes.glutSolidSphere(1.0, 6, 4, gl=rec)
    names = [c[0] for c in rec.calls]
    assert names == (['glEnableClientState'] * 2 + ['glVertexPointer', 'glNormalPointer']
                     + ['glDrawElements'] * 4 + ['glDisableClientState'] * 2)
    verts = rec.calls[2][4]
    assert verts.dtype == np.float32 and verts.shape == (6 * 3 + 2, 3)
    assert all(c[1] == shapes.GL_TRIANGLE_STRIP and c[2] == 14 for c in rec.calls[4:8])


def test_degenerate_arguments_draw_nothing():
    rec = _Recorder()
    shapes.glutSolidSphere(1.0, 0, 4, gl=rec)
    shapes.glutWireSphere(1.0, 5, 1, gl=rec)
    shapes.glutSolidCone(1.0, 1.0, 5, 0, gl=rec)
    shapes.glutSolidTorus(0.2, 1.0, 1, 5, gl=rec)
    shapes.glutSolidSierpinskiSponge(-1, (0, 0, 0), 1.0, gl=rec)
    assert rec.calls == []


# What the shapes call on the GL namespace (freeglut's GL 1.1 client-array path).
GL_FUNCTIONS_USED = ('glEnableClientState', 'glDisableClientState', 'glVertexPointer',
                     'glNormalPointer', 'glTexCoordPointer', 'glDrawArrays', 'glDrawElements')


def test_draws_through_pyfixedgl_if_available():
    pyfixedgl_gl_or_skip(GL_FUNCTIONS_USED)
    for name, args in SHAPE_CASES:
        getattr(shapes, name)(*args)
