"""Peer implementations (Pinocchio C++, CasADi C, SymForce C++) of the
dynamics benchmark, with a uniform C ABI; see ``build.py``.

Imports are lazy so that ``spatial`` (standard library only) can be used
in an interpreter without NumPy or Pinocchio.
"""

from __future__ import annotations

from typing import Any

__all__ = ["PeerVariant", "build_peers", "main"]


def __getattr__(name: str) -> Any:
    if name == "PeerVariant":
        from .variant import PeerVariant

        return PeerVariant
    if name in ("build_peers", "main"):
        from . import build

        return getattr(build, name)
    raise AttributeError(name)
