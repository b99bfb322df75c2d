"""The one time loop of drivermodel.

Per traffic step (SUMO's step): perceive the foes -> ``n_control`` control steps, each of
``n_body`` body steps [decision, coupling, control, muscles + multibody, vehicle] -> move the
ego in SUMO -> SUMO step. The rates come from the scenario and are integer multiples of one
another (checked when the scenario is loaded; checked again here, as dm_control does, so the
loop can never run with a fractional sub-step count).
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol

from drivermodel.rates import substeps
from drivermodel.sim.recorder import LongRecorder, Recorder

if TYPE_CHECKING:  # the loop needs only their interfaces, not their imports at run time
    from drivermodel.drivers.base import Driver
    from drivermodel.polyline import Polyline
    from drivermodel.traffic.perception import CollisionRecord, PerceptionSnapshot
    from drivermodel.vehicle.vehicle import Vehicle


class Traffic(Protocol):
    """What the loop uses of the traffic (``traffic.TrafficSession`` is the one there is)."""

    ego_path: Polyline  # the ego's reference path (traces' ``path_s``, ``lateral_offset``)
    time: float  # [s] the simulation's clock

    def perceive(self) -> PerceptionSnapshot: ...

    def foe_rows(
        self,
    ) -> Sequence[tuple[str, float, float, float, float, float, float, float, str]]:
        """The road users in range but the ego, as tuples in ``FoeState``'s field order (the
        foes' recorder's rows)."""
        ...

    def move_ego(self, x_front: float, y_front: float, heading: float, speed: float) -> None: ...

    def step(self) -> None: ...

    def hand_back(self) -> bool: ...

    def collisions(self) -> Sequence[CollisionRecord]: ...


#: ego trace columns every driver produces (see the run-folder contract in docs/outputs.md)
BASE_COLUMNS = (
    "t",
    "phase",
    "x",
    "y",
    "psi",
    "front_x",
    "front_y",
    "speed",
    "accel",
    "yaw_rate",
    "lat_acc",
    "wheel_angle",
    "wheel_rate",
    "pedal",
    "path_s",
    "lateral_offset",
    "gap_foe",
    "gap_tta",
    "gap_distance",
    "judged_foe",
    "judged_tta",
    "leader_gap",
    "right_of_way",
    "go",
)
FOE_COLUMNS = ("t", "id", "x", "y", "psi", "speed", "accel", "length", "width", "movement")


@dataclass(frozen=True)
class LoopSettings:
    traffic_step: float  # [s]
    control_step: float  # [s]
    body_step: float  # [s]
    duration: float  # [s] simulated time at most (from the ego's arrival in the simulation)
    after_exit: float  # [s] simulated after the ego has left the junction
    record_every_control_step: bool = False

    def substeps(self) -> tuple[int, int]:
        """(control steps per traffic step, body steps per control step)."""
        return (
            substeps(self.traffic_step, self.control_step, "traffic_step", "control_step"),
            substeps(self.control_step, self.body_step, "control_step", "body_step"),
        )


@dataclass
class LoopOutcome:
    end_reason: str  # "exited" | "collision" | "duration"
    sim_time: float  # [s] simulated
    t_start: float  # [s] SUMO time when the loop started
    collisions: list[CollisionRecord]
    ego_collision: CollisionRecord | None
    timers: dict[str, float] = field(default_factory=dict)  # [s] wall time per stage
    n_traffic_steps: int = 0


def simulate(
    settings: LoopSettings,
    traffic: Traffic,
    vehicle: Vehicle,
    driver: Driver,
    recorder: Recorder,
    foes: LongRecorder | None,
) -> LoopOutcome:
    """Run the loop until the ego has left the junction, collided, or the duration is up."""
    n_control, n_body = settings.substeps()
    dt_c, dt_b = settings.control_step, settings.body_step
    path = traffic.ego_path
    clock = time.perf_counter
    timers = {"perceive": 0.0, "driver": 0.0, "body_vehicle": 0.0, "sumo": 0.0, "record": 0.0}
    t0 = traffic.time
    t_end = t0 + settings.duration
    t_exit: float | None = None
    end_reason = "duration"
    ego_collision = None
    n_steps = 0
    handed_back = False
    integrate = driver.integrate  # bound once: the inner loop

    def record(t: float, snap: PerceptionSnapshot) -> None:  # not after the hand-back
        st = vehicle.state
        s, offset = path.project(st.x, st.y)
        xf, yf = vehicle.front_bumper()
        # the gap in the conflicting traffic: the most critical road user that does not yield to
        # the ego (over every conflict zone, standing ones by their start forecast) ...
        first = snap.threat()
        judged = driver.gap  # ... and the one the driver judges its gap by (its stop style)
        w = driver.wheel_angle
        row = {
            "t": t,
            "phase": driver.phase,
            "x": st.x,
            "y": st.y,
            "psi": st.psi,
            "front_x": xf,
            "front_y": yf,
            "speed": math.hypot(st.vx, st.vy),
            "accel": vehicle.longitudinal_acceleration,
            "yaw_rate": st.r,
            "lat_acc": vehicle.lateral_acceleration,
            "wheel_angle": w,
            "wheel_rate": driver.wheel_rate,
            "pedal": driver.pedal,
            "path_s": s,
            "lateral_offset": offset,
            "gap_foe": first.foe_id if first is not None else "",
            "gap_tta": first.tta if first is not None else math.inf,
            "gap_distance": first.distance if first is not None else math.inf,
            "judged_foe": judged.foe_id if judged is not None else "",
            "judged_tta": driver.judged_tta,
            "leader_gap": snap.leader_gap,
            "right_of_way": snap.ego_has_right_of_way,
            "go": driver.t_go is not None,
        }
        row.update(driver.trace())
        recorder.add(row)

    t = t0
    while True:
        a = clock()
        snap = traffic.perceive() if not handed_back else None
        b = clock()
        if snap is not None:
            driver.perceive(t, snap, vehicle)
        timers["perceive"] += b - a
        timers["driver"] += clock() - b
        a = clock()
        if not settings.record_every_control_step and not handed_back:
            record(t, snap)
        if foes is not None:
            foes.extend([(t, *row) for row in traffic.foe_rows()])
        timers["record"] += clock() - a
        if ego_collision is not None or t >= t_end - 1e-9:
            break
        if t_exit is not None and t >= t_exit + settings.after_exit - 1e-9:
            break
        if handed_back:
            # SUMO drives the ego now (it has left the junction on its exit lane)
            a = clock()
            traffic.step()
            timers["sumo"] += clock() - a
            n_steps += 1
            t = traffic.time
            continue
        for k in range(n_control):
            tk = t + k * dt_c
            if settings.record_every_control_step:
                a = clock()
                record(tk, snap)
                timers["record"] += clock() - a
            a = clock()
            driver.control(tk, vehicle)
            b = clock()
            integrate(vehicle, dt_b, n_body)
            c = clock()
            timers["driver"] += b - a
            timers["body_vehicle"] += c - b
        a = clock()
        st = vehicle.state
        xf, yf = vehicle.front_bumper()
        traffic.move_ego(xf, yf, st.psi, math.hypot(st.vx, st.vy))
        traffic.step()
        timers["sumo"] += clock() - a
        n_steps += 1
        t = traffic.time
        if t_exit is None and driver.phase == "exited":
            t_exit = t
        if t_exit is not None and not handed_back:
            handed_back = traffic.hand_back()
        for col in traffic.collisions():
            if col.involves_ego:
                ego_collision = col
                end_reason = "collision"
                break
        if t_exit is not None and end_reason == "duration":
            end_reason = "exited"
    return LoopOutcome(
        end_reason=end_reason,
        sim_time=t - t0,
        t_start=t0,
        collisions=list(traffic.collisions()),
        ego_collision=ego_collision,
        timers=timers,
        n_traffic_steps=n_steps,
    )
