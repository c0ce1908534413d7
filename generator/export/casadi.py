"""Hand a checked model to CasADi, for MPC and trajectory optimisation.

Each quantity becomes a ``casadi.Function`` over SX symbols with the same
ordered inputs as the C kernels (``q``, ``dq``, ``ddq``, ``tau``, ``p``).
The SymPy expressions are translated operation by operation (no numeric
approximation), inverse dynamics comes from one recursive Newton-Euler pass
(the compact form), and forward dynamics solves ``M ddq = tau - bias`` with
CasADi's linear solver rather than inverting M symbolically. The
derivatives are CasADi's own (algorithmic) Jacobians of those exported
expressions: ``inverse_dynamics_derivatives`` = jacobian(tau, [q; dq]) (CasADi
differentiates sign as 0, as the C kernels do), ``forward_dynamics_derivatives``
= [-M^-1 d tau / d q, -M^-1 d tau / d dq, M^-1] at ddq = forward dynamics, and
``jacobian_derivatives`` = jacobian(vec J, q) laid out as the C kernel's
6 x n n (block k = d J / d q_k). The regressors
(tau = Y pi, tau = Y_base pi_base) keep the C kernels' column order
(:func:`generator.derive.model.derive_regressor_model` names the columns).
"""

from __future__ import annotations

from collections.abc import Sequence

import casadi as ca
import sympy as sp

from ..derive.model import RobotModel, symbolic_quantity

_FUNCTIONS = {
    "sin": ca.sin, "cos": ca.cos, "tan": ca.tan, "sqrt": ca.sqrt, "casadi_sign": ca.sign,
    "casadi_fabs": ca.fabs, "atan2": ca.atan2, "asin": ca.asin, "acos": ca.acos, "atan": ca.atan,
    "exp": ca.exp, "log": ca.log,
}
# the Python printer writes sign(x) and Abs(x) as branches on x, which a
# symbolic SX cannot take: route them to CasADi's own functions instead
_OPAQUE = {sp.sign: sp.Function("casadi_sign"), sp.Abs: sp.Function("casadi_fabs")}

#: quantities exported, with their inputs
EXPORTED = {
    "tool_pose": ("q", "p"),
    "position": ("q", "p"),
    "jacobian": ("q", "p"),
    "mass_matrix": ("q", "p"),
    "coriolis": ("q", "dq", "p"),
    "gravity": ("q", "p"),
    "bias": ("q", "dq", "p"),
    "inverse_dynamics": ("q", "dq", "ddq", "p"),
    "forward_dynamics": ("q", "dq", "tau", "p"),
    "jacobian_derivatives": ("q", "p"),
    "inverse_dynamics_derivatives": ("q", "dq", "ddq", "p"),
    "forward_dynamics_derivatives": ("q", "dq", "tau", "p"),
    "regressor": ("q", "dq", "ddq", "p"),
    "base_regressor": ("q", "dq", "ddq", "p"),
}


#: exported quantities built from other exported Functions, not translated from SymPy
_BUILT_FROM_OTHERS = ("forward_dynamics", "jacobian_derivatives", "inverse_dynamics_derivatives",
                      "forward_dynamics_derivatives")


def _translate(expressions: Sequence[sp.Expr], groups: Sequence[Sequence[sp.Symbol]],
               symbols: Sequence[ca.SX]) -> list[ca.SX]:
    """SymPy expressions -> CasADi SX over the given symbol groups."""
    opaque = [e.replace(sp.sign, _OPAQUE[sp.sign]).replace(sp.Abs, _OPAQUE[sp.Abs]) for e in expressions]
    fn = sp.lambdify([tuple(g) for g in groups], opaque, modules=[_FUNCTIONS, "math"], cse=True)
    values = fn(*[[sym[i] for i in range(sym.numel())] for sym in symbols])
    return [ca.SX(v) if not isinstance(v, ca.SX) else v for v in values]


def _matrix(values: list[ca.SX], rows: int, cols: int) -> ca.SX:
    """Column-major list -> rows x cols SX (CasADi stores column-major too)."""
    return ca.reshape(ca.vertcat(*values), rows, cols)


def sympy_function(name: str, matrix: sp.Matrix, groups: Sequence[Sequence[sp.Symbol]],
                   names: Sequence[str]) -> ca.Function:
    """One SymPy matrix as a ``casadi.Function`` of SX vectors, one input per
    symbol group (named ``names``), output ``out`` of the matrix's shape.

    The translation is the exporter's own (operation by operation, sign and
    Abs routed to CasADi's), for callers that need one expression only, such
    as the excitation optimiser (:mod:`generator.identify.excitation_casadi`).
    """
    matrix = sp.Matrix(matrix)
    rows, cols = matrix.shape
    symbols = [ca.SX.sym(label, len(group)) for label, group in zip(names, groups)]
    flat = [matrix[i, j] for j in range(cols) for i in range(rows)]
    values = _translate(flat, groups, symbols)
    return ca.Function(name, symbols, [_matrix(values, rows, cols)], list(names), ["out"])


def casadi_functions(model: RobotModel) -> dict[str, ca.Function]:
    """``casadi.Function`` s of the model's kinematics and dynamics.

    Args:
        model: a model with both dynamic formulations derived (checked by
            the caller; the generator's pipeline only exports checked ones).

    Returns:
        name -> Function, inputs named as the C kernels' arguments.
    """
    from ..emit.kernels import dynamics_chain, newton_euler_bias, newton_euler_inverse_dynamics

    desc = model.desc
    n = desc.dof
    sym = {
        "q": ca.SX.sym("q", n), "dq": ca.SX.sym("dq", n), "ddq": ca.SX.sym("ddq", n),
        "tau": ca.SX.sym("tau", n), "p": ca.SX.sym("p", len(desc.parameters)),
    }
    groups = {"q": model.q, "dq": model.dq, "ddq": model.ddq, "p": model.p}
    functions: dict[str, ca.Function] = {}
    chain = dynamics_chain(desc)
    values = {symbol: sp.Float(value, 17) for symbol, value in chain.constants.items()}
    matrices = {
        "inverse_dynamics": newton_euler_inverse_dynamics(model, chain).xreplace(values),
        "bias": newton_euler_bias(model, chain).xreplace(values),
    }
    for name, inputs in EXPORTED.items():
        if name in _BUILT_FROM_OTHERS:
            continue
        matrix = matrices.get(name)
        if matrix is None:
            matrix = symbolic_quantity(model, name, "newton-euler")
        matrix = sp.Matrix(matrix)
        rows, cols = matrix.shape
        flat = [matrix[i, j] for j in range(cols) for i in range(rows)]
        used = [i for i in inputs]
        values = _translate(flat, [groups[i] for i in used], [sym[i] for i in used])
        functions[name] = ca.Function(f"{desc.name}_{name}", [sym[i] for i in used],
                                      [_matrix(values, rows, cols)], list(used), ["out"])
    mass = functions["mass_matrix"](sym["q"], sym["p"])
    bias = functions["bias"](sym["q"], sym["dq"], sym["p"])
    ddq = ca.solve(mass, sym["tau"] - bias)
    functions["forward_dynamics"] = ca.Function(
        f"{desc.name}_forward_dynamics", [sym["q"], sym["dq"], sym["tau"], sym["p"]], [ddq],
        ["q", "dq", "tau", "p"], ["out"])
    jac = functions["jacobian"](sym["q"], sym["p"])
    functions["jacobian_derivatives"] = ca.Function(
        f"{desc.name}_jacobian_derivatives", [sym["q"], sym["p"]],
        [ca.reshape(ca.jacobian(ca.vec(jac), sym["q"]), 6, n * n)], ["q", "p"], ["out"])
    tau = functions["inverse_dynamics"](sym["q"], sym["dq"], sym["ddq"], sym["p"])
    partial = ca.jacobian(tau, ca.vertcat(sym["q"], sym["dq"]))
    functions["inverse_dynamics_derivatives"] = ca.Function(
        f"{desc.name}_inverse_dynamics_derivatives", [sym["q"], sym["dq"], sym["ddq"], sym["p"]], [partial],
        ["q", "dq", "ddq", "p"], ["out"])
    at_ddq = functions["inverse_dynamics_derivatives"](sym["q"], sym["dq"], ddq, sym["p"])
    functions["forward_dynamics_derivatives"] = ca.Function(
        f"{desc.name}_forward_dynamics_derivatives", [sym["q"], sym["dq"], sym["tau"], sym["p"]],
        [ca.solve(mass, ca.horzcat(-at_ddq, ca.SX.eye(n)))], ["q", "dq", "tau", "p"], ["out"])
    return {name: functions[name] for name in EXPORTED}


def serialise(functions: Sequence[ca.Function], *, single: bool = False) -> str:
    """The text of a ``.casadi`` file holding ``functions``.

    With ``single`` (exactly one Function) the file is the one
    ``Function.save`` writes, read back by ``casadi.Function.load(path)``;
    otherwise it holds the list, read back in order by
    ``casadi.FileDeserializer(path).unpack()``.
    """
    if single and len(functions) != 1:
        raise ValueError(f"single needs exactly one Function, got {len(functions)}")
    serializer = ca.StringSerializer()
    serializer.pack(functions[0] if single else list(functions))
    return serializer.encode()
