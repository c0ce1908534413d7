"""``sweep``: a grid or Monte Carlo runs of one scenario on dask.distributed.

The oracle of the numbers is ``sim`` itself, run one file after the other in
this process on scenario files written out with the varied values (another
path through the reader: a file, not an edited mapping): the sweep's rows
must be the very doubles of those runs. One 2-worker LocalCluster serves the
module (the CLI reaches it through ``--scheduler``).
"""

from __future__ import annotations

import csv
import functools
import os
import signal
import time
from pathlib import Path

import pytest
import yaml

from generator.cli import _vary_axis, main
from generator.simulate.sweep import Axis, inertial_parameters, plan_sweep, run_point, run_sweep

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.xdist_group("sweep")

#: A short PD run of the planar 2R arm (0.6 s simulated, a few tenths of a second per run;
#: the 2R's model derives in seconds, where the thesis arm's takes a minute in a fresh cache).
SCENARIO = {
    "name": "pd_sweep_test",
    "robot": str(ROOT / "robots" / "planar2r.yaml"),
    "trajectory": {"kind": "line", "start": [1.2, 0.6, 0.0], "goal": [0.6, 1.2, 0.0], "duration": 0.5,
                   "delta": 0.1, "sample_time": 1.0e-3},
    "controller": {"kind": "pd", "omega": 50, "sample_time": 1.0e-3, "saturation": False},
    "solver": {"method": "ode1", "step": 1.0e-4},
    "duration": 0.6,
}


def write_scenario(path: Path, **changes: object) -> Path:
    data = {**SCENARIO, **changes}
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.fixture(scope="module")
def scheduler():
    """The address of a 2-worker LocalCluster (processes, one thread each)."""
    import logging

    from dask.distributed import LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                      silence_logs=logging.CRITICAL) as cluster:
        yield cluster.scheduler_address


@pytest.fixture(scope="module")
def client(scheduler):
    from dask.distributed import Client

    with Client(scheduler) as c:
        yield c


def read_rows(folder: Path) -> list[dict[str, str]]:
    with (folder / "results.csv").open() as handle:
        return list(csv.DictReader(handle))


def test_a_sweep_on_two_workers_is_bit_identical_to_serial_sim_runs(tmp_path, scheduler, capsys):
    scenario = write_scenario(tmp_path / "pd.yaml")
    out = tmp_path / "sweep"
    assert main(["sweep", str(scenario), "--vary", "controller.omega=30:80:2", "--vary", "robot.m2=0.8:1.6:2",
                 "--scheduler", scheduler, "--out", str(out)]) == 0, capsys.readouterr().err
    assert sorted(p.name for p in out.iterdir()) == ["MANIFEST.json", "max_error.png", "report.md", "results.csv"]
    rows = read_rows(out)
    # grid order: the last axis fastest, whatever order the workers finished in
    assert [(float(r["controller.omega"]), float(r["robot.m2"])) for r in rows] == [
        (30.0, 0.8), (30.0, 1.6), (80.0, 0.8), (80.0, 1.6)]
    assert [r["run"] for r in rows] == [str(k) for k in range(4)]
    for k, row in enumerate(rows):
        controller = {**SCENARIO["controller"], "omega": float(row["controller.omega"])}
        single = write_scenario(tmp_path / f"serial{k}.yaml", controller=controller,
                                plant_parameters={"m2": float(row["robot.m2"])})
        assert main(["sim", str(single), "--out", str(tmp_path / f"serial{k}"), "--no-plots"]) == 0
        summary = yaml.safe_load((tmp_path / f"serial{k}" / "summary.json").read_text())
        assert row["status"] == "ok"
        joints = summary["joints"]
        for j in joints:
            assert float(row[f"max_error_{j['joint']}"]) == j["max_abs_error"]
        assert float(row["max_error"]) == max(j["max_abs_error"] for j in joints)
        assert float(row["max_torque"]) == max(j["peak_torque"] for j in joints)
        assert float(row["rms_error"]) == pytest.approx(
            (sum(j["rms_error"] ** 2 for j in joints) / len(joints)) ** 0.5, rel=1e-15)
        assert float(row["simulated_s"]) == summary["simulated_s"]
    report = (out / "report.md").read_text()
    assert "4 runs" in report and "4 ok" in report


def _slow_first(source, folder, data, values, dof):
    """A task that finishes later the earlier its run comes (no simulation)."""
    omega = values["controller.omega"]
    time.sleep(max(0.0, 0.8 - omega / 100.0))
    return {"status": "ok", "message": "", "omega": omega, "finished": time.time()}


def test_rows_come_in_run_order_whatever_the_completion_order(tmp_path, client):
    plan = plan_sweep(str(write_scenario(tmp_path / "pd.yaml")), [Axis("controller.omega", (10.0, 30.0, 50.0, 70.0, 90.0))])
    seen: list[int] = []
    rows = run_sweep(plan, client, task=_slow_first, progress=lambda done, total: seen.append(done))
    assert [r["omega"] for r in rows] == [10.0, 30.0, 50.0, 70.0, 90.0]
    finished = [r["finished"] for r in rows]
    assert finished != sorted(finished)  # the workers did finish out of order
    assert seen == [1, 2, 3, 4, 5]


def _die_once(source, folder, data, values, dof, *, marker: Path):
    """The run of omega 55 kills its worker process the first time."""
    if values["controller.omega"] == 55.0 and not marker.exists():
        marker.write_text(str(os.getpid()))
        os.kill(os.getpid(), signal.SIGKILL)
    return run_point(source, folder, data, values, dof)


def test_the_runs_of_a_killed_worker_are_retried_and_the_sweep_completes(tmp_path, client):
    plan = plan_sweep(str(write_scenario(tmp_path / "pd.yaml")), [Axis("controller.omega", (30.0, 55.0, 80.0))])
    marker = tmp_path / "died"
    rows = run_sweep(plan, client, task=functools.partial(_die_once, marker=marker))
    assert marker.exists(), "the task did not kill its worker"
    assert [r["status"] for r in rows] == ["ok", "ok", "ok"], [r.get("message") for r in rows]
    for point, row in zip(plan.points, rows):  # the retried run is the run, to the bit
        again = run_point(plan.source, plan.folder, plan.data, point, plan.base.robot.dof)
        assert row["max_error"] == again["max_error"] and row["max_torque"] == again["max_torque"]


def test_a_diverging_or_invalid_run_is_a_row_with_its_status(tmp_path, scheduler):
    scenario = write_scenario(tmp_path / "pd.yaml", max_tracking_error=1e300)
    out = tmp_path / "sweep"
    assert main(["sweep", str(scenario), "--vary", "controller.omega=50:2000:2", "--vary", "controller.zeta=-1:1:2",
                 "--scheduler", scheduler, "--out", str(out)]) == 0
    rows = read_rows(out)
    assert [(r["controller.omega"], r["controller.zeta"], r["status"]) for r in rows] == [
        ("50.0", "-1.0", "invalid"), ("50.0", "1.0", "ok"), ("2000.0", "-1.0", "invalid"),
        ("2000.0", "1.0", "diverged")]
    assert "controller.zeta: must be positive" in rows[0]["message"] and rows[0]["max_error"] == ""
    assert "diverged at t = " in rows[3]["message"]
    assert "unstable" in rows[3]["loop_check"]  # the sampled loop check saw it coming
    assert "run 3 (controller.omega = 2000, controller.zeta = 1): diverged" in (out / "report.md").read_text()


@pytest.mark.parametrize("spec, words", [
    ("controller.omega=30:80", "expected KEY=START:STOP:COUNT"),
    ("controller.omega=30:eighty:3", "--vary controller.omega: expected a number, got 'eighty'"),
    ("controller.omega=nan:80:3", "--vary controller.omega: values must be finite"),
    ("controller.omega=30:80:0", "--vary controller.omega (count): must be from 1 to"),
    ("controller.omega=30:80:1001", "--vary controller.omega: the count must be from 1 to 1000"),
    ("controller.omega=30:80:1", "give the count 2 or more"),
    ("duration=1:2:2", "--vary duration: not a variable key (variable: controller.omega"),
    ("controller.sample_time=1e-3:2e-3:2", "--vary controller.sample_time: not a variable key"),
    ("robot.m9=0.1:0.2:2", "--vary robot.m9: planar2r has no parameter 'm9'"),
    ("perturbations[0].value=1:2:2", "--vary perturbations[0].value: the scenario has 0 perturbation(s)"),
])
def test_a_bad_vary_spec_is_one_line_and_exit_2_before_anything_runs(tmp_path, capsys, spec, words):
    scenario = write_scenario(tmp_path / "pd.yaml")
    out = tmp_path / "sweep"
    assert main(["sweep", str(scenario), "--vary", spec, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and words in err, err
    assert not out.exists()


def test_other_bad_command_lines_are_one_line_and_exit_2(tmp_path, capsys):
    scenario = str(write_scenario(tmp_path / "pd.yaml"))
    out = str(tmp_path / "sweep")
    cases = [
        (["--vary", "controller.omega=30:80:2", "--vary", "controller.omega=1:2:2"], "given twice"),
        (["--vary", "controller.omega=30:80:2", "--samples", "3"], "exclusive"),
        ([], "give --vary"),
        (["--samples", "3", "--spread", "1.5"], "--spread: must be from 0 to 0.9"),
        (["--seed", "3", "--vary", "controller.omega=30:80:2"], "--seed and --spread need --samples"),
        (["--vary", "controller.omega=1:100:101", "--vary", "robot.m2=0.1:1:100"], "10100 runs"),
        (["--workers", "2", "--scheduler", "tcp://127.0.0.1:1", "--samples", "2"], "--workers:"),
    ]
    for words, expected in cases:
        assert main(["sweep", scenario, *words, "--out", out]) == 2, words
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and expected in err, (words, err)
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("not the tool's")
    assert main(["sweep", scenario, "--samples", "2", "--out", str(foreign)]) == 2
    assert "refusing to replace it" in capsys.readouterr().err and (foreign / "notes.txt").read_text() == "not the tool's"


def test_negative_values_parse_as_typed():
    assert _vary_axis("payload.mass=-0.1:0.1:3") == Axis("payload.mass", (-0.1, 0.0, 0.1))
    assert _vary_axis("perturbations[0].value=-2:-1:2") == Axis("perturbations[0].value", (-2.0, -1.0))
    assert _vary_axis("controller.omega=30:80:11").values[1] == 35.0


def test_monte_carlo_draws_are_seeded_and_bounded(tmp_path):
    scenario = str(write_scenario(tmp_path / "pd.yaml", plant_parameters={"m2": 1.2}))
    a = plan_sweep(scenario, samples=8, seed=7, spread=0.2)
    assert plan_sweep(scenario, samples=8, seed=7, spread=0.2).points == a.points
    assert plan_sweep(scenario, samples=3, seed=7, spread=0.2).points == a.points[:3]  # a sample depends on its index only
    assert plan_sweep(scenario, samples=8, seed=8, spread=0.2).points != a.points
    # the inertial parameters of the 2R arm, not its lengths (l1 places joint 2, l2 the tool)
    assert inertial_parameters(a.base.robot) == ("lc1", "lc2", "m1", "m2", "I1", "I2")
    nominal = {"m1": 1.5, "m2": 1.2, "I2": 0.05333333333333334}  # m2: the scenario's plant value
    for point in a.points:
        for name, value in nominal.items():
            assert 0.8 * value <= point[f"robot.{name}"] <= 1.2 * value


def test_monte_carlo_writes_percentile_bands(tmp_path, scheduler):
    out = tmp_path / "mc"
    assert main(["sweep", str(write_scenario(tmp_path / "pd.yaml")), "--samples", "4", "--seed", "1",
                 "--scheduler", scheduler, "--out", str(out)]) == 0
    rows = read_rows(out)
    assert [r["sample"] for r in rows] == ["0", "1", "2", "3"] and {r["status"] for r in rows} == {"ok"}
    with (out / "bands.csv").open() as handle:
        bands = list(csv.DictReader(handle))
    assert len(bands) == 601  # one per log row: 0.6 s at 1e-4 s, every 10 steps
    for b in bands:
        assert float(b["p5"]) <= float(b["p50"]) <= float(b["p95"])
    # the 95th percentile of the errors' peaks is below the largest peak of the runs
    assert max(float(b["p95"]) for b in bands) <= max(float(r["max_error"]) for r in rows)
    assert (out / "bands.png").stat().st_size > 0
    # a second sweep replaces the folder it wrote
    assert main(["sweep", str(tmp_path / "pd.yaml"), "--samples", "2", "--scheduler", scheduler,
                 "--out", str(out)]) == 0
    assert len(read_rows(out)) == 2
