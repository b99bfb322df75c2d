"""The foes' bookkeeping of one session, per traffic step (pure: no libsumo).

From one junction context subscription (lane, lane position and speed of every vehicle near
the junction) ``FoeTracker.update`` derives where every road user is along its movement's
path, its acceleration (SUMO's own difference quotient), when it first stood at its stop line,
the queues on every approach lane, the road user ahead of the ego, and what the all-way-stop
arbitration sees of each foe. ``forecasts`` says when standing, queued and stopping road
users will start, and ``observations`` turns all of it into the driver's conflict
observations. A vehicle seen for the first time is registered through the session's callback
(its movement, size and violator flag come from SUMO).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any, NamedTuple

from drivermodel.traffic.arbitration import AllWayStopArbiter, FoeView
from drivermodel.traffic.perception import (
    ConflictObservation,
    FoePathState,
    PredictionParams,
    StartForecast,
    observe,
    stopping_at,
    time_from_rest,
)
from drivermodel.traffic.site import JunctionSite

#: [m] a road user that left the ego's approach lane for another movement still leads the ego
#: until its rear is this far past the stop line (their paths have parted by then)
MOUTH = 6.0


class KnownVehicle(NamedTuple):
    """What is fixed about a road user once it has been seen."""

    movement: str | None  # its movement through the junction (None: not through it)
    length: float  # [m]
    width: float  # [m]
    violator: bool  # it ignores the stop and the right of way


class Leader(NamedTuple):
    """The road user ahead of the ego on its path."""

    gap: float  # [m] bumper to bumper (inf: none)
    speed: float  # [m/s]


NO_LEADER = Leader(math.inf, 0.0)


class FoeTracker:
    """The foes' state along their paths, rebuilt every traffic step from SUMO's results."""

    def __init__(
        self,
        site: JunctionSite,
        step_length: float,
        stopped_speed: float,
        stop_line_tolerance: float,
        arbitrate: bool,
        register: Callable[[str], KnownVehicle],
    ) -> None:
        """``register(vid)`` is called once per road user when it is first seen."""
        self.site = site
        self._inv_dt = 1.0 / step_length
        self._stopped_speed = stopped_speed
        self._tolerance = stop_line_tolerance
        self._arbitrate = arbitrate
        self._register = register
        self.known: dict[str, KnownVehicle] = {}
        self.speeds: dict[str, float] = {}  # [m/s] last step's speed of every vehicle
        self.on_path: dict[str, FoePathState] = {}  # every foe on a known movement
        self.conflicting: dict[str, FoePathState] = {}  # foes on movements with conflict zones
        self.views: dict[str, FoeView] = {}  # all-way stop: what the arbiter sees of them
        self.queues: dict[str, list[str]] = {}  # approach lane -> front first, before the line
        self.arrivals: dict[str, float] = {}  # [s] foe -> first time it stood at its line
        self.leader = NO_LEADER

    def update(
        self,
        results: Mapping[str, Mapping[int, Any]],
        now: float,
        ego_s: float,
        ego_id: str,
        var_lane: int,
        var_pos: int,
        var_speed: int,
    ) -> None:
        """Rebuild from one step's subscription ``results`` (``var_*``: SUMO's variable ids)."""
        site = self.site
        on_path: dict[str, FoePathState] = {}
        conflicting: dict[str, FoePathState] = {}
        views: dict[str, FoeView] = {}
        # locals: this loop runs for every vehicle at every traffic step
        known, lanes, spans = self.known, site.lanes, site.spans
        prev_speed, speeds = self.speeds, {}
        inv_dt, arbitrate, arrivals = self._inv_dt, self._arbitrate, self.arrivals
        stopped_speed, tol = self._stopped_speed, self._tolerance
        ego_lanes, stop_lines, last_exit = site.ego_lanes, site.stop_line_s, site.last_exit
        leader_s, leader = math.inf, NO_LEADER
        same_lane, ego_line = site.same_lane, site.ego_path.stop_line_s
        queues: dict[str, list[tuple[float, str]]] = {}
        for vid, r in results.items():
            if vid == ego_id:
                continue
            info = known.get(vid)
            if info is None:
                info = known[vid] = self._register(vid)
            speed = r[var_speed]
            speeds[vid] = speed
            on_ego = ego_lanes.get(r[var_lane])
            if on_ego is not None:  # on the ego's own path: a leader if ahead of it
                s_e = on_ego.offset + on_ego.ratio * r[var_pos]
                if ego_s < s_e < leader_s:
                    leader_s, leader = s_e, Leader(s_e - info.length - ego_s, speed)
            prev = prev_speed.get(vid)
            # SUMO's own acceleration is this difference quotient (v - v_prev) / dt
            accel = 0.0 if prev is None else (speed - prev) * inv_dt
            movement = info.movement
            lane = lanes[movement].get(r[var_lane]) if movement is not None else None
            if lane is None:
                continue
            s = lane.offset + lane.ratio * r[var_pos]
            state = FoePathState(movement, s, info.length, speed, accel)
            on_path[vid] = state
            if movement in same_lane and on_ego is None:
                # from the ego's approach lane onto another movement: it leads the ego until
                # its rear is clear of the junction's mouth (stop lines aligned)
                s_e = s - stop_lines[movement] + ego_line
                if ego_s < s_e < leader_s and s_e - info.length < ego_line + MOUTH:
                    leader_s, leader = s_e, Leader(s_e - info.length - ego_s, speed)
            if movement not in spans:
                continue
            conflicting[vid] = state
            stop_line = stop_lines[movement]
            if s <= stop_line:
                queues.setdefault(r[var_lane], []).append((-s, vid))
            if vid not in arrivals and speed < stopped_speed and 0.0 <= stop_line - s <= tol:
                arrivals[vid] = now
            if not arbitrate:
                continue
            views[vid] = FoeView(
                movement,
                arrivals.get(vid),
                s > stop_line,  # in the junction
                s - info.length <= last_exit[movement],  # a zone still ahead or occupied
                info.violator,
            )
        self.speeds = speeds
        self.on_path = on_path
        self.conflicting = conflicting
        self.leader = leader
        self.queues = {lane: [vid for _, vid in sorted(q)] for lane, q in queues.items()}
        self.views = views
        if len(known) > 4 * max(16, len(results)):  # forget vehicles that left
            self.known = {k: v for k, v in known.items() if k in results}

    def in_junction(self, foe_id: str) -> bool:
        state = self.conflicting[foe_id]
        return state.s > self.site.stop_line_s[state.movement]

    def forecasts(self, pp: PredictionParams, now: float) -> dict[str, StartForecast]:
        """When each conflicting road user that stands, queues or stops at its line starts.

        Per approach lane, front first: the first road user at its stop line starts once it
        has stood ``stop_time`` (if its movement must stop) and then after ``reaction_time``;
        one queued behind starts ``queue_headway`` after the one ahead of it; a moving one
        that brakes to stop at its line (``stopping_at``) starts as if it had arrived then. A
        road user stopped inside the junction (e.g. a left turner waiting for its own gap)
        may go at any moment: it starts after ``reaction_time``. The standard deviation grows
        with the square root of the number of starts in the chain.
        """
        site, stopped_speed = self.site, self._stopped_speed
        out: dict[str, StartForecast] = {}
        for lane_vids in self.queues.values():
            prev_delay: float | None = None  # of the road user ahead on this lane
            n = 0
            for vid in lane_vids:
                movement, s, _, speed, accel = self.conflicting[vid]
                line = site.stop_line_s[movement]
                stop = pp.stop_time if site.must_stop[movement] else 0.0
                v_max, a = site.v_junction[movement], pp.start_accel
                if speed < stopped_speed:
                    arrived = self.arrivals.get(vid)
                    if prev_delay is None and arrived is not None:  # first at its line
                        delay = max(stop - (now - arrived), 0.0) + pp.reaction_time
                    elif prev_delay is None:  # standing short of the line, nobody ahead:
                        # it drives up (half accelerating, half braking), stops, then goes
                        half = time_from_rest(0.5 * (line - s), a, v_max)
                        delay = pp.reaction_time + 2.0 * half + stop
                    else:  # queued behind the road user ahead
                        delay = prev_delay + pp.queue_headway
                    s_start = s
                elif stopping_at(s, speed, accel, line):  # braking to stop at its line
                    t_stop = 2.0 * max(line - s, 0.0) / speed  # constant deceleration
                    delay = t_stop + stop + pp.reaction_time
                    if prev_delay is not None:
                        delay = max(delay, prev_delay + pp.queue_headway)
                    s_start = line
                else:  # moving on: kinematic arrival; it still leads those behind it
                    prev_delay, n = 0.0, 0
                    continue
                out[vid] = StartForecast(delay, pp.start_sd * math.sqrt(1 + n), s_start, v_max, a)
                prev_delay, n = delay, n + 1
        for vid, (movement, s, _, speed, _) in self.conflicting.items():
            if vid not in out and speed < stopped_speed and s > site.stop_line_s[movement]:
                v_max = site.v_junction[movement]
                out[vid] = StartForecast(pp.reaction_time, pp.start_sd, s, v_max, pp.start_accel)
        return out

    def observations(
        self, arbiter: AllWayStopArbiter | None, pp: PredictionParams, now: float
    ) -> list[ConflictObservation]:
        """Every conflicting foe relative to every conflict zone it has still ahead, most
        critical first.

        A foe counts as *yielding* only if it slows or stands before the zone *for the ego*:
        held by the arbitration, or (all-way stop) not ahead of the ego in the arrival order,
        or (other junctions) on a movement that does not have priority over the ego's. A foe
        with priority that waits (e.g. a left turner inside the junction waiting for its own
        gap) is not yielding: it may go at any moment.
        """
        site, stopped_speed = self.site, self._stopped_speed
        held = arbiter.held if arbiter is not None else {}
        views = self.views
        forecasts = self.forecasts(pp, now)
        obs: list[ConflictObservation] = []
        for vid, (movement, s, length, speed, accel) in self.conflicting.items():
            if arbiter is not None:
                view = views.get(vid)
                for_ego = vid in held or view is None or not arbiter.ahead_of_ego(view)
            else:
                for_ego = movement not in site.yield_to
            is_held = vid in held
            start = forecasts.get(vid)
            v_max = site.v_junction[movement]
            for zone_id, span in site.spans[movement]:
                o = observe(
                    vid,
                    zone_id,
                    span,
                    s,
                    length,
                    speed,
                    accel,
                    is_held,
                    stopped_speed,
                    for_ego,
                    start,
                    v_max,
                )
                if o is not None:
                    obs.append(o)
        obs.sort(key=lambda o: (o.tta, o.distance, o.foe_id, o.zone_id))
        return obs
