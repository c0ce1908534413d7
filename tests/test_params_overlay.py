"""Parameter overlays (``--params FILE``, issue 13): regenerate changes
exactly the emitted defaults (and what is computed from them: the
specialised variant, the model-based default gains) and records the overlay;
sim gives the controller the overlay's model (the computed torque at rest
is Pinocchio's gravity torque at the overlay's parameters, built here); bad
overlays are one line and exit status 2."""

from __future__ import annotations

import difflib
import hashlib
import json
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from generator.cli import main

from . import pinocchio_oracle as oracle

ROOT = Path(__file__).resolve().parents[1]
#: its module fixtures are built once: its tests stay on one pytest-xdist worker
pytestmark = pytest.mark.xdist_group("test_params_overlay")
ROBOT = ROOT / "robots" / "enp3dof.yaml"
OVERLAY = "# identified on the bench (synthetic)\nrobot: enp3dof\nparameters: {m2: 1.41, lg2: 0.151}\n"
START = [0.2, 0.4, 0.7]


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory):
    root = tmp_path_factory.mktemp("overlay")
    overlay = root / "bench.yaml"
    overlay.write_text(OVERLAY)
    # without the overlay: the committed folder (test_codegen proves it is what regenerate writes)
    assert main(["regenerate", str(ROBOT), "--out", str(root / "over"), "--params", str(overlay)]) == 0
    return ROOT / "generated" / "enp3dof", root / "over" / "enp3dof", hashlib.sha256(OVERLAY.encode()).hexdigest()


def test_regenerate_changes_exactly_the_defaults(regenerated):
    plain, over, digest = regenerated
    record = f" * defaults:  bench.yaml (sha256 {digest}) (parameter overlay)"
    assert sorted(p.name for p in plain.iterdir()) == sorted(p.name for p in over.iterdir())
    changed = set()
    for path in sorted(plain.iterdir()):
        if path.name == "MANIFEST.json":
            continue
        a = path.read_text().splitlines()
        b = (over / path.name).read_text().splitlines()
        if a[0].startswith("/* GENERATED FILE"):
            assert b.count(record) == 1 and b.index(record) == a.index(next(x for x in a if " * source:" in x)) + 1
            b.remove(record)
        if "_fixed_model" in path.name:  # the defaults are folded into every expression
            changed.add(path.name)
            continue
        for tag, i1, i2, j1, j2 in difflib.SequenceMatcher(None, a, b, autojunk=False).get_opcodes():
            if tag == "equal":
                continue
            changed.add(path.name)
            assert tag == "replace" and i2 - i1 == j2 - j1, (path.name, a[i1:i2], b[j1:j2])
            for old, new in zip(a[i1:i2], b[j1:j2]):
                if "/* m2 */" in old:
                    assert (old.strip(), new.strip()) == ("1.37,  /* m2 */", "1.41,  /* m2 */")
                elif "/* lg2 */" in old:
                    assert (old.strip(), new.strip()) == ("0.1475,  /* lg2 */", "0.151,  /* lg2 */")
                else:  # the model-based default gains (and the adaptive ones), designed at the defaults
                    assert old.split("=")[0] == new.split("=")[0], (old, new)
                    assert "_default_p" in old or "_default_adaptive_" in old, (old, new)
    assert {"enp3dof_model.c", "enp3dof_fixed_model.c", "enp3dof_blocks.c"} <= changed
    manifest = json.loads((over / "MANIFEST.json").read_text())
    robot_sha = hashlib.sha256(ROBOT.read_bytes()).hexdigest()
    assert json.loads((plain / "MANIFEST.json").read_text())["source_sha256"] == robot_sha
    assert manifest["parameter_overlay"] == {"file": f"bench.yaml (sha256 {digest})", "robot_sha256": robot_sha}
    assert manifest["source_sha256"] != robot_sha  # the folder is not the robot file's own model


def _scenario(folder: Path, extra: str = "") -> Path:
    path = folder / "ctc.yaml"
    path.write_text(f"name: ctc_overlay\nrobot: {ROBOT}\n"
                    f"trajectory: {{kind: free, start: {START}, goal: [-0.4, -0.1, 1.0], duration: 3.0, "
                    "delta: 0.25, sample_time: 1.0e-3}\n"
                    "controller: {kind: ctc, omega: 50, sample_time: 1.0e-3, saturation: false}\n"
                    "drive: {mode: torque}\nsolver: {method: ode1, step: 1.0e-4}\nduration: 0.005\n" + extra)
    return path


def _first_row(folder: Path) -> dict[str, float]:
    lines = (folder / "log.csv").read_text().splitlines()
    return dict(zip(lines[0].split(","), map(float, lines[1].split(","))))


def _gravity(q: np.ndarray, p: dict[str, float] | None) -> np.ndarray:
    """g(q) by Pinocchio, from the robot file with the values ``p`` (the oracle's own reading)."""
    model = oracle.build_pinocchio_model(ROBOT, p)
    return pin.computeGeneralizedGravity(model, model.createData(), q)


def test_sim_gives_the_controller_the_overlay(tmp_path):
    """At rest on the trajectory's start the computed torque is g(q): the
    overlay's g, not the file's; with plant_parameters restoring m2 and lg2
    the controller still uses the overlay and the plant (its energy) not."""
    overlay = tmp_path / "bench.yaml"
    overlay.write_text(OVERLAY)
    scenario = _scenario(tmp_path)
    assert main(["sim", str(scenario), "--out", str(tmp_path / "plain"), "--no-plots"]) == 0
    assert main(["sim", str(scenario), "--out", str(tmp_path / "over"), "--no-plots", "--params", str(overlay)]) == 0
    plain, over = _first_row(tmp_path / "plain"), _first_row(tmp_path / "over")
    q = np.array([over[f"q{i}"] for i in (1, 2, 3)])
    u_over = np.array([over[f"u{i}"] for i in (1, 2, 3)])
    u_plain = np.array([plain[f"u{i}"] for i in (1, 2, 3)])
    assert np.allclose(u_over, _gravity(q, {"m2": 1.41, "lg2": 0.151}), rtol=1e-7, atol=1e-8)
    assert np.allclose(u_plain, _gravity(q, None), rtol=1e-7, atol=1e-8)
    assert abs(u_over[1] - u_plain[1]) > 0.05
    (tmp_path / "restored").mkdir()
    restored = _scenario(tmp_path / "restored", "plant_parameters: {m2: 1.37, lg2: 0.1475}\n")
    assert main(["sim", str(restored), "--out", str(tmp_path / "mixed"), "--no-plots", "--params", str(overlay)]) == 0
    mixed = _first_row(tmp_path / "mixed")
    assert mixed["u2"] == over["u2"] and mixed["energy"] == plain["energy"] != over["energy"]


BAD = {
    "unknown": ("robot: enp3dof\nparameters: {m9: 1.0}\n", "parameters.m9: enp3dof has no such parameter"),
    "nan": ("robot: enp3dof\nparameters: {m2: .nan}\n", "parameters.m2: "),
    "text": ("robot: enp3dof\nparameters: {m2: heavy}\n", "parameters.m2: expected a number, got text"),
    "list": ("robot: enp3dof\nparameters: {m2: [1, 2]}\n", "parameters.m2: expected a number, got a list"),
    "robot": ("robot: ur5\nparameters: {m2: 1.0}\n", "robot: the overlay is for 'ur5'"),
    "not_mapping": ("- 1\n- 2\n", "expected a mapping, got a list"),
    "missing": ("robot: enp3dof\n", "parameters: missing required key"),
    "extra": ("robot: enp3dof\nparameters: {}\nnotes: x\n", "notes: unknown key"),
    "large": ("#" * 70_000 + "\n", "file is larger than 65536 bytes"),
    "negative_mass": ("robot: enp3dof\nparameters: {m2: -1.0}\n", "mass must not be negative"),
}


@pytest.mark.parametrize("case", sorted(BAD))
@pytest.mark.parametrize("verb", ["regenerate", "sim", "base-parameters"])
def test_bad_overlays_are_one_line_and_exit_2(tmp_path, capsys, case, verb):
    text, message = BAD[case]
    overlay = tmp_path / "bad.yaml"
    overlay.write_text(text)
    if verb == "regenerate":
        argv = ["regenerate", str(ROBOT), "--out", str(tmp_path / "out")]
    elif verb == "sim":
        argv = ["sim", str(_scenario(tmp_path)), "--out", str(tmp_path / "out"), "--no-plots"]
    else:
        if case == "negative_mass":  # numbers only: the base parameters of any values
            pytest.skip("base-parameters takes any numbers, as --param does")
        argv = ["base-parameters", str(ROBOT)]
    assert main([*argv, "--params", str(overlay)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith(f"error: {overlay}") and message in err, err
    assert not (tmp_path / "out").exists()
