"""The viewer's data and HTML, from real run folders: frames are recorded samples, the arms'
kinematics put the hands on the rim, events agree with the run's metrics, the page is
self-contained and small, grip states are read from the trace."""

from __future__ import annotations

import json
import math
import re
import shutil
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from drivermodel.view import build_payload, write_view
from drivermodel.view.arms import forward_kinematics


def test_frames_are_recorded_samples_at_the_display_rate(coupled_60s_run: Path) -> None:
    ts = pd.read_parquet(coupled_60s_run / "timeseries.parquet")
    foes = pd.read_parquet(coupled_60s_run / "foes.parquet")
    summary = json.loads((coupled_60s_run / "summary.json").read_text())
    p = build_payload(coupled_60s_run, fps=20.0)
    t = np.asarray(p["t"])
    # traces every control step (10 ms), shown at 20 frames/s: 50 ms apart, over the whole run
    assert np.diff(ts["t"]).max() < 0.011
    assert np.diff(t).min() >= 0.05 - 1e-6
    assert np.diff(t).max() <= 0.05 + 1e-6
    assert t[0] == pytest.approx(min(ts["t"].min(), foes["t"].min()))
    assert t[-1] == pytest.approx(max(ts["t"].max(), foes["t"].max()))
    assert t[-1] - t[0] > 59.0
    # the ego at each shown frame is the recorded sample of that time (centre of its footprint)
    length = summary["ego_length"]
    by_t = ts.set_index(ts["t"].round(6))
    present = np.flatnonzero(p["ego"]["present"])
    assert len(present) > 100
    for i in present[:: max(1, len(present) // 25)]:
        row = by_t.loc[round(t[i], 6)]
        cx = row["front_x"] - 0.5 * length * math.cos(row["psi"])
        cy = row["front_y"] - 0.5 * length * math.sin(row["psi"])
        assert p["ego"]["cx"][i] == pytest.approx(cx, abs=0.006)
        assert p["ego"]["cy"][i] == pytest.approx(cy, abs=0.006)
        assert p["phase"]["names"][p["phase"]["index"][i]] == row["phase"]
    # the phases are the trace's own values, in the order they first occur
    assert p["phase"]["names"] == list(dict.fromkeys(ts["phase"]))
    # a foe's footprint at a frame is its recorded row at that time
    f = p["foes"][0]
    rec = foes[foes["id"] == f["id"]]
    rec = rec.set_index(rec["t"].round(6))
    for j in range(0, f["n"], 40):
        tj = round(t[f["f0"] + j], 6)
        assert f["x"][j] == pytest.approx(rec.loc[tj, "x"], abs=0.006)
        assert f["psi"][j] == pytest.approx(rec.loc[tj, "psi"], abs=0.0006)


def test_arm_kinematics_put_both_hands_on_the_rim(coupled_60s_run: Path) -> None:
    # the right arm from its recorded joint angles, the left one by inverse kinematics from the
    # recorded wheel angle: the grip point is where the grip constraint holds it
    p = build_payload(coupled_60s_run)
    arms, wheel = p["arms"], p["series"]["wheel_angle"]
    assert arms["available"]
    assert [a["side"] for a in arms["arms"]] == ["right", "left"]
    assert arms["arms"][0]["q_source"].startswith("recorded")
    assert arms["arms"][1]["q_source"].startswith("not recorded")
    turned = max(abs(w) for w in wheel if w is not None)
    assert turned > 2.0  # [rad] the left turn takes the wheel well round
    for a in arms["arms"]:
        errors = []
        for i, w in enumerate(wheel):
            if w is None or a["q1"][i] is None:
                continue
            hand = forward_kinematics(
                a["affine"], arms["elbow"], arms["hand_length"], a["q1"][i], a["q2"][i]
            )[2]
            rim = arms["wheel_radius"] * np.array(
                [math.cos(a["rim_angle"] + w), math.sin(a["rim_angle"] + w)]
            )
            errors.append(float(np.hypot(*(hand - rim))))
        assert len(errors) > 100
        assert max(errors) < 1e-3  # [m] (rounding of the angles to 1e-4 rad included)
    # 18 muscles' activations are shown, each a recorded value in [0, 1]
    acts = [v for a in arms["arms"] for s in a["activations"].values() for v in s if v is not None]
    assert len(arms["arms"][0]["activations"]) == len(arms["arms"][1]["activations"]) == 9
    assert 0.0 <= min(acts) and max(acts) <= 1.0 and max(acts) > 0.3


def test_events_agree_with_the_runs_safety_metrics(collision_run: Path) -> None:
    summary = json.loads((collision_run / "summary.json").read_text())
    p = build_payload(collision_run)
    events = p["events"]
    kinds = {e["kind"] for e in events}
    assert {"PET", "TTC", "collision"} <= kinds
    pets = [e["value"] for e in events if e["kind"] == "PET"]
    ttcs = [e["value"] for e in events if e["kind"] == "TTC"]
    assert min(pets) == pytest.approx(summary["min_pet"], abs=1e-3)
    assert min(ttcs) == pytest.approx(summary["min_ttc"], abs=1e-3)
    coll = [e for e in events if e["kind"] == "collision"]
    assert coll[0]["t"] == pytest.approx(summary["t_collision_footprint"], abs=1e-3)
    assert all(e["severe"] for e in coll)
    # each event happens within the frames shown
    assert all(p["t"][0] <= e["t"] <= p["t"][-1] for e in events)
    # the road user it collided with is drawn as a conflicting one
    roles = {f["id"]: f["role"] for f in p["foes"]}
    assert roles[coll[0]["foe"]] == "conflicting"


def test_baseline_run_has_no_arm_panel_and_says_so(collision_run: Path) -> None:
    p = build_payload(collision_run)
    assert p["arms"]["available"] is False
    assert "no arm in this run" in p["arms"]["reason"]
    assert "dv" not in p["series"] and "gap_tta" in p["series"]


def test_html_has_no_network_reference(coupled_60s_run: Path, tmp_path: Path) -> None:
    text = write_view(coupled_60s_run, tmp_path / "v.html").read_text()
    assert not re.search(r"https?://", text, flags=re.IGNORECASE)
    assert not re.search(r"<(script|img|iframe)[^>]*\bsrc\s*=", text, flags=re.IGNORECASE)
    assert not re.search(r"<link[^>]*href\s*=\s*\"(?!data:)", text, flags=re.IGNORECASE)
    assert "@import" not in text and "url(" not in text


def test_60s_coupled_viewer_is_under_3_mb(coupled_60s_run: Path, tmp_path: Path) -> None:
    # its write time is measured by benchmarks/view.py, not asserted here (no timed assertions
    # in tests: on shared cores, with the suite on every core, it took 5.9 s once)
    summary = json.loads((coupled_60s_run / "summary.json").read_text())
    assert summary["driver"] == "coupled" and summary["sim_time_s"] >= 59.9
    t0 = time.perf_counter()
    out = write_view(coupled_60s_run, tmp_path / "v.html")
    wall = time.perf_counter() - t0
    size = out.stat().st_size
    print(f"60 s coupled run viewer: {size / 1e6:.2f} MB written in {wall:.2f} s")
    assert size < 3e6


def test_grip_states_are_read_from_the_trace(coupled_60s_run: Path, tmp_path: Path) -> None:
    # a regrip-era trace (issue 12) carries grip states; here one is added to a real run's
    # trace: the left hand lets go during the turn
    run = tmp_path / "run"
    shutil.copytree(coupled_60s_run, run)
    ts = pd.read_parquet(run / "timeseries.parquet")
    moving = ts["phase"].eq("turning") & (ts["t"] > ts.loc[ts["phase"].eq("turning"), "t"].median())
    ts = ts.drop(columns=[c for c in ts.columns if c.startswith("grip")])  # only grip_l below
    ts["grip_l"] = ~moving
    ts.to_parquet(run / "timeseries.parquet", index=False)
    p = build_payload(run)
    right, left = p["arms"]["arms"]
    assert right["grip_source"].startswith("no grip column")
    assert left["grip_source"] == "recorded (grip_l)"
    states = [g for g in left["grip"] if g]
    assert "moving" in states and "gripped" in states
    # while it moves, its (unrecorded) joint angles are not guessed from the wheel
    k = left["grip"].index("moving")
    assert left["q1"][k] is None and right["q1"][k] is not None


def test_pet_time_is_the_second_entry_of_the_pair_that_gives_the_pet() -> None:
    from drivermodel.metrics.conflict import pet
    from drivermodel.view.data import pet_time

    ego = [(10.0, 12.0)]
    # foe first (left at 8.5: PET 1.5, at the ego's entry), and a later pass (PET 3 at 15.0)
    foe = [(7.0, 8.5), (15.0, 16.0)]
    assert pet(ego, foe) == 1.5 and pet_time(ego, foe) == 10.0
    assert pet(ego, [(15.0, 16.0)]) == 3.0 and pet_time(ego, [(15.0, 16.0)]) == 15.0
    assert pet(ego, [(11.0, 13.0)]) == 0.0 and pet_time(ego, [(11.0, 13.0)]) == 11.0
    assert pet_time(ego, []) is None
