"""Provenance of generated files, and the one way input text reaches C.

Every generated file opens with the same header: the robot, the source file
and its sha256, the template and the generator's versions. :class:`Provenance`
is that record, shared by the model, block and S-function plans.

Text from a robot file (its title, parameter units and docs, the source
path) reaches generated C only inside comments, and only through
:func:`generator.emit.ctext.c_text`.
"""

from __future__ import annotations

from dataclasses import dataclass

import jinja2
import sympy as sp

from .. import __version__
from ..describe.robot import RobotDescription
from .ctext import CText, c_text, require_c_text


def versions_line() -> str:
    """The generator's and its code-generation libraries' versions."""
    return f"generator {__version__} (sympy {sp.__version__}, jinja2 {jinja2.__version__})"


@dataclass(frozen=True)
class Provenance:
    """Where a generated file comes from; the header of every generated file."""

    robot: str  #: C prefix of the file's symbols (the robot name, or the variant's prefix)
    upper: str  #: the prefix in capitals, for macros
    title: CText  #: the robot's title, made by c_text()
    source: CText  #: the robot file as recorded (relative path or file name), made by c_text()
    sha256: str  #: of the robot file's bytes
    versions: str
    specialised: bool  #: parameters folded in as constants
    overlay: CText = CText("")  #: the parameter overlay, ``FILE (sha256 HEX)``, made by c_text(); empty without
    identity: str = ""  #: sha256 of robot file and overlay together (MANIFEST source_sha256); empty without

    def __post_init__(self) -> None:
        require_c_text(self, "title", "source", "overlay")


def provenance_of(desc: RobotDescription, source: str, *, prefix: str | None = None,
               specialised: bool = False) -> Provenance:
    """The provenance of the files generated for ``desc`` with symbol prefix ``prefix``."""
    name = prefix or desc.name
    return Provenance(robot=name, upper=name.upper(), title=c_text(desc.title),
                      source=c_text(source), sha256=desc.derivation_key, versions=versions_line(),
                      specialised=specialised, overlay=c_text(desc.overlay),
                      identity=desc.sha256 if desc.overlay else "")
