"""pipeline/tiers.py: the generic kernels (the state key's fields read at run time) and the
specialised ones (folded in) draw the same bytes, a hot key switches from one to the
other, and a generic kernel compiles once whatever the layouts of its arguments.

The conformance suite holds whichever kernels a run uses to Mesa's pixels (with an empty
kernel cache, as in CI, mostly the generic ones); this file holds the two tiers to each
other on scenes chosen so that every field of both keys takes more than one value, and
fields that are on in one scene are off in another (a field read from the wrong place
in ``kf`` changes some scene)."""
import numpy as np
import pytest

from conformance import ours
from conformance.scenes import all_scenes
from pyfixedgl.pipeline import raster, tiers, vertex

SCENES = [
    "lighting_combined",                 # positional, spot and attenuated lights, specular
    "lighting_two_sided",                # two-sided lighting
    "lighting_local_viewer",
    "fog_separate_specular",             # separate specular, fog
    "colormaterial_ambient_and_diffuse",
    "normals_normalize_and_rescale",     # normal modes
    "clip_user_planes_all",              # user clip planes
    "texgen_sphere_map_lit",             # texgen, textured
    "mipmap_tilted_patterned",           # a level of detail
    "pstipple_depth_blend_stencil",      # polygon stipple, depth, blend, stencil
    "offset_fill_outlined_sphere",       # polygon offset, lines, flat
    "logic_op_all_ops",
    "alpha_test_funcs",
]


def _render(name, policy, monkeypatch):
    monkeypatch.setattr(tiers, "POLICY", policy)
    image, _ = ours.render(all_scenes()[name])
    return image


def _used(kernels):
    return {k.key for k in kernels.values() if k.work or k.ready is not None}


@pytest.mark.parametrize("name", SCENES)
def test_generic_and_specialised_kernels_draw_the_same(name, monkeypatch):
    vertex._kernels.clear()
    raster._shade_kernels.clear()
    generic = _render(name, "generic", monkeypatch)
    keys = _used(vertex._kernels), _used(raster._shade_kernels)
    specialised = _render(name, "specialised", monkeypatch)
    # the second run really took the specialised kernels (every key of the first run)
    for registry, used in zip((vertex._kernels, raster._shade_kernels), keys):
        assert used and all(registry[key].ready is not None and registry[key].ready.overloads for key in used)
    assert np.array_equal(generic, specialised), \
        f"{name}: {int((generic != specialised).any(axis=-1).sum())} pixels differ between the tiers"


def test_hot_key_switches_to_the_specialised_kernel(monkeypatch):
    """In ``auto``, a key runs the generic kernel until it has done ``hot`` work; the
    frames before and after the switch are the same."""
    import pyfixedgl
    import pyfixedgl.GL as G
    monkeypatch.setattr(tiers, "POLICY", "auto")
    # (not the specialised kernels an earlier run left on disk: this key starts generic)
    monkeypatch.setattr(tiers.compile_ahead, "on_disk", lambda *a, **k: False)
    vertex._kernels.clear()
    raster._shade_kernels.clear()
    monkeypatch.setattr(vertex, "HOT_WORK", 3000)
    monkeypatch.setattr(raster, "HOT_PIXELS", 3000)
    ctx = pyfixedgl.Context(40, 40)
    G.glEnable(G.GL_LIGHTING)
    G.glEnable(G.GL_LIGHT0)
    G.glEnable(G.GL_LIGHT1)
    G.glLightfv(G.GL_LIGHT1, G.GL_POSITION, [0.5, 1.0, 2.0, 1.0])
    G.glLightf(G.GL_LIGHT1, G.GL_LINEAR_ATTENUATION, 0.3)
    G.glEnable(G.GL_DEPTH_TEST)
    frames, picked = [], []
    for _ in range(4):
        G.glClear(G.GL_COLOR_BUFFER_BIT | G.GL_DEPTH_BUFFER_BIT)
        G.glBegin(G.GL_TRIANGLES)
        for i in range(300):       # 300 triangles, 900 vertices, 2700 units of work a frame
            a = 2 * np.pi * i / 300
            G.glNormal3f(0.0, 0.3, 1.0)
            G.glVertex3f(0.0, 0.0, 0.0)
            G.glVertex3f(0.9 * np.cos(a), 0.9 * np.sin(a), -0.2)
            G.glVertex3f(0.9 * np.cos(a + 0.03), 0.9 * np.sin(a + 0.03), -0.2)
        G.glEnd()
        frames.append(np.array(ctx.pixels()))
        (vk,) = [k for k in vertex._kernels.values() if k.work]
        picked.append(vk.ready is not None)
    # frame 0 ran generic (2700 < 3000), frame 1 crossed the threshold
    assert picked == [False, True, True, True]
    (sk,) = [k for k in raster._shade_kernels.values() if k.work]
    assert sk.ready is not None
    assert all(np.array_equal(frames[0], f) for f in frames[1:])
    assert (frames[0][..., :3] > 0).any()


def test_generic_kernel_compiles_once_for_any_layout(monkeypatch):
    """One- and two-sided lighting pass contiguous and strided colour outputs: the
    generic vertex kernel has one overload for both."""
    monkeypatch.setattr(tiers, "POLICY", "generic")
    for name in ("lighting_two_sided_off", "lighting_two_sided"):
        ours.render(all_scenes()[name])
    kernel = vertex._generic_kernel(vertex.MESA)
    assert len(kernel.overloads) == 1
    (sig,) = kernel.signatures
    assert all(getattr(t, "layout", "A") == "A" for t in sig)
