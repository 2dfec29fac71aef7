"""The runner (python -m pyfixedgl run): frames, exits, keys, flags, on small scripts.

Most runs are in-process through ``pyfixedgl.__main__.run`` (the CLI's own code path), so
the Numba kernels compile once; a few go through the real CLI in a subprocess for exit
statuses, tracebacks and ``os._exit``.
"""
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pyfixedgl.__main__ import run

ROOT = Path(__file__).resolve().parent.parent

GLUT_HEAD = """
import sys
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
"""
# a triangle turned by `angle`; the window is 32x24
GLUT_SCENE = GLUT_HEAD + """
angle = 0.0
def draw():
    glClearColor(0.1, 0.2, 0.3, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glRotatef(angle, 0, 0, 1)
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0); glVertex2f(-0.8, -0.8)
    glColor3f(0, 1, 0); glVertex2f(0.8, -0.8)
    glColor3f(0, 0, 1); glVertex2f(0.0, 0.8)
    glEnd()
def display():
    draw(); glutSwapBuffers()
def window(mode=GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH, title=b"test"):
    glutInit(sys.argv)
    glutInitDisplayMode(mode)
    glutInitWindowSize(32, 24)
    glutCreateWindow(title)
"""


def script(tmp_path, body, name="prog.py"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(body))
    return path


def frames(result):
    return [np.asarray(Image.open(p)) for p in result.paths]


def assert_animated(result, n):
    """A clean run of n frames, each different from the one before."""
    assert result.status == 0 and len(result.paths) == n
    imgs = frames(result)
    assert all(not np.array_equal(a, b) for a, b in zip(imgs, imgs[1:]))
    return imgs


def run_in(tmp_path, body, **kw):
    kw.setdefault("out", tmp_path / "frames")
    return run(script(tmp_path, body), **kw)


def cli(tmp_path, *args, env=None):
    return subprocess.run([sys.executable, "-m", "pyfixedgl", "run", *map(str, args)],
                          cwd=tmp_path, capture_output=True, text=True, timeout=120,
                          env=dict(os.environ, **(env or {}), DISPLAY=""))


def test_display_only_one_frame(tmp_path):
    r = run_in(tmp_path, GLUT_SCENE + """
window()
glutDisplayFunc(display)
glutMainLoop()
print("not reached: freeglut's glutMainLoop exits")
""")
    assert r.status == 0
    assert [p.name for p in r.paths] == ["frame_0000.png"]
    img = frames(r)[0]
    assert img.shape == (24, 32, 4)
    assert tuple(img[0, 0]) == (26, 51, 76, 255)           # the clear colour
    assert len(np.unique(img.reshape(-1, 4), axis=0)) > 10  # and a shaded triangle


def test_still_picture_ends_before_n_frames(tmp_path):
    r = run_in(tmp_path, GLUT_SCENE + """
window()
glutDisplayFunc(display)
glutMainLoop()
""", frames=5)
    assert r.status == 0 and len(r.paths) == 1


def test_idle_animation_three_distinct_frames(tmp_path):
    r = run_in(tmp_path, GLUT_SCENE + """
window()
def idle():
    global angle
    angle += 20.0
    glutPostRedisplay()
glutDisplayFunc(display)
glutIdleFunc(idle)
glutMainLoop()
""", frames=3)
    assert_animated(r, 3)


def test_display_as_idle_and_virtual_time(tmp_path):
    """time.time(), perf_counter and GLUT_ELAPSED_TIME advance 1/60 s a frame."""
    r = run_in(tmp_path, GLUT_SCENE + """
import time
t0, p0 = time.time(), time.perf_counter()
seen = []
window()
def display():
    seen.append((glutGet(GLUT_ELAPSED_TIME), round(time.time() - t0, 6),
                 round(time.perf_counter() - p0, 6)))
    draw(); glutSwapBuffers()
    if len(seen) == 4:
        print(seen)
        assert [s[0] for s in seen] == [0, 16, 33, 50], seen
        assert [s[1] for s in seen] == [0.0, 0.016667, 0.033333, 0.05], seen
        assert [s[2] for s in seen] == [s[1] for s in seen]
glutDisplayFunc(display)
glutIdleFunc(display)
glutMainLoop()
""", frames=4)
    assert r.status == 0 and len(r.paths) == 4


def test_timer_animation(tmp_path):
    r = run_in(tmp_path, GLUT_SCENE + """
window()
def tick(value):
    global angle
    angle += 30.0 * value
    glutPostRedisplay()
    glutTimerFunc(100, tick, value)
glutDisplayFunc(display)
glutTimerFunc(100, tick, 1)
glutMainLoop()
""", frames=3)
    assert_animated(r, 3)


def test_keyboard_and_special_keys(tmp_path):
    r = run_in(tmp_path, GLUT_SCENE + """
log = []
window()
def key(k, x, y):
    global angle
    log.append(k)
    assert isinstance(k, bytes)
    angle += 45.0
    glutPostRedisplay()
def special(k, x, y):
    global angle
    log.append(k)
    angle -= 90.0
    glutPostRedisplay()
glutDisplayFunc(display)
glutKeyboardFunc(key)
glutSpecialFunc(special)
glutMainLoop()
""", frames=4, keys="1:a,2:KEY_LEFT,3:COMMA")
    assert_animated(r, 4)


def test_system_exit_in_callback_ends_cleanly(tmp_path):
    r = run_in(tmp_path, GLUT_SCENE + """
window()
def key(k, x, y):
    if k == b'\\x1b':
        sys.exit()
glutDisplayFunc(display)
glutIdleFunc(glutPostRedisplay)
glutKeyboardFunc(key)
glutMainLoop()
""", frames=10, keys="3:ESC")
    assert r.status == 0 and len(r.paths) == 3


def test_leave_main_loop(tmp_path):
    r = run_in(tmp_path, GLUT_SCENE + """
window()
n = 0
def display():
    global n
    draw(); glutSwapBuffers()
    n += 1
    if n == 2 and glutLeaveMainLoop:
        glutLeaveMainLoop()
glutDisplayFunc(display)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
""", frames=10)
    assert r.status == 0 and len(r.paths) == 2


def test_single_buffered_frames_at_flush(tmp_path):
    r = run_in(tmp_path, GLUT_SCENE + """
window(GLUT_SINGLE | GLUT_RGB)
def display():
    global angle
    draw(); glFlush()
    angle += 40.0
def idle():
    glutPostRedisplay()
glutDisplayFunc(display)
glutIdleFunc(idle)
glutMainLoop()
""", frames=2)
    assert_animated(r, 2)


def test_error_checking_flag(tmp_path):
    body = """
import OpenGL
OpenGL.ERROR_CHECKING = {flag}
OpenGL.ERROR_ON_COPY = True
OpenGL.USE_ACCELERATE = False
OpenGL.FULL_LOGGING = False
""" + GLUT_SCENE + """
window()
def display():
    draw()
    glEnable(0x1234)          # GL_INVALID_ENUM
    err = glGetError()
    assert err == GL_INVALID_ENUM, err
    glutSwapBuffers()
glutDisplayFunc(display)
glutMainLoop()
"""
    off = run_in(tmp_path, body.format(flag=False))
    assert off.status == 0 and len(off.paths) == 1
    on = run_in(tmp_path, body.format(flag=True))
    assert on.status == 1 and not on.paths
    import pyfixedgl.GL
    assert pyfixedgl.GL.ERROR_CHECKING is True       # restored after the run


def test_star_import_leaks_bytes_title_and_glutinit_without_argv(tmp_path):
    r = run_in(tmp_path, """
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
from OpenGL._bytes import as_8_bit
import OpenGL.GLE
from OpenGL.arrays import vbo
from OpenGL.constants import GLfloat as GLf
from OpenGL.error import GLError as E
assert sys.argv[1:] == ['x', '--flag']
assert ctypes and platform and os and arrays and error
assert GLfloat_4(1, 2, 3, 4)[3] == 4.0 and GLf is GLfloat
assert as_8_bit('\\033') == b'\\x1b'
assert platform.system()                      # the stdlib's, through the leak
argv = glutInit()
assert argv == [b'foo'], argv
glutInitWindowSize(20, 10)
glutCreateWindow(sys.argv[0])
glutSetWindowTitle("renamed")
def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()
glutDisplayFunc(display)
glutMainLoop()
""", args=["x", "--flag"], size=(16, 8))
    assert r.status == 0
    assert frames(r)[0].shape == (8, 16, 4)        # --size wins over glutInitWindowSize


def test_missing_function_names_itself(tmp_path):
    # glCompressedTexImage3D: a GL 1.3 function pyfixedgl does not implement (3D textures)
    r = run_in(tmp_path, GLUT_HEAD + """
assert not bool(glCompressedTexImage3D)
glCompressedTexImage3D(GL_TEXTURE_3D, 0, 0x83F0, 4, 4, 4, 0, bytes(32))
""")
    assert r.status == 1 and r.missing == {"glCompressedTexImage3D"}


def test_pygame_loop(tmp_path):
    r = run_in(tmp_path, """
import pygame
from pygame.locals import *
from OpenGL.GL import *
from OpenGL.GLU import *
pygame.init()
display = (40, 30)
pygame.display.set_mode(display, DOUBLEBUF | OPENGL)
pygame.display.set_caption("pygame test")
glMatrixMode(GL_PROJECTION)
gluPerspective(45, display[0] / display[1], 0.1, 50.0)
glMatrixMode(GL_MODELVIEW)
glTranslatef(0.0, 0.0, -5)
clock = pygame.time.Clock()
x = 0.0
while True:
    for event in pygame.event.get():
        if event.type == pygame.QUIT:
            pygame.quit()
            quit()
        if event.type == KEYDOWN and event.key == K_LEFT:
            x -= 0.5
    if pygame.key.get_pressed()[K_a]:
        x += 1.0
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glRotatef(5, 0, 0, 1)
    glBegin(GL_QUADS)
    glColor3f(1, 1, 0)
    for vx, vy in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        glVertex3f(vx + x, vy, 0)
    glEnd()
    pygame.display.flip()
    clock.tick(60)
    pygame.time.wait(10)
""", frames=4, keys="1:KEY_LEFT,2:a")
    assert assert_animated(r, 4)[0].shape == (30, 40, 4)


def test_cli_error_exit_status_and_traceback(tmp_path):
    script(tmp_path, GLUT_SCENE + """
window()
def display():
    draw(); glutSwapBuffers()
    undefined_name_here()
glutDisplayFunc(display)
glutMainLoop()
""")
    p = cli(tmp_path, "prog.py", "--out", "shots")
    assert p.returncode == 1
    assert "NameError" in p.stderr and "undefined_name_here" in p.stderr
    assert 'prog.py", line' in p.stderr and "runpy" not in p.stderr
    assert (tmp_path / "shots" / "frame_0000.png").exists()   # taken before the error


def test_cli_os_exit_and_default_out(tmp_path):
    script(tmp_path, GLUT_SCENE + """
window()
def key(k, x, y):
    import os
    os._exit(3)
glutDisplayFunc(display)
glutIdleFunc(glutPostRedisplay)
glutKeyboardFunc(key)
glutMainLoop()
""")
    p = cli(tmp_path, "--frames", "9", "--keys", "2:q", "prog.py")
    assert p.returncode == 3, p.stderr
    assert sorted(f.name for f in (tmp_path / "frames").iterdir()) == ["frame_0000.png", "frame_0001.png"]


def test_cli_help_mentions_default_out():
    p = subprocess.run([sys.executable, "-m", "pyfixedgl", "run", "--help"], capture_output=True,
                       text=True, timeout=60)
    assert p.returncode == 0 and "./frames" in p.stdout and "--keys" in p.stdout


def test_demo_lightmaterial(tmp_path):
    r = run(ROOT / "demos" / "lightmaterial.py", out=tmp_path, frames=3, keys="2:1")
    assert r.status == 0 and len(r.paths) == 3
    a, b, c = frames(r)
    assert a.shape == (480, 640, 4)
    assert not np.array_equal(a, b)                   # the point light moves
    assert c.astype(int).sum() < b.astype(int).sum()  # the key light switched off


MESA_DEMO = '''
import importlib.util, sys
import numpy as np
from OpenGL import GL, arrays, osmesa
from pyfixedgl.GLUT import shapes
demo_path, w, h, teapots, out = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4] == "1", sys.argv[5]
ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
buf = arrays.GLubyteArray.zeros((h, w, 4))
assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, w, h)
spec = importlib.util.spec_from_file_location("demo", demo_path)
demo = importlib.util.module_from_spec(spec)
spec.loader.exec_module(demo)
# no GLUT window on OSMesa: time 0, swap = finish, freeglut's teapot through PyOpenGL
demo.glutGet = lambda what: 0
demo.glutSwapBuffers = GL.glFinish
demo.glutSolidTeapot = lambda size: shapes.glutSolidTeapot(size, gl=GL)
demo.teapots = teapots
demo.init(); demo.reshape(w, h); demo.display()
px = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
np.save(out, np.frombuffer(px, np.uint8).reshape(h, w, 4)[::-1])
'''


@pytest.mark.parametrize("teapots", [False, True], ids=["spheres", "teapots"])
def test_demo_frame_matches_mesa(tmp_path, teapots):
    """The demo's first frame against llvmpipe (PyOpenGL + OSMesa) drawing its display()."""
    demo = ROOT / "demos" / "lightmaterial.py"
    (tmp_path / "mesa_demo.py").write_text(MESA_DEMO)
    env = dict(os.environ, PYOPENGL_PLATFORM="osmesa", PYTHONPATH=str(ROOT))
    p = subprocess.run([sys.executable, "mesa_demo.py", str(demo), "160", "120", str(int(teapots)),
                        "mesa.npy"], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120)
    if p.returncode != 0:   # the reference must be there: fail, naming what to install
        pytest.fail("Mesa (OSMesa + PyOpenGL) unavailable: `apt-get install libosmesa6`, "
                    f"`pip install PyOpenGL`: {p.stderr.strip().splitlines()[-1:]}")
    mesa = np.load(tmp_path / "mesa.npy")
    r = run(demo, out=tmp_path / "ours", size=(160, 120), keys="0:t" if teapots else "")
    assert r.status == 0
    ours = frames(r)[0]
    diff = np.abs(mesa.astype(int) - ours.astype(int)).max(axis=2)
    assert (diff == 0).mean() >= 0.999 and diff.max() <= 1, (
        f"exact {(diff == 0).mean():.4%}, max {diff.max()} LSB")


def test_start_up_does_not_import_scipy():
    """pyfixedgl/_numba_blas.py: loading cached kernels does not drag in SciPy (Numba's
    BLAS check; 0.8 s of every start where SciPy is installed), and a program can still
    import SciPy afterwards."""
    code = textwrap.dedent("""
        import importlib.util, sys
        import pyfixedgl, pyfixedgl.GL as gl
        pyfixedgl.Context(8, 8)
        gl.glBegin(gl.GL_TRIANGLES)
        for v in ((-1, -1), (1, -1), (0, 1)):
            gl.glVertex2f(*v)
        gl.glEnd()
        gl.glFinish()
        assert "numba.np.arraymath" in sys.modules
        assert "scipy" not in sys.modules, "SciPy was imported"
        if importlib.util.find_spec("scipy") is not None:
            import scipy.linalg
            assert scipy.linalg.inv([[2.0]])[0][0] == 0.5
        print("ok")
    """)
    p = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                       timeout=300)
    assert p.returncode == 0 and p.stdout.strip() == "ok", p.stderr
