"""Generated blocks: headers and struct layout (generated/<robot>/<robot>_blocks.[ch]).

* the sizes and status macros of the header;
* the ctypes mirrors of tests/cblocks.py equal the C structs (sizeof and
  offsetof of every field, with every compiler);
* the blocks compile with the strict flags, export only prefixed symbols
  and include only <math.h> and our own headers.
"""

from __future__ import annotations

import ctypes
import re
import subprocess

import pytest

from .blockhelpers import (
    ROBOTS, OK, UNREACHABLE, BAD_INPUT, SATURATED, DAMPED, BAD_TIMING, DIFFERENCE, TUSTIN, PATH_LINE,
    PATH_CIRCLE,
)
from .cblocks import GENERATED, layout_entries, layout_probe_source
from .ckernels import OPTIMISE_FLAGS, STRICT, compile_library, compilers


EXPECTED_NTP = {"enp3dof": 3, "planar2r": 2, "scara": 3, "puma560": 3}


# --------------------------------------------------------- headers, layout


@pytest.mark.parametrize("robot", ROBOTS)
def test_header_sizes_and_status_codes(blocks, desc, robot):
    b = blocks(robot)
    d = desc(robot)
    assert b.nq == d.dof
    assert b.np == len(d.parameters)
    assert b.ntp == EXPECTED_NTP[robot]
    assert b.max_via == 16
    codes = {name: b.macros[name] for name in ("OK", "SINGULAR", "UNREACHABLE", "LIMITS", "NOT_CONVERGED",
                                               "NOT_POSITIVE", "BAD_INPUT", "SATURATED", "DAMPED", "BAD_TIMING")}
    assert (codes["OK"], codes["UNREACHABLE"], codes["BAD_INPUT"]) == (OK, UNREACHABLE, BAD_INPUT)
    assert (codes["SATURATED"], codes["DAMPED"], codes["BAD_TIMING"]) == (SATURATED, DAMPED, BAD_TIMING)
    assert len(set(codes.values())) == len(codes), codes
    assert (b.macros["DPID_DIFFERENCE"], b.macros["DPID_TUSTIN"]) == (DIFFERENCE, TUSTIN)
    assert (b.macros["PATH_LINE"], b.macros["PATH_CIRCLE"]) == (PATH_LINE, PATH_CIRCLE)


@pytest.mark.parametrize("compiler", compilers())
@pytest.mark.parametrize("robot", ROBOTS)
def test_struct_mirrors_equal_the_c_layout(tmp_path, blocks, robot, compiler):
    """sizeof and offsetof of every field of every block struct, as the compiler lays them out."""
    b = blocks(robot)
    entries = layout_entries(robot, b.S)
    source = tmp_path / "probe.c"
    source.write_text(layout_probe_source(robot, entries))
    lib = ctypes.CDLL(str(compile_library([source], [GENERATED / robot], tmp_path / "probe.so", compiler)))
    count = ctypes.c_size_t.in_dll(lib, "probe_layout_count").value
    assert count == len(entries)
    values = (ctypes.c_size_t * count).in_dll(lib, "probe_layout")
    wrong = [(what, c_value, py_value) for (_, what, py_value), c_value in zip(entries, values)
             if c_value != py_value]
    assert not wrong, wrong


@pytest.mark.parametrize("compiler", compilers())
@pytest.mark.parametrize("robot", ROBOTS)
def test_blocks_compile_strictly_and_export_only_prefixed_symbols(tmp_path, robot, compiler):
    folder = GENERATED / robot
    obj = tmp_path / "blocks.o"
    cmd = [compiler, *STRICT, *OPTIMISE_FLAGS, "-c", str(folder / f"{robot}_blocks.c"), "-I", str(folder), "-o", str(obj)]
    result = subprocess.run(cmd, capture_output=True, text=True)
    assert result.returncode == 0 and result.stderr == "", result.stderr
    symbols = subprocess.run(["nm", "-g", "--defined-only", str(obj)], capture_output=True, text=True,
                             check=True).stdout.split()[2::3]
    assert f"{robot}_pd_step" in symbols and f"{robot}_task_traj_step" in symbols
    assert all(s.startswith(f"{robot}_") for s in symbols), symbols
    for path in (folder / f"{robot}_blocks.c", folder / f"{robot}_blocks.h"):
        text = path.read_text()
        includes = set(re.findall(r"#include\s*(\S+)", text))
        assert includes <= {"<math.h>", f'"{robot}_model.h"', f'"{robot}_blocks.h"', '"robogen_numeric.h"'}, includes
        for banned in ("malloc", "free(", "printf", "M_PI"):
            assert banned not in text, f"{banned} in {path.name}"
