"""The body: arm(s) + steering wheel + muscles + controller, stepped by the caller's loop.

Usage (the time loop lives in ``sim/``): every control period call ``control(tau_ext)``; every
body step call ``step(dt, tau_ext)``. Between control steps the QP's activations a~ are held;
the excitations u = a~ + K_a (a~ - a) (eq 29) are re-evaluated each body step from the
current activations. A body step is one compiled call (``step.body_step_kernel``):
activation exact/exponential, fibres backward Euler, the constrained multibody
(``planar``, the Pinocchio model's dynamics written out) by semi-implicit Euler.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from drivermodel.body.constrained import ConstrainedRows, torque_maps
from drivermodel.body.control import TaskController
from drivermodel.body.hands import Hands
from drivermodel.body.multibody import arm_ik, build_model, grip_constraints, hand_grip_angles
from drivermodel.body.muscles import (
    S_L_MT,
    S_V_MT,
    MuscleBank,
    muscle_arrays,
)
from drivermodel.body.params import CONTROL_LAWS, MUSCLE_PATHS, BodyParams, check_body_params
from drivermodel.body.paths import N_TH, MusclePaths, path_table
from drivermodel.body.planar import N_CON, N_WORK, SOLVE_SCRATCH, arm_geometry
from drivermodel.body.qp import ActivationQP
from drivermodel.body.regrip import RegripParams, RegripPlanner
from drivermodel.body.step import (
    FC_A_MIN,
    FC_DAMPING,
    FC_DT,
    FC_INERTIA,
    FC_K_A,
    FC_RADIUS,
    FC_STIFFNESS,
    FC_TABLE,
    FC_TAU_ACT,
    FC_TAU_DEACT,
    IC_ACTIVATION,
    IC_N_MUSCLES,
    IC_N_POINTS,
    IC_N_SEGMENTS,
    IC_N_WRAPS,
    IC_PATHS,
    IC_TENDON,
    N_FC,
    N_IC,
    body_step_delayed,
    body_step_kernel,
)

__all__ = ["CONTROL_LAWS", "ELBOW", "LEFT", "RIGHT", "SHOULDER", "Body", "body_step_kernel"]

#: arm rows and joint columns of the (n_arms, 2) posture arrays (``q_des``, ``posture_for_wheel``)
RIGHT, LEFT = 0, 1
SHOULDER, ELBOW = 0, 1

_muscle_arrays = muscle_arrays  # the earlier private name (analysis scripts, tests)


class Body(Hands):
    """Arm(s) + steering wheel, muscles and task-space muscle control.

    The hands' grip constraints, the regrip step and the grip diagnostics: ``hands.Hands``.
    """

    def __init__(self, params: BodyParams, regrip: RegripParams | None = None) -> None:
        check_body_params(params)
        self.params = p = params
        self.model, self.hand_frames = build_model(p)  # built once; Data per consumer
        self.n_arms = 2 if p.two_hands else 1
        n_m = len(p.muscles)
        self.n_per_arm = n_m
        tags = ("r", "l")[: self.n_arms]
        self.muscle_names = tuple(f"{t}_{m.name}" for t in tags for m in p.muscles)
        arrays = muscle_arrays(p, self.n_arms)
        self.bank = MuscleBank(
            arrays, p.tendon_model, p.activation_model, p.tau_act, p.tau_deact, p.min_activation
        )
        st = self.bank.state
        self.paths = MusclePaths(p.muscles, self.n_arms, st[S_L_MT], st[S_V_MT])
        pk = self.paths.packed
        ic = np.zeros(N_IC, np.int64)
        ic[IC_TENDON], ic[IC_ACTIVATION] = self.bank.tendon, self.bank.activation_model
        ic[IC_N_MUSCLES], ic[IC_N_POINTS] = n_m, len(pk.pt_body)
        ic[IC_N_SEGMENTS], ic[IC_N_WRAPS] = len(pk.seg_a), len(pk.w_body)
        fc = np.zeros(N_FC)
        fc[FC_DT] = math.nan  # set by the first step
        fc[FC_K_A], fc[FC_TAU_ACT], fc[FC_TAU_DEACT] = p.k_a, p.tau_act, p.tau_deact
        fc[FC_A_MIN], fc[FC_DAMPING], fc[FC_STIFFNESS] = (
            p.min_activation,
            p.wheel_damping,
            p.wheel_stiffness,
        )
        fc[FC_RADIUS], fc[FC_INERTIA] = p.wheel_radius, p.wheel_inertia
        ic[IC_PATHS] = MUSCLE_PATHS[p.muscle_paths]
        if p.muscle_paths == "table":
            table, fc[FC_TABLE : FC_TABLE + N_TH] = path_table(self.paths, p.path_table_step)
        else:  # the kernel's argument (the same types), never read
            table = (np.zeros((2, 2, n_m, 4)), np.zeros((1, 1), np.uint8))
        self._fc = fc
        self._geo = arm_geometry(p, self.n_arms)  # planar: the model's dynamics, compiled
        self._con = np.zeros((self.n_arms, N_CON))  # planar: the grips, set by ``Hands``
        self._hand_xy = np.zeros((self.n_arms, 2))  # [m] scratch of ``hand_rim_angles``
        weights = arrays.f_max * arrays.l_opt if p.volume_weighted else None
        # the QP of the last control step (the constrained law's has 1 row while every hand
        # holds, 3 while one lets go or reaches: one instance per row count, in ``_qps``)
        rows = 1 if p.control_law == "constrained" else 2 * self.n_arms
        self.qp = ActivationQP(len(self.muscle_names), rows, weights, p.min_activation, p.qp_solver)
        self.controller = TaskController(self.model, self.hand_frames, p)
        self._constrained = (
            ConstrainedRows(
                self._geo,
                len(self.muscle_names),
                p.wheel_radius,
                p.wheel_inertia,
                p.wheel_damping,
                p.wheel_stiffness,
                p.k_x,
                p.k_v,
            )  # fmt: skip
            if p.control_law == "constrained"
            else None
        )
        self._qps = {rows: self.qp}  # per number of rows (the constrained law's)
        n = len(self.muscle_names)
        self._torque_maps = (  # constrained law: scratch of ``constrained.torque_maps``
            np.zeros(n),
            np.zeros(n),
            np.zeros((2 * self.n_arms, n)),
            np.zeros(2 * self.n_arms),
        )
        self.regrip = RegripPlanner(p, p.regrip, regrip or RegripParams())
        # every hand's grip as a Pinocchio constraint (the description; diagnostics, tests)
        self._all_constraints, _ = grip_constraints(self.model, p)
        self._diag = self.model.createData()  # workspace of the regrip and drift diagnostics
        self._wheel_joint = self.model.getJointId("wheel")
        self._goal = 0.0  # [rad] the wheel angle the driver is heading for (regrip planner)
        self._cmd_prev = (0.0, 0.0)
        self.wheel_target_limited = (0.0, 0.0, 0.0)  # the target after the holding hands' reach
        nq = self.model.nq
        self.q = np.zeros(nq)  # [rad] wheel, then (shoulder, elbow) per arm
        self.v = np.zeros(nq)  # [rad/s]
        self.tau = np.zeros(nq)  # [N m] applied joint torques of the last step
        self.acc = np.zeros(nq)  # [rad/s^2] joint accelerations of the last step
        self.a_tilde = np.zeros(len(self.muscle_names))  # QP activations, held
        self.qp_fallback = False
        self.time = 0.0  # [s]
        self._a_mat = np.zeros((2 * self.n_arms, len(self.muscle_names)))
        self._b_vec = np.zeros(2 * self.n_arms)
        self._delay_steps = 0
        self._ring_q = np.zeros((1, nq))
        self._ring_v = np.zeros((1, nq))
        self._ring_i = np.zeros(2, np.int64)  # the delay ring's slot, the delay in steps
        self._dt_ring: float | None = None
        self._target = (0.0, 0.0, 0.0)
        # the step kernel's arguments, bound once (all of them are updated in place)
        self._step_args = (
            ic, fc, self.q, self.v, self.a_tilde, st, self.paths.dl_dq, self.tau,
            *self.paths.kernel_blocks(), self.bank.params, table, self._geo, self._con,
            np.zeros((self.n_arms, N_WORK)), np.zeros(SOLVE_SCRATCH), self.acc,
        )  # fmt: skip
        self._kernel_args = (self._ring_q, self._ring_v, self._ring_i, *self._step_args)
        # the controller's arguments after the state and the target (updated in place)
        self._control_args = (
            self.paths.dl_dq, self.bank.k_f, self.bank.f_p, self.n_per_arm, self._a_mat,
            self._b_vec,
        )  # fmt: skip
        self.reset(0.0)

    # ------------------------------------------------------------------ state and targets
    @property
    def wheel_angle(self) -> float:
        """[rad] positive = counter-clockwise as seen by the driver (steering left)."""
        return float(self.q[0])

    @property
    def wheel_rate(self) -> float:
        """[rad/s]"""
        return float(self.v[0])

    @property
    def arm_q(self) -> np.ndarray:
        """(n_arms, 2) joint angles [rad], rows ``RIGHT``, ``LEFT``, columns ``SHOULDER``,
        ``ELBOW`` (a view of ``q``)."""
        return self.q[1:].reshape(self.n_arms, 2)

    @property
    def activations(self) -> np.ndarray:
        """Muscle activations (order of ``muscle_names``)."""
        return self.bank.a

    @property
    def excitations(self) -> np.ndarray:
        """Excitations u of the last body step (eq 29)."""
        return self.bank.u

    @property
    def q_des(self) -> np.ndarray:
        """(n_arms, 2) null-space posture targets [rad] of the last control step."""
        return self.controller.q_des

    def posture_for_wheel(self, angle: float) -> np.ndarray:
        """(n_arms, 2) joint angles [rad] with every hand on its rim point at wheel angle [rad]."""
        p = self.params
        out = np.zeros((self.n_arms, 2))
        for k, grip in enumerate(hand_grip_angles(p)):
            a = grip + angle
            target = np.array([p.wheel_radius * math.cos(a), p.wheel_radius * math.sin(a)])
            out[k] = arm_ik(p, 1 if k == 0 else -1, target)
        return out

    def reset(self, wheel_angle: float = 0.0) -> None:
        """Put the wheel at an angle [rad], the hands on the rim, at rest, in static balance."""
        self.q[0] = wheel_angle
        self.q[1:] = self.posture_for_wheel(wheel_angle).ravel()
        self.v[:] = 0.0
        self.time = 0.0
        self._target = (float(wheel_angle), 0.0, 0.0)
        self._goal = float(wheel_angle)
        self._cmd_prev = (0.0, 0.0)  # regrip: last (wheel error, rate) command
        self.regrip.reset()
        self._restore_grips()
        self.paths.update(self._q_arms(), self._v_arms())
        self.bank.reset(
            np.full(len(self.muscle_names), self.params.min_activation), self.paths.length
        )
        self._ring_i[0] = 0
        self._dt_ring = None
        self.control(0.0)
        for _ in range(3):  # start from the activations that hold the posture
            self.bank.reset(self.a_tilde, self.paths.length)
            self.control(0.0)

    def set_wheel_target(
        self, angle: float, rate: float = 0.0, accel: float = 0.0, goal: float | None = None
    ) -> None:
        """Task target: wheel angle [rad], rate [rad/s], acceleration [rad/s^2] (feed-forward).

        ``goal`` [rad]: the wheel angle the driver is heading for, which the regrip planner
        plans for (default: angle + rate * the planner's horizon).
        """
        self._target = (float(angle), float(rate), float(accel))
        self._goal = float(angle + rate * self.regrip.params.horizon if goal is None else goal)

    def set_joint_target(self, q_des: np.ndarray) -> None:
        """The paper's posture form: desired (shoulder, elbow) [rad] of the right arm.

        With the hands on the rim the loop leaves one degree of freedom, so the target becomes
        the wheel angle that puts the right hand nearest to where q_des would put it.
        """
        p = self.params
        m, frames = self.model, self.hand_frames
        q = self.q.copy()
        q[1:3] = np.asarray(q_des, float)
        d = m.createData()
        pin.framesForwardKinematics(m, d, q)
        pos = d.oMf[frames[0]].translation
        angle = math.atan2(pos[1], pos[0]) - p.grip_angle
        # unwrap to the branch nearest the current wheel angle
        angle += 2 * math.pi * round((self.q[0] - angle) / (2 * math.pi))
        self.set_wheel_target(angle, 0.0)

    # ------------------------------------------------------------------ control and step
    def _q_arms(self) -> np.ndarray:
        return self.arm_q

    def _v_arms(self) -> np.ndarray:
        return self.v[1:].reshape(self.n_arms, 2)

    def _sensed(self) -> tuple[np.ndarray, np.ndarray]:
        if self._delay_steps == 0 or self._dt_ring is None:
            return self.q, self.v
        j = (int(self._ring_i[0]) - self._delay_steps) % self._ring_q.shape[0]
        return self._ring_q[j], self._ring_v[j]

    def control(self, external_wheel_torque: float) -> None:
        """One control step: task-space CMC -> QP (``qp_solver``) -> held activations a~
        (eq 17-32)."""
        q_s, v_s = self._sensed()
        if self.regrip.enabled:
            theta_d, rate_d, accel_d = self._update_grips()
        else:
            # the error the task is given is saturated: the hand's target is a point on the rim,
            # which for a wheel error past pi would alias to the other way round the rim (the
            # wheel then turns away from its target and winds up)
            theta_d, rate_d, accel_d = self._target
            e_max, theta_s = self.params.task_error_max, float(q_s[0])
            if abs(theta_d - theta_s) > e_max:
                theta_d = theta_s + math.copysign(e_max, theta_d - theta_s)
        self.controller.compute(
            q_s, v_s, theta_d, rate_d, accel_d, external_wheel_torque, *self._control_args
        )
        if self._constrained is None:
            self.a_tilde[:] = self.qp.solve(self._a_mat, self._b_vec)
            self.qp_fallback = self.qp.fallback
            return
        # the closed chain's own rows (constrained.py): the arm torques per unit activation and
        # at zero activation (eq 5, 31), the active force linearised about the current one
        bank, (slope, offset, torque, torque0) = self.bank, self._torque_maps
        torque_maps(
            bank.a, bank.k_f, bank.v_m, bank.params, bank.f_p, self.paths.dl_dq,
            self.n_per_arm, slope, offset, torque, torque0,
        )  # fmt: skip
        releasing = tuple(h.state == "releasing" for h in self.regrip.hands)
        a_mat, b_vec = self._constrained.rows(
            q_s, v_s, self._con, (theta_d, rate_d, accel_d), external_wheel_torque,
            self.controller.hands, releasing, torque, torque0,
        )  # fmt: skip
        qp = self._qps.get(len(b_vec))
        if qp is None:
            p = self.params
            weights = self.qp.weights if p.volume_weighted else None
            qp = ActivationQP(
                len(self.muscle_names), len(b_vec), weights, p.min_activation, p.qp_solver
            )
            self._qps[len(b_vec)] = qp
        self.qp = qp
        self.a_tilde[:] = qp.solve(a_mat, b_vec)
        self.qp_fallback = qp.fallback

    @property
    def grip_force(self) -> np.ndarray:
        """[N] per hand, the grip force the last control step's activations give (the
        constrained law's prediction; 0 for a free hand; NaN under the other laws)."""
        if self._constrained is None:
            return np.full(self.n_arms, np.nan)
        return self._constrained.predicted_grip_force(self.a_tilde)

    def step(self, dt: float, external_wheel_torque: float) -> float:
        """One body step of dt [s]: excitation, activation, contraction, constrained multibody.

        ``external_wheel_torque`` [N m] on the wheel (the vehicle's self-aligning torque).
        Returns the wheel angle [rad] after the step (``wheel_angle``).
        """
        if self._dt_ring is None:
            self._init_delay(dt)
        wheel = body_step_delayed(dt, external_wheel_torque, *self._kernel_args)
        self.time += dt
        return wheel

    def step_kernel_args(self, dt: float) -> tuple:
        """The arguments of ``step.body_step_delayed`` after (dt, tau_ext), for a caller that
        runs body steps of dt [s] inside its own compiled loop (the coupled driver fuses them
        with the vehicle's, ``drivers/coupled.py``); every array is the body's own, advanced
        in place. After n such steps the caller calls ``advance_time(dt, n)``."""
        if self._dt_ring is None:
            self._init_delay(dt)
        return self._kernel_args

    def advance_time(self, dt: float, n: int) -> None:
        """The body's clock after n steps of dt [s] run through ``step_kernel_args`` (added
        step by step, as ``step`` adds it)."""
        for _ in range(n):
            self.time += dt

    def _init_delay(self, dt: float) -> None:
        self._dt_ring = dt
        self._delay_steps = int(round(self.params.delay / dt))
        size = self._delay_steps + 1
        self._ring_q = np.tile(self.q, (size, 1))
        self._ring_v = np.tile(self.v, (size, 1))
        self._ring_i[:] = (0, self._delay_steps)
        self._kernel_args = (self._ring_q, self._ring_v, self._ring_i, *self._step_args)
