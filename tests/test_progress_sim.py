"""``sim`` of several scenarios (what ``make sim`` runs) with the progress
display forced on and off: the same stdout (but the measured times), the
same logs and summaries (but their timings); the bar only on stderr."""

from __future__ import annotations

import json
import re
from pathlib import Path

from generator import progress
from generator.cli import main

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = [str(ROOT / "scenarios" / "adaptive" / name) for name in ("pid_payload_free.yaml", "ctc_payload_free.yaml")]
#: measured, not computed: they differ from run to run
TIMINGS = ("wall_s", "cpu_s", "steps_per_second")


def _untimed(text: str) -> str:
    return re.sub(r"simulated in [0-9.]+ s, [0-9.e+]+ steps/s", "simulated in T", text)


def test_sim_output_is_the_same_with_and_without_progress(tmp_path, capsys, monkeypatch):
    runs = {}
    for mode in ("0", "1"):
        monkeypatch.setenv(progress.FORCE_ENV, mode)
        out = tmp_path / mode
        assert main(["sim", *SCENARIOS, "--out", str(out), "--no-plots"]) == 0
        text, err = capsys.readouterr()
        files = {}
        for path in sorted(out.rglob("*")):
            if path.name == "summary.json":
                files[path.relative_to(out).as_posix()] = {k: v for k, v in json.loads(path.read_text()).items()
                                                           if k not in TIMINGS}
            elif path.is_file() and path.name != "MANIFEST.json":
                files[path.relative_to(out).as_posix()] = path.read_bytes()
        runs[mode] = (_untimed(text.replace(str(out), "OUT")), err, files)
    plain, shown = runs["0"], runs["1"]
    assert plain[0] == shown[0] and plain[0].count("completed") == 2
    assert plain[2] == shown[2] and any(k.endswith("log.csv") for k in plain[2])
    assert "sim:" not in plain[1] and "scenario" not in plain[1]
    assert "sim:" in shown[1] and "/2" in shown[1]
