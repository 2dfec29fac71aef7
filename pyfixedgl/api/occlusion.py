"""Query objects (GL 1.5 spec 4.1.6 and 6.1.12, ARB_occlusion_query; GL 3.3's
GL_ANY_SAMPLES_PASSED and GL 4.3's GL_ANY_SAMPLES_PASSED_CONSERVATIVE too, which Mesa's
compatibility context has; GL 3.3 / ARB_timer_query's GL_TIME_ELAPSED, glQueryCounter and
GL_TIMESTAMP; GL 3.0's GL_PRIMITIVES_GENERATED).

While an occlusion query is active, the shading kernels count the fragments that pass the
depth and stencil tests (pipeline/raster.py X_COUNT; pipeline/pixels.py for glBitmap,
glDrawPixels and glCopyPixels): the raster state carries the active query objects
(``Context.sample_queries``), so a draw outside any query runs the kernels it always did.
Rendering is synchronous, so a query that has ended is always available.

The three occlusion targets share one binding (Mesa's CurrentOcclusionObject), the timer
and the primitive query each have their own (CurrentTimerObject, PrimitivesGenerated), so
one of each may be active at once.  Times are nanoseconds of ``time.monotonic_ns`` (what
llvmpipe's os_time_get_nano reads: CLOCK_MONOTONIC), taken after the queued triangles are
drawn; GL_TIME_ELAPSED is the real time between glBeginQuery and glEndQuery (llvmpipe's
own figure is not: measured on libosmesa6, a query around one draw reads the timestamp
itself, an empty one 1 or 40).  GL_PRIMITIVES_GENERATED counts what Mesa counts
(measured): the primitives of each draw's own mode before clipping and culling
(u_decomposed_prims_for_vertices: a quad or a polygon is one, a quad strip of n vertices
(n - 2) / 2, an incomplete one none), in any polygon mode, nothing in selection or
feedback; glBitmap (each flush of its cache), glDrawPixels and a glCopyPixels that does not
blit draw st's quad, two triangles.

Names and errors as Mesa's main/queryobj.c gives them: glGenQueries reserves names that
glIsQuery does not know until glBeginQuery or glQueryCounter; either of those of a name
never generated creates it (compatibility profile); a query keeps the target it was first
used with; glGetQueryObject* of a name never used, active, or unknown is
GL_INVALID_OPERATION; deleting an active query ends it.  PyOpenGL returns glGenQueries'
names as a uint32 array (even one), glGetQueryiv as a numpy int32, glGetQueryObject(u)iv
as a numpy (u)int32 (a 64-bit result clamped) and glGetQueryObject(u)i64v as a numpy
(u)longlong.
"""
import numpy as np

from .. import constants as C
from . import buffers as _buffers
from ._common import ctx, gl_error, gl_time as now, outside_begin_end

OCCLUSION_TARGETS = (C.GL_SAMPLES_PASSED, C.GL_ANY_SAMPLES_PASSED, C.GL_ANY_SAMPLES_PASSED_CONSERVATIVE)
TARGETS = OCCLUSION_TARGETS + (C.GL_TIME_ELAPSED, C.GL_PRIMITIVES_GENERATED)   # glBeginQuery's
# the binding of each target (queryobj.c get_query_binding_point)
OCCLUSION, TIMER, PRIMITIVES = 0, 1, 2
BINDING = {**{t: OCCLUSION for t in OCCLUSION_TARGETS}, C.GL_TIME_ELAPSED: TIMER, C.GL_PRIMITIVES_GENERATED: PRIMITIVES}


def counter_bits(target):
    """GL_QUERY_COUNTER_BITS (measured on libosmesa6): 1 for the boolean occlusion targets
    (queryobj.c), 64 for the others (llvmpipe's uint64 counters and nanosecond clock)."""
    return 1 if target in (C.GL_ANY_SAMPLES_PASSED, C.GL_ANY_SAMPLES_PASSED_CONSERVATIVE) else 64


class QueryObject:
    """One query: its target (0 until first used), the fragments counted (occlusion), the
    primitives counted, or the time (the start while a timer runs, then the result)."""
    __slots__ = ("name", "target", "samples", "active", "ever_begun")

    def __init__(self, name):
        self.name, self.target, self.samples = name, 0, 0
        self.active = self.ever_begun = False

    def result(self):
        if self.target in (C.GL_ANY_SAMPLES_PASSED, C.GL_ANY_SAMPLES_PASSED_CONSERVATIVE):
            return int(self.samples > 0)
        return self.samples


def state(c):
    """(name -> QueryObject, {OCCLUSION: the active query or None})."""
    if not hasattr(c, "query_objects"):
        c.query_objects = {}
        c.query_max_name = 0
        c.query_bindings = {OCCLUSION: None, TIMER: None, PRIMITIVES: None}
    return c.query_objects, c.query_bindings


def _drawn(c):
    """The glBitmap cache and the queued triangles drawn, with the queries they were made
    under (Mesa's st_BeginQuery / st_EndQuery flush the bitmap cache)."""
    from . import pixels
    pixels.flush_bitmap_cache(c)
    c.fb.flush()


def _set_active(c, bindings):
    """The raster state's sample_queries follow the occlusion binding; the active
    GL_PRIMITIVES_GENERATED query is ``Context.primitive_query``."""
    _drawn(c)
    q = bindings[OCCLUSION]
    c.sample_queries = None if q is None else (q,)
    c.primitive_query = bindings[PRIMITIVES]


def count_primitives(c, n):
    """``n`` primitives drawn: into the active GL_PRIMITIVES_GENERATED query, if any."""
    q = getattr(c, "primitive_query", None)
    if q is not None:
        q.samples += n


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
            bindings[BINDING[q.target]] = None
            q.active = False
            _set_active(c, bindings)


def glIsQuery(id):
    """1 for a name that has been begun or counted into (PyOpenGL returns the GLboolean
    as an int)."""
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
    if bindings[BINDING[target]] is not None or name == 0:
        return gl_error(c, C.GL_INVALID_OPERATION, glBeginQuery, args)
    q = _named(c, objects, name)
    if q.active or (q.target and q.target != target):
        return gl_error(c, C.GL_INVALID_OPERATION, glBeginQuery, args)
    _set_active(c, bindings)     # (what came before is drawn first, and timed before the start)
    q.target, q.samples, q.active, q.ever_begun = int(target), 0, True, True
    if target == C.GL_TIME_ELAPSED:
        q.samples = now()        # the start, until glEndQuery
    bindings[BINDING[target]] = q
    _set_active(c, bindings)


def _named(c, objects, name):
    """The query named ``name``, made now if it was never generated (compatibility)."""
    q = objects.get(name)
    if q is None:
        q = objects[name] = QueryObject(name)
        c.query_max_name = max(c.query_max_name, name)
    return q


def glEndQuery(target):
    c = ctx()
    args = (target,)
    if not outside_begin_end(c, glEndQuery, args):
        return
    if target not in TARGETS:
        return gl_error(c, C.GL_INVALID_ENUM, glEndQuery, args)
    bindings = state(c)[1]
    q = bindings[BINDING[target]]
    if q is None or q.target != target:
        return gl_error(c, C.GL_INVALID_OPERATION, glEndQuery, args)
    bindings[BINDING[target]] = None     # (what is still queued keeps q in its raster state)
    q.active = False
    _set_active(c, bindings)
    if target == C.GL_TIME_ELAPSED:
        q.samples = now() - q.samples


def glQueryCounter(id, target):
    """GL 3.3 4.1.6: the GL time once every command before has completed (rendering is
    synchronous: now, after the queued triangles), into query ``id`` of target
    GL_TIMESTAMP.  Errors as queryobj.c's _mesa_QueryCounter (measured): a target other
    than GL_TIMESTAMP is GL_INVALID_ENUM; name 0, an active query or one of another
    target GL_INVALID_OPERATION; a name never generated is made."""
    c = ctx()
    args = (id, target)
    if not outside_begin_end(c, glQueryCounter, args, changes_state=False):
        return
    if target != C.GL_TIMESTAMP:
        return gl_error(c, C.GL_INVALID_ENUM, glQueryCounter, args)
    objects = state(c)[0]
    name = int(id)
    if name == 0:
        return gl_error(c, C.GL_INVALID_OPERATION, glQueryCounter, args)
    q = _named(c, objects, name)
    if q.active or (q.target and q.target != target):
        return gl_error(c, C.GL_INVALID_OPERATION, glQueryCounter, args)
    _drawn(c)
    q.target, q.ever_begun, q.samples = C.GL_TIMESTAMP, True, now()


def glGetQueryiv(target, pname, params=None):
    """GL_CURRENT_QUERY (the active query's name, 0: none; always 0 for GL_TIMESTAMP) or
    GL_QUERY_COUNTER_BITS."""
    c = ctx()
    args = (target, pname)
    if not outside_begin_end(c, glGetQueryiv, args, changes_state=False):
        return np.int32(0)
    if target not in TARGETS and target != C.GL_TIMESTAMP:
        gl_error(c, C.GL_INVALID_ENUM, glGetQueryiv, args)
        return np.int32(0)
    if pname == C.GL_CURRENT_QUERY:
        q = state(c)[1][BINDING[target]] if target in BINDING else None
        return np.int32(q.name if q is not None and q.target == target else 0)   # (its own target's only)
    if pname == C.GL_QUERY_COUNTER_BITS:
        return np.int32(counter_bits(target))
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


def glGetQueryObjecti64v(id, pname, params=None):
    """GL 3.3: the result as a numpy longlong (PyOpenGL's GLint64)."""
    return np.longlong(min(_object_value(glGetQueryObjecti64v, id, pname), 2 ** 63 - 1))


def glGetQueryObjectui64v(id, pname, params=None):
    return np.ulonglong(_object_value(glGetQueryObjectui64v, id, pname))


# ARB_occlusion_query's names (PyOpenGL's OpenGL.GL.ARB.occlusion_query)
glGenQueriesARB, glDeleteQueriesARB, glIsQueryARB = glGenQueries, glDeleteQueries, glIsQuery
glBeginQueryARB, glEndQueryARB, glGetQueryivARB = glBeginQuery, glEndQuery, glGetQueryiv
glGetQueryObjectivARB, glGetQueryObjectuivARB = glGetQueryObjectiv, glGetQueryObjectuiv

__all__ = [n for n in dir() if n.startswith("gl") and callable(globals()[n])]
