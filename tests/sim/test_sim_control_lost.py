"""A run that loses the car says so (issue 23), in real SUMO runs: a deliberately weakened arm
reports ``control_lost`` instead of "ok" in its summary, in the one-line run report, in the
plot's title, in the viewer's status and in the report, which counts it apart; the same
scenario with the arm at full strength keeps the car, as does the baseline driver.

The weakened arm: ``driver.params.body.strength_scale = 0.1`` (every muscle's F_max x 0.1; the
body's check accepts any value > 0) at the two-way stop, whose scenario uses the paper's
per-arm law; at the four-way stop, under the default closed-chain law (the rim carries the
arms' weight, the muscles choose the squeeze), 0.1 keeps the car (0.30 m off its path at most)
and 0.05 (``WEAK_ALLWAY``) does not. ``k_a`` (the excitation gain) does not weaken the arm:
at ``k_a = 0.05`` the two-way turn still has no QP fallback (measured 2026-12-25).
"""

from __future__ import annotations

import json
import math
import shutil

import numpy as np
import pandas as pd
import pytest

from _support import REPO
from drivermodel.cli import main as cli_main
from drivermodel.errors import InputError
from drivermodel.metrics import metrics_from_run_dir
from drivermodel.metrics.control import control_lost_metrics
from drivermodel.metrics.outcome import shown_status
from drivermodel.metrics.params import MetricParams
from drivermodel.metrics.run_metrics import clean_timeseries
from drivermodel.metrics.thresholds import ControlLostThresholds
from drivermodel.metrics.tracks import ego_track
from drivermodel.scenario import load_scenario
from drivermodel.sim import run_scenario

SCEN = REPO / "scenarios"
WEAK = {"driver.params.body.strength_scale": 0.1}
WEAK_ALLWAY = {"driver.params.body.strength_scale": 0.05}


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict:
    """The two-way turn (seed 1) with the arm at full strength and weakened, the four-way-stop
    turn with the weakened arm, and the baseline driver's four-way stop."""
    out = tmp_path_factory.mktemp("control_lost")
    cases = {
        "normal": (SCEN / "coupled_twoway.toml", {}),
        "weak": (SCEN / "coupled_twoway.toml", WEAK),
        "weak_allway": (SCEN / "coupled_allway.toml", WEAK_ALLWAY),
        "baseline": (SCEN / "allway_stop.toml", {"run.duration": 30.0}),
    }
    results = {}
    for name, (file, over) in cases.items():
        r = run_scenario(load_scenario(file, over), out / name)
        assert r.status != "failed", r.message
        results[name] = r
    return results


def test_the_weakening_is_an_accepted_body_parameter() -> None:
    load_scenario(SCEN / "coupled_twoway.toml", WEAK)  # accepted
    with pytest.raises(InputError, match="strength_scale"):
        load_scenario(SCEN / "coupled_twoway.toml", {"driver.params.body.strength_scale": 0.0})


def test_a_weakened_arm_reports_control_lost_instead_of_ok(runs) -> None:
    s = runs["weak"].summary
    assert s["control_lost"] is True and s["control_lost_reason"] == "qp_infeasible"
    # the summary's own status keeps its meaning (finished, SUMO saw no collision) ...
    assert s["status"] == "ok" and not s["collision_sumo"]
    # ... and the run is shown as having lost the car
    assert shown_status(s) == "control_lost"
    # lost after the go, once the spell of infeasible solves passed 0.1 s
    assert s["t_go"] < s["control_lost_time"] < s["t_go"] + s["sim_time_s"]
    assert s["qp_fallback_longest"] > ControlLostThresholds().qp_infeasible
    assert s["control_lost_time_qp_infeasible"] == s["control_lost_time"]
    # the driver's own count of fallback solves (10 ms each) bounds its longest spell
    assert s["qp_fallback_longest"] <= s["n_qp_fallback"] * 0.01 + 1e-9
    ts = pd.read_parquet(runs["weak"].run_dir / "timeseries.parquet")
    assert ts["qp_fallback_spell"].max() == pytest.approx(s["qp_fallback_longest"], abs=1e-12)
    # the first spell longer than 0.1 s lost it, 0.1 s after it began
    first = ts[ts["qp_fallback_spell"] > 0.1 + 1e-9].iloc[0]
    assert first["t"] >= s["control_lost_time"]  # recorded at the next sample
    assert first["qp_fallback_spell_start"] + 0.1 == pytest.approx(s["control_lost_time"])
    # the metrics recomputed from the stored folder say the same
    m = metrics_from_run_dir(runs["weak"].run_dir)
    assert m["control_lost"] and m["control_lost_time"] == pytest.approx(s["control_lost_time"])


def test_the_same_turn_at_full_strength_and_the_baseline_keep_the_car(runs) -> None:
    s = runs["normal"].summary
    assert s["n_qp_fallback"] == 0 and s["qp_fallback_longest"] == 0.0
    assert s["control_lost"] is False and s["control_lost_reason"] == ""
    assert s["control_lost_time"] is None  # nan in JSON
    assert s["max_abs_lateral_offset"] < 0.7 and s["offroad_distance"] == 0.0
    assert shown_status(s) == "ok"
    b = runs["baseline"].summary
    assert b["control_lost"] is False and shown_status(b) == "ok"
    assert b["qp_fallback_longest"] is None  # no arm: the QP criterion does not apply


def test_a_weakened_arm_leaves_its_lane_and_the_road_too(runs) -> None:
    """At the four-way stop the weakened arm loses the QP first, then the car leaves its lane
    by more than 1 m and the road: each criterion crossed, in that order, from the traces."""
    s = runs["weak_allway"].summary
    assert s["control_lost"] and s["control_lost_reason"] == "qp_infeasible"
    t_qp, t_lane, t_road = (
        s[f"control_lost_time_{r}"] for r in ("qp_infeasible", "lane", "offroad")
    )
    assert t_qp < t_lane and t_qp < t_road
    assert s["lane_excess_max"] > 1.0 and s["offroad_distance"] > 0.0
    # the lane criterion against the loop's own record of the offset: the side 1 m beyond
    # the 3.2 m lane's edge is 1.7 m of offset for the 1.8 m car
    d = runs["weak_allway"].run_dir
    ts = pd.read_parquet(d / "timeseries.parquet")
    limit = (3.2 - s["ego_width"]) / 2 + 1.0
    off = np.abs(ts["lateral_offset"].to_numpy(float))
    t = ts["t"].to_numpy(float)
    j = int(np.flatnonzero(off > limit)[0])
    assert t[j - 1] <= t_lane <= t[j]
    # without the QP criterion the same trace loses the car by its first departure
    geo = json.loads((d / "geometry.json").read_text())
    clean = clean_timeseries(ts)
    ego = ego_track(clean, s["ego_length"], s["ego_width"])
    th = ControlLostThresholds(qp_infeasible=math.inf)
    m = control_lost_metrics(clean, ego, geo, s["ego_width"], MetricParams(), th)
    assert m["control_lost_time"] == pytest.approx(min(t_lane, t_road), abs=1e-9)


def test_the_run_line_says_control_lost(runs, tmp_path, capsys) -> None:
    scenario = tmp_path / "weak.toml"
    text = (SCEN / "coupled_twoway.toml").read_text()
    scenario.write_text(
        text.replace(
            'body = { control_law = "cmc" }', 'body = { control_law = "cmc", strength_scale = 0.1 }'
        )
    )
    assert cli_main(["run", str(scenario), "--out", str(tmp_path / "o")]) == 0
    first = capsys.readouterr().out.splitlines()[0]
    t = runs["weak"].summary["control_lost_time"]
    assert first.startswith(f"run {runs['weak'].run_dir.name}: control_lost (ended: exited; ")
    assert f"control lost at t={t:.2f} s: the arm's activation QP infeasible for more" in first


def test_the_plot_title_says_control_lost(runs, tmp_path, capsys) -> None:
    from drivermodel.plotting import run_figure

    for name, status in (("weak", "control_lost"), ("normal", "ok")):
        fig = run_figure(runs[name].run_dir)
        title = fig.axes[0].get_title()
        assert title.split("\n")[0].endswith(f": {status}"), title
        assert ("control lost at t=" in title) == (name == "weak")
        out = tmp_path / f"{name}.png"
        assert cli_main(["plot", str(runs[name].run_dir), "--out", str(out)]) == 0
        assert capsys.readouterr().out.startswith(f"wrote {out}: {status}")
        assert out.stat().st_size > 10_000


def test_the_viewer_says_control_lost(runs, tmp_path) -> None:
    from drivermodel.view import write_view
    from drivermodel.view.data import build_payload

    weak = build_payload(runs["weak"].run_dir)
    assert weak["meta"]["status_shown"] == "control_lost"
    assert weak["meta"]["control_lost_text"].startswith("control lost at t=")
    lost = [e for e in weak["events"] if e["kind"] == "control lost"]
    assert len(lost) == 1 and lost[0]["severe"]
    assert lost[0]["t"] == pytest.approx(runs["weak"].summary["control_lost_time"], abs=1e-3)
    normal = build_payload(runs["normal"].run_dir)
    assert normal["meta"]["status_shown"] == "ok" and normal["meta"]["control_lost_text"] == ""
    assert not [e for e in normal["events"] if e["kind"] == "control lost"]
    html = write_view(runs["weak"].run_dir, tmp_path / "weak.html").read_text()
    assert '"status_shown":"control_lost"' in html and "status-control_lost" in html


def test_the_report_counts_the_lost_run_apart(runs, tmp_path, capsys) -> None:
    """A batch folder of the two two-way turns (one group, neutral / weak) and the baseline's
    run: the lost run is counted apart and is not in the group's rates."""
    batch = tmp_path / "batch"
    (batch / "runs").mkdir(parents=True)
    rows = []
    for name in ("normal", "weak", "baseline"):
        d = runs[name].run_dir
        shutil.copytree(d, batch / "runs" / d.name)
        s = json.loads((d / "summary.json").read_text())
        row = {k: v for k, v in s.items() if not isinstance(v, dict | list)}
        rows.append({**row, "run_dir": f"runs/{d.name}"})
    pd.DataFrame(rows).to_parquet(batch / "summary.parquet", index=False)
    out = tmp_path / "report"
    assert cli_main(["report", str(batch), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    rates = pd.read_csv(out / "rates.csv")
    coupled = rates[rates["phenotype"] == "neutral"].iloc[0]
    assert coupled["runs"] == 2 and coupled["control_lost"] == 1
    assert coupled["control_lost_qp_infeasible"] == 1 and coupled["control_lost_lane"] == 0
    # the rates are over the run that kept the car only
    assert coupled["collision_n"] == 1 and coupled["conflict_n"] == 1
    assert rates[rates["phenotype"] != "neutral"]["control_lost"].tolist() == [0]
    page = (out / "report.html").read_text()
    assert "lost control (not in the rates)" in page
    assert "1 finished run(s) lost control" in page
    lost = page[page.index("<h2>Lost control") : page.index("<h2>Conflicts")]
    assert runs["weak"].run_dir.name in lost and runs["normal"].run_dir.name not in lost
    assert "qp_infeasible" in lost
    # the printed table has the column
    assert "lost" in printed.splitlines()[0]
