"""Pixel transfer and pixel maps (GL 1.5 spec 3.6.3-3.6.5, 4.3.2): glPixelTransfer,
glPixelMap*, glGetPixelMap* in PyOpenGL's return convention, the glGet* queries, errors,
glPushAttrib(GL_PIXEL_MODE_BIT) and display lists; and the pixels of glDrawPixels,
glCopyPixels, glReadPixels and texture uploads with the operations on -- all checked
against real Mesa with the call programs of test_gl_errors.py (one Mesa subprocess
for this file), pixels byte for byte."""
import numpy as np
import pytest

from test_gl_errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, assert_same_results
from test_texture import _errors, run_both

MAPS = ["GL_PIXEL_MAP_" + m for m in ("I_TO_I", "S_TO_S", "I_TO_R", "I_TO_G", "I_TO_B", "I_TO_A",
                                       "R_TO_R", "G_TO_G", "B_TO_B", "A_TO_A")]
PNAMES = ["GL_MAP_COLOR", "GL_MAP_STENCIL", "GL_INDEX_SHIFT", "GL_INDEX_OFFSET", "GL_RED_SCALE",
          "GL_GREEN_SCALE", "GL_BLUE_SCALE", "GL_ALPHA_SCALE", "GL_RED_BIAS", "GL_GREEN_BIAS",
          "GL_BLUE_BIAS", "GL_ALPHA_BIAS", "GL_DEPTH_SCALE", "GL_DEPTH_BIAS"]
QUERIES = ([["=" + g, p] for p in PNAMES for g in ("glGetFloatv", "glGetIntegerv", "glGetBooleanv")]
           + [["=glGetIntegerv", m + "_SIZE"] for m in MAPS] + [["=glGetIntegerv", "GL_MAX_PIXEL_MAP_TABLE"]]
           + [["=" + g, m] for m in MAPS for g in ("glGetPixelMapfv", "glGetPixelMapuiv", "glGetPixelMapusv")])


def _pt(*pairs, f="glPixelTransferf"):
    return [[f, p, v] for p, v in pairs]


UINTS = [0, 4294967295, 2147483648, 12345678]
CASES = [
    ("defaults", [], []),
    ("transfer_values", [], [_pt(("GL_RED_SCALE", 2.5), ("GL_GREEN_BIAS", -0.7), ("GL_INDEX_SHIFT", 2.7),
                                 ("GL_INDEX_OFFSET", -3.5), ("GL_MAP_COLOR", 0.3), ("GL_MAP_STENCIL", 2),
                                 ("GL_DEPTH_SCALE", 0.5), ("GL_DEPTH_BIAS", 1.5), ("GL_ALPHA_SCALE", -0.5)),
                             _pt(("GL_INDEX_SHIFT", -3), ("GL_BLUE_BIAS", 1), ("GL_MAP_COLOR", 0), f="glPixelTransferi")]),
    ("transfer_errors", [], [_pt((0x1234, 1)), _pt(("GL_PIXEL_MAP_I_TO_R", 1), f="glPixelTransferi"),
                             [["glBegin", "GL_POINTS"], ["glPixelTransferf", "GL_RED_SCALE", 3.0], ["glEnd"]]]),
    ("maps_fv", [], [[["glPixelMapfv", "GL_PIXEL_MAP_I_TO_R", 4, [0.25, 0.5, 0.75, 1.0]],
                      ["glPixelMapfv", "GL_PIXEL_MAP_I_TO_I", 4, [0.4, 3.7, -2.5, 1e10]],
                      ["glPixelMapfv", "GL_PIXEL_MAP_R_TO_R", 3, [-0.5, 1.5, 0.3]],
                      ["glPixelMapfv", "GL_PIXEL_MAP_S_TO_S", 2, {"np": [7.6, 300], "dtype": "float32"}]]]),
    ("maps_uiv_usv", [], [[["glPixelMapuiv", "GL_PIXEL_MAP_I_TO_G", 4, UINTS],
                           ["glPixelMapuiv", "GL_PIXEL_MAP_S_TO_S", 4, [0, 4294967295, 7, 300]],
                           ["glPixelMapusv", "GL_PIXEL_MAP_G_TO_G", 4, [0, 65535, 32768, 1]],
                           ["glPixelMapusv", "GL_PIXEL_MAP_I_TO_I", 2, [65535, 9]]]]),
    ("map_errors", [], [[["glPixelMapfv", "GL_PIXEL_MAP_I_TO_R", 3, [0.5, 1, 0.3]]],
                        [["glPixelMapfv", "GL_PIXEL_MAP_S_TO_S", 6, [1] * 6]],
                        [["glPixelMapfv", "GL_PIXEL_MAP_R_TO_R", 0, []]],
                        [["glPixelMapfv", "GL_PIXEL_MAP_R_TO_R", 257, [0.5] * 257]],
                        [["glPixelMapfv", "GL_PIXEL_MAP_I_TO_A", 512, [0.5] * 512]],
                        [["glPixelMapfv", 0x1234, 2, [0.5, 0.5]]],
                        [["glPixelMapuiv", "GL_PIXEL_MAP_G_TO_G", 256, [7] * 256]],
                        [["glBegin", "GL_POINTS"], ["glPixelMapfv", "GL_PIXEL_MAP_R_TO_R", 1, [0.5]], ["glEnd"]]]),
    ("get_map_unknown", [], [[["=glGetPixelMapfv", 0x1234]], [["=glGetPixelMapuiv", "GL_PIXEL_MAP_I_TO_I_SIZE"]]]),
    # GL_PIXEL_MODE_BIT saves the transfer state; does anything save the maps?
    ("push_pop", _pt(("GL_RED_SCALE", 2.0), ("GL_MAP_COLOR", 1)) + [["glPixelMapfv", "GL_PIXEL_MAP_R_TO_R", 2, [0.2, 0.4]]],
     [[["glPushAttrib", "GL_PIXEL_MODE_BIT"]] + _pt(("GL_RED_SCALE", 0.5), ("GL_MAP_COLOR", 0), ("GL_INDEX_SHIFT", 3))
      + [["glPixelMapfv", "GL_PIXEL_MAP_R_TO_R", 1, [0.9]]],
      [["glPopAttrib"]],
      [["glPushAttrib", "GL_ALL_ATTRIB_BITS"], ["glPixelMapfv", "GL_PIXEL_MAP_G_TO_G", 2, [0.1, 0.3]]]
      + _pt(("GL_DEPTH_BIAS", 0.25)), [["glPopAttrib"]],
      [["glPushAttrib", "GL_COLOR_BUFFER_BIT"]] + _pt(("GL_BLUE_SCALE", 4.0)), [["glPopAttrib"]]]),
    ("display_list", [],
     [[["glNewList", 1, "GL_COMPILE"]] + _pt(("GL_RED_SCALE", 3.0), ("GL_INDEX_OFFSET", 5))
      + [["glPixelMapfv", "GL_PIXEL_MAP_R_TO_R", 2, [0.2, 0.4]], ["glPixelMapuiv", "GL_PIXEL_MAP_I_TO_B", 2, UINTS[:2]],
         ["glPixelMapfv", "GL_PIXEL_MAP_I_TO_G", 3, [0.1, 0.2, 0.3]], ["glEndList"]],
      [["glCallList", 1]],
      [["glNewList", 2, "GL_COMPILE_AND_EXECUTE"], ["glPixelMapusv", "GL_PIXEL_MAP_A_TO_A", 1, [30000]],
       ["glPixelTransferi", "GL_MAP_STENCIL", 1], ["glEndList"]],
      _pt(("GL_MAP_STENCIL", 0)) + [["glPixelMapfv", "GL_PIXEL_MAP_A_TO_A", 1, [0.0]], ["glCallList", 2]]]),
]


@pytest.fixture(scope="module")
def both():
    return run_both(CASES, QUERIES)


@pytest.mark.parametrize("name", [c[0] for c in CASES])
def test_state_errors_and_queries_match_mesa(both, name):
    """Error codes per call group and every query after each group (values, dtypes and
    shapes of glGet* and glGetPixelMap*) are Mesa's."""
    k = [c[0] for c in CASES].index(name)
    assert_same_results(both[0][k], both[1][k], name, bool_is_int=True)


def test_cases_make_errors(both):
    seen = {e for rec in both[0] for e in _errors(rec)}
    assert {GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION} <= seen


# --------------------------------------------------------------------------- pixels
N = 16
RAMP = {"np": [[[(x * 16 + y) % 256, (255 - x * 16 - y) % 256, (x * 37 + y * 11) % 256, (y * 16 + x) % 256]
                for x in range(N)] for y in range(N)], "dtype": "uint8"}
RAMP_F = {"np": [[[(x - 3) / 9.0, y / 15.0, (x * y) / 120.0 - 0.5, 1.0 - x / 20.0] for x in range(N)] for y in range(N)],
          "dtype": "float32"}
LUM = {"np": [[(x * 16 + y * 5) % 256 for x in range(N)] for y in range(N)], "dtype": "uint8"}
RESET = _pt(*[(p, 1.0) for p in PNAMES if p.endswith("_SCALE")], *[(p, 0.0) for p in PNAMES if not p.endswith("_SCALE")])
SCALE_BIAS = _pt(("GL_RED_SCALE", 0.7), ("GL_RED_BIAS", 0.1), ("GL_GREEN_SCALE", 2.0), ("GL_GREEN_BIAS", -0.3),
                 ("GL_BLUE_SCALE", 0.5), ("GL_ALPHA_SCALE", -1.0), ("GL_ALPHA_BIAS", 1.0))


def _map(m, n, seed):
    return ["glPixelMapfv", "GL_PIXEL_MAP_" + m, n, [((k * 97 + seed * 31) % 256) / 255.0 + 0.001 * (k % 3) for k in range(n)]]


MAPS_3_5_1_16 = [_map("R_TO_R", 3, 1), _map("G_TO_G", 5, 2), _map("B_TO_B", 1, 3), _map("A_TO_A", 16, 4)]
MAPS_256_2_7_255 = [_map("R_TO_R", 256, 5), _map("G_TO_G", 2, 6), _map("B_TO_B", 7, 7), _map("A_TO_A", 255, 8)]
DRAW = [["glWindowPos2i", 0, 0], ["glDrawPixels", N, N, "GL_RGBA", "GL_UNSIGNED_BYTE", RAMP]]


def _draw(fmt, typ, img, x=0, y=0):
    return [["glWindowPos2i", x, y], ["glDrawPixels", N, N, fmt, typ, img]]


PIXEL_CASES = [
    # glDrawPixels: the transfer applies when drawn; read back with it off
    ("draw_scale_bias", SCALE_BIAS + DRAW + RESET),
    ("draw_float_scale_bias", SCALE_BIAS + _draw("GL_RGBA", "GL_FLOAT", RAMP_F) + RESET),
    ("draw_luminance_red_alpha", _pt(("GL_RED_SCALE", 1.5), ("GL_GREEN_BIAS", 0.25), ("GL_ALPHA_SCALE", 0.5))
     + _draw("GL_LUMINANCE", "GL_UNSIGNED_BYTE", LUM) + _draw("GL_RED", "GL_UNSIGNED_BYTE", LUM, 4, 4)
     + [["glEnable", "GL_BLEND"], ["glBlendFunc", "GL_ONE", "GL_ONE"]]
     + _draw("GL_ALPHA", "GL_UNSIGNED_BYTE", LUM, 8, 8) + RESET),
    ("draw_maps_3_5_1_16", MAPS_3_5_1_16 + _pt(("GL_MAP_COLOR", 1)) + DRAW + RESET),
    ("draw_maps_256_2_7_255", MAPS_256_2_7_255 + _pt(("GL_MAP_COLOR", 1), ("GL_RED_SCALE", 1.2), ("GL_BLUE_BIAS", -0.1))
     + DRAW + RESET),
    ("draw_map_color_default_maps", _pt(("GL_MAP_COLOR", 1)) + DRAW + RESET),
    # a list's glDrawPixels takes the operations in force when it is called
    ("draw_display_list", [["glNewList", 1, "GL_COMPILE"], ["glWindowPos2i", 0, 0],
                           ["glDrawPixels", N, N, "GL_RGBA", "GL_UNSIGNED_BYTE", RAMP], ["glEndList"]]
     + SCALE_BIAS + [["glNewList", 2, "GL_COMPILE"], ["glWindowPos2i", 4, 4],
                     ["glDrawPixels", N, N, "GL_RGBA", "GL_UNSIGNED_BYTE", RAMP], ["glEndList"]]
     + [["glCallList", 1]] + RESET + [["glEnable", "GL_BLEND"], ["glBlendFunc", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"],
                                      ["glCallList", 2]]),
    # glReadPixels: the transfer applies on the way out
    ("read_scale_bias", DRAW + SCALE_BIAS),
    ("read_maps", DRAW + MAPS_3_5_1_16 + _pt(("GL_MAP_COLOR", 1), ("GL_GREEN_SCALE", 0.8))),
    ("read_maps_256", DRAW + MAPS_256_2_7_255 + _pt(("GL_MAP_COLOR", 1))),
    # glCopyPixels, partly from outside the window
    ("copy_scale_bias", DRAW + SCALE_BIAS + [["glWindowPos2i", 3, 2], ["glCopyPixels", -4, 5, 12, 14, "GL_COLOR"]] + RESET),
    ("copy_maps", DRAW + MAPS_3_5_1_16 + _pt(("GL_MAP_COLOR", 1)) + [["glWindowPos2i", 5, 1], ["glCopyPixels", 0, 0, 10, 10, "GL_COLOR"]] + RESET),
]
_TEX = [["glBindTexture", "GL_TEXTURE_2D", 1], ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_NEAREST"],
        ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER", "GL_NEAREST"]]
_GET_TEX = RESET + [["=glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE"]]
_STENCIL = {"np": [[(x * 16 + y * 7) % 256 for x in range(N)] for y in range(N)], "dtype": "uint8"}
_READ_STENCIL = [["=glReadPixels", 0, 0, N, N, "GL_STENCIL_INDEX", "GL_UNSIGNED_BYTE"]]


def _unpack_skips(pixels, rows, row_length, alignment):
    return [["glPixelStorei", "GL_UNPACK_" + p, v] for p, v in (
        ("SKIP_PIXELS", pixels), ("SKIP_ROWS", rows), ("ROW_LENGTH", row_length), ("ALIGNMENT", alignment))]


def _only_in(*box):
    """Fragments kept only in the window box, by the stencil test (a scissor would clip
    the image itself: _mesa_clip_drawpixels); no box: the test off again."""
    if not box:
        return [["glDisable", "GL_STENCIL_TEST"], ["glClearStencil", 0], ["glClear", "GL_STENCIL_BUFFER_BIT"]]
    return [["glEnable", "GL_SCISSOR_TEST"], ["glScissor", *box], ["glClearStencil", 1],
            ["glClear", "GL_STENCIL_BUFFER_BIT"], ["glDisable", "GL_SCISSOR_TEST"], ["glEnable", "GL_STENCIL_TEST"],
            ["glStencilFunc", "GL_EQUAL", 1, 0xFF]]


_DEPTH16 = {"np": [[(x * 4111 + y * 977 + x * y * 31) % 65536 for x in range(N)] for y in range(N)], "dtype": "uint16"}
_BITS = {"np": [(k * 89 + 41) % 256 for k in range(64)], "dtype": "uint8"}
VALUE_CASES = [
    ("teximage_scale_bias", SCALE_BIAS + _TEX + [["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA8", N, N, 0, "GL_RGBA",
                                                  "GL_UNSIGNED_BYTE", RAMP]] + _GET_TEX),
    ("teximage_maps_subimage", MAPS_3_5_1_16 + _pt(("GL_MAP_COLOR", 1)) + _TEX
     + [["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA8", N, N, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", RAMP]]
     + MAPS_256_2_7_255 + [["glTexSubImage2D", "GL_TEXTURE_2D", 0, 2, 3, 8, 8, "GL_RGBA", "GL_FLOAT",
                            {"np": [[[x / 8, y / 8, 0.5, 1.0] for x in range(8)] for y in range(8)], "dtype": "float32"}]]
     + _GET_TEX),
    ("teximage_color_index", _pt(("GL_INDEX_SHIFT", 1), ("GL_INDEX_OFFSET", -3), ("GL_RED_SCALE", 0.5))
     + [_map("I_TO_R", 4, 9), _map("I_TO_G", 8, 10), _map("I_TO_B", 1, 11), _map("I_TO_A", 256, 12)] + _TEX
     + [["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA8", N, N, 0, "GL_COLOR_INDEX", "GL_UNSIGNED_BYTE", _STENCIL]] + _GET_TEX),
    # glGetTexImage of an RGBA8 texture as bytes: Mesa 22.3 leaves the operations out
    # (though GL 1.5 6.1.4 packs through them)
    ("gettexImage_scale_bias_maps", _TEX + [["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA8", N, N, 0, "GL_RGBA",
                                             "GL_UNSIGNED_BYTE", RAMP]] + SCALE_BIAS
     + [["=glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE"]] + MAPS_3_5_1_16 + _pt(("GL_MAP_COLOR", 1))
     + [["=glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGB", "GL_UNSIGNED_BYTE"], ["glTexImage2D", "GL_TEXTURE_2D", 0,
        "GL_LUMINANCE", N, N, 0, "GL_LUMINANCE", "GL_UNSIGNED_BYTE", LUM]] + RESET + _pt(("GL_ALPHA_BIAS", -0.5), ("GL_GREEN_SCALE", 0.5))
     + [["=glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE"]] + RESET),
    # stencil: shift (positive, negative), offset and GL_MAP_STENCIL on glDrawPixels and glReadPixels
    ("stencil_draw_shift_offset", [["glClear", "GL_STENCIL_BUFFER_BIT"]] + _pt(("GL_INDEX_SHIFT", 2), ("GL_INDEX_OFFSET", 5))
     + _draw("GL_STENCIL_INDEX", "GL_UNSIGNED_BYTE", _STENCIL) + RESET + _READ_STENCIL
     + _pt(("GL_INDEX_SHIFT", -3), ("GL_INDEX_OFFSET", -1)) + _draw("GL_STENCIL_INDEX", "GL_UNSIGNED_BYTE", _STENCIL)
     + RESET + _READ_STENCIL + _pt(("GL_INDEX_SHIFT", 3), ("GL_INDEX_OFFSET", 1)) + _READ_STENCIL),
    ("stencil_map", [["glPixelMapfv", "GL_PIXEL_MAP_S_TO_S", 8, [3, 200, 7, 1, 0, 255, 300, 42.4]]] + _pt(("GL_MAP_STENCIL", 1))
     + _draw("GL_STENCIL_INDEX", "GL_UNSIGNED_BYTE", _STENCIL) + RESET + _READ_STENCIL
     + _pt(("GL_MAP_STENCIL", 1), ("GL_INDEX_SHIFT", -1), ("GL_INDEX_OFFSET", 2)) + _READ_STENCIL
     + [["=glReadPixels", 0, 0, 4, 4, "GL_STENCIL_INDEX", "GL_FLOAT"]]),
    # GL_COLOR_INDEX images through the I_TO_R/G/B/A maps (shift and offset first)
    ("draw_color_index", _pt(("GL_INDEX_SHIFT", 1), ("GL_INDEX_OFFSET", -3))
     + [_map("I_TO_R", 4, 9), _map("I_TO_G", 8, 10), _map("I_TO_B", 1, 11), _map("I_TO_A", 256, 12)]
     + _draw("GL_COLOR_INDEX", "GL_UNSIGNED_BYTE", _STENCIL) + RESET),
    ("draw_color_index_scale_map", _pt(("GL_INDEX_SHIFT", -2), ("GL_RED_SCALE", 0.5), ("GL_MAP_COLOR", 1))
     + [_map("I_TO_R", 64, 1), _map("I_TO_G", 2, 2), _map("I_TO_B", 16, 3), _map("I_TO_A", 4, 4), _map("R_TO_R", 5, 5)]
     + _draw("GL_COLOR_INDEX", "GL_UNSIGNED_BYTE", _STENCIL) + RESET),
    # luminance reads: L = R + G + B clamped (readpix.c, _mesa_pack_luminance_from_rgba_float),
    # after the transfer operations
    ("read_luminance", DRAW + [["=glReadPixels", 0, 0, N, N, f, t] for f in ("GL_LUMINANCE", "GL_LUMINANCE_ALPHA")
                               for t in ("GL_UNSIGNED_BYTE", "GL_FLOAT")]
     + [["=glReadPixels", 0, 0, 3, 2, "GL_RED", "GL_FLOAT"]] + SCALE_BIAS
     + [["=glReadPixels", 1, 2, 9, 5, f, t] for f in ("GL_LUMINANCE", "GL_LUMINANCE_ALPHA")
        for t in ("GL_UNSIGNED_BYTE", "GL_FLOAT")] + RESET),
    # Colour indices (GL_BITMAP: 0 / 1) as st's drawpixels texstore reads them: width *
    # height indices in one run from the image's first pixel (the row padding and row
    # length not applied), then that run as a temporary RGBA image read through the unpack
    # skips and row length once more.  Rows that reach past the temporary are Mesa's
    # uninitialised memory: the stencil test keeps them out.  (Not GL_STENCIL_INDEX bitmaps:
    # libosmesa6 22.3 loops printing "Unsupported format/type: GL_STENCIL_INDEX/...")
    ("draw_bitmap_color_index", [_map("I_TO_R", 2, 1), _map("I_TO_G", 4, 2), _map("I_TO_B", 1, 3), _map("I_TO_A", 2, 4)]
     + [["glWindowPos2i", 1, 2], ["glDrawPixels", 13, 5, "GL_COLOR_INDEX", "GL_BITMAP", _BITS]]
     + _pt(("GL_INDEX_SHIFT", 1), ("GL_INDEX_OFFSET", 1), ("GL_RED_SCALE", 0.5)) + [["glPixelZoom", 1.5, 1.0],
        ["glPixelStorei", "GL_UNPACK_LSB_FIRST", 1], ["glWindowPos2i", 2, 14],
        ["glDrawPixels", 7, 2, "GL_COLOR_INDEX", "GL_BITMAP", _BITS], ["glPixelZoom", 1.0, 1.0]] + RESET
     + _unpack_skips(3, 1, 20, 2) + _only_in(3, 8, 11, 2)
     + [["glWindowPos2i", 3, 8], ["glDrawPixels", 11, 6, "GL_COLOR_INDEX", "GL_BITMAP", _BITS]] + _only_in()
     + [["glDrawPixels", 4, 4, "GL_RGBA", "GL_BITMAP", _BITS], ["?err"]] + _unpack_skips(0, 0, 0, 4)),
    ("draw_color_index_rows", [_map("I_TO_R", 256, 1), _map("I_TO_G", 16, 2), _map("I_TO_A", 8, 3),
                               ["glWindowPos2i", 0, 1], ["glDrawPixels", 7, 5, "GL_COLOR_INDEX", "GL_UNSIGNED_BYTE",
                                                         _STENCIL]]
     + _unpack_skips(2, 1, 9, 4) + _only_in(6, 7, 5, 2)
     + [["glWindowPos2i", 6, 7], ["glDrawPixels", 5, 6, "GL_COLOR_INDEX", "GL_UNSIGNED_BYTE", _STENCIL]]
     + _only_in() + _unpack_skips(0, 0, 0, 4)),
    ("read_color_index", DRAW + [["=glReadPixels", 0, 0, 2, 2, "GL_COLOR_INDEX", "GL_UNSIGNED_BYTE"], ["?err"]]),
    # glDrawPixels of depth with scale and bias, through the depth test, read back
    ("draw_depth_scale_bias", [["glClear", "GL_DEPTH_BUFFER_BIT"], ["glEnable", "GL_DEPTH_TEST"]]
     + _pt(("GL_DEPTH_SCALE", 0.5), ("GL_DEPTH_BIAS", 0.3))
     + _draw("GL_DEPTH_COMPONENT", "GL_FLOAT", {"np": [[(x * 16 + y) / 200.0 for x in range(N)] for y in range(N)],
                                                 "dtype": "float32"})
     + RESET + _draw("GL_DEPTH_COMPONENT", "GL_UNSIGNED_BYTE", LUM, 3, 3)
     # values that clamp at both ends (GL_ALWAYS: every one is written)
     + [["glDepthFunc", "GL_ALWAYS"]] + _pt(("GL_DEPTH_SCALE", 3.0), ("GL_DEPTH_BIAS", -0.9))
     + _draw("GL_DEPTH_COMPONENT", "GL_FLOAT", {"np": [[((x * 4000 + y * 1500) % 65536) / 65535.0 for x in range(N)]
                                                         for y in range(N)], "dtype": "float32"}, 7, 5) + RESET
     + [["=glReadPixels", 0, 0, N, N, "GL_DEPTH_COMPONENT", "GL_FLOAT"]]),
    # GL_UNSIGNED_SHORT depth images with scale and bias: through st's Z16 texture
    # (each image a new array: st's drawpixels cache would reuse the texture of an array
    # drawn before, whatever the transfer state)
    ("draw_depth_ushort_scale_bias", [["glClear", "GL_DEPTH_BUFFER_BIT"], ["glEnable", "GL_DEPTH_TEST"],
                                      ["glDepthFunc", "GL_ALWAYS"]] + _pt(("GL_DEPTH_SCALE", 0.7), ("GL_DEPTH_BIAS", 0.13))
     + _draw("GL_DEPTH_COMPONENT", "GL_UNSIGNED_SHORT", _DEPTH16, 6, 4)
     + _pt(("GL_DEPTH_SCALE", 1.3), ("GL_DEPTH_BIAS", -0.2))
     + _draw("GL_DEPTH_COMPONENT", "GL_UNSIGNED_SHORT", dict(_DEPTH16), 9, 9) + RESET
     + [["=glReadPixels", 0, 0, N, N, "GL_DEPTH_COMPONENT", "GL_UNSIGNED_INT"]]),
    # depth: the depth test writes z, read back with scale and bias (GL_FLOAT and GL_UNSIGNED_INT)
    ("depth_read_scale_bias", [["glClear", "GL_DEPTH_BUFFER_BIT"], ["glEnable", "GL_DEPTH_TEST"], ["glBegin", "GL_TRIANGLES"], ["glVertex3f", -1, -1, -0.8],
                               ["glVertex3f", 1, -1, 0.3], ["glVertex3f", -1, 1, 0.9], ["glEnd"]]
     + _pt(("GL_DEPTH_SCALE", 1.7), ("GL_DEPTH_BIAS", -0.2))
     + [["=glReadPixels", 0, 0, N, N, "GL_DEPTH_COMPONENT", "GL_FLOAT"],
        ["=glReadPixels", 0, 0, 6, 6, "GL_DEPTH_COMPONENT", "GL_UNSIGNED_INT"]]
     + _pt(("GL_DEPTH_SCALE", 0.5), ("GL_DEPTH_BIAS", 0.0))
     + [["=glReadPixels", 0, 0, 6, 6, "GL_DEPTH_COMPONENT", "GL_UNSIGNED_SHORT"]]),
]


def _pixel_program(ops):
    return {"size": [N, N], "ops": [["glClearColor", 0.2, 0.4, 0.6, 0.8], ["glClear", "GL_COLOR_BUFFER_BIT"]]
            + ops + [["?err"], ["?pixels"], ["=glReadPixels", 0, 0, N, N, "GL_RGBA", "GL_FLOAT"], ["?err"]]}


@pytest.fixture(scope="module")
def pixels():
    from test_gl_errors import run_on_mesa, run_on_ours
    programs = [_pixel_program(ops) for _, ops in PIXEL_CASES + VALUE_CASES]
    return run_on_mesa(programs), run_on_ours(programs)


@pytest.mark.parametrize("name", [c[0] for c in PIXEL_CASES + VALUE_CASES])
def test_pixels_match_mesa(pixels, name):
    """The framebuffer (read with the case's transfer state: read_* cases test glReadPixels
    that way), texture images, stencil and depth values: byte for byte Mesa's."""
    k = [c[0] for c in PIXEL_CASES + VALUE_CASES].index(name)
    assert_same_results(pixels[0][k], pixels[1][k], name)


_OTHER_DEPTH = {"GL_UNSIGNED_BYTE": "uint8", "GL_BYTE": "int8", "GL_SHORT": "int16", "GL_INT": "int32", "GL_UNSIGNED_INT": "uint32"}


def test_other_integer_depth_images_near_mesa():
    """Depth images of the other integer types in glDrawPixels with a scale and bias: each
    depth within two 24-bit steps of Mesa's (the depth textures st stores them in are
    not reproduced to the step), where GL's own signed normalisation (v / max) is off by
    thousands of steps."""
    from test_gl_errors import run_on_mesa, run_on_ours
    rng = np.random.default_rng(4)
    progs = []
    for t, dt in _OTHER_DEPTH.items():
        info = np.iinfo(dt)
        vals = rng.integers(info.min, info.max, N * N, endpoint=True, dtype=np.int64)
        vals[:4] = [0, 1, info.max, info.min]
        img = {"np": vals.reshape(N, N).tolist(), "dtype": dt}
        progs.append({"size": [N, N], "ops": [["glClear", "GL_DEPTH_BUFFER_BIT"], ["glEnable", "GL_DEPTH_TEST"],
                                              ["glDepthFunc", "GL_ALWAYS"]]
                      + _pt(("GL_DEPTH_SCALE", 0.6), ("GL_DEPTH_BIAS", 0.1)) + _draw("GL_DEPTH_COMPONENT", t, img) + RESET
                      + [["=glReadPixels", 0, 0, N, N, "GL_DEPTH_COMPONENT", "GL_UNSIGNED_INT"], ["?err"]]})
    mesa, ours = run_on_mesa(progs), run_on_ours(progs)
    for t, m, o in zip(_OTHER_DEPTH, mesa, ours):
        zm, zo = [np.array([r for r in rec if "value" in r][-1]["value"], np.int64).reshape(-1) >> 8 for rec in (m, o)]
        assert zm.shape == zo.shape == (N * N,) and len(set(zm.tolist())) > N, t
        assert np.abs(zm - zo).max() <= 2, t
