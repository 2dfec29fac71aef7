"""Proxy textures (api/proxy.py): glTexImage1D/2D of GL_PROXY_TEXTURE_1D/2D and what
glGetTexLevelParameteriv then reads from the proxy, checked against real Mesa: sizes
over the maximum (per level) clear the proxy; large legal ones all fit llvmpipe's 2 GiB
(16384 x 16384 RGBA with mipmaps, and sizes around the older 1 GiB limit)."""
import pytest

import pyfixedgl
import pyfixedgl.GL as G
from test_gl_errors import assert_same_results, run_on_mesa, run_on_ours

P1, P2 = "GL_PROXY_TEXTURE_1D", "GL_PROXY_TEXTURE_2D"
PNAMES = ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_INTERNAL_FORMAT", "GL_TEXTURE_BORDER")


def _levels(target, level=0):
    return [["=glGetTexLevelParameteriv", target, level, p] for p in PNAMES]


def _proxy2d(w, h, internal="GL_RGBA", level=0, border=0, format="GL_RGBA", type="GL_UNSIGNED_BYTE"):
    return [["glTexImage2D", P2, level, internal, w, h, border, format, type, None], ["?err"]] + _levels(P2, level)


CASES = {
    "fits": _proxy2d(64, 32),
    "then_too_large_clears": _proxy2d(64, 32) + _proxy2d(16385, 4),
    "max_size": _proxy2d(16384, 1) + _proxy2d(1, 16384, "GL_LUMINANCE"),
    "rgba_full_size": _proxy2d(16384, 16384),
    "rgba_half": _proxy2d(16384, 8192),
    "luminance_full_size": _proxy2d(16384, 16384, "GL_LUMINANCE8"),
    "rgb8_large": _proxy2d(16384, 12288, "GL_RGB8"),
    "around_1gib": _proxy2d(16384, 12288) + _proxy2d(16384, 12289) + _proxy2d(16384, 12280),
    "luminance_alpha_limit": _proxy2d(16384, 16384, "GL_LUMINANCE_ALPHA") + _proxy2d(16384, 12288, 2),
    "levels": _proxy2d(8192, 8192, level=1) + _proxy2d(8193, 4, level=1) + _proxy2d(2, 2, level=14)
    + _proxy2d(2, 1, level=14) + _proxy2d(1, 1, level=14) + _levels(P2, 1) + _proxy2d(4, 4, level=15),
    "npot_and_zero": _proxy2d(100, 3) + _proxy2d(0, 5) + _proxy2d(0, 0, "GL_ALPHA"),
    "negative_and_border": _proxy2d(-1, 4) + _proxy2d(4, 4, border=1) + _proxy2d(4, 4, border=2),
    "format_errors": _proxy2d(4, 4, internal=0x1234) + _proxy2d(4, 4, format=0x1234)
    + _proxy2d(4, 4, type="GL_UNSIGNED_SHORT_5_6_5") + _proxy2d(99999, 4, internal=0x1234),
    "one_d": [["glTexImage1D", P1, 0, "GL_RGB", 16384, 0, "GL_RGB", "GL_UNSIGNED_BYTE", None], ["?err"]] + _levels(P1)
    + [["glTexImage1D", P1, 0, "GL_RGB", 16385, 0, "GL_RGB", "GL_UNSIGNED_BYTE", None], ["?err"]] + _levels(P1)
    + [["glTexImage1D", P1, 3, "GL_INTENSITY", 7, 0, "GL_RED", "GL_FLOAT", None], ["?err"]] + _levels(P1, 3),
    "cube_map": [["glTexImage2D", "GL_PROXY_TEXTURE_CUBE_MAP", 0, "GL_RGBA", 64, 64, 0, "GL_RGBA",
                  "GL_UNSIGNED_BYTE", None], ["?err"]] + _levels("GL_PROXY_TEXTURE_CUBE_MAP")
    + [["glTexImage2D", "GL_PROXY_TEXTURE_CUBE_MAP", 0, "GL_RGB", 64, 32, 0, "GL_RGB", "GL_UNSIGNED_BYTE", None],
       ["?err"]] + _levels("GL_PROXY_TEXTURE_CUBE_MAP")
    + [["glTexImage2D", "GL_PROXY_TEXTURE_CUBE_MAP", 1, "GL_RGB", 16384, 16384, 0, "GL_RGB", "GL_UNSIGNED_BYTE",
        None], ["?err"]] + _levels("GL_PROXY_TEXTURE_CUBE_MAP", 1),
    "wrong_pairing": [["glTexImage1D", P2, 0, "GL_RGB", 4, 0, "GL_RGB", "GL_UNSIGNED_BYTE", None], ["?err"],
                      ["glTexImage2D", P1, 0, "GL_RGB", 4, 1, 0, "GL_RGB", "GL_UNSIGNED_BYTE", None], ["?err"]],
    "no_storage_and_real_image_untouched": [
        ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 2, 2, 0, "GL_RGB", "GL_UNSIGNED_BYTE", None]] + _proxy2d(8, 4)
    + _levels("GL_TEXTURE_2D") + [["glGetTexParameteriv", P2, "GL_TEXTURE_MIN_FILTER"], ["?err"],
                                  ["glBindTexture", P2, 1], ["?err"]],
}


@pytest.fixture(scope="module")
def both():
    progs = [{"size": [4, 4], "ops": ops} for ops in CASES.values()]
    return run_on_mesa(progs), run_on_ours(progs)


@pytest.mark.parametrize("k, name", enumerate(CASES))
def test_proxy_matches_mesa(both, k, name):
    assert_same_results(both[0][k], both[1][k], name)


def test_proxy_levels_per_target_and_no_texels():
    G.ERROR_CHECKING = False
    try:
        pyfixedgl.Context(4, 4)
        G.glTexImage2D(G.GL_PROXY_TEXTURE_2D, 2, G.GL_RGBA, 5, 3, 0, G.GL_RGBA, G.GL_UNSIGNED_BYTE, None)
        assert G.glGetTexLevelParameteriv(G.GL_PROXY_TEXTURE_2D, 2, G.GL_TEXTURE_WIDTH) == 5
        assert G.glGetTexLevelParameteriv(G.GL_PROXY_TEXTURE_1D, 2, G.GL_TEXTURE_WIDTH) == 0
        assert G.glGetTexLevelParameteriv(G.GL_TEXTURE_2D, 2, G.GL_TEXTURE_WIDTH) == 0
        assert G.glGetError() == 0
    finally:
        G.ERROR_CHECKING = True
