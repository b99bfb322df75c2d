"""The numba-compiled kernels (body and vehicle) and the same code run as plain Python agree."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

SRC = Path(__file__).resolve().parents[2] / "src"

SCRIPT = """
import json, math, numpy as np
from drivermodel.body import Body, BodyParams
b = Body(BodyParams(two_hands=True))
b.set_wheel_target(0.3, 0.5)
for i in range(60):
    if i % 10 == 0:
        b.control(0.5)
    b.step(1e-3, 0.5)
from drivermodel.vehicle import Vehicle, VehicleParams, VehicleState
car = Vehicle(VehicleParams(), VehicleState(0.0, 0.0, 0.3, 2.5, 0.0, 0.0))
for i in range(3000):  # through the kinematic, blended and dynamic regimes
    car.step(1.5 * math.sin(i / 400.0), 0.4, 1e-3)
print(json.dumps({"q": b.q.tolist(), "a": b.activations.tolist(), "numba": __import__(
    "drivermodel._jit", fromlist=["HAVE_NUMBA"]).HAVE_NUMBA, "car": list(car.state) + [
    car.lateral_acceleration, car.self_aligning_torque]}))
"""


def _run(no_numba: bool) -> dict:
    env = dict(os.environ, PYTHONPATH=str(SRC))
    if no_numba:
        env["DRIVERMODEL_NO_NUMBA"] = "1"
    out = subprocess.run(
        [sys.executable, "-c", SCRIPT], capture_output=True, text=True, env=env, check=True
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_compiled_and_python_kernels_agree() -> None:
    jit, py = _run(False), _run(True)
    assert py["numba"] is False
    np.testing.assert_allclose(jit["q"], py["q"], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(jit["a"], py["a"], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(jit["car"], py["car"], rtol=1e-9, atol=1e-12)
    assert jit["car"][3] > 5.0  # v_x: the car left the kinematic band
