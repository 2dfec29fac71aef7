"""Attribute stacks (GL 1.5 spec 6.1.14, state tables 6.5-6.27): glPushAttrib/glPopAttrib,
glPushClientAttrib/glPopClientAttrib.

Each group is a list of Context attributes (saved as deep copies) plus the ``ctx.caps``
capabilities that belong to it, as Mesa's ``src/mesa/main/attrib.c`` groups them.  Depth
16 for both stacks (MAX_ATTRIB_STACK_DEPTH, MAX_CLIENT_ATTRIB_STACK_DEPTH); a push on a
full stack records GL_STACK_OVERFLOW, a pop on an empty one GL_STACK_UNDERFLOW.
glPushAttrib flushes buffered vertices only for GL_CURRENT_BIT (FLUSH_CURRENT), glPopAttrib
always (FLUSH_VERTICES).  Re-enabling GL_COLOR_MATERIAL by a pop copies the current colour
into the material, as glEnable does.  Texture images are not saved, nor are the pixel
maps (no group holds them in Mesa: measured, api/pixel_transfer.py); GL_PIXEL_MODE_BIT
saves the glPixelTransfer state.  GL_EVAL_BIT saves the map enables, GL_AUTO_NORMAL and the
grids, not the control points (Mesa's gl_eval_attrib).  GL_POLYGON_STIPPLE_BIT saves the
stipple pattern (its enable is GL_POLYGON_BIT's and GL_ENABLE_BIT's).  GL_COLOR_SUM is in
no group (measured on libosmesa6: neither GL_ENABLE_BIT nor GL_ALL_ATTRIB_BITS restores it).
"""
import copy

import numpy as np

from .. import constants as C
from ._common import ctx, gl_error, outside_begin_end
from . import buffers as _buffers, evaluators as _evaluators, query as _query
from . import multitexture as _mt

# pseudo-attributes of the texture units (api/multitexture.py): (save, restore)
_UNIT_ATTRS = {"texture_units": (_mt.save_texture_bit, _mt.restore_texture_bit),
               "unit_enables": (_mt.save_enables, _mt.restore_enables),
               "unit_texcoords": (_mt.save_current, _mt.restore_current),
               "client_units": (_mt.save_client, _mt.restore_client)}

MAX_ATTRIB_STACK_DEPTH = 16
MAX_CLIENT_ATTRIB_STACK_DEPTH = 16
_MISSING = object()

_MAP_CAPS = (C.GL_AUTO_NORMAL,) + tuple(range(C.GL_MAP1_COLOR_4, C.GL_MAP1_VERTEX_4 + 1)) \
    + tuple(range(C.GL_MAP2_COLOR_4, C.GL_MAP2_VERTEX_4 + 1))
_POLYGON_CAPS = (C.GL_POLYGON_SMOOTH, C.GL_POLYGON_STIPPLE, C.GL_POLYGON_OFFSET_FILL,
                 C.GL_POLYGON_OFFSET_LINE, C.GL_POLYGON_OFFSET_POINT)
_COLOR_CAPS = (C.GL_DITHER, C.GL_COLOR_LOGIC_OP, C.GL_INDEX_LOGIC_OP)

# (capabilities no group saves: see above; and the texture units' enables, which
# api/multitexture.py saves for every unit: "unit_enables")
# (GL_TEXTURE_CUBE_MAP_SEAMLESS neither: measured, GL_ENABLE_BIT, GL_TEXTURE_BIT and
# GL_ALL_ATTRIB_BITS leave it as it is at the pop)
_UNSAVED_CAPS = (C.GL_COLOR_SUM, C.GL_TEXTURE_CUBE_MAP_SEAMLESS) + _mt.TARGET_CAPS + _mt.GEN_CAPS
# group bit -> (context attributes, ctx.caps capabilities)
GROUPS = {
    C.GL_CURRENT_BIT: (("current_color", "current_normal", "current_texcoord", "current_edge_flag",
                        "current_secondary_color", "current_fog_coord", "unit_texcoords"), ()),
    C.GL_POINT_BIT: (("point_size", "point_size_min", "point_size_max", "point_fade_threshold",
                      "point_attenuation", "point_sprite_coord_origin", "point_coord_replace"),
                     (C.GL_POINT_SMOOTH, C.GL_POINT_SPRITE)),
    C.GL_LINE_BIT: (("line_width", "line_stipple"), (C.GL_LINE_SMOOTH, C.GL_LINE_STIPPLE)),
    C.GL_POLYGON_BIT: (("cull_face", "cull_face_mode", "front_face", "polygon_mode", "polygon_offset"),
                       _POLYGON_CAPS),
    C.GL_LIGHTING_BIT: (("lighting", "lights", "material", "light_model_ambient",
                         "light_model_local_viewer", "light_model_two_side",
                         "light_model_color_control", "color_material", "color_material_face",
                         "color_material_mode", "shade_model"), ()),
    C.GL_FOG_BIT: (("fog",), (C.GL_FOG,)),
    C.GL_DEPTH_BUFFER_BIT: (("depth_test", "depth_func", "depth_mask", "clear_depth"), ()),
    C.GL_VIEWPORT_BIT: (("viewport", "depth_range"), ()),
    C.GL_TRANSFORM_BIT: (("matrix_mode", "clip_planes", "clip_plane_enabled", "normalize",
                          "rescale_normal"), ()),
    C.GL_ENABLE_BIT: (("lighting", "normalize", "rescale_normal", "color_material", "cull_face",
                       "depth_test", "blend", "alpha_test", "scissor_test", "stencil_test", "clip_plane_enabled",
                       "light_enables", "unit_enables"), None),          # None: every capability in ctx.caps
    C.GL_COLOR_BUFFER_BIT: (("alpha_test", "alpha_func", "alpha_ref", "blend", "blend_src",
                             "blend_dst", "blend_src_alpha", "blend_dst_alpha", "blend_equation_rgb",
                             "blend_equation_alpha", "blend_color", "color_mask", "clear_color", "logic_op",
                             "draw_buffer", "index_mask", "clear_index"),     # (not the current
                            # index in GL_CURRENT_BIT: libosmesa6 keeps it across a pop, measured)
                            _COLOR_CAPS),
    C.GL_STENCIL_BUFFER_BIT: (("stencil_test", "stencil_func", "stencil_ref", "stencil_value_mask",
                               "stencil_writemask", "stencil_ops", "clear_stencil"), ()),
    C.GL_HINT_BIT: (("hints",), ()),
    C.GL_ACCUM_BUFFER_BIT: (("accum_clear_color",), ()),
    C.GL_EVAL_BIT: (("eval_grid",), _MAP_CAPS),
    C.GL_SCISSOR_BIT: (("scissor_test", "scissor_box"), ()),
    C.GL_TEXTURE_BIT: (("texture_units", "unit_enables"), ()),
    C.GL_POLYGON_STIPPLE_BIT: (("polygon_stipple",), ()),
    C.GL_MULTISAMPLE_BIT: (("sample_coverage",), (C.GL_MULTISAMPLE, C.GL_SAMPLE_ALPHA_TO_COVERAGE,
                                                  C.GL_SAMPLE_ALPHA_TO_ONE, C.GL_SAMPLE_COVERAGE)),
}
CLIENT_GROUPS = {
    C.GL_CLIENT_PIXEL_STORE_BIT: ("pack_alignment", "unpack_alignment"),
    C.GL_CLIENT_VERTEX_ARRAY_BIT: ("client_units", "client_state", "pointers", "buffer_bindings"),
}


# pseudo-attributes: state kept elsewhere on the context
def _get(c, name):
    if name == "light_enables":
        return [l.enabled for l in c.lights]
    if name == "eval_grid":
        return _evaluators.state(c).grid_state()
    if name in _UNIT_ATTRS:
        return _UNIT_ATTRS[name][0](c)
    return copy.deepcopy(getattr(c, name, _MISSING))


def _set(c, name, value):
    if name == "light_enables":
        for l, e in zip(c.lights, value):
            l.enabled = e
    elif name == "eval_grid":
        _evaluators.state(c).set_grid_state(value)
    elif name in _UNIT_ATTRS:
        _UNIT_ATTRS[name][1](c, value)
    elif name == "buffer_bindings":
        _buffers.restore_bindings(c, value)
    elif name == "color_material":
        if value and not c.color_material:      # enable.c: enabling tracks the current colour
            c.color_material = True
            c.apply_color_material(np.array(c.current_color, np.float32))
        c.color_material = value
    elif value is not _MISSING:
        setattr(c, name, value)


def _stack(c, name):
    s = getattr(c, name, None)
    if s is None:
        s = []
        setattr(c, name, s)
    return s


def glPushAttrib(mask):
    c = ctx()
    if c.in_begin_end:
        return gl_error(c, C.GL_INVALID_OPERATION, glPushAttrib, (mask,))
    stack = _stack(c, "attrib_stack")
    if len(stack) >= MAX_ATTRIB_STACK_DEPTH:
        return gl_error(c, C.GL_STACK_OVERFLOW, glPushAttrib, (mask,))
    mask = int(mask) & 0xFFFFFFFF
    if mask & C.GL_CURRENT_BIT:
        outside_begin_end(c, glPushAttrib, (mask,))      # FLUSH_CURRENT
    saved = []
    for bit, (names, caps) in GROUPS.items():
        if not mask & bit:
            continue
        values = {n: _get(c, n) for n in names}
        cap_keys = tuple(k for k in c.caps if k not in _UNSAVED_CAPS) if caps is None else caps
        saved.append((values, {k: c.caps.get(k, _MISSING) for k in cap_keys}, caps is None))
    stack.append(saved)


def glPopAttrib():
    c = ctx()
    if not outside_begin_end(c, glPopAttrib):
        return
    stack = _stack(c, "attrib_stack")
    if not stack:
        return gl_error(c, C.GL_STACK_UNDERFLOW, glPopAttrib)
    for values, caps, all_caps in stack.pop():
        for n, v in values.items():
            _set(c, n, v)
        if all_caps:                # capabilities enabled after the push go back to default
            for k in [k for k in c.caps if k not in caps and k not in _UNSAVED_CAPS]:
                del c.caps[k]
        for k, v in caps.items():
            if v is _MISSING:
                c.caps.pop(k, None)
            else:
                c.caps[k] = v


def glPushClientAttrib(mask):
    c = ctx()
    stack = _stack(c, "client_attrib_stack")
    if len(stack) >= MAX_CLIENT_ATTRIB_STACK_DEPTH:
        return gl_error(c, C.GL_STACK_OVERFLOW, glPushClientAttrib, (mask,))
    names = [n for bit, ns in CLIENT_GROUPS.items() if int(mask) & bit for n in ns]
    _buffers.state(c)
    # (not a copy of _MISSING: that would be set back as the attribute by glPopClientAttrib)
    stack.append({n: copy.copy(v) if v is not _MISSING else v for n in names
                  for v in (_UNIT_ATTRS[n][0](c) if n in _UNIT_ATTRS else getattr(c, n, _MISSING),)})


def glPopClientAttrib():
    c = ctx()
    stack = _stack(c, "client_attrib_stack")
    if not stack:
        return gl_error(c, C.GL_STACK_UNDERFLOW, glPopClientAttrib)
    for n, v in stack.pop().items():
        _set(c, n, v)


_query._GETTERS.update({
    C.GL_ATTRIB_STACK_DEPTH: lambda c: [len(getattr(c, "attrib_stack", ()))],
    C.GL_MAX_ATTRIB_STACK_DEPTH: lambda c: [MAX_ATTRIB_STACK_DEPTH],
    C.GL_CLIENT_ATTRIB_STACK_DEPTH: lambda c: [len(getattr(c, "client_attrib_stack", ()))],
    C.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: lambda c: [MAX_CLIENT_ATTRIB_STACK_DEPTH],
})
