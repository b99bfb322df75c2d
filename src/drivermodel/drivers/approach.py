"""What every driver does around its decision: drive up to the stop line, stop or roll there,
and judge which road user makes the gap.

- **Approach** (phase "approaching"): the driver follows the road user ahead of it on its own
  path by the Intelligent Driver Model (``vehicle.control.idm_acceleration``) and brakes for
  its stop line with constant deceleration (``stop_line_acceleration``). With
  ``stop_speed = 0`` it stops with its front bumper ``STOP_SETBACK`` behind the line; with
  ``stop_speed > 0`` (a rolling stop) it slows to that speed ``ROLL_LEAD`` before that point and
  keeps rolling while it decides, stopping at the point if it has not decided to go by then.
- **Arrival** (phase "waiting"): its front is within the session's stop-line tolerance of the
  line and it is stopped, or, rolling, no faster than ``stop_speed + ARRIVAL_SPEED_MARGIN``.
  The decision starts ``min_stop_time`` later if it stopped, at once if it rolls
  (:meth:`Approach.decision_delay`).
- **The gap** (:func:`judge_gap`): the most critical road user over every conflict zone of
  the turn, by its (forecast) time to arrival. A driver trusts forecasts to a degree:
  ``start_caution`` standard deviations are taken off a forecast start (a cautious driver
  expects a standing road user to start early), and ``yield_credit`` seconds are added for a
  road user that yields to the ego by the rules the driver sees (it stopped or brakes for
  the ego; at an all-way stop, it is behind the ego in the arrival order): a driver who
  trusts others to wait credits much, one who waits for a clear junction little.

Stop styles (:data:`STOP_STYLES`) are illustrative, not fitted: rolling stops are common
(about 60-80 % of drivers at US all-way stops do not come to a full stop, e.g. Retting,
Farmer & McCartt 2003, Traffic Injury Prevention 4(4)), and the aggressive style rolls.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from drivermodel.traffic import ConflictObservation, PerceptionSnapshot
from drivermodel.vehicle.control import (
    ApproachParams,
    idm_acceleration,
    pedal_for_acceleration,
    stop_line_acceleration,
)
from drivermodel.vehicle.params import VehicleParams

STOP_SETBACK = 0.3  # [m] the front bumper stops this far behind the stop line
ROLL_LEAD = 1.5  # [m] a rolling driver is at its stop speed this far before its stop point
ARRIVAL_SPEED_MARGIN = 0.3  # [m/s] a rolling driver has arrived at up to stop_speed + this
STOPPED_SPEED = 0.1  # [m/s] below this the ego is stopped


@dataclass(frozen=True)
class StopStyle:
    """How a driver approaches, stops and trusts the others at a stop line."""

    approach_speed: float = 11.1  # [m/s] desired speed on the approach (40 km/h)
    stop_speed: float = 0.0  # [m/s] speed at the line: 0 a full stop, > 0 a rolling stop
    min_stop_time: float = 1.0  # [s] from a full stop at the line to the start of the decision
    yield_credit: float = 8.0  # [s] added to the gap of a road user that yields to the ego
    start_caution: float = 1.0  # [-] standard deviations taken off a forecast start

    def __post_init__(self) -> None:
        checks = {
            "approach_speed": 0.0 < self.approach_speed < 60.0,
            "stop_speed": 0.0 <= self.stop_speed < self.approach_speed,
            "min_stop_time": 0.0 <= self.min_stop_time < 600.0,
            "yield_credit": 0.0 <= self.yield_credit <= math.inf,
            "start_caution": 0.0 <= self.start_caution < 10.0,
        }
        for name, ok in checks.items():
            if not ok:
                raise ValueError(f"StopStyle.{name} = {getattr(self, name)!r}: out of range")


#: per decision phenotype (illustrative, see the module docstring): the neutral driver stops
#: fully for 1 s and expects a road user behind it in the order to wait. Its credit makes that
#: so for its own decision model: a road user standing at its line next to the conflict zone is
#: forecast to start within about 0.8 s (its reaction time, one SD early), so with the right
#: of way the neutral drift alpha (0.8 s + credit + row_gap 2 s - theta 9.89 s) is positive
#: only for a credit above ~7.1 s; 8 s gives +1 /s. (At 6 s it was -1.2 /s: the neutral driver
#: waited for a road user that waited for it until the courtesy timeout gave that one the turn,
#: and stalled in 2 of 20 four-way-stop runs.) The conservative one
#: waits for a clear junction (little credit for yielding road users, a forecast start taken
#: 2 SD early); the aggressive one rolls through at 2.5 m/s, trusts the others to wait and
#: takes forecasts at face value. Every style waits 1 s when it does come to a full stop.
STOP_STYLES: dict[str, StopStyle] = {
    "neutral": StopStyle(),
    "conservative": StopStyle(approach_speed=10.0, yield_credit=3.0, start_caution=2.0),
    "aggressive": StopStyle(
        approach_speed=12.5, stop_speed=2.5, yield_credit=12.0, start_caution=0.0
    ),
    # credits a road user that yields to it less than the neutral driver (6 s against 8 s):
    # with its glances away it is less sure the other has seen it. Our choice, set against the
    # four-way stop (20 seeds): with the neutral 8 s it stalled 3/20 runs; with 6 s, 5/20,
    # while its gap acceptance at the two-way stop (gaps_twoway.toml) stays one that both
    # critical-gap estimators describe alike (with 4 s glances instead, they disagreed)
    "distracted": StopStyle(yield_credit=6.0),
}
# the hand-set decision phenotypes (cognition/phenotypes/*_illustrative.toml) drive like their
# namesakes
STOP_STYLES |= {f"{n}_illustrative": STOP_STYLES[n] for n in ("conservative", "aggressive")}


def judge_gap(
    snapshot: PerceptionSnapshot, style: StopStyle
) -> tuple[ConflictObservation | None, float]:
    """The road user that makes the gap and its judged time to arrival [s] (see the module
    docstring); (None, inf) when no road user can reach a conflict zone."""
    best, best_tta = None, math.inf
    credit, caution = style.yield_credit, style.start_caution
    for o in snapshot.conflicts:
        tta = o.tta - caution * o.tta_sd if o.tta_sd > 0.0 else o.tta
        tta = max(tta, 0.0)
        if o.yielding:
            tta += credit
        if tta < best_tta:
            best, best_tta = o, tta
    return best, best_tta


class Approach:
    """The longitudinal control of a driver before its go, and its arrival (see the module
    docstring). Pure given its inputs; the driver calls it every control step."""

    def __init__(
        self,
        style: StopStyle,
        vehicle: VehicleParams,
        stop_line_s: float,
        params: ApproachParams | None = None,
    ) -> None:
        self.style = style
        self.vehicle = vehicle
        base = params if params is not None else ApproachParams()
        self.params = dataclasses.replace(base, desired_speed=style.approach_speed)
        self.stop_s = stop_line_s - STOP_SETBACK  # [m] where the front bumper stops

    def arrived(self, snapshot: PerceptionSnapshot, speed: float) -> bool:
        """Whether the ego has arrived at its stop line (stopped, or rolling slowly enough)."""
        rolling = self.style.stop_speed > 0.0
        limit = self.style.stop_speed + ARRIVAL_SPEED_MARGIN if rolling else STOPPED_SPEED
        return snapshot.ego_at_stop_line and speed < limit

    def decision_delay(self, speed: float) -> float:
        """[s] from the arrival at ``speed`` [m/s] to the start of the decision: the full stop's
        ``min_stop_time`` if it stopped, none if it arrived rolling."""
        return self.style.min_stop_time if speed < STOPPED_SPEED else 0.0

    def leader_acceleration(self, speed: float, snapshot: PerceptionSnapshot | None) -> float:
        """[m/s^2] IDM acceleration behind the road user ahead on the ego's path (inf: none)."""
        if snapshot is None or not math.isfinite(snapshot.leader_gap):
            return math.inf
        return idm_acceleration(speed, snapshot.leader_gap, snapshot.leader_speed, self.params)

    def stop_acceleration(self, s: float, speed: float, arrived: bool) -> float:
        """[m/s^2] driving up to the stop line (or, having arrived, stopping at it)."""
        d = self.stop_s - s
        if arrived or self.style.stop_speed == 0.0:
            return stop_line_acceleration(speed, d, 0.0, self.params)
        return stop_line_acceleration(speed, d - ROLL_LEAD, self.style.stop_speed, self.params)

    def pedal(
        self, s: float, speed: float, arrived: bool, snapshot: PerceptionSnapshot | None
    ) -> float:
        """Pedal in [-1, 1] before the go: the stop line and the leader, whichever is closer.

        A stopped car that is to stay stopped is held with the full brake."""
        a = min(
            self.stop_acceleration(s, speed, arrived), self.leader_acceleration(speed, snapshot)
        )
        if speed < STOPPED_SPEED and (a <= 0.0 or arrived):  # arrived: no creeping while waiting
            return -1.0
        return pedal_for_acceleration(a, self.vehicle)
