"""The GL context: plain data, as the GL specification's state tables list it.

One context is current at a time (``make_current``).  API entry points change this
state; ``pipeline/draw.py`` reads it when a batch is drawn.  Derived state that Mesa
computes on the CPU (light positions in eye or object space, half vectors, the normal
scale, the MVP product) is computed here, in float32 with Mesa's order (reference 2.2).
"""
import math

import numpy as np

from . import constants as C
from .framebuffer import Framebuffer
from .matrix import Matrix, cosf, multiply, sqrtf
from .pipeline import vertex as V
from .pipeline.raster_state import RasterState

f32 = np.float32
MAX_LIGHTS = 8
MAX_CLIP_PLANES = 8           # Mesa's MAX_CLIP_PLANES
MAX_MODELVIEW_STACK_DEPTH = 32
MAX_PROJECTION_STACK_DEPTH = 32
MAX_TEXTURE_STACK_DEPTH = 10

_current = None


def current():
    return _current


def _normalize3s(x, y, z):
    """NORMALIZE_3FV (macros.h) on three float32 scalars: len = x*x+y*y+z*z; if len:
    v *= 1/sqrtf(len)."""
    ln = x * x + y * y + z * z
    if ln != 0.0:
        ln = f32(1.0) / sqrtf(ln)
        return x * ln, y * ln, z * ln
    return x, y, z


def _normalize3(v):
    """``_normalize3s`` on the first three entries of a copy of ``v`` (float32)."""
    v = np.asarray(v, np.float32).copy()
    v[:3] = _normalize3s(v[0], v[1], v[2])
    return v


_NO_PLANES = np.zeros((0, 4), np.float32)
# buffered draw segments (close_segment) before the buffer is drawn anyway
MAX_SEGMENTS = 1024
_NO_LIGHTS = np.zeros((1, 32), np.float32)    # the kernel's light table with no light enabled
_IDENTITY16 = np.eye(4, dtype=np.float32).reshape(16)   # the normal matrix an unlit draw passes (unread)
_raster_states = {}   # RasterState by the GL state it is made of (Context.raster_state)


class Light:
    def __init__(self, index):
        one = index == 0
        self.ambient = np.array([0, 0, 0, 1], f32)
        self.diffuse = np.array([1, 1, 1, 1] if one else [0, 0, 0, 1], f32)
        self.specular = np.array([1, 1, 1, 1] if one else [0, 0, 0, 1], f32)
        self.eye_position = np.array([0, 0, 1, 0], f32)
        self.spot_direction = np.array([0, 0, -1], f32)   # eye space
        self.spot_exponent = f32(0.0)
        self.spot_cutoff = f32(180.0)
        self.attenuation = np.array([1, 0, 0], f32)       # constant, linear, quadratic
        self.enabled = False

    def __setattr__(self, name, value):
        object.__setattr__(self, name, value)
        if name != "_packed":
            object.__setattr__(self, "_packed", None)    # (the arrays are replaced, never written)

    def packed(self):
        """The light's state as vertex.light_records() reads it (float32[LIGHT_PARAMS]),
        kept until an attribute is set; _CosCutoff = cosf(SpotCutoff * M_PI / 180.0), the
        argument in double, clamped at 0."""
        p = self._packed
        if p is None:
            p = np.zeros(V.LIGHT_PARAMS, f32)
            p[V.P_POS:V.P_POS + 4] = self.eye_position
            p[V.P_SPOTDIR:V.P_SPOTDIR + 3] = self.spot_direction
            p[V.P_CUTOFF] = self.spot_cutoff
            p[V.P_SPOTEXP] = self.spot_exponent
            p[V.P_ATTEN:V.P_ATTEN + 3] = self.attenuation
            p[V.P_AMB:V.P_AMB + 4] = self.ambient
            p[V.P_DIF:V.P_DIF + 4] = self.diffuse
            p[V.P_SPEC:V.P_SPEC + 4] = self.specular
            p[V.P_COSCUT] = max(cosf(float(self.spot_cutoff) * math.pi / 180.0), f32(0.0))
            object.__setattr__(self, "_packed", p)
        return p

    def copy(self):
        c = Light.__new__(Light)
        c.__dict__ = {k: (v.copy() if isinstance(v, np.ndarray) else v) for k, v in self.__dict__.items()}
        return c


def default_material():
    """float32 (2 faces, 5 attributes, 4): ambient, diffuse, specular, emission, shininess."""
    m = np.zeros((2, 5, 4), f32)
    m[:, V.M_AMB] = (0.2, 0.2, 0.2, 1.0)
    m[:, V.M_DIF] = (0.8, 0.8, 0.8, 1.0)
    m[:, V.M_SPEC] = (0.0, 0.0, 0.0, 1.0)
    m[:, V.M_EMIS] = (0.0, 0.0, 0.0, 1.0)
    return m


class Context:
    """An offscreen RGBA8 + 24-bit depth + 8-bit stencil GL context (OSMesa's default
    visual), made current on creation; ``stencil_bits=0``: no stencil buffer (the test
    then always passes and nothing writes stencil values, GL 1.5 4.1.5); ``accum_bits``
    16 gives it an accumulation buffer (api/accum.py), as GLUT_ACCUM does;
    ``double_buffered``: a back and a front colour buffer, as GLUT_DOUBLE gives (OSMesa's
    is single-buffered: GL_DOUBLEBUFFER false, GL_BACK then names the front buffer);
    ``depth_bits`` 32: a Z32 depth buffer, as a GLUT window without GLUT_STENCIL has on
    Mesa's GLX, 0: none; ``alpha_bits`` 0: a colour buffer without alpha, as a GLUT window
    without GLUT_ALPHA has there (framebuffer.py)."""

    def __init__(self, width=256, height=256, mode="mesa", stencil_bits=8, accum_bits=0,
                 double_buffered=False, depth_bits=24, alpha_bits=8):
        if mode not in ("mesa", "exact", "fast"):
            raise ValueError("mode must be 'mesa', 'exact' or 'fast'")
        self.mode = mode
        self.width, self.height = int(width), int(height)
        self.fb = Framebuffer(self.width, self.height, stencil_bits, double_buffered, depth_bits, alpha_bits)
        # glDrawBuffer / glReadBuffer (GL 1.5 4.2.1, 4.3.2): GL_BACK in a double-buffered
        # context, GL_FRONT in a single-buffered one (Mesa's _mesa_initialize_window_framebuffer)
        initial = C.GL_BACK if double_buffered else C.GL_FRONT
        self._draw_buffer = self._read_buffer = initial
        self.accum_bits = 16 if accum_bits else 0          # Mesa's RGBA16_SNORM accumulation buffer
        self.accum_clear_color = (0.0, 0.0, 0.0, 0.0)      # glClearAccum
        self.error = C.GL_NO_ERROR
        # transform state (spec 2.11)
        self.matrix_mode = C.GL_MODELVIEW
        self.stacks = {C.GL_MODELVIEW: [Matrix()], C.GL_PROJECTION: [Matrix()], C.GL_TEXTURE: [Matrix()]}
        self.stack_depth_max = {C.GL_MODELVIEW: MAX_MODELVIEW_STACK_DEPTH,
                                C.GL_PROJECTION: MAX_PROJECTION_STACK_DEPTH,
                                C.GL_TEXTURE: MAX_TEXTURE_STACK_DEPTH}
        self.viewport = (0, 0, self.width, self.height)
        self.depth_range = (0.0, 1.0)
        self.normalize = False
        self.rescale_normal = False
        self.clip_planes = np.zeros((MAX_CLIP_PLANES, 4), np.float64)  # eye space, GLdouble as given
        self.clip_plane_enabled = [False] * MAX_CLIP_PLANES
        # current vertex attributes (spec 2.7)
        self.current_color = (1.0, 1.0, 1.0, 1.0)
        self.current_normal = (0.0, 0.0, 1.0)
        self.current_texcoord = (0.0, 0.0, 0.0, 1.0)
        # the texture units other than 0, once glActiveTexture / glClientActiveTexture /
        # glMultiTexCoord addressed one (api/multitexture.py Units); None before
        self.texture_units = None
        self.multi_draw = None     # during a draw with several units: (MultiStage, their coordinates)
        self.current_edge_flag = True      # spec 2.6.2 (GL_EDGE_FLAG)
        # GL 1.4 2.7: the secondary colour (alpha 1, not summed) and the fog coordinate
        self.current_secondary_color = (0.0, 0.0, 0.0, 1.0)
        self.current_fog_coord = 0.0
        # colour-index state an RGBA context keeps (api/color_index.py): GL_CURRENT_INDEX,
        # GL_INDEX_WRITEMASK, GL_INDEX_CLEAR_VALUE
        self.current_index = 1.0
        self.index_mask = -1
        self.clear_index = 0.0
        # GL 1.3 glSampleCoverage (no multisample buffer here, as on llvmpipe: state only)
        self.sample_coverage = (1.0, False)
        # lighting (spec 2.14)
        self.lighting = False
        self.lights = [Light(i) for i in range(MAX_LIGHTS)]
        self.material = default_material()
        self.light_model_ambient = np.array([0.2, 0.2, 0.2, 1.0], f32)
        self.light_model_local_viewer = False
        self.light_model_two_side = False
        self.light_model_color_control = C.GL_SINGLE_COLOR
        self.color_material = False
        self.color_material_face = C.GL_FRONT_AND_BACK
        self.color_material_mode = C.GL_AMBIENT_AND_DIFFUSE
        self.shade_model = C.GL_SMOOTH
        # rasterisation (spec 3)
        self.point_size = 1.0
        self.line_width = 1.0
        self.line_stipple = (1, 0xFFFF)     # glLineStipple (repeat factor, pattern)
        self.line_stipple_counter = 0       # draw_pipe_stipple.c's counter, kept between draws
        self.cull_face = False
        self.cull_face_mode = C.GL_BACK
        self.front_face = C.GL_CCW
        self.polygon_mode = [C.GL_FILL, C.GL_FILL]  # front, back
        # glPolygonStipple (spec 3.5.2): 32 rows of 32 bits, row i for window y mod 32 = i
        # (counted from the bottom), bit 31 for x mod 32 = 0; initially all ones
        self.polygon_stipple = (0xFFFFFFFF,) * 32
        self._stipple_rows = None
        self.sample_queries = None   # the active occlusion queries (api/occlusion.py), or None
        self.primitive_query = None  # the active GL_PRIMITIVES_GENERATED query, or None
        self.caps = {}   # other glEnable-able capabilities that have no effect yet
        # per-fragment operations (spec 4.1)
        self.scissor_test = False
        self.scissor_box = (0, 0, self.width, self.height)
        self.alpha_test = False
        self.alpha_func = C.GL_ALWAYS
        self.alpha_ref = 0.0
        self.depth_test = False
        self.depth_func = C.GL_LESS
        self.depth_mask = True
        self.blend = False
        self.blend_src = C.GL_ONE
        self.blend_dst = C.GL_ZERO
        # GL 1.4 4.1.8: separate alpha factors (blend_src / blend_dst are the rgb ones), the
        # equations and the constant colour (clamped to [0, 1] when set, as GL 1.4 says)
        self.blend_src_alpha = C.GL_ONE
        self.blend_dst_alpha = C.GL_ZERO
        self.blend_equation_rgb = C.GL_FUNC_ADD
        self.blend_equation_alpha = C.GL_FUNC_ADD
        self.blend_color = (0.0, 0.0, 0.0, 0.0)
        # glPointParameter (GL 1.4 3.3; GL_POINT_SPRITE_COORD_ORIGIN is GL 2.0's)
        self.point_size_min = 0.0
        self.point_size_max = 255.0        # (Mesa: the implementation's maximum, as queried)
        self.point_fade_threshold = 1.0
        self.point_attenuation = (1.0, 0.0, 0.0)
        self.point_sprite_coord_origin = C.GL_UPPER_LEFT
        self.point_coord_replace = False   # glTexEnv(GL_POINT_SPRITE, GL_COORD_REPLACE) of the unit
        self.color_mask = (True, True, True, True)
        self.clear_color = (0.0, 0.0, 0.0, 0.0)
        self.clear_depth = 1.0
        # stencil (spec 4.1.5): func, ref and masks as given (the ref is clamped where it
        # is used: Mesa's _mesa_get_stencil_ref), sfail / zfail / zpass ops
        self.stencil_test = False
        self.stencil_func = C.GL_ALWAYS
        self.stencil_ref = 0
        self.stencil_value_mask = 0xFF      # (Mesa's initial masks read 255, not ~0)
        self.stencil_writemask = 0xFF
        self.stencil_ops = (C.GL_KEEP, C.GL_KEEP, C.GL_KEEP)
        self.clear_stencil = 0
        # glPolygonOffset (spec 3.5.5): factor, units as float32
        self.polygon_offset = (0.0, 0.0)
        self.logic_op = C.GL_COPY       # glLogicOp (spec 4.1.10); GL_COLOR_LOGIC_OP is in caps
        self.pack_alignment = 4
        self.unpack_alignment = 4
        self.hints = {}
        from .api.fog import FogState
        self.fog = FogState()           # glFog state (api/fog.py); GL_FOG itself is in caps
        from .api.pixels import RasterPosState, UnpackState
        self.raster_pos = RasterPosState()   # glRasterPos/glWindowPos/glBitmap (api/pixels.py)
        self.unpack_store = UnpackState()    # GL_UNPACK_* but the alignment (api/pixels.py)
        self.pack_store = UnpackState()      # GL_PACK_* but the alignment (glGetPolygonStipple)
        self.pixel_zoom = (1.0, 1.0)         # glPixelZoom
        from .pipeline.pixel_transfer import PixelTransferState, initial_maps
        self.pixel_transfer = PixelTransferState()   # glPixelTransfer (api/pixel_transfer.py)
        self.pixel_maps = initial_maps()             # glPixelMap: map -> float32 table
        # selection and feedback (spec 5.2, 5.3; pipeline/select.py): draws, raster
        # positions and pixel rectangles are recorded instead of drawn unless GL_RENDER
        from .pipeline.select import Feedback, Selection
        self.render_mode = C.GL_RENDER
        self.selection = Selection()
        self.feedback = Feedback()
        # glBegin/glEnd
        self.in_begin_end = False
        self.batch = None
        # the display list being compiled (api/lists.py), None when none is
        self.list_ops = None
        # vbo_exec: ended Begin/End batches wait here until a state change flushes them, and
        # consecutive POINTS/LINES/TRIANGLES/QUADS batches merge into one draw (vbo_merge_draws)
        self.pending = None
        self.vertex_format = set()    # attributes in vbo's current vertex format
        # derived state (pipeline/draw.py) is recomputed only when state_serial moves (any
        # state change); base_serial moves at every change but those of the modelview
        # matrix and the material (Mesa's _NEW_MODELVIEW / material updates), which leave
        # most of it as it was: 200 objects, each with its own matrix and glMaterial, then
        # rebuild only the matrix- and material-dependent part
        self.state_serial = 0
        self.base_serial = 0
        self.derived_cache = None
        self.base_cache = None
        self._viewport_cache = None
        self.pending_material = {}     # (face, attribute) -> value of glMaterial since FLUSH_CURRENT
        self.make_current()

    # --- public API ----------------------------------------------------------------
    def make_current(self):
        global _current
        from .api import begin_end
        _current = self
        begin_end._CUR = self
        return self

    def pixels(self):
        """(height, width, 4) uint8 RGBA, top row first."""
        self.flush_vertices()
        return self.fb.shown.copy()

    def flush_vertices(self, reset_format=True):
        """FLUSH_VERTICES: draw the buffered batch; a state change also resets vbo's format."""
        b = self.pending
        if getattr(self, "_bitmap_cache", None) is not None and not self._bitmap_cache.empty:
            from .api.pixels import flush_bitmap_cache   # a draw flushes glBitmap's cache first
            flush_bitmap_cache(self)
        if b is not None and b is not self.batch:     # (not while a glBegin adds to it)
            self.pending = None
            _begin_end.draw_batch(self, b)
        if reset_format:
            self.vertex_format = set()

    def close_segment(self, modelview=None):
        """FLUSH_VERTICES for a change of only the modelview or the material, made while
        vertices are buffered.  Mesa draws them there; here they stay buffered, as a
        *segment* that remembers its modelview (its materials are in the batch already),
        and later batches join them, each as a draw of its own: at the next full flush
        the vertex stage shades all the segments in one call, every vertex with its own
        segment's matrices and lights (pipeline/draw.py shade), so 200 small objects, each
        with a glMaterial and a glPushMatrix/glPopMatrix, cost one pipeline run, not 200.
        What Mesa's flush does besides drawing is done here: the current attributes are
        copied (FLUSH_CURRENT) and vbo's vertex format is reset."""
        b = self.pending
        n = len(b.pos) >> 2       # (b.vertex_count(): this runs at every state call)
        if b.segments and b.segments[-1][0] == n:
            return        # nothing given since the last segment closed
        if len(b.segments) >= MAX_SEGMENTS:
            self.flush_vertices()
            return
        # (``modelview``: the matrix glPopMatrix is taking off the stack, which nothing
        # changes after that, so it needs no copy)
        b.segments.append((n, self.modelview.snapshot() if modelview is None else modelview))
        self.flush_current()
        self.vertex_format = set()

    def save(self, path):
        from PIL import Image
        Image.fromarray(self.pixels(), "RGBA").save(path)

    # --- state helpers -----------------------------------------------------------------
    @property
    def draw_buffer(self):
        return self._draw_buffer

    @draw_buffer.setter
    def draw_buffer(self, mode):
        """(glDrawBuffer and glPopAttrib set it; api/color_buffers.py validates it.)"""
        self._draw_buffer = mode
        self.apply_color_buffers()

    @property
    def read_buffer(self):
        return self._read_buffer

    @read_buffer.setter
    def read_buffer(self, mode):
        self._read_buffer = mode
        self.apply_color_buffers()

    def apply_color_buffers(self):
        """Route the framebuffer's writes and reads to the buffers draw_buffer and
        read_buffer name (also after the framebuffer is replaced: a window resize)."""
        from .api.color_buffers import framebuffer_selection
        self.fb.select(*framebuffer_selection(self.fb, self._draw_buffer, self._read_buffer))

    def record_error(self, err):
        if self.error == C.GL_NO_ERROR:
            self.error = err

    @property
    def modelview(self):
        return self.stacks[C.GL_MODELVIEW][-1]

    @property
    def projection(self):
        return self.stacks[C.GL_PROJECTION][-1]

    @property
    def current_matrix(self):
        return self.stacks[self.matrix_mode][-1]

    def two_side_lighting(self):
        return self.lighting and self.light_model_two_side

    def separate_specular(self):
        return self.lighting and self.light_model_color_control == C.GL_SEPARATE_SPECULAR_COLOR

    def color_sum(self):
        """Is the secondary colour added after texturing (GL 1.4 3.9)?  Mesa's
        texenv_doing_secondary_color (ff_fragment_shader.cpp): separate specular with
        lighting on, or GL_COLOR_SUM.  Lighting on with GL_SINGLE_COLOR and GL_COLOR_SUM
        adds the lighting's secondary colour, which is zero then (measured on libosmesa6:
        the current secondary colour does not show), so that case is left out here: no
        kernel variant for adding zeros.  With lighting off the vertex stage passes the
        secondary colour through (the vertex key's separate_specular field)."""
        if self.lighting:
            return self.light_model_color_control == C.GL_SEPARATE_SPECULAR_COLOR
        return bool(self.caps.get(C.GL_COLOR_SUM))

    def enabled_lights(self):
        return [l for l in self.lights if l.enabled]

    def color_material_mask(self):
        if not self.color_material:
            return 0
        return {C.GL_AMBIENT: V.CM_AMBIENT, C.GL_DIFFUSE: V.CM_DIFFUSE, C.GL_SPECULAR: V.CM_SPECULAR,
                C.GL_EMISSION: V.CM_EMISSION,
                C.GL_AMBIENT_AND_DIFFUSE: V.CM_AMBIENT | V.CM_DIFFUSE}[self.color_material_mode]

    def color_material_faces(self):
        return {C.GL_FRONT: 1, C.GL_BACK: 2, C.GL_FRONT_AND_BACK: 3}[self.color_material_face]

    def apply_color_material(self, color):
        """_mesa_update_color_material: the tracked attributes take the colour, permanently."""
        self.state_serial += 1       # (a material change only: base_serial stays)
        mask = self.color_material_mask()
        faces = self.color_material_faces()
        for attr in (V.M_AMB, V.M_DIF, V.M_SPEC, V.M_EMIS):
            if mask & (1 << attr):
                for face in (0, 1):
                    if faces & (1 << face):
                        self.material[face, attr] = color
        # A glMaterial made outside Begin/End waits in vbo as a current attribute until the
        # next FLUSH_CURRENT (a draw, a glGet), where it is applied after the colour: so it
        # wins over a colour-material copy made in between (red book colormat.c's order:
        # glMaterial, glColorMaterial, glEnable(GL_COLOR_MATERIAL); checked on libosmesa6)
        for (face, attr), value in self.pending_material.items():
            self.material[face, attr] = value

    def flush_current(self):
        """FLUSH_CURRENT: pending glMaterial values are now the material's for good."""
        self.pending_material.clear()

    def need_eye_coords(self, enabled=None):
        """ctx->_NeedEyeCoords (light.c: _mesa_update_tnl_spaces, reference 2.1);
        ``enabled``: the enabled lights when the caller has them already."""
        if self.lighting and self.lighting_needs_eye_coords(
                self.enabled_lights() if enabled is None else enabled):
            return True
        if _texgen.needs_eye_any_unit(self):
            return True
        return not self.modelview.is_length_preserving()

    def lighting_needs_eye_coords(self, enabled):
        """The part of _NeedEyeCoords that the modelview does not decide: a positional or
        spot light, the local viewer or separate specular colour (with lighting on)."""
        return bool(self.light_model_local_viewer or self.separate_specular() or any(
            l.eye_position[3] != 0.0 or l.spot_cutoff != 180.0 for l in enabled))

    def raster_state(self):
        """The RasterState of the current GL state; equal states share one (immutable by
        convention) object, so a draw after a matrix or material change does not build
        it again."""
        cull = self.cull_face
        # GL 1.5 4.1.10: an enabled logic op replaces blending (st_atom_blend.c), even
        # GL_COPY (which then writes the fragment as it is: no kernel of its own)
        logic_on = bool(self.caps.get(C.GL_COLOR_LOGIC_OP))
        logic = logic_on and self.logic_op != C.GL_COPY
        fog_mode, fog_params = _fog.raster_fog(self)   # fragment fog mode (0 off) and parameters
        # st_atom_rasterizer.c: point_smooth = SmoothFlag && !PointSprite; sprites are
        # rasterised as quads (point_quad_rasterization), their coordinates replaced
        # for the units with GL_COORD_REPLACE
        sprite = bool(self.caps.get(C.GL_POINT_SPRITE))
        fields = (self.shade_model == C.GL_FLAT, self.two_side_lighting(), self.front_face == C.GL_CCW,
                  cull and self.cull_face_mode in (C.GL_FRONT, C.GL_FRONT_AND_BACK),
                  cull and self.cull_face_mode in (C.GL_BACK, C.GL_FRONT_AND_BACK),
                  self.color_sum(), self.clamped_point_size(), float(self.line_width),
                  self.scissor_test, tuple(self.scissor_box), self.alpha_test, self.alpha_func,
                  float(min(max(self.alpha_ref, 0.0), 1.0)), self.depth_test and self.fb.depth_bits > 0,
                  self.depth_func,
                  self.depth_mask, self.blend and not logic_on, self.blend_src, self.blend_dst,
                  self.fb.write_mask(self.color_mask), fog_mode, fog_params, _texture.stage(self), self.stencil_state(),
                  self.fill_offset(), int(self.logic_op) if logic else None,
                  self.stipple_rows() if self.caps.get(C.GL_POLYGON_STIPPLE) else None,
                  self.blend_src_alpha, self.blend_dst_alpha, self.blend_equation_rgb, self.blend_equation_alpha,
                  tuple(self.blend_color), self.point_attenuation_params(), self.sample_queries,
                  bool(self.caps.get(C.GL_POINT_SMOOTH)) and not sprite, bool(self.caps.get(C.GL_LINE_SMOOTH)),
                  sprite, sprite and self.point_coord_replace,
                  self.point_sprite_coord_origin == C.GL_LOWER_LEFT, self.fb.depth_bits)
        rs = _raster_states.get(fields)
        if rs is None:
            if len(_raster_states) > 256:
                _raster_states.clear()
            flat = fields[0]
            rs = _raster_states[fields] = RasterState(
                flat, flat, *fields[1:20], fog=fog_mode, fog_params=fog_params, texture=fields[22],
                stencil=fields[23], offset=fields[24], logic_op=fields[25], polygon_stipple=fields[26],
                blend_src_alpha=fields[27], blend_dst_alpha=fields[28], blend_equation_rgb=fields[29],
                blend_equation_alpha=fields[30], blend_color=fields[31],
                point_attenuation=None if fields[32] is None else np.array(fields[32], np.float32),
                sample_queries=fields[33], point_smooth=fields[34], line_smooth=fields[35],
                point_sprite=fields[36], sprite_replace=fields[37], sprite_lower_left=fields[38],
                depth_bits=fields[39] or 24)
        return rs

    def clamped_point_size(self):
        """The point size llvmpipe draws without attenuation: clamped to GL_POINT_SIZE_MIN /
        _MAX (measured; a minimum above the maximum wins, as Mesa's CLAMP)."""
        lo, hi = self.point_size_min, self.point_size_max
        s = self.point_size
        return float(lo if s < lo else (hi if s > hi else s))

    def point_attenuation_params(self):
        """RasterState.point_attenuation: None for the default (1, 0, 0) (Mesa's
        ctx->Point._Attenuated: the vertex program then writes no point size), else the
        numbers of vertex.point_sizes (a tuple; the RasterState has them as float32), the limits within llvmpipe's [1, 255]
        (prog_statevars.c STATE_POINT_SIZE_CLAMPED)."""
        att = tuple(self.point_attenuation)
        if att == (1.0, 0.0, 0.0):
            return None
        return att + (self.point_size, max(self.point_size_min, 1.0), min(self.point_size_max, 255.0))

    def stipple_rows(self):
        """RasterState.polygon_stipple: the pattern's rows in gallium row order, row k for
        the framebuffer rows Y with Y mod 32 = k (Y counted from the top).  Mesa's state
        tracker turns the pattern upside down this way for a window-system framebuffer
        (st_atom_stipple.c invert_stipple: ``dest[k] = src[(height - 1 - k) & 31]``), so that
        row Y = height - 1 - y samples GL row y mod 32, as GL 1.5 3.5.2 says."""
        key = (self.polygon_stipple, self.fb.height)
        hit = self._stipple_rows
        if hit is None or hit[0] != key:
            src = self.polygon_stipple
            hit = self._stipple_rows = (key, tuple(src[(self.fb.height - 1 - k) & 31] for k in range(32)))
        return hit[1]

    def stencil_max(self):
        return (1 << self.fb.stencil_bits) - 1

    def stencil_ref_clamped(self):
        """_mesa_get_stencil_ref: the reference clamped to [0, 2^bits - 1]."""
        return min(max(int(self.stencil_ref), 0), self.stencil_max())

    def stencil_state(self):
        """RasterState.stencil: None when the test is off or there is no stencil buffer
        (st_atom_depth.c enables it only with stencil bits), else (func, ref, valuemask,
        writemask, sfail, zfail, zpass) with the masks cut to the buffer's 8 bits and the
        ops as pipeline/fragment.py's codes."""
        if not self.stencil_test or not self.fb.stencil_bits:
            return None
        m = self.stencil_max()
        return (int(self.stencil_func), self.stencil_ref_clamped(), int(self.stencil_value_mask) & m,
                int(self.stencil_writemask) & m, *(_STENCIL_CODES[op] for op in self.stencil_ops))

    def fill_offset(self):
        """RasterState.offset: the (factor, units) llvmpipe's triangle setup applies
        (lp_state_setup.c lp_do_offset_tri), or None.  st_atom_rasterizer.c passes the
        offset on when any of GL_POLYGON_OFFSET_FILL/LINE/POINT is on -- whichever -- and
        llvmpipe's setup applies it to every filled triangle it receives unless the
        rasterizer needs the draw module's pipeline (unfilled polygons, line or polygon
        stipple: lp_state_rasterizer.c), which then offsets instead (pipeline/draw.py)."""
        caps = self.caps
        if not (caps.get(C.GL_POLYGON_OFFSET_FILL) or caps.get(C.GL_POLYGON_OFFSET_LINE)
                or caps.get(C.GL_POLYGON_OFFSET_POINT)):
            return None
        if self.draw_offsets():
            return None
        factor, units = self.polygon_offset
        return None if (factor == 0.0 and units == 0.0) else (factor, units)

    def draw_offsets(self):
        """Does the draw module's pipeline apply the polygon offset (llvmpipe's
        need_pipeline: a polygon mode other than GL_FILL, line or polygon stipple, smooth
        lines or points)?"""
        return tuple(self.polygon_mode) != (C.GL_FILL, C.GL_FILL) or any(
            self.caps.get(cap) for cap in (C.GL_LINE_STIPPLE, C.GL_POLYGON_STIPPLE, C.GL_LINE_SMOOTH,
                                           C.GL_POINT_SMOOTH))

    # --- derived transform state ---------------------------------------------------------
    def viewport_xform(self):
        """_mesa_get_viewport_xform, then st's y flip for the window-system framebuffer
        (the arrays are kept while the viewport, depth range and height stay the same;
        nothing writes them)."""
        key = (self.viewport, self.depth_range, self.height)
        hit = self._viewport_cache
        if hit is not None and hit[0] == key:
            return hit[1]
        x, y, w, h = self.viewport
        n, f = (float(f32(v)) for v in self.depth_range)   # GLfloat state, used as double
        scale = np.array([w / 2.0, -(h / 2.0), 0.5 * (f - n)], np.float32)
        trans = np.array([x + w / 2.0, self.height - (y + h / 2.0), 0.5 * (n + f)], np.float32)
        self._viewport_cache = (key, (scale, trans))
        return scale, trans

    def mvp(self, modelview=None):
        return multiply(self.projection, self.modelview if modelview is None else modelview, matrix=False)

    def user_clip_planes(self):
        """Enabled planes in clip space: _ClipUserPlane = EyeUserPlane * inverse(P)."""
        if not any(self.clip_plane_enabled):
            return _NO_PLANES
        out = []
        pinv = self.projection.inv
        for p in range(MAX_CLIP_PLANES):
            if self.clip_plane_enabled[p]:
                e = self.clip_planes[p].astype(np.float32)
                out.append([e[0] * pinv[4 * j] + e[1] * pinv[4 * j + 1] + e[2] * pinv[4 * j + 2]
                            + e[3] * pinv[4 * j + 3] for j in range(4)])
        return np.array(out, np.float32).reshape(-1, 4)

    def vertex_setup_base(self, color_varies):
        """The part of the vertex stage's setup that neither the modelview nor the material
        changes: (lighting, need_eye or None when it depends on the modelview, packed
        parameters of the enabled lights (None without), normal handling (0 none, 1
        GL_NORMALIZE, 2 GL_RESCALE_NORMAL), colour material mask, two-sidedness, and the
        parts of the state key around the modelview- and material-dependent entries)."""
        lighting = self.lighting
        enabled = self.enabled_lights() if lighting else []
        need_eye = False
        params = None
        normal = 0
        cm_mask = self.color_material_mask() if (lighting and color_varies) else 0
        texgen = _texgen.vertex_key(self)
        gen_eye, gen_normals = _texgen.needs(texgen)
        if lighting:
            need_eye = True if self.lighting_needs_eye_coords(enabled) else None
            if enabled:
                params = np.stack([l.packed() for l in enabled]) if len(enabled) > 1 \
                    else enabled[0].packed()[None]
        if gen_eye:
            need_eye = True      # _mesa_update_tnl_spaces: TEXGEN_NEED_EYE_COORD
        normals = lighting or gen_normals
        if normals:
            normal = 1 if self.normalize else (2 if self.rescale_normal else 0)
        two_side = bool(lighting and self.light_model_two_side)
        key_head = (bool(lighting),)
        # (separate_specular with lighting off: the secondary colour passes through, COLOR_SUM)
        key_mid = (two_side, self.color_sum(), bool(lighting and self.light_model_local_viewer))
        key_tail = (cm_mask, self.color_material_faces() if cm_mask else 0, any(self.clip_plane_enabled),
                    _fog.vertex_mode(self), texgen)   # fog: the fog coordinate; texgen (api/texgen.py)
        return normals, need_eye, params, normal, cm_mask, two_side, key_head, key_mid, key_tail

    def vertex_setup(self, mats, per_vertex_material, base, modelview=None):
        """(key, lights array, invt, normal_scale) for the vertex kernel, from
        ``base`` (vertex_setup_base) and the material and modelview (default: the
        current one; a draw segment's own, pipeline/draw.py)."""
        normals, need_eye, params, normal, cm_mask, two_side, key_head, key_mid, key_tail = base
        mv = self.modelview if modelview is None else modelview
        if need_eye is None:
            need_eye = not mv.is_length_preserving()
        lights = _NO_LIGHTS       # (light_records fills a fresh array when lights are on)
        kinds = 0
        normal_mode = 0
        normal_scale = f32(1.0)
        # the normal matrix (rows of (MV^-1)^T are the columns of MV^-1): only lighting and
        # the texgen modes that read normals do, so other draws do not invert the modelview
        invt = mv.inv if normals else _IDENTITY16
        if params is not None:
            lights = np.empty((len(params), 32), np.float32)
            kinds = int(V.light_records(params, need_eye, mv.m, invt, mats, two_side, bool(per_vertex_material),
                                        bool(cm_mask & V.CM_SPECULAR), lights))   # (the key holds their union)
        if normal == 1:
            normal_mode = 1
        elif normal == 2 and need_eye and not mv.is_length_preserving():
            # GL_RESCALE_NORMAL acts on eye-space normals only (a length-preserving
            # modelview scales by 1.0: multiplying by 1.0 is exact, so it is skipped)
            f = invt[2] * invt[2] + invt[6] * invt[6] + invt[10] * invt[10]
            if f < f32(1e-12):
                f = f32(1.0)
            normal_scale = f32(1.0) / sqrtf(f)
            normal_mode = 0 if normal_scale == 1.0 else 2
        key = key_head + (bool(need_eye), normal_mode) + key_mid + (kinds,) + key_tail
        return key, lights, invt, normal_scale


from .api import fog as _fog, begin_end as _begin_end, texture as _texture, texgen as _texgen   # noqa: E402  (api modules import this one)
from .pipeline.fragment import STENCIL_CODES as _STENCIL_CODES   # noqa: E402
