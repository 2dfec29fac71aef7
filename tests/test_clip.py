"""Clipping (pipeline/clip.py) against an exact float64 polygon clip (GL 1.5 spec 2.12:
the view volume -w <= x, y, z <= w, plus user planes), and robustness against Mesa.

The kernel is called directly, one triangle at a time, so every output triangle belongs
to a known input: its clipped polygon must have the exact polygon's area (in NDC), lie
inside the volume, carry attributes that are the clip-space linear interpolation, and the
window position of each new vertex must be the viewport transform of its clip position.
"""
import numpy as np
import pytest
from hypothesis import strategies as st

import pyfixedgl  # noqa: F401  (the pipeline imports the package)
from pyfixedgl.pipeline import clip as C

from test_gl_errors import assert_same_drawing, run_drawings
from test_matrix import assert_no_failures, failures_of

FRUSTUM = np.array([[-1, 0, 0, 1], [1, 0, 0, 1], [0, -1, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [0, 0, -1, 1]],
                   np.float64)
VP_SCALE = np.array([20.0, -15.0, 0.5], np.float32)
VP_TRANS = np.array([20.0, 15.0, 0.5], np.float32)


def spec_mask(v, planes=()):
    """Clip bits in Mesa's order (reference 4.1); a vertex is inside a plane when p.v >= 0."""
    m = 0
    for i, p in enumerate(list(FRUSTUM) + list(planes)):
        if np.dot(p, v) < 0:
            m |= 1 << i
    return m


def exact_clip(poly, planes):
    """Sutherland-Hodgman in homogeneous float64 coordinates."""
    for p in planes:
        out = []
        n = len(poly)
        for i in range(n):
            a, b = poly[i - 1], poly[i]
            da, db = np.dot(p, a), np.dot(p, b)
            if da >= 0:
                out.append(a)
            if (da >= 0) != (db >= 0):
                t = da / (da - db)
                out.append(a + t * (b - a))
        poly = out
        if len(poly) < 3:
            return []
    return poly


def ndc_area(pts):
    if len(pts) < 3:
        return 0.0
    with np.errstate(all="ignore"):
        xy = np.array([[p[0] / p[3], p[1] / p[3]] for p in pts])
    x, y = xy[:, 0], xy[:, 1]
    return 0.5 * (np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def run_clip(verts, planes=np.zeros((0, 4)), flat=False, A=None):
    """Clip one triangle (3 clip-space vertices) with pyfixedgl's kernel."""
    v = np.asarray(verts, np.float32)
    up = np.asarray(planes, np.float32).reshape(-1, 4)
    masks = np.array([spec_mask(x.astype(np.float64), up.astype(np.float64)) for x in v], np.int32)
    attr = (v.astype(np.float64) @ A.T).astype(np.float32) if A is not None else np.zeros((3, 8), np.float32)
    with np.errstate(all="ignore"):
        win = np.concatenate([v[:, :3] / v[:, 3:4] * VP_SCALE + VP_TRANS, 1 / v[:, 3:4]], axis=1).astype(np.float32)
    tris = np.array([[0, 1, 2]], np.int32)
    edges = np.array([7], np.int8)
    planes_arg = up if len(up) else np.zeros((1, 4), np.float32)
    return C.clip_triangles(tris, edges, masks, v, attr, win, planes_arg, VP_SCALE, VP_TRANS, flat)


def _tri(rng, spread=2.0):
    w = rng.uniform(0.3, 2.0, 3)
    xyz = rng.uniform(-spread, spread, (3, 3)) * w[:, None]
    return np.concatenate([xyz, w[:, None]], axis=1).astype(np.float32)


verts = st.integers(0, 2 ** 31)


def _check_triangle(seed, with_user_plane=False):
    rng = np.random.default_rng(seed)
    v = _tri(rng)
    up = np.zeros((0, 4))
    if with_user_plane:
        up = np.array([list(rng.normal(size=3)) + [rng.uniform(-0.5, 0.5)]], np.float32)
    A = rng.normal(size=(8, 4))
    tris, edges, clip, attr, win, _ = run_clip(v, up, A=A)
    planes = list(FRUSTUM) + [p.astype(np.float64) for p in up]
    exact = exact_clip([x.astype(np.float64) for x in v], planes)
    area_ours = sum(ndc_area([clip[i].astype(np.float64) for i in t]) for t in tris)
    area_exact = ndc_area(exact)
    assert abs(area_ours - area_exact) <= 2e-5 + 1e-4 * abs(area_exact), (area_ours, area_exact, v)
    used = np.unique(tris.reshape(-1))
    if not len(used):
        assert area_exact < 1e-5, (area_exact, v)
        return False
    c = clip[used].astype(np.float64)
    for p in planes:        # inside every plane (relative tolerance)
        assert np.all(c @ p >= -1e-5 * np.abs(c).max()), (p, c @ p)
    np.testing.assert_allclose(attr[used], c @ A.T, atol=1e-4 * max(1, np.abs(c @ A.T).max()))
    new = used[used >= 3]
    if len(new):
        w = win[new].astype(np.float64)
        exp = c[used >= 3][:, :3] / c[used >= 3][:, 3:4] * VP_SCALE + VP_TRANS
        np.testing.assert_allclose(w[:, :3], exp, atol=1e-3)
    return len(exact) > 0


def test_triangles_match_exact_polygon_clip():
    assert_no_failures(failures_of(lambda s: _check_triangle(s), verts, max_examples=300))


def test_triangles_with_a_user_plane_match_exact_polygon_clip():
    assert_no_failures(failures_of(lambda s: _check_triangle(s, True), verts, max_examples=150))


def test_unclipped_and_rejected_triangles():
    inside = np.array([[0.1, 0.1, 0.1, 1], [0.5, 0.1, 0, 1], [0.2, 0.6, -0.3, 1]], np.float32)
    tris, edges, clip, attr, win, _ = run_clip(inside)
    assert tris.tolist() == [[0, 1, 2]] and edges.tolist() == [7] and len(clip) == 3
    outside = inside + np.float32([3, 0, 0, 0])       # all right of x = w
    tris, *_ = run_clip(outside)
    assert len(tris) == 0


def test_flat_clipped_polygon_keeps_the_provoking_colour():
    rng = np.random.default_rng(3)
    for _ in range(50):
        v = _tri(rng)
        A = rng.normal(size=(8, 4))
        tris, edges, clip, attr, win, _ = run_clip(v, flat=True, A=A)
        prov = (v.astype(np.float64) @ A.T)[2]
        for t in tris:      # colours (0-6) are flat; attribute 7 (the fog coordinate) is not
            np.testing.assert_allclose(attr[t[2], :7], prov[:7], rtol=1e-5, atol=1e-5)


def test_edge_flags_mark_only_original_edges():
    """A triangle cut by x = w becomes a quad emitted as a fan of two triangles: the fan's
    interior diagonal is not a polygon edge, so neither triangle flags it."""
    v = np.array([[-0.5, -0.5, 0, 1], [2.0, -0.5, 0, 1], [-0.5, 0.5, 0, 1]], np.float32)
    tris, edges, clip, attr, win, _ = run_clip(v)
    assert len(tris) == 2                              # a quad as a fan of 2
    # the diagonal of the fan (v[2], v[0]) of the first triangle / (v[0], v[1]) of the second
    assert not (edges[0] & 2) and not (edges[1] & 4)


# --------------------------------------------------------------------------- lines
def test_lines_match_exact_parametric_clip():
    def check(seed):
        rng = np.random.default_rng(seed)
        v = _tri(rng)[:2]
        masks = np.array([spec_mask(x.astype(np.float64)) for x in v], np.int32)
        A = rng.normal(size=(8, 4))
        attr = (v.astype(np.float64) @ A.T).astype(np.float32)
        win = np.concatenate([v[:, :3] / v[:, 3:4] * VP_SCALE + VP_TRANS, 1 / v[:, 3:4]], axis=1).astype(np.float32)
        segs, clip, attr_o, win_o, _src = C.clip_lines(np.array([[0, 1]], np.int32), masks, v, attr, win,
                                                       np.zeros((1, 4), np.float32), VP_SCALE, VP_TRANS, False)
        a, b = v.astype(np.float64)
        t0, t1 = 0.0, 1.0
        for p in FRUSTUM:
            da, db = p @ a, p @ b
            if da < 0 and db < 0:
                t0, t1 = 1, 0
                break
            if da < 0:
                t0 = max(t0, da / (da - db))
            if db < 0:
                t1 = min(t1, da / (da - db))
        if t1 - t0 <= 1e-6:
            assert len(segs) == 0 or np.allclose(clip[segs[0, 0]], clip[segs[0, 1]], atol=1e-4)
            return
        if t1 - t0 < 1e-4:
            return      # too short to tell
        assert len(segs) == 1
        ends = clip[segs[0]].astype(np.float64)
        np.testing.assert_allclose(ends, [a + t0 * (b - a), a + t1 * (b - a)], atol=1e-4 * np.abs(v).max())
        np.testing.assert_allclose(attr_o[segs[0]], ends @ A.T, atol=1e-3 * max(1, np.abs(ends @ A.T).max()))
    assert_no_failures(failures_of(check, verts, max_examples=200))


# --------------------------------------------------------------------------- robustness
ODD = [np.nan, np.inf, -np.inf, 1e30, -1e30, 0.0, 1e-30, 3.4e38]


def test_nonfinite_and_huge_coordinates_never_crash_or_escape():
    rng = np.random.default_rng(11)
    for _ in range(400):
        v = _tri(rng)
        k = rng.integers(0, 3)
        c = rng.integers(0, 4)
        v[k, c] = ODD[rng.integers(0, len(ODD))]
        with np.errstate(all="ignore"):
            tris, edges, clip, attr, win, _ = run_clip(v, A=np.ones((8, 4)))
        new = np.unique(tris.reshape(-1))
        new = new[new >= 3]
        if len(new):
            assert np.all(np.isfinite(win[new, :2])), (v, win[new])
            assert np.all(win[new, 0] >= -1) and np.all(win[new, 0] <= 41), (v, win[new])
            assert np.all(win[new, 1] >= -1) and np.all(win[new, 1] <= 31), (v, win[new])


@pytest.mark.parametrize("v", [
    [[0, 0, 0, 1], [0, 0, 0, 1], [0.5, 0.5, 0, 1]],                 # repeated vertex
    [[-2, -2, 0, 1], [0, 0, 0, 1], [2, 2, 0, 1]],                   # collinear, crossing the volume
    [[0, 0, 0, 0], [0.5, 0, 0, 1], [0, 0.5, 0, 1]],                 # w = 0
    [[0, 0, 0, -1], [0.5, 0, 0, 1], [0, 0.5, 0, 1]],                # w < 0
    [[0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]],                     # all zero
])
def test_degenerate_triangles(v):
    with np.errstate(all="ignore"):
        tris, edges, clip, attr, win, _ = run_clip(np.array(v, np.float32))
    used = np.unique(tris.reshape(-1))
    c = clip[used].astype(np.float64)
    for p in FRUSTUM:
        assert np.all(c @ p >= -1e-6), c
    assert abs(sum(ndc_area([clip[i].astype(np.float64) for i in t]) for t in tris)) < 1e-3 or \
        v[0][3] <= 0


# --------------------------------------------------------------------------- against Mesa
W_M, H_M = 24, 20
_SETUP = [["glClearColor", 0, 0, 0, 0], ["glClear", "GL_COLOR_BUFFER_BIT"], ["glShadeModel", "GL_FLAT"],
          ["glColor3f", 1.0, 0.5, 0.25]]


def _tri_ops(*vs, mode="GL_TRIANGLES"):
    return [["glBegin", mode]] + [["glVertex4f", *v] for v in vs] + [["glEnd"]]


MESA_CASES = {
    "huge_coordinates": _tri_ops([-1e30, -0.5, 0, 1], [0.5, -1e30, 0, 1], [0.5, 0.5, 0, 1]),
    "huge_w_range": _tri_ops([-0.9, -0.9, 0, 1], [1e20, -0.9, 0, 1e20], [-0.9, 0.9, 0, 1]),
    "w_zero_vertex": _tri_ops([0.0, 0.0, 0.0, 0.0], [0.9, -0.9, 0, 1], [0.5, 0.9, 0, 1]),
    "w_negative_vertex": _tri_ops([0.2, 0.1, 0.0, -1.0], [0.9, -0.9, 0, 1], [0.5, 0.9, 0, 1]),
    "nan_vertex_in_triangle": _tri_ops(["nan", 0, 0, 1], [0.9, -0.9, 0, 1], [0.5, 0.9, 0, 1],
                                       [-0.9, -0.9, 0, 1], [0.0, -0.9, 0, 1], [-0.5, 0.5, 0, 1]),
    "inf_vertex_in_triangle": _tri_ops(["inf", 0, 0, 1], [0.9, -0.9, 0, 1], [0.5, 0.9, 0, 1],
                                       [-0.9, -0.9, 0, 1], [0.0, -0.9, 0, 1], [-0.5, 0.5, 0, 1]),
    "degenerate_triangles": _tri_ops([0, 0, 0, 1], [0, 0, 0, 1], [0.5, 0.5, 0, 1],
                                     [-0.8, -0.8, 0, 1], [0, 0, 0, 1], [0.8, 0.8, 0, 1]),
    "near_plane_crossing": _tri_ops([-0.5, -0.5, -3.0, 1], [0.9, -0.5, 0.5, 1], [0.0, 0.9, 0.2, 1]),
    "quad_with_nan": _tri_ops([-0.9, -0.9, 0, 1], [0.9, -0.9, 0, 1], [0.9, 0.9, 0, 1], ["nan", 0.9, 0, 1],
                              mode="GL_QUADS"),
    "lines_huge_and_w0": _tri_ops([-1e30, 0.1, 0, 1], [0.5, 0.2, 0, 1], [0.0, 0.0, 0.0, 0.0], [0.5, -0.5, 0, 1],
                                  mode="GL_LINES"),
}


@pytest.fixture(scope="module")
def mesa_vs_ours():
    return run_drawings((W_M, H_M), _SETUP, MESA_CASES)


@pytest.mark.parametrize("name", list(MESA_CASES))
def test_odd_geometry_against_mesa(mesa_vs_ours, name):
    assert_same_drawing(*mesa_vs_ours[name], (W_M, H_M), name)
