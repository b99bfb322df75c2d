"""The hands on the rim: grip constraints, the regrip step at a control step, grip diagnostics.

``Hands`` is the part of ``body.Body`` that owns which hand holds the wheel and where: each
hand's grip is a Pinocchio ``RigidConstraintModel`` (the description, used by the diagnostics
and the tests) mirrored into the compiled step's grip rows (``planar.C_*``), changed together
(``_set_rim_point``, ``_baumgarte``, ``_set_active``). The regrip planner (``regrip.py``)
decides; this class applies its decisions to the multibody and the controller's hand rows.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from drivermodel.body.multibody import hand_grip_angles
from drivermodel.body.planar import C_HELD, C_KD, C_KP, C_PSI, hand_positions
from drivermodel.body.regrip import HOLDING


class Hands:
    """Grip and regrip methods of ``Body`` (which sets the attributes they use)."""

    # ------------------------------------------------------------------ regrip
    @property
    def grip_states(self) -> tuple[str, ...]:
        """Per hand (right, left): ``regrip.GRIP_STATES`` ("gripped" without regrips)."""
        return tuple(h.state for h in self.regrip.hands)

    @property
    def n_regrips(self) -> int:
        """Grasps made after a release since the last reset (both hands)."""
        return sum(h.n_regrips for h in self.regrip.hands)

    def hand_rim_angles(self) -> np.ndarray:
        """[rad] each hand's rim angle in the wheel plane (0 = 3 o'clock, CCW), unwrapped.

        The hand's own position (so a free hand's too), on the branch of its rim point.
        """
        xy = self._hand_xy
        hand_positions(self.q, self._geo, xy)
        wheel = float(self.q[0])
        out = np.zeros(self.n_arms)
        for k, (x, y) in enumerate(xy.tolist()):  # plain floats: the same values, faster
            ref = self.regrip.hands[k].psi + wheel
            a = math.atan2(y, x)
            out[k] = a + 2 * math.pi * round((ref - a) / (2 * math.pi))
        return out

    def _restore_grips(self) -> None:
        """Every hand on its home rim point, every grip constraint active."""
        p = self.params
        for k, angle in enumerate(hand_grip_angles(p)):
            self._set_rim_point(k, angle)
            self._baumgarte(k, p.baumgarte_omega)
        self._set_active()

    def _set_rim_point(self, k: int, psi: float) -> None:
        """Hand k's rim point at rim angle psi [rad] on the wheel."""
        self._all_constraints[k].joint2_placement = self._rim_placement(psi)
        self._con[k, C_PSI] = psi

    def _baumgarte(self, k: int, omega: float) -> None:
        """Hand k's Baumgarte gains Kp = w^2, Kd = 2 w [rad/s] (critically damped error)."""
        kp, kd = omega**2, 2 * omega
        self._all_constraints[k].setBaumgarteCorrectorParameters(
            pin.BaumgarteCorrectorParameters(kp, kd)
        )
        self._con[k, C_KP], self._con[k, C_KD] = kp, kd

    def _rim_placement(self, psi: float) -> pin.SE3:
        r = self.params.wheel_radius
        return pin.SE3(np.eye(3), np.array([r * math.cos(psi), r * math.sin(psi), 0.0]))

    def _set_active(self) -> None:
        """The holding hands' grips into the constrained dynamics (a grip is a constraint)."""
        for k, h in enumerate(self.regrip.hands):
            self._con[k, C_HELD] = 1.0 if h.state in HOLDING else 0.0

    @property
    def constraints(self) -> list[pin.RigidConstraintModel]:
        """The Pinocchio grip constraints of the holding hands (as the step solves them)."""
        return [
            cm
            for cm, h in zip(self._all_constraints, self.regrip.hands, strict=True)
            if h.state in HOLDING
        ]

    def _update_grips(self) -> tuple[float, float, float]:
        """Regrip step at a control step: plan, release, grasp, settle; fill the controller's
        per-hand targets; return the wheel target limited to the holding hands' reach."""
        pl = self.regrip
        t, theta, rate = self.time, float(self.q[0]), float(self.v[0])
        changed = bool(pl.plan(t, theta, rate, self._goal))
        d = self._diag
        if any(h.state in ("moving", "grasping") for h in pl.hands):  # the hands' positions
            pin.forwardKinematics(self.model, d, self.q, self.v)
        for k, (fid, h) in enumerate(zip(self.hand_frames, pl.hands, strict=True)):
            if h.state not in ("moving", "grasping"):
                continue
            xy = pin.updateFramePlacement(self.model, d, fid).translation[:2]
            if h.state == "moving":
                vel = pin.getFrameVelocity(self.model, d, fid, pin.LOCAL_WORLD_ALIGNED)
                if pl.ready_to_grasp(k, t, theta, rate, xy, vel.linear[:2]):
                    psi = pl.grasp(k, t, theta, xy)
                    self._set_rim_point(k, psi)
                    self._baumgarte(k, pl.params.grasp_omega)  # a gentle closing of the grip
                    changed = True
            elif h.state == "grasping":
                rim = d.oMi[self._wheel_joint].act(self._rim_placement(h.psi)).translation
                pl.settle(k, t, math.hypot(rim[0] - xy[0], rim[1] - xy[1]))
                if h.state == "gripped":
                    self._baumgarte(k, self.params.baumgarte_omega)
                    changed = True
        if changed:
            self._set_active()
        hands = self.controller.hands
        total = max(sum(h.weight for h in pl.hands), 1e-12)
        for k, h in enumerate(pl.hands):
            free = h.state == "moving"
            # releasing / grasping: the hand's target blends from / to the wheel target and its
            # stiffness fades out / in, so it lets go of (takes on) the wheel without a tug
            w_s = pl.params.reach_bandwidth if free else h.weight
            blend = 1.0 if free else 1.0 - h.weight
            hands[k, :6] = (h.psi, blend, h.psi_rate, h.psi_acc, math.inf, w_s)
            hands[k, 6:] = (h.rho, h.rho_rate, h.rho_acc)
            if h.weight > 0.0:
                hands[k, 4] = total / h.weight  # share of the wheel = weight / total
        theta_d, rate_d, accel_d = self._target
        lo, hi = pl.wheel_limits()
        e_max = pl.params.error_max  # a saturated error: a lagging wheel is not yanked
        if not lo <= theta_d <= hi:  # wait for the regrip: hold at the reach of the holding hand
            end = min(max(theta_d, lo), hi)
            fade = min(abs(end - theta) / e_max, 1.0)  # the target's rate until near the end
            theta_d, rate_d, accel_d = end, rate_d * fade, 0.0
        err = min(max(theta_d - theta, -e_max), e_max)
        # the command changes smoothly when a limit moves (a hand lets go or takes hold):
        # error and rate feed-forward slew-limited per control step (regrip only)
        e0, r0 = self._cmd_prev
        de, dr = (
            pl.params.error_slew * self.params.control_period,
            pl.params.rate_slew * self.params.control_period,
        )
        err = min(max(err, e0 - de), e0 + de)
        rate_d = min(max(rate_d, r0 - dr), r0 + dr)
        self._cmd_prev = (err, rate_d)
        theta_d = theta + err
        self.wheel_target_limited = (theta_d, rate_d, accel_d)
        return self.wheel_target_limited

    # ------------------------------------------------------------------ diagnostics
    def grip_drifts(self) -> np.ndarray:
        """[m] per hand, the distance between its grip point and its rim point (NaN if free)."""
        d = self._diag
        pin.framesForwardKinematics(self.model, d, self.q)
        out = np.full(self.n_arms, np.nan)
        for k, (cm, h) in enumerate(zip(self._all_constraints, self.regrip.hands, strict=True)):
            if h.state in HOLDING:
                p1 = d.oMi[cm.joint1_id].act(cm.joint1_placement).translation
                p2 = d.oMi[cm.joint2_id].act(cm.joint2_placement).translation
                out[k] = float(np.linalg.norm(p1 - p2))
        return out

    def constraint_drift(self) -> float:
        """[m] largest distance between a holding hand's grip point and its rim point."""
        return float(np.nanmax(self.grip_drifts()))

    def wheel_moments(self) -> np.ndarray:
        """[N m] each muscle's moment about the wheel axis at full activation, now.

        Full activation gives joint torques tau_i = R_i (K_f,i + f_p,i); through the closed
        loop (virtual work, dq/dtheta = J_hand^-1 dx_hand/dtheta) the wheel feels
        tau_i^T J_hand^-1 r t, t the rim tangent at the hand.
        """
        m, d = self.model, self.model.createData()
        pin.computeJointJacobians(m, d, self.q)
        pin.updateFramePlacements(m, d)
        out = np.zeros(len(self.muscle_names))
        n_m = self.n_per_arm
        r = self.params.wheel_radius
        f_full = self.bank.k_f + self.bank.f_p
        for k, fid in enumerate(self.hand_frames):
            sl = slice(1 + 2 * k, 3 + 2 * k)
            jac = pin.getFrameJacobian(m, d, fid, pin.LOCAL_WORLD_ALIGNED)[:2, sl]
            pos = d.oMf[fid].translation
            t = np.array([-pos[1], pos[0]]) / math.hypot(pos[0], pos[1])
            dq_dtheta = np.linalg.solve(jac, r * t)
            ms = slice(k * n_m, (k + 1) * n_m)
            torques = -self.paths.dl_dq[ms] * f_full[ms, None]  # (n_m, 2) R_i f_i
            out[ms] = torques @ dq_dtheta
        return out
