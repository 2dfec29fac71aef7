"""Compatibility layers that let unchanged PyOpenGL programs run on pyfixedgl.

- ``opengl_shim``: a ``sys.meta_path`` finder serving ``import OpenGL.*`` from pyfixedgl.
- ``pygame_shim``: pygame's display/event/time parts over a pyfixedgl context.
- ``session``: one run's frames, keys and virtual clock (used by GLUT and the pygame shim).
- ``live``: a small Tk window that shows frames when there is a display.

The runner (``python -m pyfixedgl run``) installs the finders while a script runs.
"""
