"""The framebuffer: an RGBA8 colour buffer and a 24-bit depth buffer.

Storage follows llvmpipe's orientation for OSMesa's window-system framebuffer: row 0
is the *top* row (gallium y grows downwards), so ``color`` is already the image a
user sees and ``Context.pixels()`` returns it without a flip.
Depth values are stored as the unsigned Z24 integers llvmpipe compares
(``round_half_even(fl32(z * 16777215))``, Mesa reference section 7.4).
"""
import numpy as np


class Framebuffer:
    def __init__(self, width, height):
        self.width = int(width)
        self.height = int(height)
        self.color = np.zeros((self.height, self.width, 4), np.uint8)
        self.depth = np.full((self.height, self.width), 0xFFFFFF, np.uint32)
