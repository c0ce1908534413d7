"""``python -m generator rt``: the real-time runner and its dashboard, end to end.

The browser tests drive the page in a headless Chromium (Debian's
``chromium`` and ``chromium-driver``, Selenium pointed at
``/usr/bin/chromedriver``: nothing is downloaded) through one scripted
session of the thesis PID scenario, recorded once (module fixture), and
check what it recorded against oracles nobody here wrote into the runner:

* the harness (``sim``'s own binary): a run without changes logs exactly
  its bytes, and the rows before a change equal its rows;
* the PID law by hand: at the sample a Kp change applies, the torque command
  of that joint moves by exactly delta Kp times the joint's error there.

The headless test (no browser) runs 10 s at 1 kHz and reports the measured
jitter and overruns; it asserts the recording, not an overrun count (the
machine is shared).
"""

from __future__ import annotations

import asyncio
import json
import os
import re
import subprocess
import sys
import tempfile
import threading
import time
import urllib.error
import urllib.request
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from generator.api import Robot
from generator.realtime.controls import ControlError, runner_command
from generator.realtime.session import run_headless
from generator.simulate.runner import execute_scenario, read_log
from generator.simulate.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "thesis" / "pid_long_free.yaml"
CHROMIUM = Path("/usr/bin/chromium")
CHROMEDRIVER = Path("/usr/bin/chromedriver")
#: The README's picture: the test writes it there only when asked (ROBOGEN_SCREENSHOT=1), so a test run
#: never changes a tracked file; otherwise into the session's temporary folder.
README_SCREENSHOT = ROOT / "docs" / "rt_dashboard.png"
SCREENSHOT = (README_SCREENSHOT if os.environ.get("ROBOGEN_SCREENSHOT") == "1"
              else Path(tempfile.gettempdir()) / f"robogen-rt-dashboard-{os.getpid()}.png")
DURATION = 5.0  # s of the browser's run at least (the trajectory's 3 s, then holding still)
#: The browser run's --duration: far more than the script needs, so that a slow browser (a loaded CI
#: machine) never sees the run end under it; the script ends it with "finish" once it has run DURATION
#: simulated seconds, and every check uses the length the run had.
RUN_LIMIT = 120.0
LOG_PERIOD = 1e-3  # the scenario's log period (step 0.1 ms, log_every 10)
KP_FACTOR = 0.25  # joint 2's Kp to a quarter (Routh: 3 x 0.25 > 1 at ki = w^3 J, kd = 3 w J, still stable)
#: the goal of the new motion: off the scenario's goal in every axis, so the motion moves every axis
#: however late the click comes (after the scenario's own motion ended, on a loaded machine)
NEW_GOAL = (-0.35, -0.15, 0.95)

pytestmark = pytest.mark.xdist_group("rt_dashboard")


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def _rows(path: Path) -> list[str]:
    return path.read_text().splitlines()


def _events(path: Path) -> list[tuple[float, str, float]]:
    lines = _rows(path)
    assert lines[0] == "t,name,value"
    return [(float(t), name, float(v)) for t, name, v in (line.split(",") for line in lines[1:])]


@pytest.fixture(scope="module")
def scenario():
    return load_scenario(SCENARIO)


@pytest.fixture(scope="module")
def reference(scenario, tmp_path_factory) -> Path:
    """The harness' log (``sim``'s binary) of the browser run's length, no changes."""
    folder = tmp_path_factory.mktemp("rt_reference")
    execute_scenario(replace(scenario, duration=DURATION), folder)
    return folder / "log.csv"


class _Server:
    """``python -m generator rt`` in a child process; its first line names the URL."""

    def __init__(self, *arguments: str):
        self.process = subprocess.Popen([sys.executable, "-m", "generator", "rt", str(SCENARIO), "--port", "0",
                                         *arguments], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                        env=_env(), cwd=ROOT)
        self.lines: list[str] = []
        self.url = ""
        ready = threading.Event()

        def read() -> None:
            assert self.process.stdout is not None
            for line in self.process.stdout:
                self.lines.append(line)
                match = re.search(r"dashboard at (\S+)", line)
                if match:
                    self.url = match.group(1)
                    ready.set()
            ready.set()

        threading.Thread(target=read, daemon=True).start()
        if not ready.wait(120) or not self.url:
            self.stop()
            raise AssertionError(f"rt did not start: {self.lines} {self.process.stderr.read()}")

    def stop(self) -> str:
        if self.process.poll() is None:
            self.process.terminate()
        try:
            _, err = self.process.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            self.process.kill()
            _, err = self.process.communicate()
        return err


def _driver():
    if not CHROMIUM.is_file() or not CHROMEDRIVER.is_file():
        pytest.skip(f"headless browser tests need {CHROMIUM} and {CHROMEDRIVER} "
                    "(apt-get install chromium chromium-driver)")
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        pytest.skip("headless browser tests need selenium (pip install selenium==4.40.0)")
    options = webdriver.ChromeOptions()
    options.binary_location = str(CHROMIUM)
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                 "--window-size=1200,1000"):
        options.add_argument(flag)
    return webdriver.Chrome(service=Service(executable_path=str(CHROMEDRIVER)), options=options)


def _wait(driver, script: str, timeout: float = 20.0) -> Any:
    """Poll a JavaScript expression until it is truthy; its value."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = driver.execute_script("return " + script)
        if value:
            return value
        time.sleep(0.02)
    shown = driver.execute_script("return document.querySelector('#messages').innerText")
    raise AssertionError(f"timed out waiting for {script}; the page's messages: {shown!r}")


@pytest.fixture(scope="module")
def dashboard(tmp_path_factory, scenario) -> dict[str, Any]:
    """One scripted session in the browser; what the page and the recording showed."""
    driver = _driver()
    out = tmp_path_factory.mktemp("rt_dashboard") / "run"
    server = _Server("--out", str(out), "--duration", str(RUN_LIMIT))
    facts: dict[str, Any] = {"out": out}
    try:
        # on localhost, a request naming another host (DNS rebinding) is refused
        request = urllib.request.Request(server.url + "api/config", headers={"Host": "attacker.example"})
        try:
            urllib.request.urlopen(request, timeout=10)
            facts["foreign_host"] = 200
        except urllib.error.HTTPError as exc:
            facts["foreign_host"] = exc.code
        driver.get(server.url)
        _wait(driver, "window.rtState.config !== null")
        kp2 = float(scenario.controller.kp[1])
        facts["kp2_old"] = kp2
        # a bad value is refused with a message and never applied (by the server: before the start too)
        field = driver.find_element("id", "ctl-kp2")
        for bad in ("-5", "abc"):
            field.clear()
            field.send_keys(bad)
            driver.find_element("id", "apply-kp2").click()
        _wait(driver, "document.querySelectorAll('#messages li.error').length >= 2")
        facts["errors"] = [e.text for e in driver.find_elements("css selector", "#messages li.error")]
        field.clear()
        field.send_keys(repr(KP_FACTOR * kp2))
        driver.find_element("id", "start").click()
        _wait(driver, "window.rtState.samples >= 40")  # 0.2 s of samples at 200 Hz
        driver.find_element("id", "apply-kp2").click()  # the good change
        _wait(driver, "document.querySelector('#events').textContent.includes('kp2')")
        time.sleep(0.3)
        for axis, value in zip("xyz", NEW_GOAL):
            driver.find_element("id", f"goal-{axis}").clear()
            driver.find_element("id", f"goal-{axis}").send_keys(repr(value))
        driver.find_element("id", "goal-duration").clear()
        driver.find_element("id", "goal-duration").send_keys("1")
        driver.find_element("id", "goal").click()  # a new motion to NEW_GOAL, in 1 s
        _wait(driver, "document.querySelector('#events').textContent.includes('goal_duration')")
        driver.find_element("id", "pulse-torque").clear()
        driver.find_element("id", "pulse-torque").send_keys("2")
        driver.find_element("id", "pulse-duration").clear()
        driver.find_element("id", "pulse-duration").send_keys("0.05")
        driver.find_element("id", "pulse").click()
        _wait(driver, "document.querySelector('#events').textContent.includes('pulse1')")
        facts["refresh_hz"] = driver.execute_script("return window.rtState.refreshHz")
        facts["draws"] = driver.execute_script("return window.rtState.draws")
        facts["draw_ms"] = driver.execute_script("return window.rtState.drawMs / window.rtState.draws")
        driver.find_element("id", "apply-payload").click()  # 0.5 kg, then on
        driver.find_element("id", "payload").click()
        _wait(driver, "document.querySelector('#events').textContent.includes('payload_on')")
        driver.find_element("id", "stop").click()
        _wait(driver, "document.querySelector('#events').textContent.includes('stop')")
        time.sleep(0.1)
        SCREENSHOT.parent.mkdir(exist_ok=True)
        driver.save_screenshot(str(SCREENSHOT))
        facts["arm"] = driver.execute_script(
            "const s = window.rtState; return {tip: s.armTip, q: s.armQ, t: s.arm.t, draws: s.armDraws,"
            " last: s.rows[s.rows.length - 1], azimuth: s.view.azimuth}")
        from selenium.webdriver.common.action_chains import ActionChains
        ActionChains(driver).drag_and_drop_by_offset(driver.find_element("id", "arm"), 60, 0).perform()
        facts["arm_turned"] = driver.execute_script("return window.rtState.view.azimuth")
        paused_t = driver.execute_script("return window.rtState.lastT")
        time.sleep(0.4)
        facts["paused_progress"] = driver.execute_script("return window.rtState.lastT") - paused_t
        facts["state_text"] = driver.find_element("id", "state").text
        driver.find_element("id", "start").click()
        _wait(driver, f"window.rtState.lastT >= {DURATION}", timeout=60)
        driver.find_element("id", "finish").click()
        _wait(driver, "window.rtState.saved !== null", timeout=30)
        facts["samples"] = driver.execute_script("return window.rtState.samples")
        facts["page_stats"] = {k: driver.find_element("id", k).text for k in ("lat-p99", "lat-max", "overruns")}
    finally:
        driver.quit()
        facts["stderr"] = server.stop()
    return facts


# ------------------------------------------------------------ browser tests

def test_plot_receives_data(dashboard):
    print(f"\nrt dashboard: {dashboard['samples']} samples plotted, redrawn at {dashboard['refresh_hz']:.1f} Hz "
          f"({dashboard['draw_ms']:.1f} ms a redraw); "
          f"page: jitter p99 {dashboard['page_stats']['lat-p99']} us, max {dashboard['page_stats']['lat-max']} us, "
          f"overruns {dashboard['page_stats']['overruns']}")
    assert dashboard["samples"] >= 0.9 * DURATION / 1e-3 / 5  # 1 in 5 controller samples is plotted
    assert dashboard["refresh_hz"] >= 20.0, dashboard["refresh_hz"]
    assert dashboard["draws"] > 20


def test_arm_view_draws_the_tool_at_the_last_sample(dashboard, scenario):
    """The 3-D view's last drawn tool point is the native position(q) (the generated C kernel,
    through the API, with the plant's parameters) of the last sample's q, to 1e-9 m."""
    arm, n = dashboard["arm"], scenario.robot.dof
    assert arm["draws"] > 10
    assert arm["t"] == arm["last"][0] and arm["q"] == arm["last"][1 + n:1 + 2 * n]
    robot = Robot.load(ROOT / "robots" / f"{scenario.robot.name}.yaml")
    expected = robot.position(np.asarray(arm["q"]), p=np.asarray(scenario.plant_parameters))
    assert np.max(np.abs(np.asarray(arm["tip"]) - expected)) <= 1e-9
    assert abs(dashboard["arm_turned"] - arm["azimuth"] - 0.6) < 0.05  # dragged 60 px: 0.6 rad


def test_kp_change_recorded_at_its_sample_and_changes_the_response(dashboard, reference):
    out = dashboard["out"]
    events = _events(out / "events.csv")
    kp = [e for e in events if e[1] == "kp2"]
    assert len(kp) == 1 and kp[0][2] == pytest.approx(KP_FACTOR * dashboard["kp2_old"], rel=1e-15)
    t_kp = kp[0][0]
    assert 0.0 < t_kp < DURATION and abs(t_kp / 1e-3 - round(t_kp / 1e-3)) < 1e-6  # a controller sample
    ours, theirs = _rows(out / "log.csv"), _rows(reference)
    k = round(t_kp / LOG_PERIOD) + 1  # the row of t_kp (after the header)
    assert ours[:k] == theirs[:k]  # nothing changed before the change
    header = ours[0].split(",")
    row, ref = (np.array(x[k].split(","), dtype=float) for x in (ours, theirs))
    assert row[0] == pytest.approx(t_kp, abs=1e-12)
    # the PID's proportional term by hand: u2 moves by (Kp_new - Kp_old) * (qd2 - q2) at that sample
    qd2, q2, u2, u2_ref = row[header.index("qd2")], row[header.index("q2")], row[header.index("u2")], \
        ref[header.index("u2")]
    e2, du, dkp = qd2 - q2, u2 - u2_ref, (KP_FACTOR - 1.0) * dashboard["kp2_old"]
    # the log holds these columns to 12 significant digits: the check's tolerance is their rounding (the
    # change may come late in the motion, where the tracking error is small, as the browser's click lands)
    rounding = 1e-11 * (abs(dkp) * (abs(qd2) + abs(q2)) + abs(u2) + abs(u2_ref))
    assert abs(dkp * e2) > 100.0 * rounding, (t_kp, e2)  # a tracking error the log resolves
    assert du == pytest.approx(dkp * e2, rel=1e-9, abs=rounding)
    # the closed loop, until the next change (the goal): joint 2's own loop changed, so its motion
    # leaves the reference's, and the other joints follow only through the coupling
    t_goal = next(e[0] for e in events if e[1] == "goal_x")
    a, b = read_log(out / "log.csv"), read_log(reference)
    m = min(a["t"].size, b["t"].size)
    window = (a["t"][:m] > t_kp) & (a["t"][:m] < t_goal)
    moved = [float(np.max(np.abs(a[f"q{j}"][:m] - b[f"q{j}"][:m])[window])) for j in (1, 2, 3)]
    assert moved[1] > 1e-6 and moved[1] > 10.0 * max(moved[0], moved[2]), moved


def test_pulse_is_an_event(dashboard):
    events = _events(dashboard["out"] / "events.csv")
    pulse = [e for e in events if e[1].startswith("pulse1")]
    assert [e[1] for e in pulse] == ["pulse1", "pulse1_duration"]
    assert pulse[0][0] == pulse[1][0] and pulse[0][2] == 2.0 and pulse[1][2] == 0.05
    assert pulse[0][0] > next(e[0] for e in events if e[1] == "kp2")


def test_goal_starts_a_new_motion(dashboard):
    events = _events(dashboard["out"] / "events.csv")
    goal = {e[1]: e for e in events if e[1].startswith("goal_")}
    assert sorted(goal) == ["goal_duration", "goal_x", "goal_y", "goal_z"]
    assert [goal[f"goal_{axis}"][2] for axis in "xyz"] == list(NEW_GOAL)
    t_goal = goal["goal_x"][0]
    assert all(e[0] == t_goal for e in goal.values()) and goal["goal_duration"][2] == 1.0
    log = read_log(dashboard["out"] / "log.csv")
    assert t_goal + 1.0 < log["t"][-1], "the goal came too late to finish within the run"
    before = log["t"] < t_goal
    assert np.all(log["traj_status"] == 0)
    # the motion ends on the goal, one second after it was asked for, and holds it
    end = log["t"] >= t_goal + 1.0 + 1e-9
    for axis, value in zip("xyz", NEW_GOAL):
        assert np.allclose(log[f"rd{axis}"][end], value, atol=1e-9)
        assert not np.allclose(log[f"rd{axis}"][~before & ~end], value, atol=1e-6)


def test_stop_pauses_and_the_log_is_complete(dashboard, scenario):
    out = dashboard["out"]
    assert dashboard["paused_progress"] == 0.0 and dashboard["state_text"] == "paused"
    names = [e[1] for e in _events(out / "events.csv")]
    assert names[0] == "start" and "stop" in names and names.count("start") == 2
    log = read_log(out / "log.csv")
    summary = json.loads((out / "summary.json").read_text())
    length = summary["simulated_s"]
    assert DURATION <= length < RUN_LIMIT and log["t"][-1] == pytest.approx(length, abs=1e-12)
    n = round(length / LOG_PERIOD) + 1
    assert log["t"].size == n
    np.testing.assert_allclose(log["t"], np.arange(n) * LOG_PERIOD, rtol=0, atol=1e-9)
    assert all(np.isfinite(v).all() for v in log.values())
    assert summary["completed"] and summary["realtime"]["ended"] == "user"
    assert summary["realtime"]["samples"] == pytest.approx(length / 1e-3, abs=2)
    assert json.loads((out / "MANIFEST.json").read_text())["robogen"] == "rt result"


def test_payload_on_is_an_event(dashboard):
    events = _events(dashboard["out"] / "events.csv")
    payload = [(e[1], e[2]) for e in events if e[1].startswith("payload")]
    assert payload == [("payload", 0.5), ("payload_on", 1.0)]


def test_localhost_refuses_a_foreign_host(dashboard):
    assert dashboard["foreign_host"] == 403


def test_bad_kp_is_refused_with_a_message(dashboard):
    errors = dashboard["errors"]
    assert any("kp2" in e and "outside" in e for e in errors), errors  # -5
    assert any("kp2" in e and "not a number" in e for e in errors), errors  # abc
    values = [e[2] for e in _events(dashboard["out"] / "events.csv") if e[1] == "kp2"]
    assert values == [KP_FACTOR * dashboard["kp2_old"]]


def test_screenshot_written(dashboard):
    data = SCREENSHOT.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000


# -------------------------------------------------------- no browser needed

def test_headless_10s_at_1khz_is_complete_and_equals_the_harness(scenario, tmp_path):
    session = asyncio.run(run_headless(scenario, tmp_path / "rt", 10.0))
    r = session.summary["realtime"]
    print(f"\nrt 10 s at 1 kHz (scheduler {r['scheduler']}): {r['samples']} samples, {r['overruns']} overruns, "
          f"wake-up jitter p99 {r['latency_p99_us']:.1f} us, max {r['latency_max_us']:.1f} us; turnaround "
          f"mean {r['turnaround_mean_us']:.1f} us, p99 {r['turnaround_p99_us']:.1f} us, max "
          f"{r['turnaround_max_us']:.1f} us; controller step mean {r['ctrl_mean_us']:.1f} us, max "
          f"{r['ctrl_max_us']:.1f} us")
    assert r["samples"] == 10001 and r["ended"] == "duration" and r["overruns"] >= 0
    assert r["latency_max_us"] >= r["latency_p99_us"] >= 0.0
    ref = tmp_path / "sim"
    ref.mkdir()
    execute_scenario(replace(scenario, duration=10.0), ref)
    assert (tmp_path / "rt" / "log.csv").read_bytes() == (ref / "log.csv").read_bytes()
    assert _events(tmp_path / "rt" / "events.csv") == [(0.0, "start", 1.0)]


def test_controls_are_validated_server_side(scenario):
    kp2 = {"cmd": "set", "name": "kp2"}
    ready = {"saturation": 0, "goal": 1}
    assert runner_command({**kp2, "value": "12.5"}, scenario, ready) == "set kp2 12.5"
    goal = {"cmd": "goal", "x": "0.1", "y": -0.2, "z": 0.5, "duration": "1"}
    assert runner_command(goal, scenario, ready) == "goal 0.1 -0.2 0.5 1.0"
    for bad in ({**kp2, "value": "nan"}, {**kp2, "value": "1e400"}, {**kp2, "value": True},
                {**kp2, "value": -1}, {"cmd": "set", "name": "dt", "value": 1}, {"cmd": "set", "name": "q1", "value": 0},
                {"cmd": "pulse", "joint": 4, "torque": 1, "duration": 0.1},
                {"cmd": "pulse", "joint": 1.5, "torque": 1, "duration": 0.1},
                {"cmd": "pulse", "joint": 1, "torque": 1, "duration": 0},
                {"cmd": "saturation", "on": True}, {"cmd": "payload", "on": "yes"}, {"cmd": "rm"}, ["start"],
                {**goal, "x": 11}, {**goal, "duration": 0}, {**goal, "z": None}):
        with pytest.raises(ControlError):
            runner_command(bad, scenario, ready)
    with pytest.raises(ControlError):
        runner_command(goal, scenario, {"goal": 0})
    with pytest.raises(ControlError, match="blend"):
        runner_command({**goal, "duration": 0.5}, scenario, ready)


def test_non_loopback_host_needs_the_token(tmp_path):
    server = _Server("--host", "127.0.0.2", "--out", str(tmp_path / "run"), "--duration", "0.5")
    try:
        token = re.search(r"token=([\w-]+)", server.url).group(1)
        base = server.url.split("?")[0]
        with urllib.request.urlopen(f"{base}?token={token}", timeout=10) as reply:
            assert reply.status == 200 and b"robogen rt" in reply.read()
        for url in (base, f"{base}?token=wrong", f"{base}ws", f"{base}api/config?token={token[:-1]}"):
            with pytest.raises(urllib.error.HTTPError) as refused:
                urllib.request.urlopen(url, timeout=10)
            assert refused.value.code == 403
    finally:
        server.stop()
    assert not (tmp_path / "run").exists()  # never started: nothing recorded, no staging left
    assert not list(tmp_path.glob(".run*"))


def test_saturation_off_and_on_apply_at_their_samples(tmp_path):
    scenario = load_scenario(ROOT / "scenarios" / "thesis" / "pid_long_free_fast_saturated.yaml")
    u_max = np.array(scenario.controller.u_max)
    asyncio.run(run_headless(scenario, tmp_path / "rt", 1.0, [(0.3, "saturation off"), (0.6, "saturation on")]))
    events = [e for e in _events(tmp_path / "rt" / "events.csv") if e[1] == "saturation"]
    assert [e[2] for e in events] == [0.0, 1.0]
    (t_off, _, _), (t_on, _, _) = events
    log = read_log(tmp_path / "rt" / "log.csv")
    u = np.stack([log[f"u{i}"] for i in (1, 2, 3)], axis=1)
    off = (log["t"] >= t_off - 1e-9) & (log["t"] < t_on - 1e-9)
    assert np.all(np.abs(u[~off]) <= u_max * (1 + 1e-11))  # the limit held whenever it was on
    assert np.max(np.abs(u[off]) / u_max) > 1.05  # and the command went past it while off
    assert log["t"].size == 1001
