"""State tables for ``eval --states FILE.csv``: one state per row.

The first line names the columns: ``q1..qn``, ``dq1..dqn``, ``ddq1..ddqn``,
``tau1..taun``, in any order; exactly the inputs the quantity needs must be
there (a missing or an extra column is an error). Every other line is one
state of finite numbers; blank lines are skipped. The file is bounded (size
and rows) and every problem is one :class:`~generator.errors.UsageError`
naming the file, the line and, where there is one, the column.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from ..errors import UsageError
from .models import MAX_ROBOT_BYTES

#: Largest state file read (bytes): the robot files' limit.
MAX_STATES_BYTES = MAX_ROBOT_BYTES
#: Most state rows in one file.
MAX_STATES_ROWS = 100_000
#: The state inputs a table may hold (``p`` comes from ``--param``).
STATE_INPUTS = ("q", "dq", "ddq", "tau")


def state_columns(inputs: Sequence[str], dof: int) -> list[str]:
    """The column names a quantity with ``inputs`` needs, in canonical order."""
    return [f"{name}{i}" for name in STATE_INPUTS if name in inputs for i in range(1, dof + 1)]


def _read_text(path: Path) -> str:
    try:
        with path.open("rb") as handle:
            raw = handle.read(MAX_STATES_BYTES + 1)
    except OSError as exc:
        raise UsageError(f"--states {path}: cannot read file: {exc.strerror or exc}") from None
    if len(raw) > MAX_STATES_BYTES:
        raise UsageError(f"--states {path}: file is larger than {MAX_STATES_BYTES} bytes")
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise UsageError(f"--states {path}: line {line}: not UTF-8 text") from None


def _cells(line: str) -> list[str]:
    return [cell.strip() for cell in line.split(",")]


def _header(path: Path, line: str, number: int, needed: list[str]) -> list[str]:
    names = _cells(line)
    seen: set[str] = set()
    for k, name in enumerate(names, start=1):
        if name == "":
            raise UsageError(f"--states {path}: line {number}, column {k}: empty column name")
        if name in seen:
            raise UsageError(f"--states {path}: line {number}, column {name}: named twice")
        if name not in needed:
            raise UsageError(f"--states {path}: line {number}, column {name}: not an input of this "
                             f"quantity (columns: {', '.join(needed)})")
        seen.add(name)
    missing = [name for name in needed if name not in seen]
    if missing:
        raise UsageError(f"--states {path}: line {number}, column {missing[0]}: missing "
                         f"(the quantity needs {', '.join(needed)})")
    return names


def read_states(path: Path, inputs: Sequence[str], dof: int) -> list[dict[str, np.ndarray]]:
    """The states of a table: per row, input name -> vector of ``dof`` values.

    Raises:
        UsageError: the file cannot be read, is too large or has too many
            rows, or its header or a row is malformed (file, line, column).
    """
    needed = state_columns(inputs, dof)
    lines = _read_text(path).splitlines()
    numbered = [(k, line) for k, line in enumerate(lines, start=1) if line.strip() != ""]
    if not numbered:
        raise UsageError(f"--states {path}: line 1: no header row (columns: {', '.join(needed)})")
    header_line, header_text = numbered[0]
    names = _header(path, header_text, header_line, needed)
    rows = numbered[1:]
    if not rows:
        raise UsageError(f"--states {path}: line {header_line}: no state rows after the header")
    if len(rows) > MAX_STATES_ROWS:
        raise UsageError(f"--states {path}: line {rows[MAX_STATES_ROWS][0]}: more than "
                         f"{MAX_STATES_ROWS} state rows")
    states = []
    for number, text in rows:
        cells = _cells(text)
        if len(cells) != len(names):
            raise UsageError(f"--states {path}: line {number}: expected {len(names)} values, got {len(cells)}")
        values: dict[str, float] = {}
        for name, cell in zip(names, cells):
            try:
                value = float(cell)
            except ValueError:
                shown = cell if len(cell) <= 40 else cell[:37] + "..."
                raise UsageError(f"--states {path}: line {number}, column {name}: expected a number, "
                                 f"got {shown!r}") from None
            if not math.isfinite(value):
                raise UsageError(f"--states {path}: line {number}, column {name}: value must be finite")
            values[name] = value
        states.append({key: np.array([values[f"{key}{i}"] for i in range(1, dof + 1)])
                       for key in STATE_INPUTS if key in inputs})
    return states
