"""Selection and feedback (GL 1.5 spec 5.2, 5.3): glRenderMode, glSelectBuffer, the name
stack (glInitNames, glPushName, glPopName, glLoadName), glFeedbackBuffer, glPassThrough.

As Mesa 22.3 (main/feedback.c), checked against libosmesa6 22.3.6:

* the name-stack commands and glPassThrough are ignored outside their render mode (no
  error); inside glBegin/glEnd every command here records GL_INVALID_OPERATION;
* glLoadName on an empty stack: GL_INVALID_OPERATION; glPopName on one: GL_STACK_UNDERFLOW;
  glPushName on a full one (64 names): GL_STACK_OVERFLOW;
* glSelectBuffer in selection mode, glFeedbackBuffer in feedback mode:
  GL_INVALID_OPERATION; a negative size GL_INVALID_VALUE; a bad feedback type
  GL_INVALID_ENUM;
* glRenderMode(GL_SELECT / GL_FEEDBACK) without a buffer records GL_INVALID_OPERATION *and
  still changes the mode*; a bad mode is GL_INVALID_ENUM and leaves it;
* a hit record is written when the name stack changes, at glInitNames and when selection
  mode ends; leaving it returns the number of records, or -1 when the buffer overflowed.

PyOpenGL's wrappers (OpenGL/GL/pointers.py, selection.py, feedback.py) are what programs
see: glSelectBuffer(size) returns a new uint32 array (GL writes into it), glFeedbackBuffer
a float32 one; glRenderMode returns the GL count when leaving GL_RENDER, a list of
``GLSelectRecord`` (near/far as float64 in [0, 1], names as uint32) when leaving
GL_SELECT, a list of tuples of tokens and ``Vertex`` records when leaving GL_FEEDBACK, and
raises GLError(GL_STACK_OVERFLOW) for a -1.  PyOpenGL parses the array it returned last,
even when GL refused it.
"""
import ctypes

import numpy as np

from .. import constants as C
from ..errors import GLError
from ..pipeline import select as _select
from ..pipeline.select import MAX_NAME_STACK_DEPTH
from ._common import ctx, gl_error, outside_begin_end
from . import query as _query

_RENDER_MODES = (C.GL_RENDER, C.GL_SELECT, C.GL_FEEDBACK)


class GLSelectRecord:
    """PyOpenGL's OpenGL.GL.selection.GLSelectRecord: near and far divided by 2^32 - 1,
    the names as the buffer holds them; indexable (and so unpackable) as a 3-tuple."""
    DISTANCE_DIVISOR = float((2 ** 32) - 1)
    __slots__ = ("near", "far", "names")

    def __init__(self, near, far, names):
        self.near = near / self.DISTANCE_DIVISOR
        self.far = far / self.DISTANCE_DIVISOR
        self.names = names

    def __getitem__(self, key):
        if isinstance(key, int):
            return (self.near, self.far, self.names)[key]
        if key in self.__slots__:
            return getattr(self, key)
        raise KeyError(key)

    @classmethod
    def from_array(cls, array, total):
        """GLSelectRecord.fromArray: ``total`` records from the start of ``array``."""
        result, index, n = [], 0, len(array)
        for _ in range(total):
            if index + 2 >= n:
                break
            count = array[index]
            result.append(cls(array[index + 1], array[index + 2], list(array[index + 3:index + 3 + count])))
            index += 3 + count
        return result


class Vertex:
    """PyOpenGL's OpenGL.GL.feedback.Vertex: slices of the feedback buffer."""
    __slots__ = ("vertex", "color", "texture")

    def __init__(self, vertex, color=None, texture=None):
        self.vertex, self.color, self.texture = vertex, color, texture


_ONE_VERTEX = (C.GL_BITMAP_TOKEN, C.GL_COPY_PIXEL_TOKEN, C.GL_DRAW_PIXEL_TOKEN, C.GL_POINT_TOKEN)
_TWO_VERTICES = (C.GL_LINE_TOKEN, C.GL_LINE_RESET_TOKEN)


def parse_feedback(buf, count, type_):
    """OpenGL.GL.feedback.parseFeedback for an RGBA context."""
    pos = {C.GL_2D: 2, C.GL_3D: 3, C.GL_3D_COLOR: 3, C.GL_3D_COLOR_TEXTURE: 3, C.GL_4D_COLOR_TEXTURE: 4}[type_]
    color = type_ in (C.GL_3D_COLOR, C.GL_3D_COLOR_TEXTURE, C.GL_4D_COLOR_TEXTURE)
    tex = type_ in (C.GL_3D_COLOR_TEXTURE, C.GL_4D_COLOR_TEXTURE)

    def vertex(i):
        end = i + pos
        if not color:
            return Vertex(buf[i:end]), end
        if not tex:
            return Vertex(buf[i:end], buf[end:end + 4]), end + 4
        return Vertex(buf[i:end], buf[end:end + 4], buf[end + 4:end + 8]), end + 8

    out, i = [], 0
    while i < count:
        token = int(buf[i])
        i += 1
        if token in _ONE_VERTEX:
            v, i = vertex(i)
            out.append((token, v))
        elif token in _TWO_VERTICES:
            v, i = vertex(i)
            w, i = vertex(i)
            out.append((token, v, w))
        elif token == C.GL_PASS_THROUGH_TOKEN:
            out.append((token, buf[i]))
            i += 1
        elif token == C.GL_POLYGON_TOKEN:
            n = int(buf[i])
            i += 1
            rec = [token]
            for _ in range(n):
                v, i = vertex(i)
                rec.append(v)
            out.append(tuple(rec))
        else:
            raise ValueError("Unrecognised token %r in feedback stream" % (token,))
    return out


def _user_buffer(buffer, size, dtype):
    """The array PyOpenGL hands to GL: the caller's (a numpy array of the right type is
    written in place) or a new one of ``size`` zeros."""
    if isinstance(buffer, np.ndarray) and buffer.dtype == dtype:
        return buffer
    if isinstance(buffer, ctypes.Array):
        # a ctypes array (GLuint * n)(): GL writes into its memory, PyOpenGL returns it
        return _CtypesBuffer(buffer, dtype)
    if buffer is None:
        return np.zeros(int(size), dtype)     # (a negative size raises ValueError, as there)
    return np.array(buffer, dtype).ravel()


class _CtypesBuffer(np.ndarray):
    """A numpy view of a caller's ctypes array that remembers it (glSelectBuffer and
    glFeedbackBuffer return the caller's own object, as PyOpenGL does)."""

    def __new__(cls, array, dtype):
        view = np.ctypeslib.as_array(array).view(dtype).view(cls)
        view.ctypes_array = array
        return view


def _returned(buf):
    return getattr(buf, "ctypes_array", buf)


def glSelectBuffer(size, buffer=None):
    c = ctx()
    buf = _user_buffer(buffer, size, np.uint32)
    c.selection_py_buffer = _returned(buf)   # PyOpenGL stores it whatever GL says
    args = (size,)
    if size < 0:
        gl_error(c, C.GL_INVALID_VALUE, glSelectBuffer, args)
    elif c.in_begin_end or c.render_mode == C.GL_SELECT:
        gl_error(c, C.GL_INVALID_OPERATION, glSelectBuffer, args)
    elif outside_begin_end(c, glSelectBuffer, args):
        sel = c.selection
        sel.buffer, sel.size, sel.count = buf, int(size), 0
        sel.reset_hit()
    return _returned(buf)


def glFeedbackBuffer(size, type, buffer=None):
    c = ctx()
    buf = _user_buffer(buffer, size, np.float32)
    c.feedback_py_buffer = (_returned(buf), type)   # PyOpenGL stores it whatever GL says
    args = (size, type)
    if c.in_begin_end or c.render_mode == C.GL_FEEDBACK:
        gl_error(c, C.GL_INVALID_OPERATION, glFeedbackBuffer, args)
    elif size < 0:
        gl_error(c, C.GL_INVALID_VALUE, glFeedbackBuffer, args)
    elif type not in _select.FEEDBACK_TYPES:
        gl_error(c, C.GL_INVALID_ENUM, glFeedbackBuffer, args)
    elif outside_begin_end(c, glFeedbackBuffer, args):
        fb = c.feedback
        fb.buffer, fb.size, fb.count, fb.type = buf, int(size), 0, type
    return _returned(buf)


def _leave_mode(c):
    """The count glRenderMode returns for the mode being left, and that mode's reset."""
    mode = c.render_mode
    if mode == C.GL_SELECT:
        sel = c.selection
        sel.write_hit_record()
        result = -1 if sel.count > sel.size else sel.hits
        sel.count = sel.hits = 0
        sel.names = []                  # the name stack is empty after selection mode
        sel.reset_hit()
        return result
    if mode == C.GL_FEEDBACK:
        fb = c.feedback
        result = -1 if fb.count > fb.size else fb.count
        fb.count = 0
        return result
    return 0


def glRenderMode(mode):
    c = ctx()
    if not outside_begin_end(c, glRenderMode, (mode,)):
        return 0
    old = c.render_mode
    result = _leave_mode(c)
    if mode not in _RENDER_MODES:
        gl_error(c, C.GL_INVALID_ENUM, glRenderMode, (mode,))
        result = 0
    else:
        c.render_mode = mode
        no_buffer = (mode == C.GL_SELECT and c.selection.size == 0) or \
            (mode == C.GL_FEEDBACK and c.feedback.size == 0)
        if no_buffer:
            # recorded, but the mode changes all the same (feedback.c has no return here)
            gl_error(c, C.GL_INVALID_OPERATION, glRenderMode, (mode,))
    return _pyopengl_result(c, old, result)


def _pyopengl_result(c, old, result):
    """What PyOpenGL's glRenderMode wrapper makes of the count (GL/pointers.py)."""
    if old == C.GL_RENDER:
        return result
    if result < 0:
        what = "glSelectBuffer" if old == C.GL_SELECT else "glFeedbackBuffer"
        raise GLError(C.GL_STACK_OVERFLOW, what + " too small to hold selection results")
    if old == C.GL_SELECT:
        buf = getattr(c, "selection_py_buffer", None)
        # (no buffer ever given: PyOpenGL parses a null pointer and finds nothing)
        return [] if buf is None else GLSelectRecord.from_array(buf, result)
    buf, type_ = getattr(c, "feedback_py_buffer", (None, C.GL_2D))
    return [] if buf is None else parse_feedback(buf, result, type_)


def _name_command(func, args):
    """The common start of the name-stack commands: the Selection when the command acts
    (selection mode, outside glBegin/glEnd), the buffered vertices drawn and their hit
    recorded first (FLUSH_VERTICES + update_hit_record)."""
    c = ctx()
    if c.in_begin_end:
        gl_error(c, C.GL_INVALID_OPERATION, func, args)
        return None, c
    if c.render_mode != C.GL_SELECT:
        return None, c
    outside_begin_end(c, func, args, changes_state=False)
    return c.selection, c


def glInitNames():
    sel, c = _name_command(glInitNames, ())
    if sel is not None:
        sel.write_hit_record()
        sel.names = []
        sel.reset_hit()


def glLoadName(name):
    sel, c = _name_command(glLoadName, (name,))
    if sel is None:
        return
    if not sel.names:
        return gl_error(c, C.GL_INVALID_OPERATION, glLoadName, (name,))
    sel.write_hit_record()
    sel.names[-1] = int(name) & 0xFFFFFFFF


def glPushName(name):
    sel, c = _name_command(glPushName, (name,))
    if sel is None:
        return
    if len(sel.names) >= MAX_NAME_STACK_DEPTH:
        return gl_error(c, C.GL_STACK_OVERFLOW, glPushName, (name,))
    sel.write_hit_record()
    sel.names.append(int(name) & 0xFFFFFFFF)


def glPopName():
    sel, c = _name_command(glPopName, ())
    if sel is None:
        return
    if not sel.names:
        return gl_error(c, C.GL_STACK_UNDERFLOW, glPopName)
    sel.write_hit_record()
    sel.names.pop()


def glPassThrough(token):
    c = ctx()
    if c.in_begin_end:
        return gl_error(c, C.GL_INVALID_OPERATION, glPassThrough, (token,))
    if c.render_mode == C.GL_FEEDBACK:
        outside_begin_end(c, glPassThrough, (token,), changes_state=False)
        c.feedback.write([C.GL_PASS_THROUGH_TOKEN, token])


_query._GETTERS.update({
    C.GL_RENDER_MODE: lambda c: [c.render_mode],
    C.GL_NAME_STACK_DEPTH: lambda c: [len(c.selection.names)],
    C.GL_MAX_NAME_STACK_DEPTH: lambda c: [MAX_NAME_STACK_DEPTH],
    C.GL_SELECTION_BUFFER_SIZE: lambda c: [c.selection.size],
    C.GL_FEEDBACK_BUFFER_SIZE: lambda c: [c.feedback.size],
    C.GL_FEEDBACK_BUFFER_TYPE: lambda c: [c.feedback.type],
})

__all__ = ["glRenderMode", "glSelectBuffer", "glFeedbackBuffer", "glInitNames", "glLoadName",
           "glPushName", "glPopName", "glPassThrough"]
