"""Reference renderer: real freeglut/libGLU vs pyfixedgl's GLUT shapes and GLU,
both drawn through PyOpenGL in one Mesa GLX context (run under Xvfb).

Run as a script: reads a JSON list of cases on stdin, writes a JSON object
{case_id: result} on stdout.  The pytest side (tests/test_glut_shapes.py,
tests/test_glu.py) starts Xvfb and this subprocess through `run_cases`.

Case kinds:
  ["draw", id, lib, name, args, quadric_state_or_null, textured]
      lib "glut": name is a GLUT shape function; "glu": a GLU quadric function
      (quadric_state = [normals, orientation, drawStyle, texture]).
      Result: {"pixels": covered pixel count, "color_diff": n, "depth_diff": n}
  ["matrix", id, mode, name, args]     -> {"equal": bool, "real": [...], "mine": [...]}
  ["call", id, name, args]             -> {"real": repr, "mine": repr}
"""
import json
import os
import sys

DEBIAN_PACKAGES = 'xvfb libglut3.12 libglu1-mesa (and python3-opengl / pip PyOpenGL)'
SIZE = 160


# -- pytest side ----------------------------------------------------------------

# The X server: the same helper the whole-program reference uses (one free display,
# 1280x1024x24, stopped when done); it raises MesaUnavailable naming what to install.
def Xvfb():
    from conformance.whole_program import Xvfb as _Xvfb
    return _Xvfb()


try:
    import pytest

    @pytest.fixture(scope='session')
    def xvfb_server():
        try:
            server = Xvfb()
        except (RuntimeError, OSError) as exc:
            pytest.fail(str(exc), pytrace=False)
        yield server
        server.stop()

    def pyfixedgl_gl_or_skip(names):
        """pyfixedgl.GL with a current 64x64 context; fails naming what it lacks."""
        import pyfixedgl
        from pyfixedgl import GL
        missing = [n for n in names if not hasattr(GL, n)]
        if missing:
            pytest.fail('pyfixedgl.GL lacks %s' % ', '.join(missing))
        pyfixedgl.Context(64, 64)
        return GL
except ImportError:                                  # the subprocess side needs no pytest
    pass


def run_cases(xvfb, cases, script=__file__):
    """The reference values of ``cases``: ``script`` (this file by default) run on ``xvfb``
    with the cases as JSON on stdin, printing its results as JSON."""
    from conformance.whole_program import run_on_xvfb
    env = dict(os.environ, LIBGL_ALWAYS_SOFTWARE='1')
    env.pop('PYOPENGL_PLATFORM', None)
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env['PYTHONPATH'] = root + os.pathsep + env.get('PYTHONPATH', '')
    proc = run_on_xvfb(xvfb, [sys.executable, os.path.abspath(script)], env=env,
                       input=json.dumps(cases), timeout=600)
    if proc.returncode != 0:
        raise RuntimeError('reference renderer failed (needs the Debian packages %s):\n%s\n%s'
                           % (DEBIAN_PACKAGES, proc.stderr[-3000:], proc.xvfb_report))
    return json.loads(proc.stdout)


# -- subprocess side --------------------------------------------------------------

def _glut_function(GLUT, name):
    """PyOpenGL's wrapper, or the freeglut entry point through ctypes for the
    shapes PyOpenGL does not wrap (teacup, teaspoon, ...)."""
    import ctypes
    if hasattr(GLUT, name):
        return getattr(GLUT, name)
    from OpenGL.platform import PLATFORM
    fn = getattr(PLATFORM.GLUT, name)
    fn.restype = None
    if 'Sierpinski' in name:
        fn.argtypes = [ctypes.c_int, ctypes.c_double * 3, ctypes.c_double]
        return lambda levels, offset, scale: fn(levels, (ctypes.c_double * 3)(*offset), scale)
    fn.argtypes = [ctypes.c_double]
    return fn


def _real_unproject4(x, y, z, w, model, proj, view, near, far):
    """libGLU's gluUnProject4 through ctypes (PyOpenGL 3.1.10's wrapper drops
    the near/far arguments)."""
    import ctypes
    from OpenGL.platform import PLATFORM
    fn = PLATFORM.GLU.gluUnProject4
    d16, i4 = ctypes.c_double * 16, ctypes.c_int * 4
    fn.argtypes = ([ctypes.c_double] * 4 + [d16, d16, i4] + [ctypes.c_double] * 2
                   + [ctypes.POINTER(ctypes.c_double)] * 4)
    fn.restype = ctypes.c_int
    out = [ctypes.c_double() for _ in range(4)]
    if not fn(x, y, z, w, d16(*model), d16(*proj), i4(*view), near, far,
              *[ctypes.byref(o) for o in out]):
        raise ValueError('Projection failed!')
    return tuple(o.value for o in out)


def _main():
    import numpy as np
    from OpenGL import GL, GLU, GLUT
    import pyfixedgl.GLU as MyGLU
    from pyfixedgl.GLUT import shapes as MyGLUT

    cases = json.load(sys.stdin)
    GLUT.glutInit([b'ref'])
    GLUT.glutInitDisplayMode(GLUT.GLUT_RGBA | GLUT.GLUT_DEPTH | GLUT.GLUT_SINGLE)
    GLUT.glutInitWindowSize(SIZE, SIZE)
    GLUT.glutCreateWindow(b'reference')
    GL.glViewport(0, 0, SIZE, SIZE)
    GL.glClearColor(0.1, 0.1, 0.15, 1)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0.9, 0.85, 0.8, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, 1)
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT_AND_DIFFUSE, (0.8, 0.5, 0.2, 1.0))
    GL.glMaterialfv(GL.GL_BACK, GL.GL_AMBIENT_AND_DIFFUSE, (0.2, 0.5, 0.8, 1.0))
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (0.7, 0.7, 0.7, 1.0))
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 40.0)
    GL.glPointSize(2.0)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    level = ((np.indices((8, 8)).sum(0) % 2) * 200 + 55).astype(np.uint8)
    checker = np.ascontiguousarray(np.repeat(level[..., None], 4, axis=2))
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 8, 8, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, checker)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)

    def scene():
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glFrustum(-0.4, 0.4, -0.4, 0.4, 1.5, 20.0)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glTranslatef(0.0, 0.0, -6.0)
        GL.glRotatef(25.0, 1.0, 0.0, 0.0)
        GL.glRotatef(35.0, 0.0, 1.0, 0.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glNormal3f(0.0, 0.0, 1.0)
        GL.glTexCoord2f(0.0, 0.0)

    def read():
        GL.glFinish()
        rgba = np.frombuffer(GL.glReadPixels(0, 0, SIZE, SIZE, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE),
                             np.uint8).reshape(SIZE, SIZE, 4)
        depth = np.asarray(GL.glReadPixels(0, 0, SIZE, SIZE, GL.GL_DEPTH_COMPONENT,
                                           GL.GL_UNSIGNED_INT)).reshape(SIZE, SIZE)
        return rgba.copy(), depth.copy()

    def quadric(lib, state):
        q = lib.gluNewQuadric()
        lib.gluQuadricNormals(q, state[0])
        lib.gluQuadricOrientation(q, state[1])
        lib.gluQuadricDrawStyle(q, state[2])
        lib.gluQuadricTexture(q, state[3])
        return q

    def render(fn, args, textured):
        scene()
        if textured:
            GL.glEnable(GL.GL_TEXTURE_2D)
        fn(*args)
        if textured:
            GL.glDisable(GL.GL_TEXTURE_2D)
        return read()

    results = {}
    for case in cases:
        kind, cid = case[0], case[1]
        try:
            if kind == 'draw':
                _, _, lib, name, args, state, textured = case
                if lib == 'glut':
                    real = _glut_function(GLUT, name)
                    mine = getattr(MyGLUT, name)
                    a = render(real, args, textured)
                    b = render(lambda *x: mine(*x, gl=GL), args, textured)
                else:
                    qr, qm = quadric(GLU, state), quadric(MyGLU, state)
                    a = render(getattr(GLU, name), [qr] + args, textured)
                    b = render(lambda *x: getattr(MyGLU, name)(qm, *x, gl=GL), args, textured)
                    GLU.gluDeleteQuadric(qr)
                bg = a[1] == a[1].max()
                results[cid] = {'pixels': int((~bg).sum()),
                                'color_diff': int((a[0] != b[0]).any(-1).sum()),
                                'depth_diff': int((a[1] != b[1]).sum())}
            elif kind == 'matrix':
                _, _, mode, name, args = case
                out = []
                for lib in (GLU, MyGLU):
                    GL.glMatrixMode(mode)
                    GL.glLoadIdentity()
                    GL.glRotatef(13.0, 1.0, 2.0, 3.0)
                    kw = {} if lib is GLU else {'gl': GL}
                    getattr(lib, name)(*args, **kw)
                    pname = GL.GL_PROJECTION_MATRIX if mode == GL.GL_PROJECTION else GL.GL_MODELVIEW_MATRIX
                    out.append(np.asarray(GL.glGetDoublev(pname), np.float64).reshape(-1))
                results[cid] = {'equal': out[0].tobytes() == out[1].tobytes(),
                                'real': out[0].tolist(), 'mine': out[1].tolist()}
            elif kind == 'call':
                _, _, name, args = case
                out = []
                for lib in (GLU, MyGLU):
                    try:
                        fn = getattr(lib, name)
                        if lib is GLU and name == 'gluUnProject4':
                            fn = _real_unproject4
                        value = fn(*args)
                        out.append(repr(tuple(value) if isinstance(value, tuple) else value))
                    except ValueError:
                        out.append('ValueError')
                results[cid] = {'real': out[0], 'mine': out[1]}
        except Exception as exc:                      # report, keep going
            import traceback
            results[cid] = {'error': '%s: %s\n%s' % (type(exc).__name__, exc, traceback.format_exc())}
    json.dump(results, sys.stdout)


if __name__ == '__main__':
    _main()
