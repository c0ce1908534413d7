"""A robot's derived models and their numeric reference evaluation.

:func:`derive_model` is the one entry point that turns a description into
symbolic models (cached on disk); :class:`NumericModel` evaluates every
quantity of :mod:`generator.derive.quantities` from them with NumPy.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp

from ..cache import cached
from ..describe.robot import RobotDescription
from .derivatives import inverse_dynamics_derivatives_matrix, jacobian_derivatives_matrix
from .dynamics.lagrange import derive_lagrange
from .dynamics.model import DynamicModel
from .dynamics.newton_euler import derive_newton_euler
from .kinematics import KinematicModel, acceleration_symbol, derive_kinematics
from .numeric import NumericFunction, lambdify_matrix
from .quantities import QUANTITY_BY_NAME, Quantity

if TYPE_CHECKING:
    from ..identify.base import BaseParameters
    from .dynamics.regressor import Regressor


@dataclass(frozen=True)
class RobotModel:
    """Everything derived from one description."""

    desc: RobotDescription
    kin: KinematicModel
    lagrange: DynamicModel | None = None
    newton_euler: DynamicModel | None = None

    def dynamics(self, method: str = "newton-euler") -> DynamicModel:
        """The dynamic model of one formulation.

        Raises:
            ValueError: unknown method, or the model was derived without it.
        """
        found = {"lagrange": self.lagrange, "newton-euler": self.newton_euler}.get(method)
        if method not in ("lagrange", "newton-euler"):
            raise ValueError(f"unknown method {method!r} (lagrange or newton-euler)")
        if found is None:
            raise ValueError(f"the {method} model was not derived")
        return found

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


def derive_model(desc: RobotDescription, *, dynamics: bool = True) -> RobotModel:
    """Derive (or load from the cache) the symbolic models of ``desc``.

    Args:
        desc: the robot.
        dynamics: also derive both dynamic formulations.
    """
    kin = cached("kinematics", desc.derivation_key, lambda: derive_kinematics(desc))
    if not dynamics:
        return RobotModel(desc=desc, kin=kin)
    lagrange = cached("lagrange", desc.derivation_key, lambda: derive_lagrange(desc, kin))
    newton_euler = cached("newton-euler", desc.derivation_key, lambda: derive_newton_euler(desc, kin))
    return RobotModel(desc=desc, kin=kin, lagrange=lagrange, newton_euler=newton_euler)


@dataclass(frozen=True)
class RegressorModel:
    """The dynamic regressor of a robot and its base parameters.

    Attributes:
        regressor: tau = Y pi (:mod:`.dynamics.regressor`), Y of shape (n, r).
        base: the base parameters (:mod:`generator.identify.base`), found at
            the robot file's parameters; Y_base = Y[:, base.independent].
    """

    regressor: Regressor
    base: BaseParameters

    @property
    def standard_names(self) -> tuple[str, ...]:
        """The regressor's columns (``m1``, ``mx1``, ..., ``fc3``)."""
        return self.regressor.names

    @property
    def base_names(self) -> tuple[str, ...]:
        """The base regressor's columns (``zz1R``: R marks a parameter that absorbed others)."""
        return self.base.base_names

    @property
    def base_matrix(self) -> sp.Matrix:
        """Y_base(q, dq, ddq), (n, b)."""
        return sp.Matrix(self.regressor.matrix)[:, list(self.base.independent)]


def derive_regressor_model(model: RobotModel) -> RegressorModel:
    """The regressor and base parameters of ``model`` (cached on disk: the
    exact groupings of a small arm take seconds, e.g. 5 s for enp3dof)."""
    from ..identify.base import Symbols, base_parameters
    from .dynamics.regressor import derive_regressor

    desc = model.desc

    def compute() -> RegressorModel:
        reg = derive_regressor(desc, model.kin)
        y_of = lambdify_matrix([model.q, model.dq, model.ddq, model.p], reg.matrix)
        base = base_parameters(reg, y_of, desc.parameter_vector(), Symbols(model.q, model.dq, model.ddq, model.p))
        return RegressorModel(reg, base)

    return cached("regressor", desc.sha256, compute)


# The columns of drive_constants, in order: the attribute of a joint's drive
# and the C name under which the harness binding exports the column's offset
# (H_DRIVE_<name>). The generated plant and the harness index the constants
# vector only through these (element [column * nq + joint], column-major).
DRIVE_COLUMNS: tuple[tuple[str, str], ...] = (
    ("gear_ratio", "GR"),
    ("torque_constant", "KT"),
    ("back_emf_constant", "KB"),
    ("resistance", "R"),
    ("inductance", "L"),
    ("current_limit", "I_MAX"),
)


def _drive_value(drive: object, attribute: str) -> object:
    value = getattr(drive, attribute) or 0
    return sp.nsimplify(value, rational=True) if attribute == "current_limit" else value


def drive_constants(desc: RobotDescription) -> sp.Matrix:
    """Per joint, the DRIVE_COLUMNS: Gr, Kt, Kb, R, L, current limit (zeros where not given)."""
    rows = []
    for joint in desc.joints:
        drive = joint.drive
        if drive is None:
            rows.append([0] * len(DRIVE_COLUMNS))
            continue
        rows.append([_drive_value(drive, attribute) for attribute, _ in DRIVE_COLUMNS])
    return sp.Matrix(rows)


def symbolic_quantity(model: RobotModel, name: str, method: str = "newton-euler") -> sp.Matrix | None:
    """The SymPy matrix of a quantity, or None when it only exists numerically
    (det J of a large Jacobian, manipulability, forward dynamics and its
    derivatives)."""
    kin = model.kin

    def dyn() -> DynamicModel:
        return model.dynamics(method)

    def kinetic() -> sp.Matrix:
        d = dyn()
        rotors = sum((a * v**2 for a, v in zip(d.armature, d.dq)), sp.Integer(0)) / 2
        return sp.Matrix([[d.kinetic + rotors]])

    table: dict[str, Callable[[], sp.Matrix | None]] = {
        "tool_pose": lambda: sp.Matrix(kin.tool_pose),
        "position": lambda: sp.Matrix(kin.position),
        "jacobian": lambda: sp.Matrix(kin.jacobian),
        "analytic_jacobian": lambda: sp.Matrix(kin.analytic_jacobian),
        "jacobian_dot_dq": lambda: sp.Matrix(kin.jacobian_dot_dq),
        "jacobian_derivatives": lambda: jacobian_derivatives_matrix(sp.Matrix(kin.jacobian), kin.q),
        "jacobian_det": lambda: None if kin.jacobian_det is None else sp.Matrix([[kin.jacobian_det]]),
        "manipulability": lambda: None,
        "mass_matrix": lambda: dyn().mass_matrix,
        "coriolis": lambda: sp.Matrix(dyn().h),
        "coriolis_matrix": lambda: sp.Matrix(dyn().C),
        "gravity": lambda: sp.Matrix(dyn().g),
        "friction": lambda: dyn().friction,
        "bias": lambda: sp.Matrix(dyn().h) + sp.Matrix(dyn().g) + dyn().friction,
        "mass_matrix_bias": lambda: dyn().mass_matrix.row_join(sp.Matrix(dyn().h) + sp.Matrix(dyn().g) + dyn().friction),
        "inverse_dynamics": lambda: dyn().inverse_dynamics,
        "forward_dynamics": lambda: None,
        "inverse_dynamics_derivatives": lambda: inverse_dynamics_derivatives_matrix(
            dyn().inverse_dynamics, model.q, model.dq),
        "forward_dynamics_derivatives": lambda: None,
        "kinetic_energy": kinetic,
        "potential_energy": lambda: sp.Matrix([[dyn().potential]]),
        "drive_constants": lambda: drive_constants(model.desc),
        "regressor": lambda: sp.Matrix(derive_regressor_model(model).regressor.matrix),
        "base_regressor": lambda: derive_regressor_model(model).base_matrix,
    }
    return table[name]()


class NumericModel:
    """Numeric reference evaluation (lambdify) of every quantity."""

    def __init__(self, model: RobotModel, method: str = "newton-euler") -> None:
        self.model = model
        self.method = method
        self._compiled: dict[str, NumericFunction] = {}

    def _groups(self, quantity: Quantity) -> list[tuple[sp.Symbol, ...]]:
        m = self.model
        symbols = {"q": m.q, "dq": m.dq, "ddq": m.ddq, "p": m.p, "tau": ()}
        return [symbols[name] for name in quantity.inputs]

    def _function(self, name: str) -> NumericFunction | None:
        if name not in self._compiled:
            matrix = symbolic_quantity(self.model, name, self.method)
            if matrix is None:
                return None
            self._compiled[name] = lambdify_matrix(self._groups(QUANTITY_BY_NAME[name]), matrix)
        return self._compiled[name]

    def default_p(self) -> np.ndarray:
        return self.model.desc.parameter_vector()

    def column_names(self, name: str) -> tuple[str, ...] | None:
        """The names of a quantity's columns where they are parameters (the
        regressors'), else None."""
        if name == "regressor":
            return derive_regressor_model(self.model).standard_names
        if name == "base_regressor":
            return derive_regressor_model(self.model).base_names
        return None

    def evaluate(
        self,
        name: str,
        q: Sequence[float] | None = None,
        dq: Sequence[float] | None = None,
        ddq: Sequence[float] | None = None,
        p: Sequence[float] | None = None,
        tau: Sequence[float] | None = None,
    ) -> np.ndarray:
        """Evaluate quantity ``name``; missing inputs default to zeros (and the
        default parameters for ``p``). Returns a 2-D array of its shape."""
        quantity = QUANTITY_BY_NAME[name]
        n = self.model.desc.dof
        values = {
            "q": np.zeros(n) if q is None else np.asarray(q, float),
            "dq": np.zeros(n) if dq is None else np.asarray(dq, float),
            "ddq": np.zeros(n) if ddq is None else np.asarray(ddq, float),
            "tau": np.zeros(n) if tau is None else np.asarray(tau, float),
            "p": self.default_p() if p is None else np.asarray(p, float),
        }
        if name == "forward_dynamics":
            return self._forward_dynamics(values)
        if name == "forward_dynamics_derivatives":
            return self._forward_dynamics_derivatives(values)
        if name in ("jacobian_det", "manipulability"):
            return self._task_measure(name, values["q"], values["p"])
        fn = self._function(name)
        if fn is None:
            raise KeyError(name)
        result = fn(*(values[i] for i in quantity.inputs))
        return np.atleast_2d(result) if np.ndim(result) < 2 else result

    def _forward_dynamics(self, v: dict[str, np.ndarray]) -> np.ndarray:
        mass = self.evaluate("mass_matrix", q=v["q"], p=v["p"])
        bias = (self.evaluate("coriolis", q=v["q"], dq=v["dq"], p=v["p"])
                + self.evaluate("gravity", q=v["q"], p=v["p"])
                + self.evaluate("friction", dq=v["dq"], p=v["p"]))
        rhs = v["tau"].reshape(-1, 1) - bias
        try:
            factor = np.linalg.cholesky(mass)
        except np.linalg.LinAlgError:
            raise ValueError("the mass matrix is not positive definite at this state") from None
        return np.linalg.solve(factor.T, np.linalg.solve(factor, rhs))

    def _forward_dynamics_derivatives(self, v: dict[str, np.ndarray]) -> np.ndarray:
        """[d ddq / d q, d ddq / d dq, d ddq / d tau] = [-M^-1 d tau / d q,
        -M^-1 d tau / d dq, M^-1] at ddq = forward dynamics, (n, 3 n)."""
        ddq = self._forward_dynamics(v).ravel()
        partial = self.evaluate("inverse_dynamics_derivatives", q=v["q"], dq=v["dq"], ddq=ddq, p=v["p"])
        mass = self.evaluate("mass_matrix", q=v["q"], p=v["p"])
        n = mass.shape[0]
        return np.linalg.solve(mass, np.hstack([-partial, np.eye(n)]))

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
            return np.array([[float(np.asarray(value).reshape(-1)[0])]])
        gram = jt @ jt.T
        return np.array([[math.sqrt(max(float(np.linalg.det(gram)), 0.0))]])
