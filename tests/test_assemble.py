"""Primitive assembly (pipeline/assemble.py) against the GL 1.5 specification, section
2.6.1: which triangles (or segments) each glBegin mode makes, their winding, which vertex
is the provoking one (section 2.14.7, table 2.12), and which edges are boundary edges
(polygon mode LINE, section 3.5.4).  Then the same through the API with flat shading.
"""
import numpy as np
import pytest

import pyfixedgl
from pyfixedgl import GL
from pyfixedgl.pipeline import assemble as A

C = GL


def spec_polygons(mode, n):
    """[(polygon vertex list in GL winding order, provoking vertex)] per the spec."""
    if mode == C.GL_TRIANGLES:
        return [([3 * i, 3 * i + 1, 3 * i + 2], 3 * i + 2) for i in range(n // 3)]
    if mode == C.GL_TRIANGLE_STRIP:
        return [(([i, i + 1, i + 2] if i % 2 == 0 else [i + 1, i, i + 2]), i + 2) for i in range(max(n - 2, 0))]
    if mode == C.GL_TRIANGLE_FAN:
        return [([0, i + 1, i + 2], i + 2) for i in range(max(n - 2, 0))]
    if mode == C.GL_QUADS:
        return [([4 * i, 4 * i + 1, 4 * i + 2, 4 * i + 3], 4 * i + 3) for i in range(n // 4)]
    if mode == C.GL_QUAD_STRIP:
        return [([2 * i, 2 * i + 1, 2 * i + 3, 2 * i + 2], 2 * i + 3) for i in range(max((n - 2) // 2, 0))]
    if mode == C.GL_POLYGON:
        return [(list(range(n)), 0)] if n >= 3 else []
    raise ValueError(mode)


def _cyclic_subsequence(tri, poly):
    """Do the triangle's vertices appear in the polygon's cyclic order (same winding)?"""
    pos = [poly.index(v) for v in tri]
    k = pos.index(min(pos))
    pos = pos[k:] + pos[:k]
    return pos[0] < pos[1] < pos[2]


def _edges(poly):
    return {frozenset((poly[i], poly[(i + 1) % len(poly)])) for i in range(len(poly))}


TRI_MODES = ["GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"]


@pytest.mark.parametrize("path", ["smooth", "flat", "pipeline", "indexed"])
@pytest.mark.parametrize("mode", TRI_MODES)
def test_triangles_are_the_spec_primitives(mode, path):
    m = getattr(C, mode)
    for n in range(0, 13):
        if path == "indexed":
            idx = np.arange(n, dtype=np.int32)[::-1].copy()        # indices reversed
            tris, edges = A.index_triangles(m, idx, False, False)
            tris = (n - 1) - tris                                   # back to positions in the list
        else:
            tris, edges = A.triangles(m, n, path == "flat", path == "pipeline")
        polys = spec_polygons(m, n)
        tris = [list(map(int, t)) for t in tris]
        per_poly = len(polys[0][0]) - 2 if polys else 0
        assert len(tris) == len(polys) * per_poly, (mode, n, tris)
        for p, (poly, prov) in enumerate(polys):
            mine = tris[p * per_poly:(p + 1) * per_poly]
            covered = set()
            boundary = set()
            for t, e in zip(mine, edges[p * per_poly:(p + 1) * per_poly]):
                assert set(t) <= set(poly), (mode, n, t, poly)
                assert _cyclic_subsequence(t, poly), f"{mode} n={n}: triangle {t} winds against {poly}"
                # smooth GL_QUADS split (0,1,2),(0,2,3) (Mesa reference 5): no flat colour to carry
                if not (path == "smooth" and mode == "GL_QUADS"):
                    assert t[2] == prov, f"{mode} n={n}: provoking vertex {t[2]}, spec {prov} (triangle {t})"
                covered |= {frozenset(x) for x in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0]))}
                for bit, (a, b) in ((1, (t[0], t[1])), (2, (t[1], t[2])), (4, (t[2], t[0]))):
                    if int(e) & bit:
                        boundary.add(frozenset((a, b)))
            assert _edges(poly) <= covered
            assert boundary == _edges(poly), (f"{mode} n={n}: edge flags mark {sorted(map(sorted, boundary))}, "
                                              f"the polygon's edges are {sorted(map(sorted, _edges(poly)))}")


@pytest.mark.parametrize("mode,n,expected", [
    ("GL_LINES", 5, [[0, 1], [2, 3]]),
    ("GL_LINES", 1, []),
    ("GL_LINE_STRIP", 4, [[0, 1], [1, 2], [2, 3]]),
    ("GL_LINE_STRIP", 1, []),
    ("GL_LINE_LOOP", 4, [[0, 1], [1, 2], [2, 3], [3, 0]]),
    ("GL_LINE_LOOP", 2, [[0, 1], [1, 0]]),
    ("GL_LINE_LOOP", 1, []),
])
def test_line_segments_are_the_spec_segments(mode, n, expected):
    assert A.lines(getattr(C, mode), n).tolist() == expected


# --------------------------------------------------------------------------- through the API
W, H = 48, 16


def _layout(mode):
    """Vertices in pixel coordinates such that every spec primitive is convex, CCW and
    apart from the others; returns (vertices, the spec primitives)."""
    if mode in ("GL_TRIANGLES", "GL_QUADS", "GL_POLYGON"):
        k = {"GL_TRIANGLES": 3, "GL_QUADS": 4, "GL_POLYGON": 6}[mode]
        count = 1 if mode == "GL_POLYGON" else 4
        pts = []
        for i in range(count):
            cx, cy, r = 6 + 11 * i if count > 1 else 24, 8, 5 if count > 1 else 7
            for j in range(k):
                a = 2 * np.pi * j / k + 0.3
                pts.append((cx + r * np.cos(a), cy + r * np.sin(a)))
        return pts
    if mode == "GL_TRIANGLE_STRIP" or mode == "GL_QUAD_STRIP":
        return [(2 + 8 * (i // 2), 2 + 12 * (i % 2)) for i in range(12)]
    if mode == "GL_TRIANGLE_FAN":
        return [(24, 1)] + [(24 + 22 * np.cos(a), 1 + 14 * np.sin(a)) for a in np.linspace(0.15, np.pi - 0.15, 7)]
    raise ValueError(mode)


@pytest.mark.parametrize("mode", TRI_MODES)
def test_flat_shading_takes_the_provoking_vertex_colour(mode):
    pts = _layout(mode)
    pyfixedgl.Context(W, H)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glOrtho(0, W, 0, H, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glShadeModel(GL.GL_FLAT)
    colours = [((17 * i + 40) % 256, (53 * i + 90) % 256, (91 * i + 10) % 256) for i in range(len(pts))]
    GL.glBegin(getattr(GL, mode))
    for (x, y), c in zip(pts, colours):
        GL.glColor3ub(*c)
        GL.glVertex2f(x, y)
    GL.glEnd()
    img = np.frombuffer(GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE), np.uint8).reshape(H, W, 4)
    polys = spec_polygons(getattr(GL, mode), len(pts))
    assert polys
    for poly, prov in polys:
        P = np.array([pts[i] for i in poly])
        # a point well inside each triangle of the polygon's fan: every one has the colour
        for j in range(1, len(poly) - 1):
            cx, cy = (P[0] + P[j] + P[j + 1]) / 3
            got = tuple(int(v) for v in img[int(cy), int(cx), :3])
            assert got == colours[prov], (f"{mode}: pixel ({int(cx)}, {int(cy)}) of primitive {poly} is {got}, "
                                          f"the provoking vertex {prov} has {colours[prov]}")
