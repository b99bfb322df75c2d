"""The car: steering-wheel angle and pedal -> planar vehicle dynamics -> pose.

- :class:`VehicleParams` (``params``): a cited mid-size passenger car;
- :class:`VehicleState` (``state``): CG pose and body-frame velocities;
- ``models``: kinematic and linear dynamic bicycle as pure functions (Rajamani 2012);
- :class:`Vehicle` (``vehicle``): the stateful 1 ms stepper (kinematic/dynamic blend,
  pedal limits, self-aligning torque, SUMO front-bumper pose, :func:`navigational_angle`);
- ``control``: pure pursuit (Coulter 1992), two-point steering (Salvucci & Gray 2004), speed
  control and curve speed profiles, on a :class:`~drivermodel.polyline.Polyline` path.

This package imports nothing from traffic, cognition or body.
"""

from drivermodel.vehicle.control import (
    SpeedControlGains,
    SpeedController,
    SpeedProfile,
    TwoPointGains,
    TwoPointSteering,
    pure_pursuit,
)
from drivermodel.vehicle.params import VehicleParams
from drivermodel.vehicle.state import VehicleState
from drivermodel.vehicle.vehicle import Vehicle, heading_from_navigational, navigational_angle

__all__ = [
    "SpeedControlGains",
    "SpeedController",
    "SpeedProfile",
    "TwoPointGains",
    "TwoPointSteering",
    "Vehicle",
    "VehicleParams",
    "VehicleState",
    "heading_from_navigational",
    "navigational_angle",
    "pure_pursuit",
]
