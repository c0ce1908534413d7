"""What this process may use of the machine."""

from __future__ import annotations

import multiprocessing
import os
import threading

#: ``ROBOGEN_JOBS=1`` keeps the work of one command in one process (no forked helper).
JOBS_ENV = "ROBOGEN_JOBS"


def usable_cores() -> int:
    """The cores this process may run on: its CPU affinity where the system has one, else the machine's count."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def may_fork_helper(*, pool: bool = False) -> bool:
    """Whether a forked process may share this one's work: fork exists, a second
    core, the main thread (a fork from another thread could inherit a lock some
    thread holds), ``ROBOGEN_JOBS`` not 1; with ``pool`` (a multiprocessing pool
    rather than a bare ``os.fork``) also not a daemon process (a pool's or a dask
    worker, which may not have children)."""
    if os.environ.get(JOBS_ENV, "").strip() == "1" or not hasattr(os, "fork"):
        return False
    if pool and (multiprocessing.current_process().daemon
                 or "fork" not in multiprocessing.get_all_start_methods()):
        return False
    return threading.current_thread() is threading.main_thread() and usable_cores() >= 2
