"""The regeneration pipeline: robot file -> checked model -> files.

This is the only place where the layers meet: description, derivation,
checks, planning, rendering and writing. Everything it calls is pure but
the final write.
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, replace
from pathlib import Path

from ..errors import DescriptionError, ModelCheckError
from ..machine import may_fork_helper
from ..verify.checks import CheckedModel, check_model
from ..describe.loader import load_description
from ..describe.overlay import ParameterOverlay, apply_overlay
from ..derive.model import derive_model
from .blocks import plan_blocks
from .kernels import ModelPlan, lagrange_inverse_dynamics_operations, plan_model
from .render import (ROOT, RenderedFile, manifest, numeric_header, render_blocks, render_harness_binding,
                     render_model, render_sfunctions, write_files)
from ..outputs import prune_folders
from .provenance import provenance_of
from .sfunctions import plan_sfunctions


@dataclass(frozen=True)
class Regenerated:
    robot: str
    files: tuple[RenderedFile, ...]
    touched: tuple[Path, ...]


def provenance_path(path: Path) -> str:
    """The robot file's path as recorded in generated headers: relative to
    the repository when inside it, else its name (never an absolute path)."""
    resolved = path.resolve()
    try:
        return resolved.relative_to(ROOT).as_posix()
    except ValueError:
        return resolved.name


def specialised_prefix(robot: str) -> str:
    """C prefix of the specialised (parameters folded in) model variant."""
    return f"{robot}_fixed"


#: The stages of :func:`regenerate`, in order (the names ``stage`` is called with).
STAGES = ("derive", "check", "plan", "render", "write")

#: The specialised variant's arguments, read by the forked planning process (a fork
#: inherits them: the checked model is never pickled).
_FORKED: tuple[CheckedModel, str, str] | None = None


def _plan_forked() -> ModelPlan:
    assert _FORKED is not None
    checked, source, prefix = _FORKED
    return plan_model(checked, source=source, specialise=True, prefix=prefix)


def _runtime_half(checked: CheckedModel, source: str) -> ModelPlan:
    """The runtime-parameter plan with the Lagrange form's operation count (for
    the manifest), counted after the plan: SymPy's cache then holds much of
    what the count needs (a 7-joint chain's plan_variants took 44 s so, 52 s
    with the count beside the specialised plan in the other process)."""
    plan = plan_model(checked, source=source)
    return replace(plan, lagrange_inverse_dynamics_ops=lagrange_inverse_dynamics_operations(checked))


def plan_variants(checked: CheckedModel, *, source: str) -> tuple[ModelPlan, ModelPlan]:
    """The runtime-parameter plan (with the Lagrange form's operation count, for
    the manifest) and the specialised one (:func:`plan_model`), the second in a
    forked process while this one plans the first when the machine has a second
    core (each plan a pure function of the model: the same plans either way; a
    plan is small, strings and records)."""
    global _FORKED
    prefix = specialised_prefix(checked.model.desc.name)
    if not may_fork_helper(pool=True):
        return (_runtime_half(checked, source),
                plan_model(checked, source=source, specialise=True, prefix=prefix))
    _FORKED = (checked, source, prefix)
    try:
        with ProcessPoolExecutor(max_workers=1, mp_context=multiprocessing.get_context("fork")) as pool:
            fixed = pool.submit(_plan_forked)
            plan = _runtime_half(checked, source)
            try:
                return plan, fixed.result()
            except BrokenProcessPool:  # the child died (killed, out of memory): plan it here
                return plan, plan_model(checked, source=source, specialise=True, prefix=prefix)
    finally:
        _FORKED = None


def render_robot(path: Path, *, samples: int = 50, overlay: ParameterOverlay | None = None,
                 stage: Callable[[str], None] | None = None) -> tuple[str, list[RenderedFile]]:
    """Derive, check, plan and render one robot (no file is written); with
    ``overlay``, its values are the emitted defaults (and the headers say so).
    ``stage(name)`` is called as each of :data:`STAGES` but ``write`` starts."""
    step = stage if stage is not None else (lambda name: None)
    desc = load_description(path)
    if overlay is not None:
        desc = apply_overlay(desc, overlay)
    try:
        step("derive")
        model = derive_model(desc)
        step("check")
        checked = check_model(model, samples=samples)
    except ModelCheckError as exc:  # the file is what is wrong: name it
        raise DescriptionError(str(path), "", "; ".join(exc.failures) + " (the model checks fail; see `check`)") \
            from None
    source = provenance_path(path)
    step("plan")
    plan, fixed = plan_variants(checked, source=source)
    files = [numeric_header()]
    files += render_model(plan)
    files += render_model(fixed)
    blocks = plan_blocks(checked, source=source)
    step("render")
    files += render_blocks(blocks)
    sfunction_plans = plan_sfunctions(provenance_of(desc, source),
                                      orientation_rows=blocks.has_pose)
    files += render_sfunctions(sfunction_plans)
    files.append(render_harness_binding(sfunction_plans))
    files.append(manifest(plan, files, {"checks": [r.name for r in checked.report.results]}, specialised=fixed))
    return desc.name, files


def regenerate(path: Path, out: Path, *, samples: int = 50,
               overlay: ParameterOverlay | None = None,
               stage: Callable[[str], None] | None = None) -> Regenerated:
    """Write ``out/<robot>/`` for the robot file ``path`` (see :func:`render_robot`)."""
    name, files = render_robot(path, samples=samples, overlay=overlay, stage=stage)
    if stage is not None:
        stage("write")
    touched = write_files(out / name, files)
    return Regenerated(robot=name, files=tuple(files), touched=tuple(touched))


def prune(out: Path, keep: set[str]) -> list[Path]:
    """Remove robot folders of ``out`` whose robot is not in ``keep``: only
    folders robogen wrote, and of those only the files their manifests list
    (:func:`generator.outputs.prune_folders`)."""
    return prune_folders(out, keep)
