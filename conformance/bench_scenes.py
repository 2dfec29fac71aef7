"""Benchmark scenes: one frame each, drawn through any GL namespace.

A scene is ``draw(gl, glu, glut)``: ``gl`` has PyOpenGL's GL names (``OpenGL.GL`` on Mesa,
``pyfixedgl.GL`` here, wrapped in ``conformance.scenes.GLNamespace`` so the clear colour
is known), ``glu`` PyOpenGL's GLU names and ``glut`` the ``pyfixedgl.GLUT.shapes``
functions bound to ``gl`` (freeglut's exact geometry through either GL).  Work that a
real program does once -- building numpy meshes, compiling a display list -- goes
through ``once(gl, key, build)`` and is paid by the first frame only.

``SCENES`` maps a name to a :class:`BenchScene`; ``params`` are the factory's keyword
arguments (the scaling runs vary them: triangles, pixels, lights).
"""
import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

SCENES = {}


@dataclass(frozen=True)
class BenchScene:
    name: str
    factory: Callable           # factory(width, height, **params) -> draw(gl, glu, glut)
    width: int
    height: int
    immediate: bool             # bound by per-call overhead (the <= 0.5x goal)
    description: str
    params: dict = field(default_factory=dict)
    quick: bool = True          # part of the --quick set
    triangles: Callable = None  # params -> triangles per frame (for the table)


def bench_scene(width, height, immediate=False, quick=True, triangles=None, **params):
    def register(factory):
        doc = (factory.__doc__ or "").strip().splitlines()
        SCENES[factory.__name__] = BenchScene(factory.__name__, factory, width, height,
                                              immediate, doc[0] if doc else "", params,
                                              quick, triangles)
        return factory
    return register


def once(gl, key, build):
    """``build()`` the first time ``key`` is asked for on this namespace (= this context)."""
    memo = gl.__dict__.setdefault("_bench_memo", {})
    if key not in memo:
        memo[key] = build()
    return memo[key]


# --------------------------------------------------------------------------- helpers
def _camera(gl, glu, width, height, distance=5.0, fovy=40.0, near=1.0, far=20.0):
    gl.glViewport(0, 0, width, height)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(fovy, width / height, near, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(0.0, 0.0, distance, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def _clear(gl, rgba=(0.0, 0.0, 0.0, 0.0), depth=True):
    gl.glClearColor(*rgba)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | (gl.GL_DEPTH_BUFFER_BIT if depth else 0))
    (gl.glEnable if depth else gl.glDisable)(gl.GL_DEPTH_TEST)


def sphere_strips(radius, slices, stacks):
    """Quad strips of a sphere, one list of (nx, ny, nz, x, y, z) Python floats per stack."""
    theta = np.linspace(0.0, np.pi, stacks + 1)
    phi = np.linspace(0.0, 2.0 * np.pi, slices + 1)
    st, ct = np.sin(theta)[:, None], np.cos(theta)[:, None]
    n = np.stack(np.broadcast_arrays(st * np.cos(phi), st * np.sin(phi), ct + 0 * phi), -1)
    strips = []
    for i in range(stacks):
        pair = np.stack([n[i], n[i + 1]], axis=1).reshape(-1, 3)   # row i, row i+1 per column
        strips.append([tuple(v) + tuple(radius * c for c in v) for v in pair.tolist()])
    return strips


def draw_strips(gl, strips):
    """Immediate mode: glBegin(GL_QUAD_STRIP), glNormal3f + glVertex3f per vertex."""
    begin, end, normal, vertex = gl.glBegin, gl.glEnd, gl.glNormal3f, gl.glVertex3f
    mode = gl.GL_QUAD_STRIP
    for strip in strips:
        begin(mode)
        for nx, ny, nz, x, y, z in strip:
            normal(nx, ny, nz)
            vertex(x, y, z)
        end()


def sphere_mesh(n_triangles, radius=1.0):
    """Indexed sphere of about ``n_triangles`` (GL_TRIANGLES, uint32 indices, float32)."""
    stacks = max(2, int(round(math.sqrt(n_triangles / 4.0))))
    slices = 2 * stacks
    theta = np.linspace(0.0, np.pi, stacks + 1)
    phi = np.linspace(0.0, 2.0 * np.pi, slices + 1)
    st, ct = np.sin(theta)[:, None], np.cos(theta)[:, None]
    n = np.stack(np.broadcast_arrays(st * np.cos(phi), st * np.sin(phi), ct + 0 * phi), -1)
    nrm = np.ascontiguousarray(n.reshape(-1, 3), np.float32)
    pos = np.ascontiguousarray(radius * nrm, np.float32)
    cols = slices + 1
    i, j = np.meshgrid(np.arange(stacks), np.arange(slices), indexing="ij")
    a = (i * cols + j).ravel()
    b, c, d = a + cols, a + cols + 1, a + 1
    idx = np.stack([a, b, c, a, c, d], axis=1).reshape(-1).astype(np.uint32)
    return pos, nrm, idx


def _mesh_triangles(p):
    stacks = max(2, int(round(math.sqrt(p["n_triangles"] / 4.0))))
    return 4 * stacks * stacks


def _white_light(gl, index=0, position=(1.0, 1.0, 1.0, 0.0)):
    lt = gl.GL_LIGHT0 + index
    gl.glLightfv(lt, gl.GL_POSITION, list(position))
    gl.glLightfv(lt, gl.GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    gl.glLightfv(lt, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    gl.glEnable(lt)


# --------------------------------------------------------------------------- 1
@bench_scene(400, 400, immediate=True, slices=128, stacks=128,
             triangles=lambda p: 2 * p["slices"] * p["stacks"])
def lightmaterial(width, height, slices, stacks):
    """Lecture lightmaterial: one light, ambient/diffuse/specular/shininess, immediate-mode sphere."""
    def draw(gl, glu, glut):
        strips = once(gl, "sphere", lambda: sphere_strips(1.2, slices, stacks))
        _clear(gl)
        gl.glShadeModel(gl.GL_SMOOTH)
        _camera(gl, glu, width, height)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [1.0, 1.0, 1.0, 0.0])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, [0.1, 0.1, 0.1, 1.0])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, [0.2, 0.1, 0.05, 1.0])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.8, 0.4, 0.1, 1.0])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 50.0)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        draw_strips(gl, strips)
    return draw


# --------------------------------------------------------------------------- 2
_EIGHT_LIGHTS = [
    # directional, dim white
    dict(position=(0.0, 0.0, 1.0, 0.0), diffuse=(0.3, 0.3, 0.3, 1.0), specular=(0.3, 0.3, 0.3, 1.0)),
    # positional, linear attenuation, red
    dict(position=(2.0, 1.5, 2.0, 1.0), diffuse=(0.9, 0.2, 0.2, 1.0), specular=(1.0, 0.6, 0.6, 1.0),
         linear_attenuation=0.25),
    # positional, quadratic attenuation, green
    dict(position=(-2.0, 1.0, 1.5, 1.0), diffuse=(0.2, 0.9, 0.3, 1.0), specular=(0.6, 1.0, 0.6, 1.0),
         constant_attenuation=0.5, quadratic_attenuation=0.1),
    # spot, narrow, blue
    dict(position=(0.0, 3.0, 2.0, 1.0), diffuse=(0.3, 0.4, 1.0, 1.0), specular=(0.8, 0.8, 1.0, 1.0),
         spot_direction=(0.0, -1.0, -0.7), spot_cutoff=25.0, spot_exponent=10.0),
    # spot, wide, attenuated, yellow
    dict(position=(-2.5, -2.0, 2.0, 1.0), diffuse=(0.9, 0.8, 0.2, 1.0), specular=(1.0, 1.0, 0.5, 1.0),
         spot_direction=(1.0, 0.8, -0.8), spot_cutoff=40.0, spot_exponent=2.0,
         linear_attenuation=0.1),
    # directional, from below, cyan
    dict(position=(0.3, -1.0, 0.4, 0.0), diffuse=(0.1, 0.5, 0.5, 1.0), specular=(0.2, 0.4, 0.4, 1.0),
         ambient=(0.05, 0.05, 0.05, 1.0)),
    # positional, magenta, strong specular
    dict(position=(1.5, -1.5, 2.5, 1.0), diffuse=(0.6, 0.1, 0.6, 1.0), specular=(1.0, 1.0, 1.0, 1.0)),
    # spot, soft edge, orange, quadratic
    dict(position=(2.5, 0.0, 1.0, 1.0), diffuse=(1.0, 0.5, 0.1, 1.0), specular=(1.0, 0.7, 0.4, 1.0),
         spot_direction=(-1.0, 0.0, -0.3), spot_cutoff=60.0, spot_exponent=30.0,
         quadratic_attenuation=0.05),
]


def _set_light(gl, index, params):
    lt = gl.GL_LIGHT0 + index
    for key, value in params.items():
        pname = getattr(gl, "GL_" + key.upper())
        if isinstance(value, float):
            gl.glLightf(lt, pname, value)
        else:
            gl.glLightfv(lt, pname, list(value))
    gl.glEnable(lt)


def _eight_lights_setup(gl, glu, width, height, n_lights):
    """Scene 2's state: camera, light model, the first ``n_lights`` lights, material."""
    _clear(gl, (0.05, 0.05, 0.1, 0.0))
    _camera(gl, glu, width, height)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_TRUE)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.1, 0.1, 0.1, 1.0])
    for i in range(n_lights):
        _set_light(gl, i, _EIGHT_LIGHTS[i])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, [0.3, 0.3, 0.3, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.7, 0.7, 0.7, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.9, 0.9, 0.9, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, [0.02, 0.02, 0.05, 1.0])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30.0)
    gl.glEnable(gl.GL_LIGHTING)


@bench_scene(400, 400, immediate=True, slices=96, stacks=64, n_lights=8,
             triangles=lambda p: 2 * p["slices"] * p["stacks"])
def eight_lights(width, height, slices, stacks, n_lights):
    """Eight mixed lights (spot, attenuation, local viewer, separate specular), 96x64 sphere."""
    def draw(gl, glu, glut):
        strips = once(gl, "sphere", lambda: sphere_strips(1.4, slices, stacks))
        _eight_lights_setup(gl, glu, width, height, n_lights)
        draw_strips(gl, strips)
    return draw


# --------------------------------------------------------------------------- 3
def _material_table(n):
    mats = []
    for i in range(n):
        h = i / n * 2.0 * math.pi
        rgb = [0.5 + 0.45 * math.cos(h + k * 2.0 * math.pi / 3.0) for k in range(3)]
        mats.append(dict(ambient=[0.2 * c for c in rgb] + [1.0], diffuse=rgb + [1.0],
                         specular=[0.3 + 0.035 * (i % 20)] * 3 + [1.0],
                         shininess=float(5 + 6 * (i % 20))))
    return mats


@bench_scene(640, 480, copies=20, triangles=lambda p: 20 * 2048)
def teapot_list(width, height, copies):
    """A glutSolidTeapot display list called 20 times, a different material each."""
    mats = _material_table(copies)

    def build(gl, glut):
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        glut.glutSolidTeapot(0.32)
        gl.glEndList()
        return lst

    def draw(gl, glu, glut):
        lst = once(gl, "list", lambda: build(gl, glut))
        _clear(gl, (0.1, 0.1, 0.12, 0.0))
        _camera(gl, glu, width, height, distance=6.0)
        _white_light(gl, 0, (1.0, 2.0, 3.0, 0.0))
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_NORMALIZE)
        for i, m in enumerate(mats):
            gl.glPushMatrix()
            gl.glTranslatef(-2.4 + 1.2 * (i % 5), 1.35 - 0.9 * (i // 5), 0.0)
            gl.glRotatef(18.0 * i, 0.2, 1.0, 0.1)
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, m["ambient"])
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, m["diffuse"])
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, m["specular"])
            gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, m["shininess"])
            gl.glCallList(lst)
            gl.glPopMatrix()
    return draw


# --------------------------------------------------------------------------- 4
def _mesh_draw(gl, mesh):
    pos, nrm, idx = mesh
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    gl.glNormalPointer(gl.GL_FLOAT, 0, nrm)
    gl.glDrawElements(gl.GL_TRIANGLES, len(idx), gl.GL_UNSIGNED_INT, idx)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)


@bench_scene(512, 512, n_triangles=1_000_000, triangles=_mesh_triangles)
def mesh_1m(width, height, n_triangles):
    """A 1M-triangle indexed lit sphere through one glDrawElements (vertex arrays)."""
    def draw(gl, glu, glut):
        mesh = once(gl, "mesh", lambda: sphere_mesh(n_triangles, 1.3))
        _clear(gl)
        _camera(gl, glu, width, height)
        _white_light(gl, 0, (1.0, 1.0, 2.0, 0.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.3, 0.6, 0.9, 1.0])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.5, 0.5, 0.5, 1.0])
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20.0)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_CULL_FACE)
        _mesh_draw(gl, mesh)
        gl.glDisable(gl.GL_CULL_FACE)
    return draw


# --------------------------------------------------------------------------- 5
def _fill(width, height, n_quads, blend):
    order = [(7 * i) % n_quads for i in range(n_quads)]        # a fixed shuffled order

    def draw(gl, glu, glut):
        _clear(gl, (0.0, 0.0, 0.0, 0.0))
        gl.glViewport(0, 0, width, height)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        _white_light(gl, 0, (0.5, 0.5, 2.0, 1.0))
        gl.glEnable(gl.GL_LIGHTING)
        if blend:
            gl.glEnable(gl.GL_BLEND)
            gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        for k in order:
            h = k / n_quads * 2.0 * math.pi
            rgb = [0.5 + 0.45 * math.cos(h + j * 2.0 * math.pi / 3.0) for j in range(3)]
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, rgb + [0.5 if blend else 1.0])
            x0 = 0.02 + 0.3 * ((k * 0.37) % 1.0)
            y0 = 0.02 + 0.3 * ((k * 0.61) % 1.0)
            z = -0.9 + 1.8 * k / n_quads
            gl.glBegin(gl.GL_QUADS)
            gl.glNormal3f(0.0, 0.0, 1.0)
            gl.glVertex3f(x0, y0, z)
            gl.glVertex3f(x0 + 0.66, y0, z)
            gl.glVertex3f(x0 + 0.66, y0 + 0.66, z)
            gl.glVertex3f(x0, y0 + 0.66, z)
            gl.glEnd()
        if blend:
            gl.glDisable(gl.GL_BLEND)
    return draw


@bench_scene(1024, 768, n_quads=24, triangles=lambda p: 2 * p["n_quads"])
def fill_depth(width, height, n_quads):
    """Fill-bound: 24 overlapping lit quads (44 % of the window each), depth test, 1024x768."""
    return _fill(width, height, n_quads, blend=False)


@bench_scene(1024, 768, n_quads=24, triangles=lambda p: 2 * p["n_quads"])
def fill_blend(width, height, n_quads):
    """Fill-bound: the same 24 quads, alpha 0.5, blended over each other, 1024x768."""
    return _fill(width, height, n_quads, blend=True)


# --------------------------------------------------------------------------- 6
def _lines_points_data(n_lines, n_points, width, height):
    rng = np.random.default_rng(6)
    a = rng.uniform(0.02, 0.98, (n_lines, 2))
    ang = rng.uniform(0.0, 2.0 * np.pi, n_lines)
    length = rng.uniform(4.0, 40.0, n_lines)
    b = a + np.stack([np.cos(ang) * length / width, np.sin(ang) * length / height], -1)
    lines = np.stack([a, b], 1).reshape(-1, 2).astype(np.float32)
    lcol = rng.uniform(0.2, 1.0, (2 * n_lines, 3)).astype(np.float32)
    pts = rng.uniform(0.0, 1.0, (n_points, 2)).astype(np.float32)
    pcol = rng.uniform(0.2, 1.0, (n_points, 3)).astype(np.float32)
    return lines, lcol, pts, pcol


@bench_scene(512, 512, n_lines=10_000, n_points=10_000, triangles=lambda p: 0)
def lines_points(width, height, n_lines, n_points):
    """10 000 coloured lines and 10 000 points through glDrawArrays, unlit, 512x512."""
    def draw(gl, glu, glut):
        lines, lcol, pts, pcol = once(gl, "data", lambda: _lines_points_data(
            n_lines, n_points, width, height))
        _clear(gl, (0.0, 0.0, 0.0, 0.0), depth=False)
        gl.glViewport(0, 0, width, height)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, lines)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, lcol)
        gl.glDrawArrays(gl.GL_LINES, 0, len(lines))
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, pts)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, pcol)
        gl.glDrawArrays(gl.GL_POINTS, 0, len(pts))
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    return draw


# --------------------------------------------------------------------------- 7
_CUBE_FACES = [  # normal, four corners (counter-clockwise seen from outside)
    ((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
    ((0, 0, -1), ((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1))),
    ((1, 0, 0), ((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1))),
    ((-1, 0, 0), ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1))),
    ((0, 1, 0), ((-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1))),
    ((0, -1, 0), ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1))),
]


@bench_scene(512, 512, immediate=True, n_objects=200, triangles=lambda p: 12 * p["n_objects"])
def many_objects(width, height, n_objects):
    """200 small immediate-mode cubes, a glMaterial and a push/pop matrix between each."""
    mats = _material_table(n_objects)
    s = 0.09
    faces = [(tuple(float(c) for c in n), [tuple(s * float(c) for c in v) for v in vs])
             for n, vs in _CUBE_FACES]

    def draw(gl, glu, glut):
        _clear(gl, (0.1, 0.1, 0.1, 0.0))
        _camera(gl, glu, width, height, distance=6.0)
        _white_light(gl, 0, (1.0, 2.0, 3.0, 0.0))
        gl.glEnable(gl.GL_LIGHTING)
        begin, end, normal, vertex = gl.glBegin, gl.glEnd, gl.glNormal3f, gl.glVertex3f
        quads, front, diffuse = gl.GL_QUADS, gl.GL_FRONT, gl.GL_DIFFUSE
        for i in range(n_objects):
            gl.glMaterialfv(front, diffuse, mats[i]["diffuse"])
            gl.glPushMatrix()
            gl.glTranslatef(-2.0 + 4.0 * (i % 20) / 19.0, -1.6 + 3.2 * (i // 20) / 9.0, 0.0)
            gl.glRotatef(7.0 * i, 1.0, 1.0, 0.0)
            begin(quads)
            for n, vs in faces:
                normal(*n)
                for v in vs:
                    vertex(*v)
            end()
            gl.glPopMatrix()
    return draw


# --------------------------------------------------------------------------- 8
def _flat_grid(cells):
    """``cells`` x ``cells`` squares over the window as 2 triangles each, a colour per vertex."""
    t = np.linspace(0.0, 1.0, cells + 1, dtype=np.float64)
    x0, y0 = np.meshgrid(t[:-1], t[:-1])
    x1, y1 = x0 + 1.0 / cells, y0 + 1.0 / cells
    tri = np.stack([x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1], -1).reshape(-1, 2)
    rng = np.random.default_rng(8)
    col = rng.uniform(0.1, 1.0, (len(tri), 3)).astype(np.float32)
    return tri.astype(np.float32), col


@bench_scene(512, 512, cells=128, lit=False, triangles=lambda p: 2 * p["cells"] ** 2)
def flat_unlit(width, height, cells, lit):
    """Unlit, untextured, flat-coloured triangles (32k, glDrawArrays), no depth test."""
    def draw(gl, glu, glut):
        tri, col = once(gl, "grid", lambda: _flat_grid(cells))
        _clear(gl, (0.0, 0.0, 0.0, 0.0), depth=lit)
        gl.glViewport(0, 0, width, height)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glShadeModel(gl.GL_SMOOTH if lit else gl.GL_FLAT)
        if lit:
            _white_light(gl, 0, (0.3, 0.4, 1.0, 0.0))
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_COLOR_MATERIAL)
            gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, tri)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, col)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(tri))
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    return draw


@bench_scene(512, 512, cells=128, lit=True, triangles=lambda p: 2 * p["cells"] ** 2)
def flat_unlit_lit_ref(width, height, cells, lit):
    """Scene 8's triangles lit, smooth, depth-tested: what skipping lighting etc. saves."""
    return flat_unlit(width, height, cells, lit)


# --------------------------------------------------------------------------- scaling
@bench_scene(64, 64, quick=False, triangles=lambda p: 2)
def tiny(width, height):
    """A lit quad at 64x64 (the smoke test's scene)."""
    def draw(gl, glu, glut):
        _clear(gl)
        _camera(gl, glu, width, height)
        _white_light(gl)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glBegin(gl.GL_QUADS)
        gl.glNormal3f(0.0, 0.0, 1.0)
        for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            gl.glVertex3f(float(x), float(y), 0.0)
        gl.glEnd()
    return draw


@bench_scene(400, 400, quick=False, n_triangles=256_000, n_lights=8, triangles=_mesh_triangles)
def lights_mesh(width, height, n_triangles, n_lights):
    """Scene 2's lights and material on an indexed sphere through glDrawElements (the lights curve)."""
    def draw(gl, glu, glut):
        mesh = once(gl, "mesh", lambda: sphere_mesh(n_triangles, 1.4))
        _eight_lights_setup(gl, glu, width, height, n_lights)
        gl.glEnable(gl.GL_CULL_FACE)
        _mesh_draw(gl, mesh)
        gl.glDisable(gl.GL_CULL_FACE)
    return draw


SCALING = {
    # name: (scene, parameter varied, full values, quick values, x label)
    "triangles": ("mesh_1m", "n_triangles",
                  [1_000, 4_000, 16_000, 64_000, 256_000, 1_000_000],
                  [1_000, 4_000, 16_000, 64_000], "triangles"),
    "pixels": ("fill_depth", "size", [128, 256, 512, 1024, 2048], [128, 256, 512], "pixels"),
    "lights": ("lights_mesh", "n_lights", list(range(9)), [0, 2, 4, 8], "lights"),
}
SCALING_SIZES = {"triangles": (256, 256)}
SCALING_PARAMS = {}         # kind -> parameters overriding the scene's defaults


def scaling_run(kind, value):
    """(scene name, width, height, params) for one point of a scaling curve."""
    scene, param, *_ = SCALING[kind]
    sc = SCENES[scene]
    width, height = SCALING_SIZES.get(kind, (sc.width, sc.height))
    params = dict(sc.params, **SCALING_PARAMS.get(kind, {}))
    if param == "size":
        width = height = int(value)
    else:
        params[param] = value
    return scene, width, height, params
