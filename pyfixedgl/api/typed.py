"""PyOpenGL's typed aliases: ``glVertexPointerd``, ``glDrawElementsus``, ``glTexImage2Dub``,
``glReadPixelsf``, ... -- the generic entry point with the GL type fixed by the name's
suffix and the data converted to that type's array.

All are made here from tables (what PyOpenGL's OpenGL/GL/pointers.py and images.py
generate, measured with PyOpenGL on Mesa 22.3):

* pointers ``gl<Array>Pointer<s>(pointer)``: stride 0, the type of the suffix, the size
  (where the command has one) the last dimension of the converted array; the converted
  array is returned.  The ``b`` forms of glVertexPointer, glTexCoordPointer and
  glIndexPointer, which take no GL_BYTE, pass the bytes widened to GL_INT (as PyOpenGL);
* ``glDrawElements<s>(mode, indices)``: the count is the number of indices;
* images ``glTexImage1D<s>(target, level, internalformat, border, format, pixels)``,
  ``glTexImage2D<s>`` (the same arguments), ``glTexSubImage1D<s>(target, level, xoffset,
  format, pixels)``, ``glTexSubImage2D<s>(target, level, xoffset, yoffset, format,
  pixels)``, ``glDrawPixels<s>(format, pixels)``: width and height are the array's first
  and second dimensions (PyOpenGL's ``dimensions(array)[0]`` and ``[1]``: a numpy array
  shaped (h, w, 4) is taken as h wide, measured);
* ``glTexImage3D<s>`` and ``glTexSubImage3D<s>``: glTexImage3D and glTexSubImage3D
  themselves;
* reads ``glReadPixels<s>(x, y, width, height, format, type=<s>, array=None)`` and
  ``glGetTexImage<s>(target, level, format, type=<s>, array=None)``: the generic read
  with a default type.
"""
import functools

import numpy as np

from .. import constants as C
from ..errors import GLError
from ._common import ctx
from . import arrays as _ar
from . import buffers as _buffers
from . import pixels as _px
from . import texture as _tx

SUFFIX_TYPES = {"b": C.GL_BYTE, "d": C.GL_DOUBLE, "f": C.GL_FLOAT, "i": C.GL_INT, "s": C.GL_SHORT,
                "ub": C.GL_UNSIGNED_BYTE, "ui": C.GL_UNSIGNED_INT, "us": C.GL_UNSIGNED_SHORT}

# array -> (base command, takes a size, default size, the suffixes PyOpenGL defines,
#           suffixes whose type is GL_INT instead of their own)
_POINTERS = {
    "Vertex": (_ar.glVertexPointer, True, 3, ("b", "d", "f", "i", "s"), ("b",)),
    "TexCoord": (_ar.glTexCoordPointer, True, 2, ("b", "d", "f", "i", "s"), ("b",)),
    "Color": (_ar.glColorPointer, True, 3, ("b", "d", "f", "i", "s", "ub", "ui", "us"), ()),
    "Normal": (_ar.glNormalPointer, False, None, ("b", "d", "f", "i", "s"), ()),
    "Index": (_ar.glIndexPointer, False, None, ("b", "d", "f", "i", "s", "ub"), ("b",)),
}
_IMAGE_SUFFIXES = ("b", "f", "i", "s", "ub", "ui", "us")     # (no GL_DOUBLE images in PyOpenGL)
_READ_SUFFIXES = tuple(SUFFIX_TYPES)


def _as(data, gl_type):
    return np.ascontiguousarray(np.asarray(data, dtype=_ar._DTYPES[gl_type]))


def _pointer_alias(base, sized, default_size, gl_type):
    def typed(pointer):
        if pointer is None or _buffers.source(ctx(), pointer) is not None:
            a, size = pointer, default_size      # (a null pointer or a buffer offset: as given)
        else:
            a = _as(pointer, gl_type)
            size = a.shape[-1] if a.ndim else 1
        if sized:
            base(size, gl_type, 0, a)
        else:
            base(gl_type, 0, a)
        return a
    return typed


def _draw_elements_alias(gl_type):
    def typed(mode, indices):
        a = _as(indices, gl_type)
        _px.glDrawElements(mode, a.size, gl_type, a)     # (pixels.py's: the bitmap cache flushed first)
        return a
    return typed


def _dims(a):
    """(width, height) as PyOpenGL's typed image functions take them from the array."""
    return a.shape[0], (a.shape[1] if a.ndim > 1 else 1)


def _image_aliases(gl_type):
    def tex_image_1d(target, level, internalformat, border, format, pixels):
        a = _as(pixels, gl_type)
        _tx.glTexImage1D(target, level, internalformat, _dims(a)[0], border, format, gl_type, a)

    def tex_image_2d(target, level, internalformat, border, format, pixels):
        a = _as(pixels, gl_type)
        _tx.glTexImage2D(target, level, internalformat, *_dims(a), border, format, gl_type, a)

    def tex_sub_image_1d(target, level, xoffset, format, pixels):
        a = _as(pixels, gl_type)
        _tx.glTexSubImage1D(target, level, xoffset, _dims(a)[0], format, gl_type, a)

    def tex_sub_image_2d(target, level, xoffset, yoffset, format, pixels):
        a = _as(pixels, gl_type)
        _tx.glTexSubImage2D(target, level, xoffset, yoffset, *_dims(a), format, gl_type, a)

    def draw_pixels(format, pixels):
        a = _as(pixels, gl_type)
        _px.glDrawPixels(*_dims(a), format, gl_type, a)
    return {"glTexImage1D": tex_image_1d, "glTexImage2D": tex_image_2d, "glTexSubImage1D": tex_sub_image_1d,
            "glTexSubImage2D": tex_sub_image_2d, "glDrawPixels": draw_pixels}


def _unwritten(result, dims, format, type):
    """What PyOpenGL returns when GL refused the read (GL_DOUBLE, which GL 1.5 has no pixel
    type for: GL_INVALID_ENUM): the zeroed array it allocated, (width, height[, n])."""
    if result is not None or type != C.GL_DOUBLE or dims is None:      # (None: the caller's array)
        return result
    n = len(_tx._GET_FORMATS.get(format, (0,)))
    return np.zeros(tuple(dims) + ((n,) if n > 1 else ()), np.float64)


def _read_aliases(gl_type):
    def read_pixels(x, y, width, height, format, type=gl_type, array=None, outputType=bytes):
        r = _px.glReadPixels(x, y, width, height, format, type, array, outputType)
        return _unwritten(r, None if array is not None else (width, height), format, type)

    def get_tex_image(target, level, format, type=gl_type, array=None, outputType=bytes):
        r = _tx.glGetTexImage(target, level, format, type, array, outputType)
        img = _tx.state(ctx()).bound(target).face_images(target).get(int(level)) \
            if target in _tx._LEVEL_TARGETS and array is None else None
        dims = None if array is not None else (0, 0) if img is None else (img.width, img.height)
        return _unwritten(r, dims, format, type)
    return {"glReadPixels": read_pixels, "glGetTexImage": get_tex_image}


def _table():
    out = {}
    for array, (base, sized, default, suffixes, as_int) in _POINTERS.items():
        for s in suffixes:
            out[f"gl{array}Pointer{s}"] = _pointer_alias(base, sized, default,
                                                         C.GL_INT if s in as_int else SUFFIX_TYPES[s])
    for s in ("ub", "us", "ui"):
        out[f"glDrawElements{s}"] = _draw_elements_alias(SUFFIX_TYPES[s])
    for s in _IMAGE_SUFFIXES:
        out.update({f"{n}{s}": f for n, f in _image_aliases(SUFFIX_TYPES[s]).items()})
    for s in _READ_SUFFIXES:
        out.update({f"{n}{s}": f for n, f in _read_aliases(SUFFIX_TYPES[s]).items()})
    for name, fn in out.items():
        fn.__name__ = fn.__qualname__ = name
    return {name: _named_errors(fn) for name, fn in out.items()}


def _named_errors(fn):
    """A GLError raised by the generic entry point names the typed alias that was called,
    as PyOpenGL's wrapper does."""
    @functools.wraps(fn)
    def typed(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except GLError as exc:
            exc.baseOperation = typed
            raise
    return typed


TYPED = _table()
# PyOpenGL 3.1's glTexImage3D<s> / glTexSubImage3D<s> are the plain entry points under
# another name (every argument, the type too; errors name glTexImage3D: measured)
TYPED.update({f"{n}{s}": getattr(_tx, n) for n in ("glTexImage3D", "glTexSubImage3D") for s in _IMAGE_SUFFIXES})
globals().update(TYPED)
__all__ = sorted(TYPED)
