"""The accumulation buffer (GL 1.5 spec 4.2.4): glAccum, glClearAccum, its part of glClear,
the GL_ACCUM_*_BITS queries.

As Mesa 22.3 does it (``src/mesa/main/accum.c``, a software fallback on the state
tracker's RGBA16_SNORM accumulation renderbuffer): every value is a GLshort, 32767 for
1.0, and the operations are C casts of float products, truncated toward zero:

* clear: ``FLOAT_TO_SHORT(c) = ((GLint)(65535.0f * c) - 1) / 2`` of the clear colour
  (clamped to [-1, 1] by glClearAccum);
* GL_LOAD ``acc = (GLshort)(rgba * (value * 32767))``, GL_ACCUM ``acc += (GLshort)(...)``
  with rgba the colour buffer's bytes times 1/255 (``ubyte_to_float``);
* GL_ADD ``acc += (GLshort)(value * 32767)``, GL_MULT ``acc = (GLshort)(acc * value)``
  (skipped for value 0 and 1 respectively), the sums wrapping as 16-bit integers;
* GL_RETURN ``colour = float_to_ubyte(acc * (value / 32767))`` in the channels the colour
  mask leaves writable (``util_format`` packing: clamp, then ``f * 255/256 + 32768``).

All of them act inside the scissor box when the scissor test is on (the draw buffer's
bounds) and only in GL_RENDER mode.  Without an accumulation buffer (``Context(...,
accum_bits=0)``, the default, like the conformance OSMesa context) glAccum is
GL_INVALID_OPERATION and glClear's GL_ACCUM_BUFFER_BIT does nothing.
"""
import numpy as np

from .. import constants as C
from ..pipeline import accum as A
from ._common import ctx, gl_error, outside_begin_end
from . import query as _query

f32 = np.float32
_OPS = {C.GL_LOAD: A.LOAD, C.GL_ACCUM: A.ACCUM, C.GL_ADD: A.ADD, C.GL_MULT: A.MULT, C.GL_RETURN: A.RETURN}


def bits(c):
    return c.accum_bits


def _buffer(c):
    buf = getattr(c, "accum_buffer", None)
    if buf is None or buf.shape[:2] != (c.height, c.width):      # (a resized window: undefined)
        buf = c.accum_buffer = np.zeros((c.height, c.width, 4), np.int16)
    return buf


def _bounds(c):
    """The draw buffer's bounds (_mesa_update_draw_buffer_bounds): the window, cut by the
    scissor box when the test is on; as rows (top first) and columns."""
    x0, y0, x1, y1 = 0, 0, c.width, c.height
    if c.scissor_test:
        sx, sy, sw, sh = (int(v) for v in c.scissor_box)
        x0, x1 = max(x0, sx), min(x1, sx + sw)
        y0, y1 = max(y0, sy), min(y1, sy + sh)
    return x0, c.height - y1, x1, c.height - y0


def glClearAccum(red, green, blue, alpha):
    c = ctx()
    args = (red, green, blue, alpha)
    if not outside_begin_end(c, glClearAccum, args):
        return
    c.accum_clear_color = tuple(float(min(max(f32(v), f32(-1.0)), f32(1.0))) for v in args)


def clear(c):
    """glClear's GL_ACCUM_BUFFER_BIT (_mesa_clear_accum_buffer): FLOAT_TO_SHORT of the
    clear colour inside the bounds; nothing without an accumulation buffer."""
    if not bits(c):
        return
    x0, y0, x1, y1 = _bounds(c)
    if x0 >= x1 or y0 >= y1:
        return
    rgba = c.accum_clear_color
    vals = [(int(f32(65535.0) * f32(v)) - 1) for v in rgba]
    _buffer(c)[y0:y1, x0:x1] = [int(v / 2) for v in vals]      # C division truncates toward 0


def glAccum(op, value):
    c = ctx()
    args = (op, value)
    if not outside_begin_end(c, glAccum, args, changes_state=False):
        return
    if op not in _OPS:
        return gl_error(c, C.GL_INVALID_ENUM, glAccum, args)
    if not bits(c):
        return gl_error(c, C.GL_INVALID_OPERATION, glAccum, args)
    if c.render_mode != C.GL_RENDER:
        return
    v = f32(value)
    code = _OPS[op]
    if (code == A.ADD or code == A.ACCUM) and v == 0.0 or code == A.MULT and v == 1.0:
        return
    x0, y0, x1, y1 = _bounds(c)
    if x0 >= x1 or y0 >= y1:
        return
    fb, mask = c.fb, np.array(c.fb.write_mask(c.color_mask), np.bool_)
    # (an sRGB colour buffer, a GLUT window's: pipeline/accum.py)
    formats = (fb.srgb, A.SRGB8_TO_LINEAR, A.LINEAR_TO_SRGB8_LINES)
    if code == A.RETURN:       # accum_return: into every draw buffer
        fb.each_draw_buffer(lambda: A.accum_kernel(code, v, _buffer(c), fb.color, x0, y0, x1, y1, mask, *formats))
        return
    # GL_LOAD / GL_ACCUM read the read buffer (accum_or_load: fb->_ColorReadBuffer, none:
    # nothing happens); GL_ADD / GL_MULT read no colour buffer
    color = fb.read_color if code in (A.LOAD, A.ACCUM) else fb.color
    if color is not None:
        A.accum_kernel(code, v, _buffer(c), color, x0, y0, x1, y1, mask, *formats)


_query._GETTERS.update({
    C.GL_ACCUM_RED_BITS: lambda c: [bits(c)], C.GL_ACCUM_GREEN_BITS: lambda c: [bits(c)],
    C.GL_ACCUM_BLUE_BITS: lambda c: [bits(c)], C.GL_ACCUM_ALPHA_BITS: lambda c: [bits(c)],
    C.GL_ACCUM_CLEAR_VALUE: lambda c: list(c.accum_clear_color),
})
_query._TRUNCATED_COLOR_PNAMES = _query._TRUNCATED_COLOR_PNAMES + (C.GL_ACCUM_CLEAR_VALUE,)
