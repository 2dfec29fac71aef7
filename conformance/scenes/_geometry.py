"""Meshes made with numpy and drawn in immediate mode (glBegin/glNormal3f/glVertex3f).

The meshes are computed in float64 and handed to GL as Python floats, so both
renderers receive identical arguments.  Every strip is wound counter-clockwise when
seen from outside (its front face), as glutSolidSphere's are.
"""
import numpy as np


def sphere_rings(radius=1.0, slices=24, stacks=16):
    """Unit-sphere normals on a (stacks+1, slices+1) grid of rings, pole (+z) first.

    Returns (positions, normals), each of shape (stacks+1, slices+1, 3).
    """
    theta = np.linspace(0.0, np.pi, stacks + 1)[:, None]    # from +z down to -z
    phi = np.linspace(0.0, 2.0 * np.pi, slices + 1)[None, :]
    n = np.stack(np.broadcast_arrays(np.sin(theta) * np.cos(phi),
                                     np.sin(theta) * np.sin(phi),
                                     np.cos(theta) + 0 * phi), axis=-1)
    return radius * n, n


def grid_rings(size=2.0, n=16, z=0.0):
    """A square of side ``size`` centred on the origin in the plane z, facing +z."""
    t = np.linspace(-size / 2, size / 2, n + 1)
    y, x = np.meshgrid(t[::-1], t, indexing="ij")        # row 0 is the top (+y) edge
    p = np.stack([x, y, np.full_like(x, z)], axis=-1)
    nrm = np.zeros_like(p)
    nrm[..., 2] = 1.0
    return p, nrm


def cylinder_rings(radius=1.0, height=2.0, slices=24, stacks=4, arc=2 * np.pi):
    """An open cylinder around the y axis (outward normals), top ring first."""
    y = np.linspace(height / 2, -height / 2, stacks + 1)[:, None]
    a = np.linspace(0.0, arc, slices + 1)[None, :]
    n = np.stack(np.broadcast_arrays(np.sin(a), 0 * y + 0 * a, np.cos(a)), axis=-1)
    p = radius * n.copy()
    p[..., 1] = np.broadcast_to(y, p.shape[:2])
    return p, n


def draw_rings(gl, positions, normals=None, colors=None, mode=None, winding=None):
    """Draw a (rows, cols, 3) grid as one QUAD_STRIP (or TRIANGLE_STRIP) per row pair.

    ``colors`` is None, or an array (rows, cols, 3|4) sent with glColor before each vertex.
    Rows run top to bottom and columns left to right as seen from the front, so visiting
    row i then row i+1 at each column winds every quad counter-clockwise;
    ``winding="cw"`` reverses it.
    """
    mode = gl.GL_QUAD_STRIP if mode is None else mode
    order = (0, 1) if winding != "cw" else (1, 0)
    rows, cols = positions.shape[:2]
    p = positions.tolist()
    nrm = None if normals is None else normals.tolist()
    col = None if colors is None else colors.tolist()
    for i in range(rows - 1):
        gl.glBegin(mode)
        for j in range(cols):
            for r in order:
                k = i + r
                if col is not None:
                    gl.glColor4f(*col[k][j]) if len(col[k][j]) == 4 else gl.glColor3f(*col[k][j])
                if nrm is not None:
                    gl.glNormal3f(*nrm[k][j])
                gl.glVertex3f(*p[k][j])
        gl.glEnd()


def draw_sphere(gl, radius=1.0, slices=24, stacks=16, colors=None, mode=None):
    """A lit sphere like glutSolidSphere; ``colors(normals) -> rgb`` colours each vertex."""
    p, n = sphere_rings(radius, slices, stacks)
    draw_rings(gl, p, n, None if colors is None else colors(n), mode)


def draw_grid(gl, size=2.0, n=16, z=0.0, colors=None, mode=None):
    """A finely tessellated square facing +z (per-vertex lighting shows spots on it)."""
    p, nrm = grid_rings(size, n, z)
    draw_rings(gl, p, nrm, None if colors is None else colors(p), mode)


def normal_colors(n):
    """A colour per vertex from its normal: (n + 1) / 2."""
    return (np.asarray(n) + 1.0) / 2.0
