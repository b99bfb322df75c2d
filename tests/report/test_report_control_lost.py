"""Runs that lost the car are counted apart in the report, from a hand-built summary table:
out of the rates' n, the measures and the paired comparisons, with their criteria counted."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from drivermodel.report import metrics_table, rates_table
from drivermodel.report.batch_folder import lost_control, risk_runs
from drivermodel.report.compare import paired_comparisons


def hand_batch() -> pd.DataFrame:
    """Per coupling level 10 seeds; in "strong", seeds 0-2 lost the car (two by the QP, one
    off its lane) and collided after it, seed 3 collided while in control."""
    rows = []
    for coupling in ("weak", "strong"):
        for i in range(10):
            lost = coupling == "strong" and i < 3
            rows.append(
                {
                    "run_id": f"{coupling}{i}",
                    "status": "ok",
                    "phenotype": "A",
                    "coupling": coupling,
                    "seed": i,
                    "min_pet": 0.5 if lost else 3.0,
                    "swing_width": 5.0 if lost else 0.3 + 0.01 * i,
                    "collision_sumo": False,
                    "collision_footprint": lost or (coupling == "strong" and i == 3),
                    "control_lost": lost,
                    "control_lost_time": 40.0 if lost else np.nan,
                    "control_lost_reason": ("lane" if i == 2 else "qp_infeasible") if lost else "",
                }
            )
    return pd.DataFrame(rows)


def test_lost_runs_are_counted_apart_and_not_in_the_rates() -> None:
    df = hand_batch()
    assert lost_control(df).sum() == 3 and len(risk_runs(df)) == 17
    rates = rates_table(df).set_index("coupling")
    s = rates.loc["strong"]
    assert s["runs"] == 10 and s["control_lost"] == 3
    assert (s["control_lost_qp_infeasible"], s["control_lost_lane"]) == (2, 1)
    assert s["control_lost_offroad"] == 0
    # the one collision of a run in control, out of the 7 that kept the car
    assert (s["collision_k"], s["collision_n"]) == (1, 7)
    assert s["serious_conflict_k"] == 0 and s["collision_rate"] == pytest.approx(1 / 7)
    w = rates.loc["weak"]
    assert w["control_lost"] == 0 and (w["collision_k"], w["collision_n"]) == (0, 10)


def test_lost_runs_are_not_in_the_measures_or_the_pairs() -> None:
    df = hand_batch()
    m = metrics_table(df, np.random.default_rng(0), n_boot=200)
    swing = m[(m["metric"] == "swing_width")].set_index("coupling")
    assert swing.loc["strong", "n"] == 7
    assert swing.loc["strong", "mean"] == pytest.approx(
        np.mean([0.3 + 0.01 * i for i in range(3, 10)])
    )
    comp = paired_comparisons(df, "coupling", ["phenotype", "coupling"], np.random.default_rng(0))
    row = comp[comp["measure"] == "swing_width"].iloc[0]
    assert row["n_pairs"] == 7 and row["mean"] == pytest.approx(0.0, abs=1e-12)


def test_a_table_from_before_control_lost_counts_every_finished_run() -> None:
    df = hand_batch().drop(columns=["control_lost", "control_lost_time", "control_lost_reason"])
    rates = rates_table(df).set_index("coupling")
    assert rates.loc["strong", "control_lost"] == 0 and rates.loc["strong", "collision_n"] == 10
