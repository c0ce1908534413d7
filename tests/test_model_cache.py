"""The content-addressed model cache and the compiled ``eval``
(generator/native/): a user's robot, not in generated/, is built once and
then evaluated in C; ``sim`` of it rebuilds nothing; robots of one name do
not share a model or a binary; concurrent cold runs all succeed.

The user robot is robots/planar2r.yaml with a changed mass default (it
derives in seconds), written in the test's temporary folder.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import uuid
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from generator.cli import main
from generator.derive.model import NumericModel, derive_model
from generator.derive.quantities import QUANTITIES
from generator.describe.loader import load_description
from generator.describe.reader import MAX_FILE_BYTES
from generator.native import models
from generator.native.binding import NativeModel
from generator.native.states import MAX_STATES_BYTES
from generator.simulate.runner import build_harness


#: one worker runs this module: its module fixture asserts that it is the one
#: building the kernels into the run's shared cache (tests/conftest.py)
pytestmark = pytest.mark.xdist_group("model-cache")

ROOT = Path(__file__).resolve().parents[1]
PLANAR = ROOT / "robots" / "planar2r.yaml"
ENP = ROOT / "robots" / "enp3dof.yaml"
RTOL = 1e-12


def user_robot(folder: Path, m2: float = 1.25, tag: str = "") -> Path:
    """A copy of planar2r with link 2's mass default changed (same name)."""
    folder.mkdir(parents=True, exist_ok=True)
    text = PLANAR.read_text().replace("m2: {value: 1.0, unit: kg}", f"m2: {{value: {m2}, unit: kg}}")
    assert f"value: {m2}," in text
    path = folder / "myarm.yaml"
    path.write_text(f"# {tag}\n{text}" if tag else text)
    return path


def scenario(folder: Path, robot: Path) -> Path:
    path = folder / "hold.yaml"
    path.write_text(f"name: hold\nrobot: {robot}\n"
                    "trajectory: {kind: free, start: [1.2, 0.5, 0.0], goal: [1.2, 0.5, 0.0], duration: 0.2, "
                    "delta: 0.04}\ncontroller: {kind: pd}\nduration: 0.2\n")
    return path


def run_cli(*args: str, cache: Path | str) -> subprocess.CompletedProcess:
    env = dict(os.environ, ROBOGEN_CACHE=str(cache))
    return subprocess.run([sys.executable, "-m", "generator", *args], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=900)


def close(ours, reference, what: str) -> None:
    ours, reference = np.asarray(ours, float), np.asarray(reference, float)
    assert ours.shape == reference.shape, (what, ours.shape, reference.shape)
    scale = max(1.0, float(np.max(np.abs(reference))))
    error = float(np.max(np.abs(ours - reference)))
    assert error <= RTOL * scale, f"{what}: error {error:.3e} (scale {scale:.3e})"


def entry_files(root: Path) -> dict[Path, int]:
    """Every file under a cache root, with its mtime (ns)."""
    return {p: p.stat().st_mtime_ns for p in root.rglob("*") if p.is_file()}


@pytest.fixture(scope="module")
def arm(tmp_path_factory):
    """(description, numeric reference, compiled model) of the user robot,
    its kernels built into the session cache."""
    path = user_robot(tmp_path_factory.mktemp("arm"))
    desc = load_description(path)
    source = models.kernel_source(desc)
    assert "built now" in source.origin and source.folder.name == "planar2r.kernels"
    return desc, NumericModel(derive_model(desc)), NativeModel(source)


def random_states(desc, count=12, seed=3):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        yield {key: rng.uniform(-2.5, 2.5, desc.dof) for key in ("q", "dq", "ddq", "tau")}


# ------------------------------------------------------------- compiled = numeric


def test_compiled_model_equals_the_numeric_reference(arm):
    desc, numeric, native = arm
    assert native.parameter_names == tuple(p.name for p in desc.parameters)
    np.testing.assert_array_equal(native.default_parameters, desc.parameter_vector())
    p = desc.parameter_vector({"m2": 2.5, "l1": 1.1})
    compared = 0
    for quantity in QUANTITIES:
        assert native.has(quantity.name), quantity.name  # task x, y of 2 joints: det J too
        for state in random_states(desc):
            inputs = {k: state[k] for k in quantity.inputs if k != "p"}
            close(native.evaluate(quantity.name, {**inputs, "p": p}),
                  numeric.evaluate(quantity.name, p=p, **inputs), quantity.name)
            compared += 1
    assert compared >= 12 * 17


def test_eval_cli_compiled_equals_numeric_single_and_states(tmp_path, arm, robogen_cache):
    desc, numeric, _ = arm
    path = Path(desc.source)
    states = list(random_states(desc, count=5, seed=7))
    table = tmp_path / "states.csv"
    cells = [(s["dq"][0], s["q"][1], s["q"][0], s["dq"][1]) for s in states]
    table.write_text("dq1,q2,q1,dq2\n" + "".join(",".join(repr(float(v)) for v in row) + "\n" for row in cells))
    p = desc.parameter_vector({"m2": 3.0})
    single = run_cli("eval", str(path), "coriolis", "--q", "0.3,-0.7", "--dq", "1.5,0.2", "--param", "m2=3",
                     "--json", cache=robogen_cache)
    assert single.returncode == 0, single.stderr
    close(json.loads(single.stdout)["value"], numeric.evaluate("coriolis", q=[0.3, -0.7], dq=[1.5, 0.2], p=p)[:, 0],
          "coriolis")
    many = run_cli("eval", str(path), "mass_matrix_bias", "--states", str(table), "--param", "m2=3",
                   cache=robogen_cache)
    assert many.returncode == 0, many.stderr
    values = json.loads(many.stdout)
    assert len(values) == len(states)
    for value, s in zip(values, states):
        close(value, numeric.evaluate("mass_matrix_bias", q=s["q"], dq=s["dq"], p=p), "mass_matrix_bias row")
    wrapped = run_cli("eval", str(path), "position", "--states", str(table), "--json", cache=robogen_cache)
    assert wrapped.returncode != 0  # position needs no dq: an extra column is an error
    lagrange = run_cli("eval", str(path), "gravity", "--q", "0.3,-0.7", "--method", "lagrange", "--json",
                       cache=robogen_cache)
    assert lagrange.returncode == 0, lagrange.stderr  # the numeric path, for what the C does not have
    close(json.loads(lagrange.stdout)["value"], numeric.evaluate("gravity", q=[0.3, -0.7])[:, 0], "gravity")


# ------------------------------------------------------------- the cache


def test_a_second_eval_builds_nothing(tmp_path):
    cache = tmp_path / "cache"
    path = user_robot(tmp_path / "robot", m2=1.75)
    first = run_cli("eval", str(path), "gravity", "--q", "0.1,0.2", "--json", cache=cache)
    assert first.returncode == 0, first.stderr
    before = entry_files(cache)
    libraries = [p for p in before if p.suffix == ".so"]
    kernels = [p for p in before if p.parent.name == "planar2r.kernels"]
    assert len(libraries) == 1 and {p.name for p in kernels} == {
        "planar2r_model.c", "planar2r_model.h", "robogen_numeric.h"}
    second = run_cli("eval", str(path), "gravity", "--q", "0.1,0.2", "--json", cache=cache)
    assert second.returncode == 0, second.stderr
    assert second.stdout == first.stdout
    assert entry_files(cache) == before  # nothing written: not derived, rendered or compiled again


def test_kernels_equal_the_regenerated_files(arm, tmp_path):
    desc, _, native = arm
    from generator.emit.pipeline import regenerate

    regenerate(Path(desc.source), tmp_path, samples=2)
    for name in ("planar2r_model.c", "planar2r_model.h", "robogen_numeric.h"):
        assert (native.source.folder / name).read_bytes() == (tmp_path / "planar2r" / name).read_bytes(), name


def test_committed_folder_is_used_when_current():
    desc = load_description(ENP)
    source = models.model_source(desc)
    assert source.folder == ROOT / "generated" / "enp3dof"
    assert source.origin == "generated/enp3dof (committed)"
    assert models.find_kernel_source(ENP).folder == source.folder


def test_two_robots_of_one_name_do_not_share_models_or_binaries(tmp_path, robogen_cache):
    light = user_robot(tmp_path / "light", m2=0.5)
    heavy = user_robot(tmp_path / "heavy", m2=4.0)
    results = [run_cli("eval", str(path), "gravity", "--q", "0.4,0.3", "--json", cache=robogen_cache)
               for path in (light, heavy)]
    for r in results:
        assert r.returncode == 0, r.stderr
    g_light, g_heavy = (json.loads(r.stdout)["value"] for r in results)
    assert abs(g_light[1] - g_heavy[1]) > 1.0  # joint 2 carries m2 g lc2 cos(q1 + q2)
    for path, value in ((light, g_light), (heavy, g_heavy)):
        close(value, NumericModel(derive_model(load_description(path))).evaluate("gravity", q=[0.4, 0.3])[:, 0],
              str(path))
    sources = [models.model_source(load_description(p)) for p in (light, heavy)]
    assert sources[0].folder != sources[1].folder
    binaries = [build_harness(load_description(p), s) for p, s in zip((light, heavy), sources)]
    assert binaries[0] != binaries[1] and all(b.is_file() for b in binaries)
    assert binaries[0].read_bytes() != binaries[1].read_bytes()


def test_concurrent_cold_sims_all_succeed_and_share_one_build(tmp_path, monkeypatch):
    cache = tmp_path / "cache"
    robot = user_robot(tmp_path / "robot", tag=f"cold {uuid.uuid4().hex}")  # a new binary too
    path = scenario(tmp_path, robot)
    runs_at_once = 4  # twice the cores of the CI machine: they must wait for each other
    with ThreadPoolExecutor(max_workers=runs_at_once) as pool:
        runs = list(pool.map(lambda k: run_cli("sim", str(path), "--out", str(tmp_path / f"out{k}"), "--no-plots",
                                               cache=cache), range(runs_at_once)))
    for run in runs:
        assert run.returncode == 0, run.stderr
        assert "hold: completed" in run.stdout
        assert "hold: model cache " in run.stderr
    entries = list((cache / "models").iterdir())
    assert len(entries) == 1
    assert sorted(p.name for p in entries[0].iterdir()) == ["planar2r"]  # no half-built folder left
    logs = {(tmp_path / f"out{k}" / "log.csv").read_bytes() for k in range(runs_at_once)}
    assert len(logs) == 1
    again = run_cli("sim", str(path), "--out", str(tmp_path / "again"), "--no-plots", cache=cache)
    assert again.returncode == 0, again.stderr
    assert "built now" not in again.stderr and f"model cache {entries[0] / 'planar2r'}\n" in again.stderr
    monkeypatch.setenv("ROBOGEN_CACHE", str(cache))
    desc = load_description(robot)
    source = models.model_source(desc)
    assert source.origin == f"cache {entries[0] / 'planar2r'}"  # found, not built
    binary = build_harness(desc, source)
    assert binary.parent.name.startswith("planar2r-")
    assert sorted(p.name for p in binary.parent.iterdir()) == ["harness"]  # no temporary binary left


def test_cache_off_builds_in_a_temporary_folder(tmp_path):
    path = user_robot(tmp_path / "robot", m2=2.25)
    result = run_cli("eval", str(path), "potential_energy", "--q", "0.1,0.2", "--json", cache="off")
    assert result.returncode == 0, result.stderr
    desc = load_description(path)
    expected = NumericModel(derive_model(desc)).evaluate("potential_energy", q=[0.1, 0.2])
    close(json.loads(result.stdout)["value"], expected[0, 0], "potential_energy")


# ------------------------------------------------------------- --states errors


def test_state_file_limit_is_the_robot_file_limit():
    assert MAX_STATES_BYTES == MAX_FILE_BYTES == models.MAX_ROBOT_BYTES


@pytest.mark.parametrize(("text", "fragments"), [
    ("", ("line 1", "no header")),
    ("q1,q2,q3\n", ("line 1", "no state rows")),
    ("q1,q2\n0,0\n", ("line 1", "column q3", "missing")),
    ("q1,q2,q3,dq1\n0,0,0,0\n", ("line 1", "column dq1", "not an input")),
    ("q1,q2,q1\n0,0,0\n", ("line 1", "column q1", "twice")),
    ("q1,q2,q3\n0.1,0.2,0.3\n0.1,abc,0.3\n", ("line 3", "column q2", "expected a number")),
    ("q1,q2,q3\n0.1,0.2,0.3\n\n0.1,0.2\n", ("line 4", "expected 3 values")),
    ("q1,q2,q3\n0.1,nan,0.3\n", ("line 2", "column q2", "finite")),
    ("q3,q1,q2\n0.1,inf,0.3\n", ("line 2", "column q1", "finite")),
])
def test_malformed_state_files_are_one_line_errors(tmp_path, capsys, text, fragments):
    table = tmp_path / "bad.csv"
    table.write_text(text)
    code = main(["eval", str(ENP), "position", "--states", str(table)])
    captured = capsys.readouterr()
    assert code == 2 and captured.out == ""
    lines = captured.err.splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"error: --states {table}: "), captured.err
    for fragment in fragments:
        assert fragment in lines[0], lines[0]


def test_state_file_bounds_and_conflicts(tmp_path, capsys):
    big = tmp_path / "big.csv"
    big.write_bytes(b"q1,q2,q3\n" + b"0.1,0.2,0.3\n" * (MAX_STATES_BYTES // 12 + 1))
    assert main(["eval", str(ENP), "position", "--states", str(big)]) == 2
    assert "larger than" in capsys.readouterr().err
    ok = tmp_path / "ok.csv"
    ok.write_text("q1,q2,q3\n0.1,0.2,0.3\n")
    assert main(["eval", str(ENP), "position", "--states", str(ok), "--q", "0,0,0"]) == 2
    assert "do not also give --q" in capsys.readouterr().err
    assert main(["eval", str(ENP), "position", "--states", str(tmp_path / "none.csv")]) == 2
    assert "cannot read" in capsys.readouterr().err


def test_states_rows_equal_single_evaluations(tmp_path, capsys):
    rows = [(0.1, 0.2, 0.3), (-0.4, 1.1, 0.05), (2.0, -1.0, 0.7)]
    table = tmp_path / "rows.csv"
    table.write_text("q1,q2,q3\n" + "".join(",".join(map(repr, r)) + "\n" for r in rows))
    assert main(["eval", str(ENP), "jacobian", "--states", str(table), "--param", "l3=0.5", "--json"]) == 0
    payload = json.loads(capsys.readouterr().out)
    assert payload["robot"] == "enp3dof" and len(payload["values"]) == 3
    for row, value in zip(rows, payload["values"]):
        assert main(["eval", str(ENP), "jacobian", "--q=" + ",".join(map(repr, row)), "--param", "l3=0.5",
                     "--json"]) == 0
        assert json.loads(capsys.readouterr().out)["value"] == value
