"""TrafficSession: one SUMO simulation of a run (start, the ego's hand-off, SUMO's steps).

libsumo runs one simulation per process, so at most one session may be open at a time; a
second ``start`` raises instead of silently replacing the first simulation.

Per traffic step the caller does ``move_ego`` (the driven pose) -> ``step`` -> ``perceive``.

Ego hand-off. ``start`` inserts the ego stopped on its approach lane with its front bumper
0.1 m behind the stop line, its route the approach and exit edges of its turn, and takes it
over (speed mode 0, lane-change mode 0). From then on ``move_ego`` places it each step with
``moveToXY(keepRoute=3)``: the exact pose, mapped only onto its route's lanes, so its route
stays on the turn's edges and foes see it on the right link even when it swings wide (SUMO
takes it off the road beyond about half a lane plus half a car width; ``ego_offroad_time``
counts that). ``hand_back`` returns it to SUMO once it is aligned on the exit lane.

Right of way (``PerceptionSnapshot.ego_has_right_of_way``, an input to the driver's decision):

- all-way stop: first come, first served including the ego (``arbitration``); foes that
  arrive after the ego are held at their stop line until it has cleared their conflict zones,
  except violators; a hesitant ego loses its turn after ``courtesy_timeout``;
- two-way stop and priority junction: the junction's request table (netconvert's
  ``response``) says which foe movements the ego's movement yields to; the ego has the right
  of way when it has stopped at its line (stop sign only) and no foe on such a movement is in
  a conflict zone or will reach one within ``priority_horizon``. SUMO's foes yield to the ego
  by their own junction logic.

Violators (``violator_probability``, drawn once per foe on a stop-controlled approach) get
speed mode 23 (right of way ignored): they drive through the stop sign without stopping and
do not yield to the ego.

``step`` reads one junction context subscription (lane, lane position and speed of every
vehicle within ``perception_range``; positions come from the lane geometry) and SUMO's
collisions; vehicles leave the subscription by themselves, nothing is ever removed, so there
is nothing to unsubscribe. Collisions are recorded (``--collision.action warn``), never
resolved by SUMO.

The session owns the simulation and its commands; what it reads from SUMO is handed to the
pure parts: ``site.JunctionSite`` (the static junction, read from the network once),
``foes.FoeTracker`` (the foes' bookkeeping and the driver's observations) and
``arbitration.AllWayStopArbiter`` (the all-way stop's order).
"""

from __future__ import annotations

import math
import shutil
import tempfile
from pathlib import Path

import numpy as np

from drivermodel.traffic import sumo, sumo_setup
from drivermodel.traffic.arbitration import AllWayStopArbiter
from drivermodel.traffic.config import EGO_VTYPE, TrafficConfig, exit_edge
from drivermodel.traffic.foes import FoeTracker, KnownVehicle
from drivermodel.traffic.network import ConflictZone, TurnPath
from drivermodel.traffic.perception import (
    CollisionRecord,
    FoePathState,
    FoeState,
    PerceptionSnapshot,
)
from drivermodel.traffic.site import JunctionSite, junction_site

EGO_ID = "ego"
TRIAL_ID = "trial"  # the gap-acceptance experiment's car
# moveToXY keepRoute bits: 1 = map only onto the lanes of the ego's route (so it stays on the
# turn's edges and foes see it on the right link, also when it swings wide), 2 = keep the exact
# x, y (lateral offset, may leave the road). keepRoute=2 alone lets SUMO remap a wide-swinging
# ego onto a foe's internal lane and replace its route (seen with a 2.5 m swing).
KEEP_ROUTE = 3
STOP_LINE_SETBACK = 0.1  # [m] the ego's initial front bumper position behind its stop line
ENTRY_TOLERANCE = 0.5  # [m] ego front this far past the stop line = entered the junction
ALIGN_LATERAL = 0.3  # [m] hand-back: lateral offset from the exit lane centre below this
ALIGN_HEADING = math.radians(5.0)  # [rad] hand-back: heading error below this
INSERT_TIMEOUT = 600.0  # [s] give up if SUMO cannot insert the ego for this long
SPEED_MODE_ALL_CHECKS = 31  # SUMO default: all safety checks on
SPEED_MODE_IGNORE_ROW = 23  # bit 3 (right of way at junctions) off: rolls through the stop


class TrafficSession:
    """One SUMO simulation of the intersection with an externally driven ego.

    Use as a context manager or call ``start()`` and ``close()`` (idempotent).
    """

    def __init__(self, config: TrafficConfig, rng: np.random.Generator) -> None:
        """``rng`` seeds the session's own draws (which foes violate the stop): a child
        generator is spawned from it, so the caller's stream is not advanced by traffic."""
        self.config = config
        self._rng = rng.spawn(1)[0]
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
        self._exit = site.exit_edge
        self.ego_path: TurnPath = site.ego_path
        self.conflict_zones: tuple[ConflictZone, ...] = site.conflict_zones
        self._arbiter = (
            AllWayStopArbiter(
                site.release_s,
                config.courtesy_timeout,
                site.ties,
                simultaneous=config.simultaneous,
            )
            if site.junction_type == "allway_stop"
            else None
        )
        self._foes = FoeTracker(
            site,
            config.step_length,
            config.stopped_speed,
            config.stop_line_tolerance,
            arbitrate=self._arbiter is not None,
            register=self._register,
        )
        self._scripted = {v.sumo_id(i): v for i, v in enumerate(config.vehicles)}
        self.time = 0.0
        self._results: dict[str, dict[int, object]] = {}
        self._collisions: list[CollisionRecord] = []
        self._collided_pairs: set[tuple[str, str]] = set()
        self._ego_pose = self.ego_initial_pose()
        self._ego_speed = 0.0
        self._ego_s = self._ego_start_s()
        self._ego_lateral = 0.0
        self._ego_arrival_seen = False
        self._handed_back = False
        self._trial_added = False
        self._ego_in = False  # the ego has been inserted and taken over
        self._ego_lane = ""
        self._ego_offroad_steps = 0
        self._row = False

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
        self._tmp = tempfile.mkdtemp(prefix="drivermodel_sumo_")
        out = Path(cfg.output_dir) if cfg.output_dir is not None else Path(self._tmp)
        out.mkdir(parents=True, exist_ok=True)
        routes = Path(self._tmp) / "routes.rou.xml"
        routes.write_text(self._routes_xml())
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
        cfg = self.config
        ls.junction.subscribeContext(
            self.site.node_id,
            tc.CMD_GET_VEHICLE_VARIABLE,
            cfg.perception_range,
            # three values per vehicle: each costs ~0.7 us per vehicle and step inside SUMO;
            # positions come from the lane geometry, accelerations from speed differences
            [tc.VAR_LANE_ID, tc.VAR_LANEPOSITION, tc.VAR_SPEED],
        )
        self._insert_ego()

    def _routes_xml(self) -> str:
        return sumo_setup.routes_xml(self.config, self._net_file)

    def _insert_ego(self) -> None:
        ls = sumo.libsumo()
        cfg = self.config
        ls.route.add("r_ego", [cfg.ego.approach, self._exit])
        approach_len = self.site.approach_edge_length
        setback = max(cfg.ego.approach_distance, STOP_LINE_SETBACK)
        if setback > approach_len - cfg.ego.vtype.length:
            raise ValueError(
                f"ego.approach_distance = {cfg.ego.approach_distance} m: the approach edge "
                f"{cfg.ego.approach} is {approach_len:.1f} m long (expected at most "
                f"{approach_len - cfg.ego.vtype.length:.1f} m)"
            )
        ls.vehicle.add(
            EGO_ID,
            "r_ego",
            typeID=EGO_VTYPE,
            depart=repr(float(cfg.ego.insert_time)),
            departLane="0",
            departPos=repr(float(approach_len) - setback),
            # driving up: the highest speed SUMO deems safe there (behind a queue: slower)
            departSpeed="max" if cfg.ego.approach_distance > 0.0 else "0",
        )
        deadline = cfg.ego.insert_time + INSERT_TIMEOUT
        while EGO_ID not in ls.vehicle.getIDList():
            if ls.simulation.getTime() > deadline:
                lane = f"{cfg.ego.approach}_0"
                queued = ls.lane.getLastStepVehicleNumber(lane)
                raise RuntimeError(
                    f"SUMO could not insert the ego at its stop line on {lane} within "
                    f"{INSERT_TIMEOUT:.0f} s of its insert_time ({queued} vehicles on the lane): "
                    "lower the demand on the ego's approach or insert it earlier"
                )
            self.step()  # foes' bookkeeping (arrivals, violators) runs before the ego exists
        self.ego_initial_speed = float(ls.vehicle.getSpeed(EGO_ID))
        ls.vehicle.setSpeedMode(EGO_ID, 0)
        ls.vehicle.setLaneChangeMode(EGO_ID, 0)
        x, y, h = self.ego_initial_pose()
        self.move_ego(x, y, h, self.ego_initial_speed)
        self._ego_in = True
        self.step()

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
    def _ego_start_s(self) -> float:
        """[m] the ego's front bumper arclength where it is inserted."""
        setback = max(self.config.ego.approach_distance, STOP_LINE_SETBACK)
        return self.ego_path.stop_line_s - setback

    def ego_initial_pose(self) -> tuple[float, float, float]:
        """Front bumper x [m], y [m] where the ego starts and heading [rad, 0 = east, CCW+].

        It starts ``approach_distance`` before its stop line, or, with 0, stopped
        ``STOP_LINE_SETBACK`` behind it: exactly on the line, SUMO may map the ego onto the
        junction's internal lane, where it would block the foes.
        """
        s0 = self._ego_start_s()
        x, y = self.ego_path.point_at(s0)
        return float(x), float(y), self.ego_path.heading_at(s0)

    #: [m/s] the ego's speed when it was inserted (set by ``start``; 0 at the stop line)
    ego_initial_speed: float = 0.0

    def move_ego(self, x_front: float, y_front: float, heading: float, speed: float) -> None:
        """Place the ego's front bumper at ``(x_front, y_front)`` [m] with ``heading`` [rad,
        math convention] and ``speed`` [m/s]; SUMO applies it at the next ``step``."""
        if self._handed_back:
            raise RuntimeError("the ego has been handed back to SUMO; move_ego is not allowed")
        if self._closed or not self._started:
            raise RuntimeError("TrafficSession is not running (start() it, or it was closed)")
        ls = sumo.libsumo()
        nav_deg = (90.0 - math.degrees(heading)) % 360.0  # SUMO: 0 = north, clockwise
        ls.vehicle.moveToXY(EGO_ID, "", 0, x_front, y_front, nav_deg, KEEP_ROUTE)
        ls.vehicle.setSpeed(EGO_ID, speed)
        self._ego_pose = (x_front, y_front, heading)
        self._ego_speed = speed
        self._ego_s, self._ego_lateral = self.ego_path.project(x_front, y_front)

    def hand_back(self) -> bool:
        """Give the ego back to SUMO once it is aligned on its exit lane; True if done."""
        if self._handed_back:
            return True
        s, lateral = self._ego_s, self._ego_lateral
        on_exit = s - self.config.ego.vtype.length >= self.ego_path.junction_exit_s
        err = (self._ego_pose[2] - self.ego_path.heading_at(s) + math.pi) % (2 * math.pi) - math.pi
        if not (on_exit and abs(lateral) < ALIGN_LATERAL and abs(err) < ALIGN_HEADING):
            return False
        ls = sumo.libsumo()
        ls.vehicle.setSpeedMode(EGO_ID, SPEED_MODE_ALL_CHECKS)
        ls.vehicle.setLaneChangeMode(EGO_ID, 1621)  # SUMO's default lane-change mode
        ls.vehicle.setSpeed(EGO_ID, -1.0)  # back to car following from the current speed
        self._handed_back = True
        return True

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

    def _register(self, vid: str) -> KnownVehicle:
        """Movement, length, width and violator flag of a vehicle seen for the first time."""
        ls = sumo.libsumo()
        route = ls.vehicle.getRoute(vid)
        movement = None
        for a, b in zip(route[:-1], route[1:], strict=False):
            if f"{a}->{b}" in self.site.movements:
                movement = f"{a}->{b}"
                break
        violator = bool(self._rng.random() < self.config.violator_probability)
        scripted = self._scripted.get(vid)
        if scripted is not None:  # a scripted road user: violator as scripted
            violator = scripted.violator
        if violator and movement is not None and self.site.must_stop[movement]:
            ls.vehicle.setSpeedMode(vid, SPEED_MODE_IGNORE_ROW)
        else:
            violator = False
        return KnownVehicle(movement, ls.vehicle.getLength(vid), ls.vehicle.getWidth(vid), violator)

    def step(self) -> None:
        """One SUMO step, then the foes' bookkeeping and the all-way-stop arbitration."""
        if self._closed or not self._started:
            raise RuntimeError("TrafficSession is not running (start() it, or it was closed)")
        self._sumo_step()
        ls = sumo.libsumo()
        tc = ls.constants
        cfg = self.config
        if cfg.trial is not None and not self._trial_added and self.time >= cfg.trial.time - 1e-9:
            self._add_trial_vehicle()
        if self._handed_back and EGO_ID in self._results:
            x, y = ls.vehicle.getPosition(EGO_ID)
            self._ego_pose = (x, y, math.radians(90.0 - ls.vehicle.getAngle(EGO_ID)))
            self._ego_s = self.ego_path.project(x, y)[0]
            self._ego_speed = self._results[EGO_ID][tc.VAR_SPEED]
        foes = self._foes
        foes.update(
            self._results,
            self.time,
            self._ego_s,
            EGO_ID,
            tc.VAR_LANE_ID,
            tc.VAR_LANEPOSITION,
            tc.VAR_SPEED,
        )
        ego_r = self._results.get(EGO_ID)
        if ego_r is not None:
            self._ego_lane = ego_r[tc.VAR_LANE_ID]
            if self._ego_in and not self._ego_lane:
                self._ego_offroad_steps += 1
        if not self._ego_in:
            return
        at_line = self._ego_at_stop_line()
        if at_line and self._ego_speed < cfg.stopped_speed:
            self._ego_arrival_seen = True
        if self._arbiter is not None:
            d = self._arbiter.update(
                self.time,
                ego_rear_s=self._ego_s - cfg.ego.vtype.length,
                ego_arrived_now=at_line and self._ego_speed < cfg.stopped_speed,
                ego_entered=self._ego_s > self.ego_path.stop_line_s + ENTRY_TOLERANCE,
                foes=foes.views,
            )
            for fid in d.hold:
                ls.vehicle.setSpeed(fid, 0.0)
            for fid in d.release:
                if fid in self._results:
                    ls.vehicle.setSpeed(fid, -1.0)
            self._row = d.ego_has_right_of_way

    def _ego_at_stop_line(self) -> bool:
        gap = self.ego_path.stop_line_s - self._ego_s
        return -ENTRY_TOLERANCE <= gap <= self.config.stop_line_tolerance

    # ----------------------------------------------------------------- perception
    def perceive(self) -> PerceptionSnapshot:
        """Every conflicting foe relative to every conflict zone it has still ahead
        (``FoeTracker.observations``), the ego's right of way and the road user ahead."""
        cfg, arb, foes = self.config, self._arbiter, self._foes
        obs = foes.observations(arb, cfg.prediction, self.time)
        if arb is not None:
            row = self._row
        else:
            # the ego yields to prioritized foes in a zone, due within the horizon, or already
            # in the junction (e.g. a left turner waiting there for its own gap)
            horizon, yield_to = cfg.priority_horizon, self.site.yield_to
            row = (self._ego_arrival_seen or not self.site.ego_must_stop) and not any(
                o.inside or o.tta <= horizon or foes.in_junction(o.foe_id)
                for o in obs
                if foes.conflicting[o.foe_id].movement in yield_to
            )
        return PerceptionSnapshot(
            time=self.time,
            ego_s=self._ego_s,
            ego_at_stop_line=self._ego_at_stop_line(),
            ego_has_right_of_way=row,
            conflicts=tuple(obs),
            leader_gap=foes.leader.gap,
            leader_speed=foes.leader.speed,
        )

    def foes(self) -> list[FoeState]:
        """Every SUMO vehicle within the perception range except the ego.

        Computed from the lane geometry as SUMO does: the front bumper on the movement path,
        the heading along the chord from the rear (one length back along the path) to the front,
        the centre half a length behind the front along that heading.
        """
        out = []
        for vid in sorted(self._results):
            if vid == EGO_ID:
                continue
            info = self._foes.known[vid]
            state = self._foes.on_path.get(vid)
            if state is not None:
                movement, s, length, speed, accel = state
                path = self.site.paths[movement]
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
            out.append(FoeState(vid, float(x), float(y), heading, speed, accel, length, info.width))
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
        return self._ego_lane

    @property
    def ego_offroad_time(self) -> float:
        """Time [s] the ego spent off every lane in SUMO's eyes: more than about half a lane plus
        half a car width off its route's lanes. Foes do not see it and SUMO detects no
        collision with it then; our own perception and conflict geometry still apply."""
        return self._ego_offroad_steps * self.config.step_length

    @property
    def tie_priority(self) -> dict[str, bool]:
        """All-way stop: movement -> its road user goes first when it arrives together with
        the ego (the rules of the road, ``arbitration.simultaneous_priority``); else empty."""
        return dict(self._arbiter.tie_priority) if self._arbiter is not None else {}

    @property
    def held_foes(self) -> tuple[str, ...]:
        """Foes currently held at their stop line for the ego."""
        return tuple(sorted(self._arbiter.held)) if self._arbiter is not None else ()

    def _add_trial_vehicle(self) -> None:
        """Insert the gap-acceptance car at its distance before the ego's conflict zone."""
        tr = self.config.trial
        ls = sumo.libsumo()
        to = exit_edge(self._net_file, tr.approach, tr.movement)
        mv = f"{tr.approach}->{to}"
        site = self.site
        if mv not in site.spans:
            raise RuntimeError(f"trial vehicle movement {mv} does not conflict with the ego")
        s_entry = min(span.s_entry for _, span in site.spans[mv])
        offset, ratio = site.lanes[mv][site.movements[mv].lanes[0]]
        pos = (s_entry - tr.distance - offset) / ratio  # [m] lane position of its front
        if pos < 0.0:
            raise RuntimeError(
                f"trial vehicle: distance {tr.distance} m is longer than its approach allows"
            )
        vid = TRIAL_ID
        ls.route.add("r_trial", [tr.approach, to])
        ls.vehicle.add(vid, "r_trial", typeID=tr.vtype, departPos=repr(pos),
                       departSpeed=repr(tr.speed), departLane="0")  # fmt: skip
        ls.vehicle.setSpeedMode(vid, 0)  # constant speed: no braking, no yielding
        ls.vehicle.setMaxSpeed(vid, max(tr.speed, 1.0))
        ls.vehicle.setSpeed(vid, tr.speed)
        self._trial_added = True

    def ego_edge(self) -> str | None:
        """The edge SUMO has the ego on now (None once it has left the simulation)."""
        ls = sumo.libsumo()
        if EGO_ID not in ls.vehicle.getIDList():
            return None
        return ls.vehicle.getRoadID(EGO_ID)
