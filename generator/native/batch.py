"""The batch loops of a robot's model kernels (``<robot>_batch.c``).

The Python API evaluates a kernel at N states in one foreign call: a loop
in C over the kernel, not N calls from Python. This module plans one loop
per kernel of the quantity registry that the model header declares, with
its inputs in registry order and its result size, and renders
``templates/native/ROBOT_batch.c.jinja``. The source is compiled with
``<robot>_model.c`` into the model's shared library (:mod:`.binding`);
it is built per library, not committed, as only the Python side calls it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ..derive.quantities import QUANTITIES

#: Quantities whose C output is one number whatever the registry shape says.
SCALAR_KERNELS = ("jacobian_det", "manipulability")
#: The kernels that return a status code.
STATUS_KERNELS = ("forward_dynamics", "forward_dynamics_derivatives")


@dataclass(frozen=True)
class BatchKernel:
    """One loop: the kernel's quantity name, its inputs (registry order),
    the doubles of one result and whether the kernel returns a status."""

    name: str
    inputs: tuple[str, ...]
    out_size: int
    status: bool


def declared_kernels(header: str, robot: str) -> frozenset[str]:
    """The names ``<robot>_<name>`` that a model header declares as functions."""
    return frozenset(re.findall(rf"^(?:void|int) {re.escape(robot)}_(\w+)\(", header, re.M))


def result_size(name: str, sizes: dict[str, int]) -> int:
    """Doubles of one result of quantity ``name`` (``sizes``: the header's
    NQ, NTASK, NR, NB)."""
    if name in SCALAR_KERNELS:
        return 1
    quantity = next(q for q in QUANTITIES if q.name == name)
    rows, cols = quantity.shape(sizes["NQ"], sizes["NTASK"], standard=sizes["NR"], base=sizes["NB"])
    return rows * cols


def batch_kernels(header: str, robot: str, sizes: dict[str, int]) -> tuple[BatchKernel, ...]:
    """The loops of every registry quantity the header declares, in registry order."""
    declared = declared_kernels(header, robot)
    return tuple(BatchKernel(q.name, tuple(q.inputs), result_size(q.name, sizes), q.name in STATUS_KERNELS)
                 for q in QUANTITIES if q.name in declared)


def batch_source(robot: str, kernels: tuple[BatchKernel, ...]) -> str:
    """The text of ``<robot>_batch.c``."""
    from ..emit.render import render_template

    return render_template("native/ROBOT_batch.c.jinja", robot=robot, kernels=kernels)
