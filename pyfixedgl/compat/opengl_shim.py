"""``import OpenGL...`` served by pyfixedgl: a ``sys.meta_path`` finder for the OpenGL package.

With the finder installed (``install()``; the runner does it), ``OpenGL``, ``OpenGL.GL``,
``OpenGL.GLU``, ``OpenGL.GLUT`` and the helper modules lecture code imports
(``OpenGL.arrays``, ``OpenGL.constants``, ``OpenGL.error``, ``OpenGL._bytes``,
``OpenGL.platform``, ``OpenGL.GLE``, ``OpenGL.GL.shaders``, ``OpenGL.GL.ARB.*`` ...) are
pyfixedgl's, whether or not PyOpenGL is installed.

- Star-imports give what PyOpenGL's give: its names, and the modules and ctypes types it
  leaks (``ctypes``, ``platform``, ``GLfloat_3``, ``as_8_bit``, ``arrays``, ``error``; and
  ``sys``, ``os`` from ``OpenGL.GLUT``).
- A GL 1.x or GLU function PyOpenGL has and pyfixedgl lacks is a stub that is false (as
  PyOpenGL's null functions are: ``if glutLeaveMainLoop:``) and raises
  ``NullFunctionError`` naming itself when called; ``MISSING`` collects the names called.
- Flags set on the package before ``import OpenGL.GL`` are read then, as PyOpenGL reads
  them: ``OpenGL.ERROR_CHECKING`` (or env PYOPENGL_ERROR_CHECKING) switches
  ``pyfixedgl.GL.ERROR_CHECKING``; the others are accepted and ignored.
- Submodules that nothing here knows resolve names lazily: ``GL_*`` constants (an _ARB,
  _EXT ... suffix dropped) and functions of the three namespaces, else stubs.
"""
import ctypes
import importlib.abc
import importlib.machinery
import logging
import os
import platform as _std_platform
import sys
import traceback
import types

from . import _pyopengl_names
from .session import current_session

PREFIX = "OpenGL"
PYOPENGL_VERSION = "3.1.10"
FLAGS = dict(ERROR_CHECKING=True, ERROR_LOGGING=False, ERROR_ON_COPY=False, ARRAY_SIZE_CHECKING=True,
             STORE_POINTERS=True, WARN_ON_FORMAT_UNAVAILABLE=False, FORWARD_COMPATIBLE_ONLY=False,
             SIZE_1_ARRAY_UNPACK=True, USE_ACCELERATE=True, CONTEXT_CHECKING=False,
             FULL_LOGGING=False, ALLOW_NUMPY_SCALARS=False, UNSIGNED_BYTE_IMAGES_AS_STRING=True,
             MODULE_ANNOTATIONS=False, TYPE_ANNOTATIONS=False)
SUFFIXES = ("_ARB", "_EXT", "_NV", "_SGIS", "_SGIX", "_KHR", "_OES", "ARB", "EXT", "NV", "KHR", "OES")
MISSING = set()          # names of missing functions the script called


class NullFunction:
    """PyOpenGL's stand-in for an unavailable function: false, and raises when called."""

    def __init__(self, name, where):
        self.__name__ = self.__qualname__ = name
        self.where = where

    def __bool__(self):
        return False

    def __call__(self, *args, **kwargs):
        from ..errors import NullFunctionError
        MISSING.add(self.__name__)
        raise NullFunctionError(f"Attempt to call an undefined function {self.__name__}: "
                                f"pyfixedgl does not implement it yet ({self.where})")

    def __repr__(self):
        return f"<NullFunction {self.__name__} (not in pyfixedgl)>"


def as_8_bit(x, encoding="utf-8"):
    """OpenGL._bytes.as_8_bit."""
    if isinstance(x, bytes):
        return x
    if isinstance(x, str):
        return x.encode(encoding)
    return str(x).encode(encoding)


def _flag(name, default):
    value = os.environ.get("PYOPENGL_" + name)
    if value is None:
        return default
    return value.strip().lower() not in ("0", "false", "no", "off", "")


def _counting(func, session_attr="flushes"):
    """glFlush/glFinish that also tell the session (single-buffered GLUT frames end there)."""
    def wrapper(*args):
        s = current_session()
        setattr(s, session_attr, getattr(s, session_attr) + 1)
        return func(*args)
    wrapper.__name__ = func.__name__
    wrapper.__doc__ = func.__doc__
    return wrapper


def _module(name, ns=None, package=False, doc=None):
    m = types.ModuleType(name, doc)
    if package:
        m.__path__ = []
    m.__package__ = name if package else name.rpartition(".")[0]
    if ns:
        m.__dict__.update(ns)
    return m


def _public(mod):
    return {n: getattr(mod, n) for n in getattr(mod, "__all__", [n for n in dir(mod) if not n.startswith("_")])}


def _with_stubs(ns, names, where):
    for n in names:
        if n not in ns:
            ns[n] = NullFunction(n, where)
    return ns


def _ctypes_names():
    from .. import GL
    return {n: getattr(GL, n) for n in GL.__all__ if n.startswith("GL") and not n.startswith("GL_")
            and isinstance(getattr(GL, n), type)}


def _leaks(*extra):
    leaks = {"ctypes": ctypes, "platform": sys.modules[PREFIX + ".platform"],
             "arrays": sys.modules[PREFIX + ".arrays"], "error": sys.modules[PREFIX + ".error"],
             "as_8_bit": as_8_bit, "OpenGL": sys.modules[PREFIX], "bytes": bytes, "unicode": str,
             "long": int, "integer_types": (int,), "sizeof": ctypes.sizeof, "c_int": ctypes.c_int,
             "c_char_p": ctypes.c_char_p, "c_void_p": ctypes.c_void_p, "c_ubyte": ctypes.c_ubyte}
    for n in extra:
        leaks[n] = {"sys": sys, "os": os, "logging": logging, "traceback": traceback}[n]
    leaks.update(_ctypes_names())
    return leaks


# -- the modules ---------------------------------------------------------------------

def _build_package(name):
    m = _module(name, dict(FLAGS), package=True, doc="pyfixedgl's stand-in for PyOpenGL")
    for flag, default in FLAGS.items():
        setattr(m, flag, _flag(flag, default))
    m.__version__ = m.version = PYOPENGL_VERSION
    return m


def _build_gl(name):
    from .. import GL
    pkg = sys.modules[PREFIX]
    GL.ERROR_CHECKING = bool(getattr(pkg, "ERROR_CHECKING", True))
    current_session().track_flush = True
    ns = _public(GL)
    ns["glFlush"], ns["glFinish"] = _counting(GL.glFlush), _counting(GL.glFinish)
    _with_stubs(ns, _pyopengl_names.GL_FUNCTIONS, "OpenGL.GL")
    ns.update(_leaks())
    ns["constants"] = sys.modules[PREFIX + ".constants"]
    m = _module(name, ns, package=True, doc=GL.__doc__)
    m.__all__ = sorted(ns)
    return m


def _build_glu(name):
    from .. import GLU
    ns = _with_stubs(_public(GLU), _pyopengl_names.GLU_FUNCTIONS, "OpenGL.GLU")
    ns.update(_leaks())
    m = _module(name, ns, package=True, doc=GLU.__doc__)
    m.__all__ = sorted(ns)
    return m


def _build_glut(name):
    from .. import GLUT
    ns = _public(GLUT)
    ns.update(_leaks("sys", "os", "logging", "traceback"))
    ns["HAVE_FREEGLUT"] = True
    ns["INITIALIZED"] = False
    m = _module(name, ns, package=True, doc=GLUT.__doc__)
    m.__all__ = sorted(ns)
    return m


def _build_glut_part(name):
    """OpenGL.GLUT.freeglut / .special / .fonts: the same names as OpenGL.GLUT."""
    return _module(name, _public(sys.modules[PREFIX + ".GLUT"]))


def _build_error(name):
    from .. import errors
    ns = {n: getattr(errors, n) for n in ("Error", "GLError", "NullFunctionError")}
    ns.update(GLUError=errors.GLError, GLUTError=errors.Error, CopyError=errors.Error,
              NoContext=errors.Error, ErrorChecker=object)
    return _module(name, ns)


def _build_constants(name):
    from .. import GL, constants
    ns = {n: getattr(constants, n) for n in dir(constants) if n.startswith("GL_")}
    ns.update(_ctypes_names())
    ns.update(GLvoidp=ctypes.c_void_p, GLchar=ctypes.c_char, GLhandle=ctypes.c_uint,
              GLintptr=ctypes.c_ssize_t, GLsizeiptr=ctypes.c_ssize_t, GLvoid=GL.GLvoid)
    return _module(name, ns)


def _build_bytes(name):
    return _module(name, dict(as_8_bit=as_8_bit, bytes=bytes, unicode=str, long=int,
                              integer_types=(int,), maxsize=sys.maxsize))


def _build_platform(name):
    """PyOpenGL's OpenGL.platform (PLATFORM); anything else is the stdlib's ``platform``,
    for scripts that use the leaked name as if they had imported the stdlib module."""
    m = _module(name, dict(PLATFORM=types.SimpleNamespace(GL=None, GLU=None, GLUT=None, name="pyfixedgl")))
    m.__getattr__ = lambda attr: getattr(_std_platform, attr)
    return m


def _build_arrays(name):
    import numpy as np

    class ArrayDatatype:
        dtype = np.float64

        @classmethod
        def asArray(cls, value, typeCode=None):
            return np.asarray(value, dtype=cls.dtype)

        @classmethod
        def zeros(cls, dims, typeCode=None):
            return np.zeros(dims, dtype=cls.dtype)

        @classmethod
        def arrayByteCount(cls, value):
            return np.asarray(value).nbytes

    def typed(dtype):
        return type(f"{np.dtype(dtype).name}Array", (ArrayDatatype,), {"dtype": dtype})

    ns = dict(ArrayDatatype=ArrayDatatype, GLfloatArray=typed(np.float32),
              GLdoubleArray=typed(np.float64), GLintArray=typed(np.int32),
              GLuintArray=typed(np.uint32), GLbyteArray=typed(np.int8),
              GLubyteArray=typed(np.uint8), GLshortArray=typed(np.int16),
              GLushortArray=typed(np.uint16), GLenumArray=typed(np.uint32))
    return _module(name, ns, package=True)


def _build_vbo(name):
    """OpenGL.arrays.vbo: PyOpenGL's VBO class over pyfixedgl's buffer objects."""
    from . import vbo
    m = _module(name, {n: getattr(vbo, n) for n in dir(vbo) if not n.startswith("__")})
    m.__all__ = list(vbo.__all__)
    return m


# OpenGL.GL.ARB.vertex_buffer_object: the ARB names of the GL 1.5 buffer functions and enums
_VBO_ARB_ENUMS = """ARRAY_BUFFER ARRAY_BUFFER_BINDING BUFFER_ACCESS BUFFER_MAPPED BUFFER_MAP_POINTER
    BUFFER_SIZE BUFFER_USAGE COLOR_ARRAY_BUFFER_BINDING DYNAMIC_COPY DYNAMIC_DRAW DYNAMIC_READ
    EDGE_FLAG_ARRAY_BUFFER_BINDING ELEMENT_ARRAY_BUFFER ELEMENT_ARRAY_BUFFER_BINDING
    FOG_COORDINATE_ARRAY_BUFFER_BINDING INDEX_ARRAY_BUFFER_BINDING NORMAL_ARRAY_BUFFER_BINDING
    READ_ONLY READ_WRITE SECONDARY_COLOR_ARRAY_BUFFER_BINDING STATIC_COPY STATIC_DRAW STATIC_READ
    STREAM_COPY STREAM_DRAW STREAM_READ TEXTURE_COORD_ARRAY_BUFFER_BINDING VERTEX_ARRAY_BUFFER_BINDING
    VERTEX_ATTRIB_ARRAY_BUFFER_BINDING WEIGHT_ARRAY_BUFFER_BINDING WRITE_ONLY""".split()


def _build_vbo_arb(name):
    from .. import constants
    from ..api import buffers
    ns = {n: getattr(buffers, n) for n in buffers.__all__ if n.endswith("ARB")}
    ns.update({f"GL_{e}_ARB": getattr(constants, "GL_" + e) for e in _VBO_ARB_ENUMS})
    ns["glInitVertexBufferObjectARB"] = lambda: True
    m = _module(name, ns, package=True)
    m.__all__ = sorted(ns)
    return m


# OpenGL.GL.ARB.texture_cube_map: the ARB names of the GL 1.3 cube map enums
_CUBE_ARB_ENUMS = """NORMAL_MAP REFLECTION_MAP TEXTURE_CUBE_MAP TEXTURE_BINDING_CUBE_MAP
    TEXTURE_CUBE_MAP_POSITIVE_X TEXTURE_CUBE_MAP_NEGATIVE_X TEXTURE_CUBE_MAP_POSITIVE_Y
    TEXTURE_CUBE_MAP_NEGATIVE_Y TEXTURE_CUBE_MAP_POSITIVE_Z TEXTURE_CUBE_MAP_NEGATIVE_Z
    PROXY_TEXTURE_CUBE_MAP MAX_CUBE_MAP_TEXTURE_SIZE""".split()


def _build_cube_arb(name):
    from .. import constants
    ns = {f"GL_{e}_ARB": getattr(constants, "GL_" + e) for e in _CUBE_ARB_ENUMS}
    ns["glInitTextureCubeMapARB"] = lambda: True
    m = _module(name, ns, package=True)
    m.__all__ = sorted(ns)
    return m


def _build_multitexture_arb(name):
    """OpenGL.GL.ARB.multitexture: the ARB names of the GL 1.3 texture unit functions
    (api/multitexture.py) and enums."""
    from .. import constants
    from ..api import multitexture
    ns = {n: getattr(multitexture, n) for n in multitexture.__all__ if n.endswith("ARB")}
    enums = ["ACTIVE_TEXTURE", "CLIENT_ACTIVE_TEXTURE", "MAX_TEXTURE_UNITS"] + [f"TEXTURE{k}" for k in range(32)]
    ns.update({f"GL_{e}_ARB": getattr(constants, "GL_" + e) for e in enums})
    ns["glInitMultitextureARB"] = lambda: True
    m = _module(name, ns, package=True)
    m.__all__ = sorted(ns)
    return m


def _build_empty(name):
    return _module(name, package=True)


def _build_lazy(name):
    """Any other OpenGL.* module: constants and functions found by name, else stubs."""
    m = _module(name, package=True)

    def lookup(attr):
        if attr.startswith("__"):
            raise AttributeError(attr)
        spaces = [sys.modules.get(PREFIX + s) or _load(PREFIX + s) for s in (".GL", ".GLU", ".GLUT")]
        for candidate in [attr] + [attr[:-len(s)] for s in SUFFIXES if attr.endswith(s)]:
            for space in spaces:
                value = getattr(space, candidate, None)
                if value is not None and (not isinstance(value, NullFunction) or candidate == attr):
                    return value
        if attr.startswith(("gl", "GL", "glu", "glut")) or attr[:1].islower():
            return NullFunction(attr, name)
        raise AttributeError(f"module {name!r} has no attribute {attr!r}")
    m.__getattr__ = lookup
    return m


def _load(name):
    import importlib
    return importlib.import_module(name)


BUILDERS = {
    PREFIX: _build_package, PREFIX + ".GL": _build_gl, PREFIX + ".GLU": _build_glu,
    PREFIX + ".GLUT": _build_glut, PREFIX + ".GLUT.freeglut": _build_glut_part,
    PREFIX + ".GLUT.special": _build_glut_part, PREFIX + ".GLUT.fonts": _build_glut_part,
    PREFIX + ".error": _build_error, PREFIX + ".constants": _build_constants,
    PREFIX + "._bytes": _build_bytes, PREFIX + ".platform": _build_platform,
    PREFIX + ".arrays": _build_arrays, PREFIX + ".GLE": _build_empty,
    PREFIX + ".arrays.vbo": _build_vbo, PREFIX + ".GL.ARB.vertex_buffer_object": _build_vbo_arb,
    PREFIX + ".GL.ARB.texture_cube_map": _build_cube_arb,
    PREFIX + ".GL.ARB.multitexture": _build_multitexture_arb,
}
# what a module's body needs imported first (PyOpenGL imports them as side effects)
PRELOAD = (PREFIX + ".platform", PREFIX + ".error", PREFIX + ".arrays", PREFIX + ".constants")


class OpenGLFinder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Serves every ``OpenGL`` and ``OpenGL.*`` import from pyfixedgl."""

    def find_spec(self, fullname, path=None, target=None):
        if fullname == PREFIX or fullname.startswith(PREFIX + "."):
            return importlib.machinery.ModuleSpec(fullname, self, is_package=True)
        return None

    def create_module(self, spec):
        name = spec.name
        if name not in (PREFIX,) + PRELOAD:
            for dep in PRELOAD:
                _load(dep)
        return BUILDERS.get(name, _build_lazy)(name)

    def exec_module(self, module):
        pass


_saved = {}


def _owned(name):
    return name == PREFIX or name.startswith(PREFIX + ".")


def install():
    """Put the finder first on sys.meta_path; hide an already imported PyOpenGL meanwhile."""
    if any(isinstance(f, OpenGLFinder) for f in sys.meta_path):
        return
    from .. import GL
    _saved.clear()
    _saved["ERROR_CHECKING"] = GL.ERROR_CHECKING
    for name in [n for n in sys.modules if _owned(n)]:
        _saved[name] = sys.modules.pop(name)
    MISSING.clear()
    sys.meta_path.insert(0, OpenGLFinder())


def uninstall():
    from .. import GL
    sys.meta_path[:] = [f for f in sys.meta_path if not isinstance(f, OpenGLFinder)]
    for name in [n for n in sys.modules if _owned(n)]:
        del sys.modules[name]
    GL.ERROR_CHECKING = _saved.pop("ERROR_CHECKING", True)
    sys.modules.update(_saved)
    _saved.clear()
