"""``control_lost`` on hand-made traces with known answers (``drivermodel.metrics.control``).

A straight road along y (the reference path x = 0, one 3.2 m lane), a 1.8 m wide car: inside
its lane up to 0.7 m of offset, out of it by more than 1 m beyond 1.7 m; its side reaches the
road's edge (x = 1.6 m) at 0.7 m. The QP criterion: a spell of fallback solves longer than
0.1 s without a break, measured by the coupled driver's ``FallbackSpells`` at the QP's rate.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from drivermodel.drivers.qp_spells import FallbackSpells
from drivermodel.metrics import compute_run_metrics
from drivermodel.metrics.control import control_lost_reason, lane_width
from drivermodel.metrics.params import MetricParams
from drivermodel.metrics.thresholds import ControlLostThresholds

DT = 0.05  # [s] the trace's sampling (the traffic step)
EGO_L, EGO_W = 4.6, 1.8  # [m]
LANE = 3.2  # [m]
GEOMETRY = {
    "reference_path": [[0.0, -100.0], [0.0, 100.0]],
    "conflict_zones": [],
    "exit_edge": "X",
    "lanes": {"X_0": [[0.0, -100.0], [0.0, 100.0]]},
    "lane_widths": {"X_0": LANE},
}


def trace(offset: np.ndarray, **cols: object) -> pd.DataFrame:
    """Northbound at 5 m/s with lateral offset ``offset`` [m] (to the right: +x), one sample
    per ``DT``; the contract's columns, the position consistent with the offset."""
    n = len(offset)
    t = np.round(np.arange(n) * DT, 10)
    y = -20.0 + 5.0 * t
    psi = math.pi / 2
    df = pd.DataFrame(
        {
            "t": t,
            "phase": "turning",
            "x": offset,
            "y": y,
            "psi": psi,
            "front_x": offset,
            "front_y": y + 0.5 * EGO_L,
            "speed": 5.0,
            "lat_acc": 0.0,
            "wheel_rate": 0.0,
            "path_s": y + 100.0,
            "lateral_offset": -np.asarray(offset, float),  # left of the path is positive
            "gap_foe": "",
            "gap_tta": np.inf,
            "gap_distance": np.inf,
            "go": True,
        }
    )
    for k, v in cols.items():
        df[k] = v
    return df


def metrics(ts: pd.DataFrame, geometry: dict | None = None) -> dict:
    return compute_run_metrics(ts, pd.DataFrame(), geometry or GEOMETRY, EGO_L, EGO_W)


def test_the_thresholds_are_the_issues() -> None:
    th = ControlLostThresholds()
    assert (th.lane_excess, th.offroad, th.qp_infeasible) == (1.0, 0.0, 0.1)
    assert lane_width(GEOMETRY, MetricParams()) == LANE
    assert lane_width({}, MetricParams()) == MetricParams().lane_width


def test_a_car_inside_its_lane_keeps_control() -> None:
    # the whole lane used (0.7 m each way), the road's edge not crossed: kept
    off = 0.7 * np.sin(np.linspace(0, 4 * np.pi, 80)) * (1 - 1e-9)
    m = metrics(trace(off))
    assert m["control_lost"] is False
    assert math.isnan(m["control_lost_time"]) and control_lost_reason(m) == ""
    # the side's excess over the lane's edge: |offset| + 0.9 - 1.6, just inside (<= 0)
    assert m["lane_excess_max"] == pytest.approx(np.abs(off).max() - 0.7, abs=1e-12)
    assert -1e-3 < m["lane_excess_max"] <= 0.0
    assert math.isnan(m["qp_fallback_longest"])  # no QP in this trace: the criterion is void


def test_out_of_the_lane_by_more_than_1_m_at_the_interpolated_crossing() -> None:
    # the road edge far away (a wide road: lanes on both sides), the offset ramps at 1 m/s
    geometry = GEOMETRY | {
        "lanes": {f"X_{k}": [[3.2 * k, -100.0], [3.2 * k, 100.0]] for k in range(-2, 3)},
        "lane_widths": {f"X_{k}": LANE for k in range(-2, 3)},
    }
    off = np.arange(60) * DT * 1.0  # [m] 1 m/s to the right, to 2.95 m
    m = metrics(trace(off), geometry)
    assert m["control_lost"] is True and control_lost_reason(m) == "lane"
    # the side 1 m beyond the lane's edge: offset 1.7 m = 0.7 m + 1 m, at t = 1.7 s
    assert m["control_lost_time"] == pytest.approx(1.7, abs=1e-9)
    assert m["lane_excess_max"] == pytest.approx(off.max() + 0.9 - 1.6, abs=1e-9)
    # up to just 1 m beyond the edge: kept (the criterion is strict)
    m = metrics(trace(np.minimum(off, 1.7 - 1e-9)), geometry)
    assert m["control_lost"] is False


def test_leaving_the_road_comes_first_on_a_one_lane_road() -> None:
    # one 3.2 m lane is the whole road: its edge at x = 1.6 m, the car's side there at 0.7 m
    off = np.arange(60) * DT * 0.5  # [m] 0.5 m/s to the right
    m = metrics(trace(off))
    assert m["control_lost"] is True and control_lost_reason(m) == "offroad"
    assert m["control_lost_time"] == pytest.approx(1.4, abs=1e-6)
    assert m["offroad_distance"] == pytest.approx(off.max() - 0.7, abs=1e-6)
    kept = metrics(trace(np.minimum(off, 0.7 - 1e-6)))
    assert kept["control_lost"] is False and kept["offroad_distance"] == 0.0


def spell_trace(n_fallback: int, first: int = 101, n_samples: int = 80) -> pd.DataFrame:
    """A car on its path whose QP (10 ms period) falls back for ``n_fallback`` consecutive
    solves from solve ``first``; sampled every 50 ms as the loop samples the driver."""
    spells = FallbackSpells(0.01)
    per_sample = round(DT / 0.01)
    rows = []
    for i in range(n_samples):
        rows.append(spells.sample())  # the loop records before the step's control
        for k in range(per_sample):
            j = i * per_sample + k
            spells.solved(j * 0.01, first <= j < first + n_fallback)
    spell, start = np.array(rows).T
    return trace(np.zeros(n_samples), qp_fallback_spell=spell, qp_fallback_spell_start=start)


@pytest.mark.parametrize(
    ("n_fallback", "lost"),
    [(1, False), (10, False), (11, True), (40, True)],
)
def test_qp_infeasible_for_more_than_0_1_s_without_a_break(n_fallback: int, lost: bool) -> None:
    m = metrics(spell_trace(n_fallback))
    assert m["qp_fallback_longest"] == pytest.approx(n_fallback * 0.01, abs=1e-12)
    assert m["control_lost"] is lost
    if lost:
        assert control_lost_reason(m) == "qp_infeasible"
        # the spell began at solve 101 (t = 1.01 s) and passed 0.1 s at 1.11 s
        assert m["control_lost_time"] == pytest.approx(1.11, abs=1e-12)


def test_two_short_spells_are_not_one_long_one() -> None:
    spells = FallbackSpells(0.01)
    rows = []
    for i in range(40):
        rows.append(spells.sample())
        for k in range(5):
            j = i * 5 + k
            # two spells of 8 solves with one feasible solve between them (8 + 1 + 8)
            spells.solved(j * 0.01, 100 <= j < 108 or 109 <= j < 117)
    spell, start = np.array(rows).T
    ts = trace(np.zeros(40), qp_fallback_spell=spell, qp_fallback_spell_start=start)
    m = metrics(ts)
    assert m["qp_fallback_longest"] == pytest.approx(0.08, abs=1e-12)
    assert m["control_lost"] is False


def test_the_flag_alone_counts_consecutive_samples() -> None:
    # a trace from before the spell columns: each flagged sample stands for 50 ms
    for n, lost in ((2, False), (3, True)):
        flag = np.zeros(40, bool)
        flag[10 : 10 + n] = True
        m = metrics(trace(np.zeros(40), qp_fallback=flag))
        assert m["qp_fallback_longest"] == pytest.approx(n * DT, abs=1e-9)
        assert m["control_lost"] is lost, n
        if lost:
            assert m["control_lost_time"] == pytest.approx(10 * DT + 0.1, abs=1e-9)


def test_the_earliest_criterion_is_the_reason() -> None:
    # the QP gives up at 0.51 s (a 0.5 s spell), the car leaves the road at 1.4 s
    ts = spell_trace(50, first=41)
    ts["x"] = ts["front_x"] = np.arange(len(ts)) * DT * 0.5
    ts["lateral_offset"] = -ts["x"]
    m = metrics(ts)
    assert control_lost_reason(m) == "qp_infeasible"
    assert m["control_lost_time"] == pytest.approx(0.51, abs=1e-12)
    assert m["offroad_distance"] > 0
    # each criterion's own time: the road's edge at 0.7 m of offset (1.4 s), 1 m beyond the
    # lane's edge at 1.7 m (3.4 s)
    assert m["control_lost_time_qp_infeasible"] == pytest.approx(0.51, abs=1e-12)
    assert m["control_lost_time_offroad"] == pytest.approx(1.4, abs=1e-6)
    assert m["control_lost_time_lane"] == pytest.approx(3.4, abs=1e-9)
