"""pipeline/raster.py shade_key: the rarely used stages (stencil test, logic op, polygon
offset, polygon stipple) share one run-time-switched variant per key, and a state with
none of them keeps the kernel it always had.  (Their pixels are checked against Mesa by
tests/test_stencil.py, tests/test_polygon_stipple.py and the logic_op / offset scenes.)"""
import numpy as np

from pyfixedgl.pipeline import raster
from pyfixedgl.pipeline.raster_state import RasterState

STAGES = {"stencil": dict(stencil=(0x0207, 1, 255, 255, 0x1E00, 0x1E00, 0x1E00)),
          "logic": dict(logic_op=0x1506),
          "offset": dict(offset=(1.0, 1.0)),
          "stipple": dict(polygon_stipple=tuple([0xAAAAAAAA] * 32))}


def test_no_extra_stage_keeps_the_plain_kernel():
    key = raster.shade_key(RasterState(depth_test=True))
    assert key[-1] is False and len(key) == 8
    assert raster.extra_flags(RasterState()) is raster._NO_EXTRAS


def test_every_extra_stage_selects_the_one_extras_kernel():
    plain = raster.shade_key(RasterState(depth_test=True))
    keys = set()
    for flag, (name, fields) in enumerate(STAGES.items()):
        rs = RasterState(depth_test=True, **fields)
        key = raster.shade_key(rs)
        assert key[:-1] == plain[:-1] and key[-1] is True, name
        flags = np.zeros(4, np.int64)
        flags[flag] = 1
        assert (raster.extra_flags(rs) == flags).all(), name
        keys.add(key)
    assert len(keys) == 1
    both = RasterState(depth_test=True, **STAGES["stencil"], **STAGES["stipple"])
    assert raster.shade_key(both) in keys
    assert list(raster.extra_flags(both)) == [1, 0, 0, 1]


def test_offset_and_stipple_are_for_triangles_only():
    rs = RasterState(**STAGES["offset"], **STAGES["stipple"])
    assert raster.shade_key(rs, flat=True, triangles=False)[-1] is False
    assert raster.extra_flags(rs, triangles=False) is raster._NO_EXTRAS


def test_fog_modes_and_smooth_kinds_share_a_kernel():
    """The fog mode and whether an antialiased quad is a point's or a line's are read at
    run time: one per-pixel kernel for GL_LINEAR, GL_EXP and GL_EXP2, one for smooth
    points and lines; fog on or off, smooth or not, are still kernels of their own.
    (Their pixels: tests/test_fog.py, tests/test_smooth.py and the fog scenes.)"""
    keys = {raster.shade_key(RasterState(depth_test=True, fog=m, fog_params=(0.0,) * 7)) for m in (1, 2, 3)}
    assert len(keys) == 1
    (fogged,) = keys
    plain = raster.shade_key(RasterState(depth_test=True))
    assert fogged != plain
    assert raster._shade_kernel(*plain, raster.SMOOTH_POINT) is raster._shade_kernel(*plain, raster.SMOOTH_LINE)
    assert raster._shade_kernel(*plain, raster.SMOOTH_POINT) is not raster._shade_kernel(*plain)
