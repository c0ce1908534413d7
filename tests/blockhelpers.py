"""Shared by the tests of the generated blocks (tests/test_blocks_*.py).

The C status codes and mode constants (the layout test checks them against
the header macros), the robots and the thesis numbers the tests use, and
small helpers: tolerance checks, joint boxes, saturation, the digital PID
step (also used by the cascade tests). The fixtures ``blocks``,
``reference`` and ``gains`` are in tests/conftest.py.
"""

from __future__ import annotations

import numpy as np

from .cblocks import CompiledBlocks, arr, dvec

ROBOTS = ("enp3dof", "planar2r", "scara", "puma560")
SYMBOLIC = ("enp3dof", "planar2r", "scara")  # robots whose NumericModel is cheap to derive

OK, SINGULAR, UNREACHABLE, BAD_INPUT = 0, 1, 2, 6
SATURATED, DAMPED, BAD_TIMING = 16, 17, 18
DIFFERENCE, TUSTIN = 0, 1
PATH_LINE, PATH_CIRCLE = 0, 1

THESIS_TIMINGS = [(3.0, 0.25), (0.7, 0.05), (0.7, 0.125)]  # IV.5.1.1, IV.5.2.1, IV.6
THESIS_START = (0.2, 0.4, 0.7)
THESIS_SHORT_END = (0.4, 0.2, 1.0)
THESIS_FREE_LONG_END = (-0.4, -0.1, 1.0)
THESIS_IMPOSED_LONG_END = (-0.5, 0.1, 0.7)
# enp3dof drive (Table 4.2 and the current limit of IV.5.1.1)
ENP_GR, ENP_KT, ENP_IMAX, ENP_VMAX = 65.5, 0.0458, 1.5, 18.0


def assert_close(ours, ref, tol, what=""):
    """max |ours - ref| <= tol * max(1, max |ref|)."""
    ours, ref = np.asarray(ours, dtype=float), np.asarray(ref, dtype=float)
    assert ours.shape == ref.shape, f"{what}: shape {ours.shape} != {ref.shape}"
    assert np.all(np.isfinite(ours)), f"{what}: non-finite {ours}"
    scale = max(1.0, float(np.max(np.abs(ref))) if ref.size else 1.0)
    error = float(np.max(np.abs(ours - ref))) if ref.size else 0.0
    assert error <= tol * scale, f"{what}: error {error:.3e} > {tol:.1e} x {scale:.3e}\nours={ours}\nref={ref}"


def joint_box(b: CompiledBlocks, margin: float = 0.0):
    lower = np.maximum(b.const("q_lower", b.nq), -np.pi)
    upper = np.minimum(b.const("q_upper", b.nq), np.pi)
    span = upper - lower
    return lower + margin * span, upper - margin * span


def task_rows(b: CompiledBlocks) -> list[int]:
    return [0, 1] if b.ntp == 2 else [0, 1, 2]


def dpid_step(b, prm, st, e):
    u = dvec(None, b.nq)
    status = b.fn("dpid_step")(prm, st, dvec(e), u)
    return status, arr(u)


def clip(value, limit):
    return value if limit <= 0 else min(max(value, -limit), limit)
