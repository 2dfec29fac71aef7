"""Two tiers of kernels per state key: a generic kernel first, the specialised one when
the key is hot.

The vertex and per-pixel kernels are specialised on a state key (pipeline/vertex.py,
raster.py), as Mesa compiles fixed-function state into programs, so that a scene pays
only for the features it uses.  But each specialised kernel costs Numba 5-10 s to
compile into an empty cache, and a program that tries many states (a test suite, a
lecture program stepping through materials and lights for a few frames each) would
spend most of its time compiling.  So each stage also has one *generic* kernel: the
same source with the key's fields read at run time from an int64 array (``kf``) instead
of folded in as constants.  A key runs the generic kernel until it has done ``hot``
units of work (vertices times lights, pixels), then its own specialised kernel, which
Numba compiles then (ski rental: the compile is paid only by keys that keep running);
a key whose specialised kernel is already in Numba's disk cache uses it at once.

Pixels are the same either way: the two kernels are one source, whose every branch on
the key takes the same path with the same floating-point operations in the same order
(no fast-math, explicit fused multiply-adds), so only the speed differs.
tests/test_tiers.py holds the two to byte equality.

``PYFIXEDGL_KERNELS``: ``auto`` (default), ``generic`` (never specialise) or
``specialised`` (always; the benchmark's steady state).
"""
import os
import threading

from numba import typeof, types

from . import compile_ahead

POLICIES = ("auto", "generic", "specialised")
POLICY = os.environ.get("PYFIXEDGL_KERNELS", "auto")
if POLICY not in POLICIES:
    POLICY = "auto"


_compiling = threading.Lock()


class AnyLayout:
    """A generic kernel compiled once for arrays of any layout ('A'), then closed to new
    compilations, so that Numba converts contiguous arguments to that one overload
    instead of compiling one per combination of layouts (one- and two-sided lighting
    pass contiguous and strided colour outputs, vertex arrays strided inputs ...).  Only
    arguments of other types (float64 ones in the exact mode's kernel) compile again."""
    __slots__ = ("dispatcher",)

    def __init__(self, dispatcher):
        self.dispatcher = dispatcher

    def __getattr__(self, name):          # overloads, _cache ... (compile_ahead, tests)
        return getattr(self.dispatcher, name)

    def __call__(self, *args):
        d = self.dispatcher
        if d.overloads:
            try:
                return d(*args)
            except TypeError:     # (no overload these arguments convert to)
                pass
        with _compiling:          # (the parts of a draw call it from several threads)
            sig = tuple(t.copy(layout="A") if isinstance(t, types.Array) else t for t in map(typeof, args))
            if tuple(sig) not in d.overloads:
                d.disable_compile(False)
                d.compile(sig)
                d.disable_compile()
        return d(*args)


class TieredKernel:
    """A state key's kernel.  ``pick(work)`` is the kernel to call for ``work`` more units;
    both kernels take ``kf`` (the key's fields) as their first argument."""
    __slots__ = ("key", "kf", "hot", "work", "ready", "_make_specialised", "_generic", "_candidate")

    def __init__(self, key, kf, make_specialised, generic, hot):
        self.key = key
        self.kf = kf
        self.hot = hot
        self.work = 0
        self._make_specialised = make_specialised
        self._generic = generic
        self.ready = None         # the specialised kernel, once it is the one in use
        self._candidate = None

    def specialised(self):
        """The specialised kernel (a Numba dispatcher; compiled at its first call)."""
        if self._candidate is None:
            self._candidate = self._make_specialised()
        return self._candidate

    def pick(self, work):
        k = self.ready
        if k is not None and POLICY != "generic":
            return k
        self.work += work
        if POLICY == "auto" and self.work >= self.hot:
            k = self.ready = self.specialised()
            return k
        return self.upcoming()

    def upcoming(self):
        """The kernel the next small draw of this key calls (the specialised one when it
        is in use, forced, or already in Numba's disk cache: then it costs nothing to
        load; else the generic one)."""
        if POLICY == "generic":
            return self._generic()
        k = self.ready
        if k is not None:
            return k
        if POLICY == "specialised" or self._candidate is None:
            candidate = self.specialised()
            if POLICY == "specialised" or compile_ahead.on_disk(candidate, doubt=False):
                self.ready = candidate
                return candidate
        return self._generic()
