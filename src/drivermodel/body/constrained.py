"""Computed muscle control on the closed chain's own dynamics (``control_law = "constrained"``).

With a hand on the rim, an arm and the wheel form a closed chain: two gripped hands leave the
wheel angle as the body's one degree of freedom, and every other direction of the four arm
torques is an internal force (the arms squeezing or pulling the rim). The per-arm task law of
``control.py`` (the paper's eq 17-28 with the wheel as an augmented object, Khatib 1995) fixes
all four torques: each arm is driven as if its hand moved freely in the plane, which near a
straightened elbow (operational-space inertia very unequal along and across the forearm) puts
most of the commanded force into the rim instead of along it: on a scripted 3.5 rad turn the
wheel's acceleration then differs from the commanded one by 10-60 rad/s^2, and the activation
QP has no freedom to choose how the load is shared (it falls back where one of the four torque
rows is out of the muscles' reach, even when the wheel's own requirement is not).

This law instead writes the task on the constrained dynamics the body step integrates
(``planar.constrained_acceleration``: M a = tau - nle + J_c^T lambda, J_c a = -Jdot_c q' -
K_d phi' - K_p phi, Baumgarte). Those accelerations, and the grip forces lambda, are affine in
the arm torques, so with the muscles' torques Gamma = R (K_f a + f_p) (eq 5, 31) every task is
a linear row in the activations a (the operational-space form of a constrained system, Mistry &
Righetti 2012, RSS; Aghili 2005, IEEE T-RO 21(5)):

- the wheel: theta'' = theta''_d + K_v (theta'_d - theta') + K_x (theta_d - theta) (eq 25 with
  the wheel angle as the task);
- a free hand (a regrip's reach): its 2-D acceleration, the reach's target as in ``control.py``
  (eq 25, the free hand's bandwidth scaling);
- a releasing hand: its grip force lambda_k = 0, so it lets go without a tug (the other hand
  takes the load; the muscles' activation dynamics smooth the transfer).

The muscles' active force is linearised about their current activation a0: Thelen 2003's
force-velocity factor depends on the activation (the maximum shortening speed is
(0.25 + 0.75 a) v_max l_opt), so the active force a f_L f_V(v, a) F_max cos(alpha) is not the
eq 31 form a K_f with K_f taken at a = 1. At the activations of steady driving (~0.2) that form
overstates a shortening muscle's force, and the wheel's acceleration missed the commanded one
by the same 2-20 rad/s^2 with either law. Here F(a) ~ F(a0) + dF/da (a0) (a - a0), exact at
a0 and first-order around it (``active_force_slope``).

The QP (eq 31-32, ``qp.py``) then has 1 row (both hands holding, or one hand without regrips)
or 3 (one hand releasing or reaching) instead of 4, and chooses the internal forces itself, at
the least activation. The law uses the exact model (the cmc law's ``lambda_scale``,
``mu_scale`` and ``p_scale`` model errors are not defined for it) at the sensed (delayed)
state. ``grip_force`` holds the predicted grip force of each holding hand [N].
"""

from __future__ import annotations

import math

import numpy as np

from drivermodel._jit import jit
from drivermodel.body.muscle_curves import f_velocity
from drivermodel.body.muscles import P_A_F, P_F_LEN, P_L_OPT, P_V_MAX
from drivermodel.body.planar import (
    C_HELD,
    N_WORK,
    SOLVE_SCRATCH,
    constrained_acceleration,
    world_terms,
)


@jit
def _slope_kernel(a0, k_f, v_m, mp, slope, offset):
    for i in range(a0.shape[0]):
        vs, af, fl = mp[P_V_MAX, i] * mp[P_L_OPT, i], mp[P_A_F, i], mp[P_F_LEN, i]
        fv1 = f_velocity(v_m[i], 1.0, vs, af, fl)
        # F_max f_L cos(alpha) = k_f / f_V(v, 1); where f_V(v, 1) = 0 (shortening at the
        # maximum speed) the muscle has no active force at any activation
        base = k_f[i] / fv1 if fv1 > 1e-9 else 0.0
        a = a0[i]
        h = 1e-6
        lo = a - h if a > h else 0.0
        dfv = (f_velocity(v_m[i], a + h, vs, af, fl) - f_velocity(v_m[i], lo, vs, af, fl)) / (
            a + h - lo
        )
        fv0 = f_velocity(v_m[i], a, vs, af, fl)
        slope[i] = base * (fv0 + a * dfv)
        offset[i] = base * fv0 * a - slope[i] * a


def active_force_slope(
    a0: np.ndarray, k_f: np.ndarray, v_m: np.ndarray, mp: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """(slope [N per unit activation], offset [N]) of the linearised active force
    F(a) ~ slope a + offset about the activations a0 (module docstring).

    k_f = F_max f_L f_V(v, 1) cos(alpha) [N] (the muscles' eq 31 term at a = 1), v_m the fibre
    velocities [m/s], mp the muscles' parameter block (``muscles.P_*`` rows).
    """
    slope, offset = np.zeros_like(a0), np.zeros_like(a0)
    _slope_kernel(a0, k_f, v_m, mp, slope, offset)
    return slope, offset


@jit
def torque_maps(a0, k_f, v_m, mp, f_p, dl_dq, n_m, slope, offset, torque, torque0):
    """The arm torques Gamma = torque a + torque0 [N m] (eq 5, 31: R = -(dl/dq)^T) of the
    active force linearised about a0 (``active_force_slope``) plus the passive force f_p."""
    _slope_kernel(a0, k_f, v_m, mp, slope, offset)
    n_arms = torque.shape[0] // 2
    for r in range(torque.shape[0]):
        torque0[r] = 0.0
        for i in range(torque.shape[1]):
            torque[r, i] = 0.0
    for k in range(n_arms):
        for j in range(2):
            r = 2 * k + j
            for i in range(k * n_m, (k + 1) * n_m):
                torque[r, i] = -dl_dq[i, j] * slope[i]
                torque0[r] -= dl_dq[i, j] * (offset[i] + f_p[i])


@jit
def _free_hand(k, q, v, row, wheel_acc, k_x, k_v, jac, pos, out):
    """out (2) [m/s^2]: the free hand's commanded acceleration (eq 25), the reach target of
    ``control.control_kernel`` (free = 1), its rim point riding on the sensed wheel, which
    accelerates at the commanded wheel_acc [rad/s^2]."""
    psi, psi_rate, psi_acc, w_s = row[0], row[2], row[3], row[5]
    rho, rho_d, rho_dd = row[6], row[7], row[8]
    kx, kv = k_x * w_s * w_s, k_v * w_s
    ang = psi + q[0]
    rate = v[0] + psi_rate
    c, s = math.cos(ang), math.sin(ang)
    c1 = 1 + 2 * k
    xd = jac[k, 0, c1] * v[c1] + jac[k, 0, c1 + 1] * v[c1 + 1]
    yd = jac[k, 1, c1] * v[c1] + jac[k, 1, c1 + 1] * v[c1 + 1]
    a_rad = rho_dd - rho * rate * rate
    a_tan = rho * (wheel_acc + psi_acc) + 2.0 * rho_d * rate
    vx = rho_d * c - rho * rate * s
    vy = rho_d * s + rho * rate * c
    out[0] = a_rad * c - a_tan * s + kv * (vx - xd) + kx * (rho * c - pos[k, 0])
    out[1] = a_rad * s + a_tan * c + kv * (vy - yd) + kx * (rho * s - pos[k, 1])


@jit
def _accelerations(q, v, tau, geo, con, radius, inertia, work, sol, acc, lam):
    """acc [rad/s^2] and the held hands' grip forces lam (n_arms, 2) [N] at torques tau."""
    constrained_acceleration(q, v, tau, geo, con, radius, inertia, work, sol, acc)
    row = 0
    for k in range(geo.shape[0]):
        if con[k, C_HELD] != 0.0:
            lam[k, 0], lam[k, 1] = sol[row, 5], sol[row + 1, 5]
            row += 2
        else:
            lam[k, 0], lam[k, 1] = 0.0, 0.0


@jit
def rows_kernel(
    q, v, con, theta_d, rate_d, accel_d, tau_ext, hands, releasing, torque, torque0, geo,
    par, work, sol, tau, acc, lam, d_acc, d_lam, m_full, nle, g, jac, drift, pos, xdd,
    acc_a, acc_p, lam_a, lam_p, a_out, b_out,
):  # fmt: skip
    """The QP rows a_out[:n] a = b_out[:n] (module docstring); returns n.

    par = (radius [m], inertia [kg m^2], damping [N m s/rad], stiffness [N m/rad], k_x
    [1/s^2], k_v [1/s]); releasing (n_arms) 1 for a hand letting go; the rest is scratch and
    the affine maps out (acc_a, acc_p, lam_a, lam_p).
    """
    radius, inertia, damping, stiffness, k_x, k_v = par[0], par[1], par[2], par[3], par[4], par[5]
    n_arms, nq, n = geo.shape[0], q.shape[0], torque.shape[1]
    for j in range(nq):
        tau[j] = 0.0
    tau[0] = tau_ext - damping * v[0] - stiffness * q[0]
    _accelerations(q, v, tau, geo, con, radius, inertia, work, sol, acc_p, lam_p)
    for j in range(nq - 1):  # per unit arm torque (the dynamics are affine in tau)
        tau[1 + j] = 1.0
        _accelerations(q, v, tau, geo, con, radius, inertia, work, sol, acc, lam)
        tau[1 + j] = 0.0
        for i in range(nq):
            d_acc[i, j] = acc[i] - acc_p[i]
        for k in range(n_arms):
            d_lam[k, 0, j] = lam[k, 0] - lam_p[k, 0]
            d_lam[k, 1, j] = lam[k, 1] - lam_p[k, 1]
    # per unit activation, and at zero activation (the passive and linearisation offsets)
    for i in range(nq):
        for c in range(n):
            s = 0.0
            for j in range(nq - 1):
                s += d_acc[i, j] * torque[j, c]
            acc_a[i, c] = s
        s = acc_p[i]
        for j in range(nq - 1):
            s += d_acc[i, j] * torque0[j]
        acc_p[i] = s
    for k in range(n_arms):
        for d in range(2):
            for c in range(n):
                s = 0.0
                for j in range(nq - 1):
                    s += d_lam[k, d, j] * torque[j, c]
                lam_a[k, d, c] = s
            s = lam_p[k, d]
            for j in range(nq - 1):
                s += d_lam[k, d, j] * torque0[j]
            lam_p[k, d] = s
    wheel = accel_d + k_v * (rate_d - v[0]) + k_x * (theta_d - q[0])  # eq 25
    for c in range(n):
        a_out[0, c] = acc_a[0, c]
    b_out[0] = wheel - acc_p[0]
    n_rows = 1
    free = False
    for k in range(n_arms):
        free = free or con[k, C_HELD] == 0.0
    if free:
        world_terms(q, v, geo, inertia, work, m_full, nle, g, jac, drift, pos)
    for k in range(n_arms):
        if con[k, C_HELD] == 0.0:  # a free hand: its acceleration J a + Jdot q' (eq 25)
            _free_hand(k, q, v, hands[k], wheel, k_x, k_v, jac, pos, xdd)
            for d in range(2):
                for c in range(n):
                    s = 0.0
                    for j in range(nq):
                        s += jac[k, d, j] * acc_a[j, c]
                    a_out[n_rows, c] = s
                s = drift[k, d]
                for j in range(nq):
                    s += jac[k, d, j] * acc_p[j]
                b_out[n_rows] = xdd[d] - s
                n_rows += 1
        elif releasing[k] != 0:  # a hand letting go: no grip force
            for d in range(2):
                for c in range(n):
                    a_out[n_rows, c] = lam_a[k, d, c]
                b_out[n_rows] = -lam_p[k, d]
                n_rows += 1
    return n_rows


class ConstrainedRows:
    """The QP rows of the constrained law at the sensed state (module docstring)."""

    def __init__(
        self,
        geo: np.ndarray,
        n_muscles: int,
        radius: float,
        inertia: float,
        damping: float,
        stiffness: float,
        k_x: float,
        k_v: float,
    ) -> None:
        self.geo = geo
        self.n_arms = n_arms = geo.shape[0]
        nq, n = 1 + 2 * n_arms, n_muscles
        self.par = np.array([radius, inertia, damping, stiffness, k_x, k_v])
        self._scratch = (
            np.zeros((n_arms, N_WORK)), np.zeros(SOLVE_SCRATCH), np.zeros(nq), np.zeros(nq),
            np.zeros((n_arms, 2)), np.zeros((nq, nq - 1)), np.zeros((n_arms, 2, nq - 1)),
            np.zeros((nq, nq)), np.zeros(nq), np.zeros(nq), np.zeros((n_arms, 2, nq)),
            np.zeros((n_arms, 2)), np.zeros((n_arms, 2)), np.zeros(2),
        )  # fmt: skip
        #: the affine maps of the last rows: accelerations [rad/s^2] = acc_map[0] a +
        #: acc_map[1], grip forces [N] (n_arms, 2) = grip_map[0] a + grip_map[1]
        self.acc_map = (np.zeros((nq, n)), np.zeros(nq))
        self.grip_map = (np.zeros((n_arms, 2, n)), np.zeros((n_arms, 2)))
        self._a = np.zeros((1 + 2 * n_arms, n))
        self._b = np.zeros(1 + 2 * n_arms)
        self._releasing = np.zeros(n_arms, np.int64)

    def rows(
        self,
        q: np.ndarray,
        v: np.ndarray,
        con: np.ndarray,
        target: tuple[float, float, float],
        tau_ext: float,
        hands: np.ndarray,
        releasing: tuple[bool, ...],
        torque: np.ndarray,
        torque0: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray]:
        """(A, b) of the QP's equalities A a = b (views of this object's arrays).

        q, v: the sensed state; con: the grip rows (``planar.C_*``); target: the wheel's
        (angle [rad], rate [rad/s], acceleration [rad/s^2]); tau_ext [N m] on the wheel;
        hands: the controller's per-hand rows (``control.control_kernel``'s layout: a free
        hand's reach target); releasing: per hand, whether it is letting go; torque (n_q - 1,
        n) the arm torques per unit activation [N m] and torque0 (n_q - 1) those at zero
        activation, so Gamma = torque a + torque0.
        """
        for k, r in enumerate(releasing):
            self._releasing[k] = 1 if r else 0
        n_rows = rows_kernel(
            q, v, con, float(target[0]), float(target[1]), float(target[2]), float(tau_ext),
            hands, self._releasing, torque, torque0, self.geo, self.par, *self._scratch,
            *self.acc_map, *self.grip_map, self._a, self._b,
        )  # fmt: skip
        return self._a[:n_rows], self._b[:n_rows]

    def predicted_grip_force(self, a: np.ndarray) -> np.ndarray:
        """[N] per hand, the magnitude of its grip force at activations a (0 for a free hand)."""
        lam = self.grip_map[0] @ a + self.grip_map[1]
        return np.hypot(lam[:, 0], lam[:, 1])
