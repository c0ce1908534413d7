"""Generated kernels a person can read (issue #10, section 4).

On the committed files of every robot: each kernel binds the parameters it
uses by name at its top (``const double Gr = p[ENP3DOF_P_GR];``, in
declaration order) and never indexes ``p`` after that; sines and cosines are
named after their joints (``robogen_sincos(q[0], &s1, &c1)``, ``c23`` = cos(q2 + q3)) and
each name is checked against its definition numerically; no kernel line
passes 100 columns; and no operation count has grown past the committed
baseline (tests/operation_baseline.json). The naming rules themselves are
tested on small inputs, including the parameter names they forbid.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from generator.describe import load_description
from generator.describe.names import parameter_name_problem
from generator.emit.kernels import SYMBOLIC_KERNELS
from generator.emit.pipeline import specialised_prefix
from generator.emit.plan import plan_kernel
from generator.emit.printer import KernelPrinter, wrap_statement
from generator.emit.trig import reduce_trig
from generator.errors import DescriptionError

ROOT = Path(__file__).resolve().parents[1]
ROBOTS = ROOT / "robots"
GENERATED = ROOT / "generated"
NAMES = sorted(p.stem for p in ROBOTS.glob("*.yaml"))
BASELINE = Path(__file__).with_name("operation_baseline.json")
WIDTH = 100

_BINDING = re.compile(r"    const double (\w+) = p\[(\w+)\];\Z")
_TRIG = re.compile(r"[sc](m?[0-9][0-9mo_]*)\Z")


def _emitted(path: Path) -> list[str]:
    """The kernels of a model file emitted from expressions (MANIFEST.json
    lists them; the others are written in the template)."""
    manifest = json.loads((path.parent / "MANIFEST.json").read_text())
    kernels = manifest["specialised"]["kernels"] if "_fixed_" in path.name else manifest["kernels"]
    names = [k for k, v in kernels.items() if v["operations"] is not None]
    assert set(names) <= set(SYMBOLIC_KERNELS)
    return names


def _kernels(path: Path, prefix: str) -> dict[str, tuple[list[str], list[str]]]:
    """kernel name -> (doc comment and prototype lines, body lines between the braces)."""
    lines = path.read_text().splitlines()
    found = {}
    for name in _emitted(path):
        head = f"void {prefix}_{name}("
        starts = [i for i, line in enumerate(lines) if line.startswith(head)]
        assert len(starts) == 1, f"{path.name}: {name} defined {len(starts)} times"
        start = starts[0]
        brace = lines.index("{", start)
        end = lines.index("}", brace)
        doc = max(i for i in range(start) if lines[i] == "/**")
        found[name] = (lines[doc:brace], lines[brace + 1:end])
    return found


def _statements(body: list[str]) -> list[str]:
    """The body's statements, continuation lines joined."""
    text = " ".join(line.strip() for line in body)
    return [s.strip() for s in text.split(";") if s.strip()]


def _angle(name: str, dof: int) -> list[int] | None:
    """Integer coefficients per joint of a trigonometric name (None for a
    name with a numeric offset, ``_o<k>``)."""
    angle = _TRIG.match(name).group(1)
    if "_o" in angle:
        return None
    tokens = angle.split("_") if dof >= 10 else re.findall(r"m?[0-9]", angle)
    coefficients = [0] * dof
    for token in tokens:
        joint = int(token.lstrip("m"))
        assert 1 <= joint <= dof, f"{name}: no joint {joint}"
        coefficients[joint - 1] += -1 if token.startswith("m") else 1
    return coefficients


def _variants(name: str):
    desc = load_description(ROBOTS / f"{name}.yaml")
    folder = GENERATED / name
    return desc, [(folder / f"{name}_model.c", folder / f"{name}_model.h", name, False),
                  (folder / f"{name}_fixed_model.c", folder / f"{name}_fixed_model.h",
                   specialised_prefix(name), True)]


@pytest.mark.parametrize("name", NAMES)
def test_parameters_are_bound_by_name_in_declaration_order(name):
    desc, variants = _variants(name)
    order = [p.name for p in desc.parameters]
    for source, header, prefix, fixed in variants:
        macros = dict(re.findall(rf"^#define ({prefix.upper()}_P_\w+) (\d+)", header.read_text(), flags=re.M))
        kernels = _kernels(source, prefix)
        assert set(kernels) >= {"mass_matrix", "jacobian", "inverse_dynamics"}
        bound_anywhere = 0
        for kernel, (_, body) in kernels.items():
            lines = [line for line in body if not line.startswith("    (void)")]
            bindings = []
            while lines and _BINDING.match(lines[0]):
                bindings.append(_BINDING.match(lines[0]).groups())
                lines.pop(0)
            rest = "\n".join(lines)
            assert "p[" not in rest, f"{source.name} {kernel}: p indexed after the bindings"
            names = [n for n, _ in bindings]
            for local, macro in bindings:
                assert macro == f"{prefix.upper()}_P_{local.upper()}", (kernel, local, macro)
                assert macros[macro] == str(order.index(local)), (kernel, macro)
            assert names == sorted(names, key=order.index), f"{kernel}: not in declaration order"
            used = [p for p in order if re.search(rf"\b{re.escape(p)}\b", rest)]
            assert used == names, f"{source.name} {kernel}: bound {names}, used {used}"
            if fixed:
                assert not bindings, f"{source.name} {kernel}: the specialised variant binds parameters"
            bound_anywhere += len(bindings)
        if not fixed:
            assert bound_anywhere > 0


@pytest.mark.parametrize("name", NAMES)
def test_trigonometric_temporaries_are_named_after_their_joints(name):
    desc, variants = _variants(name)
    rng = np.random.default_rng(7)
    q = list(rng.uniform(-np.pi, np.pi, desc.dof))
    for source, _, prefix, _ in variants:
        checked = 0
        for kernel, (_, body) in _kernels(source, prefix).items():
            values: dict[str, float] = {}
            namespace = {"__builtins__": {}, "robogen_sin": math.sin, "robogen_cos": math.cos, "q": q}
            for statement in _statements(body):
                pair = re.fullmatch(r"robogen_sincos\(q\[([0-9]+)\], &(\w+), &(\w+)\)", statement)
                if pair:  # one call per joint angle: robogen_sincos(q[j-1], &s<j>, &c<j>)
                    joint = int(pair.group(1)) + 1
                    assert pair.group(2, 3) == (f"s{joint}", f"c{joint}"), (kernel, statement)
                    values[f"s{joint}"], values[f"c{joint}"] = math.sin(q[joint - 1]), math.cos(q[joint - 1])
                    checked += 1
                    continue
                match = re.match(r"const double (\w+) = (.*)\Z", statement)
                if not match or not (match.group(1)[0] in "sc" and _TRIG.match(match.group(1))):
                    continue
                local, definition = match.groups()
                assert re.fullmatch(r"[-+*/ ().0-9a-z_\[\]]*", definition), definition
                value = eval(definition, namespace, values)
                values[local] = value
                single = re.fullmatch(r"robogen_(sin|cos)\(q\[([0-9]+)\]\)", definition)
                if single:  # a lone direct call: s<j> = robogen_sin(q[j-1])
                    assert local == f"{single.group(1)[0]}{int(single.group(2)) + 1}", (kernel, statement)
                coefficients = _angle(local, desc.dof)
                if coefficients is None:
                    continue
                angle = sum(k * qi for k, qi in zip(coefficients, q))
                expected = math.sin(angle) if local[0] == "s" else math.cos(angle)
                assert value == pytest.approx(expected, abs=1e-12), (source.name, kernel, statement)
                checked += 1
            assert not re.search(r"\b[sc]0\b", "\n".join(body)), f"{kernel}: joints are numbered from 1"
        assert checked > 0


@pytest.mark.parametrize("name", NAMES)
def test_kernel_lines_fit_in_100_columns(name):
    _, variants = _variants(name)
    for source, header, prefix, _ in variants:
        for kernel, (prototype, body) in _kernels(source, prefix).items():
            for line in prototype + body:
                assert len(line) <= WIDTH, f"{source.name} {kernel}: {len(line)} columns: {line[:60]}..."
        for kernel, (prototype, _) in _kernels_in_header(header, prefix).items():
            for line in prototype:
                assert len(line) <= WIDTH, f"{header.name} {kernel}: {len(line)} columns"


def _kernels_in_header(header: Path, prefix: str) -> dict[str, tuple[list[str], None]]:
    lines = header.read_text().splitlines()
    found = {}
    for name in _emitted(header):
        starts = [i for i, line in enumerate(lines) if line.startswith(f"void {prefix}_{name}(")]
        if starts:
            end = next(i for i in range(starts[0], len(lines)) if lines[i].endswith(";"))
            doc = max(i for i in range(starts[0]) if lines[i] == "/**")
            found[name] = (lines[doc:end + 1], None)
    return found


@pytest.mark.parametrize("name", NAMES)
def test_operation_counts_do_not_exceed_the_baseline(name):
    baseline = json.loads(BASELINE.read_text())[name]
    manifest = json.loads((GENERATED / name / "MANIFEST.json").read_text())
    for variant, kernels in (("runtime", manifest["kernels"]), ("specialised", manifest["specialised"]["kernels"])):
        totals = {k: v["operations"]["total"] for k, v in kernels.items() if v["operations"]}
        assert set(totals) == set(baseline[variant]), "kernels changed: update tests/operation_baseline.json"
        grown = {k: (baseline[variant][k], t) for k, t in totals.items() if t > baseline[variant][k]}
        assert not grown, f"{name} {variant}: operation counts grew (baseline, now): {grown}"


# ------------------------------------------------------------- the rules


def test_trig_names_follow_the_joints():
    q1, q2, q3 = sp.symbols("q1 q2 q3")
    entries = [sp.sin(q1), sp.cos(q2 + q3), sp.sin(2 * q2), sp.cos(q1 - q2), sp.sin(q1 + q2 + q3)]
    prelude, reduced, names = reduce_trig(entries, [q1, q2, q3])
    printed = [names[s] for s in reduced[:2]] + [names[reduced[2]], names[reduced[3]], names[reduced[4]]]
    assert printed == ["s1", "c23", "s22", "c1m2", "s123"]
    assert set(names) == {s for s, _ in prelude}
    angles = sp.symbols("q1:13")
    _, reduced, names = reduce_trig([sp.sin(angles[0] + angles[9]), sp.cos(angles[11]),
                                     sp.sin(angles[0] + angles[1])], angles)
    assert [names[e] for e in reduced] == ["s1_10", "c12", "s1_2"]  # ten joints or more: separated
    _, reduced, names = reduce_trig([sp.sin(q1 + 1), sp.cos(q1 + 2)], [q1, q2, q3])
    assert sorted(names[e] for e in reduced) == ["c1_o2", "s1_o1"]


@pytest.mark.parametrize("bad", ["x0", "x12", "s1", "c23", "s1m2", "c1_10", "s1_o1", "sm1_o1",
                                 "M_E", "FP_NAN", "HUGE", "planar2r_sign", "PLANAR2R_NQ"])
def test_parameter_names_that_would_clash_are_rejected(bad):
    assert parameter_name_problem(bad, "planar2r") is not None


@pytest.mark.parametrize("good", ["l1", "lc2", "Gr", "h", "c", "s", "x", "cm", "sigma", "d_tool", "x_0",
                                  "mass2", "Ma"])
def test_ordinary_parameter_names_are_accepted(good):
    assert parameter_name_problem(good, "planar2r") is None


def test_description_rejects_a_parameter_named_like_a_temporary(tmp_path):
    text = (ROBOTS / "planar2r.yaml").read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("  l2: {value: 0.8, unit: m}\n", "  l2: {value: 0.8, unit: m}\n  c2: 0.3\n"))
    with pytest.raises(DescriptionError, match="temporary"):
        load_description(bad)


def test_bindings_use_the_parameter_names_and_clashes_are_refused():
    m, length, x = sp.symbols("m length x")
    matrix = sp.Matrix([m * sp.sin(x), m * length * x])
    bind = {"p": [("m", "R_P_M"), ("length", "R_P_LENGTH")]}
    plan = plan_kernel("k", matrix, {"q": [x], "p": [m, length]}, prefix="r", doc="", unit="", bind=bind)
    assert [(b.target, b.expression) for b in plan.bindings] == [("m", "p[R_P_M]"), ("length", "p[R_P_LENGTH]")]
    assert [a.expression for a in plan.outputs] == ["m*s1", "length*m*q[0]"]
    only_m = plan_kernel("k", sp.Matrix([m * x]), {"q": [x], "p": [m, length]}, prefix="r", doc="", unit="",
                         bind=bind)
    assert [b.target for b in only_m.bindings] == ["m"]  # only what the kernel uses
    with pytest.raises(ValueError, match="s1"):
        plan_kernel("k", matrix, {"q": [x], "p": [m, length]}, prefix="r", doc="", unit="",
                    bind={"p": [("s1", "R_P_S1"), ("length", "R_P_LENGTH")]})


def test_wrapping_keeps_the_text_and_the_width():
    symbols = sp.symbols("x0:40")
    expr = sum(symbols[i] * symbols[i + 1] * (symbols[i + 2] - symbols[i + 3]) for i in range(0, 36, 2))
    expr += sp.atan2(symbols[0] * symbols[1] + symbols[2], symbols[3] - symbols[4])
    text = KernelPrinter({s: str(s) for s in symbols}, "r").doprint(expr)
    product = "*".join(str(s) for s in symbols * 3)
    for expression in (text, product, "x0"):
        lines = wrap_statement("    const double x99 = ", expression)
        assert all(len(line) <= WIDTH for line in lines), lines
        assert lines == wrap_statement("    const double x99 = ", expression)
        joined = "".join(line.strip() for line in lines)
        assert joined.replace(" ", "") == ("const double x99 = " + expression + ";").replace(" ", "")
        assert all(line.startswith("        ") for line in lines[1:])
    assert len(wrap_statement("    out[0] = ", text)) > 1
