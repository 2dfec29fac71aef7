"""GLU's image functions against the real libGLU 9.0 on Mesa (in the Mesa subprocess of
the call programs, PyOpenGL's GLU *is* libGLU over OSMesa): gluScaleImage's output
buffer byte for byte, and every level gluBuild1DMipmaps* / gluBuild2DMipmaps* load,
read back with glGetTexImage, for every type libGLU takes (plain, packed, GL_BITMAP),
odd and power-of-two sizes, default and non-default pixel-store state; return codes
and GL errors too.  Also glTexImage2D's packed types and GL_BGR / GL_BGRA (which the
builders pass on), all on one Mesa subprocess for the file."""
import numpy as np
import pytest

from test_gl_errors import run_on_mesa, run_on_ours

PLAIN = {"GL_UNSIGNED_BYTE": "uint8", "GL_BYTE": "int8", "GL_UNSIGNED_SHORT": "uint16", "GL_SHORT": "int16",
         "GL_UNSIGNED_INT": "uint32", "GL_INT": "int32", "GL_FLOAT": "float32"}
# packed type: (bytes, components)
PACKED = {"GL_UNSIGNED_BYTE_3_3_2": (1, 3), "GL_UNSIGNED_BYTE_2_3_3_REV": (1, 3),
          "GL_UNSIGNED_SHORT_5_6_5": (2, 3), "GL_UNSIGNED_SHORT_5_6_5_REV": (2, 3),
          "GL_UNSIGNED_SHORT_4_4_4_4": (2, 4), "GL_UNSIGNED_SHORT_4_4_4_4_REV": (2, 4),
          "GL_UNSIGNED_SHORT_5_5_5_1": (2, 4), "GL_UNSIGNED_SHORT_1_5_5_5_REV": (2, 4),
          "GL_UNSIGNED_INT_8_8_8_8": (4, 4), "GL_UNSIGNED_INT_8_8_8_8_REV": (4, 4),
          "GL_UNSIGNED_INT_10_10_10_2": (4, 4), "GL_UNSIGNED_INT_2_10_10_10_REV": (4, 4)}
NCOMP = {"GL_RGB": 3, "GL_BGR": 3, "GL_RGBA": 4, "GL_BGRA": 4, "GL_LUMINANCE": 1, "GL_LUMINANCE_ALPHA": 2,
         "GL_ALPHA": 1, "GL_RED": 1, "GL_COLOR_INDEX": 1}
GLU_INVALID_ENUM, GLU_INVALID_VALUE, GLU_INVALID_OPERATION = 100900, 100901, 100904
_rng = np.random.default_rng(20261217)


def _bytes(n):
    return _rng.integers(0, 256, n).tolist()


def _floats(n):
    """Float images in [0, 1] (libGLU's float -> ushort conversion of others is undefined C)."""
    return np.frombuffer(_rng.random(n).astype(np.float32).tobytes(), np.uint8).tolist()


def _ct(data):
    return {"ct": "GLubyte", "v": data}


def _data(type, nbytes):
    return _floats(nbytes // 4 + 1)[:nbytes] if type == "GL_FLOAT" else _bytes(nbytes)


def _store(prefix, alignment=4, row_length=0, skip_rows=0, skip_pixels=0, swap=0, lsb=0):
    return [["glPixelStorei", f"GL_{prefix}_{p}", v] for p, v in (
        ("ALIGNMENT", alignment), ("ROW_LENGTH", row_length), ("SKIP_ROWS", skip_rows),
        ("SKIP_PIXELS", skip_pixels), ("SWAP_BYTES", swap), ("LSB_FIRST", lsb))]


STORES = {
    "default": ([], []),
    "unpack_rows_skips": (_store("UNPACK", 8, 11, 2, 3), []),
    "pack_rows_skips": ([], _store("PACK", 2, 9, 1, 2)),
    "both_swapped": (_store("UNPACK", 1, 0, 1, 1, swap=1, lsb=1), _store("PACK", 8, 10, 0, 3, swap=1, lsb=1)),
}
BUFFER = 4096       # bytes of every input and output buffer (more than any layout here needs)


# --------------------------------------------------------------------------- gluScaleImage
def _scale(fmt, tin, size_in, tout, size_out, store="default"):
    unpack, pack = STORES[store]
    return {"size": [4, 4], "ops": unpack + pack + [
        ["=gluScaleImage", fmt, *size_in, tin, _ct(_data(tin, BUFFER)), *size_out, tout, _ct([0xA5] * BUFFER)],
        ["?ct"], ["?err"]]}


SIZES = [((5, 3), (7, 4)), ((8, 6), (4, 3)), ((9, 7), (3, 5)), ((4, 4), (8, 8)), ((6, 1), (3, 2)), ((3, 5), (6, 5))]
SCALE = {}
for _i, _t in enumerate(list(PLAIN) + ["GL_BITMAP"]):
    for _fmt in ("GL_RGB", "GL_LUMINANCE_ALPHA", "GL_RGBA", "GL_COLOR_INDEX"):
        _si, _so = SIZES[_i % len(SIZES)]
        _out = list(PLAIN)[(_i + 3) % len(PLAIN)]
        SCALE[f"{_t}_{_fmt}_to_{_out}"] = _scale(_fmt, _t, _si, _out, _so)
        SCALE[f"{_out}_{_fmt}_from_{_t}"] = _scale(_fmt, _out, _so, _t, _si)
for _i, (_t, (_n, _c)) in enumerate(PACKED.items()):
    _fmt = "GL_RGB" if _c == 3 else ("GL_RGBA", "GL_BGRA")[_i % 2]
    _si, _so = SIZES[_i % len(SIZES)]
    SCALE[f"{_t}_to_ubyte"] = _scale(_fmt, _t, _si, "GL_UNSIGNED_BYTE", _so)
    SCALE[f"ushort_to_{_t}"] = _scale(_fmt, "GL_UNSIGNED_SHORT", _si, _t, _so)
    SCALE[f"{_t}_to_itself"] = _scale(_fmt, _t, _so, _t, _si, "both_swapped")
for _store_name in STORES:
    for _t in ("GL_UNSIGNED_BYTE", "GL_SHORT", "GL_FLOAT", "GL_BITMAP", "GL_UNSIGNED_SHORT_5_6_5"):
        _fmt = "GL_RGB"
        SCALE[f"{_store_name}_{_t}"] = _scale(_fmt, _t, (7, 5), _t, (10, 3), _store_name)
# return codes, and the buffer untouched
SCALE_CODES = {
    "zero_size": _scale("GL_RGB", "GL_UNSIGNED_BYTE", (0, 3), "GL_UNSIGNED_BYTE", (4, 4)),
    "zero_out": _scale("GL_RGB", "GL_UNSIGNED_BYTE", (3, 3), "GL_UNSIGNED_BYTE", (4, 0)),
    "negative": _scale("GL_RGB", "GL_UNSIGNED_BYTE", (3, -3), "GL_UNSIGNED_BYTE", (4, 4)),
    "negative_and_bad_enum": _scale(0x1234, "GL_UNSIGNED_BYTE", (3, 3), "GL_UNSIGNED_BYTE", (-4, 4)),
    "bad_format": _scale(0x1234, "GL_UNSIGNED_BYTE", (3, 3), "GL_UNSIGNED_BYTE", (4, 4)),
    "bad_type_in": _scale("GL_RGB", 0x1234, (3, 3), "GL_UNSIGNED_BYTE", (4, 4)),
    "bad_type_out": _scale("GL_RGB", "GL_UNSIGNED_BYTE", (3, 3), "GL_DOUBLE", (4, 4)),
    "packed_wrong_format_in": _scale("GL_RGBA", "GL_UNSIGNED_SHORT_5_6_5", (3, 3), "GL_UNSIGNED_BYTE", (4, 4)),
    "packed_wrong_format_out": _scale("GL_RGB", "GL_UNSIGNED_BYTE", (3, 3), "GL_UNSIGNED_INT_8_8_8_8", (4, 4)),
    "stencil_is_legal": _scale("GL_STENCIL_INDEX", "GL_UNSIGNED_BYTE", (3, 3), "GL_UNSIGNED_SHORT", (4, 4)),
}


# --------------------------------------------------------------------------- mipmap builders
def _levels(target, n):
    return [["=glGetTexImage", target, k, "GL_RGBA", "GL_UNSIGNED_BYTE"] for k in range(n)] + [["?err"]] + [
        ["=glGetTexLevelParameteriv", target, k, p] for k in range(n + 1)
        for p in ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT")]


def _after():
    """The pixel-store state the builders must leave as they found it."""
    return [["=glGetIntegerv", f"GL_{d}_{p}"] for d in ("UNPACK", "PACK")
            for p in ("ALIGNMENT", "ROW_LENGTH", "SKIP_ROWS", "SKIP_PIXELS", "SWAP_BYTES", "LSB_FIRST")]


def _build(call, store="default"):
    target = call[1]
    one_d = target == "GL_TEXTURE_1D"
    ops = [["glBindTexture", target, 3]] + STORES[store][0] + [call, ["?err"]]
    return {"size": [4, 4], "ops": ops + _levels(target, 7 if one_d else 6) + _after()}


def _mip1d(fmt, type, width, store="default", levels=None, internal="GL_RGBA"):
    data = _ct(_data(type, BUFFER))
    if levels is None:
        return _build(["=gluBuild1DMipmaps", "GL_TEXTURE_1D", internal, width, fmt, type, data], store)
    return _build(["=gluBuild1DMipmapLevels", "GL_TEXTURE_1D", internal, width, fmt, type, *levels, data], store)


def _mip2d(fmt, type, w, h, store="default", levels=None, internal="GL_RGBA"):
    data = _ct(_data(type, BUFFER))
    if levels is None:
        return _build(["=gluBuild2DMipmaps", "GL_TEXTURE_2D", internal, w, h, fmt, type, data], store)
    return _build(["=gluBuild2DMipmapLevels", "GL_TEXTURE_2D", internal, w, h, fmt, type, *levels, data], store)


BUILD = {}
for _i, _t in enumerate(PLAIN):
    _fmt = ("GL_RGB", "GL_RGBA", "GL_LUMINANCE_ALPHA", "GL_BGR", "GL_LUMINANCE", "GL_BGRA", "GL_ALPHA")[_i]
    BUILD[f"1d_{_t}_odd"] = _mip1d(_fmt, _t, 13)
    BUILD[f"1d_{_t}_pot"] = _mip1d(_fmt, _t, 16, "unpack_rows_skips")
    BUILD[f"1d_{_t}_levels"] = _mip1d(_fmt, _t, 8, levels=(1, 2, 3))
    BUILD[f"2d_{_t}_odd"] = _mip2d(_fmt, _t, 7, 5)
    BUILD[f"2d_{_t}_wide"] = _mip2d(_fmt, _t, 12, 3, "both_swapped")
    BUILD[f"2d_{_t}_pot"] = _mip2d(_fmt, _t, 8, 4, "unpack_rows_skips")
    BUILD[f"2d_{_t}_double"] = _mip2d(_fmt, _t, 16, 2, "both_swapped")        # scale_internal's halving
    BUILD[f"2d_{_t}_levels"] = _mip2d(_fmt, _t, 4, 8, levels=(1, 2, 3))
for _i, (_t, (_n, _c)) in enumerate(PACKED.items()):
    _fmt = "GL_RGB" if _c == 3 else ("GL_RGBA", "GL_BGRA")[_i % 2]
    BUILD[f"2d_{_t}_odd"] = _mip2d(_fmt, _t, 7, 5)
    BUILD[f"2d_{_t}_pot_swapped"] = _mip2d(_fmt, _t, 4, 8, "both_swapped")
    BUILD[f"2d_{_t}_wide"] = _mip2d(_fmt, _t, 24, 5, "unpack_rows_skips")
    BUILD[f"1d_{_t}_pot"] = _mip1d(_fmt, _t, 1)       # (wider: libGLU scales a packed 1D image's shorts
    # as one component each, leaving malloc's bytes in its next levels)
for _fmt in ("GL_RGB", "GL_LUMINANCE_ALPHA"):
    BUILD[f"2d_bitmap_{_fmt}"] = _mip2d(_fmt, "GL_BITMAP", 11, 6, "both_swapped")
    BUILD[f"2d_bitmap_{_fmt}_levels"] = _mip2d(_fmt, "GL_BITMAP", 4, 4, levels=(1, 1, 2))   # (ignored)
BUILD_CODES = {
    "1d_bad_format": _mip1d(0x1234, "GL_UNSIGNED_BYTE", 4),
    "1d_stencil": _mip1d("GL_STENCIL_INDEX", "GL_UNSIGNED_BYTE", 4),
    "1d_bad_type": _mip1d("GL_RGB", 0x1234, 4),
    "1d_packed_mismatch": _mip1d("GL_RGBA", "GL_UNSIGNED_SHORT_5_6_5", 4),
    "1d_zero": _mip1d("GL_RGB", "GL_UNSIGNED_BYTE", 0),
    "1d_levels_npot": _mip1d("GL_RGB", "GL_UNSIGNED_BYTE", 6, levels=(0, 0, 0)),
    "1d_levels_base_below_user": _mip1d("GL_RGB", "GL_UNSIGNED_BYTE", 8, levels=(2, 1, 3)),
    "1d_levels_max_too_high": _mip1d("GL_RGB", "GL_UNSIGNED_BYTE", 8, levels=(0, 0, 4)),
    "1d_bad_internal": _mip1d("GL_RGB", "GL_UNSIGNED_BYTE", 8, internal=0x1234),
    "2d_packed_mismatch": _mip2d("GL_BGR", "GL_UNSIGNED_BYTE_3_3_2", 4, 4),
    "2d_levels_negative_base": _mip2d("GL_RGB", "GL_UNSIGNED_BYTE", 4, 4, levels=(0, -1, 1)),
    "2d_levels_max_below_base": _mip2d("GL_RGB", "GL_UNSIGNED_BYTE", 4, 4, levels=(0, 2, 1)),
    "2d_bad_internal": _mip2d("GL_RGB", "GL_UNSIGNED_BYTE", 5, 4, internal=0x1234),
}

# glTexImage2D of packed types and BGR(A) (what the builders hand on), their format errors
TEX = {}
for _t, (_n, _c) in PACKED.items():
    for _fmt in (["GL_RGB"] if _c == 3 else ["GL_RGBA", "GL_BGRA"]):
        TEX[f"{_t}_{_fmt}"] = {"size": [4, 4], "ops": [
            ["glBindTexture", "GL_TEXTURE_2D", 3], *_store("UNPACK", 2, 0, 0, 0, swap=1),
            ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 64, 32, 0, _fmt, _t, _ct(_bytes(64 * 32 * _n))],
            ["?err"], ["=glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE"]]}
    _wrong = "GL_LUMINANCE" if _c == 3 else "GL_RGB"
    TEX[f"{_t}_wrong_format"] = {"size": [4, 4], "ops": [
        ["glBindTexture", "GL_TEXTURE_2D", 3],
        ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 2, 2, 0, _wrong, _t, _ct(_bytes(64))], ["?err"],
        ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 2, 2, 0, "GL_BGRA", "GL_UNSIGNED_BYTE", _ct(_bytes(64))],
        ["glTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 1, 1, _wrong, _t, _ct(_bytes(64))], ["?err"],
        ["=glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE"]]}
for _fmt, _t in (("GL_BGR", "GL_UNSIGNED_BYTE"), ("GL_BGRA", "GL_SHORT"), ("GL_BGR", "GL_FLOAT")):
    TEX[f"{_fmt}_{_t}"] = {"size": [4, 4], "ops": [
        ["glBindTexture", "GL_TEXTURE_2D", 3],
        ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 5, 3, 0, _fmt, _t, _ct(_data(_t, 400))], ["?err"],
        ["glTexSubImage2D", "GL_TEXTURE_2D", 0, 1, 1, 2, 2, _fmt, _t, _ct(_data(_t, 400))], ["?err"],
        ["=glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE"]]}

GROUPS = {"scale": SCALE, "scale_codes": SCALE_CODES, "build": BUILD, "build_codes": BUILD_CODES, "tex": TEX}
ALL = [(g, n) for g, d in GROUPS.items() for n in d]


@pytest.fixture(scope="module")
def both():
    programs = [GROUPS[g][n] for g, n in ALL]
    mesa, ours = run_on_mesa(programs), run_on_ours(programs)
    return {k: (m, o) for k, m, o in zip(ALL, mesa, ours)}


# libGLU loads the first level it computes tightly packed under the caller's
# GL_UNPACK_ALIGNMENT (RGB rows of 6 and 12 bytes here, alignment 4 and 8), so GL reads
# its last row partly past the buffer, from the heap: (record, texels a row) of that
# level, whose last row is not compared
ALIGNMENT_QUIRK = {"2d_GL_UNSIGNED_BYTE_levels": (5, 2), "2d_GL_UNSIGNED_BYTE_pot": (10, 4)}


def _compare(both, group, name):
    mesa, ours = both[(group, name)]
    assert not [r for r in ours if "exc" in r], [r for r in ours if "exc" in r]
    assert len(mesa) == len(ours)
    if name in ALIGNMENT_QUIRK:
        k, row = ALIGNMENT_QUIRK[name]
        mesa, ours = [dict(r) for r in mesa], [dict(r) for r in ours]
        mesa[k]["value"], ours[k]["value"] = mesa[k]["value"][:-4 * row], ours[k]["value"][:-4 * row]
    for i, (m, o) in enumerate(zip(mesa, ours)):
        if m != o and isinstance(m.get("value"), list) and isinstance(o.get("value"), list):
            diff = [(j, a, b) for j, (a, b) in enumerate(zip(m["value"], o["value"])) if a != b]
            raise AssertionError(f"{name} record {i}: {len(diff)} bytes differ (index, Mesa, ours): {diff[:8]}")
        assert m == o, (name, i, m, o)
    return mesa


@pytest.mark.parametrize("name", list(SCALE))
def test_scale_image_bytes_match_libglu(both, name):
    """Every byte of the output buffer (written image, row padding and skipped bytes
    left as they were) and the return code are libGLU's."""
    mesa = _compare(both, "scale", name)
    assert mesa[-3]["value"] == [0.0]
    assert any(b != 0xA5 for b in mesa[-2]["value"])      # (the image was written)


@pytest.mark.parametrize("name", list(SCALE_CODES))
def test_scale_image_return_codes(both, name):
    mesa = _compare(both, "scale_codes", name)
    codes = {"zero_size": 0, "zero_out": 0, "negative": GLU_INVALID_VALUE, "negative_and_bad_enum": GLU_INVALID_VALUE,
             "bad_format": GLU_INVALID_ENUM, "bad_type_in": GLU_INVALID_ENUM, "bad_type_out": GLU_INVALID_ENUM,
             "packed_wrong_format_in": GLU_INVALID_OPERATION, "packed_wrong_format_out": GLU_INVALID_OPERATION,
             "stencil_is_legal": 0}
    assert mesa[-3]["value"] == [float(codes[name])]


@pytest.mark.parametrize("name", list(BUILD))
def test_mipmap_levels_match_libglu(both, name):
    """The return code, GL errors, every level's texels and sizes, and the pixel-store
    state afterwards are libGLU's on Mesa."""
    mesa = _compare(both, "build", name)
    assert any(isinstance(r.get("value"), list) and len(r["value"]) > 0 for r in mesa)


@pytest.mark.parametrize("name", list(BUILD_CODES))
def test_mipmap_return_codes_and_errors(both, name):
    _compare(both, "build_codes", name)


@pytest.mark.parametrize("name", list(TEX))
def test_tex_image_packed_and_bgr(both, name):
    """Packed pixels (Mesa's _mesa_unorm_to_unorm: 5 bits replicate, 10 round) and BGR(A)
    groups become the texels Mesa stores; a packed type with a format of another size
    is GL_INVALID_OPERATION."""
    _compare(both, "tex", name)


def test_codes_cover_every_outcome(both):
    codes = {both[("build_codes", n)][0][1]["value"][0] for n in BUILD_CODES}
    assert {0.0, float(GLU_INVALID_ENUM), float(GLU_INVALID_VALUE), float(GLU_INVALID_OPERATION)} <= codes


def test_scale_image_without_output_buffer_returns_bytes():
    """Our extension: no dataOut gives the image as bytes (the buffer PyOpenGL would need)."""
    import ctypes
    import pyfixedgl
    from pyfixedgl import GL, GLU
    pyfixedgl.Context(4, 4)
    data = bytes(range(2 * 3 * 3))
    out = (ctypes.c_ubyte * 64)()
    assert GLU.gluScaleImage(GL.GL_RGB, 3, 2, GL.GL_UNSIGNED_BYTE, data, 5, 3, GL.GL_UNSIGNED_BYTE, out) == 0
    got = GLU.gluScaleImage(GL.GL_RGB, 3, 2, GL.GL_UNSIGNED_BYTE, data, 5, 3, GL.GL_UNSIGNED_BYTE)
    assert isinstance(got, bytes) and len(got) == 3 * 16 and got[:15] == bytes(out)[:15]
