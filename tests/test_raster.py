"""Rasterisation (pipeline/raster.py) against real Mesa llvmpipe, pixel for pixel.

Expected images come from Mesa at test time (tests/_mesa_window_space.py runs OSMesa in a
subprocess); when Mesa cannot render, these tests fail.  Colour and Z24 depth of every
pixel are compared.
"""
import numpy as np

from _mesa_window_space import case, compare, draw_op, random_vertices

GRIDS = (None, 1, 2, 4, 256)   # None: arbitrary floats; k: window positions on a 1/k grid


def assert_identical(cases, label):
    total, diff, details, renderer = compare(cases)
    print("%s: %d pixels compared (%d drawn by Mesa), %d different (%s)"
          % (label, total, details[-1][1], diff, renderer))
    assert "llvmpipe" in renderer
    assert diff == 0, details[:10]


def test_triangles_coverage_and_smooth_colours():
    rng = np.random.default_rng(10)
    cases = []
    for grid in GRIDS:
        for persp in (False, True):
            cases.append(case(40, 30, draw_op(rng, "triangles",
                                             random_vertices(rng, 40, 30, 24, grid, persp))))
    # tiny triangles: all vertices inside a 3x3 pixel patch, many exact ties
    for grid in (2, 4, 256):
        verts = []
        for _ in range(40):
            cx, cy = rng.uniform(2, 38), rng.uniform(2, 28)
            for _ in range(3):
                xw = round((cx + rng.uniform(-1.5, 1.5)) * grid) / grid
                yw = round((cy + rng.uniform(-1.5, 1.5)) * grid) / grid
                verts.append([2 * xw / 40 - 1, 2 * yw / 30 - 1, 0.0, 1.0])
        cases.append(case(40, 30, draw_op(rng, "triangles", verts)))
    # large triangles across a bigger window
    cases.append(case(160, 120, draw_op(rng, "triangles",
                                        random_vertices(rng, 160, 120, 9, None, True))))
    assert_identical(cases, "triangles")


def test_spans_at_window_edges_and_windows_narrower_than_a_vector():
    """The shading kernel widens spans to whole vectors of pixels (raster.LANES) inside
    the row: spans at the right edge are widened to the left, and a window narrower than
    a vector cannot be widened at all.  Both must leave every other pixel untouched."""
    rng = np.random.default_rng(19)
    cases = []
    for w, h in ((1, 3), (5, 4), (13, 9), (16, 5), (17, 6), (33, 7)):
        for persp in (False, True):
            # random triangles, then two covering the window corner to corner: spans
            # from the left edge to the right edge
            verts = random_vertices(rng, w, h, 12, None, persp)
            z = [float(v) for v in rng.uniform(-0.9, 0.9, 4)]
            verts += [[-1, -1, z[0], 1], [1, -1, z[1], 1], [1, 1, z[2], 1],
                      [-1, -1, z[0], 1], [1, 1, z[2], 1], [-1, 1, z[3], 1]]
            cases.append(case(w, h, draw_op(rng, "triangles", verts, {"depth": [0x0203]})))
            cases.append(case(w, h, draw_op(rng, "triangles", verts, {"blend": [0x0302, 0x0303]})))
    assert_identical(cases, "window edges")


def test_triangles_flat_uses_last_vertex():
    rng = np.random.default_rng(11)
    cases = [case(32, 24, draw_op(rng, "triangles", random_vertices(rng, 32, 24, 18, g, p),
                                  {"flat": True}))
             for g in (None, 2) for p in (False, True)]
    assert_identical(cases, "flat triangles")


def test_two_sided_culling_and_front_face():
    rng = np.random.default_rng(12)
    cases = []
    for front_ccw in (True, False):
        for cull in (None, "front", "back", "both"):
            for flat in (False, True):
                st = {"two_side": True, "front_ccw": front_ccw, "cull": cull, "flat": flat}
                cases.append(case(32, 24, draw_op(rng, "triangles",
                                                 random_vertices(rng, 32, 24, 18, 4), st,
                                                 back=True)))
        # culling without lighting
        cases.append(case(32, 24, draw_op(rng, "triangles", random_vertices(rng, 32, 24, 18),
                                         {"front_ccw": front_ccw, "cull": "back"})))
    assert_identical(cases, "two-sided / culling")


def test_separate_specular_sum_is_clamped():
    rng = np.random.default_rng(13)
    cases = [case(32, 24, draw_op(rng, "triangles", random_vertices(rng, 32, 24, 18, None, p),
                                  {"separate_specular": True, "flat": f, "two_side": t},
                                  back=t, secondary=True))
             for p in (False, True) for f in (False, True) for t in (False, True)]
    assert_identical(cases, "separate specular")


def _octant_segments(rng, W, H, n, grid):
    """Segments in all eight octants plus axis-aligned and diagonal ones."""
    verts = []
    for k in range(n):
        x0, y0 = rng.uniform(4, W - 4), rng.uniform(4, H - 4)
        ang = k * (2 * np.pi / n) + rng.uniform(-0.1, 0.1)
        if k % 8 == 0:
            ang = (k // 8 % 8) * np.pi / 4      # exact axis / diagonal directions
        length = rng.uniform(0.3, 12)
        x1 = min(max(x0 + length * np.cos(ang), 0.5), W - 0.5)
        y1 = min(max(y0 + length * np.sin(ang), 0.5), H - 0.5)
        for xw, yw in ((x0, y0), (x1, y1)):
            if grid:
                xw, yw = round(xw * grid) / grid, round(yw * grid) / grid
            verts.append([2 * xw / W - 1, 2 * yw / H - 1, float(rng.uniform(-0.9, 0.9)), 1.0])
    return verts


def test_lines_all_octants_widths_and_ties():
    rng = np.random.default_rng(14)
    cases = []
    for width in (1.0, 2.0, 3.0, 1.5):
        for grid in (None, 1, 2, 4):
            cases.append(case(40, 30, draw_op(rng, "lines", _octant_segments(rng, 40, 30, 32, grid),
                                             {"line_width": width})))
    cases.append(case(40, 30, draw_op(rng, "lines", _octant_segments(rng, 40, 30, 32, None),
                                     {"flat": True})))
    cases.append(case(40, 30, draw_op(rng, "lines", random_vertices(rng, 40, 30, 40, None, True))))
    # lines are never culled and never use back colours
    cases.append(case(40, 30, draw_op(rng, "lines", _octant_segments(rng, 40, 30, 16, 2),
                                     {"cull": "both", "two_side": True}, back=True)))
    assert_identical(cases, "lines")


def test_points_sizes_and_ties():
    rng = np.random.default_rng(15)
    cases = []
    for size in (1.0, 2.0, 3.0, 4.0, 1.5, 2.5):
        for grid in (None, 1, 2, 4):
            cases.append(case(32, 24, draw_op(rng, "points",
                                             random_vertices(rng, 32, 24, 24, grid, margin=0.5),
                                             {"point_size": size})))
    cases.append(case(32, 24, draw_op(rng, "points", random_vertices(rng, 32, 24, 24, None, True, 0.5))))
    cases.append(case(32, 24, draw_op(rng, "points", random_vertices(rng, 32, 24, 24, 2, margin=0.5),
                                     {"flat": True, "cull": "both"})))
    assert_identical(cases, "points")


def _big_lit_mesh():
    """A lit, depth-tested sphere mesh of 24 000 vertices and 47 000 triangles covering
    most of a 256x256 window: large enough for every part-on-each-core path."""
    import pyfixedgl
    from pyfixedgl import GL
    ctx = pyfixedgl.Context(256, 256)
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 200), np.linspace(0.05, np.pi - 0.05, 120))
    pos = np.stack([np.sin(v) * np.cos(u), np.cos(v), np.sin(v) * np.sin(u)], -1).reshape(-1, 3)
    pos = (0.9 * pos).astype(np.float32)
    i = np.arange(119 * 199).reshape(119, 199) + np.arange(119)[:, None]
    quads = np.stack([i, i + 1, i + 201, i, i + 201, i + 200], -1).reshape(-1).astype(np.uint32)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_CULL_FACE)      # (each part of the setup keeps only some of its triangles)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [1.0, 2.0, 3.0, 1.0])
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 30.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, pos)
    GL.glNormalPointer(GL.GL_FLOAT, 0, pos)
    GL.glDrawElements(GL.GL_TRIANGLES, len(quads), GL.GL_UNSIGNED_INT, quads)
    return ctx.pixels(), ctx.fb.depth.copy()


def test_parts_on_each_core_give_the_pixels_of_one_call(monkeypatch):
    """The vertex fetch, vertex stage, triangle setup and shading of a large draw run in
    parts on all cores (pipeline/threads.py; the setup's parts, each compacted, shaded one
    after the other or with the gaps between them filled); the pixels and depths must be
    those of single calls."""
    from pyfixedgl.api import arrays
    from pyfixedgl.pipeline import draw, raster, threads
    calls = []
    real = threads.run_parts
    monkeypatch.setattr(threads, "THREADS", 2)     # (also on a one-core machine)
    monkeypatch.setattr(threads, "run_parts", lambda call, parts=None: calls.append(call) or real(call, parts))
    monkeypatch.setattr(arrays, "PARALLEL_MIN_ROWS", 1000)
    monkeypatch.setattr(raster, "FILL_TAIL_MAX", -1)        # each setup part shaded on its own
    parallel = _big_lit_mesh()
    assert len(calls) >= 6       # fetch (2 arrays), vertex stage, setup and shading (2 parts) in parts
    monkeypatch.setattr(raster, "FILL_TAIL_MAX", 10 ** 9)   # the parts' tails filled, one shading
    calls.clear()
    filled = _big_lit_mesh()
    assert len(calls) == 5
    for name, mod in (("PARALLEL_MIN_WORK", draw), ("PARALLEL_MIN_TRIANGLES", raster),
                      ("PARALLEL_MIN_PIXELS", raster), ("PARALLEL_MIN_ROWS", arrays)):
        monkeypatch.setattr(mod, name, 10 ** 12)
    calls.clear()
    serial = _big_lit_mesh()
    assert not calls
    assert np.count_nonzero(serial[0][..., :3]) > 10000
    for p in (parallel, filled):
        assert np.array_equal(p[0], serial[0]) and np.array_equal(p[1], serial[1])


def _lines_and_points():
    import pyfixedgl
    from pyfixedgl import GL
    ctx = pyfixedgl.Context(128, 96)
    rng = np.random.default_rng(3)
    a = rng.uniform(-0.05, 1.05, (3000, 2))
    b = a + rng.uniform(-0.2, 0.2, (3000, 2))
    lines = np.stack([a, b], 1).reshape(-1, 2).astype(np.float32)
    lines[::97] = lines[1::97][:len(lines[::97])]      # (some of zero length: not drawn)
    pts = rng.uniform(-0.05, 1.05, (3000, 2)).astype(np.float32)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    GL.glVertexPointer(2, GL.GL_FLOAT, 0, lines)
    GL.glColorPointer(3, GL.GL_FLOAT, 0, rng.uniform(0.2, 1.0, (len(lines), 3)).astype(np.float32))
    GL.glDrawArrays(GL.GL_LINES, 0, len(lines))
    GL.glPointSize(2.0)
    GL.glVertexPointer(2, GL.GL_FLOAT, 0, pts)
    GL.glColorPointer(3, GL.GL_FLOAT, 0, rng.uniform(0.2, 1.0, (len(pts), 3)).astype(np.float32))
    GL.glDrawArrays(GL.GL_POINTS, 0, len(pts))
    return ctx.pixels()


def test_lines_and_points_set_up_in_parts_give_the_pixels_of_one_call(monkeypatch):
    """Many lines and points are set up in parts on all cores (raster._set_up_and_shade,
    as triangles are), each part's records shaded after the previous part's or with the
    gap filled: the pixels of one call each."""
    from pyfixedgl.pipeline import raster, threads
    monkeypatch.setattr(threads, "THREADS", 2)
    monkeypatch.setattr(raster, "PARALLEL_MIN_LINES_POINTS", 10 ** 12)
    serial = _lines_and_points()
    assert np.count_nonzero(serial[..., :3].any(-1)) > 3000
    calls = []
    real = threads.run_ranges
    monkeypatch.setattr(threads, "run_ranges", lambda call, n: calls.append(n) or real(call, n))
    monkeypatch.setattr(raster, "PARALLEL_MIN_LINES_POINTS", 1000)
    for tail in (-1, 10 ** 9):            # each part shaded on its own / the gaps filled
        monkeypatch.setattr(raster, "FILL_TAIL_MAX", tail)
        calls.clear()
        assert np.array_equal(_lines_and_points(), serial)
        assert len(calls) == 2 and min(calls) > 2000     # the lines' and the points' setup, in parts


def test_thread_pool_works_in_a_forked_child():
    """A program that forks after drawing (multiprocessing's default on Linux) must not
    hang in the child on the parent's pool, whose threads the child does not have."""
    import os
    import signal
    import time
    from pyfixedgl.pipeline import threads
    done = []
    threads.run_parts(done.append, 2)
    pid = os.fork()
    if pid == 0:                                   # child: the parts must all run
        got = []
        threads.run_parts(got.append, 2)
        os._exit(0 if sorted(got) == [0, 1] else 3)
    deadline = time.monotonic() + 60
    while True:
        wpid, status = os.waitpid(pid, os.WNOHANG)
        if wpid:
            break
        if time.monotonic() > deadline:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            raise AssertionError("the forked child hung in run_parts")
        time.sleep(0.05)
    assert sorted(done) == [0, 1] and os.waitstatus_to_exitcode(status) == 0


def _record_tiled(monkeypatch):
    """The ``tiled`` argument of every shading kernel call from now on, in a list."""
    from pyfixedgl.pipeline import raster
    tiled = []
    real = raster._shade_kernel

    def spy(*key):
        kernel = real(*key)
        return lambda *a: tiled.append(a[-1]) or kernel(*a)
    monkeypatch.setattr(raster, "_shade_kernel", spy)
    return tiled


def test_small_primitives_are_not_tiled(monkeypatch):
    """Two layers of small cells over a large window (their boxes cover it twice) are
    shaded primitive by primitive (raster.TILE_MIN_MEAN_BOX: binning small primitives
    costs more than it saves), and tiling them would give the same pixels."""
    from pyfixedgl.pipeline import raster
    from _mesa_window_space import ours_render
    W, H, cell = 640, 450, 16
    rng = np.random.default_rng(34)
    verts = []
    for z in (0.5, -0.5):
        for y in range(0, H - cell, cell):
            for x in range(0, W - cell, cell):
                quad = [(x, y), (x + cell, y), (x + cell, y + cell), (x, y), (x + cell, y + cell), (x, y + cell)]
                verts += [[2 * a / W - 1, 2 * b / H - 1, z, 1.0] for a, b in quad]
    cases = [case(W, H, draw_op(rng, "triangles", verts, {"depth": [0x0201]}))]
    assert len(verts) // 3 <= raster.TILE_MAX_PRIMITIVES       # (with TILE_MIN_MEAN_BOX 0: the old rule, tiled)
    tiled = _record_tiled(monkeypatch)
    images = []
    for mean_box in (raster.TILE_MIN_MEAN_BOX, 0):
        monkeypatch.setattr(raster, "TILE_MIN_MEAN_BOX", mean_box)
        tiled.clear()
        fb = ours_render(cases[0])
        fb.flush()
        assert tiled and all(tiled) == (mean_box == 0) and any(tiled) == (mean_box == 0)
        images.append((np.asarray(fb.color32).copy(), np.asarray(fb.depth).copy()))
    assert np.count_nonzero(images[0][0]) > W * H // 2
    assert np.array_equal(images[0][0], images[1][0]) and np.array_equal(images[0][1], images[1][1])


def test_tiled_shading_gives_mesas_pixels_and_those_of_untiled(monkeypatch):
    """A large window drawn over several times is shaded a block of rows at a time
    (raster.TILE_MIN_OVERDRAW, _tile_bins): Mesa's pixels and depths, and the same as
    primitive-by-primitive shading, serial and on two cores, with depth, blending and a
    scissor (blocks cut by it), triangles of many sizes in an order that matters."""
    from pyfixedgl.pipeline import raster, threads
    from _mesa_window_space import ours_render
    W, H = 640, 450                              # 288 000 pixels >= TILE_MIN_PIXELS
    assert W * H >= raster.TILE_MIN_PIXELS
    rng = np.random.default_rng(33)
    big = random_vertices(rng, W, H, 60, None, True)                 # 20 large triangles
    small = random_vertices(rng, W, H, 201, 4, False, zrange=0.5)    # and 67 more
    cases = [case(W, H, draw_op(rng, "triangles", big + small, {"depth": [0x0201]})),
             case(W, H, draw_op(rng, "triangles", big, {"blend": [0x0302, 0x0303], "scissor": [37, 21, 500, 333]})),
             case(W, H, draw_op(rng, "triangles", small + big, {"depth": [0x0203], "blend": [1, 1]}))]
    tiled = _record_tiled(monkeypatch)
    assert_identical(cases, "tiled")
    assert tiled and all(tiled)                 # every draw went the tiled way
    images = {}
    for name, threads_, min_pixels in (("tiled, 2 cores", 2, raster.TILE_MIN_PIXELS),
                                       ("tiled, serial", 1, raster.TILE_MIN_PIXELS),
                                       ("untiled, 2 cores", 2, 10 ** 12), ("untiled, serial", 1, 10 ** 12)):
        monkeypatch.setattr(threads, "THREADS", threads_)
        monkeypatch.setattr(raster, "TILE_MIN_PIXELS", min_pixels)
        tiled.clear()
        fbs = [ours_render(c) for c in cases]
        for fb in fbs:
            fb.flush()
        assert all(tiled) == name.startswith("tiled") and any(tiled) == name.startswith("tiled")
        images[name] = [(np.asarray(fb.color32).copy(), np.asarray(fb.depth).copy()) for fb in fbs]
    first = images["tiled, 2 cores"]
    assert np.count_nonzero(first[0][0]) > W * H // 2
    for name, got in images.items():
        for (c0, d0), (c1, d1) in zip(first, got):
            assert np.array_equal(c0, c1) and np.array_equal(d0, d1), name
