"""How immediate-mode batches are buffered and merged (api/begin_end.py): the bookkeeping
that makes 200 small glBegin/glEnd objects one pipeline run.  (Their pixels are checked
against Mesa by the conformance scenes and programs; this checks the merged batch.)"""
import numpy as np
import pytest

import pyfixedgl
from pyfixedgl import GL
from pyfixedgl.api import begin_end
from pyfixedgl.pipeline.vertex import M_DIF


def _reference_unique(mats, mat_index):
    """unique_materials written the slow, obvious way: snapshots equal in value (so -0.0
    equals 0.0) are one, kept in order of first appearance; one used snapshot -> mats[:1]."""
    kept, rank = [], []
    for m in mats:
        for j, k in enumerate(kept):
            if np.array_equal(m, k):
                rank.append(j)
                break
        else:
            rank.append(len(kept))
            kept.append(m)
    index = np.asarray(rank, np.int32)[mat_index]
    if index.max() == 0:
        return mats[:1], np.zeros_like(index)
    return np.stack(kept), index


@pytest.mark.parametrize("seed", range(40))
def test_unique_materials_matches_the_obvious_definition(seed):
    rng = np.random.default_rng(seed)
    k = int(rng.integers(2, 9))
    mats = rng.integers(0, 3, (k, 2, 5, 4)).astype(np.float32)
    mats[rng.integers(0, k)] *= -1.0                 # zeros become -0.0: equal to 0.0
    mat_index = rng.integers(0, k, int(rng.integers(1, 40))).astype(np.int32)
    if seed % 4 == 0:
        mat_index[:] = 0
    got_mats, got_index = begin_end.unique_materials(mats, mat_index)
    want_mats, want_index = _reference_unique(mats, mat_index)
    assert got_index.dtype == np.int32
    np.testing.assert_array_equal(got_index, want_index)
    np.testing.assert_array_equal(got_mats, want_mats)


def test_negative_zero_material_is_the_same_snapshot():
    a = np.zeros((1, 2, 5, 4), np.float32)
    mats = np.concatenate([a, -a, a + 1.0])
    out, index = begin_end.unique_materials(mats, np.array([0, 1, 1, 2], np.int32))
    assert len(out) == 2
    assert index.tolist() == [0, 0, 0, 1]


def _pending(draw_objects):
    c = pyfixedgl.Context(32, 32).make_current()
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    draw_objects()
    return c.pending


def _quad(z=0.0):
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((0, 0), (0.1, 0), (0.1, 0.1), (0, 0.1)):
        GL.glVertex3f(x, y, z)
    GL.glEnd()


def test_batches_of_one_colour_merge_into_one_colour_run():
    def objects():
        GL.glColor3f(0.2, 0.4, 0.6)
        for i in range(50):
            GL.glPushMatrix()
            GL.glTranslatef(0.01 * i, 0.0, 0.0)
            _quad()
            GL.glPopMatrix()
    p = _pending(objects)
    assert p.vertex_count() == 200
    assert len(p.prims) == 50 and len(p.segments) == 50
    assert len(p.col_runs) == 1 and len(p.tex_runs) == 1 and len(p.edge_runs) == 1


def test_a_colour_change_between_batches_starts_a_run_at_its_first_vertex():
    def objects():
        GL.glColor3f(1.0, 0.0, 0.0)
        _quad()
        _quad()
        GL.glColor3f(0.0, 1.0, 0.0)
        _quad()
    p = _pending(objects)
    assert [s for s, _ in p.col_runs] == [0, 8]
    prim = begin_end.Primitive.from_batch(p)
    np.testing.assert_array_equal(prim.col[:8, :3], np.tile([1.0, 0.0, 0.0], (8, 1)))
    np.testing.assert_array_equal(prim.col[8:, :3], np.tile([0.0, 1.0, 0.0], (4, 1)))


def test_material_changes_between_batches_give_each_batch_its_snapshot():
    def objects():
        for i in range(4):
            GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [0.25 * (i % 2), 0.5, 0.5, 1.0])
            _quad()
    p = _pending(objects)
    prim = begin_end.Primitive.from_batch(p)
    assert len(prim.mats) == 2                  # two distinct diffuse values
    assert prim.mat_index.tolist() == [0] * 4 + [1] * 4 + [0] * 4 + [1] * 4
    assert prim.mats[0, 0, M_DIF, 0] == 0.0 and prim.mats[1, 0, M_DIF, 0] == np.float32(0.25)


def _object_ops(rng, k, mode, verts):
    """One buffered object: a material, a push / translate / rotate, a glBegin of ``mode``
    with ``verts`` vertices of a small shape, the pop."""
    ops = [["glMaterialfv", "GL_FRONT", "GL_DIFFUSE", [float(v) for v in rng.uniform(0.2, 1.0, 4)]],
           ["glPushMatrix"],
           ["glTranslatef", float(rng.uniform(-1.3, 1.3)), float(rng.uniform(-1.3, 1.3)), 0.0],
           ["glRotatef", 17.0 * k, 1.0, 1.0, 0.0], ["glBegin", mode]]
    for j in range(verts):
        a = 2.0 * np.pi * j / verts
        ops += [["glNormal3f", float(np.cos(a)), float(np.sin(a)), 0.6],
                ["glVertex3f", float(0.3 * np.cos(a)), float(0.3 * np.sin(a)), float(0.1 * (j % 3))]]
    return ops + [["glEnd"], ["glPopMatrix"]]


def test_buffered_objects_draw_as_mesa_draws_them():
    """Objects buffered together (Context.close_segment) become one draw whose adjacent
    whole quads / triangles / lines / points are assembled in one go
    (pipeline/draw.py _coalesced): objects partly outside the window (clipped) between
    unclipped ones, a quads object with a vertex count that is no multiple of four (its
    extra vertices dropped), and changes of mode must still give Mesa's pixels."""
    from test_gl_errors import assert_same_drawing, run_drawings
    rng = np.random.default_rng(5)
    prefix = [["glEnable", "GL_LIGHTING"], ["glEnable", "GL_LIGHT0"], ["glEnable", "GL_DEPTH_TEST"],
              ["glClear", 0x4100], ["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"],
              ["glOrtho", -1.0, 1.0, -1.0, 1.0, -2.0, 2.0], ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"]]
    objects = {"quads": [("GL_QUADS", 8)] * 12,
               "quads, one of 6 vertices": [("GL_QUADS", 8)] * 4 + [("GL_QUADS", 6)] + [("GL_QUADS", 8)] * 4,
               "mixed modes": [("GL_TRIANGLES", 9), ("GL_QUADS", 8), ("GL_TRIANGLES", 6), ("GL_LINES", 8),
                               ("GL_LINES", 6), ("GL_POINTS", 5), ("GL_POINTS", 7), ("GL_TRIANGLES", 3)] * 2}
    cases = {name: [op for k, (mode, n) in enumerate(objs) for op in _object_ops(rng, k, mode, n)]
             for name, objs in objects.items()}
    size = (64, 48)
    for name, (mesa, ours) in run_drawings(size, prefix, cases).items():
        assert_same_drawing(mesa, ours, size, name, lsb=0)
