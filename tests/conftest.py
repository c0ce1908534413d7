"""Shared fixtures of the robogen test suite.

* Every symbolic model is derived at most once per session (derivation is
  the slow part) and lazily, so that a test run that needs only one robot
  pays only for that one.
* ``ROBOGEN_CACHE`` points at a session temporary folder before anything is
  derived: the suite never reads or writes the developer's ``build/cache``
  and never sees a stale pickle from an older generator. Under pytest-xdist
  the workers of one run share that folder (its entries are written
  atomically), so a robot derived by one worker is not derived again by the
  other.
"""

from __future__ import annotations

import copy
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import sympy as sp
import yaml

from generator.describe import RobotDescription, load_description

ROOT = Path(__file__).resolve().parents[1]
ROBOTS_DIR = ROOT / "robots"
ROBOT_NAMES = tuple(sorted(p.stem for p in ROBOTS_DIR.glob("*.yaml")))
SHIPPED = ("enp3dof", "planar2r", "puma560", "scara")


@pytest.fixture(scope="session", autouse=True)
def robogen_cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Session cache folder for derived models (set before any derivation)."""
    if os.environ.get("PYTEST_XDIST_WORKER"):
        folder = tmp_path_factory.getbasetemp().parent / "robogen_cache"  # one per run, shared by the workers
        folder.mkdir(exist_ok=True)
    else:
        folder = tmp_path_factory.mktemp("robogen_cache")
    previous = os.environ.get("ROBOGEN_CACHE")
    os.environ["ROBOGEN_CACHE"] = str(folder)
    yield folder
    if previous is None:
        os.environ.pop("ROBOGEN_CACHE", None)
    else:
        os.environ["ROBOGEN_CACHE"] = previous


@pytest.fixture(scope="session")
def robot_paths() -> list[Path]:
    """Every shipped robot file."""
    paths = sorted(ROBOTS_DIR.glob("*.yaml"))
    assert paths, f"no robot files in {ROBOTS_DIR}"
    return paths


@pytest.fixture(params=ROBOT_NAMES)
def robot_name(request: pytest.FixtureRequest) -> str:
    """Parametrizes a test over every shipped robot."""
    return request.param


@pytest.fixture(scope="session")
def desc() -> Callable[[str], RobotDescription]:
    """``desc(name)``: the loaded description of ``robots/<name>.yaml``."""
    loaded: dict[str, RobotDescription] = {}

    def load(name: str) -> RobotDescription:
        if name not in loaded:
            loaded[name] = load_description(ROBOTS_DIR / f"{name}.yaml")
        return loaded[name]

    return load


class _Lazy(dict):
    """A dict that computes a missing entry once, on first access."""

    def __init__(self, make: Callable[[str], Any]) -> None:
        super().__init__()
        self._make = make

    def __missing__(self, key: str) -> Any:
        value = self._make(key)
        self[key] = value
        return value


@pytest.fixture(scope="session")
def models(robogen_cache: Path, desc: Callable[[str], RobotDescription]) -> dict:
    """name -> RobotModel (generator.derive.model.derive_model), derived once.

    These tests cover the kinematic foundation: when ``derive_model`` can
    skip the (slow) dynamic formulations, it is asked to.
    """
    return _Lazy(lambda name: derive_kinematic_model(desc(name)))


@pytest.fixture(scope="session")
def dynamic_models(robogen_cache: Path, desc: Callable[[str], RobotDescription]) -> Callable[[str], Any]:
    """name -> RobotModel with both dynamic formulations (``derive_model``), derived once."""
    from generator.derive.model import derive_model

    cache: dict[str, Any] = {}

    def get(name: str) -> Any:
        if name not in cache:
            cache[name] = derive_model(desc(name))
        return cache[name]

    return get


def derive_kinematic_model(description: RobotDescription):
    """``derive_model`` without the dynamic formulations where it allows that."""
    import inspect

    from generator.derive.model import derive_model

    options = {"dynamics": False} if "dynamics" in inspect.signature(derive_model).parameters else {}
    return derive_model(description, **options)


@pytest.fixture(scope="session")
def numeric(models: dict) -> dict:
    """name -> NumericModel (lambdified reference evaluation), built once."""
    from generator.derive.model import NumericModel

    return _Lazy(lambda name: NumericModel(models[name]))


# the generated blocks (tests/test_blocks_*.py)


@pytest.fixture(scope="session")
def blocks(tmp_path_factory: pytest.TempPathFactory) -> Callable[..., Any]:
    """``blocks(robot, compiler="gcc")``: the compiled blocks of a robot
    (tests.cblocks.CompiledBlocks), built once per session."""
    from .cblocks import CompiledBlocks

    build = tmp_path_factory.mktemp("cblocks")
    cache: dict[tuple[str, str], CompiledBlocks] = {}

    def get(robot: str, compiler: str = "gcc") -> CompiledBlocks:
        if (robot, compiler) not in cache:
            cache[robot, compiler] = CompiledBlocks(robot, build, compiler)
        return cache[robot, compiler]

    return get


@pytest.fixture(scope="session")
def reference(robogen_cache: Path, desc: Callable[[str], RobotDescription]) -> Callable[[str], tuple]:
    """``reference(robot)``: (RobotModel with dynamics, NumericModel), derived once."""
    from generator.derive.model import NumericModel, derive_model

    cache: dict[str, tuple] = {}

    def get(robot: str) -> tuple:
        if robot not in cache:
            model = derive_model(desc(robot))
            cache[robot] = (model, NumericModel(model))
        return cache[robot]

    return get


@pytest.fixture(scope="session")
def gains(reference: Callable[[str], tuple]) -> Callable[[str, str], Any]:
    """``gains(robot, controller)``: generator.control.gains.controller_gains(model, controller, 50)."""
    from generator.control.gains import controller_gains

    cache: dict[tuple[str, str], Any] = {}

    def get(robot: str, controller: str) -> Any:
        if (robot, controller) not in cache:
            cache[robot, controller] = controller_gains(reference(robot)[0], controller, 50.0)
        return cache[robot, controller]

    return get


def load_robot_dict(name: str = "enp3dof") -> dict[str, Any]:
    """The parsed YAML of a shipped robot, as plain Python data."""
    return yaml.safe_load((ROBOTS_DIR / f"{name}.yaml").read_text())


@pytest.fixture
def robot_variant(tmp_path: Path) -> Callable[..., Path]:
    """``robot_variant(mutate, base="enp3dof", filename="robot.yaml")``:
    writes a modified copy of a shipped robot file to ``tmp_path``.

    ``mutate`` receives the parsed YAML dict and changes it in place (or
    returns a replacement). ``None`` writes an unmodified copy.
    """
    counter = {"n": 0}

    def write(
        mutate: Callable[[dict[str, Any]], Any] | None = None,
        base: str = "enp3dof",
        filename: str | None = None,
    ) -> Path:
        data = copy.deepcopy(load_robot_dict(base))
        if mutate is not None:
            replaced = mutate(data)
            if replaced is not None:
                data = replaced
        counter["n"] += 1
        path = tmp_path / (filename or f"variant{counter['n']}.yaml")
        path.write_text(yaml.safe_dump(data, sort_keys=False))
        return path

    return write


def trig_poly_remainder(expr: sp.Expr) -> sp.Expr:
    """Canonical form of a polynomial in sines and cosines of symbols.

    ``expand_trig`` rewrites sines/cosines of sums and integer multiples in
    terms of sin(x), cos(x) of the single symbols; these are replaced by
    polynomial variables s_x, c_x and the polynomial is reduced modulo the
    ideal generated by s_x^2 + c_x^2 - 1. Those generators have pairwise
    coprime leading terms s_x^2, so they form a Groebner basis and the
    remainder is unique: it is zero exactly when ``expr`` vanishes
    identically (for a polynomial in sines and cosines).
    """
    expanded = sp.expand(sp.expand_trig(sp.expand(expr)))
    atoms = expanded.atoms(sp.sin, sp.cos)
    if not atoms or any(not atom.args[0].is_Symbol for atom in atoms):
        return sp.simplify(expanded)  # not a polynomial in sin/cos of symbols
    angles = sorted({atom.args[0] for atom in atoms}, key=sp.default_sort_key)
    sines = [sp.Dummy(f"s_{x}") for x in angles]
    cosines = [sp.Dummy(f"c_{x}") for x in angles]
    replace = {}
    for x, s_x, c_x in zip(angles, sines, cosines):
        replace[sp.sin(x)] = s_x
        replace[sp.cos(x)] = c_x
    poly = sp.expand(expanded.xreplace(replace))
    if poly.has(sp.sin, sp.cos, sp.tan):
        return sp.simplify(expanded)
    relations = [s_x**2 + c_x**2 - 1 for s_x, c_x in zip(sines, cosines)]
    others = sorted(poly.free_symbols - set(sines) - set(cosines), key=sp.default_sort_key)
    _, remainder = sp.reduced(poly, relations, *sines, *cosines, *others, order="lex")
    return sp.expand(remainder)


def assert_sym_zero(expr: sp.Expr, what: str = "") -> None:
    """Assert that a polynomial in sines and cosines is identically zero."""
    remainder = trig_poly_remainder(expr)
    assert remainder == 0, f"{what}: difference does not simplify to zero: {remainder}"
