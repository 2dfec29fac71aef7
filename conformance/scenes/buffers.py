"""Buffer objects (GL 1.5 / ARB_vertex_buffer_object) as the sources of vertex arrays.

The raw entry points, as PyOpenGL programs call them: glGenBuffers, glBindBuffer,
glBufferData(target, size, data, usage), glBufferSubData, gl*Pointer with byte offsets
(``ctypes.c_void_p``, ``None``) and glDrawElements with an offset into an element buffer.
The lighting state is that of arrays_lists' sphere scenes (no new vertex kernels).
"""
import ctypes

import numpy as np

from conformance.scenes import scene
from conformance.scenes._common import clear, light, lit_view, material, ortho
from conformance.scenes.arrays_lists import _sphere_arrays
from conformance.scenes.primitives import color

HEADER = 20      # bytes of other data before the vertices in the buffer (offsets are not 0)


def _interleaved_sphere():
    """One record per vertex: position 3f, a 4-byte pad, normal 3f, colour 4ub (32
    bytes), after HEADER bytes of padding; and the sphere's quad indices."""
    pos, nrm, idx = _sphere_arrays(16, 10)
    rec = np.dtype([("pos", "<f4", 3), ("pad", "<f4"), ("nrm", "<f4", 3), ("col", "u1", 4)])
    v = np.zeros(len(pos), rec)
    v["pos"], v["nrm"], v["pad"] = pos, nrm, 7.0
    v["col"][:, :3] = (np.abs(nrm) * 255).astype(np.uint8)
    v["col"][:, 3] = 200
    raw = np.concatenate([np.full(HEADER, 0xAB, np.uint8), v.view(np.uint8)])
    return raw, rec.itemsize, idx


@scene(width=96, height=96)
def vbo_interleaved_sphere_index_buffer(gl):
    """A lit sphere from one interleaved buffer (stride 32, offsets 20/36/48: position,
    normal, unsigned-byte colour with GL_COLOR_MATERIAL and blending), its indices in an element
    buffer (after 6 bytes of other data) drawn in two glDrawElements calls at two offsets
    with a translation between them."""
    lit_view(gl, 96, 96, distance=2.5, global_ambient=(0.2, 0.2, 0.2, 1.0))
    light(gl, 0, position=(0.0, 0.5, 1.0, 0.0))
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    raw, stride, idx = _interleaved_sphere()
    vbo, ibo = gl.glGenBuffers(2)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, vbo)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, raw.nbytes, raw, gl.GL_STATIC_DRAW)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, ibo)
    head = np.array([9, 9, 9], np.uint16)        # 6 bytes before the indices
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, head.nbytes + idx.nbytes, None, gl.GL_STATIC_DRAW)
    gl.glBufferSubData(gl.GL_ELEMENT_ARRAY_BUFFER, 0, head.nbytes, head)
    gl.glBufferSubData(gl.GL_ELEMENT_ARRAY_BUFFER, head.nbytes, idx.nbytes, idx)
    for a in (gl.GL_VERTEX_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_COLOR_ARRAY):
        gl.glEnableClientState(a)
    gl.glVertexPointer(3, gl.GL_FLOAT, stride, ctypes.c_void_p(HEADER))
    gl.glNormalPointer(gl.GL_FLOAT, stride, ctypes.c_void_p(HEADER + 16))
    gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, stride, ctypes.c_void_p(HEADER + 28))
    half = len(idx) // 2
    gl.glDrawElements(gl.GL_QUADS, half, gl.GL_UNSIGNED_SHORT, ctypes.c_void_p(head.nbytes))
    gl.glTranslatef(0.3, -0.2, 0.0)
    gl.glDrawElements(gl.GL_QUADS, len(idx) - half, gl.GL_UNSIGNED_SHORT,
                      ctypes.c_void_p(head.nbytes + 2 * half))
    for a in (gl.GL_COLOR_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_VERTEX_ARRAY):
        gl.glDisableClientState(a)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 0)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    gl.glDeleteBuffers(2, [vbo, ibo])


def _fan(cx, cy, r, n=7, turn=0.0):
    a = turn + np.arange(n) * 2 * np.pi / n
    return np.stack([cx + r * np.cos(a), cy + r * np.sin(a)], axis=1).astype(np.float32)


@scene(width=96, height=96)
def vbo_subdata_lists_and_client_arrays(gl):
    """Unlit 2-D fans and strips from buffers: the buffer is read at the draw, so
    glBufferSubData and glBufferData after glVertexPointer are seen; a display list
    compiled from buffer arrays keeps the data of its compile time after glBufferSubData;
    glInterleavedArrays from a buffer at an offset; unsigned-byte indices at an odd
    offset in an element buffer; binding 0 returns gl*Pointer to client arrays."""
    clear(gl, depth=False)
    ortho(gl)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    pos = _fan(-0.6, 0.6, 0.3)
    col = np.array([color(i) for i in range(7)], np.float32)
    vbo = gl.glGenBuffers(1)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, vbo)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, pos.nbytes + col.nbytes, None, gl.GL_DYNAMIC_DRAW)
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 0, pos.nbytes, pos)
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, pos.nbytes, col.nbytes, col)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, None)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, ctypes.c_void_p(pos.nbytes))
    gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 7)
    # a list compiled now keeps these positions and colours
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 1, 6)
    gl.glEndList()
    # new positions (after the pointer call): drawn from the buffer as it is now
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 0, pos.nbytes, _fan(0.5, 0.55, 0.35, turn=0.3))
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, pos.nbytes, 12, np.array([1, 1, 1], np.float32))
    gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 7)
    gl.glTranslatef(0.05, -0.7, 0.0)
    gl.glCallList(lst)                        # the compile-time fan, shifted down
    gl.glLoadIdentity()
    # glBufferData replaces the store: the pointers (same offsets) read the new one
    pos2 = _fan(-0.55, -0.6, 0.3, n=7, turn=0.2)
    col2 = col[::-1].copy()
    gl.glBufferData(gl.GL_ARRAY_BUFFER, pos2.nbytes + col2.nbytes,
                    np.concatenate([pos2.view(np.uint8).ravel(), col2.view(np.uint8).ravel()]),
                    gl.GL_STREAM_DRAW)
    gl.glDrawArrays(gl.GL_LINE_LOOP, 0, 7)
    # interleaved C3F_V3F records after 8 bytes; indices (bytes) at offset 3
    recs = np.array([[1, 0.5, 0, 0.1, -0.2, 0], [0, 1, 0.5, 0.9, -0.3, 0], [0.5, 0, 1, 0.6, 0.2, 0],
                     [1, 1, 1, 0.15, 0.1, 0]], np.float32)
    ibo = gl.glGenBuffers(1)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 8 + recs.nbytes, None, gl.GL_STATIC_DRAW)
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 8, recs.nbytes, recs)
    gl.glInterleavedArrays(gl.GL_C3F_V3F, 0, ctypes.c_void_p(8))
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, ibo)
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, 9, bytes([7, 7, 7, 0, 1, 2, 0, 2, 3]), gl.GL_STATIC_DRAW)
    gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_BYTE, ctypes.c_void_p(3))
    # unbound: the pointers are client arrays again (the buffer arrays stay as they were)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 0)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    tri = np.array([[-0.95, -0.1], [-0.3, -0.05], [-0.6, 0.3]], np.float32)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, tri)
    gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, np.array([0, 1, 2], np.uint32))
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDeleteBuffers(2, [vbo, ibo])


def _vbo_module(gl):
    """PyOpenGL's OpenGL.arrays.vbo on Mesa, pyfixedgl's (the shim's) on pyfixedgl."""
    if gl._module.__name__.startswith("pyfixedgl"):
        from pyfixedgl.compat import vbo
    else:
        from OpenGL.arrays import vbo
    return vbo


@scene(width=64, height=64)
def vbo_class_offsets_slices_set_array(gl):
    """OpenGL.arrays.vbo.VBO as PyOpenGL has it: ``with vbo:``, ``vbo + 8`` colour
    offsets, an element VBO drawn from ``ibo + 6``, a slice assignment copied at the next
    bind (glBufferSubData) and set_array copied whole at the next bind."""
    vbo = _vbo_module(gl)
    clear(gl, depth=False)
    ortho(gl)
    rows = np.array([[-0.9, -0.9, 1, 0, 0], [-0.1, -0.8, 0, 1, 0], [-0.5, -0.1, 0, 0, 1],
                     [0.1, 0.1, 1, 1, 0], [0.9, 0.2, 0, 1, 1], [0.4, 0.9, 1, 0, 1]], np.float32)
    v = vbo.VBO(rows)
    ibo = vbo.VBO(np.array([9, 9, 9, 3, 4, 5], np.uint16), target="GL_ELEMENT_ARRAY_BUFFER")
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    with v:
        gl.glVertexPointer(2, gl.GL_FLOAT, 20, v)
        gl.glColorPointer(3, gl.GL_FLOAT, 20, v + 8)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    moved = rows[3:6].copy()
    moved[:, 0] -= 0.2
    moved[:, 2:] = [[1, 1, 1], [0.5, 0.5, 1], [1, 0.5, 0]]
    v[3:6] = moved
    v.bind()
    ibo.bind()
    gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_SHORT, ibo + 6)
    ibo.unbind()
    shifted = rows.copy()
    shifted[:, 1] += 0.05
    v.set_array(shifted)
    v.bind()
    gl.glDrawArrays(gl.GL_LINE_LOOP, 0, 6)
    v.unbind()
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    v.delete()
    ibo.delete()
