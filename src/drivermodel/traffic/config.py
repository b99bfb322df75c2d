"""Traffic configuration: vehicle types, demand, the ego, and the SUMO session's options.

``VType``, ``Flow``, ``Trial``, ``Vehicle`` and ``Ego`` are the one validated model of each of
these inputs: the scenario file's tables are parsed into them (``drivermodel.scenario``) and
the session gets the same objects (``TrafficConfig``). All values SI. The helpers
``net_edges`` and ``exit_edge`` read a network with sumolib and start no simulation; the
scenario parser uses them to validate edges and turns.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, StrictBool, model_validator

from drivermodel.traffic.arbitration import SIMULTANEOUS
from drivermodel.traffic.perception import PredictionParams

TURNS: dict[str, str] = {"left": "l", "through": "s", "right": "r"}  # movement -> SUMO dir


#: [veh/h] a flow's rate (times demand.scale) is 0 or within these: below, SUMO's exponential
#: headways overflow; above, one a second, beyond any approach's saturation flow (~1900 veh/h)
MIN_FLOW, MAX_FLOW = 0.01, 3600.0
#: the SUMO vType id of the ego
EGO_VTYPE = "ego"

Turn = Literal["left", "through", "right"]


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class VType(_Model):
    """A SUMO vehicle type (Krauss car-following model, SUMO's defaults for a passenger car);
    its id is its name in the scenario's ``[demand.vtypes]`` ("ego" for the ego's)."""

    accel: float = Field(2.6, gt=0, le=20)  # [m/s^2] maximum acceleration
    decel: float = Field(4.5, gt=0, le=20)  # [m/s^2] comfortable deceleration
    emergency_decel: float = Field(9.0, gt=0, le=20)  # [m/s^2] physical maximum deceleration
    length: float = Field(4.6, gt=0, le=30)  # [m] (a car ~4.6, an articulated truck ~18)
    width: float = Field(1.8, gt=0, le=5)  # [m]
    min_gap: float = Field(2.5, ge=0, le=50)  # [m] standstill gap to the leader
    max_speed: float = Field(13.9, gt=0, le=70)  # [m/s]
    sigma: float = Field(0.5, ge=0, le=1)  # [-] Krauss driver imperfection
    tau: float = Field(1.0, gt=0, le=10)  # [s] desired time headway
    speed_factor: float = Field(1.0, gt=0, le=5)  # [-] multiplier on the lane speed limit

    @model_validator(mode="after")
    def _decel_ok(self) -> VType:
        if self.decel > self.emergency_decel:
            raise ValueError(
                f"decel = {self.decel}: at most emergency_decel = {self.emergency_decel}"
            )
        return self


class Flow(_Model):
    """Poisson demand for one movement: SUMO ``period="exp(rate)"``."""

    approach: str  # edge id the flow enters the junction from, e.g. "N2C"
    movement: Turn
    veh_per_hour: float = Field(ge=0, le=MAX_FLOW)  # [veh/h] mean rate of Poisson arrivals
    vtype: str = "car"  # name of a VType
    begin: float = Field(0.0, ge=0, le=86400)  # [s]
    end: float | None = Field(None, gt=0, le=86400)  # [s]; None: the whole run

    @model_validator(mode="after")
    def _end_ok(self) -> Flow:
        if self.end is not None and self.end <= self.begin:
            raise ValueError(f"end = {self.end}: after begin = {self.begin}")
        return self


class Trial(_Model):
    """One conflicting car that appears at a given time-to-arrival and distance from the ego's
    conflict zone and drives on at constant speed ``distance / tta`` (the gap-acceptance
    experiment of Zgonnikov, Abbink & Markkula 2022: an oncoming car "appears" at TTA, d).

    Its front is placed ``distance`` before the entry of the first conflict zone it shares with
    the ego, along its path; SUMO then keeps its speed constant (speed mode 0: it neither
    brakes nor yields, as the experiment's scripted car did not).
    """

    approach: str = "E2C"  # edge id
    movement: Turn = "through"
    time: float = Field(0.0, ge=0, le=3600)  # [s] when it appears
    tta: float = Field(gt=0, le=3600)  # [s] its time-to-arrival at the conflict zone then
    distance: float = Field(gt=0, le=10000)  # [m] its distance to the conflict zone then
    vtype: str = "car"

    @property
    def speed(self) -> float:
        """[m/s] its constant speed."""
        return self.distance / self.tta


class Vehicle(_Model):
    """One scripted road user driven by SUMO like the flows' (it stops at its stop line and
    keeps SUMO's junction model): it appears at ``depart`` with its front ``distance`` before
    its stop line at ``speed``. ``violator``: it ignores the right of way and the stop (SUMO
    speed mode 23), as the flows' drawn violators do. Its SUMO id is ``Vehicle.sumo_id``."""

    approach: str  # edge id
    movement: Turn = "through"
    depart: float = Field(0.0, ge=0, le=86400)  # [s] when it appears
    distance: float = Field(50.0, ge=0, le=10000)  # [m] its front before its stop line then
    speed: float = Field(0.0, ge=0, le=70)  # [m/s] its speed then
    vtype: str = "car"
    violator: StrictBool = False  # ignores the stop and the right of way

    def sumo_id(self, index: int) -> str:
        """Its vehicle id in SUMO (``index`` is its place in ``TrafficConfig.vehicles``)."""
        return f"v{index}_{self.approach}_{self.movement}"


class Ego(_Model):
    """The driven vehicle: where it starts and which way it turns."""

    approach: str = "S2C"  # edge id the ego arrives on
    turn: Turn = "left"
    insert_time: float = Field(0.0, ge=0, le=3600)  # [s] when the ego appears
    #: [m] the ego appears this far before its stop line and drives up to it, behind any
    #: queue (0: it appears stopped at the line, as in the gap-acceptance experiment)
    approach_distance: float = Field(0.0, ge=0, le=1000)
    vtype: VType = VType()


@dataclass(frozen=True)
class TrafficConfig:
    """Everything a TrafficSession needs.

    ``courtesy_timeout``: at an all-way stop, when the ego has the right of way but has not
    entered the junction for this long, the foes held for it take their turn and the ego
    queues behind them (its arrival time is reset to that moment). 5 s is our choice: well
    beyond the 1-2 s a driver who has the turn usually takes to start, so it only triggers for a
    clearly hesitant ego; it is not taken from a published source.
    """

    net_file: Path
    flows: tuple[Flow, ...] = ()  # at their final rates (the scenario's demand.scale applied)
    vtypes: dict[str, VType] = field(default_factory=lambda: {"car": VType()})  # by SUMO id
    ego: Ego = Ego()
    trial: Trial | None = None  # the gap-acceptance experiment's single car
    vehicles: tuple[Vehicle, ...] = ()  # scripted road users (SUMO drives them)
    step_length: float = 0.05  # [s] SUMO step
    seed: int = 0  # SUMO --seed
    violator_probability: float = 0.0  # [-] share of stop-sign foes that ignore the stop
    allway_stop_wait: float = 1.0  # [s] jmAllwayStopWait, set explicitly on every vType
    courtesy_timeout: float = 5.0  # [s] see the class docstring
    output_dir: Path | None = None  # SUMO's outputs (collisions, SSM, FCD); None = a temporary
    # folder removed at close()
    fcd: bool = False  # write FCD output (needs output_dir)
    ssm: bool = True  # SSM device on the ego (TTC, DRAC, PET) writing ssm.xml
    end_time: float | None = None  # [s] SUMO --end; None = unbounded
    stop_line_tolerance: float = 2.0  # [m] front bumper this close behind the stop line = "at" it
    stopped_speed: float = 0.1  # [m/s] below this a vehicle counts as stopped
    priority_horizon: float = 8.0  # [s] minor ego loses right of way to prioritized foes this near
    perception_range: float = 250.0  # [m] radius around the junction within which foes are seen
    #: the driver's forecast of when standing road users start (see PredictionParams)
    prediction: PredictionParams = field(default_factory=PredictionParams)
    simultaneous: float = SIMULTANEOUS  # [s] all-way stop: arrivals this close are a tie

    def __post_init__(self) -> None:
        """The session's own options, and the references between the validated models."""
        for name in ("step_length", "courtesy_timeout", "stopped_speed", "perception_range"):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"TrafficConfig.{name} = {getattr(self, name)}: expected > 0")
        for name in ("allway_stop_wait", "stop_line_tolerance", "priority_horizon"):
            if not getattr(self, name) >= 0.0:
                raise ValueError(f"TrafficConfig.{name} = {getattr(self, name)}: expected >= 0")
        if not 0.0 <= self.violator_probability <= 1.0:
            raise ValueError(
                f"TrafficConfig.violator_probability = {self.violator_probability}: expected 0..1"
            )
        if self.fcd and self.output_dir is None:
            raise ValueError("TrafficConfig.fcd = True needs an output_dir")
        if self.end_time is not None and self.end_time <= self.ego.insert_time:
            raise ValueError("TrafficConfig.end_time must come after the ego's insert_time")
        ids = sorted(self.vtypes)
        if EGO_VTYPE in self.vtypes and self.vtypes[EGO_VTYPE] != self.ego.vtype:
            raise ValueError(f"vtype id {EGO_VTYPE!r} is the ego's: name the flows' type otherwise")
        if self.trial is not None and self.trial.vtype not in self.vtypes:
            raise ValueError(f"trial.vtype = {self.trial.vtype!r}: not in {ids}")
        for f in self.flows:
            if f.vtype not in self.vtypes:
                raise ValueError(f"flow ({f.approach}).vtype = {f.vtype!r}: not in {ids}")
        for v in self.vehicles:
            if v.vtype not in self.vtypes:
                raise ValueError(f"vehicle ({v.approach}).vtype = {v.vtype!r}: not in {ids}")


@lru_cache(maxsize=8)
def _read_net(net_file: str) -> Any:  # sumolib.net.Net
    import sumolib  # lazily: reading a network needs no simulation

    return sumolib.net.readNet(net_file, withInternal=True, withPedestrianConnections=False)


def read_net(net_file: str | Path) -> Any:  # sumolib.net.Net
    """The sumolib network (with internal lanes), cached per resolved path."""
    return _read_net(str(Path(net_file).resolve()))


def net_edges(net_file: str | Path) -> set[str]:
    """Ids of the network's normal (non-internal) edges."""
    return {e.getID() for e in read_net(net_file).getEdges(withInternal=False)}


def exit_edge(net_file: str | Path, approach: str, turn: str) -> str:
    """The edge a vehicle leaves on after ``turn`` from ``approach``.

    Raises ValueError if the approach edge does not exist, the turn is not one of
    ``TURNS``, or the network has no such movement.
    """
    if turn not in TURNS:
        raise ValueError(f"turn {turn!r}: expected one of {sorted(TURNS)}")
    net = read_net(net_file)
    if not net.hasEdge(approach) or net.getEdge(approach).getFunction() == "internal":
        raise ValueError(f"approach edge {approach!r} not in {net_file}")
    edge = net.getEdge(approach)
    for to_edge, conns in edge.getOutgoing().items():
        if any(c.getDirection() == TURNS[turn] for c in conns):
            return to_edge.getID()
    raise ValueError(f"no {turn} movement from {approach!r} in {net_file}")
