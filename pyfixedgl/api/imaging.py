"""The ARB_imaging subset and PyOpenGL's glInit* version checks, as they are on Mesa 22.3.

Mesa's compatibility profile does not have ARB_imaging (it is not in GL_EXTENSIONS, and
glEnable(GL_COLOR_TABLE), GL_HISTOGRAM, GL_CONVOLUTION_2D ... are GL_INVALID_ENUM), and
libGL/libOSMesa export none of its entry points: PyOpenGL gives each a null function,
false in a boolean test (``if glColorTable:``), raising NullFunctionError when called,
before GL sees the call.  pyfixedgl does the same; the capabilities stay unknown enums
(api/state.py).

``glInitGl1xVERSION()`` answer whether the context's version reaches 1.x (True for
1.0 .. 1.5 on Mesa, measured), ``glInitImagingARB()`` whether the extension is there
(False).
"""
from ..errors import NullFunctionError

IMAGING = (
    "glColorTable", "glColorSubTable", "glColorTableParameterfv", "glColorTableParameteriv",
    "glCopyColorTable", "glCopyColorSubTable", "glGetColorTable", "glGetColorTableParameterfv",
    "glGetColorTableParameteriv", "glConvolutionFilter1D", "glConvolutionFilter2D",
    "glConvolutionParameterf", "glConvolutionParameterfv", "glConvolutionParameteri",
    "glConvolutionParameteriv", "glCopyConvolutionFilter1D", "glCopyConvolutionFilter2D",
    "glGetConvolutionFilter", "glGetConvolutionParameterfv", "glGetConvolutionParameteriv",
    "glSeparableFilter2D", "glGetSeparableFilter", "glHistogram", "glGetHistogram",
    "glGetHistogramParameterfv", "glGetHistogramParameteriv", "glResetHistogram", "glMinmax",
    "glGetMinmax", "glGetMinmaxParameterfv", "glGetMinmaxParameteriv", "glResetMinmax",
)


class UnexportedFunction:
    """An entry point the GL library does not export: false, and NullFunctionError when
    called (PyOpenGL's null function)."""

    def __init__(self, name):
        self.__name__ = self.__qualname__ = name

    def __bool__(self):
        return False

    def __call__(self, *args, **kwargs):
        raise NullFunctionError(f"Attempt to call an undefined function {self.__name__}: "
                                "Mesa 22.3 does not export ARB_imaging, and neither does pyfixedgl")

    def __repr__(self):
        return f"<UnexportedFunction {self.__name__}>"


globals().update({n: UnexportedFunction(n) for n in IMAGING})


def _version_check(minor):
    def check():
        return True         # (every 1.x: pyfixedgl is GL 1.5, Mesa's context 4.5 compatibility)
    check.__name__ = check.__qualname__ = f"glInitGl1{minor}VERSION"
    return check


VERSION_CHECKS = {f"glInitGl1{m}VERSION": _version_check(m) for m in range(6)}
globals().update(VERSION_CHECKS)


def glInitImagingARB():
    return False


__all__ = sorted(IMAGING + tuple(VERSION_CHECKS) + ("glInitImagingARB",))
