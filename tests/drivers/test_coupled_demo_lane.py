"""The coupled driver holds its lane at the demo's corner with its default settings (real SUMO,
the default closed-chain control law, no regrips, pure pursuit): the four phenotypes x 20
seeds turning left, and right turns on the same network.

Every run that went: inside its lane over the whole run, after the exit included
(``max_abs_lateral_offset`` <= 0.7 m: half of the 3.2 m lane less half of the 1.8 m car), off
the road nowhere, no collision, ``control_lost`` false, the right arm inside Arm26's joint
ranges. Not asserted: ``n_qp_fallback`` = 0. The distracted phenotype's 80 ms sensorimotor
delay gives short spells of infeasible solves (measured: 3-8 control steps, 0.03-0.05 s, in 4
of 6 distracted seeds; none in the other phenotypes' 22 seeds looked at).
"""

from __future__ import annotations

from concurrent.futures import ProcessPoolExecutor

import pytest

from _support import REPO
from drivermodel.body.regrip import ARM26_ELBOW_RANGE, ARM26_SHOULDER_RANGE

DEMO = REPO / "scenarios" / "coupled_allway.toml"
PRESETS = ("neutral-weak", "conservative-weak", "aggressive-weak", "distracted-weak")
LANE_HALF_ROOM = (3.2 - 1.8) / 2  # [m] the car's side at the lane's edge


def _run(args: tuple[str, int, str]) -> dict:
    import tempfile
    from pathlib import Path

    import pandas as pd

    from drivermodel.scenario import load_scenario
    from drivermodel.sim import run_scenario

    preset, seed, turn = args
    s = load_scenario(
        DEMO,
        {
            "output.ssm": False,
            "run.duration": 40.0,
            "run.seed": seed,
            "driver.params.preset": preset,
            "ego.turn": turn,
        },
    )
    with tempfile.TemporaryDirectory() as tmp:
        r = run_scenario(s, tmp)
        ts = pd.read_parquet(Path(r.run_dir) / "timeseries.parquet")
    out = dict(r.summary)
    out["run_status"] = r.status
    out["q_range"] = (
        float(ts["q_shoulder"].min()),
        float(ts["q_shoulder"].max()),
        float(ts["q_elbow"].min()),
        float(ts["q_elbow"].max()),
    )
    return out


def _runs(jobs: list[tuple[str, int, str]]) -> list[dict]:
    with ProcessPoolExecutor(2) as pool:
        return list(pool.map(_run, jobs))


def _check(s: dict, joints: bool = True) -> None:
    case = f"{s.get('preset')} seed {s['seed']}"
    assert s["run_status"] != "failed", case
    assert s["max_abs_lateral_offset"] <= LANE_HALF_ROOM, (case, s["max_abs_lateral_offset"])
    assert s["offroad_distance"] == 0.0, case
    assert s["control_lost"] is False, (case, s["control_lost_reason"])
    assert s["collision"] is False, (case, s["collision_source"], s["collision_phase"])
    if not joints:
        return
    lo_s, hi_s, lo_e, hi_e = s["q_range"]
    assert ARM26_SHOULDER_RANGE[0] <= lo_s and hi_s <= ARM26_SHOULDER_RANGE[1], case
    assert ARM26_ELBOW_RANGE[0] <= lo_e and hi_e <= ARM26_ELBOW_RANGE[1], case


@pytest.mark.slow
def test_every_demo_left_turn_stays_in_its_lane() -> None:
    runs = _runs([(p, seed, "left") for p in PRESETS for seed in range(1, 21)])
    went = [s for s in runs if s["went"]]
    assert len(went) >= 70  # of 80 (a run that never went has nothing to check)
    for s in went:
        _check(s)


@pytest.fixture(scope="module")
def right_turns() -> list[dict]:
    return _runs([("neutral-weak", seed, "right") for seed in range(1, 6)])


@pytest.mark.slow
def test_demo_right_turns_stay_in_their_lane(right_turns) -> None:
    """Right turns on the demo network (tighter than its left turns): measured 0.25-0.30 m
    largest offset over seeds 1-5 (1.5-13 m with the per-arm law)."""
    assert all(s["went"] for s in right_turns)
    for s in right_turns:
        _check(s, joints=False)


@pytest.mark.slow
@pytest.mark.xfail(
    strict=True,
    reason="the planar arm's rim point nearest the right shoulder needs ~140 deg of elbow "
    "flexion (Arm26: 130 deg) and the body has no joint-limit torque yet: measured 2.45 rad",
)
def test_demo_right_turns_keep_the_elbow_in_its_range(right_turns) -> None:
    for s in right_turns:
        _check(s)
