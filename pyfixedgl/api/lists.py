"""Display lists (GL 1.5 spec 5.4).

While a list is being compiled, every GL command that display lists store is recorded
as ``(function, args)``; vertex data (glBegin/glEnd batches, glDrawArrays/Elements) is
recorded as ready numpy ``Primitive`` batches, merged as Mesa's vbo_save merges
consecutive primitives, so replaying a list costs no Python per vertex.  Changes of the
current colour/normal outside Begin/End are recorded lazily, as one "current" op before
the next recorded command.  In GL_COMPILE mode nothing executes: the current
attributes and material are restored at glEndList.
"""
import functools

import numpy as np

from .. import constants as C
from .. import context as _context
from .._coerce import as_array
from ._common import ctx, gl_error, outside_begin_end

MAX_LIST_NESTING = 64      # Mesa's MAX_LIST_NESTING


def _store(c):
    if not hasattr(c, "display_lists"):
        c.display_lists = {}
        c.list_base = 0
        c.list_ops = None
        c.list_execute = False
        c.list_nesting = 0
    return c


def compiled(fn):
    """Wrap a GL command so that it is recorded while a display list is compiled."""
    @functools.wraps(fn)
    def command(*args):
        c = _context._current
        if c is not None and c.list_ops is not None and c.batch is None:
            _sync_current(c)
            c.list_ops.append(("call", fn, args))
            if not c.list_execute:
                return None
        return fn(*args)
    command.__wrapped_gl__ = fn
    return command


def _current_tuple(c):
    return (c.current_color, c.current_normal, c.current_texcoord)


def _sync_current(c):
    cur = _current_tuple(c)
    if cur != c.list_last_current:
        c.list_ops.append(("current", cur))
        c.list_last_current = cur


def record_primitive(c, prim):
    """Append a batch to the list being compiled.  Consecutive batches with nothing
    recorded between them share one vertex list, as in Mesa's vbo_save (merged where
    vbo_merge_draws allows), so a replay shades them in one pass."""
    ops = c.list_ops
    c.list_last_current = _current_tuple(c)
    if ops and ops[-1][0] == "prim":
        last = ops[-1][1]
        if last.indices is None and prim.indices is None and last.unit_tex is None and prim.unit_tex is None:
            from .begin_end import Primitive, add_prim, unique_materials
            n, off = len(last.pos), len(last.mats)
            prims = list(last.prims)
            for mode, first, count in prim.prims:
                add_prim(prims, mode, first + n, count)
            mats, mat_index = unique_materials(np.concatenate([last.mats, prim.mats]),
                                               np.concatenate([last.mat_index, prim.mat_index + off]))
            merged = Primitive(last.mode, np.concatenate([last.pos, prim.pos]),
                               np.concatenate([last.nrm, prim.nrm]), np.concatenate([last.col, prim.col]),
                               last.color_varies or prim.color_varies, None, mat_index, mats, prims=prims,
                               tex=_merged(last.tex, prim.tex, last, prim, c.current_texcoord),
                               tex_varies=last.tex_varies or prim.tex_varies, edge=_edge_flags(c, last, prim),
                               sec=_merged(last.sec, prim.sec, last, prim, c.current_secondary_color, 0),
                               fogc=_merged(last.fogc, prim.fogc, last, prim, c.current_fog_coord, 1))
            merged.begin_extra = last.begin_extra
            merged.end_current = prim.end_current
            merged.end_extra = prim.end_extra or last.end_extra
            merged.normal_varies = last.normal_varies or prim.normal_varies
            if not merged.normal_varies and last.nrm[:1].tolist() != prim.nrm[:1].tolist():
                merged.normal_varies = True   # constant within each batch, but not the same
            if not merged.color_varies and last.col[:1].tolist() != prim.col[:1].tolist():
                merged.color_varies = True
            if not merged.tex_varies and merged.tex is not None and \
                    last.tex[:1].tolist() != prim.tex[:1].tolist():
                merged.tex_varies = True
            ops[-1] = ("prim", merged)
            return
    ops.append(("prim", prim))


def _merged(a, b, last, prim, current, extra=None):
    """An attribute (texture coordinates, secondary colours, fog coordinates) of two merged
    vertex lists, ``a`` of ``last`` and ``b`` of ``prim`` (None: neither has any; a list
    without them takes the current value, as vbo_save copies the current attributes:
    for a glBegin/glEnd batch the one at its glBegin, Primitive.begin_extra[extra])."""
    if a is None and b is None:
        return None
    parts = []
    for p, t in ((last, a), (prim, b)):
        if t is None:
            t = np.empty((len(p.pos),) + (a if b is None else b).shape[1:], np.float32)
            given = extra is not None and p.begin_extra is not None
            t[:] = np.asarray(p.begin_extra[extra] if given else current, np.float32)
        parts.append(t)
    return np.concatenate(parts)


def _edge_flags(c, last, prim):
    """The edge flags of two merged vertex lists: None when neither has per-vertex flags,
    else the current flag for the one without (as compiled)."""
    if last.edge is None and prim.edge is None:
        return None
    return np.concatenate([np.full(len(p.pos), c.current_edge_flag, np.bool_) if p.edge is None else p.edge
                           for p in (last, prim)])


def glGenLists(range_):
    c = _store(ctx())
    if range_ < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glGenLists, (range_,)) or 0
    if range_ == 0 or not outside_begin_end(c, glGenLists, (range_,), changes_state=False):
        return 0
    first = 1
    while any((first + k) in c.display_lists for k in range(range_)):
        first += 1
    for k in range(range_):
        c.display_lists[first + k] = []
    return first


def glNewList(list_, mode):
    c = _store(ctx())
    args = (list_, mode)
    if not outside_begin_end(c, glNewList, args):
        return
    if list_ == 0:
        return gl_error(c, C.GL_INVALID_VALUE, glNewList, args)
    if mode not in (C.GL_COMPILE, C.GL_COMPILE_AND_EXECUTE):
        return gl_error(c, C.GL_INVALID_ENUM, glNewList, args)
    if c.list_ops is not None:
        return gl_error(c, C.GL_INVALID_OPERATION, glNewList, args)
    c.list_ops = []
    c.list_id = int(list_)
    c.list_execute = mode == C.GL_COMPILE_AND_EXECUTE
    c.list_last_current = _current_tuple(c)
    c.list_saved = (_current_tuple(c), c.material.copy())
    c.list_saved_edge_flag = c.current_edge_flag
    c.list_saved_extra = (c.current_secondary_color, c.current_fog_coord)


def glEndList():
    c = _store(ctx())
    if c.in_begin_end or c.list_ops is None:
        return gl_error(c, C.GL_INVALID_OPERATION, glEndList)
    _sync_current(c)
    c.display_lists[c.list_id] = c.list_ops
    c.list_ops = None
    if not c.list_execute:
        (c.current_color, c.current_normal, c.current_texcoord), c.material = c.list_saved
        c.current_edge_flag = c.list_saved_edge_flag
        c.current_secondary_color, c.current_fog_coord = c.list_saved_extra
    c.list_execute = False


def glCallList(list_):
    c = _store(ctx())
    if not outside_begin_end(c, glCallList, (list_,), changes_state=False):
        return
    _execute(c, int(list_))


def _execute(c, list_):
    ops = c.display_lists.get(list_)
    if not ops or c.list_nesting >= MAX_LIST_NESTING:
        return
    from .begin_end import _set_color
    c.list_nesting += 1
    try:
        for op in ops:
            kind = op[0]
            if kind == "prim":
                c.flush_vertices()
                prim = op[1]
                prim.draw(c, material=c.material)
                if len(prim.mats) > 1:
                    last = prim.rebased(c.material)[prim.mat_index[-1]]
                    c.material[...] = last
                if prim.end_current is not None:
                    # vbo_save playback copies the last vertex's attributes to current
                    color, normal, tex = prim.end_current
                    if prim.color_varies:
                        _set_color(*color)
                    c.current_normal, c.current_texcoord = normal, tex
                    if prim.edge is not None:
                        c.current_edge_flag = bool(prim.edge[-1])
                if prim.end_extra is not None:
                    sec, fogc = prim.end_extra
                    if prim.sec is not None:
                        c.current_secondary_color = sec
                    if prim.fogc is not None:
                        c.current_fog_coord = fogc
            elif kind == "current":
                color, normal, tex = op[1]
                _set_color(*color)
                c.current_normal = normal
                c.current_texcoord = tex
            else:
                op[1](*op[2])
    finally:
        c.list_nesting -= 1


_CALL_TYPES = {C.GL_BYTE: np.int8, C.GL_UNSIGNED_BYTE: np.uint8, C.GL_SHORT: np.int16,
               C.GL_UNSIGNED_SHORT: np.uint16, C.GL_INT: np.int32, C.GL_UNSIGNED_INT: np.uint32,
               C.GL_FLOAT: np.float32}


def glCallLists(n, type_, lists=None):
    """glCallLists(n, type, lists); PyOpenGL also accepts glCallLists(lists)."""
    c = _store(ctx())
    if lists is None:          # PyOpenGL's one-argument form
        lists, n, type_ = n, None, C.GL_UNSIGNED_INT
    if isinstance(lists, str):
        lists = lists.encode("latin-1")
    if isinstance(lists, (bytes, bytearray)):
        ids = np.frombuffer(bytes(lists), np.uint8) if type_ in (C.GL_UNSIGNED_BYTE, C.GL_BYTE, None) \
            else np.frombuffer(bytes(lists), _CALL_TYPES.get(type_, np.uint8))
    else:
        if type_ not in _CALL_TYPES:
            return gl_error(c, C.GL_INVALID_ENUM, glCallLists, (n, type_, lists))
        ids = as_array(lists, _CALL_TYPES[type_])
    if n is not None:
        if n < 0:
            return gl_error(c, C.GL_INVALID_VALUE, glCallLists, (n, type_, lists))
        ids = ids[:n]
    if not outside_begin_end(c, glCallLists, (n, type_, lists), changes_state=False):
        return
    for i in ids:
        _execute(c, int(i) + c.list_base)


def glListBase(base):
    c = _store(ctx())
    if outside_begin_end(c, glListBase, (base,)):
        c.list_base = int(base)


def glDeleteLists(list_, range_):
    c = _store(ctx())
    if range_ < 0:
        return gl_error(c, C.GL_INVALID_VALUE, glDeleteLists, (list_, range_))
    if outside_begin_end(c, glDeleteLists, (list_, range_)):
        for k in range(int(list_), int(list_) + int(range_)):
            c.display_lists.pop(k, None)


def glIsList(list_):
    c = _store(ctx())
    return int(list_) in c.display_lists and bool(c.display_lists[int(list_)] is not None)
