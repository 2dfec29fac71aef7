"""Conformance: every scene in conformance/scenes on pyfixedgl against Mesa llvmpipe.

A scene passes when >= 99.9 % of its pixels equal llvmpipe's exactly, <= 0.05 % are off by
more than 1 LSB, and its coverage equals llvmpipe's except where llvmpipe and softpipe
disagree with each other.  A heat map of each failure goes to conformance/out/pyfixedgl/.
Mesa's images come from conformance.mesa (OSMesa in a subprocess, cached on disk); when
PyOpenGL or OSMesa is missing these tests fail with what to install.
"""
import functools

import numpy as np
import pytest

from conformance import compare, mesa, ours
from conformance.scenes import all_scenes

SCENES = all_scenes()


@functools.lru_cache(maxsize=None)
def _references():
    try:
        return mesa.render_drivers(list(SCENES))
    except mesa.MesaUnavailable as exc:
        return exc


def references(name):
    """{driver: (image, background)} for scene ``name``; fails the test if Mesa can't."""
    refs = _references()
    if isinstance(refs, Exception):
        pytest.fail(str(refs), pytrace=False)
    out = {d: refs[d][name] for d in mesa.DRIVERS}
    for value in out.values():
        if isinstance(value, Exception):
            pytest.fail(str(value), pytrace=False)
    return out


def assert_scene_is_exact(name):
    """Scene ``name`` drawn by pyfixedgl equals llvmpipe's image exactly (every byte, the
    same coverage): the criterion of a feature's own scenes (test_polygon_stipple,
    test_blend_ext, test_edge_flags ...), stricter than this file's 0.1 %."""
    ref, background = references(name)["llvmpipe"]
    image, _ = ours.render(SCENES[name])
    cmp = compare.compare(ref, image, background)
    assert (cmp.max_diff, cmp.coverage_diff) == (0, 0), f"{name}: {cmp.where()}"
    return ref, background


@pytest.mark.parametrize("name", list(SCENES))
def test_scene_matches_llvmpipe(name):
    refs = references(name)
    image, _ = ours.render(SCENES[name])
    ev = compare.evaluate({d: r[0] for d, r in refs.items()}, image, refs["llvmpipe"][1])
    if not ev.ok:
        path = compare.heatmap(refs["llvmpipe"][0], image, ev.vs["llvmpipe"],
                               compare.OUT / "pyfixedgl" / f"{name}.png")
        pytest.fail(f"{name}: {'; '.join(ev.failures)}; {ev.vs['llvmpipe'].where()}; "
                    f"heat map {path}", pytrace=False)


# ------------------------------------------------------------------ the harness itself
def test_llvmpipe_renders_a_trivial_scene():
    image, background = references("prim_triangles")["llvmpipe"]
    assert image.shape == (80, 80, 4) and image.dtype == np.uint8
    cov = compare.covered(image, background)
    assert 0.1 < cov.mean() < 0.9                     # something drawn, not everything
    assert len(np.unique(image.reshape(-1, 4), axis=0)) > 100   # smooth colours
    assert (image[~cov] == background).all()


def test_drivers_really_differ():
    """GALLIUM_DRIVER took effect: softpipe's points land elsewhere (Mesa reference §9)."""
    refs = references("points_ties_size1")
    assert compare.compare(refs["llvmpipe"][0], refs["softpipe"][0],
                           refs["llvmpipe"][1]).coverage_diff > 0


def test_compare_detects_a_single_changed_pixel():
    image, background = references("prim_triangles")["llvmpipe"]
    assert compare.compare(image, image.copy(), background).pct_exact == 100.0
    cov = compare.covered(image, background)
    other = image.copy()
    y, x = np.argwhere(cov)[0]
    other[y, x, 1] ^= 2                               # a drawn pixel, 2 LSB off in green
    cmp = compare.compare(image, other, background)
    assert (cmp.max_diff, cmp.pct_exact) == (2, 100.0 * (1 - 1 / cov.size))
    assert np.count_nonzero(cmp.diff) == 1 and cmp.coverage_diff == 0
    y, x = np.argwhere(~cov)[0]
    other[y, x] = (255, 0, 255, 255)                  # one pixel drawn where Mesa drew none
    refs = {"llvmpipe": image, "softpipe": image}
    ev = compare.evaluate(refs, other, background)
    assert ev.vs["llvmpipe"].coverage_diff == 1 and not ev.ok
    assert compare.evaluate(refs, image, background).ok


def test_missing_pyopengl_fails_with_install_hint(monkeypatch):
    real = mesa.importlib.util.find_spec
    monkeypatch.setattr(mesa.importlib.util, "find_spec",
                        lambda name, *a: None if name == "OpenGL" else real(name, *a))
    with pytest.raises(mesa.MesaUnavailable, match="pip install PyOpenGL"):
        mesa.render(["prim_triangles"])
