"""Loading and validating robot descriptions (generator.describe: reader, records, loader).

Every validation error must name the file, the dotted key and what is
wrong; every rejected file must raise DescriptionError (never another
exception, never a silent load).
"""

from __future__ import annotations

import hashlib
import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
import yaml

from .conftest import ROBOTS_DIR, SHIPPED, load_robot_dict
from generator.describe import load_description, parse_description
from generator.errors import DescriptionError
from generator.describe.expressions import parse_expression


def expect_error(path: Path, key: str, *fragments: str) -> DescriptionError:
    """Load ``path``, expect a DescriptionError naming file, key and problem."""
    with pytest.raises(DescriptionError) as info:
        load_description(path)
    error = info.value
    text = str(error)
    assert str(path) in text, text
    assert error.source == str(path)
    assert error.key == key, f"key {error.key!r} != {key!r} in: {text}"
    if key:
        assert f": {key}: " in text, text
    for fragment in fragments:
        assert fragment in text, f"{fragment!r} not in: {text}"
    assert "\n" not in text
    return error


def set_at(data: dict, dotted: list, value: object) -> None:
    target = data
    for step in dotted[:-1]:
        target = target[step]
    target[dotted[-1]] = value


def delete_at(data: dict, dotted: list) -> None:
    target = data
    for step in dotted[:-1]:
        target = target[step]
    del target[dotted[-1]]


# --------------------------------------------------------------------------
# positive tests


def test_all_shipped_robots_load(robot_paths):
    names = {p.stem for p in robot_paths}
    assert set(SHIPPED) <= names
    for path in robot_paths:
        robot = load_description(path)
        assert robot.name == path.stem
        assert robot.dof == len(load_robot_dict(path.stem)["joints"])
        assert robot.source == str(path)


@pytest.mark.parametrize(
    ("name", "dof", "convention"),
    [("enp3dof", 3, "modified"), ("planar2r", 2, "standard"),
     ("puma560", 6, "modified"), ("scara", 4, "standard")],
)
def test_dof_and_convention(desc, name, dof, convention):
    robot = desc(name)
    assert robot.dof == dof
    assert robot.convention == convention
    assert [str(s) for s in robot.joint_symbols] == [f"q{i}" for i in range(1, dof + 1)]
    assert all(s.is_real for s in robot.joint_symbols)


def test_parameter_order_is_file_order(desc, robot_name):
    robot = desc(robot_name)
    raw = load_robot_dict(robot_name)["parameters"]
    assert [p.name for p in robot.parameters] == list(raw)
    assert [str(s) for s in robot.parameter_symbols] == list(raw)
    assert all(s.is_real for s in robot.parameter_symbols)
    for p in robot.parameters:
        value = raw[p.name]["value"] if isinstance(raw[p.name], dict) else raw[p.name]
        assert p.default == float(value)


def test_enp3dof_values(desc):
    robot = desc("enp3dof")
    assert robot.parameter_defaults["l0"] == 0.168
    assert robot.parameter_defaults["d2"] == 0.1
    l0, l1 = sp.Symbol("l0", real=True), sp.Symbol("l1", real=True)
    assert robot.joints[0].dh.d == l0 + l1
    assert robot.joints[1].dh.alpha == -sp.pi / 2
    assert robot.joints[0].name == "waist"
    assert robot.joints[0].drive is not None and robot.joints[0].drive.has_electrical
    # the tool point 3p_E = [l3, 0, 0] of III-2
    assert robot.tool[0, 3] == sp.Symbol("l3", real=True)


def test_default_joint_names(desc):
    assert [j.name for j in desc("planar2r").joints] == ["joint1", "joint2"]


def test_sha256_is_hash_of_file_bytes(robot_paths):
    for path in robot_paths:
        assert load_description(path).sha256 == hashlib.sha256(path.read_bytes()).hexdigest()


def test_sha256_changes_with_content(robot_variant):
    a = load_description(robot_variant(lambda d: set_at(d, ["title"], "A")))
    b = load_description(robot_variant(lambda d: set_at(d, ["title"], "B")))
    assert a.sha256 != b.sha256


def test_parameter_vector_defaults_and_overrides(desc):
    robot = desc("enp3dof")
    names = [p.name for p in robot.parameters]
    defaults = robot.parameter_vector()
    assert defaults.shape == (len(names),)
    assert defaults[names.index("l3")] == 0.28
    changed = robot.parameter_vector({"l3": 0.5, "d2": 0})
    assert changed[names.index("l3")] == 0.5
    assert changed[names.index("d2")] == 0.0
    others = [i for i, n in enumerate(names) if n not in ("l3", "d2")]
    np.testing.assert_array_equal(changed[others], defaults[others])
    # the defaults are not mutated by an override
    np.testing.assert_array_equal(robot.parameter_vector(), defaults)


def test_parameter_vector_unknown_override(desc):
    with pytest.raises(KeyError, match="nonexistent"):
        desc("enp3dof").parameter_vector({"nonexistent": 1.0})


def test_parse_description_from_text():
    text = (ROBOTS_DIR / "planar2r.yaml").read_text()
    robot = parse_description(text, source="inline.yaml")
    assert robot.source == "inline.yaml"
    assert robot.sha256 == hashlib.sha256(text.encode()).hexdigest()


def test_unmodified_copy_loads(robot_variant):
    robot = load_description(robot_variant())
    assert robot.name == "enp3dof" and robot.dof == 3


# --------------------------------------------------------------------------
# file-level errors


def test_missing_file(tmp_path):
    path = tmp_path / "nope.yaml"
    expect_error(path, "", "cannot read file")


def test_invalid_yaml(tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("name: enp3dof\njoints: [unclosed\n  foo: : :\n")
    expect_error(path, "", "not valid YAML", "line")


@pytest.mark.parametrize(("text", "fragment"), [("", "nothing"), ("- 1\n- 2\n", "a list")])
def test_top_level_not_a_mapping(tmp_path, text, fragment):
    path = tmp_path / "robot.yaml"
    path.write_text(text)
    expect_error(path, "", "expected a mapping", fragment)


# --------------------------------------------------------------------------
# required and unknown keys


@pytest.mark.parametrize(
    ("dotted", "key"),
    [
        (["name"], "name"),
        (["dh_convention"], "dh_convention"),
        (["joints"], "joints"),
        (["joints", 1, "type"], "joints[1].type"),
        (["joints", 2, "dh"], "joints[2].dh"),
        (["joints", 0, "dh", "alpha"], "joints[0].dh.alpha"),
        (["joints", 0, "inertial", "mass"], "joints[0].inertial.mass"),
        (["joints", 0, "drive", "gear_ratio"], "joints[0].drive.gear_ratio"),
        (["joints", 2, "limits", "position"], "joints[2].limits.position"),
    ],
)
def test_missing_required_key(robot_variant, dotted, key):
    base = "scara" if dotted[-1] == "position" else "enp3dof"  # scara's joint 3 is prismatic
    path = robot_variant(lambda d: delete_at(d, dotted), base=base)
    expect_error(path, key, "missing required key")


def test_revolute_limits_without_position_span_one_turn(robot_variant):
    """A revolute joint's limits may omit the position (a URDF continuous joint): [-pi, pi]."""
    path = robot_variant(lambda d: delete_at(d, ["joints", 0, "limits", "position"]), base="scara")
    limits = load_description(path).joints[0].limits
    assert (limits.lower, limits.upper, limits.velocity) == (-math.pi, math.pi, 6.0)


@pytest.mark.parametrize(
    ("dotted", "key", "allowed"),
    [
        (["colour"], "colour", "dh_convention"),
        (["joints", 0, "colour"], "joints[0].colour", "inertial"),
        (["joints", 1, "dh", "offset"], "joints[1].dh.offset", "alpha"),
        (["joints", 0, "inertial", "inertia", "xw"], "joints[0].inertial.inertia.xw", "xy"),
        (["parameters", "l0", "min"], "parameters.l0.min", "value"),
        (["joints", 0, "drive", "efficiency"], "joints[0].drive.efficiency", "gear_ratio"),
    ],
)
def test_unknown_key(robot_variant, dotted, key, allowed):
    path = robot_variant(lambda d: set_at(d, dotted, 1))
    expect_error(path, key, "unknown key", allowed)


# --------------------------------------------------------------------------
# types and numbers


def test_joints_not_a_list(robot_variant):
    path = robot_variant(lambda d: set_at(d, ["joints"], {"waist": d["joints"][0]}))
    expect_error(path, "joints", "expected a list", "mapping")


def test_no_joints(robot_variant):
    expect_error(robot_variant(lambda d: set_at(d, ["joints"], [])), "joints", "at least one joint")


def test_joint_not_a_mapping(robot_variant):
    expect_error(robot_variant(lambda d: set_at(d, ["joints", 1], "shoulder")),
                 "joints[1]", "expected a mapping", "text")


def test_mass_is_a_list(robot_variant):
    path = robot_variant(lambda d: set_at(d, ["joints", 0, "inertial", "mass"], [1, 2]))
    expect_error(path, "joints[0].inertial.mass", "expected a number or an expression", "list")


@pytest.mark.parametrize("value", [True, None])
def test_mass_is_bool_or_null(robot_variant, value):
    path = robot_variant(lambda d: set_at(d, ["joints", 0, "inertial", "mass"], value))
    expect_error(path, "joints[0].inertial.mass", "expected a number or an expression")


def test_com_wrong_length(robot_variant):
    path = robot_variant(lambda d: set_at(d, ["joints", 0, "inertial", "com"], [0, 0]))
    expect_error(path, "joints[0].inertial.com", "list of 3 entries", "got 2")


@pytest.mark.parametrize(
    ("dotted", "key"),
    [
        (["joints", 1, "dh", "d"], "joints[1].dh.d"),
        (["joints", 0, "inertial", "inertia", "xx"], "joints[0].inertial.inertia.xx"),
        (["gravity", 2], "gravity[2]"),
        (["joints", 0, "limits", "position", 1], "joints[0].limits.position[1]"),
    ],
)
@pytest.mark.parametrize("literal", [".inf", "-.inf", ".nan"])
def test_non_finite_yaml_number(tmp_path, dotted, key, literal):
    data = load_robot_dict("enp3dof")
    set_at(data, dotted, "@@NONFINITE@@")
    text = yaml.safe_dump(data, sort_keys=False).replace("'@@NONFINITE@@'", literal)
    path = tmp_path / "robot.yaml"
    path.write_text(text)
    # the YAML really carries a float inf/nan, not a string
    loaded = yaml.safe_load(text)
    target = loaded
    for step in dotted:
        target = target[step]
    assert isinstance(target, float) and not math.isfinite(target)
    expect_error(path, key, "finite")


@pytest.mark.parametrize("literal", [".inf", "-.inf", ".nan"])
@pytest.mark.parametrize("form", ["plain", "mapping"])
def test_non_finite_parameter_default(tmp_path, literal, form):
    data = load_robot_dict("enp3dof")
    if form == "plain":
        data["parameters"]["l0"] = "@@NONFINITE@@"
    else:
        data["parameters"]["l0"]["value"] = "@@NONFINITE@@"
    text = yaml.safe_dump(data, sort_keys=False).replace("'@@NONFINITE@@'", literal)
    path = tmp_path / "robot.yaml"
    path.write_text(text)
    expect_error(path, "parameters.l0", "parameter default must be finite")


@pytest.mark.parametrize(("value", "kind"), [("zero", "text"), (True, "boolean"), ([1], "list")])
def test_parameter_default_not_a_number(robot_variant, value, kind):
    path = robot_variant(lambda d: set_at(d, ["parameters", "l0"], value))
    expect_error(path, "parameters.l0", "must be a number", kind)


def test_parameters_not_a_mapping(robot_variant):
    expect_error(robot_variant(lambda d: set_at(d, ["parameters"], [1, 2])),
                 "parameters", "expected a mapping", "list")


# --------------------------------------------------------------------------
# physical consistency


def test_negative_mass(robot_variant):
    path = robot_variant(lambda d: set_at(d, ["joints", 0, "inertial", "mass"], -1.5))
    expect_error(path, "joints[0].inertial.mass", "must not be negative", "-1.5")


def test_negative_mass_through_parameter_default(robot_variant):
    path = robot_variant(lambda d: set_at(d, ["parameters", "m2", "value"], -2.0))
    expect_error(path, "joints[1].inertial.mass", "must not be negative")


def test_inertia_not_positive_semidefinite(robot_variant):
    path = robot_variant(lambda d: set_at(d, ["joints", 0, "inertial", "inertia", "xy"], 1.0))
    expect_error(path, "joints[0].inertial.inertia", "not positive semi-definite")


def test_inertia_negative_diagonal(robot_variant):
    path = robot_variant(
        lambda d: set_at(d, ["joints", 2, "inertial", "inertia"], {"xx": -0.1, "yy": 0.2, "zz": 0.2}))
    expect_error(path, "joints[2].inertial.inertia", "not positive semi-definite")


def test_thesis_inertia_violates_triangle_inequality(robot_variant):
    # III-25: iI_i = diag(0, 0, I_i), which no rigid body has
    path = robot_variant(
        lambda d: set_at(d, ["joints", 1, "inertial", "inertia"], {"xx": 0, "yy": 0, "zz": 1}))
    expect_error(path, "joints[1].inertial.inertia", "triangle inequality")


def test_rod_inertia_is_accepted(robot_variant):
    # a thin rod along x: Ixx = 0, Iyy = Izz (the boundary of the triangle inequality)
    robot = load_description(robot_variant(
        lambda d: set_at(d, ["joints", 1, "inertial", "inertia"], {"xx": 0, "yy": "2*I2", "zz": "2*I2"})))
    i2 = sp.Symbol("I2", real=True)
    assert robot.joints[1].inertial.inertia_matrix() == sp.diag(0, 2 * i2, 2 * i2)


# --------------------------------------------------------------------------
# DH convention and the joint-variable marker


def test_dh_convention_invalid(robot_variant):
    path = robot_variant(lambda d: set_at(d, ["dh_convention"], "craig"))
    expect_error(path, "dh_convention", "'modified'", "'standard'", "'craig'")


@pytest.mark.parametrize("value", ["q + 1", "q - pi/2"])
def test_dh_joint_variable_with_offset_is_accepted(robot_variant, value):
    robot = load_description(robot_variant(lambda d: set_at(d, ["joints", 1, "dh", "theta"], value)))
    q2 = sp.Symbol("q2", real=True)
    assert sp.diff(robot.joints[1].dh.theta, q2) == 1
    assert robot.joints[1].dh.theta != q2


def test_dh_joint_variable_missing(robot_variant):
    path = robot_variant(lambda d: set_at(d, ["joints", 1, "dh", "theta"], 0))
    expect_error(path, "joints[1].dh.theta", "joint variable", "revolute", "'q'")


def test_dh_joint_variable_in_wrong_field(robot_variant):
    path = robot_variant(lambda d: set_at(d, ["joints", 1, "dh", "d"], "q"))
    expect_error(path, "joints[1].dh.d", "'q' marks the joint variable", "theta")


def test_dh_prismatic_variable_in_theta(robot_variant):
    def mutate(d):
        d["joints"][2]["type"] = "prismatic"
        d["joints"][2]["limits"] = {"position": [0, 0.5]}

    path = robot_variant(mutate)
    # theta still carries q, but a prismatic joint's variable is d
    expect_error(path, "joints[2].dh.d", "joint variable", "prismatic")


@pytest.mark.parametrize("value", ["2*q", "-q", "q**2", "q*l2"])
def test_dh_joint_variable_coefficient_not_one(robot_variant, value):
    path = robot_variant(lambda d: set_at(d, ["joints", 2, "dh", "theta"], value))
    expect_error(path, "joints[2].dh.theta", "'q + offset'")


def test_joint_type_invalid(robot_variant):
    path = robot_variant(lambda d: set_at(d, ["joints", 1, "type"], "spherical"))
    expect_error(path, "joints[1].type", "'revolute' or 'prismatic'", "spherical")


# --------------------------------------------------------------------------
# names that end up in C code


@pytest.mark.parametrize(
    ("name", "fragment"),
    [
        ("l0; system(x)", "not a valid identifier"),
        ("int", "keyword"),
        ("sin", "C library"),
        ("q1", "reserved for generated code"),
        ("dq2", "reserved for generated code"),
        ("q", "reserved"),
        ("pi", "reserved"),
        ("a__b", "'__'"),
        ("_x", "not a valid identifier"),
        ("x" * 32, "longer than 31"),
    ],
)
def test_invalid_parameter_name(robot_variant, name, fragment):
    def mutate(d):
        d["parameters"][name] = 1.0

    error = expect_error(robot_variant(mutate), f"parameters.{name}", fragment)
    assert repr(name) in str(error)


@pytest.mark.parametrize(
    ("name", "fragment"),
    [
        ("Bad-Name", "not a valid identifier"),
        ("Enp3dof", "lower case"),
        ("a" * 21, "at most 20"),
        ("a" * 40, "longer than 31"),
        ("double", "keyword"),
        (5, "expected a name"),
    ],
)
def test_invalid_robot_name(robot_variant, name, fragment):
    expect_error(robot_variant(lambda d: set_at(d, ["name"], name)), "name", fragment)


@pytest.mark.parametrize(("name", "fragment"), [("elbow-1", "not a valid identifier"),
                                                ("return", "keyword"), ("q3", "reserved")])
def test_invalid_joint_name(robot_variant, name, fragment):
    expect_error(robot_variant(lambda d: set_at(d, ["joints", 2, "name"], name)),
                 "joints[2].name", fragment)


def test_duplicate_joint_names(robot_variant):
    path = robot_variant(lambda d: set_at(d, ["joints", 2, "name"], "waist"))
    expect_error(path, "joints[2].name", "duplicate joint name", "'waist'")


def test_joint_name_equal_to_parameter_name(robot_variant):
    path = robot_variant(lambda d: set_at(d, ["joints", 1, "name"], "l2"))
    expect_error(path, "joints[1].name", "also a parameter name")


# --------------------------------------------------------------------------
# expressions: whitelist only, no code execution


@pytest.mark.parametrize(
    "text",
    [
        "__import__('os').system('x')",
        "l0.__class__",
        "l0 if 1 else 2",
        "lambda: 1",
        "l0[0]",
        "(l0, l1)",
        "[l0]",
        "sqrt(l0)",
        "l0 // 2",
        "l0 % 2",
        "l0 < l1",
        "not l0",
        "f'{l0}'",
        "open('/etc/passwd')",
        "(yield)",
        "l0 and l1",
    ],
)
def test_code_injection_rejected(robot_variant, text, monkeypatch):
    import builtins
    import os as os_module

    called = []
    monkeypatch.setattr(os_module, "system", lambda *a: called.append(a) or 0)
    real_import = builtins.__import__

    def guarded_import(name, *args, **kwargs):
        if name == "os":
            called.append(name)
        return real_import(name, *args, **kwargs)

    path = robot_variant(lambda d: set_at(d, ["joints", 1, "dh", "d"], text))
    monkeypatch.setattr(builtins, "__import__", guarded_import)
    try:
        with pytest.raises(DescriptionError) as info:
            load_description(path)
    finally:
        monkeypatch.setattr(builtins, "__import__", real_import)
    assert info.value.key == "joints[1].dh.d"
    assert str(path) in str(info.value)
    assert not called


@pytest.mark.parametrize(("text", "fragment"), [("'abc'", "only numbers may be literals"),
                                                ("2**l0", "small integer powers"),
                                                ("l0**9", "small integer powers"),
                                                ("1/0", "division by zero"),
                                                ("l1/(l0 - l0)", "division by zero"),
                                                ("", "empty expression"),
                                                ("l0 +", "cannot parse"),
                                                ("l0 + " * 50 + "1", "longer than 200")])
def test_bad_expressions(robot_variant, text, fragment):
    path = robot_variant(lambda d: set_at(d, ["joints", 1, "dh", "d"], text))
    expect_error(path, "joints[1].dh.d", fragment)


def test_allowed_expressions():
    s = {name: sp.Symbol(name, real=True) for name in ("m2", "l2", "l0", "l1")}
    assert parse_expression("m2*l2**2/12", s, source="f", key="k") == s["m2"] * s["l2"] ** 2 / 12
    assert parse_expression("-(l0 + l1)", s, source="f", key="k") == -s["l0"] - s["l1"]
    assert parse_expression("pi/2", s, source="f", key="k") == sp.pi / 2
    # floats become the exact decimal rational, ints stay integers
    assert parse_expression(0.1, s, source="f", key="k") == sp.Rational(1, 10)
    assert parse_expression("0.295", s, source="f", key="k") == sp.Rational(295, 1000)
    assert parse_expression(3, s, source="f", key="k") == sp.Integer(3)


def test_nested_integer_powers_are_bounded():
    text = "(" * 7 + "9" + "**8)" * 7
    assert len(text) < 200
    with pytest.raises(DescriptionError):
        parse_expression(text, {}, source="f.yaml", key="joints[0].dh.d")


def test_undefined_parameter_lists_defined_ones(robot_variant):
    path = robot_variant(lambda d: set_at(d, ["joints", 1, "dh", "d"], "d2 + l9"))
    error = expect_error(path, "joints[1].dh.d", "unknown name 'l9'", "defined parameters")
    for name in ("l0", "l1", "l2", "l3", "d2", "Gr"):
        assert name in error.message


def test_undefined_parameter_in_inertial(robot_variant):
    path = robot_variant(lambda d: set_at(d, ["joints", 0, "inertial", "mass"], "m9"))
    expect_error(path, "joints[0].inertial.mass", "unknown name 'm9'", "m1")


def test_parameter_defined_but_unused(robot_variant):
    def mutate(d):
        d["parameters"]["spare"] = {"value": 1.0, "unit": "m"}

    expect_error(robot_variant(mutate), "parameters", "never used", "spare")


def test_parameter_used_only_in_dynamics_is_used(robot_variant):
    # h appears only in the centre of mass of link 2: it is used
    robot = load_description(robot_variant())
    assert "h" in robot.parameter_defaults


# --------------------------------------------------------------------------
# friction, drives, limits, units


def test_negative_coulomb_friction(robot_variant):
    path = robot_variant(lambda d: set_at(d, ["joints", 0, "friction"], {"coulomb": -0.1}))
    expect_error(path, "joints[0].friction.coulomb", "must not be negative")


def test_negative_coulomb_friction_in_pair(robot_variant):
    path = robot_variant(lambda d: set_at(d, ["joints", 1, "friction"], {"coulomb": [0.2, -0.1]}))
    expect_error(path, "joints[1].friction.coulomb", "must not be negative")


def test_negative_viscous_friction(robot_variant):
    path = robot_variant(lambda d: set_at(d, ["joints", 2, "friction"], {"viscous": -0.05}))
    expect_error(path, "joints[2].friction.viscous", "must not be negative")


def test_friction_is_read(robot_variant):
    robot = load_description(
        robot_variant(lambda d: set_at(d, ["joints", 1, "friction"], {"viscous": 0.5, "coulomb": [0.25, 0.75]})))
    f = robot.joints[1].friction
    assert (f.viscous, f.coulomb_positive, f.coulomb_negative) == (
        sp.Rational(1, 2), sp.Rational(1, 4), sp.Rational(3, 4))


@pytest.mark.parametrize("ratio", [0, -65.5])
def test_gear_ratio_not_positive(robot_variant, ratio):
    def mutate(d):
        d["joints"][1]["drive"] = dict(d["joints"][1]["drive"], gear_ratio=ratio)

    expect_error(robot_variant(mutate), "joints[1].drive.gear_ratio", "must be positive")


def test_torque_constant_without_resistance(robot_variant):
    def mutate(d):
        drive = dict(d["joints"][0]["drive"])
        del drive["resistance"]
        d["joints"][0]["drive"] = drive

    expect_error(robot_variant(mutate), "joints[0].drive.resistance", "torque_constant", "resistance")


def test_resistance_without_torque_constant(robot_variant):
    def mutate(d):
        drive = dict(d["joints"][0]["drive"])
        del drive["torque_constant"], drive["back_emf_constant"]
        d["joints"][0]["drive"] = drive

    expect_error(robot_variant(mutate), "joints[0].drive.torque_constant", "torque_constant", "resistance")


def test_drive_without_electrical_data(robot_variant):
    def mutate(d):
        d["joints"][0]["drive"] = {"rotor_inertia": "Jm", "gear_ratio": "Gr"}
        for j in d["joints"][1:]:
            j["drive"] = {"rotor_inertia": "Jm", "gear_ratio": "Gr", "rotor_damping": "Bm"}
        for name in ("Kt", "Ra", "La"):
            del d["parameters"][name]

    robot = load_description(robot_variant(mutate))
    assert robot.joints[0].drive is not None
    assert not robot.joints[0].drive.has_electrical


def test_prismatic_joint_without_limits(robot_variant):
    def mutate(d):
        d["joints"][2]["type"] = "prismatic"
        d["joints"][2]["dh"] = {"a": "l2", "alpha": 0, "d": "q", "theta": 0}
        del d["joints"][2]["limits"]

    expect_error(robot_variant(mutate), "joints[2].limits", "prismatic joint needs position limits")


def test_revolute_default_limits(robot_variant):
    robot = load_description(robot_variant(lambda d: delete_at(d, ["joints", 0, "limits"])))
    assert (robot.joints[0].limits.lower, robot.joints[0].limits.upper) == (-math.pi, math.pi)


@pytest.mark.parametrize("position", [[1.0, 1.0], [2.0, -1.0]])
def test_lower_not_below_upper(robot_variant, position):
    path = robot_variant(lambda d: set_at(d, ["joints", 0, "limits", "position"], position))
    expect_error(path, "joints[0].limits.position", "must be below upper limit")


def test_limits_with_pi_expressions(robot_variant):
    robot = load_description(robot_variant(lambda d: set_at(d, ["joints", 0, "limits", "position"], ["-2*pi", "2*pi"])))
    assert robot.joints[0].limits.upper == pytest.approx(2 * math.pi, abs=1e-15)


@pytest.mark.parametrize("field", ["velocity", "effort"])
def test_velocity_and_effort_limits_positive(robot_variant, field):
    path = robot_variant(lambda d: set_at(d, ["joints", 0, "limits", field], -1))
    expect_error(path, f"joints[0].limits.{field}", "must be positive")


@pytest.mark.parametrize(("unit_key", "unit"), [("length", "mm"), ("angle", "deg"), ("mass", "g")])
def test_units_not_si(robot_variant, unit_key, unit):
    path = robot_variant(lambda d: set_at(d, ["units", unit_key], unit))
    expect_error(path, f"units.{unit_key}", "only SI units")


def test_units_unknown_quantity(robot_variant):
    expect_error(robot_variant(lambda d: set_at(d, ["units", "force"], "N")),
                 "units.force", "unknown quantity")


def test_task_space_invalid(robot_variant):
    expect_error(robot_variant(lambda d: set_at(d, ["task_space"], ["x", "w"])),
                 "task_space[1]", "must be one of")
    expect_error(robot_variant(lambda d: set_at(d, ["task_space"], ["x", "x"])),
                 "task_space", "once")


def test_too_many_joints(robot_variant):
    def mutate(d):
        joint = d["joints"][2]
        d["joints"] = []
        for i in range(13):
            j = dict(joint, name=f"j{i}")
            d["joints"].append(j)

    expect_error(robot_variant(mutate), "joints", "at most 12 joints")


@pytest.mark.parametrize(
    ("dotted", "value", "key"),
    [
        (["joints", 0, "inertial", "mass"], "m1 + 1/zz", "joints[0].inertial.mass"),
        (["joints", 0, "friction"], {"viscous": "zz**-1"}, "joints[0].friction.viscous"),
    ],
)
def test_infinite_at_default_parameters(robot_variant, dotted, value, key):
    def mutate(d):
        d["parameters"]["zz"] = 0.0
        set_at(d, dotted, value)

    expect_error(robot_variant(mutate), key, "non-finite")


def test_dh_entry_infinite_at_defaults(robot_variant):
    def mutate(d):
        d["parameters"]["zz"] = 0.0
        d["joints"][1]["dh"]["d"] = "d2 + 1/zz"

    expect_error(robot_variant(mutate), "joints[1].dh.d", "non-finite")


def test_duplicate_yaml_key(tmp_path):
    text = (ROBOTS_DIR / "planar2r.yaml").read_text().replace("  m2: {value: 1.0, unit: kg}\n",
                                                              "  m2: {value: 1.0, unit: kg}\n  m2: 2.0\n")
    path = tmp_path / "dup.yaml"
    path.write_text(text)
    expect_error(path, "m2", "duplicate key", "line")


def test_parameter_names_differing_only_in_case(robot_variant):
    def mutate(d):
        d["parameters"]["M1"] = 1.0
        d["joints"][0]["inertial"]["mass"] = "m1 + M1"

    expect_error(robot_variant(mutate), "parameters.M1", "only in case")


def test_parameter_default_in_exponent_notation_written_as_text(tmp_path):
    text = (ROBOTS_DIR / "planar2r.yaml").read_text().replace("I1: {value: 0.125,", "I1: {value: 1.25e-1,")
    path = tmp_path / "exp.yaml"
    path.write_text(text)
    assert load_description(path).parameter_defaults["I1"] == 0.125


def test_benchmark_panda_description_loads():
    """The 7-DOF benchmark robot (kept out of robots/ until its derivation
    fits the CI budget) is a valid description with physical inertias."""
    desc = load_description(ROBOTS_DIR.parent / "benchmarks" / "robots" / "panda.yaml")
    assert desc.dof == 7 and desc.convention == "modified"
    assert desc.joints[6].inertial.mass == pytest.approx(0.735522)
