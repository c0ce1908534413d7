"""Offline identification (issue 13) on synthetic logs: the thesis arm's
"true" model has every inertial parameter of its robot file (masses,
centres of mass, inertias, rotor inertia and damping) scaled by a seeded
factor in [0.8, 1.2]; its torque comes from the Newton-Euler model
(NumericModel's inverse dynamics, not the regressor), on random feasible
Fourier trajectories sampled at 1 kHz, the positions quantised to the
encoder's quantum 2 pi / (4096 Gr) and the currents given 5 mA of Gaussian
noise and a 1 mA quantisation. The least squares and the filter are checked
against formulas and SciPy calls written here."""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy import signal

from generator import cli
from generator.derive.dynamics.regressor import derive_regressor
from generator.derive.model import derive_model, symbolic_quantity
from generator.derive.numeric import lambdify_matrix
from generator.describe import load_description
from generator.identify import excitation as ex
from generator.identify import offline
from generator.identify.base import Symbols, base_parameters

ROOT = Path(__file__).resolve().parents[1]
RATE = 1000.0  # Hz
QUANTUM = 2 * np.pi / (4096 * 65.5)  # rad: 4096 counts per motor turn behind a 65.5:1 gear
NOISE = 5e-3  # A, standard deviation of the current sensor
STEP = 1e-3  # A, current quantisation
#: the thesis arm's parameters that are inertial data (the others: lengths, gravity, electrical)
INERTIAL = ("m1", "m2", "m3", "lg1", "lg2", "lg3", "h", "I1", "I2", "I3", "Jm", "Bm")
FIXED = ("l0", "l1", "l2", "l3", "d2", "g0", "Kt", "Ra", "La", "Gr")

pytestmark = pytest.mark.xdist_group("identify")


class Arm:
    """A robot file's model, its nominal and true parameters and its regressor."""

    def __init__(self, path: Path, inertial: tuple[str, ...], seed: int, gain: np.ndarray | None = None) -> None:
        self.path = path
        self.desc = load_description(path)
        self.model = m = derive_model(self.desc)
        self.names = [p.name for p in self.desc.parameters]
        self.nominal = self.desc.parameter_vector()
        rng = np.random.default_rng(seed)
        self.true = self.nominal.copy()
        for k, name in enumerate(self.names):
            if name in inertial:
                self.true[k] *= rng.uniform(0.8, 1.2)
        self.tau = lambdify_matrix([m.q, m.dq, m.ddq, m.p], symbolic_quantity(m, "inverse_dynamics"))
        self.reg = derive_regressor(self.desc, m.kin)
        self.y_of = lambdify_matrix([m.q, m.dq, m.ddq, m.p], self.reg.matrix)
        self.values = lambdify_matrix([m.p], self.reg.values)
        # Kt Gr from the file's own numbers, read here (not through the pipeline)
        self.gain = gain if gain is not None else np.full(self.desc.dof, 0.0458 * 65.5)
        n = self.desc.dof
        self.limits = ex.limits_of([max(j.limits.lower, -np.pi) for j in self.desc.joints],
                                   [min(j.limits.upper, np.pi) for j in self.desc.joints], [2.0] * n, [10.0] * n)

    def pi(self, p: np.ndarray) -> np.ndarray:
        return np.asarray(self.values(p), float).ravel()

    def base(self, seed: int = 0, symbolic: bool = False):
        m = self.model
        return base_parameters(self.reg, self.y_of, self.nominal, Symbols(m.q, m.dq, m.ddq, m.p), seed=seed,
                               symbolic=symbolic)

    def trajectory(self, seed: int) -> ex.FourierTrajectory:
        return ex.random_feasible(self.limits, 5, 10.0, np.random.default_rng(seed), 200)

    def write_log(self, path: Path, trajectory: ex.FourierTrajectory, duration: float, seed: int,
                  hold: int | None = None) -> dict[str, np.ndarray]:
        """The measured columns and, as NaN, the simulator's true ones (never to be read)."""
        n = self.desc.dof
        t = np.arange(int(round(duration * RATE))) / RATE
        q, dq, ddq = trajectory.evaluate(t)
        if hold is not None:  # a joint that does not move
            q[:, hold], dq[:, hold], ddq[:, hold] = 0.3, 0.0, 0.0
        tau = self.tau.batch(q, dq, ddq, np.tile(self.true, (len(t), 1)))[:, :, 0]
        rng = np.random.default_rng(seed)
        qm = np.round(q / QUANTUM) * QUANTUM
        im = np.round((tau / self.gain + rng.normal(0.0, NOISE, tau.shape)) / STEP) * STEP
        header = (["t"] + [f"q{i + 1}" for i in range(n)] + [f"qm{i + 1}" for i in range(n)]
                  + [f"dq{i + 1}" for i in range(n)] + [f"im{i + 1}" for i in range(n)] + [f"i{i + 1}" for i in range(n)])
        nan = np.full((len(t), n), np.nan)
        np.savetxt(path, np.column_stack([t, nan, qm, nan, im, nan]), delimiter=",", header=",".join(header),
                   comments="", fmt="%.17g")
        return {"t": t, "q": q, "dq": dq, "ddq": ddq, "tau": tau}


def noise_level(gain: np.ndarray) -> np.ndarray:
    """The torque noise the log carries: Gaussian plus uniform quantisation, times Kt Gr (N m)."""
    return gain * np.sqrt(NOISE**2 + STEP**2 / 12.0)


@pytest.fixture(scope="module")
def arm():
    return Arm(ROOT / "robots" / "enp3dof.yaml", INERTIAL, seed=13)


@pytest.fixture(scope="module")
def logs(arm, tmp_path_factory):
    folder = tmp_path_factory.mktemp("logs")
    main = arm.write_log(folder / "main.csv", arm.trajectory(1), 20.0, seed=101)
    arm.write_log(folder / "validation.csv", arm.trajectory(2), 10.0, seed=102)
    return folder, main


@pytest.fixture(scope="module")
def identified(logs):
    """The CLI run on the main log, validated on the other trajectory."""
    folder, _ = logs
    out = folder / "out"
    start = time.perf_counter()
    status = cli.main(["identify", str(ROOT / "robots" / "enp3dof.yaml"), "--log", str(folder / "main.csv"),
                       "--out", str(out), "--validation", str(folder / "validation.csv"), "--friction", "model"])
    assert status == 0  # the synthetic plant has only the file's friction: its columns
    record = json.loads((out / "identified.json").read_text())
    return out, record, time.perf_counter() - start


def _true_base(arm, record) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(true, identified, sigma %, nominal) in the record's order."""
    base = arm.base()
    names = [r["name"] for r in record["base"]]
    assert names == list(base.base_names)
    w = record["weighted"]
    return (base.values(arm.pi(arm.true)), np.array([w["values"][n] for n in names]),
            np.array([w["sigma_percent"][n] if w["sigma_percent"][n] is not None else np.inf for n in names]),
            base.values(arm.pi(arm.nominal)))


def test_well_excited_base_parameters_are_within_5_percent(arm, identified):
    """Every base parameter with sigma below 5 % is within 5 % of its true
    value (measured: the worst is fv1, 2.6 % off at sigma 1.3 %), the errors
    are within 4 sigma, and the estimate is nearer the truth than the
    robot file's values wherever those are more than 5 % off."""
    _, record, _ = identified
    true, got, sigma, nominal = _true_base(arm, record)
    seen = sigma < 5.0
    assert seen.sum() >= 12
    error = 100.0 * np.abs(got - true)[seen] / np.abs(true)[seen]
    assert np.all(error < 5.0), dict(zip(np.array([r["name"] for r in record["base"]])[seen], error))
    assert np.all(error < 4.0 * sigma[seen])
    off = seen & (np.abs(nominal - true) > 0.05 * np.abs(true))
    assert off.sum() >= 4
    assert np.all(np.abs(got - true)[off] < 0.5 * np.abs(nominal - true)[off])
    assert record["condition"] < 20.0 and record["chosen"] == "weighted"


def test_validation_torque_rms_is_the_noise(arm, identified):
    """On the other trajectory, measured minus predicted torque: against the
    unfiltered torque it is the sensor noise itself (within 0.8x to 2x of it),
    against the filtered one far below it (the filter keeps 5.5 of 500 Hz)."""
    _, record, _ = identified
    level = noise_level(arm.gain)
    raw = np.array(record["validation"]["rms_unfiltered"])
    filtered = np.array(record["validation"]["rms"])
    assert np.all(raw < 2.0 * level) and np.all(raw > 0.8 * level), (raw, level)
    assert np.all(filtered < 0.3 * level)
    assert record["validation"]["source"].endswith("validation.csv")


def test_outputs_and_the_overlay(arm, identified):
    """The folder's files; params.yaml keeps the kinematic, gravity and
    electrical parameters at nominal, and its fitted parameters reproduce
    the true base parameters that are well excited (within 5 %)."""
    out, record, _ = identified
    assert sorted(p.name for p in out.iterdir()) == ["MANIFEST.json", "identified.json", "params.yaml", "report.md",
                                                     "validation_torque.png"]
    overlay = yaml.safe_load((out / "params.yaml").read_text())
    assert overlay["robot"] == "enp3dof" and list(overlay["parameters"]) == arm.names
    p = np.array([overlay["parameters"][n] for n in arm.names], float)
    for name in FIXED:
        assert overlay["parameters"][name] == arm.nominal[arm.names.index(name)]
    assert set(record["overlay"]["fitted"]) == set(INERTIAL)
    assert set(record["overlay"]["undetermined"]) == {"m1", "lg1"}  # link 1 turns about its own axis only
    true, _, sigma, _ = _true_base(arm, record)
    fitted = arm.base().values(arm.pi(p))
    seen = sigma < 5.0
    assert np.all(np.abs(fitted - true)[seen] < 0.05 * np.abs(true)[seen])
    report = (out / "report.md").read_text()
    assert "| zz2R | `ia2 + l2**2*m3 + zz2` |" in report and "validation.csv" in report
    assert (out / "validation_torque.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_least_squares_against_an_independent_solution(arm, logs):
    """OLS and WLS values and sigma against numpy's lstsq and the textbook
    formulas written here, on the pipeline's own stacked system."""
    folder, _ = logs
    base = arm.base()
    log = offline.read_log(folder / "main.csv", 3)
    c = offline.conditioning(log.rate, 5.0)
    s = offline.condition_signals(log, arm.gain, c)
    w, b, joint = offline.stack(base.columns(offline.regressor_at(arm.y_of.batch, arm.reg.names, s, arm.nominal)),
                                s.tau)
    np.testing.assert_array_equal(joint, np.repeat(np.arange(3), len(b) // 3))
    got = offline.least_squares(w, b, joint, base.base_names)
    r_count, cols = w.shape

    x, *_ = np.linalg.lstsq(w, b, rcond=None)
    res = b - w @ x
    cov = (res @ res) / (r_count - cols) * np.linalg.inv(w.T @ w)
    assert np.allclose(got.ordinary.values, x, rtol=1e-9, atol=1e-12)
    assert np.allclose(got.ordinary.sigma, np.sqrt(np.diag(cov)), rtol=1e-7)

    k = r_count // 3
    sig = []
    for j in range(3):
        rows = slice(j * k, (j + 1) * k)
        used = np.count_nonzero(np.abs(w[rows]).sum(axis=0))
        sig.append(np.sqrt(res[rows] @ res[rows] / (k - used)))
    weights = np.repeat(1.0 / np.array(sig), k)
    xw, *_ = np.linalg.lstsq(w * weights[:, None], b * weights, rcond=None)
    rw = (b - w @ xw) * weights
    cov_w = (rw @ rw) / (r_count - cols) * np.linalg.inv((w * weights[:, None]).T @ (w * weights[:, None]))
    assert np.allclose(got.weighted.values, xw, rtol=1e-9, atol=1e-12)
    assert np.allclose(got.weighted.sigma, np.sqrt(np.diag(cov_w)), rtol=1e-7)
    assert np.allclose(got.weighted.weights, 1.0 / np.array(sig), rtol=1e-12)
    assert not np.allclose(got.weighted.values, got.ordinary.values, rtol=1e-6)  # the weighting does something


def test_filtering_against_scipy_and_the_true_derivatives(arm, logs):
    """The filtered positions and torque equal scipy's butter + filtfilt (the
    transfer-function form: its rounding, 1e-9) at the kept samples; the
    velocities and accelerations are the trajectory's within 1e-3 and 2e-2
    of their ranges (the encoder's quantum is 2.3e-5 rad)."""
    folder, main = logs
    log = offline.read_log(folder / "main.csv", 3)
    c = offline.conditioning(log.rate, 5.0)
    s = offline.condition_signals(log, arm.gain, c)
    num, den = signal.butter(4, 5.0, fs=RATE)
    keep = slice(c.edge, len(log.t) - c.edge, c.decimation)
    assert np.allclose(s.q, signal.filtfilt(num, den, log.qm, axis=0)[keep], rtol=0, atol=1e-9)
    assert np.allclose(s.tau, signal.filtfilt(num, den, log.im * arm.gain, axis=0)[keep], rtol=0, atol=1e-8)
    assert np.array_equal(s.t, main["t"][keep])
    for name, got, tol in (("dq", s.dq, 1e-3), ("ddq", s.ddq, 2e-2)):
        truth = main[name][keep]
        assert np.abs(got - truth).max() < tol * np.abs(truth).max(), name
    assert c.decimation == 80 and c.edge == 600  # 2.5 x the cutoff kept; 3 periods of it dropped


def test_reproducible_with_the_seed(arm, logs):
    """The same seed, the same base and estimate to the bit; the default
    cutoff is 10 x the estimated bandwidth (5 harmonics of 0.1 Hz)."""
    folder, _ = logs
    log = offline.read_log(folder / "main.csv", 3)
    runs = []
    for _ in range(2):
        base = arm.base(seed=7)
        runs.append(offline.identify(arm.desc, arm.reg, arm.y_of.batch, base, arm.pi, arm.nominal, log))
    assert np.array_equal(runs[0].estimate.values, runs[1].estimate.values)
    assert np.array_equal(runs[0].estimate.sigma, runs[1].estimate.sigma)
    assert runs[0].conditioning.cutoff == pytest.approx(5.5, abs=0.2)
    assert runs[0].validation_source.startswith("the last 25% of")


def test_a_joint_that_does_not_move_is_refused(arm, tmp_path):
    """Joint 3 held still: its parameters are not seen; the error says so and
    names them, instead of an estimate."""
    arm.write_log(tmp_path / "held.csv", arm.trajectory(1), 12.0, seed=5, hold=2)
    log = offline.read_log(tmp_path / "held.csv", 3)
    with pytest.raises(offline.IdentificationError, match=r"does not excite every base parameter: cond\(W\) = ") as e:
        offline.identify(arm.desc, arm.reg, arm.y_of.batch, arm.base(), arm.pi, arm.nominal, log)
    assert "fv3" in str(e.value) and "\n" not in str(e.value)


def _no_drive_constants(tmp_path: Path) -> Path:
    text = (ROOT / "robots" / "enp3dof.yaml").read_text()
    for key in ("torque_constant: Kt", "back_emf_constant: Kt", "resistance: Ra", "inductance: La"):
        text = text.replace(f"      {key}\n", "")
    for name in ("Kt", "Ra", "La"):
        text = "\n".join(line for line in text.splitlines() if not line.startswith(f"  {name}: ")) + "\n"
    path = tmp_path / "no_kt.yaml"
    path.write_text(text)
    return path


def _edit_log(source: Path, target: Path, edit) -> Path:
    lines = source.read_text().splitlines()
    target.write_text("\n".join(edit(lines)) + "\n")
    return target


def _replace_field(line: str, column: int, value: str) -> str:
    fields = line.split(",")
    fields[column] = value
    return ",".join(fields)


@pytest.mark.parametrize("case, message", [
    ("missing", "main.csv: im2: missing column"),
    ("nan", "main.csv: line 12: qm1 is not finite"),
    ("uneven", "main.csv: line 101: time step"),
    ("backwards", "main.csv: line 201: time does not increase"),
    ("short", "main.csv: too short: 1500 samples"),
    ("no_kt", "joints[0].drive.torque_constant: joint 'waist' has no torque constant"),
    ("foreign_out", "a non-empty folder not written by identify"),
    ("cutoff", "--cutoff 600 Hz is not below the Nyquist frequency 500 Hz"),
    ("no_log", "nowhere.csv: cannot read file"),
])
def test_bad_input_is_one_line_and_exit_2(logs, tmp_path, capsys, case, message):
    folder, _ = logs
    robot = str(ROOT / "robots" / "enp3dof.yaml")
    log = tmp_path / "main.csv"
    source = folder / "main.csv"
    header = source.read_text().splitlines()[0].split(",")
    out = tmp_path / "out"
    extra: list[str] = []
    if case == "missing":
        column = header.index("im2")
        _edit_log(source, log, lambda ls: [",".join(f for k, f in enumerate(x.split(",")) if k != column) for x in ls])
    elif case == "nan":
        _edit_log(source, log, lambda ls: ls[:11] + [_replace_field(ls[11], header.index("qm1"), "nan")] + ls[12:])
    elif case == "uneven":
        _edit_log(source, log, lambda ls: ls[:100] + [_replace_field(ls[100], 0, "0.09905")] + ls[101:])
    elif case == "backwards":
        _edit_log(source, log, lambda ls: ls[:200] + [_replace_field(ls[200], 0, "0.1")] + ls[201:])
    elif case == "short":
        _edit_log(source, log, lambda ls: ls[:2001])
    else:
        log = source
    if case == "no_kt":
        robot = str(_no_drive_constants(tmp_path))
    if case == "foreign_out":
        out.mkdir()
        (out / "notes.txt").write_text("mine\n")
    if case == "cutoff":
        extra = ["--cutoff", "600"]
    if case == "no_log":
        log = tmp_path / "nowhere.csv"
    status = cli.main(["identify", robot, "--log", str(log), "--out", str(out), *extra])
    err = capsys.readouterr().err
    assert status == 2, err
    assert err.startswith("error: ") and message in err and err.count("\n") == 1, err
    if case == "foreign_out":
        assert (out / "notes.txt").read_text() == "mine\n"


@pytest.fixture(scope="module")
def puma(tmp_path_factory):
    """The PUMA 560 with drive constants added (its file has only Gr and the
    rotor data): Kt = 0.26 N m/A on every joint, its masses scaled."""
    folder = tmp_path_factory.mktemp("puma")
    text = (ROOT / "robots" / "puma560.yaml").read_text().replace(
        "drive: {rotor_inertia", "drive: {torque_constant: 0.26, back_emf_constant: 0.26, resistance: 1.6, "
        "inductance: 0.0048, rotor_inertia")
    path = folder / "puma560.yaml"
    path.write_text(text)
    desc = load_description(path)
    gain = np.array([0.26 * float(j.drive.gear_ratio) for j in desc.joints])
    robot = Arm(path, ("m2", "m3", "m4", "m5", "m6"), seed=21, gain=gain)
    robot.write_log(folder / "main.csv", robot.trajectory(3), 20.0, seed=103)
    robot.write_log(folder / "validation.csv", robot.trajectory(4), 10.0, seed=104)
    start = time.perf_counter()
    base = robot.base()
    result = offline.identify(robot.desc, robot.reg, robot.y_of.batch, base, robot.pi, robot.nominal,
                              offline.read_log(folder / "main.csv", 6),
                              validation=offline.read_log(folder / "validation.csv", 6))
    return robot, base, result, time.perf_counter() - start


def test_puma560_identification(puma):
    """58 base parameters (Coulomb friction and its asymmetry included): the
    well-excited ones within 5 %, the validation RMS the sensor noise."""
    robot, base, result, _ = puma
    true = base.values(robot.pi(robot.true))
    e = result.estimate
    seen = e.relative_sigma < 5.0
    assert base.count == 58 and seen.sum() >= 25
    error = np.abs(e.values - true)[seen] / np.abs(true)[seen]
    assert np.all(error < 0.05), dict(zip(np.array(base.base_names)[seen], error))
    level = noise_level(robot.gain)
    assert np.all(result.rms_unfiltered < 2.0 * level), (result.rms_unfiltered, level)
    assert np.all(result.rms < 0.3 * level)
