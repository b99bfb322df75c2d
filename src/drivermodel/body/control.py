"""Task-space computed muscle control (eq 17-29) and the simplified law (eq 33-34).

Task spaces (``task_space``):
- "hand" (default): x = the hand position (2-D) in the wheel plane, target x_d = the hand's
  rim point at the target wheel angle, with its velocity and (centripetal) acceleration. J is
  square for the 2-DOF arm, so N^T = 0 and the posture term has no effect; the radial part of
  the command presses on the rim and is taken by the grip constraint.
- "rim": the 1-D arc coordinate s = r theta along the rim tangent t, J_s = t^T J_hand; the
  posture then acts in the 1-D null space. Because the radial grip force leaks into the 1-D
  task dynamics (Jbar is not orthogonal to the radial direction), it tracks less well.
From the multibody terms at the (delayed) sensed state (``planar.world_terms``: Pinocchio's
M, nle, g, hand Jacobians and classical accelerations, compiled), per arm:
    Lambda = (J M^-1 J^T)^-1, Jbar = M^-1 J^T Lambda, mu = Jbar^T b - Lambda Jdot qdot,
    p = Jbar^T g, N^T = I - J^T Jbar^T (all eq 19).
The wheel is added as an augmented object (Khatib 1995, IJRR 14(1)): each of n hands carries
Lambda_w = I_w/(n r^2) t t^T and p_w = t (c thetadot + k theta - tau_ext)/(n r). Dynamic
compensation (eq 25-27) with degradable estimates Lambda-hat = lambda_scale (Lambda +
Lambda_w), mu-hat = mu_scale mu, p-hat = p_scale (p + p_w):
    f* = x''_d + K_v (x'_d - x') + K_x (x_d - x),  Gamma = J^T (Lambda-hat f* + mu-hat + p-hat)
         + N^T tau*,  tau* = K_q (q_d - q) - D_q qdot + p_scale g,
q_d the arm posture (closed-form IK) that puts the hand on the rim at the sensed wheel angle
(so the posture only shapes the null space and never fights the task while the wheel lags).
Simplified law (eq 33-34): F = K (s_d - s) + D (s'_d - s'), Gamma = J_s^T F + N^T (K_q (q_d - q)
- D_q qdot), no compensation. The damping D (s'_d - s') is an addition of this implementation
for stability; the paper's eq 34 has none: ``simplified_damping = 0`` selects its literal form
F = K (s_d - s). The QP's equality rows R K_f a = Gamma - R f_p (eq 31-32) are assembled here.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from drivermodel._jit import jit
from drivermodel.body.multibody import arm_base_placement, hand_grip_angles
from drivermodel.body.muscle_set import ELBOW_IN_HUMERUS
from drivermodel.body.params import TASK_SPACES, BodyParams
from drivermodel.body.planar import N_WORK, arm_geometry, arm_ik_kernel, world_terms

__all__ = ["TASK_SPACES", "TaskController", "arm_ik_kernel", "control_kernel", "task_kernel"]


# layout of the float parameter vector handed to the kernel
(
    K_X,
    K_V,
    K_Q,
    D_Q,
    LAM_S,
    MU_S,
    P_S,
    RADIUS,
    INERTIA,
    DAMP,
    STIFF,
    SIMPLE_K,
    SIMPLE_D,
    HAND,
    EX,
    EY,
    N_PAR,
) = range(17)


@jit
def control_kernel(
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
    hands[k] = (psi, free, psi_rate, psi_acc, share_inv, w_scale, rho, rho_rate, rho_acc): the
    hand's rim angle psi
    [rad] in the wheel frame; a gripped hand (free 0) tracks the rim point psi + theta_d; a
    free hand (free 1, task 0 only) tracks the rim point psi + theta of the sensed wheel, psi
    moving at psi_rate [rad/s], psi_acc [rad/s^2] (the regrip reach); 0 < free < 1 blends
    the two (releasing, grasping). The hand carries the fraction 1 / share_inv of the wheel
    (augmented object; inf for a free hand: none); its task gains are K_x w_scale^2 and
    K_v w_scale (bandwidth scaled by w_scale; 1 while gripped). A (partly) free hand's target
    is at radius rho [m] from the wheel centre, rho_rate [m/s], rho_acc [m/s^2] (a reach that
    cuts inside the rim); a gripped hand's is on the rim (rho = r).
    """
    n_arms = gamma.shape[0] // 2
    r = par[RADIUS]
    theta = q[0]
    theta_dot = v[0]
    load = par[DAMP] * theta_dot + par[STIFF] * theta - tau_ext
    k_q, d_q = par[K_Q], par[D_Q]
    lam_s, mu_s, p_s = par[LAM_S], par[MU_S], par[P_S]
    ok = True
    # Scalar 2x2 algebra throughout (no temporaries): the terms are those of the docstring.
    for k in range(n_arms):
        share_inv = hands[k, 4]
        lam_w = par[INERTIA] / (share_inv * r * r)  # Khatib 1995: the object's share
        p_w = load / (share_inv * r)
        ang = hands[k, 0] + theta
        ok = ok and arm_ik_kernel(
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
        i11, i12, i22 = m22 / det, -m12 / det, m11 / det  # M^-1 (symmetric)
        j11, j12 = jac[k, 0, c], jac[k, 0, c + 1]  # J_hand: rows x, y; columns q_c, q_c+1
        j21, j22 = jac[k, 1, c], jac[k, 1, c + 1]
        rho = math.hypot(pos[k, 0], pos[k, 1])
        tx, ty = -pos[k, 1] / rho, pos[k, 0] / rho  # CCW rim tangent at the hand
        g1, g2 = g_full[c], g_full[c + 1]
        b1, b2 = nle[c] - g1, nle[c + 1] - g2  # b: Coriolis and centrifugal
        v1, v2 = v[c], v[c + 1]
        post1 = k_q * (q_des[k, 0] - q[c]) - d_q * v1
        post2 = k_q * (q_des[k, 1] - q[c + 1]) - d_q * v2
        w_s = hands[k, 5]
        k_x, k_v = par[K_X] * (w_s * w_s), par[K_V] * w_s
        f_k = hands[k, 1]
        if f_k != 0.0:  # (partly) free hand: towards the reach's rim point on the sensed wheel
            ad = hands[k, 0] + theta_d + f_k * (theta - theta_d)
            rate_k = rate_d + f_k * (theta_dot - rate_d) + hands[k, 2]
            accel_k = accel_d + hands[k, 3]
        else:
            ad = hands[k, 0] + theta_d
            rate_k = rate_d
            accel_k = accel_d
        cd, sd = math.cos(ad), math.sin(ad)
        if task == 1:  # 1-D arc task: J_s = t^T J_hand
            s1 = tx * j11 + ty * j21
            s2 = tx * j12 + ty * j22
            lam = 1.0 / (s1 * (i11 * s1 + i12 * s2) + s2 * (i12 * s1 + i22 * s2))  # eq 19
            jb1 = (i11 * s1 + i12 * s2) * lam  # Jbar = M^-1 J_s^T Lambda
            jb2 = (i12 * s1 + i22 * s2) * lam
            # N^T = I - J_s^T Jbar^T  (eq 19)
            n11, n12 = 1.0 - s1 * jb1, -s1 * jb2
            n21, n22 = -s2 * jb1, 1.0 - s2 * jb2
            e = r * (theta_d - theta)
            e_dot = r * (rate_d - theta_dot)
            if law == 1:  # simplified (eq 33-34): no compensation
                f = par[SIMPLE_K] * e + par[SIMPLE_D] * e_dot
                ts1, ts2 = post1, post2
            else:
                drift = tx * acc[k, 0] + ty * acc[k, 1]  # Jdot_s qdot
                mu = jb1 * b1 + jb2 * b2 - lam * drift  # eq 19
                p_arm = jb1 * g1 + jb2 * g2  # eq 19
                f_star = r * accel_d + k_v * e_dot + k_x * e  # eq 25
                f = lam_s * (lam + lam_w) * f_star + mu_s * mu + p_s * (p_arm + p_w)  # 26-27
                ts1, ts2 = post1 + p_s * g1, post2 + p_s * g2
            gam1 = s1 * f + n11 * ts1 + n12 * ts2  # eq 28
            gam2 = s2 * f + n21 * ts1 + n22 * ts2
        else:  # 2-D hand task
            # P = J M^-1, Lambda = (P J^T)^-1 (eq 19)
            p11, p12 = j11 * i11 + j12 * i12, j11 * i12 + j12 * i22
            p21, p22 = j21 * i11 + j22 * i12, j21 * i12 + j22 * i22
            a11 = p11 * j11 + p12 * j12
            a12 = p11 * j21 + p12 * j22
            a21 = p21 * j11 + p22 * j12
            a22 = p21 * j21 + p22 * j22
            da = a11 * a22 - a12 * a21
            l11, l12, l21, l22 = a22 / da, -a12 / da, -a21 / da, a11 / da
            # Jbar = M^-1 J^T Lambda = P^T Lambda
            jb11, jb12 = p11 * l11 + p21 * l21, p11 * l12 + p21 * l22
            jb21, jb22 = p12 * l11 + p22 * l21, p12 * l12 + p22 * l22
            # N^T = I - J^T Jbar^T (eq 19; zero up to round-off for the square task)
            n11 = 1.0 - (j11 * jb11 + j21 * jb12)
            n12 = -(j11 * jb21 + j21 * jb22)
            n21 = -(j12 * jb11 + j22 * jb12)
            n22 = 1.0 - (j12 * jb21 + j22 * jb22)
            if f_k != 0.0:  # (partly) free hand: the target at radius rho(t) (regrip reach)
                rho, rho_d, rho_dd = hands[k, 6], hands[k, 7], hands[k, 8]
            else:  # on the rim
                rho, rho_d, rho_dd = r, 0.0, 0.0
            # x_d = rho (cos a, sin a): polar kinematics of the target point
            ex = rho * cd - pos[k, 0]  # e = x_d - x, the hand's grip point
            ey = rho * sd - pos[k, 1]
            ex_dot = rho_d * cd - rho * rate_k * sd - (j11 * v1 + j12 * v2)  # x_dot = J qdot
            ey_dot = rho_d * sd + rho * rate_k * cd - (j21 * v1 + j22 * v2)
            # x_d'' = (rho'' - rho a'^2) e_r + (rho a'' + 2 rho' a') e_t
            a_rad = rho_dd - rho * rate_k * rate_k
            a_tan = rho * accel_k + 2.0 * rho_d * rate_k
            if law == 1:
                fx = par[SIMPLE_K] * ex + par[SIMPLE_D] * ex_dot
                fy = par[SIMPLE_K] * ey + par[SIMPLE_D] * ey_dot
                ts1, ts2 = post1, post2
            else:
                dx, dy = acc[k, 0], acc[k, 1]  # Jdot qdot
                mu1 = jb11 * b1 + jb21 * b2 - (l11 * dx + l12 * dy)  # eq 19
                mu2 = jb12 * b1 + jb22 * b2 - (l21 * dx + l22 * dy)
                pa1 = jb11 * g1 + jb21 * g2  # eq 19
                pa2 = jb12 * g1 + jb22 * g2
                fsx = a_rad * cd - a_tan * sd + k_v * ex_dot + k_x * ex  # eq 25
                fsy = a_rad * sd + a_tan * cd + k_v * ey_dot + k_x * ey
                h11 = lam_s * (l11 + lam_w * tx * tx)  # eq 26-27: Lambda-hat
                h12 = lam_s * (l12 + lam_w * tx * ty)
                h21 = lam_s * (l21 + lam_w * ty * tx)
                h22 = lam_s * (l22 + lam_w * ty * ty)
                fx = h11 * fsx + h12 * fsy + mu_s * mu1 + p_s * (pa1 + p_w * tx)
                fy = h21 * fsx + h22 * fsy + mu_s * mu2 + p_s * (pa2 + p_w * ty)
                ts1, ts2 = post1 + p_s * g1, post2 + p_s * g2
            gam1 = j11 * fx + j21 * fy + n11 * ts1 + n12 * ts2  # eq 28
            gam2 = j12 * fx + j22 * fy + n21 * ts1 + n22 * ts2
        gamma[2 * k] = gam1
        gamma[2 * k + 1] = gam2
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


@jit
def task_kernel(
    law, task, par, q, v, theta_d, rate_d, accel_d, tau_ext, geo, work, m_full, nle, g, jac,
    acc, pos, base, trans, hands, dl_dq, k_f, f_p, n_m, q_des, gamma, a_mat, b_vec,
):  # fmt: skip
    """The multibody terms at (q, v) (``planar.world_terms``, Pinocchio's quantities) and
    ``control_kernel`` on them, in one compiled call; returns False if IK fails."""
    world_terms(q, v, geo, par[INERTIA], work, m_full, nle, g, jac, acc, pos)
    return control_kernel(
        law, task, par, q, v, theta_d, rate_d, accel_d, tau_ext, m_full, nle, g, jac, acc,
        pos, base, trans, hands, dl_dq, k_f, f_p, n_m, q_des, gamma, a_mat, b_vec,
    )  # fmt: skip


class TaskController:
    """Multibody terms at the sensed state -> desired torques and QP rows (one kernel call)."""

    def __init__(self, model: pin.Model, hand_frames: list[int], p: BodyParams) -> None:
        self.model = model
        self.frames = hand_frames
        self.p = p
        n = len(hand_frames)
        self.n_arms = n
        self.law = 1 if p.control_law == "simplified" else 0
        self.task = TASK_SPACES[p.task_space]
        par = np.zeros(N_PAR)
        par[[K_X, K_V, K_Q, D_Q, LAM_S, MU_S, P_S]] = (
            p.k_x,
            p.k_v,
            p.k_posture,
            p.d_posture,
            p.lambda_scale,
            p.mu_scale,
            p.p_scale,
        )
        par[[RADIUS, INERTIA, DAMP, STIFF]] = (
            p.wheel_radius,
            p.wheel_inertia,
            p.wheel_damping,
            p.wheel_stiffness,
        )
        par[[SIMPLE_K, SIMPLE_D, HAND]] = (
            p.simplified_stiffness,
            p.simplified_damping,
            p.hand_length,
        )
        par[EX], par[EY] = ELBOW_IN_HUMERUS
        self.par = par
        self.base = np.zeros((n, 2, 2))
        self.trans = np.zeros((n, 2))
        for k in range(n):
            pl = arm_base_placement(p, 1 if k == 0 else -1)
            self.base[k] = pl.rotation[:2, :2]
            self.trans[k] = pl.translation[:2]
        # per hand: (rim angle psi [rad], free, psi rate [rad/s], psi accel [rad/s^2], 1/share,
        # task bandwidth scale, target radius [m], its rate [m/s] and acceleration [m/s^2])
        self.hands = np.zeros((n, 9))
        self.hands[:, 0] = hand_grip_angles(p)
        self.hands[:, 4] = n
        self.hands[:, 5] = 1.0
        self.hands[:, 6] = p.wheel_radius
        self.gamma = np.zeros(2 * n)  # [N m] desired joint torques, arm-major
        self.q_des = np.zeros((n, 2))  # [rad] posture targets of the last step
        # the multibody terms at the sensed state (planar.world_terms fills them in place)
        nv = model.nv
        self._geo = arm_geometry(p, n)
        self._work = np.zeros((n, N_WORK))
        self._m_full, self._nle, self._g = np.zeros((nv, nv)), np.zeros(nv), np.zeros(nv)
        self._jac = np.zeros((n, 2, nv))  # the grip points' Jacobians (world x, y rows)
        self._acc = np.zeros((n, 2))  # their accelerations at zero joint acceleration
        self._pos = np.zeros((n, 2))  # their positions [m]

    def compute(
        self,
        q: np.ndarray,
        v: np.ndarray,
        theta_d: float,
        rate_d: float,
        accel_d: float,
        tau_ext: float,
        dl_dq: np.ndarray,
        k_f: np.ndarray,
        f_p: np.ndarray,
        n_m: int,
        a_mat: np.ndarray,
        b_vec: np.ndarray,
    ) -> np.ndarray:
        """Fill gamma [N m] and the QP rows for wheel target theta_d [rad], rate [rad/s], accel."""
        ok = task_kernel(
            self.law, self.task, self.par, q, v, theta_d, rate_d, accel_d, tau_ext, self._geo,
            self._work, self._m_full, self._nle, self._g, self._jac, self._acc, self._pos,
            self.base, self.trans, self.hands, dl_dq, k_f, f_p, n_m, self.q_des, self.gamma,
            a_mat, b_vec,
        )  # fmt: skip
        if not ok:
            raise RuntimeError("the hands' rim points are out of the arms' reach")
        return self.gamma
