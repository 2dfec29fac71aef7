"""GLU NURBS curves and surfaces, call for call as libGLU 9.0 (SGI libnurbs) draws them.

What libGLU does, and so what this module does, in GLU_NURBS_RENDERER mode:

* gluNurbsSurface/gluNurbsCurve only record; the work happens at gluEndSurface /
  gluEndCurve.  With GLU_AUTO_LOAD_MATRIX (default) the modelview, projection and
  viewport are read then (glGetFloatv/glGetIntegerv).
* The B-spline is converted to Bezier patches by knot insertion (libnurbs'
  tobezier: Boehm insertion run from the last breakpoint backwards, one
  parametric direction after the other, float arithmetic).
* Sampling: the Bezier control points are mapped by the sampling matrix (the
  combined modelview*projection, x and y scaled by half the viewport size) and
  projected; the largest first-partial "velocities" give the step sizes:
  GLU_PATH_LENGTH  step = tolerance / (2 * velocity)  (tolerance default 50 px),
  GLU_DOMAIN_DISTANCE  steps = GLU_U_STEP / GLU_V_STEP per unit parameter.
* Output for one surface: glPushAttrib(GL_EVAL_BIT), glGetIntegerv(GL_POLYGON_MODE),
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL or GL_LINE); per Bezier patch
  glMap2f + glEnable(map); then
  - domain distance (untrimmed, not GLU_OUTLINE_PATCH): glMapGrid2d + glEvalMesh2
    over the whole patch;
  - path length: the patch border is split into pieces (pwl arcs), the interior
    into a grid; triangle fans between the border and the outermost grid lines
    are drawn with glEvalCoord2f (top, bottom, left, right), the inner grid with
    glMapGrid2d + glEvalMesh2;
  then glPopAttrib and glPolygonMode(GL_FRONT, ...), glPolygonMode(GL_BACK, ...)
  with the saved modes.
* A curve: glPushAttrib(GL_EVAL_BIT); per Bezier segment glMap1f + glEnable,
  glMapGrid1f(n, u0, u1) + glEvalMesh1(GL_LINE, 0, n); glPopAttrib.

REAL is float in libnurbs, so all of this is float32 arithmetic in the same
order (numpy float32 scalars); the values that reach GL are the same floats.

Sampling: GLU_PATH_LENGTH, GLU_PARAMETRIC_ERROR, GLU_DOMAIN_DISTANCE and the
object-space methods; GLU_CULLING drops the surface, patches and curve pieces whose
control points are all outside one clip plane, as libGLU does.

GLU_NURBS_TESSELLATOR (gluNurbsProperty(GLU_NURBS_MODE, ...)): the same primitives go
to the GLU_NURBS_BEGIN/VERTEX/NORMAL/COLOR/TEXTURE_COORD/END callbacks (or their _DATA
forms, which get gluNurbsCallbackData's object) with libGLU's own float evaluation
(interface/insurfeval.cc, incurveeval.cc: Bernstein recurrence, normals from the partials
when a normal callback is set and no normal map is given, AVOID_ZERO_NORMAL).  As in
libGLU: the Bezier patches of a surface come out last first (each patch mesh is put at
the head of a list), glMapGrid/glEvalMesh2 grids become GL_QUAD_STRIPs, GLU_OUTLINE_POLYGON
gives GLU_FILL's triangles, a rational curve's vertices are not divided by w, and the
glEnable(map) calls still reach GL (a surface's inside glPushAttrib(GL_EVAL_BIT), a
curve's without: GL_MAP1_* stay enabled after gluEndCurve).  Callbacks take PyOpenGL's
arguments (3 / 4-float arrays; a raw float pointer for texture coordinates).

Sampling subdivision (Subdivider::samplingSplit): when a patch's step is below
range/GLU_U_STEP it is halved (t first, then alternating: Patchlist ORs the s flag into
both directions), its sampling/culling-space control points subdivided, up to 6
levels.  A loop side is tessellated at the first level that sees it and split by later
cuts, which draw a degenerate triangle over each split edge, in the order libGLU's Bin
lists the arcs (_CUT_ORDERS; the breakpoint splits reorder them too).

Trimming: a trim that is one counter-clockwise axis-aligned rectangle of pwl curves
and/or order-2 GLU_MAP1_TRIM_2 / _3 nurbs curves (these tessellated at Quilt::findRates'
geometric step; after Subdivider::monotonize: four arcs) is drawn by slicer.cc's
rectangle path, cut at breakpoints (also the domain's, for a trim reaching beyond it)
and by subdivision as above; patches outside it load no maps.

Trim curves of any order, GLU_MAP1_TRIM_2 or rational GLU_MAP1_TRIM_3, are tessellated
to libGLU's points (Subdivider::decompose/tessellate, ArcTessellator::tessellateNonlinear:
equal parameter steps, the count from the control points' bounding box over the geometric
step times 1/velocity, Horner over the power basis in float); checked vertex for vertex
against libGLU for trim.c's hole, a rational circle and a pwl triangle.  A trim made only
of clockwise loops (holes without an outer boundary) draws nothing and posts no error, as
in libGLU, which does stop part way: glPushAttrib(GL_EVAL_BIT) and the GL_FILL polygon
mode are left in place (no endsurf), and when the loops lie inside one Bezier patch that
patch's maps are loaded and enabled.

GLU_OUTLINE_PATCH on a one-patch surface outlines any loops, holes, circles and lone
holes too (Subdivider::outline: each loop walked backwards from its first arc in libGLU's
Bin order, a line strip per monotone arc; _outline_loops), where no loop but one
counter-clockwise rectangle touches the domain's sides.

An outer counter-clockwise loop with holes (trim.c; GLU_FILL / GLU_OUTLINE_POLYGON, a
one-patch surface that needs no sampling subdivision, no GLU_CULLING) is cut into
libGLU's monotone regions (Subdivider::findIrregularS + monosplitInS: an s cut through
every reflex local t extremum of the loops, the middle cut first, as the crossings of an
edge that several cuts split depend on it; each cut joined by pwl arcs at the t step, as
join_s does; a loop that touches a cut at a point breaks the cut's pwl arcs there, on
both sides, and a region pinched there is two; a loop's edge along a cut, such as a
square hole's side, is the piece's boundary there instead of a join).  Each region is
sliced as Slicer::slice_new does: a rectangle of four arcs (is_rect; a triangle's side
parallel to s makes some) by the rectangle path above, any other by its grid (bounding
box, the interior steps, gridWrap's accumulated values) and nurbtess's triangulation
(_nurbtess: sampleMonoPoly's connected components of grid lines, sampleCompLeft / Right
/ Top / Bot's fans between grid and trim points, monoTriangulation's reflex chains, the
u-cusp split, monoPolyPart, and on a grid of two lines sampleMonoPoly's own cases, which
see the region as arcLoopToDLineLoop's lines): the fans first (evalStream), then the
rectangle blocks as a glMapGrid2d + a glEvalMesh2 row each (evalRBArray).  The
degenerate triangles Mesa's arc_split draws over each edge a cut splits come in libGLU's
order, found by running the trim arcs through the Bin of Subdivider::split (_bins:
partition, classify_*, ccwTurn_s*, ArcSdirSorter, join_s, adopt, after the splits at the
patch's sides), which also gives the order the loops of one piece are sliced in.
Checked in GLU_NURBS_TESSELLATOR mode against libGLU: the identical callback stream for
trim.c's hole (tolerance 25 and default), a rational circle, a pwl triangle, a square
and other pwl holes (one cut three times, two holes, thin regions, two u cusps), and for
93 of the 94 (of 104) random pwl holes not flagged as below (the other retraces an
edge: libGLU posts a NURBS error and draws nothing); the pixels of trim.c's three holes
(program nurbs_trim_hole) are libGLU's.

Not reproduced (see nurb.unsupported): holes on surfaces of several patches or that need
sampling subdivision, holes that findIrregularT would cut in t (monosplitInT), other
shapes, a rectangle side on an interior breakpoint; those surfaces are drawn untrimmed
(no GL error) and ``nurb.unsupported`` names the reason: about 85-91 % of pixels then
match libGLU's (the hole is filled).  As libGLU: misplaced trim calls post NURBS errors
12, 15, 17, 18 and 19.
"""
import numpy as np

from . import _bins, _nurbtess
from ._constants import (GLU_AUTO_LOAD_MATRIX, GLU_CULLING, GLU_SAMPLING_TOLERANCE,
                         GLU_DISPLAY_MODE, GLU_PARAMETRIC_TOLERANCE, GLU_SAMPLING_METHOD,
                         GLU_U_STEP, GLU_V_STEP, GLU_NURBS_MODE, GLU_NURBS_RENDERER,
                         GLU_NURBS_TESSELLATOR, GLU_PATH_LENGTH, GLU_PARAMETRIC_ERROR,
                         GLU_DOMAIN_DISTANCE, GLU_OBJECT_PARAMETRIC_ERROR,
                         GLU_OBJECT_PATH_LENGTH, GLU_FILL, GLU_OUTLINE_POLYGON,
                         GLU_OUTLINE_PATCH, GLU_ERROR, GLU_INVALID_ENUM, GLU_INVALID_VALUE,
                         GLU_MAP1_TRIM_2, GLU_MAP1_TRIM_3, GLU_NURBS_ERROR1)

__all__ = ['GLUnurbs', 'GLUnurbsObj', 'gluNewNurbsRenderer', 'gluDeleteNurbsRenderer',
           'gluNurbsProperty', 'gluGetNurbsProperty', 'gluNurbsCallback',
           'gluNurbsCallbackData', 'gluNurbsCallbackDataEXT', 'gluLoadSamplingMatrices',
           'gluBeginSurface', 'gluEndSurface', 'gluNurbsSurface', 'gluBeginCurve',
           'gluEndCurve', 'gluNurbsCurve', 'gluBeginTrim', 'gluEndTrim', 'gluPwlCurve']

f32 = np.float32
ZERO32, ONE32 = f32(0.0), f32(1.0)

# GL enums used here
GL_LINE_STRIP, GL_TRIANGLE_FAN, GL_QUAD_STRIP = 0x0003, 0x0006, 0x0008
GL_FRONT, GL_BACK, GL_FRONT_AND_BACK = 0x0404, 0x0405, 0x0408
GL_LINE, GL_FILL = 0x1B01, 0x1B02
GL_EVAL_BIT = 0x00010000
GL_POLYGON_MODE, GL_VIEWPORT = 0x0B40, 0x0BA2
GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX = 0x0BA6, 0x0BA7
GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4 = 0x0D97, 0x0D98
GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4 = 0x0DB7, 0x0DB8
# map type -> (rational, ncoords), glrenderer.cc's defineMap table
_MAPS = {
    0x0DB2: (0, 3), 0x0D92: (0, 3),                 # MAP2/MAP1_NORMAL
    0x0DB3: (0, 1), 0x0D93: (0, 1),                 # TEXTURE_COORD_1
    0x0DB4: (0, 2), 0x0D94: (0, 2),                 # TEXTURE_COORD_2
    0x0DB5: (0, 3), 0x0D95: (0, 3),                 # TEXTURE_COORD_3
    0x0DB6: (1, 4), 0x0D96: (1, 4),                 # TEXTURE_COORD_4
    0x0DB8: (1, 4), 0x0D98: (1, 4),                 # VERTEX_4
    0x0DB7: (0, 3), 0x0D97: (0, 3),                 # VERTEX_3
    0x0DB0: (0, 4), 0x0D90: (0, 4),                 # COLOR_4
    0x0DB1: (0, 1), 0x0D91: (0, 1),                 # INDEX
}
_SAMPLED = (GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4)
MAXORDER = 24
KNOT_TOLERANCE = 1.0e-5
MAX_SUBDIVISIONS = 6


def _namespace(gl):
    if gl is None:
        from pyfixedgl import GL as gl
    return gl


# ----------------------------------------------------------------------------- state
class GLUnurbs:
    """A NURBS renderer: properties, matrices, and what Begin/End has recorded."""

    def __init__(self):
        self.display = GLU_FILL
        self.autoload = True
        self.culling = False
        self.sampling = GLU_PATH_LENGTH
        self.domain_distance = False       # sticky: libGLU never clears it again
        self.tolerance = f32(50.0)
        self.parametric_tolerance = f32(0.5)
        self.s_steps = f32(100.0)
        self.t_steps = f32(100.0)
        self.mode = GLU_NURBS_RENDERER
        self.smat = np.eye(4, dtype=f32)
        self.cmat = np.eye(4, dtype=f32)
        self.error_callback = None
        self.callbacks = {}
        self.user_data = None
        self.unsupported = None
        self._surface = None
        self._curve = None
        self._trim = None
        self._loops = []

    def _error(self, code):
        if self.error_callback is not None:
            self.error_callback(code)

    def _nurbs_error(self, n):
        self._error(GLU_NURBS_ERROR1 - 1 + n)

    def _unsupported(self, why):
        self.unsupported = why

    def _callback(self, which, data_which, *args):
        """glsurfeval.cc / glcurveval.cc *CallBack: the _DATA form if set (with the user
        data), else the plain one, else nothing."""
        fn = self.callbacks.get(data_which)
        if fn is not None:
            return fn(*args, self.user_data)
        fn = self.callbacks.get(which)
        if fn is not None:
            return fn(*args)
        return None

    def ptrAsArray(self, ptr, length, type=None):
        """PyOpenGL's GLUStruct.ptrAsArray: copy ``length`` floats from the raw pointer a
        GLU_NURBS_TEXTURE_COORD callback receives."""
        out = type.zeros((length,)) if type is not None else np.zeros(length, f32)
        for i in range(length):
            out[i] = ptr[i]
        return out


GLUnurbsObj = GLUnurbs


def gluNewNurbsRenderer():
    return GLUnurbs()


def gluDeleteNurbsRenderer(nurb):
    pass


# GLU_NURBS_BEGIN ... GLU_NURBS_END_DATA: the GLU_NURBS_TESSELLATOR callbacks
# (glinterface.cc gluNurbsCallback hands them to both evaluators' putCallBack)
_TESS_CALLBACKS = tuple(range(100164, 100176))


def gluNurbsCallback(nurb, which, function=None):
    """PyOpenGL's convention (GLU/glunurbs.py): GLU_NURBS_BEGIN gets the primitive type,
    VERTEX / NORMAL a 3-float array, COLOR a 4-float array, TEXTURE_COORD a raw float
    pointer (ctypes, index it), END nothing; the _DATA forms get the object given to
    gluNurbsCallbackData last (None if none).  A ``which`` PyOpenGL has no callback type
    for raises ValueError there, before libGLU sees it."""
    which = int(which)
    if which == GLU_ERROR:
        nurb.error_callback = function
    elif which in _TESS_CALLBACKS:
        nurb.callbacks[which] = function
    else:
        raise ValueError("Don't have a registered callback type for %r" % (which,))


def gluNurbsCallbackData(nurb, userData):
    nurb.user_data = userData


gluNurbsCallbackDataEXT = gluNurbsCallbackData


def gluNurbsProperty(nurb, property, value):
    value = float(value)
    if property == GLU_AUTO_LOAD_MATRIX:
        nurb.autoload = value != 0.0
    elif property == GLU_CULLING:
        nurb.culling = value != 0.0
    elif property == GLU_SAMPLING_METHOD:
        if value == GLU_PATH_LENGTH or value == GLU_PARAMETRIC_ERROR:
            nurb.sampling = int(value)
        elif value == GLU_DOMAIN_DISTANCE:
            nurb.sampling = GLU_DOMAIN_DISTANCE
            nurb.domain_distance = True
        elif value in (GLU_OBJECT_PARAMETRIC_ERROR, GLU_OBJECT_PATH_LENGTH):
            nurb.sampling = int(value)
            nurb.autoload = False
            nurb.smat = np.eye(4, dtype=f32)
        else:
            nurb._error(GLU_INVALID_VALUE)
    elif property == GLU_SAMPLING_TOLERANCE:
        nurb.tolerance = f32(value)
    elif property == GLU_PARAMETRIC_TOLERANCE:
        nurb.parametric_tolerance = f32(value)
    elif property == GLU_DISPLAY_MODE:
        if value in (GLU_FILL, GLU_OUTLINE_POLYGON, GLU_OUTLINE_PATCH):
            nurb.display = int(value)
        else:
            nurb._error(GLU_INVALID_VALUE)
    elif property == GLU_U_STEP:
        nurb.s_steps = f32(value)
    elif property == GLU_V_STEP:
        nurb.t_steps = f32(value)
    elif property == GLU_NURBS_MODE:
        if value == GLU_NURBS_RENDERER or value == GLU_NURBS_TESSELLATOR:
            nurb.mode = int(value)
        else:
            nurb._error(GLU_INVALID_ENUM)
    else:
        nurb._error(GLU_INVALID_ENUM)


def gluGetNurbsProperty(nurb, property, data=None):
    table = {
        GLU_AUTO_LOAD_MATRIX: float(nurb.autoload), GLU_CULLING: float(nurb.culling),
        GLU_SAMPLING_METHOD: float(nurb.sampling), GLU_SAMPLING_TOLERANCE: float(nurb.tolerance),
        GLU_PARAMETRIC_TOLERANCE: float(nurb.parametric_tolerance),
        GLU_DISPLAY_MODE: float(nurb.display), GLU_U_STEP: float(nurb.s_steps),
        GLU_V_STEP: float(nurb.t_steps), GLU_NURBS_MODE: float(nurb.mode),
    }
    if property not in table:
        nurb._error(GLU_INVALID_ENUM)
        return None
    if data is not None:
        data[0] = table[property]
    return table[property]


def _product(model, proj):
    """glrenderer.cc multmatrix4d: model rows times proj, float, left to right."""
    m1 = np.asarray(model, f32).reshape(4, 4)
    m2 = np.asarray(proj, f32).reshape(4, 4)
    out = np.empty((4, 4), f32)
    for i in range(4):
        for j in range(4):
            out[i, j] = m1[i, 0] * m2[0, j] + m1[i, 1] * m2[1, j] + m1[i, 2] * m2[2, j] \
                + m1[i, 3] * m2[3, j]
    return out


def _load(nurb, vmat, viewport):
    nurb.cmat = vmat.copy()
    xsize = f32(0.5 * float(f32(viewport[2])))
    ysize = f32(0.5 * float(f32(viewport[3])))
    s = vmat.copy()
    s[:, 0] = vmat[:, 0] * xsize
    s[:, 1] = vmat[:, 1] * ysize
    s[:, 2] = ZERO32
    nurb.smat = s


def gluLoadSamplingMatrices(nurb, model, perspective, view):
    _load(nurb, _product(model, perspective), [int(v) for v in np.asarray(view).ravel()[:4]])


def _autoload(nurb, gl):
    if nurb.autoload:
        m1 = np.asarray(gl.glGetFloatv(GL_MODELVIEW_MATRIX), f32).reshape(4, 4)
        m2 = np.asarray(gl.glGetFloatv(GL_PROJECTION_MATRIX), f32).reshape(4, 4)
        vp = [int(v) for v in np.asarray(gl.glGetIntegerv(GL_VIEWPORT)).ravel()[:4]]
        _load(nurb, _product(m1, m2), vp)


# ----------------------------------------------------------------------------- begin/end
def gluBeginSurface(nurb):
    nurb._surface = []
    nurb._loops = []


def gluNurbsSurface(nurb, *args):
    """PyOpenGL form ``gluNurbsSurface(nurb, sKnots, tKnots, control[s][t][dim], type)``,
    or C's ``(nurb, sKnotCount, sKnots, tKnotCount, tKnots, sStride, tStride, control,
    sOrder, tOrder, type)`` (strides in floats).  ``(nurb, sKnots, tKnots, control, sOrder,
    tOrder, type)`` is accepted too; the orders follow from the shapes."""
    if len(args) in (4, 6):             # (..., control, [sOrder, tOrder,] type)
        sknots, tknots, control, type_ = args[0], args[1], args[2], args[-1]
        ctl = np.asarray(control, f32)
        if ctl.ndim != 3:
            raise ValueError('Need a 3-dimensional control array')
        sknots = np.asarray(sknots, f32).ravel()
        tknots = np.asarray(tknots, f32).ravel()
        sorder, torder = len(sknots) - ctl.shape[0], len(tknots) - ctl.shape[1]
    else:
        _sc, sknots, _tc, tknots, sstride, tstride, control, sorder, torder, type_ = args
        sknots = np.asarray(sknots, f32).ravel()[:int(_sc)]
        tknots = np.asarray(tknots, f32).ravel()[:int(_tc)]
        ns, nt = len(sknots) - int(sorder), len(tknots) - int(torder)
        dim = _MAPS.get(int(type_), (0, 3))[1]
        flat = np.asarray(control, f32).ravel()
        ctl = np.empty((ns, nt, dim), f32)
        for i in range(ns):
            for j in range(nt):
                o = i * int(sstride) + j * int(tstride)
                ctl[i, j] = flat[o:o + dim]
    if nurb._surface is None:
        nurb._nurbs_error(27 - 1)        # gluBeginSurface() must precede ...
        return
    if nurb._trim is not None:
        return
    nurb._surface.append((sknots, tknots, ctl, int(sorder), int(torder), int(type_)))


def gluEndSurface(nurb, gl=None):
    surfaces, nurb._surface = nurb._surface, None
    if surfaces is None:
        nurb._nurbs_error(13)
        return
    if nurb._trim is not None:           # the open trim is closed, and used
        nurb._nurbs_error(12)            # gluEndTrim() must precede gluEndSurface()
        gluEndTrim(nurb)
    loops, nurb._loops = nurb._loops, []
    if any(not loop for loop in loops):
        return                           # an empty trim (error 18) drops the surface
    gl = _namespace(gl)
    _autoload(nurb, gl)
    _draw_surface(nurb, surfaces, gl, loops)


def gluBeginTrim(nurb):
    if nurb._surface is None:
        nurb._nurbs_error(15)            # gluBeginSurface() must precede gluBeginTrim()
    nurb._trim = []


def gluPwlCurve(nurb, *args):
    """PyOpenGL form ``gluPwlCurve(nurb, data[n][2 or 3], type)``, or C's
    ``(nurb, count, data, stride, type)``."""
    if len(args) == 2:
        data, type_ = args
        dim = 2 if int(type_) == GLU_MAP1_TRIM_2 else 3
        pts = np.asarray(data, f32).reshape(-1, dim)
    else:
        count, data, stride, type_ = args
        dim = 2 if int(type_) == GLU_MAP1_TRIM_2 else 3
        flat = np.asarray(data, f32).ravel()
        pts = np.stack([flat[i * int(stride):i * int(stride) + dim] for i in range(int(count))])
    if nurb._trim is None:
        nurb._nurbs_error(19)            # gluBeginTrim() must precede gluPwlCurve()
        return
    nurb._trim.append(('pwl', pts, int(type_)))


def gluEndTrim(nurb):
    """Errors as libGLU posts them: 17 without gluBeginTrim; 18 for a trim without
    curves, which then draws nothing of the surface."""
    if nurb._trim is None:
        nurb._nurbs_error(17)
        return
    if not nurb._trim:
        nurb._nurbs_error(18)
    nurb._loops.append(nurb._trim)
    nurb._trim = None


def gluBeginCurve(nurb):
    nurb._curve = []


def gluNurbsCurve(nurb, *args):
    """PyOpenGL form ``gluNurbsCurve(nurb, knots, control[n][dim], type)``, or C's
    ``(nurb, knotCount, knots, stride, control, order, type)``."""
    if len(args) in (3, 4):             # (knots, control, [order,] type)
        knots, control, type_ = args[0], args[1], args[-1]
        ctl = np.asarray(control, f32)
        if ctl.ndim != 2:
            raise ValueError('Need a 2-dimensional control array')
        knots = np.asarray(knots, f32).ravel()
        order = len(knots) - ctl.shape[0]
    else:
        count, knots, stride, control, order, type_ = args
        knots = np.asarray(knots, f32).ravel()[:int(count)]
        n = len(knots) - int(order)
        dim = 2 if int(type_) == GLU_MAP1_TRIM_2 else 3 if int(type_) == GLU_MAP1_TRIM_3 \
            else _MAPS.get(int(type_), (0, 3))[1]
        flat = np.asarray(control, f32).ravel()
        ctl = np.stack([flat[i * int(stride):i * int(stride) + dim] for i in range(n)])
    if int(type_) in (GLU_MAP1_TRIM_2, GLU_MAP1_TRIM_3):
        if nurb._trim is not None:
            nurb._trim.append(('nurbs', (knots, ctl, int(order)), int(type_)))
        return
    if nurb._curve is None:
        nurb._nurbs_error(6)
        return
    nurb._curve.append((knots, ctl, int(order), int(type_)))


def gluEndCurve(nurb, gl=None):
    curves, nurb._curve = nurb._curve, None
    if curves is None:
        nurb._nurbs_error(7)
        return
    gl = _namespace(gl)
    _autoload(nurb, gl)
    _draw_curve(nurb, curves, gl)


# ----------------------------------------------------------------------------- knots
def _identical(x, y):
    return float(f32(x - y)) < KNOT_TOLERANCE


def _check_knots(nurb, knots, order, ncoefs):
    """A subset of knotvector.cc validate(): returns False (after the error) if bad."""
    if order < 1 or order > MAXORDER:
        nurb._nurbs_error(1)
        return False
    if len(knots) < 2 * order:
        nurb._nurbs_error(2)
        return False
    for i in range(1, len(knots)):
        if knots[i] < knots[i - 1]:
            nurb._nurbs_error(4)
            return False
    if _identical(knots[len(knots) - order], knots[order - 1]):
        nurb._nurbs_error(3)
        return False
    return ncoefs == len(knots) - order


class _Knotspec:
    """One parametric direction of tobezier.cc: breakpoints, factors, layout."""

    def __init__(self, knots, order):
        k = np.asarray(knots, f32)
        n = len(k)
        self.order = order
        # klast: after the run of knots equal to K[n-order]
        klast = n - order
        kval = k[klast]
        while klast != n and _identical(k[klast], kval):
            klast += 1
        kfirst = order - 1
        kval = k[kfirst]
        while kfirst != n and _identical(k[kfirst], kval):
            kfirst += 1
        j = kfirst - 1
        while j >= 0 and _identical(kval, k[j]):
            j -= 1
        j += 1
        # breakpoints: [value, multi, def]
        bpts = [[kval, kfirst - j, 0]]
        for kr in range(kfirst, klast):
            if _identical(k[kr], bpts[-1][0]):
                bpts[-1][1] += 1
            else:
                bpts[-1][2] = order - bpts[-1][1]
                bpts.append([k[kr], 1, 0])
        bpts[-1][2] = order - bpts[-1][1]
        self.bpts = bpts
        outk = [k[i] for i in range(kfirst - order, klast + bpts[-1][2])]
        self.factors = self._factors(outk)
        self.preoffset = kfirst - order
        nseg = len(bpts) - 1
        self.postwidth = nseg * order
        self.prewidth = len(outk) - order
        self.postoffset = bpts[0][2] - 1 if bpts[0][2] > 1 else 0
        self.breakpoints = [b[0] for b in bpts]
        self.size = max(self.prewidth, self.postwidth + self.postoffset)

    def _factors(self, outk):
        order, out = self.order, []
        mid = (len(outk) - 1) - order + self.bpts[-1][1]
        for value, multi, deficit in reversed(self.bpts):
            mid -= multi
            d = deficit - 1
            if d <= 0:
                continue
            kf = (mid - d) + (order - 1)
            for kl in range(kf + d, kf, -1):
                kh = mid
                for kt in range(kl, kf, -1):
                    out.append(f32(value - outk[kh]) / f32(outk[kt] - outk[kh]))
                    kh -= 1
                outk[kl] = value
        return out

    def insert(self, line):
        """Convert one line of control points (rows of ``line``) to Bezier, in place."""
        fac = iter(self.factors)

        def blend(p1, p2):
            a = next(fac)
            b = f32(ONE32 - a)
            line[p1] = a * line[p1] + b * line[p2]

        src = self.prewidth - 1
        dst = self.postwidth + self.postoffset - 1
        bpts = self.bpts
        deficit = bpts[-1][2]
        pend = src - deficit
        while pend != src:
            p1, p2 = src, src - 1
            while p2 != pend:
                blend(p1, p2)
                p1, p2 = p2, p2 - 1
            pend += 1
        for value, multi, deficit in reversed(bpts[:-1]):
            for _ in range(multi):
                line[dst] = line[src]
                dst -= 1
                src -= 1
            pend = src - deficit
            while src != pend:
                line[dst] = line[src]
                p1, p2 = src, src - 1
                while p2 != pend:
                    blend(p1, p2)
                    p1, p2 = p2, p2 - 1
                pend += 1
                dst -= 1


class _Quilt:
    """Bezier form of one NURBS map: breakpoints per direction and control points
    ``pts[s][t][coord]`` (s only for curves), offset to the first Bezier point."""

    def __init__(self, type_, specs, pts):
        self.type = type_
        self.rational, self.ncoords = _MAPS.get(type_, (0, pts.shape[-1]))
        self.specs = specs
        self.pts = pts

    def breakpoints(self, i):
        return self.specs[i].breakpoints

    def segment(self, i, lo, hi):
        """Index of the span [b_j, b_j+1] holding [lo, hi] (Quilt::select)."""
        b = self.specs[i].breakpoints
        for j in range(len(b) - 2, -1, -1):
            if b[j] <= lo and hi <= b[j + 1]:
                return j
        return 0

    def all_patches(self):
        """The control points of every Bezier segment/patch together (Quilt::isCulled)."""
        sl = tuple(slice(sp.postoffset, sp.postoffset + (len(sp.breakpoints) - 1) * sp.order)
                   for sp in self.specs)
        return self.pts[sl]

    def patch(self, js):
        """Control points of Bezier segment/patch ``js`` (one index per direction)."""
        sl = tuple(slice(sp.postoffset + j * sp.order, sp.postoffset + (j + 1) * sp.order)
                   for sp, j in zip(self.specs, js))
        return self.pts[sl]


def _to_bezier(knot_list, orders, ctl, type_):
    specs = [_Knotspec(k, o) for k, o in zip(knot_list, orders)]
    dims = len(specs)
    shape = tuple(sp.size for sp in specs) + (ctl.shape[-1],)
    buf = np.zeros(shape, f32)
    if dims == 1:
        s0 = specs[0]
        buf[:s0.prewidth] = ctl[s0.preoffset:s0.preoffset + s0.prewidth]
        s0.insert(buf)
    else:
        s0, t0 = specs
        buf[:s0.prewidth, :t0.prewidth] = ctl[s0.preoffset:s0.preoffset + s0.prewidth,
                                              t0.preoffset:t0.preoffset + t0.prewidth]
        for j in range(t0.prewidth):              # s first, over untransformed t
            col = buf[:, j].copy()
            s0.insert(col)
            buf[:, j] = col
        for i in range(s0.postoffset, s0.postoffset + s0.postwidth):
            row = buf[i].copy()
            t0.insert(row)
            buf[i] = row
    return _Quilt(type_, specs, buf)


def _range(quilts, i):
    """Quilt::getRange: common parameter range and the sorted, tapered breakpoints."""
    lo = max(q.breakpoints(i)[0] for q in quilts)
    hi = min(q.breakpoints(i)[-1] for q in quilts)
    pts = sorted(set(float(b) for q in quilts for b in q.breakpoints(i)))
    pts = [f32(p) for p in pts]
    start = next(k for k, p in enumerate(pts) if p == lo)
    end = max(k for k, p in enumerate(pts) if p == hi)
    return lo, hi, pts[start:end + 1]


# ----------------------------------------------------------------------------- sampling
def _xform(mat, p, rational):
    """Mapdesc::xformRational / xformNonrational for 3- or 4-coordinate points."""
    x, y, z = p[0], p[1], p[2]
    w = p[3] if rational else None
    out = np.empty(4, f32)
    for j in range(4):
        acc = x * mat[0, j] + y * mat[1, j] + z * mat[2, j]
        out[j] = acc + (w * mat[3, j] if rational else mat[3, j])
    return out


def _clipbits(p):
    """Mapdesc::clipbits: one bit per clip plane that the transformed point (x, y, z, w) is
    inside of (-w <= x, x <= w, ... for w > 0; the other way round for w < 0; all for w = 0)."""
    x, y, z, w = p[0], p[1], p[2], p[3]
    if w == 0.0:
        return 0x3F
    lo, hi = (-w, w) if w > 0.0 else (w, -w)
    return ((x >= lo) | (x <= hi) << 1 | (y >= lo) << 2 | (y <= hi) << 3
            | (z >= lo) << 4 | (z <= hi) << 5)


def _cull_image(nurb, q, pts):
    """The control points ``pts`` of quilt ``q`` taken by the culling matrix (Mapdesc::
    xformCulling), or None when GLU_CULLING does not apply: it is off, or ``q`` is not a
    vertex map (gluNurbsProperty sets N_CULLING on those only)."""
    if not nurb.culling or q.type not in _SAMPLED:
        return None
    flat = pts.reshape(-1, pts.shape[-1])
    return np.stack([_xform(nurb.cmat, p, q.rational) for p in flat]).reshape(pts.shape[:-1] + (4,))


def _culled(nurb, q, pts):
    """GLU_CULLING (Mapdesc::xformAndCullCheck) for control points ``pts`` of quilt ``q``."""
    return _rejected(_cull_image(nurb, q, pts))


def _rejected(cull_points):
    """Mapdesc::cullCheck: CULL_TRIVIAL_REJECT, i.e. the points (already taken by the
    culling matrix; None: no culling) are all outside one clip plane, so by the convex
    hull nothing of the map can be visible."""
    if cull_points is None:
        return False
    inside_some = 0
    for p in cull_points.reshape(-1, 4):
        inside_some |= int(_clipbits(p))
        if inside_some == 0x3F:
            return False
    return True


def _all_inside(cull_points):
    """Mapdesc::cullCheck's CULL_TRIVIAL_ACCEPT: every point inside all six planes."""
    return all(_clipbits(p) == 0x3F for p in cull_points.reshape(-1, 4))


def _sign(x):
    return 1 if x > 0 else (-1 if x < 0 else 0)


def _project(spts):
    """Mapdesc::project over an array [..., 4] -> [..., 3], or None across infinity."""
    flat = spts.reshape(-1, 4)
    s = _sign(flat[0, 3])
    out = np.empty((len(flat), 3), f32)
    for n, p in enumerate(flat):
        if _sign(p[3]) != s:
            return None
        out[n] = [p[0] / p[3], p[1] / p[3], p[2] / p[3]]
    return out.reshape(spts.shape[:-1] + (3,))


def _velocity2(tmp, spartial, tpartial, srange, trange, side):
    """Mapdesc::calcPartialVelocity for a patch: (max magnitude, side maxima)."""
    t = tmp.copy()
    nrows, ncols = t.shape[0], t.shape[1]
    for _ in range(spartial):
        for i in range(nrows - 1):
            t[i] = t[i + 1] - t[i]
    rows = nrows - spartial
    for _ in range(tpartial):
        for j in range(ncols - 1):
            t[:rows, j] = t[:rows, j + 1] - t[:rows, j]
    cols = ncols - tpartial
    mag = np.zeros((rows, cols), f32)
    best = ZERO32
    for i in range(rows):
        for j in range(cols):
            m = ZERO32
            for k in range(3):
                m = m + t[i, j, k] * t[i, j, k]
            mag[i, j] = m
            if m > best:
                best = m
    fac = ONE32
    invs, invt = f32(1.0 / float(srange)), f32(1.0 / float(trange))
    for s in range(nrows - 1, nrows - 1 - spartial, -1):
        fac = fac * (f32(s) * invs)
    for s in range(ncols - 1, ncols - 1 - tpartial, -1):
        fac = fac * (f32(s) * invt)
    dist = [ZERO32, ZERO32]
    if side < 0:            # (side -1: no side maxima wanted)
        return fac * np.sqrt(best), None
    if side == 0:
        for i in range(rows):
            if mag[i, 0] > dist[0]:
                dist[0] = mag[i, 0]
            if mag[i, cols - 1] > dist[1]:
                dist[1] = mag[i, cols - 1]
    else:
        for j in range(cols):
            if mag[0, j] > dist[0]:
                dist[0] = mag[0, j]
            if mag[rows - 1, j] > dist[1]:
                dist[1] = mag[rows - 1, j]
    dist = [fac * np.sqrt(dist[0]), fac * np.sqrt(dist[1])]
    return fac * np.sqrt(best), dist


def _velocity1(tmp, partial, rng):
    t = tmp.copy()
    n = len(t)
    for p in range(partial):
        for j in range(n - p - 1):
            t[j] = t[j + 1] - t[j]
    best = ZERO32
    for j in range(n - partial):
        m = ZERO32
        for k in range(3):
            m = m + t[j, k] * t[j, k]
        if m > best:
            best = m
    fac = ONE32
    invt = f32(1.0 / float(rng))
    for s in range(n - 1, n - 1 - partial, -1):
        fac = fac * (f32(s) * invt)
    return fac * np.sqrt(best)


class _Spec:
    """Patchspec: step sizes in one direction."""

    def __init__(self, rng):
        self.range = rng
        self.step = self.side0 = self.side1 = rng
        self.minstep = ZERO32
        self.needs = False

    def single(self):
        self.step = self.side0 = self.side1 = abs(self.range)

    def steps(self, maxrate):
        st = self.range / maxrate if maxrate >= 1.0 else self.range
        self.step = self.side0 = self.side1 = self.minstep = abs(f32(st))


def _sample_image(nurb, quilt, cpts):
    """Patch::Patch: the control points taken by the sampling matrix (for vertex maps)."""
    if quilt.type not in _SAMPLED:
        return None
    spts = np.empty(cpts.shape[:2] + (4,), f32)
    for i in range(cpts.shape[0]):
        for j in range(cpts.shape[1]):
            spts[i, j] = _xform(nurb.smat, cpts[i, j], quilt.rational)
    return spts


def _patch_steps(nurb, quilt, spts, srange, trange):
    """Patch::getstepsize for one quilt's Bezier patch, from its control points in
    sampling space; returns (_Spec s, _Spec t)."""
    ps, pt = _Spec(srange), _Spec(trange)
    sampled = quilt.type in _SAMPLED
    maxs, maxt = nurb.s_steps, nurb.t_steps
    method = nurb.sampling if sampled else None
    if method == GLU_DOMAIN_DISTANCE:
        ps.steps(maxs * srange)
        pt.steps(maxt * trange)
    elif not sampled:
        ps.single()
        pt.single()
    else:
        tmp = _project(spts)
        if tmp is None:
            ps.steps(maxs)
            pt.steps(maxt)
        else:
            t1 = nurb.tolerance
            ps.minstep = f32(srange / maxs) if maxs > 0.0 else ZERO32
            pt.minstep = f32(trange / maxt) if maxt > 0.0 else ZERO32
            if method in (GLU_PATH_LENGTH, GLU_OBJECT_PATH_LENGTH):
                _path_length(ps, pt, tmp, t1, srange, trange)
            else:
                _parametric_error(ps, pt, tmp, nurb.parametric_tolerance, srange, trange)
    ps.needs = ps.step < ps.minstep
    pt.needs = pt.step < pt.minstep
    return ps, pt


def _path_length(ps, pt, tmp, t1, srange, trange):
    ms, msv = _velocity2(tmp, 1, 0, srange, trange, 0)
    mt, mtv = _velocity2(tmp, 0, 1, srange, trange, 1)

    def side(v, rng):
        return f32(t1 / v) if v * rng > t1 else rng

    if ms != 0.0 and mt != 0.0:
        ds = f32(t1 / (f32(2.0) * ms))
        dt = f32(t1 / (f32(2.0) * mt))
        ps.step = ds if ds < srange else srange
        ps.side0, ps.side1 = side(msv[0], srange), side(msv[1], srange)
        pt.step = dt if dt < trange else trange
        pt.side0, pt.side1 = side(mtv[0], trange), side(mtv[1], trange)
    elif ms != 0.0:
        ps.step = f32(t1 / ms) if t1 < ms * srange else srange
        ps.side0, ps.side1 = side(msv[0], srange), side(msv[1], srange)
        pt.single()
    elif mt != 0.0:
        ps.single()
        pt.step = f32(t1 / mt) if t1 < mt * trange else trange
        pt.side0, pt.side1 = side(mtv[0], trange), side(mtv[1], trange)
    else:
        ps.single()
        pt.single()


def _parametric_error(ps, pt, tmp, t2, srange, trange):
    """Patch::getstepsize for GLU_PARAMETRIC_ERROR / GLU_OBJECT_PARAMETRIC_ERROR (patch.cc):
    steps from the second partials so that the tessellation stays within ``t2``
    (GLU_PARAMETRIC_TOLERANCE) of the surface.  REAL is float, but the literals 2.0, 4.0
    and 8.0 are double in C: those subexpressions are computed in double and rounded to
    float where they are stored or passed to sqrtf."""
    ss, ssv = _velocity2(tmp, 2, 0, srange, trange, 0)
    st, _ = _velocity2(tmp, 1, 1, srange, trange, -1)
    tt, ttv = _velocity2(tmp, 0, 2, srange, trange, 1)
    ss, st, tt = abs(ss), abs(st), abs(tt)
    d2 = np.float64(t2) * 2.0

    def cutoff(rng):
        return f32(d2 / np.float64(rng * rng))

    def side(v, cut, rng):
        return np.sqrt(f32(d2 / np.float64(v))) if v > cut else rng

    def clamp(d, rng):
        return d if d < rng else rng

    def quadratic_root(x, v):        # (sqrtf(x*x + 8.0*t2*v) - x) / v
        return (np.sqrt(f32(np.float64(x * x) + np.float64(t2) * 8.0 * np.float64(v))) - x) / v

    with np.errstate(divide='ignore', invalid='ignore', over='ignore'):
        if ss != 0.0 and tt != 0.0:
            ttq, ssq = np.sqrt(ss), np.sqrt(tt)
            four_t2 = f32(4.0) * t2
            ds = np.sqrt(four_t2 * ttq / (ss * ttq + st * ssq))
            dt = np.sqrt(four_t2 * ssq / (tt * ssq + st * ttq))
            ps.step = clamp(ds, srange)
            sc = cutoff(srange)
            ps.side0, ps.side1 = side(ssv[0], sc, srange), side(ssv[1], sc, srange)
            pt.step = clamp(dt, trange)
            tc = cutoff(trange)
            pt.side0, pt.side1 = side(ttv[0], tc, trange), side(ttv[1], tc, trange)
        elif ss != 0.0:
            ps.step = clamp(quadratic_root(trange * st, ss), srange)
            sc = cutoff(srange)
            ps.side0, ps.side1 = side(ssv[0], sc, srange), side(ssv[1], sc, srange)
            pt.single()
        elif tt != 0.0:
            ps.single()
            tc = cutoff(trange)
            pt.step = clamp(quadratic_root(srange * st, tt), trange)
            pt.side0, pt.side1 = side(ttv[0], tc, trange), side(ttv[1], tc, trange)
        elif np.float64(t2) * 4.0 > np.float64(st * srange * trange):
            ps.single()
            pt.single()
        else:
            area = f32(np.float64(t2) * 4.0 / np.float64(st))
            ps.step = clamp(np.sqrt(area * srange / trange), srange)
            ps.side0 = ps.side1 = srange
            pt.step = clamp(np.sqrt(area * trange / srange), trange)
            pt.side0 = pt.side1 = trange


# ----------------------------------------------------------------------------- surfaces
class _Out:
    """GLU_NURBS_RENDERER: the GL calls of OpenGLSurfaceEvaluator, made through a
    namespace."""

    def __init__(self, gl):
        self.gl = gl
        self.saved = None

    def begin_surface(self, wire):
        """bgnmap2f + polymode: the polygon modes are saved to be restored at the end."""
        gl = self.gl
        gl.glPushAttrib(GL_EVAL_BIT)
        self.saved = [int(m) for m in np.asarray(gl.glGetIntegerv(GL_POLYGON_MODE)).ravel()[:2]]
        gl.glPolygonMode(GL_FRONT_AND_BACK, GL_LINE if wire else GL_FILL)

    def map2(self, type_, a, b, pts):
        self.gl.glMap2f(type_, float(a[0]), float(b[0]), float(a[1]), float(b[1]),
                        np.ascontiguousarray(pts))
        self.gl.glEnable(type_)

    def end_surface(self):
        gl = self.gl
        gl.glPopAttrib()
        gl.glPolygonMode(GL_FRONT, self.saved[0])
        gl.glPolygonMode(GL_BACK, self.saved[1])

    def fan(self, coords):
        gl = self.gl
        gl.glBegin(GL_TRIANGLE_FAN)
        for u, v in coords:
            gl.glEvalCoord2f(u, v)
        gl.glEnd()

    def strip(self, mode, coords):
        gl = self.gl
        gl.glBegin(mode)
        for u, v in coords:
            gl.glEvalCoord2f(u, v)
        gl.glEnd()

    def grid2(self, nu, u0, u1, nv, v0, v1, mode):
        self.mapgrid2(nu, u0, u1, nv, v0, v1)
        self.mesh2(mode, 0, nu, 0, nv)

    def mapgrid2(self, nu, u0, u1, nv, v0, v1):
        grid = getattr(self.gl, 'glMapGrid2d', None) or self.gl.glMapGrid2f
        grid(int(nu), float(u0), float(u1), int(nv), float(v0), float(v1))

    def mesh2(self, mode, i0, i1, j0, j1):
        self.gl.glEvalMesh2(mode, int(i0), int(i1), int(j0), int(j1))


class _Swapped:
    """An output that emits fans with (u, v) exchanged."""

    def __init__(self, out):
        self.out = out

    def fan(self, coords):
        self.out.fan([(b, a) for a, b in coords])


def _eval_ustrip(out, upper, v_upper, lower, v_lower, swap=False):
    """glsurfeval.cc evalUStrip: fans between two rows of u values (left to right).
    With ``swap`` the coordinates are emitted as (v, u): that is evalVStrip, whose
    columns of v values play the rows' part."""
    if swap:
        out = _Swapped(out)
    n_upper, n_lower = len(upper), len(lower)
    if upper[0] <= lower[0]:
        i, j, left = 1, 0, (upper[0], v_upper)
    else:
        i, j, left = 0, 1, (lower[0], v_lower)
    while True:
        if i >= n_upper:
            if j < n_lower - 1:
                out.fan([left] + [(lower[k], v_lower) for k in range(j, n_lower)])
            break
        if j >= n_lower:
            if i < n_upper - 1:
                out.fan([left] + [(upper[k], v_upper) for k in range(n_upper - 1, i - 1, -1)])
            break
        if upper[i] <= lower[j]:
            k = i
            while k < n_upper and not upper[k] > lower[j]:
                k += 1
            k -= 1
            out.fan([(lower[j], v_lower)] + [(upper[m], v_upper) for m in range(k, i - 1, -1)]
                    + [left])
            i = k + 1
            left = (upper[k], v_upper)
        else:
            coords = [(upper[i], v_upper), left]
            k = j
            while k < n_lower and not lower[k] >= upper[i]:
                coords.append((lower[k], v_lower))
                k += 1
            out.fan(coords)
            j = k
            left = (lower[j - 1], v_lower)


def _eval_vstrip(out, left_vals, u_left, right_vals, u_right):
    """glsurfeval.cc evalVStrip: fans between two columns of v values (bottom to top)."""
    _eval_ustrip(out, left_vals, u_left, right_vals, u_right, swap=True)


def _steps(large, small, rate):
    return max(1, 1 + int(f32(large - small) / rate))


def _border(s0, s1, t0, t1, rrate, trate, lrate, brate):
    """The four pwl sides of a patch (arctess.cc pwl_bottom/right/top/left): lists of
    (s, t) in loop order: bottom s0->s1, right t0->t1, top s1->s0, left t1->t0."""
    n = _steps(s1, s0, brate)
    step = f32(s1 - s0) / f32(n)
    bottom, s = [], s0
    for _ in range(n):
        bottom.append((s, t0))
        s = s + step
    bottom.append((s1, t0))
    n = _steps(t1, t0, rrate)
    step = f32(t1 - t0) / f32(n)
    right, t = [], t0
    for _ in range(n):
        right.append((s1, t))
        t = t + step
    right.append((s1, t1))
    n = _steps(s1, s0, trate)
    step = f32(s1 - s0) / f32(n)
    top, s = [None] * (n + 1), s0
    for i in range(n, 0, -1):
        top[i] = (s, t1)
        s = s + step
    top[0] = (s1, t1)
    n = _steps(t1, t0, lrate)
    step = f32(t1 - t0) / f32(n)
    left, t = [None] * (n + 1), t0
    for i in range(n, 0, -1):
        left[i] = (s0, t)
        t = t + step
    left[0] = (s0, t1)
    return bottom, right, top, left


def _rect_gen(out, sides, n_ulines, n_vlines, mesh_mode):
    """slicer.cc triangulateRectGen: border fans, then the inner grid as a mesh."""
    bottom, right, top, left = sides
    s0, s1 = left[0][0], right[0][0]
    t0, t1 = bottom[0][1], top[0][1]
    u_step = f32(s1 - s0) / f32(f32(n_ulines) + ONE32)
    v_step = f32(t1 - t0) / f32(f32(n_vlines) + ONE32)
    u_val, t = [], s0 + u_step
    for _ in range(n_ulines):
        u_val.append(t)
        t = t + u_step
    v_val, t = [], t0 + v_step
    for _ in range(n_vlines):
        v_val.append(t)
        t = t + v_step
    _eval_ustrip(out, [p[0] for p in reversed(top)], top[0][1], u_val, v_val[-1])
    _eval_ustrip(out, u_val, v_val[0], [p[0] for p in bottom], bottom[0][1])
    _eval_vstrip(out, [p[1] for p in reversed(left)], left[0][0], v_val, u_val[0])
    _eval_vstrip(out, v_val, u_val[-1], [p[1] for p in right], right[0][0])
    if n_ulines > 1 and n_vlines > 1:
        out.grid2(n_ulines - 1, u_val[0], u_val[-1], n_vlines - 1, v_val[-1], v_val[0],
                  mesh_mode)


def _rect_aux(out, top, bot, left, right):
    """slicer.cc triangulateRectAux for a coarse rectangle (arguments may be rotated)."""
    d = len(left) // 2
    if len(top) == 2:
        out.fan([top[0]] + list(left) + [bot[i] for i in range(1, len(bot) - 1)])
        out.fan([bot[-2]] + list(right))
        return
    if len(bot) == 2:
        out.fan([bot[0]] + list(right) + [top[i] for i in range(1, len(top) - 1)])
        out.fan([top[-2]] + list(left))
        return
    out.fan([top[-2]] + [left[i] for i in range(d + 1)])
    out.fan([bot[1], top[-2]] + [left[i] for i in range(d, len(left))])
    d = len(right) // 2
    if d < len(right) - 1:
        out.fan([top[1]] + [right[i] for i in range(d, len(right))])
    out.fan([bot[-2]] + [right[i] for i in range(d + 1)] + [top[1]])
    topd_left, topd_right = len(top) - 2, 1
    botd_left, botd_right = 1, len(bot) - 2
    if len(top) < len(bot):
        delta = len(bot) - len(top)
        u = delta // 2
        botd_left = 1 + u
        botd_right = len(bot) - 2 - (delta - u)
        if botd_left > 1:
            out.fan([top[-2]] + [bot[i] for i in range(1, botd_left + 1)])
        if botd_right < len(bot) - 2:
            out.fan([top[1]] + [bot[i] for i in range(botd_right, len(bot) - 1)])
    elif len(top) > len(bot):
        delta = len(top) - len(bot)
        u = delta // 2
        topd_left = len(top) - 2 - u
        topd_right = 1 + delta - u
        if topd_left < len(top) - 2:
            out.fan([bot[1]] + [top[i] for i in range(topd_left, len(top) - 1)])
        if topd_right > 1:
            out.fan([bot[-2]] + [top[i] for i in range(1, topd_right + 1)])
    if topd_left <= topd_right:
        return
    coords, j = [], botd_left
    for i in range(topd_left, topd_right - 1, -1):
        coords += [top[i], bot[j]]
        j += 1
    out.strip(GL_QUAD_STRIP, coords)


def _rect(out, sides, tb_or_lr):
    bottom, right, top, left = sides
    if tb_or_lr == 1:
        _rect_aux(out, top, bottom, left, right)
    elif tb_or_lr == -1:
        _rect_aux(out, left, right, bottom, top)
    elif len(top) + len(bottom) < len(left) + len(right):
        _rect_aux(out, left, right, bottom, top)
    else:
        _rect_aux(out, top, bottom, left, right)


def _slice(out, sides, du, dv, ulinear, vlinear, mesh_mode):
    """slicer.cc slice_new for an untrimmed rectangle."""
    bottom, right, top, left = sides
    tails = [bottom[0], right[0], top[0], left[0]]
    u_min = min(p[0] for p in tails)
    u_max = max(p[0] for p in tails)
    v_min = min(p[1] for p in tails)
    v_max = max(p[1] for p in tails)
    if u_max == u_min:
        return
    mydu, mydv = abs(du), abs(dv)
    n_u = 2 if mydu > f32(u_max - u_min) else 3 + int(f32(u_max - u_min) / mydu)
    n_v = 2 if mydv >= f32(v_max - v_min) else 2 + int(f32(v_max - v_min) / mydv)
    if n_u <= 2 or n_v <= 2:
        _rect(out, sides, 1 if vlinear else (-1 if ulinear else 0))
    else:
        _rect_gen(out, sides, n_u - 2, n_v - 2, mesh_mode)


def _outline(out, sides):
    """GLU_OUTLINE_PATCH: each pwl side as a line strip, points reversed, going round
    the loop backwards from the left side (Subdivider::outline)."""
    bottom, right, top, left = sides
    for side in (left, top, right, bottom):
        out.strip(GL_LINE_STRIP, list(reversed(side)))


def _monotone_arcs(pts):
    """Subdivider::monotonize: a pwl curve cut wherever the direction of travel (up,
    down or still, in s and in t) changes; arcs of zero length are dropped."""
    arcs, start, dirs, degenerate = [], 0, None, True
    for k in range(len(pts) - 1):
        d = tuple(_sign(float(pts[k + 1][c]) - float(pts[k][c])) for c in (0, 1))
        moving = d != (0, 0)
        if d != dirs:
            if not degenerate:
                arcs.append(pts[start:k + 1])
            start, dirs, degenerate = k, d, not moving
    if not degenerate:
        arcs.append(pts[start:])
    return arcs


def _linear_trim_arcs(curve, geo_step, rational=False):
    """A gluNurbsCurve trim of order 2: its Bezier segments, each an arc tessellated by
    ArcTessellator::tessellateLinear (pwl_bottom/right/top/left at the geometric step;
    GLU_MAP1_TRIM_3's end points divided by w first, which libGLU shows to give the
    GLU_MAP1_TRIM_2 curve's arcs); None for a diagonal segment (ArcTessellator::pwl, not
    reproduced)."""
    knots, ctl, order = curve
    q = _to_bezier([knots], [order], ctl, GLU_MAP1_TRIM_3 if rational else GLU_MAP1_TRIM_2)
    arcs = []
    for j in range(len(q.breakpoints(0)) - 1):
        (s1, t1), (s2, t2) = [(f32(p[0] / p[2]), f32(p[1] / p[2])) if rational
                              else (f32(p[0]), f32(p[1])) for p in q.patch((j,))]
        if s1 == s2:
            lo, hi = min(t1, t2), max(t1, t2)
            right, left = _border(s1, s1, lo, hi, geo_step, geo_step, geo_step, geo_step)[1::2]
            arcs.append(right if t1 < t2 else left)
        elif t1 == t2:
            lo, hi = min(s1, s2), max(s1, s2)
            bottom, _, top, _ = _border(lo, hi, t1, t1, geo_step, geo_step, geo_step, geo_step)
            arcs.append(bottom if s1 < s2 else top)
        else:
            return None
    return arcs


def _power_matrix(order):
    """arctess.cc gl_Bernstein[order-1]: row r holds the coefficients of t^(order-1-r)
    of each Bernstein polynomial (exact small integers)."""
    from math import comb
    n = order - 1
    return [[f32(comb(n, m) * comb(n - m, (n - r) - m) * (-1) ** ((n - r - m) % 2))
             if m <= n - r else ZERO32 for m in range(order)] for r in range(order)]


def _trim_power_coeffs(cpts, coord):
    """ArcTessellator::trim_power_coeffs: power-basis coefficients (highest power first)
    of one coordinate of a Bezier trim arc, float sums in control point order."""
    out = []
    for row in _power_matrix(len(cpts)):
        acc = ZERO32
        for m, c in zip(row, cpts):
            acc = f32(acc + f32(m * c[coord]))
        out.append(acc)
    return out


def _trim_velocity(cpts, rational):
    """Mapdesc::calcVelocityRational / calcVelocityNonrational with partial 1, range 1
    over the two inhomogeneous coordinates of a trim arc (projected by w if rational;
    Mapdesc::project's sign check changes nothing here, the velocity is taken anyway)."""
    pts = np.array([[f32(c[0] / c[2]), f32(c[1] / c[2])] if rational else [c[0], c[1]]
                    for c in cpts], f32)
    best = ZERO32
    for j in range(len(pts) - 1):
        d = pts[j + 1] - pts[j]
        m = f32(d[0] * d[0]) + f32(d[1] * d[1])
        if m > best:
            best = m
    return f32(len(pts) - 1) * np.sqrt(best)


def _nonlinear_trim_arc(cpts, rational, geo_step):
    """Subdivider::tessellate + ArcTessellator::tessellateNonlinear: one Bezier segment
    of a trim curve of order > 2 sampled at equal parameter steps, nsteps = (bounding box
    size of the control points) / (geo_step * arc_step), arc_step = 1 / velocity when the
    velocity exceeds 1; the points by Horner in float over the power basis, the ends
    exact.  (NOELIMINATION is defined: no points are dropped.)"""
    vmax = _trim_velocity(cpts, rational)
    arc_step = f32(1.0 / float(vmax)) if vmax > 1.0 else ONE32
    step = f32(geo_step * arc_step)
    us, vs = [c[0] for c in cpts], [c[1] for c in cpts]
    size = max(f32(max(us) - min(us)), f32(max(vs) - min(vs)))
    nsteps = max(int(f32(size / step)), 1)
    dp = f32(1.0 / nsteps)
    coeffs = [_trim_power_coeffs(cpts, k) for k in range(3 if rational else 2)]
    first, last = cpts[0], cpts[-1]
    pts = [(f32(first[0] / first[2]), f32(first[1] / first[2])) if rational
           else (first[0], first[1])]
    for n in range(1, nsteps):
        x = f32(dp * f32(n))
        vals = [c[0] for c in coeffs]
        for i in range(1, len(cpts)):
            vals = [f32(f32(v * x) + c[i]) for v, c in zip(vals, coeffs)]
        pts.append((f32(vals[0] / vals[2]), f32(vals[1] / vals[2])) if rational
                   else (vals[0], vals[1]))
    pts.append((f32(last[0] / last[2]), f32(last[1] / last[2])) if rational
               else (last[0], last[1]))
    return pts


def _trim_curve_points(curve, type_, geo_step):
    """_trim_curve_arcs joined into one pwl point list (None if not reproduced)."""
    arcs = _trim_curve_arcs(curve, type_, geo_step)
    if arcs is None:
        return None
    pts = list(arcs[0])
    for arc in arcs[1:]:
        pts += list(arc[1:])
    return pts


def _trim_curve_arcs(curve, type_, geo_step):
    """A gluNurbsCurve trim (GLU_MAP1_TRIM_2 or _3, any order) as libGLU tessellates it
    (Subdivider::decompose): its Bezier segments (tobezier, one arc each), each sampled
    by _nonlinear_trim_arc, or for order 2 by tessellateLinear (None for a diagonal
    segment, ArcTessellator::pwl, not reproduced): a list of point lists."""
    knots, ctl, order = curve
    rational = type_ == GLU_MAP1_TRIM_3
    if (order < 2 or order > 8 or len(knots) != len(ctl) + order
            or ctl.shape[-1] != (3 if rational else 2)
            or any(knots[i] > knots[i + 1] for i in range(len(knots) - 1))):
        return None                      # (libGLU's knot errors are not reproduced here)
    if order == 2:
        arcs = _linear_trim_arcs(curve, geo_step, rational)
        if arcs is None:
            return None
    else:
        q = _to_bezier([knots], [order], ctl, type_)
        arcs = [_nonlinear_trim_arc([tuple(f32(x) for x in p) for p in q.patch((j,))],
                                    rational, geo_step)
                for j in range(len(q.breakpoints(0)) - 1)]
    return arcs


def _curve_pieces(loop, geo_step):
    """The arcs Subdivider::addArc makes of a trim loop (a pwl curve, each Bezier segment
    of a nurbs curve), in call order, each as its monotone pieces (monotonize)."""
    out = []
    for kind, data, type_ in loop:
        if kind == 'nurbs':
            segments = _trim_curve_arcs(data, type_, geo_step)
        elif type_ == GLU_MAP1_TRIM_3:
            segments = [[(f32(p[0] / p[2]), f32(p[1] / p[2])) for p in data]]
        else:
            segments = [[(f32(p[0]), f32(p[1])) for p in data]]
        out += [_monotone_arcs(seg) for seg in segments]
    return out


def _outline_loops(nurb, loops, geo_step, sb, tb):
    """GLU_OUTLINE_PATCH of trim loops on a one-patch surface, holes and all: the line
    strips in libGLU's order, or None where that is not reproduced (a loop touching or
    crossing the domain's sides other than a counter-clockwise rectangle, culling).
    Subdivider::outline walks each loop backwards (arc->prev) from its first arc in Bin
    order, each monotone arc a line strip of its points reversed.  The Bin order:
    Subdivider::addArc puts each curve (a pwl curve, a nurbs curve's Bezier segment) at
    the head, so they sit last first; monotonize keeps a curve's first monotone piece in
    its place and puts the others at the head one after the other; the four splits along
    the domain's sides re-add every arc they do not touch twice per direction, which
    leaves the order (and put a loop along the sides first).  Checked against libGLU for
    trim.c's hole, a circle, a triangle and several loops, in either call order."""
    if len(sb) != 2 or len(tb) != 2 or nurb.culling:
        return None
    curves = []                        # (loop, monotone pieces) in call order
    strips = []
    for li, loop in enumerate(loops):
        pts = _loop_points(loop, geo_step)
        if pts is None:
            return None
        if not all(sb[0] < p[0] < sb[1] and tb[0] < p[1] < tb[1] for p in pts):
            # on the domain's sides: the splits classify its arcs and put them ahead of
            # all others; reproduced for one counter-clockwise rectangle (its left side
            # first, as on the rectangle path)
            rect = _rectangle_trim([loop], geo_step)
            if (strips or not isinstance(rect, tuple) or rect[0][0] < sb[0] or rect[0][1] < tb[0]
                    or rect[1][0] > sb[1] or rect[1][1] > tb[1]):
                return None            # (beyond the domain it would be cut)
            bottom, right, top, left = rect[2]
            strips = [list(reversed(side)) for side in (left, top, right, bottom)]
            continue
        curves += [(li, pieces) for pieces in _curve_pieces(loop, geo_step)]
    head, stay = [], []
    for li, pieces in reversed(curves):
        if pieces:
            stay.append((li, pieces[0]))
            head += [(li, p) for p in pieces[1:]]
    rings = {li: [] for li in range(len(loops))}      # each loop's arcs, forward
    for li, pieces in curves:
        rings[li] += [list(p) for p in pieces]
    seen = set()
    for li, piece in list(reversed(head)) + stay:
        if li in seen:
            continue
        seen.add(li)
        ring = rings[li]
        start = ring.index(list(piece))
        for m in range(len(ring)):
            strips.append(list(reversed(ring[(start - m) % len(ring)])))
    return strips


def _loop_points(loop, geo_step):
    """One trim loop as the closed polyline libGLU tessellates it to (pwl curves as given,
    GLU_MAP1_TRIM_3 pwl points divided by w; nurbs curves by _trim_curve_points), or None
    where that tessellation is not reproduced."""
    pts = []
    for kind, data, type_ in loop:
        if kind == 'nurbs':
            piece = _trim_curve_points(data, type_, geo_step)
            if piece is None:
                return None
        elif type_ == GLU_MAP1_TRIM_3:
            piece = [(f32(p[0] / p[2]), f32(p[1] / p[2])) for p in data]
        else:
            piece = [(f32(p[0]), f32(p[1])) for p in data]
        pts += piece if not pts else piece[1:]
    return pts


def _signed_area(pts):
    """Twice the signed area of a closed polyline (positive: counter-clockwise)."""
    area = 0.0
    for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1]):
        area += float(x0) * float(y1) - float(x1) * float(y0)
    return area


def _geo_stepsize(nurb, quilts, sb, tb):
    """Quilt::findRates / findSampleRates: the step for trim curves, the smallest patch
    step over an edge length of at most 1, starting from DEF_PATCH_STEPSIZE (.4) of the
    range."""
    rate = None
    for n, q in enumerate(quilts):
        steps = [f32(0.4 * float(f32(q.breakpoints(k)[-1] - q.breakpoints(k)[0]))) for k in (0, 1)]
        for i in range(len(sb) - 1):
            for j in range(len(tb) - 1):
                a, b = (sb[i], tb[j]), (sb[i + 1], tb[j + 1])
                ps, pt = _combined_steps(nurb, [(r, _sample_image(nurb, r, r.patch(
                    (r.segment(0, a[0], b[0]), r.segment(1, a[1], b[1]))))) for r in quilts[n:]],
                    f32(b[0] - a[0]), f32(b[1] - a[1]))[:2]
                for k, spec in enumerate((ps, pt)):
                    edge = min(abs(f32(b[k] - a[k])), ONE32)
                    if f32(spec.step / edge) < steps[k]:
                        steps[k] = f32(spec.step / edge)
        rate = steps if rate is None else [min(rate[k], steps[k]) for k in (0, 1)]
    return min(rate)


def _rectangle_trim(loops, geo_step=None):
    """A trim that libGLU draws by its rectangle path (slicer.cc is_rect): one loop whose
    pwl curves (and order-2 nurbs curves, tessellated at ``geo_step``) break into exactly
    four monotone arcs, axis-aligned, counter-clockwise.
    Returns ((s0, t0), (s1, t1), [bottom, right, top, left] point lists), 'clockwise' for
    the same rectangle run the other way round, or None."""
    if len(loops) != 1 or any((kind == 'pwl' and type_ != GLU_MAP1_TRIM_2)
                              or (kind == 'nurbs' and data[2] != 2)
                              for kind, data, type_ in loops[0]):
        return None
    arcs = []
    for kind, data, type_ in loops[0]:
        if kind == 'nurbs':
            pieces = _linear_trim_arcs(data, geo_step, type_ == GLU_MAP1_TRIM_3)
            if pieces is None:
                return None
        else:
            pieces = [[(f32(p[0]), f32(p[1])) for p in arc] for arc in _monotone_arcs(data)]
        arcs += pieces
    if len(arcs) != 4 or any(arcs[k][-1] != arcs[(k + 1) % 4][0] for k in range(4)):
        return None
    # rotate so that the bottom side (s increasing at constant t) comes first
    for k in range(4):
        b, r, t, l = arcs[k:] + arcs[:k]
        if (all(p[1] == b[0][1] for p in b) and b[-1][0] > b[0][0]
                and all(p[0] == r[0][0] for p in r) and r[-1][1] > r[0][1]
                and all(p[1] == t[0][1] for p in t) and t[-1][0] < t[0][0]
                and all(p[0] == l[0][0] for p in l) and l[-1][1] < l[0][1]):
            return (l[0][0], b[0][1]), (r[0][0], t[0][1]), [b, r, t, l]
        if (all(p[0] == b[0][0] for p in b) and b[-1][1] > b[0][1]
                and all(p[1] == r[0][1] for p in r) and r[-1][0] > r[0][0]
                and all(p[0] == t[0][0] for p in t) and t[-1][1] < t[0][1]
                and all(p[1] == l[0][1] for p in l) and l[-1][0] < l[0][0]):
            return 'clockwise'           # left side up, top side right, ...
    return None


def _draw_surface(nurb, surfaces, gl, loops=()):
    quilts = []
    for sknots, tknots, ctl, sorder, torder, type_ in surfaces:
        if type_ not in _MAPS:
            nurb._nurbs_error(35)
            return
        if not (_check_knots(nurb, sknots, sorder, ctl.shape[0])
                and _check_knots(nurb, tknots, torder, ctl.shape[1])):
            return
        quilts.insert(0, _to_bezier([sknots, tknots], [sorder, torder], ctl, type_))
    if not quilts:
        return
    if any(_culled(nurb, q, q.all_patches()) for q in quilts):
        return        # Subdivider::drawSurfaces: the whole surface, before any GL call
    s_lo, s_hi, sb = _range(quilts, 0)
    t_lo, t_hi, tb = _range(quilts, 1)
    trim = None
    if loops:
        nurbs_trims = any(kind == 'nurbs' for loop in loops for kind, _, _ in loop)
        geo_step = _geo_stepsize(nurb, quilts, sb, tb) if nurbs_trims else None
        trim = _rectangle_trim(loops, geo_step)
        strips = None
        if trim is None and nurb.display == GLU_OUTLINE_PATCH:
            strips = _outline_loops(nurb, loops, geo_step, sb, tb)
        polygons = [_loop_points(loop, geo_step) for loop in loops]
        if (strips is None and nurb.display != GLU_OUTLINE_PATCH
                and all(p is not None and _signed_area(p) < 0.0 for p in polygons)):
            _only_holes(nurb, gl, quilts, polygons, sb, tb)
            return
        if strips is not None:
            out = _TessSurface(nurb, gl) if nurb.mode == GLU_NURBS_TESSELLATOR else _Out(gl)
            out.begin_surface(True)
            _download(nurb, out, quilts, (sb[0], tb[0]), (sb[1], tb[1]))
            for strip in strips:
                out.strip(GL_LINE_STRIP, strip)
            out.end_surface()
            return
        if trim == 'clockwise':
            return                       # a lone hole: libGLU draws nothing, no error
        if (trim is None and len(sb) == 2 and len(tb) == 2 and not nurb.culling
                and nurb.display != GLU_OUTLINE_PATCH and all(p is not None for p in polygons)
                and any(_signed_area(p) < 0.0 for p in polygons)
                and all(sb[0] <= q[0] <= sb[1] and tb[0] <= q[1] <= tb[1]
                        for p in polygons for q in p)):
            out = _TessSurface(nurb, gl) if nurb.mode == GLU_NURBS_TESSELLATOR else _Out(gl)
            if _draw_holes(nurb, out, quilts, [_closed(p) for p in polygons],
                           [(li, pieces) for li, loop in enumerate(loops)
                            for pieces in _curve_pieces(loop, geo_step)],
                           (sb[0], tb[0]), (sb[1], tb[1]),
                           GL_LINE if nurb.display != GLU_FILL else GL_FILL):
                return
        # a side along a breakpoint (libGLU's "unknown" arcs) is not reproduced
        if trim is None or any(x in (trim[0][k], trim[1][k]) for k in (0, 1)
                               for x in (sb, tb)[k][1:-1]):
            trim = None
            nurb._unsupported('trimming curves other than one counter-clockwise axis-aligned '
                              'rectangle (pwl or order-2 curves) are ignored (surface drawn '
                              'untrimmed)')
    # the loop: makeBorderTrim's (unsampled) or the trim's, arcs listed as Bin holds them
    if trim is None:
        loop = ((s_lo, t_lo), (s_hi, t_hi), [None] * 4, (L, T, R, B))
    else:
        loop = trim[0], trim[1], trim[2], (L, T, R, B)
    bins = _breakpoint_bins(loop, sb, tb)
    # OPTIMIZE_UNTRIMED_CASE: only without trimming curves
    optimize = nurb.domain_distance and nurb.display != GLU_OUTLINE_PATCH and not loops
    wire = nurb.display != GLU_FILL
    mesh_mode = GL_LINE if wire else GL_FILL
    out = _TessSurface(nurb, gl) if nurb.mode == GLU_NURBS_TESSELLATOR else _Out(gl)
    out.begin_surface(wire)
    for i in range(len(sb) - 1):
        for j in range(len(tb) - 1):
            a, b = (sb[i], tb[j]), (sb[i + 1], tb[j + 1])
            leaf = bins.get((i, j))
            if leaf is None:
                continue          # splitInS/splitInT: an empty bin loads no maps
            patches = _download(nurb, out, quilts, a, b)
            srange, trange = f32(b[0] - a[0]), f32(b[1] - a[1])
            if optimize:
                nu = int(nurb.s_steps * srange)
                nv = int(nurb.t_steps * trange)
                out.grid2(max(nu, 1), a[0], b[0], max(nv, 1), b[1], a[1], mesh_mode)
                continue
            _draw_patch(nurb, out, patches, a, b, srange, trange, mesh_mode, leaf)
    out.end_surface()


def _download(nurb, out, quilts, a, b):
    """Quilt::downloadAll: each map's Bezier patch over [a, b] to GL (glMap2f + glEnable),
    in quilt order; returns [(quilt, control points)]."""
    patches = []
    for q in quilts:
        js = (q.segment(0, a[0], b[0]), q.segment(1, a[1], b[1]))
        cp = q.patch(js)
        qa = (q.breakpoints(0)[js[0]], q.breakpoints(1)[js[1]])
        qb = (q.breakpoints(0)[js[0] + 1], q.breakpoints(1)[js[1] + 1])
        if qa != a or qb != b:
            nurb._unsupported('maps with different breakpoints are not implemented')
        out.map2(q.type, qa, qb, cp[:, :, :q.ncoords])
        patches.append((q, cp))
    return patches


def _only_holes(nurb, gl, quilts, polygons, sb, tb):
    """A trim of clockwise loops only (not with GLU_OUTLINE_PATCH, which outlines them:
    _outline_loops): libGLU draws nothing and posts no error, but its
    tessellation stops part way, after Backend::bgnsurf and before endsurf (measured on
    libGLU 9.0: the glPushAttrib(GL_EVAL_BIT) is never popped, the polygon modes stay
    GL_FILL / GL_LINE), and when every loop lies strictly inside one Bezier patch the
    first such patch's maps are loaded and enabled (Quilt::downloadAll in splitInT)
    before it stops; a loop on or across a breakpoint stops it before any map."""
    out = _TessSurface(nurb, gl) if nurb.mode == GLU_NURBS_TESSELLATOR else _Out(gl)
    out.begin_surface(nurb.display != GLU_FILL)
    cells = []
    for poly in polygons:
        cell = []
        for k, bpts in enumerate((sb, tb)):
            lo, hi = min(p[k] for p in poly), max(p[k] for p in poly)
            inside = [i for i in range(len(bpts) - 1) if bpts[i] < lo and hi < bpts[i + 1]]
            if not inside:
                return
            cell.append(inside[0])
        cells.append(tuple(cell))
    i, j = min(cells)
    _download(nurb, out, quilts, (sb[i], tb[j]), (sb[i + 1], tb[j + 1]))


def _draw_patch(nurb, out, patches, a, b, srange, trange, mesh_mode, leaf):
    items = [(q, _sample_image(nurb, q, cp), _cull_image(nurb, q, cp)) for q, cp in patches]
    # ulinear / vlinear: the order of the first map (Patchlist::get_uorder)
    linear = (patches[0][0].specs[0].order == 2, patches[0][0].specs[1].order == 2)
    _sampling_split(nurb, out, items, a, b, leaf, MAX_SUBDIVISIONS, 0, mesh_mode, linear)


def _subdivide2(pts, d, param):
    """Mapdesc::subdivide of a patch along ``param``: (lower, upper) control points."""
    lower, upper = np.empty_like(pts), np.empty_like(pts)
    if param == 0:
        for j in range(pts.shape[1]):
            lower[:, j], upper[:, j] = _subdivide1(pts[:, j], d)
    else:
        for i in range(pts.shape[0]):
            lower[i], upper[i] = _subdivide1(pts[i], d)
    return lower, upper


def _cut_side(side, c, value):
    """intersect.cc arc_split of a sampled axis-aligned side at coordinate ``c`` = value:
    (first part, second part, degenerate triangle or None) in the side's own order,
    sharing the vertex on the cut: a vertex already there, or one interpolated (on an
    isoparametric side the other coordinate is copied), and then the triangle (vertex
    after, new vertex, vertex before) that libGLU draws over the split edge when
    showing degenerate triangles."""
    for k, p in enumerate(side):
        if p[c] == value:
            return side[:k + 1], side[k:], None
    forward = side[-1][c] > side[0][c]
    k = next(k for k in range(1, len(side))
             if (side[k][c] > value if forward else side[k][c] < value))
    other = side[k][1 - c]
    point = (value, other) if c == 0 else (other, value)
    return side[:k] + [point], [point] + side[k:], [side[k], point, side[k - 1]]


B, R, T, L = range(4)          # a loop's sides: bottom, right, top, left
# Subdivider::split of a rectangular bin, its arcs listed head first as Bin keeps them
# (addarc pushes at the head; partition, classify_*, join_s/join_t and the last loop of
# split add in a fixed order, so the new order does not depend on the old one but where
# the cut misses the bin): the orders of the two bins ...
_CUT_ORDERS = {0: ((B, R, T, L), (T, L, B, R)),     # an s cut: left bin, right bin
               1: ((R, T, L, B), (L, B, R, T))}     # a t cut: lower bin, upper bin
# ... and of the one bin when the cut runs along one of its sides (that side goes to
# Bin::adopt, after its successor): at the low side / at the high side
_EDGE_ORDERS = {0: ((T, B, L, R), (B, T, R, L)), 1: ((L, R, B, T), (R, L, T, B))}


def _split_bin(bin_, param, mid, out=None):
    """Subdivider::split of a rectangular loop ``bin_`` = (lo, hi, sides, order) at the
    isoparametric line ``param`` = mid: (bin below, bin above), either None if empty.
    The new sides along the cut are unsampled (ArcTessellator::bezier).  With ``out``
    (showDegenerate, i.e. in samplingSplit) the degenerate triangles of split edges are
    drawn, in the bin's order."""
    lo, hi, sides, order = bin_
    if mid < lo[param] or mid > hi[param]:   # partition re-adds every arc: order reversed
        moved = (lo, hi, sides, tuple(reversed(order)))
        return (None, moved) if mid < lo[param] else (moved, None)
    if mid == lo[param]:
        return None, (lo, hi, sides, _EDGE_ORDERS[param][0])
    if mid == hi[param]:
        return (lo, hi, sides, _EDGE_ORDERS[param][1]), None
    low_hi = (mid, hi[1]) if param == 0 else (hi[0], mid)
    up_lo = (mid, lo[1]) if param == 0 else (lo[0], mid)
    crossing = (B, T) if param == 0 else (R, L)
    pieces = {}
    for side in order:
        if side in crossing and sides[side] is None:
            pieces[side] = (None, None)          # not sampled yet: a shorter bezier arc
        elif side in crossing:
            first, second, triangle = _cut_side(sides[side], param, mid)
            # bottom and right run up, top and left down: which part is below the cut
            pieces[side] = (first, second) if side in (B, R) else (second, first)
            if out is not None and triangle is not None:
                out.fan(triangle)
    low, up = list(sides), list(sides)
    for side in crossing:
        low[side], up[side] = pieces[side]
    if param == 0:
        low[R], up[L] = None, None
    else:
        low[T], up[B] = None, None
    return ((lo, low_hi, low, _CUT_ORDERS[param][0]), (up_lo, hi, up, _CUT_ORDERS[param][1]))


def _breakpoint_bins(bin_, sb, tb):
    """Subdivider::splitInS / splitInT: the loop cut along every breakpoint (no
    degenerate triangles there), {(i, j): bin of patch [sb[i], sb[i+1]] x [tb[j], ...]}."""
    found = {}

    def split_in(param, b, start, end, i_s):
        pts = (sb, tb)[param]
        if b is None:
            return
        if start != end:
            i = start + (end - start) // 2
            low, up = _split_bin(b, param, pts[i])
            split_in(param, low, start, i, i_s)
            split_in(param, up, i + 1, end, i_s)
        elif 0 < start < len(pts):
            if param == 0:
                split_in(1, b, 0, len(tb), start - 1)
            else:
                found[(i_s, start - 1)] = b

    split_in(0, bin_, 0, len(sb), None)
    return found


def _combined_steps(nurb, items, srange, trange):
    """Patchlist::getstepsize over the maps (items: quilt, sampling-space points, ...):
    the smallest steps, and whether to subdivide (Patchlist::needsSamplingSubdivision
    looks at s only, for both directions)."""
    ps, pt = _Spec(srange), _Spec(trange)
    need = False
    for q, spts, *_ in items:
        qs, qt = _patch_steps(nurb, q, spts, srange, trange)
        ps.step = min(ps.step, qs.step, key=float)
        ps.side0 = min(ps.side0, qs.side0, key=float)
        ps.side1 = min(ps.side1, qs.side1, key=float)
        pt.step = min(pt.step, qt.step, key=float)
        pt.side0 = min(pt.side0, qt.side0, key=float)
        pt.side1 = min(pt.side1, qt.side1, key=float)
        need = need or qs.needs
    return ps, pt, need


def _sampling_split(nurb, out, items, a, b, leaf, subdivisions, param, mesh_mode, linear):
    """Subdivider::samplingSplit for one Bezier patch (range a..b, one item per map:
    quilt, sampling-space and culling-space control points) and its loop ``leaf``
    (lo, hi, [bottom, right, top, left], a side None until sampled, Bin order)."""
    if any(_rejected(cimg) for _, _, cimg in items):
        return        # Patchlist::cullCheck (the maps are loaded)
    # Patch::cullCheck keeps CULL_TRIVIAL_ACCEPT (every point inside every plane): such a
    # patch is not checked again, nor are its culling points subdivided
    items = [(q, spts, None if cimg is None or _all_inside(cimg) else cimg)
             for q, spts, cimg in items]
    ps, pt, need = _combined_steps(nurb, items, f32(b[0] - a[0]), f32(b[1] - a[1]))
    lo, hi, given, order = leaf
    # Subdivider::tessellation: the sides not yet sampled (borders, cuts) at this
    # patch's side rates; sampled ones (the trim's, or a parent's) stay as they are
    sides = _border(lo[0], hi[0], lo[1], hi[1], pt.side1, ps.side1, pt.side0, ps.side0)
    sides = [g if g is not None else side for g, side in zip(given, sides)]
    if nurb.display == GLU_OUTLINE_PATCH:
        _outline(out, sides)
        return
    if need and subdivisions > 0:
        # both directions "need" it, so the split alternates, t first
        param = 1 - param
        mid = f32((a[param] + b[param]) * f32(0.5))
        d = f32(f32(mid - a[param]) / f32(b[param] - a[param]))
        lower, upper = [], []
        for q, spts, cimg in items:
            (slo, sup), (clo, cup) = ((None, None) if pts is None else _subdivide2(pts, d, param)
                                      for pts in (spts, cimg))
            lower.append((q, slo, clo))
            upper.append((q, sup, cup))
        low_leaf, up_leaf = _split_bin((lo, hi, sides, order), param, mid, out)
        b_low = (mid, b[1]) if param == 0 else (b[0], mid)
        a_up = (mid, a[1]) if param == 0 else (a[0], mid)
        if low_leaf is not None:
            _sampling_split(nurb, out, lower, a, b_low, low_leaf, subdivisions - 1, param,
                            mesh_mode, linear)
        if up_leaf is not None:
            _sampling_split(nurb, out, upper, a_up, b, up_leaf, subdivisions - 1, param,
                            mesh_mode, linear)
        return
    _slice(out, tuple(sides), ps.step, pt.step, linear[0], linear[1], mesh_mode)


# ----------------------------------------------------------------------------- holes
# An outer loop with holes (GLU_FILL / GLU_OUTLINE_POLYGON, one Bezier patch, no sampling
# subdivision): libGLU's regions and grids, but not its triangulation between them.
def _area3(a, b, c):
    """polyUtil.cc area(): twice the signed area of (a, b, c), counter-clockwise > 0."""
    return ((float(b[0]) - float(a[0])) * (float(c[1]) - float(a[1]))
            - (float(c[0]) - float(a[0])) * (float(b[1]) - float(a[1])))


def _closed(pts):
    """A loop's points without the closing repeat of the first."""
    pts = [(f32(p[0]), f32(p[1])) for p in pts]
    while len(pts) > 1 and pts[-1] == pts[0]:
        pts.pop()
    return pts


def _junctions(poly):
    """(a, b, c) at each junction of the loop's monotone arcs (Subdivider::monotonize):
    b the junction, a the previous arc's tail, c this arc's head."""
    ring = poly + poly[:1]
    arcs = _monotone_arcs(ring)
    return [(arcs[k - 1][0], arcs[k][0], arcs[k][-1]) for k in range(len(arcs))]


def _irregular(polys, k):
    """Subdivider::findIrregularS (k = 0: the s values of reflex local t extrema, where
    the region is not t-monotone) and findIrregularT (k = 1: reflex local s extrema next
    to an arc parallel to the s axis), filtered (sorted, distinct)."""
    o = 1 - k
    found = set()
    for poly in polys:
        for a, b, c in _junctions(poly):
            if b[o] == a[o] and b[o] == c[o]:
                continue
            if not ((b[o] <= a[o] and b[o] <= c[o]) or (b[o] >= a[o] and b[o] >= c[o])):
                continue
            if k == 1 and a[1] != b[1] and b[1] != c[1]:
                continue
            if _area3(a, b, c) < 0.0:
                found.add(float(b[k]))
    return [f32(x) for x in sorted(found)]


def _cut_join(s, t_from, t_to, rate):
    """The pwl arc join_s puts along the cut s = const (ArcTessellator::pwl_right going
    up, pwl_left going down), without its first point."""
    lo, hi = min(t_from, t_to), max(t_from, t_to)
    _, right, _, left = _border(s, s, lo, hi, rate, rate, rate, rate)
    return (right if t_to > t_from else left)[1:]


def _split_s(polys, c, rate):
    """Subdivider::split of closed loops at s = c: (loops left of it, loops right of it),
    the crossings joined along the cut by pwl arcs at the t step ``rate``."""
    sides = ([], [])
    chains = ([], [])                   # (entry t, exit t, points) per side
    stops = set()                       # t of every loop point on the cut
    # a loop's edge along the cut (Subdivider::partition's "unknown" arc, which Bin::adopt
    # gives to the piece that runs along it): used there instead of a pwl join
    along = {(p[1], q[1]): [q] for poly in polys
             for p, q in zip(poly, poly[1:] + poly[:1]) if p[0] == c and q[0] == c}
    for poly in polys:
        ring = []
        n = len(poly)
        for i in range(n):
            p, q = poly[i], poly[(i + 1) % n]
            ring.append(p)
            if (p[0] - c) * (q[0] - c) < 0.0:
                # vert_interp: from the end below the cut
                lo_, hi_ = (p, q) if p[0] < q[0] else (q, p)
                t = lo_[1] if lo_[1] == hi_[1] else f32(
                    lo_[1] + f32(f32(f32(c - lo_[0]) / f32(hi_[0] - lo_[0]))
                                 * f32(hi_[1] - lo_[1])))
                ring.append((f32(c), t))
        where = [0 if p[0] < c else 1 if p[0] > c else None for p in ring]
        stops.update(p[1] for p, w in zip(ring, where) if w is None)
        m = len(ring)
        for side in (0, 1):
            if None not in where or all(w is None for w in where):
                if side in where:        # not on the cut: wholly on one side
                    sides[side].append(ring)
                continue
            # runs of points on this side, each from an on-cut point to the next one (the
            # same one for a loop touching the cut at a point)
            for i in range(m):
                if where[i] is None and where[(i + 1) % m] == side:
                    chain = [ring[i]]
                    j = (i + 1) % m
                    while where[j] == side:
                        chain.append(ring[j])
                        j = (j + 1) % m
                    chain.append(ring[j])
                    chains[side].append(chain)
    for side in (0, 1):
        todo = list(chains[side])
        while todo:
            first = todo.pop(0)
            loop, chain = [], first
            while True:
                loop += chain
                t_exit = chain[-1][1]
                # the left piece goes up the cut to the next entry, the right one down
                cands = [ch for ch in todo + [first]
                         if (ch[0][1] > t_exit if side == 0 else ch[0][1] < t_exit)]
                if not cands:
                    return None
                nxt = (min if side == 0 else max)(cands, key=lambda ch: ch[0][1])
                # (a loop touching the cut from the other side splits the join there)
                t_to = nxt[0][1]
                between = sorted(t for t in stops if min(t_exit, t_to) < t < max(t_exit, t_to))
                marks = [t_exit] + (between if t_to > t_exit else between[::-1]) + [t_to]
                for t0, t1 in zip(marks, marks[1:]):
                    loop += along.get((t0, t1)) or _cut_join(f32(c), t0, t1, rate)
                loop.pop()
                if nxt is first:
                    break
                todo.remove(nxt)
                chain = nxt
            sides[side].append(_dedupe(loop))
    return sides


def _dedupe(pts):
    out = []
    for p in pts:
        if not out or out[-1] != p:
            out.append(p)
    while len(out) > 1 and out[-1] == out[0]:
        out.pop()
    return out


def _unpinch(loop):
    """A loop that passes twice through a point (a hole touching a cut at a vertex)
    as the loops either side of that point."""
    seen = {}
    for i, p in enumerate(loop):
        if p in seen:
            j = seen[p]
            parts = [loop[j:i], loop[i:] + loop[:j]]
            if all(len(q) > 2 and _signed_area(q) > 0.0 for q in parts):
                return _unpinch(parts[0]) + _unpinch(parts[1])
        seen[p] = i
    return [loop]


def _hole_regions(polys, lo, hi, t_rate):
    """The monotone regions libGLU slices (Subdivider::monosplitInS: the loops cut at
    findIrregularS's s values strictly inside the patch, each cut joined at the t step):
    (the cuts, per piece between cuts its counter-clockwise loops), or None where that
    is not reproduced (a piece that monosplitInT would cut again, findIrregularT; a
    degenerate cut)."""
    cuts = [x for x in _irregular(polys, 0) if lo[0] < x < hi[0]]
    def mono(loops, start, end):
        """monosplitInS's order: the middle cut first (it decides the interpolated
        crossings of an edge that several cuts split)."""
        if start == end:
            return [loops]
        i = start + (end - start) // 2
        split = _split_s(loops, cuts[i], t_rate)
        if split is None:
            raise ValueError
        return mono(split[0], start, i) + mono(split[1], i + 1, end)
    try:
        pieces = mono(polys, 0, len(cuts))
    except ValueError:
        return None
    if any(_irregular(piece, 1) for piece in pieces):
        return None
    done = [[part for loop in piece for part in _unpinch(loop)] for piece in pieces]
    if any(len(p) < 3 or _signed_area(p) <= 0.0 for piece in done for p in piece):
        return None
    return cuts, done


def _grid_values(n, lo, hi):
    """gridWrap: n lines from lo to hi by accumulated float steps, the last set to hi."""
    d = f32(f32(hi - lo) / f32(n - 1))
    vals, x = [lo], lo
    for _ in range(1, n):
        x = f32(x + d)
        vals.append(x)
    vals[-1] = hi
    return vals


def _slice_region(poly, du, dv, linear, dlines=None):
    """Slicer::slice_new for one monotone region: its grid (bounding box, the interior
    sampling steps) and nurbtess's triangulation of it (_nurbtess.slice_region: the fans
    between grid and trim points, the rectangle blocks); None for a region left empty.
    Raises _nurbtess.NotReproduced where that is not ported."""
    us, vs = [p[0] for p in poly], [p[1] for p in poly]
    u_min, u_max, v_min, v_max = min(us), max(us), min(vs), max(vs)
    if u_max == u_min:
        return None
    mydu, mydv = abs(du), abs(dv)
    n_u = 2 if mydu > f32(u_max - u_min) else 3 + int(f32(u_max - u_min) / mydu)
    n_v = 2 if mydv >= f32(v_max - v_min) else 2 + int(f32(v_max - v_min) / mydv)
    u_vals, v_vals = _grid_values(n_u, u_min, u_max), _grid_values(n_v, v_min, v_max)
    fans, blocks = _nurbtess.slice_region(poly, u_vals, v_vals, *linear, dlines=dlines)
    return (n_u - 1, u_min, u_max, n_v - 1, v_max, v_min), fans, blocks


def _draw_region(out, region, mesh_mode):
    """evalStream (each fan a triangle fan), then evalRBArray: glMapGrid2 over the
    region's grid and a glEvalMesh2 row per block row (the lower line's inner indices)."""
    grid, fans, blocks = region
    for fan in fans:
        out.fan(fan)
    out.mapgrid2(*grid)
    n_v = grid[3] + 1
    for up, low, lefts, rights in blocks:
        for k, i in enumerate(range(up, low, -1)):
            out.mesh2(mesh_mode, lefts[k + 1], rights[k + 1], n_v - 1 - i, n_v - i)


def _slicing_order(regions, loops):
    """The regions of one piece in the order libGLU slices its loops (``loops``: each
    loop's arcs in Bin order, from _bins), each region matched to the loop sharing most
    of its points, with that loop's arcs (None where not matched); as found without."""
    order = []
    for arcs in loops or ():
        pts = {p for arc, _ in arcs for p in arc}
        best = max((k for k in range(len(regions)) if k not in [o for o, _ in order]),
                   key=lambda k: len(pts.intersection(regions[k])), default=None)
        if best is not None and pts.intersection(regions[best]):
            order.append((best, arcs))
    done = [o for o, _ in order]
    return order + [(k, None) for k in range(len(regions)) if k not in done]


def _dlines(poly, arcs):
    """arcLoopToDLineLoop for a region: its points as directedLines (lists of points, each
    ending where the next starts), one per linear arc (a join along a cut, two points,
    or collinear first, second and last points), one per segment of any other; from the
    loop's arcs as _bins holds them, or without them every segment a line but runs along
    a vertical line merged."""
    n = len(poly)
    if arcs is not None:
        starts = [a[0] for a, _ in arcs]
        if all(p in poly for p in starts):
            k0 = poly.index(starts[0])
            ring = poly[k0:] + poly[:k0]
            where = [ring.index(p) for p in starts] + [n]
            if where == sorted(where):
                out = []
                for (arc, join), a, b in zip(arcs, where, where[1:]):
                    pts = (ring + ring[:1])[a:b + 1]
                    if join or len(pts) == 2 or _nurbtess.area(pts[0], pts[1], pts[-1]) == 0.0:
                        out.append(pts)
                    else:
                        out += [pts[i:i + 2] for i in range(len(pts) - 1)]
                return out
    out = []
    for i in range(n):
        seg = [poly[i], poly[(i + 1) % n]]
        if out and seg[0][0] == seg[1][0] == out[-1][0][0] == out[-1][-1][0]:
            out[-1].append(seg[1])
        else:
            out.append(seg)
    return out


def _rect_sides(poly, arcs):
    """Slicer's is_rect for a region: its (bottom, right, top, left) sides when it is
    four axis-aligned arcs (``arcs``, the loop's arcs as _bins holds them; without them,
    any loop on its bounding box), else None."""
    if arcs is not None:
        ends = [(a[0], a[-1]) for a, _ in arcs]
        flat = [abs(float(f32(p[k] - q[k]))) <= 0.00001 for p, q in ends for k in (0, 1)]
        if len(arcs) != 4 or not all(flat[2 * i] or flat[2 * i + 1] for i in range(4)):
            return None
    us, vs = [p[0] for p in poly], [p[1] for p in poly]
    lo, hi = (min(us), min(vs)), (max(us), max(vs))
    if any(lo[0] < p[0] < hi[0] and lo[1] < p[1] < hi[1] for p in poly):
        return None
    corners = [lo, (hi[0], lo[1]), hi, (lo[0], hi[1])]
    if not all(c in poly for c in corners):
        return None
    n = len(poly)
    k = poly.index(lo)
    ring = poly[k:] + poly[:k] + [lo]
    cuts = [ring.index(c) for c in corners[1:]] + [n]
    starts = [0] + cuts[:-1]
    if cuts != sorted(cuts):
        return None
    return tuple(ring[a:b + 1] for a, b in zip(starts, cuts))


def _draw_holes(nurb, out, quilts, polys, curves, a, b, mesh_mode):
    """One patch [a, b] trimmed by an outer loop with holes: False (before any GL call)
    where this is not done (sampling subdivision, cuts _hole_regions does not make, a
    triangulation _nurbtess does not port).  ``curves``: the trim's arcs as
    _curve_pieces gives them, loop by loop, for the order of the degenerate triangles
    monosplitInS draws over the edges its cuts split (_bins)."""
    items = [(q, _sample_image(nurb, q, q.patch((0, 0))), None) for q in quilts]
    ps, pt, need = _combined_steps(nurb, items, f32(b[0] - a[0]), f32(b[1] - a[1]))
    if need:
        return False
    found = _hole_regions(polys, a, b, pt.step)
    if found is None:
        return False
    cuts, pieces = found
    # ulinear / vlinear: the order of the first map (Patchlist::get_uorder)
    linear = (quilts[0].specs[0].order == 2, quilts[0].specs[1].order == 2)
    try:
        events = _bins.monosplit_events(curves, (a[0], b[0]), (a[1], b[1]), cuts)
    except (_bins.NotReproduced, ValueError, IndexError, AttributeError, TypeError):
        events = [('leaf', k, None) for k in range(len(pieces))]
        nurb._unsupported('trimming with holes: the degenerate triangles libGLU draws '
                          'over the edges its monotone cuts split are left out')
    # each piece's loops in slicing order, a rectangle (is_rect) by its sides, any other
    # region by nurbtess's triangulation
    todo = []
    try:
        for event in events:
            if event[0] == 'leaf':
                for k, arcs in _slicing_order(pieces[event[1]], event[2]):
                    poly = pieces[event[1]][k]
                    sides = _rect_sides(poly, arcs)
                    todo.append(('rect', sides) if sides is not None else
                                ('region', _slice_region(poly, ps.step, pt.step, linear,
                                                         _dlines(poly, arcs))))
            else:
                todo.append(event)
    except (_nurbtess.NotReproduced, IndexError, ValueError, ZeroDivisionError):
        return False             # (a port's assumption broken by odd loops: untrimmed)
    out.begin_surface(nurb.display != GLU_FILL)
    _download(nurb, out, quilts, a, b)
    for kind, what in todo:
        if kind == 'tri':
            out.fan(what)
        elif kind == 'rect':
            _slice(out, what, ps.step, pt.step, linear[0], linear[1], mesh_mode)
        elif what is not None:
            _draw_region(out, what, mesh_mode)
    out.end_surface()
    return True


# ----------------------------------------------------------------------------- curves
def _subdivide1(pts, d):
    """Mapdesc::subdivide for a curve: returns (lower, upper) control points."""
    src = pts.copy()
    mv = f32(ONE32 - d)
    n = len(src)
    lower = np.empty_like(src)
    for k in range(n):
        lower[k] = src[0]
        for q in range(n - 1 - k):
            src[q] = mv * src[q] + d * src[q + 1]
    return lower, src


def _curve_steps(nurb, quilt, spts, rng):
    """Curve::getstepsize + clamp: (stepsize, needs subdivision)."""
    sampled = quilt.type in _SAMPLED
    maxrate = nurb.s_steps
    method = nurb.sampling if sampled else None

    def setstep(m):
        st = f32(rng / m) if m >= 1.0 else rng
        return st, st

    if method == GLU_DOMAIN_DISTANCE:
        step, minstep = setstep(maxrate * rng)
    elif not sampled:
        step, minstep = rng, ZERO32     # needsSampling off: range, nothing to subdivide
    else:
        tmp = _project(spts) if spts is not None else None
        if tmp is None:
            step, minstep = setstep(maxrate)
        else:
            # curve.cc: only the screen-space methods measure the curve; the object-space
            # ones take the fixed rate (isParametricDistanceSampling and
            # isPathLengthSampling are false for them)
            minstep = f32(rng / maxrate) if maxrate > 0.0 else ZERO32
            if method == GLU_PARAMETRIC_ERROR:
                # sqrtf(8.0 * t / d), t the *sampling* tolerance (N_PIXEL_TOLERANCE)
                d = _velocity1(tmp, 2, rng)
                with np.errstate(divide='ignore', invalid='ignore'):
                    step = np.sqrt(f32(np.float64(nurb.tolerance) * 8.0 / np.float64(d))) \
                        if d > 0.0 else rng
            elif method == GLU_PATH_LENGTH:
                d = _velocity1(tmp, 1, rng)
                step = f32(nurb.tolerance / d) if d > 0.0 else rng
            else:
                step, minstep = setstep(maxrate)
    if step < minstep:
        step = f32(ZERO32 * minstep)    # Curve::clamp with clampfactor 0
    return step, step < minstep


def _curve_split(nurb, out, curves, r0, r1, subdivisions):
    if any(_rejected(cpts) for _, _, cpts in curves):
        return        # Subdivider::samplingSplit: Curvelist::cullCheck, at every level
    rng = f32(r1 - r0)
    step, need = rng, False
    for q, spts, _ in curves:
        st, nd = _curve_steps(nurb, q, spts, rng)
        step = min(step, st, key=float)
        if nd:
            need = True
            break
    if need and subdivisions > 0:
        mid = f32((r0 + r1) * f32(0.5))
        d = f32(f32(mid - r0) / rng)
        lower, upper = [], []
        for q, spts, cpts in curves:
            # Curve::Curve(upper, value, lower): both point sets are split at d
            (slo, sup), (clo, cup) = ((None, None) if pts is None else _subdivide1(pts, d)
                                      for pts in (spts, cpts))
            lower.append((q, slo, clo))
            upper.append((q, sup, cup))
        _curve_split(nurb, out, lower, r0, mid, subdivisions - 1)
        _curve_split(nurb, out, upper, mid, r1, subdivisions - 1)
        return
    nu = 1 + int(f32(rng / step))
    out.mapgrid1(nu, r0, r1)
    out.mesh1(0, nu)


def _draw_curve(nurb, curves, gl):
    quilts = []
    for knots, ctl, order, type_ in curves:
        if type_ not in _MAPS:
            nurb._nurbs_error(35)
            return
        if not _check_knots(nurb, knots, order, ctl.shape[0]):
            return
        quilts.insert(0, _to_bezier([knots], [order], ctl, type_))
    if not quilts:
        return
    lo, hi, bpts = _range(quilts, 0)
    out = _TessCurve(nurb, gl) if nurb.mode == GLU_NURBS_TESSELLATOR else _GLCurve(gl)
    out.begin_curve()
    for i in range(len(bpts) - 1):
        a, b = bpts[i], bpts[i + 1]
        segs = []
        for q in quilts:
            j = q.segment(0, a, b)
            cp = q.patch((j,))
            out.map1(q.type, q.breakpoints(0)[j], q.breakpoints(0)[j + 1], cp[:, :q.ncoords])
            spts = None
            if q.type in _SAMPLED:
                spts = np.stack([_xform(nurb.smat, p, q.rational) for p in cp])
            segs.append((q, spts, _cull_image(nurb, q, cp)))     # (as Curve::Curve keeps them)
        _curve_split(nurb, out, segs, a, b, MAX_SUBDIVISIONS)
    out.end_curve()


class _GLCurve:
    """GLU_NURBS_RENDERER: OpenGLCurveEvaluator's GL calls."""

    def __init__(self, gl):
        self.gl = gl

    def begin_curve(self):
        self.gl.glPushAttrib(GL_EVAL_BIT)

    def map1(self, type_, u0, u1, pts):
        self.gl.glMap1f(type_, float(u0), float(u1), np.ascontiguousarray(pts))
        self.gl.glEnable(type_)

    def mapgrid1(self, nu, u0, u1):
        self.gl.glMapGrid1f(nu, float(u0), float(u1))

    def mesh1(self, lo, hi):
        self.gl.glEvalMesh1(GL_LINE, lo, hi)

    def end_curve(self):
        self.gl.glPopAttrib()


# ----------------------------------------------------------------------------- tessellator
# GLU_NURBS_TESSELLATOR: the same primitives, handed to the GLU_NURBS_* callbacks with the
# points evaluated by libGLU itself (interface/insurfeval.cc, incurveeval.cc), in float.
GLU_NURBS_BEGIN, GLU_NURBS_VERTEX, GLU_NURBS_NORMAL, GLU_NURBS_COLOR = 100164, 100165, 100166, 100167
GLU_NURBS_TEXTURE_COORD, GLU_NURBS_END = 100168, 100169
_DATA = 6                     # GLU_NURBS_X_DATA = GLU_NURBS_X + 6
# map type -> evaluator slot (0 vertex, 1 normal, 2 color, 3 texture coordinate),
# bezierPatchMeshPutPatch / OpenGLCurveEvaluator::map1f
_SLOTS = {0x0DB7: 0, 0x0DB8: 0, 0x0DB2: 1, 0x0DB1: 2, 0x0DB0: 2, 0x0DB3: 3, 0x0DB4: 3,
          0x0DB5: 3, 0x0DB6: 3,
          0x0D97: 0, 0x0D98: 0, 0x0D92: 1, 0x0D91: 2, 0x0D90: 2, 0x0D93: 3, 0x0D94: 3,
          0x0D95: 3, 0x0D96: 3}
# AVOID_ZERO_NORMAL (insurfeval.cc): a partial this small is taken as zero
MYZERO, MYDELTA = 0.000001, 0.001


def _bernstein(order, x, deriv=False):
    """inPreEvaluate / inPreEvaluateWithDeriv: the Bernstein polynomials of degree
    order-1 at x (and their derivatives, unscaled by the degree, as libGLU leaves them),
    by the (1-x, x) recurrence in float."""
    one_minus = f32(ONE32 - x)

    def step(c, upto):
        for i in range(len(c), upto):
            old = c[0] * x
            c[0] = one_minus * c[0]
            for j in range(1, i):
                temp = old
                old = c[j] * x
                c[j] = temp + one_minus * c[j]
            c.append(old)
        return c

    if order == 1:
        return ([ONE32], [ZERO32]) if deriv else [ONE32]
    c = [one_minus, x]
    if not deriv:
        return step(c, order)
    if order == 2:
        return c, [f32(-1.0), ONE32]
    step(c, order - 1)
    d = [-c[0]] + [f32(c[j - 1] - c[j]) for j in range(1, order - 1)] + [c[order - 2]]
    return step(c, order), d


class _EvalMachine:
    """surfEvalMachine / curveEvalMachine: one Bezier map, control points
    [uorder][vorder][k] (curves: [uorder][k])."""

    def __init__(self, lo, hi, pts):
        self.lo, self.hi = lo, hi           # (u1[, v1]), (u2[, v2])
        self.pts = np.ascontiguousarray(pts, f32)
        self.k = self.pts.shape[-1]

    def _prime(self, i, x):
        return f32(f32(x - self.lo[i]) / f32(self.hi[i] - self.lo[i]))

    def point(self, u, v=None):
        """inDoDomain2EM / inDoDomain1: the map's value, accumulated as libGLU does."""
        ucoeff = _bernstein(self.pts.shape[0], self._prime(0, u))
        if v is None:
            out = np.zeros(self.k, f32)
            for row in range(len(ucoeff)):
                out = out + ucoeff[row] * self.pts[row]
            return out
        vcoeff = _bernstein(self.pts.shape[1], self._prime(1, v))
        out = np.zeros(self.k, f32)
        for row in range(len(ucoeff)):
            p = vcoeff[0] * self.pts[row, 0]
            for col in range(1, len(vcoeff)):
                p = p + vcoeff[col] * self.pts[row, col]
            out = out + ucoeff[row] * p
        return out

    def derivs(self, u, v):
        """inDoDomain2WithDerivsEM: (point, d/du, d/dv)."""
        uc, ucd = _bernstein(self.pts.shape[0], self._prime(0, u), True)
        vc, vcd = _bernstein(self.pts.shape[1], self._prime(1, v), True)
        pt, du, dv = (np.zeros(self.k, f32) for _ in range(3))
        for row in range(len(uc)):
            p = vc[0] * self.pts[row, 0]
            pdv = vcd[0] * self.pts[row, 0]
            for col in range(1, len(vc)):
                p = p + vc[col] * self.pts[row, col]
                pdv = pdv + vcd[col] * self.pts[row, col]
            pt = pt + uc[row] * p
            du = du + ucd[row] * p
            dv = dv + uc[row] * pdv
        return pt, du, dv


def _first_partials(p, pu, pv):
    """inComputeFirstPartials: the partials of (x/w, y/w, z/w), times w*w, in place."""
    for d in (pu, pv):
        d[:3] = d[:3] * p[3] - d[3] * p[:3]


def _unit_normal(pu, pv):
    """inComputeNormal2: pu x pv, divided by its length (sqrt in double) unless zero."""
    n = np.array([pu[1] * pv[2] - pu[2] * pv[1], pu[2] * pv[0] - pu[0] * pv[2],
                  pu[0] * pv[1] - pu[1] * pv[0]], f32)
    mag = f32(np.sqrt(np.float64(n[0] * n[0] + n[1] * n[1] + n[2] * n[2])))
    if mag > 0.0:
        n = n / mag
    return n


def _small(d):
    return all(abs(float(x)) <= MYZERO for x in d[:3])


class _TessEmitter:
    """The callbacks of one nurbs object, called with PyOpenGL's argument types."""

    def __init__(self, nurb):
        self.nurb = nurb
        # bgnmap2f: normals are computed from the partials when a normal callback is set
        self.auto_normal = any(nurb.callbacks.get(w) is not None
                               for w in (GLU_NURBS_NORMAL, GLU_NURBS_NORMAL + _DATA))

    def call(self, which, *args):
        self.nurb._callback(which, which + _DATA, *args)

    def begin(self, mode):
        self.call(GLU_NURBS_BEGIN, int(mode))

    def end(self):
        self.call(GLU_NURBS_END)

    def vec(self, which, values, size):
        out = np.zeros(size, f32)
        n = min(size, len(values))
        out[:n] = values[:n]
        self.call(which, out)

    def texcoord(self, values):
        import ctypes
        buf = (ctypes.c_float * 4)(*[float(x) for x in values[:4]])
        self.call(GLU_NURBS_TEXTURE_COORD, ctypes.cast(buf, ctypes.POINTER(ctypes.c_float)))


class _TessCurve:
    """OpenGLCurveEvaluator with output_triangles: maps kept, meshes evaluated at once."""

    def __init__(self, nurb, gl):
        self.gl, self.emit = gl, _TessEmitter(nurb)
        self.maps = [None] * 4           # vertex_flag ... texcoord_flag: reset per curve
        self.grid = (0, ZERO32, ZERO32)

    def begin_curve(self):
        pass                             # bgnmap1f: no glPushAttrib when calling back

    def end_curve(self):
        pass                             # endmap1f: so the glEnable(map)s stay

    def map1(self, type_, u0, u1, pts):
        self.maps[_SLOTS[type_]] = _EvalMachine((u0,), (u1,), pts)
        self.gl.glEnable(type_)          # enable() is a GL call in both modes

    def mapgrid1(self, nu, u0, u1):
        self.grid = (int(nu), f32(u0), f32(u1))

    def mesh1(self, lo, hi):
        """inMapMesh1f: one GL_LINE_STRIP, u = u0 + i*du (u1 itself at i == nu)."""
        nu, u0, u1 = self.grid
        if nu == 0:
            return
        du = f32(f32(u1 - u0) / f32(nu))
        self.emit.begin(GL_LINE_STRIP)
        for i in range(lo, hi + 1):
            self.point(u1 if i == nu else f32(u0 + f32(i) * du))
        self.emit.end()

    def point(self, u):
        """inDoEvalCoord1: texture, colour, normal, vertex; the vertex not divided by w."""
        vert, norm, color, tex = self.maps
        if tex is not None:
            self.emit.texcoord(tex.point(u))
        if color is not None:
            self.emit.vec(GLU_NURBS_COLOR, color.point(u), 4)
        if norm is not None:
            self.emit.vec(GLU_NURBS_NORMAL, norm.point(u), 3)
        if vert is not None:
            self.emit.vec(GLU_NURBS_VERTEX, vert.point(u), 3)


class _TessSurface:
    """OpenGLSurfaceEvaluator with output_triangles: per Bezier patch a bezierPatchMesh
    (its maps and the (u, v) of its strips); at the end of the surface the meshes are
    evaluated newest first (bezierPatchMeshListInsert puts each at the list's head)."""

    def __init__(self, nurb, gl):
        self.gl, self.emit = gl, _TessEmitter(nurb)
        self.meshes = []                 # newest last; evaluated reversed
        self.grid = (0, ZERO32, ZERO32, 0, ZERO32, ZERO32)

    def begin_surface(self, wire):
        self.gl.glPushAttrib(GL_EVAL_BIT)          # bgnmap2f; no polygon mode here

    def map2(self, type_, a, b, pts):
        slot = _SLOTS[type_]
        if not self.meshes or self.meshes[-1]['maps'][slot] is not None:
            self.meshes.append({'maps': [None] * 4, 'strips': []})
        self.meshes[-1]['maps'][slot] = _EvalMachine(a, b, pts)
        self.gl.glEnable(type_)

    def strip(self, mode, coords):
        if coords and self.meshes:                 # bezierPatchMeshEndStrip skips empties
            self.meshes[-1]['strips'].append((mode, [(f32(u), f32(v)) for u, v in coords]))

    def fan(self, coords):
        self.strip(GL_TRIANGLE_FAN, coords)

    def grid2(self, nu, u0, u1, nv, v0, v1, mode):
        """mapgrid2f + mapmesh2f over the whole grid."""
        self.mapgrid2(nu, u0, u1, nv, v0, v1)
        self.mesh2(mode, 0, nu, 0, nv)

    def mapgrid2(self, nu, u0, u1, nv, v0, v1):
        self.grid = (int(nu), f32(u0), f32(u1), int(nv), f32(v0), f32(v1))

    def mesh2(self, mode, i0, i1, j0, j1):
        """inMapMesh2f: quad strips along the grid's longer direction (the whole grid's,
        not the mesh's: a row of a tall grid is one strip along u)."""
        nu, u0, u1, nv, v0, v1 = self.grid
        if nu == 0 or nv == 0:
            return
        du = f32(f32(u1 - u0) / f32(nu))
        dv = f32(f32(v1 - v0) / f32(nv))

        def at(i, n, lo, hi, d):
            return hi if i == n else f32(lo + f32(i) * d)

        # u strips (u_i, v), (u_i+1, v) with v going down, or v strips (u, v_j+1), (u, v_j)
        # with u going down
        o = 0 if nu >= nv else 1
        axes = ((nu, u0, u1, du), (nv, v0, v1, dv))
        (n_o, lo_o, hi_o, d_o), (n_i, lo_i, hi_i, d_i) = axes[o], axes[1 - o]
        (o0, o1), (k0, k1) = ((i0, i1), (j0, j1))[o], ((i0, i1), (j0, j1))[1 - o]
        for i in range(o0, o1):
            a0, a1 = at(i, n_o, lo_o, hi_o, d_o), at(i + 1, n_o, lo_o, hi_o, d_o)
            coords = []
            for j in range(k1, k0 - 1, -1):
                x = at(j, n_i, lo_i, hi_i, d_i)
                coords += [(a0, x), (a1, x)] if o == 0 else [(x, a1), (x, a0)]
            self.strip(GL_QUAD_STRIP, coords)

    def end_surface(self):
        """endmap2f: inBPMListEvalEM, then glPopAttrib."""
        flags = [None] * 4               # the evaluator machines persist across meshes
        for mesh in reversed(self.meshes):
            for slot, m in enumerate(mesh['maps']):
                if m is not None:
                    flags[slot] = m
            for mode, coords in mesh['strips']:
                self.emit.begin(mode)
                for u, v in coords:
                    self.point(flags, u, v)
                self.emit.end()
        self.gl.glPopAttrib()

    def point(self, maps, u, v):
        """inDoEvalCoord2EM."""
        vert, norm, color, tex = maps
        emit = self.emit
        if tex is not None:
            emit.texcoord(tex.point(u, v))
        if color is not None:
            emit.vec(GLU_NURBS_COLOR, color.point(u, v), 4)
        if norm is not None:
            emit.vec(GLU_NURBS_NORMAL, norm.point(u, v), 3)
            if vert is not None:
                emit.vec(GLU_NURBS_VERTEX, _dehomogenize(vert.point(u, v)), 3)
        elif emit.auto_normal and vert is not None:
            p, du, dv = vert.derivs(u, v)
            rational = vert.k == 4
            if rational:
                _first_partials(p, du, dv)
            # AVOID_ZERO_NORMAL: a vanishing partial is taken a little way inside the patch
            # (the other partial, for a rational map, goes through the w correction twice)
            if _small(dv):
                u = _nudge(u, vert.lo[0], vert.hi[0])
                _, _, dv = vert.derivs(u, v)
                if rational:
                    _first_partials(p, du, dv)
            elif _small(du):
                v = _nudge(v, vert.lo[1], vert.hi[1])
                _, du, _ = vert.derivs(u, v)
                if rational:
                    _first_partials(p, du, dv)
            emit.vec(GLU_NURBS_NORMAL, _unit_normal(du, dv), 3)
            emit.vec(GLU_NURBS_VERTEX, _dehomogenize(p), 3)
        elif vert is not None:
            emit.vec(GLU_NURBS_VERTEX, _dehomogenize(vert.point(u, v)), 3)


def _nudge(x, lo, hi):
    """x moved by MYDELTA of the patch's range, inwards (double arithmetic, stored as float)."""
    delta = MYDELTA * float(f32(hi - lo))
    if float(x) - delta < float(lo):
        return f32(float(x) + delta)
    return f32(float(x) - delta)


def _dehomogenize(p):
    if len(p) == 4:
        p = p.copy()
        p[:3] = p[:3] / p[3]
    return p
