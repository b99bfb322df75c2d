"""The compiled planar multibody (``body/planar.py``) against Pinocchio on the same model.

Independent algorithms on the same description: Pinocchio's CRBA / RNEA / frame algorithms and
``constraintDynamics`` (proximal, CONTACT_3D, LOCAL_WORLD_ALIGNED, Baumgarte) on the model of
``multibody.build_model`` vs the closed-form planar terms and the exact Delassus solve, at
random states off the constraint (so the Baumgarte terms act), for one and two hands, each hand
held or free, with per-hand rim points and gains as the regrip sets them.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from drivermodel.body import Body, BodyParams
from drivermodel.body.multibody import grip_constraints, hand_grip_angles
from drivermodel.body.planar import (
    C_HELD,
    C_KD,
    C_KP,
    C_PSI,
    N_CON,
    N_WORK,
    SOLVE_SCRATCH,
    arm_geometry,
    constrained_acceleration,
    hand_positions,
    world_terms,
)


def _random_state(body: Body, rng: np.random.Generator) -> tuple[np.ndarray, ...]:
    q = body.q.copy()
    q[0] = rng.uniform(-2.0, 2.0)
    q[1:] = body.posture_for_wheel(q[0]).ravel() + rng.normal(0.0, 0.05, q.size - 1)
    return q, rng.normal(0.0, 2.0, q.size), rng.normal(0.0, 5.0, q.size)


@pytest.mark.parametrize("two_hands", [False, True])
def test_planar_terms_equal_pinocchio(two_hands: bool) -> None:
    body = Body(BodyParams(two_hands=two_hands))
    p, n, m = body.params, body.n_arms, body.model
    geo, work = arm_geometry(p, n), np.zeros((n, N_WORK))
    d = m.createData()
    rng = np.random.default_rng(11)
    for _ in range(20):
        q, v, _ = _random_state(body, rng)
        mm, nle, g = np.zeros((m.nv, m.nv)), np.zeros(m.nv), np.zeros(m.nv)
        jac, acc, pos = np.zeros((n, 2, m.nv)), np.zeros((n, 2)), np.zeros((n, 2))
        world_terms(q, v, geo, p.wheel_inertia, work, mm, nle, g, jac, acc, pos)
        pin.forwardKinematics(m, d, q, v, np.zeros(m.nv))
        pin.computeJointJacobians(m, d, q)
        pin.crba(m, d, q)
        m_ref = np.triu(d.M) + np.triu(d.M, 1).T
        np.testing.assert_allclose(mm, m_ref, rtol=0.0, atol=1e-14)
        np.testing.assert_allclose(nle, pin.nonLinearEffects(m, d, q, v), rtol=0.0, atol=1e-12)
        np.testing.assert_allclose(g, pin.computeGeneralizedGravity(m, d, q), atol=1e-12)
        lwa = pin.LOCAL_WORLD_ALIGNED
        for k, fid in enumerate(body.hand_frames):
            np.testing.assert_allclose(
                jac[k], pin.getFrameJacobian(m, d, fid, lwa)[:2], rtol=0.0, atol=1e-14
            )
            a_ref = pin.getFrameClassicalAcceleration(m, d, fid, lwa).linear[:2]
            np.testing.assert_allclose(acc[k], a_ref, rtol=0.0, atol=1e-12)
            x_ref = pin.updateFramePlacement(m, d, fid).translation[:2]
            np.testing.assert_allclose(pos[k], x_ref, rtol=0.0, atol=1e-14)
    assert world_terms.signatures  # the compiled kernel was the one exercised


@pytest.mark.parametrize(
    "held", [(True,), (True, True), (True, False), (False, True)], ids=lambda h: str(h)
)
def test_constrained_acceleration_equals_constraint_dynamics(held: tuple[bool, ...]) -> None:
    p = BodyParams(two_hands=len(held) == 2)
    body = Body(p)
    m, n = body.model, body.n_arms
    geo, work = arm_geometry(p, n), np.zeros((n, N_WORK))
    cms, _ = grip_constraints(m, p)
    rng = np.random.default_rng(len(held) + 2 * held[0])
    prox = pin.ProximalSettings(1e-12, p.constraint_mu, 3)
    for _ in range(10):
        q, v, tau = _random_state(body, rng)
        con = np.zeros((n, N_CON))
        active = pin.StdVec_RigidConstraintModel()
        for k, angle in enumerate(hand_grip_angles(p)):
            psi = angle + rng.normal(0.0, 0.3)  # a regrip's rim point
            omega = rng.uniform(20.0, 80.0)  # [rad/s] grasping or gripped gains
            con[k] = (1.0 if held[k] else 0.0, psi, omega**2, 2 * omega)
            cm = cms[k]
            cm.joint2_placement = pin.SE3(
                np.eye(3),
                np.array([p.wheel_radius * math.cos(psi), p.wheel_radius * math.sin(psi), 0]),
            )
            cm.setBaumgarteCorrectorParameters(
                pin.BaumgarteCorrectorParameters(omega**2, 2 * omega)
            )
            if held[k]:
                active.append(cm)
        cds = pin.StdVec_RigidConstraintData()
        for cm in active:
            cds.append(cm.createData())
        d = m.createData()
        pin.initConstraintDynamics(m, d, active, cds)
        a_ref = pin.constraintDynamics(m, d, q, v, tau, active, cds, prox)
        out = np.zeros(m.nv)
        sol = np.full(SOLVE_SCRATCH, np.nan)  # stale scratch must not matter
        constrained_acceleration(
            q, v, tau, geo, con, p.wheel_radius, p.wheel_inertia, work, sol, out
        )
        scale = np.abs(a_ref).max()
        assert scale > 1.0
        np.testing.assert_allclose(out, a_ref, rtol=0.0, atol=1e-12 * scale)
        assert (con[:, C_HELD] > 0).sum() == sum(held) and np.all(con[:, C_KP] > con[:, C_KD])
        assert np.all(np.isfinite(con[:, C_PSI]))


def test_hand_positions_and_rim_angles_equal_pinocchio_forward_kinematics() -> None:
    body = Body(BodyParams(two_hands=True))
    m, d = body.model, body.model.createData()
    geo, out = arm_geometry(body.params, 2), np.zeros((2, 2))
    rng = np.random.default_rng(4)
    for _ in range(10):
        q, _, _ = _random_state(body, rng)
        hand_positions(q, geo, out)
        pin.framesForwardKinematics(m, d, q)
        for k, fid in enumerate(body.hand_frames):
            np.testing.assert_allclose(out[k], d.oMf[fid].translation[:2], rtol=0.0, atol=1e-14)
        body.q[:] = q
        rim = body.hand_rim_angles()
        for k, fid in enumerate(body.hand_frames):
            x, y = d.oMf[fid].translation[:2]
            assert math.isclose(math.cos(rim[k]), x / math.hypot(x, y), abs_tol=1e-12)
            assert math.isclose(math.sin(rim[k]), y / math.hypot(x, y), abs_tol=1e-12)
