"""Cube map textures (GL 1.3, ARB_texture_cube_map): six procedural faces, each its own
colour and pattern so that face selection, orientation and filtering errors show; a
cube drawn around the viewer with explicit (s, t, r) texture coordinates reaching all
six faces (nearest and linear, with a texture matrix rotating the directions, and with
q != 1), a sphere and a lit sphere with GL_REFLECTION_MAP and GL_NORMAL_MAP generated
for s, t and r (the red book's cubemap.c), GL_TEXTURE_CUBE_MAP winning over an enabled
GL_TEXTURE_2D, and an incomplete cube map (texturing off).

Images are made with numpy and handed to GL as bytes; the meshes are _geometry's
spheres (GL only: no GLU, no GLUT).
"""
import numpy as np

from conformance.scenes import scene
from conformance.scenes._common import clear, light, lit_view, material, perspective
from conformance.scenes._geometry import draw_rings, sphere_rings

# per face: a base colour (+x red, -x cyan, +y green, -y magenta, +z blue, -z yellow)
_FACE_COLORS = ((230, 40, 40), (40, 220, 220), (40, 210, 40), (210, 40, 210), (40, 60, 230), (220, 210, 40))


def face_image(face, n=16, cell=4):
    """Face ``face``'s image: its colour over a checker of ``cell`` texels, with ramps
    along s (green/red) and t (blue), and a dark marker in the corner at texel (0, 0), so
    that a flipped or rotated face shows."""
    y, x = np.mgrid[0:n, 0:n]
    base = np.array(_FACE_COLORS[face], np.int64)
    checker = ((x // cell) + (y // cell)) % 2
    img = np.empty((n, n, 4), np.uint8)
    img[..., 0] = np.clip(base[0] * (0.55 + 0.45 * checker) + x * 3, 0, 255)
    img[..., 1] = np.clip(base[1] * (0.55 + 0.45 * checker) + (x * 5) % 40, 0, 255)
    img[..., 2] = np.clip(base[2] * (0.6 + 0.4 * checker) + y * 4, 0, 255)
    img[..., 3] = 255
    img[:2, :2, :3] = 10
    return img


def cube_texture(gl, filt=None, n=16, name=None, faces=range(6), size_of=None):
    """A cube map of ``face_image`` faces (the ``faces`` given, each n x n or
    ``size_of(face)``), bound, with filter ``filt`` for both filters."""
    filt = gl.GL_LINEAR if filt is None else filt
    if name is None:
        name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    for f in faces:
        m = n if size_of is None else size_of(f)
        gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, gl.GL_RGBA, m, m, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(face_image(f, m)).tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MIN_FILTER, filt)
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MAG_FILTER, filt)
    return name


# the cube's faces: (normal axis, sign) with its four corners
_CUBE = (
    ((1, 1, -1), (1, 1, 1), (1, -1, 1), (1, -1, -1)),
    ((-1, 1, 1), (-1, 1, -1), (-1, -1, -1), (-1, -1, 1)),
    ((-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)),
    ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)),
    ((-1, 1, -1), (1, 1, -1), (1, -1, -1), (-1, -1, -1)),
    ((1, 1, 1), (-1, 1, 1), (-1, -1, 1), (1, -1, 1)),
)


def _direction_cube(gl, q=1.0, split=3):
    """A cube around the origin, each face split into ``split`` x ``split`` quads, whose
    texture coordinates are the corners' directions (times q, with q as the fourth)."""
    for corners in _CUBE:
        a, b, c, d = (np.array(p, np.float64) for p in corners)
        gl.glBegin(gl.GL_QUADS)
        for i in range(split):
            for j in range(split):
                for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                    u, v = (i + di) / split, (j + dj) / split
                    p = (a * (1 - u) + b * u) * (1 - v) + (d * (1 - u) + c * u) * v
                    gl.glTexCoord4f(p[0] * q, p[1] * q, p[2] * q, q)
                    gl.glVertex3f(*p)
        gl.glEnd()


def _inside_view(gl, rx, ry):
    """A wide perspective from inside the cube, turned so that several faces show."""
    clear(gl)
    perspective(gl, 100.0, 1.0, 0.1, 10.0)
    gl.glRotatef(rx, 1, 0, 0)
    gl.glRotatef(ry, 0, 1, 0)
    gl.glScalef(2.0, 2.0, 2.0)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)


@scene(width=96, height=96)
def cubemap_inside_nearest(gl):
    _inside_view(gl, 25.0, 35.0)
    cube_texture(gl, gl.GL_NEAREST)
    _direction_cube(gl)


@scene(width=96, height=96)
def cubemap_inside_linear(gl):
    _inside_view(gl, -30.0, 130.0)
    cube_texture(gl, gl.GL_LINEAR)
    _direction_cube(gl)


@scene(width=96, height=96)
def cubemap_inside_back_faces(gl):
    """The other three faces (-x, -y, -z side), q = 2, GL_MODULATE on a colour."""
    _inside_view(gl, 40.0, 230.0)
    cube_texture(gl, gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glColor3f(0.9, 0.8, 1.0)
    _direction_cube(gl, q=2.0)


@scene(width=96, height=96)
def cubemap_texture_matrix(gl):
    """The texture matrix rotates (s, t, r) before the face is chosen."""
    _inside_view(gl, 20.0, 60.0)
    cube_texture(gl, gl.GL_NEAREST)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glRotatef(50.0, 0.3, 1.0, 0.2)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    _direction_cube(gl)


def _gen_str(gl, mode):
    for coord, enable in ((gl.GL_S, gl.GL_TEXTURE_GEN_S), (gl.GL_T, gl.GL_TEXTURE_GEN_T),
                          (gl.GL_R, gl.GL_TEXTURE_GEN_R)):
        gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, mode)
        gl.glEnable(enable)


def _sphere(gl, radius=1.0, slices=24, stacks=16):
    pos, nrm = sphere_rings(radius, slices, stacks)
    draw_rings(gl, pos, nrm)


@scene(width=96, height=96)
def cubemap_reflection_sphere(gl):
    """cubemap.c: a sphere with GL_REFLECTION_MAP s, t, r, linear faces, replace."""
    clear(gl)
    perspective(gl, 40.0, 1.0, 1.0, 20.0)
    gl.glTranslatef(0.0, 0.0, -3.6)
    gl.glRotatef(30.0, 1.0, 0.4, 0.0)
    cube_texture(gl, gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    _gen_str(gl, gl.GL_REFLECTION_MAP)
    _sphere(gl)


@scene(width=96, height=96)
def cubemap_normal_map_lit(gl):
    """GL_NORMAL_MAP on a lit sphere (GL_MODULATE), nearest faces, GL_NORMALIZE."""
    lit_view(gl, 96, 96, distance=3.6)
    light(gl, 0, position=(0.5, 0.8, 1.0, 0.0))
    material(gl, diffuse=(0.9, 0.9, 0.9, 1.0), specular=(0.4, 0.4, 0.4, 1.0), shininess=20.0)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glRotatef(-40.0, 0.0, 1.0, 0.3)
    cube_texture(gl, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    _gen_str(gl, gl.GL_NORMAL_MAP)
    _sphere(gl)


@scene(width=96, height=96)
def cubemap_reflection_texture_matrix(gl):
    """Reflection map through a rotating texture matrix (the 'reflective teapot'
    lectures' way of keeping the environment fixed), with a 2D texture also enabled:
    the cube map wins (GL 1.5 3.8.15)."""
    clear(gl)
    perspective(gl, 40.0, 1.0, 1.0, 20.0)
    gl.glTranslatef(0.0, 0.0, -3.4)
    gl.glRotatef(-20.0, 0.0, 1.0, 0.0)
    two_d = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, two_d)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(range(16)))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    cube_texture(gl, gl.GL_LINEAR, n=32)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glRotatef(20.0, 0.0, 1.0, 0.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    _gen_str(gl, gl.GL_REFLECTION_MAP)
    _sphere(gl, slices=30, stacks=20)


@scene(width=64, height=64)
def cubemap_incomplete(gl):
    """Five faces only (and a sixth of another size in the second sphere): the cube map
    is incomplete, so the unit samples the enabled complete 2D texture instead, then
    nothing (the colour)."""
    clear(gl)
    perspective(gl, 40.0, 1.0, 1.0, 20.0)
    gl.glTranslatef(-0.6, 0.0, -4.0)
    gl.glColor3f(0.8, 0.5, 0.2)
    two_d = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, two_d)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    bytes([255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255]))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    cube_texture(gl, gl.GL_NEAREST, faces=range(5))
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    _gen_str(gl, gl.GL_NORMAL_MAP)
    _sphere(gl, 0.5, 12, 8)
    gl.glDisable(gl.GL_TEXTURE_2D)
    cube_texture(gl, gl.GL_NEAREST, size_of=lambda f: 8 if f == 3 else 16)
    gl.glTranslatef(1.2, 0.0, 0.0)
    _sphere(gl, 0.5, 12, 8)


def mip_cube_texture(gl, min_filter, mag_filter=None, n=32):
    """A mipmapped cube map: every level of every face given, each level darker and
    with its own blue tint, so that the level chosen shows."""
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    for f in range(6):
        level, m = 0, n
        while m >= 1:
            img = face_image(f, m, cell=max(m // 4, 1)).astype(np.int64)
            img[..., :3] = img[..., :3] * (8 - level) // 8
            img[..., 2] = np.minimum(img[..., 2] + 30 * level, 255)
            gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, level, gl.GL_RGBA, m, m, 0, gl.GL_RGBA,
                            gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(img.astype(np.uint8)).tobytes())
            level, m = level + 1, m // 2
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MIN_FILTER, min_filter)
    gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MAG_FILTER,
                       gl.GL_LINEAR if mag_filter is None else mag_filter)
    return name


def _mip_spheres(gl):
    """Reflection-mapped spheres from near to far: magnified to strongly minified."""
    clear(gl)
    perspective(gl, 40.0, 1.0, 1.0, 60.0)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    _gen_str(gl, gl.GL_REFLECTION_MAP)
    for x, y, z in ((-0.9, 0.6, -3.5), (0.9, 0.7, -6.0), (-0.8, -1.0, -10.0), (1.5, -1.6, -16.0), (0.0, 0.0, -30.0)):
        gl.glPushMatrix()
        gl.glTranslatef(x, y, z)
        _sphere(gl, 1.0, 20, 14)
        gl.glPopMatrix()


@scene(width=96, height=96)
def cubemap_mipmap_linear(gl):
    mip_cube_texture(gl, gl.GL_LINEAR_MIPMAP_LINEAR)
    _mip_spheres(gl)


@scene(width=96, height=96)
def cubemap_mipmap_nearest(gl):
    mip_cube_texture(gl, gl.GL_NEAREST_MIPMAP_NEAREST, gl.GL_NEAREST)
    _mip_spheres(gl)


@scene(width=96, height=96)
def cubemap_min_mag_differ(gl):
    """Minification GL_LINEAR, magnification GL_NEAREST, no mipmaps: the level of
    detail only chooses the filter."""
    mip_cube_texture(gl, gl.GL_LINEAR, gl.GL_NEAREST, n=16)
    _mip_spheres(gl)


@scene(width=96, height=96)
def cubemap_mipmap_mag_nearest(gl):
    """A mip filter with a magnification filter of another kind (llvmpipe's float path
    with per-pixel levels of detail)."""
    mip_cube_texture(gl, gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_NEAREST, n=16)
    _mip_spheres(gl)


@scene(width=64, height=64)
def cubemap_points_lines(gl):
    """Points and wide lines take s, t, r too (their own setup of the fourth texture
    attribute)."""
    clear(gl)
    perspective(gl, 60.0, 1.0, 0.5, 10.0)
    gl.glTranslatef(0.0, 0.0, -2.5)
    cube_texture(gl, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    gl.glPointSize(3.0)
    gl.glLineWidth(2.0)
    dirs = [(np.cos(a) * np.cos(b), np.sin(b), np.sin(a) * np.cos(b))
            for a in np.linspace(0, 2 * np.pi, 13)[:-1] for b in (-0.9, -0.3, 0.3, 0.9)]
    gl.glBegin(gl.GL_POINTS)
    for d in dirs:
        gl.glTexCoord3f(*d)
        gl.glVertex3f(d[0], d[1], d[2] * 0.3)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_STRIP)
    for k in range(40):
        a = k * 0.31
        d = (np.cos(a), np.sin(1.7 * a) * 0.8, np.sin(a))
        gl.glTexCoord3f(*d)
        gl.glVertex3f(d[0] * 0.7, d[1] * 0.7, 0.0)
    gl.glEnd()


@scene(width=96, height=96)
def cubemap_mipmap_min_nearest(gl):
    """GL_NEAREST_MIPMAP_LINEAR with GL_LINEAR magnification (the other pairing)."""
    mip_cube_texture(gl, gl.GL_NEAREST_MIPMAP_LINEAR, gl.GL_LINEAR, n=16)
    _mip_spheres(gl)


@scene(width=64, height=64)
def cubemap_polygon_offset(gl):
    """A reflection-mapped sphere behind a polygon offset, outlined by the same sphere
    in GL_LINE mode (the offset record after the fourth texture coordinate)."""
    clear(gl)
    perspective(gl, 40.0, 1.0, 1.0, 20.0)
    gl.glTranslatef(0.0, 0.0, -3.5)
    gl.glRotatef(25.0, 1.0, 0.3, 0.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    cube_texture(gl, gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    _gen_str(gl, gl.GL_REFLECTION_MAP)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonOffset(2.0, 4.0)
    gl.glColor3f(1.0, 0.9, 0.8)
    _sphere(gl, 1.0, 14, 10)
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glDisable(gl.GL_TEXTURE_CUBE_MAP)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glColor3f(0.1, 0.1, 0.1)
    _sphere(gl, 1.0, 14, 10)


@scene(width=96, height=64)
def cubemap_display_list(gl):
    """A display list holding the cube map's faces (unpacked at compile time), its
    binding, the enables and texgen modes and a sphere, called under two modelviews
    (the reflection follows each)."""
    clear(gl)
    perspective(gl, 40.0, 1.5, 1.0, 20.0)
    gl.glTranslatef(0.0, 0.0, -4.5)
    name = gl.glGenTextures(1)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    cube_texture(gl, gl.GL_LINEAR, name=name)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    _gen_str(gl, gl.GL_REFLECTION_MAP)
    _sphere(gl, 0.9, 16, 12)
    gl.glEndList()
    gl.glPushMatrix()
    gl.glTranslatef(-1.1, 0.0, 0.0)
    gl.glCallList(lst)
    gl.glPopMatrix()
    gl.glTranslatef(1.1, 0.0, 0.0)
    gl.glRotatef(70.0, 0.0, 1.0, 0.0)
    gl.glCallList(lst)
