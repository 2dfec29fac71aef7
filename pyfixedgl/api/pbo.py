"""Pixel buffer objects (GL 2.1, ARB_pixel_buffer_object): the image commands with a
buffer bound to GL_PIXEL_UNPACK_BUFFER read their image from it, those with one bound to
GL_PIXEL_PACK_BUFFER write theirs into it; the pointer argument is then a byte offset
(None, an int, ``ctypes.c_void_p``: buffers.pointer_offset).

Both check the image's extent as Mesa's _mesa_validate_pbo_access does -- the address
just after its last pixel, through the pack / unpack state (_mesa_image_address), must
not pass the end of the buffer, and the offset must be a multiple of the type's size --
and that the buffer is not mapped (_mesa_check_disallowed_mapping): GL_INVALID_OPERATION
otherwise, after the command's own checks.  An unpack hands the commands the buffer's
bytes from the offset in place of client memory, so the unpacking (pixels.unpack_values,
unpack_bitmap) is the one client images go through; a pack takes the image the command
returns to PyOpenGL with no buffer bound (tightly packed, GL's row order) and lays its
rows out in the buffer through the pack state.  PyOpenGL's glReadPixels /
glGetTexImage return the pointer argument they were given when it is one.
"""
import ctypes

import dataclasses

import numpy as np

from .. import constants as C
from . import buffers as _buffers
from ._common import gl_error


def image_layout(store, align, width, height, bpp):
    """(offset of the first pixel, row stride, offset just after the last pixel) of an
    image of ``bpp``-byte pixels (_mesa_image_address / _mesa_image_row_stride)."""
    row_len = store.row_length if store.row_length > 0 else width
    stride = -(-(row_len * bpp) // align) * align
    start = store.skip_rows * stride + store.skip_pixels * bpp
    return start, stride, start + (height - 1) * stride + width * bpp


def volume_layout(store, align, width, height, depth, bpp):
    """image_layout of a 3D image (_mesa_image_address with dimensions 3): (offset of the
    first pixel, row stride, image stride, offset just after the last pixel); an image is
    GL_*_IMAGE_HEIGHT rows (0: the height), GL_*_SKIP_IMAGES of them skipped first."""
    start, stride, _ = image_layout(store, align, width, height, bpp)
    image = (store.image_height if store.image_height > 0 else height) * stride
    start += store.skip_images * image
    return start, stride, image, start + (depth - 1) * image + (height - 1) * stride + width * bpp


def pack_volume(store, align, raw, width, height, depth, elem, out, base=0):
    """Write the tightly packed ``raw`` bytes of a width x height x depth image into
    ``out`` (uint8) at ``base`` through the pack state (volume_layout; swapped in
    ``elem``-byte units with GL_PACK_SWAP_BYTES)."""
    row = raw.size // (height * depth)
    start, stride, image, _ = volume_layout(store, align, width, height, depth, row // width)
    rows = raw.reshape(height * depth, row)
    if store.swap_bytes and elem > 1:
        rows = rows.reshape(height * depth, -1, elem)[:, :, ::-1].reshape(height * depth, row)
    for k in range(depth):
        for r in range(height):
            at = base + start + k * image + r * stride
            out[at:at + row] = rows[k * height + r]


def _bitmap_end(store, align, width, height):
    """The bitmap rule of _mesa_image_address: a row is (row length + 7) / 8 bytes
    padded to the alignment, the column's byte floor((skip + column) / 8)."""
    row_len = store.row_length if store.row_length > 0 else width
    stride = -(-((row_len + 7) // 8) // align) * align
    return (store.skip_rows + height - 1) * stride + (store.skip_pixels + width) // 8


BAD = object()      # unpack_source: the image lies outside the buffer, or it is mapped


def _offset(buf, pointer, end, type_size):
    """The buffer's byte offset for an image ending ``end`` bytes after it, or None
    (out of the buffer, misaligned, or mapped: GL_INVALID_OPERATION)."""
    offset = _buffers.pointer_offset(pointer) or 0
    if offset < 0 or offset % type_size or offset + end > buf.data.size or buf.access is not None:
        return None
    return offset


def unpack_source(c, pointer, width, height, bpp=None, type_size=1, bitmap=False):
    """What an unpacking command reads: ``pointer`` itself (client memory) when no unpack
    buffer is bound, else the buffer's bytes from the offset (bytes), or BAD (the caller
    records GL_INVALID_OPERATION where its own checks have passed).  ``bpp``: bytes a
    pixel; ``bitmap``: a 1-bit image (glBitmap, glPolygonStipple).  An empty image: no
    check."""
    buf = _buffers.bound(c, C.GL_PIXEL_UNPACK_BUFFER)
    if buf is None:
        return pointer
    if width <= 0 or height <= 0:
        return b""
    store, align = c.unpack_store, c.unpack_alignment
    end = _bitmap_end(store, align, width, height) if bitmap else image_layout(store, align, width, height, bpp)[2]
    offset = _offset(buf, pointer, end, type_size)
    return BAD if offset is None else buf.data[offset:].tobytes()


def refuse_int(pointer, argno):
    """PyOpenGL's image arguments of the unpacking commands take no plain int (it has no
    array handler for the ctypes scalar it makes of one): ctypes.ArgumentError before any
    GL call, buffer bound or not -- ``ctypes.c_void_p(offset)`` (or None) passes an
    offset.  (glReadPixels / glGetTexImage do take an int offset.)"""
    if isinstance(pointer, int) and not isinstance(pointer, bool):
        raise ctypes.ArgumentError(f"argument {argno}: TypeError: No array-type handler for an int "
                                   f"({pointer}) registered: pass ctypes.c_void_p({pointer})")


def known_type(type):
    """PyOpenGL's glReadPixels / glGetTexImage look the type's array type up before the
    GL call: KeyError for one it does not know."""
    from .texture import PACKED_TYPES
    if type not in _TYPE_SIZES and type not in PACKED_TYPES and type != C.GL_BYTE and type != C.GL_UNSIGNED_BYTE:
        raise KeyError(type)


_TYPE_SIZES = {C.GL_UNSIGNED_SHORT: 2, C.GL_SHORT: 2, C.GL_UNSIGNED_INT: 4, C.GL_INT: 4, C.GL_FLOAT: 4}


def type_size(type):
    """Bytes of one element of a pixel ``type`` (the offset's required alignment)."""
    return _TYPE_SIZES.get(type, 1)


def bound(c):
    """True while a buffer is bound to GL_PIXEL_UNPACK_BUFFER."""
    return _buffers.bound(c, C.GL_PIXEL_UNPACK_BUFFER) is not None


def pack_bound(c):
    return _buffers.bound(c, C.GL_PIXEL_PACK_BUFFER) is not None


def _checked_read(c, read):
    """(what ``read()`` returns, whether it recorded a GL error)."""
    before, c.error = c.error, C.GL_NO_ERROR
    try:
        image = read()
        return image, c.error != C.GL_NO_ERROR
    finally:
        if before != C.GL_NO_ERROR:
            c.error = before           # (the first error is the one kept)


def own_array_with_pack_buffer(c, func, args, read):
    """A reading command given no array while a pack buffer is bound: PyOpenGL passes the
    address of the array it allocates, which GL takes as an offset far past the buffer's
    end -- GL_INVALID_OPERATION after the command's own checks (for a non-empty image),
    and PyOpenGL returns its array, zeroed."""
    image, failed = _checked_read(c, read)
    if failed or image is None or not len(image):
        return image
    gl_error(c, C.GL_INVALID_OPERATION, func, args)
    return bytes(len(image)) if isinstance(image, bytes) else np.zeros_like(image)


def pack_into_buffer(c, func, args, pointer, dims, elem, read):
    """glReadPixels / glGetTexImage with a pack buffer bound: ``read()`` returns the image
    as the command hands it back with no buffer (None after its own error); its rows go
    into the buffer at the pointer's offset through the pack state (alignment, row length,
    skips; bytes swapped in ``elem``-byte units with GL_PACK_SWAP_BYTES).  Returns
    ``pointer``, as PyOpenGL does.  ``dims()``: the image's (width, height), or (width,
    height, depth) for a 3D image (its images through GL_PACK_IMAGE_HEIGHT and
    GL_PACK_SKIP_IMAGES: volume_layout)."""
    saved = c.pack_alignment          # (the command's PyOpenGL emulation sets it to 1: not here)
    try:
        image, failed = _checked_read(c, read)
    finally:
        c.pack_alignment = saved
    if failed or image is None:
        return pointer
    width, height, depth = (tuple(dims()) + (1,))[:3]
    if width <= 0 or height <= 0 or depth <= 0:
        return pointer
    raw = np.frombuffer(image, np.uint8) if isinstance(image, bytes) else \
        np.ascontiguousarray(image).reshape(-1).view(np.uint8)
    store = c.pack_store
    if depth == 1:       # (2D: no image stride, GL_PACK_SKIP_IMAGES unread)
        store = dataclasses.replace(store, image_height=0, skip_images=0)
    end = volume_layout(store, c.pack_alignment, width, height, depth, raw.size // (height * depth) // width)[3]
    buf = _buffers.bound(c, C.GL_PIXEL_PACK_BUFFER)
    offset = _offset(buf, pointer, end, elem)
    if offset is None:
        gl_error(c, C.GL_INVALID_OPERATION, func, args)
        return pointer
    pack_volume(store, c.pack_alignment, raw, width, height, depth, elem, buf.data, offset)
    return pointer


def is_offset(pointer):
    """True for a pointer argument that names a buffer offset (an int, ctypes.c_void_p,
    a VBO offset), False for client memory (and None)."""
    return pointer is not None and _buffers.pointer_offset(pointer) is not None


def pack_bitmap_into_buffer(c, func, args, pointer, width, height, write):
    """glGetPolygonStipple with a pack buffer bound: the bitmap's extent through the pack
    state (_bitmap_end, as _mesa_validate_pbo_access computes it) must lie in the buffer,
    which must not be mapped (GL_INVALID_OPERATION, nothing written); then
    ``write(bytes)`` packs the image into the buffer's bytes from the pointer's offset."""
    buf = _buffers.bound(c, C.GL_PIXEL_PACK_BUFFER)
    offset = _offset(buf, pointer, _bitmap_end(c.pack_store, c.pack_alignment, width, height), 1)
    if offset is None:
        gl_error(c, C.GL_INVALID_OPERATION, func, args)
    else:
        write(buf.data[offset:])
