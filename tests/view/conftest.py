"""Real run folders for the viewer's tests (real SUMO runs), made once per test session."""

from __future__ import annotations

from pathlib import Path

import pytest

from _support import REPO
from drivermodel.scenario import load_scenario
from drivermodel.sim import run_scenario

SCEN = REPO / "scenarios"
#: screenshots of the viewer, kept after the tests (git-ignored)
ARTIFACTS = REPO / "tests" / "artifacts" / "view"


@pytest.fixture(scope="session")
def coupled_60s_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A 60 s coupled run at the all-way stop: the traffic is simulated for the whole 60 s
    (``after_exit`` = 60 s), traces at every control step (the densest recording), FCD kept."""
    s = load_scenario(
        SCEN / "coupled_allway.toml",
        {
            "run.duration": 60.0,
            "run.after_exit": 60.0,
            "output.record": "control",
            "output.fcd": True,
        },
    )
    result = run_scenario(s, tmp_path_factory.mktemp("coupled60"))
    assert result.status in ("ok", "collision"), result.message
    return result.run_dir


@pytest.fixture(scope="session")
def collision_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A baseline-driver run (no arms, no decision model) forced into an unsafe gap at the
    priority junction: a collision, so PET, TTC and collision events exist."""
    s = load_scenario(
        SCEN / "priority.toml",
        {
            "demand.flows": [{"approach": "E2C", "movement": "through", "veh_per_hour": 1500}],
            "ego.insert_time": 30.0,
            "driver.params.critical_gap": 1e6,
            "driver.params.forced_go_time": 31.0,
            "driver.params.min_stop_time": 0.0,
            "run.duration": 25.0,
            "run.seed": 2,
        },
    )
    result = run_scenario(s, tmp_path_factory.mktemp("collision"))
    assert result.status == "collision", result.message
    return result.run_dir


@pytest.fixture(scope="session")
def artifacts() -> Path:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    return ARTIFACTS


@pytest.fixture(scope="session")
def weak_arm_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The two-way turn with a deliberately weakened arm (every muscle's F_max x 0.1): its
    activation QP stays infeasible, so the run loses the car (``control_lost``)."""
    s = load_scenario(SCEN / "coupled_twoway.toml", {"driver.params.body.strength_scale": 0.1})
    result = run_scenario(s, tmp_path_factory.mktemp("weak_arm"))
    assert result.summary["control_lost"], result.message
    return result.run_dir
