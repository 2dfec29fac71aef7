"""Whole lecture programs on real Mesa: the frames ``python -m pyfixedgl run`` should match.

A program in ``conformance/programs/`` (or any PyOpenGL script) runs *unchanged* on real
PyOpenGL, real freeglut (Debian's libglut3.12) and real libGLU over Mesa's GLX
(llvmpipe, ``LIBGL_ALWAYS_SOFTWARE=1``) under an Xvfb server started for the run, or on the
real pygame (SDL's x11 driver) for pygame programs.  A bootstrap (this file run with
``--bootstrap``) patches a few entry points before it imports the script as ``__main__``,
so that the frames are taken at the same points and under the same rules as pyfixedgl's
runner:

- frames: ``glutSwapBuffers`` and ``pygame.display.flip`` read the back buffer
  (``glReadPixels(RGBA, UNSIGNED_BYTE)``) before the real swap; a GLUT_SINGLE window's frame
  is read (front buffer) when a display callback that called glFlush/glFinish returns;
- the virtual clock: each frame ends on the next 1/60 s tick; ``time.time``,
  ``perf_counter``, ``monotonic``, ``sleep``, ``GLUT_ELAPSED_TIME`` (glutGet), glutTimerFunc
  deadlines and ``pygame.time`` follow it;
- the GLUT main loop: freeglut's order of events per pass (input, timers, reshape --
  ``glViewport(0, 0, w, h)`` when no reshape callback --, visibility, display when posted,
  then idle) is run by the bootstrap on the virtual clock instead of freeglut's
  ``glutMainLoop`` (whose timing is the wall clock's).  Windows, contexts, GL, GLU and the
  glutSolid*/glutWire* shapes are the real ones.  Callbacks are kept by the bootstrap;
- ``--keys "2:a,5:KEY_LEFT"``: the registered keyboard/special callbacks (pygame: KEYDOWN
  events, KEYUP after the next flip) are called just before frame 2 / 5;
- after N frames the loop stops (pygame: ``event.get`` returns QUIT; one more flip ends it).

Only the RGB channels are kept: the GLX visuals freeglut and SDL pick here have no alpha
bits (alpha reads back as 255) and a window shows no alpha.  Without GLUT_STENCIL (SDL:
GL_STENCIL_SIZE) the visuals have a 32-bit depth buffer, as pyfixedgl's windows then do.

Frames are cached in ``conformance/.mesa-cache/programs/<name>.npz`` keyed by the script's
source, this file's source, the run's options and Mesa's renderer string (the cache only
saves time: every frame in it was made by Mesa).  Commands::

    python -m conformance.whole_program [--refresh] [PROGRAM ...]   # (re)render the corpus
    python -m conformance.whole_program --install-pygame           # pygame for the Mesa side

pygame is only needed on the Mesa side; when it is not importable, the bootstrap uses the
copy that ``--install-pygame`` puts in ``conformance/.mesa-cache/pygame-site``
(``pip install --target``), so the environment's packages are left alone.
"""
import argparse
import hashlib
import json
import os
import re
import select
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
PROGRAMS = HERE / "programs"
CACHE = HERE / ".mesa-cache" / "programs"
PYGAME_SITE = HERE / ".mesa-cache" / "pygame-site"
INSTALL_HINT = ("whole programs on Mesa need Xvfb, freeglut, libGLU, Mesa's GL and PyOpenGL: "
                "`apt-get install libosmesa6 xvfb libglut3.12 libglu1-mesa` and "
                "`pip install PyOpenGL`; pygame programs also need pygame "
                "(`pip install pygame`, or `python -m conformance.whole_program --install-pygame`)")
FRAME_RATE = 60
HEADER = re.compile(r"^#\s*pyfixedgl-compare:(.*)$", re.M)


class MesaUnavailable(RuntimeError):
    """Xvfb, freeglut, Mesa's GLX or PyOpenGL cannot be used; the message says what to install."""


# =========================================================================== parent side
@dataclass
class Program:
    """A script and how it is run: frames, keys, size (from its ``# pyfixedgl-compare:`` line)."""
    path: Path
    frames: int = 1
    keys: str = ""
    size: str = ""
    xfail: str = ""

    @property
    def name(self):
        return self.path.stem

    @property
    def uses_pygame(self):
        return bool(re.search(r"^\s*(import|from)\s+pygame", self.path.read_text(), re.M))


def program(path, frames=None, keys=None, size=None):
    """A Program from a script; its header line gives the defaults, arguments override them."""
    path = Path(path).resolve()
    opts = {}
    m = HEADER.search(path.read_text())
    if m:
        for item in m.group(1).split():
            k, _, v = item.partition("=")
            opts[k] = v
    p = Program(path, int(opts.get("frames", 1)), opts.get("keys", ""), opts.get("size", ""))
    if frames is not None:
        p.frames = int(frames)
    if keys is not None:
        p.keys = keys
    if size is not None:
        p.size = size
    return p


def corpus():
    """The programs of ``conformance/programs/`` (sorted by name)."""
    return [program(p) for p in sorted(PROGRAMS.glob("*.py")) if not p.name.startswith("_")]


def pack_frames(np, frames):
    """Frames (a list of (H, W, 3) uint8, top row first) as one array for an .npz: padded
    to the largest size, with each frame's (H, W) -- a window resized between frames
    (glutReshapeWindow, glutFullScreen) gives frames of several sizes."""
    shapes = np.array([f.shape[:2] for f in frames], np.int64).reshape(-1, 2)
    h, w = (shapes.max(axis=0) if len(frames) else (0, 0))
    out = np.zeros((len(frames), h, w, 3), np.uint8)
    for k, f in enumerate(frames):
        out[k, :f.shape[0], :f.shape[1]] = f
    return {"frames": out, "shapes": shapes}


def unpack_frames(f):
    """pack_frames' frames from an opened .npz: (N, H, W, 3) when they share one size,
    else a list of arrays (files written before the shapes were stored: as they are)."""
    frames = f["frames"]
    if "shapes" not in f:
        return frames
    shapes = f["shapes"]
    if len(shapes) == 0 or (shapes == shapes[0]).all() and tuple(shapes[0]) == frames.shape[1:3]:
        return frames
    return [frames[k, :h, :w] for k, (h, w) in enumerate(shapes)]


@dataclass
class MesaRun:
    """The frames Mesa drew: ``frames`` (N, H, W, 3) uint8 top row first (a list when the
    window changed size between frames: unpack_frames); ``backgrounds``
    (N, 3) uint8 (the last glClearColor before each frame); the script's exit status."""
    frames: object
    backgrounds: object
    status: int
    renderer: str
    stderr: str = ""
    cached: bool = False
    extra: dict = field(default_factory=dict)


def _read_line(fd, timeout):
    """The first line written to pipe ``fd`` within ``timeout`` seconds ('' if none)."""
    data, deadline = b"", time.monotonic() + timeout
    while not data.endswith(b"\n"):
        ready, _, _ = select.select([fd], [], [], max(0.0, deadline - time.monotonic()))
        chunk = os.read(fd, 64) if ready else b""
        if not chunk:
            break            # timed out, or the server exited
        data += chunk
    return data.decode(errors="replace").strip()


class Xvfb:
    """An ``Xvfb -screen 0 1280x1024x24`` server, stopped by ``stop()`` / ``with``.

    The server picks its own free display number and reports it when it is ready
    (``-displayfd``): test processes running in parallel (pytest -n) each start one, and
    a number chosen by looking for free lock files could be taken by two of them at once.
    ``-noreset``: by default an X server resets itself whenever its last client disconnects,
    and a client connecting during that reset is refused ("failed to open display"); with
    two programs starting and ending at once that window is hit now and then.
    ``ensure()`` starts a new server if this one has died; ``report()`` says how it ended."""

    def __init__(self, timeout=20.0):
        self._exe = shutil.which("Xvfb")
        if self._exe is None:
            raise MesaUnavailable("Xvfb not found. " + INSTALL_HINT)
        self._timeout = timeout
        self._lock = threading.Lock()
        self._log = tempfile.TemporaryFile()
        self._start()

    def _start(self):
        for _attempt in range(3):
            r, w = os.pipe()
            try:
                self.proc = subprocess.Popen([self._exe, "-displayfd", str(w), "-noreset",
                                              "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                                             pass_fds=(w,), stdout=subprocess.DEVNULL,
                                             stderr=self._log)
            finally:
                os.close(w)
            reply = _read_line(r, self._timeout)
            os.close(r)
            if reply.isdigit():
                self.display = int(reply)
                return
            self.stop()
        raise MesaUnavailable(f"Xvfb did not start. {INSTALL_HINT}\n{self.report()}")

    def ensure(self):
        """The display number of a running server (a new one if this one has exited)."""
        with self._lock:
            if self.proc.poll() is not None:
                self._start()
            return self.display

    def report(self):
        """One line on the server's state and the end of what it printed."""
        status = self.proc.poll()
        state = "running" if status is None else f"exited with status {status}"
        self._log.seek(0)
        tail = self._log.read()[-1500:].decode(errors="replace").strip()
        return f"Xvfb (pid {self.proc.pid}) {state}" + (f"; it printed:\n{tail}" if tail else "")

    def stop(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(5)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()
        self._log.close()


def _cache_key(prog):
    h = hashlib.sha256()
    for path in (prog.path, Path(__file__)):
        h.update(path.read_bytes() + b"\0")
    h.update(f"{prog.frames}|{prog.keys}|{prog.size}".encode())
    return h.hexdigest()


def _cache_path(prog):
    return CACHE / f"{prog.name}-{hashlib.sha1(str(prog.path).encode()).hexdigest()[:8]}.npz"


def _load_cached(prog, key):
    import numpy as np
    try:
        with np.load(_cache_path(prog)) as f:
            if str(f["key"]) == key:
                meta = json.loads(str(f["meta"]))
                return MesaRun(unpack_frames(f), f["backgrounds"], meta["status"], meta["renderer"],
                               meta.get("stderr", ""), cached=True)
    except (OSError, KeyError, ValueError):
        pass
    return None


def _env():
    env = dict(os.environ, LIBGL_ALWAYS_SOFTWARE="1",
               SDL_VIDEODRIVER="x11", SDL_AUDIODRIVER="dummy", PYGAME_HIDE_SUPPORT_PROMPT="1")
    for k in ("PYOPENGL_PLATFORM", "GALLIUM_DRIVER", "PYFIXEDGL_FRAMES", "PYFIXEDGL_OUT",
              "PYFIXEDGL_KEYS", "PYFIXEDGL_SIZE"):
        env.pop(k, None)
    return env


# How a client says it could not reach the X server (freeglut; SDL for pygame).
_NO_DISPLAY = ("failed to open display", "Couldn't open X11 display", "No available video device")


def run_on_xvfb(xvfb, cmd, env=None, attempts=3, **kwargs):
    """``subprocess.run(cmd)`` (text, output captured) with DISPLAY set to ``xvfb``'s.

    A run that could not reach the server is tried again, on a new server if the old one
    has exited: that is the X server failing, not the client, and it has been seen on
    loaded CI machines.  The result gets ``xvfb_report`` (the server's state) for messages."""
    for attempt in range(attempts):
        run_env = dict(os.environ if env is None else env, DISPLAY=f":{xvfb.ensure()}")
        proc = subprocess.run(cmd, env=run_env, capture_output=True, text=True, **kwargs)
        if not any(m in proc.stderr for m in _NO_DISPLAY):
            break
        time.sleep(0.5 * (attempt + 1))
    proc.xvfb_report = f"(attempt {attempt + 1} of {attempts}) {xvfb.report()}"
    return proc


def _run_one(prog, xvfb, timeout):
    import numpy as np
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "frames.npz"
        cmd = [sys.executable, str(Path(__file__).resolve()), "--bootstrap", str(out),
               "--frames", str(prog.frames), "--keys", prog.keys, "--size", prog.size,
               str(prog.path)]
        try:
            proc = run_on_xvfb(xvfb, cmd, env=_env(), cwd=str(prog.path.parent), timeout=timeout)
        except subprocess.TimeoutExpired as e:
            raise RuntimeError(f"{prog.name} did not finish on Mesa in {timeout} s") from e
        if not out.exists():
            raise MesaUnavailable(f"{INSTALL_HINT}\n{prog.name}: the Mesa bootstrap failed "
                                  f"(exit {proc.returncode}):\n{proc.stderr[-3000:]}\n"
                                  f"{proc.xvfb_report}")
        with np.load(out) as f:
            meta = json.loads(str(f["meta"]))
            if meta.get("unavailable"):
                raise MesaUnavailable(f"{INSTALL_HINT}\n({meta['unavailable']})")
            return MesaRun(unpack_frames(f), f["backgrounds"], meta["status"], meta["renderer"],
                           proc.stderr[-3000:])


def render(programs, cache="use", jobs=None, timeout=120):
    """Mesa's frames for ``programs`` (Program objects or paths): {name: MesaRun}.

    One Xvfb for the batch, one bootstrap subprocess per program (``jobs`` at a time).
    ``cache``: "use" (read and write), "refresh" (write only), "off" (neither).
    Raises MesaUnavailable, naming what to install, when the Mesa side cannot run.
    """
    from conformance.mesa import cache_lock
    programs = [p if isinstance(p, Program) else program(p) for p in programs]
    with cache_lock("programs", cache):
        return _render(programs, cache, jobs, timeout)


def _render(programs, cache, jobs, timeout):
    import numpy as np
    results, todo = {}, []
    for prog in programs:
        key = _cache_key(prog)
        found = _load_cached(prog, key) if cache == "use" else None
        if found is not None:
            results[prog.name] = found
        else:
            todo.append((prog, key))
    if not todo:
        return results
    try:
        import OpenGL  # noqa: F401  (only checked: the bootstrap imports it)
    except ImportError:
        raise MesaUnavailable("PyOpenGL is not installed. " + INSTALL_HINT) from None
    with Xvfb() as x:
        with ThreadPoolExecutor(jobs or max(2, os.cpu_count() or 2)) as pool:
            futures = {prog.name: (prog, key, pool.submit(_run_one, prog, x, timeout))
                       for prog, key in todo}
            for name, (prog, key, fut) in futures.items():
                run = fut.result()
                results[name] = run
                if cache != "off":
                    path = _cache_path(prog)
                    path.parent.mkdir(parents=True, exist_ok=True)
                    tmp = path.with_suffix(f".{os.getpid()}.tmp.npz")
                    np.savez_compressed(tmp, key=key, **pack_frames(np, list(run.frames)),
                                        backgrounds=run.backgrounds,
                                        meta=json.dumps({"status": run.status,
                                                         "renderer": run.renderer,
                                                         "stderr": run.stderr}))
                    os.replace(tmp, path)
    return {p.name: results[p.name] for p in programs}


def install_pygame():
    """``pip install --target conformance/.mesa-cache/pygame-site pygame`` (Mesa side only)."""
    return subprocess.call([sys.executable, "-m", "pip", "install", "--no-deps", "--target",
                            str(PYGAME_SITE), "pygame"])


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m conformance.whole_program", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bootstrap", metavar="OUT", help=argparse.SUPPRESS)
    ap.add_argument("--frames", type=int, default=None)
    ap.add_argument("--keys", default=None)
    ap.add_argument("--size", default=None)
    ap.add_argument("--refresh", action="store_true", help="re-render even if cached")
    ap.add_argument("--install-pygame", action="store_true",
                    help="pip install pygame into conformance/.mesa-cache/pygame-site")
    ap.add_argument("programs", nargs="*", help="scripts or corpus names (default: the corpus)")
    a = ap.parse_args(argv)
    if a.bootstrap:
        return _bootstrap(a.programs[0], a.bootstrap, a.frames or 1, a.keys or "", a.size or "")
    if a.install_pygame:
        return install_pygame()
    progs = []
    for p in a.programs or [q.path for q in corpus()]:
        path = Path(p) if Path(p).exists() else PROGRAMS / f"{p}.py"
        progs.append(program(path, a.frames, a.keys, a.size))
    try:
        runs = render(progs, cache="refresh" if a.refresh else "use")
    except MesaUnavailable as e:
        print(e, file=sys.stderr)
        return 2
    for name, r in runs.items():
        print(f"{name:24s} {len(r.frames)} frame(s), status {r.status}"
              f"{' (cached)' if r.cached else ''}  {r.renderer}")
    return 0


# =========================================================================== bootstrap side
class _StopRun(BaseException):
    pass


class _HardExit(BaseException):
    def __init__(self, status):
        super().__init__(status)
        self.status = status


class _Clock:
    def __init__(self):
        self.now = 0.0

    def advance(self, s):
        if s > 0:
            self.now += float(s)

    def next_tick(self):
        self.now = (int(self.now * FRAME_RATE + 1e-9) + 1) / FRAME_RATE

    def advance_to(self, t):
        self.now = max(self.now, float(t))

    @property
    def millis(self):
        return int(self.now * 1000.0 + 1e-6)


_NAMED = {"ESC": b"\x1b", "ESCAPE": b"\x1b", "SPACE": b" ", "ENTER": b"\r", "RETURN": b"\r",
          "TAB": b"\t", "BACKSPACE": b"\x08", "DELETE": b"\x7f", "COMMA": b",", "COLON": b":"}
_SPECIAL = ("F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8", "F9", "F10", "F11", "F12", "LEFT",
            "UP", "RIGHT", "DOWN", "PAGE_UP", "PAGE_DOWN", "HOME", "END", "INSERT")


def _parse_keys(text):
    """``"2:a,5:KEY_LEFT"`` -> [(2, ("char", b"a")), (5, ("special", "LEFT"))] by frame."""
    out = []
    for item in (text or "").split(","):
        item = item.strip()
        if not item:
            continue
        frame, _, name = item.partition(":")
        frame = int(frame)
        if name.upper().startswith("KEY_") and name[4:].upper() in _SPECIAL:
            out.append((frame, ("special", name[4:].upper())))
        elif name.upper() in _NAMED:
            out.append((frame, ("char", _NAMED[name.upper()])))
        else:
            out.extend((frame, ("char", bytes([b]))) for b in name.encode("latin-1"))
    out.sort(key=lambda fk: fk[0])
    return out


class _Run:
    """The bootstrap's state: clock, keys, frames taken."""

    def __init__(self, frames, keys, size):
        import numpy as np
        self.np = np
        self.max_frames = frames
        self.keys = _parse_keys(keys)
        self.size = tuple(int(v) for v in size.lower().split("x")) if size else None
        self.clock = _Clock()
        self.frames, self.backgrounds = [], []
        self.clear_color = (0, 0, 0)
        self.flushes = 0
        self.GL = None
        self.renderer = ""

    @property
    def done(self):
        return len(self.frames) >= self.max_frames

    def due_keys(self, force_one=False):
        due = []
        while self.keys and (self.keys[0][0] <= len(self.frames) or (force_one and not due)):
            due.append(self.keys.pop(0)[1])
        return due

    def capture(self, width, height):
        """A frame ends: read the current colour buffer, count it, move to the next tick."""
        if self.done:
            raise _StopRun()
        GL, np = self.GL, self.np
        if not self.renderer:
            self.renderer = GL.glGetString(GL.GL_RENDERER).decode()
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        data = GL.glReadPixels(0, 0, width, height, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
        img = np.frombuffer(data, np.uint8).reshape(height, width, 3)[::-1].copy()
        self.frames.append(img)
        self.backgrounds.append(self.clear_color)
        self.clock.next_tick()


def _virtual_time(clock):
    bases = {n: getattr(time, n)() for n in ("time", "perf_counter", "monotonic")}
    for n, base in bases.items():
        setattr(time, n, lambda base=base: base + clock.now)
        setattr(time, n + "_ns", lambda base=base: int((base + clock.now) * 1e9))
    time.sleep = lambda seconds: clock.advance(seconds)


def _patch_gl(run):
    from OpenGL import GL
    run.GL = GL
    real_clear_color, real_flush, real_finish = GL.glClearColor, GL.glFlush, GL.glFinish

    def glClearColor(*args):
        real_clear_color(*args)
        rgb = args[0][:3] if len(args) == 1 else args[:3]
        run.clear_color = tuple(int(round(min(max(float(c), 0.0), 1.0) * 255)) for c in rgb)

    def glFlush():
        run.flushes += 1
        real_flush()

    def glFinish():
        run.flushes += 1
        real_finish()
    GL.glClearColor, GL.glFlush, GL.glFinish = glClearColor, glFlush, glFinish


def _no_display():
    pass


def _no_reshape(w, h):
    pass


def _patch_glut(run):
    """Keep the program's callbacks and run freeglut's loop order on the virtual clock."""
    from OpenGL import GLUT, GL
    real = {n: getattr(GLUT, n) for n in ("glutInitWindowSize", "glutCreateWindow",
                                          "glutSwapBuffers", "glutGet", "glutInitDisplayMode",
                                          "glutSetOption", "glutReshapeWindow", "glutFullScreen",
                                          "glutFullScreenToggle", "glutDisplayFunc", "glutReshapeFunc",
                                          "glutMainLoopEvent")}
    # Window geometry as freeglut 3 and Mesa's drisw handle it (measured with freeglut's own
    # main loop under Xvfb; pyfixedgl/GLUT/window.py Window.resize_async): ``size`` is the X
    # window's (glutGet), ``drawable`` the GL drawable's, which takes the window's size at
    # the first display after a swap; reshape callbacks queue in ``reshapes``, a change of
    # geometry's after the next display started after it (``reshapes_after``), leaving full
    # screen one display later still (``resizes_after``).  freeglut's own event processing
    # (glutMainLoopEvent, with no-op callbacks of its own) runs at each tick so that the X
    # server really resizes the window.
    st = dict(size=(300, 300), mode=GLUT.GLUT_RGBA | GLUT.GLUT_SINGLE | GLUT.GLUT_DEPTH,
              win=None, cb={}, idle=None, timers=[], seq=0, leave=False, reshapes=[], drawable=(300, 300),
              reshapes_after=[], resizes_after=[], displays=0, frames_ended=0, saved=None,
              display=True, visible=True, on_close=GLUT.GLUT_ACTION_EXIT)
    special = {n: getattr(GLUT, "GLUT_KEY_" + n) for n in _SPECIAL}

    def glutInitWindowSize(w, h):
        st["size"] = run.size or (int(w), int(h))
        real["glutInitWindowSize"](*st["size"])

    def glutInitDisplayMode(mode):
        st["mode"] = int(mode)
        real["glutInitDisplayMode"](mode)

    def glutCreateWindow(title=b""):
        if run.size:
            real["glutInitWindowSize"](*run.size)
            st["size"] = run.size
        st["win"] = real["glutCreateWindow"](title)
        real["glutDisplayFunc"](_no_display)        # (freeglut's own loop: glutMainLoopEvent)
        real["glutReshapeFunc"](_no_reshape)
        st.update(reshapes=[st["size"]], drawable=st["size"], display=True, visible=True)
        return st["win"]

    def resize(size):
        if size != st["size"]:
            st["size"] = size
            st["display"] = True
            st["reshapes_after"].append((size, st["displays"]))

    def glutReshapeWindow(w, h):
        size = (int(w), int(h))
        if st["saved"] is not None:          # (freeglut leaves full screen, to the old size)
            size, st["saved"] = st["saved"], None
        real["glutReshapeWindow"](*size)
        resize(size)

    def glutFullScreen():
        if st["saved"] is None:
            st["saved"] = st["size"]
            real["glutFullScreen"]()
            resize(run.size or (real["glutGet"](GLUT.GLUT_SCREEN_WIDTH), real["glutGet"](GLUT.GLUT_SCREEN_HEIGHT)))

    def glutFullScreenToggle():
        if st["saved"] is None:
            glutFullScreen()
            return
        real["glutFullScreenToggle"]()
        st["resizes_after"].append((st["saved"], st["displays"]))
        st["saved"] = None

    def glutSwapBuffers():
        st["frames_ended"] += 1
        run.capture(*st["drawable"])
        real["glutSwapBuffers"]()

    def glutGet(what):
        if what == GLUT.GLUT_ELAPSED_TIME:
            return run.clock.millis
        if what == GLUT.GLUT_WINDOW_WIDTH:
            return st["size"][0]
        if what == GLUT.GLUT_WINDOW_HEIGHT:
            return st["size"][1]
        return real["glutGet"](what)

    def glutSetOption(what, value):
        if what == GLUT.GLUT_ACTION_ON_WINDOW_CLOSE:
            st["on_close"] = int(value)
        real["glutSetOption"](what, value)

    def register(name):
        def f(func):
            st["cb"][name] = func
            if name == "Visibility":
                st["visible"] = True
        return f

    def glutIdleFunc(func):
        st["idle"] = func

    def glutTimerFunc(ms, func, value):
        st["seq"] += 1
        st["timers"].append([run.clock.now + max(int(ms), 0) / 1000.0, st["seq"], func, value])

    def glutPostRedisplay():
        st["display"] = True

    def glutLeaveMainLoop():
        st["leave"] = True

    def stopping():
        return st["leave"] or run.done

    def call(name, *args):
        f = st["cb"].get(name)
        if f is None:
            return False
        f(*args)
        return True

    def press(key):
        kind, k = key
        if kind == "special":
            call("Special", special[k], 0, 0)
            call("SpecialUp", special[k], 0, 0)
        else:
            call("Keyboard", k, 0, 0)
            call("KeyboardUp", k, 0, 0)

    def display():
        st["display"] = False
        st["displays"] += 1
        if st["frames_ended"]:
            st["drawable"] = st["size"]
        if st["cb"].get("Display") is None:
            sys.stderr.write("freeglut: ERROR:  No display callback registered for window\n")
            raise SystemExit(1)
        flushes, frames = run.flushes, len(run.frames)
        st["cb"]["Display"]()
        if not (st["mode"] & GLUT.GLUT_DOUBLE) and len(run.frames) == frames and not run.done \
                and run.flushes != flushes:
            st["frames_ended"] += 1
            run.capture(*st["drawable"])

    def tick():
        for key in run.due_keys():
            press(key)
            if stopping():
                return
        due = sorted((t for t in st["timers"] if t[0] <= run.clock.now + 1e-9),
                     key=lambda t: (t[0], t[1]))
        for t in due:
            st["timers"].remove(t)
            t[2](t[3])
            if stopping():
                return
        if st["reshapes"]:
            size = st["reshapes"].pop(0)
            if not call("Reshape", *size):
                GL.glViewport(0, 0, *size)
        if st["visible"]:
            st["visible"] = False
            call("Visibility", GLUT.GLUT_VISIBLE)
            call("WindowStatus", GLUT.GLUT_FULLY_RETAINED)
        # freeglut's window work -- the geometry requests of this tick's callbacks (and of
        # the last display) -- before the display, as fghProcessWork does: the X server
        # really resizes the window
        real["glutMainLoopEvent"]()
        if st["display"] and not stopping():
            display()
        if st["resizes_after"] and st["resizes_after"][0][1] < st["displays"]:
            resize(st["resizes_after"].pop(0)[0])
        due = [size for size, asked in st["reshapes_after"] if asked < st["displays"]]
        if due:
            st["reshapes"] += due
            st["reshapes_after"] = [r for r in st["reshapes_after"] if r[1] >= st["displays"]]
            st["display"] = True
        if st["idle"] is not None and not stopping():
            st["idle"]()

    def wait():
        if st["idle"] is not None or st["display"]:
            run.clock.next_tick()
            return True
        if st["timers"]:
            run.clock.advance_to(min(t[0] for t in st["timers"]))
            return True
        keys = run.due_keys(force_one=True)
        for key in keys:
            press(key)
        return bool(keys)

    def glutMainLoop():
        if st["win"] is None:
            sys.stderr.write("freeglut: ERROR:  Function <glutMainLoop> called with no windows created.\n")
            raise SystemExit(1)
        st["leave"] = False
        quiet = 0
        while not stopping():
            frames = len(run.frames)
            tick()
            if stopping():
                break
            if len(run.frames) != frames:
                quiet = 0
                continue
            quiet += 1
            if quiet > 600 or not wait():
                break
        if st["on_close"] == GLUT.GLUT_ACTION_EXIT:
            raise SystemExit(0)

    def glutMainLoopEvent():
        if st["win"] is not None:
            tick()

    patches = dict(glutInitWindowSize=glutInitWindowSize, glutInitDisplayMode=glutInitDisplayMode,
                   glutCreateWindow=glutCreateWindow, glutReshapeWindow=glutReshapeWindow,
                   glutFullScreen=glutFullScreen, glutFullScreenToggle=glutFullScreenToggle,
                   glutSwapBuffers=glutSwapBuffers, glutGet=glutGet, glutSetOption=glutSetOption,
                   glutIdleFunc=glutIdleFunc, glutTimerFunc=glutTimerFunc,
                   glutPostRedisplay=glutPostRedisplay, glutLeaveMainLoop=glutLeaveMainLoop,
                   glutMainLoop=glutMainLoop, glutMainLoopEvent=glutMainLoopEvent,
                   glutCheckLoop=glutMainLoopEvent)
    for name in ("Display", "Reshape", "Keyboard", "KeyboardUp", "Special", "SpecialUp", "Mouse",
                 "Motion", "PassiveMotion", "Visibility", "Entry", "WindowStatus", "Close",
                 "MouseWheel"):
        patches[f"glut{name}Func"] = register(name)
    patches["glutWMCloseFunc"] = patches["glutCloseFunc"]
    patches["glutPostWindowRedisplay"] = lambda win: glutPostRedisplay()
    for name, f in patches.items():
        setattr(GLUT, name, f)


def _import_pygame():
    try:
        import pygame
    except ImportError:
        if not PYGAME_SITE.is_dir():
            raise
        sys.path.append(str(PYGAME_SITE))
        import pygame
    return pygame


def _patch_pygame(pg, run):
    st = dict(size=None, queue=[], held=set(), release=[], quit=False, timers={})
    real_set_mode, real_flip, real_get = pg.display.set_mode, pg.display.flip, pg.event.get
    Event = pg.event.Event

    def set_mode(size=(0, 0), flags=0, *args, **kwargs):
        w, h = (int(size[0]) or 640, int(size[1]) or 480)
        w, h = run.size or (w, h)
        pg.display.gl_set_attribute(pg.GL_DEPTH_SIZE, 24)
        surf = real_set_mode((w, h), flags, *args, **kwargs)
        st["size"] = (w, h)
        return surf

    def flip(*args):
        run.capture(*st["size"])
        real_flip()
        for key in st["release"]:
            st["held"].discard(key)
            st["queue"].append(Event(pg.KEYUP, key=key, mod=0, scancode=0, unicode=""))
        st["release"] = []

    def key_event(key):
        kind, k = key
        if kind == "special":
            name = {"PAGE_UP": "PAGEUP", "PAGE_DOWN": "PAGEDOWN"}.get(k, k)
            code = getattr(pg, "K_" + name)
            return Event(pg.KEYDOWN, key=code, mod=0, scancode=code & 0x3FF, unicode="")
        ch = k.decode("latin-1")
        return Event(pg.KEYDOWN, key=ord(ch.lower()), mod=pg.KMOD_SHIFT if ch.isupper() else 0,
                     scancode=0, unicode=ch)

    def pump():
        try:
            real_get()                      # the window's own events are dropped
        except pg.error:
            pass
        for key in run.due_keys():
            ev = key_event(key)
            st["queue"].append(ev)
            st["held"].add(ev.key)
            st["release"].append(ev.key)
        now = run.clock.millis
        for etype, timer in st["timers"].items():
            if now >= timer[1]:
                st["queue"].append(Event(etype))
                timer[1] = now + timer[0]
        if run.done and not st["quit"]:
            st["quit"] = True
            st["queue"].append(Event(pg.QUIT))

    def matching(eventtype):
        if eventtype is None:
            return lambda e: True
        types_ = set(eventtype) if isinstance(eventtype, (list, tuple, set)) else {eventtype}
        return lambda e: e.type in types_

    def get(eventtype=None, pump_=True, exclude=None, **kw):
        if kw.get("pump", pump_):
            pump()
        take = matching(eventtype)
        out = [e for e in st["queue"] if take(e)]
        st["queue"] = [e for e in st["queue"] if not take(e)]
        return out

    def poll():
        pump()
        return st["queue"].pop(0) if st["queue"] else Event(pg.NOEVENT)

    def wait(timeout=0):
        pump()
        if not st["queue"]:
            run.clock.next_tick()
            pump()
        return st["queue"].pop(0) if st["queue"] else Event(pg.NOEVENT)

    def peek(eventtype=None, pump_=True):
        pump()
        return any(matching(eventtype)(e) for e in st["queue"])

    def post(event):
        st["queue"].append(event)
        return True

    def set_timer(event, millis, loops=0):
        etype = getattr(event, "type", event)
        if millis <= 0:
            st["timers"].pop(etype, None)
        else:
            st["timers"][etype] = [int(millis), run.clock.millis + int(millis)]

    class Clock:
        def __init__(self):
            self.last = run.clock.now
            self.elapsed = 0

        def tick(self, framerate=0):
            if framerate:
                run.clock.advance_to(self.last + 1.0 / framerate)
            self.elapsed = int(round((run.clock.now - self.last) * 1000))
            self.last = run.clock.now
            return self.elapsed

        tick_busy_loop = tick

        def get_time(self):
            return self.elapsed

        get_rawtime = get_time

        def get_fps(self):
            return 1000.0 / self.elapsed if self.elapsed else 0.0

    def wait_ms(ms):
        run.clock.advance(int(ms) / 1000.0)
        return int(ms)

    def get_pressed():
        held = frozenset(st["held"])

        class ScancodeWrapper(tuple):
            def __getitem__(self, key):
                return key in held
        return ScancodeWrapper([False] * 512)

    pg.display.set_mode, pg.display.flip, pg.display.update = set_mode, flip, flip
    pg.event.get, pg.event.poll, pg.event.wait, pg.event.pump = get, poll, wait, pump
    pg.event.peek, pg.event.post, pg.event.set_timer = peek, post, set_timer
    pg.event.clear = lambda eventtype=None, pump_=True: get(eventtype, pump_)
    pg.time.Clock, pg.time.wait, pg.time.delay = Clock, wait_ms, wait_ms
    pg.time.set_timer = set_timer
    pg.time.get_ticks = lambda: run.clock.millis
    pg.key.get_pressed = get_pressed
    pg.key.get_mods = lambda: 0
    pg.mouse.get_pos = lambda: (0, 0)
    pg.mouse.get_rel = lambda: (0, 0)
    pg.mouse.get_pressed = lambda num_buttons=3: (False,) * num_buttons


def _bootstrap(script, out, frames, keys, size):
    """Run ``script`` as ``__main__`` on real PyOpenGL/freeglut/pygame; write its frames."""
    import runpy
    import traceback
    run = _Run(frames, keys, size)
    meta = {"status": 0, "renderer": "", "unavailable": ""}
    script = str(Path(script).resolve())
    try:
        from OpenGL import GLUT  # noqa: F401
        _patch_gl(run)
        _patch_glut(run)
    except Exception as e:                                     # noqa: BLE001
        meta["unavailable"] = f"{type(e).__name__}: {e}"
    if not meta["unavailable"]:
        if re.search(r"^\s*(import|from)\s+pygame", Path(script).read_text(), re.M):
            try:
                _patch_pygame(_import_pygame(), run)
            except ImportError as e:
                meta["unavailable"] = f"pygame: {e}"
    if not meta["unavailable"]:
        _virtual_time(run.clock)
        sys.argv = [script]
        sys.path.insert(0, str(Path(script).parent))

        def hard_exit(status=0):
            raise _HardExit(status)
        real_exit, os._exit = os._exit, hard_exit
        try:
            runpy.run_path(script, run_name="__main__")
        except _StopRun:
            pass
        except _HardExit as e:
            meta["status"] = e.status
        except SystemExit as e:
            meta["status"] = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
        except BaseException:                                  # noqa: BLE001
            traceback.print_exc()
            meta["status"] = 1
            if "NullFunctionError" in traceback.format_exc() and not run.frames:
                meta["unavailable"] = traceback.format_exc(limit=2)
        os._exit = real_exit
        meta["renderer"] = run.renderer
    np = run.np
    np.savez(out, **pack_frames(np, [np.asarray(f, np.uint8) for f in run.frames]),
             backgrounds=np.array(run.backgrounds, np.uint8).reshape(-1, 3),
             meta=json.dumps(meta))
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)          # skip freeglut's and SDL's atexit handlers (no window to close politely)


if __name__ == "__main__":
    sys.exit(main())
