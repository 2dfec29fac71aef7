"""pyfixedgl.GLUT's windows, callbacks, main loop and fonts, used directly (no runner)."""
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from pyfixedgl import GLUT as G
from pyfixedgl.GL import glClear, glClearColor, GL_COLOR_BUFFER_BIT, glGetFloatv, GL_MODELVIEW_MATRIX
from pyfixedgl.compat import session as S


@pytest.fixture
def glut(tmp_path):
    """A fresh GLUT and session writing to tmp_path; glutMainLoop returns instead of exiting."""
    s = S.begin_session(S.Session(frames=5, out=tmp_path))
    G.reset()
    G.glutSetOption(G.GLUT_ACTION_ON_WINDOW_CLOSE, G.GLUT_ACTION_GLUTMAINLOOP_RETURNS)
    yield s
    G.reset()
    S.end_session()


def window(w=24, h=16, mode=None):
    G.glutInit()
    G.glutInitDisplayMode(G.GLUT_DOUBLE | G.GLUT_RGB if mode is None else mode)
    G.glutInitWindowSize(w, h)
    return G.glutCreateWindow(b"t")


def clear_and_swap(value=0.5):
    glClearColor(value, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    G.glutSwapBuffers()


def test_glutinit_argv_forms():
    assert G.glutInit() == [b"foo"]
    assert G.glutInit(["prog", "-geometry", "50x40+3+4", "-iconic", "a"]) == [b"prog", b"a"]
    assert G.glutGet(G.GLUT_INIT_WINDOW_WIDTH) == 50 and G.glutGet(G.GLUT_INIT_WINDOW_Y) == 4
    assert G.glutInit("prog", "b") == [b"prog", b"b"]
    G.reset()


def test_order_reshape_visibility_display_then_idle(glut):
    log = []
    window()
    G.glutReshapeFunc(lambda w, h: log.append(("reshape", w, h)))
    G.glutVisibilityFunc(lambda v: log.append(("visible", v)))
    G.glutDisplayFunc(lambda: (log.append("display"), clear_and_swap()))
    G.glutIdleFunc(lambda: (log.append("idle"), G.glutPostRedisplay()))
    glut.max_frames = 2
    G.glutMainLoop()
    assert log == [("reshape", 24, 16), ("visible", G.GLUT_VISIBLE), "display", "idle", "display"]
    assert len(glut.paths) == 2


def test_glutget_and_window_management(glut):
    first = window(30, 20)
    assert G.glutGet(G.GLUT_WINDOW_WIDTH) == 30 and G.glutGet(G.GLUT_WINDOW_HEIGHT) == 20
    assert G.glutGet(G.GLUT_WINDOW_DOUBLEBUFFER) == 1 and G.glutGet(G.GLUT_SCREEN_WIDTH) > 0
    assert G.glutGet(G.GLUT_ELAPSED_TIME) == 0
    second = window(10, 10)
    assert G.glutGetWindow() == second != first
    G.glutSetWindow(first)
    assert G.glutGetWindow() == first and G.glutGet(G.GLUT_WINDOW_WIDTH) == 30
    G.glutReshapeWindow(12, 8)
    assert G.glutGet(G.GLUT_WINDOW_WIDTH) == 12
    G.glutFullScreen()
    G.glutSetWindowTitle("x")
    G.glutDestroyWindow(second)
    assert G.glutGetWindow() == first


def test_reshape_window_resizes_frames(glut):
    window(20, 10)
    n = []

    def display():
        clear_and_swap()
        n.append(1)
        if len(n) == 1:
            G.glutReshapeWindow(8, 6)
    G.glutDisplayFunc(display)
    glut.max_frames = 2
    G.glutMainLoop()
    from PIL import Image
    assert [Image.open(p).size for p in glut.paths] == [(20, 10), (8, 6)]


def test_timers_fire_in_deadline_order_on_virtual_clock(glut):
    fired = []
    window()
    G.glutDisplayFunc(clear_and_swap)

    def timer(v):
        fired.append((v, G.glutGet(G.GLUT_ELAPSED_TIME)))
        if len(fired) == 3:
            G.glutLeaveMainLoop()
    G.glutTimerFunc(500, timer, 2)
    G.glutTimerFunc(250, timer, 1)
    G.glutTimerFunc(1000, timer, 3)
    G.glutMainLoop()
    assert fired == [(1, 250), (2, 500), (3, 1000)]
    assert len(glut.paths) == 1        # nothing asked for a redisplay


def test_keys_pressed_while_a_still_program_waits(glut):
    glut.keys = S.parse_keys("5:x,9:KEY_F1")
    got = []
    window()
    G.glutDisplayFunc(clear_and_swap)
    G.glutKeyboardFunc(lambda k, x, y: (got.append(k), G.glutPostRedisplay()))
    G.glutSpecialFunc(lambda k, x, y: (got.append(k), G.glutPostRedisplay()))
    G.glutMainLoop()
    assert got == [b"x", G.GLUT_KEY_F1] and len(glut.paths) == 3


def test_no_display_callback_is_freeglut_error(glut, capsys):
    window()
    with pytest.raises(SystemExit) as e:
        G.glutMainLoop()
    assert e.value.code == 1 and "No display callback" in capsys.readouterr().err


def test_frame_past_the_last_raises_stoprun(glut):
    glut.max_frames = 1
    window()
    clear_and_swap()
    with pytest.raises(S.StopRun):
        clear_and_swap()


def test_fonts_advance_without_drawing(glut):
    window()
    assert G.glutBitmapWidth(G.GLUT_BITMAP_8_BY_13, ord("A")) == 8
    assert G.glutBitmapLength(G.GLUT_BITMAP_9_BY_15, b"abc\nde") == 27
    assert G.glutBitmapHeight(G.GLUT_BITMAP_HELVETICA_18) == 23
    before = np.array(glGetFloatv(GL_MODELVIEW_MATRIX)).ravel()
    G.glutBitmapCharacter(G.GLUT_BITMAP_HELVETICA_12, ord("x"))
    G.glutBitmapString(G.GLUT_BITMAP_TIMES_ROMAN_24, "hello")
    G.glutStrokeCharacter(G.GLUT_STROKE_MONO_ROMAN, ord("A"))
    after = np.array(glGetFloatv(GL_MODELVIEW_MATRIX)).ravel()
    assert after[12] == pytest.approx(before[12] + 104.762, abs=1e-3)
    with pytest.raises(ValueError):
        G.glutBitmapCharacter(G.GLUT_STROKE_ROMAN, 65)


def test_shapes_are_reexported():
    from pyfixedgl.GLUT import shapes
    for name in shapes.__all__:
        assert getattr(G, name) is getattr(shapes, name)
    assert "glutSolidTeapot" in G.__all__ and "GLUT_KEY_LEFT" in G.__all__


def test_plain_python_script_writes_frames(tmp_path):
    """Without the runner: ./frames, one frame unless PYFIXEDGL_FRAMES says more, status 0."""
    (tmp_path / "plain.py").write_text(textwrap.dedent("""
        import sys
        from pyfixedgl.GL import *
        from pyfixedgl.GLUT import *
        glutInit(sys.argv)
        glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
        glutInitWindowSize(16, 16)
        glutCreateWindow(b"plain")
        glutDisplayFunc(lambda: (glClear(GL_COLOR_BUFFER_BIT), glutSwapBuffers()))
        glutIdleFunc(glutPostRedisplay)
        glutMainLoop()
    """))
    env = dict(os.environ, DISPLAY="")
    env.pop("PYFIXEDGL_FRAMES", None)
    p = subprocess.run([sys.executable, "plain.py"], cwd=tmp_path, env=env, capture_output=True,
                       text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert [f.name for f in (tmp_path / "frames").iterdir()] == ["frame_0000.png"]
    env["PYFIXEDGL_FRAMES"] = "3"
    p = subprocess.run([sys.executable, "plain.py"], cwd=tmp_path, env=env, capture_output=True,
                       text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert len(list((tmp_path / "frames").iterdir())) == 3


def _probe_both(tmp_path, monkeypatch, source):
    """Run the probe script ``source`` on Mesa's GLX under Xvfb (whole_program's harness)
    and on pyfixedgl's runner; each writes its JSON to $PROBE_OUT: (Mesa's, ours)."""
    import json
    from conformance import whole_program as wp
    from pyfixedgl.__main__ import run
    script = tmp_path / "probe.py"
    script.write_text(source)
    monkeypatch.setenv("PROBE_OUT", str(tmp_path / "mesa.json"))
    with wp.Xvfb() as x:
        mesa_run = wp._run_one(wp.program(script), x, 120)
    assert mesa_run.status == 0, mesa_run.stderr
    monkeypatch.setenv("PROBE_OUT", str(tmp_path / "ours.json"))
    assert run(str(script), frames=1, out=str(tmp_path / "frames")).status == 0
    return tuple(json.loads((tmp_path / f"{side}.json").read_text()) for side in ("mesa", "ours"))


_VISUAL_PROBE = '''# pyfixedgl-compare: frames=1
import json, os, sys
from OpenGL.GL import *
from OpenGL.GLUT import *
glutInit(sys.argv)
out = {}
modes = {"rgb": GLUT_RGB, "double_depth": GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH,
         "stencil": GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL,
         "alpha": GLUT_RGBA | GLUT_ALPHA | GLUT_DEPTH, "accum": GLUT_RGB | GLUT_DEPTH | GLUT_ACCUM,
         "stencil_only": GLUT_RGB | GLUT_STENCIL}
keys = ["GLUT_WINDOW_BUFFER_SIZE", "GLUT_WINDOW_DEPTH_SIZE", "GLUT_WINDOW_STENCIL_SIZE",
        "GLUT_WINDOW_RED_SIZE", "GLUT_WINDOW_ALPHA_SIZE", "GLUT_WINDOW_ACCUM_RED_SIZE",
        "GLUT_WINDOW_ACCUM_ALPHA_SIZE", "GLUT_WINDOW_DOUBLEBUFFER", "GLUT_WINDOW_RGBA",
        "GLUT_SCREEN_WIDTH", "GLUT_SCREEN_HEIGHT", "GLUT_SCREEN_WIDTH_MM", "GLUT_SCREEN_HEIGHT_MM"]
gl_keys = ["GL_ALPHA_BITS", "GL_DEPTH_BITS", "GL_STENCIL_BITS", "GL_RED_BITS", "GL_DOUBLEBUFFER"]
g = globals()
for name, mode in modes.items():
    glutInitDisplayMode(mode)
    glutInitWindowSize(64, 48)
    w = glutCreateWindow(name.encode())
    out[name] = {k: int(glutGet(g[k])) for k in keys}
    out[name].update({k: int(glGetIntegerv(g[k])) for k in gl_keys})
    # destination alpha: a cleared alpha of 0.25 read back (1 without alpha bits)
    glClearColor(0.5, 0.5, 0.5, 0.25)
    glClear(GL_COLOR_BUFFER_BIT)
    out[name]["read_alpha"] = bytearray(glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE))[3]
    if name != "stencil_only":
        glutDestroyWindow(w)
with open(os.environ["PROBE_OUT"], "w") as f:
    json.dump(out, f)
glutDisplayFunc(lambda: (glClear(GL_COLOR_BUFFER_BIT), glFlush()))
glutMainLoop()
'''


def test_window_visuals_are_mesas(tmp_path, monkeypatch):
    """What a GLUT window's visual has, per display mode, as glutGet and glGet report it on
    Mesa's GLX under Xvfb (freeglut 3, llvmpipe) and as pyfixedgl's windows have it: no
    alpha bits without GLUT_ALPHA (a cleared alpha reads back as 1), 32 depth bits with
    GLUT_DEPTH alone, 24 + 8 with GLUT_STENCIL, the screen size of the reference server."""
    mesa, ours = _probe_both(tmp_path, monkeypatch, _VISUAL_PROBE)
    assert mesa["rgb"]["GL_ALPHA_BITS"] == 0 and mesa["rgb"]["read_alpha"] == 255
    for mode in mesa:
        for k in mesa[mode]:
            assert ours[mode][k] == mesa[mode][k], (mode, k, ours[mode][k], mesa[mode][k])


_GAME_MODE_PROBE = '''# pyfixedgl-compare: frames=1
import json, os, sys
from OpenGL.GL import *
from OpenGL.GLUT import *
glutInit(sys.argv)
keys = [GLUT_GAME_MODE_WIDTH, GLUT_GAME_MODE_HEIGHT, GLUT_GAME_MODE_PIXEL_DEPTH, GLUT_GAME_MODE_REFRESH_RATE]
out = [["initial", [glutGameModeGet(k) for k in keys]]]
for s in ["640x480:32@60", "800x600", "1024x768:16", "640x480@75", ":24", "@50", "garbage", " 320 x 200",
          "320x200:16@60extra", "0x10x020", ":8@0", "-5x7"]:
    glutGameModeString(s.encode())
    out.append([s, [glutGameModeGet(k) for k in keys]])
with open(os.environ["PROBE_OUT"], "w") as f:
    json.dump(out, f)
glutCreateWindow(b"probe")
glutDisplayFunc(lambda: (glClear(GL_COLOR_BUFFER_BIT), glFlush()))
glutMainLoop()
'''


def test_game_mode_strings_parse_as_freeglut_does(tmp_path, monkeypatch):
    """glutGameModeString's fields as freeglut 3 reads them (sscanf's formats in turn, the
    fields matched kept, %i's hex and octal), on Mesa's side and ours; entering the game
    mode cannot be compared (freeglut cannot change the reference Xvfb's mode)."""
    mesa, ours = _probe_both(tmp_path, monkeypatch, _GAME_MODE_PROBE)
    assert ours == mesa
    assert ["800x600", [800, 600, -1, -1]] in mesa


def test_game_mode_window(glut):
    """glutEnterGameMode: a window of the game mode's size, current, ACTIVE; its frames are
    written; glutLeaveGameMode destroys it."""
    G.glutGameModeString(b"48x32:32@60")
    assert G.glutGameModeGet(G.GLUT_GAME_MODE_POSSIBLE) == 1
    win = G.glutEnterGameMode()
    assert win and G.glutGetWindow() == win and G.glutGameModeGet(G.GLUT_GAME_MODE_ACTIVE) == 1
    assert (G.glutGet(G.GLUT_WINDOW_WIDTH), G.glutGet(G.GLUT_WINDOW_HEIGHT)) == (48, 32)

    def display():
        clear_and_swap()
        G.glutLeaveGameMode()
    G.glutDisplayFunc(display)
    glut.max_frames = 1
    G.glutMainLoop()
    from PIL import Image
    assert [Image.open(p).size for p in glut.paths] == [(48, 32)]
    assert G.glutGameModeGet(G.GLUT_GAME_MODE_ACTIVE) == 0


_PYGAME_PROBE = '''# pyfixedgl-compare: frames=1
import json, os, sys
import pygame
from pygame.locals import *
from OpenGL.GL import *
pygame.init()
out = {"info_before": [pygame.display.Info().current_w, pygame.display.Info().current_h],
       "modes": [list(m) for m in pygame.display.list_modes()[:1]]}
if os.environ.get("PROBE_ALPHA"):
    pygame.display.gl_set_attribute(pygame.GL_ALPHA_SIZE, 8)
pygame.display.set_mode((64, 48), DOUBLEBUF | OPENGL)
out["info_after"] = [pygame.display.Info().current_w, pygame.display.Info().current_h]
out["attributes"] = [pygame.display.gl_get_attribute(a) for a in (pygame.GL_ALPHA_SIZE, pygame.GL_DEPTH_SIZE)]
out["bits"] = [int(glGetIntegerv(k)) for k in (GL_ALPHA_BITS, GL_DEPTH_BITS, GL_STENCIL_BITS)]
glClearColor(0.5, 0.5, 0.5, 0.25)
glClear(GL_COLOR_BUFFER_BIT)
out["read_alpha"] = bytearray(glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE))[3]
with open(os.environ["PROBE_OUT"], "w") as f:
    json.dump(out, f)
while True:
    for e in pygame.event.get():
        if e.type == QUIT:
            sys.exit(0)
    pygame.display.flip()
'''


@pytest.mark.parametrize("alpha", ["", "1"])
def test_pygame_window_visual_is_mesas(tmp_path, monkeypatch, alpha):
    """A pygame window's visual on Mesa's GLX (the real pygame, SDL's x11 driver): no
    alpha bits unless GL_ALPHA_SIZE is asked for, 32 depth bits, no stencil;
    display.Info() the screen's size before set_mode and the window's after."""
    monkeypatch.setenv("PROBE_ALPHA", alpha)
    mesa, ours = _probe_both(tmp_path, monkeypatch, _PYGAME_PROBE)
    assert ours == mesa
    assert mesa["read_alpha"] == (64 if alpha else 255)
