"""The constrained control law (``body/constrained.py``): its rows against independent dynamics,
its force linearisation against the exact curve, and what it changes in a scripted turn."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from _support import ramp_hold_back
from drivermodel.body import Body, BodyParams
from drivermodel.body.constrained import active_force_slope
from drivermodel.body.multibody import grip_constraints
from drivermodel.body.muscle_curves import f_velocity
from drivermodel.body.muscles import P_A_F, P_F_LEN, P_L_OPT, P_V_MAX
from drivermodel.body.planar import C_HELD, C_KD, C_KP, C_PSI
from drivermodel.body.regrip import ARM26_ELBOW_RANGE, ARM26_SHOULDER_RANGE
from drivermodel.errors import InputError


def test_active_force_slope_is_the_derivative_of_thelens_force() -> None:
    """slope a0 + offset = F(a0) and slope = dF/da, F(a) = base a f_V(v, a) (Thelen 2003)."""
    body = Body(BodyParams(two_hands=True))
    mp = body.bank.params
    rng = np.random.default_rng(3)
    n = mp.shape[1]
    v_scale = mp[P_V_MAX] * mp[P_L_OPT]
    for _ in range(20):
        a0 = rng.uniform(0.02, 0.98, n)
        v = rng.uniform(-0.6, 0.6, n) * v_scale  # shortening and lengthening
        base = rng.uniform(50.0, 500.0, n)  # [N] F_max f_L cos(alpha)

        def fv(v, a):  # Thelen 2003's factor per muscle (muscle_curves.f_velocity)
            return np.array(
                [f_velocity(v[i], a[i], v_scale[i], mp[P_A_F, i], mp[P_F_LEN, i]) for i in range(n)]
            )

        def force(a, v=v, base=base):
            return base * a * fv(v, a)

        k_f = base * fv(v, np.ones(n))
        slope, offset = active_force_slope(a0, k_f, v, mp)
        np.testing.assert_allclose(slope * a0 + offset, force(a0), rtol=1e-12, atol=1e-9)
        h = 1e-5
        fd = (force(a0 + h) - force(a0 - h)) / (2 * h)
        np.testing.assert_allclose(slope, fd, rtol=1e-5, atol=1e-6)
        # at a = 1 and zero fibre velocity the eq 31 form is exact: slope = K_f
        s1, o1 = active_force_slope(np.ones(n), base, np.zeros(n), mp)
        np.testing.assert_allclose(s1 + o1, base, rtol=1e-12)


def _steered_body(**kw) -> Body:
    """A two-handed body after 0.3 s of a wheel turn under the constrained law."""
    body = Body(BodyParams(two_hands=True, control_law="constrained", **kw))
    for i in range(300):
        if i % 10 == 0:
            t = i * 1e-3
            body.set_wheel_target(0.8 * t, 0.8)
            body.control(0.3)
        body.step(1e-3, 0.3)
    return body


@pytest.mark.parametrize("held", [(True, True), (True, False), (False, True)])
def test_rows_predict_pinocchios_constraint_dynamics(held: tuple[bool, bool]) -> None:
    """The rows' affine map, at the muscles' current activations (where the linearisation is
    exact), gives the accelerations of Pinocchio's ``constraintDynamics`` (an independent
    solver) under the muscles' torques; the grip forces are its constraint forces."""
    body = _steered_body(tendon_model="rigid")  # rigid: the force is the fibre's, exactly
    p, m = body.params, body.model
    con = body._con.copy()
    for k, h in enumerate(held):
        con[k, C_HELD] = 1.0 if h else 0.0
    bank, n_m = body.bank, body.n_per_arm
    slope, offset = active_force_slope(bank.a, bank.k_f, bank.v_m, bank.params)
    n = len(body.muscle_names)
    torque, torque0 = np.zeros((4, n)), np.zeros(4)
    for k in range(2):
        ms = slice(k * n_m, (k + 1) * n_m)
        for j in range(2):
            torque[2 * k + j, ms] = -body.paths.dl_dq[ms, j] * slope[ms]
            torque0[2 * k + j] = -body.paths.dl_dq[ms, j] @ (offset[ms] + bank.f_p[ms])
    tau_ext = 0.3
    body._constrained.rows(
        body.q, body.v, con, (0.5, 0.0, 0.0), tau_ext, body.controller.hands,
        (False, False), torque, torque0,
    )  # fmt: skip
    acc_a, acc_p = body._constrained.acc_map
    predicted = acc_a @ bank.a + acc_p
    # Pinocchio: the same torques from the muscles' forces, the held hands' grips
    gamma = np.zeros(m.nv)
    gamma[0] = tau_ext - p.wheel_damping * body.v[0] - p.wheel_stiffness * body.q[0]
    for k in range(2):
        ms = slice(k * n_m, (k + 1) * n_m)
        gamma[1 + 2 * k : 3 + 2 * k] = -body.paths.dl_dq[ms].T @ bank.force[ms]
    cms, _ = grip_constraints(m, p)
    active = pin.StdVec_RigidConstraintModel()
    for k in range(2):
        psi = con[k, C_PSI]
        cms[k].joint2_placement = pin.SE3(
            np.eye(3), np.array([p.wheel_radius * math.cos(psi), p.wheel_radius * math.sin(psi), 0])
        )
        cms[k].setBaumgarteCorrectorParameters(
            pin.BaumgarteCorrectorParameters(con[k, C_KP], con[k, C_KD])
        )
        if held[k]:
            active.append(cms[k])
    cds = pin.StdVec_RigidConstraintData()
    for cm in active:
        cds.append(cm.createData())
    d = m.createData()
    pin.initConstraintDynamics(m, d, active, cds)
    prox = pin.ProximalSettings(1e-14, p.constraint_mu, 5)
    ref = pin.constraintDynamics(m, d, body.q, body.v, gamma, active, cds, prox)
    scale = max(np.abs(ref).max(), 1.0)
    np.testing.assert_allclose(predicted, ref, rtol=0.0, atol=1e-7 * scale)
    # the grip forces: Pinocchio's constraint forces (on the arm, world x, y)
    lam = body._constrained.grip_map[0] @ bank.a + body._constrained.grip_map[1]
    row = 0
    for k in range(2):
        if held[k]:
            np.testing.assert_allclose(lam[k], d.lambda_c[3 * row : 3 * row + 2], atol=1e-6)
            row += 1
        else:
            np.testing.assert_array_equal(lam[k], 0.0)


def _scripted_turn(law: str, ramp: float = 2.0, peak: float = 3.5) -> dict[str, float]:
    """+peak rad of wheel in a min-jerk ramp, held 1 s, back; hand-over-hand regrips."""
    body = Body(BodyParams(two_hands=True, regrip="hand_over_hand", control_law=law))
    dt, n = 1e-3, int(round((2 * ramp + 2.0) / 1e-3))

    def target(t):
        return ramp_hold_back(t, ramp, peak)

    err, q = [], []
    for i in range(n):
        if i % 10 == 0:
            body.set_wheel_target(*target(i * dt))
            body.control(0.0)
        body.step(dt, 0.0)
        err.append(abs(body.wheel_angle - target((i + 1) * dt)[0]))
        q.append(body.arm_q.copy())
    q = np.array(q)
    return {
        "max_err": max(err),
        "hold_err": err[int((ramp + 0.9) / dt)],
        "end_err": err[-1],
        "shoulder": (q[..., 0].min(), q[..., 0].max()),
        "elbow": (q[..., 1].min(), q[..., 1].max()),
        "regrips": body.n_regrips,
    }


@pytest.mark.slow
def test_scripted_turn_tracks_closer_than_the_per_arm_law() -> None:
    """3.5 rad of wheel over 2 s and back with regrips: the constrained law follows the target
    within 0.1 rad throughout and lands on it (measured: 0.039 rad largest error; the per-arm
    cmc law on the same turn: 0.47 rad), with every joint inside Arm26's ranges."""
    new, old = _scripted_turn("constrained"), _scripted_turn("cmc")
    assert new["max_err"] < 0.1 and new["hold_err"] < 0.01 and new["end_err"] < 0.01
    assert old["max_err"] > 3 * new["max_err"]
    assert new["regrips"] >= 2
    lo_s, hi_s = ARM26_SHOULDER_RANGE
    lo_e, hi_e = ARM26_ELBOW_RANGE
    assert lo_s <= new["shoulder"][0] and new["shoulder"][1] <= hi_s
    assert lo_e <= new["elbow"][0] and new["elbow"][1] <= hi_e


@pytest.mark.parametrize("field", ["lambda_scale", "mu_scale", "p_scale"])
def test_model_errors_are_refused_with_the_exact_law(field: str) -> None:
    from drivermodel.body.params import check_body_params

    with pytest.raises(InputError, match=field):
        check_body_params(BodyParams(control_law="constrained", **{field: 0.9}))
    check_body_params(BodyParams(control_law="cmc", **{field: 0.9}))
