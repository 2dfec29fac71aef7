"""Keep Numba from importing SciPy at start-up.

The first kernel taken from Numba's disk cache loads Numba's NumPy support, and its
``numba/np/arraymath.py`` checks at import whether SciPy's BLAS is there (for np.dot
and np.linalg inside kernels).  Where SciPy is installed that import of scipy.linalg
costs about 0.8 s of every run of a lecture program.  No pyfixedgl kernel uses np.dot
or np.linalg, so this module imports arraymath once with SciPy hidden (a ``None`` entry
in sys.modules makes the import fail at once), and then takes the entry away again: the
program itself can import and use SciPy as usual.  (Numba kernels of the program's own
would then compute np.dot without BLAS, and np.linalg would not compile in them.)
"""
import sys


def _import_arraymath_without_scipy():
    if "numba.np.arraymath" in sys.modules or "scipy" in sys.modules:
        return            # too late, or SciPy is loaded anyway: nothing to save
    sys.modules["scipy"] = None
    try:
        import numba.np.arraymath  # noqa: F401
    finally:
        if "scipy" in sys.modules and sys.modules["scipy"] is None:
            del sys.modules["scipy"]


_import_arraymath_without_scipy()
