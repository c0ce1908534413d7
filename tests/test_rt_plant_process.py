"""``rt --plant-process``: the plant in its own process over POSIX shared memory.

The oracle is the single-process runner (whose recording another test holds
equal to the harness' own, ``tests/test_rt_dashboard.py``): the same
scenario run with the plant in a separate process must record the same
``log.csv`` to the byte. Three scenarios cover the exchanged values: the
thesis PID run (torque drive), a payload change of the plant's parameters
(pid_payload at 1 s) and the cascade controller behind the event-stepped PWM
bridge with a supply perturbation (its sub-intervals and voltages cross the
segment). Then the failures: when the plant process dies the controller ends
the run with a message naming it, and when the controller dies the plant
process stops by itself; no run leaves its segment's name behind.
"""

from __future__ import annotations

import asyncio
import json
import os
import signal
import time
from dataclasses import replace
from pathlib import Path

import pytest

from generator.realtime.session import Session, run_headless
from generator.simulate.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
THESIS = ROOT / "scenarios" / "thesis"
SHM = Path("/dev/shm")

pytestmark = [pytest.mark.xdist_group("rt_dashboard"),
              pytest.mark.skipif(not SHM.is_dir(), reason="no /dev/shm (POSIX shared memory) here")]


def _children(pid: int) -> list[int]:
    found = []
    for task in Path(f"/proc/{pid}/task").iterdir():
        text = (task / "children").read_text().split()
        found += [int(p) for p in text]
    return found


def _gone(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except FileNotFoundError:
        return True
    return state in ("Z", "X")


@pytest.mark.parametrize("name, duration", [("pid_long_free", 1.5), ("pid_payload", 1.1),
                                            ("cascade_voltage_pulse", 1.55)])
def test_plant_process_records_the_same_bytes(tmp_path, name, duration):
    scenario = load_scenario(THESIS / f"{name}.yaml")
    inline = asyncio.run(run_headless(scenario, tmp_path / "inline", duration))
    process = asyncio.run(run_headless(scenario, tmp_path / "process", duration, plant_process=True))
    a = (tmp_path / "inline" / "log.csv").read_bytes()
    b = (tmp_path / "process" / "log.csv").read_bytes()
    assert len(a.splitlines()) > 1000
    assert a == b
    r = process.summary["realtime"]
    assert inline.summary["realtime"]["plant"] == "inline" and r["plant"] == "process"
    per = round(r["period_s"] / scenario.step)
    assert r["plant_exchanges"] == 2 * per  # outputs and advance, each base step of a sample
    assert 0.0 < r["plant_rtt_mean_us"] <= r["plant_rtt_max_us"]
    print(f"\n{name}: plant round trips per sample mean {r['plant_rtt_mean_us']:.1f} us, "
          f"p99 {r['plant_rtt_p99_us']:.1f} us, max {r['plant_rtt_max_us']:.1f} us "
          f"({r['plant_exchanges']} exchanges); turnaround mean {r['turnaround_mean_us']:.1f} us, "
          f"overruns {r['overruns']} of {r['samples']}")


async def _started(tmp_path: Path) -> tuple[Session, int, int]:
    scenario = replace(load_scenario(THESIS / "pid_long_free.yaml"), duration=60.0)
    session = Session(scenario, tmp_path / "out", plant_process=True)
    await session.open()
    await session.send("start")
    await asyncio.sleep(0.3)
    runner = session._process.pid
    plants = _children(runner)
    assert len(plants) == 1
    leftover = [p.name for p in SHM.iterdir() if p.name.startswith(f"robogen-rt-{runner}-")]
    assert leftover == []  # unlinked once both had mapped it
    return session, runner, plants[0]


def test_the_controller_stops_when_the_plant_process_dies(tmp_path):
    async def main() -> Session:
        session, _, plant = await _started(tmp_path)
        os.kill(plant, signal.SIGKILL)
        await asyncio.wait_for(session.done.wait(), 10.0)
        return session

    session = asyncio.run(main())
    assert session.summary is not None  # the rows so far are recorded
    text = json.dumps(session.summary)
    assert "the plant process died (signal 9)" in text
    assert session.summary["realtime"]["ended"] == "error"


def test_the_plant_process_stops_when_the_controller_dies(tmp_path):
    async def main() -> int:
        session, runner, plant = await _started(tmp_path)
        os.kill(runner, signal.SIGKILL)
        await asyncio.wait_for(session.done.wait(), 10.0)
        return plant

    plant = asyncio.run(main())
    deadline = time.monotonic() + 5.0
    while not _gone(plant) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert _gone(plant)
