"""Set-up helpers shared by the scene families (GL calls only, no GLU)."""
import math

# Alpha 0 in the background makes coverage unambiguous: drawn fragments carry alpha 1
# (the diffuse alpha or glColor's) unless a scene says otherwise.
BACKGROUND = (0.1, 0.15, 0.25, 0.0)


def clear(gl, rgba=BACKGROUND, depth=True):
    gl.glClearColor(*rgba)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | (gl.GL_DEPTH_BUFFER_BIT if depth else 0))
    if depth:
        gl.glEnable(gl.GL_DEPTH_TEST)


def _projection(gl, load, *args):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    load(*args)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def frustum(gl, left, right, bottom, top, near, far):
    """glFrustum on the projection stack; leaves an identity modelview current."""
    _projection(gl, gl.glFrustum, left, right, bottom, top, near, far)


def perspective(gl, fovy=40.0, aspect=1.0, near=1.0, far=20.0):
    """gluPerspective's frustum through glFrustum; leaves an identity modelview current."""
    top = near * math.tan(math.radians(fovy) / 2.0)
    frustum(gl, -top * aspect, top * aspect, -top, top, near, far)


def ortho(gl, left=-1.0, right=1.0, bottom=-1.0, top=1.0, near=-1.0, far=1.0):
    _projection(gl, gl.glOrtho, left, right, bottom, top, near, far)


def pixel_ortho(gl, width, height):
    """One unit = one pixel, origin at the bottom-left corner of the window."""
    ortho(gl, 0.0, width, 0.0, height)


def _params(gl, setf, setfv, target, pname_prefix, params):
    for key, value in params.items():
        pname = getattr(gl, pname_prefix + key.upper())
        if isinstance(value, (int, float)):
            setf(target, pname, value)
        else:
            setfv(target, pname, list(value))


def light(gl, index=0, enable=True, **params):
    """``light(gl, 1, diffuse=(1, 0, 0, 1), spot_cutoff=30)`` sets GL_LIGHT1's parameters."""
    lt = gl.GL_LIGHT0 + index
    _params(gl, gl.glLightf, gl.glLightfv, lt, "GL_", params)
    if enable:
        gl.glEnable(lt)


def material(gl, face=None, **params):
    """``material(gl, diffuse=(..), shininess=40)``; face defaults to GL_FRONT_AND_BACK."""
    face = gl.GL_FRONT_AND_BACK if face is None else face
    _params(gl, gl.glMaterialf, gl.glMaterialfv, face, "GL_", params)


def lit_view(gl, width, height, distance=5.0, fovy=40.0, global_ambient=None):
    """Clear, perspective camera at ``distance`` on +z, depth test and lighting on."""
    clear(gl)
    perspective(gl, fovy, width / height, 1.0, 20.0)
    gl.glTranslatef(0.0, 0.0, -distance)
    gl.glEnable(gl.GL_LIGHTING)
    if global_ambient is not None:
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, list(global_ambient))


BLACK = (0.0, 0.0, 0.0, 1.0)
