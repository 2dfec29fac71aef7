"""GLUT's fonts as freeglut 3.4 draws them (src/fg_font.c), with freeglut's own tables
(``font_data.py``, transcribed from fg_font_data.c / fg_stroke_*.c).

* Bitmap fonts: glutBitmapCharacter saves the client pixel-store state
  (glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT)), sets GL_UNPACK_SWAP_BYTES 0,
  LSB_FIRST 0, ROW_LENGTH 0, SKIP_ROWS 0, SKIP_PIXELS 0, ALIGNMENT 1, calls
  ``glBitmap(width, font height, xorig, yorig, width, 0, rows)`` and restores the state;
  glutBitmapString does the same around the whole string, a newline being
  ``glBitmap(0, 0, 0, 0, -x, -height, NULL)``.
* Stroke fonts: each strip is one GL_LINE_STRIP of glVertex2f, then
  ``glTranslatef(right, 0, 0)``; glutStrokeString moves back by the (float) line
  length and down by the font height at a newline.
* Metrics: glutBitmapWidth/Length/Height and glutStrokeWidth[f]/Length[f]/Height as
  freeglut computes them (C float sums, ``(int)(x + 0.5f)`` for the integer forms).
"""
import numpy as np

from . import font_data as _data

_f32 = np.float32


class Font:
    """A GLUT font handle (PyOpenGL exposes them as opaque pointers)."""

    def __init__(self, name, key, stroke=False):
        self.name, self.key, self.stroke = name, key, stroke
        if stroke:
            height, chars = _data.STROKE_FONTS[key]
            self.height = float(_f32(height))
            self.chars = chars
        else:
            _x11, height, xorig, yorig, glyphs = _data.BITMAP_FONTS[key]
            self.height, self.xorig, self.yorig, self.glyphs = height, xorig, yorig, glyphs

    def __repr__(self):
        return self.name


GLUT_STROKE_ROMAN = Font("GLUT_STROKE_ROMAN", "fgStrokeRoman", stroke=True)
GLUT_STROKE_MONO_ROMAN = Font("GLUT_STROKE_MONO_ROMAN", "fgStrokeMonoRoman", stroke=True)
GLUT_BITMAP_9_BY_15 = Font("GLUT_BITMAP_9_BY_15", "fgFontFixed9x15")
GLUT_BITMAP_8_BY_13 = Font("GLUT_BITMAP_8_BY_13", "fgFontFixed8x13")
GLUT_BITMAP_TIMES_ROMAN_10 = Font("GLUT_BITMAP_TIMES_ROMAN_10", "fgFontTimesRoman10")
GLUT_BITMAP_TIMES_ROMAN_24 = Font("GLUT_BITMAP_TIMES_ROMAN_24", "fgFontTimesRoman24")
GLUT_BITMAP_HELVETICA_10 = Font("GLUT_BITMAP_HELVETICA_10", "fgFontHelvetica10")
GLUT_BITMAP_HELVETICA_12 = Font("GLUT_BITMAP_HELVETICA_12", "fgFontHelvetica12")
GLUT_BITMAP_HELVETICA_18 = Font("GLUT_BITMAP_HELVETICA_18", "fgFontHelvetica18")
# freeglut also accepts the Windows-style small integers for the fonts (freeglut_std.h)
_BY_NUMBER = [GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_8_BY_13,
              GLUT_BITMAP_TIMES_ROMAN_10, GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10,
              GLUT_BITMAP_HELVETICA_12, GLUT_BITMAP_HELVETICA_18]


def _font(font, stroke):
    if isinstance(font, int) and 0 <= font < len(_BY_NUMBER):
        font = _BY_NUMBER[font]
    if not isinstance(font, Font) or font.stroke != stroke:
        kind = "stroke" if stroke else "bitmap"
        raise ValueError(f"freeglut: {font!r} is not a GLUT {kind} font")
    return font


def _char(character):
    """The int freeglut receives for ``int character`` (PyOpenGL passes ints; a one-character
    str/bytes is taken by its code)."""
    if isinstance(character, (str, bytes, bytearray)):
        return _codes(character[:1])[0] if len(character) else 0
    return int(character)


def _codes(text):
    """The bytes of an ``unsigned char *`` argument, up to the first NUL."""
    if text is None:
        return []
    if isinstance(text, int):
        return [text]
    if isinstance(text, str):
        data = text.encode("latin-1", "replace")
    else:
        data = bytes(text)
    return list(data.split(b"\0", 1)[0])


def _gl():
    from .. import GL
    return GL


def _unpack_for_fonts(gl):
    for pname, value in ((gl.GL_UNPACK_SWAP_BYTES, 0), (gl.GL_UNPACK_LSB_FIRST, 0),
                         (gl.GL_UNPACK_ROW_LENGTH, 0), (gl.GL_UNPACK_SKIP_ROWS, 0),
                         (gl.GL_UNPACK_SKIP_PIXELS, 0), (gl.GL_UNPACK_ALIGNMENT, 1)):
        gl.glPixelStorei(pname, value)


def _glyph(gl, f, code):
    face = f.glyphs[code]
    gl.glBitmap(face[0], f.height, f.xorig, f.yorig, float(face[0]), 0.0, face[1:])


def glutBitmapCharacter(font, character):
    f = _font(font, stroke=False)
    code = _char(character)
    if not 1 <= code < 256:
        return
    gl = _gl()
    gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)
    _unpack_for_fonts(gl)
    _glyph(gl, f, code)
    gl.glPopClientAttrib()


def glutBitmapString(font, string):
    f = _font(font, stroke=False)
    codes = _codes(string)
    if not codes:
        return
    gl = _gl()
    gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)
    _unpack_for_fonts(gl)
    x = _f32(0.0)
    for code in codes:
        if code == 10:
            gl.glBitmap(0, 0, 0.0, 0.0, float(-x), float(-f.height), None)
            x = _f32(0.0)
        else:
            _glyph(gl, f, code)
            x = _f32(x + _f32(f.glyphs[code][0]))
    gl.glPopClientAttrib()


def glutBitmapWidth(font, character):
    code = _char(character)
    if not 0 < code < 256:
        return 0
    return int(_font(font, stroke=False).glyphs[code][0])


def glutBitmapLength(font, string):
    f = _font(font, stroke=False)
    length = line = 0
    for code in _codes(string):
        if code != 10:
            line += f.glyphs[code][0]
        else:
            length, line = max(length, line), 0
    return max(length, line)


def glutBitmapHeight(font):
    return int(_font(font, stroke=False).height)


def _strips(gl, ch):
    for strip in ch[1]:
        gl.glBegin(gl.GL_LINE_STRIP)
        for x, y in strip:
            gl.glVertex2f(x, y)
        gl.glEnd()


def glutStrokeCharacter(font, character):
    f = _font(font, stroke=True)
    code = _char(character)
    if not 0 <= code < len(f.chars) or f.chars[code] is None:
        return
    gl = _gl()
    _strips(gl, f.chars[code])
    gl.glTranslatef(f.chars[code][0], 0.0, 0.0)


def glutStrokeString(font, string):
    f = _font(font, stroke=True)
    gl = _gl()
    length = _f32(0.0)
    for code in _codes(string):
        if code >= len(f.chars):
            continue
        if code == 10:
            gl.glTranslatef(float(-length), -f.height, 0.0)
            length = _f32(0.0)
        elif f.chars[code] is not None:
            ch = f.chars[code]
            _strips(gl, ch)
            length = _f32(length + _f32(ch[0]))
            gl.glTranslatef(ch[0], 0.0, 0.0)


def glutStrokeWidthf(font, character):
    f = _font(font, stroke=True)
    code = _char(character)
    if not 0 <= code < len(f.chars) or f.chars[code] is None:
        return 0.0
    return float(_f32(f.chars[code][0]))


def glutStrokeWidth(font, character):
    return int(_f32(_f32(glutStrokeWidthf(font, character)) + _f32(0.5)))


def glutStrokeLengthf(font, string):
    f = _font(font, stroke=True)
    length = line = _f32(0.0)
    for code in _codes(string):
        if code >= len(f.chars):
            continue
        if code == 10:
            length, line = max(length, line), _f32(0.0)
        elif f.chars[code] is not None:
            line = _f32(line + _f32(f.chars[code][0]))
    return float(max(length, line))


def glutStrokeLength(font, string):
    return int(_f32(_f32(glutStrokeLengthf(font, string)) + _f32(0.5)))


def glutStrokeHeight(font):
    return float(_font(font, stroke=True).height)
