"""The GLU polygon tessellator, with libGLU 9.0's output (SGI's libtess, as in Mesa's GLU).

The same algorithm as libGLU's ``src/libtess``, step for step, so that the callbacks come
in the same order with the same vertices and the combine callback gets the same
coordinates and weights bit for bit (Python floats are C doubles; the weights are rounded
to float as libGLU stores them): a half-edge mesh (mesh.c), the projection onto a plane
(normal.c), a sweep line over the vertices (sweep.c, with geom.c's predicates and
intersection in libGLU's operation order, a priority queue of a sorted array plus a heap
with priorityq.c's tie order, and dict.c's sorted list of active edges), the monotone
triangulation (tessmono.c) and the output as fans, strips, triangle lists or boundary loops
(render.c), including the quick fan of a single convex contour (render.c's renderCache).
Every function below names the libGLU function whose behaviour it reproduces.

The Python surface is PyOpenGL's (OpenGL/GLU/tess.py): ``gluNewTess()`` returns the
tessellator object; ``gluTessVertex(tess, location, data=None)`` (the vertex callback gets
``data``, None if none was given); ``gluTessBeginPolygon(tess, data)``; the combine callback
is called as ``combine(coords, vertex_data, weights[, polygon_data])`` with ``coords`` a
float64 array of 3, ``vertex_data`` a list of 4 (None where libGLU passes NULL) and
``weights`` a float32 array of 4, and returns the new vertex's data;
``gluGetTessProperty(tess, which)`` returns a float.  Errors go to the error callback as
libGLU reports them.  An exception raised by a callback is printed and the tessellation
goes on, as it does under PyOpenGL's ctypes callbacks (sys.exit() in a callback included).
"""
import math
import operator
import struct
import sys
import traceback

import numpy as np

from ._constants import (
    GLU_TESS_BEGIN, GLU_TESS_BEGIN_DATA, GLU_TESS_VERTEX, GLU_TESS_VERTEX_DATA, GLU_TESS_END,
    GLU_TESS_END_DATA, GLU_TESS_ERROR, GLU_TESS_ERROR_DATA, GLU_TESS_EDGE_FLAG,
    GLU_TESS_EDGE_FLAG_DATA, GLU_TESS_COMBINE, GLU_TESS_COMBINE_DATA, GLU_TESS_WINDING_RULE,
    GLU_TESS_BOUNDARY_ONLY, GLU_TESS_TOLERANCE, GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO,
    GLU_TESS_WINDING_POSITIVE, GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO,
    GLU_TESS_MISSING_BEGIN_POLYGON, GLU_TESS_MISSING_BEGIN_CONTOUR, GLU_TESS_MISSING_END_POLYGON,
    GLU_TESS_MISSING_END_CONTOUR, GLU_TESS_COORD_TOO_LARGE, GLU_TESS_NEED_COMBINE_CALLBACK,
    GLU_TESS_MAX_COORD, GLU_INVALID_ENUM, GLU_INVALID_VALUE)

__all__ = ['GLUtesselator', 'GLUtesselatorObj', 'GLUtriangulatorObj', 'gluNewTess',
           'gluDeleteTess', 'gluTessCallback', 'gluTessProperty', 'gluGetTessProperty',
           'gluTessNormal', 'gluTessBeginPolygon', 'gluTessBeginContour', 'gluTessVertex',
           'gluTessEndContour', 'gluTessEndPolygon', 'gluBeginPolygon', 'gluNextContour',
           'gluEndPolygon']

GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN = 2, 4, 5, 6

_NULL = object()            # libGLU's NULL data pointer (user data may itself be None)
_DORMANT, _IN_POLYGON, _IN_CONTOUR = 0, 1, 2     # tess.h TessState, in its order
_MAX_CACHE = 100                                 # tess.h TESS_MAX_CACHE
_SENTINEL = 4 * GLU_TESS_MAX_COORD               # sweep.c SENTINEL_COORD
_WINDING_RULES = (GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                  GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO)
_F = struct.Struct('f')


def _to_float32(x):
    """A double stored into a GLfloat (libGLU's combine weights)."""
    return _F.unpack(_F.pack(x))[0]


def _divide(a, b):
    """a / b with IEEE results for b == 0 (C's double division)."""
    if b != 0:
        return a / b
    if a != a or a == 0:
        return float('nan')
    return math.copysign(float('inf'), a) * math.copysign(1.0, b)


# ---------------------------------------------------------------- the mesh (mesh.h, mesh.c)

class _Vertex:
    __slots__ = ('next', 'prev', 'anEdge', 'data', 'coords', 's', 't', 'pqHandle')

    def __init__(self):
        self.next = self.prev = self.anEdge = None
        self.data = _NULL
        self.coords = [0.0, 0.0, 0.0]
        self.s = self.t = 0.0
        self.pqHandle = 0


class _Face:
    __slots__ = ('next', 'prev', 'anEdge', 'trail', 'marked', 'inside')

    def __init__(self):
        self.next = self.prev = self.anEdge = self.trail = None
        self.marked = self.inside = False


class _Edge:
    """A half-edge.  ``first`` marks the first half of libGLU's EdgePair (the one at the
    lower address), which MakeEdge and KillEdge use to find the pair."""
    __slots__ = ('next', 'Sym', 'Onext', 'Lnext', 'Org', 'Lface', 'activeRegion', 'winding',
                 'first')

    def __init__(self, first):
        self.next = self.Sym = self.Onext = self.Lnext = self.Org = self.Lface = None
        self.activeRegion = None
        self.winding = 0
        self.first = first


class _Mesh:
    """mesh.c __gl_meshNewMesh: the three circular lists with their dummy heads."""

    def __init__(self):
        v = self.vHead = _Vertex()
        f = self.fHead = _Face()
        e = self.eHead = _Edge(True)
        es = _Edge(False)
        v.next = v.prev = v
        f.next = f.prev = f
        e.next = e
        e.Sym = es
        es.next = es
        es.Sym = e


def _make_edge_pair(eNext):
    """mesh.c MakeEdge: a new edge pair forming its own loop, inserted before eNext."""
    e = _Edge(True)
    eSym = _Edge(False)
    if not eNext.first:
        eNext = eNext.Sym
    ePrev = eNext.Sym.next
    eSym.next = ePrev
    ePrev.Sym.next = e
    e.next = eNext
    eNext.Sym.next = eSym
    e.Sym = eSym
    e.Onext = e
    e.Lnext = eSym
    eSym.Sym = e
    eSym.Onext = eSym
    eSym.Lnext = e
    return e


def _splice(a, b):
    """mesh.c Splice: exchange a->Onext and b->Onext."""
    aOnext = a.Onext
    bOnext = b.Onext
    aOnext.Sym.Lnext = b
    bOnext.Sym.Lnext = a
    a.Onext = bOnext
    b.Onext = aOnext


def _link_before(new, nxt):
    """Insert into a circular doubly-linked list (vertices or faces) before nxt."""
    prev = nxt.prev
    new.prev = prev
    prev.next = new
    new.next = nxt
    nxt.prev = new


def _unlink(node):
    node.next.prev = node.prev
    node.prev.next = node.next


def _ring(e0, step):
    """The half-edges of e0's ring, from e0: around its origin (step Onext) or its left
    face (step Lnext)."""
    e = e0
    while True:
        yield e
        e = step(e)
        if e is e0:
            return


def _origin_ring(e0):
    return _ring(e0, _ONEXT)


def _face_ring(e0):
    return _ring(e0, _LNEXT)


_ONEXT = operator.attrgetter('Onext')
_LNEXT = operator.attrgetter('Lnext')


def _make_vertex(eOrig, vNext):
    """mesh.c MakeVertex: a new vertex before vNext, origin of eOrig's vertex loop."""
    vNew = _Vertex()
    _link_before(vNew, vNext)
    vNew.anEdge = eOrig
    for e in _origin_ring(eOrig):
        e.Org = vNew


def _make_face(eOrig, fNext):
    """mesh.c MakeFace: a new face before fNext, left face of eOrig's loop; it inherits
    fNext's inside flag."""
    fNew = _Face()
    _link_before(fNew, fNext)
    fNew.anEdge = eOrig
    fNew.inside = fNext.inside
    for e in _face_ring(eOrig):
        e.Lface = fNew


def _kill_edge(eDel):
    """mesh.c KillEdge: unlink an edge pair from the edge list."""
    if not eDel.first:
        eDel = eDel.Sym
    eNext = eDel.next
    ePrev = eDel.Sym.next
    eNext.Sym.next = ePrev
    ePrev.Sym.next = eNext


def _kill_vertex(vDel, newOrg):
    """mesh.c KillVertex."""
    for e in _origin_ring(vDel.anEdge):
        e.Org = newOrg
    _unlink(vDel)


def _kill_face(fDel, newLface):
    """mesh.c KillFace."""
    for e in _face_ring(fDel.anEdge):
        e.Lface = newLface
    _unlink(fDel)


def mesh_make_edge(mesh):
    """mesh.c __gl_meshMakeEdge: one edge, two vertices and a loop."""
    e = _make_edge_pair(mesh.eHead)
    _make_vertex(e, mesh.vHead)
    _make_vertex(e.Sym, mesh.vHead)
    _make_face(e, mesh.fHead)
    return e


def mesh_splice(eOrg, eDst):
    """mesh.c __gl_meshSplice: joins or splits vertices and loops."""
    if eOrg is eDst:
        return
    joiningVertices = joiningLoops = False
    if eDst.Org is not eOrg.Org:
        joiningVertices = True
        _kill_vertex(eDst.Org, eOrg.Org)
    if eDst.Lface is not eOrg.Lface:
        joiningLoops = True
        _kill_face(eDst.Lface, eOrg.Lface)
    _splice(eDst, eOrg)
    if not joiningVertices:
        _make_vertex(eDst, eOrg.Org)
        eOrg.Org.anEdge = eOrg
    if not joiningLoops:
        _make_face(eDst, eOrg.Lface)
        eOrg.Lface.anEdge = eOrg


def mesh_delete(eDel):
    """mesh.c __gl_meshDelete: removes an edge, joining or splitting loops."""
    eDelSym = eDel.Sym
    joiningLoops = False
    if eDel.Lface is not eDel.Sym.Lface:
        joiningLoops = True
        _kill_face(eDel.Lface, eDel.Sym.Lface)
    if eDel.Onext is eDel:
        _kill_vertex(eDel.Org, None)
    else:
        eDel.Sym.Lface.anEdge = eDel.Sym.Lnext
        eDel.Org.anEdge = eDel.Onext
        _splice(eDel, eDel.Sym.Lnext)
        if not joiningLoops:
            _make_face(eDel, eDel.Lface)
    if eDelSym.Onext is eDelSym:
        _kill_vertex(eDelSym.Org, None)
        _kill_face(eDelSym.Lface, None)
    else:
        eDel.Lface.anEdge = eDelSym.Sym.Lnext
        eDelSym.Org.anEdge = eDelSym.Onext
        _splice(eDelSym, eDelSym.Sym.Lnext)
    _kill_edge(eDel)


def mesh_add_edge_vertex(eOrg):
    """mesh.c __gl_meshAddEdgeVertex: eNew = eOrg->Lnext with a new vertex at its Dst."""
    eNew = _make_edge_pair(eOrg)
    eNewSym = eNew.Sym
    _splice(eNew, eOrg.Lnext)
    eNew.Org = eOrg.Sym.Org
    _make_vertex(eNewSym, eNew.Org)
    eNew.Lface = eNewSym.Lface = eOrg.Lface
    return eNew


def mesh_split_edge(eOrg):
    """mesh.c __gl_meshSplitEdge: eOrg becomes eOrg, eNew with eNew == eOrg->Lnext."""
    eNew = mesh_add_edge_vertex(eOrg).Sym
    _splice(eOrg.Sym, eOrg.Sym.Sym.Lnext)
    _splice(eOrg.Sym, eNew)
    eOrg.Sym.Org = eNew.Org
    eNew.Sym.Org.anEdge = eNew.Sym
    eNew.Sym.Lface = eOrg.Sym.Lface
    eNew.winding = eOrg.winding
    eNew.Sym.winding = eOrg.Sym.winding
    return eNew


def mesh_connect(eOrg, eDst):
    """mesh.c __gl_meshConnect: a new edge from eOrg->Dst to eDst->Org."""
    eNew = _make_edge_pair(eOrg)
    eNewSym = eNew.Sym
    joiningLoops = False
    if eDst.Lface is not eOrg.Lface:
        joiningLoops = True
        _kill_face(eDst.Lface, eOrg.Lface)
    _splice(eNew, eOrg.Lnext)
    _splice(eNewSym, eDst)
    eNew.Org = eOrg.Sym.Org
    eNewSym.Org = eDst.Org
    eNew.Lface = eNewSym.Lface = eOrg.Lface
    eOrg.Lface.anEdge = eNewSym
    if not joiningLoops:
        _make_face(eNew, eOrg.Lface)
    return eNew


# ------------------------------------------------------------------ predicates (geom.c)

def _vert_leq(u, v):
    """geom.h VertLeq."""
    return u.s < v.s or (u.s == v.s and u.t <= v.t)


def _edge_eval(u, v, w):
    """geom.c __gl_edgeEval: signed t distance of v from the edge uw."""
    gapL = v.s - u.s
    gapR = w.s - v.s
    if gapL + gapR > 0:
        if gapL < gapR:
            return (v.t - u.t) + (u.t - w.t) * (gapL / (gapL + gapR))
        return (v.t - w.t) + (w.t - u.t) * (gapR / (gapL + gapR))
    return 0.0


def _edge_sign(u, v, w):
    """geom.c __gl_edgeSign: the sign of _edge_eval, cheaper."""
    gapL = v.s - u.s
    gapR = w.s - v.s
    if gapL + gapR > 0:
        return (v.t - w.t) * gapL + (v.t - u.t) * gapR
    return 0.0


def _interpolate(a, x, b, y):
    """geom.c RealInterpolate: (b*x + a*y) / (a+b) computed stably, a and b clamped at 0."""
    a = 0 if a < 0 else a
    b = 0 if b < 0 else b
    if a <= b:
        if b == 0:
            return (x + y) / 2
        return x + (y - x) * (a / (a + b))
    return y + (x - y) * (b / (a + b))


class _Point:
    __slots__ = ('s', 't', 'coords', 'data')


class _Swapped:
    """A vertex seen with s and t exchanged: geom.c's Trans* predicates are its VertLeq,
    EdgeEval and EdgeSign with the coordinates transposed, operation for operation."""
    __slots__ = ('s', 't')

    def __init__(self, v):
        self.s = v.t
        self.t = v.s


def _intersect_s(o1, d1, o2, d2):
    """The s half of geom.c __gl_edgeIntersect: the crossing's s, and the four vertices
    in the order it left them (libGLU's t half starts from that order)."""
    if not _vert_leq(o1, d1):
        o1, d1 = d1, o1
    if not _vert_leq(o2, d2):
        o2, d2 = d2, o2
    if not _vert_leq(o1, o2):
        o1, o2 = o2, o1
        d1, d2 = d2, d1
    if not _vert_leq(o2, d1):
        return (o2.s + d1.s) / 2, (o1, d1, o2, d2)
    if _vert_leq(d1, d2):
        z1 = _edge_eval(o1, o2, d1)
        z2 = _edge_eval(o2, d1, d2)
        far = d1
    else:
        z1 = _edge_sign(o1, o2, d1)
        z2 = -_edge_sign(o1, d2, d1)
        far = d2
    if z1 + z2 < 0:
        z1 = -z1
        z2 = -z2
    return _interpolate(z1, o2.s, z2, far.s), (o1, d1, o2, d2)


def _edge_intersect(o1, d1, o2, d2, v):
    """geom.c __gl_edgeIntersect: the crossing of (o1,d1) and (o2,d2) into v.s, v.t; the
    t half (TransLeq, TransEval, TransSign) is the s half on transposed vertices."""
    v.s, order = _intersect_s(o1, d1, o2, d2)
    v.t = _intersect_s(*[_Swapped(p) for p in order])[0]


# ------------------------------------------------------ priority queue (priorityq*.c)

class _Heap:
    """priorityq-heap.c: a binary heap of vertices with handles (1-based arrays)."""

    def __init__(self):
        self.size = 0
        self.nodes = [0, 1, 0]          # nodes[i] = handle at heap position i
        self.keys = [None, None, None]  # handles[h].key
        self.where = [0, 0, 0]          # handles[h].node
        self.freeList = 0
        self.initialized = False

    def _grow(self, n):
        while len(self.nodes) <= n + 1:
            self.nodes.append(0)
            self.keys.append(None)
            self.where.append(0)

    def _float_down(self, curr):
        n, h, k = self.nodes, self.where, self.keys
        hCurr = n[curr]
        while True:
            child = curr << 1
            if child < self.size and _vert_leq(k[n[child + 1]], k[n[child]]):
                child += 1
            hChild = n[child] if child < len(n) else 0
            if child > self.size or _vert_leq(k[hCurr], k[hChild]):
                n[curr] = hCurr
                h[hCurr] = curr
                break
            n[curr] = hChild
            h[hChild] = curr
            curr = child

    def _float_up(self, curr):
        n, h, k = self.nodes, self.where, self.keys
        hCurr = n[curr]
        while True:
            parent = curr >> 1
            hParent = n[parent]
            if parent == 0 or _vert_leq(k[hParent], k[hCurr]):
                n[curr] = hCurr
                h[hCurr] = curr
                break
            n[curr] = hParent
            h[hParent] = curr
            curr = parent

    def init(self):
        for i in range(self.size, 0, -1):
            self._float_down(i)
        self.initialized = True

    def insert(self, key):
        self.size += 1
        curr = self.size
        self._grow(2 * curr + 1)
        if self.freeList == 0:
            handle = curr
        else:
            handle = self.freeList
            self.freeList = self.where[handle]
        self.nodes[curr] = handle
        self.where[handle] = curr
        self.keys[handle] = key
        if self.initialized:
            self._float_up(curr)
        return handle

    def minimum(self):
        return self.keys[self.nodes[1]]

    def extract_min(self):
        n, h = self.nodes, self.where
        hMin = n[1]
        least = self.keys[hMin]
        if self.size > 0:
            n[1] = n[self.size]
            h[n[1]] = 1
            self.keys[hMin] = None
            h[hMin] = self.freeList
            self.freeList = hMin
            self.size -= 1
            if self.size > 0:
                self._float_down(1)
        return least

    def delete(self, hCurr):
        n, h, k = self.nodes, self.where, self.keys
        curr = h[hCurr]
        n[curr] = n[self.size]
        h[n[curr]] = curr
        self.size -= 1
        if curr <= self.size:
            if curr <= 1 or _vert_leq(k[n[curr >> 1]], k[n[curr]]):
                self._float_down(curr)
            else:
                self._float_up(curr)
        k[hCurr] = None
        h[hCurr] = self.freeList
        self.freeList = hCurr


class _EventQueue:
    """priorityq.c: the initial vertices in an array sorted once (libGLU's randomised
    quicksort with its fixed seed, so equal vertices come out in libGLU's order), later
    ones in a heap; negative handles index the array."""

    def __init__(self):
        self.heap = _Heap()
        self.keys = []
        self.order = []
        self.size = 0
        self.initialized = False

    def insert(self, key):
        if self.initialized:
            return self.heap.insert(key)
        curr = self.size
        self.size += 1
        self.keys.append(key)
        return -(curr + 1)

    def init(self):
        """priorityq.c __gl_pqSortInit."""
        keys = self.keys
        order = self.order = list(range(self.size))
        seed = 2016473283
        stack = [(0, self.size - 1)]
        while stack:
            p, r = stack.pop()
            while r > p + 10:
                seed = (seed * 1539415821 + 1) & 0xFFFFFFFFFFFFFFFF
                i = p + seed % (r - p + 1)
                piv = order[i]
                order[i] = order[p]
                order[p] = piv
                pk = keys[piv]
                i = p - 1
                j = r + 1
                while True:
                    i += 1
                    while not _vert_leq(keys[order[i]], pk):
                        i += 1
                    j -= 1
                    while not _vert_leq(pk, keys[order[j]]):
                        j -= 1
                    order[i], order[j] = order[j], order[i]
                    if not i < j:
                        break
                order[i], order[j] = order[j], order[i]
                if i - p < r - j:
                    stack.append((j + 1, r))
                    r = i - 1
                else:
                    stack.append((p, i - 1))
                    p = j + 1
            for i in range(p + 1, r + 1):
                piv = order[i]
                pk = keys[piv]
                j = i
                while j > p and not _vert_leq(pk, keys[order[j - 1]]):
                    order[j] = order[j - 1]
                    j -= 1
                order[j] = piv
        self.initialized = True
        self.heap.init()

    def _sorted_min(self):
        return self.keys[self.order[self.size - 1]]

    def _trim(self):
        while self.size > 0 and self.keys[self.order[self.size - 1]] is None:
            self.size -= 1

    def _heap_first(self):
        """priorityq.c: whether the next event is the heap's (on a tie it is)."""
        return self.size == 0 or (self.heap.size != 0
                                  and _vert_leq(self.heap.minimum(), self._sorted_min()))

    def extract_min(self):
        """priorityq.c __gl_pqSortExtractMin."""
        if self._heap_first():
            return self.heap.extract_min()
        sortMin = self._sorted_min()
        self.size -= 1
        self._trim()
        return sortMin

    def minimum(self):
        return self.heap.minimum() if self._heap_first() else self._sorted_min()

    def delete(self, handle):
        if handle >= 0:
            self.heap.delete(handle)
            return
        self.keys[-(handle + 1)] = None
        self._trim()


# ------------------------------------------------------- edge dictionary (dict.c, sweep.h)

class _Node:
    __slots__ = ('key', 'next', 'prev')


class _Region:
    """sweep.h ActiveRegion."""
    __slots__ = ('eUp', 'nodeUp', 'windingNumber', 'inside', 'sentinel', 'dirty',
                 'fixUpperEdge')

    def __init__(self, eUp=None):
        self.eUp = eUp
        self.nodeUp = None
        self.windingNumber = 0
        self.inside = self.sentinel = self.dirty = self.fixUpperEdge = False


def _below(r):
    return r.nodeUp.prev.key


def _above(r):
    return r.nodeUp.next.key


def _add_winding(eDst, eSrc):
    """sweep.c / tessmono.c AddWinding."""
    eDst.winding += eSrc.winding
    eDst.Sym.winding += eSrc.Sym.winding


class _Sweep:
    """sweep.c: the plane sweep that splits the contours into monotone inside/outside
    regions, with the state libGLU keeps in the tessellator (event, dict, pq)."""

    def __init__(self, tess, mesh):
        self.tess = tess
        self.mesh = mesh
        self.rule = tess._winding
        self.event = None
        self.pq = None
        head = self.head = _Node()
        head.key = None
        head.next = head.prev = head

    # dict.c (the list version) with sweep.c EdgeLeq as its order
    def _edge_leq(self, reg1, reg2):
        """sweep.c EdgeLeq."""
        event = self.event
        e1 = reg1.eUp
        e2 = reg2.eUp
        if e1.Sym.Org is event:
            if e2.Sym.Org is event:
                if _vert_leq(e1.Org, e2.Org):
                    return _edge_sign(e2.Sym.Org, e1.Org, e2.Org) <= 0
                return _edge_sign(e1.Sym.Org, e2.Org, e1.Org) >= 0
            return _edge_sign(e2.Sym.Org, event, e2.Org) <= 0
        if e2.Sym.Org is event:
            return _edge_sign(e1.Sym.Org, event, e1.Org) >= 0
        t1 = _edge_eval(e1.Sym.Org, event, e1.Org)
        t2 = _edge_eval(e2.Sym.Org, event, e2.Org)
        return t1 >= t2

    def _dict_insert_before(self, node, key):
        """dict.c __gl_dictListInsertBefore."""
        while True:
            node = node.prev
            if node.key is None or self._edge_leq(node.key, key):
                break
        new = _Node()
        new.key = key
        new.next = node.next
        node.next.prev = new
        new.prev = node
        node.next = new
        return new

    def _dict_search(self, key):
        """dict.c __gl_dictListSearch."""
        node = self.head
        while True:
            node = node.next
            if node.key is None or self._edge_leq(key, node.key):
                return node

    # ------------------------------------------------------------- regions
    def _is_inside(self, n):
        """sweep.c IsWindingInside."""
        rule = self.rule
        if rule == GLU_TESS_WINDING_ODD:
            return bool(n & 1)
        if rule == GLU_TESS_WINDING_NONZERO:
            return n != 0
        if rule == GLU_TESS_WINDING_POSITIVE:
            return n > 0
        if rule == GLU_TESS_WINDING_NEGATIVE:
            return n < 0
        return n >= 2 or n <= -2

    def _delete_region(self, reg):
        """sweep.c DeleteRegion."""
        reg.eUp.activeRegion = None
        _unlink(reg.nodeUp)

    @staticmethod
    def _fix_upper_edge(reg, newEdge):
        """sweep.c FixUpperEdge."""
        mesh_delete(reg.eUp)
        reg.fixUpperEdge = False
        reg.eUp = newEdge
        newEdge.activeRegion = reg

    def _top_left_region(self, reg):
        """sweep.c TopLeftRegion."""
        org = reg.eUp.Org
        while True:
            reg = _above(reg)
            if reg.eUp.Org is not org:
                break
        if reg.fixUpperEdge:
            e = mesh_connect(_below(reg).eUp.Sym, reg.eUp.Lnext)
            self._fix_upper_edge(reg, e)
            reg = _above(reg)
        return reg

    @staticmethod
    def _top_right_region(reg):
        """sweep.c TopRightRegion."""
        dst = reg.eUp.Sym.Org
        while True:
            reg = _above(reg)
            if reg.eUp.Sym.Org is not dst:
                return reg

    def _add_region_below(self, regAbove, eNewUp):
        """sweep.c AddRegionBelow."""
        regNew = _Region(eNewUp)
        regNew.nodeUp = self._dict_insert_before(regAbove.nodeUp, regNew)
        eNewUp.activeRegion = regNew
        return regNew

    def _compute_winding(self, reg):
        """sweep.c ComputeWinding."""
        reg.windingNumber = _above(reg).windingNumber + reg.eUp.winding
        reg.inside = self._is_inside(reg.windingNumber)

    def _finish_region(self, reg):
        """sweep.c FinishRegion."""
        e = reg.eUp
        f = e.Lface
        f.inside = reg.inside
        f.anEdge = e
        self._delete_region(reg)

    def _finish_left_regions(self, regFirst, regLast):
        """sweep.c FinishLeftRegions."""
        regPrev = regFirst
        ePrev = regFirst.eUp
        while regPrev is not regLast:
            regPrev.fixUpperEdge = False
            reg = _below(regPrev)
            e = reg.eUp
            if e.Org is not ePrev.Org:
                if not reg.fixUpperEdge:
                    self._finish_region(regPrev)
                    break
                e = mesh_connect(ePrev.Onext.Sym, e.Sym)
                self._fix_upper_edge(reg, e)
            if ePrev.Onext is not e:
                mesh_splice(e.Sym.Lnext, e)
                mesh_splice(ePrev, e)
            self._finish_region(regPrev)
            ePrev = reg.eUp
            regPrev = reg
        return ePrev

    def _add_right_edges(self, regUp, eFirst, eLast, eTopLeft, cleanUp):
        """sweep.c AddRightEdges."""
        e = eFirst
        while True:
            self._add_region_below(regUp, e.Sym)
            e = e.Onext
            if e is eLast:
                break
        if eTopLeft is None:
            eTopLeft = _below(regUp).eUp.Sym.Onext
        regPrev = regUp
        ePrev = eTopLeft
        firstTime = True
        while True:
            reg = _below(regPrev)
            e = reg.eUp.Sym
            if e.Org is not ePrev.Org:
                break
            if e.Onext is not ePrev:
                mesh_splice(e.Sym.Lnext, e)
                mesh_splice(ePrev.Sym.Lnext, e)
            reg.windingNumber = regPrev.windingNumber - e.winding
            reg.inside = self._is_inside(reg.windingNumber)
            regPrev.dirty = True
            if not firstTime and self._check_for_right_splice(regPrev):
                _add_winding(e, ePrev)
                self._delete_region(regPrev)
                mesh_delete(ePrev)
            firstTime = False
            regPrev = reg
            ePrev = e
        regPrev.dirty = True
        if cleanUp:
            self._walk_dirty_regions(regPrev)

    # ------------------------------------------------------------- combine
    def _call_combine(self, isect, data, weights, needed):
        """sweep.c CallCombine."""
        tess = self.tess
        isect.data = _NULL
        result = tess._combine(list(isect.coords), data, weights)
        if result is not _NULL:
            isect.data = result
        else:
            if not needed:
                isect.data = data[0]
            elif not tess._fatal:
                tess._error(GLU_TESS_NEED_COMBINE_CALLBACK)
                tess._fatal = True

    def _splice_merge_vertices(self, e1, e2):
        """sweep.c SpliceMergeVertices: e1->Org is kept, e2->Org merged into it."""
        data = [e1.Org.data, e2.Org.data, _NULL, _NULL]
        self._call_combine(e1.Org, data, [0.5, 0.5, 0.0, 0.0], False)
        mesh_splice(e1, e2)

    @staticmethod
    def _vertex_weights(isect, org, dst, weights, at):
        """sweep.c VertexWeights (weights are GLfloat in libGLU)."""
        t1 = abs(org.s - isect.s) + abs(org.t - isect.t)
        t2 = abs(dst.s - isect.s) + abs(dst.t - isect.t)
        w0 = weights[at] = _to_float32(_divide(0.5 * t2, t1 + t2))
        w1 = weights[at + 1] = _to_float32(_divide(0.5 * t1, t1 + t2))
        c, oc, dc = isect.coords, org.coords, dst.coords
        c[0] += w0 * oc[0] + w1 * dc[0]
        c[1] += w0 * oc[1] + w1 * dc[1]
        c[2] += w0 * oc[2] + w1 * dc[2]

    def _get_intersect_data(self, isect, orgUp, dstUp, orgLo, dstLo):
        """sweep.c GetIntersectData."""
        data = [orgUp.data, dstUp.data, orgLo.data, dstLo.data]
        weights = [0.0, 0.0, 0.0, 0.0]
        isect.coords = [0.0, 0.0, 0.0]
        self._vertex_weights(isect, orgUp, dstUp, weights, 0)
        self._vertex_weights(isect, orgLo, dstLo, weights, 2)
        self._call_combine(isect, data, weights, True)

    # ------------------------------------------------------------- splices
    def _check_for_right_splice(self, regUp):
        """sweep.c CheckForRightSplice."""
        regLo = _below(regUp)
        eUp = regUp.eUp
        eLo = regLo.eUp
        if _vert_leq(eUp.Org, eLo.Org):
            if _edge_sign(eLo.Sym.Org, eUp.Org, eLo.Org) > 0:
                return False
            if not (eUp.Org.s == eLo.Org.s and eUp.Org.t == eLo.Org.t):
                mesh_split_edge(eLo.Sym)
                mesh_splice(eUp, eLo.Sym.Lnext)
                regUp.dirty = regLo.dirty = True
            elif eUp.Org is not eLo.Org:
                self.pq.delete(eUp.Org.pqHandle)
                self._splice_merge_vertices(eLo.Sym.Lnext, eUp)
        else:
            if _edge_sign(eUp.Sym.Org, eLo.Org, eUp.Org) < 0:
                return False
            _above(regUp).dirty = regUp.dirty = True
            mesh_split_edge(eUp.Sym)
            mesh_splice(eLo.Sym.Lnext, eUp)
        return True

    def _check_for_left_splice(self, regUp):
        """sweep.c CheckForLeftSplice."""
        regLo = _below(regUp)
        eUp = regUp.eUp
        eLo = regLo.eUp
        if _vert_leq(eUp.Sym.Org, eLo.Sym.Org):
            if _edge_sign(eUp.Sym.Org, eLo.Sym.Org, eUp.Org) < 0:
                return False
            _above(regUp).dirty = regUp.dirty = True
            e = mesh_split_edge(eUp)
            mesh_splice(eLo.Sym, e)
            e.Lface.inside = regUp.inside
        else:
            if _edge_sign(eLo.Sym.Org, eUp.Sym.Org, eLo.Org) > 0:
                return False
            regUp.dirty = regLo.dirty = True
            e = mesh_split_edge(eLo)
            mesh_splice(eUp.Lnext, eLo.Sym)
            e.Sym.Lface.inside = regUp.inside
        return True

    def _check_for_intersect(self, regUp):
        """sweep.c CheckForIntersect; True when it called AddRightEdges recursively."""
        event = self.event
        regLo = _below(regUp)
        eUp = regUp.eUp
        eLo = regLo.eUp
        orgUp = eUp.Org
        orgLo = eLo.Org
        dstUp = eUp.Sym.Org
        dstLo = eLo.Sym.Org
        if orgUp is orgLo:
            return False
        tMinUp = orgUp.t if orgUp.t <= dstUp.t else dstUp.t
        tMaxLo = orgLo.t if orgLo.t >= dstLo.t else dstLo.t
        if tMinUp > tMaxLo:
            return False
        if _vert_leq(orgUp, orgLo):
            if _edge_sign(dstLo, orgUp, orgLo) > 0:
                return False
        else:
            if _edge_sign(dstUp, orgLo, orgUp) < 0:
                return False
        isect = _Point()
        _edge_intersect(dstUp, orgUp, dstLo, orgLo, isect)
        if _vert_leq(isect, event):
            isect.s = event.s
            isect.t = event.t
        orgMin = orgUp if _vert_leq(orgUp, orgLo) else orgLo
        if _vert_leq(orgMin, isect):
            isect.s = orgMin.s
            isect.t = orgMin.t
        if ((isect.s == orgUp.s and isect.t == orgUp.t)
                or (isect.s == orgLo.s and isect.t == orgLo.t)):
            self._check_for_right_splice(regUp)
            return False
        if ((not (dstUp.s == event.s and dstUp.t == event.t)
             and _edge_sign(dstUp, event, isect) >= 0)
                or (not (dstLo.s == event.s and dstLo.t == event.t)
                    and _edge_sign(dstLo, event, isect) <= 0)):
            if dstLo is event:
                mesh_split_edge(eUp.Sym)
                mesh_splice(eLo.Sym, eUp)
                regUp = self._top_left_region(regUp)
                eUp = _below(regUp).eUp
                self._finish_left_regions(_below(regUp), regLo)
                self._add_right_edges(regUp, eUp.Sym.Lnext, eUp, eUp, True)
                return True
            if dstUp is event:
                mesh_split_edge(eLo.Sym)
                mesh_splice(eUp.Lnext, eLo.Sym.Lnext)
                regLo = regUp
                regUp = self._top_right_region(regUp)
                e = _below(regUp).eUp.Sym.Onext
                regLo.eUp = eLo.Sym.Lnext
                eLo = self._finish_left_regions(regLo, None)
                self._add_right_edges(regUp, eLo.Onext, eUp.Sym.Onext, e, True)
                return True
            if _edge_sign(dstUp, event, isect) >= 0:
                _above(regUp).dirty = regUp.dirty = True
                mesh_split_edge(eUp.Sym)
                eUp.Org.s = event.s
                eUp.Org.t = event.t
            if _edge_sign(dstLo, event, isect) <= 0:
                regUp.dirty = regLo.dirty = True
                mesh_split_edge(eLo.Sym)
                eLo.Org.s = event.s
                eLo.Org.t = event.t
            return False
        mesh_split_edge(eUp.Sym)
        mesh_split_edge(eLo.Sym)
        mesh_splice(eLo.Sym.Lnext, eUp)
        eUp.Org.s = isect.s
        eUp.Org.t = isect.t
        eUp.Org.pqHandle = self.pq.insert(eUp.Org)
        self._get_intersect_data(eUp.Org, orgUp, dstUp, orgLo, dstLo)
        _above(regUp).dirty = regUp.dirty = regLo.dirty = True
        return False

    def _walk_dirty_regions(self, regUp):
        """sweep.c WalkDirtyRegions."""
        regLo = _below(regUp)
        while True:
            while regLo.dirty:
                regUp = regLo
                regLo = _below(regLo)
            if not regUp.dirty:
                regLo = regUp
                regUp = _above(regUp)
                if regUp is None or not regUp.dirty:
                    return
            regUp.dirty = False
            eUp = regUp.eUp
            eLo = regLo.eUp
            if eUp.Sym.Org is not eLo.Sym.Org:
                if self._check_for_left_splice(regUp):
                    if regLo.fixUpperEdge:
                        self._delete_region(regLo)
                        mesh_delete(eLo)
                        regLo = _below(regUp)
                        eLo = regLo.eUp
                    elif regUp.fixUpperEdge:
                        self._delete_region(regUp)
                        mesh_delete(eUp)
                        regUp = _above(regLo)
                        eUp = regUp.eUp
            if eUp.Org is not eLo.Org:
                if (eUp.Sym.Org is not eLo.Sym.Org
                        and not regUp.fixUpperEdge and not regLo.fixUpperEdge
                        and (eUp.Sym.Org is self.event or eLo.Sym.Org is self.event)):
                    if self._check_for_intersect(regUp):
                        return
                else:
                    self._check_for_right_splice(regUp)
            if eUp.Org is eLo.Org and eUp.Sym.Org is eLo.Sym.Org:
                _add_winding(eLo, eUp)
                self._delete_region(regUp)
                mesh_delete(eUp)
                regUp = _above(regLo)

    # ------------------------------------------------------------- events
    def _connect_right_vertex(self, regUp, eBottomLeft):
        """sweep.c ConnectRightVertex."""
        event = self.event
        eTopLeft = eBottomLeft.Onext
        regLo = _below(regUp)
        eUp = regUp.eUp
        eLo = regLo.eUp
        degenerate = False
        if eUp.Sym.Org is not eLo.Sym.Org:
            self._check_for_intersect(regUp)
        if eUp.Org.s == event.s and eUp.Org.t == event.t:
            mesh_splice(eTopLeft.Sym.Lnext, eUp)
            regUp = self._top_left_region(regUp)
            eTopLeft = _below(regUp).eUp
            self._finish_left_regions(_below(regUp), regLo)
            degenerate = True
        if eLo.Org.s == event.s and eLo.Org.t == event.t:
            mesh_splice(eBottomLeft, eLo.Sym.Lnext)
            eBottomLeft = self._finish_left_regions(regLo, None)
            degenerate = True
        if degenerate:
            self._add_right_edges(regUp, eBottomLeft.Onext, eTopLeft, eTopLeft, True)
            return
        if _vert_leq(eLo.Org, eUp.Org):
            eNew = eLo.Sym.Lnext
        else:
            eNew = eUp
        eNew = mesh_connect(eBottomLeft.Onext.Sym, eNew)
        self._add_right_edges(regUp, eNew, eNew.Onext, eNew.Onext, False)
        eNew.Sym.activeRegion.fixUpperEdge = True
        self._walk_dirty_regions(regUp)

    def _connect_left_degenerate(self, regUp, vEvent):
        """sweep.c ConnectLeftDegenerate (as built with NDEBUG: its asserted-impossible
        branches are kept)."""
        e = regUp.eUp
        if e.Org.s == vEvent.s and e.Org.t == vEvent.t:
            self._splice_merge_vertices(e, vEvent.anEdge)
            return
        if not (e.Sym.Org.s == vEvent.s and e.Sym.Org.t == vEvent.t):
            mesh_split_edge(e.Sym)
            if regUp.fixUpperEdge:
                mesh_delete(e.Onext)
                regUp.fixUpperEdge = False
            mesh_splice(vEvent.anEdge, e)
            self._sweep_event(vEvent)
            return
        regUp = self._top_right_region(regUp)
        reg = _below(regUp)
        eTopRight = reg.eUp.Sym
        eTopLeft = eLast = eTopRight.Onext
        if reg.fixUpperEdge:
            self._delete_region(reg)
            mesh_delete(eTopRight)
            eTopRight = eTopLeft.Sym.Lnext
        mesh_splice(vEvent.anEdge, eTopRight)
        if not _vert_leq(eTopLeft.Sym.Org, eTopLeft.Org):
            eTopLeft = None
        self._add_right_edges(regUp, eTopRight.Onext, eLast, eTopLeft, True)

    def _connect_left_vertex(self, vEvent):
        """sweep.c ConnectLeftVertex."""
        tmp = _Region(vEvent.anEdge.Sym)
        regUp = self._dict_search(tmp).key
        regLo = _below(regUp)
        eUp = regUp.eUp
        eLo = regLo.eUp
        if _edge_sign(eUp.Sym.Org, vEvent, eUp.Org) == 0:
            self._connect_left_degenerate(regUp, vEvent)
            return
        reg = regUp if _vert_leq(eLo.Sym.Org, eUp.Sym.Org) else regLo
        if regUp.inside or reg.fixUpperEdge:
            if reg is regUp:
                eNew = mesh_connect(vEvent.anEdge.Sym, eUp.Lnext)
            else:
                eNew = mesh_connect(eLo.Sym.Onext.Sym, vEvent.anEdge).Sym
            if reg.fixUpperEdge:
                self._fix_upper_edge(reg, eNew)
            else:
                self._compute_winding(self._add_region_below(regUp, eNew))
            self._sweep_event(vEvent)
        else:
            self._add_right_edges(regUp, vEvent.anEdge, vEvent.anEdge, None, True)

    def _sweep_event(self, vEvent):
        """sweep.c SweepEvent."""
        self.event = vEvent
        e = vEvent.anEdge
        while e.activeRegion is None:
            e = e.Onext
            if e is vEvent.anEdge:
                self._connect_left_vertex(vEvent)
                return
        regUp = self._top_left_region(e.activeRegion)
        reg = _below(regUp)
        eTopLeft = reg.eUp
        eBottomLeft = self._finish_left_regions(reg, None)
        if eBottomLeft.Onext is eTopLeft:
            self._connect_right_vertex(regUp, eBottomLeft)
        else:
            self._add_right_edges(regUp, eBottomLeft.Onext, eTopLeft, eTopLeft, True)

    # ------------------------------------------------------------- the whole sweep
    def _add_sentinel(self, t):
        """sweep.c AddSentinel."""
        e = mesh_make_edge(self.mesh)
        e.Org.s = _SENTINEL
        e.Org.t = t
        e.Sym.Org.s = -_SENTINEL
        e.Sym.Org.t = t
        self.event = e.Sym.Org
        reg = _Region(e)
        reg.sentinel = True
        reg.nodeUp = self._dict_insert_before(self.head, reg)

    def _remove_degenerate_edges(self):
        """sweep.c RemoveDegenerateEdges: zero-length edges, contours of < 3 vertices."""
        eHead = self.mesh.eHead
        e = eHead.next
        while e is not eHead:
            eNext = e.next
            eLnext = e.Lnext
            if e.Org.s == e.Sym.Org.s and e.Org.t == e.Sym.Org.t and e.Lnext.Lnext is not e:
                self._splice_merge_vertices(eLnext, e)
                mesh_delete(e)
                e = eLnext
                eLnext = e.Lnext
            if eLnext.Lnext is e:
                if eLnext is not e:
                    if eLnext is eNext or eLnext is eNext.Sym:
                        eNext = eNext.next
                    mesh_delete(eLnext)
                if e is eNext or e is eNext.Sym:
                    eNext = eNext.next
                mesh_delete(e)
            e = eNext

    def compute_interior(self):
        """sweep.c __gl_computeInterior."""
        self.tess._fatal = False
        self._remove_degenerate_edges()
        pq = self.pq = _EventQueue()
        vHead = self.mesh.vHead
        v = vHead.next
        while v is not vHead:
            v.pqHandle = pq.insert(v)
            v = v.next
        pq.init()
        self._add_sentinel(-_SENTINEL)
        self._add_sentinel(_SENTINEL)
        while True:
            v = pq.extract_min()
            if v is None:
                break
            while True:
                vNext = pq.minimum()
                if vNext is None or not (vNext.s == v.s and vNext.t == v.t):
                    break
                vNext = pq.extract_min()
                self._splice_merge_vertices(v.anEdge, vNext.anEdge)
            self._sweep_event(v)
        # DoneEdgeDict: drop the remaining regions (sentinels and at most one fixable edge)
        while self.head.next.key is not None:
            self._delete_region(self.head.next.key)
        # RemoveDegenerateFaces: faces of two edges left by splices of processed edges
        fHead = self.mesh.fHead
        f = fHead.next
        while f is not fHead:
            fNext = f.next
            e = f.anEdge
            if e.Lnext.Lnext is e:
                _add_winding(e.Onext, e)
                mesh_delete(e)
            f = fNext


# ------------------------------------------------- monotone regions (tessmono.c)

def _tessellate_mono_region(face):
    """tessmono.c __gl_meshTessellateMonoRegion."""
    up = face.anEdge
    while _vert_leq(up.Sym.Org, up.Org):
        up = up.Onext.Sym
    while _vert_leq(up.Org, up.Sym.Org):
        up = up.Lnext
    lo = up.Onext.Sym
    while up.Lnext is not lo:
        if _vert_leq(up.Sym.Org, lo.Org):
            while lo.Lnext is not up and (
                    _vert_leq(lo.Lnext.Sym.Org, lo.Lnext.Org)
                    or _edge_sign(lo.Org, lo.Sym.Org, lo.Lnext.Sym.Org) <= 0):
                lo = mesh_connect(lo.Lnext, lo).Sym
            lo = lo.Onext.Sym
        else:
            while lo.Lnext is not up and (
                    _vert_leq(up.Onext.Sym.Org, up.Onext.Sym.Sym.Org)
                    or _edge_sign(up.Sym.Org, up.Org, up.Onext.Sym.Org) >= 0):
                up = mesh_connect(up, up.Onext.Sym).Sym
            up = up.Lnext
    while lo.Lnext.Lnext is not up:
        lo = mesh_connect(lo.Lnext, lo).Sym


def _tessellate_interior(mesh):
    """tessmono.c __gl_meshTessellateInterior."""
    fHead = mesh.fHead
    f = fHead.next
    while f is not fHead:
        nxt = f.next
        if f.inside:
            _tessellate_mono_region(f)
        f = nxt


def _keep_boundary(mesh):
    """tessmono.c __gl_meshSetWindingNumber(mesh, 1, TRUE): delete the edges that do not
    separate inside from outside."""
    eHead = mesh.eHead
    e = eHead.next
    while e is not eHead:
        eNext = e.next
        if e.Sym.Lface.inside != e.Lface.inside:
            e.winding = 1 if e.Lface.inside else -1
        else:
            mesh_delete(e)
        e = eNext


# ------------------------------------------------------------- projection (normal.c)

def _long_axis(v):
    """normal.c LongAxis."""
    i = 0
    if abs(v[1]) > abs(v[0]):
        i = 1
    if abs(v[2]) > abs(v[i]):
        i = 2
    return i


def _compute_normal(mesh):
    """normal.c ComputeNormal: the normal of the largest triangle on the longest extent."""
    vHead = mesh.vHead
    maxVal = [-2 * GLU_TESS_MAX_COORD] * 3
    minVal = [2 * GLU_TESS_MAX_COORD] * 3
    maxVert = [None] * 3
    minVert = [None] * 3
    v = vHead.next
    while v is not vHead:
        for i in range(3):
            c = v.coords[i]
            if c < minVal[i]:
                minVal[i] = c
                minVert[i] = v
            if c > maxVal[i]:
                maxVal[i] = c
                maxVert[i] = v
        v = v.next
    i = 0
    if maxVal[1] - minVal[1] > maxVal[0] - minVal[0]:
        i = 1
    if maxVal[2] - minVal[2] > maxVal[i] - minVal[i]:
        i = 2
    if minVal[i] >= maxVal[i]:
        return [0.0, 0.0, 1.0]
    norm = [0.0, 0.0, 0.0]
    maxLen2 = 0
    c1 = minVert[i].coords
    c2 = maxVert[i].coords
    d1 = [c1[0] - c2[0], c1[1] - c2[1], c1[2] - c2[2]]
    v = vHead.next
    while v is not vHead:
        c = v.coords
        d2 = [c[0] - c2[0], c[1] - c2[1], c[2] - c2[2]]
        n0 = d1[1] * d2[2] - d1[2] * d2[1]
        n1 = d1[2] * d2[0] - d1[0] * d2[2]
        n2 = d1[0] * d2[1] - d1[1] * d2[0]
        tLen2 = n0 * n0 + n1 * n1 + n2 * n2
        if tLen2 > maxLen2:
            maxLen2 = tLen2
            norm = [n0, n1, n2]
        v = v.next
    if maxLen2 <= 0:
        norm = [0.0, 0.0, 0.0]
        norm[_long_axis(d1)] = 1.0
    return norm


def _project_polygon(tess, mesh):
    """normal.c __gl_projectPolygon (projection along the normal's longest axis) with
    CheckOrientation when the normal was computed."""
    norm = list(tess._normal)
    computed = False
    if norm[0] == 0 and norm[1] == 0 and norm[2] == 0:
        norm = _compute_normal(mesh)
        computed = True
    i = _long_axis(norm)
    sUnit = [0.0, 0.0, 0.0]
    tUnit = [0.0, 0.0, 0.0]
    sUnit[(i + 1) % 3] = 1.0
    sUnit[(i + 2) % 3] = 0.0
    tUnit[(i + 1) % 3] = -0.0 if norm[i] > 0 else 0.0
    tUnit[(i + 2) % 3] = 1.0 if norm[i] > 0 else -1.0
    vHead = mesh.vHead
    v = vHead.next
    while v is not vHead:
        c = v.coords
        v.s = c[0] * sUnit[0] + c[1] * sUnit[1] + c[2] * sUnit[2]
        v.t = c[0] * tUnit[0] + c[1] * tUnit[1] + c[2] * tUnit[2]
        v = v.next
    if computed:
        area = 0
        fHead = mesh.fHead
        f = fHead.next
        while f is not fHead:
            if f.anEdge.winding > 0:
                for e in _face_ring(f.anEdge):
                    area += (e.Org.s - e.Sym.Org.s) * (e.Org.t + e.Sym.Org.t)
            f = f.next
        if area < 0:
            v = vHead.next
            while v is not vHead:
                v.t = -v.t
                v = v.next


# ------------------------------------------------------------- output (render.c)

def _marked(f):
    return not f.inside or f.marked


def _add_to_trail(f, trail):
    """render.c AddToTrail: mark a face for now, to be unmarked by _free_trail."""
    f.marked = True
    trail.append(f)


def _free_trail(trail):
    for f in trail:
        f.marked = False


def _maximum_fan(eOrig):
    """render.c MaximumFan: (size, start edge, is a strip)."""
    trail = []
    size = 0
    e = eOrig
    while not _marked(e.Lface):
        _add_to_trail(e.Lface, trail)
        size += 1
        e = e.Onext
    e = eOrig
    while not _marked(e.Sym.Lface):
        _add_to_trail(e.Sym.Lface, trail)
        size += 1
        e = e.Sym.Lnext
    _free_trail(trail)
    return size, e, False


def _maximum_strip(eOrig):
    """render.c MaximumStrip."""
    trail = []
    headSize = tailSize = 0
    e = eOrig
    while not _marked(e.Lface):
        _add_to_trail(e.Lface, trail)
        tailSize += 1
        e = e.Lnext.Sym
        if _marked(e.Lface):
            break
        _add_to_trail(e.Lface, trail)
        tailSize += 1
        e = e.Onext
    eTail = e
    e = eOrig
    while not _marked(e.Sym.Lface):
        _add_to_trail(e.Sym.Lface, trail)
        headSize += 1
        e = e.Sym.Lnext
        if _marked(e.Sym.Lface):
            break
        _add_to_trail(e.Sym.Lface, trail)
        headSize += 1
        e = e.Sym.Onext.Sym
    eHead = e
    size = tailSize + headSize
    if tailSize & 1 == 0:
        start = eTail.Sym
    elif headSize & 1 == 0:
        start = eHead
    else:
        size -= 1
        start = eHead.Onext
    _free_trail(trail)
    return size, start, True


def _render_group(tess, e, strip):
    """render.c RenderFan / RenderStrip: the fan around e->Org, or the strip, from e."""
    tess._begin(GL_TRIANGLE_STRIP if strip else GL_TRIANGLE_FAN)
    tess._vertex(e.Org.data)
    tess._vertex(e.Sym.Org.data)
    while not _marked(e.Lface):
        e.Lface.marked = True
        if strip:
            e = e.Lnext.Sym
            tess._vertex(e.Org.data)
            if _marked(e.Lface):
                break
            e.Lface.marked = True
        e = e.Onext
        tess._vertex(e.Sym.Org.data)
    tess._end()


def _render_mesh(tess, mesh):
    """render.c __gl_renderMesh: for each unmarked inside face the largest of its three
    fans and three strips (first found wins ties), else it joins the list of lone
    triangles, drawn last as one GL_TRIANGLES (the only output when edge flags are on)."""
    fHead = mesh.fHead
    f = fHead.next
    while f is not fHead:
        f.marked = False
        f = f.next
    lonely = []
    f = fHead.next
    while f is not fHead:
        if f.inside and not f.marked:
            e = f.anEdge
            best = (1, e, None)
            if not tess._flag_boundary:
                for group in (_maximum_fan(e), _maximum_fan(e.Lnext),
                              _maximum_fan(e.Onext.Sym), _maximum_strip(e),
                              _maximum_strip(e.Lnext), _maximum_strip(e.Onext.Sym)):
                    if group[0] > best[0]:
                        best = group
            size, start, strip = best
            if strip is None:
                start.Lface.marked = True
                lonely.append(start.Lface)
            else:
                _render_group(tess, start, strip)
        f = f.next
    if lonely:
        # RenderLonelyTriangles walks libGLU's trail stack: the last added comes first
        tess._begin(GL_TRIANGLES)
        edgeState = -1
        for f in reversed(lonely):
            for e in _face_ring(f.anEdge):
                if tess._flag_boundary:
                    newState = 0 if e.Sym.Lface.inside else 1
                    if edgeState != newState:
                        edgeState = newState
                        tess._edge_flag(edgeState)
                tess._vertex(e.Org.data)
        tess._end()


def _render_boundary(tess, mesh):
    """render.c __gl_renderBoundary: one GL_LINE_LOOP per inside face."""
    fHead = mesh.fHead
    f = fHead.next
    while f is not fHead:
        if f.inside:
            tess._begin(GL_LINE_LOOP)
            for e in _face_ring(f.anEdge):
                tess._vertex(e.Org.data)
            tess._end()
        f = f.next


def _fan_orientation(cache, norm, check):
    """render.c ComputeNormal over the cached contour: with check False, accumulates the
    fan's normal into norm; with check True returns 1 / -1 for a consistently CCW / CW fan,
    0 for all degenerate, 2 for inconsistent."""
    if not check:
        norm[0] = norm[1] = norm[2] = 0.0
    c0 = cache[0][0]
    c = cache[1][0]
    xc = c[0] - c0[0]
    yc = c[1] - c0[1]
    zc = c[2] - c0[2]
    sign = 0
    for k in range(2, len(cache)):
        xp, yp, zp = xc, yc, zc
        c = cache[k][0]
        xc = c[0] - c0[0]
        yc = c[1] - c0[1]
        zc = c[2] - c0[2]
        n0 = yp * zc - zp * yc
        n1 = zp * xc - xp * zc
        n2 = xp * yc - yp * xc
        dot = n0 * norm[0] + n1 * norm[1] + n2 * norm[2]
        if not check:
            if dot >= 0:
                norm[0] += n0
                norm[1] += n1
                norm[2] += n2
            else:
                norm[0] -= n0
                norm[1] -= n1
                norm[2] -= n2
        elif dot != 0:
            if dot > 0:
                if sign < 0:
                    return 2
                sign = 1
            else:
                if sign > 0:
                    return 2
                sign = -1
    return sign


def _render_cache(tess):
    """render.c __gl_renderCache: a single cached contour drawn as one fan when all its
    fan triangles turn the same way; False when that fails."""
    cache = tess._cache
    if len(cache) < 3:
        return True
    norm = list(tess._normal)
    if norm[0] == 0 and norm[1] == 0 and norm[2] == 0:
        _fan_orientation(cache, norm, False)
    sign = _fan_orientation(cache, norm, True)
    if sign == 2:
        return False
    if sign == 0:
        return True
    rule = tess._winding
    if rule == GLU_TESS_WINDING_POSITIVE and sign < 0:
        return True
    if rule == GLU_TESS_WINDING_NEGATIVE and sign > 0:
        return True
    if rule == GLU_TESS_WINDING_ABS_GEQ_TWO:
        return True
    tess._begin(GL_LINE_LOOP if tess._boundary_only
                else GL_TRIANGLE_FAN if len(cache) > 3 else GL_TRIANGLES)
    tess._vertex(cache[0][1])
    if sign > 0:
        for k in range(1, len(cache)):
            tess._vertex(cache[k][1])
    else:
        for k in range(len(cache) - 1, 0, -1):
            tess._vertex(cache[k][1])
    tess._end()
    return True


# ------------------------------------------------------------- the tessellator (tess.c)

# ctypes prints and drops whatever a callback raises, sys.exit() included (only Ctrl-C is
# let through here)
_SWALLOWED = (Exception, SystemExit)


def _report(fn):
    """Print a callback's exception and go on, as a ctypes callback does under PyOpenGL."""
    print(f"Exception ignored on calling ctypes callback function: {fn!r}", file=sys.stderr)
    traceback.print_exc()


def _null_to_none(x):
    return None if x is _NULL else x


class _NoneCallback:
    """What PyOpenGL registers for a None Python callback of a wrapped kind: a C callback
    that calls None (so it fails at each call)."""

    def __call__(self, *args):
        raise TypeError("'NoneType' object is not callable")


# which -> (slot, PyOpenGL wraps it in Python); the unwrapped kinds are handed to ctypes
# directly, which refuses None and other non-callables.
_CALLBACKS = {
    GLU_TESS_BEGIN: ('begin', False), GLU_TESS_BEGIN_DATA: ('begin_data', True),
    GLU_TESS_EDGE_FLAG: ('edge', False), GLU_TESS_EDGE_FLAG_DATA: ('edge_data', True),
    GLU_TESS_VERTEX: ('vertex', True), GLU_TESS_VERTEX_DATA: ('vertex_data', True),
    GLU_TESS_END: ('end', False), GLU_TESS_END_DATA: ('end_data', True),
    GLU_TESS_COMBINE: ('combine', True), GLU_TESS_COMBINE_DATA: ('combine_data', True),
    GLU_TESS_ERROR: ('error', False), GLU_TESS_ERROR_DATA: ('error_data', True),
}


class GLUtesselator:
    """A tessellator object (tess.h GLUtesselator): the begin/end state machine, the
    vertex cache for the one-contour fast path, the properties and the callbacks."""

    def __init__(self):
        self._state = _DORMANT
        self._normal = (0.0, 0.0, 0.0)
        self._tolerance = 0.0
        self._winding = GLU_TESS_WINDING_ODD
        self._boundary_only = False
        self._flag_boundary = False
        self._cb = dict.fromkeys(slot for slot, _ in _CALLBACKS.values())
        self._polygon_data = _NULL
        self._mesh = None
        self._last_edge = None
        self._cache = []
        self._empty_cache = False
        self._fatal = False

    # -- the CALL_*_OR_*_DATA macros of tess.h, with PyOpenGL's argument conventions
    def _call(self, plain, with_data, *args):
        fn = self._cb[with_data]
        if fn is not None:
            args = args + (_null_to_none(self._polygon_data),)
        else:
            fn = self._cb[plain]
            if fn is None:
                return _NULL
        try:
            return fn(*args)
        except _SWALLOWED:
            _report(fn)
            return _NULL

    def _begin(self, kind):
        self._call('begin', 'begin_data', kind)

    def _end(self):
        self._call('end', 'end_data')

    def _edge_flag(self, flag):
        self._call('edge', 'edge_data', flag)

    def _error(self, code):
        self._call('error', 'error_data', code)

    def _vertex(self, data):
        fn = self._cb['vertex_data']
        args = (_null_to_none(data),)
        if fn is not None:
            # PyOpenGL's vertexWrapper drops a NULL polygon-data pointer
            if self._polygon_data is not _NULL:
                args += (self._polygon_data,)
        else:
            fn = self._cb['vertex']
            if fn is None:
                return
        try:
            fn(*args)
        except _SWALLOWED:
            _report(fn)

    def _combine(self, coords, data, weights):
        """The combine callback; _NULL when there is none or it failed (outData stays
        NULL in libGLU)."""
        fn = self._cb['combine_data']
        extra = ()
        if fn is not None:
            extra = (_null_to_none(self._polygon_data),)
        else:
            fn = self._cb['combine']
            if fn is None:
                return _NULL
        try:
            return fn(np.array(coords, dtype=np.float64), [_null_to_none(d) for d in data],
                      np.array(weights, dtype=np.float32), *extra)
        except _SWALLOWED:
            _report(fn)
            return _NULL

    def _has_output(self):
        return any(self._cb[k] is not None for k in ('begin', 'begin_data', 'end', 'end_data',
                                                     'vertex', 'vertex_data', 'edge',
                                                     'edge_data'))

    # -- tess.c
    def _goto_state(self, new):
        """tess.c GotoState: reach the wanted state one level at a time, reporting each
        missing call and making it."""
        while self._state != new:
            if self._state < new:
                if self._state == _DORMANT:
                    self._error(GLU_TESS_MISSING_BEGIN_POLYGON)
                    self.begin_polygon(_NULL)
                elif self._state == _IN_POLYGON:
                    self._error(GLU_TESS_MISSING_BEGIN_CONTOUR)
                    self.begin_contour()
            else:
                if self._state == _IN_CONTOUR:
                    self._error(GLU_TESS_MISSING_END_CONTOUR)
                    self.end_contour()
                elif self._state == _IN_POLYGON:
                    self._error(GLU_TESS_MISSING_END_POLYGON)
                    # tess.c MakeDormant
                    self._state = _DORMANT
                    self._last_edge = None
                    self._mesh = None

    def _require(self, state):
        if self._state != state:
            self._goto_state(state)

    def _add_vertex(self, coords, data):
        """tess.c AddVertex: the next vertex of the current contour in the mesh."""
        e = self._last_edge
        if e is None:
            e = mesh_make_edge(self._mesh)
            mesh_splice(e, e.Sym)
        else:
            mesh_split_edge(e)
            e = e.Lnext
        e.Org.data = data
        e.Org.coords = list(coords)
        e.winding = 1
        e.Sym.winding = -1
        self._last_edge = e

    def _flush_cache(self):
        """tess.c EmptyCache."""
        self._mesh = _Mesh()
        for coords, data in self._cache:
            self._add_vertex(coords, data)
        self._cache = []
        self._empty_cache = False

    def begin_polygon(self, data):
        self._require(_DORMANT)
        self._state = _IN_POLYGON
        self._cache = []
        self._empty_cache = False
        self._mesh = None
        self._polygon_data = data

    def begin_contour(self):
        self._require(_IN_POLYGON)
        self._state = _IN_CONTOUR
        self._last_edge = None
        if self._cache:
            self._empty_cache = True

    def vertex(self, coords, data):
        """tess.c gluTessVertex."""
        self._require(_IN_CONTOUR)
        if self._empty_cache:
            self._flush_cache()
            self._last_edge = None
        clamped = []
        too_large = False
        for x in coords:
            if x < -GLU_TESS_MAX_COORD:
                x = -GLU_TESS_MAX_COORD
                too_large = True
            if x > GLU_TESS_MAX_COORD:
                x = GLU_TESS_MAX_COORD
                too_large = True
            clamped.append(x)
        if too_large:
            self._error(GLU_TESS_COORD_TOO_LARGE)
        if self._mesh is None:
            if len(self._cache) < _MAX_CACHE:
                self._cache.append((clamped, data))
                return
            self._flush_cache()
        self._add_vertex(clamped, data)

    def end_contour(self):
        self._require(_IN_CONTOUR)
        self._state = _IN_POLYGON

    def end_polygon(self):
        """tess.c gluTessEndPolygon."""
        self._require(_IN_POLYGON)
        self._state = _DORMANT
        if self._mesh is None:
            if not self._flag_boundary and _render_cache(self):
                self._polygon_data = _NULL
                return
            self._flush_cache()
        mesh = self._mesh
        _project_polygon(self, mesh)
        _Sweep(self, mesh).compute_interior()
        if not self._fatal:
            if self._boundary_only:
                _keep_boundary(mesh)
            else:
                _tessellate_interior(mesh)
            if self._has_output():
                if self._boundary_only:
                    _render_boundary(self, mesh)
                else:
                    _render_mesh(self, mesh)
        self._polygon_data = _NULL
        self._mesh = None


GLUtesselatorObj = GLUtriangulatorObj = GLUtesselator


def gluNewTess():
    return GLUtesselator()


def gluDeleteTess(tess):
    tess._require(_DORMANT)


def gluTessCallback(tess, which, function):
    """Register a callback (PyOpenGL's rules: an unknown ``which`` is a ValueError; None or
    a non-callable is refused for the kinds PyOpenGL hands to ctypes directly)."""
    kind = _CALLBACKS.get(which)
    if kind is None:
        raise ValueError("Don't have a registered callback type for %r" % (which,))
    slot, wrapped = kind
    if function is not None and not callable(function):
        if wrapped:
            raise TypeError("Require a callable callback, got:  %s" % (function,))
        raise TypeError('argument must be callable or integer function address')
    if function is None:
        if not wrapped:
            raise TypeError('argument must be callable or integer function address')
        function = _NoneCallback()
    tess._cb[slot] = function
    if slot in ('edge', 'edge_data'):
        tess._flag_boundary = True
    return function


def gluTessProperty(tess, which, value):
    """tess.c gluTessProperty, including its fall-through: an integral winding value that
    is not a rule sets GLU_TESS_BOUNDARY_ONLY instead."""
    value = float(value)
    if which == GLU_TESS_TOLERANCE:
        if not (value < 0.0 or value > 1.0):
            tess._tolerance = value
            return
    elif which == GLU_TESS_WINDING_RULE:
        # (GLenum) value, then compared with value: integral values in GLenum's range only
        if value == value and abs(value) != float('inf') and value == int(value) \
                and 0 <= value < 2 ** 32:
            rule = int(value)
            if rule in _WINDING_RULES:
                tess._winding = rule
                return
            tess._boundary_only = value != 0
            return
    elif which == GLU_TESS_BOUNDARY_ONLY:
        tess._boundary_only = value != 0
        return
    else:
        tess._error(GLU_INVALID_ENUM)
        return
    tess._error(GLU_INVALID_VALUE)


def gluGetTessProperty(tess, which, data=None):
    """tess.c gluGetTessProperty; returns the value as a float, as PyOpenGL does (or, given
    ``data`` (a ctypes double or a 1-element array), stores it there and returns None)."""
    if which == GLU_TESS_TOLERANCE:
        value = float(tess._tolerance)
    elif which == GLU_TESS_WINDING_RULE:
        value = float(tess._winding)
    elif which == GLU_TESS_BOUNDARY_ONLY:
        value = 1.0 if tess._boundary_only else 0.0
    else:
        value = 0.0
        tess._error(GLU_INVALID_ENUM)
    if data is None:
        return value
    if hasattr(data, 'value'):
        data.value = value
    else:
        data[0] = value
    return None


def gluTessNormal(tess, x, y, z):
    tess._normal = (float(x), float(y), float(z))


def gluTessBeginPolygon(tess, data):
    tess.begin_polygon(data)


def gluTessBeginContour(tess):
    tess.begin_contour()


def gluTessVertex(tess, location, data=None):
    """The vertex callback gets ``data`` (PyOpenGL 3.1 / 4.0: None when not given)."""
    if isinstance(location, (tuple, list)) and len(location) == 3:
        coords = [float(location[0]), float(location[1]), float(location[2])]
    else:
        arr = np.asarray(location, dtype=np.float64).ravel()
        if arr.size != 3:
            raise ValueError("Require 3 doubles for array location, got: %s" % (location,))
        coords = [float(x) for x in arr]
    tess.vertex(coords, data)


def gluTessEndContour(tess):
    tess.end_contour()


def gluTessEndPolygon(tess):
    tess.end_polygon()


def gluBeginPolygon(tess):
    """tess.c gluBeginPolygon (obsolete): polygon data NULL."""
    tess.begin_polygon(_NULL)
    tess.begin_contour()


def gluNextContour(tess, type):
    tess.end_contour()
    tess.begin_contour()


def gluEndPolygon(tess):
    tess.end_contour()
    tess.end_polygon()
