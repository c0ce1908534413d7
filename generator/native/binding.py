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
from concurrent.futures import ThreadPoolExecutor
from collections.abc import Mapping
from typing import Any
from pathlib import Path

import numpy as np

from ..derive.quantities import QUANTITY_BY_NAME
from ..emit.toolchain import LIBRARY_FLAGS, STRICT_FLAGS, c_compiler
from ..errors import GeneratorError
from .batch import SCALAR_KERNELS, STATUS_KERNELS, batch_kernels, batch_source
from .models import ModelSource

_DOUBLE_P = ctypes.POINTER(ctypes.c_double)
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


def _batch_text(source: ModelSource) -> str:
    """The batch loops of the library (:mod:`.batch`), from the model header."""
    header = source.folder / f"{source.robot}_model.h"
    return batch_source(source.robot, batch_kernels(header.read_text(), source.robot,
                                                    header_sizes(header, source.robot)))


def compile_command(compiler: str, source: ModelSource, out: str, batch: str) -> list[str]:
    """The compile command of the shared library of ``source`` (``batch``:
    the path of its ``<robot>_batch.c``)."""
    return [compiler, *STRICT_FLAGS, *LIBRARY_FLAGS, "-fPIC", "-shared", f"-I{source.folder}",
            str(source.folder / f"{source.robot}_model.c"), batch, "-o", out, "-lm"]


def library_digest(compiler: str, source: ModelSource, batch: str) -> str:
    """Hash of the compile command (the folder left out: equal bytes give the
    same library wherever they are) and of the bytes it compiles (``batch``:
    the text of the batch loops)."""
    command = " ".join(compile_command(compiler, source, "OUT", "BATCH")).replace(str(source.folder), "<folder>")
    digest = hashlib.sha256(command.encode())
    for path in _model_files(source):
        digest.update(path.name.encode() + b"\0")
        digest.update(path.read_bytes())
    digest.update(b"batch\0" + batch.encode())
    return digest.hexdigest()[:20]


def shared_library(source: ModelSource) -> Path:
    """The compiled ``lib<robot>_model.so`` of ``source`` with its batch
    loops (built now when missing).

    Raises:
        NativeUnavailable: no C compiler, or it rejected the source.
    """
    compiler = c_compiler()
    if compiler is None:
        raise NativeUnavailable("no C compiler found (install gcc)")
    batch = _batch_text(source)
    library = source.entry / f"lib-{library_digest(compiler, source, batch)}" / f"lib{source.robot}_model.so"
    if library.is_file():
        return library
    library.parent.mkdir(parents=True, exist_ok=True)
    fd, temporary = tempfile.mkstemp(dir=library.parent, prefix=f".{library.name}.", suffix=".tmp")
    os.close(fd)
    batch_fd, batch_path = tempfile.mkstemp(dir=library.parent, prefix=f".{source.robot}_batch.", suffix=".c")
    with os.fdopen(batch_fd, "w") as handle:
        handle.write(batch)
    try:
        result = subprocess.run(compile_command(compiler, source, temporary, batch_path),
                                capture_output=True, text=True)
        if result.returncode != 0:
            last = (result.stderr.strip().splitlines() or [f"exit status {result.returncode}"])[-1]
            raise NativeUnavailable(f"compiling {source.folder / (source.robot + '_model.c')} failed: {last}")
        os.replace(temporary, library)
    finally:
        for path in (temporary, batch_path):
            if os.path.exists(path):
                os.unlink(path)
    return library


#: Fewest states a thread of :meth:`NativeModel.evaluate_batch` is given
#: (below that, starting the thread costs more than it saves).
PARALLEL_CHUNK = 1024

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
        self._lengths = {"q": self.nq, "dq": self.nq, "ddq": self.nq, "tau": self.nq, "p": self.np_}
        self._batch: dict[str, ctypes._CFuncPtr] = {}
        self._single: dict[str, ctypes._CFuncPtr] = {}
        self._threads: tuple[int, ThreadPoolExecutor] | None = None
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
        if name in SCALAR_KERNELS:
            return (1, 1)
        return QUANTITY_BY_NAME[name].shape(self.nq, self.ntask, standard=self.nr, base=self.nb)

    def column_names(self, name: str) -> tuple[str, ...] | None:
        """The parameters the columns of quantity ``name`` stand for (the
        regressors', read from the library's tables), else None."""
        return self._column_names.get(name)

    def symbol(self, name: str) -> Any:
        """The library's function ``<robot>_<name>`` (untyped), or None."""
        return getattr(self._lib, f"{self.robot}_{name}", None)

    def lengths(self) -> dict[str, int]:
        """The length of every kernel input (``p`` too)."""
        return dict(self._lengths)

    def single_function(self, name: str) -> ctypes._CFuncPtr:
        """The C kernel of quantity ``name`` itself (one state), untyped for
        speed (its own function object, not the library attribute): pass
        it ctypes arrays, its inputs and then ``out``; it returns an int
        status for the kernels that have one."""
        function = self._single.get(name)
        if function is None:
            function = self._lib[f"{self.robot}_{name}"]
            function.restype = ctypes.c_int if name in STATUS_KERNELS else None
            self._single[name] = function
        return function

    def _pool(self, threads: int) -> ThreadPoolExecutor:
        """The model's worker threads for split batches (made on first use, kept)."""
        if self._threads is None or self._threads[0] < threads:
            if self._threads is not None:
                self._threads[1].shutdown(wait=False)
            self._threads = (threads, ThreadPoolExecutor(max_workers=threads, thread_name_prefix=self.robot))
        return self._threads[1]

    def _batch_function(self, name: str) -> ctypes._CFuncPtr:
        """The typed C loop of quantity ``name`` (pointers passed as addresses)."""
        function = self._batch.get(name)
        if function is None:
            function = getattr(self._lib, f"{self.robot}_{name}_batch")
            function.argtypes = ([ctypes.c_long] + [ctypes.c_void_p, ctypes.c_long] * len(QUANTITY_BY_NAME[name].inputs)
                                 + [ctypes.c_void_p, ctypes.c_void_p])
            function.restype = ctypes.c_long
            self._batch[name] = function
        return function

    def evaluate_batch(self, name: str, inputs: Mapping[str, np.ndarray], count: int, threads: int = 1
                       ) -> tuple[np.ndarray, np.ndarray | None]:
        """Quantity ``name`` at ``count`` states in one call of its C loop
        (or, with ``threads`` > 1 and at least :data:`PARALLEL_CHUNK`
        states per thread, one call per thread on its slice of the states).

        Args:
            inputs: every input of the quantity (registry order; ``p``
                included): an array of shape ``(count, length)``, one vector
                per state, or ``(length,)``, one vector for every state.

        Returns:
            The results, shape ``(count, rows, cols)``, and the status of
            each state for the kernels that return one (else None).

        Raises:
            ValueError: an input is missing or has the wrong shape.
        """
        quantity = QUANTITY_BY_NAME[name]
        rows, cols = self.shape(name)
        lengths = self._lengths
        pointers: list[tuple[int, int]] = []  # (address, stride in doubles) of each input
        keep = []
        for key in quantity.inputs:
            if key not in inputs:
                raise ValueError(f"{name} needs {key}")
            array = np.ascontiguousarray(inputs[key], dtype=np.float64)
            shared = array.ndim == 1
            if array.shape[-1:] != (lengths[key],) or (not shared and array.shape != (count, lengths[key])):
                want = f"({lengths[key]},) or ({count}, {lengths[key]})"
                raise ValueError(f"{key}: expected shape {want}, got {array.shape}")
            if array.size == 0:  # p of a robot without parameters: a pointer to something
                array = np.zeros(1)
            keep.append(array)
            pointers.append((array.ctypes.data, 0 if shared else lengths[key]))
        out = np.empty((count, rows * cols))
        status = np.zeros(max(count, 1), dtype=np.intc)
        function = self._batch_function(name)

        def run(start: int, stop: int) -> None:
            """The loop over states start..stop-1 (ctypes releases the GIL in it)."""
            arguments: list[Any] = [stop - start]
            for address, stride in pointers:
                arguments += [address + 8 * start * stride, stride]
            arguments += [out.ctypes.data + 8 * start * rows * cols, status.ctypes.data + status.itemsize * start]
            function(*arguments)

        chunks = min(threads, count // PARALLEL_CHUNK) if threads > 1 else 1
        if chunks > 1:
            edges = [count * k // chunks for k in range(chunks + 1)]
            pool = self._pool(chunks)
            for done in [pool.submit(run, a, b) for a, b in zip(edges, edges[1:])]:
                done.result()
        else:
            run(0, count)
        values = out.reshape(count, cols, rows).transpose(0, 2, 1)
        return values, (status[:count] if name in STATUS_KERNELS else None)

    def evaluate_many(self, name: str, states: list[Mapping[str, np.ndarray]]) -> list[np.ndarray]:
        """Evaluate quantity ``name`` at each state (input name -> vector;
        ``p`` included), in one call of the kernel's C loop.

        Raises:
            ValueError: an input has the wrong length, or forward dynamics
                failed at a state (the message says why).
        """
        quantity = QUANTITY_BY_NAME[name]
        lengths = self.lengths()
        stacked = {}
        for key in quantity.inputs:
            vectors = [np.asarray(state[key], dtype=np.float64).reshape(-1) for state in states]
            for vector in vectors:
                if vector.size != lengths[key]:
                    raise ValueError(f"{key}: expected {lengths[key]} values, got {vector.size}")
            stacked[key] = np.array(vectors).reshape(len(states), lengths[key])
        values, status = self.evaluate_batch(name, stacked, len(states))
        if status is not None and np.any(status != 0):
            code = int(status[np.flatnonzero(status)[0]])
            raise ValueError(_STATUS.get(code, f"forward dynamics status {code}"))
        return list(values)

    def evaluate(self, name: str, state: Mapping[str, np.ndarray]) -> np.ndarray:
        """Evaluate quantity ``name`` at one state (see :meth:`evaluate_many`)."""
        return self.evaluate_many(name, [state])[0]
