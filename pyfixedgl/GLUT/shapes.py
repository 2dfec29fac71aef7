"""GLUT's geometric shapes, vertex for vertex as freeglut 3.4 draws them.

freeglut 3.x builds each shape as float32 vertex and normal arrays and draws
them in fixed-function mode through client arrays:

    glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_NORMAL_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, verts); glNormalPointer(GL_FLOAT, 0, norms)
    [solid teaset only: glEnableClientState(GL_TEXTURE_COORD_ARRAY);
                        glTexCoordPointer(2, GL_FLOAT, 0, texcoords)]
    glDrawArrays / glDrawElements(..., GL_UNSIGNED_SHORT, indices) ...
    glDisableClientState(GL_VERTEX_ARRAY); glDisableClientState(GL_NORMAL_ARRAY)
    [glDisableClientState(GL_TEXTURE_COORD_ARRAY)]

This module reproduces those calls with the same arrays: the same float32
arithmetic in the same order (sin/cos tables from a float32 angle through the
C library's double sin/cos, as freeglut does), the same index order and the same
primitive modes, so the pixels are the ones freeglut gives on the same GL.

Every drawing function takes freeglut's arguments plus an optional ``gl``
namespace (default: ``pyfixedgl.GL``, imported when first drawing); pass
``OpenGL.GL`` to draw through PyOpenGL.  Arrays are cached per argument tuple.
"""
import math
from functools import lru_cache

import numpy as np

from . import teapot_data

__all__ = [
    'glutSolidSphere', 'glutWireSphere', 'glutSolidCone', 'glutWireCone',
    'glutSolidCylinder', 'glutWireCylinder', 'glutSolidTorus', 'glutWireTorus',
    'glutSolidCube', 'glutWireCube', 'glutSolidTetrahedron', 'glutWireTetrahedron',
    'glutSolidOctahedron', 'glutWireOctahedron', 'glutSolidDodecahedron',
    'glutWireDodecahedron', 'glutSolidIcosahedron', 'glutWireIcosahedron',
    'glutSolidRhombicDodecahedron', 'glutWireRhombicDodecahedron',
    'glutSolidSierpinskiSponge', 'glutWireSierpinskiSponge',
    'glutSolidTeapot', 'glutWireTeapot', 'glutSolidTeacup', 'glutWireTeacup',
    'glutSolidTeaspoon', 'glutWireTeaspoon',
]

f32 = np.float32

# GL enums (fixed by the GL spec; kept here so no GL namespace is needed to import)
GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_STRIP = 1, 2, 3, 4, 5
GL_UNSIGNED_SHORT, GL_FLOAT = 0x1403, 0x1406
GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY = 0x8074, 0x8075, 0x8078


def _namespace(gl):
    if gl is None:
        from pyfixedgl import GL as gl
    return gl


def _ushort(values):
    """Indices as freeglut stores them: GLushort, wrapping modulo 2**16."""
    return (np.asarray(values, dtype=np.int64) & 0xFFFF).astype(np.uint16)


def _readonly(*arrays):
    for a in arrays:
        if a is not None:
            a.setflags(write=False)
    return arrays


# -- the two drawing paths (freeglut's GL 1.1 fixed-function path) ----------

def _bind_arrays(gl, verts, norms, texcs=None):
    gl.glEnableClientState(GL_VERTEX_ARRAY)
    gl.glEnableClientState(GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, GL_FLOAT, 0, verts)
    gl.glNormalPointer(GL_FLOAT, 0, norms)
    if texcs is not None:
        gl.glEnableClientState(GL_TEXTURE_COORD_ARRAY)
        gl.glTexCoordPointer(2, GL_FLOAT, 0, texcs)


def _unbind_arrays(gl, texcs=None):
    gl.glDisableClientState(GL_VERTEX_ARRAY)
    gl.glDisableClientState(GL_NORMAL_ARRAY)
    if texcs is not None:
        gl.glDisableClientState(GL_TEXTURE_COORD_ARRAY)


def _draw_parts(gl, mode, idx, n_parts, per_part):
    for i in range(n_parts):
        gl.glDrawElements(mode, per_part, GL_UNSIGNED_SHORT, idx[i * per_part:(i + 1) * per_part])


def _draw_solid(gl, verts, norms, texcs, idx, n_parts, per_part):
    """Triangles without indices, one indexed triangle list, or n_parts strips."""
    _bind_arrays(gl, verts, norms, texcs)
    if idx is None:
        gl.glDrawArrays(GL_TRIANGLES, 0, len(verts))
    elif n_parts > 1:
        _draw_parts(gl, GL_TRIANGLE_STRIP, idx, n_parts, per_part)
    else:
        gl.glDrawElements(GL_TRIANGLES, per_part, GL_UNSIGNED_SHORT, idx)
    _unbind_arrays(gl, texcs)


def _draw_wire(gl, verts, norms, idx, n_parts, per_part, mode, idx2=None, n_parts2=0, per_part2=0):
    """n_parts primitives of `mode` (consecutive vertices, or from idx), then
    n_parts2 line loops from idx2."""
    _bind_arrays(gl, verts, norms)
    if idx is None:
        for i in range(n_parts):
            gl.glDrawArrays(mode, i * per_part, per_part)
    else:
        _draw_parts(gl, mode, idx, n_parts, per_part)
    if idx2 is not None:
        _draw_parts(gl, GL_LINE_LOOP, idx2, n_parts2, per_part2)
    _unbind_arrays(gl)


# -- polyhedra: data tables of fg_geometry.c ---------------------------------
# Each entry: vertex coordinates, one normal per face, vertex indices per face.
# Literals are written as in freeglut (C float literals); float32(float(lit))
# equals the C compiler's float for each of them (checked by the tests).

_CUBE = (
    ((.5, .5, .5), (-.5, .5, .5), (-.5, -.5, .5), (.5, -.5, .5),
     (.5, -.5, -.5), (.5, .5, -.5), (-.5, .5, -.5), (-.5, -.5, -.5)),
    ((0, 0, 1), (1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0), (0, 0, -1)),
    ((0, 1, 2, 3), (0, 3, 4, 5), (0, 5, 6, 1), (1, 6, 7, 2), (7, 4, 3, 2), (4, 7, 6, 5)),
)

_P, _Q = 1.61803398875, 0.61803398875
_DODECAHEDRON = (
    ((0, _P, _Q), (-1, 1, 1), (-_Q, 0, _P), (_Q, 0, _P), (1, 1, 1),
     (0, _P, -_Q), (1, 1, -1), (_Q, 0, -_P), (-_Q, 0, -_P), (-1, 1, -1),
     (0, -_P, _Q), (1, -1, 1), (-1, -1, 1), (0, -_P, -_Q), (-1, -1, -1),
     (1, -1, -1), (_P, -_Q, 0), (_P, _Q, 0), (-_P, _Q, 0), (-_P, -_Q, 0)),
    ((0, 0.525731112119, 0.850650808354), (0, 0.525731112119, -0.850650808354),
        (0, -0.525731112119, 0.850650808354), (0, -0.525731112119, -0.850650808354),
        (0.850650808354, 0, 0.525731112119), (-0.850650808354, 0, 0.525731112119),
        (0.850650808354, 0, -0.525731112119), (-0.850650808354, 0, -0.525731112119),
        (0.525731112119, 0.850650808354, 0), (0.525731112119, -0.850650808354, 0),
        (-0.525731112119, 0.850650808354, 0), (-0.525731112119, -0.850650808354, 0)),
    ((0, 1, 2, 3, 4), (5, 6, 7, 8, 9), (10, 11, 3, 2, 12), (13, 14, 8, 7, 15),
     (3, 11, 16, 17, 4), (2, 1, 18, 19, 12), (7, 6, 17, 16, 15), (8, 14, 19, 18, 9),
     (17, 6, 5, 0, 4), (16, 11, 10, 13, 15), (18, 1, 0, 5, 9), (19, 14, 13, 10, 12)),
)

_ICOSAHEDRON = (
    ((1.0, 0.0, 0.0),
     (0.447213595500, 0.894427191000, 0.0),
     (0.447213595500, 0.276393202252, 0.850650808354),
     (0.447213595500, -0.723606797748, 0.525731112119),
     (0.447213595500, -0.723606797748, -0.525731112119),
     (0.447213595500, 0.276393202252, -0.850650808354),
     (-0.447213595500, -0.894427191000, 0.0),
     (-0.447213595500, -0.276393202252, 0.850650808354),
     (-0.447213595500, 0.723606797748, 0.525731112119),
     (-0.447213595500, 0.723606797748, -0.525731112119),
     (-0.447213595500, -0.276393202252, -0.850650808354),
     (-1.0, 0.0, 0.0)),
    ((0.760845213037948, 0.470228201835026, 0.341640786498800),
     (0.760845213036861, -0.179611190632978, 0.552786404500000),
     (0.760845213033849, -0.581234022404097, 0.0),
     (0.760845213036861, -0.179611190632978, -0.552786404500000),
     (0.760845213037948, 0.470228201835026, -0.341640786498800),
     (0.179611190628666, 0.760845213037948, 0.552786404498399),
     (0.179611190634277, -0.290617011204044, 0.894427191000000),
     (0.179611190633958, -0.940456403667806, 0.0),
     (0.179611190634278, -0.290617011204044, -0.894427191000000),
     (0.179611190628666, 0.760845213037948, -0.552786404498399),
     (-0.179611190633958, 0.940456403667806, 0.0),
     (-0.179611190634277, 0.290617011204044, 0.894427191000000),
     (-0.179611190628666, -0.760845213037948, 0.552786404498399),
     (-0.179611190628666, -0.760845213037948, -0.552786404498399),
     (-0.179611190634277, 0.290617011204044, -0.894427191000000),
     (-0.760845213036861, 0.179611190632978, -0.552786404500000),
     (-0.760845213033849, 0.581234022404097, 0.0),
     (-0.760845213036861, 0.179611190632978, 0.552786404500000),
     (-0.760845213037948, -0.470228201835026, 0.341640786498800),
     (-0.760845213037948, -0.470228201835026, -0.341640786498800)),
    ((0, 1, 2), (0, 2, 3), (0, 3, 4), (0, 4, 5), (0, 5, 1), (1, 8, 2), (2, 7, 3),
     (3, 6, 4), (4, 10, 5), (5, 9, 1), (1, 9, 8), (2, 8, 7), (3, 7, 6), (4, 6, 10),
     (5, 10, 9), (11, 9, 10), (11, 8, 9), (11, 7, 8), (11, 6, 7), (11, 10, 6)),
)

_S3 = 0.577350269189
_OCTAHEDRON = (
    ((1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -1, 0), (0, 0, -1)),
    tuple((sx * _S3, sy * _S3, sz * _S3)
          for sx in (1, -1) for sy in (1, -1) for sz in (1, -1)),
    ((0, 1, 2), (0, 5, 1), (0, 2, 4), (0, 4, 5), (3, 2, 1), (3, 1, 5), (3, 4, 2), (3, 5, 4)),
)

_R2, _R4 = 0.707106781187, 0.353553390594
_RHOMBIC_DODECAHEDRON = (
    ((0, 0, 1), (_R2, 0, .5), (0, _R2, .5), (-_R2, 0, .5), (0, -_R2, .5),
     (_R2, _R2, 0), (-_R2, _R2, 0), (-_R2, -_R2, 0), (_R2, -_R2, 0),
     (_R2, 0, -.5), (0, _R2, -.5), (-_R2, 0, -.5), (0, -_R2, -.5), (0, 0, -1)),
    ((_R4, _R4, .5), (-_R4, _R4, .5), (-_R4, -_R4, .5), (_R4, -_R4, .5),
     (0, 1, 0), (-1, 0, 0), (0, -1, 0), (1, 0, 0),
     (_R4, _R4, -.5), (-_R4, _R4, -.5), (-_R4, -_R4, -.5), (_R4, -_R4, -.5)),
    ((0, 1, 5, 2), (0, 2, 6, 3), (0, 3, 7, 4), (0, 4, 8, 1), (5, 10, 6, 2), (6, 11, 7, 3),
     (7, 12, 8, 4), (8, 9, 5, 1), (5, 9, 13, 10), (6, 10, 13, 11), (7, 11, 13, 12),
     (8, 12, 13, 9)),
)

_T1, _T2, _T3, _T4 = 0.333333333333, 0.942809041582, 0.471404520791, 0.816496580928
_TETRAHEDRON = (
    ((1, 0, 0), (-_T1, _T2, 0), (-_T1, -_T3, _T4), (-_T1, -_T3, -_T4)),
    ((-1, 0, 0), (_T1, -_T2, 0), (_T1, _T3, -_T4), (_T1, _T3, _T4)),
    ((1, 3, 2), (0, 2, 3), (0, 3, 1), (0, 1, 2)),
)

# Quads and pentagons are split into triangles by these corner patterns.
_FAN_SPLIT = {3: None, 4: (0, 1, 2, 0, 2, 3), 5: (0, 1, 2, 0, 2, 4, 4, 2, 3)}


@lru_cache(maxsize=None)
def _polyhedron(table):
    """Per-face vertex copies (each with its face's normal) and, for faces of
    more than 3 corners, the triangle index list."""
    v = np.array(table[0], dtype=f32)
    n = np.array(table[1], dtype=f32)
    faces = np.array(table[2], dtype=np.int64)
    n_faces, n_edges = faces.shape
    verts = v[faces.reshape(-1)]
    norms = np.repeat(n, n_edges, axis=0)
    split = _FAN_SPLIT[n_edges]
    idx = None
    if split is not None:
        idx = _ushort((np.arange(n_faces)[:, None] * n_edges + np.array(split)).reshape(-1))
    return _readonly(verts, norms, idx)


def _draw_polyhedron(table, wire, gl, verts=None):
    pverts, norms, idx = _polyhedron(table)
    verts = pverts if verts is None else verts
    n_edges = len(table[2][0])
    if wire:
        _draw_wire(gl, verts, norms, None, len(table[2]), n_edges, GL_LINE_LOOP)
    else:
        _draw_solid(gl, verts, norms, None, idx, 1, len(verts) if idx is None else len(idx))


@lru_cache(maxsize=16)
def _cube_verts(size):
    verts = _polyhedron(_CUBE)[0]
    if size == f32(1):
        return verts
    return _readonly(f32(size) * verts)[0]


def glutSolidCube(size, gl=None):
    _draw_polyhedron(_CUBE, False, _namespace(gl), _cube_verts(f32(size)))


def glutWireCube(size, gl=None):
    _draw_polyhedron(_CUBE, True, _namespace(gl), _cube_verts(f32(size)))


def _polyhedron_pair(table):
    def solid(gl=None):
        _draw_polyhedron(table, False, _namespace(gl))

    def wire(gl=None):
        _draw_polyhedron(table, True, _namespace(gl))
    return solid, wire


glutSolidTetrahedron, glutWireTetrahedron = _polyhedron_pair(_TETRAHEDRON)
glutSolidOctahedron, glutWireOctahedron = _polyhedron_pair(_OCTAHEDRON)
glutSolidDodecahedron, glutWireDodecahedron = _polyhedron_pair(_DODECAHEDRON)
glutSolidIcosahedron, glutWireIcosahedron = _polyhedron_pair(_ICOSAHEDRON)
glutSolidRhombicDodecahedron, glutWireRhombicDodecahedron = _polyhedron_pair(_RHOMBIC_DODECAHEDRON)
for _f, _name in ((glutSolidTetrahedron, 'glutSolidTetrahedron'),
                  (glutWireTetrahedron, 'glutWireTetrahedron'),
                  (glutSolidOctahedron, 'glutSolidOctahedron'),
                  (glutWireOctahedron, 'glutWireOctahedron'),
                  (glutSolidDodecahedron, 'glutSolidDodecahedron'),
                  (glutWireDodecahedron, 'glutWireDodecahedron'),
                  (glutSolidIcosahedron, 'glutSolidIcosahedron'),
                  (glutWireIcosahedron, 'glutWireIcosahedron'),
                  (glutSolidRhombicDodecahedron, 'glutSolidRhombicDodecahedron'),
                  (glutWireRhombicDodecahedron, 'glutWireRhombicDodecahedron')):
    _f.__name__ = _f.__qualname__ = _name
del _f, _name


# -- Sierpinski sponge: 4**levels tetrahedra --------------------------------

@lru_cache(maxsize=8)
def _sponge(levels, offset, scale):
    """Tetrahedron corners of the sponge in freeglut's recursion order.

    The offsets of the sub-tetrahedra are accumulated in double, the scale is
    halved in float32 and the final corners are offset + scale * corner in
    float32, as in freeglut."""
    tv = np.array(_TETRAHEDRON[0], dtype=f32)
    offsets = np.array([offset], dtype=np.float64)         # (k, 3)
    for _ in range(levels):
        scale = f32(scale / 2.0)
        step = (scale * tv).astype(np.float64)                # float32 products
        offsets = (offsets[:, None, :] + step[None, :, :]).reshape(-1, 3)
    base_v, base_n, _ = _polyhedron(_TETRAHEDRON)
    verts = offsets.astype(f32)[:, None, :] + scale * base_v[None, :, :]
    norms = np.broadcast_to(base_n, (len(offsets),) + base_n.shape)
    return _readonly(np.ascontiguousarray(verts.reshape(-1, 3), dtype=f32),
                     np.ascontiguousarray(norms.reshape(-1, 3)))


def _draw_sponge(levels, offset, scale, wire, gl):
    levels = int(levels)
    if levels < 0:
        return
    offset = tuple(float(c) for c in offset)
    verts, norms = _sponge(levels, offset, f32(scale))
    if wire:
        _draw_wire(gl, verts, norms, None, len(verts) // 3, 3, GL_LINE_LOOP)
    else:
        _draw_solid(gl, verts, norms, None, None, 1, 0)


def glutSolidSierpinskiSponge(num_levels, offset, scale, gl=None):
    _draw_sponge(num_levels, offset, scale, False, _namespace(gl))


def glutWireSierpinskiSponge(num_levels, offset, scale, gl=None):
    _draw_sponge(num_levels, offset, scale, True, _namespace(gl))


# -- round shapes ------------------------------------------------------------

@lru_cache(maxsize=64)
def _circle_table(n, half_circle):
    """sin and cos at abs(n)+1 angles (a half or full turn; negative n turns
    clockwise).  The angle step and each angle are float32 (freeglut's
    float `angle*i`); sin/cos are the C library's double functions (Python's
    math module calls the same libm), rounded to float32."""
    size = abs(n)
    step = f32(f32(1 if half_circle else 2) * f32(math.pi)) / f32(n if n != 0 else 1)
    angles = [float(step * f32(i)) for i in range(1, size)]
    sint = np.array([0.0] + [math.sin(a) for a in angles] + [0.0], dtype=f32)
    cost = np.array([1.0] + [math.cos(a) for a in angles] + [-1.0 if half_circle else 1.0],
                    dtype=f32)
    return _readonly(sint, cost)


def _float_steps(start, step, count, sign=1):
    """start, start+step, ... accumulated one float32 addition at a time."""
    out = np.empty(count, dtype=f32)
    value = f32(start)
    for i in range(count):
        out[i] = value
        value = f32(value + step) if sign > 0 else f32(value - step)
    return out


def _rings(cos_t, sin_t, radii, z):
    """Vertices (cos*r, sin*r, z) for each ring radius/height, slice-major rows."""
    x = cos_t[None, :] * radii[:, None]
    y = sin_t[None, :] * radii[:, None]
    return np.stack([x, y, np.broadcast_to(z[:, None], x.shape)], axis=-1).reshape(-1, 3)


def _strip_indices(pairs_first, pairs_second):
    """Interleave two (parts, n) index arrays into strips [a0 b0 a1 b1 ...]."""
    return _ushort(np.stack([pairs_first, pairs_second], axis=-1).reshape(-1))


@lru_cache(maxsize=32)
def _sphere(radius, slices, stacks):
    sint1, cost1 = _circle_table(-slices, False)
    sint2, cost2 = _circle_table(stacks, True)
    x = cost1[None, :slices] * sint2[1:stacks, None]
    y = sint1[None, :slices] * sint2[1:stacks, None]
    z = np.broadcast_to(cost2[1:stacks, None], x.shape)
    ring_n = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    verts = np.concatenate([[[0, 0, radius]], ring_n * radius, [[0, 0, -radius]]]).astype(f32)
    norms = np.concatenate([[[0, 0, 1]], ring_n, [[0, 0, -1]]]).astype(f32)
    n_vert = slices * (stacks - 1) + 2
    last = n_vert - 1
    j = np.arange(slices + 1) % slices                       # closing repeats slice 0
    # solid: one strip per stack, the poles as degenerate strip halves
    rows = [np.stack([j + 1, np.zeros_like(j)])]
    for i in range(stacks - 2):
        off = 1 + i * slices
        rows.append(np.stack([off + j + slices, off + j]))
    off = 1 + (stacks - 2) * slices
    rows.append(np.stack([np.full_like(j, last), off + j]))
    strips = _strip_indices(np.array([r[0] for r in rows]), np.array([r[1] for r in rows]))
    # wire: a line strip per slice (pole to pole), a loop per inner stack
    s = np.arange(slices)
    slice_idx = np.concatenate([np.zeros((slices, 1), np.int64),
                                1 + s[:, None] + np.arange(stacks - 1)[None, :] * slices,
                                np.full((slices, 1), last)], axis=1)
    stack_idx = 1 + np.arange(stacks - 1)[:, None] * slices + s[None, :]
    return _readonly(verts, norms, strips, _ushort(slice_idx.reshape(-1)),
                     _ushort(stack_idx.reshape(-1)))


def _draw_sphere(radius, slices, stacks, wire, gl):
    radius, slices, stacks = f32(radius), int(slices), int(stacks)
    if slices <= 0 or stacks < 2:
        return                                   # freeglut draws nothing
    verts, norms, strips, slice_idx, stack_idx = _sphere(radius, slices, stacks)
    if wire:
        _draw_wire(gl, verts, norms, slice_idx, slices, stacks + 1, GL_LINE_STRIP,
                   stack_idx, stacks - 1, slices)
    else:
        _draw_solid(gl, verts, norms, None, strips, stacks, (slices + 1) * 2)


def glutSolidSphere(radius, slices, stacks, gl=None):
    _draw_sphere(radius, slices, stacks, False, _namespace(gl))


def glutWireSphere(radius, slices, stacks, gl=None):
    _draw_sphere(radius, slices, stacks, True, _namespace(gl))


def _side_indices(slices, first_ring, n_rings):
    """Strips joining ring k and ring k+1 for k in first_ring..first_ring+n_rings-1
    (rings of `slices` vertices starting at index 1), closing on slice 0."""
    j = np.arange(slices + 1) % slices
    off = 1 + (np.arange(n_rings)[:, None] + first_ring) * slices
    return off + j[None, :], off + j[None, :] + slices


def _lines_and_loops(slices, first, last_ring, n_loops):
    """Wire: one line per slice from ring 1 to ring `last_ring`, and a loop
    around each of the n_loops rings from ring 1 on."""
    s = 1 + np.arange(slices)
    lines = np.stack([s + slices, s + last_ring * slices], axis=1).reshape(-1)
    loops = (1 + (np.arange(n_loops)[:, None] + first) * slices + np.arange(slices)[None, :])
    return _ushort(lines), _ushort(loops.reshape(-1))


@lru_cache(maxsize=32)
def _cone(base, height, slices, stacks):
    z_step = f32(height / f32(stacks if stacks > 0 else 1))
    r_step = f32(base / f32(stacks if stacks > 0 else 1))
    hyp = math.sqrt(float(f32(height * height) + f32(base * base)))
    cosn = f32(float(height) / hyp)
    sinn = f32(float(base) / hyp)
    sint, cost = _circle_table(-slices, False)
    sint, cost = sint[:slices], cost[:slices]
    z = _float_steps(0, z_step, stacks + 1)
    r = _float_steps(base, r_step, stacks + 1, sign=-1)
    side = _rings(cost, sint, r, z)
    side_n = np.tile(np.stack([cost * cosn, sint * cosn, np.full(slices, sinn, f32)], axis=1),
                     (stacks + 1, 1))
    bottom_ring = _rings(cost, sint, r[:1], z[:1])
    down = np.tile(np.array([0, 0, -1], f32), (slices + 1, 1))
    verts = np.concatenate([[[0, 0, 0]], bottom_ring, side]).astype(f32)
    norms = np.concatenate([down, side_n]).astype(f32)
    j = np.arange(slices + 1) % slices
    first = [np.zeros((1, slices + 1), np.int64)], [(j + 1)[None, :]]
    a, b = _side_indices(slices, 1, stacks)
    strips = _strip_indices(np.concatenate(first[0] + [a]), np.concatenate(first[1] + [b]))
    lines, loops = _lines_and_loops(slices, 1, stacks + 1, stacks)
    return _readonly(verts, norms, strips, lines, loops)


def _draw_cone(base, height, slices, stacks, wire, gl):
    base, height, slices, stacks = f32(base), f32(height), int(slices), int(stacks)
    if slices <= 0 or stacks < 1:
        return
    verts, norms, strips, lines, loops = _cone(base, height, slices, stacks)
    if wire:
        _draw_wire(gl, verts, norms, lines, 1, slices * 2, GL_LINES, loops, stacks, slices)
    else:
        _draw_solid(gl, verts, norms, None, strips, stacks + 1, (slices + 1) * 2)


def glutSolidCone(base, height, slices, stacks, gl=None):
    _draw_cone(base, height, slices, stacks, False, _namespace(gl))


def glutWireCone(base, height, slices, stacks, gl=None):
    _draw_cone(base, height, slices, stacks, True, _namespace(gl))


@lru_cache(maxsize=32)
def _cylinder(radius, height, slices, stacks):
    z_step = f32(height / f32(stacks if stacks > 0 else 1))
    sint, cost = _circle_table(-slices, False)
    sint, cost = sint[:slices], cost[:slices]
    z = _float_steps(0, z_step, stacks + 2)      # one step past the top, as freeglut
    radii = np.full(stacks + 1, radius, f32)
    side = _rings(cost, sint, radii, z[:stacks + 1])
    z_top = f32(z[stacks + 1] - z_step)
    n_vert = slices * (stacks + 3) + 2
    verts = np.concatenate([[[0, 0, 0]], _rings(cost, sint, radii[:1], z[:1]), side,
                            _rings(cost, sint, radii[:1], np.array([z_top], f32)),
                            [[0, 0, height]]]).astype(f32)
    side_n = np.tile(np.stack([cost, sint, np.zeros(slices, f32)], axis=1), (stacks + 1, 1))
    norms = np.concatenate([np.tile(np.array([0, 0, -1], f32), (slices + 1, 1)), side_n,
                            np.tile(np.array([0, 0, 1], f32), (slices + 1, 1))]).astype(f32)
    j = np.arange(slices + 1) % slices
    a, b = _side_indices(slices, 1, stacks)
    top_off = 1 + (stacks + 2) * slices
    strips = _strip_indices(
        np.concatenate([np.zeros((1, slices + 1), np.int64), a, (top_off + j)[None, :]]),
        np.concatenate([(j + 1)[None, :], b, np.full((1, slices + 1), n_vert - 1)]))
    lines, loops = _lines_and_loops(slices, 1, stacks + 1, stacks + 1)
    return _readonly(verts, norms, strips, lines, loops)


def _draw_cylinder(radius, height, slices, stacks, wire, gl):
    radius, height, slices, stacks = f32(radius), f32(height), int(slices), int(stacks)
    if slices <= 0 or stacks < 1:
        return
    verts, norms, strips, lines, loops = _cylinder(radius, height, slices, stacks)
    if wire:
        _draw_wire(gl, verts, norms, lines, 1, slices * 2, GL_LINES, loops, stacks + 1, slices)
    else:
        _draw_solid(gl, verts, norms, None, strips, stacks + 2, (slices + 1) * 2)


def glutSolidCylinder(radius, height, slices, stacks, gl=None):
    _draw_cylinder(radius, height, slices, stacks, False, _namespace(gl))


def glutWireCylinder(radius, height, slices, stacks, gl=None):
    _draw_cylinder(radius, height, slices, stacks, True, _namespace(gl))


@lru_cache(maxsize=32)
def _torus(inner, outer, sides, rings):
    spsi, cpsi = _circle_table(rings, False)
    sphi, cphi = _circle_table(-sides, False)
    spsi, cpsi = spsi[:rings, None], cpsi[:rings, None]
    sphi, cphi = sphi[None, :sides], cphi[None, :sides]
    dist = outer + cphi * inner                              # (1, sides)
    shape = (rings, sides)
    verts = np.stack([cpsi * dist, spsi * dist, np.broadcast_to(sphi * inner, shape)], axis=-1)
    norms = np.stack([cpsi * cphi, spsi * cphi, np.broadcast_to(sphi, shape)], axis=-1)
    grid = np.arange(rings * sides).reshape(rings, sides)    # grid[j, i] = j*sides + i
    ring_idx = _ushort(grid.reshape(-1))
    side_idx = _ushort(grid.T.reshape(-1))
    # strip i joins side i and side i+1 (the last one wraps to side 0), closing on ring 0
    nxt = np.roll(grid, -1, axis=1)
    first = np.concatenate([grid, grid[:1]]).T               # (sides, rings+1)
    second = np.concatenate([nxt, nxt[:1]]).T
    strips = _strip_indices(first, second)
    return _readonly(verts.reshape(-1, 3).astype(f32), norms.reshape(-1, 3).astype(f32),
                     strips, ring_idx, side_idx)


def _draw_torus(inner, outer, sides, rings, wire, gl):
    inner, outer, sides, rings = f32(inner), f32(outer), int(sides), int(rings)
    if sides < 2 or rings < 2:
        return
    verts, norms, strips, ring_idx, side_idx = _torus(inner, outer, sides, rings)
    if wire:
        _draw_wire(gl, verts, norms, ring_idx, rings, sides, GL_LINE_LOOP, side_idx, sides, rings)
    else:
        _draw_solid(gl, verts, norms, None, strips, sides, (rings + 1) * 2)


def glutSolidTorus(innerRadius, outerRadius, nsides, rings, gl=None):
    _draw_torus(innerRadius, outerRadius, nsides, rings, False, _namespace(gl))


def glutWireTorus(innerRadius, outerRadius, nsides, rings, gl=None):
    _draw_torus(innerRadius, outerRadius, nsides, rings, True, _namespace(gl))


# -- teapot, teacup, teaspoon: bicubic Bezier patches ------------------------

SOLID_SUBDIVISIONS, WIRE_SUBDIVISIONS = 8, 10


@lru_cache(maxsize=2)
def _bernstein(n):
    """Cubic Bernstein weights B[s, i] and derivatives D[s, i] at s/(n-1), float32."""
    three, six = f32(3), f32(6)
    b, d = np.empty((n, 4), f32), np.empty((n, 4), f32)
    for s in range(n):
        x = f32(s) / f32(n - 1)
        inv = f32(1) - x
        ii, xx = inv * inv, x * x
        b[s] = (inv * ii, three * x * ii, three * xx * inv, x * xx)
        d[s] = (f32(-3) * ii, three * ii - six * x * inv, six * x * inv - three * xx, three * xx)
    return _readonly(b, d)


def _eval_patch(cp, b, d):
    """Points, u-tangent and v-tangent sums of one patch (cp: 4x4x3 float32),
    accumulated in freeglut's order; returns (n, n, 3) arrays indexed [u, v]."""
    n = len(b)
    pos = np.zeros((n, n, 3), f32)
    tan1 = np.zeros((n, n, 3), f32)
    tan2 = np.zeros((n, n, 3), f32)
    for i in range(4):
        row0 = np.zeros((n, 3), f32)                          # [v] sum_j B(v,j) cp[i,j]
        row1 = np.zeros((n, 3), f32)
        for j in range(4):
            row0 += b[:, j, None] * cp[i, j][None, :]
            row1 += d[:, j, None] * cp[i, j][None, :]
        pos += b[:, i, None, None] * row0[None, :, :]
        tan1 += b[:, i, None, None] * row1[None, :, :]
        tan2 += d[:, i, None, None] * row0[None, :, :]
    return pos, tan1, tan2


def _unit_normals(t1, t2):
    n = np.stack([t1[..., 1] * t2[..., 2] - t1[..., 2] * t2[..., 1],
                  t1[..., 2] * t2[..., 0] - t1[..., 0] * t2[..., 2],
                  t1[..., 0] * t2[..., 1] - t1[..., 1] * t2[..., 0]], axis=-1)
    length = np.sqrt(n[..., 0] * n[..., 0] + n[..., 1] * n[..., 1] + n[..., 2] * n[..., 2])
    with np.errstate(invalid='ignore', divide='ignore'):
        return n / length[..., None]


def _copies(block, flag):
    """The patch itself, then its copies: rotated to the other three quadrants
    around y (flag 4) or mirrored in z with the rows reversed (flag 2)."""
    x, y, z = block[..., 0], block[..., 1], block[..., 2]
    if flag == 4:
        return [block, np.stack([z, y, -x], -1), np.stack([-x, y, -z], -1),
                np.stack([-z, y, x], -1)]
    if flag == 2:
        flipped = np.stack([x, y, -z], -1)[::-1]
        return [block, flipped]
    return [block]


class _Teaset:
    """One of freeglut's six teaset caches (solid/wire x pot/cup/spoon).

    freeglut computes the normals once, at the scale of the first call, and
    afterwards only recomputes the vertices when the scale changes; the state
    here follows that, so a program gets the same normals as under freeglut."""

    def __init__(self, control_points, patches, wire, z_offset, normal_fix, rot_flip):
        self.cpdata = np.array(control_points, dtype=f32)
        self.patches = np.array(patches, dtype=np.int64)
        self.wire, self.z_offset = wire, f32(z_offset)
        self.normal_fix, self.rot_flip = normal_fix, rot_flip
        self.n = WIRE_SUBDIVISIONS if wire else SOLID_SUBDIVISIONS
        self.norms = self.texcs = self.idx = None
        self.verts, self.scale = None, None

    def _generate(self, scale):
        b, d = _bernstein(self.n)
        half = f32(2)
        verts, norms = [], []
        for p, patch in enumerate(self.patches):
            flag = (4 if p < 6 else 2) if self.rot_flip else 1
            c = self.cpdata[patch]
            cp = np.stack([c[:, 0] * scale / half, (c[:, 2] - self.z_offset) * scale / half,
                           -c[:, 1] * scale / half], axis=1).reshape(4, 4, 3)
            pos, t1, t2 = _eval_patch(cp, b, d)
            verts += _copies(pos, flag)
            if self.norms is None:
                nrm = _unit_normals(t1, t2)
                if self.normal_fix and p in (3, 5):      # degenerate first row: lid top, bottom
                    nrm[0] = (0, 1 if p == 3 else -1, 0)
                norms += _copies(nrm, flag)
        self.verts = _readonly(np.concatenate([v.reshape(-1, 3) for v in verts]).astype(f32))[0]
        if self.norms is None:
            self.norms = _readonly(np.concatenate([v.reshape(-1, 3) for v in norms]).astype(f32))[0]
            self._build_indices(len(self.verts) // (self.n * self.n))
        self.scale = scale

    def _build_indices(self, n_patches):
        n = self.n
        base = np.arange(n_patches)[:, None, None] * n * n
        grid = base + np.arange(n * n).reshape(n, n)[None]    # [patch, row, col]
        if self.wire:
            self.idx = _ushort(np.concatenate([grid.transpose(0, 2, 1).reshape(-1),
                                               grid.reshape(-1)]))
        else:
            r1 = grid[:, :-1, :-1]
            r2 = r1 + n
            tri = np.stack([r1, r2, r2 + 1, r1, r2 + 1, r1 + 1], axis=-1)
            self.idx = _ushort(tri.reshape(-1))
            t = np.arange(n, dtype=f32) / f32(n - 1)
            uv = np.stack(np.broadcast_arrays(t[:, None], t[None, :]), axis=-1).reshape(-1, 2)
            self.texcs = _readonly(np.ascontiguousarray(np.tile(uv, (n_patches, 1)), f32))[0]
        _readonly(self.idx)

    def draw(self, scale, gl):
        scale = f32(scale)
        if self.verts is None or scale != self.scale:
            self._generate(scale)
        n_patches = len(self.verts) // (self.n * self.n)
        if self.wire:
            _draw_wire(gl, self.verts, self.norms, self.idx, n_patches * self.n * 2, self.n,
                       GL_LINE_STRIP)
        else:
            _draw_solid(gl, self.verts, self.norms, self.texcs, self.idx, 1, len(self.idx))


def _teaset_pair(name, z_offset, normal_fix, rot_flip, size_divisor):
    cps = getattr(teapot_data, 'CONTROL_POINTS_' + name.upper())
    patches = getattr(teapot_data, 'PATCHES_' + name.upper())
    solid_set = _Teaset(cps, patches, False, z_offset, normal_fix, rot_flip)
    wire_set = _Teaset(cps, patches, True, z_offset, normal_fix, rot_flip)

    def scale_of(size):
        return f32(size) if size_divisor is None else f32(size) / f32(size_divisor)

    def solid(size, gl=None):
        solid_set.draw(scale_of(size), _namespace(gl))

    def wire(size, gl=None):
        wire_set.draw(scale_of(size), _namespace(gl))
    solid.__name__ = solid.__qualname__ = 'glutSolid' + name.capitalize()
    wire.__name__ = wire.__qualname__ = 'glutWire' + name.capitalize()
    return solid, wire


glutSolidTeapot, glutWireTeapot = _teaset_pair('teapot', 1.575, True, True, None)
glutSolidTeacup, glutWireTeacup = _teaset_pair('teacup', 1.5121, False, True, 2.5)
glutSolidTeaspoon, glutWireTeaspoon = _teaset_pair('teaspoon', -0.0315, False, False, 2.5)
