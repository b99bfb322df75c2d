"""The all-way stop's holds: the arbiter's order (``arbitration``) applied to SUMO's vehicles.

Per traffic step ``AllWayStopHolds.update`` gives the arbiter the ego's state and what it sees
of each foe (``FoeTracker.views``), then sets the speed of every foe it newly holds to 0 (it
waits at its stop line for the ego) and hands every foe it releases back to SUMO's own logic
(``setSpeed(-1)``), and keeps whether the ego has the right of way. Violators are never held
(the arbiter's rule).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from drivermodel.traffic import sumo
from drivermodel.traffic.arbitration import AllWayStopArbiter
from drivermodel.traffic.config import TrafficConfig
from drivermodel.traffic.ego import SumoEgo
from drivermodel.traffic.foes import FoeTracker
from drivermodel.traffic.site import JunctionSite


class AllWayStopHolds:
    """The all-way stop of one session: its arbiter and the SUMO commands of its decisions."""

    def __init__(self, config: TrafficConfig, site: JunctionSite) -> None:
        self.config = config
        self.arbiter = AllWayStopArbiter(
            site.release_s,
            config.courtesy_timeout,
            site.ties,
            simultaneous=config.simultaneous,
        )
        #: the ego has the right of way (the arbiter's last decision)
        self.ego_has_right_of_way = False

    def update(
        self,
        time: float,
        ego: SumoEgo,
        foes: FoeTracker,
        results: Mapping[str, Any],
        at_line: bool,
    ) -> None:
        """One step of the order at ``time`` [s]; ``at_line``: the ego is at its stop line."""
        cfg = self.config
        d = self.arbiter.update(
            time,
            ego_rear_s=ego.s - cfg.ego.vtype.length,
            ego_arrived_now=at_line and ego.speed < cfg.stopped_speed,
            ego_entered=ego.entered(),
            foes=foes.views,
        )
        ls = sumo.libsumo()
        for fid in d.hold:
            ls.vehicle.setSpeed(fid, 0.0)
        for fid in d.release:
            if fid in results:
                ls.vehicle.setSpeed(fid, -1.0)
        self.ego_has_right_of_way = d.ego_has_right_of_way
