"""On-disk cache of derived symbolic models.

Derivation is deterministic given the robot file's bytes and the generator
itself, so a pickle keyed by (kind, sha256 of the file, sha256 of the
generator's Python sources and templates, SymPy version) can be reused;
editing any derivation code invalidates every entry. A missing, stale or unreadable cache entry is never an error: the
model is simply derived again. Set ``ROBOGEN_CACHE`` to choose the folder
(``off`` disables caching).
"""

from __future__ import annotations

import hashlib
import os
import pickle
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

from . import __version__

T = TypeVar("T")

_DEFAULT = Path(__file__).resolve().parent.parent / "build" / "cache"
#: The Jinja templates and the files copied verbatim into generated folders
#: (templates/common/): they shape the generated output as much as the code.
_TEMPLATES = Path(__file__).resolve().parent.parent / "templates"


def _source_digest() -> str:
    """Hash of the generator package's Python sources and of templates/
    (computed once)."""
    global _SOURCE_DIGEST
    if _SOURCE_DIGEST is None:
        digest = hashlib.sha256(__version__.encode())
        package = Path(__file__).resolve().parent
        for path in sorted(package.rglob("*.py")):
            digest.update(path.relative_to(package).as_posix().encode())
            digest.update(path.read_bytes())
        for path in sorted(p for p in _TEMPLATES.rglob("*") if p.is_file()):
            digest.update(b"templates/" + path.relative_to(_TEMPLATES).as_posix().encode())
            digest.update(path.read_bytes())
        _SOURCE_DIGEST = digest.hexdigest()[:16]
    return _SOURCE_DIGEST


_SOURCE_DIGEST: str | None = None


def cache_dir() -> Path | None:
    """The cache folder, or None when caching is off."""
    setting = os.environ.get("ROBOGEN_CACHE", "")
    if setting.lower() == "off":
        return None
    return Path(setting) if setting else _DEFAULT


def cached(kind: str, sha256: str, compute: Callable[[], T]) -> T:
    """Return the cached value for (kind, sha256, version) or compute and store it."""
    import sympy as sp  # here, not at import: the compiled eval path never loads SymPy

    folder = cache_dir()
    if folder is None:
        return compute()
    path = folder / f"{kind}-{sha256[:24]}-{_source_digest()}-sympy{sp.__version__}.pickle"
    if path.is_file():
        try:
            with path.open("rb") as handle:
                return pickle.load(handle)  # noqa: S301 - our own files, keyed by content hash
        except Exception:  # a corrupt or incompatible entry: derive again
            pass
    value = compute()
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=folder, delete=False, suffix=".tmp") as handle:
            pickle.dump(value, handle, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(handle.name, path)
    except OSError:
        pass
    return value
