"""The kernels' trigonometry (robogen_sincos in templates/common/robogen_numeric.h).

The oracle is mpmath at 50 digits, not libm and not our code: the
coefficients are fitted again here and must be the header's, and the
compiled header (gcc and clang, both flag sets of the benchmark) is measured
in ulps against mpmath's sine and cosine.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import mpmath as mp
import numpy as np
import pytest

from generator.emit.printer import declaration_lines

ROOT = Path(__file__).resolve().parents[1]
HEADER = ROOT / "templates" / "common" / "robogen_numeric.h"
FLAG_SETS = (("-O3",), ("-O3", "-march=x86-64-v3", "-ffp-contract=fast"))

PROGRAM = r"""
#include <stdio.h>
#include "robogen_numeric.h"
int main(void)
{
    double x, s, c;
    while (scanf("%lf", &x) == 1) {
        robogen_sincos(x, &s, &c);
        printf("%a %a %a %a\n", s, c, robogen_sin(x), robogen_cos(x));
    }
    return 0;
}
"""


def _header_constants() -> dict[str, list[float]]:
    """The hexadecimal constants of robogen_sincos, in order of appearance."""
    text = HEADER.read_text()
    body = text[text.index("static inline void robogen_sincos"):text.index("/* sin x alone")]
    values = [float.fromhex(h) for h in re.findall(r"-?0x1\.[0-9a-f]+p[-+]?\d+", body)]
    # 2/pi, P1, P2, P3, then S (6) and C (6)
    assert len(values) == 16
    return {"reduction": values[0:4], "sin": values[4:10], "cos": values[10:16]}


def _fit(target, weight, degree: int) -> list[float]:
    """Least-squares polynomial in z = r^2 on Chebyshev nodes of [0, pi/4],
    weighted to the relative error, at 60 digits."""
    with mp.workdps(60):
        count = 400
        nodes = [mp.pi / 4 * (1 + mp.cos(mp.pi * (k + mp.mpf(1) / 2) / count)) / 2 for k in range(count)]
        nodes = [r for r in nodes if r > mp.mpf("1e-6")]
        a = mp.matrix(len(nodes), degree + 1)
        b = mp.matrix(len(nodes), 1)
        for i, r in enumerate(nodes):
            w = weight(r)
            for j in range(degree + 1):
                a[i, j] = w * (r * r) ** j
            b[i] = w * target(r)
        return [float(c) for c in mp.lu_solve(a.T * a, a.T * b)]


def test_coefficients_are_the_fit_and_pi_split_is_exact():
    constants = _header_constants()
    sine = _fit(lambda r: (mp.sin(r) - r) / r**3, lambda r: r**3 / mp.sin(r), 5)
    cosine = _fit(lambda r: (mp.cos(r) - 1 + r * r / 2) / r**4, lambda r: r**4 / mp.cos(r), 5)
    assert constants["sin"] == sine
    assert constants["cos"] == cosine
    two_over_pi, p1, p2, p3 = constants["reduction"]
    with mp.workdps(60):
        assert two_over_pi == float(2 / mp.pi)
        # P1 and P2 hold 33 bits each (k P exact for |k| < 2^20), P3 the next 53
        for part in (p1, p2):
            mantissa = int(abs(part) / 2.0 ** (np.frexp(part)[1] - 53))
            assert mantissa % 2**20 == 0
        tail = mp.pi / 2 - mp.mpf(p1) - mp.mpf(p2) - mp.mpf(p3)
        assert abs(tail) < mp.mpf(2) ** -120


def _compiler_flags() -> list[tuple[str, tuple[str, ...]]]:
    out = []
    for compiler in ("gcc", "clang"):
        if shutil.which(compiler) is None:
            continue
        out += [(compiler, flags) for flags in FLAG_SETS]
    return out


def _ulps(values: np.ndarray, xs: np.ndarray, function) -> np.ndarray:
    errors = np.zeros(len(xs))
    with mp.workdps(50):
        for k, (v, x) in enumerate(zip(values, xs)):
            exact = function(mp.mpf(float(x)))
            if exact != 0:
                errors[k] = float(abs(mp.mpf(float(v)) - exact)) / np.spacing(abs(float(exact)))
    return errors


@pytest.fixture(scope="module")
def arguments() -> dict[str, np.ndarray]:
    rng = np.random.default_rng(20261221)
    quarter_turns = np.arange(-300, 301) * (np.pi / 2)
    return {
        "joint range": np.concatenate([rng.uniform(-4 * np.pi, 4 * np.pi, 6000), rng.uniform(-100, 100, 2000),
                                       quarter_turns, np.nextafter(quarter_turns, np.inf),
                                       np.nextafter(quarter_turns, -np.inf), rng.uniform(-1e-6, 1e-6, 500),
                                       np.array([5e-324, 1e-300, 1e-8, np.pi / 4, -np.pi / 4])]),
        "far": np.concatenate([rng.uniform(-524287.0, 524287.0, 3000), np.array([524287.99, 524288.0, 1e10])]),
    }


@pytest.mark.parametrize("compiler,flags", _compiler_flags(), ids=lambda v: v if isinstance(v, str) else " ".join(v))
def test_sincos_within_an_ulp_of_mpmath(tmp_path, arguments, compiler, flags):
    source = tmp_path / "trig.c"
    source.write_text(PROGRAM)
    binary = tmp_path / "trig"
    subprocess.run([compiler, "-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", *flags,
                    f"-I{HEADER.parent}", str(source), "-o", str(binary), "-lm"], check=True)
    limits = {"joint range": 0.8, "far": 1.1}
    for name, xs in arguments.items():
        text = "\n".join(repr(float(x)) for x in xs)
        rows = subprocess.run([str(binary)], input=text, capture_output=True, text=True, check=True).stdout.split()
        table = np.array([float.fromhex(v) for v in rows]).reshape(-1, 4)
        # the single functions are the pair's values
        assert np.array_equal(table[:, 0], table[:, 2]) and np.array_equal(table[:, 1], table[:, 3])
        for column, function in ((0, mp.sin), (1, mp.cos)):
            worst = _ulps(table[:, column], xs, function).max()
            assert worst <= limits[name], f"{function.__name__} {name}: {worst:.3f} ulp"
    special = subprocess.run([str(binary)], input="0\n-0\ninf\n-inf\nnan\n", capture_output=True, text=True,
                             check=True).stdout.split()
    values = [float.fromhex(v) for v in special]
    assert values[0:2] == [0.0, 1.0] and values[4:6] == [0.0, 1.0]
    assert all(np.isnan(values[8:])), "inf and NaN give NaN"


def test_declaration_lines_pair_sine_and_cosine_of_one_argument():
    lines = declaration_lines([("s2", "robogen_sin(q[1])"), ("c2", "robogen_cos(q[1])"),
                               ("x0", "robogen_sin(q[0])*robogen_sin(q[1])"), ("c3", "robogen_cos(q[2])"),
                               ("s4", "robogen_sin(q[3])"), ("c5", "robogen_cos(q[4])"),
                               ("s6", "robogen_sin(q[5] + 1.0)"), ("c6", "robogen_cos(q[5] + 1.0)")])
    assert lines == ["    double s2, c2;",
                     "    robogen_sincos(q[1], &s2, &c2);",
                     "    const double x0 = robogen_sin(q[0])*robogen_sin(q[1]);",
                     "    const double c3 = robogen_cos(q[2]);",
                     "    const double s4 = robogen_sin(q[3]);",
                     "    const double c5 = robogen_cos(q[4]);",
                     "    double s6, c6;",
                     "    robogen_sincos(q[5] + 1.0, &s6, &c6);"]
