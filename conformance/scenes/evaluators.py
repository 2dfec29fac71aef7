"""Evaluators: Bezier patches and curves through glMap/glMapGrid/glEvalMesh/glEvalCoord.

PyOpenGL's glMap1f/glMap2f take the control points as nested arrays
(``glMap2f(target, u1, u2, v1, v2, points[u][v][k])``).  The patches cover every case of
Mesa's de Casteljau (equal orders >= 3, equal orders 2, u or v order 2, u or v shorter),
rational 4-component maps, reversed parameter ranges and partial grids.
"""
import math

from conformance.scenes import scene
from conformance.scenes._common import clear, light, lit_view, material, ortho


def _patch(uorder, vorder, dim=3, bump=0.9, w=None):
    """A bumpy patch over [-1.6, 1.6]^2 (control points [u][v][k])."""
    pts = []
    for i in range(uorder):
        row = []
        for j in range(vorder):
            x = -1.6 + 3.2 * i / (uorder - 1)
            y = -1.6 + 3.2 * j / (vorder - 1)
            z = bump * math.sin(1.7 * i + 0.4) * math.cos(1.3 * j - 0.2)
            p = [x, y, z]
            if dim == 4:
                ww = 1.0 if w is None else w(i, j)
                p = [x * ww, y * ww, z * ww, ww]
            row.append(p)
        pts.append(row)
    return pts


def _lit_patch(gl, w, h, pts, target=None, grid=(16, 16), mesh=None, u=(0.0, 1.0), v=(0.0, 1.0),
               auto_normal=True):
    lit_view(gl, w, h, distance=5.0, fovy=45.0, global_ambient=(0.15, 0.15, 0.15, 1.0))
    gl.glRotatef(-55.0, 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)
    light(gl, 0, position=(0.3, 0.5, 1.0, 0.0), specular=(1.0, 1.0, 1.0, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    gl.glFrontFace(gl.GL_CW)      # EvalMesh2's strips wind clockwise around du x dv
    material(gl, diffuse=(0.8, 0.5, 0.2, 1.0), specular=(0.5, 0.5, 0.5, 1.0), shininess=30.0)
    material(gl, gl.GL_BACK, diffuse=(0.2, 0.5, 0.8, 1.0))
    target = gl.GL_MAP2_VERTEX_3 if target is None else target
    gl.glMap2f(target, u[0], u[1], v[0], v[1], pts)
    gl.glEnable(target)
    if auto_normal:
        gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMapGrid2f(grid[0], u[0], u[1], grid[1], v[0], v[1])
    i2, j2 = grid if mesh is None else mesh[1::2]
    i1, j1 = (0, 0) if mesh is None else mesh[0::2]
    gl.glEvalMesh2(gl.GL_FILL, i1, i2, j1, j2)


@scene(width=112, height=96)
def eval_bezier_patch_auto_normal(gl):
    """The red book's bicubic patch: 4x4, AUTO_NORMAL, lit, both faces."""
    _lit_patch(gl, 112, 96, _patch(4, 4))


@scene(width=112, height=96)
def eval_patch_orders_3x5(gl):
    """u shorter than v (uorder 3 >= 3): the last de Casteljau steps run along v."""
    _lit_patch(gl, 112, 96, _patch(3, 5), grid=(12, 18))


@scene(width=112, height=96)
def eval_patch_orders_6x4(gl):
    """v shorter than u, orders >= 3."""
    _lit_patch(gl, 112, 96, _patch(6, 4), grid=(20, 10))


@scene(width=112, height=96)
def eval_patch_orders_2x4(gl):
    """u order 2 (min order < 3), v cubic; a partial grid with a reversed u range."""
    _lit_patch(gl, 112, 96, _patch(2, 4), grid=(10, 14), mesh=(2, 9, 1, 13), u=(1.0, 0.0))


@scene(width=112, height=96)
def eval_patch_orders_5x2_and_2x2(gl):
    """v order 2 with u order 5; then a bilinear 2x2 patch beside it."""
    _lit_patch(gl, 112, 96, _patch(5, 2), grid=(15, 6))
    gl.glTranslatef(1.0, 1.0, 0.8)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0,
               [[[-0.5, -0.5, 0.0], [-0.5, 0.5, 0.6]], [[0.5, -0.5, 0.3], [0.5, 0.5, -0.2]]])
    gl.glMapGrid2f(5, 0.0, 1.0, 5, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 5, 0, 5)


@scene(width=112, height=96)
def eval_rational_patch(gl):
    """GL_MAP2_VERTEX_4 with varying weights: the derivatives get the rational correction."""
    _lit_patch(gl, 112, 96, _patch(4, 4, dim=4, w=lambda i, j: 1.0 + 0.8 * ((i + j) % 2)),
               target=gl.GL_MAP2_VERTEX_4)


@scene(width=112, height=96)
def eval_map2_normal_and_color(gl):
    """GL_MAP2_NORMAL (no AUTO_NORMAL) and GL_MAP2_COLOR_4 with COLOR_MATERIAL."""
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glMap2f(gl.GL_MAP2_NORMAL, 0.0, 1.0, 0.0, 1.0,
               [[[0.0, -0.5, 1.0], [0.5, 0.0, 1.0]], [[-0.5, 0.0, 1.0], [0.0, 0.5, 1.0]]])
    gl.glEnable(gl.GL_MAP2_NORMAL)
    gl.glMap2f(gl.GL_MAP2_COLOR_4, 0.0, 1.0, 0.0, 1.0,
               [[[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0], [0.2, 0.2, 1.0, 1.0]],
                [[1.0, 1.0, 0.0, 1.0], [0.0, 1.0, 1.0, 1.0], [1.0, 0.0, 1.0, 1.0]]])
    gl.glEnable(gl.GL_MAP2_COLOR_4)
    _lit_patch(gl, 112, 96, _patch(4, 3, bump=0.5), grid=(12, 12), auto_normal=False)


@scene(width=96, height=96)
def eval_colored_map2_unlit(gl):
    """Unlit: vertex and colour maps of different orders, grid offset (i1, j1 > 0)."""
    clear(gl)
    ortho(gl, -2.0, 2.0, -2.0, 2.0, -2.0, 2.0)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, -1.0, 1.0, -1.0, 1.0, _patch(3, 3, bump=0.3))
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMap2f(gl.GL_MAP2_COLOR_4, -1.0, 1.0, -1.0, 1.0,
               [[[1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0]], [[0.0, 1.0, 0.0, 1.0], [1.0, 1.0, 1.0, 1.0]]])
    gl.glEnable(gl.GL_MAP2_COLOR_4)
    gl.glMapGrid2f(10, -1.0, 1.0, 10, -1.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 1, 10, 0, 9)


@scene(width=96, height=96)
def eval_mesh2_lines_points(gl):
    """glEvalMesh2 GL_LINE (rows then columns) and GL_POINT."""
    clear(gl)
    ortho(gl, -2.0, 2.0, -2.0, 2.0, -2.0, 2.0)
    gl.glRotatef(25.0, 0.0, 0.0, 1.0)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, _patch(4, 4, bump=0.6))
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glColor3f(1.0, 0.9, 0.3)
    gl.glMapGrid2f(9, 0.0, 1.0, 7, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_LINE, 0, 9, 0, 7)
    gl.glPointSize(3.0)
    gl.glColor3f(0.2, 1.0, 0.5)
    gl.glMapGrid2f(5, 0.1, 0.9, 5, 0.1, 0.9)
    gl.glEvalMesh2(gl.GL_POINT, 0, 5, 0, 5)


@scene(width=96, height=96)
def eval_bezier_curve_mesh1(gl):
    """A cubic Bezier curve with glEvalMesh1(GL_LINE), its control points with GL_POINT,
    and a coloured order-6 curve."""
    clear(gl)
    ortho(gl, -2.0, 2.0, -2.0, 2.0, -2.0, 2.0)
    ctrl = [[-1.6, -1.2, 0.0], [-0.6, 1.7, 0.0], [0.7, -1.7, 0.0], [1.6, 1.1, 0.0]]
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, ctrl)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glMapGrid1f(30, 0.0, 1.0)
    gl.glEvalMesh1(gl.GL_LINE, 0, 30)
    gl.glPointSize(4.0)
    gl.glColor3f(1.0, 0.3, 0.3)
    gl.glMapGrid1f(3, 0.0, 1.0)
    gl.glEvalMesh1(gl.GL_POINT, 0, 3)
    ctrl6 = [[-1.8 + 0.7 * i, -1.5 + 0.5 * math.cos(i * 1.3), 0.0, 1.0] for i in range(6)]
    gl.glMap1f(gl.GL_MAP1_VERTEX_4, 2.0, 5.0, ctrl6)
    gl.glEnable(gl.GL_MAP1_VERTEX_4)
    gl.glMap1f(gl.GL_MAP1_COLOR_4, 2.0, 5.0, [[0.0, 1.0, 1.0, 1.0], [1.0, 0.0, 1.0, 1.0], [1.0, 1.0, 0.0, 1.0]])
    gl.glEnable(gl.GL_MAP1_COLOR_4)
    gl.glMapGrid1f(24, 2.0, 5.0)
    gl.glEvalMesh1(gl.GL_LINE, 0, 24)


@scene(width=96, height=96)
def eval_coord_and_point(gl):
    """glEvalCoord2f and glEvalPoint2 inside glBegin/glEnd, with glVertex between them;
    the evaluated normal does not become the current normal."""
    lit_view(gl, 96, 96, distance=5.0, fovy=45.0)
    gl.glRotatef(-40.0, 1.0, 0.0, 0.0)
    light(gl, 0, position=(0.0, 0.4, 1.0, 0.0))
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, _patch(4, 4))
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glNormal3f(0.0, 0.0, 1.0)
    n = 8
    for j in range(n):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for i in range(n + 1):
            gl.glEvalCoord2f(i / n, j / n)
            gl.glEvalCoord2f(i / n, (j + 1) / n)
        gl.glEnd()
    gl.glMapGrid2f(6, 0.0, 1.0, 6, 0.0, 1.0)
    gl.glTranslatef(0.0, 0.0, 1.2)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glEvalPoint2(1, 1)
    gl.glEvalPoint2(3, 1)
    gl.glVertex3f(0.0, 0.5, 0.0)          # current normal (0, 0, 1), not the evaluated one
    gl.glEnd()
