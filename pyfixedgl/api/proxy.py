"""Proxy textures (GL 1.5 spec 3.8.1, "Alternate Texture Image Specification" ... the
proxy paragraphs): glTexImage1D/2D of GL_PROXY_TEXTURE_1D/2D (and GL 1.3's
GL_PROXY_TEXTURE_CUBE_MAP, glTexImage3D's GL_PROXY_TEXTURE_3D) allocate nothing; they set
the context's proxy image of that level to the image's size and internal format when
the texture could be created, or clear it (all state zero) when not, and
glGetTexLevelParameteriv reads it back.

As Mesa's teximage.c teximage() does for a proxy: the format, type and internal format
errors are errors as for a real image; sizes are not -- an image is kept when its
dimensions are legal and st_TestProxyTexImage says it fits (tex_image); a negative
size or a border other than 0 and 1 is GL_INVALID_VALUE even for a proxy.
"""
from .. import constants as C

PROXY_TARGETS = {C.GL_PROXY_TEXTURE_1D: C.GL_TEXTURE_1D, C.GL_PROXY_TEXTURE_2D: C.GL_TEXTURE_2D,
                 C.GL_PROXY_TEXTURE_CUBE_MAP: C.GL_TEXTURE_CUBE_MAP, C.GL_PROXY_TEXTURE_3D: C.GL_TEXTURE_3D}


class ProxyImage:
    """A proxy level: the state of an image, no texels."""
    __slots__ = ("width", "height", "internal_format", "base_format", "border", "depth")

    def __init__(self, width, height, internal_format, base_format, border, depth=1):
        self.width, self.height, self.depth = width, height, depth
        self.internal_format, self.base_format, self.border = internal_format, base_format, border


def images(c, target):
    """{level: ProxyImage} of a proxy target (ctx->Texture.ProxyTex, one per context)."""
    if not hasattr(c, "proxy_images"):
        c.proxy_images = {t: {} for t in PROXY_TARGETS}
    return c.proxy_images[target]


def size_error(width, height, border):
    """texture_error_check's size checks, errors for a proxy too: a negative size or a
    border other than 0 or 1 (GL_INVALID_VALUE)."""
    return width < 0 or height < 0 or border not in (0, 1)


def legal_size(one_d, width, height, border, size_max):
    """_mesa_legal_texture_dimensions: a border of 0 or 1, each dimension counting it
    from 2 * border to 2 * border + the level's maximum (a 1D image's height is 1, no
    border); also the sizes texture_error_check and copytexture_error_check accept."""
    def legal(size):
        return 2 * border <= size <= 2 * border + size_max
    return border in (0, 1) and legal(width) and (one_d or legal(height))


def tex_image(c, target, level, internalformat, base, width, height, border, max_size):
    """Set or clear the proxy image (after the command's checks passed): kept when its
    dimensions are legal (_mesa_legal_texture_dimensions, sizes counting the border:
    2 * border <= size <= 2 * border + (max_size >> level)); every legal 1D / 2D image
    fits llvmpipe (16384 x 16384 of 4-byte texels with its mipmaps is 1.4 GB, below
    LP_MAX_TEXTURE_SIZE, 2 GiB), so st_TestProxyTexImage never says no here."""
    level, width, height, border = int(level), int(width), int(height), int(border)
    # (_mesa_legal_texture_dimensions: a cube map's faces are square, else no image)
    square = target != C.GL_PROXY_TEXTURE_CUBE_MAP or width == height
    if legal_size(target == C.GL_PROXY_TEXTURE_1D, width, height, border, max_size >> level) and square:
        images(c, target)[level] = ProxyImage(width, height, internalformat, base, border)
    else:
        images(c, target).pop(level, None)      # (clear_teximage_fields: as if no image)


def legal_size_3d(width, height, depth, border, size_max):
    """_mesa_legal_texture_dimensions for a 3D image: each of the three sizes as
    legal_size's."""
    return legal_size(False, width, height, border, size_max) and 2 * border <= depth <= 2 * border + size_max


# bytes a texel of each base format takes in llvmpipe (RGB is stored as RGBX, measured
# through the proxy limit)
_TEXEL_BYTES = {C.GL_RGBA: 4, C.GL_RGB: 4, C.GL_LUMINANCE_ALPHA: 2, C.GL_LUMINANCE: 1, C.GL_ALPHA: 1,
                C.GL_INTENSITY: 1}


def llvmpipe_bytes(width, height, depth, bpp):
    """What llvmpipe_texture_layout allocates for a 3D texture of this base size and all
    its levels below: each level's rows of 4-aligned width, padded to the 64-byte cache
    line, times its 4-aligned height and its depth.  llvmpipe_can_create_resource refuses
    more than 2 GiB (LP_MAX_TEXTURE_SIZE): fitted on libosmesa6 -- 1024x1024x447 RGBA is
    kept and 448 is not, 2048x2048x112 / 113 the same, 1024^3 luminance kept, 1024x1024x512
    luminance-alpha not."""
    total = 0
    while True:
        row = -(-(-(-width // 4) * 4 * bpp) // 64) * 64
        total += row * (-(-height // 4) * 4) * depth
        if width == height == depth == 1:
            return total
        width, height, depth = max(width // 2, 1), max(height // 2, 1), max(depth // 2, 1)


def tex_image_3d(c, level, internalformat, base, width, height, depth, border, max_size):
    """tex_image for GL_PROXY_TEXTURE_3D: kept when its dimensions are legal and llvmpipe
    could allocate it (llvmpipe_bytes of the image's size, as st_TestProxyTexImage asks
    for this level's size with its mipmaps)."""
    level, width, height, depth, border = int(level), int(width), int(height), int(depth), int(border)
    if (legal_size_3d(width, height, depth, border, max_size >> level)
            and llvmpipe_bytes(width, height, depth, _TEXEL_BYTES[base]) <= 1 << 31):
        images(c, C.GL_PROXY_TEXTURE_3D)[level] = ProxyImage(width, height, internalformat, base, border, depth)
    else:
        images(c, C.GL_PROXY_TEXTURE_3D).pop(level, None)
