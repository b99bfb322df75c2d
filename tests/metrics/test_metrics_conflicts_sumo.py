"""Conflict events of paths that meet on real runs (real SUMO, scripted road users).

- A crossing near-miss: the ego (baseline driver) turns left at the priority junction
  (W2C -> C2N) with no traffic; the gap-acceptance experiment's constant-speed car (it neither
  brakes nor yields) is placed, after the ego's go, so that its front reaches the ego's swept
  footprint 0.5 s after the ego has left its lane (timed from a run of the ego alone). The
  expected PET is computed here independently: the ego's footprints clipped to the car's
  straight lane (a strip as wide as the car), and the car's front at its constant speed.
- Followers on the ego's own approach at the all-way stop: one that goes straight on after
  the ego has turned (the paths part), one that makes the ego's own left turn behind it into
  its exit lane. Rear-end events or none; never a crossing or merge.
- A right-turner from the west (W2C -> C2S) while the ego turns left from the south: two
  concentric arcs a lane apart: no conflict event, though the lane-wide zones of its approach
  count it (their PET is 0 while both are in a zone).
"""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest

from _support import REPO
from drivermodel.metrics import run_metrics_and_conflicts
from drivermodel.metrics.footprint import rect_corners
from drivermodel.scenario import load_scenario
from drivermodel.sim import run_scenario
from drivermodel.traffic.site import junction_site

SCEN = REPO / "scenarios"
MARGIN = 0.5  # [s] the scripted PET
V_CAR = 13.0  # [m/s] the crossing car's constant speed
CAR_W, CAR_L = 1.8, 5.0  # [m] SUMO's default passenger car, the "oncoming" vType
NEAR_MISS = {
    "driver.name": "baseline",
    "driver.params": {"critical_gap": 7.1},
    "demand.trial": None,
    "run.duration": 14.0,
}


def _clip_extent(poly: np.ndarray, lo: float, hi: float, n: np.ndarray, u: np.ndarray):
    """Extent along ``u`` of the convex polygon clipped to lo <= n . p <= hi (None: empty)."""
    pts = [p for p in poly]
    for sign, bound in ((1.0, hi), (-1.0, -lo)):  # keep sign * (n . p) <= bound
        out = []
        for a, b in zip(pts, pts[1:] + pts[:1], strict=True):
            fa, fb = sign * (n @ a) - bound, sign * (n @ b) - bound
            if fa <= 0:
                out.append(a)
            if fa * fb < 0:
                out.append(a + (b - a) * fa / (fa - fb))
        pts = out
        if not pts:
            return None
    proj = [u @ p for p in pts]
    return min(proj), max(proj)


def _ego_on_strip(ts: pd.DataFrame, length: float, width: float, p0, u, n):
    """Sample times at which the ego's footprint meets the car's lane strip, and the extent
    along the lane of its footprints there (the conflict area's)."""
    psi = ts["psi"].to_numpy(float)
    cx = ts["front_x"].to_numpy(float) - 0.5 * length * np.cos(psi)
    cy = ts["front_y"].to_numpy(float) - 0.5 * length * np.sin(psi)
    corners = rect_corners(cx, cy, psi, length, width) - p0
    times, lo, hi = [], math.inf, -math.inf
    for t, c in zip(ts["t"].to_numpy(float), corners, strict=True):
        ext = _clip_extent(c, -0.5 * CAR_W, 0.5 * CAR_W, n, u)
        if ext is not None:
            times.append(t)
            lo, hi = min(lo, ext[0]), max(hi, ext[1])
    return np.array(times), lo, hi


@pytest.fixture(scope="module")
def near_miss(tmp_path_factory: pytest.TempPathFactory):
    """The ego alone, then with the car timed MARGIN after the ego leaves the car's lane."""
    out = tmp_path_factory.mktemp("near_miss")
    scen = SCEN / "gap_acceptance.toml"
    alone = run_scenario(load_scenario(scen, NEAR_MISS), out)
    assert alone.status == "ok", alone.message
    site = junction_site(
        REPO / "sumo_net" / "priority" / "intersection.net.xml", "W2C", "left", 0.0
    )
    path = site.paths["E2C->C2W"]
    s_entry = min(zs.span.s_entry for zs in site.spans["E2C->C2W"])
    p0 = np.asarray(path.point_at(s_entry, ends="clamp"))
    u = (
        np.asarray(path.point_at(s_entry + 1.0, ends="clamp")) - p0
    )  # the car's direction (a straight lane)
    u = u / np.hypot(*u)
    n = np.array([-u[1], u[0]])
    ts = pd.read_parquet(alone.run_dir / "timeseries.parquet")
    s = alone.summary
    times, a_lo, _ = _ego_on_strip(ts, s["ego_length"], s["ego_width"], p0, u, n)
    t_out = times.max() + 0.025  # [s] the ego leaves the strip within the next step
    t_appear = round(s["t_go"] + 0.5, 2)
    # the car's front reaches the area's upstream end (a_lo along the lane) at t_out + MARGIN
    distance = V_CAR * (t_out + MARGIN - t_appear) - a_lo  # [m] front before s_entry
    trial = {
        "approach": "E2C", "movement": "through", "time": t_appear,
        "tta": distance / V_CAR, "distance": distance, "vtype": "oncoming",
    }  # fmt: skip
    run = run_scenario(load_scenario(scen, NEAR_MISS | {"demand.trial": trial}), out)
    assert run.status == "ok", run.message
    return run, (p0, u, n)


def test_a_crossing_near_miss_has_the_scripted_pet(near_miss) -> None:
    run, (p0, u, n) = near_miss
    s = run.summary
    ts = pd.read_parquet(run.run_dir / "timeseries.parquet")
    foes = pd.read_parquet(run.run_dir / "foes.parquet")
    car = foes[foes["id"] == "trial"].sort_values("t")
    assert (car["movement"] == "E2C->C2W").all()
    # the expected PET from this run's own ego footprints and the car's constant speed
    times, a_lo, _ = _ego_on_strip(ts, s["ego_length"], s["ego_width"], p0, u, n)
    t0, c0 = float(car["t"].iloc[0]), np.array([car["x"].iloc[0], car["y"].iloc[0]])
    front0 = float(u @ (c0 - p0)) + 0.5 * float(car["length"].iloc[0])  # [m] along the lane
    assert car["speed"].to_numpy() == pytest.approx(V_CAR, abs=1e-6)
    t_car_in = t0 + (a_lo - front0) / V_CAR
    expected = t_car_in - (times.max() + 0.025)  # the ego's exit to within half a step
    assert expected == pytest.approx(MARGIN, abs=0.1)  # the scripting worked
    ev = pd.read_parquet(run.run_dir / "conflicts.parquet")
    mine = ev[ev["foe"] == "trial"]
    assert len(mine) == 1
    e = mine.iloc[0]
    assert e["type"] == "crossing" and e["first"] == "ego" and e["foe_movement"] == "E2C->C2W"
    assert e["angle"] > 85.0
    assert e["pet"] == pytest.approx(expected, abs=0.1)
    assert e["t"] == pytest.approx(t_car_in, abs=0.1)
    assert e["zone"].startswith("E2C->C2W")  # inside the lane-wide zone of that movement
    assert bool(e["conflict"])  # PET < 1.5 s
    assert s["min_pet"] == e["pet"] and s["min_pet_crossing"] == e["pet"]
    assert s["n_conflicts_crossing"] == 1 and s["n_conflicts_merge"] == 0
    # the car never brakes and they miss: no collision course along their paths
    assert not s["collision"]


@pytest.fixture(scope="module")
def followers(tmp_path_factory: pytest.TempPathFactory):
    cars = [
        {"approach": "S2C", "movement": "through", "depart": 7.0, "distance": 130.0,
         "speed": 13.0},
        {"approach": "S2C", "movement": "left", "depart": 8.0, "distance": 110.0,
         "speed": 13.0},
        {"approach": "W2C", "movement": "right", "depart": 8.0, "distance": 80.0, "speed": 10.0},
    ]  # fmt: skip
    ov = {"demand.scale": 0.0, "demand.vehicles": cars, "run.duration": 40.0}
    run = run_scenario(load_scenario(SCEN / "allway_stop.toml", ov), tmp_path_factory.mktemp("f"))
    assert run.status == "ok", run.message
    return run


def test_followers_are_rear_end_events_or_none(followers) -> None:
    ev = pd.read_parquet(followers.run_dir / "conflicts.parquet")
    foes = pd.read_parquet(followers.run_dir / "foes.parquet")
    ego = pd.read_parquet(followers.run_dir / "timeseries.parquet")
    for fid, movement in (("v0_S2C_through", "S2C->C2N"), ("v1_S2C_left", "S2C->C2W")):
        track = foes[foes["id"] == fid]
        assert (track["movement"] == movement).all()
        # it did follow the ego: on its approach lane within 30 m behind it at some time
        both = track.assign(t=track["t"].round(3)).merge(
            ego[["t", "x", "y"]].assign(t=ego["t"].round(3)), on="t", suffixes=("", "_ego")
        )
        assert len(both) > 20
        assert (np.hypot(both["x"] - both["x_ego"], both["y"] - both["y_ego"]) < 30.0).any()
        mine = ev[ev["foe"] == fid]
        assert set(mine["type"]) <= {"rear_end"}, mine
        assert mine["pet"].isna().all()
        assert (mine["first"] == "ego").all()  # the ego leads
    # the one that turns behind the ego into its exit lane was on its path all the way
    assert len(ev[ev["foe"] == "v1_S2C_left"]) >= 1


def test_a_concentric_right_turner_is_no_conflict(followers) -> None:
    ev = pd.read_parquet(followers.run_dir / "conflicts.parquet")
    foes = pd.read_parquet(followers.run_dir / "foes.parquet")
    ego = pd.read_parquet(followers.run_dir / "timeseries.parquet")
    fid = "v2_W2C_right"
    track = foes[foes["id"] == fid]
    assert (track["movement"] == "W2C->C2S").all()
    # it passed close to the ego's path while the ego turned (a lane apart)
    exy = ego[["x", "y"]].to_numpy()
    fxy = track[["x", "y"]].to_numpy()
    d = np.hypot(*(fxy[:, None, :] - exy[None, :, :]).transpose(2, 0, 1))
    assert d.min() < 6.0
    assert ev[ev["foe"] == fid].empty
    s = followers.summary
    # the lane-wide zones of its approach call it PET 0 (both in one zone's hull at once)
    assert min(v for k, v in s.items() if k.startswith("pet_W2C")) < 1.5
    assert s["n_conflicts_crossing"] == 0 and s["n_conflicts_merge"] == 0


def test_the_written_table_is_the_metrics_of_the_run_folders_files(followers) -> None:
    d = followers.run_dir
    s = followers.summary
    geometry = json.loads((d / "geometry.json").read_text())
    metrics, events = run_metrics_and_conflicts(
        pd.read_parquet(d / "timeseries.parquet"),
        pd.read_parquet(d / "foes.parquet"),
        geometry,
        s["ego_length"],
        s["ego_width"],
    )
    pd.testing.assert_frame_equal(events, pd.read_parquet(d / "conflicts.parquet"))
    for key in ("min_pet", "n_conflicts_rear_end", "min_ttc_rear_end", "max_drac_rear_end"):
        assert metrics[key] == s[key]
