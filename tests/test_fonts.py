"""GLUT fonts against real freeglut 3.4 on Mesa (GLX, llvmpipe, under Xvfb): the same
text drawn by freeglut in a Mesa window and by pyfixedgl must give identical pixels,
and the metrics (glutBitmapWidth/Length/Height, glutStroke*) identical numbers.

The reference side runs this file as a script in a subprocess (with DISPLAY set, as
tests/_glut_reference.py does for the shapes); it reads the cases as JSON on stdin and
writes {case_id: {"image": [...]} or {"values": [...]}} on stdout.
"""
import base64
import json
import sys

import numpy as np

SIZE = 256
BITMAP_FONTS = ("GLUT_BITMAP_8_BY_13", "GLUT_BITMAP_9_BY_15", "GLUT_BITMAP_TIMES_ROMAN_10",
                "GLUT_BITMAP_TIMES_ROMAN_24", "GLUT_BITMAP_HELVETICA_10", "GLUT_BITMAP_HELVETICA_12",
                "GLUT_BITMAP_HELVETICA_18")
STROKE_FONTS = ("GLUT_STROKE_ROMAN", "GLUT_STROKE_MONO_ROMAN")


def _lines(codes, per_line):
    return b"\n".join(bytes(codes[i:i + per_line]) for i in range(0, len(codes), per_line))


def _cases():
    cases = []
    for font in BITMAP_FONTS:
        big = font.endswith(("24", "18"))
        for part, codes in (("ascii", list(range(32, 127))), ("latin1", list(range(128, 256))),
                            ("control", list(range(1, 32)))):
            per = 12 if big else 20
            cases.append({"id": f"{font} string {part}", "kind": "bitmap_string", "font": font,
                          "text": _lines(codes, per).decode("latin-1"), "pos": [2.0, SIZE - 30.0]})
        cases.append({"id": f"{font} characters", "kind": "bitmap_chars", "font": font,
                      "text": "Hello, GLUT! {[(0123456789)]} gjpqy", "pos": [3.3, 40.6]})
        cases.append({"id": f"{font} display lists", "kind": "bitmap_lists", "font": font,
                      "text": "Lists: The quick brown fox", "pos": [5.0, 100.0]})
        cases.append({"id": f"{font} metrics", "kind": "bitmap_metrics", "font": font,
                      "text": "Line one\nsecond, longer line\n\nx"})
    for font in STROKE_FONTS:
        for part, codes in (("upper", list(range(32, 80))), ("lower", list(range(80, 128)))):
            cases.append({"id": f"{font} string {part}", "kind": "stroke_string", "font": font,
                          "text": _lines(codes, 12).decode("latin-1"), "scale": 0.16, "width": 1.0})
        cases.append({"id": f"{font} characters", "kind": "stroke_chars", "font": font,
                      "text": "Stroke 42!", "scale": 0.21, "width": 2.0})
        cases.append({"id": f"{font} metrics", "kind": "stroke_metrics", "font": font,
                      "text": "Line one\nsecond, longer line\n\nx"})
    return cases


def _glut_float(GLUT, name):
    """PyOpenGL lacks glutStrokeWidthf/glutStrokeLengthf: take freeglut's through ctypes."""
    if hasattr(GLUT, name):
        return getattr(GLUT, name)
    import ctypes
    from OpenGL.platform import PLATFORM
    fn = getattr(PLATFORM.GLUT, name)
    fn.restype = ctypes.c_float
    fn.argtypes = [ctypes.c_void_p, ctypes.c_int if name == "glutStrokeWidthf" else ctypes.c_char_p]
    return lambda font, arg: fn(ctypes.cast(font, ctypes.c_void_p),
                                arg if isinstance(arg, int) else bytes(arg).split(b"\0")[0])


def run_case(GL, GLUT, case):
    """Draw (or measure) one case with the given GL/GLUT namespaces."""
    font = getattr(GLUT, case["font"])
    text = case["text"].encode("latin-1")
    kind = case["kind"]
    if kind.endswith("metrics"):       # PyOpenGL's glut*Length want an unsigned char array
        import ctypes
        text = (ctypes.c_ubyte * (len(text) + 1)).from_buffer_copy(text + b"\0")
    if kind == "bitmap_metrics":
        return [GLUT.glutBitmapWidth(font, c) for c in range(0, 256)] + [
            GLUT.glutBitmapLength(font, text), GLUT.glutBitmapHeight(font)]
    if kind == "stroke_metrics":
        return [GLUT.glutStrokeWidth(font, c) for c in range(0, 128)] + [
            float(_glut_float(GLUT, "glutStrokeWidthf")(font, c)) for c in range(0, 128)] + [
            GLUT.glutStrokeLength(font, text), float(_glut_float(GLUT, "glutStrokeLengthf")(font, text)),
            float(GLUT.glutStrokeHeight(font))]
    GL.glViewport(0, 0, SIZE, SIZE)
    GL.glClearColor(0.1, 0.15, 0.25, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glDisable(GL.GL_LIGHTING)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0.0, SIZE, 0.0, SIZE, -1.0, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glColor3f(1.0, 0.9, 0.3)
    if kind == "bitmap_string":
        GL.glRasterPos2f(*case["pos"])
        GLUT.glutBitmapString(font, text)
    elif kind == "bitmap_chars":
        x, y = case["pos"]
        GL.glRasterPos2f(x, y)
        for k, ch in enumerate(text):
            if k % 9 == 0:
                GL.glColor3f(0.3 + 0.07 * k % 0.7, 0.9, 1.0 - 0.02 * k)
                GL.glRasterPos2f(x + 7.25 * k, y + (k % 3) * 20.5)
            GLUT.glutBitmapCharacter(font, ch)
        GL.glRasterPos2f(x, y + 80.0)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4)        # the user's state survives
        GLUT.glutBitmapString(font, text)
        GLUT.glutBitmapCharacter(font, ord("#"))
    elif kind == "bitmap_lists":
        base = GL.glGenLists(256)
        for c in range(32, 127):
            GL.glNewList(base + c, GL.GL_COMPILE)
            GLUT.glutBitmapCharacter(font, c)
            GL.glEndList()
        GL.glRasterPos2f(*case["pos"])
        GL.glListBase(base)
        GL.glCallLists(len(text), GL.GL_UNSIGNED_BYTE, text)
        GL.glRasterPos2f(case["pos"][0], case["pos"][1] + 40.0)
        GL.glCallLists(len(text), GL.GL_UNSIGNED_BYTE, text[::-1])
        GL.glListBase(0)
        GL.glDeleteLists(base, 256)
    else:
        GL.glLineWidth(case["width"])
        s = case["scale"]
        GL.glTranslatef(4.0, SIZE - 26.0, 0.0)
        GL.glScalef(s, s, s)
        if kind == "stroke_string":
            GLUT.glutStrokeString(font, text)
        else:
            for k, ch in enumerate(text):
                GL.glColor3f(1.0, 0.4 + 0.05 * k, 0.2)
                GLUT.glutStrokeCharacter(font, ch)
            GL.glLoadIdentity()
            GL.glTranslatef(10.5, 30.25, 0.0)
            GL.glRotatef(15.0, 0.0, 0.0, 1.0)
            GL.glScalef(0.3, 0.25, 1.0)
            GLUT.glutStrokeString(font, text)
        GL.glLineWidth(1.0)
    return None


# -- pytest side --------------------------------------------------------------------
try:
    import pytest

    from _glut_reference import run_cases, xvfb_server  # noqa: F401

    CASES = _cases()

    @pytest.fixture(scope="module")
    def reference(xvfb_server):  # noqa: F811
        try:
            return run_cases(xvfb_server, CASES, script=__file__)
        except RuntimeError as exc:
            pytest.fail(str(exc), pytrace=False)

    @pytest.fixture(scope="module")
    def ours():
        import pyfixedgl
        from pyfixedgl import GL, GLUT
        out = {}
        for case in CASES:
            c = pyfixedgl.Context(SIZE, SIZE)
            values = run_case(GL, GLUT, case)
            out[case["id"]] = values if values is not None else c.pixels()[..., :3].copy()
        return out

    @pytest.mark.parametrize("cid", [c["id"] for c in CASES])
    def test_font_matches_freeglut(reference, ours, cid):
        ref = reference[cid]
        assert "error" not in ref, ref.get("error")
        mine = ours[cid]
        if "values" in ref:
            assert list(mine) == ref["values"]
            return
        img = np.frombuffer(base64.b64decode(ref["image"]), np.uint8).reshape(SIZE, SIZE, 3)
        drawn = (img != img[0, 0]).any(-1).sum()
        if "control" not in cid:        # proportional fonts have empty control glyphs
            assert drawn > 50, "nothing drawn"
        diff = (img != mine).any(-1)
        assert diff.sum() == 0, "%d of %d drawn pixels differ, first at %s" % (
            diff.sum(), drawn, tuple(np.argwhere(diff)[0]))

    def test_font_handles_keep_their_names():
        from pyfixedgl import GLUT
        for name in BITMAP_FONTS + STROKE_FONTS:
            assert repr(getattr(GLUT, name)) == name
        assert GLUT.glutBitmapHeight(GLUT.GLUT_BITMAP_HELVETICA_18) == 23
        assert GLUT.glutStrokeHeight(GLUT.GLUT_STROKE_ROMAN) == pytest.approx(152.381)
except ImportError:                     # the subprocess side needs no pytest
    pass


# -- subprocess side ------------------------------------------------------------------
def _main():
    from OpenGL import GL, GLUT
    cases = json.load(sys.stdin)
    GLUT.glutInit([b"fonts"])
    GLUT.glutInitDisplayMode(GLUT.GLUT_RGBA | GLUT.GLUT_DEPTH | GLUT.GLUT_SINGLE)
    GLUT.glutInitWindowSize(SIZE, SIZE)
    GLUT.glutCreateWindow(b"fonts")
    results = {}
    for case in cases:
        try:
            values = run_case(GL, GLUT, case)
            if values is not None:
                results[case["id"]] = {"values": [v if isinstance(v, int) else float(v) for v in values]}
                continue
            GL.glFinish()
            data = GL.glReadPixels(0, 0, SIZE, SIZE, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
            img = np.frombuffer(data, np.uint8).reshape(SIZE, SIZE, 3)[::-1].copy()
            results[case["id"]] = {"image": base64.b64encode(img.tobytes()).decode()}
        except Exception as exc:                       # report, keep going
            import traceback
            results[case["id"]] = {"error": "%s: %s\n%s" % (type(exc).__name__, exc, traceback.format_exc())}
    json.dump(results, sys.stdout)


if __name__ == "__main__":
    _main()
