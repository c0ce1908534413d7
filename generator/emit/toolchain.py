"""The C compiler and flags that every build of generated C uses.

The generated code is a product: it must compile cleanly under these flags
with gcc and clang. The harness build, the tests and the MEX build take the
flags from here, so there is one definition.
"""

from __future__ import annotations

import os
import shutil

#: Strict ISO C99: generated code compiles without a single warning.
STRICT_FLAGS = ("-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror")
#: Optimisation of the harness and test builds.
OPTIMISE_FLAGS = ("-O2",)
#: Optimisation of the model libraries that ``eval`` and the Python API load
#: (portable: no -march, as a cache entry may be shared between machines).
LIBRARY_FLAGS = ("-O3",)
#: The sanitizer build of the harness and the kernels (gcc): out-of-bounds
#: access and undefined behaviour abort the run instead of going unnoticed
#: (float-cast-overflow: gcc leaves it out of -fsanitize=undefined).
SANITIZE_FLAGS = ("-O1", "-g", "-fno-omit-frame-pointer", "-fsanitize=address,undefined,float-cast-overflow",
                  "-fno-sanitize-recover=all")
#: Environment of a sanitized run (no allocation to leak; report, then exit 1).
SANITIZE_ENV = {"ASAN_OPTIONS": "detect_leaks=0:abort_on_error=0:exitcode=86",
                "UBSAN_OPTIONS": "print_stacktrace=1:halt_on_error=1:exitcode=86"}


def c_compiler() -> str | None:
    """The C compiler to use: ``$CC``, else gcc, else cc; None when there is none."""
    return os.environ.get("CC") or shutil.which("gcc") or shutil.which("cc")
