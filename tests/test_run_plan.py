"""The stored run plan of ``sim`` (generator/simulate/plan.py): an unchanged
scenario runs again without SymPy and gives the same log and summary; a
changed scenario, robot or overlay file is validated again; a damaged plan
is ignored."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from generator.simulate.plan import load_plan, plan_from_json, plan_path, plan_to_json, store_plan
from generator.simulate.runner import plan_of
from generator.simulate.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
THESIS = ROOT / "scenarios" / "thesis"
ROBOT = ROOT / "robots" / "enp3dof.yaml"
#: summary fields that time the run
TIMING = ("wall_s", "cpu_s", "steps_per_second")

#: Runs ``sim`` in-process and prints whether SymPy was imported on the way.
SIM_PROBE = ("import sys\nfrom generator.cli import main\nstatus = main(sys.argv[1:])\n"
             "print('SYMPY' if 'sympy' in sys.modules else 'NO SYMPY')\nsys.exit(status)\n")


def _sim(*args: str, cache: Path) -> subprocess.CompletedProcess:
    env = dict(os.environ, ROBOGEN_CACHE=str(cache))
    return subprocess.run([sys.executable, "-c", SIM_PROBE, "sim", *args], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=600)


def _scenario_copy(folder: Path, name: str = "pid_long_free", robot: Path = ROBOT, extra: str = "") -> Path:
    """A thesis scenario in ``folder`` whose robot is ``robot``, shortened to 0.5 s."""
    folder.mkdir(parents=True, exist_ok=True)
    text = (THESIS / f"{name}.yaml").read_text()
    lines = [line for line in text.splitlines() if not line.startswith(("robot:", "duration:"))]
    path = folder / f"{name}.yaml"
    path.write_text("\n".join(lines) + f"\nrobot: {robot}\nduration: 0.5\n{extra}")
    return path


def _untimed(folder: Path) -> dict:
    summary = json.loads((folder / "summary.json").read_text())
    return {k: v for k, v in summary.items() if k not in TIMING}


@pytest.mark.parametrize("name", ["pid_long_free", "pid_payload", "pid_pwm_10khz", "ctc_task_long_free",
                                  "cascade_voltage_pulse"])
def test_plan_survives_its_json_form(name):
    path = THESIS / f"{name}.yaml"
    plan = plan_of(load_scenario(path), loop_check=False)
    again = plan_from_json(json.loads(json.dumps(plan_to_json(plan))))
    assert again == plan
    assert again.config and again.config[0].startswith("dt ")


def test_unchanged_scenario_runs_without_sympy_and_equals_the_first_run(tmp_path, robogen_cache):
    scenario = _scenario_copy(tmp_path / "in")
    first = _sim(str(scenario), "--out", str(tmp_path / "first"), "--no-plots", cache=robogen_cache)
    assert first.returncode == 0, first.stderr
    assert first.stdout.splitlines()[-1] == "SYMPY"  # validated: the model and the gains
    second = _sim(str(scenario), "--out", str(tmp_path / "second"), "--no-plots", cache=robogen_cache)
    assert second.returncode == 0, second.stderr
    assert second.stdout.splitlines()[-1] == "NO SYMPY"
    assert "model generated/enp3dof (committed)" in second.stderr
    for name in ("log.csv", "harness.cfg"):
        assert (tmp_path / "first" / name).read_bytes() == (tmp_path / "second" / name).read_bytes(), name
    assert _untimed(tmp_path / "first") == _untimed(tmp_path / "second")


def test_figures_from_a_stored_plan(tmp_path, robogen_cache):
    scenario = _scenario_copy(tmp_path / "in")
    assert _sim(str(scenario), "--out", str(tmp_path / "a"), "--no-plots", cache=robogen_cache).returncode == 0
    run = _sim(str(scenario), "--out", str(tmp_path / "b"), cache=robogen_cache)
    assert run.returncode == 0, run.stderr
    assert run.stdout.splitlines()[-1] == "NO SYMPY"
    figures = json.loads((tmp_path / "b" / "summary.json").read_text())["figures"]
    assert figures == ["joints.png", "errors.png", "control.png", "path.png", "manipulability.png"]
    for name in figures:
        assert (tmp_path / "b" / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_changed_scenario_or_overlay_is_validated_again(tmp_path, robogen_cache):
    scenario = _scenario_copy(tmp_path / "in")
    overlay = tmp_path / "in" / "bench.yaml"
    overlay.write_text("robot: enp3dof\nparameters: {m2: 1.41}\n")
    args = (str(scenario), "--params", str(overlay), "--no-plots")
    assert _sim(*args, "--out", str(tmp_path / "a"), cache=robogen_cache).returncode == 0
    hit = _sim(*args, "--out", str(tmp_path / "b"), cache=robogen_cache)
    assert hit.stdout.splitlines()[-1] == "NO SYMPY"
    overlay.write_text("robot: enp3dof\nparameters: {m2: 1.61}\n")  # a heavier link 2 for the controller
    changed = _sim(*args, "--out", str(tmp_path / "c"), cache=robogen_cache)
    assert changed.returncode == 0, changed.stderr
    assert changed.stdout.splitlines()[-1] == "SYMPY"
    assert _untimed(tmp_path / "c")["gains"] != _untimed(tmp_path / "b")["gains"]
    assert "1.61" in (tmp_path / "c" / "harness.cfg").read_text()
    scenario.write_text(scenario.read_text().replace("duration: 0.5", "duration: 0.4"))
    shorter = _sim(*args, "--out", str(tmp_path / "d"), cache=robogen_cache)
    assert shorter.stdout.splitlines()[-1] == "SYMPY"
    assert _untimed(tmp_path / "d")["simulated_s"] == pytest.approx(0.4)


def test_plan_depends_on_every_input_and_on_its_model_folder(tmp_path, robogen_cache):
    """The robot file is a listed input: a byte of it changed, the plan is not
    used; a plan whose generated folder no longer matches its manifest, or
    whose file is damaged, is not used either."""
    robot = tmp_path / "enp3dof.yaml"
    shutil.copyfile(ROBOT, robot)
    scenario = _scenario_copy(tmp_path, robot=robot)
    loaded = load_scenario(scenario)
    where = plan_path(scenario, None)
    assert where is not None and where.parent == robogen_cache / "plans"
    model = tmp_path / "model"
    plan = plan_of(loaded, loop_check=False)
    shutil.copytree(plan.model_folder, model)
    from dataclasses import replace

    plan = replace(plan, model_folder=str(model))
    store_plan(where, plan, [scenario, robot])
    assert load_plan(where) == plan
    robot.write_text(robot.read_text() + "\n# a comment\n")
    assert load_plan(where) is None
    shutil.copyfile(ROBOT, robot)
    assert load_plan(where) == plan
    model_c = model / "enp3dof_model.c"
    model_c.write_text(model_c.read_text() + "\n")  # a hand edit: the manifest no longer holds
    assert load_plan(where) is None
    shutil.rmtree(model)
    shutil.copytree(ROOT / "generated" / "enp3dof", model)
    assert load_plan(where) == plan
    where.write_text(where.read_text()[:100])
    assert load_plan(where) is None
    assert plan_path(scenario, tmp_path / "missing.yaml") is None  # validation names the missing file


def test_no_plan_is_kept_with_the_cache_off(tmp_path, monkeypatch):
    monkeypatch.setenv("ROBOGEN_CACHE", "off")
    scenario = _scenario_copy(tmp_path)
    assert plan_path(scenario, None) is None


def test_a_plan_that_cannot_be_renamed_leaves_no_temporary_file(tmp_path, monkeypatch):
    """store_plan writes a temporary file, then renames it; when the rename fails
    (the target is a folder here), its temporary file goes and nothing else does."""
    scenario = load_scenario(THESIS / "pid_long_free.yaml")
    plan = plan_of(scenario)
    folder = tmp_path / "plans"
    target = folder / "a.json"
    target.mkdir(parents=True)
    (folder / "someone_elses.tmp").write_text("not ours")
    store_plan(target, plan, [THESIS / "pid_long_free.yaml"])
    assert sorted(p.name for p in folder.iterdir()) == ["a.json", "someone_elses.tmp"]
    assert target.is_dir() and not any(target.iterdir())
    store_plan(folder / "b.json", plan, [THESIS / "pid_long_free.yaml"])
    assert load_plan(folder / "b.json") is not None
