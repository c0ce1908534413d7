"""The run's figures (generator/simulate/plots.py): drawn in two processes,
they are the bytes one process draws; a forked process that fails leaves
its figures to this one."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from generator.simulate import plots
from generator.simulate.plan import RunInfo

INFO = RunInfo(name="probe", title="probe", figure="Fig. 0", robot="enp3dof", dof=3, controller="pid", step=1e-4,
               max_tracking_error=0.5, gains=None, payload_events=((0.5, 0.3),))


def _log(estimates: bool) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(7)
    t = np.linspace(0.0, 1.0, 400)
    log = {"t": t, "w": 0.03 + 0.001 * np.sin(t)}
    for i in range(1, 4):
        log[f"q{i}"] = np.sin(t + i)
        log[f"qd{i}"] = np.sin(t + i) + 1e-4 * rng.standard_normal(t.size)
        log[f"u{i}"] = np.cos(t * i)
        log[f"i{i}"] = 0.3 * np.cos(t * i)
    for axis in "xyz":
        log[f"r{axis}"] = np.cos(t) if axis == "x" else t
        log[f"rd{axis}"] = log[f"r{axis}"] + 1e-3
    if estimates:
        log["theta1"] = 0.3 * (1 - np.exp(-5 * t))
    return log


@pytest.mark.parametrize("estimates", [False, True])
def test_two_processes_draw_the_bytes_of_one(tmp_path, estimates):
    log = _log(estimates)
    (tmp_path / "one").mkdir()
    (tmp_path / "two").mkdir()
    one = plots.write_figures(INFO, log, tmp_path / "one", fork=False)
    two = plots.write_figures(INFO, log, tmp_path / "two", fork=True)
    assert one == two == ["joints.png", "errors.png", "control.png", "path.png", "manipulability.png"] + (
        ["estimates.png"] if estimates else [])
    for name in one:
        assert (tmp_path / "one" / name).read_bytes() == (tmp_path / "two" / name).read_bytes(), name
    assert sorted(p.name for p in (tmp_path / "two").iterdir()) == sorted(one)


def test_a_failing_drawing_process_leaves_its_figures_to_this_one(tmp_path, monkeypatch):
    parent, real = os.getpid(), plots._write

    def fails_in_the_child(figures, *args):
        if os.getpid() != parent:
            raise RuntimeError("the child's drawing failed")
        real(figures, *args)

    monkeypatch.setattr(plots, "_write", fails_in_the_child)
    names = plots.write_figures(INFO, _log(False), tmp_path, fork=True)
    assert sorted(p.name for p in Path(tmp_path).iterdir()) == sorted(names)
    assert all((tmp_path / name).stat().st_size > 1000 for name in names)
