"""Command-line interface: ``python -m generator <verb> ...`` (also ``robogen``).

Verbs:
    describe ROBOT.yaml                 DH table, parameters, derived summary
    eval ROBOT.yaml QUANTITY --q ...    one quantity at one state, or --states FILE.csv (JSON)
    ik ROBOT.yaml --xyz x,y,z           inverse kinematics with status
    check ROBOT.yaml                    all model checks; exit 0 iff all pass
    check ROBOT.yaml --against-urdf F   the model against Pinocchio's of the URDF F; exit 0 iff equal
    regenerate ROBOT.yaml... --out DIR  derive, check and emit C for each robot
    sim SCENARIO.yaml --out DIR         run a scenario in the C harness: log, summary, figures
                                        (--animate: also arm.gif)
    sweep SCENARIO.yaml --vary K=A:B:N --out DIR  a grid (or --samples N Monte Carlo) of runs on dask
    rt SCENARIO.yaml [--port P] [--host A] [--out DIR] [--duration S] [--headless] [--plant-process]
                                        the scenario on a real-time clock with a live dashboard
    gains ROBOT.yaml --controller C     model-based PD / PID / computed-torque gains
    base-parameters ROBOT.yaml          the identifiable (base) dynamic parameters and their groupings
    excitation ROBOT.yaml --velocity V --acceleration A  an exciting trajectory (scenario section)
    identify ROBOT.yaml --log F --out D the base parameters from a run's measured positions and currents
    export-casadi ROBOT.yaml --out F    serialised casadi.Functions of the checked model
    export-urdf ROBOT.yaml --out F      URDF of the description (chain, limits, inertials, visuals)
    import ROBOT.urdf --out F.yaml      robot file (origin joint form) of a URDF's base-to-tip chain

``--params FILE.yaml`` (regenerate, sim, eval, base-parameters, export-urdf):
a parameter overlay ``{robot: NAME, parameters: {NAME: VALUE}}`` replacing
the robot file's defaults (:mod:`generator.describe.overlay`).

Every error is printed as one line on stderr and exits with status 2.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn

import numpy as np

from . import __version__, progress
from .errors import GeneratorError, UsageError
from .derive.quantities import QUANTITIES, QUANTITY_BY_NAME, Quantity

# The verbs import the derivation (and so SymPy) when they run, not here:
# `eval` of a robot whose compiled model is cached must start in well under
# a second, and importing SymPy alone takes about one.
if TYPE_CHECKING:
    from .derive.model import NumericModel
    from .describe.robot import RobotDescription
    from .native.binding import NativeModel


#: Bounds of the count options (each states its maximum in its error).
MAX_SAMPLES = 10_000
MAX_SEED = 2**32 - 1
#: Largest closed-loop pole of ``gains`` (rad/s) and damping ratio.
MAX_OMEGA = 1e6
MAX_ZETA = 100.0

# Number syntax of every numeric option: ASCII only, as a C or Python float
# literal is written (no ``1_000``, no non-ASCII digits, no ``inf``/``nan``).
_FLOAT = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?\Z")
_INTEGER = re.compile(r"[+-]?[0-9]+\Z")
#: A token that starts with '-' and is a number or a comma list of numbers.
_NEGATIVE = re.compile(r"-(?:[0-9]|\.[0-9])")


def parse_number(text: str, option: str) -> float:
    """The one parser of numbers on the command line: a finite decimal
    float in ASCII (``-0.5``, ``1e-3``, ``2``).

    Raises:
        UsageError: anything else, naming ``option``.
    """
    if text.strip().lower().lstrip("+-") in ("inf", "infinity", "nan"):
        raise UsageError(f"{option}: values must be finite, got {text[:60]!r}")
    if not _FLOAT.match(text):
        raise UsageError(f"{option}: expected a number, got {text[:60]!r}")
    value = float(text)
    if not math.isfinite(value):
        raise UsageError(f"{option}: {text[:60]!r} is too large (values must be finite)")
    return value


def parse_count(text: str, option: str, low: int, high: int) -> int:
    """A whole number in [low, high] (ASCII decimal digits)."""
    if not _INTEGER.match(text):
        raise UsageError(f"{option}: expected a whole number, got {text[:60]!r}")
    value = int(text)
    if not low <= value <= high:
        raise UsageError(f"{option}: must be from {low} to {high}, got {text[:60]}")
    return value


def _count_type(option: str, low: int, high: int) -> Any:
    return lambda text: parse_count(text, option, low, high)


def _number_type(option: str) -> Any:
    return lambda text: parse_number(text, option)


class _StoreOnce(argparse.Action):
    """``store`` that rejects a second occurrence of the option (a repeated
    ``--q`` silently kept the last one)."""

    def __call__(self, parser: argparse.ArgumentParser, namespace: argparse.Namespace,
                 values: Any, option_string: str | None = None) -> None:
        seen = namespace.__dict__.setdefault("_given_once", set())
        if self.dest in seen:
            raise UsageError(f"{option_string or self.dest}: given more than once")
        seen.add(self.dest)
        setattr(namespace, self.dest, values)


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (exit status 2, no usage dump); an
    option with a value may be given once; ``numeric=True`` marks an option
    whose value may start with '-' (see :func:`_join_negative_values`)."""

    numeric_options: set[str] = set()

    def error(self, message: str) -> NoReturn:
        raise UsageError(f"{self.prog}: {message}")

    def add_argument(self, *names: Any, **kwargs: Any) -> argparse.Action:
        numeric = kwargs.pop("numeric", False)
        if kwargs.get("action") is None and names and str(names[0]).startswith("-"):
            kwargs["action"] = _StoreOnce
        if numeric:
            _Parser.numeric_options.update(n for n in names if n.startswith("--"))
        return super().add_argument(*names, **kwargs)


def _join_negative_values(argv: Sequence[str]) -> list[str]:
    """``--q -0.5,0.2`` as ``--q=-0.5,0.2``: argparse takes a token that starts
    with '-' for an option, so a negative value after a numeric option is
    joined to it (``--param`` values start with a name and need no help)."""
    out: list[str] = []
    index = 0
    while index < len(argv):
        token = argv[index]
        if token == "--":
            out.extend(argv[index:])
            break
        if (token in _Parser.numeric_options and index + 1 < len(argv)
                and _NEGATIVE.match(argv[index + 1])):
            out.append(f"{token}={argv[index + 1]}")
            index += 2
            continue
        out.append(token)
        index += 1
    return out


def _vector(text: str | None, length: int, option: str) -> np.ndarray | None:
    if text is None:
        return None
    fields = [field.strip() for field in text.split(",")]
    if any(not field for field in fields):
        raise UsageError(f"{option}: expected comma-separated numbers, got an empty field in {text[:60]!r}")
    for field in fields:
        if not _FLOAT.match(field) and field.lower().lstrip("+-") not in ("inf", "infinity", "nan"):
            raise UsageError(f"{option}: expected comma-separated numbers, got {field[:60]!r} in {text[:60]!r}")
    values = [parse_number(field, option) for field in fields]
    if len(values) != length:
        raise UsageError(f"{option}: expected {length} values, got {len(values)}")
    return np.array(values)


def _region(text: str | None, dof: int) -> dict[int, tuple[float, float]] | None:
    """``--region q2=lo:hi,q3=lo:hi`` -> {1: (lo, hi), 2: (lo, hi)} (0-based joints)."""
    if text is None:
        return None
    result: dict[int, tuple[float, float]] = {}
    for item in text.split(","):
        name, eq, span = item.strip().partition("=")
        match = re.fullmatch(r"q([1-9][0-9]?)", name.strip())
        lo_text, colon, hi_text = span.partition(":")
        if not eq or not colon or match is None:
            raise UsageError(f"--region: expected qN=lo:hi[,qM=lo:hi...], got {item.strip()[:60]!r}")
        index = int(match.group(1)) - 1
        if index >= dof:
            raise UsageError(f"--region: {name.strip()}: the robot has q1..q{dof}")
        if index in result:
            raise UsageError(f"--region: {name.strip()} given more than once")
        lo, hi = parse_number(lo_text.strip(), "--region"), parse_number(hi_text.strip(), "--region")
        if lo > hi:
            raise UsageError(f"--region: {name.strip()}: lo {lo:g} is above hi {hi:g}")
        result[index] = (lo, hi)
    return result


def _parameter_values(robot: str, names: Sequence[str], defaults: Sequence[float],
                      assignments: Sequence[str] | None, params: str | None = None) -> np.ndarray:
    """p[] in the order of ``names`` (the description's parameter order):
    ``defaults`` with the ``--params FILE`` overlay, then the ``--param
    NAME=VALUE`` assignments applied."""
    values = dict(zip(names, (float(v) for v in defaults)))
    if params is not None:
        from .describe.overlay import load_overlay, overlay_values

        values.update(overlay_values(load_overlay(params), robot, list(names)))
    given: set[str] = set()
    for item in assignments or []:
        name, sep, value = item.partition("=")
        if not sep:
            raise UsageError(f"--param: expected name=value, got {item!r}")
        if name not in values:
            known = ", ".join(names) or "none"
            raise UsageError(f"--param: {robot} has no parameter {name!r} (parameters: {known})")
        if name in given:
            raise UsageError(f"--param {name}: given more than once")
        given.add(name)
        values[name] = parse_number(value.strip(), f"--param {name}")
    return np.array([values[name] for name in names], dtype=float)


def _parameters(desc: RobotDescription, assignments: Sequence[str] | None, params: str | None = None) -> np.ndarray:
    return _parameter_values(desc.name, [p.name for p in desc.parameters],
                             [p.default for p in desc.parameters], assignments, params)


#: help of ``--params`` (one text for every verb that takes it)
PARAMS_HELP = ("YAML parameter overlay {robot: NAME, parameters: {NAME: VALUE, ...}}: new defaults of the "
               "named parameters (--param still overrides them)")


def _jsonable(array: np.ndarray) -> Any:
    """Scalars as numbers, vectors as lists, matrices as lists of rows."""
    a = np.asarray(array, dtype=float)
    if a.size == 1:
        return float(a.reshape(-1)[0])
    if a.ndim == 2 and 1 in a.shape:
        return [float(v) for v in a.reshape(-1)]
    return [[float(v) for v in row] for row in a]


def _print_json(obj: Any) -> None:
    print(json.dumps(obj, indent=None, sort_keys=True, allow_nan=False))


# --------------------------------------------------------------------------
# verbs


def cmd_describe(args: argparse.Namespace) -> int:
    from .derive.ik import closed_form_for
    from .derive.kinematics import TASK_ROWS, singular_configurations
    from .derive.model import derive_model
    from .describe.loader import load_description

    desc = load_description(args.robot)
    model = derive_model(desc)
    _require_valid_model(model)
    kin = model.kin
    if args.json:
        _print_json({
            "name": desc.name,
            "title": desc.title,
            "dof": desc.dof,
            "dh_convention": desc.convention,
            "joints": [_joint_json(j) for j in desc.joints],
            "parameters": {p.name: p.default for p in desc.parameters},
            "position": [str(e) for e in kin.position],
            "jacobian_det": None if kin.jacobian_det is None else str(kin.jacobian_det),
            "task_space": [TASK_ROWS[i] for i in kin.task_rows],
        })
        return 0
    a_name, alpha_name = ("a_{i-1}", "alpha_{i-1}") if desc.convention == "modified" else ("a_i", "alpha_i")
    width = None if args.full else _text_width()
    cut: list[bool] = []

    def show(line: str) -> None:
        """A line of expressions: cut at ``width`` columns (``...``) unless --full."""
        if width is not None and len(line) > width:
            line = line[:width - 3] + "..."
            cut.append(True)
        print(line)

    print(f"{desc.name}: {desc.title}")
    print(f"  source {desc.source} (sha256 {desc.sha256[:16]}), {desc.dof} joints, "
          f"{desc.convention + ' DH' if desc.convention != 'urdf' else 'origin joint form'}, generator {__version__}")
    name_width = max([10] + [len(j.name) for j in desc.joints])
    type_width = max([9] + [len(j.type) for j in desc.joints])
    if desc.convention == "urdf":
        print(f"  {'i':>2} {'joint':<{name_width}} {'type':<{type_width}} origin xyz; rpy; axis")
        for i, j in enumerate(desc.joints, start=1):
            place = j.placement
            show(f"  {i:>2} {j.name:<{name_width}} {j.type:<{type_width}} [{', '.join(map(str, place.xyz))}];"
                 f" [{', '.join(map(str, place.rpy))}]; [{', '.join(map(str, place.axis))}]")
    else:
        cells = [[str(j.dh.a), str(j.dh.alpha), str(j.dh.d), str(j.dh.theta)] for j in desc.joints]
        heads = [a_name, alpha_name, "d_i", "theta_i"]
        widths = [max([12, len(h)] + [len(row[k]) for row in cells]) for k, h in enumerate(heads)]
        print(f"  {'i':>2} {'joint':<{name_width}} {'type':<{type_width}} "
              + " ".join(f"{h:>{w}}" for h, w in zip(heads, widths)))
        for i, (j, row) in enumerate(zip(desc.joints, cells), start=1):
            show(f"  {i:>2} {j.name:<{name_width}} {j.type:<{type_width}} "
                 + " ".join(f"{c:>{w}}" for c, w in zip(row, widths)))
    if desc.parameters:
        print("  parameters (order of p[]):")
        for k, p in enumerate(desc.parameters):
            unit = f" {p.unit}" if p.unit else ""
            doc = f"  {p.doc}" if p.doc else ""
            print(f"    p[{k}] {p.name} = {p.default:g}{unit}{doc}")
    print("  tool position r(q):")
    for axis, e in zip("xyz", kin.position):
        show(f"    r{axis} = {e}")
    print(f"  task space: {', '.join(TASK_ROWS[i] for i in kin.task_rows)}")
    if kin.jacobian_det is not None:
        show(f"  det J = {kin.jacobian_det}")
        for factor in singular_configurations(kin):
            sols = ", ".join(f"{v} = {s}" for v, s in factor.solutions)
            show(f"    singular where {factor.factor} = 0" + (f"  ({sols})" if sols else ""))
    else:
        _describe_numeric_singularities(model)
    closed = closed_form_for(desc)
    print(f"  inverse kinematics: {'closed form ' + closed.name + ' (' + ', '.join(closed.branches) + ')' if closed else 'numeric (damped least squares)'}")
    if cut:
        print(f"  (expressions cut at {width} columns; --full prints them whole)")
    return 0


#: Columns of ``describe`` when stdout is not a terminal.
DESCRIBE_WIDTH = 100


def _text_width() -> int:
    """The terminal's width when stdout is one, else DESCRIBE_WIDTH (at least 40)."""
    if sys.stdout.isatty():
        try:
            return max(40, os.get_terminal_size(sys.stdout.fileno()).columns)
        except (OSError, ValueError):
            pass
    return DESCRIBE_WIDTH


def _fixed4(value: float) -> str:
    """``value`` to 4 decimals, never ``-0.0000``."""
    text = f"{value:.4f}"
    return "0.0000" if text == "-0.0000" else text


def _describe_numeric_singularities(model: Any) -> None:
    """``describe``'s singular configurations when det J is not symbolic:
    found by a seeded search of the manipulability (:mod:`generator.derive.singular`)."""
    from .derive.model import NumericModel
    from .derive.singular import SAMPLES, STARTS, find_singularities

    desc = model.desc
    numeric = NumericModel(model)
    p = numeric.default_p()
    rows = list(model.kin.task_rows)
    found = find_singularities(lambda q: numeric.evaluate("jacobian", q=q, p=p)[rows],
                               [j.limits.lower for j in desc.joints], [j.limits.upper for j in desc.joints],
                               [j.type == "revolute" for j in desc.joints])
    print("  singular configurations, found numerically (det J is not symbolic): the least manipulability")
    print(f"  w = sqrt(det J J^T) of {SAMPLES} seeded samples, {STARTS} minimum searches; the joints that decide it")
    if not found:
        print("    none found")
    for s in found:
        joints = ", ".join(f"q{j + 1}" for j in s.joints) or "several"
        print(f"    q = [{', '.join(_fixed4(v) for v in s.q)}]  w {s.manipulability:.1e}, "
              f"s_min/s_max {s.sigma_ratio:.0e}: {joints}")


def _joint_json(joint: Any) -> dict[str, Any]:
    """One joint of ``describe --json``: its DH row, or its origin and axis."""
    row: dict[str, Any] = {"name": joint.name, "type": joint.type,
                           "limits": [joint.limits.lower, joint.limits.upper]}
    if joint.dh is not None:
        row.update(a=str(joint.dh.a), alpha=str(joint.dh.alpha), d=str(joint.dh.d), theta=str(joint.dh.theta))
    else:
        place = joint.placement
        row.update(origin={"xyz": [str(v) for v in place.xyz], "rpy": [str(v) for v in place.rpy]},
                   axis=[str(v) for v in place.axis])
    return row


def _require_valid_model(model: Any) -> None:
    """The validation of ``regenerate`` on a derived model (the named model
    checks: a positive-definite M, ...), so that ``describe`` accepts no file
    that ``regenerate`` rejects. A failure is a :class:`DescriptionError` of
    the robot file."""
    from .errors import DescriptionError, ModelCheckError
    from .verify.checks import check_model

    try:
        check_model(model)
    except ModelCheckError as exc:
        raise DescriptionError(model.desc.source, "", "; ".join(exc.failures)
                               + " (the model checks fail; see `check`)") from None


#: The state options of ``eval``, in the registry's input order.
_STATE_INPUTS = ("q", "dq", "ddq", "tau")


def _load_native(build: Any) -> NativeModel | None:
    """The compiled model of ``build()``'s source, or None (with a note on
    stderr) when it cannot be built, compiled or loaded here."""
    from .errors import ModelCheckError
    from .native.binding import NativeModel, NativeUnavailable

    try:
        source = build()
        return None if source is None else NativeModel(source)
    except (NativeUnavailable, ModelCheckError) as exc:
        print(f"note: no compiled model ({exc}); evaluating the numeric reference", file=sys.stderr)
        return None


def _eval_states(args: argparse.Namespace, quantity: Quantity, n: int) -> list[dict[str, np.ndarray]] | None:
    """The states of ``eval``: one from the options, or the rows of
    ``--states`` (None means one state, from the options)."""
    given = [name for name in _STATE_INPUTS if getattr(args, name) is not None]
    if args.states is not None:
        from .native.states import read_states

        if given:
            raise UsageError(f"--states: the states come from the file; do not also give --{given[0]}")
        return read_states(Path(args.states), quantity.inputs, n)
    state = {}
    for name in _STATE_INPUTS:
        value = _vector(getattr(args, name), n, f"--{name}")
        if name in quantity.inputs and value is None:
            raise UsageError(f"{quantity.name} needs --{name} ({n} values)")
        if value is not None:
            state[name] = value
    return [state]


def cmd_eval(args: argparse.Namespace) -> int:
    """One quantity at one state or at every row of ``--states``: in the
    compiled model kernels (built once per robot file and generator, then
    reused), or by the numeric reference (lambdify) for what the C does not
    have (``--method lagrange``, det J of a non-square task Jacobian)."""
    from .native.models import find_kernel_source, kernel_source

    known = QUANTITY_BY_NAME.get(args.quantity)
    compiled = known is not None and (known.family != "dynamics" or args.method == "newton-euler")
    native = _load_native(lambda: find_kernel_source(Path(args.robot))) if compiled else None
    desc = None
    if native is None:
        from .describe.loader import load_description

        desc = load_description(args.robot)
    if known is None:
        raise UsageError(
            f"unknown quantity {args.quantity!r} (known: {', '.join(q.name for q in QUANTITIES)})"
        )
    quantity = known
    robot = desc.name if desc is not None else native.robot
    n = desc.dof if desc is not None else native.nq
    states = _eval_states(args, quantity, n)
    if native is not None:
        p = _parameter_values(native.robot, native.parameter_names, native.default_parameters, args.param,
                              args.params)
    else:
        p = _parameters(desc, args.param, args.params)
    if native is None and compiled:
        native = _load_native(lambda: kernel_source(desc))
    many = args.states is not None
    if native is not None and native.has(quantity.name):
        try:
            values = native.evaluate_many(quantity.name, [{**s, "p": p} for s in states])
        except ValueError as exc:
            raise UsageError(f"{quantity.name}: {exc}") from None
        columns = native.column_names(quantity.name)
    else:
        values, columns = _numeric_values(args, quantity, desc, states, p)
    for row, value in enumerate(values, start=1):
        if not np.all(np.isfinite(value)):
            where = f"state row {row}" if many else "this state"
            raise GeneratorError(f"{quantity.name}: the result is not finite at {where}")
    if args.json:
        payload: dict[str, Any] = {"quantity": quantity.name, "robot": robot}
        if many:
            payload["values"] = [_jsonable(v) for v in values]
        else:
            payload["value"] = _jsonable(values[0])
        if quantity.family == "dynamics":
            payload["method"] = args.method
        if columns is not None:
            payload["columns"] = list(columns)
        _print_json(payload)
    elif many:
        rows = [_jsonable(v) for v in values]
        _print_json(rows if columns is None else {"columns": list(columns), "values": rows})
    else:
        print(f"{quantity.name} ({quantity.doc}):")
        if columns is None:
            print(np.array2string(values[0], precision=10, suppress_small=False))
        else:
            _print_columns(values[0], columns)
    return 0


def _print_columns(value: np.ndarray, columns: Sequence[str]) -> None:
    """A matrix whose columns are parameters, one line per column: its
    name, then its entries for joints 1..n (the rows)."""
    width = max(len(c) for c in columns)
    print(" " * width + "".join(f"{f'tau{i + 1}':>18}" for i in range(value.shape[0])))
    for j, name in enumerate(columns):
        print(f"{name:<{width}}" + "".join(f"{v:18.10g}" for v in value[:, j]))


def _numeric_values(args: argparse.Namespace, quantity: Quantity, desc: RobotDescription | None,
                    states: list[dict[str, np.ndarray]], p: np.ndarray
                    ) -> tuple[list[np.ndarray], tuple[str, ...] | None]:
    """The numeric reference (lambdify) of a quantity at each state, and
    the names of its columns where they are parameters (else None)."""
    from .derive.model import NumericModel, derive_model
    from .describe.loader import load_description

    if desc is None:
        desc = load_description(args.robot)
    model = derive_model(desc, dynamics=quantity.family == "dynamics")
    numeric = NumericModel(model, method=args.method)
    values = []
    for state in states:
        try:
            values.append(numeric.evaluate(quantity.name, p=p, **state))
        except ValueError as exc:
            raise UsageError(f"{quantity.name}: {exc}") from None
    return values, numeric.column_names(quantity.name)


def _numeric_solutions(desc: RobotDescription, numeric: NumericModel, target: np.ndarray,
                       p: np.ndarray, near: np.ndarray, want_all: bool) -> list[dict[str, Any]]:
    """Damped least squares from ``near`` and seeded starts: the first
    solution, or with ``want_all`` every distinct one (wrapped to the joint
    limits, duplicates to DISTINCT_TOLERANCE modulo 2 pi merged, as
    :func:`generator.derive.ik.distinct_solutions`)."""
    from .derive.ik import numeric_ik, same_configuration, wrap_to_limits

    lower = [j.limits.lower for j in desc.joints]
    upper = [j.limits.upper for j in desc.joints]
    rng = np.random.default_rng(0)
    starts = [near] + [rng.uniform(lower, upper) for _ in range(24 if want_all else 8)]
    found: list[Any] = []
    for start in starts:
        result = numeric_ik(
            lambda qv: numeric.evaluate("tool_pose", q=qv, p=p),
            lambda qv: numeric.evaluate("jacobian", q=qv, p=p),
            target, start, lower=lower, upper=upper, mode="position",
        )
        if result.status != "ok":
            continue
        found.append(result)
        if not want_all:
            break
    kept: list[tuple[tuple[float, ...], Any]] = []
    for r in found:
        wrapped = wrap_to_limits(desc, r.q) if want_all else r.q
        if wrapped is not None and not any(same_configuration(desc, wrapped, q) for q, _ in kept):
            kept.append((wrapped, r))
    return [{"branch": "numeric", "status": "ok", "q": list(q), "iterations": r.iterations, "error": r.error}
            for q, r in kept]


def cmd_ik(args: argparse.Namespace) -> int:
    from .derive.ik import closed_form_for, nearest_solution, outside_reach
    from .derive.model import NumericModel, derive_model
    from .describe.loader import load_description

    desc = load_description(args.robot)
    n = desc.dof
    target = _vector(args.xyz, 3, "--xyz")
    near = _vector(args.near, n, "--near")
    near = np.zeros(n) if near is None else near
    p = _parameters(desc, args.param)
    closed = None if args.method == "numeric" else closed_form_for(desc)
    if args.method == "closed-form" and closed is None:
        raise UsageError(f"{desc.name} has no closed-form inverse kinematics; use --method numeric")
    solutions: list[dict[str, Any]]
    if closed is not None:
        branches = closed.solve(target, p)
        if args.all:
            solutions = [{"branch": s.branch, "status": s.status, "q": None if s.q is None else list(s.q)}
                         for s in branches]
        else:
            best = nearest_solution(desc, branches, near)
            solutions = [{"branch": best.branch, "status": best.status,
                          "q": None if best.q is None else list(best.q)}]
        method = f"closed form ({closed.name})"
    else:
        if outside_reach(desc, p, target):  # farther than the arm reaches: no search
            solutions = [{"branch": "numeric", "status": "unreachable", "q": None}]
        else:
            numeric = NumericModel(derive_model(desc))
            solutions = _numeric_solutions(desc, numeric, target, p, near, args.all)
        if not solutions:
            solutions = [{"branch": "numeric", "status": "not_converged", "q": None}]
        method = "numeric (damped least squares)"
    ok = [s for s in solutions if s["status"] in ("ok", "singular", "branch_switch")]
    status = ok[0]["status"] if ok else solutions[0]["status"]
    if args.json:
        _print_json({"robot": desc.name, "target": list(target), "method": method,
                     "status": status, "solutions": solutions})
    else:
        print(f"{desc.name}: IK of {tuple(float(v) for v in target)} by {method}: {status}")
        for s in solutions:
            qtext = "-" if s["q"] is None else ", ".join(f"{v:.10f}" for v in s["q"])
            print(f"  {s['branch']:<22} {s['status']:<12} q = [{qtext}]")
    return 0 if ok else 1


def cmd_check(args: argparse.Namespace) -> int:
    if args.against_urdf is not None:
        return _check_against_urdf(args)
    for option in ("tip", "states", "tolerance"):
        if getattr(args, option) is not None:
            raise UsageError(f"--{option} needs --against-urdf FILE.urdf")
    from .derive.model import derive_model
    from .describe.loader import load_description
    from .verify.checks import run_checks

    desc = load_description(args.robot)
    report = run_checks(derive_model(desc), samples=args.samples, seed=args.seed)
    if args.json:
        _print_json({"robot": desc.name, "passed": report.passed,
                     "checks": [{"name": r.name, "passed": r.passed, "detail": r.detail}
                                for r in report.results]})
    else:
        print(report.format())
    return 0 if report.passed else 1


def _check_against_urdf(args: argparse.Namespace) -> int:
    """``check --against-urdf``: the model against Pinocchio's of the URDF."""
    from .verify import urdf_oracle

    states = urdf_oracle.DEFAULT_STATES if args.states is None else args.states
    if not 1 <= states <= urdf_oracle.MAX_STATES:
        raise UsageError(f"--states must be between 1 and {urdf_oracle.MAX_STATES}, got {states}")
    tolerance = urdf_oracle.DEFAULT_TOLERANCE if args.tolerance is None else args.tolerance
    if tolerance > 1:
        raise UsageError("--tolerance must be a positive number of at most 1")
    if not (math.isfinite(tolerance) and tolerance > 0):
        raise UsageError("--tolerance must be a positive number")
    pin = urdf_oracle.load_pinocchio()
    from .derive.model import NumericModel, derive_model
    from .describe.loader import load_description

    desc = load_description(args.robot)
    oracle = urdf_oracle.build_oracle(pin, desc, args.against_urdf, args.tip)
    model = derive_model(desc)
    evaluators = {method: NumericModel(model, method=method).evaluate for method in urdf_oracle.METHODS}
    report = urdf_oracle.compare(pin, oracle, desc, evaluators, states, args.seed, tolerance,
                                 args.against_urdf)
    if args.json:
        _print_json(report.as_json())
    else:
        print(report.format())
    return 0 if report.passed else 1


#: the standard parameters the regressor's columns stand for
STANDARD_LEGEND = ("per link, in its joint frame: m, m c (mx, my, mz), the inertia about the frame origin "
                   "(xx, xy, xz, yy, yz, zz); per joint: ia (Gr^2 Ma), fv (V + Gr^2 Va), fc and fo "
                   "(Coulomb (c+ + c-)/2 and (c+ - c-)/2)")


def cmd_base_parameters(args: argparse.Namespace) -> int:
    from .derive.dynamics.regressor import derive_regressor
    from .derive.model import derive_model
    from .derive.numeric import lambdify_matrix
    from .describe.loader import load_description
    from .identify.base import Symbols, base_parameters

    desc = load_description(args.robot)
    p = _parameters(desc, args.param, args.params)
    model = derive_model(desc)
    reg = derive_regressor(desc, model.kin)
    y_of = lambdify_matrix([model.q, model.dq, model.ddq, model.p], reg.matrix)
    base = base_parameters(reg, y_of, p, Symbols(model.q, model.dq, model.ddq, model.p))
    values = base.values(np.asarray(lambdify_matrix([model.p], reg.values)(p), float).ravel())
    absorbed, unseen = list(base.absorbed_names), list(base.unidentifiable_names)
    rows = [{"name": name, "grouping": str(g), "value": float(v)}
            for name, g, v in zip(base.base_names, base.grouping, values)]
    if args.json:
        _print_json({"robot": desc.name, "standard": list(reg.names), "legend": STANDARD_LEGEND,
                     "count": base.count, "exact": base.exact, "condition": base.condition, "base": rows,
                     "absorbed": absorbed, "unidentifiable": unseen})
        return 0
    kind = "exact groupings" if base.exact else "numeric groupings (12 digits) at these parameters"
    print(f"{desc.name}: {base.count} base parameters of {len(reg.names)} standard ones ({kind})")
    print(f"  standard parameters {STANDARD_LEGEND}")
    width = max(len(r["name"]) for r in rows)
    for r in rows:
        print(f"  {r['name']:<{width}} = {r['grouping']}    [{r['value']:.6g}]")
    if absorbed:
        print(f"  absorbed: {', '.join(absorbed)}")
    if unseen:
        print(f"  unidentifiable (no torque depends on them): {', '.join(unseen)}")
    return 0


#: Most processes of ``sim --jobs``.
MAX_JOBS = 64
#: Most samples per period and optimiser iterations of ``excitation``.
MAX_EXCITATION_SAMPLES = 2000
MAX_EXCITATION_ITERATIONS = 1000
#: Random feasible series the optimum is compared with.
EXCITATION_BASELINES = 10
#: Optimisers of ``excitation``, the default first.
EXCITATION_SOLVERS = ("ipopt", "slsqp")


def _per_joint(text: str, n: int, option: str) -> np.ndarray:
    """One positive number for every joint, or one per joint (comma-separated)."""
    values = _vector(text, len(text.split(",")), option)
    assert values is not None
    if len(values) == 1:
        values = np.full(n, values[0])
    if len(values) != n:
        raise UsageError(f"{option}: expected 1 or {n} values, got {len(values)}")
    if not np.all(np.isfinite(values) & (values > 0)):
        raise UsageError(f"{option}: expected positive finite numbers, got {text[:60]!r}")
    return values


def excitation_yaml(robot: str, tr: Any, condition: float, baseline: float, note: str) -> str:
    """The ``trajectory:`` section of a scenario that runs ``tr`` (coefficients to 12 digits)."""
    def row(values: Any) -> str:
        return "[" + ", ".join(f"{float(v):.12g}" for v in values) + "]"

    lines = [f"# Exciting trajectory of {robot}: {note}",
             f"# cond(W_base) = {condition:.4g} (median of {EXCITATION_BASELINES} random feasible series: "
             f"{baseline:.4g})",
             "trajectory:", "  kind: excitation", f"  period: {tr.period!r}", f"  q0: {row(tr.q0)}", "  a:"]
    lines += [f"    - {row(r)}" for r in tr.a]
    lines += ["  b:"] + [f"    - {row(r)}" for r in tr.b]
    return "\n".join(lines) + "\n"


def cmd_excitation(args: argparse.Namespace) -> int:
    from .derive.dynamics.regressor import derive_regressor
    from .derive.model import derive_model
    from .derive.numeric import lambdify_matrix
    from .describe.loader import load_description
    from .identify import excitation as ex
    from .identify.base import Symbols, base_parameters
    from .identify.fourier import MAX_HARMONICS

    out = _writable_file(args.out, "excitation.yaml") if args.out else None
    if not 1 <= args.harmonics <= MAX_HARMONICS or (not args.no_rest and args.harmonics < 2):
        low = 1 if args.no_rest else 2
        raise UsageError(f"--harmonics: expected {low}..{MAX_HARMONICS}, got {args.harmonics}")
    if not (math.isfinite(args.period) and args.period > 0):
        raise UsageError(f"--period: expected a positive number of seconds, got {args.period:g}")
    if not (math.isfinite(args.margin) and 0 <= args.margin < 0.5):
        raise UsageError(f"--margin: expected a fraction in [0, 0.5), got {args.margin:g}")
    if args.floor is not None and args.solver != "ipopt":
        raise UsageError("--floor: needs --solver ipopt (the SLSQP route bounds the joints only)")
    desc = load_description(args.robot)
    n = desc.dof
    velocity = _per_joint(args.velocity, n, "--velocity")
    acceleration = _per_joint(args.acceleration, n, "--acceleration")
    p = _parameters(desc, args.param)
    model = derive_model(desc)
    if args.floor is not None and 2 not in model.kin.task_rows:
        from .derive.kinematics import TASK_ROWS
        rows = ", ".join(TASK_ROWS[i] for i in model.kin.task_rows)
        raise UsageError(f"{args.robot}: --floor: the robot's task space ({rows}) has no tool height z")
    reg = derive_regressor(desc, model.kin)
    y_of = lambdify_matrix([model.q, model.dq, model.ddq, model.p], reg.matrix)
    symbols = Symbols(model.q, model.dq, model.ddq, model.p)
    base = base_parameters(reg, y_of, p, symbols)
    limits = ex.limits_of([max(j.limits.lower, -math.pi) for j in desc.joints],
                          [min(j.limits.upper, math.pi) for j in desc.joints], velocity, acceleration, args.margin)
    rest = not args.no_rest
    try:
        rng = np.random.default_rng(args.seed + 1)
        if args.solver == "ipopt":
            from .identify import excitation_casadi as ec
            fns = ec.casadi_regressor(reg.matrix, base, symbols,
                                      model.kin.position if args.floor is not None else None)
            starts = [ec.random_above_floor(fns, p, limits, args.harmonics, args.period, rng, args.samples, rest,
                                            args.floor) for _ in range(EXCITATION_BASELINES)]
            best = ec.optimise_excitation_ipopt(base, y_of, p, limits, fns, harmonics=args.harmonics,
                                                period=args.period, samples=args.samples, seed=args.seed,
                                                iterations=args.iterations, rest_start=rest, floor=args.floor)
        else:
            starts = [ex.random_feasible(limits, args.harmonics, args.period, rng, args.samples, rest)
                      for _ in range(EXCITATION_BASELINES)]
            best = ex.optimise_excitation(base, y_of, p, limits, harmonics=args.harmonics, period=args.period,
                                          samples=args.samples, seed=args.seed, iterations=args.iterations,
                                          rest_start=rest)
        baseline = float(np.median([ex.stacked_condition(base, y_of, p, tr, args.samples) for tr in starts]))
    except ValueError as exc:
        raise UsageError(f"{args.robot}: {exc}") from None
    note = (f"{args.harmonics} harmonics, period {args.period:g} s, |dq| <= {_numbers_text(velocity)}, "
            f"|ddq| <= {_numbers_text(acceleration)}"
            + (f", tool z >= {args.floor:g} m" if args.floor is not None else "")
            + f", {args.solver}, seed {args.seed}" + (", from rest" if rest else ""))
    text = excitation_yaml(desc.name, best.trajectory, best.condition, baseline, note)
    if args.json:
        _print_json({"robot": desc.name, "condition": best.condition, "random_median_condition": baseline,
                     "converged": best.converged, "solver": args.solver, "floor": args.floor,
                     "period": best.trajectory.period, "q0": list(best.trajectory.q0),
                     "a": best.trajectory.a.tolist(), "b": best.trajectory.b.tolist()})
    elif out is None:
        print(text, end="")
    if out is not None:
        _write_atomically(out, text)
        if not args.json:
            print(f"{out}: cond {best.condition:.4g} against a random median of {baseline:.4g}")
    return 0


def _numbers_text(values: np.ndarray) -> str:
    return ",".join(f"{v:g}" for v in values)


def cmd_identify(args: argparse.Namespace) -> int:
    import time

    from .describe.loader import load_description
    from .identify import offline
    from .outputs import OutputError, read_manifest

    start = time.perf_counter()
    out = Path(args.out)
    if out.is_dir() and any(out.iterdir()):
        manifest = read_manifest(out)
        if manifest is None or manifest.get("command") != "identify":
            raise OutputError(f"--out {out}: a non-empty folder not written by identify; remove it or choose "
                              "another --out")
    if args.cutoff is not None and not (math.isfinite(args.cutoff) and args.cutoff > 0.0):
        raise UsageError(f"--cutoff must be a positive frequency (Hz), got {args.cutoff:g}")
    desc = load_description(args.robot)
    p = _parameters(desc, None)
    gains = offline.torque_gains(desc, p)  # before any work: a joint without Kt or Gr is an error
    with progress.stages(IDENTIFY_STAGES, f"identify {desc.name}") as stage:
        return _identify(args, desc, p, gains, out, start, stage)


#: The stages of ``identify`` (its progress display).
IDENTIFY_STAGES = ("read", "derive", "base parameters", "estimate", "report", "write")


def _identify(args: argparse.Namespace, desc: RobotDescription, p: np.ndarray, gains: Any, out: Path,
              start: float, stage: Any) -> int:
    """``identify`` once its inputs are checked; ``stage(name)`` marks each of IDENTIFY_STAGES."""
    import time

    from .derive.dynamics.regressor import derive_regressor
    from .derive.model import derive_model
    from .derive.numeric import lambdify_matrix
    from .identify import offline, report
    from .identify.base import Symbols, base_parameters
    from .outputs import MANIFEST, manifest_fields, replace_folder

    stage("read")
    log = offline.read_log(args.log, desc.dof)
    validation = offline.read_log(args.validation, desc.dof) if args.validation else None
    stage("derive")
    model = derive_model(desc)
    reg = derive_regressor(desc, model.kin, friction=args.friction)
    y_of = lambdify_matrix([model.q, model.dq, model.ddq, model.p], reg.matrix)
    symbols = Symbols(model.q, model.dq, model.ddq, model.p)
    stage("base parameters")
    # the numeric base (fast) first: a log too short for it fails before the exact groupings are solved
    quick = base_parameters(reg, y_of, p, symbols, seed=args.seed, symbolic=False)
    offline.prepare(log, validation, args.cutoff, quick.count, desc.dof)
    base = base_parameters(reg, y_of, p, symbols, seed=args.seed)
    values_of = lambdify_matrix([model.p], reg.values)

    def pi_of(pv: np.ndarray) -> np.ndarray:
        return np.asarray(values_of(pv), float).ravel()

    stage("estimate")
    result = offline.identify(desc, reg, y_of.batch, base, pi_of, p, log, validation=validation,
                              cutoff=args.cutoff, weighted=not args.ordinary)
    e = result.estimate
    overlay = offline.fit_overlay(desc, pi_of, base, p, e.values, e.sigma)
    stage("report")
    units = ["N m" if j.type == "revolute" else "N" for j in desc.joints]
    inputs = {"robot": args.robot, "log": args.log, "validation": args.validation, "seed": args.seed,
              "cutoff": args.cutoff, "friction": args.friction, "estimate": result.chosen, "torque_gains": [float(g) for g in gains]}
    record = report.identified_record(desc.name, base, result, overlay, inputs)
    provenance = [f"robogen identify {args.robot} --log {args.log}: {result.chosen} least squares, "
                  f"cond {result.identification.condition:.4g}",
                  f"fitted: {', '.join(overlay.fitted) or 'nothing'}; the other parameters are nominal",
                  f"fit residual |(pi_base(p) - identified) / sigma| = {np.linalg.norm(overlay.residual):.4g}"]
    if overlay.unrepresented:
        provenance.append(f"not representable by these parameters: {', '.join(overlay.unrepresented)}")
    files = {"identified.json": report.dumps(record).encode(),
             "report.md": report.report_markdown(desc.name, base, result, overlay, units).encode(),
             "params.yaml": offline.overlay_yaml(desc.name, overlay, provenance).encode(),
             report.FIGURE: report.validation_figure(result, desc.name, units)}
    manifest = {"command": "identify", "robot": desc.name, **manifest_fields(files)}
    files[MANIFEST] = (json.dumps(manifest, indent=1, sort_keys=True) + "\n").encode()
    stage("write")
    if out.is_dir() and not any(out.iterdir()):
        out.rmdir()  # an empty folder given as --out: ours to fill
    replace_folder(out, files, what="identification folder")
    seen = int(np.sum(e.relative_sigma < 5.0))
    progress.say(f"{desc.name}: {base.count} base parameters from {result.samples.count} samples "
          f"(cutoff {result.conditioning.cutoff:.3g} Hz), cond {result.identification.condition:.3g}, "
          f"{seen} with sigma < 5 %; validation RMS {', '.join(f'{v:.3g}' for v in result.rms)} "
          f"({result.validation_source}); {out} in {time.perf_counter() - start:.1f} s")
    return 0


def cmd_gains(args: argparse.Namespace) -> int:
    from .control.gains import controller_gains
    from .control.stability import check_gains
    from .derive.model import derive_model
    from .describe.loader import load_description

    desc = load_description(args.robot)
    if not (math.isfinite(args.omega) and 0 < args.omega <= MAX_OMEGA):
        raise UsageError(f"--omega must be a positive number of at most {MAX_OMEGA:g} (rad/s)")
    if not (math.isfinite(args.zeta) and 0 < args.zeta <= MAX_ZETA):
        raise UsageError(f"--zeta must be a positive number of at most {MAX_ZETA:g}")
    if args.at is not None and args.region is not None:
        raise UsageError("--at and --region: give one design configuration or one region, not both")
    if not (math.isfinite(args.sample_time) and 0 < args.sample_time <= 1.0):
        raise UsageError("--sample-time must be a positive number of at most 1 (s)")
    at = _vector(args.at, desc.dof, "--at")
    region = _region(args.region, desc.dof)
    model = derive_model(desc)
    gains = controller_gains(model, args.controller, args.omega, args.zeta,
                             at=None if at is None else [float(v) for v in at], region=region)
    loop = check_gains(model, args.controller, args.omega, args.zeta, args.sample_time, rows=gains)
    warning = loop.warning()
    if warning is not None:
        print(warning, file=sys.stderr, flush=True)
    rows = [{"joint": g.joint, "kp": g.kp, "ki": g.ki, "kd": g.kd, "a": g.a,
             "inertia": g.inertia, "q_at_max": list(g.q_at_max)} for g in gains]
    if args.json:
        design: dict[str, Any] = {}
        if at is not None:
            design["at"] = [float(v) for v in at]
        if region is not None:
            design["region"] = {f"q{i + 1}": list(r) for i, r in sorted(region.items())}
        _print_json({"robot": desc.name, "controller": args.controller, "omega": args.omega,
                     "zeta": args.zeta, **design, "gains": rows, "closed_loop": loop.as_json()})
        return 0
    print(f"{desc.name}: {args.controller} gains for omega = {args.omega:g} rad/s, zeta = {args.zeta:g}")
    if desc.non_physical:
        print(f"  non-physical model: {desc.non_physical}")
    if at is not None:
        print(f"  designed at q = [{', '.join(f'{v:g}' for v in at)}]")
        head, where_head = "a_j = M_jj(q)", "q"
    elif region is not None:
        ranges = ", ".join(f"q{i + 1} in [{lo:g}, {hi:g}]" for i, (lo, hi) in sorted(region.items()))
        print(f"  designed over the joint limits with {ranges}")
        head, where_head = "a_j = max M_jj", "q at max"
    else:
        head, where_head = "a_j = max M_jj", "q at max"
    print(f"  {'joint':>5} {head:>15} {'Gr^2 Ma + a_j':>14} {'Kp':>12} {'Ki':>12} {'Kd':>10}  {where_head}")
    for g in gains:
        where = ", ".join(f"{v:.4f}" for v in g.q_at_max)
        print(f"  {g.joint:>5} {g.a:>15.7g} {g.inertia:>14.7g} {g.kp:>12.6g} {g.ki:>12.6g} {g.kd:>10.6g}  [{where}]")
    verdict = "unstable" if not loop.stable else ("stable, little margin" if loop.little_margin else "stable")
    largest = "none found" if loop.largest_stable_omega is None else f"{loop.largest_stable_omega:.4g} rad/s"
    print(f"  sampled closed loop (T = {args.sample_time:g} s, {loop.samples} configurations): spectral radius "
          f"{loop.spectral_radius:.6g}, {verdict}; largest stable omega {largest}")
    return 0


def cmd_regenerate(args: argparse.Namespace) -> int:
    from .describe.loader import load_description
    from .describe.overlay import apply_overlay, load_overlay
    from .emit.pipeline import STAGES, prune, regenerate
    from .outputs import owned_files, prunable

    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out {args.out}: is a file, not a folder")
    overlay = load_overlay(args.params) if args.params is not None else None
    names: dict[str, str] = {}
    for robot in args.robots:
        desc = load_description(robot)
        name = desc.name
        if name in names:
            raise UsageError(f"{robot} and {names[name]} both name their robot '{name}': "
                             f"both would be written to {out / name}")
        names[name] = robot
        if overlay is not None and overlay.robot == name:
            apply_overlay(desc, overlay)  # every error before minutes of derivation
    if overlay is not None and overlay.robot not in names:
        from .errors import DescriptionError

        raise DescriptionError(args.params, "robot", f"the overlay is for {overlay.robot!r}, not for a robot "
                                                     f"given ({', '.join(names)})")
    # every folder in the way is reported before minutes of derivation
    for name in names:
        owned_files(out / name, "robot folder")
    if args.prune:
        prunable(out, set(names))
    for robot in args.robots:
        desc = load_description(robot)
        mine = overlay if overlay is not None and overlay.robot == desc.name else None
        with progress.stages(STAGES, desc.name, show=desc.dof >= progress.REGENERATE_MIN_DOF) as stage:
            result = regenerate(Path(robot), out, samples=args.samples, overlay=mine, stage=stage)
        changed = ", ".join(p.name for p in result.touched) or "unchanged"
        print(f"{result.robot}: {len(result.files)} files in {out / result.robot} ({changed})")
    if args.prune:
        for removed in prune(out, set(names)):
            print(f"removed stale {removed}")
    return 0


class _Serial:
    """The executor of ``sim --jobs 1``: the same map, in this process."""

    def __enter__(self) -> "_Serial":
        return self

    def __exit__(self, *exc: object) -> None:
        return None

    def map(self, fn: Any, *iterables: Any) -> Any:
        return map(fn, *iterables)


def cmd_sim(args: argparse.Namespace) -> int:
    from .simulate.jobs import load_job, load_scenario_job, run_job
    from .simulate.plan import LARGE_LOG_BYTES

    root = Path(args.out)
    if root.exists() and not root.is_dir():
        raise UsageError(f"--out {args.out}: is a file, not a folder")
    overlay = args.params
    count = len(args.scenarios)
    jobs = min(args.jobs, count)
    if jobs > 1:
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        executor: Any = ProcessPoolExecutor(max_workers=jobs, mp_context=multiprocessing.get_context("fork"))
    else:
        executor = _Serial()
    with executor as pool:
        # every file is checked before anything runs
        plans = list(pool.map(load_job, args.scenarios, [overlay] * count))
        # the arm's animation draws the validated scenario's robot (its forward kinematics)
        validated = (list(pool.map(load_scenario_job, args.scenarios, [overlay] * count)) if args.animate
                     else [None] * count)
        names = [plan.info.name for plan in plans]
        seen: dict[str, str] = {}
        for path, name in zip(args.scenarios, names):
            if name in seen and count > 1:
                raise UsageError(f"{path} and {seen[name]} both name their scenario "
                                 f"'{name}': both would be written to {root / name}")
            seen[name] = path
        if args.table:
            from .simulate.report import check_summary_table

            check_summary_table(root)
        for plan in plans:
            if plan.expected_log_bytes > LARGE_LOG_BYTES:
                print(f"{plan.info.name}: expected log size up to {plan.expected_log_bytes / 1e6:.4g} MB",
                      file=sys.stderr, flush=True)
        outs = [root if count == 1 else root / name for name in names]
        runs = pool.map(run_job, plans, outs, [not args.no_plots] * count, validated)
        if count > 1:
            runs = progress.track(runs, "sim", total=count, unit="scenario")
        status = 0
        for index, (name, out, (summary, returncode, model, warning)) in enumerate(
                zip(names, outs, runs), start=1):
            if count > 1:
                progress.say(f"[{index}/{count}] {name} ...", flush=True)
            if warning is not None:
                progress.say(f"{name}: {warning}", file=sys.stderr, flush=True)
            progress.say(f"{name}: model {model}", file=sys.stderr, flush=True)
            worst = max(j["max_abs_error"] for j in summary["joints"])
            state = "completed" if summary["completed"] else f"STOPPED: {summary['message']}"
            speed = f", {summary['steps_per_second']:.3g} steps/s" if summary["steps_per_second"] else ""
            task = ""
            if "max_task_error" in summary:
                task = f"; max |rd - r| = {summary['max_task_error']:.3e} m"
            if "max_orientation_error" in summary:
                task += f", orientation {summary['max_orientation_error']:.3e} rad"
            progress.say(f"{name}: {state}; max |qd - q| = {worst:.3e} rad{task}; "
                  f"{summary['simulated_s']:.3f} s simulated in {summary['wall_s']:.3f} s{speed} -> {out}")
            if not summary["completed"]:
                status = status or returncode  # 3 diverged, 5 tracking lost, 6 a joint limit
    if args.table:
        from .simulate.report import write_summary_table

        table = write_summary_table(root)
        print(f"summary table: {table}")
    return status


def _vary_axis(text: str) -> Any:
    """``--vary KEY=START:STOP:COUNT``: COUNT values from START to STOP inclusive."""
    from .simulate.sweep import axis_values

    key, sep, span = text.partition("=")
    fields = span.split(":")
    if not sep or not key or len(fields) != 3:
        raise UsageError(f"--vary {text[:80]}: expected KEY=START:STOP:COUNT, e.g. controller.omega=30:80:11")
    option = f"--vary {key[:60]}"
    start, stop = parse_number(fields[0], option), parse_number(fields[1], option)
    return axis_values(key, start, stop, parse_count(fields[2], f"{option} (count)", 1, 10**9))


def cmd_sweep(args: argparse.Namespace) -> int:
    import shlex
    import time

    from .simulate.sweep import dask_client, plan_sweep, run_sweep
    from .simulate.sweep_output import check_out, write_sweep

    if args.scheduler is not None and args.workers is not None:
        raise UsageError("--workers: the cluster at --scheduler has its own workers")
    out = Path(args.out)
    check_out(out)  # in the way: said before anything runs
    axes = [_vary_axis(text) for text in args.vary or []]
    if args.samples is None and (args.seed is not None or args.spread is not None):
        raise UsageError("--seed and --spread need --samples N (Monte Carlo draws)")
    plan = plan_sweep(args.scenario, axes, samples=args.samples or 0, seed=args.seed or 0,
                      spread=0.2 if args.spread is None else args.spread)
    from .machine import usable_cores

    cores = usable_cores()
    workers = args.workers or cores
    where = f"the cluster at {args.scheduler}" if args.scheduler else f"{workers} local worker processes"
    start = time.perf_counter()
    with dask_client(args.scheduler, workers) as client:
        if args.scheduler is not None:
            where += f" ({len(client.scheduler_info().get('workers', {}))} workers)"
        counter = progress.Counter("sweep", unit="run")
        try:
            rows = run_sweep(plan, client, progress=counter)
        finally:
            counter.close()
    wall = time.perf_counter() - start
    # the command as recorded: --quiet changes no output, so it is not part of it
    command = shlex.join(["python", "-m", "generator", *(w for w in args.argv if w != "--quiet")])
    write_sweep(plan, rows, out, command, wall, where)
    counts: dict[str, int] = {}
    for row in rows:
        counts[row["status"]] = counts.get(row["status"], 0) + 1
    summary = ", ".join(f"{counts[s]} {s}" for s in sorted(counts))
    print(f"{plan.base.name}: {len(rows)} runs ({summary}) in {wall:.1f} s on {where} -> {out}")
    return 0


def _writable_file(text: str, example: str = "model.casadi") -> Path:
    """``--out`` of a verb that writes one file, checked before any work: not
    a folder, and its nearest existing ancestor a writable folder (missing
    folders are created when the file is written)."""
    out = Path(text)
    if out.is_dir():
        raise UsageError(f"--out {text}: is a folder; give a file name, e.g. {out / example}")
    folder = out.parent
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    if not folder.is_dir():
        raise UsageError(f"--out {text}: {folder} is not a folder")
    if not os.access(folder, os.W_OK):
        raise UsageError(f"--out {text}: folder {folder} is not writable")
    return out


def _write_atomically(out: Path, text: str) -> None:
    """Write ``text`` to a temporary file beside ``out``, then rename it over ``out``."""
    temp = None
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        fd, temp = tempfile.mkstemp(dir=out.parent, prefix=f".{out.name}.", suffix=".tmp")
        with os.fdopen(fd, "w", encoding="ascii") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temp, 0o666 & ~umask)  # mkstemp's 0600 -> what open() would have given
        os.replace(temp, out)
    except OSError as exc:
        if temp is not None and os.path.exists(temp):
            os.unlink(temp)
        raise UsageError(f"--out {out}: cannot write ({exc.strerror or exc})") from None


def cmd_export_casadi(args: argparse.Namespace) -> int:
    from .export.casadi import EXPORTED, casadi_functions, serialise
    from .verify.checks import check_model
    from .derive.model import derive_model
    from .describe.loader import load_description

    out = _writable_file(args.out)
    if args.quantity is not None and args.quantity not in EXPORTED:
        raise UsageError(f"--quantity: unknown {args.quantity!r} (exported: {', '.join(EXPORTED)})")
    desc = load_description(args.robot)
    checked = check_model(derive_model(desc), samples=args.samples)
    functions = casadi_functions(checked.model)
    names = list(EXPORTED) if args.quantity is None else [args.quantity]
    _write_atomically(out, serialise([functions[name] for name in names], single=args.quantity is not None))
    loader = (f"casadi.Function.load({str(out)!r})" if args.quantity is not None
              else f"casadi.FileDeserializer({str(out)!r}).unpack()")
    print(f"{desc.name}: {len(names)} casadi.Function{'s' if len(names) > 1 else ''} "
          f"({', '.join(functions[n].name() for n in names)}) in {out}; load with {loader}")
    return 0


def cmd_export_urdf(args: argparse.Namespace) -> int:
    from .export.urdf import urdf_text
    from .describe.loader import load_description

    out = _writable_file(args.out, example="robot.urdf")
    desc = load_description(args.robot)
    p = _parameters(desc, args.param, args.params)
    _write_atomically(out, urdf_text(desc, p))
    print(f"{desc.name}: URDF with {desc.dof} joints in {out} (rotor inertia Gr^2 Ma and gravity "
          f"are comments only: URDF has no field for them)")
    return 0


def cmd_fmu(args: argparse.Namespace) -> int:
    from .export.fmu import write_fmu
    from .simulate.scenario import load_scenario

    out = _writable_file(args.out, example="scenario.fmu")
    if out.suffix != ".fmu":
        raise UsageError(f"--out {args.out}: an FMU's name ends in .fmu, e.g. {out.with_suffix('.fmu')}")
    scenario = load_scenario(args.scenario)
    build = write_fmu(scenario, out)
    counts = {kind: sum(v.causality == kind for v in build.variables) for kind in ("parameter", "input", "output")}
    print(f"{scenario.name}: FMI 2.0 co-simulation FMU in {out} ({build.bytes} bytes; {counts['parameter']} "
          f"parameters, {counts['input']} inputs, {counts['output']} outputs; compiled in {build.build_s:.1f} s)")
    return 0


def cmd_rt(args: argparse.Namespace) -> int:
    import asyncio
    import secrets
    import signal

    from .realtime.server import loopback, serve
    from .realtime.session import MAX_DURATION, Session, run_headless
    from .simulate.scenario import load_scenario

    duration = None
    if args.duration is not None:
        duration = parse_number(args.duration, "--duration")
        if not (math.isfinite(duration) and 0.0 < duration <= MAX_DURATION):
            raise UsageError(f"--duration: must be in (0, {MAX_DURATION:g}] s, got {args.duration}")
    if args.headless and duration is None:
        raise UsageError("--headless needs --duration S (the run's length, simulated seconds)")
    scenario = load_scenario(args.scenario)
    out = Path(args.out) if args.out is not None else Path(f"rt-{scenario.name}")
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out {out}: is a file, not a folder")
    if args.headless:
        session = asyncio.run(run_headless(scenario, out, duration, plant_process=args.plant_process))
        summary = session.summary
        assert summary is not None  # run_headless raises when nothing was recorded
        r = summary["realtime"]
        print(f"{scenario.name}: real-time run of {summary['simulated_s']:.6g} s "
              f"(scheduler {r['scheduler']}): {r['samples']} samples, {r['overruns']} overruns, "
              f"jitter p99 {r['latency_p99_us']:.1f} us max {r['latency_max_us']:.1f} us, turnaround mean "
              f"{r['turnaround_mean_us']:.1f} us max {r['turnaround_max_us']:.1f} us"
              + (f", plant round trips per sample mean {r['plant_rtt_mean_us']:.1f} us p99 "
                 f"{r['plant_rtt_p99_us']:.1f} us" if r.get("plant") == "process" else "") + f" -> {out}")
        return 0
    token = None if loopback(args.host) else secrets.token_urlsafe(18)

    async def main() -> None:
        stop = asyncio.Event()
        loop = asyncio.get_running_loop()
        for sig in (signal.SIGINT, signal.SIGTERM):
            loop.add_signal_handler(sig, stop.set)
        session = Session(scenario, out, duration, plant_process=args.plant_process)
        await serve(session, args.host, args.port, token, stop, lambda text: print(text, flush=True))
        if session.saved is not None:
            print(f"{scenario.name}: recorded to {session.saved}", flush=True)

    asyncio.run(main())
    return 0


def cmd_import(args: argparse.Namespace) -> int:
    import shlex

    from .describe.urdf import import_urdf, render_yaml

    out = _writable_file(args.out, example="robot.yaml")
    if out.exists() and not args.force:
        raise UsageError(f"--out {args.out}: exists; give --force to overwrite it")
    imported = import_urdf(args.urdf, base=args.base, tip=args.tip, name=args.name, dh=args.dh)
    words = ["python", "-m", "generator", "import", args.urdf]
    for option in ("base", "tip", "name", "dh"):
        if getattr(args, option) is not None:
            words += [f"--{option}", getattr(args, option)]
    words += ["--out", args.out]
    _write_atomically(out, render_yaml(imported.data, shlex.join(words)))
    for note in imported.notes:
        print(f"  {note}")
    data = imported.data
    print(f"{data['name']}: {len(data['joints'])} joints from {args.urdf} -> {out}")
    return 0


#: help of ``--quiet`` (global, also accepted after the verb)
QUIET_HELP = "no progress display (it is drawn on stderr only when stdout and stderr are terminals)"


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="robogen", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"robogen {__version__}")
    parser.add_argument("--quiet", action="store_true", help=QUIET_HELP)
    sub = parser.add_subparsers(dest="verb", required=True, parser_class=_Parser)

    p_desc = sub.add_parser("describe", help="show the DH table, parameters and derived summary")
    p_desc.add_argument("robot")
    p_desc.add_argument("--json", action="store_true")
    p_desc.add_argument("--full", action="store_true", help="print long expressions whole (default: cut at "
                        f"the terminal's width, {DESCRIBE_WIDTH} columns when stdout is not a terminal)")
    p_desc.set_defaults(func=cmd_describe)

    p_eval = sub.add_parser("eval", help="evaluate one quantity at one state")
    p_eval.add_argument("robot")
    p_eval.add_argument("quantity", help=", ".join(q.name for q in QUANTITIES))
    p_eval.add_argument("--q", numeric=True)
    p_eval.add_argument("--dq", numeric=True)
    p_eval.add_argument("--ddq", numeric=True)
    p_eval.add_argument("--tau", numeric=True)
    p_eval.add_argument("--states", metavar="FILE.csv",
                        help="one state per row, header q1..qn, dq1..dqn, ddq1..ddqn, tau1..taun as needed")
    p_eval.add_argument("--method", choices=("lagrange", "newton-euler"), default="newton-euler")
    p_eval.add_argument("--param", action="append", metavar="NAME=VALUE")
    p_eval.add_argument("--params", metavar="FILE.yaml", help=PARAMS_HELP)
    p_eval.add_argument("--json", action="store_true")
    p_eval.set_defaults(func=cmd_eval)

    p_ik = sub.add_parser("ik", help="inverse kinematics of a tool position")
    p_ik.add_argument("robot")
    p_ik.add_argument("--xyz", required=True, numeric=True)
    p_ik.add_argument("--all", action="store_true", help="every branch, not only the nearest")
    p_ik.add_argument("--near", numeric=True, help="previous configuration: pick the nearest branch")
    p_ik.add_argument("--method", choices=("auto", "closed-form", "numeric"), default="auto")
    p_ik.add_argument("--param", action="append", metavar="NAME=VALUE")
    p_ik.add_argument("--json", action="store_true")
    p_ik.set_defaults(func=cmd_ik)

    p_check = sub.add_parser("check", help="run every model check and print the report")
    p_check.add_argument("robot")
    p_check.add_argument("--samples", type=_count_type("--samples", 1, MAX_SAMPLES), default=50, numeric=True,
                         help=f"seeded random states of the numeric checks (1 to {MAX_SAMPLES})")
    p_check.add_argument("--seed", type=_count_type("--seed", 0, MAX_SEED), default=0, numeric=True,
                         help=f"seed of the states (0 to {MAX_SEED})")
    p_check.add_argument("--against-urdf", metavar="FILE.urdf",
                         help="compare with Pinocchio's model of this URDF instead (pip install pin)")
    p_check.add_argument("--tip", metavar="LINK", help="with --against-urdf: the tip link (default: the one "
                         "leaf below the last joint)")
    # its range (urdf_oracle.MAX_STATES) is checked when the oracle is imported
    p_check.add_argument("--states", type=_count_type("--states", -sys.maxsize, sys.maxsize), numeric=True,
                         help="with --against-urdf: seeded states (default 200, at most 100000)")
    p_check.add_argument("--tolerance", type=_number_type("--tolerance"), numeric=True, help="with --against-urdf: largest error passed (default 1e-10)")
    p_check.add_argument("--json", action="store_true")
    p_check.set_defaults(func=cmd_check)

    p_regen = sub.add_parser("regenerate", help="derive, check and emit C code")
    p_regen.add_argument("robots", nargs="+")
    p_regen.add_argument("--out", default="generated")
    p_regen.add_argument("--samples", type=_count_type("--samples", 1, MAX_SAMPLES), default=50, numeric=True,
                         help=f"random states of the numeric checks (1 to {MAX_SAMPLES})")
    p_regen.add_argument("--prune", action="store_true", help="remove folders of robots not listed")
    p_regen.add_argument("--params", metavar="FILE.yaml", help="YAML parameter overlay {robot: NAME, parameters: "
                         "{NAME: VALUE, ...}}: the emitted defaults of that robot's named parameters (the "
                         "derived model is unchanged; the headers and MANIFEST.json record the file and its sha256)")
    p_regen.set_defaults(func=cmd_regenerate)

    p_sim = sub.add_parser("sim", help="run scenarios in the fixed-step C harness")
    p_sim.add_argument("scenarios", nargs="+")
    p_sim.add_argument("--out", required=True)
    p_sim.add_argument("--no-plots", action="store_true")
    p_sim.add_argument("--animate", action="store_true",
                       help="also write OUT/arm.gif: the arm from its forward kinematics, with the desired and "
                            "actual tool paths (at most 150 frames)")
    p_sim.add_argument("--table", action="store_true", help="also write OUT/summary.md")
    p_sim.add_argument("--jobs", type=_count_type("--jobs", 1, MAX_JOBS), default=1, numeric=True,
                       help="run this many scenarios at once, one process each (default 1)")
    p_sim.add_argument("--params", metavar="FILE.yaml", help="YAML parameter overlay {robot: NAME, parameters: "
                       "{NAME: VALUE, ...}}: replaces the robot file's defaults for the controller's model (its "
                       "parameters and model-based gains) and for the plant, except where the scenario's "
                       "plant_parameters set a plant value")
    p_sim.set_defaults(func=cmd_sim)

    p_sweep = sub.add_parser("sweep", help="a grid or Monte Carlo runs of one scenario on a dask cluster")
    p_sweep.add_argument("scenario")
    p_sweep.add_argument("--vary", action="append", metavar="KEY=START:STOP:COUNT",
                         help="an axis of the grid (repeatable): COUNT values from START to STOP inclusive; "
                              "KEY: controller.omega|zeta|kp|ki|kd, payload.mass, robot.NAME (the plant's), "
                              "perturbations[K].value|mass")
    p_sweep.add_argument("--samples", type=_count_type("--samples", 1, MAX_SAMPLES), numeric=True,
                         help="Monte Carlo: this many draws of the plant's inertial parameters")
    p_sweep.add_argument("--seed", type=_count_type("--seed", 0, MAX_SEED), numeric=True,
                         help="seed of the draws (default 0)")
    p_sweep.add_argument("--spread", type=_number_type("--spread"), numeric=True,
                         help="each inertial parameter times a factor in [1 - S, 1 + S] (default 0.2)")
    p_sweep.add_argument("--scheduler", metavar="ADDRESS", help="run on the dask cluster at this address "
                         "(default: a LocalCluster on this machine's cores)")
    p_sweep.add_argument("--workers", type=_count_type("--workers", 1, MAX_JOBS), numeric=True,
                         help="processes of the LocalCluster (default: one per core)")
    p_sweep.add_argument("--out", required=True, metavar="DIR")
    p_sweep.set_defaults(func=cmd_sweep)

    p_gains = sub.add_parser("gains", help="model-based controller gains")
    p_gains.add_argument("robot")
    p_gains.add_argument("--controller", choices=("pd", "pid", "ctc"), required=True)
    p_gains.add_argument("--omega", type=_number_type("--omega"), required=True, numeric=True,
                         help=f"closed-loop pole, rad/s (at most {MAX_OMEGA:g})")
    p_gains.add_argument("--zeta", type=_number_type("--zeta"), default=1.0, numeric=True,
                         help=f"damping ratio (at most {MAX_ZETA:g})")
    p_gains.add_argument("--at", metavar="Q1,Q2,...", numeric=True,
                         help="design the a_j = M_jj at this configuration (rad or m, one per joint)")
    p_gains.add_argument("--region", metavar="q2=LO:HI,...",
                         help="design the a_j = max M_jj over the joint limits with these joints' ranges")
    p_gains.add_argument("--sample-time", type=_number_type("--sample-time"), default=1e-3, numeric=True,
                         help="the controller's sample time T (s) of the closed-loop check (default 1e-3)")
    p_gains.add_argument("--json", action="store_true")
    p_gains.set_defaults(func=cmd_gains)

    p_base = sub.add_parser("base-parameters", help="identifiable (base) dynamic parameters and their groupings")
    p_base.add_argument("robot")
    p_base.add_argument("--param", action="append", metavar="NAME=VALUE", help="override a parameter's default")
    p_base.add_argument("--params", metavar="FILE.yaml", help=PARAMS_HELP)
    p_base.add_argument("--json", action="store_true")
    p_base.set_defaults(func=cmd_base_parameters)

    p_exc = sub.add_parser("excitation", help="an exciting trajectory for identification (scenario section)")
    p_exc.add_argument("robot")
    p_exc.add_argument("--harmonics", type=_count_type("--harmonics", 1, 10**6), default=5, numeric=True,
                       help="harmonics per joint (default 5)")
    p_exc.add_argument("--period", type=_number_type("--period"), default=10.0, numeric=True,
                       help="base period T in s (default 10)")
    p_exc.add_argument("--velocity", required=True, numeric=True, metavar="V or V1,V2,...",
                       help="largest |dq| per joint (rad/s or m/s)")
    p_exc.add_argument("--acceleration", required=True, numeric=True, metavar="A or A1,A2,...",
                       help="largest |ddq| per joint (rad/s^2 or m/s^2)")
    p_exc.add_argument("--margin", type=_number_type("--margin"), default=0.05, numeric=True,
                       help="fraction of each position range kept clear at both ends (default 0.05)")
    p_exc.add_argument("--no-rest", action="store_true", help="do not constrain dq(0) = ddq(0) = 0")
    p_exc.add_argument("--samples", type=_count_type("--samples", 10, MAX_EXCITATION_SAMPLES), default=100,
                       numeric=True, help="samples per period of the condition number (default 100)")
    p_exc.add_argument("--iterations", type=_count_type("--iterations", 1, MAX_EXCITATION_ITERATIONS), default=60,
                       numeric=True, help="optimiser iterations (default 60)")
    p_exc.add_argument("--seed", type=_count_type("--seed", 0, MAX_SEED), default=0, numeric=True)
    p_exc.add_argument("--solver", choices=EXCITATION_SOLVERS, default=EXCITATION_SOLVERS[0],
                       help=f"ipopt: CasADi, exact gradients; slsqp: SciPy, finite differences "
                            f"(default {EXCITATION_SOLVERS[0]})")
    p_exc.add_argument("--floor", type=_number_type("--floor"), numeric=True, metavar="Z",
                       help="keep the tool's height z (m, base frame) at or above Z (ipopt only)")
    p_exc.add_argument("--param", action="append", metavar="NAME=VALUE", help="override a parameter's default")
    p_exc.add_argument("--out", help="write the trajectory section to this file (default: print it)")
    p_exc.add_argument("--json", action="store_true")
    p_exc.set_defaults(func=cmd_excitation)

    p_ident = sub.add_parser("identify", help="identify the base parameters from a log of measured positions "
                             "and currents")
    p_ident.add_argument("robot")
    p_ident.add_argument("--log", required=True, metavar="LOG.csv", help="columns t, qm1..qmn, im1..imn")
    p_ident.add_argument("--out", required=True, metavar="DIR")
    p_ident.add_argument("--validation", metavar="LOG.csv",
                         help="a log of another trajectory (default: the last quarter of --log is held out)")
    p_ident.add_argument("--seed", type=_count_type("--seed", 0, MAX_SEED), default=0, numeric=True,
                         help="seed of the base parameters' random states")
    p_ident.add_argument("--cutoff", type=_number_type("--cutoff"), numeric=True,
                         help="low-pass cutoff in Hz (default: 10 x the estimated trajectory bandwidth)")
    p_ident.add_argument("--friction", choices=("all", "model"), default="all",
                         help="all (default): a viscous and a Coulomb parameter for every joint, as a rig has; "
                              "model: only the friction terms the robot file gives")
    estimate = p_ident.add_mutually_exclusive_group()
    estimate.add_argument("--weighted", action="store_true", help="weighted least squares (default)")
    estimate.add_argument("--ordinary", action="store_true", help="ordinary least squares")
    p_ident.set_defaults(func=cmd_identify)

    p_casadi = sub.add_parser("export-casadi", help="serialised casadi.Functions of the kinematics and dynamics")
    p_casadi.add_argument("robot")
    p_casadi.add_argument("--out", required=True, help="file to write, e.g. enp3dof.casadi")
    p_casadi.add_argument("--quantity", help="only this Function, loadable with casadi.Function.load")
    p_casadi.add_argument("--samples", type=_count_type("--samples", 1, MAX_SAMPLES), default=50, numeric=True,
                          help=f"random states of the numeric checks (1 to {MAX_SAMPLES})")
    p_casadi.set_defaults(func=cmd_export_casadi)

    p_urdf = sub.add_parser("export-urdf", help="URDF of the description, for RViz, MuJoCo, Drake, Pinocchio")
    p_urdf.add_argument("robot")
    p_urdf.add_argument("--out", required=True, help="file to write, e.g. enp3dof.urdf")
    p_urdf.add_argument("--param", action="append", metavar="NAME=VALUE", help="override a parameter's default")
    p_urdf.add_argument("--params", metavar="FILE.yaml", help=PARAMS_HELP)
    p_urdf.set_defaults(func=cmd_export_urdf)

    p_fmu = sub.add_parser("fmu", help="an FMI 2.0 co-simulation FMU of a scenario (for FMPy, OpenModelica, "
                                       "Simulink's FMU Import)")
    p_fmu.add_argument("scenario")
    p_fmu.add_argument("--out", required=True, help="file to write, e.g. pid_long_free.fmu")
    p_fmu.set_defaults(func=cmd_fmu)

    p_rt = sub.add_parser(
        "rt", help="run a scenario on a real-time clock (1 kHz controller) with a live dashboard in the browser",
        description="Builds the real-time runner of the scenario's generated blocks (sfunctions/rt_runner.c), "
                    "runs the controller and trajectory at their sample time on an absolute clock "
                    "(SCHED_FIFO when permitted) and serves a dashboard (live plots; gains, payload, "
                    "perturbation pulses, start/stop/record). The run is recorded to OUT/log.csv, "
                    "events.csv and summary.json, as sim does. The dashboard listens on 127.0.0.1; with "
                    "--host ADDR (not loopback) it is reachable from elsewhere, and then only with the "
                    "random token printed at start-up (?token=...), checked on every request and on the "
                    "WebSocket.")
    p_rt.add_argument("scenario")
    p_rt.add_argument("--port", type=_count_type("--port", 0, 65535), default=8050,
                      help="TCP port of the dashboard (default 8050; 0: any free port, printed)")
    p_rt.add_argument("--host", default="127.0.0.1",
                      help="address to listen on (default 127.0.0.1); any other needs the printed token")
    p_rt.add_argument("--out", help="result folder (default rt-<scenario name>)")
    p_rt.add_argument("--duration", metavar="S", help="simulated seconds of the run (default the scenario's)")
    p_rt.add_argument("--headless", action="store_true",
                      help="no dashboard: start at once, run --duration S, write the recording and exit")
    p_rt.add_argument("--plant-process", action="store_true",
                      help="run the plant in a separate process (as a board would be separate), exchanging "
                           "its outputs and the commands over POSIX shared memory each step; the recording "
                           "is the same, the round trips are measured")
    p_rt.set_defaults(func=cmd_rt)

    p_import = sub.add_parser("import", help="write a robot file (origin joint form) from a URDF")
    p_import.add_argument("urdf")
    p_import.add_argument("--base", help="link taken as the reference frame (default: the root link)")
    p_import.add_argument("--tip", help="link whose frame is the tool frame (default: the one leaf)")
    p_import.add_argument("--name", help="robot name (default: the URDF's, in lower case)")
    p_import.add_argument("--dh", choices=("modified", "standard"),
                          help="write a DH table of this convention (default: the origin joint form)")
    p_import.add_argument("--out", required=True, help="robot file to write, e.g. robots/ur5.yaml")
    p_import.add_argument("--force", action="store_true", help="overwrite --out if it exists")
    p_import.set_defaults(func=cmd_import)
    for verb in sub.choices.values():  # `robogen --quiet VERB` or `robogen VERB ... --quiet`
        verb.add_argument("--quiet", action="store_true", default=argparse.SUPPRESS, help=QUIET_HELP)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; returns the process exit status."""
    try:
        parser = build_parser()
        words = sys.argv[1:] if argv is None else list(argv)
        args = parser.parse_args(_join_negative_values(words))
        args.argv = words
        progress.set_quiet(args.quiet)
        return int(args.func(args))
    except GeneratorError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # e.g. `describe ... | head`: the reader left
        try:
            sys.stdout = open(os.devnull, "w")  # noqa: SIM115 - silence the final flush
        except OSError:
            pass
        return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
