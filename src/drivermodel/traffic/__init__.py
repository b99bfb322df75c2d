"""The one owner of SUMO (libsumo): session, ego hand-off, stop arbitration, perception.

Importing this package does not import libsumo; a ``TrafficSession`` does so when it starts.
It sets ``SUMO_HOME`` to the eclipse-sumo wheel's folder (:mod:`._sumo_home`).
"""

from drivermodel.traffic import _sumo_home  # noqa: F401  (first: before sumolib/libsumo)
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
