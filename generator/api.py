"""The Python API: a robot's generated C, compiled and called from NumPy.

    >>> from generator import Robot
    >>> robot = Robot.load("robots/enp3dof.yaml")
    >>> robot.mass_matrix([0.1, -0.4, 0.8])                 # (3, 3)
    >>> robot.forward_dynamics(q, dq, tau)                  # q, dq, tau: (N, 3) -> (N, 3)
    >>> robot.inverse_dynamics(q, dq, ddq, p={"m3": 0.5})   # a runtime parameter changed
    >>> log = robot.simulate("scenarios/thesis/pid_long_free.yaml")
    >>> log["q2"], log.q, log.summary["completed"]

``Robot.load`` finds the robot file's generated C (the committed folder of
``generated/``, else the model cache, deriving it the first time), compiles
``<robot>_model.c`` with the batch loops of :mod:`generator.native.batch`
into a shared library (cached by the hash of its sources and compile
command) and binds it with ctypes. There is one method per kernel of the
quantity registry (:data:`generator.derive.quantities.QUANTITIES`), named
and documented as the quantity; its arguments are the quantity's inputs
in registry order (``q``, ``dq``, ``ddq``, ``tau``) and the keyword ``p``.

Shapes: one state is a vector of ``n`` values and gives the quantity's own
shape (a vector for one column, a number for a 1 x 1 result, else a
matrix); a batch is an ``(N, n)`` array (every state input with the same
N, or a single vector shared by all states) and gives those shapes with a
leading N. The batch loops in C: one foreign call for N states.

Errors are :class:`RobotError` (a ``ValueError``), one line each: a wrong
shape, a NaN or infinite input (the input and the state row named), an
unknown parameter name, a failed forward dynamics (row and reason), or a
result that is not finite.
"""

from __future__ import annotations

import ctypes
import inspect
import math
import os
import re
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .derive.quantities import QUANTITIES, QUANTITY_BY_NAME, Quantity
from .errors import GeneratorError
from .native.batch import STATUS_KERNELS
from .native.binding import NativeModel

#: Parameter values: a mapping of names to values (overlaid on the robot
#: file's defaults) or a whole p[] vector in declaration order.
Parameters = Mapping[str, float] | Sequence[float] | np.ndarray | None


class RobotError(ValueError):
    """A call of the Python API with bad input, or whose result is unusable."""


@dataclass(frozen=True)
class IKResult:
    """One inverse-kinematics solution.

    Attributes:
        q: the joint values (rad, m); None when the status is not ``ok`` or
            ``singular`` for the closed form (the numeric solver's best
            iterate otherwise).
        status: ``ok``, ``singular``, ``unreachable``, ``limits``,
            ``not_converged``, ``bad_input`` or ``not_finite`` (the model
            header's status codes).
        residual: the final error norm (m; weighted units for a pose), 0
            for the closed form.
        method: ``closed_form``, ``numeric`` or ``pose``.
    """

    q: np.ndarray | None
    status: str
    residual: float
    method: str

    @property
    def ok(self) -> bool:
        return self.status in ("ok", "singular")


@dataclass
class SimulationLog:
    """A harness run of a scenario, as arrays: ``log[column]`` (the
    ``log.csv`` columns: ``t``, ``q1``, ``qd1``, ``u1``, ...), the joint
    blocks ``log.q``, ``log.qd``, ``log.dq``, ``log.dqd``, ``log.u``,
    ``log.i``, ``log.v`` (shape (rows, n)) and the run's ``summary``
    (the ``summary.json`` of ``sim``)."""

    columns: dict[str, np.ndarray]
    summary: dict[str, Any]
    dof: int = field(default=0)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]

    def __contains__(self, name: object) -> bool:
        return name in self.columns

    @property
    def t(self) -> np.ndarray:
        return self.columns["t"]

    def block(self, prefix: str) -> np.ndarray:
        """Columns ``<prefix>1..<prefix>n`` stacked: shape (rows, n)."""
        return np.column_stack([self.columns[f"{prefix}{i}"] for i in range(1, self.dof + 1)])

    q = property(lambda self: self.block("q"), doc="joint positions (rad, m)")
    qd = property(lambda self: self.block("qd"), doc="desired joint positions (rad, m)")
    dq = property(lambda self: self.block("dq"), doc="joint velocities (rad/s, m/s)")
    dqd = property(lambda self: self.block("dqd"), doc="desired joint velocities")
    u = property(lambda self: self.block("u"), doc="commanded joint torques (N m, N)")
    i = property(lambda self: self.block("i"), doc="drive currents (A)")
    v = property(lambda self: self.block("v"), doc="drive voltages (V)")


#: The header's status macros, e.g. ``#define ENP3DOF_UNREACHABLE 2``.
_STATUS_MACRO = r"^#define {upper}_([A-Z_]+) (\d+) +/\*"
#: Statuses that are not errors of a kernel call.
_IK_STATUS = ("OK", "SINGULAR", "UNREACHABLE", "LIMITS", "NOT_CONVERGED", "NOT_POSITIVE", "BAD_INPUT",
              "NOT_FINITE")
_DOUBLE_P = ctypes.POINTER(ctypes.c_double)


class Robot:
    """A robot's compiled model kernels. Create with :meth:`load`."""

    def __init__(self, native: NativeModel, path: Path, threads: int | None = None) -> None:
        self._native = native
        #: Threads of a large batch (each takes a slice of the states; the C
        #: loops run without the GIL); default: the machine's cores.
        self.threads = max(1, threads if threads is not None else (os.cpu_count() or 1))
        self.path = path
        self.name = native.robot
        self.dof = native.nq
        self.parameter_names: tuple[str, ...] = native.parameter_names
        self.default_parameters: np.ndarray = native.default_parameters.copy()
        self.default_parameters.flags.writeable = False
        header = (native.source.folder / f"{self.name}_model.h").read_text()
        codes = dict((int(v), k.lower()) for k, v in re.findall(
            _STATUS_MACRO.format(upper=self.name.upper()), header, re.M) if k in _IK_STATUS)
        self._status_names = codes
        self._vector_type = ctypes.c_double * self.dof
        self._default_p = (ctypes.c_double * max(len(self.parameter_names), 1))(*self.default_parameters)
        self._shapes: dict[str, tuple[int, int]] = {}

    @classmethod
    def load(cls, path: str | Path, *, threads: int | None = None) -> Robot:
        """The compiled model of a robot file (YAML description); ``threads``:
        of a large batch (default: the machine's cores; 1: one loop).

        The first load of a robot file derives and compiles its model (as
        ``eval`` does: a minute for 7 joints), later ones find it in the
        cache (a hash and a ``dlopen``).

        Raises:
            GeneratorError: the file is not a valid description, or no C
                compiler is available.
        """
        from .native.models import find_kernel_source, kernel_source

        path = Path(path)
        source = find_kernel_source(path)
        if source is None:
            from .describe.loader import load_description

            source = kernel_source(load_description(path))
        return cls(NativeModel(source), path, threads)

    def __repr__(self) -> str:
        return f"Robot({self.name!r}, dof={self.dof}, from {str(self.path)!r})"

    @property
    def origin(self) -> str:
        """Where the compiled C came from (committed folder or cache entry)."""
        return self._native.source.origin

    @property
    def quantities(self) -> tuple[str, ...]:
        """The quantities this robot's library computes (the methods of this object)."""
        return tuple(q.name for q in QUANTITIES if self._native.has(q.name))

    # ------------------------------------------------------------ parameters

    def parameters(self, p: Parameters = None) -> np.ndarray:
        """p[] in declaration order: the defaults, with ``p`` applied (a
        mapping of names to values, or a whole vector).

        Raises:
            RobotError: an unknown name, a wrong length or a non-finite value.
        """
        if p is None:
            return self.default_parameters.copy()
        if isinstance(p, Mapping):
            values = self.default_parameters.copy()
            index = {name: k for k, name in enumerate(self.parameter_names)}
            for name, value in p.items():
                if name not in index:
                    raise RobotError(f"p: {self.name} has no parameter {name!r} "
                                     f"(parameters: {', '.join(self.parameter_names) or 'none'})")
                try:
                    values[index[name]] = float(value)
                except (TypeError, ValueError):
                    raise RobotError(f"p: {name} is {value!r}, not a number") from None
        else:
            try:
                values = np.asarray(p, dtype=np.float64)
            except (TypeError, ValueError):
                raise RobotError("p: not an array of numbers") from None
            if values.shape != (len(self.parameter_names),) and values.ndim != 2:
                raise RobotError(f"p: expected {len(self.parameter_names)} values, got shape {values.shape}")
        bad = ~np.isfinite(values)
        if np.any(bad):
            where = np.argwhere(bad)[0]
            raise RobotError(f"p: {self.parameter_names[where[-1]]} is {values[tuple(where)]}, not finite")
        return values

    # --------------------------------------------------------------- kernels

    def _evaluate(self, quantity: Quantity, arguments: Sequence[Any], p: Parameters) -> np.ndarray:
        """Quantity at one state or a batch (the module's shape rules)."""
        n = self.dof
        inputs: dict[str, np.ndarray] = {}
        count: int | None = None
        for key, value in zip(quantity.inputs, arguments):  # the state inputs come first
            try:
                array = np.asarray(value, dtype=np.float64)
            except (TypeError, ValueError):
                raise RobotError(f"{quantity.name}: {key} is not an array of numbers") from None
            if array.ndim not in (1, 2) or array.shape[-1] != n:
                raise RobotError(f"{quantity.name}: {key} must have shape ({n},) or (N, {n}), got {array.shape}")
            if array.ndim == 2:
                if count is not None and array.shape[0] != count:
                    raise RobotError(f"{quantity.name}: {key} has {array.shape[0]} states, another input {count}")
                count = array.shape[0]
            if not np.isfinite(array).all():
                where = np.argwhere(~np.isfinite(array))[0]
                row = f" at state {where[0]}" if array.ndim == 2 else ""
                raise RobotError(f"{quantity.name}: {key}[{where[-1]}] is {array[tuple(where)]}, not finite{row}")
            inputs[key] = array
        pv = self.default_parameters if p is None else self.parameters(p)
        if pv.ndim == 2:
            if pv.shape[1] != len(self.parameter_names) or (count is not None and pv.shape[0] != count):
                raise RobotError(f"p: expected shape ({len(self.parameter_names)},) or "
                                 f"({count or 'N'}, {len(self.parameter_names)}), got {pv.shape}")
            count = pv.shape[0]
        inputs["p"] = pv
        single = count is None
        values, status = self._native.evaluate_batch(quantity.name, inputs, 1 if single else count, self.threads)
        if status is not None and status.any():
            row = int(np.flatnonzero(status)[0])
            reason = self._status_names.get(int(status[row]), f"status {int(status[row])}").replace("_", " ")
            raise RobotError(f"{quantity.name}: {reason}" + ("" if single else f" at state {row}"))
        if not np.isfinite(values).all():
            finite = np.isfinite(values).reshape(values.shape[0], -1).all(axis=1)
            row = int(np.flatnonzero(~finite)[0])
            raise RobotError(f"{quantity.name}: the result is not finite" + ("" if single else f" at state {row}"))
        rows, cols = values.shape[1:]
        if rows * cols == 1:
            shaped = values.reshape(values.shape[0])
        elif cols == 1:
            shaped = values.reshape(values.shape[0], rows)
        else:
            shaped = values
        return shaped[0] if single else shaped

    def _single_call(self, name: str, arguments: Sequence[Any], status_kernel: bool) -> Any:
        """Quantity ``name`` at one state with the default parameters, or
        None when an input is not a finite vector of n values (or the
        kernel fails): the general path then raises the error. A kernel
        with a status checks its inputs and result itself (BAD_INPUT,
        NOT_FINITE), so they are not checked twice."""
        n = self.dof
        buffers = []
        for value in arguments:
            if isinstance(value, np.ndarray):
                if value.ndim != 1:  # a batch
                    return None
                values = value.tolist()
            else:
                values = value
            if not isinstance(values, (list, tuple)) or len(values) != n:
                return None
            try:
                if not status_kernel and not all(map(math.isfinite, values)):
                    return None
                buffers.append(self._vector_type(*values))
            except TypeError:
                return None
        shape = self._shapes.get(name)
        if shape is None:
            if not self._native.has(name):
                return None
            shape = self._shapes[name] = self._native.shape(name)
        rows, cols = shape
        out = (ctypes.c_double * (rows * cols))()
        code = self._native.single_function(name)(*buffers, self._default_p, out)
        if status_kernel:
            if code != 0:
                return None
        elif not all(map(math.isfinite, out)):
            return None
        if rows * cols == 1:
            return np.float64(out[0])
        result = np.array(out)
        return result if cols == 1 else result.reshape((rows, cols), order="F")

    # ------------------------------------------------------------------- IK

    def _ik_call(self, name: str) -> Any:
        function = self._native.symbol(name)
        if function is None:
            raise RobotError(f"{name}: {self.name} has no such kernel")
        return function

    def ik(self, target: Sequence[float], *, branch: int | None = None, q0: Sequence[float] | None = None,
           p: Parameters = None, tolerance: float = 1e-10, max_iterations: int = 200) -> IKResult:
        """Position inverse kinematics of a tool position ``target`` (m).

        With ``branch`` (0, 1, ...; the header documents each), the robot's
        closed form; else damped least squares from ``q0`` (default: zeros),
        kept inside the joint limits.
        """
        position = self._vector(target, 3, "target")
        pv = self.parameters(p)
        q = np.zeros(self.dof)
        if branch is not None:
            if q0 is not None:
                raise RobotError("ik: give branch (closed form) or q0 (numeric), not both")
            function = self._ik_call("ik_closed_form")
            function.argtypes = [_DOUBLE_P, ctypes.c_int, _DOUBLE_P, _DOUBLE_P]
            function.restype = ctypes.c_int
            code = function(_pointer(position), int(branch), _pointer(pv), _pointer(q))
            status = self._status_names.get(code, f"status {code}")
            return IKResult(q if status in ("ok", "singular") else None, status, 0.0, "closed_form")
        start = np.zeros(self.dof) if q0 is None else self._vector(q0, self.dof, "q0")
        if not (tolerance > 0 and max_iterations >= 0):
            raise RobotError("ik: tolerance must be > 0 and max_iterations >= 0")
        function = self._ik_call("ik_numeric")
        function.argtypes = [_DOUBLE_P, _DOUBLE_P, _DOUBLE_P, ctypes.c_int, ctypes.c_double, _DOUBLE_P, _DOUBLE_P]
        function.restype = ctypes.c_int
        residual = np.zeros(1)
        code = function(_pointer(position), _pointer(start), _pointer(pv), int(max_iterations), float(tolerance),
                        _pointer(q), _pointer(residual))
        return IKResult(q, self._status_names.get(code, f"status {code}"), float(residual[0]), "numeric")

    def ik_pose(self, target: np.ndarray, *, q0: Sequence[float] | None = None, p: Parameters = None,
                w_position: float = 1.0, w_orientation: float = 1.0, tolerance: float = 1e-10,
                max_iterations: int = 200) -> IKResult:
        """Full-pose inverse kinematics of a 4 x 4 tool pose ``target`` (the
        rotation and the position in m) by Levenberg-Marquardt from ``q0``."""
        pose = np.asarray(target, dtype=np.float64)
        if pose.shape != (4, 4):
            raise RobotError(f"ik_pose: target must be a 4 x 4 pose, got shape {pose.shape}")
        flat = np.ascontiguousarray(pose.reshape(-1, order="F"))
        start = np.zeros(self.dof) if q0 is None else self._vector(q0, self.dof, "q0")
        pv = self.parameters(p)
        function = self._ik_call("ik_pose")
        function.argtypes = [_DOUBLE_P, _DOUBLE_P, _DOUBLE_P, ctypes.c_double, ctypes.c_double, ctypes.c_int,
                             ctypes.c_double, _DOUBLE_P, _DOUBLE_P]
        function.restype = ctypes.c_int
        q, residual = np.zeros(self.dof), np.zeros(1)
        code = function(_pointer(flat), _pointer(start), _pointer(pv), float(w_position), float(w_orientation),
                        int(max_iterations), float(tolerance), _pointer(q), _pointer(residual))
        status = self._status_names.get(code, f"status {code}")
        return IKResult(None if status == "bad_input" else q, status, float(residual[0]), "pose")

    def _vector(self, value: Any, length: int, what: str) -> np.ndarray:
        array = np.ascontiguousarray(value, dtype=np.float64)
        if array.shape != (length,):
            raise RobotError(f"{what}: expected {length} values, got shape {array.shape}")
        if not np.all(np.isfinite(array)):
            raise RobotError(f"{what}: {array.tolist()} has a value that is not finite")
        return array

    # ----------------------------------------------------------- simulation

    def simulate(self, scenario: str | Path) -> SimulationLog:
        """Run a scenario of this robot in the fixed-step C harness (as
        ``sim``) and return its log as arrays, read from the harness's
        binary log (no CSV). No result folder is written.

        Raises:
            GeneratorError: the scenario is invalid (file, key and problem
                named) or is for another robot; the harness failed. A
                diverged run is not an error: ``summary["completed"]`` is
                False and ``summary["message"]`` says why.
        """
        from .simulate.runner import execute_scenario
        from .simulate.scenario import load_scenario

        loaded = load_scenario(scenario)
        if loaded.robot.name != self.name:
            raise RobotError(f"{scenario}: the scenario is for robot {loaded.robot.name!r}, not {self.name!r}")
        with tempfile.TemporaryDirectory(prefix="robogen-simulate-") as folder:
            execution = execute_scenario(loaded, Path(folder), binary_log=True)
        return SimulationLog(execution.log, execution.summary, self.dof)


def _pointer(array: np.ndarray) -> Any:
    return array.ctypes.data_as(_DOUBLE_P)


def _kernel_method(quantity: Quantity) -> Any:
    """The method of quantity ``quantity``: its state inputs, then ``p``.

    One state with the default parameters takes a short path (plain lists
    into ctypes arrays, the kernel called directly: a few microseconds);
    anything else, or any input that path cannot take as it is, goes
    through :meth:`Robot._evaluate`, which also words the errors."""
    state = [k for k in quantity.inputs if k != "p"]
    name = quantity.name
    status_kernel = name in STATUS_KERNELS

    def method(self: Robot, *arguments: Any, p: Parameters = None) -> Any:
        if len(arguments) != len(state):
            raise RobotError(f"{name} takes {', '.join(state) or 'no state'} "
                             f"({len(state)} arrays), got {len(arguments)}")
        if p is None:
            fast = self._single_call(name, arguments, status_kernel)
            if fast is not None:
                return fast
        if not self._native.has(name):
            raise RobotError(f"{name}: {self.name}'s library does not compute it")
        return self._evaluate(quantity, arguments, p)

    parameters = [inspect.Parameter("self", inspect.Parameter.POSITIONAL_ONLY)]
    parameters += [inspect.Parameter(k, inspect.Parameter.POSITIONAL_ONLY) for k in state]
    parameters.append(inspect.Parameter("p", inspect.Parameter.KEYWORD_ONLY, default=None))
    method.__signature__ = inspect.Signature(parameters)  # type: ignore[attr-defined]
    method.__name__ = method.__qualname__ = name
    method.__doc__ = (f"{quantity.doc} [{quantity.unit}].\n\n"
                      f"Inputs: {', '.join(state) or 'none'} (one state: (n,); a batch: (N, n)), "
                      f"p (mapping or vector, default the robot file's).")
    return method


for _quantity in QUANTITIES:
    if _quantity.name in ("ik", "simulate", "parameters", "load"):
        raise GeneratorError(f"quantity {_quantity.name!r} would shadow a Robot method")
    setattr(Robot, _quantity.name, _kernel_method(_quantity))
