"""Instructions per call, counted by callgrind (stable on a noisy machine).

The measured program must run the code of interest inside one named C
function (for example a loop calling a kernel ``calls`` times); only the
instructions executed while that function is on the stack are counted
(``--toggle-collect``), so start-up, parsing and verification are excluded.
"""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from pathlib import Path


def available() -> bool:
    """Whether valgrind is installed."""
    return shutil.which("valgrind") is not None


def instructions(command: list[str], function: str) -> int:
    """Instructions executed inside ``function`` (and its callees) by ``command``."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "callgrind.out"
        subprocess.run(
            ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", "--collect-atstart=no",
             f"--toggle-collect={function}", *command],
            check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for line in out.read_text().splitlines():
            if line.startswith(("summary:", "totals:")):
                return int(line.split()[1])
    raise RuntimeError(f"callgrind wrote no instruction total for {command[0]}")


def instructions_per_call(command: list[str], function: str, calls: int) -> float:
    """Instructions per call of a loop function that makes ``calls`` calls."""
    return instructions(command, function) / calls


def inclusive_by_function(command: list[str]) -> dict[str, int]:
    """Inclusive instructions of every function of a whole run of ``command``
    (by bare name: the static functions of several files of one name, such as
    the S-functions' ``mdlOutputs``, are summed; a recursive or doubly listed
    name keeps its largest entry per object)."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "callgrind.out"
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", *command],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        listing = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", str(out)],
                                 check=True, capture_output=True, text=True).stdout
    totals: dict[str, int] = {}
    for line in listing.splitlines():
        fields = line.split()
        if len(fields) < 2 or not fields[0].replace(",", "").isdigit() or ":" not in line:
            continue
        count = int(fields[0].replace(",", ""))
        name = line.split(":", 1)[1].split(" [", 1)[0].split(".", 1)[0].strip()
        totals[name] = totals.get(name, 0) + count
    return totals
