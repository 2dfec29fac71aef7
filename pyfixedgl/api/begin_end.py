"""Immediate mode (GL 1.5 spec 2.6-2.7): glBegin/glEnd, vertices and current attributes.

glVertex appends to plain Python lists (no object per vertex, no validation: that
waits for glEnd); glEnd turns the lists into numpy arrays and hands them to
``pipeline/draw.py``.  A glMaterial inside Begin/End adds a material snapshot that the
following vertices index (Mesa stores such materials as per-vertex attributes).
"""

import struct

import numpy as np

from .. import constants as C
from ..pipeline import assemble as _assemble, draw as _draw
from ._common import ctx, gl_error, check, outside_begin_end
from .._coerce import as_array
from ..errors import ErrorChecking

PRIMITIVE_MODES = (C.GL_POINTS, C.GL_LINES, C.GL_LINE_LOOP, C.GL_LINE_STRIP, C.GL_TRIANGLES,
                   C.GL_TRIANGLE_STRIP, C.GL_TRIANGLE_FAN, C.GL_QUADS, C.GL_QUAD_STRIP, C.GL_POLYGON)


_CUR = None      # the current Context (set by Context.make_current): one global lookup per call


class Batch:
    """Vertices of one glBegin/glEnd: positions as a flat list (4 floats a vertex), the
    normal of each vertex as a flat list (3 floats a vertex: one conversion to float32 at
    glEnd, no per-normal tuple to unpack), and the colour and material as *runs* (first
    vertex, value), since they change far less often than vertices; so are the texture
    coordinates (a run per glTexCoord inside Begin/End: glVertex stays as it is), the
    secondary colours and the fog coordinates."""
    __slots__ = ("mode", "pos", "nrm", "col_runs", "mat_runs", "mats", "color_varies", "prims",
                 "begin_normal", "tex_runs", "segments", "edge_runs", "edge_given", "sec_runs", "fog_runs",
                 "unit_tex_runs", "part")

    def __init__(self, mode, material, color, tex=(0.0, 0.0, 0.0, 1.0), edge=True):
        self.mode = mode
        self.prims = None     # [(mode, first, count)] once ended
        self.begin_normal = None
        self.pos = []
        self.nrm = []
        self.col_runs = [(0, color)]
        self.mat_runs = [(0, 0)]
        self.mats = [material.copy()]
        self.color_varies = False
        self.tex_runs = [(0, tex)]
        # the other texture units' coordinates given inside Begin/End (glMultiTexCoord):
        # unit -> runs starting with the unit's current coordinates (api/multitexture.py)
        self.unit_tex_runs = {}
        # GL 1.4 glSecondaryColor / glFogCoord runs, None until one is given inside
        # Begin/End (then starting with the value current at glBegin): a batch without
        # them has the current value, which no glSecondaryColor / glFogCoord outside
        # Begin/End changes while the batch is buffered (_set_current_attribute)
        self.sec_runs = None
        self.fog_runs = None
        # the edge flag as runs too; a batch with one run takes the current flag at the
        # draw (glEdgeFlag outside Begin/End first draws what is buffered: glEdgeFlag)
        self.edge_runs = [(0, edge)]
        self.edge_given = False       # glEdgeFlag was called inside Begin/End
        # while buffered (Context.pending): [(end vertex, modelview)] of the segments closed
        # by a modelview or material change (Context.close_segment)
        self.segments = []
        # while a glBegin/glEnd adds its vertices to this buffered batch directly: what the
        # batch was at that glBegin (_open_part), else None
        self.part = None

    def vertex_count(self):
        return len(self.pos) >> 2

    def draw_segments(self, modelview):
        """[(first, end, modelview)] of the buffered vertices, or None when they all have
        the current modelview ``modelview`` (no segment was closed)."""
        if not self.segments:
            return None
        out, first = [], 0
        for end, m in self.segments:
            out.append((first, end, m))
            first = end
        n = self.vertex_count()
        if first < n:
            out.append((first, n, modelview))
        return out


def glBegin(mode):
    c = _CUR or ctx()
    if c.in_begin_end:
        return gl_error(c, C.GL_INVALID_OPERATION, glBegin, (mode,))
    if mode not in PRIMITIVE_MODES:
        return gl_error(c, C.GL_INVALID_ENUM, glBegin, (mode,))
    compiling = c.list_ops is not None
    if compiling:
        from .lists import _sync_current
        _sync_current(c)      # current attributes set outside Begin/End since the last record
    c.in_begin_end = True
    p = c.pending
    if p is not None and not compiling and not p.unit_tex_runs:
        return _open_part(c, p, mode)
    b = c.batch = Batch(mode, c.material, c.current_color, c.current_texcoord, c.current_edge_flag)
    b.begin_normal = c.current_normal
    if compiling:
        b.nrm = _NormalObjects()


class _NormalObjects(list):
    """A batch's normal list while a display list is compiled: it also keeps the normal
    objects the vertices took, so that glEnd can tell whether glNormal was called inside
    Begin/End (the list then keeps its normals) even when the value was the same."""
    __slots__ = ("objects",)

    def __init__(self):
        super().__init__()
        self.objects = []

    def extend(self, normal):
        self.objects.append(normal)
        list.extend(self, normal)


def add_prim(prims, mode, first, count):
    """vbo_exec_End / vbo_save: append a primitive to a vertex buffer's list, merged into
    the previous one when vbo_merge_draws allows (assemble.continues: same independent
    mode, the previous one whole)."""
    if prims and _assemble.continues(prims[-1], mode, first):
        lm, lf, lc = prims[-1]
        prims[-1] = (lm, lf, lc + count)
        return
    prims.append((mode, first, count))


def _join_prim(a, mode, first, count):
    """A primitive of ``count`` vertices from ``first`` into the buffered batch ``a``: a draw
    of its own right after a segment closed (Context.close_segment), else add_prim's."""
    if a.segments and a.segments[-1][0] == first:
        a.prims.append((mode, first, count))
    else:
        add_prim(a.prims, mode, first, count)


def _merge(a, b):
    """Append batch ``b`` to the pending batch ``a``: vbo buffers the vertices of
    consecutive glBegin/glEnd pairs until a state change, then draws them in one go."""
    n, off = len(a.pos) >> 2, len(a.mats)
    _join_prim(a, b.mode, n, b.vertex_count())
    a.pos.extend(b.pos); a.nrm.extend(b.nrm)
    _append_runs(a.col_runs, b.col_runs, n)
    if len(b.mat_runs) == 1:
        a.mat_runs.append((n, off))
    else:
        a.mat_runs.extend((s + n, m + off) for s, m in b.mat_runs)
    a.mats.extend(b.mats)
    _append_runs(a.tex_runs, b.tex_runs, n)
    _append_runs(a.edge_runs, b.edge_runs, n)
    if b.sec_runs is not None:
        if a.sec_runs is None:        # (a's vertices have the value b began with)
            a.sec_runs = [(0, b.sec_runs[0][1])]
        _append_runs(a.sec_runs, b.sec_runs, n)
    if b.fog_runs is not None:
        if a.fog_runs is None:
            a.fog_runs = [(0, b.fog_runs[0][1])]
        _append_runs(a.fog_runs, b.fog_runs, n)
    a.edge_given = a.edge_given or b.edge_given      # (vbo's vertex format has the flag)
    a.color_varies = a.color_varies or b.color_varies


def _append_runs(runs, more, n):
    """Append the (first vertex, value) runs ``more`` of a batch that starts at vertex ``n``.
    A batch with one run whose value is the very object of the last run (the current
    colour or texture coordinates, unchanged between the batches) adds nothing: the run
    goes on (so 200 merged batches of one colour expand as one run)."""
    if len(more) == 1:
        v = more[0][1]
        if v is not runs[-1][1]:
            runs.append((n, v))
    else:
        runs.extend((s + n, v) for s, v in more)


def _continue_run(runs, value, n):
    """The value current at vertex ``n`` onwards: a run, unless it is the very object of
    the last run (the attribute unchanged since: the run goes on, as in _append_runs)."""
    if value is not runs[-1][1]:
        runs.append((n, value))


def _open_part(c, p, mode):
    """glBegin with vertices buffered (Context.pending) and no state change since but the
    modelview's and the material's: the new vertices go straight into the buffered batch,
    after its own, with the attributes current at this glBegin continuing its runs -- what
    _merge does with a batch of their own at glEnd, without building that batch and
    copying its lists (200 small objects a frame each paid for both).  ``p.part`` keeps
    what the batch was, for glEnd (_close_part)."""
    n0 = len(p.pos) >> 2
    p.part = (mode, n0, len(p.col_runs), len(p.tex_runs), len(p.edge_runs), len(p.mats), len(p.mat_runs),
              None if p.sec_runs is None else len(p.sec_runs), None if p.fog_runs is None else len(p.fog_runs),
              p.color_varies, p.edge_given)
    _continue_run(p.col_runs, c.current_color, n0)
    _continue_run(p.tex_runs, c.current_texcoord, n0)
    _continue_run(p.edge_runs, c.current_edge_flag, n0)
    if p.sec_runs is not None:
        _continue_run(p.sec_runs, c.current_secondary_color, n0)
    if p.fog_runs is not None:
        _continue_run(p.fog_runs, c.current_fog_coord, n0)
    p.mat_runs.append((n0, len(p.mats)))
    p.mats.append(c.material.copy())
    p.color_varies = False        # (the part's own, until glEnd)
    p.begin_normal = c.current_normal
    c.batch = p


def _close_part(c, p):
    """glEnd of a part opened by _open_part: its primitive joins the batch's as _merge
    would join it; a part with no vertex leaves nothing; a part _merge would not have
    taken (other units' coordinates, or another vertex format among segments) becomes a
    batch of its own, after the buffered one is drawn.  Returns the part's color_varies."""
    part, p.part = p.part, None
    mode, n0 = part[0], part[1]
    old_varies, old_edge_given = part[9], part[10]
    varies = p.color_varies
    n = len(p.pos) >> 2
    if n == n0:
        _split_off(p, part)      # (left as it was at glBegin)
        p.color_varies, p.edge_given = old_varies, old_edge_given
        return varies
    if p.unit_tex_runs or (old_varies != varies and p.segments):
        b = _split_off(p, part)
        b.mode, b.color_varies, b.edge_given = mode, varies, p.edge_given
        p.color_varies, p.edge_given = old_varies, old_edge_given
        c.flush_vertices(reset_format=False)
        b.prims = [(mode, 0, n - n0)]
        c.pending = b
    else:
        _join_prim(p, mode, n0, n - n0)
        p.color_varies = old_varies or varies
    if varies:
        c.vertex_format.add("color")
    return varies


def _split_runs(runs, k, n0):
    """(the runs of the vertices from n0 on, rebased to 0; those before): ``runs[k:]``
    were added from vertex n0 on."""
    return [(0, runs[k - 1][1])] + [(s - n0, v) for s, v in runs[k:]], runs[:k]


def _split_off(p, part):
    """Take the vertices of an open part off the buffered batch ``p``: returned as a
    Batch of their own (its mode, prims and flags for the caller to set), ``p`` left
    as it was at the part's glBegin."""
    _, n0, ncol, ntex, nedge, nmats, nmatr, nsec, nfog = part[:9]
    b = Batch.__new__(Batch)
    b.prims, b.begin_normal, b.segments, b.part = None, p.begin_normal, [], None
    b.pos, p.pos = p.pos[4 * n0:], p.pos[:4 * n0]
    b.nrm, p.nrm = p.nrm[3 * n0:], p.nrm[:3 * n0]
    b.col_runs, p.col_runs = _split_runs(p.col_runs, ncol, n0)
    b.tex_runs, p.tex_runs = _split_runs(p.tex_runs, ntex, n0)
    b.edge_runs, p.edge_runs = _split_runs(p.edge_runs, nedge, n0)
    b.mats, p.mats = p.mats[nmats:], p.mats[:nmats]
    b.mat_runs, p.mat_runs = [(s - n0, m - nmats) for s, m in p.mat_runs[nmatr:]], p.mat_runs[:nmatr]
    b.sec_runs = b.fog_runs = None
    if p.sec_runs is not None:
        b.sec_runs, p.sec_runs = _split_runs(p.sec_runs, nsec or 1, n0)
        if nsec is None:
            p.sec_runs = None
    if p.fog_runs is not None:
        b.fog_runs, p.fog_runs = _split_runs(p.fog_runs, nfog or 1, n0)
        if nfog is None:
            p.fog_runs = None
    b.unit_tex_runs = {u: _split_runs(runs, 1, n0)[0] for u, runs in p.unit_tex_runs.items()}
    p.unit_tex_runs = {}
    return b


def unique_materials(mats, mat_index):
    """Drop repeated material snapshots (merged batches each bring one): a batch whose
    vertices all have the material of glBegin is not a per-vertex-material batch, which
    matters to the lighting key (ffvertex_prog's material_shininess_is_zero).  Snapshots
    keep their order of first appearance, so snapshot 0 stays the material at glBegin
    (display lists rebase on it).  Snapshots are told apart by their bytes (with -0.0
    made +0.0, so equal values are one snapshot): a dict does it in one pass, where
    np.unique(axis=0) sorted 200 snapshots in a millisecond."""
    if len(mats) == 1:
        return mats, mat_index
    rows = np.ascontiguousarray(mats + np.float32(0.0)).reshape(len(mats), -1)
    first = {}
    rank = np.array([first.setdefault(r, len(first))        # (each row's bytes, in one call)
                     for r in rows.view(np.dtype((np.void, rows.shape[1] * 4))).ravel().tolist()], np.int32)
    index = rank[mat_index]
    if index.max() == 0:
        return mats[:1], np.zeros_like(index)
    if len(first) == len(mats):
        return mats, index
    return mats[np.unique(rank, return_index=True)[1]], index


def float32_array(values):
    """A flat list of numbers (what glVertex / glNormal append) as float32: packed as C
    doubles by struct (each item's __float__, in one C loop), then rounded to float32 by
    numpy -- the same values as np.fromiter(values, np.float32), at 2.5 times the speed
    (a frame of 200 immediate-mode cubes converts 34 000 numbers)."""
    try:
        packed = struct.pack("%dd" % len(values), *values)
    except (struct.error, TypeError):     # (what is no number: as numpy converts it)
        return np.fromiter(values, np.float32, len(values))
    return np.frombuffer(packed, np.float64).astype(np.float32)


def _expand(runs, n):
    """Per-vertex values from (first vertex, value) runs."""
    starts = np.array([s for s, _ in runs] + [n])
    return np.repeat(np.array([v for _, v in runs]), np.diff(starts), axis=0)


def _varying(runs, n):
    """Per-vertex float32 values from runs, or None when there are none or all have one
    value (the current one, taken at the draw: _set_current_attribute)."""
    if runs is None:
        return None
    first = runs[0][1]
    if all(v == first for _, v in runs):
        return None
    return _expand(runs, n).astype(np.float32)


def glEnd():
    c = _CUR or ctx()
    if not c.in_begin_end:
        return gl_error(c, C.GL_INVALID_OPERATION, glEnd)
    b = c.batch
    c.in_begin_end = False
    c.batch = None
    varies = _close_part(c, b) if b.part is not None else _end_batch(c, b)
    if varies and c.color_material:
        # vbo_exec_copy_to_current: the last colour becomes current and, with colour
        # material on, the tracked material attributes
        c.apply_color_material(np.array(c.current_color, np.float32))
    # PyOpenGL checks for errors after glEnd: errors made inside Begin/End surface here
    if ErrorChecking.enabled:
        check(c, glEnd)


def _end_batch(c, b):
    """glEnd of a batch of its own: recorded into the list being compiled, and/or buffered
    (joined to the buffered batch where _merge can, else buffered itself).  Returns its
    color_varies."""
    if b.pos and c.list_ops is not None:
        from .lists import record_primitive
        b.prims = [(b.mode, 0, b.vertex_count())]
        prim = Primitive.from_batch(b)
        prim.end_current = (c.current_color, c.current_normal, c.current_texcoord)
        prim.end_extra = (c.current_secondary_color, c.current_fog_coord)
        prim.begin_extra = (c.current_secondary_color if b.sec_runs is None else b.sec_runs[0][1],
                            c.current_fog_coord if b.fog_runs is None else b.fog_runs[0][1])
        # vbo_save keeps only the attributes given inside Begin/End: the others are read
        # from the current values when the list is called
        bn = b.begin_normal
        prim.normal_varies = any(nv is not bn for nv in b.nrm.objects)
        record_primitive(c, prim)
        if not c.list_execute:
            b.pos = []
    if b.pos:
        p = c.pending
        if p is not None and (p.unit_tex_runs or b.unit_tex_runs):
            c.flush_vertices(reset_format=False)    # (one batch a draw with other units' coordinates)
            p = None
        if p is not None and p.color_varies != b.color_varies and p.segments:
            c.flush_vertices(reset_format=False)    # (segments of one vertex format only)
            p = None
        if p is not None:        # no state change since it was buffered but the modelview's
            _merge(p, b)         # and the material's (Context.close_segment): else it was drawn
        else:
            b.prims = [(b.mode, 0, b.vertex_count())]
            c.pending = b
        if b.color_varies:
            c.vertex_format.add("color")
    return b.color_varies


class Primitive:
    """A finished batch as numpy arrays: what the pipeline draws and display lists keep.

    ``mats`` holds the material snapshots the vertices index (``mat_index``); snapshot 0
    is the material at glBegin, so a display list can rebase the snapshots on the
    material current at replay (only what glMaterial changed inside Begin/End stays)."""
    __slots__ = ("mode", "pos", "nrm", "col", "color_varies", "mats", "mat_index", "indices", "prims",
                 "cache", "end_current", "normal_varies", "tex", "tex_varies", "segments", "edge",
                 "sec", "fogc", "end_extra", "begin_extra", "unit_tex")

    def __init__(self, mode, pos, nrm, col, color_varies, material, mat_index=None, mats=None,
                 indices=None, prims=None, tex=None, tex_varies=False, edge=None, sec=None, fogc=None):
        self.mode, self.pos, self.nrm, self.col = mode, pos, nrm, col
        # per-vertex edge flags (n,) bool, given inside Begin/End or by the edge flag
        # array; None: every vertex has the current edge flag (of the draw or the replay)
        self.edge = edge
        # texture coordinates (n, 4) float32; ``tex_varies``: given per vertex (inside
        # Begin/End or by an array), else a display list replays the current ones
        self.tex, self.tex_varies = tex, tex_varies
        # secondary colours (n, 4) and fog coordinates (n,) float32 given per vertex (inside
        # Begin/End or by an array); None: the current ones, at the draw or the replay
        self.sec, self.fogc = sec, fogc
        # the other texture units' coordinates given per vertex: unit -> (n, 4) float32,
        # None when none is (api/multitexture.py)
        self.unit_tex = None
        self.end_extra = None     # current secondary colour and fog coordinate after the batch
        self.begin_extra = None   # ... and at its glBegin (display lists)
        self.prims = prims if prims is not None else [(mode, 0, len(pos))]
        self.cache = {}       # assembled index lists, reused when a display list replays
        self.end_current = None   # current colour/normal/texcoord after the batch (display lists)
        self.normal_varies = True
        self.color_varies = color_varies
        self.mats = material[None].copy() if mats is None else mats
        self.mat_index = np.zeros(len(pos), np.int32) if mat_index is None else mat_index
        self.indices = indices
        self.segments = None      # buffered draws under several modelviews (Batch.draw_segments)

    @classmethod
    def from_batch(cls, b):
        n = b.vertex_count()
        if len(b.mats) == 1:          # one material for the whole batch: no index to build
            mats, mat_index = b.mats[0][None], np.zeros(n, np.int32)
        else:
            mats, mat_index = unique_materials(np.stack(b.mats), _expand(b.mat_runs, n).astype(np.int32))
        if len(b.col_runs) == 1:
            col = np.empty((n, 4), np.float32)
            col[:] = b.col_runs[0][1]
        else:
            col = _expand(b.col_runs, n).astype(np.float32).reshape(-1, 4)
        pos = float32_array(b.pos).reshape(-1, 4)
        nrm = float32_array(b.nrm).reshape(-1, 3)
        tex_varies = len(b.tex_runs) > 1
        if tex_varies:
            tex = _expand(b.tex_runs, n).astype(np.float32).reshape(-1, 4)
        else:
            tex = np.empty((n, 4), np.float32)
            tex[:] = b.tex_runs[0][1]
        edge = _expand(b.edge_runs, n).astype(np.bool_) if b.edge_given else None
        sec, fogc = _varying(b.sec_runs, n), _varying(b.fog_runs, n)
        prim = cls(b.mode, pos, nrm, col, b.color_varies, None, mat_index, mats, prims=b.prims,
                   tex=tex, tex_varies=tex_varies, edge=edge, sec=sec, fogc=fogc)
        if b.unit_tex_runs:
            prim.unit_tex = {u: _expand(runs, n).astype(np.float32).reshape(-1, 4)
                             for u, runs in b.unit_tex_runs.items()}
        return prim

    def with_segments(self, segments):
        self.segments = segments
        return self

    def rebased(self, material):
        """The snapshots with the attributes unchanged since glBegin taken from ``material``."""
        if len(self.mats) == 1:
            return material[None]
        changed = self.mats != self.mats[:1]
        return np.where(changed, self.mats, material[None])

    def primitive_count(self):
        """The primitives of this draw as GL_PRIMITIVES_GENERATED counts them."""
        if self.indices is not None:
            return _assemble.primitive_count(self.mode, len(self.indices))
        return sum(_assemble.primitive_count(m, n) for m, _, n in self.prims)

    def draw(self, c, material=None):
        """Draw now; ``material`` (display-list replay) rebases the snapshots, and the
        replay draws indexed, as Mesa's compiled vertex lists do."""
        mats = self.mats if material is None else self.rebased(material)
        nrm, col, tex = self.nrm, self.col, self.tex
        if material is not None:
            n = len(self.pos)
            if not self.tex_varies:
                tex = None        # (the current texture coordinates)
            if not self.color_varies:
                col = np.empty((n, 4), np.float32)
                col[:] = c.current_color
            if not self.normal_varies:
                nrm = np.empty((n, 3), np.float32)
                nrm[:] = c.current_normal
        def draw(tex):
            _draw.draw(c, self.mode, self.pos, nrm, col, self.mat_index, mats, self.color_varies,
                       self.indices, self.prims if self.indices is None else None, self.cache,
                       indexed=material is not None, tex=tex, segments=self.segments, edgeflags=self.edge,
                       sec=self.sec, fogc=self.fogc)
        if c.primitive_query is not None and c.render_mode == C.GL_RENDER:
            _occlusion.count_primitives(c, self.primitive_count())
        if c.texture_units is None:
            draw(tex)
        else:         # (glActiveTexture was called: the unit that textures may be another one)
            _multitexture.with_draw_unit(c, draw, tex, self.unit_tex)


def draw_batch(c, b):
    """Hand a finished immediate-mode batch to the pipeline as numpy arrays."""
    Primitive.from_batch(b).with_segments(b.draw_segments(c.modelview)).draw(c)


def submit(c, prim):
    """A vertex-array draw: into the display list being compiled, and/or drawn now."""
    lst = getattr(c, "list_ops", None)
    if lst is not None:
        from .lists import record_primitive
        record_primitive(c, prim)
        if not c.list_execute:
            return
    prim.draw(c)


def _vertex(x, y, z, w):
    c = _CUR
    try:
        b = c.batch
        b.pos.extend((x, y, z, w))
        b.nrm.extend(c.current_normal)
    except AttributeError:
        pass    # outside Begin/End: undefined in GL 1.x, Mesa ignores it


# glVertex*: the hot path of immediate mode; each is written out (no inner call)
def glVertex2f(x, y):
    c = _CUR
    try:
        b = c.batch
        b.pos.extend((x, y, 0.0, 1.0))
        b.nrm.extend(c.current_normal)
    except AttributeError:
        pass


def glVertex3f(x, y, z):
    c = _CUR
    try:
        b = c.batch
        b.pos.extend((x, y, z, 1.0))
        b.nrm.extend(c.current_normal)
    except AttributeError:
        pass


def glVertex4f(x, y, z, w):
    c = _CUR
    try:
        b = c.batch
        b.pos.extend((x, y, z, w))
        b.nrm.extend(c.current_normal)
    except AttributeError:
        pass


def glVertex2fv(v):
    a = as_array(v, np.float64); _vertex(a[0], a[1], 0.0, 1.0)


def glVertex3fv(v):
    x, y, z = v[0], v[1], v[2]
    _vertex(x, y, z, 1.0)


def glVertex4fv(v):
    a = as_array(v, np.float64); _vertex(a[0], a[1], a[2], a[3])


def glVertex(*args):
    """PyOpenGL's glVertex: dispatch on the number of arguments (or one sequence)."""
    if len(args) == 1:
        args = tuple(as_array(args[0], np.float64))
    if len(args) == 2:
        _vertex(args[0], args[1], 0.0, 1.0)
    elif len(args) == 3:
        _vertex(args[0], args[1], args[2], 1.0)
    else:
        _vertex(*args[:4])


def glNormal3f(x, y, z):
    _CUR.current_normal = (x, y, z)


def glNormal3fv(v):
    _CUR.current_normal = (v[0], v[1], v[2])


def glNormal(*args):
    if len(args) == 1:
        args = tuple(as_array(args[0], np.float64))
    glNormal3f(*args[:3])


# Mesa's macros.h conversions of integer colour and normal components to float
_F = np.float32


def _ub(v): return float(_F(int(v)) / _F(255.0))                                  # UBYTE_TO_FLOAT
def _b(v): return float((_F(2.0) * _F(int(v)) + _F(1.0)) * (_F(1.0) / _F(255.0)))   # BYTE_TO_FLOAT
def _us(v): return float(_F(int(v)) * (_F(1.0) / _F(65535.0)))                      # USHORT_TO_FLOAT
def _s(v): return float((_F(2.0) * _F(int(v)) + _F(1.0)) * (_F(1.0) / _F(65535.0)))  # SHORT_TO_FLOAT
def _ui(v): return float(_F(int(v) * (1.0 / 4294967295.0)))                         # UINT_TO_FLOAT
def _i(v): return float(_F((2.0 * int(v) + 1.0) * (1.0 / 4294967294.0)))            # INT_TO_FLOAT


def _set_color(r, g, b, a):
    c = _CUR
    bt = c.batch
    if bt is not None:
        bt.color_varies = True
        bt.col_runs.append((len(bt.pos) >> 2, (r, g, b, a)))
    else:
        if c.pending is not None and "color" not in c.vertex_format:
            # vbo_exec_fixup_vertex: a new attribute upgrades the vertex format, which
            # first draws the buffered vertices
            c.flush_vertices(reset_format=False)
        c.vertex_format.add("color")
        if c.color_material:
            c.apply_color_material(np.array((r, g, b, a), np.float32))
    c.current_color = (r, g, b, a)


def glColor3f(r, g, b): _set_color(r, g, b, 1.0)
def glColor4f(r, g, b, a): _set_color(r, g, b, a)
def glColor3ub(r, g, b): _set_color(_ub(r), _ub(g), _ub(b), 1.0)
def glColor4ub(r, g, b, a): _set_color(_ub(r), _ub(g), _ub(b), _ub(a))
def glColor3b(r, g, b): _set_color(_b(r), _b(g), _b(b), 1.0)
def glColor4b(r, g, b, a): _set_color(_b(r), _b(g), _b(b), _b(a))
def glColor3us(r, g, b): _set_color(_us(r), _us(g), _us(b), 1.0)
def glColor4us(r, g, b, a): _set_color(_us(r), _us(g), _us(b), _us(a))
def glColor3s(r, g, b): _set_color(_s(r), _s(g), _s(b), 1.0)
def glColor4s(r, g, b, a): _set_color(_s(r), _s(g), _s(b), _s(a))
def glColor3ui(r, g, b): _set_color(_ui(r), _ui(g), _ui(b), 1.0)
def glColor4ui(r, g, b, a): _set_color(_ui(r), _ui(g), _ui(b), _ui(a))
def glColor3i(r, g, b): _set_color(_i(r), _i(g), _i(b), 1.0)
def glColor4i(r, g, b, a): _set_color(_i(r), _i(g), _i(b), _i(a))


def glColor3fv(v):
    a = as_array(v, np.float64); _set_color(a[0], a[1], a[2], 1.0)


def glColor4fv(v):
    a = as_array(v, np.float64); _set_color(a[0], a[1], a[2], a[3])


def _vector_form(f, n, dtype=np.float64):
    """The ``...v`` form of ``f``: take the first ``n`` components of one sequence."""
    def fv(v):
        f(*as_array(v, dtype)[:n])
    fv.__name__ = f.__name__ + "v"
    fv.__doc__ = f"{f.__name__} with a sequence argument."
    return fv


glColor3ubv, glColor4ubv = _vector_form(glColor3ub, 3, np.int64), _vector_form(glColor4ub, 4, np.int64)
glColor3bv, glColor4bv = _vector_form(glColor3b, 3, np.int64), _vector_form(glColor4b, 4, np.int64)
glColor3usv, glColor4usv = _vector_form(glColor3us, 3, np.int64), _vector_form(glColor4us, 4, np.int64)
glColor3sv, glColor4sv = _vector_form(glColor3s, 3, np.int64), _vector_form(glColor4s, 4, np.int64)
glColor3uiv, glColor4uiv = _vector_form(glColor3ui, 3, np.int64), _vector_form(glColor4ui, 4, np.int64)
glColor3iv, glColor4iv = _vector_form(glColor3i, 3, np.int64), _vector_form(glColor4i, 4, np.int64)


def glNormal3b(x, y, z): glNormal3f(_b(x), _b(y), _b(z))
def glNormal3s(x, y, z): glNormal3f(_s(x), _s(y), _s(z))
def glNormal3i(x, y, z): glNormal3f(_i(x), _i(y), _i(z))


glNormal3bv = _vector_form(glNormal3b, 3, np.int64)
glNormal3sv = _vector_form(glNormal3s, 3, np.int64)
glNormal3iv = _vector_form(glNormal3i, 3, np.int64)


def glColor(*args):
    """PyOpenGL's glColor: 3 or 4 floats, or one sequence of them."""
    if len(args) == 1:
        args = tuple(as_array(args[0], np.float64))
    if len(args) == 3:
        _set_color(args[0], args[1], args[2], 1.0)
    else:
        _set_color(*args[:4])


def _set_texcoord(s, t, r, q):
    """The current texture coordinates; inside Begin/End a run of the batch (like colours)."""
    c = _CUR
    tex = (s, t, r, q)
    bt = c.batch
    if bt is not None:
        bt.tex_runs.append((len(bt.pos) >> 2, tex))
    c.current_texcoord = tex


def glTexCoord1f(s): _set_texcoord(s, 0.0, 0.0, 1.0)
def glTexCoord2f(s, t): _set_texcoord(s, t, 0.0, 1.0)
def glTexCoord3f(s, t, r): _set_texcoord(s, t, r, 1.0)
def glTexCoord4f(s, t, r, q): _set_texcoord(s, t, r, q)


def glTexCoord2fv(v):
    a = as_array(v, np.float64); glTexCoord2f(a[0], a[1])


glTexCoord1fv = _vector_form(glTexCoord1f, 1)
glTexCoord3fv = _vector_form(glTexCoord3f, 3)
glTexCoord4fv = _vector_form(glTexCoord4f, 4)


def glEdgeFlag(flag):
    """The current edge flag (GL 1.5 spec 2.6.2): inside Begin/End a run of the batch, so
    each vertex keeps the flag current when it was given.  Outside, a change first draws
    the buffered vertices, which were given with the old flag."""
    c = _CUR
    # Mesa keeps the GLboolean as a float attribute: any non-zero value draws as true, but
    # GL_EDGE_FLAG reads true only for 1 (get.c compares with 1.0; measured: 2 reads false)
    flag = float(int(flag) & 0xFF)
    bt = c.batch
    if bt is not None:
        bt.edge_runs.append((len(bt.pos) >> 2, flag))
        bt.edge_given = True
    elif getattr(c, "list_ops", None) is not None:
        # recorded; in GL_COMPILE mode it is also the flag the list's next vertices take
        # until one inside Begin/End (measured on libosmesa6: vbo_save keeps it as the
        # list's current value), and glEndList restores the real one
        from .lists import _sync_current
        _sync_current(c)
        c.list_ops.append(("call", glEdgeFlag, (flag,)))
        if not c.list_execute:
            c.current_edge_flag = flag
            return
    if bt is None and c.pending is not None and flag != c.current_edge_flag:
        c.flush_vertices(reset_format=False)
    c.current_edge_flag = flag


def glEdgeFlagv(flag):
    glEdgeFlag(as_array(flag, np.uint8)[0])


def _set_current_attribute(c, attr, value, func, args):
    """Set ``attr``, a current attribute that glVertex does not read (GL 1.4
    glSecondaryColor, glFogCoord; ``func(*args)`` sets it).  Inside Begin/End it is a run
    of the batch.  Compiling a display list, the call is recorded, and in GL_COMPILE mode
    the value is also the one the list's next vertices take (glEndList restores the real
    one), as glEdgeFlag.  Otherwise the first one since the last flush draws the buffered
    vertices (vbo_exec_fixup_vertex, as _set_color), and so does a change of the value: a
    batch given no value of its own is drawn with the current one (Primitive.from_batch),
    where Mesa's vertex buffer keeps the value each vertex had (it merges the draws; the
    triangles and their pixels are the same)."""
    bt = c.batch
    if bt is not None:
        runs = getattr(bt, _RUNS[attr])
        if runs is None:
            runs = [(0, getattr(c, attr))]
            setattr(bt, _RUNS[attr], runs)
        runs.append((len(bt.pos) >> 2, value))
    else:
        if c.list_ops is not None:
            from .lists import _sync_current
            _sync_current(c)
            c.list_ops.append(("call", func, args))
            if not c.list_execute:
                setattr(c, attr, value)
                return
        if c.pending is not None and (attr not in c.vertex_format or value != getattr(c, attr)):
            c.flush_vertices(reset_format=False)
        c.vertex_format.add(attr)
    setattr(c, attr, value)


_RUNS = {"current_secondary_color": "sec_runs", "current_fog_coord": "fog_runs"}


def _set_secondary(r, g, b):
    """glSecondaryColor3*: the alpha stays 1 (GL 1.4 2.7); values are not clamped until
    the vertex stage (GL_CURRENT_SECONDARY_COLOR reads them as given, as Mesa's)."""
    _set_current_attribute(_CUR, "current_secondary_color", (r, g, b, 1.0), _set_secondary, (r, g, b))


def _f(v): return float(_F(v))        # (GLfloat state: a double argument rounds to float)


def glSecondaryColor3f(r, g, b): _set_secondary(_f(r), _f(g), _f(b))
def glSecondaryColor3ub(r, g, b): _set_secondary(_ub(r), _ub(g), _ub(b))
def glSecondaryColor3b(r, g, b): _set_secondary(_b(r), _b(g), _b(b))
def glSecondaryColor3us(r, g, b): _set_secondary(_us(r), _us(g), _us(b))
def glSecondaryColor3s(r, g, b): _set_secondary(_s(r), _s(g), _s(b))
def glSecondaryColor3ui(r, g, b): _set_secondary(_ui(r), _ui(g), _ui(b))
def glSecondaryColor3i(r, g, b): _set_secondary(_i(r), _i(g), _i(b))


glSecondaryColor3d = glSecondaryColor3f
glSecondaryColor3fv = glSecondaryColor3dv = _vector_form(glSecondaryColor3f, 3)
glSecondaryColor3ubv = _vector_form(glSecondaryColor3ub, 3, np.int64)
glSecondaryColor3bv = _vector_form(glSecondaryColor3b, 3, np.int64)
glSecondaryColor3usv = _vector_form(glSecondaryColor3us, 3, np.int64)
glSecondaryColor3sv = _vector_form(glSecondaryColor3s, 3, np.int64)
glSecondaryColor3uiv = _vector_form(glSecondaryColor3ui, 3, np.int64)
glSecondaryColor3iv = _vector_form(glSecondaryColor3i, 3, np.int64)


def glFogCoordf(coord):
    """The current fog coordinate (GL 1.4 2.7), used by fog with GL_FOG_COORD_SRC =
    GL_FOG_COORD (api/fog.py)."""
    value = _f(coord)
    _set_current_attribute(_CUR, "current_fog_coord", value, glFogCoordf, (value,))


glFogCoordd = glFogCoordf
glFogCoordfv = glFogCoorddv = _vector_form(glFogCoordf, 1)


def glRectf(x1, y1, x2, y2):
    """Mesa's _mesa_Rectf: a GL_QUADS Begin/End with four glVertex2f."""
    c = ctx()
    if not outside_begin_end(c, glRectf, (x1, y1, x2, y2)):
        return
    glBegin(C.GL_QUADS)
    _vertex(x1, y1, 0.0, 1.0); _vertex(x2, y1, 0.0, 1.0)
    _vertex(x2, y2, 0.0, 1.0); _vertex(x1, y2, 0.0, 1.0)
    glEnd()


def glRectfv(v1, v2):
    a = as_array(v1, np.float64); b = as_array(v2, np.float64)
    glRectf(a[0], a[1], b[0], b[1])


# type variants: GL converts every vertex/normal component to float (vbo stores floats)
glVertex2d = glVertex2i = glVertex2s = glVertex2f
glVertex3d = glVertex3i = glVertex3s = glVertex3f
glVertex4d = glVertex4i = glVertex4s = glVertex4f
glVertex2dv = glVertex2iv = glVertex2sv = glVertex2fv
glVertex3dv = glVertex3iv = glVertex3sv = glVertex3fv
glVertex4dv = glVertex4iv = glVertex4sv = glVertex4fv
glNormal3d = glNormal3f
glNormal3dv = glNormal3fv
glColor3d = glColor3f
glColor4d = glColor4f
glColor3dv = glColor3fv
glColor4dv = glColor4fv
glTexCoord1d = glTexCoord1i = glTexCoord1s = glTexCoord1f
glTexCoord2d = glTexCoord2i = glTexCoord2s = glTexCoord2f
glTexCoord3d = glTexCoord3i = glTexCoord3s = glTexCoord3f
glTexCoord4d = glTexCoord4i = glTexCoord4s = glTexCoord4f
glTexCoord1dv = glTexCoord1iv = glTexCoord1sv = glTexCoord1fv
glTexCoord2dv = glTexCoord2iv = glTexCoord2sv = glTexCoord2fv
glTexCoord3dv = glTexCoord3iv = glTexCoord3sv = glTexCoord3fv
glTexCoord4dv = glTexCoord4iv = glTexCoord4sv = glTexCoord4fv
glTexCoord = glTexCoord2d
glRectd = glRecti = glRects = glRectf
glRectdv = glRectiv = glRectsv = glRectfv

from . import multitexture as _multitexture  # noqa: E402  (it reads this module's current context)
from . import occlusion as _occlusion  # noqa: E402
