"""``sim --jobs N``: scenarios run in N processes give the same logs,
summaries and report order as one after the other, and a bad file among
them is still one line naming it, before anything runs."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
THESIS = ROOT / "scenarios" / "thesis"
NAMES = ("pd_long_free", "pid_long_free", "ctc_long_free")
TIMES = ("wall_s", "cpu_s", "steps_per_second")


def sim(out: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "generator", "sim", *args, "--out", str(out), "--no-plots"],
                          capture_output=True, text=True, cwd=ROOT, timeout=600)


def test_parallel_runs_equal_serial_ones(tmp_path):
    paths = [str(THESIS / f"{name}.yaml") for name in NAMES]
    serial, parallel = sim(tmp_path / "serial", *paths), sim(tmp_path / "parallel", *paths, "--jobs", "2")
    assert serial.returncode == 0 and parallel.returncode == 0, (serial.stderr, parallel.stderr)

    def steps(text: str) -> list[str]:  # the report lines without their timings
        return [line.split(" in ")[0] for line in text.splitlines()]

    assert steps(parallel.stdout) == steps(serial.stdout)
    assert [line for line in parallel.stdout.splitlines() if line.startswith("[")] == [
        f"[{k}/3] {name} ..." for k, name in enumerate(NAMES, start=1)]
    for name in NAMES:
        a, b = tmp_path / "serial" / name, tmp_path / "parallel" / name
        assert (a / "log.csv").read_bytes() == (b / "log.csv").read_bytes()
        sa, sb = (json.loads((f / "summary.json").read_text()) for f in (a, b))
        assert {k: v for k, v in sa.items() if k not in TIMES} == {k: v for k, v in sb.items() if k not in TIMES}


def test_a_bad_file_is_one_line_before_anything_runs(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text((THESIS / "pid_long_free.yaml").read_text().replace("duration: 3.5", "duration: -1")
                   .replace("../../robots/", str(ROOT / "robots") + "/"))
    done = sim(tmp_path / "out", str(THESIS / "pd_long_free.yaml"), str(bad), "--jobs", "2")
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and str(bad) in done.stderr and "duration" in done.stderr, done.stderr
    assert not (tmp_path / "out").exists()
