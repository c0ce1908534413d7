"""Online identification on the harness (issue 13): the thesis arm grasps
0.4 kg at t = 1 s on the long free trajectory under computed torque with the
nominal model, and the RLS estimator beside it identifies the payload, from
the commanded torque and exact measurements (ctc_payload_rls) and as a rig
measures, from 4096-count encoders and a noisy current sensor
(ctc_payload_rls_rig)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from generator.errors import DescriptionError
from generator.simulate.config import harness_config
from generator.simulate.runner import read_log, run_scenario
from generator.simulate.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
PAYLOAD = ROOT / "scenarios" / "adaptive"
pytestmark = pytest.mark.xdist_group("sim_rls")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("rls")
    out = {}
    for name in ("ctc_payload_rls", "ctc_payload_rls_rig"):
        result = run_scenario(load_scenario(PAYLOAD / f"{name}.yaml"), folder / name, plots=name == "ctc_payload_rls")
        assert result.returncode == 0, result.message
        out[name] = (read_log(result.log), folder / name)
    return out


@pytest.mark.parametrize("name", ["ctc_payload_rls", "ctc_payload_rls_rig"])
def test_rls_identifies_the_payload(runs, name):
    """Nothing before the grasp; within 5 % of 0.4 kg by 2 s and to the end (measured: from 1.62 s,
    1.63 s on the rig; 0.4000 kg and 0.3967 kg at 3.5 s)."""
    log, folder = runs[name]
    t, theta = log["t"], log["rls1"]
    assert np.abs(theta[t < 1.0]).max() < 0.005
    assert np.all(np.abs(theta[t >= 2.0] - 0.4) < 0.05 * 0.4)
    assert theta[-1] == pytest.approx(0.4, rel=0.05 if name.endswith("rig") else 1e-4)
    summary = json.loads((folder / "summary.json").read_text())
    assert summary["final_rls_estimate"] == pytest.approx(theta[-1], rel=1e-9)


def test_rls_follows_the_grasp_with_its_memory(runs):
    """The exact run: at 1 s + ts / (1 - lambda) = 1.2 s the estimate is near 1 - 1/e of the step
    (measured 0.242 kg = 61 % of 0.4), still below 5 % at 1.05 s."""
    log, folder = runs["ctc_payload_rls"]
    t, theta = log["t"], log["rls1"]
    at = np.searchsorted(t, [1.05, 1.2])
    assert theta[at[0]] < 0.5 * 0.4
    assert theta[at[1]] / 0.4 == pytest.approx(1 - np.exp(-1), abs=0.05)
    assert (folder / "estimates.png").is_file()


def test_the_estimator_is_configured_once(runs):
    scenario = load_scenario(PAYLOAD / "ctc_payload_rls_rig.yaml")
    lines = [line for line in harness_config(scenario) if line.startswith("rls ")]
    assert lines == ["rls 1 0.995 18.0625 18.0625 50.0 1"]


@pytest.mark.parametrize(("estimator", "key", "fragment"), [
    ("{kind: kalman}", "estimator.kind", "rls"),
    ("{kind: rls, forgetting: 1.5}", "estimator.forgetting", "above 1"),
    ("{kind: rls, forgetting: 0}", "estimator.forgetting", "positive"),
    ("{kind: rls, filter_a: -1}", "estimator.filter_a", "negative"),
    ("{kind: rls, torque: current}", "estimator.torque", "sensor"),
    ("{kind: rls, torque: voltage}", "estimator.torque", "command"),
    ("{kind: rls, covariance: 0}", "estimator.covariance", "positive"),
    ("{kind: rls, memory: 1}", "estimator", "memory"),
])
def test_bad_estimator_names_the_key(tmp_path, estimator, key, fragment):
    text = (PAYLOAD / "ctc_payload_rls.yaml").read_text().replace(
        "estimator: {kind: rls, forgetting: 0.995, filter_a: 50, torque: command}", f"estimator: {estimator}")
    text = text.replace("../../robots/", str(ROOT / "robots") + "/")
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(DescriptionError) as info:
        load_scenario(path)
    message = str(info.value)
    assert key in message and fragment in message and "\n" not in message, message
