"""Base parameters of the regressor (issue 13): Gautier's numerical QR,
the count against the numerical rank of Pinocchio's stacked regressor, the
reduced model against the full one, and the symbolic groupings against hand
derivations (the planar 2R by hand; the thesis arm by the regrouping rules
of Khalil and Dombre for the modified DH convention)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import sympy as sp

from generator.derive.dynamics.regressor import derive_regressor
from generator.derive.model import NumericModel, derive_model
from generator.derive.numeric import lambdify_matrix
from generator.describe import load_description
from generator.identify.base import Symbols, base_parameters, random_states

from . import pinocchio_oracle as oracle

ROOT = Path(__file__).resolve().parents[1]
ROBOTS = ("planar2r", "enp3dof", "scara", "puma560", "ur5")


@pytest.fixture(scope="module")
def setup():
    cache = {}

    def get(robot: str):
        if robot not in cache:
            model = derive_model(load_description(ROOT / "robots" / f"{robot}.yaml"))
            reg = derive_regressor(model.desc, model.kin)
            y_of = lambdify_matrix([model.q, model.dq, model.ddq, model.p], reg.matrix)
            cache[robot] = (model, reg, y_of, NumericModel(model).default_p(),
                            Symbols(model.q, model.dq, model.ddq, model.p))
        return cache[robot]

    return get


@pytest.mark.parametrize("robot", ROBOTS)
def test_base_count_is_the_rank_of_pinocchios_stacked_regressor(setup, robot):
    """The rigid-body base parameters: as many as the numerical rank of
    pinocchio.computeJointTorqueRegressor stacked over the same states."""
    model, reg, y_of, p, symbols = setup(robot)
    n = model.desc.dof
    rigid = dataclasses.replace(reg, matrix=reg.rigid, names=reg.names[:10 * n], values=reg.values[:10 * n, :])

    def rigid_of(q, dq, ddq, pv):
        return y_of(q, dq, ddq, pv)[:, :10 * n]

    base = base_parameters(rigid, rigid_of, p, symbols, seed=3, symbolic=False)
    pin_model = oracle.build_pinocchio_model(ROOT / "robots" / f"{robot}.yaml")
    data = pin_model.createData()
    stacked = np.vstack([pin.computeJointTorqueRegressor(pin_model, data, q, dq, ddq)
                         for q, dq, ddq in zip(*random_states(n, 60, 11))])
    norms = np.linalg.norm(stacked, axis=0)
    seen = norms > 1e-12 * norms.max()  # columns of rounding noise only are no parameter's
    singular = np.linalg.svd(stacked[:, seen] / norms[seen], compute_uv=False)
    rank = int(np.sum(singular > 1e-9 * singular[0]))
    assert base.count == rank


@pytest.mark.parametrize("robot", ROBOTS)
def test_base_model_reproduces_the_torque(setup, robot):
    """Y_base pi_base = tau (the full model, drives and friction) to 1e-12 at
    states not used to find the base, and W_base is well conditioned."""
    model, reg, y_of, p, symbols = setup(robot)
    base = base_parameters(reg, y_of, p, symbols, seed=0)
    pi_of = lambdify_matrix([model.p], reg.values)
    pi_base = base.values(pi_of(p).ravel())
    numeric = NumericModel(model)
    for q, dq, ddq in zip(*random_states(model.desc.dof, 20, 99)):
        tau = numeric.evaluate("inverse_dynamics", q=q, dq=dq, ddq=ddq).ravel()
        ours = base.columns(y_of(q, dq, ddq, p)) @ pi_base
        assert np.abs(ours - tau).max() <= 1e-12 * max(1.0, np.abs(tau).max())
    assert base.condition < 1e3
    assert len(base.independent) + len(base.dependent) == len(reg.names)


@pytest.mark.parametrize("robot", ("planar2r", "enp3dof", "scara"))
def test_symbolic_grouping_is_an_identity(setup, robot):
    """Exactly, not at sampled states: Y_base pi_base - Y pi simplifies to
    zero with the grouping's symbolic coefficients."""
    model, reg, y_of, p, symbols = setup(robot)
    base = base_parameters(reg, y_of, p, symbols, seed=0)
    assert base.exact
    y = sp.Matrix(reg.matrix)
    standard = sp.Matrix([sp.Symbol(name) for name in reg.names])
    reduced = y[:, list(base.independent)] * sp.Matrix(base.grouping)
    sines = {sp.sin(q): sp.Symbol(f"s_{q}") for q in model.q}
    cosines = {sp.cos(q): sp.Symbol(f"c_{q}") for q in model.q}
    for entry in (reduced - y * standard):
        e = sp.expand(sp.expand(entry).xreplace(sines).xreplace(cosines))
        for q in model.q:  # modulo sin^2 + cos^2 = 1
            c, s_ = cosines[sp.cos(q)], sines[sp.sin(q)]
            e = sp.expand(sp.rem(e, c**2 + s_**2 - 1, c))
        assert e == 0


def _grouping(base) -> dict[str, sp.Expr]:
    return {name: g for name, g in zip(base.base_names, base.grouping)}


def test_planar_2r_grouping_by_hand(setup):
    """Link 2's mass acts through the point it rides on, l1 along link 1:
    mx1R = mx1 + l1 m2, zz1R = zz1 + l1^2 m2; link 2 keeps mx2, my2, zz2,
    link 1 my1; nothing else of the links is seen (plane motion)."""
    model, reg, y_of, p, symbols = setup("planar2r")
    base = base_parameters(reg, y_of, p, symbols, seed=0)
    l1 = next(s for s in model.p if s.name == "l1")  # the robot file's symbol (with its assumptions)
    m2, mx1, my1, zz1 = sp.symbols("m2 mx1 my1 zz1")
    expected = {"mx1R": mx1 + l1 * m2, "my1": my1, "zz1R": zz1 + l1**2 * m2,
                "mx2": sp.Symbol("mx2"), "my2": sp.Symbol("my2"), "zz2": sp.Symbol("zz2"),
                "fv1": sp.Symbol("fv1"), "fc1": sp.Symbol("fc1"), "fv2": sp.Symbol("fv2"), "fc2": sp.Symbol("fc2")}
    got = _grouping(base)
    assert set(got) == set(expected)
    assert all(sp.expand(got[k] - expected[k]) == 0 for k in expected)


def test_thesis_arm_grouping_by_the_regrouping_rules(setup):
    """The thesis arm (modified DH; joint 2: alpha1 = -pi/2, d2 the shoulder
    offset along z2; joint 3: parallel to joint 2 at a2 = l2), by the rules of
    Khalil and Dombre (Modeling, Identification and Control of Robots, 2002,
    Sec. 12.5):

    * joint 3 parallel to joint 2 at distance l2: XX3R = XX3 - YY3,
      XX2R gets - l2^2 M3, ZZ2R + l2^2 M3, MX2R + l2 M3, XZ2R - l2 MZ3;
    * joint 2 perpendicular to joint 1 (alpha = -pi/2): XX2R - YY2, and
      ZZ1R collects YY2 + YY3 and the masses along the offset d2 (2 d2 MZ
      and d2^2 M of links 2 and 3) and l2^2 M3;
    * the rotor inertias of joints 1 and 2 join ZZ1R and ZZ2R (their axes
      are the links' z); joint 3's stays separate, it is seen through ddq3
      alone while zz3 is also seen in tau_1."""
    model, reg, y_of, p, symbols = setup("enp3dof")
    base = base_parameters(reg, y_of, p, symbols, seed=0)
    s = {name: sp.Symbol(name) for name in reg.names}
    d2, l2 = (next(s for s in model.p if s.name == name) for name in ("d2", "l2"))
    expected = {
        "zz1R": s["zz1"] + s["yy2"] + s["yy3"] + s["ia1"] + 2 * d2 * (s["mz2"] + s["mz3"])
                + d2**2 * (s["m2"] + s["m3"]) + l2**2 * s["m3"],
        "mx2R": s["mx2"] + l2 * s["m3"], "xx2R": s["xx2"] - s["yy2"] - l2**2 * s["m3"],
        "xz2R": s["xz2"] - l2 * s["mz3"], "zz2R": s["zz2"] + s["ia2"] + l2**2 * s["m3"],
        "xx3R": s["xx3"] - s["yy3"],
    }
    got = _grouping(base)
    for name, value in expected.items():
        assert sp.expand(got[name] - value) == 0, (name, got[name])
    kept = {"my2", "xy2", "yz2", "mx3", "my3", "xy3", "xz3", "yz3", "zz3", "fv1", "fv2", "ia3", "fv3"}
    assert set(got) == set(expected) | kept
    assert all(got[k] == s[k] for k in kept)
    assert {base.names[j] for j in base.unidentifiable} == {f"{k}1" for k in
                                                          ("m", "mx", "my", "mz", "xx", "xy", "xz", "yy", "yz")}


def test_cli_base_parameters(capsys):
    """`base-parameters` prints the groupings with their values, and the same as JSON;
    the values are Y_base's coefficients: they reproduce the model's torque."""
    import json

    from generator import cli

    assert cli.main(["base-parameters", str(ROOT / "robots" / "enp3dof.yaml")]) == 0
    out = capsys.readouterr().out
    assert out.startswith("enp3dof: 19 base parameters of 36 standard ones (exact groupings)")
    assert "  zz2R = ia2 + l2**2*m3 + zz2    [" in out
    assert "unidentifiable (no torque depends on them): m1, mx1" in out
    assert cli.main(["base-parameters", str(ROOT / "robots" / "planar2r.yaml"), "--param", "l1=-1.5",
                     "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    rows = {r["name"]: r for r in data["base"]}
    assert data["count"] == 10 and data["exact"] and rows["zz1R"]["grouping"] == "l1**2*m2 + zz1"
    # link 1's COM sits lc1 = 0.5 along x of joint 1's frame (lc1 - l1 in the DH frame at the link's end):
    # zz1 = I1 + m1 lc1^2, mx1 = m1 lc1, and link 2 rides at l1 = -1.5 (m2 = 1)
    assert rows["zz1R"]["value"] == pytest.approx(0.125 + 1.5 * 0.5**2 + (-1.5) ** 2 * 1.0, rel=1e-12)
    assert rows["mx1R"]["value"] == pytest.approx(1.5 * 0.5 + (-1.5) * 1.0, rel=1e-12)


@pytest.mark.parametrize("argv, message", [
    (["robots/none.yaml"], "robots/none.yaml: cannot read file"),
    (["robots/planar2r.yaml", "--param", "zz=1"], "--param: planar2r has no parameter 'zz'"),
    (["robots/planar2r.yaml", "--param", "l1=nan"], "--param l1"),
])
def test_cli_base_parameters_bad_input(capsys, argv, message):
    from generator import cli

    assert cli.main(["base-parameters", *[str(ROOT / a) if a.endswith(".yaml") else a for a in argv]]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and message in err and err.count("\n") == 1
