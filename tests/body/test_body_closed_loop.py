"""The closed loop: posture hold, a wheel turn, constraint drift, fallback, determinism."""

import math

import numpy as np
import pytest

from drivermodel.body.body import Body
from drivermodel.body.params import BodyParams
from drivermodel.body.trajectory import quintic
from drivermodel.errors import InputError

DT = 1e-3  # [s] body step
N_CTRL = 10  # body steps per control step (10 ms)


def run(body: Body, duration: float, target=lambda t: (0.0, 0.0, 0.0), tau_ext: float = 0.0):
    """Step the body; per control step return (t, theta_d, theta, max a, fallback, drift)."""
    rows = []
    for i in range(int(round(duration / DT))):
        if i % N_CTRL == 0:
            body.set_wheel_target(*target(body.time))
            body.control(tau_ext)
            rows.append(
                (
                    body.time,
                    body._target[0],
                    body.wheel_angle,
                    float(body.activations.max()),
                    body.qp_fallback,
                    body.constraint_drift(),
                )
            )
        body.step(DT, tau_ext)
    return np.array(rows, dtype=float)


@pytest.mark.parametrize("two_hands", [True, False])
@pytest.mark.parametrize("tendon", ["elastic", "rigid"])
def test_posture_hold_against_gravity(two_hands: bool, tendon: str) -> None:
    body = Body(BodyParams(two_hands=two_hands, tendon_model=tendon))
    trace = run(body, 1.5)
    assert np.max(np.abs(trace[:, 2])) < 0.01  # [rad] the wheel stays put
    assert np.all(trace[:, 3] < 1.0) and np.max(trace[:, 3]) < 0.8  # every activation below 1
    assert not trace[:, 4].any()  # no fallback
    assert np.max(trace[:, 5]) < 1e-6  # [m] grip drift


@pytest.mark.parametrize("two_hands", [False, True])
def test_wheel_turn_180_and_back_tracks_with_bounded_drift(two_hands: bool) -> None:
    """0 -> 180 deg in 3 s, hold, back in 3 s (elastic tendons, 10 ms control)."""
    body = Body(BodyParams(two_hands=two_hands))
    out, back = quintic(0.2, 3.0, 0.0, math.pi), quintic(4.7, 3.0, math.pi, 0.0)
    trace = run(body, 8.5, lambda t: out(t) if t < 4.7 else back(t))
    err = trace[:, 1] - trace[:, 2]
    assert np.max(np.abs(err)) < 0.4  # [rad] lag while turning (peak rate 2 rad/s)
    settled = (np.abs(trace[:, 0] - 4.65) < 0.03) | (trace[:, 0] > 8.4)
    assert np.max(np.abs(err[settled])) < 0.05  # [rad] at the end of each hold
    assert np.max(trace[:, 2]) > 3.1  # it did turn half a revolution
    assert not trace[:, 4].any()  # within the muscles' capacity: no fallback
    assert np.max(trace[:, 5]) < 1e-4  # [m] Baumgarte keeps the grips on the rim


def test_rim_task_space_option_also_turns() -> None:
    body = Body(BodyParams(task_space="rim", control_law="cmc"))  # a task space of the cmc law
    trace = run(body, 2.5, quintic(0.2, 1.5, 0.0, 0.8))
    assert abs(trace[-1, 1] - trace[-1, 2]) < 0.15
    assert np.max(trace[:, 5]) < 1e-4


def test_infeasible_target_triggers_flagged_fallback() -> None:
    body = Body(BodyParams(strength_scale=0.05))  # too weak to hold the arms up
    trace = run(body, 0.1)
    assert trace[:, 4].all()
    assert body.qp.residual > 0.1 and "fallback" in body.qp.status


def test_same_inputs_same_trajectory() -> None:
    a, b = Body(BodyParams(two_hands=True)), Body(BodyParams(two_hands=True))
    f = quintic(0.0, 0.5, 0.0, 0.5)
    ta, tb = run(a, 0.5, f, 0.3), run(b, 0.5, f, 0.3)
    np.testing.assert_array_equal(ta, tb)
    np.testing.assert_array_equal(a.q, b.q)


def test_external_torque_is_resisted() -> None:
    body = Body(BodyParams())
    trace = run(body, 1.5, tau_ext=2.0)  # [N m] self-aligning torque pushing left
    assert 0.0 < trace[-1, 2] < 0.1  # pushed a little towards +angle, then held


def test_sensorimotor_delay_feeds_back_old_state() -> None:
    body = Body(BodyParams(delay=0.02))
    run(body, 0.1, quintic(0.0, 0.1, 0.0, 0.2))
    q_s, _ = body._sensed()
    assert q_s[0] < body.q[0] - 1e-4  # the controller sees the wheel 20 ms ago


def test_simplified_law_holds() -> None:
    body = Body(BodyParams(control_law="simplified"))
    trace = run(body, 1.0)
    assert np.max(np.abs(trace[:, 2])) < 0.05


@pytest.mark.parametrize("two_hands", [False, True])
def test_wheel_moments_match_virtual_work_by_finite_differences(two_hands: bool) -> None:
    body = Body(BodyParams(two_hands=two_hands))
    body.reset(0.3)
    moments = body.wheel_moments()
    h = 1e-6
    dq = (body.posture_for_wheel(0.3 + h) - body.posture_for_wheel(0.3 - h)) / (2 * h)
    f_full = body.bank.k_f + body.bank.f_p
    n = body.n_per_arm
    for k in range(body.n_arms):
        rows = slice(k * n, (k + 1) * n)
        torques = -body.paths.dl_dq[rows] * f_full[rows, None]
        np.testing.assert_allclose(moments[rows], torques @ dq[k], rtol=1e-5, atol=1e-6)
    # left- and right-turn muscles both exist
    assert (moments > 1.0).any() and (moments < -1.0).any()


def test_bad_parameters_raise_input_error_named_as_the_user_writes_them() -> None:
    with pytest.raises(InputError) as err:
        Body(BodyParams(tendon_model="springy"))
    assert err.value.field == "driver.params.body.tendon_model"
    assert "'elastic'" in err.value.accepted
    with pytest.raises(InputError) as err:
        Body(BodyParams(control_period=0.0))
    assert err.value.field == "driver.params.body.control_period"


def test_joint_target_maps_to_the_wheel_angle() -> None:
    body = Body(BodyParams())
    q_right = body.posture_for_wheel(0.4)[0]
    body.set_joint_target(q_right)
    assert body._target[0] == pytest.approx(0.4, abs=1e-9)
    trace = run_held(body, 2.0)
    assert abs(trace[-1, 2] - 0.4) < 0.05


def run_held(body: Body, duration: float) -> np.ndarray:
    """Like run, but keeps whatever target the body already has."""
    held = body._target
    return run(body, duration, lambda t: held)


@pytest.mark.parametrize(
    "params",
    [dict(volume_weighted=True), dict(activation_model="thelen"), dict(k_a=0.0)],
    ids=["volume-weighted", "thelen-activation", "no-K_a"],
)
def test_options_hold_posture(params: dict) -> None:
    trace = run(Body(BodyParams(**params)), 1.0)
    assert np.max(np.abs(trace[:, 2])) < 0.02
    assert not trace[:, 4].any()


def test_degraded_internal_model_tracks_worse() -> None:
    f = quintic(0.1, 1.0, 0.0, 0.8)

    def worst(**kw: float) -> float:
        # the internal model's errors are the per-arm cmc law's (the constrained law is exact)
        trace = run(Body(BodyParams(control_law="cmc", **kw)), 1.5, f)
        return float(np.max(np.abs(trace[:, 1] - trace[:, 2])))

    nominal = worst()
    assert worst(lambda_scale=0.5) > nominal
    assert worst(p_scale=0.6) > nominal


def test_weaker_muscles_saturate_sooner() -> None:
    strong = run(Body(BodyParams()), 1.0)
    weak = run(Body(BodyParams(strength_scale=0.6)), 1.0)
    assert np.max(weak[:, 3]) > np.max(strong[:, 3])  # higher activations for the same hold
