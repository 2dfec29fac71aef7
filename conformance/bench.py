"""Benchmark: pyfixedgl (each mode) against PyOpenGL + OSMesa (llvmpipe, softpipe).

    python -m conformance.bench            # the full set (several minutes)
    python -m conformance.bench --quick    # the quick set (about a minute)
    python -m conformance.bench --scenes lightmaterial teapot_list --backends pyfixedgl-mesa llvmpipe

Every renderer runs in its own subprocess, one after the other (never two timed processes
at once): pyfixedgl with ``pyfixedgl.Context(w, h, mode)``, Mesa through PyOpenGL with
``PYOPENGL_PLATFORM=osmesa`` (and ``GALLIUM_DRIVER=softpipe`` for softpipe), the context
made by ``conformance.mesa._make_current``.  The scenes are ``conformance.bench_scenes``:
``draw(gl, glu, glut)`` functions, the same code on every renderer.

Per scene and renderer (a fresh process per scene in the full set; one process per renderer
in the quick set, so its first-frame figures are "first frame of that scene in the process"):
- warm frame time: the median of the frames after the first (``draw`` + ``glFinish``), run
  until both a minimum number of frames and a minimum time are reached; in the full set
  pyfixedgl mesa and llvmpipe run in three alternating rounds of a third of that time each,
  their figures over all three rounds' frames (run_scenes: this machine's speed swings);
- first frame: in a fresh process with the Numba cache warm (default cache) and with an empty
  one (``NUMBA_CACHE_DIR`` a new temporary directory), also from process start to first PNG;
- peak memory (``ru_maxrss`` of the process);
- error of the last frame against llvmpipe and against pyfixedgl ``exact`` (``compare.py``:
  % exact pixels, max LSB, mean absolute difference).
Then a micro-benchmark (a glNormal3f + glVertex3f pair inside glBegin/glEnd, in us) and
scaling runs (time against triangles, pixels, lights, with fitted slopes).

Output in ``conformance/bench-results/`` (``bench-results/quick/`` for --quick; or ``--out``): ``bench.json``, ``bench.md`` and PNG
plots (matplotlib is not required: the plots are drawn with Pillow).  Progress goes to stderr.
"""
import argparse
import json
import math
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time
import traceback
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
OUT = Path(__file__).resolve().parent / "bench-results"
PYFIXEDGL_MODES = ("mesa", "exact", "fast")
BACKENDS = tuple(f"pyfixedgl-{m}" for m in PYFIXEDGL_MODES) + ("llvmpipe", "softpipe")
REFERENCE = "llvmpipe"
EXACT = "pyfixedgl-exact"
OURS = "pyfixedgl-mesa"

# frames: (min warm frames, min warm seconds, max warm frames); rounds: the goals' pair
# (pyfixedgl mesa, llvmpipe) runs in this many rounds, alternating (run_scenes)
FULL = dict(frames=(5, 1.5, 300), scaling_frames=(3, 0.4, 50), micro=(30_000, 9), rounds=3)
QUICK = dict(frames=(3, 0.3, 60), scaling_frames=(2, 0.15, 20), micro=(20_000, 5), rounds=1)


def log(msg):
    print(msg, file=sys.stderr, flush=True)


# =========================================================================== worker side
class _BoundShapes:
    """``pyfixedgl.GLUT.shapes`` with ``gl=`` fixed: freeglut's geometry through any GL."""

    def __init__(self, gl_module):
        from pyfixedgl.GLUT import shapes
        self._shapes, self._gl = shapes, gl_module

    def __getattr__(self, name):
        func = getattr(self._shapes, name)
        gl = self._gl

        def bound(*args, **kw):
            kw.setdefault("gl", gl)
            return func(*args, **kw)
        setattr(self, name, bound)
        return bound


class _Renderer:
    """A context of one backend: ``new(w, h)`` -> (gl, glu, glut); finish(); image()."""

    def __init__(self, backend):
        self.backend = backend
        if backend.startswith("pyfixedgl-"):
            import pyfixedgl
            import pyfixedgl.GL as GL
            import pyfixedgl.GLU as GLU
            self._pyfixedgl, self.GL, self.GLU = pyfixedgl, GL, GLU
            self.mode = backend.split("-", 1)[1]
        else:
            assert os.environ.get("PYOPENGL_PLATFORM") == "osmesa"
            from OpenGL import GL, GLU, arrays, osmesa
            import OpenGL
            self.GL, self.GLU, self._arrays, self._osmesa = GL, GLU, arrays, osmesa
            self._ctx = None
            self.error_checking = bool(OpenGL.ERROR_CHECKING)
        self.glut = _BoundShapes(self.GL)

    def new(self, width, height):
        from conformance.scenes import GLNamespace
        if hasattr(self, "_pyfixedgl"):
            self.version = f"pyfixedgl {self._pyfixedgl.__version__} mode={self.mode}"
        self.width, self.height = width, height
        if self.backend.startswith("pyfixedgl-"):
            self.ctx = self._pyfixedgl.Context(width, height, mode=self.mode)
        else:
            from conformance.mesa import _make_current
            self.close()
            self._ctx, self._buf = _make_current(self._osmesa, self._arrays, self.GL,
                                                 width, height)
            self.version = (f"{self.GL.glGetString(self.GL.GL_RENDERER).decode()} / "
                            f"{self.GL.glGetString(self.GL.GL_VERSION).decode()}")
        return GLNamespace(self.GL), self.GLU, self.glut

    def finish(self):
        self.GL.glFinish()

    def image(self):
        if self.backend.startswith("pyfixedgl-"):
            return np.asarray(self.ctx.pixels(), np.uint8)
        GL = self.GL
        data = GL.glReadPixels(0, 0, self.width, self.height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        return np.frombuffer(data, np.uint8).reshape(self.height, self.width, 4)[::-1].copy()

    def close(self):
        if getattr(self, "_ctx", None) is not None:
            self._osmesa.OSMesaDestroyContext(self._ctx)
            self._ctx = None


def _peak_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _run_scene(renderer, run, frames, spawn_time, image_path=None, png_path=None):
    from conformance import bench_scenes
    sc = bench_scenes.SCENES[run["scene"]]
    width, height = run.get("width", sc.width), run.get("height", sc.height)
    params = dict(sc.params, **run.get("params", {}))
    draw = sc.factory(width, height, **params)
    res = {"scene": sc.name, "width": width, "height": height, "params": params}
    t = time.perf_counter()
    gl, glu, glut = renderer.new(width, height)
    draw(gl, glu, glut)
    renderer.finish()
    res["first_frame_s"] = time.perf_counter() - t
    res["spawn_to_first_frame_s"] = time.time() - spawn_time
    if png_path:
        from PIL import Image
        Image.fromarray(renderer.image(), "RGBA").save(png_path)
        res["spawn_to_first_png_s"] = time.time() - spawn_time
    min_frames, min_time, max_frames = frames
    times = []
    start = time.perf_counter()
    while len(times) < max_frames and (len(times) < min_frames
                                       or time.perf_counter() - start < min_time):
        t = time.perf_counter()
        draw(gl, glu, glut)
        renderer.finish()
        times.append(time.perf_counter() - t)
    if times:
        res["warm_times_ms"] = [1e3 * t for t in times]
        res.update(_warm_stats(res["warm_times_ms"]))
    if image_path:
        np.savez(image_path, image=renderer.image(), background=gl.background())
    res["peak_rss_mb"] = _peak_mb()
    return res


def _warm_stats(times_ms):
    return dict(warm_median_ms=float(np.median(times_ms)), warm_min_ms=float(np.min(times_ms)),
                warm_mean_ms=float(np.mean(times_ms)), warm_frames=len(times_ms))


def _micro(renderer, n_pairs, repeats):
    """us per glNormal3f + glVertex3f pair inside glBegin(GL_TRIANGLES)/glEnd."""
    gl, _glu, _glut = renderer.new(64, 64)
    GL = renderer.GL
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    tri = [(0.0, 0.0, 1.0, 0.0, 0.0, 0.0), (0.0, 0.6, 0.8, 0.01, 0.0, 0.0),
           (0.6, 0.0, 0.8, 0.0, 0.01, 0.0)]
    data = [tri[i % 3] for i in range(n_pairs - n_pairs % 3)]
    begin, end, normal, vertex = GL.glBegin, GL.glEnd, GL.glNormal3f, GL.glVertex3f
    loop, total, empty = [], [], []
    for _ in range(repeats):
        t0 = time.perf_counter()
        begin(GL.GL_TRIANGLES)
        t1 = time.perf_counter()
        for nx, ny, nz, x, y, z in data:
            normal(nx, ny, nz)
            vertex(x, y, z)
        t2 = time.perf_counter()
        end()
        GL.glFinish()
        t3 = time.perf_counter()
        for nx, ny, nz, x, y, z in data:
            pass
        t4 = time.perf_counter()
        loop.append((t2 - t1) / len(data))
        total.append((t3 - t0) / len(data))
        empty.append((t4 - t3) / len(data))
    us = lambda v: 1e6 * float(np.median(v))          # noqa: E731
    out = {"pairs": len(data), "repeats": repeats, "pair_us": us(loop),
           "pair_us_incl_end_finish": us(total), "empty_loop_us": us(empty),
           "pair_us_minus_loop": us(loop) - us(empty), "pair_us_best": 1e6 * min(loop)}
    out.update(_dlist_vs_immediate(GL))
    return out


def _dlist_vs_immediate(GL, n=40, calls=100):
    """The same lit sphere (n quad strips of 2(n+1) vertices) drawn ``calls`` times in
    immediate mode and as ``calls`` glCallList of one display list: time of each, in ms."""
    th = np.linspace(0.0, np.pi, n + 1)
    ph = np.linspace(0.0, 2 * np.pi, n + 1)
    strips = [[(float(np.sin(t) * np.cos(p)), float(np.sin(t) * np.sin(p)), float(np.cos(t)))
               for p in ph for t in (th[i], th[i + 1])] for i in range(n)]

    def geometry():
        for strip in strips:
            GL.glBegin(GL.GL_QUAD_STRIP)
            for x, y, z in strip:
                GL.glNormal3f(x, y, z)
                GL.glVertex3f(0.3 * x, 0.3 * y, 0.3 * z)
            GL.glEnd()
    geometry()
    GL.glFinish()
    t0 = time.perf_counter()
    for _ in range(calls):
        geometry()
    GL.glFinish()
    t1 = time.perf_counter()
    lst = GL.glGenLists(1)
    GL.glNewList(lst, GL.GL_COMPILE)
    geometry()
    GL.glEndList()
    GL.glCallList(lst)
    GL.glFinish()
    t2 = time.perf_counter()
    for _ in range(calls):
        GL.glCallList(lst)
    GL.glFinish()
    t3 = time.perf_counter()
    return {"immediate_x100_ms": 1e3 * (t1 - t0), "dlist_x100_ms": 1e3 * (t3 - t2),
            "dlist_ratio": (t3 - t2) / (t1 - t0)}


def worker(spec_path):
    """Run the spec's runs in this process; a run's "backend" may name another pyfixedgl
    mode than the process's (the quick set draws every mode in one process)."""
    spec = json.loads(Path(spec_path).read_text())
    spawn_time = spec["spawn_time"]
    out = {"backend": spec["backend"], "results": [], "errors": [], "versions": {}}
    renderers = {}
    for run in spec["runs"]:
        backend = run.get("backend", spec["backend"])
        try:
            if backend not in renderers:
                t = time.perf_counter()
                renderers[backend] = _Renderer(backend)
                out.setdefault("import_s", time.perf_counter() - t)
            renderer = renderers[backend]
        except Exception as exc:                                 # noqa: BLE001
            out["unavailable"] = f"{type(exc).__name__}: {exc}"
            break
        try:
            if run.get("micro"):
                res = _micro(renderer, *run["micro"])
            else:
                res = _run_scene(renderer, run, tuple(run["frames"]), spawn_time,
                                 run.get("image"), run.get("png"))
            res["tag"], res["backend"] = run.get("tag"), backend
            res["version"] = getattr(renderer, "version", "")
            if getattr(renderer, "error_checking", None) is not None:
                res["pyopengl_error_checking"] = renderer.error_checking
            out["results"].append(res)
        except Exception:                                        # noqa: BLE001
            out["errors"].append({"tag": run.get("tag"), "scene": run.get("scene"),
                                  "backend": backend, "trace": traceback.format_exc()})
    out["peak_rss_mb"] = _peak_mb()
    for r in renderers.values():
        r.close()
    Path(spec["out"]).write_text(json.dumps(out))
    return 0


# =========================================================================== parent side
def _env(backend, numba_cache=None):
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    env.pop("GALLIUM_DRIVER", None)
    # a user's Python keeps compiled bytecode: so do the timed processes (a sandbox
    # that forbids it would add half a second of recompiling sources to every start)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    if backend in ("llvmpipe", "softpipe"):
        env["PYOPENGL_PLATFORM"] = "osmesa"
        if backend == "softpipe":
            env["GALLIUM_DRIVER"] = "softpipe"
    if numba_cache:
        env["NUMBA_CACHE_DIR"] = numba_cache
    return env


def spawn(backend, runs, numba_cache=None, timeout=1800):
    """Run ``runs`` in one fresh subprocess of ``backend``; the worker's result dict."""
    with tempfile.TemporaryDirectory(prefix="bench-") as tmp:
        spec = {"backend": backend, "runs": runs, "out": str(Path(tmp) / "out.json")}
        path = Path(tmp) / "spec.json"
        spec["spawn_time"] = time.time()
        path.write_text(json.dumps(spec))
        cmd = [sys.executable, "-m", "conformance.bench", "--worker", str(path)]
        try:
            proc = subprocess.run(cmd, env=_env(backend, numba_cache), cwd=ROOT,
                                  capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return {"backend": backend, "results": [], "errors": [],
                    "failed": f"timed out after {timeout} s"}
        if not Path(spec["out"]).exists():
            return {"backend": backend, "results": [], "errors": [],
                    "failed": f"exit {proc.returncode}: {proc.stderr[-2000:]}"}
        res = json.loads(Path(spec["out"]).read_text())
        res["wall_s"] = time.time() - spec["spawn_time"]
        return res


def _cmp_dict(ref, cand):
    from conformance.compare import compare
    c = compare(ref[0], cand[0], ref[1])
    return {"pct_exact": c.pct_exact, "max_lsb": c.max_diff, "mean_abs": c.mean_abs,
            "pct_over_1": c.pct_over_1, "coverage_diff": c.coverage_diff}


def _load_image(path):
    try:
        with np.load(path) as f:
            return f["image"], f["background"]
    except (OSError, KeyError, ValueError):
        return None


def _progress(i, n, t0, what):
    el = time.time() - t0
    log(f"[{i}/{n} {el:6.1f}s] {what}")


def _describe(res):
    if res is None:
        return "failed"
    s = f"warm {res.get('warm_median_ms', float('nan')):8.2f} ms ({res.get('warm_frames', 0)} fr)"
    return s + f", first {res['first_frame_s']:.2f} s, peak {res['peak_rss_mb']:.0f} MB"


def run_scenes(names, backends, frames, shared, img_dir, steps, rounds=1):
    """{scene: {backend: result}} plus errors; images in ``img_dir``.

    With ``rounds`` > 1 (fresh processes only) pyfixedgl mesa and llvmpipe -- the pair the
    goals compare -- each run ``rounds`` times per scene, alternating (mesa, llvmpipe,
    llvmpipe, mesa, ...), each for 1/rounds of the minimum time, and their warm figures
    are over all their rounds' frames together: these machines' speed swings by up to 3x
    within minutes, and one renderer timed after the other could land on different phases
    (each round's median is kept in ``round_medians_ms``).  The other renderers run once."""
    from conformance import bench_scenes
    out = {n: {} for n in names}
    errors = []
    order = [b for b in backends if b == OURS] + [b for b in backends if b != OURS]
    if shared:          # one process per renderer (all pyfixedgl modes in one), every scene
        groups = {}
        for b in order:
            groups.setdefault("pyfixedgl" if b.startswith("pyfixedgl-") else b, []).append(b)
        for group, members in groups.items():
            runs = [dict(scene=n, frames=frames, tag=n, backend=b,
                         image=str(img_dir / f"{n}.{b}.npz")) for n in names for b in members]
            steps.tick(f"{', '.join(members)}: {len(names)} scenes in one process")
            _collect(spawn(members[0], runs), out, errors)
            for n in names:
                for b in members:
                    log(f"      {n:20s} {b:16s} {_describe(out[n].get(b))}")
    else:               # a fresh process per scene and renderer, scene-major
        paired = (OURS, REFERENCE) if rounds > 1 and {OURS, REFERENCE} <= set(backends) else ()
        part = (frames[0], frames[1] / rounds, frames[2])
        for n in names:
            runs = [(b, 0) for b in order if b not in paired]
            for k in range(rounds if paired else 0):
                runs += [(b, k) for b in (paired if k % 2 == 0 else paired[::-1])]
            for b, k in runs:
                steps.tick(f"{n} on {b}" + (f" (round {k + 1} of {rounds})" if b in paired else ""))
                single = {}
                _collect(spawn(b, [dict(scene=n, frames=part if b in paired else frames, tag=n,
                                        image=str(img_dir / f"{n}.{b}.npz") if k == 0 else None)]),
                         single, errors)
                r = single.get(n, {}).get(b)
                if r is not None:
                    _merge_round(out[n], b, r)
                log(f"      {_describe(r)}")
    for n in names:
        imgs = {b: _load_image(img_dir / f"{n}.{b}.npz") for b in backends}
        sc = bench_scenes.SCENES[n]
        for b, r in out[n].items():
            r["triangles"] = sc.triangles(r["params"]) if sc.triangles else None
            for ref_name, key in ((REFERENCE, "vs_llvmpipe"), (EXACT, "vs_exact")):
                if imgs.get(ref_name) is not None and imgs.get(b) is not None:
                    r[key] = _cmp_dict(imgs[ref_name], imgs[b])
    return out, errors


def _merge_round(results, backend, r):
    """Add round ``r`` of ``backend`` to ``results``: the first round's result keeps its
    first-frame and memory figures; the warm ones become those of all rounds' frames."""
    first = results.get(backend)
    if first is None:
        r["round_medians_ms"] = [r.get("warm_median_ms")]
        results[backend] = r
        return
    first["round_medians_ms"].append(r.get("warm_median_ms"))
    first["warm_times_ms"] = first.get("warm_times_ms", []) + r.get("warm_times_ms", [])
    if first["warm_times_ms"]:
        first.update(_warm_stats(first["warm_times_ms"]))
    first["peak_rss_mb"] = max(first.get("peak_rss_mb", 0), r.get("peak_rss_mb", 0))


def _collect(res, out, errors):
    if res.get("unavailable") or res.get("failed"):
        errors.append({"backend": res["backend"],
                       "error": res.get("unavailable") or res["failed"]})
        log(f"      ERROR {res['backend']}: {errors[-1]['error'][-400:]}")
    for r in res["results"]:
        r["import_s"] = res.get("import_s")
        if len(res["results"]) == 1:
            r["process_wall_s"] = res.get("wall_s")
        out.setdefault(r["tag"], {})[r["backend"]] = r
    for e in res["errors"]:
        errors.append(e)
        log(f"      ERROR {e['backend']} {e.get('scene')}: {_error_summary(e['trace'])}")


def run_cold(names, steps, tmp_root):
    """First frame of pyfixedgl mesa in a fresh process: warm cache (after an untimed priming
    process), then an empty one."""
    out = {}
    for n in names:
        rec = {}
        # prime: a fresh process draws the scene once, so the warm-cache run below finds
        # every kernel it needs in the cache even if pyfixedgl's sources changed meanwhile
        spawn(OURS, [dict(scene=n, frames=(0, 0.0, 0), tag=n)])
        for label in ("warm_cache", "empty_cache"):
            steps.tick(f"cold start {n} ({label.replace('_', ' ')})")
            cache = tempfile.mkdtemp(prefix="numba-empty-", dir=tmp_root) \
                if label == "empty_cache" else None
            png = str(Path(tmp_root) / f"{n}.{label}.png")
            res = spawn(OURS, [dict(scene=n, frames=(0, 0.0, 0), tag=n, png=png)],
                        numba_cache=cache)
            if res.get("results"):
                r = res["results"][0]
                rec[label] = {"import_s": res.get("import_s"),
                              "first_frame_s": r["first_frame_s"],
                              "spawn_to_first_frame_s": r["spawn_to_first_frame_s"],
                              "spawn_to_first_png_s": r.get("spawn_to_first_png_s"),
                              "process_wall_s": res.get("wall_s")}
                log(f"      first frame {r['first_frame_s']:.2f} s, process start -> PNG "
                    f"{r.get('spawn_to_first_png_s', float('nan')):.2f} s")
            else:
                rec[label] = {"error": res.get("failed") or str(res.get("errors"))[-2000:]}
                log(f"      failed: {rec[label]['error'][-300:]}")
        out[n] = rec
    if "lightmaterial" in names:
        out["runner:demos/lightmaterial.py"] = run_cold_runner(steps, tmp_root)
    return out


RUNNER_DEMO = ROOT / "demos" / "lightmaterial.py"


def _time_runner(numba_cache, tmp_root):
    """``python -m pyfixedgl run --out DIR demos/lightmaterial.py`` in a fresh process:
    seconds from the spawn to the first PNG's last write, and to the process's exit."""
    out = Path(tempfile.mkdtemp(prefix="run-", dir=tmp_root))
    t = time.time()
    cmd = [sys.executable, "-m", "pyfixedgl", "run", "--out", str(out), str(RUNNER_DEMO)]
    try:
        proc = subprocess.run(cmd, env=_env(OURS, numba_cache), cwd=ROOT, capture_output=True,
                              text=True, timeout=1800)
    except subprocess.TimeoutExpired:
        return {"error": "timed out"}
    png = out / "frame_0000.png"
    if proc.returncode != 0 or not png.exists():
        return {"error": f"exit {proc.returncode}: {proc.stderr[-2000:]}"}
    return {"spawn_to_first_png_s": png.stat().st_mtime - t, "process_wall_s": time.time() - t}


def run_cold_runner(steps, tmp_root):
    """The issue's cold-start figure itself: the runner on the lightmaterial demo, with a
    warm kernel cache (after an untimed priming run) and with an empty one."""
    _time_runner(None, tmp_root)          # prime the default cache for this demo
    rec = {}
    for label in ("warm_cache", "empty_cache"):
        steps.tick(f"cold start: python -m pyfixedgl run demos/lightmaterial.py ({label.replace('_', ' ')})")
        cache = tempfile.mkdtemp(prefix="numba-empty-", dir=tmp_root) if label == "empty_cache" else None
        rec[label] = r = _time_runner(cache, tmp_root)
        log(f"      process start -> PNG {r.get('spawn_to_first_png_s', float('nan')):.2f} s"
            if "error" not in r else f"      failed: {r['error'][-300:]}")
    return rec


def run_micro(backends, n_pairs, repeats, steps):
    out = {}
    for b in backends:
        steps.tick(f"micro-benchmark on {b}")
        res = spawn(b, [dict(micro=(n_pairs, repeats), tag="micro")])
        if res.get("results"):
            out[b] = res["results"][0]
            log(f"      {out[b]['pair_us']:.3f} us per glNormal3f+glVertex3f pair "
                f"({out[b]['pair_us_incl_end_finish']:.3f} us with glEnd+glFinish)")
        else:
            out[b] = {"error": res.get("failed") or res.get("unavailable") or str(res["errors"])}
    return out


def fit(xs, ys, kind):
    """Slopes of a scaling curve.

    - linear least squares t = a + b*x, with R^2;
    - for triangles and pixels also the log-log exponent (over all points and over the
      upper half), and ``power_exponent``: the k of the best fit t = a + b*x**k (k on a
      0.3..2 grid, a and b by least squares), i.e. the growth once the fixed cost a is
      taken out (1 = linear).
    """
    x, y = np.asarray(xs, float), np.asarray(ys, float)
    ok = np.isfinite(y) & (y > 0)
    x, y = x[ok], y[ok]
    if len(x) < 2:
        return {}
    b, a = np.polyfit(x, y, 1)
    pred = a + b * x
    ss = float(np.sum((y - y.mean()) ** 2))
    r2 = 1.0 - float(np.sum((y - pred) ** 2)) / ss if ss > 0 else 1.0
    res = {"linear_ms_per_unit": float(b), "linear_intercept_ms": float(a), "linear_r2": r2}
    if kind != "lights" and np.all(x > 0):
        res["loglog_exponent"] = float(np.polyfit(np.log(x), np.log(y), 1)[0])
        top = slice(len(x) // 2, None)          # upper half: where fixed costs no longer rule
        if len(x[top]) >= 2:
            res["loglog_exponent_upper_half"] = float(
                np.polyfit(np.log(x[top]), np.log(y[top]), 1)[0])
        if len(x) >= 3:
            xn = x / x.max()
            best = None
            for k in np.arange(0.3, 2.0001, 0.01):
                A = np.stack([np.ones_like(xn), xn ** k], 1)
                coef, *_ = np.linalg.lstsq(A, y, rcond=None)
                err = float(np.sum((A @ coef - y) ** 2))
                if best is None or err < best[0]:
                    best = (err, float(k))
            res["power_exponent"] = best[1]
    return res


def run_scaling(kinds, backends, quick, frames, steps):
    from conformance import bench_scenes as bs
    out = {}
    for kind in kinds:
        scene, param, full_vals, quick_vals, label = bs.SCALING[kind]
        values = quick_vals if quick else full_vals
        curves = {}
        for b in backends:
            steps.tick(f"scaling {kind} on {b}: {values}")
            runs = []
            for v in values:
                name, w, h, params = bs.scaling_run(kind, v)
                runs.append(dict(scene=name, width=w, height=h, params=params,
                                 frames=frames, tag=str(v)))
            res = spawn(b, runs)
            pts = []
            for v in values:
                r = next((r for r in res.get("results", []) if r["tag"] == str(v)), None)
                x = (v * v if param == "size" else
                     bs.SCENES[scene].triangles(r["params"]) if (r and kind == "triangles")
                     else v)
                pts.append([x, r.get("warm_median_ms") if r else None])
            curves[b] = {"points": pts, "fit": fit(*zip(*[(x, y if y is not None else np.nan)
                                                         for x, y in pts]), kind)}
            log("      " + ", ".join(f"{x:g}: {y:.2f} ms" if y else f"{x:g}: failed"
                                     for x, y in pts))
        out[kind] = {"scene": scene, "param": param, "x": label, "curves": curves}
    return out


def _git_state():
    """HEAD and whether pyfixedgl/ has uncommitted changes (read-only git calls)."""
    def git(*a):
        try:
            return subprocess.run(["git", *a], cwd=ROOT, capture_output=True, text=True,
                                  timeout=20).stdout
        except (OSError, subprocess.SubprocessError):
            return ""
    dirty = git("status", "--porcelain", "--", "pyfixedgl")
    return {"head": git("rev-parse", "--short", "HEAD").strip(),
            "pyfixedgl_dirty": [l[3:] for l in dirty.splitlines() if len(l) > 3]}


class _Steps:
    def __init__(self, total):
        self.i, self.total, self.t0 = 0, total, time.time()

    def tick(self, what):
        self.i += 1
        _progress(self.i, self.total, self.t0, what)


# =========================================================================== plots (Pillow)
_COLORS = {"pyfixedgl-mesa": (31, 119, 180), "pyfixedgl-exact": (44, 160, 44),
           "pyfixedgl-fast": (148, 103, 189), "llvmpipe": (214, 39, 40),
           "softpipe": (255, 127, 14)}


def _font(size=13):
    from PIL import ImageFont
    try:
        return ImageFont.load_default(size)
    except TypeError:                                   # Pillow < 10.1
        return ImageFont.load_default()


def _nice_ticks(lo, hi, n=5):
    if hi <= lo:
        hi = lo + 1.0
    step = 10 ** math.floor(math.log10((hi - lo) / n))
    for m in (1, 2, 5, 10):
        if (hi - lo) / (step * m) <= n:
            step *= m
            break
    start = math.ceil(lo / step) * step
    return [start + i * step for i in range(int((hi - start) / step + 1e-9) + 1)]


def _fmt(v):
    if v == 0:
        return "0"
    a = abs(v)
    if a >= 1e6:
        return f"{v / 1e6:g}M"
    if a >= 1e3:
        return f"{v / 1e3:g}k"
    return f"{v:g}"


class Plot:
    """A minimal line/scatter plot on a Pillow image: log or linear axes, legend."""

    def __init__(self, draw, box, title, xlabel, ylabel, xlog=False, ylog=False,
                 legend="left"):
        self.d, self.box, self.legend = draw, box, legend
        self.title, self.xlabel, self.ylabel = title, xlabel, ylabel
        self.xlog, self.ylog = xlog, ylog
        self.series = []

    def add(self, name, xs, ys, color, line=True, label=None):
        pts = [(x, y) for x, y in zip(xs, ys) if y is not None and np.isfinite(y)
               and (not self.xlog or x > 0) and (not self.ylog or y > 0)]
        self.series.append((label or name, pts, color, line))

    def _range(self, vals, log_):
        vals = [v for v in vals if np.isfinite(v) and (v > 0 or not log_)]
        lo, hi = (min(vals), max(vals)) if vals else ((1.0, 10.0) if log_ else (0.0, 1.0))
        if log_:
            lo, hi = math.floor(math.log10(lo)), math.ceil(math.log10(hi))
            return (lo, hi if hi > lo else lo + 1)
        if lo == hi:
            lo, hi = lo - 1.0, hi + 1.0
        pad = 0.05 * (hi - lo)
        return (min(0.0, lo) if lo >= 0 and lo < 0.3 * hi else lo - pad, hi + pad)

    def render(self):
        d, (x0, y0, x1, y1) = self.d, self.box
        font, small = _font(14), _font(11)
        left, right, top, bottom = x0 + 62, x1 - 10, y0 + 26, y1 - 40
        xs = [p[0] for _, pts, _, _ in self.series for p in pts]
        ys = [p[1] for _, pts, _, _ in self.series for p in pts]
        xr, yr = self._range(xs, self.xlog), self._range(ys, self.ylog)

        def tx(v):
            v = math.log10(v) if self.xlog else v
            return left + (v - xr[0]) / (xr[1] - xr[0]) * (right - left)

        def ty(v):
            v = math.log10(v) if self.ylog else v
            return bottom - (v - yr[0]) / (yr[1] - yr[0]) * (bottom - top)

        d.rectangle([left, top, right, bottom], outline=(0, 0, 0), fill=(255, 255, 255))
        d.text(((x0 + x1) / 2, y0 + 4), self.title, fill=(0, 0, 0), font=font, anchor="ma")
        d.text(((left + right) / 2, y1 - 4), self.xlabel, fill=(0, 0, 0), font=small,
               anchor="md")
        d.text((x0 + 2, top - 14), self.ylabel, fill=(0, 0, 0), font=small)
        for axis, rng, log_ in (("x", xr, self.xlog), ("y", yr, self.ylog)):
            ticks = ([10.0 ** e for e in range(int(rng[0]), int(rng[1]) + 1)] if log_
                     else _nice_ticks(*rng))
            for t in ticks:
                if axis == "x":
                    px = tx(t)
                    d.line([px, top, px, bottom], fill=(225, 225, 225))
                    d.line([px, bottom, px, bottom + 4], fill=(0, 0, 0))
                    d.text((px, bottom + 6), _fmt(t), fill=(0, 0, 0), font=small, anchor="ma")
                else:
                    py = ty(t)
                    d.line([left, py, right, py], fill=(225, 225, 225))
                    d.line([left - 4, py, left, py], fill=(0, 0, 0))
                    d.text((left - 6, py), _fmt(t), fill=(0, 0, 0), font=small, anchor="rm")
        d.rectangle([left, top, right, bottom], outline=(0, 0, 0))
        for name, pts, color, line in self.series:
            pix = [(tx(x), ty(y)) for x, y in sorted(pts) if line] or \
                  [(tx(x), ty(y)) for x, y in pts]
            if line and len(pix) > 1:
                d.line(pix, fill=color, width=2)
            for px, py in pix:
                d.ellipse([px - 3.5, py - 3.5, px + 3.5, py + 3.5], fill=color)
        ly = top + 6
        lx = left + 8 if self.legend == "left" else right - 8 - max(
            [d.textlength(n, font=small) for n, *_ in self.series] + [0]) - 14
        for name, pts, color, line in self.series:
            d.rectangle([lx, ly + 2, lx + 10, ly + 12], fill=color)
            d.text((lx + 14, ly), name, fill=(0, 0, 0), font=small)
            ly += 15


def _canvas(n_panels, cols, pw=460, ph=330):
    from PIL import Image, ImageDraw
    rows = (n_panels + cols - 1) // cols
    img = Image.new("RGB", (cols * pw, rows * ph), (246, 246, 246))
    boxes = [((i % cols) * pw + 4, (i // cols) * ph + 4, (i % cols + 1) * pw - 4,
              (i // cols + 1) * ph - 4) for i in range(n_panels)]
    return img, ImageDraw.Draw(img), boxes


def plot_time_vs_error(scenes, path):
    names = list(scenes)
    img, draw, boxes = _canvas(len(names), 3)
    for name, box in zip(names, boxes):
        p = Plot(draw, box, name, "% pixels not exact vs llvmpipe", "warm ms", ylog=True,
                 legend="right")
        for b, r in scenes[name].items():
            err = r.get("vs_llvmpipe")
            if err is None or r.get("warm_median_ms") is None:
                continue
            p.add(b, [100.0 - err["pct_exact"]], [r["warm_median_ms"]], _COLORS.get(b, (0, 0, 0)),
                  line=False)
        p.render()
    img.save(path)


def plot_scaling(kind, data, path):
    from PIL import Image, ImageDraw
    img = Image.new("RGB", (720, 480), (246, 246, 246))
    draw = ImageDraw.Draw(img)
    log_ = kind != "lights"
    p = Plot(draw, (4, 4, 716, 476),
             f"frame time against {data['x']} ({data['scene']})",
             data["x"] + (" (log)" if log_ else ""), "warm ms" + (" (log)" if log_ else ""),
             xlog=log_, ylog=log_)
    for b, c in data["curves"].items():
        f = c["fit"]
        if log_:
            unit = "ns/tri" if kind == "triangles" else "ns/px"
            slope = (f"k {f.get('power_exponent', float('nan')):.2f}, "
                     f"{1e6 * f.get('linear_ms_per_unit', float('nan')):.3g} {unit}, "
                     f"R2 {f.get('linear_r2', float('nan')):.3f}")
        else:
            slope = (f"{f.get('linear_ms_per_unit', float('nan')):.3f} ms/light, "
                     f"R2 {f.get('linear_r2', float('nan')):.3f}")
        xs, ys = zip(*c["points"]) if c["points"] else ((), ())
        p.add(b, xs, ys, _COLORS.get(b, (0, 0, 0)), label=f"{b}: {slope}")
    p.render()
    img.save(path)


# =========================================================================== report
def _f(v, fmt="{:.2f}"):
    return "–" if v is None or (isinstance(v, float) and not np.isfinite(v)) else fmt.format(v)


def _err(e):
    if not e:
        return "–"
    return f"{e['pct_exact']:.2f} / {e['max_lsb']} / {e['mean_abs']:.3f}"


def goals(report):
    """The issue's 'done when' checks, each (text, value, passed or None)."""
    out = []
    from conformance import bench_scenes
    for name, rs in report["scenes"].items():
        ours, ref = rs.get(OURS, {}), rs.get(REFERENCE, {})
        if ours.get("warm_median_ms") and ref.get("warm_median_ms"):
            ratio = ours["warm_median_ms"] / ref["warm_median_ms"]
            ratio_min = ours["warm_min_ms"] / ref["warm_min_ms"]
            limit = 0.5 if bench_scenes.SCENES[name].immediate else 1.0
            out.append((f"{name}: mesa mode <= {limit}x llvmpipe (medians; fastest frames "
                        f"in brackets)", f"{ratio:.2f}x ({ratio_min:.2f}x)", ratio <= limit))
    m = report.get("micro", {}).get(OURS, {})
    if "pair_us" in m:
        out.append(("glNormal3f + glVertex3f pair <= 0.5 us", f"{m['pair_us']:.3f} us",
                    m["pair_us"] <= 0.5))
    cold = report.get("cold_start", {}).get("runner:demos/lightmaterial.py", {})
    for label, limit in (("warm_cache", 2.0), ("empty_cache", 30.0)):
        v = cold.get(label, {}).get("spawn_to_first_png_s")
        if v is not None:
            out.append((f"`python -m pyfixedgl run demos/lightmaterial.py`: process start -> "
                        f"first PNG, {label.replace('_', ' ')} <= {limit:g} s", f"{v:.2f} s", v <= limit))
    # "Linear" is: a straight line fits (R2) and the growth is no faster than linear (k).
    # k below 1 is not a flaw: the triangle curve draws one sphere in a fixed window, so
    # as its triangles multiply they shrink, and the per-row work (rows per triangle fall
    # as 1/sqrt(n)) grows like sqrt(n), the pixel work not at all.
    for kind in ("triangles", "pixels"):
        c = report.get("scaling", {}).get(kind, {}).get("curves", {}).get(OURS)
        if c and c["fit"]:
            k, r2 = c["fit"].get("power_exponent"), c["fit"].get("linear_r2")
            out.append((f"cost linear in {kind}: linear fit R2 >= 0.98, and t = a + b*x^k "
                        f"with k <= 1.15 (no faster than linear)", f"k {_f(k)}, R2 {_f(r2, '{:.3f}')}",
                        k is not None and k <= 1.15 and r2 >= 0.98))
    return out


def _error_summary(text):
    """The exception line of a traceback (and the line after it), without ANSI colours."""
    import re
    lines = [l.strip() for l in re.sub(r"\x1b\[[0-9;]*m", "", text).splitlines() if l.strip()]
    for i in range(len(lines) - 1, -1, -1):
        if re.match(r"^[\w.]*(Error|Exception)\b.*:", lines[i]):
            return " ".join(lines[i:i + 2])[:400].replace("|", "\\|")
    return (lines[-1] if lines else "?")[:400].replace("|", "\\|")


def _cpu_model():
    """The CPU's model name (/proc/cpuinfo), which with the vector width below explains
    fill-rate differences between machines."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "?"


def _vector_lanes():
    """Pixels per vector in pyfixedgl's span loop on this machine: 16 with AVX-512 (LLVM
    allowed 512-bit vectors, pyfixedgl/_vector_width.py), else 8.  Asked of a child so
    that this process need not import pyfixedgl."""
    try:
        out = subprocess.run([sys.executable, "-c", "from pyfixedgl import _vector_width as v; print(v.LANES)"],
                             capture_output=True, text=True, timeout=120)
        return int(out.stdout.split()[-1])
    except (OSError, ValueError, IndexError, subprocess.SubprocessError):
        return None


def markdown(report):
    meta = report["meta"]
    lines = [f"# pyfixedgl benchmark ({'quick' if meta['quick'] else 'full'} set)", "",
             f"{meta['date']}, {meta['machine']}, {meta['cpus']} CPUs"
             + (f" ({meta['cpu']}; {meta['vector_lanes']} pixels per vector in the shading kernel: "
                f"{'AVX-512' if meta['vector_lanes'] == 16 else 'no AVX-512'})" if meta.get("cpu") else "")
             + f", Python {meta['python']}, "
             f"load average {meta['load_start']} at start, {meta['load_end']} at end. "
             f"Commit {meta['git']['head']}"
             + (f" with uncommitted changes in {', '.join(meta['git']['pyfixedgl_dirty'])}"
                if meta["git"]["pyfixedgl_dirty"] else "") + ". "
             f"Mesa: {meta.get('mesa_version', 'not run')}. PyOpenGL error checking "
             f"{meta.get('pyopengl_error_checking', 'n/a')} (its default).", "",
             "Warm = median frame time (draw + glFinish) after the first frame"
             + (f" (pyfixedgl mesa and llvmpipe: over the frames of {meta['rounds']} alternating rounds, "
                "a fresh process each, mesa / llvmpipe / llvmpipe / mesa ...; each round's median in "
                "bench.json's round_medians_ms)" if meta.get("rounds", 1) > 1 else "")
             + ". First frame "
             + ("= that scene's first frame in a process shared by all scenes of the renderer "
                "(pyfixedgl mesa's first frame column comes from the cold-start runs where "
                "there are any)" if meta["shared_process"] else "= in a fresh process per scene")
             + "; *empty cache* = pyfixedgl mesa in a fresh process with an empty "
             "NUMBA_CACHE_DIR. Min = the fastest warm frame (less disturbed by other load on the machine). Errors are % exact pixels / max LSB / mean abs, of the last "
             "frame. × llvmpipe = warm time over llvmpipe's (median over median, and min over "
             "min).", "",
             "| scene | renderer | warm ms | min ms | fps | × llvmpipe | × llvmpipe (min) | "
             "first frame s | first frame s, empty cache | peak MB | vs llvmpipe | vs exact |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---|"]
    cold = report.get("cold_start", {})
    for name, rs in report["scenes"].items():
        ref = rs.get(REFERENCE, {}).get("warm_median_ms")
        ref_min = rs.get(REFERENCE, {}).get("warm_min_ms")
        for b in meta["backends"]:
            r = rs.get(b)
            if r is None:
                lines.append(f"| {name} | {b} | failed | | | | | | | | | |")
                continue
            w = r.get("warm_median_ms")
            empty = (cold.get(name, {}).get("empty_cache", {}).get("first_frame_s")
                     if b == OURS else None)
            first = r.get("first_frame_s")
            if b == OURS and cold.get(name, {}).get("warm_cache", {}).get("first_frame_s"):
                first = cold[name]["warm_cache"]["first_frame_s"]
            lines.append(
                f"| {name} | {b} | {_f(w)} | {_f(r.get('warm_min_ms'))} | "
                f"{_f(1e3 / w if w else None, '{:.1f}')} | "
                f"{_f(w / ref if w and ref else None)} | "
                f"{_f(r['warm_min_ms'] / ref_min if w and ref_min else None)} | "
                f"{_f(first)} | {_f(empty)} | "
                f"{_f(r.get('peak_rss_mb'), '{:.0f}')} | {_err(r.get('vs_llvmpipe'))} | "
                f"{_err(r.get('vs_exact'))} |")
    info = report.get("scene_info", {})
    if info:
        lines += ["", "Scenes (* = immediate mode, goal <= 0.5x llvmpipe):", ""]
        for name, i in info.items():
            r = next(iter(report["scenes"].get(name, {}).values()), {})
            size = f"{r['width']}x{r['height']}" if "width" in r else ""
            tris = f", {r['triangles']:,} triangles" if r.get("triangles") else ""
            lines.append(f"- `{name}`{' *' if i['immediate'] else ''}: {i['description']} "
                         f"({size}{tris})")
    if report.get("micro"):
        lines += ["", "## Micro-benchmark: glNormal3f + glVertex3f inside glBegin/glEnd", "",
                  "| renderer | µs per pair (loop) | minus empty loop | incl. glEnd + glFinish "
                  "| best |", "|---|---:|---:|---:|---:|"]
    for b, m in report.get("micro", {}).items():
        if "pair_us" in m:
            lines.append(f"| {b} | {m['pair_us']:.3f} | {m['pair_us_minus_loop']:.3f} | "
                         f"{m['pair_us_incl_end_finish']:.3f} | {m['pair_us_best']:.3f} |")
        else:
            lines.append(f"| {b} | failed | | | |")
    if any("dlist_ratio" in m for m in report.get("micro", {}).values()):
        lines += ["", "## Display list replay against immediate mode", "",
                  "A 40x40 lit quad-strip sphere drawn 100 times in immediate mode, and as 100 "
                  "glCallList of one display list (goal: the list costs < 10 % of immediate mode).",
                  "", "| renderer | immediate x100 ms | display list x100 ms | ratio |",
                  "|---|---:|---:|---:|"]
        for b, m in report.get("micro", {}).items():
            if "dlist_ratio" in m:
                lines.append(f"| {b} | {m['immediate_x100_ms']:.1f} | {m['dlist_x100_ms']:.1f} | "
                             f"{m['dlist_ratio']:.3f} |")
    if cold:
        lines += ["", "## Cold start: pyfixedgl mesa, fresh process", "",
                  "| scene | cache | import s | first frame s | process start → first frame s | "
                  "→ first PNG s |", "|---|---|---:|---:|---:|---:|"]
        for name, rec in cold.items():
            for label, c in rec.items():
                lines.append(f"| {name} | {label.replace('_', ' ')} | {_f(c.get('import_s'))} | "
                             f"{_f(c.get('first_frame_s'))} | "
                             f"{_f(c.get('spawn_to_first_frame_s'))} | "
                             f"{_f(c.get('spawn_to_first_png_s'))} |")
    if report.get("scaling"):
        lines += ["", "## Scaling", "",
                  "Linear fit t = a + b·x (b per triangle / per pixel / per light) and, for "
                  "triangles and pixels, the exponent k of the best fit t = a + b·x^k (the "
                  "growth with the fixed cost a taken out; 1 = linear) and the plain log-log "
                  "exponents over all points and over the upper half.", "",
                  "| against | renderer | points (x: ms) | b | a ms | R² | k in a + b·x^k | "
                  "log-log exponent | log-log, upper half |",
                  "|---|---|---|---:|---:|---:|---:|---:|---:|"]
        for kind, data in report["scaling"].items():
            unit = {"triangles": 1e6, "pixels": 1e6, "lights": 1.0}[kind]
            uname = {"triangles": "ns/tri", "pixels": "ns/px", "lights": "ms/light"}[kind]
            for b, c in data["curves"].items():
                f = c["fit"]
                pts = ", ".join(f"{_fmt(x)}: {_f(y)}" for x, y in c["points"])
                lines.append(
                    f"| {kind} | {b} | {pts} | "
                    f"{_f(f.get('linear_ms_per_unit', None) and f['linear_ms_per_unit'] * unit, '{:.3g}')} "
                    f"{uname} | {_f(f.get('linear_intercept_ms'))} | "
                    f"{_f(f.get('linear_r2'), '{:.3f}')} | {_f(f.get('power_exponent'))} | "
                    f"{_f(f.get('loglog_exponent'))} | "
                    f"{_f(f.get('loglog_exponent_upper_half'))} |")
    lines += ["", "## Done when", "", "| goal | measured | met |", "|---|---|---|"]
    for text, value, ok in goals(report):
        lines.append(f"| {text} | {value} | {'yes' if ok else 'no' if ok is False else '?'} |")
    if report.get("errors"):
        lines += ["", "## Errors", ""]
        for e in report["errors"]:
            lines.append(f"- {e.get('backend')} {e.get('scene') or ''}: "
                         f"{_error_summary(e.get('error') or e.get('trace', ''))}")
    plots = report.get("plots", [])
    if plots:
        lines += ["", "## Plots", ""] + [f"![{p}]({p})" for p in plots]
    return "\n".join(lines) + "\n"


def write_outputs(report, out):
    """Plots, the goals, bench.json and bench.md in ``out``; returns the Markdown."""
    plots = []
    try:
        plot_time_vs_error(report["scenes"], out / "time_vs_error.png")
        plots.append("time_vs_error.png")
        for kind, data in report.get("scaling", {}).items():
            plot_scaling(kind, data, out / f"scaling_{kind}.png")
            plots.append(f"scaling_{kind}.png")
    except Exception:                                            # noqa: BLE001
        log("plotting failed:\n" + traceback.format_exc())
    report["plots"] = plots
    report["goals"] = [{"goal": g, "measured": v, "met": ok} for g, v, ok in goals(report)]
    (out / "bench.json").write_text(json.dumps(report, indent=1))
    md = markdown(report)
    (out / "bench.md").write_text(md)
    return md


# =========================================================================== main
def main(argv=None):
    from conformance import bench_scenes
    p = argparse.ArgumentParser(prog="python -m conformance.bench", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--worker", help=argparse.SUPPRESS)
    p.add_argument("--from-json", type=Path, metavar="JSON",
                   help="only redraw the plots and bench.md of a saved bench.json (in its folder)")
    p.add_argument("--quick", action="store_true", help="the quick set (about a minute)")
    p.add_argument("--scenes", nargs="*", help="scene names (default: the set's scenes)")
    p.add_argument("--backends", nargs="*", choices=BACKENDS, help="default: all five")
    p.add_argument("--frames", type=int, help="minimum warm frames (and no minimum time)")
    p.add_argument("--no-scaling", action="store_true")
    p.add_argument("--no-micro", action="store_true")
    p.add_argument("--no-cold", action="store_true", help="skip the cold-start runs")
    p.add_argument("--shared", action="store_true", default=None,
                   help="one process per renderer for all scenes (default in --quick)")
    p.add_argument("--out", type=Path, help=f"output directory (default {OUT}, "
                   f"{OUT / 'quick'} with --quick)")
    args = p.parse_args(argv)
    if args.worker:
        return worker(args.worker)
    if args.from_json:
        print(write_outputs(json.loads(args.from_json.read_text()), args.from_json.parent))
        return 0

    cfg = QUICK if args.quick else FULL
    args.out = args.out or (OUT / "quick" if args.quick else OUT)
    names = args.scenes or [n for n, s in bench_scenes.SCENES.items() if s.quick]
    unknown = set(names) - set(bench_scenes.SCENES)
    if unknown:
        p.error(f"unknown scenes: {sorted(unknown)}; known: {sorted(bench_scenes.SCENES)}")
    backends = args.backends or list(BACKENDS)
    frames = cfg["frames"] if args.frames is None else (args.frames, 0.0, args.frames)
    shared = args.quick if args.shared is None else args.shared
    scaling_kinds = [] if args.no_scaling else list(bench_scenes.SCALING)
    scaling_backends = [b for b in (OURS, REFERENCE, "softpipe") if b in backends]
    if args.no_cold or OURS not in backends:
        cold_names = []
    elif args.quick:            # the quick set: the lightmaterial demo only
        cold_names = ["lightmaterial"] if "lightmaterial" in names else names[:1]
    else:
        cold_names = list(names)
    micro_backends = [] if args.no_micro else [b for b in (OURS, REFERENCE) if b in backends]

    n_groups = len({"pyfixedgl" if b.startswith("pyfixedgl-") else b for b in backends})
    rounds = 1 if shared or args.frames is not None or not {OURS, REFERENCE} <= set(backends) else cfg["rounds"]
    total = ((n_groups if shared else len(names) * (len(backends) + 2 * (rounds - 1))) + 2 * len(cold_names)
             + (2 if "lightmaterial" in cold_names else 0)
             + len(micro_backends) + len(scaling_kinds) * len(scaling_backends))
    steps = _Steps(total)
    args.out.mkdir(parents=True, exist_ok=True)
    meta = {"date": time.strftime("%Y-%m-%d %H:%M:%S"), "quick": args.quick,
            "machine": f"{platform.machine()} {platform.system()} {platform.release()}",
            "cpu": _cpu_model(), "vector_lanes": _vector_lanes(),
            "cpus": os.cpu_count(), "python": platform.python_version(),
            "load_start": " ".join(f"{v:.2f}" for v in os.getloadavg()),
            "backends": backends, "frames": frames, "shared_process": shared, "rounds": rounds,
            "git": _git_state(),
            "argv": sys.argv[1:] if argv is None else list(argv)}
    log(f"bench: {len(names)} scenes x {len(backends)} renderers, "
        f"{'shared' if shared else 'fresh'} processes, frames {frames}; {total} steps")
    with tempfile.TemporaryDirectory(prefix="bench-images-") as tmp:
        img_dir = Path(tmp)
        scenes, errors = run_scenes(names, backends, frames, shared, img_dir, steps,
                                    rounds=rounds)
        cold = run_cold(cold_names, steps, tmp) if cold_names else {}
    micro = run_micro(micro_backends, *cfg["micro"], steps) if micro_backends else {}
    scaling = run_scaling(scaling_kinds, scaling_backends, args.quick,
                          cfg["scaling_frames"] if args.frames is None else frames, steps)
    meta["load_end"] = " ".join(f"{v:.2f}" for v in os.getloadavg())
    meta["wall_s"] = time.time() - steps.t0
    for rs in scenes.values():
        for b, r in rs.items():
            if b == REFERENCE and r.get("version"):
                meta["mesa_version"] = r["version"]
            if "pyopengl_error_checking" in r:
                meta["pyopengl_error_checking"] = r["pyopengl_error_checking"]
    report = {"meta": meta, "scenes": scenes, "cold_start": cold, "micro": micro,
              "scaling": scaling, "errors": errors,
              "scene_info": {n: {"description": bench_scenes.SCENES[n].description,
                                 "immediate": bench_scenes.SCENES[n].immediate}
                             for n in names}}
    md = write_outputs(report, args.out)
    log(f"bench: done in {meta['wall_s']:.0f} s -> {args.out / 'bench.md'}")
    print(md)
    return 0


if __name__ == "__main__":
    sys.exit(main())
