"""Typed per-step perception of the foes relative to the ego's conflict zones (pure functions).

A foe's position along its movement path is its front bumper's arclength ``s`` [m]; its rear is
``s - length``. For a zone spanning ``[s_entry, s_exit]`` of the foe path:

- ``distance = max(0, s_entry - s)`` [m]; ``inside`` when the front has reached the zone and the
  rear has not left it; the foe has *passed* (no observation) once ``s - length > s_exit``;
- ``tta`` [s]: 0 inside; for a road user that will start from rest (stopped at its stop line,
  queued behind it, or slowing to stop at it), the forecast of :class:`StartForecast`: its
  start delay plus the time from standstill to the zone (``time_from_rest``); for one that
  moves, ``distance / v``, or the constant-acceleration time when it is speeding up (a car
  pulling away from its stop line); inf for a stopped road user without a forecast;
- ``tta_sd`` [s]: the standard deviation of a forecast start (0 for kinematic arrivals);
- ``time_to_clear`` [s] until its rear leaves the zone, by the same motion (inf when stopped
  without a forecast);
- ``yielding``: held for the ego by the all-way-stop arbitration, or, if it would stop for the
  ego (it does not have priority over it), still before the zone and stopped, or braking hard
  enough to stop before it (``v^2 / (2 |a|) <= distance + margin``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, NamedTuple

if TYPE_CHECKING:  # network imports config, which imports PredictionParams from here
    from drivermodel.traffic.network import FoePathSpan

YIELD_DECEL = 0.5  # [m/s^2] a foe braking at least this hard may count as yielding
YIELD_MARGIN = 1.0  # [m] stopping point may lie this far past the zone entry and still "yield"
ACCELERATING = 0.2  # [m/s^2] a moving road user speeding up at least this much keeps doing so


@dataclass(frozen=True)
class PredictionParams:
    """How the driver forecasts when a road user standing (or about to stand) at a stop line
    starts and reaches a conflict zone. The driver does not know SUMO's parameters; these are
    its expectations, each a documented choice.

    - ``stop_time`` [s]: how long a road user stays at its stop line before it may go (the
      legal full stop; SUMO's ``jmAllwayStopWait`` of the demo demand is 1 s).
    - ``reaction_time`` [s]: the least time before a stopped road user moves once it may go
      (start-up lost time; HCM's 2 s start-up lost time at signals spans reaction and
      acceleration, about 1 s of it reaction).
    - ``start_accel`` [m/s^2]: acceleration from standstill (2 m/s^2: passenger cars pulling
      away at intersections accelerate at 1.5-2.5 m/s^2, Bokare & Maurya 2017, Transp. Res.
      Procedia 25).
    - ``queue_headway`` [s]: the time each road user queued ahead of it adds to its start
      (HCM 7th ed., Exh. 21-14: 3.2 s base departure headway of the all-way-stop method's
      geometry group 1).
    - ``start_sd`` [s]: the standard deviation of the start time of the first road user in a
      queue; it grows with the square root of the number queued ahead (independent headways).
    """

    stop_time: float = 1.0  # [s]
    reaction_time: float = 1.0  # [s]
    start_accel: float = 2.0  # [m/s^2]
    queue_headway: float = 3.2  # [s]
    start_sd: float = 0.5  # [s]

    def __post_init__(self) -> None:
        for name in ("stop_time", "reaction_time", "queue_headway", "start_sd"):
            if not 0.0 <= getattr(self, name) < math.inf:
                raise ValueError(f"PredictionParams.{name} = {getattr(self, name)}: expected >= 0")
        if not 0.0 < self.start_accel < math.inf:
            raise ValueError(f"PredictionParams.start_accel = {self.start_accel}: expected > 0")


class StartForecast(NamedTuple):
    """When a road user that is standing, queued or stopping will move off, and from where."""

    delay: float  # [s] from now until it moves off
    sd: float  # [s] standard deviation of that delay
    s_start: float  # [m] path arclength of its front when it moves off
    v_max: float  # [m/s] the speed it accelerates to (its movement's speed limit)
    accel: float  # [m/s^2] its acceleration from standstill


def time_from_rest(distance: float, accel: float, v_max: float) -> float:
    """[s] to cover ``distance`` [m] from standstill at ``accel`` [m/s^2] up to ``v_max`` [m/s]:
    sqrt(2 d / a) while accelerating, then at v_max (d = a t^2 / 2, then d = v t)."""
    if distance <= 0.0:
        return 0.0
    d_acc = v_max * v_max / (2.0 * accel)
    if distance <= d_acc:
        return math.sqrt(2.0 * distance / accel)
    return v_max / accel + (distance - d_acc) / v_max


def time_with_accel(distance: float, v0: float, accel: float, v_max: float) -> float:
    """[s] to cover ``distance`` [m] from speed ``v0`` [m/s] > 0 at ``accel`` [m/s^2] > 0 up
    to ``v_max`` [m/s] (d = v0 t + a t^2 / 2 while below v_max, then d = v_max t)."""
    if distance <= 0.0:
        return 0.0
    if v0 >= v_max:
        return distance / v0
    d_acc = (v_max * v_max - v0 * v0) / (2.0 * accel)
    if distance <= d_acc:
        return (math.sqrt(v0 * v0 + 2.0 * accel * distance) - v0) / accel
    return (v_max - v0) / accel + (distance - d_acc) / v_max


def stopping_at(
    s_front: float, speed: float, accel: float, stop_line_s: float, margin: float = YIELD_MARGIN
) -> bool:
    """Whether a road user ``stop_line_s - s_front`` [m] before its stop line is braking hard
    enough to stop at it (v^2 / (2 |a|) <= distance + margin): visible in its kinematics."""
    d = stop_line_s - s_front
    return d >= -margin and accel <= -YIELD_DECEL and speed * speed / (2.0 * -accel) <= d + margin


class ConflictObservation(NamedTuple):
    """One foe relative to one conflict zone of the ego's path (immutable; a NamedTuple
    because dozens are built per traffic step)."""

    foe_id: str
    zone_id: str
    distance: float  # [m] to the zone entry along the foe path, 0 if inside
    tta: float  # [s] time to arrival at the zone entry, inf if stopped, 0 if inside
    time_to_clear: float  # [s] until the foe's rear leaves the zone, inf if stopped
    speed: float  # [m/s]
    stopped: bool
    yielding: bool
    inside: bool
    tta_sd: float = 0.0  # [s] standard deviation of a forecast arrival (0: kinematic)
    forecast: bool = False  # tta comes from a start forecast (stopped, queued or stopping)


@dataclass(frozen=True)
class PerceptionSnapshot:
    """What the driver can know about the junction at one traffic step."""

    time: float  # [s] SUMO time
    ego_s: float  # [m] ego front bumper arclength along its TurnPath
    ego_at_stop_line: bool  # front bumper within the stop-line tolerance behind the line
    ego_has_right_of_way: bool  # by the junction's rules; an input to the decision, not a "go"
    conflicts: tuple[ConflictObservation, ...]  # sorted by tta (then distance)
    #: [m] bumper-to-bumper gap to the road user ahead of the ego on its own path (inf: none)
    leader_gap: float = math.inf
    leader_speed: float = 0.0  # [m/s] that road user's speed (0 if none)

    def first_conflict(self) -> ConflictObservation | None:
        """The observation with the smallest time to arrival, or None."""
        return self.conflicts[0] if self.conflicts else None

    def threat(self) -> ConflictObservation | None:
        """The most critical road user that does not yield to the ego: the smallest
        (forecast) time to arrival over every conflict zone of the turn, or None."""
        return next((o for o in self.conflicts if not o.yielding), None)


class FoePathState(NamedTuple):
    """A foe on its movement path (the geometry the conflict zones are measured on)."""

    movement: str  # Movement.id, e.g. "E2C->C2W"
    s: float  # [m] front bumper arclength along the movement's full path (from the approach start)
    length: float  # [m]
    speed: float  # [m/s]
    accel: float  # [m/s^2]


@dataclass(frozen=True)
class FoeState:
    """A foe vehicle for recording; position is the vehicle's centre."""

    id: str
    x: float  # [m] centre
    y: float  # [m] centre
    heading: float  # [rad] 0 = east, counter-clockwise positive
    speed: float  # [m/s]
    accel: float  # [m/s^2]
    length: float  # [m]
    width: float  # [m]
    movement: str = ""  # "<approach>-><exit>" through the junction ("" if not through it)


@dataclass(frozen=True)
class CollisionRecord:
    """A collision reported by SUMO (first report of each vehicle pair)."""

    time: float  # [s]
    collider: str
    victim: str
    type: str  # SUMO's collision type, e.g. "collision", "frontal", "side", "junction"
    lane: str
    involves_ego: bool


def observe(
    foe_id: str,
    zone_id: str,
    span: FoePathSpan,
    s_front: float,
    length: float,
    speed: float,
    accel: float,
    held: bool,
    stopped_speed: float,
    for_ego: bool = True,
    start: StartForecast | None = None,
    v_max: float = math.inf,
) -> ConflictObservation | None:
    """Observation of a foe at path arclength ``s_front`` [m] for one zone; None if passed.

    ``for_ego``: a stop or braking before the zone would be for the ego (the foe does not have
    priority over it); if False only ``held`` makes the foe yielding. ``start``: the forecast
    of its start if it stands, queues or stops at its stop line (see the module docstring);
    ``v_max`` [m/s] the speed a road user speeding up accelerates to.
    """
    rear = s_front - length
    if rear > span.s_exit:
        return None
    inside = s_front >= span.s_entry
    distance = 0.0 if inside else span.s_entry - s_front
    stopped = speed < stopped_speed
    moving = not stopped
    tta_sd = 0.0
    to_exit = span.s_exit - rear  # [m] its rear's way out of the zone
    if start is not None and not inside:
        # starts from rest at s_start after the delay (eq: d = a t^2 / 2 up to v_max)
        d0 = span.s_entry - start.s_start
        tta = start.delay + time_from_rest(d0, start.accel, start.v_max)
        time_to_clear = start.delay + time_from_rest(
            d0 + span.s_exit - span.s_entry + length, start.accel, start.v_max
        )
        tta_sd = start.sd
    elif moving and accel >= ACCELERATING and speed < v_max:
        tta = 0.0 if inside else time_with_accel(distance, speed, accel, v_max)
        time_to_clear = time_with_accel(to_exit, speed, accel, v_max)
    else:
        tta = 0.0 if inside else (distance / speed if moving else math.inf)
        time_to_clear = to_exit / speed if moving else math.inf
    braking_to_stop = (
        accel <= -YIELD_DECEL and speed * speed / (2.0 * -accel) <= distance + YIELD_MARGIN
    )
    yielding = held or (for_ego and not inside and (stopped or braking_to_stop))
    return ConflictObservation(
        foe_id,
        zone_id,
        distance,
        tta,
        time_to_clear,
        speed,
        stopped,
        yielding,
        inside,
        tta_sd,
        start is not None and not inside,
    )
