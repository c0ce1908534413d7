"""The registry of quantities: one table that the CLI, the numeric reference,
the code generator, the tests and the docs all iterate over.

A quantity has a name (also the C kernel suffix), ordered inputs, an output
shape in terms of ``n`` (number of joints), ``m`` (task-space rows), ``r``
(standard dynamic parameters of the robot's regressor) and ``b`` (its base
parameters), units and a description.
"""

from __future__ import annotations

from dataclasses import dataclass

#: The inputs a quantity may take, in this canonical order.
INPUT_ORDER = ("q", "dq", "ddq", "tau", "p")

INPUT_DOC = {
    "q": "joint positions (rad or m), length n",
    "dq": "joint velocities (rad/s or m/s), length n",
    "ddq": "joint accelerations (rad/s^2 or m/s^2), length n",
    "tau": "joint torques or forces (N m or N), length n",
    "p": "robot parameters in declaration order, length np",
}

#: Unit of the regressors' entries: per column, tau's unit over the parameter's
REGRESSOR_UNIT = "mixed: N m or N per unit of the column's parameter"


@dataclass(frozen=True)
class Quantity:
    """One computable quantity of a robot model.

    Attributes:
        name: identifier (CLI name, C kernel suffix).
        inputs: ordered subset of :data:`INPUT_ORDER`.
        rows, cols: output shape; the string ``"n"`` means the joint count
            (``"n+1"`` one more, ``"2n"``, ``"3n"`` and ``"n*n"`` multiples),
            ``"m"`` the task-space rows, ``"r"`` the
            regressor's standard parameters and ``"b"`` its base parameters.
        unit: unit of the output entries.
        doc: one-line description (thesis equation where there is one).
        family: ``kinematics`` or ``dynamics``.
    """

    name: str
    inputs: tuple[str, ...]
    rows: int | str
    cols: int | str
    unit: str
    doc: str
    family: str = "kinematics"

    def shape(self, dof: int, task_dim: int = 0, *, standard: int | None = None,
              base: int | None = None) -> tuple[int, int]:
        """Numeric output shape for a robot with ``dof`` joints, ``task_dim``
        task-space rows, ``standard`` regressor columns and ``base`` base
        parameters.

        Raises:
            ValueError: the shape needs ``standard`` or ``base`` and it was not given.
        """

        def size(value: int | str) -> int:
            if value == "n":
                return dof
            if value == "n+1":
                return dof + 1
            if value in _MULTIPLES:
                return _MULTIPLES[value](dof)
            if value == "m":
                return task_dim
            if value in ("r", "b"):
                given = standard if value == "r" else base
                if given is None:
                    what = "standard" if value == "r" else "base"
                    raise ValueError(f"{self.name}: its shape needs the number of {what} parameters")
                return given
            return int(value)

        return size(self.rows), size(self.cols)


#: The sizes that are functions of the joint count n beyond n and n+1.
_MULTIPLES = {"2n": lambda n: 2 * n, "3n": lambda n: 3 * n, "n*n": lambda n: n * n}

#: Unit of the derivative kernels' entries.
DERIVATIVE_UNIT = "mixed: the output's unit per unit of the column's input"


QUANTITIES: tuple[Quantity, ...] = (
    Quantity("tool_pose", ("q", "p"), 4, 4, "m (translation), 1 (rotation)",
             "tool pose R T_E = base * 0T_n * tool (I-12)"),
    Quantity("position", ("q", "p"), 3, 1, "m", "tool position r = f_r(q) (I-8)"),
    Quantity("jacobian", ("q", "p"), 6, "n", "m/rad or 1",
             "geometric Jacobian [J_v; J_w] by cross products (I-31..I-35)"),
    Quantity("analytic_jacobian", ("q", "p"), 3, "n", "m/rad or 1",
             "analytic Jacobian J_r = d r / d q^T of the position (I-17)"),
    Quantity("jacobian_dot_dq", ("q", "dq", "p"), 6, 1, "m/s^2, rad/s^2",
             "d/dt(J) * dq, the velocity-product acceleration term of I-83"),
    Quantity("jacobian_derivatives", ("q", "p"), 6, "n*n", "m/rad^2, 1/rad or 1",
             "d J / d q_k of the geometric Jacobian J (6 x n), block k (columns k n .. k n + n - 1) "
             "= d J / d q_k: entry (i, j + n k) = d J_ij / d q_k; the tool position's derivative d r / d q "
             "is analytic_jacobian"),
    Quantity("jacobian_det", ("q", "p"), 1, 1, "depends on the task space",
             "determinant of the square task Jacobian (I-38)"),
    Quantity("manipulability", ("q", "p"), 1, 1, "depends on the task space",
             "manipulability w = sqrt(det(J J^T)) of the task Jacobian (I-47)"),
    Quantity("mass_matrix", ("q", "p"), "n", "n", "kg m^2, kg",
             "joint-space mass matrix M(q) + Gr^2 Ma (I-52, I-75)", "dynamics"),
    Quantity("coriolis", ("q", "dq", "p"), "n", 1, "N m, N",
             "Coriolis and centrifugal vector h(q, dq) (I-53)", "dynamics"),
    Quantity("coriolis_matrix", ("q", "dq", "p"), "n", "n", "N m s, N s",
             "Christoffel Coriolis matrix C(q, dq), C dq = h", "dynamics"),
    Quantity("gravity", ("q", "p"), "n", 1, "N m, N", "gravity vector g(q) (I-54)", "dynamics"),
    Quantity("friction", ("dq", "p"), "n", 1, "N m, N",
             "joint friction (V + Gr^2 Va) dq + Coulomb (I-64, I-75)", "dynamics"),
    Quantity("bias", ("q", "dq", "p"), "n", 1, "N m, N",
             "non-linear effects h + g + friction: tau at ddq = 0", "dynamics"),
    Quantity("mass_matrix_bias", ("q", "dq", "p"), "n", "n+1", "kg m^2 (columns 1..n), N m (column n+1)",
             "[M(q) + Gr^2 Ma, bias(q, dq)] from one shared pass: what forward dynamics and computed torque need",
             "dynamics"),
    Quantity("inverse_dynamics", ("q", "dq", "ddq", "p"), "n", 1, "N m, N",
             "joint torques tau = (M + Gr^2 Ma) ddq + h + g + friction (I-75)", "dynamics"),
    Quantity("forward_dynamics", ("q", "dq", "tau", "p"), "n", 1, "rad/s^2, m/s^2",
             "joint accelerations ddq solving (M + Gr^2 Ma) ddq = tau - h - g - friction", "dynamics"),
    Quantity("inverse_dynamics_derivatives", ("q", "dq", "ddq", "p"), "n", "2n", DERIVATIVE_UNIT,
             "[d tau / d q, d tau / d dq] of inverse_dynamics, friction included (viscous in d tau / d dq; "
             "Coulomb sign(dq) contributes 0, its derivative away from dq = 0); d tau / d ddq is "
             "mass_matrix", "dynamics"),
    Quantity("forward_dynamics_derivatives", ("q", "dq", "tau", "p"), "n", "3n", DERIVATIVE_UNIT,
             "[d ddq / d q, d ddq / d dq, d ddq / d tau] of forward_dynamics: -M^-1 d tau / d q, "
             "-M^-1 d tau / d dq at ddq = forward_dynamics, and M^-1 (M + Gr^2 Ma factored once)",
             "dynamics"),
    Quantity("kinetic_energy", ("q", "dq", "p"), 1, 1, "J",
             "kinetic energy of links and rotors, dq^T (M + Gr^2 Ma) dq / 2", "dynamics"),
    Quantity("potential_energy", ("q", "p"), 1, 1, "J", "gravitational potential energy", "dynamics"),
    Quantity("regressor", ("q", "dq", "ddq", "p"), "n", "r", REGRESSOR_UNIT,
             "dynamic regressor Y(q, dq, ddq), tau = Y pi; columns (pi): per link m, mx, my, mz, xx, xy, "
             "xz, yy, yz, zz in its joint frame (first moment m c, inertia about the frame origin), then "
             "per joint ia, fv, fc, fo where the robot file has them", "dynamics"),
    Quantity("base_regressor", ("q", "dq", "ddq", "p"), "n", "b", REGRESSOR_UNIT,
             "base regressor Y_base, the regressor's independent columns (chosen at the robot file's "
             "parameters): tau = Y_base pi_base", "dynamics"),
    Quantity("drive_constants", ("p",), "n", 6, "1, N m/A, V s/rad, ohm, H, A",
             "per joint: gear ratio Gr, Kt, Kb, R, L, current limit (0 where not given)", "drive"),
)

QUANTITY_BY_NAME = {q.name: q for q in QUANTITIES}


def quantity(name: str) -> Quantity:
    """Look a quantity up by name.

    Raises:
        KeyError: no such quantity.
    """
    return QUANTITY_BY_NAME[name]
