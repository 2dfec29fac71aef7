"""Texture coordinate generation: the Red Book's texgen.c contour stripes (object and eye
linear, a plane change between objects, an eye plane set under one modelview and drawn
under another, glTexGen in a display list replayed under a moved modelview), sphere
mapping on lit and unlit spheres (GL_NORMALIZE and a scaled modelview), reflection and
normal maps, projective texturing (q generated) through the texture matrix, and
glPushAttrib(GL_TEXTURE_BIT) around a mode change.

Images are made with numpy and handed to GL as bytes, so both renderers receive identical
data; the meshes are _geometry's spheres (GL only: no GLU, no GLUT).
"""
import numpy as np

from conformance.scenes import scene
from conformance.scenes._common import clear, light, lit_view, material, perspective
from conformance.scenes._geometry import draw_rings, sphere_rings
from conformance.scenes.texture import texture     # (the helper that makes and binds a texture)


def stripes(n=32):
    """texgen.c's stripeImage as a 2D image n x 2: red for texels 0-4, green after, with
    a blue ramp so that every texel differs (linear filtering shows its weights)."""
    img = np.zeros((2, n, 4), np.uint8)
    j = np.arange(n)
    img[..., 0] = np.where(j <= 4, 255, 0)
    img[..., 1] = np.where(j > 4, 255, 0)
    img[..., 2] = (j * 7) % 256
    img[1, :, 2] = 255 - img[0, :, 2]
    img[..., 3] = 255
    return img


def env_image(n=32, cell=4):
    """An environment map: a checker of ``cell`` texels in red over smooth green and blue
    ramps, so that sphere-map coordinates show."""
    y, x = np.mgrid[0:n, 0:n]
    img = np.empty((n, n, 4), np.uint8)
    img[..., 0] = (((x // cell) + (y // cell)) % 2) * 220 + 20
    img[..., 1] = (x * 255) // (n - 1)
    img[..., 2] = (y * 255) // (n - 1)
    img[..., 3] = 255
    return img


def _gen(gl, coord, mode, plane=None, pname=None):
    gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, mode)
    if plane is not None:
        gl.glTexGenfv(coord, pname or (gl.GL_OBJECT_PLANE if mode == gl.GL_OBJECT_LINEAR else gl.GL_EYE_PLANE),
                      list(plane))


def _gen_st(gl, s_mode, t_mode):
    """Generate s and t by the (plane-less) modes ``s_mode``, ``t_mode``."""
    _gen(gl, gl.GL_S, s_mode)
    _gen(gl, gl.GL_T, t_mode)
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glEnable(gl.GL_TEXTURE_GEN_T)


def _unlit_env(gl, filt, s_mode, t_mode, x=0.0):
    """An unlit perspective view 4 units away (shifted by ``x``), the environment image
    replacing the colour, s and t generated."""
    clear(gl)
    perspective(gl, 40.0, 1.0, 1.0, 20.0)
    gl.glTranslatef(x, 0.0, -4.0)
    texture(gl, env_image(), filt=filt)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    _gen_st(gl, s_mode, t_mode)


def _sphere(gl, radius=1.0, slices=18, stacks=12):
    pos, nrm = sphere_rings(radius, slices, stacks)
    draw_rings(gl, pos, nrm)


def _contour_view(gl):
    """texgen.c's set-up: lit, GL_MODULATE, linear stripes repeating along s."""
    lit_view(gl, 112, 112, distance=5.0, fovy=45.0)
    light(gl, 0, position=(0.4, 0.6, 1.0, 0.0))
    material(gl, diffuse=(0.9, 0.9, 0.9, 1.0), specular=(0.5, 0.5, 0.5, 1.0), shininess=25.0)
    texture(gl, stripes(), filt=gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)


@scene(width=112, height=112)
def texgen_contour_object(gl):
    """Object-linear s (texgen.c's slanted plane) and t on two spheres under rotations, the
    plane of s changed between them; the stripes follow the objects."""
    _contour_view(gl)
    _gen(gl, gl.GL_S, gl.GL_OBJECT_LINEAR, (1.0, 1.0, 1.0, 0.0))
    _gen(gl, gl.GL_T, gl.GL_OBJECT_LINEAR, (0.0, 0.5, 0.25, 0.3))
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glEnable(gl.GL_TEXTURE_GEN_T)
    gl.glPushMatrix()
    gl.glTranslatef(-0.95, 0.4, 0.0)
    gl.glRotatef(45.0, 0.0, 0.0, 1.0)
    gl.glRotatef(-60.0, 1.0, 0.0, 0.0)
    _sphere(gl, 0.9)
    gl.glPopMatrix()
    _gen(gl, gl.GL_S, gl.GL_OBJECT_LINEAR, (2.5, 0.0, -0.7, 0.15))      # texgen.c's 'x'/'s' keys
    gl.glTranslatef(1.0, -0.5, 0.0)
    gl.glRotatef(70.0, 0.0, 1.0, 0.0)
    _sphere(gl, 0.9)


@scene(width=112, height=112)
def texgen_contour_eye(gl):
    """Eye-linear s: the eye plane is taken through the inverse of the modelview current at
    glTexGen (a rotated and scaled one), then the spheres are drawn under other matrices,
    so the stripes stay fixed in eye space; the second plane comes from a display list
    replayed under a translated modelview; directional lighting runs in eye space (texgen
    needs eye coordinates)."""
    _contour_view(gl)
    gl.glPushMatrix()
    gl.glRotatef(30.0, 0.0, 0.0, 1.0)
    gl.glScalef(1.0, 2.0, 1.0)
    _gen(gl, gl.GL_S, gl.GL_EYE_LINEAR, (1.0, 1.0, 1.0, 0.0))
    gl.glPopMatrix()
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glPushMatrix()
    gl.glTranslatef(-0.95, 0.45, 0.0)
    gl.glRotatef(50.0, 1.0, 1.0, 0.0)
    _sphere(gl, 0.85)
    gl.glPopMatrix()
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    _gen(gl, gl.GL_S, gl.GL_EYE_LINEAR, (0.0, 3.0, 1.0, 0.5))
    gl.glEndList()
    gl.glPushMatrix()
    gl.glTranslatef(0.3, -0.2, 0.0)
    gl.glCallList(lst)
    gl.glPopMatrix()
    gl.glTranslatef(0.95, -0.5, 0.0)
    gl.glRotatef(-40.0, 0.0, 1.0, 0.0)
    _sphere(gl, 0.85)


@scene(width=112, height=112)
def texgen_sphere_map_lit(gl):
    """Sphere-mapped s and t on a lit sphere seen in perspective (the reflection of the eye
    vector, m = 2 sqrt(rx^2 + ry^2 + (rz+1)^2)), and on a sphere under a non-uniform scale
    with GL_NORMALIZE; GL_MODULATE with the lit colour, specular included."""
    lit_view(gl, 112, 112, distance=4.5, fovy=45.0)
    light(gl, 0, position=(0.5, 0.8, 1.0, 0.0), specular=(1.0, 1.0, 1.0, 1.0))
    material(gl, diffuse=(0.8, 0.8, 0.8, 1.0), specular=(0.6, 0.6, 0.6, 1.0), shininess=40.0)
    texture(gl, env_image(), filt=gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    _gen_st(gl, gl.GL_SPHERE_MAP, gl.GL_SPHERE_MAP)
    gl.glPushMatrix()
    gl.glTranslatef(-0.8, 0.5, 0.0)
    gl.glRotatef(-30.0, 1.0, 0.0, 0.0)
    _sphere(gl, 0.95, 20, 14)
    gl.glPopMatrix()
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glTranslatef(0.75, -0.55, 0.3)
    gl.glRotatef(35.0, 0.0, 1.0, 1.0)
    gl.glScalef(1.3, 0.8, 1.0)
    _sphere(gl, 0.8, 20, 14)


@scene(width=96, height=96)
def texgen_sphere_map_unlit(gl):
    """GL_REPLACE: the environment map alone on an unlit sphere (normals transformed for
    texgen though lighting is off), with GL_RESCALE_NORMAL under a uniform scale; r and q
    are not generated and keep the current glTexCoord4f's (q = 1.25 divides s and t)."""
    _unlit_env(gl, gl.GL_NEAREST, gl.GL_SPHERE_MAP, gl.GL_SPHERE_MAP)
    gl.glEnable(gl.GL_RESCALE_NORMAL)
    gl.glTexCoord4f(0.0, 0.0, 0.0, 1.25)
    gl.glRotatef(20.0, 1.0, 0.0, 0.0)
    gl.glScalef(1.4, 1.4, 1.4)
    _sphere(gl, 0.9, 22, 14)


@scene(width=96, height=96)
def texgen_reflection_normal_map(gl):
    """GL 1.3's GL_REFLECTION_MAP for s and GL_NORMAL_MAP for t on an unlit sphere, scaled
    into [0, 1] by the texture matrix."""
    _unlit_env(gl, gl.GL_LINEAR, gl.GL_REFLECTION_MAP, gl.GL_NORMAL_MAP, x=0.2)
    gl.glRotatef(25.0, 1.0, 1.0, 0.0)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(0.5, 0.5, 0.0)
    gl.glScalef(0.5, 0.5, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    _sphere(gl, 1.1, 22, 14)


@scene(width=112, height=112)
def texgen_projective_texture_matrix(gl):
    """A projected texture: s, t and q eye-linear from a projector's planes (q varies, so
    the texture divides), through a texture matrix that scales and biases into [0, 1];
    on a lit floor and a sphere in perspective, with the texture clamped."""
    lit_view(gl, 112, 112, distance=5.0, fovy=45.0)
    light(gl, 0, position=(0.0, 1.0, 1.0, 0.0))
    texture(gl, env_image(32, 8), filt=gl.GL_LINEAR, wrap=gl.GL_CLAMP_TO_EDGE)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glRotatef(25.0, 1.0, 0.0, 0.0)
    _gen(gl, gl.GL_S, gl.GL_EYE_LINEAR, (1.0, 0.0, 0.3, 0.0))
    _gen(gl, gl.GL_T, gl.GL_EYE_LINEAR, (0.0, 1.0, 0.2, 0.0))
    _gen(gl, gl.GL_Q, gl.GL_EYE_LINEAR, (0.1, 0.0, -0.4, 1.6))
    for e in (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_Q):
        gl.glEnable(e)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(0.5, 0.5, 0.0)
    gl.glScalef(0.5, 0.5, 1.0)
    gl.glRotatef(15.0, 0.0, 0.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0.0, 1.0, 0.0)
    for x, z in ((-2.0, 1.5), (2.0, 1.5), (2.0, -2.5), (-2.0, -2.5)):
        gl.glVertex3f(x, -1.0, z)
    gl.glEnd()
    gl.glTranslatef(0.3, 0.0, -0.4)
    _sphere(gl, 0.8, 18, 12)


@scene(width=96, height=96)
def texgen_push_attrib(gl):
    """glPushAttrib(GL_TEXTURE_BIT) saves the modes, planes and enables: a sphere drawn with
    a sphere map and no t generation inside, then the object-linear stripes again after
    glPopAttrib; GL_ENABLE_BIT restores a disabled GL_TEXTURE_GEN_S."""
    _contour_view(gl)
    _gen(gl, gl.GL_S, gl.GL_OBJECT_LINEAR, (1.0, 1.0, 1.0, 0.0))
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glPushAttrib(gl.GL_TEXTURE_BIT)
    _gen(gl, gl.GL_S, gl.GL_SPHERE_MAP)
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, [0.0, 4.0, 0.0, 0.0])
    gl.glPushMatrix()
    gl.glTranslatef(-0.9, 0.5, 0.0)
    _sphere(gl, 0.8)
    gl.glPopMatrix()
    gl.glPopAttrib()
    gl.glPushAttrib(gl.GL_ENABLE_BIT)
    gl.glDisable(gl.GL_TEXTURE_GEN_S)
    gl.glPopAttrib()
    gl.glTranslatef(0.9, -0.5, 0.0)
    gl.glRotatef(60.0, 1.0, 0.0, 0.0)
    _sphere(gl, 0.8)
