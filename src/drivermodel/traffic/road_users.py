"""What a session tells SUMO about SUMO's own road users: who violates the stop, the trial car.

Violators (``violator_probability``, drawn once per foe on a stop-controlled approach when it
is first seen; a scripted vehicle's as scripted) get speed mode 23 (right of way ignored): they
drive through the stop sign without stopping and do not yield to the ego. The gap-acceptance
experiment's car (``Trial``) is inserted at its time, its distance before the ego's conflict
zone, and driven at a constant speed.
"""

from __future__ import annotations

import numpy as np

from drivermodel.traffic import sumo
from drivermodel.traffic.config import TrafficConfig, exit_edge
from drivermodel.traffic.foes import KnownVehicle
from drivermodel.traffic.site import JunctionSite

TRIAL_ID = "trial"  # the gap-acceptance experiment's car
SPEED_MODE_IGNORE_ROW = 23  # bit 3 (right of way at junctions) off: rolls through the stop


class RoadUsers:
    """The session's commands to the road users SUMO drives (see the module docstring)."""

    def __init__(
        self, config: TrafficConfig, site: JunctionSite, net_file: str, rng: np.random.Generator
    ) -> None:
        """``rng`` draws the violators, one draw per road user in the order they are seen."""
        self.config = config
        self.site = site
        self._net_file = net_file
        self._rng = rng
        self._scripted = {v.sumo_id(i): v for i, v in enumerate(config.vehicles)}
        self.trial_added = False

    def register(self, vid: str) -> KnownVehicle:
        """Movement, length, width and violator flag of a vehicle seen for the first time."""
        ls = sumo.libsumo()
        site = self.site
        route = ls.vehicle.getRoute(vid)
        movement = None
        for a, b in zip(route[:-1], route[1:], strict=False):
            if f"{a}->{b}" in site.movements:
                movement = f"{a}->{b}"
                break
        violator = bool(self._rng.random() < self.config.violator_probability)
        scripted = self._scripted.get(vid)
        if scripted is not None:  # a scripted road user: violator as scripted
            violator = scripted.violator
        if violator and movement is not None and site.must_stop[movement]:
            ls.vehicle.setSpeedMode(vid, SPEED_MODE_IGNORE_ROW)
        else:
            violator = False
        return KnownVehicle(movement, ls.vehicle.getLength(vid), ls.vehicle.getWidth(vid), violator)

    def add_trial_if_due(self, time: float) -> None:
        """Insert the trial car once ``time`` [s] has reached its time (if there is one)."""
        tr = self.config.trial
        if tr is None or self.trial_added or time < tr.time - 1e-9:
            return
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
        ls.route.add("r_trial", [tr.approach, to])
        ls.vehicle.add(TRIAL_ID, "r_trial", typeID=tr.vtype, departPos=repr(pos),
                       departSpeed=repr(tr.speed), departLane="0")  # fmt: skip
        ls.vehicle.setSpeedMode(TRIAL_ID, 0)  # constant speed: no braking, no yielding
        ls.vehicle.setMaxSpeed(TRIAL_ID, max(tr.speed, 1.0))
        ls.vehicle.setSpeed(TRIAL_ID, tr.speed)
        self.trial_added = True
