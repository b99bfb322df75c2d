"""What every driver is to the time loop: a small contract with named hooks.

The loop (``drivermodel.sim.loop``) calls, per traffic step, ``perceive`` with SUMO's snapshot;
per control step, ``control`` and then ``integrate``, which advances the vehicle (and the
driver's body, if it has one) over the control step's body steps; and ``trace`` whenever a
sample is recorded. A driver without a body holds ``wheel_angle`` and ``pedal`` constant over
the control step; one with a body integrates it with the vehicle at every body step (its
steering is a dynamic system).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from drivermodel.traffic import ConflictObservation, PerceptionSnapshot
from drivermodel.vehicle.params import VehicleParams
from drivermodel.vehicle.vehicle import Vehicle


@dataclass(frozen=True)
class DriverContext:
    """What a driver knows before the run starts."""

    path_xy: np.ndarray  # (N, 2) [m] reference centreline of the ego's turn
    path_s: np.ndarray  # (N,) [m] arclength along path_xy
    stop_line_s: float  # [m] arclength of the stop line on the path
    junction_exit_s: float  # [m] arclength where the path leaves the junction
    vehicle: VehicleParams
    traffic_step: float  # [s]
    control_step: float  # [s]
    body_step: float  # [s]
    rng: np.random.Generator
    network: str  # network variant or file stem, e.g. "allway_stop"


class Driver(Protocol):
    """The hooks the loop calls. ``phase`` is "approaching" (driving up to the stop line),
    "waiting" (arrived at it), "turning" (after the go) or "exited" (past the junction)."""

    trace_columns: tuple[str, ...]
    phase: str
    wheel_angle: float  # [rad] steering-wheel angle command (or the body's wheel angle)
    wheel_rate: float  # [rad/s] its rate (over the last control step, or the body's)
    pedal: float  # [-1, 1] + throttle, - brake
    t_arrive: float | None  # [s] when the ego stood at its stop line
    t_go: float | None  # [s] when the driver decided to go
    t_gap_start: float | None  # [s] when the accepted gap began to be judged
    accepted_gap: tuple[float, float] | None  # (tta [s], distance [m]) of the first foe at go
    n_rejected: int  # gaps rejected before going
    gap: ConflictObservation | None  # the road user the driver judges the gap by (latest)
    judged_tta: float  # [s] its time to arrival as the driver judges it (credit, caution)

    def perceive(self, t: float, snapshot: PerceptionSnapshot, vehicle: Vehicle) -> None: ...

    def control(self, t: float, vehicle: Vehicle) -> None: ...

    def integrate(self, vehicle: Vehicle, dt: float, n: int) -> None:
        """Advance ``vehicle`` (and the body, if any) by ``n`` body steps of ``dt`` [s]."""
        ...

    def trace(self) -> dict[str, Any]: ...

    def summary(self) -> dict[str, Any]:
        """Driver-specific fields for the run summary (phenotype, coupling, ...)."""
        ...
