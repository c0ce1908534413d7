"""Compile a robot's generated C into a shared library and call it via ctypes.

:class:`CompiledModel` offers ``evaluate(name, q=..., dq=..., ddq=..., tau=...,
p=...)`` with the same signature as :class:`generator.derive.model.NumericModel`,
so every numeric test is one comparison of two objects.
"""

from __future__ import annotations

import ctypes
import shutil
import subprocess
from pathlib import Path

import numpy as np

from generator.derive.quantities import QUANTITY_BY_NAME
from generator.emit.toolchain import OPTIMISE_FLAGS, STRICT_FLAGS
from generator.native.binding import header_sizes

ROOT = Path(__file__).resolve().parents[1]
STRICT = STRICT_FLAGS

_DOUBLE_P = ctypes.POINTER(ctypes.c_double)


def compilers() -> list[str]:
    """The C compilers available here (gcc always; clang where installed)."""
    return [c for c in ("gcc", "clang") if shutil.which(c)]


def compile_library(sources: list[Path], include: list[Path], out: Path, compiler: str = "gcc") -> Path:
    """Build a shared library with the strict flags; raise with the compiler's
    message on failure."""
    cmd = [compiler, *STRICT, *OPTIMISE_FLAGS, "-fPIC", "-shared",
           *[f"-I{d}" for d in include], *map(str, sources), "-o", str(out), "-lm"]
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}\n{result.stderr}")
    return out


def _array(values: np.ndarray) -> ctypes.Array:
    flat = np.ascontiguousarray(values, dtype=float).reshape(-1)
    return (ctypes.c_double * max(flat.size, 1))(*flat)


class CompiledModel:
    """ctypes view of ``generated/<robot>/<robot>_model.c``."""

    def __init__(self, robot: str, build_dir: Path, nq: int, default_p: np.ndarray, compiler: str = "gcc",
                 prefix: str | None = None, folder: Path | None = None) -> None:
        """``prefix`` selects a model variant of the robot's folder (e.g. the
        specialised ``<robot>_fixed``); default: the robot's own. ``folder``:
        the generated folder (default ``generated/<robot>``)."""
        folder = ROOT / "generated" / robot if folder is None else folder
        self.robot = prefix or robot
        self.nq = nq
        self.default_p = np.asarray(default_p, dtype=float)
        sizes = header_sizes(folder / f"{self.robot}_model.h", self.robot)
        self.ntask, self.nr, self.nb = sizes["NTASK"], sizes["NR"], sizes["NB"]
        lib = build_dir / f"lib{self.robot}_{compiler}.so"
        compile_library([folder / f"{self.robot}_model.c"], [folder], lib, compiler)
        self.lib = ctypes.CDLL(str(lib))

    def has(self, name: str) -> bool:
        return hasattr(self.lib, f"{self.robot}_{name}")

    def evaluate(self, name, q=None, dq=None, ddq=None, p=None, tau=None) -> np.ndarray:
        quantity = QUANTITY_BY_NAME[name]
        n = self.nq
        values = {
            "q": np.zeros(n) if q is None else np.asarray(q, float),
            "dq": np.zeros(n) if dq is None else np.asarray(dq, float),
            "ddq": np.zeros(n) if ddq is None else np.asarray(ddq, float),
            "tau": np.zeros(n) if tau is None else np.asarray(tau, float),
            "p": self.default_p if p is None else np.asarray(p, float),
        }
        rows, cols = quantity.shape(n, self.ntask, standard=self.nr, base=self.nb)
        if name in ("jacobian_det", "manipulability"):
            rows, cols = 1, 1
        out = (ctypes.c_double * (rows * cols))()
        fn = getattr(self.lib, f"{self.robot}_{name}")
        args = [_array(values[i]) for i in quantity.inputs]
        status = fn(*args, out)
        result = np.array(out[:], dtype=float).reshape((rows, cols), order="F")
        if name in ("forward_dynamics", "forward_dynamics_derivatives") and status != 0:
            raise ValueError(f"forward dynamics status {status}")
        return result

    def call(self, name: str, *args):
        """Call any exported function with ctypes arguments."""
        return getattr(self.lib, f"{self.robot}_{name}")(*args)
