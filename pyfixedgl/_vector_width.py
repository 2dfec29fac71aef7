"""Let LLVM use 512-bit vectors where the CPU has them.

LLVM's x86 back end prefers 256-bit vectors on AVX-512 CPUs ("prefer-256-bit"), so the
span loop of the shading kernel (pipeline/raster.py) would run 8 pixels per instruction
where the hardware can do 16.  Numba takes the target features from NUMBA_CPU_FEATURES
when it is set: this module sets it, before Numba is imported, to the host's features
with that preference turned off (only on an x86 CPU with AVX-512F, and never over a
value the user set).  The arithmetic is the same at any vector width; the kernel cache
is keyed by the features, so kernels compiled either way are kept apart.
"""
import os
import sys

LANES = 8          # pixels per vector in the shading kernel's span loop


def _configure():
    global LANES
    if os.environ.get("NUMBA_CPU_FEATURES") or os.environ.get("PYFIXEDGL_VECTOR_BITS") == "256":
        return
    try:
        import llvmlite.binding as llvm
        features = llvm.get_host_cpu_features().flatten()
    except Exception:      # no host feature query: leave Numba's defaults
        return
    if "+avx512f" not in features.split(","):
        return
    os.environ["NUMBA_CPU_FEATURES"] = features + ",-prefer-256-bit"
    LANES = 16
    if "numba" in sys.modules:       # imported before us: let its configuration see it
        import numba.core.config
        numba.core.config.reload_config()


_configure()
