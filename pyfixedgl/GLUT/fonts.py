"""GLUT's fonts: the handles, their metrics, and calls that advance without drawing.

The glyph bitmaps and strokes are not here yet, so nothing is drawn: a bitmap character
moves the raster position by its advance (through ``glBitmap(0, 0, 0, 0, advance, 0,
None)`` once pyfixedgl.GL has glBitmap) and a stroke character translates the modelview
by its advance, exactly as freeglut does after drawing.  Advances are freeglut's for the
fixed fonts (8x13, 9x15, mono roman); the proportional fonts use one average advance
each (``approximate=True``), so glutBitmapLength of Helvetica or Times text is close, not
exact.
"""


class Font:
    def __init__(self, name, height, advance, stroke=False, approximate=False):
        self.name, self.height, self.advance = name, height, advance
        self.stroke, self.approximate = stroke, approximate

    def __repr__(self):
        return self.name


GLUT_STROKE_ROMAN = Font("GLUT_STROKE_ROMAN", 152.381, 104.762, stroke=True, approximate=True)
GLUT_STROKE_MONO_ROMAN = Font("GLUT_STROKE_MONO_ROMAN", 152.381, 104.762, stroke=True)
GLUT_BITMAP_9_BY_15 = Font("GLUT_BITMAP_9_BY_15", 16, 9)
GLUT_BITMAP_8_BY_13 = Font("GLUT_BITMAP_8_BY_13", 14, 8)
GLUT_BITMAP_TIMES_ROMAN_10 = Font("GLUT_BITMAP_TIMES_ROMAN_10", 14, 5, approximate=True)
GLUT_BITMAP_TIMES_ROMAN_24 = Font("GLUT_BITMAP_TIMES_ROMAN_24", 29, 11, approximate=True)
GLUT_BITMAP_HELVETICA_10 = Font("GLUT_BITMAP_HELVETICA_10", 14, 5, approximate=True)
GLUT_BITMAP_HELVETICA_12 = Font("GLUT_BITMAP_HELVETICA_12", 16, 7, approximate=True)
GLUT_BITMAP_HELVETICA_18 = Font("GLUT_BITMAP_HELVETICA_18", 23, 10, approximate=True)
# freeglut also accepts the Windows-style small integers for the fonts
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


def _codes(text):
    if isinstance(text, int):
        return [text]
    if isinstance(text, str):
        return list(text.encode("latin-1", "replace"))
    return list(bytes(text))


def _advance(font, code):
    if code == 0 or code > 255:
        return 0
    return font.advance


def _line_length(f, text):
    """The advance of the longest line of ``text`` (glutBitmapLength, glutStrokeLength)."""
    return max(sum(_advance(f, c) for c in line) for line in bytes(_codes(text)).split(b"\n"))


def _walk(f, string, move):
    """move(dx, dy) by each character's advance; a newline goes back to the line start and
    down one line, as freeglut's glutBitmapString/glutStrokeString do."""
    x = 0.0
    for code in _codes(string):
        if code == 10:
            move(-x, -float(f.height))
            x = 0.0
        else:
            move(float(_advance(f, code)), 0.0)
            x += _advance(f, code)


def _char_width(f, character):
    return sum(_advance(f, c) for c in _codes(character)[:1])


def _gl():
    from .. import GL
    return GL


def glutBitmapCharacter(font, character):
    f = _font(font, stroke=False)
    gl = _gl()
    for code in _codes(character)[:1]:
        if hasattr(gl, "glBitmap"):
            gl.glBitmap(0, 0, 0.0, 0.0, float(_advance(f, code)), 0.0, None)


def glutBitmapString(font, string):
    f = _font(font, stroke=False)
    gl = _gl()
    if hasattr(gl, "glBitmap"):
        _walk(f, string, lambda dx, dy: gl.glBitmap(0, 0, 0.0, 0.0, dx, dy, None))


def glutBitmapWidth(font, character):
    return int(_char_width(_font(font, stroke=False), character))


def glutBitmapLength(font, string):
    return int(_line_length(_font(font, stroke=False), string))


def glutBitmapHeight(font):
    return int(_font(font, stroke=False).height)


def glutStrokeCharacter(font, character):
    f = _font(font, stroke=True)
    for code in _codes(character)[:1]:
        _gl().glTranslatef(float(_advance(f, code)), 0.0, 0.0)


def glutStrokeString(font, string):
    f = _font(font, stroke=True)
    gl = _gl()
    _walk(f, string, lambda dx, dy: gl.glTranslatef(dx, dy, 0.0))


def glutStrokeWidth(font, character):
    return int(_char_width(_font(font, stroke=True), character))


def glutStrokeWidthf(font, character):
    return float(_char_width(_font(font, stroke=True), character))


def glutStrokeLength(font, string):
    return int(_line_length(_font(font, stroke=True), string))


def glutStrokeHeight(font):
    return float(_font(font, stroke=True).height)
