"""Bad and extreme input never crashes, hangs or warns: random sequences of state changes
and draws with NaN, infinite, huge and tiny arguments (vertices, normals, colours, texture
coordinates, matrices, lights, materials, viewports, depth ranges, polygon offsets, point
sizes, line widths, raster positions, pixel zooms, clip planes) run to the end, raising
nothing but GLError (GL's own errors for the values it rejects), printing no numpy
RuntimeWarning (the overflow to inf is C's silent one), and leaving a well-formed
framebuffer.  (Which pixels such input gives is Mesa's business: the clipping and
rasterisation of huge finite coordinates are held against Mesa by the conformance scenes
of the clipping family.)"""
import math
import random
import warnings

import numpy as np
import pytest

import pyfixedgl
from pyfixedgl import GLError
import pyfixedgl.GL as G
import pyfixedgl.GLU as GLU

SPECIAL = [math.nan, math.inf, -math.inf, 1e38, -1e38, 3.4e38, 1e-45, 0.0, -0.0, 1e20, -1e20, 65536.0, 1e9]
MODES = [G.GL_POINTS, G.GL_LINES, G.GL_LINE_STRIP, G.GL_LINE_LOOP, G.GL_TRIANGLES, G.GL_TRIANGLE_STRIP,
         G.GL_TRIANGLE_FAN, G.GL_QUADS, G.GL_QUAD_STRIP, G.GL_POLYGON]
CAPS = [G.GL_LIGHTING, G.GL_LIGHT0, G.GL_DEPTH_TEST, G.GL_BLEND, G.GL_CULL_FACE, G.GL_TEXTURE_2D, G.GL_FOG,
        G.GL_LINE_STIPPLE, G.GL_POLYGON_STIPPLE, G.GL_POLYGON_OFFSET_FILL, G.GL_STENCIL_TEST, G.GL_ALPHA_TEST,
        G.GL_NORMALIZE, G.GL_COLOR_MATERIAL, G.GL_SCISSOR_TEST, G.GL_CLIP_PLANE0, G.GL_TEXTURE_GEN_S]


def _program(rng, steps):
    """A random program: (function, args) pairs with extreme float arguments."""
    def val():
        return rng.choice(SPECIAL) if rng.random() < 0.3 else rng.uniform(-2.0, 2.0)

    def ival():
        return int(rng.choice([-100000, -7, 0, 1, 5, 30, 64, 70000]))

    out = []
    for _ in range(steps):
        r = rng.random()
        if r < 0.15:
            out.append((G.glEnable if rng.random() < 0.6 else G.glDisable, (rng.choice(CAPS),)))
        elif r < 0.22:
            out += [(G.glPointSize, (val(),)), (G.glLineWidth, (val(),))]
        elif r < 0.32:
            out.append((G.glMatrixMode, (rng.choice([G.GL_MODELVIEW, G.GL_PROJECTION, G.GL_TEXTURE]),)))
            out.append(rng.choice([
                (G.glLoadIdentity, ()), (G.glTranslatef, (val(), val(), val())),
                (G.glRotatef, (val() * 100, val(), val(), val())), (G.glScalef, (val(), val(), val())),
                (G.glFrustum, tuple(val() for _ in range(6))), (G.glOrtho, tuple(val() for _ in range(6))),
                (GLU.gluPerspective, (val() * 50, val(), val(), val())),
                (G.glLoadMatrixf, ([val() for _ in range(16)],))]))
        elif r < 0.40:
            out.append((G.glLightfv, (G.GL_LIGHT0, rng.choice([G.GL_POSITION, G.GL_SPOT_DIRECTION, G.GL_DIFFUSE]),
                                      [val() for _ in range(4)])))
            out.append((G.glLightf, (G.GL_LIGHT0, rng.choice([G.GL_SPOT_CUTOFF, G.GL_SPOT_EXPONENT,
                                                              G.GL_LINEAR_ATTENUATION]), val() * 50)))
        elif r < 0.46:
            out.append((G.glMaterialfv, (G.GL_FRONT_AND_BACK, rng.choice([G.GL_SHININESS, G.GL_DIFFUSE, G.GL_EMISSION]),
                                         [val() * 60 for _ in range(4)])))
        elif r < 0.50:
            out.append((G.glViewport, (ival(), ival(), ival(), ival())))
        elif r < 0.55:
            out += [(G.glPolygonOffset, (val(), val())), (G.glDepthRange, (val(), val())),
                    (G.glFogf, (G.GL_FOG_DENSITY, val())), (G.glFogf, (G.GL_FOG_END, val()))]
        elif r < 0.59:
            out += [(G.glPolygonMode, (G.GL_FRONT_AND_BACK, rng.choice([G.GL_POINT, G.GL_LINE, G.GL_FILL]))),
                    (G.glClipPlane, (G.GL_CLIP_PLANE0, [val() for _ in range(4)]))]
        elif r < 0.63:
            out += [(G.glRasterPos3f, (val(), val(), val())), (G.glBitmap, (8, 8, val(), val(), val(), val(), bytes(8))),
                    (G.glPixelZoom, (val(), val())), (G.glDrawPixels, (3, 2, G.GL_RGBA, G.GL_UNSIGNED_BYTE, bytes(24))),
                    (G.glCopyPixels, (ival(), ival(), 20, 20, G.GL_COLOR)), (G.glScissor, (ival(), 5, 30, 30))]
        else:
            out.append((G.glBegin, (rng.choice(MODES),)))
            for _ in range(rng.randint(0, 9)):
                if rng.random() < 0.3:
                    out.append((G.glNormal3f, (val(), val(), val())))
                if rng.random() < 0.3:
                    out.append((G.glColor4f, (val(), val(), val(), val())))
                if rng.random() < 0.3:
                    out.append((G.glTexCoord4f, (val(), val(), val(), val())))
                out.append((G.glVertex4f, (val(), val(), val(), val() if rng.random() < 0.3 else 1.0)))
            out.append((G.glEnd, ()))
        if rng.random() < 0.1:
            out.append((G.glFinish, ()))
    return out


@pytest.mark.parametrize("seed", [11, 29])
def test_extreme_arguments_run_to_the_end(seed):
    rng = random.Random(seed)
    ctx = pyfixedgl.Context(64, 48)
    tex = np.random.default_rng(seed).integers(0, 255, (4, 4, 4), dtype=np.uint8)
    G.glTexImage2D(G.GL_TEXTURE_2D, 0, G.GL_RGBA, 4, 4, 0, G.GL_RGBA, G.GL_UNSIGNED_BYTE, tex)
    program = _program(rng, 70)
    errors = 0
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("default")
        pyfixedgl.quiet_arithmetic()       # (what a user's program has: pytest's filters aside)
        for func, args in program:
            try:
                func(*args)
            except GLError:
                errors += 1
        G.glFinish()
        while G.glGetError() != G.GL_NO_ERROR:
            pass
    runtime = [w for w in caught if issubclass(w.category, RuntimeWarning)]
    assert not runtime, [str(w.message) + f" ({w.filename}:{w.lineno})" for w in runtime]
    px = ctx.pixels()
    assert px.shape == (48, 64, 4) and px.dtype == np.uint8
    assert errors > 0        # the programs do hit GL's own errors (negative sizes, bad ranges)
