"""Conformance scenes: small GL 1.x programs, one module per feature family.

A scene is a function ``f(gl)`` that draws one frame with PyOpenGL's names and calling
conventions (``gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0, 0, 1, 0])``), GL only:
no GLU, no GLUT.  It is registered with :func:`scene`::

    from conformance.scenes import scene

    @scene(width=96, height=96)
    def lighting_diffuse_directional(gl):
        ...

The same function runs on Mesa (``conformance.mesa``, PyOpenGL over OSMesa in a
subprocess) and on pyfixedgl (``conformance.ours``); ``conformance.compare`` compares
the two images.  Each runner gives a scene a fresh context of ``width`` x ``height``.

Modules whose name starts with ``_`` hold shared helpers; they are not scene families.
"""
import importlib
import pkgutil
from dataclasses import dataclass
from typing import Callable

import numpy as np

SCENES = {}


@dataclass(frozen=True)
class Scene:
    name: str
    func: Callable
    width: int
    height: int
    family: str         # the module's short name, e.g. "lighting"
    module: str         # the module's full name, whose source keys the Mesa cache
    accum: bool = False  # the context has an accumulation buffer (16 bits a channel)

    def draw(self, gl_module):
        """Run the scene against ``gl_module``; return the background as u8 RGBA."""
        gl = GLNamespace(gl_module)
        self.func(gl)
        return gl.background()


def scene(width=96, height=96, name=None, accum=False):
    """Register ``func`` as a scene (named ``name``, default the function's name);
    ``accum``: its context has an accumulation buffer (the others have none)."""
    def register(func):
        module = func.__module__
        key = name or func.__name__
        if key in SCENES:
            raise ValueError(f"scene {key!r} registered twice")
        SCENES[key] = Scene(key, func, int(width), int(height),
                            module.rsplit(".", 1)[-1], module, bool(accum))
        return func
    return register


def family_modules():
    """Full names of the scene family modules (every non-underscore module here)."""
    return sorted(f"{__name__}.{m.name}" for m in pkgutil.iter_modules(__path__)
                  if not m.name.startswith("_"))


def all_scenes():
    """Import every family module and return the registry (name -> Scene)."""
    for module in family_modules():
        importlib.import_module(module)
    return SCENES


def to_u8(rgba):
    """GL float colour -> the u8 a unorm8 buffer stores: clamp, fl32(c*255), round half even."""
    c = np.clip(np.asarray(rgba, np.float32), 0, 1)
    return np.rint(c * np.float32(255)).astype(np.uint8)


class GLNamespace:
    """PyOpenGL's GL names taken from ``module``, recording the last glClearColor.

    The clear colour is the scene's background: a pixel is *covered* when it differs
    from it (see ``conformance.compare``).  GL's initial clear colour is (0, 0, 0, 0).
    """

    def __init__(self, module):
        self._module = module
        self.clear_color = (0.0, 0.0, 0.0, 0.0)

    def __getattr__(self, name):
        value = getattr(self._module, name)
        setattr(self, name, value)      # later look-ups skip __getattr__
        return value

    def glClearColor(self, r, g, b, a):
        self.clear_color = (r, g, b, a)
        return self._module.glClearColor(r, g, b, a)

    def background(self):
        return to_u8(self.clear_color)
