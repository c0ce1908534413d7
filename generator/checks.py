"""Named checks of a derived model, gathered in one report.

Each check is a small function returning a :class:`CheckResult`; none uses
``assert``. :func:`run_checks` runs them all; :func:`require_checked` raises
:class:`ModelCheckError` listing every failure (the emitter accepts only
models that pass).

Checks:
    lagrange_equals_newton_euler_symbolic   exact: L - NE simplifies to zero
    lagrange_equals_newton_euler_numeric    seeded states, rel. tol 1e-12
    single_pass_newton_euler                one NE pass with symbolic ddq
                                            equals M ddq + h + g
    mass_matrix_symmetric                   M = M^T
    mass_matrix_positive_definite           Cholesky at every sample
    christoffel_reproduces_h                C dq = h
    skew_symmetry                           dM/dt - 2C skew-symmetric (dM/dt by
                                            complex-step differentiation)
    gravity_is_potential_gradient           g = dV/dq
    kinetic_energy_is_quadratic_form        K = dq^T M dq / 2
    tool_load_is_jacobian_transpose         NE with a tool load = J^T F
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import sympy as sp

from .dynamics.chain import joint_frames
from .dynamics.model import DynamicModel
from .dynamics.newton_euler import inverse_dynamics_with_load, newton_euler
from .errors import ModelCheckError
from .model import RobotModel
from .numeric import lambdify_matrix
from .simplify import is_trig_zero

RELATIVE_TOLERANCE = 1e-12


@dataclass(frozen=True)
class CheckResult:
    """Outcome of one named check."""

    name: str
    passed: bool
    detail: str
    seconds: float = 0.0


@dataclass(frozen=True)
class CheckReport:
    """All check results for one robot."""

    robot: str
    results: tuple[CheckResult, ...]

    @property
    def passed(self) -> bool:
        return all(r.passed for r in self.results)

    @property
    def failures(self) -> list[str]:
        return [f"{r.name}: {r.detail}" for r in self.results if not r.passed]

    def format(self) -> str:
        """Human-readable report, one line per check."""
        lines = [f"checks of {self.robot}:"]
        for r in self.results:
            lines.append(f"  [{'PASS' if r.passed else 'FAIL'}] {r.name:<40} {r.detail} ({r.seconds:.2f} s)")
        count = sum(r.passed for r in self.results)
        lines.append(f"{count} passed, {len(self.results) - count} failed")
        return "\n".join(lines)


@dataclass(frozen=True)
class Samples:
    """Seeded random states: q inside the joint limits (at most one turn),
    dq and ddq in [-2, 2] and [-3, 3], and parameters: the defaults, and a
    copy scaled entry-wise by factors in [0.8, 1.2]."""

    q: np.ndarray
    dq: np.ndarray
    ddq: np.ndarray
    p: np.ndarray
    p_perturbed: np.ndarray


def make_samples(model: RobotModel, count: int, seed: int) -> Samples:
    rng = np.random.default_rng(seed)
    desc = model.desc
    lower = np.array([max(j.limits.lower, -np.pi) for j in desc.joints])
    upper = np.array([min(j.limits.upper, np.pi) for j in desc.joints])
    n = desc.dof
    p = desc.parameter_vector()
    return Samples(
        q=rng.uniform(lower, upper, size=(count, n)),
        dq=rng.uniform(-2.0, 2.0, size=(count, n)),
        ddq=rng.uniform(-3.0, 3.0, size=(count, n)),
        p=np.tile(p, (count, 1)),
        p_perturbed=p * rng.uniform(0.8, 1.2, size=(count, p.size)),
    )


class _Compiled:
    """Numeric functions of the model's matrices, compiled once per run and
    shared by the checks (lambdify of the large expressions is the slow part)."""

    def __init__(self, model: RobotModel) -> None:
        self.model = model
        self._cache: dict[str, object] = {}
        self.groups = [model.q, model.dq, model.ddq, model.p]

    def get(self, label: str, build: Callable[[], sp.MatrixBase | sp.Expr]):
        if label not in self._cache:
            self._cache[label] = lambdify_matrix(self.groups, build())
        return self._cache[label]



def _relative_error(a: np.ndarray, b: np.ndarray) -> float:
    scale = max(float(np.max(np.abs(a))), float(np.max(np.abs(b))), 1e-300)
    return float(np.max(np.abs(a - b))) / scale


def _timed(name: str, fn: Callable[[], tuple[bool, str]]) -> CheckResult:
    start = time.perf_counter()
    try:
        passed, detail = fn()
    except Exception as exc:  # a check that crashes is a failed check, reported
        passed, detail = False, f"raised {type(exc).__name__}: {exc}"
    return CheckResult(name, passed, detail, time.perf_counter() - start)


def _pairs(lag: DynamicModel, ne: DynamicModel) -> dict[str, tuple[sp.Matrix, sp.Matrix]]:
    return {
        "M": (sp.Matrix(lag.M), sp.Matrix(ne.M)),
        "h": (sp.Matrix(lag.h), sp.Matrix(ne.h)),
        "g": (sp.Matrix(lag.g), sp.Matrix(ne.g)),
        "C": (sp.Matrix(lag.C), sp.Matrix(ne.C)),
        "K": (sp.Matrix([[lag.kinetic]]), sp.Matrix([[ne.kinetic]])),
        "V": (sp.Matrix([[lag.potential]]), sp.Matrix([[ne.potential]])),
    }


def check_symbolic_equality(model: RobotModel) -> tuple[bool, str]:
    lag, ne = model.dynamics("lagrange"), model.dynamics("newton-euler")
    bad = []
    for name, (a, b) in _pairs(lag, ne).items():
        for index, (x, y) in enumerate(zip(a, b)):
            if not is_trig_zero(x - y, model.q):
                bad.append(f"{name}[{index}]")
    if bad:
        return False, "difference does not vanish in " + ", ".join(bad)
    return True, "M, h, g, C, K, V: the difference simplifies to exactly zero"


def check_numeric_equality(model: RobotModel, samples: Samples, compiled: _Compiled | None = None) -> tuple[bool, str]:
    lag, ne = model.dynamics("lagrange"), model.dynamics("newton-euler")
    compiled = compiled or _Compiled(model)
    pairs = _pairs(lag, ne)
    pairs["tau"] = (lag.inverse_dynamics, ne.inverse_dynamics)
    worst: dict[str, float] = {}
    for name, (a, b) in pairs.items():
        fa = compiled.get(f"lagrange.pair.{name}", lambda a=a: a)
        fb = compiled.get(f"newton-euler.pair.{name}", lambda b=b: b)
        errors = [
            _relative_error(np.atleast_1d(fa(q, dq, ddq, p)), np.atleast_1d(fb(q, dq, ddq, p)))
            for q, dq, ddq, p in zip(samples.q, samples.dq, samples.ddq, samples.p_perturbed)
        ]
        worst[name] = max(errors)
    failed = {k: v for k, v in worst.items() if not v <= RELATIVE_TOLERANCE}
    summary = ", ".join(f"{k} {v:.1e}" for k, v in worst.items())
    count = len(samples.q)
    if failed:
        return False, f"relative error above {RELATIVE_TOLERANCE:g} at {count} states: {summary}"
    return True, f"worst relative error over {count} states: {summary}"


def check_single_pass(model: RobotModel, samples: Samples) -> tuple[bool, str]:
    desc = model.desc
    frames = joint_frames(desc)
    tau = newton_euler(frames, model.q, model.dq, model.ddq, sp.Matrix(desc.gravity)).tau
    lag = model.dynamics("lagrange")
    groups = [model.q, model.dq, model.ddq, model.p]
    f_ne, f_lag = lambdify_matrix(groups, tau), lambdify_matrix(groups, lag.rigid_inverse_dynamics)
    worst = max(
        _relative_error(f_ne(q, dq, ddq, p), f_lag(q, dq, ddq, p))
        for q, dq, ddq, p in zip(samples.q, samples.dq, samples.ddq, samples.p_perturbed)
    )
    return worst <= RELATIVE_TOLERANCE, f"worst relative error {worst:.1e}"


def check_symmetric(model: RobotModel, samples: Samples) -> tuple[bool, str]:
    worst = 0.0
    for dyn in (model.dynamics("lagrange"), model.dynamics("newton-euler")):
        f = lambdify_matrix([model.q, model.p], dyn.M)
        for q, p in zip(samples.q, samples.p):
            m = f(q, p)
            worst = max(worst, _relative_error(m, m.T))
    return worst <= RELATIVE_TOLERANCE, f"worst asymmetry {worst:.1e} (both formulations)"


def check_positive_definite(model: RobotModel, samples: Samples) -> tuple[bool, str]:
    f = lambdify_matrix([model.q, model.p], model.dynamics("lagrange").M)
    smallest = np.inf
    for q, p in zip(samples.q, samples.p):
        m = f(q, p)
        try:
            np.linalg.cholesky(m)
        except np.linalg.LinAlgError:
            return False, f"M is not positive definite at q = {np.round(q, 4).tolist()}"
        smallest = min(smallest, float(np.linalg.eigvalsh(m)[0]))
    return True, f"Cholesky succeeds at every state; smallest eigenvalue {smallest:.4g}"


def check_christoffel(model: RobotModel, samples: Samples, compiled: _Compiled | None = None) -> tuple[bool, str]:
    worst = 0.0
    compiled = compiled or _Compiled(model)
    zeros = np.zeros(model.desc.dof)
    for method in ("lagrange", "newton-euler"):
        dyn = model.dynamics(method)
        f_c = compiled.get(f"{method}.pair.C", lambda dyn=dyn: sp.Matrix(dyn.C))
        f_h = compiled.get(f"{method}.pair.h", lambda dyn=dyn: sp.Matrix(dyn.h))
        for q, dq, p in zip(samples.q, samples.dq, samples.p):
            lhs = f_c(q, dq, zeros, p) @ dq
            worst = max(worst, _relative_error(lhs, f_h(q, dq, zeros, p).ravel()))
    return worst <= RELATIVE_TOLERANCE, f"worst relative error of C dq - h: {worst:.1e}"


def check_skew(model: RobotModel, samples: Samples, compiled: _Compiled | None = None) -> tuple[bool, str]:
    dyn = model.dynamics("lagrange")
    compiled = compiled or _Compiled(model)
    f_m = compiled.get("lagrange.pair.M", lambda: sp.Matrix(dyn.M))
    f_c = compiled.get("lagrange.pair.C", lambda: sp.Matrix(dyn.C))
    zeros = np.zeros(model.desc.dof)
    worst = 0.0
    step = 1e-30
    for q, dq, p in zip(samples.q, samples.dq, samples.p):
        # dM/dt along dq by the complex step: exact to rounding, independent of C
        mdot = np.imag(f_m(q + 1j * step * dq, dq, zeros, p)) / step
        n_mat = mdot - 2 * f_c(q, dq, zeros, p)
        scale = max(float(np.max(np.abs(n_mat))), 1e-300)
        worst = max(worst, float(np.max(np.abs(n_mat + n_mat.T))) / scale)
    return worst <= RELATIVE_TOLERANCE, f"worst |N + N^T| / |N| = {worst:.1e}"


def check_potential(model: RobotModel, samples: Samples) -> tuple[bool, str]:
    worst = 0.0
    for dyn in (model.dynamics("lagrange"), model.dynamics("newton-euler")):
        grad = sp.Matrix([dyn.potential]).jacobian(sp.Matrix(model.q)).T
        f_grad = lambdify_matrix([model.q, model.p], grad)
        f_g = lambdify_matrix([model.q, model.p], dyn.g)
        for q, p in zip(samples.q, samples.p):
            a, b = f_grad(q, p), f_g(q, p)
            worst = max(worst, float(np.max(np.abs(a - b))) / max(float(np.max(np.abs(a))), 1.0))
    return worst <= RELATIVE_TOLERANCE, f"worst error of dV/dq - g: {worst:.1e}"


def check_kinetic(model: RobotModel, samples: Samples) -> tuple[bool, str]:
    worst = 0.0
    for dyn in (model.dynamics("lagrange"), model.dynamics("newton-euler")):
        dqv = sp.Matrix(model.dq)
        quad = (dqv.T * sp.Matrix(dyn.M) * dqv)[0, 0] / 2
        f_a = lambdify_matrix([model.q, model.dq, model.p], quad)
        f_b = lambdify_matrix([model.q, model.dq, model.p], dyn.kinetic)
        for q, dq, p in zip(samples.q, samples.dq, samples.p):
            worst = max(worst, _relative_error(np.atleast_1d(f_a(q, dq, p)), np.atleast_1d(f_b(q, dq, p))))
    return worst <= RELATIVE_TOLERANCE, f"worst relative error {worst:.1e}"


def check_tool_load(model: RobotModel, samples: Samples) -> tuple[bool, str]:
    f_sym = sp.Matrix(sp.symbols("f_load_x f_load_y f_load_z", real=True))
    n_sym = sp.Matrix(sp.symbols("n_load_x n_load_y n_load_z", real=True))
    loaded = inverse_dynamics_with_load(model.desc, model.kin, f_sym, n_sym)
    free = model.dynamics("lagrange").rigid_inverse_dynamics
    rot = sp.Matrix(model.kin.tool_pose)[:3, :3]
    wrench = sp.Matrix.vstack(rot * f_sym, rot * n_sym)
    expected = free + sp.Matrix(model.kin.jacobian).T * wrench
    groups = [model.q, model.dq, model.ddq, model.p, list(f_sym) + list(n_sym)]
    f_a, f_b = lambdify_matrix(groups, loaded), lambdify_matrix(groups, expected)
    rng = np.random.default_rng(7)
    worst = 0.0
    for q, dq, ddq, p in zip(samples.q, samples.dq, samples.ddq, samples.p):
        w = rng.uniform(-5, 5, 6)
        worst = max(worst, _relative_error(f_a(q, dq, ddq, p, w), f_b(q, dq, ddq, p, w)))
    return worst <= RELATIVE_TOLERANCE, f"worst relative error {worst:.1e}"


def run_checks(
    model: RobotModel, *, samples: int = 50, seed: int = 0, symbolic: bool | None = None
) -> CheckReport:
    """Run every named check on a model with both formulations derived.

    Args:
        model: from :func:`generator.model.derive_model` with dynamics.
        samples: number of seeded random states for numeric checks.
        seed: RNG seed.
        symbolic: run the exact symbolic comparison; default for up to 4 joints.
    """
    do_symbolic = (model.desc.dof <= 4) if symbolic is None else symbolic
    s = make_samples(model, samples, seed)
    results = []
    if do_symbolic:
        results.append(_timed("lagrange_equals_newton_euler_symbolic", lambda: check_symbolic_equality(model)))
    checks: list[tuple[str, Callable[[RobotModel, Samples], tuple[bool, str]]]] = [
        ("lagrange_equals_newton_euler_numeric", check_numeric_equality),
        ("single_pass_newton_euler", check_single_pass),
        ("mass_matrix_symmetric", check_symmetric),
        ("mass_matrix_positive_definite", check_positive_definite),
        ("christoffel_reproduces_h", check_christoffel),
        ("skew_symmetry", check_skew),
        ("gravity_is_potential_gradient", check_potential),
        ("kinetic_energy_is_quadratic_form", check_kinetic),
        ("tool_load_is_jacobian_transpose", check_tool_load),
    ]
    # the large matrices are compiled once and shared by the checks that use them
    compiled = _Compiled(model)
    shared = {check_numeric_equality, check_christoffel, check_skew}
    for name, fn in checks:
        if fn in shared:
            results.append(_timed(name, lambda fn=fn: fn(model, s, compiled)))
        else:
            results.append(_timed(name, lambda fn=fn: fn(model, s)))
    return CheckReport(robot=model.desc.name, results=tuple(results))


def require_checked(report: CheckReport) -> None:
    """Raise :class:`ModelCheckError` unless every check passed."""
    if not report.passed:
        raise ModelCheckError(report.robot, report.failures)


@dataclass(frozen=True)
class CheckedModel:
    """A model that passed every check: the only input code emission accepts."""

    model: RobotModel
    report: CheckReport


def check_model(model: RobotModel, *, samples: int = 50, seed: int = 0) -> CheckedModel:
    """Run all checks and wrap the model.

    Raises:
        ModelCheckError: any check failed (the message lists them).
    """
    report = run_checks(model, samples=samples, seed=seed)
    require_checked(report)
    return CheckedModel(model=model, report=report)
