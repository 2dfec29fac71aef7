"""Pixel buffer objects (api/pbo.py), glMapBufferRange / glFlushMappedBufferRange and
glCopyBufferSubData (api/buffers.py), checked against real Mesa with the call programs of
test_gl_errors.py: every GL error, every return as PyOpenGL gives it, the bytes a pack
leaves in the buffer (glGetBufferSubData) and the pixels an unpack draws."""
import numpy as np
import pytest

import pyfixedgl
import pyfixedgl.GL as G
from test_gl_errors import assert_same_results, run_on_mesa, run_on_ours

SIZE = [8, 6]
PACK, UNPACK = "GL_PIXEL_PACK_BUFFER", "GL_PIXEL_UNPACK_BUFFER"
ERR = ["?err"]
# a framebuffer of four coloured rectangles (exact colours), depth and stencil set in part
SCENE = [["glClearColor", 0.2, 0.4, 0.6, 1.0], ["glClearStencil", 3],
         ["glClear", "GL_COLOR_BUFFER_BIT"], ["glClear", "GL_DEPTH_BUFFER_BIT"], ["glClear", "GL_STENCIL_BUFFER_BIT"],
         ["glEnable", "GL_DEPTH_TEST"], ["glDepthFunc", "GL_ALWAYS"],
         ["glColor4ub", 255, 0, 128, 64], ["glRectf", -1, -1, 0, 0], ["glColor4ub", 10, 200, 30, 255],
         ["glRectf", 0, 0, 1, 1], ["glDisable", "GL_DEPTH_TEST"]]


def _buffer(target, size, data=None, usage="GL_STREAM_READ"):
    return [["glGenBuffers", 1], ["glBindBuffer", target, 1], ["glBufferData", target, size, data, usage]]


def _contents(target, size):
    return [["=glGetBufferSubData", target, 0, size]]


RAMP = {"np": [(7 * k + 3) % 256 for k in range(256)], "dtype": "uint8"}
_STIPPLE = {"np": [(k * 53 + 17) % 256 for k in range(128)], "dtype": "uint8"}
PACK_CASES = {
    "read_rgba_offset": [["=glReadPixels", 1, 1, 3, 2, "GL_RGBA", "GL_UNSIGNED_BYTE", 8], ERR],
    "read_void_p_offset": [["=glReadPixels", 2, 0, 4, 4, "GL_RGBA", "GL_UNSIGNED_BYTE", {"vp": 16}], ERR],
    "read_rgb_alignment_4": [["=glReadPixels", 0, 0, 3, 3, "GL_RGB", "GL_UNSIGNED_BYTE", 0], ERR],
    "read_pack_state": [["glPixelStorei", "GL_PACK_ALIGNMENT", 8], ["glPixelStorei", "GL_PACK_ROW_LENGTH", 5],
                        ["glPixelStorei", "GL_PACK_SKIP_ROWS", 1], ["glPixelStorei", "GL_PACK_SKIP_PIXELS", 2],
                        ["=glReadPixels", 3, 2, 3, 3, "GL_RGB", "GL_UNSIGNED_BYTE", 4], ERR],
    "read_float": [["=glReadPixels", 0, 2, 2, 2, "GL_RGBA", "GL_FLOAT", 16], ERR],
    "read_depth_stencil": [["=glReadPixels", 0, 0, 3, 2, "GL_DEPTH_COMPONENT", "GL_UNSIGNED_INT", 0], ERR,
                           ["=glReadPixels", 2, 2, 4, 3, "GL_STENCIL_INDEX", "GL_UNSIGNED_BYTE", 200], ERR],
    "read_swap_bytes": [["glPixelStorei", "GL_PACK_SWAP_BYTES", 1],
                        ["=glReadPixels", 0, 0, 2, 1, "GL_DEPTH_COMPONENT", "GL_UNSIGNED_SHORT", 2], ERR],
    "read_past_end": [["=glReadPixels", 0, 0, 4, 4, "GL_RGBA", "GL_UNSIGNED_BYTE", 200], ERR],
    "read_empty_past_end": [["=glReadPixels", 0, 0, 0, 4, "GL_RGBA", "GL_UNSIGNED_BYTE", 900], ERR],
    "read_misaligned_float": [["=glReadPixels", 0, 0, 1, 1, "GL_RGBA", "GL_FLOAT", 2], ERR],
    "read_bad_enum_first": [["=glReadPixels", 0, 0, 4, 4, "GL_RGBA", 0x1234, 900], ERR],
    "read_mapped": [["glMapBuffer", PACK, "GL_READ_ONLY"], ["=glReadPixels", 0, 0, 1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE", 0],
                    ERR, ["glUnmapBuffer", PACK]],
    # no array: PyOpenGL's own array's address is an offset far past the buffer's end
    "own_array": [["=glReadPixels", 0, 0, 2, 2, "GL_RGBA", "GL_UNSIGNED_BYTE"], ERR,
                  ["=glReadPixels", 0, 0, 2, 2, "GL_RGBA", "GL_FLOAT"], ERR,
                  ["=glReadPixels", 0, 0, 2, 2, "GL_DEPTH_COMPONENT", "GL_FLOAT"], ERR,
                  ["=glReadPixels", 0, 0, 0, 2, "GL_RGBA", "GL_UNSIGNED_BYTE"], ERR,
                  ["=glGetPolygonStipple"], ERR, ["=glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE"], ERR,
                  ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 1, 1, 0, "GL_RGB", "GL_UNSIGNED_BYTE", None],
                  ["=glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE"], ERR],
    "get_tex_image": [["glPixelStorei", "GL_UNPACK_ALIGNMENT", 1],
                      ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 2, 2, 0, "GL_RGB", "GL_UNSIGNED_BYTE",
                       {"np": list(range(10, 22)), "dtype": "uint8"}],
                      ["=glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE", 12], ERR,
                      ["=glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE", 250], ERR],
    # glGetPolygonStipple: the pattern's 32 rows of 4 bytes at the offset, through the pack
    # state (a skip of 3 pixels: each row's first and last byte rewritten, their other
    # bits zeros, _mesa_pack_bitmap); an int offset is PyOpenGL's ctypes error
    "get_polygon_stipple": [["glBufferSubData", PACK, 0, 256, RAMP], ["glPolygonStipple", _STIPPLE]]
    + [["=glGetPolygonStipple", {"vp": 16}], ERR] + _contents(PACK, 256)
    + [["=glGetPolygonStipple", {"vp": 128}], ERR, ["=glGetPolygonStipple", {"vp": 129}], ERR,
       ["glGetPolygonStipple", 8], ERR] + _contents(PACK, 256)
    + [["glPixelStorei", "GL_PACK_LSB_FIRST", 1], ["glPixelStorei", "GL_PACK_ALIGNMENT", 2],
       ["glPixelStorei", "GL_PACK_ROW_LENGTH", 40], ["glPixelStorei", "GL_PACK_SKIP_ROWS", 1],
       ["glPixelStorei", "GL_PACK_SKIP_PIXELS", 11], ["glBufferSubData", PACK, 0, 256, RAMP],
       ["=glGetPolygonStipple", {"vp": 4}], ERR, ["glPixelStorei", "GL_PACK_LSB_FIRST", 0],
       ["glPixelStorei", "GL_PACK_SKIP_PIXELS", 0], ["=glGetPolygonStipple", {"vp": 21}], ERR]
    + _contents(PACK, 256)
    + [["glMapBuffer", PACK, "GL_READ_ONLY"], ["=glGetPolygonStipple", {"vp": 0}], ERR, ["glUnmapBuffer", PACK]],
}
_STIPPLE_AT_0 = [["glBufferSubData", UNPACK, 0, 128, {"np": [0xCC, 0x33, 0xF0, 0x0F] * 32, "dtype": "uint8"}]]
UNPACK_CASES = {
    "draw_pixels": [["glWindowPos2i", 1, 1], ["glDrawPixels", 4, 3, "GL_RGBA", "GL_UNSIGNED_BYTE", {"vp": 8}], ERR],
    "draw_pixels_int_offset": [["glWindowPos2i", 0, 2], ["glDrawPixels", 2, 2, "GL_RGB", "GL_UNSIGNED_BYTE", 5], ERR,
                               ["glDrawPixels", 2, 2, "GL_RGB", "GL_UNSIGNED_BYTE", {"vp": 5}], ERR],
    "draw_pixels_null": [["glWindowPos2i", 3, 0], ["glDrawPixels", 3, 3, "GL_LUMINANCE", "GL_UNSIGNED_BYTE", None], ERR],
    "draw_pixels_unpack_state": [["glPixelStorei", "GL_UNPACK_ROW_LENGTH", 6], ["glPixelStorei", "GL_UNPACK_SKIP_ROWS", 2],
                                 ["glPixelStorei", "GL_UNPACK_SKIP_PIXELS", 1], ["glWindowPos2i", 2, 1],
                                 ["glDrawPixels", 4, 4, "GL_RGBA", "GL_UNSIGNED_BYTE", {"vp": 4}], ERR],
    "draw_pixels_past_end": [["glWindowPos2i", 0, 0], ["glDrawPixels", 8, 8, "GL_RGBA", "GL_UNSIGNED_BYTE", {"vp": 4}], ERR],
    "draw_pixels_misaligned": [["glWindowPos2i", 0, 0], ["glDrawPixels", 2, 2, "GL_RGBA", "GL_UNSIGNED_SHORT", {"vp": 3}],
                               ERR],
    "draw_pixels_mapped": [["glMapBuffer", UNPACK, "GL_READ_ONLY"], ["glWindowPos2i", 0, 0],
                           ["glDrawPixels", 1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE", None], ERR, ["glUnmapBuffer", UNPACK]],
    "draw_pixels_invalid_raster_pos": [["glRasterPos3f", 0, 0, 5], ["glDrawPixels", 8, 8, "GL_RGBA", "GL_UNSIGNED_BYTE",
                                                                    {"vp": 4}], ERR],
    "bitmap": [["glPixelStorei", "GL_UNPACK_ALIGNMENT", 1], ["glWindowPos2i", 1, 1],
               ["glBitmap", 6, 4, 0, 0, 1, 0, {"vp": 20}], ["glBitmap", 6, 4, 0, 0, 0, 0, 21], ERR,
               ["glBitmap", 6, 4, 0, 0, 0, 0, {"vp": 21}], ERR],
    "bitmap_past_end": [["glWindowPos2i", 1, 1], ["glBitmap", 16, 40, 0, 0, 0, 0, {"vp": 250}], ERR,
                        ["=glGetFloatv", "GL_CURRENT_RASTER_POSITION"]],
    "polygon_stipple": _STIPPLE_AT_0 + [["glPolygonStipple", None], ERR, ["glEnable", "GL_POLYGON_STIPPLE"],
                                        ["glRectf", -1, -1, 1, 1]],
    "polygon_stipple_past_end": [["glPolygonStipple", {"vp": 200}], ERR],
    "tex_image": [["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 2, 2, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", {"vp": 12}], ERR,
                  ["glTexSubImage2D", "GL_TEXTURE_2D", 0, 1, 0, 1, 2, "GL_RGB", "GL_UNSIGNED_BYTE", 100], ERR,
                  ["glTexSubImage2D", "GL_TEXTURE_2D", 0, 1, 0, 1, 2, "GL_RGB", "GL_UNSIGNED_BYTE", {"vp": 100}], ERR,
                  ["glBindBuffer", UNPACK, 0], ["=glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE"]],
    "tex_image_1d": [["glTexImage1D", "GL_TEXTURE_1D", 0, "GL_RGB", 4, 0, "GL_RGB", "GL_UNSIGNED_BYTE", {"vp": 7}], ERR,
                     ["glTexSubImage1D", "GL_TEXTURE_1D", 0, 1, 2, "GL_RGBA", "GL_UNSIGNED_BYTE", {"vp": 30}], ERR,
                     ["glBindBuffer", UNPACK, 0], ["=glGetTexImage", "GL_TEXTURE_1D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE"]],
    "tex_image_errors": [["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 8, 8, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", {"vp": 4}], ERR,
                         ["=glGetTexLevelParameteriv", "GL_TEXTURE_2D", 0, "GL_TEXTURE_WIDTH"],
                         ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 2, 2, 0, "GL_RGBA", "GL_UNSIGNED_SHORT", {"vp": 1}], ERR,
                         ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 2, 2, 0, 0x1234, "GL_UNSIGNED_BYTE", {"vp": 1}], ERR,
                         ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 2, 2, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", None], ERR,
                         ["glTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 2, 2, "GL_RGBA", "GL_UNSIGNED_BYTE", {"vp": 250}], ERR,
                         ["glMapBuffer", UNPACK, "GL_READ_ONLY"],
                         ["glTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE", None], ERR,
                         ["glUnmapBuffer", UNPACK]],
}
BINDINGS = [["=glGetIntegerv", p] for p in ("GL_PIXEL_PACK_BUFFER_BINDING", "GL_PIXEL_UNPACK_BUFFER_BINDING",
                                            "GL_COPY_READ_BUFFER", "GL_COPY_WRITE_BUFFER", "GL_ARRAY_BUFFER_BINDING")]
MAP_PARAMS = [["=glGetBufferParameteriv", "GL_ARRAY_BUFFER", p] for p in (
    "GL_BUFFER_ACCESS", "GL_BUFFER_MAPPED", "GL_BUFFER_ACCESS_FLAGS", "GL_BUFFER_MAP_OFFSET", "GL_BUFFER_MAP_LENGTH")]
A = "GL_ARRAY_BUFFER"
W, R, FE = "GL_MAP_WRITE_BIT", "GL_MAP_READ_BIT", 0x12       # (FE: write | flush explicit)
BUFFER_OPS = (
    [["glGenBuffers", 3], ["glBindBuffer", A, 1], ["glBufferData", A, 64, RAMP, "GL_STATIC_DRAW"]] + MAP_PARAMS
    + [["@glMapBufferRange", A, 8, 16, W], ERR] + MAP_PARAMS + [["?poke", 2, [1, 2, 3]], ["?peek", 0, 6]]
    + [["=glMapBufferRange", A, 0, 4, R], ERR, ["=glMapBuffer", A, "GL_READ_ONLY"], ERR]
    + [["glFlushMappedBufferRange", A, 0, 4], ERR, ["=glUnmapBuffer", A]] + MAP_PARAMS
    + [["=glGetBufferSubData", A, 0, 32]]
    + [["=glMapBufferRange", A, -1, 4, R], ERR, ["=glMapBufferRange", A, 0, -4, R], ERR,
       ["=glMapBufferRange", A, 0, 0, R], ERR, ["=glMapBufferRange", A, 0, 4, 0x100], ERR,
       ["=glMapBufferRange", A, 0, 4, "GL_MAP_INVALIDATE_RANGE_BIT"], ERR,
       ["=glMapBufferRange", A, 0, 4, 0x5], ERR, ["=glMapBufferRange", A, 0, 4, 0x11], ERR,
       ["=glMapBufferRange", A, 60, 8, R], ERR, ["=glMapBufferRange", 0x1234, 0, 4, R], ERR,
       ["=glMapBufferRange", "GL_ELEMENT_ARRAY_BUFFER", 0, 4, R], ERR]
    + [["@glMapBufferRange", A, 4, 20, FE], ERR] + MAP_PARAMS
    + [["glFlushMappedBufferRange", A, 0, 20], ERR, ["glFlushMappedBufferRange", A, 0, 21], ERR,
       ["glFlushMappedBufferRange", A, -1, 2], ERR, ["glFlushMappedBufferRange", A, 2, -2], ERR,
       ["glFlushMappedBufferRange", 0x1234, 0, 2], ERR, ["?poke", 0, [9, 9]], ["glFlushMappedBufferRange", A, 0, 2], ERR,
       ["glUnmapBuffer", A], ["glFlushMappedBufferRange", A, 0, 2], ERR]
    + [["@glMapBufferRange", A, 0, 64, 0xA], ERR, ["?poke", 60, [5]], ["glUnmapBuffer", A],
       ["=glGetBufferSubData", A, 56, 8]]
    # glCopyBufferSubData
    + [["glBindBuffer", "GL_COPY_READ_BUFFER", 1], ["glBindBuffer", "GL_COPY_WRITE_BUFFER", 2],
       ["glBufferData", "GL_COPY_WRITE_BUFFER", 16, None, "GL_STATIC_DRAW"]] + BINDINGS
    + [["glCopyBufferSubData", "GL_COPY_READ_BUFFER", "GL_COPY_WRITE_BUFFER", 3, 2, 10], ERR,
       ["=glGetBufferSubData", "GL_COPY_WRITE_BUFFER", 0, 16],
       ["glCopyBufferSubData", "GL_COPY_READ_BUFFER", "GL_COPY_WRITE_BUFFER", 0, 8, 9], ERR,
       ["glCopyBufferSubData", "GL_COPY_READ_BUFFER", "GL_COPY_WRITE_BUFFER", 60, 0, 5], ERR,
       ["glCopyBufferSubData", "GL_COPY_READ_BUFFER", "GL_COPY_WRITE_BUFFER", -1, 0, 1], ERR,
       ["glCopyBufferSubData", "GL_COPY_READ_BUFFER", "GL_COPY_WRITE_BUFFER", 0, 0, -1], ERR,
       ["glCopyBufferSubData", "GL_COPY_READ_BUFFER", "GL_COPY_READ_BUFFER", 0, 4, 8], ERR,
       ["glCopyBufferSubData", "GL_COPY_READ_BUFFER", "GL_COPY_READ_BUFFER", 0, 8, 8], ERR,
       ["glCopyBufferSubData", "GL_COPY_READ_BUFFER", 0x1234, 0, 8, 8], ERR,
       ["glCopyBufferSubData", "GL_COPY_READ_BUFFER", "GL_PIXEL_PACK_BUFFER", 0, 8, 8], ERR,
       ["glMapBuffer", "GL_COPY_WRITE_BUFFER", "GL_READ_ONLY"],
       ["glCopyBufferSubData", "GL_COPY_READ_BUFFER", "GL_COPY_WRITE_BUFFER", 0, 0, 1], ERR,
       ["glUnmapBuffer", "GL_COPY_WRITE_BUFFER"],
       ["glCopyBufferSubData", "GL_COPY_READ_BUFFER", "GL_COPY_READ_BUFFER", 0, 32, 16], ERR,
       ["=glGetBufferSubData", "GL_COPY_READ_BUFFER", 0, 64]]
    # the pixel bindings, and deleting a bound buffer
    + [["glBindBuffer", PACK, 3], ["glBindBuffer", UNPACK, 2]] + BINDINGS
    + [["glPushClientAttrib", "GL_CLIENT_VERTEX_ARRAY_BIT"], ["glBindBuffer", PACK, 1], ["glPopClientAttrib"]] + BINDINGS
    + [["glDeleteBuffers", 2, [2, 3]]] + BINDINGS
)


def _programs():
    progs = [{"size": SIZE, "ops": SCENE + _buffer(PACK, 256) + ops + _contents(PACK, 256)}
             for ops in PACK_CASES.values()]
    progs += [{"size": SIZE, "ops": _buffer(UNPACK, 256, RAMP, "GL_STATIC_DRAW") + ops
               + [["glBindBuffer", UNPACK, 0], ["?pixels"]]} for ops in UNPACK_CASES.values()]
    progs.append({"size": SIZE, "ops": BUFFER_OPS})
    return progs


@pytest.fixture(scope="module")
def both():
    progs = _programs()
    return run_on_mesa(progs), run_on_ours(progs)


@pytest.mark.parametrize("k, name", enumerate(PACK_CASES))
def test_pack_buffer_matches_mesa(both, k, name):
    assert_same_results(both[0][k], both[1][k], name)


@pytest.mark.parametrize("k, name", enumerate(UNPACK_CASES, len(PACK_CASES)))
def test_unpack_buffer_matches_mesa(both, k, name):
    assert_same_results(both[0][k], both[1][k], name)


def test_map_range_and_copy_match_mesa(both):
    assert_same_results(both[0][-1], both[1][-1], "buffers")


def test_pack_buffer_error_raises_naming_the_function():
    pyfixedgl.Context(4, 4)
    G.glBindBuffer(G.GL_PIXEL_PACK_BUFFER, 1)
    G.glBufferData(G.GL_PIXEL_PACK_BUFFER, 8, None, G.GL_STREAM_READ)
    with pytest.raises(G.GLError) as e:
        G.glReadPixels(0, 0, 4, 4, G.GL_RGBA, G.GL_UNSIGNED_BYTE, 0)
    assert e.value.err == G.GL_INVALID_OPERATION and "glReadPixels" in str(e.value)
    assert G.glGetError() == G.GL_NO_ERROR
    assert not np.asarray(G.glGetBufferSubData(G.GL_PIXEL_PACK_BUFFER, 0, 8)).any()   # (nothing written)


def test_unpack_buffer_read_at_display_list_compile_time():
    """dlist.c save_DrawPixels unpacks from the buffer when compiling: a later change of
    the buffer does not change the list."""
    G.ERROR_CHECKING = False
    try:
        pyfixedgl.Context(4, 4)
        G.glBindBuffer(G.GL_PIXEL_UNPACK_BUFFER, 1)
        G.glBufferData(G.GL_PIXEL_UNPACK_BUFFER, 4, np.array([255, 0, 0, 255], np.uint8), G.GL_STATIC_DRAW)
        G.glNewList(1, G.GL_COMPILE)
        G.glRasterPos2i(0, 0)
        G.glDrawPixels(1, 1, G.GL_RGBA, G.GL_UNSIGNED_BYTE, None)
        G.glEndList()
        G.glBufferSubData(G.GL_PIXEL_UNPACK_BUFFER, 0, 4, np.array([0, 255, 0, 255], np.uint8))
        G.glCallList(1)
        G.glBindBuffer(G.GL_PIXEL_UNPACK_BUFFER, 0)
        px = np.frombuffer(G.glReadPixels(2, 2, 1, 1, G.GL_RGBA, G.GL_UNSIGNED_BYTE), np.uint8)   # (the window centre)
        assert px.tolist() == [255, 0, 0, 255] and G.glGetError() == 0
    finally:
        G.ERROR_CHECKING = True
