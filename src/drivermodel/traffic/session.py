"""TrafficSession: one SUMO simulation of a run (start, SUMO's steps, what it reads).

libsumo runs one simulation per process, so at most one session may be open at a time; a
second ``start`` raises instead of silently replacing the first simulation.

Per traffic step the caller does ``move_ego`` (the driven pose) -> ``step`` -> ``perceive``.

The session starts SUMO and owns the order of its commands; each responsibility is its own
part, which the session calls:

- ``ego.SumoEgo``: the ego's insertion, its moves (``moveToXY``), its hand-back to SUMO and
  where it is along its path;
- ``road_users.RoadUsers``: SUMO's own road users as the session scripts them: the violators'
  speed mode (drawn once per foe when it is first seen), the gap-acceptance trial car;
- ``holds.AllWayStopHolds``: the all-way stop's order (``arbitration``) applied: foes held at
  their stop line for the ego, released to SUMO;
- ``site.JunctionSite`` (the static junction, read from the network once) and
  ``foes.FoeTracker`` (the foes' bookkeeping and the driver's observations), both pure.

Right of way (``PerceptionSnapshot.ego_has_right_of_way``, an input to the driver's decision):

- all-way stop: first come, first served including the ego (``arbitration``); foes that
  arrive after the ego are held at their stop line until it has cleared their conflict zones,
  except violators; a hesitant ego loses its turn after ``courtesy_timeout``;
- two-way stop and priority junction: the junction's request table (netconvert's
  ``response``) says which foe movements the ego's movement yields to; the ego has the right
  of way when it has stopped at its line (stop sign only) and no foe on such a movement is in
  a conflict zone or will reach one within ``priority_horizon``. SUMO's foes yield to the ego
  by their own junction logic.

``step`` reads one junction context subscription (lane, lane position and speed of every
vehicle within ``perception_range``; positions come from the lane geometry) and SUMO's
collisions; vehicles leave the subscription by themselves, nothing is ever removed, so there
is nothing to unsubscribe. Collisions are recorded (``--collision.action warn``), never
resolved by SUMO.
"""

from __future__ import annotations

import math
import shutil
import tempfile
from pathlib import Path

import numpy as np

from drivermodel.traffic import sumo, sumo_setup
from drivermodel.traffic.config import TrafficConfig, exit_edge
from drivermodel.traffic.ego import EGO_ID, STOP_LINE_SETBACK, SumoEgo
from drivermodel.traffic.foes import FoeTracker
from drivermodel.traffic.holds import AllWayStopHolds
from drivermodel.traffic.network import ConflictZone, TurnPath
from drivermodel.traffic.perception import (
    CollisionRecord,
    FoePathState,
    FoeState,
    PerceptionSnapshot,
)
from drivermodel.traffic.road_users import TRIAL_ID, RoadUsers
from drivermodel.traffic.site import JunctionSite, junction_site

__all__ = ["EGO_ID", "STOP_LINE_SETBACK", "TRIAL_ID", "TrafficSession"]

NOT_RUNNING = "TrafficSession is not running (start() it, or it was closed)"


class TrafficSession:
    """One SUMO simulation of the intersection with an externally driven ego.

    Use as a context manager or call ``start()`` and ``close()`` (idempotent).
    """

    def __init__(self, config: TrafficConfig, rng: np.random.Generator) -> None:
        """``rng`` seeds the session's own draws (which foes violate the stop): a child
        generator is spawned from it, so the caller's stream is not advanced by traffic."""
        self.config = config
        rng_traffic = rng.spawn(1)[0]
        self._started = False
        self._closed = False
        self._tmp: str | None = None
        net = str(Path(config.net_file).resolve())
        self._net_file = net
        ego = config.ego
        for f in (*config.flows, *config.vehicles):  # fail here, before SUMO starts
            exit_edge(net, f.approach, f.movement)
        site = junction_site(net, ego.approach, ego.turn, ego.approach_distance)
        self.site: JunctionSite = site
        self.ego_path: TurnPath = site.ego_path
        self.conflict_zones: tuple[ConflictZone, ...] = site.conflict_zones
        self._ego = SumoEgo(config, site)
        self._road_users = RoadUsers(config, site, net, rng_traffic)
        self._holds = AllWayStopHolds(config, site) if site.junction_type == "allway_stop" else None
        self._arbiter = self._holds.arbiter if self._holds is not None else None
        self._foes = FoeTracker(
            site,
            config.step_length,
            config.stopped_speed,
            config.stop_line_tolerance,
            arbitrate=self._arbiter is not None,
            register=self._road_users.register,
        )
        self.time = 0.0
        self._results: dict[str, dict[int, object]] = {}
        self._collisions: list[CollisionRecord] = []
        self._collided_pairs: set[tuple[str, str]] = set()

    # ----------------------------------------------------------------- lifecycle
    def __enter__(self) -> TrafficSession:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def start(self) -> None:
        """Start SUMO, insert the ego stopped at its stop line and take it over."""
        if self._started or self._closed:
            raise RuntimeError("a TrafficSession starts once; make a new one")
        sumo.claim(
            self,
            "another TrafficSession is open: libsumo runs one simulation per process; "
            "close() it before starting a new one",
        )
        # the wheel's SUMO, whatever SUMO_HOME was: its XML schemata match this libsumo
        sumo.use_wheel_sumo_home()
        cfg = self.config
        # the route file beside SUMO's outputs when the run has a folder (so a killed run
        # leaves it inside its own temporary run folder, which the batch cleans), else in
        # the system's temporary folder
        out = Path(cfg.output_dir) if cfg.output_dir is not None else None
        if out is not None:
            out.mkdir(parents=True, exist_ok=True)
        self._tmp = tempfile.mkdtemp(prefix=".drivermodel_sumo_", dir=out)
        out = out if out is not None else Path(self._tmp)
        routes = Path(self._tmp) / "routes.rou.xml"
        routes.write_text(sumo_setup.routes_xml(cfg, self._net_file))
        cmd = sumo_setup.sumo_command(cfg, self._net_file, routes, out, EGO_ID)
        ls = sumo.libsumo()
        try:
            ls.start(cmd)
        except BaseException:
            self._closed = True
            sumo.release(self)
            shutil.rmtree(self._tmp, ignore_errors=True)
            raise
        self._started = True
        try:
            self._subscribe_and_insert()
        except BaseException:
            self.close()
            raise

    def _subscribe_and_insert(self) -> None:
        ls = sumo.libsumo()
        tc = ls.constants
        ls.junction.subscribeContext(
            self.site.node_id,
            tc.CMD_GET_VEHICLE_VARIABLE,
            self.config.perception_range,
            # three values per vehicle: each costs ~0.7 us per vehicle and step inside SUMO;
            # positions come from the lane geometry, accelerations from speed differences
            [tc.VAR_LANE_ID, tc.VAR_LANEPOSITION, tc.VAR_SPEED],
        )
        self._ego.insert(self.step)  # steps SUMO until the ego is in, then once more

    def close(self) -> None:
        """End the simulation (idempotent) and remove the session's temporary files."""
        if self._closed:
            return
        self._closed = True
        if self._started and sumo.active() is self:
            try:
                sumo.libsumo().close()
            finally:
                sumo.release(self)
        if self._tmp is not None:
            shutil.rmtree(self._tmp, ignore_errors=True)

    # ----------------------------------------------------------------- ego
    def ego_initial_pose(self) -> tuple[float, float, float]:
        """Front bumper x [m], y [m] where the ego starts and heading [rad, 0 = east, CCW+]
        (``ego.SumoEgo.initial_pose``)."""
        return self._ego.initial_pose()

    @property
    def ego_initial_speed(self) -> float:
        """[m/s] the ego's speed when it was inserted (set by ``start``; 0 at the stop line)."""
        return self._ego.initial_speed

    def move_ego(self, x_front: float, y_front: float, heading: float, speed: float) -> None:
        """Place the ego's front bumper at ``(x_front, y_front)`` [m] with ``heading`` [rad,
        math convention] and ``speed`` [m/s]; SUMO applies it at the next ``step``."""
        ego = self._ego
        if not ego.handed_back and (self._closed or not self._started):
            raise RuntimeError(NOT_RUNNING)
        ego.move(x_front, y_front, heading, speed)  # raises once the ego is handed back

    def hand_back(self) -> bool:
        """Give the ego back to SUMO once it is aligned on its exit lane; True if done."""
        return self._ego.hand_back()

    def ego_edge(self) -> str | None:
        """The edge SUMO has the ego on now (None once it has left the simulation)."""
        return self._ego.edge()

    # ----------------------------------------------------------------- stepping
    def _sumo_step(self) -> None:
        ls = sumo.libsumo()
        ls.simulationStep()
        self.time = ls.simulation.getTime()
        self._results = ls.junction.getContextSubscriptionResults(self.site.node_id)
        for c in ls.simulation.getCollisions():
            pair = (c.collider, c.victim)
            if pair in self._collided_pairs:
                continue
            self._collided_pairs.add(pair)
            self._collisions.append(
                CollisionRecord(
                    time=self.time,
                    collider=c.collider,
                    victim=c.victim,
                    type=c.type,
                    lane=c.lane,
                    involves_ego=EGO_ID in pair,
                )
            )

    def step(self) -> None:
        """One SUMO step, then the foes' bookkeeping and the all-way-stop arbitration."""
        if self._closed or not self._started:
            raise RuntimeError(NOT_RUNNING)
        self._sumo_step()
        tc = sumo.libsumo().constants
        results, ego = self._results, self._ego
        self._road_users.add_trial_if_due(self.time)
        ego.follow_sumo(results, tc.VAR_SPEED)
        self._foes.update(
            results,
            self.time,
            ego.s,
            EGO_ID,
            tc.VAR_LANE_ID,
            tc.VAR_LANEPOSITION,
            tc.VAR_SPEED,
        )
        ego.observe_lane(results, tc.VAR_LANE_ID)
        if not ego.inserted:
            return
        at_line = ego.at_stop_line()
        if at_line and ego.speed < self.config.stopped_speed:
            ego.arrival_seen = True
        if self._holds is not None:
            self._holds.update(self.time, ego, self._foes, results, at_line)

    # ----------------------------------------------------------------- perception
    def perceive(self) -> PerceptionSnapshot:
        """Every conflicting foe relative to every conflict zone it has still ahead
        (``FoeTracker.observations``), the ego's right of way and the road user ahead."""
        cfg, arb, foes, ego = self.config, self._arbiter, self._foes, self._ego
        obs = foes.observations(arb, cfg.prediction, self.time)
        if self._holds is not None:
            row = self._holds.ego_has_right_of_way
        else:
            # the ego yields to prioritized foes in a zone, due within the horizon, or already
            # in the junction (e.g. a left turner waiting there for its own gap)
            horizon, yield_to = cfg.priority_horizon, self.site.yield_to
            row = (ego.arrival_seen or not self.site.ego_must_stop) and not any(
                o.inside or o.tta <= horizon or foes.in_junction(o.foe_id)
                for o in obs
                if foes.conflicting[o.foe_id].movement in yield_to
            )
        return PerceptionSnapshot(
            time=self.time,
            ego_s=ego.s,
            ego_at_stop_line=ego.at_stop_line(),
            ego_has_right_of_way=row,
            conflicts=tuple(obs),
            leader_gap=foes.leader.gap,
            leader_speed=foes.leader.speed,
        )

    def foes(self) -> list[FoeState]:
        """Every SUMO vehicle within the perception range except the ego (``foe_rows``)."""
        return [FoeState(*row) for row in self.foe_rows()]

    def foe_rows(
        self,
    ) -> list[tuple[str, float, float, float, float, float, float, float, str]]:
        """``foes`` as plain tuples in ``FoeState``'s field order (id, x [m], y [m], heading
        [rad], speed [m/s], accel [m/s^2], length [m], width [m], movement), for the foes'
        recorder; the movement is ``"<approach>-><exit>"``, "" for one not through the junction.

        Computed from the lane geometry as SUMO does: the front bumper on the movement path,
        the heading along the chord from the rear (one length back along the path) to the front,
        the centre half a length behind the front along that heading.
        """
        out = []
        known, on_path, paths = self._foes.known, self._foes.on_path, self.site.paths
        for vid in sorted(self._results):
            if vid == EGO_ID:
                continue
            info = known[vid]
            state = on_path.get(vid)
            if state is not None:
                movement, s, length, speed, accel = state
                path = paths[movement]
                fx, fy = path.point_at(s, ends="clamp")
                rx, ry = path.point_at(s - length, ends="clamp")
                heading = math.atan2(fy - ry, fx - rx)  # front-to-back chord, as SUMO's angle
                x = fx - 0.5 * length * math.cos(heading)
                y = fy - 0.5 * length * math.sin(heading)
            else:  # not on a known movement path: ask SUMO
                ls = sumo.libsumo()
                length, speed, accel = info.length, ls.vehicle.getSpeed(vid), 0.0
                heading = math.radians(90.0 - ls.vehicle.getAngle(vid))
                fx, fy = ls.vehicle.getPosition(vid)
                x = fx - 0.5 * length * math.cos(heading)
                y = fy - 0.5 * length * math.sin(heading)
            movement = info.movement or ""
            out.append(
                (vid, float(x), float(y), heading, speed, accel, length, info.width, movement)
            )
        return out

    def foe_path_states(self) -> dict[str, FoePathState]:
        """Every foe on a known movement: where it is along that movement's path."""
        return dict(self._foes.on_path)

    @property
    def movement_paths(self) -> dict[str, TurnPath]:
        """Full-length path (from the start of the approach lane) of every movement by id."""
        return dict(self.site.paths)

    def collisions(self) -> list[CollisionRecord]:
        """Every collision so far (first report of each collider/victim pair)."""
        return list(self._collisions)

    @property
    def arrivals(self) -> dict[str, float]:
        """Conflicting foe id -> time [s] it first stood at its stop line."""
        return dict(self._foes.arrivals)

    @property
    def ego_arrival(self) -> float | None:
        """Time [s] the ego counts as arrived at its stop line (all-way stop), or None."""
        return self._arbiter.ego_arrival if self._arbiter is not None else None

    @property
    def ego_lane(self) -> str:
        """The lane SUMO has the ego on ("" while it is off the road, see ``ego_offroad_time``)."""
        return self._ego.lane

    @property
    def ego_offroad_time(self) -> float:
        """Time [s] the ego spent off every lane in SUMO's eyes: more than about half a lane plus
        half a car width off its route's lanes. Foes do not see it and SUMO detects no
        collision with it then; our own perception and conflict geometry still apply."""
        return self._ego.offroad_steps * self.config.step_length

    @property
    def tie_priority(self) -> dict[str, bool]:
        """All-way stop: movement -> its road user goes first when it arrives together with
        the ego (the rules of the road, ``arbitration.simultaneous_priority``); else empty."""
        return dict(self._arbiter.tie_priority) if self._arbiter is not None else {}

    @property
    def held_foes(self) -> tuple[str, ...]:
        """Foes currently held at their stop line for the ego."""
        return tuple(sorted(self._arbiter.held)) if self._arbiter is not None else ()
