"""The one owner of SUMO (libsumo): session, ego hand-off, stop arbitration, perception.

Importing this package does not import libsumo; a ``TrafficSession`` does so when it starts.
It sets ``SUMO_HOME`` to the eclipse-sumo wheel's folder (``sumo.use_wheel_sumo_home``).
"""

from drivermodel.traffic.sumo import use_wheel_sumo_home

use_wheel_sumo_home()  # first: before sumolib or libsumo is imported

# ruff: noqa: E402
from drivermodel.traffic.config import (
    Ego,
    Flow,
    TrafficConfig,
    Trial,
    Vehicle,
    VType,
    exit_edge,
    net_edges,
)
from drivermodel.traffic.network import ConflictZone, FoePathSpan, TurnPath
from drivermodel.traffic.perception import (
    CollisionRecord,
    ConflictObservation,
    FoePathState,
    FoeState,
    PerceptionSnapshot,
)
from drivermodel.traffic.session import TrafficSession

__all__ = [
    "CollisionRecord",
    "ConflictObservation",
    "ConflictZone",
    "Ego",
    "Flow",
    "FoePathSpan",
    "FoePathState",
    "FoeState",
    "PerceptionSnapshot",
    "TrafficConfig",
    "TrafficSession",
    "TurnPath",
    "Trial",
    "VType",
    "Vehicle",
    "exit_edge",
    "net_edges",
]
