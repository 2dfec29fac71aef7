"""``python -m pyfixedgl run SCRIPT``: run an unchanged PyOpenGL lecture program on pyfixedgl.

The script runs as ``__main__`` with ``sys.argv = [SCRIPT, *ARGS]``, its ``OpenGL.*``
imports served by pyfixedgl (``compat/opengl_shim.py``) and ``pygame`` by the pygame shim
(``compat/pygame_shim.py``).  Frames end at ``glutSwapBuffers`` (for GLUT_SINGLE windows,
at the glFlush/glFinish that ends a display callback) and at ``pygame.display.flip``;
each is written at once as DIR/frame_0000.png, DIR/frame_0001.png, ...  After N frames the
run ends with status 0; a script error ends it with the script's traceback and status 1;
``sys.exit``/``os._exit`` end it with their status, the frames taken already written.

Time is virtual while the script runs: each frame is 1/60 s, and ``time.time()``,
``time.perf_counter()``, ``time.monotonic()``, ``time.sleep()``, GLUT_ELAPSED_TIME,
glutTimerFunc and pygame.time all follow that clock, so animations are deterministic.

With DISPLAY set and no --out, frames are shown in a Tk window instead (keys typed there
go to the program; closing it ends the run; --frames then defaults to no limit).
"""
import argparse
import os
import runpy
import sys
import time
import traceback
from pathlib import Path

from .compat import session as S

USAGE_KEYS = ("comma-separated FRAME:KEY presses, e.g. '2:a,3:x,5:KEY_LEFT': the key is "
              "pressed just before frame FRAME is drawn; KEY is a character (or several, typed "
              "in order), KEY_LEFT/UP/RIGHT/DOWN/F1..F12/PAGE_UP/PAGE_DOWN/HOME/END/INSERT, or "
              "ESC, SPACE, ENTER, TAB, BACKSPACE, DELETE, COMMA, COLON")


class RunResult:
    def __init__(self, status, paths, missing):
        self.status, self.paths, self.missing = status, paths, missing

    def __repr__(self):
        return f"RunResult(status={self.status}, frames={len(self.paths)})"


def _virtual_time(clock):
    """Patch the time module's clocks to follow ``clock``; returns the undo function."""
    saved = {n: getattr(time, n) for n in ("time", "time_ns", "perf_counter", "perf_counter_ns",
                                           "monotonic", "monotonic_ns", "sleep")}
    bases = {n: saved[n]() for n in ("time", "perf_counter", "monotonic")}
    for n, base in bases.items():
        setattr(time, n, lambda base=base: base + clock.now)
        setattr(time, n + "_ns", lambda base=base: int((base + clock.now) * 1e9))
    time.sleep = lambda seconds: clock.advance(seconds)

    def undo():
        for n, f in saved.items():
            setattr(time, n, f)
    return undo


def _hard_exit(status=0):
    raise S.HardExit(status)


def _script_traceback(exc, script):
    """The traceback from the script's first frame on (the runner's frames dropped)."""
    tb = exc.__traceback__
    t = tb
    while t is not None and Path(t.tb_frame.f_code.co_filename).resolve() != script:
        t = t.tb_next
    traceback.print_exception(type(exc), exc, t or tb, file=sys.stderr)


def _exit_status(code):
    if code is None:
        return 0
    if isinstance(code, int):
        return code
    print(code, file=sys.stderr)
    return 1


def _make_live(script):
    try:
        from .compat.live import TkViewer
        return TkViewer(f"pyfixedgl: {Path(script).name}")
    except Exception as e:            # no tkinter, or the display cannot be opened
        S.warn(f"cannot open a window ({e}); writing PNG frames instead")
        return None


def run(script, args=(), frames=1, out="frames", size=None, keys="", mode=None, live=False):
    """Run ``script`` as the CLI does, in this process; returns a RunResult."""
    from . import GLUT
    from .compat import opengl_shim, pygame_shim
    script = Path(script).resolve()
    if not script.is_file():
        print(f"pyfixedgl: no such script: {script}", file=sys.stderr)
        return RunResult(2, [], set())
    mode = mode or os.environ.get("PYFIXEDGL_MODE") or "mesa"
    viewer = _make_live(script) if live else None
    session = S.begin_session(S.Session(frames=frames, out=None if viewer else out,
                                        size=S.parse_size(size) if isinstance(size, str) else size,
                                        keys=S.parse_keys(keys) if isinstance(keys, str) else keys,
                                        mode=mode, live=viewer))
    GLUT.reset()
    saved_argv, saved_path, saved_exit = sys.argv, list(sys.path), os._exit
    sys.argv = [str(script)] + [str(a) for a in args]
    sys.path.insert(0, str(script.parent))
    opengl_shim.install()
    pygame_shim.install()
    undo_time = _virtual_time(session.clock)
    os._exit = _hard_exit
    status = 0
    try:
        runpy.run_path(str(script), run_name="__main__")
    except S.StopRun:
        status = 0
    except S.HardExit as e:
        status = e.status
    except SystemExit as e:
        status = _exit_status(e.code)
    except KeyboardInterrupt:
        status = 130
    except BaseException as e:
        _script_traceback(e, script)
        status = 1
    finally:
        os._exit = saved_exit
        undo_time()
        sys.argv, sys.path[:] = saved_argv, saved_path
        missing = set(opengl_shim.MISSING)
        opengl_shim.uninstall()
        pygame_shim.uninstall()
        GLUT.reset()
        S.end_session()
    if missing:
        S.warn("the script called functions pyfixedgl does not implement yet: "
               + ", ".join(sorted(missing)))
    return RunResult(status, list(session.paths), missing)


def _parser():
    p = argparse.ArgumentParser(prog="pyfixedgl", description="pyfixedgl: fixed-function OpenGL "
                                "1.x in Python, pixel-matched to Mesa's llvmpipe.")
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser(
        "run", help="run an unchanged PyOpenGL (GLUT or pygame) program and write its frames",
        description=__doc__.split("\n\n", 1)[1], formatter_class=argparse.RawDescriptionHelpFormatter,
        allow_abbrev=False)
    r.add_argument("--frames", type=int, default=None, metavar="N",
                   help="end the run after N frames (default 1; 0 = no limit)")
    r.add_argument("--out", default=None, metavar="DIR",
                   help="write DIR/frame_0000.png, ... (default ./frames; old frame_*.png there "
                        "are removed)")
    r.add_argument("--size", default=None, metavar="WxH",
                   help="give every window this size instead of the one the script asks for")
    r.add_argument("--keys", default="", metavar="KEYS", help=USAGE_KEYS)
    r.add_argument("--mode", default=None, choices=("mesa", "exact", "fast"),
                   help="arithmetic mode (default: env PYFIXEDGL_MODE, else mesa)")
    r.add_argument("script", metavar="SCRIPT")
    r.add_argument("args", nargs="*", metavar="ARGS",
                   help="the script's arguments; options above may come before or after SCRIPT, "
                        "and everything after '--' goes to the script")
    # listed for --help; main() hands "compare ..." to pyfixedgl/compare.py's own parser
    sub.add_parser("compare", add_help=False,
                   help="run SCRIPT on pyfixedgl and on Mesa and write an HTML report of the "
                        "differences (see: python -m pyfixedgl compare --help)")
    return p


def _parse(argv):
    """Runner options anywhere; the rest, and all after '--', are the script's arguments."""
    argv = list(sys.argv[1:] if argv is None else argv)
    tail = []
    if "--" in argv:
        cut = argv.index("--")
        argv, tail = argv[:cut], argv[cut + 1:]
    opts, extra = _parser().parse_known_args(argv)
    opts.args = list(opts.args) + extra + tail
    return opts


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["compare"]:                 # pyfixedgl against Mesa: pyfixedgl/compare.py
        from .compare import main as compare_main
        return compare_main(argv[1:])
    opts = _parse(argv)
    live = bool(os.environ.get("DISPLAY")) and opts.out is None
    frames = opts.frames if opts.frames is not None else (0 if live else 1)
    try:
        S.parse_keys(opts.keys)
        S.parse_size(opts.size)
    except ValueError as e:
        print(f"pyfixedgl: {e}", file=sys.stderr)
        return 2
    result = run(opts.script, opts.args, frames=frames, out=opts.out or "frames", size=opts.size,
                 keys=opts.keys, mode=opts.mode, live=live)
    if result.paths:
        S.warn(f"{len(result.paths)} frame(s) written to {result.paths[0].parent}")
    return result.status


if __name__ == "__main__":
    sys.exit(main())
