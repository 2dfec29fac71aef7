"""Smoke test of the benchmark machinery (conformance/bench.py): a tiny scene, 1-2 frames.

No timing is asserted, ever: only that the runs happen and the JSON, Markdown and plots
are written.
"""
import json

import pytest

from conformance import bench, bench_scenes


def test_fit_slopes():
    f = bench.fit([1, 2, 4, 8], [1.5, 2.5, 4.5, 8.5], "triangles")
    assert f["linear_ms_per_unit"] == pytest.approx(1.0)
    assert f["linear_r2"] == pytest.approx(1.0)
    assert 0.5 < f["loglog_exponent_upper_half"] <= 1.0
    assert "loglog_exponent" not in bench.fit([0, 1, 2], [1.0, 2.0, 3.0], "lights")


def test_scenes_registered():
    for name in ("lightmaterial", "eight_lights", "teapot_list", "mesh_1m", "fill_depth",
                 "fill_blend", "lines_points", "many_objects", "flat_unlit"):
        assert bench_scenes.SCENES[name].quick
    assert {"triangles", "pixels", "lights"} <= set(bench_scenes.SCALING)


def test_bench_smoke(tmp_path, monkeypatch):
    # a two-point triangle curve on a small window (the points are computed in this process)
    monkeypatch.setattr(bench_scenes, "SCALING",
                        {"triangles": ("mesh_1m", "n_triangles", [64, 256], [64, 256],
                                       "triangles")})
    monkeypatch.setattr(bench_scenes, "SCALING_SIZES", {"triangles": (32, 32)})
    rc = bench.main(["--quick", "--scenes", "tiny", "--frames", "1", "--no-cold",
                     "--backends", "pyfixedgl-mesa", "pyfixedgl-exact", "llvmpipe",
                     "--out", str(tmp_path)])
    assert rc == 0
    report = json.loads((tmp_path / "bench.json").read_text())
    ours = report["scenes"]["tiny"]["pyfixedgl-mesa"]
    assert ours["warm_frames"] == 1 and ours["warm_median_ms"] > 0
    assert ours["vs_exact"]["pct_exact"] >= 0
    if "llvmpipe" in report["scenes"]["tiny"]:          # Mesa may be missing: then an error
        assert "vs_llvmpipe" in ours
    else:
        assert report["errors"]
    assert "pair_us" in report["micro"]["pyfixedgl-mesa"]
    assert len(report["scaling"]["triangles"]["curves"]["pyfixedgl-mesa"]["points"]) == 2
    md = (tmp_path / "bench.md").read_text()
    assert "| tiny | pyfixedgl-mesa |" in md and "## Done when" in md
    for png in report["plots"]:
        assert (tmp_path / png).stat().st_size > 0


def test_runner_cold_start_is_timed_to_the_first_png(tmp_path):
    """The cold-start figure of the issue is the runner's own: spawn -> frame_0000.png."""
    r = bench._time_runner(None, str(tmp_path))
    assert "error" not in r, r.get("error")
    assert 0 < r["spawn_to_first_png_s"] <= r["process_wall_s"]
