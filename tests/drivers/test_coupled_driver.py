"""The coupled driver in SUMO traffic: reduces-to, safety, and the paper's findings (Fig 9-10).

Fixed-seed tests run by default; trends over >= 20 seeds are ``slow``. The findings are
measured in ``scenarios/coupled_twoway.toml`` (left turn from the minor road across moving
major-road traffic), over the turn inside the junction (phase "turning"). The paper's
findings that the model does not reproduce are strict xfails carrying the measured numbers:
they document the gap, and turn into failures the day the model reproduces them.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from _support import REPO
from drivermodel.drivers import validate_driver
from drivermodel.errors import InputError
from drivermodel.scenario import load_scenario
from drivermodel.sim import run_scenario

TWOWAY = REPO / "scenarios" / "coupled_twoway.toml"
GAP = REPO / "scenarios" / "gap_acceptance.toml"
FINDING_SEED = 6  # a seed whose accepted gap is a moving foe's (the gap matters)
PRESETS = ("aggressive-strong", "aggressive-weak", "conservative-strong", "conservative-weak")


def run(tmp: Path, scenario: Path = TWOWAY, **overrides) -> tuple[dict, pd.DataFrame]:
    s = load_scenario(scenario, {"output.ssm": False, **overrides})
    r = run_scenario(s, tmp)
    assert r.status != "failed", r.message
    return r.summary, pd.read_parquet(r.run_dir / "timeseries.parquet")


# ----------------------------------------------------------------------- parameters
def test_presets_and_validation() -> None:
    p = validate_driver("coupled", {"preset": "aggressive-strong"})
    assert p.phenotype_name == "aggressive" and p.coupling_name == "strong" and p.k > 0
    assert validate_driver("coupled", {"preset": "neutral-weak", "k_couple": 0.0}).k == 0.0
    with pytest.raises(InputError):
        validate_driver("coupled", {"preset": "reckless-strong"})
    with pytest.raises(InputError):
        validate_driver("coupled", {"x_on": 2.0, "x_full": 1.0})


@pytest.mark.parametrize(
    ("override", "field"),
    [
        ({"cognition": {"lapse_noise": 2.0}}, "driver.params.cognition.drift.lapse_noise"),
        ({"cognition": {"no_such": 1.0}}, "driver.params.cognition.no_such"),
        ({"phenotype": "reckless"}, "driver.params.phenotype"),
        ({"body": {"no_such": 1.0}}, "driver.params.body.no_such"),
        ({"body": {"tendon_model": "springy"}}, "driver.params.body.tendon_model"),
        ({"body": {"k_a": "high"}}, "driver.params.body.k_a"),
        ({"body": {"delay": -0.01}}, "driver.params.body.delay"),
        ({"body": {"regrip": "push_pull", "task_space": "rim"}}, "driver.params.body.regrip"),
    ],
)
def test_bad_component_overrides_are_errors_of_the_scenario_file(override, field) -> None:
    # resolved when the scenario is loaded, not first inside a run
    params = {"preset": "distracted-weak", **override}
    with pytest.raises(InputError) as err:
        validate_driver("coupled", params, Path("s.toml"))
    assert err.value.file == "s.toml" and err.value.field == field
    if field.endswith(".no_such") and "body" in field:
        assert err.value.accepted.startswith("not a field of the body's parameters")
        assert "k_a" in err.value.accepted  # the accepted names are listed
    with pytest.raises(InputError) as err:
        load_scenario(TWOWAY, {f"driver.params.{k}": v for k, v in params.items()})
    assert err.value.field == field and err.value.file.endswith("coupled_twoway.toml")


# ----------------------------------------------------------------------- reduces-to
def test_without_coupling_the_decision_does_not_depend_on_the_body(tmp_path: Path) -> None:
    common = {"run.seed": FINDING_SEED, "run.duration": 9.0, "driver.params.k_couple": 0.0}
    runs = [
        run(tmp_path / str(i), **common, **{"driver.params.body": body})
        for i, body in enumerate(({"k_a": 0.5}, {"k_a": 2.0, "delay": 0.05}))
    ]
    (s1, ts1), (s2, ts2) = runs
    assert s1["went"] and s2["went"]
    # the two bodies move differently ...
    n = min(len(ts1), len(ts2))
    assert not np.allclose(ts1["wheel_angle"][:n], ts2["wheel_angle"][:n], atol=1e-3)
    # ... but the decision is the same, sample for sample
    np.testing.assert_array_equal(ts1["dv"][:n].to_numpy(), ts2["dv"][:n].to_numpy())
    assert s1["t_go"] == s2["t_go"]
    assert (ts1["coupling_drift"] == 0.0).all()
    # control: with the coupling on, the same two bodies give different decision traces
    on = {**common, "driver.params.k_couple": 10.0}
    a = run(tmp_path / "a", **on, **{"driver.params.body": {"k_a": 0.5}})[1]
    b = run(tmp_path / "b", **on, **{"driver.params.body": {"k_a": 2.0, "delay": 0.05}})[1]
    m = min(len(a), len(b))
    assert not np.array_equal(a["dv"][:m].to_numpy(), b["dv"][:m].to_numpy())


# ----------------------------------------------------------------------- safety
def test_a_go_into_an_unsafe_gap_is_recorded_as_a_collision(tmp_path: Path) -> None:
    # one oncoming car 40 m away at TTA 3 s; a driver whose threshold is far below any gap
    # (theta = -20 s) goes at once, and cannot clear the car's path in time
    s, _ = run(
        tmp_path,
        GAP,
        **{
            "demand.trial.tta": 3.0,
            "demand.trial.distance": 40.0,
            "driver.params.preset": "aggressive-weak",
            "driver.params.cognition": {"theta": -20.0},
            "run.duration": 10.0,
        },
    )
    assert s["went"] and s["accepted_gap_tta"] < 3.0
    assert s["status"] == "collision" and s["collision_sumo"]
    assert "trial" in s["message"]


# ----------------------------------------------------------------------- one seed
@pytest.fixture(scope="module")
def finding_runs(tmp_path_factory) -> dict[str, tuple[dict, pd.DataFrame]]:
    """The four presets on one seed, with the hand-set ``*_illustrative`` decision phenotypes
    these single-seed margins were set with (the shipped conservative / aggressive were those
    until issue 14). The shipped, fitted phenotypes are held to the same findings over 20
    seeds below (slow) and at the four-way stop (``test_allway_findings.py``)."""
    tmp = tmp_path_factory.mktemp("findings")
    return {
        p: run(
            tmp,
            **{
                "driver.params.preset": p,
                "driver.params.phenotype": f"{p.partition('-')[0]}_illustrative",
                "run.seed": FINDING_SEED,
                "run.duration": 30.0,
            },
        )
        for p in PRESETS
    }


def outward_swing(ts: pd.DataFrame, turn: str = "left") -> float:
    """[m] the largest outward deviation (to the right of a left turn) of the trace's own
    lateral offset while turning: the independent check of the metrics' ``swing_out``."""
    rows = ts[ts["phase"] == "turning"]
    if rows.empty:
        return float("nan")
    off = rows["lateral_offset"].to_numpy()
    return float(max(np.max(-off if turn == "left" else off), 0.0))


def time_at_max_intensity(ts: pd.DataFrame, threshold: float = 1.0 - 1e-9) -> float:
    """[s] time with the go signal at 1 while turning, counted from the trace's samples: the
    independent check of the driver's own ``time_at_max_intensity``."""
    rows = ts[ts["phase"] == "turning"]
    if len(rows) < 2:
        return 0.0
    dt = float(np.median(np.diff(rows["t"].to_numpy())))
    return float(np.count_nonzero(rows["go_signal"].to_numpy() >= threshold) * dt)


def test_fixed_seed_runs_turn_into_the_exit_lane(finding_runs) -> None:
    for preset, (s, ts) in finding_runs.items():
        assert s["status"] == "ok" and s["went"], preset
        assert s["ego_on_exit_edge"], preset
        assert s["accepted_gap_tta"] is not None  # a moving foe's gap: the gap matters
        # the run metrics' outward swing and the driver's time at max intensity agree with
        # the ones from the time series
        assert s["swing_out"] == pytest.approx(outward_swing(ts), abs=0.02)
        assert s["time_at_max_intensity"] == pytest.approx(time_at_max_intensity(ts), abs=0.11)


def test_fixed_seed_aggressive_swings_wider_than_conservative(finding_runs) -> None:
    sw = {p: outward_swing(ts) for p, (_, ts) in finding_runs.items()}
    assert sw["aggressive-weak"] > sw["conservative-weak"] + 0.05, sw
    assert sw["aggressive-strong"] > sw["conservative-strong"], sw


def test_fixed_seed_strong_coupling_swings_wider(finding_runs) -> None:
    sw = {p: outward_swing(ts) for p, (_, ts) in finding_runs.items()}
    assert sw["conservative-strong"] > sw["conservative-weak"] + 0.05, sw
    assert sw["aggressive-strong"] > sw["aggressive-weak"], sw
    # the mechanism: the coupling adds drift during the turn (left-turn muscles work)
    for phen in ("aggressive", "conservative"):
        strong = finding_runs[f"{phen}-strong"][1]
        weak = finding_runs[f"{phen}-weak"][1]
        turn = lambda ts: ts[ts.phase == "turning"]  # noqa: E731
        assert turn(strong).coupling_drift.mean() > turn(weak).coupling_drift.mean() > 0


def test_fixed_seed_aggressive_strong_longer_at_max_intensity(finding_runs) -> None:
    t = {p: time_at_max_intensity(ts) for p, (_, ts) in finding_runs.items()}
    assert t["aggressive-strong"] >= 2.0 * t["conservative-strong"], t
    assert t["aggressive-strong"] > 0.5


# ----------------------------------------------------------------------- trends
N_SEEDS = 20


@pytest.fixture(scope="module")
def trend_runs(tmp_path_factory) -> dict[str, list[dict]]:
    tmp = tmp_path_factory.mktemp("trends")
    out: dict[str, list[dict]] = {}
    for p in (*PRESETS, "distracted-weak", "neutral-weak"):
        for seed in range(100, 100 + N_SEEDS):
            over = {"driver.params.preset": p, "run.seed": seed, "run.duration": 30.0}
            if p.startswith(("distracted", "neutral")):
                over["run.duration"] = 8.0  # the stall window only
            s = load_scenario(TWOWAY, {"output.ssm": False, "run.after_exit": 0.0, **over})
            r = run_scenario(s, tmp)
            assert r.status != "failed", r.message
            out.setdefault(p, []).append(r.summary)
    return out


def _values(runs: list[dict], key: str) -> np.ndarray:
    return np.array([np.nan if s.get(key) is None else s[key] for s in runs], dtype=float)


@pytest.mark.slow
def test_trend_safety_every_completed_run_ends_on_the_exit_lane(trend_runs) -> None:
    # the exit edges of these networks have one lane, so the exit edge is the exit lane
    n = 0
    for p in PRESETS:
        for s in trend_runs[p]:
            if s["status"] == "ok" and s["went"]:
                if s["t_go"] < 5.0 + 30.0 - 15.0:  # a go with 15 s left must have finished
                    assert s["end_reason"] == "exited", (p, s["seed"], s["message"])
                    assert s["ego_on_exit_edge"], (p, s["seed"], s["ego_final_edge"])
                    n += 1
    assert n >= 70


@pytest.mark.slow
def test_trend_conservative_waits_longer_and_takes_fewer_unsafe_gaps(trend_runs) -> None:
    cons, aggr = trend_runs["conservative-weak"], trend_runs["aggressive-weak"]
    w_c, w_a = _values(cons, "wait_time"), _values(aggr, "wait_time")
    w_c = np.where(np.isnan(w_c), 30.0, w_c)  # no go in the run: waited at least that long
    w_a = np.where(np.isnan(w_a), 30.0, w_a)
    assert np.mean(w_c) > np.mean(w_a)
    assert np.mean(w_c >= w_a) >= 0.9  # seed by seed, in the same traffic
    unsafe = 7.1  # [s] HCM 2010 critical gap of a minor-road left turn
    g_c, g_a = _values(cons, "accepted_gap_tta"), _values(aggr, "accepted_gap_tta")
    assert np.sum(g_c < unsafe) <= np.sum(g_a < unsafe)
    # among gaps that matter (a moving foe), conservative accepts the longer ones
    assert np.nanmean(g_c[g_c < 30]) >= np.nanmean(g_a[g_a < 30])


@pytest.mark.slow
def test_trend_distracted_stalls_more_often(trend_runs) -> None:
    window = 3.0  # [s] after arrival and the full stop
    stall = {
        p: np.mean([not (s["went"] and s["wait_time"] <= window) for s in trend_runs[p]])
        for p in ("distracted-weak", "neutral-weak")
    }
    assert stall["distracted-weak"] >= stall["neutral-weak"] + 0.15, stall  # >= 3 seeds in 20
    # and when it goes, it has waited longer on average (glances away hold the decision)
    wait = {
        p: np.nanmean(_values(trend_runs[p], "wait_time"))
        for p in ("distracted-weak", "neutral-weak")
    }
    assert wait["distracted-weak"] > wait["neutral-weak"] + 0.2, wait


def _paired(runs_a: list[dict], runs_b: list[dict], key: str) -> tuple[np.ndarray, np.ndarray]:
    """Values of ``key`` for the seeds where both drivers went (same traffic, same seed)."""
    a, b = _values(runs_a, key), _values(runs_b, key)
    both = np.array([x["went"] and y["went"] for x, y in zip(runs_a, runs_b, strict=True)])
    return a[both], b[both]


@pytest.mark.slow
def test_trend_strong_coupling_swings_wider(trend_runs) -> None:
    for phen in ("aggressive", "conservative"):
        strong, weak = _paired(
            trend_runs[f"{phen}-strong"], trend_runs[f"{phen}-weak"], "swing_out"
        )
        assert len(strong) >= 15
        assert np.mean(strong) > np.mean(weak), phen
        assert np.mean(strong >= weak - 0.002) >= 0.9, phen  # seed by seed


@pytest.mark.slow
def test_trend_aggressive_swings_wider_than_conservative(trend_runs) -> None:
    for coupling in ("weak", "strong"):
        a, c = _paired(
            trend_runs[f"aggressive-{coupling}"],
            trend_runs[f"conservative-{coupling}"],
            "swing_out",
        )
        assert len(a) >= 15
        assert np.mean(a) > np.mean(c), coupling
        assert np.mean(a >= c - 0.002) >= 0.8, coupling  # seed by seed


@pytest.mark.slow
def test_trend_aggressive_strong_longer_at_max_intensity(trend_runs) -> None:
    t_a, t_c = _paired(
        trend_runs["aggressive-strong"], trend_runs["conservative-strong"], "time_at_max_intensity"
    )
    assert len(t_a) >= 15
    assert np.mean(t_a) >= 1.5 * np.mean(t_c), (t_a.mean(), t_c.mean())
    assert np.mean(t_a >= t_c) >= 0.9


def test_arm_control_period_must_be_a_multiple_of_the_control_step(tmp_path: Path) -> None:
    # refused when the scenario is loaded (before: a run that failed)
    over = {"run.duration": 1.0, "driver.params.arm_control_period": 0.015}
    msg = pytest.raises(InputError, load_scenario, TWOWAY, over).value.one_line()
    assert "driver.params.arm_control_period = 0.015" in msg
    assert "a whole multiple of rates.control_step = 0.01 s" in msg
    ok = load_scenario(TWOWAY, {**over, "driver.params.arm_control_period": 0.02})
    assert ok.driver.typed_params().arm_control_period == 0.02


@pytest.mark.slow
def test_trend_conservative_goes_into_an_unsafe_gap_less_often(tmp_path: Path) -> None:
    # the gap-acceptance experiment's shortest gap: one car at TTA 4 s, 90 m (below the
    # HCM 2010 critical gap of a major-road left turn, 4.1 s); 20 seeds per preset
    went = {}
    for preset in ("conservative-weak", "aggressive-weak"):
        n = 0
        for seed in range(N_SEEDS):
            s, _ = run(
                tmp_path,
                GAP,
                **{
                    "demand.trial.tta": 4.0,
                    "demand.trial.distance": 90.0,
                    "driver.params.preset": preset,
                    "run.seed": seed,
                    "run.duration": 5.0,
                },
            )
            n += bool(s["go_on_first_gap"] and s["t_go"] - s["t_first_conflict"] <= 2.5)
        went[preset] = n
    assert went["aggressive-weak"] >= 3, went
    assert went["conservative-weak"] < went["aggressive-weak"], went


# ------------------------------------------------------------ trends in filled-up traffic
WARM_INSERT = 60.0  # [s] the ego arrives once the flows have filled the roads


@pytest.fixture(scope="module")
def warm_runs(tmp_path_factory) -> dict[str, list[dict]]:
    """The four presets on 20 seeds with the ego arriving in full traffic: the conservative
    driver waits for its own (larger) gaps, so the two phenotypes no longer share a gap."""
    tmp = tmp_path_factory.mktemp("warm")
    out: dict[str, list[dict]] = {}
    for p in (*PRESETS, "neutral-weak", "distracted-weak"):
        for seed in range(100, 100 + N_SEEDS):
            over = {
                "driver.params.preset": p,
                "run.seed": seed,
                "run.duration": 30.0,
                "run.after_exit": 0.0,
                "ego.insert_time": WARM_INSERT,
                "output.ssm": False,
            }
            r = run_scenario(load_scenario(TWOWAY, over), tmp)
            assert r.status != "failed", r.message
            out.setdefault(p, []).append(r.summary)
    return out


@pytest.mark.slow
def test_trend_in_full_traffic_the_findings_hold_on_average(warm_runs) -> None:
    w = warm_runs
    for coupling in ("weak", "strong"):  # aggressive swings wider than conservative
        a, c = _paired(w[f"aggressive-{coupling}"], w[f"conservative-{coupling}"], "swing_out")
        assert np.mean(a) > np.mean(c), coupling
    for phen in ("aggressive", "conservative"):  # strong coupling swings wider
        s, k = _paired(w[f"{phen}-strong"], w[f"{phen}-weak"], "swing_out")
        assert np.mean(s) > np.mean(k) and np.mean(s >= k - 0.002) >= 0.9, phen
    t_a, t_c = _paired(w["aggressive-strong"], w["conservative-strong"], "time_at_max_intensity")
    assert np.mean(t_a) >= 1.5 * np.mean(t_c), (t_a.mean(), t_c.mean())
    # conservative waits longer (no go in the run: waited at least its length) and goes into
    # fewer gaps shorter than the HCM 2010 critical gap (7.1 s)
    wait = {p: np.nan_to_num(_values(w[p], "wait_time"), nan=30.0) for p in PRESETS}
    assert np.mean(wait["conservative-weak"]) > np.mean(wait["aggressive-weak"])
    gaps = {p: _values(w[p], "accepted_gap_tta") for p in PRESETS}
    assert np.sum(gaps["conservative-weak"] < 7.1) < np.sum(gaps["aggressive-weak"] < 7.1)


@pytest.mark.slow
def test_in_full_traffic_no_collision_in_a_go_judged_safe(warm_runs) -> None:
    """The two-way stop with the roads filled (ego at 60 s), 20 seeds per phenotype: a go with
    no non-yielding road user due within the movement's critical gap (``went_while_unsafe``
    false: standing and starting road users with priority included, by their start forecast)
    never ends in a collision; conservative never collides more often than aggressive."""
    for preset, runs in warm_runs.items():
        for s in runs:
            if s["went"] and not s["went_while_unsafe"]:
                assert not s["collision_sumo"], (preset, s["seed"], s["message"])
    col = {p: sum(bool(s["collision_sumo"]) for s in rs) for p, rs in warm_runs.items()}
    for coupling in ("weak", "strong"):
        assert col[f"conservative-{coupling}"] <= col[f"aggressive-{coupling}"], col
