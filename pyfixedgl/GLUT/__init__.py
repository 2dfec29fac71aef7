"""pyfixedgl.GLUT: freeglut's API as PyOpenGL's ``OpenGL.GLUT`` exposes it, without a display.

    from pyfixedgl.GL import *
    from pyfixedgl.GLUT import *
    glutInit(sys.argv); glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(400, 400); glutCreateWindow(b"demo")
    glutDisplayFunc(display); glutMainLoop()

A window is a ``pyfixedgl.Context``; every ``glutSwapBuffers`` writes a frame.  Under the
runner (``python -m pyfixedgl run script.py``) its options decide where frames go and how
many; a plain ``python script.py`` writes ``./frames/frame_0000.png`` and stops after one
frame unless ``PYFIXEDGL_FRAMES`` says more (see ``pyfixedgl.compat.session`` for
PYFIXEDGL_OUT, PYFIXEDGL_SIZE, PYFIXEDGL_KEYS, PYFIXEDGL_MODE).  Time is virtual: each
frame is 1/60 s, and GLUT_ELAPSED_TIME and glutTimerFunc follow that clock.

Keyboard callbacks get ``bytes`` (as PyOpenGL gives on Python 3), special callbacks
GLUT_KEY_* ints.  The solids and wires are freeglut's (``pyfixedgl.GLUT.shapes``), and so
are the bitmap and stroke fonts, drawn with glBitmap and line strips (``pyfixedgl.GLUT.fonts``).
"""
from ._constants import *             # noqa: F401,F403
from . import _constants
from .fonts import *                  # noqa: F401,F403
from . import fonts as _fonts
from .shapes import *                 # noqa: F401,F403
from .shapes import __all__ as _shapes_all
from . import window as _window
from .window import reset             # noqa: F401

_window_names = [n for n in dir(_window) if n.startswith("glut")]
globals().update({n: getattr(_window, n) for n in _window_names})

__all__ = sorted(
    [n for n in dir(_constants) if n.startswith("GLUT_")]
    + [n for n in dir(_fonts) if n.startswith(("glut", "GLUT_"))]
    + list(_shapes_all) + _window_names)
