"""The state that rasterisation and the per-fragment operations read.

The context builds one of these per batch (``Context.raster_state()``) from the GL
state; the rasterisation kernels (``pipeline/raster.py``) and the fragment operations
(``pipeline/fragment.py``) read nothing else.  Enum-valued fields hold the GL enum
values (e.g. ``depth_func = GL_LESS = 0x0201``), so no translation table is needed.

Coordinates handed to the rasteriser are *gallium* window coordinates, as llvmpipe
sees them for OSMesa's window-system framebuffer: x to the right, y **downwards**
(``y_gallium = fb_height - y_gl``), pixel (X, Y) with its centre at (X + 0.5, Y + 0.5),
row 0 of the colour buffer is the top row.  See the Mesa reference, section 4.2.
"""
from dataclasses import dataclass, field


@dataclass
class RasterState:
    # --- primitive stage -------------------------------------------------------
    flat: bool = False              # colours constant over a primitive, from the provoking vertex
    assemble_flat: bool = False     # glShadeModel(GL_FLAT) as primitive assembly sees it (quad split)
    two_side: bool = False          # lighting on and GL_LIGHT_MODEL_TWO_SIDE: back colours for back faces
    front_ccw: bool = True          # glFrontFace(GL_CCW)
    cull_front: bool = False        # GL_CULL_FACE on and glCullFace FRONT or FRONT_AND_BACK
    cull_back: bool = False         # GL_CULL_FACE on and glCullFace BACK or FRONT_AND_BACK
    separate_specular: bool = False  # lighting on and GL_SEPARATE_SPECULAR_COLOR: colour = col0 + col1.rgb
    point_size: float = 1.0         # clamped to [GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX]
    line_width: float = 1.0
    # --- per-fragment operations (GL 1.5 spec section 4.1, in this order) ---
    scissor_test: bool = False
    scissor: tuple = (0, 0, 0, 0)   # x, y, width, height in GL window coordinates (y up)
    alpha_test: bool = False
    alpha_func: int = 0x0207        # GL_ALWAYS
    alpha_ref: float = 0.0          # already clamped to [0, 1]
    depth_test: bool = False
    depth_func: int = 0x0201        # GL_LESS
    depth_mask: bool = True
    blend: bool = False
    blend_src: int = 1              # GL_ONE
    blend_dst: int = 0              # GL_ZERO
    color_mask: tuple = (True, True, True, True)
    stencil: tuple = None           # None (test off or no buffer), else Context.stencil_state()
    offset: tuple = None            # (factor, units) the triangle setup applies (Context.fill_offset)
    logic_op: int = None            # glLogicOp when GL_COLOR_LOGIC_OP is on (blend is then off), but GL_COPY
    polygon_stipple: tuple = None   # GL_POLYGON_STIPPLE on: 32 pattern rows by gallium row mod 32
                                    # (Context.stipple_rows); filled polygons only
    fog: bool = False               # reserved for fog (legacy-programs issue)
    fog_params: tuple = field(default_factory=tuple)
    # --- texturing (GL 1.5 spec 3.8) ---
    texture: object = None          # api/texture.TextureStage of an enabled, complete texture, or None
    # --- GL 1.4 blending (glBlendFuncSeparate, glBlendEquation(Separate), glBlendColor):
    # blend_src / blend_dst above are the rgb factors ---
    blend_src_alpha: int = 1        # GL_ONE
    blend_dst_alpha: int = 0        # GL_ZERO
    blend_equation_rgb: int = 0x8006    # GL_FUNC_ADD
    blend_equation_alpha: int = 0x8006
    blend_color: tuple = (0.0, 0.0, 0.0, 0.0)   # clamped to [0, 1] (float32 values)
    # --- GL 1.4 point parameters ---
    point_attenuation: object = None    # None, or (a, b, c, size, min, max) float32 for
                                        # vertex.point_sizes: GL_POINT_DISTANCE_ATTENUATION not (1, 0, 0)
    # --- occlusion queries (GL 1.5 4.1.6) ---
    sample_queries: tuple = None    # the active GL_SAMPLES_PASSED / GL_ANY_SAMPLES_PASSED query
                                    # objects (api/occlusion.py), counted into by the fragments
    # --- antialiasing (GL 1.5 3.3.2, 3.4.2) ---
    point_smooth: bool = False      # GL_POINT_SMOOTH: points drawn as the draw module's aapoint quads
    line_smooth: bool = False       # GL_LINE_SMOOTH: lines drawn as its aaline quads (pipeline/smooth.py)
    # --- point sprites (GL 2.0 3.3.1, ARB_point_sprite) ---
    point_sprite: bool = False      # GL_POINT_SPRITE: points rasterised as quads (not the legacy rule)
    sprite_replace: bool = False    # GL_COORD_REPLACE: texture coordinates (0..1) across the sprite
    sprite_lower_left: bool = False  # GL_POINT_SPRITE_COORD_ORIGIN GL_LOWER_LEFT (t grows upwards)
    # --- the depth buffer: 24 (OSMesa, a GLUT_STENCIL window) or 32 bits (a GLUT window
    # without GLUT_STENCIL); depth_test is off without a depth buffer ---
    depth_bits: int = 24
