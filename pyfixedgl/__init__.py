"""pyfixedgl: fixed-function OpenGL 1.x in Python over a Numba software pipeline.

    import pyfixedgl
    from pyfixedgl.GL import *
    ctx = pyfixedgl.Context(400, 400)      # made current on creation
    ... GL calls ...
    ctx.save("out.png")                     # or ctx.pixels() -> (h, w, 4) uint8, top row first
"""
from . import _vector_width  # noqa: F401  (before Numba is imported)
from . import _numba_blas  # noqa: F401  (before a kernel is loaded: no SciPy import)
from .context import Context, current
from .errors import GLError

__version__ = "0.1.0"
__all__ = ["Context", "current", "GLError", "__version__"]
