"""Parameter overlays (``--params FILE``): new default values for named
parameters of a robot file, e.g. identified ones.

    # provenance as comments
    robot: enp3dof          # must be the robot file's name
    parameters: {m2: 1.41, lg2: 0.151}

An overlay changes only defaults, and no derivation reads a default (the
models are symbolic in p; defaults reach the emitted defaults, the numeric
checks and the model-based gains). So the overlaid description keeps the
robot file's sha256 as ``derivation_sha256`` (the derivation cache stays
valid and is reused) and gets an identity of its own as ``sha256``, the
hash of the file's and the overlay's hashes: whatever holds emitted
defaults (the compiled model cache, a MANIFEST's ``source_sha256``) never
mixes the two.
"""

from __future__ import annotations

import dataclasses
import hashlib
import re
from dataclasses import dataclass
from pathlib import Path

import yaml

from ..errors import DescriptionError
from .reader import Reader, kind_of, parse_yaml, read_bytes, show
from .robot import RobotDescription

#: A value: a decimal number (YAML 1.1 reads ``1e-5``, without a dot, as text)
_NUMBER_TEXT = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?\Z")
#: Largest overlay file read (bytes): a few hundred parameters fit in far less.
MAX_OVERLAY_BYTES = 64 * 1024


@dataclass(frozen=True)
class ParameterOverlay:
    """A validated overlay file.

    Attributes:
        source: the file as given.
        sha256: of its bytes.
        robot: the robot name it is for.
        values: parameter name -> new default (SI units), in file order.
    """

    source: str
    sha256: str
    robot: str
    values: dict[str, float]

    @property
    def provenance(self) -> str:
        """``FILE (sha256 HEX)``, as generated headers record it."""
        return f"{Path(self.source).name} (sha256 {self.sha256})"


def load_overlay(path: str | Path) -> ParameterOverlay:
    """Read and validate an overlay file (not yet against a robot).

    Raises:
        DescriptionError: unreadable, larger than MAX_OVERLAY_BYTES, not YAML,
            not a mapping of ``robot`` and ``parameters``, or a value that is
            not a finite number.
    """
    source = str(path)
    raw = read_bytes(path, MAX_OVERLAY_BYTES)
    rd = Reader(source)
    top = rd.mapping(parse_yaml(raw, source), "", {"robot", "parameters"}, {"robot", "parameters"})
    robot = rd.text(top["robot"], "robot")
    table = rd.mapping(top["parameters"], "parameters")
    values = {}
    for name, value in table.items():
        key = f"parameters.{name}"
        if isinstance(value, bool) or not isinstance(value, (int, float, str)) \
                or (isinstance(value, str) and not _NUMBER_TEXT.match(value.strip())):
            raise rd.fail(key, f"expected a number, got {kind_of(value)} {show(value)}")
        values[name] = rd.number(value, key)
    return ParameterOverlay(source, hashlib.sha256(raw).hexdigest(), robot, values)


def overlay_values(overlay: ParameterOverlay, robot: str, names: list[str] | tuple[str, ...]) -> dict[str, float]:
    """The overlay's values, checked against a robot's name and parameters.

    Raises:
        DescriptionError: the overlay is for another robot, or names a
            parameter the robot does not have (naming the overlay file).
    """
    rd = Reader(overlay.source)
    if overlay.robot != robot:
        raise rd.fail("robot", f"the overlay is for {show(overlay.robot)}, the robot file is {show(robot)}")
    for name in overlay.values:
        if name not in names:
            raise rd.fail(f"parameters.{name}", f"{robot} has no such parameter (parameters: {', '.join(names)})")
    return dict(overlay.values)


def apply_overlay(desc: RobotDescription, overlay: ParameterOverlay) -> RobotDescription:
    """``desc`` with the overlay's defaults, validated by the robot file's
    loader (magnitudes, the inertia at the new defaults): the file is read
    again with its ``parameters`` values replaced.

    Raises:
        DescriptionError: see :func:`overlay_values`; or the robot file is not
            valid with these values (the overlay is named, the loader's
            message follows).
    """
    from .loader import parse_description

    values = overlay_values(overlay, desc.name, [p.name for p in desc.parameters])
    data = parse_yaml(read_bytes(desc.source), desc.source)
    table = data.get("parameters") or {}
    for name, value in values.items():
        entry = table[name]
        if isinstance(entry, dict):
            entry["value"] = value
        else:
            table[name] = value
    try:
        replaced = parse_description(yaml.safe_dump(data, sort_keys=False), source=desc.source)
    except DescriptionError as exc:
        raise DescriptionError(overlay.source, "parameters", f"with these values {desc.source} is not valid: "
                                                            f"{exc.key}: {exc.message}") from None
    identity = hashlib.sha256(f"{desc.sha256} {overlay.sha256}".encode()).hexdigest()
    return dataclasses.replace(replaced, sha256=identity, derivation_sha256=desc.sha256,
                               overlay=overlay.provenance)


def plain_description(desc: RobotDescription) -> RobotDescription:
    """The robot file's own description of an overlaid one (``desc`` itself
    without an overlay)."""
    from .loader import load_description

    return load_description(desc.source) if desc.overlay else desc
