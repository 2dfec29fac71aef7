"""Matrices (pyfixedgl/matrix.py, api/transform.py) against the GL 1.5 specification's
matrices (section 2.11.2), computed here in float64.

Each transform is set through the public API and read back with glGetDoublev; products of
random sequences, the inverses Mesa's routines compute for each matrix type, the length-
preserving analysis that decides eye- or object-space lighting, and the stacks.
"""
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, given, settings, strategies as st

import pyfixedgl
from pyfixedgl import GL
from pyfixedgl import matrix as M



def failures_of(check, *strategies, max_examples=60):
    """Run ``check`` on hypothesis examples (fixed seed, no database, no shrinking) and
    return the failing ones as [(args, message)], for the caller to assert on: hypothesis
    itself never sees a failure, so it writes nothing into the checkout."""
    bad = []

    @settings(max_examples=max_examples, derandomize=True, deadline=None, database=None,
              phases=[Phase.explicit, Phase.generate], suppress_health_check=list(HealthCheck))
    @given(st.tuples(*strategies))
    def run(args):
        try:
            check(*args)
        except AssertionError as exc:
            bad.append((args, str(exc)[:800]))
    run()
    return bad


def assert_no_failures(bad):
    assert not bad, f"{len(bad)} failing examples; first ones:\n" + "\n".join(
        f"{args!r}: {msg}" for args, msg in bad[:3])


# --------------------------------------------------------------------------- the spec, float64
def spec_rotate(angle, x, y, z):
    """GL 1.5 spec 2.11.2: R = u u^T + cos(a) (I - u u^T) + sin(a) S, u = (x,y,z)/|(x,y,z)|."""
    u = np.array([x, y, z], np.float64)
    u = u / np.linalg.norm(u)
    a = math.radians(angle)
    S = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    uu = np.outer(u, u)
    R = np.eye(4)
    R[:3, :3] = uu + math.cos(a) * (np.eye(3) - uu) + math.sin(a) * S
    return R


def spec_translate(x, y, z):
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T


def spec_scale(x, y, z):
    return np.diag([x, y, z, 1.0])


def spec_frustum(l, r, b, t, n, f):
    return np.array([[2 * n / (r - l), 0, (r + l) / (r - l), 0],
                     [0, 2 * n / (t - b), (t + b) / (t - b), 0],
                     [0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)],
                     [0, 0, -1, 0]])


def spec_ortho(l, r, b, t, n, f):
    return np.array([[2 / (r - l), 0, 0, -(r + l) / (r - l)],
                     [0, 2 / (t - b), 0, -(t + b) / (t - b)],
                     [0, 0, -2 / (f - n), -(f + n) / (f - n)],
                     [0, 0, 0, 1]])


SPEC = {"glRotatef": spec_rotate, "glTranslatef": spec_translate, "glScalef": spec_scale,
        "glFrustum": spec_frustum, "glOrtho": spec_ortho}


def f32(*v):
    """GL takes float arguments: the spec matrix is built from the float32 values."""
    return [float(np.float32(x)) for x in v]


def read(pname=GL.GL_MODELVIEW_MATRIX):
    """The current matrix as a math matrix (GL returns it column-major)."""
    m = np.asarray(GL.glGetDoublev(pname), np.float64).reshape(16)
    return m.reshape(4, 4).T


def close(ours, spec, scale, rtol=1e-6):
    err = np.max(np.abs(ours - spec))
    assert err <= rtol * scale, f"max |ours - spec| = {err:g} > {rtol:g} * {scale:g}\n{ours}\n{spec}"


@pytest.fixture(autouse=True)
def context():
    ctx = pyfixedgl.Context(8, 8)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    return ctx


# --------------------------------------------------------------------------- single matrices
angles = st.floats(-720, 720, allow_nan=False)
coords = st.floats(-100, 100, allow_nan=False)
axis = st.tuples(coords, coords, coords).filter(lambda a: np.linalg.norm(a) > 1e-2)


def test_rotate_is_the_spec_rotation():
    def check(angle, ax):
        GL.glLoadIdentity()
        GL.glRotatef(angle, *ax)
        close(read(), spec_rotate(*f32(angle, *ax)), 1.0, rtol=2e-6)


@pytest.mark.parametrize("ax", [(1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -2, 0), (0, 0, -3)])
@pytest.mark.parametrize("angle", [0.0, 30.0, 90.0, -135.0, 180.0, 270.0, 1e-3])
def test_rotate_about_the_axes(angle, ax):
    GL.glLoadIdentity()
    GL.glRotatef(angle, *ax)
    close(read(), spec_rotate(angle, *ax), 1.0, rtol=2e-7)


def test_rotate_zero_axis_leaves_the_matrix():
    GL.glTranslatef(1, 2, 3)
    before = read()
    GL.glRotatef(40, 0, 0, 0)
    np.testing.assert_array_equal(read(), before)


def test_translate_and_scale():
    def check(x, y, z):
        GL.glLoadIdentity()
        GL.glTranslatef(x, y, z)
        close(read(), spec_translate(*f32(x, y, z)), 1.0, rtol=0)
        GL.glLoadIdentity()
        GL.glScalef(x, y, z)
        close(read(), spec_scale(*f32(x, y, z)), 1.0, rtol=0)
    assert_no_failures(failures_of(check, coords, coords, coords))


boxes = st.tuples(st.floats(-50, 50), st.floats(0.05, 50), st.floats(-50, 50), st.floats(0.05, 50),
                  st.floats(0.01, 20), st.floats(0.05, 500))


def test_frustum_and_ortho():
    def check(box):
        x0, w, y0, h, n, depth = box
        l, r, b, t, n, f = f32(x0, x0 + w, y0, y0 + h, n, n + depth)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glFrustum(l, r, b, t, n, f)
        spec = spec_frustum(l, r, b, t, n, f)
        close(read(GL.GL_PROJECTION_MATRIX), spec, np.max(np.abs(spec)), rtol=2e-6)
        GL.glLoadIdentity()
        GL.glOrtho(l, r, b, t, -n, f)
        spec = spec_ortho(l, r, b, t, -n, f)
        close(read(GL.GL_PROJECTION_MATRIX), spec, np.max(np.abs(spec)), rtol=2e-6)
    assert_no_failures(failures_of(check, boxes))


# --------------------------------------------------------------------------- products
small = st.floats(-10, 10, allow_nan=False)
ops = st.one_of(
    st.tuples(st.just("glRotatef"), angles, st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1)).filter(
        lambda o: np.linalg.norm(o[2:]) > 0.05),
    st.tuples(st.just("glTranslatef"), small, small, small),
    st.tuples(st.just("glScalef"), st.floats(0.1, 4), st.floats(0.1, 4), st.floats(0.1, 4)),
    st.tuples(st.just("glScalef"), st.floats(-4, 4).filter(lambda s: abs(s) > 0.1)).map(
        lambda o: (o[0], o[1], o[1], o[1])),
    st.tuples(st.just("glMultMatrixf"), st.lists(small, min_size=16, max_size=16)),
    st.tuples(st.just("glFrustum"), st.just(-1.0), st.floats(0.5, 2), st.just(-1.0), st.floats(0.5, 2),
              st.floats(0.5, 2), st.floats(3, 50)),
    st.tuples(st.just("glOrtho"), st.just(-2.0), st.floats(0.5, 2), st.just(-2.0), st.floats(0.5, 2),
              st.floats(-5, 0), st.floats(1, 5)),
)


def _check_product(seq):
    GL.glLoadIdentity()
    spec = np.eye(4)
    bound = 1.0      # |error| <= n eps prod |factor| (loose, entrywise)
    for op in seq:
        name, args = op[0], op[1:]
        getattr(GL, name)(*args)
        if name == "glMultMatrixf":
            F = np.array(f32(*args[0]), np.float64).reshape(4, 4).T
        else:
            F = SPEC[name](*f32(*args))
        spec = spec @ F
        bound *= max(1.0, np.abs(F).sum(axis=1).max())
    close(read(), spec, bound, rtol=4e-7 * len(seq) * 4)


def test_products_are_the_spec_products():
    assert_no_failures(failures_of(_check_product, st.lists(ops, min_size=1, max_size=6), max_examples=150))


def test_affine_products_are_the_spec_products():
    """The same without projections: the part of the product test the projection bugs
    (test_*_after_projection_*) do not reach."""
    def affine_only(o):
        if o[0] == "glMultMatrixf":
            m = list(o[1])
            m[3] = m[7] = m[11] = 0.0
            m[15] = 1.0
            return (o[0], m)
        return o
    affine = ops.filter(lambda o: o[0] != "glFrustum").map(affine_only)
    assert_no_failures(failures_of(_check_product, st.lists(affine, min_size=1, max_size=6), max_examples=150))


@pytest.mark.parametrize("mode", ["frustum", "ortho"])
def test_translate_after_projection_updates_the_bottom_row(mode):
    """Mesa's _math_matrix_translate updates m[12..15]: with a projective matrix the
    bottom row changes (glFrustum then glTranslatef in GL_PROJECTION mode)."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    getattr(GL, "glFrustum" if mode == "frustum" else "glOrtho")(-1, 1, -1, 1, 1, 3)
    GL.glTranslatef(0.5, -0.25, -2.0)
    P = (spec_frustum if mode == "frustum" else spec_ortho)(-1, 1, -1, 1, 1, 3)
    close(read(GL.GL_PROJECTION_MATRIX), P @ spec_translate(0.5, -0.25, -2.0), 4.0)


@pytest.mark.parametrize("mode", ["frustum", "ortho"])
def test_scale_after_projection_scales_the_bottom_row(mode):
    """Mesa's _math_matrix_scale scales m[3], m[7], m[11] too."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    getattr(GL, "glFrustum" if mode == "frustum" else "glOrtho")(-1, 1, -1, 1, 1, 3)
    GL.glScalef(2.0, 3.0, 0.5)
    P = (spec_frustum if mode == "frustum" else spec_ortho)(-1, 1, -1, 1, 1, 3)
    close(read(GL.GL_PROJECTION_MATRIX), P @ spec_scale(2.0, 3.0, 0.5), 4.0)


def test_load_and_mult_matrix_take_column_major_arrays():
    m = np.arange(1, 17, dtype=np.float64)
    GL.glLoadMatrixd(m)
    np.testing.assert_array_equal(read(), m.reshape(4, 4).T)
    GL.glLoadMatrixf(m.reshape(4, 4))            # a (4,4) array is read in memory order too
    np.testing.assert_array_equal(read(), m.reshape(4, 4).T)
    GL.glLoadIdentity()
    GL.glMultMatrixf(list(m))
    np.testing.assert_array_equal(read(), m.reshape(4, 4).T)


# --------------------------------------------------------------------------- inverses
def _matrix(seq):
    m = M.Matrix()
    for name, *args in seq:
        getattr(m, name)(*args)
    return m


INVERSE_CASES = {
    "identity": [],
    "translation": [("translate", 1.5, -2.0, 3.25)],
    "2d_scale_translate": [("scale", 2.0, 0.5, 1.0), ("translate", 1.0, 2.0, 0.0)],
    "3d_no_rot": [("scale", 2.0, 3.0, 0.25), ("translate", 1.0, -2.0, 5.0)],
    "rotation": [("rotate", 33.0, 1.0, 2.0, 3.0)],
    "rotation_translation": [("translate", 1.0, 2.0, -7.0), ("rotate", -71.0, 0.3, -1.0, 0.2)],
    "2d_rotation": [("rotate", 25.0, 0.0, 0.0, 1.0), ("translate", 3.0, 1.0, 0.0)],
    "uniform_scale_rotation": [("rotate", 50.0, 1.0, 1.0, 0.0), ("scale", 3.0, 3.0, 3.0),
                               ("translate", 0.5, 0.5, 0.5)],
    "general_3d": [("rotate", 50.0, 1.0, 1.0, 0.0), ("scale", 3.0, 0.5, 2.0), ("rotate", 20.0, 0.0, 1.0, 1.0)],
    "perspective": [("frustum", -1.0, 1.0, -0.75, 0.75, 1.0, 100.0)],
    "perspective_times_view": [("frustum", -1.0, 2.0, -0.5, 0.75, 0.5, 30.0), ("translate", 0.0, 0.0, -5.0),
                               ("rotate", 30.0, 0.0, 1.0, 0.0)],
    "ortho": [("ortho", -2.0, 3.0, -1.0, 4.0, -10.0, 10.0)],
    "loaded_general": [("load", [2, 1, 0, 0.5, 0, 3, 1, 0, 1, 0, 4, 0.25, 1, 2, 3, 1])],
    "multiplied_general": [("rotate", 10.0, 1.0, 0.0, 0.0),
                           ("mul_floats", [1, 0.5, 0, 0, 0, 1, 0.25, 0, 0, 0, 1, 0, 3, 2, 1, 1])],
}


def _spec_of(m):
    return np.asarray(m.m, np.float64).reshape(4, 4).T


@pytest.mark.parametrize("name", list(INVERSE_CASES))
def test_inverse_matches_float64_inverse(name):
    m = _matrix(INVERSE_CASES[name])
    A = _spec_of(m)
    inv = np.asarray(m.inv, np.float64).reshape(4, 4).T
    exact = np.linalg.inv(A)
    cond = np.linalg.cond(A)
    close(inv, exact, np.max(np.abs(exact)), rtol=4e-7 * cond)
    assert not m.flags & M.FLAG_SINGULAR


@pytest.mark.parametrize("seq", [[("scale", 0.0, 1.0, 1.0)], [("scale", 1.0, 1.0, 0.0), ("rotate", 30, 1, 1, 1)],
                                 [("load", [0.0] * 16)]])
def test_singular_matrix_is_flagged_not_raised(seq):
    m = _matrix(seq)
    inv = np.asarray(m.inv)
    assert inv.shape == (16,) and np.all(np.isfinite(inv))
    assert m.flags & M.FLAG_SINGULAR


@pytest.mark.parametrize("seq,expected", [
    ([], True),
    ([("rotate", 30.0, 1.0, 2.0, 3.0), ("translate", 1.0, 2.0, 3.0)], True),
    ([("scale", 1.0, 1.0, 1.0)], False),                  # the UNIFORM_SCALE flag is set anyway
    ([("scale", 2.0, 2.0, 2.0)], False),
    ([("rotate", 30.0, 0.0, 0.0, 1.0), ("scale", 1.0, 2.0, 1.0)], False),
    ([("load", [0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1])], True),   # analysed from scratch
    ([("load", [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1])], False),
])
def test_length_preserving_analysis(seq, expected):
    """Mesa reference 2.1: only rotations and translations are length preserving."""
    assert _matrix(seq).is_length_preserving() is expected


# --------------------------------------------------------------------------- stacks
def test_push_pop_restores_exactly():
    GL.glRotatef(31, 1, 2, 3)
    saved = read()
    GL.glPushMatrix()
    assert GL.glGetIntegerv(GL.GL_MODELVIEW_STACK_DEPTH) == 2
    GL.glTranslatef(1, 2, 3)
    GL.glScalef(2, 3, 4)
    np.testing.assert_array_equal(read()[:3, :3], (saved @ spec_scale(2, 3, 4))[:3, :3].astype(np.float32))
    GL.glPopMatrix()
    np.testing.assert_array_equal(read(), saved)
    assert GL.glGetIntegerv(GL.GL_MODELVIEW_STACK_DEPTH) == 1


def test_stacks_are_separate_per_mode():
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glOrtho(-1, 1, -1, 1, -1, 1)
    GL.glPushMatrix()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glTranslatef(5, 0, 0)
    assert GL.glGetIntegerv(GL.GL_PROJECTION_STACK_DEPTH) == 2
    assert GL.glGetIntegerv(GL.GL_MODELVIEW_STACK_DEPTH) == 1
    close(read(GL.GL_PROJECTION_MATRIX), spec_ortho(-1, 1, -1, 1, -1, 1), 1.0, rtol=0)
    close(read(), spec_translate(5, 0, 0), 1.0, rtol=0)


# --------------------------------------------------------------------------- Mesa, bit for bit
def test_numba_sin_cos_are_the_c_librarys():
    """rotate_in_place computes sinf/cosf in Numba; m_matrix.c calls the C library's.
    Numba's float32 math.sin/cos must be those, bit for bit, on the angles lecture code
    uses (whole and fractional degrees, animation counters) and on arbitrary floats."""
    import ctypes
    import ctypes.util
    from numba import njit

    libm = ctypes.CDLL(ctypes.util.find_library("m") or "libm.so.6")
    for name in ("sinf", "cosf"):
        getattr(libm, name).restype = ctypes.c_float
        getattr(libm, name).argtypes = [ctypes.c_float]

    @njit
    def numba_sin_cos(x, s, c):
        for i in range(x.shape[0]):
            s[i] = math.sin(x[i]); c[i] = math.cos(x[i])

    rng = np.random.default_rng(7)
    deg = np.concatenate([np.arange(-1440, 1440.25, 0.25), rng.uniform(-1e5, 1e5, 4000)]).astype(np.float32)
    raw = rng.integers(0, 2 ** 32, 4000, dtype=np.uint64).astype(np.uint32).view(np.float32)
    x = np.concatenate([(deg.astype(np.float64) * math.pi / 180.0).astype(np.float32),
                        raw[np.isfinite(raw)]])
    s, c = np.empty_like(x), np.empty_like(x)
    numba_sin_cos(x, s, c)
    ref_s = np.array([libm.sinf(float(v)) for v in x], np.float32)
    ref_c = np.array([libm.cosf(float(v)) for v in x], np.float32)
    assert np.array_equal(s.view(np.uint32), ref_s.view(np.uint32))
    assert np.array_equal(c.view(np.uint32), ref_c.view(np.uint32))


def _builder_programs():
    """Call programs (test_gl_errors' format) of the matrix builders, reading the modelview
    after every call: the rotations a lecture program's loop makes (7 * i degrees about
    (1, 1, 0)), the axis shortcuts, negative and unnormalised axes, a too-short axis, and
    products of rotations with translations, scales and glMultMatrixf."""
    rng = np.random.default_rng(11)
    read = ["=glGetFloatv", "GL_MODELVIEW_MATRIX"]
    progs = []
    ops = [["glMatrixMode", "GL_MODELVIEW"]]
    for i in range(0, 200, 7):
        ops += [["glPushMatrix"], ["glTranslatef", -2.0 + 4.0 * (i % 20) / 19.0, 0.3, 0.0],
                ["glRotatef", 7.0 * i, 1.0, 1.0, 0.0], read, ["glPopMatrix"]]
    progs.append({"size": [4, 4], "ops": ops})
    axes = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -2, 0), (0, 0, -3), (0, 0, 0), (1e-5, 0, 1e-5),
            (0.3, -1.0, 0.2), (1, 2, 3), (0, 1, 1), (1, 0, 1)]
    ops = [["glMatrixMode", "GL_MODELVIEW"]]
    for ax in axes:
        for angle in (30.0, -135.0, 0.1, 1e3 + 0.5, 33.3):
            ops += [["glRotatef", angle, *ax], read]
    progs.append({"size": [4, 4], "ops": ops})
    for _ in range(6):
        ops = [["glMatrixMode", "GL_MODELVIEW"]]
        for _ in range(12):
            k = rng.integers(5)
            if k == 0:
                ops.append(["glRotatef", float(rng.uniform(-400, 400)), *map(float, rng.uniform(-3, 3, 3))])
            elif k == 1:
                ops.append(["glTranslatef", *map(float, rng.uniform(-5, 5, 3))])
            elif k == 2:
                ops.append(["glScalef", *map(float, rng.uniform(-2, 2, 3))])
            elif k == 3:
                ops.append(["glMultMatrixf", [float(v) for v in rng.uniform(-1, 1, 16)]])
            else:
                ops.append(["glRotated", float(rng.uniform(-90, 90)), 0.0, 0.0, float(rng.uniform(-1, 1))])
            ops.append(read)
        progs.append({"size": [4, 4], "ops": ops})
    return progs


def test_matrix_builders_match_mesa_bit_for_bit():
    from test_gl_errors import run_on_mesa, run_on_ours

    progs = _builder_programs()
    mesa, ours = run_on_mesa(progs), run_on_ours(progs)
    reads = 0
    for p, (m, o) in enumerate(zip(mesa, ours)):
        for k, (a, b) in enumerate(zip(m, o)):
            assert a == b, (f"program {p}, op {k} {progs[p]['ops'][k]}: Mesa {a} ours {b}; "
                            f"after {progs[p]['ops'][max(0, k - 2):k]}")
            reads += "value" in a
    assert reads > 150


def test_numba_analysis_and_inverse_are_the_matrix_class_ones():
    """matrix.analyse / matrix.invert (the draw segments' batch, vertex.segment_records)
    give Matrix.type's type and flags and Matrix.inv's inverse, bit for bit, on random
    builder sequences: translations, rotations (axis-aligned and not), uniform and
    non-uniform scales, frustum / ortho, loaded and multiplied matrices, singular ones."""
    from pyfixedgl import matrix as M
    rng = np.random.default_rng(11)
    for _ in range(1000):
        a = M.Matrix()
        for _ in range(rng.integers(0, 5)):
            c = rng.integers(0, 7)
            if c == 0:
                a.translate(*rng.choice([0.0, 0.0, 1.5, -2.0], 3))
            elif c == 1:
                a.rotate(float(rng.choice([0, 90, 33, 180])), *rng.choice([0.0, 0.0, 1.0, -1.0, 0.3], 3))
            elif c == 2:
                s = float(rng.choice([1.0, 2.0, 0.5, 0.0, -1.0]))
                a.scale(s, *rng.choice([s, s, 1.0, 3.0], 2))
            elif c == 3:
                a.frustum(-1, 1, -1, 1, 1, 10)
            elif c == 4:
                a.ortho(-1, 1, -1, 1, -1, 1)
            elif c == 5:
                m = rng.choice([0.0, 0.0, 0.0, 1.0, -1.0, 0.5], 16).astype(np.float32)
                if rng.random() < 0.5:
                    m[[3, 7, 11]] = 0.0
                    m[15] = 1.0
                a.load(m)
            else:
                t = rng.uniform(0, 6)
                m = np.eye(4, dtype=np.float32)
                m[:2, :2] = [[np.cos(t), -np.sin(t)], [np.sin(t), np.cos(t)]]
                a.mul_floats(m.reshape(16))
        m, flags, dirty = a.m.copy(), a.flags, a._dirty_flags
        t, f = M.analyse(m, flags, dirty)
        assert (t, f) == (a.type, a.flags)
        ok, inv = M.invert(m, t, f)
        assert np.array_equal(inv, a.inv) and ok == (not a.flags & M.FLAG_SINGULAR)
