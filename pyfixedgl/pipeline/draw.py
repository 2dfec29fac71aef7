"""One batch through the pipeline: vertex stage -> assembly -> clipping -> rasterisation.

Called at glEnd, glDrawArrays/glDrawElements and display-list replay with the batch's
vertex data as numpy arrays.  Mirrors llvmpipe's draw module: every vertex is shaded,
clip-tested and viewport-transformed once; if *any* vertex of the batch has a clip bit
set the batch takes the pipeline path (which changes the quad split, reference 5).
"""
import dataclasses
import functools

import numpy as np
from numba import njit

from .. import constants as C
from . import assemble, clip, compile_ahead, raster, select, stipple, threads
from ..matrix import TYPE_IDENTITY
from .vertex import CM_SPECULAR, EXACT, FOG_FROM_COORD, KEY_FOG, KEY_SEPARATE_SPECULAR, KEY_TEXGEN, \
    LIGHT_PARAMS, MODES, point_sizes, runtime_fields, segment_records, transform_kernel

# batches of at least this much work are shaded in parts on all cores (pipeline/threads.py);
# below it handing the parts out costs more than it saves.  The work of a vertex is
# counted as 1 + the number of enabled lights (each light costs about as much as the
# transform, clip test and viewport together): 20000 unlit vertices, 2200 with 8 lights
PARALLEL_MIN_WORK = 20000

# from this many draw segments their records are computed in one Numba call
# (vertex.segment_records); fewer take Context.vertex_setup per segment, in Python, so a
# program with a few objects does not wait at its first frame on compiling that call
# (about 10 s with the matrix analysis, inverses and light records it takes in)
SEGMENT_BATCH_MIN = 32

_NO_GEN_PLANES = np.zeros((8, 4), np.float32)
_NO_TEX = np.zeros((1, 4), np.float32)
_NO_PARAMS = np.zeros((0, LIGHT_PARAMS), np.float32)

POINT_MODES = (C.GL_POINTS,)
LINE_MODES = (C.GL_LINES, C.GL_LINE_STRIP, C.GL_LINE_LOOP)


def _base_state(ctx, color_varies):
    """The part of the derived state that neither the modelview nor the material changes
    (kept until ``ctx.base_serial`` moves): (vertex_setup_base, clip planes, viewport
    scale and translation, arithmetic mode, light model ambient, raster state)."""
    base_key = (ctx.base_serial, color_varies)
    base = ctx.base_cache
    if base is None or base[0] != base_key:
        planes = ctx.user_clip_planes()
        if len(planes) == 0:
            planes = np.zeros((1, 4), np.float32)
        scale, trans = ctx.viewport_xform()
        mode = MODES[ctx.mode]
        lm_amb = ctx.light_model_ambient
        if mode == EXACT:
            planes, scale, trans, lm_amb = (np.asarray(a, np.float64) for a in (planes, scale, trans, lm_amb))
        base = ctx.base_cache = (base_key, ctx.vertex_setup_base(color_varies), planes, scale, trans, mode,
                                 lm_amb, ctx.raster_state())
    return base[1:]


def _modelview_records(ctx, setup, mode, mats, modelview=None):
    """The vertex kernel's key and the records that depend on the modelview and the
    material (``modelview``: a draw segment's, default the current one): (key, lights,
    normal matrix, normal scale, P*MV, MV)."""
    key, lights, invt, nscale = ctx.vertex_setup(mats, len(mats) > 1, setup, modelview)
    mvp = ctx.mvp(modelview)
    mv = (ctx.modelview if modelview is None else modelview).m
    dtype = np.float32
    if mode == EXACT:
        # the GL formula in float64 (matrices as built, then promoted)
        dtype = np.float64
        lights, invt, mvp, mv = (np.asarray(a, dtype) for a in (lights, invt, mvp, mv))
    return key + (mode,), lights, invt, dtype(nscale), mvp, mv


def _derived_state(ctx, mats, color_varies):
    """Everything the vertex stage derives from the GL state on the CPU (Mesa's
    _mesa_update_state), computed again only after a state change: ``ctx.state_serial``
    moves at every FLUSH_VERTICES point, so a run of draws with unchanged state (the
    strips of a GLUT sphere, a display list's batches) pays for it once.  After a change
    of only the modelview or the material (``ctx.base_serial`` unmoved) the rest -- the
    enabled lights, the raster state, the clip planes, the viewport -- is kept.
    The modelview records come as one segment (the kernel's per-segment arrays)."""
    per_vertex_material = len(mats) > 1
    cache_key = (ctx.state_serial, color_varies)
    cached = ctx.derived_cache
    if not per_vertex_material and cached is not None and cached[0] == cache_key:
        return cached[1]
    setup, planes, scale, trans, mode, lm_amb, rs = _base_state(ctx, color_varies)
    key, lights, invt, nscale, mvp, mv = _modelview_records(ctx, setup, mode, mats)
    derived = (key, transform_kernel(key), lights[None], invt[None], np.array([nscale]), lm_amb, mvp[None],
               mv[None], planes, scale, trans, rs)
    if not per_vertex_material:
        ctx.derived_cache = (cache_key, derived)
    return derived


_ONE_SEGMENT = {}


def _run_kernel(key, kern, n_lo, n_hi, seg_start, records, inputs, params, outputs):
    """The vertex kernel on vertices n_lo .. n_hi - 1, in parts on all cores when the
    part is large (counted in vertices times 1 + lights: see PARALLEL_MIN_WORK).
    ``inputs``: the vertex arrays and materials; ``records``: the segments' records;
    ``params``: clip planes, texgen planes, viewport."""
    args = inputs + (seg_start,) + records + params + outputs + (runtime_fields(key),)
    n = n_hi - n_lo
    work = n * (1 + records[0].shape[1]) if key[0] and key[6] else n      # (records[0]: the light records)
    if work >= PARALLEL_MIN_WORK and threads.THREADS > 1:
        threads.run_ranges(lambda lo, hi: kern(*args, n_lo + lo, n_lo + hi), n)
    else:
        kern(*args, n_lo, n_hi)


def vertex_colors(ctx, key, col, sec, fogc):
    """The vertex kernel's ``col``: the primary colours (n, 4) as they are, or, when the
    key reads the secondary colour (lighting off, GL_COLOR_SUM) or the fog coordinate
    (GL_FOG_COORD), (n, 8) with the secondary rgb in columns 4-6 and the fog coordinate in
    column 7 (``sec`` (n, 4) / ``fogc`` (n,), given per vertex, or None for the current
    values)."""
    sum_unlit = not key[0] and key[KEY_SEPARATE_SPECULAR]
    from_coord = key[KEY_FOG] == FOG_FROM_COORD
    if not (sum_unlit or from_coord):
        return col
    out = np.empty((len(col), 8), np.float32)
    out[:, :4] = col
    out[:, 4:7] = ctx.current_secondary_color[:3] if sec is None else sec[:, :3]
    out[:, 7] = ctx.current_fog_coord if fogc is None else fogc
    return out


def shade(ctx, pos, nrm, col, mat_index, mats, color_varies=False, prims=(), tex=None, segments=None,
          sec=None, fogc=None):
    """Run the vertex stage. Returns clip, win, clipmask, attr (n,8 or 16), vp scale/trans, planes,
    two-sidedness, the raster state and the texture coordinates (n,4) before the texture
    matrix: ``tex`` (the vertex coordinates, None for the current ones) or, with texgen,
    the generated ones.  ``prims``: the draw's (mode, first, count).
    ``segments``: None, or [(first, end, modelview Matrix)] covering the vertices in order:
    the draws of several objects buffered together (api/begin_end.py), each under the
    modelview it was given with; their vertices are shaded as their own draws would be."""
    n = len(pos)
    if segments is None:
        key, kern, lights, invt, nscale, lm_amb, mvp, mv, planes, scale, trans, rs = \
            _derived_state(ctx, mats, color_varies)
        groups = [(key, kern, 0, n, _one_segment(n), (lights, mvp, mv, invt, nscale))]
    else:
        setup, planes, scale, trans, mode, lm_amb, rs = _base_state(ctx, color_varies)
        groups = _segment_groups(ctx, setup, mode, mats, mat_index, segments)
        key, kern = groups[0][:2]
    if not kern.overloads and compile_ahead.enabled() and any(_kind(p[0]) == 2 for p in prims) \
            and not compile_ahead.on_disk(kern):
        # the vertex kernel is about to be compiled: the triangle kernels can be compiled
        # meanwhile, in another process (pipeline/compile_ahead.py)
        compile_ahead.start(_fragment_raster_state(ctx, rs, color_varies, sec))
    col = vertex_colors(ctx, key, col, sec, fogc)
    if key[-1] == EXACT:
        pos, nrm, col, mats = (np.asarray(a, np.float64) for a in (pos, nrm, col, mats))
    clip_pos = np.empty((n, 4), np.float32)
    win = np.empty((n, 4), np.float32)
    mask = np.empty(n, np.int32)
    two = key[3]
    attr = np.empty((n, 16 if two else 8), np.float32)
    front = attr[:, :8]
    back = attr[:, 8:] if two else front
    gen = bool(key[KEY_TEXGEN])
    tex_in = tex_out = _NO_TEX         # (not read or written unless the kernel generates)
    gen_planes = _NO_GEN_PLANES
    if gen:
        dtype = np.float64 if key[-1] == EXACT else np.float32
        gen_planes = ctx.texgen.planes     # (api/texgen.py)
        tex_in = _current_texcoords(ctx, n) if tex is None else tex
        if len(key[KEY_TEXGEN]) > 4:
            # further units generate too (a multi-unit draw): their planes and coordinates
            # after the lead's, four columns each (out_tex likewise: extra_coords reads them)
            from ..api.multitexture import gen_inputs
            more_planes, more_tex = gen_inputs(ctx, n)
            gen_planes = np.vstack([gen_planes] + more_planes)
            tex_in = np.hstack([tex_in] + more_tex)
        gen_planes = np.asarray(gen_planes, dtype)
        tex_in = np.ascontiguousarray(tex_in, dtype)
        tex = tex_out = np.empty((n, len(key[KEY_TEXGEN])), np.float32)
    inputs = (pos, nrm, col, tex_in, mat_index, mats, lm_amb)
    for group in groups:
        _run_kernel(*group, inputs, (planes, gen_planes, scale, trans), (clip_pos, win, mask, front, back, tex_out))
    psize = None
    if rs.point_attenuation is not None and any(
            _kind(p[0]) == 0 or (_kind(p[0]) == 2 and C.GL_POINT in ctx.polygon_mode) for p in prims):
        # per-vertex point sizes (GL 1.4 3.3), only for points with a distance attenuation
        # (GL_POINTS, or polygons drawn as points: the vertex program writes the size of
        # every vertex, ffvertex_prog.c build_pointsize)
        psize = np.empty(n, np.float32)
        for _, _, lo, hi, seg_start, records in groups:
            point_sizes(pos, seg_start, records[2], rs.point_attenuation, psize, lo, hi)
    return clip_pos, win, mask, attr, scale, trans, planes, two, rs, tex, psize


def _one_segment(n):
    """seg_start of a draw in one segment."""
    s = _ONE_SEGMENT.get(n)
    if s is None:
        if len(_ONE_SEGMENT) > 256:
            _ONE_SEGMENT.clear()
        s = _ONE_SEGMENT[n] = np.array([0, n], np.int64)
    return s


def _segment_groups(ctx, setup, mode, mats, mat_index, segments):
    """Consecutive segments whose vertex kernels are the same one shade in one call:
    [(key, kernel, first, end, seg_start, (lights, mvp, mv, invt, nscale))].  A
    segment's key and light records come from its modelview and from the materials its
    own vertices use (whether it has per-vertex materials, which lights have a specular
    term), as its own draw's would; all segments' are computed in one Numba call
    (vertex.segment_records), a segment with several materials on its own."""
    if mode == EXACT or len(segments) < SEGMENT_BATCH_MIN:
        return _segment_groups_one_by_one(ctx, setup, mode, mats, mat_index, segments)
    normals, need_eye, params, normal, cm_mask, two_side, key_head, key_mid, key_tail = setup
    count = len(segments)
    bounds = np.array([first for first, _, _ in segments] + [segments[-1][1]], np.int64)
    mvs = np.stack([m.m for _, _, m in segments])
    mv_types = np.array([-1 if m._type is None else m._type for _, _, m in segments], np.int64)
    mv_flags = np.array([m.flags for _, _, m in segments], np.int64)
    mv_dirty = np.array([m._dirty_flags for _, _, m in segments], np.bool_)
    seg_mat = np.zeros(count, np.int64) if len(mats) == 1 else segment_material(mat_index, bounds)
    n_lights = 0 if params is None else len(params)
    lights = np.zeros((count, max(n_lights, 1), 32), np.float32)
    invt = np.empty((count, 16), np.float32)
    mvp = np.empty((count, 16), np.float32)
    nscale = np.empty(count, np.float32)
    code = np.empty(count, np.int64)
    proj = ctx.projection
    proj.type                   # (its flags are exact only after analysis)
    segment_records(mvs, mv_types, mv_flags, mv_dirty, proj.m, proj.flags,
                    _NO_PARAMS if params is None else params, -1 if need_eye is None else int(need_eye),
                    bool(normals), normal, mats, seg_mat, two_side, bool(cm_mask & CM_SPECULAR),
                    lights, invt, nscale, mvp, code)
    for k in np.flatnonzero(seg_mat < 0):      # a glMaterial inside this segment's Begin/End
        first, end, modelview = segments[k]
        seg_mats = mats[np.unique(mat_index[first:end])]
        key, lights[k], invt[k], nscale[k], mvp[k], _ = _modelview_records(ctx, setup, mode, seg_mats, modelview)
        need, normal_mode, kinds = key[1], key[2], key[6]
        code[k] = (kinds << 3) | (normal_mode << 1) | int(need)
    groups = []
    runs = np.flatnonzero(code[1:] != code[:-1]) + 1
    for s0, s1 in zip([0, *runs.tolist()], [*runs.tolist(), count]):
        c = int(code[s0])
        kinds = c >> 3
        key = key_head + (bool(c & 1), (c >> 1) & 3) + key_mid + (kinds,) + key_tail + (mode,)
        groups.append((key, transform_kernel(key), int(bounds[s0]), int(bounds[s1]), bounds[s0:s1 + 1],
                       (lights[s0:s1], mvp[s0:s1], mvs[s0:s1], invt[s0:s1], nscale[s0:s1])))
    return groups


def _segment_groups_one_by_one(ctx, setup, mode, mats, mat_index, segments):
    """_segment_groups with each segment's records from Context.vertex_setup (the exact
    mode's float64 records, and a batch of fewer than SEGMENT_BATCH_MIN segments)."""
    groups = []
    run = []

    def close():
        key = run[0][0]
        first = run[0][1]
        bounds = np.array([r[1] for r in run] + [run[-1][2]], np.int64)
        records = tuple(np.stack([r[3][j] for r in run]) for j in range(4)) + (np.array([r[3][4] for r in run]),)
        groups.append((key, transform_kernel(key), first, run[-1][2], bounds, records))

    single = None
    if len(mats) > 1:
        bounds = np.array([first for first, _, _ in segments] + [segments[-1][1]], np.int64)
        single = segment_material(mat_index, bounds)
    for k, (first, end, modelview) in enumerate(segments):
        if single is None:
            seg_mats = mats
        elif single[k] >= 0:         # (the usual case: one material in the segment)
            seg_mats = mats[single[k]:single[k] + 1]
        else:
            seg_mats = mats[np.unique(mat_index[first:end])]
        key, lights, invt, nscale, mvp, mv = _modelview_records(ctx, setup, mode, seg_mats, modelview)
        if run and run[0][0] != key:
            close()
            run = []
        run.append((key, first, end, (lights, mvp, mv, invt, nscale)))
    close()
    return groups


class _Stream:
    """The shaded vertices of one draw; clipping appends new vertices to them.  ``attr``
    holds 8 columns per face (rgba, secondary rgb, fog coordinate) and, when textured,
    the texture coordinates s, t, q after them (clip.py copies only the colours of a
    flat-shaded polygon's provoking vertex)."""
    __slots__ = ("clip", "win", "mask", "attr", "two", "textured", "psize")

    def __init__(self, clip_pos, win, mask, attr, two, textured=False):
        self.clip, self.win, self.mask, self.attr, self.two = clip_pos, win, mask, attr, two
        self.textured = textured

    def colors(self):
        """(front, back or None): the rasteriser's per-vertex attributes of each face
        (``textured``: 0, or how many texture coordinates follow the colours: 3, 4 for a
        cube map)."""
        a = self.attr
        if self.textured:
            tex = a[:, -self.textured:]
            front = np.hstack([a[:, :8], tex])
            return front, (np.hstack([a[:, 8:16], tex]) if self.two else None)
        return (a[:, :8], a[:, 8:]) if self.two else (a, None)


def _current_texcoords(ctx, n):
    tex = np.empty((n, 4), np.float32)
    tex[:] = np.asarray(ctx.current_texcoord, np.float32)
    return tex


def texture_coords(ctx, tex, n, columns=(0, 1, 3), matrix=None):
    """The texture coordinates the rasteriser interpolates (s, t, q; ``columns`` picks
    others): the vertex texture coordinates (glTexCoord / the array, or generated; the
    current one when ``tex`` is None) through the texture matrix when it is not the
    identity (ffvertex_prog.c build_texture_transform: emit_transpose_matrix_transform_vec4,
    the MAD chain x*c0, + y*c1, + z*c2, + w*c3 of its columns, unfused, in float32)."""
    if tex is None:
        tex = _current_texcoords(ctx, n)
    m = ctx.stacks[C.GL_TEXTURE][-1] if matrix is None else matrix      # (``matrix``: another unit's)
    if m.type == TYPE_IDENTITY:
        return np.ascontiguousarray(tex[:, list(columns)], np.float32)
    c = m.m.reshape(4, 4)            # rows of the column-major array are the columns
    out = tex[:, 0:1] * c[0]
    for k in (1, 2, 3):
        out = tex[:, k:k + 1] * c[k] + out
    return np.ascontiguousarray(out[:, list(columns)], np.float32)


# Small reductions a draw needs, as Numba calls: on a 24-vertex cube a numpy expression
# costs more in call overhead than the work itself.
@njit(cache=True)
def any_set(mask, first, count):
    """Is any clip bit set among vertices first .. first + count - 1?"""
    for i in range(first, first + count):
        if mask[i] != 0:
            return True
    return False


@njit(cache=True)
def any_indexed(mask, indices):
    """Is any clip bit set among the vertices an index list uses?"""
    for i in range(indices.shape[0]):
        if mask[indices[i]] != 0:
            return True
    return False


@njit(cache=True)
def all_finite_xy(win):
    """Are all window x, y finite (no NaN or infinity)?"""
    for i in range(win.shape[0]):
        if not (np.isfinite(win[i, 0]) and np.isfinite(win[i, 1])):
            return False
    return True


@njit(cache=True)
def segment_material(mat_index, bounds):
    """Per segment (vertices bounds[k] .. bounds[k + 1] - 1): the material index all its
    vertices use, or -1 when they use several."""
    out = np.empty(bounds.shape[0] - 1, np.int64)
    for k in range(bounds.shape[0] - 1):
        m = mat_index[bounds[k]]
        for i in range(bounds[k] + 1, bounds[k + 1]):
            if mat_index[i] != m:
                m = -1
                break
        out[k] = m
    return out


def _kind(mode):
    return 0 if mode in POINT_MODES else (1 if mode in LINE_MODES else 2)


def draw(ctx, mode, pos, nrm, col, mat_index, mats, color_varies=False, indices=None, prims=None,
         cache=None, indexed=False, tex=None, segments=None, edgeflags=None, sec=None, fogc=None):
    """Draw from per-vertex arrays.

    ``indices`` (int32) for an indexed draw of ``mode``; ``prims`` a sequence of
    (mode, first, count) sub-primitives sharing the vertex arrays (a display list's
    vertex list): the vertices are shaded once for all of them, and each sub-primitive
    decides its own clipped/unclipped path as a separate draw would.  ``cache`` (a dict)
    keeps assembled index lists between replays.  ``indexed``: the vertices are drawn as
    an indexed draw, as Mesa's vbo_save compiles display lists (compile_vertex_list builds
    an index buffer), which splits quads as lp_setup_draw_elements does.  ``tex``: the
    vertex texture coordinates (n, 4), read only when texturing is on.  ``segments``:
    buffered draws of several objects, each with its own modelview (``shade``).
    ``edgeflags``: per-vertex edge flags (n,) bool, None for the current edge flag.
    ``sec`` (n, 4), ``fogc`` (n,): per-vertex secondary colours and fog coordinates (GL 1.4
    2.7), None for the current ones."""
    n = len(pos)
    ctx.flush_current()        # vbo_exec_vtx_flush copies the current attributes
    if n == 0:
        return
    if prims is None:
        prims = ((mode, 0, n),)
    clip_pos, win, mask, attr, scale, trans, planes, two, rs, tex, psize = shade(
        ctx, pos, nrm, col, mat_index, mats, color_varies, prims, tex, segments, sec, fogc)
    textured = rs.texture is not None
    if ctx.render_mode != C.GL_RENDER:
        # selection and feedback replace rasterisation after clipping (st_cb_feedback.c);
        # feedback reports s, t, r, q: through the texture matrix only for an enabled
        # unit (ffvertex_prog.c: texmat_enabled needs _EnabledCoordUnits), else as given
        if ctx.render_mode == C.GL_FEEDBACK:
            units = ctx.texture_units
            if textured and units is not None and units.active != 0:
                # (another unit's state in place: unit 0's coordinates all the same,
                # st_cb_feedback.c reads VARYING_SLOT_TEX0)
                from ..api.multitexture import feedback_coords
                tex4 = feedback_coords(ctx, n, tex, lambda t, m: texture_coords(ctx, t, n, (0, 1, 2, 3), m))
            else:
                tex4 = texture_coords(ctx, tex, n, (0, 1, 2, 3)) if textured else \
                    (_current_texcoords(ctx, n) if tex is None else np.asarray(tex, np.float32))
            attr = np.hstack([attr, tex4])
        # per-vertex edge flags do not reach feedback's draw module: measured on libosmesa6,
        # a GL_LINE / GL_POINT triangle with flags (set or not) given per vertex feeds back
        # no line or point and is no hit, as if every flag were false (filled faces are fed
        # back); the current flag alone is honoured
        eflags = _edge_flags(ctx, None if edgeflags is None else np.zeros(n, np.bool_), n)
        select.draw(ctx, _Stream(clip_pos, win, mask, attr, two), prims, indices, planes, scale, trans,
                    rs.flat, eflags)
        return
    if textured:
        # s, t, q, and r after them for a cube map (raster.A_TEX_R)
        multi = ctx.multi_draw is not None
        tc = texture_coords(ctx, tex, n, (0, 1, 3, 2) if rs.texture.ncoords == 4 or multi else (0, 1, 3))
        if rs.texture.one_d:
            tc[:, 1] = 0.0       # a 1D texture is sampled at t = 0 (api/texture.py)
        if multi:
            # several units: slot 0's s, t, q, r, the slots from the antialiasing quad's
            # to the offset (A_TEX_R + 1 .. A_ZOFF), then the further units' s, t, q, r
            # (raster.A_UNITS; api/multitexture.py)
            from ..api.multitexture import extra_coords
            more = extra_coords(ctx, n, lambda t, k, m: texture_coords(ctx, t, k, (0, 1, 3, 2), matrix=m), tex)
            tc = np.hstack([tc, np.zeros((n, raster.A_UNITS - raster.A_TEX_R - 1), np.float32)] + more)
        attr = np.hstack([attr, tc])
        textured = rs.texture.ncoords
    s = _Stream(clip_pos, win, mask, attr, two, textured)
    s.psize = psize
    rs = _fragment_raster_state(ctx, rs, color_varies, sec)
    eflags = _edge_flags(ctx, edgeflags, n)
    # consecutive sub-primitives of one kind (points, lines, triangles) go to the rasteriser
    # together, in order
    k = 0
    while k < len(prims):
        j = k
        while j + 1 < len(prims) and _kind(prims[j + 1][0]) == _kind(prims[k][0]):
            j += 1
        _draw_group(ctx, rs, s, prims[k:j + 1], indices, planes, scale, trans, cache, indexed, eflags)
        k = j + 1


def _edge_flags(ctx, edgeflags, n):
    """The vertices' edge flags where they matter, else None (no edge-flag work): only a
    polygon mode other than GL_FILL reads them (GL 1.5 spec 3.5.4), and a flag that is
    true everywhere changes nothing.  Without per-vertex flags every vertex has the
    current one.  (Mesa, st_update_edgeflags: with a false current flag and no per-vertex
    flags it culls the polygons; measured on libosmesa6, the faces of a GL_FILL side are
    still filled then, which is the same as every vertex's flag being false.)  Mesa's
    draw module applies the flags to every triangle it decomposes, so strips and fans
    take them as well (checked on libosmesa6: a fan with flags 1,0,1,0 draws its interior
    edge 0-2, against GL 1.5 spec 2.6.2 which ignores them there)."""
    if ctx.polygon_mode[0] == C.GL_FILL and ctx.polygon_mode[1] == C.GL_FILL:
        return None
    if edgeflags is None:
        return None if ctx.current_edge_flag else np.zeros(n, np.bool_)
    return edgeflags


def _clip_params(planes, scale, trans):
    """The clipper works in C float whatever the arithmetic mode (draw_pipe_clip.c)."""
    return (np.asarray(planes, np.float32), np.asarray(scale, np.float32), np.asarray(trans, np.float32))


def _fragment_raster_state(ctx, rs, color_varies, sec=None):
    """The raster state the draw's fragments are shaded with (``sec``: the per-vertex
    secondary colours or None; summed ones are interpolated, and the primary colour then
    too, where llvmpipe reads a constant one: the interpolated constant gave the same
    pixels in conformance/scenes/secondary_color.py seccolor_sum_constant_primary)."""
    if not ctx.lighting and not color_varies and not (sec is not None and rs.separate_specular) and not rs.flat:
        # ff_fragment_shader.cpp filter_fp_input_mask: with lighting off and no per-vertex
        # colour the fragment shader reads the current colour as a constant, so nothing is
        # interpolated (the quad split still follows the shade model)
        return _constant_color_state(rs)
    return rs


_constant_states = {}


def _constant_color_state(rs):
    """``rs`` with constant colour interpolation; the assembly keeps reading rs.flat."""
    key = id(rs)
    hit = _constant_states.get(key)
    if hit is None or hit[0] is not rs:
        if len(_constant_states) > 64:
            _constant_states.clear()
        hit = _constant_states[key] = (rs, dataclasses.replace(rs, flat=True, assemble_flat=rs.flat))
    return hit[1]


_OFFSET_CAPS = {C.GL_FILL: C.GL_POLYGON_OFFSET_FILL, C.GL_LINE: C.GL_POLYGON_OFFSET_LINE,
                C.GL_POINT: C.GL_POLYGON_OFFSET_POINT}


def _draw_offset(ctx):
    """Does the draw module's offset stage run (draw_pipe_validate.c: the draw module's
    rasterizer state keeps the offset enables only when llvmpipe hands it the pipeline,
    Context.draw_offsets)?"""
    return ctx.draw_offsets() and any(ctx.caps.get(cap) for cap in _OFFSET_CAPS.values())


def _draw_stages(ctx):
    """Do triangles go through the draw module's stages (draw_pipe_validate.c
    draw_need_pipeline): a polygon mode other than GL_FILL, the draw module's polygon
    offset, or polygon stipple (the pstipple stage, which llvmpipe installs:
    lp_context.c draw_install_pstipple_stage)?"""
    return (tuple(ctx.polygon_mode) != (C.GL_FILL, C.GL_FILL) or _draw_offset(ctx)
            or bool(ctx.caps.get(C.GL_POLYGON_STIPPLE)))


def _pipeline_flags(ctx, s, group, indices):
    """draw_pt_fetch_shade_pipeline_llvm.c: a draw takes the pipeline path when any of its
    vertices is clipped, or (triangles) when they go through the draw module's stages."""
    unfilled = _kind(group[0][0]) == 2 and _draw_stages(ctx)
    if indices is not None:
        # (the index pass only when some vertex is clipped at all: the vertices are fewer)
        return ((any_set(s.mask, 0, len(s.mask)) and any_indexed(s.mask, indices)) or unfilled,)
    if unfilled:
        return (True,) * len(group)
    if len(group) == 1:
        mode, first, count = group[0]
        return (any_set(s.mask, first, count),)
    starts = np.fromiter((first for _, first, _ in group), np.int64, len(group))
    clipped = np.logical_or.reduceat(s.mask != 0, starts)   # every primitive has vertices
    return tuple(clipped.tolist())


@functools.lru_cache(maxsize=4096)
def _triangles(mode, first, count, flat, pipeline, indexed):
    """assemble.triangles for one primitive starting at vertex ``first``, remembered:
    strips and quads of one size recur (read-only: callers take copies)."""
    t, e = assemble.triangles(mode, count, flat, pipeline, indexed)
    t += np.int32(first)
    t.flags.writeable = False
    e.flags.writeable = False
    return t, e


def _coalesced(group, flags):
    """(group, flags) with each sub-primitive that continues the one before it
    (assemble.continues) on the same clipping path joined to it: the same triangles in the
    same order as assembling each, without a Python step per object -- 200 buffered cubes
    are 200 sub-primitives (Context.close_segment)."""
    out, out_flags = [], []
    for (mode, first, count), pipeline in zip(group, flags):
        if out and out_flags[-1] == pipeline and assemble.continues(out[-1], mode, first):
            m, f, c = out[-1]
            out[-1] = (m, f, c + count)
            continue
        out.append((mode, first, count))
        out_flags.append(pipeline)
    return out, out_flags


def _assemble(group, indices, flat, flags, cache, indexed=False):
    key = (group[0][1], flat, flags)      # groups of one primitive are told apart by their start
    if cache is not None and key in cache:
        return cache[key]
    parts, edges = [], []
    if indices is None and len(group) > 1:
        group, flags = _coalesced(group, flags)
    for (mode, first, count), pipeline in zip(group, flags):
        kind = _kind(mode)
        if kind == 0:
            p = np.arange(first, first + count, dtype=np.int32) if indices is None else indices
        elif kind == 1:
            idx = np.arange(first, first + count, dtype=np.int32) if indices is None else indices
            p = idx[assemble.lines(mode, len(idx))]
        else:
            if indices is None:
                p, e = _triangles(mode, first, count, flat, pipeline, indexed)
                p = p.copy()     # (writable, as Numba expects)
            else:
                p, e = assemble.index_triangles(mode, indices, flat, pipeline)
            edges.append(e)
        parts.append(p)
    if len(parts) == 1:
        out = (parts[0], edges[0].copy() if edges else None)   # writable, as Numba expects
    else:
        out = (np.concatenate(parts), np.concatenate(edges) if edges else None)
    if cache is not None:
        cache[key] = out
    return out


def _line_resets(group, indices):
    """Which assembled segments restart the line stipple counter (draw_decompose_tmp.h):
    every GL_LINES segment, the first of each strip or loop."""
    parts = []
    for mode, first, count in group:
        m = len(assemble.lines(mode, count if indices is None else len(indices)))
        r = np.zeros(m, np.bool_)
        if mode == C.GL_LINES:
            r[:] = True
        elif m:
            r[0] = True
        parts.append(r)
    return np.concatenate(parts) if len(parts) > 1 else parts[0]


def _draw_group(ctx, rs, s, group, indices, planes, scale, trans, cache, indexed=False, eflags=None):
    fb = ctx.fb
    kind = _kind(group[0][0])
    flags = _pipeline_flags(ctx, s, group, indices)
    prims, edges = _assemble(group, indices, rs.assemble_flat, flags, cache, indexed)
    if kind == 0:
        pts = prims
        if any_set(s.mask, 0, len(s.mask)) or not all_finite_xy(s.win):
            pts = prims[(s.mask[prims] == 0) & np.isfinite(s.win[prims, :2]).all(axis=1)]   # clip_point
        f, b = s.colors()
        raster.draw_points(fb, rs, s.win, f, b, pts, s.psize)
        return
    if kind == 1:
        segs = prims
        stippled = ctx.caps.get(C.GL_LINE_STIPPLE, False)
        resets = _line_resets(group, indices) if stippled else None
        if any(flags):
            segs, s.clip, s.attr, s.win, src = clip.clip_lines(segs, s.mask, s.clip, s.attr, s.win,
                                                                *_clip_params(planes, scale, trans), rs.flat,
                                                                16 if s.two else 8)
            if stippled:
                resets = resets[src]
        if stippled:       # draw_pipe_stipple.c runs after the clipper, on window positions
            segs, s.win, s.attr, ctx.line_stipple_counter = stipple.stipple_lines(
                segs, resets, s.win, s.attr, 16 if s.two else 8, ctx.line_stipple[1], ctx.line_stipple[0],
                bool(rs.flat), ctx.line_stipple_counter, rs.line_smooth)
        if not all_finite_xy(s.win):
            segs = segs[np.isfinite(s.win[:, :2]).all(axis=1)[segs].all(axis=1)]
        f, b = s.colors()
        raster.draw_lines(fb, rs, s.win, f, b, segs)
        return
    tris = prims
    if eflags is not None:
        # an edge is drawn where its first vertex's flag is set (draw_pipe_unfilled.c);
        # masking the edge bits before the clipper gives what the clipper's per-vertex
        # flags give (clip.clip_triangles: a new vertex coming back in takes the flag of
        # the edge it lies on, one on a user plane starts an edge that is drawn)
        edges = clip.drawn_edges(edges, tris, eflags)
    if any(flags):
        # the clipper passes unclipped triangles through untouched, so one call serves all;
        # a point size rides along as a last attribute: a new vertex interpolates it
        # (draw_pipe_clip.c interp: every vertex output)
        attr = s.attr if s.psize is None else np.hstack([s.attr, s.psize[:, None]])
        tris, edges, s.clip, attr, s.win, vflag = clip.clip_triangles(tris, edges, s.mask, s.clip, attr,
                                                                       s.win, *_clip_params(planes, scale, trans), rs.flat,
                                                                       16 if s.two else 8)
        s.attr, s.psize = (attr, None) if s.psize is None else (attr[:, :-1], np.ascontiguousarray(attr[:, -1]))
        edges = clip.drawn_edges(edges, tris, vflag)
        s.mask = np.concatenate([s.mask, np.zeros(len(s.win) - len(s.mask), np.int32)])
    win = s.win
    if not all_finite_xy(win):
        finite = np.isfinite(win[:, :2]).all(axis=1)
        keep = finite[tris].all(axis=1)       # a NaN or infinite window position draws nothing
        tris, edges = tris[keep], edges[keep]
    f, b = s.colors()
    if not _draw_stages(ctx):
        raster.draw_triangles(fb, rs, win, f, b, tris)
        return
    # (with polygon stipple, llvmpipe leaves two-sided colours, and culling too, to the draw
    # module's float determinant: lp_state_rasterizer.c need_pipeline)
    _draw_unfilled(ctx, rs, fb, win, f, b, tris, edges, s.psize)


def _offset_stage(ctx, win, col, tris, det, keep, front):
    """draw_pipe_offset.c after the cull stage: each triangle's vertices get their own
    copies, moved in z by the triangle's offset (float32: the edge cross product over det,
    the larger slope times the factor, plus units * mrd * 2), clamped to [0, 1] (a NaN, the
    offset of a zero-area triangle, to 0).  Whether
    the draw is offset at all is decided by the polygon mode of its first triangle
    (offset_first_tri) and that mode's GL_POLYGON_OFFSET_* enable."""
    first = np.nonzero(keep)[0]
    if not len(first):
        return win, col, tris
    mode = ctx.polygon_mode[0] if front[first[0]] else ctx.polygon_mode[1]
    if not ctx.caps.get(_OFFSET_CAPS[mode]):
        return win, col, tris
    f32 = np.float32
    win = win[tris.ravel()]            # dup_vert: the offset is the triangle's own
    col = col[tris.ravel()]
    tris = np.arange(len(win), dtype=np.int32).reshape(-1, 3)
    v0, v1, v2 = win[0::3], win[1::3], win[2::3]
    e = v0[:, :3] - v2[:, :3]
    g = v1[:, :3] - v2[:, :3]
    a = e[:, 1] * g[:, 2] - e[:, 2] * g[:, 1]
    b = e[:, 2] * g[:, 0] - e[:, 0] * g[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        inv_det = f32(1.0) / det.astype(f32)
        dzdx, dzdy = np.abs(a * inv_det), np.abs(b * inv_det)
        factor, units = ctx.polygon_offset
        zoff = raster.offset_units(units, ctx.fb.depth_bits) + np.where(dzdx > dzdy, dzdx, dzdy) * f32(factor)
        z = win[:, 2] + np.repeat(zoff, 3)
    win[:, 2] = np.where(z >= 0, np.where(z <= 1, z, f32(1)), f32(0))     # SATURATE (NaN -> 0)
    return win, col, tris


def _draw_unfilled(ctx, rs, fb, win, f, b, tris, edges, psize=None):
    """draw_pipe_unfilled.c after draw_pipe_cull.c / draw_pipe_twoside.c (float determinant).
    ``psize``: the vertices' attenuated point sizes, for the GL_POINT faces' points (they
    follow the vertices through the stages as a last colour column)."""
    if psize is not None:
        f = np.hstack([f, psize[:, None]])
        b = None if b is None else np.hstack([b, psize[:, None]])
    det = assemble.facing_det(win, tris)
    ccw = det < 0
    front = ccw == rs.front_ccw
    # zero-area triangles are outlined too (checked on libosmesa6: a triangle with two equal
    # vertices draws its points and edges in GL_POINT / GL_LINE mode); culling drops them
    keep = det != 0 if (rs.cull_front or rs.cull_back) else np.ones(len(det), np.bool_)
    keep &= ~((front & rs.cull_front) | (~front & rs.cull_back))
    col = f
    if b is not None:
        # twoside stage: back-facing triangles take the back colours
        col = f.copy()
        # vertices shared by front and back triangles need their own copies
        tris = tris.copy()
        extra = []
        base = len(col)
        remap = {}
        for k in np.nonzero(keep & ~front)[0]:
            for j in range(3):
                v = int(tris[k, j])
                if v not in remap:
                    remap[v] = base + len(extra)
                    extra.append(v)
                tris[k, j] = remap[v]
        if extra:
            extra = np.array(extra, np.int64)
            col = np.vstack([col, b[extra]])
            win = np.vstack([win, win[extra]])
    if _draw_offset(ctx):
        win, col, tris = _offset_stage(ctx, win, col, tris, det, keep, front)
    if psize is not None:
        col, psize = np.ascontiguousarray(col[:, :-1]), np.ascontiguousarray(col[:, -1])
    front_mode, back_mode = ctx.polygon_mode
    if front_mode == C.GL_FILL and back_mode == C.GL_FILL:    # (stipple or offset only): one draw
        raster.draw_triangles(fb, rs, win, col, None, tris[keep])
        return
    if rs.flat:
        # draw_pipe_flatshade.c runs before the unfilled stage: every vertex of a triangle
        # takes the provoking vertex's colours (tris[:, 2]), so its outline and points are
        # of one colour (measured on libosmesa6: a flat red-green-blue triangle in GL_LINE
        # mode is all blue); each triangle gets its own vertices for that
        col = col[np.repeat(tris[:, 2], 3)]
        psize = None if psize is None else psize[tris.ravel()]     # (each vertex its own size)
        win = win[tris.ravel()]
        tris = np.arange(3 * len(tris), dtype=np.int32).reshape(-1, 3)
    rs_lines = dataclasses.replace(rs, cull_front=False, cull_back=False, two_side=False)
    segs, pts, resets = [], [], []
    reset = False     # the next outline segment restarts the line stipple counter
    for k in np.nonzero(keep)[0]:
        pm = front_mode if front[k] else back_mode
        v0, v1, v2 = (int(x) for x in tris[k])
        e = int(edges[k])
        if pm == C.GL_FILL:
            raster.draw_triangles(fb, rs, win, col, None, tris[k:k + 1])
            reset = True       # draw_pipe_stipple.c stipple_reset_tri
            continue
        reset |= bool(e & assemble.RESET_STIPPLE)
        order = ((4, v2, v0), (1, v0, v1), (2, v1, v2))   # draw_pipe_unfilled.c: edges 2, 0, 1
        for bit, a, c in order:
            if e & bit:
                if pm == C.GL_LINE:
                    segs.append((a, c))
                    resets.append(reset)
                    reset = False
                else:
                    pts.append(a)
                    reset = True   # stipple_reset_point
    if segs:
        segs = np.array(segs, np.int32).reshape(-1, 2)
        if ctx.caps.get(C.GL_LINE_STIPPLE, False):
            segs, win, col, ctx.line_stipple_counter = stipple.stipple_lines(
                segs, np.array(resets, np.bool_), np.ascontiguousarray(win, np.float32),
                np.ascontiguousarray(col, np.float32), 8, ctx.line_stipple[1], ctx.line_stipple[0],
                bool(rs.flat), ctx.line_stipple_counter, rs.line_smooth)
        raster.draw_lines(fb, rs_lines, win, col, None, segs)
    if pts:
        raster.draw_points(fb, rs_lines, win, col, None, np.array(pts, np.int32), psize)
