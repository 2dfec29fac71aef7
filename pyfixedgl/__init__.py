"""pyfixedgl: fixed-function OpenGL 1.x in Python over a Numba software pipeline.

    import pyfixedgl
    from pyfixedgl.GL import *
    ctx = pyfixedgl.Context(400, 400)      # made current on creation
    ... GL calls ...
    ctx.save("out.png")                     # or ctx.pixels() -> (h, w, 4) uint8, top row first
"""
import warnings as _warnings

from . import _vector_width  # noqa: F401  (before Numba is imported)
from . import _numba_blas  # noqa: F401  (before a kernel is loaded: no SciPy import)
from .context import Context, current
from .errors import GLError

# GL arithmetic on huge, infinite or NaN arguments (a vertex at 1e38, a glOrtho with a NaN
# plane) overflows to inf and gives NaN silently, as in C; numpy's RuntimeWarnings for the
# float32 scalar operations doing it here would be noise in the user's program (PyOpenGL
# on Mesa prints nothing), so they are ignored where pyfixedgl's own code raises them.
def quiet_arithmetic():
    """Install that filter (done on import; again after code that resets the filters)."""
    _warnings.filterwarnings("ignore", category=RuntimeWarning, module=r"pyfixedgl(\.|$)")


quiet_arithmetic()

__version__ = "0.1.0"
__all__ = ["Context", "current", "GLError", "__version__"]
