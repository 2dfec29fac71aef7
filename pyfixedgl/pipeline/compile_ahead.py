"""The rasteriser's kernels compiled in a second process while this one compiles the
vertex stage: a shorter first frame when Numba's disk cache is empty.

With an empty cache, a lecture program's first frame waits on three large compilations
one after another: the vertex kernel, triangle setup and the per-pixel kernel (about 9,
7 and 9 s on the benchmark machine).  Numba compiles on one core.  At the first draw the
keys of all three are known, so when the vertex kernel is about to be compiled and the
raster kernels for the draw's raster state are not on disk either, a child process
draws two triangles with that raster state into a scratch framebuffer, which compiles
them into the same disk cache on the other core.  Before its first triangle setup the
rasteriser waits for the child, and Numba then loads the kernels from disk.

Pixels are unaffected: these are the same kernels, compiled in another process.
``PYFIXEDGL_COMPILE_AHEAD=0`` turns it off.  When the cache is warm nothing is started:
the check reads Numba's cache index, and any doubt (a Numba without that index, no
cache) counts as warm, which is how things were before this module.
"""
import os
import pickle
import subprocess
import sys

_jobs = {}     # shade-kernel key -> the child compiling it (None: nothing to wait for)


class _NoCodegen:
    """Stands in for the code generator: only the function's own hashes are compared."""
    @staticmethod
    def magic_tuple():
        return None


def on_disk(dispatcher):
    """Does Numba's disk cache hold a compiled overload of ``dispatcher`` (for a closure,
    of this closure's values)?  Reads Numba's cache index (numba/core/caching.py: the
    third part of an index key hashes the bytecode and the closure's cell values)."""
    try:
        cache = dispatcher._cache
        mine = cache._index_key(None, _NoCodegen)[2]
        return any(k[2] == mine for k in cache._cache_file._load_index())
    except Exception:                                           # noqa: BLE001
        return True


def enabled():
    return os.environ.get("PYFIXEDGL_COMPILE_AHEAD", "1") != "0"


def start(rs):
    """A draw's vertex kernel is about to be compiled: have a child compile the triangle
    kernels for raster state ``rs`` if they are not on disk."""
    from . import raster
    key = raster.shade_key(rs)
    if key in _jobs:
        return
    _jobs[key] = None
    if all(on_disk(k) for k in (raster.setup_triangle_range, raster._shade_kernel(*key))):
        return
    try:
        child = subprocess.Popen(
            [sys.executable, "-c", "import sys; from pyfixedgl.pipeline import compile_ahead; "
                                   "compile_ahead._child(sys.stdin.buffer.read())"],
            stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        child.stdin.write(pickle.dumps(rs))
        child.stdin.close()
    except OSError:
        return                    # no second process: this one compiles, as before
    _jobs[key] = child


def wait(rs):
    """Before the first triangle setup for ``rs``: let the child finish its compilation."""
    from . import raster
    key = raster.shade_key(rs)
    child = _jobs.get(key)
    if child is None:
        return
    _jobs[key] = None
    try:
        child.wait(timeout=300)
    except subprocess.TimeoutExpired:
        child.kill()              # this process compiles them itself, as without the child


def _child(data):
    import numpy as np

    from ..framebuffer import Framebuffer
    from . import raster
    rs = pickle.loads(data)
    fb = Framebuffer(8, 8)
    # two triangles covering the window, one of each winding, so that one survives culling
    win = np.array([[0, 0, 0.5, 1], [8, 0, 0.5, 1], [0, 8, 0.5, 1], [8, 8, 0.5, 1]], np.float32)
    # 8 attributes a vertex (colours, fog coordinate), and the texture coordinates s, t, q
    # (and r for a cube map) when textured (pipeline/draw.py _Stream.colors)
    tex = getattr(rs, "texture", None)
    col = np.full((4, 8 + (tex.ncoords if tex is not None else 0)), 0.5, np.float32)
    tris = np.array([[0, 1, 2], [1, 2, 3]], np.int32)
    raster.draw_triangles(fb, rs, win, col, None, tris)
    fb.flush()
