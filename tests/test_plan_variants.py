"""The two model variants planned at once (generator/emit/pipeline.py,
plan_variants): the specialised plan from a forked process equals the one
planned in this process, a dead child falls back to planning here, and
ROBOGEN_JOBS=1 plans serially."""

from __future__ import annotations

import os

import pytest

from generator.emit import pipeline
from generator.emit.render import render_model
from generator.verify.checks import check_model


@pytest.fixture(scope="module")
def checked(dynamic_models):
    return check_model(dynamic_models("planar2r"), samples=5)


def _texts(plans) -> list[str]:
    return [f.text for plan in plans for f in render_model(plan)]


def test_forked_plans_equal_serial_ones(checked, monkeypatch):
    second_core = pipeline._second_core
    monkeypatch.setattr(pipeline, "_second_core", lambda: True)
    forked = pipeline.plan_variants(checked, source="robots/planar2r.yaml")
    monkeypatch.setattr(pipeline, "_second_core", second_core)
    monkeypatch.setenv(pipeline.JOBS_ENV, "1")
    assert not pipeline._second_core()
    serial = pipeline.plan_variants(checked, source="robots/planar2r.yaml")
    assert _texts(forked) == _texts(serial)
    assert [plan.provenance.robot for plan in forked] == ["planar2r", "planar2r_fixed"]


def test_a_dead_planning_process_is_replaced_by_this_one(checked, monkeypatch):
    parent = os.getpid()
    real = pipeline.plan_model

    def dies_in_the_child(model, **kwargs):
        if os.getpid() != parent:
            os._exit(9)
        return real(model, **kwargs)

    monkeypatch.setattr(pipeline, "_second_core", lambda: True)
    monkeypatch.setattr(pipeline, "plan_model", dies_in_the_child)
    plan, fixed = pipeline.plan_variants(checked, source="robots/planar2r.yaml")
    monkeypatch.setattr(pipeline, "plan_model", real)
    monkeypatch.setenv(pipeline.JOBS_ENV, "1")
    assert _texts((plan, fixed)) == _texts(pipeline.plan_variants(checked, source="robots/planar2r.yaml"))
