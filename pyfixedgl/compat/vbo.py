"""``OpenGL.arrays.vbo`` over pyfixedgl: PyOpenGL's VBO helper class, with its behaviour.

- ``VBO(data, usage='GL_DYNAMIC_DRAW', target='GL_ARRAY_BUFFER', size=None)``: ``usage``
  and ``target`` may be names (``'GL_STATIC_DRAW'``, ``'GL_ELEMENT_ARRAY_BUFFER_ARB'``),
  resolved when the buffer is created; ``size`` defaults to the data's byte count.
- The GL buffer is made at the first ``bind()`` (or ``int(vbo)``); ``bind()`` binds it and
  copies the data: all of it with glBufferData the first time and after ``set_array``,
  later only the slices assigned with ``vbo[a:b] = ...`` (glBufferSubData).
- ``unbind()`` binds 0 to the target; ``with vbo:`` binds and unbinds; ``delete()``
  deletes the buffer (so does garbage collection, while the context that made it is
  current).
- Passed as a gl*Pointer / glDrawElements pointer, a VBO means offset 0 in the bound
  buffer and ``vbo + 12`` (a ``VBOOffset``) offset 12 (``api/buffers.pointer_offset``).
- Unknown attributes come from the data array (``vbo.shape``, ``vbo.dtype``), ``len(vbo)``
  is the array's.
- ``mapVBO(vbo, access)`` maps the bound buffer as a numpy uint8 array, unmapped when the
  array is collected.
"""
import ctypes
import weakref

import numpy as np

__all__ = ("VBO", "VBOHandler", "mapVBO")


def _gl():
    from .. import GL
    return GL


class Implementation:
    """PyOpenGL's ``vbo.Implementation``: the buffer functions and constants it uses."""

    EXPORTED_NAMES = ("glGenBuffers glBindBuffer glBufferData glBufferSubData glDeleteBuffers glMapBuffer "
                      "glUnmapBuffer GL_STATIC_DRAW GL_STATIC_READ GL_STATIC_COPY GL_DYNAMIC_DRAW "
                      "GL_DYNAMIC_READ GL_DYNAMIC_COPY GL_STREAM_DRAW GL_STREAM_READ GL_STREAM_COPY "
                      "GL_ARRAY_BUFFER GL_ELEMENT_ARRAY_BUFFER").split()
    available = True

    def __init__(self):
        gl = _gl()
        for name in self.EXPORTED_NAMES:
            setattr(self, name, getattr(gl, name))

    def __bool__(self):
        return self.available

    @staticmethod
    def basename(name):
        for suffix in ("_ARB", "ARB"):
            if name.endswith(suffix):
                return name[:-len(suffix)]
        return name


_IMPLEMENTATION = []


def get_implementation(*args):
    if not _IMPLEMENTATION:
        _IMPLEMENTATION.append(Implementation())
    return _IMPLEMENTATION[0]


def _byte_count(data):
    if isinstance(data, (bytes, bytearray)):
        return len(data)
    if isinstance(data, ctypes.Array):
        return ctypes.sizeof(data)
    return np.asarray(data).nbytes


def _delete_names(names, owner):
    """Garbage collection of a VBO: its buffers go while their context is current."""
    from .. import context
    if owner() is None or context.current() is not owner():
        names.clear()
        return
    while names:
        _gl().glDeleteBuffers(1, [names.pop()])


class VBO:
    """A buffer object holding ``data`` (see the module docstring)."""
    copied = False
    _gl_buffer_offset_ = 0          # (as a pointer: offset 0 in the bound buffer)
    _OWN = ("data", "usage", "target", "buffers", "copied", "size", "implementation", "_copy_segments")

    def __init__(self, data, usage="GL_DYNAMIC_DRAW", target="GL_ARRAY_BUFFER", size=None):
        self.usage = usage
        self.set_array(data, size)
        self.target = target
        self.buffers = []
        self._copy_segments = []

    implementation = property(get_implementation)

    def resolve(self, value):
        """A constant's name (str or bytes) -> its value."""
        if isinstance(value, bytes):
            value = value.decode()
        if isinstance(value, str):
            return getattr(self.implementation, self.implementation.basename(value))
        return value

    def set_array(self, data, size=None):
        """New data for the whole buffer (copied at the next bind)."""
        self.data = data
        self.copied = False
        if size is not None:
            self.size = size
        elif data is not None:
            self.size = _byte_count(data)

    def __setitem__(self, key, array):
        """Assign to a slice of the data; a buffer already filled gets those bytes at the
        next bind (glBufferSubData at the slice's byte range)."""
        if key.step not in (None, 1):
            raise NotImplementedError("Don't know how to map stepped arrays yet")
        data = np.asarray(array)
        n = len(self.data)
        start, stop = key.start or 0, key.stop or n        # (PyOpenGL's reading of the slice)
        start = max(start + n, 0) if start < 0 else start
        stop = max(stop + n, 0) if stop < 0 else stop
        self.data[key] = data
        if not (self.copied and self.buffers):
            return
        if start - stop == n:
            self.copied = False
        elif len(data):
            row = np.asarray(self.data[0]).nbytes
            self._copy_segments.append((start * row, (stop - start) * row, data))

    def __len__(self):
        return len(self.data)

    def __getattr__(self, key):
        if key in self._OWN or key.startswith("__"):
            raise AttributeError(key)
        return getattr(self.data, key)

    def create_buffers(self):
        assert not self.buffers, "Already created the buffer"
        from .. import context
        self.buffers = [int(np.asarray(self.implementation.glGenBuffers(1)).reshape(-1)[0])]
        self.target = self.resolve(self.target)
        self.usage = self.resolve(self.usage)
        weakref.finalize(self, _delete_names, self.buffers, weakref.ref(context.current()))
        return self.buffers

    def copy_data(self):
        """The data to the bound buffer: all of it, or the slices assigned since."""
        assert self.buffers, "Should do create_buffers before copy_data"
        impl = self.implementation
        if self.copied:
            while self._copy_segments:
                start, size, data = self._copy_segments.pop(0)
                impl.glBufferSubData(self.target, start, size, data)
        else:
            if self.data is not None and self.size is None:
                self.size = _byte_count(self.data)
            impl.glBufferData(self.target, self.size, self.data, self.usage)
            self.copied = True

    def delete(self):
        """Delete the buffer now."""
        while self.buffers:
            self.implementation.glDeleteBuffers(1, [self.buffers.pop(0)])

    def __int__(self):
        if not self.buffers:
            self.create_buffers()
        return self.buffers[0]

    def bind(self):
        if not self.buffers:
            self.create_buffers()
        self.implementation.glBindBuffer(self.target, self.buffers[0])
        self.copy_data()

    def unbind(self):
        self.implementation.glBindBuffer(self.target, 0)

    def __add__(self, other):
        other = getattr(other, "offset", other)
        assert isinstance(other, int), "Only know how to add integer/long offsets"
        return VBOOffset(self, other)

    __enter__ = bind

    def __exit__(self, exc_type=None, exc_val=None, exc_tb=None):
        self.unbind()
        return False


class VBOOffset:
    """``vbo + offset``: a pointer ``offset`` bytes into the VBO's buffer."""

    def __init__(self, vbo, offset):
        self.vbo = vbo
        self.offset = offset

    @property
    def _gl_buffer_offset_(self):
        return self.offset

    def __getattr__(self, key):
        if key == "vbo" or key.startswith("__"):
            raise AttributeError(f"No {key!r} key in VBOOffset")
        return getattr(self.vbo, key)

    def __add__(self, other):
        return VBOOffset(self.vbo, self.offset + getattr(other, "offset", other))


class VBOHandler:
    """(PyOpenGL's format handler for VBOs; pyfixedgl reads VBOs directly.)"""


VBOOffsetHandler = VBOHandler
_cleaners = {}


def mapVBO(vbo, access=0x88BA):      # GL_READ_WRITE
    """The bound buffer mapped as a uint8 array; glUnmapBuffer when it is collected."""
    vp = vbo.implementation.glMapBuffer(vbo.target, access)
    array = np.frombuffer((ctypes.c_ubyte * vbo.size).from_address(vp), np.uint8)

    def clean(ref, target=vbo.target):
        if _cleaners.pop(vbo, None) is not None:
            vbo.implementation.glUnmapBuffer(target)
    _cleaners[vbo] = weakref.ref(array, clean)
    return array
