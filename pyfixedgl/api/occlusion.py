"""Occlusion queries (GL 1.5 spec 4.1.6 and 6.1.12, ARB_occlusion_query; GL 3.3's
GL_ANY_SAMPLES_PASSED and GL 4.3's GL_ANY_SAMPLES_PASSED_CONSERVATIVE too, which Mesa's
compatibility context has).

While a query is active, the shading kernels count the fragments that pass the depth and
stencil tests (pipeline/raster.py X_COUNT; pipeline/pixels.py for glBitmap, glDrawPixels
and glCopyPixels): the raster state carries the active query objects
(``Context.sample_queries``), so a draw outside any query runs the kernels it always did.
Rendering is synchronous, so a query that has ended is always available.

Names and errors as Mesa's main/queryobj.c gives them: glGenQueries reserves names that
glIsQuery does not know until glBeginQuery; glBeginQuery of a name never generated
creates it (compatibility profile); a query keeps the target it was first begun with;
glGetQueryObject* of a name never begun, active, or unknown is GL_INVALID_OPERATION;
deleting an active query ends it.  PyOpenGL returns glGenQueries' names as a uint32
array (even one), glGetQueryiv as a numpy int32 and glGetQueryObject(u)iv as a numpy
(u)int32.
"""
import numpy as np

from .. import constants as C
from . import buffers as _buffers
from ._common import ctx, gl_error, outside_begin_end

TARGETS = (C.GL_SAMPLES_PASSED, C.GL_ANY_SAMPLES_PASSED, C.GL_ANY_SAMPLES_PASSED_CONSERVATIVE)
OCCLUSION = 0               # the key of the occlusion targets' binding
COUNTER_BITS = 64          # llvmpipe's PIPE_QUERY_OCCLUSION_COUNTER (a uint64 per query)


class QueryObject:
    """One query: its target (0 until first begun) and the fragments counted."""
    __slots__ = ("name", "target", "samples", "active", "ever_begun")

    def __init__(self, name):
        self.name, self.target, self.samples = name, 0, 0
        self.active = self.ever_begun = False

    def result(self):
        return self.samples if self.target == C.GL_SAMPLES_PASSED else int(self.samples > 0)


def state(c):
    """(name -> QueryObject, {OCCLUSION: the active query or None})."""
    if not hasattr(c, "query_objects"):
        c.query_objects = {}
        c.query_max_name = 0
        # the three targets share one binding (Mesa's CurrentOcclusionObject)
        c.query_bindings = {OCCLUSION: None}
    return c.query_objects, c.query_bindings


def _set_active(c, bindings):
    """The raster state's sample_queries follow the bindings: the glBitmap cache and the
    queued triangles are drawn first with the queries they were made under (Mesa's
    st_BeginQuery / st_EndQuery flush the bitmap cache)."""
    from . import pixels
    pixels.flush_bitmap_cache(c)
    c.fb.flush()
    active = tuple(q for q in bindings.values() if q is not None)
    c.sample_queries = active or None


def glGenQueries(n, ids=None):
    """``n`` new names as a uint32 array (PyOpenGL's return, also for n = 1); they follow
    the highest name used."""
    if n < 0:        # (PyOpenGL sizes its output array first: numpy refuses, no GL call)
        raise ValueError("negative dimensions are not allowed")
    c = ctx()
    if not outside_begin_end(c, glGenQueries, (n,), changes_state=False):
        return None
    objects = state(c)[0]
    names = list(range(c.query_max_name + 1, c.query_max_name + 1 + n))
    for k in names:
        objects[k] = QueryObject(k)
    c.query_max_name += n
    return np.array(names, np.uint32)


def glDeleteQueries(n, ids):
    c = ctx()
    args = (n, ids)
    if not outside_begin_end(c, glDeleteQueries, args, changes_state=False):
        return
    if n < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glDeleteQueries, args)
    objects, bindings = state(c)
    for name in _buffers._names(ids)[:n]:     # (names as glDeleteBuffers takes them)
        q = objects.pop(name, None) if name else None
        if q is not None and q.active:         # (queryobj.c: ended, unbound)
            bindings[OCCLUSION] = None
            q.active = False
            _set_active(c, bindings)


def glIsQuery(id):
    """1 for a name that has been begun (PyOpenGL returns the GLboolean as an int)."""
    c = ctx()
    if not outside_begin_end(c, glIsQuery, (id,), changes_state=False):
        return 0
    q = state(c)[0].get(int(id))
    return int(q is not None and q.ever_begun)


def glBeginQuery(target, id):
    c = ctx()
    args = (target, id)
    if not outside_begin_end(c, glBeginQuery, args):
        return
    if target not in TARGETS:
        return gl_error(c, C.GL_INVALID_ENUM, glBeginQuery, args)
    objects, bindings = state(c)
    name = int(id)
    if bindings[OCCLUSION] is not None or name == 0:
        return gl_error(c, C.GL_INVALID_OPERATION, glBeginQuery, args)
    q = objects.get(name)
    if q is None:
        q = objects[name] = QueryObject(name)
        c.query_max_name = max(c.query_max_name, name)
    elif q.active or (q.target and q.target != target):
        return gl_error(c, C.GL_INVALID_OPERATION, glBeginQuery, args)
    q.target, q.samples, q.active, q.ever_begun = int(target), 0, True, True
    bindings[OCCLUSION] = q
    _set_active(c, bindings)


def glEndQuery(target):
    c = ctx()
    args = (target,)
    if not outside_begin_end(c, glEndQuery, args):
        return
    if target not in TARGETS:
        return gl_error(c, C.GL_INVALID_ENUM, glEndQuery, args)
    bindings = state(c)[1]
    q = bindings[OCCLUSION]
    if q is None:
        return gl_error(c, C.GL_INVALID_OPERATION, glEndQuery, args)
    bindings[OCCLUSION] = None           # (what is still queued keeps q in its raster state)
    q.active = False
    _set_active(c, bindings)


def glGetQueryiv(target, pname, params=None):
    """GL_CURRENT_QUERY (the active query's name, 0: none) or GL_QUERY_COUNTER_BITS."""
    c = ctx()
    args = (target, pname)
    if not outside_begin_end(c, glGetQueryiv, args, changes_state=False):
        return np.int32(0)
    if target not in TARGETS:
        gl_error(c, C.GL_INVALID_ENUM, glGetQueryiv, args)
        return np.int32(0)
    if pname == C.GL_CURRENT_QUERY:
        q = state(c)[1][OCCLUSION]
        return np.int32(q.name if q is not None and q.target == target else 0)   # (its own target's only)
    if pname == C.GL_QUERY_COUNTER_BITS:
        return np.int32(COUNTER_BITS)
    gl_error(c, C.GL_INVALID_ENUM, glGetQueryiv, args)
    return np.int32(0)


def _object_value(func, id, pname):
    c = ctx()
    args = (id, pname)
    if not outside_begin_end(c, func, args, changes_state=False):
        return 0
    q = state(c)[0].get(int(id)) if id else None
    if q is None or q.active or not q.ever_begun:
        gl_error(c, C.GL_INVALID_OPERATION, func, args)
        return 0
    if pname in (C.GL_QUERY_RESULT, C.GL_QUERY_RESULT_NO_WAIT):
        return q.result()
    if pname == C.GL_QUERY_RESULT_AVAILABLE:
        return 1
    if pname == C.GL_QUERY_TARGET:
        return q.target
    gl_error(c, C.GL_INVALID_ENUM, func, args)
    return 0


def glGetQueryObjectiv(id, pname, params=None):
    """The result (clamped to GLint, as queryobj.c does) as a numpy int32."""
    return np.int32(min(_object_value(glGetQueryObjectiv, id, pname), 0x7FFFFFFF))


def glGetQueryObjectuiv(id, pname, params=None):
    return np.uint32(min(_object_value(glGetQueryObjectuiv, id, pname), 0xFFFFFFFF))


# ARB_occlusion_query's names (PyOpenGL's OpenGL.GL.ARB.occlusion_query)
glGenQueriesARB, glDeleteQueriesARB, glIsQueryARB = glGenQueries, glDeleteQueries, glIsQuery
glBeginQueryARB, glEndQueryARB, glGetQueryivARB = glBeginQuery, glEndQuery, glGetQueryiv
glGetQueryObjectivARB, glGetQueryObjectuivARB = glGetQueryObjectiv, glGetQueryObjectuiv

__all__ = [n for n in dir() if n.startswith("gl") and callable(globals()[n])]
