"""Vertex stage: transform, normal transform, lighting, clip test, viewport.

This is what Mesa's fixed-function vertex program (``src/mesa/main/ffvertex_prog.c``)
computes, run the way llvmpipe's draw module runs it (``draw_llvm.c``: the same JIT
function shades, clip-tests and applies the viewport).  Mesa reference, sections 2-4.

The kernel is specialised on a *state key* (as ffvertex_prog's ``state_key``), built by
``vertex_key()`` from the context:

======================  ===================================================================
key field               selects
======================  ===================================================================
``lighting``            lighting code at all; off: the vertex colour is passed through
``need_eye``            eye-space (transform normals, eye position) or object-space lighting
``normal_mode``         0 raw normals, 1 GL_NORMALIZE, 2 multiply by the normal scale
                        (read at run time (*))
``two_side``            back-face colours (BFC0/BFC1)
``separate_specular``   specular into COL1 instead of COL0; with lighting off (GL_COLOR_SUM):
                        the secondary colour, ``col[:, 4:7]``, passes through to COL1
``local_viewer``        per-vertex eye vector in the half vector
``light_kinds``         the kinds of the enabled lights, OR-ed together, with bit 5
                        (LIGHTS) set when any light is on (0: none).  A light's kind:
                        bit 0 positional, bit 1 spot, bit 2 distance attenuation, bit 3
                        specular not zero, bit 4 shininess not zero (LIT path instead of
                        the degenerate one)
``color_material``      attribute mask tracked from the vertex colour (0: none)
``cm_faces``            faces colour material applies to (1 front, 2 back)
``user_planes``         any user clip plane enabled (the planes' clip-space equations,
                        as many as are enabled, are read at run time)
``fog``                 fog coordinate written to out[i, 7] (ffvertex_prog.c build_fog):
                        0 none (out[i, 7] = 1), 1 |z_eye|, 2 z_eye, 3 sqrt(|eye.eye|),
                        4 |fog coordinate| (GL_FOG_COORD_SRC = GL_FOG_COORD: ``col[:, 7]``)
                        (compiled in: none, radial or another; which other: at run time (*))
``texgen``              0: no texture coordinate generation (``out_tex`` is not written);
                        else the TXG_* mode of s, t, r, q (api/texgen.py), generated into
                        ``out_tex`` (ffvertex_prog.c build_texture_transform); four more
                        per further unit that generates (a multi-unit draw), each from its
                        own columns of ``tex`` and rows of the planes (compiled in: the
                        number of units and which inputs the modes read; the modes: at run
                        time (*))
======================  ===================================================================

(*) compiled_key takes these out of the key a kernel is compiled for, runtime_fields gives
them to the kernel in an array: a branch per vertex on a loop-invariant value costs less
than the kernels they made (see compiled_key).

A directional light costs no divide or sqrt per vertex, a light without spot or
attenuation none of that math, a zero specular product no ``pow``: each light's own
kind is in its record (L_KIND, written by light_records) and picks its branches at run
time, and a branch no enabled light takes is not compiled at all (the key holds the
union of the kinds).  One kernel so serves every light count and every mix of lights
with the same union: compiling one kernel per combination of per-light kinds (as this
module first did, the lights unrolled over a compile-time tuple) made the kernel's
size, and its 5-30 s compile time, grow with the number of lights, and gave most
scenes with lights a kernel of their own.
"""
import numpy as np
from numba import njit

from .arith import F, ONE, ZERO, dp3, rsq, lp_pow, fma
from ..matrix import FLAGS_3D, FLAGS_GEOMETRY, FLAGS_LENGTH_PRESERVING, analyse, identity16, invert, matmul4, matmul34

# texgen modes per coordinate (ffvertex_prog.c TXG_*; api/texgen.py makes the key)
TXG_NONE, TXG_OBJ_LINEAR, TXG_EYE_LINEAR, TXG_SPHERE_MAP, TXG_REFLECTION_MAP, TXG_NORMAL_MAP = range(6)
HALF = F(0.5)

POSITIONAL, SPOT, ATTENUATED, SPECULAR, SHININESS = 1, 2, 4, 8, 16
LIGHTS = 32          # in a key's light_kinds: at least one light is enabled
CM_AMBIENT, CM_DIFFUSE, CM_SPECULAR, CM_EMISSION = 1, 2, 4, 8
# packed light record (float32[32]) the kernel reads, filled by light_records()
L_POS, L_HALF, L_SPOTDIR, L_COSCUT, L_SPOTEXP, L_ATTEN, L_AMB, L_DIF, L_SPEC, L_KIND = \
    0, 4, 8, 11, 12, 13, 16, 20, 24, 28
# material record (float32[5,4]) per face: ambient, diffuse, specular, emission, shininess
M_AMB, M_DIF, M_SPEC, M_EMIS, M_SHIN = 0, 1, 2, 3, 4
# a light's GL state as light_records() takes it (float32[28], context.Light.packed())
P_POS, P_SPOTDIR, P_CUTOFF, P_SPOTEXP, P_ATTEN, P_AMB, P_DIF, P_SPEC, P_COSCUT = 0, 4, 7, 8, 9, 12, 16, 20, 24
LIGHT_PARAMS = 28

KEY_TEXGEN = -2      # where the texgen field sits in a key (the arithmetic mode is last)
KEY_FOG = -3         # and the fog field
# the fog field's values (api/fog.py vertex_mode chooses one): the eye-space distance of
# GL_FOG_DISTANCE_MODE_NV's three modes, or the fog coordinate (GL_FOG_COORD_SRC)
FOG_EYE_PLANE_ABS, FOG_EYE_PLANE, FOG_EYE_RADIAL, FOG_FROM_COORD = 1, 2, 3, 4
KEY_SEPARATE_SPECULAR = 4

_kernels = {}


@njit(cache=True, error_model="numpy")
def normalize3(x, y, z):
    """NORMALIZE_3FV (macros.h): len = x*x+y*y+z*z; if len: v *= 1/sqrtf(len)."""
    ln = x * x + y * y + z * z
    if ln != ZERO:
        ln = ONE / np.sqrt(ln)
        return x * ln, y * ln, z * ln
    return x, y, z


@njit(cache=True, error_model="numpy")
def light_records(params, need_eye, mv, mv_inv, mats, two_side, per_vertex_material, cm_specular,
                  lights):
    """What Mesa derives from the light state before a draw (light.c
    _mesa_update_lighting / compute_light_positions), in float32 with its order, for the
    enabled lights ``params`` (rows of LIGHT_PARAMS): the kernel's light records
    ``lights`` (L_* fields, each light's kind bits in L_KIND).  Returns the key's
    light_kinds: the lights' kinds OR-ed, with LIGHTS (0 without lights).

    Positions and spot directions are in eye space, or (``need_eye`` false) taken to
    object space by the modelview (``mv`` and its inverse, column-major float32[16]);
    directional lights get their half vector with the eye direction (0, 0, 1) or its
    object-space image.  ``cm_specular``: colour material tracks the specular colour."""
    lights[:] = ZERO
    union = LIGHTS if params.shape[0] else 0
    nf = 2 if two_side else 1
    shin_nonzero = per_vertex_material
    spec_nonzero = False
    for mi in range(mats.shape[0]):
        for f in range(nf):
            if mats[mi, f, M_SHIN, 0] != ZERO:
                shin_nonzero = True
            for ch in range(3):
                if mats[mi, f, M_SPEC, ch] != ZERO:
                    spec_nonzero = True
    if need_eye:
        ezx, ezy, ezz = ZERO, ZERO, ONE
    else:
        ezx, ezy, ezz = mv[2], mv[6], mv[10]        # TRANSFORM_NORMAL(eye_z, MV)
    for i in range(params.shape[0]):
        P = params[i]
        kind = 0
        if need_eye:
            px, py, pz, pw = P[P_POS], P[P_POS + 1], P[P_POS + 2], P[P_POS + 3]
        else:
            q = mv_inv
            px = q[0] * P[0] + q[4] * P[1] + q[8] * P[2] + q[12] * P[3]
            py = q[1] * P[0] + q[5] * P[1] + q[9] * P[2] + q[13] * P[3]
            pz = q[2] * P[0] + q[6] * P[1] + q[10] * P[2] + q[14] * P[3]
            pw = q[3] * P[0] + q[7] * P[1] + q[11] * P[2] + q[15] * P[3]
        if pw != ZERO and P[P_POS + 3] != ZERO:
            kind |= POSITIONAL
            winv = ONE / pw
            lights[i, L_POS], lights[i, L_POS + 1], lights[i, L_POS + 2] = px * winv, py * winv, pz * winv
        else:
            vx, vy, vz = normalize3(px, py, pz)
            lights[i, L_POS], lights[i, L_POS + 1], lights[i, L_POS + 2] = vx, vy, vz
            hx, hy, hz = normalize3(vx + ezx, vy + ezy, vz + ezz)
            lights[i, L_HALF], lights[i, L_HALF + 1], lights[i, L_HALF + 2] = hx, hy, hz
        if P[P_CUTOFF] != F(180.0):
            kind |= SPOT
            dx, dy, dz = normalize3(P[P_SPOTDIR], P[P_SPOTDIR + 1], P[P_SPOTDIR + 2])
            if not need_eye:
                m = mv
                dx, dy, dz = (dx * m[0] + dy * m[1] + dz * m[2], dx * m[4] + dy * m[5] + dz * m[6],
                              dx * m[8] + dy * m[9] + dz * m[10])
            dx, dy, dz = normalize3(dx, dy, dz)
            lights[i, L_SPOTDIR], lights[i, L_SPOTDIR + 1], lights[i, L_SPOTDIR + 2] = dx, dy, dz
            lights[i, L_COSCUT] = P[P_COSCUT]
            lights[i, L_SPOTEXP] = P[P_SPOTEXP]
        if P[P_ATTEN] != ONE or P[P_ATTEN + 1] != ZERO or P[P_ATTEN + 2] != ZERO:
            kind |= ATTENUATED
        for c in range(3):
            lights[i, L_ATTEN + c] = P[P_ATTEN + c]
        for c in range(4):
            lights[i, L_AMB + c] = P[P_AMB + c]
            lights[i, L_DIF + c] = P[P_DIF + c]
            lights[i, L_SPEC + c] = P[P_SPEC + c]
        if (P[P_SPEC] != ZERO or P[P_SPEC + 1] != ZERO or P[P_SPEC + 2] != ZERO) and (
                cm_specular or spec_nonzero):
            kind |= SPECULAR
        if shin_nonzero:
            kind |= SHININESS
        lights[i, L_KIND] = kind
        union |= kind
    return union



@njit(cache=True, error_model="numpy")
def segment_records(mvs, mv_types, mv_flags, mv_dirty, proj, proj_flags, params, need_eye_rule, normals,
                    normal, mats, seg_mat, two_side, cm_specular, lights, invt, nscale, mvp, code):
    """The modelview- and material-dependent setup of every draw segment in one call
    (pipeline/draw.py: the draws of several objects buffered together), as
    Context.vertex_setup and Context.mvp compute it for one draw: segment s has the
    modelview ``mvs[s]`` (its type, or -1 when not yet analysed, its flags and whether
    they are dirty: matrix.analyse) and the material ``mats[seg_mat[s]]`` (a segment
    with several materials, seg_mat -1, is left to the caller).

    ``need_eye_rule``: 1 or 0 when the light state decides eye-space lighting, -1 when the
    modelview does (a modelview that is not length preserving needs it: _NeedEyeCoords);
    ``normals``: the normal matrix is needed (lighting, or texgen reading normals);
    ``normal``: 1 GL_NORMALIZE, 2 GL_RESCALE_NORMAL.  Out, per segment: the light
    records (light_records), the normal matrix (the modelview's inverse, whose
    rows of the transpose are its columns), the normal scale, P*MV (matmul34 when both
    are 3D, as _math_matrix_mul_matrix) and ``code``: need_eye | normal mode << 1 | the
    key's light_kinds (the lights' kinds OR-ed, with LIGHTS) << 3 (what the kernel key
    takes from the segment)."""
    n_lights = params.shape[0]
    for s in range(mvs.shape[0]):
        m = mvs[s]
        mtype, flags = mv_types[s], mv_flags[s]
        if mtype < 0:
            mtype, flags = analyse(m, flags, mv_dirty[s])
        length_preserving = (FLAGS_GEOMETRY & ~FLAGS_LENGTH_PRESERVING & flags) == 0
        need_eye = need_eye_rule == 1 or (need_eye_rule < 0 and not length_preserving)
        if normals:
            _ok, inv = invert(m, mtype, flags)
        else:
            inv = identity16()
        invt[s, :] = inv
        if (FLAGS_GEOMETRY & ~FLAGS_3D & (proj_flags | flags)) == 0:
            mvp[s, :] = matmul34(proj, m)
        else:
            mvp[s, :] = matmul4(proj, m)
        c = 0
        if n_lights > 0 and seg_mat[s] >= 0:
            c = light_records(params, need_eye, m, inv, mats[seg_mat[s]:seg_mat[s] + 1], two_side, False,
                              cm_specular, lights[s]) << 3
        normal_mode = 0
        scale = ONE
        if normal == 1:
            normal_mode = 1
        elif normal == 2 and need_eye and not length_preserving:
            # GL_RESCALE_NORMAL acts on eye-space normals only (Context.vertex_setup)
            f = inv[2] * inv[2] + inv[6] * inv[6] + inv[10] * inv[10]
            if f < F(1e-12):
                f = ONE
            scale = ONE / np.sqrt(f)
            normal_mode = 0 if scale == ONE else 2
        nscale[s] = scale
        code[s] = c | (normal_mode << 1) | (1 if need_eye else 0)


# Helpers take the key's constants as arguments (the kernel passes its closure constants,
# which LLVM folds after inlining): a kernel whose closure held other dispatchers would
# miss Numba's disk cache in every new process.
#
# The small helpers (mat_attr, clamp01, mode_fma, dp4, and arith's dp3 and rsq) are
# ordinary calls, compiled once and kept in Numba's disk cache: LLVM inlines them into
# each kernel and folds the constants all the same.  Numba's own inlining
# (inline="always") re-types and re-lowers a helper at every call site of every kernel:
# for the vertex kernel of one spot light that was 9-15 s of compilation against 5-6 s
# with ordinary calls, at the same speed per vertex (measured at 120 ns a vertex for one
# light and 440-690 ns for eight, both ways).  light_side, texgen_coord and the pow stay
# inline="always": too large for LLVM's inliner, light_side as a call made the kernel of
# one light three times slower, and the pow as a call 20 % slower.  (The per-pixel kernel keeps Numba's inlining
# throughout: with its blend helpers as calls its span loop no longer vectorised and
# ran 20 times slower.)
@njit(cache=True, error_model="numpy")
def mat_attr(color_material, cm_faces, mats, mi, face, attr, color, c):
    """Material attribute ``attr`` of ``face``: from the vertex colour when tracked."""
    cmface = 1 if face == 0 else 2
    if color_material & (1 << attr) and cm_faces & cmface:
        return color[c]
    return mats[mi, face, attr, c]

@njit(cache=True, error_model="numpy")
def clamp01(v):
    """do_clamp_vertex_color (lp_build_clamp): [0, 1]; a NaN comes out as 1, as on llvmpipe."""
    return ZERO if v < ZERO else (v if v < ONE else ONE)


# arithmetic modes (design.md section 4)
MESA, EXACT, FAST = 0, 1, 2
MODES = {"mesa": MESA, "exact": EXACT, "fast": FAST}


@njit(cache=True, error_model="numpy", inline="always")
def mode_pow(mode, x, y):
    """POW: llvmpipe's polynomial (mesa), the C library's (fast), or the GL formula's
    with 0^0 = 1 in float64 (exact)."""
    if mode == MESA:
        return lp_pow(x, y)
    if x == 0.0 and y == 0.0:
        return x * ZERO + ONE
    return x ** y


@njit(cache=True, error_model="numpy")
def mode_fma(mode, a, b, c):
    """The viewport's fused multiply-add (llvm.fmuladd on an FMA host) or a plain one."""
    if mode == MESA:
        return fma(a, b, c)
    return a * b + c


@njit(cache=True, error_model="numpy", inline="always")
def light_side(mode, color_material, cm_faces, separate_specular, sign, nx, ny, nz, vpx, vpy, vpz, hx, hy, hz, att, has_att, kind, lights, li,
               mats, mi, face, color, base, out):
    """Add one light's ambient, diffuse and specular terms into out[base:base+3] (COL0) and
    out[base+4:base+7] (COL1) for one face. ``sign`` is -1 for the back face."""
    shin_nonzero = kind & SHININESS
    ndotl = sign * dp3(nx, ny, nz, vpx, vpy, vpz)
    if shin_nonzero:
        ndoth = sign * dp3(nx, ny, nz, hx, hy, hz)
        expo = mats[mi, face, M_SHIN, 0]
    else:
        ndoth = ndotl       # dots.xyzw = N.L (ffvertex_prog: no half vector needed)
        expo = ndotl
    # LIT (prog_to_nir.c ptn_lit) or the degenerate form (emit_degenerate_lit); Mesa's
    # LIT with attenuation and shininess 0 gives (N.L)^(N.L), the GL formula 0^0 = 1
    if shin_nonzero or (has_att and mode != EXACT):
        diff = ndotl if ndotl > ZERO else ZERO
        spec = ZERO
        if ndotl > ZERO and (kind & SPECULAR):
            e = expo
            if e > F(128.0):
                e = F(128.0)
            if e < F(-128.0):
                e = F(-128.0)
            spec = mode_pow(mode, ndoth if ndoth > ZERO else ZERO, e)
        if has_att:
            diff = diff * att
            spec = spec * att
    else:
        diff = ndotl if ndotl > ZERO else ZERO
        spec = ONE if ZERO < ndotl else ZERO
        if has_att:
            diff = diff * att
            spec = spec * att
    sb = base + 4 if separate_specular else base
    for c in range(3):
        amb = lights[li, L_AMB + c] * mat_attr(color_material, cm_faces, mats, mi, face, M_AMB, color, c)
        if has_att:
            out[base + c] = att * amb + out[base + c]
        else:
            out[base + c] = amb + out[base + c]
        out[base + c] = diff * (lights[li, L_DIF + c] * mat_attr(color_material, cm_faces, mats, mi, face, M_DIF, color, c)) + out[base + c]
    if kind & SPECULAR:
        for c in range(3):
            out[sb + c] = spec * (lights[li, L_SPEC + c] * mat_attr(color_material, cm_faces, mats, mi, face, M_SPEC, color, c)) + out[sb + c]



@njit(cache=True, error_model="numpy")
def dp4(ax, ay, az, aw, bx, by, bz, bw):
    """DP4 as NIR lowers it: w, then z, y, x."""
    return ((aw * bw + az * bz) + ay * by) + ax * bx


@njit(cache=True, error_model="numpy", inline="always")
def texgen_coord(g, j, tin, x, y, z, w, vx, vy, vz, vw, planes, p0, rx, ry, rz, sphere_m, nx, ny, nz):
    """Texture coordinate ``j`` generated by mode ``g`` (ffvertex_prog.c
    build_texture_transform): object / eye linear DP4 with the plane (``planes`` rows
    p0 .. p0 + 3 object, p0 + 4 .. p0 + 7 eye: the unit's), the sphere map
    r_j * (1/m) + 1/2, the reflection vector r_j or the normal n_j; TXG_NONE copies the
    vertex's coordinate."""
    if g == TXG_OBJ_LINEAR:
        k = p0 + j
        return dp4(x, y, z, w, planes[k, 0], planes[k, 1], planes[k, 2], planes[k, 3])
    if g == TXG_EYE_LINEAR:
        k = p0 + 4 + j
        return dp4(vx, vy, vz, vw, planes[k, 0], planes[k, 1], planes[k, 2], planes[k, 3])
    if g == TXG_SPHERE_MAP or g == TXG_REFLECTION_MAP:
        r = rx if j == 0 else (ry if j == 1 else rz)
        if g == TXG_SPHERE_MAP:
            return r * sphere_m + HALF
        return r
    if g == TXG_NORMAL_MAP:
        return nx if j == 0 else (ny if j == 1 else nz)
    return tin


def transform_kernel(key):
    """The vertex kernel for ``key`` (a tuple of the fields above), compiled once and cached
    on disk.  Keys that differ only in fields the kernel reads at run time (compiled_key,
    runtime_fields) share one kernel."""
    k = _kernels.get(key)
    if k is None:
        ck = compiled_key(key)
        k = _compiled.get(ck)
        if k is None:
            k = _compiled[ck] = _make_kernel(*ck)
        _kernels[key] = k
    return k


_compiled = {}     # compiled_key -> kernel
_runtime = {}      # key -> its runtime_fields array


def compiled_key(key):
    """``key`` with the fields read at run time taken out (runtime_fields has them): the
    normal mode, which of the plane distances or the fog coordinate the fog uses, and the
    texgen modes (the key keeps what decides which code is compiled in: the eye-space
    position a radial fog distance or texgen needs, the normals, the reflection vector,
    the sphere map, the number of generating units).  Each of these costs a branch per
    vertex at run time, on a value the draw does not change.  Compiled in, they made about
    a third of the test suite's vertex kernels: a cold run compiled 112 (430 s of CPU)
    before, 76 (250 s) after (a pytest plugin logging Numba's compilations with their
    closure values); a 256x128 gluSphere shades as fast either way (vertex kernel
    time within this machine's noise, with GL_NORMALIZE and with sphere-map texgen)."""
    (lighting, need_eye, normal_mode, two_side, separate_specular, local_viewer, light_kinds, color_material,
     cm_faces, user_planes, fog, texgen, mode) = key
    fog = 0 if not fog else (FOG_EYE_RADIAL if fog == FOG_EYE_RADIAL else FOG_RUNTIME)
    if texgen:
        gen = tuple(texgen)
        texgen = (len(gen) // 4, TXG_EYE_LINEAR in gen, TXG_SPHERE_MAP in gen,
                  TXG_REFLECTION_MAP in gen, TXG_NORMAL_MAP in gen)
    return (lighting, need_eye, two_side, separate_specular, local_viewer, light_kinds, color_material,
            cm_faces, user_planes, fog, texgen, mode)


def runtime_fields(key):
    """The int64 array ``rt`` the kernel of compiled_key(key) reads: RT_NORMAL_MODE,
    RT_FOG, then the texgen mode of every generated coordinate (RT_GEN + 4 u + j) and
    after them, per unit, whether its sphere map takes the plain form of 1/m: a unit whose
    own R is its reflection map gets the plain one, the others the folded one (see the
    kernel) -- each unit's own R decides, not another unit's (measured on llvmpipe through
    feedback: unit 0's sphere-mapped s, t are the same with or without unit 1's
    GL_REFLECTION_MAP on R)."""
    rt = _runtime.get(key)
    if rt is None:
        normal_mode, fog, texgen = key[2], key[KEY_FOG], key[KEY_TEXGEN]
        gen = tuple(texgen) if texgen else ()
        nu = len(gen) // 4
        plain = [int(TXG_SPHERE_MAP in gen[4 * u:4 * u + 2] and gen[4 * u + 2] == TXG_REFLECTION_MAP)
                 for u in range(nu)]
        rt = _runtime[key] = np.array([normal_mode, fog, *gen, *plain], np.int64)
    return rt


RT_NORMAL_MODE, RT_FOG, RT_GEN = 0, 1, 2
FOG_RUNTIME = FOG_EYE_PLANE     # compiled_key's fog field for the modes chosen at run time


def _make_kernel(lighting, need_eye, two_side, separate_specular, local_viewer,
                 light_kinds, color_material, cm_faces, user_planes, fog=0, texgen=0, mode=MESA):
    """The kernel of a compiled_key (the key without the normal mode: read at run time)."""
    MODE = mode
    # the branches any enabled light takes (pruned by Numba when none does)
    HAS_LIGHTS = bool(light_kinds & LIGHTS)
    ANY_POSITIONAL = bool(light_kinds & POSITIONAL)
    ANY_SPOT = bool(light_kinds & SPOT)
    ANY_ATTENUATED = bool(light_kinds & ATTENUATED)
    ANY_SHININESS = bool(light_kinds & SHININESS)
    KIND_MASK = light_kinds & (POSITIONAL | SPOT | ATTENUATED | SPECULAR | SHININESS)
    # texture coordinate generation (build_texture_transform) on NU units: the modes of
    # s, t, r, q of unit u are read at run time (rt[RT_GEN + 4 u + j]) and generated into
    # out_tex[:, 4 u + j] from tex[:, 4 u + j] and the planes at rows 8 u ..; the key
    # says which inputs any of them reads (compiled_key)
    TEXGEN = bool(texgen)
    NU, GEN_EYE, GEN_SPHERE, GEN_REFLECTION, GEN_NORMAL = texgen if texgen else (0, False, False, False, False)
    GEN_REFLECT = GEN_SPHERE or GEN_REFLECTION
    # the transformed normal (get_transformed_normal): for lighting and the texgen modes
    # that read it
    NORMALS = lighting or GEN_REFLECT or GEN_NORMAL
    # get_eye_position (MUL/MAD chain): for lighting, the radial fog distance and texgen;
    # the plane fog distances reuse its z when lighting made it (texgen comes after fog),
    # else get_eye_position_z's DP4 (w, z, y, x order)
    LIT_V = lighting and (local_viewer or ANY_POSITIONAL)
    NEED_V = LIT_V or fog == FOG_EYE_RADIAL or GEN_EYE or GEN_REFLECT
    NFACES = 2 if two_side else 1

    # Vertices are independent: a large batch is shaded in parts on all cores, each part
    # (vertices lo .. hi - 1) by this kernel on its own thread (nogil: pipeline/threads.py),
    # with the same results.  The vertices come in *segments* (seg_start: k + 1 bounds),
    # each with its own modelview-dependent records (seg_lights, seg_mvp, seg_mv, seg_invt,
    # seg_nscale; one segment for an ordinary draw): the draws of many small objects, each
    # under its own matrix and material, are shaded in one call (pipeline/draw.py), every
    # vertex with the numbers its own draw would have used.  ``col`` is (n, 4), the primary
    # colours, or (n, 8) with the secondary rgb and the fog coordinate after them when the
    # key reads those (pipeline/draw.py vertex_colors): the same array type, so no other
    # compilation for the wider one.
    @njit(cache=True, error_model="numpy", nogil=True)
    def kernel(pos, nrm, col, tex, mat_index, mats, lm_ambient, seg_start, seg_lights, seg_mvp, seg_mv,
               seg_invt, seg_nscale, planes, gen_planes, vp_scale, vp_trans, clip, win, clipmask, out_front,
               out_back, out_tex, rt, lo, hi):
        normal_mode = rt[RT_NORMAL_MODE]
        fog_mode = rt[RT_FOG]
        for s in range(seg_start.shape[0] - 1):
            i0 = max(seg_start[s], lo)
            i1 = min(seg_start[s + 1], hi)
            lights = seg_lights[s]; mvp = seg_mvp[s]; mv = seg_mv[s]; invt = seg_invt[s]
            normal_scale = seg_nscale[s]
            for i in range(i0, i1):
                x = pos[i, 0]; y = pos[i, 1]; z = pos[i, 2]; w = pos[i, 3]
                # hpos = MAD(w,c3, MAD(z,c2, MAD(y,c1, x*c0))) with c_i the columns of P*MV
                cx = ((x * mvp[0] + y * mvp[4]) + z * mvp[8]) + w * mvp[12]
                cy = ((x * mvp[1] + y * mvp[5]) + z * mvp[9]) + w * mvp[13]
                cz = ((x * mvp[2] + y * mvp[6]) + z * mvp[10]) + w * mvp[14]
                cw = ((x * mvp[3] + y * mvp[7]) + z * mvp[11]) + w * mvp[15]
                clip[i, 0] = cx; clip[i, 1] = cy; clip[i, 2] = cz; clip[i, 3] = cw
                # clip test (draw_llvm.c generate_clipmask): inclusive -w <= x <= w
                m = 0
                if cx > cw: m |= 1
                if ZERO > cx + cw: m |= 2
                if cy > cw: m |= 4
                if ZERO > cy + cw: m |= 8
                if ZERO > cz + cw: m |= 16
                if cz > cw: m |= 32
                for p in range(planes.shape[0] if user_planes else 0):
                    d = cx * planes[p, 0] + cy * planes[p, 1] + cz * planes[p, 2] + cw * planes[p, 3]
                    if ZERO > d:
                        m |= 64 << p
                clipmask[i] = m
                # viewport (draw_llvm.c generate_viewport): fma(pos * (1/w), scale, translate)
                oow = ONE / cw
                win[i, 0] = mode_fma(MODE, cx * oow, vp_scale[0], vp_trans[0])
                win[i, 1] = mode_fma(MODE, cy * oow, vp_scale[1], vp_trans[1])
                win[i, 2] = mode_fma(MODE, cz * oow, vp_scale[2], vp_trans[2])
                win[i, 3] = oow

                # eye-space vertex position, needed for positional lights, the local viewer, radial fog
                vx = ZERO; vy = ZERO; vz = ZERO
                if NEED_V:
                    vx = ((x * mv[0] + y * mv[4]) + z * mv[8]) + w * mv[12]
                    vy = ((x * mv[1] + y * mv[5]) + z * mv[9]) + w * mv[13]
                    vz = ((x * mv[2] + y * mv[6]) + z * mv[10]) + w * mv[14]
                # fog coordinate (build_fog); out[i, 7] is not a colour, so it is not clamped
                fogc = ONE
                if fog == FOG_EYE_RADIAL:
                    fogc = np.sqrt(abs(dp3(vx, vy, vz, vx, vy, vz)))   # NIR: rcp(rsq(a)) -> sqrt(a)
                elif fog:
                    if fog_mode == FOG_FROM_COORD:
                        fogc = abs(col[i, 7])       # build_fog from the fog coordinate attribute
                    else:
                        ez = vz if LIT_V else ((w * mv[14] + z * mv[10]) + y * mv[6]) + x * mv[2]
                        fogc = abs(ez) if fog_mode == FOG_EYE_PLANE_ABS else ez

                # normal (ffvertex_prog.c get_transformed_normal)
                nx = ZERO; ny = ZERO; nz = ZERO
                if NORMALS:
                    nx = nrm[i, 0]; ny = nrm[i, 1]; nz = nrm[i, 2]
                    if need_eye:
                        tx = dp3(nx, ny, nz, invt[0], invt[1], invt[2])
                        ty = dp3(nx, ny, nz, invt[4], invt[5], invt[6])
                        tz = dp3(nx, ny, nz, invt[8], invt[9], invt[10])
                        nx = tx; ny = ty; nz = tz
                    if normal_mode == 1:
                        r = rsq(dp3(nx, ny, nz, nx, ny, nz))
                        nx = nx * r; ny = ny * r; nz = nz * r
                    elif normal_mode == 2:
                        nx = nx * normal_scale; ny = ny * normal_scale; nz = nz * normal_scale

                if TEXGEN:
                    # build_texture_transform, after lighting and fog (it reads nothing they write)
                    vw = ZERO
                    if GEN_EYE:
                        vw = ((x * mv[3] + y * mv[7]) + z * mv[11]) + w * mv[15]
                    rx = ZERO; ry = ZERO; rz = ZERO; sphere_f = ZERO; sphere_p = ZERO
                    if GEN_REFLECT:
                        # build_reflect_texgen / build_sphere_texgen: u = normalize(eye) (DP3,
                        # RSQ, MUL), t = 2 n.u as ADD(t, t), r = MAD(-t, n, u)
                        r = rsq(dp3(vx, vy, vz, vx, vy, vz))
                        ux = vx * r; uy = vy * r; uz = vz * r
                        t = dp3(nx, ny, nz, ux, uy, uz)
                        t = t + t
                        rx = -t * nx + ux; ry = -t * ny + uy; rz = -t * nz + uz
                        # 1/m = RSQ(rx^2 + ry^2 + (rz+1)^2) * 0.5 (the DP3 sums z, y, x);
                        # NIR moves the constant 1 of rz + 1 inside the MAD's add when
                        # nothing else of the unit reads rz: ((-t*nz) + 1) + uz (measured on
                        # llvmpipe: the unmoved sum is 1-6 ulp off in 1/m for 17 % of vertices)
                        # (both forms when a sphere map is generated: which one a unit
                        # takes is read at run time)
                        if GEN_SPHERE:
                            hz = rz + ONE
                            sphere_p = rsq(dp3(rx, ry, hz, rx, ry, hz)) * HALF
                            hz = (-t * nz + ONE) + uz
                            sphere_f = rsq(dp3(rx, ry, hz, rx, ry, hz)) * HALF
                    for u in range(NU):
                        sphere_m = sphere_p if rt[RT_GEN + 4 * NU + u] else sphere_f
                        for j in range(4):
                            q = 4 * u + j
                            out_tex[i, q] = texgen_coord(rt[RT_GEN + q], j, tex[i, q], x, y, z, w, vx, vy, vz, vw,
                                                         gen_planes, 8 * u, rx, ry, rz, sphere_m, nx, ny, nz)

                if not lighting:
                    for c in range(4):
                        v = col[i, c]
                        out_front[i, c] = clamp01(v)
                    if separate_specular:     # emit_passthrough of COLOR1, clamped as COL0
                        for c in range(3):
                            v = col[i, 4 + c]
                            out_front[i, 4 + c] = clamp01(v)
                    else:
                        out_front[i, 4] = ZERO; out_front[i, 5] = ZERO; out_front[i, 6] = ZERO
                    out_front[i, 7] = fogc
                else:
                    # eye vector for the local viewer: normalize(V)
                    ex = ZERO; ey = ZERO; ez = ZERO
                    if local_viewer:
                        r = rsq(dp3(vx, vy, vz, vx, vy, vz))
                        ex = vx * r; ey = vy * r; ez = vz * r

                    mi = mat_index[i]
                    colr = col[i]
                    # scene colour: lm_ambient*mat_ambient + mat_emission, alpha = diffuse alpha
                    for face in range(NFACES):
                        out = out_front if face == 0 else out_back
                        for c in range(3):
                            out[i, c] = lm_ambient[c] * mat_attr(color_material, cm_faces, mats, mi, face, M_AMB, colr, c) + \
                                mat_attr(color_material, cm_faces, mats, mi, face, M_EMIS, colr, c)
                        out[i, 3] = mat_attr(color_material, cm_faces, mats, mi, face, M_DIF, colr, 3)
                        out[i, 4] = ZERO; out[i, 5] = ZERO; out[i, 6] = ZERO; out[i, 7] = ONE

                    for li in range(lights.shape[0] if HAS_LIGHTS else 0):
                        # this light's kind; masked by the key's union, so that LLVM folds
                        # the tests of bits no enabled light has
                        kind = np.int64(lights[li, L_KIND]) & KIND_MASK
                        if ANY_POSITIONAL and kind & POSITIONAL:
                            vpx = lights[li, L_POS] - vx; vpy = lights[li, L_POS + 1] - vy; vpz = lights[li, L_POS + 2] - vz
                            d2 = dp3(vpx, vpy, vpz, vpx, vpy, vpz)
                            dist = rsq(d2)
                            vpx = vpx * dist; vpy = vpy * dist; vpz = vpz * dist
                        else:
                            vpx = lights[li, L_POS]; vpy = lights[li, L_POS + 1]; vpz = lights[li, L_POS + 2]
                            d2 = ZERO; dist = ZERO
                        # attenuation (calculate_light_attenuation)
                        att = ONE
                        has_att = False
                        if ANY_SPOT and kind & SPOT:
                            s = dp3(-vpx, -vpy, -vpz, lights[li, L_SPOTDIR], lights[li, L_SPOTDIR + 1],
                                    lights[li, L_SPOTDIR + 2])
                            slt = ONE if lights[li, L_COSCUT] < s else ZERO
                            att = slt * mode_pow(MODE, abs(s), lights[li, L_SPOTEXP])
                            has_att = True
                        if ANY_ATTENUATED and (kind & ATTENUATED) and (kind & POSITIONAL):
                            # NIR turns rcp(rsq(a)) into sqrt(a) and sqrt(a)*sqrt(a) into |a|
                            a = abs(d2)
                            d = np.sqrt(a)
                            den = (lights[li, L_ATTEN + 2] * a + lights[li, L_ATTEN + 1] * d) + \
                                lights[li, L_ATTEN] * (dist * d)
                            if has_att:
                                att = (ONE / den) * att
                            else:
                                att = ONE / den
                            has_att = True
                        # half vector
                        hx = ZERO; hy = ZERO; hz = ZERO
                        if ANY_SHININESS and kind & SHININESS:
                            if local_viewer:
                                hx = vpx - ex; hy = vpy - ey; hz = vpz - ez
                                r = rsq(dp3(hx, hy, hz, hx, hy, hz))
                                hx = hx * r; hy = hy * r; hz = hz * r
                            elif not (kind & POSITIONAL):
                                hx = lights[li, L_HALF]; hy = lights[li, L_HALF + 1]; hz = lights[li, L_HALF + 2]
                            else:
                                hx = vpx; hy = vpy; hz = vpz + ONE
                                r = rsq(dp3(hx, hy, hz, hx, hy, hz))
                                hx = hx * r; hy = hy * r; hz = hz * r
                        light_side(MODE, color_material, cm_faces, separate_specular, ONE, nx, ny, nz, vpx, vpy, vpz, hx, hy, hz, att, has_att, kind, lights, li,
                                   mats, mi, 0, colr, 0, out_front[i])
                        if two_side:
                            light_side(MODE, color_material, cm_faces, separate_specular, F(-1.0), nx, ny, nz, vpx, vpy, vpz, hx, hy, hz, att, has_att, kind, lights,
                                       li, mats, mi, 1, colr, 0, out_back[i])
                    # draw_llvm.c do_clamp_vertex_color: every colour output clamped to [0, 1]
                    for face in range(NFACES):
                        out = out_front if face == 0 else out_back
                        for c in range(7):
                            v = out[i, c]
                            out[i, c] = clamp01(v)
                        out[i, 7] = fogc
    return kernel


@njit(cache=True, error_model="numpy")
def point_sizes(pos, seg_start, seg_mv, att, out, lo, hi):
    """GL 1.4 3.3 derived point sizes, as ffvertex_prog.c build_pointsize computes them
    when the distance attenuation is not (1, 0, 0) (the only time it is in the vertex
    program): d = |z_eye| (get_eye_position's MUL/MAD chain, not the Euclidean
    distance), ``f = MAD(d, MAD(d, c, b), a)``, size * RSQ(f) (prog_to_nir: 1/sqrt(|f|)),
    then MAX with the minimum and MIN with the maximum (STATE_POINT_SIZE_CLAMPED: the
    user's limits within the implementation's [1, 255]).  ``att``: a, b, c, size, min,
    max (float32); vertices lo .. hi - 1 of the segments ``seg_start`` (modelviews
    ``seg_mv``).  The fade threshold plays no part: llvmpipe draws no fade (measured)."""
    a, b, c, size, smin, smax = att[0], att[1], att[2], att[3], att[4], att[5]
    for s in range(seg_start.shape[0] - 1):
        mv = seg_mv[s]
        for i in range(max(seg_start[s], lo), min(seg_start[s + 1], hi)):
            x = pos[i, 0]; y = pos[i, 1]; z = pos[i, 2]; w = pos[i, 3]
            d = abs(((x * mv[2] + y * mv[6]) + z * mv[10]) + w * mv[14])
            f = d * (d * c + b) + a
            out[i] = min(max(rsq(f) * size, smin), smax)
