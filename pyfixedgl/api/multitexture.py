"""Texture units (GL 1.3 ARB_multitexture, GL 1.5 spec 2.7, 2.8, 2.11.2, 3.8.12 and
6.1.14): glActiveTexture, glClientActiveTexture, glMultiTexCoord*.

The rest of the package reads the texture state of *one* unit from the context's own
fields: the bindings and environment in ``texture_state`` (api/texture.py), the
GL_TEXTURE_1D / 2D / CUBE_MAP and GL_TEXTURE_GEN_S..Q enables in ``caps``, ``texgen``
(api/texgen.py), the texture matrix stack ``stacks[GL_TEXTURE]``; on the client side
GL_TEXTURE_COORD_ARRAY's enable and pointer.  Those fields hold the *active* unit's
state, as Mesa's entry points address ``ctx->Texture.Unit[ctx->Texture.CurrentUnit]``;
the other units' state is parked here (``Context.texture_units``) and swapped in by
glActiveTexture / glClientActiveTexture.  Unit 0 without any of these calls is the
package as it was: nothing here runs.

Limits as llvmpipe reports them (probed on libosmesa6 22.3.6): GL_MAX_TEXTURE_UNITS and
GL_MAX_TEXTURE_COORDS 8 (the fixed-function units: texgen, matrices, coordinates),
glActiveTexture accepts GL_TEXTURE0 .. GL_TEXTURE0 + 191
(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS): on a unit past 7 bindings and the environment are
kept, glEnable(GL_TEXTURE_2D) is ignored without an error (enable.c enable_texture),
texgen commands and the GL_TEXTURE_MATRIX / GL_TEXTURE_STACK_DEPTH /
GL_CURRENT_TEXTURE_COORDS queries are GL_INVALID_OPERATION, and glMatrixMode(GL_TEXTURE)
keeps addressing the last unit below 8 (matrix.c: CurrentStack moves only for those).
glClientActiveTexture past unit 7 is GL_INVALID_ENUM.  glMultiTexCoord never records an
error: vbo takes the unit as ``target & 7`` (vbo_attrib_tmp.h), so GL_TEXTURE0 + 9 sets
unit 1's coordinates and an enum that is no texture unit at all sets ``enum & 7``'s
(measured).

Drawing: with one unit enabled (a target enabled with a complete texture) the draw uses
that unit's texture, texgen, matrix and coordinates, whichever unit is active (its state
is swapped in for the draw).  With several, each unit's environment is applied to the
previous unit's result in unit order (GL 1.5 3.8.13) by one more shading kernel variant
(``MultiStage``, raster._multi_texenv), every unit with its own coordinates, matrix,
levels of detail and target (a cube map's row has TP_CUBE, a 3D texture's TP_3D: its s, t,
r, q are interpolated and its face or slices and LOD are the one-unit kernels',
raster._unit_sample).
The vertex stage runs with the state of the first unit that has texgen on (slot 0); the
other units with texgen generate in the same vertex kernel (its key's ``texgen`` holds
every generating unit's modes: pipeline/vertex.py, ``gen_units``), as Mesa's one program
shares the eye position, normal and reflection vector between them; each unit's
coordinates then go through its own texture matrix (pipeline/draw.py texture_coords).
Every target combines (a draw with a 3D unit takes kernel 8, whose _unit_sample has the 3D
samplers compiled in; the others, kernel 5, have them pruned).

Units other than 0 elsewhere, as Mesa: evaluator texture maps feed unit 0 (vbo_exec_eval.c
VBO_ATTRIB_TEX0; api/evaluators.py), glRasterPos gives every coordinate unit its raster
coordinates (rastpos.c: its texgen, enabled texture or not, then its matrix:
``each_coord_unit``), feedback reports unit 0's (st_cb_feedback.c: ``feedback_coords``).
glDrawPixels / glBitmap are not textured (api/pixels.py), on any unit.
"""
import numpy as np

from .. import constants as C
from .._coerce import as_array
from ._common import ctx, gl_error, outside_begin_end
from . import query as _query

MAX_TEXTURE_UNITS = 8          # ctx->Const.MaxTextureUnits (fixed-function units)
MAX_TEXTURE_COORDS = 8         # ctx->Const.MaxTextureCoordUnits
MAX_COMBINED_UNITS = 192       # ctx->Const.MaxCombinedTextureImageUnits (glActiveTexture's limit)
MAX_TEXTURE_IMAGE_UNITS = 32

TARGET_CAPS = (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_CUBE_MAP, C.GL_TEXTURE_3D)
GEN_CAPS = (C.GL_TEXTURE_GEN_S, C.GL_TEXTURE_GEN_T, C.GL_TEXTURE_GEN_R, C.GL_TEXTURE_GEN_Q)
# per-unit fields of api/texture.py's TextureState (the objects are shared by all units)
UNIT_FIELDS = ("binding_1d", "binding_2d", "binding_cube", "binding_3d", "env_mode", "env_color", "env_lod_bias",
               "env_combine")
_DEFAULT_TEX = (0.0, 0.0, 0.0, 1.0)


class _Identity:
    m = np.eye(4, dtype=np.float32).reshape(-1)


_IDENTITY = _Identity()


class Units:
    """``Context.texture_units``: the active units and the parked state of the others."""
    __slots__ = ("active", "coord", "client", "image", "coords", "client_arrays", "current", "multi_cache",
                 "draw_tex")

    def __init__(self):
        self.active = 0        # glActiveTexture
        self.coord = 0         # the unit below MAX_TEXTURE_COORDS whose texgen/matrix are in place
        self.client = 0        # glClientActiveTexture
        self.image = {}        # unit -> {field: value} of its TextureState fields and target enables
        self.coords = {}       # unit -> (texgen state, matrix stack, {gen cap: value})
        self.client_arrays = {}   # unit -> (array enabled, pointer)
        self.current = {}      # unit >= 1 -> current texture coordinates (unit 0: current_texcoord)
        self.multi_cache = None   # (stage ids, MultiStage) of the last multi-unit draw
        self.draw_tex = None      # during a draw with another unit's state in place: unit 0's coordinates


def units(c):
    u = getattr(c, "texture_units", None)
    if u is None:
        u = c.texture_units = Units()
    return u


def _texture():
    from . import texture
    return texture


def _fresh_image():
    return {"binding_1d": 0, "binding_2d": 0, "binding_cube": 0, "binding_3d": 0, "env_mode": C.GL_MODULATE,
            "env_color": np.zeros(4, np.float32), "env_lod_bias": np.float32(0.0),
            "env_combine": _combine().DEFAULT}


def _combine():
    from . import combine
    return combine


def _fresh_coords():
    from .texgen import TexGenState
    from ..matrix import Matrix
    return TexGenState(), [Matrix()], {}


def select_unit(c, unit):
    """Make ``unit`` the one the context's fields hold (the server side)."""
    u = units(c)
    if unit == u.active:
        return
    ts = _texture().state(c)
    u.image[u.active] = dict({f: getattr(ts, f) for f in UNIT_FIELDS},
                             caps={k: c.caps.get(k, False) for k in TARGET_CAPS})
    saved = u.image.pop(unit, None) or dict(_fresh_image(), caps={})
    for k in TARGET_CAPS:
        c.caps[k] = saved["caps"].get(k, False)
    for f in UNIT_FIELDS:
        setattr(ts, f, saved[f])
    u.active = unit
    if unit < MAX_TEXTURE_COORDS and unit != u.coord:
        from . import texgen
        u.coords[u.coord] = (texgen.state(c), c.stacks[C.GL_TEXTURE], {k: c.caps.get(k, False) for k in GEN_CAPS})
        c.texgen, c.stacks[C.GL_TEXTURE], gen = u.coords.pop(unit, None) or _fresh_coords()
        for k in GEN_CAPS:
            c.caps[k] = gen.get(k, False)
        u.coord = unit


def select_client_unit(c, unit):
    u = units(c)
    if unit == u.client:
        return
    from .arrays import _state
    _state(c)
    u.client_arrays[u.client] = (c.client_state[C.GL_TEXTURE_COORD_ARRAY],
                                 c.pointers.get(C.GL_TEXTURE_COORD_ARRAY))
    enabled, pointer = u.client_arrays.pop(unit, (False, None))
    c.client_state[C.GL_TEXTURE_COORD_ARRAY] = enabled
    if pointer is None:
        c.pointers.pop(C.GL_TEXTURE_COORD_ARRAY, None)
    else:
        c.pointers[C.GL_TEXTURE_COORD_ARRAY] = pointer
    u.client = unit


def past_coord_units(c):
    """The active unit has no texgen, matrix or coordinates (unit >= MAX_TEXTURE_COORDS)."""
    u = getattr(c, "texture_units", None)
    return u is not None and u.active >= MAX_TEXTURE_COORDS


# --------------------------------------------------------------------------- entry points
def glActiveTexture(texture):
    c = ctx()
    unit = int(texture) - C.GL_TEXTURE0
    if unit == units(c).active and not c.in_begin_end:
        return         # texstate.c: the same unit, no flush
    if not outside_begin_end(c, glActiveTexture, (texture,)):
        return
    if not 0 <= unit < MAX_COMBINED_UNITS:
        return gl_error(c, C.GL_INVALID_ENUM, glActiveTexture, (texture,))
    select_unit(c, unit)


def glClientActiveTexture(texture):
    c = ctx()
    unit = int(texture) - C.GL_TEXTURE0
    if not 0 <= unit < MAX_TEXTURE_COORDS:
        return gl_error(c, C.GL_INVALID_ENUM, glClientActiveTexture, (texture,))
    c.flush_vertices(reset_format=False)    # (buffered vertices keep the arrays they were given with)
    select_client_unit(c, unit)


def _multi_tex_coord(target, s, t, r, q):
    from . import begin_end as _be
    unit = int(target) & 7          # vbo_attrib_tmp.h: (target & 0x7) + VBO_ATTRIB_TEX0
    if unit == 0:
        return _be._set_texcoord(s, t, r, q)
    c = _be._CUR
    tex = (s, t, r, q)
    bt = c.batch
    if bt is not None:
        runs = bt.unit_tex_runs.setdefault(unit, [(0, units(c).current.get(unit, _DEFAULT_TEX))])
        runs.append((len(bt.pos) >> 2, tex))
    units(c).current[unit] = tex


def glMultiTexCoord1f(target, s): _multi_tex_coord(target, s, 0.0, 0.0, 1.0)
def glMultiTexCoord2f(target, s, t): _multi_tex_coord(target, s, t, 0.0, 1.0)
def glMultiTexCoord3f(target, s, t, r): _multi_tex_coord(target, s, t, r, 1.0)
def glMultiTexCoord4f(target, s, t, r, q): _multi_tex_coord(target, s, t, r, q)


def _vector(n):
    pad = (0.0, 0.0, 1.0)

    def f(target, v):
        a = [float(x) for x in as_array(v, np.float64)[:n]]
        _multi_tex_coord(target, *(a + list(pad[n - 1:] if n < 4 else ())))
    return f


glMultiTexCoord1fv, glMultiTexCoord2fv, glMultiTexCoord3fv, glMultiTexCoord4fv = (_vector(n) for n in (1, 2, 3, 4))
for _n in (1, 2, 3, 4):
    for _t in ("s", "i", "d"):
        globals()[f"glMultiTexCoord{_n}{_t}"] = globals()[f"glMultiTexCoord{_n}f"]
        globals()[f"glMultiTexCoord{_n}{_t}v"] = globals()[f"glMultiTexCoord{_n}fv"]
for _name in [n for n in list(globals()) if n.startswith(("glMultiTexCoord", "glActiveTexture",
                                                          "glClientActiveTexture"))]:
    globals()[_name + "ARB"] = globals()[_name]
del _n, _t, _name

__all__ = [n for n in globals() if n.startswith("gl")]


# --------------------------------------------------------------------------- drawing
def enabled_units(c):
    """The units (< MAX_TEXTURE_UNITS) with a texture target enabled; None when only unit 0's
    fields are in play (no glActiveTexture was ever made to another unit)."""
    u = getattr(c, "texture_units", None)
    if u is None or not u.image:
        return None
    out = []
    for k in range(MAX_TEXTURE_UNITS):
        caps = c.caps if k == u.active else u.image.get(k, {}).get("caps", {})
        if any(caps.get(t, False) for t in TARGET_CAPS):
            out.append(k)
    return out


def draw_units(c):
    """The units a draw textures with: those enabled with a complete texture, in order."""
    return [k for k in (enabled_units(c) or ()) if _unit_complete(c, k)]


def _unit_complete(c, k):
    from .texture import stage
    was = c.texture_units.active
    select_unit(c, k)
    try:
        return stage(c) is not None
    finally:
        select_unit(c, was)


class MultiStage:
    """What the shading kernel reads of several enabled units (raster kernel variant 5,
    raster._multi_texenv): the units' TextureStages' texels stacked in one array (each
    unit's tp level rows moved to its own), ``tp`` / ``tf`` one row per unit in unit
    order, and each unit's coordinate slot (TP_SLOT: ``lead``, the unit whose state the
    vertex stage runs with -- its texgen, its 1D t -- is slot 0, the others follow in unit
    order).  ``ncoords``: the rasteriser's columns after the colours: slot 0's s, t, q, r
    (raster.A_TEX, A_TEX_R), the slots after r to the offset (unused), then s, t, q, r of
    each further slot (raster.UNIT_COORDS; r read only for a cube map or a 3D texture).  ``gens``: the
    stage indices after the lead's with texgen on (their coordinates generated by the
    vertex kernel)."""
    __slots__ = ("stages", "lead", "texels", "tp", "tf", "lod", "one_d", "cube", "three_d", "ncoords", "kernel",
                 "gens")

    def __init__(self, stages, lead, units=None, gens=()):
        from ..pipeline import texture as T
        self.stages, self.lead = stages, lead
        self.gens = tuple(gens)     # the stage indices after the lead's that generate, in slot order
        width = max(st.texels.shape[1] for st in stages)
        rows = np.cumsum([0] + [st.texels.shape[0] for st in stages])
        self.texels = np.zeros((int(rows[-1]), width, 4), np.uint8)
        self.tp = np.stack([st.tp for st in stages])
        self.tf = np.stack([st.tf for st in stages])
        for u, st in enumerate(stages):
            h, w = st.texels.shape[:2]
            self.texels[rows[u]:rows[u] + h, :w] = st.texels
            last = int(st.tp[T.TP_LAST])
            self.tp[u, T.TP_LEVELS:T.TP_LEVELS + 3 * (last + 1):3] += rows[u]
            self.tp[u, T.TP_SLOT] = 0 if u == lead else (u + 1 if u < lead else u)
            if st.combine is not None:
                self.tp[0, T.TP_MULTI_COMBINE] = 1     # (raster._multi_combine draws it)
                # a crossbar source names a drawn unit's row (or reads 0: api/combine.py)
                if _combine().write_codes(self.tp[u], st.combine, units[u], rows=list(units), four=st.combine4):
                    self.tp[0, T.TP_CROSSBAR] = 1       # (_multi_texenv samples every unit first)
        self.lod = any(st.lod for st in stages)
        self.one_d = stages[lead].one_d
        self.cube = any(st.cube for st in stages)
        self.three_d = False
        from ..pipeline import raster as R
        self.ncoords = (R.A_UNITS - R.A_TEX) + R.UNIT_COORDS * (len(stages) - 1)
        # (raster._shade_kernel: 8 compiles the 3D sampling in, 5 leaves it out)
        self.kernel = 8 if any(st.three_d for st in stages) else 5

    def others(self):
        """The stage indices of slots 1, 2, ... in order."""
        return [u for u in range(len(self.stages)) if u != self.lead]


def _multi_state(c, on):
    """(MultiStage, the unit in slot 0) for the units ``on`` (every target combines: each
    unit's row has its own TP_CUBE / TP_3D, raster._unit_sample).  The
    first unit with texgen, if any, runs the vertex stage (slot 0), else the first; the
    other units with texgen generate in the same vertex kernel (pipeline/vertex.py: the
    key's ``texgen`` holds every generating unit's modes, ``gen_units``)."""
    from .texture import stage
    u = c.texture_units
    was = u.active
    stages, gens = [], []
    try:
        for j, k in enumerate(on):
            select_unit(c, k)
            st = stage(c)
            if any(c.caps.get(g, False) for g in GEN_CAPS):
                gens.append(j)
            stages.append(st)
    finally:
        select_unit(c, was)
    lead = gens[0] if gens else 0
    key = (tuple(id(st) for st in stages), lead, tuple(on), tuple(gens))
    hit = u.multi_cache
    if hit is None or hit[0] != key or any(a is not b for a, b in zip(hit[1].stages, stages)):
        u.multi_cache = hit = (key, MultiStage(stages, lead, on, gens[1:]))
    return hit[1], on[lead]


def gen_units(c):
    """During a multi-unit draw: ({GL_TEXTURE_GEN_*: enabled}, TexGenState) of each unit
    after the lead's (which is in the context's fields) that generates, in slot order
    (api/texgen.py vertex_key)."""
    coords = c.texture_units.coords      # unit -> (TexGenState, matrix stack, gen enables)
    return [(coords[k][2], coords[k][0]) for k, _tex, _st, g in c.multi_draw[1] if g is not None]


def gen_inputs(c, n):
    """The texgen planes (8, 4) and vertex coordinates (n, 4) of each unit of
    ``gen_units`` (their own, or their current ones), for the vertex kernel."""
    planes, texs = [], []
    for k, tex, _st, g in c.multi_draw[1]:
        if g is not None:
            planes.append(c.texture_units.coords[k][0].planes)
            texs.append(tex if tex is not None else _current(c, k, n))
    return planes, texs


def _current(c, k, n):
    tex = np.empty((n, 4), np.float32)
    tex[:] = saved_current(c, k)
    return tex


def with_draw_unit(c, draw, own_tex, unit_tex):
    """``draw(tex)`` with the state of the unit that runs the vertex stage in place (the
    one enabled unit, or a multi-unit draw's slot 0) and ``tex`` its per-vertex
    coordinates: ``own_tex`` for unit 0, ``unit_tex`` (unit -> (n, 4) array) for the
    others, None for the current ones; with several units, ``c.multi_draw`` holds their
    MultiStage and the other units' coordinates for the pipeline (``texture.stage``,
    ``extra_coords``)."""
    on = draw_units(c)
    u = c.texture_units
    multi, k = None, (on[0] if on else None)
    if len(on) > 1:
        multi, k = _multi_state(c, on)
    if multi is None and (k is None or (k == 0 and u.active == 0)):
        return draw(own_tex)
    was, saved_tex = u.active, c.current_texcoord
    c.multi_saved_tex = saved_tex
    u.draw_tex = own_tex
    select_unit(c, k)
    if k:
        c.current_texcoord = u.current.get(k, _DEFAULT_TEX)
    if multi is not None:
        c.multi_draw = (multi, [(on[j], own_tex if on[j] == 0 else (unit_tex or {}).get(on[j]), multi.stages[j],
                                 1 + multi.gens.index(j) if j in multi.gens else None)
                                for j in multi.others()])
    c.state_serial += 1
    c.base_serial += 1
    try:
        return draw(own_tex if k == 0 else (unit_tex or {}).get(k))
    finally:
        c.multi_draw = u.draw_tex = None
        c.current_texcoord = saved_tex
        select_unit(c, was)
        c.state_serial += 1
        c.base_serial += 1


def extra_coords(c, n, coords, generated=None):
    """The further slots' s, t, q (n, 3 each) of a multi-unit draw: their units' vertex
    (or current) coordinates, or those the vertex kernel generated (``generated``: the
    lead's then each gen_units unit's, four columns each), through their own texture
    matrix (``coords(tex, n, matrix)``: pipeline/draw.py texture_coords); a 1D
    texture's t is 0."""
    u = c.texture_units
    out = []
    for k, tex, st, g in c.multi_draw[1]:
        if g is not None:
            tex = generated[:, 4 * g:4 * g + 4]
        elif tex is None:
            tex = _current(c, k, n)
        matrix = c.stacks[C.GL_TEXTURE][-1] if k == u.coord else u.coords[k][1][-1]
        tc = coords(tex, n, matrix)
        if st.one_d:
            tc[:, 1] = 0.0
        out.append(tc)
    return out


def feedback_coords(c, n, generated, coords):
    """Unit 0's s, t, r, q (n, 4) for feedback (st_cb_feedback.c: VARYING_SLOT_TEX0, which
    the fixed-function program always writes in feedback mode) during a draw with another
    unit's state in place: a drawn unit 0's coordinates (generated by the vertex kernel,
    ``generated``, when it has texgen) through its texture matrix (``coords(tex,
    matrix)``), else its vertex or current ones as they are (no texgen or matrix for a
    unit that is not enabled: ffvertex_prog.c make_state_key)."""
    u = c.texture_units
    for k, tex, _st, g in (c.multi_draw[1] if c.multi_draw is not None else ()):
        if k == 0:
            tex = generated[:, 4 * g:4 * g + 4] if g is not None else (tex if tex is not None else _current(c, 0, n))
            return coords(tex, u.coords[0][1][-1])
    return np.asarray(u.draw_tex, np.float32) if u.draw_tex is not None else _current(c, 0, n)


def saved_current(c, k):
    """Unit k's current coordinates during a draw (unit 0's are parked while another
    unit's are in ``current_texcoord``)."""
    return c.multi_saved_tex if k == 0 else c.texture_units.current.get(k, _DEFAULT_TEX)


def each_coord_unit(c):
    """Per coordinate unit 0 .. MAX_TEXTURE_COORDS - 1, whichever is active: (its current
    coordinates, (its GL_TEXTURE_GEN_S..Q enables, TexGenState) or None when none is on,
    its texture matrix) -- for glRasterPos (rastpos.c loops over every unit)."""
    u = getattr(c, "texture_units", None)
    out = []
    for k in range(MAX_TEXTURE_COORDS):
        if u is None or k == u.coord:
            from .texgen import state
            tg, stack, caps = state(c), c.stacks[C.GL_TEXTURE], c.caps
        elif k in u.coords:
            tg, stack, caps = u.coords[k]
        else:
            tg, stack, caps = None, None, {}      # (never selected: the initial state)
        enables = [bool(caps.get(g, False)) for g in GEN_CAPS]
        current = c.current_texcoord if k == 0 else (u.current.get(k, _DEFAULT_TEX) if u else _DEFAULT_TEX)
        out.append((current, (enables, tg) if any(enables) else None, _IDENTITY if stack is None else stack[-1]))
    return out


def coord_unit(c):
    """The coordinate unit whose state glGet reports (the active one, or 0; a unit past
    MAX_TEXTURE_COORDS is past_coord_units's error)."""
    u = getattr(c, "texture_units", None)
    return 0 if u is None else u.active


# --------------------------------------------------------------------------- queries
_query._GETTERS.update({
    C.GL_ACTIVE_TEXTURE: lambda c: [C.GL_TEXTURE0 + units(c).active],
    C.GL_CLIENT_ACTIVE_TEXTURE: lambda c: [C.GL_TEXTURE0 + units(c).client],
    C.GL_MAX_TEXTURE_UNITS: lambda c: [MAX_TEXTURE_UNITS],
    C.GL_MAX_TEXTURE_COORDS: lambda c: [MAX_TEXTURE_COORDS],
    C.GL_MAX_TEXTURE_IMAGE_UNITS: lambda c: [MAX_TEXTURE_IMAGE_UNITS],
    C.GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS: lambda c: [MAX_COMBINED_UNITS],
    C.GL_MAX_TEXTURE_LOD_BIAS: lambda c: [16.0],
})


def _coord_unit_getter(pname):
    """get.c: the texture matrix, its stack depth and the current coordinates of a unit
    past MAX_TEXTURE_COORDS are GL_INVALID_OPERATION (measured)."""
    inner = _query._GETTERS[pname]
    return lambda c: _query.INVALID_OPERATION if past_coord_units(c) else inner(c)


def _current_coords(c):
    u = c.texture_units
    return list(c.current_texcoord if u is None or u.active == 0 else u.current.get(u.active, _DEFAULT_TEX))


_query._GETTERS[C.GL_CURRENT_TEXTURE_COORDS] = _current_coords
for _p in (C.GL_TEXTURE_MATRIX, C.GL_TRANSPOSE_TEXTURE_MATRIX, C.GL_TEXTURE_STACK_DEPTH,
           C.GL_CURRENT_TEXTURE_COORDS):
    _query._GETTERS[_p] = _coord_unit_getter(_p)


# --------------------------------------------------------------------------- attribute stacks
# attrib.c saves every unit's state, whichever is active: GL_TEXTURE_BIT the bindings,
# environments, texgen and the active unit (which glPopAttrib restores, measured);
# GL_ENABLE_BIT each unit's texture and texgen enables (not the active unit: measured);
# GL_CURRENT_BIT every unit's current coordinates; GL_CLIENT_VERTEX_ARRAY_BIT every
# unit's coordinate array and the client active unit.
def _each_unit(c, fn):
    """{unit: fn(unit)} with each unit's state in place in turn (the fixed-function units
    and any other one used)."""
    u = units(c)
    was = u.active
    out = {}
    for k in sorted(set(range(MAX_TEXTURE_UNITS)) | set(u.image) | {was}):
        select_unit(c, k)
        out[k] = fn(k)
    select_unit(c, was)
    return out


def _restore_each_unit(c, saved, fn):
    u = units(c)
    was = u.active
    for k, v in saved.items():
        select_unit(c, k)
        fn(k, v)
    select_unit(c, was)


def save_texture_bit(c):
    from . import texgen, texture
    return u_active(c), _each_unit(c, lambda k: (texture.save_texture_bit(c), texgen.save_texture_bit(c)
                                                 if k < MAX_TEXTURE_COORDS else None))


def restore_texture_bit(c, saved):
    from . import texgen, texture
    active, per_unit = saved

    def restore(k, v):
        texture.restore_texture_bit(c, v[0])
        if v[1] is not None:
            texgen.restore_texture_bit(c, v[1])
    _restore_each_unit(c, per_unit, restore)
    select_unit(c, active)


def u_active(c):
    return units(c).active


def save_enables(c):
    return _each_unit(c, lambda k: {cap: c.caps.get(cap, False) for cap in TARGET_CAPS + GEN_CAPS})


def restore_enables(c, saved):
    def restore(k, caps):
        for cap, v in caps.items():
            if cap in TARGET_CAPS or k < MAX_TEXTURE_COORDS:
                c.caps[cap] = v
    _restore_each_unit(c, saved, restore)
    _texture().state(c).serial += 1


def save_current(c):
    return dict(units(c).current)


def restore_current(c, saved):
    units(c).current = dict(saved)


def save_client(c):
    u = units(c)
    return u.client, dict(u.client_arrays)


def restore_client(c, saved):
    """(before the client active unit's own array state, which attrib.py restores next
    into the slot of the unit active at the push)"""
    u = units(c)
    u.client, u.client_arrays = saved[0], dict(saved[1])
