"""3D textures (GL 1.2): a procedural volume (coloured bands along r over a checker, so
that the slice sampled, the filter and the wrap show) sampled by a lit sphere through
object-linear texgen on s, t and r (a "solid texture": the lectures' marble / wood),
volume slices (quads at several r, linear, GL_CLAMP with a border colour), and a
mipmapped volume on a receding plane with a texture matrix.

Images are made with numpy and handed to GL as bytes; the meshes are _geometry's
spheres and grids (GL only: no GLU, no GLUT).
"""
import numpy as np

from conformance.scenes import scene
from conformance.scenes._common import clear, light, lit_view, material, perspective
from conformance.scenes._geometry import draw_grid, draw_rings, sphere_rings


def volume(n=16, depth=None, seed=0):
    """An n x n x depth RGBA volume, slices stacked (depth * n rows): a hue per slice, a
    checker of 4-texel cells along s and t, a ramp along s."""
    d = n if depth is None else depth
    z, y, x = np.mgrid[0:d, 0:n, 0:n]
    checker = ((x // 4) + (y // 4) + (z // 4)) % 2
    img = np.empty((d, n, n, 4), np.uint8)
    img[..., 0] = np.clip(40 + 180 * (z / max(d - 1, 1)) * (0.6 + 0.4 * checker), 0, 255)
    img[..., 1] = np.clip(30 + x * (200 // n) * (0.5 + 0.5 * checker), 0, 255)
    img[..., 2] = np.clip(220 - 160 * (z / max(d - 1, 1)) + 20 * checker, 0, 255)
    img[..., 3] = 255
    img[0, :2, :2, :3] = 10           # a marker at texel (0, 0, 0)
    return np.ascontiguousarray(img)


def volume_texture(gl, filt=None, n=16, depth=None, mipmaps=False):
    """``volume`` bound as GL_TEXTURE_3D (all its levels, halved as glGenerateMipmap
    halves them, with ``mipmaps``)."""
    filt = gl.GL_LINEAR if filt is None else filt
    d = n if depth is None else depth
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_3D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, n, n, d, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    volume(n, d).tobytes())
    if mipmaps:
        gl.glGenerateMipmap(gl.GL_TEXTURE_3D)
    gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MIN_FILTER, filt)
    gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MAG_FILTER,
                       gl.GL_NEAREST if filt == gl.GL_NEAREST else gl.GL_LINEAR)
    return name


def _object_linear(gl, planes):
    for coord, enable, plane in zip((gl.GL_S, gl.GL_T, gl.GL_R),
                                    (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_R), planes):
        gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
        gl.glTexGenfv(coord, gl.GL_OBJECT_PLANE, plane)
        gl.glEnable(enable)


@scene(width=96, height=96)
def texture3d_solid_sphere(gl):
    """A lit sphere carved out of the volume: texgen maps object (x, y, z) to (s, t, r)
    (GL_MODULATE, trilinear, GL_REPEAT)."""
    lit_view(gl, 96, 96, distance=3.6)
    light(gl, 0, position=(0.4, 0.7, 1.0, 0.0))
    material(gl, diffuse=(0.9, 0.9, 0.9, 1.0), specular=(0.3, 0.3, 0.3, 1.0), shininess=16.0)
    gl.glRotatef(25.0, 1.0, 0.6, 0.0)
    volume_texture(gl, gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_3D)
    _object_linear(gl, ([0.6, 0.0, 0.1, 0.5], [0.0, 0.6, 0.0, 0.5], [0.1, 0.2, 0.55, 0.5]))
    pos, nrm = sphere_rings(1.0, 24, 16)
    draw_rings(gl, pos, nrm)


@scene(width=96, height=96)
def texture3d_slices(gl):
    """Volume rendering's slices: five quads at r = -0.1 .. 1.1 (the outer ones in the
    border: GL_CLAMP on r), blended back to front, nearest on one, linear on the others."""
    clear(gl)
    perspective(gl, 40.0, 1.0, 1.0, 20.0)
    gl.glTranslatef(0.0, 0.0, -4.0)
    gl.glRotatef(35.0, 0.0, 1.0, 0.0)
    gl.glRotatef(-20.0, 1.0, 0.0, 0.0)
    name = volume_texture(gl, gl.GL_LINEAR, n=8, depth=4)
    gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_WRAP_R, gl.GL_CLAMP)
    gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_EDGE)
    gl.glTexParameterfv(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_BORDER_COLOR, [0.9, 0.9, 0.2, 0.5])
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_3D)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glDisable(gl.GL_DEPTH_TEST)
    for k, r in enumerate((-0.1, 0.2, 0.5, 0.8, 1.1)):
        gl.glBindTexture(gl.GL_TEXTURE_3D, name)
        gl.glTexParameteri(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST if k == 2 else gl.GL_LINEAR)
        z = -1.0 + 0.5 * k
        gl.glColor4f(1.0, 1.0, 1.0, 0.6)
        gl.glBegin(gl.GL_QUADS)
        for s, t in ((-0.2, -0.2), (1.2, -0.2), (1.2, 1.2), (-0.2, 1.2)):
            gl.glTexCoord3f(s, t, r)
            gl.glVertex3f(2.0 * s - 1.0, 2.0 * t - 1.0, z)
        gl.glEnd()


@scene(width=96, height=96)
def texture3d_mipmapped_plane(gl):
    """A receding plane over a mipmapped volume (glGenerateMipmap, trilinear
    GL_LINEAR_MIPMAP_LINEAR), r rising with depth through a texture matrix."""
    clear(gl)
    perspective(gl, 50.0, 1.0, 0.5, 30.0)
    gl.glTranslatef(0.0, -0.6, -2.0)
    gl.glRotatef(-75.0, 1.0, 0.0, 0.0)
    volume_texture(gl, gl.GL_LINEAR_MIPMAP_LINEAR, n=16, mipmaps=True)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_3D)
    _object_linear(gl, ([0.5, 0.0, 0.0, 0.0], [0.0, 0.5, 0.0, 0.0], [0.0, 0.08, 0.0, 0.3]))
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glScalef(3.0, 3.0, 1.0)
    gl.glRotatef(15.0, 0.0, 0.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    draw_grid(gl, size=8.0, n=8)
