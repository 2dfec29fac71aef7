"""Both cores for large batches: a serial Numba kernel, compiled with ``nogil=True``, run
on disjoint parts of the work from Python threads.

Numba's ``parallel=True`` would do the same, but each parallel variant is a second
compilation of the whole kernel (about twice the serial one's time), paid at a program's
first large draw when the kernel cache is empty; a nogil kernel called on parts reuses
the serial machine code.  The parts write disjoint outputs (vertex ranges), and each
element is computed by the same code as in one call, so the results are the same.
"""
import concurrent.futures
import os

import numba

# as many as Numba would use (NUMBA_NUM_THREADS, the number of CPUs unless set)
THREADS = max(1, int(numba.config.NUMBA_NUM_THREADS))

_pool = None


def _forget_pool():
    """In a forked child the pool's threads do not exist: start a new pool there."""
    global _pool
    _pool = None


os.register_at_fork(after_in_child=_forget_pool)


def _executor():
    global _pool
    if _pool is None:
        _pool = concurrent.futures.ThreadPoolExecutor(max_workers=max(1, THREADS - 1),
                                                      thread_name_prefix="pyfixedgl")
    return _pool


def run_parts(call, parts=None):
    """[call(k) for k in range(parts)] (default THREADS parts): part 0 on this thread,
    the others on the pool (waited for; the first exception is raised again here)."""
    parts = THREADS if parts is None else parts
    if parts <= 1:
        return [call(0)]
    futures = [_executor().submit(call, k) for k in range(1, parts)]
    try:
        first = call(0)
    finally:
        rest = [f.result() for f in futures]
    return [first] + rest


def run_ranges(call, n):
    """range(n) cut into THREADS near-equal parts, call(lo, hi) on each as run_parts
    does; [(lo, hi, result)] in order."""
    parts = THREADS
    cut = [n * k // parts for k in range(parts + 1)]
    results = run_parts(lambda k: call(cut[k], cut[k + 1]), parts)
    return [(cut[k], cut[k + 1], r) for k, r in enumerate(results)]
