"""The ego in SUMO: its insertion, its moves and its hand-back, and where it is along its path.

Ego hand-off. ``SumoEgo.insert`` inserts the ego stopped on its approach lane with its front
bumper 0.1 m behind the stop line (or ``approach_distance`` before it, driving up), its route
the approach and exit edges of its turn, and takes it over (speed mode 0, lane-change mode 0).
From then on ``move`` places it each step with ``moveToXY(keepRoute=3)``: the exact pose,
mapped only onto its route's lanes, so its route stays on the turn's edges and foes see it on
the right link even when it swings wide (SUMO takes it off the road beyond about half a lane
plus half a car width; ``offroad_steps`` counts that). ``hand_back`` returns it to SUMO once it
is aligned on the exit lane; from then on ``follow_sumo`` reads where SUMO has it.

The session (``session.TrafficSession``) owns the simulation and calls these in its order;
libsumo is reached through ``traffic.sumo`` only.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

from drivermodel.traffic import sumo
from drivermodel.traffic.config import EGO_VTYPE, TrafficConfig
from drivermodel.traffic.network import TurnPath
from drivermodel.traffic.site import JunctionSite

EGO_ID = "ego"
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
LANE_CHANGE_MODE_DEFAULT = 1621  # SUMO's default lane-change mode


class SumoEgo:
    """The externally driven ego of one session: its SUMO commands and its state.

    ``pose`` is the front bumper x [m], y [m] and heading [rad, 0 = east, CCW+], ``s`` and
    ``lateral`` [m] its projection on ``path``; ``lane`` the lane SUMO has it on ("" off the
    road), ``offroad_steps`` the traffic steps it spent off every lane after its insertion.
    """

    def __init__(self, config: TrafficConfig, site: JunctionSite) -> None:
        self.config = config
        self.site = site
        self.path: TurnPath = site.ego_path
        self.pose = self.initial_pose()
        self.speed = 0.0  # [m/s]
        self.s = self.start_s()
        self.lateral = 0.0
        self.arrival_seen = False  # it has stood at its stop line
        self.handed_back = False
        self.inserted = False  # inserted and taken over
        self.lane = ""
        self.offroad_steps = 0
        #: [m/s] its speed when it was inserted (0 at the stop line)
        self.initial_speed = 0.0

    # ----------------------------------------------------------------- where it starts
    def start_s(self) -> float:
        """[m] the ego's front bumper arclength where it is inserted."""
        setback = max(self.config.ego.approach_distance, STOP_LINE_SETBACK)
        return self.path.stop_line_s - setback

    def initial_pose(self) -> tuple[float, float, float]:
        """Front bumper x [m], y [m] where the ego starts and heading [rad, 0 = east, CCW+].

        It starts ``approach_distance`` before its stop line, or, with 0, stopped
        ``STOP_LINE_SETBACK`` behind it: exactly on the line, SUMO may map the ego onto the
        junction's internal lane, where it would block the foes.
        """
        s0 = self.start_s()
        x, y = self.path.point_at(s0)
        return float(x), float(y), self.path.heading_at(s0)

    # ----------------------------------------------------------------- commands
    def insert(self, step: Callable[[], None]) -> None:
        """Add the ego to SUMO, ``step`` the session until SUMO has inserted it, take it over
        at its initial pose and ``step`` once more."""
        ls = sumo.libsumo()
        cfg = self.config
        ls.route.add("r_ego", [cfg.ego.approach, self.site.exit_edge])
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
            step()  # foes' bookkeeping (arrivals, violators) runs before the ego exists
        self.initial_speed = float(ls.vehicle.getSpeed(EGO_ID))
        ls.vehicle.setSpeedMode(EGO_ID, 0)
        ls.vehicle.setLaneChangeMode(EGO_ID, 0)
        x, y, h = self.initial_pose()
        self.move(x, y, h, self.initial_speed)
        self.inserted = True
        step()

    def move(self, x_front: float, y_front: float, heading: float, speed: float) -> None:
        """Place the front bumper at ``(x_front, y_front)`` [m] with ``heading`` [rad, math
        convention] and ``speed`` [m/s]; SUMO applies it at its next step."""
        if self.handed_back:
            raise RuntimeError("the ego has been handed back to SUMO; move_ego is not allowed")
        ls = sumo.libsumo()
        nav_deg = (90.0 - math.degrees(heading)) % 360.0  # SUMO: 0 = north, clockwise
        ls.vehicle.moveToXY(EGO_ID, "", 0, x_front, y_front, nav_deg, KEEP_ROUTE)
        ls.vehicle.setSpeed(EGO_ID, speed)
        self.pose = (x_front, y_front, heading)
        self.speed = speed
        self.s, self.lateral = self.path.project(x_front, y_front)

    def hand_back(self) -> bool:
        """Give the ego back to SUMO once it is aligned on its exit lane; True if done."""
        if self.handed_back:
            return True
        s, lateral = self.s, self.lateral
        on_exit = s - self.config.ego.vtype.length >= self.path.junction_exit_s
        err = (self.pose[2] - self.path.heading_at(s) + math.pi) % (2 * math.pi) - math.pi
        if not (on_exit and abs(lateral) < ALIGN_LATERAL and abs(err) < ALIGN_HEADING):
            return False
        ls = sumo.libsumo()
        ls.vehicle.setSpeedMode(EGO_ID, SPEED_MODE_ALL_CHECKS)
        ls.vehicle.setLaneChangeMode(EGO_ID, LANE_CHANGE_MODE_DEFAULT)
        ls.vehicle.setSpeed(EGO_ID, -1.0)  # back to car following from the current speed
        self.handed_back = True
        return True

    # ----------------------------------------------------------------- per SUMO step
    def follow_sumo(self, results: Mapping[str, Mapping[int, Any]], var_speed: int) -> None:
        """Handed back: where SUMO has the ego now (if it is still in the subscription)."""
        if not self.handed_back or EGO_ID not in results:
            return
        ls = sumo.libsumo()
        x, y = ls.vehicle.getPosition(EGO_ID)
        self.pose = (x, y, math.radians(90.0 - ls.vehicle.getAngle(EGO_ID)))
        self.s = self.path.project(x, y)[0]
        self.speed = results[EGO_ID][var_speed]

    def observe_lane(self, results: Mapping[str, Mapping[int, Any]], var_lane: int) -> None:
        """The lane SUMO has the ego on this step; an inserted ego on none counts off-road."""
        ego_r = results.get(EGO_ID)
        if ego_r is not None:
            self.lane = ego_r[var_lane]
            if self.inserted and not self.lane:
                self.offroad_steps += 1

    def at_stop_line(self) -> bool:
        """Its front bumper at its stop line: at most ``stop_line_tolerance`` before it,
        ``ENTRY_TOLERANCE`` past it."""
        gap = self.path.stop_line_s - self.s
        return -ENTRY_TOLERANCE <= gap <= self.config.stop_line_tolerance

    def entered(self) -> bool:
        """Its front bumper more than ``ENTRY_TOLERANCE`` past its stop line."""
        return self.s > self.path.stop_line_s + ENTRY_TOLERANCE

    def edge(self) -> str | None:
        """The edge SUMO has the ego on now (None once it has left the simulation)."""
        ls = sumo.libsumo()
        if EGO_ID not in ls.vehicle.getIDList():
            return None
        return ls.vehicle.getRoadID(EGO_ID)
