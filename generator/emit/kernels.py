"""Plan every model kernel of a checked robot model.

The result, :class:`ModelPlan`, holds only strings, numbers and small
records: it is what the model templates receive.

Symbolic kernels (CSE + printing) are the quantities of the registry that
have a SymPy form; inverse dynamics is emitted from one recursive
Newton-Euler pass (the cheaper form; the Lagrange form's operation count is
recorded beside it). Kernels that are algorithms rather than expressions
(forward dynamics by Cholesky, manipulability, numeric IK, the closed-form
IK) are written in the template and call the symbolic ones.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace

import sympy as sp

from ..verify.checks import CheckedModel
from ..describe.robot import RobotDescription
from ..derive.dynamics.chain import JointFrame, joint_frames
from ..derive.dynamics.base_form import link_bodies, regrouped_values
from ..derive.dynamics.crba import Composite, crba_mass_matrix
from ..derive.dynamics.newton_euler import newton_euler
from ..derive.derivatives import inverse_dynamics_derivatives_matrix
from ..derive.ik import closed_form_for
from ..derive.kinematics import TASK_ROWS
from ..derive.dynamics.regressor import parameter_doc
from ..derive.model import RegressorModel, RobotModel, derive_regressor_model, symbolic_quantity
from ..describe.names import identifier_problem, prefix_problem
from ..derive.quantities import INPUT_DOC, QUANTITY_BY_NAME
from .ldlt import MassSolvePlan, mass_solve_plan
from .plan import KernelPlan, plan_kernel, slot_map
from .printer import LINE_WIDTH, KernelPrinter, c_double
from .ctext import CText, c_text, require_c_text
from .provenance import Provenance, provenance_of

#: Kernels emitted from a SymPy matrix, in header order.
SYMBOLIC_KERNELS = (
    "tool_pose", "position", "jacobian", "analytic_jacobian", "jacobian_dot_dq", "jacobian_derivatives",
    "jacobian_det", "mass_matrix", "coriolis", "coriolis_matrix", "gravity", "friction", "bias",
    "mass_matrix_bias", "inverse_dynamics", "inverse_dynamics_derivatives", "kinetic_energy", "potential_energy", "drive_constants",
    "regressor", "base_regressor",
)


@dataclass(frozen=True)
class ParameterRecord:
    index: int
    name: str
    macro: str
    default: str
    unit: CText  #: made by c_text()
    doc: CText  #: made by c_text()

    def __post_init__(self) -> None:
        require_c_text(self, "unit", "doc")


@dataclass(frozen=True)
class ColumnRecord:
    """One column of a regressor kernel: its parameter.

    Attributes:
        index: the column (j of out[i + NQ*j]).
        name: the parameter (``zz1``; ``zz1R`` for a base one that absorbed others).
        macro: its index macro (``ENP3DOF_REG_ZZ1``, ``ENP3DOF_BASE_ZZ1R``).
        doc: one line on it: the standard parameter's meaning and unit, the
            regressor column a base column is.
        grouping: wrapped lines of the base parameter as a combination of
            standard ones (empty for a regressor column and for a base one
            that is a standard parameter alone).
    """

    index: int
    name: str
    macro: str
    doc: CText
    grouping: tuple[CText, ...] = ()

    def __post_init__(self) -> None:
        require_c_text(self, "doc")
        if not all(isinstance(line, CText) for line in self.grouping):
            raise TypeError("ColumnRecord.grouping must be made by c_text()")


@dataclass(frozen=True)
class RegressorColumns:
    """The columns of ``<robot>_regressor`` and ``<robot>_base_regressor``."""

    standard: tuple[ColumnRecord, ...]
    base: tuple[ColumnRecord, ...]
    exact: bool  #: whether the groupings are exact (else numeric, 12 digits)


@dataclass(frozen=True)
class JointRecord:
    index: int
    name: str
    type: str
    lower: str
    upper: str


@dataclass(frozen=True)
class KernelRecord:
    """A kernel as the template lays it out."""

    name: str
    c_name: str
    signature: str
    arguments: tuple[tuple[str, str], ...]
    output_doc: str
    rows: int
    cols: int
    plan: KernelPlan | None


@dataclass(frozen=True)
class ClosedFormIK:
    """A C closed-form IK as the model templates include it: its templates
    (``templates/model/ik/``) and the printed parameter expressions it binds."""

    name: str
    template: str
    header_template: str
    lengths: tuple[tuple[str, str], ...]
    uses_p: bool


@dataclass(frozen=True)
class ModelPlan:
    """Everything the model templates need (strings and small records)."""

    provenance: Provenance
    nq: int
    np_: int
    ntask: int
    task_rows: tuple[int, ...]
    task_names: str
    params: tuple[ParameterRecord, ...]
    joints: tuple[JointRecord, ...]
    kernels: tuple[KernelRecord, ...]
    symbolic_det: bool
    uses_sign: bool
    closed_form: ClosedFormIK | None
    #: the Lagrange (trace) form's operations after CSE, for the record (the manifest); set by
    #: :func:`lagrange_inverse_dynamics_operations` where asked for, else None
    lagrange_inverse_dynamics_ops: int | None
    columns: RegressorColumns
    mass_solve: MassSolvePlan  #: the body of forward dynamics (M, bias and L D L^T in one pass)

    @property
    def nr(self) -> int:
        """Columns of the regressor (standard dynamic parameters)."""
        return len(self.columns.standard)

    @property
    def nb(self) -> int:
        """Columns of the base regressor (base parameters)."""
        return len(self.columns.base)

    def kernel(self, name: str) -> KernelRecord:
        return next(k for k in self.kernels if k.name == name)


def parameter_macro(upper: str, name: str) -> str:
    """The index macro of parameter ``name`` in ``p[]`` (``ENP3DOF_P_GR``)."""
    return f"{upper}_P_{name.upper()}"


def column_macro(upper: str, kind: str, name: str) -> str:
    """The index macro of a regressor column (``ENP3DOF_REG_ZZ1``) or base one (``ENP3DOF_BASE_ZZ1R``)."""
    return f"{upper}_{kind}_{name.upper()}"


#: Width of the wrapped grouping lines in the header's comment table.
_GROUPING_WIDTH = 88


def regressor_columns(model: RobotModel, regressors: RegressorModel, upper: str) -> RegressorColumns:
    """The column records of both regressor kernels."""
    import textwrap

    desc = model.desc
    names = regressors.standard_names
    standard = tuple(ColumnRecord(j, name, column_macro(upper, "REG", name), c_text(parameter_doc(name, desc)))
                     for j, name in enumerate(names))
    base = []
    for k, (j, name, grouping) in enumerate(zip(regressors.base.independent, regressors.base_names,
                                                regressors.base.grouping)):
        lines = [] if name == names[j] else textwrap.wrap(  # a plain standard parameter needs no line
            f"{name} = {grouping}", _GROUPING_WIDTH, subsequent_indent="    ", break_long_words=False,
            break_on_hyphens=False)
        base.append(ColumnRecord(k, name, column_macro(upper, "BASE", name),
                                 c_text(f"column {column_macro(upper, 'REG', names[j])} of the regressor"),
                                 tuple(c_text(line) for line in lines)))
    if not base:
        raise ValueError(f"{desc.name}: no torque depends on any dynamic parameter (no base parameters)")
    return RegressorColumns(standard, tuple(base), regressors.base.exact)


def _groups(model: RobotModel, inputs: Sequence[str]) -> dict[str, Sequence[sp.Symbol]]:
    table = {"q": model.q, "dq": model.dq, "ddq": model.ddq, "p": model.p}
    return {name: table[name] for name in inputs if name in table}



def _declarations(inputs: Sequence[str], upper: str) -> list[str]:
    """C parameter declarations of a kernel's inputs, sized by the robot's macros."""
    sizes = {"q": f"{upper}_NQ", "dq": f"{upper}_NQ", "ddq": f"{upper}_NQ", "tau": f"{upper}_NQ",
             "p": f"{upper}_NP"}
    return [f"const double {name}[{sizes[name]}]" for name in inputs]


def _argument_docs(inputs: Sequence[str], upper: str) -> tuple[tuple[str, str], ...]:
    return tuple((decl, INPUT_DOC[name]) for decl, name in zip(_declarations(inputs, upper), inputs))


def _signature(c_name: str, inputs: Sequence[str], upper: str, out_size: str) -> str:
    """The prototype (without ``;``), its arguments wrapped under the first
    one when the line would pass :data:`~.printer.LINE_WIDTH` columns."""
    args = [*_declarations(inputs, upper), f"double out[{out_size}]"]
    head = f"void {c_name}("
    lines = [head]
    for k, arg in enumerate(args):
        text = arg + (", " if k + 1 < len(args) else ");")
        if len(lines[-1]) > len(head) and len(lines[-1]) + len(text.rstrip()) > LINE_WIDTH:
            lines[-1] = lines[-1].rstrip()
            lines.append(" " * len(head))
        lines[-1] += text
    return "\n".join(lines)[:-1]


@dataclass(frozen=True)
class DynamicsChain:
    """The joint frames and gravity with every numeric constant (other than
    0 and +-1) replaced by a symbol, and the symbols' values.

    SymPy distributes a number over a sum (``0.5*(a + b) -> 0.5*a + 0.5*b``),
    which, through the recursions, splits shared subexpressions apart and
    hides them from CSE (7-DOF Panda: 1840 operations for inverse dynamics
    instead of about 1000). As symbols the constants stay factors; the
    planner folds them back in as literals (``plan_kernel(constants=...)``).
    """

    frames: tuple[JointFrame, ...]
    gravity: sp.Matrix
    constants: dict[sp.Symbol, float]
    #: the links in base parameters (:mod:`generator.derive.dynamics.base_form`), for
    #: tau, bias and M of the specialised form; None: the frames' own inertial data
    bodies: tuple[Composite, ...] | None = None


def dynamics_chain(desc: RobotDescription) -> DynamicsChain:
    constants: dict[sp.Symbol, float] = {}
    by_value: dict[sp.Expr, sp.Symbol] = {}

    def hide(entry: sp.Expr) -> sp.Expr:
        entry = sp.sympify(entry)
        if not entry.is_Number or entry in (0, 1, -1):
            return entry
        if entry not in by_value:
            symbol = sp.Symbol(f"_n{len(constants)}")
            by_value[entry] = symbol
            constants[symbol] = float(entry)
        return by_value[entry]

    def hide_all(matrix: sp.Matrix) -> sp.Matrix:
        return sp.Matrix(matrix).applyfunc(hide)

    frames = tuple(
        replace(f, pre=hide_all(f.pre), motion=hide_all(f.motion), mass=hide(f.mass), com=hide_all(f.com),
                inertia=hide_all(f.inertia))
        for f in joint_frames(desc))
    return DynamicsChain(frames, hide_all(sp.Matrix(desc.gravity)), constants)


def regrouped_chain(model: RobotModel, chain: DynamicsChain, regressors: RegressorModel) -> DynamicsChain:
    """``chain`` with its links in base parameters at the default parameter
    values, each non-zero value a constant symbol (``_b<k>``) like the
    chain's own: for the specialised form. ``chain`` itself when the
    regrouping does not reproduce the torques (it is checked on seeded states)."""
    values = regrouped_values(regressors.regressor, (model.q, model.dq, model.ddq, model.p),
                              model.desc.parameter_vector())
    if values is None:
        return chain
    constants = dict(chain.constants)
    hidden: list[sp.Expr] = []
    for k, value in enumerate(values):
        if value == 0.0:
            hidden.append(sp.Integer(0))
            continue
        symbol = sp.Symbol(f"_b{k}")
        constants[symbol] = float(value)
        hidden.append(symbol)
    return replace(chain, constants=constants, bodies=link_bodies(hidden))


def newton_euler_inverse_dynamics(model: RobotModel, chain: DynamicsChain) -> sp.Matrix:
    """tau from one Newton-Euler pass plus reflected rotor inertia and friction."""
    dyn = model.dynamics("newton-euler")
    rigid = newton_euler(chain.frames, model.q, model.dq, model.ddq, chain.gravity, bodies=chain.bodies).tau
    armature = sp.Matrix([a * d for a, d in zip(dyn.armature, model.ddq)])
    return rigid + armature + dyn.friction


def newton_euler_bias(model: RobotModel, chain: DynamicsChain) -> sp.Matrix:
    """h + g + friction from one Newton-Euler pass at zero acceleration."""
    dyn = model.dynamics("newton-euler")
    zeros = [sp.Integer(0)] * model.desc.dof
    rigid = newton_euler(chain.frames, model.q, model.dq, zeros, chain.gravity, bodies=chain.bodies).tau
    return rigid + dyn.friction


def crba_mass_matrix_of(model: RobotModel, chain: DynamicsChain) -> sp.Matrix:
    """M + Gr^2 Ma by the composite rigid body algorithm."""
    return crba_mass_matrix(chain.frames, model.dynamics("newton-euler").armature, bodies=chain.bodies)


def _mass_matrix_form(model: RobotModel, chain: DynamicsChain,
                      plan: Callable[[sp.Matrix], KernelPlan]) -> tuple[str, sp.Matrix, KernelPlan]:
    """The cheaper of the two mass-matrix forms, after CSE: the derived
    model's own M (Fourier-tidied for small arms) or the CRBA's. A function
    call (sin, cos, sqrt) weighs as much as 50 arithmetic operations, about
    its cost in instructions."""
    forms = [("the derived model", symbolic_quantity(model, "mass_matrix", "newton-euler")),
             ("the composite rigid body algorithm", crba_mass_matrix_of(model, replace(chain, bodies=None)))]
    if chain.bodies is not None:
        forms.append(("the composite rigid body algorithm in base parameters", crba_mass_matrix_of(model, chain)))
    plans = [plan(matrix) for _, matrix in forms]
    costs = [p.operations.total + 50 * p.operations.call for p in plans]
    best = costs.index(min(costs))
    return (*forms[best], plans[best])


@dataclass(frozen=True)
class CClosedForm:
    """A closed-form IK written in C: its source and declaration templates
    and the lengths it binds, as (C name, expression of the description)."""

    template: str
    header_template: str
    lengths: Callable[[RobotDescription], tuple[tuple[str, sp.Expr], ...]]


def _enp3dof_lengths(desc: RobotDescription) -> tuple[tuple[str, sp.Expr], ...]:
    r1, r2, r3 = (j.dh for j in desc.joints)
    return (("l01", r1.d), ("d2", r2.d), ("l2", r3.a), ("l3", desc.tool[0, 3]))


#: C closed forms, keyed by the name of the Python closed form that
#: :func:`generator.derive.ik.closed_form_for` finds for a robot (the same
#: structure test selects both). A Python closed form without an entry here
#: (planar2r) leaves the C side with the numeric IK only.
C_CLOSED_FORMS: Mapping[str, CClosedForm] = {
    "enp3dof": CClosedForm("model/ik/enp3dof.c.jinja", "model/ik/enp3dof.h.jinja", _enp3dof_lengths),
}


def c_closed_form_name(desc: RobotDescription) -> str | None:
    """The name of the robot's closed-form IK if it has one in C, else None."""
    found = closed_form_for(desc)
    return found.name if found is not None and found.name in C_CLOSED_FORMS else None


def _closed_form(model: RobotModel, prefix: str,
                 constants: Mapping[sp.Symbol, float] | None) -> ClosedFormIK | None:
    name = c_closed_form_name(model.desc)
    if name is None:
        return None
    solver = C_CLOSED_FORMS[name]
    upper = prefix.upper()
    slots = {p.symbol: f"p[{parameter_macro(upper, p.name)}]" for p in model.desc.parameters}
    printer = KernelPrinter(slots, prefix)
    values = {s: sp.Float(v, 30) for s, v in (constants or {}).items()}
    lengths = tuple((c_name, sp.sympify(e).xreplace(values)) for c_name, e in solver.lengths(model.desc))
    texts = tuple((c_name, printer.doprint(e)) for c_name, e in lengths)
    uses_p = any(e.free_symbols for _, e in lengths)
    return ClosedFormIK(name, solver.template, solver.header_template, texts, uses_p=uses_p)


def lagrange_inverse_dynamics_operations(checked: CheckedModel) -> int:
    """The operations of inverse dynamics in the Lagrange (trace) form after the
    same CSE as the emitted kernels: the record beside the emitted Newton-Euler
    form (the manifest's ``inverse_dynamics_lagrange_form_operations``). Planned
    and discarded: a quarter of a 7-joint arm's planning, so apart from
    :func:`plan_model` (the Python API's library does not need it)."""
    model = checked.model
    quantity = QUANTITY_BY_NAME["inverse_dynamics"]
    plan = plan_kernel("inverse_dynamics", symbolic_quantity(model, "inverse_dynamics", "lagrange"),
                       _groups(model, quantity.inputs), prefix=model.desc.name, doc="", unit="")
    return plan.operations.total


def plan_model(
    checked: CheckedModel,
    *,
    source: str,
    specialise: bool = False,
    prefix: str | None = None,
) -> ModelPlan:
    """Plan all kernels of a checked model.

    Args:
        checked: the model and its passing check report.
        source: the robot file path to record in provenance (relative).
        specialise: fold the default parameters in as constants (the
            kernels then ignore ``p``).
        prefix: C symbol prefix (default: the robot name); a specialised
            variant takes its own (e.g. ``<robot>_fixed``) so that both
            variants link into one program.
    """
    model = checked.model
    desc = model.desc
    prefix = prefix or desc.name
    problem = identifier_problem(prefix) or prefix_problem(prefix)
    if problem is not None:
        raise ValueError(f"symbol prefix: {problem}")
    upper = prefix.upper()
    constants: dict[sp.Symbol, float] | None = None
    if specialise:
        constants = {p.symbol: float(p.default) for p in desc.parameters}
    kernels = []
    symbolic_det = model.kin.jacobian_det is not None
    ntask = len(model.kin.task_rows)
    chain = dynamics_chain(desc)
    regressors = derive_regressor_model(model)  # once: without the cache it is derived again per call
    if specialise:
        chain = regrouped_chain(model, chain, regressors)
    constants = {**chain.constants, **(constants or {})}
    # each kernel binds the parameters it uses by name: const double Gr = p[ENP3DOF_P_GR];
    bind = {"p": [(p.name, parameter_macro(upper, p.name)) for p in desc.parameters]}
    mass_groups = _groups(model, QUANTITY_BY_NAME["mass_matrix"].inputs)
    mass_quantity = QUANTITY_BY_NAME["mass_matrix"]
    mass_form, mass_matrix, mass_plan = _mass_matrix_form(
        model, chain, lambda m: plan_kernel("mass_matrix", m, mass_groups, prefix=prefix, doc=mass_quantity.doc,
                                            unit=mass_quantity.unit, constants=constants,
                                            bind=bind))
    tau_quantity = QUANTITY_BY_NAME["inverse_dynamics"]

    def plan_tau(matrix: sp.Matrix) -> KernelPlan:
        return plan_kernel("inverse_dynamics", matrix, _groups(model, tau_quantity.inputs), prefix=prefix,
                           doc=tau_quantity.doc, unit=tau_quantity.unit, constants=constants, bind=bind)

    newton_euler_tau = newton_euler_inverse_dynamics(model, chain)
    tau_plan = None
    if chain.bodies is not None:  # the cheaper of the regrouped and the standard pass, planned once each
        candidates = [newton_euler_tau, newton_euler_inverse_dynamics(model, replace(chain, bodies=None))]
        plans = [plan_tau(t) for t in candidates]
        best = min(range(len(plans)), key=lambda k: plans[k].operations.total)
        newton_euler_tau, tau_plan = candidates[best], plans[best]
    for name in SYMBOLIC_KERNELS:
        quantity = QUANTITY_BY_NAME[name]
        if name == "inverse_dynamics":
            matrix = newton_euler_tau
        elif name == "inverse_dynamics_derivatives":
            # forward mode over the Newton-Euler DAG (generator.derive.derivatives)
            matrix = inverse_dynamics_derivatives_matrix(newton_euler_tau, model.q, model.dq)
        elif name == "bias":
            matrix = newton_euler_bias(model, chain)
        elif name == "mass_matrix":
            matrix = mass_matrix
        elif name == "mass_matrix_bias":
            matrix = mass_matrix.row_join(newton_euler_bias(model, chain))
        else:
            matrix = symbolic_quantity(model, name, "newton-euler")
        if matrix is None:
            continue
        rows, cols = sp.Matrix(matrix).shape
        if name == "mass_matrix":
            plan = mass_plan
        elif name == "inverse_dynamics" and tau_plan is not None:
            plan = tau_plan
        else:
            plan = plan_kernel(name, matrix, _groups(model, quantity.inputs), prefix=prefix, doc=quantity.doc,
                               unit=quantity.unit, constants=constants, bind=bind)
        out_size = _size_expr(quantity.rows, quantity.cols, upper)
        c_name = f"{prefix}_{name}"
        kernels.append(KernelRecord(
            name=name, c_name=c_name,
            signature=_signature(c_name, quantity.inputs, upper, out_size),
            arguments=_argument_docs(quantity.inputs, upper),
            output_doc=f"{quantity.doc} [{quantity.unit}]"
            + (f"; M by {mass_form}" if name.startswith("mass_matrix") else "")
            + _COLUMNS_DOC.get(name, "").format(U=upper),
            rows=rows, cols=cols, plan=plan,
        ))
    uses_sign = any(f"{prefix}_sign(" in a.expression
                    for k in kernels if k.plan for a in (*k.plan.temporaries, *k.plan.outputs))
    params = tuple(
        ParameterRecord(i, p.name, parameter_macro(upper, p.name), c_double(p.default),
                        c_text(p.unit), c_text(p.doc))
        for i, p in enumerate(desc.parameters)
    )
    joints = tuple(JointRecord(i, j.name, j.type, c_double(j.limits.lower), c_double(j.limits.upper))
                   for i, j in enumerate(desc.joints))
    columns = regressor_columns(model, regressors, upper)
    mass_bias = next(k.plan for k in kernels if k.name == "mass_matrix_bias")
    return ModelPlan(
        provenance=provenance_of(desc, source, prefix=prefix, specialised=specialise),
        nq=desc.dof, np_=len(desc.parameters), ntask=ntask, task_rows=model.kin.task_rows,
        task_names=", ".join(TASK_ROWS[i] for i in model.kin.task_rows),
        params=params, joints=joints, kernels=tuple(kernels), symbolic_det=symbolic_det,
        uses_sign=uses_sign, closed_form=_closed_form(model, prefix, constants),
        lagrange_inverse_dynamics_ops=None, columns=columns,
        mass_solve=mass_solve_plan(mass_bias, desc.dof),
    )


#: How the regressor kernels' docs point to their column tables (``{U}``: the prefix's macro part).
_COLUMNS_DOC = {
    "regressor": "; column j is the parameter {U}_REG_* = j (the table above)",
    "base_regressor": "; column j is the base parameter {U}_BASE_* = j (the table above)",
}


def _size_expr(rows: int | str, cols: int | str, upper: str) -> str:
    def one(v: int | str) -> str:
        return {"n": f"{upper}_NQ", "n+1": f"({upper}_NQ+1)", "2n": f"2*{upper}_NQ", "3n": f"3*{upper}_NQ",
                "n*n": f"{upper}_NQ*{upper}_NQ", "r": f"{upper}_NR",
                "b": f"{upper}_NB"}.get(str(v), str(v))

    r, c = one(rows), one(cols)
    if r == "1":
        return c
    if c == "1":
        return r
    return f"{r}*{c}"
