"""A robot's derived models and their numeric reference evaluation.

:func:`derive_model` is the one entry point that turns a description into
symbolic models (cached on disk); :class:`NumericModel` evaluates every
quantity of :mod:`generator.quantities` from them with NumPy.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import sympy as sp

from .cache import cached
from .description import RobotDescription
from .kinematics import KinematicModel, acceleration_symbol, derive_kinematics
from .numeric import NumericFunction, lambdify_matrix
from .quantities import QUANTITY_BY_NAME, Quantity


@dataclass(frozen=True)
class RobotModel:
    """Everything derived from one description."""

    desc: RobotDescription
    kin: KinematicModel

    @property
    def q(self) -> tuple[sp.Symbol, ...]:
        return self.kin.q

    @property
    def dq(self) -> tuple[sp.Symbol, ...]:
        return self.kin.dq

    @property
    def ddq(self) -> tuple[sp.Symbol, ...]:
        return tuple(acceleration_symbol(i + 1) for i in range(self.desc.dof))

    @property
    def p(self) -> tuple[sp.Symbol, ...]:
        return self.desc.parameter_symbols


def derive_model(desc: RobotDescription) -> RobotModel:
    """Derive (or load from the cache) the symbolic models of ``desc``."""
    kin = cached("kinematics", desc.sha256, lambda: derive_kinematics(desc))
    return RobotModel(desc=desc, kin=kin)


def symbolic_quantity(model: RobotModel, name: str) -> sp.Matrix | None:
    """The SymPy matrix of a quantity, or None when it only exists numerically
    (e.g. det J of a 6x6 Jacobian, which is not expanded symbolically)."""
    kin = model.kin
    table: dict[str, Callable[[], sp.Matrix | None]] = {
        "tool_pose": lambda: sp.Matrix(kin.tool_pose),
        "position": lambda: sp.Matrix(kin.position),
        "jacobian": lambda: sp.Matrix(kin.jacobian),
        "analytic_jacobian": lambda: sp.Matrix(kin.analytic_jacobian),
        "jacobian_dot_dq": lambda: sp.Matrix(kin.jacobian_dot_dq),
        "jacobian_det": lambda: None if kin.jacobian_det is None else sp.Matrix([[kin.jacobian_det]]),
        "manipulability": lambda: None,
    }
    return table[name]()


class NumericModel:
    """Numeric reference evaluation (lambdify) of every quantity."""

    def __init__(self, model: RobotModel) -> None:
        self.model = model
        self._compiled: dict[str, NumericFunction] = {}

    def _groups(self, quantity: Quantity) -> list[tuple[sp.Symbol, ...]]:
        m = self.model
        symbols = {"q": m.q, "dq": m.dq, "ddq": m.ddq, "p": m.p}
        return [symbols[name] for name in quantity.inputs]

    def _function(self, name: str) -> NumericFunction | None:
        if name not in self._compiled:
            matrix = symbolic_quantity(self.model, name)
            if matrix is None:
                return None
            self._compiled[name] = lambdify_matrix(self._groups(QUANTITY_BY_NAME[name]), matrix)
        return self._compiled[name]

    def default_p(self) -> np.ndarray:
        return self.model.desc.parameter_vector()

    def evaluate(
        self,
        name: str,
        q: Sequence[float] | None = None,
        dq: Sequence[float] | None = None,
        ddq: Sequence[float] | None = None,
        p: Sequence[float] | None = None,
    ) -> np.ndarray:
        """Evaluate quantity ``name``; missing inputs default to zeros (and the
        default parameters for ``p``). Returns a 2-D array of its shape."""
        quantity = QUANTITY_BY_NAME[name]
        n = self.model.desc.dof
        values = {
            "q": np.zeros(n) if q is None else np.asarray(q, float),
            "dq": np.zeros(n) if dq is None else np.asarray(dq, float),
            "ddq": np.zeros(n) if ddq is None else np.asarray(ddq, float),
            "p": self.default_p() if p is None else np.asarray(p, float),
        }
        if name in ("jacobian_det", "manipulability"):
            return self._task_measure(name, values["q"], values["p"])
        fn = self._function(name)
        if fn is None:
            raise KeyError(name)
        result = fn(*(values[i] for i in quantity.inputs))
        return np.atleast_2d(result) if np.ndim(result) < 2 else result

    def task_jacobian(self, q: Sequence[float], p: Sequence[float] | None = None) -> np.ndarray:
        jac = self.evaluate("jacobian", q=q, p=p)
        return jac[list(self.model.kin.task_rows), :]

    def _task_measure(self, name: str, q: np.ndarray, p: np.ndarray) -> np.ndarray:
        jt = self.task_jacobian(q, p)
        if name == "jacobian_det":
            if jt.shape[0] != jt.shape[1]:
                raise ValueError(
                    f"det J needs a square task Jacobian; this one is {jt.shape[0]}x{jt.shape[1]}"
                )
            fn = self._function("jacobian_det")
            value = fn(q, p) if fn is not None else np.linalg.det(jt)
            return np.array([[float(value)]])
        gram = jt @ jt.T
        return np.array([[math.sqrt(max(float(np.linalg.det(gram)), 0.0))]])
