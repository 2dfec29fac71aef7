"""Buffer objects (GL 1.5 / ARB_vertex_buffer_object): names, bindings, data, errors and
what PyOpenGL returns, checked against real Mesa with the call programs of
test_gl_errors.py (one Mesa subprocess for this file); drawing from buffers is in
conformance/scenes/buffers.py and conformance/programs/vbo_tutorial.py.  Plus, on
pyfixedgl: GLError naming the function, display lists, the OpenGL.arrays.vbo shim."""
import numpy as np
import pytest

from test_gl_errors import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_NO_ERROR,
                            assert_same_drawing, assert_same_results, run_drawings)
from test_texture import _errors, gl, run_both  # noqa: F401  (gl: the pyfixedgl fixture)

BINDINGS = [["=glGetIntegerv", p] for p in (
    "GL_ARRAY_BUFFER_BINDING", "GL_ELEMENT_ARRAY_BUFFER_BINDING", "GL_VERTEX_ARRAY_BUFFER_BINDING",
    "GL_NORMAL_ARRAY_BUFFER_BINDING", "GL_COLOR_ARRAY_BUFFER_BINDING", "GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING")]


def _param(pname, target="GL_ARRAY_BUFFER"):
    return ["=glGetBufferParameteriv", target, pname]


PARAMS = [_param(p) for p in ("GL_BUFFER_SIZE", "GL_BUFFER_USAGE", "GL_BUFFER_ACCESS", "GL_BUFFER_MAPPED")]
F32 = {"np": [1.5, -2.0, 3.25, 4.0], "dtype": "float32"}
U16 = {"np": [1, 2, 3, 65535, 7], "dtype": "uint16"}
BIND1 = [["glBindBuffer", "GL_ARRAY_BUFFER", 1]]

CASES = [
    ("gen_returns", [], [[["=glGenBuffers", 1]], [["=glGenBuffers", 3]], [["=glGenBuffers", 1]]]),
    ("is_buffer_after_gen_and_bind", [["glGenBuffers", 2]],
     [[["=glIsBuffer", 1], ["=glIsBuffer", 2], ["=glIsBuffer", 0]],
      BIND1 + [["=glIsBuffer", 1], ["=glIsBuffer", 2]],
      [["glBindBuffer", "GL_ELEMENT_ARRAY_BUFFER", 7], ["=glIsBuffer", 7], ["=glGenBuffers", 1]],
      [["glBindBuffer", "GL_ARRAY_BUFFER", 0], ["=glIsBuffer", 1]]]),
    ("bind_bad_target", BIND1, [[["glBindBuffer", 0x1234, 2]], [["glBindBuffer", "GL_ARRAY_BUFFER_BINDING", 2]]]),
    ("buffer_data_errors", [],
     [[["glBufferData", "GL_ARRAY_BUFFER", 4, F32, "GL_STATIC_DRAW"]],
      [["glBufferData", 0x1234, 4, F32, "GL_STATIC_DRAW"]],
      BIND1 + [["glBufferData", "GL_ARRAY_BUFFER", -1, F32, "GL_STATIC_DRAW"]] + PARAMS,
      [["glBufferData", "GL_ARRAY_BUFFER", 8, F32, 0x1234]] + PARAMS,
      [["glBufferData", "GL_ARRAY_BUFFER", 8, F32, "GL_STREAM_COPY"]] + PARAMS,
      [["glBindBuffer", "GL_ARRAY_BUFFER", 0], ["glBufferData", "GL_ARRAY_BUFFER", 8, F32, "GL_STATIC_DRAW"]]]),
    ("buffer_parameters", BIND1,
     [PARAMS, [_param(0x1234)], [_param("GL_BUFFER_SIZE", 0x1234)],   # (0x1234: PyOpenGL's KeyError)
      [_param("GL_BUFFER_SIZE", "GL_ELEMENT_ARRAY_BUFFER")]]),
    ("data_forms_and_read_back", BIND1,
     [[["glBufferData", "GL_ARRAY_BUFFER", 16, F32, "GL_DYNAMIC_DRAW"],
       ["=glGetBufferSubData", "GL_ARRAY_BUFFER", 0, 16], ["=glGetBufferSubData", "GL_ARRAY_BUFFER", 5, 3]] + PARAMS,
      [["glBufferData", "GL_ARRAY_BUFFER", F32, "GL_STATIC_READ"],        # PyOpenGL's (target, data, usage)
       ["=glGetBufferSubData", "GL_ARRAY_BUFFER", 0, 16]] + PARAMS,
      [["glBufferData", "GL_ARRAY_BUFFER", U16, "GL_STREAM_DRAW"],
       ["=glGetBufferSubData", "GL_ARRAY_BUFFER", 0, 10]] + PARAMS,
      [["glBufferData", "GL_ARRAY_BUFFER", 6, {"ct": "GLubyte", "v": [9, 8, 7, 6, 5, 4]}, "GL_DYNAMIC_COPY"],
       ["=glGetBufferSubData", "GL_ARRAY_BUFFER", 0, 6]] + PARAMS,
      [["glBufferData", "GL_ARRAY_BUFFER", 12, None, "GL_STATIC_DRAW"]] + PARAMS,
      [["glBufferSubData", "GL_ARRAY_BUFFER", 4, 8, {"np": [10, 20, 30, 40, 50, 60, 70, 80], "dtype": "uint8"}],
       ["glBufferSubData", "GL_ARRAY_BUFFER", 0, 4, {"np": [0.5], "dtype": "float32"}],
       ["=glGetBufferSubData", "GL_ARRAY_BUFFER", 0, 12]],
      [["glBufferSubData", "GL_ARRAY_BUFFER", 8, {"np": [1, 2], "dtype": "uint16"}],   # (target, offset, data)
       ["=glGetBufferSubData", "GL_ARRAY_BUFFER", 0, 12]]]),
    ("subdata_errors", BIND1 + [["glBufferData", "GL_ARRAY_BUFFER", 16, F32, "GL_STATIC_DRAW"]],
     [[["glBufferSubData", "GL_ARRAY_BUFFER", -1, 4, F32]], [["glBufferSubData", "GL_ARRAY_BUFFER", 0, -4, F32]],
      [["glBufferSubData", "GL_ARRAY_BUFFER", 8, 12, F32]], [["glBufferSubData", 0x1234, 0, 4, F32]],
      [["glBufferSubData", "GL_ELEMENT_ARRAY_BUFFER", 0, 4, F32]],
      [["glBufferSubData", "GL_ARRAY_BUFFER", 16, 0, F32]],
      [["=glGetBufferSubData", "GL_ARRAY_BUFFER", 12, 8]], [["=glGetBufferSubData", "GL_ARRAY_BUFFER", -1, 2]],
      [["=glGetBufferSubData", "GL_ELEMENT_ARRAY_BUFFER", 0, 2]], [["=glGetBufferSubData", 0x1234, 0, 2]],
      [["=glGetBufferSubData", "GL_ARRAY_BUFFER", 0, 16]]]),
    ("map_unmap", BIND1 + [["glBufferData", "GL_ARRAY_BUFFER", 16, F32, "GL_STATIC_DRAW"]],
     [[["=glMapBuffer", "GL_ARRAY_BUFFER", 0x1234]] + PARAMS,
      [["glMapBuffer", "GL_ARRAY_BUFFER", "GL_READ_ONLY"]] + PARAMS,
      [["glMapBuffer", "GL_ARRAY_BUFFER", "GL_READ_WRITE"]],
      [["glBufferSubData", "GL_ARRAY_BUFFER", 0, 4, F32]], [["glGetBufferSubData", "GL_ARRAY_BUFFER", 0, 4]],
      [["=glUnmapBuffer", "GL_ARRAY_BUFFER"]] + PARAMS, [["=glUnmapBuffer", "GL_ARRAY_BUFFER"]],
      [["glMapBuffer", "GL_ARRAY_BUFFER", "GL_WRITE_ONLY"], ["glBufferData", "GL_ARRAY_BUFFER", 4, F32, "GL_STATIC_DRAW"]]
      + PARAMS,
      [["=glMapBuffer", "GL_ELEMENT_ARRAY_BUFFER", "GL_READ_ONLY"]],
      [["glBufferData", "GL_ARRAY_BUFFER", 0, None, "GL_STATIC_DRAW"], ["=glMapBuffer", "GL_ARRAY_BUFFER", "GL_READ_ONLY"]]
      + PARAMS]),
    ("array_bindings", [["glGenBuffers", 2]],
     [BIND1 + [["glVertexPointer", 3, "GL_FLOAT", 0, None], ["glNormalPointer", "GL_FLOAT", 12, {"vp": 12}]],
      [["glBindBuffer", "GL_ARRAY_BUFFER", 2], ["glColorPointer", 4, "GL_UNSIGNED_BYTE", 0, {"vp": 4}],
       ["glTexCoordPointer", 2, "GL_FLOAT", 0, {"vp": 0}]],
      [["glBindBuffer", "GL_ARRAY_BUFFER", 0], ["glTexCoordPointer", 2, "GL_FLOAT", 0, {"np": [0, 0], "dtype": "float32"}]],
      [["glBindBuffer", "GL_ELEMENT_ARRAY_BUFFER", 2]]]),
    ("delete_unbinds", [["glGenBuffers", 3], ["glBindBuffer", "GL_ARRAY_BUFFER", 1],
                        ["glVertexPointer", 2, "GL_FLOAT", 8, {"vp": 8}], ["glBindBuffer", "GL_ARRAY_BUFFER", 2],
                        ["glColorPointer", 3, "GL_FLOAT", 0, None], ["glBindBuffer", "GL_ELEMENT_ARRAY_BUFFER", 1]],
     [[["glDeleteBuffers", 1, [1]], ["=glIsBuffer", 1], ["=glIsBuffer", 2]],
      [["glDeleteBuffers", 3, {"np": [2, 3, 0], "dtype": "uint32"}], ["=glIsBuffer", 2]],
      [["glDeleteBuffers", 1, [99]]], [["glDeleteBuffers", -1, [1]]],
      [["=glGenBuffers", 2]]]),
    ("inside_begin_end", [["glGenBuffers", 1]],
     [[["glBegin", "GL_POINTS"], ["glBindBuffer", "GL_ARRAY_BUFFER", 1], ["glEnd"]],
      [["glBegin", "GL_POINTS"], ["=glIsBuffer", 1], ["glEnd"]],
      BIND1 + [["glBegin", "GL_POINTS"], ["glBufferData", "GL_ARRAY_BUFFER", 4, F32, "GL_STATIC_DRAW"], ["glEnd"]]
      + PARAMS,
      [["glBegin", "GL_POINTS"], ["glDeleteBuffers", 1, [1]], ["glEnd"], ["=glIsBuffer", 1]]]),
    ("client_attrib_saves_bindings", [["glBindBuffer", "GL_ARRAY_BUFFER", 3], ["glVertexPointer", 3, "GL_FLOAT", 0, None],
                                      ["glBindBuffer", "GL_ELEMENT_ARRAY_BUFFER", 4]],
     [[["glPushClientAttrib", "GL_CLIENT_VERTEX_ARRAY_BIT"], ["glBindBuffer", "GL_ARRAY_BUFFER", 5],
       ["glVertexPointer", 2, "GL_FLOAT", 0, None], ["glBindBuffer", "GL_ELEMENT_ARRAY_BUFFER", 0]],
      [["glPopClientAttrib"]],
      [["glPushClientAttrib", "GL_CLIENT_PIXEL_STORE_BIT"], ["glBindBuffer", "GL_ARRAY_BUFFER", 6],
       ["glPopClientAttrib"]]]),
]
CODES = {GL_NO_ERROR, GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION}


@pytest.fixture(scope="module")
def both():
    return run_both(CASES, BINDINGS)


@pytest.mark.parametrize("name", [c[0] for c in CASES])
def test_errors_state_and_returns_match_mesa(both, name):
    """Per call group: the GL error, every ``=`` return as PyOpenGL gives it on Mesa (type,
    dtype, shape, value) and the buffer bindings afterwards."""
    k = [c[0] for c in CASES].index(name)
    assert_same_results(both[0][k], both[1][k], name)


def test_cases_make_each_error(both):
    seen = {e for rec in both[0] for e in _errors(rec)}
    assert CODES <= seen, seen


# --------------------------------------------------------------------------- drawing
QUAD = {"np": [-0.5, -0.5, 0.5, -0.5, 0.5, 0.5, -0.5, 0.5], "dtype": "float32"}
DRAW_SETUP = [["glGenBuffers", 2], ["glBindBuffer", "GL_ARRAY_BUFFER", 1],
              ["glBufferData", "GL_ARRAY_BUFFER", 40, None, "GL_STATIC_DRAW"],
              ["glBufferSubData", "GL_ARRAY_BUFFER", 8, 32, QUAD],
              ["glEnableClientState", "GL_VERTEX_ARRAY"], ["glVertexPointer", 2, "GL_FLOAT", 0, {"vp": 8}],
              ["glColor3f", 1.0, 0.5, 0.25]]
DRAWS = {
    "offset_quad": [["glDrawArrays", "GL_QUADS", 0, 4]],
    "element_buffer_offset": [["glBindBuffer", "GL_ELEMENT_ARRAY_BUFFER", 2],
                              ["glBufferData", "GL_ELEMENT_ARRAY_BUFFER", 5, {"np": [3, 0, 1, 2, 3], "dtype": "uint8"},
                               "GL_STATIC_DRAW"],
                              ["glDrawElements", "GL_TRIANGLES", 3, "GL_UNSIGNED_BYTE", {"vp": 2}]],
    "client_pointer_survives_buffer_delete": [
        ["glBindBuffer", "GL_ARRAY_BUFFER", 0], ["glVertexPointer", 2, "GL_FLOAT", 0, QUAD],
        ["glDeleteBuffers", 1, [1]], ["glDrawArrays", "GL_TRIANGLES", 0, 3]],
    # Mesa 22.3 draws from a mapped buffer (no GL_INVALID_OPERATION)
    "mapped_buffers_still_draw": [["glMapBuffer", "GL_ARRAY_BUFFER", "GL_READ_ONLY"],
                                  ["glBindBuffer", "GL_ELEMENT_ARRAY_BUFFER", 2],
                                  ["glBufferData", "GL_ELEMENT_ARRAY_BUFFER", 3, {"np": [0, 1, 2], "dtype": "uint8"},
                                   "GL_STATIC_DRAW"],
                                  ["glMapBuffer", "GL_ELEMENT_ARRAY_BUFFER", "GL_READ_ONLY"],
                                  ["glDrawElements", "GL_TRIANGLES", 3, "GL_UNSIGNED_BYTE", None]],
    # past a buffer's end, llvmpipe reads vertices as zeros (here x = y = 0) and indices as 0
    "vertices_past_the_end_read_as_zero": [["glDrawArrays", "GL_TRIANGLES", 2, 3]],
    "indices_past_the_end_read_as_zero": [["glBindBuffer", "GL_ELEMENT_ARRAY_BUFFER", 2],
                                          ["glBufferData", "GL_ELEMENT_ARRAY_BUFFER", 4,
                                           {"np": [9, 1, 3, 2], "dtype": "uint8"}, "GL_STATIC_DRAW"],
                                          ["glDrawElements", "GL_LINES", 4, "GL_UNSIGNED_BYTE", {"vp": 1}]],
    "int_offset_pointer": [["glVertexPointer", 2, "GL_FLOAT", 8, 16], ["glDrawArrays", "GL_LINES", 0, 2]],
    "elements_in_list_then_indices_change": [
        ["glBindBuffer", "GL_ELEMENT_ARRAY_BUFFER", 2],
        ["glBufferData", "GL_ELEMENT_ARRAY_BUFFER", 6, {"np": [0, 1, 2], "dtype": "uint16"}, "GL_DYNAMIC_DRAW"],
        ["glNewList", 1, "GL_COMPILE"], ["glDrawElements", "GL_TRIANGLES", 3, "GL_UNSIGNED_SHORT", None], ["glEndList"],
        ["glBufferSubData", "GL_ELEMENT_ARRAY_BUFFER", 0, 2, {"np": [3], "dtype": "uint16"}],
        ["glCallList", 1]],
    "draw_in_list_then_buffer_changes": [
        ["glNewList", 1, "GL_COMPILE"], ["glDrawArrays", "GL_TRIANGLES", 0, 3], ["glEndList"],
        ["glBufferSubData", "GL_ARRAY_BUFFER", 8, 8, {"np": [0.9, 0.9], "dtype": "float32"}],
        ["glCallList", 1]],
}


@pytest.fixture(scope="module")
def drawings():
    return run_drawings((8, 8), DRAW_SETUP, DRAWS)


@pytest.mark.parametrize("name", list(DRAWS))
def test_drawing_from_buffers_matches_mesa(drawings, name):
    mesa, ours = drawings[name]
    assert_same_drawing(mesa, ours, (8, 8), name, lsb=0)
    assert any(mesa[-1]["pixels"]), "Mesa drew nothing: the case tests nothing"


# --------------------------------------------------------------------------- pyfixedgl only
def test_glerror_names_the_function(gl):
    for call, args, err in ((gl.glBindBuffer, (0x1234, 1), gl.GL_INVALID_ENUM),
                            (gl.glBufferData, (gl.GL_ARRAY_BUFFER, 4, None, gl.GL_STATIC_DRAW), gl.GL_INVALID_OPERATION),
                            (gl.glGenBuffers, (-1,), gl.GL_INVALID_VALUE)):
        with pytest.raises(gl.GLError) as e:
            call(*args)
        assert e.value.err == err
        assert e.value.baseOperation.__name__ == call.__name__
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_buffer_commands_run_at_once_inside_a_display_list(gl):
    """GL 1.5 5.4: buffer commands are not compiled; the draw keeps the data it read."""
    b = gl.glGenBuffers(1)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, b)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 8, np.array([1.0, 2.0], np.float32), gl.GL_STATIC_DRAW)
    gl.glEndList()
    assert gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING) == b
    assert gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_SIZE) == 8
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    gl.glCallList(lst)
    assert gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING) == 0


def test_vbo_shim_class(gl):
    """OpenGL.arrays.vbo through the shim: created at bind, data copied, slices copied at
    the next bind, offsets, ``with``, delete."""
    from pyfixedgl.compat import opengl_shim
    opengl_shim.install()
    try:
        from OpenGL.arrays import vbo
        from OpenGL.GL.ARB.vertex_buffer_object import GL_ARRAY_BUFFER_ARB, glGetBufferSubDataARB
    finally:
        opengl_shim.uninstall()
    data = np.arange(6, dtype=np.float32).reshape(3, 2)
    v = vbo.VBO(data, usage="GL_STATIC_DRAW_ARB")
    assert bool(v.implementation) and len(v) == 3 and v.shape == (3, 2) and v.size == 24 and not v.buffers
    with v:
        assert v.usage == gl.GL_STATIC_DRAW and v.target == GL_ARRAY_BUFFER_ARB == gl.GL_ARRAY_BUFFER
        assert gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING) == int(v)
        np.testing.assert_array_equal(glGetBufferSubDataARB(gl.GL_ARRAY_BUFFER, 0, 24).view(np.float32), data.ravel())
        gl.glNormalPointer(gl.GL_FLOAT, 8, v + 4)
        gl.glVertexPointer(2, gl.GL_FLOAT, 8, v)
    assert gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING) == 0
    assert gl.glGetIntegerv(gl.GL_NORMAL_ARRAY_BUFFER_BINDING) == int(v)
    v[1:2] = np.array([[9, 9]], np.float32)
    assert v._copy_segments and v._copy_segments[0][:2] == (8, 8)
    v.bind()
    assert gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 8, 8).view(np.float32).tolist() == [9.0, 9.0]
    assert ((v + 4) + 8).offset == 12
    name = int(v)
    v.unbind()
    v.delete()
    assert not v.buffers and not gl.glIsBuffer(name)
    assert gl.glGetIntegerv(gl.GL_NORMAL_ARRAY_BUFFER_BINDING) == 0


def test_map_buffer_writes_through_and_mapvbo_unmaps_when_collected(gl):
    """glMapBuffer's address is the buffer's store (ctypes writes reach it, as in C);
    mapVBO's array unmaps the buffer when it is collected (PyOpenGL's mapVBO)."""
    import ctypes
    import gc
    from pyfixedgl.compat import vbo
    v = vbo.VBO(np.zeros(4, np.float32))
    v.bind()
    ptr = gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_WRITE_ONLY)
    ctypes.memmove(ptr, np.array([1.5], np.float32).tobytes(), 4)
    assert gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER) == 1
    a = vbo.mapVBO(v)
    assert gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAPPED) == 1
    a[4:8] = np.frombuffer(np.float32(2.5).tobytes(), np.uint8)
    del a
    gc.collect()
    assert gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAPPED) == 0
    assert gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 8).view(np.float32).tolist() == [1.5, 2.5]
    v.delete()
