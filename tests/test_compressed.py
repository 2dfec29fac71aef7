"""Textures compressed by Mesa: glTexImage2D / glTexSubImage2D / glCopyTexImage2D /
gluBuild2DMipmaps / GL_GENERATE_MIPMAP with an S3TC or a generic compressed internal
format (ARB_texture_compression), against Mesa (PyOpenGL over OSMesa llvmpipe, one
subprocess for the file, the call programs of test_gl_errors.py): the bytes
glGetCompressedTexImage returns (Mesa's libtxc_dxtn encoder), glGetTexImage, the level
queries, the errors and the pixels drawn.

Bytes Mesa leaves undefined are masked on both sides: the codes of texels outside the
image in a block at a right or top edge (libtxc_dxtn reads them from uninitialised
arrays).  A DXT5 block narrower than 4 texels is not compared: there Mesa's undefined
codes spill into the defined ones (its bytes differ from run to run)."""
import numpy as np
import pytest

from test_gl_errors import assert_same_drawing, assert_same_results, run_on_mesa, run_on_ours

DXT1, DXT1A, DXT3, DXT5 = 0x83F0, 0x83F1, 0x83F2, 0x83F3
LATC1, LATC2 = 0x8C70, 0x8C72
GENERIC = ("GL_COMPRESSED_RGB", "GL_COMPRESSED_RGBA", "GL_COMPRESSED_ALPHA", "GL_COMPRESSED_INTENSITY",
           "GL_COMPRESSED_LUMINANCE", "GL_COMPRESSED_LUMINANCE_ALPHA")
# (the formats whose blocks narrower than 4 texels Mesa leaves undefined: the module docstring)
_CHANNEL_CODED = (DXT5, "GL_COMPRESSED_RGBA", "GL_COMPRESSED_LUMINANCE", "GL_COMPRESSED_LUMINANCE_ALPHA")
_RNG = np.random.RandomState(11)


def _np(values, dtype="uint8"):
    return {"np": values, "dtype": dtype}


def _random(w, h):
    img = _RNG.randint(0, 256, (h, w, 4))
    img[..., 3] = np.where(_RNG.rand(h, w) < 0.3, _RNG.choice([0, 255], (h, w)), img[..., 3])
    return img.astype(np.uint8)


def _smooth(w, h):
    y, x = np.mgrid[0:h, 0:w]
    return np.stack([x * 255 // max(w - 1, 1), y * 255 // max(h - 1, 1), (x + y) * 127 // max(w + h - 2, 1),
                     255 - x * 200 // max(w - 1, 1)], -1).astype(np.uint8)


def _stored(fmt):
    return {"GL_COMPRESSED_RGB": DXT1, "GL_COMPRESSED_RGBA": DXT5, "GL_COMPRESSED_LUMINANCE": LATC1,
            "GL_COMPRESSED_LUMINANCE_ALPHA": LATC2}.get(fmt, fmt)


def _level(level=0, texels=True):
    return [["=glGetTexLevelParameteriv", "GL_TEXTURE_2D", level, p] for p in (
        "GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_INTERNAL_FORMAT", "GL_TEXTURE_COMPRESSED",
        "GL_TEXTURE_COMPRESSED_IMAGE_SIZE")] + [["?err"]] + (
        [["=glGetTexImage", "GL_TEXTURE_2D", level, "GL_RGBA", "GL_UNSIGNED_BYTE"]] if texels else [["?err"]])


def _bytes(fmt, w, h, level=0):
    """glGetCompressedTexImage into a ctypes array of the level's size, then its bytes."""
    if isinstance(_stored(fmt), str):
        return [["glGetCompressedTexImage", "GL_TEXTURE_2D", level, {"ct": "GLubyte", "v": [0] * 8}], ["?err"]]
    n = ((w + 3) // 4) * ((h + 3) // 4) * (8 if _stored(fmt) in (DXT1, DXT1A, LATC1) else 16)
    return [["glGetCompressedTexImage", "GL_TEXTURE_2D", level, {"ct": "GLubyte", "v": [0] * n}], ["?ct"],
            ["?err"]]


# name -> (ops, [(index of a ?ct record, format, width, height)])
PROGRAMS = {}


def _program(name, ops, cts=()):
    PROGRAMS[name] = (ops, list(cts))


for _fmt in (DXT1, DXT1A, DXT3, DXT5) + GENERIC:
    for _kind, _w, _h in (("random", 8, 8), ("smooth", 16, 12), ("random", 5, 7), ("smooth", 6, 3),
                          ("random", 8, 5), ("random", 1, 1)):
        if _fmt in _CHANNEL_CODED and _w % 4:
            continue            # (Mesa's bytes are undefined: the module docstring)
        _img = (_random if _kind == "random" else _smooth)(_w, _h)
        _ops = [["glBindTexture", "GL_TEXTURE_2D", 1],
                ["glTexImage2D", "GL_TEXTURE_2D", 0, _fmt, _w, _h, 0, "GL_RGBA", "GL_UNSIGNED_BYTE",
                 _np(_img.tolist())], ["?err"], *_level()]
        _program(f"teximage_{_fmt}_{_kind}_{_w}x{_h}", _ops + _bytes(_fmt, _w, _h),
                 [] if isinstance(_stored(_fmt), str) else [(len(_ops) + 1, _stored(_fmt), _w, _h)])

# an RGB source, a float one, and a luminance one (texstore converts them first)
_SMALL = _random(8, 4)
for _fmt in (DXT1, DXT5):
    _program(f"teximage_{_fmt}_sources", [
        ["glTexImage2D", "GL_TEXTURE_2D", 0, _fmt, 8, 4, 0, "GL_RGB", "GL_UNSIGNED_BYTE",
         _np(_SMALL[..., :3].tolist())], *_bytes(_fmt, 8, 4),
        ["glTexImage2D", "GL_TEXTURE_2D", 0, _fmt, 8, 4, 0, "GL_RGBA", "GL_FLOAT",
         _np((_SMALL / 255.0).tolist(), "float32")], *_bytes(_fmt, 8, 4),
        ["glTexImage2D", "GL_TEXTURE_2D", 0, _fmt, 8, 4, 0, "GL_LUMINANCE_ALPHA", "GL_UNSIGNED_BYTE",
         _np(_SMALL[..., :2].tolist())], *_bytes(_fmt, 8, 4), *_level()],
        [(2, _fmt, 8, 4), (6, _fmt, 8, 4), (10, _fmt, 8, 4)])

# sub-images: whole blocks, the right / top edge's partial ones, and the errors
_BASE, _SUB = _random(8, 6), _random(4, 4)
_SUB[..., 3] = 255
_sub_ops = [["glTexImage2D", "GL_TEXTURE_2D", 0, DXT5, 8, 6, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", _np(_BASE.tolist())]]
for _x, _y, _w, _h in ((4, 0, 4, 4), (2, 0, 4, 4), (0, 4, 3, 2), (4, 4, 4, 2), (5, 4, 3, 2), (0, 2, 4, 4),
                       (4, 4, 4, 4)):
    _sub_ops += [["glTexSubImage2D", "GL_TEXTURE_2D", 0, _x, _y, _w, _h, "GL_RGBA", "GL_UNSIGNED_BYTE",
                  _np(_SUB[:_h, :_w].tolist())], ["?err"]]
_program("tex_sub_image_dxt5", _sub_ops + [*_level(), *_bytes(DXT5, 8, 6)], [(len(_sub_ops) + 8, DXT5, 8, 6)])
_program("tex_sub_image_dxt1_of_compressed_data", [
    ["glCompressedTexImage2D", "GL_TEXTURE_2D", 0, DXT1, 8, 8, 0, _np(_RNG.randint(0, 256, 32).tolist())],
    ["glTexSubImage2D", "GL_TEXTURE_2D", 0, 4, 4, 4, 4, "GL_RGBA", "GL_UNSIGNED_BYTE", _np(_SUB.tolist())],
    ["?err"], *_bytes(DXT1, 8, 8), *_level()], [(4, DXT1, 8, 8)])

# copies from the framebuffer (an 8x8 image drawn at the origin of the 12x12 window)
_FB = _random(8, 8)
_copy_ops = [["glDrawPixels", 8, 8, "GL_RGBA", "GL_UNSIGNED_BYTE", _np(_FB.tolist())]]
_copy_cts = []
for _fmt in (DXT1, DXT1A, DXT3, DXT5, "GL_COMPRESSED_RGB", "GL_COMPRESSED_RGBA", "GL_COMPRESSED_ALPHA"):
    _copy_ops += [["glCopyTexImage2D", "GL_TEXTURE_2D", 0, _fmt, 1, 2, 8, 4, 0], ["?err"], *_level()]
    if not _fmt == "GL_COMPRESSED_ALPHA":
        _copy_cts.append((len(_copy_ops) + 1, _stored(_fmt), 8, 4))
    _copy_ops += _bytes(_fmt, 8, 4)
_copy_ops += [["glCopyTexSubImage2D", "GL_TEXTURE_2D", 0, 4, 0, 0, 0, 4, 4], ["?err"],
              ["glCopyTexSubImage2D", "GL_TEXTURE_2D", 0, 2, 0, 0, 0, 4, 4], ["?err"],
              ["glCopyTexImage2D", "GL_TEXTURE_1D", 0, DXT1, 0, 0, 8, 0], ["?err"]]
_program("copy_tex_image", _copy_ops, _copy_cts)

# mipmaps: GL_GENERATE_MIPMAP (Mesa's software path) and gluBuild2DMipmaps
_MIP = _random(16, 8)
for _fmt in (DXT1, "GL_COMPRESSED_RGB", DXT3):
    _ops = [["glTexParameteri", "GL_TEXTURE_2D", "GL_GENERATE_MIPMAP", 1],
            ["glTexImage2D", "GL_TEXTURE_2D", 0, _fmt, 16, 8, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", _np(_MIP.tolist())]]
    _cts = []
    for _l, (_w, _h) in enumerate(((16, 8), (8, 4), (4, 2), (2, 1), (1, 1))):
        _ops += _level(_l)
        _cts.append((len(_ops) + 1, _stored(_fmt), _w, _h))
        _ops += _bytes(_fmt, _w, _h, _l)
    _program(f"generate_mipmap_{_fmt}", _ops, _cts)
_ops = [["glTexParameteri", "GL_TEXTURE_2D", "GL_GENERATE_MIPMAP", 1],
        ["glTexImage2D", "GL_TEXTURE_2D", 0, DXT1A, 13, 10, 0, "GL_RGBA", "GL_UNSIGNED_BYTE",
         _np(_random(13, 10).tolist())]]
_cts = []
for _l, (_w, _h) in enumerate(((13, 10), (6, 5), (3, 2), (1, 1))):     # (odd sides: the last texel left out)
    _ops += _level(_l)
    _cts.append((len(_ops) + 1, DXT1A, _w, _h))
    _ops += _bytes(DXT1A, _w, _h, _l)
_program("generate_mipmap_odd_sizes", _ops, _cts)
_ops = [["gluBuild2DMipmaps", "GL_TEXTURE_2D", "GL_COMPRESSED_RGB", 12, 6, "GL_RGBA", "GL_UNSIGNED_BYTE",
         _np(_random(12, 6).tolist())], ["?err"]]
_cts = []
for _l, (_w, _h) in enumerate(((16, 8), (8, 4), (4, 2), (2, 1), (1, 1))):    # (libGLU scales 12x6 to 16x8)
    _ops += _level(_l)
    _cts.append((len(_ops) + 1, DXT1, _w, _h))
    _ops += _bytes("GL_COMPRESSED_RGB", _w, _h, _l)
_program("glu_build_2d_mipmaps", _ops, _cts)

# glGetTexImage of a level Mesa keeps outside the object's storage decodes in software
# (api/texture.py _store_level): levels given one by one, with and without a draw
_SIZES = ((16, 8), (8, 4), (4, 2), (2, 1), (1, 1))
for _name, _levels, _params, _drawn in (("0", (0,), (), False), ("01", (0, 1), (), False),
                                       ("01_nearest", (0, 1), (("GL_TEXTURE_MIN_FILTER", "GL_NEAREST"),), False),
                                       ("10", (1, 0), (), False), ("01_max1", (0, 1), (("GL_TEXTURE_MAX_LEVEL", 1),), False),
                                       ("02_drawn", (0, 2), (), True), ("all_drawn", (0, 1, 2, 3, 4), (), True),
                                       ("0_latc1_01", (0, 1), (), False)):
    _f = LATC1 if "latc" in _name else DXT1
    _ops = [["glTexParameteri", "GL_TEXTURE_2D", p, v] for p, v in _params]
    for _l in _levels:
        _ops.append(["glTexImage2D", "GL_TEXTURE_2D", _l, _f, *_SIZES[_l], 0, "GL_RGBA", "GL_UNSIGNED_BYTE",
                     _np(_random(*_SIZES[_l]).tolist())])
    if _drawn:
        _ops += [["glEnable", "GL_TEXTURE_2D"], ["glBegin", "GL_TRIANGLES"], ["glVertex2f", 0, 0], ["glVertex2f", 1, 0],
                 ["glVertex2f", 0, 1], ["glEnd"], ["glDisable", "GL_TEXTURE_2D"]]
    _program(f"readback_{_name}", _ops + [["=glGetTexImage", "GL_TEXTURE_2D", _l, "GL_RGBA", "GL_UNSIGNED_BYTE"]
                                          for _l in _levels] + [["?err"]])

# errors
_program("errors", [
    *[x for call in (
        ["glTexImage1D", "GL_TEXTURE_1D", 0, DXT1, 4, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", _np([9] * 16)],
        ["glTexImage1D", "GL_TEXTURE_1D", 0, "GL_COMPRESSED_RGB", 4, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", _np([9] * 16)],
        ["glTexImage2D", "GL_TEXTURE_2D", 0, DXT1, 4, 4, 1, "GL_RGBA", "GL_UNSIGNED_BYTE", _np([9] * 144)],
        ["glTexImage2D", "GL_TEXTURE_2D", 0, DXT3, 4, 4, 0, "GL_RGBA", "GL_BITMAP", _np([9] * 64)],
        ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_COMPRESSED_RGB", 4, 4, 1, "GL_RGBA", "GL_UNSIGNED_BYTE",
         _np([9] * 144)],
        ["glTexImage3D", "GL_TEXTURE_3D", 0, DXT1, 4, 4, 4, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", _np([9] * 256)],
        ["glTexImage2D", "GL_PROXY_TEXTURE_2D", 0, "GL_COMPRESSED_RGBA", 4, 4, 0, "GL_RGBA", "GL_UNSIGNED_BYTE",
         None]) for x in (call, ["?err"])],
    *[["=glGetTexLevelParameteriv", "GL_PROXY_TEXTURE_2D", 0, p] for p in (
        "GL_TEXTURE_WIDTH", "GL_TEXTURE_COMPRESSED", "GL_TEXTURE_INTERNAL_FORMAT")], ["?err"],
    ["glGetTexLevelParameteriv", "GL_PROXY_TEXTURE_2D", 0, "GL_TEXTURE_COMPRESSED_IMAGE_SIZE"], ["?err"],
    ["glTexImage1D", "GL_TEXTURE_1D", 0, "GL_COMPRESSED_RGBA", 2, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", _np([9, 8, 7, 6] * 2)],
    *[["=glGetTexLevelParameteriv", "GL_TEXTURE_1D", 0, p] for p in (
        "GL_TEXTURE_WIDTH", "GL_TEXTURE_COMPRESSED", "GL_TEXTURE_INTERNAL_FORMAT")], ["?err"],
    ["=glGetTexImage", "GL_TEXTURE_1D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE"],
    ["glBindTexture", "GL_TEXTURE_CUBE_MAP", 2],
    ["glTexImage2D", "GL_TEXTURE_CUBE_MAP_POSITIVE_Y", 0, DXT1, 4, 4, 0, "GL_RGBA", "GL_UNSIGNED_BYTE",
     _np(_random(4, 4).tolist())], ["?err"],
    ["=glGetTexLevelParameteriv", "GL_TEXTURE_CUBE_MAP_POSITIVE_Y", 0, "GL_TEXTURE_COMPRESSED"], ["?err"]])

# no data, an empty image, a display list, glGenerateMipmap, a copy clipped by the window
_program("edges", [
    ["glTexImage2D", "GL_TEXTURE_2D", 0, DXT5, 8, 4, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", None], ["?err"],
    *_level(), *_bytes(DXT5, 8, 4),
    ["glTexImage2D", "GL_TEXTURE_2D", 0, DXT1, 0, 0, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", None], ["?err"], *_level(),
    ["glNewList", 1, "GL_COMPILE"],
    ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_COMPRESSED_RGBA", 8, 8, 0, "GL_RGBA", "GL_UNSIGNED_BYTE",
     _np(_random(8, 8).tolist())], ["glEndList"], ["glCallList", 1], ["?err"], *_level(), *_bytes(DXT5, 8, 8),
    ["glGenerateMipmap", "GL_TEXTURE_2D"], ["?err"], *_level(1), *_bytes(DXT5, 4, 4, 1),
    ["glDrawPixels", 8, 8, "GL_RGBA", "GL_UNSIGNED_BYTE", _np(_random(8, 8).tolist())],
    ["glCopyTexImage2D", "GL_TEXTURE_2D", 0, DXT1, 8, 8, 8, 8, 0], ["?err"], *_level(), *_bytes(DXT1, 8, 8),
    ["glCopyTexImage2D", "GL_TEXTURE_2D", 0, DXT1, -2, -1, 8, 8, 0], ["?err"], *_bytes(DXT1, 8, 8)])
PROGRAMS["edges"][1].extend(zip([i for i, op in enumerate(PROGRAMS["edges"][0]) if op == ["?ct"]],
                                (DXT5, DXT5, DXT5, DXT1, DXT1), (8, 8, 4, 8, 8), (4, 8, 4, 8, 8)))

# the formats listed, and some Mesa takes that pyfixedgl does not (ETC1 is a GLES one: not here)
_program("formats", [["=glGetIntegerv", "GL_NUM_COMPRESSED_TEXTURE_FORMATS"], ["?err"],
                     ["=glGetIntegerv", "GL_COMPRESSED_TEXTURE_FORMATS"], ["?err"],
                     ["glCompressedTexImage2D", "GL_TEXTURE_2D", 0, 0x8D64, 4, 4, 0, _np([7] * 8)], ["?err"],
                     ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_COMPRESSED_RGB8_ETC2", 4, 4, 0, "GL_RGBA",
                      "GL_UNSIGNED_BYTE", _np([7] * 64)], ["?err"]])

# drawn: a 12x12 window, an orthographic projection, a textured quad over it
_DRAW_SIZE = (12, 12)
_DRAW_PREFIX = [["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glOrtho", 0, 12, 0, 12, -1, 1],
                ["glMatrixMode", "GL_MODELVIEW"], ["glClearColor", 0.1, 0.2, 0.3, 1.0],
                ["glClear", "GL_COLOR_BUFFER_BIT"]]


def _quad(x1, y1):
    return [["glBegin", "GL_QUADS"], ["glTexCoord2f", 0, 0], ["glVertex2f", 0, 0], ["glTexCoord2f", 1, 0],
            ["glVertex2f", x1, 0], ["glTexCoord2f", 1, 1], ["glVertex2f", x1, y1], ["glTexCoord2f", 0, 1],
            ["glVertex2f", 0, y1], ["glEnd"]]


def _draw(setup, filt, size=(12, 12), mip_filter=None):
    return [*setup, ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", mip_filter or filt],
            ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER", filt],
            ["glEnable", "GL_TEXTURE_2D"], ["glEnable", "GL_BLEND"],
            ["glBlendFunc", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"], *_quad(*size)]


_TEX = _random(8, 8)
DRAWINGS = {
    **{f"draw_{fmt}_{filt[3:].lower()}": _draw(
        [["glTexImage2D", "GL_TEXTURE_2D", 0, fmt, 8, 8, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", _np(_TEX.tolist())]], filt)
       for fmt in (DXT1A, DXT5, "GL_COMPRESSED_RGB", "GL_COMPRESSED_INTENSITY", "GL_COMPRESSED_LUMINANCE_ALPHA")
       for filt in ("GL_NEAREST", "GL_LINEAR")},
    "draw_generated_mipmaps": _draw(
        [["glTexParameteri", "GL_TEXTURE_2D", "GL_GENERATE_MIPMAP", 1],
         ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_COMPRESSED_RGB", 16, 8, 0, "GL_RGBA", "GL_UNSIGNED_BYTE",
          _np(_MIP.tolist())]], "GL_LINEAR", (5, 3), "GL_LINEAR_MIPMAP_LINEAR"),
}


# -- glCompressedTexImage2D of the other formats Mesa lists: ETC2 / EAC (decoded at upload)
def _block_w(fmt):
    return 8 if fmt in (0x86B0, 0x86B1) else 4


# FXT1 (8x4 blocks), LATC1 / LATC2, then ETC2 / EAC
GIVEN_FORMATS = {0x86B0: 16, 0x86B1: 16, LATC1: 8, LATC2: 16}
ETC2_FORMATS = {"GL_COMPRESSED_RGB8_ETC2": 8, "GL_COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2": 8,
                "GL_COMPRESSED_RGBA8_ETC2_EAC": 16, "GL_COMPRESSED_R11_EAC": 8, "GL_COMPRESSED_RG11_EAC": 16,
                "GL_COMPRESSED_SIGNED_R11_EAC": 8, "GL_COMPRESSED_SIGNED_RG11_EAC": 16}


def _given(fmt, w, h, size):
    n = ((w + _block_w(fmt) - 1) // _block_w(fmt)) * ((h + 3) // 4) * size
    return ["glCompressedTexImage2D", "GL_TEXTURE_2D", 0, fmt, w, h, 0, _np(_RNG.randint(0, 256, n).tolist())]


GIVEN_FORMATS.update(ETC2_FORMATS)
for _fmt, _size in GIVEN_FORMATS.items():
    _name = _fmt[14:].lower() if isinstance(_fmt, str) else hex(_fmt)
    for _w, _h in ((16, 16), (6, 5)):
        _n = ((_w + _block_w(_fmt) - 1) // _block_w(_fmt)) * ((_h + 3) // 4) * _size
        PROGRAMS[f"compressed_{_name}_{_w}x{_h}"] = ([
            _given(_fmt, _w, _h, _size), ["?err"], *_level(),
            ["glGetCompressedTexImage", "GL_TEXTURE_2D", 0, {"ct": "GLubyte", "v": [0] * _n}], ["?ct"], ["?err"]], [])
    DRAWINGS[f"draw_{_name}"] = _draw([_given(_fmt, 8, 8, _size)], "GL_NEAREST")
    if "SIGNED" not in str(_fmt):
        # (not the signed ones: their negative values filter into the positive ones on
        # Mesa, pyfixedgl keeps them as 0 -- up to 104 LSB apart, api/compressed.py)
        DRAWINGS[f"draw_{_name}_linear"] = _draw([_given(_fmt, 8, 8, _size)], "GL_LINEAR")
# (R11 / RG11 are 16-bit channels on Mesa, 8-bit texels here: filtered, within 1 LSB)
_LSB = {"draw_r11_eac_linear": 1, "draw_rg11_eac_linear": 1}


def _masked(value, fmt, w, h):
    """The bytes of a ?ct record with the bits of texels outside the image cleared."""
    size = 8 if fmt in (DXT1, DXT1A, LATC1) else 16
    bw, bh = (w + 3) // 4, (h + 3) // 4
    data = np.array(value, np.uint8).reshape(bh, bw, size).copy()
    for by in range(bh):
        for bx in range(bw):
            inside = [bx * 4 + k % 4 < w and by * 4 + k // 4 < h for k in range(16)]
            codes = sum(7 << (3 * k) for k in range(16) if inside[k])
            codes = np.array([(codes >> (8 * k)) & 0xFF for k in range(6)], np.uint8)
            if fmt in (LATC1, LATC2):
                data[by, bx, 2:8] &= codes
                data[by, bx, 10:16] &= codes if fmt == LATC2 else 255
                continue
            colour = sum(3 << (2 * k) for k in range(16) if inside[k])
            data[by, bx, -4:] &= np.array([(colour >> (8 * k)) & 0xFF for k in range(4)], np.uint8)
            if fmt == DXT3:
                alpha = sum(15 << (4 * k) for k in range(16) if inside[k])
                data[by, bx, :8] &= np.array([(alpha >> (8 * k)) & 0xFF for k in range(8)], np.uint8)
            if fmt == DXT5:
                alpha = sum(7 << (3 * k) for k in range(16) if inside[k])
                data[by, bx, 2:8] &= np.array([(alpha >> (8 * k)) & 0xFF for k in range(6)], np.uint8)
    return data.reshape(-1).tolist()


@pytest.fixture(scope="module")
def results():
    names = list(PROGRAMS)
    progs = [{"size": list(_DRAW_SIZE), "ops": PROGRAMS[n][0]} for n in names]
    drawn = [{"size": list(_DRAW_SIZE), "ops": _DRAW_PREFIX + ops + [["?err"], ["?pixels"]]} for ops in DRAWINGS.values()]
    mesa = run_on_mesa(progs + drawn)
    ours = run_on_ours(progs + drawn)
    return (dict(zip(names, zip(mesa, ours))), dict(zip(DRAWINGS, zip(mesa[len(names):], ours[len(names):]))))


@pytest.mark.parametrize("name", list(PROGRAMS))
def test_program_matches_mesa(results, name):
    mesa, ours = (list(r) for r in results[0][name])
    for index, fmt, w, h in PROGRAMS[name][1]:
        for records in (mesa, ours):
            assert records[index]["type"] == "bytes", (name, index, records[index])
            records[index] = dict(records[index], value=_masked(records[index]["value"], fmt, w, h))
    assert_same_results(mesa, ours, name, bool_is_int=True)


@pytest.mark.parametrize("name", list(DRAWINGS))
def test_drawing_matches_mesa(results, name):
    mesa, ours = results[1][name]
    assert_same_drawing(mesa, ours, _DRAW_SIZE, name, lsb=_LSB.get(name, 0))
