"""Build and verify the peer implementations of the C/C++ benchmark.

``build_peers(robot_yaml, out_dir)`` writes the sources of the peers
(Pinocchio C++; CasADi C and SymForce C++, each traced from the spatial
recursions and from the 3-D link-frame ones; plain SymPy C) for one robot and returns their
``PeerVariant``s. ``main()`` does it for the three benchmark robots,
compiles every peer into a shared library, and compares it through ctypes
with Pinocchio's Python API on 1000 seeded random states.

Run: ``cd /work/main && PYTHONPATH=. .venv/bin/python -m benchmarks.peers.build``
"""

from __future__ import annotations

import argparse
import ctypes
import hashlib
import re
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

if __package__ in (None, ""):  # run as a script
    sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
    __package__ = "benchmarks.peers"

import numpy as np  # noqa: E402
import pinocchio as pin  # noqa: E402

from . import casadi_peer, pinocchio_peer, sympy_peer, symforce_peer  # noqa: E402
from .linkframe import FORMS  # noqa: E402
from .reference import chain_from_model, position_bounds, reference_model  # noqa: E402
from .variant import FUNCTIONS, PeerVariant  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
ROBOTS = (ROOT / "robots" / "enp3dof.yaml", ROOT / "robots" / "puma560.yaml",
          ROOT / "benchmarks" / "robots" / "panda.yaml")
DEFAULT_OUT = ROOT / "build" / "bench"
TOLERANCE = 1e-10
STATES = 1000
SEED = 7


def robot_tag(model: pin.Model) -> str:
    """The robot part of a peer tag: the model name as a C identifier."""
    tag = re.sub(r"\W", "_", model.name)
    return tag if tag and not tag[0].isdigit() else f"r_{tag}"


def default_out_dir(robot_yaml: Path) -> Path:
    """``build/bench/<robot>/peers`` (build/ is not committed)."""
    return DEFAULT_OUT / Path(robot_yaml).stem / "peers"


def _failed(tag: str, peer: str, robot: str, nv: int, language: str, exc: Exception) -> PeerVariant:
    return PeerVariant(tag=tag, peer=peer, robot=robot, nv=nv, language=language, sources=(),
                       available=False, reason=f"{type(exc).__name__}: {exc}")


def build_peers(robot_yaml: Path, out_dir: Path | None = None,
                functions: Sequence[str] = FUNCTIONS) -> list[PeerVariant]:
    """Write the Pinocchio, CasADi (two forms), SymForce (two forms) and SymPy peers of one robot.

    The semantics of every peer are the oracle's ``pin.Model`` of
    ``robot_yaml``. Sources go to ``out_dir`` (default
    ``build/bench/<robot>/peers``); nothing is compiled here. SymForce and
    SymPy (which have no derivative functions) are left out when none of
    ``functions`` is one of ``FUNCTIONS``.
    """
    robot_yaml = Path(robot_yaml)
    out_dir = Path(out_dir) if out_dir is not None else default_out_dir(robot_yaml)
    model = reference_model(robot_yaml)
    chain = chain_from_model(model)
    robot = robot_tag(model)
    variants = [pinocchio_peer.build(model, robot, out_dir)]
    for form in FORMS:
        try:
            variants.append(casadi_peer.build(chain, robot, out_dir, form))
        except Exception as exc:  # a peer that cannot be generated is reported, not fatal
            variants.append(_failed(f"casadi_{form}_{robot}", casadi_peer.peer_name(form), robot,
                                    model.nv, "c", exc))
    try:
        eigen: Path | None = pinocchio_peer.include_dirs()[1]
    except (FileNotFoundError, ImportError):
        eigen = None
    if set(functions).isdisjoint(FUNCTIONS):
        return variants
    for form in FORMS:
        try:
            variants.append(symforce_peer.build(chain, robot, out_dir, eigen, form))
        except Exception as exc:
            variants.append(_failed(f"symforce_{form}_{robot}", symforce_peer.peer_name(form), robot,
                                    model.nv, "c++", exc))
    try:
        variants.append(sympy_peer.build(chain, robot, out_dir))
    except Exception as exc:
        variants.append(_failed(f"sympy_{robot}", "sympy", robot, model.nv, "c", exc))
    return variants


# ------------------------------------------------------------ verification


def compile_cached(variant: PeerVariant, library: Path) -> tuple[Path, float]:
    """Build ``library`` unless a build from identical command and sources exists.

    Returns the path and the compile seconds (0.0 when cached).
    """
    command = variant.shared_library_command(library)
    digest = hashlib.sha256(" ".join(command).encode())
    generated = {f for s in variant.sources for f in s.parent.glob(f"{variant.tag}*")
                 if f.suffix in (".c", ".cc", ".h")}
    for path in sorted(generated | set(variant.sources)):
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    key = library.with_suffix(".key")
    if library.exists() and key.exists() and key.read_text() == digest.hexdigest():
        return library, 0.0
    start = time.perf_counter()
    variant.build_shared_library(library)
    key.write_text(digest.hexdigest())
    return library, time.perf_counter() - start


_DOUBLE_P = ctypes.POINTER(ctypes.c_double)


@dataclass
class PeerLibrary:
    """A compiled peer, callable on NumPy arrays."""

    variant: PeerVariant
    handle: ctypes.CDLL

    @classmethod
    def load(cls, variant: PeerVariant, library: Path) -> "PeerLibrary":
        handle = ctypes.CDLL(str(library))
        for function, n_args in (("rnea", 4), ("crba", 2), ("aba", 4)):
            fn = getattr(handle, variant.symbol(function))
            fn.argtypes = [_DOUBLE_P] * n_args
            fn.restype = None
        if variant.init_symbol:
            init = getattr(handle, variant.init_symbol)
            init.argtypes, init.restype = [], None
            init()
        return cls(variant, handle)

    def _call(self, function: str, *arrays: np.ndarray, out_size: int) -> np.ndarray:
        out = np.zeros(out_size)
        args = [np.ascontiguousarray(a, dtype=float) for a in arrays]
        getattr(self.handle, self.variant.symbol(function))(
            *(a.ctypes.data_as(_DOUBLE_P) for a in args), out.ctypes.data_as(_DOUBLE_P))
        return out

    def rnea(self, q: np.ndarray, dq: np.ndarray, ddq: np.ndarray) -> np.ndarray:
        return self._call("rnea", q, dq, ddq, out_size=len(q))

    def crba(self, q: np.ndarray) -> np.ndarray:
        n = len(q)
        return self._call("crba", q, out_size=n * n).reshape((n, n), order="F")

    def aba(self, q: np.ndarray, dq: np.ndarray, tau: np.ndarray) -> np.ndarray:
        return self._call("aba", q, dq, tau, out_size=len(q))


@dataclass(frozen=True)
class Reference:
    """Seeded random states and Pinocchio's answers on them."""

    q: np.ndarray
    dq: np.ndarray
    ddq: np.ndarray
    tau_in: np.ndarray
    tau: np.ndarray
    mass: np.ndarray
    ddq_out: np.ndarray


def reference_states(robot_yaml: Path, model: pin.Model, count: int = STATES,
                     seed: int = SEED) -> Reference:
    """q within the joint limits, dq, ddq and tau uniform in [-1, 1], and the references."""
    rng = np.random.default_rng(seed)
    n = model.nv
    lower, upper = position_bounds(robot_yaml, model)
    q = lower + (upper - lower) * rng.random((count, n))
    dq, ddq, tau_in = (rng.uniform(-1.0, 1.0, (count, n)) for _ in range(3))
    data = model.createData()
    tau = np.array([pin.rnea(model, data, *s) for s in zip(q, dq, ddq)])
    mass = np.empty((count, n, n))
    for k in range(count):
        m = pin.crba(model, data, q[k])
        mass[k] = np.triu(m) + np.triu(m, 1).T
    ddq_out = np.array([pin.aba(model, data, *s) for s in zip(q, dq, tau_in)])
    return Reference(q, dq, ddq, tau_in, tau, mass, ddq_out)


def relative_error(value: np.ndarray, ref: np.ndarray) -> float:
    """max |value - ref| / max(1, |ref|), elementwise."""
    return float(np.max(np.abs(value - ref) / np.maximum(1.0, np.abs(ref))))


def verify(peer: PeerLibrary, ref: Reference) -> dict[str, float]:
    """The largest relative errors of rnea, crba and aba over all states."""
    errors = dict.fromkeys(FUNCTIONS, 0.0)
    for k in range(len(ref.q)):
        errors["rnea"] = max(errors["rnea"], relative_error(peer.rnea(ref.q[k], ref.dq[k], ref.ddq[k]), ref.tau[k]))
        errors["crba"] = max(errors["crba"], relative_error(peer.crba(ref.q[k]), ref.mass[k]))
        errors["aba"] = max(errors["aba"], relative_error(peer.aba(ref.q[k], ref.dq[k], ref.tau_in[k]), ref.ddq_out[k]))
    return errors


def pinocchio_aba_armature(peer: PeerLibrary, model: pin.Model, ref: Reference) -> tuple[float, float]:
    """Does Pinocchio's (C++) ABA include the armature?

    Compares its ABA with M^-1 (tau - rnea(q, dq, 0)), M from its CRBA
    (armature on the diagonal), and with the same solve without the
    armature. Returns both max relative errors: the first small and the
    second large means the armature is included.
    """
    with_arm = without = 0.0
    arm = np.diag(np.asarray(model.armature, dtype=float))
    zero = np.zeros(model.nv)
    for k in range(min(200, len(ref.q))):
        q, dq, tau = ref.q[k], ref.dq[k], ref.tau_in[k]
        m = peer.crba(q)
        rhs = tau - peer.rnea(q, dq, zero)
        ddq = peer.aba(q, dq, tau)
        with_arm = max(with_arm, relative_error(ddq, np.linalg.solve(m, rhs)))
        without = max(without, relative_error(ddq, np.linalg.solve(m - arm, rhs)))
    return with_arm, without


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=None, help="root of the output (default build/bench)")
    parser.add_argument("--jobs", type=int, default=2, help="parallel compilations")
    parser.add_argument("--states", type=int, default=STATES)
    parser.add_argument("robots", nargs="*", type=Path, default=list(ROBOTS))
    args = parser.parse_args(argv)
    failures = 0
    built: list[tuple[Path, pin.Model, list[PeerVariant]]] = []
    for robot_yaml in args.robots:
        out_dir = (args.out / robot_yaml.stem / "peers") if args.out else default_out_dir(robot_yaml)
        variants = build_peers(robot_yaml, out_dir)
        built.append((out_dir, reference_model(robot_yaml), variants))
        for v in variants:
            stats = " ".join(f"{k}={val}" for k, val in v.stats)
            state = "" if v.available else f"  UNAVAILABLE: {v.reason}"
            print(f"generated {v.tag:20s} {v.generation_seconds:7.2f} s  {stats}{state}", flush=True)
            failures += not v.available

    jobs = [(v, out_dir / "lib" / f"lib{v.tag}.so") for out_dir, _, vs in built for v in vs if v.available]
    compiled: dict[str, tuple[Path, float]] = {}
    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = {v.tag: pool.submit(compile_cached, v, lib) for v, lib in jobs}
        for tag, future in futures.items():
            try:
                compiled[tag] = future.result()
                print(f"compiled  {tag:20s} {compiled[tag][1]:7.1f} s" + (" (cached)" if compiled[tag][1] == 0 else ""), flush=True)
            except RuntimeError as exc:
                print(f"compile FAILED {tag}: {exc}", flush=True)
                failures += 1

    print(f"\nmax relative error (|err| / max(1, |ref|)) over {args.states} states, seed {SEED}; tolerance {TOLERANCE:g}")
    print(f"{'peer':22s} {'rnea':>10s} {'crba':>10s} {'aba':>10s}")
    for _, model, variants in built:
        robot_yaml = next(r for r in args.robots if reference_model(r).name == model.name)
        ref = reference_states(robot_yaml, model, args.states)
        for v in variants:
            if v.tag not in compiled:
                continue
            peer = PeerLibrary.load(v, compiled[v.tag][0])
            errors = verify(peer, ref)
            ok = all(e <= TOLERANCE for e in errors.values())
            failures += not ok
            print(f"{v.tag:22s} " + " ".join(f"{errors[f]:10.2e}" for f in FUNCTIONS) + ("" if ok else "  FAIL"))
            if v.peer == "pinocchio" and np.any(np.asarray(model.armature) != 0):
                with_arm, without = pinocchio_aba_armature(peer, model, ref)
                print(f"{'':22s} Pinocchio C++ ABA vs M^-1(tau - b): with armature {with_arm:.1e},"
                      f" without {without:.1e} -> armature {'included' if with_arm < 1e-9 < without else 'NOT included'}")
    print("all peers verified" if failures == 0 else f"{failures} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
