"""Reference images from real Mesa: PyOpenGL over OSMesa, in a subprocess.

The subprocess gets ``PYOPENGL_PLATFORM=osmesa`` (and ``GALLIUM_DRIVER=softpipe`` for
softpipe), so the test process never imports PyOpenGL's GL with another platform.
Each scene gets a fresh ``OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, None)`` context
(16 accumulation bits instead of 0 for a scene registered with ``accum=True``);
the image is read with ``glFinish`` + ``glReadPixels(RGBA, UNSIGNED_BYTE)`` and flipped to
top row first.  One subprocess renders every scene a driver is asked for.

Images are cached in ``conformance/.mesa-cache/<driver>/<scene>.npz``, keyed by the
sources of the scene's module and of the scene helpers, the scene's size, the driver and
the Mesa version string the subprocess reads from the context.  The cache only saves
time: every image in it was made by Mesa.  Rebuild it with::

    python -m conformance.mesa --refresh [--driver llvmpipe|softpipe|both] [SCENE ...]
"""
import argparse
import contextlib
import fcntl
import hashlib
import importlib.util
import json
import os
import subprocess
import sys
import tempfile
import traceback
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from conformance import scenes as scene_pkg

CACHE = Path(__file__).resolve().parent / ".mesa-cache"
DRIVERS = ("llvmpipe", "softpipe")
INSTALL_HINT = ("Mesa reference images need OSMesa and PyOpenGL: "
                "`apt-get install libosmesa6` and `pip install PyOpenGL`")


class MesaUnavailable(RuntimeError):
    """OSMesa or PyOpenGL cannot be used; the message says what to install."""


class SceneError(RuntimeError):
    """A scene raised on Mesa (a bug in the scene: Mesa is the reference)."""


def _source(path):
    return Path(path).read_bytes()


def scene_key(scene, driver, version):
    """Cache key: the sources that decide a scene's pixels, its size, driver and Mesa version."""
    h = hashlib.sha256()
    pkg_dir = Path(scene_pkg.__file__).parent
    helpers = sorted(pkg_dir.glob("_*.py"))                   # __init__, _common, _geometry
    module_file = importlib.util.find_spec(scene.module).origin
    for path in helpers + [Path(module_file), Path(__file__)]:
        h.update(path.name.encode() + b"\0" + _source(path) + b"\0")
    h.update(f"{scene.name}|{scene.width}x{scene.height}|{driver}|{version}".encode())
    return h.hexdigest()


def _cache_path(driver, name):
    return CACHE / driver / f"{name}.npz"


def _load_cached(driver, name, key):
    path = _cache_path(driver, name)
    try:
        with np.load(path) as f:
            if str(f["key"]) == key:
                return f["image"], f["background"]
    except (OSError, KeyError, ValueError):
        pass
    return None


def _store(driver, name, key, image, background):
    path = _cache_path(driver, name)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(f".{os.getpid()}.tmp.npz")
    np.savez_compressed(tmp, key=key, image=image, background=background)
    os.replace(tmp, path)


# --------------------------------------------------------------------------- worker side
CACHE_MODES = ("use", "refresh", "off")   # read+write, write only, neither


def _worker(driver, names, out_path, cache):
    """Runs in the subprocess: render ``names`` (or take them from the cache) into one npz."""
    meta = {"driver": driver, "errors": {}}
    arrays_out = {}
    try:
        assert os.environ.get("PYOPENGL_PLATFORM") == "osmesa"
        from OpenGL import GL, arrays, osmesa
        ctx, _buf = _make_current(osmesa, arrays, GL, 1, 1)
        meta["version"] = (f"{GL.glGetString(GL.GL_RENDERER).decode()} / "
                           f"{GL.glGetString(GL.GL_VERSION).decode()}")
        osmesa.OSMesaDestroyContext(ctx)
    except Exception as exc:                                    # noqa: BLE001
        meta["unavailable"] = f"{INSTALL_HINT} ({type(exc).__name__}: {exc})"
        names = []
    registry = scene_pkg.all_scenes()
    for name in names:
        sc = registry[name]
        key = scene_key(sc, driver, meta["version"])
        found = _load_cached(driver, name, key) if cache == "use" else None
        if found is None:
            try:
                found = _render_one(sc, GL, arrays, osmesa)
            except Exception:                                   # noqa: BLE001
                meta["errors"][name] = traceback.format_exc()
                continue
            if cache != "off":
                _store(driver, name, key, *found)
        arrays_out[f"image:{name}"], arrays_out[f"background:{name}"] = found
    np.savez(out_path, meta=json.dumps(meta), **arrays_out)


def _make_current(osmesa, arrays, GL, width, height, accum_bits=0):
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, accum_bits, None)
    if not ctx:
        raise RuntimeError("OSMesaCreateContextExt failed")
    buf = arrays.GLubyteArray.zeros((height, width, 4))
    if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, width, height):
        raise RuntimeError("OSMesaMakeCurrent failed")
    return ctx, buf


def _render_one(sc, GL, arrays, osmesa):
    ctx, _buf = _make_current(osmesa, arrays, GL, sc.width, sc.height, 16 if sc.accum else 0)
    try:
        background = sc.draw(GL)
        GL.glFinish()
        data = GL.glReadPixels(0, 0, sc.width, sc.height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        image = np.frombuffer(data, np.uint8).reshape(sc.height, sc.width, 4)[::-1].copy()
    finally:
        osmesa.OSMesaDestroyContext(ctx)
    return image, background


# --------------------------------------------------------------------------- parent side
def render(names, driver="llvmpipe", cache="use"):
    """Mesa images for scene ``names``: {name: (image (H,W,4) u8, background u8[4])}.

    ``cache`` is "use" (default), "refresh" (re-render and store) or "off" (re-render,
    leave the cache alone).  Scenes that raised on Mesa map to a :class:`SceneError`.
    Raises :class:`MesaUnavailable` (naming what to install) when OSMesa cannot be used.
    """
    if driver not in DRIVERS or cache not in CACHE_MODES:
        raise ValueError(f"driver in {DRIVERS}, cache in {CACHE_MODES}: {driver!r}, {cache!r}")
    if importlib.util.find_spec("OpenGL") is None:
        raise MesaUnavailable(INSTALL_HINT + " (PyOpenGL is not installed)")
    names = list(names)
    unknown = set(names) - set(scene_pkg.all_scenes())
    if unknown:
        raise KeyError(f"unknown scenes: {sorted(unknown)}")
    env = dict(os.environ, PYOPENGL_PLATFORM="osmesa")
    env.pop("GALLIUM_DRIVER", None)
    if driver == "softpipe":
        env["GALLIUM_DRIVER"] = "softpipe"
    root = str(Path(__file__).resolve().parent.parent)
    env["PYTHONPATH"] = root + os.pathsep + env.get("PYTHONPATH", "")
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "result.npz"
        cmd = [sys.executable, "-m", "conformance.mesa", "--worker", driver, str(out),
               "--cache", cache]
        proc = subprocess.run(cmd, input="\n".join(names), text=True, env=env, cwd=root,
                              capture_output=True)
        if proc.returncode != 0 or not out.exists():
            raise MesaUnavailable(f"{INSTALL_HINT}; the {driver} subprocess failed "
                                  f"(exit {proc.returncode}):\n{proc.stderr[-3000:]}")
        with np.load(out) as f:
            meta = json.loads(str(f["meta"]))
            if "unavailable" in meta:
                raise MesaUnavailable(meta["unavailable"])
            images = {n: (f[f"image:{n}"], f[f"background:{n}"]) for n in names
                      if n not in meta["errors"]}
    for name, trace in meta["errors"].items():
        images[name] = SceneError(f"scene {name} failed on Mesa {driver}:\n{trace}")
    return images


@contextlib.contextmanager
def cache_lock(name, cache="use"):
    """Render into the cache one process at a time: test processes run in parallel
    (pytest -n) that need the same Mesa images wait for the first to render them, then
    read them from the cache instead of rendering them again."""
    if cache == "off":
        yield
        return
    CACHE.mkdir(parents=True, exist_ok=True)
    with open(CACHE / f".{name}.lock", "w") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(f, fcntl.LOCK_UN)


def render_drivers(names, drivers=DRIVERS, cache="use"):
    """``render`` for several drivers at once, one subprocess each, in parallel."""
    with cache_lock("scenes", cache), ThreadPoolExecutor(len(drivers)) as pool:
        futures = {d: pool.submit(render, names, d, cache) for d in drivers}
        return {d: f.result() for d, f in futures.items()}


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m conformance.mesa", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--worker", nargs=2, metavar=("DRIVER", "OUT"), help=argparse.SUPPRESS)
    p.add_argument("--refresh", action="store_true", help="re-render even if cached")
    p.add_argument("--cache", choices=CACHE_MODES, default="use", help=argparse.SUPPRESS)
    p.add_argument("--driver", choices=DRIVERS + ("both",), default="both")
    p.add_argument("scenes", nargs="*", help="scene names (default: all)")
    args = p.parse_args(argv)
    if args.worker:
        names = [n for n in sys.stdin.read().split() if n]
        _worker(args.worker[0], names, args.worker[1], args.cache)
        return 0
    names = args.scenes or list(scene_pkg.all_scenes())
    drivers = DRIVERS if args.driver == "both" else (args.driver,)
    failed = 0
    cache = "refresh" if args.refresh else "use"
    for driver, images in render_drivers(names, drivers, cache).items():
        errors = {n: e for n, e in images.items() if isinstance(e, SceneError)}
        failed += len(errors)
        print(f"{driver}: {len(images) - len(errors)} scenes in {CACHE / driver}")
        for err in errors.values():
            print(err, file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
