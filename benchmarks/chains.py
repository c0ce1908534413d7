"""Synthetic n-DOF serial arms for the generation scaling study.

``chain_yaml(n)`` is a deterministic robot description (``robots/README.md``
schema) of a plausible general nR arm: modified DH, all joints revolute,
twists alternating -pi/2, +pi/2 after the first joint (as a general 6R or
the Panda's 7R), non-zero link lengths and offsets as named parameters,
and on every link a mass, a centre of mass off every axis and a full
inertia tensor (a principal tensor of a box, rotated off the link axes),
viscous and Coulomb friction and a geared drive. The numbers come from a
seeded generator, so ``chain7.yaml`` is the same file on every machine.

    python benchmarks/chains.py [--out build/chains] [--dof 2-10]

writes ``chain<n>.yaml`` files (never into ``robots/``).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_OUT = ROOT / "build" / "chains"


def _rotation(rng: np.random.Generator) -> np.ndarray:
    """A rotation by 0.3 to 0.9 rad about a random axis (Rodrigues)."""
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    angle = rng.uniform(0.3, 0.9)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)


def _number(x: float, digits: int = 6) -> str:
    """A short YAML float (PyYAML reads plain decimals, not bare exponents)."""
    text = f"{x:.{digits}g}"
    if "e" in text or "E" in text:
        text = f"{x:.{digits + 8}f}".rstrip("0")
    return text if "." in text else text + ".0"


def chain_yaml(n: int) -> str:
    """The description of the n-joint chain (2 <= n <= 12) as YAML text."""
    if not 2 <= n <= 12:
        raise ValueError(f"chains have 2 to 12 joints, not {n}")
    rng = np.random.default_rng(1000 + n)
    lines = [
        f"# Synthetic {n}-DOF serial arm for the generation scaling study",
        "# (benchmarks/chains.py; deterministic, not a real robot).",
        f"name: chain{n}",
        f"title: Synthetic {n}R arm (scaling study)",
        "dh_convention: modified",
        "units: {length: m, angle: rad, mass: kg}",
        "parameters:",
    ]
    lengths: list[tuple[str, str]] = []  # (a, d) entries of each row
    for i in range(1, n + 1):
        # a_{i-1} (none for the first row) and d_i: a few cm to a few dm
        a_name = f"a{i - 1}" if i > 1 else None
        d_name = f"d{i}"
        if a_name:
            lines.append(f"  {a_name}: {{value: {_number(rng.uniform(0.04, 0.3), 4)}, unit: m}}")
        lines.append(f"  {d_name}: {{value: {_number(rng.uniform(0.05, 0.35), 4)}, unit: m}}")
        lengths.append((a_name or "0", d_name))
    lines.append(f"  d_tool: {{value: {_number(rng.uniform(0.05, 0.12), 4)}, unit: m}}")
    lines.append("  g0: {value: 9.81, unit: m/s^2}")
    lines += ["gravity: [0, 0, -g0]", "tool: {xyz: [0, 0, d_tool]}", "joints:"]
    for i in range(1, n + 1):
        alpha = "0" if i == 1 else ("-pi/2" if i % 2 == 0 else "pi/2")
        a, d = lengths[i - 1]
        mass = 4.0 * (0.75 ** (i - 1)) + 0.3
        com = rng.uniform(-0.06, 0.06, 3)
        # principal moments of a box of this mass, sides 0.06 to 0.25 m
        sides = rng.uniform(0.06, 0.25, 3)
        principal = mass / 12 * np.array([sides[1] ** 2 + sides[2] ** 2, sides[0] ** 2 + sides[2] ** 2,
                                          sides[0] ** 2 + sides[1] ** 2])
        rot = _rotation(rng)
        inertia = rot @ np.diag(principal) @ rot.T
        lo = float(rng.uniform(2.4, 3.0))
        gear = float(rng.uniform(50, 120))
        lines += [
            f"  - name: joint{i}",
            "    type: revolute",
            f"    dh: {{a: {a}, alpha: {alpha}, d: {d}, theta: q}}",
            f"    limits: {{position: [{_number(-lo, 4)}, {_number(lo, 4)}]}}",
            "    inertial:",
            f"      mass: {_number(mass, 4)}",
            f"      com: [{', '.join(_number(c, 4) for c in com)}]",
            "      inertia: {" + ", ".join(
                f"{key}: {_number(inertia[r, c], 6)}"
                for key, (r, c) in (("xx", (0, 0)), ("yy", (1, 1)), ("zz", (2, 2)),
                                    ("xy", (0, 1)), ("xz", (0, 2)), ("yz", (1, 2)))) + "}",
            f"    friction: {{viscous: {_number(rng.uniform(0.01, 0.2), 3)}, "
            f"coulomb: [{_number(rng.uniform(0.05, 0.5), 3)}, {_number(rng.uniform(0.05, 0.5), 3)}]}}",
            f"    drive: {{rotor_inertia: {_number(rng.uniform(2.0, 40.0), 3)}e-6, gear_ratio: {_number(gear, 4)}, "
            f"rotor_damping: {_number(rng.uniform(0.05, 1.5), 3)}e-3}}",
        ]
    return "\n".join(lines) + "\n"


def write_chain(n: int, folder: Path = DEFAULT_OUT) -> Path:
    """Write ``folder/chain<n>.yaml`` (only when its text changed); returns the path."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"chain{n}.yaml"
    text = chain_yaml(n)
    if not path.is_file() or path.read_text() != text:
        path.write_text(text)
    return path


def parse_range(text: str) -> list[int]:
    """``"2-10"``, ``"3,5,7"`` or ``"6"`` -> list of joint counts."""
    values: list[int] = []
    for part in text.split(","):
        part = part.strip()
        if "-" in part:
            lo, hi = (int(x) for x in part.split("-", 1))
            values.extend(range(lo, hi + 1))
        elif part:
            values.append(int(part))
    return values


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="output folder (default build/chains)")
    parser.add_argument("--dof", default="2-10", help="joint counts, e.g. 2-10 or 3,6,9")
    args = parser.parse_args(argv)
    if args.out.resolve() == (ROOT / "robots").resolve():
        parser.error("synthetic chains do not belong in robots/")
    for n in parse_range(args.dof):
        print(write_chain(n, args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
