"""The synthetic arms of the generation scaling study are valid robot files."""

from __future__ import annotations

import importlib.util

import pytest
import sympy as sp

from generator.describe import parse_description

from .conftest import ROOT


def _chains():
    spec = importlib.util.spec_from_file_location("chains", ROOT / "benchmarks" / "chains.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("n", range(2, 11))
def test_chain_descriptions_are_valid_general_arms(n):
    chains = _chains()
    text = chains.chain_yaml(n)
    assert text == chains.chain_yaml(n)  # deterministic
    desc = parse_description(text, source=f"chain{n}.yaml")
    assert desc.dof == n and desc.name == f"chain{n}"
    assert all(j.type == "revolute" for j in desc.joints)
    twists = [j.dh.alpha for j in desc.joints]
    assert twists[0] == 0 and all(abs(t) == sp.pi / 2 for t in twists[1:])
    assert all(twists[i] == -twists[i + 1] for i in range(1, n - 1))
    for joint in desc.joints:
        assert joint.dh.d != 0 and all(c != 0 for c in joint.inertial.com)
        inertia = joint.inertial.inertia_matrix()
        assert all(inertia[i, j] != 0 for i in range(3) for j in range(3))


def test_chains_never_go_to_robots(tmp_path):
    chains = _chains()
    with pytest.raises(SystemExit):
        chains.main(["--out", str(ROOT / "robots"), "--dof", "3"])
    assert chains.main(["--out", str(tmp_path), "--dof", "2-3"]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["chain2.yaml", "chain3.yaml"]
