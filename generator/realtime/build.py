"""Compile the real-time runner of a scenario (``sfunctions/rt_runner.c``).

The runner is the harness' simulation core (``harness.c``, included) with a
paced loop around it, and the FMU's value-reference table
(:func:`generator.export.fmu.variable_table`, from the one registry
:func:`~generator.export.fmu.fmu_variables`) names the parameters it may
set. The binary sits in ``build/rt/<robot>-<digest>/rt_runner``, its folder
named by the hash of everything compiled into it, and is compiled to a
temporary name and renamed into place, as :func:`generator.simulate.runner.build_harness` does.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

from ..describe.overlay import plain_description
from ..emit.toolchain import (OPTIMISE_FLAGS, STRICT_FLAGS, BuildFailed, build_command, build_digest, c_compiler,
                              compile_and_link)
from ..export.fmu import fmu_guid, fmu_variables, variable_table
from ..native.models import model_source
from ..simulate.config import harness_config
from ..simulate.runner import SimulationError
from ..simulate.scenario import Scenario

ROOT = Path(__file__).resolve().parents[2]
SFUNCTIONS = ROOT / "sfunctions"
RUNNER_SOURCE = SFUNCTIONS / "rt_runner.c"
#: shm_open and the process-shared semaphores of the plant process: -lrt and -pthread on Linux
#: (part of libc since glibc 2.34; harmless there).
LINK_REALTIME = ("-pthread", "-lrt") if sys.platform.startswith("linux") else ("-pthread",)
#: what the runner is linked with
LIBRARIES = ("-lm", *LINK_REALTIME)


def build_runner(scenario: Scenario) -> Path:
    """The runner binary of a scenario (built when missing; cached by content hash).

    Raises:
        SimulationError: no C compiler, or the compilation failed.
    """
    plain = plain_description(scenario.robot)
    folder = model_source(plain).folder
    sources = sorted(p for p in folder.glob("*.c") if not p.name.endswith("_mex.c")) + [RUNNER_SOURCE]
    headers = sorted(folder.glob("*.h")) + sorted(SFUNCTIONS.glob("*.h")) + [SFUNCTIONS / "harness.c"]
    variables = fmu_variables(scenario)
    table = variable_table(scenario, variables, fmu_guid("\n".join(harness_config(scenario)), variables))
    compiler = c_compiler()
    if compiler is None:
        raise SimulationError("no C compiler found (install gcc)")

    def flags(include: str) -> list[str]:
        return [*STRICT_FLAGS, *OPTIMISE_FLAGS, "-DSL_LITE", f'-DH_BINDING="{plain.name}_harness.h"',
                '-DFMU_VARIABLES="fmu_variables.h"', f"-I{include}", f"-I{SFUNCTIONS}", f"-I{folder}"]

    def command(include: str, out: str) -> list[str]:  # the build in one command (its name's hash)
        return build_command(compiler, flags(include), sources, out, LIBRARIES)

    digest = build_digest(command("<table>", "OUT"), folder, sources + headers, table.encode())
    target = ROOT / "build" / "rt" / f"{plain.name}-{digest}"
    binary = target / "rt_runner"
    if binary.is_file():
        return binary
    target.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=target, prefix=".table-") as include:
        (Path(include) / "fmu_variables.h").write_text(table)
        try:
            # the same compilation one object per core, then linked
            return compile_and_link(compiler, flags(include), sources, LIBRARIES, binary)
        except BuildFailed as exc:
            raise SimulationError(f"building the real-time runner failed: {exc}") from None
