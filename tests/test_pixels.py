"""glRasterPos / glWindowPos / glBitmap / glDrawPixels state against real Mesa.

The pixels are conformance scenes (conformance/scenes/pixels.py, compared with llvmpipe
by tests/test_conformance.py).  Here: the raster position state that glGet returns
(position, validity, colour, distance), the pixel-store and zoom queries, attribute
stacks and errors, each script run on OSMesa (llvmpipe, PyOpenGL, in a subprocess: this
file run as a script) and on pyfixedgl, the numbers compared exactly.
"""
import json
import os
import subprocess
import sys

import numpy as np

SIZE = 64


def _get(GL, out, label):
    out.append([label, "pos"] + [float(v) for v in np.asarray(GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION)).ravel()])
    out.append([label, "valid", int(np.asarray(GL.glGetIntegerv(GL.GL_CURRENT_RASTER_POSITION_VALID)).ravel()[0])])
    out.append([label, "color"] + [float(v) for v in np.asarray(GL.glGetFloatv(GL.GL_CURRENT_RASTER_COLOR)).ravel()])
    out.append([label, "distance", float(np.asarray(GL.glGetFloatv(GL.GL_CURRENT_RASTER_DISTANCE)).ravel()[0])])


def script_transform(GL, out):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-1.1, 1.3, -0.9, 1.2, 1.7, 30.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.13, -0.27, -5.3)
    GL.glRotatef(33.0, 0.3, 1.0, 0.2)
    GL.glScalef(1.1, 0.9, 1.3)
    GL.glColor4f(0.25, 1.5, -0.5, 0.7)           # unlit: the current colour as is
    rng = np.random.default_rng(3)
    for k in range(40):
        GL.glRasterPos3f(*[float(v) for v in rng.uniform(-3, 3, 3)])
        _get(GL, out, "rp%d" % k)
    GL.glRasterPos4f(0.5, 0.25, -0.5, 2.0)
    _get(GL, out, "w2")
    GL.glRasterPos2i(1, 2)
    _get(GL, out, "2i")
    GL.glRasterPos3dv([0.1, 0.2, 0.3])
    _get(GL, out, "3dv")
    GL.glDepthRange(0.1, 0.65)
    for k in range(10):
        GL.glRasterPos3f(*[float(v) for v in rng.uniform(-2, 2, 3)])
        _get(GL, out, "range%d" % k)


def script_window_pos_and_bitmap_moves(GL, out):
    GL.glDepthRange(0.2, 0.7)
    GL.glColor3f(2.0, 0.5, -1.0)                  # glWindowPos clamps the colour
    GL.glWindowPos3f(10.25, -4.5, 0.3)
    _get(GL, out, "window")
    GL.glBitmap(0, 0, 0.0, 0.0, 3.5, -1.25, None)
    _get(GL, out, "moved")
    GL.glWindowPos2i(5, 6)
    bits = np.full(8, 0xff, np.uint8)
    GL.glBitmap(8, 8, 0.0, 0.0, 1.75, 2.5, bits)
    _get(GL, out, "after bitmap")
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, SIZE, 0, SIZE, -1, 1)
    GL.glRasterPos2f(-1.0, 5.0)                    # invalid
    _get(GL, out, "invalid")
    GL.glBitmap(8, 8, 0.0, 0.0, 10.0, 10.0, bits)  # no move while invalid
    _get(GL, out, "invalid moved")
    GL.glRasterPos2f(float(SIZE), 5.0)             # x == w is inside
    _get(GL, out, "edge")
    GL.glPixelZoom(2.0, -1.5)
    out.append(["zoom", float(GL.glGetFloatv(GL.GL_ZOOM_X)), float(GL.glGetFloatv(GL.GL_ZOOM_Y))])
    for pname, value in (("GL_UNPACK_ROW_LENGTH", 7), ("GL_UNPACK_SKIP_ROWS", 2),
                         ("GL_UNPACK_SKIP_PIXELS", 3), ("GL_UNPACK_LSB_FIRST", 1),
                         ("GL_UNPACK_ALIGNMENT", 2)):
        GL.glPixelStorei(getattr(GL, pname), value)
    GL.glPushClientAttrib(GL.GL_CLIENT_PIXEL_STORE_BIT)
    GL.glPixelStorei(GL.GL_UNPACK_ROW_LENGTH, 0)
    GL.glPixelStorei(GL.GL_UNPACK_LSB_FIRST, 0)
    GL.glPopClientAttrib()
    for pname in ("GL_UNPACK_ROW_LENGTH", "GL_UNPACK_SKIP_ROWS", "GL_UNPACK_SKIP_PIXELS",
                  "GL_UNPACK_LSB_FIRST", "GL_UNPACK_ALIGNMENT"):
        out.append([pname, int(np.asarray(GL.glGetIntegerv(getattr(GL, pname))).ravel()[0])])
    GL.glPushAttrib(GL.GL_CURRENT_BIT)
    GL.glRasterPos2f(20.0, 30.0)
    GL.glPopAttrib()
    _get(GL, out, "popped")


def script_lighting(GL, out):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.1, -0.05, -3.0)
    GL.glRotatef(23.0, 0.3, 1.0, 0.2)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [0.4, 0.7, 1.0, 0.0])
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, [0.8, 0.8, 0.8, 1.0])
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 37.3)
    rng = np.random.default_rng(5)
    for stage in range(3):
        if stage == 1:
            GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [0.5, 0.5, 2.0, 1.0])
            GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 50.0)
            GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT, 2.5)
            GL.glLightf(GL.GL_LIGHT0, GL.GL_QUADRATIC_ATTENUATION, 0.1)
        if stage == 2:
            GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
            GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
        for k in range(30):
            GL.glNormal3f(*[float(v) for v in rng.uniform(-1, 1, 3)])
            GL.glRasterPos3f(*[float(v) for v in rng.uniform(-1, 1, 3)])
            _get(GL, out, "lit%d.%d" % (stage, k))


def script_errors(GL, out):
    for name, call in (("negative bitmap", lambda: GL.glBitmap(-1, 2, 0, 0, 0, 0, None)),
                       ("negative drawpixels", lambda: GL.glDrawPixels(2, -1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                                                                      np.zeros(16, np.uint8))),
                       ("bad format", lambda: GL.glDrawPixels(1, 1, 0x1234, GL.GL_UNSIGNED_BYTE,
                                                              np.zeros(16, np.uint8))),
                       ("rasterpos in begin", lambda: (GL.glBegin(GL.GL_POINTS), GL.glRasterPos2f(0, 0),
                                                       GL.glEnd()))):
        try:
            call()
            err = int(GL.glGetError())
        except Exception as exc:                   # PyOpenGL raises GLError
            err = int(getattr(exc, "err", -1))
        out.append([name, err])


SCRIPTS = {f.__name__: f for f in (script_transform, script_window_pos_and_bitmap_moves,
                                   script_lighting, script_errors)}


# -- pytest side ------------------------------------------------------------------------
try:
    import pytest

    @pytest.fixture(scope="module")
    def mesa_results():
        env = dict(os.environ, PYOPENGL_PLATFORM="osmesa")
        env.pop("GALLIUM_DRIVER", None)
        root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        env["PYTHONPATH"] = root + os.pathsep + env.get("PYTHONPATH", "")
        proc = subprocess.run([sys.executable, os.path.abspath(__file__)], capture_output=True,
                              text=True, env=env, timeout=300)
        if proc.returncode != 0:
            pytest.fail("OSMesa reference failed (apt-get install libosmesa6, pip install PyOpenGL):\n"
                        + proc.stderr[-3000:], pytrace=False)
        return json.loads(proc.stdout)

    def _ours(name):
        import pyfixedgl
        from pyfixedgl import GL
        pyfixedgl.Context(SIZE, SIZE)
        out = []
        SCRIPTS[name](GL, out)
        return out

    @pytest.mark.parametrize("name", list(SCRIPTS))
    def test_raster_state_matches_mesa(mesa_results, name):
        ref = mesa_results[name]
        assert not isinstance(ref, str), ref
        mine = json.loads(json.dumps(_ours(name)))
        bad = [(a, b) for a, b in zip(ref, mine) if a != b]
        assert len(ref) == len(mine) and not bad, "%d of %d differ, first: mesa %s / ours %s" % (
            len(bad), len(ref), *(bad[0] if bad else ((), ())))

    def test_unpack_bitmap_against_reference_formula():
        import pyfixedgl
        from pyfixedgl import GL
        from pyfixedgl.api.pixels import unpack_bitmap
        c = pyfixedgl.Context(8, 8)
        rng = np.random.default_rng(0)
        data = rng.integers(0, 256, 400, dtype=np.uint8)
        for align in (1, 2, 4, 8):
            for lsb in (0, 1):
                for row_len, sp, sr in ((0, 0, 0), (23, 5, 2), (9, 13, 1)):
                    for p, v in ((GL.GL_UNPACK_ALIGNMENT, align), (GL.GL_UNPACK_LSB_FIRST, lsb),
                                 (GL.GL_UNPACK_ROW_LENGTH, row_len), (GL.GL_UNPACK_SKIP_PIXELS, sp),
                                 (GL.GL_UNPACK_SKIP_ROWS, sr)):
                        GL.glPixelStorei(p, v)
                    w, h = 11, 7
                    got = unpack_bitmap(c, w, h, data)
                    rl = row_len or w
                    stride = -(-((rl + 7) // 8) // align) * align
                    for r in range(h):
                        for col in range(w):
                            bit = sp + col
                            byte = data[(sr + r) * stride + bit // 8]
                            on = (byte >> (bit % 8)) & 1 if lsb else (byte >> (7 - bit % 8)) & 1
                            assert got[r, col] == bool(on)

    def test_bitmap_in_display_list_keeps_compile_time_unpacking():
        """dlist.c unpacks the bitmap when the list is compiled (freeglut's text lists)."""
        import pyfixedgl
        from pyfixedgl import GL
        c = pyfixedgl.Context(16, 16)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        GL.glNewList(1, GL.GL_COMPILE)
        GL.glBitmap(8, 2, 0, 0, 8, 0, bytes([0xF0, 0x0F]))
        GL.glEndList()
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4)
        GL.glWindowPos2i(0, 0)
        GL.glCallList(1)
        img = c.pixels()
        assert (img[15, :8, 0] == [255] * 4 + [0] * 4).all()
        assert (img[14, :8, 0] == [0] * 4 + [255] * 4).all()
        assert tuple(GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION)[:2]) == (8.0, 0.0)
except ImportError:
    pass


# -- subprocess side ----------------------------------------------------------------------
def _main():
    from OpenGL import GL, arrays, osmesa
    results = {}
    for name, script in SCRIPTS.items():
        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
        buf = arrays.GLubyteArray.zeros((SIZE, SIZE, 4))
        osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, SIZE, SIZE)
        out = []
        try:
            script(GL, out)
            results[name] = out
        except Exception as exc:                   # report, keep going
            import traceback
            results[name] = "%s: %s\n%s" % (type(exc).__name__, exc, traceback.format_exc())
        GL.glFinish()        # (destroying a context with glBitmap's cache still full crashes)
        osmesa.OSMesaDestroyContext(ctx)
    json.dump(results, sys.stdout)


if __name__ == "__main__":
    _main()


# glDrawPixels / glCopyPixels of every kind zoomed by non-integer factors: llvmpipe's
# texel per pixel (its quad's two triangles), byte for byte
_FRACTIONAL_ZOOM_SCENES = ("drawpixels_fractional_zoom", "copypixels_fractional_zoom",
                           "drawpixels_fractional_zoom_depth", "stencil_fractional_zoom",
                           "drawpixels_zoom_and_fragment_ops", "stencil_copy_and_draw_pixels")


def test_zoomed_pixel_rectangles_are_exact():
    from test_conformance import assert_scene_is_exact    # (not when this file runs on OSMesa)
    for name in _FRACTIONAL_ZOOM_SCENES:
        assert_scene_is_exact(name)
