"""Buffer objects (GL 1.5 spec 2.9, ARB_vertex_buffer_object) for vertex arrays.

A buffer object is a numpy byte array with a usage hint.  While a buffer is bound to
GL_ARRAY_BUFFER, the pointer argument of gl*Pointer / glInterleavedArrays is a byte
offset into it (``None``, an int, ``ctypes.c_void_p``, or PyOpenGL's ``vbo.VBO`` /
``vbo + 12``, see ``pointer_offset``); the array keeps the buffer object and reads its
bytes at draw time, so glBufferSubData / glBufferData after glVertexPointer is seen.
While a buffer is bound to GL_ELEMENT_ARRAY_BUFFER, glDrawElements's indices are an
offset into it.  Draws read the buffer into the same numpy arrays as client arrays
(api/arrays.py), so the pipeline cannot tell them apart; a display list compiled from
buffer arrays keeps that copy (the spec's compile-time dereference).

As in Mesa (main/bufferobj.c): glGenBuffers reserves names that glIsBuffer does not know
until they are bound; binding any other non-zero name creates it (compatibility
profile); deleting a buffer unbinds it from both targets and from the arrays that source
it (they then read nothing, GL_*_ARRAY_BUFFER_BINDING 0).  glMapBuffer hands out the
address of the numpy store (ctypes can write through it, as PyOpenGL's mapVBO does);
glMapBufferRange (GL 3.0) the address of its first byte of the range (writes go straight
to the store, so GL_MAP_FLUSH_EXPLICIT_BIT's glFlushMappedBufferRange only checks).
The targets are the vertex array ones, GL 2.1's pixel pack / unpack buffers (read by
api/pbo.py for glReadPixels, glDrawPixels, glBitmap, glPolygonStipple and the texture
image commands) and GL 3.1's copy read / write buffers (glCopyBufferSubData); later
targets are GL_INVALID_ENUM, where Mesa accepts them.
"""
import ctypes

import numpy as np

from .. import constants as C
from .._coerce import as_array
from ._common import ctx, gl_error, outside_begin_end
from . import query as _query

ARRAY_TARGETS = (C.GL_ARRAY_BUFFER, C.GL_ELEMENT_ARRAY_BUFFER)
TARGETS = ARRAY_TARGETS + (C.GL_PIXEL_PACK_BUFFER, C.GL_PIXEL_UNPACK_BUFFER, C.GL_COPY_READ_BUFFER,
                           C.GL_COPY_WRITE_BUFFER)
USAGES = (C.GL_STREAM_DRAW, C.GL_STREAM_READ, C.GL_STREAM_COPY, C.GL_STATIC_DRAW, C.GL_STATIC_READ,
          C.GL_STATIC_COPY, C.GL_DYNAMIC_DRAW, C.GL_DYNAMIC_READ, C.GL_DYNAMIC_COPY)
ACCESS = (C.GL_READ_ONLY, C.GL_WRITE_ONLY, C.GL_READ_WRITE)
_RESERVED = object()        # a name from glGenBuffers not bound yet (Mesa's DummyBufferObject)
EMPTY = np.zeros(0, np.uint8)


class BufferObject:
    """One buffer: its bytes, usage, and map state (access None: not mapped; else the
    GL_BUFFER_ACCESS value, and the mapping's GL_MAP_* flags, offset and length)."""
    __slots__ = ("name", "data", "usage", "access", "deleted", "_mapped_stores", "map_flags", "map_offset",
                 "map_length")

    def __init__(self, name):
        self.name = name
        self.data = EMPTY
        self.usage = C.GL_STATIC_DRAW
        self.access = None
        self.deleted = False
        self._mapped_stores = []     # stores handed out by glMapBuffer (kept alive: C pointers to them exist)
        self.map_flags = self.map_offset = self.map_length = 0

    def unmap(self):
        self.access = None
        self.map_flags = self.map_offset = self.map_length = 0

    def map(self, access, flags, offset, length):
        """The address of byte ``offset`` of the store, now mapped."""
        self.access, self.map_flags, self.map_offset, self.map_length = access, flags, offset, length
        self._mapped_stores.append(self.data)
        return self.data.ctypes.data + offset


def state(c):
    """(name -> BufferObject or _RESERVED, {target: bound BufferObject or None})."""
    if not hasattr(c, "buffer_objects"):
        c.buffer_objects = {}
        c.buffer_max_name = 0
        c.buffer_bindings = dict.fromkeys(TARGETS)
    return c.buffer_objects, c.buffer_bindings


def bound(c, target):
    """The buffer object bound to ``target`` (None: none)."""
    return state(c)[1][target]


def pointer_offset(pointer):
    """The byte offset a gl*Pointer / glDrawElements pointer means while a buffer is bound
    (None, an int, ctypes.c_void_p, PyOpenGL's vbo.VBO (0) and VBOOffset); None when it is
    client data (an array, bytes, a list)."""
    if pointer is None:
        return 0
    if isinstance(pointer, (int, np.integer)) and not isinstance(pointer, bool):
        return int(pointer)
    if isinstance(pointer, ctypes.c_void_p):
        return pointer.value or 0
    offset = getattr(type(pointer), "_gl_buffer_offset_", None)
    if offset is not None:
        return int(pointer._gl_buffer_offset_)
    return None


def source(c, pointer):
    """(buffer object, byte offset) when ``pointer`` reads from the GL_ARRAY_BUFFER binding,
    else None (client memory).  A vbo.VBO passed with no buffer bound is a null pointer
    in GL: (None, 0)."""
    buf = bound(c, C.GL_ARRAY_BUFFER)
    offset = pointer_offset(pointer)
    if buf is None:
        return (None, 0) if getattr(type(pointer), "_gl_buffer_offset_", None) is not None else None
    return None if offset is None else (buf, offset)


def _target(c, func, target, args):
    """The binding of ``target``; records GL_INVALID_ENUM (bad target) or
    GL_INVALID_OPERATION (no buffer bound) and returns None (get_buffer in bufferobj.c)."""
    if not outside_begin_end(c, func, args, changes_state=False):
        return None
    if target not in TARGETS:
        gl_error(c, C.GL_INVALID_ENUM, func, args)
        return None
    buf = state(c)[1][target]
    if buf is None:
        gl_error(c, C.GL_INVALID_OPERATION, func, args)
    return buf


def _names(buffers):
    if isinstance(buffers, (int, np.integer)):
        return [int(buffers)]
    if isinstance(buffers, ctypes._SimpleCData):
        return [int(buffers.value)]
    return [int(b) for b in as_array(buffers, np.int64)]


def glGenBuffers(n, buffers=None):
    """``n`` new names as PyOpenGL returns them: one as a numpy uint32 scalar, several (or
    none) as a uint32 array.  As Mesa's hash table does, they follow the highest name ever
    used (deleted names are not reused)."""
    c = ctx()
    if not outside_begin_end(c, glGenBuffers, (n,), changes_state=False):
        return None
    if n < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glGenBuffers, (n,))
    objects = state(c)[0]
    names = list(range(c.buffer_max_name + 1, c.buffer_max_name + 1 + n))
    for k in names:
        objects[k] = _RESERVED
    c.buffer_max_name += n
    return np.uint32(names[0]) if n == 1 else np.array(names, np.uint32)


def glDeleteBuffers(n, buffers):
    """glDeleteBuffers(n, buffers) (``buffers``: an int, sequence, array or ctypes value).
    A deleted buffer is unbound everywhere in the context."""
    c = ctx()
    args = (n, buffers)
    if not outside_begin_end(c, glDeleteBuffers, args):
        return
    if n < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glDeleteBuffers, args)
    objects, bindings = state(c)
    names = _names(buffers)
    for name in names[:n]:
        obj = objects.pop(name, None) if name else None
        if obj is None or obj is _RESERVED:
            continue
        obj.deleted = True
        obj.unmap()
        for target, b in bindings.items():
            if b is obj:
                bindings[target] = None
        for p in getattr(c, "pointers", {}).values():
            if p.buffer is obj:
                p.buffer, p.data = None, EMPTY   # (GL: the offset becomes a client address)


def glIsBuffer(buffer):
    """1 for a name that is bound or was (a glGenBuffers name never bound: 0); PyOpenGL
    returns the GLboolean as an int."""
    c = ctx()
    if not outside_begin_end(c, glIsBuffer, (buffer,), changes_state=False):
        return 0
    obj = state(c)[0].get(int(buffer))
    return int(obj is not None and obj is not _RESERVED)


def glBindBuffer(target, buffer):
    c = ctx()
    args = (target, buffer)
    if not outside_begin_end(c, glBindBuffer, args, changes_state=False):
        return
    if target not in TARGETS:
        return gl_error(c, C.GL_INVALID_ENUM, glBindBuffer, args)
    objects, bindings = state(c)
    name = int(buffer)
    if name == 0:
        bindings[target] = None
        return
    obj = objects.get(name)
    if obj is None or obj is _RESERVED:
        obj = objects[name] = BufferObject(name)
        c.buffer_max_name = max(c.buffer_max_name, name)
    bindings[target] = obj


def _raw(data):
    """The bytes of ``data`` (numpy array, bytes, ctypes array or value, None: none).
    PyOpenGL refuses lists and tuples here (it cannot tell their type): so do we."""
    if data is None:
        return EMPTY
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(data, np.uint8)
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    if isinstance(data, (ctypes.Array, ctypes.Structure, ctypes._SimpleCData)):
        return np.frombuffer(bytes(memoryview(data).cast("B")), np.uint8)
    if isinstance(data, (list, tuple)):
        raise NotImplementedError("Haven't implemented type-inference for lists yet")
    return np.ascontiguousarray(np.asarray(data)).reshape(-1).view(np.uint8)


def _sized(size, data):
    """(the bytes of ``data``, ``size`` or, when None, their count)."""
    raw = _raw(data)
    return raw, raw.size if size is None else size


def _store(raw, size):
    """``size`` bytes from ``raw``: a copy, as glBufferData copies; zeros (undefined in
    GL) where ``raw`` is shorter."""
    out = np.zeros(size, np.uint8)
    k = min(size, raw.size)
    out[:k] = raw[:k]
    return out


def glBufferData(target, size, data=None, usage=None):
    """glBufferData(target, size, data, usage); PyOpenGL's glBufferData(target, data,
    usage) too (the size is the data's byte count).  ``data`` None allocates."""
    if usage is None:                     # PyOpenGL's three-argument form
        size, data, usage = None, size, data
    raw, size = _sized(size, data)
    c = ctx()
    args = (target, size, data, usage)
    buf = _target(c, glBufferData, target, args)
    if buf is None:
        return
    if size < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glBufferData, args)
    if usage not in USAGES:
        return gl_error(c, C.GL_INVALID_ENUM, glBufferData, args)
    buf.unmap()                           # (a mapped buffer is unmapped: not an error)
    buf.data = _store(raw, int(size))
    buf.usage = int(usage)


def _range_good(c, func, buf, offset, size, args):
    """buffer_object_subdata_range_good: sizes, bounds, not mapped."""
    if size < 0 or offset < 0 or offset + size > buf.data.size:
        gl_error(c, C.GL_INVALID_VALUE, func, args)
        return False
    if buf.access is not None:
        gl_error(c, C.GL_INVALID_OPERATION, func, args)
        return False
    return True


def glBufferSubData(target, offset, size=None, data=None):
    """glBufferSubData(target, offset, size, data); PyOpenGL's (target, offset, data) too."""
    if data is None and size is not None and not isinstance(size, (int, np.integer)):
        size, data = None, size
    if size is None and data is None:
        raise TypeError("Need data or size")
    raw, size = _sized(size, data)
    c = ctx()
    args = (target, offset, size, data)
    buf = _target(c, glBufferSubData, target, args)
    if buf is None or not _range_good(c, glBufferSubData, buf, offset, size, args):
        return
    if size:
        buf.data[offset:offset + size] = _store(raw, int(size))


def glGetBufferSubData(target, offset, size, data=None):
    """The bytes offset..offset+size-1 as a uint8 array (PyOpenGL's return when ``data``
    is None); with ``data`` (a numpy array) they are written into it."""
    c = ctx()
    args = (target, offset, size)
    buf = _target(c, glGetBufferSubData, target, args)
    if buf is None or not _range_good(c, glGetBufferSubData, buf, offset, size, args):
        return np.zeros(max(int(size), 0), np.uint8) if data is None else data   # (PyOpenGL's zeroed output)
    out = buf.data[offset:offset + size].copy()
    if data is None:
        return out
    np.asarray(data).reshape(-1).view(np.uint8)[:size] = out
    return data


_PARAMETERS = {
    C.GL_BUFFER_SIZE: lambda b: b.data.size,
    C.GL_BUFFER_USAGE: lambda b: b.usage,
    C.GL_BUFFER_ACCESS: lambda b: C.GL_READ_WRITE if b.access is None else b.access,
    C.GL_BUFFER_MAPPED: lambda b: int(b.access is not None),
    C.GL_BUFFER_ACCESS_FLAGS: lambda b: b.map_flags,
    C.GL_BUFFER_MAP_OFFSET: lambda b: b.map_offset,
    C.GL_BUFFER_MAP_LENGTH: lambda b: b.map_length,
}


def glGetBufferParameteriv(target, pname, params=None):
    """A numpy int32.  A pname PyOpenGL has no size for raises KeyError before any GL
    call, as PyOpenGL does (so no GL error)."""
    if pname not in _PARAMETERS:
        raise KeyError(f"Unknown specifier {pname}", "glGetBufferParameteriv")
    c = ctx()
    args = (target, pname)
    buf = _target(c, glGetBufferParameteriv, target, args)
    return np.int32(0 if buf is None else _PARAMETERS[pname](buf))   # (after an error: PyOpenGL's zeroed output)


def glMapBuffer(target, access):
    """The address of the buffer's bytes (an int, as PyOpenGL returns it); GL_INVALID_ENUM
    for a bad access, GL_INVALID_OPERATION when mapped already or empty."""
    c = ctx()
    args = (target, access)
    buf = _target(c, glMapBuffer, target, args)
    if buf is None:
        return None
    if access not in ACCESS:
        return gl_error(c, C.GL_INVALID_ENUM, glMapBuffer, args)
    if buf.access is not None or not buf.data.size:     # (an empty buffer: Mesa's "length = 0")
        return gl_error(c, C.GL_INVALID_OPERATION, glMapBuffer, args)
    return buf.map(int(access), _ACCESS_FLAGS[access], 0, buf.data.size)


_ACCESS_FLAGS = {C.GL_READ_ONLY: C.GL_MAP_READ_BIT, C.GL_WRITE_ONLY: C.GL_MAP_WRITE_BIT,
                 C.GL_READ_WRITE: C.GL_MAP_READ_BIT | C.GL_MAP_WRITE_BIT}
_MAP_BITS = (C.GL_MAP_READ_BIT | C.GL_MAP_WRITE_BIT | C.GL_MAP_INVALIDATE_RANGE_BIT | C.GL_MAP_INVALIDATE_BUFFER_BIT
             | C.GL_MAP_FLUSH_EXPLICIT_BIT | C.GL_MAP_UNSYNCHRONIZED_BIT)
_READ_EXCLUDES = C.GL_MAP_INVALIDATE_RANGE_BIT | C.GL_MAP_INVALIDATE_BUFFER_BIT | C.GL_MAP_UNSYNCHRONIZED_BIT


def _map_range_error(buf, offset, length, access):
    """bufferobj.c validate_map_buffer_range, in its order (None: no error)."""
    if offset < 0 or length < 0:
        return C.GL_INVALID_VALUE
    if length == 0:
        return C.GL_INVALID_OPERATION
    if access & ~_MAP_BITS:
        return C.GL_INVALID_VALUE
    if (not access & (C.GL_MAP_READ_BIT | C.GL_MAP_WRITE_BIT)
            or (access & C.GL_MAP_READ_BIT and access & _READ_EXCLUDES)
            or (access & C.GL_MAP_FLUSH_EXPLICIT_BIT and not access & C.GL_MAP_WRITE_BIT)):
        return C.GL_INVALID_OPERATION
    if offset + length > buf.data.size:
        return C.GL_INVALID_VALUE
    if buf.access is not None:
        return C.GL_INVALID_OPERATION
    return None


def glMapBufferRange(target, offset, length, access):
    """The address of byte ``offset`` (an int, as PyOpenGL returns it; None after an
    error).  The INVALIDATE bits leave the bytes as they are (undefined in GL)."""
    c = ctx()
    args = (target, offset, length, access)
    buf = _target(c, glMapBufferRange, target, args)
    if buf is None:
        return None
    offset, length, access = int(offset), int(length), int(access)
    err = _map_range_error(buf, offset, length, access)
    if err is not None:
        return gl_error(c, err, glMapBufferRange, args)
    rw = access & (C.GL_MAP_READ_BIT | C.GL_MAP_WRITE_BIT)
    mode = {C.GL_MAP_READ_BIT: C.GL_READ_ONLY, C.GL_MAP_WRITE_BIT: C.GL_WRITE_ONLY}.get(rw, C.GL_READ_WRITE)
    return buf.map(mode, access, offset, length)


def glFlushMappedBufferRange(target, offset, length):
    """Checks only (bufferobj.c flush_mapped_buffer_range): the mapping is the store."""
    c = ctx()
    args = (target, offset, length)
    buf = _target(c, glFlushMappedBufferRange, target, args)
    if buf is None:
        return
    if offset < 0 or length < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glFlushMappedBufferRange, args)
    if buf.access is None or not buf.map_flags & C.GL_MAP_FLUSH_EXPLICIT_BIT:
        return gl_error(c, C.GL_INVALID_OPERATION, glFlushMappedBufferRange, args)
    if offset + length > buf.map_length:
        return gl_error(c, C.GL_INVALID_VALUE, glFlushMappedBufferRange, args)


def glCopyBufferSubData(readTarget, writeTarget, readOffset, writeOffset, size):
    """GL 3.1: ``size`` bytes from one bound buffer to another (bufferobj.c
    copy_buffer_sub_data's checks, in its order)."""
    c = ctx()
    args = (readTarget, writeTarget, readOffset, writeOffset, size)
    src = _target(c, glCopyBufferSubData, readTarget, args)
    if src is None:
        return
    dst = _target(c, glCopyBufferSubData, writeTarget, args)
    if dst is None:
        return
    if src.access is not None or dst.access is not None:
        return gl_error(c, C.GL_INVALID_OPERATION, glCopyBufferSubData, args)
    r, w, n = int(readOffset), int(writeOffset), int(size)
    if (r < 0 or w < 0 or n < 0 or r + n > src.data.size or w + n > dst.data.size
            or (src is dst and r < w + n and w < r + n)):
        return gl_error(c, C.GL_INVALID_VALUE, glCopyBufferSubData, args)
    dst.data[w:w + n] = src.data[r:r + n].copy()


def glUnmapBuffer(target):
    c = ctx()
    buf = _target(c, glUnmapBuffer, target, (target,))
    if buf is None:
        return 0
    if buf.access is None:
        gl_error(c, C.GL_INVALID_OPERATION, glUnmapBuffer, (target,))
        return 0
    buf.unmap()
    return 1            # (PyOpenGL returns the GLboolean as an int)


def glGetBufferPointerv(target, pname, params=None):
    c = ctx()
    args = (target, pname)
    if pname != C.GL_BUFFER_MAP_POINTER:
        return gl_error(c, C.GL_INVALID_ENUM, glGetBufferPointerv, args)
    buf = _target(c, glGetBufferPointerv, target, args)
    if buf is None:
        return None
    return buf.data.ctypes.data + buf.map_offset if buf.access is not None else None


def zero_padded(raw, size):
    """``raw`` (a buffer's bytes), zeros after its end up to ``size`` bytes."""
    if size <= raw.size:
        return raw
    out = np.zeros(size, np.uint8)
    out[:raw.size] = raw
    return out


def restore_bindings(c, saved):
    """glPopClientAttrib: the bindings saved by glPushClientAttrib, bound again by name
    (attrib.c restore_array_attrib calls glBindBuffer with the saved names)."""
    for target in ARRAY_TARGETS:      # (the pixel buffers are pixel store state, not array state)
        obj = saved.get(target)
        glBindBuffer(target, 0 if obj is None else obj.name)


def _array_binding(which):
    def get(c):
        p = getattr(c, "pointers", {}).get(which)
        return [p.buffer.name if p is not None and p.buffer is not None else 0]
    return get


def _binding(target):
    return lambda c: [0 if state(c)[1][target] is None else state(c)[1][target].name]


_query._GETTERS.update({
    C.GL_ARRAY_BUFFER_BINDING: _binding(C.GL_ARRAY_BUFFER),
    C.GL_ELEMENT_ARRAY_BUFFER_BINDING: _binding(C.GL_ELEMENT_ARRAY_BUFFER),
    C.GL_PIXEL_PACK_BUFFER_BINDING: _binding(C.GL_PIXEL_PACK_BUFFER),
    C.GL_PIXEL_UNPACK_BUFFER_BINDING: _binding(C.GL_PIXEL_UNPACK_BUFFER),
    C.GL_COPY_READ_BUFFER: _binding(C.GL_COPY_READ_BUFFER),       # (the binding queries use the target enums)
    C.GL_COPY_WRITE_BUFFER: _binding(C.GL_COPY_WRITE_BUFFER),
    C.GL_VERTEX_ARRAY_BUFFER_BINDING: _array_binding(C.GL_VERTEX_ARRAY),
    C.GL_NORMAL_ARRAY_BUFFER_BINDING: _array_binding(C.GL_NORMAL_ARRAY),
    C.GL_COLOR_ARRAY_BUFFER_BINDING: _array_binding(C.GL_COLOR_ARRAY),
    C.GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING: _array_binding(C.GL_TEXTURE_COORD_ARRAY),
    C.GL_INDEX_ARRAY_BUFFER_BINDING: _array_binding(C.GL_INDEX_ARRAY),
    C.GL_EDGE_FLAG_ARRAY_BUFFER_BINDING: _array_binding(C.GL_EDGE_FLAG_ARRAY),
    C.GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING: _array_binding(C.GL_SECONDARY_COLOR_ARRAY),
    C.GL_FOG_COORD_ARRAY_BUFFER_BINDING: _array_binding(C.GL_FOG_COORD_ARRAY),
})

# ARB_vertex_buffer_object's names (PyOpenGL's OpenGL.GL.ARB.vertex_buffer_object)
glGenBuffersARB, glDeleteBuffersARB, glIsBufferARB, glBindBufferARB = glGenBuffers, glDeleteBuffers, glIsBuffer, glBindBuffer
glBufferDataARB, glBufferSubDataARB, glGetBufferSubDataARB = glBufferData, glBufferSubData, glGetBufferSubData
glGetBufferParameterivARB, glMapBufferARB, glUnmapBufferARB = glGetBufferParameteriv, glMapBuffer, glUnmapBuffer
glGetBufferPointervARB = glGetBufferPointerv

__all__ = [n for n in dir() if n.startswith("gl") and callable(globals()[n])]
