"""4x4 matrices built exactly as Mesa builds them (``src/mesa/math/m_matrix.c``).

Mesa keeps, beside the 16 floats (column-major, as GL), a set of *flags* that say
what kind of transforms went into the matrix, and from them a *type* that selects the
inversion routine.  Both matter for pixels: the inverse (used for normals) is computed
differently for a rotation, a uniform scale or a general matrix, and whether the
modelview is "length preserving" decides eye-space or object-space lighting
(reference 2.1).  Everything is float32 with Mesa's operation order; ``sinf``/``cosf``/
``sqrtf`` come from the C library, as in Mesa.
"""
import ctypes
import ctypes.util
import math

import numpy as np
from numba import njit

f32 = np.float32

# --- flags (m_matrix.c) -------------------------------------------------------
FLAG_IDENTITY = 0
FLAG_GENERAL = 0x1
FLAG_ROTATION = 0x2
FLAG_TRANSLATION = 0x4
FLAG_UNIFORM_SCALE = 0x8
FLAG_GENERAL_SCALE = 0x10
FLAG_GENERAL_3D = 0x20
FLAG_PERSPECTIVE = 0x40
FLAG_SINGULAR = 0x80
FLAGS_GEOMETRY = 0x7F
FLAGS_ANGLE_PRESERVING = FLAG_ROTATION | FLAG_TRANSLATION | FLAG_UNIFORM_SCALE
FLAGS_LENGTH_PRESERVING = FLAG_ROTATION | FLAG_TRANSLATION
FLAGS_3D = (FLAG_ROTATION | FLAG_TRANSLATION | FLAG_UNIFORM_SCALE | FLAG_GENERAL_SCALE
            | FLAG_GENERAL_3D)

# --- types ------------------------------------------------------------------------
TYPE_GENERAL, TYPE_IDENTITY, TYPE_3D_NO_ROT, TYPE_PERSPECTIVE, TYPE_2D, TYPE_2D_NO_ROT, TYPE_3D = range(7)

_libm = None
try:
    _libm = ctypes.CDLL(ctypes.util.find_library("m") or "libm.so.6")
    for _name in ("sinf", "cosf", "sqrtf"):
        getattr(_libm, _name).restype = ctypes.c_float
        getattr(_libm, _name).argtypes = [ctypes.c_float]
except OSError:  # pragma: no cover - no C library: fall back to numpy
    _libm = None


def sinf(x):
    return f32(_libm.sinf(float(f32(x)))) if _libm else f32(math.sin(float(f32(x))))


def cosf(x):
    return f32(_libm.cosf(float(f32(x)))) if _libm else f32(math.cos(float(f32(x))))


def sqrtf(x):
    return f32(math.sqrt(float(f32(x))))  # IEEE sqrt is correctly rounded: same as sqrtf


def test_flags(flags, mask):
    """TEST_MAT_FLAGS: are all geometry flags of the matrix inside ``mask``?"""
    return (FLAGS_GEOMETRY & ~mask & flags) == 0


# --- kernels (float32, Mesa's order: left-to-right sums, no FMA) ------------------------
@njit(cache=True)
def identity16():
    """A fresh identity matrix (np.eye is slow to compile in Numba: every kernel below
    that starts from one would pay for it)."""
    m = np.zeros(16, np.float32)
    m[0] = 1.0; m[5] = 1.0; m[10] = 1.0; m[15] = 1.0
    return m


@njit(cache=True, error_model="numpy")
def matmul4(a, b):
    """P = A * B, all 16 entries (m_matrix.c: matmul4)."""
    p = np.empty(16, np.float32)
    for i in range(4):
        ai0 = a[i]; ai1 = a[4 + i]; ai2 = a[8 + i]; ai3 = a[12 + i]
        for j in range(4):
            p[4 * j + i] = ai0 * b[4 * j] + ai1 * b[4 * j + 1] + ai2 * b[4 * j + 2] + ai3 * b[4 * j + 3]
    return p


@njit(cache=True, error_model="numpy")
def matmul34(a, b):
    """P = A * B for matrices whose bottom row is (0,0,0,1) (m_matrix.c: matmul34)."""
    p = np.empty(16, np.float32)
    for i in range(3):
        ai0 = a[i]; ai1 = a[4 + i]; ai2 = a[8 + i]; ai3 = a[12 + i]
        for j in range(3):
            p[4 * j + i] = ai0 * b[4 * j] + ai1 * b[4 * j + 1] + ai2 * b[4 * j + 2]
        p[12 + i] = ai0 * b[12] + ai1 * b[13] + ai2 * b[14] + ai3
    p[3] = 0.0; p[7] = 0.0; p[11] = 0.0; p[15] = 1.0
    return p


@njit(cache=True, error_model="numpy")
def invert_general(m):
    """Gaussian elimination with partial pivoting (util_invert_mat4x4). Returns (ok, inv)."""
    w = np.zeros((4, 8), np.float32)
    for r in range(4):
        for c in range(4):
            w[r, c] = m[4 * c + r]
        w[r, 4 + r] = 1.0
    order = np.arange(4)
    for col in range(4):
        # choose the pivot: largest magnitude in this column at or below the diagonal
        best = col
        for r in range(col + 1, 4):
            if abs(w[order[r], col]) > abs(w[order[best], col]):
                best = r
        order[col], order[best] = order[best], order[col]
        piv = w[order[col], col]
        if piv == 0.0:
            return False, identity16()
        for r in range(col + 1, 4):
            f = w[order[r], col] / piv
            for c in range(col + 1, 8):
                w[order[r], c] -= f * w[order[col], c]
    out = np.empty(16, np.float32)
    for c in range(4):
        for r in range(3, -1, -1):
            s = w[order[r], 4 + c]
            for k in range(r + 1, 4):
                s -= w[order[r], k] * out[4 * c + k]
            out[4 * c + r] = s / w[order[r], r]
    # out holds columns of the inverse: out[4*c + r] = inv(r, c)
    return True, out


@njit(cache=True, error_model="numpy")
def invert_3d_general(m):
    """Cofactor inverse of the upper 3x3 with Mesa's split determinant (invert_matrix_3d_general)."""
    out = identity16()
    pos = np.float32(0.0); neg = np.float32(0.0)
    terms = (m[0] * m[5] * m[10], m[1] * m[6] * m[8], m[2] * m[4] * m[9],
             -m[2] * m[5] * m[8], -m[1] * m[4] * m[10], -m[0] * m[6] * m[9])
    for t in terms:
        if t >= 0.0:
            pos += t
        else:
            neg += t
    det = pos + neg
    if abs(det) < np.float32(1e-25):
        return False, out
    det = np.float32(1.0) / det
    # MAT(m,r,c) = m[4c + r]
    out[0] = (m[5] * m[10] - m[6] * m[9]) * det
    out[4] = -(m[4] * m[10] - m[6] * m[8]) * det
    out[8] = (m[4] * m[9] - m[5] * m[8]) * det
    out[1] = -(m[1] * m[10] - m[2] * m[9]) * det
    out[5] = (m[0] * m[10] - m[2] * m[8]) * det
    out[9] = -(m[0] * m[9] - m[1] * m[8]) * det
    out[2] = (m[1] * m[6] - m[2] * m[5]) * det
    out[6] = -(m[0] * m[6] - m[2] * m[4]) * det
    out[10] = (m[0] * m[5] - m[1] * m[4]) * det
    for r in range(3):
        out[12 + r] = -(m[12] * out[r] + m[13] * out[4 + r] + m[14] * out[8 + r])
    return True, out


@njit(cache=True, error_model="numpy")
def _axis_rotation(m, i, j, s, c, negative):
    """A rotation about one axis: rows/columns i, j get cos on the diagonal and the sine,
    negated about a negative axis (m[4 * col + row])."""
    m[5 * i] = c
    m[5 * j] = c
    m[4 * j + i] = s if negative else -s
    m[4 * i + j] = -s if negative else s


@njit(cache=True, error_model="numpy")
def rotation(x, y, z, s, c):
    """The matrix of _math_matrix_rotate (float32 arguments, s = sinf, c = cosf): the
    axis-aligned shortcuts, else the normalised-axis formula.  Returns (ok, m); not ok
    when the axis is shorter than 1e-4 (Mesa leaves the matrix as it is)."""
    m = identity16()
    optimized = False
    if x == 0.0:
        if y == 0.0:
            if z != 0.0:
                optimized = True
                _axis_rotation(m, 0, 1, s, c, z < 0.0)
        elif z == 0.0:
            optimized = True
            _axis_rotation(m, 2, 0, s, c, y < 0.0)
    elif y == 0.0:
        if z == 0.0:
            optimized = True
            _axis_rotation(m, 1, 2, s, c, x < 0.0)
    if not optimized:
        mag = np.sqrt(x * x + y * y + z * z)
        if mag <= np.float32(1.0e-4):
            return False, m
        x = x / mag; y = y / mag; z = z / mag
        xx = x * x; yy = y * y; zz = z * z
        xy = x * y; yz = y * z; zx = z * x
        xs = x * s; ys = y * s; zs = z * s
        one_c = np.float32(1.0) - c
        # m[4 * col + row]
        m[0] = (one_c * xx) + c; m[4] = (one_c * xy) - zs; m[8] = (one_c * zx) + ys
        m[1] = (one_c * xy) + zs; m[5] = (one_c * yy) + c; m[9] = (one_c * yz) - xs
        m[2] = (one_c * zx) - ys; m[6] = (one_c * yz) + xs; m[10] = (one_c * zz) + c
    return True, m


@njit(cache=True, error_model="numpy")
def translate_in_place(m, x, y, z):
    """_math_matrix_translate: all four rows (the bottom row matters when projective).
    ``x, y, z`` arrive as Python floats (cheaper to pass than numpy scalars) and are made
    GLfloat here, as _mesa_Translatef receives them."""
    x = np.float32(x); y = np.float32(y); z = np.float32(z)
    for i in range(4):
        m[12 + i] = m[i] * x + m[4 + i] * y + m[8 + i] * z + m[12 + i]


@njit(cache=True, error_model="numpy")
def rotate_in_place(m, affine, angle, x, y, z):
    """_mesa_Rotatef -> _math_matrix_rotate -> _math_matrix_mul_floats, in one call.

    The arguments arrive as Python floats and are made GLfloat here; s = sinf(angle *
    M_PI / 180.0) with the product in double, as m_matrix.c writes it.  Numba's float32
    math.sin/math.cos call the C library's sinf/cosf (tests/test_matrix.py checks them bit
    for bit against libm through ctypes).  ``affine``: the flags after the rotation are
    inside MAT_FLAGS_3D, so matmul34 (else matmul4).  Returns False, leaving ``m`` as it
    is, for an axis shorter than 1e-4."""
    a = np.float32(angle)
    rad = np.float32(np.float64(a) * math.pi / 180.0)
    ok, r = rotation(np.float32(x), np.float32(y), np.float32(z), math.sin(rad), math.cos(rad))
    if not ok:
        return False
    p = matmul34(m, r) if affine else matmul4(m, r)
    for i in range(16):
        m[i] = p[i]
    return True


@njit(cache=True, error_model="numpy")
def invert_3d_angle_preserving(m, uniform_scale, rotation, translation):
    """invert_matrix_3d for flags inside ANGLE_PRESERVING: transpose (scaled by 1/|row|^2
    with a uniform scale), or a pure translation. Returns (ok, inv)."""
    out = identity16()
    if uniform_scale:
        scale = m[0] * m[0] + m[4] * m[4] + m[8] * m[8]
        if scale == 0.0:
            return False, out
        scale = np.float32(1.0) / scale
        for r in range(3):
            for c in range(3):
                out[4 * c + r] = scale * m[4 * r + c]
    elif rotation:
        for r in range(3):
            for c in range(3):
                out[4 * c + r] = m[4 * r + c]
    else:  # pure translation
        out[12] = -m[12]; out[13] = -m[13]; out[14] = -m[14]
        return True, out
    if translation:
        for r in range(3):
            out[12 + r] = -(m[12] * out[r] + m[13] * out[4 + r] + m[14] * out[8 + r])
    return True, out


@njit(cache=True, error_model="numpy")
def invert_no_rot(m, dims, translation):
    """invert_matrix_3d_no_rot / invert_matrix_2d_no_rot. Returns (ok, inv)."""
    out = identity16()
    for i in range(dims):
        if m[5 * i] == 0.0:
            return False, out
    for i in range(dims):
        out[5 * i] = np.float32(1.0) / m[5 * i]
    if translation:
        for i in range(dims):
            out[12 + i] = -(m[12 + i] * out[5 * i])
    return True, out


class Matrix:
    """Mesa's GLmatrix: ``m`` (float32[16], column-major), ``flags``, lazily ``type`` and ``inv``."""
    __slots__ = ("m", "flags", "_dirty_flags", "_type", "_inv")

    def __init__(self, m=None, flags=FLAG_IDENTITY):
        self.m = np.eye(4, dtype=np.float32).reshape(16).copy() if m is None else m
        self.flags = flags
        self._dirty_flags = False
        self._type = None
        self._inv = None

    def copy(self):
        """_math_matrix_push_copy: the source is made canonical first (type, flags and
        inverse up to date), so both copies share the analysis instead of redoing it."""
        self.inv
        return self.snapshot()

    def snapshot(self):
        """A copy as the matrix is now, analysed or not: a draw segment's modelview
        (Context.close_segment), whose analysis and inverse the vertex stage computes with
        all the other segments' in one call (pipeline/vertex.py segment_records); the
        results are those of analysing it here, as they depend only on m and the flags."""
        c = Matrix(self.m.copy(), self.flags)
        c._dirty_flags, c._type, c._inv = self._dirty_flags, self._type, self._inv
        return c

    def _changed(self):
        self._type = None
        self._inv = None

    # --- builders (each is the m_matrix.c routine of the same name) ---------------
    def set_identity(self):
        self.m = np.eye(4, dtype=np.float32).reshape(16).copy()
        self.flags = FLAG_IDENTITY
        self._dirty_flags = False
        self._type = TYPE_IDENTITY
        self._inv = self.m.copy()

    def load(self, m16):
        self.m = np.asarray(m16, np.float32).reshape(16).copy()
        self.flags = FLAG_GENERAL
        self._dirty_flags = True
        self._changed()

    def mul_floats(self, m16):
        """glMultMatrix: always the full product, flags become GENERAL and are re-analysed."""
        self.m = matmul4(self.m, np.asarray(m16, np.float32).reshape(16))
        self.flags |= FLAG_GENERAL
        self._dirty_flags = True
        self._changed()

    def _multf(self, m16, flags):
        self.flags |= flags
        if test_flags(self.flags, FLAGS_3D):
            self.m = matmul34(self.m, m16)
        else:
            self.m = matmul4(self.m, m16)
        self._changed()

    def rotate(self, angle, x, y, z):
        flags = self.flags | FLAG_ROTATION
        if rotate_in_place(self.m, test_flags(flags, FLAGS_3D), float(angle), float(x), float(y), float(z)):
            self.flags = flags
            self._changed()
        # (else no rotation: the matrix stays as it is)

    def translate(self, x, y, z):
        translate_in_place(self.m, float(x), float(y), float(z))
        self.flags |= FLAG_TRANSLATION
        self._changed()

    def scale(self, x, y, z):
        x, y, z = f32(x), f32(y), f32(z)
        m = self.m
        for i in range(4):
            m[i] *= x; m[4 + i] *= y; m[8 + i] *= z
        if abs(x - y) < f32(1e-8) and abs(x - z) < f32(1e-8):
            self.flags |= FLAG_UNIFORM_SCALE
        else:
            self.flags |= FLAG_GENERAL_SCALE
        self._changed()

    def frustum(self, left, right, bottom, top, nearval, farval):
        l, r, b, t, n, f = (f32(v) for v in (left, right, bottom, top, nearval, farval))
        two = f32(2.0)
        x = (two * n) / (r - l)
        y = (two * n) / (t - b)
        a = (r + l) / (r - l)
        bb = (t + b) / (t - b)
        c = -(f + n) / (f - n)
        d = -(two * f * n) / (f - n)
        m = np.zeros(16, np.float32)
        m[0] = x; m[8] = a; m[5] = y; m[9] = bb; m[10] = c; m[14] = d; m[11] = -1.0
        self._multf(m, FLAG_PERSPECTIVE)

    def ortho(self, left, right, bottom, top, nearval, farval):
        l, r, b, t, n, f = (f32(v) for v in (left, right, bottom, top, nearval, farval))
        two = f32(2.0)
        m = np.zeros(16, np.float32)
        m[0] = two / (r - l); m[12] = -(r + l) / (r - l)
        m[5] = two / (t - b); m[13] = -(t + b) / (t - b)
        m[10] = -two / (f - n); m[14] = -(f + n) / (f - n)
        m[15] = 1.0
        self._multf(m, FLAG_GENERAL_SCALE | FLAG_TRANSLATION)

    # --- analysis -----------------------------------------------------------------
    def _analyse_from_scratch(self):
        m = self.m
        zero = [v == 0.0 for v in m]
        mask_no_trx = zero[12] and zero[13] and zero[14]
        self.flags = 0
        if not mask_no_trx:
            self.flags |= FLAG_TRANSLATION
        is_identity = all(zero[i] for i in (1, 2, 3, 4, 6, 7, 8, 9, 11, 12, 13, 14)) and \
            m[0] == 1.0 and m[5] == 1.0 and m[10] == 1.0 and m[15] == 1.0
        affine = zero[3] and zero[7] and zero[11] and m[15] == 1.0
        two_d_no_rot = affine and all(zero[i] for i in (1, 2, 4, 6, 8, 9, 14)) and m[10] == 1.0
        two_d = affine and all(zero[i] for i in (2, 6, 8, 9, 14)) and m[10] == 1.0
        three_d_no_rot = affine and all(zero[i] for i in (1, 2, 4, 6, 8, 9))
        three_d = affine
        sq = lambda v: v * v
        eps2 = sq(f32(1e-6))
        if is_identity:
            self.flags = 0
            self._type = TYPE_IDENTITY
        elif two_d_no_rot:
            self._type = TYPE_2D_NO_ROT
            if not (m[0] == 1.0 and m[5] == 1.0):
                self.flags |= FLAG_GENERAL_SCALE
        elif two_d:
            mm = m[0] * m[0] + m[1] * m[1]
            m4m4 = m[4] * m[4] + m[5] * m[5]
            mm4 = m[0] * m[4] + m[1] * m[5]
            self._type = TYPE_2D
            if sq(mm - 1) > eps2 or sq(m4m4 - 1) > eps2:
                self.flags |= FLAG_GENERAL_SCALE
            if sq(mm4) > eps2:
                self.flags |= FLAG_GENERAL_3D
            else:
                self.flags |= FLAG_ROTATION
        elif three_d_no_rot:
            self._type = TYPE_3D_NO_ROT
            if sq(m[0] - m[5]) < eps2 and sq(m[0] - m[10]) < eps2:
                if sq(m[0] - 1.0) > eps2:
                    self.flags |= FLAG_UNIFORM_SCALE
            else:
                self.flags |= FLAG_GENERAL_SCALE
        elif three_d:
            c1 = m[0] * m[0] + m[1] * m[1] + m[2] * m[2]
            c2 = m[4] * m[4] + m[5] * m[5] + m[6] * m[6]
            c3 = m[8] * m[8] + m[9] * m[9] + m[10] * m[10]
            d1 = m[0] * m[4] + m[1] * m[5] + m[2] * m[6]
            d2 = m[0] * m[8] + m[1] * m[9] + m[2] * m[10]
            d3 = m[4] * m[8] + m[5] * m[9] + m[6] * m[10]
            self._type = TYPE_3D
            if sq(c1 - c2) < eps2 and sq(c1 - c3) < eps2:
                if sq(c1 - 1.0) > eps2:
                    self.flags |= FLAG_UNIFORM_SCALE
            else:
                self.flags |= FLAG_GENERAL_SCALE
            if sq(d1) < eps2 and sq(d2) < eps2 and sq(d3) < eps2:
                # CROSS3(cp, m, m+4); SUB_3V(cp, cp, m+8); LEN_SQUARED_3FV(cp) (as analyse)
                cx = m[1] * m[6] - m[2] * m[5] - m[8]
                cy = m[2] * m[4] - m[0] * m[6] - m[9]
                cz = m[0] * m[5] - m[1] * m[4] - m[10]
                if cx * cx + cy * cy + cz * cz < eps2:
                    self.flags |= FLAG_ROTATION
                else:
                    self.flags |= FLAG_GENERAL_3D
            else:
                self.flags |= FLAG_GENERAL_3D
        elif all(zero[i] for i in (1, 2, 3, 4, 6, 7, 12, 13, 15)) and m[11] == -1.0:
            self._type = TYPE_PERSPECTIVE
            self.flags |= FLAG_GENERAL
        else:
            self._type = TYPE_GENERAL
            self.flags |= FLAG_GENERAL
        self._dirty_flags = False

    def _analyse_from_flags(self):
        m, fl = self.m, self.flags
        if test_flags(fl, 0):
            self._type = TYPE_IDENTITY
        elif test_flags(fl, FLAG_TRANSLATION | FLAG_UNIFORM_SCALE | FLAG_GENERAL_SCALE):
            self._type = TYPE_2D_NO_ROT if (m[10] == 1.0 and m[14] == 0.0) else TYPE_3D_NO_ROT
        elif test_flags(fl, FLAGS_3D):
            if m[8] == 0.0 and m[9] == 0.0 and m[2] == 0.0 and m[6] == 0.0 and m[10] == 1.0 and m[14] == 0.0:
                self._type = TYPE_2D
            else:
                self._type = TYPE_3D
        elif (m[4] == 0.0 and m[12] == 0.0 and m[1] == 0.0 and m[13] == 0.0 and m[2] == 0.0
              and m[6] == 0.0 and m[3] == 0.0 and m[7] == 0.0 and m[11] == -1.0 and m[15] == 0.0):
            self._type = TYPE_PERSPECTIVE
        else:
            self._type = TYPE_GENERAL

    @property
    def type(self):
        if self._type is None:
            if self._dirty_flags:
                self._analyse_from_scratch()
            else:
                self._analyse_from_flags()
        return self._type

    def is_length_preserving(self):
        self.type  # flags are exact only after analysis
        return test_flags(self.flags, FLAGS_LENGTH_PRESERVING)

    @property
    def inv(self):
        """The inverse as Mesa's inv_mat_tab computes it for this matrix type."""
        if self._inv is None:
            t = self.type
            if t == TYPE_IDENTITY:
                ok, inv = True, np.eye(4, dtype=np.float32).reshape(16).copy()
            elif t in (TYPE_3D, TYPE_2D):
                ok, inv = self._invert_3d()
            elif t == TYPE_3D_NO_ROT:
                ok, inv = self._invert_no_rot(3)
            elif t == TYPE_2D_NO_ROT:
                ok, inv = self._invert_no_rot(2)
            else:
                ok, inv = invert_general(self.m)
            if not ok:
                self.flags |= FLAG_SINGULAR
                inv = np.eye(4, dtype=np.float32).reshape(16).copy()
            else:
                self.flags &= ~FLAG_SINGULAR
            self._inv = inv
        return self._inv

    def _invert_3d(self):
        m, fl = self.m, self.flags
        if not test_flags(fl, FLAGS_ANGLE_PRESERVING):
            return invert_3d_general(m)
        return invert_3d_angle_preserving(m, bool(fl & FLAG_UNIFORM_SCALE), bool(fl & FLAG_ROTATION),
                                          bool(fl & FLAG_TRANSLATION))

    def _invert_no_rot(self, dims):
        return invert_no_rot(self.m, dims, bool(self.flags & FLAG_TRANSLATION))


@njit(cache=True, error_model="numpy")
def _within(flags, mask):
    """test_flags in Numba."""
    return (FLAGS_GEOMETRY & ~mask & flags) == 0


@njit(cache=True, error_model="numpy")
def analyse(m, flags, dirty_flags):
    """_math_matrix_analyse in one Numba call, for the vertex stage's batch of draw
    segments (pipeline/vertex.py segment_records): Matrix.type's analysis (the Python one
    a single draw uses, which costs no compile at a program's first frame), with the same
    results (tests/test_matrix.py compares them): (type, flags).  With the flags dirty (a glLoadMatrix or
    glMultMatrix went in) analyse_from_scratch finds both from the 16 floats; else
    analyse_from_flags finds the type from the flags the builders kept.  In float32, the
    tolerances squared as m_matrix.c's SQ(1e-6)."""
    one = np.float32(1.0)
    if not dirty_flags:
        if _within(flags, 0):
            return TYPE_IDENTITY, flags
        if _within(flags, FLAG_TRANSLATION | FLAG_UNIFORM_SCALE | FLAG_GENERAL_SCALE):
            if m[10] == one and m[14] == 0.0:
                return TYPE_2D_NO_ROT, flags
            return TYPE_3D_NO_ROT, flags
        if _within(flags, FLAGS_3D):
            if m[8] == 0.0 and m[9] == 0.0 and m[2] == 0.0 and m[6] == 0.0 and m[10] == one and m[14] == 0.0:
                return TYPE_2D, flags
            return TYPE_3D, flags
        if (m[4] == 0.0 and m[12] == 0.0 and m[1] == 0.0 and m[13] == 0.0 and m[2] == 0.0
                and m[6] == 0.0 and m[3] == 0.0 and m[7] == 0.0 and m[11] == -one and m[15] == 0.0):
            return TYPE_PERSPECTIVE, flags
        return TYPE_GENERAL, flags
    e = np.float32(1e-6)
    eps2 = e * e
    fl = 0
    if not (m[12] == 0.0 and m[13] == 0.0 and m[14] == 0.0):
        fl |= FLAG_TRANSLATION
    affine = m[3] == 0.0 and m[7] == 0.0 and m[11] == 0.0 and m[15] == one
    no_rot_xy = m[1] == 0.0 and m[4] == 0.0
    no_z = m[2] == 0.0 and m[6] == 0.0 and m[8] == 0.0 and m[9] == 0.0
    if (affine and no_rot_xy and no_z and m[12] == 0.0 and m[13] == 0.0 and m[14] == 0.0
            and m[0] == one and m[5] == one and m[10] == one):
        return TYPE_IDENTITY, 0
    if affine and no_rot_xy and no_z and m[14] == 0.0 and m[10] == one:
        if not (m[0] == one and m[5] == one):
            fl |= FLAG_GENERAL_SCALE
        return TYPE_2D_NO_ROT, fl
    if affine and no_z and m[14] == 0.0 and m[10] == one:
        mm = m[0] * m[0] + m[1] * m[1]
        m4m4 = m[4] * m[4] + m[5] * m[5]
        mm4 = m[0] * m[4] + m[1] * m[5]
        if (mm - one) * (mm - one) > eps2 or (m4m4 - one) * (m4m4 - one) > eps2:
            fl |= FLAG_GENERAL_SCALE
        if mm4 * mm4 > eps2:
            fl |= FLAG_GENERAL_3D
        else:
            fl |= FLAG_ROTATION
        return TYPE_2D, fl
    if affine and no_rot_xy and no_z:
        if (m[0] - m[5]) * (m[0] - m[5]) < eps2 and (m[0] - m[10]) * (m[0] - m[10]) < eps2:
            if (m[0] - one) * (m[0] - one) > eps2:
                fl |= FLAG_UNIFORM_SCALE
        else:
            fl |= FLAG_GENERAL_SCALE
        return TYPE_3D_NO_ROT, fl
    if affine:
        c1 = m[0] * m[0] + m[1] * m[1] + m[2] * m[2]
        c2 = m[4] * m[4] + m[5] * m[5] + m[6] * m[6]
        c3 = m[8] * m[8] + m[9] * m[9] + m[10] * m[10]
        d1 = m[0] * m[4] + m[1] * m[5] + m[2] * m[6]
        d2 = m[0] * m[8] + m[1] * m[9] + m[2] * m[10]
        d3 = m[4] * m[8] + m[5] * m[9] + m[6] * m[10]
        if (c1 - c2) * (c1 - c2) < eps2 and (c1 - c3) * (c1 - c3) < eps2:
            if (c1 - one) * (c1 - one) > eps2:
                fl |= FLAG_UNIFORM_SCALE
        else:
            fl |= FLAG_GENERAL_SCALE
        if d1 * d1 < eps2 and d2 * d2 < eps2 and d3 * d3 < eps2:
            # CROSS3(cp, m, m+4); SUB_3V(cp, cp, m+8): a rotation's third column is the
            # cross product of the first two
            cx = m[1] * m[6] - m[2] * m[5] - m[8]
            cy = m[2] * m[4] - m[0] * m[6] - m[9]
            cz = m[0] * m[5] - m[1] * m[4] - m[10]
            if cx * cx + cy * cy + cz * cz < eps2:
                fl |= FLAG_ROTATION
            else:
                fl |= FLAG_GENERAL_3D
        else:
            fl |= FLAG_GENERAL_3D
        return TYPE_3D, fl
    if (m[1] == 0.0 and m[2] == 0.0 and m[3] == 0.0 and m[4] == 0.0 and m[6] == 0.0 and m[7] == 0.0
            and m[12] == 0.0 and m[13] == 0.0 and m[15] == 0.0 and m[11] == -one):
        return TYPE_PERSPECTIVE, fl | FLAG_GENERAL
    return TYPE_GENERAL, fl | FLAG_GENERAL


@njit(cache=True, error_model="numpy")
def invert(m, mtype, flags):
    """(ok, inverse) by the routine inv_mat_tab picks for the type and flags, as
    Matrix.inv picks it (for segment_records); a singular matrix gives (False,
    identity), as Mesa leaves it."""
    if mtype == TYPE_IDENTITY:
        return True, identity16()
    if mtype == TYPE_3D or mtype == TYPE_2D:
        if not _within(flags, FLAGS_ANGLE_PRESERVING):
            return invert_3d_general(m)
        return invert_3d_angle_preserving(m, (flags & FLAG_UNIFORM_SCALE) != 0, (flags & FLAG_ROTATION) != 0,
                                          (flags & FLAG_TRANSLATION) != 0)
    if mtype == TYPE_3D_NO_ROT:
        return invert_no_rot(m, 3, (flags & FLAG_TRANSLATION) != 0)
    if mtype == TYPE_2D_NO_ROT:
        return invert_no_rot(m, 2, (flags & FLAG_TRANSLATION) != 0)
    return invert_general(m)


def multiply(a, b, matrix=True):
    """``a * b`` as _math_matrix_mul_matrix: matmul34 when both are 3D, else matmul4;
    a Matrix, or (``matrix`` false) only its 16 floats."""
    a.type; b.type
    flags = a.flags | b.flags
    m = matmul34(a.m, b.m) if test_flags(flags, FLAGS_3D) else matmul4(a.m, b.m)
    return Matrix(m, flags) if matrix else m
