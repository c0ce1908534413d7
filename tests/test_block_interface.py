"""One source for the block interface: the harness (sfunctions/harness.c)
takes every S-function's dialog-parameter positions and counts from the
macros emitted into ``<robot>_harness.h`` by the block registry
(generator/emit/sfunctions.py). Reordering the registry's parameters and
regenerating must leave every simulated number unchanged. And the
trajectory S-functions change their state only in mdlUpdate."""

from __future__ import annotations

import dataclasses
import re
import subprocess
from pathlib import Path

import pytest

from generator.emit import sfunctions
from generator.emit.pipeline import regenerate
from generator.simulate import runner
from generator.native.models import ModelSource
from generator.simulate.runner import run_scenario
from generator.simulate.scenario import load_scenario

from .ckernels import OPTIMISE_FLAGS, STRICT

ROOT = Path(__file__).resolve().parents[1]
ROBOT = ROOT / "robots" / "enp3dof.yaml"
START = [0.2, 0.4, 0.7]

# Short runs that together use every block of the registry: the plant in
# its three drive modes, the six controllers and the four trajectories,
# with the encoder, PWM, perturbations and a payload change. The PD and the
# saturated PID lag by up to 0.7 rad on their 0.4 s paths: their tracking
# bound is raised above the 0.5 rad default (these runs compare logs).
SCENARIOS = {
    "pd_free": f"""trajectory: {{kind: free, start: {START}, goal: [-0.4, -0.1, 1.0], duration: 0.4, delta: 0.1}}
controller: {{kind: pd, omega: 30, predictive: false, filter_a: 300.0, sample_time: 1.0e-3}}
solver: {{method: ode2, step: 1.0e-4}}
encoder: {{counts: 500, gear: 65.5}}
duration: 0.3
log_every: 5
max_tracking_error: 2.0
perturbations:
  - {{kind: torque, start: 0.1, end: 0.2, joint: 2, value: 1.5}}
""",
    "pid_line": f"""trajectory: {{kind: line, start: {START}, goal: [-0.5, 0.1, 0.7], duration: 0.4, delta: 0.1, sample_time: 2.0e-3}}
controller: {{kind: pid, omega: 50, saturation: true, sample_time: 1.0e-3}}
drive: {{mode: current}}
solver: {{method: ode4, step: 5.0e-4}}
duration: 0.3
log_every: 2
max_tracking_error: 2.0
perturbations:
  - {{kind: payload, time: 0.15, mass: 0.4}}
""",
    "ctc_circle": """trajectory: {kind: circle, center: [0.25, 0.3, 0.8], axis: [0, 0, 1], start: [0.35, 0.3, 0.8], sweep: 3.141592653589793, duration: 0.4, delta: 0.1}
controller: {kind: ctc, omega: 50, sample_time: 1.0e-3}
solver: {method: ode4, step: 5.0e-4}
duration: 0.3
log_every: 2
""",
    "dpid_via": """trajectory:
  kind: via
  times: [0.0, 0.15, 0.3]
  points: [[0.88, -0.76, 1.41], [1.0, -0.7, 1.3], [1.1, -0.8, 1.2]]
controller: {kind: dpid, omega: 40, form: tustin, filter_a: 400.0, sample_time: 1.0e-3}
drive: {mode: voltage}
solver: {method: ode1, step: 1.0e-5}
duration: 0.3
log_every: 20
""",
    "ctc_task_line": f"""trajectory: {{kind: line, start: {START}, goal: [-0.5, 0.1, 0.7], duration: 0.4, delta: 0.1}}
controller: {{kind: ctc_task, omega: 50, sample_time: 1.0e-3}}
solver: {{method: ode1, step: 1.0e-4}}
duration: 0.3
log_every: 5
""",
    "cascade_free": f"""trajectory: {{kind: free, start: {START}, goal: [-0.4, -0.1, 1.0], duration: 0.4, delta: 0.1}}
controller: {{kind: cascade, omega: 50, sample_time: 1.0e-3, inner_sample_time: 1.0e-4, kp_i: 1.0, ki_i: 1000.0,
             filter_a: 400.0}}
drive: {{mode: voltage, current_limit: 1.5, pwm: {{frequency: 10000, voltage: 18}}}}
solver: {{method: ode1, step: 2.0e-6}}
duration: 0.05
log_every: 50
perturbations:
  - {{kind: voltage, start: 0.02, end: 0.03, value: 3.0}}
""",
}


def run_all(folder: Path) -> dict[str, bytes]:
    """Run every scenario of SCENARIOS; their logs, byte for byte."""
    logs = {}
    for name, body in SCENARIOS.items():
        path = folder / f"{name}.yaml"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(f"name: {name}\nrobot: {ROBOT}\n" + body)
        result = run_scenario(load_scenario(path), folder / name, plots=False)
        assert result.returncode == 0, (name, result.message)
        logs[name] = result.log.read_bytes()
    return logs


def _rotate(items: list) -> list:
    return items[1:] + items[:1]


def rotate_all(params: tuple) -> tuple:
    """Every parameter moves: the first goes last."""
    return tuple(_rotate(list(params)))


def rotate_same_sized(params: tuple) -> tuple:
    """Parameters change places only with parameters of the same size (KP
    takes KD's place, START GOAL's, Q0 DQ0's, ...): the blocks' own size
    checks cannot notice a harness that still used the old positions."""
    groups: dict[str, list] = {}
    for p in params:
        groups.setdefault(p.size, []).append(p)
    moved = {size: iter(_rotate(group)) for size, group in groups.items()}
    return tuple(next(moved[p.size]) for p in params)


PERMUTATIONS = {"all": rotate_all, "same_sized": rotate_same_sized}


def _macro(block: str, parameter: str) -> str:
    return f"H_{block.upper()}_P_{parameter.upper()}"


@pytest.fixture(scope="module")
def original_logs(tmp_path_factory):
    """The logs of SCENARIOS with the registry as it is."""
    return run_all(tmp_path_factory.mktemp("original_order"))


@pytest.mark.parametrize("permutation", sorted(PERMUTATIONS))
def test_harness_results_do_not_depend_on_the_registry_order(tmp_path, monkeypatch, original_logs, permutation):
    original = sfunctions.BLOCKS
    permuted = tuple(dataclasses.replace(b, params=PERMUTATIONS[permutation](b.params)) for b in original)
    moved = {b.name: [p.name for p, q in zip(b.params, a.params) if p != q] for b, a in zip(original, permuted)}
    assert all(moved.values()), moved  # every block has parameters in new places
    assert moved["pd"][:2] == ["KP", "KD"] and moved["pid"][:3] == ["KP", "KI", "KD"]
    monkeypatch.setattr(sfunctions, "BLOCKS", permuted)

    generated = tmp_path / "generated"
    regenerate(ROBOT, generated, samples=2)
    folder = generated / "enp3dof"
    header = (folder / "enp3dof_harness.h").read_text()
    for block in permuted:
        if block.requires == "orientation":
            continue  # enp3dof's task rows are x, y, z: no pose blocks
        assert f"#define H_{block.name.upper()}_NPARAMS {len(block.params)}\n" in header
        for k, p in enumerate(block.params):
            assert re.search(rf"^#define {_macro(block.name, p.name)} {k}\b", header, re.M), (block.name, p.name)
    pd_source = (folder / "sfun_enp3dof_pd.c").read_text()  # the S-function follows too
    assert "#define PRM_KD 0\n" in pd_source
    assert f"#define PRM_KP {5 if permutation == 'all' else 2}\n" in pd_source

    # the runner's own build and run, against the permuted folder, in a private tree
    root = tmp_path / "root"
    root.mkdir()
    (root / "sfunctions").symlink_to(ROOT / "sfunctions")
    monkeypatch.setattr(runner, "ROOT", root)
    monkeypatch.setattr(runner, "model_source",
                        lambda desc: ModelSource(generated / desc.name, "permuted", desc.name, tmp_path / "entry"))
    logs = run_all(tmp_path / "runs")
    assert list((root / "build" / "harness").glob("enp3dof-*/harness"))  # the permuted build ran
    for name in SCENARIOS:
        assert logs[name] == original_logs[name], f"{name}: the log differs with the {permutation} permutation"


# ------------------------------------------ trajectory state: mdlUpdate only

_PROBE_DRIVER = r"""
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "enp3dof_harness.h"

static mxArray arrays[SL_MAX_PARAMS];
static SimStruct S;
static double trigger, goal[3] = {-0.4, -0.1, 1.0}, duration;
static const double start[3] = {0.2, 0.4, 0.7}, center[3] = {0.25, 0.3, 0.8}, axis[3] = {0.0, 0.0, 1.0};
static const double circle_start[3] = {0.35, 0.3, 0.8}, tf = 0.2, delta = 0.02, ts = 1e-3, branch = -1.0;
static const double sweep = 1.0, count = 3.0;
static double times[16] = {0.0, 0.1, 0.2}, points[16 * H_NQ];
static const double q_line[H_NQ] = {Q_LINE}, q_circle[H_NQ] = {Q_CIRCLE};

static void param(int index, const double *values, size_t n)
{
    arrays[index].pr = values;
    arrays[index].n = n;
    S.params[index] = &arrays[index];
}

static void wire(int port, const double *source)
{
    int i;
    for (i = 0; i < S.in_width[port]; ++i) {
        S.in_ptrs[port][i] = source + i;
    }
}

/* argv: kind (free, line, circle, via), probe (0, 1). Every 25th step the
 * trigger input is high for one step; with probe 1 every step first gets a
 * discarded mdlOutputs call (trigger high, another goal): Simulink semantics
 * say it leaves no trace, so the printed outputs must not change. */
int main(int argc, char **argv)
{
    const sl_methods *m;
    int k, port, i;
    (void)argc;
    for (i = 0; i < 16 * H_NQ; ++i) {
        points[i] = i < 3 * H_NQ ? 0.1 * (i % H_NQ) + 0.2 * (i / H_NQ) : 0.0;
    }
    if (!strcmp(argv[1], "free")) {
        m = &h_traj_free_methods;
        param(H_TRAJ_FREE_P_START, start, 3); param(H_TRAJ_FREE_P_GOAL, goal, 3);
        param(H_TRAJ_FREE_P_TF, &tf, 1); param(H_TRAJ_FREE_P_DELTA, &delta, 1);
        param(H_TRAJ_FREE_P_BRANCH, &branch, 1); param(H_TRAJ_FREE_P_P, h_default_params, H_NP);
        param(H_TRAJ_FREE_P_TS, &ts, 1);
        S.num_params = H_TRAJ_FREE_NPARAMS;
    } else if (!strcmp(argv[1], "line")) {
        m = &h_traj_line_methods;
        param(H_TRAJ_LINE_P_START, start, 3); param(H_TRAJ_LINE_P_GOAL, goal, 3);
        param(H_TRAJ_LINE_P_TF, &tf, 1); param(H_TRAJ_LINE_P_DELTA, &delta, 1);
        param(H_TRAJ_LINE_P_Q_START, q_line, H_NQ); param(H_TRAJ_LINE_P_P, h_default_params, H_NP);
        param(H_TRAJ_LINE_P_TS, &ts, 1);
        S.num_params = H_TRAJ_LINE_NPARAMS;
    } else if (!strcmp(argv[1], "circle")) {
        m = &h_traj_circle_methods;
        param(H_TRAJ_CIRCLE_P_CENTER, center, 3); param(H_TRAJ_CIRCLE_P_AXIS, axis, 3);
        param(H_TRAJ_CIRCLE_P_START, circle_start, 3); param(H_TRAJ_CIRCLE_P_SWEEP, &sweep, 1);
        param(H_TRAJ_CIRCLE_P_TF, &tf, 1); param(H_TRAJ_CIRCLE_P_DELTA, &delta, 1);
        param(H_TRAJ_CIRCLE_P_Q_START, q_circle, H_NQ); param(H_TRAJ_CIRCLE_P_P, h_default_params, H_NP);
        param(H_TRAJ_CIRCLE_P_TS, &ts, 1);
        S.num_params = H_TRAJ_CIRCLE_NPARAMS;
    } else {
        m = &h_traj_via_methods;
        param(H_TRAJ_VIA_P_COUNT, &count, 1); param(H_TRAJ_VIA_P_TIMES, times, 16);
        param(H_TRAJ_VIA_P_POINTS, points, 16 * H_NQ); param(H_TRAJ_VIA_P_P, h_default_params, H_NP);
        param(H_TRAJ_VIA_P_TS, &ts, 1);
        S.num_params = H_TRAJ_VIA_NPARAMS;
    }
    m->initialize_sizes(&S);
    m->initialize_sample_times(&S);
    wire(0, &trigger);
    if (S.num_in == 3) {
        wire(1, goal);
        wire(2, &duration);
    } else {
        wire(1, &duration);
    }
    m->start(&S);
    for (k = 0; k < 120 && S.error == NULL; ++k) {
        S.t = k * ts;
        if (atoi(argv[2])) {
            const double real_goal[3] = {goal[0], goal[1], goal[2]};
            trigger = 1.0;
            goal[0] = 0.3;
            goal[1] = 0.3;
            goal[2] = 0.9;
            duration = 0.05;
            m->outputs(&S, 0);
            memcpy(goal, real_goal, sizeof real_goal);
        }
        trigger = k % 25 == 24 ? 1.0 : 0.0;
        duration = 0.1;
        m->outputs(&S, 0);
        if (m->update != NULL) {
            m->update(&S, 0);
        }
        for (port = 0; port < S.num_out; ++port) {
            for (i = 0; i < S.out_width[port]; ++i) {
                printf("%.17g ", S.out[port][i]);
            }
        }
        printf("\n");
    }
    if (S.error != NULL) {
        printf("error %s\n", S.error);
    }
    return 0;
}
"""


def _configuration(name: str, tmp_path: Path) -> str:
    """q_start of a scenario (the IK solution at its start), as C initialisers."""
    path = tmp_path / f"{name}.yaml"
    path.write_text(f"name: {name}\nrobot: {ROBOT}\n" + SCENARIOS[name])
    return ", ".join(repr(v) for v in load_scenario(path).trajectory.q_start)


def test_a_discarded_trajectory_output_call_leaves_no_trace(tmp_path):
    """The trajectory S-functions change their state only in mdlUpdate: an
    mdlOutputs call without its mdlUpdate (a probe with the trigger high and
    another goal) does not change what the block outputs afterwards."""
    folder = ROOT / "generated" / "enp3dof"
    source = tmp_path / "probe.c"
    source.write_text(_PROBE_DRIVER.replace("Q_LINE", _configuration("pid_line", tmp_path))
                      .replace("Q_CIRCLE", _configuration("ctc_circle", tmp_path)))
    binary = tmp_path / "probe"
    sources = [folder / f"sfun_enp3dof_traj_{k}.c" for k in ("free", "line", "circle", "via")]
    subprocess.run(["gcc", *STRICT, *OPTIMISE_FLAGS, "-DSL_LITE", f"-I{ROOT / 'sfunctions'}", f"-I{folder}", str(source),
                    *map(str, sources), str(folder / "enp3dof_blocks.c"), str(folder / "enp3dof_model.c"),
                    "-o", str(binary), "-lm"], check=True)
    for kind in ("free", "line", "circle", "via"):
        plain, probed = (subprocess.run([str(binary), kind, probe], capture_output=True, text=True,
                                        check=True).stdout for probe in ("0", "1"))
        assert "error" not in plain and plain.count("\n") == 120, (kind, plain[-300:])
        assert len(set(plain.splitlines())) > 20, kind  # the outputs move
        assert probed == plain, kind
