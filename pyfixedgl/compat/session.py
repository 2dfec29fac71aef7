"""One run of a windowed program: where frames go, how many, which keys, what time it is.

GLUT (``pyfixedgl.GLUT``) and the pygame shim end frames here; the runner
(``python -m pyfixedgl run``) configures the session from its options.  A program that
uses ``pyfixedgl.GLUT`` without the runner gets a session from the environment:

    PYFIXEDGL_FRAMES  frames to take before the run ends (default 1)
    PYFIXEDGL_OUT     directory for frame_0000.png, ... (default ./frames)
    PYFIXEDGL_SIZE    WxH: every window gets this size instead of the one it asks for
    PYFIXEDGL_KEYS    key presses, the --keys syntax below
    PYFIXEDGL_MODE    arithmetic mode of the contexts: mesa (default), exact or fast

Frames are numbered from 0 and written as soon as they end.  When the last one is taken
the session is ``done``: the GLUT main loop stops after the current callback and
``pygame.event.get`` returns QUIT; one more frame after that raises ``StopRun``.

Time is virtual (``VirtualClock``): each frame ends on the next 1/60 s tick, so
animations are the same on every machine and every run.

--keys syntax: comma-separated ``FRAME:KEY`` items, ``"2:a,3:x,5:KEY_LEFT"``.  The key is
pressed just before frame FRAME is drawn (so frame_0002.png shows the effect of 'a').
KEY is one character, several characters (typed in order), a GLUT special key
(KEY_LEFT, KEY_UP, KEY_F1, KEY_PAGE_UP, KEY_HOME, ...) or one of ESC, SPACE, ENTER,
TAB, BACKSPACE, DELETE, COMMA, COLON.  Keys due at a frame a program never reaches
(it draws once and waits) are pressed while it waits, one at a time.
"""
import os
import sys
from pathlib import Path

FRAME_RATE = 60
NAMED_KEYS = {"ESC": b"\x1b", "ESCAPE": b"\x1b", "SPACE": b" ", "ENTER": b"\r",
              "RETURN": b"\r", "TAB": b"\t", "BACKSPACE": b"\x08", "DELETE": b"\x7f",
              "COMMA": b",", "COLON": b":"}
SPECIAL_KEYS = ("F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8", "F9", "F10", "F11", "F12",
                "LEFT", "UP", "RIGHT", "DOWN", "PAGE_UP", "PAGE_DOWN", "HOME", "END", "INSERT")


class StopRun(BaseException):
    """The run has all its frames: raised by a frame end past the last one."""


class HardExit(BaseException):
    """``os._exit(status)`` called by the script while the runner runs it."""

    def __init__(self, status):
        super().__init__(status)
        self.status = status


class Key:
    """A key press: ``char`` (bytes of length 1) or ``special`` (a SPECIAL_KEYS name)."""

    def __init__(self, char=None, special=None):
        self.char, self.special = char, special

    def __repr__(self):
        return f"Key({self.char!r})" if self.char is not None else f"Key(KEY_{self.special})"


def parse_keys(text):
    """``"2:a,5:KEY_LEFT"`` -> [(2, Key(b'a')), (5, Key(KEY_LEFT))], sorted by frame."""
    out = []
    for item in (text or "").split(","):
        item = item.strip()
        if not item:
            continue
        frame, sep, name = item.partition(":")
        if not sep or not frame.strip().isdigit() or not name:
            raise ValueError(f"--keys item {item!r} is not FRAME:KEY (e.g. 2:a or 5:KEY_LEFT)")
        frame = int(frame)
        if name.upper().startswith("KEY_") and name[4:].upper() in SPECIAL_KEYS:
            out.append((frame, Key(special=name[4:].upper())))
        elif name.upper() in NAMED_KEYS:
            out.append((frame, Key(char=NAMED_KEYS[name.upper()])))
        else:
            out.extend((frame, Key(char=bytes([b]))) for b in name.encode("latin-1"))
    out.sort(key=lambda fk: fk[0])
    return out


def parse_size(text):
    """``"320x240"`` -> (320, 240); None for None or ''."""
    if not text:
        return None
    w, sep, h = text.lower().partition("x")
    if not sep or not w.isdigit() or not h.isdigit() or int(w) < 1 or int(h) < 1:
        raise ValueError(f"size {text!r} is not WxH (e.g. 400x300)")
    return int(w), int(h)


class VirtualClock:
    """Seconds since the run began; advanced by frames, sleeps and waits, never by the CPU."""

    def __init__(self):
        self.now = 0.0

    def advance(self, seconds):
        if seconds > 0:
            self.now += float(seconds)

    def next_tick(self):
        """Move to the next 1/FRAME_RATE boundary strictly after now (a vsync)."""
        k = int(self.now * FRAME_RATE + 1e-9) + 1
        self.now = k / FRAME_RATE

    def advance_to(self, t):
        self.now = max(self.now, float(t))

    @property
    def millis(self):
        return int(self.now * 1000.0 + 1e-6)


class Session:
    def __init__(self, frames=1, out="frames", size=None, keys=(), mode="mesa", live=None):
        self.max_frames = int(frames)
        self.out = Path(out) if out is not None else None
        self.size = size
        self.keys = list(keys)
        self.mode = mode
        self.live = live              # a viewer with show(pixels) and poll(block) (compat/live.py)
        self.clock = VirtualClock()
        self.frames_taken = 0
        self.paths = []
        self.flushes = 0              # glFlush/glFinish calls seen (the OpenGL shim counts them)
        self.track_flush = False      # True when the shim counts them
        self.closed = False           # the live window was closed
        self._out_ready = False

    @classmethod
    def from_environment(cls):
        env = os.environ
        return cls(frames=int(env.get("PYFIXEDGL_FRAMES", "1") or 1),
                   out=env.get("PYFIXEDGL_OUT") or "frames",
                   size=parse_size(env.get("PYFIXEDGL_SIZE")),
                   keys=parse_keys(env.get("PYFIXEDGL_KEYS")),
                   mode=env.get("PYFIXEDGL_MODE") or "mesa")

    @property
    def done(self):
        return self.closed or (self.max_frames > 0 and self.frames_taken >= self.max_frames)

    def window_size(self, w, h):
        return self.size if self.size else (int(w), int(h))

    def due_keys(self, force_one=False):
        """Keys due before the next frame; with force_one, at least the next key if any."""
        due = []
        while self.keys and (self.keys[0][0] <= self.frames_taken or (force_one and not due)):
            due.append(self.keys.pop(0)[1])
        if self.live is not None:
            due.extend(self.live.poll(block=force_one and not due))
            self.closed = self.closed or self.live.closed
        return due

    def end_frame(self, ctx):
        """A frame ends: write it, count it, move the clock to the next tick."""
        if self.done:
            raise StopRun()
        if self.out is not None:
            if not self._out_ready:
                self.out.mkdir(parents=True, exist_ok=True)
                for old in self.out.glob("frame_*.png"):
                    old.unlink()
                self._out_ready = True
            path = self.out / f"frame_{self.frames_taken:04d}.png"
            ctx.save(str(path))
            self.paths.append(path)
        if self.live is not None:
            if not self.live.show(ctx.pixels()):
                self.closed = True
        self.frames_taken += 1
        self.clock.next_tick()


_session = None


def current_session():
    """The session of this run (made from the environment when no runner made one)."""
    global _session
    if _session is None:
        _session = Session.from_environment()
    return _session


def begin_session(session):
    global _session
    _session = session
    return session


def end_session():
    global _session
    _session = None


def warn(msg):
    print(f"pyfixedgl: {msg}", file=sys.stderr)
