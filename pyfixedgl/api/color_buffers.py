"""Colour buffer selection (GL 1.5 spec 4.2.1 glDrawBuffer, 4.3.2 glReadBuffer).

A window-system framebuffer here has a front-left buffer and, when double-buffered, a
back-left one: no stereo (right) buffers and no auxiliary buffers, as both Mesa's OSMesa
context and the GLX visuals freeglut picks under Xvfb report (GL_STEREO false,
GL_AUX_BUFFERS 0).  Mesa's rules (main/buffers.c, checked on libosmesa6 and on GLX):

* a name that is no colour buffer at all is GL_INVALID_ENUM; a colour buffer the
  framebuffer lacks (GL_RIGHT, GL_FRONT_RIGHT, GL_BACK_RIGHT, GL_AUX0..3,
  GL_COLOR_ATTACHMENTi) is GL_INVALID_OPERATION;
* in a single-buffered framebuffer GL_BACK, GL_BACK_LEFT (and GL_BACK_RIGHT) name the
  front buffer (_mesa_back_to_front_if_single_buffered), so OSMesa accepts GL_BACK;
* GL_LEFT and GL_FRONT_AND_BACK draw into every buffer they name that exists; read from,
  they name the front-left buffer (read_buffer_enum_to_index);
* the enum is kept as given: glGetIntegerv(GL_DRAW_BUFFER) returns GL_BACK after
  glDrawBuffer(GL_BACK) in OSMesa's single-buffered context.
"""
from .. import constants as C
from ..framebuffer import NONE, OTHER, SHOWN
from ._common import ctx, gl_error, outside_begin_end
from . import query as _query

_FRONT, _BACK = 1, 2          # buffer bits: front-left, back-left
_AUX = tuple(range(C.GL_AUX0, C.GL_AUX0 + 4))
_ATTACHMENTS = tuple(range(C.GL_COLOR_ATTACHMENT0, C.GL_COLOR_ATTACHMENT0 + 32))
_MISSING = (C.GL_RIGHT, C.GL_FRONT_RIGHT, C.GL_BACK_RIGHT) + _AUX + _ATTACHMENTS
_DRAW_BITS = {C.GL_NONE: 0, C.GL_FRONT: _FRONT, C.GL_FRONT_LEFT: _FRONT, C.GL_BACK: _BACK,
              C.GL_BACK_LEFT: _BACK, C.GL_LEFT: _FRONT | _BACK, C.GL_FRONT_AND_BACK: _FRONT | _BACK}
_READ_BITS = {C.GL_NONE: 0, C.GL_FRONT: _FRONT, C.GL_FRONT_LEFT: _FRONT, C.GL_LEFT: _FRONT,
              C.GL_FRONT_AND_BACK: _FRONT, C.GL_BACK: _BACK, C.GL_BACK_LEFT: _BACK}


def _buffers(fb, mode, table):
    """The buffer bits ``mode`` names in ``fb`` (GL_BACK* is the front when single-
    buffered), or the error to record: GL_INVALID_OPERATION for a buffer ``fb`` lacks,
    GL_INVALID_ENUM for a name that is no colour buffer."""
    if mode in _MISSING:
        return C.GL_INVALID_OPERATION
    if mode not in table:
        return C.GL_INVALID_ENUM
    bits = table[mode]
    if not fb.double_buffered and bits & _BACK:
        bits = (bits & ~_BACK) | _FRONT
    return bits


def _selection(fb, bits):
    """Framebuffer.select's names of the buffers in ``bits``."""
    out = []
    if bits & _FRONT:
        out.append(OTHER if fb.double_buffered else SHOWN)
    if bits & _BACK:
        out.append(SHOWN)
    return out


def framebuffer_selection(fb, draw_mode, read_mode):
    """(draw, read) for Framebuffer.select from the glDrawBuffer / glReadBuffer enums."""
    draw = _selection(fb, _buffers(fb, draw_mode, _DRAW_BITS)) or [NONE]
    read = _selection(fb, _buffers(fb, read_mode, _READ_BITS))
    return draw, (read[0] if read else None)


def _set(func, mode, table, attr):
    c = ctx()
    if not outside_begin_end(c, func, (mode,), changes_state=False):
        return
    bits = _buffers(c.fb, mode, table)
    if bits in (C.GL_INVALID_ENUM, C.GL_INVALID_OPERATION):
        return gl_error(c, bits, func, (mode,))
    from .pixels import flush_bitmap_cache
    flush_bitmap_cache(c)       # (glBitmaps made before go to the buffers of their time)
    setattr(c, attr, int(mode))


def glDrawBuffer(mode):
    """The colour buffers fragments, glClear, glDrawPixels, glCopyPixels and
    glAccum(GL_RETURN) write; GL_NONE: none (depth and stencil still update)."""
    _set(glDrawBuffer, mode, _DRAW_BITS, "draw_buffer")


def glReadBuffer(mode):
    """The colour buffer glReadPixels, glCopyPixels, glCopyTexImage* and
    glAccum(GL_LOAD/GL_ACCUM) read; GL_NONE: none (colour reads are then
    GL_INVALID_OPERATION)."""
    _set(glReadBuffer, mode, _READ_BITS, "read_buffer")


_query._GETTERS.update({
    C.GL_DRAW_BUFFER: lambda c: [c.draw_buffer], C.GL_READ_BUFFER: lambda c: [c.read_buffer],
    C.GL_DOUBLEBUFFER: lambda c: [int(c.fb.double_buffered)],
    C.GL_STEREO: lambda c: [0], C.GL_AUX_BUFFERS: lambda c: [0],
})
