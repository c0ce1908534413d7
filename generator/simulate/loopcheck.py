"""The sampled closed-loop check of a scenario's model-based gains, run by
``sim`` before the harness (issue 12, section 7): see
:mod:`generator.control.stability` for the model."""

from __future__ import annotations

import numpy as np

from ..control.stability import LABELS, LoopChecker, LoopSettings, StabilityCheck, design_numbers, model_gains
from ..derive.model import derive_model
from .scenario import Scenario

#: the controllers whose update the check models (the blocks' PD, PID, digital PID and joint-space CTC)
CHECKED = ("pd", "pid", "ctc", "dpid")


def scenario_loop_check(scenario: Scenario) -> StabilityCheck | None:
    """The check at the scenario's omega, sample time, drive, derivative
    filter and encoder, with the plant's and the controller's parameters;
    None when its gains are not model-based or its controller is not one
    of :data:`CHECKED`."""
    c = scenario.controller
    if c.kind not in CHECKED or c.omega is None:
        return None
    model = derive_model(scenario.robot)
    inertia, damping = design_numbers(c.kind, c.zeta, c.omega, c.kp, c.kd)
    settings = LoopSettings(c.kind, c.sample_time, scenario.drive.mode, c.filter_a, scenario.encoder is not None,
                            c.derivative_form or "tustin")
    checker = LoopChecker(model, settings, model_gains(c.kind, c.zeta, inertia, damping),
                          plant_p=np.array(scenario.plant_parameters),
                          controller_p=np.array(scenario.controller_parameters))
    label = LABELS[c.kind]
    if c.kind == "dpid":
        label += f" ({'IV.17 Tustin' if c.derivative_form == 'tustin' else 'IV.11 difference'} form"
        label += f", derivative low-pass {c.filter_a:g} rad/s)" if c.filter_a > 0 else ")"
    return checker.check(c.omega, label)
