"""The thesis' payload experiment (IV.9.10) on the long free trajectory,
under PID, computed torque with the nominal model and adaptive computed
torque (issue 13): the adaptive controller learns the 0.4 kg and tracks as
the unloaded computed torque does; the nominal one keeps a bias."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from generator.errors import DescriptionError
from generator.simulate.runner import read_log, run_scenario
from generator.simulate.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
PAYLOAD = ROOT / "scenarios" / "adaptive"
pytestmark = pytest.mark.xdist_group("sim_adaptive")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("adaptive")
    paths = {"reference": ROOT / "scenarios" / "thesis" / "ctc_long_free.yaml",
             **{k: PAYLOAD / f"{k}_payload_free.yaml" for k in ("pid", "ctc", "adaptive")}}
    out = {}
    for name, path in paths.items():
        result = run_scenario(load_scenario(path), folder / name, plots=name == "adaptive")
        assert result.returncode == 0, result.message
        out[name] = (read_log(result.log), folder / name)
    return out


def joint_error(log):
    return np.max(np.abs(np.stack([log[f"qd{i}"] - log[f"q{i}"] for i in (1, 2, 3)])), axis=0)


def test_adaptive_recovers_the_unloaded_tracking_within_a_second(runs):
    """After the grasp at 1 s the adaptive controller's error returns below
    twice the unloaded computed torque's (its largest over the run) and
    stays there, in under 1 s; the nominal computed torque's does not."""
    reference = joint_error(runs["reference"][0]).max()
    for name, settles in (("adaptive", True), ("ctc", False)):
        log = runs[name][0]
        t, e = log["t"], joint_error(log)
        above = np.nonzero((t >= 1.0) & (e > 2.0 * reference))[0]
        recovered = t[above[-1] + 1] if above.size and above[-1] + 1 < t.size else 1.0
        if settles:
            assert above.size and recovered - 1.0 < 1.0, (recovered, reference)
        else:
            assert above.size and above[-1] == t.size - 1  # never recovers
            assert e[t >= 2.5].min() > 100 * reference  # a visible bias to the end


def test_adaptive_estimates_the_payload(runs):
    log, folder = runs["adaptive"]
    assert log["theta1"][log["t"] < 1.0].max() < 0.01  # nothing to learn before the grasp
    assert log["theta1"][-1] == pytest.approx(0.4, rel=0.05)
    summary = json.loads((folder / "summary.json").read_text())
    assert summary["final_payload_estimate"] == pytest.approx(log["theta1"][-1], rel=1e-9)
    assert (folder / "estimates.png").is_file()


def test_pid_rejects_the_payload_slowly(runs):
    """The PID's integral action removes the payload's offset, without a
    model: its error after the grasp is far above the adaptive one's."""
    t = runs["pid"][0]["t"]
    late = t >= 2.0
    assert joint_error(runs["pid"][0])[late].max() > 10 * joint_error(runs["adaptive"][0])[late].max()


@pytest.mark.parametrize(("controller", "key", "fragment"), [
    ("{kind: pid, adaptation: {gain: 1.0}}", "controller.adaptation", "only the adaptive controller"),
    ("{kind: adaptive, zeta: 0.5}", "controller.zeta", "zeta >= 1"),
    ("{kind: adaptive, adaptation: {gain: -1.0}}", "controller.adaptation.gain", "positive"),
    ("{kind: adaptive, adaptation: {initial: 2.0, max: 1.0}}", "controller.adaptation.initial", "above the bound"),
    ("{kind: adaptive, adaptation: {rate: 1.0}}", "controller.adaptation", "rate"),
])
def test_bad_adaptation_names_the_key(tmp_path, controller, key, fragment):
    text = (PAYLOAD / "adaptive_payload_free.yaml").read_text().replace(
        "controller: {kind: adaptive, omega: 50, sample_time: 1.0e-3, saturation: false}", f"controller: {controller}")
    text = text.replace("../../robots/", str(ROOT / "robots") + "/")
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(DescriptionError) as info:
        load_scenario(path)
    assert key in str(info.value) and fragment in str(info.value), str(info.value)
