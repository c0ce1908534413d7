"""What a benchmark driver needs to compile and link one peer."""

from __future__ import annotations

import os
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

FUNCTIONS = ("rnea", "crba", "aba")
"""The uniform C ABI, per peer tag:

    void <tag>_rnea(const double *q, const double *dq, const double *ddq, double *tau);
    void <tag>_crba(const double *q, double *M);  /* full n x n, column-major */
    void <tag>_aba(const double *q, const double *dq, const double *tau, double *ddq);
"""
DERIVATIVES = ("rnea_derivatives", "aba_derivatives")
"""The derivative functions of the uniform ABI (where a peer has them):

    /* out: n x 2n, column-major: [d tau / d q, d tau / d dq] */
    void <tag>_rnea_derivatives(const double *q, const double *dq, const double *ddq, double *out);
    /* out: n x 3n, column-major: [d ddq / d q, d ddq / d dq, d ddq / d tau = M^-1 (full)] */
    void <tag>_aba_derivatives(const double *q, const double *dq, const double *tau, double *out);
"""
ALL_FUNCTIONS = FUNCTIONS + DERIVATIVES


def output_columns(function: str, n: int) -> int:
    """Columns of the n-row, column-major output of ``function`` for ``n`` joints."""
    return {"rnea": 1, "crba": n, "aba": 1, "rnea_derivatives": 2 * n, "aba_derivatives": 3 * n}[function]


@dataclass(frozen=True)
class PeerVariant:
    """One peer implementation for one robot.

    ``sources`` are compiled together (``language`` 'c' with a C compiler,
    'c++' with a C++ one) with ``compile_flags`` and ``-I`` for each of
    ``include_dirs``; ``link_flags`` go last on the link line. If
    ``needs_init``, call ``init_symbol`` (``void f(void)``) once before
    timing: it builds the model outside the measured region (the functions
    would otherwise build it on their first call). ``available`` False means
    the peer could not be generated; ``reason`` says why. ``stats`` are
    generation facts (op counts, milliseconds), ``notes`` free text.
    """

    tag: str
    peer: str
    robot: str
    nv: int
    language: str
    sources: tuple[Path, ...]
    include_dirs: tuple[Path, ...] = ()
    compile_flags: tuple[str, ...] = ()
    link_flags: tuple[str, ...] = ()
    needs_init: bool = False
    init_symbol: str | None = None
    available: bool = True
    reason: str = ""
    notes: str = ""
    generation_seconds: float = 0.0
    stats: tuple[tuple[str, int], ...] = field(default=())
    functions: tuple[str, ...] = FUNCTIONS
    """The functions of ``ALL_FUNCTIONS`` the peer exports."""

    def symbol(self, function: str) -> str:
        """The exported name of ``function`` (one of ``functions``)."""
        if function not in self.functions:
            raise ValueError(function)
        return f"{self.tag}_{function}"

    def compiler(self) -> str:
        """The compiler for ``language`` ($CC / $CXX, else gcc / g++)."""
        if self.language == "c":
            return os.environ.get("CC", "gcc")
        return os.environ.get("CXX", "g++")

    def shared_library_command(self, output: Path) -> list[str]:
        """A command line that builds ``output`` as a shared library."""
        return ([self.compiler(), *self.compile_flags, "-fPIC", "-shared",
                 *(f"-I{d}" for d in self.include_dirs), *(str(s) for s in self.sources),
                 "-o", str(output), *self.link_flags])

    def build_shared_library(self, output: Path) -> Path:
        """Compile the peer into ``output`` (raises on compiler errors)."""
        if not self.available:
            raise RuntimeError(f"{self.tag} is not available: {self.reason}")
        output.parent.mkdir(parents=True, exist_ok=True)
        result = subprocess.run(self.shared_library_command(output), capture_output=True, text=True)
        if result.returncode != 0:
            raise RuntimeError(f"compiling {self.tag} failed:\n{result.stderr[-4000:]}")
        return output
