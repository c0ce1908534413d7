"""A scenario as an FMI 2.0 co-simulation FMU (``python -m generator fmu``).

The FMU is the harness itself behind the FMI interface: its sources are
the robot's generated S-functions and model (the very C ``sim`` builds the
harness from), ``sfunctions/harness.c`` as the simulation core and
``sfunctions/fmu_fmi2.c`` as the wrapper; its resources hold the scenario's
harness configuration (:func:`generator.simulate.config.harness_config`),
which the FMU reads at instantiation with the harness' own reader. So an
FMU run and a ``sim`` run step the same code from the same numbers.

One registry, :func:`fmu_variables`, lists the FMU's variables (name, value
reference, causality, unit, the C number it is); it renders both the
``modelDescription.xml`` and the C value-reference table ``fmu_variables.h``
(templates/fmu/). Variables, with SI units (joint i: rad or m):

* parameters: ``dt`` (s, the base step, fixed); ``payload`` (kg, fixed: a
  point mass at the tool origin from t = 0, the scenario format's payload
  perturbation at time 0; robots whose last link's inertial entries are
  plain parameters); per joint ``kp<i>``,
  ``ki<i>``, ``kd<i>`` of the joint-space controllers (pd, pid, dpid, ctc,
  cascade; fixed: set before the end of initialisation); per perturbation of
  the scenario ``perturbation<k>`` (N m or V, its amplitude; tunable);
* inputs: ``tau<i>`` (N m), a joint torque added to the plant's, held over
  each communication step;
* outputs: ``q<i>``, ``dq<i>``, ``qd<i>`` (the reference), ``u<i>`` (the
  controller's torque command) and, for the current and voltage drives,
  ``i<i>`` (the drive current, A); names as the columns of ``log.csv``.
"""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import tempfile
import time
import zipfile
from dataclasses import dataclass, replace
from pathlib import Path

from .. import __version__
from ..describe.overlay import plain_description
from ..emit.ctext import c_text
from ..emit.render import render_template
from ..emit.toolchain import OPTIMISE_FLAGS, STRICT_FLAGS, BuildFailed, build_command, c_compiler, compile_and_link
from ..errors import GeneratorError, UsageError
from ..native.models import model_source
from ..simulate.config import harness_config
from ..simulate.scenario import Scenario, payload_parameters

ROOT = Path(__file__).resolve().parents[2]
SFUNCTIONS = ROOT / "sfunctions"
#: The hand-written C of the FMU, copied into its sources/.
CORE_FILES = ("fmu_fmi2.c", "fmi2_lite.h", "harness.c", "simstruc_lite.h", "csv_log.h", "sl_register.h")
#: The controllers whose kp, ki, kd lines are one gain per joint (ki: those with an integral action).
JOINT_GAIN_CONTROLLERS = {"pd": "kp kd", "pid": "kp ki kd", "dpid": "kp ki kd", "ctc": "kp kd",
                          "cascade": "kp ki kd"}
CONFIG_NAME = "harness.cfg"


class FmuError(GeneratorError):
    """The FMU could not be built."""


@dataclass(frozen=True)
class FmuVariable:
    """One scalar variable of the FMU."""

    name: str
    causality: str  #: parameter, input or output
    variability: str  #: fixed, tunable or continuous
    unit: str
    description: str
    slot: str  #: the C lvalue of its number, with ``w`` the fmu_instance and ``s`` its simulation
    start: str | None = None  #: repr of the start value (parameters and inputs)
    vr: int = 0

    @property
    def initial(self) -> str | None:
        """FMI's ``initial`` attribute: exact for parameters, none for inputs, calculated outputs."""
        return {"parameter": "exact", "output": "calculated"}.get(self.causality)

    @property
    def access(self) -> str:
        """The C access code of fmu_fmi2.c."""
        if self.causality == "output":
            return "FMU_OUTPUT"
        if self.causality == "input":
            return "FMU_INPUT"
        return "FMU_TUNABLE" if self.variability == "tunable" else "FMU_FIXED"


@dataclass(frozen=True)
class PayloadTable:
    """What the C needs to put a point mass at the tool (``payload_parameters``'
    formula at the scenario's plant parameters): the last link's mass (kg),
    COM (m), inertia about the COM (kg m^2, row-major), the tool point (m),
    and the plant-parameter index of each of mass, com x y z, Ixx Iyy Izz Ixy
    Ixz Iyz (-1: a constant the payload leaves unchanged). Numbers as repr."""

    mass: str
    com: list[str]
    inertia: list[str]
    tool: list[str]
    targets: list[int]


def payload_table(scenario: Scenario) -> PayloadTable | None:
    """The payload data of a scenario's robot; None when a payload cannot be added."""
    desc = scenario.robot
    try:
        payload_parameters(desc, 1.0, scenario.plant_parameters)
    except GeneratorError:
        return None
    subs = dict(zip(desc.parameter_symbols, scenario.plant_parameters))
    link = desc.joints[-1].inertial
    index = {symbol: k for k, symbol in enumerate(desc.parameter_symbols)}

    def number(expr) -> str:
        return repr(float(expr.subs(subs)))

    exprs = [link.mass, *link.com, *link.inertia]
    return PayloadTable(number(link.mass), [number(v) for v in link.com],
                        [number(v) for v in link.inertia_matrix()], [number(v) for v in desc.tool[:3, 3]],
                        [index.get(e, -1) for e in exprs])


def _gain_units(joint_type: str) -> dict[str, str]:
    """Units of the gains of a joint: force or torque per position error, its integral and rate."""
    if joint_type == "prismatic":
        return {"kp": "N/m", "ki": "N/(m.s)", "kd": "N.s/m"}
    return {"kp": "N.m/rad", "ki": "N.m/(rad.s)", "kd": "N.m.s/rad"}


def fmu_variables(scenario: Scenario) -> list[FmuVariable]:
    """The FMU's variables of a scenario, value references 0, 1, ... in order."""
    joints = scenario.robot.joints
    n = len(joints)
    c = scenario.controller
    out: list[FmuVariable] = [FmuVariable("dt", "parameter", "fixed", "s", "base step of the fixed-step solver",
                                          "s->c.dt", repr(scenario.step))]
    if payload_table(scenario) is not None:
        out.append(FmuVariable("payload", "parameter", "fixed", "kg",
                               "point mass at the tool origin from t = 0 (the plant's, unknown to the controller)",
                               "w->payload", "0.0"))
    gains = JOINT_GAIN_CONTROLLERS.get(c.kind, "").split()
    names = {"kp": "proportional", "ki": "integral", "kd": "derivative"}
    for gain in gains:
        values = getattr(c, gain)
        for i, joint in enumerate(joints):
            out.append(FmuVariable(f"{gain}{i + 1}", "parameter", "fixed", _gain_units(joint.type)[gain],
                                   f"{c.kind} {names[gain]} gain of joint {i + 1}", f"s->c.{gain}[{i}]",
                                   repr(float(values[i]))))
    for k, event in enumerate(scenario.joint_events):
        where = "every joint" if event.joint < 0 else f"joint {event.joint + 1}"
        what = "joint torque (N m)" if event.kind == "torque" else "H-bridge supply change (V)"
        out.append(FmuVariable(f"perturbation{k + 1}", "parameter", "tunable", "N.m" if event.kind == "torque" else "V",
                               f"{what} on {where} for {event.start!r} <= t < {event.end!r} s",
                               f"s->c.torque[{k}].value", repr(float(event.value))))
    units = [("rad", "rad/s") if j.type == "revolute" else ("m", "m/s") for j in joints]
    force = ["N.m" if j.type == "revolute" else "N" for j in joints]
    for i in range(n):
        out.append(FmuVariable(f"tau{i + 1}", "input", "continuous", force[i],
                               f"perturbation torque of joint {i + 1}, added to the plant's", f"w->tau_in[{i}]",
                               "0.0"))
    signals = [("q", 0, "position of joint {}", "s->plant.S.out[0][{}]"),
               ("dq", 1, "velocity of joint {}", "s->plant.S.out[1][{}]"),
               ("qd", 0, "reference (desired position) of joint {}", "s->traj.S.out[0][{}]"),
               ("u", 2, "controller output (torque command) of joint {}", "s->torque_cmd[{}]")]
    if scenario.drive.mode != "torque":
        signals.append(("i", 3, "drive (motor) current of joint {}", "s->plant.S.out[2][{}]"))
    for prefix, kind, text, slot in signals:
        for i in range(n):
            unit = units[i][kind] if kind < 2 else (force[i] if kind == 2 else "A")
            out.append(FmuVariable(f"{prefix}{i + 1}", "output", "continuous", unit, text.format(i + 1),
                                   slot.format(i)))
    return [replace(v, vr=k) for k, v in enumerate(out)]


def model_identifier(scenario: Scenario) -> str:
    """The FMU's model identifier (a C identifier: the binary's name)."""
    return "robogen_" + re.sub(r"[^A-Za-z0-9_]", "_", scenario.name)


def _xml(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace('"', "&quot;")


def model_description(scenario: Scenario, variables: list[FmuVariable], guid: str) -> str:
    """``modelDescription.xml`` of the FMU."""
    escaped = [replace(v, description=_xml(v.description)) for v in variables]
    return render_template(
        "fmu/modelDescription.xml.jinja", version=__version__, source=_xml(Path(scenario.source).name),
        model_name=_xml(scenario.name), guid=guid, identifier=model_identifier(scenario),
        description=_xml(f"{scenario.title} (robot {scenario.robot.name}, controller {scenario.controller.kind})"),
        units=sorted({v.unit for v in variables}), stop_time=repr(scenario.duration),
        step_size=repr(scenario.step * scenario.solver.log_every), variables=escaped,
        outputs=[k + 1 for k, v in enumerate(variables) if v.causality == "output"])


def variable_table(scenario: Scenario, variables: list[FmuVariable], guid: str) -> str:
    """``fmu_variables.h``: the C value-reference table."""
    # the only text in the C that is not the generator's own: the scenario's file name, and the
    # variables' names and units, through the one escaping function
    commented = [replace(v, name=c_text(v.name), unit=c_text(v.unit)) for v in variables]
    return render_template("fmu/fmu_variables.h.jinja", version=__version__,
                           source=c_text(Path(scenario.source).name), guid=guid, variables=commented,
                           payload=payload_table(scenario))


def fmu_guid(config: str, variables: list[FmuVariable]) -> str:
    """A GUID from the configuration and the variable table: the same scenario gives the same GUID."""
    digest = hashlib.sha256(config.encode())
    for v in variables:
        digest.update(repr(v).encode())
    h = digest.hexdigest()
    return "{" + f"{h[:8]}-{h[8:12]}-{h[12:16]}-{h[16:20]}-{h[20:32]}" + "}"


@dataclass(frozen=True)
class FmuBuild:
    """What :func:`write_fmu` wrote."""

    path: Path
    variables: list[FmuVariable]
    bytes: int
    build_s: float  #: the compilation's wall time


def _sources(sources: Path) -> list[Path]:
    return sorted(p for p in sources.glob("*.c") if p.name != "harness.c")


def _compile_flags(sources: Path, robot: str) -> list[str]:
    return [*STRICT_FLAGS, *OPTIMISE_FLAGS, "-fPIC", "-DSL_LITE", f'-DH_BINDING="{robot}_harness.h"',
            '-DFMU_VARIABLES="fmu_variables.h"', f"-I{sources}"]


#: what links the objects into the FMU's shared library
LINK_FLAGS = ("-shared", "-lm")


def compile_command(compiler: str, sources: Path, robot: str, out: str) -> list[str]:
    """The compilation of the FMU's binary from its sources/ folder in one
    command (BUILD.txt's; :func:`write_fmu` compiles the same files with the
    same flags one object per core, then links them with :data:`LINK_FLAGS`)."""
    return build_command(compiler, _compile_flags(sources, robot), _sources(sources), out, LINK_FLAGS)


def write_fmu(scenario: Scenario, out: Path) -> FmuBuild:
    """Build the FMU of a scenario and write it to ``out`` atomically (a
    temporary file beside it, renamed over it).

    Raises:
        FmuError: no C compiler, or the compilation failed.
        UsageError: ``out`` cannot be written.
    """
    compiler = c_compiler()
    if compiler is None:
        raise FmuError("no C compiler found (install gcc)")
    config = "\n".join(harness_config(scenario)) + "\n"
    variables = fmu_variables(scenario)
    guid = fmu_guid(config, variables)
    identifier = model_identifier(scenario)
    robot = scenario.robot.name
    folder = model_source(plain_description(scenario.robot)).folder
    with tempfile.TemporaryDirectory(prefix="robogen-fmu-") as work:
        sources = Path(work) / "sources"
        sources.mkdir()
        for path in sorted(folder.iterdir()):
            if path.suffix in (".c", ".h") and not path.name.endswith("_mex.c"):
                shutil.copyfile(path, sources / path.name)
        for name in CORE_FILES:
            shutil.copyfile(SFUNCTIONS / name, sources / name)
        (sources / "fmu_variables.h").write_text(variable_table(scenario, variables, guid))
        binary = Path(work) / f"{identifier}.so"
        command = compile_command(compiler, sources, robot, str(binary))
        start = time.perf_counter()
        try:
            compile_and_link(compiler, _compile_flags(sources, robot), _sources(sources), LINK_FLAGS, binary)
        except BuildFailed as exc:
            raise FmuError(f"compiling the FMU failed: {exc}") from None
        build_s = time.perf_counter() - start
        (sources / "BUILD.txt").write_text(
            "Built on Linux x86-64 with (from this folder):\n  "
            + " ".join(a.replace(str(sources), ".").replace(work, "..") for a in command) + "\n")
        entries = {"modelDescription.xml": model_description(scenario, variables, guid).encode(),
                   f"resources/{CONFIG_NAME}": config.encode(),
                   f"binaries/linux64/{identifier}.so": (Path(work) / f"{identifier}.so").read_bytes()}
        for path in sorted(sources.iterdir()):
            entries[f"sources/{path.name}"] = path.read_bytes()
        _write_zip_atomically(out, entries)
    return FmuBuild(out, variables, out.stat().st_size, build_s)


def _write_zip_atomically(out: Path, entries: dict[str, bytes]) -> None:
    """The zip of ``entries`` (fixed dates: equal inputs, equal bytes) into a temporary file, renamed to ``out``."""
    temp = None
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        fd, temp = tempfile.mkstemp(dir=out.parent, prefix=f".{out.name}.", suffix=".tmp")
        with os.fdopen(fd, "wb") as handle:
            with zipfile.ZipFile(handle, "w", zipfile.ZIP_DEFLATED) as archive:
                for name, data in entries.items():
                    info = zipfile.ZipInfo(name, date_time=(2020, 1, 1, 0, 0, 0))
                    info.compress_type = zipfile.ZIP_DEFLATED
                    info.external_attr = (0o755 if name.endswith(".so") else 0o644) << 16
                    archive.writestr(info, data)
            handle.flush()
            os.fsync(handle.fileno())
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temp, 0o666 & ~umask)
        os.replace(temp, out)
    except OSError as exc:
        if temp is not None and os.path.exists(temp):
            os.unlink(temp)
        raise UsageError(f"--out {out}: cannot write ({exc.strerror or exc})") from None
