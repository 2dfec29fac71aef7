"""glPushAttrib/glPopAttrib and the client attribute stack."""
import numpy as np
import pytest

import pyfixedgl.GL as G
from _gl_context import context_fixture


ctx = context_fixture()


def test_enable_bit_round_trip(ctx):
    G.glEnable(G.GL_LIGHTING)
    G.glEnable(G.GL_LIGHT2)
    G.glPushAttrib(G.GL_ENABLE_BIT)
    assert G.glGetIntegerv(G.GL_ATTRIB_STACK_DEPTH) == 1
    G.glDisable(G.GL_LIGHTING)
    G.glDisable(G.GL_LIGHT2)
    G.glEnable(G.GL_FOG)
    G.glEnable(G.GL_DEPTH_TEST)
    G.glEnable(G.GL_MAP2_VERTEX_3)
    G.glPopAttrib()
    assert G.glIsEnabled(G.GL_LIGHTING) and G.glIsEnabled(G.GL_LIGHT2)
    assert not G.glIsEnabled(G.GL_FOG) and not G.glIsEnabled(G.GL_DEPTH_TEST)
    assert not G.glIsEnabled(G.GL_MAP2_VERTEX_3)
    assert G.glGetIntegerv(G.GL_ATTRIB_STACK_DEPTH) == 0


def test_groups_only_restore_their_state(ctx):
    G.glPushAttrib(G.GL_LIGHTING_BIT | G.GL_FOG_BIT)
    G.glLightfv(G.GL_LIGHT0, G.GL_DIFFUSE, [0.5, 0.25, 0.0, 1.0])
    G.glMaterialfv(G.GL_FRONT, G.GL_DIFFUSE, [0.1, 0.2, 0.3, 1.0])
    G.glShadeModel(G.GL_FLAT)
    G.glFogf(G.GL_FOG_START, 4.0)
    G.glEnable(G.GL_FOG)
    G.glDepthFunc(G.GL_GREATER)              # not in these groups
    G.glPopAttrib()
    assert list(ctx.lights[0].diffuse) == [1, 1, 1, 1]
    assert np.allclose(ctx.material[0, 1], (0.8, 0.8, 0.8, 1.0))
    assert G.glGetIntegerv(G.GL_SHADE_MODEL) == G.GL_SMOOTH
    assert G.glGetFloatv(G.GL_FOG_START) == 0.0 and not G.glIsEnabled(G.GL_FOG)
    assert G.glGetIntegerv(G.GL_DEPTH_FUNC) == G.GL_GREATER


@pytest.mark.parametrize("bit, change, query, value", [
    (G.GL_CURRENT_BIT, lambda: G.glColor4f(0.1, 0.2, 0.3, 0.4), G.GL_CURRENT_COLOR, [1, 1, 1, 1]),
    (G.GL_POLYGON_BIT, lambda: G.glFrontFace(G.GL_CW), G.GL_FRONT_FACE, G.GL_CCW),
    (G.GL_DEPTH_BUFFER_BIT, lambda: G.glDepthMask(G.GL_FALSE), G.GL_DEPTH_WRITEMASK, 1),
    (G.GL_COLOR_BUFFER_BIT, lambda: G.glBlendFunc(G.GL_SRC_ALPHA, G.GL_ONE), G.GL_BLEND_DST, G.GL_ZERO),
    (G.GL_TRANSFORM_BIT, lambda: G.glMatrixMode(G.GL_PROJECTION), G.GL_MATRIX_MODE, G.GL_MODELVIEW),
    (G.GL_VIEWPORT_BIT, lambda: G.glViewport(1, 2, 3, 4), G.GL_VIEWPORT, [0, 0, 16, 16]),
    (G.GL_SCISSOR_BIT, lambda: G.glScissor(1, 2, 3, 4), G.GL_SCISSOR_BOX, [0, 0, 16, 16]),
    (G.GL_POINT_BIT, lambda: G.glPointSize(5.0), G.GL_POINT_SIZE, 1.0),
    (G.GL_LINE_BIT, lambda: G.glLineWidth(3.0), G.GL_LINE_WIDTH, 1.0),
    (G.GL_HINT_BIT, lambda: G.glHint(G.GL_FOG_HINT, G.GL_FASTEST), G.GL_FOG_HINT, G.GL_DONT_CARE),
    (G.GL_EVAL_BIT, lambda: G.glMapGrid1f(7, 0.5, 2.0), G.GL_MAP1_GRID_SEGMENTS, 1),
    (G.GL_ALL_ATTRIB_BITS, lambda: G.glPointSize(5.0), G.GL_POINT_SIZE, 1.0),
])
def test_each_group(ctx, bit, change, query, value):
    G.glPushAttrib(bit)
    change()
    G.glPopAttrib()
    assert np.array_equal(np.atleast_1d(G.glGetFloatv(query)), np.atleast_1d(value))
    assert G.glGetError() == G.GL_NO_ERROR


def test_stack_limits(ctx):
    assert G.glGetIntegerv(G.GL_MAX_ATTRIB_STACK_DEPTH) == 16
    G.glPopAttrib()
    assert G.glGetError() == G.GL_STACK_UNDERFLOW
    for _ in range(16):
        G.glPushAttrib(G.GL_POINT_BIT)
    assert G.glGetError() == G.GL_NO_ERROR
    G.glPointSize(4.0)
    G.glPushAttrib(G.GL_POINT_BIT)
    assert G.glGetError() == G.GL_STACK_OVERFLOW
    assert G.glGetIntegerv(G.GL_ATTRIB_STACK_DEPTH) == 16
    G.glPopAttrib()
    assert G.glGetFloatv(G.GL_POINT_SIZE) == 1.0


def test_push_inside_begin_end(ctx):
    G.glBegin(G.GL_POINTS)
    G.glPushAttrib(G.GL_ALL_ATTRIB_BITS)
    G.glEnd()
    assert G.glGetError() == G.GL_INVALID_OPERATION
    assert G.glGetIntegerv(G.GL_ATTRIB_STACK_DEPTH) == 0


def test_pop_reenabling_color_material_tracks_colour(ctx):
    G.glEnable(G.GL_COLOR_MATERIAL)
    G.glPushAttrib(G.GL_ENABLE_BIT)
    G.glDisable(G.GL_COLOR_MATERIAL)
    G.glColor3f(0.0, 1.0, 0.0)
    G.glPopAttrib()
    assert np.allclose(ctx.material[0, 1], (0, 1, 0, 1))


def test_client_attrib(ctx):
    G.glPushClientAttrib(G.GL_CLIENT_PIXEL_STORE_BIT)
    G.glPixelStorei(G.GL_PACK_ALIGNMENT, 1)
    G.glPopClientAttrib()
    assert G.glGetIntegerv(G.GL_PACK_ALIGNMENT) == 4
    G.glPopClientAttrib()
    assert G.glGetError() == G.GL_STACK_UNDERFLOW
