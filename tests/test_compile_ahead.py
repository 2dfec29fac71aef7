"""pipeline/compile_ahead.py: with an empty kernel cache the triangle kernels of the first
draw are compiled by a child process while this one compiles the vertex kernel."""
import json
import os
import subprocess
import sys

SCRIPT = r'''
import json
import pyfixedgl
from pyfixedgl import GL as gl
from pyfixedgl.pipeline import compile_ahead, raster
ctx = pyfixedgl.Context(32, 32)
gl.glEnable(gl.GL_DEPTH_TEST)
gl.glShadeModel(gl.GL_SMOOTH)
gl.glBegin(gl.GL_TRIANGLES)
gl.glColor3f(1, 0, 0); gl.glVertex2f(-1, -1)
gl.glColor3f(0, 1, 0); gl.glVertex2f(1, -1)
gl.glColor3f(0, 0, 1); gl.glVertex2f(0, 1)
gl.glEnd()
px = ctx.pixels()
keys = list(compile_ahead._jobs)
kernels = [raster._shade_kernel(*k) for k in keys] + [raster.setup_triangle_range]
print(json.dumps({"keys": len(keys),
                  "hits": [sum(k.stats.cache_hits.values()) for k in kernels],
                  "misses": [sum(k.stats.cache_misses.values()) for k in kernels],
                  "on_disk": [compile_ahead.on_disk(k) for k in kernels],
                  "drawn": int((px[..., :3] > 0).any(axis=-1).sum())}))
'''


def _run(cache_dir, **env):
    proc = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True, timeout=600,
                          env=dict(os.environ, NUMBA_CACHE_DIR=str(cache_dir),
                                   **{"PYFIXEDGL_COMPILE_AHEAD": "1", **env}))
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout.splitlines()[-1])


def test_child_compiles_the_triangle_kernels_into_an_empty_cache(tmp_path):
    first = _run(tmp_path)
    # one raster state, and both of its kernels were loaded from the disk cache, never
    # compiled here: the child put them there
    assert first["keys"] == 1
    assert first["misses"] == [0, 0] and all(h >= 1 for h in first["hits"]), first
    assert first["drawn"] > 100
    # a warm cache: the vertex kernel is on disk, so no child is started; the same pixels
    again = _run(tmp_path)
    assert again["keys"] == 0 and again["misses"] == [0] and again["on_disk"] == [True]
    assert again["drawn"] == first["drawn"]


def test_turned_off_nothing_is_started(tmp_path):
    out = _run(tmp_path, PYFIXEDGL_COMPILE_AHEAD="0")
    assert out["keys"] == 0 and out["drawn"] > 100
