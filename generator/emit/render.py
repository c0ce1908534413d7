"""Rendering: plans -> files under ``generated/<robot>/``.

Jinja runs with ``StrictUndefined`` (a typo in a template is an error, not
an empty string), ``trim_blocks``/``lstrip_blocks`` and
``keep_trailing_newline``. Writing is :mod:`generator.outputs`' job: a robot
folder is replaced whole and atomically, only when its bytes change, and
only when its MANIFEST.json proves robogen wrote it, so ``generated/`` is
always exactly the output of the current generator.
"""

from __future__ import annotations

import functools
import json
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import jinja2

from ..derive.model import DRIVE_COLUMNS
from ..outputs import manifest_fields, replace_folder
from .blocks import BlocksPlan
from .kernels import ModelPlan
from .layout import wrap_c_lines
from .sfunctions import InterfaceMacro, SFunctionPlan, parameter_macros

ROOT = Path(__file__).resolve().parents[2]
TEMPLATES = ROOT / "templates"
#: The hand-written numeric core (Cholesky, LU, saturation, angle wrapping):
#: copied byte for byte into every robot folder, included by the model and
#: block sources.
NUMERIC_HEADER = TEMPLATES / "common" / "robogen_numeric.h"


@functools.lru_cache(maxsize=None)
def environment() -> jinja2.Environment:
    """The one Jinja environment of a process: it compiles each template once
    (a fresh environment per file compiled 65 templates a robot, a third of the
    regeneration of a small arm)."""
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(TEMPLATES)),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        autoescape=False,
    )


@dataclass(frozen=True)
class RenderedFile:
    """One output file: its name inside the robot folder and its text."""

    name: str
    text: str


def render_template(template: str, **context: object) -> str:
    """Render ``templates/<template>`` with ``context`` (strings and records);
    C (``*.c.jinja``, ``*.h.jinja``) with its long lines broken
    (:func:`~generator.emit.layout.wrap_c_lines`)."""
    env = environment()
    text = env.get_template(template).render(template=f"templates/{template}", **context)
    return wrap_c_lines(text) if template.endswith((".c.jinja", ".h.jinja")) else text


def numeric_header() -> RenderedFile:
    """``robogen_numeric.h``, verbatim from ``templates/common/``."""
    return RenderedFile(NUMERIC_HEADER.name, NUMERIC_HEADER.read_bytes().decode("utf-8"))


def render_model(plan: ModelPlan) -> list[RenderedFile]:
    """The model header and source of one robot, and its MEX gateway
    (the gateway only for the default, runtime-parameter variant). The
    source includes :func:`numeric_header`, which the caller adds once."""
    files = [
        RenderedFile(f"{plan.provenance.robot}_model.h", render_template("model/ROBOT_model.h.jinja", plan=plan)),
        RenderedFile(f"{plan.provenance.robot}_model.c", render_template("model/ROBOT_model.c.jinja", plan=plan)),
    ]
    if not plan.provenance.specialised:
        files.append(RenderedFile(f"{plan.provenance.robot}_mex.c", render_template("mex/ROBOT_mex.c.jinja", plan=plan)))
    return files


def render_blocks(plan: BlocksPlan) -> list[RenderedFile]:
    """The controller and trajectory blocks of one robot."""
    return [
        RenderedFile(f"{plan.provenance.robot}_blocks.h", render_template("blocks/ROBOT_blocks.h.jinja", plan=plan)),
        RenderedFile(f"{plan.provenance.robot}_blocks.c", render_template("blocks/ROBOT_blocks.c.jinja", plan=plan)),
    ]


def drive_column_macros() -> list[InterfaceMacro]:
    """``DRIVE_<name>``: the column offsets of the drive-constants vector
    (its single source is ``derive.model.DRIVE_COLUMNS``)."""
    return [InterfaceMacro(f"DRIVE_{c_name}", k, attribute) for k, (attribute, c_name) in enumerate(DRIVE_COLUMNS)]


def render_sfunctions(plans: Iterable[SFunctionPlan]) -> list[RenderedFile]:
    """One ``sfun_<robot>_<block>.c`` per registered block."""
    drive = drive_column_macros()
    return [RenderedFile(f"{p.c_name}.c", render_template(p.block.template, plan=p, drive_columns=drive))
            for p in plans]


def render_harness_binding(plans: Sequence[SFunctionPlan]) -> RenderedFile:
    """``<robot>_harness.h``: maps the generic harness onto the robot's
    symbols, with every block's dialog-parameter positions and counts and the
    drive-constants layout, all from their single sources."""
    plan = plans[0]
    return RenderedFile(f"{plan.provenance.robot}_harness.h",
                        render_template("harness/ROBOT_harness.h.jinja", plan=plan,
                                        blocks=[p.block.name for p in plans],
                                        parameters=parameter_macros(tuple(p.block for p in plans)),
                                        drive_columns=drive_column_macros()))


def _operations(plan: ModelPlan) -> dict[str, object]:
    return {k.name: {"shape": [k.rows, k.cols], "inputs": list(k.plan.inputs) if k.plan else [],
                     "operations": k.plan.operations.as_dict() if k.plan else None}
            for k in plan.kernels}


def manifest(plan: ModelPlan, files: Iterable[RenderedFile], extra: Mapping[str, object] | None = None,
             specialised: ModelPlan | None = None) -> RenderedFile:
    """MANIFEST.json: provenance, sizes, the operation count of every kernel
    (of the specialised variant too, when given), and the name and sha256 of
    every file (robogen's proof that it wrote the folder)."""
    files = list(files)
    data: dict[str, object] = {
        "robot": plan.provenance.robot,
        "source": plan.provenance.source,
        "source_sha256": plan.provenance.identity or plan.provenance.sha256,
        "generator": plan.provenance.versions,
        "nq": plan.nq,
        "np": plan.np_,
        "storage": "column-major",
        "kernels": _operations(plan),
        "inverse_dynamics_lagrange_form_operations": plan.lagrange_inverse_dynamics_ops,
        **manifest_fields({f.name: f.text.encode("utf-8") for f in files}),
    }
    if plan.provenance.overlay:
        data["parameter_overlay"] = {"file": plan.provenance.overlay, "robot_sha256": plan.provenance.sha256}
    if specialised is not None:
        data["specialised"] = {"prefix": specialised.provenance.robot, "kernels": _operations(specialised)}
    if extra:
        data.update(extra)
    return RenderedFile("MANIFEST.json", json.dumps(data, indent=2, sort_keys=True) + "\n")


def file_bytes(files: Iterable[RenderedFile]) -> dict[str, bytes]:
    """``{name: UTF-8 bytes}`` of rendered files."""
    return {f.name: f.text.encode("utf-8") for f in files}


def write_files(folder: Path, files: Iterable[RenderedFile]) -> list[Path]:
    """Make ``folder`` hold exactly ``files`` (see
    :func:`generator.outputs.replace_folder`).

    Returns:
        The paths that were written or removed.

    Raises:
        generator.outputs.OutputError: ``folder`` exists and is not a robot
            folder robogen wrote.
    """
    return [folder / name for name in replace_folder(folder, file_bytes(files), "robot folder")]


def write_into(folder: Path, files: Iterable[RenderedFile]) -> None:
    """Write ``files`` into ``folder``, a new folder of the caller's (a
    staging folder of the model cache, a benchmark's scratch folder)."""
    folder.mkdir(parents=True, exist_ok=True)
    for name, data in file_bytes(files).items():
        (folder / name).write_bytes(data)
