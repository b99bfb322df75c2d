"""Conflict-event rates from a hand-built batch summary: counts, Wilson intervals against the
closed form, no interval from too few runs, thresholds from the batch file and the command."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from drivermodel.cli import main as cli_main
from drivermodel.errors import InputError
from drivermodel.metrics.thresholds import SafetyThresholds, thresholds_from
from drivermodel.report import build_report, rates_table
from drivermodel.report.tables import run_events

Z95 = 1.959963984540054  # standard normal 97.5 % quantile


def wilson_closed_form(k: int, n: int) -> tuple[float, float]:
    """Wilson (1927) score interval, written out independently of the package."""
    p = k / n
    centre = (p + Z95**2 / (2 * n)) / (1 + Z95**2 / n)
    half = Z95 / (1 + Z95**2 / n) * math.sqrt(p * (1 - p) / n + Z95**2 / (4 * n**2))
    return centre - half, centre + half


def hand_batch(tmp_path) -> pd.DataFrame:
    """Group A: 10 runs, PET 0.2, 0.5, 0.9 s (below 1 s) in 3, 1.2 s in 2 (below 1.5 s only),
    3 s in 2, no PET (inf: nobody through the ego's zones) in 3. Group B: 2 runs."""
    pets = [0.2, 0.5, 0.9, 1.2, 1.4, 3.0, 3.0, np.inf, np.inf, np.inf]
    rows = []
    for i, pet in enumerate(pets):
        rows.append(
            {
                "run_id": f"a{i}",
                "status": "ok",
                "phenotype": "A",
                "coupling": "weak",
                "seed": i,
                "min_pet": pet,
                "min_ttc": 1.0 if i == 0 else np.inf,  # one run below 1.5 s
                "max_drac": 4.0 if i < 2 else 1.0,  # two above 3.35 m/s^2
                "foe_min_accel": -4.5 if i < 4 else -1.0,  # four below -3 m/s^2
                "went": i != 9,
                "wait_time": np.nan if i == 9 else 2.0 + i,
                "accepted_gap_tta": np.inf if i == 8 else (3.0 if i < 2 else 6.0),
                "accepted_gap_yielding": i == 1,  # run 1's short gap was a yielding foe
                "went_without_priority": i < 5,
                "collision_sumo": False,
                "collision_footprint": i == 0,
                "run_dir": f"runs/a{i}",
            }
        )
    for i in range(2):
        rows.append({**rows[i], "run_id": f"b{i}", "phenotype": "B"})
    df = pd.DataFrame(rows)
    df.to_parquet(tmp_path / "summary.parquet", index=False)
    return df


def test_serious_conflict_rate_and_its_wilson_interval(tmp_path):
    df = hand_batch(tmp_path)
    # one 4 s unsafe-gap threshold for every movement (the default is each run's own
    # went_while_unsafe, against its movement's HCM critical gap; the hand batch has none)
    rates = rates_table(df, SafetyThresholds(unsafe_gap_tta=4.0)).set_index("phenotype")
    a = rates.loc["A"]
    assert (a["serious_conflict_k"], a["serious_conflict_n"]) == (3, 10)
    assert a["serious_conflict_rate"] == pytest.approx(0.3)
    lo, hi = wilson_closed_form(3, 10)
    assert (a["serious_conflict_ci_low"], a["serious_conflict_ci_high"]) == pytest.approx(
        (lo, hi), abs=1e-12
    )
    assert (lo, hi) == pytest.approx((0.1078, 0.6032), abs=1e-4)  # Wilson's table value
    # PET < 1.5 s: the three and 1.2, 1.4 s
    assert a["conflict_k"] == 5
    # the other events, each from its own column and threshold
    assert a["low_ttc_k"] == 1 and a["high_drac_k"] == 2 and a["foe_hard_brake_k"] == 4
    assert a["collision_k"] == 1 and a["went_without_priority_k"] == 5
    assert a["unsafe_gap_k"] == 1  # run 0 (3 s < 4 s); run 1's foe was yielding
    assert a["stall_k"] == 1  # run 9 never went
    # runs without conflicting traffic are counted, not dropped
    assert a["no_conflict_zone_user"] == 3 and a["no_conflicting_traffic"] == 1


def test_a_group_of_two_runs_gets_no_interval(tmp_path):
    df = hand_batch(tmp_path)
    b = rates_table(df).set_index("phenotype").loc["B"]
    assert b["serious_conflict_n"] == 2 and b["serious_conflict_rate"] == 1.0
    assert math.isnan(b["serious_conflict_ci_low"]) and math.isnan(b["serious_conflict_ci_high"])
    html = build_report(tmp_path, n_boot=200, n_boot_gaps=50).read_text()
    assert "2/2<br><small class='few'>too few runs</small>" in html
    metrics = pd.read_csv(tmp_path / "report" / "metrics.csv")
    wait_b = metrics[(metrics.phenotype == "B") & (metrics.metric == "wait_time")].iloc[0]
    assert wait_b["n"] == 2 and math.isnan(wait_b["ci_low"])
    wait_a = metrics[(metrics.phenotype == "A") & (metrics.metric == "wait_time")].iloc[0]
    assert wait_a["n"] == 9 and wait_a["n_missing"] == 1 and np.isfinite(wait_a["ci_low"])


def test_thresholds_from_the_batch_file_and_the_command(tmp_path, capsys):
    df = hand_batch(tmp_path)
    # SUMO's SSM PET threshold (2 s) instead of 1.5 s: the 3 s runs still are not conflicts
    t = thresholds_from({"pet_conflict": 2.0, "pet_serious": 0.6})
    ev = run_events(df[df.phenotype == "A"], t)
    assert ev["conflict"].sum() == 5 and ev["serious_conflict"].sum() == 2
    (tmp_path / "batch.toml").write_text(
        '[batch]\nname = "x"\nscenario = "s.toml"\n[report.thresholds]\npet_serious = 1.3\n'
    )
    assert cli_main(["report", str(tmp_path), "--threshold", "pet_conflict=3.5"]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0].startswith("group") and "report:" in out
    rates = pd.read_csv(tmp_path / "report" / "rates.csv").set_index("phenotype")
    assert rates.loc["A", "serious_conflict_k"] == 4  # PET < 1.3 s (the batch file)
    assert rates.loc["A", "conflict_k"] == 7  # PET < 3.5 s (the command)
    assert "pet_serious" in (tmp_path / "report" / "report.html").read_text()


@pytest.mark.parametrize(
    "args, needle",
    [
        (["--threshold", "pet_serius=1"], "a threshold name"),
        (["--threshold", "pet_serious=-1"], "a finite number >= 0"),
        (["--threshold", "pet_serious=fast"], "a finite number >= 0"),
        (["--threshold", "pet_serious"], "NAME=VALUE"),
        (["--threshold", "min_n=1"], "a whole number >= 2"),
        (["--seed", "-3"], "an integer >= 0"),
    ],
)
def test_bad_report_arguments_are_one_line_errors_and_write_nothing(tmp_path, capsys, args, needle):
    hand_batch(tmp_path)
    assert cli_main(["report", str(tmp_path), *args]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and needle in err and "Traceback" not in err
    assert not (tmp_path / "report").exists()


def test_bad_thresholds_in_a_batch_file_fail_at_load(tmp_path):
    from _support import REPO
    from drivermodel.batch import load_batch

    base = REPO / "scenarios" / "coupled_twoway.toml"
    f = tmp_path / "b.toml"
    f.write_text(
        f'[batch]\nname = "x"\nscenario = "{base}"\nseeds = [1]\n'
        "[report.thresholds]\npet_conflict = -2.0\n"
    )
    with pytest.raises(InputError) as err:
        load_batch(f)
    assert "report.thresholds.pet_conflict" in str(err.value) and str(f) in str(err.value)
    f.write_text(f'[batch]\nname = "x"\nscenario = "{base}"\nseeds = [1]\n[report]\nfoo = 1\n')
    with pytest.raises(InputError, match="report.foo"):
        load_batch(f)


def test_defaults_are_the_documented_values():
    t = SafetyThresholds()
    assert (t.pet_serious, t.pet_conflict, t.ttc, t.drac, t.foe_brake) == (1.0, 1.5, 1.5, 3.35, 3.0)
    assert t.min_n == 5
    # every threshold has its meaning and source written out for the report
    assert all(m for _, _, m in t.rows())


def test_ttc_drac_and_type_rates_are_the_path_based_events_when_recorded():
    # constant-heading TTC and DRAC say "conflict" in both runs; along the paths only run 1
    # is on a collision course, and it is a crossing conflict
    df = pd.DataFrame(
        {
            "min_ttc": [0.5, 0.5],
            "max_drac": [80.0, 80.0],
            "min_ttc_path": [np.inf, 1.0],
            "max_drac_path": [0.0, 4.0],
            "n_conflicts_crossing": [0, 1],
            "n_conflicts_merge": [0, 0],
            "n_conflicts_rear_end": [0, 0],
        }
    )
    ev = run_events(df)
    assert list(ev["low_ttc"]) == [False, True]
    assert list(ev["high_drac"]) == [False, True]
    assert list(ev["conflict_crossing"]) == [False, True]
    assert not ev["conflict_merge"].any() and not ev["conflict_rear_end"].any()
    # a table from before the path-based fields: the constant-heading ones
    old = run_events(df[["min_ttc", "max_drac"]])
    assert old["low_ttc"].all() and old["high_drac"].all()
    assert "conflict_crossing" not in old
