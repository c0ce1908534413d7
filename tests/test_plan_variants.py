"""The two model variants planned at once (generator/emit/pipeline.py,
plan_variants): the specialised plan from a forked process equals the one
planned in this process, a dead child falls back to planning here, and
ROBOGEN_JOBS=1 plans serially."""

from __future__ import annotations

import os
import threading

import pytest

from generator import machine
from generator.emit import pipeline
from generator.emit.kernels import lagrange_inverse_dynamics_operations
from generator.emit.render import render_model
from generator.verify.checks import check_model


@pytest.fixture(scope="module")
def checked(dynamic_models):
    return check_model(dynamic_models("planar2r"), samples=5)


def _texts(plans) -> list[str]:
    return [f.text for plan in plans for f in render_model(plan)]


def test_forked_plans_equal_serial_ones(checked, monkeypatch):
    monkeypatch.setattr(pipeline, "may_fork_helper", lambda **kwargs: True)
    forked = pipeline.plan_variants(checked, source="robots/planar2r.yaml")
    monkeypatch.setattr(pipeline, "may_fork_helper", machine.may_fork_helper)
    monkeypatch.setenv(machine.JOBS_ENV, "1")
    assert not machine.may_fork_helper(pool=True)
    serial = pipeline.plan_variants(checked, source="robots/planar2r.yaml")
    assert _texts(forked) == _texts(serial)
    # the runtime plan carries the Lagrange form's count (plan_model alone does not count it)
    count = forked[0].lagrange_inverse_dynamics_ops
    assert count == serial[0].lagrange_inverse_dynamics_ops == lagrange_inverse_dynamics_operations(checked)
    assert count > forked[0].kernel("inverse_dynamics").plan.operations.total > 0
    assert pipeline.plan_model(checked, source="robots/planar2r.yaml").lagrange_inverse_dynamics_ops is None
    assert [plan.provenance.robot for plan in forked] == ["planar2r", "planar2r_fixed"]


def test_a_dead_planning_process_is_replaced_by_this_one(checked, monkeypatch):
    parent = os.getpid()
    real = pipeline.plan_model

    def dies_in_the_child(model, **kwargs):
        if os.getpid() != parent:
            os._exit(9)
        return real(model, **kwargs)

    monkeypatch.setattr(pipeline, "may_fork_helper", lambda **kwargs: True)
    monkeypatch.setattr(pipeline, "plan_model", dies_in_the_child)
    plan, fixed = pipeline.plan_variants(checked, source="robots/planar2r.yaml")
    monkeypatch.setattr(pipeline, "plan_model", real)
    monkeypatch.setenv(machine.JOBS_ENV, "1")
    assert _texts((plan, fixed)) == _texts(pipeline.plan_variants(checked, source="robots/planar2r.yaml"))


def test_no_forked_helper_off_the_main_thread_or_with_one_job(monkeypatch):
    monkeypatch.setattr(machine, "usable_cores", lambda: 2)
    monkeypatch.delenv(machine.JOBS_ENV, raising=False)
    assert machine.may_fork_helper() and machine.may_fork_helper(pool=True)
    seen = []
    thread = threading.Thread(target=lambda: seen.append(machine.may_fork_helper()))
    thread.start()
    thread.join()
    assert seen == [False]
    monkeypatch.setenv(machine.JOBS_ENV, "1")
    assert not machine.may_fork_helper()
    monkeypatch.delenv(machine.JOBS_ENV)
    monkeypatch.setattr(machine, "usable_cores", lambda: 1)
    assert not machine.may_fork_helper()
