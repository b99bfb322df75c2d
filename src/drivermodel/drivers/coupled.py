"""The coupled driver: a drift-diffusion decision and a muscle-driven arm, coupled both ways.

Goldfarb et al., section IV. While the ego waits at its stop line the decision process
(``cognition``) is fed, every control step, the gap of the first conflicting road user from
SUMO's perception snapshot. Two coupling paths join it to the arm (``body``):

- cognition -> body: the go signal g = clip((x' - x_on) / (x_full - x_on), 0, 1), a truncated
  linear function of the decision variable (x' below), sets the arm's task target. In the path
  form (default) the target is the steering-wheel angle that a preview steering model (pure
  pursuit, Coulter 1992) needs for the turn path, scaled by g before the go (a preparatory
  turn of the wheel) and in full after it; g also sets the speed the driver turns at
  (``v_min`` .. ``v_max``): the turn's *intensity*. In the paper's posture form the target is
  one of three shoulder / elbow postures (low / medium / high) chosen by the magnitude of x'.
- body -> cognition: drift += k_couple (sum of the activations of the left-turn muscles -
  sum of the right-turn muscles). Which muscles turn the wheel left follows from the sign of
  each muscle's moment about the wheel axis at the neutral posture (``Body.wheel_moments``),
  not from a list. The difference at rest (the muscles that hold the arm against gravity) is
  subtracted by default (``subtract_rest``), so that the coupling carries what the arm *does*;
  set it false for the paper's literal form.

Choices that make the paper's Fig 9-10 findings possible (each measured; the paper gives no
values). With the paper's literal form (x in absolute units, x_full = 1.5, the live gap after
the go, k_couple 0.5 / 2.5) the go signal reached 1 within ~0.1 s of the go for every
phenotype, because the post-go drift is 2-15 /s, and the coupling drift (0.02-0.9 /s) was
negligible beside it: every preset turned identically.

1. ``go_reference = "bound"``: x' = x / b_go, the decision variable in units of the driver's
   own bound, latched at the go (before the go, the current bound). A drift-diffusion model is
   unchanged when x, b, A and c are scaled together, so only x / b compares across phenotypes;
   an absolute threshold would make "intensity" a property of the bound's units.
   ``x_on = 1`` (the go bound: no intensity before the commitment, so no preparatory wheel
   turn, and the coupling acts on the movement, not on the choice). ``x_full = 55`` (bounds)
   is calibrated, the one free parameter fitted to the findings: on an empty road (gap at
   its cap, post-go drift 13-15 /s, x' rising 11 (conservative) to 21 (aggressive) bounds/s)
   the aggressive driver reaches full intensity about a third into the ~5.5 s turn and the
   conservative one near its end; at a gap that just passes (drift 1-4 /s) neither may. A
   sweep on seeds 100-107 and 6 (x_full 3, 8, 10, 15, 25, 45, 55, 70): up to 45 the go
   signal saturates early for every driver, strong and weak turn alike and conservative
   (K_a 0.5) swings a few mm wider than aggressive (K_a 2.0); at 55 the three findings hold
   on every one of those seeds, aggressive-strong's time at g = 1 being 2.2x
   conservative-strong's (mean); at 70 the ratio is 5x and the turns are slow.
2. ``evidence_after_go = "accepted"``: after the go the decision process is fed the gap the
   driver accepted (latched): it executes the manoeuvre it committed to rather than re-judging
   it. With the live first-conflict gap, whose TTA falls at 1 s/s as the foe comes, the
   post-go drift went negative (mean -7 /s measured), the go signal fell to 0 and every driver
   crawled across the major road at ``v_min`` (turns of 11-12 s): an abort / hesitation
   model that the paper does not describe. "live" remains selectable.
3. ``COUPLING`` weak 2, strong 10 [1/s per unit activation]: the left-minus-right activation
   difference during a turn is 0.05-0.3, so strong coupling adds 0.5-2.5 /s, comparable with
   the post-go gap drift at an acceptable gap, weak a fifth of that. It is positive feedback:
   the left-turn muscles' work raises x, hence g, hence the turn speed and the wheel rate,
   hence the work.
4. Intensity -> swing width: the speed the driver turns at, through the arm's tracking lag and
   the car's dynamics (measured on the two-way stop's left turn, R ~ 12 m: max outward offset
   0.16 m at 2.5 m/s, 0.33 m at 7 m/s). Nothing sets the swing directly.

What this does not give (measured, see the tests and the issue report): when no conflicting
road user is moving at the go (an empty road: the gap is capped, drift 11-15 /s) every preset
saturates within ~2 s, strong and weak coupling then swing alike, and conservative (gentler
excitations, K_a 0.5) swings ~6 mm wider than aggressive (K_a 2.0); a conservative driver who
waits for a much larger gap gets more evidence and so can turn more intensely than an
aggressive one who took a small gap.

Presets combine a decision phenotype (``cognition.phenotypes``), a neuromechanical phenotype
(``coupled_params.BODY_PHENOTYPES``) and a coupling strength: ``"<phenotype>-<coupling>"``,
e.g. ``"aggressive-strong"``; every field is overridable one by one in ``[driver.params]``.
The summary adds ``time_at_max_intensity`` [s] (g = 1 while turning inside the junction);
the swing is the run metrics' ``swing_out`` (``drivermodel.metrics.manoeuvre``).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from drivermodel.body.body import ELBOW, RIGHT, SHOULDER, Body
from drivermodel.cognition import DecisionProcess, GapEvidence, get_phenotype
from drivermodel.drivers.approach import Approach, judge_gap
from drivermodel.drivers.base import DriverContext
from drivermodel.drivers.coupled_params import CoupledParams
from drivermodel.drivers.fused_steps import body_vehicle_steps
from drivermodel.drivers.qp_spells import COLUMNS as SPELL_COLUMNS
from drivermodel.drivers.qp_spells import FallbackSpells
from drivermodel.drivers.steering_preview import CurvaturePreview
from drivermodel.errors import InputError
from drivermodel.polyline import Polyline
from drivermodel.traffic import ConflictObservation, PerceptionSnapshot
from drivermodel.vehicle.control import SpeedController, pedal_for_acceleration, pure_pursuit
from drivermodel.vehicle.vehicle import Vehicle, check_inputs

GOAL_LAG = 0.3  # [rad] a wheel lagging its target more than this plans the regrips for it
V_CAP_MIN = 0.5  # [m/s] the speed cap never goes below a crawl
LAG_STOP = 2.0  # [rad] wheel lag at which the turn speed is down to V_CAP_MIN
PLAN_EVERY = 5  # control steps per update of the regrip goal and the speed cap


class CoupledDriver:
    """Decision (DDM) + body (muscle arm) + the two coupling paths. See the module docstring."""

    def __init__(self, params: CoupledParams, ctx: DriverContext) -> None:
        self.p = params
        self.ctx = ctx
        phen = get_phenotype(params.phenotype_name, **params.cognition)
        self.phenotype = phen
        self.ddm = DecisionProcess(phen.to_model(), ctx.rng)
        ratio = (params.arm_control_period or ctx.control_step) / ctx.control_step
        if ratio < 1.0 - 1e-9 or abs(ratio - round(ratio)) > 1e-9 * ratio:
            raise InputError(
                None,
                "driver.params.arm_control_period",
                params.arm_control_period,
                f"a whole multiple of the control step ({ctx.control_step} s)",
            )
        self._n_arm = round(ratio)  # control steps per arm (QP) control step
        self._i_arm = 0
        self.body = Body(params.body_params(ctx.control_step * self._n_arm))
        self.body.reset(0.0)
        self.k = params.k
        moments = self.body.wheel_moments()
        self.left = moments > 0.0  # turning the wheel counter-clockwise: a left turn
        self.right = moments < 0.0
        self._lr_weights = self.left.astype(float) - self.right.astype(float)  # +1 / -1 / 0
        self.rest_difference = self._activation_difference() if params.subtract_rest else 0.0
        names = self.body.muscle_names
        self.trace_columns = (
            "dv",
            "drift",
            "coupling_drift",
            "bound_upper",
            "bound_lower",
            "go_signal",
            "x_rel",
            "attending",
            "wheel_target",
            "q_shoulder",
            "q_elbow",
            "q_des_shoulder",
            "q_des_elbow",
            "qp_fallback",
            *SPELL_COLUMNS,
            *(f"act_{n}" for n in names),
            *self._grip_columns(),
        )
        self._act_columns = tuple(f"act_{n}" for n in names)
        self.phase = "approaching"
        self.pedal = -1.0
        self.t_arrive: float | None = None
        self.t_go: float | None = None
        self.t_gap_start: float | None = None
        self.accepted_gap: tuple[float, float] | None = None
        self.n_rejected = 0
        self.go_signal = 0.0
        self.coupling_drift = 0.0
        self.wheel_target = 0.0
        self.n_fallback = 0
        self._spells = FallbackSpells(ctx.control_step * self._n_arm)  # for control_lost
        self._b_go: float | None = None  # [-] the decision bound at the go (latched)
        self.x_rel = 0.0  # [-] decision variable in go_reference units
        self._evidence = GapEvidence(math.inf, math.inf)
        self._first: Any = None
        self._path = Polyline(ctx.path_xy)
        self.time_at_max = 0.0  # [s] with the go signal at 1 while turning in the junction
        self._speed = SpeedController(ctx.vehicle)
        self._sat = 0.0
        self._s = ctx.stop_line_s
        self._turn_wheel = self._largest_turn_wheel_angle()
        self._t_first_conflict: float | None = None
        self._first_gap_id: str | None = None
        self._go_gap_id: str | None = None
        self._gap_id: str | None | object = object()
        self._t_gap: float | None = None
        self.style = params.stop_style
        self._approach = Approach(self.style, ctx.vehicle, ctx.stop_line_s)
        self._snapshot: PerceptionSnapshot | None = None
        self._stop_wait = self.style.min_stop_time  # [s] from the arrival to the decision
        self.gap: ConflictObservation | None = None  # the road user that makes the gap
        self.judged_tta = math.inf  # [s] its time to arrival as judged (credit, caution)
        self._threat: ConflictObservation | None = None
        self._preview = (
            CurvaturePreview(self._path, ctx.vehicle) if params.steering == "preview" else None
        )
        self._v_cap = math.inf  # [m/s] preview form: the speed the arms can steer at
        self._goal_ahead = 0.0  # [rad] preview form: the wheel angle the path needs next
        self._i_preview = 0

    # ---------------------------------------------------------------------- outputs
    @property
    def wheel_angle(self) -> float:
        """[rad] the steering-wheel angle (the body's, after its last step)."""
        return self.body.wheel_angle

    @property
    def wheel_rate(self) -> float:
        """[rad/s] the steering-wheel rate now (no side effect: read when recorded)."""
        return self.body.wheel_rate

    # ---------------------------------------------------------------------- helpers
    def _activation_difference(self) -> float:
        """Sum of left-turn minus right-turn muscle activations (one dot product)."""
        return float(self._lr_weights @ self.body.activations)

    def _largest_turn_wheel_angle(self) -> float:
        """[rad] the largest steering-wheel angle the reference path's curvature needs."""
        kappa = np.nanmax(np.abs(self._path.curvature())) if len(self.ctx.path_xy) > 2 else 0.0
        delta = math.atan(self.ctx.vehicle.wheelbase * float(kappa))  # kinematic bicycle
        return delta * self.ctx.vehicle.steering_ratio

    # ---------------------------------------------------------------------- hooks
    def perceive(self, t: float, snapshot: PerceptionSnapshot, vehicle: Vehicle) -> None:
        self._s = snapshot.ego_s
        self._snapshot = snapshot
        first, tta = judge_gap(snapshot, self.style)
        self._first = first
        self._threat = snapshot.threat()  # the gap in the traffic (what a go accepts)
        if self.t_go is None:
            self.gap, self.judged_tta = first, tta
        if first is None:
            ev = GapEvidence(math.inf, math.inf, snapshot.ego_has_right_of_way, None)
        else:
            ev = GapEvidence(
                min(tta, self.p.tta_horizon),
                min(first.distance, self.p.distance_horizon),
                snapshot.ego_has_right_of_way,
                first.foe_id,
            )
        if self.t_go is None or self.p.evidence_after_go == "live":
            self._evidence = ev
        if self.phase == "turning" and snapshot.ego_s > self.ctx.junction_exit_s:
            self.phase = "exited"
        if self.phase == "turning" and self.go_signal >= 1.0:
            self.time_at_max += self.ctx.traffic_step
        if self.t_arrive is None and self._approach.arrived(snapshot, vehicle.state.vx):
            self.t_arrive = t
            self.phase = "waiting"
            self._stop_wait = self._approach.decision_delay(vehicle.state.vx)
            self.ddm.reset(t + self._stop_wait)
            self._gap_id = object()

    def _deciding(self, t: float) -> bool:
        if self.t_arrive is None or t < self.t_arrive + self._stop_wait:
            return False
        if self.p.decision_start == "first_conflict" and self._t_first_conflict is None:
            if self._first is None:
                return False
            self._t_first_conflict = t
            self._first_gap_id = self._first.foe_id
            self.ddm.reset(t)
        return True

    def control(self, t: float, vehicle: Vehicle) -> None:
        p = self.p
        if self._deciding(t):
            if self.phase == "waiting" and self._evidence.gap_id != self._gap_id:
                self._gap_id = self._evidence.gap_id
                self._t_gap = t  # the decision process restarts for a new gap
            self.coupling_drift = self.k * (self._activation_difference() - self.rest_difference)
            self.ddm.step(t, self.ctx.control_step, self._evidence, self.coupling_drift)
            x = self.ddm.x
            self.n_rejected = self.ddm.n_rejected
            if self.phase == "waiting" and self.ddm.go:
                self._b_go = self.ddm.upper
                self.phase = "turning"
                self.t_go = self.ddm.t_go
                self.t_gap_start = self._t_gap
                f = self._threat  # the gap accepted: the most critical non-yielding road user
                self._go_gap_id = self._evidence.gap_id
                self.accepted_gap = (f.tta, f.distance) if f is not None else (math.inf, math.inf)
            if p.go_reference == "bound":
                b = self._b_go if self._b_go is not None else self.ddm.upper
                x = x / b if math.isfinite(b) and b > 0.0 else 0.0
            self.x_rel = x
            self.go_signal = min(max((x - p.x_on) / (p.x_full - p.x_on), 0.0), 1.0)
        g = self.go_signal
        state = vehicle.state
        if p.target == "path" and self._preview is not None:
            self._steer_preview(state, g)
        elif p.target == "path":
            need = (
                pure_pursuit(state, self._path, p.lookahead, self.ctx.vehicle)
                * self.ctx.vehicle.steering_ratio
            )
            target = need if self.phase != "waiting" else g * need
            if self.phase == "approaching" and state.vx < 0.5:
                target = 0.0  # standing in a queue: the wheel stays straight
            # no wind-up: the target leads the wheel by at most what the arms are given
            # (body.task_error_max), not by what a car that has left its path would need
            lead, wheel = self.body.params.task_error_max, self.body.wheel_angle
            self.wheel_target = min(max(target, wheel - lead), wheel + lead)
            self.body.set_wheel_target(self.wheel_target)
        else:
            r = abs(self.x_rel) / p.x_full  # the decision's magnitude (go_reference units)
            level = p.posture_levels[0 if r < 1 / 3 else (1 if r < 2 / 3 else 2)]
            self.wheel_target = level * self._turn_wheel
            self.body.set_joint_target(self.body.posture_for_wheel(self.wheel_target)[RIGHT])
        if self._i_arm % self._n_arm == 0:  # the arm's controller at its own rate
            self.body.control(self._sat)
            self._spells.solved(t, self.body.qp_fallback)
            if self.body.qp_fallback:
                self.n_fallback += 1
        self._i_arm += 1
        if self.phase in ("approaching", "waiting"):
            self.pedal = self._approach.pedal(
                self._s, state.vx, self.phase == "waiting", self._snapshot
            )
        else:
            inside = self._s < self.ctx.junction_exit_s
            v = p.v_min + g * (p.v_max - p.v_min) if inside else p.exit_speed
            pedal = self._speed.pedal(state.vx, min(v, self._v_cap))
            a_lead = self._approach.leader_acceleration(state.vx, self._snapshot)
            if a_lead < math.inf:  # a road user ahead on the turn path: do not run into it
                pedal = min(pedal, pedal_for_acceleration(a_lead, self.ctx.vehicle))
            self.pedal = pedal

    def _steer_preview(self, state: Any, g: float) -> None:
        """Issue 12: wheel target from the path's curvature, the regrip goal, the speed cap."""
        p, vp = self.p, self.ctx.vehicle
        v = max(float(state.vx), 0.5)  # [m/s] (the preview shrinks to 0.5 m/s at a standstill)
        delta, s = self._preview.road_wheel(state, v * p.preview_time, p.k_lateral, p.k_heading)
        need = delta * vp.steering_ratio
        waiting = self.phase == "waiting"
        self.wheel_target = g * need if waiting else need
        rate = 0.0 if waiting else self._preview.wheel_rate(s + v * p.preview_time, v)
        window = max(v, p.v_min) * p.goal_time + p.lookahead
        self._i_preview += 1
        if self._i_preview % PLAN_EVERY == 1:  # the look-ahead plans, at 1/PLAN_EVERY the rate
            self._goal_ahead = self._preview.goal(s, window)
            cap = self._preview.speed_cap(s, window, p.wheel_rate_max)
            # and slower while the wheel lags its target (the driver waits for the hands)
            lag = abs(self.wheel_target - self.body.wheel_angle)
            slow = min(max((LAG_STOP - lag) / (LAG_STOP - GOAL_LAG), 0.0), 1.0)
            self._v_cap = max(cap * slow, V_CAP_MIN)
        goal = self.wheel_target
        if not waiting and abs(goal - self.body.wheel_angle) < GOAL_LAG:
            goal = self._goal_ahead  # the wheel keeps up: plan for the angle the path needs next
        self.body.set_wheel_target(self.wheel_target, rate, goal=goal)

    def _grip_columns(self) -> tuple[str, ...]:
        """Per-hand grip state ("gripped", "releasing", "moving", "grasping") and rim angle."""
        tags = ("r", "l")[: self.body.n_arms]
        return (*(f"grip_{t}" for t in tags), *(f"rim_angle_{t}" for t in tags))

    def body_step(self, dt: float, self_aligning_torque: float) -> float:
        """Advance the body one step against the tyres' self-aligning torque [N m]; return
        the steering-wheel angle [rad]."""
        self._sat = self_aligning_torque
        return self.body.step(dt, self_aligning_torque)

    def integrate(self, vehicle: Vehicle, dt: float, n: int) -> None:
        """The body and the vehicle together at every body step: the wheel the arms turn
        steers the car, whose self-aligning torque loads the wheel. The n steps run in one
        compiled call (``fused_steps.body_vehicle_steps``), the same steps as n of
        ``body_step`` then ``vehicle.step``."""
        args = self.body.step_kernel_args(dt)
        k, s, o = vehicle.kernel_arrays(dt)
        pedal = float(self.pedal)
        done, fed, wheel = body_vehicle_steps(n, dt, float(o[5]), pedal, k, s, o, *args)
        self.body.advance_time(dt, min(done + 1, n))
        if n > 0:
            self._sat = fed
        if done < n:  # the body's wheel angle (or the pedal) is not a number
            check_inputs(wheel, pedal)

    def trace(self) -> dict[str, Any]:
        b = self.body
        q_des, q_arm = b.q_des, b.arm_q
        row = {
            "dv": self.ddm.x,
            "drift": self.ddm.drift,
            "coupling_drift": self.coupling_drift,
            "bound_upper": self.ddm.upper,
            "bound_lower": self.ddm.lower,
            "go_signal": self.go_signal,
            "x_rel": self.x_rel,
            "attending": self.ddm.attending,
            "wheel_target": self.wheel_target,
            "q_shoulder": float(q_arm[RIGHT, SHOULDER]),  # [rad] the right arm's
            "q_elbow": float(q_arm[RIGHT, ELBOW]),
            "q_des_shoulder": float(q_des[RIGHT, SHOULDER]),
            "q_des_elbow": float(q_des[RIGHT, ELBOW]),
            "qp_fallback": b.qp_fallback,
        }
        row["qp_fallback_spell"], row["qp_fallback_spell_start"] = self._spells.sample()
        row.update(zip(self._act_columns, b.activations.tolist(), strict=True))
        tags = ("r", "l")[: b.n_arms]
        for t, state, rim in zip(tags, b.grip_states, b.hand_rim_angles(), strict=True):
            row[f"grip_{t}"] = state  # regrip state of the hand (body/regrip.py)
            row[f"rim_angle_{t}"] = float(rim)  # [rad] hand's rim angle, 0 = 3 o'clock, CCW
        return row

    def summary(self) -> dict[str, Any]:
        return {
            "phenotype": self.p.phenotype_name,
            "coupling": self.p.coupling_name,
            "k_couple": self.k,
            "preset": self.p.preset,
            "target_form": self.p.target,
            "n_qp_fallback": self.n_fallback,
            "n_regrips": self.body.n_regrips,
            "time_at_max_intensity": self.time_at_max,
            "t_first_conflict": self._t_first_conflict,
            # the go was a response to the first road user judged (the experiment's car)
            "go_on_first_gap": self.t_go is not None
            and self._first_gap_id is not None
            and self._go_gap_id == self._first_gap_id,
            "left_turn_muscles": [
                n for n, m in zip(self.body.muscle_names, self.left, strict=True) if m
            ],
        }
