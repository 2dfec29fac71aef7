"""Render a scene with pyfixedgl, in this process.

``pyfixedgl.Context(width, height)`` is made current on creation; the scene gets a
namespace built from ``pyfixedgl.GL`` (PyOpenGL's names and conventions) and the image
is ``ctx.pixels()``: (H, W, 4) uint8, top row first.
"""
import numpy as np


def render(scene):
    """(image, background) for ``scene`` as pyfixedgl draws it."""
    import pyfixedgl
    import pyfixedgl.GL as GL

    ctx = pyfixedgl.Context(scene.width, scene.height, accum_bits=16 if scene.accum else 0)
    background = scene.draw(GL)
    image = np.asarray(ctx.pixels(), np.uint8)
    if image.shape != (scene.height, scene.width, 4):
        raise ValueError(f"ctx.pixels() has shape {image.shape}, "
                         f"expected {(scene.height, scene.width, 4)}")
    return image, background
