"""The C compiler and flags that every build of generated C uses.

The generated code is a product: it must compile cleanly under these flags
with gcc and clang. The harness build, the tests and the MEX build take the
flags from here, so there is one definition.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from ..machine import usable_cores

#: Strict ISO C99: generated code compiles without a single warning.
STRICT_FLAGS = ("-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror")
#: Optimisation of the harness and test builds.
OPTIMISE_FLAGS = ("-O2",)
#: Optimisation of the model libraries that ``eval`` and the Python API load
#: (portable: no -march, as a cache entry may be shared between machines).
LIBRARY_FLAGS = ("-O3",)
#: The sanitizer build of the harness and the kernels (gcc): out-of-bounds
#: access and undefined behaviour abort the run instead of going unnoticed
#: (float-cast-overflow: gcc leaves it out of -fsanitize=undefined). -O0: every
#: access stays in the code the sanitizers instrument, and gcc compiles a 200 kB
#: model in 5 s instead of 21 s at -O1.
SANITIZE_FLAGS = ("-O0", "-g", "-fno-omit-frame-pointer", "-fsanitize=address,undefined,float-cast-overflow",
                  "-fno-sanitize-recover=all")
#: Environment of a sanitized run (no allocation to leak; report, then exit 1).
SANITIZE_ENV = {"ASAN_OPTIONS": "detect_leaks=0:abort_on_error=0:exitcode=86",
                "UBSAN_OPTIONS": "print_stacktrace=1:halt_on_error=1:exitcode=86"}


def c_compiler() -> str | None:
    """The C compiler to use: ``$CC``, else gcc, else cc; None when there is none."""
    return os.environ.get("CC") or shutil.which("gcc") or shutil.which("cc")


def build_digest(command: list[str], folder: Path, files: Iterable[Path], extra: bytes = b"") -> str:
    """The name of a build (20 hex digits): the hash of its compile command,
    with the generated ``folder``'s place left out (equal bytes make one
    binary wherever they are), then of ``extra`` (text compiled that is in
    no file), then of each file's name and bytes."""
    digest = hashlib.sha256(" ".join(command).replace(str(folder), "<generated>").encode())
    digest.update(extra)
    for path in files:
        digest.update(path.name.encode() + b"\0")
        digest.update(path.read_bytes())
    return digest.hexdigest()[:20]


def build_command(compiler: str, flags: Sequence[str], inputs: Iterable[Path | str], out: str,
                  libraries: Sequence[str]) -> list[str]:
    """``compiler flags inputs -o out libraries``: the one command that builds
    ``out`` from sources or objects (the form a build's name is hashed from, and
    the link step of :func:`compile_and_link`)."""
    return [compiler, *flags, *map(str, inputs), "-o", out, *libraries]


class BuildFailed(Exception):
    """The compiler rejected a build (the message: its first error line, else its last line of output)."""


def _failure(result: subprocess.CompletedProcess[str]) -> BuildFailed:
    lines = result.stderr.strip().splitlines()
    first_error = next((line for line in lines if "error" in line), None)
    return BuildFailed(first_error or (lines[-1] if lines else f"exit status {result.returncode}"))


def compile_and_link(compiler: str, flags: Sequence[str], sources: Sequence[Path], libraries: Sequence[str],
                     binary: Path) -> Path:
    """:func:`build_command` of ``sources`` into ``binary``, with each source compiled
    to its object at once on every core (``-c``, threads waiting on the
    compilers) and the objects then linked with the same flags, into place as
    :func:`compile_executable` does; the objects live in a temporary folder
    beside ``binary``, removed after.

    Raises:
        BuildFailed: the compiler failed (the first failing source's message).
    """
    binary.parent.mkdir(parents=True, exist_ok=True)
    objects = Path(tempfile.mkdtemp(dir=binary.parent, prefix=f".{binary.name}.", suffix=".objects"))
    try:
        outputs = [objects / f"{k}_{source.stem}.o" for k, source in enumerate(sources)]

        def compile_one(k: int) -> subprocess.CompletedProcess[str]:
            return subprocess.run([compiler, *flags, "-c", str(sources[k]), "-o", str(outputs[k])],
                                  capture_output=True, text=True)

        cores = usable_cores()
        with ThreadPoolExecutor(max_workers=max(1, min(cores, len(sources)))) as pool:
            results = list(pool.map(compile_one, range(len(sources))))
        for result in results:
            if result.returncode != 0:
                raise _failure(result)
        return compile_executable(lambda out: build_command(compiler, flags, outputs, out, libraries), binary)
    finally:
        shutil.rmtree(objects, ignore_errors=True)


def compile_executable(command: Callable[[str], list[str]], binary: Path) -> Path:
    """Run ``command(out)`` to link an executable to a temporary name beside
    ``binary``, give it the mode the linker would have (0777 less the umask,
    not mkstemp's 0600) and rename it into place: a concurrent run never
    executes a half-written file. The caller checks first whether ``binary``
    exists (its name holds the hash of what it compiles).

    Raises:
        BuildFailed: the compiler failed.
    """
    binary.parent.mkdir(parents=True, exist_ok=True)
    fd, temporary = tempfile.mkstemp(dir=binary.parent, prefix=f".{binary.name}.", suffix=".tmp")
    os.close(fd)
    try:
        result = subprocess.run(command(temporary), capture_output=True, text=True)
        if result.returncode != 0:
            raise _failure(result)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o777 & ~umask)
        os.replace(temporary, binary)
    finally:
        if os.path.exists(temporary):
            os.unlink(temporary)
    return binary
