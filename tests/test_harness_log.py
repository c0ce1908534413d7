"""The harness's buffered log (sfunctions/csv_log.h): the bytes printf
would write, the decimated rows equal to the every-step log's, and the rows
kept up to the step a run stops at."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from generator.describe.overlay import plain_description
from generator.emit.toolchain import OPTIMISE_FLAGS, STRICT_FLAGS, c_compiler
from generator.simulate.config import harness_config
from generator.simulate.runner import build_harness
from generator.simulate.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ("thesis/pid_long_free", "thesis/pid_pwm_5khz_fast", "adaptive/ctc_payload_rls", "thesis/ctc_circle")

pytestmark = pytest.mark.xdist_group("harness_log")

# The oracle is glibc's snprintf: random bit patterns, decimals of every
# magnitude, whole numbers and values on a rounding tie, at 9 and 12 digits.
DRIVER = r"""
#include "csv_log.h"
#include <stdlib.h>
static uint64_t state = 20240601u;
static uint64_t next(void)
{
    uint64_t z = (state += UINT64_C(0x9E3779B97F4A7C15));
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}
static csv_log table;
int main(int argc, char **argv)
{
    const long n = argc > 1 ? atol(argv[1]) : 0;
    static const unsigned char digits[3] = {CSV_G9, CSV_G12, CSV_INT};
    char ours[64], theirs[64];
    long i, bad = 0;
    FILE *f = fopen(argv[2], "w"), *g = fopen(argv[3], "w");
    csv_log_open(&table, f, digits, 3, 0);
    for (i = 0; i < n; ++i) {
        uint64_t u = next();
        double x, *row;
        int d = (i & 8) ? 9 : 12;
        switch (i % 4) {
        case 0: memcpy(&x, &u, sizeof x); break;
        case 1: x = ((double)(u >> 11) / 9007199254740992.0 - 0.5) * pow(10.0, (double)(next() % 60) - 30.0); break;
        case 2: x = (double)(int64_t)(u % 2000000000000u) * pow(10.0, (double)(next() % 40) - 25.0); break;
        default: x = ((double)(u % 100000u) + 0.5) * pow(10.0, -(double)(next() % 12)); break;
        }
        snprintf(theirs, sizeof theirs, "%.*g", d, x);
        csv_format_g(ours, x, d);
        if (strcmp(ours, theirs) != 0) {
            if (bad < 5) printf("%.17g at %d digits: %s, printf %s\n", x, d, ours, theirs);
            ++bad;
        }
        row = csv_log_row(&table);
        row[0] = x;
        row[1] = -x / 3.0;
        row[2] = (double)(int)(u % 64u);
        fprintf(g, "%.9g,%.12g,%d\n", x, -x / 3.0, (int)(u % 64u));
    }
    csv_log_close(&table);
    fclose(g);
    printf("%ld differ\n", bad);
    return bad != 0;
}
"""


def test_format_is_printfs(tmp_path: Path) -> None:
    """csv_format_g and the buffered rows (past one buffer's fill) give printf's bytes."""
    compiler = c_compiler()
    if compiler is None:
        pytest.skip("no C compiler")
    (tmp_path / "driver.c").write_text(DRIVER)
    exe = tmp_path / "driver"
    subprocess.run([compiler, *STRICT_FLAGS, *OPTIMISE_FLAGS, f"-I{ROOT / 'sfunctions'}", str(tmp_path / "driver.c"),
                    "-o", str(exe), "-lm"], check=True)
    ours, theirs = tmp_path / "ours.csv", tmp_path / "printf.csv"
    result = subprocess.run([str(exe), "400000", str(ours), str(theirs)], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout
    assert ours.read_bytes() == theirs.read_bytes()


def _config(name: str, tmp_path: Path, **changes: str) -> tuple[Path, Path]:
    scenario = load_scenario(ROOT / "scenarios" / f"{name}.yaml")
    lines = [line for line in harness_config(scenario) if line.split()[0] not in changes]
    lines += [f"{key} {value}" for key, value in changes.items()]
    config = tmp_path / f"{name.replace('/', '_')}-{'-'.join(changes.values()) or 'default'}.cfg"
    config.write_text("\n".join(lines) + "\n")
    return build_harness(plain_description(scenario.robot)), config


def _run(binary: Path, config: Path) -> tuple[int, bytes, str]:
    log = config.with_suffix(".csv")
    result = subprocess.run([str(binary), str(config), str(log)], capture_output=True, text=True)
    return result.returncode, log.read_bytes(), result.stderr


@pytest.mark.parametrize("name", SCENARIOS)
def test_log_equals_the_printf_path(name: str, tmp_path: Path) -> None:
    """The log's bytes equal those of the build whose every value goes
    through snprintf (the fprintf of every column before the buffer)."""
    binary, config = _config(name, tmp_path, t_end="0.6")
    scenario = load_scenario(ROOT / "scenarios" / f"{name}.yaml")
    reference = build_harness(plain_description(scenario.robot), flags=(*OPTIMISE_FLAGS, "-DCSV_LOG_PRINTF"))
    assert reference != binary
    ours, theirs = _run(binary, config), _run(reference, config)
    assert ours[0] == theirs[0] == 0
    assert ours[1].count(b"\n") > 100
    assert ours[1] == theirs[1]


def test_decimated_rows_are_every_kth_row(tmp_path: Path) -> None:
    """log_every 7 gives the every-step log's rows 7 apart, to the last digit."""
    binary, every = _config("thesis/pid_long_free", tmp_path, t_end="0.25", log_every="1")
    _, seventh = _config("thesis/pid_long_free", tmp_path, t_end="0.25", log_every="7")
    status_1, log_1, _ = _run(binary, every)
    status_7, log_7, _ = _run(binary, seventh)
    assert status_1 == status_7 == 0
    rows_1, rows_7 = log_1.splitlines(), log_7.splitlines()
    assert rows_1[0] == rows_7[0]  # the header
    assert len(rows_1) == 2501 + 1 and len(rows_7) == 2500 // 7 + 1 + 1
    assert rows_7[1:] == rows_1[1::7]


def test_a_diverging_run_keeps_its_rows(tmp_path: Path) -> None:
    """A run that diverges (exit 3) or loses tracking (exit 5) keeps every
    row up to that step: the buffer is written on those exits too."""
    binary, full = _config("thesis/pid_long_free", tmp_path, t_end="0.5", log_every="3")
    _, diverging = _config("thesis/pid_long_free", tmp_path, t_end="0.5", log_every="3", bounds="1000.0 0.3")
    _, losing = _config("thesis/pid_long_free", tmp_path, t_end="0.5", log_every="3", max_tracking_error="1e-04")
    whole = _run(binary, full)[1].splitlines()
    for config, status, words in ((diverging, 3, "diverged"), (losing, 5, "lost tracking")):
        code, log, message = _run(binary, config)
        assert code == status and words in message
        rows = log.splitlines()
        stop = float(message.split("t = ")[1].split()[0])
        assert 10 < len(rows) < len(whole)
        # every row logged before the stop is the full run's; the tracking loss logs its own step too
        kept = rows[1:] if status == 3 else rows[1:-1]
        assert kept == whole[1:1 + len(kept)]
        assert abs(float(rows[-1].split(b",")[0]) - stop) <= (3.0 if status == 3 else 0.0) * 1e-4 + 1e-9
