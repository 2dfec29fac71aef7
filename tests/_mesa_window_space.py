"""Render small scenes with real Mesa (OSMesa) in a subprocess, and the same scenes in
pyfixedgl's rasteriser, for pixel-exact comparison of the window-space stages.

A *case* is plain data (JSON-able)::

    {"W": 32, "H": 24, "ops": [op, ...]}

with ops

    {"op": "clear", "color": [r,g,b,a] | None, "depth": d | None,
     "scissor": [x,y,w,h] | None, "mask": [r,g,b,a bools]}
    {"op": "draw", "prim": "triangles" | "lines" | "points", "state": {...},
     "verts": [[x,y,z,w], ...],            # clip coordinates, inside the view volume
     "col":  [[r,g,b,a], ...],             # primary (front) colour per vertex
     "scol": [[r,g,b], ...] (optional),    # secondary colour (separate specular)
     "bcol": [[r,g,b,a], ...] (optional)}  # back colour (two-sided)

Modelview and projection stay identity, so the clip coordinates are what the draw module
sees; ``window_coords`` reproduces llvmpipe's viewport transform (Mesa reference 4.2).
Two-sided colours and the secondary colour need lighting in GL: they are produced with
per-vertex materials whose emission (front/back) is the colour, diffuse alpha the alpha and
specular the secondary colour, lit by one directional light with only a specular part
(shininess 0: specular factor exactly 1).  Every such product is exact in float32.

Mesa must be present: ``mesa_render`` raises when it cannot render (tests then fail).
"""
import json
import os
import subprocess
import sys
import tempfile
from fractions import Fraction

import numpy as np

GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL = 0x0200, 0x0201, 0x0202, 0x0203
GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS = 0x0204, 0x0205, 0x0206, 0x0207
DEPTH_FUNCS = [GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL,
               GL_ALWAYS]
# GL 1.1 blend factors: ZERO, ONE, then SRC_COLOR (0x300) .. SRC_ALPHA_SATURATE (0x308)
BLEND_FACTORS = [0, 1] + list(range(0x0300, 0x0309))

# ---------------------------------------------------------------------------------------
# The Mesa side (runs in the subprocess: only this file, PyOpenGL and OSMesa)
# ---------------------------------------------------------------------------------------


def _apply_state(GL, st):
    """Set every piece of GL state a draw op depends on (nothing carries over)."""
    GL.glShadeModel(GL.GL_FLAT if st.get("flat") else GL.GL_SMOOTH)
    GL.glFrontFace(GL.GL_CCW if st.get("front_ccw", True) else GL.GL_CW)
    cull = st.get("cull")
    if cull:
        GL.glEnable(GL.GL_CULL_FACE)
        GL.glCullFace({"front": GL.GL_FRONT, "back": GL.GL_BACK,
                       "both": GL.GL_FRONT_AND_BACK}[cull])
    else:
        GL.glDisable(GL.GL_CULL_FACE)
    GL.glPointSize(st.get("point_size", 1.0))
    GL.glLineWidth(st.get("line_width", 1.0))
    _enable(GL, GL.GL_SCISSOR_TEST, st.get("scissor") is not None)
    if st.get("scissor") is not None:
        GL.glScissor(*st["scissor"])
    alpha = st.get("alpha")
    _enable(GL, GL.GL_ALPHA_TEST, alpha is not None)
    if alpha is not None:
        GL.glAlphaFunc(alpha[0], alpha[1])
    depth = st.get("depth")
    _enable(GL, GL.GL_DEPTH_TEST, depth is not None)
    if depth is not None:
        GL.glDepthFunc(depth[0])
    GL.glDepthMask(bool(st.get("depth_mask", True)))
    blend = st.get("blend")
    _enable(GL, GL.GL_BLEND, blend is not None)
    if blend is not None:
        GL.glBlendFunc(blend[0], blend[1])
    GL.glColorMask(*[bool(m) for m in st.get("color_mask", (1, 1, 1, 1))])
    _apply_lighting(GL, st)


def _enable(GL, cap, on):
    (GL.glEnable if on else GL.glDisable)(cap)


def _apply_lighting(GL, st):
    lit = bool(st.get("two_side") or st.get("separate_specular"))
    _enable(GL, GL.GL_LIGHTING, lit)
    if not lit:
        return
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 0.0))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, int(bool(st.get("two_side"))))
    sep = bool(st.get("separate_specular"))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL,
                     GL.GL_SEPARATE_SPECULAR_COLOR if sep else GL.GL_SINGLE_COLOR)
    _enable(GL, GL.GL_LIGHT0, sep)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.0, 0.0, 1.0, 0.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0.0, 0.0, 0.0, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    zero = (0.0, 0.0, 0.0, 1.0)
    for face in (GL.GL_FRONT, GL.GL_BACK):
        GL.glMaterialfv(face, GL.GL_AMBIENT, zero)
        GL.glMaterialfv(face, GL.GL_SPECULAR, zero)
        GL.glMaterialf(face, GL.GL_SHININESS, 0.0)


def _emit_vertex(GL, op, i, lit):
    c = op["col"][i]
    if lit:
        sc = op.get("scol")
        bc = op.get("bcol") or op["col"]
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_EMISSION, (c[0], c[1], c[2], 1.0))
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.0, 0.0, 0.0, c[3]))
        GL.glMaterialfv(GL.GL_BACK, GL.GL_EMISSION, (bc[i][0], bc[i][1], bc[i][2], 1.0))
        GL.glMaterialfv(GL.GL_BACK, GL.GL_DIFFUSE, (0.0, 0.0, 0.0, bc[i][3]))
        s = sc[i] if sc else (0.0, 0.0, 0.0)
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (s[0], s[1], s[2], 1.0))
        GL.glNormal3f(0.0, 0.0, 1.0)
    else:
        GL.glColor4f(*c)
    GL.glVertex4f(*op["verts"][i])


def _mesa_case(GL, osm, arrays, ctx, case):
    W, H = case["W"], case["H"]
    buf = arrays.GLubyteArray.zeros((H, W, 4))
    if not osm.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, W, H):
        raise RuntimeError("OSMesaMakeCurrent failed")
    GL.glViewport(0, 0, W, H)
    for op in case["ops"]:
        if op["op"] == "clear":
            _apply_state(GL, {"scissor": op.get("scissor"), "color_mask": op.get("mask", (1, 1, 1, 1))})
            bits = 0
            if op.get("color") is not None:
                GL.glClearColor(*op["color"])
                bits |= GL.GL_COLOR_BUFFER_BIT
            if op.get("depth") is not None:
                GL.glClearDepth(op["depth"])
                bits |= GL.GL_DEPTH_BUFFER_BIT
            GL.glClear(bits)
            continue
        st = op.get("state", {})
        _apply_state(GL, st)
        lit = bool(st.get("two_side") or st.get("separate_specular"))
        mode = {"triangles": GL.GL_TRIANGLES, "lines": GL.GL_LINES,
                "points": GL.GL_POINTS}[op["prim"]]
        GL.glBegin(mode)
        for i in range(len(op["verts"])):
            _emit_vertex(GL, op, i, lit)
        GL.glEnd()
    GL.glFinish()
    color = np.frombuffer(GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE),
                          np.uint8).reshape(H, W, 4)[::-1].copy()
    depth = np.frombuffer(GL.glReadPixels(0, 0, W, H, GL.GL_DEPTH_COMPONENT, GL.GL_UNSIGNED_INT),
                          np.uint32).reshape(H, W)[::-1].copy()
    return color, depth


def _subprocess_main(in_path, out_path):
    os.environ["PYOPENGL_PLATFORM"] = "osmesa"
    from OpenGL import GL, arrays
    from OpenGL import osmesa as osm
    with open(in_path) as f:
        cases = json.load(f)
    ctx = osm.OSMesaCreateContextExt(osm.OSMESA_RGBA, 24, 8, 0, None)
    if not ctx:
        raise RuntimeError("OSMesaCreateContextExt failed")
    out = {}
    for k, case in enumerate(cases):
        out["color%d" % k], out["depth%d" % k] = _mesa_case(GL, osm, arrays, ctx, case)
    out["renderer"] = np.array(GL.glGetString(GL.GL_RENDERER).decode())
    np.savez(out_path, **out)


def mesa_render(cases, driver="llvmpipe"):
    """Render ``cases`` with Mesa in one subprocess; returns [(color, depth32)], renderer."""
    with tempfile.TemporaryDirectory() as tmp:
        in_path, out_path = os.path.join(tmp, "cases.json"), os.path.join(tmp, "out.npz")
        with open(in_path, "w") as f:
            json.dump(cases, f)
        env = dict(os.environ, PYOPENGL_PLATFORM="osmesa", GALLIUM_DRIVER=driver)
        proc = subprocess.run([sys.executable, os.path.abspath(__file__), in_path, out_path],
                              env=env, capture_output=True, text=True, timeout=300)
        if proc.returncode != 0:
            raise RuntimeError("Mesa subprocess failed:\n" + proc.stderr[-3000:])
        data = np.load(out_path)
        images = [(data["color%d" % k], data["depth%d" % k]) for k in range(len(cases))]
        return images, str(data["renderer"])


# ---------------------------------------------------------------------------------------
# The pyfixedgl side: the same case through raster.py / framebuffer.py
# ---------------------------------------------------------------------------------------


def fma_f32(a, b, c):
    """Correctly rounded float32 fma (what gallivm's llvm.fmuladd gives on an FMA CPU)."""
    a, b, c = np.broadcast_arrays(*(np.asarray(v, np.float32).ravel() for v in (a, b, c)))
    s = a.astype(np.float64) * b.astype(np.float64) + c.astype(np.float64)
    r = s.astype(np.float32)
    for i in np.nonzero(s != r.astype(np.float64))[0]:
        exact = Fraction(float(a[i])) * Fraction(float(b[i])) + Fraction(float(c[i]))
        lo = np.float32(s[i])
        lo = lo if Fraction(float(lo)) <= exact else np.nextafter(lo, np.float32(-np.inf))
        hi = np.nextafter(lo, np.float32(np.inf))
        dlo, dhi = exact - Fraction(float(lo)), Fraction(float(hi)) - exact
        if dlo != dhi:
            r[i] = lo if dlo < dhi else hi
        else:
            r[i] = lo if (lo.view(np.uint32) & 1) == 0 else hi
    return r


def window_coords(verts, W, H):
    """llvmpipe's viewport transform (draw_llvm.c generate_viewport; Mesa ref 4.2)."""
    v = np.asarray(verts, np.float32).reshape(-1, 4)
    oow = np.float32(1.0) / v[:, 3]
    xs, ys, zs = (v[:, i] * oow for i in range(3))
    f = np.float32
    x = fma_f32(xs, f(W / 2), np.full_like(xs, f(W / 2)))
    y = fma_f32(ys, f(-H / 2), np.full_like(ys, f(H - H / 2)))
    z = fma_f32(zs, f(0.5), np.full_like(zs, f(0.5)))
    return np.stack([x, y, z, oow], axis=1).astype(np.float32)


def raster_state(st):
    from pyfixedgl.pipeline.raster_state import RasterState
    cull = st.get("cull")
    alpha, depth, blend = st.get("alpha"), st.get("depth"), st.get("blend")
    return RasterState(
        flat=bool(st.get("flat")), two_side=bool(st.get("two_side")),
        front_ccw=st.get("front_ccw", True),
        cull_front=cull in ("front", "both"), cull_back=cull in ("back", "both"),
        separate_specular=bool(st.get("separate_specular")),
        point_size=float(st.get("point_size", 1.0)), line_width=float(st.get("line_width", 1.0)),
        scissor_test=st.get("scissor") is not None,
        scissor=tuple(st.get("scissor") or (0, 0, 0, 0)),
        alpha_test=alpha is not None,
        alpha_func=alpha[0] if alpha else GL_ALWAYS,
        alpha_ref=float(alpha[1]) if alpha else 0.0,
        depth_test=depth is not None, depth_func=depth[0] if depth else GL_LESS,
        depth_mask=bool(st.get("depth_mask", True)),
        blend=blend is not None, blend_src=blend[0] if blend else 1,
        blend_dst=blend[1] if blend else 0,
        blend_src_alpha=blend[0] if blend else 1, blend_dst_alpha=blend[1] if blend else 0,   # (glBlendFunc's)
        color_mask=tuple(bool(m) for m in st.get("color_mask", (1, 1, 1, 1))))


def _colours(op):
    n = len(op["verts"])
    col = np.zeros((n, 8), np.float32)
    col[:, :4] = op["col"]
    if op.get("scol"):
        col[:, 4:7] = op["scol"]
    bcol = None
    if op["state"].get("two_side"):
        bcol = np.zeros((n, 8), np.float32)
        bcol[:, :4] = op.get("bcol") or op["col"]
        # back faces see -N.L < 0: no specular term (Mesa ref 2.4, two-sided lighting)
    return col, bcol


def ours_render(case):
    from pyfixedgl.framebuffer import Framebuffer
    from pyfixedgl.pipeline import raster
    W, H = case["W"], case["H"]
    fb = Framebuffer(W, H)
    for op in case["ops"]:
        if op["op"] == "clear":
            fb.clear(op.get("color"), op.get("depth"), op.get("scissor"),
                     tuple(op.get("mask", (True,) * 4)))
            continue
        rs = raster_state(op["state"])
        win = window_coords(op["verts"], W, H)
        col, bcol = _colours(op)
        n = len(op["verts"])
        if op["prim"] == "triangles":
            raster.draw_triangles(fb, rs, win, col, bcol, np.arange(n, dtype=np.int32).reshape(-1, 3))
        elif op["prim"] == "lines":
            raster.draw_lines(fb, rs, win, col, bcol, np.arange(n, dtype=np.int32).reshape(-1, 2))
        else:
            raster.draw_points(fb, rs, win, col, bcol, np.arange(n, dtype=np.int32))
    return fb


def z24_to_gl_uint(z24):
    """glReadPixels(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT) of a Z24 value: z24 * 2^32/(2^24-1)
    by bit replication (u_format z24 unpack; checked in tests)."""
    z = np.asarray(z24, np.uint64)
    return ((z << 8) | (z >> 16)).astype(np.uint32)


def with_initial_clear(case):
    """Both sides start from the same known buffers: colour 0, depth 1."""
    ops = [{"op": "clear", "color": [0, 0, 0, 0], "depth": 1.0, "scissor": None,
            "mask": [1, 1, 1, 1]}] + case["ops"]
    return dict(case, ops=ops)


def compare(cases, driver="llvmpipe", check_depth=True):
    """Render every case both ways.  Returns (pixels compared, pixels different, details,
    renderer); details lists (case, n different, first positions) and, last, the number of
    pixels Mesa changed from the initial clear (how much the comparison really covers)."""
    cases = [with_initial_clear(c) for c in cases]
    mesa, renderer = mesa_render(cases, driver)
    total = diff = touched = 0
    details = []
    for k, (case, (mc, md)) in enumerate(zip(cases, mesa)):
        fb = ours_render(case)
        bad = np.any(fb.color != mc, axis=2)
        if check_depth:
            bad |= z24_to_gl_uint(fb.depth) != md
        total += bad.size
        diff += int(bad.sum())
        touched += int((np.any(mc != 0, axis=2) | (md != 0xFFFFFFFF)).sum())
        if bad.any():
            details.append((k, int(bad.sum()), np.argwhere(bad)[:5].tolist()))
    details.append(("touched", touched))
    return total, diff, details, renderer


# ---------------------------------------------------------------------------------------
# case builders
# ---------------------------------------------------------------------------------------


def random_vertices(rng, W, H, n, grid=None, persp=False, margin=0.0, zrange=0.9):
    """n clip-space vertices inside the view volume.  ``grid`` snaps the *window*
    position to multiples of 1/grid pixel (ties for the fill rule and diamond tests)."""
    verts = []
    for _ in range(n):
        xw, yw = rng.uniform(margin, W - margin), rng.uniform(margin, H - margin)
        if grid:
            xw, yw = round(xw * grid) / grid, round(yw * grid) / grid
        w = float(rng.uniform(0.5, 3.0)) if persp else 1.0
        x, y, z = 2 * xw / W - 1, 2 * yw / H - 1, float(rng.uniform(-zrange, zrange))
        verts.append([x * w, y * w, z * w, w])
    return verts


def random_colours(rng, n, k=4):
    return [[float(v) for v in rng.uniform(0, 1, k)] for _ in range(n)]


def draw_op(rng, prim, verts, state=None, back=False, secondary=False):
    op = {"op": "draw", "prim": prim, "state": dict(state or {}), "verts": verts,
          "col": random_colours(rng, len(verts))}
    if back:
        op["bcol"] = random_colours(rng, len(verts))
    if secondary:
        op["scol"] = random_colours(rng, len(verts), 3)
    return op


def case(W, H, *ops):
    return {"W": W, "H": H, "ops": list(ops)}


def background(rng, state=None):
    """Two smooth triangles covering the window (a varied destination for blending)."""
    v = [[-1, -1, 0, 1], [1, -1, 0, 1], [1, 1, 0, 1], [-1, -1, 0, 1], [1, 1, 0, 1], [-1, 1, 0, 1]]
    return draw_op(rng, "triangles", v, state)


if __name__ == "__main__":
    _subprocess_main(sys.argv[1], sys.argv[2])
