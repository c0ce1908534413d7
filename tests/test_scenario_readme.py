"""scenarios/README.md documents the scenario format the reader accepts.

* every key of the reader's own table (``SECTION_KEYS``) has a row in the
  README's key tables, and no row names a key the reader refuses;
* there is an example per trajectory kind and per controller kind, and
  each example is a section the reader accepts (on the thesis arm; the
  ``ctc_pose`` one on the SCARA, which has an orientation row).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

from generator.simulate.scenario import CONTROLLERS, SECTION_KEYS, TRAJECTORIES, scenario_from_data

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "scenarios" / "README.md").read_text()


def documented_keys() -> set[str]:
    """The backticked names in the first cell of every table row."""
    keys = set()
    for line in README.splitlines():
        if line.startswith("| `"):
            keys |= set(re.findall(r"`([^`]+)`", line.split("|")[1]))
    return keys


def accepted_keys() -> set[str]:
    return {f"{section}.{key}" if section else key for section, keys in SECTION_KEYS.items() for key in keys}


def test_every_key_the_reader_accepts_is_documented():
    missing = accepted_keys() - documented_keys()
    assert not missing, f"scenarios/README.md has no row for {sorted(missing)}"


def test_no_row_documents_a_key_the_reader_refuses():
    stale = documented_keys() - accepted_keys()
    assert not stale, f"scenarios/README.md documents keys the reader refuses: {sorted(stale)}"


def _examples(section: str) -> list[dict]:
    """The ``section:`` entries of the README's YAML examples."""
    found = []
    for block in re.findall(r"```yaml\n(.*?)```", README, re.S):
        for chunk in re.split(rf"\n(?={section}:)", "\n" + block):
            data = yaml.safe_load(chunk)
            if isinstance(data, dict) and section in data:
                found.append(data[section])
    return found


def test_an_example_per_trajectory_and_controller_kind():
    assert {t["kind"] for t in _examples("trajectory")} == set(TRAJECTORIES)
    assert {c["kind"] for c in _examples("controller")} == set(CONTROLLERS)
    assert any("goal_q" in t for t in _examples("trajectory"))


BASE = {"name": "readme", "robot": "robots/enp3dof.yaml", "duration": 1.0,
        "controller": {"kind": "pid", "omega": 50},
        "trajectory": {"kind": "free", "start": [0.2, 0.4, 0.7], "goal": [-0.4, -0.1, 1.0], "duration": 0.5,
                       "delta": 0.1}}


@pytest.mark.parametrize("index", range(len(_examples("trajectory"))))
def test_trajectory_examples_load(index):
    example = _examples("trajectory")[index]
    scenario = scenario_from_data({**BASE, "trajectory": example}, "README", ROOT)
    assert scenario.trajectory.kind == example["kind"]


@pytest.mark.parametrize("index", range(len(_examples("controller"))))
def test_controller_examples_load(index):
    example = _examples("controller")[index]
    data = {**BASE, "controller": example}
    if example["kind"] == "cascade":
        data["drive"] = {"mode": "voltage"}
    if example["kind"] == "ctc_pose":
        data["robot"] = "robots/scara.yaml"
        data["trajectory"] = {"kind": "line", "start": [0.5, 0.2, 0.1], "goal": [0.5, 0.2, 0.1], "duration": 0.5,
                              "delta": 0.1}
    assert scenario_from_data(data, "README", ROOT).controller.kind == example["kind"]
