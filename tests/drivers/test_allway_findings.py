"""The four-way stop decided by the traffic, over 20 seeds per preset (slow): the phenotypes'
waits, out-of-turn goes, stalls and safety, and the paper's Fig 9-10 findings, at the demo
demand of ``scenarios/coupled_allway.toml`` (the ego drives up from 80 m at t = 30 s, when the
roads have filled; 60 s runs). ``python analysis/coupled_findings.py DIR --run --allway``
regenerates the numbers.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.stats import mannwhitneyu

from _support import REPO, run_summaries

ALLWAY = REPO / "scenarios" / "coupled_allway.toml"
SEEDS = range(1, 21)
PRESETS = (
    "neutral-weak",
    "conservative-weak",
    "aggressive-weak",
    "distracted-weak",
    "conservative-strong",
    "aggressive-strong",
)
DURATION = 60.0  # [s] the scenario's run.duration: a driver that never went waited this long

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> dict[str, list[dict]]:
    tmp = tmp_path_factory.mktemp("allway")
    grid = [
        {"driver.params.preset": p, "run.seed": s, "output.ssm": False, "run.after_exit": 0.0}
        for p in PRESETS
        for s in SEEDS
    ]
    summaries = run_summaries(ALLWAY, grid, tmp)
    out: dict[str, list[dict]] = {}
    for over, s in zip(grid, summaries, strict=True):
        out.setdefault(over["driver.params.preset"], []).append(s)
    return out


def _values(runs: list[dict], key: str) -> np.ndarray:
    return np.array([np.nan if s.get(key) is None else s[key] for s in runs], dtype=float)


def _wait(runs: list[dict]) -> np.ndarray:
    """Wait from the arrival to the go [s]; a driver that never went waited the whole run."""
    return np.nan_to_num(_values(runs, "wait_time"), nan=DURATION)


def test_conservative_waits_at_least_1s_longer_than_aggressive(runs) -> None:
    w_c, w_a = _wait(runs["conservative-weak"]), _wait(runs["aggressive-weak"])
    assert np.mean(w_c) >= np.mean(w_a) + 1.0, (np.mean(w_c), np.mean(w_a))
    p = mannwhitneyu(w_c, w_a, alternative="greater").pvalue  # one-sided rank test
    assert p < 0.01, p


def test_neutral_waits_less_than_conservative(runs) -> None:
    assert np.mean(_wait(runs["neutral-weak"])) < np.mean(_wait(runs["conservative-weak"]))


def test_distracted_stalls_in_a_fifth_of_the_runs_neutral_in_none(runs) -> None:
    """Issue 14: the distracted driver stalls at the stop (no go within 10 s of its turn,
    ``stall_after_turn``) in >= 20 % of the 20 runs; the neutral driver never does."""
    stall_d = _values(runs["distracted-weak"], "stall_after_turn")
    stall_n = _values(runs["neutral-weak"], "stall_after_turn")
    assert np.mean(stall_d) >= 0.2, stall_d
    assert np.sum(stall_n) == 0, stall_n
    extra = np.mean(_wait(runs["distracted-weak"])) - np.mean(_wait(runs["neutral-weak"]))
    assert extra >= 2.0, extra  # and it waits longer on average


def test_aggressive_goes_out_of_turn_more_often_than_conservative(runs) -> None:
    n = {p: np.nansum(_values(runs[p], "went_without_priority")) for p in runs}
    assert n["aggressive-weak"] > n["conservative-weak"], n
    assert n["aggressive-weak"] >= 3, n  # it happens, not once by chance


def test_no_collision_in_a_go_judged_safe(runs) -> None:
    for preset, rs in runs.items():
        for s in rs:
            if s["went"] and not s["went_while_unsafe"]:
                assert not s["collision_sumo"], (preset, s["seed"], s["message"])
    col = {p: sum(bool(s["collision_sumo"]) for s in rs) for p, rs in runs.items()}
    assert col["conservative-weak"] <= col["aggressive-weak"], col
    assert col["conservative-strong"] <= col["aggressive-strong"], col


def test_every_go_reaches_the_exit_lane(runs) -> None:
    for preset, rs in runs.items():
        for s in rs:
            if s["went"] and s["t_go"] < 30.0 + DURATION - 15.0 and not s["collision_sumo"]:
                assert s["ego_on_exit_edge"], (preset, s["seed"], s["ego_final_edge"])


def test_fig10_aggressive_swings_wider_than_conservative(runs) -> None:
    for coupling in ("weak", "strong"):
        a = np.nanmean(_values(runs[f"aggressive-{coupling}"], "swing_out"))
        c = np.nanmean(_values(runs[f"conservative-{coupling}"], "swing_out"))
        assert a > c, (coupling, a, c)


def test_fig10_strong_coupling_swings_wider(runs) -> None:
    for phen in ("aggressive", "conservative"):
        s = np.nanmean(_values(runs[f"{phen}-strong"], "swing_out"))
        w = np.nanmean(_values(runs[f"{phen}-weak"], "swing_out"))
        assert s > w, (phen, s, w)


def test_fig9_aggressive_strong_longer_at_max_intensity(runs) -> None:
    a = np.nanmean(_values(runs["aggressive-strong"], "time_at_max_intensity"))
    c = np.nanmean(_values(runs["conservative-strong"], "time_at_max_intensity"))
    assert a >= 1.5 * c, (a, c)
