"""Progress display of the long runs (regenerate, gains, sim, sweep,
identify, the kernel benchmark): the one place that calls tqdm.

Progress is drawn on stderr, and only when both stdout and stderr are
terminals and ``--quiet`` was not given. Otherwise every function here is a
no-op: :func:`track` returns its iterable itself and :func:`say` is
``print``, so output that goes to a file or a pipe is what it was without
this module. ``ROBOGEN_PROGRESS=1`` forces the display on (tests, a pager
that is a terminal), ``ROBOGEN_PROGRESS=0`` forces it off; ``--quiet``
wins over both.
"""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Callable, Iterable, Iterator, Sequence
from typing import Any, TypeVar

T = TypeVar("T")

#: Environment variable that forces the display on (``1``) or off (``0``).
FORCE_ENV = "ROBOGEN_PROGRESS"
#: Width of the bars (columns); tqdm's own settings are fixed here.
NCOLS = 80
#: Robots of more joints than this show ``regenerate``'s stages.
REGENERATE_MIN_DOF = 5

_quiet = False
_open = 0  # bars drawn now (say() writes above them)


def set_quiet(quiet: bool) -> None:
    """``--quiet``: no progress display in this process."""
    global _quiet
    _quiet = bool(quiet)


def _isatty(stream: Any) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False


def enabled() -> bool:
    """Whether progress is drawn (see the module docstring)."""
    if _quiet:
        return False
    forced = os.environ.get(FORCE_ENV, "").strip()
    if forced in ("0", "1"):
        return forced == "1"
    return _isatty(sys.stdout) and _isatty(sys.stderr)


def _shape() -> tuple[int, int]:
    """Columns and rows of the bars: the terminal's (less one column), at
    most NCOLS wide; NCOLS x 20 when the size is unknown or 0 (a fresh
    pseudo-terminal). Given to tqdm explicitly: tqdm 4.70 takes a terminal
    of size 0 x 0 for one of -1 rows and then draws nothing."""
    try:
        size = os.get_terminal_size(sys.stderr.fileno())
        columns, rows = size.columns, size.lines
    except (AttributeError, OSError, ValueError):
        columns, rows = 0, 0
    return (min(columns - 1, NCOLS) if columns > 1 else NCOLS), (rows if rows > 1 else 20)


def _bar(total: int | None, desc: str, unit: str) -> Any:
    from tqdm import tqdm

    ncols, nrows = _shape()
    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, ncols=ncols, nrows=nrows, leave=False,
                dynamic_ncols=False, mininterval=0.1, ascii=False)


def track(iterable: Iterable[T], desc: str, *, total: int | None = None, unit: str = "it") -> Iterable[T]:
    """``iterable`` with a bar ``desc`` on stderr; ``iterable`` itself when
    the display is off."""
    if not enabled():
        return iterable
    if total is None and hasattr(iterable, "__len__"):
        total = len(iterable)  # type: ignore[arg-type]
    return _tracked(iterable, desc, total, unit)


def _tracked(iterable: Iterable[T], desc: str, total: int | None, unit: str) -> Iterator[T]:
    global _open
    bar = _bar(total, desc, unit)
    _open += 1
    try:
        for item in iterable:
            yield item
            bar.update(1)
    finally:
        _open -= 1
        bar.close()


class Counter:
    """A bar updated by ``(done, total)`` calls (a callback of a library
    loop, e.g. the sweep's); does nothing when the display is off."""

    def __init__(self, desc: str, unit: str = "it") -> None:
        self.desc, self.unit, self._bar = desc, unit, None

    def __call__(self, done: int, total: int) -> None:
        global _open
        if not enabled():
            return
        if self._bar is None:
            self._bar = _bar(total, self.desc, self.unit)
            _open += 1
        self._bar.n = done
        self._bar.refresh()
        if done >= total:
            self.close()

    def close(self) -> None:
        global _open
        if self._bar is not None:
            self._bar.close()
            self._bar = None
            _open -= 1


@contextlib.contextmanager
def stages(names: Sequence[str], desc: str, *, show: bool = True) -> Iterator[Callable[[str], None]]:
    """A bar over the named stages of one run: ``step(name)`` marks the
    start of stage ``name`` (shown after ``desc``). ``show=False`` (a short
    run) or a display that is off gives a ``step`` that does nothing."""
    global _open
    if not (show and enabled()):
        yield lambda name: None
        return
    bar = _bar(len(names), desc, "stage")
    _open += 1
    started: list[str] = []

    def step(name: str) -> None:
        if started:
            bar.update(1)
        started.append(name)
        bar.set_description(f"{desc}: {name}")

    try:
        yield step
        if started:
            bar.update(1)
    finally:
        _open -= 1
        bar.close()


def say(*values: Any, file: Any = None, **kwargs: Any) -> None:
    """``print``, above the bars when some are drawn (so a line and a bar
    never share a terminal row)."""
    if _open and enabled():
        from tqdm import tqdm

        with tqdm.external_write_mode(file=file if file is not None else sys.stdout):
            print(*values, file=file, **kwargs)
        return
    print(*values, file=file, **kwargs)
