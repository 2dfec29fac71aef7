"""Vertex arrays (GL 1.5 spec 2.8): client state, pointers, glDrawArrays/glDrawElements.

The arrays are read once per draw into numpy arrays and go to the pipeline as one batch
(or into the display list being compiled).  As in llvmpipe, glDrawArrays takes the
non-indexed setup path (smooth quads split 0-2) and glDrawElements the indexed one.
"""
import ctypes

import numpy as np
from numba import njit

from .. import constants as C
from ._common import ctx, gl_error, outside_begin_end
from .._coerce import as_array
from . import begin_end as _be
from . import buffers as _buffers
from . import query as _query
from ..pipeline import threads as _threads

_DTYPES = {C.GL_BYTE: np.int8, C.GL_UNSIGNED_BYTE: np.uint8, C.GL_SHORT: np.int16,
           C.GL_UNSIGNED_SHORT: np.uint16, C.GL_INT: np.int32, C.GL_UNSIGNED_INT: np.uint32,
           C.GL_FLOAT: np.float32, C.GL_DOUBLE: np.float64, C.GL_HALF_FLOAT: np.float16}
_ARRAYS = (C.GL_VERTEX_ARRAY, C.GL_NORMAL_ARRAY, C.GL_COLOR_ARRAY, C.GL_TEXTURE_COORD_ARRAY,
           C.GL_INDEX_ARRAY, C.GL_EDGE_FLAG_ARRAY, C.GL_SECONDARY_COLOR_ARRAY, C.GL_FOG_COORD_ARRAY)


class ArrayPointer:
    """One array: ``size`` components of ``type`` every ``stride`` bytes from byte
    ``offset`` of ``data`` (client bytes) or, when ``buffer`` is a buffer object, of its
    bytes as they are at the draw."""
    __slots__ = ("size", "type", "stride", "data", "offset", "buffer", "address")

    def __init__(self, size, type_, stride, data, offset=0, buffer=None, address=None):
        self.size, self.type, self.stride, self.data, self.offset = size, type_, stride, data, offset
        self.buffer = buffer
        # what glGetPointerv returns: the caller's array's address (or the offset)
        self.address = offset if address is None else address

    def _layout(self, first, count):
        """(dtype, start byte of element ``first``, stride, bytes) of elements
        first..first+count-1; IndexError when a client array is too short for them.  A
        buffer object's bytes past its end read as zeros, as llvmpipe's vertex fetch
        reads them."""
        dt = np.dtype(_DTYPES[self.type])
        stride = self.stride or dt.itemsize * self.size
        need = self.offset + (first + count - 1) * stride + dt.itemsize * self.size if count else 0
        raw = self.data if self.buffer is None else self.buffer.data
        if need > raw.size:
            if self.buffer is None:
                raise IndexError("vertex array too short")
            raw = _buffers.zero_padded(raw, need)
        return dt, self.offset + first * stride, stride, raw

    def items(self, first, count):
        """(items, begin, step): the array as a 1-D array of its type, where element i of
        first..first+count-1 starts at items[begin + i * step]; None when the bytes are not
        aligned for the type."""
        dt, start, stride, raw = self._layout(first, count)
        if not count or start % dt.itemsize or stride % dt.itemsize or raw.ctypes.data % dt.itemsize:
            return None
        return raw[:(raw.size // dt.itemsize) * dt.itemsize].view(dt), start // dt.itemsize, stride // dt.itemsize

    def fetch(self, first, count):
        """(count, size) array of the elements first..first+count-1, in the array's own type."""
        dt, start, stride, raw = self._layout(first, count)
        view = np.lib.stride_tricks.as_strided(
            raw[start:].view(np.uint8), shape=(count, self.size * dt.itemsize), strides=(stride, 1))
        return np.ascontiguousarray(view).view(dt).reshape(count, self.size)

    def fetch_float(self, first, count, width, fill):
        """(count, width) float32: the elements as floats (no normalisation), padded with
        ``fill``."""
        out = np.empty((count, width), np.float32)
        it = self.items(first, count)
        if it is None:
            out[:, self.size:] = fill[self.size:]
            out[:, :self.size] = self.fetch(first, count)
        elif count >= PARALLEL_MIN_ROWS and _threads.THREADS > 1:
            # a large array on all cores (a 1M-triangle mesh's 520k positions: 2.3-2.5 ms
            # on one core, 1.4-1.5 ms on two, measured)
            items, begin, step = it
            _threads.run_ranges(lambda lo, hi: fetch_rows(items, begin + lo * step, step, self.size, hi - lo,
                                                          out[lo:hi], fill), count)
        else:
            fetch_rows(it[0], it[1], it[2], self.size, count, out, fill)
        return out


PARALLEL_MIN_ROWS = 1 << 16     # fetch_float: arrays this long are fetched in parts on all cores


@njit(cache=True, nogil=True)
def fetch_rows(items, begin, step, size, count, out, fill):
    """Vertex fetch (draw_pt_fetch.c) of float components: element i is items[begin + i *
    step:][:size], converted to float32 into out[i, :size]; the remaining columns of out
    take ``fill`` (GL's (0, 0, 0, 1) defaults).  One pass, where numpy copies a 2- or
    3-wide strided column in many short steps."""
    width = out.shape[1]
    for i in range(count):
        base = begin + i * step
        for j in range(width):      # (one loop over the row: LLVM unrolls it)
            out[i, j] = np.float32(items[base + j]) if j < size else fill[j]


def _state(c):
    if not hasattr(c, "client_state"):
        c.client_state = {a: False for a in _ARRAYS}
        c.pointers = {}
    return c


def _raw_bytes(pointer, dtype):
    """The bytes GL would read from ``pointer`` (numpy array, list, ctypes array or bytes)."""
    if isinstance(pointer, (bytes, bytearray)):
        return np.frombuffer(pointer, np.uint8)
    if isinstance(pointer, np.ndarray):
        a = pointer if pointer.dtype == dtype else pointer.astype(dtype)
        return np.ascontiguousarray(a).reshape(-1).view(np.uint8)
    if isinstance(pointer, ctypes.Array):
        return np.frombuffer(bytes(pointer), np.uint8)
    return np.ascontiguousarray(np.asarray(pointer, dtype=dtype)).reshape(-1).view(np.uint8)


def _client(func, cap, value):
    c = _state(ctx())
    if cap not in _ARRAYS:
        return gl_error(c, C.GL_INVALID_ENUM, func, (cap,))
    c.client_state[cap] = value


def glEnableClientState(cap): _client(glEnableClientState, cap, True)
def glDisableClientState(cap): _client(glDisableClientState, cap, False)


def _pointer(func, which, size, type_, stride, pointer, sizes, types, args=None):
    c = _state(ctx())
    args = (size, type_, stride, pointer) if args is None else args
    if type_ not in types:
        return gl_error(c, C.GL_INVALID_ENUM, func, args)
    if size not in sizes or stride < 0:
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    src = _buffers.source(c, pointer)
    if src is not None:
        buf, offset = src
        if buf is None:         # (a vbo.VBO with no buffer bound: a null pointer)
            c.pointers.pop(which, None)
        else:
            c.pointers[which] = ArrayPointer(size, type_, stride, None, offset, buf)
        return
    if pointer is None:
        c.pointers.pop(which, None)
        return
    raw = _raw_bytes(pointer, _DTYPES[type_])
    c.pointers[which] = ArrayPointer(size, type_, stride, raw, address=_address(pointer, raw))


def _address(pointer, raw):
    """The client address GL is given for ``pointer``: a numpy or ctypes array's own
    memory, else (a list: PyOpenGL converts it to a temporary array) our copy's."""
    if isinstance(pointer, np.ndarray) and pointer.flags.c_contiguous:
        return pointer.ctypes.data
    if isinstance(pointer, ctypes.Array):
        return ctypes.addressof(pointer)
    return raw.ctypes.data


_NUM = (C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE)


def glVertexPointer(size, type, stride, pointer):
    _pointer(glVertexPointer, C.GL_VERTEX_ARRAY, size, type, stride, pointer, (2, 3, 4), _NUM)


def glNormalPointer(type, stride, pointer):
    _pointer(glNormalPointer, C.GL_NORMAL_ARRAY, 3, type, stride, pointer, (3,), (C.GL_BYTE,) + _NUM)


def glColorPointer(size, type, stride, pointer):
    _pointer(glColorPointer, C.GL_COLOR_ARRAY, size, type, stride, pointer, (3, 4), tuple(_DTYPES))


def glTexCoordPointer(size, type, stride, pointer):
    _pointer(glTexCoordPointer, C.GL_TEXTURE_COORD_ARRAY, size, type, stride, pointer, (1, 2, 3, 4), _NUM)


def glIndexPointer(type, stride, pointer):
    """GL 1.5 2.8: colour indices, GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT or GL_DOUBLE
    (measured: GL_BYTE and GL_UNSIGNED_SHORT are GL_INVALID_ENUM).  Client state only: an
    RGBA context draws nothing from it (Mesa's fixed-function vertex program reads no
    index attribute)."""
    _pointer(glIndexPointer, C.GL_INDEX_ARRAY, 1, type, stride, pointer, (1,),
             (C.GL_UNSIGNED_BYTE,) + _NUM, (type, stride, pointer))


def glEdgeFlagPointer(stride, pointer):
    """PyOpenGL's glEdgeFlagPointer(stride, pointer): GLboolean elements (one byte each;
    any non-zero byte is true)."""
    _pointer(glEdgeFlagPointer, C.GL_EDGE_FLAG_ARRAY, 1, C.GL_UNSIGNED_BYTE, stride, pointer, (1,),
             (C.GL_UNSIGNED_BYTE,), (stride, pointer))


def glEdgeFlagPointerb(pointer):
    """PyOpenGL's typed form: glEdgeFlagPointer with stride 0."""
    glEdgeFlagPointer(0, pointer)


def glSecondaryColorPointer(size, type, stride, pointer):
    """GL 1.4 2.8: sizes 3 and 4 (Mesa's varray.c takes 4 as well; measured: 2 is
    GL_INVALID_VALUE), the colour types and GL_HALF_FLOAT (as Mesa: ARB_half_float_vertex)."""
    _pointer(glSecondaryColorPointer, C.GL_SECONDARY_COLOR_ARRAY, size, type, stride, pointer, (3, 4),
             tuple(_DTYPES))


def glFogCoordPointer(type, stride, pointer):
    """GL 1.4 2.8: one GL_FLOAT, GL_DOUBLE or GL_HALF_FLOAT a vertex (GL_INT and the
    others: GL_INVALID_ENUM, measured on libosmesa6)."""
    _pointer(glFogCoordPointer, C.GL_FOG_COORD_ARRAY, 1, type, stride, pointer, (1,),
             (C.GL_FLOAT, C.GL_DOUBLE, C.GL_HALF_FLOAT), (type, stride, pointer))


def _edge_stride(c):
    p = _state(c).pointers.get(C.GL_EDGE_FLAG_ARRAY)
    return [0 if p is None else p.stride]


_query._GETTERS[C.GL_EDGE_FLAG_ARRAY_STRIDE] = _edge_stride


def _pointer_field(array, field, default):
    """A glGet of an array pointer's size, type or stride (the initial values without one)."""
    def get(c):
        p = _state(c).pointers.get(array)
        return [default if p is None else getattr(p, field)]
    return get


_query._GETTERS.update({
    C.GL_SECONDARY_COLOR_ARRAY_SIZE: _pointer_field(C.GL_SECONDARY_COLOR_ARRAY, "size", 3),
    C.GL_SECONDARY_COLOR_ARRAY_TYPE: _pointer_field(C.GL_SECONDARY_COLOR_ARRAY, "type", C.GL_FLOAT),
    C.GL_SECONDARY_COLOR_ARRAY_STRIDE: _pointer_field(C.GL_SECONDARY_COLOR_ARRAY, "stride", 0),
    C.GL_FOG_COORD_ARRAY_TYPE: _pointer_field(C.GL_FOG_COORD_ARRAY, "type", C.GL_FLOAT),
    C.GL_FOG_COORD_ARRAY_STRIDE: _pointer_field(C.GL_FOG_COORD_ARRAY, "stride", 0),
    C.GL_VERTEX_ARRAY_SIZE: _pointer_field(C.GL_VERTEX_ARRAY, "size", 4),
    C.GL_VERTEX_ARRAY_TYPE: _pointer_field(C.GL_VERTEX_ARRAY, "type", C.GL_FLOAT),
    C.GL_VERTEX_ARRAY_STRIDE: _pointer_field(C.GL_VERTEX_ARRAY, "stride", 0),
    C.GL_NORMAL_ARRAY_TYPE: _pointer_field(C.GL_NORMAL_ARRAY, "type", C.GL_FLOAT),
    C.GL_NORMAL_ARRAY_STRIDE: _pointer_field(C.GL_NORMAL_ARRAY, "stride", 0),
    C.GL_COLOR_ARRAY_SIZE: _pointer_field(C.GL_COLOR_ARRAY, "size", 4),
    C.GL_COLOR_ARRAY_TYPE: _pointer_field(C.GL_COLOR_ARRAY, "type", C.GL_FLOAT),
    C.GL_COLOR_ARRAY_STRIDE: _pointer_field(C.GL_COLOR_ARRAY, "stride", 0),
    C.GL_TEXTURE_COORD_ARRAY_SIZE: _pointer_field(C.GL_TEXTURE_COORD_ARRAY, "size", 4),
    C.GL_TEXTURE_COORD_ARRAY_TYPE: _pointer_field(C.GL_TEXTURE_COORD_ARRAY, "type", C.GL_FLOAT),
    C.GL_TEXTURE_COORD_ARRAY_STRIDE: _pointer_field(C.GL_TEXTURE_COORD_ARRAY, "stride", 0),
    C.GL_INDEX_ARRAY_TYPE: _pointer_field(C.GL_INDEX_ARRAY, "type", C.GL_FLOAT),
    C.GL_INDEX_ARRAY_STRIDE: _pointer_field(C.GL_INDEX_ARRAY, "stride", 0),
})
# glGet of a client array's enable (get.c: the client-state enables are glGet names too)
_query._GETTERS.update({a: (lambda c, a=a: [int(_state(c).client_state[a])]) for a in _ARRAYS})


def gather_edge(c, first, count):
    """The edge flags (count,) bool of elements first..first+count-1 when the edge flag
    array is enabled, else None (the current flag)."""
    p = c.pointers.get(C.GL_EDGE_FLAG_ARRAY)
    if c.client_state[C.GL_EDGE_FLAG_ARRAY] and p is not None:
        return p.fetch(first, count)[:, 0] != 0
    return None


_POINTER_NAMES = {C.GL_VERTEX_ARRAY_POINTER: C.GL_VERTEX_ARRAY, C.GL_NORMAL_ARRAY_POINTER: C.GL_NORMAL_ARRAY,
                  C.GL_COLOR_ARRAY_POINTER: C.GL_COLOR_ARRAY, C.GL_INDEX_ARRAY_POINTER: C.GL_INDEX_ARRAY,
                  C.GL_TEXTURE_COORD_ARRAY_POINTER: C.GL_TEXTURE_COORD_ARRAY,
                  C.GL_EDGE_FLAG_ARRAY_POINTER: C.GL_EDGE_FLAG_ARRAY,
                  C.GL_SECONDARY_COLOR_ARRAY_POINTER: C.GL_SECONDARY_COLOR_ARRAY,
                  C.GL_FOG_COORD_ARRAY_POINTER: C.GL_FOG_COORD_ARRAY}


def glGetPointerv(pname):
    """The pointer as PyOpenGL returns it on Mesa: a numpy.uint64 address (0 when unset;
    the byte offset for an array in a buffer object; the selection and feedback buffers'
    addresses).  Inside Begin/End: GL_INVALID_OPERATION and 0 (get.c _mesa_GetPointerv)."""
    c = _state(ctx())
    if pname in _POINTER_NAMES:
        p = c.pointers.get(_POINTER_NAMES[pname])
        value = 0 if p is None else p.address
    elif pname in (C.GL_FEEDBACK_BUFFER_POINTER, C.GL_SELECTION_BUFFER_POINTER):
        buf = (c.feedback if pname == C.GL_FEEDBACK_BUFFER_POINTER else c.selection).buffer
        value = 0 if buf is None else np.asarray(buf).ctypes.data
    else:
        gl_error(c, C.GL_INVALID_ENUM, glGetPointerv, (pname,))
        return np.uint64(0)
    if not outside_begin_end(c, glGetPointerv, (pname,), changes_state=False):
        return np.uint64(0)
    return np.uint64(value)


def _normalized(a, type_):
    """Integer colours/normals to float as Mesa's vertex fetch does (unorm/snorm)."""
    if type_ == C.GL_UNSIGNED_BYTE:
        return a.astype(np.float32) / np.float32(255.0)
    if type_ == C.GL_UNSIGNED_SHORT:
        return a.astype(np.float32) / np.float32(65535.0)
    if type_ == C.GL_UNSIGNED_INT:
        return (a.astype(np.float64) / 4294967295.0).astype(np.float32)
    if type_ == C.GL_BYTE:
        return np.maximum(a.astype(np.float32) / np.float32(127.0), np.float32(-1.0))
    if type_ == C.GL_SHORT:
        return np.maximum(a.astype(np.float32) / np.float32(32767.0), np.float32(-1.0))
    if type_ == C.GL_INT:
        return np.maximum((a.astype(np.float64) / 2147483647.0).astype(np.float32), np.float32(-1.0))
    return a.astype(np.float32)


_DEFAULT_XYZW = np.array([0.0, 0.0, 0.0, 1.0], np.float32)
_constant_rows = {}     # (value, count, size) -> the rows (see _constant), a few kept


def _constant(value, count, size):
    """``count`` rows of the current normal or colour ``value`` (a disabled array): the
    same array again for the next draw of that many with that value, since nothing writes
    to a primitive's attribute arrays (the vertex stage reads them, clipping and display
    lists copy), so a large mesh drawn every frame does not fill megabytes again.  (Not
    flagged read-only: Numba would compile the kernels again for read-only arrays.)"""
    key = (value, count, size)
    a = _constant_rows.get(key)
    if a is None:
        if len(_constant_rows) >= 4:
            _constant_rows.clear()
        a = np.empty((count, size), np.float32)
        a[:] = np.array(value, np.float32)
        _constant_rows[key] = a
    return a


def gather(c, first, count):
    """(pos, nrm, col, color_varies) for elements first..first+count-1 of the enabled arrays."""
    cs, ptr = c.client_state, c.pointers
    pos = ptr[C.GL_VERTEX_ARRAY].fetch_float(first, count, 4, _DEFAULT_XYZW)
    if cs[C.GL_NORMAL_ARRAY] and C.GL_NORMAL_ARRAY in ptr:
        n = ptr[C.GL_NORMAL_ARRAY]
        nrm = _normalized(n.fetch(first, count), n.type) if n.type in (C.GL_BYTE, C.GL_SHORT, C.GL_INT) \
            else n.fetch_float(first, count, 3, _DEFAULT_XYZW)
    else:
        nrm = _constant(c.current_normal, count, 3)
    col = _colors(c, C.GL_COLOR_ARRAY, first, count)
    color_varies = col is not None
    if not color_varies:
        col = _constant(c.current_color, count, 4)
    return pos, nrm, col, color_varies


def _colors(c, array, first, count):
    """(count, 4) float32 colours of the enabled colour or secondary colour array
    (integers normalised, alpha 1 when not given), or None when it is not enabled."""
    p = c.pointers.get(array)
    if not (c.client_state[array] and p is not None):
        return None
    if p.type in (C.GL_FLOAT, C.GL_DOUBLE):
        return p.fetch_float(first, count, 4, _DEFAULT_XYZW)
    col = np.empty((count, 4), np.float32)
    col[:, 3] = 1.0
    col[:, :p.size] = _normalized(p.fetch(first, count), p.type)
    return col


def gather_extra(c, first, count):
    """(secondary colours (count, 4), fog coordinates (count,)) of the enabled GL 1.4
    arrays, each None when its array is not enabled (the current value)."""
    p = c.pointers.get(C.GL_FOG_COORD_ARRAY)
    fogc = None
    if c.client_state[C.GL_FOG_COORD_ARRAY] and p is not None:
        fogc = p.fetch(first, count)[:, 0].astype(np.float32)
    return _colors(c, C.GL_SECONDARY_COLOR_ARRAY, first, count), fogc


def gather_tex(c, first, count):
    """(texture coordinates (count, 4) or None for the current ones, given per vertex) of
    unit 0's array."""
    u = c.texture_units
    if u is not None and u.client != 0:
        return _fetch_tex(*u.client_arrays.get(0, (False, None)), first, count)
    return _fetch_tex(c.client_state[C.GL_TEXTURE_COORD_ARRAY], c.pointers.get(C.GL_TEXTURE_COORD_ARRAY),
                      first, count)


def gather_unit_tex(c, first, count):
    """The other units' texture coordinate arrays (glClientActiveTexture): unit -> (count,
    4), None when no such array is enabled."""
    u = c.texture_units
    if u is None:
        return None
    arrays = dict(u.client_arrays)
    arrays[u.client] = (c.client_state[C.GL_TEXTURE_COORD_ARRAY], c.pointers.get(C.GL_TEXTURE_COORD_ARRAY))
    out = {k: _fetch_tex(on, p, first, count)[0] for k, (on, p) in arrays.items() if k and on and p is not None}
    return out or None


def _fetch_tex(enabled, p, first, count):
    if enabled and p is not None:
        if p.type in (C.GL_FLOAT, C.GL_DOUBLE):
            return p.fetch_float(first, count, 4, _DEFAULT_XYZW), True
        tex = np.empty((count, 4), np.float32)     # integer coordinates convert unnormalised
        tex[:] = _DEFAULT_XYZW
        tex[:, :p.size] = p.fetch(first, count).astype(np.float32)
        return tex, True
    return None, False


def _ready(c, func, args, mode):
    if not outside_begin_end(c, func, args, changes_state=False):
        return False
    if mode not in _be.PRIMITIVE_MODES:
        gl_error(c, C.GL_INVALID_ENUM, func, args)
        return False
    _state(c)
    return c.client_state[C.GL_VERTEX_ARRAY] and C.GL_VERTEX_ARRAY in c.pointers


def glDrawArrays(mode, first, count):
    c = ctx()
    args = (mode, first, count)
    if count < 0 or first < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glDrawArrays, args)
    if not _ready(c, glDrawArrays, args, mode) or count == 0:
        return
    _draw_range(c, mode, first, count)


def _draw_range(c, mode, first, count, indices=None):
    """Draw (or compile) elements first..first+count-1 of the enabled arrays; ``indices``
    (int32, rebased on ``first``) for an indexed draw."""
    pos, nrm, col, varies = gather(c, first, count)
    tex, tex_varies = gather_tex(c, first, count)
    sec, fogc = gather_extra(c, first, count)
    prim = _be.Primitive(mode, pos, nrm, col, varies, c.material, indices=indices, tex=tex,
                         tex_varies=tex_varies, edge=gather_edge(c, first, count), sec=sec, fogc=fogc)
    prim.unit_tex = gather_unit_tex(c, first, count)
    _be.submit(c, prim)


def glMultiDrawArrays(mode, first, count, drawcount):
    """GL 1.4: glDrawArrays(mode, first[i], count[i]) for i < drawcount (``first`` and
    ``count``: sequences or arrays).  Errors (measured on libosmesa6): a negative drawcount
    or count, GL_INVALID_VALUE; a bad mode, GL_INVALID_ENUM; a negative first is none."""
    c = ctx()
    args = (mode, first, count, drawcount)
    if drawcount < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glMultiDrawArrays, args)
    firsts = as_array(first, np.int64)[:drawcount]
    counts = as_array(count, np.int64)[:drawcount]
    if (counts < 0).any():
        return gl_error(c, C.GL_INVALID_VALUE, glMultiDrawArrays, args)
    if not _ready(c, glMultiDrawArrays, args, mode):
        return
    for f, n in zip(firsts.tolist(), counts.tolist()):
        if n > 0 and f >= 0:
            _draw_range(c, mode, f, n)


def glDrawElements(mode, count, type, indices):
    _draw_elements(glDrawElements, (mode, count, type, indices), mode, count, type, indices)


def glDrawRangeElements(mode, start, end, count, type, indices):
    """GL 1.2: glDrawElements with the promise that the indices lie in [start, end]:
    end < start is GL_INVALID_VALUE (draw_validate.c), before the glDrawElements checks;
    indices outside the range are drawn all the same (as llvmpipe does)."""
    c = ctx()
    args = (mode, start, end, count, type, indices)
    if end < start:
        return gl_error(c, C.GL_INVALID_VALUE, glDrawRangeElements, args)
    _draw_elements(glDrawRangeElements, args, mode, count, type, indices)


def glMultiDrawElements(mode, count, type, indices, drawcount):
    """GL 1.4: glDrawElements(mode, count[i], type, indices[i]) for i < drawcount.
    ``indices`` is what GL gets, an array of pointers (a ctypes c_void_p array or an
    array of addresses; with a GL_ELEMENT_ARRAY_BUFFER bound, of byte offsets): PyOpenGL
    takes no list of index arrays.  Errors as glDrawElements, and a negative drawcount
    is GL_INVALID_VALUE."""
    c = ctx()
    args = (mode, count, type, indices, drawcount)
    if drawcount < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glMultiDrawElements, args)
    counts = as_array(count, np.int64)[:drawcount]
    if (counts < 0).any():
        return gl_error(c, C.GL_INVALID_VALUE, glMultiDrawElements, args)
    if type not in (C.GL_UNSIGNED_BYTE, C.GL_UNSIGNED_SHORT, C.GL_UNSIGNED_INT):
        return gl_error(c, C.GL_INVALID_ENUM, glMultiDrawElements, args)
    if not _ready(c, glMultiDrawElements, args, mode):
        return
    if isinstance(indices, ctypes.Array):
        pointers = [p or 0 for p in indices[:drawcount]]
    elif isinstance(indices, np.ndarray) and indices.dtype.kind in "iu":
        pointers = indices.reshape(-1)[:drawcount].tolist()
    else:
        # (PyOpenGL cannot convert a sequence of index arrays either: a KeyError there)
        raise TypeError("glMultiDrawElements: indices must be an array of pointers "
                        "(ctypes c_void_p array or integer numpy array)")
    size = np.dtype(_DTYPES[type]).itemsize
    buffered = _buffers.bound(c, C.GL_ELEMENT_ARRAY_BUFFER) is not None
    for p, n in zip(pointers, counts.tolist()):
        if n > 0:
            # client memory at the address GL is given (the caller keeps it alive)
            src = int(p) if buffered else ctypes.string_at(int(p), n * size)
            _indexed_draw(c, mode, n, type, src)


def _draw_elements(func, args, mode, count, type, indices):
    c = ctx()
    if count < 0:
        return gl_error(c, C.GL_INVALID_VALUE, func, args)
    if type not in (C.GL_UNSIGNED_BYTE, C.GL_UNSIGNED_SHORT, C.GL_UNSIGNED_INT):
        return gl_error(c, C.GL_INVALID_ENUM, func, args)
    if not _ready(c, func, args, mode) or count == 0:
        return
    _indexed_draw(c, mode, count, type, indices)


def _indexed_draw(c, mode, count, type, indices):
    idx = _indices(c, indices, _DTYPES[type], count)
    if idx is None:
        return
    lo, hi = int(idx.min()), int(idx.max())
    # (one copy: the caller may change its array after the call, a display list keeps it)
    rebased = idx.astype(np.int32) if lo == 0 else (idx.astype(np.int64) - lo).astype(np.int32)
    _draw_range(c, mode, lo, hi - lo + 1, rebased)


def _indices(c, indices, dtype, count):
    """The ``count`` indices: client data, or from the GL_ELEMENT_ARRAY_BUFFER binding at
    byte offset ``indices`` (past the buffer's end they read as 0, as in llvmpipe's
    draw module: DRAW_GET_IDX); None for a negative offset (nothing is drawn)."""
    buf = _buffers.bound(c, C.GL_ELEMENT_ARRAY_BUFFER)
    offset = None if buf is None else _buffers.pointer_offset(indices)
    if offset is None:
        return _raw_bytes(indices, dtype).view(dtype)[:count]
    if offset < 0:
        return None
    end = offset + count * np.dtype(dtype).itemsize
    return _buffers.zero_padded(buf.data, end)[offset:end].view(dtype)


def glArrayElement(i):
    """Inside glBegin/glEnd: the current attributes and a vertex from element ``i``."""
    c = _state(ctx())
    pos, nrm, col, varies = gather(c, int(i), 1)
    if c.client_state[C.GL_NORMAL_ARRAY] and C.GL_NORMAL_ARRAY in c.pointers:
        c.current_normal = tuple(float(x) for x in nrm[0])
    if varies:
        _be._set_color(*(float(x) for x in col[0]))
    tex, tex_varies = gather_tex(c, int(i), 1)
    if tex_varies:
        _be._set_texcoord(*(float(x) for x in tex[0]))
    for k, t in (gather_unit_tex(c, int(i), 1) or {}).items():
        _multitexture.glMultiTexCoord4f(C.GL_TEXTURE0 + k, *(float(x) for x in t[0]))
    edge = gather_edge(c, int(i), 1)
    if edge is not None:
        _be.glEdgeFlag(bool(edge[0]))
    sec, fogc = gather_extra(c, int(i), 1)
    if sec is not None:
        _be._set_secondary(*(float(x) for x in sec[0, :3]))
    if fogc is not None:
        _be.glFogCoordf(float(fogc[0]))
    _be._vertex(*(float(x) for x in pos[0]))


# glInterleavedArrays formats: (texcoord size, colour (size, type), normal?, vertex size)
_INTERLEAVED = {
    C.GL_V2F: (0, None, False, 2), C.GL_V3F: (0, None, False, 3),
    C.GL_C4UB_V2F: (0, (4, C.GL_UNSIGNED_BYTE), False, 2), C.GL_C4UB_V3F: (0, (4, C.GL_UNSIGNED_BYTE), False, 3),
    C.GL_C3F_V3F: (0, (3, C.GL_FLOAT), False, 3), C.GL_N3F_V3F: (0, None, True, 3),
    C.GL_C4F_N3F_V3F: (0, (4, C.GL_FLOAT), True, 3), C.GL_T2F_V3F: (2, None, False, 3),
    C.GL_T4F_V4F: (4, None, False, 4), C.GL_T2F_C4UB_V3F: (2, (4, C.GL_UNSIGNED_BYTE), False, 3),
    C.GL_T2F_C3F_V3F: (2, (3, C.GL_FLOAT), False, 3), C.GL_T2F_N3F_V3F: (2, None, True, 3),
    C.GL_T2F_C4F_N3F_V3F: (2, (4, C.GL_FLOAT), True, 3), C.GL_T4F_C4F_N3F_V4F: (4, (4, C.GL_FLOAT), True, 4),
}


def glInterleavedArrays(format, stride, pointer):
    c = _state(ctx())
    args = (format, stride, pointer)
    if format not in _INTERLEAVED:
        return gl_error(c, C.GL_INVALID_ENUM, glInterleavedArrays, args)
    if stride < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glInterleavedArrays, args)
    tsize, color, normal, vsize = _INTERLEAVED[format]
    csize = 0 if color is None else (4 if color[1] == C.GL_UNSIGNED_BYTE else 4 * color[0])
    total = 4 * tsize + csize + (12 if normal else 0) + 4 * vsize
    stride = stride or total
    src = _buffers.source(c, pointer)
    buf, offset = (None, 0) if src is None else src
    raw = _raw_bytes(pointer, np.float32) if src is None else (None if buf is not None else _buffers.EMPTY)
    cs, ptr = c.client_state, c.pointers
    cs[C.GL_TEXTURE_COORD_ARRAY] = bool(tsize)
    if tsize:
        ptr[C.GL_TEXTURE_COORD_ARRAY] = ArrayPointer(tsize, C.GL_FLOAT, stride, raw, offset, buf)
        offset += 4 * tsize
    cs[C.GL_COLOR_ARRAY] = color is not None
    if color is not None:
        ptr[C.GL_COLOR_ARRAY] = ArrayPointer(color[0], color[1], stride, raw, offset, buf)
        offset += csize
    cs[C.GL_NORMAL_ARRAY] = normal
    if normal:
        ptr[C.GL_NORMAL_ARRAY] = ArrayPointer(3, C.GL_FLOAT, stride, raw, offset, buf)
        offset += 12
    cs[C.GL_VERTEX_ARRAY] = True
    ptr[C.GL_VERTEX_ARRAY] = ArrayPointer(vsize, C.GL_FLOAT, stride, raw, offset, buf)
    cs[C.GL_INDEX_ARRAY] = cs[C.GL_EDGE_FLAG_ARRAY] = False


# (the typed forms, glVertexPointerf and the others: api/typed.py)

from . import multitexture as _multitexture  # noqa: E402
