"""The OpenGL.* import shim and the fake pygame, installed in-process."""
import importlib
import sys

import pytest

from pyfixedgl.compat import opengl_shim, pygame_shim
from pyfixedgl.compat import session as S


@pytest.fixture
def shim(tmp_path):
    s = S.begin_session(S.Session(frames=2, out=tmp_path))
    opengl_shim.install()
    pygame_shim.install()
    yield s
    opengl_shim.uninstall()
    pygame_shim.uninstall()
    S.end_session()


def star(module):
    ns = {}
    exec(f"from {module} import *", ns)
    return ns


def test_opengl_resolves_to_pyfixedgl(shim):
    import OpenGL
    import OpenGL.GL
    import pyfixedgl.GL
    assert OpenGL.GL.glBegin is pyfixedgl.GL.glBegin
    assert OpenGL.__version__.startswith("3.1")
    gl = star("OpenGL.GL")
    assert gl["GL_LIGHTING"] == 0x0B50 and gl["glLightfv"] is pyfixedgl.GL.glLightfv


def test_star_imports_leak_what_pyopengl_leaks(shim):
    gl, glu, glut = star("OpenGL.GL"), star("OpenGL.GLU"), star("OpenGL.GLUT")
    for name in ("ctypes", "platform", "GLfloat", "GLfloat_3", "GLfloat_4", "GLdouble", "as_8_bit",
                 "arrays", "error", "GLError"):
        assert name in gl, name
    for name in ("ctypes", "platform", "GLfloat"):
        assert name in glu, name
    for name in ("sys", "os", "ctypes", "as_8_bit", "arrays", "error", "glutSolidTeapot", "GLUT_KEY_F1"):
        assert name in glut, name
    assert glut["sys"] is sys and gl["as_8_bit"]("a") == b"a"
    assert gl["error"].GLError is gl["GLError"]


def test_missing_functions_are_false_stubs_that_name_themselves(shim):
    from OpenGL.GL import glGetError
    gl = star("OpenGL.GL")
    stubs = [n for n, v in gl.items() if isinstance(v, opengl_shim.NullFunction)]
    assert stubs and all(n.startswith("gl") for n in stubs)
    name = stubs[0]
    assert not gl[name]
    with pytest.raises(gl["error"].NullFunctionError, match=name):
        gl[name]()
    assert name in opengl_shim.MISSING and glGetError


def test_glu_tessellator_is_pyfixedgls(shim):
    import pyfixedgl.GLU
    glu = star("OpenGL.GLU")
    for name in ("gluNewTess", "gluDeleteTess", "gluTessCallback", "gluTessProperty",
                 "gluGetTessProperty", "gluTessNormal", "gluTessBeginPolygon",
                 "gluTessBeginContour", "gluTessVertex", "gluTessEndContour", "gluTessEndPolygon",
                 "gluBeginPolygon", "gluNextContour", "gluEndPolygon", "GLUtesselator"):
        assert glu[name] is getattr(pyfixedgl.GLU, name), name
    for name in ("GLU_TESS_VERTEX", "GLU_TESS_COMBINE_DATA", "GLU_TESS_WINDING_ABS_GEQ_TWO",
                 "GLU_TESS_NEED_COMBINE_CALLBACK", "GLU_BEGIN", "GLU_EDGE_FLAG", "GLU_ERROR"):
        assert name in glu, name
    assert "gluNewTess" not in opengl_shim.MISSING


def test_helper_and_extension_modules(shim):
    import OpenGL.GLE
    assert [n for n in vars(OpenGL.GLE) if not n.startswith("__")] == []
    from OpenGL._bytes import as_8_bit
    from OpenGL.constants import GLfloat, GL_TRUE
    from OpenGL.GL.ARB.multisample import GL_MULTISAMPLE_ARB
    from OpenGL.GL.shaders import compileShader
    from OpenGL.GLUT.freeglut import glutLeaveMainLoop
    from OpenGL.arrays import GLfloatArray
    import pyfixedgl.GL
    assert as_8_bit("x") == b"x" and GL_TRUE == 1 and GLfloat is pyfixedgl.GL.GLfloat
    assert GL_MULTISAMPLE_ARB == pyfixedgl.GL.GL_MULTISAMPLE
    assert not compileShader and glutLeaveMainLoop
    assert GLfloatArray.asArray([1, 2]).dtype.name == "float32"


def test_flags_are_read_at_gl_import(shim):
    import OpenGL
    import pyfixedgl.GL
    OpenGL.ERROR_CHECKING = False
    OpenGL.ERROR_ON_COPY = True
    importlib.import_module("OpenGL.GL")
    assert pyfixedgl.GL.ERROR_CHECKING is False


def test_env_error_checking(shim, monkeypatch):
    monkeypatch.setenv("PYOPENGL_ERROR_CHECKING", "0")
    import OpenGL
    import pyfixedgl.GL
    assert OpenGL.ERROR_CHECKING is False
    importlib.import_module("OpenGL.GL")
    assert pyfixedgl.GL.ERROR_CHECKING is False


def test_uninstall_restores_real_pyopengl():
    import OpenGL                          # real PyOpenGL (a test dependency), before the shim
    real = sys.modules["OpenGL"]
    S.begin_session(S.Session(out=None))
    opengl_shim.install()
    import OpenGL
    assert OpenGL is not real
    opengl_shim.uninstall()
    S.end_session()
    import OpenGL
    assert OpenGL is real


def test_fake_pygame_events_keys_and_clock(shim, monkeypatch):
    # the built-in stand-in, even where the real pygame is installed (CI installs it)
    pygame_shim.uninstall()
    monkeypatch.setenv("PYFIXEDGL_FAKE_PYGAME", "1")
    pygame_shim.install()
    assert not any(getattr(f, "real", None) for f in sys.meta_path if isinstance(f, pygame_shim.PygameFinder))
    import pygame
    from pygame.locals import DOUBLEBUF, OPENGL, QUIT, KEYDOWN, KEYUP, K_a, K_LEFT
    shim.keys = S.parse_keys("0:a,1:KEY_LEFT")
    pygame.init()
    surface = pygame.display.set_mode((20, 10), DOUBLEBUF | OPENGL)
    assert surface.get_size() == (20, 10)
    events = pygame.event.get()
    assert [(e.type, e.key) for e in events] == [(KEYDOWN, K_a)] and events[0].unicode == "a"
    assert pygame.key.get_pressed()[K_a] and not pygame.key.get_pressed()[K_LEFT]
    clock = pygame.time.Clock()
    pygame.display.flip()
    assert clock.tick(30) == 33 and pygame.time.get_ticks() == 33
    events = pygame.event.get()
    assert [(e.type, e.key) for e in events] == [(KEYUP, K_a), (KEYDOWN, K_LEFT)]
    pygame.display.flip()
    assert [e.type for e in pygame.event.get()] == [KEYUP, QUIT]
    with pytest.raises(S.StopRun):
        pygame.display.flip()


def test_parse_keys_and_size():
    keys = S.parse_keys("2:a, 3:KEY_LEFT,3:ESC,4:ab")
    assert [(f, k.char, k.special) for f, k in keys] == [
        (2, b"a", None), (3, None, "LEFT"), (3, b"\x1b", None), (4, b"a", None), (4, b"b", None)]
    assert S.parse_size("40x30") == (40, 30)
    for bad in ("a", "2", "x:a"):
        with pytest.raises(ValueError):
            S.parse_keys(bad)
    with pytest.raises(ValueError):
        S.parse_size("40")
