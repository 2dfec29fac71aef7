"""The framebuffer: an RGBA8 colour buffer, a 24-bit (or 32-bit, or no) depth buffer and an
8-bit stencil buffer.
With ``alpha_bits=0`` the colour buffer has no alpha (the X8 of the B8G8R8X8 visual Mesa's
GLX gives a GLUT window without GLUT_ALPHA, measured: GL_ALPHA_BITS 0): every pixel's
alpha reads 1 -- for blending with GL_DST_ALPHA, glReadPixels, copies -- which storing
255 there and never writing it (Framebuffer.write_mask) gives.

Storage follows llvmpipe's orientation for OSMesa's window-system framebuffer: row 0
is the *top* row (gallium y grows downwards), so ``color`` is already the image a
user sees and ``Context.pixels()`` returns it without a flip.
Depth values are stored as the unsigned Z24 integers llvmpipe compares
(``round_half_even(fl32(z * 16777215))``, Mesa reference section 7.4), or, with
``depth_bits=32``, as Z32_UNORM integers: the depth buffer of the GLX visual Mesa gives a
GLUT window with GLUT_DEPTH and without GLUT_STENCIL (measured under Xvfb:
GL_DEPTH_BITS 32; with GLUT_STENCIL it is 24 + 8), converted as llvmpipe converts
(fragment.float_to_z32).  ``depth_bits=0`` (a GLUT window without GLUT_DEPTH) keeps a
buffer nothing reads: the depth test is then off (st_atom_depth.c enables it only
with depth bits) and GL_DEPTH_BITS is 0.
The stencil buffer (GL 1.5 4.1.5; the S8 of OSMesa's Z24_UNORM_S8_UINT) is allocated on
first use, cleared to 0, so a program that never uses it pays nothing; a framebuffer made
with ``stencil_bits=0`` (a GLUT window without GLUT_STENCIL) has none.

Colour buffers (GL 1.5 4.2.1): OSMesa's framebuffer is single-buffered (one front
buffer, ``color``); a double-buffered one (a GLUT_DOUBLE window) has a back buffer --
``color`` again, the frame the window shows at glutSwapBuffers -- and a front buffer that
is allocated when something first draws into or reads it.  ``select`` routes the writes
(``color``/``color32``: the draw buffer) and the reads (``read_color``) to them, so the
kernels just receive another array.
"""
import numpy as np

# the colour buffers Framebuffer.select routes to: the one shown (the front buffer of a
# single-buffered framebuffer, the back buffer of a double-buffered one), the other one
# (a double-buffered framebuffer's front buffer) and none (GL_NONE)
SHOWN, OTHER, NONE = 0, 1, 2


class Framebuffer:
    """The buffers are reached through ``color``, ``color32`` and ``depth``, which first
    rasterise the triangle draws still queued (``pending``, pipeline/raster.py
    TriangleQueue): small draws are rasterised together, and whoever reads or writes the
    pixels sees every draw made before."""

    def __init__(self, width, height, stencil_bits=8, double_buffered=False, depth_bits=24, alpha_bits=8):
        self.width = int(width)
        if alpha_bits not in (0, 8):
            raise ValueError("alpha_bits must be 0 or 8")
        self.alpha_bits = int(alpha_bits)
        self.height = int(height)
        self.stencil_bits = int(stencil_bits)
        self.double_buffered = bool(double_buffered)
        if depth_bits not in (0, 24, 32):
            raise ValueError("depth_bits must be 0, 24 or 32")
        self.depth_bits = int(depth_bits)
        # the colour buffer's format is an sRGB one (a GLUT window's GLX visual on Mesa),
        # which only the accumulation buffer's software path sees (pipeline/accum.py)
        self.srgb = False
        self._stencil = None
        self._depth = np.full((self.height, self.width), depth_max(self.depth_bits), np.uint32)
        # the colour buffer shown (front of a single-, back of a double-buffered one)
        self._shown = self._new_color()
        self._other = None          # the front buffer of a double-buffered one (lazily)
        self._scratch = None        # where a draw to GL_NONE writes its colours (never read)
        self.draw_sel, self.read_sel = (SHOWN,), SHOWN
        self._target(SHOWN)
        self.pending = None

    def _new_color(self):
        color = np.zeros((self.height, self.width, 4), np.uint8)
        if not self.alpha_bits:
            color[..., 3] = 255        # (an X8 channel reads as 1)
        return color

    def write_mask(self, color_mask):
        """The channels a write with glColorMask ``color_mask`` changes: without alpha
        bits, never alpha."""
        r, g, b, a = color_mask
        return (bool(r), bool(g), bool(b), bool(a) and self.alpha_bits > 0)

    def _array(self, which):
        if which == SHOWN:
            return self._shown
        if which == OTHER:
            if self._other is None:
                # Mesa GLX (drisw, llvmpipe) under Xvfb: the front buffer GL reads and
                # draws is its own renderbuffer, first black, that glXSwapBuffers leaves
                # alone (measured: a swap changes neither buffer GL reads back)
                self._other = self._new_color()
            return self._other
        if self._scratch is None:
            self._scratch = self._new_color()
        return self._scratch

    def _target(self, which):
        self._color = self._array(which)
        # the same memory as one uint32 per pixel (R in the low byte): the shading kernel
        # loads and stores whole pixels
        self._color32 = self._color.view(np.uint32).reshape(self.height, self.width)

    def select(self, draw, read):
        """Route the writes to ``draw`` (a tuple of SHOWN / OTHER, or (NONE,)) and the
        reads to ``read`` (SHOWN, OTHER or None): the buffers glDrawBuffer / glReadBuffer
        name (api/color_buffers.py)."""
        self.flush()
        self.draw_sel, self.read_sel = tuple(draw), read
        self._target(self.draw_sel[0])

    @property
    def shown(self):
        """The colour buffer a window shows (the frame the runner writes)."""
        if self.pending is not None:
            self.flush()
        return self._shown

    @property
    def read_color(self):
        """The colour buffer reads take (glReadPixels, glCopyPixels, glCopyTexImage,
        glAccum), or None when the read buffer is GL_NONE."""
        if self.pending is not None:
            self.flush()
        return None if self.read_sel is None else self._array(self.read_sel)

    def each_draw_buffer(self, draw):
        """Call ``draw()`` once per draw buffer, ``color`` being that buffer: twice for
        GL_FRONT_AND_BACK of a double-buffered framebuffer, the depth and stencil buffers
        given back their old values before the second pass, so that both colour buffers
        get the fragments one draw makes (a fragment's fate depends on the depth and
        stencil values and on its own buffer's colour only)."""
        sel = self.draw_sel
        if len(sel) == 1:
            return draw()
        depth = self._depth.copy()
        stencil = None if self._stencil is None else self._stencil.copy()
        for k, which in enumerate(sel):
            if k:
                self._depth[...] = depth
                if stencil is not None:
                    self._stencil[...] = stencil
            self._target(which)
            draw()
        self._target(sel[0])

    def flush(self):
        """Rasterise the queued draws now."""
        q = self.pending
        if q is not None:
            self.pending = None
            q.flush(self)

    @property
    def color(self):
        if self.pending is not None:
            self.flush()
        return self._color

    @property
    def color32(self):
        if self.pending is not None:
            self.flush()
        return self._color32

    @property
    def depth(self):
        if self.pending is not None:
            self.flush()
        return self._depth

    @property
    def stencil(self):
        """The stencil values (uint8, top row first), allocated at the first use."""
        if self.pending is not None:
            self.flush()
        if self._stencil is None:
            self._stencil = np.zeros((self.height, self.width), np.uint8)
        return self._stencil

    def clear(self, color_rgba_or_None, depth_or_None, scissor_or_None, color_mask,
              stencil_or_None=None, stencil_mask=0xFF):
        """glClear of the colour and/or depth buffer inside the scissor box (GL window
        coordinates, y up), honouring the colour mask.  (The caller passes no depth when
        glDepthMask is off: GL does not clear a write-masked depth buffer.)

        Mesa's state tracker (st_cb_clear.c st_Clear) clears the whole buffer directly
        unless the scissor cuts it, in which case it draws a quad (clear_with_quad); the
        two paths round the depth differently (see ``clear_depth_value``).
        """
        x0, y0, x1, y1 = 0, 0, self.width, self.height
        if scissor_or_None is not None:
            sx, sy, sw, sh = (int(v) for v in scissor_or_None)
            x0, x1 = max(x0, sx), min(x1, sx + sw)
            y0, y1 = max(y0, self.height - (sy + sh)), min(y1, self.height - sy)
        if x0 >= x1 or y0 >= y1:
            return
        if color_rgba_or_None is not None and self.draw_sel != (NONE,):
            packed = clear_color_u8(color_rgba_or_None)

            def clear_color():
                if all(color_mask):     # whole pixels at once
                    self.color32[y0:y1, x0:x1] = packed.view(np.uint32)[0]
                else:
                    for ch in range(4):
                        if color_mask[ch]:
                            self.color[y0:y1, x0:x1, ch] = packed[ch]
            self.each_draw_buffer(clear_color)
        if depth_or_None is not None:
            whole = (x0, y0, x1, y1) == (0, 0, self.width, self.height)
            self.depth[y0:y1, x0:x1] = clear_depth_value(depth_or_None, with_quad=not whole,
                                                         bits=self.depth_bits)
        if stencil_or_None is not None and self.stencil_bits:
            # st_Clear: a whole-buffer pipe->clear packs the value's low 8 bits; with a
            # scissor or a partial glStencilMask a quad writes the reference (a ubyte) with
            # op REPLACE through that write mask -- the same bits either way
            s = np.uint8(int(stencil_or_None) & 0xFF)
            m = np.uint8(int(stencil_mask) & 0xFF)
            if m == 0xFF:
                self.stencil[y0:y1, x0:x1] = s
            elif m:
                box = self.stencil[y0:y1, x0:x1]
                box[...] = (box & ~m) | (s & m)


def clear_color_u8(rgba):
    """Both clear paths give round_half_even(fl32(c) * 255) per channel, c clamped to
    [0, 1] (verified against llvmpipe on all 255 ties (k + 0.5) / 255)."""
    c = np.clip(np.asarray(rgba, np.float32), np.float32(0), np.float32(1))
    return np.rint(c * np.float32(255)).astype(np.uint8)


def depth_max(bits):
    """The largest value of a depth buffer of ``bits`` (Z24 without a depth buffer: the
    buffer nothing reads)."""
    return 0xFFFFFFFF if bits == 32 else 0xFFFFFF


def clear_depth_value(z, with_quad=False, bits=24):
    """Z24 (or Z32) value of a depth clear (z is GLclampd, a double).

    * whole buffer: pipe->clear -> util_pack_z (u_pack_color.h): ``lrint(z * 0xffffff)``
      in double (``z * 0xffffffff`` for Z32: measured on llvmpipe under Xvfb);
    * scissored: clear_with_quad draws at NDC z = (float)(z * 2 - 1); the viewport gives
      fl32(z_ndc * 0.5 + 0.5), converted as a fragment's depth is (fragment.float_to_z24,
      float_to_z32).
    """
    from .pipeline import fragment
    z = min(max(float(z), 0.0), 1.0)
    if not with_quad:
        return np.uint32(np.rint(z * float(depth_max(bits))))
    f32 = np.float32
    z_win = f32(f32(f32(z * 2.0 - 1.0) * f32(0.5)) + f32(0.5))
    return np.uint32(fragment.float_to_z32(z_win) if bits == 32 else fragment.float_to_z24(z_win))
