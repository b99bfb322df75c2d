"""The control kernel's scalar 2x2 algebra against the same terms in numpy matrix form.

``reference_control`` below is eq 17-28 and 31-32 written with numpy matrices (the form the
kernel had before it was unrolled into scalars), on the multibody terms computed by Pinocchio
(``pinocchio_terms``); the controller computes them with its compiled planar model
(``planar.world_terms``). Random states, both task spaces, both control laws.
"""

import math

import numpy as np
import pinocchio as pin
import pytest

from drivermodel.body import Body, BodyParams
from drivermodel.body.control import (
    D_Q,
    DAMP,
    EX,
    EY,
    HAND,
    INERTIA,
    K_Q,
    K_V,
    K_X,
    LAM_S,
    MU_S,
    P_S,
    RADIUS,
    SIMPLE_D,
    SIMPLE_K,
    STIFF,
    TASK_SPACES,
    arm_ik_kernel,
    task_kernel,
)


def pinocchio_terms(c, q, v):
    """M (upper triangle), nle, g, and per hand the LOCAL_WORLD_ALIGNED frame Jacobian (6 rows),
    classical acceleration (zero joint acceleration) and position, from Pinocchio."""
    m, d = c.model, c.model.createData()
    pin.forwardKinematics(m, d, q, v, np.zeros(m.nv))
    pin.computeJointJacobians(m, d, q)
    pin.crba(m, d, q)
    pin.nonLinearEffects(m, d, q, v)
    pin.computeGeneralizedGravity(m, d, q)
    n = len(c.frames)
    jac, acc, pos = np.zeros((n, 6, m.nv)), np.zeros((n, 2)), np.zeros((n, 2))
    lwa = pin.LOCAL_WORLD_ALIGNED
    for k, fid in enumerate(c.frames):
        jac[k] = pin.getFrameJacobian(m, d, fid, lwa)
        acc[k] = pin.getFrameClassicalAcceleration(m, d, fid, lwa).linear[:2]
        pos[k] = pin.updateFramePlacement(m, d, fid).translation[:2]
    return d.M.copy(), d.nle.copy(), d.g.copy(), jac, acc, pos


def _inv_small(m):
    out = np.empty_like(m)
    if m.shape[0] == 1:
        out[0, 0] = 1.0 / m[0, 0]
        return out
    det = m[0, 0] * m[1, 1] - m[0, 1] * m[1, 0]
    out[0, 0] = m[1, 1] / det
    out[0, 1] = -m[0, 1] / det
    out[1, 0] = -m[1, 0] / det
    out[1, 1] = m[0, 0] / det
    return out


def reference_control(
    law,
    task,
    par,
    q,
    v,
    theta_d,
    rate_d,
    accel_d,
    tau_ext,
    m_full,
    nle,
    g_full,
    jac,
    acc,
    pos,
    base,
    trans,
    hands,
    dl_dq,
    k_f,
    f_p,
    n_m,
    q_des,
    gamma,
    a_mat,
    b_vec,
):
    """Desired arm torques gamma [N m] and the QP rows a_mat a = b_vec; returns False if IK fails.

    task 0 ("hand"): 2-D hand position on the rim; task 1 ("rim"): 1-D arc coordinate along
    the rim tangent, the posture acting in the 1-D null space.
    """
    n_arms = gamma.shape[0] // 2
    r = par[RADIUS]
    theta = q[0]
    theta_dot = v[0]
    ok = True
    for k in range(n_arms):
        share = 1.0 / hands[k, 4]  # the hand's share of the wheel (0 for a free hand)
        lam_w = share * par[INERTIA] / (r * r)
        p_w = share * (par[DAMP] * theta_dot + par[STIFF] * theta - tau_ext) / r
        ang = hands[k, 0] + theta
        ok = ok and arm_ik_kernel.py_func(
            r * math.cos(ang),
            r * math.sin(ang),
            base,
            trans,
            k,
            par[EX],
            par[EY],
            par[HAND],
            q_des,
            k,
        )
        c = 1 + 2 * k
        m11 = m_full[c, c]
        m12 = m_full[c, c + 1]
        m22 = m_full[c + 1, c + 1]
        det = m11 * m22 - m12 * m12
        mi = np.array([[m22 / det, -m12 / det], [-m12 / det, m11 / det]])  # M^-1
        jh = np.array([[jac[k, 0, c], jac[k, 0, c + 1]], [jac[k, 1, c], jac[k, 1, c + 1]]])
        rho = math.hypot(pos[k, 0], pos[k, 1])
        t = np.array([-pos[k, 1] / rho, pos[k, 0] / rho])  # CCW rim tangent at the hand
        if task == 1:
            js = np.empty((1, 2))
            js[0, 0] = t[0] * jh[0, 0] + t[1] * jh[1, 0]  # J_s = t^T J_hand
            js[0, 1] = t[0] * jh[0, 1] + t[1] * jh[1, 1]
        else:
            js = jh
        lam = _inv_small(js @ mi @ js.T)  # eq 19
        jbar = mi @ js.T @ lam
        n_t = np.eye(2) - js.T @ jbar.T  # eq 24 (N^T); zero for the square 2-D hand task
        g = np.array([g_full[c], g_full[c + 1]])
        qa = np.array([q[c], q[c + 1]])
        va = np.array([v[c], v[c + 1]])
        posture = par[K_Q] * (q_des[k] - qa) - par[D_Q] * va
        # target on the rim and its derivatives (the hand's own grip point)
        if hands[k, 1]:  # free hand (regrip reach): rim point psi + theta of the sensed wheel
            f_k = hands[k, 1]  # 0 < f_k < 1: a blend of the gripped and free targets
            ad = hands[k, 0] + (1 - f_k) * theta_d + f_k * theta
            rate_k = (1 - f_k) * rate_d + f_k * theta_dot + hands[k, 2]
            accel_k = accel_d + hands[k, 3]
            rho, rho_d, rho_dd = hands[k, 6], hands[k, 7], hands[k, 8]  # a reach inside the rim
        else:
            ad, rate_k, accel_k = hands[k, 0] + theta_d, rate_d, accel_d
            rho, rho_d, rho_dd = r, 0.0, 0.0
        cd, sd = math.cos(ad), math.sin(ad)
        e_r, e_t = np.array([cd, sd]), np.array([-sd, cd])
        # x_d = rho(t) e_r(a(t)), differentiated twice (e_r' = a' e_t, e_t' = -a' e_r)
        xd = rho * e_r
        xd_dot = rho_d * e_r + rho * rate_k * e_t
        xd_acc = (rho_dd - rho * rate_k**2) * e_r + (rho * accel_k + 2 * rho_d * rate_k) * e_t
        x = np.array([pos[k, 0], pos[k, 1]])
        x_dot = jh @ va
        if task == 1:
            e = np.array([r * (theta_d - theta)])
            e_dot = np.array([r * (rate_d - theta_dot)])
            ff = np.array([r * accel_d])
            drift = np.array([t[0] * acc[k, 0] + t[1] * acc[k, 1]])  # Jdot_s qdot
            lam_w_task = np.array([[lam_w]])
            p_w_task = np.array([p_w])
        else:
            e = xd - x
            e_dot = xd_dot - x_dot
            ff = xd_acc
            drift = np.array([acc[k, 0], acc[k, 1]])
            lam_w_task = lam_w * np.outer(t, t)
            p_w_task = p_w * t
        if law == 1:  # simplified (eq 33-34): no compensation
            force = par[SIMPLE_K] * e + par[SIMPLE_D] * e_dot
            tau_star = posture
        else:
            b = np.array([nle[c] - g[0], nle[c + 1] - g[1]])
            k_x, k_v = par[K_X] * hands[k, 5] ** 2, par[K_V] * hands[k, 5]
            mu = jbar.T @ b - lam @ drift  # eq 20
            p_arm = jbar.T @ g  # eq 21
            f_star = ff + k_v * e_dot + k_x * e  # eq 25
            lam_hat = par[LAM_S] * (lam + lam_w_task)  # eq 26-27 (degradable estimates)
            force = lam_hat @ f_star + par[MU_S] * mu + par[P_S] * (p_arm + p_w_task)
            tau_star = posture + par[P_S] * g
        gam = js.T @ force + n_t @ tau_star  # eq 28
        gamma[2 * k] = gam[0]
        gamma[2 * k + 1] = gam[1]
        # QP rows: R K_f a = Gamma - R f_p, R = -(dl/dq)^T   (eq 31-32)
        for jj in range(2):
            row = 2 * k + jj
            rhs = gamma[row]
            for i in range(a_mat.shape[1]):
                a_mat[row, i] = 0.0
            for i in range(k * n_m, (k + 1) * n_m):
                a_mat[row, i] = -dl_dq[i, jj] * k_f[i]
                rhs += dl_dq[i, jj] * f_p[i]
            b_vec[row] = rhs
    return ok


@pytest.mark.parametrize("two_hands", [False, True])
@pytest.mark.parametrize("task_space", sorted(TASK_SPACES))
@pytest.mark.parametrize("law", ["cmc", "simplified"])
def test_control_kernel_matches_matrix_form(two_hands: bool, task_space: str, law: str) -> None:
    p = BodyParams(
        two_hands=two_hands,
        task_space=task_space,
        control_law=law,
        lambda_scale=0.8,
        mu_scale=1.3,
        p_scale=0.9,
    )
    body = Body(p)
    c = body.controller
    rng = np.random.default_rng(3)
    n_m = body.n_per_arm
    for _ in range(20):
        q = body.q.copy()
        q[0] = rng.uniform(-1.0, 1.0)
        q[1:] = body.posture_for_wheel(q[0]).ravel() + rng.normal(0.0, 0.02, q.size - 1)
        v = rng.normal(0.0, 1.0, q.size)
        theta_d, rate_d, accel_d = q[0] + rng.normal(0, 0.3), rng.normal(), rng.normal()
        tau_ext = rng.normal(0.0, 2.0)
        dl_dq = rng.normal(0.0, 0.03, body.paths.dl_dq.shape)
        k_f = rng.uniform(50.0, 800.0, dl_dq.shape[0])
        f_p = rng.uniform(0.0, 30.0, dl_dq.shape[0])
        a_new, b_new = np.zeros_like(body._a_mat), np.zeros_like(body._b_vec)
        c.compute(q, v, theta_d, rate_d, accel_d, tau_ext, dl_dq, k_f, f_p, n_m, a_new, b_new)
        gamma_new, q_des_new = c.gamma.copy(), c.q_des.copy()
        a_ref, b_ref = np.zeros_like(a_new), np.zeros_like(b_new)
        gamma_ref, q_des_ref = np.zeros_like(gamma_new), np.zeros_like(q_des_new)
        args = (c.law, c.task, c.par, q, v, theta_d, rate_d, accel_d, tau_ext)
        ok = reference_control(
            *args, *pinocchio_terms(c, q, v), c.base, c.trans, c.hands,
            dl_dq, k_f, f_p, n_m, q_des_ref, gamma_ref, a_ref, b_ref,
        )  # fmt: skip
        assert ok
        scale = np.abs(gamma_ref).max()
        np.testing.assert_allclose(gamma_new, gamma_ref, rtol=1e-9, atol=1e-12 * scale)
        np.testing.assert_allclose(a_new, a_ref, rtol=1e-12, atol=0.0)
        np.testing.assert_allclose(b_new, b_ref, rtol=1e-9, atol=1e-12 * scale)
        np.testing.assert_allclose(q_des_new, q_des_ref, rtol=0.0, atol=1e-12)
    assert math.isfinite(scale) and scale > 0.0
    assert task_kernel.signatures  # the compiled kernel (terms + control_kernel) was exercised


@pytest.mark.parametrize("law", ["cmc", "simplified"])
def test_control_kernel_free_hand_matches_matrix_form(law: str) -> None:
    """A released hand (regrip reach) and a hand carrying the whole wheel, hand task space."""
    body = Body(BodyParams(two_hands=True, control_law=law))
    c = body.controller
    rng = np.random.default_rng(5)
    n_m = body.n_per_arm
    for free, blend in ((0, 1.0), (1, 1.0), (0, 0.3)):
        c.hands[:] = 0.0
        c.hands[:, 0] = (rng.uniform(-0.5, 0.5), math.pi + rng.uniform(-0.5, 0.5))
        c.hands[free, 1] = blend
        c.hands[free, 2:4] = rng.normal(0.0, 2.0, 2)  # [rad/s], [rad/s^2]
        c.hands[free, 4] = math.inf  # carries none of the wheel
        c.hands[:, 5] = 1.0
        c.hands[free, 5] = 2.0  # a faster reach
        c.hands[:, 6] = body.params.wheel_radius  # [m] on the rim ...
        if blend == 1.0:  # ... but the free hand's reach cuts inside it
            c.hands[free, 6:] = (
                rng.uniform(0.09, 0.19),
                rng.normal(0.0, 0.5),
                rng.normal(0.0, 5.0),
            )
        c.hands[1 - free, 4] = 1.0  # carries all of it
        q = body.q.copy()
        q[0] = rng.uniform(-1.0, 1.0)
        q[1:] = body.posture_for_wheel(q[0]).ravel() + rng.normal(0.0, 0.02, q.size - 1)
        v = rng.normal(0.0, 1.0, q.size)
        theta_d, rate_d, accel_d = q[0] + 0.2, rng.normal(), rng.normal()
        dl_dq = rng.normal(0.0, 0.03, body.paths.dl_dq.shape)
        k_f = rng.uniform(50.0, 800.0, dl_dq.shape[0])
        f_p = rng.uniform(0.0, 30.0, dl_dq.shape[0])
        a_new, b_new = np.zeros_like(body._a_mat), np.zeros_like(body._b_vec)
        c.compute(q, v, theta_d, rate_d, accel_d, 1.5, dl_dq, k_f, f_p, n_m, a_new, b_new)
        gamma_ref, q_des_ref = np.zeros_like(c.gamma), np.zeros_like(c.q_des)
        a_ref, b_ref = np.zeros_like(a_new), np.zeros_like(b_new)
        ok = reference_control(
            c.law, c.task, c.par, q, v, theta_d, rate_d, accel_d, 1.5,
            *pinocchio_terms(c, q, v), c.base, c.trans, c.hands,
            dl_dq, k_f, f_p, n_m, q_des_ref, gamma_ref, a_ref, b_ref,
        )  # fmt: skip
        assert ok
        scale = np.abs(gamma_ref).max()
        np.testing.assert_allclose(c.gamma, gamma_ref, rtol=1e-9, atol=1e-12 * scale)
        np.testing.assert_allclose(b_new, b_ref, rtol=1e-9, atol=1e-12 * scale)
        np.testing.assert_allclose(c.q_des, q_des_ref, rtol=0.0, atol=1e-12)
