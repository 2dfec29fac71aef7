"""``from pyfixedgl.GL import *``: PyOpenGL's GL namespace, served by pyfixedgl.

The same names, enum values, aliases and calling conventions as ``OpenGL.GL``.
``ERROR_CHECKING`` (default True) is PyOpenGL's switch: when on, a call that records a
GL error raises ``GLError``; when off, the error waits for ``glGetError``.
"""
import ctypes
import sys as _sys
import types as _types

from ..constants import *  # noqa: F401,F403
from ..errors import GLError, Error, NullFunctionError, ErrorChecking as _ErrorChecking
from ..api.begin_end import *  # noqa: F401,F403
from ..api.transform import *  # noqa: F401,F403
from ..api.lighting import *  # noqa: F401,F403
from ..api.state import *  # noqa: F401,F403
from ..api.query import *  # noqa: F401,F403
from ..api.arrays import *  # noqa: F401,F403
from ..api.lists import *  # noqa: F401,F403
from ..api import begin_end as _be, transform as _tr, lighting as _li, state as _st, query as _q
from ..api import arrays as _ar, lists as _ls
from ..api.fog import *  # noqa: F401,F403
from ..api import fog as _fog
from ..api.attrib import *  # noqa: F401,F403
from ..api.evaluators import *  # noqa: F401,F403
from ..api import attrib as _atb, evaluators as _ev
from ..api.pixels import *  # noqa: F401,F403
from ..api import pixels as _px
from ..api.select import *  # noqa: F401,F403
from ..api import select as _sel
from ..api.texture import *  # noqa: F401,F403
from ..api import texture as _tx
from ..api.texgen import *  # noqa: F401,F403
from ..api import texgen as _tg
from ..api.accum import *  # noqa: F401,F403
from ..api import accum as _acc
from ..api.buffers import *  # noqa: F401,F403
from ..api import buffers as _buf
from ..api.color_buffers import *  # noqa: F401,F403
from ..api import color_buffers as _cb
from ..api.pixel_transfer import *  # noqa: F401,F403
from ..api import pixel_transfer as _ptr
from ..api.occlusion import *  # noqa: F401,F403
from ..api import occlusion as _occ
from ..api.color_index import *  # noqa: F401,F403
from ..api.typed import *  # noqa: F401,F403
from ..api.imaging import *  # noqa: F401,F403
from ..api.compressed import *  # noqa: F401,F403
from ..api import color_index as _ci, typed as _typed, imaging as _img, compressed as _cmp
from ..api.multitexture import *  # noqa: F401,F403
from ..api import multitexture as _mt

# the ctypes names PyOpenGL's star-import leaks (scripts use them without importing)
GLfloat = ctypes.c_float
GLdouble = ctypes.c_double
GLint = ctypes.c_int
GLuint = ctypes.c_uint
GLshort = ctypes.c_short
GLushort = ctypes.c_ushort
GLbyte = ctypes.c_byte
GLubyte = ctypes.c_ubyte
GLboolean = ctypes.c_ubyte
GLenum = ctypes.c_uint
GLbitfield = ctypes.c_uint
GLsizei = ctypes.c_int
GLclampf = ctypes.c_float
GLclampd = ctypes.c_double
GLvoid = None
GLfloat_2, GLfloat_3, GLfloat_4 = GLfloat * 2, GLfloat * 3, GLfloat * 4
GLdouble_2, GLdouble_3, GLdouble_4 = GLdouble * 2, GLdouble * 3, GLdouble * 4
GLint_2, GLint_3, GLint_4 = GLint * 2, GLint * 3, GLint * 4
GLubyte_3 = GLubyte * 3


def _public(mod):
    return [n for n in dir(mod) if n.startswith("gl") and callable(getattr(mod, n))]


__all__ = sorted(set(
    [n for n in dir(_sys.modules["pyfixedgl.constants"]) if n.startswith("GL_")]
    + _public(_be) + _public(_tr) + _public(_li) + _public(_st) + _public(_q) + _public(_ar) + _public(_ls)
    + _public(_fog) + _public(_atb) + _public(_ev) + ["GL_FOG_DISTANCE_MODE_NV", "GL_EYE_RADIAL_NV", "GL_EYE_PLANE_ABSOLUTE_NV"]
    + ["GLError", "Error", "NullFunctionError", "GLfloat", "GLdouble", "GLint", "GLuint", "GLshort",
       "GLushort", "GLbyte", "GLubyte", "GLboolean", "GLenum", "GLbitfield", "GLsizei", "GLclampf",
       "GLclampd", "GLvoid", "GLfloat_2", "GLfloat_3", "GLfloat_4", "GLdouble_2", "GLdouble_3",
       "GLdouble_4", "GLint_2", "GLint_3", "GLint_4", "GLubyte_3", "ctypes"]))
__all__ = sorted(set(__all__ + _public(_px) + _public(_sel) + _public(_tx) + _public(_tg) + _public(_acc) + _public(_cb) + _public(_ptr)
                      + [n for n in _public(_buf) + _public(_occ) + _public(_mt) if not n.endswith("ARB")]
                      + _public(_ci) + _typed.__all__ + _img.__all__ + _cmp.__all__))   # (ARB names: GL.ARB.vertex_buffer_object)


# Commands that display lists do not store (GL 1.5 spec 5.4: queries, client state,
# list management, pixel reads) or that record themselves (vertices and their
# attributes, vertex-array draws): every other gl* command is wrapped to be recorded.
_NOT_COMPILED = {
    "glBegin", "glEnd", "glArrayElement", "glDrawArrays", "glDrawElements", "glGenLists", "glNewList",
    "glEndList", "glDeleteLists", "glIsList", "glIsEnabled", "glGetError", "glGetString", "glReadPixels",
    "glFinish", "glFlush", "glPixelStorei", "glPixelStoref", "glEnableClientState", "glDisableClientState",
    "glVertexPointer", "glNormalPointer", "glColorPointer", "glTexCoordPointer", "glInterleavedArrays",
    "glEdgeFlag", "glEdgeFlagv", "glEdgeFlagPointer", "glEdgeFlagPointerb", "glDrawRangeElements", "glMultiDrawArrays", "glMultiDrawElements",
}
_NOT_COMPILED.update(("glPushClientAttrib", "glPopClientAttrib", "glGetMapfv", "glGetMapdv", "glGetMapiv"))
_NOT_COMPILED.update(("glBitmap", "glDrawPixels", "glPolygonStipple"))   # record themselves (api/pixels.py)
_NOT_COMPILED.update(("glPixelMapfv", "glPixelMapuiv", "glPixelMapusv"))   # record themselves (api/pixel_transfer.py)
_NOT_COMPILED.update(("glClientActiveTexture", "glClientActiveTextureARB"))   # client state (GL 1.5 5.4)
_NOT_COMPILED.add("glPointParameteriv")     # records itself (api/state.py)
_NOT_COMPILED.update(("glRotatef", "glTranslatef", "glScalef", "glPushMatrix", "glPopMatrix",
                      "glRotated", "glTranslated", "glScaled", "glRotate", "glTranslate", "glScale",
                      "glMaterialfv", "glMaterial"))  # (api/transform.py, api/lighting.py)
# the typed aliases call entry points that record themselves or are not compiled; the
# imaging entry points do not exist (api/imaging.py); residency and the version checks
# are queries; glIndexPointer is client state
_NOT_COMPILED.update(_typed.__all__ + _img.__all__ + ["glAreTexturesResident", "glIndexPointer"])
_NOT_COMPILED.add("glGetCompressedTexImage")
# GL 1.5 spec 5.4: glRenderMode, glSelectBuffer and glFeedbackBuffer execute immediately
# (the name-stack commands and glPassThrough are compiled)
_NOT_COMPILED.update(("glRenderMode", "glSelectBuffer", "glFeedbackBuffer"))
_NOT_COMPILED.update(("glTexImage1D", "glTexSubImage1D", "glTexImage2D", "glTexSubImage2D", "glTexImage3D",
                      "glTexSubImage3D", "glTexImage3DEXT", "glTexSubImage3DEXT"))  # record themselves (api/texture.py)
_NOT_COMPILED.update(("glGenTextures", "glDeleteTextures", "glIsTexture"))   # executed at once (GL 1.5 5.4)
_NOT_COMPILED.update(n for n in _public(_buf))
_NOT_COMPILED.update(("glGenQueries", "glDeleteQueries", "glIsQuery"))   # (glBeginQuery/glEndQuery are compiled: dlist.c save_BeginQuery)     # buffer object commands: executed at once (GL 1.5 5.4)
# (glSecondaryColor* and glFogCoord* record themselves: api/begin_end.py; their array
# pointers are client state)
_FAST_PREFIXES = ("glVertex", "glNormal", "glColor", "glTexCoord", "glGet", "glRect", "glSecondaryColor",
                  "glFogCoord")


def _wrap_compiled(namespace):
    wrapped = {}
    for name in __all__:
        fn = namespace.get(name)
        if (not name.startswith("gl") or not callable(fn) or name in _NOT_COMPILED
                or (name.startswith(_FAST_PREFIXES) and not name.startswith("glColorMaterial"))):
            continue
        if id(fn) not in wrapped:
            wrapped[id(fn)] = compiled(fn)
        namespace[name] = wrapped[id(fn)]


_wrap_compiled(globals())


class _GLModule(_types.ModuleType):
    @property
    def ERROR_CHECKING(self):
        return _ErrorChecking.enabled

    @ERROR_CHECKING.setter
    def ERROR_CHECKING(self, value):
        _ErrorChecking.enabled = bool(value)


_sys.modules[__name__].__class__ = _GLModule
