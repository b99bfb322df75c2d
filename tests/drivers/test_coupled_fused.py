"""The coupled driver's fused body + vehicle step (one compiled call per control step, issue
17) gives the same run, bit for bit, as the body and vehicle stepped one Python call at a time
(``CoupledDriver.body_step`` then ``Vehicle.step``, the loop it replaced)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from _support import REPO
from drivermodel.drivers import validate_driver
from drivermodel.drivers.base import DriverContext
from drivermodel.drivers.coupled import CoupledDriver
from drivermodel.scenario import load_scenario
from drivermodel.sim import run_scenario
from drivermodel.vehicle.params import VehicleParams
from drivermodel.vehicle.state import VehicleState
from drivermodel.vehicle.vehicle import Vehicle


def _stepwise(self: CoupledDriver, vehicle, dt: float, n: int) -> None:
    sat, pedal = vehicle.self_aligning_torque, self.pedal
    for _ in range(n):
        sat = vehicle.step(self.body_step(dt, sat), pedal, dt)


def _run(tmp: Path, overrides: dict) -> tuple[dict, pd.DataFrame]:
    s = load_scenario(REPO / "scenarios" / "coupled_twoway.toml", overrides)
    r = run_scenario(s, tmp)
    assert r.status != "failed", r.message
    return r.summary, pd.read_parquet(r.run_dir / "timeseries.parquet")


@pytest.mark.parametrize("preset", ["aggressive-strong", "distracted-weak"])
def test_fused_steps_equal_the_stepwise_loop(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, preset: str
) -> None:
    # distracted: a sensorimotor delay, so the delay ring is stepped inside the fused call
    ov = {"output.ssm": False, "run.seed": 6, "run.duration": 14.0}
    s_fused, fused = _run(tmp_path / "fused", {**ov, "driver.params.preset": preset})
    monkeypatch.setattr(CoupledDriver, "integrate", _stepwise)
    s_step, step = _run(tmp_path / "step", {**ov, "driver.params.preset": preset})
    if preset == "aggressive-strong":
        assert s_fused["went"]  # the turn was simulated
    pd.testing.assert_frame_equal(fused, step, check_exact=True)
    assert s_fused["swing_out"] == s_step["swing_out"]


def _driver_and_vehicle() -> tuple[CoupledDriver, Vehicle]:
    xy = np.column_stack([np.linspace(0.0, 50.0, 11), np.zeros(11)])
    vp = VehicleParams()
    ctx = DriverContext(
        path_xy=xy, path_s=xy[:, 0].copy(), stop_line_s=30.0, junction_exit_s=45.0, vehicle=vp,
        traffic_step=0.05, control_step=0.01, body_step=0.001, rng=np.random.default_rng(1),
        network="test",
    )  # fmt: skip
    driver = CoupledDriver(validate_driver("coupled", {"preset": "aggressive-strong"}), ctx)
    return driver, Vehicle(vp, VehicleState(0.0, 0.0, 0.0, 5.0, 0.0, 0.0))


@pytest.mark.parametrize("fused", [True, False])
def test_a_nan_wheel_angle_stops_the_steps_with_the_vehicle_step_error(fused: bool) -> None:
    driver, vehicle = _driver_and_vehicle()
    driver.control(0.0, vehicle)
    driver.integrate(vehicle, 0.001, 10) if fused else _stepwise(driver, vehicle, 0.001, 10)
    state = vehicle.state
    driver.body.q[0] = math.nan  # a body gone wrong
    with pytest.raises(ValueError, match="Vehicle step: steering nan"):
        driver.integrate(vehicle, 0.001, 10) if fused else _stepwise(driver, vehicle, 0.001, 10)
    assert vehicle.state == state  # the vehicle did not step on the NaN
    assert driver.body.time == pytest.approx(0.011, abs=1e-12)  # the body made its one step
