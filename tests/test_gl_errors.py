"""GL errors and PyOpenGL calling conventions, checked against real Mesa.

The same *call programs* run on Mesa (PyOpenGL over OSMesa, llvmpipe, in one subprocess
for the whole file, ``OpenGL.ERROR_CHECKING = False``) and on pyfixedgl
(``pyfixedgl.GL.ERROR_CHECKING = False``).  A program is plain data (JSON)::

    {"size": [w, h], "ops": [op, ...]}      # "accum": 16 for an accumulation buffer

where an op is ``[name, arg, ...]``: a GL function of the namespace, or

* ``["?err"]``    record ``glGetError()``;
* ``["?state"]``  record a snapshot of state queries (``STATE_QUERIES``);
* ``["?buffer"]`` record the array the last ``["=glSelectBuffer", ...]`` or
  ``["=glFeedbackBuffer", ...]`` returned, as it is now (what GL wrote into it);
* ``["?ct"]``     record the bytes of the last ``{"ct": ...}`` argument as they are now
  (what a call such as gluScaleImage wrote into it);
* ``["?pixels"]`` record ``glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE)``;
* ``["@glFoo", ...]`` call ``glFoo`` (glMapBuffer*), record only the type of the pointer
  it returns, and keep it for ``["?poke", offset, [bytes]]`` (write through it) and
  ``["?peek", offset, n]`` (record n bytes read through it);
* ``["=glFoo", ...]`` call ``glFoo`` and record what it returned (type, dtype, shape, value);
* ``["~glFoo", ...]`` the same for a structured result (``describe_records``: selection
  and feedback records); ops named ``glu*`` call the matching GLU.

Arguments: numbers, lists, ``"GL_NAME"`` or ``"GL_NAME+k"`` (the namespace's enum),
``"nan"``/``"inf"``/``"-inf"``, and dicts ``{"np": [...], "dtype": d}`` (numpy array),
``{"ct": "GLfloat", "v": [...]}`` (ctypes array), ``{"cs": "GLfloat", "v": x}`` (ctypes
scalar), ``{"tuple": [...]}``, ``{"vp": n}`` (``ctypes.c_void_p(n)``: a buffer offset).

``run_on_mesa`` / ``run_on_ours`` are also used by the other stage test files (one Mesa
subprocess per file).  When Mesa or PyOpenGL is missing, the Mesa tests FAIL.
"""
import ctypes
import json
import math
import os
import subprocess
import sys
import tempfile
import warnings
from pathlib import Path

import numpy as np
import pytest

TESTS = Path(__file__).resolve().parent
ROOT = TESTS.parent

GL_NO_ERROR, GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION = 0, 0x0500, 0x0501, 0x0502
GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW = 0x0503, 0x0504

# (getter, pname[, extra]) -> value; the same queries on Mesa and on pyfixedgl
STATE_QUERIES = [
    ("glGetIntegerv", "GL_MATRIX_MODE"), ("glGetIntegerv", "GL_MODELVIEW_STACK_DEPTH"),
    ("glGetIntegerv", "GL_PROJECTION_STACK_DEPTH"), ("glGetIntegerv", "GL_TEXTURE_STACK_DEPTH"),
    ("glGetIntegerv", "GL_VIEWPORT"), ("glGetIntegerv", "GL_SCISSOR_BOX"),
    ("glGetIntegerv", "GL_DEPTH_FUNC"), ("glGetIntegerv", "GL_BLEND_SRC"), ("glGetIntegerv", "GL_BLEND_DST"),
    ("glGetIntegerv", "GL_CULL_FACE_MODE"), ("glGetIntegerv", "GL_FRONT_FACE"),
    ("glGetIntegerv", "GL_POLYGON_MODE"), ("glGetIntegerv", "GL_SHADE_MODEL"),
    ("glGetIntegerv", "GL_LIGHT_MODEL_COLOR_CONTROL"), ("glGetIntegerv", "GL_COLOR_MATERIAL_FACE"),
    ("glGetIntegerv", "GL_COLOR_MATERIAL_PARAMETER"), ("glGetIntegerv", "GL_ALPHA_TEST_FUNC"),
    ("glGetFloatv", "GL_POINT_SIZE"), ("glGetFloatv", "GL_LINE_WIDTH"),
    ("glGetIntegerv", "GL_LINE_STIPPLE_PATTERN"), ("glGetIntegerv", "GL_LINE_STIPPLE_REPEAT"),
    ("glGetFloatv", "GL_MODELVIEW_MATRIX"), ("glGetFloatv", "GL_PROJECTION_MATRIX"),
    ("glGetFloatv", "GL_TEXTURE_MATRIX"), ("glGetFloatv", "GL_LIGHT_MODEL_AMBIENT"),
    ("glGetLightfv", "GL_LIGHT0", "GL_SPOT_CUTOFF"), ("glGetLightfv", "GL_LIGHT0", "GL_SPOT_EXPONENT"),
    ("glGetLightfv", "GL_LIGHT0", "GL_POSITION"), ("glGetLightfv", "GL_LIGHT0", "GL_DIFFUSE"),
    ("glGetLightfv", "GL_LIGHT0", "GL_CONSTANT_ATTENUATION"),
    ("glGetMaterialfv", "GL_FRONT", "GL_SHININESS"),
    ("glGetMaterialfv", "GL_FRONT", "GL_AMBIENT"), ("glGetMaterialfv", "GL_FRONT", "GL_DIFFUSE"),
    ("glIsEnabled", "GL_LIGHTING"), ("glIsEnabled", "GL_CLIP_PLANE0"),
    ("glGetClipPlane", "GL_CLIP_PLANE0"),
]


# =======================================================================================
# The interpreter (runs in this process on pyfixedgl, and in the subprocess on Mesa)
# =======================================================================================
def _decode(GL, a):
    if isinstance(a, str):
        if a in ("nan", "inf", "-inf"):
            return float(a)
        if a.startswith("GL_"):
            name, _, k = a.partition("+")
            return getattr(GL, name) + (int(k) if k else 0)
        return a
    if isinstance(a, list):
        return [_decode(GL, x) for x in a]
    if isinstance(a, dict):
        if "np" in a:
            return np.array(_decode(GL, a["np"]), dtype=a.get("dtype", "float32"))
        if "ct" in a:
            v = _decode(GL, a["v"])
            _BUFFERS["ct"] = (getattr(GL, a["ct"]) * len(v))(*v)     # the last one, for ["?ct"]
            return _BUFFERS["ct"]
        if "cs" in a:
            return getattr(GL, a["cs"])(_decode(GL, a["v"]))
        if "tuple" in a:
            return tuple(_decode(GL, a["tuple"]))
        if "vp" in a:
            return ctypes.c_void_p(a["vp"])
    return a


def _jsonable(v):
    v = np.asarray(v, np.float64).ravel()
    return [None if math.isnan(x) else x for x in v.tolist()]


def describe(r):
    """What a call returned, as data: type name, dtype, shape and value."""
    if isinstance(r, (bytes, bytearray)):
        return {"type": type(r).__name__, "dtype": None, "shape": [len(r)], "value": list(r)}
    if r is None:
        return {"type": "NoneType", "dtype": None, "shape": None, "value": None}
    if isinstance(r, ctypes.c_void_p):      # (a buffer offset given back: glReadPixels into a PBO)
        return {"type": "c_void_p", "dtype": None, "shape": None, "value": r.value}
    return {"type": type(r).__name__, "dtype": str(getattr(r, "dtype", None)),
            "shape": list(np.shape(r)), "value": _jsonable(r)}


def describe_records(r):
    """What glRenderMode returned after selection or feedback, as data: the record
    structure PyOpenGL builds (GLSelectRecord, token tuples, Vertex) with every number's
    type and value (tokens as plain ints: PyOpenGL's are its IntConstant)."""
    if isinstance(r, (list, tuple)):
        return {"type": type(r).__name__, "items": [describe_records(x) for x in r]}
    if isinstance(r, int) and not isinstance(r, bool) and type(r).__module__ != "numpy":
        return {"int": int(r)}
    slots = getattr(type(r), "__slots__", None)
    if slots and not isinstance(r, np.generic):
        return {"type": type(r).__name__, **{k: describe_records(getattr(r, k)) for k in slots}}
    return describe(r)


def snapshot(GL):
    out = {}
    for q in STATE_QUERIES:
        args = [_decode(GL, a) for a in q[1:]]
        key = "/".join(q)
        try:
            v = getattr(GL, q[0])(*args)
            out[key] = _jsonable(np.asarray(v, np.float64) if v is not None else np.nan)
        except Exception as exc:                                  # noqa: BLE001
            out[key] = "raised " + type(exc).__name__
    out["_err"] = int(GL.glGetError())          # a query that itself made an error shows here
    return out


def _run_op(GL, op, size):
    name, args = op[0], op[1:]
    if name == "?err":
        return {"err": int(GL.glGetError())}
    if name == "?state":
        return {"state": snapshot(GL)}
    if name == "?pixels":
        data = GL.glReadPixels(0, 0, size[0], size[1], GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        return {"pixels": np.frombuffer(bytes(data), np.uint8).tolist()}
    if name == "?buffer":
        return describe(_BUFFERS.get("last"))
    if name == "?ct":                   # the bytes of the last ctypes array argument, as they are now
        return describe(bytes(_BUFFERS["ct"]))
    if name == "?poke":                 # write bytes through the last ["@glMap...", ...] pointer
        ctypes.memmove(_BUFFERS["map"] + args[0], bytes(args[1]), len(args[1]))
        return {"ok": True}
    if name == "?peek":                 # read bytes through it
        return describe(ctypes.string_at(_BUFFERS["map"] + args[0], args[1]))
    if name.startswith("@"):            # a call returning a pointer: kept, recorded as its type only
        r = getattr(GL, name[1:])(*[_decode(GL, a) for a in args])
        _BUFFERS["map"] = r
        return {"type": type(r).__name__}
    keep = name[:1] in "=~"
    fn = getattr(_glu(GL) if name.lstrip("=~").startswith("glu") else GL, name.lstrip("=~"))
    try:
        r = fn(*[_decode(GL, a) for a in args])
    except Exception as exc:                                      # noqa: BLE001
        return {"exc": f"{type(exc).__name__}: {exc}"[:300], "exc_type": type(exc).__name__,
                "exc_err": getattr(exc, "err", None)}
    if name.startswith("~"):
        return describe_records(r)
    if name.startswith("=") and name[1:] in ("glSelectBuffer", "glFeedbackBuffer"):
        _BUFFERS["last"] = r            # read by a later ["?buffer"]
    return describe(r) if keep else {"ok": True}


_BUFFERS = {}


def _glu(GL):
    """The GLU namespace that goes with ``GL`` (ops named glu* call it)."""
    if isinstance(GL, _MesaGL):
        from OpenGL import GLU
    else:
        from pyfixedgl import GLU
    return GLU


def run_program(GL, cases, new_context):
    """Run each case in a fresh context made by ``new_context(w, h, accum_bits)`` (a context
    manager)."""
    results = []
    for case in cases:
        size = case.get("size", [8, 8])
        with new_context(*size, case.get("accum", 0)):
            results.append([_run_op(GL, op, size) for op in case["ops"]])
    return results


# --------------------------------------------------------------------------- pyfixedgl side
class _OursContext:
    def __init__(self, w, h, accum_bits=0):
        import pyfixedgl
        self.ctx = pyfixedgl.Context(w, h, accum_bits=accum_bits)

    def __enter__(self):
        return self.ctx.make_current()

    def __exit__(self, *exc):
        return False


def run_on_ours(cases):
    from pyfixedgl import GL
    old = GL.ERROR_CHECKING
    GL.ERROR_CHECKING = False
    try:
        return run_program(GL, cases, _OursContext)
    finally:
        GL.ERROR_CHECKING = old


# --------------------------------------------------------------------------- Mesa side
class _MesaGL:
    """PyOpenGL's GL namespace; glGet*v with a pname PyOpenGL has no size for (it raises
    KeyError before calling GL) goes to the raw C entry point, so Mesa sees the call."""
    _RAW = {"glGetFloatv": ctypes.c_float, "glGetDoublev": ctypes.c_double,
            "glGetIntegerv": ctypes.c_int, "glGetBooleanv": ctypes.c_ubyte}

    def __init__(self, GL, raw):
        self._GL, self._raw = GL, raw

    def __getattr__(self, name):
        f = getattr(self._GL, name)
        if name == "glReadPixels":
            return self._read_pixels(f)
        if name == "glRenderMode":
            return self._render_mode(f)
        if name not in self._RAW:
            return f
        ctype, raw = self._RAW[name], getattr(self._raw, name)

        def get(pname):
            try:
                return f(pname)
            except KeyError:
                buf = (ctype * 32)()
                raw(pname, buf)
                return None
        return get

    @staticmethod
    def _render_mode(f):
        def render_mode(mode):
            try:
                return f(mode)
            except AttributeError as exc:
                # Leaving GL_FEEDBACK/GL_SELECT when PyOpenGL recorded no buffer for this
                # context (the glFeedbackBuffer call was refused), PyOpenGL 3.1 falls back to
                # its glGetPointerv, which calls ctypes.voidp (no such name) after the GL call
                # was made. Nothing was written: the records of a zero count.
                if "voidp" not in str(exc):
                    raise
                return []
        return render_mode

    def _read_pixels(self, f):
        def read(x, y, w, h, fmt, typ, *array):
            if w >= 0 and h >= 0 or array:
                return f(x, y, w, h, fmt, typ, *array)
            buf = (ctypes.c_ubyte * 64)()      # PyOpenGL cannot size it: call GL directly
            self._raw.glReadPixels(x, y, w, h, fmt, typ, buf)
            return None
        return read


def _mesa_main():
    """Subprocess entry: read cases (JSON) from argv[1], write results to argv[2]."""
    import contextlib
    out = {}
    try:
        import OpenGL
        OpenGL.ERROR_CHECKING = False
        from OpenGL import GL, arrays, contextdata, osmesa
        from OpenGL.raw.GL.VERSION import GL_1_0 as raw
        from conformance.mesa import _make_current
        cases = json.loads(Path(sys.argv[1]).read_text())

        @contextlib.contextmanager
        def new_context(w, h, accum_bits=0):
            ctx, _buf = _make_current(osmesa, arrays, GL, w, h, accum_bits)
            # PyOpenGL keeps buffers per context *pointer*: a new context at a freed one's
            # address would see its select/feedback buffers (results then depend on malloc).
            contextdata.cleanupContext()
            try:
                yield ctx
            finally:
                osmesa.OSMesaDestroyContext(ctx)
        with new_context(1, 1):
            out["renderer"] = GL.glGetString(GL.GL_RENDERER).decode()
        out["results"] = run_program(_MesaGL(GL, raw), cases, new_context)
    except Exception:                                             # noqa: BLE001
        import traceback
        out["failure"] = traceback.format_exc()
    Path(sys.argv[2]).write_text(json.dumps(out))


def run_on_mesa(cases):
    """Run ``cases`` on Mesa llvmpipe (one subprocess). Raises (the test fails) without Mesa."""
    env = dict(os.environ, PYOPENGL_PLATFORM="osmesa")
    env.pop("GALLIUM_DRIVER", None)
    env["PYTHONPATH"] = os.pathsep.join([str(TESTS), str(ROOT), env.get("PYTHONPATH", "")])
    with tempfile.TemporaryDirectory() as tmp:
        src, dst = Path(tmp) / "cases.json", Path(tmp) / "out.json"
        src.write_text(json.dumps(cases))
        code = "import test_gl_errors as t; t._mesa_main()"
        proc = subprocess.run([sys.executable, "-c", code, str(src), str(dst)], env=env, cwd=str(ROOT),
                              capture_output=True, text=True, timeout=300)
        if not dst.exists():
            raise RuntimeError("Mesa subprocess failed (needs libosmesa6 and PyOpenGL):\n"
                               + proc.stderr[-3000:])
        out = json.loads(dst.read_text())
    if "failure" in out:
        raise RuntimeError("Mesa (PyOpenGL + OSMesa) unavailable or failed "
                           "(apt-get install libosmesa6; pip install PyOpenGL):\n" + out["failure"])
    assert "llvmpipe" in out["renderer"], out["renderer"]
    return out["results"]


def assert_same_results(mesa, ours, name, bool_is_int=False):
    """One call program's records, op by op: the GL errors and every return's type,
    dtype, shape and value; where PyOpenGL raised before calling GL, the same exception
    type.  ``bool_is_int``: a bool (pyfixedgl's glIsEnabled) stands for PyOpenGL's int."""
    assert len(ours) == len(mesa)
    for i, (a, b) in enumerate(zip(mesa, ours)):
        if bool_is_int and {a.get("type"), b.get("type")} == {"int", "bool"}:
            a, b = dict(a, type="bool"), dict(b, type="bool")
        if "exc" in a:
            a, b = a["exc_type"], b.get("exc_type")
        assert a == b, (name, i, a, b)


def assert_raises_named(gl, calls):
    """Each (function, args, err) of ``calls`` raises GLError ``err`` naming that function
    (error checking on)."""
    for call, args, err in calls:
        with pytest.raises(gl.GLError) as e:
            call(*args)
        assert e.value.err == err, (call.__name__, e.value.err, err)
        assert e.value.baseOperation.__name__ == call.__name__


def run_drawings(size, prefix, cases):
    """{name: ops} -> {name: (Mesa results, pyfixedgl results)} of ``prefix + ops`` followed
    by ["?err"], ["?pixels"], in a fresh ``size`` context each (one Mesa subprocess)."""
    progs = [{"size": list(size), "ops": prefix + ops + [["?err"], ["?pixels"]]} for ops in cases.values()]
    return dict(zip(cases, zip(run_on_mesa(progs), run_on_ours(progs))))


def assert_same_drawing(mesa, ours, size, name, lsb=1):
    """Results of a program from ``draw_programs``: no exception in pyfixedgl, the same GL
    error, the same pixels drawn (non-zero, on a zero clear), colours within ``lsb``."""
    assert not [r for r in ours if "exc" in r], [r for r in ours if "exc" in r]
    assert ours[-2] == mesa[-2], f"{name}: GL error: Mesa {mesa[-2]}, ours {ours[-2]}"
    w, h = size
    m = np.array(mesa[-1]["pixels"], np.int32).reshape(h, w, 4)
    o = np.array(ours[-1]["pixels"], np.int32).reshape(h, w, 4)
    m_drawn, o_drawn = m.any(axis=2), o.any(axis=2)
    for what, sel in (("pyfixedgl drew pixels Mesa did not", o_drawn & ~m_drawn),
                      ("Mesa drew pixels pyfixedgl did not", m_drawn & ~o_drawn)):
        xy = np.argwhere(sel)[:, ::-1]
        assert not len(xy), f"{name}: {what}: {len(xy)}, e.g. (x, y) {xy[:8].tolist()}"
    bad = o_drawn & m_drawn & (np.abs(o - m).max(axis=2) > lsb)
    assert not bad.any(), (f"{name}: colours differ by more than {lsb} LSB at (x, y) "
                           f"{np.argwhere(bad)[:, ::-1].tolist()}: Mesa {m[bad].tolist()}, ours {o[bad].tolist()}")


# =======================================================================================
# Error cases: (name, setup ops, groups of bad ops); each group is followed by ?err ?state
# =======================================================================================
def _n(op, k):
    return [op] * k


ERROR_CASES = [
    ("light_index_8", [], [[["glLightf", "GL_LIGHT0+8", "GL_SPOT_CUTOFF", 10.0]]]),
    ("lightfv_index_8", [], [[["glLightfv", "GL_LIGHT0+8", "GL_DIFFUSE", [1, 0, 0, 1]]]]),
    ("enable_light_8", [], [[["glEnable", "GL_LIGHT0+8"]]]),
    ("spot_cutoff_95", [], [[["glLightf", "GL_LIGHT0", "GL_SPOT_CUTOFF", 95.0]]]),
    ("spot_cutoff_100", [], [[["glLightf", "GL_LIGHT0", "GL_SPOT_CUTOFF", 100.0]]]),
    ("spot_cutoff_negative", [], [[["glLightf", "GL_LIGHT0", "GL_SPOT_CUTOFF", -1.0]]]),
    ("spot_cutoff_90_and_180_ok", [], [[["glLightf", "GL_LIGHT0", "GL_SPOT_CUTOFF", 90.0]],
                                       [["glLightf", "GL_LIGHT0", "GL_SPOT_CUTOFF", 180.0]]]),
    ("spot_exponent_129", [], [[["glLightf", "GL_LIGHT0", "GL_SPOT_EXPONENT", 129.0]]]),
    ("spot_exponent_negative", [], [[["glLightf", "GL_LIGHT0", "GL_SPOT_EXPONENT", -1.0]]]),
    ("spot_exponent_128_ok", [], [[["glLightf", "GL_LIGHT0", "GL_SPOT_EXPONENT", 128.0]]]),
    ("attenuation_negative", [], [[["glLightf", "GL_LIGHT0", "GL_CONSTANT_ATTENUATION", -1.0]]]),
    ("light_bad_pname", [], [[["glLightfv", "GL_LIGHT0", 0x1234, [1, 0, 0, 1]]]]),
    ("lightf_with_vector_pname", [], [[["glLightf", "GL_LIGHT0", "GL_POSITION", 2.0]]]),
    ("shininess_129", [], [[["glMaterialf", "GL_FRONT", "GL_SHININESS", 129.0]]]),
    ("shininess_negative", [], [[["glMaterialf", "GL_FRONT", "GL_SHININESS", -1.0]]]),
    ("shininess_128_ok", [], [[["glMaterialf", "GL_FRONT", "GL_SHININESS", 128.0]]]),
    ("material_bad_face", [], [[["glMaterialfv", 0x1234, "GL_SHININESS", [5.0]]]]),
    ("material_bad_pname", [], [[["glMaterialfv", "GL_FRONT", 0x1234, [5.0]]]]),
    # accepted (no error); Mesa then reads the 3 floats after the scalar, undefined, so the
    # diffuse colour is set again before the state is compared
    ("materialf_with_vector_pname", [], [[["glMaterialf", "GL_FRONT", "GL_DIFFUSE", 0.5],
                                          ["glMaterialfv", "GL_FRONT", "GL_DIFFUSE", [0.8, 0.8, 0.8, 1.0]]]]),
    ("enable_bad_cap", [], [[["glEnable", 0x1234]], [["glDisable", 0x1234]]]),
    ("is_enabled_bad_cap", [], [[["glIsEnabled", 0x1234]]]),
    ("modelview_push_33", [["glPushMatrix"]] * 30,
     [[["glPushMatrix"]], [["glPushMatrix"]], [["glPushMatrix"]]]),
    ("pop_empty_stack", [], [[["glPopMatrix"]]]),
    ("projection_push_33", [["glMatrixMode", "GL_PROJECTION"]] + [["glPushMatrix"]] * 30,
     [[["glPushMatrix"]], [["glPushMatrix"]], [["glPushMatrix"]]]),
    ("projection_pop_empty", [["glMatrixMode", "GL_PROJECTION"]], [[["glPopMatrix"]]]),
    ("texture_push_11", [["glMatrixMode", "GL_TEXTURE"]] + [["glPushMatrix"]] * 8,
     [[["glPushMatrix"]], [["glPushMatrix"]], [["glPushMatrix"]]]),
    ("end_without_begin", [], [[["glEnd"]]]),
    # colour material: glEnable copies the current colour; a glMaterial still pending in vbo
    # (no draw or glGet since) is applied after it and wins (red book colormat.c's order)
    ("color_material_enable_copies", [], [[["glEnable", "GL_COLOR_MATERIAL"]]]),
    ("color_material_color_then_enable", [], [[["glColor3f", 0.3, 0.6, 0.9]],
                                              [["glEnable", "GL_COLOR_MATERIAL"]]]),
    ("color_material_pending_material_wins", [],
     [[["glMaterialfv", "GL_FRONT", "GL_DIFFUSE", [0.5, 0.5, 0.5, 1.0]],
       ["glColorMaterial", "GL_FRONT", "GL_DIFFUSE"], ["glEnable", "GL_COLOR_MATERIAL"]],
      [["glColor3f", 0.9, 0.1, 0.5]]]),
    ("color_material_follows_begin_end_colour", [["glEnable", "GL_COLOR_MATERIAL"]],
     [[["glBegin", "GL_POINTS"], ["glColor3f", 0.9, 0.1, 0.5], ["glVertex2f", 0.0, 0.0], ["glEnd"]]]),
    ("begin_inside_begin", [], [[["glBegin", "GL_POINTS"], ["glBegin", "GL_TRIANGLES"], ["glEnd"]]]),
    ("begin_bad_mode", [], [[["glBegin", 0x1234]], [["glEnd"]]]),
    ("lightfv_inside_begin_end", [], [[["glBegin", "GL_POINTS"], ["glLightfv", "GL_LIGHT0", "GL_DIFFUSE",
                                                                   [1, 0, 0, 1]], ["glEnd"]]]),
    ("matrix_op_inside_begin_end", [], [[["glBegin", "GL_POINTS"], ["glTranslatef", 1.0, 2.0, 3.0],
                                         ["glEnd"]]]),
    ("enable_inside_begin_end", [], [[["glBegin", "GL_POINTS"], ["glEnable", "GL_LIGHTING"], ["glEnd"]]]),
    ("get_error_inside_begin_end", [], [[["glBegin", "GL_POINTS"], ["?err"], ["glEnd"]]]),
    ("material_inside_begin_end_ok", [], [[["glBegin", "GL_POINTS"],
                                           ["glMaterialf", "GL_FRONT", "GL_SHININESS", 7.0], ["glEnd"]]]),
    ("matrix_mode_bad", [], [[["glMatrixMode", 0x1234]]]),
    ("depth_func_bad", [], [[["glDepthFunc", 0x1234]]]),
    ("alpha_func_bad", [], [[["glAlphaFunc", 0x1234, 0.5]]]),
    ("blend_func_bad_src", [], [[["glBlendFunc", 0x1234, "GL_ONE"]]]),
    ("blend_func_bad_dst", [], [[["glBlendFunc", "GL_ONE", 0x1234]]]),
    ("blend_func_dst_src_alpha_saturate", [], [[["glBlendFunc", "GL_ONE", "GL_SRC_ALPHA_SATURATE"]]]),
    ("cull_face_bad", [], [[["glCullFace", 0x1234]]]),
    ("front_face_bad", [], [[["glFrontFace", 0x1234]]]),
    ("polygon_mode_bad_mode", [], [[["glPolygonMode", "GL_FRONT_AND_BACK", 0x1234]]]),
    ("polygon_mode_bad_face", [], [[["glPolygonMode", 0x1234, "GL_LINE"]]]),
    ("viewport_negative_origin_ok", [], [[["glViewport", -1, -2, 4, 4]]]),
    ("viewport_negative_size", [], [[["glViewport", 0, 0, -1, 4]], [["glViewport", 0, 0, 4, -1]]]),
    ("viewport_huge_is_clamped", [], [[["glViewport", 0, 0, 100000, 100000]]]),
    ("scissor_negative_size", [], [[["glScissor", 0, 0, -1, 4]], [["glScissor", 0, 0, 4, -1]]]),
    ("scissor_negative_origin_ok", [], [[["glScissor", -1, -1, 4, 4]]]),
    ("point_size_zero", [], [[["glPointSize", 0.0]], [["glPointSize", -1.0]]]),
    ("line_width_negative", [], [[["glLineWidth", -1.0]], [["glLineWidth", 0.0]]]),
    ("line_stipple_clamped_and_inside_begin_end", [],
     [[["glLineStipple", 0, 0x12345]], [["glLineStipple", 300, 0x0F0F]], [["glLineStipple", -5, -1]],
      [["glBegin", "GL_LINES"], ["glLineStipple", 2, 0x00FF], ["glEnd"]]]),
    ("frustum_near_not_positive", [], [[["glFrustum", -1.0, 1.0, -1.0, 1.0, 0.0, 10.0]],
                                       [["glFrustum", -1.0, 1.0, -1.0, 1.0, -1.0, 10.0]]]),
    ("frustum_degenerate", [], [[["glFrustum", 1.0, 1.0, -1.0, 1.0, 1.0, 10.0]],
                                [["glFrustum", -1.0, 1.0, 2.0, 2.0, 1.0, 10.0]],
                                [["glFrustum", -1.0, 1.0, -1.0, 1.0, 3.0, 3.0]],
                                [["glFrustum", -1.0, 1.0, -1.0, 1.0, 1.0, -10.0]]]),
    ("ortho_degenerate", [], [[["glOrtho", 1.0, 1.0, -1.0, 1.0, -1.0, 1.0]],
                              [["glOrtho", -1.0, 1.0, 3.0, 3.0, -1.0, 1.0]],
                              [["glOrtho", -1.0, 1.0, -1.0, 1.0, 2.0, 2.0]]]),
    ("clear_bad_bit", [], [[["glClear", 0x1]], [["glClear", 0x80000000]]]),
    ("get_float_bad_pname", [], [[["glGetFloatv", 0x1234]], [["glGetIntegerv", 0x1234]]]),
    ("light_model_color_control_bad", [], [[["glLightModeli", "GL_LIGHT_MODEL_COLOR_CONTROL", 0x1234]]]),
    ("light_model_color_control_fractional", [],
     [[["glLightModelf", "GL_LIGHT_MODEL_COLOR_CONTROL", 33273.5]]]),
    ("light_model_bad_pname", [], [[["glLightModeli", 0x1234, 0]]]),
    ("color_material_bad_mode", [], [[["glColorMaterial", "GL_FRONT", 0x1234]]]),
    ("color_material_bad_face", [], [[["glColorMaterial", 0x1234, "GL_DIFFUSE"]]]),
    ("color_material_shininess", [], [[["glColorMaterial", "GL_FRONT", "GL_SHININESS"]]]),
    ("shade_model_bad", [], [[["glShadeModel", 0x1234]]]),
    ("clip_plane_8", [], [[["glClipPlane", "GL_CLIP_PLANE0+8", [1.0, 0.0, 0.0, 0.0]]],
                          [["glEnable", "GL_CLIP_PLANE0+8"]]]),
    ("hint_bad", [], [[["glHint", "GL_PERSPECTIVE_CORRECTION_HINT", 0x1234]], [["glHint", 0x1234, "GL_NICEST"]]]),
    ("pixel_store_bad_alignment", [], [[["glPixelStorei", "GL_PACK_ALIGNMENT", 3]]]),
    ("read_pixels_negative_size", [], [[["glReadPixels", 0, 0, -1, 1, "GL_RGBA", "GL_UNSIGNED_BYTE"]]]),
    ("read_depth_double", [], [[["glReadPixels", 0, 0, 2, 1, "GL_DEPTH_COMPONENT", "GL_DOUBLE"]]]),
    ("rotate_zero_axis", [], [[["glRotatef", 30.0, 0.0, 0.0, 0.0]]]),
    ("copy_pixels_bad", [], [[["glCopyPixels", 0, 0, -1, 2, "GL_COLOR"]], [["glCopyPixels", 0, 0, 2, 2, 0x1234]],
                             [["glCopyPixels", 0, 0, 2, 2, "GL_STENCIL"]],
                             [["glBegin", "GL_POINTS"], ["glCopyPixels", 0, 0, 2, 2, "GL_COLOR"], ["glEnd"]]]),
]
# every bad call is preceded by a state snapshot; the previous snapshot is "before"
_SETTLE = [["glMatrixMode", "GL_MODELVIEW"]]


def _program(setup, groups):
    ops = list(setup) + [["?err"], ["?state"]]
    for g in groups:
        ops += g + [["?err"], ["?state"]]
    return {"size": [8, 8], "ops": ops}


def _parse(rec, groups):
    """(errors per group, states: [before, after group 1, ...], inner errors)."""
    i = 0
    # skip setup: find the first ?err/?state pair
    while "err" not in rec[i]:
        i += 1
    states = [rec[i + 1]["state"]]
    i += 2
    errs, inner = [], []
    for g in groups:
        for op in g:
            if op[0] == "?err":
                inner.append(rec[i]["err"])
            i += 1
        errs.append(rec[i]["err"])
        states.append(rec[i + 1]["state"])
        i += 2
    return errs, states, inner


def _state_diff(a, b):
    diffs = {}
    for k in a:
        va, vb = a[k], b.get(k)
        if isinstance(va, str) or isinstance(vb, str) or va is None or vb is None:
            same = va == vb
        else:
            x = np.array(va, np.float64) if va else np.zeros(0)
            y = np.array(vb, np.float64) if vb else np.zeros(0)
            same = x.shape == y.shape and np.allclose(x, y, rtol=1e-6, atol=1e-7, equal_nan=True)
        if not same:
            diffs[k] = (va, vb)
    return diffs


# --------------------------------------------------------------------------- compat cases
CONVENTION_CASES = {
    # shininess given every way PyOpenGL accepts
    "shininess_forms": [["glMaterialfv", "GL_FRONT", "GL_SHININESS", v] for v in (
        [50], {"tuple": [51]}, 52.0, {"cs": "GLfloat", "v": 53}, {"np": [54], "dtype": "int32"},
        {"np": [55], "dtype": "float64"}, {"ct": "GLfloat", "v": [56]}, {"np": [57], "dtype": "int64"})]
    + [["glMaterialf", "GL_FRONT", "GL_SHININESS", 58.0], ["glMateriali", "GL_FRONT", "GL_SHININESS", 59]],
    "light_forms": [
        ["glLightfv", "GL_LIGHT1", "GL_DIFFUSE", {"np": [1, 0, 1, 1], "dtype": "int32"}],
        ["glLightfv", "GL_LIGHT1", "GL_SPECULAR", {"np": [0.25, 0.5, 0.75, 1.0], "dtype": "float64"}],
        ["glLightfv", "GL_LIGHT1", "GL_AMBIENT", {"ct": "GLfloat", "v": [0.1, 0.2, 0.3, 0.4]}],
        ["glLightfv", "GL_LIGHT1", "GL_SPOT_DIRECTION", {"tuple": [0.0, 1.0, 0.0]}],
        ["glLightfv", "GL_LIGHT1", "GL_POSITION", {"np": [1, 2, 3, 1], "dtype": "float64"}],
        ["glLightf", "GL_LIGHT1", "GL_SPOT_CUTOFF", {"cs": "GLfloat", "v": 45.0}],
        ["glLightModelfv", "GL_LIGHT_MODEL_AMBIENT", {"np": [0.5, 0.25, 0.125, 1.0], "dtype": "float64"}],
    ],
}
CONVENTION_QUERIES = [
    ["=glGetMaterialfv", "GL_FRONT", "GL_SHININESS"],
    ["=glGetLightfv", "GL_LIGHT1", "GL_DIFFUSE"], ["=glGetLightfv", "GL_LIGHT1", "GL_SPECULAR"],
    ["=glGetLightfv", "GL_LIGHT1", "GL_AMBIENT"], ["=glGetLightfv", "GL_LIGHT1", "GL_SPOT_DIRECTION"],
    ["=glGetLightfv", "GL_LIGHT1", "GL_POSITION"], ["=glGetLightfv", "GL_LIGHT1", "GL_SPOT_CUTOFF"],
    ["=glGetFloatv", "GL_LIGHT_MODEL_AMBIENT"],
]
RETURN_QUERIES = [
    ["=glGetDoublev", "GL_VIEWPORT"], ["=glGetIntegerv", "GL_VIEWPORT"], ["=glGetFloatv", "GL_VIEWPORT"],
    ["=glGetFloatv", "GL_MODELVIEW_MATRIX"], ["=glGetDoublev", "GL_PROJECTION_MATRIX"],
    ["=glGetIntegerv", "GL_MATRIX_MODE"], ["=glGetFloatv", "GL_POINT_SIZE"],
    ["=glGetDoublev", "GL_DEPTH_RANGE"], ["=glGetFloatv", "GL_CURRENT_COLOR"],
    ["=glGetBooleanv", "GL_LIGHTING"], ["=glGetBooleanv", "GL_COLOR_WRITEMASK"],
    ["=glGetIntegerv", "GL_DEPTH_FUNC"], ["=glGetFloatv", "GL_CURRENT_NORMAL"],
    ["=glGetLightfv", "GL_LIGHT0", "GL_DIFFUSE"], ["=glGetLightfv", "GL_LIGHT0", "GL_SPOT_CUTOFF"],
    ["=glGetMaterialfv", "GL_FRONT", "GL_SHININESS"], ["=glGetMaterialfv", "GL_BACK", "GL_AMBIENT"],
    ["=glGetClipPlane", "GL_CLIP_PLANE0"], ["=glGetError"], ["=glGetString", "GL_VENDOR"],
    ["=glReadPixels", 0, 0, 3, 2, "GL_RGBA", "GL_UNSIGNED_BYTE"],
    ["=glReadPixels", 0, 0, 3, 2, "GL_RGB", "GL_UNSIGNED_BYTE"],
    ["=glReadPixels", 0, 0, 3, 2, "GL_RGBA", "GL_FLOAT"],
    ["=glReadPixels", 0, 0, 3, 2, "GL_RGB", "GL_FLOAT"],
    ["=glReadPixels", 1, 1, 1, 1, "GL_RGBA", "GL_FLOAT"],
    ["=glGetIntegerv", "GL_PACK_ALIGNMENT"],
] + [["=glReadPixels", 1, 0, 3, 2, "GL_DEPTH_COMPONENT", t]
     for t in ("GL_FLOAT", "GL_UNSIGNED_INT", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_BYTE", "GL_INT", "GL_SHORT",
               "GL_BYTE")]
# (a depth clear of 0.3, then a rectangle nearer in one corner: the depth read's shape and
# values as PyOpenGL hands them back)
_CLEARED = [["glClearColor", 0.2, 0.4, 0.6, 0.8], ["glClearDepth", 0.3], ["glEnable", "GL_DEPTH_TEST"],
            ["glClear", "GL_COLOR_BUFFER_BIT"], ["glClear", "GL_DEPTH_BUFFER_BIT"],
            ["glBegin", "GL_QUADS"]] + [["glVertex3f", x, y, -0.5] for x, y in ((-1, -1), (0.2, -1), (0.2, 0.1), (-1, 0.1))] \
    + [["glEnd"]]


def _all_cases():
    cases = [_program(_SETTLE + setup, groups) for _, setup, groups in ERROR_CASES]
    for ops in CONVENTION_CASES.values():
        prog = []
        for op in ops:
            prog += [op, ["?err"]] + CONVENTION_QUERIES
        cases.append({"size": [8, 8], "ops": prog})
    cases.append({"size": [5, 4], "ops": _CLEARED + RETURN_QUERIES})
    return cases


@pytest.fixture(scope="module")
def both():
    cases = _all_cases()
    return run_on_mesa(cases), run_on_ours(cases)


@pytest.mark.parametrize("name", [c[0] for c in ERROR_CASES])
def test_error_codes_match_mesa(both, name):
    k = [c[0] for c in ERROR_CASES].index(name)
    _, _, groups = ERROR_CASES[k]
    mesa, ours = both
    m_errs, m_states, m_inner = _parse(mesa[k], groups)
    o_errs, o_states, o_inner = _parse(ours[k], groups)
    assert [hex(e) for e in o_errs] == [hex(e) for e in m_errs], \
        f"{name}: errors per call group differ (ours vs Mesa); groups={groups}"
    assert o_inner == m_inner, f"{name}: glGetError inside Begin/End returned {o_inner}, Mesa {m_inner}"
    exc = [r for r in ours[k] if "exc" in r]
    assert not exc, f"{name}: pyfixedgl raised with ERROR_CHECKING off: {exc}"


@pytest.mark.parametrize("name", [c[0] for c in ERROR_CASES])
def test_failed_call_leaves_state_unchanged(both, name):
    k = [c[0] for c in ERROR_CASES].index(name)
    _, _, groups = ERROR_CASES[k]
    mesa, ours = both
    m_errs, m_states, _ = _parse(mesa[k], groups)
    o_errs, o_states, _ = _parse(ours[k], groups)
    for g, err in enumerate(m_errs):
        if err == GL_NO_ERROR:
            continue
        assert not _state_diff(m_states[g], m_states[g + 1]), "Mesa changed state?!"
        d = _state_diff(o_states[g], o_states[g + 1])
        assert not d, f"{name}: the failed call group {groups[g]} changed pyfixedgl state: {d}"


@pytest.mark.parametrize("name", [c[0] for c in ERROR_CASES])
def test_state_after_calls_matches_mesa(both, name):
    k = [c[0] for c in ERROR_CASES].index(name)
    _, _, groups = ERROR_CASES[k]
    mesa, ours = both
    _, m_states, _ = _parse(mesa[k], groups)
    _, o_states, _ = _parse(ours[k], groups)
    for g in range(len(m_states)):
        d = _state_diff(m_states[g], o_states[g])
        assert not d, f"{name}: state after group {g} differs (Mesa, ours): {d}"


# --------------------------------------------------------------------------- ERROR_CHECKING on
def _single_call_cases():
    """Cases whose groups are single calls, with the Mesa error of each (computed from Mesa)."""
    return [(name, setup, groups) for name, setup, groups in ERROR_CASES
            if all(len(g) == 1 and not g[0][0].startswith("?") for g in groups)]


def test_error_checking_raises_glerror_named_after_the_function(both):
    """ERROR_CHECKING on: every call Mesa rejects raises GLError(err=code, baseOperation=fn)."""
    from pyfixedgl import GL
    import pyfixedgl
    mesa, ours = both
    names = [c[0] for c in ERROR_CASES]
    problems = []
    assert GL.ERROR_CHECKING is True
    for name, setup, groups in _single_call_cases():
        m_errs, _, _ = _parse(mesa[names.index(name)], groups)
        if m_errs != _parse(ours[names.index(name)], groups)[0]:
            continue    # a wrong error code: reported by test_error_codes_match_mesa[name]
        ctx = pyfixedgl.Context(8, 8)
        GL.ERROR_CHECKING = False
        try:
            for op in _SETTLE + setup:
                getattr(GL, op[0])(*[_decode(GL, a) for a in op[1:]])
            assert GL.glGetError() == 0
        finally:
            GL.ERROR_CHECKING = True
        for g, err in zip(groups, m_errs):
            fname = g[0][0]
            try:
                getattr(GL, fname)(*[_decode(GL, a) for a in g[0][1:]])
            except GL.GLError as e:
                base = getattr(e.baseOperation, "__name__", e.baseOperation)
                if e.err != err or base != fname:
                    problems.append((name, fname, "raised", hex(e.err), base, "Mesa", hex(err)))
            except Exception as e:                                  # noqa: BLE001
                problems.append((name, fname, "raised", repr(e), "Mesa", hex(err)))
            else:
                if err != GL_NO_ERROR:
                    problems.append((name, fname, "no GLError", "Mesa", hex(err)))
            ctx.error = 0
    assert not problems, problems


def test_error_inside_begin_end_is_raised_by_glEnd():
    import pyfixedgl
    from pyfixedgl import GL
    pyfixedgl.Context(8, 8)
    assert GL.ERROR_CHECKING
    GL.glBegin(GL.GL_POINTS)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, [1, 0, 0, 1])     # recorded, not raised yet
    GL.glVertex2f(0, 0)
    with pytest.raises(GL.GLError) as info:
        GL.glEnd()
    assert info.value.err == GL.GL_INVALID_OPERATION
    assert getattr(info.value.baseOperation, "__name__", info.value.baseOperation) == "glEnd"
    assert GL.glGetError() == GL.GL_NO_ERROR                    # PyOpenGL consumed it
    assert list(GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE)) == [1, 1, 1, 1]


def test_error_checking_off_leaves_error_for_glGetError():
    import pyfixedgl
    from pyfixedgl import GL
    pyfixedgl.Context(8, 8)
    GL.ERROR_CHECKING = False
    try:
        GL.glEnable(0x1234)
        GL.glDepthFunc(0x1234)          # a second error: GL keeps only the first
        assert GL.glGetError() == GL.GL_INVALID_ENUM
        assert GL.glGetError() == GL.GL_NO_ERROR
    finally:
        GL.ERROR_CHECKING = True


# --------------------------------------------------------------------------- conventions
def _convention_index(name):
    return len(ERROR_CASES) + list(CONVENTION_CASES).index(name)


@pytest.mark.parametrize("name", list(CONVENTION_CASES))
def test_calling_conventions_match_pyopengl(both, name):
    mesa, ours = both
    k = _convention_index(name)
    assert len(mesa[k]) == len(ours[k])
    ops = []
    for op in CONVENTION_CASES[name]:
        ops += [op, ["?err"]] + CONVENTION_QUERIES
    problems = []
    for op, m, o in zip(ops, mesa[k], ours[k]):
        if "exc" in o or "exc" in m:
            problems.append((op, "Mesa", m.get("exc"), "ours", o.get("exc")))
            continue
        if op[0] == "?err" and m["err"] != o["err"]:
            problems.append((op, "err", m["err"], o["err"]))
        if op[0].startswith("="):       # values only: the return types have their own test
            mv, ov = m["value"], o["value"]
            if not (len(mv) == len(ov) and np.allclose(mv, ov, rtol=1e-6)):
                problems.append((op, "PyOpenGL/Mesa:", mv, "ours:", ov))
    assert not problems, "\n".join(map(str, problems))


@pytest.mark.parametrize("query", [" ".join(map(str, q)) for q in RETURN_QUERIES])
def test_return_types_match_pyopengl(both, query):
    mesa, ours = both
    k = len(ERROR_CASES) + len(CONVENTION_CASES)
    i = len(_CLEARED) + [" ".join(map(str, q)) for q in RETURN_QUERIES].index(query)
    m, o = mesa[k][i], ours[k][i]
    assert "exc" not in o, o
    if query.startswith("=glGetString"):
        assert o["type"] == m["type"] == "bytes"
        return
    assert (o["type"], o["dtype"], o["shape"]) == (m["type"], m["dtype"], m["shape"]), \
        f"{query}: PyOpenGL on Mesa returns {m['type']} {m['dtype']} {m['shape']}, " \
        f"pyfixedgl {o['type']} {o['dtype']} {o['shape']}"
    if m["value"] is not None:
        np.testing.assert_allclose(o["value"], m["value"], rtol=1e-6, atol=1e-7)


def test_viewport_unpacks_and_readpixels_forms():
    import pyfixedgl
    from pyfixedgl import GL
    pyfixedgl.Context(6, 4)
    GL.glViewport(1, 2, 3, 2)
    x, y, w, h = GL.glGetDoublev(GL.GL_VIEWPORT)
    assert (x, y, w, h) == (1, 2, 3, 2)
    x, y, w, h = GL.glGetIntegerv(GL.GL_VIEWPORT)
    assert (x, y, w, h) == (1, 2, 3, 2)
    data = GL.glReadPixels(0, 0, 6, 4, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    assert isinstance(data, bytes) and len(data) == 6 * 4 * 4
    f = GL.glReadPixels(0, 0, 6, 4, GL.GL_RGBA, GL.GL_FLOAT)
    assert isinstance(f, np.ndarray) and f.dtype == np.float32 and f.size == 6 * 4 * 4


def test_three_element_position_warns_once_and_is_directional(both):
    import pyfixedgl
    from pyfixedgl import GL
    from pyfixedgl.api import lighting
    pyfixedgl.Context(4, 4)
    lighting._warned_position3 = False          # the warning is once per process
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [1.0, 2.0, 3.0])
        GL.glLightfv(GL.GL_LIGHT1, GL.GL_POSITION, (4.0, 5.0, 6.0))
    assert len([x for x in w if "GL_POSITION" in str(x.message)]) == 1, [str(x.message) for x in w]
    np.testing.assert_array_equal(GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_POSITION), [1, 2, 3, 0])
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, [0.5, 0.25, 1.0])     # 3-element colour: no warning
    assert not w
    np.testing.assert_array_equal(GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE)[:3], [0.5, 0.25, 1.0])


if __name__ == "__main__":
    _mesa_main()
