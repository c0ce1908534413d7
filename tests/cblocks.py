"""ctypes view of a robot's generated controller and trajectory blocks.

:class:`CompiledBlocks` builds ``generated/<robot>/<robot>_model.c`` and
``<robot>_blocks.c`` into one shared library with the strict flags of
:mod:`tests.ckernels`, reads the size and status macros from the headers,
and mirrors every block struct as a :class:`ctypes.Structure` whose array
sizes come from those macros (``NQ``, ``NP``, ``NTP``, ``MAX_VIA``, and
``NPOSE`` for the robots whose task rows include orientation rows: only
they have ``ctc_pose_params``).
:func:`layout_probe_source` writes a C file that reports the real
``sizeof``/``offsetof`` of each struct and field, so a test can prove the
mirror exact.
"""

from __future__ import annotations

import ctypes
import re
from dataclasses import dataclass
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from .ckernels import ROOT, compile_library

GENERATED = ROOT / "generated"

_D = ctypes.c_double
_I = ctypes.c_int
_DP = ctypes.POINTER(ctypes.c_double)


def read_macros(robot: str) -> dict[str, float]:
    """Integer ``#define ROBOT_NAME value`` macros of the model and blocks headers, by NAME."""
    upper = robot.upper()
    macros: dict[str, float] = {}
    for header in (f"{robot}_model.h", f"{robot}_blocks.h"):
        text = (GENERATED / robot / header).read_text()
        for name, value in re.findall(rf"^#define {upper}_(\w+)\s+(-?\d+)\b", text, flags=re.M):
            macros[name] = int(value)
    return macros


def make_structs(robot: str, nq: int, np_: int, ntp: int, max_via: int, npose: int | None = None,
                 max_harmonics: int = 16, max_adapt: int = 10) -> SimpleNamespace:
    """ctypes mirrors of the block structs of ``<robot>_blocks.h`` (same field order and types);
    ``ctc_pose_params`` only when ``npose`` is given."""

    def vec(n: int):
        return _D * n

    class pd_params(ctypes.Structure):
        _fields_ = [("kp", vec(nq)), ("kd", vec(nq)), ("u_max", vec(nq)),
                    ("predictive", _I), ("filter_a", _D), ("ts", _D)]

    class pd_state(ctypes.Structure):
        _fields_ = [("d", vec(nq)), ("started", _I)]

    class pid_params(ctypes.Structure):
        _fields_ = [("kp", vec(nq)), ("ki", vec(nq)), ("kd", vec(nq)), ("u_max", vec(nq)),
                    ("predictive", _I), ("filter_a", _D), ("ts", _D)]

    class pid_state(ctypes.Structure):
        _fields_ = [("integral", vec(nq)), ("d", vec(nq)), ("started", _I)]

    class dpid_params(ctypes.Structure):
        _fields_ = [("kp", vec(nq)), ("ki", vec(nq)), ("kd", vec(nq)), ("u_max", vec(nq)),
                    ("ts", _D), ("form", _I), ("filter_a", _D)]

    class dpid_state(ctypes.Structure):
        _fields_ = [("e1", vec(nq)), ("e2", vec(nq)), ("u1", vec(nq)), ("u2", vec(nq)), ("sum", vec(nq)),
                    ("integral", vec(nq)), ("d", vec(nq))]

    class ctc_params(ctypes.Structure):
        _fields_ = [("kp", vec(nq)), ("kd", vec(nq)), ("u_max", vec(nq)), ("p", vec(np_))]

    class ctc_task_params(ctypes.Structure):
        _fields_ = [("kp", vec(ntp)), ("kd", vec(ntp)), ("u_max", vec(nq)), ("p", vec(np_)),
                    ("w0", _D), ("lambda_max", _D), ("kd_null", _D)]

    class ctc_pose_params(ctypes.Structure):
        _fields_ = [("kp", vec(npose or 1)), ("kd", vec(npose or 1)), ("u_max", vec(nq)), ("p", vec(np_)),
                    ("w0", _D), ("lambda_max", _D), ("kd_null", _D)]

    class cascade_params(ctypes.Structure):
        _fields_ = [("outer", dpid_params), ("gain", _D), ("kp_i", _D), ("ki_i", _D), ("ts_inner", _D),
                    ("i_max", vec(nq)), ("v_max", vec(nq)), ("torque_per_amp", vec(nq))]

    class cascade_state(ctypes.Structure):
        _fields_ = [("outer", dpid_state), ("i_ref", vec(nq)), ("integral", vec(nq))]

    class blend(ctypes.Structure):
        _fields_ = [("x0", _D), ("xf", _D), ("tf", _D), ("delta", _D), ("velocity", _D),
                    ("start", vec(6)), ("end", vec(6))]

    class joint_traj(ctypes.Structure):
        _fields_ = [("joint", blend * nq), ("t0", _D), ("status", _I)]

    class via_traj(ctypes.Structure):
        _fields_ = [("count", _I), ("t", vec(max_via)), ("c", ((_D * 6) * nq) * max_via), ("t0", _D)]

    class adaptive_params(ctypes.Structure):
        _fields_ = [("lambda", vec(nq)), ("kd", vec(nq)), ("u_max", vec(nq)), ("p", vec(np_)), ("count", _I),
                    ("basis", vec(10 * max_adapt)), ("gamma", vec(max_adapt)), ("theta_min", vec(max_adapt)),
                    ("theta_max", vec(max_adapt)), ("ts", _D)]

    class adaptive_state(ctypes.Structure):
        _fields_ = [("theta", vec(max_adapt))]

    class rls_params(ctypes.Structure):
        _fields_ = [("lambda", _D), ("p0", _D), ("trace_max", _D), ("count", _I), ("basis", vec(10 * max_adapt)),
                    ("filter_a", _D), ("ts", _D), ("p", vec(np_))]

    class rls_state(ctypes.Structure):
        _fields_ = [("theta", vec(max_adapt)), ("P", vec(max_adapt * max_adapt)), ("qf", vec(nq)),
                    ("dqf", vec(nq)), ("tauf", vec(nq)), ("samples", _I)]

    class fourier_traj(ctypes.Structure):
        _fields_ = [("t0", _D), ("period", _D), ("harmonics", _I), ("q0", vec(nq)),
                    ("a", vec(nq * max_harmonics)), ("b", vec(nq * max_harmonics))]

    class task_traj(ctypes.Structure):
        _fields_ = [("kind", _I), ("r0", vec(3)), ("rf", vec(3)), ("center", vec(3)), ("u", vec(3)),
                    ("v", vec(3)), ("radius", _D), ("angle0", _D), ("sweep", _D), ("s", blend), ("t0", _D),
                    ("q_prev", vec(nq)), ("p", vec(np_)), ("status", _I)]

    classes = dict(pd_params=pd_params, pd_state=pd_state, pid_params=pid_params, pid_state=pid_state,
                   dpid_params=dpid_params, dpid_state=dpid_state, ctc_params=ctc_params,
                   ctc_task_params=ctc_task_params, cascade_params=cascade_params, cascade_state=cascade_state,
                   blend=blend, joint_traj=joint_traj, via_traj=via_traj, task_traj=task_traj,
                   adaptive_params=adaptive_params, adaptive_state=adaptive_state, fourier_traj=fourier_traj,
                   rls_params=rls_params, rls_state=rls_state)
    if npose is not None:
        classes["ctc_pose_params"] = ctc_pose_params
    for name, cls in classes.items():
        cls.__name__ = cls.__qualname__ = f"{robot}_{name}"
    return SimpleNamespace(**classes)


STRUCT_NAMES = ("pd_params", "pd_state", "pid_params", "pid_state", "dpid_params", "dpid_state", "ctc_params",
                "ctc_task_params", "cascade_params", "cascade_state", "blend", "joint_traj", "via_traj",
                "task_traj", "ctc_pose_params", "adaptive_params", "adaptive_state", "fourier_traj", "rls_params",
                "rls_state")


def layout_entries(robot: str, structs: SimpleNamespace) -> list[tuple[str, str, int]]:
    """(C expression, description, ctypes value) of every struct size and field offset."""
    entries = []
    for name in STRUCT_NAMES:
        cls = getattr(structs, name, None)
        if cls is None:  # ctc_pose_params: only robots with orientation task rows
            continue
        ctype = f"{robot}_{name}"
        entries.append((f"sizeof({ctype})", f"sizeof {ctype}", ctypes.sizeof(cls)))
        for field, ftype in cls._fields_:
            entries.append((f"offsetof({ctype}, {field})", f"{ctype}.{field} offset", getattr(cls, field).offset))
            entries.append((f"sizeof((({ctype} *)0)->{field})", f"{ctype}.{field} size", ctypes.sizeof(ftype)))
    return entries


def layout_probe_source(robot: str, entries: list[tuple[str, str, int]]) -> str:
    """C source exporting ``probe_layout[]``: the C values of ``entries``, in order."""
    lines = [f'#include <stddef.h>\n#include "{robot}_blocks.h"\n',
             f"const size_t probe_layout_count = {len(entries)};",
             "const size_t probe_layout[] = {"]
    lines += [f"    {expr}," for expr, _, _ in entries]
    lines.append("};\n")
    return "\n".join(lines)


def dvec(values, n: int | None = None) -> ctypes.Array:
    """A fresh C double array holding ``values`` (or ``n`` zeros)."""
    if values is None:
        return (_D * n)()
    flat = np.ascontiguousarray(values, dtype=float).reshape(-1)
    return (_D * max(flat.size, 1))(*flat)


def arr(c_array) -> np.ndarray:
    """A numpy copy of a ctypes double array."""
    return np.array(c_array[:], dtype=float)


@dataclass
class TaskSample:
    status: int
    qd: np.ndarray
    dqd: np.ndarray
    ddqd: np.ndarray
    rd: np.ndarray
    drd: np.ndarray
    ddrd: np.ndarray


class CompiledBlocks:
    """The blocks (and model kernels) of one robot, compiled and typed."""

    # name: (restype, [argtypes]) with "S:<struct>" for pointers to block structs
    SIGNATURES = {
        "pd_defaults": (None, ["S:pd_params", _D]),
        "pd_reset": (None, ["S:pd_state"]),
        "pd_step": (_I, ["S:pd_params", "S:pd_state", _DP, _DP, _DP, _DP, _DP]),
        "pid_defaults": (None, ["S:pid_params", _D]),
        "pid_reset": (None, ["S:pid_state"]),
        "pid_step": (_I, ["S:pid_params", "S:pid_state", _DP, _DP, _DP, _DP, _DP]),
        "dpid_reset": (None, ["S:dpid_state"]),
        "tustin_pid_coefficients": (None, [_D, _D, _D, _D, _DP]),
        "dpid_step": (_I, ["S:dpid_params", "S:dpid_state", _DP, _DP]),
        "ctc_defaults": (None, ["S:ctc_params"]),
        "ctc_joint_step": (_I, ["S:ctc_params", _DP, _DP, _DP, _DP, _DP, _DP]),
        "ctc_task_defaults": (None, ["S:ctc_task_params"]),
        "ctc_task_step": (_I, ["S:ctc_task_params", _DP, _DP, _DP, _DP, _DP, _DP]),
        "ctc_pose_defaults": (None, ["S:ctc_pose_params"]),
        "ctc_pose_step": (_I, ["S:ctc_pose_params", _DP, _DP, _DP, _DP, _DP, _DP, _DP, _DP, _DP]),
        "cascade_defaults": (None, ["S:cascade_params"]),
        "cascade_reset": (None, ["S:cascade_state"]),
        "cascade_outer_step": (_I, ["S:cascade_params", "S:cascade_state", _DP]),
        "cascade_inner_step": (_I, ["S:cascade_params", "S:cascade_state", _DP, _DP]),
        "quintic_coefficients": (None, [_D, _D, _D, _D, _D, _D, _D, _DP]),
        "polynomial_eval": (None, [_DP, _D, _DP, _DP, _DP]),
        "blend_init": (_I, ["S:blend", _D, _D, _D, _D]),
        "blend_eval": (None, ["S:blend", _D, _DP, _DP, _DP]),
        "joint_traj_start": (_I, ["S:joint_traj", _D, _DP, _DP, _D, _D]),
        "joint_traj_eval": (None, ["S:joint_traj", _D, _DP, _DP, _DP]),
        "free_traj_start": (_I, ["S:joint_traj", _D, _DP, _DP, _D, _D, _I, _DP, _DP]),
        "via_traj_start": (_I, ["S:via_traj", _D, _I, _DP, _DP]),
        "via_traj_eval": (None, ["S:via_traj", _D, _DP, _DP, _DP]),
        "line_traj_start": (_I, ["S:task_traj", _D, _DP, _DP, _D, _D, _DP, _DP]),
        "circle_traj_start": (_I, ["S:task_traj", _D, _DP, _DP, _DP, _D, _D, _D, _DP, _DP]),
        "task_traj_step": (_I, ["S:task_traj", _D, _DP, _DP, _DP, _DP, _DP, _DP]),
        "adaptive_defaults": (None, ["S:adaptive_params"]),
        "adaptive_reset": (None, ["S:adaptive_params", "S:adaptive_state", _DP]),
        "adaptive_step": (_I, ["S:adaptive_params", "S:adaptive_state", _DP, _DP, _DP, _DP, _DP, _DP]),
        "rls_defaults": (None, ["S:rls_params"]),
        "rls_reset": (None, ["S:rls_params", "S:rls_state", _DP]),
        "rls_step": (_I, ["S:rls_params", "S:rls_state", _DP, _DP, _DP, _DP]),
        "fourier_traj_start": (_I, ["S:fourier_traj", _D, _D, _I, _DP, _DP, _DP]),
        "fourier_traj_eval": (None, ["S:fourier_traj", _D, _DP, _DP, _DP]),
        # model kernels used by the tests
        "position": (None, [_DP, _DP, _DP]),
        "tool_pose": (None, [_DP, _DP, _DP]),
        "jacobian": (None, [_DP, _DP, _DP]),
        "jacobian_dot_dq": (None, [_DP, _DP, _DP, _DP]),
        "inverse_dynamics": (None, [_DP, _DP, _DP, _DP, _DP]),
        "forward_dynamics": (_I, [_DP, _DP, _DP, _DP, _DP]),
        "manipulability": (None, [_DP, _DP, _DP]),
        "ik_numeric": (_I, [_DP, _DP, _DP, _I, _D, _DP, _DP]),
        "ik_closed_form": (_I, [_DP, _I, _DP, _DP]),
    }

    def __init__(self, robot: str, build_dir: Path, compiler: str = "gcc") -> None:
        folder = GENERATED / robot
        self.robot = robot
        self.macros = read_macros(robot)
        self.nq = self.macros["NQ"]
        self.np = self.macros["NP"]
        self.ntp = self.macros["NTP"]
        self.max_via = self.macros["MAX_VIA"]
        self.npose = self.macros.get("NPOSE")
        self.S = make_structs(robot, self.nq, self.np, self.ntp, self.max_via, self.npose,
                              self.macros["MAX_HARMONICS"], self.macros["MAX_ADAPT"])
        out = build_dir / f"lib{robot}_blocks_{compiler}.so"
        compile_library([folder / f"{robot}_model.c", folder / f"{robot}_blocks.c"], [folder], out, compiler)
        self.lib = ctypes.CDLL(str(out))
        for name, (restype, argtypes) in self.SIGNATURES.items():
            if not hasattr(self.lib, f"{robot}_{name}"):
                continue  # e.g. ik_closed_form exists only for robots with a closed form
            fn = getattr(self.lib, f"{robot}_{name}")
            fn.restype = restype
            fn.argtypes = [ctypes.POINTER(getattr(self.S, a[2:])) if isinstance(a, str) else a for a in argtypes]
        self.default_p = self.const("default_params", self.np)

    # ------------------------------------------------------------ plumbing

    def fn(self, name: str):
        return getattr(self.lib, f"{self.robot}_{name}")

    def has(self, name: str) -> bool:
        return hasattr(self.lib, f"{self.robot}_{name}")

    def const(self, name: str, n: int | None = None):
        """An exported ``const double`` (scalar if ``n`` is None, else an array of n)."""
        if n is None:
            return _D.in_dll(self.lib, f"{self.robot}_{name}").value
        return arr((_D * n).in_dll(self.lib, f"{self.robot}_{name}"))

    def status(self, name: str) -> int:
        return self.macros[name]

    def new(self, struct: str):
        return getattr(self.S, struct)()

    # --------------------------------------------------------- model calls

    def _p(self, p):
        return dvec(self.default_p if p is None else p)

    def position(self, q, p=None) -> np.ndarray:
        out = dvec(None, 3)
        self.fn("position")(dvec(q), self._p(p), out)
        return arr(out)

    def tool_pose(self, q, p=None) -> np.ndarray:
        out = dvec(None, 16)
        self.fn("tool_pose")(dvec(q), self._p(p), out)
        return arr(out).reshape((4, 4), order="F")

    def jacobian(self, q, p=None) -> np.ndarray:
        out = dvec(None, 6 * self.nq)
        self.fn("jacobian")(dvec(q), self._p(p), out)
        return arr(out).reshape((6, self.nq), order="F")

    def jacobian_dot_dq(self, q, dq, p=None) -> np.ndarray:
        out = dvec(None, 6)
        self.fn("jacobian_dot_dq")(dvec(q), dvec(dq), self._p(p), out)
        return arr(out)

    def inverse_dynamics(self, q, dq, ddq, p=None) -> np.ndarray:
        out = dvec(None, self.nq)
        self.fn("inverse_dynamics")(dvec(q), dvec(dq), dvec(ddq), self._p(p), out)
        return arr(out)

    def forward_dynamics(self, q, dq, tau, p=None) -> np.ndarray:
        out = dvec(None, self.nq)
        status = self.fn("forward_dynamics")(dvec(q), dvec(dq), dvec(tau), self._p(p), out)
        if status != 0:
            raise ValueError(f"forward dynamics status {status}")
        return arr(out)

    def manipulability(self, q, p=None) -> float:
        out = dvec(None, 1)
        self.fn("manipulability")(dvec(q), self._p(p), out)
        return float(out[0])

    def ik_closed_form(self, r, branch: int, p=None) -> tuple[int, np.ndarray]:
        out = dvec(None, self.nq)
        status = self.fn("ik_closed_form")(dvec(r), branch, self._p(p), out)
        return status, arr(out)

    def ik_numeric(self, r, q0, p=None, iterations: int = 200, tolerance: float = 1e-12):
        out, residual = dvec(None, self.nq), _D()
        status = self.fn("ik_numeric")(dvec(r), dvec(q0), self._p(p), iterations, tolerance, out,
                                       ctypes.byref(residual))
        return status, arr(out), residual.value

    # --------------------------------------------------------- block calls

    def quintic(self, x0, v0, a0, xf, vf, af, tf) -> np.ndarray:
        c = dvec(None, 6)
        self.fn("quintic_coefficients")(x0, v0, a0, xf, vf, af, tf, c)
        return arr(c)

    def poly_eval(self, c, t) -> tuple[float, float, float]:
        x, v, a = _D(), _D(), _D()
        self.fn("polynomial_eval")(dvec(c), t, ctypes.byref(x), ctypes.byref(v), ctypes.byref(a))
        return x.value, v.value, a.value

    def blend(self, x0, xf, tf, delta):
        b = self.new("blend")
        status = self.fn("blend_init")(b, x0, xf, tf, delta)
        return status, b

    def blend_eval(self, b, t) -> tuple[float, float, float]:
        x, v, a = _D(), _D(), _D()
        self.fn("blend_eval")(b, t, ctypes.byref(x), ctypes.byref(v), ctypes.byref(a))
        return x.value, v.value, a.value

    def joint_eval(self, name: str, tr, t) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``<name>_eval`` of a joint or via trajectory: (qd, dqd, ddqd)."""
        qd, dqd, ddqd = dvec(None, self.nq), dvec(None, self.nq), dvec(None, self.nq)
        self.fn(f"{name}_eval")(tr, t, qd, dqd, ddqd)
        return arr(qd), arr(dqd), arr(ddqd)

    def task_step(self, tr, t) -> TaskSample:
        qd, dqd, ddqd = dvec(None, self.nq), dvec(None, self.nq), dvec(None, self.nq)
        rd, drd, ddrd = dvec(None, 3), dvec(None, 3), dvec(None, 3)
        status = self.fn("task_traj_step")(tr, t, qd, dqd, ddqd, rd, drd, ddrd)
        return TaskSample(status, arr(qd), arr(dqd), arr(ddqd), arr(rd), arr(drd), arr(ddrd))
