"""The default gain of the adaptive controller's payload estimate on a robot
whose joints the payload's weight never loads: a planar 2R arm in a
horizontal plane (gravity along both joint axes). The gain's rate is
sum_j phi_j^2 / K_Dj with phi = -J_v^T g; here phi is 0 at every
configuration, so no gain settles the estimate: the blocks adapt nothing by
default (and say so) and a scenario asks for the gain, in one line."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from generator.control.gains import payload_adaptation_gain, payload_adaptation_rate
from generator.derive.model import derive_model
from generator.describe import load_description
from generator.errors import DescriptionError

from .ckernels import ROOT

HORIZONTAL = (ROOT / "robots" / "planar2r.yaml").read_text().replace("gravity: [0, -g0, 0]",
                                                                     "gravity: [0, 0, -g0]")


@pytest.fixture(scope="module")
def horizontal(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("horizontal")
    assert "gravity: [0, 0, -g0]" in HORIZONTAL
    path = folder / "planar2r.yaml"
    path.write_text(HORIZONTAL.replace("name: planar2r", "name: flat2r"))
    return path


def test_rate_is_zero_when_the_weight_loads_no_joint(horizontal):
    model = derive_model(load_description(horizontal))
    assert payload_adaptation_rate(model, [1.0, 1.0]) == 0.0
    with pytest.raises(ValueError, match="no joint feels a payload's weight"):
        payload_adaptation_gain(model, [1.0, 1.0], 50.0)


def test_rate_of_the_vertical_arm_is_the_mean_of_its_gravity_levers():
    """planar2r in its vertical plane: phi = -J_v^T g, written here from the
    arm's geometry (l1 = 1, l2 = 0.8, g = 9.81 along -y), equals the rate's
    mean over the same seeded draws (numpy's default_rng(0), limits +-pi)."""
    model = derive_model(load_description(ROOT / "robots" / "planar2r.yaml"))
    kd = np.array([2.0, 0.5])
    rng = np.random.default_rng(0)
    rates = []
    for _ in range(50):
        q1, q2 = rng.uniform(-np.pi, np.pi, 2)
        # the tool's x is l1 cos q1 + l2 cos(q1 + q2); the weight's torque is m g dx/dq... per kg
        phi = 9.81 * np.array([np.cos(q1) + 0.8 * np.cos(q1 + q2), 0.8 * np.cos(q1 + q2)])
        rates.append(np.sum(phi**2 / kd))
    assert payload_adaptation_rate(model, kd) == pytest.approx(np.mean(rates), rel=1e-12)
    assert payload_adaptation_gain(model, kd, 50.0) == pytest.approx(50.0 / 10.0 / np.mean(rates), rel=1e-12)


def test_blocks_of_the_horizontal_arm_adapt_nothing_by_default(horizontal):
    from generator.emit.blocks import plan_blocks
    from generator.verify.checks import check_model

    plan = plan_blocks(check_model(derive_model(load_description(horizontal)), samples=5),
                       source="flat2r.yaml")
    assert plan.adaptation_off
    assert float(plan.adaptive_gamma) == 0.0
    from generator.emit.render import render_blocks

    source = next(f.text for f in render_blocks(plan) if f.name.endswith("_blocks.c"))
    assert "loads no joint through its weight" in source and "at omega / 10; set prm->gamma" in source
    assert "const double flat2r_default_adaptive_gamma = 0.0;" in source


def test_scenario_asks_for_the_gain(horizontal):
    from generator.simulate.scenario import load_scenario

    scenario = horizontal.parent / "adaptive.yaml"
    scenario.write_text(
        "name: flat_adaptive\n"
        f"robot: {horizontal.name}\n"
        "trajectory: {kind: via, times: [0.0, 1.0], points: [[0.2, 0.4], [-0.4, -0.1]]}\n"
        "controller: {kind: adaptive, omega: 50, sample_time: 1.0e-3, saturation: false}\n"
        "drive: {mode: torque}\nsolver: {method: ode1, step: 1.0e-4}\nduration: 1.0\n")
    with pytest.raises(DescriptionError) as info:
        load_scenario(scenario)
    text = str(info.value)
    assert "controller.adaptation.gain" in text and "give the gain" in text and "\n" not in text
