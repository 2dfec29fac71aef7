"""The vertex stage (pipeline/vertex.py via pipeline.draw.shade) against the GL 1.5
specification: transform (section 2.11) and the lighting equation of section 2.14.1,
computed here in float64 from the state the test sets with GL calls.

Each lighting *family* fixes what decides the kernel variant (which lights are positional,
spot or attenuated, local viewer, two-sided, separate specular, colour material, normal
mode), so only a few kernels are compiled; hypothesis draws the values inside a family
(seeded: derandomized, no database).  8-bit colours must agree within 1 LSB for at least
99.9 % of vertices (Mesa reference 2.5: llvmpipe matches the float64 formula at 8 bits).

Robustness (NaN, inf, zero-length normals) is checked against Mesa (one subprocess).
"""
import math

import numpy as np
import pytest
from hypothesis import strategies as st

import pyfixedgl
from pyfixedgl import GL
from pyfixedgl.pipeline import draw

from test_gl_errors import _run_op, assert_same_drawing, run_drawings
from test_matrix import failures_of, spec_rotate, spec_scale, spec_translate

SEED_BASE = 20240611


# =======================================================================================
# The GL 1.5 lighting equation in float64 (spec 2.14.1)
# =======================================================================================
def _unit(v):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(n > 0, v / n, 0.0)


def spec_lighting(cfg, V, N, color):
    """Colours (front (n,4), front secondary (n,3), back (n,4), back secondary (n,3)), clamped.

    V: eye-space vertex positions (n,3); N: eye-space normals (n,3), as the spec uses them
    (normalized by the caller when GL_NORMALIZE); color: the current colour per vertex.
    """
    n = len(V)
    out = []
    for face, sign in ((0, 1.0), (1, -1.0)):
        mat = {k: np.broadcast_to(np.asarray(v, np.float64), (n, 4)).copy() if k != "shin" else v
               for k, v in cfg["mat"][face].items()}
        cm = cfg.get("cm")
        if cm and face in cm[0]:
            for attr in cm[1]:
                mat[attr] = color.astype(np.float64)
        nrm = sign * N
        prim = mat["emis"][:, :3] + mat["amb"][:, :3] * np.asarray(cfg["lm_ambient"][:3])
        sec = np.zeros((n, 3))
        for L in cfg["lights"]:
            P = np.asarray(L["pos"], np.float64)
            if P[3] != 0:
                d = P[:3] / P[3] - V
                dist = np.linalg.norm(d, axis=1)
                VP = _unit(d)
                kc, kl, kq = L["atten"]
                att = 1.0 / (kc + kl * dist + kq * dist * dist)
            else:
                VP = np.broadcast_to(_unit(P[:3]), (n, 3))
                att = np.ones(n)
            if L["cutoff"] != 180.0:
                s = np.sum(-VP * _unit(np.asarray(L["spot_dir"], np.float64)), axis=1)
                inside = s >= math.cos(math.radians(L["cutoff"]))
                spot = np.where(inside, np.abs(s) ** L["exponent"], 0.0)
            else:
                spot = np.ones(n)
            ndotl = np.sum(nrm * VP, axis=1)
            VPe = _unit(-V) if cfg["local_viewer"] else np.broadcast_to([0.0, 0.0, 1.0], (n, 3))
            h = _unit(VP + VPe)
            ndoth = np.maximum(np.sum(nrm * h, axis=1), 0.0)
            f = (ndotl > 0).astype(np.float64)
            with np.errstate(divide="ignore", invalid="ignore"):
                specf = f * np.where(mat["shin"] == 0, 1.0, ndoth ** mat["shin"])
                if mat["shin"] == 0 and (P[3] != 0 and tuple(L["atten"]) != (1, 0, 0) or L["cutoff"] != 180):
                    # Mesa, not the spec: with shininess 0 ffvertex_prog.c puts N.L in every
                    # component of LIT's operand, so an attenuated (or spot) light gets a
                    # specular factor (N.L)^(N.L) instead of 1 (checked against Mesa in
                    # test_robust_inputs_against_mesa[shininess0_attenuated_separate])
                    specf = f * np.maximum(ndotl, 0.0) ** np.maximum(ndotl, 0.0)
            k = (att * spot)[:, None]
            a = mat["amb"][:, :3] * L["amb"][:3]
            dterm = np.maximum(ndotl, 0.0)[:, None] * mat["dif"][:, :3] * L["dif"][:3]
            sterm = specf[:, None] * mat["spec"][:, :3] * L["spec"][:3]
            prim += k * (a + dterm)
            if cfg["separate"]:
                sec += k * sterm
            else:
                prim += k * sterm
        rgba = np.concatenate([prim, mat["dif"][:, 3:4]], axis=1)
        out += [np.clip(rgba, 0, 1), np.clip(sec, 0, 1)]
    return out


def to_u8(c):
    """Mesa reference 7.4: u8 = round_half_even(fl32(c) * 255)."""
    return np.rint(np.clip(np.asarray(c, np.float32), 0, 1) * np.float32(255)).astype(np.int32)


# =======================================================================================
# Families: GL state as data (the interpreter ops of test_gl_errors) + the cfg of the spec
# =======================================================================================
def _rand_color(rng, lo=0.0, hi=1.0, alpha=None):
    c = rng.uniform(lo, hi, 4)
    c[3] = rng.uniform(0.2, 1.0) if alpha is None else alpha
    return [float(np.float32(x)) for x in c]


def _f32(v):
    return [float(np.float32(x)) for x in v]


def make_cfg(family, rng, shin, exponent, cutoff, atten):
    """A random state of ``family``, everything rounded to float32 as GL stores it."""
    lights = []
    for kind in family["lights"]:
        positional, spot, attenuated = kind
        if positional:
            pos = list(rng.uniform(-6, 6, 3)) + [1.0]
        else:
            pos = list(_unit(rng.normal(size=3))) + [0.0]
        lights.append({
            "amb": np.array(_rand_color(rng, 0, 0.3)), "dif": np.array(_rand_color(rng, 0.2, 1)),
            "spec": np.array(_rand_color(rng, 0.2, 1)), "pos": _f32(pos),
            "spot_dir": _f32(_unit(rng.normal(size=3))) if spot else [0.0, 0.0, -1.0],
            "cutoff": float(np.float32(cutoff)) if spot else 180.0,
            "exponent": float(np.float32(exponent)) if spot else 0.0,
            "atten": _f32(atten) if attenuated else [1.0, 0.0, 0.0]})
    shin_v = 0.0 if family.get("shininess_zero") else float(np.float32(shin))
    mat = [{"amb": np.array(_rand_color(rng, 0, 0.5)), "dif": np.array(_rand_color(rng)),
            "spec": np.array(_rand_color(rng, 0.1, 1)), "emis": np.array(_rand_color(rng, 0, 0.2)),
            "shin": shin_v} for _ in range(2)]
    return {"lights": lights, "mat": mat, "lm_ambient": _rand_color(rng, 0, 0.3),
            "local_viewer": family["local_viewer"], "two_side": family["two_side"],
            "separate": family["separate"], "cm": family.get("cm"),
            "normalize": family["normalize"]}


_ATTR_PNAME = {"amb": "GL_AMBIENT", "dif": "GL_DIFFUSE", "spec": "GL_SPECULAR", "emis": "GL_EMISSION"}


def state_ops(cfg, modelview):
    """GL calls that set ``cfg`` (lights given in eye space: modelview identity while set)."""
    ops = [["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"], ["glEnable", "GL_LIGHTING"]]
    for i, L in enumerate(cfg["lights"]):
        li = f"GL_LIGHT0+{i}"
        ops += [["glEnable", li], ["glLightfv", li, "GL_AMBIENT", list(L["amb"])],
                ["glLightfv", li, "GL_DIFFUSE", list(L["dif"])], ["glLightfv", li, "GL_SPECULAR", list(L["spec"])],
                ["glLightfv", li, "GL_POSITION", L["pos"]], ["glLightfv", li, "GL_SPOT_DIRECTION", L["spot_dir"]],
                ["glLightf", li, "GL_SPOT_CUTOFF", L["cutoff"]], ["glLightf", li, "GL_SPOT_EXPONENT", L["exponent"]],
                ["glLightf", li, "GL_CONSTANT_ATTENUATION", L["atten"][0]],
                ["glLightf", li, "GL_LINEAR_ATTENUATION", L["atten"][1]],
                ["glLightf", li, "GL_QUADRATIC_ATTENUATION", L["atten"][2]]]
    for face, fname in ((0, "GL_FRONT"), (1, "GL_BACK")):
        for attr, pname in _ATTR_PNAME.items():
            ops.append(["glMaterialfv", fname, pname, list(cfg["mat"][face][attr])])
        ops.append(["glMaterialf", fname, "GL_SHININESS", cfg["mat"][face]["shin"]])
    ops += [["glLightModelfv", "GL_LIGHT_MODEL_AMBIENT", cfg["lm_ambient"]],
            ["glLightModeli", "GL_LIGHT_MODEL_LOCAL_VIEWER", int(cfg["local_viewer"])],
            ["glLightModeli", "GL_LIGHT_MODEL_TWO_SIDE", int(cfg["two_side"])],
            ["glLightModeli", "GL_LIGHT_MODEL_COLOR_CONTROL",
             "GL_SEPARATE_SPECULAR_COLOR" if cfg["separate"] else "GL_SINGLE_COLOR"]]
    if cfg["cm"]:
        faces, attrs = cfg["cm"]
        face = {(0,): "GL_FRONT", (1,): "GL_BACK", (0, 1): "GL_FRONT_AND_BACK"}[tuple(faces)]
        mode = {("amb", "dif"): "GL_AMBIENT_AND_DIFFUSE", ("dif",): "GL_DIFFUSE", ("amb",): "GL_AMBIENT",
                ("spec",): "GL_SPECULAR", ("emis",): "GL_EMISSION"}[tuple(attrs)]
        ops += [["glColorMaterial", face, mode], ["glEnable", "GL_COLOR_MATERIAL"]]
    if cfg["normalize"]:
        ops.append(["glEnable", "GL_NORMALIZE"])
    ops.append(["glLoadMatrixf", [float(x) for x in np.asarray(modelview, np.float32).T.reshape(16)]])
    return ops


def apply_ops(ops):
    for op in ops:
        r = _run_op(GL, op, (0, 0))
        assert "exc" not in r, (op, r)
    assert GL.glGetError() == GL.GL_NO_ERROR


FAMILIES = {
    # local viewer, two-sided; positional attenuated spot + directional spot + directional
    "local_twoside_spots": dict(lights=[(True, True, True), (False, True, False), (False, False, False)],
                                local_viewer=True, two_side=True, separate=False, normalize=False,
                                modelview="rigid"),
    # infinite viewer, separate specular, shininess 0 (specular factor 1 where N.L > 0)
    "separate_shininess0": dict(lights=[(True, False, True), (False, False, False)], local_viewer=False,
                                two_side=False, separate=True, normalize=True, shininess_zero=True,
                                modelview="scaled"),
    # colour material (front and back ambient+diffuse from the vertex colour), GL_NORMALIZE
    "color_material": dict(lights=[(False, False, False), (True, True, False)], local_viewer=False,
                           two_side=False, separate=False, normalize=True, cm=((0, 1), ("amb", "dif")),
                           modelview="scaled"),
}


def random_modelview(rng, kind):
    R = spec_rotate(float(rng.uniform(-180, 180)), *rng.normal(size=3))
    T = spec_translate(*rng.uniform(-2, 2, 3))
    if kind == "rigid":
        return T @ R
    return T @ R @ spec_scale(*rng.uniform(0.3, 3, 3))


def shade_family(family, cfg, MV, pos, nrm, col):
    """Our vertex kernel on the state ``cfg``; returns (front, front2, back, back2) float32."""
    pyfixedgl.Context(8, 8)
    apply_ops(state_ops(cfg, MV))
    ctx = pyfixedgl.current()
    n = len(pos)
    res = draw.shade(ctx, np.ascontiguousarray(pos, np.float32), np.ascontiguousarray(nrm, np.float32),
                     np.ascontiguousarray(col, np.float32), np.zeros(n, np.int32), ctx.material[None].copy(),
                     color_varies=bool(cfg["cm"]))
    attr = res[3]
    front, front2 = attr[:, :4], attr[:, 4:7]
    back, back2 = (attr[:, 8:12], attr[:, 12:15]) if attr.shape[1] == 16 else (None, None)
    return front, front2, back, back2, res


def spec_family(cfg, MV, pos, nrm, col):
    MVf = np.asarray(np.asarray(MV, np.float32), np.float64)
    V = (pos @ MVf.T)[:, :3]
    N = nrm @ np.linalg.inv(MVf[:3, :3])          # n' = n M^-1 (row vector), spec 2.11.3
    if cfg["normalize"]:
        N = _unit(N)
    return spec_lighting(cfg, V, N, col)


def random_vertices(rng, n):
    pos = np.concatenate([rng.uniform(-3, 3, (n, 3)), np.ones((n, 1))], axis=1)
    nrm = _unit(rng.normal(size=(n, 3)))
    col = rng.uniform(0, 1, (n, 4))
    return (np.asarray(pos, np.float32).astype(np.float64), np.asarray(nrm, np.float32).astype(np.float64),
            np.asarray(col, np.float32).astype(np.float64))


params = st.tuples(st.integers(0, 2 ** 31), st.floats(0.5, 128), st.floats(0, 128), st.floats(5, 90),
                   st.tuples(st.floats(0.2, 2), st.floats(0, 1), st.floats(0, 0.3)))


@pytest.mark.parametrize("name", list(FAMILIES))
def test_lighting_matches_the_spec_formula(name):
    family = FAMILIES[name]
    stats = {"n": 0, "bad": 0, "worst": []}

    def check(p):
        seed, shin, exponent, cutoff, atten = p
        rng = np.random.default_rng(SEED_BASE + seed)
        cfg = make_cfg(family, rng, shin, exponent, cutoff, atten)
        MV = random_modelview(rng, family["modelview"])
        pos, nrm, col = random_vertices(rng, 128)
        if cfg["cm"]:
            col[:, 3] = rng.uniform(0.2, 1, len(col))
        ours = shade_family(family, cfg, MV, pos, nrm, col)[:4]
        spec = spec_family(cfg, MV, pos, nrm, col)
        pairs = [(ours[0], spec[0]), (ours[1], spec[1])] if cfg["separate"] else [(ours[0], spec[0])]
        if cfg["two_side"]:
            pairs.append((ours[2], spec[2]))
        d = np.max([np.abs(to_u8(o) - to_u8(s)).max(axis=1) for o, s in pairs], axis=0)
        stats["n"] += len(d)
        stats["bad"] += int(np.sum(d > 1))
        if d.max() > 1:
            i = int(np.argmax(d))
            stats["worst"].append((int(d[i]), p, [to_u8(o[i]).tolist() for o, _ in pairs],
                                   [to_u8(s[i]).tolist() for _, s in pairs]))
    crashed = failures_of(check, params, max_examples=25)
    assert not crashed, crashed[:2]
    frac = 1 - stats["bad"] / stats["n"]
    print(f"{name}: {stats['n']} vertices, {stats['bad']} off by more than 1 LSB")
    assert frac >= 0.999, (f"{name}: only {frac:.5f} of {stats['n']} vertices within 1 LSB of the spec; "
                           f"worst (LSB, params, ours, spec): {sorted(stats['worst'], key=lambda w: -w[0])[:3]}")


# --------------------------------------------------------------------------- transform
def test_clip_and_window_coordinates_are_the_spec_transform():
    rng = np.random.default_rng(SEED_BASE)
    W, H = 40, 30
    ctx = pyfixedgl.Context(W, H)
    GL.glViewport(3, 2, 30, 20)
    GL.glDepthRange(0.25, 0.75)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glFrustum(-1.0, 1.5, -0.8, 0.6, 1.0, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glTranslatef(0.2, -0.1, -6.0)
    GL.glRotatef(33, 1, 2, 0.5)
    n = 500
    pos = np.concatenate([rng.uniform(-2, 2, (n, 3)), rng.uniform(0.5, 2, (n, 1))], axis=1).astype(np.float32)
    clip, win, mask, *_ = draw.shade(ctx, pos, np.tile(np.float32([0, 0, 1]), (n, 1)),
                                     np.ones((n, 4), np.float32), np.zeros(n, np.int32), ctx.material[None])
    P = np.asarray(GL.glGetDoublev(GL.GL_PROJECTION_MATRIX), np.float64).reshape(4, 4).T
    MV = np.asarray(GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX), np.float64).reshape(4, 4).T
    c = pos.astype(np.float64) @ (P @ MV).T
    np.testing.assert_allclose(clip, c, rtol=1e-5, atol=1e-5 * np.abs(c).max())
    # clip test: outside iff any of |x|,|y|,|z| > w (spec 2.12)
    outside = np.any(np.abs(c[:, :3]) > c[:, 3:4] * (1 + 1e-6), axis=1)
    inside = np.all(np.abs(c[:, :3]) < c[:, 3:4] * (1 - 1e-6), axis=1)
    assert np.all(mask[outside] != 0) and np.all(mask[inside] == 0)
    ndc = c[:, :3] / c[:, 3:4]
    xw = 3 + (ndc[:, 0] + 1) * 30 / 2
    yw = 2 + (ndc[:, 1] + 1) * 20 / 2
    zw = 0.25 + (ndc[:, 2] + 1) * 0.5 / 2
    # window coordinates are stored y-down (gallium): y_gl = H - y
    np.testing.assert_allclose(win[inside, 0], xw[inside], atol=2e-4)
    np.testing.assert_allclose(H - win[inside, 1], yw[inside], atol=2e-4)
    np.testing.assert_allclose(win[inside, 2], zw[inside], atol=1e-6)
    np.testing.assert_allclose(win[:, 3], 1 / c[:, 3], rtol=1e-5)


# --------------------------------------------------------------------------- through the API
def test_lit_points_through_glBegin_match_the_spec():
    """Points at pixel centres (modelview identity, ortho projection): the framebuffer holds
    the lit colour of each vertex; the family's kernel is reused."""
    family = FAMILIES["local_twoside_spots"]
    rng = np.random.default_rng(SEED_BASE + 7)
    W = H = 16
    cfg = make_cfg(family, rng, 23.0, 7.0, 60.0, (1.0, 0.05, 0.01))
    for L in cfg["lights"]:         # keep the lights around the points
        if L["pos"][3]:
            L["pos"] = _f32([8.0, 8.0, 6.0, 1.0])
            L["spot_dir"] = [0.0, 0.0, -1.0]
    pyfixedgl.Context(W, H)
    apply_ops(state_ops(cfg, np.eye(4)))
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glOrtho(0, W, 0, H, -50, 50)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    xy = np.array([(x + 0.5, y + 0.5) for y in range(H) for x in range(W)], np.float64)
    z = np.float32(rng.uniform(-5, 5, len(xy))).astype(np.float64)
    nrm = np.asarray(_unit(rng.normal(size=(len(xy), 3))), np.float32).astype(np.float64)
    GL.glBegin(GL.GL_POINTS)
    for (x, y), zz, nn in zip(xy, z, nrm):
        GL.glNormal3f(*nn)
        GL.glVertex3f(x, y, zz)
    GL.glEnd()
    img = np.frombuffer(GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE), np.uint8)
    img = img.reshape(H, W, 4).reshape(-1, 4).astype(np.int32)
    V = np.concatenate([xy, z[:, None]], axis=1)
    front = spec_lighting(cfg, V, nrm, np.ones((len(V), 4)))[0]
    d = np.abs(img - to_u8(front)).max(axis=1)
    assert np.sum(d > 1) <= 1, (np.sum(d > 1), np.argwhere(d > 1)[:5].ravel(), d.max())


# =======================================================================================
# Robustness against Mesa: nothing crashes; pyfixedgl writes no pixel Mesa leaves alone
# =======================================================================================
W_R = H_R = 16
_ORTHO = [["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glOrtho", 0, W_R, 0, H_R, -10, 10],
          ["glMatrixMode", "GL_MODELVIEW"], ["glLoadIdentity"], ["glClearColor", 0, 0, 0, 0],
          ["glClear", "GL_COLOR_BUFFER_BIT"]]


def _points(normals, z=0.0):
    ops = [["glBegin", "GL_POINTS"]]
    for i, nn in enumerate(normals):
        ops += [["glNormal3f", *nn], ["glVertex3f", i % W_R + 0.5, i // W_R + 0.5, z]]
    return ops + [["glEnd"]]


def _lit_state(normalize):
    ops = [["glEnable", "GL_LIGHTING"], ["glEnable", "GL_LIGHT0"],
           ["glLightfv", "GL_LIGHT0", "GL_POSITION", [0.3, 0.5, 1.0, 0.0]],
           ["glMaterialfv", "GL_FRONT_AND_BACK", "GL_SPECULAR", [0.5, 0.5, 0.5, 1.0]],
           ["glMaterialf", "GL_FRONT_AND_BACK", "GL_SHININESS", 10.0]]
    return ops + ([["glEnable", "GL_NORMALIZE"]] if normalize else [])


_ODD_NORMALS = [[0.0, 0.0, 0.0], ["nan", 0.0, 1.0], ["inf", 0.0, 0.0], [1e30, 1e30, 1e30], [1e-30, 0.0, 1e-30],
                [0.0, 0.0, -1.0], [0.0, 0.0, 1.0], ["-inf", "inf", 0.0]]
_S0_STATE = [["glEnable", "GL_LIGHTING"], ["glEnable", "GL_LIGHT0"],
             ["glLightfv", "GL_LIGHT0", "GL_POSITION", [8.0, 8.0, 4.0, 1.0]],
             ["glLightf", "GL_LIGHT0", "GL_CONSTANT_ATTENUATION", 0.5],
             ["glLightModeli", "GL_LIGHT_MODEL_COLOR_CONTROL", "GL_SEPARATE_SPECULAR_COLOR"],
             ["glMaterialfv", "GL_FRONT", "GL_SPECULAR", [0.4, 0.3, 0.2, 1.0]],
             ["glMaterialf", "GL_FRONT", "GL_SHININESS", 0.0]]
_S0_NORMALS = _unit(np.random.default_rng(5).normal(size=(64, 3)) + [0, 0, 1.5]).tolist()
ROBUST_CASES = {
    "shininess0_attenuated_separate": _S0_STATE + _points(_S0_NORMALS),
    "zero_and_odd_normals": _lit_state(False) + _points(_ODD_NORMALS),
    "zero_and_odd_normals_normalize": _lit_state(True) + _points(_ODD_NORMALS),
    "nan_inf_vertices_points": [["glBegin", "GL_POINTS"], ["glVertex3f", "nan", 3.5, 0.0],
                                ["glVertex3f", 4.5, "inf", 0.0], ["glVertex4f", 5.5, 5.5, 0.0, 0.0],
                                ["glVertex3f", 1e38, 1e38, 0.0], ["glVertex3f", 2.5, 2.5, "-inf"],
                                ["glVertex3f", 7.5, 7.5, 0.0], ["glEnd"]],
    "nan_inf_colours_unlit": [["glBegin", "GL_POINTS"], ["glColor4f", "nan", 0.5, 2.0, 1.0],
                              ["glVertex2f", 1.5, 1.5], ["glColor4f", "inf", "-inf", -1.0, 1.0],
                              ["glVertex2f", 2.5, 1.5], ["glEnd"]],
}


@pytest.fixture(scope="module")
def robust():
    return run_drawings((W_R, H_R), _ORTHO, ROBUST_CASES)


@pytest.mark.parametrize("name", list(ROBUST_CASES))
def test_robust_inputs_against_mesa(robust, name):
    assert_same_drawing(*robust[name], (W_R, H_R), name)


# =======================================================================================
# Buffered draws of many objects (Context.close_segment): one vertex-stage run, same pixels
# =======================================================================================
@pytest.mark.parametrize("batch_min", [1, draw.SEGMENT_BATCH_MIN])
@pytest.mark.parametrize("name, runs", [("objects_own_matrix_and_material", 18),
                                        ("objects_own_matrix_unlit_colors", 3)])
def test_objects_under_their_own_matrices_shade_in_one_run(name, runs, batch_min, monkeypatch):
    """Objects drawn each after a glMaterial / inside glPushMatrix..glPopMatrix stay
    buffered as segments and are shaded in few kernel calls (one per run of segments
    with the same kernel: ``runs``, where the first scene's objects change the light
    kinds or eye-space lighting, and the second's the vertex format or the shade model);
    the pixels are those of drawing each object at once (Mesa
    flushes there, as MAX_SEGMENTS = 0 makes pyfixedgl do).  The scenes are checked
    against Mesa in the conformance suite.  ``batch_min`` 1: the segments' records come
    from the one Numba call (vertex.segment_records) that batches of SEGMENT_BATCH_MIN
    segments take, else from Context.vertex_setup per segment."""
    from conformance import ours
    from conformance.scenes import all_scenes
    import pyfixedgl.context as context
    scene = all_scenes()[name]
    monkeypatch.setattr(draw, "SEGMENT_BATCH_MIN", batch_min)
    calls = []
    real = draw._run_kernel
    monkeypatch.setattr(draw, "_run_kernel", lambda *a: calls.append(a[3] - a[2]) or real(*a))
    segmented, _ = ours.render(scene)
    segmented_calls = len(calls)
    calls.clear()
    monkeypatch.setattr(context, "MAX_SEGMENTS", 0)
    one_by_one, _ = ours.render(scene)
    assert len(calls) >= 20 and segmented_calls == runs
    assert np.array_equal(segmented, one_by_one)


# =======================================================================================
# Kernel variants: the key holds the union of the lights' kinds, not one kind per light
# =======================================================================================
def _vertex_key_of(setup):
    ctx = pyfixedgl.Context(8, 8)
    GL.glEnable(GL.GL_LIGHTING)
    setup()
    return ctx.vertex_setup(np.zeros((1, 2, 5, 4), np.float32) + 0.5, False, ctx.vertex_setup_base(False))[0]


def _light(i, w, spot=False):
    L = GL.GL_LIGHT0 + i
    GL.glEnable(L)
    GL.glLightfv(L, GL.GL_POSITION, [0.2 * i, 1.0, 1.0, w])
    if spot:
        GL.glLightf(L, GL.GL_SPOT_CUTOFF, 30.0)


def test_light_counts_and_orders_with_the_same_kinds_share_one_kernel():
    """A positional light and a directional one, in either order, and three lights of
    those two kinds, are one kernel variant (each light's kind is read at run time from
    its record); a spot light adds its branch to the key; lighting with no light enabled
    compiles no light loop at all."""
    from pyfixedgl.pipeline import vertex as V
    a = _vertex_key_of(lambda: (_light(0, 1.0), _light(1, 0.0)))
    b = _vertex_key_of(lambda: (_light(0, 0.0), _light(1, 1.0)))
    c = _vertex_key_of(lambda: (_light(0, 0.0), _light(3, 1.0), _light(5, 0.0)))
    d = _vertex_key_of(lambda: (_light(0, 0.0), _light(1, 1.0, spot=True)))
    none = _vertex_key_of(lambda: None)
    assert a == b == c
    assert a[6] & V.LIGHTS and a[6] & V.POSITIONAL and not a[6] & V.SPOT
    assert d != a and d[6] & V.SPOT
    assert none[6] == 0


def test_modes_read_at_run_time_share_one_kernel():
    """The normal mode, the fog distance other than the radial one and the texgen modes
    are read at run time (vertex.compiled_key / runtime_fields): keys that differ only in
    them give one kernel, with the values in its ``rt`` array; what changes the code
    compiled in (a radial fog distance, eye-linear or sphere-map generation, another
    unit) gives another.  (Their pixels: the fog, normals and texgen scenes against Mesa.)"""
    from pyfixedgl.pipeline import vertex as V
    base = list(_vertex_key_of(lambda: _light(0, 1.0)) + (V.MESA,))

    def key(normal_mode=0, fog=0, texgen=0):
        k = list(base)
        k[2], k[V.KEY_FOG], k[V.KEY_TEXGEN] = normal_mode, fog, texgen
        return tuple(k)

    same = [key(), key(normal_mode=1), key(normal_mode=2)]
    assert len({V.transform_kernel(k) for k in same}) == 1
    assert [int(V.runtime_fields(k)[V.RT_NORMAL_MODE]) for k in same] == [0, 1, 2]
    fogs = [key(fog=m) for m in (V.FOG_EYE_PLANE_ABS, V.FOG_EYE_PLANE, V.FOG_FROM_COORD)]
    assert len({V.transform_kernel(k) for k in fogs}) == 1
    assert [int(V.runtime_fields(k)[V.RT_FOG]) for k in fogs] == [1, 2, 4]
    assert V.transform_kernel(key(fog=V.FOG_EYE_RADIAL)) is not V.transform_kernel(fogs[0])
    assert V.transform_kernel(key()) is not V.transform_kernel(fogs[0])
    obj = V.TXG_OBJ_LINEAR
    gens = [key(texgen=(obj, 0, 0, 0)), key(texgen=(obj, obj, 0, 0)), key(texgen=(0, 0, 0, obj))]
    assert len({V.transform_kernel(k) for k in gens}) == 1
    assert V.runtime_fields(gens[1])[V.RT_GEN:V.RT_GEN + 4].tolist() == [obj, obj, 0, 0]
    others = [key(texgen=(V.TXG_EYE_LINEAR, 0, 0, 0)), key(texgen=(V.TXG_SPHERE_MAP, V.TXG_SPHERE_MAP, 0, 0)),
              key(texgen=(obj, 0, 0, 0, obj, 0, 0, 0))]
    assert len({V.transform_kernel(k) for k in others + gens[:1]}) == 4
    # the sphere map's form per unit: plain where the unit's own R is its reflection map
    sphere = V.TXG_SPHERE_MAP, V.TXG_SPHERE_MAP
    rt = V.runtime_fields(key(texgen=sphere + (V.TXG_REFLECTION_MAP, 0) + sphere + (0, 0)))
    assert rt[V.RT_GEN + 8:].tolist() == [1, 0]
