"""The baseline driver: a critical-gap decision and geometric path following.

It needs no cognition and no body and is the comparison for every other driver. It drives up
to its stop line behind any queue (``drivers.approach``), waits there for at least
``min_stop_time``, then goes as soon as it has the right of way (when
``respect_right_of_way``) and every conflicting road user that does not yield to it arrives at
its conflict zone later than the critical gap ``t_c`` (gap-acceptance after HCM 2010, ch. 19;
Raff's critical gap); a standing road user's arrival is the perception's start forecast.
It then follows the reference turn path by pure pursuit (Coulter 1992) or the two-point model
(Salvucci & Gray 2004), accelerating towards a turn speed and, past the junction, an exit speed.
"""

from __future__ import annotations

import math
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from drivermodel.drivers.approach import Approach, StopStyle, judge_gap
from drivermodel.drivers.base import DriverContext
from drivermodel.errors import register_models
from drivermodel.polyline import Polyline
from drivermodel.traffic import ConflictObservation, PerceptionSnapshot
from drivermodel.vehicle.control import (
    SpeedController,
    TwoPointSteering,
    pedal_for_acceleration,
    pure_pursuit,
)
from drivermodel.vehicle.vehicle import Vehicle


class BaselineParams(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    #: [s] critical gap t_c: HCM 2010 Exh. 19-10's base critical headway of the ego's movement
    #: in the shipped scenarios, a left turn from the stop-controlled minor road (7.1 s; set
    #: 4.1 s for a left turn from the major road, 6.5 s through and 6.2 s right from the minor)
    critical_gap: float = Field(7.1, gt=0)  # a threshold only: 1e6 never goes by the gap
    min_stop_time: float = Field(1.0, ge=0, le=600)  # [s] full stop before any go (a legal stop)
    approach_speed: float = Field(11.1, gt=0, le=60)  # [m/s] desired speed driving up
    stop_speed: float = Field(0.0, ge=0, le=10)  # [m/s] at the line: 0 full stop, > 0 rolling
    respect_right_of_way: bool = True  # at an all-way stop, wait for the turn order
    turn_speed: float = Field(6.0, gt=0, le=30)  # [m/s] target speed inside the junction
    exit_speed: float = Field(10.0, gt=0, le=30)  # [m/s] target speed after the junction
    steering: Literal["pure_pursuit", "two_point"] = "pure_pursuit"
    lookahead: float = Field(5.0, gt=0, le=50)  # [m] pure-pursuit look-ahead distance
    #: [s] experiments only: go at this time whatever the gap (e.g. to provoke a conflict)
    forced_go_time: float | None = Field(None, ge=0, le=86400)


register_models(BaselineParams)  # a bad value's message names its whole range


class BaselineDriver:
    """Critical-gap go decision + geometric path following. See the module docstring."""

    trace_columns = ("safe_gap", "target_speed")

    def __init__(self, params: BaselineParams, ctx: DriverContext) -> None:
        self.p = params
        self.ctx = ctx
        self.phase = "approaching"
        self.wheel_angle = 0.0  # [rad] steering-wheel angle command
        self.wheel_rate = 0.0  # [rad/s] its rate over the last control step
        self.pedal = -1.0  # [-1, 1] full brake while waiting
        self.t_arrive: float | None = None
        self.t_go: float | None = None
        self.t_gap_start: float | None = None
        self.accepted_gap: tuple[float, float] | None = None
        self.n_rejected = 0
        self._safe = False
        self._judged: str | None = None
        self._snapshot: PerceptionSnapshot | None = None
        self._speed = SpeedController(ctx.vehicle)
        self._two_point = TwoPointSteering(ctx.vehicle) if params.steering == "two_point" else None
        self._target_speed = 0.0
        self._path = Polyline(ctx.path_xy)
        # the critical-gap rule trusts the rules: a yielding road user never makes the gap
        self.style = StopStyle(
            approach_speed=params.approach_speed,
            stop_speed=params.stop_speed,
            min_stop_time=params.min_stop_time,
            yield_credit=math.inf,
            start_caution=0.0,
        )
        self._approach = Approach(self.style, ctx.vehicle, ctx.stop_line_s)
        self.gap: ConflictObservation | None = None  # the road user that makes the gap
        self.judged_tta = math.inf  # [s] its time to arrival as judged
        self._stop_wait = params.min_stop_time  # [s] from the arrival to a possible go

    # -- hooks -----------------------------------------------------------------------
    def perceive(self, t: float, snapshot: PerceptionSnapshot, vehicle: Vehicle) -> None:
        self._snapshot = snapshot
        if self.phase not in ("approaching", "waiting"):
            if vehicle_s(snapshot) > self.ctx.junction_exit_s and self.phase == "turning":
                self.phase = "exited"
            return
        if self.t_arrive is None and self._approach.arrived(snapshot, vehicle.state.vx):
            self.t_arrive = t
            self.phase = "waiting"
            self._stop_wait = self._approach.decision_delay(vehicle.state.vx)
        first, self.judged_tta = judge_gap(snapshot, self.style)
        self.gap = first
        judged = first.foe_id if first is not None else None
        if judged != self._judged:
            if self._judged is not None and self.t_arrive is not None:
                self.n_rejected += 1  # the road user judged before has gone by: a rejected gap
            self._judged = judged
            self.t_gap_start = t
        self._safe = all(
            c.yielding or (not c.inside and c.tta > self.p.critical_gap) for c in snapshot.conflicts
        )
        if self.t_arrive is None:
            return
        forced = self.p.forced_go_time is not None and t >= self.p.forced_go_time
        waited = t - self.t_arrive >= self._stop_wait
        row_ok = snapshot.ego_has_right_of_way or not self.p.respect_right_of_way
        if forced or (waited and row_ok and self._safe):
            self.phase = "turning"
            self.t_go = t
            if self.t_gap_start is None or self.t_gap_start < self.t_arrive:
                self.t_gap_start = self.t_arrive
            self.accepted_gap = (
                (first.tta, first.distance) if first is not None else (math.inf, math.inf)
            )

    def control(self, t: float, vehicle: Vehicle) -> None:
        snap = self._snapshot
        s = vehicle_s(snap) if snap is not None else self.ctx.stop_line_s
        if self.phase in ("approaching", "waiting"):
            v = vehicle.state.vx
            self.pedal = self._approach.pedal(s, v, self.phase == "waiting", snap)
            self._target_speed = 0.0 if self.phase == "waiting" else self.style.approach_speed
            if self.phase == "waiting" or v < 0.5:  # standing: hands keep the wheel straight
                self.wheel_angle, self.wheel_rate = 0.0, 0.0
                return
        else:
            self._target_speed = (
                self.p.turn_speed if s < self.ctx.junction_exit_s else self.p.exit_speed
            )
        if self._two_point is not None:
            delta = self._two_point.steer(vehicle.state, self._path, self.ctx.control_step)
        else:
            delta = pure_pursuit(vehicle.state, self._path, self.p.lookahead, self.ctx.vehicle)
        wheel = delta * self.ctx.vehicle.steering_ratio
        self.wheel_rate = (wheel - self.wheel_angle) / self.ctx.control_step  # [rad/s]
        self.wheel_angle = wheel
        if self.phase in ("approaching", "waiting"):
            return
        pedal = self._speed.pedal(vehicle.state.vx, self._target_speed)
        a_lead = self._approach.leader_acceleration(vehicle.state.vx, snap)
        if a_lead < math.inf:  # a road user ahead on the turn path: do not run into it
            pedal = min(pedal, pedal_for_acceleration(a_lead, self.ctx.vehicle))
        self.pedal = pedal

    def integrate(self, vehicle: Vehicle, dt: float, n: int) -> None:
        """No body: the wheel angle and the pedal hold over the control step."""
        vehicle.advance(self.wheel_angle, self.pedal, dt, n)

    def trace(self) -> dict[str, Any]:
        return {"safe_gap": self._safe, "target_speed": self._target_speed}

    def summary(self) -> dict[str, Any]:
        return {"phenotype": "baseline", "coupling": "none", "critical_gap": self.p.critical_gap}


def vehicle_s(snapshot: PerceptionSnapshot) -> float:
    """The ego's arclength along its reference path [m], as SUMO's snapshot reports it."""
    return snapshot.ego_s
