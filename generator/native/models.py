"""The content-addressed cache of generated models.

A robot's generated C depends only on the bytes of its robot file and on the
generator itself (its Python sources, templates/, the SymPy and Jinja
versions), so it is built once and kept under

    <cache>/models/<key>/<name>/            the whole generated folder (sim)
    <cache>/models/<key>/<name>.kernels/    only the model kernels (eval)
    <cache>/models/<key>/lib-<hash>/        shared libraries (binding.py)

with ``key = <sha256 of the robot file>[:24]-<generator digest>``. Two robot
files with the same ``name`` have different keys; editing the generator
gives every robot a new key. The folder committed in ``generated/<name>/`` is
used instead whenever its MANIFEST.json records the robot file's sha256.

Every entry is built in a temporary folder beside its target and renamed
into place (an atomic rename): a reader never sees half an entry, and of
concurrent builders the first rename wins and the others use its folder.
The cache root is the one of :mod:`generator.cache` (``ROBOGEN_CACHE``);
with ``ROBOGEN_CACHE=off`` entries go into one temporary folder per process,
removed at exit.

What the first ``eval`` of an uncached robot builds: only the model kernels
(the default, runtime-parameter variant of ``<name>_model.c`` and its
headers), not the whole folder. Measured on benchmarks/robots/panda.yaml (7
joints) with the derivation cached: planning the model kernels takes 36 s,
the specialised variant another 26 s and the controller blocks 114 s, so
the whole folder costs about 3 minutes where eval needs about 40 s. ``sim``
builds the whole folder (the harness needs the blocks and S-functions);
``eval`` uses a whole folder when one is already there. Measured with an
empty cache: the first ``eval`` of panda takes 51 s (derivation, checks,
kernels, compile), the next ones 0.4-0.5 s wall (14 s before, with the
derivation cached, for lambdify).

This module's look-up functions (:func:`find_kernel_source`) import neither
SymPy nor the derivation: with the entry present, ``eval`` costs a file
hash, a directory look-up and a ``dlopen``; a committed folder's files are
also hashed against its manifest (measured: 3-5 ms for enp3dof, puma560 and
ur5), so a hand-edited folder is refused, never compiled.
"""

from __future__ import annotations

import atexit
import hashlib
import importlib.metadata
import json
import os
import shutil
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from ..cache import _source_digest, cache_dir
from ..errors import GeneratorError
from ..outputs import staging_folder, verify_folder

if TYPE_CHECKING:
    from ..describe.robot import RobotDescription

ROOT = Path(__file__).resolve().parents[2]
#: The committed generated folders.
COMMITTED = ROOT / "generated"
#: Largest robot file hashed on the look-up path (describe/reader.py's
#: MAX_FILE_BYTES, which cannot be imported here without SymPy; a test
#: keeps the two equal). A larger file is never found, and loading it then
#: reports the error.
MAX_ROBOT_BYTES = 1 << 20
#: Checks of the model before emission (as ``sim`` always used).
CHECK_SAMPLES = 10
#: Suffix of a kernels-only entry's folder (not a valid robot name part).
KERNELS_SUFFIX = ".kernels"


@dataclass(frozen=True)
class ModelSource:
    """Where a robot's generated C is.

    Attributes:
        folder: the folder with ``<robot>_model.c`` and its headers (and,
            for a whole folder, everything ``regenerate`` writes).
        origin: a short human description, e.g. ``generated/enp3dof
            (committed)`` or ``cache <path> (built now in 41.2 s)``.
        robot: the robot's name (the C prefix).
        entry: the cache entry the folder belongs to (where its shared
            libraries go), also for a committed folder.
        found: ``origin`` when the folder is used again (no "built now").
    """

    folder: Path
    origin: str
    robot: str
    entry: Path
    found: str = ""


# ---------------------------------------------------------------- keys


def robot_file_sha256(path: Path) -> str | None:
    """sha256 of a robot file's bytes; None when it cannot be read or is
    larger than :data:`MAX_ROBOT_BYTES` (the loader then says why)."""
    try:
        with path.open("rb") as handle:
            data = handle.read(MAX_ROBOT_BYTES + 1)
    except OSError:
        return None
    if len(data) > MAX_ROBOT_BYTES:
        return None
    return hashlib.sha256(data).hexdigest()


def _version(package: str) -> str:
    try:
        return importlib.metadata.version(package)
    except importlib.metadata.PackageNotFoundError:
        return "none"


_GENERATOR_DIGEST: str | None = None


def generator_digest() -> str:
    """Digest of everything besides the robot file that shapes the output:
    the generator's sources and templates, the SymPy and Jinja versions."""
    global _GENERATOR_DIGEST
    if _GENERATOR_DIGEST is None:
        text = f"{_source_digest()} sympy {_version('sympy')} jinja2 {_version('jinja2')}"
        _GENERATOR_DIGEST = hashlib.sha256(text.encode()).hexdigest()[:16]
    return _GENERATOR_DIGEST


def model_key(file_sha256: str) -> str:
    """The cache key of a robot file's generated models."""
    return f"{file_sha256[:24]}-{generator_digest()}"


_PROCESS_ROOT: Path | None = None


def cache_root() -> Path:
    """The root of the model cache: :func:`generator.cache.cache_dir`, or a
    temporary folder of this process when caching is off."""
    global _PROCESS_ROOT
    folder = cache_dir()
    if folder is not None:
        return folder
    if _PROCESS_ROOT is None:
        _PROCESS_ROOT = Path(tempfile.mkdtemp(prefix="robogen-models-"))
        atexit.register(shutil.rmtree, _PROCESS_ROOT, True)
    return _PROCESS_ROOT


def entry_folder(file_sha256: str) -> Path:
    """The cache entry of a robot file (it may not exist yet)."""
    return cache_root() / "models" / model_key(file_sha256)


def _display(path: Path) -> str:
    try:
        return path.resolve().relative_to(ROOT).as_posix()
    except ValueError:
        return str(path)


# ---------------------------------------------------------------- look-up


def _manifest_sha(folder: Path) -> str | None:
    try:
        return json.loads((folder / "MANIFEST.json").read_text()).get("source_sha256")
    except (OSError, ValueError, AttributeError):
        return None


def committed_folder(file_sha256: str, name: str | None = None) -> Path | None:
    """``generated/<name>/`` when its manifest records this robot file
    (any committed robot when ``name`` is None).

    Raises:
        GeneratorError: that folder's files are not the bytes its manifest
            records (a hand edit): it is refused, never compiled.
    """
    candidates = [COMMITTED / name] if name is not None else sorted(COMMITTED.glob("*"))
    for folder in candidates:
        if folder.is_dir() and _manifest_sha(folder) == file_sha256:
            problem = verify_folder(folder)
            if problem is not None:
                raise GeneratorError(f"{_display(folder)}: its files do not match its MANIFEST.json "
                                     f"({problem}); regenerate it with `python -m generator regenerate "
                                     f"ROBOT.yaml --out {_display(folder.parent)}`")
            return folder
    return None


def _committed_source(folder: Path, file_sha256: str) -> ModelSource:
    origin = f"{_display(folder)} (committed)"
    return ModelSource(folder, origin, folder.name, entry_folder(file_sha256), origin)


def _cached_source(folder: Path, robot: str, built: float | None) -> ModelSource:
    origin = f"cache {folder}" + ("" if built is None else f" (built now in {built:.1f} s)")
    return ModelSource(folder, origin, robot, folder.parent, f"cache {folder}")


def find_kernel_source(path: Path) -> ModelSource | None:
    """The built model kernels of a robot file, or None: never builds, never
    imports SymPy. Prefers the committed folder, then a whole cached folder,
    then a kernels-only entry."""
    sha = robot_file_sha256(path)
    if sha is None:
        return None
    committed = committed_folder(sha)
    if committed is not None:
        return _committed_source(committed, sha)
    entry = entry_folder(sha)
    if not entry.is_dir():
        return None
    for child in sorted(entry.iterdir()):
        if child.is_dir() and (child / "MANIFEST.json").is_file():
            return _cached_source(child, child.name, None)
    for child in sorted(entry.iterdir()):
        if child.is_dir() and child.name.endswith(KERNELS_SUFFIX):
            return _cached_source(child, child.name[: -len(KERNELS_SUFFIX)], None)
    return None


# ---------------------------------------------------------------- building


def publish_folder(target: Path, build: Callable[[Path], None]) -> bool:
    """Create ``target`` by ``build(temporary)`` and an atomic rename.

    Returns:
        True when this call's folder was renamed into place; False when
        ``target`` already existed or a concurrent builder renamed its
        folder first (this call's work is then discarded).
    """
    if target.is_dir():
        return False
    temporary = staging_folder(target)
    try:
        build(temporary)
        try:
            os.rename(temporary, target)
        except OSError:
            if target.is_dir():  # lost the race: the winner's folder is complete
                return False
            raise
        return True
    finally:
        if temporary.exists():
            shutil.rmtree(temporary, ignore_errors=True)


def _write_whole_folder(desc: RobotDescription, folder: Path) -> None:
    """What ``regenerate`` writes for the robot, into ``folder``."""
    from ..emit.pipeline import render_robot
    from ..emit.render import write_into

    name, files = render_robot(Path(desc.source), samples=CHECK_SAMPLES)
    if name != desc.name:  # pragma: no cover - render_robot loads the same file
        raise GeneratorError(f"{desc.source}: the robot file changed while it was being generated")
    write_into(folder, files)


def _write_kernels(desc: RobotDescription, folder: Path) -> None:
    """The default model variant's header, source and numeric core: the
    same bytes as those files of the whole folder."""
    from ..derive.model import derive_model
    from ..emit.kernels import plan_model
    from ..emit.pipeline import provenance_path
    from ..emit.render import numeric_header, render_model, write_into
    from ..verify.checks import check_model

    checked = check_model(derive_model(desc), samples=CHECK_SAMPLES)
    plan = plan_model(checked, source=provenance_path(Path(desc.source)))
    model_files = [f for f in render_model(plan) if f.name.endswith(("_model.c", "_model.h"))]
    write_into(folder, [numeric_header(), *model_files])


def _build(target: Path, writer: Callable[[Path], None]) -> float | None:
    """Publish ``target``; the seconds it took when this call built it."""
    start = time.perf_counter()
    built = publish_folder(target, writer)
    return time.perf_counter() - start if built else None


def model_source(desc: RobotDescription) -> ModelSource:
    """The whole generated folder of a robot: the committed one when it is
    current, else the cache entry (built now when missing)."""
    committed = committed_folder(desc.sha256, desc.name)
    if committed is not None:
        return _committed_source(committed, desc.sha256)
    target = entry_folder(desc.sha256) / desc.name
    seconds = _build(target, lambda folder: _write_whole_folder(desc, folder))
    return _cached_source(target, desc.name, seconds)


def kernel_source(desc: RobotDescription) -> ModelSource:
    """A folder with the robot's model kernels: what :func:`find_kernel_source`
    finds, else a kernels-only entry built now."""
    found = find_kernel_source(Path(desc.source))
    if found is not None and found.robot == desc.name:
        return found
    target = entry_folder(desc.sha256) / f"{desc.name}{KERNELS_SUFFIX}"
    seconds = _build(target, lambda folder: _write_kernels(desc, folder))
    return _cached_source(target, desc.name, seconds)
