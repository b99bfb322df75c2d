"""The coupled driver's body and vehicle steps between two control steps, in one compiled call.

Between control steps the wheel the arms turn steers the car, whose self-aligning torque loads
the wheel at the next body step. ``CoupledDriver.integrate`` runs those n steps here, the same
steps as n of ``Body.step`` then ``Vehicle.step`` (``tests/drivers/test_coupled_fused.py``).
"""

from __future__ import annotations

from drivermodel._jit import jit
from drivermodel.body.body import Body
from drivermodel.body.step import body_step_delayed
from drivermodel.vehicle.params import VehicleParams
from drivermodel.vehicle.state import VehicleState
from drivermodel.vehicle.vehicle import Vehicle, run_kernel


def warm_up_fused_steps(body: Body) -> None:
    """Load the fused body + vehicle steps' kernel (from numba's cache, or compile it) for the
    array types of ``body``, stepping nothing (n = 0): a process's warm-up calls this, so that
    its first coupled run does not pay it."""
    k, s, o = Vehicle(VehicleParams(), VehicleState(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)).kernel_arrays(
        1e-3
    )
    body_vehicle_steps(0, 1e-3, 0.0, 0.0, k, s, o, *body.step_kernel_args(1e-3))


@jit
def body_vehicle_steps(n, dt, sat, pedal, k, s, o, *body):
    """n body steps (``step.body_step_delayed``; ``body`` = ``Body.step_kernel_args``), each
    followed by a vehicle step (``vehicle.run_kernel``) with the wheel angle it produced,
    whose self-aligning torque [N m] loads the next body step. Returns (vehicle steps done:
    n, or fewer if a wheel angle or the pedal was NaN (the body has then made one more), the
    torque fed to the last body step, the last wheel angle [rad])."""
    wheel = 0.0
    fed = sat
    for j in range(n):
        fed = sat
        wheel = body_step_delayed(dt, sat, *body)
        if wheel != wheel or pedal != pedal:
            return j, fed, wheel
        sat = run_kernel(k, s, o, wheel, pedal, dt, 1)
    return n, fed, wheel
