"""pygame for OpenGL lecture programs, headless: ``set_mode`` gives a pyfixedgl context and
``flip`` ends a frame.

Under the runner, ``import pygame`` gets either
- the real pygame (when installed), started with ``SDL_VIDEODRIVER=dummy``, with only its
  display, event, time, key and mouse parts replaced by the ones below; or
- a minimal fake ``pygame`` package (``pygame.locals``, ``pygame.display``, ``.event``,
  ``.time``, ``.key``, ``.mouse``, ``.font``), so the runner never needs pygame.

``pygame.display.set_mode(size, DOUBLEBUF | OPENGL)`` creates a ``pyfixedgl.Context`` of
that size (or the runner's --size); ``pygame.display.flip()`` ends a frame;
``pygame.event.get()`` returns the KEYDOWN/KEYUP events of --keys and, once the frames are
all taken, a QUIT event.  ``pygame.time.Clock().tick(fps)``, ``pygame.time.wait`` and
``get_ticks`` run on the session's virtual clock (each frame is 1/60 s).
"""
import importlib.abc
import importlib.machinery
import os
import sys
import types

from ..GLUT.window import SCREEN as _SCREEN     # (the reference X server's screen)
from .session import current_session

PREFIX = "pygame"

# pygame 2 (SDL2) values
EVENTS = dict(NOEVENT=0, QUIT=256, ACTIVEEVENT=32768, KEYDOWN=768, KEYUP=769, MOUSEMOTION=1024,
              MOUSEBUTTONDOWN=1025, MOUSEBUTTONUP=1026, MOUSEWHEEL=1027, VIDEORESIZE=32769,
              VIDEOEXPOSE=32770, WINDOWEVENT=512, USEREVENT=32866, TEXTINPUT=771)
FLAGS = dict(SWSURFACE=0, HWSURFACE=1, ASYNCBLIT=4, OPENGL=2, OPENGLBLIT=10, RESIZABLE=16,
             NOFRAME=32, SCALED=512, SHOWN=0, HIDDEN=128, DOUBLEBUF=0x40000000,
             FULLSCREEN=-0x80000000, HWPALETTE=0x20000000, ANYFORMAT=0x10000000,
             GL_DOUBLEBUFFER=5, GL_DEPTH_SIZE=6, GL_MULTISAMPLEBUFFERS=13, GL_MULTISAMPLESAMPLES=14,
             GL_RED_SIZE=0, GL_GREEN_SIZE=1, GL_BLUE_SIZE=2, GL_ALPHA_SIZE=3, GL_STENCIL_SIZE=7,
             GL_CONTEXT_MAJOR_VERSION=17, GL_CONTEXT_MINOR_VERSION=18, GL_CONTEXT_PROFILE_MASK=21,
             GL_CONTEXT_PROFILE_COMPATIBILITY=2, GL_CONTEXT_PROFILE_CORE=1,
             KMOD_NONE=0, KMOD_LSHIFT=1, KMOD_RSHIFT=2, KMOD_SHIFT=3, KMOD_LCTRL=64, KMOD_RCTRL=128,
             KMOD_CTRL=192, KMOD_LALT=256, KMOD_RALT=512, KMOD_ALT=768)
_SCANCODE_KEYS = dict(RIGHT=79, LEFT=80, DOWN=81, UP=82, INSERT=73, HOME=74, PAGEUP=75, END=77,
                      PAGEDOWN=78, LSHIFT=225, RSHIFT=229, LCTRL=224, RCTRL=228, LALT=226, RALT=230,
                      KP_MINUS=86, KP_PLUS=87, KP_ENTER=88,
                      **{f"F{i}": 57 + i for i in range(1, 13)})
KEYS = {f"K_{name}": (1 << 30) | code for name, code in _SCANCODE_KEYS.items()}
KEYS.update({f"K_{c}": ord(c) for c in "abcdefghijklmnopqrstuvwxyz0123456789"})
KEYS.update(K_BACKSPACE=8, K_TAB=9, K_RETURN=13, K_ESCAPE=27, K_SPACE=32, K_DELETE=127,
            K_PLUS=43, K_MINUS=45, K_EQUALS=61, K_COMMA=44, K_PERIOD=46, K_SLASH=47,
            K_COLON=58, K_SEMICOLON=59, K_LEFTBRACKET=91, K_RIGHTBRACKET=93, K_UNKNOWN=0)
_SESSION_SPECIAL = {"PAGE_UP": "PAGEUP", "PAGE_DOWN": "PAGEDOWN"}


class Event:
    """pygame.event.Event: a type and attributes."""

    def __init__(self, type, dict=None, **attrs):
        self.type = type
        self.__dict__.update(dict or {}, **attrs)

    @property
    def dict(self):
        return {k: v for k, v in self.__dict__.items() if k != "type"}

    def __repr__(self):
        return f"<Event({self.type}-{self.dict})>"


class Surface:
    """What set_mode returns: a size; blits and fills do nothing (GL draws)."""

    def __init__(self, size):
        self.size = tuple(size)

    def get_size(self):
        return self.size

    def get_width(self):
        return self.size[0]

    def get_height(self):
        return self.size[1]

    def get_rect(self):
        return (0, 0) + self.size

    def fill(self, *args, **kwargs):
        return None

    def blit(self, *args, **kwargs):
        return None

    def convert(self, *args):
        return self

    convert_alpha = convert


class Shim:
    """The state behind the replaced functions: one display, the keys held, the queue."""

    def __init__(self, consts):
        self.k = consts                 # the pygame (or fake) module holding the constants
        self.ctx = None
        self.surface = None
        self.caption = ("pygame window", "pygame window")
        self.queue = []
        self.held = set()
        self.release = []               # key codes to release after the next flip
        self.quit_sent = False
        self.timers = {}                # event type -> [period_ms, next_ms]
        self.gl_attributes = {}         # gl_set_attribute's values, for the next set_mode

    # -- display
    def set_mode(self, size=(0, 0), flags=0, depth=0, display=0, vsync=0):
        from ..context import Context
        s = current_session()
        w, h = (int(size[0]) or 640, int(size[1]) or 480)
        w, h = s.window_size(w, h)
        if self.ctx is None or (self.ctx.width, self.ctx.height) != (w, h):
            # (SDL's GL attribute SDL_GL_DOUBLEBUFFER follows the DOUBLEBUF flag.)  The visual
            # Mesa's GLX gives SDL (measured under Xvfb): no stencil buffer and a 32-bit depth
            # buffer unless GL_STENCIL_SIZE is asked for, then 8 bits of stencil and 24 of depth
            stencil = self.gl_attributes.get(FLAGS["GL_STENCIL_SIZE"], 0) > 0
            self.ctx = Context(w, h, mode=s.mode, double_buffered=bool(flags & 0x40000000),
                               stencil_bits=8 if stencil else 0, depth_bits=24 if stencil else 32)
        self.ctx.make_current()
        self.surface = Surface((w, h))
        return self.surface

    def gl_set_attribute(self, attr, value):
        self.gl_attributes[int(attr)] = int(value)

    def gl_get_attribute(self, attr):
        return self.gl_attributes.get(int(attr), 0)

    def flip(self, *args):
        if self.ctx is None:
            raise RuntimeError("pygame.error: video system not initialized (call set_mode first)")
        current_session().end_frame(self.ctx)
        for key in self.release:
            self.held.discard(key)
            self.queue.append(Event(self.k.KEYUP, key=key, mod=0, scancode=0, unicode=""))
        self.release = []

    def set_caption(self, title, icontitle=None):
        self.caption = (title, icontitle or title)

    def get_caption(self):
        return self.caption

    def get_surface(self):
        return self.surface

    # -- events
    def _key_event(self, key):
        k = self.k
        if key.special is not None:
            code = getattr(k, "K_" + _SESSION_SPECIAL.get(key.special, key.special))
            return Event(k.KEYDOWN, key=code, mod=0, scancode=code & 0x3FF, unicode="")
        ch = key.char.decode("latin-1")
        mod = k.KMOD_SHIFT if ch.isupper() else 0
        return Event(k.KEYDOWN, key=ord(ch.lower()), mod=mod, scancode=0, unicode=ch)

    def pump(self):
        s = current_session()
        for key in s.due_keys():
            ev = self._key_event(key)
            self.queue.append(ev)
            self.held.add(ev.key)
            self.release.append(ev.key)
        now = s.clock.millis
        for etype, timer in self.timers.items():
            if now >= timer[1]:
                self.queue.append(Event(etype))
                timer[1] = now + timer[0]
        if s.done and not self.quit_sent:
            self.quit_sent = True
            self.queue.append(Event(self.k.QUIT))

    def get(self, eventtype=None, pump=True, exclude=None):
        if pump:
            self.pump()
        take = self._matching(eventtype)
        out = [e for e in self.queue if take(e)]
        self.queue = [e for e in self.queue if not take(e)]
        return out

    def _matching(self, eventtype):
        if eventtype is None:
            return lambda e: True
        types_ = set(eventtype) if isinstance(eventtype, (list, tuple, set)) else {eventtype}
        return lambda e: e.type in types_

    def poll(self):
        self.pump()
        return self.queue.pop(0) if self.queue else Event(self.k.NOEVENT)

    def wait(self, timeout=0):
        self.pump()
        if not self.queue:
            current_session().clock.next_tick()
            self.pump()
        return self.queue.pop(0) if self.queue else Event(self.k.NOEVENT)

    def peek(self, eventtype=None, pump=True):
        if pump:
            self.pump()
        take = self._matching(eventtype)
        return any(take(e) for e in self.queue)

    def post(self, event):
        self.queue.append(event)
        return True

    def clear(self, eventtype=None, pump=True):
        self.get(eventtype, pump)

    def set_timer(self, event, millis, loops=0):
        etype = getattr(event, "type", event)
        if millis <= 0:
            self.timers.pop(etype, None)
        else:
            self.timers[etype] = [int(millis), current_session().clock.millis + int(millis)]

    # -- keys and mouse
    def get_pressed(self):
        held = frozenset(self.held)

        class ScancodeWrapper(tuple):
            def __getitem__(self, key):
                return key in held
        return ScancodeWrapper([False] * 512)


class Clock:
    """pygame.time.Clock on the virtual clock."""

    def __init__(self):
        self.last = current_session().clock.now
        self.elapsed = 0

    def tick(self, framerate=0):
        clock = current_session().clock
        if framerate:
            clock.advance_to(self.last + 1.0 / framerate)
        self.elapsed = int(round((clock.now - self.last) * 1000))
        self.last = clock.now
        return self.elapsed

    tick_busy_loop = tick

    def get_time(self):
        return self.elapsed

    get_rawtime = get_time

    def get_fps(self):
        return 1000.0 / self.elapsed if self.elapsed else 0.0


def _wait(milliseconds):
    current_session().clock.advance(int(milliseconds) / 1000.0)
    return int(milliseconds)


def _ignore(*args, **kwargs):
    return None


def functions(shim):
    """{submodule: {name: function}}: what replaces (or makes up) pygame's parts."""
    return {
        "display": dict(set_mode=shim.set_mode, flip=shim.flip, update=shim.flip,
                        set_caption=shim.set_caption, get_caption=shim.get_caption,
                        get_surface=shim.get_surface, init=_ignore, quit=_ignore,
                        get_init=lambda: True, gl_set_attribute=shim.gl_set_attribute,
                        gl_get_attribute=shim.gl_get_attribute, set_icon=_ignore,
                        toggle_fullscreen=lambda: 0, iconify=lambda: False,
                        get_driver=lambda: "pyfixedgl", list_modes=lambda *a, **k: [_SCREEN],
                        Info=lambda: types.SimpleNamespace(current_w=_SCREEN[0], current_h=_SCREEN[1],
                                                           hw=False, wm=True, bitsize=32),
                        get_active=lambda: True),
        "event": dict(get=shim.get, poll=shim.poll, wait=shim.wait, pump=shim.pump, peek=shim.peek,
                      post=shim.post, clear=shim.clear, set_grab=_ignore, get_grab=lambda: False,
                      set_allowed=_ignore, set_blocked=_ignore, get_blocked=lambda t: False,
                      Event=Event, event_name=lambda t: str(t)),
        "time": dict(Clock=Clock, wait=_wait, delay=_wait, set_timer=shim.set_timer,
                     get_ticks=lambda: current_session().clock.millis),
        "key": dict(get_pressed=shim.get_pressed, get_mods=lambda: 0, set_repeat=_ignore,
                    get_repeat=lambda: (0, 0), get_focused=lambda: True,
                    name=lambda key: chr(key) if 0 < key < 128 else str(key)),
        "mouse": dict(get_pos=lambda: (0, 0), get_pressed=lambda num_buttons=3: (False,) * num_buttons,
                      get_rel=lambda: (0, 0), set_visible=lambda v: True, set_pos=_ignore,
                      get_focused=lambda: True),
    }


def _font_missing(*args, **kwargs):
    raise NotImplementedError("pygame.font is not available under pyfixedgl's fake pygame")


def build_fake():
    """The fake pygame package and its submodules, as {name: module}."""
    consts = dict(EVENTS, **FLAGS, **KEYS)
    pkg = types.ModuleType(PREFIX, "pyfixedgl's minimal stand-in for pygame (no pygame installed)")
    pkg.__path__ = []
    pkg.__dict__.update(consts)
    shim = Shim(pkg)
    mods = {PREFIX: pkg}
    for sub, funcs in functions(shim).items():
        mods[f"{PREFIX}.{sub}"] = types.ModuleType(f"{PREFIX}.{sub}")
        mods[f"{PREFIX}.{sub}"].__dict__.update(funcs)
    mods[f"{PREFIX}.font"] = types.ModuleType(f"{PREFIX}.font")
    mods[f"{PREFIX}.font"].__dict__.update(init=_ignore, quit=_ignore, get_init=lambda: True,
                                           Font=_font_missing, SysFont=_font_missing)
    for sub in ("locals", "constants"):
        mods[f"{PREFIX}.{sub}"] = types.ModuleType(f"{PREFIX}.{sub}")
        mods[f"{PREFIX}.{sub}"].__dict__.update(consts)
    for name, m in mods.items():
        if name != PREFIX:
            setattr(pkg, name.rpartition(".")[2], m)
    pkg.__dict__.update(init=lambda: (6, 0), quit=_ignore, get_init=lambda: True,
                        error=RuntimeError, Surface=Surface, version=types.SimpleNamespace(ver="2.6.1-pyfixedgl"),
                        get_sdl_version=lambda: (2, 28, 0), Rect=lambda *a: tuple(a))
    return mods


def patch_real(pygame):
    """Replace the display/event/time/key/mouse parts of the real pygame."""
    shim = Shim(pygame)
    for sub, funcs in functions(shim).items():
        mod = getattr(pygame, sub)
        for name, func in funcs.items():
            if name != "Event":
                setattr(mod, name, func)


class _PatchingLoader(importlib.abc.Loader):
    def __init__(self, real):
        self.real = real

    def create_module(self, spec):
        return self.real.create_module(spec)

    def exec_module(self, module):
        self.real.exec_module(module)
        patch_real(module)


class PygameFinder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    def __init__(self):
        # PYFIXEDGL_FAKE_PYGAME=1: use the built-in stand-in even when pygame is installed
        forced = os.environ.get("PYFIXEDGL_FAKE_PYGAME", "") not in ("", "0")
        self.real = None if forced else importlib.machinery.PathFinder.find_spec(PREFIX)
        self.fake = None if self.real else build_fake()

    def find_spec(self, fullname, path=None, target=None):
        if self.real is not None:
            if fullname == PREFIX:
                spec = importlib.machinery.PathFinder.find_spec(PREFIX)
                spec.loader = _PatchingLoader(spec.loader)
                return spec
            return None
        if fullname in self.fake:
            return importlib.machinery.ModuleSpec(fullname, self, is_package=fullname == PREFIX)
        return None

    def create_module(self, spec):
        return self.fake[spec.name]

    def exec_module(self, module):
        pass


def install():
    if any(isinstance(f, PygameFinder) for f in sys.meta_path):
        return
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    os.environ.setdefault("SDL_AUDIODRIVER", "dummy")
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    for name in [n for n in sys.modules if n == PREFIX or n.startswith(PREFIX + ".")]:
        del sys.modules[name]
    sys.meta_path.insert(0, PygameFinder())


def uninstall():
    sys.meta_path[:] = [f for f in sys.meta_path if not isinstance(f, PygameFinder)]
    for name in [n for n in sys.modules if n == PREFIX or n.startswith(PREFIX + ".")]:
        del sys.modules[name]
