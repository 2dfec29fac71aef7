"""Headless GLUT windows and main loop, in freeglut's order of events, on a virtual clock.

A window is a ``pyfixedgl.Context`` of the window's size.  ``glutMainLoop`` runs freeglut's
loop -- input, timers, reshape, display, idle -- one 1/60 s tick at a time; a frame ends at
``glutSwapBuffers`` (or, for a GLUT_SINGLE window, when a display callback that called
glFlush/glFinish returns) and is written by the session (``pyfixedgl.compat.session``: where,
how many, which keys).  When the session has its frames, or ``glutLeaveMainLoop`` is
called, the loop stops and -- as freeglut does by default (GLUT_ACTION_EXIT) -- exits with
status 0; ``glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS)``
makes it return instead.  A program whose windows will never change again (no idle, no
timer, no redisplay, no key left to press) ends there too.
"""
import re
import sys

from . import _constants as K
from ..compat.session import current_session, warn

# the screen of the reference X server (conformance/whole_program.py's Xvfb -screen 0
# 1280x1024x24; freeglut reports 325 x 260 mm for it): glutGet(GLUT_SCREEN_*), and the
# size glutFullScreen gives
SCREEN = (1280, 1024)
SCREEN_MM = (325, 260)
SPECIAL_CODES = {name: getattr(K, "GLUT_KEY_" + name) for name in (
    "F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8", "F9", "F10", "F11", "F12", "LEFT", "UP",
    "RIGHT", "DOWN", "PAGE_UP", "PAGE_DOWN", "HOME", "END", "INSERT")}
MAX_TICKS_WITHOUT_FRAME = 600          # 10 s of virtual time with idle running and no frame
CALLBACKS = ("Display", "Reshape", "Keyboard", "KeyboardUp", "Special", "SpecialUp", "Mouse",
             "Motion", "PassiveMotion", "Visibility", "Entry", "WindowStatus", "Close",
             "MouseWheel")


# GL_STENCIL_BITS of a window made without GLUT_STENCIL (what Mesa's GLX visual under
# Xvfb gives freeglut then)
NO_STENCIL_BITS = 0


def window_depth_bits(mode):
    """The depth bits of a GLUT window of display mode ``mode`` (see Window)."""
    if mode & K.GLUT_STENCIL:
        return 24
    return 32 if mode & K.GLUT_DEPTH else 0


class Window:
    def __init__(self, wid, title, size, position, mode, session):
        from ..context import Context
        self.id = wid
        self.title = title
        self.width, self.height = session.window_size(*size)
        self.position = position
        self.mode = mode
        # GLUT_STENCIL asks for a visual with a stencil buffer (freeglut fgChooseFBConfig),
        # GLUT_ACCUM one with an accumulation buffer.  The depth buffer of the visual Mesa's
        # GLX gives (llvmpipe under Xvfb, measured with GL_DEPTH_BITS): 24 bits with
        # GLUT_STENCIL, 32 with GLUT_DEPTH alone, none without either
        self.ctx = Context(self.width, self.height, mode=session.mode,
                           stencil_bits=8 if mode & K.GLUT_STENCIL else NO_STENCIL_BITS,
                           depth_bits=window_depth_bits(mode),
                           accum_bits=16 if mode & K.GLUT_ACCUM else 0,
                           alpha_bits=8 if mode & K.GLUT_ALPHA else 0,
                           double_buffered=bool(mode & K.GLUT_DOUBLE))
        self.ctx.fb.srgb = True       # (Mesa's GLX visuals: pipeline/accum.py)
        self.callbacks = dict.fromkeys(CALLBACKS)
        # the reshape callbacks still to deliver, with their sizes: the window's first,
        # then one per change of its geometry (resize_async)
        self.reshapes = [(self.width, self.height)]
        self.reshapes_after_display = []     # [(size, displays started when asked)]
        self.resizes_after_display = []      # glutFullScreenToggle's way back: [(size, displays)]
        self.displays = 0                    # display callbacks started
        self.frames_ended = 0                # frames this window ended (swaps)
        self.needs_display = True
        self.needs_visibility = True
        self.saved_size = None        # the size before glutFullScreen (None: not full screen)

    @property
    def double_buffered(self):
        return bool(self.mode & K.GLUT_DOUBLE)

    def sync_drawable(self):
        """The GL drawable takes the window's size, if it differs: the context gets a new
        framebuffer of that size (GL state is kept)."""
        from ..framebuffer import Framebuffer
        ctx = self.ctx
        if (ctx.width, ctx.height) == (self.width, self.height):
            return
        ctx.flush_vertices()
        ctx.width, ctx.height = self.width, self.height
        srgb = ctx.fb.srgb
        ctx.fb = Framebuffer(self.width, self.height, ctx.fb.stencil_bits, ctx.fb.double_buffered,
                             ctx.fb.depth_bits, ctx.fb.alpha_bits)
        ctx.fb.srgb = srgb
        ctx.apply_color_buffers()
        ctx.state_serial += 1      # the viewport transform's y flip follows the height
        ctx.base_serial += 1

    def resize_async(self, w, h):
        """glutReshapeWindow / glutFullScreen: freeglut asks the X server, which resizes the
        window at once (glutGet sees the new size), but its ConfigureNotify is handled
        after the next redisplay, and Mesa's drawable (drisw) takes the new size only at the
        first draw after a buffer swap (a swap invalidates it; glXMakeCurrent in
        glutCreateWindow sized it).  Measured under Xvfb: the next display callback draws
        with the old viewport (into the new size if a frame ended since), then the reshape
        callback comes, then another display (a change asked for inside a display callback
        waits for the display after that one); a reshape still pending from before (the
        window's first, when glutFullScreen is called before glutMainLoop) keeps its old
        size and comes first."""
        if (int(w), int(h)) == (self.width, self.height):
            return
        self.width, self.height = int(w), int(h)
        self.needs_display = True
        self.reshapes_after_display.append(((self.width, self.height), self.displays))


class State:
    """Everything glutInit* and glutCreateWindow set; one per process, reset by the runner."""

    def __init__(self):
        self.initialized = False
        self.display_mode = K.GLUT_RGBA | K.GLUT_SINGLE | K.GLUT_DEPTH   # freeglut's default
        self.init_size = (300, 300)
        self.init_position = (-1, -1)
        self.windows = {}
        self.current = None
        self.next_id = 1
        self.idle = None
        self.timers = []               # [deadline_seconds, sequence, func, value]
        self.timer_seq = 0
        self.running = False
        self.leave = False
        self.action_on_close = K.GLUT_ACTION_EXIT
        self.modifiers = 0
        self.mouse = (0, 0)
        self.game_mode = (-1, -1, -1, -1)    # glutGameModeString: width, height, bpp, rate
        self.game_window = None


state = State()


def reset():
    """Forget every window and callback (the runner calls this before each script)."""
    global state
    state = State()


def _window(required=True):
    w = state.windows.get(state.current)
    if w is None and required:
        raise RuntimeError("freeglut: no current window (call glutCreateWindow first)")
    return w


def _title(title):
    if isinstance(title, (bytes, bytearray)):
        return bytes(title).decode("latin-1")
    return str(title)


# -- initialisation -----------------------------------------------------------------

_GLUT_OPTIONS_WITH_VALUE = (b"-display", b"-geometry")
_GLUT_FLAGS = (b"-direct", b"-indirect", b"-iconic", b"-gldebug", b"-sync")


def glutInit(*args):
    """PyOpenGL's glutInit: argv as a list, as separate strings, or nothing; returns the
    arguments freeglut leaves (bytes), ``[b'foo']`` when given none."""
    if args and isinstance(args[0], int):
        args = args[1:]
    elif len(args) == 1 and not isinstance(args[0], (str, bytes)):
        args = tuple(args[0])
    argv = [a if isinstance(a, bytes) else str(a).encode() for a in args] or [b"foo"]
    state.initialized = True
    out, i = [], 0
    while i < len(argv):
        a = argv[i]
        if i and a in _GLUT_OPTIONS_WITH_VALUE and i + 1 < len(argv):
            if a == b"-geometry":
                _geometry(argv[i + 1].decode("latin-1"))
            i += 2
            continue
        if not (i and a in _GLUT_FLAGS):
            out.append(a)
        i += 1
    return out


def _geometry(spec):
    size, _, pos = spec.partition("+")
    if "x" in size:
        w, h = size.split("x", 1)
        if w.isdigit() and h.isdigit():
            state.init_size = (int(w), int(h))
    if pos:
        x, _, y = pos.partition("+")
        if x.lstrip("-").isdigit() and y.lstrip("-").isdigit():
            state.init_position = (int(x), int(y))


def glutInitDisplayMode(mode):
    state.display_mode = int(mode)


def glutInitDisplayString(string):
    state.display_mode = (state.display_mode | K.GLUT_DOUBLE
                          if b"double" in (string if isinstance(string, bytes) else string.encode())
                          else state.display_mode)


def glutInitWindowSize(width, height):
    state.init_size = (int(width), int(height))


def glutInitWindowPosition(x, y):
    state.init_position = (int(x), int(y))


def _ignore(*args, **kwargs):
    return None


glutInitContextVersion = glutInitContextFlags = glutInitContextProfile = _ignore


# -- windows --------------------------------------------------------------------------

def glutCreateWindow(title=b""):
    wid = state.next_id
    state.next_id += 1
    state.windows[wid] = Window(wid, _title(title), state.init_size, state.init_position,
                                state.display_mode, current_session())
    state.current = wid
    return wid


def glutCreateSubWindow(win, x, y, width, height):
    saved = state.init_size
    state.init_size = (width, height)
    try:
        return glutCreateWindow(b"")
    finally:
        state.init_size = saved


def glutDestroyWindow(window):
    state.windows.pop(int(window), None)
    if state.current == int(window):
        state.current = next(iter(state.windows), None)
        if state.current is not None:
            state.windows[state.current].ctx.make_current()


def glutSetWindow(window):
    w = state.windows.get(int(window))
    if w is not None:
        state.current = w.id
        w.ctx.make_current()


def glutGetWindow():
    return state.current or 0


def glutSetWindowTitle(title):
    w = _window(False)
    if w is not None:
        w.title = _title(title)


glutSetIconTitle = glutSetWindowTitle


def glutReshapeWindow(width, height):
    w = _window()
    if w.saved_size is not None:
        # freeglut leaves full screen first, back to the size before it (measured: a
        # glutReshapeWindow of a full-screen window gives that size, not the one asked)
        width, height = w.saved_size
        w.saved_size = None
    w.resize_async(width, height)


def glutFullScreen():
    """The window takes the whole screen (the reference X server's: SCREEN, or the
    runner's --size), as freeglut does without a window manager; reshape as
    Window.resize_async."""
    w = _window()
    if w.saved_size is None:
        w.saved_size = (w.width, w.height)
        w.resize_async(*current_session().window_size(*SCREEN))


def glutLeaveFullScreen():
    """Back to the size before glutFullScreen -- one display later than going full screen
    (measured with glutFullScreenToggle under Xvfb: the display after the call still has
    the full size, the one after that the old size with the old viewport, then the reshape)."""
    w = _window()
    if w.saved_size is not None:
        size, w.saved_size = w.saved_size, None
        w.resizes_after_display.append((size, w.displays))


def glutFullScreenToggle():
    if _window().saved_size is None:
        glutFullScreen()
    else:
        glutLeaveFullScreen()


def glutPositionWindow(x, y):
    _window().position = (int(x), int(y))


def glutPostRedisplay():
    w = _window(False)
    if w is not None:
        w.needs_display = True


def glutPostWindowRedisplay(window):
    w = state.windows.get(int(window))
    if w is not None:
        w.needs_display = True


glutShowWindow = glutHideWindow = glutIconifyWindow = glutPopWindow = glutPushWindow = _ignore
glutSetCursor = glutWarpPointer = glutIgnoreKeyRepeat = glutSetKeyRepeat = _ignore
glutReportErrors = glutAttachMenu = glutDetachMenu = glutAddMenuEntry = glutAddSubMenu = _ignore
glutChangeToMenuEntry = glutChangeToSubMenu = glutRemoveMenuItem = glutDestroyMenu = _ignore
glutSetMenu = glutSetColor = glutUseLayer = glutPostOverlayRedisplay = _ignore


def glutCreateMenu(func):
    return 1


def glutGetMenu():
    return 1


# -- game mode ------------------------------------------------------------------------
# freeglut's glutGameModeString: sscanf with these formats in turn until one matches all
# its fields; each writes the fields it matched on the way (they stay; the others are -1)
_GAME_MODE_FORMATS = (("w", "x", "h", ":", "bpp", "@", "hz"), ("w", "x", "h", ":", "bpp"),
                      ("w", "x", "h", "@", "hz"), ("w", "x", "h"), (":", "bpp", "@", "hz"),
                      (":", "bpp"), ("@", "hz"))


_SCANF_INT = re.compile(r"\s*([+-]?)(0[xX][0-9a-fA-F]+|0[0-7]*|[1-9][0-9]*)")


def _scan_int(text, pos):
    """sscanf's %i at ``pos``: (value, end) or None (white space, a sign, 0x hex, 0 octal)."""
    m = _SCANF_INT.match(text, pos)
    if not m:
        return None
    digits = m.group(2)
    base = 16 if digits[:2].lower() == "0x" else (8 if digits.startswith("0") and len(digits) > 1 else 10)
    value = int(digits, base)
    return (-value if m.group(1) == "-" else value), m.end()


def _parse_game_mode(text):
    values = dict.fromkeys(("w", "h", "bpp", "hz"), -1)
    complete = False
    for fields in _GAME_MODE_FORMATS:
        pos, complete = 0, True
        for f in fields:
            if f in values:
                got = _scan_int(text, pos)
                if got is None:
                    complete = False
                    break
                values[f], pos = got
            elif text.startswith(f, pos):
                pos += len(f)
            else:
                complete = False
                break
        if complete:
            break
    return values, complete


def glutGameModeString(string):
    """Record the game mode's width x height : bits per pixel @ refresh rate (any of them
    may be left out), parsed as freeglut parses it (measured: "800x600" leaves the depth
    and rate at -1; a string it cannot parse says so and keeps what sscanf had matched:
    " 320 x 200" gives the width 320)."""
    text = _title(string)
    values, complete = _parse_game_mode(text)
    if not complete:
        sys.stderr.write(f"freeglut ({sys.argv[0] if sys.argv else ''}): unable to parse game mode "
                         f"string `{text}'\n")
    state.game_mode = tuple(values[k] for k in ("w", "h", "bpp", "hz"))


def glutGameModeGet(what):
    """The recorded game mode (-1 for what was not given), and whether it is possible and
    active.  A headless screen can take any mode, so it is always possible here (freeglut
    under the reference Xvfb cannot change the screen's mode: POSSIBLE 0 there, and
    glutEnterGameMode fails, so game-mode programs cannot be compared with Mesa)."""
    w, h, bpp, hz = state.game_mode
    win = state.windows.get(state.game_window)
    return {K.GLUT_GAME_MODE_WIDTH: w, K.GLUT_GAME_MODE_HEIGHT: h, K.GLUT_GAME_MODE_PIXEL_DEPTH: bpp,
            K.GLUT_GAME_MODE_REFRESH_RATE: hz, K.GLUT_GAME_MODE_POSSIBLE: 1,
            K.GLUT_GAME_MODE_ACTIVE: int(win is not None),
            K.GLUT_GAME_MODE_DISPLAY_CHANGED: int(win is not None)}.get(int(what), -1)


def glutEnterGameMode():
    """A full-screen window of the game mode's size (the screen's where none was given),
    made current, as freeglut makes it on a display that can change its mode; its id."""
    glutLeaveGameMode()
    w, h = state.game_mode[:2]
    saved = state.init_size
    state.init_size = (w if w > 0 else SCREEN[0], h if h > 0 else SCREEN[1])
    try:
        state.game_window = glutCreateWindow(b"FREEGLUT")
    finally:
        state.init_size = saved
    return state.game_window


def glutLeaveGameMode():
    if state.game_window is not None:
        glutDestroyWindow(state.game_window)
        state.game_window = None


def glutSwapBuffers():
    """A frame ends: the session writes the current window's pixels."""
    w = _window()
    w.frames_ended += 1
    current_session().end_frame(w.ctx)


def glutSetOption(what, value):
    if what == K.GLUT_ACTION_ON_WINDOW_CLOSE:
        state.action_on_close = int(value)


def glutGetModifiers():
    return state.modifiers


def glutExtensionSupported(name):
    return 0


def glutGet(what):
    w = _window(False)
    s = current_session()
    size = (w.width, w.height) if w else (0, 0)
    pos = w.position if w else (0, 0)
    table = {
        K.GLUT_ELAPSED_TIME: s.clock.millis,
        K.GLUT_WINDOW_WIDTH: size[0], K.GLUT_WINDOW_HEIGHT: size[1],
        K.GLUT_WINDOW_X: pos[0], K.GLUT_WINDOW_Y: pos[1],
        K.GLUT_SCREEN_WIDTH: SCREEN[0], K.GLUT_SCREEN_HEIGHT: SCREEN[1],
        K.GLUT_SCREEN_WIDTH_MM: SCREEN_MM[0], K.GLUT_SCREEN_HEIGHT_MM: SCREEN_MM[1],
        K.GLUT_INIT_WINDOW_WIDTH: state.init_size[0], K.GLUT_INIT_WINDOW_HEIGHT: state.init_size[1],
        K.GLUT_INIT_WINDOW_X: state.init_position[0], K.GLUT_INIT_WINDOW_Y: state.init_position[1],
        K.GLUT_INIT_DISPLAY_MODE: state.display_mode, K.GLUT_INIT_STATE: int(state.initialized),
        K.GLUT_WINDOW_DOUBLEBUFFER: int(bool(w and w.double_buffered)),
        # the GLX visual's sizes (measured under Xvfb for each display mode)
        K.GLUT_WINDOW_RGBA: 1, K.GLUT_WINDOW_BUFFER_SIZE: 24 + (w.ctx.fb.alpha_bits if w else 0),
        K.GLUT_WINDOW_DEPTH_SIZE: w.ctx.fb.depth_bits if w else 0,
        K.GLUT_WINDOW_RED_SIZE: 8, K.GLUT_WINDOW_GREEN_SIZE: 8, K.GLUT_WINDOW_BLUE_SIZE: 8,
        K.GLUT_WINDOW_ALPHA_SIZE: w.ctx.fb.alpha_bits if w else 0,
        K.GLUT_WINDOW_STENCIL_SIZE: w.ctx.fb.stencil_bits if w else 0, K.GLUT_WINDOW_NUM_SAMPLES: 0,
        # GLUT_ACCUM: Mesa's 16-bit signed accumulation channels (api/accum.py)
        **dict.fromkeys((K.GLUT_WINDOW_ACCUM_RED_SIZE, K.GLUT_WINDOW_ACCUM_GREEN_SIZE, K.GLUT_WINDOW_ACCUM_BLUE_SIZE,
                         K.GLUT_WINDOW_ACCUM_ALPHA_SIZE), 16 if w and w.ctx.accum_bits else 0),
        K.GLUT_WINDOW_PARENT: 0, K.GLUT_WINDOW_NUM_CHILDREN: 0, K.GLUT_WINDOW_STEREO: 0,
        K.GLUT_DISPLAY_MODE_POSSIBLE: 1, K.GLUT_WINDOW_CURSOR: 0,
        K.GLUT_ACTION_ON_WINDOW_CLOSE: state.action_on_close,
    }
    return table.get(int(what), -1)


def glutDeviceGet(what):
    return {K.GLUT_HAS_KEYBOARD: 1, K.GLUT_HAS_MOUSE: 1, K.GLUT_NUM_MOUSE_BUTTONS: 3}.get(int(what), 0)


def glutLayerGet(what):
    return 0


# -- callbacks ----------------------------------------------------------------------

def _register(name):
    def register(func):
        w = _window()
        w.callbacks[name] = func
        if name == "Visibility":
            w.needs_visibility = True
    register.__name__ = f"glut{name}Func"
    register.__doc__ = f"Register the current window's {name.lower()} callback (None removes it)."
    return register


for _name in CALLBACKS:
    globals()[f"glut{_name}Func"] = _register(_name)
glutWMCloseFunc = globals()["glutCloseFunc"]


def glutIdleFunc(func):
    state.idle = func


def glutTimerFunc(milliseconds, func, value):
    s = current_session()
    state.timer_seq += 1
    state.timers.append([s.clock.now + max(int(milliseconds), 0) / 1000.0, state.timer_seq, func, value])


glutMenuStatusFunc = glutMenuStateFunc = glutSpaceballMotionFunc = glutSpaceballRotateFunc = _ignore
glutSpaceballButtonFunc = glutButtonBoxFunc = glutDialsFunc = glutTabletMotionFunc = _ignore
glutTabletButtonFunc = glutOverlayDisplayFunc = glutJoystickFunc = glutMenuDestroyFunc = _ignore


# -- the main loop --------------------------------------------------------------------

def glutLeaveMainLoop():
    state.leave = True


def _call(win, name, *args):
    func = win.callbacks.get(name)
    if func is None:
        return False
    state.current = win.id
    win.ctx.make_current()
    func(*args)
    return True


def _press(win, key):
    x, y = state.mouse
    if key.special is not None:
        code = SPECIAL_CODES[key.special]
        _call(win, "Special", code, x, y)
        _call(win, "SpecialUp", code, x, y)
    else:
        _call(win, "Keyboard", key.char, x, y)
        _call(win, "KeyboardUp", key.char, x, y)


def _fire_timers(now):
    due = sorted((t for t in state.timers if t[0] <= now + 1e-9), key=lambda t: (t[0], t[1]))
    for t in due:
        state.timers.remove(t)
        t[2](t[3])
        if _stopping():
            return


def _display(win):
    win.needs_display = False
    win.displays += 1
    if win.frames_ended:            # (Window.resize_async: the drawable follows after a swap)
        win.sync_drawable()
    if win.callbacks["Display"] is None:
        sys.stderr.write(f"freeglut ({sys.argv[0] if sys.argv else ''}): ERROR:  No display "
                         f"callback registered for window {win.id}\n")
        raise SystemExit(1)
    s = current_session()
    flushes, frames = s.flushes, s.frames_taken
    _call(win, "Display")
    if not win.double_buffered and s.frames_taken == frames and not s.done \
            and (s.flushes != flushes or not s.track_flush):
        win.frames_ended += 1
        s.end_frame(win.ctx)


def _stopping():
    return state.leave or current_session().done


def _tick(s):
    """One pass of freeglut's loop: input, timers, reshape/visibility, display, idle."""
    win = _window(False)
    keys = s.due_keys()
    if win is not None:
        for key in keys:
            _press(win, key)
            if _stopping():
                return
    _fire_timers(s.clock.now)
    for win in list(state.windows.values()):
        if _stopping():
            return
        if win.reshapes:
            width, height = win.reshapes.pop(0)
            if not _call(win, "Reshape", width, height):
                from .. import GL
                GL.glViewport(0, 0, width, height)
        if win.needs_visibility:
            win.needs_visibility = False
            _call(win, "Visibility", K.GLUT_VISIBLE)
            _call(win, "WindowStatus", K.GLUT_FULLY_RETAINED)
        if win.needs_display and win.id in state.windows:
            _display(win)
        if win.resizes_after_display and win.resizes_after_display[0][1] < win.displays:
            size = win.resizes_after_display.pop(0)[0]      # (glutLeaveFullScreen)
            win.resize_async(*size)
        if win.reshapes_after_display:       # (Window.resize_async)
            due = [size for size, asked in win.reshapes_after_display if asked < win.displays]
            if due:
                win.reshapes += due
                win.reshapes_after_display = [r for r in win.reshapes_after_display if r[1] >= win.displays]
                win.needs_display = True
    if state.idle is not None and not _stopping():
        state.idle()


def _wait(s):
    """Nothing drew this tick: let time pass, or say that nothing ever will (False)."""
    if state.idle is not None or any(w.needs_display for w in state.windows.values()):
        s.clock.next_tick()
        return True
    if state.timers:
        s.clock.advance_to(min(t[0] for t in state.timers))
        return True
    keys = s.due_keys(force_one=True)
    win = _window(False)
    if keys and win is not None:
        for key in keys:
            _press(win, key)
        return True
    return False


def glutMainLoopEvent():
    """freeglut's single pass of the loop."""
    s = current_session()
    if state.windows:
        _tick(s)


def glutCheckLoop():
    glutMainLoopEvent()


def glutMainLoop():
    s = current_session()
    if not state.windows:
        sys.stderr.write("freeglut: ERROR:  Function <glutMainLoop> called with no windows created.\n")
        raise SystemExit(1)
    state.running, state.leave = True, False
    quiet = 0
    try:
        while state.windows and not _stopping():
            frames = s.frames_taken
            _tick(s)
            if _stopping():
                break
            if s.frames_taken != frames:
                quiet = 0
                continue
            quiet += 1
            if quiet > MAX_TICKS_WITHOUT_FRAME:
                warn(f"no frame for {MAX_TICKS_WITHOUT_FRAME} ticks of the main loop: ending the run")
                break
            if not _wait(s):
                break               # a still picture: nothing will change any more
    finally:
        state.running = False
    if state.action_on_close == K.GLUT_ACTION_EXIT:
        raise SystemExit(0)
