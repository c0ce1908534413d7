"""The cascade block (position loop outside, current PI inside, thesis
IV.5.1.1 drive numbers): its defaults, the clipped current references of
the outer step, and the inner PI with voltage limit and anti-windup.
"""

from __future__ import annotations

import numpy as np
import pytest

from .blockhelpers import OK, SATURATED, TUSTIN, ENP_GR, ENP_KT, ENP_IMAX, ENP_VMAX, assert_close, dpid_step
from .cblocks import arr, dvec


# ---------------------------------------------------------------- cascade


def test_cascade_defaults_enp3dof(blocks):
    b = blocks("enp3dof")
    prm = b.new("cascade_params")
    b.fn("cascade_defaults")(prm)
    assert_close(arr(prm.outer.kp), b.const("default_pid_kp", 3), 0, "outer kp")
    assert_close(arr(prm.outer.ki), b.const("default_pid_ki", 3), 0, "outer ki")
    assert_close(arr(prm.outer.kd), b.const("default_pid_kd", 3), 0, "outer kd")
    assert (prm.outer.ts, prm.outer.form, prm.ts_inner) == (1e-3, TUSTIN, 1e-4)  # IV.8.7.1
    assert (prm.gain, prm.kp_i, prm.ki_i) == (1.0, 1.0, 1000.0)
    assert list(prm.i_max) == [ENP_IMAX] * 3 and list(prm.v_max) == [ENP_VMAX] * 3
    assert_close(arr(prm.torque_per_amp), [ENP_GR * ENP_KT] * 3, 1e-15, "Gr Kt")


@pytest.mark.parametrize("gain", [1.0, 70.0])
def test_cascade_outer_step_gives_clipped_current_references(blocks, gain):
    """i_ref = gain * torque / (Gr Kt), torque from the outer Tustin PID, clipped to +-i_max."""
    b = blocks("enp3dof")
    prm = b.new("cascade_params")
    b.fn("cascade_defaults")(prm)
    prm.gain = gain
    st = b.new("cascade_state")
    b.fn("cascade_reset")(st)
    reference_pid = b.new("dpid_state")
    b.fn("dpid_reset")(reference_pid)
    rng = np.random.default_rng(170 + int(gain))
    per_amp = ENP_GR * ENP_KT
    clipped_seen = inside_seen = 0
    for k in range(60):
        e = rng.normal(0.0, 2e-5 if k < 30 else 2e-3, 3) / gain
        status = b.fn("cascade_outer_step")(prm, st, dvec(e))
        outer_status, torque = dpid_step(b, prm.outer, reference_pid, e)
        amps = gain * torque / per_amp
        expected = np.clip(amps, -ENP_IMAX, ENP_IMAX)
        assert_close(arr(st.i_ref), expected, 1e-13, f"i_ref at {k}")
        clipped = bool(np.any(np.abs(amps) > ENP_IMAX)) or outer_status == SATURATED
        assert status == (SATURATED if clipped else OK)
        clipped_seen += clipped
        inside_seen += not clipped
    assert clipped_seen and inside_seen
    assert np.all(np.abs(arr(st.i_ref)) <= ENP_IMAX)


def test_cascade_inner_pi_with_voltage_limit_and_anti_windup(blocks):
    b = blocks("enp3dof")
    prm = b.new("cascade_params")
    b.fn("cascade_defaults")(prm)
    st = b.new("cascade_state")
    b.fn("cascade_reset")(st)
    kp_i, ki_i, ts = prm.kp_i, prm.ki_i, prm.ts_inner
    rng = np.random.default_rng(171)
    st.i_ref[:] = [0.5, -0.3, 1.0]
    integral = np.zeros(3)
    for _ in range(30):  # linear range: plain PI
        current = arr(st.i_ref) + rng.normal(0, 0.05, 3)
        e = arr(st.i_ref) - current
        integral = integral + e * ts
        voltage = dvec(None, 3)
        assert b.fn("cascade_inner_step")(prm, st, dvec(current), voltage) == OK
        assert_close(arr(voltage), kp_i * e + ki_i * integral, 1e-13, "PI voltage")
        assert_close(arr(st.integral), integral, 1e-15, "integral")
    # a stalled joint 0 (current far from the reference): +18 V, integral frozen
    st.i_ref[:] = [1.5, 0.0, 0.0]
    frozen = st.integral[0]
    for _ in range(20):
        voltage = dvec(None, 3)
        status = b.fn("cascade_inner_step")(prm, st, dvec([-20.0, 0.0, 0.0]), voltage)
        assert status == SATURATED and voltage[0] == ENP_VMAX and abs(voltage[1]) < ENP_VMAX
        assert st.integral[0] == frozen
    # wound up (as if long saturated): recovers as soon as the current error reverses
    st.integral[0] = 0.05  # ki_i * 0.05 = 50 V
    voltage = dvec(None, 3)
    status = b.fn("cascade_inner_step")(prm, st, dvec([1.6, 0.0, 0.0]), voltage)
    assert status == SATURATED and voltage[0] == ENP_VMAX
    assert st.integral[0] == pytest.approx(0.05 - 0.1 * ts, rel=1e-12)
    status = b.fn("cascade_inner_step")(prm, st, dvec([100.0, 0.0, 0.0]), voltage)
    assert status == SATURATED and voltage[0] == -ENP_VMAX  # kp_i e = -98.5 V dominates
    assert st.integral[0] == pytest.approx(0.05 - 0.1 * ts, rel=1e-12)  # frozen: deepens the negative clip
