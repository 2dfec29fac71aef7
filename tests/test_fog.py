"""Fog state (fog.c semantics), its queries and the per-fragment formula."""
import math

import numpy as np
import pytest

import pyfixedgl.GL as G
from _gl_context import context_fixture
from pyfixedgl.api import fog as fogmod


ctx = context_fixture()


def test_defaults(ctx):
    assert G.glGetIntegerv(G.GL_FOG_MODE) == G.GL_EXP
    assert G.glGetFloatv(G.GL_FOG_DENSITY) == 1.0
    assert (G.glGetFloatv(G.GL_FOG_START), G.glGetFloatv(G.GL_FOG_END)) == (0.0, 1.0)
    assert list(G.glGetFloatv(G.GL_FOG_COLOR)) == [0, 0, 0, 0]
    assert G.glGetIntegerv(G.GL_FOG_COORD_SRC) == G.GL_FRAGMENT_DEPTH
    assert G.glGetIntegerv(G.GL_FOG_DISTANCE_MODE_NV) == G.GL_EYE_PLANE_ABSOLUTE_NV
    assert not G.glIsEnabled(G.GL_FOG)


def test_round_trip(ctx):
    G.glEnable(G.GL_FOG)
    G.glFogi(G.GL_FOG_MODE, G.GL_LINEAR)
    G.glFogf(G.GL_FOG_START, 2.5)
    G.glFogf(G.GL_FOG_END, -7.0)              # no validation of start/end
    G.glFogf(G.GL_FOG_DENSITY, 0.25)
    G.glFogfv(G.GL_FOG_COLOR, [1.5, 0.5, -1.0, 0.25])
    G.glHint(G.GL_FOG_HINT, G.GL_NICEST)
    assert G.glIsEnabled(G.GL_FOG) and G.glGetBooleanv(G.GL_FOG)
    assert G.glGetIntegerv(G.GL_FOG_MODE) == G.GL_LINEAR
    assert (G.glGetFloatv(G.GL_FOG_START), G.glGetFloatv(G.GL_FOG_END)) == (2.5, -7.0)
    assert G.glGetFloatv(G.GL_FOG_DENSITY) == 0.25
    assert list(G.glGetFloatv(G.GL_FOG_COLOR)) == [1.0, 0.5, 0.0, 0.25]     # clamped
    assert G.glGetIntegerv(G.GL_FOG_COLOR)[0] == 2147483647
    assert G.glGetIntegerv(G.GL_FOG_HINT) == G.GL_NICEST
    G.glFogiv(G.GL_FOG_COLOR, [2147483647, 0, 0, 0])          # INT_TO_FLOAT
    assert G.glGetFloatv(G.GL_FOG_COLOR)[0] == 1.0
    assert G.glGetError() == G.GL_NO_ERROR


@pytest.mark.parametrize("pname, value, err", [
    (G.GL_FOG_MODE, G.GL_LINE, G.GL_INVALID_ENUM),
    (G.GL_FOG_DENSITY, -0.5, G.GL_INVALID_VALUE),
    (G.GL_FOG_COORD_SRC, G.GL_LINEAR, G.GL_INVALID_ENUM),
    (G.GL_FOG_DISTANCE_MODE_NV, G.GL_LINEAR, G.GL_INVALID_ENUM),
    (G.GL_FOG_HINT, 1.0, G.GL_INVALID_ENUM),
])
def test_errors_leave_state(ctx, pname, value, err):
    before = ctx.fog.copy().__dict__
    G.glFogf(pname, value)
    assert G.glGetError() == err
    after = ctx.fog.__dict__
    assert all(np.array_equal(before[k], after[k]) for k in before)


def test_inside_begin_end(ctx):
    G.glBegin(G.GL_POINTS)
    G.glFogf(G.GL_FOG_START, 3.0)
    G.glEnd()
    assert G.glGetError() == G.GL_INVALID_OPERATION
    assert G.glGetFloatv(G.GL_FOG_START) == 0.0


def test_optimized_params(ctx):
    """STATE_FOG_PARAMS_OPTIMIZED, and what the kernels are told."""
    G.glFogf(G.GL_FOG_START, 1.0)
    G.glFogf(G.GL_FOG_END, 5.0)
    G.glFogf(G.GL_FOG_DENSITY, 0.5)
    assert fogmod.raster_fog(ctx) == (0, ())
    assert fogmod.vertex_mode(ctx) == 0
    G.glEnable(G.GL_FOG)
    mode, p = fogmod.raster_fog(ctx)
    assert mode == fogmod.FOG_EXP and fogmod.vertex_mode(ctx) == fogmod.FOG_EYE_PLANE_ABS
    assert p[0] == np.float32(-0.25) and p[1] == np.float32(1.25)
    assert p[2] == np.float32(0.5 / math.log(2.0))
    G.glFogf(G.GL_FOG_END, 1.0)
    assert fogmod.raster_fog(ctx)[1][0] == 1.0      # end == start


def _draw_depth_quad(z):
    G.glClear(G.GL_COLOR_BUFFER_BIT)
    G.glColor3f(1.0, 0.0, 0.0)
    G.glBegin(G.GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        G.glVertex3f(x, y, z)
    G.glEnd()


@pytest.mark.parametrize("mode, expect", [
    (G.GL_LINEAR, lambda d: (4.0 - d) / 3.0),
    (G.GL_EXP, lambda d: math.exp(-0.5 * d)),
    (G.GL_EXP2, lambda d: math.exp(-(0.5 * d) ** 2)),
])
def test_factor_formula(ctx, mode, expect):
    """|z_eye| = 0.5 under ortho: the red channel is 255 * f (+-1), green the fog colour."""
    G.glMatrixMode(G.GL_PROJECTION)
    G.glOrtho(-1, 1, -1, 1, -2, 2)
    G.glMatrixMode(G.GL_MODELVIEW)
    G.glEnable(G.GL_FOG)
    G.glFogi(G.GL_FOG_MODE, mode)
    G.glFogf(G.GL_FOG_START, 1.0)
    G.glFogf(G.GL_FOG_END, 4.0)
    G.glFogf(G.GL_FOG_DENSITY, 0.5)
    G.glFogfv(G.GL_FOG_COLOR, [0.0, 1.0, 0.0, 1.0])
    _draw_depth_quad(-0.5)
    px = ctx.pixels()[8, 8]
    f = min(max(expect(0.5), 0.0), 1.0)
    assert abs(int(px[0]) - 255 * f) <= 1 and abs(int(px[1]) - 255 * (1 - f)) <= 1
    _draw_depth_quad(0.5)                    # |z|: the same on the other side of the eye plane
    assert (ctx.pixels()[8, 8] == px).all()
    G.glFogi(G.GL_FOG_DISTANCE_MODE_NV, G.GL_EYE_PLANE)   # signed: z_eye = -0.5 -> more fog colour
    _draw_depth_quad(0.5)
    if mode == G.GL_LINEAR:
        assert ctx.pixels()[8, 8, 0] == 255    # f = (4 + 0.5) / 3 clamps to 1
