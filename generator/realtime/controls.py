"""The dashboard's controls and their server-side validation.

The parameters a run may change are the FMU's (one registry,
:func:`generator.export.fmu.fmu_variables`): the joint gains, the payload
mass and the scenario's perturbation amplitudes; only their ranges are
added here. Every message of the page passes :func:`runner_command`, which
turns it into one line of the runner's protocol (``sfunctions/rt_runner.c``)
or raises :class:`ControlError` with the message the page shows: nothing
reaches the runner that is not of a known kind, finite and in range.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from collections.abc import Mapping
from typing import Any

from ..errors import GeneratorError
from ..export.fmu import fmu_variables
from ..simulate.scenario import Scenario

#: Largest gain (N m/rad, N m/(rad s), N m s/rad and the N/m forms).
MAX_GAIN = 1e6
#: Largest payload mass at the tool (kg).
MAX_PAYLOAD = 50.0
#: Largest |amplitude| of a perturbation of the scenario (N m or V) and of a pulse's torque (N m).
MAX_PERTURBATION = 1e3
MAX_PULSE_TORQUE = 100.0
#: Longest pulse (s).
MAX_PULSE_DURATION = 5.0
#: Largest |coordinate| of a trajectory goal (m) and the longest motion to it (s).
MAX_GOAL = 10.0
MAX_MOTION = 60.0
#: Longest text of a value the page may send.
MAX_VALUE_TEXT = 64


class ControlError(GeneratorError):
    """A control input that is refused (its message is shown on the page)."""


@dataclass(frozen=True)
class Control:
    """One settable number of the run."""

    name: str  #: the registry's variable name (kp2, payload, perturbation1, ...)
    group: str  #: gains, payload or perturbations
    unit: str
    description: str
    low: float
    high: float
    value: float  #: the scenario's value


def controls(scenario: Scenario) -> list[Control]:
    """The settable parameters of a scenario's run, in the registry's order (dt is fixed)."""
    out = []
    for v in fmu_variables(scenario):
        if v.causality != "parameter" or v.name == "dt":
            continue
        value = float(v.start) if v.start is not None else 0.0
        if v.name == "payload":
            out.append(Control(v.name, "payload", v.unit, v.description, 0.0, MAX_PAYLOAD, value))
        elif v.name.startswith("perturbation"):
            out.append(Control(v.name, "perturbations", v.unit, v.description, -MAX_PERTURBATION,
                               MAX_PERTURBATION, value))
        else:
            out.append(Control(v.name, "gains", v.unit, v.description, 0.0, MAX_GAIN, value))
    return out


def control_table(scenario: Scenario) -> list[dict[str, Any]]:
    """:func:`controls` as JSON-ready records (for the page)."""
    return [asdict(c) for c in controls(scenario)]


def _number(value: object, what: str, low: float, high: float) -> float:
    """A finite number in [low, high] from a JSON number or its text."""
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        raise ControlError(f"{what}: expected a number")
    if isinstance(value, str):
        if len(value) > MAX_VALUE_TEXT:
            raise ControlError(f"{what}: the value is too long")
        try:
            number = float(value.strip())
        except ValueError:
            raise ControlError(f"{what}: '{value}' is not a number") from None
    else:
        number = float(value)
    if not math.isfinite(number):
        raise ControlError(f"{what}: the value must be finite")
    if not low <= number <= high:
        raise ControlError(f"{what}: {number:g} is outside [{low:g}, {high:g}]")
    return number


def _flag(message: dict[str, Any]) -> str:
    on = message.get("on")
    if not isinstance(on, bool):
        raise ControlError(f"{message.get('cmd')}: 'on' must be true or false")
    return "on" if on else "off"


def runner_command(message: object, scenario: Scenario, ready: Mapping[str, Any]) -> str:
    """The runner's command line of a page message, validated.

    Messages: ``{"cmd": "start" | "stop" | "finish"}``, ``{"cmd": "set", "name", "value"}``,
    ``{"cmd": "pulse", "joint", "torque", "duration"}``, ``{"cmd": "payload" | "saturation" |
    "record", "on": bool}``, ``{"cmd": "goal", "x", "y", "z", "duration"}`` (a new motion of the
    free or line trajectory to a tool point, m, in duration s). ``ready``: the runner's ready
    report, whose ``saturation`` and ``goal`` say whether the run has those controls.

    Raises:
        ControlError: the message is malformed, unknown or out of range.
    """
    if not isinstance(message, dict) or not isinstance(message.get("cmd"), str):
        raise ControlError("a message must be an object with a 'cmd'")
    cmd = message["cmd"]
    if cmd in ("start", "stop"):
        return cmd
    if cmd == "finish":
        return "quit"
    if cmd == "set":
        table = {c.name: c for c in controls(scenario)}
        name = message.get("name")
        if not isinstance(name, str) or name not in table:
            raise ControlError(f"set: '{name}' is not a parameter of this run")
        c = table[name]
        return f"set {name} {_number(message.get('value'), name, c.low, c.high)!r}"
    if cmd == "pulse":
        n = scenario.robot.dof
        joint = _number(message.get("joint"), "pulse joint", 1, n)
        if joint != int(joint):
            raise ControlError(f"pulse joint: must be a whole number in 1..{n}")
        torque = _number(message.get("torque"), "pulse torque", -MAX_PULSE_TORQUE, MAX_PULSE_TORQUE)
        duration = _number(message.get("duration"), "pulse duration", 0.0, MAX_PULSE_DURATION)
        if duration <= 0.0:
            raise ControlError("pulse duration: must be positive")
        return f"pulse {int(joint)} {torque!r} {duration!r}"
    if cmd == "payload":
        return f"payload {_flag(message)}"
    if cmd == "saturation":
        if not ready.get("saturation"):
            raise ControlError("saturation: the scenario's controller has no saturation")
        return f"saturation {_flag(message)}"
    if cmd == "goal":
        if not ready.get("goal"):
            raise ControlError("goal: the scenario's trajectory takes no goal (free and line do)")
        point = [_number(message.get(a), f"goal {a}", -MAX_GOAL, MAX_GOAL) for a in "xyz"]
        duration = _number(message.get("duration"), "goal duration", 0.0, MAX_MOTION)
        delta = scenario.trajectory.delta  # the blend block's own rule: 4 blend times fit in a motion
        if duration < 4.0 * delta:
            raise ControlError(f"goal duration: must be at least 4 x the blend time {delta:g} s")
        return "goal " + " ".join(repr(v) for v in [*point, duration])
    if cmd == "record":
        return f"record {_flag(message)}"
    raise ControlError(f"unknown command '{cmd[:MAX_VALUE_TEXT]}'")
