"""The command line: ``python -m generator <verb> ...``.

Every call runs in a subprocess from the repository root with
``ROBOGEN_CACHE`` pointing at the session's temporary cache folder.
Errors must exit with status 2 and one line on stderr, never a traceback.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import tomllib
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from generator.cli import main

ROOT = Path(__file__).resolve().parents[1]
#: its module fixtures are built once: its tests stay on one pytest-xdist worker
pytestmark = pytest.mark.xdist_group("test_cli")
ENP = "robots/enp3dof.yaml"


def _command_table(tmp: Path) -> dict[str, tuple[str, ...]]:
    """Every subprocess call of this module, by name (run concurrently once)."""
    bad_robot = tmp / "bad_robot.yaml"
    bad_robot.write_text((ROOT / ENP).read_text().replace("dh_convention: modified", "dh_convention: craig"))
    q = ("--q", "0.1,0.2,0.3")
    return {
        "describe": ("describe", ENP),
        "describe_json": ("describe", ENP, "--json"),
        "position": ("eval", ENP, "position", *q, "--json"),
        "position_l3": ("eval", ENP, "position", *q, "--param", "l3=0.5", "--json"),
        "jacobian": ("eval", ENP, "jacobian", *q, "--json"),
        "jacobian_det": ("eval", ENP, "jacobian_det", *q, "--json"),
        "manipulability": ("eval", ENP, "manipulability", *q, "--json"),
        "tool_pose_text": ("eval", ENP, "tool_pose", "--q", "0,0,0"),
        "ik_all": ("ik", ENP, "--xyz=0.2,0.4,0.7", "--all", "--json"),
        "ik_near": ("ik", ENP, "--xyz=0.2,0.4,0.7", f"--near={NEAR_SHOULDER_MINUS}", "--json"),
        "ik_unreachable": ("ik", ENP, "--xyz=5,5,5", "--json"),
        "ik_unreachable_all": ("ik", ENP, "--xyz=5,5,5", "--all"),
        "ik_far": ("ik", ENP, "--xyz=1.1,0.1,0.666", "--json"),
        "ik_far_l3": ("ik", ENP, "--xyz=1.1,0.1,0.666", "--param", "l3=1", "--json"),
        "err_missing_file": ("eval", str(tmp / "nope.yaml"), "position", "--q", "0,0,0"),
        "err_unknown_quantity": ("eval", ENP, "velocity", "--q", "0,0,0"),
        "err_q_length": ("eval", ENP, "position", "--q", "0.1,0.2"),
        "err_param_name": ("eval", ENP, "position", "--q", "0,0,0", "--param", "l9=1"),
        "err_invalid_robot": ("describe", str(bad_robot)),
        "err_closed_form_puma": ("ik", "robots/puma560.yaml", "--xyz=0.3,0.2,0.4", "--method", "closed-form"),
        "err_no_verb": (),
    }


#: a configuration near the shoulder-/elbow- branch of the target (0.2, 0.4, 0.7)
NEAR_SHOULDER_MINUS = "-1.8,-2.4,-1.4"


@pytest.fixture(scope="module")
def cli(robogen_cache, tmp_path_factory) -> dict[str, subprocess.CompletedProcess]:
    """name -> CompletedProcess of ``python -m generator ...`` for every
    command of the table, run concurrently after one warm-up call (so that
    the model is derived once, by the first process, into the cache)."""
    env = dict(os.environ, ROBOGEN_CACHE=str(robogen_cache))
    commands = _command_table(tmp_path_factory.mktemp("cli"))

    def run_cli(args: tuple[str, ...]) -> subprocess.CompletedProcess:
        return subprocess.run(
            [sys.executable, "-m", "generator", *args],
            cwd=ROOT, env=env, capture_output=True, text=True, timeout=600,
        )

    results = {"describe": run_cli(commands.pop("describe"))}
    with ThreadPoolExecutor(max_workers=max(2, os.cpu_count() or 2)) as pool:
        futures = {name: pool.submit(run_cli, args) for name, args in commands.items()}
        results.update({name: f.result() for name, f in futures.items()})
    return results


def ok_json(result: subprocess.CompletedProcess) -> dict:
    assert result.returncode == 0, result.stderr
    assert "Traceback" not in result.stderr
    return json.loads(result.stdout)


def assert_usage_error(result: subprocess.CompletedProcess, *fragments: str) -> str:
    assert result.returncode == 2, (result.returncode, result.stdout, result.stderr)
    assert "Traceback" not in result.stderr
    lines = result.stderr.splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("error: ")
    for fragment in fragments:
        assert fragment in lines[0], lines[0]
    return lines[0]


# --------------------------------------------------------------------------
# eval


def test_eval_position_json(cli, numeric):
    out = ok_json(cli["position"])
    assert out["quantity"] == "position" and out["robot"] == "enp3dof"
    expected = numeric["enp3dof"].evaluate("position", q=[0.1, 0.2, 0.3])[:, 0]
    assert isinstance(out["value"], list) and len(out["value"]) == 3
    np.testing.assert_allclose(out["value"], expected, rtol=1e-15, atol=0)


def test_eval_jacobian_is_list_of_rows(cli, numeric):
    value = ok_json(cli["jacobian"])["value"]
    assert len(value) == 6 and all(len(row) == 3 for row in value)
    np.testing.assert_allclose(value, numeric["enp3dof"].evaluate("jacobian", q=[0.1, 0.2, 0.3]),
                               rtol=1e-15, atol=1e-300)


def test_eval_param_override_changes_result(cli, numeric):
    base = ok_json(cli["position"])["value"]
    changed = ok_json(cli["position_l3"])["value"]
    assert not np.allclose(base, changed)
    num = numeric["enp3dof"]
    p = num.model.desc.parameter_vector({"l3": 0.5})
    np.testing.assert_allclose(changed, num.evaluate("position", q=[0.1, 0.2, 0.3], p=p)[:, 0], rtol=1e-15)


def test_eval_text_output(cli):
    result = cli["tool_pose_text"]
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("tool_pose")
    assert "[[" in result.stdout


def test_eval_jacobian_det(cli):
    out = ok_json(cli["jacobian_det"])
    l2, l3 = 0.295, 0.28
    expected = l2 * l3 * (l2 * math.cos(0.2) + l3 * math.cos(0.5)) * math.sin(0.3)
    assert out["value"] == pytest.approx(expected, rel=1e-12)


def test_eval_manipulability(cli):
    out = ok_json(cli["manipulability"])
    l2, l3 = 0.295, 0.28
    expected = abs(l2 * l3 * (l2 * math.cos(0.2) + l3 * math.cos(0.5)) * math.sin(0.3))
    assert out["value"] == pytest.approx(expected, rel=1e-12)


# --------------------------------------------------------------------------
# ik


def test_ik_all_branches(cli, numeric):
    out = ok_json(cli["ik_all"])
    assert out["status"] == "ok"
    assert out["target"] == [0.2, 0.4, 0.7]
    assert out["method"].startswith("closed form")
    solutions = out["solutions"]
    assert len(solutions) == 4
    assert [s["branch"] for s in solutions] == [
        "shoulder+/elbow+", "shoulder+/elbow-", "shoulder-/elbow+", "shoulder-/elbow-"]
    for s in solutions:
        assert s["status"] == "ok"
        np.testing.assert_allclose(numeric["enp3dof"].evaluate("position", q=s["q"])[:, 0],
                                   [0.2, 0.4, 0.7], atol=1e-10)


def test_ik_nearest_branch(cli):
    everything = {s["branch"]: s["q"] for s in ok_json(cli["ik_all"])["solutions"]}
    near = [float(v) for v in NEAR_SHOULDER_MINUS.split(",")]
    assert np.max(np.abs(np.subtract(everything["shoulder-/elbow-"], near))) < 0.1
    out = ok_json(cli["ik_near"])
    assert len(out["solutions"]) == 1
    assert out["solutions"][0]["branch"] == "shoulder-/elbow-"
    np.testing.assert_allclose(out["solutions"][0]["q"], everything["shoulder-/elbow-"], atol=1e-12)


def test_ik_unreachable(cli):
    result = cli["ik_unreachable"]
    assert result.returncode == 1, result.stderr
    assert "Traceback" not in result.stderr
    out = json.loads(result.stdout)
    assert out["status"] == "unreachable"
    assert all(s["q"] is None for s in out["solutions"])


def test_ik_unreachable_all_text(cli):
    result = cli["ik_unreachable_all"]
    assert result.returncode == 1
    assert result.stdout.count("unreachable") == 5  # header + four branches
    assert "nan" not in result.stdout.lower()


def test_ik_param_override(cli):
    # (1.1, 0.1, 0.666) is out of reach with l3 = 0.28 and within reach with l3 = 1
    assert cli["ik_far"].returncode == 1
    assert json.loads(cli["ik_far"].stdout)["status"] == "unreachable"
    assert ok_json(cli["ik_far_l3"])["status"] == "ok"


# --------------------------------------------------------------------------
# errors: status 2, one line on stderr, no traceback


def test_error_missing_file(cli):
    assert_usage_error(cli["err_missing_file"], "nope.yaml", "cannot read file")


def test_error_unknown_quantity(cli):
    assert_usage_error(cli["err_unknown_quantity"], "unknown quantity", "'velocity'", "position")


def test_error_wrong_q_length(cli):
    assert_usage_error(cli["err_q_length"], "--q", "expected 3 values, got 2")


def test_error_bad_param_name(cli):
    assert_usage_error(cli["err_param_name"], "'l9'", "l0")


def test_error_invalid_robot_file(cli):
    assert_usage_error(cli["err_invalid_robot"], "bad_robot.yaml", "dh_convention", "craig")


def test_error_closed_form_on_puma560(cli):
    assert_usage_error(cli["err_closed_form_puma"], "puma560", "closed-form")


def test_error_no_verb(cli):
    assert_usage_error(cli["err_no_verb"])


# the same rules, in-process through the console-script entry point


def run_main(capsys, *args: str) -> tuple[int, str, str]:
    code = main(list(args))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


ENP_ABS = str(ROOT / ENP)


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (("eval", ENP_ABS, "position", "--q", "a,b,c"), "comma-separated numbers"),
        (("eval", ENP_ABS, "position", "--q", "nan,0,0"), "finite"),
        (("eval", ENP_ABS, "position", "--q", "0,0,0,0"), "expected 3 values"),
        (("eval", ENP_ABS, "position"), "needs --q"),
        (("eval", ENP_ABS, "jacobian_dot_dq", "--q", "0,0,0"), "needs --dq"),
        (("eval", ENP_ABS, "position", "--q", "0,0,0", "--param", "l3"), "name=value"),
        (("eval", ENP_ABS, "position", "--q", "0,0,0", "--param", "l3=abc"), "expected a number"),
        (("eval", ENP_ABS, "position", "--q", "0,0,0", "--param", "l3=inf"), "finite"),
        (("ik", ENP_ABS, "--xyz=1,2"), "--xyz"),
        (("ik", ENP_ABS), "--xyz"),
        (("ik", ENP_ABS, "--xyz=0.2,0.4,0.7", "--near", "0,0"), "--near"),
        (("ik", ENP_ABS, "--xyz=0.2,0.4,0.7", "--method", "magic"), "--method"),
        (("frobnicate",), "frobnicate"),
        (("eval",), "required"),
        ((), "required"),
    ],
)
def test_main_returns_2_on_usage_errors(capsys, args, fragment):
    code, out, err = run_main(capsys, *args)
    assert code == 2
    assert out == ""
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and "Traceback" not in err
    assert fragment in lines[0]


def test_main_returns_2_on_description_errors(capsys, tmp_path):
    code, _, err = run_main(capsys, "eval", str(tmp_path / "nope.yaml"), "position", "--q", "0,0,0")
    assert code == 2 and len(err.splitlines()) == 1 and "nope.yaml" in err
    broken = tmp_path / "broken.yaml"
    broken.write_text("name: [unclosed\n")
    code, _, err = run_main(capsys, "describe", str(broken))
    assert code == 2 and len(err.splitlines()) == 1 and "not valid YAML" in err


def test_main_returns_0_in_process(capsys):
    code, out, _ = run_main(capsys, "ik", ENP_ABS, "--xyz=0.2,0.4,0.7", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["status"] == "ok" and len(data["solutions"]) == 1


def test_console_script_entry_point():
    scripts = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["scripts"]
    assert scripts["robogen"] == "generator.cli:main"
    from importlib.metadata import entry_points

    installed = [e for e in entry_points(group="console_scripts") if e.name == "robogen"]
    if installed:  # the package is installed (editable) in this environment
        assert installed[0].value == "generator.cli:main"
        assert installed[0].load() is main


# --------------------------------------------------------------------------
# describe


def test_describe_text(cli):
    result = cli["describe"]
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert out.startswith("enp3dof: ")
    table = [line.split() for line in out.splitlines()]
    assert ["1", "waist", "revolute", "0", "0", "l0", "+", "l1", "q1"] in table
    assert ["2", "shoulder", "revolute", "0", "-pi/2", "d2", "q2"] in table
    assert ["3", "elbow", "revolute", "l2", "0", "0", "q3"] in table
    assert "a_{i-1}" in out and "alpha_{i-1}" in out
    assert "det J = " in out
    assert "q3 = 0" in out and "q3 = pi" in out
    assert "closed form enp3dof" in out
    assert "p[0] l0 = 0.168" in out


def test_describe_json(cli):
    out = ok_json(cli["describe_json"])
    assert out["name"] == "enp3dof" and out["dof"] == 3 and out["dh_convention"] == "modified"
    assert [j["name"] for j in out["joints"]] == ["waist", "shoulder", "elbow"]
    assert out["joints"][1]["alpha"] == "-pi/2"
    assert out["joints"][0]["limits"] == [-math.pi, math.pi]
    assert out["parameters"]["d2"] == 0.1 and out["parameters"]["l3"] == 0.28
    assert out["task_space"] == ["x", "y", "z"]
    assert "sin(q3)" in out["jacobian_det"]
    assert len(out["position"]) == 3
