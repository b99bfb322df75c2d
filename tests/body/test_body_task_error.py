"""The wheel error handed to the arms is saturated (``BodyParams.task_error_max``).

The hand task's target is the hand's rim point at the target wheel angle: a point, so a wheel
error past pi aliases to the other way round the rim and the arms turn the wheel *away* from
its target. In the coupled driver's demo turns this happened after the junction exit, when a
car that had run wide asked for the wheel-range limit (-9.42 rad) with the wheel still at
+3.7 rad: the wheel wound the wrong way and the car left the road. Real Pinocchio-shaped
multibody, muscles and the activation QP; SUMO for the driver's run.

The aliasing is the per-arm law's (``control_law = "cmc"``, whose task is the hand's rim
point); these tests use it. The default closed-chain law's task is the wheel angle itself, so
it cannot alias; it saturates the error the same way.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from _support import REPO
from drivermodel.body import Body, BodyParams
from drivermodel.errors import InputError
from drivermodel.scenario import load_scenario
from drivermodel.sim import run_scenario

DT = 1e-3  # [s] body step
TARGET = 4.0  # [rad] a wheel target past pi from the wheel at rest


def _step_response(task_error_max: float, n: int = 300) -> np.ndarray:
    """Wheel angles [rad] of n body steps after a step of the target to TARGET."""
    body = Body(BodyParams(two_hands=True, task_error_max=task_error_max, control_law="cmc"))
    body.reset(0.0)
    out = np.empty(n)
    for i in range(n):
        if i % 10 == 0:  # the control step: 10 ms
            body.set_wheel_target(TARGET)
            body.control(0.0)
        body.step(DT, 0.0)
        out[i] = body.wheel_angle
    return out


def test_a_target_past_pi_turns_the_wheel_towards_it() -> None:
    theta = _step_response(1.0)
    assert theta.min() >= -1e-6  # [rad] never the wrong way
    assert theta[-1] > 0.25  # [rad] after 0.3 s: on its way (measured 0.40)
    assert np.all(np.diff(theta[50:]) > 0.0)  # still turning towards the target


def test_unsaturated_the_same_target_aliases_the_wrong_way() -> None:
    """The former form (error unsaturated): the rim point of +4 rad is that of 4 - 2 pi."""
    theta = _step_response(1e9)
    assert theta[-1] < -0.25  # [rad] measured -0.42: the wheel turned away from +4 rad
    assert abs((TARGET - 2 * math.pi) - theta[-1]) < abs(TARGET - theta[-1])


def test_task_error_max_is_checked_when_the_scenario_is_loaded() -> None:
    with pytest.raises(InputError, match="task_error_max"):
        load_scenario(
            REPO / "scenarios" / "coupled_allway.toml",
            {"driver.params.body.task_error_max": 0.0},
        )


DEMO = REPO / "scenarios" / "coupled_allway.toml"
#: the demo run that left the road after the exit (aggressive, seed 2: 5.5 m off its path,
#: 2.56 m off the road, with the wheel target at the wheel-range limit)
DEMO_RUN = {
    "driver.params.preset": "aggressive-weak",
    "run.seed": 2,
    "run.duration": 40.0,
    "driver.params.body.control_law": "cmc",
}


def _demo(tmp: Path, **extra: float) -> tuple[dict, pd.DataFrame]:
    s = load_scenario(DEMO, {"output.ssm": False, **DEMO_RUN, **extra})
    r = run_scenario(s, tmp)
    assert r.status != "failed", r.message
    return r.summary, pd.read_parquet(r.run_dir / "timeseries.parquet")


def test_the_wheel_target_never_winds_up_and_the_car_stays_on_the_road(tmp_path: Path) -> None:
    summary, ts = _demo(tmp_path)
    went = ts[ts["t"] >= summary["t_go"]]
    lead = (went["wheel_target"] - went["wheel_angle"]).abs()
    assert lead.max() <= 1.0 + 1e-9  # [rad] the target leads the wheel by task_error_max at most
    assert went["wheel_target"].abs().max() < 6.0  # [rad] far from the range limit (3 pi)
    assert summary["offroad_distance"] == 0.0
    assert summary["max_abs_lateral_offset"] < 1.2  # [m] measured 1.04 (5.51 unsaturated)


def test_unsaturated_the_demo_run_leaves_the_road(tmp_path: Path) -> None:
    """The same run in the former form: what the saturation removes (it can fail)."""
    summary, ts = _demo(tmp_path, **{"driver.params.body.task_error_max": 1e6})
    assert summary["offroad_distance"] > 1.0  # [m] measured 2.56
    assert ts["wheel_target"].abs().max() > 9.0  # [rad] wound up to the range limit
