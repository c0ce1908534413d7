"""robogen: verified symbolic model generation for serial robot manipulators.

Layers (each a set of small pure functions with typed records between them):
description (YAML -> RobotDescription), kinematics and dynamics (SymPy
derivation), checks (symbolic, numeric, independent oracle), emission
(C printing, CSE) and rendering (Jinja templates).
"""

__version__ = "0.1.0"

import os as _os

# One BLAS thread unless the caller says otherwise (set before NumPy loads OpenBLAS):
# every matrix here is tiny, and OpenBLAS' worker threads spin-wait against each
# other on a busy machine (SciPy's L-BFGS-B in the gains search ran ten times
# slower on 2 shared cores). No effect when NumPy was imported first.
_os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
# SymPy's cache keeps 1000 results by default (an LRU): planning a 6- or 7-joint arm's
# kernels asks again and again for the sort keys, products and sums of far more
# subexpressions, which the small cache keeps evicting. 100000 entries: the PUMA 560's
# kernels are planned in 14.1 s instead of 18.2 s, a 7-joint chain's in 45.9 s instead of
# 53.6 s (the same plans), for 80 MB more memory. No effect when SymPy was imported first.
_os.environ.setdefault("SYMPY_CACHE_SIZE", "100000")


def __getattr__(name: str) -> object:
    """``from generator import Robot``: the Python API, imported on first use
    (the command line does not pay for it)."""
    if name in ("Robot", "RobotError", "IKResult", "SimulationLog"):
        from . import api

        return getattr(api, name)
    raise AttributeError(f"module 'generator' has no attribute {name!r}")
