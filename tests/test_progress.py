"""The progress display (generator/progress.py): drawn on stderr only, only
on a terminal (or when forced), silenced by ``--quiet``; stdout and every
written file are the same with and without it."""

from __future__ import annotations

import os
import pty
import select
import subprocess
import sys
from pathlib import Path

import pytest

from generator import progress
from generator.cli import main

ROOT = Path(__file__).resolve().parents[1]
PLANAR = str(ROOT / "robots" / "planar2r.yaml")


@pytest.fixture(autouse=True)
def _loud(monkeypatch):
    monkeypatch.delenv(progress.FORCE_ENV, raising=False)
    progress.set_quiet(False)
    yield
    progress.set_quiet(False)


def test_off_without_a_terminal_is_the_iterable_itself(capsys):
    items = [1, 2, 3]
    assert progress.track(items, "x") is items
    with progress.stages(("a", "b"), "r") as step:
        step("a")
        step("b")
    progress.say("line")
    assert capsys.readouterr() == ("line\n", "")


def test_forced_display_draws_on_stderr_only(capsys, monkeypatch):
    monkeypatch.setenv(progress.FORCE_ENV, "1")
    assert list(progress.track(range(3), "counting", unit="thing")) == [0, 1, 2]
    out, err = capsys.readouterr()
    assert out == ""
    assert "counting" in err and "/3" in err


def test_quiet_wins_over_the_forced_display(capsys, monkeypatch):
    monkeypatch.setenv(progress.FORCE_ENV, "1")
    progress.set_quiet(True)
    items = [1, 2]
    assert progress.track(items, "x") is items
    assert not progress.enabled()
    monkeypatch.setenv(progress.FORCE_ENV, "0")
    progress.set_quiet(False)
    assert not progress.enabled()


def _files(folder: Path) -> dict[str, bytes]:
    return {p.relative_to(folder).as_posix(): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def test_regenerate_is_byte_identical_with_and_without_progress(tmp_path, capsys, monkeypatch):
    """regenerate of planar2r (its stages shown here: the threshold is
    lowered) into two folders, display off and forced on: the same stdout
    and the same bytes in every file; the stages only on stderr; with
    ``--quiet`` no bar at all."""
    monkeypatch.setattr(progress, "REGENERATE_MIN_DOF", 1)
    runs = {}
    for mode, extra in (("0", []), ("1", []), ("quiet", ["--quiet"])):
        monkeypatch.setenv(progress.FORCE_ENV, "0" if mode == "0" else "1")
        out = tmp_path / mode
        assert main([*extra, "regenerate", PLANAR, "--out", str(out)]) == 0
        text, err = capsys.readouterr()
        runs[mode] = (text.replace(str(out), "OUT"), err, _files(out))
    plain, shown, quiet = runs["0"], runs["1"], runs["quiet"]
    assert plain[0] == shown[0] == quiet[0] and "planar2r: 24 files" in plain[0]
    assert plain[2] == shown[2] == quiet[2] and len(plain[2]) >= 24
    assert plain[1] == "" and quiet[1] == ""
    for stage in ("derive", "check", "render", "write"):
        assert f"planar2r: {stage}" in shown[1], shown[1]


def test_quiet_after_the_verb_is_accepted(capsys, monkeypatch):
    monkeypatch.setenv(progress.FORCE_ENV, "1")
    assert main(["describe", PLANAR, "--json", "--quiet"]) == 0
    assert not progress.enabled()
    assert '"name": "planar2r"' in capsys.readouterr().out


_SNIPPET = ("import sys; from generator import progress; "
            "[None for _ in progress.track(range(4), 'pty-check')]; print('done')")


def _in_pty(stdout_to_pipe: bool) -> tuple[bytes, bytes]:
    """Run the snippet with stderr (and stdout unless ``stdout_to_pipe``)
    on a pseudo-terminal; what the terminal and the pipe received."""
    master, slave = pty.openpty()
    env = {k: v for k, v in os.environ.items() if k != progress.FORCE_ENV}
    env["PYTHONPATH"] = str(ROOT)
    proc = subprocess.Popen([sys.executable, "-c", _SNIPPET], stdin=slave, stderr=slave,
                            stdout=subprocess.PIPE if stdout_to_pipe else slave, env=env, cwd=ROOT)
    os.close(slave)
    seen = b""
    while True:
        ready, _, _ = select.select([master], [], [], 10)
        if not ready:
            break
        try:
            chunk = os.read(master, 4096)
        except OSError:  # the child closed the terminal
            break
        if not chunk:
            break
        seen += chunk
    piped = proc.stdout.read() if proc.stdout is not None else b""
    assert proc.wait(timeout=20) == 0
    os.close(master)
    return seen, piped


def test_a_real_terminal_shows_progress_and_a_pipe_on_stdout_silences_it():
    seen, _ = _in_pty(stdout_to_pipe=False)
    assert b"pty-check" in seen and b"done" in seen
    seen, piped = _in_pty(stdout_to_pipe=True)
    assert b"pty-check" not in seen and piped == b"done\n"
