"""The product binding of a robot's model kernels: ``<robot>_model.c``
compiled into a shared library and called through ctypes.

The library is built in the model's cache entry, under a folder named by
the hash of the compile command and of the bytes of every file it reads, so
a changed compiler, flag or source never reuses a stale library; it is
compiled to a temporary name and renamed into place, so a concurrent
``eval`` never loads half a file. Signatures follow the generated header:
one ``const double *`` per input of the quantity (registry order: q, dq,
ddq, tau, p), then ``double *out`` (column-major); ``forward_dynamics``
and ``forward_dynamics_derivatives`` return a status.
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import re
import subprocess
import tempfile
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from ..derive.quantities import QUANTITY_BY_NAME
from ..emit.toolchain import OPTIMISE_FLAGS, STRICT_FLAGS, c_compiler
from ..errors import GeneratorError
from .models import ModelSource

_DOUBLE_P = ctypes.POINTER(ctypes.c_double)
#: Quantities whose C output is one number whatever the registry shape says.
_SCALAR = ("jacobian_det", "manipulability")
#: The kernels that return a status code.
_STATUS_KERNELS = ("forward_dynamics", "forward_dynamics_derivatives")
#: Status codes of ``<robot>_forward_dynamics`` (the generated header's).
_STATUS = {5: "the mass matrix is not positive definite at this state",
           6: "an input (q, dq, tau or p) is NaN or infinite",
           7: "the result is not finite (it overflowed the double range)"}


class NativeUnavailable(GeneratorError):
    """The model kernels cannot be compiled or loaded here (no compiler, or
    the compiler failed): the caller falls back to the numeric reference."""


def _model_files(source: ModelSource) -> list[Path]:
    folder = source.folder
    return [folder / f"{source.robot}_model.c", folder / f"{source.robot}_model.h", folder / "robogen_numeric.h"]


def compile_command(compiler: str, source: ModelSource, out: str) -> list[str]:
    """The compile command of the shared library of ``source``."""
    return [compiler, *STRICT_FLAGS, *OPTIMISE_FLAGS, "-fPIC", "-shared", f"-I{source.folder}",
            str(source.folder / f"{source.robot}_model.c"), "-o", out, "-lm"]


def library_digest(compiler: str, source: ModelSource) -> str:
    """Hash of the compile command (the folder left out: equal bytes give the
    same library wherever they are) and of the bytes it compiles."""
    command = " ".join(compile_command(compiler, source, "OUT")).replace(str(source.folder), "<folder>")
    digest = hashlib.sha256(command.encode())
    for path in _model_files(source):
        digest.update(path.name.encode() + b"\0")
        digest.update(path.read_bytes())
    return digest.hexdigest()[:20]


def shared_library(source: ModelSource) -> Path:
    """The compiled ``lib<robot>_model.so`` of ``source`` (built now when missing).

    Raises:
        NativeUnavailable: no C compiler, or it rejected the source.
    """
    compiler = c_compiler()
    if compiler is None:
        raise NativeUnavailable("no C compiler found (install gcc)")
    library = source.entry / f"lib-{library_digest(compiler, source)}" / f"lib{source.robot}_model.so"
    if library.is_file():
        return library
    library.parent.mkdir(parents=True, exist_ok=True)
    fd, temporary = tempfile.mkstemp(dir=library.parent, prefix=f".{library.name}.", suffix=".tmp")
    os.close(fd)
    try:
        result = subprocess.run(compile_command(compiler, source, temporary), capture_output=True, text=True)
        if result.returncode != 0:
            last = (result.stderr.strip().splitlines() or [f"exit status {result.returncode}"])[-1]
            raise NativeUnavailable(f"compiling {source.folder / (source.robot + '_model.c')} failed: {last}")
        os.replace(temporary, library)
    finally:
        if os.path.exists(temporary):
            os.unlink(temporary)
    return library


#: The size macros of a model header: joints, parameters, task rows, regressor and base columns.
SIZE_MACROS = ("NQ", "NP", "NTASK", "NR", "NB")
#: Quantities whose columns are named by a table of the library (``<robot>_<name>_names``).
NAMED_COLUMNS = ("regressor", "base_regressor")


def header_sizes(header: Path, robot: str) -> dict[str, int]:
    """The :data:`SIZE_MACROS` of a generated model header (``robot``: its C prefix).

    Raises:
        NativeUnavailable: a macro is missing.
    """
    text = header.read_text()
    sizes = {}
    for macro in SIZE_MACROS:
        found = re.search(rf"^#define {robot.upper()}_{macro} (\d+)\b", text, re.M)
        if found is None:
            raise NativeUnavailable(f"{header}: no {robot.upper()}_{macro}")
        sizes[macro] = int(found.group(1))
    return sizes


class NativeModel:
    """A robot's model kernels loaded from their shared library.

    Attributes:
        robot: the C prefix (the robot's name).
        nq, np_, ntask: joints, parameters, task-space rows (the header's).
        nr, nb: columns of the regressor and of the base regressor.
        parameter_names, default_parameters: p[] in declaration order, read
            from the library's own tables.
        source: where the C came from.
    """

    def __init__(self, source: ModelSource) -> None:
        self.source = source
        self.robot = source.robot
        sizes = header_sizes(source.folder / f"{self.robot}_model.h", self.robot)
        self.nq, self.np_, self.ntask = sizes["NQ"], sizes["NP"], sizes["NTASK"]
        self.nr, self.nb = sizes["NR"], sizes["NB"]
        try:
            self._lib = ctypes.CDLL(str(shared_library(source)))
        except OSError as exc:
            raise NativeUnavailable(f"cannot load the model library: {exc}") from None
        defaults = (ctypes.c_double * max(self.np_, 1)).in_dll(self._lib, f"{self.robot}_default_params")
        names = (ctypes.c_char_p * max(self.np_, 1)).in_dll(self._lib, f"{self.robot}_param_names")
        self.default_parameters = np.array(defaults[: self.np_], dtype=float)
        self.parameter_names = tuple(n.decode("ascii") for n in names[: self.np_])
        self._column_names = {}
        for quantity, count in zip(NAMED_COLUMNS, (self.nr, self.nb)):
            table = (ctypes.c_char_p * max(count, 1)).in_dll(self._lib, f"{self.robot}_{quantity}_names")
            self._column_names[quantity] = tuple(n.decode("ascii") for n in table[:count])

    def has(self, name: str) -> bool:
        """Whether the library computes quantity ``name`` as the numeric
        reference defines it (det J only of a square task Jacobian)."""
        if name not in QUANTITY_BY_NAME or not hasattr(self._lib, f"{self.robot}_{name}"):
            return False
        return name != "jacobian_det" or self.ntask == self.nq

    def shape(self, name: str) -> tuple[int, int]:
        if name in _SCALAR:
            return (1, 1)
        return QUANTITY_BY_NAME[name].shape(self.nq, self.ntask, standard=self.nr, base=self.nb)

    def column_names(self, name: str) -> tuple[str, ...] | None:
        """The parameters the columns of quantity ``name`` stand for (the
        regressors', read from the library's tables), else None."""
        return self._column_names.get(name)

    def _function(self, name: str) -> ctypes._CFuncPtr:
        function = getattr(self._lib, f"{self.robot}_{name}")
        function.argtypes = [_DOUBLE_P] * (len(QUANTITY_BY_NAME[name].inputs) + 1)
        function.restype = ctypes.c_int if name in _STATUS_KERNELS else None
        return function

    def evaluate_many(self, name: str, states: list[Mapping[str, np.ndarray]]) -> list[np.ndarray]:
        """Evaluate quantity ``name`` at each state (input name -> vector;
        ``p`` included), one library call per state.

        Raises:
            ValueError: an input has the wrong length, or forward dynamics
                failed at a state (the message says why).
        """
        quantity = QUANTITY_BY_NAME[name]
        function = self._function(name)
        rows, cols = self.shape(name)
        lengths = {"q": self.nq, "dq": self.nq, "ddq": self.nq, "tau": self.nq, "p": self.np_}
        results = []
        for state in states:
            arrays = []
            for key in quantity.inputs:
                vector = np.ascontiguousarray(state[key], dtype=np.float64).reshape(-1)
                if vector.size != lengths[key]:
                    raise ValueError(f"{key}: expected {lengths[key]} values, got {vector.size}")
                arrays.append(vector if vector.size else np.zeros(1))
            out = np.zeros(rows * cols)
            status = function(*(a.ctypes.data_as(_DOUBLE_P) for a in arrays), out.ctypes.data_as(_DOUBLE_P))
            if name in _STATUS_KERNELS and status != 0:
                raise ValueError(_STATUS.get(status, f"forward dynamics status {status}"))
            results.append(out.reshape((rows, cols), order="F"))
        return results

    def evaluate(self, name: str, state: Mapping[str, np.ndarray]) -> np.ndarray:
        """Evaluate quantity ``name`` at one state (see :meth:`evaluate_many`)."""
        return self.evaluate_many(name, [state])[0]
