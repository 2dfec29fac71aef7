"""What every entry point shares: the current context and GL error reporting."""
import math
import time

from .. import constants as C
from .. import context as _context
from ..errors import ErrorChecking, GLError


def ctx():
    c = _context._current
    if c is None:
        raise GLError(err=C.GL_INVALID_OPERATION, baseOperation="(no current context)",
                      description=b"no current pyfixedgl context: create pyfixedgl.Context(w, h)")
    return c


def gl_error(c, err, func, args=()):
    """Record ``err`` (the command is ignored by the caller) and, as PyOpenGL does with
    error checking on, raise GLError naming the function -- except inside glBegin/glEnd,
    where PyOpenGL's check is suspended until glEnd."""
    c.record_error(err)
    if ErrorChecking.enabled and not c.in_begin_end:
        check(c, func, args)


def check(c, func, args=()):
    """PyOpenGL's post-call glGetError: consume the pending error and raise it."""
    err = c.error
    if err != C.GL_NO_ERROR:
        c.error = C.GL_NO_ERROR
        raise GLError(err=err, baseOperation=func, cArguments=tuple(args), pyArgs=tuple(args))


# ``changes_state`` of a command that changes only the modelview matrix
MODELVIEW_ONLY = "modelview"


def outside_begin_end(c, func, args=(), changes_state=True):
    """ASSERT_OUTSIDE_BEGIN_END + FLUSH_VERTICES: True when the command may run (after the
    buffered vertices are drawn with the state they were given under); inside glBegin/glEnd
    GL_INVALID_OPERATION.  ``changes_state``: False, True, or MODELVIEW_ONLY (the derived
    state then keeps what does not depend on the modelview: context.py base_serial)."""
    if c.in_begin_end:
        gl_error(c, C.GL_INVALID_OPERATION, func, args)
        return False
    if c.pending is not None:
        if changes_state is MODELVIEW_ONLY:
            c.close_segment()
        else:
            c.flush_vertices()
    if changes_state:
        c.state_serial += 1
        if changes_state is not MODELVIEW_ONLY:
            c.base_serial += 1
    return True


INT_MIN = -2 ** 31


def gl_time():
    """The GL time (GL_TIMESTAMP) in nanoseconds: llvmpipe_get_timestamp reads
    os_time_get_nano, CLOCK_MONOTONIC."""
    return time.monotonic_ns()


def c_floor(v):
    """(GLint) floor(v) as Mesa computes window positions from a float: a NaN or infinite
    raster position (or a value past the int range) gives x86's INT_MIN -- the image lands
    far outside the window -- instead of a Python exception."""
    v = float(v)
    if not math.isfinite(v) or not INT_MIN <= v < 2 ** 31:
        return INT_MIN
    return math.floor(v)
