"""Evaluators: m_eval.c arithmetic against float64 Bernstein sums, state and errors."""
import math

import numpy as np
import pytest

import pyfixedgl.GL as G
from _gl_context import context_fixture
from pyfixedgl.pipeline import evaluate as E

f32 = np.float32


ctx = context_fixture(32, 32)


def bernstein(n, i, t):
    return math.comb(n, i) * t ** i * (1 - t) ** (n - i)


def patch_exact(p, u, v):
    uo, vo = p.shape[:2]
    return sum(bernstein(uo - 1, i, u) * bernstein(vo - 1, j, v) * p[i, j].astype(np.float64)
               for i in range(uo) for j in range(vo))


@pytest.mark.parametrize("uo, vo", [(1, 1), (2, 2), (2, 5), (5, 2), (3, 3), (4, 4), (3, 6), (6, 3), (7, 7)])
def test_surface_point_and_normal(uo, vo):
    rng = np.random.default_rng(uo * 10 + vo)
    p = rng.uniform(-2, 2, (uo, vo, 3)).astype(f32)
    us = rng.uniform(0, 1, 20).astype(f32)
    vs = rng.uniform(0, 1, 20).astype(f32)
    for auto in (False, True):
        if auto and min(uo, vo) < 2:
            continue
        out = np.zeros((20, 4), f32)
        nrm = np.zeros((20, 3), f32)
        E.eval_surf(p, f32(0), f32(1), f32(0), f32(1), us, vs, auto, out, nrm)
        for k in range(20):
            exact = patch_exact(p, float(us[k]), float(vs[k]))
            assert np.allclose(out[k, :3], exact, atol=1e-4)
            if auto:
                h = 1e-6
                u, v = float(us[k]), float(vs[k])
                du = patch_exact(p, u + h, v) - patch_exact(p, u - h, v)
                dv = patch_exact(p, u, v + h) - patch_exact(p, u, v - h)
                n = np.cross(du, dv)
                n /= np.linalg.norm(n)
                assert np.allclose(nrm[k], n, atol=2e-3)


def test_curve_horner():
    cp = np.array([[0, 0, 0], [1, 2, 0], [3, -1, 1], [4, 0, 2]], f32)
    out = np.zeros((5, 4), f32)
    us = np.linspace(2, 4, 5).astype(f32)             # domain [2, 4]
    E.eval_curve(cp, f32(2), f32(0.5), us, out)
    for k, u in enumerate(us):
        t = (u - 2) / 2
        exact = sum(bernstein(3, i, t) * cp[i].astype(np.float64) for i in range(4))
        assert np.allclose(out[k, :3], exact, atol=1e-5)


def test_map_state_and_queries(ctx):
    G.glMap1f(G.GL_MAP1_VERTEX_3, 1.0, 3.0, [[0, 0, 0], [1, 1, 0], [2, 0, 0]])
    assert list(G.glGetMapfv(G.GL_MAP1_VERTEX_3, G.GL_ORDER)) == [3]
    assert list(G.glGetMapfv(G.GL_MAP1_VERTEX_3, G.GL_DOMAIN)) == [1.0, 3.0]
    assert list(G.glGetMapfv(G.GL_MAP1_VERTEX_3, G.GL_COEFF)) == [0, 0, 0, 1, 1, 0, 2, 0, 0]
    # C form with a stride of 4 over a flat list
    G.glMap2f(G.GL_MAP2_COLOR_4, 0, 1, 8, 2, 0, 2, 4, 2, list(range(16)))
    assert list(G.glGetMapiv(G.GL_MAP2_COLOR_4, G.GL_ORDER)) == [2, 2]
    assert list(G.glGetMapfv(G.GL_MAP2_COLOR_4, G.GL_DOMAIN)) == [0, 1, 0, 2]
    G.glMapGrid2f(4, 0.0, 1.0, 6, -1.0, 1.0)
    assert list(G.glGetIntegerv(G.GL_MAP2_GRID_SEGMENTS)) == [4, 6]
    assert list(G.glGetFloatv(G.GL_MAP2_GRID_DOMAIN)) == [0, 1, -1, 1]
    assert G.glGetIntegerv(G.GL_MAX_EVAL_ORDER) == 30
    # the default maps (eval.c init)
    assert list(G.glGetMapfv(G.GL_MAP2_NORMAL, G.GL_COEFF)) == [0, 0, 1]
    assert G.glGetError() == G.GL_NO_ERROR


@pytest.mark.parametrize("call, err", [
    (lambda: G.glMap1f(G.GL_MAP1_VERTEX_3, 1.0, 1.0, [[0, 0, 0]]), G.GL_INVALID_VALUE),
    (lambda: G.glMap1f(G.GL_MAP2_VERTEX_3, 0.0, 1.0, [[0, 0, 0]]), G.GL_INVALID_ENUM),
    (lambda: G.glMap1f(G.GL_MAP1_VERTEX_3, 0.0, 1.0, [[0, 0]]), G.GL_INVALID_VALUE),
    (lambda: G.glMap1f(G.GL_MAP1_VERTEX_3, 0.0, 1.0, [[0, 0, 0]] * 31), G.GL_INVALID_VALUE),
    (lambda: G.glMap2f(G.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.5, 0.5, [[[0, 0, 0]]]), G.GL_INVALID_VALUE),
    (lambda: G.glMapGrid1f(0, 0.0, 1.0), G.GL_INVALID_VALUE),
    (lambda: G.glMapGrid2f(2, 0.0, 1.0, -1, 0.0, 1.0), G.GL_INVALID_VALUE),
    (lambda: G.glEvalMesh1(G.GL_FILL, 0, 3), G.GL_INVALID_ENUM),
    (lambda: G.glEvalMesh2(G.GL_POINTS, 0, 3, 0, 3), G.GL_INVALID_ENUM),
    (lambda: G.glGetMapfv(G.GL_MAP1_VERTEX_3, G.GL_LINE), G.GL_INVALID_ENUM),
])
def test_errors(ctx, call, err):
    before = G.glGetMapfv(G.GL_MAP1_VERTEX_3, G.GL_COEFF).copy()
    call()
    assert G.glGetError() == err
    assert np.array_equal(G.glGetMapfv(G.GL_MAP1_VERTEX_3, G.GL_COEFF), before)


def test_mesh_without_vertex_map_draws_nothing(ctx):
    G.glMap2f(G.GL_MAP2_VERTEX_3, 0, 1, 0, 1, [[[-1, -1, 0], [-1, 1, 0]], [[1, -1, 0], [1, 1, 0]]])
    G.glEvalMesh2(G.GL_FILL, 0, 1, 0, 1)          # not enabled
    assert not ctx.pixels()[..., :3].any()
    G.glEnable(G.GL_MAP2_VERTEX_3)
    G.glEvalMesh2(G.GL_FILL, 0, 1, 0, 1)
    assert ctx.pixels()[..., :3].all()


def test_eval_coord_restores_current_attributes(ctx):
    G.glMap1f(G.GL_MAP1_COLOR_4, 0.0, 1.0, [[1, 0, 0, 1], [0, 0, 1, 1]])
    G.glEnable(G.GL_MAP1_COLOR_4)
    G.glMap1f(G.GL_MAP1_NORMAL, 0.0, 1.0, [[1, 0, 0], [0, 1, 0]])
    G.glEnable(G.GL_MAP1_NORMAL)
    G.glMap1f(G.GL_MAP1_VERTEX_3, 0.0, 1.0, [[-1, 0, 0], [1, 0, 0]])
    G.glEnable(G.GL_MAP1_VERTEX_3)
    G.glColor3f(0.0, 1.0, 0.0)
    G.glBegin(G.GL_POINTS)
    G.glEvalCoord1f(0.5)
    G.glEnd()
    assert list(G.glGetFloatv(G.GL_CURRENT_COLOR)) == [0, 1, 0, 1]
    assert list(G.glGetFloatv(G.GL_CURRENT_NORMAL)) == [0, 0, 1]
    px = ctx.pixels()
    assert tuple(px[15, 16, :3]) == (128, 0, 128)          # GL pixel (16, 16): the evaluated colour
    assert px[..., :3].sum() == 256


def test_accumulated_grid_parameter():
    """EvalMesh adds du each step (u += du), it does not compute u1 + i*du."""
    from pyfixedgl.api.evaluators import _accumulate
    du = f32(f32(1.0) / f32(30))
    seq = _accumulate(f32(0.0), du, 31)
    x = f32(0.0)
    for i in range(31):
        assert seq[i] == x
        x = f32(x + du)
