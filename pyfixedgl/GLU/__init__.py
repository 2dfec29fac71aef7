"""pyfixedgl.GLU: libGLU 9.0's matrix helpers, quadrics, NURBS, polygon tessellator,
gluScaleImage and 1D / 2D mipmap builders (every type libGLU takes), the 3D ones
(mipmap3d.py: every type but the packed ones).

Drop-in for PyOpenGL's ``OpenGL.GLU`` (same names, constants and return types).  Every
drawing or matrix function takes an optional ``gl=`` namespace (default ``pyfixedgl.GL``);
the tessellator draws only through the callbacks it is given (tess.py).
"""
from ._constants import *                       # noqa: F401,F403
from ._constants import GLU_VERSION, GLU_EXTENSIONS
from .projection import *                       # noqa: F401,F403
from .quadrics import *                         # noqa: F401,F403
from .nurbs import *                            # noqa: F401,F403
from .tess import *                             # noqa: F401,F403
from .mipmap import *                           # noqa: F401,F403
from .mipmap3d import *                         # noqa: F401,F403
from .images import *                           # noqa: F401,F403
from . import _constants, projection, quadrics

# gluErrorString's table (libGLU's error.c and glue.c).
_GL_ERRORS = {
    0: b'no error', 0x0500: b'invalid enumerant', 0x0501: b'invalid value',
    0x0502: b'invalid operation', 0x0503: b'stack overflow', 0x0504: b'stack underflow',
    0x0505: b'out of memory', 0x8031: b'table too large',
    0x0506: b'invalid framebuffer operation',
    100900: b'invalid enumerant', 100901: b'invalid value', 100902: b'out of memory',
    100903: b'incompatible gl version', 100904: b'invalid operation',
}
_NURBS_ERRORS = (
    b'spline order un-supported', b'too few knots', b'valid knot range is empty',
    b'decreasing knot sequence knot', b'knot multiplicity greater than order of spline',
    b'gluEndCurve() must follow gluBeginCurve()', b'gluBeginCurve() must precede gluEndCurve()',
    b'missing or extra geometric data', b"can't draw piecewise linear trimming curves",
    b'missing or extra domain data', b'missing or extra domain data',
    b'gluEndTrim() must precede gluEndSurface()', b'gluBeginSurface() must precede gluEndSurface()',
    b'curve of improper type passed as trim curve', b'gluBeginSurface() must precede gluBeginTrim()',
    b'gluEndTrim() must follow gluBeginTrim()', b'gluBeginTrim() must precede gluEndTrim()',
    b'invalid or missing trim curve', b'gluBeginTrim() must precede gluPwlCurve()',
    b'piecewise linear trimming curve referenced twice',
    b'piecewise linear trimming curve and nurbs curve mixed', b'improper usage of trim data type',
    b'nurbs curve referenced twice', b'nurbs curve and piecewise linear trimming curve mixed',
    b'nurbs surface referenced twice', b'invalid property',
    b'gluEndSurface() must follow gluBeginSurface()', b'intersecting or misoriented trim curves',
    b'intersecting trim curves', b'UNUSED', b'unconnected trim curves', b'unknown knot error',
    b'negative vertex count encountered', b'negative byte-stride encounteed',
    b'unknown type descriptor', b'null control point reference',
    b'duplicate point on piecewise linear trimming curve',
)
_TESS_ERRORS = (
    b'gluTessBeginPolygon() must precede a gluTessEndPolygon()',
    b'gluTessBeginContour() must precede a gluTessEndContour()',
    b'gluTessEndPolygon() must follow a gluTessBeginPolygon()',
    b'gluTessEndContour() must follow a gluTessBeginContour()',
    b'a coordinate is too large', b'need combine callback',
)


def gluErrorString(errCode):
    """bytes, or None for an unknown code (as PyOpenGL returns for NULL)."""
    code = int(errCode)
    if code in _GL_ERRORS:
        return _GL_ERRORS[code]
    if _constants.GLU_NURBS_ERROR1 <= code <= _constants.GLU_NURBS_ERROR37:
        return _NURBS_ERRORS[code - _constants.GLU_NURBS_ERROR1]
    if _constants.GLU_TESS_ERROR1 <= code <= _constants.GLU_TESS_ERROR6:
        return _TESS_ERRORS[code - _constants.GLU_TESS_ERROR1]
    return None


def gluGetString(name):
    if name == GLU_VERSION:
        return b'1.3'
    if name == GLU_EXTENSIONS:
        return b'GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess '
    return None


def gluCheckExtension(extName, extString):
    if extString is None:
        return False
    name = extName.encode() if isinstance(extName, str) else bytes(extName)
    text = extString.encode() if isinstance(extString, str) else bytes(extString)
    return name in text.split()
