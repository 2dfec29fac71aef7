"""GL errors, recorded as GL records them and raised as PyOpenGL raises them.

GL (spec 2.5) records the first error since the last ``glGetError`` and ignores the
offending command.  PyOpenGL, with error checking on (its default), calls glGetError
after every call and raises ``OpenGL.error.GLError``; inside glBegin/glEnd it
suspends that check, so an error made there surfaces from ``glEnd``.  We do the same.
``pyfixedgl.GL.ERROR_CHECKING = False`` (or ``OpenGL.ERROR_CHECKING = False`` under the
runner) stops the raising and leaves the error for ``glGetError``.
"""
from . import constants as C

DESCRIPTIONS = {
    C.GL_INVALID_ENUM: b"invalid enumerant",
    C.GL_INVALID_VALUE: b"invalid value",
    C.GL_INVALID_OPERATION: b"invalid operation",
    C.GL_STACK_OVERFLOW: b"stack overflow",
    C.GL_STACK_UNDERFLOW: b"stack underflow",
    C.GL_OUT_OF_MEMORY: b"out of memory",
}


class Error(Exception):
    """Base class of pyfixedgl's errors (PyOpenGL: ``OpenGL.error.Error``)."""


class NullFunctionError(Error):
    """A function that is not available (kept for PyOpenGL compatibility)."""


class GLError(Error):
    """A GL error, with PyOpenGL's attributes."""

    def __init__(self, err=None, result=None, cArguments=None, baseOperation=None,
                 pyArgs=None, cArgs=None, description=None):
        self.err = err
        self.result = result
        self.cArguments = cArguments
        self.baseOperation = baseOperation
        self.pyArgs = pyArgs
        self.cArgs = cArgs
        self.description = DESCRIPTIONS.get(err, b"") if description is None else description
        super().__init__(self.err, self.description, self.baseOperation)

    def __str__(self):
        name = getattr(self.baseOperation, "__name__", self.baseOperation)
        desc = self.description.decode() if isinstance(self.description, bytes) else self.description
        return (f"GLError(\n\terr = {self.err},\n\tdescription = {desc!r},\n"
                f"\tbaseOperation = {name},\n\tcArguments = {self.cArguments!r}\n)")


class ErrorChecking:
    """The module-level switch (PyOpenGL's ``OpenGL.ERROR_CHECKING``)."""
    enabled = True
