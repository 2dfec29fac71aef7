"""Coordinate transformations (GL 1.5 spec 2.11): matrix stacks, viewport, clip planes.

The matrices are built by ``pyfixedgl.matrix`` exactly as Mesa's m_matrix.c builds them;
double-precision entry points convert their arguments to float first, as Mesa does.
"""
import numpy as np

from .. import constants as C
from .. import context as _context
from .._coerce import as_array
from ._common import MODELVIEW_ONLY, ctx, gl_error, outside_begin_end
from . import lists as _lists

MATRIX_MODES = (C.GL_MODELVIEW, C.GL_PROJECTION, C.GL_TEXTURE)
_MODELVIEW = C.GL_MODELVIEW


def glMatrixMode(mode):
    c = ctx()
    if c.matrix_mode == mode and not c.in_begin_end:
        return          # matrix.c: same mode, no flush
    if not outside_begin_end(c, glMatrixMode, (mode,)):
        return
    if mode not in MATRIX_MODES:
        return gl_error(c, C.GL_INVALID_ENUM, glMatrixMode, (mode,))
    c.matrix_mode = mode


def _changes(c):
    """What a matrix command changes: only the modelview, or the projection or texture
    matrix (which the clip planes' clip-space form depends on)."""
    return MODELVIEW_ONLY if c.matrix_mode == C.GL_MODELVIEW else True


def _stack(func, args):
    """The current matrix stack of a matrix command that may run (outside_begin_end with
    what the command changes), else None.  The common case (the modelview, outside
    Begin/End) is written out: lecture code calls these between every two objects."""
    c = _context._current or ctx()
    mode = c.matrix_mode
    if mode == C.GL_MODELVIEW and not c.in_begin_end:
        if c.pending is not None:
            c.close_segment()
        c.state_serial += 1
    elif not outside_begin_end(c, func, args, _changes(c)):
        return None
    return c.stacks[mode]


def _current(func, args):
    stack = _stack(func, args)
    return None if stack is None else stack[-1]


def glLoadIdentity():
    m = _current(glLoadIdentity, ())
    if m is not None:
        m.set_identity()


def glLoadMatrixf(m16):
    m = _current(glLoadMatrixf, (m16,))
    if m is not None:
        m.load(as_array(m16, np.float32)[:16])


def glMultMatrixf(m16):
    m = _current(glMultMatrixf, (m16,))
    if m is not None:
        m.mul_floats(as_array(m16, np.float32)[:16])


def _transposed(m16):
    """The 16 values of a row-major matrix in GL's column-major order (GL 1.5 2.11.2:
    glLoadTransposeMatrix(m) is glLoadMatrix(m^T); Mesa's matrix.c and dlist.c transpose
    and go on as glLoadMatrixf / glMultMatrixf, so a display list stores the same)."""
    return as_array(m16, np.float32)[:16].reshape(4, 4).T.ravel()


def glLoadTransposeMatrixf(m16):
    m = _current(glLoadTransposeMatrixf, (m16,))
    if m is not None:
        m.load(_transposed(m16))


def glMultTransposeMatrixf(m16):
    m = _current(glMultTransposeMatrixf, (m16,))
    if m is not None:
        m.mul_floats(_transposed(m16))


def _rotate(angle, x, y, z):
    m = _current(glRotatef, (angle, x, y, z))
    if m is not None:
        m.rotate(angle, x, y, z)


def _translate(x, y, z):
    m = _current(glTranslatef, (x, y, z))
    if m is not None:
        m.translate(x, y, z)


def _scale(x, y, z):
    m = _current(glScalef, (x, y, z))
    if m is not None:
        m.scale(x, y, z)


_rotate.__name__ = _rotate.__qualname__ = "glRotatef"
_translate.__name__ = _translate.__qualname__ = "glTranslatef"
_scale.__name__ = _scale.__qualname__ = "glScalef"
# The general forms, recorded while a display list is compiled (lists.compiled).
_ROTATE, _TRANSLATE, _SCALE = (_lists.compiled(f) for f in (_rotate, _translate, _scale))


# The modelview commands lecture code calls between every two objects (push, translate,
# rotate, draw, pop, 200 times a frame): the common case -- the modelview, outside
# Begin/End, no list being compiled -- written out in one function each, without the
# layers of the general form (the display-list wrapper, _current, _stack, the Matrix
# method), which cost more than the matrix arithmetic.  Anything else takes the general
# form.  These record themselves (GL/__init__.py _NOT_COMPILED).
def _common_case(c):
    """Whether a matrix command on context ``c`` is the common case written out here."""
    return c is not None and c.matrix_mode == _MODELVIEW and not c.in_begin_end and c.list_ops is None


def _modelview_top():
    """The modelview matrix a modelview command changes, in the common case, after what a
    change of it does to buffered vertices (Context.close_segment); None: the general form."""
    c = _context._current
    if not _common_case(c):
        return None
    if c.pending is not None:
        c.close_segment()
    c.state_serial += 1
    return c.stacks[_MODELVIEW][-1]


def glRotatef(angle, x, y, z):
    m = _modelview_top()
    if m is None:
        return _ROTATE(angle, x, y, z)
    m.rotate(angle, x, y, z)


def glTranslatef(x, y, z):
    m = _modelview_top()
    if m is None:
        return _TRANSLATE(x, y, z)
    m.translate(x, y, z)


def glScalef(x, y, z):
    m = _modelview_top()
    if m is None:
        return _SCALE(x, y, z)
    m.scale(x, y, z)


def glFrustum(left, right, bottom, top, near, far):
    args = (left, right, bottom, top, near, far)
    m = _current(glFrustum, args)
    if m is None:
        return
    # matrix.c: the double arguments are cast to float before the checks
    l, r, b, t, n, f = (np.float32(v) for v in args)
    if n <= 0.0 or f <= 0.0 or n == f or l == r or t == b:
        return gl_error(ctx(), C.GL_INVALID_VALUE, glFrustum, args)
    m.frustum(l, r, b, t, n, f)


def glOrtho(left, right, bottom, top, near, far):
    args = (left, right, bottom, top, near, far)
    m = _current(glOrtho, args)
    if m is None:
        return
    l, r, b, t, n, f = (np.float32(v) for v in args)
    if l == r or b == t or n == f:
        return gl_error(ctx(), C.GL_INVALID_VALUE, glOrtho, args)
    m.ortho(l, r, b, t, n, f)


def _push():
    stack = _stack(glPushMatrix, ())
    if stack is None:
        return
    c = ctx()
    if len(stack) >= c.stack_depth_max[c.matrix_mode]:
        return gl_error(c, C.GL_STACK_OVERFLOW, glPushMatrix)
    stack.append(stack[-1].copy())


def _pop():
    stack = _stack(glPopMatrix, ())
    if stack is None:
        return
    if len(stack) <= 1:
        return gl_error(ctx(), C.GL_STACK_UNDERFLOW, glPopMatrix)
    stack.pop()


_push.__name__ = _push.__qualname__ = "glPushMatrix"
_pop.__name__ = _pop.__qualname__ = "glPopMatrix"
_PUSH, _POP = _lists.compiled(_push), _lists.compiled(_pop)


def glPushMatrix():
    c = _context._current
    if not _common_case(c):
        return _PUSH()
    stack = c.stacks[_MODELVIEW]
    if len(stack) >= c.stack_depth_max[_MODELVIEW]:
        return _PUSH()        # (the overflow error)
    if c.pending is not None:
        c.close_segment()
    c.state_serial += 1
    stack.append(stack[-1].copy())


def glPopMatrix():
    c = _context._current
    if not _common_case(c):
        return _POP()
    stack = c.stacks[_MODELVIEW]
    if len(stack) <= 1:
        return _POP()         # (the underflow error)
    if c.pending is not None:
        # the matrix popped is the modelview of the vertices given since the last segment
        # closed, and nothing changes it any more: the segment takes it as it is
        c.close_segment(stack[-1])
    c.state_serial += 1
    stack.pop()


def glViewport(x, y, width, height):
    c = ctx()
    if not outside_begin_end(c, glViewport, (x, y, width, height)):
        return
    if width < 0 or height < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glViewport, (x, y, width, height))
    # Mesa clamps to MAX_VIEWPORT_WIDTH/HEIGHT (16384)
    c.viewport = (int(x), int(y), min(int(width), 16384), min(int(height), 16384))


def glDepthRange(near, far):
    c = ctx()
    if not outside_begin_end(c, glDepthRange, (near, far)):
        return
    c.depth_range = (min(max(float(near), 0.0), 1.0), min(max(float(far), 0.0), 1.0))


def glClipPlane(plane, equation):
    c = ctx()
    if not outside_begin_end(c, glClipPlane, (plane, equation)):
        return
    p = plane - C.GL_CLIP_PLANE0
    if not 0 <= p < 8:
        return gl_error(c, C.GL_INVALID_ENUM, glClipPlane, (plane, equation))
    eq = as_array(equation, np.float32)[:4]
    # _mesa_ClipPlane: the plane is stored in eye space, eq * inverse(modelview)
    inv = c.modelview.inv
    c.clip_planes[p] = [eq[0] * inv[4 * j] + eq[1] * inv[4 * j + 1] + eq[2] * inv[4 * j + 2]
                        + eq[3] * inv[4 * j + 3] for j in range(4)]


def glGetClipPlane(plane):
    c = ctx()
    p = plane - C.GL_CLIP_PLANE0
    if not 0 <= p < 8:
        return gl_error(c, C.GL_INVALID_ENUM, glGetClipPlane, (plane,))
    return c.clip_planes[p].astype(np.float64)


def glRotated(angle, x, y, z): glRotatef(np.float32(angle), np.float32(x), np.float32(y), np.float32(z))
def glTranslated(x, y, z): glTranslatef(np.float32(x), np.float32(y), np.float32(z))
def glScaled(x, y, z): glScalef(np.float32(x), np.float32(y), np.float32(z))


glLoadMatrixd = glLoadMatrixf
glMultMatrixd = glMultMatrixf
glLoadTransposeMatrixd = glLoadTransposeMatrixf     # (the doubles made float first, as matrix.c does)
glMultTransposeMatrixd = glMultTransposeMatrixf
glRotate = glRotated
glTranslate = glTranslated
glScale = glScaled
