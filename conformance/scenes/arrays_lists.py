"""Vertex arrays, display lists, and freeglut/libGLU geometry drawn through them.

The GLUT solids come from ``pyfixedgl.GLUT.shapes`` drawing through the scene's GL
namespace (freeglut's exact arrays and glDrawElements calls, checked against the real
freeglut in tests/test_glut_shapes.py), so on Mesa they are plain PyOpenGL calls.
"""
import numpy as np

from conformance.scenes import scene
from conformance.scenes._common import clear, light, lit_view, material, ortho
from conformance.scenes._geometry import sphere_rings
from conformance.scenes.primitives import MODE_VERTICES, color

MATERIALS = [  # (ambient, diffuse, specular, shininess): red-book style
    ((0.0, 0.0, 0.0, 1.0), (0.1, 0.5, 0.8, 1.0), (0.0, 0.0, 0.0, 1.0), 0.0),
    ((0.0, 0.0, 0.0, 1.0), (0.1, 0.5, 0.8, 1.0), (1.0, 1.0, 1.0, 1.0), 5.0),
    ((0.7, 0.7, 0.7, 1.0), (0.1, 0.5, 0.8, 1.0), (1.0, 1.0, 1.0, 1.0), 100.0),
    ((0.8, 0.8, 0.2, 1.0), (0.8, 0.3, 0.1, 1.0), (0.3, 0.3, 0.3, 1.0), 20.0),
]


def _shapes(gl):
    import pyfixedgl.GLUT.shapes as shapes

    def call(name, *args):
        getattr(shapes, name)(*args, gl=gl)
    return call


def _sphere_arrays(slices=20, stacks=12):
    p, n = sphere_rings(0.8, slices, stacks)
    pos = p.reshape(-1, 3).astype(np.float32)
    nrm = n.reshape(-1, 3).astype(np.float32)
    w = slices + 1
    idx = []
    for i in range(stacks):
        for j in range(slices):
            a, b = i * w + j, (i + 1) * w + j
            idx += [a, b, b + 1, a + 1]          # CCW quads seen from outside
    return pos, nrm, np.array(idx, np.uint16)


# ------------------------------------------------------------------ vertex arrays
@scene(width=96, height=96)
def arrays_draw_arrays_every_mode(gl):
    """glDrawArrays for each glBegin mode from float vertex and colour arrays."""
    clear(gl, depth=False)
    ortho(gl)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    for k, (mode, verts) in enumerate(MODE_VERTICES.items()):
        gl.glViewport(32 * (k % 3), 32 * (k // 3), 32, 32)
        v = np.array(verts, np.float32)
        c = np.array([color(i) for i in range(len(verts))], np.float32)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, v)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, c)
        gl.glDrawArrays(getattr(gl, "GL_" + mode), 0, len(verts))
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


@scene(width=96, height=96)
def arrays_draw_elements_lit_sphere(gl):
    """An indexed lit sphere of quads (glDrawElements splits quads 1-3), partly clipped."""
    lit_view(gl, 96, 96, distance=2.5)
    light(gl, 0, position=(1.0, 1.0, 2.0, 0.0))
    material(gl, specular=(1, 1, 1, 1), shininess=30.0, diffuse=(0.8, 0.4, 0.2, 1.0))
    pos, nrm, idx = _sphere_arrays()
    gl.glTranslatef(0.55, 0.0, 0.0)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    gl.glNormalPointer(gl.GL_FLOAT, 0, nrm)
    gl.glDrawElements(gl.GL_QUADS, len(idx), gl.GL_UNSIGNED_SHORT, idx)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


@scene(width=96, height=96)
def arrays_color_material_ubyte(gl):
    """Unsigned-byte colour array with GL_COLOR_MATERIAL (alpha from the array) and blending."""
    lit_view(gl, 96, 96, distance=2.5, global_ambient=(0.2, 0.2, 0.2, 1.0))
    light(gl, 0, position=(0.0, 0.5, 1.0, 0.0))
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    pos, nrm, idx = _sphere_arrays(16, 10)
    col = (np.abs(nrm) * 255).astype(np.uint8)
    rgba = np.concatenate([col, np.full((len(col), 1), 170, np.uint8)], axis=1)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    gl.glNormalPointer(gl.GL_FLOAT, 0, nrm)
    gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, rgba)
    gl.glDrawElements(gl.GL_QUADS, len(idx), gl.GL_UNSIGNED_SHORT, idx)
    for a in (gl.GL_COLOR_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_VERTEX_ARRAY):
        gl.glDisableClientState(a)


@scene(width=64, height=64)
def arrays_interleaved_c3f_v3f(gl):
    """glInterleavedArrays(GL_C3F_V3F) and glArrayElement inside glBegin/glEnd."""
    clear(gl, depth=False)
    ortho(gl)
    data = np.array([[1, 0, 0, -0.9, -0.9, 0], [0, 1, 0, 0.8, -0.7, 0], [0, 0, 1, 0.1, 0.9, 0],
                     [1, 1, 0, -0.9, 0.2, 0], [0, 1, 1, -0.2, 0.95, 0]], np.float32)
    gl.glInterleavedArrays(gl.GL_C3F_V3F, 0, data)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glBegin(gl.GL_LINES)
    for i in (3, 4, 4, 0):
        gl.glArrayElement(i)
    gl.glEnd()
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


# ------------------------------------------------------------------ display lists
def _list_spheres(gl, mode):
    """One sphere list called four times with different materials (a red-book pattern)."""
    lit_view(gl, 128, 128, distance=6.0, global_ambient=(0.1, 0.1, 0.1, 1.0))
    light(gl, 0, position=(2.0, 3.0, 4.0, 1.0), specular=(1, 1, 1, 1))
    shapes = _shapes(gl)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, mode)
    shapes("glutSolidSphere", 0.8, 18, 12)
    gl.glEndList()
    for k, (amb, dif, spec, shin) in enumerate(MATERIALS):
        gl.glPushMatrix()
        gl.glTranslatef(-1.0 + 2.0 * (k % 2), -1.0 + 2.0 * (k // 2), 0.0)
        material(gl, ambient=amb, diffuse=dif, specular=spec, shininess=shin)
        gl.glCallList(lst)
        gl.glPopMatrix()


@scene(width=128, height=128)
def dlist_sphere_materials(gl):
    _list_spheres(gl, gl.GL_COMPILE)


@scene(width=128, height=128)
def dlist_compile_and_execute(gl):
    _list_spheres(gl, gl.GL_COMPILE_AND_EXECUTE)


@scene(width=128, height=128)
def dlist_teapot_nested_calllists(gl):
    """A teapot list called from another list, and glCallLists with a list base."""
    lit_view(gl, 128, 128, distance=5.0)
    light(gl, 0, position=(-1.0, 2.0, 3.0, 0.0))
    material(gl, diffuse=(0.3, 0.7, 0.4, 1.0), specular=(0.8, 0.8, 0.8, 1.0), shininess=40.0)
    shapes = _shapes(gl)
    base = gl.glGenLists(3)
    gl.glNewList(base, gl.GL_COMPILE)
    shapes("glutSolidTeapot", 0.6)
    gl.glEndList()
    gl.glNewList(base + 1, gl.GL_COMPILE)
    gl.glPushMatrix()
    gl.glTranslatef(-0.9, 0.6, 0.0)
    gl.glCallList(base)
    gl.glPopMatrix()
    gl.glEndList()
    gl.glNewList(base + 2, gl.GL_COMPILE)
    gl.glPushMatrix()
    gl.glTranslatef(0.8, -0.6, 0.0)
    gl.glRotatef(40.0, 0.0, 1.0, 0.0)
    gl.glCallList(base)
    gl.glPopMatrix()
    gl.glEndList()
    gl.glListBase(base)
    gl.glCallLists(2, gl.GL_UNSIGNED_BYTE, bytes([1, 2]))


@scene(width=96, height=96)
def dlist_materials_in_begin_end(gl):
    """glMaterial between vertices inside a list (per-vertex material), flat and smooth."""
    lit_view(gl, 96, 96, distance=3.0)
    light(gl, 0, position=(0.0, 0.0, 1.0, 0.0))
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    gl.glNormal3f(0.0, 0.0, 1.0)
    for i in range(8):
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, list(color(i)) + [1.0])
        gl.glVertex3f(-0.9 + 0.25 * i, -0.5 if i % 2 else 0.5, 0.0)
    gl.glEnd()
    gl.glEndList()
    gl.glCallList(lst)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glTranslatef(0.1, -0.35, 0.2)
    gl.glCallList(lst)


@scene(width=96, height=96)
def dlist_state_and_color_material(gl):
    """State commands inside a list (enables, colour material, matrices) and glColor outside
    Begin/End recorded in the list."""
    lit_view(gl, 96, 96, distance=3.0)
    light(gl, 0, position=(0.5, 0.5, 1.0, 0.0))
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE)
    gl.glColor3f(0.9, 0.2, 0.2)
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0.0, 0.0, 1.0)
    for x, y in ((-0.8, -0.8), (0.0, -0.8), (0.0, 0.0), (-0.8, 0.0)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glColor3f(0.2, 0.3, 0.9)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0.1, 0.1), (0.8, 0.1), (0.8, 0.8), (0.1, 0.8)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glEndList()
    gl.glCallList(lst)
    gl.glCallList(lst)          # the list's rotation accumulates


# ------------------------------------------------------------------ freeglut and libGLU solids
@scene(width=160, height=120)
def glut_solids_lit(gl):
    """Teapot, torus, cone, cube, icosahedron: freeglut's arrays through the pipeline."""
    lit_view(gl, 160, 120, distance=7.0, global_ambient=(0.15, 0.15, 0.15, 1.0))
    light(gl, 0, position=(3.0, 4.0, 5.0, 0.0), specular=(1, 1, 1, 1))
    material(gl, diffuse=(0.7, 0.6, 0.3, 1.0), specular=(0.9, 0.9, 0.9, 1.0), shininess=60.0)
    gl.glEnable(gl.GL_NORMALIZE)
    shapes = _shapes(gl)
    for (x, y), (name, args) in zip(((-2.2, 1.0), (0.0, 1.0), (2.2, 1.0), (-1.2, -1.2), (1.2, -1.2)),
                                    (("glutSolidTeapot", (0.8,)), ("glutSolidTorus", (0.3, 0.7, 12, 24)),
                                     ("glutSolidCone", (0.7, 1.4, 16, 6)), ("glutSolidCube", (1.1,)),
                                     ("glutSolidIcosahedron", ()))):
        gl.glPushMatrix()
        gl.glTranslatef(x, y, 0.0)
        gl.glRotatef(-60.0, 1.0, 0.0, 0.0)
        gl.glRotatef(25.0, 0.0, 0.0, 1.0)
        shapes(name, *args)
        gl.glPopMatrix()


@scene(width=128, height=96)
def glut_wire_shapes(gl):
    """Wire sphere, torus and teapot (lines through glDrawElements / GL_LINE_LOOP arrays)."""
    clear(gl)
    lit_view(gl, 128, 96, distance=6.0)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(0.9, 0.9, 0.5)
    shapes = _shapes(gl)
    for x, (name, args) in zip((-2.0, 0.0, 2.0), (("glutWireSphere", (0.8, 12, 8)),
                                                 ("glutWireTorus", (0.25, 0.6, 8, 16)),
                                                 ("glutWireTeapot", (0.7,)))):
        gl.glPushMatrix()
        gl.glTranslatef(x, 0.0, 0.0)
        gl.glRotatef(30.0, 1.0, 0.0, 0.0)
        shapes(name, *args)
        gl.glPopMatrix()


@scene(width=96, height=96)
def unlit_constant_color_perspective(gl):
    """Lighting off and the colour set outside Begin/End: the fragment shader reads the
    current colour as a constant (no interpolation), for quads, lines and points in
    perspective, at a colour that sits on a rounding tie (0.9 * 255 = 229.5)."""
    clear(gl)
    from conformance.scenes._common import perspective
    perspective(gl, 50.0, 1.0, 1.0, 20.0)
    gl.glTranslatef(0.0, 0.0, -4.0)
    gl.glRotatef(60.0, 1.0, 0.0, 0.0)
    gl.glColor3f(0.9, 0.5, 0.3)
    gl.glBegin(gl.GL_QUADS)
    for x0 in (-2.0, -0.5, 1.0):
        gl.glVertex3f(x0, -1.5, 0.0); gl.glVertex3f(x0 + 1.2, -1.5, 0.0)
        gl.glVertex3f(x0 + 1.3, 1.5, 0.3); gl.glVertex3f(x0 - 0.1, 1.5, 0.3)
    gl.glEnd()
    gl.glColor3f(0.1, 0.9, 0.5)
    gl.glBegin(gl.GL_LINE_LOOP)
    for x, y in ((-1.8, -1.8), (1.8, -1.6), (1.6, 1.9), (-1.5, 1.7)):
        gl.glVertex3f(x, y, 0.6)
    gl.glEnd()
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    for k in range(9):
        gl.glVertex3f(-1.6 + 0.4 * k, 0.2 * k - 0.8, 0.8)
    gl.glEnd()
